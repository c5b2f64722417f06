// The asip 3D viewer: draws the page's data (the JSON of ViewerData in src/render/render_html.h)
// with three.js. World frame of the files: metres, z up, yaw from +x toward +y.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const data = JSON.parse(document.getElementById('asip-data').textContent);
const H = data.wall_height;
const [x0, y0, x1, y1] = data.bounds;
const centre = new THREE.Vector3((x0 + x1) / 2, (y0 + y1) / 2, 0);
const size = Math.max(x1 - x0, y1 - y0, H);
const colour = (name) => new THREE.Color(data.colours[name]);

// ---- Renderer, camera, controls -------------------------------------------------------------
THREE.Object3D.DEFAULT_UP.set(0, 0, 1);
const view = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ antialias: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.setSize(view.clientWidth, view.clientHeight);
view.appendChild(renderer.domElement);

const scene = new THREE.Scene();
scene.background = new THREE.Color('#eef0f3');
const camera = new THREE.PerspectiveCamera(40, view.clientWidth / view.clientHeight, 0.05,
                                           50 * size);
const controls = new OrbitControls(camera, renderer.domElement);
controls.enableDamping = true;
controls.screenSpacePanning = true;

// Puts the camera on the ray from the scene's centre along `dir`, as near as lets the whole
// scene fit in the picture (the part right of the legend), with a small margin.
function fit(dir) {
  const d = dir.clone().normalize();
  const corners = [];
  for (const x of [x0, x1]) for (const y of [y0, y1]) for (const z of [0, H]) {
    corners.push(new THREE.Vector3(x, y, z));
  }
  const fits = (dist) => {
    camera.position.copy(centre).addScaledVector(d, dist);
    camera.lookAt(centre);
    camera.updateMatrixWorld();
    return corners.every((c) => {
      const p = c.clone().project(camera);
      return p.z < 1 && Math.abs(p.y) <= 0.96 && p.x <= 0.97 && p.x >= fit.left;
    });
  };
  let lo = 0.1 * size, hi = 20 * size;
  for (let i = 0; i < 40; ++i) {
    const mid = 0.5 * (lo + hi);
    if (fits(mid)) hi = mid; else lo = mid;
  }
  fits(hi);
  controls.target.copy(centre);
  controls.update();
}
fit.left = -0.97;  // leftmost NDC x of the picture, set by layout()
const homeView = () => fit(new THREE.Vector3(-0.05, -1.05, 1.0));
const topView = () => fit(new THREE.Vector3(0, -1e-3, 1));
window.addEventListener('keydown', (e) => {
  if (e.key === 't' || e.key === 'T') topView();
  if (e.key === 'r' || e.key === 'R') homeView();
});

scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8a8a, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.4);
sun.position.set(-0.4, -0.7, 1.0);
scene.add(sun);

// Flat shading of the unlit coverage rectangles: a little darker the more a face turns away
// from the light, so that corners read in 3D while the colours stay those of the legend.
const light2 = new THREE.Vector2(-0.4, -0.7).normalize();
const shade = (nx, ny) => 0.82 + 0.18 * Math.abs(nx * light2.x + ny * light2.y);

// ---- Layers ---------------------------------------------------------------------------------
const layers = {};  // name -> THREE.Group, toggled from the legend

function group(name) {
  const g = new THREE.Group();
  g.name = name;
  scene.add(g);
  layers[name] = g;
  return g;
}

function shapeOf(points) {
  return new THREE.Shape(points.map(([x, y]) => new THREE.Vector2(x, y)));
}

function loop(points, z) {
  const pts = points.map(([x, y]) => new THREE.Vector3(x, y, z));
  pts.push(pts[0].clone());
  return pts;
}

// Floor (the free space) and the boundary's outline at floor and wall height.
{
  const g = group('floor');
  const floor = new THREE.Mesh(new THREE.ShapeGeometry(shapeOf(data.boundary)),
                               new THREE.MeshLambertMaterial({ color: '#f7f7f7' }));
  g.add(floor);
  const pen = new THREE.LineBasicMaterial({ color: '#333333' });
  for (const z of [0.002, H]) {
    g.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(loop(data.boundary, z)), pen));
  }
}

// Walls and footprints of the reference map, extruded to wall height.
{
  const g = group('walls');
  const fill = new THREE.MeshLambertMaterial({ color: colour('wall') });
  const edge = new THREE.LineBasicMaterial({ color: '#333333' });
  for (const outline of data.solids) {
    const geo = new THREE.ExtrudeGeometry(shapeOf(outline), { depth: H, bevelEnabled: false });
    g.add(new THREE.Mesh(geo, fill));
    g.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(loop(outline, H + 0.003)), edge));
  }
}

// Coverage rectangles (7 numbers each: a.x, a.y, b.x, b.y, z0, z1, state), facing the right
// of a -> b; only their front is drawn, so that near boundary walls do not hide the inside.
const stateColour = ['unseen', 'under_half', 'over_half', 'seen', 'target'].map(colour);
function quadMesh(flat, palette = stateColour) {
  const n = flat.length / 7;
  const pos = new Float32Array(n * 12), col = new Float32Array(n * 12);
  const index = new Uint32Array(n * 6);
  for (let i = 0; i < n; ++i) {
    const [ax, ay, bx, by, z0, z1, s] = flat.slice(7 * i, 7 * i + 7);
    pos.set([ax, ay, z0, bx, by, z0, bx, by, z1, ax, ay, z1], 12 * i);
    const len = Math.hypot(bx - ax, by - ay) || 1;
    const f = shade((by - ay) / len, -(bx - ax) / len);
    const c = palette[s];
    for (let k = 0; k < 4; ++k) col.set([c.r * f, c.g * f, c.b * f], 12 * i + 3 * k);
    index.set([4 * i, 4 * i + 1, 4 * i + 2, 4 * i, 4 * i + 2, 4 * i + 3], 6 * i);
  }
  const geo = new THREE.BufferGeometry();
  geo.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  geo.setAttribute('color', new THREE.BufferAttribute(col, 3));
  geo.setIndex(new THREE.BufferAttribute(index, 1));
  return new THREE.Mesh(geo, new THREE.MeshBasicMaterial({ vertexColors: true }));
}
group('cells').add(quadMesh(data.cell_quads));
group('columns').add(quadMesh(data.column_quads));
layers.columns.visible = false;
// The GSD layer (a plan or run only): cells coloured by the band of their best view's GSD.
if (data.gsd) {
  group('gsd').add(quadMesh(data.gsd_quads, data.gsd.colours.map((c) => new THREE.Color(c))));
  layers.gsd.visible = data.gsd.shown;
  if (data.gsd.shown) layers.cells.visible = false;
}

// Hidden obstacles: translucent boxes with dashed-looking edges.
if (data.obstacles.length > 0) {
  const g = group('obstacles');
  const fill = new THREE.MeshLambertMaterial({ color: colour('obstacle'), transparent: true,
                                               opacity: 0.5, depthWrite: false });
  const edge = new THREE.LineBasicMaterial({ color: colour('obstacle_edge') });
  for (const [ax, ay, az, bx, by, bz] of data.obstacles) {
    const box = new THREE.BoxGeometry(bx - ax, by - ay, bz - az);
    box.translate((ax + bx) / 2, (ay + by) / 2, (az + bz) / 2);
    g.add(new THREE.Mesh(box, fill));
    g.add(new THREE.LineSegments(new THREE.EdgesGeometry(box), edge));
  }
}

// A polyline (flat x, y, z) as a chain of thin cylinders, so that it stays visible from afar.
function tube(flat, radius, material) {
  const n = flat.length / 3 - 1;
  const mesh = new THREE.InstancedMesh(new THREE.CylinderGeometry(radius, radius, 1, 6, 1, true),
                                       material, Math.max(n, 1));
  const a = new THREE.Vector3(), b = new THREE.Vector3(), m = new THREE.Matrix4();
  const q = new THREE.Quaternion(), y = new THREE.Vector3(0, 1, 0);
  let used = 0;
  for (let i = 0; i < n; ++i) {
    a.fromArray(flat, 3 * i);
    b.fromArray(flat, 3 * i + 3);
    const d = b.clone().sub(a);
    const len = d.length();
    if (len < 1e-6) continue;
    q.setFromUnitVectors(y, d.divideScalar(len));
    m.compose(a.clone().add(b).multiplyScalar(0.5), q, new THREE.Vector3(1, len, 1));
    mesh.setMatrixAt(used++, m);
  }
  mesh.count = used;
  return mesh;
}

// The inspection's layers (asip inspect): the reconstruction (flat positions, per-vertex red
// flags, triangle indices) and the fused defects as polylines that a click describes. With a
// reconstruction the coverage and the walls start hidden, as they lie on the same surfaces.
if (data.reconstruction) {
  const r = data.reconstruction;
  const n = r.positions.length / 3;
  const col = new Float32Array(3 * n);
  const grey = new THREE.Color('#b4b4b4'), red = new THREE.Color('#dc1e1e');
  for (let i = 0; i < n; ++i) (r.red[i] ? red : grey).toArray(col, 3 * i);
  const geo = new THREE.BufferGeometry();
  geo.setAttribute('position', new THREE.BufferAttribute(new Float32Array(r.positions), 3));
  geo.setAttribute('color', new THREE.BufferAttribute(col, 3));
  geo.setIndex(new THREE.BufferAttribute(new Uint32Array(r.triangles), 1));
  geo.computeVertexNormals();
  group('reconstruction').add(new THREE.Mesh(geo, new THREE.MeshLambertMaterial(
      { vertexColors: true, side: THREE.DoubleSide })));
  for (const name of ['cells', 'columns', 'gsd', 'walls']) {
    if (layers[name]) layers[name].visible = false;
  }
}
const defectMeshes = [];
if (data.defects && data.defects.length > 0) {
  const g = group('defects');
  const material = new THREE.MeshBasicMaterial({ color: '#dc1e1e' });
  for (const d of data.defects) {
    if (d.points.length < 6) continue;
    const mesh = tube(d.points, 0.02, material);
    mesh.userData.defect = d;
    g.add(mesh);
    defectMeshes.push(mesh);
  }
}

const flown = data.trajectory.length > 0;
if (data.path.length >= 6) {
  const g = group('path');
  if (flown) {  // the plan under a flight: a thin dashed line, as in the top-view figure
    const line = new THREE.Line(
        new THREE.BufferGeometry().setAttribute(
            'position', new THREE.BufferAttribute(new Float32Array(data.path), 3)),
        new THREE.LineDashedMaterial({ color: colour('planned_flown'), dashSize: 0.25,
                                       gapSize: 0.15 }));
    line.computeLineDistances();
    g.add(line);
  } else {
    g.add(tube(data.path, 0.035, new THREE.MeshBasicMaterial({ color: colour('trajectory') })));
  }
}
if (flown && data.trajectory.length >= 6) {
  group('trajectory').add(
      tube(data.trajectory, 0.04, new THREE.MeshBasicMaterial({ color: colour('trajectory') })));
}

// Viewpoints: a dot and the camera's frustum (HFOV x VFOV) drawn to frustum_depth_m.
if (data.viewpoints.length > 0) {
  const g = group('viewpoints');
  const d = data.frustum_depth_m;
  const th = Math.tan((data.camera.hfov_deg * Math.PI) / 360);
  const tv = Math.tan((data.camera.vfov_deg * Math.PI) / 360);
  const n = data.viewpoints.length / 5;
  const seg = new Float32Array(n * 16 * 3);
  const dots = new THREE.InstancedMesh(new THREE.SphereGeometry(0.05, 8, 6),
                                       new THREE.MeshBasicMaterial({ color: colour('viewpoint') }), n);
  const m = new THREE.Matrix4();
  for (let i = 0; i < n; ++i) {
    const [px, py, pz, yaw, pitch] = data.viewpoints.slice(5 * i, 5 * i + 5);
    const p = new THREE.Vector3(px, py, pz);
    const f = new THREE.Vector3(Math.cos(yaw) * Math.cos(pitch), Math.sin(yaw) * Math.cos(pitch),
                                Math.sin(pitch));
    const r = new THREE.Vector3(Math.sin(yaw), -Math.cos(yaw), 0);
    const u = new THREE.Vector3().crossVectors(r, f);
    const corner = (sh, sv) => p.clone().addScaledVector(f, d).addScaledVector(r, sh * th * d)
                                   .addScaledVector(u, sv * tv * d);
    const c = [corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1)];
    const lines = [p, c[0], p, c[1], p, c[2], p, c[3], c[0], c[1], c[1], c[2], c[2], c[3], c[3], c[0]];
    lines.forEach((v, k) => v.toArray(seg, 48 * i + 3 * k));
    dots.setMatrixAt(i, m.makeTranslation(px, py, pz));
  }
  const geo = new THREE.BufferGeometry();
  geo.setAttribute('position', new THREE.BufferAttribute(seg, 3));
  g.add(new THREE.LineSegments(geo, new THREE.LineBasicMaterial({ color: colour('viewpoint') })));
  g.add(dots);
}

// Take-off: a black ball above a mark on the floor.
{
  const g = group('start');
  const [sx, sy, sz] = data.start;
  const ball = new THREE.Mesh(new THREE.SphereGeometry(0.1, 16, 12),
                              new THREE.MeshBasicMaterial({ color: '#000000' }));
  ball.position.set(sx, sy, sz);
  g.add(ball);
  g.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(
                           [new THREE.Vector3(sx, sy, 0), new THREE.Vector3(sx, sy, sz)]),
                       new THREE.LineBasicMaterial({ color: '#000000' })));
}

// ---- Legend with layer toggles, and the metrics ---------------------------------------------
const entries = document.getElementById('entries');
function entry(text, swatch, layerNames, options = {}) {
  const label = document.createElement('label');
  if (options.sub) label.className = 'sub';
  if (layerNames.length > 0) {
    const box = document.createElement('input');
    box.type = options.radio ? 'radio' : 'checkbox';
    if (options.radio) box.name = options.radio;
    box.checked = layerNames.every((n) => layers[n].visible);
    box.addEventListener('change', () => {
      if (options.radio) {
        for (const n of options.others) layers[n].visible = false;
      }
      for (const n of layerNames) layers[n].visible = box.checked;
    });
    label.appendChild(box);
  }
  if (swatch) {
    const s = document.createElement('span');
    s.className = 'swatch ' + (swatch.kind || '');
    s.style.background = swatch.fill || 'none';
    if (swatch.border) s.style.borderColor = swatch.border;
    label.appendChild(s);
  }
  label.appendChild(document.createTextNode(text));
  entries.appendChild(label);
  return label;
}
const css = (name) => data.colours[name];

entry('walls (reference map)', { fill: css('wall') }, ['walls']);
if (data.input === 'scene') {
  entry('target face (to inspect)', { fill: css('target') }, ['cells']);
} else {
  const both = { radio: 'coverage', others: data.gsd ? ['cells', 'columns', 'gsd'] : ['cells', 'columns'] };
  entry('coverage per cell', null, ['cells'], both);
  entry('target cell, seen', { fill: css('seen') }, [], { sub: true });
  entry('target cell, unseen', { fill: css('unseen') }, [], { sub: true });
  entry('coverage per column (as the top view)', null, ['columns'], both);
  entry('partly seen (over half)', { fill: css('over_half') }, [], { sub: true });
  entry('partly seen (under half)', { fill: css('under_half') }, [], { sub: true });
  if (data.gsd) {
    entry(`GSD of the best view (reference ${data.gsd.reference_mm} mm/px)`, null, ['gsd'], both);
    data.gsd.labels.forEach((text, b) => {
      entry(text, { fill: data.gsd.colours[b] }, [], { sub: true });
    });
  }
}
if (layers.obstacles) {
  entry('hidden obstacle (not in map)', { fill: css('obstacle'), border: css('obstacle_edge'),
                                          kind: 'box' }, ['obstacles']);
}
if (layers.viewpoints) {
  entry('viewpoints and camera frustums', { fill: css('viewpoint'), kind: 'line' }, ['viewpoints']);
}
if (layers.path) {
  entry('planned path', { fill: css(flown ? 'planned_flown' : 'trajectory'),
                                                   kind: 'line' }, ['path']);
}
if (layers.trajectory) {
  entry('flown trajectory', { fill: css('trajectory'), kind: 'line' }, ['trajectory']);
}
entry('start', { fill: '#000000', kind: 'line' }, ['start']);
if (layers.reconstruction) {
  entry('reconstruction (LiDAR, Poisson mesh)', { fill: '#b4b4b4' }, ['reconstruction']);
}
if (layers.defects) {
  entry('defects found (click one)', { fill: '#dc1e1e', kind: 'line' }, ['defects']);
}

// A click on a defect shows its figures under the legend's entries.
const info = document.createElement('div');
info.id = 'defect-info';
info.style.marginTop = '6px';
entries.after(info);
function describe(d) {
  info.textContent = `defect ${d.id}: ${d.length_m.toFixed(3)} m long, ` +
                     `${d.width_mm.toFixed(2)} mm wide, confidence ${d.confidence.toFixed(3)}, ` +
                     `frames ${d.frames.join(', ')}`;
}
window.ASIP_DESCRIBE = (id) => {
  const d = (data.defects || []).find((x) => x.id === id);
  if (d) describe(d);
  return info.textContent;
};
{
  const ray = new THREE.Raycaster(), ndc = new THREE.Vector2();
  let down = null;
  renderer.domElement.addEventListener('pointerdown', (e) => { down = [e.clientX, e.clientY]; });
  renderer.domElement.addEventListener('pointerup', (e) => {
    if (!down || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4) return;  // a drag
    const box = renderer.domElement.getBoundingClientRect();
    ndc.set(((e.clientX - box.left) / box.width) * 2 - 1,
            -((e.clientY - box.top) / box.height) * 2 + 1);
    ray.setFromCamera(ndc, camera);
    const hits = layers.defects && layers.defects.visible ? ray.intersectObjects(defectMeshes) : [];
    if (hits.length > 0) describe(hits[0].object.userData.defect);
  });
}

const metrics = document.getElementById('metrics');
for (const line of data.metrics) {
  const div = document.createElement('div');
  div.textContent = line;
  metrics.appendChild(div);
}
const counts = document.createElement('div');
counts.style.color = '#666';
counts.textContent = `${data.counts.target_cells} target cells drawn as ` +
                     `${data.counts.cell_quads} rectangles; three.js ${data.three}`;
metrics.appendChild(counts);

// ---- Drawing --------------------------------------------------------------------------------
// The picture is centred in the part of the window right of the legend when there is room.
function layout() {
  const w = view.clientWidth, h = view.clientHeight;
  const legend = document.getElementById('legend').offsetWidth + 12;
  camera.aspect = w / h;
  if (w > 2.5 * legend) {
    camera.setViewOffset(w, h, -legend / 2, 0, w, h);
    fit.left = -1 + (2 * legend) / w + 0.03;
  } else {
    camera.clearViewOffset();
    fit.left = -0.97;
  }
  camera.updateProjectionMatrix();
  renderer.setSize(w, h);
}
layout();
homeView();
window.addEventListener('resize', layout);

let frames = 0;
function frame() {
  controls.update();
  renderer.render(scene, camera);
  if (frames++ === 0) {
    window.ASIP_VIEWER = { counts: data.counts, triangles: renderer.info.render.triangles,
                           layers: Object.keys(layers) };
    window.ASIP_READY = true;
  }
  requestAnimationFrame(frame);
}
requestAnimationFrame(frame);
