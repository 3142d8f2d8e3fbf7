-- The determinism contract from Lua (docs/lua.md, "Determinism"): the same
-- spline fitted, evaluated and queried for nearest points through the Lua
-- API (the C API path under Lua 5.x, the FFI path under LuaJIT) gives the
-- bits of the C corpus (tests/determinism/corpus.c, lua_paths): the same
-- inputs made again here, the results printed with %.17g (exact) and
-- hashed the corpus's way, compared with tests/golden/corpus.txt.
local spline = require "spline"

-- The corpus's generator: x <- 16807 x mod 2^31 - 1, value x / 2^31,
-- exact in doubles (and in Lua 5.4's integers).
local function generator(seed)
  local x = seed
  return function()
    x = math.fmod(x * 16807, 2147483647)
    return x / 2147483648
  end
end

-- Two sums mod primes below 2^24 over the text, exact in doubles.
local function text_hash()
  local h = { a = 0, b = 0 }
  function h.add(v)
    local s = string.format("%.17g ", v)
    for i = 1, #s do
      local c = s:byte(i)
      h.a = math.fmod(h.a * 257 + c, 16777213)
      h.b = math.fmod(h.b * 263 + c, 16777199)
    end
  end
  function h.hex() return string.format("%06x%06x", h.a, h.b) end
  return h
end

local function golden(name)
  for line in io.lines("tests/golden/corpus.txt") do
    local k, v = line:match("^(%S+) (%x+)$")
    if k == name then return v end
  end
  error("tests/golden/corpus.txt has no " .. name)
end

-- The corpus's spline: 40 points of its open 3-D curve from seed 2.
local function corpus_spline()
  local next, points = generator(2), {}
  for i = 0, 39 do
    local x = 0.5 * i + next()
    local y = 2 * next() - 1
    points[i + 1] = { x, y, 2 * next() - 1 }
  end
  return spline.fit(points)
end

describe("determinism", function()
  local s = corpus_spline()
  local a, b = s:domain()

  it("evaluates to the C corpus's bits", function()
    local next, h = generator(31), text_hash()
    for _ = 1, 200 do
      local t = a + next() * (b - a)
      local x, y, z = s:eval(t)
      h.add(x); h.add(y); h.add(z)
      for order = 1, 2 do
        x, y, z = s:deriv(t, order)
        h.add(x); h.add(y); h.add(z)
      end
      next(); next(); next()
    end
    assert.are.equal(golden("eval_lua"), h.hex())
  end)

  it("finds the C corpus's nearest points, bit for bit", function()
    local next, h = generator(31), text_hash()
    for _ = 1, 200 do
      next()
      local q = { 21 * next() - 0.5, 3 * next() - 1.5, 3 * next() - 1.5 }
      local t, dist = s:closest(q)
      h.add(t); h.add(dist)
    end
    assert.are.equal(golden("closest_lua"), h.hex())
  end)
end)
