-- animation.lua: an animation curve with a step. The global C2 spline
-- overshoots the keys (the value goes past 1 and dips below 0); PCHIP keeps
-- every segment within its keys, so a fade or a door angle never goes out
-- of range.
local spline = require "spline"

local times = { 0, 0.5, 1.0, 1.1, 2.0, 3.0 }  -- seconds
local values = { 0, 0, 0, 1, 1, 1 }           -- opacity: off, then on

local c2 = spline.fit(values, { knots = times })
local pchip = spline.fit(values, { knots = times, tangents = "pchip" })
local akima = spline.fit(values, { knots = times, tangents = "akima" })

print(("%6s %9s %9s %9s"):format("t", "c2", "pchip", "akima"))
local lo, hi = { c2 = 0, pchip = 0, akima = 0 }, { c2 = 1, pchip = 1, akima = 1 }
for i = 0, 60 do
  local t = 3.0 * i / 60
  local a, b, c = c2:eval(t), pchip:eval(t), akima:eval(t)
  if i % 4 == 0 then print(("%6.2f %9.4f %9.4f %9.4f"):format(t, a, b, c)) end
  for name, v in pairs { c2 = a, pchip = b, akima = c } do
    lo[name], hi[name] = math.min(lo[name], v), math.max(hi[name], v)
  end
end
for _, name in ipairs { "c2", "pchip", "akima" } do
  print(("%-6s range [%.4f, %.4f]%s"):format(name, lo[name], hi[name],
        (lo[name] < 0 or hi[name] > 1) and "  <- overshoots the keys" or ""))
end

-- Moving a key is cheap under a local rule: only its neighbours' tangents
-- are recomputed.
pchip:set(4, 0.8)
print(("after moving key 4 to 0.8: value at t = 1.5 is %.4f"):format(pchip:eval(1.5)))
