-- A differential fuzzer over the Lua API: seeded random fits (dimensions,
-- point counts, parameterisations, end conditions, tangent rules), random
-- edit sequences and geometric queries, each checked against an
-- independent implementation of the contract (reference.lua), against a
-- fresh fit (edits are exact), against brute force (nearest points,
-- bounds), against exact values (the total variation of a 1-D spline is
-- its length) and against invariants; plus hostile inputs, which must
-- raise. `make test` runs SPLINE_FUZZ_CASES (default 300) cases from seed
-- SPLINE_FUZZ_SEED (default 1); `make fuzz` runs many more.
local spline = require "spline"
local ref = require "reference"

local CASES = tonumber(os.getenv("SPLINE_FUZZ_CASES")) or 300
local SEED = tonumber(os.getenv("SPLINE_FUZZ_SEED")) or 1
local TRACE = tonumber(os.getenv("SPLINE_FUZZ_TRACE"))  -- a case to dump

-- A deterministic generator, the same on every Lua (math.random is not).
local function rng(seed)
  local x = seed % 2147483647
  if x <= 0 then x = x + 2147483646 end
  local r = {}
  function r.float()  -- [0, 1)
    x = x * 16807 % 2147483647
    return (x - 1) / 2147483646
  end
  function r.int(a, b) return a + math.floor(r.float() * (b - a + 1)) end
  function r.pick(list) return list[r.int(1, #list)] end
  function r.uniform(a, b) return a + (b - a) * r.float() end
  return r
end

local RULES = { "c2", "c2", "catmullrom", "cardinal", "kb", "finitediff",
                "pchip", "akima", "makima" }
local ENDS = { "natural", "notaknot", "tangent", "second", "row" }
local PARAMS = { "chord", "uniform", "centripetal", 0.3, "lengths", "knots" }
local ROW_RULES = { catmullrom = true, cardinal = true, kb = true,
                    finitediff = true, c2 = true }

local function point_of(v, d) if d == 1 then return v[1] end return v end

-- n points of dimension d, no two consecutive ones closer than 0.2.
local function random_points(r, n, d, closed)
  local pts = {}
  while #pts < n do
    local p = {}
    for j = 1, d do p[j] = r.uniform(-10, 10) end
    local prev, ok = pts[#pts], true
    if prev then
      local s = 0
      for j = 1, d do s = s + (p[j] - prev[j]) ^ 2 end
      ok = s > 0.04
    end
    if ok then pts[#pts + 1] = p end
  end
  if closed then
    pts[n] = {}
    for j = 1, d do pts[n][j] = pts[1][j] end
  end
  return pts
end

local function random_end(r, d)
  local kind = r.pick(ENDS)
  local v = {}
  for j = 1, d do v[j] = r.uniform(-3, 3) end
  if kind == "tangent" then return { tangent = point_of(v, d) } end
  if kind == "second" then return { second = point_of(v, d) } end
  if kind == "row" then
    return { a = r.pick { 1, 2, -1.5 }, b = r.pick { 0, 1, 0.5 }, r = point_of(v, d) }
  end
  return kind
end

-- A random valid case: points and options, in the form both take.
local function random_case(r)
  local d = r.int(1, 4)
  local rule = r.pick(RULES)
  local closed = r.float() < 0.2
  local n = r.int(closed and 4 or 2, 9)
  if (rule == "kb" or rule == "cardinal") and n == 2 then n = 3 end
  local pts = random_points(r, n, d, closed)
  local opts = { tangents = rule }
  local param = r.pick(PARAMS)
  if param == "lengths" then
    opts.param = {}
    for k = 1, n - 1 do opts.param[k] = r.uniform(0.3, 3) end
  elseif param == "knots" then
    opts.knots = { r.uniform(-5, 5) }
    for k = 2, n do opts.knots[k] = opts.knots[k - 1] + r.uniform(0.3, 3) end
  else
    opts.param = param
  end
  if rule == "cardinal" or rule == "kb" then opts.tension = r.uniform(-0.5, 0.5) end
  if rule == "kb" then
    opts.continuity = r.uniform(-0.5, 0.5)
    opts.bias = r.uniform(-0.5, 0.5)
  end
  if closed then opts.ends = "periodic"
  elseif ROW_RULES[rule] and r.float() < 0.7 then
    opts.ends = { random_end(r, d), random_end(r, d) }
  end
  opts.extrapolate = r.pick { "cubic", "linear", "clamp" }
  local given = {}
  for i, p in ipairs(pts) do given[i] = point_of(p, d) end
  return given, opts, d
end

local function copy(t)
  local c = {}
  for k, v in pairs(t) do c[k] = v end
  return c
end

-- The largest magnitude of the reference's values at the knots: the scale
-- of the curve, for tolerances.
local function scale_of(rs)
  local m = 1
  for i = 1, rs.n do
    for j = 1, rs.d do m = math.max(m, math.abs(rs.P[i][j])) end
  end
  return m
end

local function fail(case, what, ...)
  error(("fuzz case %d: %s"):format(case, what:format(...)), 0)
end

-- The C spline against the reference: knots, tangents, values and
-- derivatives at the knots, between them and outside.
local function compare(case, s, rs, r)
  local sc = scale_of(rs)
  local knots = s:knots()
  for i = 1, rs.n do
    if math.abs(knots[i] - rs.T[i]) > 1e-12 * (1 + math.abs(rs.T[i])) then
      fail(case, "knot %d is %.17g, the reference's %.17g", i, knots[i], rs.T[i])
    end
  end
  local t0, t1 = s:domain()
  local span = t1 - t0
  local hmin = math.huge
  for i = 1, rs.n - 1 do hmin = math.min(hmin, rs.T[i + 1] - rs.T[i]) end
  local ts = {}
  for i = 1, rs.n do ts[#ts + 1] = rs.T[i] end
  for _ = 1, 12 do ts[#ts + 1] = t0 + span * r.float() end
  ts[#ts + 1] = t0 - 0.3 * span
  ts[#ts + 1] = t1 + 0.3 * span
  for _, t in ipairs(ts) do
    for order = 0, 3 do
      local got = order == 0 and { s:eval(t) } or { s:deriv(t, order) }
      local want = ref.eval(rs, t, order)
      local tol = 1e-9 * sc / hmin ^ order * (1 + math.abs(t - t0) / span) ^ 3
      for j = 1, rs.d do
        if not (math.abs(got[j] - want[j]) <= tol) then
          fail(case, "order %d at t = %.17g, coordinate %d: %.17g, the "
               .. "reference's %.17g", order, t, j, got[j], want[j])
        end
      end
    end
  end
  for i = 1, rs.n do  -- exact at the knots
    local v = { s:eval(rs.T[i]) }
    local p = s:points()[i]
    if type(p) == "number" then p = { p } end
    for j = 1, rs.d do
      if v[j] ~= p[j] and not (rs.closed and i == rs.n) then
        fail(case, "eval at knot %d is %.17g, not the point's %.17g", i, v[j], p[j])
      end
    end
  end
end

-- The length of the reference spline from T_1 to t, by Gauss-Legendre on
-- pieces split where the speed has its extrema (found on a fine grid and
-- refined by bisection): independent of the core's splitting.
local GL_X = { -0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
               -0.1834346424956498, 0.1834346424956498, 0.5255324099163290,
               0.7966664774136267, 0.9602898564975363 }
local GL_W = { 0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
               0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
               0.2223810344533745, 0.1012285362903763 }

local function speed(rs, t)
  local v = ref.eval(rs, t, 1)
  local s = 0
  for j = 1, #v do s = s + v[j] * v[j] end
  return math.sqrt(s)
end

-- 8-point Gauss-Legendre of the speed over [a, b].
local function gl8(rs, a, b)
  local mid, half, s = 0.5 * (a + b), 0.5 * (b - a), 0
  for g = 1, 8 do s = s + GL_W[g] * speed(rs, mid + half * GL_X[g]) end
  return s * half
end

-- The speed's integral over [a, b], a piece where the speed is monotone
-- but may have a kink (or a sharp minimum) at either end: 8-point
-- Gauss-Legendre on a mesh graded geometrically towards both ends (30
-- halvings each way), which resolves a kink to rounding at bounded work.
local function graded(rs, a, b)
  if not (b > a) then return 0 end
  local w, total = b - a, 0
  local edges = {}
  for k = 30, 1, -1 do edges[#edges + 1] = a + 0.5 * w * 2 ^ -k end
  edges[#edges + 1] = a + 0.5 * w
  for k = 1, 30 do edges[#edges + 1] = b - 0.5 * w * 2 ^ -k end
  local prev = a
  for _, e in ipairs(edges) do
    if e > prev then total = total + gl8(rs, prev, e); prev = e end
  end
  return total + gl8(rs, prev, b)
end

-- The real roots in (lo, hi) of c[1] + c[2] x + c[3] x^2 + c[4] x^3:
-- between the roots of its derivative the cubic is monotone, so each such
-- piece holds at most one root, found by bisection.
local function cubic_roots(c, lo, hi)
  local function f(x) return c[1] + x * (c[2] + x * (c[3] + x * c[4])) end
  local ends = { lo }
  local qa, qb, qc = 3 * c[4], 2 * c[3], c[2]
  local crit = {}
  if qa ~= 0 then
    local disc = qb * qb - 4 * qa * qc
    if disc >= 0 then
      local q = -0.5 * (qb + (qb < 0 and -1 or 1) * math.sqrt(disc))
      if q ~= 0 then crit = { q / qa, qc / q } else crit = { 0 } end
    end
  elseif qb ~= 0 then crit = { -qc / qb } end
  table.sort(crit)
  for _, x in ipairs(crit) do if x > lo and x < hi then ends[#ends + 1] = x end end
  ends[#ends + 1] = hi
  local roots = {}
  for i = 1, #ends - 1 do
    local a, b = ends[i], ends[i + 1]
    local fa, fb = f(a), f(b)
    if fa == 0 and a > lo then roots[#roots + 1] = a
    elseif (fa < 0) ~= (fb < 0) and fb ~= 0 then
      for _ = 1, 200 do
        local m = 0.5 * (a + b)
        if m <= a or m >= b then break end
        if (f(m) < 0) == (fa < 0) then a = m else b = m end
      end
      roots[#roots + 1] = 0.5 * (a + b)
    end
  end
  return roots
end

local function ref_length(rs, a, b)
  local total = 0
  for k = 1, rs.n - 1 do
    local lo, hi = math.max(a, rs.T[k]), math.min(b, rs.T[k + 1])
    if hi > lo then
      -- P' . P'' as a cubic in tau: where the speed has its extrema
      local h = rs.T[k + 1] - rs.T[k]
      local c = { 0, 0, 0, 0 }
      for j = 1, rs.d do
        local p0, p1 = rs.P[k][j], rs.P[k + 1][j]
        local va, vb = rs.out[k][j], rs.arr[k + 1][j]
        local Dk = (p1 - p0) / h
        local B2, B3, B4 = va, (3 * Dk - 2 * va - vb) / h, (va + vb - 2 * Dk) / (h * h)
        c[1] = c[1] + 2 * B2 * B3
        c[2] = c[2] + 6 * B2 * B4 + 4 * B3 * B3
        c[3] = c[3] + 18 * B3 * B4
        c[4] = c[4] + 18 * B4 * B4
      end
      local cuts = { lo }
      for _, tau in ipairs(cubic_roots(c, lo - rs.T[k], hi - rs.T[k])) do
        cuts[#cuts + 1] = rs.T[k] + tau
      end
      cuts[#cuts + 1] = hi
      for i = 1, #cuts - 1 do total = total + graded(rs, cuts[i], cuts[i + 1]) end
    end
  end
  return total
end

-- Brute force: the nearest sample of a fine grid, then golden-section
-- refinement around it.
local function brute_closest(rs, q)
  local best, bt, bk = math.huge, rs.T[1], 1
  local N = 200
  local function dist(t)
    local p = ref.eval(rs, t, 0)
    local s = 0
    for j = 1, #p do s = s + (p[j] - q[j]) ^ 2 end
    return math.sqrt(s)
  end
  for k = 1, rs.n - 1 do
    for i = 0, N do
      local t = rs.T[k] + (rs.T[k + 1] - rs.T[k]) * i / N
      local dd = dist(t)
      if dd < best then best, bt, bk = dd, t, k end
    end
  end
  local step = (rs.T[bk + 1] - rs.T[bk]) / N
  local a, b = math.max(rs.T[1], bt - step), math.min(rs.T[rs.n], bt + step)
  for _ = 1, 100 do
    local m1, m2 = a + (b - a) * 0.382, a + (b - a) * 0.618
    if dist(m1) < dist(m2) then b = m2 else a = m1 end
  end
  return math.min(best, dist(0.5 * (a + b)))
end

-- The real roots of qa x^2 + qb x + qc, computed stably (no cancellation
-- when qa is tiny).
local function quadratic_roots(qa, qb, qc)
  if qa == 0 then
    if qb == 0 then return {} end
    return { -qc / qb }
  end
  local disc = qb * qb - 4 * qa * qc
  if disc < 0 then return {} end
  local q = -0.5 * (qb + (qb < 0 and -1 or 1) * math.sqrt(disc))
  if q == 0 then return { 0 } end
  return { q / qa, qc / q }
end

local function geometry(case, s, rs, r)
  local sc = scale_of(rs)
  local t0, t1 = s:domain()
  local L = s:length()
  local want = ref_length(rs, t0, t1)
  if not (math.abs(L - want) <= 1e-10 * (1 + want)) then
    fail(case, "length %.17g, the reference's %.17g", L, want)
  end
  if rs.d == 1 then  -- exactly the total variation
    local tv = 0
    for k = 1, rs.n - 1 do
      local h = rs.T[k + 1] - rs.T[k]
      local a, b = rs.out[k][1], rs.arr[k + 1][1]
      local Dk = (rs.P[k + 1][1] - rs.P[k][1]) / h
      local B2, B3, B4 = a, (3 * Dk - 2 * a - b) / h, (a + b - 2 * Dk) / (h * h)
      local stops = { 0 }
      for _, root in ipairs(quadratic_roots(3 * B4, 2 * B3, B2)) do  -- x'
        if root > 0 and root < h then stops[#stops + 1] = root end
      end
      table.sort(stops)
      stops[#stops + 1] = h
      for i = 1, #stops - 1 do
        local x0 = ref.eval(rs, rs.T[k] + stops[i], 0)[1]
        local x1 = ref.eval(rs, rs.T[k] + stops[i + 1], 0)[1]
        if i + 1 == #stops then x1 = rs.P[k + 1][1] end
        tv = tv + math.abs(x1 - x0)
      end
    end
    if not (math.abs(L - tv) <= 1e-12 * (1 + tv) + 1e-12 * sc) then
      fail(case, "1-D length %.17g, the total variation %.17g", L, tv)
    end
  end
  -- monotone and invertible
  local prev = -1
  for i = 0, 20 do
    local t = t0 + (t1 - t0) * i / 20
    local l = s:length(t0, t)
    if l < prev then fail(case, "length(t0, t) decreases at t = %.17g", t) end
    prev = l
  end
  if L > 0 then
    local D = L * r.float()
    local t = s:at_length(D)
    local back = s:length(t0, t)
    if not (math.abs(back - D) <= 1e-9 * (1 + L)) then
      fail(case, "at_length(%.17g) = %.17g, whose length is %.17g", D, t, back)
    end
  end
  -- bounds: the extremes of each coordinate, at the segments' ends or at
  -- the roots of the derivative, a quadratic in tau (the reference's)
  local lo, hi = s:bounds()
  if rs.d == 1 then lo, hi = { lo }, { hi } end
  for j = 1, rs.d do
    local want_lo, want_hi = math.huge, -math.huge
    for k = 1, rs.n - 1 do
      local h = rs.T[k + 1] - rs.T[k]
      local a, b = rs.out[k][j], rs.arr[k + 1][j]
      local Dk = (rs.P[k + 1][j] - rs.P[k][j]) / h
      local qa, qb, qc = 3 * (a + b - 2 * Dk) / (h * h), 2 * (3 * Dk - 2 * a - b) / h, a
      local taus = { 0, h }
      for _, root in ipairs(quadratic_roots(qa, qb, qc)) do taus[#taus + 1] = root end
      for _, tau in ipairs(taus) do
        if tau >= 0 and tau <= h then
          local x = ref.eval(rs, rs.T[k] + tau, 0)[j]
          if tau == h then x = rs.P[k + 1][j] end
          want_lo, want_hi = math.min(want_lo, x), math.max(want_hi, x)
        end
      end
    end
    if not (math.abs(lo[j] - want_lo) <= 1e-9 * sc
            and math.abs(hi[j] - want_hi) <= 1e-9 * sc) then
      fail(case, "bounds in coordinate %d are [%.17g, %.17g], the "
           .. "reference's [%.17g, %.17g]", j, lo[j], hi[j], want_lo, want_hi)
    end
  end
  -- the nearest point is the global minimum
  local q = {}
  for j = 1, rs.d do q[j] = r.uniform(-12, 12) end
  local t, dist = s:closest(rs.d == 1 and { q[1] } or q)
  local bd = brute_closest(rs, q)
  if not (dist <= bd + 1e-9 * sc) then  -- brute force is an upper bound
    fail(case, "closest distance %.17g, brute force %.17g", dist, bd)
  end
  local p = { s:eval(t) }
  local s2 = 0
  for j = 1, rs.d do s2 = s2 + (p[j] - q[j]) ^ 2 end
  if not (math.abs(math.sqrt(s2) - dist) <= 1e-9 * sc) then
    fail(case, "closest gives t = %.17g at distance %.17g, but the point "
         .. "there is %.17g away", t, dist, math.sqrt(s2))
  end
end

-- One random edit applied to the C spline and to the case's own data.
local function random_edit(r, s, pts, opts, d)
  local n = #pts
  local closed = opts.ends == "periodic"
  local op = r.pick { "set", "insert", "remove", "append" }
  if op == "remove" and n <= (closed and 4 or 3) then op = "set" end
  local p = {}
  for j = 1, d do p[j] = r.uniform(-10, 10) end
  p = point_of(p, d)
  local function far_enough(k)  -- no coincident neighbours
    local function gap(a, b)
      if a == nil or b == nil then return math.huge end
      local av, bv = type(a) == "number" and { a } or a, type(b) == "number" and { b } or b
      local s2 = 0
      for j = 1, d do s2 = s2 + (av[j] - bv[j]) ^ 2 end
      return s2
    end
    return gap(p, pts[k - 1]) > 0.04 and gap(p, pts[k + (op == "set" and 1 or 0)]) > 0.04
  end
  if op == "set" then
    local k = r.int(closed and 2 or 1, closed and n - 1 or n)
    if not far_enough(k) then return nil end
    s:set(k, p)
    pts[k] = p
  elseif op == "remove" then
    local k = r.int(closed and 2 or 1, closed and n - 1 or n)
    local a, b = pts[k - 1], pts[k + 1]
    if a and b then
      local av, bv = type(a) == "number" and { a } or a, type(b) == "number" and { b } or b
      local s2 = 0
      for j = 1, d do s2 = s2 + (av[j] - bv[j]) ^ 2 end
      if s2 < 0.04 then return nil end
    end
    s:remove(k)
    table.remove(pts, k)
    if opts.knots then table.remove(opts.knots, k) end
    if type(opts.param) == "table" then return false end
  else
    local k = op == "append" and (closed and n or n + 1) or r.int(closed and 2 or 1, closed and n or n + 1)
    if not far_enough(k) then return nil end
    local extra
    if opts.knots then
      local a, b = opts.knots[k - 1], opts.knots[k]
      local knot = a and b and 0.5 * (a + b) or a and a + 1 or b - 1
      extra = { knot = knot }
      table.insert(opts.knots, k, knot)
    end
    if type(opts.param) == "table" then return false end
    if op == "append" then s:append(p, extra) else s:insert(k, p, extra) end
    table.insert(pts, k, p)
  end
  return op
end

-- Hostile inputs: each must raise an error that names an argument.
local function hostile(case, r, pts, opts, d)
  local bad = copy(opts)
  local badp = {}
  for i, p in ipairs(pts) do badp[i] = type(p) == "table" and copy(p) or p end
  local what = r.int(1, 6)
  if what == 1 then
    local i = r.int(1, #badp)
    if d == 1 then badp[i] = 0 / 0 else badp[i][r.int(1, d)] = 0 / 0 end
  elseif what == 2 then bad.tangnets = "pchip"
  elseif what == 3 then badp[2] = badp[1]; bad.param = "chord"; bad.knots = nil
  elseif what == 4 then bad.knots = {}; for k = 1, #badp do bad.knots[k] = 1 end
  elseif what == 5 then bad.tension = 0 / 0; bad.tangents = "cardinal"; bad.ends = nil
  else badp[#badp] = d == 1 and { 1, 2 } or { 1 } end
  local ok, err = pcall(spline.fit, badp, bad)
  if ok then fail(case, "hostile input %d was accepted", what) end
  if not tostring(err):find("bad argument", 1, true) then
    fail(case, "hostile input %d: %s", what, tostring(err))
  end
end

describe("the differential fuzzer", function()
  it(("agrees with the reference on %d random cases (seed %d)")
     :format(CASES, SEED), function()
    local r = rng(SEED)
    local checked = 0
    for case = 1, CASES do
      local pts, opts, d, s
      repeat  -- two end rows may make the system singular: another case
        pts, opts, d = random_case(r)
        local ok, v = pcall(spline.fit, pts, opts)
        if not ok and not tostring(v):find("singular", 1, true) then
          fail(case, "a valid fit failed: %s", tostring(v))
        end
        s = ok and v
      until s
      if TRACE == case then io.stderr:write(spline.dump(s)) end  -- to replay
      compare(case, s, ref.fit(pts, opts), r)
      geometry(case, s, ref.fit(pts, opts), r)
      for _ = 1, r.int(0, 3) do
        local op = random_edit(r, s, pts, opts, d)
        if op == false then break end  -- lengths: a fresh fit owns them
        if op then
          compare(case, s, ref.fit(pts, opts), r)
          local rec = s:recipe()  -- exactly a fresh fit of the same data
          local fresh = spline.fit(rec.points, rec)
          for i, t in ipairs(s:knots()) do
            if fresh:knots()[i] ~= t then fail(case, "after %s, knot %d is not a fresh fit's", op, i) end
          end
          local t0, t1 = s:domain()
          local tm = t0 + (t1 - t0) * r.float()
          local a, b = { s:eval(tm) }, { fresh:eval(tm) }
          for j = 1, d do
            if a[j] ~= b[j] then fail(case, "after %s, eval differs from a fresh fit", op) end
          end
        end
      end
      hostile(case, r, pts, opts, d)
      checked = checked + 1
    end
    assert.are.equal(CASES, checked)
  end)
end)
