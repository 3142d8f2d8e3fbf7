-- The per-frame calls (docs/lua.md, "Per-frame calls"): s:closest with a
-- hint (a number or opts.hint), opts.point = false or a table to fill (or
-- s:closest(q, hint, false | out)),
-- s:frame(t, opts, out). Both paths: spline.methods (the FFI one under
-- LuaJIT) and spline.core's C methods give the same answers bit for bit;
-- a hint changes the work, never the answer; options are re-read at each
-- call and read through __index; the FFI path stays compiled.
local spline = require "spline"
local core = require "spline.core"
local support = require "support"
local fails_with = support.fails_with

local C = core.methods

-- A helix of n points, 20 a turn, and m queries moving slowly along it,
-- each off the curve.
local function helix(n, m)
  local pts = {}
  for i = 1, n do
    local a = 2 * math.pi * (i - 1) / 20
    pts[i] = { math.cos(a), math.sin(a), 0.05 * (i - 1) }
  end
  local s = spline.fit(pts)
  local t0, t1 = s:domain()
  local qs, ts = {}, {}
  for i = 1, m do
    local t = t0 + (t1 - t0) * (0.2 + 0.6 * (i - 1) / m)
    local x, y, z = s:eval(t)
    qs[i], ts[i] = { 1.02 * x, 1.02 * y, z + 0.01 }, t
  end
  return s, qs, ts
end

local s, qs, ts = helix(400, 300)
local angles = {}
for i = 1, 400 do angles[i] = 0.2 * math.sin(0.1 * i) end
local roll = spline.fit(angles, { knots = s:knots() })

local function same_vec(a, b)
  assert.equal(#b, #a)
  for j = 1, #b do assert.equal(b[j], a[j]) end
end

local function same_frame(a, b)
  assert.equal(b.t, a.t)
  for _, k in ipairs { "point", "tangent", "normal", "binormal" } do
    if b[k] then same_vec(a[k], b[k]) else assert.is_nil(a[k]) end
  end
end

describe("s:closest, per frame", function()
  it("gives the unhinted answer with a hint, on both paths, bit for bit", function()
    local h, hc, ho = nil, nil, { point = false }
    for i = 1, #qs do
      local t, d, p = s:closest(qs[i])
      local tc, dc, pc = C.closest(s, qs[i])
      assert.equal(tc, t)
      assert.equal(dc, d)
      same_vec(p, pc)
      local th, dh = s:closest(qs[i], h)          -- the hint as a number
      local tch, dch = C.closest(s, qs[i], hc)
      ho.hint = h
      local to, dto = s:closest(qs[i], ho)         -- as opts.hint
      assert.equal(t, th)
      assert.equal(d, dh)
      assert.equal(t, tch)
      assert.equal(d, dch)
      assert.equal(t, to)
      assert.equal(d, dto)
      h, hc = th, tch
    end
  end)

  it("takes the point's destination as a third argument after a hint", function()
    local out, h, hc = { 7, 7, 7 }, nil, nil
    for i = 1, #qs, 3 do
      local t, d, p = s:closest(qs[i])
      local r = { s:closest(qs[i], h, false) }       -- t, dist only
      local rc = { C.closest(s, qs[i], hc, false) }
      assert.equal(2, #r)
      assert.equal(2, #rc)
      assert.equal(t, r[1])
      assert.equal(d, r[2])
      assert.equal(t, rc[1])
      assert.equal(d, rc[2])
      local t2, d2, p2 = s:closest(qs[i], h, out)    -- the point into out
      assert.equal(out, p2)
      assert.equal(t, t2)
      assert.equal(d, d2)
      same_vec(out, p)
      local t3, _, p3 = s:closest(qs[i], nil, nil)   -- as s:closest(q)
      assert.equal(t, t3)
      same_vec(p3, p)
      assert.are_not.equal(out, p3)
      h, hc = r[1], rc[1]
    end
    assert.equal(2, select("#", s:closest(qs[1], nil, false)))
  end)

  it("rejects a third argument after a table of options, or a bad one", function()
    for _, m in ipairs { s.closest, C.closest } do
      local e = fails_with("bad argument #3 to 'closest' (with a table of "
                           .. "options the point's destination is opts.point, "
                           .. "got a third argument (table))", m, s, qs[1],
                           { hint = ts[1] }, {})
      assert.is_true(spline.is_error(e))
      fails_with("got a third argument (boolean)", m, s, qs[1], {}, false)
      e = fails_with("bad argument #3 to 'closest' (point: a table to fill "
                     .. "or false expected, got true)", m, s, qs[1], ts[1],
                     true)
      assert.is_true(spline.is_error(e))
      fails_with("bad argument #3 to 'closest' (point: a table to fill or "
                 .. "false expected, got number)", m, s, qs[1], nil, 2)
      fails_with("a hint (number) or a table of options expected, got "
                 .. "boolean", m, s, qs[1], false, false)
    end
  end)

  it("fills opts.point, or returns t and dist only with point = false", function()
    local out = { 7, 7, 7 }
    local t, d, p = s:closest(qs[5], { hint = ts[5], point = out })
    local t2, d2, p2 = s:closest(qs[5])
    assert.equal(out, p)
    assert.equal(t2, t)
    assert.equal(d2, d)
    same_vec(out, p2)
    local tc, dc, pcc = C.closest(s, qs[6], { point = out })
    assert.equal(out, pcc)
    local r = { s:closest(qs[6], { point = false }) }
    assert.equal(2, #r)
    assert.equal(tc, r[1])
    assert.equal(dc, r[2])
    assert.equal(2, select("#", C.closest(s, qs[6], { point = false })))
    -- 1-D: the point is a number, or out[1]
    local y = spline.fit({ 0, 1, 0, 2 })
    local o1 = {}
    local _, _, v = y:closest(0.5, { point = o1 })
    assert.equal(o1, v)
    assert.equal(select(3, y:closest(0.5)), o1[1])
  end)

  it("re-reads an options table changed between calls", function()
    local o = { point = false }
    local t1 = s:closest(qs[1], o)
    assert.equal(2, select("#", s:closest(qs[1], o)))
    o.hint = ts[200]
    assert.equal(t1, (s:closest(qs[1], o)))
    local out = {}
    o.point = out
    local _, _, p = s:closest(qs[1], o)
    assert.equal(out, p)
    o.range = { ts[100], ts[120] }
    local tr = s:closest(qs[1], o)
    assert.is_true(tr >= ts[100] and tr <= ts[120])
    assert.equal(C.closest(s, qs[1], { range = { ts[100], ts[120] } }), tr)
    o.range, o.hnit = nil, 1
    fails_with("unknown option 'hnit' (did you mean 'hint'?)", function()
      return s:closest(qs[1], o)
    end)
    -- a name that starts as a known one is not it: nor is one with a
    -- zero byte after a known name
    o.hnit = nil
    for _, k in ipairs { "hin", "hints", "hint\0x", "" } do
      o[k] = 1
      fails_with("unknown option", function() return s:closest(qs[1], o) end)
      fails_with("unknown option", function() return s:frame(ts[1], o) end)
      o[k] = nil
    end
  end)

  it("reads options through __index", function()
    local defaults = { point = false, hint = ts[10] }
    local o = setmetatable({}, { __index = defaults })
    assert.equal(2, select("#", s:closest(qs[10], o)))
    assert.equal(C.closest(s, qs[10]), (s:closest(qs[10], o)))
    local out = {}
    defaults.point = out
    assert.equal(out, select(3, s:closest(qs[10], o)))
  end)

  it("rejects a bad hint and a bad point, as error values", function()
    for _, m in ipairs { s.closest, C.closest } do
      local e = fails_with("bad argument #2 to 'closest' (hint: hint is not "
                           .. "finite (nan))", m, s, qs[1], 0 / 0)
      assert.is_true(spline.is_error(e))
      e = fails_with("opts.hint: number expected, got string", m, s, qs[1],
                     { hint = "1" })
      assert.is_true(spline.is_error(e))
      e = fails_with("opts.point: a table to fill or false expected, got "
                     .. "number", m, s, qs[1], { point = 3 })
      assert.is_true(spline.is_error(e))
      fails_with("opts.point: a table to fill or false expected, got true",
                 m, s, qs[1], { point = true })
      e = fails_with("a hint (number) or a table of options expected, got "
                     .. "string", m, s, qs[1], "1")
      assert.is_true(spline.is_error(e))
    end
  end)
end)

describe("s:frame(t, opts, out)", function()
  local modes = { none = nil, up = { up = { 0, 0, 1 } }, roll = { roll = roll },
                  plain = { closed = false }, normal = { normal = { 0, 0, 1 } } }

  it("fills out as the allocating form, on both paths, reusing its tables", function()
    for name, opts in pairs(modes) do
      local out = {}
      local first = s:frame(ts[1], opts, out)
      assert.equal(out, first)
      local keep = { out.point, out.tangent, out.normal, out.binormal }
      for i = 1, #ts, 7 do
        local r = s:frame(ts[i], opts, out)
        assert.equal(out, r, name)
        same_frame(out, s:frame(ts[i], opts))
        same_frame(out, C.frame(s, ts[i], opts))
        local c = {}
        same_frame(C.frame(s, ts[i], opts, c), out)
      end
      assert.equal(keep[1], out.point)
      assert.equal(keep[2], out.tangent)
      assert.equal(keep[3], out.normal)
      assert.equal(keep[4], out.binormal)
    end
  end)

  it("fills a 2-D frame and a closed curve's", function()
    local c = spline.fit({ { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 }, { 0, 0 } },
                         { ends = "periodic" })
    local out = {}
    same_frame(c:frame(0.3, nil, out), c:frame(0.3))
    assert.is_nil(out.binormal)
    local loop = spline.fit({ { 1, 0, 0 }, { 0, 1, 0.3 }, { -1, 0, 0 },
                              { 0, -1, -0.3 }, { 1, 0, 0 } }, { ends = "periodic" })
    same_frame(loop:frame(1.7, {}, out), C.frame(loop, 1.7))
    same_frame(loop:frame(1.7, { closed = false }, out),
               C.frame(loop, 1.7, { closed = false }))
  end)

  it("re-reads an options table changed between calls, and reads __index", function()
    local up = { 0, 0, 1 }
    local o, out = { up = up }, {}
    s:frame(ts[3], o, out)
    up[1], up[3] = 1, 0  -- the same table, other values
    same_frame(s:frame(ts[3], o, out), C.frame(s, ts[3], { up = { 1, 0, 0 } }))
    o.up, o.roll = nil, roll
    same_frame(s:frame(ts[3], o, out), C.frame(s, ts[3], { roll = roll }))
    local inherited = setmetatable({}, { __index = { up = { 0, 1, 0 } } })
    same_frame(s:frame(ts[3], inherited, out),
               C.frame(s, ts[3], { up = { 0, 1, 0 } }))
  end)

  it("rejects an out that is not a table, as an error value", function()
    for _, m in ipairs { s.frame, C.frame } do
      local e = fails_with("bad argument #3 to 'frame' (out: a table to fill "
                           .. "expected, got number)", m, s, ts[1], nil, 5)
      assert.is_true(spline.is_error(e))
      fails_with("out: a table to fill expected, got string", m, s, ts[1],
                 { up = { 0, 0, 1 } }, "x")
      fails_with("opts.up: the zero vector has no direction", m, s, ts[1],
                 { up = { 0, 0, 0 } }, {})
    end
  end)
end)

describe("the FFI path of the per-frame calls", function()
  if not (jit and spline.ffi) then
    it("is LuaJIT's", function()
      pending("not LuaJIT with the FFI path: " .. _VERSION
              .. " runs the C methods, checked above")
    end)
    return
  end

  -- Runs body(i) for i = 1..m, 20 times over, in a loop of its own (long
  -- enough for LuaJIT's counters to make it hot), watching the traces
  -- made meanwhile and the C methods: true if the loop ended compiled (a
  -- trace started there links back to it, or to a trace the callee's
  -- entry already had, as LuaJIT's counters decide), no trace was
  -- stitched (what a call through the Lua C API makes) and no C method
  -- was called (the FFI path never handed over). A recording LuaJIT
  -- abandons and retries (an inner loop compiled first) is its business;
  -- without a compiled loop the aborts are the reason given.
  local function compiled(body, m)
    local starts, stopped, bad, aborts, links = {}, 0, {}, {}, {}
    local stitched = false
    -- a loop of its own prototype: penalties an earlier case's traces
    -- earned at a shared loop would not carry over
    local loop = assert(loadstring("local body, m = ... "
                                   .. "return function() for i = 1, 20 * m "
                                   .. "do body((i - 1) % m + 1) end end"))(
                                     body, m)
    local util, vmdef = require "jit.util", require "jit.vmdef"
    local function watch(what, tr, func, _, otr, oex)
      if what == "start" then starts[tr] = func == loop
      elseif what == "stop" then
        local link = util.traceinfo(tr).linktype
        links[#links + 1] = tostring(starts[tr]) .. " " .. link
        if link == "stitch" then stitched = true
        elseif starts[tr] and (link == "loop" or link == "root") then
          stopped = stopped + 1
        end
      elseif what == "abort" and starts[tr] then
        aborts[#aborts + 1] = vmdef.traceerr[otr]:format(oex)
      end
    end
    local real, called = {}, {}
    local names = { "closest", "frame", "at_length", "eval" }
    for _, name in ipairs(names) do
      real[name] = C[name]
      C[name] = function(...)
        called[name] = true
        return real[name](...)
      end
    end
    jit.flush()
    jit.attach(watch, "trace")
    local ok, err = pcall(loop)
    jit.attach(watch)
    for _, name in ipairs(names) do
      C[name] = real[name]
      if called[name] then bad[#bad + 1] = "the C method " .. name .. " ran" end
    end
    assert(ok, err)
    if stitched then bad[#bad + 1] = "a trace was stitched" end
    if stopped == 0 then
      bad[#bad + 1] = "no compiled loop (" .. table.concat(links, ", ") .. ")"
    end
    if stopped == 0 and #aborts > 0 then
      bad[#bad + 1] = "aborts: " .. table.concat(aborts, "; ")
    end
    return #bad == 0, table.concat(bad, "; ")
  end

  local cases = {
    closest = function(i) return s:closest(qs[i]) end,
    closest_hint = (function()
      local h
      return function(i) h = s:closest(qs[i], h) end
    end)(),
    closest_opts = (function()
      local o = { point = false }
      return function(i) o.hint = s:closest(qs[i], o) end
    end)(),
    closest_positional = (function()
      local h
      return function(i) h = s:closest(qs[i], h, false) end
    end)(),
    closest_positional_into = (function()
      local h, out = nil, {}
      return function(i) h = s:closest(qs[i], h, out) end
    end)(),
    closest_into = (function()
      local o = { point = {} }
      return function(i) o.hint = s:closest(qs[i], o) end
    end)(),
    frame_up = (function()
      local o, out = { up = { 0, 0, 1 } }, {}
      return function(i) s:frame(ts[i], o, out) end
    end)(),
    frame_roll = (function()
      local o, out = { roll = roll }, {}
      return function(i) s:frame(ts[i], o, out) end
    end)(),
    frame_plain = (function()
      local out = {}
      return function(i) s:frame(ts[i], nil, out) end
    end)(),
    at_length = function(i) return s:at_length(i * 0.01) end,
    eval = function(i) return s:eval(ts[i]) end,
  }
  for name, body in pairs(cases) do
    it("stays compiled: " .. name, function()
      -- LuaJIT's hot counters are shared, hashed by address: now and
      -- then another counter starves the loop's. A fresh loop is tried
      -- again, twice at most; a stitch or a C method called is final.
      local ok, why = compiled(body, #ts)
      for _ = 1, 2 do
        if ok or not why:find("^no compiled loop") then break end
        ok, why = compiled(body, #ts)
      end
      assert(ok, name .. ": " .. why)
    end)
  end
end)
