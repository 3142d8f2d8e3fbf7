-- Shared helpers for the specs.
local support = {}

-- Call fn, expect it to raise an error whose text contains `part`
-- (plain text, not a pattern). Returns the error value.
function support.fails_with(part, fn, ...)
  local ok, err = pcall(fn, ...)
  if ok then
    error(("expected an error containing %q, got success"):format(part), 2)
  end
  if not tostring(err):find(part, 1, true) then
    error(("error %q does not contain %q"):format(tostring(err), part), 2)
  end
  return err
end

-- |a - b| <= tol * (1 + |b|) for numbers or arrays of numbers.
function support.near(a, b, tol)
  tol = tol or 1e-12
  if type(b) == "table" then
    assert(type(a) == "table" and #a == #b,
           ("expected %d values, got %s"):format(#b, tostring(a)))
    for i = 1, #b do support.near(a[i], b[i], tol) end
    return
  end
  if not (math.abs(a - b) <= tol * (1 + math.abs(b))) then
    error(("%.17g is not within %g of %.17g"):format(a, tol, b), 2)
  end
end

-- m + 1 points round an ellipse (radii rx, ry), the last equal to the
-- first, counter-clockwise; with z given, 3-D points in the plane z.
function support.ellipse(m, rx, ry, z)
  local pts = {}
  for i = 0, m do
    local a = 2 * math.pi * i / m
    pts[#pts + 1] = z and { rx * math.cos(a), ry * math.sin(a), z }
                      or { rx * math.cos(a), ry * math.sin(a) }
  end
  return pts
end

-- A file's bytes.
function support.read(path)
  local f = assert(io.open(path, "rb"))
  local s = f:read("a")
  f:close()
  return s
end

-- Pack multiple returns (the coordinates of a point) into an array.
function support.pack(...) return { ... } end

return support
