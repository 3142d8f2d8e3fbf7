--- spline: piecewise cubic splines in Hermite (Ferguson) form.
-- The C core (`spline.core`) fits and evaluates; this file turns the
-- scripted parts of the options -- parameterisation functions, end
-- condition functions, preset names -- into plain data before the core is
-- called, so user code never runs inside a C call. It also owns the method
-- table every spline uses: the C methods plus the ones written in Lua.
-- See docs/lua.md.

local core = require "spline.core"
local presets = require "spline.presets"
local frames = require "spline.frames"
local cut = require "spline.cut"
local recipe = require "spline.recipe"
local edit = require "spline.edit"
local blame = require "spline.blame"
local smooth = require "spline.smooth"

local spline = {
  _VERSION = core._VERSION,
  blend = core.blend,
  array = core.array,        -- compact arrays of doubles for batches
  linspace = core.linspace,
  ends = presets.ends,       -- scripted end conditions, by name
  params = presets.params,   -- scripted parameterisations, by name
}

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

local function copy(t)
  local c = {}
  for k, v in pairs(t) do c[k] = v end
  return c
end

--- How a fit's errors read: spline.fit's own arguments, or (for the fresh
-- fit of a scripted edit) every error as that edit's argument.
local FIT = { name = "fit", points = 1, opts = 2 }

-- A param given by name: a built-in goes to the core, a preset is a
-- function.
local function resolve_param(param, who)
  if type(param) ~= "string" or BUILTIN_PARAM[param] then return param end
  local f = spline.params[param]
  if type(f) ~= "function" then
    blame.fail(who, "opts", "opts.param: unknown parameterisation '%s' "
               .. "(chord, uniform, centripetal, a number, an array, a "
               .. "function, or one of spline.params: %s)", param,
               names_of(spline.params))
  end
  return f, param
end

-- The segment lengths from a user's function f(p, q, k).
local function scripted_lengths(points, f, who)
  local lengths = {}
  for k = 1, #points - 1 do
    local h = f(points[k], points[k + 1], k)
    if type(h) ~= "number" or not (h > 0) or h == math.huge then
      blame.fail(who, "opts", "opts.param function returned %s for segment "
                 .. "%d, expected a positive finite number", tostring(h), k)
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
    local f = spline.ends[e]
    if type(f) ~= "function" then
      blame.fail(who, "opts", "opts.ends[%d]: unknown end condition '%s' "
                 .. "(natural, notaknot, {tangent = v}, {second = v}, a "
                 .. "function, or one of spline.ends: %s)", i, e,
                 names_of(spline.ends))
    end
    e, name = f, e
  end
  if type(e) ~= "function" then return e, nil end
  local a, b, r = e(side, points, lengths_of())
  if type(a) ~= "number" or type(b) ~= "number"
      or (type(r) ~= "number" and type(r) ~= "table") then
    blame.fail(who, "opts", "opts.ends[%d] function returned %s, %s, %s; "
               .. "expected numbers a, b and a point r", i, tostring(a),
               tostring(b), tostring(r))
  end
  return { a = a, b = b, r = r }, name or "function"
end

-- The tangents of a scripted rule f(points, knots): n tangents, and
-- optionally n arriving ones.
local function scripted_tangents(f, points, knots_of, who)
  local out, arriving = f(points, knots_of())
  for i = 1, 2 do
    local t = i == 1 and out or arriving
    if i == 1 or t ~= nil then
      if type(t) ~= "table" then
        blame.fail(who, "opts", "opts.tangents function returned %s, "
                   .. "expected an array of %d tangents", tostring(t),
                   #points)
      end
      if #t ~= #points then
        blame.fail(who, "opts", "opts.tangents function returned %d "
                   .. "tangents, expected %d", #t, #points)
      end
    end
  end
  return out, arriving
end

-- A protected call of a core function whose errors already read as they
-- should: raised again at the caller of the entry point.
local function call_core(f, ...)
  local ok, v = pcall(f, ...)
  if not ok then blame.raise(v) end
  return v
end

-- The fit behind spline.fit and behind every scripted edit: the scripted
-- pieces run, then the core fits plain data. Returns the spline and
-- whether anything was scripted.
local function build(points, opts, who)
  if type(points) ~= "table" then
    blame.fail(who, "points", "table of points expected, got %s",
               type(points))
  end
  if opts == nil then opts = {} end
  if type(opts) ~= "table" then
    blame.fail(who, "opts", "table of options expected, got %s", type(opts))
  end
  local spec = copy(opts)
  local names = {}
  local scripted = false
  local param, pname = resolve_param(opts.param, who)
  if opts.knots == nil and type(param) == "function" then
    spec.param, names[1] = scripted_lengths(points, param, who),
                           pname or "function"
    scripted = true
  else
    spec.param, names[1] = param, pname
  end
  local as = who ~= FIT and who.name or nil  -- core errors as the edit's

  local knots  -- computed once, only if a scripted piece asks
  local function knots_of()
    if not knots then
      knots = call_core(core.knots, points,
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
    blame.fail(who, "opts", "opts.ends: the %s rule makes its own end "
               .. "tangents; only ends = 'periodic' applies",
               type(rule) == "string" and rule or "given")
  end
  if type(rule) == "function" then
    spec.tangents, spec.tangents_in = scripted_tangents(rule, points,
                                                        knots_of, who)
    names[4], scripted = "function", true
  end

  local ends = opts.ends
  if type(ends) == "string" and not BUILTIN_END[ends]
      and not CLOSING_END[ends] then
    ends = { ends, ends }  -- a preset for both ends
  end
  if type(ends) == "table" then
    if #ends ~= 2 then
      blame.fail(who, "opts", "opts.ends has %d elements, expected 2 "
                 .. "(first, last)", #ends)
    end
    spec.ends = {}
    spec.ends[1], names[2] = resolve_end(ends[1], 1, "first", points,
                                         lengths_of, who)
    spec.ends[2], names[3] = resolve_end(ends[2], 2, "last", points,
                                         lengths_of, who)
    scripted = scripted or names[2] ~= nil or names[3] ~= nil
  end
  spec._names = names

  return call_core(core.fit, points, spec, as, as and who.opts), scripted
end

--- Fit a spline through `points`; see docs/lua.md for every option.
local function fit(points, opts)
  local s, scripted = build(points, opts, FIT)
  if scripted then edit.remember(s, opts) end
  return s
end
blame.entry(fit)

spline.fit = fit
edit.build = build

--- The smoothing spline of measured points; see docs/lua.md. Its param is
-- resolved as a fit's (names, presets, functions).
spline.smooth = smooth.entry(function(points, param, who)
  local p = resolve_param(param, who)
  if type(p) == "function" then return scripted_lengths(points, p, who) end
  return p
end)

--- The text of a spline's recipe (versioned; docs/lua.md).
spline.dump = recipe.dump

--- The spline a recipe's text describes. Never runs code from the text.
local function load(text)
  local r = recipe.parse(text)
  return fit(r.points, r)
end
blame.entry(load)
spline.load = load

--- A view of s by arc length: view:eval(distance) is the point that far
-- along the curve from its start, for moving at constant speed (a camera,
-- a game object at v units per second). On a closed curve distances wrap;
-- on an open one they must lie in [0, view:length()].
local View = {}
View.__index = View

--- The parameter t at distance d.
function View:t(d)
  if self.closed then d = d % self.total end
  return self.s:at_length(d)
end

function View:length() return self.total end

function View:eval(d) return self.s:eval(self:t(d)) end

--- The unit tangent at distance d: the direction of motion.
function View:direction(d)
  local v = { self.s:deriv(self:t(d)) }
  local len = 0
  for i = 1, #v do len = len + v[i] * v[i] end
  len = math.sqrt(len)
  for i = 1, #v do v[i] = v[i] / len end
  return table.unpack(v)
end

--- Every spline's methods: the C ones, the Lua ones below, and the edits
-- that know scripted fits. Add a function here to give all splines a new
-- method.
local methods = copy(core.methods)
methods.by_length = function(s)
  return setmetatable({ s = s, total = s:length(), closed = s:closed() },
                      View)
end
methods.frenet = frames.frenet
methods.frames = frames.frames
methods.flatten = cut.flatten
methods.split = function(s, t) return cut.split(s, t, fit) end
for _, name in ipairs { "set", "insert", "remove", "append" } do
  methods[name] = edit.method(name, core.methods[name])
end
spline.methods = methods
core.set_methods(methods)

return spline
