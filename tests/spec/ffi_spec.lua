-- The LuaJIT FFI path (lua/spline/ffi.lua) against the C methods it stands
-- in for, value for value and error for error: under LuaJIT,
-- spline.methods.eval is the FFI one and spline.core's methods.eval the C
-- one. Elsewhere the FFI path is not installed, and that is checked.
local spline = require "spline"
local core = require "spline.core"
local support = require "support"
local fails_with = support.fails_with

local unpack = table.unpack or unpack
local C, F = core.methods, spline.methods
local NAMES = { "eval", "deriv", "at_length", "closest", "frame" }

local function pack(...) return { n = select("#", ...), ... } end

-- The same value: equal, or both NaN (bit for bit: the same C function
-- on the same inputs).
local function same(a, b)
  if spline.is_error(a) or spline.is_error(b) then
    -- two error values: the same text (location included) and fields
    if not (spline.is_error(a) and spline.is_error(b)) then return false end
    for _, k in ipairs { "code", "field", "item", "index", "coordinate",
                         "argument", "fname" } do
      if not same(a[k], b[k]) then return false end
    end
    return tostring(a) == tostring(b) and same(a.value, b.value)
  end
  if type(a) == "table" and type(b) == "table" then
    if #a ~= #b then return false end
    for i = 1, #a do
      if not same(a[i], b[i]) then return false end
    end
    return true
  end
  return a == b or (a ~= a and b ~= b)
end

-- Every result (or the error) of m(...), called from this one line, so
-- that the C and the FFI method are called alike.
local function outcome(m, ...)
  return pack(pcall(function(...) return m(...) end, ...))
end

local function assert_same(m, ...)
  local a, b = outcome(C[m], ...), outcome(F[m], ...)
  assert(a.n == b.n, ("%s: %d results against %d"):format(m, a.n, b.n))
  for i = 1, a.n do
    local x, y = a[i], b[i]
    if type(x) == "userdata" and type(y) == "userdata" and x.totable then
      x, y = x:totable(), y:totable()
    end
    if not same(x, y) then
      error(("%s: result %d is %s through C, %s through the FFI"):format(
        m, i, tostring(x), tostring(y)), 2)
    end
  end
  return a
end

-- Splines of every kind the FFI path meets: dimensions 1 to 5, local and
-- global rules, closed, every extrapolation, a scripted one.
local function splines()
  local list = {}
  local function add(pts, opts) list[#list + 1] = spline.fit(pts, opts) end
  add({ 0, 1, 0.5, 2, -1 }, { knots = { 0, 1, 2.5, 3, 5 } })
  add({ { 0, 0 }, { 1, 2 }, { 3, 3 }, { 4, 1 }, { 6, 0 } })
  add({ { 0, 0, 0 }, { 1, 2, 1 }, { 3, 3, 0 }, { 4, 1, 2 } },
      { tangents = "kb", continuity = 0.4, extrapolate = "linear" })
  add({ { 0, 0, 0, 1 }, { 1, 1, 0, 2 }, { 2, 0, 1, 0 } },
      { extrapolate = "clamp" })
  add({ { 0, 0, 0, 0, 0 }, { 1, 2, 3, 4, 5 }, { 2, 1, 0, 1, 2 } })
  add(support.ellipse(8, 2, 1), { ends = "periodic" })
  add({ { 0, 0 }, { 1, 1 }, { 2, 0 } }, { extrapolate = "error" })
  add({ { 0, 0 }, { 1, 1 }, { 2, 0 } }, { extrapolate = "nan",
                                         tangents = "pchip" })
  add({ { 0, 0 }, { 2, 1 }, { 3, 3 }, { 1, 4 } },
      { param = function(p, q) return 1 + math.abs(q[1] - p[1]) end,
        ends = { "bessel", "natural" } })
  return list
end

-- Parameters of every kind: inside, at each knot, the ends, outside,
-- and the ones that are errors.
local function parameters(s)
  local t0, t1 = s:domain()
  local ts = {}
  for i = 0, 40 do ts[#ts + 1] = t0 - 0.5 + (t1 - t0 + 1) * i / 40 end
  for _, k in ipairs(s:knots()) do ts[#ts + 1] = k end
  for _, t in ipairs { t0, t1, 0 / 0, math.huge, -math.huge, "0.5", "x",
                       {}, true } do
    ts[#ts + 1] = t
  end
  return ts
end

describe("the LuaJIT FFI path", function()
  if not jit then
    it("is installed only under LuaJIT (not here: " .. _VERSION .. ")",
       function()
      assert.is_false(spline.ffi)
      for _, name in ipairs(NAMES) do assert.are.equal(C[name], F[name]) end
    end)
    return
  end

  it("is installed under LuaJIT, for the per-frame methods only", function()
    assert.is_true(spline.ffi)
    for _, name in ipairs(NAMES) do assert.are_not.equal(C[name], F[name]) end
    for name, f in pairs(C) do
      local ours = false
      for _, n in ipairs(NAMES) do ours = ours or n == name end
      if not ours then assert.are.equal(f, F[name]) end
    end
  end)

  it("evaluates as the C methods, value for value, error for error",
     function()
    for _, s in ipairs(splines()) do
      for _, t in ipairs(parameters(s)) do
        assert_same("eval", s, t)
        assert_same("deriv", s, t)
        for _, order in ipairs { 1, 2, 3, 0, 4, 2.5, "2" } do
          assert_same("deriv", s, t, order)
        end
      end
      assert_same("eval", s)
      assert_same("deriv", s)
    end
    assert_same("eval")
    assert_same("eval", {}, 1)
    assert_same("eval", spline.array(2), 1)
    assert_same("deriv", 42, 1)
  end)

  it("fills spline.array batches as the C methods", function()
    for _, s in ipairs(splines()) do
      local t0, t1 = s:domain()
      local ts = spline.linspace(t0 - 0.25, t1 + 0.25, 37)
      local d = s:dim()
      for _, order in ipairs { 0, 1, 2, 3 } do
        local a, b = spline.array(37, d), spline.array(37, d)
        local m = order == 0 and "eval" or "deriv"
        local ra = order == 0 and pack(pcall(C.eval, s, ts, a))
                   or pack(pcall(C.deriv, s, ts, order, a))
        local rb = order == 0 and pack(pcall(F.eval, s, ts, b))
                   or pack(pcall(F.deriv, s, ts, order, b))
        assert.are.equal(ra[1], rb[1], m)
        if ra[1] then
          assert(same(a:totable(), b:totable()), m)
        else
          assert.are.equal(ra[2], rb[2])
        end
      end
      assert_same("eval", s, ts)  -- a new array
      assert_same("eval", s, ts, spline.array(36, d))
      assert_same("eval", s, ts, spline.array(37, d + 1))
      assert_same("eval", s, spline.array(37, 2), spline.array(37, d))
      assert_same("eval", s, ts, 7)
    end
  end)

  it("fills FFI arrays of doubles, and of floats with a stride", function()
    local ffi = require "ffi"
    for _, s in ipairs(splines()) do
      local t0, t1 = s:domain()
      local d, m = s:dim(), 29
      local ts = ffi.new("double[?]", m)
      local ta = spline.array(m)
      for i = 0, m - 1 do
        ts[i] = t0 + (t1 - t0) * i / (m - 1)
        ta[i + 1] = ts[i]
      end
      for _, order in ipairs { 0, 1, 2 } do
        local want = spline.array(m, d)
        local ok = pcall(C.deriv, s, ta, order == 0 and 1 or order, want)
        if order == 0 then ok = pcall(C.eval, s, ta, want) end
        if ok then
          local dbl = ffi.new("double[?]", m * d)
          local flt = ffi.new("float[?]", m * (d + 2), 7)
          local f1 = ffi.new("float[1]")
          if order == 0 then
            assert.are.equal(dbl, s:eval(ts, dbl))
            assert.are.equal(flt, s:eval(ts, flt, m, d + 2))
          else
            assert.are.equal(dbl, s:deriv(ts, order, dbl, m))
            assert.are.equal(flt, s:deriv(ts, order, flt, nil, d + 2))
          end
          for i = 0, m - 1 do
            for j = 0, d - 1 do
              local w = want[i + 1]
              w = d == 1 and w or w[j + 1]
              assert(same(dbl[i * d + j], w))
              f1[0] = w
              assert(same(flt[i * (d + 2) + j], f1[0]))
            end
            assert.are.equal(7, flt[i * (d + 2) + d])  -- not touched
            assert.are.equal(7, flt[i * (d + 2) + d + 1])
          end
        end
      end
    end
  end)

  it("refuses FFI arrays it cannot fill", function()
    local ffi = require "ffi"
    local s = spline.fit({ { 0, 0 }, { 1, 1 }, { 2, 0 } },
                         { extrapolate = "error" })
    local ts = ffi.new("double[3]", 0, 0.5, 1)
    local out = ffi.new("double[6]")
    fails_with("bad argument #2 to 'eval' (out: an FFI array of doubles or "
               .. "floats expected, got nil)", function() s:eval(ts) end)
    fails_with("bad argument #1 to 'eval' (ts: an FFI array of doubles "
               .. "expected)", function()
      s:eval(ffi.new("float[3]"), out)
    end)
    fails_with("bad argument #3 to 'eval' (m: the number of parameters is "
               .. "needed when ts is a pointer)", function()
      s:eval(ffi.cast("double *", ts), out)
    end)
    fails_with("bad argument #3 to 'eval' (m is 4, but ts has 3 parameters)",
               function() s:eval(ts, out, 4) end)
    fails_with("bad argument #3 to 'eval' (m: a count (an integer >= 0) "
               .. "expected, got 1.5)", function() s:eval(ts, out, 1.5) end)
    fails_with("bad argument #2 to 'eval' (out has room for 6 values, 8 "
               .. "needed)", function()
      s:eval(ts, ffi.new("float[6]"), 3, 3)
    end)
    fails_with("bad argument #4 to 'eval' (stride 1 is less than the "
               .. "dimension 2)", function()
      s:eval(ts, ffi.new("float[6]"), 3, 1)
    end)
    fails_with("bad argument #4 to 'eval' (stride: doubles are written 2 to "
               .. "a point; a stride is for floats)", function()
      s:eval(ts, out, 3, 3)
    end)
    fails_with("bad argument #1 to 'deriv' (ts[3]: t = 5", function()
      s:deriv(ffi.new("double[3]", 0, 1, 5), 1, out)
    end)
    ts[1] = 0 / 0
    local err = fails_with("bad argument #1 to 'eval' (ts[2]: t[2] is not "
                           .. "finite", function() s:eval(ts, out) end)
    assert.is_truthy(err:find("ffi_spec.lua:", 1, true))  -- the user's line
    assert.are.equal(out, s:eval(ts, out, 1))  -- one is fine
    assert.are.equal(out, s:eval(ts, out, 0))  -- none too
  end)

  it("finds lengths and nearest points as the C methods, after edits too",
     function()
    for _, s in ipairs(splines()) do
      local total = s:length()
      for _, dist in ipairs { 0, 0.3 * total, total / 2, total, total * 0.9,
                              -1, total + 1, 0 / 0, "1", "x" } do
        assert_same("at_length", s, dist)
      end
      local d = s:dim()
      local p = {}
      for j = 1, d do p[j] = 0.3 * j end
      assert_same("closest", s, p)
      assert_same("closest", s, d == 1 and 0.4 or { 1 })
      assert_same("closest", s, { 0 / 0, 1, 2, 3, 4, 5 })
      assert_same("closest", s, "x")
      assert_same("closest", s)
      local t0, t1 = s:domain()
      assert_same("closest", s, p, { hint = (t0 + t1) / 2 })
      assert_same("closest", s, p, { range = { t0, (t0 + t1) / 3 } })
      assert_same("closest", s, p, { rnage = { t0, t1 } })
    end
    -- the FFI path's caches follow every edit
    local s = spline.fit({ { 0, 0 }, { 1, 2 }, { 3, 3 }, { 4, 1 } })
    local scripted = spline.fit({ { 0, 0 }, { 1, 2 }, { 3, 3 }, { 4, 1 } },
                                { ends = { "bessel", "natural" } })
    for _, x in ipairs { s, scripted } do
      for _, edit in ipairs {
        function() x:set(2, { 1, 3 }) end,
        function() x:insert(2, { 0.5, 1 }) end,
        function() x:remove(3) end,
        function() x:append({ 5, 0 }) end,
      } do
        F.at_length(x, 1)
        F.closest(x, { 2, 2 })
        edit()
        assert_same("at_length", x, 1.5)
        assert_same("at_length", x, x:length())
        assert_same("closest", x, { 2, 2 })
        assert_same("eval", x, 1.25)
      end
    end
  end)

  it("raises at the user's line, numbering as the C methods", function()
    local s = spline.fit({ { 0, 0 }, { 1, 1 }, { 2, 0 } })
    local ok1, e1 = pcall(function() local x = s:eval("x") return x end)
    local ok2, e2 = pcall(function() local x = s.eval(s, "x") return x end)
    assert.is_false(ok1 or ok2)
    assert.is_truthy(e1:find("ffi_spec.lua:%d+: bad argument #1 to 'eval'"))
    assert.is_truthy(e2:find("ffi_spec.lua:%d+: bad argument #2 to 'eval'"))
  end)
end)
