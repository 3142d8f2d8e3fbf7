-- Curves in and out of other tools: Bezier control points, SVG path data.
local spline = require "spline"
local core = require "spline.core"
local support = require "support"
local near, fails_with = support.near, support.fails_with

-- The Bezier curve of four control points at u, by de Casteljau's
-- repeated interpolation (independent of the library's Hermite form).
local function casteljau(B, u)
  local w = {}
  for i = 1, #B do w[i] = { B[i][1], B[i][2] } end
  for r = #B - 1, 1, -1 do
    for i = 1, r do
      for j = 1, 2 do w[i][j] = (1 - u) * w[i][j] + u * w[i + 1][j] end
    end
  end
  return w[1]
end

-- s traces segs (lists of control points, cubic or quadratic), segment k
-- over [T_k, T_{k+1}].
local function traces(s, segs, tol)
  local T = s:knots()
  assert.are.equal(#segs + 1, #T)
  for k, B in ipairs(segs) do
    for i = 0, 8 do
      local u = i / 8
      local x, y = s:eval(T[k] + u * (T[k + 1] - T[k]))
      near({ x, y }, casteljau(B, u), tol or 1e-14)
    end
  end
end

local function pts(s) return s:bezier() end

-- The one spline of a path.
local function one(d, opts)
  local list = spline.svg_path(d, opts)
  assert.are.equal(1, #list)
  return list[1]
end

local loop = { { 0, 0 }, { 2, 1 }, { 3, 3 }, { 1, 4 }, { -1, 2.5 },
               { -1.5, 1 }, { 0, 0 } }

describe("Bezier control points", function()
  it("round-trip every rule under every end it takes", function()
    local count = 0
    for rule in pairs(core.rules) do
      for _, ends in ipairs { "natural", "periodic", "notaknot",
                              { { tangent = { 1, 0 } }, { second = { 0, 1 } } } } do
        local opts = { tangents = rule, ends = ends }
        if rule == "given" then
          opts.tangents = {}
          for i = 1, #loop do opts.tangents[i] = { math.cos(i), math.sin(i) } end
        end
        if rule == "kb" then opts.continuity = 0.5 end
        local ok, s = pcall(spline.fit, loop, opts)
        if ok then
          count = count + 1
          local b = s:bezier()
          traces(s, b, 1e-13)
          local back = spline.from_bezier(b, { knots = s:knots(),
                                               periodic = s:closed() })
          assert.are.same(s:knots(), back:knots())
          assert.are.equal(s:closed(), back:closed())
          local b2 = back:bezier()
          for k = 1, #b do
            for i = 1, 4 do near(b2[k][i], b[k][i], 1e-14) end
          end
        end
      end
    end
    assert.is_true(count >= 14)
  end)

  it("traces the given segments, a corner kept, knots uniform or given", function()
    local segs = { { { 0, 0 }, { 1, 0 }, { 2, 0 }, { 3, 0 } },
                   { { 3, 0 }, { 3, 1 }, { 2, 3 }, { 3, 3 } },
                   { { 3, 3 }, { 4, 3 }, { 5, 5 }, { 6, 4 } } }
    local s = spline.from_bezier(segs)
    assert.are.same({ 0, 1, 2, 3 }, s:knots())
    traces(s, segs)
    local out, inn = s:tangents()
    near(out[2], { 0, 3 }, 1e-15)   -- leaving the corner upwards
    near(inn[2], { 3, 0 }, 1e-15)   -- arriving along x
    s = spline.from_bezier(segs, { knots = { -1, 0, 0.25, 2 } })
    traces(s, segs)
    near(s:deriv(0.25), 3 * (4 - 3) / 1.75, 1e-14)
    local e = spline.from_bezier({ { 0, 1, 2, 3 }, { 3, 3, 3, 3 } })  -- 1-D
    assert.are.equal(1, e:dim())
    near(e:eval(0.5), 1.5, 1e-15)
  end)

  it("refuses segments that do not join and every bad input", function()
    local gap = { { { 0, 0 }, { 1, 0 }, { 2, 0 }, { 3, 0 } },
                  { { 3, 0.5 }, { 3, 1 }, { 2, 3 }, { 3, 3 } } }
    fails_with("bad argument #1 to 'from_bezier' (segments 1 and 2 do not "
               .. "join: a gap of 0.5 in coordinate 2 (0 to 0.5))",
               spline.from_bezier, gap)
    assert.are.equal(0.5, spline.from_bezier(gap, { tol = 0.5 }):points()[2][2])
    fails_with("segments 2 and 1 do not join", spline.from_bezier, gap,
               { tol = 0.5, periodic = true })
    fails_with("bad argument #2 to 'from_bezier' (opts.tol: the join "
               .. "tolerance must be finite and >= 0 (got -1))",
               spline.from_bezier, gap, { tol = -1 })
    fails_with("unknown option 'knot'", spline.from_bezier, gap, { knot = 1 })
    fails_with("opts.knots has 2 knots, expected 3 (one per segment end)",
               spline.from_bezier, gap, { knots = { 0, 1 } })
    fails_with("bad argument #2 to 'from_bezier' (opts.knots", spline.from_bezier,
               gap, { knots = { 0, 1, 1 }, tol = 1 })
    fails_with("opts.periodic: boolean expected", spline.from_bezier, gap,
               { periodic = 1 })
    fails_with("opts.extrapolate: unknown mode 'far'", spline.from_bezier, gap,
               { extrapolate = "far" })
    fails_with("need at least 1 segment", spline.from_bezier, {})
    fails_with("table of segments expected, got string",
               spline.from_bezier, "M 0 0")
    fails_with("segment 2 has 3 control points, expected 4",
               spline.from_bezier, { gap[1], { { 3, 0 }, { 1, 1 }, { 2, 2 } } })
    fails_with("segment 1, control point 3, coordinate 2: number expected",
               spline.from_bezier, { { { 0, 0 }, { 1, 0 }, { 2, "x" }, { 3, 0 } } })
    fails_with("segment 1, control point 2 has 3 coordinates, expected 2",
               spline.from_bezier, { { { 0, 0 }, { 1, 0, 0 }, { 2, 0 }, { 3, 0 } } })
    fails_with("not finite", spline.from_bezier,
               { { { 0, 0 }, { 1, 0 }, { 2, 0 / 0 }, { 3, 0 } } })
  end)
end)

describe("SVG path data", function()
  it("reads every command, absolute and relative, to the same segments", function()
    local pairs_ = {
      { "M 1 2 L 4 6", "m 1 2 l 3 4" },
      { "M 1 2 H 5", "m 1 2 h 4" },
      { "M 1 2 V -3", "m 1 2 v -5" },
      { "M 1 2 C 2 3 4 3 5 2", "m 1 2 c 1 1 3 1 4 0" },
      { "M 1 2 C 2 3 4 3 5 2 S 8 0 9 2", "m 1 2 c 1 1 3 1 4 0 s 3 -2 4 0" },
      { "M 1 2 Q 3 5 5 2", "m 1 2 q 2 3 4 0" },
      { "M 1 2 Q 3 5 5 2 T 9 2", "m 1 2 q 2 3 4 0 t 4 0" },
      { "M 1 2 A 2 1 30 0 1 4 3", "m 1 2 a 2 1 30 0 1 3 1" },
      { "M 1 2 L 4 6 L 4 2 Z", "m 1 2 l 3 4 l 0 -4 z" },
    }
    for _, p in ipairs(pairs_) do
      local a, r = pts(one(p[1])), pts(one(p[2]))
      assert.are.equal(#a, #r)
      for k = 1, #a do
        for i = 1, 4 do near(r[k][i], a[k][i], 1e-14) end
      end
    end
  end)

  it("makes lines and quadratics exact, S and T reflect", function()
    local s = one("M 1 2 L 4 6 H 0 V 0")
    traces(s, { { { 1, 2 }, { 4, 6 } }, { { 4, 6 }, { 0, 6 } },
                { { 0, 6 }, { 0, 0 } } })
    s = one("M 1 2 Q 3 5 5 2 T 9 2 t 4 0")
    -- T reflects the last control: (7, -1), then (11, 5)
    traces(s, { { { 1, 2 }, { 3, 5 }, { 5, 2 } }, { { 5, 2 }, { 7, -1 }, { 9, 2 } },
                { { 9, 2 }, { 11, 5 }, { 13, 2 } } })
    s = one("M 1 2 C 2 3 4 3 5 2 S 8 0 9 2 s 1 1 2 0")
    traces(s, { { { 1, 2 }, { 2, 3 }, { 4, 3 }, { 5, 2 } },
                { { 5, 2 }, { 6, 1 }, { 8, 0 }, { 9, 2 } },
                { { 9, 2 }, { 10, 4 }, { 10, 3 }, { 11, 2 } } })
    -- after a command that is not a curve, the first control is the
    -- current point: S after L or Q, T after L or C
    traces(one("M 0 0 L 1 0 S 2 1 3 0"),
           { { { 0, 0 }, { 1, 0 } }, { { 1, 0 }, { 1, 0 }, { 2, 1 }, { 3, 0 } } })
    traces(one("M 0 0 Q 1 1 2 0 S 3 1 4 0"),
           { { { 0, 0 }, { 1, 1 }, { 2, 0 } },
             { { 2, 0 }, { 2, 0 }, { 3, 1 }, { 4, 0 } } })
    traces(one("M 0 0 L 1 0 T 3 0"),
           { { { 0, 0 }, { 1, 0 } }, { { 1, 0 }, { 1, 0 }, { 3, 0 } } })
    traces(one("M 0 0 C 1 1 2 1 3 0 T 5 0"),
           { { { 0, 0 }, { 1, 1 }, { 2, 1 }, { 3, 0 } },
             { { 3, 0 }, { 3, 0 }, { 5, 0 } } })
  end)

  it("reads the number grammar's corner cases", function()
    traces(one("M.5.5L-1-2"), { { { 0.5, 0.5 }, { -1, -2 } } })
    traces(one("M1e1,1E-1l2e+1-3.5e0"), { { { 10, 0.1 }, { 30, -3.4 } } })
    traces(one("M1.,2.L+3-.5"), { { { 1, 2 }, { 3, -0.5 } } })
    traces(one("  \n\tM0,0 10,0,10 10  "),  -- implicit lines after a moveto
           { { { 0, 0 }, { 10, 0 } }, { { 10, 0 }, { 10, 10 } } })
    traces(one("m 1 1 2 0 0 2"),           -- relative ones after m
           { { { 1, 1 }, { 3, 1 } }, { { 3, 1 }, { 3, 3 } } })
    traces(one("M0 0L1 0 2 0L3,0"), { { { 0, 0 }, { 1, 0 } }, { { 1, 0 }, { 2, 0 } },
                                     { { 2, 0 }, { 3, 0 } } })
    -- flags need no separators: large arc 1, sweep 0, to (20, 20)
    local a = pts(one("M0 0a 20 20 0 1020 20"))
    local b = pts(one("M0 0 a 20,20 0 1 0 20,20"))
    assert.are.same(b, a)
    assert.are.equal(0, #spline.svg_path(""))
    assert.are.equal(0, #spline.svg_path("M 1 1"))  -- nothing drawn
    assert.are.equal(0, #spline.svg_path("M 1 1 A 5 5 0 0 0 1 1"))  -- omitted
  end)

  it("makes one spline per subpath, closed ones periodic when asked", function()
    local list = spline.svg_path("M 0 0 L 4 0 L 4 3 Z L 0 -2 M 10 10 h 1 v 1 h -1 z")
    assert.are.equal(3, #list)
    assert.are.same({ 0, 0 }, list[1]:points()[4])   -- Z: a line back
    assert.is_false(list[1]:closed())
    assert.are.same({ 0, 0 }, list[2]:points()[1])   -- after Z: at the start
    near(list[2]:length(), 2, 1e-14)
    near(list[1]:length(), 12, 1e-14)
    list = spline.svg_path("M 0 0 L 4 0 L 4 3 Z", { closed = "periodic" })
    assert.is_true(list[1]:closed())
    near(list[1]:length(), 12, 1e-14)
  end)

  it("writes M ... C ... that reads back to the same control points", function()
    local s = spline.fit(loop, { ends = "periodic" })
    local d = s:svg_path()
    assert.is_truthy(d:match("^M %S+ %S+ C "))
    assert.is_truthy(d:match(" Z$"))
    local back = one(d, { closed = "periodic" })
    assert.are.same(s:bezier(), back:bezier())
    local short = spline.fit({ { 0, 0 }, { 1, 1 / 3 } }):svg_path { digits = 3 }
    assert.are.equal("M 0 0 C 0.333 0.111 0.667 0.222 1 0.333", short)
    fails_with("opts.digits: an integer from 1 to 17", s.svg_path, s, { digits = 18 })
    fails_with("unknown option 'digit'", s.svg_path, s, { digit = 3 })
    fails_with("SVG paths are 2-D, the spline has dimension 3",
               spline.fit({ { 0, 0, 0 }, { 1, 1, 1 } }).svg_path,
               spline.fit({ { 0, 0, 0 }, { 1, 1, 1 } }))
  end)

  it("names the offset and the character of a bad path", function()
    local bad = {
      { "L 1 1", "offset 0: a moveto (M or m) expected, found 'L'" },
      { "M 1", "offset 3: a number expected, found the end of the data" },
      { "M 1 2 X 3", "offset 6: a command expected, found 'X'" },
      { "M1,2,L3 4", "offset 5: a number expected, found 'L'" },
      { "M 0 0 L 1 1,", "offset 12: a number expected, found the end" },
      { "M 0 0 L 1 1,,2 2", "offset 12: a number expected, found ','" },
      { "M,0 0", "offset 1: a number expected, found ','" },
      { "M 0 0 A 1 1 0 2 0 5 5", "offset 14: a flag (0 or 1) expected, found '2'" },
      { "M 0 0 L 1e999 0", "offset 8: a finite number expected, found '1'" },
      { "M 0 0 L 1e 0", "offset 9: a number expected, found 'e'" },
      { "M 0 0 L 1 1e", "offset 11: a command expected, found 'e'" },
      { "M 0 0 L . 1", "offset 8: a number expected, found '.'" },
      { "M 0 0 Z 1 1", "offset 8: a command expected, found '1'" },
    }
    for _, b in ipairs(bad) do
      fails_with("bad argument #1 to 'svg_path' (" .. b[2], spline.svg_path, b[1])
    end
    fails_with("path data (a string) expected, got number", spline.svg_path, 1)
    fails_with("opts.closed: 'periodic' or 'open' expected",
               spline.svg_path, "M 0 0 L 1 1", { closed = true })
    fails_with("opts.tol: a positive finite number", spline.svg_path,
               "M 0 0 L 1 1", { tol = 0 })
    fails_with("opts.tol = 1e-15 is below 1e-12 of the path's size",
               spline.svg_path, "M 0 0 A 1 1 0 0 1 2 0", { tol = 1e-15 })
    fails_with("unknown option 'tolerance'", spline.svg_path, "M 0 0",
               { tolerance = 1 })
  end)
end)

-- The distance from p to the ellipse of centre c, radii rx, ry, axes
-- turned by phi (radians): the nearest angle by a grid, then golden
-- section (the squared distance is smooth in the angle).
local function ellipse_distance(p, c, rx, ry, phi)
  local cp, sp = math.cos(phi), math.sin(phi)
  local function d2(t)
    local x = c[1] + cp * rx * math.cos(t) - sp * ry * math.sin(t)
    local y = c[2] + sp * rx * math.cos(t) + cp * ry * math.sin(t)
    return (x - p[1]) ^ 2 + (y - p[2]) ^ 2
  end
  local best, bt = math.huge, 0
  for i = 0, 359 do
    local t = 2 * math.pi * i / 360
    local v = d2(t)
    if v < best then best, bt = v, t end
  end
  local a, b = bt - 2 * math.pi / 360, bt + 2 * math.pi / 360
  local g = (math.sqrt(5) - 1) / 2
  for _ = 1, 80 do
    local x1, x2 = b - g * (b - a), a + g * (b - a)
    if d2(x1) < d2(x2) then b = x2 else a = x1 end
  end
  return math.sqrt(d2((a + b) / 2))
end

-- Every sample of s within tol of the ellipse; returns the largest
-- distance.
local function on_ellipse(s, c, rx, ry, phi, tol)
  local worst = 0
  for _, p in ipairs(s:sample(200)) do
    worst = math.max(worst, ellipse_distance(p, c, rx, ry, phi))
  end
  assert.is_true(worst <= tol, ("%.3g > %.3g"):format(worst, tol))
  return worst
end

describe("SVG elliptical arcs", function()
  it("follow the flags on the circle through both ends", function()
    -- radius 2 through (0, 0) and (2, 0): centres (1, -+sqrt 3); the small
    -- arc spans pi/3, the large one 5 pi/3
    local r3 = math.sqrt(3)
    local cases = {
      { "0 0", { 1, -r3 }, math.pi / 3 },  -- small, angles decreasing
      { "0 1", { 1, r3 }, math.pi / 3 },
      { "1 0", { 1, r3 }, 5 * math.pi / 3 },
      { "1 1", { 1, -r3 }, 5 * math.pi / 3 },
    }
    for _, c in ipairs(cases) do
      local s = one("M 0 0 A 2 2 0 " .. c[1] .. " 2 0")
      -- the default tol: 1e-9 of the path's size, the diagonal of the box
      -- of its points and its whole circle, [-1, 3] by [-2 - r3, 2 - r3]
      on_ellipse(s, c[2], 2, 2, 0, 1e-9 * math.sqrt(32))
      -- the length r delta, within the relative distance tol / r
      near(s:length(), 2 * c[3], 1e-9 * math.sqrt(32) / 2)
      local _, y = s:eval(select(2, s:domain()) / 2)  -- the arc's middle
      local side = c[2][2] > 0 and -1 or 1  -- opposite its centre's side
      if c[3] > math.pi then side = -side end
      assert.is_true(y * side > 0)
    end
  end)

  it("stay within tol of a rotated ellipse, tol meaning what it says", function()
    local phi = math.rad(30)
    local c = { 3, 1 }
    local function at(t)
      return c[1] + math.cos(phi) * 4 * math.cos(t) - math.sin(phi) * 1.5 * math.sin(t),
             c[2] + math.sin(phi) * 4 * math.cos(t) + math.cos(phi) * 1.5 * math.sin(t)
    end
    local x1, y1 = at(0.3)
    local x2, y2 = at(2.9)
    local d = ("M %.17g %.17g A 4 1.5 30 0 1 %.17g %.17g"):format(x1, y1, x2, y2)
    local fine = one(d, { tol = 1e-9 })
    on_ellipse(fine, c, 4, 1.5, phi, 1e-9)
    local coarse = one(d, { tol = 1e-3 })
    local worst = on_ellipse(coarse, c, 4, 1.5, phi, 1e-3)
    assert.is_true(worst > 1e-5)  -- not finer than asked
    assert.is_true(#coarse:knots() < #fine:knots())
    -- the other way round the same ellipse: sweep 0, large arc
    local other = one(("M %.17g %.17g A 4 1.5 390 1 0 %.17g %.17g")
                      :format(x1, y1, x2, y2))
    on_ellipse(other, c, 4, 1.5, phi, 1e-8)
    near(fine:length() + other:length(), spline.fit(support.ellipse(64, 4, 1.5),
         { ends = "periodic" }):length(), 1e-4)
  end)

  it("scale radii up when too small, the centre the chord's midpoint", function()
    local s = one("M 0 0 A 1 1 0 0 1 10 0", { tol = 1e-9 })
    on_ellipse(s, { 5, 0 }, 5, 5, 0, 1e-9)
    near(s:length(), 5 * math.pi, 1e-9)
    -- an ellipse 1:2 turned 90 degrees through (0, 0) and (0, 6): the
    -- radii scaled by 3/2 (its x axis along y), centre (0, 3)
    s = one("M 0 0 A 2 1 90 0 0 0 6", { tol = 1e-9 })
    on_ellipse(s, { 0, 3 }, 3, 1.5, math.pi / 2, 1e-9)
    local x = s:eval(select(2, s:domain()) / 2)
    near(x, -1.5, 1e-9)  -- sweep 0: angles decreasing, -90 to -270 degrees
  end)

  it("draw zero radii as lines", function()
    traces(one("M 0 0 A 0 5 30 1 1 3 4"), { { { 0, 0 }, { 3, 4 } } })
    traces(one("M 0 0 a 5 0 30 1 1 3 4"), { { { 0, 0 }, { 3, 4 } } })
    traces(one("M 0 0 A -2 -2 0 0 1 4 0 L 5 0"), pts(one("M 0 0 A 2 2 0 0 1 4 0 L 5 0")))
  end)
end)

-- A Godot resource's curve, as Godot's Curve2D/Curve3D::_set_data reads
-- it: per point its in handle, its out handle and its position, each of
-- d numbers; tilts a list of numbers.
local function read_godot(path)
  local f = assert(io.open(path))
  local text = f:read("*a")
  f:close()
  local dim, list = text:match('"points": PackedVector(%d)Array%(([^)]*)%)')
  local d = tonumber(dim)
  local nums = {}
  for v in list:gmatch("[^,%s]+") do nums[#nums + 1] = tonumber(v) end
  local points, ins, outs = {}, {}, {}
  for i = 0, #nums / (3 * d) - 1 do
    local function at(k)
      local v = {}
      for j = 1, d do v[j] = nums[(3 * i + k) * d + j] end
      return v
    end
    ins[i + 1], outs[i + 1], points[i + 1] = at(0), at(1), at(2)
  end
  local tilts
  local t = text:match('"tilts": PackedFloat32Array%(([^)]*)%)')
  if t then
    tilts = {}
    for v in t:gmatch("[^,%s]+") do tilts[#tilts + 1] = tonumber(v) end
  end
  return points, ins, outs, tilts
end

-- Godot's point at its parameter k - 1 + u (segment k): the Bezier of
-- P_k, P_k + out_k, P_{k+1} + in_{k+1}, P_{k+1}, by de Casteljau in each
-- pair of coordinates.
local function godot_at(points, ins, outs, k, u)
  local p, q = points[k], points[k + 1]
  local B = {}
  for j = 1, #p do
    local c = casteljau({ { p[j], 0 }, { p[j] + outs[k][j], 0 },
                          { q[j] + ins[k + 1][j], 0 }, { q[j], 0 } }, u)
    B[j] = c[1]
  end
  return B
end

describe("Godot curves", function()
  it("read Curve2D's arrays as Godot samples them", function()
    local points, ins, outs = read_godot("tests/data/godot_curve2d.tres")
    assert.are.equal(4, #points)
    local s = spline.from_godot(points, ins, outs)
    assert.are.same({ 0, 1, 2, 3 }, s:knots())
    for k = 1, 3 do
      for i = 0, 10 do
        near({ s:eval(k - 1 + i / 10) }, godot_at(points, ins, outs, k, i / 10),
             1e-13)
      end
    end
    local p2, i2, o2 = s:godot()
    assert.are.same(points, p2)
    for k = 2, 4 do near(i2[k], ins[k], 1e-14) end
    for k = 1, 3 do near(o2[k], outs[k], 1e-14) end
    assert.are.same({ 0, 0 }, i2[1])  -- no segment uses these
    assert.are.same({ 0, 0 }, o2[4])
  end)

  it("read Curve3D's tilts as a roll, linear between points", function()
    local points, ins, outs, tilts = read_godot("tests/data/godot_curve3d.tres")
    local s, roll = spline.from_godot(points, ins, outs, tilts)
    assert.are.equal(3, s:dim())
    for k = 1, 4 do near(roll:eval(k - 1), tilts[k], 1e-15) end
    near(roll:eval(1.25), 0.5 + 0.25 * (-0.25 - 0.5), 1e-15)
    for k = 1, 3 do
      near({ s:eval(k - 0.5) }, godot_at(points, ins, outs, k, 0.5), 1e-14)
    end
    local plain = s:frames(9, { by = "t" })
    local rolled = s:frames(9, { by = "t", roll = roll })
    -- at t = 1 (frame 4 of 9 at t = 0, 3/8, ...: t = 9/8) the roll turns N
    -- by the tilt there: cos(a) N + sin(a) B
    local a = roll:eval(rolled[4].t)
    for j = 1, 3 do
      near(rolled[4].normal[j], math.cos(a) * plain[4].normal[j]
           + math.sin(a) * plain[4].binormal[j], 1e-12)
    end
  end)

  it("give Godot's handles of any spline, the same curve back", function()
    local s = spline.fit(loop)  -- chord-length knots: only the shape kept
    local back = spline.from_godot(s:godot())
    local a, b = s:bezier(), back:bezier()
    for k = 1, #a do
      for i = 1, 4 do near(b[k][i], a[k][i], 1e-14) end
    end
    fails_with("Godot's curves are 2-D or 3-D", spline.fit({ 0, 1 }).godot,
               spline.fit({ 0, 1 }))
  end)

  it("refuses bad arrays", function()
    local p, i, o = { { 0, 0 }, { 1, 0 } }, { { 0, 0 }, { 0, 0 } }, { { 0, 0 }, { 0, 0 } }
    fails_with("bad argument #2 to 'from_godot' (1 handles for 2 points)",
               spline.from_godot, p, { { 0, 0 } }, o)
    fails_with("bad argument #3 to 'from_godot' (outs[1]: a point of 2 finite "
               .. "numbers expected)", spline.from_godot, p, i, { { 0 }, { 0, 0 } })
    fails_with("bad argument #2 to 'from_godot' (ins[2]: a point of 2 finite",
               spline.from_godot, p, { { 0, 0 }, { 0, 0 / 0 } }, o)
    fails_with("bad argument #1 to 'from_godot' (need at least 2 points, got 1)",
               spline.from_godot, { { 0, 0 } }, { { 0, 0 } }, { { 0, 0 } })
    fails_with("bad argument #4 to 'from_godot' (tilts: 2 angles expected, got 1)",
               spline.from_godot, p, i, o, { 0 })
    fails_with("bad argument #3 to 'from_godot' (table of points expected, got nil)",
               spline.from_godot, p, i)
  end)
end)

describe("SVG path data at every scale", function()
  it("cuts an arc alike at 1e-300, 1 and 1e300", function()
    local unit = pts(one("M 0 0 A 1 1 0 0 1 1 0"))
    for _, k in ipairs { 1e-300, 1e300 } do
      local b = pts(one(("M 0 0 A %.17g %.17g 0 0 1 %.17g 0"):format(k, k, k)))
      assert.are.equal(#unit, #b)
      for s = 1, #b do
        for i = 1, 4 do
          for j = 1, 2 do near(b[s][i][j] / k, unit[s][i][j], 1e-14) end
        end
      end
    end
    -- radii of 1e-300 for a chord of 3: scaled up by 1.5e300, no overflow
    local s = one("M 0 0 A 1e-300 1e-300 0 0 1 3 0")
    near(s:length(), 1.5 * math.pi, 1e-8)  -- within the arcs' tol
    -- a chord of 1e-320 under radii of 3 is below their resolution: a line
    traces(one("M 0 0 A 3 3 0 0 1 1e-320 0"), { { { 0, 0 }, { 1e-320, 0 } } })
  end)

  it("raises only its own errors on random data", function()
    local alphabet = "MmLlHhVvCcSsQqTtAaZz0123456789.-+eE ,\t"
    local seed = 12345
    local function rnd(n)
      seed = (seed * 1103515245 + 12345) % 2147483648
      return seed % n + 1
    end
    for _ = 1, 3000 do
      local t = { "M" }
      for _ = 1, rnd(40) do
        local k = rnd(#alphabet)
        t[#t + 1] = alphabet:sub(k, k)
      end
      local ok, res = pcall(spline.svg_path, table.concat(t))
      if ok then
        for _, s in ipairs(res) do
          for _, p in ipairs(s:points()) do
            assert.is_true(p[1] == p[1] and p[2] == p[2])
          end
        end
      else
        assert.is_truthy(tostring(res):find("bad argument #1 to 'svg_path' (offset ",
                                            1, true), tostring(res))
      end
    end
  end)
end)
