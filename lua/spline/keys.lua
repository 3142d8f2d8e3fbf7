--- Option tables checked key by key: an unknown key is an error naming it,
-- and the known key it most likely meant ("unknown option 'lamda' (did you
-- mean 'lambda'?)"), so that a typo never silently does nothing.
local blame = require "spline.blame"

local keys = {}

-- The edit distance between two strings (insertions, deletions,
-- substitutions), Levenshtein's.
local function distance(a, b)
  local prev = {}
  for j = 0, #b do prev[j] = j end
  for i = 1, #a do
    local cur = { [0] = i }
    for j = 1, #b do
      local cost = a:sub(i, i) == b:sub(j, j) and 0 or 1
      cur[j] = math.min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost)
    end
    prev = cur
  end
  return prev[#b]
end

--- Raise, as argument `which` of who (blame.fail), if opts has a key that
-- is not in the array allowed.
function keys.check(opts, allowed, who, which)
  local known, unknown = {}, {}
  for _, k in ipairs(allowed) do known[k] = true end
  for k in pairs(opts) do
    if not known[k] then unknown[#unknown + 1] = k end
  end
  if #unknown == 0 then return end
  table.sort(unknown, function(x, y) return tostring(x) < tostring(y) end)
  local k = unknown[1]
  local best, dist
  if type(k) == "string" then
    for _, name in ipairs(allowed) do
      local dd = distance(k:lower(), name)
      if dd <= 2 and dd < #name and (not dist or dd < dist) then
        best, dist = name, dd
      end
    end
  end
  local shown = type(k) == "string" and ("'" .. k .. "'") or tostring(k)
  if best then
    blame.fail(who, which or "opts", "unknown option %s (did you mean "
               .. "'%s'?)", shown, best)
  end
  local names = {}
  for i, name in ipairs(allowed) do names[i] = name end
  table.sort(names)
  blame.fail(who, which or "opts", "unknown option %s (options: %s)", shown,
             table.concat(names, ", "))
end

return keys
