--- SVG pictures of keyframe curves (spline.keys), with no dependency: a
-- sheet of panels, each a curve's graph over time (one line per
-- coordinate), its keys as dots and, when asked, the handles: the Bezier
-- control points each side of a key, at (t +- w dt, v +- w dt m). Used by
-- `make pictures` (docs/img/keys.svg) and `spline keys FILE`.
--
--   local text = keys_svg.sheet { title = "...", columns = 3, width = 260,
--     height = 170, panels = { { title = "auto", curve = c,
--                                handles = true, from = 0, to = 8 } } }
-- (from and to: the times drawn, beyond the keys too; default the keys')
local svg = require "spline.draw.svg"

local M = {}

local MARGIN, GAP, HEADER, SAMPLES = 30, 24, 22, 400

local function fmt(...) return string.format(...) end

local function esc(s)
  return (tostring(s):gsub("&", "&amp;"):gsub("<", "&lt;"):gsub(">", "&gt;"))
end

local function coords(v) return type(v) == "number" and { v } or v end

-- The handles of key k (from c:keys()) on both sides: { {t, v}, ... } per
-- coordinate, the arriving one first (none beyond the ends, none on a
-- constant side).
local function handles(list, i, j)
  local k, out = list[i], {}
  local prev, nxt = list[i - 1], list[i + 1]
  if prev and prev.out_mode ~= "constant" then
    local dt = k.t - prev.t
    local w = k.in_weight * dt
    out[#out + 1] = { k.t - w, coords(k.v)[j] - w * coords(k.in_slope)[j] }
  end
  if nxt and k.out_slope then
    local dt = nxt.t - k.t
    local w = k.out_weight * dt
    out[#out + 1] = { k.t + w, coords(k.v)[j] + w * coords(k.out_slope)[j] }
  end
  return out
end

-- The times a panel draws: panel.from .. panel.to, or the keys' domain.
local function span_of(panel)
  local a, b = panel.curve:domain()
  return panel.from or a, panel.to or b
end

-- The box of a panel: its curve's range over its span, and its handles.
local function box_of(panel)
  local c = panel.curve
  local t0, t1 = span_of(panel)
  local lo, hi = c:range(t0, t1)
  lo, hi = coords(lo), coords(hi)
  local vlo, vhi = math.huge, -math.huge
  for j = 1, #lo do vlo, vhi = math.min(vlo, lo[j]), math.max(vhi, hi[j]) end
  if panel.handles then
    local list = c:keys()
    for i = 1, #list do
      for j = 1, #lo do
        for _, h in ipairs(handles(list, i, j)) do
          t0, t1 = math.min(t0, h[1]), math.max(t1, h[1])
          vlo, vhi = math.min(vlo, h[2]), math.max(vhi, h[2])
        end
      end
    end
  end
  if vhi - vlo < 1e-12 then vlo, vhi = vlo - 1, vhi + 1 end
  return t0, t1, vlo, vhi
end

--- The SVG text of a sheet (module header).
function M.sheet(spec)
  local w, h = spec.width or 260, spec.height or 170
  local n = #spec.panels
  local columns = math.max(1, math.min(spec.columns or 3, n))
  local rows = math.ceil(n / columns)
  local W = 2 * MARGIN + columns * w + (columns - 1) * GAP
  local H = MARGIN + rows * (HEADER + h) + (rows - 1) * GAP + MARGIN
  local out = { fmt('<svg xmlns="http://www.w3.org/2000/svg" width="%d" '
                    .. 'height="%d" viewBox="0 0 %d %d" '
                    .. 'font-family="sans-serif" font-size="13">', W, H, W, H),
                '<rect width="100%" height="100%" fill="white"/>' }
  if spec.title then
    out[#out + 1] = fmt('<text x="%d" y="%d" font-size="15">%s</text>',
                        MARGIN, MARGIN - 10, esc(spec.title))
  end
  for p, panel in ipairs(spec.panels) do
    local c = panel.curve
    local px = MARGIN + ((p - 1) % columns) * (w + GAP)
    local py = MARGIN + math.floor((p - 1) / columns) * (HEADER + h + GAP)
    local t0, t1, vlo, vhi = box_of(panel)
    local pad = 0.06
    local dtb, dvb = (t1 - t0) * pad, (vhi - vlo) * pad
    t0, t1, vlo, vhi = t0 - dtb, t1 + dtb, vlo - dvb, vhi + dvb
    local function X(t) return px + (t - t0) / (t1 - t0) * w end
    local function Y(v) return py + HEADER + h - (v - vlo) / (vhi - vlo) * h end
    out[#out + 1] = fmt('<g class="panel" id="panel%d">', p)
    out[#out + 1] = fmt('<text x="%d" y="%d">%s</text>', px, py + 14,
                        esc(panel.title or ""))
    out[#out + 1] = fmt('<rect x="%d" y="%d" width="%d" height="%d" '
                        .. 'fill="none" stroke="#ccc"/>', px, py + HEADER, w, h)
    local a, b = span_of(panel)
    local list = c:keys()
    local d = c:dim()
    for j = 1, d do
      local color = svg.COLORS[(j - 1) % #svg.COLORS + 1]
      local pts = {}
      for i = 0, SAMPLES do
        local t = a + (b - a) * i / SAMPLES
        local v = { c:eval(t) }
        pts[#pts + 1] = fmt("%.1f,%.1f", X(t), Y(v[j]))
      end
      out[#out + 1] = fmt('<polyline fill="none" stroke="%s" '
                          .. 'stroke-width="2" points="%s"/>', color,
                          table.concat(pts, " "))
      for i, k in ipairs(list) do
        local kx, ky = X(k.t), Y(coords(k.v)[j])
        if panel.handles then
          for _, hd in ipairs(handles(list, i, j)) do
            out[#out + 1] = fmt('<line x1="%.1f" y1="%.1f" x2="%.1f" '
                                .. 'y2="%.1f" stroke="#888"/>', kx, ky,
                                X(hd[1]), Y(hd[2]))
            out[#out + 1] = fmt('<circle cx="%.1f" cy="%.1f" r="2.5" '
                                .. 'fill="white" stroke="#888"/>', X(hd[1]),
                                Y(hd[2]))
          end
        end
        out[#out + 1] = fmt('<circle cx="%.1f" cy="%.1f" r="3.5" '
                            .. 'fill="black"/>', kx, ky)
      end
    end
    out[#out + 1] = "</g>"
  end
  out[#out + 1] = "</svg>"
  return table.concat(out, "\n") .. "\n"
end

return M
