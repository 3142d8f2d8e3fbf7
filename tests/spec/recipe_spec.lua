-- s:recipe(), spline.dump and spline.load: the construction recipe, as a
-- table and as text, gives back the same curve; untrusted text is parsed,
-- never run.
local spline = require "spline"
local support = require "support"
local fails_with = support.fails_with

local PATH = { { 0, 0 }, { 1, 2 }, { 3, 3 }, { 4, 1 }, { 6, 0 } }
local LOOP = { { 0, 0 }, { 2, -1 }, { 4, 0 }, { 3, 2 }, { 0, 0 } }

local OPTIONS = {
  { PATH, {} },
  { PATH, { param = "centripetal", ends = { "notaknot", { second = { 1, 0 } } } } },
  { PATH, { param = 0.3, ends = { "bessel", { tangent = { 1, 1 } } },
            extrapolate = "clamp" } },
  { PATH, { tangents = "kb", tension = 0.1, continuity = -0.4, bias = 0.2 } },
  { PATH, { param = function(p, q) return 1 + math.abs(q[2] - p[2]) end,
            tangents = "pchip" } },
  { PATH, { tangents = function(points)
      local t = {}
      for i = 1, #points do t[i] = { 1, i } end
      return t
    end } },
  { LOOP, { ends = "periodic", tangents = "catmullrom" } },
  { LOOP, { ends = "anticyclic" } },
  { { 1, 3, 2, 5 }, { knots = { 0, 1, 1.5, 4 }, ends = "notaknot" } },
}

local function same(a, b)
  assert.are.same(a:knots(), b:knots())
  assert.are.same(a:points(), b:points())
  assert.are.same({ a:tangents() }, { b:tangents() })
  local t0, t1 = a:domain()
  for i = -2, 12 do
    local t = t0 + (t1 - t0) * i / 10
    assert.are.same({ a:eval(t) }, { b:eval(t) })
  end
end

describe("the recipe", function()
  for i, case in ipairs(OPTIONS) do
    it("rebuilds the same curve, as a table and as text, options " .. i,
       function()
      local s = spline.fit(case[1], case[2])
      local r = s:recipe()
      same(spline.fit(r.points, r), s)
      local text = spline.dump(s)
      assert.matches("^spline%-recipe 1\n", text)
      same(spline.load(text), s)
      assert.are.equal(text, spline.dump(spline.load(text)))
    end)
  end

  it("follows edits", function()
    local s = spline.fit(PATH, { tangents = "catmullrom" })
    s:insert(3, { 2, 2.5 }):remove(1)
    same(spline.load(spline.dump(s)), s)
  end)

  it("rejects malformed text, naming the line", function()
    local good = spline.dump(spline.fit(PATH))
    fails_with("spline.load: line 1: not a spline recipe", spline.load, "hello")
    fails_with("line 1: version 2 is not 1", spline.load,
               (good:gsub("spline%-recipe 1", "spline-recipe 2")))
    fails_with("line 3: unknown param 'cord'", spline.load,
               (good:gsub("param chord", "param cord")))
    fails_with("unknown keyword 'print(1)'", spline.load,
               good .. "print(1)\n")
    fails_with("line 12: expected 2 numbers, got 1", spline.load,
               (good:gsub("\n1 2\n", "\n1\n")))
    fails_with("'1e9999x' is not a number", spline.load,
               (good:gsub("\n1 2\n", "\n1e9999x 2\n")))
    fails_with("no points", spline.load, "spline-recipe 1\ndim 2\n")
    fails_with("bad argument #1 to 'load' (string expected, got nil)",
               spline.load)
    -- a recipe that parses but describes a bad spline fails as fit would
    fails_with("segment 1 has zero length", spline.load,
               (good:gsub("\n1 2\n", "\n0 0\n")))
  end)

  it("never runs code from the text", function()
    _G.__pwned = nil
    local evil = "spline-recipe 1\ndim 1\npoints 2\n0\n1;__pwned=true\n"
    fails_with("is not a number", spline.load, evil)
    local sneaky = "spline-recipe 1\ndim 1\nparam ]] __pwned = true --[[\n"
    fails_with("unknown param", spline.load, sneaky)
    assert.is_nil(_G.__pwned)
  end)
end)
