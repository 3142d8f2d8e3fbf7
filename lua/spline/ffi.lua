--- spline.ffi: under LuaJIT, the methods a game calls per object per frame
-- go through the FFI, which the trace compiler compiles into the trace,
-- where a call through the Lua C API would stop it: s:eval(t), s:deriv(t
-- [, order]), the batches of s:eval and s:deriv into spline.array or FFI
-- arrays (doubles, or floats with a stride), s:at_length(d) and
-- s:closest(p). Each calls the core's C function on the spline's own block
-- (no copy), read from the object at every call, so it is always the
-- current one; the caller holds the object, and so its block, for the
-- call. Anything else, and every argument these do not take as they are
-- (an error above all), goes to the C method, which gives the same values
-- and raises the same errors; everything else stays the C methods. Under
-- Lua 5.x, or when the module's symbols cannot be reached, nothing is
-- installed; when they can but a struct this file reads is laid out
-- otherwise than C lays it out, loading fails, naming the field. See
-- docs/lua.md, "LuaJIT".
local blame = require "spline.blame"

local M = {}

-- What this file reads of the module, under names of its own. The object
-- is src/lua/lua_binding.h's lspline; an array is lspl_array's header
-- (its doubles follow it); a status is spl_status.
local CDEF = [[
typedef struct spline_ffi_object {
  void *s;
  size_t cur[1];
  size_t edits;
} spline_ffi_object;
typedef struct spline_ffi_array { size_t m, d; } spline_ffi_array;
typedef struct spline_ffi_status {
  int code, field, item;
  size_t index, coord;
  double value;
  size_t subject;
  char message[160];
} spline_ffi_status;
typedef struct spline_ffi_near {
  const double *range, *hint;
  int chain;
} spline_ffi_near;
typedef struct spline_ffi_frame_opts {
  const double *normal, *up;
  const void *roll;
  const double *angles;
  int closed;
} spline_ffi_frame_opts;
typedef struct spline_ffi_pose {
  double t, point[3], tangent[3], normal[3], binormal[3];
} spline_ffi_pose;
int spl_end_of (const void *s, int last);
int spl_frame (const void *s, const double *cum, const double *table,
               double t, const spline_ffi_frame_opts *o, spline_ffi_pose *out,
               void *st);
int spl_eval (const void *s, double t, int order, double *out, size_t *cur,
              void *st);
int spl_eval_many_cur (const void *s, const double *ts, size_t m, int order,
                       double *out, size_t *cur, spline_ffi_status *st);
int spl_eval_many_float (const void *s, const double *ts, size_t m,
                         int order, float *out, size_t stride, size_t *cur,
                         spline_ffi_status *st);
size_t spl_dim (const void *s);
int spl_at_length (const void *s, const double *cum, double L, double *t,
                   void *st);
int spl_closest_opts (const void *s, const double *bvh, const double *q,
                      const spline_ffi_near *o, double *t, double *dist,
                      double *point,
                      void *st);
]]

-- The fields of each struct in CDEF, checked against C's layout.
local FIELDS = {
  spline_ffi_object = { "s", "cur", "edits" },
  spline_ffi_array = { "m", "d" },
  spline_ffi_status = { "code", "field", "item", "index", "coord", "value",
                        "subject", "message" },
  spline_ffi_near = { "range", "hint", "chain" },
  spline_ffi_frame_opts = { "normal", "up", "roll", "angles", "closed" },
  spline_ffi_pose = { "t", "point", "tangent", "normal", "binormal" },
}
local STRUCTS = { "spline_ffi_object", "spline_ffi_array",
                  "spline_ffi_status", "spline_ffi_near",
                  "spline_ffi_frame_opts", "spline_ffi_pose" }

-- Set by M.install: the FFI, the module's library, the C module and its
-- C methods, the types and metatables the methods tell objects by, and
-- the scratch buffers of the calls (one call at a time: no yield inside).
local ffi, lib, core, C
local OBJ, ARR, DPTR, FPTR, DVLA, FVLA
local MT, SMT, AMT
local out, q, r, st, NO_COORD, near, nr, nh, fopts, pose, up, PERIODIC

--- The layout of CDEF's structs as the FFI lays them out: { struct = {
-- size = , field = offset, ... } }, an array's `v` where its doubles begin.
function M.layout(the_ffi)
  local t = {}
  for _, name in ipairs(STRUCTS) do
    local l = { size = the_ffi.sizeof(name) }
    for _, f in ipairs(FIELDS[name]) do l[f] = the_ffi.offsetof(name, f) end
    t[name] = l
  end
  t.spline_ffi_array.v = t.spline_ffi_array.size
  return t
end

--- Raise an error naming the first struct, size or field whose place
-- differs between c (core.ffi_layout's second value) and mine (M.layout),
-- or that one of them lacks.
function M.check_layout(c, mine)
  local function differ(name, k, a, b)
    error(("spline.ffi: %s.%s is %s in C but %s in lua/spline/ffi.lua: "
           .. "the FFI path would misread it"):format(name, k, tostring(a),
                                                      tostring(b)), 0)
  end
  for _, name in ipairs(STRUCTS) do
    local cl, l = type(c) == "table" and c[name], mine[name]
    if type(cl) ~= "table" then differ(name, "*", "undescribed", "used") end
    for k, v in pairs(cl) do
      if l[k] ~= v then differ(name, k, v, l[k]) end
    end
    for k, v in pairs(l) do
      if cl[k] == nil then differ(name, k, nil, v) end
    end
  end
end

-- The module's C functions: from its own shared object (LuaJIT opens C
-- modules RTLD_LOCAL, so ffi.C does not see them) -- the file the module
-- says it was loaded from, or the one package.cpath finds -- or from the
-- executable that links it in. Only the very module that made the objects
-- will do: its spl_eval must be the one core.ffi_layout names.
local function core_library(anchor, loaded)
  local function same(l)
    local ok, yes = pcall(function()
      return ffi.cast("void *", l.spl_eval) == ffi.cast("void *", anchor)
    end)
    return ok and yes and l or nil
  end
  local function from(path)
    if type(path) ~= "string" then return nil end
    local ok, l = pcall(ffi.load, path)
    return ok and same(l) or nil
  end
  return from(loaded)
         or from(package.searchpath
                 and package.searchpath("spline.core", package.cpath))
         or same(ffi.C)
end

-- "bad argument #arg to 'name' (msg)" at the user's line.
local function fail(who, arg, msg, ...)
  blame.fail({ name = who.name, arg = arg }, "arg", msg, ...)
end

-- The object's fields, or nil for anything that is not a spline object.
local function object(s)
  if type(s) == "userdata" then
    local mt = getmetatable(s)
    if mt == MT or mt == SMT then return ffi.cast(OBJ, s) end
  end
  return nil
end

-- The values of a scalar call, or nil (then the C method answers).
local function scalar(p, t, order)
  local d = tonumber(lib.spl_dim(p.s))
  if d > 4 or lib.spl_eval(p.s, t, order, out, p.cur, nil) ~= 0 then
    return nil
  end
  return d
end

-- The d values of the last scalar call.
local function values(d)
  if d == 3 then return out[0], out[1], out[2]
  elseif d == 2 then return out[0], out[1]
  elseif d == 1 then return out[0] end
  return out[0], out[1], out[2], out[3]
end

-- A spline.array's header and doubles, or nil.
local function array(a)
  if type(a) == "userdata" and getmetatable(a) == AMT then
    local h = ffi.cast(ARR, a)
    return h, ffi.cast(DPTR, h + 1)
  end
  return nil
end

-- The batch into spline.array: as the C method, or nil for it to answer
-- (a new array, or an argument it refuses).
local function into_array(p, ts, o, order)
  local th, tv = array(ts)
  local oh, ov = array(o)
  if th == nil or oh == nil or th.d ~= 1 or oh.m ~= th.m
      or oh.d ~= lib.spl_dim(p.s) then
    return nil
  end
  if lib.spl_eval_many_cur(p.s, tv, th.m, order, ov, p.cur, nil) ~= 0 then
    return nil
  end
  return o
end

-- An FFI array's element type ("double" or "float") and count (nil for
-- a pointer), or nil for anything else.
local function elements(x)
  if type(x) ~= "cdata" then return nil end
  if ffi.istype(DPTR, x) then return "double", nil end
  if ffi.istype(FPTR, x) then return "float", nil end
  if ffi.istype(DVLA, x) then return "double", ffi.sizeof(x) / 8 end
  if ffi.istype(FVLA, x) then return "float", ffi.sizeof(x) / 4 end
  local kind = tostring(ffi.typeof(x)):match("^ctype<(%a+) ?%[%d+%]>$")
  if kind == "double" or kind == "float" then
    return kind, ffi.sizeof(x) / ffi.sizeof(kind)
  end
  return nil
end

local function count_arg(v, who, arg, what)
  if type(v) ~= "number" or v < 0 or v % 1 ~= 0 then
    fail(who, arg, "%s: a count (an integer >= 0) expected, got %s", what,
         v == nil and "nil" or type(v) == "number" and tostring(v)
         or type(v))
  end
  return v
end

-- The batch's status as the error the C method makes of it.
local function batch_error(who, arg)
  blame.call(core.status_error, arg, who.name,
             ("ts[%d]"):format(tonumber(st.index) + 1), st.code, st.field,
             st.item, tonumber(st.index),
             st.coord == NO_COORD and -1 or tonumber(st.coord), st.value,
             tonumber(st.subject), ffi.string(st.message))
end

-- The batch of FFI arrays: ts doubles, o doubles or floats, m points,
-- stride (floats only) in elements. arg0 is the argument number of ts.
local function into_cdata(p, ts, o, m, stride, order, who, arg0)
  local tk, tn = elements(ts)
  local ok, on = elements(o)
  local d = tonumber(lib.spl_dim(p.s))
  if tk ~= "double" then
    fail(who, arg0, "ts: an FFI array of doubles expected")
  end
  if ok == nil then
    fail(who, arg0 + 1, "out: an FFI array of doubles or floats expected, "
         .. "got %s", type(o))
  end
  if m == nil then
    if tn == nil then
      fail(who, arg0 + 2, "m: the number of parameters is needed when ts "
           .. "is a pointer")
    end
    m = tn
  end
  m = count_arg(m, who, arg0 + 2, "m")
  if tn ~= nil and m > tn then
    fail(who, arg0 + 2, "m is %d, but ts has %d parameters", m, tn)
  end
  if stride == nil then stride = d end
  stride = count_arg(stride, who, arg0 + 3, "stride")
  if ok == "double" and stride ~= d then
    fail(who, arg0 + 3, "stride: doubles are written %d to a point; a "
         .. "stride is for floats", d)
  end
  if stride < d then
    fail(who, arg0 + 3, "stride %d is less than the dimension %d", stride, d)
  end
  if on ~= nil and m > 0 and (m - 1) * stride + d > on then
    fail(who, arg0 + 1, "out has room for %d values, %d needed", on,
         (m - 1) * stride + d)
  end
  local rc
  if ok == "double" then
    rc = lib.spl_eval_many_cur(p.s, ts, m, order, o, p.cur, st)
  else
    rc = lib.spl_eval_many_float(p.s, ts, m, order, o, stride, p.cur, st)
  end
  if rc ~= 0 then batch_error(who, arg0) end
  return o
end

local EVAL = { name = "eval" }
local DERIV = { name = "deriv" }

--- s:eval(t), s:eval(ts, out) with spline.array, or s:eval(ts, out [, m
-- [, stride]]) with FFI arrays.
local function eval(...)
  local s, t, o, m, stride = ...
  local p = object(s)
  if p ~= nil then
    if type(t) == "number" then
      local d = scalar(p, t, 0)
      if d ~= nil then return values(d) end
    elseif type(t) == "cdata" then
      return into_cdata(p, t, o, m, stride, 0, EVAL, 1)
    else
      local res = into_array(p, t, o, 0)
      if res ~= nil then return res end
    end
  end
  return C.eval(...)
end

--- s:deriv(t [, order]), and the batches as eval's, the order second.
local function deriv(...)
  local s, t, order, o, m, stride = ...
  local p = object(s)
  if p ~= nil and (order == nil or order == 1 or order == 2
                   or order == 3) then
    order = order or 1
    if type(t) == "number" then
      local d = scalar(p, t, order)
      if d ~= nil then return values(d) end
    elseif type(t) == "cdata" then
      return into_cdata(p, t, o, m, stride, order, DERIV, 1)
    else
      local res = into_array(p, t, o, order)
      if res ~= nil then return res end
    end
  end
  return C.deriv(...)
end

-- The C methods' own caches (the block's user values, src/lua/lua_geom.c),
-- per object and kind ("length", "hierarchy"): the userdata, kept alive
-- here, and its doubles, tagged with the block and the object's edit
-- count they were made for (read before the call, so a tag is never newer
-- than its data). A stale one is asked for again: the C side makes it
-- once, for the C methods and this path alike.
local caches = { length = setmetatable({}, { __mode = "k" }),
                 hierarchy = setmetatable({}, { __mode = "k" }),
                 frames = setmetatable({}, { __mode = "k" }) }

local function cached(kind, s, p)
  local c = caches[kind][s]
  if c ~= nil and c.blk == p.s and c.edits == p.edits then return c.v end
  local blk, edits = p.s, p.edits
  local ok, ud = pcall(core.ffi_cache, s, kind)
  if not ok or p.s ~= blk or p.edits ~= edits then
    return nil  -- an error, or an edit meanwhile: the C method answers
  end
  c = { ud = ud, v = ffi.cast(DPTR, ud), blk = blk, edits = edits }
  caches[kind][s] = c
  return c.v
end

--- s:at_length(distance) -> t
local function at_length(...)
  local s, d = ...
  local p = object(s)
  if p ~= nil and type(d) == "number" then
    local cum = cached("length", s, p)
    if cum ~= nil and lib.spl_at_length(p.s, cum, d, r, nil) == 0 then
      return r[0]
    end
  end
  return C.at_length(...)
end

-- The query point x of a spline of dimension d into q, or false.
local function query(x, d)
  if type(x) == "number" and d == 1 then
    q[0] = x
    return true
  end
  if type(x) ~= "table" or #x ~= d or d > 16 then return false end  -- # raw
  if d == 3 then  -- unrolled: a loop here would end the caller's trace
    local a, b, c = rawget(x, 1), rawget(x, 2), rawget(x, 3)
    if type(a) ~= "number" or type(b) ~= "number" or type(c) ~= "number" then
      return false
    end
    q[0], q[1], q[2] = a, b, c
    return true
  end
  for j = 1, d do
    local v = rawget(x, j)
    if type(v) ~= "number" then return false end
    q[j - 1] = v
  end
  return true
end

local NEAR_KEYS = { range = true, hint = true, point = true }

-- closest's options o (nil, a hint, or a table: read as Lua reads it,
-- __index and all) into near; then where the point goes (nil: a new
-- table; false: nowhere; a table to fill), or "C" for anything the C
-- method must answer (it also raises the errors).
local function near_opts(o)
  near.range, near.hint = nil, nil
  if o == nil then return nil end
  if type(o) == "number" then
    nh[0] = o
    near.hint = nh
    return nil
  end
  if type(o) ~= "table" then return "C" end
  -- the unknown-key check, over the table's own keys: at most three,
  -- unrolled (a loop here would end the caller's trace)
  local k = next(o)
  if k ~= nil then
    if not NEAR_KEYS[k] then return "C" end
    k = next(o, k)
    if k ~= nil then
      if not NEAR_KEYS[k] then return "C" end
      k = next(o, k)
      if k ~= nil and (not NEAR_KEYS[k] or next(o, k) ~= nil) then
        return "C"
      end
    end
  end
  local range, hint, pt = o.range, o.hint, o.point
  if hint ~= nil then
    if type(hint) ~= "number" then return "C" end
    nh[0] = hint
    near.hint = nh
  end
  if range ~= nil then
    if type(range) ~= "table" or #range ~= 2 then return "C" end
    local a, b = rawget(range, 1), rawget(range, 2)
    if type(a) ~= "number" or type(b) ~= "number" then return "C" end
    nr[0], nr[1] = a, b
    near.range = nr
  end
  if pt == nil or pt == false or type(pt) == "table" then return pt end
  return "C"
end

--- s:closest(point [, opts]) or s:closest(point, hint [, out]) -> t,
-- distance [, point], as the C method; anything unusual (an error above
-- all) goes to it.
local function closest(...)
  local n = select("#", ...)
  local s, x, o, out = ...
  local p = n <= 4 and object(s) or nil
  if p ~= nil then
    local d = tonumber(lib.spl_dim(p.s))
    local into = near_opts(o)
    if out ~= nil then  -- the positional form's destination of the point
      if type(o) == "table" or into == "C" or not (out == false
         or type(out) == "table") then
        into = "C"
      else
        into = out
      end
    end
    local b = into ~= "C" and query(x, d) and cached("hierarchy", s, p)
    if b and lib.spl_closest_opts(p.s, b, q, near, r, r + 1, q + 16,
                                  nil) == 0 then
      if into == false then return r[0], r[1] end
      if into == nil and d == 1 then return r[0], r[1], q[16] end
      local pt = into or {}
      if d == 3 then  -- unrolled, as query
        rawset(pt, 1, q[16])
        rawset(pt, 2, q[17])
        rawset(pt, 3, q[18])
      else
        for j = 1, d do rawset(pt, j, q[15 + j]) end
      end
      return r[0], r[1], pt
    end
  end
  return C.closest(...)
end

local FRAME_KEYS = { up = true, roll = true, closed = true }

-- s:frame's options o (nil or a table, read as Lua reads it) into fopts:
-- up (3 finite numbers, not all zero), roll (a 1-D spline object), closed
-- (a boolean); true if they are all this path takes (a normal, a roll
-- table or function, anything wrong: the C method).
local function frame_opts(o)
  fopts.up, fopts.roll, fopts.closed = nil, nil, 0
  if o == nil then return true end
  if type(o) ~= "table" then return false end
  local k = next(o)  -- the unknown-key check, unrolled (at most three keys)
  if k ~= nil then
    if not FRAME_KEYS[k] then return false end
    k = next(o, k)
    if k ~= nil then
      if not FRAME_KEYS[k] then return false end
      k = next(o, k)
      if k ~= nil and (not FRAME_KEYS[k] or next(o, k) ~= nil) then
        return false
      end
    end
  end
  local u, roll, closed = o.up, o.roll, o.closed
  if u ~= nil then
    if type(u) ~= "table" or #u ~= 3 then return false end
    local a, b, c = rawget(u, 1), rawget(u, 2), rawget(u, 3)
    if type(a) ~= "number" or type(b) ~= "number" or type(c) ~= "number"
        or a - a ~= 0 or b - b ~= 0 or c - c ~= 0  -- not finite
        or math.abs(a) + math.abs(b) + math.abs(c) == 0 then
      return false
    end
    up[0], up[1], up[2] = a, b, c
    fopts.up = up
  end
  if roll ~= nil then
    local rp = object(roll)
    if rp == nil then return false end
    fopts.roll = rp.s
  end
  if closed ~= nil then
    if type(closed) ~= "boolean" then return false end
    fopts.closed = closed and 2 or 1  -- SPL_CLOSE_YES, SPL_CLOSE_NO
  end
  return true
end

-- The vector field k of out: the table there, refilled, or a new one.
local function fill_vec(o, k, v)
  local x = o[k]
  if type(x) ~= "table" then
    x = {}
    o[k] = x
  end
  rawset(x, 1, v[0])
  rawset(x, 2, v[1])
  rawset(x, 3, v[2])
end

--- s:frame(t [, opts [, out]]) -> the frame at t, as the C method; a 3-D
-- curve with up, a roll spline or closed, or none of them; anything else
-- goes to it.
local function frame(...)
  local n = select("#", ...)
  local s, t, o, res = ...
  local p = n <= 4 and object(s) or nil
  if p ~= nil and type(t) == "number" and lib.spl_dim(p.s) == 3
      and (res == nil or type(res) == "table") and frame_opts(o) then
    local cum, tb = nil, nil
    if fopts.up == nil then
      tb = cached("frames", s, p)
      if lib.spl_end_of(p.s, 0) == PERIODIC and fopts.closed ~= 1 then
        cum = cached("length", s, p)  -- closing spreads the twist by length
        if cum == nil then tb = nil end
      end
    end
    if (fopts.up ~= nil or tb ~= nil)
        and lib.spl_frame(p.s, cum, tb, t, fopts, pose, nil) == 0 then
      res = res or {}
      res.t = pose.t
      fill_vec(res, "point", pose.point)
      fill_vec(res, "tangent", pose.tangent)
      fill_vec(res, "normal", pose.normal)
      fill_vec(res, "binormal", pose.binormal)
      return res
    end
  end
  return C.frame(...)
end

-- The FFI and the module's library, or nil where there is no FFI path;
-- an error when the structs differ from C's.
local function open(the_core)
  if type(jit) ~= "table" or not the_core.ffi_layout
      or not the_core.ffi_cache then
    return nil
  end
  local okf, the_ffi = pcall(require, "ffi")
  if not okf then return nil end
  if not pcall(the_ffi.typeof, "spline_ffi_object")
      and not pcall(the_ffi.cdef, CDEF) then
    return nil
  end
  local anchor, layout, loaded = the_core.ffi_layout()
  M.check_layout(layout, M.layout(the_ffi))
  ffi = the_ffi
  local l = core_library(anchor, loaded)
  if l == nil then ffi = nil end
  return l
end

--- Install the FFI methods into methods (the table every spline's methods
-- come from). Returns true if it did.
function M.install(the_core, methods)
  lib = open(the_core)
  if lib == nil then return false end
  M.lib = lib  -- for the keyframe curves' batches (lua/spline/keys_ffi.lua)
  core, C = the_core, the_core.methods
  OBJ = ffi.typeof("spline_ffi_object *")
  ARR = ffi.typeof("spline_ffi_array *")
  DPTR, FPTR = ffi.typeof("double *"), ffi.typeof("float *")
  DVLA, FVLA = ffi.typeof("double[?]"), ffi.typeof("float[?]")
  local probe = core.fit({ 0, 1 })
  MT = getmetatable(probe)
  core.set_scripted(probe)
  SMT = getmetatable(probe)
  AMT = getmetatable(core.array(1))
  out = ffi.new("double[16]")   -- a scalar call's values
  q = ffi.new("double[32]")     -- closest's query, then its answer
  r = ffi.new("double[2]")      -- at_length's t, closest's t and distance
  st = ffi.new("spline_ffi_status")
  near = ffi.new("spline_ffi_near")  -- closest's options
  nr, nh = ffi.new("double[2]"), ffi.new("double[1]")
  fopts, pose = ffi.new("spline_ffi_frame_opts"), ffi.new("spline_ffi_pose")
  up = ffi.new("double[3]")
  PERIODIC = lib.spl_end_of(ffi.cast(OBJ, core.fit({ 0, 1, 0 },
                                                   { ends = "periodic" })).s, 0)
  NO_COORD = ffi.cast("size_t", -1)
  methods.eval, methods.deriv = eval, deriv
  methods.at_length, methods.closest = at_length, closest
  methods.frame = frame
  return true
end

return M
