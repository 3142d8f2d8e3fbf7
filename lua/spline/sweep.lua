--- s:sweep's Lua half (the C method is src/lua/lua_sweep.c): under
-- LuaJIT, opts.output = "float" gives FFI arrays, float[?] of the
-- interleaved vertices and uint32_t[?] of the 0-based indices, in place of
-- the strings Lua 5.x gets, so that a game indexes them and hands their
-- memory on (they own it, as a string's pointer would not).
local blame = require "spline.blame"

local sweep = {}

--- The method: csweep itself, or under LuaJIT csweep with FFI arrays for
-- float output.
function sweep.method(csweep)
  local has_ffi, ffi = pcall(require, "ffi")
  if not (has_ffi and jit) then return csweep end
  local floats, indices = ffi.typeof("float[?]"), ffi.typeof("uint32_t[?]")
  return function(s, profile, tol, opts)
    if type(opts) ~= "table" or rawget(opts, "output") ~= "float" then
      return csweep(s, profile, tol, opts)  -- a tail call: the C method's
    end
    local ok, v, i, n = pcall(csweep, s, profile, tol, opts)
    if not ok then blame.raise(v) end
    local fv, fi = floats(#v / 4), indices(#i / 4)
    ffi.copy(fv, v, #v)
    ffi.copy(fi, i, #i)
    return fv, fi, n
  end
end

return sweep
