--- The `spline` command's top level (bin/spline calls main): parse the
-- command line, run the command under one handler, turn every error into
-- a message and an exit status (0 done, 1 bad data, 2 bad usage, 3 an
-- internal error: `spline: internal error: ...`; never a Lua stack
-- trace, unless SPLINE_DEBUG is set), and --watch.
local fail = require "spline.cli.fail"
local args = require "spline.cli.args"
local commands = require "spline.cli.commands"
commands.convert = require("spline.cli.convert").run

local main = {}

local POLL = "0.3"  -- seconds between looks at the watched files

-- The message and exit status of an error value.
local function status_of(e, trace)
  local status, msg = fail.classify(e)
  if status then return status, msg end
  msg = tostring(e)
  if msg:find("interrupted!$") then return 130, nil end  -- Ctrl-C
  if os.getenv("SPLINE_DEBUG") and trace then msg = msg .. "\n" .. trace end
  return 3, "internal error: " .. msg
end

-- Run f(...) under the handler: its result and 0, or nil and the status
-- (its message already printed).
local function guarded(f, ...)
  local trace
  local ok, v = xpcall(f, function(e)
    trace = debug.traceback()
    return e
  end, ...)
  if ok then return v, 0 end
  local status, msg = status_of(v, trace)
  if msg then io.stderr:write("spline: ", msg, "\n") end
  return nil, status
end

local function quote(s) return "'" .. s:gsub("'", "'\\''") .. "'" end

-- A file's modification time and size (GNU stat), or its contents where
-- stat gives nothing: what --watch compares.
local function stamp(path)
  local p = io.popen("stat -L -c '%.9Y %s' " .. quote(path) .. " 2>/dev/null")
  local s = p and p:read("a") or ""
  if p then p:close() end
  if s ~= "" then return s end
  local f = io.open(path, "rb")
  if not f then return "(missing)" end
  s = f:read("a")
  f:close()
  return s or "(unreadable)"
end

-- Run the command again whenever a watched file changes, until Ctrl-C.
local function watch(r, files)
  local stamps = {}
  for i, f in ipairs(files) do stamps[i] = stamp(f) end
  io.stderr:write("spline: watching ", table.concat(files, ", "),
                  " (Ctrl-C ends it)\n")
  while true do
    local ok, how = os.execute("sleep " .. POLL)
    if not ok and how == "signal" then return 0 end  -- Ctrl-C in sleep
    local changed = false
    for i, f in ipairs(files) do
      local now = stamp(f)
      if now ~= stamps[i] then changed, stamps[i] = true, now end
    end
    if changed then
      local again = guarded(commands[r.command], r)
      if again then
        files = again
        for i, f in ipairs(files) do stamps[i] = stamp(f) end
      end
    end
  end
end

--- Run the command line argv (an array of strings); returns the exit
-- status.
function main.main(argv)
  local r, status = guarded(args.parse, argv)
  if not r then return status end
  if r.version then
    io.stdout:write(require("spline")._VERSION, "\n")
    return 0
  end
  if r.help then
    local text, st = guarded(args.help, r.help)
    if text then io.stdout:write(text) end
    return st
  end
  local files
  files, status = guarded(commands[r.command], r)
  if not r.watch then return status end
  local _, st = guarded(watch, r, files or { r.operand })
  return st == 130 and 0 or st  -- Ctrl-C is how a watch ends
end

return main
