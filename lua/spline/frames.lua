--- The Frenet frame at a point (d = 3). Rotation-minimising frames along
-- the curve, with roll, up and closing, are the C methods s:frames and
-- s:frame (src/core/spl_frames.c, src/lua/lua_rail.c).
local blame = require "spline.blame"

local frames = {}

local function dot(a, b)
  local s = 0
  for i = 1, #a do s = s + a[i] * b[i] end
  return s
end

local function unit(a)
  local n = math.sqrt(dot(a, a))
  local r = {}
  for i = 1, #a do r[i] = a[i] / n end
  return r, n
end

local function cross(a, b)
  return { a[2] * b[3] - a[3] * b[2], a[3] * b[1] - a[1] * b[3],
           a[1] * b[2] - a[2] * b[1] }
end

local FRENET = { name = "frenet", t = 1 }

--- s:frenet(t) -> T, N, B: unit tangent, principal normal, binormal (d = 3).
function frames.frenet(s, t)
  local d = s:dim()
  if d ~= 3 then blame.fail(FRENET, "t", "a curve of dimension %d has no "
    .. "Frenet frame (d = 3 only)", d) end
  local v, a = { s:deriv(t, 1) }, { s:deriv(t, 2) }
  local T, speed = unit(v)
  if speed == 0 then blame.fail(FRENET, "t", "the tangent vanishes at t = %g",
    t) end
  local b = cross(v, a)
  if dot(b, b) == 0 then blame.fail(FRENET, "t", "the curve is straight at "
    .. "t = %g: no principal normal", t) end
  local B = unit(b)
  return T, cross(B, T), B
end

return frames
