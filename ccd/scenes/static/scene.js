// The one canvas component of the course's live scenes (ccd.scenes).
// One entry of MODES per drawing mode: its backdrop (drawn once, cached) and its frame
// drawing. The colours are the course's palette, sent by the kernel in config.colours
// (ccd.palette.scene_colours), and every word the scene writes comes from the kernel too,
// in the notebook's language: the hint lines in config.texts (ccd.scenes.base.scene_texts),
// the readouts, the banner and the race's rows in each frame. This file holds no colour
// and no sentence of its own.
// Frames arrive as custom messages and are drawn at the next animation frame, at most
// one per frame (frames that arrive together are drawn in turn, QUEUED at most, the older
// ones dropped: a frame, the answer to an input too, is drawn at most a frame late). Each
// input says the number of the last frame received (got), so that the kernel does not pile
// up frames the page cannot draw yet. The page moves the target itself: a key, a slider
// drag or a pointer drag moves it in the next animation frame, and goes to the kernel
// numbered; each frame says which of this view's inputs it answers (frame.inputs[id]),
// and the target drawn is the kernel's, moved by the inputs not answered yet (the same
// moves as the kernel's, config.keys: never a jump back, never a double move). The
// sliders show the target drawn, once the kernel has answered the input (or
// SLIDERS_LATE_MS after the draw that ran ahead). Each view beats every 5 s so the kernel
// knows it lives. Orbiting the 3D view is done here only: it never waits for the kernel.

const KEYS = {
  ArrowLeft: "left", ArrowRight: "right", ArrowUp: "up", ArrowDown: "down",
  v: "v", V: "v", b: "b", B: "b",
};
// The kinds of scene the keys drive (ccd.scenes.base.KEYED_KINDS).
const KEYED = ["chain2d", "chain3d", "race", "limits"];
// Each beat turns the kernel busy then idle, and, in a JupyterLab started without the
// course's settings (jupyter lab, not python -m ccd lab), JupyterLab fetches its busy
// favicon: a slow beat keeps a resting page cheap. The kernel counts a view silent for
// 12 s (two beats missed) as gone (canvas.py VIEW_SILENCE).
const BEAT_MS = 5000;
const READOUT_HZ = 12; // readout text changes per second, at most (the last one always shown)
const FONT = '"DejaVu Sans", "Helvetica Neue", Arial, sans-serif';

// ------------------------------------------------------------------ helpers
function makeElement(tag, className, parent) {
  const element = document.createElement(tag);
  if (className) element.className = className;
  if (parent) parent.appendChild(element);
  return element;
}

function label(ctx, base, sub, x, y, colour, size = 16) {
  ctx.fillStyle = colour;
  ctx.font = `italic ${size}px ${FONT}`;
  ctx.textAlign = "left";
  ctx.textBaseline = "middle";
  ctx.fillText(base, x, y);
  if (sub === undefined || sub === null || sub === "") return;
  const width = ctx.measureText(base).width;
  ctx.font = `${Math.round(size * 0.7)}px ${FONT}`;
  ctx.fillText(String(sub), x + width + 1, y + size * 0.3);
}

function pointName(i, n) {
  return i === n ? ["e", ""] : ["q", String(i)];
}

// Where each label goes: of eight places around its point (a box beside the point's
// marker, right, up-right, down-right, up, down, left ...), the one that overlaps no label
// placed before it (nor the axes' O), covers no other point and no bar, is nearer its own
// point than any other, and stays on the canvas (as the figures do,
// ccd/drawing_labels.py). The target's label is
// placed first, then e's, then the joints': once e reaches t, their labels sit side by
// side, never on top of each other. Each label is {base, sub, colour, size, at: [x, y],
// radius: its marker's}; the boxes come back as {name, left, top, width, height}.
const LABEL_DIRECTIONS = [[1, 1], [1, -1], [1, 0], [-1, 1], [-1, -1], [-1, 0], [0, 1], [0, -1]];
const LABEL_GAP = 4;  // px between a marker and its label

// A label's size depends on its text and size only: measured once per page (setting the
// font and measuring it at each frame cost about a tenth of a draw's CPU).
const LABEL_SIZES = new Map();

function labelSize(ctx, item) {
  const key = `${item.size}|${item.base}|${item.sub || ""}`;
  let size = LABEL_SIZES.get(key);
  if (!size) {
    ctx.font = `italic ${item.size}px ${FONT}`;
    let width = ctx.measureText(item.base).width;
    if (item.sub) {
      ctx.font = `${Math.round(item.size * 0.7)}px ${FONT}`;
      width += 1 + ctx.measureText(String(item.sub)).width;
    }
    size = [Math.ceil(width) + 2, Math.ceil(item.size * 1.3)];
    LABEL_SIZES.set(key, size);
  }
  return size;
}

function overlap(a, b) {
  const w = Math.min(a.left + a.width, b.left + b.width) - Math.max(a.left, b.left);
  const h = Math.min(a.top + a.height, b.top + b.height) - Math.max(a.top, b.top);
  return w > 0 && h > 0 ? w * h : 0;
}

function boxAround(item, [ux, uy], [width, height]) {
  const reach = item.radius + LABEL_GAP;
  const cx = item.at[0] + ux * (reach + width / 2), cy = item.at[1] + uy * (reach + height / 2);
  return { name: item.base + (item.sub || ""), left: cx - width / 2, top: cy - height / 2,
    width, height };
}

// True when the bar from a to b (about `half` px on each side of its axis) crosses `box`:
// one of 17 points along it falls in the box widened by `half` (none can when the bar's
// own bounding box misses that widened box, as it does for most boxes tried).
function crosses(box, a, b, half) {
  const left = box.left - half, right = box.left + box.width + half;
  const top = box.top - half, bottom = box.top + box.height + half;
  if (Math.max(a[0], b[0]) <= left || Math.min(a[0], b[0]) >= right
      || Math.max(a[1], b[1]) <= top || Math.min(a[1], b[1]) >= bottom) return false;
  for (let k = 0; k <= 16; k++) {
    const x = a[0] + ((b[0] - a[0]) * k) / 16, y = a[1] + ((b[1] - a[1]) * k) / 16;
    if (x > left && x < right && y > top && y < bottom) return true;
  }
  return false;
}

function boxCost(box, k, item, placed, items, pen, bars) {
  const centre = [box.left + box.width / 2, box.top + box.height / 2];
  const mine = Math.hypot(centre[0] - item.at[0], centre[1] - item.at[1]);
  let cost = k;
  for (const other of placed) cost += 1e4 * overlap(box, other) / (box.width * box.height);
  for (const [a, b] of bars) if (crosses(box, a, b, 4)) cost += 30;
  for (const other of items) {
    if (other === item) continue;
    const r = other.radius;
    const marker = { left: other.at[0] - r, top: other.at[1] - r, width: 2 * r, height: 2 * r };
    if (overlap(box, marker) > 0) cost += 40;
    if (Math.hypot(centre[0] - other.at[0], centre[1] - other.at[1]) < mine) cost += 2.5;
  }
  const outside = box.left < 0 || box.top < 0 || box.left + box.width > pen.width
    || box.top + box.height > pen.height;
  return cost + (outside ? 1e3 : 0);
}

// `fixed`: boxes already written on the canvas (the axes' O); `bars`: the chain's bars.
function placeLabels(pen, items, fixed, bars) {
  const placed = [...fixed];
  for (const item of items) {
    const size = labelSize(pen.ctx, item);
    let best = null, bestCost = Infinity;
    LABEL_DIRECTIONS.forEach((direction, k) => {
      const box = boxAround(item, direction, size);
      const cost = boxCost(box, k, item, placed, items, pen, bars);
      if (cost < bestCost) { bestCost = cost; best = box; }
    });
    placed.push(best);
    label(pen.ctx, item.base, item.sub, best.left + 1, best.top + best.height / 2, item.colour,
      item.size);
  }
  return placed.slice(fixed.length);
}

// The labels of a chain (screen points q_0 … e, markers of `radii` px) and of its target
// (at `target`, a marker of `targetRadius` px), t first and e next; `fixed` as above.
function chainLabels(pen, screen, radii, target, targetRadius, fixed = []) {
  const { c } = pen;
  const n = screen.length - 1;
  const items = screen.map((at, i) => {
    const [base, sub] = pointName(i, n);
    return { base, sub, at, radius: radii[i], size: 16, colour: i === n ? c.effector_edge : c.text };
  });
  const first = target ? [{ base: "t", sub: "", at: target, radius: targetRadius, size: 17,
    colour: c.target }] : [];
  const bars = screen.slice(1).map((p, i) => [screen[i], p]);
  return placeLabels(pen, first.concat([items[n]], items.slice(0, n)), fixed, bars);
}

function disc(ctx, x, y, r, fill, edge, width = 2) {
  ctx.beginPath();
  ctx.arc(x, y, r, 0, 2 * Math.PI);
  ctx.fillStyle = fill;
  ctx.fill();
  if (edge) { ctx.lineWidth = width; ctx.strokeStyle = edge; ctx.stroke(); }
}

function segment(ctx, a, b, colour, width, cap = "round") {
  ctx.beginPath();
  ctx.moveTo(a[0], a[1]);
  ctx.lineTo(b[0], b[1]);
  ctx.strokeStyle = colour;
  ctx.lineWidth = width;
  ctx.lineCap = cap;
  ctx.stroke();
}

function arrow(ctx, a, b, colour, width = 1.5) {
  segment(ctx, a, b, colour, width, "butt");
  const angle = Math.atan2(b[1] - a[1], b[0] - a[0]);
  ctx.beginPath();
  ctx.moveTo(b[0], b[1]);
  ctx.lineTo(b[0] - 10 * Math.cos(angle - 0.4), b[1] - 10 * Math.sin(angle - 0.4));
  ctx.lineTo(b[0] - 10 * Math.cos(angle + 0.4), b[1] - 10 * Math.sin(angle + 0.4));
  ctx.closePath();
  ctx.fillStyle = colour;
  ctx.fill();
}

// Draw with `alpha` (a tint of a palette colour), then back to opaque.
function faint(ctx, alpha, draw) {
  ctx.globalAlpha = alpha;
  draw();
  ctx.globalAlpha = 1;
}

// ---------------------------------------------------------------- 2D view
function plane(pen, extent) {
  const scale = Math.min(pen.width, pen.height) / (2 * extent);
  return {
    scale,
    toScreen: (p) => [pen.width / 2 + p[0] * scale, pen.height / 2 - p[1] * scale],
  };
}

function drawGrid2d(pen, view, extent) {
  const { ctx, c, width, height } = pen;
  const step = extent > 3 ? 1 : 0.5;
  for (let v = -Math.ceil(extent * 2) * step; v <= extent * 2; v += step) {
    const [sx] = view.toScreen([v, 0]);
    const [, sy] = view.toScreen([0, v]);
    segment(ctx, [sx, 0], [sx, height], c.grid, 1, "butt");
    segment(ctx, [0, sy], [width, sy], c.grid, 1, "butt");
  }
  const o = view.toScreen([0, 0]);
  arrow(ctx, [12, o[1]], [width - 12, o[1]], c.axis);
  arrow(ctx, [o[0], height - 12], [o[0], 12], c.axis);
  label(ctx, "x", "", width - 24, o[1] + 16, c.axis, 15);
  label(ctx, "y", "", o[0] + 10, 20, c.axis, 15);
  label(ctx, "O", "", o[0] - 20, o[1] + 16, c.axis, 15);
}

function planeBackdrop(pen) {
  const { ctx, c, config } = pen;
  const extent = config.extent || 3;
  const view = plane(pen, extent);
  drawGrid2d(pen, view, extent);
  if (!config.reach) return;
  const o = view.toScreen([0, 0]);
  ctx.setLineDash([6, 6]);
  ctx.beginPath();
  ctx.arc(o[0], o[1], config.reach * view.scale, 0, 2 * Math.PI);
  ctx.strokeStyle = c.reach;
  ctx.lineWidth = 1.5;
  ctx.stroke();
  ctx.setLineDash([]);
}

function drawTarget2d(pen, s) {
  const { ctx, c } = pen;
  const h = TARGET_HALF;
  ctx.fillStyle = c.target;
  faint(ctx, 0.15, () => ctx.fillRect(s[0] - h, s[1] - h, 2 * h, 2 * h));
  ctx.lineWidth = 2.5;
  ctx.strokeStyle = c.target;
  ctx.strokeRect(s[0] - h, s[1] - h, 2 * h, 2 * h);
}
const TARGET_HALF = 11;  // px: half the side of the target's square, in 2D

function drawChain2d(pen, screen, target) {
  const { ctx, c } = pen;
  const n = screen.length - 1;
  for (let i = 0; i < n; i++) segment(ctx, screen[i], screen[i + 1], c.bar_edge, 13);
  for (let i = 0; i < n; i++) segment(ctx, screen[i], screen[i + 1], c.bar, 9);
  for (let i = 1; i < n; i++) disc(ctx, screen[i][0], screen[i][1], 7, c.joint_face, c.bar_edge, 2.5);
  const r = screen[0];
  ctx.fillStyle = c.root;
  ctx.fillRect(r[0] - 9, r[1] - 9, 18, 18);
  disc(ctx, r[0], r[1], 5, c.joint_face);
  disc(ctx, screen[n][0], screen[n][1], 8, c.effector, c.effector_edge, 2);
  const radii = screen.map((_, i) => (i === 0 ? 9 : i === n ? 9 : 8));
  // The axes' O, written by the backdrop at the root (every 2D chain's root is O).
  const origin = { name: "O", left: r[0] - 21, top: r[1] + 6, width: 14, height: 20 };
  return chainLabels(pen, screen, radii, target, TARGET_HALF * Math.SQRT2, [origin]);
}

function drawPlane(pen, frame) {
  const view = plane(pen, pen.config.extent || 3);
  const screen = (frame.points || []).map(view.toScreen);
  const target = frame.target ? view.toScreen(frame.target) : null;
  if (target) drawTarget2d(pen, target);
  return screen.length > 1 ? drawChain2d(pen, screen, target) : [];
}

// ---------------------------------------------------------------- 3D view
// The camera looks at config.center from CAMERA_FIT reaches away: the sphere the chain
// can reach fills most of the canvas, the ground and the axes just around it.
const CAMERA_FIT = 2.6;

function dot(a, b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
function cross(a, b) {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}
function normalise(a) { const n = Math.hypot(a[0], a[1], a[2]) || 1; return [a[0] / n, a[1] / n, a[2] / n]; }

function camera(pen) {
  const { view, width, height, config } = pen;
  const c = config.center || [0, 0, 0];
  const distance = (config.reach || config.extent || 3) * CAMERA_FIT;
  const cp = Math.cos(view.pitch), sp = Math.sin(view.pitch);
  const eye = [c[0] + distance * cp * Math.cos(view.yaw), c[1] + distance * cp * Math.sin(view.yaw),
    c[2] + distance * sp];
  const f = normalise([c[0] - eye[0], c[1] - eye[1], c[2] - eye[2]]);
  const r = normalise(cross(f, [0, 0, 1]));
  const u = cross(r, f);
  const focal = Math.min(width, height) * 1.25;
  const project = (p) => {
    const d = [p[0] - eye[0], p[1] - eye[1], p[2] - eye[2]];
    const z = Math.max(dot(d, f), 1e-3);
    return [width / 2 + (focal * dot(d, r)) / z, height / 2 - (focal * dot(d, u)) / z, z];
  };
  return { project, focal, eye, f, r, u };
}

// Where the pointer at (sx, sy) (CSS px) points in the horizontal plane at height z, or
// null when it points away from it.
function onPlane(pen, cam, [sx, sy], z) {
  const a = (sx - pen.width / 2) / cam.focal, b = (pen.height / 2 - sy) / cam.focal;
  const d = [0, 1, 2].map((k) => cam.f[k] + a * cam.r[k] + b * cam.u[k]);
  if (Math.abs(d[2]) < 1e-6) return null;
  const s = (z - cam.eye[2]) / d[2];
  return s > 0 && Number.isFinite(s) ? [cam.eye[0] + s * d[0], cam.eye[1] + s * d[1], z] : null;
}

function groundBackdrop(pen) {
  const { ctx, c, config } = pen;
  const cam = camera(pen);
  const radius = config.reach || config.extent || 3;
  const size = Math.ceil(radius), step = 0.5;
  for (let v = -size; v <= size + 1e-9; v += step) {
    segment(ctx, cam.project([v, -size, 0]), cam.project([v, size, 0]), c.grid, 1, "butt");
    segment(ctx, cam.project([-size, v, 0]), cam.project([size, v, 0]), c.grid, 1, "butt");
  }
  const names = ["x", "y", "z"];
  for (let k = 0; k < 3; k++) {
    const tip = [0, 0, 0];
    tip[k] = k === 2 ? radius + 0.3 : size + 0.3;
    const s = cam.project(tip);
    arrow(ctx, cam.project([0, 0, 0]), s, c.axis, 1.8);
    label(ctx, "O" + names[k], "", s[0] + 8, s[1] + (k === 2 ? 6 : -8), c.axis, 15);
  }
}

function cubeFaces(centre, h) {
  const v = [];
  for (let i = 0; i < 8; i++) {
    v.push([centre[0] + (i & 1 ? h : -h), centre[1] + (i & 2 ? h : -h), centre[2] + (i & 4 ? h : -h)]);
  }
  return [[0, 1, 3, 2], [4, 5, 7, 6], [0, 1, 5, 4], [2, 3, 7, 6], [0, 2, 6, 4], [1, 3, 7, 5]]
    .map((face) => face.map((i) => v[i]));
}

function sceneItems3d(pen, cam, points, target, size) {
  const { c } = pen;
  const items = [];
  const p = points.map(cam.project);
  const n = points.length - 1;
  for (let i = 0; i < n; i++) {
    const depth = (p[i][2] + p[i + 1][2]) / 2;
    items.push({ depth, draw: (ctx) => {
      const w = Math.max(4, (cam.focal * 0.07) / depth);
      segment(ctx, p[i], p[i + 1], c.bar_edge, w + 4);
      segment(ctx, p[i], p[i + 1], c.bar, w);
    } });
  }
  p.forEach((s, i) => items.push({ depth: s[2] - 1e-3, draw: (ctx) => sphere(ctx, c, s, cam, i, n) }));
  if (target) {
    for (const face of cubeFaces(target, size)) {
      const q = face.map(cam.project);
      const depth = q.reduce((a, s) => a + s[2], 0) / 4;
      items.push({ depth, draw: (ctx) => polygon(ctx, c, q) });
    }
  }
  return items.sort((a, b) => b.depth - a.depth);
}

const TARGET_HALF_3D = 0.09;  // half the side of the target's cube, in the chain's units

function sphereRadius(cam, s, i, n) {
  return Math.max(4, (cam.focal * (i === 0 || i === n ? 0.075 : 0.06)) / s[2]);
}

function sphere(ctx, c, s, cam, i, n) {
  const radius = sphereRadius(cam, s, i, n);
  const fill = i === n ? c.effector : i === 0 ? c.root : c.joint_face;
  const g = ctx.createRadialGradient(s[0] - radius / 3, s[1] - radius / 3, radius / 5, s[0], s[1], radius);
  g.addColorStop(0, c.joint_face);
  g.addColorStop(1, fill);
  disc(ctx, s[0], s[1], radius, i === 0 ? c.root : g, i === n ? c.effector_edge : c.bar_edge, 2);
}

function polygon(ctx, c, q) {
  ctx.beginPath();
  q.forEach((s, k) => (k ? ctx.lineTo(s[0], s[1]) : ctx.moveTo(s[0], s[1])));
  ctx.closePath();
  ctx.fillStyle = c.target;
  faint(ctx, 0.55, () => ctx.fill());
  ctx.lineWidth = 1.5;
  ctx.strokeStyle = c.target_edge;
  ctx.stroke();
}

function drawShadows(pen, cam, points, target) {
  const { ctx, c } = pen;
  const ground = points.map((p) => cam.project([p[0], p[1], 0]));
  for (let i = 0; i + 1 < ground.length; i++) segment(ctx, ground[i], ground[i + 1], c.shadow, 6);
  if (!target) return;
  ctx.setLineDash([4, 4]);
  segment(ctx, cam.project(target), cam.project([target[0], target[1], 0]), c.target, 1, "butt");
  ctx.setLineDash([]);
  const g = cam.project([target[0], target[1], 0]);
  disc(ctx, g[0], g[1], 3, c.target);
}

function drawSpace(pen, frame) {
  const { ctx } = pen;
  const cam = camera(pen);
  const points = frame.points || [];
  const target = frame.target;
  drawShadows(pen, cam, points, target);
  for (const item of sceneItems3d(pen, cam, points, target, TARGET_HALF_3D)) item.draw(ctx);
  if (points.length < 2) return [];
  const n = points.length - 1;
  const screen = points.map(cam.project);
  const radii = screen.map((s, i) => sphereRadius(cam, s, i, n));
  const t = target ? cam.project(target) : null;
  // The cube's half side seen from the camera, up to its half diagonal (√3).
  const half = t ? (cam.focal * TARGET_HALF_3D * Math.sqrt(3)) / t[2] : 0;
  return chainLabels(pen, screen, radii, t, half);
}

// ---------------------------------------------------------------- watch
const WATCH_EXTENT = 1.55;

function drawDial(pen, view) {
  const { ctx, c } = pen;
  const o = view.toScreen([0, 0]);
  disc(ctx, o[0], o[1], 1.42 * view.scale, c.dial, c.text, 6);
  for (let k = 0; k < 60; k++) {
    const a = Math.PI / 2 - (2 * Math.PI * k) / 60;
    const inner = k % 5 === 0 ? 1.08 : 1.14;
    const p = view.toScreen([inner * Math.cos(a), inner * Math.sin(a)]);
    const q = view.toScreen([1.2 * Math.cos(a), 1.2 * Math.sin(a)]);
    segment(ctx, p, q, c.text, k % 5 === 0 ? 4 : 1.5, "butt");
  }
  ctx.font = `bold ${Math.round(view.scale * 0.17)}px ${FONT}`;
  ctx.textAlign = "center";
  ctx.textBaseline = "middle";
  ctx.fillStyle = c.text;
  for (let h = 1; h <= 12; h++) {
    const a = Math.PI / 2 - (2 * Math.PI * h) / 12;
    const p = view.toScreen([1.31 * Math.cos(a), 1.31 * Math.sin(a)]);
    ctx.fillText(String(h), p[0], p[1]);
  }
}

function drawWatchAxes(pen, view) {
  const { ctx, c } = pen;
  const o = view.toScreen([0, 0]);
  faint(ctx, 0.7, () => {
    arrow(ctx, o, view.toScreen([1.0, 0]), c.axis, 1.5);
    arrow(ctx, o, view.toScreen([0, 1.0]), c.axis, 1.5);
  });
  const x = view.toScreen([0.9, -0.1]), y = view.toScreen([-0.13, 0.88]);
  label(ctx, "x", "", x[0], x[1], c.axis, 14);
  label(ctx, "y", "", y[0], y[1], c.axis, 14);
}

function watchBackdrop(pen) {
  const view = plane(pen, WATCH_EXTENT);
  drawDial(pen, view);
  drawWatchAxes(pen, view);
}

function drawWatch(pen, frame) {
  const { ctx, c } = pen;
  const view = plane(pen, WATCH_EXTENT);
  const o = view.toScreen([0, 0]);
  if (frame.hour) segment(ctx, o, view.toScreen(frame.hour), c.hour_hand, 9);
  const points = frame.points || [];
  if (points.length === 2) {
    const tip = view.toScreen(points[1]);
    segment(ctx, o, tip, c.minute_hand, 6);
    disc(ctx, tip[0], tip[1], 7, c.effector, c.effector_edge, 2);
    label(ctx, "e", "", tip[0] + 10, tip[1] + 14, c.effector_edge, 16);
  }
  disc(ctx, o[0], o[1], 8, c.root);
  label(ctx, "O", "", o[0] - 22, o[1] + 16, c.axis, 15);
}

// ---------------------------------------------------------------- race and limits (notebook 05)
// A chain in one of the palette's colours (a rival of the student's CCD).
function drawChainIn(pen, screen, colour) {
  const { ctx, c } = pen;
  const n = screen.length - 1;
  for (let i = 0; i < n; i++) segment(ctx, screen[i], screen[i + 1], colour, 7);
  for (let i = 1; i < n; i++) disc(ctx, screen[i][0], screen[i][1], 5.5, c.joint_face, colour, 2.5);
  disc(ctx, screen[n][0], screen[n][1], 7, colour, c.text, 1.5);
}

// One row per solver: its colour, then its text (its name, |p_e p_t| and the frames it
// took to reach t, written by the kernel).
function drawRacers(pen, racers) {
  const { ctx, c } = pen;
  ctx.font = `13px ${FONT}`;
  const longest = Math.max(0, ...racers.map((racer) => ctx.measureText(String(racer.text || "")).width));
  const row = 22, x = 12, y = 12, width = Math.max(300, Math.ceil(longest) + 54);
  faint(ctx, 0.85, () => { ctx.fillStyle = c.paper; ctx.fillRect(x, y, width, row * racers.length + 8); });
  ctx.lineWidth = 1;
  ctx.strokeStyle = c.grid;
  ctx.strokeRect(x, y, width, row * racers.length + 8);
  racers.forEach((racer, k) => {
    const cy = y + 4 + row * k + row / 2;
    segment(ctx, [x + 10, cy], [x + 34, cy], c[racer.colour], 6);
    ctx.fillStyle = c.text;
    ctx.font = `13px ${FONT}`;
    ctx.textAlign = "left";
    ctx.textBaseline = "middle";
    ctx.fillText(String(racer.text || ""), x + 42, cy);
  });
}

function drawRace(pen, frame) {
  const view = plane(pen, pen.config.extent || 3);
  if (frame.target) drawTarget2d(pen, view.toScreen(frame.target));
  for (const rival of frame.rivals || []) {
    drawChainIn(pen, rival.points.map(view.toScreen), pen.c[rival.colour]);
  }
  const screen = (frame.points || []).map(view.toScreen);
  const target = frame.target ? view.toScreen(frame.target) : null;
  const labels = screen.length > 1 ? drawChain2d(pen, screen, target) : [];
  drawRacers(pen, frame.racers || []);
  return labels;
}

// The limits [lower_i, upper_i] of each joint q_i: a sector about the direction of bar
// c_{i-1} (Ox for the root). The screen's y axis points down: world angle a is -a on screen.
function drawLimitArcs(pen, view, points, limits) {
  const { ctx, c } = pen;
  let base = 0;
  const radius = 0.32 * view.scale;
  limits.forEach(([lower, upper], i) => {
    if (i > 0) base = Math.atan2(points[i][1] - points[i - 1][1], points[i][0] - points[i - 1][0]);
    const s = view.toScreen(points[i]);
    ctx.beginPath();
    ctx.moveTo(s[0], s[1]);
    ctx.arc(s[0], s[1], radius, -(base + upper), -(base + lower));
    ctx.closePath();
    ctx.fillStyle = c.limit;
    faint(ctx, 0.35, () => ctx.fill());
    ctx.lineWidth = 2;
    ctx.strokeStyle = c.limit;
    ctx.stroke();
  });
}

function drawLimits(pen, frame) {
  const view = plane(pen, pen.config.extent || 3);
  const points = frame.points || [];
  if (frame.target) drawTarget2d(pen, view.toScreen(frame.target));
  if (points.length > 1) drawLimitArcs(pen, view, points, (pen.config.limits || []).slice(0, points.length - 1));
  if (points.length < 2) return [];
  return drawChain2d(pen, points.map(view.toScreen), frame.target ? view.toScreen(frame.target) : null);
}

// ---------------------------------------------------------------- the modes
const MODES = {
  chain2d: { backdrop: planeBackdrop, draw: drawPlane, orbits: false, grip: planeGrip },
  teach: { backdrop: planeBackdrop, draw: drawPlane, orbits: false },
  chain3d: { backdrop: groundBackdrop, draw: drawSpace, orbits: true, grip: spaceGrip },
  watch: { backdrop: watchBackdrop, draw: drawWatch, orbits: false },
  race: { backdrop: planeBackdrop, draw: drawRace, orbits: false, grip: planeGrip },
  limits: { backdrop: planeBackdrop, draw: drawLimits, orbits: false, grip: planeGrip },
};

// ---------------------------------------------------------------- the view
// The data-* attributes the browser tests and the benchmark read, written only when
// they change.
function attributeWriter(root) {
  const shown = {};
  const set = (name, value) => {
    if (shown[name] !== value) { shown[name] = value; root.dataset[name] = value; }
  };
  const point = (p) => (p ? `[${p.join(",")}]` : "null");
  const write = (frame) => {
    const points = frame.points || [];
    set("frame", String(frame.frame || 0));
    set("effector", point(points[points.length - 1]));
    set("target", point(frame.target));
    set("distance", String(Number.isFinite(frame.distance) ? frame.distance : 0));
    set("playing", frame.playing ? "true" : "false");
    set("error", frame.error || "");
    set("keys", String(frame.keys || 0));
  };
  // The labels' boxes on the canvas, [name, left, top, width, height] in CSS px.
  write.labels = (boxes) => set("labels", JSON.stringify(boxes.map((b) => [b.name,
    ...[b.left, b.top, b.width, b.height].map((v) => Math.round(v * 10) / 10)])));
  return write;
}

// The palette as CSS variables (--ccd-bar, --ccd-error, ...) for scene.css.
function applyColours(root, colours) {
  for (const [name, value] of Object.entries(colours)) {
    root.style.setProperty(`--ccd-${name.replace(/_/g, "-")}`, value);
  }
}

// What does not move between frames (grid, axes, dial; the 3D ground for one orbit
// position) is drawn once into an offscreen canvas, then copied at each draw. It is
// drawn again when the config, the size, the pixel ratio or (3D) the orbit changes.
function backdrop(cache, mode, pen, ratio) {
  const key = [pen.config, pen.width, pen.height, ratio,
    mode.orbits ? pen.view.yaw : 0, mode.orbits ? pen.view.pitch : 0];
  if (!cache.key || key.some((value, i) => value !== cache.key[i])) {
    cache.canvas = cache.canvas || document.createElement("canvas");
    cache.canvas.width = Math.round(pen.width * ratio);
    cache.canvas.height = Math.round(pen.height * ratio);
    const ctx = cache.canvas.getContext("2d");
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    ctx.fillStyle = pen.c.paper;
    ctx.fillRect(0, 0, pen.width, pen.height);
    mode.backdrop({ ...pen, ctx });
    cache.key = key;
  }
  return cache.canvas;
}

function paint(canvas, mode, config, frame, view, cache) {
  const ratio = window.devicePixelRatio || 1;
  const width = config.width || 640, height = config.height || 480;
  if (canvas.width !== Math.round(width * ratio)) {
    canvas.width = Math.round(width * ratio);
    canvas.height = Math.round(height * ratio);
    canvas.style.width = `${width}px`;
    canvas.style.height = `${height}px`;
  }
  // Opaque (every draw covers it with the backdrop): the compositor need not blend the
  // canvas with the page under it. Key -> chain drawn, median of 40 keys, the two ways in
  // turn: faster in 7 rounds of 8 (36.8 -> 32.1 ms, then 32.4 -> 31.0 ms, on two busy cores).
  const ctx = canvas.getContext("2d", { alpha: false });
  const pen = { ctx, c: config.colours || {}, width, height, config, view };
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.drawImage(backdrop(cache, mode, pen, ratio), 0, 0);
  ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
  return mode.draw(pen, frame) || [];
}

// Grabbing the target with the pointer (mouse, pen or finger): in 2D it goes where it is
// dragged; in 3D it moves in its horizontal plane. `grip(pen, target, at)` is a function
// from a pointer position to the target's new place, or null when `at` misses the target.
const GRIP_PX = 6;  // px around the target's marker that still grab it

function planeGrip(pen, target, at) {
  const view = plane(pen, pen.config.extent || 3);
  const s = view.toScreen(target);
  if (Math.abs(at[0] - s[0]) > TARGET_HALF + GRIP_PX || Math.abs(at[1] - s[1]) > TARGET_HALF + GRIP_PX) return null;
  const toWorld = (p) => [(p[0] - pen.width / 2) / view.scale, (pen.height / 2 - p[1]) / view.scale];
  const start = toWorld(at), offset = [target[0] - start[0], target[1] - start[1]];
  return (p) => { const w = toWorld(p); return [w[0] + offset[0], w[1] + offset[1]]; };
}

function spaceGrip(pen, target, at) {
  const cam = camera(pen), t = cam.project(target);
  const half = Math.max(TARGET_HALF + GRIP_PX, (cam.focal * TARGET_HALF_3D * Math.sqrt(3)) / t[2] + GRIP_PX);
  if (Math.hypot(at[0] - t[0], at[1] - t[1]) > half) return null;
  const start = onPlane(pen, cam, at, target[2]);
  if (!start) return null;
  const offset = [target[0] - start[0], target[1] - start[1]];
  return (p) => {
    const w = onPlane(pen, cam, p, target[2]);
    return w ? [w[0] + offset[0], w[1] + offset[1], target[2]] : null;
  };
}

// Dragging the target moves it (`onDrag(target)`, then `onLetGo()`); in 3D, dragging
// elsewhere orbits the view. `state()` gives {pen, target} as drawn now.
function pointer(canvas, mode, view, redraw, drag, signal) {
  let last = null, moving = null;
  const at = (event) => {
    const box = canvas.getBoundingClientRect();
    return [event.clientX - box.left, event.clientY - box.top];
  };
  const gripAt = (event) => {
    const { pen, target } = drag.state();
    return target && mode.grip && pen.config.keys ? mode.grip(pen, target, at(event)) : null;
  };
  canvas.addEventListener("pointerdown", (event) => {
    moving = gripAt(event);
    last = moving || !mode.orbits ? null : [event.clientX, event.clientY];
    if (moving || last) canvas.setPointerCapture(event.pointerId);
  }, { signal });
  canvas.addEventListener("pointermove", (event) => {
    if (moving) {
      const target = moving(at(event));
      if (target) drag.onDrag(target);
      return;
    }
    if (!last) {
      canvas.style.cursor = event.pointerType === "mouse" && gripAt(event) ? "grab" : "";
      return;
    }
    view.yaw -= (event.clientX - last[0]) * 0.01;
    view.pitch = Math.max(-0.2, Math.min(1.5, view.pitch + (event.clientY - last[1]) * 0.01));
    last = [event.clientX, event.clientY];
    redraw();
  }, { signal });
  const release = () => {
    if (moving) drag.onLetGo();
    last = moving = null;
  };
  canvas.addEventListener("pointerup", release, { signal });
  canvas.addEventListener("pointercancel", release, { signal });
}

// Each key press (auto-repeats included) moves the target by one step in the kernel.
// While the canvas has the keyboard, no key of the scene (← ↑ → ↓, V, B, with Shift or
// not) goes on to JupyterLab, whose command mode would move, paste or insert cells; nor
// does a key of the scene with Ctrl, Alt or Meta (Ctrl+V would paste cells). Escape gives
// the keyboard back (`leave`).
function keyboard(canvas, onKey, send, leave, signal) {
  canvas.addEventListener("keydown", (event) => {
    if (event.key === "Escape") {
      event.preventDefault();
      event.stopPropagation();
      leave();
      return;
    }
    const key = KEYS[event.key];
    if (!key) return;
    event.preventDefault();
    event.stopPropagation();
    if (event.ctrlKey || event.metaKey || event.altKey) return;
    onKey(key);
  }, { signal });
  // The key let go: the kernel brings the sliders along once its frames are drawn.
  canvas.addEventListener("keyup", (event) => {
    if (!KEYS[event.key]) return;
    event.preventDefault();
    event.stopPropagation();
    send({ type: "release" });
  }, { signal });
}

// Who has the keyboard. The scene takes it when the pointer comes over the canvas (and
// gives it back to what had it when the pointer leaves the scene, unless the canvas was
// clicked), when the canvas is clicked (kept until Escape or a click outside), and when
// the scene starts playing, if it is on screen. It never takes the keyboard from a cell
// being edited or a text box: the student is typing there.
function typing(element) {
  if (!element || element === document.body) return false;
  return element.isContentEditable || ["INPUT", "TEXTAREA", "SELECT"].includes(element.tagName);
}

function onScreen(element) {
  const box = element.getBoundingClientRect();
  return box.bottom > 0 && box.right > 0 && box.top < window.innerHeight
    && box.left < window.innerWidth && box.width > 0;
}

// Where the keyboard goes back to: the element that had it, or else the scene's cell (in
// command mode, JupyterLab's keys work from there), or else the notebook.
function giveBack(canvas, to) {
  const cell = canvas.closest(".jp-Cell");
  const notebook = canvas.closest(".jp-Notebook");
  canvas.blur();
  for (const element of [to, cell, notebook]) {
    if (element && element.isConnected && element !== canvas && element.tabIndex >= 0) {
      element.focus({ preventScroll: true });
      if (document.activeElement === element) return;
    }
  }
}

function keyboardOwner(root, canvas, signal) {
  let lentBy = null;  // what had the keyboard when the pointer took it, while only pointed at
  const has = () => document.activeElement === canvas;
  const take = () => {
    if (has() || typing(document.activeElement)) return false;
    canvas.focus({ preventScroll: true });
    return has();
  };
  const leave = () => { const to = lentBy; lentBy = null; if (has()) giveBack(canvas, to); };
  canvas.addEventListener("pointerenter", () => {
    const before = document.activeElement;
    if (take()) lentBy = before;
  }, { signal });
  root.addEventListener("pointerleave", () => { if (lentBy !== null) leave(); }, { signal });
  // JupyterLab focuses the notebook on mousedown: the click takes the keyboard back once
  // it is over.
  const keep = () => { lentBy = null; canvas.focus({ preventScroll: true }); };
  canvas.addEventListener("pointerdown", keep, { signal });
  canvas.addEventListener("click", keep, { signal });
  canvas.addEventListener("blur", () => { lentBy = null; }, { signal });
  return { leave, onPlay: () => { if (onScreen(canvas)) take(); } };
}

// Beat every BEAT_MS, and at once when the page is shown again: a hidden tab's timers may
// wake only once a minute (Chromium's intensive throttling), so the kernel may have counted
// the view gone, and its beat then brings the latest frame.
function heartbeat(send, signal) {
  const beat = () => send({ type: "beat" });
  const timer = setInterval(beat, BEAT_MS);
  document.addEventListener("visibilitychange", () => {
    if (document.visibilityState === "visible") beat();
  }, { signal });
  signal.addEventListener("abort", () => clearInterval(timer));
}

// `show(value)` called at most `hz` times a second, the last value always shown.
function throttled(show, hz, signal) {
  let due = 0, timer = null, latest;
  const run = () => { timer = null; due = performance.now() + 1000 / hz; show(latest); };
  signal.addEventListener("abort", () => clearTimeout(timer));
  return (value) => {
    latest = value;
    if (timer !== null) return;
    const wait = due - performance.now();
    if (wait <= 0) run();
    else timer = setTimeout(run, wait);
  };
}

// The readout is for eyes: at most READOUT_HZ text changes a second.
function readoutWriter(readout, signal) {
  let due = 0, timer = null, text = null;
  const write = () => {
    timer = null;
    if (readout.textContent !== text) readout.textContent = text;
    due = performance.now() + 1000 / READOUT_HZ;
  };
  signal.addEventListener("abort", () => clearTimeout(timer));
  return (lines) => {
    text = (lines || []).join("   ·   ");
    if (timer !== null || text === readout.textContent) return;
    const wait = due - performance.now();
    if (wait <= 0) write();
    else timer = setTimeout(write, wait);
  };
}

function bannerWriter(banner) {
  let shown = null;
  return (error, calm) => {
    const key = `${calm ? 1 : 0}${error}`;
    if (key === shown) return;
    shown = key;
    banner.textContent = error;
    banner.style.display = error ? "block" : "none";
    banner.classList.toggle("ccd-calm", calm);
  };
}

function elements(el, kind) {
  const root = makeElement("div", "ccd-scene", el);
  root.setAttribute("data-lm-suppress-shortcuts", "true");
  root.setAttribute("data-p-suppress-shortcuts", "true");
  root.dataset.kind = kind;
  const banner = makeElement("div", "ccd-banner", root);
  const stage = makeElement("div", "ccd-stage", root);  // the canvas, and what lies on it
  const canvas = makeElement("canvas", "ccd-canvas", stage);
  canvas.tabIndex = 0;
  const away = makeElement("div", "ccd-away", stage);
  const note = makeElement("div", "ccd-note", stage);
  const readout = makeElement("div", "ccd-readout", root);
  const hint = makeElement("div", "ccd-hint", root);
  // The line shown, and, hidden in the same place, the other one: the hint is as tall as
  // the taller, so that the buttons under it never move when the keyboard comes or goes
  // (a click whose press takes the keyboard from the canvas would miss its button).
  const hintText = makeElement("span", "ccd-hint-text", hint);
  const hintSizer = makeElement("span", "ccd-hint-sizer", hint);
  hintSizer.setAttribute("aria-hidden", "true");
  return { root, banner, note, canvas, away, readout, hint, hintText, hintSizer };
}

// The scene says whether it has the keyboard: the hint line under the canvas, and, while
// it does not, a badge on the canvas itself and a dimmed border (the scenes without keys
// send no `unfocused` line: their hint never changes). The kernel sends the lines in
// config.texts; data-keyboard says "scene" or "away" (for the tests).
function focusHint(model, dom, signal) {
  const { root, canvas, hint, hintText, hintSizer, away } = dom;
  const show = () => {
    const texts = (model.get("config") || {}).texts || {};
    const focused = document.activeElement === canvas;
    const keyed = Boolean(texts.unfocused);
    const text = (focused || !keyed ? texts.hint : texts.unfocused) || "";
    const other = (keyed ? (focused ? texts.unfocused : texts.hint) : "") || "";
    if (hintText.textContent !== text) hintText.textContent = text;
    if (hintSizer.textContent !== other) hintSizer.textContent = other;
    hint.classList.toggle("ccd-unfocused", !focused && keyed);
    const badge = keyed && !focused ? texts.away || "" : "";
    if (away.textContent !== badge) away.textContent = badge;
    away.style.display = badge ? "block" : "none";
    root.classList.toggle("ccd-keys-away", keyed && !focused);
    if (keyed) root.dataset.keyboard = focused ? "scene" : "away";
  };
  canvas.addEventListener("focus", show, { signal });
  canvas.addEventListener("blur", show, { signal });
  show();
  return show;
}

function noteWriter(note) {
  return (text) => {
    if (note.textContent === text) return;
    note.textContent = text;
    note.style.display = text ? "block" : "none";
  };
}

// The target the page draws: the kernel's (the latest frame's), moved by this view's
// inputs that frame does not answer yet, each applied as the kernel applies it (a key:
// config.keys.step along its axis, kept within ±config.keys.bound; a slider or the
// pointer: the target it sends). Inputs are numbered in one sequence per view.
function clip(value, bound) { return Math.min(bound, Math.max(-bound, value)); }

function keyMove(keys, key) {
  const move = (keys.moves || {})[key];
  return (target) => {
    if (!target || !move || move[0] >= target.length) return target;
    const moved = target.slice();
    moved[move[0]] = clip(moved[move[0]] + move[1] * keys.step, keys.bound);
    return moved;
  };
}

function predictor(id) {
  let truth = null, pending = [], seq = 0;
  return {
    // A new input of this view, `move` a function of the target; its number.
    input: (move) => { seq += 1; pending.push({ seq, move }); return seq; },
    // A frame received: the kernel's target is the truth, and the inputs it answers wait
    // no more.
    frame: (frame) => {
      truth = frame.target || null;
      const answered = (frame.inputs || {})[id] || 0;
      pending = pending.filter((input) => input.seq > answered);
    },
    target: () => pending.reduce((target, input) => input.move(target), truth),
    // True while an input of this view waits for the frame that answers it.
    waiting: () => pending.length > 0,
    seq: () => seq,
  };
}

// The sliders "target x/y/z" of the scene (other widgets of the kernel, by model id): they
// show the target drawn; a value the student gives one of them (dragged, typed) is an
// input, `onSlide(axis, value)`. A value the kernel sets arrives with ipywidgets'
// state lock held (WidgetModel.set_state): it is not the student's, and the slider is
// set back to the target drawn (the kernel's may be older than the inputs on their way).
function targetSliders(model, ids, onSlide, current) {
  const sliders = [];
  let ours = false;
  const show = (target) => {
    // Not while the student types in a readout: its text would be written over.
    const typing = document.activeElement && document.activeElement.classList
      && document.activeElement.classList.contains("widget-readout");
    if (!target || typing) return;
    sliders.forEach((slider, axis) => {
      if (!slider || axis >= target.length || slider.get("value") === target[axis]) return;
      ours = true;
      try { slider.set("value", target[axis]); } finally { ours = false; }
    });
  };
  ids.forEach((id, axis) => {
    const manager = model.widget_manager;
    if (!manager || !manager.get_model) return;
    Promise.resolve(manager.get_model(id)).then((slider) => {
      sliders[axis] = slider;
      slider.on("change:value", (_model, value) => {
        if (ours) return;
        const lock = slider._state_lock;
        if (lock && "value" in lock) show(current());
        else if (Number.isFinite(value)) onSlide(axis, value);
      });
      show(current());
    }).catch(() => {});  // no such model: the sliders just do not follow
  });
  return { show };
}

function countFrame(counts, before, next) {
  counts.frames += 1;
  counts.receivedAt = performance.now();
  if (String(before.points) !== String(next.points)
      || String(before.target) !== String(next.target)) counts.moving += 1;
}

// What the pointer needs: the pen (sizes, config, view) and the target drawn.
function drawnState(model, view, predicted) {
  const config = model.get("config") || {};
  return { pen: { width: config.width || 640, height: config.height || 480, config, view },
    target: predicted.target() };
}

// Frames that arrive together (a busy kernel or network bunches them) are drawn one per
// animation frame, in order, so that every move is seen; beyond QUEUED waiting, the older
// ones are dropped, so that the chain is never drawn more than a frame late: the answer to
// an input neither. (Dropping every frame waiting before an answer left animation frames
// without a new picture while keys were held: 0.75 of the kernel's moving frames were drawn,
// 0.83 once the one before it was kept: six holds of 3 s each way, on two cores.)
const QUEUED = 2;

// After a draw, the sliders show the target drawn (READOUT_HZ times a second at most): at
// once when no input waits for the kernel's answer; after a draw that moved the target
// ahead of the kernel, at the first draw once the answer has come, or SLIDERS_LATE_MS
// after that draw if it has not. A slider's update costs the page more than a draw: in the
// animation frame of a key it held the kernel's answer back (key -> chain drawn 27.6-29.2
// ms at the median with it, 24.8-26.9 without, on two cores).
const SLIDERS_LATE_MS = 100;

function afterDraws(show, predicted, signal) {
  let late = null;
  signal.addEventListener("abort", () => clearTimeout(late));
  return (target) => {
    if (!predicted.waiting()) {
      if (late !== null) { clearTimeout(late); late = null; }
      show(target);
    } else if (late === null) {
      late = setTimeout(() => { late = null; show(predicted.target()); }, SLIDERS_LATE_MS);
    }
  };
}

// Draws the frames received at the next animation frames, at most one per frame; `onPlay`
// is called when a frame says the scene plays and the one before did not.
function drawer(model, mode, dom, view, onPlay, signal, predicted) {
  const cache = {}, writeAttributes = attributeWriter(dom.root);
  const showBanner = bannerWriter(dom.banner), showReadout = readoutWriter(dom.readout, signal);
  const showNote = noteWriter(dom.note);
  // For the benchmark: draws (and the time they took, ms), frames received (the last one
  // when), and the frames received in which the chain or the target moved.
  const counts = { draws: 0, drawing: 0, frames: 0, moving: 0, receivedAt: 0 };
  dom.root.__ccd = counts;
  let frame = model.get("first_frame") || {}, pending = 0, coloured = null, playing = false;
  let onDrawn = () => {}, last = frame;
  const queue = [];  // frames received, not drawn yet (QUEUED at most)
  predicted.frame(frame);
  const draw = () => {
    pending = 0;
    const began = performance.now();
    if (queue.length) frame = queue.shift();
    if (queue.length) schedule();  // the next one in the next animation frame
    const config = model.get("config") || {};
    if (config !== coloured) { applyColours(dom.root, config.colours || {}); coloured = config; }
    const target = predicted.target();
    const shown = target ? { ...frame, target } : frame;
    writeAttributes(shown);
    dom.root.dataset.shown = String(predicted.seq());
    showBanner(frame.error || "", Boolean(frame.calm));
    showNote(frame.note || "");
    showReadout(frame.lines);
    writeAttributes.labels(paint(dom.canvas, mode, config, shown, view, cache));
    counts.draws += 1;
    counts.drawing += performance.now() - began;
    onDrawn(target);
    if (frame.playing && !playing) onPlay();
    playing = Boolean(frame.playing);
  };
  const schedule = () => { if (!pending) pending = requestAnimationFrame(draw); };
  signal.addEventListener("abort", () => cancelAnimationFrame(pending));
  return {
    schedule,
    show: (next) => {
      const before = last;
      last = next || {};
      countFrame(counts, before, last);
      // The target drawn is the latest frame's, moved by the inputs it does not answer
      // yet, whichever frame's chain is drawn.
      predicted.frame(last);
      queue.push(last);
      if (queue.length > QUEUED) queue.splice(0, queue.length - QUEUED);
      schedule();
    },
    // The number of the last kernel frame received (each input says it to the kernel).
    got: () => (Number.isInteger(last.sent) ? last.sent : 0),
    state: () => drawnState(model, view, predicted),
    afterDraw: (callback) => { onDrawn = callback; },
  };
}

// Where the target drawn sits on the canvas (CSS px), for the tests: root.__ccd.target().
function targetOnScreen(mode, state) {
  const { pen, target } = state();
  if (!target) return null;
  const at = mode.orbits ? camera(pen).project(target) : plane(pen, pen.config.extent || 3).toScreen(target);
  return [at[0], at[1]];
}

// The inputs that move the target: keys, sliders, the pointer. Each is drawn at the next
// animation frame and sent to the kernel, numbered.
function inputs(model, scene, predicted, send) {
  const keys = () => (model.get("config") || {}).keys || {};
  const moveTo = (target, axis) => {
    const seq = predicted.input(() => target);
    send({ type: "move", target, axis, seq, got: scene.got() });
    scene.schedule();
  };
  return {
    onKey: (key) => {
      const seq = predicted.input(keyMove(keys(), key));
      send({ type: "key", key, seq, got: scene.got() });
      scene.schedule();
    },
    onSlide: (axis, value) => {
      const target = predicted.target();
      if (!target || axis >= target.length) return;
      const moved = target.slice();
      moved[axis] = clip(value, keys().bound);
      moveTo(moved, axis);
    },
    onDrag: (target) => moveTo(target.map((v) => clip(v, keys().bound)), -1),
    onLetGo: () => send({ type: "release" }),
  };
}

function render({ model, el }) {
  const kind = model.get("kind");
  const mode = MODES[kind] || MODES.chain2d;
  const dom = elements(el, kind);
  const id = Math.random().toString(36).slice(2);
  const send = (content) => { try { model.send({ ...content, id }); } catch (e) { /* closed */ } };
  const stop = new AbortController();
  const view = { yaw: -2.2, pitch: 0.42 };
  const owner = KEYED.includes(kind) ? keyboardOwner(dom.root, dom.canvas, stop.signal) : null;
  const predicted = predictor(id);
  const scene = drawer(model, mode, dom, view, owner ? owner.onPlay : () => {}, stop.signal,
    predicted);
  const input = inputs(model, scene, predicted, send);
  const sliders = targetSliders(model, (model.get("config") || {}).sliders || [], input.onSlide,
    predicted.target);
  scene.afterDraw(afterDraws(throttled(sliders.show, READOUT_HZ, stop.signal), predicted,
    stop.signal));
  dom.root.__ccd.target = () => targetOnScreen(mode, scene.state);
  const onMessage = (msg) => { if (msg && msg.type === "frame" && msg.frame) scene.show(msg.frame); };
  const onFirstFrame = () => scene.show(model.get("first_frame"));
  if (owner) keyboard(dom.canvas, input.onKey, send, owner.leave, stop.signal);
  const showHint = focusHint(model, dom, stop.signal);
  const onConfig = () => { showHint(); scene.schedule(); };
  pointer(dom.canvas, mode, view, scene.schedule,
    { state: scene.state, onDrag: input.onDrag, onLetGo: input.onLetGo }, stop.signal);
  heartbeat(send, stop.signal);
  model.on("msg:custom", onMessage);
  model.on("change:first_frame", onFirstFrame);
  model.on("change:config", onConfig);
  scene.schedule();
  send({ type: "view", open: true });
  return () => {
    stop.abort();
    model.off("msg:custom", onMessage);
    model.off("change:first_frame", onFirstFrame);
    model.off("change:config", onConfig);
    send({ type: "view", open: false });
  };
}

export default { render };
