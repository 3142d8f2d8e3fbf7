--- common.lua: what bench/bench.lua (Lua 5.4) and bench/jit.lua (LuaJIT)
-- share: the timing, the ratio lines, the 3-D curve of the scalar
-- workloads, and the plain-Lua Hermite evaluation a careful Lua programmer
-- would write (binary search over the knots, nested tables of points and
-- tangents), which the LuaJIT line measures against.
local common = {}

--- ns per call of f's m calls (f runs them all), the best of runs, CPU
-- time (a machine busy with other work stretches wall time, not this);
-- two full collections before each (the second frees what finalizers of
-- the first released), so no run pays for the garbage of the one before.
function common.best(m, runs, f)
  local b = math.huge
  for _ = 1, runs do
    collectgarbage()
    collectgarbage()
    local t = os.clock()
    f()
    b = math.min(b, os.clock() - t)
  end
  return b * 1e9 / m
end

--- bench: <workload> ours_ns=<x> ref_ns=<y> ratio=<x/y>
function common.ratio(name, ours, ref)
  print(("bench: %s ours_ns=%.2f ref_ns=%.2f ratio=%.3f"):format(
    name, ours, ref, ours / ref))
  io.stdout:flush()
end

--- n points of a 3-D helix-like curve.
function common.curve(n)
  local pts = {}
  for i = 1, n do
    local a = 0.01 * i
    pts[i] = { math.cos(a) * (1 + 0.05 * math.sin(7 * a)), math.sin(a), a }
  end
  return pts
end

--- m parameters evenly over [t0, t1], sorted, as a game's clock makes them.
function common.sweep(t0, t1, m)
  local ts = {}
  for i = 1, m do ts[i] = t0 + (t1 - t0) * (i - 1) / (m - 1) end
  return ts
end

--- The plain-Lua evaluation of s's curve (its knots, points and tangents):
-- a function of t returning x, y, z.
function common.hermite(s)
  local T, P, V = s:knots(), s:points(), s:tangents()
  local n, floor = #T, math.floor
  return function(t)
    local lo, hi = 1, n
    while hi - lo > 1 do
      local mid = floor((lo + hi) / 2)
      if T[mid] <= t then lo = mid else hi = mid end
    end
    local h = T[lo + 1] - T[lo]
    local u = (t - T[lo]) / h
    local u2, u3 = u * u, u * u * u
    local f1, f2 = 2 * u3 - 3 * u2 + 1, (u3 - 2 * u2 + u) * h
    local f3, f4 = -2 * u3 + 3 * u2, (u3 - u2) * h
    local p0, p1, v0, v1 = P[lo], P[lo + 1], V[lo], V[lo + 1]
    return f1 * p0[1] + f2 * v0[1] + f3 * p1[1] + f4 * v1[1],
           f1 * p0[2] + f2 * v0[2] + f3 * p1[2] + f4 * v1[2],
           f1 * p0[3] + f2 * v0[3] + f3 * p1[3] + f4 * v1[3]
  end
end

--- The per-frame workload: a helix of 1e5 points, 100 a turn, fitted;
-- m queries, each 0.02 off the curve and 4e-6 of the domain further along
-- than the last (as tables {x, y, z}); the ts of the curve there (a
-- table); a roll spline over the knots (one angle per point).
function common.helix(spline, m)
  local n, pts, angles = 100000, {}, {}
  for i = 1, n do
    local a = 2 * math.pi * (i - 1) / 100
    pts[i] = { math.cos(a), math.sin(a), 0.01 * (i - 1) }
    angles[i] = 0.3 * math.sin(0.01 * i)
  end
  local s = spline.fit(pts)
  local t0, t1 = s:domain()
  local qs, ts = {}, {}
  for i = 1, m do
    local t = t0 + (t1 - t0) * (0.3 + 4e-6 * (i - 1))
    local x, y, z = s:eval(t)
    qs[i], ts[i] = { x * 1.02, y * 1.02, z }, t
  end
  return s, qs, ts, spline.fit(angles, { knots = s:knots() })
end

--- bench: <workload> ours_ns= ref_ns= ratio= over_ns= and the target it
-- is held to: ours <= ref + add (ns), or ours <= mult * ref (met or
-- MISSED).
function common.target(name, ours, ref, add, mult)
  local ok = add and ours <= ref + add or mult and ours <= mult * ref
  print(("bench: %s ours_ns=%.1f ref_ns=%.1f ratio=%.3f over_ns=%.1f "
         .. "target=%s %s"):format(name, ours, ref, ours / ref, ours - ref,
         add and ("ref+%dns"):format(add) or ("%.2fx"):format(mult),
         ok and "met" or "MISSED"))
  io.stdout:flush()
end

return common
