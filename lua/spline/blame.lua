--- Errors that point at the user's line: every public function of the Lua
-- layer registers itself as an entry point, and an error found however
-- deep inside the layer is raised at the line that called the nearest
-- entry point on the stack.
local blame = {}

local entries = setmetatable({}, { __mode = "k" })

--- Register f as an entry point; returns f.
function blame.entry(f)
  entries[f] = true
  return f
end

--- Raise msg at the caller of the nearest entry point (plain error if the
-- layer was called some other way). extra counts the levels between the
-- caller of raise and the code that decided to raise.
function blame.raise(msg, extra)
  local level = 2 + (extra or 0)
  while true do
    local info = debug.getinfo(level, "f")
    if not info then level = 1 break end
    if entries[info.func] then level = level + 1 break end
    level = level + 1
  end
  error(msg, level)
end

--- Raise "bad argument #n to 'name' (msg)", n who's argument `which`
-- ("points" or "opts"): who = { name =, points =, opts = }.
function blame.fail(who, which, msg, ...)
  blame.raise(("bad argument #%d to '%s' (%s)"):format(who[which], who.name,
                                                     msg:format(...)), 1)
end

return blame
