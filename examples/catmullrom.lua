-- catmullrom.lua: a path through waypoints with centripetal Catmull-Rom
-- (no cusps and no self-intersections inside a segment), against uniform
-- Catmull-Rom, which loops at the sharp turn.
local spline = require "spline"

-- Waypoints with a tight turn between two long legs.
local waypoints = { { 0, 0 }, { 4, 0 }, { 4.2, 0.3 }, { 4, 0.6 }, { 0, 0.6 } }

-- The path only ever turns left (counter-clockwise). Count the samples
-- where it turns right instead: a loop or a cusp inside a segment.
local function wrong_turns(s)
  local t0, t1 = s:domain()
  local prev, turns = nil, 0
  local last
  for i = 0, 400 do
    local x, y = s:eval(t0 + (t1 - t0) * i / 400)
    if last then
      local dx, dy = x - last[1], y - last[2]
      if prev then
        local cross = prev[1] * dy - prev[2] * dx
        if cross < -1e-12 then turns = turns + 1 end
      end
      prev = { dx, dy }
    end
    last = { x, y }
  end
  return turns
end

for _, param in ipairs { "uniform", "chord", "centripetal" } do
  local s = spline.fit(waypoints, { tangents = "catmullrom", param = param })
  local t0, t1 = s:domain()
  local x, y = s:eval((t0 + t1) / 2)
  print(("%-12s %s\n%12s halfway (%.3f, %.3f); samples turning the wrong way: %d"):format(
    param, tostring(s), "", x, y, wrong_turns(s)))
end

-- Kochanek-Bartels: tension tightens the path, continuity -1 gives corners.
local tight = spline.fit(waypoints, { tangents = "kb", tension = 0.5,
                                      param = "centripetal" })
local corners = spline.fit(waypoints, { tangents = "kb", continuity = -1,
                                        param = "centripetal" })
local _, arriving = corners:tangents()
print(("kb tension 0.5: %s\nkb continuity -1: the arriving tangent at point 3 "
       .. "is (%.3f, %.3f)"):format(tostring(tight), arriving[3][1],
       arriving[3][2]))
