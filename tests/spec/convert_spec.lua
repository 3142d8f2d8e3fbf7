-- `spline convert` and Tiled maps as data, run as a user runs the command
-- (lua5.4 bin/spline ...) on tests/data/ (maps and an SVG file written
-- by hand from Tiled's and SVG's documented formats), outputs under
-- build/cli/convert/.
local spline = require "spline"
local support = require "support"
local near = support.near

if _VERSION ~= "Lua 5.4" or jit then  -- make test-compat
  describe("spline convert", function()
    pending("is a Lua 5.4 script: its specs run under Lua 5.4")
  end)
  return
end

local OUT = "build/cli/convert"
os.execute("mkdir -p " .. OUT)

local function quote(s) return "'" .. s:gsub("'", "'\\''") .. "'" end

local function sh(cmd)
  local p = io.popen(cmd)
  local out = p:read("a")
  p:close()
  return out
end

-- The command's stderr and exit status.
local function spline_cmd(argv)
  local out = sh(("LUA_PATH=%s LUA_CPATH=%s lua5.4 bin/spline %s 2>&1 >/dev/null; "
                  .. "echo \"rc=$?\""):format(quote(package.path),
                                              quote(package.cpath), argv))
  return out:gsub("rc=%d+\n$", ""), tonumber(out:match("rc=(%d+)\n$"))
end

local function ok(argv)
  local err, rc = spline_cmd(argv)
  assert(rc == 0, ("spline %s: exit %s: %s"):format(argv, rc, err))
end

local function fails(argv, status, part)
  local err, rc = spline_cmd(argv)
  assert.are.equal(status, rc)
  assert(err:find(part, 1, true), ("%q lacks %q"):format(err, part))
end

local read = require("spline.cli.data").read_text

-- The curves of convert's JSON: { { closed, segments = { {B0..B3} } } }.
local function curves_of(path)
  local text = read(path)
  local out = {}
  for closed, body in text:gmatch('{"closed": (%a+), "segments": %[(.-)%]}') do
    local segs = {}
    for seg in body:gmatch("%[(%[.-%])%]") do
      local B = {}
      for p in seg:gmatch("%[([^%]]*)%]") do
        local v = {}
        for x in p:gmatch("[^,%s]+") do v[#v + 1] = tonumber(x) end
        B[#B + 1] = v
      end
      segs[#segs + 1] = B
    end
    out[#out + 1] = { closed = closed == "true", segments = segs }
  end
  return out
end

-- The river and the pond of tests/data/level.*: each object's points
-- plus its position; the pond turned 90 degrees clockwise (y down) about
-- its position and closed.
local RIVER = { { 32, 96 }, { 96, 80 }, { 160, 128 }, { 240, 104.5 } }
local POND = { { 300, 200 }, { 300, 240 }, { 270, 240 }, { 270, 200 }, { 300, 200 } }

local function same_curve(path, s)
  local c = curves_of(path)
  assert.are.equal(1, #c)
  local want = s:bezier()
  assert.are.equal(#want, #c[1].segments)
  for k = 1, #want do
    for i = 1, 4 do near(c[1].segments[k][i], want[k][i], 1e-15) end
  end
end

describe("Tiled maps as data", function()
  it("take a polyline object, its position added, from JSON and Lua exports", function()
    for _, map in ipairs { "tests/data/level.tmj", "tests/data/level.lua" } do
      ok(("convert %s %s/river.json --object river"):format(map, OUT))
      same_curve(OUT .. "/river.json", spline.fit(RIVER))
      ok(("convert %s %s/river3.json --object 3 --tangents pchip"):format(map, OUT))
      same_curve(OUT .. "/river3.json", spline.fit(RIVER, { tangents = "pchip" }))
    end
  end)

  it("take a polygon inside a group layer, rotated and closed", function()
    for _, map in ipairs { "tests/data/level.tmj", "tests/data/level.lua" } do
      ok(("convert %s %s/pond.json --object pond --ends periodic"):format(map, OUT))
      same_curve(OUT .. "/pond.json", spline.fit(POND, { ends = "periodic" }))
    end
    ok(("plot tests/data/level.lua --object 7 -o %s/pond.svg"):format(OUT))
  end)

  it("name the objects when the choice is unclear, and bad maps' places", function()
    fails("convert tests/data/level.tmj x.json", 1, "tests/data/level.tmj:1:1: "
          .. "choose an object (--object NAME or ID): polyline 'river' (id 3), "
          .. "polygon 'pond' (id 7)")
    fails("metrics tests/data/level.lua --object lake", 1,
          "no polyline or polygon object 'lake'")
    fails("metrics tests/data/loop.csv --object river", 2,
          "--object applies to Tiled maps; tests/data/loop.csv is not one")
    fails("metrics tests/data/level.tmj --object river --cols 1", 2,
          "--cols does not apply to a Tiled map")
    local f = assert(io.open(OUT .. "/broken.tmj", "w"))
    f:write('{ "layers": [\n  { "type": "objectgroup" "objects": [] } ] }\n')
    f:close()
    fails("metrics " .. OUT .. "/broken.tmj", 1, OUT .. "/broken.tmj:2:27: expected ',' or '}'")
    f = assert(io.open(OUT .. "/code.lua", "w"))
    f:write("return { layers = os.exit(3) }\n")
    f:close()
    fails("metrics " .. OUT .. "/code.lua", 1, "code.lua:1:19: expected a value, found 'o'")
  end)
end)

describe("spline convert", function()
  it("writes an SVG file's paths as one path tracing the same curves", function()
    ok(("convert tests/data/shapes.svg %s/shapes.svg"):format(OUT))
    local text = read(OUT .. "/shapes.svg")
    assert.is_truthy(text:find('viewBox="0 0 240 160"', 1, true))
    local d = text:match('<path d="([^"]*)"')
    local want = {}
    for dd in read("tests/data/shapes.svg"):gmatch('%sd="([^"]*)"') do
      for _, s in ipairs(spline.svg_path(dd)) do want[#want + 1] = s end
    end
    for dd in read("tests/data/shapes.svg"):gmatch("%sd='([^']*)'") do
      for _, s in ipairs(spline.svg_path(dd)) do want[#want + 1] = s end
    end
    local got = spline.svg_path(d)
    assert.are.equal(3, #want)
    assert.are.equal(#want, #got)
    for i = 1, #want do assert.are.same(want[i]:bezier(), got[i]:bezier()) end
  end)

  it("is drawn by rsvg-convert on the same pixels as the original", function()
    if not os.execute("command -v rsvg-convert >/dev/null 2>&1 && "
                      .. "command -v node >/dev/null 2>&1") then
      pending("needs rsvg-convert and node")
      return
    end
    ok(("convert tests/data/shapes.svg %s/shapes.svg"):format(OUT))
    local function render(svg, png)
      assert(os.execute(("rsvg-convert -w 960 -o %s %s"):format(png, svg)))
    end
    local function compare(a, b)
      local c = {}
      for v in sh(("node tests/png_diff.js %s %s"):format(a, b)):gmatch("%d+") do
        c[#c + 1] = tonumber(v)
      end
      return c
    end
    render("tests/data/shapes.svg", OUT .. "/original.png")
    render(OUT .. "/shapes.svg", OUT .. "/converted.png")
    local c = compare(OUT .. "/original.png", OUT .. "/converted.png")
    assert.is_true(c[1] > 5000)                       -- the lines are there
    assert.is_true(math.abs(c[1] - c[2]) <= 0.002 * c[1])
    assert.is_true(c[3] <= 0.001 * c[1], ("%d pixels differ"):format(c[3]))
    -- and the check sees a wrong curve: one arc's large-arc flag flipped
    local wrong = read("tests/data/shapes.svg"):gsub("a 30 20 30 1 1", "a 30 20 30 0 1")
    local f = assert(io.open(OUT .. "/wrong.svg", "w"))
    f:write(wrong)
    f:close()
    render(OUT .. "/wrong.svg", OUT .. "/wrong.png")
    assert.is_true(compare(OUT .. "/original.png", OUT .. "/wrong.png")[3] > 100)
  end)

  it("reads and writes Godot resources", function()
    ok(("convert tests/data/godot_curve2d.tres %s/godot.json"):format(OUT))
    ok(("convert tests/data/loop.csv %s/loop.tres --tangents catmullrom"):format(OUT))
    ok(("convert %s/loop.tres %s/loop.json"):format(OUT, OUT))
    local c = curves_of(OUT .. "/loop.json")
    local s = spline.from_bezier(c[1].segments)
    local text = read("tests/data/loop.csv")
    local pts = {}
    for line in text:gmatch("[^\n]+") do
      local x, y = line:match("^%s*([-%d.eE+]+)%s*,%s*([-%d.eE+]+)")
      if x then pts[#pts + 1] = { tonumber(x), tonumber(y) } end
    end
    local want = spline.fit(pts, { tangents = "catmullrom" }):bezier()
    local got = s:bezier()
    for k = 1, #want do
      for i = 1, 4 do near(got[k][i], want[k][i], 1e-13) end
    end
    assert.is_truthy(read(OUT .. "/loop.tres"):find('[gd_resource type="Curve2D" format=3]', 1, true))
  end)

  it("refuses what it cannot convert", function()
    fails("convert tests/data/loop.csv out.png", 2,
          "convert: OUT must end in .svg, .json or .tres, got 'out.png'")
    fails("convert tests/data/loop.csv", 2, "missing OUT")
    fails("convert tests/data/shapes.svg x.svg --tangents pchip", 2,
          "--tangents: the fit options apply when IN is points; "
          .. "tests/data/shapes.svg is an SVG file")
    fails("convert tests/data/shapes.svg x.tres", 1,
          "a Godot resource holds one curve; IN has 3")
    local f = assert(io.open(OUT .. "/bad.svg", "w"))
    f:write('<svg xmlns="http://www.w3.org/2000/svg">\n  <path d="M 0 0 L 1 x"/>\n</svg>\n')
    f:close()
    fails("convert " .. OUT .. "/bad.svg x.svg", 1,
          OUT .. "/bad.svg:2:22: path data: offset 10: a number expected, found 'x'")
    fails(("convert tests/data/helix.tsv %s/helix.svg"):format(OUT), 1,
          "an SVG path is 2-D; the curve has dimension 3")
  end)
end)
