-- smooth.lua: a noisy mouse trail, smoothed. Interpolating measured points
-- follows every jitter; spline.smooth trades closeness for smoothness,
-- with lambda chosen by generalised cross-validation (or given, or set by
-- the residual you can accept).
local spline = require "spline"

-- The hand's path, and the trail a mouse reports of it: a position every
-- 8 ms or so, each off by up to 0.3 units (a small deterministic
-- generator: the same numbers every run).
local seed = 1
local function noise()
  seed = (seed * 1103515245 + 12345) % 2147483648
  return seed / 2147483648 - 0.5
end
local function path(ms) return 10 * math.cos(ms / 400), 6 * math.sin(ms / 200) end

local trail, times, truth = {}, {}, {}
local ms = 80
for i = 1, 121 do
  local x, y = path(ms)
  times[i], truth[i] = ms, { x, y }
  trail[i] = { x + 0.6 * noise(), y + 0.6 * noise() }
  ms = ms + 8 + 2 * noise()  -- the reports are not quite regular
end

-- How far a curve strays from the hand's path, at the samples.
local function rms(s)
  local sum = 0
  for i, t in ipairs(times) do
    local x, y = s:eval(t)
    sum = sum + (x - truth[i][1]) ^ 2 + (y - truth[i][2]) ^ 2
  end
  return math.sqrt(sum / #truth)
end

-- The knots are the time stamps: the hand moves smoothly in time. (Chord
-- lengths of noisy points would carry the noise into the parameter.)
local through = spline.fit(trail, { knots = times })
local smooth = spline.smooth(trail, { knots = times })  -- lambda by GCV
local r = smooth:smoothing()
print(("%d samples: lambda = %.4g by GCV, %.1f degrees of freedom, "
       .. "residual %.3f"):format(#trail, r.lambda, r.dof, r.residual))
print(("distance from the hand's path: interpolated %.3f, smoothed %.3f")
      :format(rms(through), rms(smooth)))
print(("length: interpolated %.2f, smoothed %.2f, the path %.2f")
      :format(through:length(), smooth:length(),
              spline.fit(truth, { knots = times }):length()))

-- Asking for a residual instead: the noise's own variance per sample
-- (0.6^2 / 12 in each coordinate) is what a good fit leaves.
local target = #trail * 2 * 0.6 ^ 2 / 12
local tol = spline.smooth(trail, { knots = times, residual = target })
print(("residual %.3f: lambda = %.4g, %.1f degrees of freedom, distance %.3f")
      :format(target, tol:smoothing().lambda, tol:smoothing().dof, rms(tol)))

-- It is an ordinary spline: evaluate it, differentiate it, save it.
local x, y = smooth:eval(500)
local vx, vy = smooth:deriv(500)
print(("at 500 ms: (%.3f, %.3f), moving at %.2f units per second")
      :format(x, y, 1000 * math.sqrt(vx * vx + vy * vy)))
