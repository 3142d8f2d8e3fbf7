-- Every Lua example in the README and docs/lua.md runs, so none can rot.
local spline = require "spline"

local function lua_blocks(path)
  local f = assert(io.open(path))
  local text = f:read("*a")
  f:close()
  local blocks = {}
  for body in text:gmatch("```lua\n(.-)```") do blocks[#blocks + 1] = body end
  return blocks
end

for _, path in ipairs { "README.md", "docs/lua.md" } do
  describe(path, function()
    local blocks = lua_blocks(path)

    it("has examples", function() assert.is_true(#blocks > 0) end)

    for i, code in ipairs(blocks) do
      it("example " .. i .. " runs", function()
        local env = setmetatable({ spline = spline, print = function() end },
                                 { __index = _G })
        local chunk
        if setfenv then  -- Lua 5.1 and LuaJIT
          chunk = assert(loadstring(code, path .. " example " .. i))
          setfenv(chunk, env)
        else
          chunk = assert(load(code, path .. " example " .. i, "t", env))
        end
        chunk()
      end)
    end
  end)
end

-- The repository stands alone: no file points at a document outside it,
-- and every relative link in the Markdown files leads to a file that is
-- there.
describe("the repository's documents", function()
  local function files()
    local list, p = {}, io.popen("git ls-files 2>/dev/null")
    for line in p:lines() do list[#list + 1] = line end
    p:close()
    return list
  end

  local function read(path)
    local f = io.open(path, "rb")
    if not f then return nil end
    local text = f:read("*a")
    f:close()
    return text
  end

  it("refer to nothing outside the repository", function()
    local list = files()
    assert.is_true(#list > 50)
    -- (spelt in pieces, so that this file does not match itself)
    local outside = { "%.%./" .. "shared", "MATH" .. "%.md" }
    for _, path in ipairs(list) do
      local text = read(path)
      if text and not path:match("%.png$") then
        for _, pat in ipairs(outside) do
          assert(not text:find(pat),
                 ("%s refers to %s, outside the repository"):format(path, pat))
        end
      end
    end
  end)

  it("link only to files that exist", function()
    for _, path in ipairs(files()) do
      if path:match("%.md$") then
        local dir = path:match("^(.*/)") or ""
        for target in read(path):gmatch("%]%(([^)#%s]+)[^)]*%)") do
          if not target:match("^%a+:") then  -- not http:, mailto:
            assert(read(dir .. target) or io.open(dir .. target .. "/."),
                   ("%s links to %s, which is not there"):format(path, target))
          end
        end
      end
    end
  end)
end)

-- The tree as the docs draw it: every object src/LAYERS names has its row
-- in the README's layout table and its place in docs/c.md's diagram.
describe("the layout the docs show", function()
  local function read(path)
    local f = assert(io.open(path))
    local text = f:read("*a")
    f:close()
    return text
  end
  local readme, cdoc = read("README.md"), read("docs/c.md")
  local objects = {}
  for line in read("src/LAYERS"):gmatch("[^\n]+") do
    local list = line:match("^%d+ [^:]*:(.*)$")
    for name in (list or ""):gmatch("%S+") do objects[#objects + 1] = name end
  end

  it("reads the layers", function() assert.is_true(#objects > 40) end)

  for _, name in ipairs(objects) do
    it(name .. " is in the README's table and in docs/c.md", function()
      local dir = name:match("^spl_") and "core" or "lua"
      assert(readme:find("`src/" .. dir .. "/" .. name .. ".c`", 1, true)
             or readme:find("`" .. name .. ".c`", 1, true),
             name .. ": no row in the README's layout table")
      assert(cdoc:find("%f[%w_]" .. name .. "%f[^%w_]"),
             name .. ": not in docs/c.md's layer diagram")
    end)
  end
end)
