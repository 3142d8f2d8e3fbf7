--- spline: piecewise cubic splines in Hermite (Ferguson) form.
-- The C core (`spline.core`) fits and evaluates; lua/spline/build.lua
-- turns the scripted parts of the options into plain data first. This
-- file gathers the module's functions and owns the method table every
-- spline uses: the C methods plus the ones written in Lua. See
-- docs/lua.md.

local core = require "spline.core"
local presets = require "spline.presets"
local frames = require "spline.frames"
local recipe = require "spline.recipe"
local edit = require "spline.edit"
local blame = require "spline.blame"
local build = require "spline.build"
local util = require "spline.util"
local by_length = require "spline.by_length"
local smooth = require "spline.smooth"
local rotations = require "spline.rotations"
local svgpath = require "spline.svgpath"
local godot = require "spline.godot"
local keys = require "spline.keys"

local spline = {
  _VERSION = core._VERSION,
  blend = core.blend,
  array = core.array,        -- compact arrays of doubles for batches
  linspace = core.linspace,
  ends = presets.ends,       -- scripted end conditions, by name
  keys = keys.new,           -- keyframe curves (lua/spline/keys.lua)
  params = presets.params,   -- scripted parameterisations, by name
  profile = require "spline.profile",  -- profiles for s:sweep
  sweep_arrays = require("spline.sweep").arrays,  -- its buffers, LuaJIT
}

--- Fit a spline through `points`; see docs/lua.md for every option.
local function fit(points, opts)
  local s, scripted, read = build.spline(points, opts, build.FIT)
  if scripted then edit.remember(s, read) end
  return s
end

spline.fit = fit

--- Whether v is one of the module's error values (docs/lua.md, "Errors").
spline.is_error = blame.is_error

--- The smoothing spline of measured points; see docs/lua.md.
spline.smooth = smooth.smooth

--- The spline tracing Bezier segments, and splines from SVG path data
-- or Godot's curves (docs/lua.md: "Bezier control points", "SVG path
-- data", "Godot curves").
function spline.from_bezier(segments, opts)
  return blame.call(core.from_bezier, segments, opts)
end
spline.svg_path = svgpath.reader(spline.from_bezier)
spline.from_godot = godot.reader(spline.from_bezier)

--- The text of a spline's recipe (versioned; docs/lua.md).
spline.dump = recipe.dump

--- The spline a recipe's text describes. Never runs code from the text.
local function load(text)
  if rotations.is_recipe(text) then local r = rotations.load(text) return r end
  if keys.is_text(text) then return keys.load(text) end
  local r = recipe.parse(text)
  return fit(r.points, r)
end
spline.load = load

--- Every spline's methods: the C ones and the Lua ones below. Add a
-- function here to give all splines a new method.
local methods = util.copy(core.methods)
methods.by_length = by_length
methods.frenet = frames.frenet
methods.svg_path = svgpath.method
methods.godot = godot.method
spline.methods = methods
-- under LuaJIT, the per-frame methods through the FFI (lua/spline/ffi.lua)
spline.ffi = require("spline.ffi").install(core, methods)
-- rotation splines, spline.quat, and their recipes
spline.rotations, spline.quat = rotations.new, core.quat
spline.dump = rotations.dump_with(spline.dump)
-- splines with scripted pieces: the same methods, but edits that refit
local scripted = setmetatable({}, { __index = methods })
for _, name in ipairs { "set", "insert", "remove", "append" } do
  scripted[name] = edit.method(name)
end
core.set_methods(methods, scripted)

return spline
