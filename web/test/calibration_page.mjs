// Loads a calibration folder's report.html in headless Chromium and checks what it draws: no
// console error; a calibration's target curves with the best run drawn over them in its colour,
// the misfit of every scored run against the run number, one trace per parameter holding every
// run, and the parameters pair by pair as points; a sensitivity study's bars. Pixels are counted
// inside each chart's plotting area, in the colour the thing claimed is drawn in.
//
//   node calibration_page.mjs CALIBRATION_FOLDER      (exit status 0: every check held)

import { existsSync, readFileSync } from "node:fs";
import { inkOf as inkIn, launch, openReport } from "./page.mjs";

const [folder] = process.argv.slice(2);
const failures = [];
const check = (what, ok) => { if (!ok) failures.push(what); };
const sensitivity = existsSync(`${folder}/sensitivity.json`) &&
  !existsSync(`${folder}/summary.json`);
const summary = JSON.parse(readFileSync(`${folder}/${sensitivity ? "sensitivity" : "summary"}.json`,
                                        "utf8"));
const journal = readFileSync(`${folder}/journal.jsonl`, "utf8").trim().split("\n").slice(1)
  .map((l) => JSON.parse(l));

const browser = await launch();
try {
  const { page, errors } = await openReport(browser, folder);
  check(`console errors: ${errors.join(" | ")}`, errors.length === 0);
  const points = await page.evaluate(() => Object.fromEntries(
    Object.entries(window.grainlab.charts).map(([id, c]) => [id,
      c.data.datasets.map((d) => d.data.filter((p) => p !== null &&
        (typeof p === "number" ? Number.isFinite(p) : Number.isFinite(p.y))).length)])));
  const inkOf = (id, rgb) => inkIn(page, `#chart-${id}`, rgb);
  const blue = [0x1f, 0x77, 0xb4], black = [0, 0, 0];
  const sum = (a) => a.reduce((x, y) => x + y, 0);
  if (sensitivity) {
    for (let i = 0; i < summary.targets.length; ++i) {
      const id = `sens-${i}`;
      check(`${id}: ${points[id]} bars, want ${summary.targets[i].parameters.length} twice`,
            String(points[id]) === String([0, 0].map(() => summary.targets[i].parameters.length)));
      const ink = await inkOf(id, blue);
      check(`${id}: ${ink} pixels of its μ* bars`, ink > 200);
    }
  } else {
    const k = summary.parameters.length;
    const fits = Object.keys(points).filter((id) => id.startsWith("fit-"));
    check("no curve target is drawn", fits.length > 0);
    for (const id of fits) {
      const [best, lab] = await Promise.all([inkOf(id, blue), inkOf(id, black)]);
      check(`${id}: ${best} pixels of the best run's curve`, best > 150);
      check(`${id}: ${lab} pixels of the laboratory points`, lab > 50);
    }
    const scored = journal.filter((e) => e.ok).length;
    check(`misfit: ${sum(points.misfit)} points, want ${scored}`, sum(points.misfit) === scored);
    check("misfit chart blank", (await inkOf("misfit", blue)) > 20);
    for (let i = 0; i < k; ++i)
      check(`trace-${i}: ${sum(points[`trace-${i}`])} points, want ${journal.length}`,
            sum(points[`trace-${i}`]) === journal.length);
    for (let i = 0; i < k; ++i)
      for (let j = i + 1; j < k; ++j) {
        const id = `pair-${i}-${j}`;
        const drawn = await page.evaluate((c) => {
          const ch = window.grainlab.charts[c], a = ch.chartArea;
          return ch.getDatasetMeta(0).data.filter((e) => e.x >= a.left && e.x <= a.right &&
                                                         e.y >= a.top && e.y <= a.bottom).length;
        }, id);
        check(`${id}: ${drawn} points inside the plot, want ${sum(points[id])}`,
              drawn === sum(points[id]) && drawn > 0);
        // The best (bluest) point is drawn in the palette's blue.
        check(`${id}: no point in the best run's blue`, (await inkOf(id, blue)) > 5);
      }
    const rows = await page.evaluate(() => document.querySelectorAll("#summary tr").length);
    check(`summary table: ${rows} rows`, rows >= 1 + k);
  }
} finally {
  await browser.close();
}
if (failures.length) {
  console.error(`calibration page ${folder}: ${failures.length} check(s) failed:\n  ` +
                failures.join("\n  "));
  process.exit(1);
}
console.log(`calibration page ${folder}: every check held`);
