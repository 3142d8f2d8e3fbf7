-- s:set, s:insert, s:remove, s:append: an edit is a fresh fit of the
-- edited points, for every rule.
local spline = require "spline"
local support = require "support"
local near, fails_with = support.near, support.fails_with

local PATH = { { 0, 0 }, { 1, 2 }, { 3, 3 }, { 4, 1 }, { 6, 0 }, { 7, 2 },
               { 8, 4 } }

local function same(a, b)
  assert.are.equal(#b, #a)
  near(a:knots(), b:knots(), 1e-13)
  near(a:points(), b:points(), 0)
  local ao, ai = a:tangents()
  local bo, bi = b:tangents()
  near(ao, bo, 1e-11)
  if bi then near(ai, bi, 1e-11) end
  local t0, t1 = b:domain()
  for i = 0, 50 do
    local t = t0 + (t1 - t0) * i / 50
    near({ a:eval(t) }, { b:eval(t) }, 1e-11)
  end
end

local function edited(points, op, k, p)
  local c = {}
  for i, v in ipairs(points) do c[i] = v end
  if op == "set" then c[k] = p
  elseif op == "insert" then table.insert(c, k, p)
  else table.remove(c, k) end
  return c
end

local OPTIONS = {
  {},
  { ends = "notaknot", param = "centripetal" },
  { tangents = "catmullrom", param = "centripetal" },
  { tangents = "cardinal", tension = 0.4 },
  { tangents = "kb", tension = 0.1, continuity = 0.3, bias = -0.2 },
  { tangents = "akima" },
  { tangents = "makima", param = "uniform" },
  { tangents = "pchip" },
  { ends = { "bessel", "parabolic" } },                     -- scripted ends
  { param = function(p, q) return math.abs(q[1] - p[1]) + 0.5 end },
  { tangents = function(points)
      local t = {}
      for i, p in ipairs(points) do t[i] = { 1, p[2] } end
      return t
    end },
}

describe("editing a spline", function()
  for i, opts in ipairs(OPTIONS) do
    it("gives a fresh fit's curve, options " .. i, function()
      local P = { 2.5, 2.5 }
      for k = 1, #PATH do
        local s = spline.fit(PATH, opts)
        assert.are.equal(s, s:set(k, { PATH[k][1] + 0.2, PATH[k][2] - 0.3 }))
        same(s, spline.fit(edited(PATH, "set", k,
                                  { PATH[k][1] + 0.2, PATH[k][2] - 0.3 }), opts))
      end
      for k = 1, #PATH + 1 do
        local s = spline.fit(PATH, opts):insert(k, P)
        same(s, spline.fit(edited(PATH, "insert", k, P), opts))
      end
      for k = 1, #PATH do
        local s = spline.fit(PATH, opts):remove(k)
        same(s, spline.fit(edited(PATH, "remove", k), opts))
      end
      local s = spline.fit(PATH, opts):append({ 9, 3 })
      same(s, spline.fit(edited(PATH, "insert", #PATH + 1, { 9, 3 }), opts))
    end)
  end

  it("keeps a periodic curve closed", function()
    local loop = { { 0, 0 }, { 2, -1 }, { 4, 0 }, { 5, 2 }, { 3, 4 }, { 0, 0 } }
    local s = spline.fit(loop, { ends = "periodic" })
    s:set(1, { 0.5, 0.5 })
    local pts = s:points()
    assert.are.same(pts[1], pts[#pts])
    s:append({ 1, 2 })  -- before the closing point
    local c = { { 0.5, 0.5 }, { 2, -1 }, { 4, 0 }, { 5, 2 }, { 3, 4 }, { 1, 2 },
                { 0.5, 0.5 } }
    same(s, spline.fit(c, { ends = "periodic" }))
  end)

  it("takes a knot where the spline uses the caller's knots", function()
    local s = spline.fit({ 0, 1, 0, 2 }, { knots = { 0, 1, 2, 4 } })
    s:insert(4, 5, { knot = 3 })
    same(s, spline.fit({ 0, 1, 0, 5, 2 }, { knots = { 0, 1, 2, 3, 4 } }))
    s:append(1, { knot = 6 })
    assert.are.same({ 0, 1, 2, 3, 4, 6 }, s:knots())
    fails_with("bad argument #3 to 'insert' (this spline's knots are the "
               .. "caller's: the inserted point needs its knot, between 0 "
               .. "and 1)", function() return s:insert(2, 1) end)
    fails_with("needs its knot, above 6", function() return s:append(1) end)
    fails_with("the inserted knot (5) must lie strictly between",
               function() return s:insert(2, 1, { knot = 5 }) end)
  end)

  it("takes a tangent where the tangents are given", function()
    local s = spline.fit({ 0, 1, 0 }, { tangents = { 1, 0, -1 } })
    s:insert(2, 0.5, { tangent = 0.7 })
    assert.are.same({ 1, 0.7, 0, -1 }, s:tangents())
    fails_with("needs a tangent for the inserted point",
               function() return s:insert(2, 0.5) end)
  end)
end)

describe("bad edits", function()
  local s = spline.fit(PATH)

  it("rejects an index out of range", function()
    fails_with("bad argument #1 to 'set' (position 8 out of range 1..7)",
               function() return s:set(8, { 0, 0 }) end)
    fails_with("bad argument #1 to 'insert' (position 0 out of range 1..8)",
               function() return s:insert(0, { 0, 0 }) end)
    fails_with("bad argument #1 to 'remove' (position 9 out of range 1..7)",
               function() return s:remove(9) end)
    fails_with("bad argument #1 to 'remove' (integer expected, got "
               .. "non-integer number)", function() return s:remove(1.5) end)
    local loop = spline.fit({ { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 0 } },
                            { ends = "periodic" })
    fails_with("position 1 out of range 2..3", function()
      return loop:remove(1)
    end)
  end)

  it("rejects an edit that would make a zero-length segment, and changes "
     .. "nothing", function()
    local before = s:points()
    fails_with("bad argument #2 to 'set' (segment 3 has zero length: points "
               .. "3 and 4 coincide)", function() return s:set(3, PATH[4]) end)
    fails_with("segment 4 has zero length", function()
      return s:insert(4, PATH[4])
    end)
    assert.are.same(before, s:points())
    local scripted = spline.fit(PATH, { ends = { "bessel", "natural" } })
    fails_with("bad argument #2 to 'set' (segment 1 has zero length",
               function() return scripted:set(2, PATH[1]) end)
    assert.are.same(before, scripted:points())
  end)

  it("rejects a bad point", function()
    fails_with("bad argument #2 to 'set' (point has 3 coordinates, expected 2)",
               function() return s:set(1, { 1, 2, 3 }) end)
    fails_with("point 1, coordinate 2 is not finite", function()
      return s:set(1, { 1, 0 / 0 })
    end)
    fails_with("bad argument #1 to 'append' (point: table of numbers "
               .. "expected, got string)", function() return s:append("x") end)
  end)

  it("rejects removing below the minimum", function()
    local two = spline.fit({ 1, 2 })
    fails_with("a spline needs at least 2 points", function()
      return two:remove(1)
    end)
    local loop = spline.fit({ { 0, 0 }, { 2, -1 }, { 1, 2 }, { 0, 0 } },
                            { ends = "periodic", tangents = "akima" })
    loop:remove(2)  -- 3 points: the fewest a closed curve has
    fails_with("this spline needs at least 3", function()
      return loop:remove(2)
    end)
  end)
end)
