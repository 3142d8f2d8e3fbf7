// Two PNGs (8-bit RGBA or RGB, not interlaced, as rsvg-convert writes
// them) compared pixel by pixel: prints "covered_a covered_b differing",
// a pixel covered where its alpha (or for RGB its darkness) exceeds 127
// and differing where the two differ by more than 64 of 255.
// Usage: node tests/png_diff.js A.png B.png
const fs = require("fs");
const zlib = require("zlib");

function decode(path) {
  const buf = fs.readFileSync(path);
  let pos = 8, width = 0, height = 0, type = 0;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos);
    const kind = buf.toString("ascii", pos + 4, pos + 8);
    const body = buf.subarray(pos + 8, pos + 8 + len);
    if (kind === "IHDR") {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      if (body[8] !== 8 || body[12] !== 0) throw new Error(path + ": not 8-bit, non-interlaced");
      type = body[9];
    } else if (kind === "IDAT") idat.push(body);
    pos += 12 + len;
  }
  const bpp = type === 6 ? 4 : type === 2 ? 3 : 0;
  if (!bpp) throw new Error(path + ": colour type " + type);
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * bpp, out = Buffer.alloc(height * stride);
  for (let y = 0; y < height; y++) {
    const f = raw[y * (stride + 1)], row = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let i = 0; i < stride; i++) {
      const a = i >= bpp ? out[y * stride + i - bpp] : 0;
      const b = y > 0 ? out[(y - 1) * stride + i] : 0;
      const c = i >= bpp && y > 0 ? out[(y - 1) * stride + i - bpp] : 0;
      let v = row[i];
      if (f === 1) v += a;
      else if (f === 2) v += b;
      else if (f === 3) v += (a + b) >> 1;
      else if (f === 4) {
        const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      out[y * stride + i] = v & 255;
    }
  }
  const ink = new Uint8Array(width * height);
  for (let k = 0; k < width * height; k++) {
    ink[k] = bpp === 4 ? out[k * 4 + 3] : 255 - out[k * 3];
  }
  return { width, height, ink };
}

const A = decode(process.argv[2]), B = decode(process.argv[3]);
if (A.width !== B.width || A.height !== B.height) {
  console.log("sizes differ: " + A.width + "x" + A.height + " and " + B.width + "x" + B.height);
  process.exit(1);
}
let ca = 0, cb = 0, diff = 0;
for (let k = 0; k < A.ink.length; k++) {
  if (A.ink[k] > 127) ca++;
  if (B.ink[k] > 127) cb++;
  if (Math.abs(A.ink[k] - B.ink[k]) > 64) diff++;
}
console.log(ca + " " + cb + " " + diff);
