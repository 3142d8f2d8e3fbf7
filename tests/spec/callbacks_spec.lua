-- User functions that raise, return garbage or call the module again, at
-- any point of a scripted fit: the error reaches the caller, and the module
-- works afterwards.
local spline = require "spline"
local support = require "support"
local fails_with, near = support.fails_with, support.near

local PATH = { { 0, 0 }, { 1, 2 }, { 3, 3 }, { 4, 1 }, { 6, 0 }, { 7, 2 } }

local function chord(p, q) return math.sqrt((q[1] - p[1]) ^ 2 + (q[2] - p[2]) ^ 2) end

-- A parameterisation that misbehaves at its k-th call.
local function param_failing_at(k, how)
  local calls = 0
  return function(p, q)
    calls = calls + 1
    if calls == k then
      if how == "raise" then error("raised at call " .. k) end
      if how == "garbage" then return { "not", "a", "length" } end
    end
    return chord(p, q)
  end
end

describe("scripted functions that misbehave", function()
  local reference = spline.fit(PATH)

  it("raise at any call: the error reaches the caller", function()
    for k = 1, #PATH - 1 do
      fails_with("raised at call " .. k, spline.fit, PATH,
                 { param = param_failing_at(k, "raise") })
      fails_with("opts.param function returned a table for", spline.fit, PATH,
                 { param = param_failing_at(k, "garbage") })
    end
    for _, side in ipairs { "first", "last" } do
      fails_with("end raised on the " .. side, spline.fit, PATH, { ends = {
        function(s) if s == side then error("end raised on the " .. s) end
          return 1, 0, { 0, 0 } end,
        function(s) if s == side then error("end raised on the " .. s) end
          return 1, 0, { 0, 0 } end } })
    end
    fails_with("rule raised", spline.fit, PATH,
               { tangents = function() error("rule raised") end })
    -- afterwards, everything works and gives the same curve
    near({ spline.fit(PATH):eval(2.5) }, { reference:eval(2.5) }, 0)
  end)

  it("may call the module again from inside a fit", function()
    local inner = {}
    local s = spline.fit(PATH, {
      param = function(p, q, k)
        -- a whole fit, evaluation and edit inside the callback
        local t = spline.fit({ p, q }, { param = "uniform" })
        inner[k] = t:eval(0.5)
        t:append({ q[1] + 1, q[2] })
        return chord(p, q)
      end,
      ends = { function(side, points, lengths)
        local y = spline.fit(lengths, { param = "uniform", tangents = "pchip" })
        assert(#y == #lengths)
        return 2, 1, { 3 * (points[2][1] - points[1][1]) / lengths[1],
                       3 * (points[2][2] - points[1][2]) / lengths[1] }
      end, "natural" },
    })
    assert.are.equal(#PATH - 1, #inner)
    near({ s:eval(2.5) }, { reference:eval(2.5) }, 1e-12)
  end)

  it("may raise from an edit of a scripted fit, leaving the spline as it was",
     function()
    local fail = false
    local s = spline.fit(PATH, { param = function(p, q)
      if fail then error("not now") end
      return chord(p, q)
    end })
    local before = s:points()
    fail = true
    fails_with("not now", function() return s:set(2, { 1, 1 }) end)
    assert.are.same(before, s:points())
    fail = false
    s:set(2, { 1, 1 })
    assert.are.same({ 1, 1 }, s:points()[2])
  end)

  it("survive a thousand failures without growing memory", function()
    local boom = function() error("x") end
    collectgarbage("collect")
    local before = collectgarbage("count")
    for _ = 1, 1000 do
      pcall(spline.fit, PATH, { tangents = boom })
      pcall(spline.fit, PATH, { param = param_failing_at(3, "garbage") })
    end
    collectgarbage("collect")
    assert.is_true(collectgarbage("count") - before < 64)
  end)
end)
