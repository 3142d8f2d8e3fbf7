--- The reference for the specs: the Lua implementation of s:frames that
-- the C one (src/core/spl_frames.c) replaced, kept as it was (lua/spline/
-- frames.lua before issue 13), so that rail_spec.lua can check that the
-- frames are the same within 1e-12 where the options are the same.
-- Rotation-minimising frames by double reflection (W. Wang, B. Juttler,
-- D. Zheng, Y. Liu, "Computation of rotation minimizing frames", ACM TOG
-- 27(1), 2008, section 4).
local frames = {}

local function dot(a, b)
  local s = 0
  for i = 1, #a do s = s + a[i] * b[i] end
  return s
end

local function unit(a)
  local n = math.sqrt(dot(a, a))
  local r = {}
  for i = 1, #a do r[i] = a[i] / n end
  return r, n
end

local function cross(a, b)
  return { a[2] * b[3] - a[3] * b[2], a[3] * b[1] - a[1] * b[3],
           a[1] * b[2] - a[2] * b[1] }
end

local function axpy(y, a, x)  -- y + a x
  local r = {}
  for i = 1, #y do r[i] = y[i] + a * x[i] end
  return r
end

local function check_dim(s, want, what)
  local d = s:dim()
  if not want[d] then
    error(("bad argument #1 to '%s' (a curve of dimension %d has no %s)")
          :format(what, d, what == "frenet" and "Frenet frame (d = 3 only)"
                  or "rotation-minimising frame (d = 2 or 3)"), 3)
  end
  return d
end

--- s:frenet(t) -> T, N, B: unit tangent, principal normal, binormal (d = 3).
function frames.frenet(s, t)
  check_dim(s, { [3] = true }, "frenet")
  local v, a = { s:deriv(t, 1) }, { s:deriv(t, 2) }
  local T, speed = unit(v)
  if speed == 0 then error(("bad argument #1 to 'frenet' (the tangent "
    .. "vanishes at t = %g)"):format(t), 2) end
  local b = cross(v, a)
  if dot(b, b) == 0 then error(("bad argument #1 to 'frenet' (the curve is "
    .. "straight at t = %g: no principal normal)"):format(t), 2) end
  local B = unit(b)
  return T, cross(B, T), B
end

--- s:frames(m [, mode [, normal]]) -> an array of m frames evenly spaced in t
-- ("t") or arc length ("length", the default), each { t =, point =,
-- tangent =, normal = } (and binormal = for d = 3). normal is the first
-- frame's normal (d = 3; default: the Frenet normal, or any perpendicular).
-- The first frame's normal as asked: 3 finite numbers, not all zero.
local function check_normal(normal)
  local function bad(why)
    error(("bad argument #3 to 'frames' (normal: %s)"):format(why), 3)
  end
  if type(normal) ~= "table" then
    bad(("a table of 3 numbers expected, got %s"):format(type(normal)))
  end
  if rawlen and rawlen(normal) ~= 3 or not rawlen and #normal ~= 3 then
    bad(("3 coordinates expected, got %d"):format(rawlen and rawlen(normal)
                                                  or #normal))
  end
  local len = 0
  for i = 1, 3 do
    local x = rawget(normal, i)
    if type(x) ~= "number" or x ~= x or x == math.huge or x == -math.huge then
      bad(("coordinate %d is not a finite number (%s)")
          :format(i, x ~= x and "nan" or tostring(x)))
    end
    len = len + x * x
  end
  if len == 0 then bad("the zero vector has no direction") end
end

function frames.frames(s, m, mode, normal)
  local d = check_dim(s, { [2] = true, [3] = true }, "frames")
  local count = tonumber(m)  -- as luaL_checkinteger: "5" and 5.0 count
  if not count or count < 2 or count % 1 ~= 0 then
    error(("bad argument #1 to 'frames' (m must be >= 2, got %s)")
          :format(tostring(m)), 2)
  end
  m = count
  if normal ~= nil then check_normal(normal) end
  mode = mode or "length"
  local ts = {}
  if mode == "length" then
    local total = s:length()
    for i = 0, m - 1 do
      ts[i + 1] = (i == m - 1) and select(2, s:domain())
                  or s:at_length(total * i / (m - 1))
    end
  elseif mode == "t" then
    local t0, t1 = s:domain()
    for i = 0, m - 1 do ts[i + 1] = t0 + (t1 - t0) * i / (m - 1) end
  else
    error(("bad argument #2 to 'frames' (unknown mode '%s' (t or length))")
          :format(tostring(mode)), 2)
  end
  local out = {}
  for i, t in ipairs(ts) do
    out[i] = { t = t, point = { s:eval(t) }, tangent = unit({ s:deriv(t) }) }
  end
  if d == 2 then  -- the plane: the left normal is rotation-minimising
    for _, f in ipairs(out) do f.normal = { -f.tangent[2], f.tangent[1] } end
    return out
  end
  local r = normal and unit(normal)
  if not r then
    local ok, _, N = pcall(frames.frenet, s, ts[1])
    if ok then r = N else  -- straight there: any perpendicular
      local t = out[1].tangent
      local e = math.abs(t[1]) < 0.9 and { 1, 0, 0 } or { 0, 1, 0 }
      r = unit(axpy(e, -dot(e, t), t))
    end
  end
  r = axpy(r, -dot(r, out[1].tangent), out[1].tangent)
  if dot(r, r) <= 1e-24 * dot(normal or r, normal or r) then
    error("bad argument #3 to 'frames' (normal: parallel to the tangent "
          .. "at the start: no normal direction left)", 2)
  end
  r = unit(r)
  out[1].normal, out[1].binormal = r, cross(out[1].tangent, r)
  for i = 1, m - 1 do  -- the double reflection
    local x0, x1 = out[i].point, out[i + 1].point
    local t0, t1 = out[i].tangent, out[i + 1].tangent
    local v1 = axpy(x1, -1, x0)
    local c1 = dot(v1, v1)
    local rL, tL = r, t0
    if c1 > 0 then
      rL = axpy(r, -2 / c1 * dot(v1, r), v1)
      tL = axpy(t0, -2 / c1 * dot(v1, t0), v1)
    end
    local v2 = axpy(t1, -1, tL)
    local c2 = dot(v2, v2)
    r = c2 > 0 and axpy(rL, -2 / c2 * dot(v2, rL), v2) or rL
    out[i + 1].normal, out[i + 1].binormal = r, cross(t1, r)
  end
  return out
end

return frames
