--- Cutting a spline: split it at t into two that trace exactly the same
-- curve, or flatten it into a polyline within a distance tolerance.
local cut = {}

-- a point of dimension d as the value spline.fit takes (number when d = 1)
local function as_point(v, d) if d == 1 then return v[1] end return v end

--- s:split(t) -> left, right: two splines with the user's knots and given
-- tangents whose segments are exactly the pieces of s on either side of t
-- (a cubic is fixed by its ends' points and tangents).
function cut.split(s, t, fit)
  local t0, t1 = s:domain()
  t = tonumber(t) or t  -- a numeric string, as the C methods take it
  if type(t) ~= "number" or not (t > t0 and t < t1) then
    error(("bad argument #1 to 'split' (t must lie inside the domain (%g, "
           .. "%g), got %s)"):format(t0, t1, tostring(t)), 2)
  end
  local d, k, tau = s:dim(), s:segment(t)
  local knots, pts = s:knots(), s:points()
  local out, arriving = s:tangents()
  arriving = arriving or out
  local p, v = as_point({ s:eval(t) }, d), as_point({ s:deriv(t) }, d)
  local L = { pts = {}, knots = {}, out = {}, arr = {} }
  local R = { pts = {}, knots = {}, out = {}, arr = {} }
  local function add(side, i, point, knot, o, a)
    side.pts[i], side.knots[i], side.out[i], side.arr[i] = point, knot, o, a
  end
  for i = 1, k do add(L, i, pts[i], knots[i], out[i], arriving[i]) end
  if tau == 0 then  -- t is knot k: no new point
    L.out[k] = arriving[k]
    add(R, 1, pts[k], knots[k], out[k], out[k])
  else
    add(L, k + 1, p, t, v, v)
    add(R, 1, p, t, v, v)
  end
  for i = k + 1, #pts do
    add(R, #R.pts + 1, pts[i], knots[i], out[i], arriving[i])
  end
  local function make(side)
    return fit(side.pts, { knots = side.knots, tangents = side.out,
                           tangents_in = side.arr })
  end
  return make(L), make(R)
end

-- distance from point p to the segment a-b
local function to_segment(p, a, b)
  local ab, ap, ll = 0, 0, 0
  for i = 1, #p do
    ab = ab + (b[i] - a[i]) * (p[i] - a[i])
    ll = ll + (b[i] - a[i]) ^ 2
  end
  local u = ll > 0 and math.max(0, math.min(1, ab / ll)) or 0
  for i = 1, #p do ap = ap + (a[i] + u * (b[i] - a[i]) - p[i]) ^ 2 end
  return math.sqrt(ap)
end

-- The smallest tolerance flatten takes, relative to the curve's size (the
-- diagonal of its box): below it, rounding in the control points is of the
-- order of the tolerance and subdivision would not end in useful time.
local FLOOR = 1e-10

--- s:flatten(tol) -> an array of points, a polyline within tol of the
-- curve: each piece of each segment is split until the inner Bezier
-- control points lie within tol of its chord (the convex hull property
-- then bounds the whole piece). tol must be at least 1e-10 of the curve's
-- size, which bounds the work (about 1e5 pieces per segment at worst).
function cut.flatten(s, tol)
  if type(tol) ~= "number" or not (tol > 0) or tol == math.huge then
    error(("bad argument #1 to 'flatten' (tolerance must be a positive "
           .. "number, got %s)"):format(tostring(tol)), 2)
  end
  local d, knots = s:dim(), s:knots()
  local lo, hi = s:bounds()
  if d == 1 then lo, hi = { lo }, { hi } end
  local size = 0
  for j = 1, d do size = size + (hi[j] - lo[j]) ^ 2 end
  size = math.sqrt(size)
  if tol < FLOOR * size then
    error(("bad argument #1 to 'flatten' (tolerance %.3g is below the "
           .. "smallest this curve allows, %.3g: 1e-10 of its size)")
          :format(tol, FLOOR * size), 2)
  end
  local line = { { s:eval(knots[1]) } }
  for k = 1, #knots - 1 do
    local B = { s:coefficients(k) }
    if d == 1 then for i = 1, 4 do B[i] = { B[i] } end end
    local function at(tau)  -- the point and the derivative of segment k
      local p, v = {}, {}
      for j = 1, d do
        local b1, b2, b3, b4 = B[1][j], B[2][j], B[3][j], B[4][j]
        p[j] = b1 + tau * (b2 + tau * (b3 + tau * b4))
        v[j] = b2 + tau * (2 * b3 + tau * 3 * b4)
      end
      return p, v
    end
    local function piece(a, b, pa, va, pb, vb, depth)
      local c1, c2 = {}, {}
      for j = 1, d do
        c1[j] = pa[j] + (b - a) / 3 * va[j]
        c2[j] = pb[j] - (b - a) / 3 * vb[j]
      end
      if depth == 0 or math.max(to_segment(c1, pa, pb),
                                to_segment(c2, pa, pb)) <= tol then
        line[#line + 1] = pb
        return
      end
      local m = 0.5 * (a + b)
      local pm, vm = at(m)
      piece(a, m, pa, va, pm, vm, depth - 1)
      piece(m, b, pm, vm, pb, vb, depth - 1)
    end
    local h = knots[k + 1] - knots[k]
    local p0, v0 = at(0)
    local p1, v1 = at(h)
    piece(0, h, p0, v0, p1, v1, 40)
  end
  if d == 1 then for i, p in ipairs(line) do line[i] = p[1] end end
  return line
end

return cut
