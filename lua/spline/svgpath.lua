--- SVG path data in and out (docs/lua.md, "SVG path data"). Reading: the
-- `d` attribute of SVG 1.1 / SVG 2, every command (M m L l H h V v C c S s
-- Q q T t A a Z z), parsed into cubic Bezier segments, one list per
-- subpath: lines and quadratics exactly (degree elevation), elliptical
-- arcs as cubics within a tolerance (docs/math.md, "Elliptical arcs as
-- cubics"). Writing: a 2-D spline's segments as `M x y C ...`.
local blame = require "spline.blame"

local svgpath = {}

local huge, abs, sqrt = math.huge, math.abs, math.sqrt
local sin, cos, tan, atan2 = math.sin, math.cos, math.tan, math.atan2 or math.atan
local floor, ceil, max, min, pi = math.floor, math.ceil, math.max, math.min, math.pi

-- How many numbers each command takes.
local ARITY = { M = 2, L = 2, H = 1, V = 1, C = 6, S = 4, Q = 4, T = 2,
                A = 7, Z = 0 }

--- A reader of path data: its position, and errors naming the offset (0-
-- based, in bytes) and the character found there.
local function reader(d, fail)
  local r = { pos = 1 }
  function r.fail(what)
    local c = d:sub(r.pos, r.pos)
    fail(("offset %d: %s expected, found %s"):format(r.pos - 1, what,
         c == "" and "the end of the data" or ("'" .. c .. "'")), r.pos - 1)
  end
  function r.space() r.pos = d:match("^[ \t\r\n\f]*()", r.pos) end
  -- white space with at most one comma in it; true if there was a comma
  function r.comma()
    local after = d:match("^[ \t\r\n\f]*,[ \t\r\n\f]*()", r.pos)
    if after then r.pos = after return true end
    r.space()
    return false
  end
  function r.peek() return d:sub(r.pos, r.pos) end
  -- a number of the SVG grammar: sign, digits with at most one point (at
  -- least one digit), an exponent only with digits after it
  function r.number()
    local s = r.pos
    local p = d:match("^[+-]?()", s)
    local q = d:match("^%d*%.%d+()", p) or d:match("^%d+%.?()", p)
    if not q then r.fail("a number") end
    local e = d:match("^[eE][+-]?%d+()", q)
    local v = tonumber(d:sub(s, (e or q) - 1)) * 1.0  -- a float in 5.3+
    if v ~= v or abs(v) == huge then r.fail("a finite number") end
    r.pos = e or q
    return v
  end
  function r.flag()
    local c = r.peek()
    if c ~= "0" and c ~= "1" then r.fail("a flag (0 or 1)") end
    r.pos = r.pos + 1
    return c == "1"
  end
  function r.starts_number() return d:find("^[+-]?%.?%d", r.pos) ~= nil end
  return r
end

-- The arguments of one command: arity numbers (an arc's 4th and 5th are
-- flags), separated by white space and commas.
local function arguments(r, cmd)
  local args = {}
  for i = 1, ARITY[cmd] do
    if i > 1 then r.comma() end
    if cmd == "A" and (i == 4 or i == 5) then args[i] = r.flag()
    else args[i] = r.number() end
  end
  return args
end

--- The commands of d, absolute: a list of subpaths, each { start = {x, y},
-- closed = bool, items = { {"C", x1, y1, x2, y2, x3, y3}, {"A", ...}, ...
-- } } with every point absolute and every shorthand expanded.
local function commands(d, fail)
  local r = reader(d, fail)
  local subpaths, sub = {}, nil
  local x, y, sx, sy = 0, 0, 0, 0
  local last, cx, cy = nil, nil, nil  -- the previous command, its control
  local function new_subpath()
    sub = { start = { x, y }, items = {}, closed = false }
    subpaths[#subpaths + 1] = sub
  end
  local function cubic(x1, y1, x2, y2, x3, y3)
    if sub == nil then new_subpath() end
    sub.items[#sub.items + 1] = { "C", x1, y1, x2, y2, x3, y3 }
    x, y = x3, y3
  end
  local function line(x3, y3)
    cubic(x + (x3 - x) / 3, y + (y3 - y) / 3, x3 + (x - x3) / 3,
          y3 + (y - y3) / 3, x3, y3)
  end
  local function quad(qx, qy, x3, y3)
    cubic(x + 2 * (qx - x) / 3, y + 2 * (qy - y) / 3, x3 + 2 * (qx - x3) / 3,
          y3 + 2 * (qy - y3) / 3, x3, y3)
  end
  r.space()
  if r.pos > #d then return subpaths end
  local c = r.peek()
  if c ~= "M" and c ~= "m" then r.fail("a moveto (M or m)") end
  while r.pos <= #d do
    c = r.peek()
    local up = c:upper()
    if not ARITY[up] then r.fail("a command") end
    r.pos = r.pos + 1
    local rel = c ~= up
    local first = true
    repeat
      r.space()
      local a = arguments(r, up)
      local ox, oy = rel and x or 0, rel and y or 0
      local ctrl_x, ctrl_y
      if up == "M" then
        if first then
          x, y = a[1] + ox, a[2] + oy
          sx, sy = x, y
          sub = nil
        else line(a[1] + ox, a[2] + oy) end
      elseif up == "L" then line(a[1] + ox, a[2] + oy)
      elseif up == "H" then line(a[1] + ox, y)
      elseif up == "V" then line(x, a[1] + oy)
      elseif up == "C" then
        ctrl_x, ctrl_y = a[3] + ox, a[4] + oy
        cubic(a[1] + ox, a[2] + oy, ctrl_x, ctrl_y, a[5] + ox, a[6] + oy)
      elseif up == "S" then
        local x1, y1 = x, y
        if last == "C" or last == "S" then x1, y1 = 2 * x - cx, 2 * y - cy end
        ctrl_x, ctrl_y = a[1] + ox, a[2] + oy
        cubic(x1, y1, ctrl_x, ctrl_y, a[3] + ox, a[4] + oy)
      elseif up == "Q" then
        ctrl_x, ctrl_y = a[1] + ox, a[2] + oy
        quad(ctrl_x, ctrl_y, a[3] + ox, a[4] + oy)
      elseif up == "T" then
        ctrl_x, ctrl_y = x, y
        if last == "Q" or last == "T" then
          ctrl_x, ctrl_y = 2 * x - cx, 2 * y - cy
        end
        quad(ctrl_x, ctrl_y, a[1] + ox, a[2] + oy)
      elseif up == "A" then
        local x3, y3 = a[6] + ox, a[7] + oy
        if x3 ~= x or y3 ~= y then  -- an arc to its own start is omitted
          local e = svgpath.arc_centre(x, y, a[1], a[2], a[3], a[4], a[5],
                                       x3, y3)
          if e == nil then line(x3, y3)
          else
            if sub == nil then new_subpath() end
            sub.items[#sub.items + 1] = { "A", x, y, x3, y3, e }
            x, y = x3, y3
          end
        end
      end
      if up == "M" then up = "L" end
      last, cx, cy = up, ctrl_x, ctrl_y
      first = false
      local comma = r.comma()
      local again = up ~= "Z" and r.starts_number()
      if comma and not again then r.fail("a number") end
    until not again
    if up == "Z" then
      if sub ~= nil then
        if x ~= sx or y ~= sy then line(sx, sy) end
        sub.closed = true
      end
      x, y, sub, last = sx, sy, nil, "Z"
    end
  end
  return subpaths
end

--- The largest distance from a circle of radius 1 of the standard cubic
-- for an arc of angle a: (2/27) sin^6(a/4) / cos^2(a/4) (docs/math.md).
local function arc_error(a)
  local s, c = sin(a / 4), cos(a / 4)
  return 2 / 27 * s ^ 6 / (c * c)
end
svgpath.arc_error = arc_error

-- The angle from u to v, in (-pi, pi].
local function angle(ux, uy, vx, vy)
  return atan2(ux * vy - uy * vx, ux * vx + uy * vy)
end

-- sqrt(a^2 + b^2) without overflow or underflow.
local function hypot(a, b)
  local m = max(abs(a), abs(b))
  if m == 0 or m == huge then return m end
  return m * sqrt((a / m) ^ 2 + (b / m) ^ 2)
end

--- An elliptical arc from (x1, y1) to (x2, y2) in SVG's endpoint form
-- in centre form (SVG 2's implementation notes, F.6.5 and F.6.6): { cx,
-- cy, rx, ry, phi (radians), theta (the start angle), delta (signed) },
-- radii too small for the chord scaled up (the centre then exactly the
-- chord's midpoint); nil for zero radii, or a chord too small for the
-- radii to resolve (a straight line).
function svgpath.arc_centre(x1, y1, rx, ry, phi_deg, large, sweep, x2, y2)
  rx, ry = abs(rx), abs(ry)
  if rx == 0 or ry == 0 then return nil end
  local phi = (phi_deg % 360) * pi / 180
  local cp, sp = cos(phi), sin(phi)
  local hx, hy = (x1 - x2) / 2, (y1 - y2) / 2
  local x1p, y1p = cp * hx + sp * hy, -sp * hx + cp * hy
  -- root = sqrt(Lambda), Lambda = (x1'/rx)^2 + (y1'/ry)^2, without
  -- overflow or underflow (radii of 1e-300 for a chord of 1, a chord of
  -- 1e-320 for radii of 3)
  local ax, ay = x1p / rx, y1p / ry
  local root = hypot(ax, ay)
  if root == 0 then return nil end  -- a chord below the radii's resolution
  local cxp, cyp = 0, 0
  if root >= 1 then
    rx, ry = rx * root, ry * root
  else
    -- F.6.5.2 divided through by rx^2 ry^2: the factor is
    -- sqrt(1 - Lambda) / root, applied to (rx y1'/ry, -ry x1'/rx)
    local c = sqrt((1 - root) * (1 + root))
    if large == sweep then c = -c end
    cxp, cyp = c * rx * (ay / root), -c * ry * (ax / root)
  end
  local ux, uy = (x1p - cxp) / rx, (y1p - cyp) / ry
  local vx, vy = (-x1p - cxp) / rx, (-y1p - cyp) / ry
  local delta = angle(ux, uy, vx, vy)
  if not sweep and delta > 0 then delta = delta - 2 * pi
  elseif sweep and delta < 0 then delta = delta + 2 * pi end
  return { cx = cp * cxp - sp * cyp + (x1 + x2) / 2,
           cy = sp * cxp + cp * cyp + (y1 + y2) / 2,
           rx = rx, ry = ry, phi = phi, theta = atan2(uy, ux),
           delta = delta }
end

-- The half-widths of an arc's whole ellipse's box.
local function reach(e)
  local c, s = cos(e.phi), sin(e.phi)
  return hypot(e.rx * c, e.ry * s), hypot(e.rx * s, e.ry * c)
end

-- The diagonal of the box of every point the commands name, an arc by
-- its whole ellipse's box: the path's size.
local function size_of(subpaths)
  local lo, hi = { huge, huge }, { -huge, -huge }
  local function add(px, py, wx, wy)
    wx, wy = wx or 0, wy or 0
    lo[1], lo[2] = min(lo[1], px - wx), min(lo[2], py - wy)
    hi[1], hi[2] = max(hi[1], px + wx), max(hi[2], py + wy)
  end
  for _, sub in ipairs(subpaths) do
    add(sub.start[1], sub.start[2])
    for _, it in ipairs(sub.items) do
      if it[1] == "C" then
        add(it[2], it[3]) add(it[4], it[5]) add(it[6], it[7])
      else
        add(it[6].cx, it[6].cy, reach(it[6]))
      end
    end
  end
  if lo[1] > hi[1] then return 0 end
  return hypot(hi[1] - lo[1], hi[2] - lo[2])
end

--- The arc e (arc_centre's) from (x1, y1) to (x2, y2) as cubics through
-- add(x1, y1, x2, y2, x3, y3): the fewest equal pieces each within tol
-- of the ellipse, by the circle's error scaled by the larger radius.
function svgpath.arc_cubics(e, x1, y1, x2, y2, tol, add)
  local n = max(1, ceil(abs(e.delta) / (pi / 2)))
  -- tol relative to the larger radius; one that underflows (a path of
  -- subnormal size) as 1e-9 of it. parse's floor on tol (1e-12 of the
  -- size, which is at least twice the larger radius) keeps n below 100
  -- per turn.
  local rel = tol / max(e.rx, e.ry)
  if not (rel > 0) then rel = 1e-9 end
  while arc_error(abs(e.delta) / n) > rel and n < 4096 do n = n + 1 end
  local cp, sp = cos(e.phi), sin(e.phi)
  local function at(t)  -- the ellipse's point and derivative at angle t
    local c, s = cos(t), sin(t)
    return e.cx + cp * e.rx * c - sp * e.ry * s,
           e.cy + sp * e.rx * c + cp * e.ry * s,
           -cp * e.rx * s - sp * e.ry * c, -sp * e.rx * s + cp * e.ry * c
  end
  local step = e.delta / n
  local k = 4 / 3 * tan(step / 4)
  local px, py, pdx, pdy = x1, y1, select(3, at(e.theta))
  for i = 1, n do
    local qx, qy, qdx, qdy = at(e.theta + i * step)
    if i == n then qx, qy = x2, y2 end  -- the end exactly
    add(px + k * pdx, py + k * pdy, qx - k * qdx, qy - k * qdy, qx, qy)
    px, py, pdx, pdy = qx, qy, qdx, qdy
  end
end

--- Path data into subpaths of cubic segments: a list of { segments =
-- { {{x0, y0}, {x1, y1}, {x2, y2}, {x3, y3}}, ... }, closed = bool }; an
-- arc within tol (default 1e-9 of the path's size) of its ellipse.
-- fail(msg, offset) is called for bad data (offset: 0-based, in bytes)
-- and tol_fail(size) for a tol below 1e-12 of the path's size (neither
-- returns).
function svgpath.parse(d, tol, fail, tol_fail)
  local subpaths = commands(d, fail)
  local size = size_of(subpaths)
  if tol ~= nil and tol < 1e-12 * size then tol_fail(size) end
  tol = tol or 1e-9 * size
  local out = {}
  for _, sub in ipairs(subpaths) do
    local segs = {}
    local x, y = sub.start[1], sub.start[2]
    local function add(x1, y1, x2, y2, x3, y3)
      segs[#segs + 1] = { { x, y }, { x1, y1 }, { x2, y2 }, { x3, y3 } }
      x, y = x3, y3
    end
    for _, it in ipairs(sub.items) do
      if it[1] == "C" then add(it[2], it[3], it[4], it[5], it[6], it[7])
      else svgpath.arc_cubics(it[6], it[2], it[3], it[4], it[5], tol, add) end
    end
    if #segs > 0 then out[#out + 1] = { segments = segs, closed = sub.closed } end
  end
  return out
end

--- A number with `digits` significant digits, without a trailing ".0".
local function num(v, digits)
  if v == 0 then return "0" end  -- also -0
  return ("%." .. digits .. "g"):format(v)
end

--- The path data of a spline's segments: M x y C ... (absolute), each
-- point through map(x, y) (default: as it is) and coordinates a, b of
-- each point (default 1, 2); Z after a curve that ends where it started
-- (so that a renderer joins its ends as a closed subpath's).
function svgpath.write(s, digits, map, a, b)
  a, b = a or 1, b or 2
  local out, segs = {}, s:bezier()
  local first, last = segs[1][1], segs[#segs][4]
  local function pt(p)
    local x, y = p[a], p[b]
    if map then x, y = map(x, y) end
    return num(x, digits) .. " " .. num(y, digits)
  end
  for k, seg in ipairs(segs) do
    if k == 1 then out[1] = "M " .. pt(seg[1]) end
    out[#out + 1] = ("C %s %s %s"):format(pt(seg[2]), pt(seg[3]), pt(seg[4]))
  end
  if s:closed() or pt(first) == pt(last) then out[#out + 1] = "Z" end
  return table.concat(out, " ")
end

local READ = { name = "svg_path", points = 1, opts = 2 }
local WRITE = { name = "svg_path", opts = 1 }  -- a method: self uncounted

local function check_keys(opts, known, who)
  if opts == nil then return {} end
  if type(opts) ~= "table" then
    blame.fail(who, "opts", "table of options expected, got %s", type(opts))
  end
  for k in pairs(opts) do
    if not known[k] then
      blame.fail(who, "opts", "unknown option '%s'", tostring(k))
    end
  end
  return opts
end

--- spline.svg_path(d [, opts]): one spline per subpath (from_bezier makes
-- them); opts.tol (an arc's distance from its ellipse, default 1e-9 of
-- the path's size, at least 1e-12 of it), opts.closed = "periodic" (a
-- closed subpath as a periodic spline; default "open", a curve that ends
-- where it started).
function svgpath.reader(from_bezier)
  return function(d, opts)
    if type(d) ~= "string" then
      blame.fail(READ, "points", "path data (a string) expected, got %s",
                 type(d))
    end
    opts = check_keys(opts, { tol = true, closed = true }, READ)
    local closed = opts.closed
    if closed ~= nil and closed ~= "periodic" and closed ~= "open" then
      blame.fail(READ, "opts", "opts.closed: 'periodic' or 'open' expected, "
                 .. "got %s", tostring(closed))
    end
    local tol = opts.tol
    if tol ~= nil and not (type(tol) == "number" and tol > 0 and tol < huge)
    then
      blame.fail(READ, "opts", "opts.tol: a positive finite number "
                 .. "expected, got %s", tostring(tol))
    end
    local function fail(msg) blame.fail(READ, "points", "%s", msg) end
    local function tol_fail(size)
      blame.fail(READ, "opts", "opts.tol = %g is below 1e-12 of the path's "
                 .. "size (%.17g): rounding is of that order", tol, size)
    end
    local out = {}
    for i, sub in ipairs(svgpath.parse(d, tol, fail, tol_fail)) do
      out[i] = from_bezier(sub.segments, { periodic = sub.closed
                                           and closed == "periodic" })
    end
    return out
  end
end

--- s:svg_path([opts]): the path data of a 2-D spline, absolute, with
-- opts.digits significant digits (default 17: the doubles exactly).
function svgpath.method(s, opts)
  opts = check_keys(opts, { digits = true }, WRITE)
  local digits = opts.digits or 17
  if type(digits) ~= "number" or digits ~= floor(digits) or digits < 1
     or digits > 17 then
    blame.fail(WRITE, "opts", "opts.digits: an integer from 1 to 17 "
               .. "expected, got %s", tostring(digits))
  end
  if s:dim() ~= 2 then
    blame.raise(("svg_path: SVG paths are 2-D, the spline has dimension %d")
                :format(s:dim()))
  end
  return svgpath.write(s, floor(digits))
end

return svgpath
