--- A view of a spline by arc length: view:eval(distance) is the point that
-- far along the curve from its start, for moving at constant speed (a
-- camera, a game object at v units per second). A view is of its spline:
-- it reads the spline's length and shape at every call, so it follows
-- every edit. On a closed curve distances wrap; on an open one they must
-- lie in [0, view:length()] (within rounding of the ends).
local blame = require "spline.blame"

local View = {}
View.__index = View

local unpack = require("spline.util").unpack

-- The view's spline, or an error for a view method called with a dot.
local function spline_of(self, name)
  if getmetatable(self) ~= View then
    blame.fail({ name = name, self = 1 }, "self", "a by-length view "
               .. "expected, got %s: call it as view:%s(...)", type(self),
               name)
  end
  return self.s
end

-- The parameter at distance d of s, the distance checked as a number.
local function t_at(s, d, name)
  if type(d) ~= "number" then
    d = tonumber(d)  -- a numeric string, as the C methods take it
    if d == nil then
      blame.fail({ name = name, d = 1 }, "d", "distance: number expected")
    end
  end
  if s:closed() then
    local total = s:length()
    if d ~= d or d == math.huge or d == -math.huge then
      blame.fail({ name = name, d = 1 }, "d", "distance is not finite (%s)",
                 tostring(d))
    end
    d = total > 0 and d % total or 0  -- a curve of no length: its point
  end
  local t = blame.call(s.at_length, s, d)  -- (no tail call: 5.1 would lose
  return t                                 -- the user's line)
end

--- The view's spline's whole length.
function View:length() return spline_of(self, "length"):length() end

--- The parameter t at distance d.
function View:t(d) return t_at(spline_of(self, "t"), d, "t") end

--- The point at distance d.
function View:eval(d)
  local s = spline_of(self, "eval")
  return s:eval(t_at(s, d, "eval"))
end

--- The unit tangent at distance d: the direction of motion (zero where the
-- curve stands still).
function View:direction(d)
  local s = spline_of(self, "direction")
  local v = { s:deriv(t_at(s, d, "direction")) }
  local len = 0
  for i = 1, #v do len = len + v[i] * v[i] end
  len = math.sqrt(len)
  for i = 1, #v do v[i] = len > 0 and v[i] / len or 0 end
  return unpack(v)
end

--- s:by_length() -> the view of s.
return function(s)
  return setmetatable({ s = s }, View)
end
