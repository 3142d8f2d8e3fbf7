--- spline.keys under LuaJIT: c:eval, c:deriv and c:slope take FFI arrays
-- (doubles, or floats with a stride), as a spline's batches do
-- (lua/spline/ffi.lua): one call into spl_keys_eval_many on the object's
-- own block and cursor, after a check of the object's layout
-- (core.keys_ffi_layout). Elsewhere nothing is installed.
local blame = require "spline.blame"

local M = {}

--- Wrap methods' eval, deriv and slope (the C methods) under LuaJIT.
function M.install(core, methods)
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
    int part;
    double a, b, t0, dt, lo, hi, tm;
    double guess[7];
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
      if tk ~= "double" then
        fail(arg0, "ts: an FFI array of doubles expected")
      end
      if ok_ == nil then
        fail(arg0 + 1, "out: an FFI array of doubles or floats expected, "
             .. "got %s",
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
  
end

return M
