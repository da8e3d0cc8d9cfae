// A small orbitable 3D view: the scene's objects as wireframes with their labels, its
// lights and camera (the eye), and the pixel's ray tree, drawn with a perspective of its own
// on a 2D canvas. A click on a drawn ray selects its node.

import { add, sub, mul, dot, cross, unit, len, clipNear, clipRect, boxEdges, polyhedronEdges, segmentColour, placement, coneEdges } from "./geometry.js";
import { readObj } from "./formats.js";


function sphereRings(c, r) {
  const rings = [];
  const n = 32;
  for (const axis of [0, 1, 2]) {
    const ring = [];
    for (let i = 0; i <= n; i++) {
      const a = (2 * Math.PI * i) / n, p = [0, 0, 0];
      p[(axis + 1) % 3] = Math.cos(a) * r; p[(axis + 2) % 3] = Math.sin(a) * r;
      ring.push(add(c, p));
    }
    for (let i = 0; i < n; i++) rings.push([ring[i], ring[i + 1]]);
  }
  return rings;
}

function planeGrid(o, centre, size) {
  const nl = len(o.normal) || 1, n = mul(o.normal, 1 / nl);
  // The point of the plane nearest the scene's centre.
  const p0 = sub(centre, mul(n, dot(centre, n) + o.offset / nl));
  const a = unit(Math.abs(n[1]) < 0.9 ? cross(n, [0, 1, 0]) : cross(n, [1, 0, 0])), b = cross(n, a);
  const lines = [], k = 8;
  for (let i = -k; i <= k; i++) {
    const s = (i / k) * size;
    lines.push([add(p0, add(mul(a, s), mul(b, -size))), add(p0, add(mul(a, s), mul(b, size)))]);
    lines.push([add(p0, add(mul(b, s), mul(a, -size))), add(p0, add(mul(b, s), mul(a, size)))]);
  }
  return lines;
}

/// The wireframe edges of every object, grouped per object.
function objectEdges(scene, centre, size) {
  const out = [];
  for (const [i, o] of (scene.objects || []).entries()) {
    let edges = [];
    switch (o.type) {
      case "sphere": edges = sphereRings(o.center, o.radius); break;
      case "plane": edges = planeGrid(o, centre, size); break;
      case "box": edges = boxEdges(o.min, o.max); break;
      case "quadric": edges = boxEdges(o.bounds.min, o.bounds.max); break;
      case "polyhedron": edges = polyhedronEdges(o.planes); break;
      case "cone": edges = coneEdges(o.base, o.base_radius, o.apex, o.apex_radius); break;
      case "polygon": case "triangle":
        edges = o.vertices.map((v, k) => [v, o.vertices[(k + 1) % o.vertices.length]]); break;
      case "mesh": {
        let positions = o.positions || [], tris = o.triangles || [];
        if (o.obj) ({ positions, triangles: tris } = readObj(o.obj));
        // Every edge of a small mesh; a sample of a large one.
        const step = Math.max(1, Math.ceil(tris.length / 4000));
        for (let t = 0; t < tris.length; t += step) {
          const [a, b, c] = tris[t].map((k) => positions[k]);
          if (a && b && c) edges.push([a, b], [b, c], [c, a]);
        }
        break;
      }
      default: break;
    }
    // A placed object's edges, in scene space.
    const place = placement(o.transform);
    edges = edges.map(([p, q]) => [place(p), place(q)]);
    out.push({ index: i, dashed: o.type === "quadric", edges, label: labelOf(o, i) });
  }
  // Instances: the edges of the object they copy, in its space, placed by the instance.
  const byName = new Map();
  for (const [i, o] of (scene.objects || []).entries()) if (o.name !== undefined) byName.set(o.name, i);
  for (const inst of scene.instances || []) {
    const i = byName.get(inst.of);
    if (i === undefined) continue;
    // out[i] holds the object placed by its own transform: the instance's applies after it.
    const place = placement(inst.transform);
    out.push({ index: i, dashed: out[i].dashed, edges: out[i].edges.map(([p, q]) => [place(p), place(q)]), label: `${out[i].label} (instance)` });
  }
  return out;
}

function labelOf(o, i) {
  const what = o.name ? `#${i} ${o.name}` : `#${i} ${o.type}`;
  return o.type === "mesh" && o.file && !o.positions ? `${what} (${o.file}: not drawn, the file is the server's)` : what;
}

/// Where a label goes: the middle of an object's edges.
function centreOf(edges) {
  if (!edges.length) return null;
  let c = [0, 0, 0];
  for (const [p] of edges) c = add(c, p);
  return mul(c, 1 / edges.length);
}

export class View3D {
  constructor(canvas, { onPick } = {}) {
    this.canvas = canvas; this.onPick = onPick || (() => {});
    this.labels = true; this.drawn = [];
    this.ctx = canvas.getContext("2d");
    this.scene = null; this.segments = []; this.selected = null; this.hovered = null;
    this.yaw = 0; this.pitch = 0.3; this.distance = 10; this.target = [0, 0, 0];
    let drag = null;
    canvas.addEventListener("pointerdown", (e) => { drag = [e.clientX, e.clientY, 0]; canvas.setPointerCapture(e.pointerId); });
    canvas.addEventListener("pointermove", (e) => {
      if (!drag) return;
      drag[2] += Math.abs(e.clientX - drag[0]) + Math.abs(e.clientY - drag[1]);
      if (drag[2] > 3) this.orbit((e.clientX - drag[0]) * 0.01, (e.clientY - drag[1]) * 0.01);
      drag[0] = e.clientX; drag[1] = e.clientY;
    });
    canvas.addEventListener("pointerup", (e) => {
      const still = drag && drag[2] <= 3; drag = null;
      if (still) { const r = canvas.getBoundingClientRect(); const p = this.pick(e.clientX - r.left, e.clientY - r.top); if (p) this.onPick(p); }
    });
    canvas.addEventListener("wheel", (e) => { e.preventDefault(); this.zoom(Math.exp(e.deltaY * 0.001)); }, { passive: false });
    canvas.addEventListener("keydown", (e) => {
      const k = { ArrowLeft: [-0.1, 0], ArrowRight: [0.1, 0], ArrowUp: [0, -0.1], ArrowDown: [0, 0.1] }[e.key];
      if (k) { this.orbit(k[0], k[1]); e.preventDefault(); }
      if (e.key === "+" || e.key === "=") this.zoom(0.9);
      if (e.key === "-") this.zoom(1.1);
    });
    new ResizeObserver(() => this.draw()).observe(canvas);
  }

  orbit(dyaw, dpitch) {
    this.yaw += dyaw;
    this.pitch = Math.max(-1.5, Math.min(1.5, this.pitch + dpitch));
    this.draw();
  }

  zoom(f) { this.distance *= f; this.draw(); }

  setScene(scene) {
    this.scene = scene;
    const cam = scene.camera;
    this.target = cam.look_at;
    const back = sub(cam.eye, cam.look_at);
    this.distance = Math.max(1e-6, len(back)) * 1.6;
    this.yaw = Math.atan2(back[0], back[2]) + 0.6;
    this.pitch = Math.asin(Math.max(-1, Math.min(1, back[1] / (len(back) || 1)))) + 0.25;
    this.size = Math.max(len(back), 1) * 1.5;
    this.objects = objectEdges(scene, this.target, this.size);
    this.draw();
  }

  setRays(segments) { this.segments = segments || []; this.draw(); }
  setHighlight(selected, hovered) { this.selected = selected; this.hovered = hovered; this.draw(); }

  view() {
    const c = Math.cos(this.pitch);
    const dir = [Math.sin(this.yaw) * c, Math.sin(this.pitch), Math.cos(this.yaw) * c];
    const eye = add(this.target, mul(dir, this.distance));
    const f = unit(sub(this.target, eye)), r = unit(cross(f, [0, 1, 0])), u = cross(r, f);
    const w = this.canvas.clientWidth, h = this.canvas.clientHeight, focal = h / (2 * Math.tan(0.4));
    return {
      toView: (p) => { const d = sub(p, eye); return [dot(d, r), dot(d, u), dot(d, f)]; },
      project: ([x, y, z]) => [w / 2 + (focal * x) / z, h / 2 - (focal * y) / z],
      near: this.distance * 1e-3,
    };
  }

  line(v, a, b) {
    const seg = clipNear(v.toView(a), v.toView(b), v.near);
    if (!seg) return null;
    const w = this.canvas.clientWidth, h = this.canvas.clientHeight;
    const flat = clipRect(...seg.map(v.project), -w, -h, 2 * w, 2 * h);
    if (!flat) return null;
    const [p, q] = flat;
    this.ctx.moveTo(p[0], p[1]); this.ctx.lineTo(q[0], q[1]);
    return flat;
  }

  /// The path of the ray drawn nearest to (x, y) within 6 px (shadow feelers and stubs
  /// select the node they belong to), or null.
  pick(x, y) {
    let best = null, bestD = 6;
    for (const { seg, a, b } of this.drawn) {
      const dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy;
      const s = l2 ? Math.max(0, Math.min(1, ((x - a[0]) * dx + (y - a[1]) * dy) / l2)) : 0;
      const d = Math.hypot(x - a[0] - s * dx, y - a[1] - s * dy);
      if (d < bestD || (d === bestD && seg.kind !== "shadow")) { best = seg.path; bestD = d; }
    }
    return best;
  }

  /// Screen position of a scene point in this view, or null behind the viewer.
  screenOf(p) {
    const v = this.view(), q = v.toView(p);
    return q[2] > v.near ? v.project(q) : null;
  }

  draw() {
    const cv = this.canvas, dpr = window.devicePixelRatio || 1;
    const w = cv.clientWidth, h = cv.clientHeight;
    if (!w || !h) return;
    if (cv.width !== Math.round(w * dpr) || cv.height !== Math.round(h * dpr)) { cv.width = Math.round(w * dpr); cv.height = Math.round(h * dpr); }
    const ctx = this.ctx;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, w, h);
    if (!this.scene) return;
    const v = this.view();
    const hitObjects = new Set(this.segments.filter((s) => s.kind !== "shadow" && s.node.hit).map((s) => s.node.hit.object));
    for (const o of this.objects) {
      ctx.beginPath();
      ctx.setLineDash(o.dashed ? [4, 4] : []);
      ctx.strokeStyle = hitObjects.has(o.index) ? "#8fa7c9" : "#4a5263";
      ctx.lineWidth = 1;
      for (const [a, b] of o.edges) this.line(v, a, b);
      ctx.stroke();
    }
    ctx.setLineDash([]);
    // The scene's camera: its eye and the four corners of its view at unit distance.
    const cam = this.scene.camera;
    const f = unit(sub(cam.look_at, cam.eye)), r = unit(cross(f, cam.up)), u = cross(r, f);
    const t = Math.tan((cam.fov_y * Math.PI) / 360), a = cam.width / cam.height, s = this.size * 0.08;
    const corner = (sx, sy) => add(cam.eye, mul(add(f, add(mul(r, sx * a * t), mul(u, sy * t))), s));
    const cs = [corner(-1, 1), corner(1, 1), corner(1, -1), corner(-1, -1)];
    ctx.beginPath(); ctx.strokeStyle = "#9aa1b2";
    cs.forEach((c, i) => { this.line(v, cam.eye, c); this.line(v, c, cs[(i + 1) % 4]); });
    ctx.stroke();
    for (const l of this.scene.lights || []) {
      if (l.type === "point") {
        const pv = v.toView(l.position);
        if (pv[2] > v.near) {
          const [x, y] = v.project(pv);
          ctx.fillStyle = "#f2cc60"; ctx.beginPath(); ctx.arc(x, y, 4, 0, 2 * Math.PI); ctx.fill();
        }
      }
    }
    this.drawn = [];
    for (const seg of this.segments) {
      const on = this.selected && (seg.path === this.selected || seg.path.startsWith(this.selected + "."));
      const hover = this.hovered && seg.path === this.hovered;
      ctx.beginPath();
      ctx.strokeStyle = segmentColour(seg);
      ctx.globalAlpha = this.selected && !on && !hover ? 0.35 : 1;
      ctx.lineWidth = hover ? 3 : on ? 2 : 1.2;
      ctx.setLineDash(seg.kind === "shadow" || seg.probe ? [3, 3] : seg.cut ? [1, 3] : []);
      const flat = this.line(v, seg.from, seg.to);
      ctx.stroke();
      if (flat) this.drawn.push({ seg, a: flat[0], b: flat[1] });
    }
    ctx.globalAlpha = 1; ctx.setLineDash([]);
    if (this.labels) this.drawLabels(v);
  }

  drawLabels(v) {
    const ctx = this.ctx, w = this.canvas.clientWidth, h = this.canvas.clientHeight;
    ctx.font = "11px system-ui, sans-serif";
    ctx.textBaseline = "middle";
    this.labelsDrawn = [];
    const put = (p, text, colour) => {
      const q = v.toView(p);
      if (q[2] <= v.near) return;
      let [x, y] = v.project(q);
      // Off the view: at its edge, in the direction it lies.
      const out = x < 0 || y < 0 || x > w || y > h;
      x = Math.min(Math.max(4, x), w - 4); y = Math.min(Math.max(9, y), h - 9);
      if (out) text = `${text} ↗`;
      const tw = ctx.measureText(text).width;
      const lx = Math.min(Math.max(2, x + 6), w - tw - 4);
      ctx.fillStyle = "#101217cc"; ctx.fillRect(lx - 2, y - 7, tw + 4, 14);
      ctx.fillStyle = colour; ctx.fillText(text, lx, y);
      this.labelsDrawn.push(text.replace(/ ↗$/, ""));
    };
    const seen = new Set();
    for (const o of this.objects) {
      const c = centreOf(o.edges) || this.scene.objects[o.index]?.center;
      if (!c || seen.has(o.label)) continue;
      seen.add(o.label);
      put(c, o.label, "#b8c2d6");
    }
    (this.scene.lights || []).forEach((l, i) => {
      if (l.type === "point") put(l.position, `light #${i}`, "#f2cc60");
      else put(add(this.target, mul(unit(l.direction), -this.size * 0.6)), `light #${i} (directional)`, "#f2cc60");
    });
    put(this.scene.camera.eye, "eye", "#e6e8ee");
  }
}
