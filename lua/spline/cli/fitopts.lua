--- The fit options of the command line, by the module's names: each flag
-- is an option of spline.fit (`--param`, `--ends`, `--tangents`,
-- `--tension`, `--continuity`, `--bias`, `--extrapolate`), and the values
-- each takes come from the module itself (core.params, core.ends,
-- core.rules, core.extrapolations, spline.params, spline.ends), so a rule
-- or end kind added to the core is a value here too. A value is checked
-- when it is read (fail.usage, naming the flag); what depends on the
-- data's dimension (how many numbers an end takes) when the options are
-- built for it.
local core = require "spline.core"
local spline = require "spline"
local fail = require "spline.cli.fail"

local fitopts = {}

--- The fit options' flags, in the order help lists them.
fitopts.KEYS = { "param", "ends", "tangents", "tension", "continuity",
                 "bias", "extrapolate" }

-- Other spellings of the core's names that read better on a command
-- line: the end kind with a tangent value is SPL_END_CLAMPED in spline.h.
local ALIASES = { clamped = "tangent" }

local function by_index(t)
  local list = {}
  for name, v in pairs(t) do list[#list + 1] = { name, v.index } end
  table.sort(list, function(a, b) return a[2] < b[2] end)
  for i, e in ipairs(list) do list[i] = e[1] end
  return list
end

local function sorted_keys(t)
  local list = {}
  for k in pairs(t) do list[#list + 1] = k end
  table.sort(list)
  return list
end

local function append(a, b)
  local out = {}
  for _, v in ipairs(a) do out[#out + 1] = v end
  for _, v in ipairs(b) do out[#out + 1] = v end
  return out
end

--- The names each option takes (for checks, hints and help).
function fitopts.names(key)
  if key == "param" then
    local list = {}  -- those a name gives whole: not alpha, lengths, knots
    for _, n in ipairs(core.params) do
      if n ~= "alpha" and n ~= "lengths" and n ~= "knots" then list[#list + 1] = n end
    end
    return append(list, sorted_keys(spline.params))
  elseif key == "tangents" then
    local list = {}  -- "given" needs an array of tangents: not a name here
    for _, n in ipairs(by_index(core.rules)) do
      if n ~= "given" then list[#list + 1] = n end
    end
    return list
  elseif key == "ends" then
    local list = {}
    for _, n in ipairs(by_index(core.ends)) do
      list[#list + 1] = n
      for alias, name in pairs(ALIASES) do
        if name == n then list[#list + 1] = alias end
      end
    end
    return append(list, sorted_keys(spline.ends))
  elseif key == "extrapolate" then
    return append({}, core.extrapolations)
  end
end

local function one_of(flag, key, value, what)
  local names = fitopts.names(key)
  for _, n in ipairs(names) do if n == value then return value end end
  fail.usage("--%s: unknown %s '%s'%s (%s)", flag, what, value,
             fail.hint(value, names), table.concat(names, ", "))
end

local function finite(flag, s, what)
  local v = tonumber(s)
  if v == nil or v ~= v or v == math.huge or v == -math.huge then
    fail.usage("--%s: %s must be a finite number, got '%s'", flag, what, s)
  end
  return v
end

-- One end: { name (the core's or a preset's), values, info (core.ends
-- entry or nil for a preset) }.
local function read_end(flag, part, alone)
  local name, rest = part:match("^([^:]*):?(.*)$")
  local e = { name = ALIASES[name] or name, typed = name, values = {},
              text = part }
  if rest ~= "" then
    for v in (rest .. ":"):gmatch("([^:]*):") do
      e.values[#e.values + 1] = finite(flag, v, "an end's value")
    end
  end
  e.info = core.ends[e.name]
  if not e.info then
    if type(spline.ends[e.name]) ~= "function" then
      one_of(flag, "ends", name, "end condition")
    end
  elseif e.info.both and not alone then
    fail.usage("--%s: %s closes the curve: give it for both ends at once "
               .. "(--%s %s)", flag, name, flag, name)
  end
  if #e.values > 0 and not (e.info and e.info.key) then
    fail.usage("--%s: %s takes no values, got '%s'", flag, name, part)
  end
  if #e.values == 0 and e.info and e.info.key then
    fail.usage("--%s: %s needs its value: %s:V1[:V2...] (one number per "
               .. "coordinate%s)", flag, name, name,
               e.info.key == "r" and ", after A:B" or "")
  end
  return e
end

--- A flag's value, checked: what fitopts.build turns into the module's
-- option. flag is the name the user typed (for messages).
function fitopts.read(key, value, flag)
  flag = flag or key
  if key == "param" then
    if tonumber(value) then
      local alpha = finite(flag, value, "the exponent alpha")
      if alpha < 0 then fail.usage("--%s: the exponent alpha must be >= 0, got %s", flag, value) end
      return alpha
    end
    return one_of(flag, key, value, "parameterisation")
  elseif key == "tangents" then
    return one_of(flag, key, value, "tangent rule")
  elseif key == "extrapolate" then
    return one_of(flag, key, value, "extrapolation")
  elseif key == "ends" then
    local parts = {}
    for p in (value .. ","):gmatch("([^,/]*)[,/]") do parts[#parts + 1] = p end
    if #parts > 2 or value == "" then
      fail.usage("--%s: expected END or FIRST,LAST, got '%s'", flag, value)
    end
    local ends = {}
    for i, p in ipairs(parts) do ends[i] = read_end(flag, p, #parts == 1) end
    return { flag = flag, ends = ends }
  else  -- tension, continuity, bias
    return finite(flag, value, key)
  end
end

-- One end as the module takes it, for data of dimension d.
local function end_value(flag, e, d)
  if not (e.info and e.info.key) then return e.name end
  local want = e.info.key == "r" and d + 2 or d
  if #e.values ~= want then
    fail.usage("--%s: '%s' has %d number%s; %s takes %d for %d-D data",
               flag, e.text, #e.values, #e.values == 1 and "" or "s",
               e.typed, want, d)
  end
  local v = e.values
  local first = e.info.key == "r" and 3 or 1
  local point = {}
  for i = first, #v do point[#point + 1] = v[i] end
  if d == 1 then point = point[1] end
  if e.info.key == "r" then return { a = v[1], b = v[2], r = point } end
  return { [e.info.key] = point }
end

--- The options table spline.fit takes, from the values fitopts.read
-- returned (by key), for data of dimension d.
function fitopts.build(values, d)
  local opts = {}
  for key, v in pairs(values) do
    if key == "ends" then
      local ends = v.ends
      if #ends == 1 and not (ends[1].info and ends[1].info.key) then
        opts.ends = ends[1].name  -- a name for both ends
      else
        local first = end_value(v.flag, ends[1], d)
        opts.ends = { first, ends[2] and end_value(v.flag, ends[2], d) or first }
      end
    else
      opts[key] = v
    end
  end
  return opts
end

return fitopts
