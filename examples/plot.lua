-- plot.lua: SVG pictures (no dependency) of the same points under
-- different parameterisations, end conditions and tangent rules, with
-- knots marked and tangents drawn as arrows, drawn by lua/spline/draw/svg.lua
-- (the drawing code the `spline` command uses too). Writes
-- docs/img/*.svg; `rsvg-convert` (Debian's librsvg2-bin) turns them into
-- the PNGs the README shows.
--   LUA_PATH="./lua/?.lua;./lua/?/init.lua" LUA_CPATH="./build/?.so" \
--     lua5.4 examples/plot.lua [dir]
local spline = require "spline"
local svg = require "spline.draw.svg"

local dir = arg and arg[1] or "docs/img"

-- One picture: the fits overlaid in one panel, a legend of their labels,
-- the points as black dots.
local function plot(name, title, points, fits)
  local curves = {}
  for i, f in ipairs(fits) do
    curves[i] = { spline = spline.fit(f.points or points, f.opts),
                  label = f.label, arrows = f.arrows,
                  points = i == #fits }  -- once, over every curve
  end
  local text = svg.sheet { title = title, width = 580, height = 318,
                           axes = false, panels = { { curves = curves } } }
  local file = assert(io.open(dir .. "/" .. name .. ".svg", "w"))
  file:write(text)
  file:close()
  print("wrote " .. dir .. "/" .. name .. ".svg")
end

local P = { { 0, 0 }, { 1, 1.2 }, { 1.3, 1.25 }, { 5, 0.2 }, { 5.5, 1.4 }, { 6, 3 } }

plot("params", "One set of points: uniform, chord and centripetal lengths", P, {
  { label = "uniform", opts = { param = "uniform" } },
  { label = "chord", opts = { param = "chord" } },
  { label = "centripetal", opts = { param = "centripetal" }, arrows = true },
})
plot("ends", "End conditions: natural, not-a-knot, clamped, Bessel", P, {
  { label = "natural", opts = {}, arrows = true },
  { label = "notaknot", opts = { ends = "notaknot" } },
  { label = "clamped (1,-1)", opts = { ends = { { tangent = { 1, -1 } },
                                               { tangent = { 0, 1 } } } } },
  { label = "bessel", opts = { ends = "bessel" } },
})
local loop = { { 0, 0 }, { 3, -0.5 }, { 5, 1 }, { 4, 3 }, { 1, 2.5 }, { 0, 0 } }
plot("periodic", "A closed curve: periodic ends, C2 and centripetal", loop, {
  { label = "periodic", opts = { ends = "periodic" }, arrows = true },
  { label = "centripetal", opts = { ends = "periodic", param = "centripetal" } },
})
plot("rules", "Tangent rules: c2, centripetal Catmull-Rom, KB, PCHIP", P, {
  { label = "c2", opts = {} },
  { label = "catmullrom", opts = { tangents = "catmullrom", param = "centripetal" },
    arrows = true },
  { label = "kb t=0.3 c=-0.5", opts = { tangents = "kb", tension = 0.3,
                                        continuity = -0.5 } },
  { label = "pchip", opts = { tangents = "pchip" } },
})

-- A noisy trail, a position every 30 ms or so, a little off each time
-- (as in examples/smooth.lua): through every sample, and the smoothing
-- spline, with lambda by GCV and with ten times it.
local seed, trail, times, ms = 1, {}, {}, 0
local function noise()
  seed = (seed * 1103515245 + 12345) % 2147483648
  return seed / 2147483648 - 0.5
end
for i = 1, 70 do
  trail[i] = { 10 * math.cos(ms / 400) + 1.2 * noise(),
               6 * math.sin(ms / 200) + 1.2 * noise() }
  times[i] = ms
  ms = ms + 34 + 6 * noise()
end
local gcv = spline.smooth(trail, { knots = times })
plot("smooth", "A noisy trail: through every sample, and smoothed", trail, {
  { label = "interpolated", s = spline.fit(trail, { knots = times }) },
  { label = "smoothed (GCV)", s = gcv },
  { label = "10 x lambda", s = spline.smooth(trail, {
      knots = times, lambda = 10 * gcv:smoothing().lambda }) },
})
