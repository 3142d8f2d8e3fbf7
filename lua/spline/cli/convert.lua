--- spline convert IN OUT (docs/cli.md, "spline convert"): a curve from one
-- format into another. IN: points (a data file or a Tiled map's object,
-- fitted with the command line's fit options), an SVG file (every path
-- element's d, through spline.svg_path), or a Godot Curve2D / Curve3D
-- resource (.tres, .tscn). OUT, chosen by its extension: .svg (the
-- curves as one path element), .json (Bezier control points), .tres (a
-- Godot resource). Every number is written with 17 significant digits,
-- so a conversion loses nothing but the formats' own limits.
local spline = require "spline"
local svgpath = require "spline.svgpath"
local fail = require "spline.cli.fail"
local report = require "spline.cli.report"
local commands = require "spline.cli.commands"
local data = require "spline.cli.data"

local convert = {}

local function num(v) return ("%.17g"):format(v) end

local where = data.where

-- The value of attribute name in a tag's text, and where it starts.
local function attribute(tag, name)
  local at, q = tag:match("%s" .. name .. "%s*=%s*()([\"'])")
  if not at then return nil end
  local close = tag:find(q, at + 1, true)
  return tag:sub(at + 1, (close or #tag + 1) - 1), at + 1
end

-- The XML's five entities and character references in an attribute.
local function unescape(v)
  return (v:gsub("&#x(%x+);", function(h) return string.char(tonumber(h, 16) % 256) end)
           :gsub("&#(%d+);", function(d) return string.char(tonumber(d) % 256) end)
           :gsub("&lt;", "<"):gsub("&gt;", ">"):gsub("&quot;", '"')
           :gsub("&apos;", "'"):gsub("&amp;", "&"))
end

-- An SVG file's curves: every <path>'s d (transforms are not applied),
-- and the root's width, height and viewBox for the output.
local function from_svg(path, text)
  local curves, frame = {}, nil
  local root = text:match("<svg(%f[%s>][^>]*)>") or ""
  frame = { width = attribute(root, "width"), height = attribute(root, "height"),
            viewBox = attribute(root, "viewBox") }
  for start, tag in text:gmatch("()<path(%f[%s/>][^>]*)>") do
    local d, at = attribute(tag, "d")
    if d then
      d = unescape(d)
      local function bad(msg, offset)
        local l, c = where(text, start + 5 + at - 1 + offset)
        fail.data("%s:%d:%d: path data: %s", path, l, c, msg)
      end
      for _, sub in ipairs(svgpath.parse(d, nil, bad)) do
        curves[#curves + 1] = spline.from_bezier(sub.segments)
      end
    end
  end
  if #curves == 0 then fail.data("%s:1:1: no path element with a curve", path) end
  return curves, frame
end

-- A Godot resource's curve: "points" (in, out, position per point) and
-- Curve3D's "tilts".
local function from_godot(path, text)
  local at, dim, list = text:match('()"points"%s*:%s*%a*Vector([23])Array%(([^)]*)%)')
  if not at then
    fail.data("%s:1:1: no Curve2D/Curve3D \"points\" array", path)
  end
  local d, nums = tonumber(dim), {}
  for v in list:gmatch("[^,%s]+") do
    local x = tonumber(v)
    if not x then
      local l, c = where(text, at)
      fail.data("%s:%d:%d: '%s' in \"points\" is not a number", path, l, c, v)
    end
    nums[#nums + 1] = x
  end
  if #nums % (3 * d) ~= 0 or #nums < 6 * d then
    local l, c = where(text, at)
    fail.data("%s:%d:%d: \"points\" has %d numbers: in, out and position of "
              .. "at least 2 points, %d numbers each, expected", path, l, c,
              #nums, 3 * d)
  end
  local points, ins, outs = {}, {}, {}
  for i = 0, #nums // (3 * d) - 1 do
    local function vec(k)
      local v = {}
      for j = 1, d do v[j] = nums[(3 * i + k) * d + j] end
      return v
    end
    ins[i + 1], outs[i + 1], points[i + 1] = vec(0), vec(1), vec(2)
  end
  return { spline.from_godot(points, ins, outs) }
end

-- What IN is: "svg", "godot" or "points".
local function kind_of(path, text)
  if path:match("%.svg$") or text:find("^%s*<") then return "svg" end
  if path:match("%.tres$") or path:match("%.tscn$") then return "godot" end
  return "points"
end

-- The curves' box (2-D), with a margin of 5% of the larger side.
local function frame_of(curves)
  local lo, hi = { math.huge, math.huge }, { -math.huge, -math.huge }
  for _, s in ipairs(curves) do
    local a, b = s:bounds()
    for j = 1, 2 do lo[j], hi[j] = math.min(lo[j], a[j]), math.max(hi[j], b[j]) end
  end
  local m = 0.05 * math.max(hi[1] - lo[1], hi[2] - lo[2], 1e-300)
  local w, h = hi[1] - lo[1] + 2 * m, hi[2] - lo[2] + 2 * m
  return { viewBox = ("%s %s %s %s"):format(num(lo[1] - m), num(lo[2] - m),
                                            num(w), num(h)),
           width = ("%.0f"):format(400), height = ("%.0f"):format(400 * h / w) }
end

local function to_svg(curves, frame)
  for _, s in ipairs(curves) do
    if s:dim() ~= 2 then
      fail.data("an SVG path is 2-D; the curve has dimension %d", s:dim())
    end
  end
  frame = frame and frame.viewBox and frame or frame_of(curves)
  local parts = {}
  for i, s in ipairs(curves) do parts[i] = s:svg_path() end
  local size = ""
  for _, k in ipairs { "width", "height", "viewBox" } do
    if frame[k] then size = size .. (' %s="%s"'):format(k, frame[k]) end
  end
  return ('<?xml version="1.0" encoding="UTF-8"?>\n'
          .. '<svg xmlns="http://www.w3.org/2000/svg"%s>\n'
          .. '<path d="%s" fill="none" stroke="black" stroke-width="1"/>\n'
          .. '</svg>\n'):format(size, table.concat(parts, " "))
end

local function point(p)
  local t = {}
  for j, v in ipairs(type(p) == "table" and p or { p }) do t[j] = num(v) end
  return "[" .. table.concat(t, ", ") .. "]"
end

local function to_json(curves)
  local out = {}
  for i, s in ipairs(curves) do
    local segs = {}
    for k, B in ipairs(s:bezier()) do
      segs[k] = "      [" .. point(B[1]) .. ", " .. point(B[2]) .. ", "
                .. point(B[3]) .. ", " .. point(B[4]) .. "]"
    end
    out[i] = ('    {"closed": %s, "segments": [\n%s\n    ]}'):format(
             tostring(s:closed()), table.concat(segs, ",\n"))
  end
  return '{"curves": [\n' .. table.concat(out, ",\n") .. "\n]}\n"
end

local function to_godot(curves)
  if #curves ~= 1 then
    fail.data("a Godot resource holds one curve; IN has %d (write .svg or "
              .. ".json)", #curves)
  end
  local s = curves[1]
  local d = s:dim()
  if d ~= 2 and d ~= 3 then
    fail.data("Godot's curves are 2-D or 3-D; the curve has dimension %d", d)
  end
  local points, ins, outs = s:godot()
  local nums = {}
  for i = 1, #points do
    for _, v in ipairs { ins[i], outs[i], points[i] } do
      for j = 1, d do nums[#nums + 1] = num(v[j]) end
    end
  end
  local tilts = ""
  if d == 3 then
    local zeros = {}
    for i = 1, #points do zeros[i] = "0" end
    tilts = (',\n"tilts": PackedFloat32Array(%s)'):format(table.concat(zeros, ", "))
  end
  return ('[gd_resource type="Curve%dD" format=3]\n\n[resource]\n_data = {\n'
          .. '"points": PackedVector%dArray(%s)%s\n}\npoint_count = %d\n')
         :format(d, d, table.concat(nums, ", "), tilts, #points)
end

local WRITERS = { svg = to_svg, json = to_json, tres = to_godot }

--- spline convert IN OUT: returns the files read (for --watch).
function convert.run(r)
  local input, output = r.operands[1], r.operands[2]
  local ext = output:match("%.(%w+)$")
  local write = ext and WRITERS[ext:lower()]
  if not write then
    fail.usage("convert: OUT must end in .svg, .json or .tres, got '%s'", output)
  end
  local text = input ~= "-" and data.read_text(input) or nil
  local kind = text and kind_of(input, text) or "points"
  local curves, frame
  if kind == "points" then
    curves = { commands.fit_data(r, commands.read_data(r)) }
  else
    for k in pairs(r.fit) do
      fail.usage("--%s: the fit options apply when IN is points; %s is %s", k,
                 input, kind == "svg" and "an SVG file" or "a Godot resource")
    end
    if r.cols or r.knots_col or r.object then
      fail.usage("--cols, --knots-col and --object apply when IN is points")
    end
    if kind == "svg" then curves, frame = from_svg(input, text)
    else curves = from_godot(input, text) end
  end
  report.write(output, write(curves, frame))
  io.stderr:write("spline: wrote ", output, "\n")
  return { input }
end

return convert
