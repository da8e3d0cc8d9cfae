// The explorer: examples, a scene editor validated by the server as you type, renders
// followed over server-sent events (a coarse pass shown first), the image fitted to its
// pane with zoom about the pointer, pan and a pixel readout, a pixel's ray tree (its sum,
// its ranked contributions, its rays in 2D and 3D), two renders compared, and the state in
// the URL.

import { sceneCamera, clipNear, clipRect, treeSegments, sceneReach, locatePath, segmentColour } from "./geometry.js";
import { TreeView, renderNode, renderSum, renderHistory, renderCompareTrees, firstDifference, nodeAt, allPaths, fmt, fmtc, el, objectName } from "./tree.js";
import { View3D } from "./view3d.js";
import { SceneEditor, formatScene } from "./editor.js";
import { isNff, readNff, coarseJson } from "./formats.js";

const $ = (id) => document.getElementById(id);
const state = {
  scene: null, sceneText: "", sceneNff: false, example: null, exampleText: null,
  job: null, image: null, pixels: null, preview: null, classes: null, lastStats: null,
  view: { zoom: 1, pan: [0, 0], fit: true },
  tree: null, segments: [], selected: null, hovered: null, pixel: null, cursor: null, follow: null,
  pinned: null, treeA: null, diff: null, mode: "b", pending: null, timing: null,
};
const GAP = 12;
const NFF_EXAMPLES = [{ name: "spd-balls", title: "SPD “balls” (sphereflake), as NFF", href: "/explorer/balls.nff" }];

// ---- the API key --------------------------------------------------------------------
// Kept for the tab (sessionStorage) unless "remember on this device" is ticked, which keeps
// it in localStorage. Changing it never touches the scene being edited.

const KEY = "raytree.key";
function loadKey() {
  const remembered = localStorage.getItem(KEY);
  $("remember-key").checked = remembered !== null;
  $("api-key").value = remembered ?? sessionStorage.getItem(KEY) ?? "";
  keyState();
}
function saveKey() {
  const key = $("api-key").value.trim();
  sessionStorage.removeItem(KEY); localStorage.removeItem(KEY);
  if (key) ($("remember-key").checked ? localStorage : sessionStorage).setItem(KEY, key);
  keyState();
}
function keyState(problem) {
  const key = $("api-key").value.trim();
  $("key-state").textContent = problem ?? (key ? ($("remember-key").checked ? "(set, remembered)" : "(set for this tab)") : "");
}

function headers(extra = {}) {
  const key = $("api-key").value.trim();
  return key ? { ...extra, Authorization: `Bearer ${key}` } : extra;
}

/// The error body's code, message and path, or the status line.
async function problem(resp) {
  try {
    const body = await resp.json();
    if (body?.error) return body.error;
  } catch { /* not JSON */ }
  return { code: String(resp.status), message: `${resp.status} ${resp.statusText}`, path: null };
}

async function api(path, opts = {}) {
  const sentKey = Boolean($("api-key").value.trim());
  const resp = await fetch(path, { ...opts, headers: headers(opts.headers) });
  if (!resp.ok) {
    const err = await problem(resp);
    let message = err.message;
    if (resp.status === 401) {
      // The server answers both alike; the page knows which it was.
      message = sentKey ? "the server does not accept this API key (wrong, or no longer valid): check it under “API key”"
        : "this server needs an API key: enter it under “API key”";
      keyState(sentKey ? "(not accepted)" : "(needed)");
      if (!sentKey) $("settings").open = true;
    }
    const e = new Error(message);
    Object.assign(e, { status: resp.status, code: err.code, path: err.path });
    throw e;
  }
  return resp;
}

// ---- examples, opening and the editor -----------------------------------------------------

const editor = new SceneEditor($("editor"), { onChange: (t) => edited(t), label: "Scene (JSON or NFF)", describedBy: "validation" });

async function loadExamples() {
  const sel = $("examples");
  try {
    const { examples } = await (await api("/v1/examples")).json();
    sel.replaceChildren(new Option("(your scene)", ""));
    const json = el("optgroup", { label: "scene v1 (JSON)" }), nff = el("optgroup", { label: "NFF (Standard Procedural Databases)" });
    for (const e of examples) json.append(new Option(`${e.name} — ${e.title}`, e.name));
    for (const e of NFF_EXAMPLES) nff.append(new Option(`${e.name} — ${e.title}`, e.name));
    sel.append(json, nff);
    state.examples = examples;
    return true;
  } catch (e) {
    sel.replaceChildren(new Option(`examples unavailable: ${e.message}`, ""));
    return false;
  }
}

async function loadExample(name) {
  const nffEx = NFF_EXAMPLES.find((e) => e.name === name);
  const resp = nffEx ? await fetch(nffEx.href) : await api(`/v1/examples/${encodeURIComponent(name)}`);
  const text = await resp.text();
  let shown = text;
  if (!nffEx && text.length < 2_000_000) { try { shown = formatScene(JSON.parse(text), "", editor.columns()); } catch { /* keep */ } }
  setScene(shown, { example: name });
}

/// Put a scene in the editor: from an example (named in the selector) or from outside.
function setScene(text, { example = null } = {}) {
  state.example = example; state.exampleText = example ? text : null;
  const nff = isNff(text);
  editor.set(text, { nff });
  $("examples").value = example ?? "";
  edited(text, true);
}

function edited(text, fresh = false) {
  const nff = isNff(text);
  if (nff !== editor.nff) editor.setNff(nff);
  $("scene-format").textContent = nff ? "NFF" : "JSON";
  // Once the text is no longer the example's, the selector no longer names it.
  if (!fresh && state.example && text !== state.exampleText) { state.example = null; $("examples").value = ""; }
  // Until the server has answered for this text, no earlier answer stands.
  $("validation").dataset.state = "checking";
  validateSoon(fresh ? 0 : 350);
  writeUrl();
}

async function openFile(file) {
  const text = await file.text();
  if (!isNff(text) && text.length < 2_000_000) { try { setScene(formatScene(JSON.parse(text), "", editor.columns())); return; } catch { /* show it as it is */ } }
  setScene(text);
}

let validateTimer = 0, validateSeq = 0;
function validateSoon(delay = 350) {
  clearTimeout(validateTimer);
  validateTimer = setTimeout(validate, delay);
}

/// Where a JSON.parse error is: an offset, from "position N" or "line L column C".
function syntaxPosition(text, err) {
  const lc = /line (\d+) column (\d+)/.exec(err.message);
  if (lc) return editor.offset(Number(lc[1]), Number(lc[2]));
  const p = /position (\d+)/.exec(err.message);
  return p ? Number(p[1]) : text.length;
}

function showProblem({ where, message, from, to, path }) {
  const out = $("validation");
  out.className = "bad"; out.dataset.state = "invalid";
  out.replaceChildren();
  if (path) { const code = el("code", { "data-path": path, text: path }); out.append("at ", code, " ") }
  if (where) out.append(el("span", { class: "where", "data-line": String(where.line), "data-column": String(where.column), text: `(line ${where.line}, column ${where.column})` }), ": ");
  out.append(message);
  if (from !== undefined) {
    const b = el("button", { type: "button", id: "show-error", text: "show" });
    b.addEventListener("click", () => editor.reveal(from, to));
    out.append(" ", b);
    editor.mark([{ from, to, message }]);
  } else editor.mark([]);
}

async function validate() {
  const text = editor.text, seq = ++validateSeq, out = $("validation"), nff = isNff(text);
  if (!text.trim()) { out.className = ""; out.dataset.state = ""; out.textContent = "Paste or open a scene (JSON or NFF), or choose an example."; editor.mark([]); return; }
  if (!nff) {
    try { JSON.parse(text); } catch (e) {
      const at = syntaxPosition(text, e), where = editor.lineCol(at);
      showProblem({ where, message: `not JSON: ${e.message.replace(/ in JSON at position \d+.*$/, "").replace(/^JSON\.parse: /, "")}`, from: at, to: at + 1 });
      return;
    }
  }
  try {
    const r = await api("/v1/validate", { method: "POST", headers: { "Content-Type": nff ? "application/x-nff" : "application/json" }, body: text });
    const v = await r.json();
    if (seq !== validateSeq || editor.text !== text) return;
    out.className = "ok"; out.dataset.state = "valid";
    out.textContent = `valid${nff ? " NFF" : ""}: ${v.width} × ${v.height}, at most ${v.estimated_max_rays.toExponential(2)} rays${v.warnings?.length ? ` · ${v.warnings.length} warning(s): ${v.warnings.map((w) => w.message).join("; ")}` : ""}`;
    editor.mark([]);
  } catch (e) {
    if (seq !== validateSeq || editor.text !== text) return;
    let from, to, where;
    const span = e.path ? locatePath(text, e.path) : null;
    const lc = /line (\d+)(?:,? column (\d+))?/.exec(e.message);
    if (span) [from, to] = span;
    else if (lc) { from = editor.offset(Number(lc[1]), Number(lc[2] || 1)); to = from + 1; }
    if (from !== undefined) where = editor.lineCol(from);
    const message = e.path ? e.message.replace(new RegExp(`^${e.path.replace(/[.*+?^${}()|[\]\\]/g, "\\$&")}: `), "") : e.message;
    showProblem({ where, message, from, to, path: e.path || null });
  }
}

// ---- rendering -----------------------------------------------------------------------

function setStatus(text) { $("job-status").textContent = text; }

/// The scene the page draws rays with: the JSON, or the NFF read here.
function drawable(text) {
  if (isNff(text)) { try { return readNff(text); } catch { return null; } }
  try { return JSON.parse(text); } catch { return null; }
}

async function render() {
  const text = editor.text, nff = isNff(text);
  const scene = drawable(text);
  if (!scene) { setStatus("the scene does not read: see the message under the editor"); validate(); return; }
  stopFollowing();
  $("render").disabled = true;
  $("progress").value = 0;
  setStatus("submitting…");
  const ct = { "Content-Type": nff ? "application/x-nff" : "application/json" };
  const q = $("use-cache").checked ? "" : "?cache=false";
  // A new render: its image replaces the last one, clicks trace its scene at once.
  state.scene = scene; state.sceneText = text; state.sceneNff = nff; state.job = null;
  state.image = null; state.pixels = null; state.preview = null; state.classes = null; state.diff = null;
  state.tree = null; state.segments = []; state.selected = null; state.pixel = null;
  state.frameSize = [scene.camera.width, scene.camera.height];
  $("canvas").dataset.ready = "false";
  $("viewport-hint").hidden = true;
  fitSoon();
  try {
    // The coarse pass: the scene at 1/8 of its size, one sample a pixel, shown scaled up while
    // the job runs (JSON scenes big enough for it to matter).
    if (!nff && scene.camera.width * scene.camera.height >= 40000) {
      const coarse = coarseJson(scene, 8);
      const r = await api(`/v1/renders?wait=true${q ? "&cache=false" : ""}`, { method: "POST", headers: ct, body: JSON.stringify(coarse) });
      if (r.headers.get("content-type")?.startsWith("image/png")) {
        state.preview = await createImageBitmap(await r.blob());
        draw();
      }
    }
    const r = await api(`/v1/renders${q}`, { method: "POST", headers: ct, body: text });
    const job = await r.json();
    state.job = job; state.lastStats = null;
    try { sessionStorage.setItem(`raytree.scene.${job.id}`, text); } catch { /* full */ }
    $("cancel").disabled = false;
    showJob(job);
    writeUrl();
    follow(job.id);
  } catch (e) {
    setStatus(`refused (${e.status ?? "?"}): ${e.message}`);
    $("render").disabled = false;
  }
}

function showJob(job) {
  $("progress").value = job.progress;
  const pct = `${Math.round(job.progress * 100)}%`;
  const extra = job.cached ? " (from the cache)" : job.queue_position ? ` (#${job.queue_position} in the queue)` : "";
  const preview = job.status === "running" && state.preview ? " · coarse preview shown" : "";
  setStatus(`${job.status} ${job.status === "running" ? pct : ""}${extra}${preview}${job.error ? `: ${job.error}` : ""}`);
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
        if (event === "progress") {
          if (payload.stats) state.lastStats = payload.stats;
          if (state.job?.id === payload.id) state.job = { ...state.job, ...payload };
          showJob(state.job);
        }
        if (event === "status") await finished(payload);
      }
    }
  } catch (e) {
    if (e.name !== "AbortError") setStatus(`lost the job's events: ${e.message}`);
  } finally {
    if (state.follow === ctl) state.follow = null;
  }
}

/// A PNG as a bitmap and its exact bytes (no colour conversion: the readout and the
/// difference read the file's values).
async function decodePng(blob) {
  const bmp = await createImageBitmap(blob, { colorSpaceConversion: "none", premultiplyAlpha: "none" });
  const c = new OffscreenCanvas(bmp.width, bmp.height), g = c.getContext("2d", { willReadFrequently: true });
  g.drawImage(bmp, 0, 0);
  return { bitmap: bmp, pixels: g.getImageData(0, 0, bmp.width, bmp.height).data, blob };
}

async function finished(job) {
  state.job = job;
  showJob(job);
  $("cancel").disabled = true;
  $("render").disabled = false;
  renderStats(job);
  if (job.status !== "done") { state.preview = null; draw(); return; }
  const png = await decodePng(await (await api(`/v1/renders/${job.id}/image`)).blob());
  state.image = png.bitmap; state.pixels = png.pixels; state.png = png.blob; state.preview = null;
  state.frameSize = [png.bitmap.width, png.bitmap.height];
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
  $("pin").disabled = false; $("dl-png").disabled = false;
  view3d.setScene(state.scene);
  view3d.setRays(state.segments);
  updateCompare();
  if (state.view.fit) fit();
  $("canvas").dataset.ready = "true";
  writeUrl();
  // A pixel clicked while the job ran is traced against the job now, if it was not already.
  if (state.pending) { const [x, y] = state.pending; state.pending = null; await trace(x, y); }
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
    // The job as it stands first: a cancelled job's final answer carries no counts.
    try { const now = await (await api(`/v1/renders/${state.job.id}`)).json(); if (now.stats) state.lastStats = now.stats; } catch { /* gone */ }
    const r = await api(`/v1/renders/${state.job.id}`, { method: "DELETE" });
    if (r.status === 200) { const job = await r.json(); stopFollowing(); await finished(job); }
  } catch (e) { setStatus(`cancel failed: ${e.message}`); }
}

const statsTotal = (s) => s ? s.rays.primary + s.rays.shadow + s.rays.reflection + s.rays.refraction : 0;

function renderStats(job) {
  const root = $("panel-stats");
  root.replaceChildren();
  const table = (title, rows) => {
    const t = el("table", {}, el("caption", { class: "meta", text: title }),
      el("thead", {}, el("tr", {}, el("th", { scope: "col", text: "what" }), el("th", { scope: "col", text: "value" }))));
    const body = el("tbody");
    for (const [k, v] of rows) body.append(el("tr", {}, el("th", { scope: "row", text: k }), el("td", { "data-stat": k, text: String(v) })));
    t.append(body);
    root.append(t);
  };
  let s = job.stats, note = null;
  if (job.status !== "done" && statsTotal(s) === 0 && statsTotal(state.lastStats) > 0) {
    s = state.lastStats;
    note = `The job was ${job.status}: these are the counts it had reached, from its last progress report.`;
  }
  table("job", [["id", job.id], ["status", job.status], ["size", `${job.width} × ${job.height}`],
    ["queued", `${job.timings.queued_ms} ms`], ["render", job.timings.render_ms === null ? "—" : `${job.timings.render_ms} ms`],
    ["cached", String(job.cached)], ["ray bound", job.estimated_max_rays.toExponential(2)]]);
  if (note) root.append(el("p", { class: "meta", id: "stats-note", text: note }));
  table("rays by kind", [...Object.entries(s.rays), ["total", statsTotal(s)]]);
  table("branch endings", Object.entries(s.terminated));
  if (s.pixels.smooth + s.pixels.checked + s.pixels.refined > 0) table("adaptive pixels", Object.entries(s.pixels));
}

// ---- the image: fit, zoom about the pointer, pan, readout ---------------------------------

/// What the viewport shows, in image pixels: one image, or A and B side by side.
function frame() {
  const [w, h] = state.frameSize || [0, 0];
  const side = state.mode === "side" && state.pinned && state.image;
  return { w, h, width: side ? 2 * w + GAP : w, height: h, side };
}

function fit() {
  const vp = $("viewport"), f = frame();
  state.view.fit = true;
  if (!f.w) { draw(); return; }
  const z = Math.min((vp.clientWidth - 8) / f.width, (vp.clientHeight - 8) / f.height);
  state.view.zoom = z;
  state.view.pan = [(vp.clientWidth - f.width * z) / 2, (vp.clientHeight - f.height * z) / 2];
  draw();
}
let fitPending = 0;
function fitSoon() { cancelAnimationFrame(fitPending); fitPending = requestAnimationFrame(() => fit()); }

function oneToOne() {
  const vp = $("viewport"), f = frame();
  state.view = { zoom: 1, pan: [Math.round((vp.clientWidth - f.width) / 2), Math.round((vp.clientHeight - f.height) / 2)], fit: false };
  draw();
}

function zoomToPixel() {
  if (!state.pixel) return;
  const vp = $("viewport"), z = 16;
  state.view = { zoom: z, pan: [vp.clientWidth / 2 - (state.pixel[0] + 0.5) * z, vp.clientHeight / 2 - (state.pixel[1] + 0.5) * z], fit: false };
  draw();
}

/// Zoom by `f` keeping the image point under (sx, sy) (viewport pixels) where it is.
function zoomAt(f, sx, sy) {
  const v = state.view;
  const z = Math.min(128, Math.max(0.02, v.zoom * f));
  v.pan = [sx - ((sx - v.pan[0]) * z) / v.zoom, sy - ((sy - v.pan[1]) * z) / v.zoom];
  v.zoom = z; v.fit = false;
  draw();
  writeUrlSoon();
}

let pointer = null; // the pointer over the viewport, viewport pixels
const zoomHere = (f) => { const vp = $("viewport"); const [x, y] = pointer ?? [vp.clientWidth / 2, vp.clientHeight / 2]; zoomAt(f, x, y); };

const toScreen = ([x, y]) => [x * state.view.zoom + state.view.pan[0], y * state.view.zoom + state.view.pan[1]];

/// The difference of A and B, |A − B| per channel, as an image (gain applied) and counts.
function computeDiff() {
  const a = state.pinned, b = state;
  if (!a || !b.pixels || a.w !== b.frameSize[0] || a.h !== b.frameSize[1]) return null;
  const gain = Number($("diff-gain").value);
  const out = new ImageData(a.w, a.h), d = out.data;
  let max = 0, count = 0;
  for (let i = 0; i < d.length; i += 4) {
    let any = 0;
    for (let j = 0; j < 3; j++) {
      const v = Math.abs(a.pixels[i + j] - b.pixels[i + j]);
      if (v > max) max = v;
      any |= v;
      d[i + j] = Math.min(255, v * gain);
    }
    d[i + 3] = 255;
    if (any) count++;
  }
  const c = new OffscreenCanvas(a.w, a.h);
  c.getContext("2d").putImageData(out, 0, 0);
  return { canvas: c, max, count, gain, data: d };
}

function draw() {
  const cv = $("canvas"), vp = $("viewport"), dpr = window.devicePixelRatio || 1;
  const w = vp.clientWidth, h = vp.clientHeight;
  if (cv.width !== Math.round(w * dpr) || cv.height !== Math.round(h * dpr)) { cv.width = Math.round(w * dpr); cv.height = Math.round(h * dpr); }
  const ctx = cv.getContext("2d");
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.clearRect(0, 0, cv.width, cv.height);
  const v = state.view, f = frame();
  $("zoom-level").textContent = `${v.zoom >= 10 ? Math.round(v.zoom * 100) : (v.zoom * 100).toFixed(v.zoom < 0.1 ? 1 : 0)}%`;
  $("zoom-level").dataset.zoom = String(v.zoom);
  if (!f.w) return;
  ctx.setTransform(dpr * v.zoom, 0, 0, dpr * v.zoom, dpr * v.pan[0], dpr * v.pan[1]);
  ctx.imageSmoothingEnabled = false;
  const one = state.mode === "a" && state.pinned ? state.pinned.bitmap
    : state.mode === "diff" && state.diff ? state.diff.canvas : state.image;
  if (f.side) {
    ctx.drawImage(state.pinned.bitmap, 0, 0);
    ctx.drawImage(state.image, f.w + GAP, 0);
  } else if (one) {
    ctx.drawImage(one, 0, 0);
  } else if (state.preview) {
    ctx.imageSmoothingEnabled = true;
    ctx.drawImage(state.preview, 0, 0, f.w, f.h);
  } else {
    ctx.fillStyle = "#0c0d10"; ctx.fillRect(0, 0, f.w, f.h);
  }
  if (state.classes && $("show-classes").checked && state.mode === "b") ctx.drawImage(state.classes, 0, 0);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  // A pixel grid when pixels are big enough to tell apart.
  if (v.zoom >= 8) {
    ctx.strokeStyle = "#00000055"; ctx.lineWidth = 1; ctx.beginPath();
    const x0 = Math.max(0, Math.floor(-v.pan[0] / v.zoom)), x1 = Math.min(f.width, Math.ceil((w - v.pan[0]) / v.zoom));
    const y0 = Math.max(0, Math.floor(-v.pan[1] / v.zoom)), y1 = Math.min(f.height, Math.ceil((h - v.pan[1]) / v.zoom));
    for (let x = x0; x <= x1; x++) { const sx = Math.round(x * v.zoom + v.pan[0]) + 0.5; ctx.moveTo(sx, y0 * v.zoom + v.pan[1]); ctx.lineTo(sx, y1 * v.zoom + v.pan[1]); }
    for (let y = y0; y <= y1; y++) { const sy = Math.round(y * v.zoom + v.pan[1]) + 0.5; ctx.moveTo(x0 * v.zoom + v.pan[0], sy); ctx.lineTo(x1 * v.zoom + v.pan[0], sy); }
    ctx.stroke();
  }
  const mark = (p, colour) => {
    const offsets = f.side ? [0, f.w + GAP] : [0];
    for (const o of offsets) {
      const [x, y] = toScreen([p[0] + o, p[1]]), s = Math.max(v.zoom, 3);
      ctx.strokeStyle = colour; ctx.lineWidth = 1.5;
      ctx.strokeRect(x - (s - v.zoom) / 2 - 1, y - (s - v.zoom) / 2 - 1, s + 2, s + 2);
    }
  };
  if (state.cursor && (!state.pixel || state.cursor[0] !== state.pixel[0] || state.cursor[1] !== state.pixel[1])) mark(state.cursor, "#6cb6ff");
  if (state.pixel) mark(state.pixel, "#ff00ff");
  state.drawn = [];
  if ($("show-rays").checked && state.segments.length && state.scene) drawRays(ctx, f.side ? f.w + GAP : 0);
}

/// The tree's rays over the image: points projected back through the scene's camera;
/// segments are clipped against a near plane in front of the eye and then against the
/// viewport, so a light behind the camera still gets its feeler drawn up to the image edge.
function drawRays(ctx, offset) {
  const cam = sceneCamera(state.scene.camera);
  const reach = sceneReach(state.scene);
  const near = 1e-4 * reach;
  const vp = $("viewport"), W = vp.clientWidth, H = vp.clientHeight;
  for (const seg of state.segments) {
    const clipped = clipNear(cam.toView(seg.from), cam.toView(seg.to), near);
    if (!clipped) continue;
    const [a0, b0] = clipped.map((p) => { const q = cam.project(p); return toScreen([q[0] + offset, q[1]]); });
    const flat = clipRect(a0, b0, -8, -8, W + 8, H + 8);
    if (!flat) continue;
    const [a, b] = flat;
    const on = state.selected && (seg.path === state.selected || seg.path.startsWith(state.selected + "."));
    const hover = state.hovered === seg.path;
    ctx.globalAlpha = state.selected && !on && !hover ? 0.3 : 1;
    ctx.strokeStyle = segmentColour(seg);
    ctx.lineWidth = hover ? 3.5 : on ? 2.2 : 1.3;
    ctx.setLineDash(seg.kind === "shadow" || seg.probe ? [4, 3] : seg.cut ? [1.5, 3] : []);
    ctx.beginPath(); ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]); ctx.stroke();
    state.drawn.push({ path: seg.path, kind: seg.kind, cut: Boolean(seg.cut), probe: Boolean(seg.probe), wavelength: seg.wavelength, colour: ctx.strokeStyle, a, b });
    if (seg.kind !== "shadow" && !seg.cut && seg.node.hit && flat[1] === b && b === b0) {
      ctx.setLineDash([]); ctx.beginPath(); ctx.arc(b[0], b[1], hover ? 4 : 2.5, 0, 2 * Math.PI); ctx.fillStyle = ctx.strokeStyle; ctx.fill();
    }
  }
  ctx.globalAlpha = 1; ctx.setLineDash([]);
}

/// The image pixel under a pointer event (and which of A and B when side by side), or null.
function pixelAt(e) {
  const r = $("viewport").getBoundingClientRect(), f = frame();
  let x = Math.floor((e.clientX - r.left - state.view.pan[0]) / state.view.zoom);
  const y = Math.floor((e.clientY - r.top - state.view.pan[1]) / state.view.zoom);
  let which = state.mode === "a" ? "a" : "b";
  if (f.side) { if (x >= f.w + GAP) x -= f.w + GAP; else if (x < f.w) which = "a"; else return null; }
  if (!f.w || x < 0 || y < 0 || x >= f.w || y >= f.h) return null;
  return [x, y, which];
}

const decode8 = (v) => { const c = v / 255; return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4; };
const hoverTrees = new Map();
let hoverTimer = 0;

/// The readout: coordinates, the PNG's sRGB value and its linear value, and (after a short
/// pause, from the trace endpoint) the object and material the pixel sees.
function readout(p) {
  const out = $("pixel-readout");
  if (!p) { out.textContent = state.image ? "Point at the image to read a pixel." : ""; delete out.dataset.x; return; }
  const [x, y, which] = p;
  const src = which === "a" && state.pinned ? state.pinned.pixels : state.pixels;
  const w = state.frameSize[0];
  out.dataset.x = x; out.dataset.y = y;
  const parts = [`(${x}, ${y})${state.pinned && (state.mode === "side" || state.mode === "a") ? ` in ${which.toUpperCase()}` : ""}`];
  if (src) {
    const i = 4 * (y * w + x), rgb = [src[i], src[i + 1], src[i + 2]];
    out.dataset.srgb = JSON.stringify(rgb);
    parts.push(`sRGB ${rgb.join(" ")}`, `linear ${rgb.map((v) => fmtc(decode8(v))).join(" ")}`);
    if (state.mode === "diff" && state.diff) parts.push(`|A − B| ${[0, 1, 2].map((j) => Math.abs(state.pinned.pixels[i + j] - state.pixels[i + j])).join(" ")}`);
  } else delete out.dataset.srgb;
  const key = `${state.job?.id}:${x},${y}`, t = hoverTrees.get(key);
  if (t) {
    const h = t.samples[0].ray.hit;
    parts.push(h ? `#${h.object} ${objectName(state.scene, h)}, ${h.material}` : "no hit");
  }
  out.textContent = parts.join(" · ");
  clearTimeout(hoverTimer);
  if (!t && state.job?.status === "done" && which === "b") {
    hoverTimer = setTimeout(async () => {
      try {
        const tree = await (await api(`/v1/renders/${state.job.id}/trace?x=${x}&y=${y}`)).json();
        if (hoverTrees.size > 256) hoverTrees.clear();
        hoverTrees.set(key, tree);
        if (out.dataset.x === String(x) && out.dataset.y === String(y)) readout(p);
      } catch { /* the readout goes without */ }
    }, 150);
  }
}

// ---- a pixel's ray tree --------------------------------------------------------------

const treeView = new TreeView($("tree"), { onSelect: (p) => select(p, false), onHover: (p) => hover(p) });
const view3d = new View3D($("view3d"), { onPick: (p) => select(p) });

async function fetchTree(job, x, y) {
  return (await api(`/v1/renders/${job.id}/trace?x=${x}&y=${y}`)).json();
}

/// Trace pixel (x, y): against the job once it is done, else at once against the scene being
/// rendered (the trace endpoint does not need the image); NFF scenes wait for their job.
async function trace(x, y, { path = null } = {}) {
  const [w, h] = state.frameSize || [0, 0];
  if (!state.scene || x < 0 || y < 0 || x >= w || y >= h) return;
  state.pixel = [x, y]; state.cursor = [x, y];
  $("pixel-x").value = x; $("pixel-y").value = y;
  $("zoom-pixel").disabled = false;
  draw();
  const t0 = performance.now();
  const panel = $("tree");
  const done = state.job?.status === "done";
  if (!done && state.sceneNff) {
    state.pending = [x, y];
    panel.replaceChildren(el("p", { class: "hint", id: "trace-pending", text: `pixel ${x}, ${y}: traced when the render is done` }));
    return;
  }
  panel.replaceChildren(el("p", { class: "hint", text: `tracing pixel ${x}, ${y}…` }));
  try {
    const tree = done ? await fetchTree(state.job, x, y)
      : await (await api("/v1/trace", { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify({ scene: state.scene, pixel: [x, y] }) })).json();
    if (!state.pixel || state.pixel[0] !== x || state.pixel[1] !== y) return;
    state.tree = tree; state.tree.viaJob = done ? state.job.id : null;
    state.segments = treeSegments(tree, sceneReach(state.scene));
    treeView.show(tree, state.scene);
    view3d.setRays(state.segments);
    const want = path && nodeAt(tree, path) ? path : "0";
    select(want);
    renderHistory($("panel-history"), tree, state.scene, (p) => select(p));
    for (const id of ["dl-tree", "dl-curl", "share"]) $(id).disabled = false;
    await compareTrees(x, y);
    state.timing = { x, y, ms: performance.now() - t0 };
    $("tree").dataset.tracedMs = state.timing.ms.toFixed(1);
  } catch (e) {
    panel.replaceChildren(el("p", { class: "error", text: `no tree: ${e.message}` }));
  }
}

function select(path, moveTree = true) {
  if (!state.tree || !nodeAt(state.tree, path)) return;
  state.selected = path;
  if (moveTree) treeView.select(path, { notify: false });
  renderNode($("node-details"), nodeAt(state.tree, path), state.scene);
  renderSum($("panel-sum"), state.tree, path, state.scene, (p) => select(p));
  view3d.setHighlight(state.selected, state.hovered);
  draw();
  writeUrlSoon();
}

function hover(path) {
  state.hovered = path;
  view3d.setHighlight(state.selected, state.hovered);
  draw();
}

// ---- compare ---------------------------------------------------------------------------

function pin() {
  if (!state.image) return;
  state.pinned = { job: state.job, bitmap: state.image, pixels: state.pixels, w: state.frameSize[0], h: state.frameSize[1], scene: state.scene };
  $("compare-mode").disabled = false; $("diff-gain").disabled = false;
  updateCompare();
  setStatus(`pinned job ${state.job.id.slice(0, 8)} as A: render again to compare`);
}

function updateCompare() {
  const s = $("compare-summary");
  if (!state.pinned) { s.textContent = ""; return; }
  state.diff = state.pixels ? computeDiff() : null;
  if (state.pinned.job.id === state.job?.id) s.textContent = "A is this render: render a changed scene to compare.";
  else if (!state.diff) s.textContent = state.pixels ? "A and B differ in size: no difference image." : "";
  else s.textContent = state.diff.count ? `${state.diff.count} pixels differ, by up to ${state.diff.max} of 255` : "A and B are identical: every pixel's difference is 0.";
  if (state.diff) { s.dataset.maxDiff = String(state.diff.max); s.dataset.diffPixels = String(state.diff.count); } else { delete s.dataset.maxDiff; delete s.dataset.diffPixels; }
  if (state.mode !== "b" && state.view.fit) fit(); else draw();
}

async function compareTrees(x, y) {
  const root = $("panel-compare");
  if (!state.pinned || !state.tree) return;
  if (x >= state.pinned.w || y >= state.pinned.h) { root.replaceChildren(el("p", { class: "hint", text: "This pixel is outside A." })); return; }
  try {
    const a = await fetchTree(state.pinned.job, x, y);
    state.treeA = a;
    const d = firstDifference(a, state.tree);
    renderCompareTrees(root, a, state.tree, state.scene, d, (p) => select(p));
  } catch (e) {
    root.replaceChildren(el("p", { class: "error", text: `A's tree: ${e.message}` }));
  }
}

// ---- downloads and the URL -------------------------------------------------------------

function download(name, blob) {
  const a = el("a", { href: URL.createObjectURL(blob), download: name });
  document.body.append(a); a.click(); a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}

/// The curl command that reproduces the tree shown: the job's trace endpoint, and the
/// stand-alone one with the scene itself.
function curlCommand() {
  const origin = location.origin, key = $("api-key").value.trim() ? " -H \"Authorization: Bearer $RAYTREE_KEY\"" : "";
  const [x, y] = state.pixel;
  const lines = [];
  if (state.tree?.viaJob) lines.push(`curl -s${key} '${origin}/v1/renders/${state.tree.viaJob}/trace?x=${x}&y=${y}'`);
  if (!state.sceneNff) {
    const body = JSON.stringify({ scene: state.scene, pixel: [x, y] }).replaceAll("'", "'\\''");
    lines.push(`curl -s${key} -X POST -H 'Content-Type: application/json' '${origin}/v1/trace' --data-binary '${body}'`);
  }
  return lines.join("\n\n");
}

function urlState() {
  const p = new URLSearchParams();
  if (state.example) p.set("example", state.example);
  if (state.job?.id) p.set("job", state.job.id);
  if (state.pixel) p.set("pixel", `${state.pixel[0]},${state.pixel[1]}`);
  if (state.selected && state.selected !== "0") p.set("node", state.selected);
  if (!state.view.fit) p.set("view", `${+state.view.zoom.toFixed(4)},${Math.round(state.view.pan[0])},${Math.round(state.view.pan[1])}`);
  const tab = document.querySelector('[role="tab"][aria-selected="true"]')?.id?.replace("tab-", "");
  if (tab && tab !== "tree") p.set("tab", tab);
  return p;
}
let restoring = false, urlTimer = 0;
function writeUrl() {
  if (restoring) return;
  const q = urlState().toString();
  history.replaceState(null, "", q ? `#${q}` : location.pathname);
}
function writeUrlSoon() { clearTimeout(urlTimer); urlTimer = setTimeout(writeUrl, 200); }

/// Open what the URL names: the example (or a job's scene kept by this browser), the job (or
/// a render of the example, answered from the cache when the server has it), the pixel, the
/// node, the view and the tab.
async function restore() {
  const p = new URLSearchParams(location.hash.slice(1) || location.search.slice(1));
  const example = p.get("example") ?? (p.get("job") ? null : "whitted");
  const jobId = p.get("job");
  restoring = true;
  try {
    let text = jobId ? sessionStorage.getItem(`raytree.scene.${jobId}`) : null;
    if (example && (state.examples?.some((e) => e.name === example) || NFF_EXAMPLES.some((e) => e.name === example))) {
      await loadExample(example);
      if (text === editor.text) text = null;
    }
    if (text) setScene(text);
    if (!jobId) return;
    let job = null;
    try { job = await (await api(`/v1/renders/${jobId}`)).json(); } catch { job = null; }
    state.scene = drawable(editor.text); state.sceneText = editor.text; state.sceneNff = isNff(editor.text);
    if (job && job.status === "done") {
      state.job = job;
      state.frameSize = [job.width, job.height];
      await finished(job);
    } else if (state.example) {
      await render();
      await new Promise((res) => { const t = setInterval(() => { if (state.job?.status && state.job.status !== "running" && state.job.status !== "queued") { clearInterval(t); res(); } }, 50); });
    } else { setStatus(`job ${jobId} is not on this server any more, and the link names no example to render again`); return; }
    const view = p.get("view");
    if (view) { const [z, x, y] = view.split(",").map(Number); state.view = { zoom: z, pan: [x, y], fit: false }; }
    if (p.get("tab")) $(`tab-${p.get("tab")}`)?.click();
    const px = p.get("pixel");
    if (px) { const [x, y] = px.split(",").map(Number); await trace(x, y, { path: p.get("node") }); }
    draw();
  } finally {
    restoring = false;
    writeUrl();
  }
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
    writeUrlSoon();
  };
  all.forEach((t, i) => {
    t.addEventListener("click", () => show(t));
    t.addEventListener("keydown", (e) => {
      const j = e.key === "ArrowRight" ? (i + 1) % all.length : e.key === "ArrowLeft" ? (i + all.length - 1) % all.length
        : e.key === "Home" ? 0 : e.key === "End" ? all.length - 1 : -1;
      if (j >= 0) { all[j].focus(); show(all[j]); e.preventDefault(); }
    });
  });
  show(all[0]);
}

function wire() {
  loadKey();
  $("api-key").addEventListener("change", () => { saveKey(); validateSoon(0); });
  $("remember-key").addEventListener("change", saveKey);
  $("examples").addEventListener("change", (e) => { if (e.target.value) loadExample(e.target.value); });
  $("open").addEventListener("click", () => $("open-file").click());
  $("format").addEventListener("click", () => {
    const text = editor.text;
    if (isNff(text)) return;
    try { editor.replace(formatScene(JSON.parse(text), "", editor.columns())); } catch { validate(); }
  });
  $("open-file").addEventListener("change", (e) => { const f = e.target.files?.[0]; if (f) openFile(f); e.target.value = ""; });
  $("render").addEventListener("click", render);
  $("cancel").addEventListener("click", cancel);
  $("zoom-fit").addEventListener("click", () => { fit(); writeUrlSoon(); });
  $("zoom-reset").addEventListener("click", () => { oneToOne(); writeUrlSoon(); });
  $("zoom-pixel").addEventListener("click", () => { zoomToPixel(); writeUrlSoon(); });
  $("zoom-in").addEventListener("click", () => zoomHere(2));
  $("zoom-out").addEventListener("click", () => zoomHere(0.5));
  $("show-rays").addEventListener("change", draw);
  $("show-classes").addEventListener("change", draw);
  $("show-labels").addEventListener("change", (e) => { view3d.labels = e.target.checked; view3d.draw(); });
  $("pin").addEventListener("click", pin);
  $("compare-mode").addEventListener("change", (e) => { state.mode = e.target.value; if (state.view.fit) fit(); else draw(); });
  $("diff-gain").addEventListener("change", updateCompare);
  $("dl-png").addEventListener("click", () => state.png && download(`raytree-${state.job.id}.png`, state.png));
  $("dl-tree").addEventListener("click", () => state.tree && download(`raytree-pixel-${state.pixel[0]}-${state.pixel[1]}.json`, new Blob([JSON.stringify(state.tree, (k, v) => (k === "viaJob" ? undefined : v), 2)], { type: "application/json" })));
  $("dl-curl").addEventListener("click", async () => {
    const pre = $("curl-text"), cmd = curlCommand();
    pre.textContent = cmd; pre.hidden = false;
    try { await navigator.clipboard.writeText(cmd); setStatus("curl command copied"); } catch { /* shown below */ }
  });
  $("share").addEventListener("click", async () => {
    writeUrl();
    try { await navigator.clipboard.writeText(location.href); setStatus("link copied: it opens this pixel's tree"); } catch { setStatus(`link: ${location.href}`); }
  });
  $("pixel-form").addEventListener("submit", (e) => {
    e.preventDefault();
    trace(Number($("pixel-x").value), Number($("pixel-y").value));
  });
  const vp = $("viewport");
  let drag = null;
  vp.addEventListener("pointerdown", (e) => { drag = { x: e.clientX, y: e.clientY, pan: [...state.view.pan], moved: false }; vp.setPointerCapture(e.pointerId); });
  vp.addEventListener("pointermove", (e) => {
    const r = vp.getBoundingClientRect();
    pointer = [e.clientX - r.left, e.clientY - r.top];
    readout(pixelAt(e));
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    if (Math.abs(dx) + Math.abs(dy) > 3) drag.moved = true;
    if (drag.moved) { state.view.pan = [drag.pan[0] + dx, drag.pan[1] + dy]; state.view.fit = false; draw(); }
  });
  vp.addEventListener("pointerleave", () => { pointer = null; });
  vp.addEventListener("pointerup", (e) => {
    const wasDrag = drag?.moved; drag = null;
    if (wasDrag) { writeUrlSoon(); return; }
    const p = pixelAt(e);
    if (p) trace(p[0], p[1]);
  });
  vp.addEventListener("wheel", (e) => {
    e.preventDefault();
    const r = vp.getBoundingClientRect();
    zoomAt(Math.exp(-e.deltaY * 0.002), e.clientX - r.left, e.clientY - r.top);
  }, { passive: false });
  vp.addEventListener("keydown", (e) => {
    const [w, h] = state.frameSize || [0, 0];
    const moves = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };
    if (moves[e.key]) {
      const [dx, dy] = moves[e.key];
      if (e.shiftKey) { state.view.pan = [state.view.pan[0] - dx * 40, state.view.pan[1] - dy * 40]; state.view.fit = false; draw(); }
      else if (w) {
        const c = state.cursor || state.pixel || [Math.floor(w / 2), Math.floor(h / 2)];
        state.cursor = [Math.min(w - 1, Math.max(0, c[0] + dx)), Math.min(h - 1, Math.max(0, c[1] + dy))];
        readout([...state.cursor, "b"]);
        draw();
      }
      e.preventDefault();
      return;
    }
    if (e.key === "Enter" && state.cursor) { trace(...state.cursor); e.preventDefault(); return; }
    if (e.key === "+" || e.key === "=") zoomHere(2);
    else if (e.key === "-") zoomHere(0.5);
    else if (e.key === "f" || e.key === "F" || e.key === "0") fit();
    else if (e.key === "1") oneToOne();
    else if (e.key === "z" || e.key === "Z") zoomToPixel();
    else return;
    e.preventDefault();
  });
  new ResizeObserver(() => { if (state.view.fit) fit(); else draw(); }).observe(vp);
  tabs();
}

wire();
loadExamples().then(restore);

// For scripts driving the page (the browser tests), and for the curious at the console.
window.raytree = { state, view3d, nodeAt, allPaths, fmt, fmtc, select, trace, editor, setScene, fit, zoomAt, frame, validate, curlCommand, urlState };
