--- spline.keys: keyframe curves, values over time from keys with handles
-- (docs/lua.md, "Keyframe curves"). The core (src/core/spl_keys*.c)
-- resolves the slopes and evaluates; this file reads the user's keys into
-- the columns the core takes, names every key and field in its errors,
-- and makes the edits that rebuild (set, insert, remove), the text of
-- spline.dump and the curve of spline.load.
local core = require "spline.core"
local blame = require "spline.blame"

local keys = {}

local rawlen = rawlen or function(t) return #t end  -- 5.1: # is raw

-- Mode and extrapolation names to the core's numbers, from the core.
local MODE, EXTRAP = {}, {}
for i, name in ipairs(core.key_modes) do MODE[name] = i - 1 end
for i, name in ipairs(core.key_extrapolations) do EXTRAP[name] = i - 1 end
local MODE_NAMES = table.concat(core.key_modes, ", ")
local EXTRAP_NAMES = table.concat(core.key_extrapolations, ", ")

local FIELDS = {}
for _, f in ipairs { "t", "v", "mode", "in_mode", "out_mode", "slope",
                     "in_slope", "out_slope", "weight", "in_weight",
                     "out_weight" } do
  FIELDS[f] = true
end

local THIRD = 1 / 3

-- A key's field: named, or positional (t and v only).
local function field(key, name, pos)
  local v = rawget(key, name)
  if v == nil and pos then v = rawget(key, pos) end
  return v
end

-- The dimension of a value: 1 for a number, the length of a table.
local function dim_of(v)
  if type(v) == "number" then return 1 end
  if type(v) == "table" then return rawlen(v) end
  return nil
end

-- One key (the table at list index i) into the columns, or an error
-- naming the key and the field, against argument `which` of who (not
-- `arg`: Lua 5.1's vararg functions have a local of that name).
local function read_key(cols, i, key, who, which)
  local function bad(msg, ...)
    blame.fail(who, which, "key %d: " .. msg, i, ...)
  end
  if type(key) ~= "table" then bad("table expected, got %s", type(key)) end
  for k in next, key do
    if not (k == 1 or k == 2 or FIELDS[k]) then
      bad("unknown field '%s' (t, v, mode, in_mode, out_mode, slope, "
          .. "in_slope, out_slope, weight, in_weight, out_weight)",
          tostring(k))
    end
  end
  local t, v = field(key, "t", 1), field(key, "v", 2)
  if type(t) ~= "number" then bad("t: number expected, got %s", type(t)) end
  local d = dim_of(v)
  if d == nil or d < 1 then
    bad("v: number or table of numbers expected, got %s", type(v))
  end
  cols.d = cols.d or d
  if d ~= cols.d then
    bad("v has %d coordinate%s, expected %d as key 1's (mixed dimensions)",
        d, d == 1 and "" or "s", cols.d)
  end
  local function mode(name)
    local m = rawget(key, name)
    local both = rawget(key, "mode")
    if m == nil then
      m = both
      if m == "constant" and name == "in_mode" then m = nil end  -- auto
      name = "mode"
    end
    if m == nil then return MODE.auto end
    if MODE[m] == nil then
      bad("%s: unknown mode %s (%s)", name,
          type(m) == "string" and ("'" .. m .. "'") or type(m), MODE_NAMES)
    end
    return MODE[m]
  end
  local function side(name, both, default)
    local x = rawget(key, name)
    if x == nil then x = rawget(key, both) end
    if x == nil then return default end
    if default ~= false and type(x) ~= "number" then
      bad("%s: number expected, got %s", name, type(x))
    end
    if default == false and dim_of(x) ~= cols.d then
      bad("%s: %s expected, got %s", name, cols.d == 1 and "number"
          or ("table of " .. cols.d .. " numbers"), type(x) == "table"
          and (rawlen(x) .. " numbers") or type(x))
    end
    return x
  end
  cols.t[i], cols.v[i] = t, v
  cols.in_mode[i], cols.out_mode[i] = mode("in_mode"), mode("out_mode")
  cols.in_slope[i] = side("in_slope", "slope", false)
  cols.out_slope[i] = side("out_slope", "slope", false)
  cols.in_weight[i] = side("in_weight", "weight", THIRD)
  cols.out_weight[i] = side("out_weight", "weight", THIRD)
end

-- The curve of list (an array of keys) with opts { pre =, post = }, its
-- errors against who's arguments.
local function build(list, opts, who)
  if type(list) ~= "table" then
    blame.fail(who, "keys", "table of keys expected, got %s", type(list))
  end
  if opts == nil then opts = {} end
  if type(opts) ~= "table" then
    blame.fail(who, "opts", "table of options expected, got %s", type(opts))
  end
  local cols = { t = {}, v = {}, in_mode = {}, out_mode = {}, in_slope = {},
                 out_slope = {}, in_weight = {}, out_weight = {} }
  for k, v in next, opts do
    if k ~= "pre" and k ~= "post" and not (k == "keys" and v == list) then
      blame.fail(who, "opts", "unknown option '%s' (pre, post)", tostring(k))
    end
  end
  for _, k in ipairs { "pre", "post" } do
    local e = rawget(opts, k) or "constant"
    if EXTRAP[e] == nil then
      blame.fail(who, "opts", "opts.%s: unknown extrapolation %s (%s)", k,
                 type(e) == "string" and ("'" .. e .. "'") or type(e),
                 EXTRAP_NAMES)
    end
    cols[k] = EXTRAP[e]
  end
  cols.n = rawlen(list)
  if cols.n < 2 then
    blame.fail(who, "keys", "need at least 2 keys, got %d", cols.n)
  end
  for i = 1, cols.n do read_key(cols, i, rawget(list, i), who, "keys") end
  local c = blame.call(core.keys_new, cols, who.name, who.keys)
  return c  -- not a tail call: Lua 5.1 would lose the caller's line
end

local KEYS = { name = "keys", keys = 1, opts = 2 }

--- spline.keys(keys [, opts]): a keyframe curve.
function keys.new(list, opts)
  local c = build(list, opts, KEYS)
  return c
end

local methods = core.keys_methods

-- The options that rebuild c (its extrapolations).
local function opts_of(c)
  local pre, post = c:extrapolation()
  return { pre = pre, post = post }
end

-- c rebuilt from list (its keys, edited) by the edit `name`, whose
-- argument `arg` a bad key blames.
local function rebuild(c, list, name, arg)
  local fresh = build(list, opts_of(c), { name = name, keys = arg, opts = arg })
  core.keys_replace(c, fresh)
  return c
end

-- A key index for edit `name` (argument 1), 1..n.
local function index_arg(c, k, name)
  local n = #c
  if type(k) ~= "number" or k % 1 ~= 0 or k < 1 or k > n then
    blame.fail({ name = name, k = 1 }, "k", "key index 1..%d expected, got %s",
               n, tostring(k))
  end
  return k
end

-- Under LuaJIT, the batches into FFI arrays (lua/spline/keys_ffi.lua).
require("spline.keys_ffi").install(core, methods)

--- c:set(k, key): key k replaced; auto and clamped neighbours follow.
function methods.set(c, k, key)
  local list = c:keys()
  list[index_arg(c, k, "set")] = key
  rebuild(c, list, "set", 2)
  return c
end

--- c:remove(k): key k removed (at least 2 keys stay).
function methods.remove(c, k)
  local list = c:keys()
  table.remove(list, index_arg(c, k, "remove"))
  if #list < 2 then
    blame.fail({ name = "remove", k = 1 }, "k", "a curve keeps at least 2 "
               .. "keys")
  end
  rebuild(c, list, "remove", 1)
  return c
end

--- c:insert(key) -> its index: a key added where its time puts it.
function methods.insert(c, key)
  local list = c:keys()
  local t = type(key) == "table" and field(key, "t", 1)
  if type(t) ~= "number" then
    blame.fail({ name = "insert", key = 1 }, "key", "key: a table with a "
               .. "number t expected")
  end
  local at = #list + 1
  for i = 1, #list do
    if list[i].t >= t then at = i break end
  end
  table.insert(list, at, key)
  rebuild(c, list, "insert", 1)
  return at
end

--- c:recipe() -> { keys = c:keys(), pre =, post = }: spline.keys(r.keys, r)
-- rebuilds c.
function methods.recipe(c)
  local r = opts_of(c)
  r.keys = c:keys()
  return r
end

--- true if x is a keyframe curve.
function keys.is(x)
  return type(x) == "userdata" and getmetatable(x) ~= nil
         and getmetatable(x).__index == methods
end

-- The text format (lua/spline/keys_text.lua).
local text = require "spline.keys_text"
keys.dump, keys.is_text = text.dump, text.is_text

--- The curve in text (spline.load). Never runs code from the text.
function keys.load(s)
  local list, opts = text.parse(s)
  local c = build(list, opts, { name = "load", keys = 1, opts = 1 })
  return c
end

return keys
