// Independent checks of a glTF/GLB that mocast exported: the Khronos glTF-Validator's report,
// and the joint world positions three.js computes (GLTFLoader + AnimationMixer) at every key
// time, compared with expected positions.
//   node tests/node/check_gltf.mjs FILE.gltf|FILE.glb EXPECTED.json  → one JSON report on stdout
// EXPECTED.json: {"times": [s...], "sequences": {"<extras.sequence>": [[[x,y,z] mm per joint] per time]}}
import fs from 'node:fs';
import path from 'node:path';
import validator from 'gltf-validator';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

// three.js's FileLoader (used for the inlined .bin) reports progress with the browser's
// ProgressEvent, which node 20 lacks.
globalThis.ProgressEvent ??= class ProgressEvent extends Event {
  constructor(type, init = {}) { super(type); Object.assign(this, init); }
};

const [file, expectedFile] = process.argv.slice(2);
const bytes = new Uint8Array(fs.readFileSync(file));
const readExternal = (uri) =>
  Promise.resolve(new Uint8Array(fs.readFileSync(path.resolve(path.dirname(file), decodeURIComponent(uri)))));
const report = await validator.validateBytes(bytes, { uri: path.basename(file), externalResourceFunction: readExternal });
const messages = report.issues.messages.map((m) => `${m.severity} ${m.code} ${m.pointer ?? ''}: ${m.message}`);

// three.js in node fetches relative .bin files through fetch(), which cannot read the disk:
// inline the buffer as a data: URI for .gltf; parse .glb bytes as they are.
let input = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
if (file.endsWith('.gltf')) {
  const doc = JSON.parse(new TextDecoder().decode(bytes));
  for (const b of doc.buffers) {
    if (b.uri && !b.uri.startsWith('data:')) {
      const bin = fs.readFileSync(path.resolve(path.dirname(file), decodeURIComponent(b.uri)));
      b.uri = 'data:application/octet-stream;base64,' + bin.toString('base64');
    }
  }
  input = JSON.stringify(doc);
}
const gltf = await new GLTFLoader().parseAsync(input, '');
const expected = JSON.parse(fs.readFileSync(expectedFile, 'utf8'));

const joints = {};  // sequence → joint index → Object3D
gltf.scene.traverse((o) => {
  if (o.userData && o.userData.sequence !== undefined && o.userData.joint !== undefined) {
    (joints[o.userData.sequence] ??= [])[o.userData.joint] = o;
  }
});
const mixer = new THREE.AnimationMixer(gltf.scene);
const action = mixer.clipAction(gltf.animations[0]);
action.setLoop(THREE.LoopOnce, 1);  // so that the last key time is the last pose, not frame 0
action.clampWhenFinished = true;
action.play();
let maxErrorMm = 0, compared = 0;
const missing = [];
const v = new THREE.Vector3();
expected.times.forEach((t, k) => {
  mixer.setTime(t);
  gltf.scene.updateMatrixWorld(true);
  for (const [name, frames] of Object.entries(expected.sequences)) {
    const nodes = joints[name];
    if (!nodes) { if (k === 0) missing.push(name); continue; }
    frames[k].forEach((p, j) => {
      nodes[j].getWorldPosition(v);
      const e = Math.hypot(v.x * 1000 - p[0], v.y * 1000 - p[1], v.z * 1000 - p[2]);
      maxErrorMm = Math.max(maxErrorMm, e);
      compared++;
    });
  }
});
console.log(JSON.stringify({
  errors: report.issues.numErrors, warnings: report.issues.numWarnings, infos: report.issues.numInfos,
  messages, animations: gltf.animations.length, duration: gltf.animations[0].duration,
  sequencesFound: Object.keys(joints), missing, compared, maxErrorMm,
  names: [...new Set(Object.values(joints).flat().map((o) => o.name))].length,
}));
