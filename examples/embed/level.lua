-- level.lua: a level script for examples/embed/host.c. It defines its own
-- parameterisation and end condition and fits the path; the engine takes
-- the path and moves an object along it in C, with no Lua call per frame.
local spline = require "spline"

-- The designer's parameterisation: chord lengths, but never shorter than
-- 2 units, so that a tight cluster of waypoints is not rushed through.
local function padded_chord(p, q)
  return math.max(2, math.sqrt((q[1] - p[1]) ^ 2 + (q[2] - p[2]) ^ 2))
end

-- The designer's end condition: leave the first waypoint heading due east
-- at the speed of the first chord (a row a P'_1 + b P'_2 = r with a = 1,
-- b = 0), and arrive at the last one however the curve likes (natural).
local function leave_east(side, points, lengths)
  local dx, dy = points[2][1] - points[1][1], points[2][2] - points[1][2]
  return 1, 0, { math.sqrt(dx * dx + dy * dy) / lengths[1], 0 }
end

local waypoints = { { 0, 0 }, { 8, 1 }, { 9, 1.5 }, { 9.5, 3 }, { 12, 6 },
                    { 6, 9 }, { 0, 6 } }
local path = spline.fit(waypoints, { param = padded_chord,
                                     ends = { leave_east, "natural" },
                                     tangents = "c2" })

return {
  path = path,     -- the engine evaluates it in C (spline_lua_tospline)
  speed = 4.0,     -- units per second
  -- what the script itself computes at a distance along the path: the
  -- engine compares its own values with these
  at = function(distance)
    local t = path:at_length(distance)
    local x, y = path:eval(t)
    local dx, dy = path:deriv(t)
    return t, x, y, dx, dy
  end,
}
