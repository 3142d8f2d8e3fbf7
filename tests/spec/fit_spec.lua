-- spline.fit: every option of the contract, scripted pieces, presets.
local spline = require "spline"
local support = require "support"
local near, pack = support.near, support.pack

-- SciPy 1.10.1 CubicSpline(x, y, bc_type=...) values (tests/tools).
local X = { 0.0, 1.0, 2.5, 3.6, 5.0, 7.0 }
local Y = { 0.0, 1.2, -0.5, 2.0, 1.1, -1.0 }
local SCIPY = {
  natural = { [1.7] = 0.20927209551229775, [4.2] = 2.175682247523626,
              [7.6] = -1.5045767153200782 },
}

local PATH = { { 0, 0 }, { 1, 2 }, { 3, 3 }, { 4, 1 }, { 6, 0 }, { 7, 2 } }

describe("spline.fit", function()
  describe("1-D y(x) with knots", function()
    it("matches SciPy's natural spline, inside and outside", function()
      local s = spline.fit(Y, { knots = X })
      for t, y in pairs(SCIPY.natural) do near(s:eval(t), y, 1e-12) end
    end)

    it("interpolates the data exactly", function()
      local s = spline.fit(Y, { knots = X, ends = "notaknot" })
      for i = 1, #X do assert.are.equal(Y[i], s:eval(X[i])) end
    end)

    it("accepts 1-D points as one-element tables", function()
      local a = spline.fit(Y, { knots = X })
      local pts = {}
      for i, y in ipairs(Y) do pts[i] = { y } end
      local b = spline.fit(pts, { knots = X })
      assert.are.equal(a:eval(2.2), b:eval(2.2))
    end)

    it("reproduces a cubic under notaknot and clamped ends", function()
      local function p(t) return 1 - 2 * t + 0.5 * t ^ 2 + 0.3 * t ^ 3 end
      local function dp(t) return -2 + t + 0.9 * t ^ 2 end
      local xs = { -1, -0.3, 0.4, 2, 2.2, 3.5 }
      local ys = {}
      for i, x in ipairs(xs) do ys[i] = p(x) end
      local nak = spline.fit(ys, { knots = xs, ends = "notaknot" })
      local cl = spline.fit(ys, { knots = xs, ends = {
        { tangent = dp(-1) }, { tangent = dp(3.5) } } })
      for t = -1.5, 4, 0.25 do
        near(nak:eval(t), p(t), 1e-12)
        near(cl:eval(t), p(t), 1e-12)
        near(cl:deriv(t), dp(t), 1e-12)
      end
    end)
  end)

  describe("opts.param", function()
    it("defaults to chord lengths", function()
      local k = spline.fit(PATH):knots()
      near(k[2], math.sqrt(5))
      near(k[3] - k[2], math.sqrt(5))
      near(k[4] - k[3], math.sqrt(5))
    end)

    it("knows uniform, centripetal and an exponent alpha", function()
      local u = spline.fit(PATH, { param = "uniform" }):knots()
      local c = spline.fit(PATH, { param = "centripetal" }):knots()
      local a = spline.fit(PATH, { param = 0.25 }):knots()
      assert.are.same({ 0, 1, 2, 3, 4, 5 }, u)
      near(c[2], 5 ^ 0.25)
      near(a[2], 5 ^ 0.125)
      near(spline.fit(PATH, { param = 0.5 }):knots(), c)
    end)

    it("takes explicit lengths", function()
      local s = spline.fit(PATH, { param = { 1, 2, 0.5, 1, 3 } })
      assert.are.same({ 0, 1, 3, 3.5, 4.5, 7.5 }, s:knots())
    end)

    it("calls a function once per segment with the points as given",
       function()
      local seen = {}
      local s = spline.fit(PATH, { param = function(p, q, k)
        seen[#seen + 1] = { p, q, k }
        return k
      end })
      assert.are.equal(5, #seen)
      assert.are.equal(PATH[3], seen[3][1])  -- the user's own table
      assert.are.equal(PATH[4], seen[3][2])
      assert.are.same({ 0, 1, 3, 6, 10, 15 }, s:knots())
      assert.matches("param=function", tostring(s))
    end)

    it("finds scripted presets by name, and user-registered ones", function()
      local m = spline.fit(PATH, { param = "manhattan" })
      near(m:knots()[2], 3)
      spline.params.doubled = function(p, q)
        return 2 * math.sqrt((q[1] - p[1]) ^ 2 + (q[2] - p[2]) ^ 2)
      end
      local d = spline.fit(PATH, { param = "doubled" })
      near(d:knots()[2], 2 * math.sqrt(5))
      assert.matches("param=doubled", tostring(d))
      spline.params.doubled = nil
    end)

    it("is overridden by opts.knots", function()
      local s = spline.fit(PATH, { param = "uniform",
                                   knots = { 0, 2, 3, 5, 6, 9 } })
      assert.are.same({ 0, 2, 3, 5, 6, 9 }, s:knots())
    end)
  end)

  describe("opts.ends", function()
    local function second_at(s, t) return pack(s:deriv(t, 2)) end

    it("defaults to natural: P'' = 0 at both ends", function()
      local s = spline.fit(PATH)
      local t0, t1 = s:domain()
      near(second_at(s, t0), { 0, 0 })
      near(second_at(s, t1), { 0, 0 }, 1e-11)
    end)

    it("sets each end on its own: tangent, second, notaknot", function()
      local s = spline.fit(PATH, { ends = { { tangent = { 1, 0 } },
                                            { second = { 0, 2 } } } })
      local t0, t1 = s:domain()
      near(pack(s:deriv(t0)), { 1, 0 })
      near(second_at(s, t1), { 0, 2 }, 1e-11)
      local n = spline.fit(PATH, { ends = { "notaknot", "natural" } })
      local k = n:knots()
      local e = 1e-9  -- P''' continuous at P_2
      near(pack(n:deriv(k[2] - e, 3)), pack(n:deriv(k[2] + e, 3)), 1e-6)
    end)

    it("closes the curve: periodic and anticyclic", function()
      local loop = { { 0, 0 }, { 2, -1 }, { 4, 0 }, { 5, 2 }, { 0, 3 },
                     { 0, 0 } }
      local p = spline.fit(loop, { ends = "periodic" })
      local t0, t1 = p:domain()
      near(pack(p:deriv(t0)), pack(p:deriv(t1)), 1e-11)
      near(second_at(p, t0), second_at(p, t1), 1e-10)
      near(pack(p:eval(t1 + 0.3)), pack(p:eval(t0 + 0.3)), 1e-12)
      local a = spline.fit(loop, { ends = "anticyclic" })
      local d0, d1 = pack(a:deriv(t0)), pack(a:deriv(t1))
      near(d0, { -d1[1], -d1[2] }, 1e-11)
    end)

    it("closes a curve whose last point is the first up to rounding",
       function()
      local pts = support.ellipse(8, 1, 1)
      local s = spline.fit(pts, { ends = "periodic", param = "centripetal" })
      assert.are.same(s:points()[1], s:points()[9])
    end)

    it("runs a scripted end condition with side, points and lengths",
       function()
      local calls = {}
      local function clamp_zero(side, points, lengths)
        calls[#calls + 1] = { side, points, lengths }
        return 1, 0, { 0, 0 }  -- P'_end = 0
      end
      local s = spline.fit(PATH, { ends = { clamp_zero, clamp_zero } })
      assert.are.equal("first", calls[1][1])
      assert.are.equal("last", calls[2][1])
      assert.are.equal(PATH, calls[1][2])
      near(calls[1][3], { math.sqrt(5), math.sqrt(5), math.sqrt(5),
                          math.sqrt(5), math.sqrt(5) })
      local t0, t1 = s:domain()
      near(pack(s:deriv(t0)), { 0, 0 })
      near(pack(s:deriv(t1)), { 0, 0 }, 1e-12)
      assert.matches("ends=function/function", tostring(s))
    end)

    it("accepts a fixed row {a, b, r}", function()
      local s = spline.fit(PATH, { ends = { { a = 0, b = 1, r = { 2, 1 } },
                                            "natural" } })
      near(s:tangents()[2], { 2, 1 }, 1e-12)  -- P'_2 = r: needs pivoting
    end)

    it("has a Bessel preset: the parabola through the end points",
       function()
      local s = spline.fit(Y, { knots = X, ends = "bessel" })
      local h1, h2 = X[2] - X[1], X[3] - X[2]
      local D1, D2 = (Y[2] - Y[1]) / h1, (Y[3] - Y[2]) / h2
      near(s:deriv(X[1]), ((2 * h1 + h2) * D1 - h1 * D2) / (h1 + h2))
      local g1, g2 = X[6] - X[5], X[5] - X[4]
      local E1, E2 = (Y[6] - Y[5]) / g1, (Y[5] - Y[4]) / g2
      near(s:deriv(X[6]), ((2 * g1 + g2) * E1 - g1 * E2) / (g1 + g2), 1e-12)
    end)

    it("has a parabolic run-out preset: P''_1 = P''_2", function()
      local s = spline.fit(PATH, { ends = { "parabolic", "parabolic" } })
      local k = s:knots()
      near(second_at(s, k[1]), second_at(s, k[2]), 1e-11)
      near(second_at(s, k[5]), second_at(s, k[6]), 1e-10)
      near(pack(s:deriv(k[1] + 0.1, 3)), { 0, 0 }, 1e-10)
    end)

    it("handles the smallest cases", function()
      local line = spline.fit({ { 1, 2 }, { 4, 6 } })
      near(pack(line:eval(2.5)), { 2.5, 4 })
      local flat = spline.fit({ { 1, 2 }, { 4, 6 } }, { ends = "anticyclic" })
      near(flat:tangents(), { { 0, 0 }, { 0, 0 } })
      local para = spline.fit({ 0, 1, 0 }, { knots = { 0, 1, 3 },
                                            ends = "notaknot" })
      for t = 0, 3, 0.5 do near(para:eval(t), -t * t / 2 + 1.5 * t) end
    end)
  end)

  describe("opts.extrapolate", function()
    local s = {}
    for _, mode in ipairs { "cubic", "linear", "clamp", "nan", "error" } do
      s[mode] = spline.fit(Y, { knots = X, extrapolate = mode })
    end

    it("continues the end cubic by default", function()
      near(s.cubic:eval(7.6), SCIPY.natural[7.6], 1e-12)
    end)

    it("follows the end tangent line, clamps, or gives NaN", function()
      local v = s.linear:deriv(7)
      near(s.linear:eval(8), -1 + v)
      near(s.linear:deriv(8, 2), 0)
      assert.are.equal(-1, s.clamp:eval(100))
      assert.are.equal(0, s.clamp:eval(-100))
      local x = s.nan:eval(-0.1)
      assert.is_true(x ~= x)
    end)

    it("raises on request, naming t and the domain", function()
      support.fails_with("t = 8 is outside the domain [0, 7]",
                         s.error.eval, s.error, 8)
      assert.are.equal(-1, s.error:eval(7))
    end)

    it("wraps a periodic spline whatever the mode", function()
      local p = spline.fit({ 0, 1, 0, -1, 0 }, { knots = { 0, 1, 2, 3, 4 },
                           ends = "periodic", extrapolate = "error" })
      near(p:eval(9.5), p:eval(1.5), 1e-12)
      near(p:eval(-2.5), p:eval(1.5), 1e-12)
    end)
  end)

  describe("3-D curves", function()
    it("fits a closed helix-like loop, C2 at every joint", function()
      local pts = {}
      for i = 0, 12 do
        local a = 2 * math.pi * i / 12
        pts[#pts + 1] = { math.cos(a), math.sin(a), 0.2 * math.sin(2 * a) }
      end
      local s = spline.fit(pts, { ends = "periodic", param = "centripetal" })
      local k = s:knots()
      for i = 2, #k - 1 do
        for order = 1, 2 do
          local e = 1e-7
          near(pack(s:deriv(k[i] - e, order)), pack(s:deriv(k[i] + e, order)),
               1e-5)
        end
      end
      assert.are.equal(3, s:dim())
      assert.are.equal(3, select("#", s:eval(0.5)))
    end)
  end)
end)
