-- spline.keys: keyframe curves. Each mode's slopes against its formula,
-- clamped curves inside their keys' range, default weights equal to the
-- Hermite spline with the same slopes, weighted values against a
-- bisection of x(u) = t, insert_at leaving the curve unchanged, every
-- extrapolation, edits updating auto neighbours, the round trips, and
-- every bad input named by key and field.
local spline = require "spline"
local support = require "support"
local near, fails_with = support.near, support.fails_with

local KEYS = { { 0, 0 }, { 1, 2 }, { 3, 1 }, { 3.5, 4 }, { 6, 4.5 } }

local function secant(list, k)
  return (list[k + 1][2] - list[k][2]) / (list[k + 1][1] - list[k][1])
end

local function with(list, fields)  -- list's keys, each with fields added
  local out = {}
  for i, k in ipairs(list) do
    out[i] = { k[1], k[2] }
    for name, v in pairs(fields) do out[i][name] = v end
  end
  return out
end

-- A deterministic generator in [0, 1).
local function generator(seed)
  return function()
    seed = (seed * 1103515245 + 12345) % 2147483648
    return seed / 2147483648
  end
end

describe("spline.keys modes", function()
  it("auto is the parabola's slope, the end secant at the ends", function()
    local r = spline.keys(KEYS):keys()
    for k = 2, 4 do
      local h0, h1 = KEYS[k][1] - KEYS[k - 1][1], KEYS[k + 1][1] - KEYS[k][1]
      local want = (h1 * secant(KEYS, k - 1) + h0 * secant(KEYS, k))
                   / (h0 + h1)
      near(r[k].in_slope, want, 1e-15)
      near(r[k].out_slope, want, 1e-15)
      assert.are.equal("auto", r[k].in_mode)
    end
    near(r[1].out_slope, secant(KEYS, 1), 1e-15)
    near(r[5].in_slope, secant(KEYS, 4), 1e-15)
  end)

  it("linear is the secant to each side's neighbour", function()
    local c = spline.keys(with(KEYS, { mode = "linear" }))
    local r = c:keys()
    for k = 1, 5 do
      near(r[k].in_slope, secant(KEYS, math.max(k - 1, 1)), 1e-15)
      near(r[k].out_slope, secant(KEYS, math.min(k, 4)), 1e-15)
    end
    near(c:eval(2), 2 - 0.5, 1e-15)  -- a straight segment
    near(c:deriv(2, 2), 0, 1e-15)
  end)

  it("flat is 0 and free takes the given slopes", function()
    local list = with(KEYS, { mode = "flat" })
    list[3] = { 3, 1, mode = "free", in_slope = -2, out_slope = 5 }
    list[4].slope = 7  -- not used: flat decides
    local r = spline.keys(list):keys()
    assert.are.equal(0, r[4].in_slope)
    assert.are.equal(-2, r[3].in_slope)
    assert.are.equal(5, r[3].out_slope)
    assert.are.equal("free", r[3].out_mode)
  end)

  it("clamped: 0 at the ends and extrema, else limited by both sides",
     function()
    local list = with({ { 0, 0 }, { 1, 2 }, { 2, 1 }, { 3, 1.1 }, { 4, 3 },
                        { 5, 3 } }, { mode = "clamped" })
    local r = spline.keys(list):keys()
    assert.are.equal(0, r[1].out_slope)
    assert.are.equal(0, r[6].in_slope)
    assert.are.equal(0, r[2].in_slope)   -- a maximum
    assert.are.equal(0, r[3].in_slope)   -- a minimum
    near(r[4].in_slope, 0.3, 1e-15)      -- auto 1, limited: 0.1 / (1/3)
    near(r[4].out_slope, 0.3, 1e-15)
    assert.are.equal(0, r[5].out_slope)  -- equal to the next key
    -- a broken key: the arriving side's limit only
    list[4] = { 3, 1.1, in_mode = "clamped", out_mode = "auto" }
    r = spline.keys(list):keys()
    near(r[4].in_slope, 0.3, 1e-15)
    near(r[4].out_slope, 1, 1e-15)
  end)

  it("clamped curves never leave their keys' range (random keys)",
     function()
    local rnd = generator(11)
    for _ = 1, 20 do
      local list, t = {}, 0
      for i = 1, 30 do
        t = t + 0.01 + 3 * rnd()
        list[i] = { t, { 10 * rnd() - 5, 10 * rnd() - 5 }, mode = "clamped",
                    in_weight = 0.02 + 0.98 * rnd(),
                    out_weight = 0.02 + 0.98 * rnd() }
      end
      local c = spline.keys(list)
      for k = 1, 29 do
        local a, b = list[k], list[k + 1]
        for i = 0, 40 do
          local x, y = c:eval(a[1] + (b[1] - a[1]) * i / 40)
          local v = { x, y }
          for j = 1, 2 do
            assert.is_true(v[j] >= math.min(a[2][j], b[2][j]) - 1e-12)
            assert.is_true(v[j] <= math.max(a[2][j], b[2][j]) + 1e-12)
          end
        end
      end
    end
  end)

  it("constant holds until the next key", function()
    local c = spline.keys({ { 0, 1, mode = "constant" }, { 2, 3 }, { 3, 0 } })
    assert.are.equal(1, c:eval(1.999))
    assert.are.equal(3, c:eval(2))
    assert.are.equal(0, c:slope(1))
    assert.is_nil(c:keys()[1].out_slope)
    assert.are.equal("auto", c:keys()[1].in_mode)
  end)
end)

describe("spline.keys evaluation", function()
  it("with default weights is the Hermite spline of the same slopes",
     function()
    local list = { { 0, { 1, 0 } }, { 0.5, { 3, -1 } }, { 2, { 2, 1 } },
                   { 2.25, { 0, 0 } }, { 4, { 5, 5 } }, { 7, { 1, -2 } } }
    local c = spline.keys(list)
    local r = c:keys()
    local pts, knots, out, inn = {}, {}, {}, {}
    for i, k in ipairs(r) do
      pts[i], knots[i], out[i], inn[i] = k.v, k.t, k.out_slope, k.in_slope
    end
    local s = spline.fit(pts, { knots = knots, tangents = out,
                                tangents_in = inn })
    for i = 0, 350 do
      local t = 7 * i / 350
      near({ c:eval(t) }, { s:eval(t) }, 1e-14)
      near({ c:slope(t) }, { s:deriv(t) }, 1e-13)
      near({ c:deriv(t, 2) }, { s:deriv(t, 2) }, 1e-12)
    end
  end)

  it("weighted: the Bezier's value where x(u) = t (bisection)", function()
    local list = { { 0, 0, out_weight = 1 }, { 2, 4, weight = 0.2 },
                   { 3, -1, in_weight = 0.05, out_weight = 0.7 },
                   { 7, 2, in_weight = 0.9 } }
    local c = spline.keys(list)
    local r = c:keys()
    for k = 1, 3 do
      local a, b = r[k], r[k + 1]
      local dt = b.t - a.t
      local x = { a.t, a.t + a.out_weight * dt, b.t - b.in_weight * dt, b.t }
      local y = { a.v, a.v + a.out_weight * dt * a.out_slope,
                  b.v - b.in_weight * dt * b.in_slope, b.v }
      local function bez(p, u)
        local w = 1 - u
        return w * w * w * p[1] + 3 * w * w * u * p[2] + 3 * w * u * u * p[3]
               + u * u * u * p[4]
      end
      for i = 0, 100 do
        local t = a.t + dt * i / 100
        local lo, hi = 0, 1
        for _ = 1, 200 do
          local m = (lo + hi) / 2
          if bez(x, m) < t then lo = m else hi = m end
          if hi - lo <= 1e-16 then break end
        end
        near(c:eval(t), bez(y, (lo + hi) / 2), 1e-13)
      end
    end
  end)

  it("takes tables, spline.arrays and out arguments", function()
    local c = spline.keys({ { 0, { 0, 1 } }, { 1, { 2, 0 }, weight = 0.6 },
                            { 2, { 1, 1 } } })
    local ts = { 0.25, 0.5, 1.5 }
    local vals = c:eval(ts)
    local arr = c:eval(spline.array(ts))
    local slopes = c:slope(ts)
    for i, t in ipairs(ts) do
      local x, y = c:eval(t)
      near(vals[i], { x, y }, 0)
      near({ arr:get(i) }, { x, y }, 0)
      near(slopes[i], { c:deriv(t) }, 0)
    end
    local out = {}
    assert.are.equal(out, c:eval(ts, out))
    local o = spline.array(3, 2)
    assert.are.equal(o, c:deriv(spline.array(ts), 2, o))
    assert.are.equal(2, c:dim())
    assert.are.equal(3, #c)
    near({ c(0.5) }, { c:eval(0.5) }, 0)
  end)

  it("gives the same bits in any order of calls (the cursor is a hint)",
     function()
    local rand = generator(17)
    local list = {}
    for i = 1, 30 do
      list[i] = { (i - 1) * 0.7 + 0.5 * rand(), 4 * rand(),
                  in_weight = 0.02 + 0.98 * rand(),
                  out_weight = 0.02 + 0.98 * rand() }
    end
    local c = spline.keys(list, { pre = "pingpong", post = "cycle" })
    local ts, n = {}, 3000
    for i = 1, n do ts[i] = -3 + 27 * (i - 1) / (n - 1) end
    local forward, slopes = {}, {}
    for i = 1, n do
      forward[i], slopes[i] = c:eval(ts[i]), c:slope(ts[i])
    end
    local batch = c:eval(ts)
    for i = n, 1, -1 do  -- backwards, then jumping about
      assert.are.equal(forward[i], c:eval(ts[i]))
      assert.are.equal(forward[i], batch[i])
    end
    for i = 1, n do
      local j = (i * 193) % n + 1
      assert.are.equal(forward[j], c:eval(ts[j]))
      assert.are.equal(slopes[j], c:slope(ts[j]))
    end
  end)

  it("takes FFI arrays under LuaJIT, as a spline's batches", function()
    if not spline.ffi then return end  -- Lua 5.x: no FFI
    local ffi = require "ffi"
    local c = spline.keys({ { 0, { 0, 1 } }, { 1, { 2, 0 }, weight = 0.6 },
                            { 2, { 1, 1 } } })
    local ts = ffi.new("double[4]", 0.1, 0.5, 1.2, 1.9)
    local o, f = ffi.new("double[8]"), ffi.new("float[12]")
    assert.are.equal(o, c:eval(ts, o))
    c:deriv(ts, 2, f, 4, 3)
    for i = 0, 3 do
      local x, y = c:eval(ts[i])
      near({ o[2 * i], o[2 * i + 1] }, { x, y }, 1e-15)
      x, y = c:deriv(ts[i], 2)
      near({ f[3 * i], f[3 * i + 1] }, { x, y }, 1e-6)
    end
    fails_with("out has room for 3 values, 8 needed", c.eval, c, ts,
               ffi.new("double[3]"))
    ts[2] = 0 / 0
    fails_with("ts[3]: t is not finite", c.eval, c, ts, o)
  end)

  it("range is exact per coordinate", function()
    local c = spline.keys({ { 0, { 0, 5 } }, { 2, { 4, 1 }, weight = 0.8 },
                            { 3, { -1, 2 } }, { 7, { 2, 0 } } },
                          { pre = "pingpong", post = "cycle_offset" })
    for _, span in ipairs { { 0, 7 }, { 0.5, 2.7 }, { -3, 20 } } do
      local lo, hi = c:range(span[1], span[2])
      local slo, shi = { math.huge, math.huge }, { -math.huge, -math.huge }
      for i = 0, 20000 do
        local v = { c:eval(span[1] + (span[2] - span[1]) * i / 20000) }
        for j = 1, 2 do
          slo[j] = math.min(slo[j], v[j])
          shi[j] = math.max(shi[j], v[j])
        end
      end
      for j = 1, 2 do
        assert.is_true(lo[j] <= slo[j] + 1e-12 and hi[j] >= shi[j] - 1e-12)
        near(lo[j], slo[j], 1e-3)  -- the grid's step is 1.2e-3
        near(hi[j], shi[j], 1e-3)
      end
    end
    local t0, t1 = c:domain()
    assert.are.equal(0, t0)
    assert.are.equal(7, t1)
  end)
end)

describe("spline.keys extrapolation", function()
  local function curve(pre, post)
    return spline.keys(KEYS, { pre = pre, post = post })
  end

  it("constant and linear", function()
    local c = curve("constant", "linear")
    local r = c:keys()
    assert.are.equal(0, c:eval(-3))
    assert.are.equal(0, c:slope(-3))
    near(c:eval(8), 4.5 + 2 * r[5].in_slope, 1e-15)
    near(c:slope(8), r[5].in_slope, 1e-15)
    c = curve("linear", "constant")
    near(c:eval(-2), -2 * r[1].out_slope, 1e-15)
    assert.are.equal(4.5, c:eval(100))
  end)

  it("cycle, cycle_offset and pingpong", function()
    local cy, off = curve("cycle", "cycle"), curve("cycle_offset",
                                                     "cycle_offset")
    local pp = curve("pingpong", "pingpong")
    for i = 1, 59 do
      local t = i / 10
      near(cy:eval(t + 6), cy:eval(t), 1e-13)
      near(cy:eval(t - 12), cy:eval(t), 1e-13)
      near(off:eval(t + 6), off:eval(t) + 4.5, 1e-13)
      near(off:eval(t - 12), off:eval(t) - 9, 1e-13)
      near(pp:eval(6 + t), pp:eval(6 - t), 1e-13)
      near(pp:eval(-t), pp:eval(t), 1e-13)
      near(pp:slope(-t), -pp:slope(t), 1e-12)
    end
  end)
end)

describe("spline.keys edits", function()
  local function same(c, list, opts)
    local fresh = spline.keys(list, opts)
    local t0, t1 = fresh:domain()
    for i = 0, 100 do
      local t = t0 + (t1 - t0) * i / 100
      assert.are.equal(fresh:eval(t), c:eval(t))
    end
  end

  it("set, insert and remove: auto and clamped neighbours follow", function()
    local list = with(KEYS, {})
    list[2].mode = "clamped"
    local c = spline.keys(list)
    local before = c:keys()
    c:set(3, { 3, 5 })
    local after = c:keys()
    assert.are_not.equal(before[2].out_slope, after[2].out_slope)
    assert.are_not.equal(before[4].in_slope, after[4].in_slope)
    list[3] = { 3, 5 }
    same(c, list)
    assert.are.equal(3, c:insert({ 2, -1 }))
    table.insert(list, 3, { 2, -1 })
    same(c, list)
    c:remove(1)
    table.remove(list, 1)
    same(c, list)
    assert.are.equal(5, #c)
  end)

  it("insert_at keeps the curve and makes free keys", function()
    local list = { { 0, 0, out_weight = 0.6 }, { 2, 4, in_weight = 0.5 },
                   { 3, -1, out_weight = 0.7 }, { 7, 2, in_weight = 0.4,
                                                  mode = "constant" },
                   { 8, 2 } }
    local c = spline.keys(list, { post = "cycle" })
    local ref = spline.keys(list, { post = "cycle" })
    for _, t in ipairs { 0.7, 2.5, 4.1, 7.5 } do
      local k = c:insert_at(t)
      assert.are.equal(t, c:keys()[k].t)
      assert.are.equal("free", c:keys()[k].in_mode)
      for i = -100, 1000 do
        local x = i / 100
        near(c:eval(x), ref:eval(x), 1e-12)
      end
    end
    local heavy = spline.keys({ { 0, 0, weight = 1 }, { 1, 1, weight = 1 } })
    fails_with("above 1", heavy.insert_at, heavy, 0.8)
    fails_with("strictly between", heavy.insert_at, heavy, 1)
    assert.are.equal(2, #heavy)
  end)
end)

describe("spline.keys round trips", function()
  local list = { { 0, { 0, 1 }, mode = "clamped" },
                 { 0.1, { 2, 0 }, weight = 0.3 },
                 { 1 / 3, { 1, 1 }, mode = "constant" },
                 { 2, { -1, 4 }, in_mode = "free", in_slope = { 1, 2 },
                   out_mode = "linear" },
                 { 2.7, { 0.1, 0.2 } } }

  local function identical(a, b)
    for i = -50, 350 do
      local t = i / 100
      local x1, y1 = a:eval(t)
      local x2, y2 = b:eval(t)
      assert.are.equal(x1, x2)
      assert.are.equal(y1, y2)
    end
  end

  it("spline.keys(c:keys()) and c:recipe() rebuild the curve", function()
    local c = spline.keys(list, { pre = "cycle", post = "pingpong" })
    identical(c, spline.keys(c:keys(), { pre = "cycle", post = "pingpong" }))
    local r = c:recipe()
    identical(c, spline.keys(r.keys, r))
  end)

  it("spline.dump / spline.load, bit for bit", function()
    local c = spline.keys(list, { post = "cycle_offset" })
    c:insert_at(1.2)
    local text = spline.dump(c)
    local back = spline.load(text)
    identical(c, back)
    assert.are.equal(text, spline.dump(back))
    fails_with("line 6", spline.load, text:gsub("\n0 ", "\nx ", 1))
  end)
end)

describe("spline.keys bad input names the key and the field", function()
  local function bad(part, list, opts)
    fails_with(part, spline.keys, list, opts)
  end

  it("refuses each bad key", function()
    bad("key 3: t must be after the previous key's: times not increasing",
        { { 0, 0 }, { 1, 1 }, { 1, 2 } })
    bad("key 2: in_weight must be in (0, 1] (got 1.5)",
        { { 0, 0 }, { 1, 1, in_weight = 1.5 } })
    bad("key 1: out_weight must be in (0, 1] (got 0)",
        { { 0, 0, out_weight = 0 }, { 1, 1 } })
    bad("key 2: mode: unknown mode 'bouncy'",
        { { 0, 0 }, { 1, 1, mode = "bouncy" } })
    bad("key 1: out_mode: unknown mode 'x'",
        { { 0, 0, out_mode = "x" }, { 1, 1 } })
    bad("key 2: in_mode is free but no in_slope is given",
        { { 0, 0 }, { 1, 1, mode = "free" } })
    bad("key 1: out_slope given on a constant side",
        { { 0, 0, mode = "constant", slope = 2 }, { 1, 1 } })
    bad("key 2: v has 2 coordinates, expected 1 as key 1's (mixed dimensions)",
        { { 0, 0 }, { 1, { 1, 2 } } })
    bad("key 2: in_mode cannot be constant",
        { { 0, 0 }, { 1, 1, in_mode = "constant" } })
    bad("key 2: unknown field 'slop'", { { 0, 0 }, { 1, 1, slop = 1 } })
    bad("key 2: in_slope: number expected",
        { { 0, 0 }, { 1, 1, in_slope = "steep" } })
    bad("need at least 2 keys", { { 0, 0 } })
    bad("opts.post: unknown extrapolation 'loop'", KEYS, { post = "loop" })
    bad("unknown option 'pree'", KEYS, { pree = "cycle" })
  end)

  it("errors point at the caller's line and name the edit", function()
    local c = spline.keys(KEYS)
    local err = fails_with("bad argument #2 to 'set' (key 3: in_weight",
                           function() c:set(3, { 3, 1, in_weight = 2 }) end)
    assert.is_truthy(tostring(err):find("keys_spec.lua", 1, true))
    fails_with("key index 1..5 expected", c.remove, c, 9)
    fails_with("order must be 1 or 2", c.deriv, c, 1, 3)
    fails_with("t is not finite", c.eval, c, 0 / 0)
    assert.are.equal(5, #c)  -- failed edits change nothing
  end)
end)

describe("spline keys FILE", function()
  if _VERSION ~= "Lua 5.4" or jit then  -- the command is a Lua 5.4 script
    pending("runs under Lua 5.4")
    return
  end
  local main = require "spline.cli.main"
  local OUT = "build/cli-keys"
  os.execute("mkdir -p " .. OUT)

  local function write(name, text)
    local f = assert(io.open(OUT .. "/" .. name, "w"))
    f:write(text)
    f:close()
    return OUT .. "/" .. name
  end

  local function read(path)
    local f = assert(io.open(path))
    local text = f:read("a")
    f:close()
    return text
  end

  -- main.main(argv) with stderr captured: status, stderr's text.
  local function run(argv)
    local stderr, said = io.stderr, {}
    io.stderr = { write = function(_, ...)
      for _, s in ipairs { ... } do said[#said + 1] = s end
    end }
    local ok, rc = pcall(main.main, argv)
    io.stderr = stderr
    assert(ok, rc)
    return rc, table.concat(said)
  end

  local function count(text, pattern)
    local n = 0
    for _ in text:gmatch(pattern) do n = n + 1 end
    return n
  end

  it("draws a CSV's keys and handles", function()
    local csv = write("walk.csv", "t,v,mode,slope,weight\n0,0,clamped,,\n"
                      .. "1,2,,,0.6\n2.5,1,free,-1,\n3,3,constant,,\n4,2,,,\n")
    local rc = run { "keys", csv, "-o", OUT .. "/walk.svg" }
    assert.are.equal(0, rc)
    local svg = read(OUT .. "/walk.svg")
    assert.are.equal(5, count(svg, 'r="3.5" fill="black"'))  -- the keys
    -- handles: 2 a key inside, 1 at the first, none on either side of a
    -- constant segment (key 4 leaves constant: 1 for it, 0 for key 5)
    assert.are.equal(6, count(svg, "<line "))
  end)

  it("reads JSON, points too", function()
    local json = write("walk.json", '[{"t": 0, "v": [0, 1]},\n'
                       .. '{"t": 1, "v": [2, 0], "mode": "clamped"},\n'
                       .. '{"t": 2, "v": [1, 1], "weight": 0.5}]\n')
    assert.are.equal(0, run { "keys", json, "-o", OUT .. "/walk2.svg" })
    local svg = read(OUT .. "/walk2.svg")
    assert.are.equal(6, count(svg, 'r="3.5" fill="black"'))  -- 3 keys x 2
  end)

  it("names the bad key, the bad column, the bad line", function()
    local bad = write("bad.csv", "t,v,mode\n0,0,\n1,2,free\n")
    local rc, err = run { "keys", bad, "-o", OUT .. "/bad.svg" }
    assert.are.equal(1, rc)
    assert.is_truthy(err:find("key 2: in_mode is free but no in_slope is "
                              .. "given", 1, true))
    rc, err = run { "keys", write("col.csv", "t,v,speed\n0,0,1\n1,1,2\n") }
    assert.are.equal(1, rc)
    assert.is_truthy(err:find("col.csv:1:1: unknown column 'speed'", 1, true))
    rc, err = run { "keys", write("num.csv", "t,v\n0,0\n1,x\n") }
    assert.are.equal(1, rc)
    assert.is_truthy(err:find("num.csv:3:2: 'x' is not a number", 1, true))
    rc, err = run { "keys", write("j.json",
                                  '[{"t": 0, "v": 1}, {"t": 1 "v": 2}]') }
    assert.are.equal(1, rc)
    assert.is_truthy(err:find("j.json:1:1: expected ',' or '}'", 1, true))
  end)
end)
