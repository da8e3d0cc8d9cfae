// The explorer's screenshots for docs/explorer.md, at 1400×900 and at phone size (390×844,
// the whole page): the first view, a traced glass pixel, compare mode, and an error in the
// editor. Usage: node tests/browser/screenshots.mjs BASE_URL OUT_DIR (screenshots.sh starts
// a server and runs this).
import { createRequire } from "node:module";
import { mkdirSync, readFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const { chromium } = createRequire(import.meta.url)("playwright-core");
const [base, out] = process.argv.slice(2);
mkdirSync(out, { recursive: true });
const whitted = JSON.parse(readFileSync(join(here, "../../scenes/whitted.json"), "utf8"));
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync"],
});

async function shoot(name, width, height) {
  const phone = width < 700;
  const page = await browser.newPage({ viewport: { width, height } });
  const shot = (what) => page.screenshot({ path: join(out, `${what}-${name}.png`), fullPage: phone });
  const ready = () => page.waitForFunction(() => window.raytree?.state.job?.status === "done" && document.querySelector("#canvas").dataset.ready === "true", null, { timeout: 120000 });
  const click = async (x, y, which = "b") => {
    const { zoom, pan, side, w } = await page.evaluate(() => ({ ...window.raytree.state.view, ...window.raytree.frame() }));
    const box = await page.locator("#viewport").boundingBox();
    const ox = side && which === "b" ? w + 12 : 0;
    await page.mouse.click(box.x + pan[0] + (x + ox + 0.5) * zoom, box.y + pan[1] + (y + 0.5) * zoom);
    await page.waitForFunction(([x, y]) => window.raytree.state.tree?.pixel[0] === x && window.raytree.state.tree?.pixel[1] === y, [x, y]);
    await page.waitForTimeout(150);
  };

  await page.goto(`${base}/`);
  await page.waitForSelector('#validation[data-state="valid"]');
  await page.click("#render");
  await ready();
  await page.mouse.move(1, 1);
  await shot("first-view");

  // A glass pixel: the glass ball's refraction, a node two levels down selected.
  await click(292, 200);
  await page.evaluate(() => window.raytree.select("0.0.0"));
  await page.mouse.move(1, 1);
  await shot("glass-pixel");

  // Compare: Whitted against the same scene with a water-like glass (ior 1.33).
  await page.click("#pin");
  const changed = structuredClone(whitted);
  changed.materials.glass.ior = 1.33;
  await page.evaluate((t) => window.raytree.setScene(t), JSON.stringify(changed));
  await page.click("#format");
  await page.waitForSelector('#validation[data-state="valid"]');
  const before = await page.evaluate(() => window.raytree.state.job.id);
  await page.click("#render");
  await page.waitForFunction((b) => window.raytree.state.job?.id !== b, before);
  await ready();
  await page.selectOption("#compare-mode", "side");
  await click(292, 200);
  await page.click("#tab-compare");
  await page.mouse.move(1, 1);
  await shot("compare");

  // An error in the editor, shown (the image back to B, the tree tab).
  await page.selectOption("#compare-mode", "b");
  await page.click("#tab-tree");
  const broken = structuredClone(whitted);
  broken.objects[2].radius = -1;
  await page.evaluate((t) => window.raytree.setScene(t), JSON.stringify(broken));
  await page.click("#format");
  await page.waitForSelector('#validation[data-state="invalid"] #show-error');
  await page.click("#show-error");
  await page.waitForTimeout(150);
  await page.locator("#validation").scrollIntoViewIfNeeded();
  await shot("editor-error");
  await page.close();
}

await shoot("1400x900", 1400, 900);
await shoot("390x844", 390, 844);
await browser.close();
console.log(`screenshots written to ${out}`);
