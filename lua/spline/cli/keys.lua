--- `spline keys DATA`: draw a keyframe curve (spline.keys) with its keys
-- and handles. DATA is CSV (or TSV) with a header naming the columns t,
-- v (or v1, v2, ... for points), and optionally mode, in_mode, out_mode,
-- slope, in_slope, out_slope (or slope1, ...), weight, in_weight,
-- out_weight, an empty field meaning "not given"; or JSON, an array of
-- objects with those fields ("v" a number or an array). Errors are
-- FILE:LINE:COLUMN: message (fail.data), a bad key's at its line.
local spline = require "spline"
local draw = require "spline.draw.keys"
local fail = require "spline.cli.fail"

local M = {}

local TEXT = { mode = true, in_mode = true, out_mode = true }
local POINTS = { v = true, slope = true, in_slope = true, out_slope = true }
local NUMBERS = { t = true, weight = true, in_weight = true, out_weight = true }

local function number(s)
  local v = tonumber(s)
  if v == nil or s:find("^[+-]?0[xX]") or v ~= v or v == math.huge
      or v == -math.huge then
    return nil
  end
  return v
end

-- CSV: { keys, lines (of each key), d }.
local function read_csv(name, text)
  local lines, header, delim = {}, nil, nil
  local lineno = 0
  for raw in (text .. "\n"):gmatch("(.-)\r?\n") do
    lineno = lineno + 1
    local line = raw:gsub("#.*$", "")
    if line:find("%S") then
      delim = delim or (line:find(",", 1, true) and ",")
              or (line:find("\t", 1, true) and "\t") or " "
      local fields = {}
      local each = delim == " " and line:gmatch("(%S+)")
                   or (line .. delim):gmatch("([^" .. delim .. "]*)" .. delim)
      for f in each do
        fields[#fields + 1] = f:match("^%s*(.-)%s*$"):gsub('^"(.*)"$', "%1")
      end
      lines[#lines + 1] = { fields = fields, line = lineno }
    end
  end
  header = table.remove(lines, 1)
  if not header then fail.data("%s:1:1: no header line (t, v, ...)", name) end
  local col = {}
  for j, h in ipairs(header.fields) do
    local base, index = h:match("^([%a_]+)(%d*)$")
    if not base or not (TEXT[base] or POINTS[base] or NUMBERS[base])
        or (index ~= "" and not POINTS[base]) then
      fail.data("%s:%d:1: unknown column '%s' (t, v, mode, in_mode, "
                .. "out_mode, slope, in_slope, out_slope, weight, "
                .. "in_weight, out_weight; v1, v2, ... for points)", name,
                header.line, h)
    end
    col[j] = { base = base, index = tonumber(index) }
  end
  local keys, at, d = {}, {}, 1
  for _, c in ipairs(col) do
    if c.index then d = math.max(d, c.index) end
  end
  for i, row in ipairs(lines) do
    if #row.fields ~= #col then
      fail.data("%s:%d:1: this row has %d fields, the header has %d", name,
                row.line, #row.fields, #col)
    end
    local key = {}
    for j, c in ipairs(col) do
      local f = row.fields[j]
      if f ~= "" then
        local v = f
        if not TEXT[c.base] then
          v = number(f)
          if v == nil then
            fail.data("%s:%d:%d: '%s' is not a number (column %s)", name,
                      row.line, j, f, header.fields[j])
          end
        end
        if c.index then
          key[c.base] = key[c.base] or {}
          key[c.base][c.index] = v
        else
          key[c.base] = v
        end
      end
    end
    keys[i], at[i] = key, row.line
  end
  return keys, at
end

-- JSON: a small reader of an array of objects (strings, numbers, arrays
-- of numbers).
local function read_json(name, text)
  local pos, keys, at = 1, {}, {}
  local function line_of(p)
    local l = 1
    for _ in text:sub(1, p - 1):gmatch("\n") do l = l + 1 end
    return l
  end
  local function err(msg)
    fail.data("%s:%d:1: %s", name, line_of(pos), msg)
  end
  local function skip() pos = text:find("[^ \t\r\n]", pos) or #text + 1 end
  local function expect(ch)
    skip()
    if text:sub(pos, pos) ~= ch then err(("expected '%s'"):format(ch)) end
    pos = pos + 1
  end
  local value
  local function list(item)
    local out = {}
    expect("[")
    skip()
    if text:sub(pos, pos) == "]" then pos = pos + 1 return out end
    while true do
      out[#out + 1] = item()
      skip()
      local ch = text:sub(pos, pos)
      pos = pos + 1
      if ch == "]" then return out end
      if ch ~= "," then pos = pos - 1 err("expected ',' or ']'") end
    end
  end
  function value()
    skip()
    local ch = text:sub(pos, pos)
    if ch == '"' then
      local s, e = text:find('^"[^"\\]*"', pos)
      if not s then err("a string without its closing '\"'") end
      pos = e + 1
      return text:sub(s + 1, e - 1)
    elseif ch == "[" then
      return list(value)
    end
    local s, e = text:find("^-?%d+%.?%d*[eE]?[+-]?%d*", pos)
    local v = s and number(text:sub(s, e))
    if not v then err("expected a number, a string or an array") end
    pos = e + 1
    return v
  end
  local function object()
    skip()
    local start = pos
    expect("{")
    local key = {}
    skip()
    if text:sub(pos, pos) == "}" then pos = pos + 1 return key end
    while true do
      skip()
      local field = value()
      if type(field) ~= "string" then err("expected a field name") end
      expect(":")
      key[field] = value()
      skip()
      local ch = text:sub(pos, pos)
      pos = pos + 1
      if ch == "}" then break end
      if ch ~= "," then pos = pos - 1 err("expected ',' or '}'") end
    end
    at[#keys + 1] = line_of(start)
    keys[#keys + 1] = key
    return key
  end
  list(object)
  skip()
  if pos <= #text then err("unexpected text after the array") end
  return keys, at
end

-- The text of the file at path ("-": standard input), and its name.
local function read(path)
  if path == "-" then return io.read("a"), "<stdin>" end
  local f, e = io.open(path, "rb")
  if not f then fail.data("%s", e) end
  local text = f:read("a")
  f:close()
  return text or "", path
end

--- The curve of a keys file: spline.keys of its rows (key k is the k-th
-- row, which the module's error names), or fail.data.
function M.curve(path)
  local text, name = read(path)
  local keys
  if text:find("^%s*%[") then keys = read_json(name, text)
  else keys = read_csv(name, text) end
  local ok, c = pcall(spline.keys, keys)
  if not ok then fail.data("%s: %s", name, tostring(c)) end
  return c, name
end

--- spline keys DATA [-o OUT]: writes the picture with write_picture (the
-- commands' writer); returns the files read (for --watch).
function M.run(r, write_picture)
  local c, name = M.curve(r.operand)
  local t0, t1 = c:domain()
  local text = draw.sheet {
    title = r.title or ("%s: %d keys, t in [%g, %g]"):format(name, #c, t0, t1),
    columns = 1, width = r.width or 600, height = r.height or 300,
    panels = { { title = "handles drawn: (t -+ w dt, v -+ w dt m)",
                 curve = c, handles = true } } }
  write_picture(r.output or ((r.operand == "-" and "stdin" or r.operand)
                             .. ".svg"), text)
  return { r.operand }
end

return M
