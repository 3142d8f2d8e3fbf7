-- sweep.lua: the pictures of docs/lua.md's sweeps, drawn from s:sweep's
-- meshes: a tube along a helix, a banked road with kerbs, a fluted horn
-- that tapers and twists. Each is a projection of its triangles, far ones
-- first, shaded by their normals (Lambert, one light), as SVG.
--   lua5.4 examples/sweep.lua OUTDIR   (make pictures renders the PNGs)
local spline = require "spline"

local out = arg[1] or "."

local function dot(a, b) return a[1] * b[1] + a[2] * b[2] + a[3] * b[3] end
local function unit(a)
  local n = math.sqrt(dot(a, a))
  return { a[1] / n, a[2] / n, a[3] / n }
end

-- The view: azimuth and elevation in degrees; right, up and towards the
-- viewer as unit vectors.
local function view(az, el)
  local a, e = math.rad(az), math.rad(el)
  local back = { math.cos(e) * math.cos(a), math.cos(e) * math.sin(a),
                 math.sin(e) }
  local right = unit({ -math.sin(a), math.cos(a), 0 })
  local up = { back[2] * right[3] - back[3] * right[2],
               back[3] * right[1] - back[1] * right[3],
               back[1] * right[2] - back[2] * right[1] }
  return right, up, back
end

-- The triangles of P, N, I as SVG polygons, width w: colour rgb shaded by
-- the light; two_sided: an open surface, lit on either side.
local function svg(P, N, I, w, rgb, az, el, two_sided)
  local right, up, back = view(az, el)
  local light = unit({ 0.3, -0.5, 1 })
  local xs, ys = {}, {}
  local lo = { math.huge, math.huge }
  local hi = { -math.huge, -math.huge }
  for i, p in ipairs(P) do
    xs[i], ys[i] = dot(p, right), -dot(p, up)
    lo[1], hi[1] = math.min(lo[1], xs[i]), math.max(hi[1], xs[i])
    lo[2], hi[2] = math.min(lo[2], ys[i]), math.max(hi[2], ys[i])
  end
  local k = (w - 20) / (hi[1] - lo[1])
  local h = math.floor((hi[2] - lo[2]) * k + 20)
  local tris = {}
  for t = 1, #I, 3 do
    local a, b, c = I[t], I[t + 1], I[t + 2]
    local n = unit({ N[a][1] + N[b][1] + N[c][1], N[a][2] + N[b][2] + N[c][2],
                     N[a][3] + N[b][3] + N[c][3] })
    local facing = dot(n, back)
    if two_sided or facing > 0 then
      local lit = dot(n, light)
      if two_sided and facing < 0 then lit = -lit end
      tris[#tris + 1] = { a, b, c, 0.25 + 0.75 * math.max(0, lit),
                          (dot(P[a], back) + dot(P[b], back) + dot(P[c], back)) / 3 }
    end
  end
  table.sort(tris, function(u, v) return u[5] < v[5] end)
  local parts = { ('<svg xmlns="http://www.w3.org/2000/svg" width="%d" '
                   .. 'height="%d" viewBox="0 0 %d %d">\n'):format(w, h, w, h),
                  ('<rect width="%d" height="%d" fill="#ffffff"/>\n'):format(w, h) }
  local function xy(i)
    return ("%.1f,%.1f"):format(10 + (xs[i] - lo[1]) * k,
                                10 + (ys[i] - lo[2]) * k)
  end
  for _, t in ipairs(tris) do
    local col = ("#%02x%02x%02x"):format(math.floor(rgb[1] * t[4]),
                                         math.floor(rgb[2] * t[4]),
                                         math.floor(rgb[3] * t[4]))
    parts[#parts + 1] = ('<polygon points="%s %s %s" fill="%s" stroke="%s" '
                         .. 'stroke-width="0.4"/>\n'):format(xy(t[1]), xy(t[2]),
                                                            xy(t[3]), col, col)
  end
  parts[#parts + 1] = "</svg>\n"
  return table.concat(parts)
end

local function write(name, text)
  local f = assert(io.open(out .. "/" .. name, "w"))
  f:write(text)
  f:close()
end

-- A tube along a helix: 16 sides, capped.
do
  local pts = {}
  for i = 0, 24 do
    local a = i * 0.5
    pts[#pts + 1] = { 3 * math.cos(a), 3 * math.sin(a), 0.5 * a }
  end
  local s = spline.fit(pts)
  local P, N, _, I = s:sweep(spline.profile.circle(0.5, 16), 2e-2)
  write("sweep_tube.svg", svg(P, N, I, 520, { 70, 130, 220 }, 20, 25))
end

-- A road with kerbs over a hill, banked into its bends (up, then a roll):
-- the profile right to left, so that its normals face up.
do
  local s = spline.fit({ { 0, 0, 0 }, { 12, 2, 1.5 }, { 20, 12, 3 },
                         { 12, 22, 1.5 }, { 0, 20, 0 } })
  local kerb = { { 2.5, 0.4 }, { 2, 0.4 }, { 2, 0.4 }, { 2, 0 }, { 2, 0 },
                 { -2, 0 }, { -2, 0 }, { -2, 0.4 }, { -2, 0.4 },
                 { -2.5, 0.4 } }
  local P, N, _, I = s:sweep(kerb, 2e-2, { up = { 0, 0, 1 } })
  write("sweep_road.svg", svg(P, N, I, 520, { 160, 160, 150 }, -60, 35, true))
end

-- A fluted horn: twelve flutes, tapering to a tenth and twisting as it
-- curls.
do
  local s = spline.fit({ { 0, 0, 0 }, { 6, 0, 1 }, { 10, 3, 3 }, { 11, 7, 5 },
                         { 9, 9, 6 } })
  local L = s:length()
  local flutes = {}
  for i = 0, 72 do
    local a = 2 * math.pi * (i % 72) / 72
    local r = 1.6 * (1 + 0.08 * math.cos(12 * a))
    flutes[#flutes + 1] = { r * math.cos(a), r * math.sin(a) }
  end
  local P, N, _, I = s:sweep(flutes, 2e-2, {
    twist = 1.5 / L, scale = function(l) return 1 - 0.9 * l / L end })
  write("sweep_horn.svg", svg(P, N, I, 520, { 210, 160, 60 }, -35, 20))
end
