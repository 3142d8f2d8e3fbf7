-- bench.lua: the Lua module against a plain-Lua spline (bench/pure.lua) on
-- the same data in one process; ns per point, best of 3. Run by
-- `make bench-lua`. Not a test: the speedups are what to read.
package.path = "./lua/?.lua;./lua/?/init.lua;./bench/?.lua;" .. package.path
package.cpath = "./build/?.so;./build/benchlua/?.so;" .. package.cpath
local spline, pure = require "spline", require "pure"
local common = require "common"

local N = 1000000
local RUNS = 3

local function best(f) return common.best(N, RUNS, f) end

local function report(name, ours, theirs)
  if theirs then
    print(("bench-lua: %s ours_ns=%.1f pure_ns=%.1f speedup=%.1f"):format(
      name, ours, theirs, theirs / ours))
  else
    print(("bench-lua: %s ours_ns=%.1f"):format(name, ours))
  end
end

-- the same 3-D curve for both
local pts = {}
for i = 1, N do
  local a = 0.001 * i
  pts[i] = { math.cos(a) * (1 + 0.05 * math.sin(7 * a)), math.sin(a), a }
end

local s, p
report("fit_3d_1e6", best(function() s = spline.fit(pts) end),
       best(function() p = pure.fit(pts) end))

local t0, t1 = s:domain()
local ts = {}
for i = 1, N do ts[i] = t0 + (t1 - t0) * (i - 1) / (N - 1) end

report("eval_scalar_3d", best(function()
  local x, y, z
  for i = 1, N do x, y, z = s:eval(ts[i]) end
end), best(function()
  local x, y, z
  for i = 1, N do x, y, z = p:eval(ts[i]) end
end))

report("eval_table_3d", best(function() local r = s:eval(ts) end),
       best(function()
         local r = {}
         for i = 1, N do r[i] = { p:eval(ts[i]) } end
       end))

local out = {}
for i = 1, N do out[i] = { 0, 0, 0 } end
report("eval_into_3d", best(function() s:eval(ts, out) end), best(function()
  for i = 1, N do
    local o = out[i]
    o[1], o[2], o[3] = p:eval(ts[i])
  end
end))

local tsa = spline.linspace(t0, t1, N)
local buf = spline.array(N, 3)
report("eval_array_3d", best(function() s:eval(tsa, buf) end))
report("sample_array_3d", best(function() s:sample(N, "t", buf) end))

-- y(x): 1-D data, results as numbers
local xs, ys = {}, {}
for i = 1, N do xs[i], ys[i] = i + 0.4 * math.sin(i), { math.sin(0.01 * i) } end
local y1 = spline.fit(ys, { knots = xs })
local p1 = pure.fit(ys)  -- chord lengths of 1-D points: the same knots here
local ts1 = {}
for i = 1, N do ts1[i] = xs[1] + (xs[N] - xs[1]) * (i - 1) / (N - 1) end
report("eval_table_1d", best(function() local r = y1:eval(ts1) end),
       best(function()
         local r = {}
         for i = 1, N do r[i] = p1:eval(ts1[i]) end
       end))
report("eval_array_1d", best(function()
  y1:eval(spline.array(ts1), spline.array(N))
end))

-- Keyframe curves: 1e3 keys, unweighted and weighted, against the Hermite
-- spline with the same times, values and slopes (scalar calls at times
-- sweeping the domain), and a batch of N times into a spline.array.
do
  local list, wlist, t = {}, {}, 0
  math.randomseed(3)
  for i = 1, 1000 do
    t = t + 0.2 + math.random()
    local v = 10 * math.random()
    list[i] = { t, v }
    wlist[i] = { t, v, weight = 0.1 + 0.8 * math.random() }
  end
  local plain, weighted = spline.keys(list), spline.keys(wlist)
  local r = plain:keys()
  local knots, vals, out, inn = {}, {}, {}, {}
  for i, k in ipairs(r) do
    knots[i], vals[i], out[i], inn[i] = k.t, k.v, k.out_slope, k.in_slope
  end
  local h = spline.fit(vals, { knots = knots, tangents = out,
                               tangents_in = inn })
  local k0, k1 = plain:domain()
  local kts = {}
  for i = 1, N do kts[i] = k0 + (k1 - k0) * (i - 1) / (N - 1) end
  local function scalar(c)
    return best(function()
      local x
      for i = 1, N do x = c:eval(kts[i]) end
    end)
  end
  local hs, ps, ws = scalar(h), scalar(plain), scalar(weighted)
  print(("bench-lua: keys_eval_scalar ours_ns=%.1f spline_ns=%.1f "
         .. "ratio=%.2f"):format(ps, hs, ps / hs))
  print(("bench-lua: keys_eval_scalar_weighted ours_ns=%.1f spline_ns=%.1f "
         .. "ratio=%.2f"):format(ws, hs, ws / hs))
  local kta, kout = spline.array(kts), spline.array(N)
  report("keys_eval_array_weighted_1e6_on_1e3",
         best(function() weighted:eval(kta, kout) end))
end

-- The command line: a 12-variant sheet (3 parameterisations by 4 tangent
-- rules) of a 1000-point 2-D data set, the whole `spline compare` in this
-- process (reading, 12 fits, their metrics, the SVG written), wall time,
-- best of 3; the target is one second (ratio < 1). The PNG line adds
-- rsvg-convert's rendering, when it is installed.
local function wall()
  local p = io.popen("date +%s.%N")
  local t = tonumber(p:read("l"))
  p:close()
  return t
end
local data = "build/bench_sheet.csv"
do
  local f = assert(io.open(data, "w"))
  math.randomseed(1)
  f:write("x,y\n")
  for i = 1, 1000 do
    local a = 0.02 * i
    f:write(("%.6f,%.6f\n"):format((3 + a) * math.cos(a) + 0.05 * math.random(),
                                   (3 + a) * math.sin(a) + 0.05 * math.random()))
  end
  f:close()
end
local main = require "spline.cli.main"
local function sheet(out)
  local stdout, stderr = io.stdout, io.stderr
  local sink = { write = function() end }
  local b = math.huge
  for _ = 1, RUNS do
    io.stdout, io.stderr = sink, sink
    local t = wall()
    local rc = main.main({ "compare", data, "--vary", "param=uniform,chord,centripetal",
                           "--vary", "tangents=c2,pchip,catmullrom,akima", "-o", out })
    b = math.min(b, wall() - t)
    io.stdout, io.stderr = stdout, stderr
    assert(rc == 0, "spline compare failed")
  end
  return b * 1e3
end
local svg_ms = sheet("build/bench_sheet.svg")
print(("bench-lua: cli_sheet_12x1000 ours_ms=%.0f ref_ms=1000 ratio=%.2f")
      :format(svg_ms, svg_ms / 1000))
if os.execute("command -v rsvg-convert >/dev/null 2>&1") then
  local png_ms = sheet("build/bench_sheet.png")
  print(("bench-lua: cli_sheet_12x1000_png ours_ms=%.0f ref_ms=1000 ratio=%.2f")
        :format(png_ms, png_ms / 1000))
else
  print("bench-lua: cli_sheet_12x1000_png skipped (rsvg-convert: apt-get install librsvg2-bin)")
end

do
-- The ratio lines, each measured in this one run (`bench: <workload>
-- ours_ns= ref_ns= ratio=`), on the 3-D curve of 1000 points: scalar
-- s:eval(t) against a do-nothing C method that checks its userdata and a
-- number and returns three numbers (bench/floor.c), and s:eval(array, out)
-- per point against the C call spl_eval_many on the same spline and
-- arrays (bench/floor.c: the module's own spl_eval_many, through
-- spline_lua.h's spline_lua_tospline).
local floor = require "floor"
local M = 2000000
local c = spline.fit(common.curve(1000))
local ct0, ct1 = c:domain()
local cts = common.sweep(ct0, ct1, M)
local f = floor.new()
local sink = 0
local ours = common.best(M, 5, function()
  local acc = 0
  for i = 1, M do
    local x, y, z = c:eval(cts[i])
    acc = acc + x + y + z
  end
  sink = sink + acc
end)
local ref = common.best(M, 5, function()
  local acc = 0
  for i = 1, M do
    local x, y, z = f:eval(cts[i])
    acc = acc + x + y + z
  end
  sink = sink + acc
end)
common.ratio("lua54_eval_scalar_3d_vs_c_method_floor", ours, ref)

local cta, cout = spline.linspace(ct0, ct1, N), spline.array(N, 3)
ours = common.best(N, 5, function() c:eval(cta, cout) end)
ref = floor.eval_many_ns(package.searchpath("spline.core", package.cpath), c,
                         cta, cout, 5)
common.ratio("lua54_eval_array_3d_vs_c_eval_many", ours, ref)

-- A 16-sided tube along a 1e4-point helix: s:sweep into spline.arrays
-- (positions, normals, uvs, indices: opts.into, the arrays of a first
-- call) per vertex, against the C calls spl_sweep_size and spl_sweep into
-- doubles made once (bench/floor.c); target 1.5. The line after it: into
-- new arrays (the default), which pays for their fresh memory.
local pts = {}
for i = 0, 9999 do
  local a = 2 * math.pi * i / 100
  pts[#pts + 1] = { math.cos(a), math.sin(a), 0.05 * a }
end
local tube = spline.fit(pts)
local ring = spline.profile.circle(0.02, 16)
local arrays = { tube:sweep(ring, 1e-3, { output = "array" }) }
local vertices = #arrays[1]
ours = common.best(vertices, 5, function()
  tube:sweep(ring, 1e-3, { into = arrays })
end)
ref = floor.sweep_ns(package.searchpath("spline.core", package.cpath), tube,
                     spline.array(ring), 1e-3, 5)
common.ratio("lua54_sweep_tube16_1e4_into_arrays_vs_c", ours, ref)
ours = common.best(vertices, 5, function()
  tube:sweep(ring, 1e-3, { output = "array" })
end)
common.ratio("lua54_sweep_tube16_1e4_new_arrays_vs_c", ours, ref)
end

