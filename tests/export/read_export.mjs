// Loads a LightLab export with three.js's GLTFLoader and checks its light against what the command line
// set, then validates the file with the Khronos glTF-Validator. Exit 1 on any mismatch, error or warning.
// Usage: node read_export.mjs NODE_MODULES FILE DIR(x,y,z) COLOR(r,g,b) DIFFUSE AMBIENT
import { readFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import path from 'node:path';

const [modules, file, dirText, colorText, diffuseText, ambientText] = process.argv.slice(2);
const load = (p) => import(pathToFileURL(path.join(modules, p)).href);
// What a browser has and Node 20 lacks, for GLTFLoader's data-URI fetch.
if (typeof globalThis.navigator === 'undefined') globalThis.navigator = { userAgent: 'node' };
globalThis.ProgressEvent ??= class extends Event {
  constructor(type, init = {}) { super(type); Object.assign(this, init); }
};
const THREE = await load('three/build/three.module.js');
const { GLTFLoader } = await load('three/examples/jsm/loaders/GLTFLoader.js');
const validator = await load('gltf-validator/index.js').then((m) => m.default ?? m);

let failed = 0;
const check = (ok, what) => {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${path.basename(file)}: ${what}`);
  if (!ok) failed++;
};
const near = (a, b, tol) => Math.abs(a - b) <= tol;

// The export's exact data, as a client gets it (a .gltf's buffer is a data URI, a .glb's is inline).
const bytes = readFileSync(file);
const data = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
const gltf = await new Promise((resolve, reject) =>
  new GLTFLoader().parse(file.endsWith('.glb') ? data : bytes.toString('utf8'), '', resolve, reject));

const lights = [];
gltf.scene.updateMatrixWorld(true);
gltf.scene.traverse((o) => { if (o.isDirectionalLight) lights.push(o); });
check(lights.length === 1, `one directional light (found ${lights.length})`);
const light = lights[0];
if (light) {
  // Where three.js sends the light: from the light toward its target (the node's -Z).
  const from = new THREE.Vector3(), to = new THREE.Vector3();
  light.getWorldPosition(from);
  light.target.getWorldPosition(to);
  const got = to.sub(from).normalize();
  const [x, y, z] = dirText.split(',').map(Number);
  const want = new THREE.Vector3(x, y, z).normalize();
  check(got.distanceTo(want) < 1e-6, `direction ${got.toArray().map((v) => v.toFixed(6))} is ${want.toArray().map((v) => v.toFixed(6))}`);
  const [r, g, b] = colorText.split(',').map(Number);
  check(near(light.color.r, r, 1e-6) && near(light.color.g, g, 1e-6) && near(light.color.b, b, 1e-6),
        `colour ${light.color.toArray()} is ${[r, g, b]}`);
  // The mapping: diffuse x pi W/m^2 x 683 lm/W, computed here from its definition.
  const lux = Number(diffuseText) * Math.PI * 683;
  check(near(light.intensity, lux, 1e-3 * lux), `intensity ${light.intensity} lux is ${lux.toFixed(3)}`);
  const exact = light.userData?.lightlabLight;
  check(exact !== undefined, 'LightLab\'s exact light in extras.lightlabLight');
  if (exact) {
    check(near(exact.diffuseIntensity, Number(diffuseText), 1e-7), `extras diffuse ${exact.diffuseIntensity}`);
    check(near(exact.ambientIntensity, Number(ambientText), 1e-7), `extras ambient ${exact.ambientIntensity}`);
    check(exact.direction.every((v, i) => near(v, [x, y, z][i], 1e-7)), `extras direction ${exact.direction}`);
  }
}
check(gltf.scene.getObjectsByProperty('isMesh', true).length > 0, 'the mesh loaded');

const report = await validator.validateBytes(new Uint8Array(bytes), {
  uri: path.basename(file),
  externalResourceFunction: () => Promise.reject(new Error('LightLab exports are self-contained')),
});
const errors = report.issues.messages.filter((m) => m.severity === 0);
for (const m of report.issues.messages.filter((m) => m.severity <= 1))
  console.log(`     validator ${m.severity === 0 ? 'error' : 'warning'}: ${m.code} ${m.message} at ${m.pointer}`);
// The README promises a clean file: no errors and no warnings either.
check(report.issues.numErrors === 0 && report.issues.numWarnings === 0, `glTF-Validator ${report.validatorVersion}: ${report.issues.numErrors} errors, ${report.issues.numWarnings} warnings`);
process.exit(failed ? 1 : 0);
