-- jit.lua: the LuaJIT line of `make bench-lua`: scalar s:eval(t) on a 3-D
-- spline of 1000 points, through the FFI path (lua/spline/ffi.lua),
-- against the plain-Lua Hermite evaluation of the same curve, both run and
-- compiled by the same LuaJIT, in one run.
package.path = "./lua/?.lua;./lua/?/init.lua;./bench/?.lua;" .. package.path
package.cpath = "./build/jit/?.so;" .. package.cpath
local spline, common = require "spline", require "common"

local M, RUNS = 2000000, 5
local s = spline.fit(common.curve(1000))
local plain = common.hermite(s)
local ts = common.sweep(s:domain(), select(2, s:domain()), M)
for _, t in ipairs { ts[1], ts[math.floor(M / 3)], ts[M] } do  -- one curve
  local x, y, z = s:eval(t)
  local px, py, pz = plain(t)
  assert(math.abs(x - px) + math.abs(y - py) + math.abs(z - pz) < 1e-9)
end
if not spline.ffi then
  print("bench: the FFI path is not installed: the line below is the C API's")
end

local sink = 0
local ours = common.best(M, RUNS, function()
  local acc = 0
  for i = 1, M do
    local x, y, z = s:eval(ts[i])
    acc = acc + x + y + z
  end
  sink = sink + acc
end)
local ref = common.best(M, RUNS, function()
  local acc = 0
  for i = 1, M do
    local x, y, z = plain(ts[i])
    acc = acc + x + y + z
  end
  sink = sink + acc
end)
common.ratio("luajit_eval_scalar_3d_vs_plain_lua", ours, ref)
assert(sink == sink)
