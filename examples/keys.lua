-- keys.lua: keyframe curves (spline.keys), one panel per mode on the same
-- keys, handles drawn, by lua/spline/draw/keys.lua. Writes
-- docs/img/keys.svg (`make pictures` renders the PNG).
--   LUA_PATH="./lua/?.lua;./lua/?/init.lua" LUA_CPATH="./build/?.so" \
--     lua5.4 examples/keys.lua [dir]
local spline = require "spline"
local draw = require "spline.draw.keys"

local dir = arg and arg[1] or "docs/img"

local K = { { 0, 0 }, { 1, 0.3 }, { 2, 3 }, { 3, 3.2 }, { 4, 1 },
            { 5, 1.2 } }

-- K with every key given fields.
local function with(fields)
  local list = {}
  for i, k in ipairs(K) do
    list[i] = { k[1], k[2] }
    for name, v in pairs(fields) do list[i][name] = v end
  end
  return list
end

local free = with { mode = "free", slope = 1 }
free[3].in_slope, free[3].out_slope = -3, 3  -- a broken key
local weighted = with { weight = 0.6 }
weighted[3] = { 2, 3, in_weight = 0.9, out_weight = 0.1 }
local panels = {
  { title = "auto (the default)", list = with {} },
  { title = "clamped: no overshoot", list = with { mode = "clamped" } },
  { title = "linear", list = with { mode = "linear" } },
  { title = "flat", list = with { mode = "flat" } },
  { title = "free: given slopes, key 3 broken", list = free },
  { title = "constant (stepped)", list = with { mode = "constant" } },
  { title = "auto, weighted handles", list = weighted },
  { title = "auto, post = pingpong (to t = 8)", list = with {},
    opts = { post = "pingpong" }, to = 8 },
}
for _, p in ipairs(panels) do
  p.curve = spline.keys(p.list, p.opts)
  p.handles = true
end
local text = draw.sheet { title = "Keyframe curves: the same keys in every "
                                  .. "mode, with their handles",
                          columns = 4, width = 250, height = 160,
                          panels = panels }
local file = assert(io.open(dir .. "/keys.svg", "w"))
file:write(text)
file:close()
print("wrote " .. dir .. "/keys.svg")
