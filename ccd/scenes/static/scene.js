// The one canvas component of the course's live scenes (ccd.scenes).
// Drawing modes: "chain2d", "teach" (2D chain), "chain3d" (orbit view), "watch" (dial).
// The kernel sends frames (points, target, readouts) as custom messages; keys go back
// the same way, numbered, and each frame says which key it answers (data-keys).
// Orbiting the 3D view is done here only: it never waits for the kernel.

const COLOURS = {
  paper: "#ffffff", grid: "#e8ecf2", axis: "#5b6675", text: "#1f2933",
  bar: "#2f6db5", barEdge: "#1d4a80", joint: "#ffffff", jointEdge: "#1d4a80",
  root: "#1f2933", effector: "#f28c28", target: "#d7263d", reach: "#b8c4d6",
  shadow: "rgba(31, 41, 51, 0.18)", hour: "#1f2933", minute: "#2f6db5",
};
const KEYS = {
  ArrowLeft: "left", ArrowRight: "right", ArrowUp: "up", ArrowDown: "down",
  v: "v", V: "v", b: "b", B: "b",
};
const HINTS = {
  chain2d: "click the scene, then use ← ↑ → ↓ to move the target",
  chain3d: "click the scene, then use ← ↑ → ↓ (and V / B for Oz) to move the target · drag to orbit",
  watch: "move θ with the slider, or set the watch to a time",
  teach: "move the sliders θ_i",
};

// ------------------------------------------------------------------ helpers
function makeElement(tag, className, parent) {
  const element = document.createElement(tag);
  if (className) element.className = className;
  if (parent) parent.appendChild(element);
  return element;
}

function label(ctx, base, sub, x, y, colour, size = 16) {
  ctx.fillStyle = colour || COLOURS.text;
  ctx.font = `italic ${size}px "DejaVu Sans", "Helvetica Neue", Arial, sans-serif`;
  ctx.textAlign = "left";
  ctx.textBaseline = "middle";
  ctx.fillText(base, x, y);
  if (sub === undefined || sub === null || sub === "") return;
  const width = ctx.measureText(base).width;
  ctx.font = `${Math.round(size * 0.7)}px "DejaVu Sans", Arial, sans-serif`;
  ctx.fillText(String(sub), x + width + 1, y + size * 0.3);
}

function pointName(i, n) {
  return i === n ? ["e", ""] : ["q", String(i)];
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

// ---------------------------------------------------------------- 2D view
function plane(width, height, extent) {
  const scale = Math.min(width, height) / (2 * extent);
  return {
    scale,
    toScreen: (p) => [width / 2 + p[0] * scale, height / 2 - p[1] * scale],
  };
}

function drawGrid2d(ctx, view, width, height, extent) {
  const step = extent > 3 ? 1 : 0.5;
  ctx.lineWidth = 1;
  ctx.strokeStyle = COLOURS.grid;
  for (let v = -Math.ceil(extent * 2) * step; v <= extent * 2; v += step) {
    const [sx] = view.toScreen([v, 0]);
    const [, sy] = view.toScreen([0, v]);
    segment(ctx, [sx, 0], [sx, height], COLOURS.grid, 1, "butt");
    segment(ctx, [0, sy], [width, sy], COLOURS.grid, 1, "butt");
  }
  const o = view.toScreen([0, 0]);
  arrow(ctx, [12, o[1]], [width - 12, o[1]], COLOURS.axis);
  arrow(ctx, [o[0], height - 12], [o[0], 12], COLOURS.axis);
  label(ctx, "x", "", width - 24, o[1] + 16, COLOURS.axis, 15);
  label(ctx, "y", "", o[0] + 10, 20, COLOURS.axis, 15);
  label(ctx, "O", "", o[0] - 20, o[1] + 16, COLOURS.axis, 15);
}

function drawTarget2d(ctx, s) {
  const h = 11;
  ctx.fillStyle = "rgba(215, 38, 61, 0.15)";
  ctx.fillRect(s[0] - h, s[1] - h, 2 * h, 2 * h);
  ctx.lineWidth = 2.5;
  ctx.strokeStyle = COLOURS.target;
  ctx.strokeRect(s[0] - h, s[1] - h, 2 * h, 2 * h);
  label(ctx, "t", "", s[0] + h + 5, s[1] - h, COLOURS.target, 17);
}

function drawChain2d(ctx, screen) {
  const n = screen.length - 1;
  for (let i = 0; i < n; i++) segment(ctx, screen[i], screen[i + 1], COLOURS.barEdge, 13);
  for (let i = 0; i < n; i++) segment(ctx, screen[i], screen[i + 1], COLOURS.bar, 9);
  for (let i = 1; i < n; i++) disc(ctx, screen[i][0], screen[i][1], 7, COLOURS.joint, COLOURS.jointEdge, 2.5);
  const r = screen[0];
  ctx.fillStyle = COLOURS.root;
  ctx.fillRect(r[0] - 9, r[1] - 9, 18, 18);
  disc(ctx, r[0], r[1], 5, COLOURS.joint);
  disc(ctx, screen[n][0], screen[n][1], 8, COLOURS.effector, COLOURS.barEdge, 2);
}

function drawPointLabels(ctx, screen) {
  const n = screen.length - 1;
  screen.forEach((s, i) => {
    const [base, sub] = pointName(i, n);
    const colour = i === n ? "#b85c00" : COLOURS.text;
    label(ctx, base, sub, s[0] + 10, s[1] + 18, colour, 16);
  });
}

function planeBackdrop(ctx, width, height, config) {
  const extent = config.extent || 3;
  const view = plane(width, height, extent);
  drawGrid2d(ctx, view, width, height, extent);
  if (config.reach) {
    const o = view.toScreen([0, 0]);
    ctx.setLineDash([6, 6]);
    ctx.beginPath();
    ctx.arc(o[0], o[1], config.reach * view.scale, 0, 2 * Math.PI);
    ctx.strokeStyle = COLOURS.reach;
    ctx.lineWidth = 1.5;
    ctx.stroke();
    ctx.setLineDash([]);
  }
}

function drawPlane(ctx, width, height, config, frame) {
  const view = plane(width, height, config.extent || 3);
  const points = frame.points || [];
  const screen = points.map(view.toScreen);
  if (frame.target) drawTarget2d(ctx, view.toScreen(frame.target));
  if (screen.length > 1) { drawChain2d(ctx, screen); drawPointLabels(ctx, screen); }
}

// ---------------------------------------------------------------- 3D view
// The camera looks at config.center from CAMERA_FIT reaches away: the sphere the chain
// can reach fills most of the canvas, the ground and the axes just around it.
const CAMERA_FIT = 2.6;

function camera(view, width, height, config) {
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
  return { project, focal };
}

function dot(a, b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
function cross(a, b) {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}
function normalise(a) { const n = Math.hypot(a[0], a[1], a[2]) || 1; return [a[0] / n, a[1] / n, a[2] / n]; }

function drawGround(ctx, cam, radius) {
  const size = Math.ceil(radius), step = 0.5;
  for (let v = -size; v <= size + 1e-9; v += step) {
    segment(ctx, cam.project([v, -size, 0]), cam.project([v, size, 0]), COLOURS.grid, 1, "butt");
    segment(ctx, cam.project([-size, v, 0]), cam.project([size, v, 0]), COLOURS.grid, 1, "butt");
  }
  const names = ["x", "y", "z"];
  for (let k = 0; k < 3; k++) {
    const tip = [0, 0, 0];
    tip[k] = k === 2 ? radius + 0.3 : size + 0.3;
    const s = cam.project(tip);
    arrow(ctx, cam.project([0, 0, 0]), s, COLOURS.axis, 1.8);
    label(ctx, "O" + names[k], "", s[0] + 8, s[1] + (k === 2 ? 6 : -8), COLOURS.axis, 15);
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

function sceneItems3d(cam, points, target, size) {
  const items = [];
  const p = points.map(cam.project);
  const n = points.length - 1;
  for (let i = 0; i < n; i++) {
    items.push({ depth: (p[i][2] + p[i + 1][2]) / 2, draw: (ctx) => {
      const w = Math.max(4, (cam.focal * 0.07) / ((p[i][2] + p[i + 1][2]) / 2));
      segment(ctx, p[i], p[i + 1], COLOURS.barEdge, w + 4);
      segment(ctx, p[i], p[i + 1], COLOURS.bar, w);
    } });
  }
  p.forEach((s, i) => items.push({ depth: s[2] - 1e-3, draw: (ctx) => sphere(ctx, s, cam, i, n) }));
  if (target) {
    for (const face of cubeFaces(target, size)) {
      const q = face.map(cam.project);
      const depth = q.reduce((a, s) => a + s[2], 0) / 4;
      items.push({ depth, draw: (ctx) => polygon(ctx, q) });
    }
  }
  return items.sort((a, b) => b.depth - a.depth);
}

function sphere(ctx, s, cam, i, n) {
  const radius = Math.max(4, (cam.focal * (i === 0 || i === n ? 0.075 : 0.06)) / s[2]);
  const fill = i === n ? COLOURS.effector : i === 0 ? COLOURS.root : COLOURS.joint;
  const g = ctx.createRadialGradient(s[0] - radius / 3, s[1] - radius / 3, radius / 5, s[0], s[1], radius);
  g.addColorStop(0, "#ffffff");
  g.addColorStop(1, fill);
  disc(ctx, s[0], s[1], radius, i === 0 ? COLOURS.root : g, COLOURS.jointEdge, 2);
}

function polygon(ctx, q) {
  ctx.beginPath();
  q.forEach((s, k) => (k ? ctx.lineTo(s[0], s[1]) : ctx.moveTo(s[0], s[1])));
  ctx.closePath();
  ctx.fillStyle = "rgba(215, 38, 61, 0.55)";
  ctx.fill();
  ctx.lineWidth = 1.5;
  ctx.strokeStyle = COLOURS.target;
  ctx.stroke();
}

function drawShadows(ctx, cam, points, target) {
  const ground = points.map((p) => cam.project([p[0], p[1], 0]));
  for (let i = 0; i + 1 < ground.length; i++) segment(ctx, ground[i], ground[i + 1], COLOURS.shadow, 6);
  if (target) {
    ctx.setLineDash([4, 4]);
    segment(ctx, cam.project(target), cam.project([target[0], target[1], 0]), COLOURS.target, 1, "butt");
    ctx.setLineDash([]);
    const g = cam.project([target[0], target[1], 0]);
    disc(ctx, g[0], g[1], 3, COLOURS.target);
  }
}

function drawSpace(ctx, width, height, config, frame, view) {
  const cam = camera(view, width, height, config);
  const points = frame.points || [];
  const target = frame.target;
  drawShadows(ctx, cam, points, target);
  for (const item of sceneItems3d(cam, points, target, 0.09)) item.draw(ctx);
  const n = points.length - 1;
  points.map(cam.project).forEach((s, i) => {
    const [base, sub] = pointName(i, n);
    label(ctx, base, sub, s[0] + 12, s[1] + 14, i === n ? "#b85c00" : COLOURS.text, 16);
  });
  if (target) { const s = cam.project(target); label(ctx, "t", "", s[0] + 14, s[1] - 14, COLOURS.target, 17); }
}

// ---------------------------------------------------------------- watch
function drawDial(ctx, view) {
  const o = view.toScreen([0, 0]);
  const r = 1.42 * view.scale;
  disc(ctx, o[0], o[1], r, "#fbfaf6", "#3d4651", 6);
  for (let k = 0; k < 60; k++) {
    const a = Math.PI / 2 - (2 * Math.PI * k) / 60;
    const inner = k % 5 === 0 ? 1.08 : 1.14;
    const p = view.toScreen([inner * Math.cos(a), inner * Math.sin(a)]);
    const q = view.toScreen([1.2 * Math.cos(a), 1.2 * Math.sin(a)]);
    segment(ctx, p, q, "#3d4651", k % 5 === 0 ? 4 : 1.5, "butt");
  }
  ctx.font = `bold ${Math.round(view.scale * 0.17)}px "DejaVu Sans", Arial, sans-serif`;
  ctx.textAlign = "center";
  ctx.textBaseline = "middle";
  ctx.fillStyle = "#3d4651";
  for (let h = 1; h <= 12; h++) {
    const a = Math.PI / 2 - (2 * Math.PI * h) / 12;
    const p = view.toScreen([1.31 * Math.cos(a), 1.31 * Math.sin(a)]);
    ctx.fillText(String(h), p[0], p[1]);
  }
}

function drawWatchAxes(ctx, view) {
  const o = view.toScreen([0, 0]);
  arrow(ctx, o, view.toScreen([1.0, 0]), "rgba(91, 102, 117, 0.7)", 1.5);
  arrow(ctx, o, view.toScreen([0, 1.0]), "rgba(91, 102, 117, 0.7)", 1.5);
  const x = view.toScreen([0.9, -0.1]), y = view.toScreen([-0.13, 0.88]);
  label(ctx, "x", "", x[0], x[1], COLOURS.axis, 14);
  label(ctx, "y", "", y[0], y[1], COLOURS.axis, 14);
}

function watchBackdrop(ctx, width, height) {
  const view = plane(width, height, 1.55);
  drawDial(ctx, view);
  drawWatchAxes(ctx, view);
}

function drawWatch(ctx, width, height, config, frame) {
  const view = plane(width, height, 1.55);
  const o = view.toScreen([0, 0]);
  if (frame.hour) segment(ctx, o, view.toScreen(frame.hour), COLOURS.hour, 9);
  const points = frame.points || [];
  if (points.length === 2) {
    const tip = view.toScreen(points[1]);
    segment(ctx, o, tip, COLOURS.minute, 6);
    disc(ctx, tip[0], tip[1], 7, COLOURS.effector, COLOURS.barEdge, 2);
    label(ctx, "e", "", tip[0] + 10, tip[1] + 14, "#b85c00", 16);
  }
  disc(ctx, o[0], o[1], 8, COLOURS.root);
  label(ctx, "O", "", o[0] - 22, o[1] + 16, COLOURS.axis, 15);
}

// ---------------------------------------------------------------- the view
function setAttributes(root, kind, frame) {
  const points = frame.points || [];
  root.dataset.kind = kind;
  root.dataset.frame = String(frame.frame || 0);
  root.dataset.effector = JSON.stringify(points.length ? points[points.length - 1] : null);
  root.dataset.target = JSON.stringify(frame.target || null);
  root.dataset.distance = String(Number.isFinite(frame.distance) ? frame.distance : 0);
  root.dataset.playing = frame.playing ? "true" : "false";
  root.dataset.error = frame.error || "";
  root.dataset.keys = String(frame.keys || 0);
}

// What does not move between frames (grid, axes, dial; the 3D ground for one
// orbit position) is drawn once into an offscreen canvas, then copied each frame.
function drawBackdrop(ctx, kind, width, height, config, view) {
  if (kind === "chain3d") {
    drawGround(ctx, camera(view, width, height, config), config.reach || config.extent || 3);
  }
  else if (kind === "watch") watchBackdrop(ctx, width, height);
  else planeBackdrop(ctx, width, height, config);
}

function backdrop(cache, kind, width, height, ratio, config, view) {
  const key = JSON.stringify([kind, width, height, ratio, config,
    kind === "chain3d" ? [view.yaw, view.pitch] : null]);
  if (cache.key !== key) {
    cache.canvas = cache.canvas || document.createElement("canvas");
    cache.canvas.width = Math.round(width * ratio);
    cache.canvas.height = Math.round(height * ratio);
    const ctx = cache.canvas.getContext("2d");
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    ctx.fillStyle = COLOURS.paper;
    ctx.fillRect(0, 0, width, height);
    drawBackdrop(ctx, kind, width, height, config, view);
    cache.key = key;
  }
  return cache.canvas;
}

function paint(canvas, kind, config, frame, view, cache) {
  const ratio = window.devicePixelRatio || 1;
  const width = config.width || 640, height = config.height || 480;
  if (canvas.width !== Math.round(width * ratio)) {
    canvas.width = Math.round(width * ratio);
    canvas.height = Math.round(height * ratio);
    canvas.style.width = `${width}px`;
    canvas.style.height = `${height}px`;
  }
  const ctx = canvas.getContext("2d");
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.drawImage(backdrop(cache, kind, width, height, ratio, config, view), 0, 0);
  ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
  if (kind === "chain3d") drawSpace(ctx, width, height, config, frame, view);
  else if (kind === "watch") drawWatch(ctx, width, height, config, frame);
  else drawPlane(ctx, width, height, config, frame);
}

function orbit(canvas, view, redraw) {
  let last = null;
  canvas.addEventListener("pointerdown", (event) => {
    last = [event.clientX, event.clientY];
    canvas.setPointerCapture(event.pointerId);
    canvas.focus();
  });
  canvas.addEventListener("pointermove", (event) => {
    if (!last) return;
    view.yaw -= (event.clientX - last[0]) * 0.01;
    view.pitch = Math.max(-0.2, Math.min(1.5, view.pitch + (event.clientY - last[1]) * 0.01));
    last = [event.clientX, event.clientY];
    redraw();
  });
  const release = () => { last = null; };
  canvas.addEventListener("pointerup", release);
  canvas.addEventListener("pointercancel", release);
}

// Each key press (auto-repeats included) moves the target by one step in the kernel.
function keyboard(canvas, model) {
  let seq = 0;
  canvas.addEventListener("keydown", (event) => {
    const key = KEYS[event.key];
    if (!key || event.ctrlKey || event.metaKey || event.altKey) return;
    event.preventDefault();
    event.stopPropagation();
    seq += 1;
    model.send({ type: "key", key, seq });
  });
  // JupyterLab focuses the notebook on mousedown: take the focus back once the click is over.
  canvas.addEventListener("pointerdown", () => canvas.focus());
  canvas.addEventListener("click", () => canvas.focus());
}

// The readout is for eyes: at most READOUT_HZ text changes a second (the last one
// always shown), so that a 60 Hz loop does not re-lay out the page every frame.
const READOUT_HZ = 12;

function readoutWriter(readout) {
  let due = 0, timer = null, text = null;
  const write = () => {
    timer = null;
    if (readout.textContent !== text) readout.textContent = text;
    due = performance.now() + 1000 / READOUT_HZ;
  };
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

// Frames arrive as custom messages and are drawn at once, one paint per message.
function render({ model, el }) {
  const root = makeElement("div", "ccd-scene", el);
  root.setAttribute("data-lm-suppress-shortcuts", "true");
  root.setAttribute("data-p-suppress-shortcuts", "true");
  const banner = makeElement("div", "ccd-banner", root);
  const canvas = makeElement("canvas", "ccd-canvas", root);
  canvas.tabIndex = 0;
  const readout = makeElement("div", "ccd-readout", root);
  const hint = makeElement("div", "ccd-hint", root);
  const kind = model.get("kind");
  hint.textContent = HINTS[kind] || "";
  const view = { yaw: -2.2, pitch: 0.42 }, cache = {};
  const showReadout = readoutWriter(readout), showBanner = bannerWriter(banner);
  let frame = model.get("first_frame") || {};
  const redraw = () => {
    setAttributes(root, kind, frame);
    showBanner(frame.error || "", Boolean(frame.calm));
    showReadout(frame.lines);
    paint(canvas, kind, model.get("config") || {}, frame, view, cache);
  };
  const onMessage = (msg) => {
    if (msg && msg.type === "frame" && msg.frame) { frame = msg.frame; redraw(); }
  };
  const onFirstFrame = () => { frame = model.get("first_frame") || {}; redraw(); };
  keyboard(canvas, model);
  if (kind === "chain3d") orbit(canvas, view, redraw);
  model.on("msg:custom", onMessage);
  model.on("change:first_frame", onFirstFrame);
  model.on("change:config", redraw);
  redraw();
  model.send({ type: "view", open: true });
  return () => {
    model.off("msg:custom", onMessage);
    model.off("change:first_frame", onFirstFrame);
    model.off("change:config", redraw);
    model.send({ type: "view", open: false });
  };
}

export default { render };
