// The explorer: examples, a scene editor validated by the server as you type, renders
// followed over server-sent events, the image with zoom and pan, and a pixel's ray tree.

import { sceneCamera, clipNear, treeSegments, sceneReach, locatePath, segmentColour } from "./geometry.js";
import { renderTree, markTree, renderSum, nodeAt, fmt } from "./tree.js";
import { View3D } from "./view3d.js";

const $ = (id) => document.getElementById(id);
const state = {
  scene: null, sceneText: "", job: null, image: null, classes: null, zoom: 1, pan: [0, 0],
  tree: null, segments: [], selected: null, hovered: null, pixel: null, follow: null,
};
const view3d = new View3D($("view3d"));

// ---- HTTP ---------------------------------------------------------------------------

function headers(extra = {}) {
  const key = $("api-key").value.trim();
  return key ? { ...extra, Authorization: `Bearer ${key}` } : extra;
}

/// The error body's message and path, or the status line.
async function problem(resp) {
  try {
    const body = await resp.json();
    if (body?.error) return body.error;
  } catch { /* not JSON */ }
  return { code: String(resp.status), message: `${resp.status} ${resp.statusText}`, path: null };
}

async function api(path, opts = {}) {
  const resp = await fetch(path, { ...opts, headers: headers(opts.headers) });
  if (!resp.ok) {
    const err = await problem(resp);
    const e = new Error(err.message);
    Object.assign(e, { status: resp.status, code: err.code, path: err.path });
    throw e;
  }
  return resp;
}

// ---- examples and the editor --------------------------------------------------------

async function loadExamples() {
  const sel = $("examples");
  try {
    const { examples } = await (await api("/v1/examples")).json();
    sel.replaceChildren(new Option("(choose an example)", ""));
    for (const e of examples) sel.append(new Option(`${e.name} — ${e.title}`, e.name));
    const first = new URLSearchParams(location.search).get("example") || "whitted";
    if (examples.some((e) => e.name === first)) { sel.value = first; await loadExample(first); }
  } catch (e) {
    sel.replaceChildren(new Option(`examples unavailable: ${e.message}`, ""));
  }
}

async function loadExample(name) {
  const text = await (await api(`/v1/examples/${encodeURIComponent(name)}`)).text();
  let pretty = text;
  // Small scenes are shown indented; a large mesh stays as it is.
  if (text.length < 40000) { try { pretty = JSON.stringify(JSON.parse(text), null, 2); } catch { /* keep */ } }
  $("editor").value = pretty;
  validateSoon(0);
}

let validateTimer = 0, validateSeq = 0;
function validateSoon(delay = 350) {
  clearTimeout(validateTimer);
  validateTimer = setTimeout(validate, delay);
}

async function validate() {
  const text = $("editor").value, seq = ++validateSeq, out = $("validation");
  try {
    const r = await api("/v1/validate", { method: "POST", headers: { "Content-Type": "application/json" }, body: text });
    const v = await r.json();
    if (seq !== validateSeq) return;
    out.className = "ok";
    out.textContent = `valid: ${v.width} × ${v.height}, at most ${v.estimated_max_rays.toExponential(2)} rays`;
    out.dataset.state = "valid";
  } catch (e) {
    if (seq !== validateSeq) return;
    out.className = "bad";
    out.dataset.state = "invalid";
    out.replaceChildren();
    if (e.path !== null && e.path !== undefined && e.path !== "") {
      const code = document.createElement("code");
      code.textContent = e.path;
      code.dataset.path = e.path;
      out.append("at ", code, ": ");
    }
    out.append(e.message.replace(/^[^:]*: /, e.path ? "" : "$&"));
    const span = e.path ? locatePath(text, e.path) : null;
    if (span) {
      const b = document.createElement("button");
      b.type = "button"; b.textContent = "show";
      b.addEventListener("click", () => { const ed = $("editor"); ed.focus(); ed.setSelectionRange(span[0], span[1]); });
      out.append(b);
    }
  }
}

// ---- rendering -----------------------------------------------------------------------

function setStatus(text) { $("job-status").textContent = text; }

async function render() {
  const text = $("editor").value;
  let scene;
  try { scene = JSON.parse(text); } catch (e) { setStatus(`not JSON: ${e.message}`); return; }
  stopFollowing();
  $("render").disabled = true;
  $("progress").value = 0;
  setStatus("submitting…");
  try {
    const q = $("use-cache").checked ? "" : "?cache=false";
    const r = await api(`/v1/renders${q}`, { method: "POST", headers: { "Content-Type": "application/json" }, body: text });
    const job = await r.json();
    state.job = job; state.scene = scene; state.sceneText = text;
    $("cancel").disabled = false;
    showJob(job);
    follow(job.id);
  } catch (e) {
    setStatus(`refused (${e.status}): ${e.message}`);
    $("render").disabled = false;
  }
}

function showJob(job) {
  $("progress").value = job.progress;
  const pct = `${Math.round(job.progress * 100)}%`;
  const extra = job.cached ? " (from the cache)" : job.queue_position ? ` (#${job.queue_position} in the queue)` : "";
  setStatus(`${job.status} ${job.status === "running" ? pct : ""}${extra}${job.error ? `: ${job.error}` : ""}`);
  $("job-status").dataset.status = job.status;
}

function stopFollowing() { if (state.follow) { state.follow.abort(); state.follow = null; } }

/// The job's event stream (read with fetch, which can send the API key): progress events,
/// then one status event with the final job.
async function follow(id) {
  const ctl = new AbortController();
  state.follow = ctl;
  try {
    const r = await api(`/v1/renders/${id}/events`, { signal: ctl.signal });
    const reader = r.body.getReader(), dec = new TextDecoder();
    let buf = "";
    for (;;) {
      const { value, done } = await reader.read();
      if (done) break;
      buf += dec.decode(value, { stream: true });
      let cut;
      while ((cut = buf.indexOf("\n\n")) >= 0) {
        const chunk = buf.slice(0, cut); buf = buf.slice(cut + 2);
        let event = "message", data = "";
        for (const line of chunk.split("\n")) {
          if (line.startsWith("event:")) event = line.slice(6).trim();
          else if (line.startsWith("data:")) data += line.slice(5).trim();
        }
        if (!data) continue;
        const payload = JSON.parse(data);
        if (event === "progress") showJob({ ...state.job, ...payload });
        if (event === "status") await finished(payload);
      }
    }
  } catch (e) {
    if (e.name !== "AbortError") setStatus(`lost the job's events: ${e.message}`);
  } finally {
    if (state.follow === ctl) state.follow = null;
  }
}

async function finished(job) {
  state.job = job;
  showJob(job);
  $("cancel").disabled = true;
  $("render").disabled = false;
  renderStats(job);
  if (job.status !== "done") return;
  const png = await (await api(`/v1/renders/${job.id}/image`)).blob();
  state.image = await createImageBitmap(png);
  state.classes = null;
  $("show-classes").disabled = true;
  $("classes-legend").hidden = true;
  if (state.scene?.render?.adaptive) {
    try {
      const grey = await createImageBitmap(await (await api(`/v1/renders/${job.id}/classes`)).blob());
      state.classes = colourClasses(grey);
      $("show-classes").disabled = false;
      $("classes-legend").hidden = false;
    } catch { /* not kept for this job */ }
  }
  $("viewport-hint").hidden = true;
  state.tree = null; state.segments = []; state.selected = null; state.pixel = null;
  resetView();
  view3d.setScene(state.scene);
  view3d.setRays([]);
  $("canvas").dataset.ready = "true";
}

/// The grey class map (85 smooth, 170 checked, 255 refined) as a translucent overlay.
function colourClasses(grey) {
  const c = new OffscreenCanvas(grey.width, grey.height), g = c.getContext("2d");
  g.drawImage(grey, 0, 0);
  const img = g.getImageData(0, 0, grey.width, grey.height), d = img.data;
  const colours = { 85: [74, 163, 255, 70], 170: [255, 211, 74, 150], 255: [255, 74, 74, 170] };
  for (let i = 0; i < d.length; i += 4) {
    const k = colours[d[i]] || [0, 0, 0, 0];
    d[i] = k[0]; d[i + 1] = k[1]; d[i + 2] = k[2]; d[i + 3] = k[3];
  }
  g.putImageData(img, 0, 0);
  return c;
}

async function cancel() {
  if (!state.job) return;
  $("cancel").disabled = true;
  try {
    const r = await api(`/v1/renders/${state.job.id}`, { method: "DELETE" });
    if (r.status === 200) { const job = await r.json(); stopFollowing(); await finished(job); }
  } catch (e) { setStatus(`cancel failed: ${e.message}`); }
}

function renderStats(job) {
  const root = $("panel-stats");
  root.replaceChildren();
  const table = (title, rows) => {
    const t = document.createElement("table");
    const cap = t.createCaption(); cap.textContent = title; cap.className = "meta";
    for (const [k, v] of rows) { const tr = t.insertRow(); tr.insertCell().textContent = k; const td = tr.insertCell(); td.textContent = v; td.dataset.stat = k; }
    root.append(t);
  };
  const s = job.stats;
  table("job", [["id", job.id], ["status", job.status], ["size", `${job.width} × ${job.height}`],
    ["queued", `${job.timings.queued_ms} ms`], ["render", job.timings.render_ms === null ? "—" : `${job.timings.render_ms} ms`],
    ["cached", String(job.cached)], ["ray bound", job.estimated_max_rays.toExponential(2)]]);
  const total = s.rays.primary + s.rays.shadow + s.rays.reflection + s.rays.refraction;
  table("rays by kind", [...Object.entries(s.rays), ["total", total]]);
  table("branch endings", Object.entries(s.terminated));
  if (s.pixels.smooth + s.pixels.checked + s.pixels.refined > 0) table("adaptive pixels", Object.entries(s.pixels));
}

// ---- the image: zoom, pan, overlay -----------------------------------------------------

function resetView() {
  const vp = $("viewport");
  state.zoom = 1;
  if (state.image) state.pan = [Math.round((vp.clientWidth - state.image.width) / 2), Math.round((vp.clientHeight - state.image.height) / 2)];
  draw();
}

function zoomAt(f, sx, sy) {
  const z = Math.min(64, Math.max(0.05, state.zoom * f));
  state.pan = [sx - ((sx - state.pan[0]) * z) / state.zoom, sy - ((sy - state.pan[1]) * z) / state.zoom];
  state.zoom = z;
  draw();
}

const toScreen = ([x, y]) => [x * state.zoom + state.pan[0], y * state.zoom + state.pan[1]];

function draw() {
  const cv = $("canvas"), vp = $("viewport"), dpr = window.devicePixelRatio || 1;
  const w = vp.clientWidth, h = vp.clientHeight;
  if (cv.width !== Math.round(w * dpr) || cv.height !== Math.round(h * dpr)) { cv.width = Math.round(w * dpr); cv.height = Math.round(h * dpr); }
  const ctx = cv.getContext("2d");
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.clearRect(0, 0, cv.width, cv.height);
  $("zoom-level").textContent = `${Math.round(state.zoom * 100)}%`;
  if (!state.image) return;
  ctx.imageSmoothingEnabled = false;
  ctx.setTransform(dpr * state.zoom, 0, 0, dpr * state.zoom, dpr * state.pan[0], dpr * state.pan[1]);
  ctx.drawImage(state.image, 0, 0);
  if (state.classes && $("show-classes").checked) ctx.drawImage(state.classes, 0, 0);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  if (state.pixel) {
    const [x, y] = toScreen(state.pixel), s = Math.max(state.zoom, 3);
    ctx.strokeStyle = "#ff00ff"; ctx.lineWidth = 1.5;
    ctx.strokeRect(x - (s - state.zoom) / 2 - 1, y - (s - state.zoom) / 2 - 1, s + 2, s + 2);
  }
  if ($("show-rays").checked && state.segments.length) drawRays(ctx);
}

/// The tree's rays over the image: hit points projected back through the scene's camera;
/// segments behind the eye are cut at a near plane, the canvas clips the rest.
function drawRays(ctx) {
  const cam = sceneCamera(state.scene.camera);
  const near = 1e-6 * Math.max(1, Math.hypot(...cam.eye));
  for (const seg of state.segments) {
    const clipped = clipNear(cam.toView(seg.from), cam.toView(seg.to), near);
    if (!clipped) continue;
    const [a, b] = clipped.map((p) => toScreen(cam.project(p)));
    const on = state.selected && (seg.path === state.selected || seg.path.startsWith(state.selected + "."));
    const hover = state.hovered === seg.path;
    ctx.globalAlpha = state.selected && !on && !hover ? 0.3 : 1;
    ctx.strokeStyle = segmentColour(seg);
    ctx.lineWidth = hover ? 3.5 : on ? 2.2 : 1.3;
    ctx.setLineDash(seg.kind === "shadow" ? [4, 3] : []);
    ctx.beginPath(); ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]); ctx.stroke();
    if (seg.kind !== "shadow" && seg.node.hit) {
      ctx.setLineDash([]); ctx.beginPath(); ctx.arc(b[0], b[1], hover ? 4 : 2.5, 0, 2 * Math.PI); ctx.fillStyle = ctx.strokeStyle; ctx.fill();
    }
  }
  ctx.globalAlpha = 1; ctx.setLineDash([]);
}

function pixelAt(e) {
  const r = $("viewport").getBoundingClientRect();
  const x = Math.floor((e.clientX - r.left - state.pan[0]) / state.zoom);
  const y = Math.floor((e.clientY - r.top - state.pan[1]) / state.zoom);
  if (!state.image || x < 0 || y < 0 || x >= state.image.width || y >= state.image.height) return null;
  return [x, y];
}

// ---- a pixel's ray tree --------------------------------------------------------------

async function trace(x, y) {
  if (!state.job || state.job.status !== "done") return;
  state.pixel = [x, y];
  $("pixel-x").value = x; $("pixel-y").value = y;
  draw();
  const panel = $("panel-tree");
  panel.replaceChildren(Object.assign(document.createElement("p"), { className: "hint", textContent: `tracing pixel ${x}, ${y}…` }));
  try {
    const tree = await (await api(`/v1/renders/${state.job.id}/trace?x=${x}&y=${y}`)).json();
    state.tree = tree;
    state.segments = treeSegments(tree, sceneReach(state.scene));
    renderTree(panel, tree, state.scene, { select, hover });
    select("0");
    view3d.setRays(state.segments);
  } catch (e) {
    panel.replaceChildren(Object.assign(document.createElement("p"), { className: "error", textContent: `no tree: ${e.message}` }));
  }
}

function select(path) {
  state.selected = path;
  markTree($("panel-tree"), state.selected, state.hovered);
  renderSum($("panel-sum"), state.tree, path, (p) => {
    const d = $("panel-tree").querySelector(`details[data-path="${p}"]`);
    for (let e = d; e; e = e.parentElement?.closest("details")) e.open = true;
    select(p);
  });
  view3d.setHighlight(state.selected, state.hovered);
  draw();
}

function hover(path) {
  state.hovered = path;
  markTree($("panel-tree"), state.selected, state.hovered);
  view3d.setHighlight(state.selected, state.hovered);
  draw();
}

// ---- wiring --------------------------------------------------------------------------

function tabs() {
  const all = [...document.querySelectorAll('[role="tab"]')];
  const show = (tab) => {
    for (const t of all) {
      const on = t === tab;
      t.setAttribute("aria-selected", String(on));
      t.tabIndex = on ? 0 : -1;
      $(t.getAttribute("aria-controls")).hidden = !on;
    }
    if (tab.id === "tab-3d") view3d.draw();
  };
  all.forEach((t, i) => {
    t.addEventListener("click", () => show(t));
    t.addEventListener("keydown", (e) => {
      const j = e.key === "ArrowRight" ? (i + 1) % all.length : e.key === "ArrowLeft" ? (i + all.length - 1) % all.length : -1;
      if (j >= 0) { all[j].focus(); show(all[j]); }
    });
  });
  show(all[0]);
}

function wire() {
  $("api-key").value = localStorage.getItem("raytree.key") || "";
  $("api-key").addEventListener("change", () => { localStorage.setItem("raytree.key", $("api-key").value.trim()); loadExamples(); });
  $("examples").addEventListener("change", (e) => { if (e.target.value) loadExample(e.target.value); });
  $("editor").addEventListener("input", () => validateSoon());
  $("render").addEventListener("click", render);
  $("cancel").addEventListener("click", cancel);
  $("zoom-in").addEventListener("click", () => zoomAt(2, $("viewport").clientWidth / 2, $("viewport").clientHeight / 2));
  $("zoom-out").addEventListener("click", () => zoomAt(0.5, $("viewport").clientWidth / 2, $("viewport").clientHeight / 2));
  $("zoom-reset").addEventListener("click", resetView);
  $("show-rays").addEventListener("change", draw);
  $("show-classes").addEventListener("change", draw);
  $("pixel-form").addEventListener("submit", (e) => {
    e.preventDefault();
    trace(Number($("pixel-x").value), Number($("pixel-y").value));
  });
  const vp = $("viewport");
  let drag = null;
  vp.addEventListener("pointerdown", (e) => { drag = { x: e.clientX, y: e.clientY, pan: [...state.pan], moved: false }; vp.setPointerCapture(e.pointerId); });
  vp.addEventListener("pointermove", (e) => {
    const p = pixelAt(e);
    $("pixel-readout").textContent = p ? `(${p[0]}, ${p[1]})` : "";
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    if (Math.abs(dx) + Math.abs(dy) > 3) drag.moved = true;
    if (drag.moved) { state.pan = [drag.pan[0] + dx, drag.pan[1] + dy]; draw(); }
  });
  vp.addEventListener("pointerup", (e) => {
    const wasDrag = drag?.moved; drag = null;
    if (!wasDrag) { const p = pixelAt(e); if (p) trace(p[0], p[1]); }
  });
  vp.addEventListener("wheel", (e) => {
    e.preventDefault();
    const r = vp.getBoundingClientRect();
    zoomAt(Math.exp(-e.deltaY * 0.002), e.clientX - r.left, e.clientY - r.top);
  }, { passive: false });
  vp.addEventListener("keydown", (e) => {
    const step = 40, moves = { ArrowLeft: [step, 0], ArrowRight: [-step, 0], ArrowUp: [0, step], ArrowDown: [0, -step] };
    if (moves[e.key]) { state.pan = [state.pan[0] + moves[e.key][0], state.pan[1] + moves[e.key][1]]; draw(); e.preventDefault(); }
    if (e.key === "+" || e.key === "=") zoomAt(2, vp.clientWidth / 2, vp.clientHeight / 2);
    if (e.key === "-") zoomAt(0.5, vp.clientWidth / 2, vp.clientHeight / 2);
    if (e.key === "0") resetView();
  });
  new ResizeObserver(draw).observe(vp);
  tabs();
}

wire();
loadExamples();

// For scripts driving the page (the browser tests), and for the curious at the console.
window.raytree = { state, nodeAt, fmt };
