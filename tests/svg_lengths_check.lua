--- The lengths and points at lengths of SVG paths parsed by spline.svg_path,
-- against those of svg-path-properties (tests/svg_lengths.js's output):
-- lua5.4 tests/svg_lengths_check.lua PATHS NPM_OUTPUT. Each path's length
-- within 1e-4 of its (it measures an arc as 300 chords), each of its
-- points on our curve within 1e-6 of the length, at a distance along it
-- within 1e-3 of the length of the one asked for (it searches a Bezier's
-- parameter until the length is within 1e-3 of the segment's). On an
-- arc of an ellipse that is not a circle it takes the point at the
-- fraction of the angle, not of the length: paths marked "~ " in PATHS
-- have their points checked on the curve only. Exits 1 on the first
-- disagreement.
local spline = require "spline"

local function lines(name)
  local list = {}
  for l in io.lines(name) do
    if l:match("%S") then list[#list + 1] = l end
  end
  return list
end

-- The point of the subpaths nearest to q: its distance, and its distance
-- along them, one after the other (the moves between them have no
-- length, as in SVG).
local function nearest(splines, q)
  local best, along, before = math.huge, 0, 0
  for _, s in ipairs(splines) do
    local t, dist = s:closest(q)
    if dist < best then
      best, along = dist, before + s:length(s:domain(), t)
    end
    before = before + s:length()
  end
  return best, along
end

local paths, ref = lines(arg[1]), lines(arg[2])
assert(#paths == #ref, "one line of reference per path")
local worst_len, worst_pt, worst_at = 0, 0, 0
for i, line in ipairs(paths) do
  local d, by_angle = line:gsub("^~ ", "")
  local want = {}
  for v in ref[i]:gmatch("%S+") do want[#want + 1] = tonumber(v) end
  local splines = spline.svg_path(d)
  local total = 0
  for _, s in ipairs(splines) do total = total + s:length() end
  local e = math.abs(total - want[1]) / want[1]
  worst_len = math.max(worst_len, e)
  if e > 1e-4 then
    print(("path %d (%s): length %.17g, svg-path-properties %.17g"):format(
          i, d, total, want[1]))
    os.exit(1)
  end
  for k = 0, 8 do
    local q = { want[2 + 2 * k], want[3 + 2 * k] }
    local dist, along = nearest(splines, q)
    if k == 8 then  -- the end (of a closed subpath, also its start)
      local last = splines[#splines]
      local e = { last:eval(select(2, last:domain())) }
      dist, along = math.sqrt((e[1] - q[1]) ^ 2 + (e[2] - q[2]) ^ 2), total
    end
    if by_angle > 0 then along = total * k / 8 end
    worst_pt = math.max(worst_pt, dist / total)
    worst_at = math.max(worst_at, math.abs(along - total * k / 8) / total)
    if dist > 1e-6 * total or math.abs(along - total * k / 8) > 1e-3 * total
    then
      print(("path %d (%s): svg-path-properties' point at %d/8 of the "
             .. "length, (%.17g, %.17g), is %.3g from the curve, at %.17g "
             .. "along it of %.17g"):format(i, d, k, q[1], q[2], dist, along,
             total))
      os.exit(1)
    end
  end
end
print(("svg paths: %d agree with svg-path-properties (of the length: "
       .. "lengths within %.2g, its points %.2g from the curve and %.2g "
       .. "along it from where asked)"):format(#paths, worst_len, worst_pt,
       worst_at))
