--- The commands: plot, compare, sample, metrics, run. Each takes the
-- parsed command line (lua/spline/cli/args.lua) and returns the files it
-- read, for --watch. Fits go through spline.fit; its errors become the
-- command's (fail.data at the data's line for the points, fail.usage
-- naming the flag for the options).
local spline = require "spline"
local svg = require "spline.draw.svg"
local fail = require "spline.cli.fail"
local data = require "spline.cli.data"
local fitopts = require "spline.cli.fitopts"
local metrics = require "spline.cli.metrics"
local report = require "spline.cli.report"
local smoothing = require "spline.cli.smoothing"

local commands = {}

local DEFAULT_ARROWS = 24

local function copy(t)
  local c = {}
  for k, v in pairs(t) do c[k] = v end
  return c
end

local function quote(s) return "'" .. s:gsub("'", "'\\''") .. "'" end

-- The options a fit of this data takes besides the user's: the knot
-- column's knots, and uniform knots for 1-D data without them.
local function data_opts(opts, d)
  if d.knots and opts.knots == nil and opts.param == nil then
    opts.knots = d.knots
  end
  if d.dim == 1 and opts.knots == nil and opts.param == nil then
    opts.param = "uniform"
  end
  return opts
end

-- The flag an option error's subject names (opts.ends[1] is --ends, its
-- first end), and the error's message with the flag in place of the
-- subject (spline.is_error values say which part of the message it is).
local function with_flag(e)
  if not e.subject then return e.message end
  local flag = "--" .. e.field:gsub("_", "-")
  if e.field == "ends" and e.item == "end" then
    flag = flag .. (e.index == 1 and " (first end)" or " (last end)")
  end
  return flag .. e.message:sub(#e.subject + 1)
end

-- spline.fit(d.points, opts), its errors as the command's: `context` says
-- where the options came from (nil: the command line). A bad point is
-- reported at its line and column in the data (a segment at the point
-- that ends it).
local function fit(d, opts, context)
  local ok, e = pcall(spline.fit, d.points, opts)
  if ok then return e end
  if spline.is_error(e) and e.argument == 1 then
    if not d.where then
      fail.data("%s: data: %s", context or d.name, e.message)
    end
    local k = e.index and (e.item == "segment" and e.index + 1 or e.index)
    local at = d.where[k or 1] or d.where[1]
    fail.data("%s:%d:%d: %s", d.name, at.line,
              at.cols[e.coordinate or 1] or at.cols[1] or 1, e.message)
  elseif spline.is_error(e) and e.argument == 2 then
    if context then fail.usage("%s: %s", context, e.message) end
    fail.usage("%s", with_flag(e))
  end
  -- a user's function raised it
  fail.data("%s%s", context and context .. ": " or "", tostring(e))
end

-- The panel title's second line: the metrics, short.
local function metrics_line(m)
  return ("L %.4g, E %.4g, kmax %.4g, over %.3g%%, turn %.3g°")
         :format(m.length, m.energy, m.max_curvature, 100 * m.overshoot,
                 m.max_turn_deg)
end

local function default_output(r, suffix)
  if r.operand == "-" then return "stdin" .. suffix end
  return r.operand .. suffix
end

-- Write the SVG text to path: .svg as it is, .png through rsvg-convert,
-- - on standard output.
local function write_picture(path, text)
  if path == "-" then io.stdout:write(text) return end
  if not path:match("%.png$") then
    report.write(path, text)
    io.stderr:write("spline: wrote ", path, "\n")
    return
  end
  if not os.execute("command -v rsvg-convert >/dev/null 2>&1") then
    fail.data("%s: PNG output needs rsvg-convert, which is not installed "
              .. "(Debian: apt-get install librsvg2-bin); or write SVG: -o %s",
              path, (path:gsub("%.png$", ".svg")))
  end
  local tmp = os.tmpname()
  report.write(tmp, text)
  local ok = os.execute(("rsvg-convert -o %s %s"):format(quote(path), quote(tmp)))
  os.remove(tmp)
  if not ok then fail.data("%s: rsvg-convert failed", path) end
  io.stderr:write("spline: wrote ", path, "\n")
end

-- The sheet of variants { name, s, m }: one panel each.
local function sheet(r, title, variants)
  local panels = {}
  for i, v in ipairs(variants) do
    panels[i] = { title = { v.name, metrics_line(v.m) },
                  curves = { { spline = v.s, points = true, knots = true,
                               arrows = (r.arrows or DEFAULT_ARROWS) > 0
                                        and (r.arrows or DEFAULT_ARROWS),
                               color = svg.COLORS[(i - 1) % #svg.COLORS + 1] } } }
  end
  return svg.sheet { title = r.title or title, columns = r.columns,
                     width = r.width, height = r.height, panels = panels }
end

local function sort_variants(r, variants)
  if not r.sort then return end
  for i, v in ipairs(variants) do v.order = i end
  table.sort(variants, function(a, b)
    local x, y = a.m[r.sort], b.m[r.sort]
    if x ~= y then return x < y end
    return a.order < b.order
  end)
end

-- The metrics table of the variants: stdout (stderr when the picture
-- went there), and --csv.
local function table_out(r, variants)
  local header = { "variant" }
  for _, k in ipairs(metrics.NAMES) do header[#header + 1] = k end
  local rows = {}
  for i, v in ipairs(variants) do
    rows[i] = { v.name }
    for _, k in ipairs(metrics.NAMES) do rows[i][#rows[i] + 1] = v.m[k] end
  end
  local out = r.output == "-" and io.stderr or io.stdout
  if r.json then
    local list = {}
    for i, v in ipairs(variants) do
      list[i] = copy(v.m)
      list[i].variant = v.name
    end
    local order = { "variant" }
    for _, k in ipairs(metrics.NAMES) do order[#order + 1] = k end
    out:write(report.json(list, order), "\n")
  else
    out:write(report.text(header, rows))
  end
  if r.csv then report.write(r.csv, report.csv(header, rows)) end
end

local function read_data(r)
  return data.read(r.operand, { cols = r.cols, knots_col = r.knots_col,
                                object = r.object,
                                ties = smoothing.wanted(r) })
end

-- Data a picture can show: 1, 2 or 3 coordinates.
local function drawable(d)
  if d.dim <= 3 then return d end
  local at = d.where and d.where[1]
  fail.data("%s:%d:%d: %d columns of points; a picture shows 1, 2 or 3 "
            .. "(choose them with --cols)", d.name, at and at.line or 1,
            at and at.cols[4] or 1, d.dim)
end

local function describe(d)
  return ("%s: %d points, %d-D"):format(d.name, #d.points, d.dim)
end

local function fixed_label(r)
  local parts = {}
  for _, k in ipairs(fitopts.KEYS) do
    if r.fit_text[k] then parts[#parts + 1] = k .. "=" .. r.fit_text[k] end
  end
  return table.concat(parts, " ")
end

--- spline plot DATA
function commands.plot(r)
  local d = drawable(read_data(r))
  if smoothing.wanted(r) then
    write_picture(r.output or default_output(r, ".svg"), smoothing.sheet(
      r, d, data_opts(fitopts.build(r.fit, d.dim), d), describe(d)))
    return { r.operand }
  end
  local s = fit(d, data_opts(fitopts.build(r.fit, d.dim), d))
  local label = fixed_label(r)
  local v = { name = label ~= "" and label or "defaults", s = s, m = metrics.of(s) }
  local text = sheet(r, describe(d), { v })
  write_picture(r.output or default_output(r, ".svg"), text)
  return { r.operand }
end

-- Every combination of the varied values, the first --vary slowest.
local function combinations(r)
  local out = { { values = copy(r.fit), parts = {} } }
  for _, e in ipairs(r.vary) do
    local next_ = {}
    for _, c in ipairs(out) do
      for i, v in ipairs(e.values) do
        local values, parts = copy(c.values), copy(c.parts)
        values[e.key] = v
        parts[#parts + 1] = e.key .. "=" .. e.texts[i]
        next_[#next_ + 1] = { values = values, parts = parts }
      end
    end
    out = next_
  end
  return out
end

--- spline compare DATA --vary KEY=V1,V2 ...
function commands.compare(r)
  local d = drawable(read_data(r))
  local variants = {}
  for i, c in ipairs(combinations(r)) do
    local s = fit(d, data_opts(fitopts.build(c.values, d.dim), d))
    variants[i] = { name = table.concat(c.parts, " "), s = s, m = metrics.of(s) }
  end
  sort_variants(r, variants)
  local fixed = fixed_label(r)
  local title = describe(d) .. (fixed ~= "" and ", " .. fixed or "")
  write_picture(r.output or default_output(r, ".compare.svg"),
                sheet(r, title, variants))
  table_out(r, variants)
  return { r.operand }
end

--- spline metrics DATA
function commands.metrics(r)
  local d = read_data(r)
  local m = metrics.of(fit(d, data_opts(fitopts.build(r.fit, d.dim), d)))
  if r.json then
    io.stdout:write(report.json(m, metrics.NAMES), "\n")
  else
    local rows = {}
    for i, k in ipairs(metrics.NAMES) do rows[i] = { k, m[k] } end
    io.stdout:write(report.text({ "metric", "value" }, rows))
  end
  return { r.operand }
end

--- spline sample DATA -m M
function commands.sample(r)
  local d = read_data(r)
  local s = fit(d, data_opts(fitopts.build(r.fit, d.dim), d))
  local m = r.samples or 100
  local t0, t1 = s:domain()
  local ts = {}
  if r.by == "length" then
    local L = s:length()
    for i = 1, m do ts[i] = s:at_length(L * ((i - 1) / (m - 1))) end
  else
    for i = 1, m do ts[i] = t0 + (t1 - t0) * ((i - 1) / (m - 1)) end
  end
  ts[1], ts[m] = t0, t1
  local names = {}
  for j = 1, d.dim do
    local n = d.names[j]
    names[j] = tonumber(n) and ({ "x", "y", "z" })[j] or n
    if d.dim == 1 and tonumber(n) then names[j] = "y" end
    names[j] = names[j] or ("c" .. j)
  end
  local header, cols = { "t" }, { s:eval(ts) }
  for j = 1, d.dim do header[#header + 1] = names[j] end
  for _, order in ipairs(r.deriv or {}) do
    cols[#cols + 1] = s:deriv(ts, order)
    for j = 1, d.dim do header[#header + 1] = ("d%d_%s"):format(order, names[j]) end
  end
  local rows = {}
  for i = 1, m do
    local row = { ts[i] }
    for _, c in ipairs(cols) do
      local p = c[i]
      if type(p) == "number" then row[#row + 1] = p
      else for j = 1, d.dim do row[#row + 1] = p[j] end end
    end
    rows[i] = row
  end
  local text
  if r.json then
    local list = {}
    for i, row in ipairs(rows) do
      list[i] = {}
      for j, k in ipairs(header) do list[i][k] = row[j] end
    end
    text = report.json(list, header) .. "\n"
  else
    text = report.csv(header, rows)
  end
  report.write(r.output or "-", text)
  return { r.operand }
end

-- The experiment a Lua file returns, checked: { data, variants, path }.
local function experiment(path)
  local chunk, err = loadfile(path)
  if not chunk then fail.data("%s", err) end
  local ok, e = pcall(chunk)
  if not ok then fail.data("%s", tostring(e)) end
  if type(e) ~= "table" then
    fail.data("%s: the experiment must return a table { data = ..., "
              .. "variants = { ... } }, got %s", path, type(e))
  end
  if type(e.data) ~= "table" and type(e.data) ~= "string" then
    fail.data("%s: data must be the points or a data file's name, got %s",
              path, type(e.data))
  end
  if type(e.variants) ~= "table" or #e.variants == 0 then
    fail.data("%s: variants must be a non-empty array of option tables", path)
  end
  for i, v in ipairs(e.variants) do
    if type(v) ~= "table" then
      fail.data("%s: variant %d is a %s, not a table of options", path, i, type(v))
    end
    if v.name ~= nil and type(v.name) ~= "string" then
      fail.data("%s: variant %d: name must be a string", path, i)
    end
  end
  return e
end

--- spline run EXPERIMENT.lua
function commands.run(r)
  local path = r.operand
  local e = experiment(path)
  local d, watched = nil, { path }
  if type(e.data) == "string" then
    local file = e.data
    if not file:match("^/") and file ~= "-" then
      file = (path:match("^(.*/)") or "") .. file
    end
    d = data.read(file, { cols = e.cols, knots_col = e.knots_col })
    watched[2] = file
  else
    local first = e.data[1]
    d = { name = path, points = e.data,
          dim = type(first) == "table" and #first or 1 }
  end
  drawable(d)
  local variants = {}
  for i, v in ipairs(e.variants) do
    local opts = copy(v)
    local name = opts.name or ("variant " .. i)
    opts.name = nil
    local s = fit(d, data_opts(opts, d), ("%s: variant '%s'"):format(path, name))
    variants[i] = { name = name, s = s, m = metrics.of(s) }
  end
  sort_variants(r, variants)
  local default = (path == "-" and "stdin" or path:gsub("%.lua$", "")) .. ".svg"
  write_picture(r.output or default,
                sheet(r, e.title or ("%s: %d points, %d-D"):format(path, #d.points, d.dim),
                      variants))
  table_out(r, variants)
  return watched
end

--- For spline convert: the data of r.operand and its fit with the command
-- line's fit options, as the other commands read and fit them.
commands.read_data = read_data
function commands.fit_data(r, d)
  return fit(d, data_opts(fitopts.build(r.fit, d.dim), d))
end

commands.mesh = require("spline.cli.mesh").run  --- spline mesh DATA

--- spline keys DATA: a keyframe curve, drawn (lua/spline/cli/keys.lua).
function commands.keys(r)
  return require("spline.cli.keys").run(r, write_picture)
end

return commands
