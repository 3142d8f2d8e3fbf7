-- camera.lua: a camera moving at constant speed around a closed
-- centripetal path, oriented by rotation-minimising frames (no sudden
-- roll), in a fixed-timestep loop. Prints the worst speed error.
local spline = require "spline"

-- Waypoints of a closed 3-D track with a climb and a tight bend.
local track = {
  { 0, 0, 0 }, { 10, 0, 1 }, { 14, 4, 3 }, { 12, 9, 2 }, { 6, 10, 0 },
  { 2, 12, -1 }, { -4, 8, 0 }, { -3, 2, 1 }, { 0, 0, 0 },
}
local path = spline.fit(track, { ends = "periodic", param = "centripetal" })
local view = path:by_length()
local speed, dt = 5.0, 1 / 60          -- units per second, a 60 Hz loop
local steps = math.floor(view:length() / (speed * dt))

-- Each frame the camera moves speed * dt along the curve: measure the arc
-- it really covered (and, for comparison, the straight chord).
local worst, chord_worst, tprev, prev = 0, 0, view:t(0), { view:eval(0) }
for i = 1, steps do
  local t = view:t(i * speed * dt)
  local p = { path:eval(t) }
  local arc = path:length(tprev, t)
  local chord = math.sqrt((p[1] - prev[1]) ^ 2 + (p[2] - prev[2]) ^ 2
                          + (p[3] - prev[3]) ^ 2)
  worst = math.max(worst, math.abs(arc / dt - speed) / speed)
  chord_worst = math.max(chord_worst, math.abs(chord / dt - speed) / speed)
  tprev, prev = t, p
end

-- Orientation: 120 rotation-minimising frames, evenly spaced in length.
local fr = path:frames(120)
local max_twist = 0
for i = 2, #fr do
  local a, b = fr[i - 1].normal, fr[i].normal
  local c = a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
  max_twist = math.max(max_twist, math.deg(math.acos(math.min(1, c))))
end

print(("track: %s, length %.4f"):format(tostring(path), view:length()))
print(("%d steps at %.1f units/s: worst relative speed error %.2e along the "
       .. "curve (%.2e measured by chords)"):format(steps, speed, worst,
       chord_worst))
print(("frames: the normal turns at most %.2f degrees between neighbours")
      :format(max_twist))
local lo, hi = path:bounds()
print(("bounds: (%.3f, %.3f, %.3f) to (%.3f, %.3f, %.3f)"):format(
      lo[1], lo[2], lo[3], hi[1], hi[2], hi[3]))
local t, d = path:closest({ 5, 5, 0 })
print(("nearest to (5, 5, 0): t = %.4f, distance %.4f"):format(t, d))
