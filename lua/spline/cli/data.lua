--- Reading a user's points: CSV, TSV or whitespace-separated columns (with
-- or without a header line, `#` comments), or JSON (an array of numbers,
-- or of coordinate arrays), or a Tiled map's object (spline.cli.tiled). Columns are chosen by name or number; one may
-- hold the knots. Every problem is reported as FILE:LINE:COLUMN: message
-- (fail.data), never as a Lua error.
local fail = require "spline.cli.fail"

local data = {}

-- A field as a finite number, or nil and why not.
local function number(field)
  local v = tonumber(field)
  if v == nil or field:find("^[+-]?0[xX]") then return nil, "is not a number" end
  if v ~= v or v == math.huge or v == -math.huge then
    return nil, "is out of range (not a finite number)"
  end
  return v
end

-- {fields, columns}: a line split at the delimiter (nil: whitespace), each
-- field trimmed, with the 1-based column where it starts.
local function split(line, delim)
  local fields, cols = {}, {}
  if delim == nil then
    for pos, f in line:gmatch("()(%S+)") do
      fields[#fields + 1], cols[#cols + 1] = f, pos
    end
    return fields, cols
  end
  local start = 1
  while true do
    local stop = line:find(delim, start, true) or #line + 1
    local raw = line:sub(start, stop - 1)
    local lead = #raw:match("^%s*")
    fields[#fields + 1] = raw:match("^%s*(.-)%s*$"):gsub('^"(.*)"$', "%1")
    cols[#cols + 1] = start + lead
    if stop > #line then break end
    start = stop + 1
  end
  return fields, cols
end

-- The delimiter the first line shows: "," for CSV; a tab for TSV only
-- when a field between tabs is quoted and holds a blank ("x pos"); else
-- nil, whitespace: any run of spaces and tabs separates fields, as awk
-- and numpy's loadtxt read them, so a file may mix tabs on one row with
-- spaces on the next.
local function delimiter(line)
  if line:find(",", 1, true) then return "," end
  for f in line:gmatch("[^\t]+") do
    if line:find("\t", 1, true) and f:find('^%s*".*%s.*"%s*$') then
      return "\t"
    end
  end
  return nil
end

-- The rows of a delimited text: { header = names or nil, rows = { {
-- fields, cols, line } } }.
local function read_table(name, text)
  local rows, header, delim, width, header_line = {}, nil, false, nil, nil
  local lineno = 0
  for raw in (text .. "\n"):gmatch("(.-)\r?\n") do
    lineno = lineno + 1
    local line = raw:gsub("#.*$", "")
    if line:find("%S") then
      if delim == false then delim = delimiter(line) end
      local fields, cols = split(line, delim)
      if width == nil then
        width = #fields
        for _, f in ipairs(fields) do  -- a word that is no number at all
          if not tonumber(f) then header, header_line = fields, lineno break end
        end
      end
      if fields ~= header then
        if #fields ~= width then
          local col = #fields < width and #line:gsub("%s+$", "") + 1
                      or cols[width + 1]
          fail.data("%s:%d:%d: this row has %d field%s, the first has %d",
                    name, lineno, col, #fields, #fields == 1 and "" or "s",
                    width)
        end
        rows[#rows + 1] = { fields = fields, cols = cols, line = lineno }
      end
    end
  end
  return { header = header, header_line = header_line, rows = rows,
           width = width or 0, lines = lineno }
end

--- {line, column} of byte pos in text.
local function where(text, pos)
  local line, last = 1, 0
  for nl in text:sub(1, pos - 1):gmatch("()\n") do line, last = line + 1, nl end
  return line, pos - last
end
data.where = where

-- JSON: an array of numbers or of arrays of numbers, as table rows.
local function read_json(name, text)
  local pos = 1
  local function err(msg, at)
    local l, c = where(text, at or pos)
    fail.data("%s:%d:%d: %s", name, l, c, msg)
  end
  local function skip() pos = text:find("[^ \t\r\n]", pos) or #text + 1 end
  local function num()
    local s, e = text:find("^-?%d+%.?%d*[eE]?[+-]?%d*", pos)
    if not s then
      local word = text:match("^[%w\"'.+-]+", pos) or text:sub(pos, pos)
      err(("expected a number, got '%s'"):format(word ~= "" and word or "end of file"))
    end
    local field = text:sub(s, e)
    local v, why = number(field)
    if not v then err(("'%s' %s"):format(field, why)) end
    pos = e + 1
    return v, s
  end
  local function array(inner)  -- [ item, item, ... ] with item() reading one
    if text:sub(pos, pos) ~= "[" then err("expected '['") end
    pos = pos + 1
    local out = {}
    skip()
    if text:sub(pos, pos) == "]" then pos = pos + 1 return out end
    while true do
      skip()
      out[#out + 1] = { inner() }
      skip()
      local ch = text:sub(pos, pos)
      if ch == "]" then pos = pos + 1 return out end
      if ch ~= "," then err("expected ',' or ']'") end
      pos = pos + 1
    end
  end
  skip()
  local first = text:find("^%[%s*%[", pos) ~= nil
  local rows = array(function()
    local at = pos
    if first then
      local coords = array(num)
      local fields = {}
      for i, c in ipairs(coords) do fields[i] = c[1] end
      return fields, at
    end
    local v = num()
    return { v }, at
  end)
  skip()
  if pos <= #text then err("unexpected text after the array") end
  local out, width = {}, nil
  for i, r in ipairs(rows) do
    local fields, at = r[1], r[2]
    local l, c = where(text, at)
    width = width or #fields
    if #fields ~= width then
      fail.data("%s:%d:%d: point %d has %d coordinate%s, the first has %d",
                name, l, c, i, #fields, #fields == 1 and "" or "s", width)
    end
    local cols = {}
    for j = 1, #fields do cols[j] = c; fields[j] = tostring(fields[j]) end
    out[i] = { fields = fields, cols = cols, line = l, numbers = true }
  end
  return { rows = out, width = width or 0, lines = select(1, where(text, #text + 1)) }
end

-- The 1-based index of a column given by name or number.
local function column(name, t, key, what)
  local i = math.tointeger(tonumber(key))
  if i then
    if i < 1 or i > t.width then
      fail.data("%s:%d:1: %s column %d does not exist (%d columns)", name,
                t.rows[1] and t.rows[1].line or 1, what, i, t.width)
    end
    return i
  end
  for j, h in ipairs(t.header or {}) do if h == key then return j end end
  if not t.header then
    fail.data("%s:1:1: no header line to find %s column '%s' in (give its "
              .. "number)", name, what, key)
  end
  fail.data("%s:%d:1: no column named '%s'%s (columns: %s)", name,
            t.header_line, key, fail.hint(key, t.header),
            table.concat(t.header, ", "))
end

--- The points of a data text: { name, points (numbers for d = 1, else
-- arrays), dim, knots (or nil), names (the chosen columns' names), where
-- (for point i: { line, column of each coordinate }) }. opts.cols: a
-- list of column names or numbers; opts.knots_col: one; opts.object: a
-- Tiled map's object by name or id; opts.ties: the knots may repeat (for
-- smoothing).
function data.parse(name, text, opts)
  opts = opts or {}
  local tiled = require "spline.cli.tiled"  -- which reads with data.where
  if tiled.is_map(text) then  -- a Tiled map: one of its objects
    for flag in pairs { cols = opts.cols, ["knots-col"] = opts.knots_col } do
      fail.usage("--%s does not apply to a Tiled map (%s)", flag, name)
    end
    return tiled.parse(name, text, opts.object)
  end
  if opts.object then
    fail.usage("--object applies to Tiled maps; %s is not one", name)
  end
  local t
  if text:find("^%s*%[") then t = read_json(name, text)
  else t = read_table(name, text) end
  local kcol = opts.knots_col and column(name, t, opts.knots_col, "knot")
  local picked = {}
  if opts.cols then
    for i, key in ipairs(opts.cols) do picked[i] = column(name, t, key, "the") end
  else
    for j = 1, t.width do if j ~= kcol then picked[#picked + 1] = j end end
  end
  local names = {}
  for i, j in ipairs(picked) do names[i] = t.header and t.header[j] or tostring(j) end
  local points, knots, at = {}, kcol and {} or nil, {}
  for i, r in ipairs(t.rows) do
    local p, where_ = {}, { line = r.line, cols = {} }
    for k, j in ipairs(picked) do
      local v, why = number(r.fields[j])
      if not v then
        fail.data("%s:%d:%d: '%s' %s", name, r.line, r.cols[j], r.fields[j], why)
      end
      p[k], where_.cols[k] = v, r.cols[j]
    end
    if kcol then
      local v, why = number(r.fields[kcol])
      if not v then
        fail.data("%s:%d:%d: '%s' %s", name, r.line, r.cols[kcol],
                  r.fields[kcol], why)
      end
      if i > 1 and not (v > knots[i - 1] or opts.ties and v == knots[i - 1])
      then
        fail.data("%s:%d:%d: the knots must increase: %s is not above %s "
                  .. "(line %d)%s", name, r.line, r.cols[kcol], r.fields[kcol],
                  t.rows[i - 1].fields[kcol], t.rows[i - 1].line,
                  v == knots[i - 1] and "; --smooth takes repeated knots"
                  or "")
      end
      knots[i] = v
    end
    points[i] = #picked == 1 and p[1] or p
    at[i] = where_
  end
  if #points < 2 then
    local last = t.rows[#t.rows]
    fail.data("%s:%d:1: %s; a spline needs at least 2 points", name,
              last and last.line or math.max(1, t.lines),
              #points == 0 and "no points" or "only 1 point")
  end
  if #picked == 0 then
    fail.data("%s:%d:1: no columns left for the points", name, t.rows[1].line)
  end
  return { name = name, points = points, dim = #picked, knots = knots,
           names = names, where = at }
end

--- A file's text, or bad data naming why not.
function data.read_text(path)
  local f, err = io.open(path, "rb")
  if not f then fail.data("%s", err) end
  local text = f:read("a")
  f:close()
  if text == nil then fail.data("%s: cannot read the file", path) end
  return text
end

--- data.parse of a file's text (path "-": standard input).
function data.read(path, opts)
  if path == "-" then return data.parse("<stdin>", io.read("a"), opts) end
  return data.parse(path, data.read_text(path), opts)
end

return data
