--- pure.lua: a plain-Lua natural cubic spline in Ferguson form, chord
-- lengths, any dimension: the baseline for `make bench-lua`. Written the
-- way a careful Lua programmer would (flat arrays, the Thomas algorithm,
-- binary search), so that the ratios measure the C core, not a straw man.
local pure = {}
pure.__index = pure

function pure.fit(points)
  local n, d = #points, #points[1]
  local T, P = { 0 }, {}
  for i = 1, n do
    local p = points[i]
    for j = 1, d do P[(i - 1) * d + j] = p[j] end
    if i > 1 then
      local q, s = points[i - 1], 0
      for j = 1, d do s = s + (p[j] - q[j]) ^ 2 end
      T[i] = T[i - 1] + math.sqrt(s)
    end
  end
  -- natural ends: 2P'_1 + P'_2 = 3D_1; interior rows as docs/math.md
  local sub, dia, sup, R = {}, {}, {}, {}
  for i = 1, n do
    local a = i > 1 and T[i] - T[i - 1] or nil
    local b = i < n and T[i + 1] - T[i] or nil
    for j = 1, d do
      local Dl = a and (P[(i - 1) * d + j] - P[(i - 2) * d + j]) / a
      local Dr = b and (P[i * d + j] - P[(i - 1) * d + j]) / b
      if not a then R[(i - 1) * d + j] = 3 * Dr
      elseif not b then R[(i - 1) * d + j] = 3 * Dl
      else R[(i - 1) * d + j] = 3 * (a * Dr + b * Dl) end
    end
    if not a then sub[i], dia[i], sup[i] = 0, 2, 1
    elseif not b then sub[i], dia[i], sup[i] = 1, 2, 0
    else sub[i], dia[i], sup[i] = b, 2 * (a + b), a end
  end
  for i = 2, n do  -- Thomas: forward elimination, all coordinates
    local w = sub[i] / dia[i - 1]
    dia[i] = dia[i] - w * sup[i - 1]
    for j = 1, d do
      R[(i - 1) * d + j] = R[(i - 1) * d + j] - w * R[(i - 2) * d + j]
    end
  end
  for j = 1, d do R[(n - 1) * d + j] = R[(n - 1) * d + j] / dia[n] end
  for i = n - 1, 1, -1 do
    for j = 1, d do
      R[(i - 1) * d + j] = (R[(i - 1) * d + j] - sup[i] * R[i * d + j]) / dia[i]
    end
  end
  return setmetatable({ n = n, d = d, T = T, P = P, V = R }, pure)
end

-- The point at t as d values (Hermite form, binary search).
function pure:eval(t)
  local T, n, d = self.T, self.n, self.d
  local lo, hi = 1, n
  while hi - lo > 1 do
    local mid = (lo + hi) // 2
    if T[mid] <= t then lo = mid else hi = mid end
  end
  local h = T[lo + 1] - T[lo]
  local u = (t - T[lo]) / h
  local u2, u3 = u * u, u * u * u
  local f1, f2 = 2 * u3 - 3 * u2 + 1, (u3 - 2 * u2 + u) * h
  local f3, f4 = -2 * u3 + 3 * u2, (u3 - u2) * h
  local P, V, b0, b1 = self.P, self.V, (lo - 1) * d, lo * d
  if d == 3 then
    return f1 * P[b0 + 1] + f2 * V[b0 + 1] + f3 * P[b1 + 1] + f4 * V[b1 + 1],
           f1 * P[b0 + 2] + f2 * V[b0 + 2] + f3 * P[b1 + 2] + f4 * V[b1 + 2],
           f1 * P[b0 + 3] + f2 * V[b0 + 3] + f3 * P[b1 + 3] + f4 * V[b1 + 3]
  end
  local out = {}
  for j = 1, d do
    out[j] = f1 * P[b0 + j] + f2 * V[b0 + j] + f3 * P[b1 + j] + f4 * V[b1 + j]
  end
  return table.unpack(out)
end

return pure
