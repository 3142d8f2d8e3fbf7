-- conf.lua: the window of the curve editor (LÖVE 11). The self-test
-- (`--selftest FILE`, run headless by `make test-love`) runs unsynced and
-- needs no sound.
local selftest = false
for _, a in ipairs(arg or {}) do selftest = selftest or a == "--selftest" end

function love.conf(t)
  t.identity = "spline-curve-editor"
  t.version = "11.0"
  t.window.title = "spline: a curve editor"
  t.window.width, t.window.height = 800, 600
  t.window.vsync = selftest and 0 or 1
  t.window.msaa = 0
  t.modules.audio = false
  t.modules.sound = false
  t.modules.joystick = false
  t.modules.physics = false
  t.modules.video = false
end
