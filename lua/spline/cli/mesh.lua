--- spline mesh DATA --profile circle:0.2 [--tol TOL] -o OUT.glb|OUT.obj:
-- the fitted curve swept into a mesh (s:sweep) and written as glTF 2.0
-- binary (one interleaved vertex buffer of position, normal and texture
-- coordinates, 32-bit indices, the positions' min and max, every chunk
-- and view 4-byte aligned) or Wavefront OBJ. A 2-D curve's strip lies in
-- z = 0.
local spline = require "spline"
local fail = require "spline.cli.fail"
local data = require "spline.cli.data"
local fitopts = require "spline.cli.fitopts"
local report = require "spline.cli.report"

local mesh = {}

local ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
local FLOAT, UNSIGNED_INT = 5126, 5125
local STRIDE = 32  -- bytes: position 3, normal 3, uv 2 floats

-- x as the float32 it is stored as.
local function f32(x) return (string.unpack("<f", string.pack("<f", x))) end

local function xyz(p) return p[1], p[2], p[3] or 0 end

-- The vertex buffer, the index buffer and the positions' min and max (of
-- the float32 values, as the validator compares them).
local function buffers(P, N, U, I)
  local parts, lo, hi = {}, { math.huge, math.huge, math.huge },
                        { -math.huge, -math.huge, -math.huge }
  for i = 1, #P do
    local x, y, z = xyz(P[i])
    local p = { f32(x), f32(y), f32(z) }
    for j = 1, 3 do
      if p[j] < lo[j] then lo[j] = p[j] end
      if p[j] > hi[j] then hi[j] = p[j] end
    end
    parts[i] = string.pack("<ffffffff", p[1], p[2], p[3], N[i][1], N[i][2],
                           N[i][3], U[i][1], U[i][2])
  end
  local idx = {}
  for k = 1, #I do idx[k] = string.pack("<I4", I[k] - 1) end
  return table.concat(parts), table.concat(idx), lo, hi
end

local function num(x) return ("%.9g"):format(x) end
local function exact(x) return ("%.17g"):format(x) end  -- a float32 exactly

local function pad(s, byte)
  local n = (4 - #s % 4) % 4
  return s .. byte:rep(n)
end

--- The glTF 2.0 binary (GLB) of the mesh.
function mesh.glb(P, N, U, I)
  local vb, ib, lo, hi = buffers(P, N, U, I)
  local json = table.concat {
    '{"asset":{"version":"2.0","generator":"spline mesh"},',
    '"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],',
    '"meshes":[{"primitives":[{"attributes":',
    '{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2},"indices":3,"mode":4}]}],',
    ('"buffers":[{"byteLength":%d}],'):format(#vb + #ib),
    ('"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":%d,'
     .. '"byteStride":%d,"target":%d},'):format(#vb, STRIDE, ARRAY_BUFFER),
    ('{"buffer":0,"byteOffset":%d,"byteLength":%d,"target":%d}],')
      :format(#vb, #ib, ELEMENT_ARRAY_BUFFER),
    ('"accessors":[{"bufferView":0,"byteOffset":0,"componentType":%d,'
     .. '"count":%d,"type":"VEC3","min":[%s,%s,%s],"max":[%s,%s,%s]},')
      :format(FLOAT, #P, exact(lo[1]), exact(lo[2]), exact(lo[3]),
              exact(hi[1]), exact(hi[2]), exact(hi[3])),
    ('{"bufferView":0,"byteOffset":12,"componentType":%d,"count":%d,'
     .. '"type":"VEC3"},'):format(FLOAT, #P),
    ('{"bufferView":0,"byteOffset":24,"componentType":%d,"count":%d,'
     .. '"type":"VEC2"},'):format(FLOAT, #P),
    ('{"bufferView":1,"byteOffset":0,"componentType":%d,"count":%d,'
     .. '"type":"SCALAR"}]}'):format(UNSIGNED_INT, #I),
  }
  json = pad(json, " ")
  local bin = pad(vb .. ib, "\0")
  local total = 12 + 8 + #json + 8 + #bin
  return table.concat {
    string.pack("<c4I4I4", "glTF", 2, total),
    string.pack("<I4c4", #json, "JSON"), json,
    string.pack("<I4c4", #bin, "BIN\0"), bin,
  }
end

--- The Wavefront OBJ text of the mesh (1-based v/vt/vn per corner).
function mesh.obj(P, N, U, I)
  local out = { "# spline mesh\n" }
  local function line(...)
    out[#out + 1] = table.concat({ ... }, " ") .. "\n"
  end
  for i = 1, #P do
    local x, y, z = xyz(P[i])
    line("v", num(x), num(y), num(z))
  end
  for i = 1, #U do line("vt", num(U[i][1]), num(U[i][2])) end
  for i = 1, #N do line("vn", num(N[i][1]), num(N[i][2]), num(N[i][3])) end
  for k = 1, #I, 3 do
    local a, b, c = I[k], I[k + 1], I[k + 2]
    line("f", ("%d/%d/%d"):format(a, a, a), ("%d/%d/%d"):format(b, b, b),
         ("%d/%d/%d"):format(c, c, c))
  end
  return table.concat(out)
end

--- The profile a --profile value names: circle:R[:SIDES] or rect:W:H.
function mesh.profile(text)
  local kind, rest = text:match("^(%a+):(.*)$")
  local nums = {}
  for field in (rest or ""):gmatch("[^:]+") do
    nums[#nums + 1] = tonumber(field)
  end
  local ok, p
  if kind == "circle" and (#nums == 1 or #nums == 2) then
    ok, p = pcall(spline.profile.circle, nums[1], nums[2])
  elseif kind == "rect" and #nums == 2 then
    ok, p = pcall(spline.profile.rect, nums[1], nums[2])
  end
  if not ok then
    fail.usage("--profile: expected circle:R[:SIDES] or rect:W:H with "
               .. "positive numbers (SIDES a whole number >= 3), got '%s'",
               text)
  end
  return p
end

-- The data's size: the diagonal of its points' box.
local function size_of(points)
  local lo, hi = {}, {}
  for _, p in ipairs(points) do
    for j = 1, #p do
      lo[j] = math.min(lo[j] or p[j], p[j])
      hi[j] = math.max(hi[j] or p[j], p[j])
    end
  end
  local s = 0
  for j = 1, #lo do s = s + (hi[j] - lo[j]) ^ 2 end
  return math.sqrt(s)
end

--- The command: returns the files it read, for --watch.
function mesh.run(r)
  local d = data.read(r.operand, { cols = r.cols, knots_col = r.knots_col })
  if d.dim ~= 2 and d.dim ~= 3 then
    fail.data("%s: %d columns of points; a mesh needs 2 or 3 (choose them "
              .. "with --cols)", d.name, d.dim)
  end
  local opts = fitopts.build(r.fit, d.dim)
  if d.knots and opts.knots == nil and opts.param == nil then
    opts.knots = d.knots
  end
  local ok, s = pcall(spline.fit, d.points, opts)
  if not ok then fail.data("%s: %s", d.name, tostring(s)) end
  local profile = mesh.profile(r.profile or "circle:0.1")
  local tol = r.tol or 1e-3 * size_of(d.points)
  local okm, P, N, U, I = pcall(s.sweep, s, profile, tol)
  if not okm then fail.data("%s: %s", d.name, tostring(P)) end
  local out = r.output or (r.operand == "-" and "stdin" or r.operand)
                           :gsub("%.[^./]*$", "") .. ".glb"
  report.write(out, out:match("%.obj$") and mesh.obj(P, N, U, I)
                    or mesh.glb(P, N, U, I))
  return { r.operand }
end

return mesh
