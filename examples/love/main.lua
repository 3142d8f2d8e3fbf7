-- main.lua: a small curve editor for LÖVE 11 on the spline module.
--
--   drag a point              move it (s:set, no refit of the rest)
--   right click off a point   add one on the nearest segment (s:insert)
--   right click on a point    delete it (s:remove)
--   P / E / T                 cycle the parameterisation (one is a Lua
--                             function of the game's own), the end
--                             conditions and the tangent rule
--   space                     stop and start the moving object
--
-- A beacon near the bottom moves by keyframes (keys.lua: spline.keys).
-- It draws the curve (a batch evaluation into a float buffer, as an
-- engine fills a vertex buffer), each point's tangent as the Bezier
-- handles P +- h P'/3, tick marks at equal arc length (s:at_length), the
-- point of the curve nearest the mouse (s:closest), an object moving at
-- constant speed, its heading from the tangent, and under the curve a
-- road: s:sweep of a segment across it, its float32 vertices and 32-bit
-- indices handed to a LÖVE Mesh as they are.
--
-- `love examples/love` from the repository (after `make love` built the
-- module for LuaJIT) or `make love`; `--selftest FILE` runs the scripted
-- self-test that `make test-love` runs headless: edits and option changes
-- over a fixed number of frames, checks that the curve's pixels lie where
-- s:eval says, a screenshot into FILE, the mean frame time, and exit
-- status 0 only when every check held. README.md says how a game ships
-- the module.

-- The module from this repository: lua/ for the Lua half, build/jit for
-- the C half built against LuaJIT (a game ships them in its own folder).
local root = love.filesystem.getSource() .. "/../.."
package.path = root .. "/lua/?.lua;" .. root .. "/lua/?/init.lua;"
               .. package.path
package.cpath = root .. "/build/jit/?.so;" .. package.cpath

local spline = require "spline"
local ffi = require "ffi"
local beacon = require "keys"  -- examples/love/keys.lua

local W, H = 800, 600
local CURVE = { 0.2, 0.8, 1.0 }      -- the curve's colour (the self-test's)
local SAMPLES = 400                  -- vertices of the drawn curve
local TICK = 40                      -- pixels of arc length between ticks
local ROAD = { { -14, 0 }, { 14, 0 } } -- the road's profile, left to right
local ROAD_COLOUR = { 0.24, 0.25, 0.3 }
local SPEED = 150                    -- the object's pixels per second

-- The game's own parameterisation: chord lengths, but never below 60
-- pixels, so that points dropped close together are not rushed through.
local function padded_chord(p, q)
  return math.max(60, math.sqrt((q[1] - p[1]) ^ 2 + (q[2] - p[2]) ^ 2))
end

local PARAMS = {
  { "chord", "chord" }, { "centripetal", "centripetal" },
  { "uniform", "uniform" }, { "padded chord (a Lua function)", padded_chord },
}
local ENDS = { "natural", "notaknot", "bessel", "periodic" }
local RULES = { "c2", "catmullrom", "cardinal", "kb", "akima", "pchip" }

local ed = {
  points = { { 110, 420 }, { 220, 190 }, { 380, 330 }, { 520, 140 },
             { 690, 250 }, { 620, 470 } },
  param = 1, ends = 1, rule = 1,
  s = nil, err = nil,
  drag = nil, mouse = { 400, 300 },
  distance = 0, moving = true,
}

-- The drawn curve: parameters in doubles, vertices in floats, two to a
-- point (stride 2), as a mesh's vertex buffer would take them.
local ts = ffi.new("double[?]", SAMPLES)
local xy = ffi.new("float[?]", 2 * SAMPLES)
local line = {}
local road  -- the road's Mesh

-- A 2-D curve's sweep: per vertex 2 floats of position, 3 of normal, 2 of
-- uv (u the arc length); indices 0-based, as Mesh:setVertexMap takes them.
local ROAD_FORMAT = { { "VertexPosition", "float", 2 },
                      { "VertexNormal", "float", 3 },
                      { "VertexTexCoord", "float", 2 } }
local function road_mesh(s)
  local vertices, indices, count = s:sweep(ROAD, 0.25, { output = "float" })
  local m = love.graphics.newMesh(ROAD_FORMAT, count, "triangles", "static")
  m:setVertices(love.data.newByteData(vertices))
  m:setVertexMap(love.data.newByteData(indices), "uint32")
  return m, count
end

local function closed() return ENDS[ed.ends] == "periodic" end
local function own_ends()
  return RULES[ed.rule] == "akima" or RULES[ed.rule] == "pchip"
end

-- A fresh fit of the editor's points with the current options.
local function refit()
  local pts = {}
  for i, p in ipairs(ed.points) do pts[i] = { p[1], p[2] } end
  if closed() then pts[#pts + 1] = { pts[1][1], pts[1][2] } end
  local opts = { param = PARAMS[ed.param][2], tangents = RULES[ed.rule],
                 tension = 0.5, continuity = -0.5 }
  if not own_ends() or closed() then opts.ends = ENDS[ed.ends] end
  local ok, s = pcall(spline.fit, pts, opts)
  if ok then ed.s, ed.err = s, nil else ed.err = tostring(s) end
end

-- An edit of the spline in place, or a refit if the spline refuses it.
local function edit(f)
  if not (ed.s and pcall(f, ed.s)) then refit() end
end

local function nearest_point(x, y)
  for i, p in ipairs(ed.points) do
    if (p[1] - x) ^ 2 + (p[2] - y) ^ 2 <= 100 then return i end
  end
  return nil
end

local function move_point(k, x, y)
  ed.points[k] = { x, y }
  edit(function(s) s:set(k, { x, y }) end)
end

local function add_point(x, y)
  if not ed.s then return end
  local t = ed.s:closest({ x, y })
  local k = ed.s:segment(t)  -- the new point goes between k and k + 1
  table.insert(ed.points, k + 1, { x, y })
  edit(function(s) s:insert(k + 1, { x, y }) end)
end

local function delete_point(k)
  if #ed.points <= 3 then return end
  table.remove(ed.points, k)
  edit(function(s) s:remove(k) end)
end

local function cycle(which, list)
  ed[which] = ed[which] % #list + 1
  refit()
end

local function label()
  return ("param: %s [P]    ends: %s [E]    tangents: %s [T]"):format(
    PARAMS[ed.param][1], own_ends() and not closed()
    and "the rule's own" or ENDS[ed.ends], RULES[ed.rule])
end

-- Per frame: the curve's vertices, the moving object's distance.
local function update(dt)
  local s = ed.s
  if not s then return end
  local t0, t1 = s:domain()
  for i = 0, SAMPLES - 1 do
    ts[i] = t0 + (t1 - t0) * i / (SAMPLES - 1)
  end
  if spline.ffi then  -- one C call for every vertex
    s:eval(ts, xy, SAMPLES, 2)
    for i = 1, 2 * SAMPLES do line[i] = xy[i - 1] end
  else  -- (the module's symbols out of the FFI's reach: a call per vertex)
    for i = 0, SAMPLES - 1 do
      line[2 * i + 1], line[2 * i + 2] = s:eval(ts[i])
    end
  end
  if road then road:release() end
  road = road_mesh(s)
  if ed.moving then beacon.update(dt) end
  local total = s:length()
  if ed.moving then ed.distance = (ed.distance + SPEED * dt) % total end
  if ed.distance > total then ed.distance = 0 end
end

-- The unit normal of the curve at t (left of the direction of motion).
local function normal(s, t)
  local dx, dy = s:deriv(t)
  local len = math.sqrt(dx * dx + dy * dy)
  if len == 0 then return 0, 0 end
  return -dy / len, dx / len
end

local function draw()
  local g = love.graphics
  g.clear(0.09, 0.1, 0.12)
  g.setLineStyle("rough")
  local s = ed.s
  if s then
    -- the road under the curve: the sweep's Mesh
    g.setColor(ROAD_COLOUR)
    g.draw(road)
    -- each point's tangent, as its Bezier handles P -+ h P'/3
    local T, P = s:knots(), s:points()
    local out, arrive = s:tangents()
    arrive = arrive or out
    g.setLineWidth(1)
    for i = 1, #P do
      local hb = i > 1 and (T[i] - T[i - 1]) / 3 or 0
      local ha = i < #P and (T[i + 1] - T[i]) / 3 or 0
      local p, vo, vi = P[i], out[i], arrive[i]
      g.setColor(0.95, 0.6, 0.25)
      g.line(p[1] - hb * vi[1], p[2] - hb * vi[2], p[1], p[2],
             p[1] + ha * vo[1], p[2] + ha * vo[2])
      g.circle("fill", p[1] - hb * vi[1], p[2] - hb * vi[2], 3)
      g.circle("fill", p[1] + ha * vo[1], p[2] + ha * vo[2], 3)
    end
    -- tick marks at equal arc length
    local total = s:length()
    g.setColor(0.55, 0.6, 0.65)
    for i = 0, math.floor(total / TICK) do
      local t = s:at_length(math.min(i * TICK, total))
      local x, y = s:eval(t)
      local nx, ny = normal(s, t)
      g.line(x - 7 * nx, y - 7 * ny, x + 7 * nx, y + 7 * ny)
    end
    -- the curve
    g.setColor(CURVE)
    g.setLineWidth(3)
    g.line(line)
    g.setLineWidth(1)
    -- the knots: the points themselves
    for i, p in ipairs(ed.points) do
      g.setColor(i == ed.drag and { 1, 1, 1 } or { 0.9, 0.9, 0.95 })
      g.circle("line", p[1], p[2], 7)
    end
    -- the point of the curve nearest the mouse
    local mx, my = ed.mouse[1], ed.mouse[2]
    local tc = s:closest({ mx, my })
    local cx, cy = s:eval(tc)
    g.setColor(0.6, 0.95, 0.5)
    g.line(mx, my, cx, cy)
    g.circle("fill", cx, cy, 4)
    g.line(mx - 6, my, mx + 6, my)
    g.line(mx, my - 6, mx, my + 6)
    -- the object, at constant speed, heading along the tangent
    local to = s:at_length(ed.distance)
    local ox, oy = s:eval(to)
    local dx, dy = s:deriv(to)
    g.push()
    g.translate(ox, oy)
    g.rotate(math.atan2(dy, dx))
    g.setColor(1, 0.35, 0.45)
    g.polygon("fill", 12, 0, -8, -7, -8, 7)
    g.pop()
  end
  beacon.draw(g)
  g.setColor(0.9, 0.9, 0.9)
  g.print(label(), 10, 10)
  g.print("drag a point to move it; right click to add or delete one; "
          .. "space: stop the object", 10, 28)
  if ed.err then
    g.setColor(1, 0.4, 0.4)
    g.print(ed.err, 10, H - 24)
  end
end

-- {===================================================== the self-test

-- What the scripted run does, frame by frame: drags, additions,
-- deletions and every option, each checked a few frames later.
local SCRIPT = {}
for f = 10, 40 do  -- drag point 2 along a line
  SCRIPT[f] = function()
    move_point(2, 220 + 4 * (f - 10), 190 + 3 * (f - 10))
  end
end
SCRIPT[50] = function() add_point(450, 250) end
SCRIPT[70] = function() delete_point(4) end
for i = 1, #PARAMS do
  SCRIPT[80 + 10 * i] = function() cycle("param", PARAMS) end
end
for i = 1, #ENDS do
  SCRIPT[130 + 10 * i] = function() cycle("ends", ENDS) end
end
for i = 1, #RULES do
  SCRIPT[180 + 10 * i] = function() cycle("rule", RULES) end
end
SCRIPT[245] = function() cycle("rule", RULES) end  -- catmullrom
SCRIPT[250] = function()  -- the game's own function
  for _ = 1, 3 do cycle("param", PARAMS) end
end
SCRIPT[255] = function() move_point(1, 90, 380) end
local LAST = 270

local test = { out = nil, frame = 0, passed = 0, failed = 0, dt = 0,
               work = 0, canvas = nil }

local function check(ok, what)
  if ok then test.passed = test.passed + 1
  else
    test.failed = test.failed + 1
    print("love: FAILED at frame " .. test.frame .. ": " .. what)
  end
end

-- 1 if the pixel at (x, y) or one next to it has the curve's colour.
local function on_curve(img, x, y)
  for dx = -1, 1 do
    for dy = -1, 1 do
      local px, py = math.floor(x + 0.5) + dx, math.floor(y + 0.5) + dy
      if px >= 0 and py >= 0 and px < W and py < H then
        local r, g, b = img:getPixel(px, py)
        if math.abs(r - CURVE[1]) < 0.02 and math.abs(g - CURVE[2]) < 0.02
           and math.abs(b - CURVE[3]) < 0.02 then
          return true
        end
      end
    end
  end
  return false
end

-- The road's colour at (x, y), exactly.
local function on_road(img, x, y)
  local r, g, b = img:getPixel(math.floor(x + 0.5), math.floor(y + 0.5))
  return math.abs(r - ROAD_COLOUR[1]) < 0.02
         and math.abs(g - ROAD_COLOUR[2]) < 0.02
         and math.abs(b - ROAD_COLOUR[3]) < 0.02
end

-- The frame just drawn: wherever s:eval puts the curve, away from what is
-- drawn over it, its colour is there, and the road's 9 pixels to either
-- side; 30 pixels off it, neither.
local function check_pixels(img)
  local s = ed.s
  check(s ~= nil, "a spline to draw (" .. tostring(ed.err) .. ")")
  if not s then return end
  local t0, t1 = s:domain()
  local covered = {}  -- what is drawn over the curve: points, markers
  for _, p in ipairs(ed.points) do covered[#covered + 1] = p end
  covered[#covered + 1] = { s:eval(s:closest(ed.mouse)) }
  covered[#covered + 1] = { s:eval(s:at_length(ed.distance)) }
  covered[#covered + 1] = { beacon.position() }
  local hits, off, tried, roads = 0, 0, 0, 0
  for i = 0, 96 do
    local t = t0 + (t1 - t0) * (i + 0.37) / 97.37
    local x, y = s:eval(t)
    local clear = y > 48 and y < H - 30
    for _, c in ipairs(covered) do
      clear = clear and (c[1] - x) ^ 2 + (c[2] - y) ^ 2 > 20 ^ 2
    end
    if clear then
      tried = tried + 1
      if on_curve(img, x, y) then hits = hits + 1 end
      local nx, ny = normal(s, t)
      if on_road(img, x + 9 * nx, y + 9 * ny)
         and on_road(img, x - 9 * nx, y - 9 * ny) then
        roads = roads + 1
      end
      local qx, qy = x + 30 * nx, y + 30 * ny
      local _, dist = s:closest({ qx, qy })
      if dist > 12 and not on_curve(img, qx, qy) then off = off + 1
      elseif dist <= 12 then off = off + 1 end  -- the curve itself is near
    end
  end
  check(tried >= 40, ("enough of the curve in the clear (%d)"):format(tried))
  check(hits == tried, ("the curve drawn where s:eval says: %d of %d")
                       :format(hits, tried))
  check(off == tried, ("nothing drawn in the curve's colour off it: %d of %d")
                      :format(off, tried))
  check(roads >= tried - 4, ("the road on both sides of the curve: %d of %d")
                            :format(roads, tried))
end

-- What the frame's spline must be: the options the script chose, tick
-- marks at equal arc length, the nearest point no farther than any other.
local function check_spline()
  local s = ed.s
  if not s then return end
  check(#s == #ed.points + (closed() and 1 or 0), "the spline's points")
  local text = tostring(s)
  local param = PARAMS[ed.param][2]
  local want = { "param=" .. (type(param) == "string" and param
                              or "function") }
  if RULES[ed.rule] ~= "c2" then
    want[#want + 1] = "tangents=" .. RULES[ed.rule]
  end
  if closed() then want[#want + 1] = "ends=periodic" end
  for _, w in ipairs(want) do
    check(text:find(w, 1, true) ~= nil, ("%s shows %s"):format(text, w))
  end
  check(not own_ends() or closed() or not text:find("ends=", 1, true),
        text .. " shows no ends: the rule makes its own")
  local total = s:length()
  local a = s:at_length(total / 3)
  local b = s:at_length(2 * total / 3)
  check(math.abs(s:length(a, b) - total / 3) < 1e-6 * total,
        "ticks at equal arc length")
  local t, dist = s:closest(ed.mouse)
  local x, y = s:eval(t)
  check(math.abs(math.sqrt((x - ed.mouse[1]) ^ 2 + (y - ed.mouse[2]) ^ 2)
                 - dist) < 1e-6, "the nearest point's distance")
  local t0, t1 = s:domain()
  for i = 0, 50 do
    local px, py = s:eval(t0 + (t1 - t0) * i / 50)
    if (px - ed.mouse[1]) ^ 2 + (py - ed.mouse[2]) ^ 2 < dist ^ 2 - 1e-6 then
      check(false, "a curve point nearer the mouse than s:closest's")
      break
    end
  end
end

local function selftest_frame(dt)
  test.frame = test.frame + 1
  local f = test.frame
  ed.mouse = { 400 + 250 * math.cos(f / 40), 300 + 180 * math.sin(f / 40) }
  if SCRIPT[f] then SCRIPT[f]() end
  local start = love.timer.getTime()
  update(1 / 60)  -- a fixed step: the same frames on every machine
  love.graphics.setCanvas(test.canvas)
  draw()
  love.graphics.setCanvas()
  test.work = test.work + love.timer.getTime() - start
  test.dt = test.dt + dt
  if f % 10 == 5 or f == LAST then
    check_pixels(test.canvas:newImageData())
    check_spline()
    beacon.check(check, test.canvas:newImageData())
  end
  if f == LAST then
    local img = test.canvas:newImageData()
    local file = io.open(test.out, "wb")
    check(file ~= nil, "open " .. test.out)
    if file then
      file:write(img:encode("png"):getString())
      file:close()
    end
    check(spline.ffi == true, "the FFI path is installed")
    print(("love: %d frames, mean frame time %.3f ms (update and draw %.3f "
           .. "ms), LÖVE %s, %s, FFI path %s"):format(
      f, 1000 * test.dt / f, 1000 * test.work / f,
      table.concat({ love.getVersion() }, ".", 1, 3), jit.version,
      tostring(spline.ffi)))
    print(("love: %d passed, %d failed"):format(test.passed, test.failed))
    love.event.quit(test.failed == 0 and 0 or 1)
  end
end

-- }=====================================================

function love.load(args)
  for i, a in ipairs(args or {}) do
    if a == "--selftest" then test.out = args[i + 1] or "selftest.png" end
  end
  love.graphics.setDefaultFilter("nearest", "nearest")
  if test.out then test.canvas = love.graphics.newCanvas(W, H) end
  refit()
end

function love.update(dt)
  if test.out then selftest_frame(dt) else update(dt) end
end

function love.draw()
  if test.out then
    love.graphics.setColor(1, 1, 1)
    love.graphics.draw(test.canvas)
  else
    draw()
  end
end

function love.mousepressed(x, y, button)
  local k = nearest_point(x, y)
  if button == 1 and k then ed.drag = k
  elseif button == 2 and k then delete_point(k)
  elseif button == 2 then add_point(x, y) end
end

function love.mousereleased() ed.drag = nil end

function love.mousemoved(x, y)
  ed.mouse = { x, y }
  if ed.drag then move_point(ed.drag, x, y) end
end

function love.keypressed(key)
  if key == "p" then cycle("param", PARAMS)
  elseif key == "e" then cycle("ends", ENDS)
  elseif key == "t" then cycle("rule", RULES)
  elseif key == "space" then ed.moving = not ed.moving
  elseif key == "escape" then love.event.quit() end
end
