-- An experiment for `spline run`: the points of points.csv under three
-- parameterisations, one of them scripted, and a scripted end condition.
local function chordpow(p, q)  -- |dP|^0.75, written out
  return math.sqrt((q[1] - p[1]) ^ 2 + (q[2] - p[2]) ^ 2) ^ 0.75
end
local function along_chord(side, points, lengths)  -- end tangent on the chord
  local n = #points
  local a, b, h = points[1], points[2], lengths[1]
  if side == "last" then a, b, h = points[n - 1], points[n], lengths[n - 1] end
  return 1, 0, { (b[1] - a[1]) / h, (b[2] - a[2]) / h }
end
return {
  data = "points.csv",
  variants = {
    { name = "chord", param = "chord" },
    { name = "power 0.75", param = chordpow },
    { name = "centripetal, chord ends", param = "centripetal",
      ends = { along_chord, along_chord } },
  },
}
