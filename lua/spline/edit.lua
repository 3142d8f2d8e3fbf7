--- Edits of scripted fits. A spline fitted with a parameterisation, end
-- condition or tangent rule written in Lua cannot be edited by the core
-- alone: its scripted pieces must run again. Such a spline gets the
-- binding's second metatable (core.set_scripted), whose edit methods are
-- these: they check their arguments with the core's own checks
-- (core.check_edit: the same positions, the same errors), make a fresh fit
-- of the edited points with the same options (lua/spline/build.lua, as
-- spline.fit makes one), and give the spline the fresh fit's block
-- (core.adopt), so it keeps its identity. Edits of other splines are the
-- C methods, called directly.
local core = require "spline.core"
local blame = require "spline.blame"
local build = require "spline.build"
local util = require "spline.util"

local copy, rawlen = util.copy, util.rawlen

local edit = {}

-- The options of each scripted spline, by spline (weak: they go with it).
local scripted = setmetatable({}, { __mode = "k" })

-- The splines whose scripted edit is under way: an edit of the same
-- spline from inside it (from its parameterisation function, say) would be
-- overwritten by the enclosing one, so it is an error instead.
local busy = setmetatable({}, { __mode = "k" })

-- The argument a failed fresh fit blames, per edit.
local ARG = { set = 2, insert = 2, append = 2, remove = 1 }

--- Note that s was fitted with scripted pieces in opts.
function edit.remember(s, opts)
  core.set_scripted(s)
  local o = copy(opts)
  if type(o.param) == "table" then  -- lengths: keep them as knots
    local knots = { 0 }
    for i = 1, rawlen(o.param) do knots[i + 1] = knots[i] + o.param[i] end
    o.param, o.knots = nil, o.knots or knots
  end
  scripted[s] = o
end

-- list with v inserted at k, or with k removed (a copy); nil stays nil.
local function splice(list, op, k, v)
  if type(list) ~= "table" then return list end
  list = copy(list)
  if op == "remove" then table.remove(list, k) else table.insert(list, k, v) end
  return list
end

-- The scripted edit `name` of s with the edit's arguments.
local function refit(s, name, ...)
  local k = blame.call(core.check_edit, name, s, ...)
  local args = { ... }
  local p, extra = args[2], args[3]
  if name == "append" then p, extra = args[1], args[2] end
  extra = extra or {}
  local o, pts = copy(scripted[s]), s:points()
  local op = name == "append" and "insert" or name
  if op == "set" then
    if o.ends == "periodic" and (k == 1 or k == #pts) then
      pts[1], pts[#pts] = p, p
    else
      pts[k] = p
    end
  else
    pts = splice(pts, op, k, p)
    o.knots = splice(o.knots, op, k, extra.knot)
    o.tangents = splice(o.tangents, op, k, extra.tangent)
  end
  local fresh = build.spline(pts, o, { name = name, points = ARG[name],
                                       opts = ARG[name] })
  core.adopt(s, fresh)
  scripted[s] = o
  return s
end

-- refit, but never inside another refit of the same spline.
local function guarded(s, name, ...)
  if busy[s] then
    blame.raise(("calling '%s': the spline is being edited by an enclosing "
                 .. "call"):format(name))
  end
  busy[s] = true
  local ok, err = pcall(refit, s, name, ...)
  busy[s] = nil
  if not ok then error(err, 0) end  -- as raised: placed, or the user's own
  return s
end

--- The edit method `name` of splines with scripted pieces.
function edit.method(name)
  return function(s, ...) return guarded(s, name, ...) end
end

return edit
