-- The spline object: evaluation, access, metamethods; spline.blend.
local spline = require "spline"
local support = require "support"
local near, pack = support.near, support.pack

local PATH = { { 0, 0 }, { 1, 2 }, { 3, 3 }, { 4, 1 }, { 6, 0 } }

describe("a spline", function()
  local s = spline.fit(PATH, { param = "centripetal" })

  it("evaluates to d values, or to an array of points for an array",
     function()
    local x, y = s:eval(0.7)
    local batch = s:eval({ 0.7, 1.1, 2.0 })
    assert.are.equal(3, #batch)
    near(batch[1], { x, y }, 0)
    near(batch[3], pack(s:eval(2.0)), 0)
    near(pack(s(0.7)), { x, y }, 0)  -- __call is eval
    local y1 = spline.fit({ 3, 1, 2 })
    assert.are.same({ y1:eval(0.5), y1:eval(1.5) }, y1:eval({ 0.5, 1.5 }))
  end)

  it("passes through its points at its knots", function()
    local k = s:knots()
    for i = 1, #PATH do near(pack(s:eval(k[i])), PATH[i], 1e-15) end
  end)

  it("gives derivatives of order 1 (default), 2 and 3", function()
    local t, e = 1.3, 1e-6
    local function at(x, order)  -- order 0 is the point itself
      if order == 0 then return pack(s:eval(x)) end
      return pack(s:deriv(x, order))
    end
    local function fd(order)  -- central difference of the order below
      local lo, hi = at(t - e, order - 1), at(t + e, order - 1)
      return { (hi[1] - lo[1]) / (2 * e), (hi[2] - lo[2]) / (2 * e) }
    end
    near(pack(s:deriv(t)), fd(1), 1e-7)
    near(pack(s:deriv(t, 2)), fd(2), 1e-6)
    near(pack(s:deriv(t, 3)), fd(3), 1e-5)
    near(s:deriv({ t }, 2)[1], pack(s:deriv(t, 2)), 0)
  end)

  it("reports domain, knots, points, tangents, dim and length", function()
    local t0, t1 = s:domain()
    local k = s:knots()
    assert.are.equal(0, t0)
    assert.are.equal(k[#k], t1)
    assert.are.same(PATH, s:points())
    local tan, arriving = s:tangents()
    assert.are.equal(#PATH, #tan)
    assert.is_nil(arriving)  -- C2: one tangent per point
    near(pack(s:deriv(k[3])), tan[3], 1e-13)
    assert.are.equal(2, s:dim())
    assert.are.equal(5, #s)
  end)

  it("gives each segment's coefficients and locates segments", function()
    local B1, B2, B3, B4 = s:coefficients(2)
    local k = s:knots()
    local tau = 0.3
    local x = B1[1] + tau * (B2[1] + tau * (B3[1] + tau * B4[1]))
    near(x, (s:eval(k[2] + tau)), 1e-14)
    local seg, off = s:segment(k[2] + tau)
    assert.are.equal(2, seg)
    near(off, tau, 1e-14)
    support.fails_with("segment 5 out of range 1..4",
                       s.coefficients, s, 5)
  end)

  it("describes itself", function()
    assert.are.equal("spline: n=5, d=2, param=centripetal, ends=natural/natural",
                     tostring(s))
    local p = spline.fit({ 1, 2, 1 }, { knots = { 0, 1, 2 }, ends = "periodic",
                                        extrapolate = "linear" })
    assert.are.equal("spline: n=3, d=1, param=knots, ends=periodic, "
                     .. "extrapolate=linear", tostring(p))
    local m = spline.fit(PATH, { param = 0.3, ends = { { tangent = { 1, 1 } },
                                                       "notaknot" } })
    assert.are.equal("spline: n=5, d=2, param=0.3, ends=tangent/notaknot",
                     tostring(m))
  end)

  it("lets users add methods for every spline", function()
    function spline.methods.midpoint(self)
      local a, b = self:domain()
      return self:eval((a + b) / 2)
    end
    near(pack(s:midpoint()), pack(s:eval(select(2, s:domain()) / 2)), 0)
    spline.methods.midpoint = nil
  end)

  it("has a version", function()
    assert.matches("^spline %d+%.%d+%.%d+$", spline._VERSION)
  end)
end)

describe("spline.blend", function()
  it("gives F1..F4 with F1 + F3 = 1", function()
    for u = 0, 1, 0.125 do
      local F1, F2, F3, F4 = spline.blend(u, 2)
      near(F1 + F3, 1, 1e-15)
      near(F1, 2 * u ^ 3 - 3 * u ^ 2 + 1, 1e-15)
      near(F2, (u ^ 3 - 2 * u ^ 2 + u) * 2, 1e-15)
      near(F4, (u ^ 3 - u ^ 2) * 2, 1e-15)
    end
  end)

  it("gives derivatives with respect to u, h defaulting to 1", function()
    assert.are.same({ 0, 1, 0, 0 }, pack(spline.blend(0, nil, 1)))
    assert.are.same({ -6, -4, 6, -2 }, pack(spline.blend(0, 1, 2)))
    assert.are.same({ 12, 6, -12, 6 }, pack(spline.blend(0.4, 1, 3)))
  end)

  it("rebuilds a fitted segment from its points and tangents", function()
    local s = spline.fit(PATH)
    local k, P, T = s:knots(), s:points(), s:tangents()
    local h, u = k[3] - k[2], 0.35
    local F1, F2, F3, F4 = spline.blend(u, h)
    local x = F1 * P[2][1] + F2 * T[2][1] + F3 * P[3][1] + F4 * T[3][1]
    near(x, (s:eval(k[2] + u * h)), 1e-13)
  end)
end)
