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
