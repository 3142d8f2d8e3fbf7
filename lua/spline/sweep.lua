--- Vertex buffers from s:sweep (the C method, src/lua/lua_sweep.c):
-- opts.output = "float" gives two strings, the interleaved float32
-- vertices and the 0-based uint32 indices. Under LuaJIT,
-- spline.sweep_arrays(vertices, indices) copies them into FFI arrays,
-- float[?] and uint32_t[?], that a game indexes and whose memory it hands
-- on (they own it, as a pointer into a string would not).
local blame = require "spline.blame"

local sweep = {}

local has_ffi, ffi = pcall(require, "ffi")
if not jit then has_ffi = false end

--- The FFI arrays of s:sweep's float output: vertices (float[?]) and
-- indices (uint32_t[?]).
function sweep.arrays(vertices, indices)
  if not has_ffi then
    blame.raise("sweep_arrays: FFI arrays need LuaJIT (under Lua 5.x the "
                .. "strings are the buffers)")
  end
  if type(vertices) ~= "string" or type(indices) ~= "string"
     or #vertices % 4 ~= 0 or #indices % 4 ~= 0 then
    blame.raise("sweep_arrays: the two strings of s:sweep(profile, tol, "
                .. "{output = \"float\"}) expected")
  end
  local fv = ffi.new("float[?]", #vertices / 4)
  local fi = ffi.new("uint32_t[?]", #indices / 4)
  ffi.copy(fv, vertices, #vertices)
  ffi.copy(fi, indices, #indices)
  return fv, fi
end

return sweep
