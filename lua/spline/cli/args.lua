--- The command line: the commands, every option with its help and an
-- example, parsing (fail.usage on anything unknown or malformed, naming
-- it and suggesting the closest flag), and the help text. The fit
-- options are spline.fit's, by name, with the values the module gives
-- (lua/spline/cli/fitopts.lua); docs/cli.md describes the same.
local fail = require "spline.cli.fail"
local fitopts = require "spline.cli.fitopts"
local metrics = require "spline.cli.metrics"
local smoothing = require "spline.cli.smoothing"

local args = {}

local function list(t) return table.concat(t, ", ") end

-- Every option: arg (its value's name; none for a flag), help (a string,
-- or a function of the command giving one), examples.
local O = {
  param = { arg = "NAME|ALPHA", examples = { "--param centripetal", "--param 0.25" },
    help = function()
      return "Segment lengths (the parameterisation): "
             .. list(fitopts.names("param")) .. ", or a number alpha >= 0 "
             .. "for |dP|^alpha. Default chord; uniform for 1-D data "
             .. "without --knots-col."
    end },
  ends = { arg = "END[,END]", examples = { "--ends notaknot", "--ends natural,clamped:1:0",
                                          "--ends periodic" },
    help = function()
      return "End conditions: one END for both ends, or FIRST,LAST (also "
             .. "FIRST/LAST, the form inside --vary). END is one of "
             .. list(fitopts.names("ends")) .. "; those with a value take "
             .. "one number per coordinate after colons: clamped:VX:VY "
             .. "(the end tangent), second:AX:AY (the second derivative), "
             .. "row:A:B:RX:RY (A P'_end + B P'_neighbour = R). periodic "
             .. "and anticyclic close the curve and are given alone. "
             .. "Default natural."
    end },
  tangents = { arg = "RULE", examples = { "--tangents pchip", "--tangents catmullrom" },
    help = function()
      return "The tangent rule: " .. list(fitopts.names("tangents"))
             .. ". Default c2."
    end },
  tension = { arg = "T", examples = { "--tangents cardinal --tension 0.5" },
    help = "Tension of the cardinal and kb rules (default 0)." },
  continuity = { arg = "C", examples = { "--tangents kb --continuity -0.5" },
    help = "Continuity of the kb rule (default 0)." },
  bias = { arg = "B", examples = { "--tangents kb --bias 0.3" },
    help = "Bias of the kb rule (default 0)." },
  extrapolate = { arg = "MODE", examples = { "--extrapolate clamp" },
    help = function()
      return "What the curve does beyond its knots: "
             .. list(fitopts.names("extrapolate")) .. ". Default cubic."
    end },
  cols = { arg = "COLS", examples = { "--cols x,y", "--cols 2,3,4" },
    help = "The columns holding the points, by header name or by number "
           .. "from 1 (x,y or x,y,z). Default: every column but the knot "
           .. "column." },
  object = { arg = "NAME|ID", examples = { "--object river", "--object 7" },
    help = "DATA is a Tiled map (.tmj/.json, or a Lua export): the "
           .. "polyline or polygon object of this name or id (needed when "
           .. "the map has more than one)." },
  ["knots-col"] = { arg = "COL", examples = { "--knots-col x", "--knots-col 1" },
    help = "A column holding the knots (strictly increasing). With one "
           .. "other column the data is y(x), drawn as a graph." },
  output = { short = "o", arg = "OUT", examples = { "-o curve.png", "-o sheet.svg" },
    help = function(cmd)
      if cmd == "sample" then
        return "The CSV (or, with --json, JSON) file to write. Default: "
               .. "standard output."
      end
      local default = cmd == "plot" and "DATA.svg"
                      or cmd == "run" and "EXPERIMENT.svg (the file's name "
                                          .. "without .lua)"
                      or cmd == "compare" and "DATA.compare.svg"
                      or "DATA.svg (plot), DATA.compare.svg (compare), "
                         .. "EXPERIMENT.svg (run); sample writes CSV, to "
                         .. "standard output by default"
      return "The picture to write: a name ending in .svg or .png (PNG is "
             .. "rendered by rsvg-convert, Debian's librsvg2-bin), or - for "
             .. "SVG on standard output. Default: " .. default .. "."
    end },
  vary = { arg = "KEY=V1,V2,...", multi = true,
    examples = { "--vary param=uniform,chord,centripetal --vary tangents=c2,pchip",
                 "--vary ends=natural,notaknot,natural/clamped:1:0" },
    help = function()
      return "A fit option (" .. list(fitopts.KEYS) .. ") and the values "
             .. "to try, comma-separated; with several --vary every "
             .. "combination is a variant. A pair of ends is FIRST/LAST "
             .. "here."
    end },
  sort = { arg = "METRIC", examples = { "--sort energy" },
    help = function()
      return "Order the panels and the table by a metric, smallest first: "
             .. list(metrics.NAMES) .. "."
    end },
  csv = { arg = "FILE", examples = { "--csv metrics.csv" },
    help = "Also write the metrics table to FILE as CSV." },
  json = { examples = { "--json" },
    help = "Print JSON instead of a text table (the same numbers, 17 "
           .. "significant digits; an infinite curvature is null)." },
  watch = { examples = { "--watch" },
    help = "Draw again whenever the data file (or the experiment file) "
           .. "changes: modification times are polled; Ctrl-C ends it." },
  samples = { short = "m", arg = "M", examples = { "-m 500" },
    help = "How many samples, both ends included (default 100)." },
  by = { arg = "length|param", examples = { "--by length" },
    help = "Space the samples evenly in arc length or in the parameter t "
           .. "(default param)." },
  deriv = { arg = "ORDERS", examples = { "--deriv 1,2" },
    help = "Add the derivatives of these orders (1, 2, 3) with respect to "
           .. "t to each sample." },
  arrows = { arg = "N", examples = { "--arrows 0", "--arrows 100" },
    help = "Draw at most N tangent arrows per curve, spread over its "
           .. "points (default 24; 0: none)." },
  columns = { arg = "N", examples = { "--columns 3" },
    help = "Panels per row of the sheet (default: about the square root of "
           .. "their number)." },
  width = { arg = "PX", examples = { "--width 600" },
    help = "Width of a panel's plot in pixels (default 400; 3-D: 260 for "
           .. "each of its three projections)." },
  height = { arg = "PX", examples = { "--height 400" },
    help = "Height of a panel's plot in pixels (default 300)." },
  title = { arg = "TEXT", examples = { '--title "Three parameterisations"' },
    help = "The sheet's title (default: the data file and the fixed "
           .. "options)." },
  profile = { arg = "SHAPE", examples = { "--profile circle:0.2",
                                          "--profile circle:0.2:32",
                                          "--profile rect:1:0.2" },
    help = "The profile swept along the curve: circle:R[:SIDES] (16 "
           .. "sides unless given) or rect:W:H, in the frame (x to the "
           .. "right of travel, y up). Default circle:0.1." },
  tol = { arg = "TOL", examples = { "--tol 1e-4" },
    help = "How far the mesh may depart from the exact sweep (default "
           .. "1e-3 of the data's size)." },
  help = { short = "h", examples = { "spline compare --help" },
    help = "Describe the command and every option." },
}
for k, o in pairs(smoothing.OPTIONS) do O[k] = o end
args.OPTIONS = O

local FIT = { "param", "ends", "tangents", "tension", "continuity", "bias",
              "extrapolate" }
local DATA = { "cols", "knots-col", "object" }
local SHEET = { "arrows", "columns", "width", "height", "title" }

local function concat(...)
  local out = {}
  for _, t in ipairs({ ... }) do
    for _, v in ipairs(t) do out[#out + 1] = v end
  end
  return out
end

--- The commands, in the order help lists them.
args.COMMANDS = {
  { name = "plot", operand = "DATA",
    usage = "spline plot DATA [fit options] [-o OUT]",
    summary = "Draw one fit: the curve, its points, knots and tangents.",
    example = "spline plot points.csv --param centripetal --ends notaknot -o curve.png",
    options = concat(FIT, smoothing.KEYS, DATA, { "output", "watch" }, SHEET) },
  { name = "compare", operand = "DATA",
    usage = "spline compare DATA --vary KEY=V1,V2,... [--vary ...] [-o OUT] [--sort METRIC]",
    summary = "Fit every combination of the varied options and draw them as "
              .. "one contact sheet on one scale, each panel titled with its "
              .. "options and metrics; print the metrics table.",
    example = "spline compare points.csv --vary param=uniform,chord,centripetal "
              .. "--vary tangents=c2,pchip -o sheet.png",
    options = concat(FIT, DATA, { "vary", "output", "sort", "csv", "json", "watch" },
                     SHEET) },
  { name = "sample", operand = "DATA",
    usage = "spline sample DATA [fit options] -m M [--by length|param] [--deriv 1,2] [-o OUT.csv]",
    summary = "Sample the fitted curve: t, the point and, on request, its "
              .. "derivatives, as CSV.",
    example = "spline sample points.csv --tangents pchip -m 200 --by length --deriv 1",
    options = concat(FIT, DATA, { "samples", "by", "deriv", "output", "json" }) },
  { name = "metrics", operand = "DATA",
    usage = "spline metrics DATA [fit options]",
    summary = "Print the metrics of one fit.",
    example = "spline metrics points.csv --param centripetal --json",
    options = concat(FIT, DATA, { "json" }) },
  { name = "keys", operand = "DATA",
    usage = "spline keys DATA [-o OUT]",
    summary = "Draw a keyframe curve (spline.keys) with its keys and "
              .. "handles. DATA: CSV with a header naming t, v (or v1, v2, "
              .. "...) and optionally mode, in_mode, out_mode, slope, "
              .. "in_slope, out_slope, weight, in_weight, out_weight (an "
              .. "empty field: not given), or JSON, an array of objects "
              .. "with those fields.",
    example = "spline keys walk.csv -o walk.png",
    options = { "output", "watch", "width", "height", "title" } },
  { name = "run", operand = "EXPERIMENT.lua",
    usage = "spline run EXPERIMENT.lua [-o OUT]",
    summary = "Run an experiment file: a Lua file returning { data = <points, "
              .. "or a data file's name>, variants = { { name = \"...\", <fit "
              .. "options> }, ... } } whose options may be Lua functions "
              .. "(scripted parameterisations, end conditions, tangent "
              .. "rules); draw the same sheet and print the same table as "
              .. "compare.",
    example = "spline run experiment.lua -o sheet.png --sort energy",
    options = concat({ "output", "sort", "csv", "json", "watch" }, SHEET) },
  { name = "convert", operand = "IN OUT", operands = 2,
    usage = "spline convert IN OUT [fit options]",
    summary = "Convert a curve between formats: IN is points (DATA, fitted "
              .. "with the fit options), a Tiled map's object, an SVG "
              .. "file (every path element's d) or a Godot Curve2D/Curve3D "
              .. "resource (.tres, .tscn); OUT, by its extension, an SVG "
              .. "with the curve as one path (.svg), Bezier control points "
              .. "as JSON (.json) or a Godot resource (.tres).",
    example = "spline convert level.tmj river.tres --object river --tangents catmullrom",
    options = concat(FIT, DATA) },
  { name = "mesh", operand = "DATA",
    usage = "spline mesh DATA [fit options] [--profile SHAPE] [--tol TOL] -o OUT.glb|OUT.obj",
    summary = "Sweep a profile along the fitted curve into a mesh with "
              .. "normals and texture coordinates (u the arc length, v "
              .. "along the profile): glTF 2.0 binary or Wavefront OBJ.",
    example = "spline mesh track.csv --profile circle:0.2 -o tube.glb",
    options = concat(FIT, DATA, { "profile", "tol", "output", "watch" }) },
}

local function command(name)
  for _, c in ipairs(args.COMMANDS) do if c.name == name then return c end end
end

local function names_of_commands()
  local t = {}
  for i, c in ipairs(args.COMMANDS) do t[i] = c.name end
  return t
end

local function allows(cmd, key)
  for _, k in ipairs(cmd.options) do if k == key then return true end end
  return key == "help"
end

local function flags_of(cmd)
  local t = {}
  for i, k in ipairs(cmd.options) do t[i] = k end
  t[#t + 1] = "help"
  return t
end

local SHORT = {}
for key, o in pairs(O) do if o.short then SHORT[o.short] = key end end

local function positive(key, v, least)
  local n = math.tointeger(tonumber(v))
  if not n or n < least then
    fail.usage("--%s: expected a whole number >= %d, got '%s'", key, least, v)
  end
  return n
end

local function split(v)
  local out = {}
  for item in (v .. ","):gmatch("([^,]*),") do out[#out + 1] = item end
  return out
end

-- One option's value, checked, into r.
local function take(r, cmd, key, v, flag)
  if key == "vary" then
    local k, values = v:match("^([%w_-]+)=(.*)$")
    if not k then
      fail.usage("--vary: expected KEY=V1,V2,..., got '%s'", v)
    end
    local known = false
    for _, f in ipairs(fitopts.KEYS) do known = known or f == k end
    if not known then
      fail.usage("--vary: '%s' is not a fit option%s (%s)", k,
                 fail.hint(k, fitopts.KEYS), list(fitopts.KEYS))
    end
    for _, e in ipairs(r.vary) do
      if e.key == k then fail.usage("--vary %s given twice", k) end
    end
    local e = { key = k, values = {}, texts = {} }
    for i, text in ipairs(split(values)) do
      e.values[i] = fitopts.read(k, text, "vary " .. k)
      e.texts[i] = text
    end
    r.vary[#r.vary + 1] = e
    return
  end
  if r.seen[key] then fail.usage("%s given twice", flag) end
  r.seen[key] = true
  local isfit = false
  for _, f in ipairs(fitopts.KEYS) do isfit = isfit or f == key end
  if isfit then
    r.fit[key], r.fit_text[key] = fitopts.read(key, v, key), v
  elseif key == "cols" then
    r.cols = split(v)
    for _, c in ipairs(r.cols) do
      if c == "" then fail.usage("--cols: an empty column name in '%s'", v) end
    end
  elseif key == "knots-col" then r.knots_col = v
  elseif key == "samples" then r.samples = positive("samples", v, 2)
  elseif key == "arrows" then r.arrows = positive(key, v, 0)
  elseif key == "columns" then r.columns = positive(key, v, 1)
  elseif key == "width" or key == "height" then r[key] = positive(key, v, 20)
  elseif key == "by" then
    if v ~= "length" and v ~= "param" then
      fail.usage("--by: expected length or param, got '%s'", v)
    end
    r.by = v
  elseif key == "deriv" then
    r.deriv = {}
    for i, s in ipairs(split(v)) do
      local n = math.tointeger(tonumber(s))
      if not n or n < 1 or n > 3 then
        fail.usage("--deriv: orders are 1, 2 or 3, got '%s'", s)
      end
      r.deriv[i] = n
    end
  elseif key == "sort" then
    local ok = false
    for _, m in ipairs(metrics.NAMES) do ok = ok or m == v end
    if not ok then
      fail.usage("--sort: unknown metric '%s'%s (%s)", v,
                 fail.hint(v, metrics.NAMES), list(metrics.NAMES))
    end
    r.sort = v
  elseif key == "tol" then
    local x = tonumber(v)
    if not x or not (x > 0 and x < math.huge) then
      fail.usage("--tol: expected a positive number, got '%s'", v)
    end
    r.tol = x
  elseif key == "output" and cmd.name == "mesh" then
    if not (v:match("%.glb$") or v:match("%.obj$")) then
      fail.usage("%s: the mesh's name must end in .glb or .obj, got '%s'",
                 flag, v)
    end
    r.output = v
  elseif key == "output" then
    if cmd.name ~= "sample" and v ~= "-" and not (v:match("%.svg$") or v:match("%.png$")) then
      fail.usage("%s: the picture's name must end in .svg or .png, got '%s'",
                 flag, v)
    end
    r.output = v
  else
    r[key] = v
  end
end

--- The parsed command line: { command = name, operand, fit = {key =
-- value read by fitopts.read}, fit_text = {key = text}, vary = { {key,
-- values, texts} }, and the other options by name }; or { help = command
-- or true }.
function args.parse(argv)
  local name = argv[1]
  if name == nil or name == "--help" or name == "-h" or name == "help" then
    return { help = argv[2] or true }
  end
  if name == "--version" then return { version = true } end
  local cmd = command(name)
  if not cmd then
    fail.usage("unknown command '%s'%s (commands: %s; spline --help)", name,
               fail.hint(name, names_of_commands()),
               list(names_of_commands()))
  end
  local r = { command = name, fit = {}, fit_text = {}, vary = {}, seen = {},
              operands = {} }
  local i, rest = 2, false
  for j = 2, #argv do
    if argv[j] == "--" then break end
    if argv[j] == "--help" or argv[j] == "-h" then return { help = name } end
  end
  while i <= #argv do
    local a = argv[i]
    local key, value, flag
    if rest or a == "-" or a:sub(1, 1) ~= "-" then
      r.operands[#r.operands + 1] = a
    elseif a == "--" then rest = true
    elseif a:sub(1, 2) == "--" then
      key, value = a:match("^%-%-([^=]+)=(.*)$")
      key = key or a:sub(3)
      flag = "--" .. key
    else
      key = SHORT[a:sub(2, 2)]
      flag = a:sub(1, 2)
      if not key then
        fail.usage("unknown option '%s' (spline %s --help)", flag, name)
      end
      if #a > 2 then value = a:sub(3) end
    end
    if key then
      if not O[key] then
        fail.usage("unknown option '%s'%s (spline %s --help)", flag,
                   fail.hint(key, flags_of(cmd), "--"), name)
      end
      if not allows(cmd, key) then
        fail.usage("%s is not an option of 'spline %s'%s (spline %s --help)",
                   flag, name, fail.hint(key, flags_of(cmd), "--"), name)
      end
      if O[key].arg then
        if value == nil then
          i = i + 1
          value = argv[i]
          if value == nil then
            fail.usage("%s needs a value: %s %s (e.g. %s)", flag, flag,
                       O[key].arg, O[key].examples[1])
          end
        end
        take(r, cmd, key, value, flag)
      else
        if value ~= nil then fail.usage("%s takes no value", flag) end
        r[key] = true
      end
    end
    i = i + 1
  end
  if #r.operands == 0 then
    fail.usage("missing %s (spline %s --help)", cmd.operand, name)
  end
  local want = cmd.operands or 1
  if #r.operands < want then
    fail.usage("missing %s (spline %s --help)", cmd.operand:match("%S+$"), name)
  end
  if #r.operands > want then
    fail.usage("unexpected argument '%s' after %s", r.operands[want + 1],
               r.operands[want])
  end
  r.operand = r.operands[1]
  if name == "compare" and #r.vary == 0 then
    fail.usage("compare needs at least one --vary KEY=V1,V2,... (e.g. %s)",
               O.vary.examples[1])
  end
  for _, e in ipairs(r.vary) do
    if r.fit[e.key] ~= nil then
      fail.usage("--%s is both fixed and varied (--vary %s)", e.key, e.key)
    end
  end
  if r.watch and r.operand == "-" then
    fail.usage("--watch needs a file, not standard input")
  end
  return r
end

-- Words of text wrapped to width, each line after the first indented.
local function wrap(text, width, indent)
  local lines, line = {}, ""
  for word in text:gmatch("%S+") do
    if #line > 0 and #line + 1 + #word > width then
      lines[#lines + 1] = line
      line = word
    else
      line = #line > 0 and line .. " " .. word or word
    end
  end
  lines[#lines + 1] = line
  return table.concat(lines, "\n" .. indent)
end

local function help_of(key, cmd)
  local h = O[key].help
  if type(h) == "function" then h = h(cmd) end
  return h
end

local function option_help(key, cmd)
  local o = O[key]
  local head = (o.short and "-" .. o.short .. ", " or "") .. "--" .. key
               .. (o.arg and " " .. o.arg or "")
  local pad = ("    ")
  local lines = { "  " .. head, pad .. wrap(help_of(key, cmd), 72, pad) }
  for _, e in ipairs(o.examples) do lines[#lines + 1] = pad .. "e.g. " .. e end
  return table.concat(lines, "\n")
end

local GROUPS = {
  { "Fit options (spline.fit's, by name)", FIT },
  { "Data", DATA },
  { "Output and drawing", nil },
}

--- The help text of a command, or of them all.
function args.help(name)
  local out = {}
  local cmds = {}
  if type(name) == "string" then
    local cmd = command(name)
    if not cmd then
      fail.usage("unknown command '%s'%s", name, fail.hint(name, names_of_commands()))
    end
    cmds = { cmd }
  else
    out[#out + 1] = "spline: fit, compare and draw your own points with the "
                    .. "spline module (docs/cli.md)."
    out[#out + 1] = ""
    out[#out + 1] = "Commands:"
    for _, c in ipairs(args.COMMANDS) do
      out[#out + 1] = "  " .. c.usage
      out[#out + 1] = "    " .. wrap(c.summary, 72, "    ")
      out[#out + 1] = "    e.g. " .. c.example
    end
    out[#out + 1] = ""
    out[#out + 1] = wrap("DATA is CSV, TSV or whitespace columns (a header "
                         .. "line optional, # comments), JSON, or a Tiled "
                         .. "map (--object); - reads standard input. Exit "
                         .. "status: 0 done, 1 bad data, 2 bad usage, 3 "
                         .. "internal error.", 76, "")
  end
  local keys = {}
  for _, c in ipairs(cmds) do
    out[#out + 1] = "Usage: " .. c.usage
    out[#out + 1] = "  " .. wrap(c.summary, 74, "  ")
    out[#out + 1] = "  e.g. " .. c.example
    for _, k in ipairs(c.options) do keys[#keys + 1] = k end
  end
  if #cmds == 0 then
    local seen = {}
    for _, c in ipairs(args.COMMANDS) do
      for _, k in ipairs(c.options) do
        if not seen[k] then seen[k] = true; keys[#keys + 1] = k end
      end
    end
  end
  keys[#keys + 1] = "help"
  local cmdname = cmds[1] and cmds[1].name
  local placed = {}
  for _, g in ipairs(GROUPS) do
    local items = {}
    for _, k in ipairs(keys) do
      local member
      if g[2] then
        for _, m in ipairs(g[2]) do member = member or m == k end
      else
        member = not placed[k]
      end
      if member and not placed[k] then
        placed[k] = true
        items[#items + 1] = option_help(k, cmdname)
      end
    end
    if #items > 0 then
      out[#out + 1] = ""
      out[#out + 1] = g[1] .. ":"
      for _, it in ipairs(items) do out[#out + 1] = it end
    end
  end
  return table.concat(out, "\n") .. "\n"
end

return args
