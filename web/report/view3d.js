// The 3D view: every particle as a sphere impostor (a shaded point sprite of its radius)
// coloured by its displacement since the start of shearing, and the force chains above a
// threshold as instanced cylinders between the centres, as thick as their normal force (red
// compression, blue tension), a sleeve as a see-through surface with its element edges, and the
// rigid walls as faint faces with their edges.
// One draw call per kind keeps it responsive for tens of thousands of particles; it renders on
// demand.

import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { cssColour, displacementMagnitudes, sequentialColour } from "./data.js";

/// A surface of triangles (data.js; null: an empty group) as see-through faces of the material
/// `faces` and, in the colour `lineColour`, the lines `lines(geometry)` gives.
function surface(f, faces, lineColour, lines) {
  const group = new THREE.Group();
  if (!f) return group;
  const g = new THREE.BufferGeometry();
  g.setAttribute("position", new THREE.BufferAttribute(f.position, 3));
  g.setIndex(new THREE.BufferAttribute(f.index, 1));
  g.computeVertexNormals();
  Object.assign(faces, { transparent: true, side: THREE.DoubleSide, depthWrite: false });
  group.add(new THREE.Mesh(g, faces));
  group.add(new THREE.LineSegments(lines(g), new THREE.LineBasicMaterial({ color: lineColour })));
  return group;
}

export function particleView(box, s, legend) {
  const width = box.clientWidth || 640, height = box.clientHeight || 640;
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(width, height);
  box.append(renderer.domElement);

  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  scene.add(new THREE.AmbientLight(0xffffff, 1.2));
  const sun = new THREE.DirectionalLight(0xffffff, 2.0);
  sun.position.set(1, -2, 3);
  scene.add(sun);

  const n = s.count, p = s.position, r = s.radius;
  const lo = new THREE.Vector3(Infinity, Infinity, Infinity);
  const hi = new THREE.Vector3(-Infinity, -Infinity, -Infinity);
  let rmean = 0;
  for (let i = 0; i < n; ++i) {
    lo.min(new THREE.Vector3(p[3 * i], p[3 * i + 1], p[3 * i + 2]));
    hi.max(new THREE.Vector3(p[3 * i], p[3 * i + 1], p[3 * i + 2]));
    rmean += r[i] / n;
  }
  const centre = lo.clone().add(hi).multiplyScalar(0.5);
  const size = hi.clone().sub(lo).length();

  // Particles: one point each, drawn as a shaded sphere impostor of its radius (a few
  // fragments per particle instead of a mesh: fast even with software WebGL).
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute("position", new THREE.BufferAttribute(p, 3));
  geometry.setAttribute("radius", new THREE.BufferAttribute(r, 1));
  const tint = new Float32Array(3 * n);
  geometry.setAttribute("tint", new THREE.BufferAttribute(tint, 3));
  const sphereMaterial = new THREE.ShaderMaterial({
    uniforms: { scale: { value: 1 }, opacity: { value: 1 } },
    vertexShader: `
      attribute float radius;
      attribute vec3 tint;
      uniform float scale;
      varying vec3 vTint;
      void main() {
        vec4 mv = modelViewMatrix * vec4(position, 1.0);
        gl_Position = projectionMatrix * mv;
        gl_PointSize = 2.0 * radius * scale / -mv.z;
        vTint = tint;
      }`,
    fragmentShader: `
      uniform float opacity;
      varying vec3 vTint;
      void main() {
        vec2 c = 2.0 * gl_PointCoord - 1.0;
        float d = dot(c, c);
        if (d > 1.0) discard;
        vec3 normal = vec3(c.x, -c.y, sqrt(1.0 - d));
        float light = 0.35 + 0.65 * max(dot(normal, normalize(vec3(0.4, 0.5, 0.8))), 0.0);
        gl_FragColor = vec4(vTint * light, opacity);
      }`,
    transparent: true,
  });
  const spheres = new THREE.Points(geometry, sphereMaterial);
  const { max, fraction } = displacementMagnitudes(s);
  const colourBy = (mode) => {
    for (let i = 0; i < n; ++i) {
      const c = mode === "disp" ? sequentialColour(fraction(i)) : [0.75, 0.75, 0.75];
      tint[3 * i] = c[0], tint[3 * i + 1] = c[1], tint[3 * i + 2] = c[2];
    }
    geometry.attributes.tint.needsUpdate = true;
  };
  scene.add(spheres);

  // Force chains, strongest first, their thickness in proportion to the force over the mean
  // contact force (capped): scaled by the largest instead, every other chain is a hairline.
  const c = s.chains;
  const chains = new THREE.InstancedMesh(new THREE.CylinderGeometry(1, 1, 1, 6, 1, true),
                                         new THREE.MeshLambertMaterial(), Math.max(c.count, 1));
  // three.js bounds an instanced mesh once, at its first render, when no chain is shown yet:
  // culled by that empty bound, the chains would never be drawn.
  chains.frustumCulled = false;
  const m = new THREE.Matrix4(), q = new THREE.Quaternion(), one = new THREE.Vector3();
  const colour = new THREE.Color();
  const up = new THREE.Vector3(0, 1, 0), a = new THREE.Vector3(), b = new THREE.Vector3();
  for (let k = 0; k < c.count; ++k) {
    a.set(p[3 * c.a[k]], p[3 * c.a[k] + 1], p[3 * c.a[k] + 2]);
    b.set(p[3 * c.b[k]], p[3 * c.b[k] + 1], p[3 * c.b[k] + 2]);
    const dir = b.clone().sub(a);
    const len = dir.length();
    const thick = rmean * Math.min(0.6, Math.max(0.05, 0.12 * Math.abs(c.force[k]) / c.mean));
    q.setFromUnitVectors(up, dir.normalize());
    m.compose(a.add(b).multiplyScalar(0.5), q, one.set(thick, len, thick));
    chains.setMatrixAt(k, m);
    chains.setColorAt(k, colour.set(c.force[k] >= 0 ? 0xd62728 : 0x1f5fd6));
  }
  chains.count = 0;
  scene.add(chains);

  // A sleeve: its surface see-through, light blue, with its element edges; the rigid walls
  // (platens, the cylinder, the box's sides): faint grey faces and their edges.
  const sleeve = surface(s.sleeve, new THREE.MeshLambertMaterial({ color: 0x6fa8dc, opacity: 0.35 }),
                         0x2b5d8a, (g) => new THREE.WireframeGeometry(g));
  const walls = surface(s.walls, new THREE.MeshBasicMaterial({ color: 0x999999, opacity: 0.12 }),
                        0x555555, (g) => new THREE.EdgesGeometry(g));
  scene.add(sleeve, walls);

  const camera = new THREE.PerspectiveCamera(35, width / height, size / 100, size * 20);
  camera.up.set(0, 0, 1);
  camera.position.copy(centre).add(new THREE.Vector3(0.2, -1.6, 0.5).multiplyScalar(size));
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(centre);
  const render = () => {
    // Pixels per unit of length at unit distance, for the impostors' size.
    const pixels = renderer.getDrawingBufferSize(new THREE.Vector2()).y;
    sphereMaterial.uniforms.scale.value = pixels / (2 * Math.tan((camera.fov * Math.PI) / 360));
    renderer.render(scene, camera);
  };
  controls.addEventListener("change", render);
  controls.update();

  legend.replaceChildren();
  const bar = document.createElement("span");
  bar.className = "bar";
  bar.style.background = `linear-gradient(to right, ${[0, 0.25, 0.5, 0.75, 1]
    .map((t) => cssColour(sequentialColour(t))).join(", ")})`;
  legend.append("displacement 0 mm", bar, `${(1e3 * max).toFixed(2)} mm`);

  let shownChains = 0;
  return {
    particles: n,
    chainCount: c.count,
    sleeveTriangles: s.sleeve ? s.sleeve.triangles : 0,
    wallTriangles: s.walls ? s.walls.triangles : 0,
    setSleeve(shown) {
      sleeve.visible = shown;
      render();
    },
    setWalls(shown) {
      walls.visible = shown;
      render();
    },
    shownChains: () => shownChains,
    /// Shows the chains whose normal force is at least `t` times the mean.
    setChainThreshold(t) {
      let lo = 0, hi = c.count; // the chains are sorted by |force|, descending
      while (lo < hi) {
        const mid = (lo + hi) >> 1;
        if (Math.abs(c.force[mid]) >= t * c.mean) lo = mid + 1;
        else hi = mid;
      }
      shownChains = chains.count = lo;
      chains.instanceMatrix.needsUpdate = true;
      if (chains.instanceColor) chains.instanceColor.needsUpdate = true;
      render();
    },
    /// "disp": coloured by displacement; "none": grey; "translucent": grey, see-through;
    /// "hidden": chains only.
    setColouring(mode) {
      colourBy(mode === "disp" ? "disp" : "none");
      spheres.visible = mode !== "hidden";
      sphereMaterial.uniforms.opacity.value = mode === "translucent" ? 0.2 : 1;
      sphereMaterial.depthWrite = mode !== "translucent";
      render();
    },
    render,
    /// Milliseconds per frame over n frames, each waited for (a pixel read back).
    frameTime(n) {
      const gl = renderer.getContext(), pixel = new Uint8Array(4);
      const t0 = performance.now();
      for (let k = 0; k < n; ++k) {
        const offset = camera.position.clone().sub(controls.target);
        camera.position.copy(controls.target).add(offset.applyAxisAngle(camera.up, 0.05));
        camera.lookAt(controls.target);
        render();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      }
      return (performance.now() - t0) / n;
    },
    dispose() {
      controls.dispose();
      renderer.dispose();
      renderer.domElement.remove();
    },
  };
}
