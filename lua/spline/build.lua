--- Building spline objects: the fit behind spline.fit, spline.smooth's
-- parameterisation, and the fresh fit of every scripted edit
-- (lua/spline/edit.lua). The scripted parts of the options --
-- parameterisation functions, end condition functions, preset names --
-- become plain data here before the core is called, so user code never
-- runs inside a C call.
local core = require "spline.core"
local presets = require "spline.presets"
local blame = require "spline.blame"
local util = require "spline.util"

local copy, rawlen = util.copy, util.rawlen

local build = {}

-- The names the core gives whole: parameterisations that need no data,
-- end kinds without a value, and those that close the curve.
local BUILTIN_PARAM, BUILTIN_END, CLOSING_END = {}, {}, {}
for _, name in ipairs(core.params) do
  if name ~= "alpha" and name ~= "lengths" and name ~= "knots" then
    BUILTIN_PARAM[name] = true
  end
end
for name, e in pairs(core.ends) do
  if e.both then CLOSING_END[name] = true
  elseif not e.key then BUILTIN_END[name] = true end
end

local function names_of(t)
  local list = {}
  for k in pairs(t) do list[#list + 1] = k end
  table.sort(list)
  return table.concat(list, ", ")
end

-- A value as an error message shows what a scripted function returned:
-- numbers and nil as themselves, anything else by its type.
local function shown(v)
  if v == nil or type(v) == "number" or type(v) == "boolean" then
    return tostring(v)
  end
  if type(v) == "string" then return ("a string (%q)"):format(v) end
  return "a " .. type(v)
end

-- The points table read raw (as the core reads it: no __index, no __len),
-- for the Lua layer's own loops; scripted functions get the table itself.
local function raw_points(points)
  local c = {}
  for i = 1, rawlen(points) do c[i] = rawget(points, i) end
  return c
end

-- The fields of the errors about options (blame.fail_at).
local PARAM = { field = "param", subject = "opts.param" }
local ENDS = { field = "ends", subject = "opts.ends" }
local TANGENTS = { field = "tangents", subject = "opts.tangents" }
local function end_at(i)
  return { field = "ends", item = "end", index = i,
           subject = "opts.ends[" .. i .. "]" }
end

--- How a fit's errors read: spline.fit's own arguments, or (for the fresh
-- fit of a scripted edit) every error as that edit's argument.
local FIT = { name = "fit", points = 1, opts = 2 }
build.FIT = FIT

-- A param given by name: a built-in goes to the core, a preset is a
-- function.
local function resolve_param(param, who)
  if type(param) ~= "string" or BUILTIN_PARAM[param] then return param end
  local f = presets.params[param]
  if type(f) ~= "function" then
    blame.fail_at(who, "opts", PARAM, "opts.param: unknown "
                  .. "parameterisation '%s' (chord, uniform, centripetal, a "
                  .. "number, an array, a function, or one of spline.params: "
                  .. "%s)", param, names_of(presets.params))
  end
  return f, param
end

-- The segment lengths from a user's function f(p, q, k).
local function scripted_lengths(points, f, who)
  local lengths = {}
  for k = 1, #points - 1 do
    local h = f(points[k], points[k + 1], k)
    if type(h) ~= "number" or not (h > 0) or h == math.huge then
      blame.fail_at(who, "opts", { field = "param", subject = "opts.param",
                                   item = "segment", index = k, value = h },
                    "opts.param function returned %s for segment %d, "
                    .. "expected a positive finite number", shown(h), k)
    end
    lengths[k] = h
  end
  return lengths
end

-- One end given by name or function, as the core's data: a name, a
-- {tangent/second = v} table, or the row {a = , b = , r = }.
local function resolve_end(e, i, side, points, lengths_of, who)
  local name
  if type(e) == "string" and not BUILTIN_END[e] and not CLOSING_END[e] then
    local f = presets.ends[e]
    if type(f) ~= "function" then
      blame.fail_at(who, "opts", end_at(i), "opts.ends[%d]: unknown end "
                    .. "condition '%s' (natural, notaknot, {tangent = v}, "
                    .. "{second = v}, a function, or one of spline.ends: %s)",
                    i, e, names_of(presets.ends))
    end
    e, name = f, e
  end
  if type(e) ~= "function" then return e, nil end
  local a, b, r = e(side, points, lengths_of())
  if type(a) ~= "number" or type(b) ~= "number"
      or (type(r) ~= "number" and type(r) ~= "table") then
    blame.fail_at(who, "opts", end_at(i), "opts.ends[%d] function returned "
                  .. "%s, %s, %s; expected numbers a, b and a point r", i,
                  shown(a), shown(b), shown(r))
  end
  return { a = a, b = b, r = r }, name or "function"
end

-- The tangents of a scripted rule f(points, knots): n tangents, and
-- optionally n arriving ones (n the raw count of the points).
local function scripted_tangents(f, points, n, knots_of, who)
  local out, arriving = f(points, knots_of())
  for i = 1, 2 do
    local t = i == 1 and out or arriving
    if i == 1 or t ~= nil then
      if type(t) ~= "table" then
        blame.fail_at(who, "opts", TANGENTS, "opts.tangents function "
                      .. "returned %s, expected an array of %d tangents",
                      shown(t), n)
      end
      if rawlen(t) ~= n then
        blame.fail_at(who, "opts", TANGENTS, "opts.tangents function "
                      .. "returned %d tangents, expected %d", rawlen(t), n)
      end
    end
  end
  return out, arriving
end

-- The points and options of an entry point (fit, smooth, an edit's
-- refit) checked for their types; a plain copy of the options as Lua
-- reads them (their own keys, and the defaults an __index gives:
-- core.read_options), read raw from here on.
function build.arguments(points, opts, who)
  if type(points) ~= "table" then
    blame.fail(who, "points", "table of points expected, got %s",
               type(points))
  end
  if opts == nil then opts = {} end
  if type(opts) ~= "table" then
    blame.fail(who, "opts", "table of options expected, got %s", type(opts))
  end
  return core.read_options(opts, who.name == "smooth" and "smooth" or "fit")
end

--- The fit behind spline.fit and behind every scripted edit: the scripted
-- pieces run, then the core fits plain data. Returns the spline, whether
-- anything was scripted, and the options as read (for the edits).
function build.spline(points, opts, who)
  if type(points) == "table" and type(rawget(points, "fit")) == "function"
  then  -- the module itself: spline:fit(points)
    blame.fail(who, "points", "called as spline:fit(...); use "
               .. "spline.fit(points [, opts]), with a dot")
  end
  opts = build.arguments(points, opts, who)
  if opts.points ~= nil then  -- s:recipe() given back whole
    if opts.points ~= points then
      blame.fail_at(who, "opts", { field = "points" }, "unknown option "
                    .. "'points' (the points are the first argument)")
    end
    opts.points = nil
  end
  blame.call(core.check_options, opts, who.name, who.opts)  -- before any runs
  local spec = copy(opts)
  local names = {}
  local scripted = false
  local param, pname = resolve_param(opts.param, who)
  if opts.knots == nil and type(param) == "function" then
    -- the points as the core reads them (no metamethods), copied only for
    -- a script: a copy on every fit cost a 1e6-point fit about 12%
    spec.param, names[1] = scripted_lengths(raw_points(points), param, who),
                           pname or "function"
    scripted = true
  else
    spec.param, names[1] = param, pname
  end
  local as = who ~= FIT and who.name or nil  -- core errors as the edit's

  local knots  -- computed once, only if a scripted piece asks
  local function knots_of()
    if not knots then
      knots = blame.call(core.knots, points,
                         { param = spec.param, knots = spec.knots }, as,
                         as and who.opts)
    end
    return knots
  end
  local function lengths_of()
    local k, lengths = knots_of(), {}
    for i = 1, #k - 1 do lengths[i] = k[i + 1] - k[i] end
    return lengths
  end

  local rule = opts.tangents
  local own = type(rule) ~= "string" or (core.rules[rule] or {}).own_ends
  if rule ~= nil and own and opts.ends ~= nil and opts.ends ~= "periodic" then
    blame.fail_at(who, "opts", ENDS, "opts.ends: the %s rule makes its own "
                  .. "end tangents: only periodic ends apply (got %s)",
                  type(rule) == "string" and rule or "given",
                  type(opts.ends) == "string" and opts.ends or "a table")
  end
  if type(rule) == "function" then
    spec.tangents, spec.tangents_in = scripted_tangents(rule, points,
                                                        rawlen(points),
                                                        knots_of, who)
    names[4], scripted = "function", true
  end

  local ends = opts.ends
  if type(ends) == "string" and not BUILTIN_END[ends]
      and not CLOSING_END[ends] then
    ends = { ends, ends }  -- a preset for both ends
  end
  if type(ends) == "table" then
    ends = copy(ends)
    if rawlen(ends) ~= 2 then
      blame.fail_at(who, "opts", ENDS, "opts.ends has %d elements, "
                    .. "expected 2 (first, last)", rawlen(ends))
    end
    spec.ends = {}
    spec.ends[1], names[2] = resolve_end(ends[1], 1, "first", points,
                                         lengths_of, who)
    spec.ends[2], names[3] = resolve_end(ends[2], 2, "last", points,
                                         lengths_of, who)
    scripted = scripted or names[2] ~= nil or names[3] ~= nil
  end
  spec._names = names

  return blame.call(core.fit, points, spec, as, as and who.opts), scripted,
         opts
end

--- opts.param of spline.smooth as the core takes it: a name, a number, or
-- the lengths a scripted parameterisation gives (resolved as a fit's).
function build.smooth_param(points, param, who)
  local p = resolve_param(param, who)
  if type(p) == "function" then
    return scripted_lengths(raw_points(points), p, who)  -- as the core reads
  end
  return p
end

return build
