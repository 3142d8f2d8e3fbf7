-- plot.lua: SVG pictures (no dependency) of the same points under
-- different parameterisations, end conditions and tangent rules, with
-- knots marked and tangents drawn as arrows. Writes docs/img/*.svg;
-- `rsvg-convert` (Debian's librsvg2-bin) turns them into the PNGs the
-- README shows.
--   LUA_PATH="./lua/?.lua;./lua/?/init.lua" LUA_CPATH="./build/?.so" \
--     lua5.4 examples/plot.lua [dir]
local spline = require "spline"

local dir = arg and arg[1] or "docs/img"
local W, H, PAD = 640, 400, 30
local COLORS = { "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e" }

-- The picture frame: world box to pixels (y up).
local function frame(boxes)
  local lo, hi = { math.huge, math.huge }, { -math.huge, -math.huge }
  for _, b in ipairs(boxes) do
    for j = 1, 2 do
      lo[j], hi[j] = math.min(lo[j], b[1][j]), math.max(hi[j], b[2][j])
    end
  end
  local sx = (W - 2 * PAD) / (hi[1] - lo[1])
  local sy = (H - 2 * PAD - 40) / (hi[2] - lo[2])
  local s = math.min(sx, sy)
  return function(x, y)
    return PAD + (x - lo[1]) * s, H - PAD - (y - lo[2]) * s
  end, s
end

local function plot(name, title, points, fits)
  local boxes = {}
  for i, f in ipairs(fits) do
    local lo, hi = f.s:bounds()
    boxes[i] = { lo, hi }
  end
  local px, scale = frame(boxes)
  local out = { ('<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" '
                 .. 'viewBox="0 0 %d %d" font-family="sans-serif" font-size="13">')
                :format(W, H, W, H),
                '<rect width="100%" height="100%" fill="white"/>',
                ('<text x="%d" y="20" font-size="15">%s</text>'):format(PAD, title) }
  for i, f in ipairs(fits) do
    local color = COLORS[i]
    local d = {}
    for k, p in ipairs(f.s:flatten(0.5 / scale)) do  -- half a pixel
      local x, y = px(p[1], p[2])
      d[#d + 1] = ("%s%.2f,%.2f"):format(k == 1 and "M" or "L", x, y)
    end
    out[#out + 1] = ('<path d="%s" fill="none" stroke="%s" stroke-width="2"/>')
                    :format(table.concat(d, " "), color)
    local tangents = f.s:tangents()
    for k, p in ipairs(f.s:points()) do  -- tangents as arrows, scaled
      local v = tangents[k]
      local len = math.sqrt(v[1] ^ 2 + v[2] ^ 2)
      if len > 0 and f.arrows then
        local x0, y0 = px(p[1], p[2])
        local ax, ay = 28 * v[1] / len, -28 * v[2] / len
        out[#out + 1] = ('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" '
                         .. 'stroke="%s" stroke-width="1.5" marker-end="url(#a%d)"/>')
                        :format(x0, y0, x0 + ax, y0 + ay, color, i)
      end
    end
    out[#out + 1] = ('<defs><marker id="a%d" markerWidth="8" markerHeight="8" '
                     .. 'refX="6" refY="3" orient="auto"><path d="M0,0 L6,3 L0,6 z" '
                     .. 'fill="%s"/></marker></defs>'):format(i, color)
    out[#out + 1] = ('<text x="%d" y="%d" fill="%s">%s</text>')
                    :format(PAD + (i - 1) * 150, 40, color, f.label)
  end
  for _, p in ipairs(points) do  -- the knots: the points themselves
    local x, y = px(p[1], p[2])
    out[#out + 1] = ('<circle cx="%.1f" cy="%.1f" r="4" fill="black"/>'):format(x, y)
  end
  out[#out + 1] = "</svg>\n"
  local file = assert(io.open(dir .. "/" .. name .. ".svg", "w"))
  file:write(table.concat(out, "\n"))
  file:close()
  print("wrote " .. dir .. "/" .. name .. ".svg")
end

local P = { { 0, 0 }, { 1, 1.2 }, { 1.3, 1.25 }, { 5, 0.2 }, { 5.5, 1.4 }, { 6, 3 } }
local function fits(list)
  for _, f in ipairs(list) do f.s = spline.fit(f.points or P, f.opts) end
  return list
end

plot("params", "One set of points: uniform, chord and centripetal lengths", P, fits {
  { label = "uniform", opts = { param = "uniform" } },
  { label = "chord", opts = { param = "chord" } },
  { label = "centripetal", opts = { param = "centripetal" }, arrows = true },
})
plot("ends", "End conditions: natural, not-a-knot, clamped, Bessel", P, fits {
  { label = "natural", opts = {}, arrows = true },
  { label = "notaknot", opts = { ends = "notaknot" } },
  { label = "clamped (1,-1)", opts = { ends = { { tangent = { 1, -1 } },
                                               { tangent = { 0, 1 } } } } },
  { label = "bessel", opts = { ends = "bessel" } },
})
local loop = { { 0, 0 }, { 3, -0.5 }, { 5, 1 }, { 4, 3 }, { 1, 2.5 }, { 0, 0 } }
plot("periodic", "A closed curve: periodic ends, C2 and centripetal", loop, fits {
  { label = "periodic", points = loop, opts = { ends = "periodic" }, arrows = true },
  { label = "centripetal", points = loop, opts = { ends = "periodic",
                                                  param = "centripetal" } },
})
plot("rules", "Tangent rules: c2, centripetal Catmull-Rom, KB, PCHIP", P, fits {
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
