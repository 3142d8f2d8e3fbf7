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
-- installed. See docs/lua.md, "LuaJIT".
local blame = require "spline.blame"

local M = {}

-- "bad argument #arg to 'name' (msg)" at the user's line.
local function fail(who, arg, msg, ...)
  blame.raise(("bad argument #%d to '%s' (%s)"):format(arg, who.name,
                                                       msg:format(...)))
end

-- What this file reads of the module, under names of its own. The object
-- is src/lua/lua_binding.h's lspline; an array is lspl_array's header.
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
int spl_eval (const void *s, double t, int order, double *out, size_t *cur,
              void *st);
int spl_eval_many_cur (const void *s, const double *ts, size_t m, int order,
                       double *out, size_t *cur, spline_ffi_status *st);
int spl_eval_many_float (const void *s, const double *ts, size_t m,
                         int order, float *out, size_t stride, size_t *cur,
                         spline_ffi_status *st);
size_t spl_dim (const void *s);
size_t spl_count (const void *s);
int spl_length_table (const void *s, double *cum, void *st);
int spl_at_length (const void *s, const double *cum, double L, double *t,
                   void *st);
size_t spl_bvh_size (size_t n, size_t d);
int spl_bvh_build (const void *s, double *bvh, void *st);
int spl_closest_opts (const void *s, const double *bvh, const double *q,
                      const void *o, double *t, double *dist, double *point,
                      void *st);
]]

-- The module's C functions: from its own shared object (LuaJIT opens C
-- modules RTLD_LOCAL, so ffi.C does not see them) -- the file the module
-- says it was loaded from, or the one package.cpath finds -- or from the
-- executable that links it in. Only the very module that made the objects
-- will do: its spl_eval must be the one core.ffi_layout names.
local function core_library(ffi, core)
  local anchor, _, loaded = core.ffi_layout()
  local function same(lib)
    local ok, yes = pcall(function()
      return ffi.cast("void *", lib.spl_eval) == ffi.cast("void *", anchor)
    end)
    return ok and yes and lib or nil
  end
  local function from(path)
    if type(path) ~= "string" then return nil end
    local ok, lib = pcall(ffi.load, path)
    return ok and same(lib) or nil
  end
  return from(loaded)
         or from(package.searchpath
                 and package.searchpath("spline.core", package.cpath))
         or same(ffi.C)
end

--- Install the FFI methods into methods (the table every spline's methods
-- come from). Returns true if it did.
function M.install(core, methods)
  if type(jit) ~= "table" or not core.ffi_layout then return false end
  local okf, ffi = pcall(require, "ffi")
  if not okf then return false end
  if not pcall(ffi.typeof, "spline_ffi_object")
      and not pcall(ffi.cdef, CDEF) then
    return false
  end
  local _, layout = core.ffi_layout()
  if layout ~= ("size=%d s=%d cur=%d edits=%d"):format(
      ffi.sizeof("spline_ffi_object"), ffi.offsetof("spline_ffi_object", "s"),
      ffi.offsetof("spline_ffi_object", "cur"),
      ffi.offsetof("spline_ffi_object", "edits")) then
    return false
  end
  local lib = core_library(ffi, core)
  if not lib then return false end
  M.lib = lib  -- for the keyframe curves' batches (lua/spline/keys.lua)

  local cast, istype, new = ffi.cast, ffi.istype, ffi.new
  local OBJ = ffi.typeof("spline_ffi_object *")
  local ARR = ffi.typeof("spline_ffi_array *")
  local DPTR, FPTR = ffi.typeof("double *"), ffi.typeof("float *")
  local DVLA, FVLA = ffi.typeof("double[?]"), ffi.typeof("float[?]")
  local C = core.methods  -- the C methods: every other case goes there
  local c_eval, c_deriv = C.eval, C.deriv
  local c_at_length, c_closest = C.at_length, C.closest
  local MT = getmetatable(core.fit({ 0, 1 }))
  local probe = core.fit({ 0, 1 })
  core.set_scripted(probe)
  local SMT = getmetatable(probe)
  local AMT = getmetatable(core.array(1))
  local out = new("double[16]")   -- a scalar call's values
  local q = new("double[32]")     -- closest's query, then its answer
  local r = new("double[2]")      -- at_length's t, closest's t and distance
  local st = new("spline_ffi_status")

  -- The object's fields, or nil for anything that is not a spline object.
  local function object(s)
    if type(s) == "userdata" then
      local mt = getmetatable(s)
      if mt == MT or mt == SMT then return cast(OBJ, s) end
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

  -- A spline.array's header and doubles, or nil.
  local function array(a)
    if type(a) == "userdata" and getmetatable(a) == AMT then
      local h = cast(ARR, a)
      return h, cast(DPTR, h + 1)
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
    if istype(DPTR, x) then return "double", nil end
    if istype(FPTR, x) then return "float", nil end
    if istype(DVLA, x) then return "double", ffi.sizeof(x) / 8 end
    if istype(FVLA, x) then return "float", ffi.sizeof(x) / 4 end
    local kind = tostring(ffi.typeof(x)):match("^ctype<(%a+) ?%[%d+%]>$")
    if kind == "double" or kind == "float" then
      return kind, ffi.sizeof(x) / ffi.sizeof(kind)
    end
    return nil
  end

  local function count_arg(v, who, arg, what)
    if type(v) ~= "number" or v < 0 or v % 1 ~= 0 then
      fail(who, arg, "%s: a count (an integer >= 0) expected, got %s",
                 what, v == nil and "nil" or type(v) == "number"
                                     and tostring(v) or type(v))
    end
    return v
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
      fail(who, arg0 + 1, "out: an FFI array of doubles or floats "
                 .. "expected, got %s", type(o))
    end
    if m == nil then
      if tn == nil then
        fail(who, arg0 + 2, "m: the number of parameters is needed "
                   .. "when ts is a pointer")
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
      fail(who, arg0 + 3, "stride: doubles are written %d to a point; "
                 .. "a stride is for floats", d)
    end
    if stride < d then
      fail(who, arg0 + 3, "stride %d is less than the dimension %d",
                 stride, d)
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
    if rc ~= 0 then
      fail(who, arg0, "ts[%d]: %s", tonumber(st.index) + 1,
                 ffi.string(st.message))
    end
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
        if d == 3 then return out[0], out[1], out[2]
        elseif d == 2 then return out[0], out[1]
        elseif d == 1 then return out[0]
        elseif d == 4 then return out[0], out[1], out[2], out[3] end
      elseif type(t) == "cdata" then
        return into_cdata(p, t, o, m, stride, 0, EVAL, 1)
      else
        local res = into_array(p, t, o, 0)
        if res ~= nil then return res end
      end
    end
    return c_eval(...)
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
        if d == 3 then return out[0], out[1], out[2]
        elseif d == 2 then return out[0], out[1]
        elseif d == 1 then return out[0]
        elseif d == 4 then return out[0], out[1], out[2], out[3] end
      elseif type(t) == "cdata" then
        return into_cdata(p, t, o, m, stride, order, DERIV, 1)
      else
        local res = into_array(p, t, o, order)
        if res ~= nil then return res end
      end
    end
    return c_deriv(...)
  end

  -- Caches of the FFI path's own, per object: the length table and the
  -- hierarchy, tagged with the block and the object's edit count they were
  -- made for (read before the block, so a tag is never newer than its
  -- data). A stale one is made again.
  local lengths = setmetatable({}, { __mode = "k" })
  local hierarchies = setmetatable({}, { __mode = "k" })

  local function cache(caches, s, p, size_of, fill)
    local c = caches[s]
    if c ~= nil and c.blk == p.s and c.edits == p.edits then return c.v end
    local edits = p.edits
    local blk = p.s  -- read once: the allocations below may run Lua code
    local n = size_of(blk)
    c = { v = new("double[?]", n), edits = edits, blk = blk }
    if size_of(blk) ~= n or fill(blk, c.v, nil) ~= 0 then return nil end
    caches[s] = c
    return c.v
  end

  local function cum_size(blk) return tonumber(lib.spl_count(blk)) end
  local function bvh_size(blk)
    return tonumber(lib.spl_bvh_size(lib.spl_count(blk), lib.spl_dim(blk)))
  end

  --- s:at_length(distance) -> t
  local function at_length(...)
    local s, d = ...
    local p = object(s)
    if p ~= nil and type(d) == "number" then
      local cum = cache(lengths, s, p, cum_size, lib.spl_length_table)
      if cum ~= nil and lib.spl_at_length(p.s, cum, d, r, nil) == 0 then
        return r[0]
      end
    end
    return c_at_length(...)
  end

  --- s:closest(point) -> t, distance, point. With options (range, hint)
  --- or anything unusual, the C method answers.
  local function closest(...)
    local s, x = ...
    local p = select("#", ...) == 2 and object(s) or nil
    if p ~= nil then
      local d = tonumber(lib.spl_dim(p.s))
      local given = false
      if type(x) == "number" and d == 1 then
        q[0], given = x, true
      elseif type(x) == "table" and #x == d and d <= 16 then  -- (# is raw)
        given = true
        for j = 1, d do
          local v = rawget(x, j)
          if type(v) ~= "number" then given = false break end
          q[j - 1] = v
        end
      end
      if given then
        local b = cache(hierarchies, s, p, bvh_size, lib.spl_bvh_build)
        if b ~= nil and lib.spl_closest_opts(p.s, b, q, nil, r, r + 1,
                                             q + 16, nil) == 0 then
          if d == 1 then return r[0], r[1], q[16] end
          local pt = {}
          for j = 1, d do pt[j] = q[15 + j] end
          return r[0], r[1], pt
        end
      end
    end
    return c_closest(...)
  end

  methods.eval, methods.deriv = eval, deriv
  methods.at_length, methods.closest = at_length, closest
  return true
end

return M
