-- Rotation splines (issue 26): c2 against SciPy 1.10's RotationSpline
-- (scipy_rotations.lua, iterated to rounding); rate and acceleration
-- continuous at keys; squad against a slerp of slerps by the sine
-- formula; slerp on the geodesic; sign flips; periodic loops; spline.quat
-- against its definitions and SciPy; the object's methods, batches and
-- extrapolation; dump / load bit for bit; rotations on a rail; bad input.
local spline = require "spline"
local support = require "support"
local ref = require "scipy_rotations"
local near, fails_with = support.near, support.fails_with
local quat = spline.quat

local function dot(a, b)
  local s = 0
  for i = 1, #a do s = s + a[i] * b[i] end
  return s
end

-- q and p the same rotation: equal up to sign
local function same_rotation(q, p, tol)
  local s = dot(q, p) < 0 and -1 or 1
  near({ s * q[1], s * q[2], s * q[3], s * q[4] }, p, tol)
end

local function group(list, k, i)
  local out = {}
  for j = 1, k do out[j] = list[k * (i - 1) + j] end
  return out
end

local function keys_of(case)
  local quats = {}
  for i = 1, #case.t do quats[i] = group(case.q, 4, i) end
  return case.t, quats
end

local TIMES = { 0, 0.7, 1.5, 2.1, 3.4, 4.0 }
local EULERS = { { 0, 0, 0 }, { 0.4, -0.2, 0.9 }, { 1.1, 0.3, 0.2 },
                 { 0.5, 0.9, -0.6 }, { -0.3, 0.2, 1.8 }, { 0.2, -0.5, 2.6 } }
local function keys()
  local q = {}
  for i, e in ipairs(EULERS) do q[i] = quat.from_euler("xyz", e) end
  return TIMES, q
end

describe("c2 rotation splines", function()
  it("match SciPy's RotationSpline: rotations, rates, accelerations", function()
    for _, case in ipairs(ref.splines) do
      local r = spline.rotations(keys_of(case))
      local qs, ws, as = r:eval(case.ts), r:rate(case.ts), r:accel(case.ts)
      for i = 1, #case.ts do
        same_rotation(qs[i], group(case.rq, 4, i), 2e-15)
        near(ws[i], group(case.rw, 3, i), 1e-14)
        near(as[i], group(case.ra, 3, i), 2e-14)
      end
    end
  end)

  it("have continuous rate and acceleration at the keys", function()
    local r = spline.rotations(keys())
    for k = 2, #TIMES - 1 do
      local before = TIMES[k] - 1e-9
      near(r:rate(before), r:rate(TIMES[k]), 1e-7)
      near(r:accel(before), r:accel(TIMES[k]), 1e-6)
      same_rotation(r:eval(TIMES[k]), quat.from_euler("xyz", EULERS[k]),
                    1e-15)
    end
  end)

  it("close a periodic loop in rate and acceleration", function()
    local t, q = keys()
    q[#q] = { -q[1][1], -q[1][2], -q[1][3], -q[1][4] }
    local r = spline.rotations(t, q, { periodic = true })
    local a, b = r:domain()
    same_rotation(r:eval(a), r:eval(b), 1e-15)
    near(r:rate(b - 1e-9), r:rate(a), 1e-7)
    near(r:accel(b - 1e-9), r:accel(a), 1e-6)
    same_rotation(r:eval(a + 0.3 + 2 * (b - a)), r:eval(a + 0.3), 1e-12)
  end)

  it("do not depend on the signs of the keys", function()
    local t, q = keys()
    local f = {}
    for i, x in ipairs(q) do
      f[i] = i % 2 == 0 and { -x[1], -x[2], -x[3], -x[4] } or x
    end
    for _, method in ipairs { "c2", "squad", "slerp" } do
      local a = spline.rotations(t, q, { method = method })
      local b = spline.rotations(t, f, { method = method })
      for j = 0, 20 do
        local tt = 4 * j / 20
        same_rotation(a:eval(tt), b:eval(tt), 0)
        near(a:rate(tt), b:rate(tt), 0)
        near(a:accel(tt), b:accel(tt), 0)
      end
    end
  end)
end)

-- The slerp from a to b by the sine formula, the short way.
local function slerp_sin(a, b, h)
  local d = dot(a, b)
  if d < 0 then b, d = { -b[1], -b[2], -b[3], -b[4] }, -d end
  local th = math.acos(math.min(d, 1))
  local sa, sb = 1 - h, h
  if th > 1e-9 then
    sa, sb = math.sin((1 - h) * th) / math.sin(th), math.sin(h * th) / math.sin(th)
  end
  return { sa * a[1] + sb * b[1], sa * a[2] + sb * b[2], sa * a[3] + sb * b[3],
           sa * a[4] + sb * b[4] }
end

-- log and exp of unit quaternions, the short way: half-angle vectors
local function qlog(q)
  local s = q[4] < 0 and -1 or 1
  local n = math.sqrt(q[1] ^ 2 + q[2] ^ 2 + q[3] ^ 2)
  local a = n > 0 and math.atan2 and math.atan2(n, s * q[4])
            or math.atan(n, s * q[4])
  if n == 0 then return { 0, 0, 0 } end
  return { s * q[1] * a / n, s * q[2] * a / n, s * q[3] * a / n }
end

local function qexp(v)
  local n = math.sqrt(v[1] ^ 2 + v[2] ^ 2 + v[3] ^ 2)
  local f = n > 0 and math.sin(n) / n or 1
  return { f * v[1], f * v[2], f * v[3], math.cos(n) }
end

describe("squad and slerp", function()
  it("squad is a slerp of slerps with Shoemake's inner points", function()
    local t, q = keys()
    for i = 2, #q do
      if dot(q[i], q[i - 1]) < 0 then
        q[i] = { -q[i][1], -q[i][2], -q[i][3], -q[i][4] }
      end
    end
    local s = {}
    for k = 1, #q do
      if k == 1 or k == #q then s[k] = q[k] else
        local inv = quat.inverse(q[k])
        local l1, l2 = qlog(quat.mul(inv, q[k + 1])), qlog(quat.mul(inv, q[k - 1]))
        s[k] = quat.mul(q[k], qexp { -(l1[1] + l2[1]) / 4, -(l1[2] + l2[2]) / 4,
                                     -(l1[3] + l2[3]) / 4 })
      end
    end
    local r = spline.rotations(t, q, { method = "squad" })
    for k = 1, #t - 1 do
      for j = 0, 8 do
        local h = j / 8
        local want = slerp_sin(slerp_sin(q[k], q[k + 1], h),
                               slerp_sin(s[k], s[k + 1], h), 2 * h * (1 - h))
        same_rotation(r:eval(j == 8 and t[k + 1] or t[k] + h * (t[k + 1] - t[k])),
                      want, 1e-13)
      end
    end
  end)

  it("squad's rate is 2 vec(q* dq/dt)", function()
    local r = spline.rotations(keys(), select(2, keys()), { method = "squad" })
    local tt, eps = 1.9, 1e-6
    local a, b, q = r:eval(tt - eps), r:eval(tt + eps), r:eval(tt)
    local dq = {}
    for i = 1, 4 do dq[i] = (b[i] - a[i]) / (2 * eps) end
    local w = quat.mul(quat.inverse(q), dq)
    near(r:rate(tt), { 2 * w[1], 2 * w[2], 2 * w[3] }, 1e-8)
  end)

  it("slerp runs on the geodesic at a constant rate", function()
    local t, q = keys()
    local r = spline.rotations(t, q, { method = "slerp" })
    for k = 1, #t - 1 do
      for j = 1, 7 do
        local h = j / 8
        local tt = t[k] + h * (t[k + 1] - t[k])
        same_rotation(r:eval(tt), slerp_sin(q[k], q[k + 1], h), 1e-14)
        near(r:rate(tt), r:rate(t[k] + 0.5 * (t[k + 1] - t[k])), 1e-13)
        near(r:accel(tt), { 0, 0, 0 }, 0)
      end
    end
  end)
end)

describe("spline.quat", function()
  it("makes Euler rotations and reads matrices as SciPy does", function()
    for _, c in ipairs(ref.euler) do
      local angles = c.angles
      same_rotation(quat.from_euler(c.seq, #angles == 1 and angles[1] or angles),
                    c.q, 1e-15)
    end
    for _, c in ipairs(ref.matrices) do
      same_rotation(quat.from_matrix(c.m), c.q, 1e-15)
      same_rotation(quat.from_matrix { group(c.m, 3, 1), group(c.m, 3, 2),
                                       group(c.m, 3, 3) }, c.q, 1e-15)
    end
  end)

  it("meets the definitions", function()
    local q = quat.from_axis_angle({ 1, 2, -2 }, 0.9)
    near(q, { math.sin(0.45) / 3, 2 * math.sin(0.45) / 3,
              -2 * math.sin(0.45) / 3, math.cos(0.45) }, 1e-15)
    -- Rodrigues: v cos a + (k x v) sin a + k (k.v)(1 - cos a)
    local k, v, a = { 1 / 3, 2 / 3, -2 / 3 }, { 0.3, -1.1, 2 }, 0.9
    local kv = dot(k, v)
    local kx = { k[2] * v[3] - k[3] * v[2], k[3] * v[1] - k[1] * v[3],
                 k[1] * v[2] - k[2] * v[1] }
    local want = {}
    for i = 1, 3 do
      want[i] = v[i] * math.cos(a) + kx[i] * math.sin(a) + k[i] * kv * (1 - math.cos(a))
    end
    near(quat.rotate(q, v), want, 1e-15)
    local m = quat.to_matrix(q)
    near({ dot(m[1], v), dot(m[2], v), dot(m[3], v) }, want, 1e-15)
    near(quat.to_matrix(q, "flat"), { m[1][1], m[1][2], m[1][3], m[2][1],
                                      m[2][2], m[2][3], m[3][1], m[3][2],
                                      m[3][3] }, 0)
    local p = quat.from_axis_angle({ 0, 1, 0.2 }, -1.3)
    near(quat.rotate(quat.mul(p, q), v), quat.rotate(p, quat.rotate(q, v)), 1e-15)
    same_rotation(quat.mul(quat.inverse(q), q), { 0, 0, 0, 1 }, 1e-15)
    same_rotation(quat.slerp(p, q, 0.5), slerp_sin(p, q, 0.5), 1e-15)
    near(quat.normalize { 0, 0, 3, 4 }, { 0, 0, 0.6, 0.8 }, 1e-15)
    -- intrinsic XYZ is q_X q_Y q_Z; extrinsic xyz is q_z q_y q_x
    local qx = quat.from_axis_angle({ 1, 0, 0 }, 0.3)
    local qy = quat.from_axis_angle({ 0, 1, 0 }, -0.7)
    local qz = quat.from_axis_angle({ 0, 0, 1 }, 1.1)
    same_rotation(quat.from_euler("XYZ", { 0.3, -0.7, 1.1 }),
                  quat.mul(quat.mul(qx, qy), qz), 1e-15)
    same_rotation(quat.from_euler("xyz", { 0.3, -0.7, 1.1 }),
                  quat.mul(quat.mul(qz, qy), qx), 1e-15)
  end)
end)

describe("the rotation spline object", function()
  it("answers one t or an array of them", function()
    local r = spline.rotations(keys())
    local q = r:eval(1.2)
    local m = r:matrix(1.2)
    assert.equal(3, #m)
    near(m, quat.to_matrix(q), 1e-15)
    near(r:matrix(1.2, "flat"), quat.to_matrix(q, "flat"), 1e-15)
    near(r:rotate(1.2, { 1, 2, 3 }), quat.rotate(q, { 1, 2, 3 }), 4e-15)
    local ts = { 0.1, 1.2, 3.3 }
    for _, name in ipairs { "eval", "rate", "accel", "matrix" } do
      local all = r[name](r, ts)
      assert.equal(3, #all)
      for i, t in ipairs(ts) do near(all[i], r[name](r, t), 0) end
    end
    local vs = r:rotate(ts, { 1, 0, 0 })
    near(vs[2], r:rotate(1.2, { 1, 0, 0 }), 0)
    local a, b = r:domain()
    assert.equal(0, a)
    assert.equal(4, b)
    local times, quats = r:keys()
    assert.same(TIMES, times)
    near(quats[3], quat.from_euler("xyz", EULERS[3]), 0)
    -- mul and inverse are the algebra's, on any quaternion
    near(quat.mul({ 0, 0, 0, 2 }, { 0, 3, 0, 0 }), { 0, 6, 0, 0 }, 0)
    near(quat.inverse { 0, 0, 0, 2 }, { 0, 0, 0, 0.5 }, 0)
    assert.equal(6, #r)
    assert.truthy(tostring(r):find("rotations: 6 keys, c2", 1, true))
  end)

  it("clamps outside its times, or fails when asked", function()
    local t, q = keys()
    local r = spline.rotations(t, q)
    same_rotation(r:eval(-1), quat.normalize(q[1]), 0)
    same_rotation(r:eval(9), quat.normalize(q[6]), 0)
    near(r:rate(9), { 0, 0, 0 }, 0)
    local e = spline.rotations(t, q, { extrapolate = "error" })
    fails_with("outside", e.eval, e, 4.5)
    fails_with("ts[2]", e.eval, e, { 1, -1 })
  end)

  it("comes back bit for bit from spline.dump / spline.load", function()
    for _, method in ipairs { "c2", "squad", "slerp" } do
      local t, q = keys()
      q[2] = { 3 * q[2][1], 3 * q[2][2], 3 * q[2][3], 3 * q[2][4] }  -- not unit
      local r = spline.rotations(t, q, { method = method,
                                         extrapolate = "error" })
      local back = spline.load(spline.dump(r))
      assert.equal(spline.dump(r), spline.dump(back))
      assert.same(r:options(), back:options())
      for j = 0, 40 do
        local tt = 4 * j / 40 + 1e-3
        if tt <= 4 then
          assert.same(r:eval(tt), back:eval(tt))
          assert.same(r:rate(tt), back:rate(tt))
          assert.same(r:accel(tt), back:accel(tt))
        end
      end
    end
    local t, q = keys()
    q[#q] = q[1]
    local p = spline.load(spline.dump(spline.rotations(t, q, { periodic = true })))
    assert.is_true(p:options().periodic)
    fails_with("line 6", spline.load, "rotation-recipe 1\nmethod c2\n"
               .. "periodic false\nextrapolate clamp\nkeys 2\n0 0 0 0\n")
    fails_with("unknown keyword", spline.load, "rotation-recipe 1\nfoo\n")
  end)
end)

describe("rotations on a rail", function()
  local rail = spline.fit { { 0, 0, 0 }, { 1, 2, 0.5 }, { 3, 3, -1 },
                            { 4, 1, 2 }, { 6, 0, 1 } }
  local a, b = rail:domain()
  local t, q = keys()
  for i = 1, #t do t[i] = a + (b - a) * t[i] / 4 end

  it("orients frames by the rotation spline at the rail's t", function()
    local r = spline.rotations(t, q)
    for _, tt in ipairs { a, 0.3 * b, 0.71 * b, b } do
      local f, plain = rail:frame(tt, { rotations = r }), rail:frame(tt)
      local m = r:matrix(tt)
      near(f.point, plain.point, 0)
      near(f.tangent, { m[1][1], m[2][1], m[3][1] }, 0)
      near(f.normal, { m[1][2], m[2][2], m[3][2] }, 0)
      near(f.binormal, { m[1][3], m[2][3], m[3][3] }, 0)
      near(f.rotation, r:eval(tt), 0)
    end
    local fs = rail:frames(7, { rotations = r, by = "t" })
    for _, f in ipairs(fs) do near(f.rotation, r:eval(f.t), 0) end
  end)

  it("or at the arc length when its keys are given by length", function()
    local L = rail:length()
    local lt = {}
    for i = 1, #t do lt[i] = L * TIMES[i] / 4 end
    local r = spline.rotations(lt, q)
    local fs = rail:frames(9, { rotations = r, rotations_at = "length" })
    for i, f in ipairs(fs) do
      near(f.rotation, r:eval(rail:length(a, f.t)), 0)
      near(rail:length(a, f.t), L * (i - 1) / 8, 1e-9)
    end
  end)

  it("refuses what is not a rotation spline, or a time outside it", function()
    fails_with("opts.rotations: a rotation spline expected", rail.frame, rail,
               0.5, { rotations = {} })
    fails_with("opts.rotations_at: unknown mode 'x'", rail.frame, rail, 0.5,
               { rotations = spline.rotations(t, q), rotations_at = "x" })
    local e = spline.rotations({ 0, 0.1 }, { q[1], q[2] },
                               { extrapolate = "error" })
    fails_with("opts.rotations: frame 2: t = ", rail.frames, rail, 4,
               { rotations = e })
    fails_with("ribbon takes no rotation spline", rail.ribbon, rail, 1, 1e-2,
               { rotations = e })
    fails_with("opts.rotations_at without opts.rotations", rail.frame, rail,
               0.5, { rotations_at = "length" })
    fails_with("bad argument #2 to 'frame' (opts.rotations: a rotation",
               rail.frame, rail, 0.5, { rotations = 1 })
    local flat = spline.fit { { 0, 0 }, { 1, 1 }, { 2, 0 } }
    fails_with("3-D", flat.frame, flat, 0.5, { rotations = e })
  end)
end)

describe("bad input", function()
  local t, q = keys()
  it("names each", function()
    fails_with("time 3", spline.rotations, { 0, 1, 1, 2, 3, 4 }, q)
    fails_with("increase", spline.rotations, { 0, 1, 0.5, 2, 3, 4 }, q)
    local z = { q[1], { 0, 0, 0, 0 }, q[3], q[4], q[5], q[6] }
    fails_with("rotation 2 is the zero quaternion", spline.rotations, t, z)
    local nan = { q[1], q[2], { 0, 0 / 0, 0, 1 }, q[4], q[5], q[6] }
    fails_with("rotation 3", spline.rotations, t, nan)
    fails_with("at least 2 keys", spline.rotations, { 0 }, { q[1] })
    fails_with("last key must be its first", spline.rotations, t, q,
               { periodic = true })
    fails_with("unknown Euler sequence", quat.from_euler, "XYx", { 1, 2, 3 })
    fails_with("unknown Euler sequence", quat.from_euler, "xx", { 1, 2 })
    fails_with("unknown Euler sequence", quat.from_euler, "XY\0Z",
               { 1, 2, 3, 4 })
    fails_with("unknown Euler sequence", quat.from_euler, "XYZW",
               { 1, 2, 3, 4 })
    fails_with("unknown method", spline.rotations, t, q, { method = "cubic" })
    fails_with("unknown option 'mehtod'", spline.rotations, t, q,
               { mehtod = "c2" })
    fails_with("opts.extrapolate", spline.rotations, t, q,
               { extrapolate = "cubic" })
    fails_with("quats[2] has 3 coordinates", spline.rotations, t,
               { q[1], { 0, 0, 1 }, q[3], q[4], q[5], q[6] })
    fails_with("the quaternion is zero", quat.mul, { 0, 0, 0, 0 }, q[1])
    fails_with("axis is zero", quat.from_axis_angle, { 0, 0, 0 }, 1)
    local r = spline.rotations(t, q)
    fails_with("bad argument #2 to 'matrix' (\"flat\" or nothing", r.matrix, r,
               0.5, "rows")
    fails_with("bad argument #1 to 'eval' (number or table", r.eval, r, "a")
    fails_with("bad argument #2 to 'rotate' (v has 2 coordinates", r.rotate, r,
               0.5, { 1, 2 })
    fails_with("opts.periodic: boolean expected", spline.rotations, t, q,
               { periodic = 1 })
  end)

  it("points at the caller's line", function()
    fails_with("bad argument #1 to 'rotations'",
               spline.rotations, { 0, 1, 1, 2, 3, 4 }, q)
    local ok, e2 = pcall(function()
      local r = spline.rotations({ 0 }, { q[1] })  -- not a tail call
      return r
    end)
    assert.is_false(ok)
    assert.truthy(e2:find("rotations_spec.lua:%d+:"))
  end)
end)

-- Leave the heap collected: the specs that follow count on when the
-- collector runs their finalizers (reentrancy_spec.lua), and this one
-- leaves scratch userdata behind.
teardown(function()
  collectgarbage()
  collectgarbage()
end)
