// hanimkit view: the viewer of view.html (inlined by hk_view.c). The body is the .glb of
// export.gltf; the plane editor evaluates the rules segment.planes wrote (write_rules: its
// planes and its decision tree), so the page has no rules of its own. window.hanimkit is the
// page's API (the browser tests drive it; docs/looking.md).
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { TransformControls } from 'three/addons/controls/TransformControls.js';

const $ = (id) => document.getElementById(id);

function bytes(id) {
  const s = $(id).textContent.trim();
  if (!s) return null;
  const b = atob(s), u = new Uint8Array(b.length);
  for (let i = 0; i < b.length; i++) u[i] = b.charCodeAt(i);
  return u;
}

const BACKGROUND = 0x2b2f36;
const canvas = $('hk-canvas');
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
renderer.setClearColor(BACKGROUND, 1);
const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 100);
scene.add(new THREE.HemisphereLight(0xffffff, 0x404048, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(-1.5, 3, 2.5);
scene.add(sun);
const controls = new OrbitControls(camera, canvas);
controls.enableDamping = false;

// ---- colours ---------------------------------------------------------------------------
function srgb(r, g, b) {
  return new THREE.Color().setRGB(r, g, b, THREE.SRGBColorSpace);
}
// Blender's weight-paint ramp, as render.preview: 0 blue, cyan, green, yellow, 1 red
function heat(w) {
  const stops = [[0, 0, 1], [0, 1, 1], [0, 1, 0], [1, 1, 0], [1, 0, 0]];
  const x = Math.min(Math.max(w, 0), 1) * 4, i = Math.min(Math.floor(x), 3), f = x - i;
  const a = stops[i], b = stops[i + 1];
  return srgb(a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, a[2] + (b[2] - a[2]) * f);
}
function segmentColour(i) {
  return new THREE.Color().setHSL((i * 0.618034) % 1, 0.65, 0.55, THREE.SRGBColorSpace);
}
// landmarks as in render.preview: the subject's left red, right blue, midline green
function landmarkColour(name) {
  return name.startsWith('Lt.') ? 0xe03030 : name.startsWith('Rt.') ? 0x3060f0 : 0x30c040;
}

// ---- the plane rules (segment.planes' write_rules file) ---------------------------------
function makeRules(json) {
  const segIndex = new Map(json.segments.map((n, i) => [n, i]));
  const planes = json.planes.map((p) => ({
    name: p.name, point: new THREE.Vector3(...p.point), normal: new THREE.Vector3(...p.normal).normalize(),
    assign: p.assign || '', radius: p.radius || 0, only: p.only || [], fromFile: !!p.from_file,
    edited: false, initial: null,
  }));
  for (const p of planes) p.initial = { point: p.point.clone(), normal: p.normal.clone() };
  return { json, segIndex, planes, tree: json.tree };
}

// The segment of p by the tree (a test goes to `yes` on the plane's positive side, `no` also
// when no plane has that name), then the added planes (assign/radius/only), as segment.planes.
function classify(rules, byName, added, p) {
  const t = rules.tree;
  let i = 0, s = -1;
  for (let steps = 0; steps <= t.length; steps++) {
    const n = t[i];
    if (n.segment !== undefined) { s = rules.segIndex.get(n.segment); break; }
    let yes;
    if (n.test === 'x>=0') {
      yes = p.x >= 0;
    } else {
      const q = byName.get(n.plane);
      const d = q ? _d.subVectors(p, q.point).dot(q.normal) : -1;
      yes = n.ge ? d >= 0 : d > 0;
    }
    i = yes ? n.yes : n.no;
  }
  if (s === undefined || s < 0) throw new Error('the plane rules give no segment');
  for (const q of added) {
    if (_d.subVectors(p, q.point).dot(q.normal) <= 0) continue;
    if (q.radius > 0 && p.distanceTo(q.point) > q.radius) continue;
    if (q.only.length && !q.only.some((o) => rules.segIndex.get(o) === s)) continue;
    s = rules.segIndex.get(q.assign);
  }
  return s;
}
const _d = new THREE.Vector3();

function fmt(x) {
  return (Math.abs(x) < 5e-10 ? 0 : x).toFixed(9).replace(/0+$/, '').replace(/\.$/, '.0');
}

// ---- the state -------------------------------------------------------------------------
const S = {
  ready: false, error: null, gltf: null, mesh: null, bones: [], landmarks: [], joints: [],
  markers: [], vertexCount: 0, rest: null, scanColours: null, colour: null, mode: 'scan',
  rules: null, live: null, planeMeshes: new Map(), selected: null, mixer: null, action: null,
  clip: null, playing: false, follow: true, lastRoot: null, box: null, fallback: null,
};
window.hanimkit = {
  ready: false,
  error: null,
  info: () => ({
    webgl2: renderer.getContext() instanceof WebGL2RenderingContext,
    skinnedMeshes: countSkinned(),
    vertices: S.vertexCount,
    bones: S.bones.length,
    boneNames: S.bones.map((b) => b.name),
    landmarks: S.landmarks.map((l) => l.userData.landmark),
    animations: S.gltf ? S.gltf.animations.length : 0,
    duration: S.clip ? S.clip.duration : 0,
    rules: !!S.rules,
    segments: S.rules ? S.rules.json.segments : [],
    fallbackVertices: S.fallback ? S.fallback.count : null,
  }),
  screenPosition: (name) => screenPosition(name),
  tooltip: () => ($('hk-tip').style.display === 'none' ? '' : $('hk-tip').textContent),
  setColour: (mode, joint) => setColour(mode, joint),
  view: (name) => setView(name),
  setTime: (t) => setTime(t),
  play: (on) => setPlaying(on),
  rootPosition: () => rootBone().getWorldPosition(new THREE.Vector3()).toArray(),
  planes: () => (S.rules ? S.rules.planes.map((p) => ({
    name: p.name, point: p.point.toArray(), normal: p.normal.toArray(), assign: p.assign,
  })) : []),
  movePlane: (name, point, normal) => movePlane(name, point, normal),
  selectPlane: (name) => selectPlane(name),
  liveSegments: () => Array.from(liveSegments()),
  segmentCounts: () => segmentCounts(liveSegments()),
  overrideYaml: () => overrideYaml(),
  save: () => save(),
  pixels: () => pixelStats(),
};

function countSkinned() {
  let n = 0;
  if (S.gltf) S.gltf.scene.traverse((o) => { if (o.isSkinnedMesh) n++; });
  return n;
}

function fail(msg) {
  S.error = window.hanimkit.error = String(msg);
  $('hk-error').textContent = 'viewer: ' + msg;
  console.error('viewer: ' + msg);
}

// ---- loading ---------------------------------------------------------------------------
function load() {
  const glb = bytes('hk-data-glb');
  if (!glb) return fail('the page has no body');
  const rulesBytes = bytes('hk-data-rules');
  new GLTFLoader().parse(glb.buffer, '', (gltf) => {
    try {
      setup(gltf, rulesBytes ? JSON.parse(new TextDecoder().decode(rulesBytes)) : null);
      S.ready = window.hanimkit.ready = true;
    } catch (e) {
      fail(e && e.stack || e);
    }
  }, (e) => fail(e && e.message || e));
}

function setup(gltf, rulesJson) {
  S.gltf = gltf;
  scene.add(gltf.scene);
  gltf.scene.traverse((o) => {
    if (o.isSkinnedMesh && !S.mesh) S.mesh = o;
    if (o.userData && o.userData.hanim === 'site') S.landmarks.push(o);
  });
  if (!S.mesh) throw new Error('the glb has no skinned mesh (expected export.gltf output)');
  const g = S.mesh.geometry;
  S.vertexCount = g.attributes.position.count;
  S.bones = S.mesh.skeleton.bones;
  S.rest = g.attributes.position;
  const V = S.vertexCount;
  S.colour = new THREE.BufferAttribute(new Float32Array(3 * V), 3);
  S.scanColours = new Float32Array(3 * V);
  const c0 = g.attributes.color;
  for (let v = 0; v < V; v++)
    for (let k = 0; k < 3; k++)
      S.scanColours[3 * v + k] = c0 ? c0.getComponent(v, k) : 0.55;
  g.setAttribute('color', S.colour);
  S.mesh.material = new THREE.MeshStandardMaterial({ vertexColors: true, roughness: 0.85, metalness: 0 });

  // markers: landmarks on the skin, joints drawn over it; both move with the skeleton
  const lmGeo = new THREE.SphereGeometry(0.008, 12, 8), jGeo = new THREE.OctahedronGeometry(0.014);
  for (const l of S.landmarks) {
    const m = new THREE.Mesh(lmGeo, new THREE.MeshBasicMaterial({ color: landmarkColour(l.userData.landmark) }));
    m.userData.tip = () => {
      const p = l.getWorldPosition(new THREE.Vector3());
      return `${l.userData.landmark} (${l.name})\n${p.x.toFixed(3)} ${p.y.toFixed(3)} ${p.z.toFixed(3)} m`;
    };
    m.userData.kind = 'landmark';
    m.userData.name = l.userData.landmark;
    l.add(m);
    S.markers.push(m);
  }
  const jMat = new THREE.MeshBasicMaterial({ color: 0xffd020, depthTest: false, transparent: true });
  const bonePos = [];
  for (const b of S.bones) {
    const m = new THREE.Mesh(jGeo, jMat);
    m.renderOrder = 10;
    m.userData.tip = () => {
      const p = b.getWorldPosition(new THREE.Vector3());
      return `${b.name} (segment ${b.userData.segment || '?'})\n${p.x.toFixed(3)} ${p.y.toFixed(3)} ${p.z.toFixed(3)} m`;
    };
    m.userData.kind = 'joint';
    m.userData.name = b.name;
    b.add(m);
    S.markers.push(m);
    S.joints.push(m);
  }
  S.skeletonHelper = new THREE.SkeletonHelper(S.bones[0]);
  S.skeletonHelper.material.depthTest = false;
  S.skeletonHelper.material.vertexColors = false;
  S.skeletonHelper.material.color = new THREE.Color(0xffd020);
  S.skeletonHelper.renderOrder = 9;
  scene.add(S.skeletonHelper);

  // joints list for the weights mode
  const js = $('hk-joint');
  S.bones.forEach((b, i) => js.add(new Option(b.name, String(i))));
  js.value = String(Math.max(0, S.bones.findIndex((b) => b.name === 'l_shoulder')));

  // the weighting stage's fallback vertices (export.gltf: the primitive's
  // extras.fallback_vertices, and the attribute _HK_FALLBACK when there are any)
  const as = gltf.parser.associations.get(S.mesh) || {};
  const pj = gltf.parser.json.meshes[as.meshes ?? 0].primitives[as.primitives ?? 0];
  if (pj.extras && Number.isInteger(pj.extras.fallback_vertices)) {
    const fa = g.attributes._hk_fallback, flags = new Uint8Array(V);
    let n = 0;
    for (let v = 0; fa && v < V; v++) n += flags[v] = fa.getX(v) > 0.5 ? 1 : 0;
    if (n !== pj.extras.fallback_vertices)
      throw new Error(`the glb says ${pj.extras.fallback_vertices} fallback vertices, its _HK_FALLBACK attribute has ${n}`);
    S.fallback = { count: n, flags };
  } else {
    $('hk-colour').querySelector('option[value=fallback]').disabled = true;
  }

  g.computeBoundingBox();
  S.box = g.boundingBox.clone();
  if (rulesJson) {
    if (!Array.isArray(rulesJson.vertex_segment) || rulesJson.vertex_segment.length !== V)
      throw new Error(`the segmentation file has ${rulesJson.vertex_segment ? rulesJson.vertex_segment.length : 0} vertices, the body ${V}`);
    S.rules = makeRules(rulesJson);
    buildPlanes();
  }
  $('hk-editor').style.display = S.rules ? '' : 'none';
  if (!S.rules) $('hk-colour').querySelector('option[value=planes]').disabled = true;

  if (gltf.animations.length) {
    S.clip = gltf.animations[0];
    S.mixer = new THREE.AnimationMixer(gltf.scene);
    S.action = S.mixer.clipAction(S.clip);
  } else {
    $('hk-motion').style.display = 'none';
  }
  const ex = gltf.parser.json.asset.extras || {};
  $('hk-info').textContent = [
    `${V} vertices, ${g.index ? g.index.count / 3 : 0} triangles`,
    `${S.bones.length} joints (LOA ${ex.loa ?? '?'}), ${S.landmarks.length} landmarks`,
    S.clip ? `motion ${S.clip.duration.toFixed(2)} s` : 'no motion',
    S.fallback ? `fallback weights: ${S.fallback.count} vertices` : '',
    ex.source ? `source: ${ex.source}` : '',
  ].filter(Boolean).join('\n');
  setColour('scan');
  setView('front');
  wireUi();
  resize();
}

// ---- views, resize ---------------------------------------------------------------------
function setView(name) {
  const b = S.box, c = b.getCenter(new THREE.Vector3()), h = b.max.y - b.min.y;
  const dist = (h / 0.8) / 2 / Math.tan(THREE.MathUtils.degToRad(camera.fov / 2));
  const dir = name === 'side' ? new THREE.Vector3(1, 0, 0) : name === 'back' ? new THREE.Vector3(0, 0, -1)
    : new THREE.Vector3(0, 0, 1);
  const root = rootBone().getWorldPosition(new THREE.Vector3());
  const off = S.follow && S.playing ? root.clone().sub(restRoot()) : new THREE.Vector3();
  off.y = 0;
  controls.target.copy(c).add(off);
  camera.position.copy(controls.target).addScaledVector(dir, dist);
  camera.up.set(0, 1, 0);
  controls.update();
  S.lastRoot = root;
}
function rootBone() { return S.bones[0]; }
function restRoot() {
  const j = S.gltf.parser.json.nodes.find((n) => n.name === rootBone().name);
  const c = j && j.extras && j.extras.center;
  return c ? new THREE.Vector3(...c) : new THREE.Vector3();
}
function resize() {
  const w = window.innerWidth, h = window.innerHeight;
  renderer.setSize(w, h, false);
  canvas.style.width = w + 'px';
  canvas.style.height = h + 'px';
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);

// ---- colour modes ----------------------------------------------------------------------
function setColour(mode, joint) {
  const V = S.vertexCount, col = S.colour.array;
  S.mode = mode;
  $('hk-colour').value = mode;
  $('hk-joint-row').style.display = mode === 'weights' ? '' : 'none';
  for (const m of S.planeMeshes.values()) m.visible = mode === 'planes';
  if (mode !== 'planes') attachGizmo(null);
  if (mode === 'scan') {
    col.set(S.scanColours);
  } else if (mode === 'weights') {
    if (joint !== undefined) {
      const i = typeof joint === 'number' ? joint : S.bones.findIndex((b) => b.name === joint);
      if (i < 0) throw new Error(`no joint '${joint}'`);
      $('hk-joint').value = String(i);
    }
    const j = Number($('hk-joint').value);
    const si = S.mesh.geometry.attributes.skinIndex, sw = S.mesh.geometry.attributes.skinWeight;
    const c = new THREE.Color();
    for (let v = 0; v < V; v++) {
      let w = 0;
      for (let k = 0; k < si.itemSize; k++)
        if (si.getComponent(v, k) === j) w += sw.getComponent(v, k);
      c.copy(heat(w));
      col[3 * v] = c.r; col[3 * v + 1] = c.g; col[3 * v + 2] = c.b;
    }
  } else if (mode === 'fallback') {
    if (!S.fallback)
      throw new Error('the glb has no record of fallback weights (weights.heat, weights.geodesic, weights.linear or weights.rigid before export.gltf)');
    // as render.preview's colour: fallback, orange the vertices with fallback weights
    const hit = srgb(1, 120 / 255, 0), rest = srgb(150 / 255, 160 / 255, 175 / 255);
    for (let v = 0; v < V; v++) {
      const c = S.fallback.flags[v] ? hit : rest;
      col[3 * v] = c.r; col[3 * v + 1] = c.g; col[3 * v + 2] = c.b;
    }
  } else if (mode === 'segments' || mode === 'planes') {
    if (mode === 'planes') {
      if (!S.rules) throw new Error('the page has no segmentation rules (segmentation.json)');
      setPlaying(false);
      S.action && S.action.stop();
      S.mesh.skeleton.pose();
    }
    const seg = mode === 'planes' ? liveSegments() : storedSegments();
    for (let v = 0; v < V; v++) {
      const c = segmentColour(seg[v]);
      col[3 * v] = c.r; col[3 * v + 1] = c.g; col[3 * v + 2] = c.b;
    }
    if (mode === 'planes') showCounts(seg);
  }
  S.colour.needsUpdate = true;
}

// segment.planes' result; without the rules file, each vertex's largest weight's segment
function storedSegments() {
  if (S.rules) return S.rules.json.vertex_segment;
  const si = S.mesh.geometry.attributes.skinIndex, sw = S.mesh.geometry.attributes.skinWeight;
  const out = new Int32Array(S.vertexCount);
  for (let v = 0; v < S.vertexCount; v++) {
    let best = 0, bw = -1;
    for (let k = 0; k < si.itemSize; k++)
      if (sw.getComponent(v, k) > bw) { bw = sw.getComponent(v, k); best = si.getComponent(v, k); }
    out[v] = best;
  }
  return out;
}

function liveSegments() {
  if (!S.rules) return new Int32Array(0);
  if (S.live) return S.live;
  const byName = new Map(), added = [];
  for (const p of S.rules.planes) {
    if (p.assign) added.push(p);
    else if (!byName.has(p.name)) byName.set(p.name, p);
  }
  const out = new Int32Array(S.vertexCount), p = new THREE.Vector3();
  for (let v = 0; v < S.vertexCount; v++) {
    p.fromBufferAttribute(S.rest, v);
    out[v] = classify(S.rules, byName, added, p);
  }
  S.live = out;
  return out;
}

function segmentCounts(seg) {
  const names = S.rules ? S.rules.json.segments : [], out = {};
  for (const n of names) out[n] = 0;
  for (let v = 0; v < seg.length; v++) out[names[seg[v]]]++;
  return out;
}

function showCounts(seg) {
  const now = segmentCounts(seg), was = segmentCounts(S.rules.json.vertex_segment);
  $('hk-counts').textContent = 'vertices (live | segment.planes):\n' + Object.keys(now)
    .filter((n) => now[n] !== was[n]).map((n) => `${n}: ${now[n]} | ${was[n]}`).join('\n');
}

// ---- the plane editor ------------------------------------------------------------------
let gizmo = null;
function buildPlanes() {
  const sel = $('hk-plane');
  for (const p of S.rules.planes) {
    const big = /^(sacroiliac|vl5|vt10|vt1|vc7|skullbase|crotch|[lr]_armpit)$/.test(p.name) || p.assign;
    const size = big ? 0.42 : 0.22;
    const m = new THREE.Mesh(new THREE.PlaneGeometry(size, size),
      new THREE.MeshBasicMaterial({ color: p.assign ? 0xff60ff : 0x40d0ff, transparent: true,
        opacity: 0.28, side: THREE.DoubleSide, depthWrite: false }));
    m.add(new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), size * 0.35, 0xffffff));
    m.userData.plane = p;
    m.visible = false;
    placePlaneMesh(m);
    scene.add(m);
    S.planeMeshes.set(p, m);
    sel.add(new Option(p.assign ? `${p.name} (assign ${p.assign})` : p.name, p.name));
  }
  gizmo = new TransformControls(camera, canvas);
  gizmo.setSize(0.8);
  gizmo.addEventListener('dragging-changed', (e) => { controls.enabled = !e.value; });
  gizmo.addEventListener('objectChange', () => {
    const m = gizmo.object, p = m.userData.plane;
    p.point.copy(m.position);
    p.normal.set(0, 0, 1).applyQuaternion(m.quaternion).normalize();
    planeChanged(p);
  });
  scene.add(gizmo.getHelper());
}

function placePlaneMesh(m) {
  const p = m.userData.plane;
  m.position.copy(p.point);
  m.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), p.normal);
}

function planeByName(name) {
  const p = S.rules && S.rules.planes.find((q) => q.name === name);
  if (!p) throw new Error(`no plane '${name}'`);
  return p;
}

function attachGizmo(p) {
  if (!gizmo) return;
  if (p) gizmo.attach(S.planeMeshes.get(p));
  else gizmo.detach();
}

function selectPlane(name) {
  const p = planeByName(name);
  if (S.mode !== 'planes') setColour('planes');
  S.selected = p;
  $('hk-plane').value = p.name;
  for (const [q, m] of S.planeMeshes) m.material.opacity = q === p ? 0.5 : 0.22;
  attachGizmo(p);
  showPlane(p);
}

function showPlane(p) {
  const f = (v) => v.toArray().map((x) => x.toFixed(3)).join(' ');
  $('hk-plane-info').textContent = `${p.name}${p.edited ? ' (edited)' : ''}\npoint ${f(p.point)}\nnormal ${f(p.normal)}`;
}

function planeChanged(p) {
  p.edited = true;
  S.live = null;
  if (S.mode === 'planes') setColour('planes');
  showPlane(p);
}

function movePlane(name, point, normal) {
  const p = planeByName(name);
  if (point) p.point.set(...point);
  if (normal) p.normal.set(...normal).normalize();
  placePlaneMesh(S.planeMeshes.get(p));
  planeChanged(p);
  return { point: p.point.toArray(), normal: p.normal.toArray() };
}

// segment.planes' plane file (hk_planes_read_yaml): the edited planes and those that came
// from a plane file already (with their assign/radius/only)
function overrideYaml() {
  const lines = ['# hanimkit view: plane override for segment.planes (metres, H-Anim frame).',
    '# hanimkit run pipelines/paper.yaml ... -i planes=THIS_FILE', 'planes:'];
  for (const p of S.rules.planes) {
    if (!p.edited && !p.fromFile) continue;
    lines.push(`  - name: ${p.name}`);
    lines.push(`    point: [${p.point.toArray().map(fmt).join(', ')}]`);
    lines.push(`    normal: [${p.normal.toArray().map(fmt).join(', ')}]`);
    if (p.assign) {
      lines.push(`    assign: ${p.assign}`);
      if (p.radius > 0) lines.push(`    radius: ${fmt(p.radius)}`);
      if (p.only.length) lines.push(`    only: [${p.only.join(', ')}]`);
    }
  }
  if (lines.length === 3) lines[2] = 'planes: []';
  return lines.join('\n') + '\n';
}

function save() {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([overrideYaml()], { type: 'application/x-yaml' }));
  a.download = 'planes.yaml';
  document.body.appendChild(a);
  a.click();
  a.remove();
}

// ---- motion ----------------------------------------------------------------------------
function setPlaying(on) {
  if (!S.action) return;
  if (on && S.mode === 'planes') setColour('segments');
  S.playing = !!on;
  S.action.play();
  S.action.paused = !on;
  $('hk-play').textContent = on ? 'Pause' : 'Play';
}
function setTime(t) {
  if (!S.action) return;
  if (S.mode === 'planes') setColour('segments');
  S.action.play();
  S.action.paused = !S.playing;
  S.action.time = Math.min(Math.max(t, 0), S.clip.duration);
  S.mixer.update(0);
  followCamera();
  $('hk-slider').value = String(Math.round(S.action.time / S.clip.duration * 1000));
}
function followCamera() {
  const root = rootBone().getWorldPosition(new THREE.Vector3());
  if (S.follow && S.lastRoot) {
    const d = root.clone().sub(S.lastRoot);
    camera.position.add(d);
    controls.target.add(d);
  }
  S.lastRoot = root;
}

// ---- hover -----------------------------------------------------------------------------
const ray = new THREE.Raycaster(), mouse = new THREE.Vector2();
let hoverAt = null;
function hover() {
  if (!hoverAt) return;
  const { x, y } = hoverAt;
  hoverAt = null;
  const r = canvas.getBoundingClientRect();
  mouse.set(((x - r.left) / r.width) * 2 - 1, -((y - r.top) / r.height) * 2 + 1);
  ray.setFromCamera(mouse, camera);
  const shown = S.markers.filter((m) => m.visible && m.parent.visible && isShown(m));
  const hits = ray.intersectObjects(shown, false);
  // a landmark behind the body is hidden by it; joints are drawn over the skin
  let skin = Infinity;
  if (hits.some((h) => h.object.userData.kind === 'landmark')) {
    const sh = ray.intersectObject(S.mesh, false);
    if (sh.length) skin = sh[0].distance;
  }
  const hit = hits.find((h) => h.object.userData.kind === 'joint' || h.distance <= skin + 0.012);
  const tip = $('hk-tip');
  if (!hit) { tip.style.display = 'none'; return; }
  tip.textContent = hit.object.userData.tip();
  tip.style.left = (x + 14) + 'px';
  tip.style.top = (y + 10) + 'px';
  tip.style.display = 'block';
}
function isShown(m) {
  return m.userData.kind === 'landmark' ? $('hk-show-landmarks').checked : $('hk-show-joints').checked;
}
function screenPosition(name) {
  const m = S.markers.find((k) => k.userData.name === name);
  if (!m) throw new Error(`no landmark or joint '${name}'`);
  scene.updateMatrixWorld(true);
  const p = m.getWorldPosition(new THREE.Vector3()).project(camera);
  const r = canvas.getBoundingClientRect();
  return { x: r.left + (p.x + 1) / 2 * r.width, y: r.top + (1 - p.y) / 2 * r.height };
}

// ---- pixels (for the tests: what the canvas shows) ---------------------------------------
function pixelStats() {
  render();
  const gl = renderer.getContext(), w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
  const px = new Uint8Array(4 * w * h);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
  // the clear colour as the canvas holds it: a corner pixel (the view leaves a margin)
  const br = px[0], bgc = px[1], bb = px[2];
  let n = 0, x0 = w, x1 = -1, y0 = h, y1 = -1;
  for (let y = 0; y < h; y++)
    for (let x = 0; x < w; x++) {
      const i = 4 * (y * w + x);
      if (Math.abs(px[i] - br) + Math.abs(px[i + 1] - bgc) + Math.abs(px[i + 2] - bb) <= 6) continue;
      n++;
      const yt = h - 1 - y;
      x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, yt); y1 = Math.max(y1, yt);
    }
  return { width: w, height: h, background: [br, bgc, bb], count: n, box: [x0, x1, y0, y1] };
}

// ---- UI wiring and the loop --------------------------------------------------------------
function wireUi() {
  $('hk-front').onclick = () => setView('front');
  $('hk-side').onclick = () => setView('side');
  $('hk-back').onclick = () => setView('back');
  $('hk-show-landmarks').onchange = (e) => { for (const l of S.landmarks) l.visible = e.target.checked; };
  $('hk-show-joints').onchange = (e) => {
    for (const j of S.joints) j.visible = e.target.checked;
    S.skeletonHelper.visible = e.target.checked;
  };
  $('hk-colour').onchange = (e) => setColour(e.target.value);
  $('hk-joint').onchange = () => setColour('weights');
  $('hk-play').onclick = () => setPlaying(!S.playing);
  $('hk-slider').oninput = (e) => setTime(Number(e.target.value) / 1000 * S.clip.duration);
  $('hk-follow').onchange = (e) => { S.follow = e.target.checked; };
  $('hk-plane').onchange = (e) => selectPlane(e.target.value);
  $('hk-move').onclick = () => gizmo && gizmo.setMode('translate');
  $('hk-tilt').onclick = () => gizmo && gizmo.setMode('rotate');
  $('hk-reset').onclick = () => {
    const p = S.selected;
    if (!p) return;
    p.point.copy(p.initial.point);
    p.normal.copy(p.initial.normal);
    placePlaneMesh(S.planeMeshes.get(p));
    planeChanged(p);
    p.edited = false;
    showPlane(p);
  };
  $('hk-save').onclick = save;
  canvas.addEventListener('pointermove', (e) => { hoverAt = { x: e.clientX, y: e.clientY }; });
  canvas.addEventListener('click', (e) => {
    if (S.mode !== 'planes' || (gizmo && gizmo.dragging)) return;
    const r = canvas.getBoundingClientRect();
    mouse.set(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
    ray.setFromCamera(mouse, camera);
    const hit = ray.intersectObjects([...S.planeMeshes.values()], false)[0];
    if (hit) selectPlane(hit.object.userData.plane.name);
  });
}

const clock = new THREE.Clock();
function render() {
  renderer.render(scene, camera);
}
function frame() {
  const dt = clock.getDelta();
  if (S.mixer && S.playing) {
    S.mixer.update(dt);
    followCamera();
    $('hk-slider').value = String(Math.round(S.action.time / S.clip.duration * 1000));
  }
  if (S.action) $('hk-time').textContent = S.action.time.toFixed(2) + ' s';
  controls.update();
  hover();
  render();
  requestAnimationFrame(frame);
}

try {
  load();
  requestAnimationFrame(frame);
} catch (e) {
  fail(e && e.stack || e);
}
