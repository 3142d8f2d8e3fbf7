--- The plot command's smoothing: `--smooth` (lambda by GCV), `--cv`
-- (leave-one-out cross-validation), `--lambda L` or `--dof K` smooth the
-- data with spline.smooth instead of fitting them (knots that repeat are
-- pooled), and the picture shows the data points, the smoothed curve and
-- what the smoothing chose, in the panel's title.
local spline = require "spline"
local svg = require "spline.draw.svg"
local fail = require "spline.cli.fail"

local smoothing = {}

--- The flags, in the order help lists them, and their descriptions.
smoothing.KEYS = { "smooth", "cv", "lambda", "dof" }
smoothing.OPTIONS = {
  smooth = { examples = { "--smooth" },
    help = "Smooth the data instead of fitting them: the cubic smoothing "
           .. "spline, lambda chosen by generalised cross-validation; data "
           .. "points at one knot (--knots-col with repeated values) are "
           .. "pooled. Draws the data, the smoothed curve and the choice." },
  cv = { examples = { "--cv" },
    help = "Smooth, lambda chosen by ordinary leave-one-out "
           .. "cross-validation." },
  lambda = { arg = "L", examples = { "--lambda 0.5" },
    help = "Smooth with this lambda (a number >= 0; 0 interpolates the "
           .. "means of repeated knots)." },
  dof = { arg = "K", examples = { "--dof 12" },
    help = "Smooth to K degrees of freedom (tr A: 2 < K <= the distinct "
           .. "knots)." },
}

--- Whether the command line asks for a smoothing.
function smoothing.wanted(r)
  for _, k in ipairs(smoothing.KEYS) do
    if r[k] ~= nil then return true end
  end
  return false
end

-- The options spline.smooth takes from the flags, added to opts (the fit's
-- from the command line and the data, no tangent rule): at most one of
-- --lambda, --dof and --cv, whose values are numbers.
local function smooth_opts(r, opts)
  for _, k in ipairs { "tangents", "tension", "continuity", "bias" } do
    if opts[k] ~= nil then
      fail.usage("--%s does not go with smoothing, which makes the c2 "
                 .. "spline", k)
    end
  end
  local given = {}
  for _, k in ipairs { "lambda", "dof", "cv" } do
    if r[k] ~= nil then given[#given + 1] = "--" .. k end
  end
  if #given > 1 then
    fail.usage("%s exclude each other: give one, or --smooth for GCV",
               table.concat(given, " and "))
  end
  for _, k in ipairs { "lambda", "dof" } do
    if r[k] ~= nil then
      local v = tonumber(r[k])
      if v == nil or v ~= v or v == math.huge or v == -math.huge then
        fail.usage("--%s: expected a finite number, got '%s'", k, r[k])
      end
      opts[k] = v
    end
  end
  if r.cv then opts.criterion = "cv" end
  return opts
end

-- What a panel draws of the data: markers at the observations, in the
-- coordinates of the curve's picture (a 1-D smoothing's as its graph, at
-- each observation's knot), and no line.
local function data_view(d, opts)
  local pts, lo, hi = {}, {}, {}
  for i, p in ipairs(d.points) do
    if d.dim == 1 then
      p = { opts.knots and opts.knots[i] or i - 1, p }
    end
    pts[i] = p
    for j = 1, #p do
      lo[j] = math.min(lo[j] or p[j], p[j])
      hi[j] = math.max(hi[j] or p[j], p[j])
    end
  end
  return {
    bounds = function() return lo, hi end,
    points = function() return pts end,
  }
end

-- How lambda was chosen, by what s:smoothing() names its criterion.
local HOW = { gcv = "by GCV", cv = "by CV", dof = "for the dof",
              lambda = "given", residual = "for the residual" }

-- The smoothing's report, two lines.
local function report(s, d)
  local r = s:smoothing()
  return {
    ("smoothed: lambda %.4g (%s), dof %.4g"):format(r.lambda,
                                                    HOW[r.criterion], r.dof),
    ("GCV %.4g, CV %.4g, residual %.4g; %d points at %d knots")
      :format(r.gcv, r.cv, r.residual, #d.points, #s:knots()),
  }
end

--- The SVG text of the smoothing of data d with the fit options opts
-- (knots, param, ends...) and the flags of r, titled title.
function smoothing.sheet(r, d, opts, title)
  smooth_opts(r, opts)
  local ok, s = pcall(spline.smooth, d.points, opts)
  if not ok then fail.usage("smoothing: %s", tostring(s)) end
  local panel = {
    title = report(s, d),
    curves = { { spline = s, view = data_view(d, opts), points = "#555",
                 line = false },
               { spline = s, color = svg.COLORS[1], knots = true } },
  }
  return svg.sheet { title = r.title or title, width = r.width,
                     height = r.height, panels = { panel } }
end

return smoothing
