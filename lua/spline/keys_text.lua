--- The text of a keyframe curve (spline.dump) and reading it back
-- (spline.load, through lua/spline/keys.lua). Reading never runs code:
-- lines are split into words and numbers go through tonumber only;
-- anything unexpected is an error naming the line.
local blame = require "spline.blame"

local M = {}

-- The text format (version 1), %.17g numbers so that every double comes
-- back exactly:
--   spline-keys 1
--   dim 1
--   pre constant
--   post cycle
--   keys 3
--   then one line per key: t, v (d numbers), in_mode, out_mode, in_slope
--   (d numbers), out_slope (d numbers, or d times "-" on a constant
--   side), in_weight, out_weight
local VERSION = 1

local function num(x) return ("%.17g"):format(x) end

local function coords(p, d)
  if type(p) == "number" then return num(p) end
  local t = {}
  for i = 1, d do t[i] = p and num(p[i]) or "-" end
  return table.concat(t, " ")
end

--- The text of a curve (spline.dump).
function M.dump(c)
  local d = c:dim()
  local pre, post = c:extrapolation()
  local out = { "spline-keys " .. VERSION, "dim " .. d, "pre " .. pre,
                "post " .. post }
  local list = c:keys()
  out[#out + 1] = "keys " .. #list
  for _, k in ipairs(list) do
    out[#out + 1] = table.concat({ num(k.t), coords(k.v, d), k.in_mode,
                                   k.out_mode, coords(k.in_slope, d),
                                   coords(k.out_slope or false, d),
                                   num(k.in_weight), num(k.out_weight) }, " ")
  end
  return table.concat(out, "\n") .. "\n"
end

--- true if text is a curve's (spline.load asks).
function M.is_text(text)
  return type(text) == "string" and text:match("^spline%-keys ") ~= nil
end

--- The keys and options in text (for spline.keys), or an error naming the
-- line.
function M.parse(text)
  local R = blame.text_reader(text)
  local fail, words, rows = R.fail, R.words, R.rows
  local function number(s)
    local x = s and s:match("^[-+]?[%d.]") and tonumber(s)
    if s and (s == "inf" or s == "-inf") then x = nil end
    if not x then fail("'%s' is not a number", tostring(s)) end
    return x
  end
  local function keyword(name)
    local w = words()
    if w[1] ~= name or #w ~= 2 then fail("'%s <value>' expected", name) end
    return w[2]
  end
  if tonumber(keyword("spline-keys")) ~= VERSION then
    fail("not version %d", VERSION)
  end
  local d = tonumber(keyword("dim"))
  if not d or d < 1 or d % 1 ~= 0 then fail("bad dimension") end
  local opts = { pre = keyword("pre"), post = keyword("post") }
  local n = tonumber(keyword("keys"))
  if not n or n < 0 or n % 1 ~= 0 or n > #rows then fail("bad count") end
  local list = {}
  local function point(w, from)
    if w[from] == "-" then return nil end
    if d == 1 then return number(w[from]) end
    local p = {}
    for j = 1, d do p[j] = number(w[from + j - 1]) end
    return p
  end
  for i = 1, n do
    local w = words()
    if #w ~= 5 + 3 * d then fail("expected %d words, got %d", 5 + 3 * d, #w) end
    list[i] = { t = number(w[1]), v = point(w, 2), in_mode = w[d + 2],
                out_mode = w[d + 3], in_slope = point(w, d + 4),
                out_slope = point(w, 2 * d + 4),
                in_weight = number(w[3 * d + 4]),
                out_weight = number(w[3 * d + 5]) }
  end
  for i = R.at + 1, #rows do
    if rows[i][1] then R.at = i fail("unexpected text") end
  end
  return list, opts
end

return M
