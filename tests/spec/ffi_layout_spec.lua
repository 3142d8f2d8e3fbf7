-- The FFI path (lua/spline/ffi.lua) checks every struct it shares with C
-- against the layout C reports (core.ffi_layout), and fails loudly when
-- one differs; it reads the length table and the hierarchy the C methods
-- cache, instead of keeping its own.
local spline = require "spline"
local core = require "spline.core"
local ffimod = require "spline.ffi"

-- A deep copy of a layout table.
local function copy(t)
  local c = {}
  for k, v in pairs(t) do c[k] = type(v) == "table" and copy(v) or v end
  return c
end

local function fails(c, mine, part)
  local ok, e = pcall(ffimod.check_layout, c, mine)
  assert.is_false(ok, "a layout that differs passed")
  assert.is_truthy(tostring(e):find(part, 1, true), tostring(e))
end

describe("the FFI path's struct check", function()
  local _, layout = core.ffi_layout()

  it("has C describe every struct it reads: size and field offsets", function()
    for _, name in ipairs { "spline_ffi_object", "spline_ffi_array",
                            "spline_ffi_status" } do
      assert.are.equal("table", type(layout[name]), name)
      assert.is_true(layout[name].size > 0, name)
    end
    assert.are.equal(0, layout.spline_ffi_status.code)
    assert.are.equal(layout.spline_ffi_array.size, layout.spline_ffi_array.v)
    ffimod.check_layout(layout, copy(layout))  -- the same: no error
  end)

  it("fails loudly, naming the field, when a layout differs", function()
    local wrong = copy(layout)
    wrong.spline_ffi_status.value = wrong.spline_ffi_status.value + 8
    fails(layout, wrong, "spline_ffi_status.value")
    wrong = copy(layout)
    wrong.spline_ffi_object.size = wrong.spline_ffi_object.size - 8
    fails(layout, wrong, "spline_ffi_object.size")
    wrong = copy(layout)
    wrong.spline_ffi_array.extra = 16  -- a field C does not have
    fails(layout, wrong, "spline_ffi_array.extra")
    wrong = copy(layout)
    wrong.spline_ffi_array.d = nil  -- a field this side lost
    fails(layout, wrong, "spline_ffi_array.d")
    local missing = copy(layout)
    missing.spline_ffi_status = nil  -- C describes no such struct
    fails(missing, copy(layout), "spline_ffi_status")
    fails("size=32 s=0 cur=8 edits=16", copy(layout), "spline_ffi_object")
  end)

  it("agrees with the FFI's own layout (LuaJIT)", function()
    if not spline.ffi then return end
    ffimod.check_layout(layout, ffimod.layout(require "ffi"))
  end)
end)

describe("the FFI path's caches (LuaJIT)", function()
  it("are the C methods' own, made once per edit", function()
    if not spline.ffi then return end
    local real, asked = core.ffi_cache, {}
    core.ffi_cache = function(s, kind)
      asked[kind] = (asked[kind] or 0) + 1
      return real(s, kind)
    end
    local ok, err = pcall(function()
      local s = spline.fit({ { 0, 0 }, { 1, 2 }, { 3, 3 }, { 4, 1 } })
      local C = core.methods
      assert.are.equal(C.at_length(s, 1.5), s:at_length(1.5))
      assert.are.equal(C.at_length(s, 2.5), s:at_length(2.5))
      assert.are.equal(1, asked.length)  -- once: then the FFI's tag holds
      local t = { C.closest(s, { 2, 2 }) }
      assert.are.equal(t[1], (s:closest({ 2, 2 })))
      assert.are.equal(t[1], (s:closest({ 2, 2 })))
      assert.are.equal(1, asked.hierarchy)
      -- the very array C keeps: asked again, C gives the same one
      assert.is_true(rawequal(real(s, "length"), real(s, "length")))
      s:set(2, { 1, 3 })  -- in place: C drops its caches, the tag is stale
      assert.are.equal(C.at_length(s, 1.5), s:at_length(1.5))
      assert.are.equal(2, asked.length)
      s:insert(2, { 0.5, 1 })  -- a new block
      assert.are.equal(C.at_length(s, 1.5), s:at_length(1.5))
      assert.are.equal(3, asked.length)
    end)
    core.ffi_cache = real
    assert(ok, err)
  end)
end)
