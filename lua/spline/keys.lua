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

-- Under LuaJIT, the batches into FFI arrays (doubles, or floats with a
-- stride), as a spline's: one call into the core on the object's own block
-- and cursor. Set up on first use; nil where the module's symbols cannot
-- be reached (spline.ffi found none), and then the C methods refuse cdata.
local batch  -- nil: not tried; false: none
local function ffi_batch()
  if batch ~= nil then return batch end
  batch = false
  local lib = type(jit) == "table" and require("spline.ffi").lib
  local ok, ffi = pcall(require, "ffi")
  if not lib or not ok then return false end
  pcall(ffi.cdef, [[
typedef struct spline_keys_ffi_cursor {
  size_t seg;
  double s, u, du, d2u;
} spline_keys_ffi_cursor;
typedef struct spline_keys_ffi_object {
  void *c;
  spline_keys_ffi_cursor cur[1];
  size_t edits;
} spline_keys_ffi_object;
int spl_keys_eval_many (const void *c, const double *ts, size_t m, int order,
                        double *out, spline_keys_ffi_cursor *cur,
                        spline_ffi_status *st);
size_t spl_keys_dim (const void *c);
]])
  local okt, obj = pcall(ffi.typeof, "spline_keys_ffi_object *")
  if not okt or core.keys_ffi_layout ~= ("size=%d c=%d cur=%d"):format(
      ffi.sizeof("spline_keys_ffi_object"),
      ffi.offsetof("spline_keys_ffi_object", "c"),
      ffi.offsetof("spline_keys_ffi_object", "cur")) then
    return false
  end
  local st = ffi.new("spline_ffi_status")
  local DPTR, FPTR = ffi.typeof("double *"), ffi.typeof("float *")
  local scratch = ffi.new("double[?]", 256 * 16)
  -- element type and count (nil for a pointer) of an FFI array
  local function elements(x)
    if type(x) ~= "cdata" then return nil end
    if ffi.istype(DPTR, x) then return "double", nil end
    if ffi.istype(FPTR, x) then return "float", nil end
    local kind = tostring(ffi.typeof(x)):match("^ctype<(%a+) ?%[%d*%]>$")
    if kind == "double" or kind == "float" then
      return kind, ffi.sizeof(x) / ffi.sizeof(kind)
    end
    return nil
  end
  batch = function(c, ts, out, m, stride, order, name, arg0)
    local function fail(arg, msg, ...)
      blame.raise(("bad argument #%d to '%s' (%s)"):format(arg, name,
                                                           msg:format(...)))
    end
    local p = ffi.cast(obj, c)
    local d = tonumber(lib.spl_keys_dim(p.c))
    local tk, tn = elements(ts)
    local ok_, on = elements(out)
    if tk ~= "double" then fail(arg0, "ts: an FFI array of doubles expected") end
    if ok_ == nil then
      fail(arg0 + 1, "out: an FFI array of doubles or floats expected, got %s",
           type(out))
    end
    m = m or tn
    if type(m) ~= "number" or m < 0 or m % 1 ~= 0 or (tn and m > tn) then
      fail(arg0 + 2, "m: a count of at most the ts given expected, got %s",
           tostring(m))
    end
    stride = stride or d
    if type(stride) ~= "number" or stride < d or stride % 1 ~= 0
        or (ok_ == "double" and stride ~= d) then
      fail(arg0 + 3, "stride: %s expected, got %s", ok_ == "double"
           and ("%d (doubles)"):format(d) or ("an integer >= %d"):format(d),
           tostring(stride))
    end
    if on ~= nil and m > 0 and (m - 1) * stride + d > on then
      fail(arg0 + 1, "out has room for %d values, %d needed", on,
           (m - 1) * stride + d)
    end
    local chunk = ok_ == "double" and m or 256
    local i0 = 0
    while i0 < m do
      local cnt = math.min(chunk, m - i0)
      local dst = ok_ == "double" and ffi.cast(DPTR, out) + i0 * d
                  or (d <= 16 and scratch or ffi.new("double[?]", cnt * d))
      if lib.spl_keys_eval_many(p.c, ffi.cast(DPTR, ts) + i0, cnt, order, dst,
                                p.cur, st) ~= 0 then
        fail(arg0, "ts[%d]: %s", i0 + tonumber(st.index) + 1,
             ffi.string(st.message))
      end
      if ok_ == "float" then
        local f = ffi.cast(FPTR, out)
        for i = 0, cnt - 1 do
          for j = 0, d - 1 do f[(i0 + i) * stride + j] = dst[i * d + j] end
        end
      end
      i0 = i0 + cnt
    end
    return out
  end
  return batch
end

-- eval, deriv and slope take FFI arrays there (under LuaJIT only: a Lua
-- wrapper costs a scalar call elsewhere); everything else is the C method's.
for name, order_at in pairs(type(jit) == "table" and { eval = false,
    slope = false, deriv = true } or {}) do
  local c_method = methods[name]
  methods[name] = function(c, t, ...)
    if type(t) == "cdata" then
      local f = ffi_batch()
      if f then
        local order, o, m, stride
        if order_at then order, o, m, stride = ... else o, m, stride = ... end
        order = order or (name == "eval" and 0 or 1)
        if order == 0 or order == 1 or order == 2 then
          local r = f(c, t, o, m, stride, order, name, 1)  -- as spline.ffi
          return r                                         -- counts
        end
      end
    end
    return c_method(c, t, ...)
  end
end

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

-- The text format (version 1), %.17g numbers so that every double comes
-- back exactly:
--   spline-keys 1
--   dim 1
--   pre constant
--   post cycle
--   keys 3
--   then one line per key: t, v (d numbers), in_mode, out_mode, in_slope
--   (d numbers), out_slope (d numbers, or d times "-" on a constant
--   side), in_weight, out_weight
local VERSION = 1

local function num(x) return ("%.17g"):format(x) end

local function coords(p, d)
  if type(p) == "number" then return num(p) end
  local t = {}
  for i = 1, d do t[i] = p and num(p[i]) or "-" end
  return table.concat(t, " ")
end

--- The text of a curve (spline.dump).
function keys.dump(c)
  local d = c:dim()
  local pre, post = c:extrapolation()
  local out = { "spline-keys " .. VERSION, "dim " .. d, "pre " .. pre,
                "post " .. post }
  local list = c:keys()
  out[#out + 1] = "keys " .. #list
  for _, k in ipairs(list) do
    out[#out + 1] = table.concat({ num(k.t), coords(k.v, d), k.in_mode,
                                   k.out_mode, coords(k.in_slope, d),
                                   coords(k.out_slope or false, d),
                                   num(k.in_weight), num(k.out_weight) }, " ")
  end
  return table.concat(out, "\n") .. "\n"
end

--- true if text is a curve's (spline.load asks).
function keys.is_text(text)
  return type(text) == "string" and text:match("^spline%-keys ") ~= nil
end

--- The curve in text (spline.load), or an error naming the line. Never
-- runs code from the text.
function keys.load(text)
  local rows, at = {}, 0  -- every line's words, read once
  for line in (text .. "\n"):gmatch("([^\n]*)\n") do
    local w = {}
    for x in line:gmatch("%S+") do w[#w + 1] = x end
    rows[#rows + 1] = w
  end
  local function fail(msg, ...)
    blame.raise(("spline.load: line %d: " .. msg):format(at, ...))
  end
  local function words()
    at = at + 1
    return rows[at] or {}
  end
  local function number(s)
    local x = s and s:match("^[-+]?[%d.]") and tonumber(s)
    if s and (s == "inf" or s == "-inf") then x = nil end
    if not x then fail("'%s' is not a number", tostring(s)) end
    return x
  end
  local function keyword(name)
    local w = words()
    if w[1] ~= name or #w ~= 2 then fail("'%s <value>' expected", name) end
    return w[2]
  end
  if tonumber(keyword("spline-keys")) ~= VERSION then
    fail("not version %d", VERSION)
  end
  local d = tonumber(keyword("dim"))
  if not d or d < 1 or d % 1 ~= 0 then fail("bad dimension") end
  local opts = { pre = keyword("pre"), post = keyword("post") }
  local n = tonumber(keyword("keys"))
  if not n or n < 0 or n % 1 ~= 0 or n > #rows then fail("bad count") end
  local list = {}
  local function point(w, from)
    if w[from] == "-" then return nil end
    if d == 1 then return number(w[from]) end
    local p = {}
    for j = 1, d do p[j] = number(w[from + j - 1]) end
    return p
  end
  for i = 1, n do
    local w = words()
    if #w ~= 5 + 3 * d then fail("expected %d words, got %d", 5 + 3 * d, #w) end
    list[i] = { t = number(w[1]), v = point(w, 2), in_mode = w[d + 2],
                out_mode = w[d + 3], in_slope = point(w, d + 4),
                out_slope = point(w, 2 * d + 4),
                in_weight = number(w[3 * d + 4]),
                out_weight = number(w[3 * d + 5]) }
  end
  for i = at + 1, #rows do
    if rows[i][1] then at = i fail("unexpected text") end
  end
  local c = build(list, opts, { name = "load", keys = 1, opts = 1 })
  return c
end

return keys
