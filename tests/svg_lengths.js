// Lengths and points at lengths of SVG paths by svg-path-properties (an
// independent implementation from the npm registry), for
// tests/svg_lengths_check.lua. Usage: node tests/svg_lengths.js MODULE_DIR
// PATHS: one line per path, "length x0 y0 x1 y1 ... x8 y8" (the points
// at 0, 1/8, ..., 8/8 of the length). A path's line may start with "~ "
// (see the check).
const path = require("path");
const fs = require("fs");
const { svgPathProperties } = require(path.resolve(process.argv[2],
  "svg-path-properties"));
for (const d of fs.readFileSync(process.argv[3], "utf8").split("\n")) {
  if (d.trim() === "") continue;
  const p = new svgPathProperties(d.replace(/^~ /, ""));
  const L = p.getTotalLength();
  const out = [L];
  for (let i = 0; i <= 8; i++) {
    const q = p.getPointAtLength(L * i / 8);
    out.push(q.x, q.y);
  }
  console.log(out.map((v) => v.toPrecision(17)).join(" "));
}
