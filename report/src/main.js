// Draws a marsupial run report from the JSON blob embedded in report.html (schema: docs/report.md).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import uPlot from 'uplot';
import uplotCss from 'uplot/dist/uPlot.min.css';

import { addStyle, element, runPage, table } from './dom.js';
import reportCss from './style.css';

const kBackground = 0xf4f5f7;

// What the page exposes for tests and scripts: the drawn canvases by name, and any failure.
const state = { ready: false, error: null, views: {}, graphs: {}, time: 0 };
window.marsupialReport = state;

// Points stored flat as [x0, y0, z0, x1, ...].
function pointCount(flat) {
  return flat ? Math.floor(flat.length / 3) : 0;
}

// Index of the last sample at or before t in a sorted time array.
function sampleBefore(times, t) {
  let lo = 0;
  let hi = times.length - 1;
  if (hi < 0 || t <= times[0]) return 0;
  if (t >= times[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid;
  }
  return lo;
}

// Position of a body at time t, linearly interpolated between its samples.
function positionAt(body, t, out) {
  const i = sampleBefore(body.t, t);
  const j = Math.min(i + 1, body.t.length - 1);
  const span = body.t[j] - body.t[i];
  const s = span > 0 ? Math.min(Math.max((t - body.t[i]) / span, 0), 1) : 0;
  const p = body.points;
  out.set(
    p[3 * i] + s * (p[3 * j] - p[3 * i]),
    p[3 * i + 1] + s * (p[3 * j + 1] - p[3 * i + 1]),
    p[3 * i + 2] + s * (p[3 * j + 2] - p[3 * i + 2]),
  );
  return out;
}

function lineFrom(flat, color, dashed) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(flat, 3));
  const material = dashed
    ? new THREE.LineDashedMaterial({ color, dashSize: 0.25, gapSize: 0.15 })
    : new THREE.LineBasicMaterial({ color });
  const line = new THREE.Line(geometry, material);
  if (dashed) line.computeLineDistances();
  return line;
}

// Occupied voxels near the path as one instanced mesh, shaded by height.
function voxelMesh(voxels) {
  const count = pointCount(voxels.ijk);
  const size = voxels.size;
  const geometry = new THREE.BoxGeometry(size, size, size);
  const material = new THREE.MeshLambertMaterial({ color: 0xffffff });
  const mesh = new THREE.InstancedMesh(geometry, material, count);
  const matrix = new THREE.Matrix4();
  const color = new THREE.Color();
  let zMin = Infinity;
  let zMax = -Infinity;
  for (let n = 0; n < count; ++n) {
    zMin = Math.min(zMin, voxels.ijk[3 * n + 2]);
    zMax = Math.max(zMax, voxels.ijk[3 * n + 2]);
  }
  const [ox, oy, oz] = voxels.origin;
  for (let n = 0; n < count; ++n) {
    const k = voxels.ijk[3 * n + 2];
    matrix.makeTranslation(
      ox + (voxels.ijk[3 * n] + 0.5) * size,
      oy + (voxels.ijk[3 * n + 1] + 0.5) * size,
      oz + (k + 0.5) * size,
    );
    mesh.setMatrixAt(n, matrix);
    const h = zMax > zMin ? (k - zMin) / (zMax - zMin) : 0.5;
    color.setHSL(0.6 - 0.6 * h, 0.35, 0.55);
    mesh.setColorAt(n, color);
  }
  mesh.instanceMatrix.needsUpdate = true;
  if (mesh.instanceColor) mesh.instanceColor.needsUpdate = true;
  return mesh;
}

function bodyMesh(body) {
  const size = body.size || 0.3;
  const geometry =
    body.shape === 'box'
      ? new THREE.BoxGeometry(size, size, size * 0.5)
      : new THREE.SphereGeometry(size * 0.5, 16, 12);
  return new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({ color: body.color }));
}

// The bounding box of everything that moves or was planned, which the cameras frame.
function sceneBounds(scene) {
  const box = new THREE.Box3();
  const v = new THREE.Vector3();
  const addFlat = (flat) => {
    for (let n = 0; n < pointCount(flat); ++n) box.expandByPoint(v.fromArray(flat, 3 * n));
  };
  for (const path of scene.paths || []) addFlat(path.points);
  for (const body of scene.bodies || []) addFlat(body.points);
  if (box.isEmpty()) box.set(new THREE.Vector3(-1, -1, 0), new THREE.Vector3(1, 1, 1));
  return box;
}

function timeRange(data) {
  let t0 = Infinity;
  let t1 = -Infinity;
  const scene = data.scene || {};
  const visit = (times) => {
    if (times && times.length) {
      t0 = Math.min(t0, times[0]);
      t1 = Math.max(t1, times[times.length - 1]);
    }
  };
  for (const body of scene.bodies || []) visit(body.t);
  if (scene.tether) visit(scene.tether.t);
  for (const graph of data.graphs || []) visit(graph.t);
  return Number.isFinite(t0) ? [t0, t1] : [0, 0];
}

// The 3D view and the top view share one scene; both redraw when the time changes.
function buildViews(data, root, timeListeners) {
  const sceneData = data.scene || {};
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(kBackground);
  scene.add(new THREE.AmbientLight(0xffffff, 0.8));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(0.4, -0.6, 1.0);
  scene.add(sun);

  const bounds = sceneBounds(sceneData);
  const center = bounds.getCenter(new THREE.Vector3());
  const extent = bounds.getSize(new THREE.Vector3());
  const radius = Math.max(extent.length() * 0.5, 1.0);

  const groundZ = sceneData.ground_z ?? bounds.min.z;
  const grid = new THREE.GridHelper(
    Math.ceil(radius * 3),
    Math.ceil(radius * 3),
    0xb0b4ba,
    0xd5d8dc,
  );
  grid.rotation.x = Math.PI / 2;
  grid.position.set(Math.round(center.x), Math.round(center.y), groundZ);
  scene.add(grid);

  if (sceneData.voxels && pointCount(sceneData.voxels.ijk) > 0) scene.add(voxelMesh(sceneData.voxels));
  for (const path of sceneData.paths || []) {
    if (pointCount(path.points) >= 2) scene.add(lineFrom(path.points, path.color, path.dashed));
  }
  for (const markers of sceneData.markers || []) {
    const count = pointCount(markers.points);
    const mesh = new THREE.InstancedMesh(
      new THREE.SphereGeometry((markers.size || 0.1) * 0.5, 10, 8),
      new THREE.MeshLambertMaterial({ color: markers.color }),
      count,
    );
    const matrix = new THREE.Matrix4();
    for (let n = 0; n < count; ++n) {
      const p = markers.points;
      mesh.setMatrixAt(n, matrix.makeTranslation(p[3 * n], p[3 * n + 1], p[3 * n + 2]));
    }
    scene.add(mesh);
  }
  if (sceneData.catenaries) {
    const segments = [];
    for (const curve of sceneData.catenaries.curves) {
      for (let n = 0; n + 1 < pointCount(curve); ++n) {
        segments.push(...curve.slice(3 * n, 3 * n + 6));
      }
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(segments, 3));
    const material = new THREE.LineBasicMaterial({
      color: sceneData.catenaries.color,
      transparent: true,
      opacity: 0.6,
    });
    scene.add(new THREE.LineSegments(geometry, material));
  }

  // The tether of the frame at or before the current time.
  let tether = null;
  const tetherData = sceneData.tether;
  if (tetherData && tetherData.t.length > 0) {
    const most = Math.max(...tetherData.frames.map(pointCount));
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * most), 3));
    tether = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: tetherData.color }));
    tether.frustumCulled = false;
    scene.add(tether);
  }
  const bodies = (sceneData.bodies || [])
    .filter((body) => body.t.length > 0)
    .map((body) => {
      const mesh = bodyMesh(body);
      scene.add(mesh);
      return { body, mesh };
    });

  const makeRenderer = (canvasId, width, height) => {
    const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(1);
    renderer.setSize(width, height);
    renderer.domElement.id = canvasId;
    return renderer;
  };
  const view = root.querySelector('#view3d-box');
  const top = root.querySelector('#viewtop-box');
  const width3d = Math.max(view.clientWidth, 320);
  const height3d = 520;
  const widthTop = Math.max(top.clientWidth, 240);
  const heightTop = 520;

  const renderer3d = makeRenderer('view3d', width3d, height3d);
  view.appendChild(renderer3d.domElement);
  const camera3d = new THREE.PerspectiveCamera(50, width3d / height3d, 0.05, radius * 50);
  camera3d.up.set(0, 0, 1);
  camera3d.position.set(center.x - radius * 0.9, center.y - radius * 1.2, center.z + radius * 0.8);
  const controls = new OrbitControls(camera3d, renderer3d.domElement);
  controls.target.copy(center);
  controls.update();

  const rendererTop = makeRenderer('viewtop', widthTop, heightTop);
  top.appendChild(rendererTop.domElement);
  const aspect = widthTop / heightTop;
  const half = Math.max(extent.x * 0.5 / aspect, extent.y * 0.5, 1.0) * 1.1;
  const cameraTop = new THREE.OrthographicCamera(-half * aspect, half * aspect, half, -half, 0.1, 1000);
  cameraTop.up.set(0, 1, 0);
  cameraTop.position.set(center.x, center.y, bounds.max.z + 50);
  cameraTop.lookAt(center.x, center.y, bounds.min.z);

  const render = () => {
    renderer3d.render(scene, camera3d);
    rendererTop.render(scene, cameraTop);
  };
  controls.addEventListener('change', render);

  const scratch = new THREE.Vector3();
  timeListeners.push((t) => {
    if (tether) {
      const frame = tetherData.frames[sampleBefore(tetherData.t, t)];
      const positions = tether.geometry.attributes.position;
      positions.array.set(frame);
      positions.needsUpdate = true;
      tether.geometry.setDrawRange(0, pointCount(frame));
    }
    for (const { body, mesh } of bodies) mesh.position.copy(positionAt(body, t, scratch));
    render();
  });

  state.views.view3d = renderer3d.domElement;
  state.views.viewtop = rendererTop.domElement;
}

// Draws a vertical line at the current time on a graph.
function timeCursorPlugin(getTime) {
  return {
    hooks: {
      draw: (u) => {
        const x = u.valToPos(getTime(), 'x', true);
        if (!Number.isFinite(x)) return;
        const ctx = u.ctx;
        ctx.save();
        ctx.strokeStyle = '#444';
        ctx.lineWidth = 1;
        ctx.setLineDash([4, 4]);
        ctx.beginPath();
        ctx.moveTo(x, u.bbox.top);
        ctx.lineTo(x, u.bbox.top + u.bbox.height);
        ctx.stroke();
        ctx.restore();
      },
    },
  };
}

function buildGraph(graph, container, getTime) {
  const box = element('div', { class: 'graph', id: `graph-${graph.id}` });
  box.appendChild(element('h3', { text: graph.title ? `${graph.id}: ${graph.title}` : graph.id }));
  container.appendChild(box);
  const series = [{ label: graph.x_label || 't [s]' }];
  const columns = [graph.t];
  for (const s of graph.series) {
    series.push({
      label: s.label,
      stroke: s.color,
      width: s.width || 1.5,
      dash: s.dash ? [6, 4] : undefined,
      spanGaps: false,
      points: { show: false },
    });
    columns.push(s.values.map((v) => (v === null || v === undefined ? null : v)));
  }
  for (const line of graph.hlines || []) {
    series.push({ label: line.label, stroke: line.color, width: 1, dash: [2, 3], points: { show: false } });
    columns.push(graph.t.map(() => line.value));
  }
  const width = Math.max(box.clientWidth - 8, 320);
  const plot = new uPlot(
    {
      width,
      height: 260,
      series,
      scales: { x: { time: false } },
      axes: [{ label: graph.x_label || 't [s]' }, { label: graph.y_label || '' }],
      plugins: [timeCursorPlugin(getTime)],
    },
    columns,
    box,
  );
  state.graphs[graph.id] = plot.ctx.canvas;
  return plot;
}

function buildTables(tables, container) {
  for (const t of tables || []) {
    container.appendChild(element('h3', { text: t.title }));
    container.appendChild(table(t.columns, t.rows, { class: 'metrics' }));
  }
}

function formatTime(t) {
  return `${t.toFixed(1)} s`;
}

function main() {
  addStyle(uplotCss);
  addStyle(reportCss);
  const data = JSON.parse(document.getElementById('marsupial-data').textContent);
  const root = document.getElementById('app');
  root.appendChild(element('h1', { text: data.title || 'marsupial run' }));
  if (data.verdict) {
    const verdict = element('section', { id: 'verdict', class: data.verdict.validated ? 'verdict ok' : 'verdict failed' });
    verdict.appendChild(element('h2', { text: data.verdict.text }));
    const reasons = element('ul', { class: 'reasons' });
    for (const reason of data.verdict.reasons || []) reasons.appendChild(element('li', { text: reason }));
    verdict.appendChild(reasons);
    root.appendChild(verdict);
  }
  if (data.subtitle) root.appendChild(element('p', { class: 'subtitle', text: data.subtitle }));
  if (data.status) {
    root.appendChild(
      element('p', { class: data.status.ok ? 'status ok' : 'status failed', text: data.status.text }),
    );
  }
  for (const note of data.notes || []) root.appendChild(element('p', { class: 'note', text: note }));

  const timeListeners = [];
  const [t0, t1] = timeRange(data);
  state.time = t1;

  if (data.scene) {
    const section = element('section', { id: 'pos_3D' });
    section.appendChild(element('h2', { text: 'pos_3D: paths, map and tether' }));
    const views = element('div', { class: 'views' }, [
      element('div', { class: 'view', id: 'view3d-box' }),
      element('div', { class: 'view top', id: 'viewtop-box' }),
    ]);
    section.appendChild(views);
    const slider = element('input', {
      type: 'range',
      id: 'time',
      min: String(t0),
      max: String(t1),
      step: String(Math.max((t1 - t0) / 2000, 1e-3)),
      value: String(t1),
    });
    const label = element('span', { class: 'time-label', text: formatTime(t1) });
    const play = element('button', { type: 'button', id: 'play', text: 'play' });
    section.appendChild(element('div', { class: 'timebar' }, [play, slider, label]));
    const legend = element('ul', { class: 'legend' });
    for (const item of data.scene.legend || []) {
      const swatch = element('span', { class: 'swatch' });
      swatch.style.background = item.color;
      legend.appendChild(element('li', {}, [swatch, element('span', { text: item.label })]));
    }
    section.appendChild(legend);
    if (data.scene.voxels && data.scene.voxels.note) {
      section.appendChild(element('p', { class: 'note', text: data.scene.voxels.note }));
    }
    root.appendChild(section);
    buildViews(data, root, timeListeners);

    const setTime = (t) => {
      state.time = t;
      label.textContent = formatTime(t);
      for (const listener of timeListeners) listener(t);
    };
    slider.addEventListener('input', () => setTime(Number(slider.value)));
    let playing = false;
    let last = 0;
    const step = (now) => {
      if (!playing) return;
      const speed = (t1 - t0) / 30;  // the whole run in 30 s
      const dt = last ? (now - last) / 1000 : 0;
      last = now;
      let t = state.time + dt * speed;
      if (t >= t1) {
        t = t1;
        playing = false;
        play.textContent = 'play';
      }
      slider.value = String(t);
      setTime(t);
      if (playing) requestAnimationFrame(step);
    };
    play.addEventListener('click', () => {
      playing = !playing;
      play.textContent = playing ? 'pause' : 'play';
      if (playing) {
        if (state.time >= t1) state.time = t0;
        last = 0;
        requestAnimationFrame(step);
      }
    });
  }

  if (data.graphs && data.graphs.length) {
    const section = element('section', { id: 'graphs' });
    section.appendChild(element('h2', { text: 'Graphs' }));
    const grid = element('div', { class: 'graphs' });
    section.appendChild(grid);
    root.appendChild(section);
    const plots = data.graphs.map((graph) => buildGraph(graph, grid, () => state.time));
    timeListeners.push(() => {
      for (const plot of plots) plot.redraw(false, false);
    });
  }

  if (data.tables && data.tables.length) {
    const section = element('section', { id: 'metrics' });
    section.appendChild(element('h2', { text: 'Metrics' }));
    buildTables(data.tables, section);
    root.appendChild(section);
  }

  for (const listener of timeListeners) listener(state.time);
  state.ready = true;
}

runPage(main, state, 'marsupial report:');
