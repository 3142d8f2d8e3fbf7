-- What a new user meets in the first hour: derived objects after edits,
-- end conditions under local rules, exactness at knots, errors that say
-- what and where (with the caller's line), unknown options, misuse.
local spline = require "spline"
local support = require "support"
local near, pack, fails_with = support.near, support.pack, support.fails_with

local PATH = { { 0, 0 }, { 1, 2 }, { 3, 3 }, { 4, 1 }, { 6, 0 } }
local HERE = "first_hour_spec.lua:%d+: "

-- Every edit kind, as a function of a spline, and what it does to a table
-- of points.
local EDITS = {
  set = function(s) return s:set(2, { 1.5, 2.5 }) end,
  insert = function(s) return s:insert(3, { 2, 2.8 }) end,
  remove = function(s) return s:remove(3) end,
  append = function(s)
    if s:closed() then return s:insert(#s, { 1, -1 }) end
    return s:append({ 7, 2 })
  end,
}

local function curve(closed)
  if closed then
    return spline.fit(support.ellipse(6, 3, 2), { ends = "periodic" })
  end
  return spline.fit(PATH, { param = "centripetal" })
end

describe("derived objects follow every edit", function()
  for _, closed in ipairs { false, true } do
    for name, edit in pairs(EDITS) do
      it(("%s, %s curve"):format(name, closed and "closed" or "open"),
         function()
        local s = curve(closed)
        local view = s:by_length()
        local L0 = view:length()
        assert.are.equal(L0, s:length())   -- the length table, now cached
        s:closest({ 1, 1 })                -- the boxes, now cached
        local lo0 = pack(s:bounds())
        local frames0 = s:frames(5)        -- frames are a snapshot (a table)
        edit(s)
        local r = s:recipe()
        local fresh = spline.fit(r.points, r)
        local L = fresh:length()
        assert.are_not.equal(L0, L)
        assert.are.equal(L, s:length())          -- not the old table
        assert.are.equal(L, view:length())       -- the view is of s
        near({ view:eval(0.4 * L) }, { fresh:eval(fresh:at_length(0.4 * L)) },
             1e-12)
        if closed then                           -- wraps at the new length
          near({ view:eval(L + 0.25) }, { view:eval(0.25) }, 1e-12)
        end
        local t, dist = s:closest({ 1, 1 })      -- not the old boxes
        local ft, fdist = fresh:closest({ 1, 1 })
        near(t, ft, 1e-12)
        near(dist, fdist, 1e-12)
        near(pack(s:bounds()), pack(fresh:bounds()), 0)
        assert.is_true(#frames0 == 5 and lo0 ~= nil)
      end)
    end
  end

  it("follows the edits of a scripted fit too", function()
    local s = spline.fit(PATH, { param = function() return 1 end })
    local view = s:by_length()
    s:append({ 9, 9 })
    assert.are.equal(s:length(), view:length())
    near(view:length(), spline.fit(s:points(), { param = "uniform" }):length(),
         1e-12)
  end)
end)

describe("end conditions under a local rule", function()
  local RULES = { "catmullrom", "cardinal", "kb", "finitediff" }

  -- P''' on either side of knot k (coefficients B4 of segments k-1 and k).
  local function jump3(s, k)
    local a = select(4, s:coefficients(k - 1))
    local b = select(4, s:coefficients(k))
    return { 6 * a[1], 6 * a[2] }, { 6 * b[1], 6 * b[2] }
  end

  it("not-a-knot: P''' continuous at the second and second-to-last knot",
     function()
    for _, rule in ipairs(RULES) do
      local s = spline.fit(PATH, { tangents = rule, ends = "notaknot",
                                   param = "centripetal", tension = 0.3,
                                   continuity = 0.2 })
      local l, r = jump3(s, 2)
      near(l, r, 1e-12)
      l, r = jump3(s, #PATH - 1)
      near(l, r, 1e-12)
    end
  end)

  it("natural: P'' = 0 at the end; a row is that row", function()
    for _, rule in ipairs(RULES) do
      local s = spline.fit(PATH, { tangents = rule,
                                   ends = { "natural", { a = 2, b = -1, r = { 1, 1 } } } })
      local t0, t1 = s:domain()
      near({ s:deriv(t0, 2) }, { 0, 0 }, 1e-12)
      local out = { s:deriv(t1) }              -- P'_end
      local k = #PATH - 1                      -- the neighbour, on the end segment
      local B = { s:coefficients(k) }
      near({ 2 * out[1] - B[2][1], 2 * out[2] - B[2][2] }, { 1, 1 }, 1e-12)
    end
  end)
end)

describe("exactness at the knots", function()
  it("eval is the stored point and deriv the stored tangent, bit for bit",
     function()
    local xs, ys = { 0 }, {}
    for i = 1, 30 do
      xs[i + 1] = xs[i] + 0.1 + (i * 7919 % 13) / 17
      ys[i] = (i * 104729 % 97) / 7
    end
    ys[31] = 1
    for _, rule in ipairs { "c2", "kb", "akima", "pchip" } do
      local s = spline.fit(ys, { knots = xs, tangents = rule, continuity = 0.4 })
      local out, arriving = s:tangents()
      arriving = arriving or out
      for i = 1, #xs do
        assert.are.equal(ys[i], s:eval(xs[i]))
        assert.are.equal(i == #xs and arriving[i] or out[i], s:deriv(xs[i]))
      end
    end
  end)
end)

describe("akima and makima", function()
  it("do not overflow on a step of 1e6 sqrt(DBL_MAX)", function()
    local A = 1e6 * math.sqrt(1.7976931348623157e308)
    local xs, ys, unit = {}, {}, {}
    for i = 1, 9 do
      local h = i < 4 and 0 or i == 4 and 0.5 or 1
      xs[i], ys[i], unit[i] = i, A * h, h
    end
    for _, rule in ipairs { "akima", "makima" } do
      local s = spline.fit(ys, { knots = xs, tangents = rule })
      local u = spline.fit(unit, { knots = xs, tangents = rule })
      near(s:eval(2.5) / A, u:eval(2.5), 1e-15)
      near(s:tangents()[4] / A, u:tangents()[4], 1e-15)
    end
  end)
end)

describe("errors a user can act on", function()
  local s = spline.fit(PATH)

  it("carry the caller's line, for methods as for fit", function()
    -- (not tail calls: a tail call leaves no line of the caller's behind)
    local cases = {
      function() s:set(99, { 0, 0 }) end,
      function() s:eval("x") end,
      function() s:at_length(-5) end,
      function() s:coefficients(0) end,
      function() s:sample(1) end,
      function() spline.fit(PATH, { parm = 1 }) end,
      function() s:by_length():eval(-5) end,
      function() spline.dump({}) end,
      function() s:frames(1) end,
      function() s:flatten(0) end,
    }
    for _, f in ipairs(cases) do
      local err = fails_with("bad argument", f)
      assert.matches(HERE, err)
    end
  end)

  it("number arguments as lauxlib does, whether s:m() or s.m(s)", function()
    fails_with("bad argument #1 to 'set' (position 99 out of range 1..5)",
               function() return s:set(99, { 0, 0 }) end)
    local ok, err = pcall(function() s.set(s, 99, { 0, 0 }) end)
    assert.is_false(ok)
    assert.matches("bad argument #2 to 'set'", err)
    fails_with("bad argument #1 to 'coefficients'", function()
      return s:coefficients(9)
    end)
    ok, err = pcall(function() s.coefficients(s, 9) end)
    assert.matches("bad argument #2 to 'coefficients'", err)
  end)

  it("unknown option keys, with the closest name", function()
    fails_with("bad argument #2 to 'fit' (unknown option 'tangent' (did you "
               .. "mean 'tangents'?))", spline.fit, PATH, { tangent = "pchip" })
    fails_with("unknown option 'parm' (did you mean 'param'?)", spline.fit,
               PATH, { parm = "uniform" })
    fails_with("bad argument #2 to 'fit' (unknown option 'bogus' (known: "
               .. "bias, continuity, ends, extrapolate, knots, param, "
               .. "tangents, tangents_in, tension))", spline.fit, PATH,
               { bogus = 1 })
    fails_with("unknown option [1] (keys are names: bias, continuity, ",
               spline.fit, PATH, { "uniform" })
    fails_with("opts.ends[2]: unknown key 'secnd' (did you mean 'second'?)",
               spline.fit, PATH, { ends = { "natural", { secnd = { 0, 0 } } } })
    fails_with("opts.ends[1]: unknown key 'second'", spline.fit, PATH,
               { ends = { { tangent = { 1, 0 }, second = { 0, 0 } }, "natural" } })
    local y = spline.fit({ 0, 1, 0 }, { knots = { 0, 1, 2 } })
    fails_with("bad argument #3 to 'insert' (unknown key 'knt' (did you mean "
               .. "'knot'?))", function() return y:insert(2, 1, { knt = 0.5 }) end)
    -- a scripted piece is not run when the options have a typo
    local ran = false
    fails_with("unknown option 'tangnets'", spline.fit, PATH, {
      param = function() ran = true return 1 end, tangnets = "pchip" })
    assert.is_false(ran)
    -- the recipe given back whole is fine: its points are fit's points
    local r = s:recipe()
    near({ spline.fit(r.points, r):eval(2) }, { s:eval(2) }, 0)
    fails_with("unknown option 'points'", spline.fit, PATH, { points = {} })
  end)

  it("name the misuse", function()
    fails_with("called as spline:fit(...); use spline.fit(points [, opts]), "
               .. "with a dot", function() return spline:fit(PATH) end)
    local view = s:by_length()
    fails_with("a by-length view expected, got number: call it as "
               .. "view:eval(...)", function() return view.eval(1) end)
    fails_with("the inserted point needs its knot, between 0 and 1",
               function()
      return spline.fit({ 0, 1, 0 }, { knots = { 0, 1, 2 } }):insert(2, 1)
    end)
    fails_with("bad argument #1 to 'bounds' (segment 0 out of range 1..4)",
               function() return s:bounds(0) end)
    fails_with("bad argument #1 to 'dump' (spline expected, got table)",
               spline.dump, {})
    fails_with("bad argument #1 to 'dump' (spline expected, got nil)",
               spline.dump, nil)
  end)

  it("frames refuse a normal that cannot be one", function()
    local s3 = spline.fit({ { 0, 0, 0 }, { 1, 1, 0 }, { 2, 0, 1 } })
    fails_with("normal: the zero vector has no direction", function()
      return s3:frames(5, "t", { 0, 0, 0 })
    end)
    fails_with("normal: coordinate 2 is not a finite number (nan)", function()
      return s3:frames(5, "t", { 0, 0 / 0, 1 })
    end)
    fails_with("normal: 3 coordinates expected, got 2", function()
      return s3:frames(5, "t", { 0, 1 })
    end)
    fails_with("normal: a table of 3 numbers expected, got string", function()
      return s3:frames(5, "t", "up")
    end)
    local t1 = { s3:deriv(0) }
    fails_with("normal: parallel to the tangent", function()
      return s3:frames(5, "t", t1)
    end)
  end)
end)

describe("tostring", function()
  it("shows only what applies", function()
    assert.are.equal("spline: n=5, d=2, param=chord, ends=natural/natural",
                     tostring(spline.fit(PATH)))
    assert.are.equal("spline: n=5, d=2, param=chord, tangents=pchip",
                     tostring(spline.fit(PATH, { tangents = "pchip" })))
    assert.are.equal("spline: n=7, d=2, param=chord, ends=periodic, "
                     .. "tangents=akima",
                     tostring(spline.fit(support.ellipse(6, 2, 1),
                                         { ends = "periodic", tangents = "akima" })))
    assert.are.equal("spline: n=5, d=2, param=uniform, ends=notaknot/natural, "
                     .. "extrapolate=clamp",
                     tostring(spline.fit(PATH, { param = "uniform",
                                                 ends = { "notaknot", "natural" },
                                                 extrapolate = "clamp" })))
  end)
end)

describe("parameters at the ends of the domain", function()
  it("within rounding of an end are the end; beyond, the error shows both "
     .. "numbers in full", function()
    local s = spline.fit(PATH)
    local t0, t1 = s:domain()
    local past = t1 * (1 + 2 ^ -52)
    assert.is_true(past > t1)
    near(s:length(t0, past), s:length(), 0)
    local y = spline.fit({ 1, 3, 2 }, { knots = { 0, 0.1, 0.3 } })
    near(y:integral(0, 0.3 * (1 + 2 ^ -52)), y:integral(), 0)
    fails_with(("the range [0, %.17g] is not inside the domain [0, %.17g]")
               :format(t1 * 1.001, t1), function() s:length(0, t1 * 1.001) end)
    local e = spline.fit(PATH, { extrapolate = "error" })
    fails_with(("t = %.17g is outside the domain"):format(t1 * 1.001),
               function() e:eval(t1 * 1.001) end)
  end)
end)

describe("distances at the ends of the curve", function()
  it("within a few ulps of 0 or the length are the ends, also beside "
     .. "segments of no length", function()
    local s = spline.fit(PATH)
    local t0, t1 = s:domain()
    local L = s:length()
    assert.are.equal(t1, s:at_length(L))
    assert.are.equal(t1, s:at_length(L * (1 + 2 ^ -52)))
    assert.are.equal(t1, s:at_length(L * 3 / 3))
    assert.are.equal(t0, s:at_length(0))
    local last = s:sample(7, "length")[7]
    near(last, PATH[#PATH], 0)
    fails_with(("the distance %.17g is outside [0, %.17g]"):format(L * (1 + 1e-10), L),
               function() s:at_length(L * (1 + 1e-10)) end)
    -- a keyframe track that holds at its start and its end
    local hold = spline.fit({ 0, 0, 1, 1 }, { knots = { 0, 1, 2, 3 },
                                              tangents = "pchip" })
    assert.are.equal(1, hold:length())
    assert.are.equal(0, hold:at_length(0))
    assert.are.equal(3, hold:at_length(hold:length()))
    local view = hold:by_length()
    near(view:eval(view:length()), 1, 0)
  end)
end)
