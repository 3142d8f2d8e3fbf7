-- The command's reader of whitespace columns (lua/spline/cli/data.lua):
-- any run of spaces and tabs separates fields, leading and trailing
-- blanks are ignored; CSV and TSV (a tab between fields that hold
-- blanks) keep their rules; errors are FILE:LINE:COLUMN.
if _VERSION ~= "Lua 5.4" or jit then  -- make test-compat
  describe("whitespace columns", function()
    pending("the command's reader is Lua 5.4 code: its specs run there")
  end)
  return
end

local data = require "spline.cli.data"

local function failure(f, ...)
  local ok, e = pcall(f, ...)
  assert.is_false(ok)
  return tostring(e)
end

describe("whitespace columns", function()
  it("reads tabs on one row and spaces on the next as the same columns", function()
    local r = data.read("tests/data/mixed_blanks.txt")
    assert.equal(3, r.dim)
    assert.same({ { 2.0, 0.0, 0.0 }, { 1.7552, 0.9589, 0.15 },
                  { 1.0806, 1.6829, 0.3 }, { 0.1415, 1.9950, 0.45 } },
                r.points)
    -- the columns where each field starts, leading blanks skipped
    assert.same({ 3, 12, 19 }, r.where[2].cols)
    assert.same({ 1, 10, 17 }, r.where[3].cols)
  end)

  it("ignores leading and trailing blanks and collapses runs", function()
    local r = data.parse("x.txt", " \t1  2\t\n3\t \t4   \n")
    assert.same({ { 1, 2 }, { 3, 4 } }, r.points)
  end)

  it("keeps an error's FILE:LINE:COLUMN", function()
    assert.equal("m.txt:2:5: 'y' is not a number",
                 failure(data.parse, "m.txt", "1\t2\n3 \t y\n"))
    assert.equal("m.txt:3:2: this row has 1 field, the first has 2",
                 failure(data.parse, "m.txt", "1\t2\n3  4\n5\n"))
  end)

  it("keeps TSV when a field between tabs holds blanks", function()
    local r = data.parse("t.tsv", '"x pos"\t"y pos"\n1\t2\n3\t4\n')
    assert.same({ "x pos", "y pos" }, r.names)
    assert.same({ { 1, 2 }, { 3, 4 } }, r.points)
  end)

  it("keeps CSV's rules", function()
    local r = data.parse("c.csv", '"x pos", y\n1, 2\n3 ,4\n')
    assert.same({ "x pos", "y" }, r.names)
    assert.same({ { 1, 2 }, { 3, 4 } }, r.points)
  end)
end)
