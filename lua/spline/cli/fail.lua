--- The command's errors, as values its top level tells apart
-- (lua/spline/cli/main.lua): bad input data (exit status 1, messages in
-- the compilers' form FILE:LINE:COLUMN: message), bad usage (exit status
-- 2: an unknown option or value, named). Anything else that is raised is
-- an internal error (exit status 3).
local fail = {}

local Error = {}
Error.__index = Error
Error.__tostring = function(e) return e.message end

local function raise(status, fmt, ...)
  error(setmetatable({ status = status, message = fmt:format(...) }, Error), 0)
end

--- Bad input: exit status 1.
function fail.data(fmt, ...) raise(1, fmt, ...) end

--- Bad usage: exit status 2.
function fail.usage(fmt, ...) raise(2, fmt, ...) end

--- The error value's exit status and message, or nil for an error the
-- command did not raise on purpose.
function fail.classify(e)
  if getmetatable(e) == Error then return e.status, e.message end
  return nil
end

--- The closest of names to word, or nil: the fewest edits (insert,
-- delete, change, or swap two neighbours), at most a third of the word's
-- length (at least 1). For "did you mean" hints.
function fail.closest(word, names)
  local best, bestd = nil, math.max(1, #word // 3) + 1
  for _, name in ipairs(names) do
    local d = {}
    for i = 0, #word do d[i] = { [0] = i } end
    for j = 0, #name do d[0][j] = j end
    for i = 1, #word do
      for j = 1, #name do
        local a, b = word:sub(i, i), name:sub(j, j)
        local v = math.min(d[i - 1][j] + 1, d[i][j - 1] + 1,
                           d[i - 1][j - 1] + (a == b and 0 or 1))
        if i > 1 and j > 1 and a == name:sub(j - 1, j - 1)
            and word:sub(i - 1, i - 1) == b then
          v = math.min(v, d[i - 2][j - 2] + 1)
        end
        d[i][j] = v
      end
    end
    if d[#word][#name] < bestd then best, bestd = name, d[#word][#name] end
  end
  return best
end

--- " (did you mean 'x'?)" or "".
function fail.hint(word, names, prefix)
  local c = fail.closest(word, names)
  return c and (" (did you mean '%s%s'?)"):format(prefix or "", c) or ""
end

return fail
