--- Writing a spline's recipe as text and reading it back.
--
-- The format (version 1) is line by line, one keyword first, numbers in
-- %.17g so that every double comes back exactly:
--
--   spline-recipe 1
--   dim 2
--   param chord            (uniform, centripetal, alpha <number>, knots)
--   ends natural notaknot  (or periodic, anticyclic; then "end" lines)
--   end first tangent 1 0  (tangent, second: d numbers; row: a b then d)
--   tangents kb            (c2 ... pchip, or given)
--   tension 0  continuity 0  bias 0  extrapolate cubic   (one per line)
--   points 3               (then 3 lines of d numbers)
--   knots 3                (then 3 lines of 1 number, with param knots)
--   tangents-out 3, tangents-in 3   (with tangents given)
--
-- Reading never runs code: lines are split into words and numbers go
-- through tonumber only; anything unexpected is an error naming the line.
local core = require "spline.core"
local blame = require "spline.blame"

local recipe = {}

local VERSION = 1

-- The words of each keyword, from the core's descriptors: every rule, end
-- kind and extrapolation by its name; the parameterisations but lengths
-- (a recipe writes them as knots).
local NAMES = { tangents = {}, param = {}, extrapolate = {}, ends = {} }
for name in pairs(core.rules) do NAMES.tangents[name] = true end
for name in pairs(core.ends) do NAMES.ends[name] = true end
for _, name in ipairs(core.extrapolations) do NAMES.extrapolate[name] = true end
for _, name in ipairs(core.params) do
  if name ~= "lengths" then NAMES.param[name] = true end
end

local function num(x) return ("%.17g"):format(x) end

local function coords(p)
  if type(p) == "number" then return num(p) end
  local t = {}
  for i, v in ipairs(p) do t[i] = num(v) end
  return table.concat(t, " ")
end

--- The text of s's recipe (s:recipe()).
function recipe.dump(s)
  local keys = require "spline.keys"  -- a keyframe curve writes its own
  if keys.is(s) then return keys.dump(s) end
  if not pcall(core.methods.dim, s) then
    blame.fail({ name = "dump", s = 1 }, "s", "spline expected, got %s",
               type(s))
  end
  local r = s:recipe()
  local out = { "spline-recipe " .. VERSION, "dim " .. s:dim() }
  local function put(line) out[#out + 1] = line end
  if r.knots then put("param knots")
  elseif type(r.param) == "number" then put("param alpha " .. num(r.param))
  else put("param " .. r.param) end
  if r.ends == nil then  -- the rule makes its own end tangents
  elseif type(r.ends) == "string" then put("ends " .. r.ends)
  else
    local kinds = {}
    for i, e in ipairs(r.ends) do  -- a name, or the kind whose key e has
      kinds[i] = type(e) == "string" and e
      for name, info in pairs(core.ends) do
        if info.key and type(e) == "table" and e[info.key] ~= nil then
          kinds[i] = name
        end
      end
    end
    put("ends " .. kinds[1] .. " " .. kinds[2])
    for i, side in ipairs { "first", "last" } do
      local e = r.ends[i]
      if type(e) == "table" then  -- its value; a row's a and b first
        local row = e.a ~= nil and (num(e.a) .. " " .. num(e.b) .. " ") or ""
        put(("end %s %s %s%s"):format(side, kinds[i], row,
                                      coords(e[core.ends[kinds[i]].key])))
      end
    end
  end
  put("tangents " .. (type(r.tangents) == "table" and "given" or r.tangents))
  for _, k in ipairs { "tension", "continuity", "bias" } do
    put(k .. " " .. num(r[k]))
  end
  put("extrapolate " .. r.extrapolate)
  local function block(name, list)
    put(name .. " " .. #list)
    for _, p in ipairs(list) do put(coords(p)) end
  end
  block("points", r.points)
  if r.knots then block("knots", r.knots) end
  if type(r.tangents) == "table" then
    block("tangents-out", r.tangents)
    block("tangents-in", r.tangents_in)
  end
  return table.concat(out, "\n") .. "\n"
end

--- The recipe table in text (for spline.fit(r.points, r)), or raises an
-- error naming the line.
function recipe.parse(text)
  if type(text) ~= "string" then
    blame.fail({ name = "load", text = 1 }, "text", "string expected, got %s",
               type(text))
  end
  local R = blame.text_reader(text)
  local fail, words = R.fail, R.words
  local function numbers(w, from, count)
    local v = {}
    if #w - from + 1 ~= count then
      fail("expected %d numbers, got %d", count, #w - from + 1)
    end
    for i = from, #w do
      local x = tonumber(w[i])
      if not x or not w[i]:match("^[-+]?[%d.]") then
        fail("'%s' is not a number", w[i])
      end
      v[#v + 1] = x
    end
    return v
  end
  local w = words()
  if w[1] ~= "spline-recipe" then fail("not a spline recipe") end
  if tonumber(w[2]) ~= VERSION then fail("version %s is not %d", tostring(w[2]), VERSION) end
  local r, d, ends = { tension = 0, continuity = 0, bias = 0 }, nil, {}
  local function point(v) if d == 1 then return v[1] end return v end
  while R.at < #R.rows do
    w = words()
    local key = w[1]
    if key == nil then -- a blank line
    elseif key == "dim" then
      d = tonumber(w[2])
      if not d or d < 1 or d % 1 ~= 0 then fail("bad dimension") end
    elseif key == "param" then
      if not NAMES.param[w[2] or ""] then fail("unknown param '%s'", tostring(w[2])) end
      if w[2] == "alpha" then r.param = numbers(w, 3, 1)[1]
      elseif w[2] ~= "knots" then r.param = w[2] end
    elseif key == "ends" then
      for i = 2, #w do
        if not NAMES.ends[w[i]] then fail("unknown end '%s'", w[i]) end
      end
      if #w == 2 then r.ends = w[2] else ends = { w[2], w[3] } end
    elseif key == "end" then
      if not d then fail("dim must come first") end
      local i = w[2] == "first" and 1 or w[2] == "last" and 2
      if not i then fail("end first or end last expected") end
      local kind = core.ends[w[3] or ""]
      if not kind or not kind.key then
        fail("unknown end kind '%s'", tostring(w[3]))
      end
      if w[3] == "row" then  -- a b, then the value
        local v = numbers(w, 4, 2 + d)
        ends[i] = { a = v[1], b = v[2], [kind.key] = point({ table.unpack(v, 3) }) }
      else
        ends[i] = { [kind.key] = point(numbers(w, 4, d)) }
      end
    elseif key == "tangents" then
      if not NAMES.tangents[w[2] or ""] then fail("unknown rule '%s'", tostring(w[2])) end
      if w[2] ~= "given" then r.tangents = w[2] end
    elseif key == "tension" or key == "continuity" or key == "bias" then
      r[key] = numbers(w, 2, 1)[1]
    elseif key == "extrapolate" then
      if not NAMES.extrapolate[w[2] or ""] then fail("unknown extrapolation '%s'", tostring(w[2])) end
      r.extrapolate = w[2]
    elseif key == "points" or key == "knots" or key == "tangents-out"
        or key == "tangents-in" then
      if not d then fail("dim must come first") end
      local m = tonumber(w[2])
      if not m or m < 0 or m % 1 ~= 0 or m > #R.rows then fail("bad count") end
      local list = {}
      for i = 1, m do
        list[i] = key == "knots" and numbers(words(), 1, 1)[1]
                  or point(numbers(words(), 1, d))
      end
      if key == "points" then r.points = list
      elseif key == "knots" then r.knots = list
      elseif key == "tangents-out" then r.tangents = list
      else r.tangents_in = list end
    else
      fail("unknown keyword '%s'", key)
    end
  end
  if not r.points then R.at = #R.rows; fail("no points") end
  if type(r.ends) ~= "string" and #ends == 2 then
    r.ends = { ends[1], ends[2] }
  end
  return r
end

return recipe
