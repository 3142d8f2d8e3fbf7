-- Geometry: length, at_length, sampling by length, the by-length view,
-- bounds, closest, curvature.
local spline = require "spline"
local support = require "support"
local near, pack, fails_with = support.near, support.pack, support.fails_with

-- SciPy 1.10.1: quad of |P'| on CubicSpline(chord knots, natural)
-- (tests/tools/scipy_arclength.py)
local PATH = { { 0, 0 }, { 1, 2 }, { 3, 3 }, { 4, 1 }, { 6, 0 }, { 7, 2 }, { 7.5, 4 } }
local LENGTH = 13.62918787910116
local PART = { 0.3, 2.9, 2.762913351375484 }

describe("arc length", function()
  local s = spline.fit(PATH)

  it("matches an independent quadrature", function()
    near(s:length(), LENGTH, 1e-11)
    near(s:length(PART[1], PART[2]), PART[3], 1e-11)
    near(s:length(PART[2], PART[1]), PART[3], 1e-11)
  end)

  it("inverts: at_length(L) is where the length reaches L", function()
    for i = 0, 20 do
      local L = LENGTH * i / 20
      near(s:length(0, s:at_length(L)), L, 1e-12)
    end
  end)

  it("samples evenly in length, both ends included", function()
    local pts = s:sample(11, "length")
    assert.are.same(PATH[1], pts[1])
    assert.are.same(PATH[#PATH], pts[11])
    local t = { s:closest(pts[6]) }
    near(s:length(0, t[1]), LENGTH / 2, 1e-9)
  end)

  it("gives a view that moves at constant speed, wrapping when closed",
     function()
    local loop = support.ellipse(12, 3, 2)
    local c = spline.fit(loop, { ends = "periodic", param = "centripetal" })
    local view = c:by_length()
    local L = view:length()
    local step, worst = L / 1000, 0
    for i = 0, 999 do
      local x0, y0 = view:eval(i * step)
      local x1, y1 = view:eval((i + 1) * step)
      local speed = math.sqrt((x1 - x0) ^ 2 + (y1 - y0) ^ 2) / step
      worst = math.max(worst, math.abs(speed - 1))
    end
    assert.is_true(worst < 1e-4)  -- chord against arc over a 1/1000 step
    near(pack(view:eval(L + 1)), pack(view:eval(1)), 1e-9)
    local dx, dy = view:direction(0)
    near(dx * dx + dy * dy, 1, 1e-15)
  end)

  it("rejects a distance outside [0, length]", function()
    fails_with("bad argument #1 to 'at_length' (the distance -1 is outside "
               .. "[0, 13.6291878791", function() return s:at_length(-1) end)
    fails_with("the distance 20 is outside", function()
      return s:by_length():eval(20)
    end)
    fails_with("is not inside the domain", function() return s:length(-1, 2) end)
  end)
end)

describe("bounds, closest, curvature", function()
  local s = spline.fit(PATH)

  it("bounds the curve exactly", function()
    local lo, hi = s:bounds()
    local slo, shi = { math.huge, math.huge }, { -math.huge, -math.huge }
    for _, p in ipairs(s:sample(20001)) do
      for j = 1, 2 do
        assert.is_true(p[j] >= lo[j] - 1e-12 and p[j] <= hi[j] + 1e-12)
        slo[j], shi[j] = math.min(slo[j], p[j]), math.max(shi[j], p[j])
      end
    end
    near(lo, slo, 1e-7)
    near(hi, shi, 1e-7)
    local k = s:knots()
    for seg = 1, #k - 1 do  -- each segment's box holds its samples
      local a, b = s:bounds(seg)
      for i = 0, 200 do
        local x, y = s:eval(k[seg] + (k[seg + 1] - k[seg]) * i / 200)
        assert.is_true(x >= a[1] - 1e-12 and x <= b[1] + 1e-12)
        assert.is_true(y >= a[2] - 1e-12 and y <= b[2] + 1e-12)
      end
    end
    fails_with("segment 7 out of range 1..6", function() return s:bounds(7) end)
    local a, b = spline.fit({ 0, 2, -1, 1 }):bounds()
    assert.are.equal("number", type(a))
    assert.is_true(a <= -1 and b >= 2)
  end)

  it("finds the nearest point, against brute force", function()
    local samples = s:sample(50001)
    for _, q in ipairs { { 3, 0 }, { 10, 10 }, { 3.5, 2 }, { -5, 1 } } do
      local t, dist = s:closest(q)
      local best = math.huge
      for _, p in ipairs(samples) do
        best = math.min(best, math.sqrt((p[1] - q[1]) ^ 2 + (p[2] - q[2]) ^ 2))
      end
      assert.is_true(dist <= best + 1e-12)
      near(dist, best, 1e-6)
      local x, y = s:eval(t)
      near(math.sqrt((x - q[1]) ^ 2 + (y - q[2]) ^ 2), dist, 1e-12)
    end
  end)

  it("finds the same point after an edit (the cache is dropped)", function()
    local e = spline.fit(PATH, { tangents = "catmullrom" })
    local _, d0 = e:closest({ 3, 0 })
    e:set(4, { 3, 0 })
    local _, d1 = e:closest({ 3, 0 })
    assert.is_true(d0 > 0.1 and d1 == 0)
    near(e:length(), spline.fit(e:points(), { tangents = "catmullrom" }):length(),
         1e-14)
  end)

  it("gives curvature, signed in 2-D", function()
    local circle = support.ellipse(64, 2, 2)
    local c = spline.fit(circle, { ends = "periodic" })
    local k, sk = c:curvature(1.0)
    near(k, 0.5, 1e-3)
    near(sk, 0.5, 1e-3)
    local cw = {}
    for i = #circle, 1, -1 do cw[#cw + 1] = circle[i] end
    local _, skw = spline.fit(cw, { ends = "periodic" }):curvature(1.0)
    assert.is_true(skw < 0)  -- clockwise: turning right
  end)

  it("rejects what geometry cannot take", function()
    fails_with("bad argument #1 to 'closest' (point has 3 coordinates, "
               .. "expected 2)", function() return s:closest({ 1, 2, 3 }) end)
    fails_with("curvature needs d >= 2", function()
      return spline.fit({ 1, 2, 0 }):curvature(0.5)
    end)
    fails_with("m must be >= 2, got 1", function()
      return s:sample(1, "length")
    end)
  end)
end)

describe("frames", function()
  it("gives the Frenet frame of a helix", function()
    local h = {}
    for i = 0, 200 do
      local a = 0.05 * i
      h[#h + 1] = { 2 * math.cos(a), 2 * math.sin(a), 0.5 * a }
    end
    local s = spline.fit(h)
    local t = s:at_length(s:length() / 2)
    local T, N, B = s:frenet(t)
    local x, y = s:eval(t)
    -- the principal normal of a helix points at its axis
    local r = math.sqrt(x * x + y * y)
    near({ N[1], N[2], N[3] }, { -x / r, -y / r, 0 }, 1e-4)
    near(T[1] * B[1] + T[2] * B[2] + T[3] * B[3], 0, 1e-14)
  end)

  it("keeps rotation-minimising frames from twisting on a planar loop",
     function()
    local c = support.ellipse(32, 1, 1, 0)
    local s = spline.fit(c, { ends = "periodic" })
    for _, f in ipairs(s:frames(100, "length", { 0, 0, 1 })) do
      near(f.normal, { 0, 0, 1 }, 1e-9)  -- the plane's normal throughout
      near(f.tangent[1] * f.normal[1] + f.tangent[2] * f.normal[2], 0, 1e-12)
    end
    local flat = spline.fit({ { 0, 0 }, { 1, 1 }, { 2, 0 } }):frames(5, "t")
    near(flat[1].normal, { -flat[1].tangent[2], flat[1].tangent[1] }, 0)
  end)

  it("rejects frames of a curve whose dimension has none", function()
    fails_with("a curve of dimension 1 has no rotation-minimising frame",
               function() return spline.fit({ 1, 2, 0 }):frames(4) end)
    fails_with("a curve of dimension 2 has no Frenet frame", function()
      return spline.fit({ { 0, 0 }, { 1, 1 }, { 2, 0 } }):frenet(0.5)
    end)
    fails_with("m must be >= 2", function()
      return spline.fit({ { 0, 0, 0 }, { 1, 1, 1 } }):frames(1)
    end)
  end)
end)

describe("split, flatten, roots and integrals", function()
  local s = spline.fit(PATH, { tangents = "kb", continuity = -0.3 })

  it("splits into two splines that trace the same curve", function()
    local t0, t1 = s:domain()
    for _, t in ipairs { 3.3, s:knots()[3], 0.01, t1 - 0.01 } do
      local a, b = s:split(t)
      assert.are.equal(t, select(2, a:domain()))
      assert.are.equal(t, (b:domain()))
      for i = 0, 40 do
        local x = t0 + (t - t0) * i / 40
        near({ a:eval(x) }, { s:eval(x) }, 1e-12)
        local y = t + (t1 - t) * i / 40
        near({ b:eval(y) }, { s:eval(y) }, 1e-12)
      end
    end
    fails_with("t must lie inside the domain", function() return s:split(t0) end)
  end)

  it("flattens within the tolerance", function()
    for _, tol in ipairs { 0.1, 0.01, 1e-4 } do
      local line = s:flatten(tol)
      assert.are.same(PATH[1], line[1])
      near(line[#line], PATH[#PATH], 1e-12)
      -- every sample of the curve is within tol of the polyline
      for _, p in ipairs(s:sample(2000)) do
        local best = math.huge
        for i = 1, #line - 1 do
          local a, b = line[i], line[i + 1]
          local ab = (b[1] - a[1]) * (p[1] - a[1]) + (b[2] - a[2]) * (p[2] - a[2])
          local ll = (b[1] - a[1]) ^ 2 + (b[2] - a[2]) ^ 2
          local u = ll > 0 and math.max(0, math.min(1, ab / ll)) or 0
          best = math.min(best, math.sqrt((a[1] + u * (b[1] - a[1]) - p[1]) ^ 2
                                          + (a[2] + u * (b[2] - a[2]) - p[2]) ^ 2))
        end
        assert.is_true(best <= tol * (1 + 1e-9))
      end
    end
    assert.is_true(#s:flatten(1e-4) > #s:flatten(0.1))
    fails_with("tolerance must be a positive number, got 0", function()
      return s:flatten(0)
    end)
  end)

  it("finds every x where y(x) = y, and integrates", function()
    local x = { 0, 1, 2, 3, 4, 5 }
    local y = spline.fit({ 0, 2, -1, 1, 3, 0 }, { knots = x })
    local r = y:roots(0.5)
    assert.is_true(#r >= 4)
    for i, t in ipairs(r) do
      near(y:eval(t), 0.5, 1e-12)
      if i > 1 then assert.is_true(t > r[i - 1]) end
    end
    assert.are.same({}, y:roots(100))
    -- the integral of a reproduced cubic, against its antiderivative
    local function p(t) return 1 + t - 0.5 * t * t + 0.1 * t ^ 3 end
    local ys = {}
    for i, t in ipairs(x) do ys[i] = p(t) end
    local c = spline.fit(ys, { knots = x, ends = "notaknot" })
    local function P(t) return t + t * t / 2 - t ^ 3 / 6 + 0.025 * t ^ 4 end
    near(c:integral(), P(5) - P(0), 1e-12)
    near(c:integral(1.5, 3.7), P(3.7) - P(1.5), 1e-12)
    near(c:integral(3.7, 1.5), P(1.5) - P(3.7), 1e-12)
    fails_with("roots needs a 1-D spline (got d = 2)", function()
      return s:roots(1)
    end)
    fails_with("the integral needs a 1-D spline", function()
      return s:integral()
    end)
  end)
end)
