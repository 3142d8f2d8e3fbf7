-- The bending energy (s:energy) and the largest curvature
-- (s:max_curvature): closed forms, Gauss quadrature of |P''|^2 from
-- s:deriv, dense sampling of s:curvature, and the errors.
local spline = require "spline"
local support = require "support"
local near, fails_with = support.near, support.fails_with

-- 3-point Gauss-Legendre of |P''(t)|^2 on each piece of [a, b] between
-- knots: exact for the piecewise quadratic.
local GX = { -math.sqrt(0.6), 0, math.sqrt(0.6) }
local GW = { 5 / 9, 8 / 9, 5 / 9 }
local function quadrature(s, a, b)
  local T, total = s:knots(), 0
  for k = 1, #T - 1 do
    local lo, hi = math.max(a, T[k]), math.min(b, T[k + 1])
    if hi > lo then
      for i = 1, 3 do
        local v = { s:deriv(0.5 * (lo + hi) + 0.5 * (hi - lo) * GX[i], 2) }
        local q = 0
        for j = 1, #v do q = q + v[j] ^ 2 end
        total = total + 0.5 * (hi - lo) * GW[i] * q
      end
    end
  end
  return total
end

local CUBIC = { points = { { 0, 0 }, { 1, 1 } },  -- (t, t^3) on [0, 1]
                opts = { knots = { 0, 1 }, tangents = { { 1, 0 }, { 1, 3 } } } }

describe("s:energy", function()
  it("is exact for a single cubic", function()
    local s = spline.fit(CUBIC.points, CUBIC.opts)
    near(s:energy(), 12, 1e-15)
    near(s:energy(0.2, 0.7), 12 * (0.7 ^ 3 - 0.2 ^ 3), 1e-14)
    near(s:energy(0.7, 0.2), 12 * (0.7 ^ 3 - 0.2 ^ 3), 1e-14)
    near(s:energy(0.5), 12 * (1 - 0.125), 1e-14)  -- t1 defaults to T_n
    local y = spline.fit({ 0, 1 }, { knots = { 0, 1 }, tangents = { 0, 3 } })
    near(y:energy(), 12, 1e-15)  -- y(x) = x^3: the integral of y''^2
  end)

  it("matches quadrature of s:deriv(t, 2) under every kind of fit",
     function()
    local pts = {}
    for i = 1, 15 do
      local a = 0.8 * i
      pts[i] = { i + math.cos(a), math.sin(1.7 * a) * (1 + i % 3), 0.2 * a }
    end
    for _, opts in ipairs {
      {}, { param = "centripetal", ends = "notaknot" },
      { tangents = "kb", continuity = 0.4 }, { tangents = "pchip" },
      { ends = "bessel", param = "uniform" },
    } do
      local s = spline.fit(pts, opts)
      local t0, t1 = s:domain()
      near(s:energy(), quadrature(s, t0, t1), 1e-12)
      local a, b = t0 + 0.31 * (t1 - t0), t0 + 0.77 * (t1 - t0)
      near(s:energy(a, b), quadrature(s, a, b), 1e-12)
    end
    local loop = spline.fit(support.ellipse(16, 3, 1), { ends = "periodic" })
    local t0, t1 = loop:domain()
    near(loop:energy(), quadrature(loop, t0, t1), 1e-12)
  end)

  it("refuses a range outside the domain", function()
    local s = spline.fit(CUBIC.points, CUBIC.opts)
    fails_with("bad argument #1 to 'energy' (the range [0, 2] is not inside "
               .. "the domain [0, 1])", function() return s:energy(0, 2) end)
    fails_with("number expected", function() return s:energy("a") end)
  end)
end)

describe("s:max_curvature", function()
  it("finds the closed form's maximum, to 1e-9 in t", function()
    local s = spline.fit(CUBIC.points, CUBIC.opts)
    local tstar = 45 ^ -0.25
    local k, t = s:max_curvature()
    assert.is_true(math.abs(t - tstar) <= 1e-9)
    near(k, 6 * tstar / 1.2 ^ 1.5, 1e-14)
    local k2, t2 = s:max_curvature(0.6, 0.9)  -- falling all along: the start
    assert.are.equal(0.6, t2)
    near(k2, s:curvature(0.6), 1e-14)
    local y = spline.fit({ 0, 1 }, { knots = { 0, 1 }, tangents = { 0, 3 } })
    local ky, ty = y:max_curvature()  -- the graph of x^3
    assert.is_true(math.abs(ty - tstar) <= 1e-9)
    near(ky, k, 1e-14)
  end)

  it("is never below a dense sample of s:curvature", function()
    local s = spline.fit({ { 0, 0 }, { 1, 2 }, { 3, 3 }, { 4, 1 }, { 6, 0 },
                           { 7, 2 }, { 7.5, 4 } })
    local k, t = s:max_curvature()
    local t0, t1 = s:domain()
    local best, tb = 0, 0
    for i = 0, 60000 do
      local tt = t0 + (t1 - t0) * i / 60000
      local kk = s:curvature(tt)
      if kk > best then best, tb = kk, tt end
    end
    assert.is_true(k >= best * (1 - 1e-14) and k <= best * (1 + 1e-4))
    assert.is_true(math.abs(t - tb) <= 1e-3)
    near(s:curvature(t), k, 1e-12)  -- C2: the curvature is continuous
  end)

  it("refuses a range outside the domain", function()
    local s = spline.fit(CUBIC.points, CUBIC.opts)
    fails_with("bad argument #1 to 'max_curvature' (the range [-1, 1] is "
               .. "not inside", function() return s:max_curvature(-1) end)
  end)
end)
