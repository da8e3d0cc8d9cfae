// The explorer in a real browser: headless Chromium driven by playwright-core against a
// running raytree. Usage: node tests/browser/explorer.mjs BASE_URL SCREENSHOT_DIR
// [KEYED_BASE_URL KEY] (tests/tools/browser.rs starts the servers and runs this; CHROMIUM names
// the browser binary). Every state it visits is checked with axe-core (vendored) for
// accessibility violations of any impact.
import { createRequire } from "node:module";
import { mkdirSync, readFileSync } from "node:fs";
import { inflateSync } from "node:zlib";
import { execFileSync } from "node:child_process";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import assert from "node:assert/strict";

const here = dirname(fileURLToPath(import.meta.url));
// Through require, which looks in NODE_PATH (where .ci/run installs playwright-core).
const { chromium } = createRequire(import.meta.url)("playwright-core");
const axeSource = readFileSync(join(here, "vendor/axe.min.js"), "utf8");
const [base, shots, keyedBase, key] = process.argv.slice(2);
mkdirSync(shots, { recursive: true });
const started = Date.now();
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync"],
});
const step = (what) => console.log(`explorer: ${what} (${((Date.now() - started) / 1000).toFixed(1)} s)`);
const context = await browser.newContext({ viewport: { width: 1400, height: 900 }, acceptDownloads: true });
const foreign = [], errors = [], missing = [];
const watch = (page) => {
  page.on("request", (r) => { const u = r.url(); if (!u.startsWith(base) && !(keyedBase && u.startsWith(keyedBase)) && !u.startsWith("data:") && !u.startsWith("blob:")) foreign.push(u); });
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("console", (m) => { if (m.type() === "error" && !/Failed to load resource/.test(m.text())) errors.push(`console: ${m.text()}`); });
  page.on("response", (r) => { if (r.status() === 404) missing.push(r.url()); });
  return page;
};
const page = watch(await context.newPage());

// ---- helpers ----------------------------------------------------------------------------

/// axe-core in the page: no violation of any impact.
async function axe(where) {
  await page.evaluate(axeSource);
  const v = await page.evaluate(async () => (await window.axe.run(document, { resultTypes: ["violations"] })).violations
    .map((x) => `${x.impact} ${x.id}: ${x.nodes.slice(0, 3).map((n) => n.target.join(" ")).join(" | ")}`));
  assert.deepEqual(v, [], `axe-core in ${where}`);
}

/// A PNG's pixels (8-bit RGB, RGBA or grey, not interlaced), decoded here: what the file
/// says, independent of the browser.
function decodePng(buf) {
  let off = 8, width = 0, height = 0, type = 0;
  const idat = [];
  while (off < buf.length) {
    const n = buf.readUInt32BE(off), kind = buf.toString("latin1", off + 4, off + 8), data = buf.subarray(off + 8, off + 8 + n);
    if (kind === "IHDR") { width = data.readUInt32BE(0); height = data.readUInt32BE(4); assert.equal(data[8], 8); type = data[9]; assert.equal(data[12], 0); }
    if (kind === "IDAT") idat.push(data);
    off += 12 + n;
  }
  const bpp = { 0: 1, 2: 3, 6: 4 }[type], raw = inflateSync(Buffer.concat(idat)), stride = width * bpp;
  const out = Buffer.alloc(height * stride);
  for (let y = 0; y < height; y++) {
    const f = raw[y * (stride + 1)], src = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let i = 0; i < stride; i++) {
      const a = i >= bpp ? out[y * stride + i - bpp] : 0, b = y ? out[(y - 1) * stride + i] : 0, c = i >= bpp && y ? out[(y - 1) * stride + i - bpp] : 0;
      let v = src[i];
      if (f === 1) v += a; else if (f === 2) v += b; else if (f === 3) v += (a + b) >> 1;
      else if (f === 4) { const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c); v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c; }
      out[y * stride + i] = v & 255;
    }
  }
  return { width, height, bpp, at: (x, y) => [...out.subarray((y * width + x) * bpp, (y * width + x) * bpp + Math.min(3, bpp))] };
}

const json = async (url, opts) => (await fetch(url, opts)).json();
const traceOf = (scene, pixel) => json(`${base}/v1/trace`, { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify({ scene, pixel }) });
const walk = (n, f, p = "0") => { f(n, p); (n.children || []).forEach((c, i) => walk(c, f, `${p}.${i}`)); };
const nodes = (tree) => { const out = []; tree.samples.forEach((s, i) => walk(s.ray, (n, p) => out.push([n, p]), `${i}`)); return out; };

/// A pixel of `scene` (scanned on a grid) whose tree has a node for which `pred` holds.
async function findPixel(scene, pred, stepPx = 8, region = null) {
  const [x0, y0, x1, y1] = region || [0, 0, scene.camera.width, scene.camera.height];
  for (let y = y0 + (stepPx >> 1); y < y1; y += stepPx) {
    for (let x = x0 + (stepPx >> 1); x < x1; x += stepPx) {
      const t = await traceOf(scene, [x, y]);
      if (nodes(t).some(([n]) => pred(n))) return { pixel: [x, y], tree: t };
    }
  }
  return null;
}

async function setScene(text) {
  await page.evaluate((t) => window.raytree.setScene(t), text);
}

async function renderEditor({ cache = true } = {}) {
  await page.waitForSelector('#validation[data-state="valid"]');
  if ((await page.isChecked("#use-cache")) !== cache) await page.click("#use-cache");
  const before = await page.evaluate(() => window.raytree.state.job?.id ?? null);
  await page.click("#render");
  await page.waitForFunction((b) => { const s = window.raytree.state; return s.job && s.job.id !== b && s.job.status === "done" && document.querySelector("#canvas").dataset.ready === "true"; }, before, { timeout: 120000 });
  return page.evaluate(() => window.raytree.state.job.id);
}

/// Where image pixel (x, y) is on the page.
async function screenOf(x, y, which = "b") {
  const { zoom, pan, side, w } = await page.evaluate(() => ({ ...window.raytree.state.view, ...window.raytree.frame() }));
  const box = await page.locator("#viewport").boundingBox();
  const ox = side && which === "b" ? w + 12 : 0;
  return [box.x + pan[0] + (x + ox + 0.5) * zoom, box.y + pan[1] + (y + 0.5) * zoom];
}

async function clickPixel(x, y, which) {
  const [sx, sy] = await screenOf(x, y, which);
  await page.mouse.click(sx, sy);
  await page.waitForFunction(([x, y]) => { const t = window.raytree.state.tree; return t && t.pixel[0] === x && t.pixel[1] === y && document.querySelector('#tree li[data-path="0"]'); }, [x, y], { timeout: 20000 })
    .catch(async (e) => { throw new Error(`${e.message}: clicked ${x}, ${y} at ${sx}, ${sy}; the page has pixel ${await page.evaluate(() => JSON.stringify([window.raytree.state.pixel, window.raytree.state.tree?.pixel, window.raytree.state.view]))}, tree panel: ${await page.textContent("#tree")}`); });
}

/// Every node of the tree shown: selected in turn, its Sum tab says ✓ and its terms add up.
async function checkSums(label) {
  const bad = await page.evaluate(() => {
    const r = window.raytree, out = [];
    for (const p of r.allPaths(r.state.tree)) {
      r.select(p);
      const ok = document.querySelector("#panel-sum .sum .check-ok"), wrong = document.querySelector("#panel-sum .check-bad");
      const terms = [...document.querySelectorAll("#panel-sum table.sum:not(.pixel-sum) tbody tr:not(.total) [data-value]")].map((e) => JSON.parse(e.dataset.value));
      const total = JSON.parse(document.querySelector('#panel-sum [data-term="color"]').dataset.value);
      const sum = terms.reduce((s, t) => s.map((v, j) => v + t[j]), [0, 0, 0]);
      const near = sum.every((v, j) => Math.abs(v - total[j]) <= 1e-9 * Math.max(1, Math.abs(v)));
      if (!ok || wrong || !near) out.push(`${p}: ${document.querySelector("#panel-sum table.sum").innerText.slice(0, 300)}`);
    }
    r.select("0");
    const pixel = JSON.parse(document.querySelector('#panel-sum [data-term="pixel"]').dataset.value);
    if (JSON.stringify(pixel) !== JSON.stringify(r.state.tree.color) || !document.querySelector("#panel-sum .pixel-sum .check-ok")) out.push("the pixel is not the mean of its samples");
    return out;
  });
  assert.deepEqual(bad, [], `the Sum tab adds up at every node (${label})`);
}

const whittedText = readFileSync(join(here, "../../scenes/whitted.json"), "utf8");
const whitted = JSON.parse(whittedText);
const small = (scene, w, h) => { const s = structuredClone(scene); Object.assign(s.camera, { width: w, height: h }); return s; };

try {
  step("load the page and the examples");
  await page.goto(`${base}/`);
  await page.waitForFunction(() => document.querySelectorAll("#examples option").length > 2);
  await page.waitForSelector('#validation[data-state="valid"]');
  assert.equal(await page.inputValue("#examples"), "whitted");
  assert.ok(await page.locator("#editor .cm-lineNumbers").count(), "the editor has line numbers");
  const laid = await page.evaluate(() => window.raytree.editor.text.split("\n"));
  const loose = JSON.stringify(JSON.parse(readFileSync(join(here, "../../scenes/whitted.json"), "utf8")), null, 2).split("\n").length;
  const lone = laid.filter((l) => /^\s*-?[0-9.eE+-]+,?$/.test(l));
  assert.deepEqual(lone, [], "no line holds a lone number");
  assert.ok(laid.length < 0.6 * loose, `the scene is laid out compactly (${laid.length} lines, not ${loose}: one number a line)`);
  await page.waitForTimeout(300);
  assert.deepEqual(missing, [], "nothing the page asks for is missing (its icon included)");
  const icon = await fetch(`${base}/explorer/favicon.svg`);
  assert.equal(icon.headers.get("content-type"), "image/svg+xml");
  await axe("the first view");

  step("keyboard: Tab reaches the render button");
  await page.focus("#examples");
  let reached = false;
  for (let i = 0; i < 12 && !reached; i++) {
    await page.keyboard.press("Tab");
    reached = await page.evaluate(() => document.activeElement?.id === "render");
  }
  assert.ok(reached, "the render button is reachable with Tab");

  step("render scenes/whitted.json: fitted to the pane");
  const jobId = await renderEditor();
  const fitted = await page.evaluate(() => { const v = window.raytree.state.view, vp = document.getElementById("viewport"); return { ...v, w: vp.clientWidth, h: vp.clientHeight }; });
  assert.ok(fitted.zoom * 640 <= fitted.w + 0.5 && fitted.zoom * 480 <= fitted.h + 0.5 && fitted.pan[0] >= 0 && fitted.pan[1] >= 0,
    `the whole image is in view (zoom ${fitted.zoom}, pane ${fitted.w}×${fitted.h})`);
  assert.ok(fitted.w < 640, "the pane is narrower than the image, so fitting matters");

  step("zoom about the pointer, 1:1, pan by drag, fit again");
  {
    const box = await page.locator("#viewport").boundingBox();
    const at = [Math.round(box.x + box.width * 0.3), Math.round(box.y + box.height * 0.4)];
    const under = () => page.evaluate(([sx, sy]) => { const v = window.raytree.state.view, r = document.getElementById("viewport").getBoundingClientRect(); return [(sx - r.left - v.pan[0]) / v.zoom, (sy - r.top - v.pan[1]) / v.zoom]; }, at);
    const before = await under();
    await page.mouse.move(...at);
    await page.mouse.wheel(0, -300);
    await page.waitForFunction((z) => window.raytree.state.view.zoom > z * 1.5, fitted.zoom);
    const after = await under();
    assert.ok(Math.hypot(after[0] - before[0], after[1] - before[1]) < 0.01, `the wheel zooms about the pointer (${before} → ${after})`);
    await page.keyboard.press("Escape");
    await page.focus("#viewport");
    await page.mouse.move(...at);
    const z0 = await page.evaluate(() => window.raytree.state.view.zoom);
    await page.keyboard.press("+");
    const afterKey = await under();
    assert.equal(await page.evaluate(() => window.raytree.state.view.zoom), z0 * 2);
    assert.ok(Math.hypot(afterKey[0] - before[0], afterKey[1] - before[1]) < 0.01, "+ zooms about the pointer too");
    await page.click("#zoom-reset");
    assert.equal(await page.evaluate(() => window.raytree.state.view.zoom), 1);
    const pan0 = await page.evaluate(() => window.raytree.state.view.pan);
    await page.mouse.move(box.x + 100, box.y + 100);
    await page.mouse.down();
    await page.mouse.move(box.x + 140, box.y + 130, { steps: 4 });
    await page.mouse.up();
    const pan1 = await page.evaluate(() => window.raytree.state.view.pan);
    assert.deepEqual([pan1[0] - pan0[0], pan1[1] - pan0[1]], [40, 30], "a drag pans");
    await page.click("#zoom-fit");
    assert.equal(await page.evaluate(() => window.raytree.state.view.zoom), fitted.zoom);
  }

  step("find a pixel that sees the glass sphere, with a refraction child");
  const dfsRefraction = (node) => {
    if (node.kind === "refraction") return node;
    for (const c of node.children || []) { const r = dfsRefraction(c); if (r) return r; }
    return null;
  };
  let pixel = null, tree = null;
  for (let y = 200; y < 480 && !pixel; y += 8) {
    for (let x = 100; x < 400 && !pixel; x += 8) {
      const t = await json(`${base}/v1/renders/${jobId}/trace?x=${x}&y=${y}`);
      const root = t.samples[0].ray;
      if (root.hit?.material === "glass" && root.children.some((c) => c.kind === "refraction" && c.children.length)) { pixel = [x, y]; tree = t; }
    }
  }
  assert.ok(pixel, "a pixel on the glass sphere");

  step(`click pixel ${pixel}: the tree as the trace endpoint gives it`);
  await clickPixel(...pixel);
  assert.deepEqual(await page.evaluate(() => window.raytree.state.pixel), pixel);
  const want = dfsRefraction(tree.samples[0].ray);
  await page.click('#tree li[data-kind="refraction"] > .row-line');
  const shown = await page.evaluate(() => {
    const f = (name) => JSON.parse(document.querySelector(`#node-details [data-field="${name}"]`).dataset.value);
    return { t: f("t"), local: f("local"), color: f("color"), weight: f("weight"), depth: f("depth"), path: window.raytree.state.selected };
  });
  assert.equal(shown.t, want.hit.t, "t as the trace endpoint gives it");
  assert.deepEqual(shown.local, want.local);
  assert.deepEqual(shown.color, want.color);
  assert.deepEqual(shown.weight, want.weight);
  assert.equal(shown.depth, want.depth);
  await page.screenshot({ path: `${shots}/explorer-tree.png` });

  step("a tiny local term (an underflowed highlight) is 0 at the precision shown");
  {
    const tiny = nodes(tree).find(([n]) => n.local.some((v) => v !== 0 && Math.abs(v) < 1e-12));
    assert.ok(tiny, "the glass pixel has an underflowed highlight");
    await page.evaluate((p) => window.raytree.select(p), tiny[1]);
    const text = await page.textContent('#node-details [data-field="local"]');
    assert.ok(!/e-/.test(text) && /\[0, 0, 0\]/.test(text), `the local term reads ${text}`);
  }

  step("a tree node: selecting and folding are two gestures; the keyboard walks the tree");
  {
    await page.click('#tree li[data-path="0"] > .row-line');
    assert.equal(await page.getAttribute('#tree li[data-path="0"]', "aria-expanded"), "true", "clicking the root selects it, and leaves it open");
    assert.equal(await page.getAttribute('#tree li[data-path="0"]', "aria-selected"), "true");
    const was = await page.getAttribute('#tree li[data-path="0.0"]', "aria-expanded");
    await page.click('#tree li[data-path="0.0"] > .row-line > .twisty');
    assert.equal(await page.getAttribute('#tree li[data-path="0.0"]', "aria-expanded"), was === "true" ? "false" : "true", "the triangle folds or opens a row");
    await page.click('#tree li[data-path="0.0"] > .row-line > .twisty');
    assert.equal(await page.getAttribute('#tree li[data-path="0.0"]', "aria-expanded"), was, "and back");
    assert.equal(await page.evaluate(() => window.raytree.state.selected), "0", "the triangle does not select");
    await page.click('#tree li[data-path="0"] > .row-line > .twisty');
    assert.equal(await page.getAttribute('#tree li[data-path="0"]', "aria-expanded"), "false", "the root's triangle folds it");
    assert.equal(await page.evaluate(() => window.raytree.state.selected), "0");
    await page.focus('#tree li[data-path="0"]');
    await page.keyboard.press("ArrowRight");
    assert.equal(await page.getAttribute('#tree li[data-path="0"]', "aria-expanded"), "true", "→ opens");
    assert.equal(await page.isHidden('#tree li[data-path="0.0"]'), false, "and shows its children");
    await page.keyboard.press("ArrowRight");
    assert.equal(await page.evaluate(() => window.raytree.state.selected), "0.0", "→ on an open row goes to its first child");
    if (await page.getAttribute('#tree li[data-path="0.0"]', "aria-expanded") === "false") await page.keyboard.press("ArrowRight");
    assert.equal(await page.getAttribute('#tree li[data-path="0.0"]', "aria-expanded"), "true");
    await page.keyboard.press("ArrowDown");
    assert.equal(await page.evaluate(() => window.raytree.state.selected), "0.0.0", "↓ goes to the next visible row");
    assert.equal(await page.evaluate(() => document.activeElement.dataset.path), "0.0.0", "focus follows");
    await page.keyboard.press("ArrowLeft");
    assert.equal(await page.evaluate(() => window.raytree.state.selected), "0.0", "← goes to the parent");
    await page.keyboard.press("Home");
    assert.equal(await page.evaluate(() => window.raytree.state.selected), "0");
    await page.keyboard.press("*");
    await page.evaluate(() => { for (const li of document.querySelectorAll('#tree li[aria-expanded="false"]')) li.querySelector(".twisty").click(); });
    await page.evaluate(() => { for (const li of document.querySelectorAll('#tree li[aria-expanded="false"]')) li.querySelector(".twisty").click(); });
    await axe("the tree, expanded, with a node selected");
  }

  step("the time from a click to the tree drawn (Whitted, 640×480)");
  {
    const times = [];
    const glassPixels = [[pixel[0] + 3, pixel[1] + 3], [pixel[0] + 6, pixel[1]], [pixel[0], pixel[1] + 6], [pixel[0] + 6, pixel[1] + 6], [pixel[0] - 6, pixel[1]], [300, 100], [500, 400]];
    for (const [x, y] of glassPixels) {
      const [sx, sy] = await screenOf(x, y);
      const ms = page.evaluate(([x, y]) => new Promise((res) => {
        const vp = document.getElementById("viewport");
        vp.addEventListener("pointerup", () => {
          const t0 = performance.now();
          const poll = () => {
            const t = window.raytree.state.tree;
            if (t && t.pixel[0] === x && t.pixel[1] === y && document.querySelector('#tree li[data-path="0"]')) requestAnimationFrame(() => requestAnimationFrame(() => res(performance.now() - t0)));
            else setTimeout(poll, 0);
          };
          poll();
        }, { once: true, capture: true });
      }), [x, y]);
      await page.waitForTimeout(50);
      await page.mouse.click(sx, sy);
      times.push(await ms);
    }
    times.sort((a, b) => a - b);
    console.log(`explorer: click-to-tree for Whitted 640×480: median ${times[times.length >> 1].toFixed(1)} ms, max ${times[times.length - 1].toFixed(1)} ms over ${times.length} clicks (${times.map((t) => t.toFixed(1)).join(", ")})`);
    assert.ok(times[times.length >> 1] <= 100, "the tree is drawn within 100 ms of the click (median)");
    await clickPixel(...pixel);
  }

  step("the pixel readout is the PNG's pixel");
  {
    const png = decodePng(Buffer.from(await (await fetch(`${base}/v1/renders/${jobId}/image`)).arrayBuffer()));
    for (const [x, y] of [[pixel[0], pixel[1]], [10, 10], [320, 400], [639, 479]]) {
      await page.mouse.move(...(await screenOf(x, y)));
      await page.waitForFunction(([x, y]) => { const r = document.getElementById("pixel-readout").dataset; return r.x === String(x) && r.y === String(y) && r.srgb; }, [x, y]);
      assert.deepEqual(JSON.parse(await page.getAttribute("#pixel-readout", "data-srgb")), png.at(x, y), `readout at ${x}, ${y}`);
    }
    await page.mouse.move(...(await screenOf(...pixel)));
    await page.waitForFunction(() => /material|checker|glass|mirror|no hit/.test(document.getElementById("pixel-readout").textContent) && /#\d/.test(document.getElementById("pixel-readout").textContent), null, { timeout: 5000 });
  }

  step("the Sum tab adds up for every node of the glass pixel; the history ranks what makes it");
  await page.click("#tab-sum");
  await checkSums("the glass pixel: refraction, reflection, misses, min_weight cuts");
  await axe("the Sum tab");
  await page.click("#tab-history");
  {
    const h = await page.evaluate(() => {
      const rows = [...document.querySelectorAll("#panel-history tbody tr:not(.total)")].map((r) => JSON.parse(r.dataset.value));
      return { rows, total: JSON.parse(document.querySelector('[data-term="history-total"]').dataset.value), ok: Boolean(document.querySelector("#panel-history .check-ok")) };
    });
    const lum = (c) => 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    assert.ok(h.ok && h.rows.length > 3, "the history adds up to the pixel");
    h.total.forEach((v, j) => assert.ok(Math.abs(v - tree.color[j]) < 1e-9, "the history's total is the pixel"));
    for (let i = 1; i < h.rows.length; i++) assert.ok(Math.abs(lum(h.rows[i - 1])) >= Math.abs(lum(h.rows[i])) - 1e-15, "ranked by size");
  }
  await axe("the History tab");

  step("min_weight cuts are drawn as not traced");
  {
    await page.click("#tab-tree");
    const drawn = await page.evaluate(() => ({ cut: window.raytree.state.drawn.filter((d) => d.cut), segs: window.raytree.state.segments.filter((s) => s.node.terminated === "min_weight") }));
    assert.ok(drawn.segs.length > 0 && drawn.segs.every((s) => s.cut), "a min_weight node's segment is a stub marked cut");
    assert.ok(drawn.cut.every((d) => d.colour === "#8b93a5"), "drawn in the not-traced grey");
  }

  step("the 3D view draws, with labels; a click on a ray selects its node");
  await page.click("#tab-3d");
  {
    const lit = await page.evaluate(() => {
      const c = document.getElementById("view3d"), d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
      let n = 0; for (let i = 3; i < d.length; i += 4) if (d[i] > 0) n++; return n;
    });
    assert.ok(lit > 1000, `the 3D view has lines (${lit} pixels drawn)`);
    const labels = await page.evaluate(() => window.raytree.view3d.labelsDrawn);
    assert.ok(labels.includes("eye") && labels.some((l) => l.startsWith("light #0")) && labels.some((l) => l.includes("glass ball")), `labels: ${labels}`);
    const target = await page.evaluate(() => {
      const c = document.getElementById("view3d"), w = c.clientWidth, h = c.clientHeight, v = window.raytree.view3d;
      for (const d of v.drawn.filter((x) => x.seg.kind !== "shadow" && x.seg.path.split(".").length >= 2)) {
        for (let t = 0.2; t < 0.9; t += 0.05) {
          const at = [d.a[0] + (d.b[0] - d.a[0]) * t, d.a[1] + (d.b[1] - d.a[1]) * t];
          if (at[0] > 5 && at[1] > 5 && at[0] < w - 5 && at[1] < h - 5 && v.pick(...at) === d.seg.path) return { path: d.seg.path, at };
        }
      }
      return null;
    });
    assert.ok(target, "a ray of a child drawn in the 3D view");
    const box = await page.locator("#view3d").boundingBox();
    await page.mouse.click(box.x + target.at[0], box.y + target.at[1]);
    const picked = await page.evaluate(() => window.raytree.state.selected);
    assert.equal(picked, target.path, "the ray clicked selects its node");
    assert.equal(await page.getAttribute(`#tree li[data-path="${picked}"]`, "aria-selected"), "true", "and the tree shows it selected");
    await page.screenshot({ path: `${shots}/explorer-3d.png` });
    await axe("the 3D tab");
  }

  step("downloads: the PNG, the tree as JSON, and a curl command that reproduces the tree");
  {
    const [pngDl] = await Promise.all([page.waitForEvent("download"), page.click("#dl-png")]);
    const pngBytes = readFileSync(await pngDl.path());
    assert.deepEqual(pngBytes, Buffer.from(await (await fetch(`${base}/v1/renders/${jobId}/image`)).arrayBuffer()), "the PNG downloaded is the job's");
    const [treeDl] = await Promise.all([page.waitForEvent("download"), page.click("#dl-tree")]);
    const saved = JSON.parse(readFileSync(await treeDl.path(), "utf8"));
    assert.deepEqual(saved, tree, "the tree downloaded is the trace endpoint's");
    await page.click("#dl-curl");
    const cmds = (await page.textContent("#curl-text")).split("\n\n");
    assert.equal(cmds.length, 2);
    for (const cmd of cmds) {
      const out = JSON.parse(execFileSync("bash", ["-c", cmd], { encoding: "utf8", maxBuffer: 1 << 26 }));
      assert.deepEqual(out, tree, `the curl command reproduces the tree: ${cmd.slice(0, 60)}…`);
    }
  }

  step("the URL carries the pixel and the node: a new tab reopens them");
  {
    const deep = await page.evaluate(() => window.raytree.allPaths(window.raytree.state.tree).find((p) => p.split(".").length === 3));
    await page.evaluate((p) => window.raytree.select(p), deep);
    await page.click("#tab-sum");
    await page.waitForTimeout(300);
    const url = page.url();
    assert.ok(url.includes(`job=${jobId}`) && url.includes(`pixel=${pixel[0]}%2C${pixel[1]}`) && url.includes("node="), url);
    const other = watch(await context.newPage());
    await other.goto(url);
    await other.waitForFunction((p) => window.raytree?.state.selected === p && document.querySelector(`#tree li[data-path="${p}"][aria-selected="true"]`), deep, { timeout: 30000 });
    assert.deepEqual(await other.evaluate(() => window.raytree.state.pixel), pixel);
    assert.equal(await other.getAttribute("#tab-sum", "aria-selected"), "true");
    // A link to a job the server no longer has renders its example again (from the cache).
    await other.goto(`${base}/#example=whitted&job=00000000-0000-4000-8000-000000000000&pixel=${pixel[0]}%2C${pixel[1]}&node=${deep}`);
    await other.waitForFunction((p) => window.raytree?.state.selected === p, deep, { timeout: 60000 });
    await other.close();
  }

  step("compare: identical renders differ nowhere; a changed material differs, and the trees show where");
  {
    await page.click("#tab-tree");
    await page.click("#pin");
    await renderEditor({ cache: false });
    await page.waitForSelector("#compare-summary[data-max-diff]");
    assert.equal(await page.getAttribute("#compare-summary", "data-max-diff"), "0", "identical renders: the largest difference is 0");
    assert.equal(await page.getAttribute("#compare-summary", "data-diff-pixels"), "0");
    await page.selectOption("#compare-mode", "diff");
    const drawnDiff = await page.evaluate(() => { const d = window.raytree.state.diff.data; let m = 0; for (let i = 0; i < d.length; i += 4) m = Math.max(m, d[i], d[i + 1], d[i + 2]); return m; });
    assert.equal(drawnDiff, 0, "the difference image is all zero");
    await axe("compare mode, difference image");
    const changed = structuredClone(whitted);
    changed.materials.glass.ior = 1.33;
    await setScene(JSON.stringify(changed, null, 2));
    await renderEditor();
    await page.waitForFunction(() => Number(document.querySelector("#compare-summary").dataset.diffPixels) > 0);
    await page.selectOption("#compare-mode", "side");
    await clickPixel(...pixel, "b");
    await page.click("#tab-compare");
    await page.waitForSelector("#tree-diff");
    const first = await page.getAttribute("#tree-diff", "data-first-difference");
    assert.ok(first && first.length, "the first node where the trees differ is named");
    assert.ok(await page.locator(`#panel-compare li.differs[data-path="${first}"]`).count() === 2, "and highlighted in both trees");
    await page.screenshot({ path: `${shots}/explorer-compare.png` });
    await axe("compare mode, side by side, the Compare tab");
    await page.selectOption("#compare-mode", "b");
  }

  step("a miss into a directional light's disc, a total internal reflection: the Sum tab adds up");
  {
    const tir = {
      camera: { eye: [0, 3, -6], look_at: [0, 0.5, 0], up: [0, 1, 0], fov_y: 40, width: 160, height: 120 },
      render: { max_depth: 6, min_weight: 0.001 }, background: [0.2, 0.3, 0.5], ambient: [0.1, 0.1, 0.1],
      lights: [{ type: "point", position: [3, 8, -4], color: [1, 1, 1] }, { type: "directional", direction: [0, -0.3, 1], color: [2, 2, 1.5], angular_radius: 20 }],
      materials: { glass: { color: [1, 1, 1], ambient: 0, diffuse: 0, specular: 0.1, shininess: 200, transmission: 0.9, ior: 1.5 }, floor: { color: [0.8, 0.8, 0.8], diffuse: 0.8 } },
      objects: [{ type: "box", min: [-1.5, 0, -1.5], max: [1.5, 1, 1.5], material: "glass" }, { type: "plane", normal: [0, 1, 0], offset: 0.01, material: "floor" }],
    };
    const found = await findPixel(tir, (n) => n.terminated === "total_internal_reflection", 8);
    assert.ok(found, "a pixel with a total internal reflection");
    assert.ok(nodes(found.tree).some(([n]) => n.terminated === "miss" && n.color[0] === 2), "and a miss into the directional light");
    await setScene(JSON.stringify(tir, null, 2));
    await page.click("#tab-sum");
    await renderEditor();
    await clickPixel(...found.pixel);
    await checkSums("total internal reflection, a miss into a directional light");
    const kinds = await page.evaluate(() => {
      const r = window.raytree, k = new Set();
      for (const p of r.allPaths(r.state.tree)) { r.select(p); for (const e of document.querySelectorAll("#panel-sum [data-term-kind]")) k.add(e.dataset.termKind); }
      return [...k];
    });
    for (const k of ["local", "child", "light", "tir", "background"]) assert.ok(kinds.includes(k), `a ${k} term was shown`);
  }

  step("a light behind the camera: its feelers are clipped at the near plane, not dropped");
  {
    const behind = small(whitted, 320, 240);
    behind.lights = [{ type: "point", position: [0.5, 2.5, -12], color: [1, 1, 1] }];
    await setScene(JSON.stringify(behind, null, 2));
    await page.click("#tab-tree");
    await renderEditor();
    const floor = [60, 220];
    const t = await traceOf(behind, floor);
    assert.equal(t.samples[0].ray.hit.material, "checker");
    assert.ok(t.samples[0].ray.shadow_rays.length === 1 && t.samples[0].ray.shadow_rays[0].occluded_by === null, "a lit floor pixel");
    await page.click("#zoom-fit");
    await clickPixel(...floor);
    const seg = await page.evaluate(() => window.raytree.state.drawn.find((d) => d.kind === "shadow"));
    assert.ok(seg, "the feeler is drawn");
    const box = await page.locator("#viewport").boundingBox();
    assert.ok([...seg.a, ...seg.b].every(Number.isFinite), "at finite coordinates");
    // Its pixels on the canvas, a little way from the hit point: the feeler's yellow.
    const yellow = await page.evaluate(({ seg }) => {
      const c = document.getElementById("canvas"), g = c.getContext("2d"), dpr = window.devicePixelRatio || 1;
      const len = Math.hypot(seg.b[0] - seg.a[0], seg.b[1] - seg.a[1]);
      let hits = 0;
      for (let s = 8; s < Math.min(60, len); s += 4) {
        const x = seg.a[0] + ((seg.b[0] - seg.a[0]) * s) / len, y = seg.a[1] + ((seg.b[1] - seg.a[1]) * s) / len;
        const d = g.getImageData(Math.round(x * dpr) - 1, Math.round(y * dpr) - 1, 3, 3).data;
        for (let i = 0; i < d.length; i += 4) if (d[i] > 200 && d[i + 1] > 170 && d[i + 2] < 140) { hits++; break; }
      }
      return hits;
    }, { seg });
    assert.ok(yellow >= 5, `the feeler's colour is on the canvas along it (${yellow} spots)`);
    assert.ok(seg.b[1] >= box.height - 10 || seg.b[0] <= 10 || seg.b[0] >= box.width - 10 || seg.b[1] <= 10, "running out of the image towards the light behind the eye");
  }

  step("a spectral pixel: the sum adds up over wavelengths; rays coloured by wavelength");
  {
    const spectral = small(JSON.parse(readFileSync(join(here, "../../scenes/spectral.json"), "utf8")), 160, 120);
    const found = await findPixel(spectral, (n) => n.wavelength !== undefined && n.wavelength !== null && n.hit, 6, [40, 10, 120, 70]);
    assert.ok(found, "a pixel with spectral rays");
    await setScene(JSON.stringify(spectral, null, 2));
    await renderEditor();
    await clickPixel(...found.pixel);
    await checkSums("spectral: 16 wavelengths a sample, 4 samples");
    const wl = await page.evaluate(() => {
      const s = window.raytree.state.drawn.filter((d) => d.wavelength !== undefined && !d.cut);
      return { colours: [...new Set(s.map((d) => d.colour))], n: s.length, rows: document.querySelectorAll("#tree [data-wavelength]").length };
    });
    assert.ok(wl.n >= 8 && wl.colours.length >= 8, `spectral rays drawn in their wavelengths' colours (${wl.colours.length} colours)`);
    assert.ok(wl.rows > 0, "the tree names the wavelengths");
  }

  step("adaptive sampling: its pixel classes, and a refined pixel's probes shown and coloured");
  {
    const adaptive = small(whitted, 320, 240);
    adaptive.render.adaptive = { threshold: 0.02, max_samples: 16 };
    await setScene(JSON.stringify(adaptive, null, 2));
    const id = await renderEditor();
    assert.equal(await page.isDisabled("#show-classes"), false);
    await page.check("#show-classes");
    const classes = decodePng(Buffer.from(await (await fetch(`${base}/v1/renders/${id}/classes`)).arrayBuffer()));
    let refined = null;
    for (let y = 60; y < 240 && !refined; y++) for (let x = 0; x < 320 && !refined; x++) if (classes.at(x, y)[0] === 255) refined = [x, y];
    assert.ok(refined, "a refined pixel");
    await clickPixel(...refined);
    const probes = await page.evaluate(() => ({ items: document.querySelectorAll('#tree li[data-probe="true"][aria-level="1"]').length, drawn: window.raytree.state.drawn.filter((d) => d.probe).map((d) => d.colour) }));
    assert.equal(probes.items, 4, "its four corner probes are in the tree");
    assert.ok(probes.drawn.length > 0 && probes.drawn.some((c) => c === "#c387ff"), "and drawn in the probes' colour");
    await page.screenshot({ path: `${shots}/explorer-classes.png` });
    await page.uncheck("#show-classes");
  }

  step("clicks while a render runs are traced at once; cancel keeps the counts reached");
  {
    const heavy = small(whitted, 1600, 1200);
    heavy.render.adaptive = { threshold: 0.0001, max_samples: 64 };
    await setScene(JSON.stringify(heavy));
    await page.waitForSelector('#validation[data-state="valid"]');
    await page.uncheck("#use-cache");
    await page.click("#render");
    await page.waitForSelector('#job-status[data-status="running"]', { timeout: 60000 });
    await page.waitForTimeout(300);
    const [sx, sy] = await screenOf(800, 900);
    await page.mouse.click(sx, sy);
    await page.waitForFunction(() => window.raytree.state.tree?.pixel[0] === 800 && window.raytree.state.tree?.pixel[1] === 900, null, { timeout: 20000 });
    assert.equal(await page.getAttribute("#job-status", "data-status"), "running", "traced while the render still runs");
    assert.ok(await page.evaluate(() => window.raytree.state.preview !== null), "the coarse pass is shown meanwhile");
    await page.screenshot({ path: `${shots}/explorer-running.png` });
    await page.waitForTimeout(700);
    await page.click("#cancel");
    await page.waitForSelector('#job-status[data-status="cancelled"]', { timeout: 30000 });
    await page.click("#tab-stats");
    await page.waitForSelector('#panel-stats [data-stat="primary"]');
    assert.ok(Number(await page.textContent('#panel-stats [data-stat="primary"]')) > 0, "a cancelled job's stats are the counts it reached, not 0");
    await axe("the Stats tab after a cancel");
  }

  step("the editor: an error at a JSON path is marked, and “show” scrolls to it");
  {
    const big = structuredClone(whitted);
    for (let i = 0; i < 60; i++) big.objects.push({ type: "sphere", name: `s${i}`, center: [i % 8, 0.2, 4 + Math.floor(i / 8)], radius: 0.2, material: "mirror" });
    big.objects[50].radius = -1;
    await setScene(JSON.stringify(big, null, 2));
    assert.equal(await page.inputValue("#examples"), "", "a pasted scene is no longer named as the example");
    await page.waitForSelector('#validation[data-state="invalid"] code[data-path="objects[50].radius"]');
    await page.click("#show-error");
    await page.waitForTimeout(100);
    assert.ok(await page.locator("#editor .cm-lintRange-error").count() > 0, "the error is marked in the text");
    assert.ok(await page.locator("#editor .cm-lint-marker-error").count() > 0, "and beside its line");
    const where = await page.evaluate(() => {
      const ed = window.raytree.editor, v = ed.view, head = v.state.selection.main.head, line = v.state.doc.lineAt(head);
      const r = v.coordsAtPos(head), box = v.scrollDOM.getBoundingClientRect();
      return { text: line.text, visible: r && r.top >= box.top && r.bottom <= box.bottom, line: line.number, shown: Number(document.querySelector("#validation .where").dataset.line) };
    });
    assert.ok(/-1/.test(where.text) && where.visible, `the cursor is on the error, in view (${where.text})`);
    assert.equal(where.line, where.shown, "at the line the message names");
    await page.screenshot({ path: `${shots}/explorer-invalid.png` });
    await axe("an error in the editor");

    step("a scene set in the editor: the old one's markers gone, the view at its top, its own undo history");
    const fresh = JSON.stringify(small(whitted, 64, 48), null, 2);
    await setScene(fresh);
    await page.waitForSelector('#validation[data-state="valid"]');
    await page.waitForTimeout(100);
    assert.equal(await page.locator("#editor .cm-lintRange-error, #editor .cm-lint-marker-error").count(), 0, "no marker left from the last scene");
    assert.equal(await page.evaluate(() => window.raytree.editor.view.scrollDOM.scrollTop), 0, "the new text from its top");
    await page.evaluate(() => window.raytree.editor.focus());
    await page.keyboard.press("Control+z");
    assert.equal(await page.evaluate(() => window.raytree.editor.text), fresh, "undo does not bring back the last scene");
    await page.keyboard.press("Control+End");
    await page.keyboard.type(" ");
    assert.notEqual(await page.evaluate(() => window.raytree.editor.text), fresh);
    await page.keyboard.press("Control+z");
    assert.equal(await page.evaluate(() => window.raytree.editor.text), fresh, "an edit is undone back to the scene set");

    step("a JSON syntax error names its line and column and jumps there");
    const text = JSON.stringify(whitted, null, 2).replace('"fov_y": 42,', '"fov_y": 42');
    await setScene(text);
    await page.waitForSelector('#validation[data-state="invalid"] .where');
    const lc = await page.evaluate(() => document.querySelector("#validation .where").dataset);
    const expectLine = text.split("\n").findIndex((l) => l.includes('"width"')) + 1;
    assert.equal(Number(lc.line), expectLine, "the line of the token after the missing comma");
    await page.click("#show-error");
    assert.equal(await page.evaluate(() => { const v = window.raytree.editor.view; return v.state.doc.lineAt(v.state.selection.main.head).number; }), expectLine);
  }

  step("NFF: pasted into the editor, rendered and traced; the SPD example; a file opened");
  {
    await setScene("");
    const nff = readFileSync(join(here, "../../scenes/spd/balls.nff"), "utf8").replace("resolution 320 240", "resolution 160 120");
    await page.evaluate((t) => {
      const dt = new DataTransfer(); dt.setData("text/plain", t);
      window.raytree.editor.view.contentDOM.dispatchEvent(new ClipboardEvent("paste", { clipboardData: dt, bubbles: true, cancelable: true }));
    }, nff);
    await page.waitForSelector('#validation[data-state="valid"]');
    assert.equal(await page.textContent("#scene-format"), "NFF");
    assert.equal(await page.evaluate(() => window.raytree.editor.text), nff, "the paste is the editor's text");
    await renderEditor();
    await clickPixel(80, 70);
    assert.ok(await page.evaluate(() => window.raytree.state.tree.samples.length === 1));
    await page.selectOption("#examples", "spd-balls");
    await page.waitForFunction(() => window.raytree.editor.text.startsWith("v\n"));
    await page.waitForSelector('#validation[data-state="valid"]');
    const broken = nff.replace("s 0 0.5 0 0.5", "s 0 0.5 zero 0.5");
    await setScene(broken);
    await page.waitForSelector('#validation[data-state="invalid"] .where');
    const nffLine = broken.split("\n").findIndex((l) => l.includes("zero")) + 1;
    assert.equal(Number(await page.getAttribute("#validation .where", "data-line")), nffLine, "an NFF error at its line");
    await page.setInputFiles("#open-file", { name: "scene.json", mimeType: "application/json", buffer: Buffer.from(whittedText) });
    await page.waitForFunction(() => window.raytree.editor.text.includes('"glass ball"'));
    await page.waitForSelector('#validation[data-state="valid"]');
  }

  step("meshes from inline OBJ get a wireframe");
  {
    await page.selectOption("#examples", "obj");
    await page.waitForSelector('#validation[data-state="valid"]');
    await renderEditor();
    const edges = await page.evaluate(() => window.raytree.view3d.objects.filter((o) => window.raytree.state.scene.objects[o.index].obj).map((o) => o.edges.length));
    assert.ok(edges.length && edges.every((n) => n > 10), `OBJ meshes drawn (${edges})`);
  }

  step("a 1M-triangle mesh renders while the page stays responsive (no long task over 50 ms)");
  {
    // terrain.ply: a heightfield of 999,698 triangles, in the server's --assets.
    const terrain = {
      camera: { eye: [0, 1.1, -1.6], look_at: [0, -0.1, 0.1], up: [0, 1, 0], fov_y: 45, width: 640, height: 480 },
      render: { max_depth: 2 },
      background: [0.1, 0.1, 0.15],
      ambient: [0.1, 0.1, 0.1],
      lights: [{ type: "point", position: [1.5, 2, -1], color: [1, 1, 1] }],
      materials: { ground: { color: [0.6, 0.55, 0.4], diffuse: 0.8, specular: 0.2 } },
      objects: [{ type: "mesh", file: "terrain.ply", material: "ground" }],
    };
    await page.evaluate(() => {
      window.__longTasks = [];
      new PerformanceObserver((list) => { for (const e of list.getEntries()) window.__longTasks.push(e.duration); })
        .observe({ type: "longtask" });
    });
    // The observer sees a task of 80 ms (so that none seen below means none there).
    await page.evaluate(() => setTimeout(() => { const t = performance.now(); while (performance.now() - t < 80) { /* busy */ } }, 0));
    await page.waitForFunction(() => window.__longTasks.some((d) => d >= 80), null, { timeout: 5000 });
    const t0 = Date.now();
    await setScene(JSON.stringify(terrain, null, 2));
    await page.waitForSelector('#validation[data-state="valid"]');
    // The window opens once the editor has drawn the new text: replacing the editor's whole
    // state is a frame of its own (20-30 ms, past 50 when the machine's cores are busy), and
    // it is not the render.
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await page.evaluate(() => { window.__longTasks = []; });
    await renderEditor({ cache: false });
    const took = Date.now() - t0;
    const longest = await page.evaluate(() => Math.max(0, ...window.__longTasks));
    console.log(`explorer: 1M-triangle render ${took} ms from the scene set to the image shown; longest task ${longest.toFixed(1)} ms`);
    assert.ok(longest <= 50, `a long task of ${longest} ms while the 1M-triangle scene rendered`);
    // And a pixel of it traced (after the window watched: drawing a tree is not the render).
    await clickPixel(320, 300);
  }

  if (keyedBase) {
    step("API keys: asked for, refused when wrong, kept per tab unless remembered, and the scene kept");
    const kp = watch(await context.newPage());
    await kp.goto(`${keyedBase}/`);
    await kp.waitForFunction(() => document.querySelectorAll("#examples option").length > 2);
    await kp.waitForSelector('#validation[data-state="invalid"]');
    assert.match(await kp.textContent("#validation"), /needs an API key/);
    const mine = JSON.stringify(small(whitted, 64, 48), null, 2);
    await kp.evaluate((t) => window.raytree.setScene(t), mine);
    await kp.click("#settings summary").catch(() => {});
    if (!(await kp.evaluate(() => document.getElementById("settings").open))) await kp.click("#settings summary");
    await kp.fill("#api-key", "not-the-key");
    await kp.press("#api-key", "Enter");
    await kp.dispatchEvent("#api-key", "change");
    await kp.waitForFunction(() => /does not accept this API key/.test(document.getElementById("validation").textContent));
    assert.equal(await kp.evaluate(() => window.raytree.editor.text), mine, "entering a key keeps the scene being edited");
    await kp.fill("#api-key", key);
    await kp.dispatchEvent("#api-key", "change");
    await kp.waitForSelector('#validation[data-state="valid"]');
    assert.equal(await kp.evaluate(() => window.raytree.editor.text), mine);
    assert.deepEqual(await kp.evaluate(() => [sessionStorage.getItem("raytree.key"), localStorage.getItem("raytree.key")]), [key, null], "kept for the tab only by default");
    await kp.check("#remember-key");
    assert.deepEqual(await kp.evaluate(() => [sessionStorage.getItem("raytree.key"), localStorage.getItem("raytree.key")]), [null, key], "remembered on this device when asked");
    await kp.uncheck("#remember-key");
    assert.equal(await kp.evaluate(() => localStorage.getItem("raytree.key")), null, "and forgotten again");
    page.bringToFront && await kp.bringToFront();
    const save = page; // axe runs on `page`: check this one too
    await kp.evaluate(axeSource);
    const v = await kp.evaluate(async () => (await window.axe.run(document)).violations.map((x) => `${x.impact} ${x.id}`));
    assert.deepEqual(v, [], "axe-core on the key settings");
    void save;
    await kp.close();
  }

  step("the API reference lays out every operation");
  await page.goto(`${base}/docs`);
  await page.waitForSelector('#reference[data-ready="true"]');
  const ops = await page.locator("[data-operation]").count();
  const spec = await (await fetch(`${base}/openapi.json`)).json();
  const wantOps = Object.values(spec.paths).reduce((n, item) => n + ["get", "post", "delete"].filter((m) => item[m]).length, 0);
  assert.equal(ops, wantOps, "one card per operation");
  const order = await page.locator("[data-operation]").evaluateAll((cards) => cards.slice(0, 4).map((c) => c.dataset.operation));
  assert.deepEqual(order, ["renders_create", "renders_get", "renders_image", "renders_trace"], "ordered by task: submit, poll, image, trace");
  const code = await page.locator("#reference .md code").count();
  assert.ok(code > 10, `the descriptions' Markdown rendered (${code} code spans)`);
  const raw = await page.locator("#reference .md").evaluateAll((ds) => ds.filter((d) => /\*\*|`/.test(d.textContent)).length);
  assert.equal(raw, 0, "no Markdown left as text");
  await page.setViewportSize({ width: 390, height: 844 });
  await page.waitForTimeout(200);
  const docsOverflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  assert.ok(docsOverflow <= 1, `the API reference wraps on a phone (${docsOverflow} px too wide)`);
  await page.screenshot({ path: `${shots}/docs-phone.png`, fullPage: false });
  await page.setViewportSize({ width: 1400, height: 900 });
  await page.goto(`${base}/`);
  await page.waitForSelector('#validation[data-state="valid"]');

  step("a phone-sized window");
  await page.setViewportSize({ width: 390, height: 844 });
  await page.waitForTimeout(200);
  const { overflow, wide } = await page.evaluate(() => ({
    overflow: document.documentElement.scrollWidth - window.innerWidth,
    wide: [...document.querySelectorAll("body *")]
      .filter((e) => e.getBoundingClientRect().right > window.innerWidth + 1)
      .slice(0, 8).map((e) => `${e.tagName.toLowerCase()}#${e.id}.${e.className}`),
  }));
  assert.ok(overflow <= 1, `no sideways scrolling on a phone (${overflow} px too wide: ${wide.join(", ")})`);
  await page.screenshot({ path: `${shots}/explorer-phone.png`, fullPage: true });
  await axe("a phone-sized window");

  assert.deepEqual(foreign, [], "no request leaves the server");
  assert.deepEqual(errors, [], "no script errors");
  step("all checks passed");
} finally {
  await browser.close();
}
