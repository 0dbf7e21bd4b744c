// Loads the page of `grainlab report A B … --out PAGE` in headless Chromium and checks it: no
// console error; the header names every run; the summary table has a column per test of every
// run; the q chart holds one curve per test with its shearing rows, in the order of the runs,
// and the last test's curve is drawn in its colour; the grading chart holds each run's
// generated curve and the first run's target; Mohr circles without an envelope fitted across
// the runs.
//
//   node comparison_page.mjs PAGE RUN_FOLDER…      (exit status 0: every check held)

import { existsSync, readdirSync, readFileSync } from "node:fs";
import { inkOf, launch, openPage } from "./page.mjs";

const [file, ...runs] = process.argv.slice(2);
const failures = [];
const check = (what, ok) => { if (!ok) failures.push(what); };

// Each run's tests (one, or a sub-folder per confining pressure, by their numbers) and their
// shearing rows, from their own history.csv.
const testsOf = (run) => (existsSync(`${run}/history.csv`) ? [run]
  : readdirSync(run).map((d) => `${run}/${d}`).filter((d) => existsSync(`${d}/history.csv`))
      .sort((a, b) => parseFloat(a.split("/").pop()) - parseFloat(b.split("/").pop())));
const tests = runs.flatMap(testsOf);
const shearRows = tests.map((t) => readFileSync(`${t}/history.csv`, "utf8").trim().split("\n")
  .filter((l) => l.startsWith("shear,")).length);
const palette = [[0x1f, 0x77, 0xb4], [0xd6, 0x27, 0x28], [0x2c, 0xa0, 0x2c], [0x94, 0x67, 0xbd]];

const browser = await launch();
try {
  const { page, errors } = await openPage(browser, file);
  const state = await page.evaluate(() => {
    const charts = {};
    for (const [id, c] of Object.entries(window.grainlab.charts))
      charts[id] = c.data.datasets.map((d) => ({ label: d.label, points: d.data.length }));
    return { charts, header: document.querySelector("h1").textContent,
             columns: document.querySelectorAll("#summary tr:first-child th").length };
  });
  check(`console errors: ${errors.join(" | ")}`, errors.length === 0);
  check(`header "${state.header}" names every run`,
        / compared: /.test(state.header) && runs.every((r) => state.header.includes(r)));
  check(`summary: ${state.columns} columns, want ${tests.length + 1}`,
        state.columns === tests.length + 1);
  const q = state.charts.q ?? [];
  check(`chart q: ${q.map((d) => d.points)} points, want ${shearRows}`,
        String(q.map((d) => d.points)) === String(shearRows));
  check(`chart q: curves ${q.map((d) => d.label)} named after their runs in order`,
        q.length === tests.length &&
        q.every((d, k) => d.label.startsWith(runs.find((r) => tests[k].startsWith(r)))));
  // The last test's curve is drawn in its colour (hidden, none of it: the pixels are its own).
  const last = palette[(tests.length - 1) % palette.length];
  const drawn = await inkOf(page, "#chart-q", last);
  await page.evaluate((k) => {
    const c = window.grainlab.charts.q;
    c.setDatasetVisibility(k, false);
    c.update("none");
  }, tests.length - 1);
  const hidden = await inkOf(page, "#chart-q", last);
  check(`chart q: ${drawn} pixels of the last test's curve, ${hidden} with it hidden`,
        drawn > 30 && hidden < drawn / 10);
  const withGrading = runs.filter((r) => existsSync(`${r}/grading.csv`));
  const grading = state.charts.grading ?? [];
  if (withGrading.length > 0)
    check(`chart grading: ${grading.map((d) => d.label)}, want the target and ` +
          `${withGrading.length} generated`,
          grading.length === withGrading.length + 1 &&
          grading.slice(1).every((d, k) => d.label === `${withGrading[k]}: generated`));
  const mohr = state.charts.mohr ?? [];
  check(`Mohr circles: ${mohr.length}, want ${tests.length} and no envelope`,
        mohr.length === tests.length);
} finally {
  await browser.close();
}
if (failures.length) {
  console.error(`comparison page ${file}:\n  ${failures.join("\n  ")}`);
  process.exit(1);
}
console.log(`comparison page ${file}: every check held (${tests.length} tests of ${runs.length} runs)`);
