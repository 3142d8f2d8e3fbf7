-- Meshes along a path (issue 27): s:sweep and spline.profile. A torus's
-- volume (divergence theorem) and area against their closed forms; closed
-- and capped tubes' edges, each in two triangles once each way; outward
-- normals; the seam; u the arc length; a range; scale and twist; the
-- ribbon as a swept segment; the outputs; every bad input.
local spline = require "spline"
local support = require "support"
local near, fails_with = support.near, support.fails_with

local pi = math.pi
local OPEN3 = { { 0, 0, 0 }, { 2, 0, 0.5 }, { 4, 1, 1 }, { 5, 3, 1.5 },
                { 5, 5, 2 } }

local function sub(a, b) return { a[1] - b[1], a[2] - b[2], a[3] - b[3] } end
local function dot(a, b) return a[1] * b[1] + a[2] * b[2] + a[3] * b[3] end
local function cross(a, b)
  return { a[2] * b[3] - a[3] * b[2], a[3] * b[1] - a[1] * b[3],
           a[1] * b[2] - a[2] * b[1] }
end
local function norm(a) return math.sqrt(dot(a, a)) end

-- A periodic spline through n points of the circle of radius R, z = 0.
local function ring_path(R, n)
  local p = {}
  for i = 0, n do
    local a = 2 * pi * (i % n) / n
    p[#p + 1] = { R * math.cos(a), R * math.sin(a), 0 }
  end
  return spline.fit(p, { ends = "periodic" })
end

local function volume_area(P, I)
  local V, A = 0, 0
  for t = 1, #I, 3 do
    local a, b, c = P[I[t]], P[I[t + 1]], P[I[t + 2]]
    V = V + dot(a, cross(b, c)) / 6
    A = A + norm(cross(sub(b, a), sub(c, a))) / 2
  end
  return V, A
end

-- Every edge of the mesh welded by position in exactly two triangles,
-- once in each direction.
local function assert_closed(P, I)
  local id, key = {}, {}
  for i, p in ipairs(P) do
    local k = ("%.17g %.17g %.17g"):format(p[1], p[2], p[3])
    key[k] = key[k] or i
    id[i] = key[k]
  end
  local seen = {}
  for t = 1, #I, 3 do
    for j = 0, 2 do
      local a, b = id[I[t + j]], id[I[t + (j + 1) % 3]]
      assert(a ~= b, "a degenerate triangle")
      local e = a .. ">" .. b
      assert(not seen[e], "an edge twice in one direction")
      seen[e] = true
    end
  end
  for e in pairs(seen) do
    local a, b = e:match("(%d+)>(%d+)")
    assert(seen[b .. ">" .. a], "an edge with one triangle")
  end
end

describe("sweeps", function()
  it("a torus's volume and area converge to 2 pi^2 R r^2 and 4 pi^2 R r",
     function()
    local R, r = 1, 0.25
    local s = ring_path(R, 64)
    local ev, ea = 1, 1
    for _, tol in ipairs { 1e-2, 1e-3, 1e-4 } do
      local m = math.ceil(pi / math.acos(1 - tol / r))
      local P, _, _, I = s:sweep(spline.profile.circle(r, m), tol)
      local V, A = volume_area(P, I)
      local e1 = math.abs(V / (2 * pi ^ 2 * R * r ^ 2) - 1)
      local e2 = math.abs(A / (4 * pi ^ 2 * R * r) - 1)
      assert.is_true(V > 0 and e1 < ev and e2 < ea)
      ev, ea = e1, e2
    end
    assert.is_true(ev < 1e-3 and ea < 1e-3)
  end)

  it("closes closed and capped tubes, consistently oriented", function()
    local c = spline.profile.circle(0.3, 12)
    local P, _, _, I = ring_path(2, 12):sweep(c, 1e-3)
    assert_closed(P, I)
    local s = spline.fit(OPEN3)
    P, _, _, I = s:sweep(c, 1e-3)
    assert_closed(P, I)
    assert.is_true(volume_area(P, I) > 0)
    local P2 = s:sweep(c, 1e-3, { caps = false })
    assert.equal(#P - 2 * 12, #P2)  -- each cap: the profile's 12 points
    P, _, _, I = s:sweep(spline.profile.rect(0.4, 0.2), 1e-3)
    assert_closed(P, I)
    local ell = { { 0, 0 }, { 0.4, 0 }, { 0.4, 0.1 }, { 0.1, 0.1 },
                  { 0.1, 0.3 }, { 0, 0.3 }, { 0, 0 } }
    P, _, _, I = s:sweep(ell, 1e-3)
    assert_closed(P, I)
    assert.is_true(volume_area(P, I) > 0)
  end)

  it("points the normals outward", function()
    local s = spline.fit(OPEN3)
    local P, N = s:sweep(spline.profile.circle(0.2, 24), 1e-4,
                         { caps = false })
    for ring = 0, #P / 25 - 1 do
      local c = { 0, 0, 0 }
      for j = 1, 24 do
        local p = P[ring * 25 + j]
        for q = 1, 3 do c[q] = c[q] + p[q] / 24 end
      end
      for j = 1, 25 do
        local v = ring * 25 + j
        near(norm(N[v]), 1, 1e-12)
        assert.is_true(dot(N[v], sub(P[v], c)) / norm(sub(P[v], c)) > 0.999)
      end
    end
  end)

  it("repeats a closed path's first ring at the end, with its own u",
     function()
    local s = ring_path(1, 8)
    local P, N, U = s:sweep(spline.profile.circle(0.1, 8), 1e-3)
    local rings = #P / 9
    for j = 1, 9 do
      local a, b = j, (rings - 1) * 9 + j
      assert.same(P[a], P[b])
      assert.same(N[a], N[b])
      assert.equal(0, U[a][1])
      near(U[b][1], s:length(), 1e-12)
      assert.equal(U[a][2], U[b][2])
    end
  end)

  it("gives u as the arc length, from a range's start", function()
    local s = spline.fit(OPEN3)
    local L = s:length()
    local c = spline.profile.circle(0.1, 8)
    local P, _, U = s:sweep(c, 1e-3, { caps = false })
    local last = 0
    for v = 1, #P, 9 do
      assert.is_true(U[v][1] >= last)
      last = U[v][1]
      -- the ring's centre is the curve's point at that length
      local c0 = {}
      for q = 1, 3 do c0[q] = (P[v][q] + P[v + 4][q]) / 2 end
      near(c0, { s:eval(s:at_length(U[v][1])) }, 1e-9)
    end
    near(last, L, 1e-12)
    local l0, l1 = 0.25 * L, 0.6 * L
    P, _, U = s:sweep(c, 1e-3, { range = { l0, l1 }, caps = false })
    assert.equal(0, U[1][1])
    near(U[#U][1], l1 - l0, 1e-12)
    for v = 1, #P, 9 do
      local c0 = {}
      for q = 1, 3 do c0[q] = (P[v][q] + P[v + 4][q]) / 2 end
      near(c0, { s:eval(s:at_length(l0 + U[v][1])) }, 1e-9)
    end
    _, _, U = s:sweep(c, 1e-3, { uv = "normalised", caps = false })
    near(U[#U], { 1, 1 }, 1e-12)
  end)

  it("scales by a number, a function or a 1-D spline of length, and twists",
     function()
    local s = spline.fit(OPEN3)
    local L = s:length()
    local c = spline.profile.circle(0.1, 8)
    local function radii(P, U, f)
      for v = 1, #P, 9 do
        local c0 = { s:eval(s:at_length(U[v][1])) }
        near(norm(sub(P[v + 2], c0)), 0.1 * f(U[v][1]), 1e-9)
      end
    end
    local P, _, U = s:sweep(c, 1e-3, { scale = 2, caps = false })
    radii(P, U, function() return 2 end)
    local taper = function(l) return 1 - 0.5 * l / L end
    P, _, U = s:sweep(c, 1e-3, { scale = taper, caps = false })
    radii(P, U, taper)
    local lin = spline.fit({ 1, 0.5 }, { knots = { 0, L } })
    P, _, U = s:sweep(c, 1e-3, { scale = lin, caps = false })
    radii(P, U, taper)
    -- twist along a straight line: the edge x = 1 turns as B cos a - N sin a
    local line = spline.fit({ { 0, 0, 0 }, { 10, 0, 0 } })
    local f = line:frame(0)
    P, _, U = line:sweep({ { 0, 0 }, { 1, 0 } }, 1e-3, { twist = 0.3 })
    for v = 2, #P, 2 do
      local l, a = U[v][1], 0.3 * U[v][1]
      local want = {}
      for q = 1, 3 do
        want[q] = l * f.tangent[q] + math.cos(a) * f.binormal[q]
                  - math.sin(a) * f.normal[q]
      end
      near(P[v], want, 1e-12)
    end
    assert.is_true(#P / 2 >= 0.3 * 10 / 4e-3)
    -- a roll function, at each ring's t: a quarter turn takes B to -N
    P = line:sweep({ { 0, 0 }, { 1, 0 } }, 1e-3,
                   { roll = function() return pi / 2 end })
    for v = 2, #P, 2 do
      local want = {}
      for q = 1, 3 do want[q] = P[v - 1][q] - f.normal[q] end
      near(P[v], want, 1e-12)
    end
  end)

  it("is the ribbon for a segment across the path", function()
    local s = spline.fit({ { 0, 0 }, { 3, 1 }, { 5, -1 }, { 8, 2 } })
    local left, right = s:ribbon(0.6, 1e-3)
    local P, N = s:sweep({ { -0.3, 0 }, { 0.3, 0 } }, 1e-3)
    local at = {}
    for _, p in ipairs(P) do at[("%.17g %.17g"):format(p[1], p[2])] = true end
    for i = 1, #left do
      assert.is_true(at[("%.17g %.17g"):format(left[i][1], left[i][2])])
      assert.is_true(at[("%.17g %.17g"):format(right[i][1], right[i][2])])
    end
    assert.equal(2, #P[1])
    for _, n in ipairs(N) do near(n, { 0, 0, -1 }, 1e-15) end
  end)

  it("returns arrays and float bytes", function()
    local s = spline.fit(OPEN3)
    local c = spline.profile.circle(0.1, 8)
    local P, N, U, I = s:sweep(c, 1e-2)
    local aP, aN, aU, aI = s:sweep(c, 1e-2, { output = "array" })
    assert.equal(#P, #aP)
    assert.equal(#I / 3, #aI)
    assert.same(P[5], { aP:get(5) })
    assert.same(N[7], { aN:get(7) })
    assert.same(U[9], { aU:get(9) })
    assert.same({ I[4], I[5], I[6] }, { aI:get(2) })
    -- into the arrays of a first call: the same values, the same arrays
    local P2 = spline.array(#aP, 3)
    local into = { P2, spline.array(#aN, 3), spline.array(#aU, 2),
                   spline.array(#aI, 3) }
    local rP, rN, rU, rI = s:sweep(c, 1e-2, { into = into })
    assert.equal(P2, rP)
    assert.same(aP:totable(), rP:totable())
    assert.same(aN:totable(), rN:totable())
    assert.same(aU:totable(), rU:totable())
    assert.same(aI:totable(), rI:totable())
    fails_with("opts.into[2] (normals): a spline.array of " .. #aN
               .. " by 3 expected, got another size", function()
      return s:sweep(c, 1e-2, { into = { P2, spline.array(2, 3), into[3],
                                         into[4] } })
    end)
    local V, idx, n = s:sweep(c, 1e-2, { output = "float" })
    assert.equal(#P, n)
    assert.equal(n * 8 * 4, #V)  -- strings of float32 and uint32
    assert.equal(#I * 4, #idx)
    if jit then  -- their FFI arrays: float[?] and uint32_t[?]
      local ffi = require "ffi"
      local fV, fI = spline.sweep_arrays(V, idx)
      assert.equal(n * 8 * 4, ffi.sizeof(fV))
      assert.equal(#I * 4, ffi.sizeof(fI))
      near({ fV[8], fV[9], fV[10] }, P[2], 1e-6)
      near({ fV[11], fV[12], fV[13] }, N[2], 1e-6)
      assert.equal(I[4] - 1, fI[3])
      fails_with("the two strings of s:sweep", spline.sweep_arrays, V)
    else
      fails_with("FFI arrays need LuaJIT", spline.sweep_arrays, V, idx)
    end
    fails_with("bad argument #3 to 'sweep' (opts.uv: 'length' or "
               .. "'normalised' expected, got x)", function()
      return s:sweep(c, 1e-2, { output = "float", uv = "x" })
    end)
  end)

  it("makes profiles", function()
    local c = spline.profile.circle(2, 6)
    assert.equal(7, #c)
    assert.same(c[1], c[7])
    near(c[2], { 2 * math.cos(pi / 3), 2 * math.sin(pi / 3) })
    local r = spline.profile.rect(4, 2)
    assert.equal(9, #r)
    assert.same({ -2, -1 }, r[1])
    assert.same(r[2], r[3])
    assert.same(r[1], r[9])
    fails_with("bad argument #1 to 'circle' (r must be a positive number",
               spline.profile.circle, 0)
    fails_with("bad argument #2 to 'circle' (m must be an integer >= 3",
               spline.profile.circle, 1, 2)
    fails_with("bad argument #2 to 'rect' (h must be a positive number",
               spline.profile.rect, 1)
  end)

  it("refuses bad input", function()
    local s = spline.fit(OPEN3)
    local c = spline.profile.circle(0.1, 8)
    fails_with("bad argument #1 to 'sweep' (a profile needs at least 2 "
               .. "points, got 1)", function()
      return s:sweep({ { 0, 0 } }, 1e-3)
    end)
    fails_with("bad argument #1 to 'sweep' (profile: a table of {x, y}",
               function() return s:sweep(3, 1e-3) end)
    fails_with("bad argument #2 to 'sweep' (tolerance must be a positive "
               .. "number, got 0)", function() return s:sweep(c, 0) end)
    fails_with("bad argument #2 to 'sweep' (tolerance must be a positive "
               .. "number, got -1)", function() return s:sweep(c, -1) end)
    fails_with("bad argument #3 to 'sweep' (opts.range {-1, 1} must satisfy "
               .. "0 <= l0 < l1", function()
      return s:sweep(c, 1e-3, { range = { -1, 1 } })
    end)
    fails_with("must satisfy 0 <= l0 < l1", function()
      return s:sweep(c, 1e-3, { range = { 1, s:length() + 1 } })
    end)
    fails_with("bad argument #1 to 'sweep' (a curve of dimension 1 has no",
               function() return spline.fit({ 0, 1, 3 }):sweep(c, 1e-3) end)
    fails_with("bad argument #1 to 'sweep' (a curve of dimension 4 has no",
               function()
      return spline.fit({ { 0, 0, 0, 0 }, { 1, 1, 1, 1 } }):sweep(c, 1e-3)
    end)
    fails_with("unknown option 'twsit'", function()
      return s:sweep(c, 1e-3, { twsit = 1 })
    end)
    fails_with("opts.scale must be a positive number, got 0", function()
      return s:sweep(c, 1e-3, { scale = 0 })
    end)
    fails_with("opts.scale function returned -1 at l = 0", function()
      return s:sweep(c, 1e-3, { scale = function() return -1 end })
    end)
    fails_with("opts.twist needs a 3-D path", function()
      return spline.fit({ { 0, 0 }, { 1, 1 } }):sweep(c, 1e-3, { twist = 1 })
    end)
    fails_with("opts.caps need a closed profile", function()
      return s:sweep({ { 0, 0 }, { 1, 0 } }, 1e-3, { caps = true })
    end)
    fails_with("opts.uv: 'length' or 'normalised' expected, got normal",
               function() return s:sweep(c, 1e-3, { uv = "normal" }) end)
  end)
end)
