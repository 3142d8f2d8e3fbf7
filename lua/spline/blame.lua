--- Errors that point at the user's line: an error found however deep
-- inside this module (lua/spline/*.lua, or the C functions it calls) is
-- raised at the first function on the stack that is not part of it. Every
-- error is an error value (docs/lua.md, "Errors"): a table of fields that
-- the binding's core.error makes one, whose __tostring (in C, the one
-- place the words are made) reads "file:line: bad argument #n to 'name'
-- (message)". Errors that are not error values (a user's own function
-- raised them) pass through unchanged.
local core = require "spline.core"

local blame = {}

-- Where this module's files are: every chunk named "<dir>...".
local DIR = debug.getinfo(1, "S").source:match("^(@.*[/\\])[^/\\]*$") or "@"

-- "file:line: " of the first Lua function on the stack outside the
-- module, as luaL_where and error(msg, level) write it; "" if there is
-- none (a C host).
local function user_where()
  local level = 2
  while true do
    local info = debug.getinfo(level, "Sl")
    if not info then return "" end
    if info.what ~= "C" and info.source:sub(1, #DIR) ~= DIR then
      if info.currentline <= 0 then return "" end
      return ("%s:%d: "):format(info.short_src, info.currentline)
    end
    level = level + 1
  end
end

--- Whether v is an error value of this module.
blame.is_error = core.is_error

--- Raise the error value with the fields of t (code, field, item, index,
-- coordinate, value, subject, message, argument, fname) at the user's
-- line.
function blame.error(t)
  t.code = t.code or "arg"
  t.where = user_where()
  error(core.error(t), 0)
end

--- Raise msg at the user's line: an error value (the binding's, raised
-- where the module called it) placed there, a message made one.
function blame.raise(msg)
  if core.is_error(msg) then
    msg.where = user_where()
    error(msg, 0)
  end
  blame.error { message = msg }
end

--- Raise "bad argument #n to 'name' (msg)", n who's argument `which`
-- ("points" or "opts"): who = { name =, points =, opts = }; at, if
-- given, the error's fields (field, index, subject...).
function blame.fail_at(who, which, at, msg, ...)
  local e = {}
  for k, v in pairs(at or e) do e[k] = v end
  e.argument, e.fname, e.message = who[which], who.name, msg:format(...)
  blame.error(e)
end

--- The same without fields.
function blame.fail(who, which, msg, ...)
  blame.fail_at(who, which, nil, msg, ...)
end

--- A reader of the text spline.load takes, a line at a time: r.rows (every
-- line's words, split once), r.at (the line last read), r.words() (the
-- next line's words; {} past the end) and r.fail(msg, ...) (an error value
-- naming line r.at: "spline.load: line N: msg"). The recipe, keyframe and
-- rotation texts all read through it.
function blame.text_reader(text)
  local r = { rows = {}, at = 0 }
  for line in (text .. "\n"):gmatch("([^\n]*)\n") do
    local w = {}
    for x in line:gmatch("%S+") do w[#w + 1] = x end
    r.rows[#r.rows + 1] = w
  end
  function r.words()
    r.at = r.at + 1
    return r.rows[r.at] or {}
  end
  function r.fail(msg, ...)
    blame.error { field = "text", item = "line", index = r.at,
                  message = ("spline.load: line %d: " .. msg):format(r.at, ...) }
  end
  return r
end

--- f(...), protected: its (first) result, or its error raised again at
-- the user's line (for core functions whose messages already read as
-- they should); an error that is not an error value (a user's __index
-- raised it) goes on as it is.
function blame.call(f, ...)
  local ok, v = pcall(f, ...)
  if not ok then
    if core.is_error(v) then blame.raise(v) end
    error(v, 0)
  end
  return v
end

return blame
