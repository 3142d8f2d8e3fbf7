-- Errors are values: what a bad input raises is a table of fields
-- (spline.is_error tells it apart) whose text is the message a string error
-- had, so that code written for string errors keeps working.
local spline = require "spline"
local core = require "spline.core"

local PATH = { { 0, 0 }, { 1, 2 }, { 3, 3 }, { 4, 1 } }

-- The error of f(...), called from this line, and this line's number
-- (a function given calls without a tail call: LuaJIT does not name the
-- line a tail call came from).
local function error_of(f, ...)
  local line = debug.getinfo(1, "l").currentline + 2
  local ok, e = pcall(function(...)
    local r = f(...)  -- not a tail call: Lua 5.1 would not name this line
    return r
  end, ...)
  assert.is_false(ok, "expected an error")
  return e, ("%s:%d: "):format(debug.getinfo(1, "S").short_src, line)
end

-- Every field of the error value e that fields names.
local function has_fields(e, fields)
  assert.is_true(spline.is_error(e), tostring(e))
  for k, v in pairs(fields) do
    assert.are.equal(v, e[k], k)
  end
end

describe("an error value", function()
  it("is told apart by spline.is_error", function()
    local e = error_of(spline.fit, { 0 })
    assert.is_true(spline.is_error(e))
    assert.are.equal("table", type(e))
    assert.is_false(spline.is_error("bad argument #1 to 'fit' (x)"))
    assert.is_false(spline.is_error({ message = "x" }))
    assert.is_false(spline.is_error(nil))
    local look_alike = setmetatable({}, { __tostring = function() return "" end })
    assert.is_false(spline.is_error(look_alike))
  end)

  it("names a bad point's index and coordinate, counted from 1", function()
    local e, where = error_of(spline.fit, { { 0, 0 }, { 1, "x" }, { 2, 2 } })
    has_fields(e, { code = "arg", argument = 1, fname = "fit",
                    field = "points", item = "point", index = 2,
                    coordinate = 2, value = "x" })
    assert.are.equal(where .. "bad argument #1 to 'fit' (point 2, "
                     .. "coordinate 2: number expected, got string)",
                     tostring(e))
    assert.are.equal("point 2, coordinate 2: number expected, got string",
                     e.message)
  end)

  it("names a core status's item: the segment of coinciding points", function()
    local e, where = error_of(spline.fit, { { 0, 0 }, { 1, 1 }, { 1, 1 } })
    has_fields(e, { code = "zerolen", argument = 1, field = "points",
                    item = "segment", index = 2 })
    assert.are.equal(where .. "bad argument #1 to 'fit' (segment 2 has zero "
                     .. "length: points 2 and 3 coincide)", tostring(e))
  end)

  it("names a bad option by its key, from C and from Lua", function()
    local e, where = error_of(spline.fit, PATH, { tangents = "pchp" })
    has_fields(e, { argument = 2, field = "tangents",
                    subject = "opts.tangents", value = "pchp" })
    assert.are.equal(where .. "bad argument #2 to 'fit' (opts.tangents: "
                     .. "unknown tangent rule 'pchp')", tostring(e))
    -- the Lua layer's own checks: presets by name
    e = error_of(spline.fit, PATH, { param = "bogus" })
    has_fields(e, { argument = 2, field = "param", subject = "opts.param" })
    e = error_of(spline.fit, PATH, { ends = { "natural", "nonsense" } })
    has_fields(e, { field = "ends", item = "end", index = 2,
                    subject = "opts.ends[2]" })
    -- a core status about an option
    e = error_of(spline.fit, PATH, { knots = { 0, 1, 1, 2 } })
    has_fields(e, { code = "knots", argument = 2, field = "knots",
                    subject = "opts.knots" })
    assert.are.equal(e.subject, e.message:sub(1, #e.subject))
    -- an unknown key
    e = error_of(spline.fit, PATH, { parm = "chord" })
    has_fields(e, { argument = 2, field = "parm", value = "parm" })
    assert.are.equal("unknown option 'parm' (did you mean 'param'?)",
                     e.message)
  end)

  it("reads as its text wherever a string error was used", function()
    local e, where = error_of(spline.fit, PATH, { ends = "bogus" })
    local text = where .. "bad argument #2 to 'fit' (opts.ends[1]: unknown "
                 .. "end condition 'bogus' (natural, notaknot, {tangent = "
                 .. "v}, {second = v}, a function, or one of spline.ends: "
                 .. "bessel, parabolic))"
    assert.are.equal(text, tostring(e))
    assert.are.equal("spline: " .. text, "spline: " .. e)
    assert.are.equal(text .. ".", e .. ".")
    assert.are.equal("bogus", e:match("condition '(%a+)'"))
    assert.is_truthy(e:find("opts.ends[1]", 1, true))
    assert.are.equal(#text, #e:sub(1))
    local ok, again = pcall(error, e)  -- error(err) raises the same value
    assert.is_false(ok)
    assert.are.equal(e, again)
    assert.has_error(function() error(e) end, text)
  end)

  it("comes from the C methods and the Lua methods alike", function()
    local s = spline.fit(PATH)
    local e = error_of(function() local r = s:eval("x"); return r end)
    has_fields(e, { argument = 1, fname = "eval" })
    assert.are.equal(e.where .. "bad argument #1 to 'eval' (number expected, "
                     .. "got string)", tostring(e))
    assert.matches("error_values_spec.lua:%d+: $", e.where)  -- that line
    local where
    e, where = error_of(s.frenet, s, 0.5)
    has_fields(e, { argument = 1, fname = "frenet" })
    assert.are.equal(where .. "bad argument #1 to 'frenet' (a curve of "
                     .. "dimension 2 has no Frenet frame (d = 3 only))",
                     tostring(e))
    local view = s:by_length()
    e = error_of(function() local r = view:eval("far"); return r end)
    has_fields(e, { argument = 1, fname = "eval" })
    e = error_of(spline.load, "spline-recipe 1\ndim x\n")
    has_fields(e, { field = "text", item = "line", index = 2 })
    assert.is_nil(e.argument)
    local s3 = spline.fit({ { 0, 0, 0 }, { 1, 1, 0 }, { 2, 0, 1 } })
    e = error_of(function()
      local r = s3:frames(4, { normal = { 0, 0, 0 } })
      return r
    end)
    has_fields(e, { field = "normal", subject = "opts.normal" })
    e = error_of(function()
      local r = s3:frames(4, { up = { 1, 0 / 0, 0 } })
      return r
    end)
    has_fields(e, { field = "up", coordinate = 2 })
  end)

  it("is made by core.error from fields, and only there", function()
    local e = core.error({ message = "m", argument = 3, fname = "f",
                           where = "x.lua:1: " })
    assert.is_true(spline.is_error(e))
    assert.are.equal("x.lua:1: bad argument #3 to 'f' (m)", tostring(e))
    assert.are.equal("m", tostring(core.error({ message = "m" })))
  end)
end)

describe("an error raised by the user's own function", function()
  it("passes through unchanged, not wrapped", function()
    local obj = {}
    local ok, e = pcall(spline.fit, PATH,
                        { param = function() error(obj) end })
    assert.is_false(ok)
    assert.are.equal(obj, e)
    ok, e = pcall(spline.fit, PATH,
                  { tangents = function() error("mine", 0) end })
    assert.is_false(ok)
    assert.are.equal("mine", e)
    ok, e = pcall(spline.fit, PATH,
                  { ends = { function() error("ends", 0) end, "natural" } })
    assert.are.equal("ends", e)
    assert.is_false(spline.is_error(e))
    local s = spline.fit({ { 0, 0, 0 }, { 1, 1, 0 }, { 2, 0, 1 } })
    ok, e = pcall(s.frames, s, 4, { roll = function() error(obj) end })
    assert.are.equal(obj, e)
  end)
end)

describe("the FFI path's errors (LuaJIT)", function()
  local ffi = type(jit) == "table" and spline.ffi and require("ffi")
  it("are the C path's values", function()
    if not ffi then
      assert.is_false(spline.ffi == true)
      return
    end
    local s = spline.fit(PATH)
    local out = ffi.new("double[6]")
    local ts = ffi.new("double[3]", 0, 0 / 0, 1)
    local e = error_of(function()
      local r = s:eval(ts, out)  -- the FFI method
      return r
    end)
    local c = error_of(function()
      local r = s:eval({ 0, 0 / 0, 1 })  -- the C method
      return r
    end)
    has_fields(e, { argument = c.argument, fname = c.fname, code = c.code,
                    field = c.field, item = c.item, index = c.index,
                    message = c.message, subject = c.subject })
    assert.are.equal(e.where .. "bad argument #1 to 'eval' (" .. c.message
                     .. ")", tostring(e))
    assert.matches("error_values_spec.lua:%d+: $", e.where)
    e = error_of(function()
      local r = s:eval(ffi.new("double[3]"), out, 3, 7)
      return r
    end)
    has_fields(e, { argument = 4, fname = "eval" })
  end)
end)
