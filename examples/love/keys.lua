-- keys.lua: an object animated from a keyframe curve (spline.keys), as an
-- animator would key it: a beacon that eases out of the corner (clamped
-- keys: no overshoot), swings in on weighted handles, holds still (a
-- constant key), then runs on and ping-pongs back forever (post =
-- "pingpong"). The clock is the curve's time; its position is one
-- c:eval per frame. main.lua draws it over everything and checks it in
-- the self-test.
local spline = require "spline"

local beacon = {
  COLOR = { 1, 0.85, 0.1 },
  clock = 0,
  curve = spline.keys({
    { 0.0, { 60, 540 } },
    { 0.8, { 200, 500 }, mode = "clamped" },
    { 1.6, { 330, 555 }, weight = 0.7 },
    { 2.2, { 360, 548 }, mode = "constant" },  -- holds until the next key
    { 3.0, { 470, 520 }, mode = "clamped" },
    { 4.0, { 740, 545 } },
  }, { post = "pingpong" }),
}

function beacon.update(dt) beacon.clock = beacon.clock + dt end

function beacon.position() return beacon.curve:eval(beacon.clock) end

function beacon.draw(g)
  local x, y = beacon.position()
  g.setColor(beacon.COLOR)
  g.rectangle("fill", x - 6, y - 6, 12, 12)
end

-- The self-test's checks (check(ok, what) counts them): the beacon drawn
-- where the curve puts it, inside the curve's range (ping-pong never
-- leaves the keys' values), and a key added on the curve (insert_at, as
-- an editor would) leaving the motion unchanged.
function beacon.check(check, img)
  local x, y = beacon.position()
  local r, g, b = img:getPixel(math.floor(x + 0.5), math.floor(y + 0.5))
  local c = beacon.COLOR
  check(math.abs(r - c[1]) < 0.02 and math.abs(g - c[2]) < 0.02
        and math.abs(b - c[3]) < 0.02, ("the beacon drawn at its keyed "
        .. "position (%.1f, %.1f)"):format(x, y))
  local lo, hi = beacon.curve:range(0, 4)
  check(x >= lo[1] and x <= hi[1] and y >= lo[2] and y <= hi[2],
        "the beacon inside its keys' range")
  local t = 0.3 + (beacon.clock % 3.4)  -- inside the keys, never on one
  local k = #beacon.curve
  local before = { beacon.curve:eval(t + 0.05) }
  local ok = pcall(beacon.curve.insert_at, beacon.curve, t)
  local after = { beacon.curve:eval(t + 0.05) }
  check(ok and #beacon.curve == k + 1, "insert_at adds a key")
  check(math.abs(after[1] - before[1]) < 1e-9
        and math.abs(after[2] - before[2]) < 1e-9,
        "insert_at leaves the motion as it was")
end

return beacon
