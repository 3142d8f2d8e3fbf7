-- Every bad input gets an error that names what and where.
local spline = require "spline"
local support = require "support"
local fails_with = support.fails_with

local PATH = { { 0, 0 }, { 1, 2 }, { 3, 3 }, { 4, 1 } }

describe("bad input to spline.fit", function()
  it("rejects fewer than 2 points", function()
    fails_with("bad argument #1 to 'fit' (need at least 2 points, got 1)",
               spline.fit, { { 1, 2 } })
    fails_with("table of points expected, got nil", spline.fit)
  end)

  it("rejects points of mixed dimension", function()
    fails_with("point 3 has 2 coordinates, expected 3", spline.fit,
               { { 0, 0, 0 }, { 1, 1, 1 }, { 2, 2 } })
    fails_with("point 2 has 2 coordinates, expected 1", spline.fit,
               { 1, { 2, 3 }, 3 })
    fails_with("point 2: table of numbers expected, got number",
               spline.fit, { { 1, 2 }, 3 })
  end)

  it("rejects a coordinate that is not a number", function()
    fails_with("point 2, coordinate 2: number expected, got string",
               spline.fit, { { 0, 0 }, { 1, "x" } })
    fails_with("point 2, coordinate 1: number expected, got string",
               spline.fit, { { 0, 0 }, { "1", 2 } })  -- no string coercion
    fails_with("point 1: number or table of numbers expected, got boolean",
               spline.fit, { true, 1 })
  end)

  it("rejects NaN and infinite coordinates", function()
    fails_with("point 2, coordinate 2 is not finite", spline.fit,
               { { 0, 0 }, { 1, 0 / 0 }, { 2, 2 } })
    fails_with("point 3, coordinate 1 is not finite (inf)", spline.fit,
               { 0, 1, math.huge })
  end)

  it("rejects zero-length segments under chord and centripetal", function()
    local dup = { { 0, 0 }, { 1, 1 }, { 1, 1 }, { 2, 0 } }
    fails_with("bad argument #1 to 'fit' (segment 2 has zero length: "
               .. "points 2 and 3 coincide)", spline.fit, dup)
    fails_with("segment 2 has zero length", spline.fit, dup,
               { param = "centripetal" })
    assert.is_truthy(spline.fit(dup, { param = "uniform" }))
  end)

  it("rejects knots that do not increase, or are too few", function()
    fails_with("opts.knots: knots must be strictly increasing: knot 3 (1) "
               .. "<= knot 2 (2)", spline.fit, PATH, { knots = { 0, 2, 1, 3 } })
    fails_with("knot 3 (2) <= knot 2 (2)", spline.fit, PATH,
               { knots = { 0, 2, 2, 3 } })
    fails_with("opts.knots has 3 knots, expected 4", spline.fit, PATH,
               { knots = { 0, 1, 2 } })
    fails_with("opts.knots[2]: number expected, got string", spline.fit,
               PATH, { knots = { 0, "1", 2, 3 } })
  end)

  it("rejects bad lengths", function()
    fails_with("opts.param has 2 lengths, expected 3", spline.fit, PATH,
               { param = { 1, 2 } })
    fails_with("opts.param: segment 2 has length -1: lengths must be "
               .. "positive and finite", spline.fit, PATH,
               { param = { 1, -1, 2 } })
    fails_with("opts.param: alpha must be a finite number >= 0 (got -0.5)",
               spline.fit, PATH, { param = -0.5 })
  end)

  it("rejects periodic ends on an open curve", function()
    fails_with("opts.ends: periodic ends need the last point equal to the "
               .. "first: point 4 differs from point 1 by 4 in coordinate 1",
               spline.fit, PATH, { ends = "periodic" })
    fails_with("periodic ends need at least 3 points", spline.fit,
               { 1, 1 }, { ends = "periodic" })
    fails_with("opts.ends[1]: this closes the curve, use opts.ends = "
               .. "'periodic'", spline.fit, PATH,
               { ends = { "periodic", "natural" } })
  end)

  it("rejects unknown names", function()
    fails_with("opts.ends[2]: unknown end condition 'relaxed'", spline.fit,
               PATH, { ends = { "natural", "relaxed" } })
    fails_with("unknown end condition 'clamped'", spline.fit, PATH,
               { ends = "clamped" })
    fails_with("opts.param: unknown parameterisation 'chordal'", spline.fit,
               PATH, { param = "chordal" })
    fails_with("opts.extrapolate: unknown mode 'wrap'", spline.fit, PATH,
               { extrapolate = "wrap" })
    fails_with("opts.ends has 1 elements, expected 2", spline.fit, PATH,
               { ends = { "natural" } })
  end)

  it("rejects a tangent or second derivative of the wrong dimension",
     function()
    fails_with("opts.ends[1].tangent has 3 coordinates, expected 2",
               spline.fit, PATH, { ends = { { tangent = { 1, 2, 3 } },
                                            "natural" } })
    fails_with("opts.ends[2].second: table of numbers expected, got number",
               spline.fit, PATH, { ends = { "natural", { second = 1 } } })
    fails_with("opts.ends[1].tangent has 2 coordinates, expected 1",
               spline.fit, { 1, 2, 3 }, { ends = { { tangent = { 1, 2 } },
                                                   "natural" } })
    fails_with("opts.ends[1]: coordinate 2 of the value is not finite",
               spline.fit, PATH, { ends = { { tangent = { 1, 0 / 0 } },
                                            "natural" } })
    fails_with("opts.ends[1]: unknown key 'tangnet' (did you mean "
               .. "'tangent'?)", spline.fit, PATH,
               { ends = { { tangnet = { 1, 0 } }, "natural" } })
    fails_with("opts.ends[1]: expected a field tangent, second or r",
               spline.fit, PATH, { ends = { {}, "natural" } })
  end)
end)

describe("scripted pieces that misbehave", function()
  local function param_returning(v)
    return function() return v end
  end

  it("rejects a parameterisation that returns a non-number, zero, a "
     .. "negative number or NaN", function()
    for _, v in ipairs { 0, -2, 0 / 0, math.huge } do
      fails_with("opts.param function returned " .. tostring(v)
                 .. " for segment 1, expected a positive finite number",
                 spline.fit, PATH, { param = param_returning(v) })
    end
    fails_with('opts.param function returned a string ("1") for segment 1',
               spline.fit, PATH, { param = param_returning("1") })
    fails_with("returned nil for segment 1", spline.fit, PATH,
               { param = param_returning(nil) })
  end)

  it("lets a parameterisation's own error through unchanged", function()
    local err = fails_with("boom in segment 2", spline.fit, PATH, {
      param = function(_, _, k)
        if k == 2 then error("boom in segment " .. k) end
        return 1
      end })
    assert.matches("errors_spec.lua", err)  -- the user's line, not ours
    local obj = {}
    local ok, e = pcall(spline.fit, PATH, { param = function() error(obj) end })
    assert.is_false(ok)
    assert.are.equal(obj, e)
  end)

  it("rejects an end function that returns garbage", function()
    fails_with("opts.ends[1] function returned nil, nil, nil; expected "
               .. "numbers a, b and a point r", spline.fit, PATH,
               { ends = { function() end, "natural" } })
    fails_with('opts.ends[2] function returned 1, a string ("x"), a table',
               spline.fit, PATH,
               { ends = { "natural", function() return 1, "x", {} end } })
    fails_with("opts.ends[2].r has 1 coordinates, expected 2", spline.fit,
               PATH, { ends = { "natural", function() return 1, 0, { 1 } end } })
    fails_with("opts.ends[1].r, coordinate 1: number expected, got string",
               spline.fit, PATH,
               { ends = { function() return 1, 0, { "a", 1 } end, "natural" } })
  end)

  it("rejects an end function whose row is singular", function()
    fails_with("opts.ends[1]: the row a P'_end + b P'_neighbour = r is "
               .. "singular (a = 0 and b = 0)", spline.fit, PATH,
               { ends = { function() return 0, 0, { 1, 1 } end, "natural" } })
    fails_with("opts.ends: the end conditions make the tangent system "
               .. "singular", spline.fit, { 0, 1 }, { ends = {
                 function() return 1, 1, 1 end, function() return 1, 1, 2 end } })
    fails_with("opts.ends[1]: the row's a = ", spline.fit,
               PATH, { ends = { function() return 0 / 0, 1, { 0, 0 } end,
                                "natural" } })
  end)

  it("lets an end function's error through, and recovers", function()
    fails_with("no ends today", spline.fit, PATH,
               { ends = { function() error("no ends today") end, "natural" } })
    assert.are.equal(4, #spline.fit(PATH))
  end)

  it("leaks nothing when user functions raise, again and again", function()
    local function boom() error("x") end
    collectgarbage("collect")
    local before = collectgarbage("count")
    for _ = 1, 2000 do
      pcall(spline.fit, PATH, { param = boom })
      pcall(spline.fit, PATH, { ends = { boom, "natural" } })
      pcall(spline.fit, { { 0, 0 }, { 0, 0 } })
    end
    collectgarbage("collect")
    assert.is_true(collectgarbage("count") - before < 64)  -- KiB
  end)
end)

describe("bad calls on a spline", function()
  local s = spline.fit(PATH)

  it("rejects a derivative order outside 1..3", function()
    fails_with("bad argument #2 to 'deriv' (order must be 1, 2 or 3, got 4)",
               function() return s:deriv(1, 4) end)
    fails_with("order must be 1, 2 or 3, got 0", function()
      return s:deriv(1, 0)
    end)
  end)

  it("rejects parameters that are not finite numbers", function()
    fails_with("bad argument #1 to 'eval' (number expected, got string)",
               function() return s:eval("x") end)
    fails_with("t is not finite", function() return s:eval(0 / 0) end)
    fails_with("bad argument #1 to 'eval' (ts[2]: number expected, got "
               .. "boolean)", function() return s:eval({ 1, true }) end)
  end)

  it("rejects a blend order outside 0..3 and bad u or h", function()
    fails_with("bad argument #3 to 'blend' (order must be 0..3, got 4)",
               spline.blend, 0.5, 1, 4)
    fails_with("order must be 0..3, got -1", spline.blend, 0.5, 1, -1)
    fails_with("h must be a positive finite number", spline.blend, 0.5, 0)
    fails_with("u is not finite", spline.blend, 0 / 0)
  end)

  it("rejects a method called on something that is not a spline", function()
    fails_with("spline expected, got table", function()
      return s.eval({}, 1)
    end)
    fails_with("spline expected, got no value", function()
      return s.knots()
    end)
    local fake = setmetatable({}, { __index = spline.methods })
    fails_with("spline expected, got table", function() return fake:dim() end)
  end)
end)
