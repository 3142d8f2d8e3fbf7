--- SVG pictures of splines, with no dependency: a sheet of panels on one
-- scale, each with curves (cubic Bezier paths, exact), the points as
-- markers, tangents as arrows, the knots as ticks on a strip, axes and
-- titles. A 1-D spline y(t) is drawn as its graph (t, y) with the axes
-- scaled apart; a 2-D one as it is, x and y on one scale; a 3-D one as its
-- three projections (xy, xz, yz) side by side in one panel. Every panel of
-- a sheet has the same scale, so variants compare by eye. Used by
-- examples/plot.lua and the `spline` command (bin/spline). Like the rest of
-- the module it runs under Lua 5.1, 5.3, 5.4 and LuaJIT.
--
--   local text = svg.sheet {
--     title = "...", columns = 3, width = 400, height = 300,
--     panels = { { title = { "line 1", "line 2" },
--                  curves = { { spline = s, label = "c2", points = true,
--                               arrows = 20, knots = true } } } } }
local graph = require "spline.draw.graph"
local svgpath = require "spline.svgpath"

local svg = {}

--- The colours curves take in turn.
svg.COLORS = { "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
               "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf" }

local PROJECTIONS = { [2] = { { 1, 2 } }, [3] = { { 1, 2 }, { 1, 3 }, { 2, 3 } } }
local AXIS = { "x", "y", "z" }
local MARGIN, LINE, GAP, ARROW = 30, 16, 24, 28
local AXES_LEFT, AXES_BOTTOM, STRIP, INSET = 44, 16, 12, 6

local function esc(s)
  return (tostring(s):gsub('[&<>"]', { ["&"] = "&amp;", ["<"] = "&lt;",
                                       [">"] = "&gt;", ['"'] = "&quot;" }))
end

local function fmt(...) return string.format(...) end

-- Nice tick values in [a, b]: about `count` of them, steps of 1, 2 or 5
-- times a power of ten.
local function ticks(a, b, count)
  local span = b - a
  if not (span > 0) then return {} end
  local raw = span / count
  local p = 10 ^ math.floor(math.log(raw) / math.log(10))
  local step = p
  for _, m in ipairs { 1, 2, 5, 10 } do
    if m * p >= raw then step = m * p break end
  end
  local out = {}
  for i = math.ceil(a / step), math.floor(b / step) do
    out[#out + 1] = i * step
  end
  return out
end

local function label_of(v)
  if math.abs(v) < 1e-12 then v = 0 end
  return fmt("%.6g", v)
end

-- The curves of every panel, each with the spline it is drawn from (the
-- graph of a 1-D spline) and the sheet's dimension.
local function prepare(spec)
  local dim, free
  for _, panel in ipairs(spec.panels) do
    for _, c in ipairs(panel.curves or {}) do
      local d = c.spline:dim()
      if d > 3 then
        error(("svg: a curve of dimension %d cannot be drawn (1, 2 or 3)")
              :format(d), 3)
      end
      c.view = c.view or d == 1 and graph.of(c.spline) or c.spline
      if dim and dim ~= math.max(d, 2) then
        error("svg: every curve of a sheet needs the same dimension", 3)
      end
      dim, free = math.max(d, 2), free or d == 1
    end
  end
  return dim or 2, spec.aspect == "free" or (spec.aspect == nil and free)
end

-- The box of every curve in each projection: { lo = {a, b}, hi = {a, b} }.
local function extents(spec, projections)
  local box = {}
  for p, pr in ipairs(projections) do
    box[p] = { lo = { math.huge, math.huge }, hi = { -math.huge, -math.huge } }
    for _, panel in ipairs(spec.panels) do
      for _, c in ipairs(panel.curves or {}) do
        local lo, hi = c.view:bounds()
        for i = 1, 2 do
          local j = pr[i]
          box[p].lo[i] = math.min(box[p].lo[i], lo[j])
          box[p].hi[i] = math.max(box[p].hi[i], hi[j])
        end
      end
    end
  end
  return box
end

-- The scales (pixels per unit, x and y) every panel of the sheet uses.
local function scales(box, w, h, free)
  local sx, sy = math.huge, math.huge
  for _, b in ipairs(box) do
    local dx, dy = b.hi[1] - b.lo[1], b.hi[2] - b.lo[2]
    if dx > 0 then sx = math.min(sx, w / dx) end
    if dy > 0 then sy = math.min(sy, h / dy) end
  end
  if free then
    if sx == math.huge then sx = 1 end
    if sy == math.huge then sy = 1 end
    return sx, sy
  end
  local s = math.min(sx, sy)
  if s == math.huge then s = 1 end
  return s, s
end

-- A projection's map from data to pixels, centred in its area.
local function mapper(b, x0, y0, w, h, sx, sy)
  local cx, cy = 0.5 * (b.lo[1] + b.hi[1]), 0.5 * (b.lo[2] + b.hi[2])
  return function(x, y)
    return x0 + 0.5 * w + (x - cx) * sx, y0 + 0.5 * h - (y - cy) * sy
  end, function(px, py)  -- and back
    return cx + (px - x0 - 0.5 * w) / sx, cy - (py - y0 - 0.5 * h) / sy
  end
end

-- A frame round an area with ticks and numbers on its left and bottom
-- edges; unmap takes pixels back to data.
local function axes(out, x0, y0, w, h, unmap, count)
  out[#out + 1] = fmt('<rect x="%.1f" y="%.1f" width="%.1f" height="%.1f" '
                      .. 'fill="none" stroke="#ccc"/>', x0, y0, w, h)
  local xa, yb = unmap(x0, y0)
  local xb, ya = unmap(x0 + w, y0 + h)
  for _, v in ipairs(ticks(xa, xb, count)) do
    local px = x0 + w * (v - xa) / (xb - xa)
    out[#out + 1] = fmt('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" '
                        .. 'stroke="#ccc"/><text x="%.1f" y="%.1f" '
                        .. 'text-anchor="middle" fill="#777" font-size="10">'
                        .. '%s</text>', px, y0 + h, px, y0 + h + 4, px,
                        y0 + h + 13, label_of(v))
  end
  for _, v in ipairs(ticks(ya, yb, math.max(2, math.floor(count * h / w)))) do
    local py = y0 + h - h * (v - ya) / (yb - ya)
    out[#out + 1] = fmt('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" '
                        .. 'stroke="#ccc"/><text x="%.1f" y="%.1f" '
                        .. 'text-anchor="end" fill="#777" font-size="10">'
                        .. '%s</text>', x0 - 4, py, x0, py, x0 - 6, py + 3,
                        label_of(v))
  end
end

-- The curve as one path: its Bezier control points, mapped to pixels
-- (an affine map, so the path is still the curve), 7 digits.
local function curve_path(out, s, map, a, b, color, width)
  out[#out + 1] = fmt('<path d="%s" fill="none" stroke="%s" '
                      .. 'stroke-width="%g" stroke-linejoin="round"/>',
                      svgpath.write(s, 7, map, a, b), color, width)
end

-- Dots at the points: smaller and fainter the more there are, so that a
-- thousand do not hide the curve; past 200, one path of them all (a
-- renderer draws that far faster than as many circles).
local function markers(out, pts, map, a, b, color)
  if #pts <= 200 then
    local r = #pts <= 50 and 4 or 2.5
    for _, p in ipairs(pts) do
      local x, y = map(p[a], p[b])
      out[#out + 1] = fmt('<circle cx="%.1f" cy="%.1f" r="%g" fill="%s"/>',
                          x, y, r, color)
    end
    return
  end
  local d = {}
  for k, p in ipairs(pts) do
    local x, y = map(p[a], p[b])
    d[k] = fmt("M%.1f,%.1fm-1.2,0a1.2,1.2 0 1,0 2.4,0a1.2,1.2 0 1,0 -2.4,0", x, y)
  end
  out[#out + 1] = fmt('<path d="%s" fill="%s" fill-opacity="0.5"/>',
                      table.concat(d), color)
end

local function arrows(out, c, map, a, b, sx, sy, most, marker)
  local pts, tangents = c.view:points(), c.view:tangents()
  local step = math.max(1, math.ceil(#pts / most))
  for k = 1, #pts, step do
    local p, v = pts[k], tangents[k]
    local ux, uy = v[a] * sx, -v[b] * sy
    local len = math.sqrt(ux * ux + uy * uy)
    if len > 1e-12 then
      local x0, y0 = map(p[a], p[b])
      out[#out + 1] = fmt('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" '
                          .. 'stroke="%s" stroke-width="1.5" '
                          .. 'marker-end="url(#%s)"/>', x0, y0,
                          x0 + ARROW * ux / len, y0 + ARROW * uy / len,
                          c.color, marker)
    end
  end
end

-- The knots of a curve as ticks on a strip of width w at y.
local function strip(out, c, x0, y, w)
  local T = c.spline:knots()
  local t0, t1 = T[1], T[#T]
  out[#out + 1] = fmt('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" '
                      .. 'stroke="#bbb"/>', x0, y, x0 + w, y)
  local d = {}
  for k = 1, #T do
    local x = x0 + w * (T[k] - t0) / (t1 - t0)
    d[k] = fmt("M%.2f,%.1f v-6", x, y + 3)
  end
  out[#out + 1] = fmt('<path d="%s" stroke="%s" stroke-width="%g"/>',
                      table.concat(d, " "), c.color, #T <= 200 and 1 or 0.4)
end

-- How tall a panel's parts are.
local function panel_layout(panel, spec)
  local lines = panel.title
  if type(lines) == "string" then lines = { lines } end
  lines = lines or {}
  local curves = panel.curves or {}
  local legend = false
  for _, c in ipairs(curves) do if c.label then legend = true end end
  local strips = 0
  for _, c in ipairs(curves) do if c.knots then strips = strips + 1 end end
  local header = #lines * LINE + (legend and LINE or 0)
  local footer = (spec.axes and AXES_BOTTOM or 0) + strips * STRIP
  return lines, legend, header, footer
end

--- The SVG text of a sheet (module header). spec: panels (each with
-- title, a string or lines; curves, each with spline, color, label,
-- width, points (true, or a colour), arrows (true, or how many at most),
-- knots (true: a strip of ticks), line (false: no curve drawn, only its
-- points), view (what is drawn instead of the spline: bounds, bezier,
-- points, tangents, as a spline's)); title; columns; width and height of a
-- panel's plot area (for 3-D, of each projection); aspect ("equal" or
-- "free"; default: free for 1-D, equal otherwise); axes (default true);
-- names (the axes' names, default x, y, z).
function svg.sheet(spec)
  local dim, free = prepare(spec)
  local projections = PROJECTIONS[dim]
  local np = #projections
  local w, h = spec.width or (dim == 3 and 260 or 400), spec.height or 300
  local axes_on = spec.axes ~= false
  spec.axes = axes_on
  local names = spec.names or AXIS
  local box = extents(spec, projections)
  local sx, sy = scales(box, w - 2 * INSET, h - 2 * INSET, free)
  local n = #spec.panels
  local columns = spec.columns or (dim == 3 and math.min(n, 2))
                  or math.ceil(math.sqrt(n))
  columns = math.max(1, math.min(columns, n))
  local left = axes_on and AXES_LEFT or 0
  local sub_gap = axes_on and AXES_LEFT or 12
  local cell_w = left + np * w + (np - 1) * sub_gap
  local header, footer = 0, 0
  for _, panel in ipairs(spec.panels) do
    local _, _, hd, ft = panel_layout(panel, spec)
    header, footer = math.max(header, hd), math.max(footer, ft)
  end
  local cell_h = header + (header > 0 and 6 or 0) + h + footer
  local rows = math.ceil(n / columns)
  local top = MARGIN
  local W = 2 * MARGIN + columns * cell_w + (columns - 1) * GAP
  local H = top + rows * cell_h + (rows - 1) * GAP + MARGIN
  local out = { fmt('<svg xmlns="http://www.w3.org/2000/svg" width="%d" '
                    .. 'height="%d" viewBox="0 0 %d %d" '
                    .. 'font-family="sans-serif" font-size="13">',
                    W, H, W, H),
                '<rect width="100%" height="100%" fill="white"/>' }
  if spec.title then
    out[#out + 1] = fmt('<text x="%d" y="%d" font-size="15">%s</text>',
                        MARGIN, MARGIN - 10, esc(spec.title))
  end
  local colors, defs = {}, {}
  for _, panel in ipairs(spec.panels) do
    for i, c in ipairs(panel.curves or {}) do
      c.color = c.color or svg.COLORS[(i - 1) % #svg.COLORS + 1]
      if c.arrows and not colors[c.color] then
        colors[c.color] = "a" .. (#defs + 1)
        defs[#defs + 1] = fmt('<marker id="%s" markerWidth="8" '
                              .. 'markerHeight="8" refX="6" refY="3" '
                              .. 'orient="auto"><path d="M0,0 L6,3 L0,6 z" '
                              .. 'fill="%s"/></marker>', colors[c.color],
                              c.color)
      end
    end
  end
  if #defs > 0 then out[#out + 1] = "<defs>" .. table.concat(defs) .. "</defs>" end
  for p, panel in ipairs(spec.panels) do
    local col, row = (p - 1) % columns, math.floor((p - 1) / columns)
    local px = MARGIN + col * (cell_w + GAP)
    local py = top + row * (cell_h + GAP)
    local lines, legend = panel_layout(panel, spec)
    out[#out + 1] = fmt('<g class="panel" id="panel%d">', p)
    for i, line in ipairs(lines) do
      out[#out + 1] = fmt('<text x="%d" y="%d"%s>%s</text>', px,
                          py + 12 + (i - 1) * LINE,
                          i == 1 and "" or ' font-size="11" fill="#444"',
                          esc(line))
    end
    if legend then
      local x = px
      for _, c in ipairs(panel.curves) do
        if c.label then
          out[#out + 1] = fmt('<text x="%d" y="%d" fill="%s">%s</text>', x,
                              py + 12 + #lines * LINE, c.color, esc(c.label))
          x = x + math.max(150, 8 * #c.label + 20)
        end
      end
    end
    local ay = py + header + (header > 0 and 6 or 0)
    for q, pr in ipairs(projections) do
      local ax = px + left + (q - 1) * (w + sub_gap)
      local map, unmap = mapper(box[q], ax, ay, w, h, sx, sy)
      if axes_on then axes(out, ax, ay, w, h, unmap, math.max(2, math.floor(w / 80))) end
      if np > 1 then
        out[#out + 1] = fmt('<text x="%.1f" y="%.1f" fill="#777" '
                            .. 'font-size="11">%s%s</text>', ax + 4, ay + 13,
                            names[pr[1]], names[pr[2]])
      end
      for _, c in ipairs(panel.curves or {}) do
        if c.line ~= false then
          curve_path(out, c.view, map, pr[1], pr[2], c.color, c.width or 2)
        end
      end
      for _, c in ipairs(panel.curves or {}) do
        if c.arrows then
          arrows(out, c, map, pr[1], pr[2], sx, sy,
                 c.arrows == true and math.huge or c.arrows, colors[c.color])
        end
      end
      for _, c in ipairs(panel.curves or {}) do
        if c.points then
          markers(out, c.view:points(), map, pr[1], pr[2],
                  c.points == true and "black" or c.points)
        end
      end
    end
    local sy0 = ay + h + (axes_on and AXES_BOTTOM or 0) + STRIP / 2
    for _, c in ipairs(panel.curves or {}) do
      if c.knots then
        strip(out, c, px + left, sy0, cell_w - left)
        sy0 = sy0 + STRIP
      end
    end
    out[#out + 1] = "</g>"
  end
  out[#out + 1] = "</svg>\n"
  return table.concat(out, "\n")
end

return svg
