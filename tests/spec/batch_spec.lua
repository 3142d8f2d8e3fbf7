-- Batches: spline.array, evaluation into arrays and caller tables, sample.
local spline = require "spline"
local support = require "support"
local near, pack, fails_with = support.near, support.pack, support.fails_with

local PATH = { { 0, 0 }, { 1, 2 }, { 3, 3 }, { 4, 1 }, { 6, 0 } }

describe("spline.array", function()
  it("holds m points of dimension d", function()
    local a = spline.array({ { 1, 2 }, { 3, 4 }, { 5, 6 } })
    assert.are.equal(3, #a)
    assert.are.equal(2, a:dim())
    assert.are.same({ 3, 4 }, pack(a:get(2)))
    assert.are.same({ 5, 6 }, a[3])
    a:set(1, 7, 8)
    a[2] = { 9, 10 }
    assert.are.same({ { 7, 8 }, { 9, 10 }, { 5, 6 } }, a:totable())
    assert.are.equal("userdata", type(a:ptr()))
    assert.are.equal("spline.array: m=3, d=2", tostring(a))
    local z = spline.array(4)
    assert.are.same({ 0, 0, 0, 0 }, z:totable())
    local l = spline.linspace(0, 1, 5)
    assert.are.same({ 0, 0.25, 0.5, 0.75, 1 }, l:totable())
  end)

  it("rejects bad indices and values", function()
    local a = spline.array(2, 3)
    fails_with("index 3 out of range 1..2", function() return a[3] end)
    fails_with("value has 2 coordinates, expected 3", function()
      a[1] = { 1, 2 }
    end)
    fails_with("point 2 has 1 coordinates, expected 2", spline.array,
               { { 1, 2 }, { 3 } })
    fails_with("need at least 2 points", spline.linspace, 0, 1, 1)
  end)
end)

describe("batch evaluation", function()
  local s = spline.fit(PATH, { param = "centripetal" })
  local t0, t1 = s:domain()

  it("evaluates an array of t into an array, equal to one at a time",
     function()
    local ts = spline.linspace(t0 - 0.5, t1 + 0.5, 101)
    local out = s:eval(ts)
    assert.are.equal(101, #out)
    assert.are.equal(2, out:dim())
    for i = 1, 101 do
      assert.are.same(pack(s:eval(ts[i])), pack(out:get(i)))
    end
    local d2 = s:deriv(ts, 2)
    for i = 1, 101, 10 do near(pack(d2:get(i)), pack(s:deriv(ts[i], 2)), 0) end
    local into = spline.array(101, 2)
    assert.are.equal(into, s:eval(ts, into))
    assert.are.same(out:totable(), into:totable())
  end)

  it("fills the caller's table, reusing its point tables", function()
    local ts = { 0.1, 0.7, 1.9 }
    local out = { { 0, 0 }, { 0, 0 } }
    local keep = out[1]
    assert.are.equal(out, s:eval(ts, out))
    assert.are.equal(keep, out[1])
    for i = 1, 3 do near(out[i], pack(s:eval(ts[i])), 0) end
    local y = spline.fit({ 1, 3, 2 })
    local o = y:eval({ 0.5, 1.5 }, {})
    assert.are.same({ y:eval(0.5), y:eval(1.5) }, o)
  end)

  it("samples m points evenly in t, both ends included", function()
    local pts = s:sample(9)
    assert.are.equal(9, #pts)
    assert.are.same(PATH[1], pts[1])
    assert.are.same(PATH[5], pts[9])
    near(pts[5], pack(s:eval((t0 + t1) / 2)), 1e-15)
    local a = s:sample(9, "t", spline.array(9, 2))
    assert.are.same(pts, a:totable())
    local loop = spline.fit({ { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 0 } },
                            { ends = "periodic" })
    local lp = loop:sample(4)
    assert.are.same(lp[1], lp[4])
  end)

  it("rejects bad batches", function()
    fails_with("bad argument #1 to 'sample' (m must be >= 2, got 1)",
               function() return s:sample(1) end)
    fails_with("unknown mode 'arc' (t or length)", function()
      return s:sample(5, "arc")
    end)
    fails_with("out is 4 by 2, expected 5 by 2", function()
      return s:sample(5, "t", spline.array(4, 2))
    end)
    fails_with("ts: an array of dimension 1 expected, got dimension 2",
               function() return s:eval(spline.array(3, 2)) end)
    fails_with("bad argument #2 to 'eval' (out is 3 by 1, expected 3 by 2)",
               function() return s:eval(spline.linspace(0, 1, 3), spline.array(3)) end)
    local e = spline.fit(PATH, { extrapolate = "error" })
    fails_with("ts[2]: t = 100 is outside the domain", function()
      return e:eval(spline.array({ 0, 100 }))
    end)
  end)
end)
