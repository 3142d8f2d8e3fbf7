--- The small helpers the module's Lua files share.
local util = {}

--- A raw copy of t: the caller's tables are data, read without their
-- metamethods (no __index, __len or __pairs runs).
function util.copy(t)
  local c = {}
  for k, v in next, t do c[k] = v end
  return c
end

--- The raw length of t (5.1 and LuaJIT have no rawlen: there # is raw).
util.rawlen = rawlen or function(t) return #t end

--- table.unpack, or 5.1's unpack.
util.unpack = table.unpack or unpack

return util
