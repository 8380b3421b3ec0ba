#!/usr/bin/env node
// Loads an X3D file in the X_ITE X3D browser (npm x_ite through x_ite-node, headless: jsdom and
// a no-op WebGL context) and reports, as one JSON object on stdout, what X_ITE made of it:
// load errors and warnings, the H-Anim joints it knows, whether each joint deforms the skin,
// and optionally the joints' rotations at given animation times.
//
//   node xite_check.mjs FILE.x3d [--pose JOINT=x,y,z,angle ...] [--times t1,t2,...]
//                                [--angle RAD] [--no-deform] [--eps METRES]
//
// Exit 0 when X_ITE could be run on the file (problems of the file are in the JSON: "ok" false),
// 2 when the harness itself could not run (bad arguments, X_ITE not installed, crash).
//
// X_ITE 15 skins on the GPU: HAnimHumanoid never rewrites skinCoord.point, it uploads per-vertex
// (joint, weight) pairs and per-joint matrices as float textures and the vertex shader blends
// them. Headless there is no GPU, so the harness records exactly what X_ITE uploads to those
// two textures and evaluates X_ITE's own vertex-shader formula on the CPU:
//   skin = v + sum_k w_k (M_{j_k} v - v)
// A joint "moves" a vertex when that result differs from the rest position.

import { createRequire } from "node:module";
import path from "node:path";
import fs from "node:fs";
import url from "node:url";

const require = createRequire(import.meta.url);
const realStdout = process.stdout.write.bind(process.stdout);
const realStderr = process.stderr.write.bind(process.stderr);

function usage(msg) {
  realStderr(`xite_check: ${msg}\n` +
    "usage: node xite_check.mjs FILE.x3d [--pose JOINT=x,y,z,angle ...] [--times t1,t2,...]\n" +
    "                           [--angle RAD] [--no-deform] [--eps METRES]\n");
  process.exit(2);
}

function parseNumbers(text, count, what) {
  const parts = text.split(",").map((s) => s.trim());
  const nums = parts.map(Number);
  if ((count && nums.length !== count) || nums.some((n) => !Number.isFinite(n)))
    usage(`${what}: expected ${count ? count + " " : ""}comma-separated numbers, got '${text}'`);
  return nums;
}

function parseArgs(argv) {
  const opt = { file: null, poses: new Map(), times: null, angle: 0.5, deform: true, eps: 1e-6 };
  for (let i = 0; i < argv.length; ++i) {
    const a = argv[i];
    if (a === "--pose") {
      let n = 0;
      while (i + 1 < argv.length && !argv[i + 1].startsWith("--")) {
        const spec = argv[++i];
        const eq = spec.indexOf("=");
        if (eq <= 0) usage(`--pose: expected JOINT=x,y,z,angle, got '${spec}'`);
        opt.poses.set(spec.slice(0, eq), parseNumbers(spec.slice(eq + 1), 4, `--pose ${spec}`));
        ++n;
      }
      if (!n) usage("--pose needs at least one JOINT=x,y,z,angle");
    } else if (a === "--times") {
      if (i + 1 >= argv.length) usage("--times needs t1,t2,...");
      opt.timeKeys = argv[++i].split(",").map((x) => x.trim());
      opt.times = parseNumbers(argv[i], 0, "--times");
      if (opt.times.some((t) => t < 0)) usage("--times: times must be >= 0");
    } else if (a === "--angle") {
      if (i + 1 >= argv.length) usage("--angle needs a value in radians");
      opt.angle = parseNumbers(argv[++i], 1, "--angle")[0];
      if (opt.angle === 0) usage("--angle must not be 0");
    } else if (a === "--eps") {
      if (i + 1 >= argv.length) usage("--eps needs a distance");
      opt.eps = parseNumbers(argv[++i], 1, "--eps")[0];
    } else if (a === "--no-deform") {
      opt.deform = false;
    } else if (a === "-h" || a === "--help") {
      usage("help");
    } else if (a.startsWith("--")) {
      usage(`unknown option '${a}'`);
    } else if (opt.file) {
      usage(`only one file, got '${opt.file}' and '${a}'`);
    } else {
      opt.file = a;
    }
  }
  if (!opt.file) usage("no X3D file given");
  return opt;
}

const opt = parseArgs(process.argv.slice(2));
const file = path.resolve(opt.file);
try {
  fs.accessSync(file, fs.constants.R_OK);
} catch (e) {
  usage(`cannot read '${opt.file}': ${e.message}`);
}

// Everything X_ITE (and jsdom under it) prints is collected; stdout stays for the JSON.
const errors = [];
const warnings = [];
const infos = [];
const fmt = (args) => args.map((a) => (a instanceof Error ? `${a.name}: ${a.message}` :
  typeof a === "string" ? a : (() => { try { return JSON.stringify(a); } catch { return String(a); } })()))
  .join(" ");
console.error = (...a) => errors.push(fmt(a));
console.warn = (...a) => warnings.push(fmt(a));
console.log = console.info = console.debug = console.trace = (...a) => infos.push(fmt(a));
process.on("uncaughtException", (e) => errors.push(`uncaught exception: ${e && e.stack || e}`));
process.on("unhandledRejection", (e) => errors.push(`unhandled rejection: ${e && e.stack || e}`));

function harnessFail(msg) {
  realStderr(`xite_check: ${msg}\n`);
  for (const e of errors) realStderr(`  error: ${e}\n`);
  process.exit(2);
}

// A fake wall clock: X_ITE takes every time stamp from Date.now(). It starts at 0 s, so a
// TimeSensor with the default startTime 0 starts on the first frame and the times given with
// --times are the X3D times of the animation.
let clockMs = 0;
Date.now = () => clockMs;

let X3D;
try {
  // Node 20 has no Float16Array; X_ITE 15 needs it for half-float textures.
  if (typeof globalThis.Float16Array === "undefined") {
    const f16 = require("@petamoriken/float16");
    globalThis.Float16Array = f16.Float16Array;
  }
  X3D = require("x_ite-node");
} catch (e) {
  harnessFail(`cannot load x_ite-node (run scripts/setup-node.sh): ${e.message}`);
}

// WebGL 2 entry points that x_ite-node's no-op context (nogl) lacks; texture uploads are
// recorded so the skinning textures can be read back.
const uploads = new Map();
const noop = () => undefined;
const extraGl = {
  blendColor: noop, deleteRenderbuffer: noop, deleteVertexArray: noop,
  drawArraysInstanced: noop, getBufferSubData: noop, readBuffer: noop, texParameterf: noop,
  texParameterfv: noop, texSubImage2D: noop, texSubImage3D: noop,
  getProgramInfoLog: () => "", getShaderInfoLog: () => "",
  makeXRCompatible: () => Promise.resolve(),
};
const createContext = X3D.Context.create;
X3D.Context.create = function (...args) {
  const gl = createContext.apply(this, args);
  for (const [k, v] of Object.entries(extraGl)) if (typeof gl[k] !== "function") gl[k] = v;
  const bound = new Map();
  const bindTexture = gl.bindTexture;
  gl.bindTexture = function (target, texture) {
    bound.set(target, texture);
    return bindTexture.call(this, target, texture);
  };
  const texImage2D = gl.texImage2D;
  gl.texImage2D = function (target, level, ifmt, w, h, border, format, type, data) {
    if (level === 0 && arguments.length >= 9 && data instanceof Float32Array)
      uploads.set(bound.get(target), Float32Array.from(data));
    return texImage2D.apply(this, arguments);
  };
  return gl;
};

// The frame loop runs only when the harness says so: requestAnimationFrame just queues.
let pendingFrames = [];
const requestFrame = (cb) => { pendingFrames.push(cb); return pendingFrames.length; };
const cancelFrame = () => undefined;
for (const obj of [window, globalThis]) {
  Object.defineProperty(obj, "requestAnimationFrame", { value: requestFrame, configurable: true, writable: true });
  Object.defineProperty(obj, "cancelAnimationFrame", { value: cancelFrame, configurable: true, writable: true });
}

// Frames during loading and posing are 1 microsecond apart, so the X3D clock stays at about 0
// until an animation time is asked for (X_ITE needs the clock to move to run a frame).
const FRAME_MS = 0.001;

// Runs one browser frame at the given clock value (ms): X_ITE advances its time, sends time
// and sensor events, then traverses the scene for display (where the skin matrices are made).
function frameAt(ms) {
  clockMs = Math.max(clockMs + FRAME_MS, ms);
  const queue = pendingFrames;
  pendingFrames = [];
  for (const cb of queue) cb(clockMs);
}

function step() {
  frameAt(clockMs + FRAME_MS);
}

// Lets promises and timers settle (loading is asynchronous) while running frames in between.
async function settle(rounds) {
  for (let i = 0; i < rounds; ++i) {
    await new Promise((r) => setTimeout(r, 0));
    step();
  }
}

const vec = (v, n) => Array.from({ length: n }, (_, i) => Number(v[i]));
const round = (x, d = 6) => Number(x.toFixed(d));

function allNodes(rootNodes) {
  // Every node reachable from the scene's root nodes, each once (USE'd nodes are shared).
  const seen = new Set();
  const out = [];
  const visit = (node) => {
    if (!node || seen.has(node)) return;
    seen.add(node);
    out.push(node);
    for (const field of node.getFields()) {
      const v = field.getValue();
      if (field.getType() === X3D.X3DConstants.SFNode) visit(v);
      else if (field.getType() === X3D.X3DConstants.MFNode)
        for (let i = 0; i < field.length; ++i) visit(field[i] && field[i].getValue());
    }
  };
  for (let i = 0; i < rootNodes.length; ++i) visit(rootNodes[i] && rootNodes[i].getValue());
  return out;
}

function typeName(node) {
  return node.getTypeName();
}

async function main() {
  const canvas = X3D.createBrowser();
  const browser = canvas.browser;
  // Frames are driven by the fake clock, so any interval counts as a frame.
  browser.setBrowserOption("MaximumFrameRate", 1e9);
  const result = {
    ok: false, file, x_ite: `${browser.getName()} ${browser.getVersion()}`,
    errors, warnings, joints: [], deforming: {}, moved_vertices: {},
  };

  let loadError = null;
  const loading = browser.loadURL(new X3D.MFString(url.pathToFileURL(file).href))
    .then(() => true, (e) => { loadError = e; return false; });
  let loaded = null;
  loading.then((v) => { loaded = v; });
  for (let i = 0; i < 100000 && loaded === null; ++i) {
    await new Promise((r) => setTimeout(r, i < 100 ? 0 : 5));
    step();
  }
  if (loaded === null) harnessFail("X_ITE did not finish loading the file");
  if (!loaded) {
    errors.push(`load failed: ${loadError && loadError.message || loadError}`);
    return finish(result, browser);
  }
  await settle(5);

  const scene = browser.currentScene;
  result.scene = {
    encoding: scene.encoding, specification_version: scene.specificationVersion,
    profile: scene.profile ? scene.profile.name : null,
    components: Array.from(scene.components || [], (c) => `${c.name}:${c.level}`),
  };
  const nodes = allNodes(scene.rootNodes);
  const humanoids = nodes.filter((n) => typeName(n) === "HAnimHumanoid");
  result.humanoids = humanoids.length;
  if (!humanoids.length) {
    errors.push("no HAnimHumanoid in the scene");
    return finish(result, browser);
  }
  if (humanoids.length > 1) warnings.push(`${humanoids.length} HAnimHumanoid nodes; checking the first`);
  const hum = humanoids[0];
  const animations = nodes.filter((n) => typeName(n) === "TimeSensor" || typeName(n) === "HAnimMotion");
  result.time_sensors = animations.filter((n) => typeName(n) === "TimeSensor").length;
  result.motions = animations.length - result.time_sensors;
  result.routes = scene.routes ? scene.routes.length : 0;
  if (opt.times) animate(result, scene, nodes, hum);
  if (animations.length) {
    // Stop every animation so that only the harness moves joints from now on.
    for (const n of animations) n._enabled = false;
    await settle(2);
  }
  await checkHumanoid(result, browser, scene, nodes, hum);
  return finish(result, browser);
}

function jointsUnder(hum, parents) {
  // The HAnimJoint nodes of the humanoid's skeleton, depth first, as X_ITE built them.
  // Each joint's parent joint (null for a skeleton root) goes to parents when given.
  const out = [];
  const seen = new Set();
  const visit = (node, parent, parents) => {
    if (!node || seen.has(node)) return;
    seen.add(node);
    const isJoint = typeName(node) === "HAnimJoint";
    if (isJoint) {
      out.push(node);
      if (parents) parents.set(node, parent);
    }
    for (const fname of ["skeleton", "children"]) {
      const f = node.getFields().find((x) => x.getName() === fname);
      if (!f) continue;
      for (let i = 0; i < f.length; ++i) visit(f[i] && f[i].getValue(), isJoint ? node : parent, parents);
    }
  };
  const sk = hum._skeleton;
  for (let i = 0; i < sk.length; ++i) visit(sk[i] && sk[i].getValue(), null, parents);
  return out;
}

function skinnedPositions(hum, rest, jointData, matrices) {
  // X_ITE's vertex shader (Skin2.glsl getSkinVertex) on the CPU.
  const n = rest.length / 3;
  const out = new Float64Array(rest.length);
  const nj = hum.numJoints;
  const nj2 = nj * 2;
  for (let v = 0; v < n; ++v) {
    const x = rest[3 * v], y = rest[3 * v + 1], z = rest[3 * v + 2];
    let sx = x, sy = y, sz = z;
    for (let k = 0; k < nj; ++k) {
      const w = jointData[v * nj2 + nj + k];
      if (!w) continue;
      const m = (jointData[v * nj2 + k] | 0) * 32;
      sx += (matrices[m] * x + matrices[m + 4] * y + matrices[m + 8] * z + matrices[m + 12] - x) * w;
      sy += (matrices[m + 1] * x + matrices[m + 5] * y + matrices[m + 9] * z + matrices[m + 13] - y) * w;
      sz += (matrices[m + 2] * x + matrices[m + 6] * y + matrices[m + 10] * z + matrices[m + 14] - z) * w;
    }
    out[3 * v] = sx; out[3 * v + 1] = sy; out[3 * v + 2] = sz;
  }
  return out;
}

function countMoved(a, b, eps, only) {
  // Vertices that moved more than eps (all of them, or those listed in only).
  let moved = 0;
  let maxd = 0;
  const n = only ? only.length : a.length / 3;
  for (let k = 0; k < n; ++k) {
    const i = 3 * (only ? only[k] : k);
    if (i + 2 >= a.length) continue;
    const d = Math.hypot(a[i] - b[i], a[i + 1] - b[i + 1], a[i + 2] - b[i + 2]);
    if (d > eps) ++moved;
    if (d > maxd) maxd = d;
  }
  return { moved, max: maxd };
}

async function checkHumanoid(result, browser, scene, nodes, hum) {
  const parentOf = new Map();
  const skeletonJoints = jointsUnder(hum, parentOf);
  const jointsField = [];
  for (let i = 0; i < hum._joints.length; ++i) {
    const n = hum._joints[i] && hum._joints[i].getValue();
    if (n) jointsField.push(n);
  }
  const jointsFieldSet = new Set(jointsField);
  const skinCoord = hum.skinCoordNode || null;
  const skinShapes = [];
  for (let i = 0; i < hum._skin.length; ++i) {
    const n = hum._skin[i] && hum._skin[i].getValue();
    if (n) skinShapes.push(n);
  }
  const geometryCoords = skinShapes.map((s) => {
    const g = s._geometry && s._geometry.getValue();
    return g && g._coord ? g._coord.getValue() : null;
  });
  result.humanoid = {
    name: hum._name.getValue(), version: hum._version.getValue(), loa: hum._loa.getValue(),
    skeleton_roots: hum._skeleton.length, joints_field: jointsField.length,
    segments_field: hum._segments.length, sites_field: hum._sites.length,
    skin: skinShapes.length, skin_coord_points: skinCoord ? skinCoord._point.length : 0,
    skin_uses_skin_coord: geometryCoords.length > 0 && geometryCoords.every((c) => c === skinCoord),
    segments: nodes.filter((n) => typeName(n) === "HAnimSegment").length,
    sites: nodes.filter((n) => typeName(n) === "HAnimSite").length,
  };
  if (!skinCoord) errors.push("HAnimHumanoid has no skinCoord Coordinate: X_ITE skins nothing");
  if (skinCoord && !result.humanoid.skin_uses_skin_coord)
    warnings.push("a skin shape's geometry does not use the humanoid's skinCoord node");
  for (const j of jointsField)
    if (!skeletonJoints.includes(j))
      warnings.push(`joints field lists '${j._name.getValue()}', which is not in the skeleton`);

  const names = skeletonJoints.map((j) => j._name.getValue());
  result.joints = names;
  result.parents = Object.fromEntries(skeletonJoints.map((j) => {
    const p = parentOf.get(j);
    return [j._name.getValue(), p ? p._name.getValue() : null];
  }));
  const byName = new Map(skeletonJoints.map((j) => [j._name.getValue(), j]));
  for (const k of opt.poses.keys())
    if (!byName.has(k)) errors.push(`--pose: no joint named '${k}' in the humanoid`);

  const rest = new Float64Array(skinCoord ? skinCoord._point.length * 3 : 0);
  if (skinCoord) {
    const p = skinCoord._point;
    for (let i = 0; i < p.length; ++i) {
      const v = p[i];
      rest[3 * i] = v.x; rest[3 * i + 1] = v.y; rest[3 * i + 2] = v.z;
    }
  }
  // Through the scene API, as a script or another program would pose the humanoid.
  const sfJoints = new Map(skeletonJoints.map((j) => [j, new X3D.SFNode(j)]));
  const setRotation = (j, r) => {
    sfJoints.get(j).rotation = new X3D.SFRotation(r[0], r[1], r[2], r[3]);
  };

  // One frame with the given rotations, every other joint at the identity (the binding pose
  // when the humanoid has no jointBinding* fields); returns the skin as X_ITE would draw it.
  if (result.time_sensors || result.motions) {
    // Animations were stopped where they were: back to the binding pose's other fields too.
    for (const j of skeletonJoints) {
      const sf = sfJoints.get(j);
      sf.translation = new X3D.SFVec3f(0, 0, 0);
      sf.scale = new X3D.SFVec3f(1, 1, 1);
    }
  }
  const pose = async (rotations) => {
    for (const j of skeletonJoints) setRotation(j, rotations.get(j) || [0, 0, 1, 0]);
    step();
    await settle(1);
    const jointData = uploads.get(hum.jointsTexture);
    const matrices = uploads.get(hum.jointMatricesTexture);
    if (!jointData || !matrices) return null;
    return skinnedPositions(hum, rest, jointData, matrices);
  };

  const details = {};
  for (const j of skeletonJoints) {
    let nonzero = 0;
    const w = j._skinCoordWeight;
    const idx = j._skinCoordIndex;
    for (let i = 0; i < idx.length; ++i) if (i < w.length && w[i] !== 0) ++nonzero;
    details[j._name.getValue()] = {
      in_joints_field: jointsFieldSet.has(j), skin_coord_index: idx.length,
      skin_coord_weight: w.length, nonzero_weights: nonzero,
      center: vec(j._center.getValue(), 3).map((x) => round(x, 5)),
    };
    if (w.length && w.length !== idx.length)
      warnings.push(`joint '${j._name.getValue()}': ${idx.length} skinCoordIndex, ${w.length} skinCoordWeight`);
  }
  result.details = details;

  if (!opt.deform || !skinCoord) return;
  const restSkin = await pose(new Map());
  if (!restSkin) {
    errors.push("X_ITE uploaded no skinning textures for the humanoid (skin not drawn as skinned)");
    return;
  }
  {
    // Per-vertex weight sums as X_ITE uploaded them: 0 means the vertex never follows the body.
    const jd = uploads.get(hum.jointsTexture);
    const nj = hum.numJoints;
    let unweighted = 0, lo = Infinity, hi = -Infinity;
    for (let v = 0; v < rest.length / 3; ++v) {
      let sum = 0;
      for (let k = 0; k < nj; ++k) sum += jd[v * 2 * nj + nj + k];
      if (sum === 0) ++unweighted;
      lo = Math.min(lo, sum); hi = Math.max(hi, sum);
    }
    result.humanoid.influences_per_vertex = nj;
    result.humanoid.unweighted_vertices = unweighted;
    result.humanoid.weight_sum_range = [round(lo), round(hi)];
    if (unweighted) warnings.push(`${unweighted} skin vertices have no joint weight: they stay behind when the body moves`);
    if (Math.abs(lo - 1) > 1e-3 || Math.abs(hi - 1) > 1e-3)
      warnings.push(`per-vertex weight sums range ${round(lo)}..${round(hi)}, not 1`);
  }
  const restDrift = countMoved(restSkin, rest, opt.eps);
  result.rest_pose_moved_vertices = restDrift.moved;
  if (restDrift.moved)
    warnings.push(`rest pose: ${restDrift.moved} skin vertices are not at skinCoord (max ${round(restDrift.max)} m)`);

  for (const j of skeletonJoints) {
    const name = j._name.getValue();
    const r = opt.poses.get(name) || [1, 0, 0, opt.angle];
    const posed = await pose(new Map([[j, r]]));
    const m = countMoved(posed, restSkin, opt.eps);
    // The joint's own skin (its skinCoordIndex vertices) must follow it, not only its children.
    const own = countMoved(posed, restSkin, opt.eps, Array.from(j._skinCoordIndex));
    result.moved_vertices[name] = m.moved;
    details[name].own_moved = own.moved;
    details[name].max_displacement = round(m.max);
    details[name].test_rotation = r;
    result.deforming[name] = details[name].in_joints_field && own.moved > 0;
  }
  if (opt.poses.size) {
    const rot = new Map();
    for (const [k, r] of opt.poses) if (byName.has(k)) rot.set(byName.get(k), r);
    const posed = await pose(rot);
    const m = countMoved(posed, restSkin, opt.eps);
    let minY = Infinity, maxY = -Infinity;
    for (let i = 1; i < posed.length; i += 3) { minY = Math.min(minY, posed[i]); maxY = Math.max(maxY, posed[i]); }
    result.pose = { joints: Object.fromEntries(opt.poses), moved_vertices: m.moved,
                    max_displacement: round(m.max), skin_y_range: [round(minY), round(maxY)] };
  }
  await pose(new Map());
}

function animate(result, scene, nodes, hum) {
  // The joints' rotations at the given X3D times, driven by the file's own TimeSensors,
  // interpolators, ROUTEs and HAnimMotion nodes; the clock only moves forward.
  const joints = jointsUnder(hum);
  result.rotations = {};
  result.translations = {};
  result.load_clock = clockMs / 1000;
  // Keys are the times as written on the command line.
  const times = opt.times.map((t, i) => [t, opt.timeKeys[i]]).sort((a, b) => a[0] - b[0]);
  for (const [t, key] of times) {
    frameAt(t * 1000);
    result.rotations[key] = {};
    const tr = {};
    for (const j of joints) {
      const name = j._name.getValue();
      result.rotations[key][name] = vec(j._rotation.getValue(), 4).map((x) => round(x, 6));
      const p = vec(j._translation.getValue(), 3);
      if (p.some((x) => x !== 0)) tr[name] = p.map((x) => round(x, 6));
    }
    result.translations[key] = tr;
  }
}

async function finish(result, browser) {
  result.info = infos.filter((s) => !/^X_ITE|^\s*$/.test(s)).slice(0, 50);
  result.ok = errors.length === 0 &&
    (result.joints.length === 0 || !opt.deform || Object.values(result.deforming).every(Boolean));
  try { browser.dispose(); } catch { /* nothing left to release */ }
  realStdout(JSON.stringify(result, null, 1) + "\n", () => process.exit(0));
}

main().catch((e) => harnessFail(`harness crashed: ${e && e.stack || e}`));
