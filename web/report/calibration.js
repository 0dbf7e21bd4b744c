// The calibration report (calibration/report.html of grainlab calibrate): reads the data grainlab
// embeds in the page (<script id="grainlab-data">: the summary, the parameters, the targets with
// the best run's samples, every run of the journal) and draws the best values, each target curve
// with the best fit over it, the misfit against the run number, each parameter's trace, the
// parameters pair by pair coloured by misfit, and a sensitivity study's effects. Bundled by
// esbuild like the run report; the page needs no server and no network.

import { Chart, el, makeChart, palette } from "./chart.js";
import { styles } from "./style.js";

const data = JSON.parse(document.getElementById("grainlab-data").textContent);
const api = { charts: {}, ready: false };
window.grainlab = api;
const chart = (...args) => makeChart(api, ...args);

/// A column's values for display: strains in %, stresses in kPa, the rest as written (SI).
function shown(name) {
  if (name.includes("strain")) return { factor: 100, unit: "%" };
  if (/^(q|p|p_eff|sigma\d|shear_stress|normal_stress|excess_pore_pressure)/.test(name))
    return { factor: 1e-3, unit: "kPa" };
  if (name.includes("displacement")) return { factor: 1e3, unit: "mm" };
  return { factor: 1, unit: "" };
}
const titled = (name) => { const u = shown(name).unit; return u ? `${name} [${u}]` : name; };

const roles = ["design", "noise", "search", "probe", "morris"];
const roleColour = (r) => palette[roles.indexOf(r) % palette.length];

/// Each curve target's laboratory points (black) with the best run's curve (blue) over them.
function fitCharts() {
  data.targets.forEach((t, i) => {
    if (!t.curve) return;
    const [xName, ...yNames] = t.columns;
    const sx = shown(xName);
    yNames.forEach((yName, c) => {
      const sy = shown(yName);
      const x = t.x.map((v) => sx.factor * v);
      const lab = { label: "laboratory", x, y: t.lab[c].map((v) => sy.factor * v),
                    colour: "#000", line: false };
      // A sensitivity study has no best run: its curves' laboratory points alone.
      const best = t.best[c] && { label: "best run", colour: palette[0], x,
                                  y: t.best[c].map((v) => (v === null ? NaN : sy.factor * v)) };
      chart(`fit-${i}-${c}`, `${t.name}: ${yName}`, titled(xName), titled(yName),
            best ? [best, lab] : [lab]);
    });
  });
}

/// The runs of one role as a series of (run number, f(run)).
function byRole(f) {
  return roles.map((r) => {
    const runs = data.runs.filter((u) => u.role === r && f(u) !== null);
    return { label: r, x: runs.map((u) => u.run), y: runs.map(f), colour: roleColour(r),
             line: false };
  }).filter((s) => s.x.length > 0);
}

function traceCharts() {
  if (data.runs.some((u) => u.misfit !== null))
    chart("misfit", "Misfit against the run", "run", "misfit √J", byRole((u) => u.misfit),
          { y: { type: "logarithmic" } });
  data.parameters.forEach((p, i) => {
    const unit = p.unit ? ` [${p.unit}]` : "";
    chart(`trace-${i}`, `${p.key} against the run`, "run", `${p.key}${unit}`,
          byRole((u) => u.values[i]), { y: { type: p.log ? "logarithmic" : "linear",
                                            min: p.lo, max: p.hi } });
  });
}

/// A misfit's colour: blue (the best) through red (the worst), on a logarithmic scale.
function misfitColour(m, lo, hi) {
  const f = hi > lo ? Math.min(1, Math.max(0, Math.log(m / lo) / Math.log(hi / lo))) : 0;
  const r = Math.round(0x1f + f * (0xd6 - 0x1f)), g = Math.round(0x77 + f * (0x27 - 0x77)),
        b = Math.round(0xb4 + f * (0x28 - 0xb4));
  return `rgb(${r}, ${g}, ${b})`;
}

/// Every pair of parameters: the runs as points coloured by their misfit.
function pairCharts() {
  const scored = data.runs.filter((u) => u.misfit !== null && u.specimen === 0);
  if (scored.length === 0) return;
  const ms = scored.map((u) => u.misfit);
  const lo = Math.min(...ms), hi = Math.max(...ms);
  const ps = data.parameters;
  for (let i = 0; i < ps.length; ++i)
    for (let j = i + 1; j < ps.length; ++j) {
      const id = `pair-${i}-${j}`;
      chart(id, `${ps[j].key} against ${ps[i].key}, coloured by misfit (blue: best)`,
            `${ps[i].key}${ps[i].unit ? ` [${ps[i].unit}]` : ""}`,
            `${ps[j].key}${ps[j].unit ? ` [${ps[j].unit}]` : ""}`,
            [{ label: "runs", x: scored.map((u) => u.values[i]), y: scored.map((u) => u.values[j]),
               line: false }],
            { x: { type: ps[i].log ? "logarithmic" : "linear", min: ps[i].lo, max: ps[i].hi },
              y: { type: ps[j].log ? "logarithmic" : "linear", min: ps[j].lo, max: ps[j].hi } });
      const set = api.charts[id].data.datasets[0];
      set.backgroundColor = ms.map((m) => misfitColour(m, lo, hi));
      set.borderColor = set.backgroundColor;
      api.charts[id].update();
    }
}

/// A sensitivity study's μ* of every parameter for each target, as bars.
function sensitivityCharts() {
  if (!data.summary.method?.startsWith("Morris")) return;
  data.summary.targets.forEach((t, i) => {
    const canvas = el("canvas", { id: `chart-sens-${i}` });
    document.getElementById("charts").append(el("figure", { class: "chart" }, canvas));
    api.charts[`sens-${i}`] = new Chart(canvas, {
      type: "bar",
      data: {
        labels: t.parameters.map((p) => p.key),
        datasets: [
          { label: "μ*", data: t.parameters.map((p) => p.mu_star), backgroundColor: palette[0] },
          { label: "σ", data: t.parameters.map((p) => p.sigma), backgroundColor: palette[4] },
        ],
      },
      options: { animation: false, responsive: true, maintainAspectRatio: false,
                 plugins: { title: { display: true, text: `${t.target}: elementary effects` } } },
    });
  });
}

function bestTable() {
  const s = data.summary;
  const box = document.getElementById("best");
  if (!s.parameters) {
    box.append(el("p", {}, `${s.runs_used} runs, ${Math.round(s.wall_time_s)} s.`));
    return;
  }
  const rows = s.parameters.map((p) => el("tr", {}, el("td", {}, p.key),
    el("td", {}, `${p.best.toPrecision(4)} ${p.unit}`),
    el("td", {}, p.identifiable ? `${p.uncertainty_low.toPrecision(4)} – ` +
                                  `${p.uncertainty_high.toPrecision(4)} ${p.unit}`
                                : "not identifiable")));
  const results = data.targets.filter((t) => !t.curve).map((t) => el("tr", {},
    el("td", {}, t.name), el("td", {}, t.best_value === null ? "—" : t.best_value.toPrecision(5)),
    el("td", {}, `laboratory ${t.value.toPrecision(5)}`)));
  box.append(el("table", { id: "summary" }, el("tr", {}, el("th", {}, "parameter"),
                                                 el("th", {}, "best"), el("th", {}, "fixed within")),
                ...rows, ...results),
             el("p", {}, `Best run ${s.best_run}: misfit ${s.misfit.toPrecision(3)}` +
                         (s.noise_floor_misfit === null ? "" : `, noise floor ` +
                          `${s.noise_floor_misfit.toPrecision(3)} (${s.noise})`) +
                         `; ${s.runs_used} of ${s.budget} runs, ${Math.round(s.wall_time_s)} s;` +
                         ` ${s.searches > 1 ? `${s.searches} searches side by side` : "the search"} ended: ` +
                         `${s.search_stopped}.`));
}

function page() {
  document.head.append(el("style", {}, styles));
  document.title = `grainlab calibration: ${data.title}`;
  document.body.append(
    el("header", {}, el("h1", {}, `${data.summary.parameters ? "Calibration" : "Sensitivity"}: ` +
                                  data.title),
       el("p", {}, `${data.generated}. Charts: wheel or shift-drag to zoom, drag to pan, ` +
                   "double-click to reset; hover for values.")),
    el("section", { id: "best" }, el("h2", {}, "Result")),
    el("section", {}, el("h2", {}, "Curves"), el("div", { id: "charts" })));
  bestTable();
  fitCharts();
  traceCharts();
  pairCharts();
  sensitivityCharts();
  api.ready = true;
}

page();
