-- per_frame.lua: the per-frame lines of `make bench-lua` under Lua 5.4
-- (docs/lua.md, "Per-frame calls"), in a process of their own, so that
-- the heap and caches the other benchmarks leave behind (a fit of a
-- million points) do not weigh on them: on the helix of common.helix,
-- 2000 queries moving along it, best of 9 rounds, each call against the C
-- call on the same spline (bench/floor.c), ratios from this one run. The
-- non-allocating forms are held to C + 100 ns; the allocating ones are
-- shown beside them.
package.path = "./lua/?.lua;./lua/?/init.lua;./bench/?.lua;" .. package.path
package.cpath = "./build/?.so;./build/benchlua/?.so;" .. package.cpath
local spline, common = require "spline", require "common"
local floor = require "floor"
local path = package.searchpath("spline.core", package.cpath)
local M, R = 2000, 9
local s, qs, ts, roll = common.helix(spline, M)
local qa, ta = spline.array(qs), spline.array(ts)
local function per_call(f) return common.best(M, R, f) end
local c_plain = floor.closest_ns(path, s, qa, false, R)
local c_hint, c_last = floor.closest_ns(path, s, qa, true, R)
local last
local o = { point = false }
local plain = per_call(function()
  for i = 1, M do last = s:closest(qs[i], o) end
end)
common.target("lua54_closest_vs_c", plain, c_plain, 100)
local ho = { hint = ts[1], point = false }
local hinted = per_call(function()
  ho.hint = nil
  for i = 1, M do ho.hint = s:closest(qs[i], ho) end
end)
assert(ho.hint == c_last, ("the hinted answers differ from C's: %.17g %.17g"):format(ho.hint, c_last))
common.target("lua54_closest_hint_vs_c", hinted, c_hint, 100)
common.target("lua54_closest_hint_vs_unhinted", hinted, plain, nil, 0.35)
common.target("c_closest_hint_vs_unhinted_lua54", c_hint, c_plain, nil, 0.35)
-- the positional form, s:closest(q, hint, false): no options table
local pplain = per_call(function()
  for i = 1, M do last = s:closest(qs[i], nil, false) end
end)
common.target("lua54_closest_positional_vs_c", pplain, c_plain, 100)
local ph
local phinted = per_call(function()
  ph = nil
  for i = 1, M do ph = s:closest(qs[i], ph, false) end
end)
assert(ph == c_last, "the positional hinted answers differ from C's")
common.target("lua54_closest_positional_hint_vs_c", phinted, c_hint, 100)
common.target("lua54_closest_positional_hint_vs_unhinted", phinted, pplain,
              nil, 0.35)
local pout = {}
common.target("lua54_closest_positional_hint_out_vs_c", per_call(function()
  ph = nil
  for i = 1, M do ph = s:closest(qs[i], ph, pout) end
end), c_hint, 100)
local out = {}
local po = { hint = ts[1], point = out }
local into = per_call(function()
  po.hint = nil
  for i = 1, M do po.hint = s:closest(qs[i], po) end
end)
common.target("lua54_closest_hint_point_out_vs_c", into, c_hint, 100)
local ao = { hint = ts[1] }
common.target("lua54_closest_hint_alloc_vs_out", per_call(function()
  ao.hint = nil
  for i = 1, M do ao.hint = s:closest(qs[i], ao) end
end), into, 100)
-- s:closest(q, hint): the hint as a number, which returns a new point table
-- (an allocating form: held to the non-allocating one plus that table)
local h = nil
common.target("lua54_closest_hint_number_vs_out", per_call(function()
  for i = 1, M do h = s:closest(qs[i], h) end
end), into, 100)
-- What Lua 5.4's C API itself costs calls of these shapes (bench/floor.c:
-- a method that reads the point and walks the options table, and one that
-- fills a frame's five fields), and the hinted/unhinted ratio the C
-- queries would give if the binding cost no more than that floor.
local fl, fo_floor, ff = floor.new(), { hint = 0, point = false }, {}
local c_floor = per_call(function()
  for i = 1, M do fo_floor.hint = fl:closest(qs[i], fo_floor) * 0 end
end)
print(("bench: lua54_closest_c_api_floor ns=%.1f hinted_vs_unhinted_at_floor"
       .. "=%.3f (C %.1f and %.1f ns, each plus the floor)"):format(c_floor,
       (c_hint + c_floor) / (c_plain + c_floor), c_hint, c_plain))
local up_floor = { up = { 0, 0, 1 } }
print(("bench: lua54_frame_out_c_api_floor ns=%.1f (budget over C: 100)")
      :format(per_call(function()
        for i = 1, M do fl:frame(ts[i], up_floor, ff) end
      end)))
local f = {}
for _, mode in ipairs { "up", "roll" } do
  local fo = mode == "up" and { up = { 0, 0, 1 } } or { roll = roll }
  local c = floor.frame_ns(path, s, ta, mode == "roll" and roll or nil, R)
  s:frame(ts[1], fo, f)
  local ours = per_call(function()
    for i = 1, M do s:frame(ts[i], fo, f) end
  end)
  common.target("lua54_frame_" .. mode .. "_out_vs_c", ours, c, 100)
  common.target("lua54_frame_" .. mode .. "_alloc_vs_out", per_call(function()
    for i = 1, M do s:frame(ts[i], fo) end
  end), ours, 300)
end
