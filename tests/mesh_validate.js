// The Khronos glTF validator (npm's gltf-validator) on a .glb the spline
// command wrote: node tests/mesh_validate.js NPM_PREFIX FILE.glb. Exit 0
// when it reports no error (and no warning), 1 otherwise, printing the
// issues.
const validator = require(process.argv[2] + '/node_modules/gltf-validator');
const fs = require('fs');
const file = process.argv[3];
validator.validateBytes(new Uint8Array(fs.readFileSync(file))).then((r) => {
  const i = r.issues;
  console.log(`gltf-validator: ${file}: ${i.numErrors} errors, ` +
              `${i.numWarnings} warnings, ${i.numInfos} infos`);
  for (const m of i.messages) {
    if (m.severity <= 1) console.log(`  ${m.code} ${m.pointer || ''}: ${m.message}`);
  }
  process.exit(i.numErrors > 0 || i.numWarnings > 0 ? 1 : 0);
}, (e) => { console.error(e); process.exit(1); });
