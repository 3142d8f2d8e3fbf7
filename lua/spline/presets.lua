--- Named end conditions and parameterisations, written in Lua.
-- Each one is exactly what a user would write: copy one to make your own,
-- and register it by name with `spline.ends.NAME = f` or
-- `spline.params.NAME = f`.
--
-- An end condition is `function(side, points, lengths)` returning `a, b, r`
-- for the row `a * P'_end + b * P'_neighbour = r` (docs/math.md, "End
-- conditions"). A parameterisation is `function(p, q, k)` returning the
-- parameter length of segment k, from point p to point q.

local presets = { ends = {}, params = {} }

-- A point as an array of coordinates (1-D points may be plain numbers).
local function coords(p)
  if type(p) == "number" then return { p } end
  return p
end

-- The divided difference (points[j] - points[i]) / h, coordinate-wise.
local function dd(points, i, j, h)
  local p, q, r = coords(points[i]), coords(points[j]), {}
  for c = 1, #p do r[c] = (q[c] - p[c]) / h end
  return r
end

-- The end segment's and its neighbour's lengths and divided differences,
-- walking inwards from the given side (so one formula serves both ends).
local function end_data(side, points, lengths)
  local n = #points
  if side == "first" then
    return lengths[1], lengths[2], dd(points, 1, 2, lengths[1]),
           n > 2 and dd(points, 2, 3, lengths[2])
  end
  return lengths[n - 1], lengths[n - 2], dd(points, n - 1, n, lengths[n - 1]),
         n > 2 and dd(points, n - 2, n - 1, lengths[n - 2])
end

--- Bessel end: the tangent of the parabola through the three end points,
-- P'_1 = ((2 h1 + h2) D1 - h1 D2) / (h1 + h2). With two points: the chord.
function presets.ends.bessel(side, points, lengths)
  local h1, h2, D1, D2 = end_data(side, points, lengths)
  if not D2 then return 1, 0, D1 end
  local r = {}
  for c = 1, #D1 do
    r[c] = ((2 * h1 + h2) * D1[c] - h1 * D2[c]) / (h1 + h2)
  end
  return 1, 0, r
end

--- Parabolic run-out: the end segment is a parabola, P''_1 = P''_2, which
-- in tangents is P'_1 + P'_2 = 2 D1 (the same at the last end).
function presets.ends.parabolic(side, points, lengths)
  local _, _, D1 = end_data(side, points, lengths)
  local r = {}
  for c = 1, #D1 do r[c] = 2 * D1[c] end
  return 1, 1, r
end

--- Manhattan length: the sum of the absolute coordinate differences.
function presets.params.manhattan(p, q)
  p, q = coords(p), coords(q)
  local s = 0
  for c = 1, #p do s = s + math.abs(q[c] - p[c]) end
  return s
end

return presets
