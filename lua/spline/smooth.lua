--- spline.smooth: the cubic smoothing spline of measured points (a mouse
-- or touch trail, a sensor log, observations that repeat x), with lambda
-- given, chosen by generalised or leave-one-out cross-validation, or chosen
-- to leave a given residual or degrees of freedom (docs/lua.md). The
-- option table is checked key by key (by the core, as a fit's, naming the
-- key a typo meant), a scripted parameterisation runs
-- here as for a fit, and the core (core.smooth) does the rest. The result
-- is an ordinary spline object; s:smoothing() says what was chosen.
local core = require "spline.core"
local blame = require "spline.blame"
local build = require "spline.build"

local smooth = {}

local WHO = { name = "smooth", points = 1, opts = 2 }

--- spline.smooth(points [, opts]): the points and options checked as a
-- fit's (build.arguments: their types; a plain copy of opts as Lua reads
-- it), opts.param resolved as a fit's (names, presets, functions).
function smooth.smooth(points, opts)
  local spec = build.arguments(points, opts, WHO)
  blame.call(core.check_options, spec, WHO.name, WHO.opts, "smooth")
  local ends = spec.ends
  if ends ~= nil and ends ~= "natural" and ends ~= "periodic" then
    blame.fail(WHO, "opts", "opts.ends: smoothing takes 'natural' (the "
               .. "default) or 'periodic', got %s", type(ends) == "string"
               and ("'" .. ends .. "'") or type(ends))
  end
  if spec.knots == nil then
    spec.param = build.smooth_param(points, spec.param, WHO)
  end
  return blame.call(core.smooth, points, spec)
end

return smooth
