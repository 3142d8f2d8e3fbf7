-- Option tables are read as Lua reads tables: through __index, so that
-- setmetatable(opts, { __index = defaults }) gives defaults, and an error
-- raised there reaches the caller; the unknown-key check still runs over
-- the table's own keys. Points and number arrays stay raw.
local spline = require "spline"
local support = require "support"
local near, fails_with = support.near, support.fails_with

local PATH = { { 0, 0 }, { 1, 2 }, { 3, 3 }, { 4, 1 }, { 6, 0 } }

local function with_defaults(own, defaults)
  return setmetatable(own, { __index = defaults })
end

describe("options with __index", function()
  it("take their defaults from it, in C and in the Lua layer", function()
    local a = spline.fit(PATH, with_defaults({}, { param = "uniform",
                                                  tangents = "pchip" }))
    local b = spline.fit(PATH, { param = "uniform", tangents = "pchip" })
    near(a:knots(), b:knots(), 0)
    near({ a:eval(2.5) }, { b:eval(2.5) }, 0)
    -- own keys win over the defaults
    local c = spline.fit(PATH, with_defaults({ param = "chord" },
                                             { param = "uniform" }))
    near(c:knots(), spline.fit(PATH):knots(), 0)
    -- a scripted default runs in the Lua layer, and stays for edits
    local d = spline.fit(PATH, with_defaults({}, {
      param = function() return 2 end }))
    near(d:knots(), { 0, 2, 4, 6, 8 }, 0)
    d:set(2, { 1, 1 })
    near(d:knots(), { 0, 2, 4, 6, 8 }, 0)
  end)

  it("apply to smoothing and to the methods' options", function()
    local a = spline.smooth(PATH, with_defaults({}, { lambda = 0.5 }))
    local b = spline.smooth(PATH, { lambda = 0.5 })
    near({ a:eval(3) }, { b:eval(3) }, 0)
    local s = spline.fit({ { 0, 0, 0 }, { 1, 1, 0 }, { 2, 0, 1 }, { 3, 1, 1 } })
    local f = s:frames(5, with_defaults({}, { up = { 0, 0, 1 } }))
    local g = s:frames(5, { up = { 0, 0, 1 } })
    near(f[3].normal, g[3].normal, 0)
  end)

  it("check only the table's own keys", function()
    local e = fails_with("unknown option 'parm' (did you mean 'param'?)",
                         spline.fit, PATH,
                         with_defaults({ parm = "uniform" }, {}))
    assert.are.equal("parm", e.field)
    -- a default the options do not know is never read, so never refused
    spline.fit(PATH, with_defaults({}, { bogus = 1 }))
  end)

  it("let an error raised in __index reach the caller as it was", function()
    local obj = {}
    local raising = setmetatable({}, { __index = function() error(obj) end })
    for _, call in ipairs {
      function() return spline.fit(PATH, raising) end,
      function() return spline.smooth(PATH, raising) end,
      function() return spline.fit(PATH):closest({ 1, 1 }, raising) end,
    } do
      local ok, e = pcall(call)
      assert.is_false(ok)
      assert.are.equal(obj, e)
    end
    local ok, e = pcall(spline.fit, PATH, setmetatable({}, {
      __index = function(_, k) error("no " .. k, 0) end }))
    assert.is_false(ok)
    assert.are.equal("no param", e)
  end)

  it("leave the points raw", function()
    local pts = setmetatable({ { 0, 0 }, { 1, 1 } },
                             { __index = function() error("read") end })
    assert.are.equal(2, #spline.fit(pts))
  end)
end)
