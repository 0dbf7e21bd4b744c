// Loads a run's report.html in headless Chromium (Debian's chromium, driven by playwright-core)
// and checks it: no console error, every chart holds the run's data points, the 3D view and the
// slice show the particles, and a screenshot is not blank.
//
//   node report_page.mjs RUN_FOLDER [SCREENSHOT.png]      (exit status 0: every check held)

import { existsSync, readdirSync, readFileSync } from "node:fs";
import { resolve } from "node:path";
import { pathToFileURL } from "node:url";
import { chromium } from "playwright-core";
import { PNG } from "pngjs";

const [folder, shot = `${folder}/report-screenshot.png`] = process.argv.slice(2);
const failures = [];
const check = (what, ok) => { if (!ok) failures.push(what); };

// The run's tests (one, or a sub-folder per confining pressure) and their shearing rows, from
// their own history.csv.
const tests = existsSync(`${folder}/history.csv`) ? [folder]
  : readdirSync(folder).map((d) => `${folder}/${d}`).filter((d) => existsSync(`${d}/history.csv`))
      .sort((a, b) => parseFloat(a.split("/").pop()) - parseFloat(b.split("/").pop()));
const shearRows = tests.map((t) => readFileSync(`${t}/history.csv`, "utf8").trim().split("\n")
  .filter((l) => l.startsWith("shear,")).length);

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--use-angle=swiftshader", "--enable-unsafe-swiftshader"],
});
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 2400 } });
  const errors = [];
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("request", (r) => { if (!r.url().startsWith("file:") && !r.url().startsWith("data:"))
                                errors.push(`network request to ${r.url()}`); });
  await page.goto(pathToFileURL(resolve(folder, "report.html")).href);
  await page.waitForFunction(() => window.grainlab && window.grainlab.ready, null,
                             { timeout: 60000 });
  const state = await page.evaluate(() => {
    const g = window.grainlab;
    const charts = {};
    for (const [id, c] of Object.entries(g.charts))
      charts[id] = c.data.datasets.map((d) => d.data.length);
    const v = g.views.view3d;
    return { charts, particles: v?.particles, chains: v?.chainCount, shown: v?.shownChains(),
             frame: v?.frameTime(5),
             cut: g.views.slice?.cut, table: document.querySelectorAll("#summary tr").length };
  });
  check(`console errors: ${errors.join(" | ")}`, errors.length === 0);
  const shear = JSON.parse(readFileSync(`${tests[0]}/summary.json`, "utf8")).test === "direct_shear";
  for (const id of shear ? ["tau", "dv", "ratio", "sn", "n"] : ["q", "ev", "path"])
    check(`chart ${id}: ${state.charts[id]} points, want ${shearRows}`,
          String(state.charts[id]) === String(shearRows));
  check(`chart cn: ${state.charts.cn} points, want ${shearRows} twice`,
        String(state.charts.cn) === String(shearRows.flatMap((n) => [n, n])));
  if (tests.length > 1 && shear) // peaks, their line, residuals, their line
    check(`Mohr–Coulomb lines: ${state.charts.envelope}`,
          String(state.charts.envelope) === String([tests.length, 2, tests.length, 2]));
  else if (tests.length > 1) // a circle per test and the envelope
    check(`Mohr circles: ${state.charts.mohr}`, state.charts.mohr?.length === tests.length + 1);
  const particles = Number(/NumberOfPoints="(\d+)"/.exec(
    readFileSync(`${tests[0]}/snapshots/particles_0000.vtu`, "latin1"))[1]);
  check(`3D view: ${state.particles} particles, want ${particles}`, state.particles === particles);
  check(`force chains: ${state.shown} of ${state.chains} shown`,
        state.chains > 0 && state.shown > 0 && state.shown <= state.chains);
  check(`slice: ${state.cut} particles cut`, state.cut > 0 && state.cut < particles);
  check(`summary table: ${state.table} rows`, state.table > 10);

  const png = PNG.sync.read(await page.screenshot({ path: shot, fullPage: true }));
  // Non-blank: many pixels differ from the white page, in many colours.
  const colours = new Set();
  let inked = 0;
  for (let i = 0; i < png.data.length; i += 4) {
    const [r, g, b] = [png.data[i], png.data[i + 1], png.data[i + 2]];
    if (r < 240 || g < 240 || b < 240) ++inked;
    colours.add((r >> 3) << 10 | (g >> 3) << 5 | (b >> 3));
  }
  const fraction = inked / (png.width * png.height);
  check(`screenshot: ${(100 * fraction).toFixed(1)} % inked`, fraction > 0.05);
  check(`screenshot: ${colours.size} colours`, colours.size > 50);
  // The 3D canvas itself drew something (WebGL in software).
  const view = await page.locator("#view3d canvas").screenshot();
  const v = PNG.sync.read(view);
  let drawn = 0;
  for (let i = 0; i < v.data.length; i += 4) if (v.data[i + 1] < 200) ++drawn;
  check(`3D canvas: ${drawn} drawn pixels`, drawn > 0.05 * v.width * v.height);
  console.log(`report page: ${Object.keys(state.charts).length} charts of ${shearRows} points, ` +
              `${state.particles} particles, ${state.shown} force chains shown, ` +
              `${state.cut} particles in the slice, ${(100 * fraction).toFixed(1)} % of the ` +
              `screenshot inked; 3D view ${state.frame.toFixed(0)} ms per frame (software WebGL)`);
} finally {
  await browser.close();
}
for (const f of failures) console.log("FAILED:", f);
process.exit(failures.length ? 1 : 0);
