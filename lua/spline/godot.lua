--- Godot's Curve2D / Curve3D arrays (docs/lua.md, "Godot curves"): a
-- point, the handle arriving at it and the one leaving it, the handles
-- relative to their point. Segment k of such a curve is the cubic Bezier
-- P_k, P_k + out_k, P_{k+1} + in_{k+1}, P_{k+1} over Godot's parameter
-- k .. k+1, so with uniform knots out_k = m_k h / 3 and
-- in_{k+1} = -m_{k+1} h / 3 (h = 1). Curve3D's tilts, interpolated
-- linearly as Godot does, become a roll for s:frames.
local blame = require "spline.blame"

local godot = {}

local WHO = { name = "from_godot", points = 1 }

local ARG = { points = 1, ins = 2, outs = 3 }

-- v, the i-th of what ("points", "ins", "outs"): d finite numbers.
local function vec(v, i, what, d)
  local ok = type(v) == "table" and #v == d
  for j = 1, ok and d or 0 do
    local x = v[j]
    ok = ok and type(x) == "number" and x == x and math.abs(x) < math.huge
  end
  if not ok then
    blame.fail({ name = "from_godot", points = ARG[what] }, "points",
               "%s[%d]: a point of %d finite numbers expected", what, i, d)
  end
  return v
end

local function add(p, h)
  local r = {}
  for j = 1, #p do r[j] = p[j] + h[j] end
  return r
end

--- spline.from_godot(points, ins, outs [, tilts]) -> s [, roll]: the
-- spline tracing Godot's curve (knots 0, 1, ..., n-1: Godot's own
-- parameter), and with tilts (n angles) the 1-D spline of them, linear
-- between points, to pass as s:frames' roll.
function godot.reader(from_bezier)
  return function(points, ins, outs, tilts)
    local args = { points, ins, outs }
    for arg = 1, 3 do
      local t = args[arg]
      if type(t) ~= "table" then
        blame.fail({ name = "from_godot", points = arg }, "points",
                   "table of points expected, got %s", type(t))
      end
    end
    local n = #points
    if n < 2 then
      blame.fail(WHO, "points", "need at least 2 points, got %d", n)
    end
    if #ins ~= n or #outs ~= n then
      blame.fail({ name = "from_godot", points = #ins ~= n and 2 or 3 },
                 "points", "%d handles for %d points", #ins ~= n and #ins
                 or #outs, n)
    end
    local d = type(points[1]) == "table" and #points[1] or 0
    local segs = {}
    for k = 1, n - 1 do
      local p, q = vec(points[k], k, "points", d), vec(points[k + 1], k + 1,
                                                      "points", d)
      segs[k] = { p, add(p, vec(outs[k], k, "outs", d)),
                  add(q, vec(ins[k + 1], k + 1, "ins", d)), q }
    end
    local s = from_bezier(segs)
    if tilts == nil then return s end
    if type(tilts) ~= "table" or #tilts ~= n then
      blame.fail({ name = "from_godot", points = 4 }, "points",
                 "tilts: %d angles expected, got %s", n, type(tilts) == "table"
                 and #tilts or type(tilts))
    end
    local roll = {}
    for k = 1, n - 1 do
      local a, b = tilts[k], tilts[k + 1]
      if type(a) ~= "number" or type(b) ~= "number" then
        blame.fail({ name = "from_godot", points = 4 }, "points",
                   "tilts[%d]: number expected", type(a) ~= "number" and k
                   or k + 1)
      end
      roll[k] = { a, a + (b - a) / 3, b - (b - a) / 3, b }
    end
    return s, from_bezier(roll)
  end
end

--- s:godot() -> points, ins, outs: Godot's arrays of the curve (the
-- first point's in and the last one's out zero: no segment uses them).
function godot.method(s)
  local points, ins, outs = {}, {}, {}
  local segs = s:bezier()
  local d = s:dim()
  local zero = {}
  for j = 1, d do zero[j] = 0 end
  if d == 1 then
    blame.raise("godot: Godot's curves are 2-D or 3-D, the spline is 1-D")
  end
  for k, B in ipairs(segs) do
    local o, i = {}, {}
    for j = 1, d do
      o[j] = B[2][j] - B[1][j]
      i[j] = B[3][j] - B[4][j]
    end
    points[k], outs[k], ins[k + 1] = B[1], o, i
  end
  points[#segs + 1] = segs[#segs][4]
  ins[1], outs[#segs + 1] = zero, { (table.unpack or unpack)(zero) }
  return points, ins, outs
end

return godot
