--- The metrics of one fit, for comparing variants: every one comes from
-- the module's own methods (C), but the largest turn, which is a loop
-- over samples the module evaluates. A 1-D spline y(t) is measured as its
-- graph (t, y(t)) (lua/spline/draw/graph.lua), whose energy is its own.
--   length          the arc length (s:length)
--   energy          the bending energy, integral of |P''(t)|^2 dt (s:energy)
--   max_curvature   the largest curvature (s:max_curvature, located to
--   max_curvature_t   1e-9 in t) and its t
--   overshoot       how far the curve leaves the points' bounding box,
--                   from the exact bounds (s:bounds), in the coordinate
--                   where it leaves it most, as a fraction of the box's
--                   diagonal
--   max_turn_deg    the largest angle, in degrees, between neighbouring
--                   chords of the curve sampled at SAMPLES points per
--                   segment, evenly in t, every knot included (on a closed
--                   curve also across the joint)
local spline = require "spline"
local graph = require "spline.draw.graph"

local metrics = {}

metrics.SAMPLES = 16

--- The metrics' names, in the order of the table's columns.
metrics.NAMES = { "length", "energy", "max_curvature", "max_curvature_t",
                  "overshoot", "max_turn_deg" }

-- The bounding box of points (arrays).
local function box(points, d)
  local lo, hi = {}, {}
  for j = 1, d do lo[j], hi[j] = math.huge, -math.huge end
  for _, p in ipairs(points) do
    for j = 1, d do
      lo[j], hi[j] = math.min(lo[j], p[j]), math.max(hi[j], p[j])
    end
  end
  return lo, hi
end

local function overshoot(c)
  local d = c:dim()
  local plo, phi = box(c:points(), d)
  local lo, hi = c:bounds()
  local diag, out = 0, 0
  for j = 1, d do
    diag = diag + (phi[j] - plo[j]) ^ 2
    out = math.max(out, plo[j] - lo[j], hi[j] - phi[j])
  end
  diag = math.sqrt(diag)
  return diag > 0 and out / diag or 0
end

-- The angle in degrees between chords (ax, ay, az) and (bx, by, bz), by
-- atan2 of the cross product's norm and the dot: accurate for small and
-- large angles alike; nil when a chord has no length.
local function angle(ax, ay, az, bx, by, bz)
  local dot = ax * bx + ay * by + az * bz
  local cx, cy, cz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
  if (ax == 0 and ay == 0 and az == 0) or (bx == 0 and by == 0 and bz == 0) then
    return nil
  end
  return math.deg(math.atan(math.sqrt(cx * cx + cy * cy + cz * cz), dot))
end

-- The same for chords of any dimension (Lagrange's identity).
local function angle_nd(a, b, d)
  local aa, bb, ab = 0, 0, 0
  for j = 1, d do
    aa, bb, ab = aa + a[j] * a[j], bb + b[j] * b[j], ab + a[j] * b[j]
  end
  if aa == 0 or bb == 0 then return nil end
  return math.deg(math.atan(math.sqrt(math.max(0, aa * bb - ab * ab)), ab))
end

-- The parameters of the samples: SAMPLES per segment, every knot.
local function sample_ts(c)
  local T, m, ts = c:knots(), metrics.SAMPLES, {}
  for k = 1, #T - 1 do
    for j = 0, m - 1 do ts[#ts + 1] = T[k] + (T[k + 1] - T[k]) * (j / m) end
  end
  ts[#ts + 1] = T[#T]
  return ts
end

local function max_turn(c)
  local d = c:dim()
  local pts = c:eval(spline.array(sample_ts(c)))
  local best = 0
  if d <= 3 then  -- no table per sample: this runs 16 times per point
    local px, py, pz = pts:get(1)
    local fx, fy, fz  -- the first chord, for the joint of a closed curve
    local ax, ay, az
    pz = pz or 0
    for i = 2, #pts do
      local x, y, z = pts:get(i)
      z = z or 0
      local bx, by, bz = x - px, y - py, z - pz
      if bx ~= 0 or by ~= 0 or bz ~= 0 then
        if ax then best = math.max(best, angle(ax, ay, az, bx, by, bz)) end
        ax, ay, az = bx, by, bz
        if not fx then fx, fy, fz = bx, by, bz end
      end
      px, py, pz = x, y, z
    end
    if c:closed() and ax and fx then
      best = math.max(best, angle(ax, ay, az, fx, fy, fz))
    end
    return best
  end
  local chords, prev = {}, { pts:get(1) }
  for i = 2, #pts do
    local p, ch, len = { pts:get(i) }, {}, 0
    for j = 1, d do ch[j] = p[j] - prev[j]; len = len + ch[j] * ch[j] end
    if len > 0 then chords[#chords + 1] = ch end
    prev = p
  end
  if c:closed() then chords[#chords + 1] = chords[1] end
  for i = 2, #chords do
    best = math.max(best, angle_nd(chords[i - 1], chords[i], d) or 0)
  end
  return best
end

--- The metrics of spline s (module header), by name.
function metrics.of(s)
  local c = s:dim() == 1 and graph.of(s) or s
  local k, t = s:max_curvature()
  return { length = c:length(), energy = s:energy(), max_curvature = k,
           max_curvature_t = t, overshoot = overshoot(c),
           max_turn_deg = max_turn(c) }
end

return metrics
