// Loads a run's report.html in headless Chromium (Debian's chromium, driven by playwright-core)
// and checks it: no console error, every chart holds the run's data points, the 3D view and the
// slice show the particles, and a screenshot is not blank; with a sleeve, its bulging chart and
// its surface in the 3D view are drawn; a cyclic test's per-cycle charts hold one point per
// cycle and its permanent strain (strain control: its secant modulus) is drawn, and with
// several strain amplitudes the modulus reduction curve.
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
             sleeve: v?.sleeveTriangles,
             frame: v?.frameTime(5),
             cut: g.views.slice?.cut, table: document.querySelectorAll("#summary tr").length };
  });
  check(`console errors: ${errors.join(" | ")}`, errors.length === 0);
  /// Pixels of an element's screenshot within 24 of the colour rgb on every channel.
  const inkOf = async (selector, rgb) => {
    const p = PNG.sync.read(await page.locator(selector).screenshot());
    let n = 0;
    for (let i = 0; i < p.data.length; i += 4)
      if (rgb.every((c, k) => Math.abs(p.data[i + k] - c) <= 24)) ++n;
    return n;
  };
  /// The fraction of an element's screenshot that is not white.
  const drawnIn = async (selector) => {
    const p = PNG.sync.read(await page.locator(selector).screenshot());
    let n = 0;
    for (let i = 0; i < p.data.length; i += 4)
      if (p.data[i] < 235 || p.data[i + 1] < 235 || p.data[i + 2] < 235) ++n;
    return n / (p.width * p.height);
  };
  const kind = JSON.parse(readFileSync(`${tests[0]}/summary.json`, "utf8")).test;
  const shear = kind === "direct_shear";
  if (kind === "cyclic_triaxial") {
    // One point per cycle of cycles.csv in each per-cycle chart, the history's rows in the
    // loops; the permanent strain's curve is drawn in its colour.
    const cycles = tests.map((t) => readFileSync(`${t}/cycles.csv`, "utf8").trim().split("\n")
      .length - 1);
    const strain = JSON.parse(readFileSync(`${tests[0]}/summary.json`, "utf8")).control === "strain";
    for (const id of strain ? ["ev", "esec", "damping", "track"]
                            : ["ep", "eplog", "mr", "damping", "track"])
      check(`chart ${id}: ${state.charts[id]} points, want ${cycles}`,
            String(state.charts[id]) === String(cycles));
    check(`chart q: ${state.charts.q} points, want ${shearRows}`,
          String(state.charts.q) === String(shearRows));
    const main = strain ? "esec" : "ep";
    const blue = await inkOf(`#chart-${main}`, [0x1f, 0x77, 0xb4]);
    check(`${main} chart: ${blue} pixels of its curve`, blue > 100);
    if (strain && tests.length > 1) {
      check(`modulus reduction chart: ${state.charts.modulus} points, want ${tests.length}`,
            String(state.charts.modulus) === String([tests.length]));
      const curve = await inkOf("#chart-modulus", [0x1f, 0x77, 0xb4]);
      check(`modulus reduction chart: ${curve} pixels of its curve`, curve > 100);
    }
  } else {
    for (const id of shear ? ["tau", "dv", "ratio", "sn", "n"] : ["q", "ev", "path", "eta", "phimob"])
      check(`chart ${id}: ${state.charts[id]} points, want ${shearRows}`,
            String(state.charts[id]) === String(shearRows));
    check(`chart cn: ${state.charts.cn} points, want ${shearRows} twice`,
          String(state.charts.cn) === String(shearRows.flatMap((n) => [n, n])));
  }
  if (tests.length > 1 && shear) // peaks, their line, residuals, their line
    check(`Mohr–Coulomb lines: ${state.charts.envelope}`,
          String(state.charts.envelope) === String([tests.length, 2, tests.length, 2]));
  else if (kind === "triaxial") // a circle per test and the envelope
    check(`Mohr circles: ${state.charts.mohr}`, state.charts.mohr?.length === tests.length + 1);
  if (kind === "triaxial") {
    // What the summary says depends on the drainage, and a line through two points has no R².
    const text = await page.evaluate(() => document.getElementById("summary-box").innerText);
    const drained = JSON.parse(readFileSync(`${tests[0]}/summary.json`, "utf8")).drainage ===
      "drained";
    check(`summary: Δu of a drained test not shown as a number`,
          !drained || /final Δu \[kPa\]\s+— \(drained\)/.test(text));
    if (tests.length === 2)
      check(`summary: no R² through two points`, text.includes("through two points: no R²"));
    // The mobilised friction angle and, drained, the stress–dilatancy points are drawn.
    const phi = await inkOf("#chart-phimob", [0x1f, 0x77, 0xb4]);
    check(`mobilised friction chart: ${phi} pixels of its curve`, phi > 100);
    if (drained) {
      const d = await inkOf("#chart-dilatancy", [0x1f, 0x77, 0xb4]);
      check(`stress–dilatancy chart: ${d} pixels of its points`, d > 100);
    }
  }
  const particles = Number(/NumberOfPoints="(\d+)"/.exec(
    readFileSync(`${tests[0]}/snapshots/particles_0000.vtu`, "latin1"))[1]);
  check(`3D view: ${state.particles} particles, want ${particles}`, state.particles === particles);
  check(`force chains: ${state.shown} of ${state.chains} shown`,
        state.chains > 0 && state.shown > 0 && state.shown <= state.chains);
  // The chains are drawn: with the particles hidden, the 3D canvas holds their red (compression)
  // pixels; with none shown, it holds none.
  const redIn = async () => {
    const p = PNG.sync.read(await page.locator("#view3d canvas").screenshot());
    let n = 0;
    for (let i = 0; i < p.data.length; i += 4)
      if (p.data[i] > 110 && p.data[i + 1] < 90 && p.data[i + 2] < 90) ++n;
    return n / (p.width * p.height);
  };
  await page.evaluate(() => {
    const v = window.grainlab.views.view3d;
    v.setColouring("hidden");
    v.setChainThreshold(1);
  });
  const chainInk = await redIn();
  await page.evaluate(() => window.grainlab.views.view3d.setChainThreshold(1e9));
  const noChainInk = await redIn();
  check(`force chains drawn: ${(100 * chainInk).toFixed(2)} % of the 3D view red, ` +
        `${(100 * noChainInk).toFixed(2)} % with none shown`, chainInk > 0.005 && noChainInk === 0);
  await page.evaluate(() => // back to what the page's controls say
    document.getElementById("chain-threshold").dispatchEvent(new Event("input")));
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
  // A sleeve: the bulging chart has a profile per picked strain, one point per node ring, and
  // draws them; the 3D view draws the sleeve (its pixels go when it is hidden, particles and
  // chains hidden too).
  const walls = readFileSync(`${tests[0]}/snapshots/walls_0000.vtu`, "latin1");
  const rings = readFileSync(`${tests[0]}/history.csv`, "utf8").split("\n")[0].split(",")
    .filter((c) => /^ring\d+_height/.test(c)).length;
  if (rings > 0) {
    check(`bulging chart: ${state.charts.bulging} points, want ${rings} per profile`,
          state.charts.bulging?.length >= 2 && state.charts.bulging.every((n) => n === rings));
    const blue = await inkOf("#chart-bulging", [0x1f, 0x77, 0xb4]);
    check(`bulging chart: ${blue} pixels of its first profile`, blue > 100);
    check(`3D view: ${state.sleeve} sleeve triangles`, state.sleeve > 0 && walls.includes('Name="membrane"'));
    await page.evaluate(() => {
      const v = window.grainlab.views.view3d;
      v.setColouring("hidden");
      v.setChainThreshold(1e9);
      v.setSleeve(true);
    });
    const withSleeve = await drawnIn("#view3d canvas");
    await page.evaluate(() => window.grainlab.views.view3d.setSleeve(false));
    const without = await drawnIn("#view3d canvas");
    check(`3D sleeve: ${withSleeve} pixels drawn, ${without} once hidden`,
          withSleeve > 0.05 && without < 0.01);
  }
  console.log(`report page: ${Object.keys(state.charts).length} charts of ${shearRows} points, ` +
              `${state.particles} particles, ${state.shown} force chains shown, ` +
              `${state.cut} particles in the slice, ${(100 * fraction).toFixed(1)} % of the ` +
              `screenshot inked; 3D view ${state.frame.toFixed(0)} ms per frame (software WebGL)`);
} finally {
  await browser.close();
}
for (const f of failures) console.log("FAILED:", f);
process.exit(failures.length ? 1 : 0);
