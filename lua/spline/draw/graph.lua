--- The graph of a 1-D spline y(t) as a 2-D spline: t -> (t, y(t)), exactly.
-- A cubic Hermite segment from (T_k, y_k) to (T_{k+1}, y_{k+1}) with the
-- tangents (1, y'_k) and (1, y'_{k+1}) has x(t) = t (the Hermite cubic of
-- a straight line with its own slope), so the 2-D curve with the same
-- knots and these tangents is the graph itself: its length, bounds,
-- curvature and flattening are the graph's, from the module's own
-- methods. Used by the drawing code (lua/spline/draw/svg.lua) and the command
-- line's metrics.
local graph = {}

--- The 2-D spline (t, y(t)) of the 1-D spline s.
function graph.of(s)
  local fit = require("spline").fit
  local T, y = s:knots(), s:points()
  local out, arriving = s:tangents()
  local pts, lv, av = {}, {}, {}
  for i = 1, #T do
    pts[i], lv[i] = { T[i], y[i] }, { 1, out[i] }
    av[i] = { 1, (arriving or out)[i] }
  end
  return fit(pts, { knots = T, tangents = lv,
                    tangents_in = arriving and av or nil })
end

return graph
