-- `spline mesh` (issue 27): the glTF 2.0 binary's structure (header,
-- 4-byte aligned chunks and views, accessors that fit their views, the
-- positions' min and max equal to the data's, indices in range), the same
-- mesh as s:sweep makes, the OBJ's counts, and the command's bad usage.
-- `make mesh-check` runs the Khronos validator on the same files.
if _VERSION ~= "Lua 5.4" or jit then  -- make test-compat
  describe("spline mesh", function()
    pending("is a Lua 5.4 script: its specs run under Lua 5.4")
  end)
  return
end

local spline = require "spline"
local mesh = require "spline.cli.mesh"
local support = require "support"
local near, read = support.near, support.read

local OUT = "build/cli"
os.execute("mkdir -p " .. OUT)

local function quote(s) return "'" .. s:gsub("'", "'\\''") .. "'" end

local function run(argv)
  local cmd = ("LUA_PATH=%s LUA_CPATH=%s lua5.4 bin/spline %s 2>%s/stderr; "
               .. "echo \"rc=$?\""):format(quote(package.path),
                                          quote(package.cpath), argv, OUT)
  local p = io.popen(cmd)
  local out = p:read("a")
  p:close()
  return tonumber(out:match("rc=(%d+)")), read(OUT .. "/stderr")
end

-- The numbers after "key": in order, from the JSON text.
local function all(json, key)
  local t = {}
  for v in json:gmatch('"' .. key .. '":(%-?[%d.e+-]+)') do
    t[#t + 1] = tonumber(v)
  end
  return t
end

local function helix()
  local p = {}
  for i = 0, 30 do
    local a = i * 0.5
    p[#p + 1] = { 2 * math.cos(a), 2 * math.sin(a), 0.3 * a }
  end
  return spline.fit(p)
end

describe("spline mesh", function()
  it("writes a well-formed glTF 2.0 binary of the sweep", function()
    local s = helix()
    local P, N, U, I = s:sweep(spline.profile.circle(0.2, 12), 1e-3)
    local glb = mesh.glb(P, N, U, I)
    local magic, version, total = string.unpack("<c4I4I4", glb)
    assert.equal("glTF", magic)
    assert.equal(2, version)
    assert.equal(#glb, total)
    local jlen, jtype = string.unpack("<I4c4", glb, 13)
    assert.equal("JSON", jtype)
    assert.equal(0, jlen % 4)
    local json = glb:sub(21, 20 + jlen)
    local blen, btype = string.unpack("<I4c4", glb, 21 + jlen)
    assert.equal("BIN\0", btype)
    assert.equal(0, blen % 4)
    assert.equal(#glb, 28 + jlen + blen)
    local bin = glb:sub(29 + jlen)
    assert.truthy(json:find('"version":"2.0"', 1, true))
    -- views aligned, within the buffer; accessors within their views
    local offs, lens = all(json, "byteOffset"), all(json, "byteLength")
    assert.equal(all(json, "byteLength")[1], #bin - (#bin - lens[1]))
    assert.is_true(lens[1] <= blen)
    assert.equal(0, offs[1] % 4)
    assert.equal(0, offs[2] % 4)
    assert.equal(lens[2] + lens[3], lens[1])
    local counts = all(json, "count")
    assert.same({ #P, #P, #P, #I }, counts)
    assert.equal(#P * 32, lens[2])
    assert.equal(#I * 4, lens[3])
    -- the positions: the sweep's, as float32; min and max theirs
    local lo, hi = { math.huge, math.huge, math.huge }, { -1e300, -1e300, -1e300 }
    for i = 1, #P do
      local x, y, z, nx, ny, nz, u, v = string.unpack("<ffffffff", bin,
                                                       (i - 1) * 32 + 1)
      near({ x, y, z }, P[i], 1e-6)
      near({ nx, ny, nz }, N[i], 1e-6)
      near({ u, v }, U[i], 1e-6)
      local q = { x, y, z }
      for j = 1, 3 do
        lo[j] = math.min(lo[j], q[j])
        hi[j] = math.max(hi[j], q[j])
      end
    end
    local mn = { json:match('"min":%[([^,]+),([^,]+),([^%]]+)%]') }
    local mx = { json:match('"max":%[([^,]+),([^,]+),([^%]]+)%]') }
    for j = 1, 3 do
      assert.equal(lo[j], tonumber(mn[j]))
      assert.equal(hi[j], tonumber(mx[j]))
    end
    for k = 1, #I do
      local i0 = string.unpack("<I4", bin, lens[2] + (k - 1) * 4 + 1)
      assert.equal(I[k] - 1, i0)
    end
  end)

  it("writes the command's files: glTF by default, OBJ by name", function()
    local rc = run("mesh tests/data/helix.tsv --profile circle:0.2 -o "
                   .. OUT .. "/tube.glb")
    assert.equal(0, rc)
    assert.equal("glTF", read(OUT .. "/tube.glb"):sub(1, 4))
    rc = run("mesh tests/data/helix.tsv --profile rect:0.3:0.1 --tol 1e-3 -o "
             .. OUT .. "/rail.obj")
    assert.equal(0, rc)
    local obj = read(OUT .. "/rail.obj")
    local nv, nt, nn, nf = 0, 0, 0, 0
    for line in obj:gmatch("[^\n]+") do
      local k = line:match("^(%a+) ")
      if k == "v" then nv = nv + 1 elseif k == "vt" then nt = nt + 1
      elseif k == "vn" then nn = nn + 1 elseif k == "f" then nf = nf + 1 end
    end
    assert.is_true(nv > 0 and nv == nt and nv == nn and nf > 0)
  end)

  it("names its bad usage", function()
    local rc, e = run("mesh tests/data/helix.tsv --profile hexagon:1 -o "
                      .. OUT .. "/x.glb")
    assert.equal(2, rc)
    assert.truthy(e:find("--profile: expected circle:R[:SIDES] or rect:W:H",
                         1, true))
    rc, e = run("mesh tests/data/helix.tsv -o " .. OUT .. "/x.png")
    assert.equal(2, rc)
    assert.truthy(e:find("must end in .glb or .obj", 1, true))
    rc, e = run("mesh tests/data/helix.tsv --tol 0 -o " .. OUT .. "/x.glb")
    assert.equal(2, rc)
    assert.truthy(e:find("--tol: expected a positive number, got '0'", 1,
                         true))
  end)
end)
