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

-- The per-frame lines (docs/lua.md, "Per-frame calls"): on the helix of
-- common.helix, 2000 queries moving along it, best of 9 rounds, each form
-- against the C call itself made from this LuaJIT through the FFI (the
-- module's own spl_closest_opts and spl_frame, on the very caches the
-- methods use), ratios from this one run; held to 1.5x the C call.
if spline.ffi then
  local ffi = require "ffi"
  local core = require "spline.core"
  local lib = ffi.load(package.searchpath("spline.core", package.cpath))
  local DPTR = ffi.typeof("double *")
  local PM, PR = 2000, 9
  local h, qs, hts, roll = common.helix(spline, PM)
  local function per_call(f) return common.best(PM, PR, f) end
  local obj = ffi.cast("spline_ffi_object *", h)
  local bvh = ffi.cast(DPTR, core.ffi_cache(h, "hierarchy"))
  local qv = ffi.new("double[?]", 3 * PM)
  for i = 1, PM do for j = 1, 3 do qv[3 * (i - 1) + j - 1] = qs[i][j] end end
  local near, tr, hint = ffi.new("spline_ffi_near"), ffi.new("double[2]"),
                         ffi.new("double[1]")
  local function c_closest(hinted)
    return per_call(function()
      near.hint = nil
      for i = 1, PM do
        lib.spl_closest_opts(obj.s, bvh, qv + 3 * (i - 1), near, tr, tr + 1,
                             nil, nil)
        if hinted then hint[0] = tr[0]; near.hint = hint end
      end
    end), tr[0]
  end
  local c_plain = c_closest(false)
  local c_hint, c_last = c_closest(true)
  local o = { point = false }
  local plain = per_call(function()
    for i = 1, PM do h:closest(qs[i], o) end
  end)
  common.target("luajit_closest_vs_c", plain, c_plain, nil, 1.5)
  local ho = { point = false }
  local hinted = per_call(function()
    ho.hint = nil
    for i = 1, PM do ho.hint = h:closest(qs[i], ho) end
  end)
  assert(ho.hint == c_last, "the hinted answers differ from C's")
  common.target("luajit_closest_hint_vs_c", hinted, c_hint, nil, 1.5)
  common.target("luajit_closest_hint_vs_unhinted", hinted, plain, nil, 0.3)
  common.target("c_closest_hint_vs_unhinted_luajit", c_hint, c_plain, nil, 0.3)
  -- the positional form, h:closest(q, hint, false): no options table
  local pplain = per_call(function()
    for i = 1, PM do h:closest(qs[i], nil, false) end
  end)
  common.target("luajit_closest_positional_vs_c", pplain, c_plain, nil, 1.5)
  local ph
  local phinted = per_call(function()
    ph = nil
    for i = 1, PM do ph = h:closest(qs[i], ph, false) end
  end)
  assert(ph == c_last, "the positional hinted answers differ from C's")
  common.target("luajit_closest_positional_hint_vs_c", phinted, c_hint, nil,
                1.5)
  common.target("luajit_closest_positional_hint_vs_unhinted", phinted, pplain,
                nil, 0.3)
  local out = {}
  local po = { point = out }
  local into = per_call(function()
    po.hint = nil
    for i = 1, PM do po.hint = h:closest(qs[i], po) end
  end)
  common.target("luajit_closest_hint_point_out_vs_c", into, c_hint, nil, 1.5)
  local ao = {}
  common.target("luajit_closest_hint_alloc_vs_out", per_call(function()
    ao.hint = nil
    for i = 1, PM do ao.hint = h:closest(qs[i], ao) end
  end), into, 100)
  -- h:closest(q, hint): a new point table each call, as the alloc form
  local hn
  common.target("luajit_closest_hint_number_vs_out", per_call(function()
    for i = 1, PM do hn = h:closest(qs[i], hn) end
  end), into, 100)
  local fo, pose = ffi.new("spline_ffi_frame_opts"), ffi.new("spline_ffi_pose")
  local upv = ffi.new("double[3]", 0, 0, 1)
  local table_ = ffi.cast(DPTR, core.ffi_cache(h, "frames"))
  local f = {}
  for _, mode in ipairs { "up", "roll" } do
    local opts = mode == "up" and { up = { 0, 0, 1 } } or { roll = roll }
    if mode == "up" then fo.up, fo.roll = upv, nil
    else fo.up, fo.roll = nil, ffi.cast("spline_ffi_object *", roll).s end
    local tb = mode == "up" and nil or table_
    local c = per_call(function()
      for i = 1, PM do lib.spl_frame(obj.s, nil, tb, hts[i], fo, pose, nil) end
    end)
    local ours = per_call(function()
      for i = 1, PM do h:frame(hts[i], opts, f) end
    end)
    common.target("luajit_frame_" .. mode .. "_out_vs_c", ours, c, nil, 1.5)
    common.target("luajit_frame_" .. mode .. "_alloc_vs_out", per_call(function()
      for i = 1, PM do h:frame(hts[i], opts) end
    end), ours, 300)
  end
end
