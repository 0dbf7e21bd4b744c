// What both report pages (a run's, a calibration's) draw with: chart.js with its controllers
// and the zoom plugin registered once, an element builder, the palette, and the one kind of
// chart they share.

import {
  BarController,
  BarElement,
  CategoryScale,
  Chart,
  Legend,
  LinearScale,
  LogarithmicScale,
  LineElement,
  PointElement,
  ScatterController,
  Title,
  Tooltip,
} from "chart.js";
import zoomPlugin from "chartjs-plugin-zoom";

export { Chart };

Chart.register(ScatterController, BarController, BarElement, CategoryScale, LineElement,
               PointElement, LinearScale, LogarithmicScale, Title, Tooltip, Legend, zoomPlugin);

export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  for (const c of children) e.append(c);
  return e;
}

export const palette = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
                        "#17becf"];

/// One chart in #charts, kept in api.charts[id]: series = [{label, x: [], y: [], colour, dash,
/// line (false: points only)}], axes titled; options.x and options.y extend the axes.
export function makeChart(api, id, title, xTitle, yTitle, series, options = {}) {
  const canvas = el("canvas", { id: `chart-${id}` });
  const box = el("figure", { class: "chart" }, canvas);
  document.getElementById("charts").append(box);
  api.charts[id] = new Chart(canvas, {
    type: "scatter",
    data: {
      datasets: series.map((s, k) => ({
        label: s.label,
        data: s.x.map((x, i) => ({ x, y: s.y[i] })),
        showLine: s.line !== false,
        borderColor: s.colour ?? palette[k % palette.length],
        backgroundColor: s.colour ?? palette[k % palette.length],
        pointRadius: s.line === false ? 4 : 0,
        pointHitRadius: 6,
        borderWidth: 1.5,
        // Past the palette's seven colours, the same colours come back dashed.
        borderDash: s.dash ?? (k >= palette.length ? [6, 3] : []),
      })),
    },
    options: {
      animation: false,
      responsive: true,
      maintainAspectRatio: false,
      interaction: { mode: "nearest", intersect: false },
      plugins: {
        title: { display: true, text: title },
        // A dashed series' swatch is its dashed outline: a filled box would hide the dashes.
        legend: {
          display: series.length > 1,
          labels: {
            generateLabels: (c) => Chart.defaults.plugins.legend.labels.generateLabels(c)
              .map((l) => (c.data.datasets[l.datasetIndex].borderDash.length
                ? { ...l, fillStyle: "rgba(0, 0, 0, 0)", lineWidth: 2 } : l)),
          },
        },
        tooltip: {
          callbacks: {
            label: (c) => `${c.dataset.label}: ${xTitle} ${c.parsed.x.toPrecision(4)}, ` +
                          `${yTitle} ${c.parsed.y.toPrecision(4)}`,
          },
        },
        zoom: {
          zoom: { wheel: { enabled: true }, drag: { enabled: true, modifierKey: "shift" },
                  mode: "xy" },
          pan: { enabled: true, mode: "xy" },
        },
      },
      scales: {
        x: { type: "linear", title: { display: true, text: xTitle }, ...options.x },
        y: { type: "linear", title: { display: true, text: yTitle }, ...options.y },
      },
    },
  });
  canvas.addEventListener("dblclick", () => api.charts[id].resetZoom());
}

