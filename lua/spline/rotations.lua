--- Rotation splines (spline.rotations) on top of the core's
-- (src/lua/lua_rot.c, which also turns frames on a rail:
-- s:frame(t, { rotations = r })): the entry point, and the recipe text
-- that spline.dump / spline.load write and read for them. See
-- docs/lua.md, "Rotation splines".
local core = require "spline.core"
local blame = require "spline.blame"

local rotations = {}

local VERSION = 1
local HEADER = "rotation-recipe"

--- spline.rotations(times, quats [, opts])
function rotations.new(times, quats, opts)
  local r = blame.call(core.rotations, times, quats, opts)
  return r  -- not a tail call: Lua 5.1 would hide the caller's line
end

rotations.is = core.is_rotations

local function num(x) return ("%.17g"):format(x) end

--- The recipe text of a rotation spline: its options and its keys as
-- given, every double in %.17g, so that loading it fits the same keys
-- and gives the same spline bit for bit.
function rotations.dump(r)
  local o = r:options()
  local times, quats = r:keys()
  local out = { HEADER .. " " .. VERSION, "method " .. o.method,
                "periodic " .. tostring(o.periodic),
                "extrapolate " .. o.extrapolate, "keys " .. #times }
  for i, t in ipairs(times) do
    local q = quats[i]
    out[#out + 1] = ("%s %s %s %s %s"):format(num(t), num(q[1]), num(q[2]),
                                              num(q[3]), num(q[4]))
  end
  return table.concat(out, "\n") .. "\n"
end

--- The rotation spline of a recipe's text, or an error naming the line.
-- Never runs code from the text: words, and tonumber on numbers.
function rotations.load(text)
  local R = blame.text_reader(text)
  local fail, words = R.fail, R.words
  local function number(word)
    local x = tonumber(word)
    if not x or not word:match("^[-+]?[%d.in]") then
      fail("'%s' is not a number", word)
    end
    return x
  end
  local w = words()
  if tonumber(w[2]) ~= VERSION then
    fail("version %s is not %d", tostring(w[2]), VERSION)
  end
  local opts, times, quats = {}, nil, {}
  while R.at < #R.rows do
    w = words()
    local key = w[1]
    if key == nil then -- a blank line
    elseif key == "method" then opts.method = w[2]
    elseif key == "extrapolate" then opts.extrapolate = w[2]
    elseif key == "periodic" then
      if w[2] ~= "true" and w[2] ~= "false" then
        fail("periodic true or false expected")
      end
      opts.periodic = w[2] == "true"
    elseif key == "keys" then
      local m = tonumber(w[2])
      if not m or m < 0 or m % 1 ~= 0 or m > #R.rows then fail("bad count") end
      times = {}
      for i = 1, m do
        local k = words()
        if #k ~= 5 then fail("expected a time and 4 numbers, got %d", #k) end
        times[i] = number(k[1])
        quats[i] = { number(k[2]), number(k[3]), number(k[4]), number(k[5]) }
      end
    else
      fail("unknown keyword '%s'", key)
    end
  end
  if not times then R.at = #R.rows; fail("no keys") end
  local r = rotations.new(times, quats, opts)
  return r
end

--- Whether text is a rotation spline's recipe (for spline.load).
function rotations.is_recipe(text)
  return type(text) == "string" and text:sub(1, #HEADER + 1) == HEADER .. " "
end

--- spline.dump for splines and rotation splines alike, from the splines'
-- own dump.
function rotations.dump_with(dump)
  return function(x)
    local text
    if core.is_rotations(x) then text = rotations.dump(x) else text = dump(x) end
    return text
  end
end

return rotations
