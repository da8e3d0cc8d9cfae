// The explorer in a real browser: headless Chromium driven by playwright-core against a
// running raytree. Usage: node tests/browser/explorer.mjs BASE_URL SCREENSHOT_DIR
// (tests/browser.rs starts the server and runs this; CHROMIUM names the browser binary).
import { createRequire } from "node:module";
import { mkdirSync } from "node:fs";
import assert from "node:assert/strict";

// Through require, which looks in NODE_PATH (where .ci/run installs playwright-core).
const { chromium } = createRequire(import.meta.url)("playwright-core");
const [base, shots] = process.argv.slice(2);
mkdirSync(shots, { recursive: true });
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync"],
});
const step = (what) => console.log(`explorer: ${what}`);
const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
const foreign = [];
page.on("request", (r) => { if (!r.url().startsWith(base) && !r.url().startsWith("data:") && !r.url().startsWith("blob:")) foreign.push(r.url()); });
const errors = [];
page.on("pageerror", (e) => errors.push(String(e)));

try {
  step("load the page and the examples");
  await page.goto(`${base}/`);
  await page.waitForFunction(() => document.querySelectorAll("#examples option").length > 2);
  await page.waitForSelector('#validation[data-state="valid"]');
  assert.equal(await page.inputValue("#examples"), "whitted");

  step("keyboard: Tab reaches the render button");
  await page.focus("#examples");
  let reached = false;
  for (let i = 0; i < 12 && !reached; i++) {
    await page.keyboard.press("Tab");
    reached = await page.evaluate(() => document.activeElement?.id === "render");
  }
  assert.ok(reached, "the render button is reachable with Tab");

  step("render scenes/whitted.json");
  await page.click("#render");
  await page.waitForSelector('#canvas[data-ready="true"]', { timeout: 120000 });
  assert.equal(await page.getAttribute("#job-status", "data-status"), "done");
  const jobId = await page.evaluate(() => window.raytree.state.job.id);

  step("find a pixel that sees the glass sphere, with a refraction child");
  const firstRefraction = (node) => {
    for (const c of node.children || []) {
      if (c.kind === "refraction") return c;
      const r = firstRefraction(c);
      if (r) return r;
    }
    return null;
  };
  // Document order of the tree view = depth first, children in order.
  const dfsRefraction = (node) => {
    if (node.kind === "refraction") return node;
    for (const c of node.children || []) { const r = dfsRefraction(c); if (r) return r; }
    return null;
  };
  let pixel = null, tree = null;
  for (let y = 200; y < 480 && !pixel; y += 8) {
    for (let x = 100; x < 400 && !pixel; x += 8) {
      const t = await (await fetch(`${base}/v1/renders/${jobId}/trace?x=${x}&y=${y}`)).json();
      const root = t.samples[0].ray;
      if (root.hit?.material === "glass" && firstRefraction(root)) { pixel = [x, y]; tree = t; }
    }
  }
  assert.ok(pixel, "a pixel on the glass sphere");

  step(`click pixel ${pixel}`);
  const { zoom, pan } = await page.evaluate(() => ({ zoom: window.raytree.state.zoom, pan: window.raytree.state.pan }));
  const box = await page.locator("#viewport").boundingBox();
  await page.mouse.click(box.x + pan[0] + (pixel[0] + 0.5) * zoom, box.y + pan[1] + (pixel[1] + 0.5) * zoom);
  await page.waitForSelector('#panel-tree details[data-kind="refraction"]');
  assert.deepEqual(await page.evaluate(() => window.raytree.state.pixel), pixel);
  const want = dfsRefraction(tree.samples[0].ray);
  const shown = await page.evaluate(() => {
    const d = document.querySelector('#panel-tree details[data-kind="refraction"]');
    const f = (name) => JSON.parse(d.querySelector(`:scope > dl [data-field="${name}"]`).dataset.value);
    return { t: f("t"), local: f("local"), color: f("color"), weight: f("weight"), depth: f("depth"), path: d.dataset.path };
  });
  assert.equal(shown.t, want.hit.t, "t as the trace endpoint gives it");
  assert.deepEqual(shown.local, want.local);
  assert.deepEqual(shown.color, want.color);
  assert.deepEqual(shown.weight, want.weight);
  assert.equal(shown.depth, want.depth);
  await page.screenshot({ path: `${shots}/explorer-tree.png` });

  step("the sum panel adds up");
  await page.click(`#panel-tree details[data-path="${shown.path}"] > summary`);
  await page.click("#tab-sum");
  await page.waitForSelector("#panel-sum .check-ok");
  await page.screenshot({ path: `${shots}/explorer-sum.png` });

  step("the 3D view draws");
  await page.click("#tab-3d");
  const drawn = await page.evaluate(() => {
    const c = document.getElementById("view3d"), g = c.getContext("2d");
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let lit = 0;
    for (let i = 3; i < d.length; i += 4) if (d[i] > 0) lit++;
    return lit;
  });
  assert.ok(drawn > 1000, `the 3D view has lines (${drawn} pixels drawn)`);
  await page.screenshot({ path: `${shots}/explorer-3d.png` });
  await page.click("#tab-stats");
  await page.waitForSelector('#panel-stats [data-stat="primary"]');
  assert.equal(Number(await page.textContent('#panel-stats [data-stat="primary"]')), 640 * 480);

  step("a broken scene shows its error at its JSON path");
  const whitted = JSON.parse(await page.inputValue("#editor"));
  const broken = structuredClone(whitted);
  broken.camera.fov_y = -5;
  await page.fill("#editor", JSON.stringify(broken, null, 2));
  await page.waitForSelector('#validation[data-state="invalid"] code[data-path="camera.fov_y"]');
  await page.screenshot({ path: `${shots}/explorer-invalid.png` });

  step("cancel a running render");
  const heavy = structuredClone(whitted);
  Object.assign(heavy.camera, { width: 1600, height: 1200 });
  heavy.render.adaptive = { threshold: 0.0001, max_samples: 64 };
  await page.fill("#editor", JSON.stringify(heavy));
  await page.waitForSelector('#validation[data-state="valid"]');
  await page.click("#render");
  await page.waitForSelector('#job-status[data-status="running"]', { timeout: 60000 });
  await page.click("#cancel");
  await page.waitForSelector('#job-status[data-status="cancelled"]', { timeout: 30000 });

  step("an adaptive render offers its pixel classes");
  const adaptive = structuredClone(whitted);
  adaptive.render.adaptive = { threshold: 0.02, max_samples: 16 };
  await page.fill("#editor", JSON.stringify(adaptive, null, 2));
  await page.waitForSelector('#validation[data-state="valid"]');
  await page.click("#render");
  await page.waitForFunction(() => document.querySelector("#job-status")?.dataset.status === "done" && !document.querySelector("#show-classes").disabled, null, { timeout: 120000 });
  await page.check("#show-classes");
  await page.screenshot({ path: `${shots}/explorer-classes.png` });

  step("the API reference lays out every operation");
  await page.goto(`${base}/docs`);
  await page.waitForSelector('#reference[data-ready="true"]');
  const ops = await page.locator("[data-operation]").count();
  const spec = await (await fetch(`${base}/openapi.json`)).json();
  const wantOps = Object.values(spec.paths).reduce((n, item) => n + ["get", "post", "delete"].filter((m) => item[m]).length, 0);
  assert.equal(ops, wantOps, "one card per operation");
  await page.click('[data-operation="renders_create"] details summary');
  await page.screenshot({ path: `${shots}/docs.png` });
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

  assert.deepEqual(foreign, [], "no request leaves the server");
  assert.deepEqual(errors, [], "no script errors");
  step("all checks passed");
} finally {
  await browser.close();
}
