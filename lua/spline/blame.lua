--- Errors that point at the user's line: an error found however deep
-- inside this module (lua/spline/*.lua, or the C functions it calls) is
-- raised at the first function on the stack that is not part of it.
local blame = {}

-- Where this module's files are: every chunk named "<dir>...".
local DIR = debug.getinfo(1, "S").source:match("^(@.*[/\\])[^/\\]*$") or "@"

-- The level, counted from the caller of blame's caller, of the first Lua
-- function outside the module; nil if there is none (a C host).
local function user_level()
  local level = 3
  while true do
    local info = debug.getinfo(level, "S")
    if not info then return nil end
    if info.what ~= "C" and info.source:sub(1, #DIR) ~= DIR then
      return level - 1
    end
    level = level + 1
  end
end

--- Raise msg at the user's line.
function blame.raise(msg)
  local level = user_level()
  error(msg, level or 0)
end

--- Raise "bad argument #n to 'name' (msg)", n who's argument `which`
-- ("points" or "opts"): who = { name =, points =, opts = }.
function blame.fail(who, which, msg, ...)
  local level = user_level()
  error(("bad argument #%d to '%s' (%s)"):format(who[which], who.name,
                                                 msg:format(...)),
        level or 0)
end

--- f(...), protected: its (first) result, or its error raised again at
-- the user's line (for core functions whose messages already read as
-- they should).
function blame.call(f, ...)
  local ok, v = pcall(f, ...)
  if not ok then blame.raise(v) end
  return v
end

return blame
