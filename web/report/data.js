// The snapshot arrays embedded in the page (base64 of little-endian Float32 / Uint32 values),
// and the colour scale of the views.

function bytes(b64) {
  const s = atob(b64);
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; ++i) out[i] = s.charCodeAt(i);
  return out.buffer;
}

/// A snapshot as typed arrays: position (x, y, z per particle), radius, displacement (x, y, z),
/// the force chains: their end particles a, b and their normal force (compression > 0),
/// strongest first; and the surfaces of a sleeve and of the rigid walls (platens, cylinder, box;
/// null without).
export function decode(s) {
  return {
    label: s.label,
    count: s.count,
    position: new Float32Array(bytes(s.position)),
    radius: new Float32Array(bytes(s.radius)),
    displacement: new Float32Array(bytes(s.displacement)),
    chains: {
      count: s.chains.count,
      mean: s.chains.mean,
      a: new Uint32Array(bytes(s.chains.a)),
      b: new Uint32Array(bytes(s.chains.b)),
      force: new Float32Array(bytes(s.chains.force)),
    },
    sleeve: surface(s.sleeve),
    walls: surface(s.walls),
  };
}

/// A surface of triangles (null stays null): its points, three point indices per triangle and
/// each point's displacement.
function surface(f) {
  return f && {
    triangles: f.triangles,
    position: new Float32Array(bytes(f.position)),
    index: new Uint32Array(bytes(f.index)),
    displacement: new Float32Array(bytes(f.displacement)),
  };
}

// Viridis at five stops (van der Walt & Smith, matplotlib), interpolated linearly.
const stops = [[0.267, 0.005, 0.329], [0.229, 0.322, 0.546], [0.128, 0.567, 0.551],
               [0.369, 0.789, 0.383], [0.993, 0.906, 0.144]];

/// The colour [r, g, b] in 0–1 of t in [0, 1].
export function sequentialColour(t) {
  const u = Math.min(Math.max(t, 0), 1) * (stops.length - 1);
  const k = Math.min(Math.floor(u), stops.length - 2), f = u - k;
  return stops[k].map((c, i) => c + f * (stops[k + 1][i] - c));
}

export function cssColour([r, g, b]) {
  return `rgb(${Math.round(255 * r)}, ${Math.round(255 * g)}, ${Math.round(255 * b)})`;
}

/// The largest displacement (0 when nothing moved: the first snapshot, the reference) and each
/// particle's over it (0 then).
export function displacementMagnitudes(s) {
  const m = new Float32Array(s.count);
  let max = 0;
  for (let i = 0; i < s.count; ++i) {
    const x = s.displacement[3 * i], y = s.displacement[3 * i + 1], z = s.displacement[3 * i + 2];
    m[i] = Math.hypot(x, y, z);
    max = Math.max(max, m[i]);
  }
  return { max, fraction: (i) => (max > 0 ? m[i] / max : 0) };
}
