-- The `spline` command (bin/spline, lua/spline/cli/), run as a user runs
-- it: `lua5.4 bin/spline ...` on the data files in tests/data/, outputs
-- under build/cli/. Checks that its metrics and samples are the module's
-- values, that its sheets have one panel per variant with the right
-- titles, that PNG renders (and that without rsvg-convert it says how to
-- get it), and that bad data and bad options give the documented
-- messages and exit statuses.
local spline = require "spline"
local graph = require "spline.draw.graph"
local support = require "support"
local near = support.near

if _VERSION ~= "Lua 5.4" or jit then  -- make test-compat
  describe("the spline command", function()
    pending("is a Lua 5.4 script: its specs run under Lua 5.4")
  end)
  return
end

local OUT = "build/cli"
os.execute("mkdir -p " .. OUT .. "/empty")

local LUA = "lua5.4"
do  -- the interpreter by its full path, for runs with an empty PATH
  local p = io.popen("command -v lua5.4")
  LUA = p:read("l") or LUA
  p:close()
end

local function quote(s) return "'" .. s:gsub("'", "'\\''") .. "'" end

-- Run the command; returns stdout, stderr, exit status. env: a prefix
-- such as "PATH=x".
local function run(argv, env, input)
  local err = OUT .. "/stderr"
  local cmd = ("%s LUA_PATH=%s LUA_CPATH=%s %s bin/spline %s 2>%s%s; echo \"rc=$?\"")
              :format(env or "", quote(package.path), quote(package.cpath), LUA,
                      argv, err, input and " <" .. input or "")
  local p = io.popen(cmd)
  local out = p:read("a")
  p:close()
  local rc = tonumber(out:match("rc=(%d+)\n$"))
  out = out:gsub("rc=%d+\n$", "")
  local f = io.open(err)
  local e = f:read("a")
  f:close()
  return out, e, rc
end

local function read(path)
  local f = assert(io.open(path, "rb"))
  local s = f:read("a")
  f:close()
  return s
end

-- A small JSON reader for the command's output (numbers, strings,
-- arrays, objects, null).
local function json(text)
  local pos = 1
  local value
  local function ws() pos = text:find("[^%s]", pos) or #text + 1 end
  function value()
    ws()
    local c = text:sub(pos, pos)
    if c == "[" or c == "{" then
      local out, close = {}, c == "[" and "]" or "}"
      pos = pos + 1
      ws()
      if text:sub(pos, pos) == close then pos = pos + 1 return out end
      while true do
        if close == "}" then
          local k = value()
          ws()
          assert(text:sub(pos, pos) == ":")
          pos = pos + 1
          out[k] = value()
        else
          out[#out + 1] = value()
        end
        ws()
        local ch = text:sub(pos, pos)
        pos = pos + 1
        if ch == close then return out end
        assert(ch == ",", "bad JSON at " .. pos)
      end
    elseif c == '"' then
      local s, e = text:find('^"[^"]*"', pos)
      pos = e + 1
      return text:sub(s + 1, e - 1)
    elseif text:find("^null", pos) then
      pos = pos + 4
      return nil
    end
    local s, e = text:find("^[-+%d.eE]+", pos)
    pos = e + 1
    return tonumber(text:sub(s, e))
  end
  return value()
end

-- The rows of a CSV text (no quoting needed here) as arrays of fields.
local function csv(text)
  local rows = {}
  for line in text:gmatch("[^\n]+") do
    local r = {}
    for f in (line .. ","):gmatch("([^,]*),") do r[#r + 1] = f end
    rows[#rows + 1] = r
  end
  return rows
end

-- The points of tests/data/points.csv, as the module takes them.
local POINTS = { { 0, 0 }, { 1, 1.2 }, { 1.3, 1.25 }, { 5, 0.2 }, { 5.5, 1.4 }, { 6, 3 } }

-- The largest turn, by the documented definition, from s:eval one t at a
-- time (the command evaluates in a batch).
local function max_turn(s)
  local T, ts = s:knots(), {}
  for k = 1, #T - 1 do
    for j = 0, 15 do ts[#ts + 1] = T[k] + (T[k + 1] - T[k]) * (j / 16) end
  end
  ts[#ts + 1] = T[#T]
  local chords = {}
  for i = 2, #ts do
    local ax, ay = s:eval(ts[i - 1])
    local bx, by = s:eval(ts[i])
    chords[#chords + 1] = { bx - ax, by - ay }
  end
  if s:closed() then chords[#chords + 1] = chords[1] end  -- the joint
  local best = 0
  for i = 2, #chords do
    local a, c = chords[i - 1], chords[i]
    local cross, dot = a[1] * c[2] - a[2] * c[1], a[1] * c[1] + a[2] * c[2]
    best = math.max(best, math.deg(math.atan(math.abs(cross), dot)))
  end
  return best
end

-- How far s leaves the box of its points, as a fraction of its diagonal.
local function overshoot(s)
  local pts, d = s:points(), s:dim()
  local lo, hi = s:bounds()
  local plo, phi = {}, {}
  for j = 1, d do
    plo[j], phi[j] = math.huge, -math.huge
    for _, p in ipairs(pts) do
      plo[j], phi[j] = math.min(plo[j], p[j]), math.max(phi[j], p[j])
    end
  end
  local out, diag = 0, 0
  for j = 1, d do
    out = math.max(out, plo[j] - lo[j], hi[j] - phi[j])
    diag = diag + (phi[j] - plo[j]) ^ 2
  end
  return out / math.sqrt(diag)
end

describe("spline metrics", function()
  it("prints the module's values, to the last bit", function()
    for _, opts in ipairs {
      { argv = "", fit = {} },
      { argv = "--param centripetal --ends notaknot", fit = { param = "centripetal", ends = "notaknot" } },
      { argv = "--tangents kb --tension 0.5 --continuity -0.3",
        fit = { tangents = "kb", tension = 0.5, continuity = -0.3 } },
      { argv = "--ends natural,clamped:1:0",
        fit = { ends = { "natural", { tangent = { 1, 0 } } } } },
      { argv = "--ends bessel --param 0.25", fit = { ends = "bessel", param = 0.25 } },
      { argv = "--ends periodic", fit = { ends = "periodic" }, file = "loop.csv",
        points = { { 0, 0 }, { 4, -1 }, { 5, 0 }, { 4, 1 }, { 0, 0 } } },  -- tip at the joint
    } do
      local out, err, rc = run("metrics tests/data/" .. (opts.file or "points.csv")
                               .. " --json " .. opts.argv)
      assert.are.equal("", err)
      assert.are.equal(0, rc)
      local m = json(out)
      local s = spline.fit(opts.points or POINTS, opts.fit)
      local k, t = s:max_curvature()
      assert.are.equal(s:length(), m.length)
      assert.are.equal(s:energy(), m.energy)
      assert.are.equal(k, m.max_curvature)
      assert.are.equal(t, m.max_curvature_t)
      near(m.overshoot, overshoot(s), 1e-15)
      near(m.max_turn_deg, max_turn(s), 1e-9)
    end
  end)

  it("prints the same as text, CSV, JSON and from standard input", function()
    local text = run("metrics tests/data/points.csv")
    local js = json(run("metrics tests/data/points.json --json"))
    local piped = run("metrics -", nil, "tests/data/points.csv")
    assert.are.equal(text, piped)
    local lines = 0
    for name, v in text:gmatch("\n(%S+)%s+(%S+)") do
      assert.are.equal(js[name], tonumber(v))
      lines = lines + 1
    end
    assert.are.equal(6, lines)
  end)

  it("measures y(x) data as its graph", function()
    local out = run("metrics tests/data/yx.txt --knots-col time --json")
    local m = json(out)
    local s = spline.fit({ 0, 0.2, 1.0, 1.1, 0.4, 0.5, 2.0, 2.1 },
                         { knots = { 0, 1, 1.5, 3, 4, 6, 7, 9 } })
    assert.are.equal(s:energy(), m.energy)
    assert.are.equal(select(1, s:max_curvature()), m.max_curvature)
    -- the graph's length by Gauss-Legendre of sqrt(1 + y'^2), per segment
    local T, L = s:knots(), 0
    local x, w = { -0.9061798459386640, -0.5384693101056831, 0, 0.5384693101056831,
                   0.9061798459386640 },
                 { 0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                   0.4786286704993665, 0.2369268850561891 }
    for k = 1, #T - 1 do
      local a, b = T[k], T[k + 1]
      for q = 1, 64 do
        local lo, hi = a + (b - a) * (q - 1) / 64, a + (b - a) * q / 64
        for i = 1, 5 do
          local dy = s:deriv(0.5 * (lo + hi) + 0.5 * (hi - lo) * x[i])
          L = L + 0.5 * (hi - lo) * w[i] * math.sqrt(1 + dy * dy)
        end
      end
    end
    near(m.length, L, 1e-12)
    assert.are.equal(graph.of(s):length(), m.length)
  end)
end)

describe("spline sample", function()
  it("writes s:eval and s:deriv at evenly spaced t", function()
    local _, err, rc = run("sample tests/data/points.csv --param centripetal -m 41 "
                           .. "--deriv 1,2 -o " .. OUT .. "/samples.csv")
    assert.are.equal(0, rc)
    assert.are.equal("", err)
    local rows = csv(read(OUT .. "/samples.csv"))
    assert.are.same({ "t", "x", "y", "d1_x", "d1_y", "d2_x", "d2_y" }, rows[1])
    assert.are.equal(42, #rows)
    local s = spline.fit(POINTS, { param = "centripetal" })
    local t0, t1 = s:domain()
    for i = 2, #rows do
      local r = {}
      for j, f in ipairs(rows[i]) do r[j] = tonumber(f) end
      near(r[1], t0 + (t1 - t0) * (i - 2) / 40, 1e-15)
      local x, y = s:eval(r[1])
      assert.are.equal(x, r[2])
      assert.are.equal(y, r[3])
      local dx, dy = s:deriv(r[1], 1)
      assert.are.equal(dx, r[4])
      assert.are.equal(dy, r[5])
      local ddx, ddy = s:deriv(r[1], 2)
      assert.are.equal(ddx, r[6])
      assert.are.equal(ddy, r[7])
    end
    assert.are.equal(t1, tonumber(rows[42][1]))
  end)

  it("spaces samples evenly in arc length with --by length", function()
    local out = run("sample tests/data/points.csv -m 11 --by length --json")
    local rows = json(out)
    local s = spline.fit(POINTS)
    assert.are.equal(11, #rows)
    for i = 2, #rows do
      near(s:length(rows[i - 1].t, rows[i].t), s:length() / 10, 1e-10)
      local x, y = s:eval(rows[i].t)
      assert.are.equal(x, rows[i].x)
      assert.are.equal(y, rows[i].y)
    end
  end)
end)

-- The panels of an SVG sheet: { titles } in order.
local function panels(svgtext)
  local list = {}
  for body in svgtext:gmatch('<g class="panel"[^>]*>(.-)</g>') do
    local lines = {}
    for line in body:gmatch("<text[^>]*>([^<]*)</text>") do lines[#lines + 1] = line end
    list[#list + 1] = lines
  end
  return list
end

describe("spline compare", function()
  local sheet = OUT .. "/compare.svg"

  it("draws one panel per variant, titled with its options and metrics",
     function()
    local out, err, rc = run("compare tests/data/points.csv --vary "
                             .. "param=uniform,chord,centripetal --vary tangents=c2,pchip "
                             .. "--csv " .. OUT .. "/table.csv -o " .. sheet)
    assert.are.equal(0, rc)
    assert.are.equal("spline: wrote " .. sheet .. "\n", err)
    local p = panels(read(sheet))
    assert.are.equal(6, #p)
    local names = { "param=uniform tangents=c2", "param=uniform tangents=pchip",
                    "param=chord tangents=c2", "param=chord tangents=pchip",
                    "param=centripetal tangents=c2", "param=centripetal tangents=pchip" }
    local rows = csv(read(OUT .. "/table.csv"))
    assert.are.same({ "variant", "length", "energy", "max_curvature",
                      "max_curvature_t", "overshoot", "max_turn_deg" }, rows[1])
    for i, name in ipairs(names) do
      assert.are.equal(name, p[i][1])
      assert.are.equal(name, rows[i + 1][1])
      local param, rule = name:match("param=(%S+) tangents=(%S+)")
      local s = spline.fit(POINTS, { param = param, tangents = rule })
      assert.are.equal(s:energy(), tonumber(rows[i + 1][3]))
      assert.is_truthy(p[i][2]:find(("E %.4g,"):format(s:energy()), 1, true))
      -- the text table on stdout says the same
      local line = out:match("\n" .. name:gsub("%p", "%%%0") .. "%s+([^\n]+)")
      assert.are.equal(s:length(), tonumber(line:match("^(%S+)")))
    end
  end)

  it("orders the panels and the table with --sort", function()
    local out = run("compare tests/data/points.csv --vary param=uniform,chord,centripetal "
                    .. "--sort energy --json -o " .. sheet)
    local rows = json(out)
    local p = panels(read(sheet))
    assert.are.equal(3, #rows)
    for i = 2, 3 do assert.is_true(rows[i - 1].energy <= rows[i].energy) end
    for i = 1, 3 do assert.are.equal(rows[i].variant, p[i][1]) end
  end)

  it("draws 3-D data as three projections and 1-D data as graphs", function()
    run("compare tests/data/helix.tsv --vary tangents=c2,catmullrom -o " .. sheet)
    local p = panels(read(sheet))
    assert.are.equal(2, #p)
    for i = 1, 2 do
      local seen = table.concat(p[i], " ")
      for _, proj in ipairs { "xy", "xz", "yz" } do
        assert.is_truthy(seen:find(proj, 1, true))
      end
    end
    local _, _, rc = run("compare tests/data/yx.txt --knots-col time --vary "
                         .. "tangents=c2,pchip,akima -o " .. sheet)
    assert.are.equal(0, rc)
    assert.are.equal(3, #panels(read(sheet)))
  end)

  it("renders PNG, and says how to get it without rsvg-convert", function()
    local png = OUT .. "/sheet.png"
    os.remove(png)
    local _, _, rc = run("compare tests/data/points.csv --vary ends=natural,notaknot -o " .. png)
    assert.are.equal(0, rc)
    assert.are.equal("\137PNG", read(png):sub(1, 4))
    local _, err, rc2 = run("plot tests/data/points.csv -o " .. OUT .. "/none.png",
                            "PATH=" .. OUT .. "/empty")
    assert.are.equal(1, rc2)
    assert.is_truthy(err:find("PNG output needs rsvg-convert", 1, true))
    assert.is_truthy(err:find("apt-get install librsvg2-bin", 1, true))
  end)
end)

describe("spline plot", function()
  it("writes DATA.svg beside the data by default", function()
    local data = OUT .. "/mine.csv"
    local f = io.open(data, "w")
    f:write(read("tests/data/points.csv"))
    f:close()
    os.remove(data .. ".svg")
    local _, err, rc = run("plot " .. data .. " --tangents pchip")
    assert.are.equal(0, rc)
    assert.are.equal("spline: wrote " .. data .. ".svg\n", err)
    local p = panels(read(data .. ".svg"))
    assert.are.equal(1, #p)
    assert.are.equal("tangents=pchip", p[1][1])
  end)

  it("runs from the checkout through its own #! line", function()
    local p = io.popen("LUA_PATH= LUA_CPATH= ./bin/spline plot tests/data/points.csv -o - 2>&1")
    local out = p:read("a")
    p:close()
    assert.is_truthy(out:find("</svg>", 1, true))
  end)

  it("redraws when the data changes, with --watch", function()
    local data, pic = OUT .. "/watched.csv", OUT .. "/watched.svg"
    local f = io.open(data, "w")
    f:write("0 0\n1 1\n2 0\n")
    f:close()
    os.remove(pic)
    local p = io.popen(("LUA_PATH=%s LUA_CPATH=%s %s bin/spline plot %s --watch -o %s "
                        .. ">/dev/null 2>&1 & echo $!")
                       :format(quote(package.path), quote(package.cpath), LUA, data, pic))
    local pid = p:read("l")
    p:close()
    local function wait_for(cond)
      for _ = 1, 100 do
        if cond() then return true end
        os.execute("sleep 0.1")
      end
      return false
    end
    local function picture()
      local g = io.open(pic)
      if not g then return nil end
      local s = g:read("a")
      g:close()
      return s:find("</svg>") and s or nil
    end
    assert.is_true(wait_for(picture))
    local first = picture()
    os.execute("sleep 1")  -- a new modification time, even at 1 s resolution
    f = io.open(data, "w")
    f:write("0 0\n1 3\n2 0\n3 1\n")
    f:close()
    local changed = wait_for(function() local s = picture() return s and s ~= first end)
    os.execute("kill " .. pid)
    assert.is_true(changed)
    assert.are.equal(1, #panels(picture()))
  end)
end)

describe("spline run", function()
  it("draws and measures an experiment's scripted variants", function()
    local out, _, rc = run("run tests/data/experiment.lua --json -o " .. OUT .. "/exp.svg")
    assert.are.equal(0, rc)
    local rows = json(out)
    local e = dofile("tests/data/experiment.lua")
    assert.are.equal(#e.variants, #rows)
    local p = panels(read(OUT .. "/exp.svg"))
    for i, v in ipairs(e.variants) do
      local opts = {}
      for k, x in pairs(v) do if k ~= "name" then opts[k] = x end end
      local s = spline.fit(POINTS, opts)
      assert.are.equal(v.name, rows[i].variant)
      assert.are.equal(v.name, p[i][1])
      assert.are.equal(s:energy(), rows[i].energy)
      assert.are.equal(s:length(), rows[i].length)
    end
  end)

  it("names the variant and the file when the experiment is wrong", function()
    local _, err, rc = run("run tests/data/bad_experiment.lua -o " .. OUT .. "/x.svg")
    assert.are.equal(2, rc)
    assert.are.equal("spline: tests/data/bad_experiment.lua: variant 'typo': "
                     .. "opts.tangents: unknown tangent rule 'pchp'\n", err)
    _, err, rc = run("run tests/data/broken_experiment.lua")
    assert.are.equal(1, rc)
    assert.are.equal("spline: tests/data/broken_experiment.lua:3: unexpected "
                     .. "symbol near ','\n", err)
    _, err, rc = run("run tests/data/raising_experiment.lua")
    assert.are.equal(1, rc)
    assert.are.equal("spline: tests/data/raising_experiment.lua: variant 'raises': "
                     .. "tests/data/raising_experiment.lua:4: no lengths today\n", err)
  end)
end)

describe("bad data", function()
  it("is reported as FILE:LINE:COLUMN: message, exit status 1", function()
    for _, case in ipairs {
      { "bad_number.csv", "bad_number.csv:4:3: 'abc' is not a number" },
      { "ragged.csv", "ragged.csv:3:5: this row has 3 fields, the first has 2" },
      { "one_point.txt", "one_point.txt:3:1: only 1 point; a spline needs at least 2 points" },
      { "duplicate.txt", "duplicate.txt:3:1: segment 2 has zero length: points 2 and 3 coincide" },
      { "bad.json", "bad.json:3:6: expected a number, got '\"a\"'" },
      { "ragged.json", "ragged.json:3:2: point 3 has 1 coordinate, the first has 2" },
      { "overflow.csv", "overflow.csv:1:1: '1e400' is out of range (not a finite number)" },
      { "knots_down.csv --knots-col t",
        "knots_down.csv:4:1: the knots must increase: 1 is not above 2 (line 3)" },
      { "points.csv --cols x,z",
        "points.csv:2:1: no column named 'z' (did you mean 'x'?) (columns: x, y)" },
      { "missing.csv", "missing.csv: No such file or directory" },
    } do
      local out, err, rc = run("metrics tests/data/" .. case[1])
      assert.are.equal("", out)
      assert.are.equal("spline: tests/data/" .. case[2] .. "\n", err)
      assert.are.equal(1, rc)
    end
    local _, err, rc = run("plot tests/data/four.txt -o " .. OUT .. "/four.svg")
    assert.are.equal("spline: tests/data/four.txt:3:7: 4 columns of points; a "
                     .. "picture shows 1, 2 or 3 (choose them with --cols)\n", err)
    assert.are.equal(1, rc)
    assert.are.equal(0, select(3, run("metrics tests/data/four.txt")))
  end)
end)

describe("spline plot smoothing", function()
  -- The data's markers (circles) and the report's lines of the one panel.
  local function smoothed(argv)
    local path = OUT .. "/smoothed.svg"
    os.remove(path)
    local _, err, rc = run(argv .. " -o " .. path)
    assert.are.equal(0, rc, err)
    local text = read(path)
    local _, circles = text:gsub("<circle ", "")
    return panels(text)[1], circles
  end

  it("smooths tied data by GCV, and draws data, curve and report",
     function()
    local p, circles = smoothed("plot tests/data/mcycle.csv --knots-col "
                                .. "times --smooth")
    local x, y = {}, {}
    for line in io.lines("tests/data/mcycle.csv") do
      local a, b = line:match("^([%d.]+),([-%d.]+)$")
      if a then x[#x + 1], y[#y + 1] = tonumber(a), tonumber(b) end
    end
    local r = spline.smooth(y, { knots = x }):smoothing()
    assert.are.equal(133, circles)  -- every reading, repeated times too
    assert.are.equal(("smoothed: lambda %.4g (by GCV), dof %.4g")
                     :format(r.lambda, r.dof), p[1])
    assert.are.equal(("GCV %.4g, CV %.4g, residual %.4g; 133 points at 94 "
                      .. "knots"):format(r.gcv, r.cv, r.residual), p[2])
  end)

  it("takes --cv, --dof and --lambda", function()
    local p = smoothed("plot tests/data/cars.csv --knots-col speed --cv")
    assert.is_truthy(p[1]:find("(by CV)", 1, true))
    assert.is_truthy(p[2]:find("50 points at 19 knots", 1, true))
    p = smoothed("plot tests/data/cars.csv --knots-col speed --dof 5")
    assert.are.equal(" (for the dof), dof 5", p[1]:sub(-21))
    p = smoothed("plot tests/data/cars.csv --knots-col speed --lambda 40")
    assert.is_truthy(p[1]:find("^smoothed: lambda 40 %(given%)"))
    local _, circles = smoothed("plot tests/data/points.csv --smooth")
    assert.is_true(circles > 0)  -- 2-D points: smoothed as a curve
  end)

  it("refuses repeated knots to a fit, saying that --smooth takes them",
     function()
    local _, err, rc = run("plot tests/data/cars.csv --knots-col speed -o "
                           .. OUT .. "/no.svg")
    assert.are.equal(1, rc)
    assert.are.equal("spline: tests/data/cars.csv:7:1: the knots must "
                     .. "increase: 4 is not above 4 (line 6); --smooth takes "
                     .. "repeated knots\n", err)
  end)

  it("names bad smoothing flags, exit status 2", function()
    for _, case in ipairs {
      { "--cv --dof 3", "--dof and --cv exclude each other: give one, or "
                        .. "--smooth for GCV" },
      { "--lambda 1 --dof 3", "--lambda and --dof exclude each other" },
      { "--lambda x", "--lambda: expected a finite number, got 'x'" },
      { "--dof inf", "--dof: expected a finite number, got 'inf'" },
      { "--dof 1", "opts.dof must be above 2 and at most 19, the distinct "
                   .. "knots of nonzero weight (got 1)" },
      { "--lambda -1", "opts.lambda must be a finite number >= 0 (got -1)" },
      { "--smooth --tangents pchip", "--tangents does not go with "
                                     .. "smoothing, which makes the c2 spline" },
    } do
      local out, err, rc = run("plot tests/data/cars.csv --knots-col speed "
                               .. case[1] .. " -o " .. OUT .. "/no.svg")
      assert.are.equal("", out)
      assert.are.equal(2, rc)
      assert.is_truthy(err:find(case[2], 1, true),
                       ("%q lacks %q"):format(err, case[2]))
    end
  end)
end)

describe("bad options", function()
  it("are named, with the closest flag or value, exit status 2", function()
    for _, case in ipairs {
      { "plot tests/data/points.csv --tangent pchip",
        "unknown option '--tangent' (did you mean '--tangents'?) (spline plot --help)" },
      { "plot tests/data/points.csv --tangents pchp",
        "--tangents: unknown tangent rule 'pchp' (did you mean 'pchip'?) (c2, "
        .. "catmullrom, cardinal, kb, akima, makima, pchip, finitediff)" },
      { "plot tests/data/points.csv --param cord",
        "--param: unknown parameterisation 'cord' (did you mean 'chord'?)" },
      { "plot tests/data/points.csv --ends clamped:1",
        "--ends: 'clamped:1' has 1 number; clamped takes 2 for 2-D data" },
      { "plot tests/data/points.csv --ends natural,periodic",
        "--ends: periodic closes the curve: give it for both ends at once" },
      { "plot tests/data/points.csv --tangents pchip --ends notaknot",
        "--ends: the pchip rule makes its own end tangents" },
      { "plot tests/data/points.csv --extrapolate wrap",
        "--extrapolate: unknown extrapolation 'wrap' (cubic, linear, clamp, nan, error)" },
      { "plot tests/data/points.csv --tension x", "--tension: tension must be a finite number, got 'x'" },
      { "plot tests/data/points.csv -o pic.jpg",
        "-o: the picture's name must end in .svg or .png, got 'pic.jpg'" },
      { "plot tests/data/points.csv --vary param=chord",
        "--vary is not an option of 'spline plot'" },
      { "compare tests/data/points.csv --vary tangent=c2",
        "--vary: 'tangent' is not a fit option (did you mean 'tangents'?)" },
      { "compare tests/data/points.csv --param chord --vary param=uniform",
        "--param is both fixed and varied" },
      { "compare tests/data/points.csv", "compare needs at least one --vary" },
      { "compare tests/data/points.csv --vary param=chord --sort energi",
        "--sort: unknown metric 'energi' (did you mean 'energy'?)" },
      { "sample tests/data/points.csv -m 1", "--samples: expected a whole number >= 2, got '1'" },
      { "sample tests/data/points.csv --deriv 4", "--deriv: orders are 1, 2 or 3, got '4'" },
      { "plto tests/data/points.csv", "unknown command 'plto' (did you mean 'plot'?)" },
      { "plot", "missing DATA (spline plot --help)" },
      { "plot a.csv b.csv", "unexpected argument 'b.csv' after a.csv" },
      { "plot tests/data/points.csv --param", "--param needs a value: --param NAME|ALPHA" },
    } do
      local out, err, rc = run(case[1])
      assert.are.equal("", out)
      assert.are.equal(2, rc)
      assert.is_truthy(err:find("spline: " .. case[2], 1, true),
                       ("%q lacks %q"):format(err, case[2]))
      assert.is_falsy(err:find("traceback", 1, true))
    end
  end)

  it("take their names and values from the module", function()
    local core = require "spline.core"
    local text = run("plot --help")
    for name in pairs(core.rules) do
      if name ~= "given" then assert.is_truthy(text:find(name, 1, true)) end
    end
    for name in pairs(core.ends) do assert.is_truthy(text:find(name, 1, true)) end
    for _, name in ipairs(core.extrapolations) do assert.is_truthy(text:find(name, 1, true)) end
    for name in pairs(spline.ends) do assert.is_truthy(text:find(name, 1, true)) end
  end)
end)

describe("help and errors", function()
  local args = require "spline.cli.args"
  local docs = read("docs/cli.md")

  it("describes every option of every command, with an example", function()
    local all = run("--help")
    for _, c in ipairs(args.COMMANDS) do
      assert.is_truthy(all:find(c.usage, 1, true))
      assert.is_truthy(docs:find(c.usage, 1, true), c.usage .. " is not in docs/cli.md")
      local text, _, rc = run(c.name .. " --help")
      assert.are.equal(0, rc)
      for _, key in ipairs(c.options) do
        local o = args.OPTIONS[key]
        assert.is_truthy(text:find("--" .. key, 1, true), key)
        assert.is_truthy(text:find("e.g. " .. o.examples[1], 1, true), key)
        assert.is_truthy(all:find("--" .. key, 1, true), key)
        assert.is_truthy(docs:find("--" .. key, 1, true), "--" .. key .. " is not in docs/cli.md")
      end
    end
  end)

  it("reports an internal error as such, exit status 3", function()
    local main = require "spline.cli.main"
    local commands = require "spline.cli.commands"
    local plot, stderr = commands.plot, io.stderr
    local said = {}
    commands.plot = function() local t = nil; return t.field end
    io.stderr = { write = function(_, ...) for _, s in ipairs { ... } do said[#said + 1] = s end end }
    local ok, rc = pcall(main.main, { "plot", "tests/data/points.csv" })
    commands.plot, io.stderr = plot, stderr
    assert.is_true(ok)
    assert.are.equal(3, rc)
    local text = table.concat(said)
    assert.is_truthy(text:find("^spline: internal error: "))
    assert.is_truthy(text:find("attempt to index", 1, true))
  end)
end)
