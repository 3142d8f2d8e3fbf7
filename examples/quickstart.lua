-- quickstart.lua: one 2-D path, every parameterisation and end condition.
-- Run with `make demo`, or:
--   LUA_PATH="./lua/?.lua;./lua/?/init.lua" LUA_CPATH="./build/?.so" \
--     lua5.4 examples/quickstart.lua
local spline = require "spline"

-- A path with one long and several short legs: where parameterisations
-- differ most.
local path = { { 0, 0 }, { 1, 1 }, { 1.5, 1 }, { 5, 0 }, { 5.5, 1 }, { 6, 3 } }

-- How far a curve strays from the polyline through its points, sampled
-- densely: a rough measure of overshoot.
local function stray(s, pts)
  local worst = 0
  local t0, t1 = s:domain()
  local k = s:knots()
  for i = 0, 2000 do
    local t = t0 + (t1 - t0) * i / 2000
    local seg, tau = s:segment(t)
    local a, b = pts[seg], pts[seg + 1]
    local u = tau / (k[seg + 1] - k[seg])
    local x, y = s:eval(t)
    local px, py = a[1] + u * (b[1] - a[1]), a[2] + u * (b[2] - a[2])
    worst = math.max(worst, math.sqrt((x - px) ^ 2 + (y - py) ^ 2))
  end
  return worst
end

local function row(label, s, pts)
  local t0, t1 = s:domain()
  local dx, dy = s:deriv(t0)
  local x, y = s:eval((t0 + t1) / 2)
  print(("%-30s %8.3f  (%6.3f,%6.3f)  (%6.3f,%6.3f)  %6.3f"):format(
    label, t1, dx, dy, x, y, stray(s, pts or path)))
end

print(("%-30s %8s  %15s  %15s  %6s"):format("fit", "T_n", "P'(T_1)",
      "P(mid)", "stray"))
for _, param in ipairs { "uniform", "chord", "centripetal", 0.25 } do
  row("param = " .. tostring(param), spline.fit(path, { param = param }))
end
row("param = function (Manhattan)", spline.fit(path, { param = "manhattan" }))
for _, ends in ipairs { "natural", "notaknot", "bessel", "parabolic" } do
  row("ends = " .. ends, spline.fit(path, { ends = ends }))
end
row("ends = {tangent}, {second}", spline.fit(path, {
  ends = { { tangent = { 1, 0 } }, { second = { 0, 0 } } } }))
row("ends = scripted (P'_1 = 0)", spline.fit(path, {
  ends = { function() return 1, 0, { 0, 0 } end, "natural" } }))

local loop = { { 0, 0 }, { 2, -1 }, { 4, 0 }, { 3, 2 }, { 0, 0 } }
row("loop, ends = periodic", spline.fit(loop, { ends = "periodic" }), loop)
row("loop, ends = anticyclic", spline.fit(loop, { ends = "anticyclic" }),
    loop)

local s = spline.fit(path, { param = "centripetal" })
print(("\n%s\nhalfway: (%.4f, %.4f)"):format(tostring(s),
      s:eval(select(2, s:domain()) / 2)))
