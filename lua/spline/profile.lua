--- Profiles for s:sweep: lists of 2-D points {x, y} in the frame at each
-- point of the path (x to the right of travel, y up), counter-clockwise
-- seen looking along the path, so that a closed profile's normals point
-- outward. Each closed profile repeats its first point at the end (the
-- seam); a corner is a repeated point (the normals split there).
local blame = require "spline.blame"

local profile = {}

local function positive(who, which, x, what)
  if type(x) ~= "number" or not (x > 0 and x < math.huge) then
    blame.fail(who, which, "%s must be a positive number, got %s", what,
               tostring(x))
  end
end

local CIRCLE = { name = "circle", r = 1, m = 2 }

--- A circle of radius r in m sides (default 16), centred on the path:
-- m + 1 points from angle 0, counter-clockwise.
function profile.circle(r, m)
  positive(CIRCLE, "r", r, "r")
  if m == nil then m = 16 end
  if type(m) ~= "number" or m < 3 or m ~= math.floor(m) or m > 1e7 then
    blame.fail(CIRCLE, "m", "m must be an integer >= 3, got %s", tostring(m))
  end
  local p = {}
  for i = 0, m - 1 do
    local a = 2 * math.pi * i / m
    p[i + 1] = { r * math.cos(a), r * math.sin(a) }
  end
  p[m + 1] = { p[1][1], p[1][2] }
  return p
end

local RECT = { name = "rect", w = 1, h = 2 }

--- A w by h rectangle centred on the path, its corners repeated (flat
-- sides, sharp edges): 9 points from the bottom left, counter-clockwise.
function profile.rect(w, h)
  positive(RECT, "w", w, "w")
  positive(RECT, "h", h, "h")
  local x, y = w / 2, h / 2
  local corners = { { -x, -y }, { x, -y }, { x, y }, { -x, y } }
  local p = { corners[1] }
  for i = 2, 4 do
    p[#p + 1] = corners[i]
    p[#p + 1] = { corners[i][1], corners[i][2] }
  end
  p[#p + 1] = { -x, -y }
  p[#p + 1] = { -x, -y }
  return p
end

return profile
