--- Numbers and tables as the command prints them: every number with 17
-- significant digits (it reads back as the same double), as aligned text,
-- CSV or JSON. Infinite values (the curvature at a cusp) are `inf` in
-- text and CSV and null in JSON, which has no infinity.
local report = {}

--- A number that round-trips: %.17g (12, 0.10000000000000001).
function report.number(v)
  if v ~= v then return "nan" end
  if v == math.huge then return "inf" end
  if v == -math.huge then return "-inf" end
  if math.type(v) == "integer" then return tostring(v) end
  return ("%.17g"):format(v)
end

local function cell(v)
  if type(v) == "number" then return report.number(v) end
  return tostring(v)
end

--- Rows (arrays of values) under a header, columns padded to align.
function report.text(header, rows)
  local width = {}
  local all = { header }
  for _, r in ipairs(rows) do all[#all + 1] = r end
  local cells = {}
  for i, r in ipairs(all) do
    cells[i] = {}
    for j = 1, #header do
      cells[i][j] = cell(r[j])
      width[j] = math.max(width[j] or 0, #cells[i][j])
    end
  end
  local out = {}
  for i, r in ipairs(cells) do
    local line = {}
    for j, c in ipairs(r) do
      line[j] = j < #r and c .. (" "):rep(width[j] - #c) or c
    end
    out[i] = table.concat(line, "  ")
  end
  return table.concat(out, "\n") .. "\n"
end

local function csv_cell(v)
  local s = cell(v)
  if s:find('[,"\n]') then s = '"' .. s:gsub('"', '""') .. '"' end
  return s
end

--- The same as CSV.
function report.csv(header, rows)
  local out = {}
  for i, r in ipairs({ header, table.unpack(rows) }) do
    local line = {}
    for j = 1, #header do line[j] = csv_cell(r[j]) end
    out[i] = table.concat(line, ",")
  end
  return table.concat(out, "\n") .. "\n"
end

local function json_string(s)
  return '"' .. s:gsub('[%c"\\]', function(c)
    local named = { ['"'] = '\\"', ["\\"] = "\\\\", ["\n"] = "\\n",
                    ["\t"] = "\\t", ["\r"] = "\\r" }
    return named[c] or ("\\u%04x"):format(c:byte())
  end) .. '"'
end

--- A Lua value as JSON: tables with keys 1..n are arrays, others objects
-- (keys sorted, or in the order `order` gives).
function report.json(v, order)
  local t = type(v)
  if t == "number" then
    if v ~= v or v == math.huge or v == -math.huge then return "null" end
    return report.number(v)
  elseif t == "string" then return json_string(v)
  elseif t == "boolean" then return tostring(v)
  elseif v == nil then return "null"
  end
  if #v > 0 or next(v) == nil then
    local items = {}
    for i, x in ipairs(v) do items[i] = report.json(x, order) end
    return "[" .. table.concat(items, ", ") .. "]"
  end
  local keys, seen = {}, {}
  for _, k in ipairs(order or {}) do
    if v[k] ~= nil then keys[#keys + 1] = k; seen[k] = true end
  end
  local rest = {}
  for k in pairs(v) do if not seen[k] then rest[#rest + 1] = k end end
  table.sort(rest)
  for _, k in ipairs(rest) do keys[#keys + 1] = k end
  local items = {}
  for i, k in ipairs(keys) do
    items[i] = json_string(tostring(k)) .. ": " .. report.json(v[k], order)
  end
  return "{" .. table.concat(items, ", ") .. "}"
end

--- Write text to path ("-": standard output).
function report.write(path, text)
  if path == "-" then io.stdout:write(text) return end
  local f, err = io.open(path, "wb")
  if not f then
    require("spline.cli.fail").data("%s", err)
  end
  f:write(text)
  f:close()
end

return report
