// node bvh_positions.mjs FILE.bvh: loads FILE with three.js's BVHLoader and prints the world
// position of every bone (joints and end sites, in file order) for every frame:
//   line 1: "bones N frames F"; line 2: N names ("ENDSITE" for end sites);
//   then one line per frame with 3 N numbers.
import { readFileSync } from 'node:fs';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';

const file = process.argv[2];
if (!file) {
    console.error('usage: node bvh_positions.mjs FILE.bvh');
    process.exit(2);
}
const { skeleton, clip } = new BVHLoader().parse(readFileSync(file, 'utf8'));
const bones = skeleton.bones;
// The tracks are in bone order (end sites have none); pair them with their bones.
const tracks = new Map();
for (const t of clip.tracks) {
    const dot = t.name.lastIndexOf('.');
    const name = t.name.slice(0, dot), prop = t.name.slice(dot + 1);
    if (!tracks.has(name)) tracks.set(name, []);
    tracks.get(name).push({ prop, t });
}
const animated = bones.map(() => ({}));
const used = new Map();
bones.forEach((b, i) => {
    if (b.name === 'ENDSITE') return;
    const k = used.get(b.name) || 0; // duplicate names: take their tracks in order
    used.set(b.name, k + 1);
    const list = tracks.get(b.name) || [];
    for (const { prop, t } of list.filter((x, idx) => Math.floor(idx / 2) === k))
        animated[i][prop] = t;
});
let frames = 0;
for (const a of animated) if (a.quaternion) frames = Math.max(frames, a.quaternion.times.length);
const out = [`bones ${bones.length} frames ${frames}`, bones.map((b) => b.name).join(' ')];
const root = bones[0];
for (let f = 0; f < frames; f++) {
    bones.forEach((b, i) => {
        const a = animated[i];
        if (a.position) b.position.fromArray(a.position.values, 3 * f);
        if (a.quaternion) b.quaternion.fromArray(a.quaternion.values, 4 * f);
    });
    root.updateMatrixWorld(true);
    const row = [];
    const p = { x: 0, y: 0, z: 0 };
    for (const b of bones) {
        const e = b.matrixWorld.elements;
        p.x = e[12]; p.y = e[13]; p.z = e[14];
        row.push(p.x.toPrecision(9), p.y.toPrecision(9), p.z.toPrecision(9));
    }
    out.push(row.join(' '));
}
process.stdout.write(out.join('\n') + '\n');
