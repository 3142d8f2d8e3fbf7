-- Lua code that runs while a method of the same spline is under way:
-- metamethods (never run: tables are read raw), finalizers (run by the
-- collections that allocation starts) and scripted functions. Whatever a
-- method holds stays alive, no edit is lost, and an edit nested in another
-- edit of the same spline is an error. Run under ASan by `make sanitize`.
-- Also: lauxlib's number conversions, raw reads, and the smaller defects.
local spline = require "spline"
local support = require "support"
local near, pack, fails_with = support.near, support.pack, support.fails_with

local PATH = { { 0, 0 }, { 1, 2 }, { 3, 3 }, { 4, 1 }, { 6, 0 }, { 7, 2 },
               { 8, 4 }, { 9, 3 } }

-- An object whose finalizer calls f (tables take __gc from 5.2 on; 5.1
-- and LuaJIT need a proxy).
local function finalized(f)
  if newproxy then
    local p = newproxy(true)
    getmetatable(p).__gc = function() f() end
    return p
  end
  return setmetatable({}, { __gc = function() f() end })
end

-- Garbage with finalizers that run f, left for the collector.
local function litter(count, f)
  for _ = 1, count do finalized(f) end
end

local function copy_points(s)
  local out = {}
  for i, p in ipairs(s:points()) do out[i] = { p[1], p[2] } end
  return out
end

describe("finalizers during a method", function()
  it("sample keeps reading the spline it was called on; edits stand",
     function()
    local s = spline.fit(PATH, { tangents = "catmullrom" })
    local before = spline.fit(copy_points(s), { tangents = "catmullrom" })
    local removed, moved = 0, 0
    litter(50, function()
      if #s > 4 then s:remove(2); removed = removed + 1 end
      s:set(1, { -1, -1 }); moved = moved + 1
    end)
    local got = s:sample(200000)
    assert.is_true(removed > 0 and moved > 0)  -- they ran during the call
    assert.are.equal(#PATH - removed, #s)      -- and none was lost
    local want = before:sample(200000)
    for i = 1, #want, 997 do near(got[i], want[i], 0) end
    near(s:points()[1], { -1, -1 }, 0)
  end)

  it("no method reads freed memory, whatever the finalizers edit", function()
    local s = spline.fit(PATH, { ends = "notaknot" })
    local edits = 0
    local function meddle()
      edits = edits + 1
      if edits % 3 == 0 and #s > 5 then s:remove(2)
      elseif edits % 3 == 1 then s:insert(2, { 0.5, 1 + edits % 7 * 0.1 })
      else s:set(#s, { 10, edits % 5 }) end
    end
    local ts = {}
    for i = 1, 20000 do ts[i] = i / 20000 * 5 end
    local calls = {
      function() return s:eval(ts) end,
      function() return s:points() end,
      function() return s:knots() end,
      function() return s:tangents() end,
      function() return s:recipe() end,
      function() return s:coefficients(2) end,
      function() return s:length() end,
      function() return s:at_length(s:length() / 3) end,
      function() return s:closest({ 2, 2 }) end,
      function() return s:bounds() end,
      function() return s:sample(3000, "length") end,
      function() return s:frames(200) end,
      function() return s:flatten(1e-3) end,
      function() return spline.dump(s) end,
      function() return s:by_length():eval(1) end,
      function() return tostring(s) end,
    }
    for round = 1, 3 do
      for _, call in ipairs(calls) do
        litter(30, meddle)
        call()
        collectgarbage()
      end
      assert.is_true(round > 0)
    end
    assert.is_true(edits > 100)
    -- still a spline that equals a fresh fit of its points
    local r = s:recipe()
    near({ s:eval(2.5) }, { spline.fit(r.points, r):eval(2.5) }, 0)
  end)

  it("edits under collections that edit: nothing is lost", function()
    local s = spline.fit(PATH, { tangents = "pchip" })
    local inner = 0
    litter(40, function() s:append({ 20 + inner, inner % 3 }); inner = inner + 1 end)
    local outer = 0
    for i = 1, 300 do
      s:insert(2, { 0.5, i * 1e-3 })
      outer = outer + 1
      if i % 2 == 0 then s:remove(2); outer = outer - 1 end
    end
    collectgarbage()
    collectgarbage()
    assert.are.equal(#PATH + outer + inner, #s)
  end)
end)

describe("metamethods of the caller's tables", function()
  it("are never run for data: points and extra are read raw", function()
    local s = spline.fit(PATH, { knots = { 0, 1, 2, 3, 4, 5, 6, 7 } })
    local runs = 0
    local sneaky = { __index = function() runs = runs + 1; s:remove(1) end,
                     __len = function() runs = runs + 1; s:remove(1); return 1 end }
    local extra = setmetatable({ knot = 1.5 }, sneaky)
    local p = setmetatable({ 3, 3 }, sneaky)
    s:insert(3, p, extra)
    assert.are.equal(0, runs)
    assert.are.equal(9, #s)
    near(s:points()[3], { 3, 3 }, 0)
  end)

  it("run for options, whose __index gives defaults; an edit there is "
     .. "safe", function()
    local s = spline.fit(PATH)
    local runs = 0
    local sneaky = { __index = function()
      runs = runs + 1
      if runs == 1 then s:remove(1) end
    end }
    local opts = setmetatable({ param = "uniform" }, sneaky)
    local u = spline.fit(PATH, opts)
    assert.is_true(runs > 0)
    assert.are.equal(#PATH - 1, #s)
    near({ u:eval(1.5) }, { spline.fit(PATH, { param = "uniform" }):eval(1.5) },
         0)
  end)

  it("__tostring, where an error message shows a caller's value, may edit "
     .. "and collect", function()
    local s = spline.fit(PATH)
    local odd = setmetatable({}, { __tostring = function()
      s:remove(2)
      collectgarbage()
      return "odd"
    end })
    fails_with("opts.extrapolate: unknown mode 'odd'", spline.fit, PATH,
               { extrapolate = odd })
    assert.are.equal(#PATH - 1, #s)
    near({ s:eval(1) }, { spline.fit(s:points()):eval(1) }, 0)
  end)

  it("a points table whose __len lies: read raw, by the core and the Lua "
     .. "layer alike", function()
    local pts = setmetatable({ { 0, 0 }, { 1, 1 }, { 2, 0 }, { 3, 1 }, { 4, 0 } },
                             { __len = function() return 3 end })
    assert.are.equal(5, #spline.fit(pts))
    local segments = 0
    local s = spline.fit(pts, { param = function() segments = segments + 1; return 1 end })
    assert.are.equal(5, #s)
    assert.are.equal(4, segments)
    local seen
    spline.fit(pts, { ends = { function(_, _, lengths)
      seen = #lengths
      return 1, 0, { 0, 0 }
    end, "natural" } })
    assert.are.equal(4, seen)
  end)
end)

describe("scripted edits", function()
  it("an edit nested in another edit of the same spline is an error, and "
     .. "loses nothing", function()
    local s
    local nest = false
    s = spline.fit(PATH, { param = function(p, q)
      if nest then nest = false; s:remove(2) end
      return math.sqrt((q[1] - p[1]) ^ 2 + (q[2] - p[2]) ^ 2)
    end })
    nest = true
    fails_with("calling 'remove': the spline is being edited by an enclosing "
               .. "call", function() s:set(2, { 1, 3 }) end)
    assert.are.equal(#PATH, #s)       -- neither edit happened
    near(s:points()[2], { 1, 2 }, 0)
    s:set(2, { 1, 3 })                -- and the spline still edits
    near(s:points()[2], { 1, 3 }, 0)
  end)
end)

describe("numbers as lauxlib reads them", function()
  local s = spline.fit(PATH, { tangents = "catmullrom" })

  it("integer arguments take integral floats and numeric strings", function()
    local a = spline.fit(PATH, { tangents = "catmullrom" })
    a:set(2.0, { 1, 5 }):insert("3", { 2, 2 }):remove(4.0)
    local b = spline.fit(PATH, { tangents = "catmullrom" })
    b:set(2, { 1, 5 }):insert(3, { 2, 2 }):remove(4)
    near(a:points(), b:points(), 0)
    near(pack(s:coefficients(2.0)), pack(s:coefficients(2)), 0)
    near(pack(s:bounds(1.0)), pack(s:bounds(1)), 0)
    fails_with("integer expected, got non-integer number",
               function() s:set(1.5, { 0, 0 }) end)
  end)

  it("number arguments take numeric strings", function()
    near({ s:eval("2.5") }, { s:eval(2.5) }, 0)
    near({ s:deriv("2.5") }, { s:deriv(2.5) }, 0)
    near(s:at_length("1"), s:at_length(1), 0)
    near(s:length("0", "2"), s:length(0, 2), 0)
    local l1 = s:split("2.5")
    local l2 = s:split(2.5)
    near(l1:points(), l2:points(), 0)
    fails_with("number expected, got string", function() s:eval("soon") end)
  end)
end)

describe("the smaller defects", function()
  it("|dP|^0 is uniform: repeated points are fine", function()
    local dup = { { 0, 0 }, { 1, 1 }, { 1, 1 }, { 3, 1 } }
    local a = spline.fit(dup, { param = 0 })
    local b = spline.fit(dup, { param = "uniform" })
    near(a:knots(), b:knots(), 0)
    near(a:tangents(), b:tangents(), 0)
  end)

  it("flatten with a tolerance rounding cannot meet ends at once, naming "
     .. "the smallest it takes", function()
    local s = spline.fit({ { 0, 0 }, { 1, 2 }, { 3, 3 } })
    local t = os.clock()
    fails_with("tolerance 1e-300 is below the smallest this curve allows, "
               .. "4.24e-10", function() s:flatten(1e-300) end)
    assert.is_true(os.clock() - t < 1)
    assert.is_true(#s:flatten(1e-9) > 1000)
  end)

  it("a closed curve of no length: its view gives the point", function()
    local still = spline.fit({ { 1, 2 }, { 1, 2 }, { 1, 2 }, { 1, 2 } },
                             { ends = "periodic", param = "uniform" })
    local view = still:by_length()
    assert.are.equal(0, view:length())
    near({ view:eval(0) }, { 1, 2 }, 0)
    near({ view:eval(3.5) }, { 1, 2 }, 0)
  end)
end)
