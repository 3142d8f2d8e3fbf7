-- opts.tangents: every tangent rule over the one representation.
local spline = require "spline"
local support = require "support"
local near, pack, fails_with = support.near, support.pack, support.fails_with

-- SciPy 1.10.1 PchipInterpolator / Akima1DInterpolator tangents at the
-- data (tests/tools/scipy_local_rules.py).
local X = { 0.0, 1.0, 1.5, 3.0, 4.0, 4.5, 6.0, 7.5, 8.0, 10.0 }
local Y = { 0.0, 0.5, 0.5, 0.5, 2.0, 2.2, 1.0, 1.0, -1.0, 0.0 }
local PCHIP = { 0.8333333333333334, 0.0, 0.0, 0.0, 0.5934065934065939, 0.0,
                0.0, 0.0, 0.0, 1.5 }
local AKIMA = { 0.75, 0.0, 0.0, 0.0, 0.8888888888888892, -0.29473684210526296,
                -0.6153846153846154, -0.6037735849056605, -1.8823529411764706 }

local PATH = { { 0, 0 }, { 1, 2 }, { 3, 3 }, { 4, 1 }, { 6, 0 }, { 7, 2 } }

describe("opts.tangents", function()
  it("takes every rule the core describes, by its name, whole", function()
    local core = require "spline.core"
    local count = 0
    for name, info in pairs(core.rules) do
      if name ~= "given" then  -- given tangents are an array, not a name
        count = count + 1
        local o = { tangents = name, tension = 0.2 }
        local s = spline.fit(PATH, o)
        if name == "c2" then assert.is_nil(tostring(s):find("tangents="))
        else assert.matches("tangents=" .. name, tostring(s)) end
        assert.are.equal(info.own_ends, s:recipe().ends == nil)
        local back = spline.load(spline.dump(s))  -- the recipe knows it
        near({ back:eval(2.5) }, { s:eval(2.5) }, 0)
        s:set(3, { 3, 4 })                        -- an edit is a fresh fit
        local pts = s:points()
        near({ s:eval(2.5) }, { spline.fit(pts, o):eval(2.5) }, 0)
        assert.is_true(#PATH >= info.min_points)
      end
    end
    assert.are.equal(8, count)  -- c2, seven local rules
  end)

  it("finitediff: the mean of the two slopes at interior points", function()
    local lengths = { 1, 3, 1, 2, 0.5 }
    local s = spline.fit(PATH, { tangents = "finitediff", param = lengths })
    local t = s:tangents()
    for k = 2, #PATH - 1 do
      for j = 1, 2 do
        local a = (PATH[k][j] - PATH[k - 1][j]) / lengths[k - 1]
        local b = (PATH[k + 1][j] - PATH[k][j]) / lengths[k]
        near(t[k][j], 0.5 * (a + b), 1e-15)
      end
    end
    near({ s:deriv(0, 2) }, { 0, 0 }, 1e-13)  -- natural ends by default
  end)

  it("pchip and akima give SciPy's tangents for y(x)", function()
    local p = spline.fit(Y, { knots = X, tangents = "pchip" })
    local a = spline.fit(Y, { knots = X, tangents = "akima" })
    near(p:tangents(), PCHIP, 1e-13)
    local t = a:tangents()
    for i = 1, #AKIMA do near(t[i], AKIMA[i], 1e-13) end
    assert.matches("tangents=pchip", tostring(p))
  end)

  it("pchip never overshoots monotone data, where c2 does", function()
    local xs = { 0, 1, 2, 2.2, 4, 5 }
    local ys = { 0, 0, 1, 1, 1, 1 }  -- a step: animation-curve data
    local p = spline.fit(ys, { knots = xs, tangents = "pchip" })
    local c = spline.fit(ys, { knots = xs })
    local pmax, cmax = -math.huge, -math.huge
    for t = 0, 5, 0.001 do
      pmax = math.max(pmax, p:eval(t))
      cmax = math.max(cmax, c:eval(t))
    end
    assert.is_true(pmax <= 1 + 1e-15)
    assert.is_true(cmax > 1.005)  -- 1.0085: the C2 curve overshoots the step
  end)

  it("catmullrom: uniform tangents are (P_{k+1} - P_{k-1}) / 2", function()
    local s = spline.fit(PATH, { tangents = "catmullrom", param = "uniform" })
    local t = s:tangents()
    for k = 2, #PATH - 1 do
      near(t[k], { (PATH[k + 1][1] - PATH[k - 1][1]) / 2,
                   (PATH[k + 1][2] - PATH[k - 1][2]) / 2 }, 1e-15)
    end
  end)

  it("kb with zero tension, continuity and bias is catmullrom", function()
    local cr = spline.fit(PATH, { tangents = "catmullrom", param = "centripetal" })
    local kb = spline.fit(PATH, { tangents = "kb", param = "centripetal",
                                  tension = 0, continuity = 0, bias = 0 })
    near(kb:tangents(), cr:tangents(), 1e-15)
    local card = spline.fit(PATH, { tangents = "cardinal", tension = 0.5,
                                    param = "centripetal" })
    local a, b = card:tangents(), cr:tangents()
    for k = 2, #PATH - 1 do near(a[k], { 0.5 * b[k][1], 0.5 * b[k][2] }, 1e-15) end
  end)

  it("kb continuity splits arriving and leaving tangents", function()
    local s = spline.fit(PATH, { tangents = "kb", continuity = -0.5 })
    local out, arriving = s:tangents()
    assert.is_table(arriving)
    assert.is_true(math.abs(out[3][1] - arriving[3][1]) > 1e-3)
    local k = s:knots()  -- the curve is C0 but not C1 at P_3
    local e = 1e-7
    near(pack(s:eval(k[3] - e)), pack(s:eval(k[3] + e)), 1e-6)
    local d1, d2 = pack(s:deriv(k[3] - e)), pack(s:deriv(k[3] + e))
    assert.is_true(math.abs(d1[1] - d2[1]) > 1e-3)
  end)

  it("uses the end conditions where a rule needs end tangents", function()
    local s = spline.fit(PATH, { tangents = "catmullrom" })
    near(pack(s:deriv(0, 2)), { 0, 0 }, 1e-13)  -- natural by default
    local c = spline.fit(PATH, { tangents = "catmullrom",
                                 ends = { { tangent = { 1, 1 } }, "bessel" } })
    near(pack(c:deriv(0)), { 1, 1 }, 1e-15)
  end)

  it("works on closed curves for every rule", function()
    local loop = { { 0, 0 }, { 2, -1 }, { 4, 0 }, { 5, 2 }, { 3, 4 }, { 0, 3 },
                   { 0, 0 } }
    for _, rule in ipairs { "c2", "catmullrom", "cardinal", "kb", "akima",
                            "makima", "pchip" } do
      local s = spline.fit(loop, { tangents = rule, ends = "periodic",
                                   tension = 0.2 })
      local t0, t1 = s:domain()
      near(pack(s:deriv(t1 - 1e-9)), pack(s:deriv(t0)), 1e-6)
      near(pack(s:eval(t1 + 0.5)), pack(s:eval(t0 + 0.5)), 1e-12)
    end
  end)

  it("takes given tangents, and arriving ones", function()
    local s = spline.fit({ 0, 1, 0 }, { tangents = { 1, 0, -1 },
                                        tangents_in = { 1, 2, -1 },
                                        param = "uniform" })
    local out, arriving = s:tangents()
    assert.are.same({ 1, 0, -1 }, out)
    assert.are.same({ 1, 2, -1 }, arriving)
    near(s:deriv(1 - 1e-9), 2, 1e-7)
    near(s:deriv(1), 0, 1e-15)
  end)

  it("runs a scripted rule f(points, knots)", function()
    local seen
    local s = spline.fit(PATH, { tangents = function(points, knots)
      seen = { points, knots }
      local t = {}
      for i = 1, #points do t[i] = { 1, 0 } end
      return t
    end })
    assert.are.equal(PATH, seen[1])
    near(seen[2], s:knots(), 0)
    near(s:tangents()[4], { 1, 0 }, 0)
    assert.matches("tangents=function", tostring(s))
  end)
end)

describe("bad tangent options", function()
  it("rejects an unknown rule", function()
    fails_with("opts.tangents: unknown tangent rule 'bezier'", spline.fit,
               PATH, { tangents = "bezier" })
    fails_with("opts.tangents: rule name or array of tangents expected, got "
               .. "boolean", spline.fit, PATH, { tangents = true })
  end)

  it("akima and makima through two points: the straight line", function()
    for _, rule in ipairs { "akima", "makima", "pchip" } do
      local s = spline.fit({ { 0, 1 }, { 4, 3 } }, { tangents = rule })
      local len = math.sqrt(20)
      near(s:tangents(), { { 4 / len, 2 / len }, { 4 / len, 2 / len } }, 1e-15)
      near({ s:eval(len / 4) }, { 1, 1.5 }, 1e-15)
      near({ s:deriv(1, 2) }, { 0, 0 }, 1e-15)
    end
  end)

  it("rejects tension, continuity or bias that is not a finite number",
     function()
    fails_with("opts.tension must be a finite number", spline.fit, PATH,
               { tangents = "cardinal", tension = 0 / 0 })
    fails_with("opts.continuity must be a finite number (got inf)",
               spline.fit, PATH, { tangents = "kb", continuity = math.huge })
    fails_with("opts.bias: number expected, got string", spline.fit, PATH,
               { tangents = "kb", bias = "0.5" })
  end)

  it("rejects a scripted rule's wrong count, dimension or numbers",
     function()
    local function returning(t) return function() return t end end
    fails_with("opts.tangents function returned 2 tangents, expected 6",
               spline.fit, PATH, { tangents = returning { { 1, 0 }, { 1, 0 } } })
    fails_with("opts.tangents function returned nil, expected an array of 6 "
               .. "tangents", spline.fit, PATH, { tangents = returning(nil) })
    local t = {}
    for i = 1, 6 do t[i] = { 1, 0 } end
    t[4] = { 1, 0, 0 }
    fails_with("opts.tangents[4] has 3 coordinates, expected 2", spline.fit,
               PATH, { tangents = returning(t) })
    t[4] = { 1, "x" }
    fails_with("opts.tangents[4], coordinate 2: number expected, got string",
               spline.fit, PATH, { tangents = returning(t) })
    t[4] = { 1, 0 / 0 }
    fails_with("opts.tangents: given tangent 4, coordinate 2 is not finite",
               spline.fit, PATH, { tangents = returning(t) })
  end)

  it("rejects end conditions a rule cannot use", function()
    fails_with("opts.ends: the pchip rule makes its own end tangents",
               spline.fit, PATH, { tangents = "pchip", ends = "notaknot" })
    fails_with("anticyclic ends need the c2 rule (got kb)", spline.fit, PATH,
               { tangents = "kb", ends = "anticyclic" })
    fails_with("opts.ends[1]: a = 0 leaves P'_1 undetermined", spline.fit,
               PATH, { tangents = "catmullrom",
                       ends = { { a = 0, b = 1, r = { 0, 0 } }, "natural" } })
  end)
end)
