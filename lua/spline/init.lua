--- spline: piecewise cubic splines in Hermite (Ferguson) form.
-- The C core (`spline.core`) fits and evaluates; this file turns the
-- scripted parts of the options -- parameterisation functions, end
-- condition functions, preset names -- into plain data before the core is
-- called, so user code never runs inside a C call. See docs/lua.md.

local core = require "spline.core"
local presets = require "spline.presets"

local spline = {
  _VERSION = core._VERSION,
  blend = core.blend,
  ends = presets.ends,       -- scripted end conditions, by name
  params = presets.params,   -- scripted parameterisations, by name
  methods = core.methods,    -- every spline's methods: add your own here
}

local BUILTIN_PARAM = { chord = true, uniform = true, centripetal = true }
local BUILTIN_END = { natural = true, notaknot = true }
local CLOSING_END = { periodic = true, anticyclic = true }

local fit  -- forward: fail() blames fit's caller

-- Raise msg at the line that called spline.fit, however deep inside this
-- file the problem was found.
local function raise(msg)
  local level = 2
  while true do
    local info = debug.getinfo(level, "f")
    if not info then level = 1 break end
    if info.func == fit then level = level + 1 break end
    level = level + 1
  end
  error(msg, level)
end

-- Raise "bad argument #arg to 'fit' (msg)".
local function fail(arg, msg, ...)
  raise(("bad argument #%d to 'fit' (%s)"):format(arg, msg:format(...)))
end

local function names_of(t)
  local list = {}
  for k in pairs(t) do list[#list + 1] = k end
  table.sort(list)
  return table.concat(list, ", ")
end

-- A param given by name: a built-in goes to the core, a preset is a
-- function.
local function resolve_param(param)
  if type(param) ~= "string" or BUILTIN_PARAM[param] then return param end
  local f = spline.params[param]
  if type(f) ~= "function" then
    fail(2, "opts.param: unknown parameterisation '%s' (chord, uniform, "
         .. "centripetal, a number, an array, a function, or one of "
         .. "spline.params: %s)", param, names_of(spline.params))
  end
  return f, param
end

-- The segment lengths from a user's function f(p, q, k).
local function scripted_lengths(points, f)
  local lengths = {}
  for k = 1, #points - 1 do
    local h = f(points[k], points[k + 1], k)
    if type(h) ~= "number" or not (h > 0) or h == math.huge then
      fail(2, "opts.param function returned %s for segment %d, expected a "
           .. "positive finite number", tostring(h), k)
    end
    lengths[k] = h
  end
  return lengths
end

-- One end given by name or function, as the core's data: a name, a
-- {tangent/second = v} table, or the row {a = , b = , r = }.
local function resolve_end(e, i, side, points, lengths_of)
  local name
  if type(e) == "string" and not BUILTIN_END[e] and not CLOSING_END[e] then
    local f = spline.ends[e]
    if type(f) ~= "function" then
      fail(2, "opts.ends[%d]: unknown end condition '%s' (natural, "
           .. "notaknot, {tangent = v}, {second = v}, a function, or one of "
           .. "spline.ends: %s)", i, e, names_of(spline.ends))
    end
    e, name = f, e
  end
  if type(e) ~= "function" then return e, nil end
  local a, b, r = e(side, points, lengths_of())
  if type(a) ~= "number" or type(b) ~= "number"
      or (type(r) ~= "number" and type(r) ~= "table") then
    fail(2, "opts.ends[%d] function returned %s, %s, %s; expected numbers a, "
         .. "b and a point r", i, tostring(a), tostring(b), tostring(r))
  end
  return { a = a, b = b, r = r }, name or "function"
end

--- Fit a spline through `points`; see docs/lua.md for every option.
function fit(points, opts)
  if type(points) ~= "table" then
    fail(1, "table of points expected, got %s", type(points))
  end
  if opts == nil then opts = {} end
  if type(opts) ~= "table" then
    fail(2, "table of options expected, got %s", type(opts))
  end
  local spec = { knots = opts.knots, extrapolate = opts.extrapolate }
  local names = {}
  local param, pname = resolve_param(opts.param)
  if opts.knots == nil and type(param) == "function" then
    spec.param, names[1] = scripted_lengths(points, param), pname or "function"
  else
    spec.param, names[1] = param, pname
  end

  local lengths  -- computed once, only if an end function asks
  local function lengths_of()
    if not lengths then
      local ok, knots = pcall(core.knots, points,
                              { param = spec.param, knots = spec.knots })
      if not ok then raise(knots) end
      lengths = {}
      for k = 1, #knots - 1 do lengths[k] = knots[k + 1] - knots[k] end
    end
    return lengths
  end

  local ends = opts.ends
  if type(ends) == "string" and not BUILTIN_END[ends]
      and not CLOSING_END[ends] then
    ends = { ends, ends }  -- a preset for both ends
  end
  if type(ends) == "table" then
    if #ends ~= 2 then
      fail(2, "opts.ends has %d elements, expected 2 (first, last)", #ends)
    end
    spec.ends = {}
    spec.ends[1], names[2] = resolve_end(ends[1], 1, "first", points,
                                         lengths_of)
    spec.ends[2], names[3] = resolve_end(ends[2], 2, "last", points,
                                         lengths_of)
  else
    spec.ends = ends
  end
  spec._names = names

  local ok, s = pcall(core.fit, points, spec)
  if not ok then raise(s) end
  return s
end

spline.fit = fit

return spline
