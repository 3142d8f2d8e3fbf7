--- reference.lua: an independent implementation of the module's contract,
-- for the differential fuzzer (fuzz_spec.lua). Written from docs/math.md
-- alone and as plainly as possible, sharing nothing with the C core: dense
-- Gaussian elimination instead of banded solvers, the tau form instead of
-- the u form, linear search instead of an index. Slow on purpose; n stays
-- small in the fuzzer.
local ref = {}

local function vec(p, d)
  if type(p) == "number" then return { p } end
  local v = {}
  for j = 1, d do v[j] = p[j] end
  return v
end

local function norm(v)
  local s = 0
  for j = 1, #v do s = s + v[j] * v[j] end
  return math.sqrt(s)
end

-- The knots of points P (arrays) under opts.
local function knots_of(P, opts)
  local n = #P
  if opts.knots then
    local T = {}
    for i = 1, n do T[i] = opts.knots[i] end
    return T
  end
  local T = { 0 }
  for k = 1, n - 1 do
    local diff = {}
    for j = 1, #P[1] do diff[j] = P[k + 1][j] - P[k][j] end
    local len, h = norm(diff), nil
    local param = opts.param or "chord"
    if type(param) == "table" then h = param[k]
    elseif param == "uniform" or param == 0 then h = 1
    elseif param == "centripetal" then h = math.sqrt(len)
    elseif param == "chord" then h = len
    else h = len ^ param end
    T[k + 1] = T[k] + h
  end
  return T
end

-- Solve the dense system A x = b (A m by m, b m by d) by Gaussian
-- elimination with partial pivoting. Returns x.
local function solve(A, b)
  local m, d = #A, #b[1]
  for c = 1, m do
    local piv = c
    for r = c + 1, m do
      if math.abs(A[r][c]) > math.abs(A[piv][c]) then piv = r end
    end
    A[c], A[piv] = A[piv], A[c]
    b[c], b[piv] = b[piv], b[c]
    for r = c + 1, m do
      local f = A[r][c] / A[c][c]
      if f ~= 0 then
        for k = c, m do A[r][k] = A[r][k] - f * A[c][k] end
        for j = 1, d do b[r][j] = b[r][j] - f * b[c][j] end
      end
    end
  end
  local x = {}
  for r = m, 1, -1 do
    x[r] = {}
    for j = 1, d do
      local s = b[r][j]
      for k = r + 1, m do s = s - A[r][k] * x[k][j] end
      x[r][j] = s / A[r][r]
    end
  end
  return x
end

local function zeros(m)
  local A = {}
  for r = 1, m do
    A[r] = {}
    for c = 1, m do A[r][c] = 0 end
  end
  return A
end

-- D_k = (P_{k+1} - P_k) / h_k, coordinate j.
local function D(P, T, k, j) return (P[k + 1][j] - P[k][j]) / (T[k + 1] - T[k]) end

-- An end condition as the row a P'_end + b P'_nb = r (docs/math.md, "End
-- rows"), for the first end (last = false) or the last.
local function end_row(e, last, P, T, d)
  local n = #P
  local A = last and n - 1 or 1          -- the end segment
  local B = last and n - 2 or 2          -- its neighbour
  local hA = T[A + 1] - T[A]
  local hB = n >= 3 and T[B + 1] - T[B] or nil
  local r = {}
  if e == nil or e == "natural" then
    for j = 1, d do r[j] = 3 * D(P, T, A, j) end
    return 2, 1, r
  elseif e == "notaknot" then
    if n == 2 then
      for j = 1, d do r[j] = D(P, T, 1, j) end
      return 1, 0, r
    end
    for j = 1, d do
      r[j] = ((hA + 2 * (hA + hB)) * hB * D(P, T, A, j)
              + hA * hA * D(P, T, B, j)) / (hA + hB)
    end
    return hB, hA + hB, r
  elseif e.tangent then
    return 1, 0, vec(e.tangent, d)
  elseif e.second then
    local c = vec(e.second, d)
    for j = 1, d do
      r[j] = 3 * D(P, T, A, j) + (last and 0.5 or -0.5) * c[j] * hA
    end
    return 2, 1, r
  else
    return e.a, e.b, vec(e.r, d)
  end
end

-- The C2 tangents (docs/math.md, "The C2 tangents"), dense.
local function c2(P, T, ends, d)
  local n = #P
  if ends == "periodic" then
    local m = n - 1
    local A, b = zeros(m), {}
    for i = 1, m do  -- the joint at point i, its left segment wraps
      local left = i == 1 and m or i - 1
      local a, bb = T[left + 1] - T[left], T[i + 1] - T[i]
      A[i][i] = 2 * (a + bb)
      A[i][i == 1 and m or i - 1] = A[i][i == 1 and m or i - 1] + bb
      A[i][i == m and 1 or i + 1] = A[i][i == m and 1 or i + 1] + a
      b[i] = {}
      for j = 1, d do b[i][j] = 3 * (a * D(P, T, i, j) + bb * D(P, T, left, j)) end
    end
    local x = solve(A, b)
    x[n] = x[1]
    return x
  end
  local A, b = zeros(n), {}
  for i = 2, n - 1 do
    local a, bb = T[i] - T[i - 1], T[i + 1] - T[i]
    A[i][i - 1], A[i][i], A[i][i + 1] = bb, 2 * (a + bb), a
    b[i] = {}
    for j = 1, d do b[i][j] = 3 * (a * D(P, T, i, j) + bb * D(P, T, i - 1, j)) end
  end
  local first, last = ends[1], ends[2]
  if n == 3 and first == "notaknot" and last == "notaknot" then
    -- the parabola through the three points
    local h1, h2 = T[2] - T[1], T[3] - T[2]
    A[1][1], A[3][3] = 1, 1
    b[1], b[3] = {}, {}
    for j = 1, d do
      local D1, D2 = D(P, T, 1, j), D(P, T, 2, j)
      b[1][j] = ((2 * h1 + h2) * D1 - h1 * D2) / (h1 + h2)
      b[3][j] = ((h1 + 2 * h2) * D2 - h2 * D1) / (h1 + h2)
    end
    return solve(A, b)
  end
  local a0, b0, r0 = end_row(first, false, P, T, d)
  local a1, b1, r1 = end_row(last, true, P, T, d)
  A[1][1], A[1][2], b[1] = a0, b0, r0
  A[n][n], A[n][n - 1], b[n] = a1, b1, r1
  return solve(A, b)
end

local function sgn(x) return x > 0 and 1 or x < 0 and -1 or 0 end

-- The local rules (docs/math.md, "Local rules"): leaving and arriving
-- tangents at every interior (or, closed, every) point.
local function local_rule(rule, opts, P, T, d, closed)
  local n = #P
  local out, arr = {}, {}
  local m = n - 1  -- segments
  local function seg(k)  -- wrap on a closed curve
    if closed then return (k - 1) % m + 1 end
    return k
  end
  local function slope(k, j)  -- akima's continued slopes, k in -1..n+1
    if closed then return D(P, T, seg(k), j) end
    if m == 1 then return D(P, T, 1, j) end
    if k < 1 then return 2 * slope(k + 1, j) - slope(k + 2, j) end
    if k > m then return 2 * slope(k - 1, j) - slope(k - 2, j) end
    return D(P, T, k, j)
  end
  local tension, C, B = opts.tension or 0, opts.continuity or 0, opts.bias or 0
  for i = 1, n do
    local interior = closed or (i > 1 and i < n)
    local a, b = seg(i - 1), seg(i)   -- the segments before and after
    if closed and i == 1 then a = m end
    if closed and i == n then a, b = m, 1 end
    out[i], arr[i] = {}, {}
    for j = 1, d do
      local o, r
      if rule == "akima" or rule == "makima" then
        if interior or true then
          local k = (closed and i == n) and 1 or i
          local m2, m1, m0, p1 = slope(k - 2, j), slope(k - 1, j),
                                 slope(k, j), slope(k + 1, j)
          local f1, f2 = math.abs(p1 - m0), math.abs(m1 - m2)
          if rule == "makima" then
            f1 = f1 + 0.5 * math.abs(p1 + m0)
            f2 = f2 + 0.5 * math.abs(m1 + m2)
          end
          local scale = math.abs(m2) + math.abs(m1) + math.abs(m0) + math.abs(p1)
          if f1 + f2 > 1e-9 * scale then o = (f1 * m1 + f2 * m0) / (f1 + f2)
          else o = 0.5 * (p1 + m2) end
        end
        r = o
      elseif interior then
        local ha, hb = T[a + 1] - T[a], T[b + 1] - T[b]
        local Da, Db = D(P, T, a, j), D(P, T, b, j)
        if rule == "pchip" then
          local w1, w2 = 2 * hb + ha, hb + 2 * ha
          if Da == 0 or Db == 0 or sgn(Da) ~= sgn(Db) then o = 0
          else o = (w1 + w2) / (w1 / Da + w2 / Db) end
          r = o
        elseif rule == "finitediff" then
          o = 0.5 * (Da + Db)
          r = o
        else  -- the Catmull-Rom family
          local T_ = rule == "catmullrom" and 0 or tension
          local C_ = rule == "kb" and C or 0
          local B_ = rule == "kb" and B or 0
          local wL, wR = hb / (ha + hb), ha / (ha + hb)
          o = (1 - T_) * ((1 + B_) * (1 + C_) * wL * Da + (1 - B_) * (1 - C_) * wR * Db)
          r = (1 - T_) * ((1 + B_) * (1 - C_) * wL * Da + (1 - B_) * (1 + C_) * wR * Db)
        end
      elseif rule == "pchip" then  -- its own one-sided end
        local s0, s1 = i == 1 and 1 or n - 1, i == 1 and 2 or n - 2
        local m0 = D(P, T, s0, j)
        if n == 2 then o = m0
        else
          local h0, h1, m1 = T[s0 + 1] - T[s0], T[s1 + 1] - T[s1], D(P, T, s1, j)
          o = ((2 * h0 + h1) * m0 - h0 * m1) / (h0 + h1)
          if sgn(o) ~= sgn(m0) then o = 0
          elseif sgn(m0) ~= sgn(m1) and math.abs(o) > 3 * math.abs(m0) then
            o = 3 * m0
          end
        end
        r = o
      end
      out[i][j], arr[i][j] = o, r
    end
  end
  if closed then out[n], arr[n] = out[1], arr[1] end
  return out, arr
end

-- The ends of a row rule (catmullrom, cardinal, kb, finitediff): each end
-- condition on the end's segments, the neighbour's tangent the rule's.
local function row_rule_ends(ends, P, T, d, out, arr)
  local n = #P
  local function nak(last)
    local A, B = last and n - 1 or 1, last and n - 2 or 2
    local nb, far = last and n - 1 or 2, last and n - 2 or 3
    local on_A = last and out[nb] or arr[nb]
    local on_B = last and arr[nb] or out[nb]
    local at_far = last and out[far] or arr[far]
    local parabola = n == 3 and ends[last and 1 or 2] == "notaknot"
    local r = (T[A + 1] - T[A]) / (T[B + 1] - T[B])
    local v = {}
    for j = 1, d do
      v[j] = 2 * D(P, T, A, j) - on_A[j]
             + (parabola and 0 or r * r * (on_B[j] + at_far[j] - 2 * D(P, T, B, j)))
    end
    return v
  end
  local function row(last)
    local a, b, r = end_row(ends[last and 2 or 1], last, P, T, d)
    local nbv = last and out[n - 1] or arr[2]
    local v = {}
    for j = 1, d do v[j] = (r[j] - b * nbv[j]) / a end
    return v
  end
  local order = (n == 3 and ends[1] == "notaknot") and { true, false }
                or { false, true }
  for _, last in ipairs(order) do
    local e = ends[last and 2 or 1]
    local v = (e == "notaknot" and n >= 3) and nak(last) or row(last)
    local i = last and n or 1
    out[i], arr[i] = v, v
  end
end

--- The reference spline: { n, d, T, P, out, arr, extrapolate, closed }.
function ref.fit(points, opts)
  opts = opts or {}
  local n = #points
  local d = type(points[1]) == "number" and 1 or #points[1]
  local P = {}
  for i = 1, n do P[i] = vec(points[i], d) end
  local ends = opts.ends or { "natural", "natural" }
  local closed = ends == "periodic"
  if closed then P[n] = P[1] end
  if type(ends) == "string" and not closed then ends = { ends, ends } end
  local T = knots_of(P, opts)
  local rule = opts.tangents or "c2"
  local out, arr
  if type(rule) == "table" then
    out, arr = {}, {}
    for i = 1, n do out[i] = vec(rule[i], d); arr[i] = out[i] end
  elseif rule == "c2" or (n == 2 and (rule == "catmullrom" or rule == "cardinal"
                                      or rule == "kb" or rule == "finitediff")) then
    out = c2(P, T, closed and "periodic" or ends, d)
    arr = out
  else
    out, arr = local_rule(rule, opts, P, T, d, closed)
    if not closed and rule ~= "pchip" and rule ~= "akima" and rule ~= "makima" then
      row_rule_ends(ends, P, T, d, out, arr)
    end
  end
  return { n = n, d = d, T = T, P = P, out = out, arr = arr, closed = closed,
           extrapolate = opts.extrapolate or "cubic" }
end

--- The order-th derivative of the reference spline at t, as an array.
function ref.eval(s, t, order)
  order = order or 0
  local T, n = s.T, s.n
  if s.closed then
    local span = T[n] - T[1]
    if not (t >= T[1] and t < T[n]) then
      t = T[1] + (t - T[1]) % span
    end
  elseif t < T[1] or t > T[n] then
    local last = t > T[n]
    local i = last and n or 1
    if s.extrapolate == "clamp" then
      local v = {}
      for j = 1, s.d do v[j] = order == 0 and s.P[i][j] or 0 end
      return v
    elseif s.extrapolate == "linear" then
      local tan = last and s.arr[n] or s.out[1]
      local v = {}
      for j = 1, s.d do
        v[j] = order == 0 and s.P[i][j] + tan[j] * (t - T[i])
               or order == 1 and tan[j] or 0
      end
      return v
    end
  end
  local k = 1
  while k < n - 1 and t >= T[k + 1] do k = k + 1 end
  local h, tau = T[k + 1] - T[k], t - T[k]
  local v = {}
  for j = 1, s.d do
    local p0, p1 = s.P[k][j], s.P[k + 1][j]
    local a, b = s.out[k][j], s.arr[k + 1][j]
    local Dk = (p1 - p0) / h
    local B1, B2 = p0, a
    local B3 = (3 * Dk - 2 * a - b) / h
    local B4 = (a + b - 2 * Dk) / (h * h)
    if order == 0 then v[j] = B1 + tau * (B2 + tau * (B3 + tau * B4))
    elseif order == 1 then v[j] = B2 + tau * (2 * B3 + tau * 3 * B4)
    elseif order == 2 then v[j] = 2 * B3 + 6 * tau * B4
    else v[j] = 6 * B4 end
  end
  return v
end

return ref
