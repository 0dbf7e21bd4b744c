// The mid-section slice: the particles cut by the vertical plane through the specimen's axis
// (x–z), drawn as their circles of intersection, with the in-plane displacement since the start
// of shearing as arrows (as the studies' figures show it).

import { cssColour, displacementMagnitudes, sequentialColour } from "./data.js";

/// `when` says where in the test the snapshot is ("axial strain 3.00 %").
export function sliceView(canvas, s, when) {
  const ctx = canvas.getContext("2d");
  const n = s.count, p = s.position, r = s.radius, d = s.displacement;
  let x0 = Infinity, x1 = -Infinity, z0 = Infinity, z1 = -Infinity, ymid = 0;
  for (let i = 0; i < n; ++i) {
    x0 = Math.min(x0, p[3 * i] - r[i]), x1 = Math.max(x1, p[3 * i] + r[i]);
    z0 = Math.min(z0, p[3 * i + 2] - r[i]), z1 = Math.max(z1, p[3 * i + 2] + r[i]);
    ymid += p[3 * i + 1] / n;
  }
  const margin = 20, w = canvas.width, h = canvas.height;
  const scale = Math.min((w - 2 * margin) / (x1 - x0), (h - 2 * margin) / (z1 - z0));
  const X = (x) => margin + (x - x0) * scale + 0.5 * (w - 2 * margin - (x1 - x0) * scale);
  const Z = (z) => h - margin - (z - z0) * scale;
  const { max, fraction } = displacementMagnitudes(s);
  const cut = [];
  for (let i = 0; i < n; ++i) {
    const dy = p[3 * i + 1] - ymid;
    if (Math.abs(dy) < r[i]) cut.push([i, Math.sqrt(r[i] * r[i] - dy * dy)]);
  }
  // The largest arrow is 10 % of the width, or shorter where an arrow would leave the canvas
  // (the shear box's lower half moves its particles out across the edge): one scale for all.
  // The tips stay `pad` pixels in: room for a head's wings (half its 5 pixels) and the line.
  const pad = 6;
  let arrow = max > 0 ? (0.1 * (x1 - x0)) / max : 0;
  for (const [i] of cut) {
    const ax = X(p[3 * i]), az = Z(p[3 * i + 2]);
    const ux = d[3 * i] * scale, uz = -d[3 * i + 2] * scale; // pixels per unit of `arrow`
    if (ux > 0) arrow = Math.min(arrow, (w - pad - ax) / ux);
    if (ux < 0) arrow = Math.min(arrow, (pad - ax) / ux);
    if (uz > 0) arrow = Math.min(arrow, (h - pad - az) / uz);
    if (uz < 0) arrow = Math.min(arrow, (pad - az) / uz);
  }

  ctx.fillStyle = "#fff";
  ctx.fillRect(0, 0, w, h);
  ctx.fillStyle = "#d9d9d9";
  ctx.strokeStyle = "#999";
  ctx.lineWidth = 0.5;
  for (const [i, rc] of cut) {
    ctx.beginPath();
    ctx.arc(X(p[3 * i]), Z(p[3 * i + 2]), rc * scale, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  }
  ctx.lineWidth = 1.5;
  for (const [i] of cut) {
    const ax = X(p[3 * i]), az = Z(p[3 * i + 2]);
    const bx = ax + d[3 * i] * arrow * scale, bz = az - d[3 * i + 2] * arrow * scale;
    const len = Math.hypot(bx - ax, bz - az);
    if (len < 1) continue;
    ctx.strokeStyle = cssColour(sequentialColour(fraction(i)));
    const ux = (bx - ax) / len, uz = (bz - az) / len, head = Math.min(5, 0.4 * len);
    ctx.beginPath();
    ctx.moveTo(ax, az);
    ctx.lineTo(bx, bz);
    ctx.lineTo(bx - head * (ux + 0.5 * uz), bz - head * (uz - 0.5 * ux));
    ctx.moveTo(bx, bz);
    ctx.lineTo(bx - head * (ux - 0.5 * uz), bz - head * (uz + 0.5 * ux));
    ctx.stroke();
  }
  ctx.fillStyle = "#222";
  ctx.font = "12px sans-serif";
  ctx.fillText(`${cut.length} particles cut; largest displacement ${(1e3 * max).toFixed(2)} mm ` +
               `(${when})`, margin, 14);
  return { cut: cut.length, maxDisplacement: max };
}
