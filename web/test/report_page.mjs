// Loads a run's report.html in headless Chromium (Debian's chromium, driven by playwright-core)
// and checks it: no console error, every chart holds the run's data points, the 3D view and the
// slice show the particles, the 3D view the rigid walls, and a screenshot is not blank; with a
// sleeve, its bulging chart and its surface in the 3D view are drawn; a cyclic test's per-cycle charts hold one point per
// cycle and its permanent strain (strain control: its secant modulus) is drawn, with several
// strain amplitudes the modulus reduction curve, undrained the lines of the effective stress
// path's steepest stress ratios, and with tests that liquefied the CSR–N points and the curve fitted through them;
// the contact fabric's anisotropy and its rose of normals are drawn, and a laboratory curve given
// to grainlab report --lab is drawn over the q chart; the specimen's grading curves are drawn; a
// stage programme's table of results and its compression and every-stage curves are drawn.
//
//   node report_page.mjs RUN_FOLDER [SCREENSHOT.png]      (exit status 0: every check held)

import { existsSync, readdirSync, readFileSync } from "node:fs";
import { PNG } from "pngjs";
import { inkOf as inkIn, launch, openReport } from "./page.mjs";

const [folder, shot = `${folder}/report-screenshot.png`] = process.argv.slice(2);
const failures = [];
const check = (what, ok) => { if (!ok) failures.push(what); };

// The run's tests (one, or a sub-folder per confining pressure) and their shearing rows, from
// their own history.csv.
const tests = existsSync(`${folder}/history.csv`) ? [folder]
  : readdirSync(folder).map((d) => `${folder}/${d}`).filter((d) => existsSync(`${d}/history.csv`))
      .sort((a, b) => parseFloat(a.split("/").pop()) - parseFloat(b.split("/").pop()));
const shearRows = tests.map((t) => readFileSync(`${t}/history.csv`, "utf8").trim().split("\n")
  .filter((l) => /^shear( \d+)?,/.test(l)).length);

const browser = await launch();
try {
  const { page, errors } = await openReport(browser, folder);
  const state = await page.evaluate(() => {
    const g = window.grainlab;
    // Each chart's datasets' points, the laboratory curves overlaid (grainlab report --lab)
    // apart.
    const charts = {}, lab = {};
    const isLab = (d) => d.label.startsWith("lab: ");
    for (const [id, c] of Object.entries(g.charts)) {
      charts[id] = c.data.datasets.filter((d) => !isLab(d)).map((d) => d.data.length);
      lab[id] = c.data.datasets.filter(isLab).map((d) => d.data.length);
    }
    const labCurves = JSON.parse(document.getElementById("grainlab-data").textContent).lab;
    const v = g.views.view3d;
    return { charts, lab, labCurves, particles: v?.particles, chains: v?.chainCount, shown: v?.shownChains(),
             sleeve: v?.sleeveTriangles, walls: v?.wallTriangles,
             frame: v?.frameTime(5),
             cut: g.views.slice?.cut, table: document.querySelectorAll("#summary tr").length };
  });
  check(`console errors: ${errors.join(" | ")}`, errors.length === 0);
  const inkOf = (selector, rgb) => inkIn(page, selector, rgb);
  /// Shows or hides datasets of a chart by index.
  const showDatasets = (id, indices, shown) => page.evaluate(([i, ks, on]) => {
    const c = window.grainlab.charts[i];
    for (const k of ks) c.setDatasetVisibility(k, on);
    c.update();
  }, [id, indices, shown]);
  const blueRgb = [0x1f, 0x77, 0xb4], redRgb = [0xd6, 0x27, 0x28];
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
    const blue = await inkOf(`#chart-${main}`, blueRgb);
    check(`${main} chart: ${blue} pixels of its curve`, blue > 100);
    const summaries = tests.map((t) => JSON.parse(readFileSync(`${t}/summary.json`, "utf8")));
    if (summaries.some((s) => s.drainage === "undrained")) {
      // The effective stress path of each test and its two lines of steepest stress ratio (two
      // points each), and with a monotonic critical state its two failure lines in black;
      // with the paths hidden the first test's lines are still drawn in its colour, and with
      // the lines hidden too, nothing is.
      const n = tests.length, paths = [...Array(n).keys()];
      const lines = [...Array(2 * n).keys()].map((k) => n + k);
      const critical = summaries[0].critical_state_friction_angle_deg != null ? 2 : 0;
      check(`chart path: ${state.charts.path} points, want ${shearRows} and 2 per line`,
            String(state.charts.path) ===
              String([...shearRows, ...lines.map(() => 2), ...Array(critical).fill(2)]));
      if (critical) {
        const black = await inkOf("#chart-path", [0, 0, 0]);
        await showDatasets("path", [2 * n + n, 2 * n + n + 1], false);
        const hidden = await inkOf("#chart-path", [0, 0, 0]);
        await showDatasets("path", [2 * n + n, 2 * n + n + 1], true);
        // (the lines are clipped to the paths' q range: short segments near the origin)
        check(`critical-state lines: ${black} black pixels, ${hidden} with them hidden`,
              black > 20 && hidden < black / 4);
      }
      await showDatasets("path", paths, false);
      const line = await inkOf("#chart-path", blueRgb);
      await showDatasets("path", lines, false);
      const none = await inkOf("#chart-path", blueRgb);
      await showDatasets("path", [...paths, ...lines], true);
      check(`steepest stress ratio lines: ${line} pixels, ${none} with them hidden`, line > 100 && none === 0);
    }
    const liquefied = summaries.filter((s) => s.liquefied).length;
    if (liquefied > 1) {
      // The cycles to liquefaction of each test (blue points) and the power law through them
      // (red), drawn inside the chart.
      check(`chart csrn: ${state.charts.csrn} points, want ${liquefied} and 2`,
            String(state.charts.csrn) === String([liquefied, 2]));
      const points = await inkOf("#chart-csrn", blueRgb);
      const fit = await inkOf("#chart-csrn", redRgb);
      check(`CSR–N chart: ${points} pixels of its points, ${fit} of the fitted curve`,
            points > 40 && fit > 100);
    }
    if (strain && tests.length > 1) {
      check(`modulus reduction chart: ${state.charts.modulus} points, want ${tests.length}`,
            String(state.charts.modulus) === String([tests.length]));
      const curve = await inkOf("#chart-modulus", blueRgb);
      check(`modulus reduction chart: ${curve} pixels of its curve`, curve > 100);
    }
  } else {
    for (const id of shear ? ["tau", "dv", "ratio", "sn", "n"] : ["q", "ev", "eta", "phimob"])
      check(`chart ${id}: ${state.charts[id]} points, want ${shearRows}`,
            String(state.charts[id]) === String(shearRows));
    if (!shear) {
      // The paths, and the line of the ultimate states (two points, black, dashed) when a test
      // has a residual.
      const ultimate = tests.some((t) =>
        JSON.parse(readFileSync(`${t}/summary.json`, "utf8")).residual_friction_angle_deg != null);
      check(`chart path: ${state.charts.path} points, want ${shearRows}${ultimate ? " and 2" : ""}`,
            String(state.charts.path) === String([...shearRows, ...(ultimate ? [2] : [])]));
      if (ultimate) {
        const black = await inkOf("#chart-path", [0, 0, 0]);
        check(`chart path: ${black} pixels of the ultimate states' line`, black > 50);
      }
    }
    check(`chart cn: ${state.charts.cn} points, want ${shearRows} twice`,
          String(state.charts.cn) === String(shearRows.flatMap((n) => [n, n])));
  }
  // The contact fabric: its anisotropy at every shearing row (the triaxial tests), and the
  // rose of the first and the last snapshot (the last in red) round the even spread.
  if (!shear)
    check(`chart fabric: ${state.charts.fabric} points, want ${shearRows}`,
          String(state.charts.fabric) === String(shearRows));
  const snapshotCount = (readFileSync(`${tests[0]}/snapshots/particles.pvd`, "utf8")
    .match(/<DataSet /g) ?? []).length;
  if (snapshotCount > 1) {
    check(`chart rose: ${state.charts.rose} points, want 73 in each of 3 curves`,
          String(state.charts.rose) === "73,73,73");
    const last = await inkOf("#chart-rose", redRgb);
    check(`rose chart: ${last} pixels of the last snapshot's rose`, last > 100);
  }
  if (tests.length > 1 && shear) // peaks, their line, residuals, their line
    check(`Mohr–Coulomb lines: ${state.charts.envelope}`,
          String(state.charts.envelope) === String([tests.length, 2, tests.length, 2]));
  else if (kind === "triaxial") // a circle per test and the envelope
    check(`Mohr circles: ${state.charts.mohr}`, state.charts.mohr?.length === tests.length + 1);
  // The specimen's grading curves: input, scaled and generated, the generated in green.
  if (existsSync(`${folder}/grading.csv`)) {
    const rows = readFileSync(`${folder}/grading.csv`, "utf8").trim().split("\n").slice(1);
    const want = ["input", "scaled", "generated"].map((c) =>
      rows.filter((r) => r.startsWith(`${c},`)).length);
    check(`chart grading: ${state.charts.grading} points, want ${want}`,
          String(state.charts.grading) === String(want));
    const green = await inkOf("#chart-grading", [0x2c, 0xa0, 0x2c]);
    check(`grading chart: ${green} pixels of the generated curve`, green > 100);
  }
  // A laboratory curve of axial strain and q is drawn over the q chart, in black.
  const labQ = state.labCurves.filter((c) => c.columns.axial_strain && c.columns.q);
  if (kind === "triaxial" && labQ.length > 0) {
    check(`chart q: laboratory curves of ${state.lab.q} points, want ` +
          `${labQ.map((c) => c.columns.q.length)}`,
          String(state.lab.q) === String(labQ.map((c) => c.columns.q.length)));
    const black = await inkOf("#chart-q", [0, 0, 0]);
    check(`chart q: ${black} pixels of the laboratory curve`, black > 50);
  }
  if (kind === "triaxial") {
    // What the summary says depends on the drainage, and a line through two points has no R².
    const text = await page.evaluate(() => document.getElementById("summary-box").innerText);
    const drained = JSON.parse(readFileSync(`${tests[0]}/summary.json`, "utf8")).drainage ===
      "drained";
    check(`summary: Δu of a drained test not shown as a number`,
          !drained || /final Δu \[kPa\]\s+— \(drained\)/.test(text));
    if (tests.length === 2)
      check(`summary: no R² through two points`, text.includes("through two points: no R²"));
    // A stage programme: its table of results, and its e–log p′ and every-stage q curves drawn.
    const stages = JSON.parse(readFileSync(`${tests[0]}/summary.json`, "utf8")).stages;
    if (stages) {
      const rows = await page.evaluate(() => document.querySelectorAll("table.stages tr").length);
      check(`stage table: ${rows} rows, want ${stages.length + 1}`, rows === stages.length + 1);
      const said = { isotropic: /C[cs] = \d/, k0: /K0 = \d/, shear: /peak q \d/,
                     unload_reload: /E_ur = \d/, hold: /creep -?\d/ };
      for (const type of new Set(stages.map((s) => s.type)))
        check(`stage table: the result of a ${type} stage shown`, said[type].test(text));
      for (const id of ["compression", "stages", "stagepath"]) {
        const ink = await inkOf(`#chart-${id}`, blueRgb);
        check(`chart ${id}: ${ink} pixels of its curve`, ink > 100);
      }
    }
    // The mobilised friction angle and, drained, the stress–dilatancy points are drawn.
    const phi = await inkOf("#chart-phimob", blueRgb);
    check(`mobilised friction chart: ${phi} pixels of its curve`, phi > 100);
    if (drained) {
      const d = await inkOf("#chart-dilatancy", blueRgb);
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
    v.setWalls(false); // the chains alone: the walls' faces would tint them
    v.setChainThreshold(1);
  });
  const chainInk = await redIn();
  await page.evaluate(() => window.grainlab.views.view3d.setChainThreshold(1e9));
  const noChainInk = await redIn();
  check(`force chains drawn: ${(100 * chainInk).toFixed(2)} % of the 3D view red, ` +
        `${(100 * noChainInk).toFixed(2)} % with none shown`, chainInk > 0.005 && noChainInk === 0);
  // The rigid walls are drawn: with the particles, the chains and a sleeve hidden, the 3D view
  // holds their faces and edges, and with the walls hidden too, next to nothing (the sleeve's
  // check below allows the same residue of the empty view's antialiasing).
  check(`3D view: ${state.walls} wall triangles`, state.walls > 0);
  await page.evaluate(() => {
    const v = window.grainlab.views.view3d;
    v.setSleeve(false);
    v.setWalls(true);
  });
  const withWalls = await drawnIn("#view3d canvas");
  await page.evaluate(() => window.grainlab.views.view3d.setWalls(false));
  const noWalls = await drawnIn("#view3d canvas");
  check(`3D walls: ${(100 * withWalls).toFixed(2)} % of the view drawn, ` +
        `${(100 * noWalls).toFixed(2)} % once hidden`, withWalls > 0.01 && noWalls < 0.005);
  await page.evaluate(() => // back to what the page's controls say
    document.getElementById("chain-threshold").dispatchEvent(new Event("input")));
  check(`slice: ${state.cut} particles cut`, state.cut > 0 && state.cut < particles);
  // The slice's arrows stay inside it: no coloured pixel on the canvas's outermost ring (inside
  // its 1-pixel grey border), where an arrow leaving the canvas would be cut.
  {
    const p = PNG.sync.read(await page.locator("#slice").screenshot());
    let edge = 0;
    for (let y = 1; y < p.height - 1; ++y)
      for (let x = 1; x < p.width - 1; ++x) {
        if (y !== 1 && y !== p.height - 2 && x !== 1 && x !== p.width - 2) continue;
        const i = 4 * (y * p.width + x);
        const c = [p.data[i], p.data[i + 1], p.data[i + 2]];
        if (Math.max(...c) - Math.min(...c) > 40) ++edge;
      }
    check(`slice: ${edge} coloured pixels on its edge`, edge === 0);
  }
  // The snapshot slider steps through every snapshot: the first, the reference of the
  // displacements, shows none; the last, where it starts, some.
  const slider = async (k) => page.evaluate((v) => {
    const t = document.getElementById("snapshot-pick");
    if (v !== null) t.value = String(v), t.dispatchEvent(new Event("input"));
    return { max: Number(t.max), legend: document.querySelector("#snapshot .legend").textContent,
             label: document.getElementById("snapshot-label").textContent };
  }, k);
  const atLast = await slider(null);
  check(`snapshot slider: ${atLast.max + 1} positions, want ${snapshotCount}`,
        atLast.max + 1 === snapshotCount);
  const atFirst = await slider(0);
  // The legend's scale ends at the largest displacement: "… 1.23 mm".
  const largest = (legend) => Number(/([0-9.]+) mm$/.exec(legend)?.[1]);
  check(`first snapshot: legend "${atFirst.legend}", label "${atFirst.label}"`,
        largest(atFirst.legend) === 0 && atFirst.label.includes(`(1 of ${snapshotCount})`));
  await slider(atLast.max);
  check(`last snapshot: legend "${atLast.legend}"`, largest(atLast.legend) > 0);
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
  // A membrane: the bulging chart has a profile per picked strain, one point per ring (a
  // sleeve's node rings, a particle membrane's bands of height), and draws them; with a sleeve
  // the 3D view draws it (its pixels go when it is hidden, particles and chains hidden too).
  const walls = readFileSync(`${tests[0]}/snapshots/walls_0000.vtu`, "latin1");
  const rings = readFileSync(`${tests[0]}/history.csv`, "utf8").split("\n")[0].split(",")
    .filter((c) => /^ring\d+_height/.test(c)).length;
  if (rings > 0) {
    check(`bulging chart: ${state.charts.bulging} points, want ${rings} per profile`,
          state.charts.bulging?.length >= 2 && state.charts.bulging.every((n) => n === rings));
    const blue = await inkOf("#chart-bulging", blueRgb);
    check(`bulging chart: ${blue} pixels of its first profile`, blue > 100);
  }
  const scenario = readFileSync(`${folder}/scenario.toml`, "utf8");
  if (/^boundary = "membrane"/m.test(scenario)) {
    check(`3D view: ${state.sleeve} sleeve triangles`, state.sleeve > 0 && walls.includes('Name="membrane"'));
    await page.evaluate(() => {
      const v = window.grainlab.views.view3d;
      v.setColouring("hidden");
      v.setChainThreshold(1e9);
      v.setWalls(false);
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
