-- camera.lua: a camera moving at constant speed around a closed
-- centripetal track, oriented by rotation-minimising frames that close on
-- the loop (no sudden roll, no jump where the lap ends) and banked by a
-- roll angle at each waypoint, in a fixed-timestep loop; a follower finds
-- itself on the track by nearest point, hinted by its last answer. Then a
-- second camera on the same rail, aimed by a few keyed orientations (a
-- rotation spline along the lap, smooth in angular rate and acceleration).
local spline = require "spline"

-- Waypoints of a closed 3-D track with a climb and a tight bend, and how
-- far the camera banks at each (radians, right-handed about the direction
-- of travel; the last waypoint is the first, so is its roll).
local track = {
  { 0, 0, 0 }, { 10, 0, 1 }, { 14, 4, 3 }, { 12, 9, 2 }, { 6, 10, 0 },
  { 2, 12, -1 }, { -4, 8, 0 }, { -3, 2, 1 }, { 0, 0, 0 },
}
local roll = { 0, 0.1, 0.5, 0.3, 0, -0.2, -0.6, -0.2, 0 }
local path = spline.fit(track, { ends = "periodic", param = "centripetal" })
local view = path:by_length()
local speed, dt = 5.0, 1 / 60          -- units per second, a 60 Hz loop
local steps = math.floor(view:length() / (speed * dt))

local function dot(a, b) return a[1] * b[1] + a[2] * b[2] + a[3] * b[3] end
local function angle(a, b) return math.deg(math.acos(math.min(1, dot(a, b)))) end
local function gap(a, b)
  return math.sqrt((a[1] - b[1]) ^ 2 + (a[2] - b[2]) ^ 2 + (a[3] - b[3]) ^ 2)
end

-- Each frame the camera moves speed * dt along the curve: measure the arc
-- it really covered, how far its up vector (the frame's normal) turns per
-- step, and where a follower 0.5 units off the track finds itself.
local worst, max_turn, tprev, prev = 0, 0, view:t(0), path:frame(0, { roll = roll })
local hint, far = nil, 0
for i = 1, steps do
  local t = view:t(i * speed * dt)
  local f = path:frame(t, { roll = roll })
  worst = math.max(worst, math.abs(path:length(tprev, t) / dt - speed) / speed)
  max_turn = math.max(max_turn, angle(prev.normal, f.normal))
  local follower = { f.point[1] + 0.5 * f.binormal[1],
                     f.point[2] + 0.5 * f.binormal[2],
                     f.point[3] + 0.5 * f.binormal[3] }
  local ft, fd = path:closest(follower, hint and { hint = hint } or nil)
  far = math.max(far, math.abs(fd - 0.5))
  hint = ft
  tprev, prev = t, f
end

-- The frames close: one lap later the camera is oriented as it started.
local fr = path:frames(120, { roll = roll })
local t0, t1 = path:domain()

print(("track: %s, length %.4f"):format(tostring(path), view:length()))
print(("%d steps at %.1f units/s: worst relative speed error %.2e")
      :format(steps, speed, worst))
print(("camera: banked %.1f degrees at the bend, up turns at most %.2f "
       .. "degrees a step"):format(math.deg(roll[7]), max_turn))
print(("closed frames: the first and last up vectors differ by %.1e (%.1e "
       .. "at t = %g and %g)"):format(gap(fr[1].normal, fr[#fr].normal),
       gap(path:frame(t0).normal, path:frame(t1).normal), t0, t1))
print(("follower 0.5 off the track: nearest point within %.1e of 0.5"):format(far))
local lo, hi = path:bounds()
print(("bounds: (%.3f, %.3f, %.3f) to (%.3f, %.3f, %.3f)"):format(
      lo[1], lo[2], lo[3], hi[1], hi[2], hi[3]))
local left, right = path:ribbon(2.0, 1e-2, { roll = roll })
print(("ribbon 2 wide: %d edge points a side, closed: %s"):format(#left,
      tostring(left[1][1] == left[#left][1] and right[1][2] == right[#right][2])))

-- A director's camera on the same rail: five orientations keyed by the
-- distance along the lap (yaw, pitch and roll about the body's z, y, x
-- axes), the last the first, interpolated by the c2 rotation spline (the
-- angular rate and acceleration continuous, also where the lap ends).
local quat = spline.quat
local L = view:length()
local aims = { { 0, -0.1, 0 }, { 1.4, -0.3, 0.2 }, { 3.0, 0.1, -0.1 },
               { 4.6, -0.2, 0 }, { 2 * math.pi, -0.1, 0 } }
local at, keys = {}, {}
for i, a in ipairs(aims) do
  at[i], keys[i] = L * (i - 1) / (#aims - 1), quat.from_euler("ZYX", a)
end
local aim = spline.rotations(at, keys, { periodic = true })
local shots = path:frames(240, { rotations = aim, rotations_at = "length" })
local fastest, jump = 0, 0
for i = 1, #shots do
  local w = aim:rate(L * (i - 1) / (#shots - 1))
  fastest = math.max(fastest, math.sqrt(dot(w, w)) * speed)  -- rad/s at speed
end
for i = 2, #at - 1 do  -- the acceleration either side of each inner key
  jump = math.max(jump, gap(aim:accel(at[i] - 1e-9), aim:accel(at[i])))
end
print(("aimed camera: %s; turns at most %.1f degrees/s, acceleration jumps "
       .. "%.1e at the keys, lap closes within %.1e"):format(tostring(aim),
       math.deg(fastest), jump, gap(shots[1].tangent, shots[#shots].tangent)))
