-- Engine geometry (issue 13): the nearest point with a range, a hint and
-- the point; many nearest points; crossings of a plane; frames in C (the
-- same as the Lua ones they replaced where the options are the same), with
-- roll, up and closing; one frame at any t; ribbons; and every bad input.
local spline = require "spline"
local support = require "support"
local old = require "old_frames"
local near, fails_with = support.near, support.fails_with

local PATH = { { 0, 0 }, { 1, 2 }, { 3, 3 }, { 4, 1 }, { 6, 0 }, { 7, 2 },
               { 7.5, 4 } }
local TRACK = {  -- a closed 3-D track with a climb and a tight bend
  { 0, 0, 0 }, { 10, 0, 1 }, { 14, 4, 3 }, { 12, 9, 2 }, { 6, 10, 0 },
  { 2, 12, -1 }, { -4, 8, 0 }, { -3, 2, 1 }, { 0, 0, 0 },
}
local OPEN3 = { { 0, 0, 0 }, { 1, 2, 0.5 }, { 3, 3, -1 }, { 4, 1, 2 },
                { 6, 0, 1 }, { 7, 2, 0 } }

local function dot(a, b)
  local s = 0
  for i = 1, #a do s = s + a[i] * b[i] end
  return s
end

local function cross(a, b)
  return { a[2] * b[3] - a[3] * b[2], a[3] * b[1] - a[1] * b[3],
           a[1] * b[2] - a[2] * b[1] }
end

local function dist(p, q)
  local s = 0
  for i = 1, #p do s = s + (p[i] - q[i]) ^ 2 end
  return math.sqrt(s)
end

local function same_frame(a, b, tol)
  near(a.tangent, b.tangent, tol)
  near(a.normal, b.normal, tol)
  if b.binormal then near(a.binormal, b.binormal, tol) end
end

local function orthonormal(f)
  near(dot(f.tangent, f.tangent), 1, 1e-12)
  near(dot(f.normal, f.normal), 1, 1e-12)
  near(dot(f.tangent, f.normal), 0, 1e-12)
  if f.binormal then near(f.binormal, cross(f.tangent, f.normal), 1e-12) end
end

-- the smallest distance to dense samples, refined by golden section
local function brute(s, q, t0, t1)
  local best, bt = math.huge, t0
  local N = 20000
  for i = 0, N do
    local t = t0 + (t1 - t0) * i / N
    local d = dist({ s:eval(t) }, q)
    if d < best then best, bt = d, t end
  end
  local a, b = math.max(t0, bt - (t1 - t0) / N), math.min(t1, bt + (t1 - t0) / N)
  for _ = 1, 100 do
    local m1, m2 = b - 0.618033988749895 * (b - a), a + 0.618033988749895 * (b - a)
    if dist({ s:eval(m1) }, q) < dist({ s:eval(m2) }, q) then b = m2 else a = m1 end
  end
  return math.min(best, dist({ s:eval(0.5 * (a + b)) }, q))
end

describe("closest", function()
  local s = spline.fit(PATH)
  local t0, t1 = s:domain()

  it("gives t, the distance and the point, against brute force", function()
    for _, q in ipairs { { 3, 0 }, { 10, 10 }, { 3.5, 2 }, { -5, 1 }, { 4, 1 } } do
      local t, d, p = s:closest(q)
      near(d, brute(s, q, t0, t1), 1e-9)
      near(p, { s:eval(t) }, 1e-12)
      near(dist(p, q), d, 1e-12)
    end
  end)

  it("restricts the answer to a range, still the minimum over it", function()
    for _, r in ipairs { { 0, 2 }, { 2.5, 7 }, { 4, 4 }, { t0, t1 } } do
      for _, q in ipairs { { 3, 0 }, { 6, 3 }, { 0, 4 } } do
        local t, d = s:closest(q, { range = r })
        assert.is_true(t >= r[1] and t <= r[2])
        near(d, brute(s, q, r[1], r[2]), 1e-9)
      end
    end
  end)

  it("gives the same answer with any hint", function()
    for _, q in ipairs { { 3, 0 }, { 6, 3 }, { 0, 4 } } do
      local t, d = s:closest(q)
      for h = t0 - 5, t1 + 5, 0.7 do
        local th, dh = s:closest(q, { hint = h })
        near(dh, d, 1e-14)
        near(th, t, 1e-9)
      end
    end
    -- a closed self-crossing track: the hint, the range and the answer
    local c = spline.fit(TRACK, { ends = "periodic", param = "centripetal" })
    local a, b = c:domain()
    local t, d = c:closest({ 5, 5, 0 }, { hint = b + 3 })
    near(d, brute(c, { 5, 5, 0 }, a, b), 1e-9)
    assert.is_true(t >= a and t <= b)
  end)

  it("rejects bad options", function()
    fails_with("bad argument #2 to 'closest' (opts.range {3, 1}: t0 > t1)",
               function() return s:closest({ 1, 1 }, { range = { 3, 1 } }) end)
    fails_with("opts.range {-1, 1} is not inside the domain", function()
      return s:closest({ 1, 1 }, { range = { -1, 1 } })
    end)
    fails_with("opts.range: a table of 2 numbers {t0, t1} expected, got 3 "
               .. "values", function()
      return s:closest({ 1, 1 }, { range = { 1, 2, 3 } })
    end)
    fails_with("opts.range: a table of 2 numbers {t0, t1} expected, got "
               .. "number", function() return s:closest({ 1, 1 }, { range = 2 }) end)
    fails_with("opts.range[2]: number expected, got string", function()
      return s:closest({ 1, 1 }, { range = { 1, "x" } })
    end)
    fails_with("opts.hint is not finite (nan)", function()
      return s:closest({ 1, 1 }, { hint = 0 / 0 })
    end)
    fails_with("opts.hint is not finite (inf)", function()
      return s:closest({ 1, 1 }, { hint = math.huge })
    end)
    fails_with("opts.hint: number expected, got string", function()
      return s:closest({ 1, 1 }, { hint = "1" })
    end)
    fails_with("unknown option 'hnit' (did you mean 'hint'?)", function()
      return s:closest({ 1, 1 }, { hnit = 1 })
    end)
    fails_with("bad argument #2 to 'closest' (a hint (number) or a table of "
               .. "options expected, got string)",
               function() return s:closest({ 1, 1 }, "3") end)
    fails_with("coordinate 1 of the query point is not finite", function()
      return s:closest({ 0 / 0, 1 })
    end)
  end)

  it("follows every edit (the hierarchy belongs to the block)", function()
    local e = spline.fit(PATH, { tangents = "catmullrom" })
    local q = { 5, 5 }
    local edits = {
      function() e:set(3, { 5, 5 }) end,
      function() e:insert(2, { 5, 6 }) end,
      function() e:remove(2) end,
      function() e:append({ 5, 7 }) end,
    }
    for _, edit in ipairs(edits) do
      e:closest(q)
      e:crossings({ 1, 0 }, 2)
      edit()
      local fresh = spline.fit(e:points(), { tangents = "catmullrom" })
      local _, d = e:closest(q)
      local _, fd = fresh:closest(q)
      near(d, fd, 1e-14)
      near(e:crossings({ 1, 0 }, 2), fresh:crossings({ 1, 0 }, 2), 1e-14)
    end
  end)
end)

describe("closest_many", function()
  local s = spline.fit(TRACK, { ends = "periodic" })

  it("answers each query as closest does", function()
    local qs, arr = {}, spline.array(40, 3)
    for i = 1, 40 do
      qs[i] = { 14 * math.cos(i), 12 * math.sin(i), i % 3 }
      arr:set(i, qs[i][1], qs[i][2], qs[i][3])
    end
    local ts, ds = s:closest_many(qs)
    local ta, da = s:closest_many(arr)
    local out = s:closest_many(arr, spline.array(40, 2))
    for i = 1, 40 do
      local t, d = s:closest(qs[i])
      near(ds[i], d, 1e-14)
      near(da[i], d, 1e-14)
      near(ts[i], t, 1e-9)
      near(ta[i], t, 1e-9)
      local ot, od = out:get(i)
      near(od, d, 1e-14)
      near(ot, t, 1e-9)
    end
    assert.are.same({}, (s:closest_many({})))
  end)

  it("rejects bad input", function()
    fails_with("qs: a table of points or a spline.array expected, got number",
               function() return s:closest_many(3) end)
    fails_with("qs[2] has 2 coordinates, expected 3", function()
      return s:closest_many({ { 1, 2, 3 }, { 1, 2 } })
    end)
    fails_with("qs: points of dimension 3 expected, got a spline.array of "
               .. "dimension 2", function()
      return s:closest_many(spline.array(3, 2))
    end)
    fails_with("out is 3 by 3, expected 3 by 2", function()
      return s:closest_many(spline.array(3, 3), spline.array(3, 3))
    end)
    fails_with("out: spline.array expected, got table", function()
      return s:closest_many({ { 1, 2, 3 } }, {})
    end)
    fails_with("qs[2]: coordinate 1 of the query point is not finite", function()
      return s:closest_many({ { 1, 2, 3 }, { 0 / 0, 2, 3 } })
    end)
  end)
end)

describe("crossings", function()
  it("finds every t where n . P(t) = c, against dense sign changes", function()
    local s = spline.fit(TRACK, { ends = "periodic", param = "centripetal" })
    local t0, t1 = s:domain()
    for _, plane in ipairs { { { 0, 0, 1 }, 0.5 }, { { 1, 1, 0 }, 9 },
                             { { 1, -2, 0.5 }, 0 } } do
      local n, c = plane[1], plane[2]
      local ts = s:crossings(n, c)
      local changes, prev = 0, nil
      local N = 100000
      for i = 0, N do
        local v = dot({ s:eval(t0 + (t1 - t0) * i / N) }, n) - c
        if prev and (v < 0) ~= (prev < 0) then changes = changes + 1 end
        prev = v
      end
      assert.are.equal(changes, #ts)
      for i, t in ipairs(ts) do
        near(dot({ s:eval(t) }, n), c, 1e-12)
        if i > 1 then assert.is_true(t > ts[i - 1]) end
      end
    end
  end)

  it("reports a knot once, and a line in 2-D, a value in 1-D", function()
    local sq = spline.fit({ { 0, 0 }, { 2, 0 }, { 2, 2 }, { 0, 2 }, { 0, 0 } },
                          { ends = "periodic", param = "uniform" })
    local ts = sq:crossings({ 1, 0 }, 2)  -- through the knots t = 1 and 2
    local ones, twos = 0, 0
    for _, t in ipairs(ts) do
      if t == 1 then ones = ones + 1 end
      if t == 2 then twos = twos + 1 end
    end
    assert.are.equal(1, ones)
    assert.are.equal(1, twos)
    local y = spline.fit({ 0, 2, -1, 1 }, { knots = { 0, 1, 2, 3 } })
    near(y:crossings(1, 0.5), y:roots(0.5), 1e-12)
    near(y:crossings(2, 1), y:roots(0.5), 1e-12)
  end)

  it("rejects a normal that cannot be one", function()
    local s = spline.fit(PATH)
    fails_with("bad argument #1 to 'crossings' (normal has 3 coordinates, "
               .. "expected 2)", function() return s:crossings({ 0, 0, 1 }, 1) end)
    fails_with("normal: the zero vector has no direction", function()
      return s:crossings({ 0, 0 }, 1)
    end)
    fails_with("normal: coordinate 2 is not finite", function()
      return s:crossings({ 1, 0 / 0 }, 1)
    end)
    fails_with("bad argument #2 to 'crossings' (number expected, got nil)",
               function() return s:crossings({ 1, 0 }) end)
    fails_with("bad argument #2 to 'crossings' (c is not finite", function()
      return s:crossings({ 1, 0 }, 1 / 0)
    end)
  end)
end)

describe("frames in C", function()
  it("are the Lua frames they replaced, within 1e-12", function()
    local curves = {
      spline.fit(OPEN3), spline.fit(OPEN3, { tangents = "catmullrom" }),
      spline.fit(PATH), spline.fit({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 } }),
    }
    local helix = {}
    for i = 0, 60 do
      helix[#helix + 1] = { 2 * math.cos(0.2 * i), 2 * math.sin(0.2 * i), 0.3 * i }
    end
    curves[#curves + 1] = spline.fit(helix)
    for _, s in ipairs(curves) do
      for _, mode in ipairs { "length", "t" } do
        for _, normal in ipairs { false, { 0, 0, 1 }, { 1, 2, 3 } } do
          local ok = s:dim() == 3 or not normal
          if ok and normal and s:dim() == 3 then  -- not along the tangent
            local v = { s:deriv((s:domain())) }
            ok = math.abs(dot(v, normal)) < 0.99 * math.sqrt(dot(v, v) * dot(normal, normal))
          end
          if ok then
            local want = old.frames(s, 37, mode, normal or nil)
            local got = s:frames(37, mode, normal or nil)
            local tab = s:frames(37, { by = mode, normal = normal or nil })
            assert.are.equal(#want, #got)
            for i = 1, #want do
              near(got[i].t, want[i].t, 1e-12)
              near(got[i].point, want[i].point, 1e-12)
              same_frame(got[i], want[i], 1e-12)
              same_frame(tab[i], got[i], 0)
            end
          end
        end
      end
    end
    -- a periodic curve: the same when closing is not asked for
    local c = spline.fit(TRACK, { ends = "periodic" })
    local want = old.frames(c, 50)
    local got = c:frames(50, { closed = false })
    for i = 1, 50 do same_frame(got[i], want[i], 1e-12) end
  end)

  it("close on a closed curve by default: the last frame is the first",
     function()
    local c = spline.fit(TRACK, { ends = "periodic", param = "centripetal" })
    for _, opts in ipairs { {}, { by = "t" }, { roll = function() return 0.3 end },
                            { normal = { 0, 0, 1 } } } do
      local f = c:frames(80, opts)
      same_frame(f[80], f[1], 1e-12)
      for _, fr in ipairs(f) do orthonormal(fr) end
    end
    local open = c:frames(80, { closed = false })
    assert.is_true(dist(open[80].normal, open[1].normal) > 1e-6)
    local a, b = c:domain()
    same_frame(c:frame(b), c:frame(a), 1e-12)
    same_frame(c:frame(a + 0.4), c:frame(b + 0.4), 1e-12)  -- t wraps
  end)

  it("reach the roll at the points, right-handed about the tangent",
     function()
    local c = spline.fit(TRACK, { ends = "periodic", param = "centripetal" })
    local roll = { 0, 0.5, 1.0, -0.3, 0.2, 2.0, -1.0, 0.4, 0 }
    local k = c:knots()
    for i = 1, #k do
      local plain, rolled = c:frame(k[i]), c:frame(k[i], { roll = roll })
      local cr = cross(plain.normal, rolled.normal)
      near((math.atan2 or math.atan)(dot(cr, plain.tangent),
                                     dot(plain.normal, rolled.normal)),
           roll[i], 1e-12)
      local a = roll[i]
      for j = 1, 3 do  -- cos(a) N + sin(a) B
        near(rolled.normal[j], math.cos(a) * plain.normal[j]
             + math.sin(a) * plain.binormal[j], 1e-12)
      end
    end
    -- a roll function, a roll spline: the same as the table's at the knots
    local rs = spline.fit(roll, { knots = k, ends = "periodic" })
    for i = 1, #k do
      local f1 = c:frame(k[i], { roll = rs })
      local f2 = c:frame(k[i], { roll = function(t) return rs:eval(t) end })
      same_frame(f1, c:frame(k[i], { roll = roll }), 1e-12)
      same_frame(f2, f1, 1e-12)
    end
    local f = c:frames(40, { roll = roll })
    for _, fr in ipairs(f) do orthonormal(fr) end
  end)

  it("keep the normal near up, and one frame agrees with many", function()
    local c = spline.fit(TRACK, { ends = "periodic" })
    local up = { 0, 0, 1 }
    for _, f in ipairs(c:frames(100, { up = up })) do
      orthonormal(f)
      near(dot(f.normal, cross(up, f.tangent)), 0, 1e-12)
      assert.is_true(dot(f.normal, up) > 0)
    end
    local many = c:frames(3000, { by = "t" })
    for i = 1, 3000, 97 do
      same_frame(c:frame(many[i].t), many[i], 1e-5)
    end
  end)

  it("work on a 2-D curve: the left normal", function()
    local s = spline.fit(PATH)
    local f = s:frame(2.5)
    near(f.normal, { -f.tangent[2], f.tangent[1] }, 0)
    assert.is_nil(f.binormal)
  end)

  it("reject every bad option", function()
    local c = spline.fit(TRACK, { ends = "periodic" })
    local o = spline.fit(OPEN3)
    local flat = spline.fit(PATH)
    fails_with("bad argument #2 to 'frames' (opts.roll: 9 angles expected "
               .. "(one per point), got 3)", function()
      return c:frames(5, { roll = { 1, 2, 3 } })
    end)
    fails_with("opts.roll[2]: number expected, got string", function()
      return o:frames(5, { roll = { 1, "x", 3, 4, 5, 6 } })
    end)
    fails_with("opts.roll[3] is not finite (inf)", function()
      return o:frames(5, { roll = { 1, 2, 1 / 0, 4, 5, 6 } })
    end)
    fails_with("opts.roll: on a closed curve the last angle equals the first "
               .. "(got 0 and 1)", function()
      return c:frames(5, { roll = { 0, 0, 0, 0, 0, 0, 0, 0, 1 } })
    end)
    fails_with("opts.roll: a table of 9 angles (one per point), a function "
               .. "of t or a 1-D spline expected, got string", function()
      return c:frames(5, { roll = "bank" })
    end)
    fails_with("opts.roll: a 1-D spline over the curve's domain", function()
      return c:frames(5, { roll = spline.fit({ 0, 1 }) })
    end)
    fails_with("opts.roll function returned nil at t = 0, expected a finite "
               .. "number", function()
      return c:frames(5, { roll = function() end })
    end)
    fails_with("opts.up: the zero vector has no direction", function()
      return c:frames(5, { up = { 0, 0, 0 } })
    end)
    fails_with("opts.up: 3 coordinates expected, got 2", function()
      return c:frames(5, { up = { 0, 1 } })
    end)
    fails_with("opts.up needs a 3-D curve", function()
      return flat:frames(5, { up = { 0, 0, 1 } })
    end)
    fails_with("opts.roll needs a 3-D curve", function()
      return flat:frames(5, { roll = { 0, 0, 0, 0, 0, 0, 0 } })
    end)
    fails_with("opts.up and normal exclude each other", function()
      return c:frames(5, { up = { 0, 0, 1 }, normal = { 1, 0, 0 } })
    end)
    fails_with("opts.normal: the zero vector has no direction", function()
      return c:frames(5, { normal = { 0, 0, 0 } })
    end)
    fails_with("opts.normal: 3 coordinates expected, got 2", function()
      return c:frames(5, { normal = { 0, 1 } })
    end)
    fails_with("opts.normal: parallel to the tangent at the start", function()
      return o:frames(5, { normal = { o:deriv(0) } })
    end)
    fails_with("opts.closed: closed frames need a closed (periodic) curve",
               function() return o:frames(5, { closed = true }) end)
    fails_with("opts.closed: boolean expected, got string", function()
      return c:frames(5, { closed = "yes" })
    end)
    fails_with("opts.by: unknown mode 'arc' (t or length)", function()
      return c:frames(5, { by = "arc" })
    end)
    fails_with("unknown option 'rol' (did you mean 'roll'?)", function()
      return c:frames(5, { rol = {} })
    end)
    fails_with("bad argument #2 to 'frame' (unknown option 'by'", function()
      return c:frame(1, { by = "t" })
    end)
    fails_with("bad argument #1 to 'frame' (number expected, got no value)",
               function() return c:frame() end)
    fails_with("bad argument #1 to 'frame' (t = 99 is outside the domain",
               function() return o:frame(99) end)
    fails_with("a curve of dimension 1 has no rotation-minimising frame",
               function() return spline.fit({ 1, 2, 3 }):frame(1) end)
    fails_with("bad argument #2 to 'frames' (unknown mode 'arc' (t or length))",
               function() return c:frames(5, "arc") end)
  end)

  it("read the spline as it was when a roll function edits it", function()
    local c = spline.fit(TRACK, { ends = "periodic" })
    local want = c:frames(20, { roll = { 0, 0, 0, 0, 0, 0, 0, 0, 0 } })
    local got = c:frames(20, { roll = function()
      c:set(3, { 20, 20, 20 })
      return 0
    end })
    for i = 1, 20 do same_frame(got[i], want[i], 1e-12) end
    near(c:points()[3], { 20, 20, 20 }, 0)  -- and the edit stands
  end)
end)

describe("ribbons", function()
  it("put their edges half the width from the curve, across it", function()
    for _, s in ipairs { spline.fit(TRACK, { ends = "periodic" }),
                         spline.fit(OPEN3), spline.fit(PATH),
                         spline.fit(support.ellipse(16, 4, 3), { ends = "periodic" }) } do
      local left, right, ts = s:ribbon(2.5, 1e-3)
      assert.are.equal(#left, #ts)
      assert.are.equal(#right, #ts)
      assert.is_true(#ts > 10)
      for i, t in ipairs(ts) do
        local p, v = { s:eval(t) }, { s:deriv(t) }
        near(dist(left[i], p), 1.25, 1e-12)
        near(dist(right[i], p), 1.25, 1e-12)
        local across = {}
        for j = 1, #p do across[j] = left[i][j] - right[i][j] end
        near(dot(across, v), 0, 1e-12)
        if #p == 2 then  -- the left side is the left normal's
          assert.is_true(v[1] * across[2] - v[2] * across[1] > 0)
        end
      end
      if s:closed() then
        assert.are.same(left[1], left[#left])
        assert.are.same(right[1], right[#right])
      end
    end
  end)

  it("take frame options: flat with up, banked with roll", function()
    local s = spline.fit(OPEN3)
    local left, right = s:ribbon(1, 1e-2, { up = { 0, 0, 1 } })
    for i = 1, #left do near(left[i][3], right[i][3], 1e-12) end
    local l2, r2, ts = s:ribbon(1, 1e-2, { up = { 0, 0, 1 }, roll = function() return 0.5 end })
    for i = 1, #l2 do  -- banked by 0.5 rad about the tangent
      local v = { s:deriv(ts[i]) }
      local horiz = math.sqrt(v[1] ^ 2 + v[2] ^ 2) / math.sqrt(dot(v, v))
      near(l2[i][3] - r2[i][3], math.sin(0.5) * horiz, 1e-9)
    end
  end)

  it("reject bad input", function()
    local s = spline.fit(OPEN3)
    fails_with("bad argument #1 to 'ribbon' (width must be a positive number, "
               .. "got 0)", function() return s:ribbon(0, 1e-3) end)
    fails_with("width must be a positive number, got -1", function()
      return s:ribbon(-1, 1e-3)
    end)
    fails_with("bad argument #2 to 'ribbon' (tolerance must be a positive "
               .. "number, got 0)", function() return s:ribbon(1, 0) end)
    fails_with("bad argument #2 to 'ribbon' (tolerance must be a positive "
               .. "number, got nil)", function() return s:ribbon(1) end)
    fails_with("tolerance 1e-300 is below the smallest", function()
      return s:ribbon(1, 1e-300)
    end)
    fails_with("bad argument #3 to 'ribbon' (opts.roll: 6 angles expected",
               function() return s:ribbon(1, 1e-3, { roll = { 1 } }) end)
    fails_with("opts.up: the zero vector has no direction", function()
      return s:ribbon(1, 1e-3, { up = { 0, 0, 0 } })
    end)
    fails_with("opts.up needs a 3-D curve", function()
      return spline.fit(PATH):ribbon(1, 1e-3, { up = { 0, 0, 1 } })
    end)
  end)
end)

describe("split and flatten in C", function()
  it("split: pieces with the user's knots and given tangents", function()
    local s = spline.fit(PATH, { tangents = "kb", continuity = -0.3 })
    local a, b = s:split(3.3)
    local k = s:segment(3.3)
    local want = {}
    for i = 1, k do want[i] = s:knots()[i] end
    want[k + 1] = 3.3
    near(a:recipe().knots, want, 0)
    assert.is_true(tostring(b):find("given") ~= nil)
    near({ a:eval(2) }, { s:eval(2) }, 1e-12)
    fails_with("bad argument #1 to 'split' (t must lie inside the domain",
               function() return s:split() end)
    fails_with("t must lie inside the domain", function() return s:split(1e9) end)
    -- a piece is a spline like any other: it edits
    b:set(2, { 9, 9 })
    near(b:points()[2], { 9, 9 }, 0)
  end)

  it("flatten: the tolerance must be a number", function()
    local s = spline.fit(PATH)
    fails_with("bad argument #1 to 'flatten' (tolerance must be a positive "
               .. "number, got nil)", function() return s:flatten() end)
    fails_with("tolerance must be a positive number, got -1", function()
      return s:flatten(-1)
    end)
    assert.are.equal(#s:flatten("0.01"), #s:flatten(0.01))
    local y = spline.fit({ 0, 2, -1, 1 })
    assert.are.equal("number", type(y:flatten(0.1)[1]))
  end)
end)
