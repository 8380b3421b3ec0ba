// node check_gltf.mjs FILE.glb JOINTS.tsv [MOTION.bvh]
// Real clients on hanimkit's glTF:
//  1. the Khronos glTF validator: 0 errors and 0 warnings;
//  2. three.js GLTFLoader (parse on an ArrayBuffer, in node): exactly one SkinnedMesh, its
//     skeleton's bones are the joints of JOINTS.tsv (written by write.joints) in that order,
//     and at rest each bone's world position equals the joint centre within 1 mm;
//  3. with MOTION.bvh (write.bvh's output on the same skeleton): one animation clip lasting
//     (frames - 1) * frame time, and at several times the bones' world positions under the
//     clip equal those three.js's BVHLoader gives for motion.bvh within 1 mm.
// With --validate-only as the second argument only the validator runs (a .gltf whose .bin
// GLTFLoader would fetch). Prints one line per check; exits 1 on the first failure, 2 on bad usage.
import { readFileSync } from 'node:fs';
import validator from 'gltf-validator';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';

const [glbPath, jointsPath, bvhPath] = process.argv.slice(2);
const validateOnly = jointsPath === '--validate-only';
if (!glbPath || !jointsPath) {
    console.error('usage: node check_gltf.mjs FILE.glb (JOINTS.tsv [MOTION.bvh] | --validate-only)');
    process.exit(2);
}
function fail(msg) {
    console.error(`FAIL ${glbPath}: ${msg}`);
    process.exit(1);
}

// ---- 1. validator ----
const bytes = new Uint8Array(readFileSync(glbPath));
const report = await validator.validateBytes(bytes, {
    uri: glbPath,
    maxIssues: 50,
    externalResourceFunction: (uri) =>
        Promise.resolve(new Uint8Array(readFileSync(new URL(uri, `file://${glbPath}`)))),
});
const iss = report.issues;
if (iss.numErrors || iss.numWarnings)
    fail(`validator: ${iss.numErrors} errors, ${iss.numWarnings} warnings: ` +
         JSON.stringify(iss.messages.slice(0, 5)));
console.log(`validator: 0 errors, 0 warnings (${iss.numInfos} infos, ${iss.numHints} hints); ` +
            `${report.info.totalVertexCount} vertices, ${report.info.totalTriangleCount} ` +
            `triangles, max ${report.info.maxInfluences} influences`);
if (validateOnly) process.exit(0);

// ---- 2. three.js ----
// GLTFLoader only needs these browser names for a file without images.
globalThis.self ??= globalThis;
const buf = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
const gltf = await new Promise((resolve, reject) =>
    new GLTFLoader().parse(buf, '', resolve, reject)).catch((e) => fail(`GLTFLoader: ${e}`));
const skinned = [];
gltf.scene.traverse((o) => { if (o.isSkinnedMesh) skinned.push(o); });
if (skinned.length !== 1) fail(`${skinned.length} SkinnedMesh objects, expected 1`);
const mesh = skinned[0];
const bones = mesh.skeleton.bones;

const joints = readFileSync(jointsPath, 'utf8').split('\n')
    .filter((l) => l && !l.startsWith('#')).map((l) => {
        const f = l.split('\t');
        return { name: f[0], p: new THREE.Vector3(+f[1], +f[2], +f[3]) };
    });
const names = bones.map((b) => b.name);
if (names.join(' ') !== joints.map((j) => j.name).join(' '))
    fail(`skeleton bones [${names}] are not the joints of ${jointsPath}`);
gltf.scene.updateMatrixWorld(true);
let worst = 0;
const w = new THREE.Vector3();
bones.forEach((b, i) => {
    b.getWorldPosition(w);
    worst = Math.max(worst, w.distanceTo(joints[i].p));
});
if (!(worst <= 1e-3)) fail(`rest bone positions differ from joints.tsv by ${worst * 1e3} mm`);
console.log(`three.js: 1 SkinnedMesh, ${bones.length} bones named as joints.tsv, rest ` +
            `positions within ${(worst * 1e3).toFixed(4)} mm`);

// ---- 3. the animation against three.js's reading of motion.bvh ----
if (!bvhPath) {
    if (gltf.animations.length) fail(`${gltf.animations.length} animations without a motion`);
    process.exit(0);
}
const bvhText = readFileSync(bvhPath, 'utf8');
const frames = +/Frames:\s*(\d+)/.exec(bvhText)[1];
const dt = +/Frame Time:\s*([0-9.eE+-]+)/.exec(bvhText)[1];
if (gltf.animations.length !== 1) fail(`${gltf.animations.length} animations, expected 1`);
const clip = gltf.animations[0];
const want = (frames - 1) * dt;
if (Math.abs(clip.duration - want) > 1e-4)
    fail(`clip lasts ${clip.duration} s, the motion ${want} s`);
const bvh = new BVHLoader().parse(bvhText);
const bvhBones = new Map(bvh.skeleton.bones.filter((b) => b.name !== 'ENDSITE')
    .map((b) => [b.name, b]));
const bvhRoot = bvh.skeleton.bones[0];
const bvhGroup = new THREE.Group();
bvhGroup.add(bvhRoot);
const mixer = new THREE.AnimationMixer(gltf.scene);
mixer.clipAction(clip).play();
const bmixer = new THREE.AnimationMixer(bvhRoot);
bmixer.clipAction(bvh.clip).play();
const v = new THREE.Vector3();
let worstAnim = 0, worstAt = 0, moved = 0;
const times = [0, 1.5, 0.5 * want, want - 0.5 * dt].concat(
    Array.from({ length: 7 }, (_, k) => Math.round((k + 1) * frames / 8) * dt));
for (const t of times) {
    mixer.setTime(t);
    bmixer.setTime(t);
    gltf.scene.updateMatrixWorld(true);
    bvhGroup.updateMatrixWorld(true);
    for (const b of bones) {
        const o = bvhBones.get(b.name);
        if (!o) fail(`bone ${b.name} is not in ${bvhPath}`);
        b.getWorldPosition(w);
        o.getWorldPosition(v);
        const d = w.distanceTo(v);
        moved = Math.max(moved, w.distanceTo(joints[names.indexOf(b.name)].p));
        if (d > worstAnim) { worstAnim = d; worstAt = t; }
    }
}
// the comparison means something only if the clip moves the bones
if (!(moved > 0.1)) fail(`the clip moves no bone more than ${moved} m from its rest position`);
if (!(worstAnim <= 1e-3))
    fail(`animated bone positions differ from motion.bvh by ${worstAnim * 1e3} mm at t = ${worstAt} s`);
console.log(`animation: 1 clip of ${clip.duration.toFixed(4)} s (${clip.tracks.length} tracks), ` +
            `bones within ${(worstAnim * 1e3).toFixed(4)} mm of three.js BVHLoader on ` +
            `motion.bvh at ${times.length} times (bones move up to ${moved.toFixed(2)} m)`);
