-- Run by `make test-rock` from outside the checkout, with LUA_PATH and
-- LUA_CPATH pointing only at the rock's scratch tree: the installed
-- module must load and work on its own.
local spline = require "spline"
local core = package.searchpath("spline.core", package.cpath)
assert(core and core:find("rocktree", 1, true), "core not from the rock tree")
local s = spline.fit({ { 0, 0 }, { 1, 1 }, { 2, 0 } }, { ends = "bessel" })
local x, y = s:eval(select(2, s:domain()))
assert(x == 2 and y == 0, "the rock's spline does not end at its last point")
print("rock: " .. spline._VERSION .. " from " .. core)
print("rock: 1 passed, 0 failed")
