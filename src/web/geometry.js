// Vectors, the scene's camera as the contract defines it, and the ray tree's segments.

export const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const mul = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
export const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
export const len = (a) => Math.hypot(a[0], a[1], a[2]);
export const unit = (a) => { const l = len(a) || 1; return [a[0] / l, a[1] / l, a[2] / l]; };

/// The scene camera (contract: "camera"): world point -> film position in pixels, the way
/// the renderer shoots rays, so that hit points land on the pixels that see them.
export function sceneCamera(cam) {
  const eye = cam.eye, f = unit(sub(cam.look_at, cam.eye));
  const r = unit(cross(f, cam.up)), u = cross(r, f);
  const t = Math.tan((cam.fov_y * Math.PI) / 360), a = cam.width / cam.height;
  return {
    width: cam.width, height: cam.height, eye,
    // Camera space: x right, y up, z forward.
    toView: (p) => { const d = sub(p, eye); return [dot(d, r), dot(d, u), dot(d, f)]; },
    project: ([x, y, z]) => [
      ((x / (z * a * t)) + 1) * 0.5 * cam.width,
      (1 - y / (z * t)) * 0.5 * cam.height,
    ],
  };
}

/// The part of segment a–b (camera space) in front of the near plane z = near, or null.
export function clipNear(a, b, near) {
  if (a[2] < near && b[2] < near) return null;
  const cut = (p, q) => { const s = (near - p[2]) / (q[2] - p[2]); return add(p, mul(sub(q, p), s)); };
  if (a[2] < near) return [cut(a, b), b];
  if (b[2] < near) return [a, cut(b, a)];
  return [a, b];
}

/// The colour a segment is drawn in, over the image and in 3D alike (the legend's): by
/// kind; a spectral ray by its wavelength; a probe's rays dimmed; a branch that was never
/// traced (cut by min_weight or max_depth) grey.
export const COLORS = {
  primary: "#ffffff", reflection: "#56d4ff", refraction: "#ffa657", shadow: "#f2cc60",
  occluded: "#ff5d5d", cut: "#8b93a5", probe: "#c387ff",
};
export const segmentColour = (seg) => {
  if (seg.cut) return COLORS.cut;
  if (seg.kind === "shadow") return seg.occluded ? COLORS.occluded : COLORS.shadow;
  if (seg.probe) return COLORS.probe;
  if (seg.wavelength !== undefined) return wavelengthColour(seg.wavelength);
  return COLORS[seg.kind];
};

/// A display colour for light of wavelength `nm` (380–780): the hue of the spectrum,
/// piecewise linear between violet, blue, cyan, green, yellow, red, fading at both ends.
export function wavelengthColour(nm) {
  const stops = [[380, [0.45, 0, 0.7]], [440, [0.2, 0.2, 1]], [490, [0, 0.85, 1]], [510, [0, 1, 0.2]],
    [580, [1, 1, 0]], [645, [1, 0.1, 0]], [780, [0.6, 0, 0]]];
  let c = stops[stops.length - 1][1];
  if (nm <= stops[0][0]) c = stops[0][1];
  for (let i = 0; i + 1 < stops.length; i++) {
    const [a, ca] = stops[i], [b, cb] = stops[i + 1];
    if (nm >= a && nm <= b) { const s = (nm - a) / (b - a); c = ca.map((v, j) => v + (cb[j] - v) * s); break; }
  }
  const hex = (v) => Math.round(255 * Math.min(1, Math.max(0, v))).toString(16).padStart(2, "0");
  return `#${hex(c[0])}${hex(c[1])}${hex(c[2])}`;
}

/// The part of the 2D segment a–b inside the rectangle [x0, x1] × [y0, y1], or null
/// (Liang–Barsky), so that a far-off end never reaches the canvas as a huge coordinate.
export function clipRect(a, b, x0, y0, x1, y1) {
  let t0 = 0, t1 = 1;
  const dx = b[0] - a[0], dy = b[1] - a[1];
  for (const [p, q] of [[-dx, a[0] - x0], [dx, x1 - a[0]], [-dy, a[1] - y0], [dy, y1 - a[1]]]) {
    if (p === 0) { if (q < 0) return null; continue; }
    const r = q / p;
    if (p < 0) { if (r > t1) return null; if (r > t0) t0 = r; } else { if (r < t0) return null; if (r < t1) t1 = r; }
  }
  return [[a[0] + t0 * dx, a[1] + t0 * dy], [a[0] + t1 * dx, a[1] + t1 * dy]];
}

/// How far to draw a ray that hit nothing: well past everything in the scene.
export function sceneReach(scene) {
  const pts = [scene.camera.eye, scene.camera.look_at];
  for (const o of scene.objects || []) {
    if (o.center) pts.push(o.center);
    if (o.min) pts.push(o.min, o.max);
    if (o.bounds) pts.push(o.bounds.min, o.bounds.max);
    if (o.vertices) pts.push(...o.vertices.slice(0, 64));
    if (o.base) pts.push(o.base, o.apex);
  }
  let r = 1;
  for (const p of pts) for (const q of pts) r = Math.max(r, len(sub(p, q)));
  return 4 * r;
}

/// A branch that was never traced: cut by min_weight or max_depth (its colour is the
/// background's), or a refraction lost to total internal reflection.
export const notTraced = (node) =>
  node.terminated === "min_weight" || node.terminated === "max_depth" || node.terminated === "total_internal_reflection";

/// The segments of a pixel's ray tree: each node's ray from its origin to its hit (or
/// `reach` along it), and its shadow feelers from the hit towards each light. A branch cut
/// by min_weight or max_depth is a short stub marked `cut` (it was not traced); one lost to
/// total internal reflection has none. Adaptive sampling's probes (paths "p0", "p1", ...)
/// are marked `probe`; spectral rays carry their `wavelength`.
export function treeSegments(tree, reach) {
  const out = [];
  const visit = (node, path, probe) => {
    const extra = { probe, ...(node.wavelength !== undefined && node.wavelength !== null ? { wavelength: node.wavelength } : {}) };
    if (node.terminated === "total_internal_reflection") return;
    if (notTraced(node)) {
      out.push({ path, kind: node.kind, cut: true, from: node.origin, to: add(node.origin, mul(node.direction, reach * 0.04)), node, ...extra });
      return;
    }
    const to = node.hit ? node.hit.point : add(node.origin, mul(node.direction, reach));
    out.push({ path, kind: node.kind, from: node.origin, to, node, ...extra });
    for (const [i, s] of (node.shadow_rays || []).entries()) {
      const d = Math.min(s.distance ?? reach, reach);
      out.push({
        path, kind: "shadow", shadow: i, light: s.light, probe, occluded: s.occluded_by !== null && s.occluded_by !== undefined,
        from: node.hit.point, to: add(node.hit.point, mul(s.direction, d)), node,
      });
    }
    (node.children || []).forEach((c, i) => visit(c, `${path}.${i}`, probe));
  };
  tree.samples.forEach((s, i) => visit(s.ray, `${i}`, false));
  (tree.probes || []).forEach((s, i) => visit(s.ray, `p${i}`, true));
  return out;
}

/// A convex polyhedron's corners and edges from its planes (p·n + offset <= 0): every
/// triple of planes meeting inside all the others; an edge joins two corners that share two
/// planes. Small polyhedra only (n³ triples).
export function polyhedronEdges(planes) {
  const n = planes.length;
  if (n > 40) return [];
  const pts = [];
  const eps = 1e-9;
  for (let i = 0; i < n; i++) for (let j = i + 1; j < n; j++) for (let k = j + 1; k < n; k++) {
    const [a, b, c] = [planes[i], planes[j], planes[k]];
    const det = dot(a.normal, cross(b.normal, c.normal));
    if (Math.abs(det) < 1e-12) continue;
    // p = (-(da)(nb × nc) - db(nc × na) - dc(na × nb)) / det
    const p = mul(add(add(mul(cross(b.normal, c.normal), -a.offset), mul(cross(c.normal, a.normal), -b.offset)),
      mul(cross(a.normal, b.normal), -c.offset)), 1 / det);
    const scale = Math.max(1, len(p));
    if (planes.every((q) => dot(p, q.normal) + q.offset <= eps * scale * Math.max(1, len(q.normal)))) {
      pts.push({ p, on: [i, j, k] });
    }
  }
  const edges = [];
  for (let i = 0; i < pts.length; i++) for (let j = i + 1; j < pts.length; j++) {
    const shared = pts[i].on.filter((x) => pts[j].on.includes(x)).length;
    if (shared >= 2 && len(sub(pts[i].p, pts[j].p)) > 1e-9) edges.push([pts[i].p, pts[j].p]);
  }
  return edges;
}

export function boxEdges(min, max) {
  const c = (i) => [i & 1 ? max[0] : min[0], i & 2 ? max[1] : min[1], i & 4 ? max[2] : min[2]];
  const edges = [];
  for (let i = 0; i < 8; i++) for (const bit of [1, 2, 4]) if (!(i & bit)) edges.push([c(i), c(i | bit)]);
  return edges;
}

/// Where the value at a JSON path (as the server's errors name it: `objects[2].radius`)
/// lies in the text: [start, end) offsets, or null. A small reader of its own, since
/// JSON.parse keeps no positions.
export function locatePath(text, path) {
  const want = [];
  for (const m of path.matchAll(/([^.[\]]+)|\[(\d+)\]/g)) want.push(m[2] !== undefined ? Number(m[2]) : m[1]);
  let i = 0;
  const ws = () => { while (i < text.length && " \t\r\n".includes(text[i])) i++; };
  const str = () => { const s = i++; while (i < text.length && text[i] !== '"') { if (text[i] === "\\") i++; i++; } i++; return JSON.parse(text.slice(s, i)); };
  const skip = () => {
    ws();
    const c = text[i];
    if (c === "{" || c === "[") {
      const close = c === "{" ? "}" : "]"; i++;
      for (;;) { ws(); if (text[i] === close) { i++; return; }
        if (c === "{") { str(); ws(); i++; } skip(); ws(); if (text[i] === ",") i++; else if (text[i] === close) { i++; return; } else return; }
    } else if (c === '"') str();
    else while (i < text.length && !",]} \t\r\n".includes(text[i])) i++;
  };
  const find = (depth) => {
    ws();
    if (depth === want.length) { const s = i; skip(); return [s, i]; }
    const key = want[depth];
    if (text[i] === "{") { i++;
      for (;;) { ws(); if (text[i] !== '"') return null; const k = str(); ws(); i++;
        if (k === key) return find(depth + 1);
        skip(); ws(); if (text[i] === ",") i++; else return null; }
    }
    if (text[i] === "[") { i++;
      for (let n = 0; ; n++) { ws(); if (text[i] === "]") return null;
        if (n === key) return find(depth + 1);
        skip(); ws(); if (text[i] === ",") i++; else return null; }
    }
    return null;
  };
  try { return find(0); } catch { return null; }
}

/// The map of a scene `transform` (a step or a list of steps, first applied first) as a
/// function of a point: scale, then rotate about an axis through the origin, then translate;
/// or a 4×4 row-major matrix. Undefined: the identity.
export function placement(t) {
  if (!t) return (p) => p;
  const steps = Array.isArray(t) ? t : [t];
  const maps = steps.map((s) => {
    if (s.matrix) {
      const m = s.matrix;
      return (p) => [0, 1, 2].map((r) => m[r][0] * p[0] + m[r][1] * p[1] + m[r][2] * p[2] + m[r][3]);
    }
    const k = s.scale === undefined ? [1, 1, 1] : Array.isArray(s.scale) ? s.scale : [s.scale, s.scale, s.scale];
    const axis = s.rotate ? unit(s.rotate.axis) : [0, 0, 1];
    const ang = s.rotate ? (s.rotate.degrees * Math.PI) / 180 : 0;
    const tr = s.translate || [0, 0, 0];
    return (p) => {
      const q = [p[0] * k[0], p[1] * k[1], p[2] * k[2]];
      // Rodrigues: q cos + (a × q) sin + a (a·q)(1 − cos).
      const c = Math.cos(ang), sn = Math.sin(ang);
      const r = add(add(mul(q, c), mul(cross(axis, q), sn)), mul(axis, dot(axis, q) * (1 - c)));
      return add(r, tr);
    };
  });
  return (p) => maps.reduce((q, f) => f(q), p);
}

/// The edges of an open cone: its two rims and four lines between them.
export function coneEdges(base, r0, apex, r1) {
  const axis = sub(apex, base), a = unit(axis);
  const u = unit(Math.abs(a[1]) < 0.9 ? cross(a, [0, 1, 0]) : cross(a, [1, 0, 0])), v = cross(a, u);
  const n = 24, edges = [];
  const rim = (c, r, i) => add(c, add(mul(u, Math.cos((2 * Math.PI * i) / n) * r), mul(v, Math.sin((2 * Math.PI * i) / n) * r)));
  for (let i = 0; i < n; i++) {
    edges.push([rim(base, r0, i), rim(base, r0, i + 1)], [rim(apex, r1, i), rim(apex, r1, i + 1)]);
    if (i % 6 === 0) edges.push([rim(base, r0, i), rim(apex, r1, i)]);
  }
  return edges;
}
