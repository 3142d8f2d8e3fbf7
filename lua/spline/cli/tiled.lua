--- Tiled maps as data (docs/cli.md, "Tiled maps"): a map saved as JSON
-- (.tmj, .json) or exported as Lua (`return { ... }`), read as data --
-- the Lua export is parsed, never run. Every polyline and polygon object,
-- in object layers at any depth of group layers, is a candidate; its
-- points are relative to the object, so the object's position is added
-- (and its rotation, degrees clockwise about that position, applied);
-- a polygon is closed (its first point repeated at the end). Errors are
-- FILE:LINE:COLUMN: message (fail.data).
local fail = require "spline.cli.fail"
local data = require "spline.cli.data"

local tiled = {}

local where = data.where

-- A reader of one of the two syntaxes: JSON values, or the constructors
-- of a Lua export (numbers, strings, booleans, nil, tables with
-- `name =`, `["name"] =` and positional fields; comments).
local function parser(name, text, lua)
  local pos = 1
  local function err(msg, at)
    local l, c = where(text, at or pos)
    fail.data("%s:%d:%d: %s", name, l, c, msg)
  end
  local function skip()
    while true do
      pos = text:find("[^ \t\r\n]", pos) or #text + 1
      if not (lua and text:find("^%-%-", pos)) then return end
      local long = text:match("^%-%-%[(=*)%[", pos)
      if long then
        local _, e = text:find("]" .. long .. "]", pos, true)
        pos = (e or #text) + 1
      else
        pos = (text:find("\n", pos, true) or #text) + 1
      end
    end
  end
  local function str()
    local q = text:sub(pos, pos)
    local out, i = {}, pos + 1
    while true do
      local c = text:sub(i, i)
      if c == "" or c == "\n" then err("unfinished string", pos) end
      if c == q then break end
      if c == "\\" then
        local e = text:sub(i + 1, i + 1)
        local map = { n = "\n", t = "\t", r = "\r", b = "\b", f = "\f",
                      ['"'] = '"', ["'"] = "'", ["\\"] = "\\", ["/"] = "/" }
        if e == "u" and not lua then
          local hex = text:match("^%x%x%x%x", i + 2)
          if not hex then err("bad \\u escape", i) end
          local v = tonumber(hex, 16)
          out[#out + 1] = v < 128 and string.char(v) or "?"
          i = i + 6
        elseif map[e] then
          out[#out + 1] = map[e]
          i = i + 2
        else err(("unknown escape '\\%s'"):format(e), i) end
      else
        out[#out + 1] = c
        i = i + 1
      end
    end
    pos = i + 1
    return table.concat(out)
  end
  local value
  local function number()
    local s, e = text:find("^-?%d+%.?%d*[eE]?[+-]?%d*", pos)
    if not s then s, e = text:find("^-?%.%d+[eE]?[+-]?%d*", pos) end
    local v = s and tonumber(text:sub(s, e))
    if not v then
      err(("expected a value, found '%s'"):format(text:sub(pos, pos) ~= ""
          and text:sub(pos, pos) or "end of file"))
    end
    pos = e + 1
    return v
  end
  local function word(w, v)
    if text:sub(pos, pos + #w - 1) == w then pos = pos + #w return true, v end
  end
  -- { fields = {k = v}, list = {v...}, at = {k = pos} }: a table or a JSON
  -- object/array, keeping where each field was
  local function aggregate(open, close)
    local t = { fields = {}, list = {}, at = {}, pos = pos }
    pos = pos + 1
    skip()
    if text:sub(pos, pos) == close then pos = pos + 1 return t end
    while true do
      skip()
      local key, at = nil, pos
      if lua then
        local id, after = text:match("^([%a_][%w_]*)%s*=()", pos)
        if id and text:sub(after, after) ~= "=" then key, pos = id, after
        elseif text:sub(pos, pos) == "[" then
          pos = pos + 1
          skip()
          key = value()
          skip()
          if text:sub(pos, pos) ~= "]" then err("expected ']'") end
          pos = pos + 1
          skip()
          if text:sub(pos, pos) ~= "=" then err("expected '='") end
          pos = pos + 1
        end
      elseif open == "{" then
        if text:sub(pos, pos) ~= '"' then err("expected a string key") end
        key = str()
        skip()
        if text:sub(pos, pos) ~= ":" then err("expected ':'") end
        pos = pos + 1
      end
      skip()
      local v = value()
      if key ~= nil then t.fields[key], t.at[key] = v, at
      else t.list[#t.list + 1] = v end
      skip()
      local c = text:sub(pos, pos)
      if c == close then pos = pos + 1 return t end
      if c ~= "," and not (lua and c == ";") then
        err(("expected ',' or '%s'"):format(close))
      end
      pos = pos + 1
      skip()
      if lua and text:sub(pos, pos) == close then pos = pos + 1 return t end
    end
  end
  function value()
    skip()
    local c = text:sub(pos, pos)
    if c == "{" then return aggregate("{", "}") end
    if not lua and c == "[" then return aggregate("[", "]") end
    if c == '"' or (lua and c == "'") then return str() end
    local ok, v = word("true", true)
    if ok then return v end
    ok, v = word("false", false)
    if ok then return v end
    if word(lua and "nil" or "null") then return nil end
    return number()
  end
  return function()
    skip()
    if lua then
      if not word("return") then err("expected 'return {' (a Tiled Lua export)") end
      skip()
    end
    local v = value()
    skip()
    if pos <= #text then err("unexpected text after the map") end
    return v
  end
end

--- Whether text looks like a Tiled map: a JSON object or a Lua export.
function tiled.is_map(text)
  return text:find("^%s*{") ~= nil or text:find("^%s*return%s*{") ~= nil
         or text:find("^%s*%-%-") ~= nil
end

-- A field of an aggregate t: t's value for key, as a list when it is one.
local function get(t, key)
  return type(t) == "table" and t.fields[key]
end
local function items(t)
  if type(t) ~= "table" then return {} end
  return t.list
end

-- The polyline and polygon objects of the layers, depth first.
local function collect(layers, out)
  for _, layer in ipairs(items(layers)) do
    local kind = get(layer, "type")
    if kind == "group" then collect(get(layer, "layers"), out)
    elseif kind == "objectgroup" then
      for _, o in ipairs(items(get(layer, "objects"))) do
        if get(o, "polyline") or get(o, "polygon") then
          out[#out + 1] = { obj = o, layer = get(layer, "name") }
        end
      end
    end
  end
  return out
end

-- "polyline 'river' (id 3)".
local function describe(c)
  local o = c.obj
  local n = get(o, "name")
  return ("%s%s (id %s)"):format(get(o, "polygon") and "polygon" or "polyline",
                                 type(n) == "string" and n ~= ""
                                 and (" '" .. n .. "'") or "",
                                 tostring(get(o, "id")))
end

--- The points of one object of a map's text: { name, points, dim = 2,
-- where (for point i: { line, cols = {column, column} }) } as
-- data.parse gives them. object: a name or an id (nil: the only one).
function tiled.parse(name, text, object)
  local lua = text:find("^%s*return") ~= nil or text:find("^%s*%-%-") ~= nil
  local map = parser(name, text, lua)()
  if type(map) ~= "table" or not get(map, "layers") then
    fail.data("%s:1:1: not a Tiled map (no layers)", name)
  end
  local found = collect(get(map, "layers"), {})
  local picked
  if object then
    for _, c in ipairs(found) do
      local id = get(c.obj, "id")
      if get(c.obj, "name") == object or (id and tostring(id) == object) then
        if picked then
          local l, col = where(text, c.obj.pos)
          fail.data("%s:%d:%d: more than one object is named '%s' (%s and "
                    .. "%s): give its id", name, l, col, object,
                    describe(picked), describe(c))
        end
        picked = c
      end
    end
  elseif #found == 1 then picked = found[1] end
  if not picked then
    local list = {}
    for i, c in ipairs(found) do list[i] = describe(c) end
    if #found == 0 then
      fail.data("%s:1:1: the map has no polyline or polygon objects", name)
    end
    fail.data("%s:1:1: %s (--object NAME or ID): %s", name, object
              and ("no polyline or polygon object '" .. object .. "'")
              or "choose an object", table.concat(list, ", "))
  end
  local o = picked.obj
  local key = get(o, "polygon") and "polygon" or "polyline"
  local ox, oy = get(o, "x") or 0, get(o, "y") or 0
  local a = math.rad(get(o, "rotation") or 0)
  local ca, sa = math.cos(a), math.sin(a)
  local points, at = {}, {}
  for i, p in ipairs(items(get(o, key))) do
    local x, y = get(p, "x"), get(p, "y")
    local l, c = where(text, type(p) == "table" and p.pos or 1)
    if type(x) ~= "number" or type(y) ~= "number" then
      fail.data("%s:%d:%d: point %d of %s: x and y must be numbers", name, l,
                c, i, describe(picked))
    end
    points[i] = { ox + ca * x - sa * y, oy + sa * x + ca * y }
    at[i] = { line = l, cols = { c, c } }
  end
  if key == "polygon" and #points > 0 then
    points[#points + 1] = { points[1][1], points[1][2] }
    at[#at + 1] = at[1]
  end
  if #points < 2 then
    local l, c = where(text, o.pos)
    fail.data("%s:%d:%d: %s has %d point%s; a spline needs at least 2", name,
              l, c, describe(picked), #points, #points == 1 and "" or "s")
  end
  return { name = name, points = points, dim = 2, names = { "x", "y" },
           where = at, closed = key == "polygon" }
end

return tiled
