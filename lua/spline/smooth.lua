--- spline.smooth: the cubic smoothing spline of measured points (a mouse
-- or touch trail, a sensor log), with lambda given, chosen by generalised
-- cross-validation, or chosen to leave a given residual (docs/lua.md). The
-- option table is checked key by key, a scripted parameterisation runs
-- here as for a fit, and the core (core.smooth) does the rest. The result
-- is an ordinary spline object; s:smoothing() says what was chosen.
local core = require "spline.core"
local blame = require "spline.blame"
local keys = require "spline.keys"

local smooth = {}

local OPTIONS = { "weights", "lambda", "residual", "param", "knots", "ends",
                  "extrapolate" }
local WHO = { name = "smooth", points = 1, opts = 2 }

--- The public function, with resolve(points, param, who): the core's value
-- for opts.param (a name, a number, or the lengths a scripted
-- parameterisation gives), from the fit's own resolution.
function smooth.entry(resolve)
  local function f(points, opts)
    if type(points) ~= "table" then
      blame.fail(WHO, "points", "table of points expected, got %s",
                 type(points))
    end
    if opts == nil then opts = {} end
    if type(opts) ~= "table" then
      blame.fail(WHO, "opts", "table of options expected, got %s",
                 type(opts))
    end
    keys.check(opts, OPTIONS, WHO)
    local ends = opts.ends
    if ends ~= nil and ends ~= "natural" and ends ~= "periodic" then
      blame.fail(WHO, "opts", "opts.ends: smoothing takes 'natural' (the "
                 .. "default) or 'periodic', got %s", type(ends) == "string"
                 and ("'" .. ends .. "'") or type(ends))
    end
    local spec = {}
    for k, v in pairs(opts) do spec[k] = v end
    if opts.knots == nil then spec.param = resolve(points, opts.param, WHO) end
    local ok, s = pcall(core.smooth, points, spec)
    if not ok then blame.raise(s) end
    return s
  end
  return blame.entry(f)
end

return smooth
