--- Rotation splines (spline.rotations) on top of the core's
-- (src/lua/lua_rot.c): the entry point, the recipe text that
-- spline.dump / spline.load write and read for them, and rotations on a
-- rail (s:frame(t, { rotations = r }), s:frames(m, { rotations = r })).
-- See docs/lua.md, "Rotation splines".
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
  local lines = {}
  for line in (text .. "\n"):gmatch("([^\n]*)\n") do lines[#lines + 1] = line end
  local at = 0
  local function fail(msg, ...)
    blame.raise(("spline.load: line %d: " .. msg):format(at, ...))
  end
  local function words()
    at = at + 1
    local w = {}
    for x in (lines[at] or ""):gmatch("%S+") do w[#w + 1] = x end
    return w
  end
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
  while at < #lines do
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
      if not m or m < 0 or m % 1 ~= 0 or m > #lines then fail("bad count") end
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
  if not times then at = #lines; fail("no keys") end
  return rotations.new(times, quats, opts)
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

-- ------------------------------------------------------------------------
-- On a rail
-- ------------------------------------------------------------------------

local AT = { t = true, length = true }

-- The frame f turned to the rotation spline's orientation at its time:
-- tangent, normal, binormal the columns of R (the body's x, y, z axes),
-- and f.rotation the quaternion.
local function orient(f, r, time)
  local q, m = r:eval(time), r:matrix(time, "flat")
  f.tangent = { m[1], m[4], m[7] }
  f.normal = { m[2], m[5], m[8] }
  f.binormal = { m[3], m[6], m[9] }
  f.rotation = q
  return f
end

-- The options without the rotation keys (nil when none is left), the
-- rotation spline and how its time is read.
local function split(opts, who)
  local r, at = opts.rotations, opts.rotations_at or "t"
  if not core.is_rotations(r) then
    blame.fail(who, "opts", "opts.rotations: a rotation spline expected, "
               .. "got %s", type(r))
  end
  if not AT[at] then
    blame.fail(who, "opts", "opts.rotations_at: 't' or 'length' expected, "
               .. "got %s", tostring(at))
  end
  local rest, any = {}, false
  for k, v in next, opts do
    if k ~= "rotations" and k ~= "rotations_at" then rest[k], any = v, true end
  end
  return any and rest or nil, r, at
end

-- The rotation spline's time for frame f: the rail's t, or the arc
-- length from the rail's start; refused outside the rotation spline's
-- times when it extrapolates by "error".
local function time_of(s, f, r, at, who, i)
  local time = at == "t" and f.t or s:length((s:domain()), f.t)
  local o = r:options()
  local a, b = r:domain()
  if o.extrapolate == "error" and not o.periodic
      and not (time >= a and time <= b) then
    blame.fail(who, "opts", "opts.rotations: frame %d's time %.17g is "
               .. "outside the rotation spline's times [%.17g, %.17g]", i,
               time, a, b)
  end
  return time
end

-- The method `name` of a rail, turned to a rotation spline when the
-- options carry one; else the method itself, protected so that its
-- errors point at the caller's line (blame.call), not at this file.
local function on_rail(method, name, many)
  local who = { name = name, opts = 2 }
  return function(s, ...)
    local x, opts = ...
    if type(opts) ~= "table" or opts.rotations == nil then
      local out = blame.call(method, s, ...)
      return out
    end
    local rest, r, at = split(opts, who)
    if s:dim() ~= 3 then
      blame.fail(who, "opts", "opts.rotations: the rail must be 3-D (it is "
                 .. "%d-D)", s:dim())
    end
    local out = blame.call(method, s, x, rest)
    if not many then return orient(out, r, time_of(s, out, r, at, who, 1)) end
    for i, f in ipairs(out) do orient(f, r, time_of(s, f, r, at, who, i)) end
    return out
  end
end

--- Give the rail methods frame and frames of `methods` their rotations
-- option.
function rotations.install(methods)
  methods.frame = on_rail(methods.frame, "frame", false)
  methods.frames = on_rail(methods.frames, "frames", true)
end

return rotations
