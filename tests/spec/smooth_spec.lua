-- spline.smooth: smoothing splines of measured points.
local spline = require "spline"
local support = require "support"
local near, pack, fails_with = support.near, support.pack, support.fails_with

-- SciPy 1.10 make_smoothing_spline on one weighted data set
-- (tests/tools/scipy_smoothing.py).
local REF = require "scipy_smooth"

-- A noisy trail: a circle arc with deterministic jitter.
local function trail(m, jitter)
  local pts = {}
  for i = 0, m - 1 do
    local t = 3 * i / (m - 1)
    pts[#pts + 1] = { 5 * math.cos(t) + jitter * math.sin(17.3 * i),
                      5 * math.sin(t) + jitter * math.cos(11.1 * i) }
  end
  return pts
end

local function ones(n, v)
  local w = {}
  for i = 1, n do w[i] = v or 1 end
  return w
end

describe("spline.smooth", function()
  it("equals SciPy's make_smoothing_spline at the same lambda", function()
    local s = spline.smooth(REF.y, { knots = REF.x, weights = REF.w,
                                     lambda = REF.lambda })
    local scale = 0
    for _, y in ipairs(REF.y) do scale = math.max(scale, math.abs(y)) end
    for i, t in ipairs(REF.ts) do
      near(s:eval(t), REF.value[i], 1e-9 * scale)
      near(s:deriv(t), REF.deriv[i], 1e-9 * scale)
    end
    local r = s:smoothing()
    assert.are.equal(REF.lambda, r.lambda)
    assert.is_true(r.dof > 2 and r.dof < #REF.x)
  end)

  it("chooses lambda by GCV when none is given, and reports it", function()
    local s = spline.smooth(trail(60, 0.2))
    local r = s:smoothing()
    assert.is_true(r.lambda > 0 and r.lambda < math.huge)
    assert.is_true(r.dof > 2 and r.dof < 60)
    assert.is_true(r.gcv > 0 and r.residual > 0)
    -- a minimum: GCV at other lambdas is not lower
    for _, f in ipairs { 0.5, 2 } do
      local o = spline.smooth(trail(60, 0.2), { lambda = r.lambda * f })
      assert.is_true(o:smoothing().gcv >= r.gcv * (1 - 1e-12))
    end
    -- the copy is the caller's
    r.lambda = 0
    assert.is_true(s:smoothing().lambda > 0)
  end)

  it("meets a residual target", function()
    local pts = trail(40, 0.1)
    local at = spline.smooth(pts, { lambda = 0.5 }):smoothing()
    local s = spline.smooth(pts, { residual = at.residual })
    near(s:smoothing().residual, at.residual, 1e-9 * at.residual)
    near(s:smoothing().lambda, 0.5, 1e-6)
    assert.are.equal(0, spline.smooth(pts, { residual = 0 }):smoothing().lambda)
  end)

  it("interpolates at lambda = 0: the fit of the same points", function()
    local pts = trail(25, 0.3)
    local s = spline.smooth(pts, { lambda = 0 })
    local f = spline.fit(pts)
    assert.are.same(f:knots(), s:knots())
    assert.are.same(f:points(), s:points())
    assert.are.same(f:tangents(), s:tangents())
    local r = s:smoothing()
    assert.are.equal(25, r.dof)
    assert.are.equal(0, r.residual)
    assert.is_true(r.gcv ~= r.gcv)  -- NaN: 0 / 0
  end)

  it("is the weighted least-squares line as lambda grows", function()
    local xs, ys, ws = {}, {}, {}
    for i = 1, 20 do
      xs[i], ys[i], ws[i] = i, math.sin(i), 1 + (i % 3)
    end
    local sw, sx, sy, sxx, sxy = 0, 0, 0, 0, 0
    for i = 1, 20 do
      sw, sx, sy = sw + ws[i], sx + ws[i] * xs[i], sy + ws[i] * ys[i]
    end
    for i = 1, 20 do
      local u = xs[i] - sx / sw
      sxx, sxy = sxx + ws[i] * u * u, sxy + ws[i] * u * (ys[i] - sy / sw)
    end
    local b = sxy / sxx
    local a = sy / sw - b * sx / sw
    local s = spline.smooth(ys, { knots = xs, weights = ws, lambda = 1e30 })
    for t = 1, 20, 0.25 do near(s:eval(t), a + b * t, 1e-12) end
    near(s:smoothing().dof, 2, 1e-12)
  end)

  it("smooths closed curves, whatever point comes first", function()
    local pts = trail(30, 0.2)
    for i = 1, #pts do  -- a whole circle
      local t = 2 * math.pi * (i - 1) / #pts
      pts[i] = { 5 * math.cos(t) + pts[i][1] - 5 * math.cos(3 * (i - 1) / 29),
                 5 * math.sin(t) + pts[i][2] - 5 * math.sin(3 * (i - 1) / 29) }
    end
    local function closed(from)
      local c = {}
      for i = 0, #pts - 1 do c[#c + 1] = pts[(from + i - 1) % #pts + 1] end
      c[#c + 1] = c[1]
      return c
    end
    local a = spline.smooth(closed(1), { ends = "periodic", lambda = 0.05 })
    local b = spline.smooth(closed(8), { ends = "periodic", lambda = 0.05 })
    assert.is_true(a:closed())
    local pa, pb = a:points(), b:points()
    for i = 1, #pts do near(pb[i], pa[(i + 6) % #pts + 1], 1e-12) end
    near(b:smoothing().dof, a:smoothing().dof, 1e-12)
    local shift = a:knots()[8]
    near(pack(b:eval(1.0)), pack(a:eval(1.0 + shift)), 1e-11)
  end)

  it("smooths each coordinate alike", function()
    local pts = trail(30, 0.2)
    local knots = spline.fit(pts):knots()
    local s = spline.smooth(pts, { knots = knots, lambda = 0.1 })
    for j = 1, 2 do
      local c = {}
      for i = 1, #pts do c[i] = pts[i][j] end
      local one = spline.smooth(c, { knots = knots, lambda = 0.1 })
      for t = 0, knots[#knots], 0.37 do
        near(select(j, s:eval(t)), one:eval(t), 1e-12)
      end
    end
  end)

  it("takes the fit's parameterisations and extrapolation", function()
    local pts = trail(20, 0.2)
    assert.are.same(spline.fit(pts):knots(),
                    spline.smooth(pts, { lambda = 1 }):knots())
    assert.are.same(spline.fit(pts, { param = "centripetal" }):knots(),
                    spline.smooth(pts, { param = "centripetal", lambda = 1 })
                      :knots())
    local s = spline.smooth(pts, { param = function(p, q, k) return k end,
                                   lambda = 1 })
    assert.are.equal(2, s:knots()[3] - s:knots()[2])
    s = spline.smooth(pts, { param = "manhattan", lambda = 1 })  -- a preset
    near(s:knots()[2], math.abs(pts[2][1] - pts[1][1])
                       + math.abs(pts[2][2] - pts[1][2]), 1e-15)
    s = spline.smooth(pts, { lambda = 1, extrapolate = "clamp" })
    local _, t1 = s:domain()
    assert.are.same(pack(s:eval(t1)), pack(s:eval(t1 + 5)))
  end)

  it("gives an ordinary spline: recipe, dump, geometry, edits", function()
    local pts = trail(30, 0.2)
    local s = spline.smooth(pts, { lambda = 0.2 })
    local r = s:recipe()
    local again = spline.fit(r.points, r)
    assert.are.same(s:tangents(), again:tangents())
    local back = spline.load(spline.dump(s))
    near(pack(back:eval(2.5)), pack(s:eval(2.5)), 0)
    assert.is_nil(back:smoothing())  -- a fit of the smoothed points
    assert.is_true(s:length() > 0)
    assert.is_nil(spline.fit(pts):smoothing())
    s:set(3, { 1, 1 })  -- an edit: the interpolating spline of edited points
    assert.is_nil(s:smoothing())
    local t = spline.smooth(pts, { lambda = 0.2 })
    local _, t1 = t:domain()  -- the knots are the data's: a new point needs one
    t:append({ 0, 6 }, { knot = t1 + 1 })
    assert.is_nil(t:smoothing())
  end)

  it("treats a point of weight 0 as a knot only", function()
    local pts = trail(20, 0.2)
    local w = ones(20)
    w[5] = 0
    local s = spline.smooth(pts, { weights = w, lambda = 0.1 })
    local moved = {}
    for i, p in ipairs(pts) do moved[i] = { p[1], p[2] } end
    moved[5] = { 100, -100 }  -- its value does not matter
    local t = spline.smooth(moved, { weights = w, lambda = 0.1,
                                     knots = s:knots() })
    near(pack(t:eval(4.2)), pack(s:eval(4.2)), 1e-12)
  end)
end)

-- Measured data with repeated x (tests/data/, sources named there) and
-- their 45-digit references (tests/tools/tied_smoothing.py).
local TIED = require "tied_smooth"

local function measured(file)
  local x, y = {}, {}
  for line in io.lines("tests/data/" .. file) do
    local a, b = line:match("^([%d.]+),([-%d.]+)$")
    if a then
      x[#x + 1], y[#y + 1] = tonumber(a), tonumber(b)
    end
  end
  return x, y
end

describe("spline.smooth of repeated knots", function()
  local X = { 0, 1, 1, 2, 3, 3, 3, 4, 5, 6 }
  local V = { 0.1, 1.0, 1.4, 0.5, 2.0, 2.2, 1.7, 1.1, 0.4, 0.9 }

  it("equals the smoothing of the means with the summed weights", function()
    local s = spline.smooth(V, { knots = X, lambda = 0.3 })
    local p = spline.smooth({ 0.1, 1.2, 0.5, 5.9 / 3, 1.1, 0.4, 0.9 },
                            { knots = { 0, 1, 2, 3, 4, 5, 6 }, lambda = 0.3,
                              weights = { 1, 2, 1, 3, 1, 1, 1 } })
    assert.are.equal(7, #s)
    assert.are.same({ 0, 1, 2, 3, 4, 5, 6 }, s:knots())
    for t = 0, 6, 0.25 do near(s:eval(t), p:eval(t), 1e-13) end
    near(s:smoothing().dof, p:smoothing().dof, 1e-12)
    -- the residual over every observation: the means' plus the spread
    near(s:smoothing().residual, p:smoothing().residual + 0.08 + 0.38 / 3,
         1e-12)
    local r = 0
    for i = 1, #X do r = r + (V[i] - s:eval(X[i])) ^ 2 end
    near(s:smoothing().residual, r, 1e-12)
    -- GCV over the 10 observations
    local d = s:smoothing().dof
    near(s:smoothing().gcv, 10 * r / (10 - d) ^ 2, 1e-12)
  end)

  it("pools knots within the tie tolerance", function()
    local xn = { 0, 1, 1 + 1e-10, 2, 3, 3 + 1e-10, 3 + 2e-10, 4, 5, 6 }
    assert.are.equal(10, #spline.smooth(V, { knots = xn, lambda = 0.3 }))
    local s = spline.smooth(V, { knots = xn, lambda = 0.3,
                                 tie_tolerance = 1e-9 })
    local p = spline.smooth(V, { knots = X, lambda = 0.3 })
    assert.are.same(p:knots(), s:knots())
    for t = 0, 6, 0.5 do near(s:eval(t), p:eval(t), 1e-13) end
  end)

  it("meets a dof target, and reports its criterion", function()
    for _, k in ipairs { 2.5, 4, 6.5 } do
      local r = spline.smooth(V, { knots = X, dof = k }):smoothing()
      near(r.dof, k, 1e-9)
      assert.are.equal("dof", r.criterion)
    end
    local r = spline.smooth(V, { knots = X, dof = 7 }):smoothing()
    assert.are.equal(0, r.lambda)
    assert.are.equal("gcv", spline.smooth(V, { knots = X }):smoothing()
                              .criterion)
    assert.are.equal("lambda", spline.smooth(V, { knots = X, lambda = 1 })
                                 :smoothing().criterion)
  end)

  it("takes CV as its criterion: leave-one-out over observations", function()
    local s = spline.smooth(V, { knots = X, criterion = "cv" })
    local r = s:smoothing()
    assert.are.equal("cv", r.criterion)
    -- CV is the sum of the residuals of the smoothings without each point
    local cv = 0
    for i = 1, #X do
      local w = ones(#X)
      w[i] = 0
      local o = spline.smooth(V, { knots = X, lambda = r.lambda, weights = w })
      cv = cv + (V[i] - o:eval(X[i])) ^ 2
    end
    near(r.cv / cv, 1, 1e-9)
    for _, f in ipairs { 0.9, 1.1 } do  -- and a minimum
      local o = spline.smooth(V, { knots = X, lambda = r.lambda * f })
      assert.is_true(o:smoothing().cv >= r.cv)
    end
  end)

  for name, c in pairs(TIED) do
    it("smooths the " .. name .. " data as the 45-digit reference", function()
      local x, y = measured(c.file)
      assert.are.equal(c.n, #x)
      local r = spline.smooth(y, { knots = x, lambda = c.lambda }):smoothing()
      near(r.dof, c.dof, 1e-11)
      near(r.gcv / c.gcv, 1, 1e-11)
      near(r.cv / c.cv, 1, 1e-11)
      near(r.residual / c.residual, 1, 1e-11)
      local s = spline.smooth(y, { knots = x, dof = c.dof_target })
      assert.are.equal(c.m, #s)
      near(s:smoothing().dof, c.dof_target, 1e-9)
      near(s:smoothing().lambda / c.dof_lambda, 1, 1e-8)
      r = spline.smooth(y, { knots = x, criterion = "cv" }):smoothing()
      assert.is_true(r.cv <= c.cv_min * (1 + 1e-10))
      near(r.lambda / c.cv_lambda, 1, 2e-3)
    end)
  end

  it("is refused by spline.fit, which says that smooth takes them", function()
    fails_with("bad argument #2 to 'fit' (opts.knots: knots must be strictly "
               .. "increasing: knot 3 (1) <= knot 2 (1) (spline.smooth takes "
               .. "repeated knots))", spline.fit, V, { knots = X })
  end)
end)

describe("spline.smooth of repeated points", function()
  -- 2-D readings at 6 distinct positions, position 2 read twice and
  -- position 5 three times: chord-like parameter values repeat
  local D = { { 1, 0 }, { 0.8, 0.7 }, { 0.2, 1.0 }, { -0.5, 0.6 },
              { -0.9, -0.1 }, { -0.3, -0.8 } }
  local OF = { 1, 2, 2, 3, 4, 5, 5, 5, 6 }
  local P, COUNT = {}, { 1, 2, 1, 1, 3, 1 }
  for i, j in ipairs(OF) do P[i] = { D[j][1], D[j][2] } end

  -- the knots the parameterisation implies: the distinct points' (their
  -- fit's, the same chords), each repeated as its point is
  local function implied(opts)
    local kd = spline.fit(D, opts):knots()
    local k = {}
    for i, j in ipairs(OF) do k[i] = kd[j] end
    return k, kd
  end

  local function same(s, t, tol)
    assert.are.equal(#t, #s)
    near(s:knots(), t:knots(), tol)
    local a, b = s:points(), t:points()
    for i = 1, #s do near(a[i], b[i], tol) end
  end

  for _, param in ipairs { "chord", "centripetal" } do
    it("pools " .. param .. " parameter values that repeat", function()
      local k, kd = implied { param = param }
      for _, o in ipairs { { lambda = 0.05 }, {}, { criterion = "cv" } } do
        o.param = param
        local s = spline.smooth(P, o)
        o.param, o.knots = nil, k
        local t = spline.smooth(P, o)
        same(s, t, 0)
        local a, b = s:smoothing(), t:smoothing()
        for _, f in ipairs { "lambda", "gcv", "cv", "dof", "residual" } do
          assert.are.equal(b[f], a[f])
        end
        -- the pooled points with the runs' counts as weights, at its lambda
        local u = spline.smooth(D, { knots = kd, weights = COUNT,
                                     lambda = a.lambda })
        same(s, u, 1e-12)
        near(a.dof, u:smoothing().dof, 1e-11)
      end
    end)
  end

  it("pools the observations of lengths that are 0", function()
    local len = { 0.5, 0, 1.25, 0.75, 2, 0, 0, 1 }
    local k, kd = { 0 }, { 0 }
    for i, h in ipairs(len) do
      k[i + 1] = k[i] + h
      if h ~= 0 then kd[#kd + 1] = k[i + 1] end
    end
    local s = spline.smooth(P, { param = len })
    local t = spline.smooth(P, { knots = k })
    same(s, t, 0)
    assert.are.equal(t:smoothing().gcv, s:smoothing().gcv)
    local u = spline.smooth(D, { knots = kd, weights = COUNT,
                                 lambda = s:smoothing().lambda })
    same(s, u, 1e-12)
  end)

  it("is refused by spline.fit as a zero-length segment", function()
    fails_with("bad argument #1 to 'fit' (segment 2 has zero length: points "
               .. "2 and 3 coincide)", spline.fit, P)
    fails_with("segment 2 has zero length", spline.fit, P,
               { param = "centripetal" })
    fails_with("segment 2 has length 0: lengths must be positive",
               spline.fit, P, { param = { 0.5, 0, 1, 1, 1, 0, 0, 1 } })
  end)

  it("needs more than one parameter value", function()
    local same_pts = { { 1, 2 }, { 1, 2 }, { 1, 2 }, { 1, 2 } }
    fails_with("(every segment has zero length (the points all coincide): "
               .. "the 4 points share one parameter value)", spline.smooth,
               same_pts)
    fails_with("every segment has zero length (the lengths are all 0)",
               spline.smooth, same_pts, { param = { 0, 0, 0 } })
    -- uniform parameter values never repeat: the points' constant
    near(pack(spline.smooth(same_pts, { param = "uniform" }):eval(1.5)),
         { 1, 2 }, 1e-14)
  end)
end)

describe("bad input to spline.smooth", function()
  local PTS = trail(10, 0.1)
  local X = { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9 }
  local Y = { 1, 2, 0, 1, 3, 2, 2, 1, 0, 1 }

  it("names an unknown option, and the one it may mean", function()
    fails_with("bad argument #2 to 'smooth' (unknown option 'lamda' "
               .. "(did you mean 'lambda'?))", spline.smooth, PTS,
               { lamda = 1 })
    fails_with("unknown option 'weight' (did you mean 'weights'?)",
               spline.smooth, PTS, { weight = ones(10) })
    fails_with("unknown option 'tangents' (known: criterion, dof, ends, "
               .. "extrapolate, knots, lambda, param, residual, "
               .. "tie_tolerance, weights)", spline.smooth, PTS,
               { tangents = "pchip" })
    fails_with("unknown option [1] (keys are names: criterion, dof, ends, ",
               spline.smooth, PTS, { 0.5 })
  end)

  it("rejects knots that decrease", function()
    fails_with("bad argument #2 to 'smooth' (opts.knots: knots must be "
               .. "nondecreasing: knot 4 (1.5) < knot 3 (2))",
               spline.smooth, Y,
               { knots = { 0, 1, 2, 1.5, 4, 5, 6, 7, 8, 9 } })
  end)

  it("rejects a bad dof, criterion or tie tolerance", function()
    local x = { 0, 1, 1, 2, 3, 3, 4, 5, 6, 7 }
    local K = { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9 }
    fails_with("bad argument #2 to 'smooth' (opts.dof must be above 2 and "
               .. "at most 8, the distinct knots of nonzero weight (got 8.5))",
               spline.smooth, Y, { knots = x, dof = 8.5 })
    fails_with("opts.dof must be above 2 and at most 10", spline.smooth, Y,
               { knots = K, dof = 2 })
    fails_with("opts.dof must be a finite number >= 0 (got inf)",
               spline.smooth, Y, { knots = K, dof = math.huge })
    fails_with("opts.dof: number expected, got string", spline.smooth, Y,
               { knots = K, dof = "5" })
    fails_with("opts.lambda and opts.dof exclude each other", spline.smooth,
               Y, { knots = K, dof = 5, lambda = 1 })
    fails_with("opts.residual and opts.dof exclude each other",
               spline.smooth, Y, { knots = K, dof = 5, residual = 1 })
    fails_with("opts.criterion: unknown criterion 'aic' (gcv or cv)",
               spline.smooth, Y, { knots = K, criterion = "aic" })
    fails_with("opts.criterion: unknown criterion number (gcv or cv)",
               spline.smooth, Y, { knots = K, criterion = 1 })
    fails_with("opts.criterion and opts.dof exclude each other (the "
               .. "criterion chooses lambda)", spline.smooth, Y,
               { knots = K, criterion = "cv", dof = 4 })
    fails_with("opts.criterion and opts.lambda exclude each other",
               spline.smooth, Y, { knots = K, criterion = "gcv", lambda = 4 })
    fails_with("opts.tie_tolerance must be a finite number >= 0 (got -1)",
               spline.smooth, Y, { knots = x, tie_tolerance = -1 })
    fails_with("opts.tie_tolerance must be a finite number >= 0 (got inf)",
               spline.smooth, Y, { knots = K, tie_tolerance = math.huge })
    fails_with("smoothing needs at least 3 distinct knots with a nonzero "
               .. "weight (got 2)", spline.smooth, { 1, 2, 3, 4 },
               { knots = { 0, 0, 1, 1 } })
  end)

  it("rejects bad weights", function()
    local w = ones(10)
    w[4] = -2
    fails_with("bad argument #2 to 'smooth' (opts.weights[4] is negative "
               .. "(-2))", spline.smooth, Y, { knots = X, weights = w })
    w[4] = 0 / 0
    fails_with("opts.weights[4] is not finite", spline.smooth, Y,
               { knots = X, weights = w })
    w[4] = math.huge
    fails_with("opts.weights[4] is not finite (inf)", spline.smooth, Y,
               { knots = X, weights = w })
    w[4] = 1e-20
    fails_with("opts.weights[4] (1e-20) is below 1e-16 times the largest (1): "
               .. "give 0 to leave a point out", spline.smooth, Y,
               { knots = X, weights = w })
    fails_with("opts.weights: all weights are 0", spline.smooth, Y,
               { knots = X, weights = ones(10, 0) })
    w = ones(10, 0)
    w[2], w[9] = 1, 1
    fails_with("opts.weights: smoothing needs at least 3 points with a "
               .. "nonzero weight (got 2)", spline.smooth, Y,
               { knots = X, weights = w })
    fails_with("opts.weights has 3 weights, expected 10", spline.smooth, Y,
               { knots = X, weights = { 1, 1, 1 } })
    fails_with("opts.weights[2]: number expected, got string", spline.smooth,
               Y, { knots = X, weights = { 1, "1", 1, 1, 1, 1, 1, 1, 1, 1 } })
    fails_with("opts.weights: array of numbers expected, got number",
               spline.smooth, Y, { knots = X, weights = 1 })
  end)

  it("needs 3 points", function()
    fails_with("bad argument #1 to 'smooth' (smoothing needs at least 3 "
               .. "points with a nonzero weight (got 2))", spline.smooth,
               { 1, 2 }, { knots = { 0, 1 } })
  end)

  it("rejects a bad lambda or residual", function()
    fails_with("bad argument #2 to 'smooth' (opts.lambda must be a finite "
               .. "number >= 0 (got -1))", spline.smooth, PTS, { lambda = -1 })
    fails_with("opts.lambda must be a finite number >= 0 (got",
               spline.smooth, PTS, { lambda = 0 / 0 })
    fails_with("opts.lambda must be a finite number >= 0 (got inf)",
               spline.smooth, PTS, { lambda = math.huge })
    fails_with("opts.lambda: number expected, got string", spline.smooth,
               PTS, { lambda = "1" })
    fails_with("opts.residual must be a finite number >= 0 (got -0.5)",
               spline.smooth, PTS, { residual = -0.5 })
    fails_with("opts.residual 1e+06 is above", spline.smooth, PTS,
               { residual = 1e6 })
    fails_with("opts.lambda and opts.residual exclude each other",
               spline.smooth, PTS, { lambda = 1, residual = 1 })
  end)

  it("takes natural or periodic ends only", function()
    fails_with("opts.ends: smoothing takes 'natural' (the default) or "
               .. "'periodic', got 'notaknot'", spline.smooth, PTS,
               { ends = "notaknot" })
    fails_with("got table", spline.smooth, PTS,
               { ends = { "natural", "natural" } })
    fails_with("periodic ends need the last point equal to the first",
               spline.smooth, PTS, { ends = "periodic" })
    local closed = trail(9, 0.1)
    closed[10] = closed[1]
    local w = ones(10)
    w[10] = 2
    fails_with("opts.weights[10]: periodic ends need the last weight equal "
               .. "to the first", spline.smooth, closed,
               { ends = "periodic", weights = w })
  end)

  it("rejects what is not a table", function()
    fails_with("bad argument #1 to 'smooth' (table of points expected, got "
               .. "nil)", spline.smooth)
    fails_with("bad argument #2 to 'smooth' (table of options expected, "
               .. "got string)", spline.smooth, PTS, "gcv")
  end)
end)
