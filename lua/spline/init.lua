--- spline: piecewise cubic splines in Hermite (Ferguson) form.
-- The C core (`spline.core`) fits and evaluates; this file turns the
-- scripted parts of the options -- parameterisation functions, end
-- condition functions, preset names -- into plain data before the core is
-- called, so user code never runs inside a C call. See docs/lua.md.

local core = require "spline.core"
local presets = require "spline.presets"
local frames = require "spline.frames"
local cut = require "spline.cut"
local recipe = require "spline.recipe"

local spline = {
  _VERSION = core._VERSION,
  blend = core.blend,
  array = core.array,        -- compact arrays of doubles for batches
  linspace = core.linspace,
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

-- Raise "bad argument #n to 'fit' (msg)". (Not named arg: Lua 5.1 gives a
-- vararg function an implicit local of that name.)
local function fail(n, msg, ...)
  raise(("bad argument #%d to 'fit' (%s)"):format(n, msg:format(...)))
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

local OWN_ENDS = { akima = true, makima = true, pchip = true }

local function copy(t)
  local c = {}
  for k, v in pairs(t) do c[k] = v end
  return c
end

-- The tangents of a scripted rule f(points, knots): n tangents, and
-- optionally n arriving ones.
local function scripted_tangents(f, points, knots_of)
  local out, arriving = f(points, knots_of())
  for i = 1, 2 do
    local t = i == 1 and out or arriving
    if i == 1 or t ~= nil then
      if type(t) ~= "table" then
        fail(2, "opts.tangents function returned %s, expected an array of "
             .. "%d tangents", tostring(t), #points)
      end
      if #t ~= #points then
        fail(2, "opts.tangents function returned %d tangents, expected %d",
             #t, #points)
      end
    end
  end
  return out, arriving
end

-- Redo an edit of a scripted fit as a fresh fit of the edited points with
-- the same options (the scripted pieces run again). Called by the C edit
-- methods, which have checked the position already.
local ARGS = { set = 2, insert = 2, append = 2, remove = 1 }
local function reedit_for(points, opts)
  local rec = { points = copy(points), opts = opts }
  return function(s, op, k, p, extra)
    local pts, o = copy(rec.points), copy(rec.opts)
    extra = extra or {}
    if type(o.param) == "table" then  -- lengths: keep them as knots
      local knots = { 0 }
      for i, h in ipairs(o.param) do knots[i + 1] = knots[i] + h end
      o.param, o.knots = nil, o.knots or knots
    end
    local function splice(list, v)
      if type(list) ~= "table" then return list end
      list = copy(list)
      if op == "insert" then table.insert(list, k, v) else table.remove(list, k) end
      return list
    end
    if op == "set" then
      if o.ends == "periodic" and (k == 1 or k == #pts) then
        pts[1], pts[#pts] = p, p
      else
        pts[k] = p
      end
    else
      if op == "insert" then table.insert(pts, k, p) else table.remove(pts, k) end
      o.knots = splice(o.knots, extra.knot)
      o.tangents = splice(o.tangents, extra.tangent)
    end
    local ok, fresh = pcall(fit, pts, o)
    if not ok then
      local inner = type(fresh) == "string"
                    and fresh:match("bad argument #%d+ to 'fit' %((.*)%)$")
      if inner then
        error(("bad argument #%d to '%s' (%s)"):format(ARGS[op], op, inner), 3)
      end
      error(fresh, 0)  -- a user function's own error, unchanged
    end
    core.adopt(s, fresh)
    rec.points, rec.opts = pts, o
  end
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
  local spec = copy(opts)
  local names = {}
  local scripted = false
  local param, pname = resolve_param(opts.param)
  if opts.knots == nil and type(param) == "function" then
    spec.param, names[1] = scripted_lengths(points, param), pname or "function"
    scripted = true
  else
    spec.param, names[1] = param, pname
  end

  local knots  -- computed once, only if a scripted piece asks
  local function knots_of()
    if not knots then
      local ok, k = pcall(core.knots, points,
                          { param = spec.param, knots = spec.knots })
      if not ok then raise(k) end
      knots = k
    end
    return knots
  end
  local function lengths_of()
    local k, lengths = knots_of(), {}
    for i = 1, #k - 1 do lengths[i] = k[i + 1] - k[i] end
    return lengths
  end

  local rule = opts.tangents
  if (OWN_ENDS[rule] or type(rule) == "table" or type(rule) == "function")
      and opts.ends ~= nil and opts.ends ~= "periodic" then
    fail(2, "opts.ends: the %s rule makes its own end tangents; only ends "
         .. "= 'periodic' applies", type(rule) == "string" and rule or "given")
  end
  if type(rule) == "function" then
    spec.tangents, spec.tangents_in = scripted_tangents(rule, points, knots_of)
    names[4], scripted = "function", true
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
    scripted = scripted or names[2] ~= nil or names[3] ~= nil
  end
  spec._names = names

  local ok, s = pcall(core.fit, points, spec)
  if not ok then raise(s) end
  if scripted then core.set_reedit(s, reedit_for(points, opts)) end
  return s
end

spline.fit = fit

--- The text of a spline's recipe (versioned; docs/lua.md).
spline.dump = recipe.dump

--- The spline a recipe's text describes. Never runs code from the text.
function spline.load(text)
  local r = recipe.parse(text)
  return fit(r.points, r)
end

--- A view of s by arc length: view:eval(distance) is the point that far
-- along the curve from its start, for moving at constant speed (a camera,
-- a game object at v units per second). On a closed curve distances wrap;
-- on an open one they must lie in [0, view:length()].
local View = {}
View.__index = View

function spline.methods.by_length(s)
  return setmetatable({ s = s, total = s:length(), closed = s:closed() }, View)
end

function View:length() return self.total end

spline.methods.frenet = frames.frenet
spline.methods.frames = frames.frames
spline.methods.flatten = cut.flatten
function spline.methods.split(s, t) return cut.split(s, t, fit) end

--- The parameter t at distance d.
function View:t(d)
  if self.closed then d = d % self.total end
  return self.s:at_length(d)
end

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

return spline
