// A pixel's ray tree as an ARIA tree (select a row; its triangle folds it), the selected
// node's fields, the sum that makes a node's colour, and the pixel's history: its
// contributions ranked by size.

import { wavelengthColour } from "./geometry.js";

/// Colour components at the precision shown (4 decimals): what rounds to 0 is shown as 0,
/// never as 1.1700e-72; the exact value stays in the title and in data-value.
export const fmtc = (v) => {
  if (typeof v !== "number") return String(v);
  const s = v.toFixed(4);
  return /^-?0\.0000$/.test(s) ? "0" : s;
};

/// Other numbers: 5 significant digits, tiny magnitudes (below 1e-9 of the unit) as 0.
export const fmt = (v) => {
  if (v === null || v === undefined) return "—";
  if (Array.isArray(v)) return `[${v.map(fmt).join(", ")}]`;
  if (typeof v === "number") {
    if (Number.isInteger(v)) return String(v);
    if (Math.abs(v) < 1e-9) return "0";
    return String(Number(v.toPrecision(5)));
  }
  return String(v);
};

export const fmtColour = (c) => `[${c.map(fmtc).join(", ")}]`;

export const el = (tag, attrs = {}, ...kids) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null) continue;
    if (k === "class") e.className = v; else if (k === "text") e.textContent = v; else e.setAttribute(k, v);
  }
  for (const k of kids) if (k !== null && k !== undefined && k !== false) e.append(k);
  return e;
};

const encode = (x) => Math.round(255 * Math.min(1, Math.max(0, x)) ** (1 / 2.2));
export const swatch = (c) => {
  const s = el("span", { class: "swatch", "aria-hidden": "true" });
  s.style.background = Array.isArray(c) ? `rgb(${encode(c[0])},${encode(c[1])},${encode(c[2])})` : c;
  return s;
};

export function colour(c) {
  const span = el("span", { class: "colour", title: JSON.stringify(c) });
  span.append(swatch(c), fmtColour(c));
  return span;
}

const hasValue = (v) => v !== null && v !== undefined;

/// A node by its path: "0" = sample 0's primary ray, "0.1" = its second child, "p2.0" = the
/// first child of adaptive sampling's third probe.
export function nodeAt(tree, path) {
  if (!tree || !path) return null;
  const [head, ...rest] = path.split(".");
  const list = head.startsWith("p") ? tree.probes : tree.samples;
  let n = list?.[Number(head.replace("p", ""))]?.ray;
  for (const i of rest) n = n?.children?.[Number(i)];
  return n ?? null;
}

/// Every path of the tree, depth first (probes last).
export function allPaths(tree) {
  const out = [];
  const walk = (n, p) => { out.push(p); (n.children || []).forEach((c, i) => walk(c, `${p}.${i}`)); };
  tree.samples.forEach((s, i) => walk(s.ray, `${i}`));
  (tree.probes || []).forEach((s, i) => walk(s.ray, `p${i}`));
  return out;
}

const channelName = (c) => ["red", "green", "blue"][c] ?? String(c);

/// A node's one-line label: kind, channel or wavelength, depth, what it hit, how it ended.
export function nodeLabel(node, scene) {
  const bits = [node.kind];
  if (hasValue(node.channel)) bits.push(channelName(node.channel));
  if (hasValue(node.wavelength)) bits.push(`λ ${Math.round(node.wavelength)} nm`);
  bits.push(`depth ${node.depth}`);
  if (node.hit) bits.push(`hits #${node.hit.object}${objectName(scene, node.hit) ? ` ${objectName(scene, node.hit)}` : ""} (${node.hit.material})`);
  else if (node.terminated === "miss") bits.push("misses");
  if (node.terminated && node.terminated !== "miss") bits.push(`ended: ${node.terminated.replaceAll("_", " ")}`);
  return bits.join(", ");
}

export function objectName(scene, hit) {
  if (hit.name) return `“${hit.name}”`;
  const o = scene?.objects?.[hit.object];
  return o ? (o.name ? `“${o.name}”` : o.type) : "";
}

function rowContent(node, scene) {
  const frag = [];
  frag.push(el("span", { class: `kind kind-${node.kind}`, text: node.kind }));
  if (hasValue(node.channel)) frag.push(" ", el("span", { class: "meta", text: "RGB"[node.channel] ?? node.channel }));
  if (hasValue(node.wavelength)) {
    frag.push(" ", el("span", { class: "wl", "data-wavelength": String(node.wavelength) }, swatch(wavelengthColour(node.wavelength)), `${Math.round(node.wavelength)} nm`));
  }
  frag.push(" ", el("span", { class: "meta", text: `d${node.depth}` }), " ");
  if (node.hit) frag.push(el("span", { text: `→ #${node.hit.object} ${node.hit.material}` }), " ", el("span", { class: "meta", text: `t=${fmt(node.hit.t)}` }));
  else if (!node.terminated || node.terminated === "miss") frag.push(el("span", { class: "meta", text: "→ no hit" }));
  if (node.terminated && node.terminated !== "miss") frag.push(" ", el("span", { class: "ended", text: node.terminated === "total_internal_reflection" ? "TIR" : `${node.terminated.replace("_", " ")}: not traced` }));
  frag.push(" ", swatch(node.color));
  return frag;
}

/// The tree view: `root` gets a `role="tree"` list of `role="treeitem"` rows, flat (each
/// row says its level, its place among its siblings and whether it is open), so that a row's
/// name is its own line. A row's click (or the arrow keys, selection following focus)
/// selects it; its triangle, ArrowRight/ArrowLeft, Enter or Space fold and unfold it, `*`
/// opens its siblings. Children are built when first opened.
export class TreeView {
  constructor(root, { onSelect, onHover }) {
    this.root = root; this.onSelect = onSelect; this.onHover = onHover || (() => {});
    this.tree = null; this.scene = null; this.selected = null;
    root.addEventListener("keydown", (e) => this.key(e));
  }

  show(tree, scene) {
    this.tree = tree; this.scene = scene; this.selected = null;
    this.root.replaceChildren();
    const head = el("p", { class: "tree-head" }, el("strong", { text: `pixel ${tree.pixel[0]}, ${tree.pixel[1]}` }), " ",
      colour(tree.color), el("span", { class: "meta", text: ` · ${tree.samples.length} sample${tree.samples.length === 1 ? "" : "s"}${tree.probes?.length ? `, ${tree.probes.length} probes` : ""}` }));
    const list = el("ul", { class: "tree", role: "tree", "aria-label": `Ray tree of pixel ${tree.pixel[0]}, ${tree.pixel[1]}` });
    this.list = list;
    const tops = [
      ...tree.samples.map((s, i) => [s.ray, `${i}`, tree.samples.length > 1 ? `sample ${i} at (${fmt(s.position)}): ` : ""]),
      ...(tree.probes || []).map((s, i) => [s.ray, `p${i}`, `probe ${i} at (${fmt(s.position)}), not in the colour: `]),
    ];
    const items = tops.map(([n, p, prefix], i) => this.item(n, p, 1, i + 1, tops.length, prefix));
    list.append(...items);
    this.root.append(head, list);
    for (const li of items) if (li._node.children?.length) this.expand(li, true);
  }

  item(node, path, level, pos, size, prefix = "") {
    const li = el("li", {
      role: "treeitem", "data-path": path, "data-kind": node.kind, "data-depth": String(node.depth),
      "aria-level": String(level), "aria-posinset": String(pos), "aria-setsize": String(size),
      "aria-selected": "false", tabindex: "-1", title: prefix + nodeLabel(node, this.scene),
    });
    li.style.paddingLeft = `${(level - 1) * 0.85}rem`;
    if (node.terminated) li.dataset.terminated = node.terminated;
    if (path.startsWith("p")) li.dataset.probe = "true";
    const twisty = el("span", { class: "twisty", "aria-hidden": "true", "data-twisty": "" });
    if (node.children?.length) {
      li.setAttribute("aria-expanded", "false");
      twisty.textContent = "▸";
      twisty.addEventListener("click", (e) => { e.stopPropagation(); this.toggle(li); });
    }
    const row = el("div", { class: "row-line" }, twisty);
    if (prefix) row.append(el("span", { class: "meta", text: prefix }));
    row.append(...rowContent(node, this.scene));
    row.addEventListener("click", () => this.select(path, { focus: true }));
    row.addEventListener("mouseenter", () => this.onHover(path));
    row.addEventListener("mouseleave", () => this.onHover(null));
    li.append(row);
    li._node = node; li._level = level; li._kids = null;
    return li;
  }

  /// Show or hide the rows under `li` (the open ones' rows too).
  reveal(li, visible) {
    for (const k of li._kids || []) {
      k.hidden = !visible;
      this.reveal(k, visible && k.getAttribute("aria-expanded") === "true");
    }
  }

  expand(li, open = true) {
    const node = li._node, n = node.children?.length ?? 0;
    if (!n) return;
    if (open && !li._kids) {
      li._kids = node.children.map((c, i) => this.item(c, `${li.dataset.path}.${i}`, li._level + 1, i + 1, n));
      li.after(...li._kids);
      for (const k of li._kids) if (k._node.depth < 1 && k._node.children?.length) this.expand(k, true);
    }
    li.setAttribute("aria-expanded", String(open));
    li.querySelector(".twisty").textContent = open ? "▾" : "▸";
    this.reveal(li, open);
  }

  toggle(li) { this.expand(li, li.getAttribute("aria-expanded") !== "true"); }

  itemAt(path) { return this.root.querySelector(`li[data-path="${path}"]`); }

  /// Select the node at `path`, opening its ancestors.
  select(path, { focus = false, notify = true } = {}) {
    const steps = path.split(".");
    for (let i = 1; i < steps.length; i++) {
      const li = this.itemAt(steps.slice(0, i).join("."));
      if (li && li.getAttribute("aria-expanded") !== "true") this.expand(li, true);
    }
    const li = this.itemAt(path);
    if (!li) return;
    for (const o of this.root.querySelectorAll('li[aria-selected="true"]')) { o.setAttribute("aria-selected", "false"); o.tabIndex = -1; }
    li.setAttribute("aria-selected", "true");
    li.tabIndex = 0;
    this.selected = path;
    if (focus) li.focus(); else li.scrollIntoView({ block: "nearest" });
    if (notify) this.onSelect(path);
  }

  visible() { return [...this.root.querySelectorAll('li[role="treeitem"]')].filter((li) => !li.hidden); }

  parentOf(li) {
    const p = li.dataset.path.split(".");
    return p.length > 1 ? this.itemAt(p.slice(0, -1).join(".")) : null;
  }

  key(e) {
    const li = e.target.closest?.('li[role="treeitem"]');
    if (!li) return;
    const items = this.visible(), i = items.indexOf(li);
    const go = (t) => { if (t) this.select(t.dataset.path, { focus: true }); };
    const open = li.getAttribute("aria-expanded");
    switch (e.key) {
      case "ArrowDown": go(items[i + 1]); break;
      case "ArrowUp": go(items[i - 1]); break;
      case "Home": go(items[0]); break;
      case "End": go(items[items.length - 1]); break;
      case "ArrowRight":
        if (open === "false") this.expand(li, true);
        else if (open === "true") go(li._kids[0]);
        break;
      case "ArrowLeft":
        if (open === "true") this.expand(li, false);
        else go(this.parentOf(li));
        break;
      case "Enter": case " ": if (open !== null) this.toggle(li); break;
      case "*": {
        const parent = this.parentOf(li), sibs = parent ? parent._kids : items.filter((x) => x._level === 1);
        for (const s of sibs) if (s.getAttribute("aria-expanded") === "false") this.expand(s, true);
        break;
      }
      default: return;
    }
    e.preventDefault();
  }
}

function field(dl, name, value, raw) {
  dl.append(el("dt", { text: name }));
  const dd = el("dd", { "data-field": name });
  if (raw !== undefined) dd.setAttribute("data-value", JSON.stringify(raw));
  if (value instanceof Node) dd.append(value); else dd.textContent = value;
  dl.append(dd);
}

/// The selected node's fields and its shadow feelers.
export function renderNode(root, node, scene) {
  root.replaceChildren();
  if (!node) return;
  root.append(el("h3", { text: nodeLabel(node, scene) }));
  const dl = el("dl", { class: "fields" });
  field(dl, "kind", node.kind);
  field(dl, "depth", String(node.depth), node.depth);
  if (hasValue(node.channel)) field(dl, "channel", channelName(node.channel), node.channel);
  if (hasValue(node.wavelength)) field(dl, "wavelength", `${fmt(node.wavelength)} nm`, node.wavelength);
  field(dl, "weight", fmtColour(node.weight), node.weight);
  if (node.coefficient) field(dl, "coefficient", fmtColour(node.coefficient), node.coefficient);
  if (node.ior) field(dl, "ior", `${fmt(node.ior.from)} → ${fmt(node.ior.to)}`, node.ior);
  field(dl, "origin", fmt(node.origin), node.origin);
  field(dl, "direction", fmt(node.direction), node.direction);
  const h = node.hit;
  if (h) {
    field(dl, "object", `#${h.object} ${objectName(scene, h)}`, h.object);
    if (hasValue(h.instance)) field(dl, "instance", `#${h.instance}`, h.instance);
    if (hasValue(h.primitive)) field(dl, "primitive", String(h.primitive), h.primitive);
    field(dl, "material", h.material, h.material);
    field(dl, "t", fmt(h.t), h.t);
    field(dl, "point", fmt(h.point), h.point);
    if (hasValue(h.texture_point)) field(dl, "texture point", fmt(h.texture_point), h.texture_point);
    field(dl, "normal", fmt(h.normal), h.normal);
    field(dl, "inside", String(h.inside), h.inside);
  } else {
    field(dl, "hit", "nothing");
  }
  field(dl, "local", colour(node.local), node.local);
  field(dl, "color", colour(node.color), node.color);
  field(dl, "terminated", node.terminated ?? "—", node.terminated);
  root.append(dl);
  if (node.shadow_rays?.length) {
    const t = el("table", { class: "shadows" },
      el("caption", { class: "meta", text: "shadow feelers" }),
      el("thead", {}, el("tr", {}, ...["light", "distance", "occluded by", "transmittance"].map((x) => el("th", { scope: "col", text: x })))));
    const body = el("tbody");
    for (const s of node.shadow_rays) {
      body.append(el("tr", { "data-light": String(s.light) },
        el("td", { text: `#${s.light}` }),
        el("td", { text: fmt(s.distance) }),
        el("td", { text: hasValue(s.occluded_by) ? `#${s.occluded_by}` : "—" }),
        el("td", {}, colour(s.transmittance))));
    }
    t.append(body);
    root.append(t);
  }
}

/// The directional light whose disc a missing ray looks into (contract: shading step 3),
/// or null for the background.
export function missLight(scene, node) {
  for (const [i, l] of (scene?.lights || []).entries()) {
    if (l.type !== "directional") continue;
    const d = l.direction, n = Math.hypot(...d) || 1;
    const cos = -(d[0] * node.direction[0] + d[1] * node.direction[1] + d[2] * node.direction[2]) / n;
    const r = ((l.angular_radius || 0) * Math.PI) / 180;
    if (cos >= Math.cos(r) - 1e-12) return i;
  }
  return null;
}

/// What a node's colour is made of: a list of terms [{name, value, path?}] and what they sum
/// to, for every ending the contract has: a miss returns the background (or the colour of
/// the directional light it looks into), a branch cut by min_weight or max_depth the
/// background, a refraction lost to total internal reflection nothing (its weight went to
/// the reflected ray); any other node `local + Σ coefficient × child colour`.
export function termsOf(node, scene) {
  const bg = scene?.background || [0, 0, 0];
  if (node.terminated === "miss") {
    const li = missLight(scene, node);
    if (li !== null) return [{ name: `directional light #${li}, whose disc the ray looks into`, value: scene.lights[li].color || [1, 1, 1], kind: "light" }];
    return [{ name: "the background (a miss)", value: bg, kind: "background" }];
  }
  if (node.terminated === "min_weight" || node.terminated === "max_depth") {
    const why = node.terminated === "min_weight" ? "its weight is below min_weight" : "it is deeper than max_depth";
    return [{ name: `the background, in place of a ray never traced (${why})`, value: bg, kind: "background" }];
  }
  if (node.terminated === "total_internal_reflection") {
    return [{ name: "nothing: total internal reflection, the weight went to the reflected ray", value: [0, 0, 0], kind: "tir" }];
  }
  const terms = [{ name: "local (ambient + lights)", value: node.local, kind: "local" }];
  (node.children || []).forEach((c, i) => {
    const k = c.coefficient || [1, 1, 1];
    terms.push({ name: c.kind, child: i, k, childColor: c.color, value: c.color.map((v, j) => v * k[j]), kind: "child", node: c });
  });
  return terms;
}

const sumOf = (terms) => terms.reduce((s, t) => s.map((v, j) => v + t.value[j]), [0, 0, 0]);
const close = (a, b) => a.every((v, j) => Math.abs(v - b[j]) <= 1e-9 * Math.max(1, Math.abs(v), Math.abs(b[j])));

/// The Sum tab: the node's terms, their total against the colour it returned, and for a
/// sample's primary ray, the pixel as the mean of its samples.
export function renderSum(root, tree, path, scene, onSelect) {
  root.replaceChildren();
  const node = nodeAt(tree, path);
  if (!node) { root.append(el("p", { class: "hint", text: "Select a node of the tree." })); return; }
  const crumbs = el("nav", { class: "crumbs", "aria-label": "Path from the primary ray" });
  const steps = path.split(".");
  steps.forEach((_, i) => {
    const p = steps.slice(0, i + 1).join(".");
    const n = nodeAt(tree, p);
    const b = el("button", { type: "button", text: `${n.kind} d${n.depth}`, "aria-current": i + 1 === steps.length ? "true" : null });
    b.addEventListener("click", () => onSelect(p));
    crumbs.append(b, i + 1 < steps.length ? " › " : "");
  });
  root.append(crumbs);
  const terms = termsOf(node, scene);
  const t = el("table", { class: "sum" },
    el("caption", { class: "meta", text: `How ${path.startsWith("p") ? "this probe's" : "this"} ${node.kind} ray's colour is made` }),
    el("thead", {}, el("tr", {}, el("th", { scope: "col", text: "op" }), el("th", { scope: "col", text: "term" }), el("th", { scope: "col", text: "value" }))));
  const body = el("tbody");
  terms.forEach((term, i) => {
    let what;
    if (term.kind === "child") {
      const name = el("button", { type: "button", text: `${term.name}${hasValue(term.node.channel) ? " " + "RGB"[term.node.channel] : ""}${hasValue(term.node.wavelength) ? ` ${Math.round(term.node.wavelength)} nm` : ""}` });
      name.addEventListener("click", () => onSelect(`${path}.${term.child}`));
      what = el("td", {}, fmtColour(term.k), " × ", name, " ", colour(term.childColor));
    } else what = el("td", { text: term.name });
    body.append(el("tr", { "data-term-kind": term.kind, ...(term.kind === "child" ? { "data-child": String(term.child) } : {}) },
      el("td", { class: "op", text: i ? "+" : "" }), what,
      el("td", { "data-term": term.kind === "child" ? `child-${term.child}` : term.kind, "data-value": JSON.stringify(term.value) }, colour(term.value))));
  });
  const sum = sumOf(terms), ok = close(sum, node.color);
  body.append(el("tr", { class: "total" }, el("td", { class: "op", text: "=" }), el("td", { text: "colour returned" }),
    el("td", { "data-term": "color", "data-value": JSON.stringify(node.color), "data-sum": JSON.stringify(sum) }, colour(node.color), " ",
      el("span", { class: ok ? "check-ok" : "check-bad", text: ok ? "✓ the sum" : `✗ the terms sum to ${fmtColour(sum)}` }))));
  t.append(body);
  root.append(t);
  if (node.shadow_rays?.length) {
    const lit = node.shadow_rays.filter((s) => !hasValue(s.occluded_by)).length;
    root.append(el("p", { class: "meta", text: `${lit} of ${node.shadow_rays.length} shadow feelers reach their light; the local term adds those lights' diffuse and highlight, times their transmittance.` }));
  }
  if (steps.length === 1 && !path.startsWith("p")) {
    // The pixel: the mean of its samples' colours.
    const n = tree.samples.length;
    const pt = el("table", { class: "sum pixel-sum" },
      el("caption", { class: "meta", text: `The pixel: the mean of its ${n} sample${n === 1 ? "" : "s"}` }),
      el("thead", {}, el("tr", {}, el("th", { scope: "col", text: "op" }), el("th", { scope: "col", text: "sample" }), el("th", { scope: "col", text: "colour ÷ " + n }))));
    const pb = el("tbody");
    const mean = [0, 0, 0];
    tree.samples.forEach((s, i) => {
      const v = s.color.map((x) => x / n);
      v.forEach((x, j) => { mean[j] += x; });
      const b = el("button", { type: "button", text: `sample ${i}` });
      b.addEventListener("click", () => onSelect(`${i}`));
      pb.append(el("tr", {}, el("td", { class: "op", text: i ? "+" : "" }), el("td", {}, b), el("td", { "data-value": JSON.stringify(v) }, colour(v))));
    });
    const pok = close(mean, tree.color);
    pb.append(el("tr", { class: "total" }, el("td", { class: "op", text: "=" }), el("td", { text: "the pixel" }),
      el("td", { "data-term": "pixel", "data-value": JSON.stringify(tree.color) }, colour(tree.color), " ",
        el("span", { class: pok ? "check-ok" : "check-bad", text: pok ? "✓ the mean" : `✗ the mean is ${fmtColour(mean)}` }))));
    pt.append(pb);
    root.append(pt);
  }
}

// ---- pixel history ---------------------------------------------------------------------

const lum = (c) => 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];

/// A textured material's base colour at a hit, where the explorer can tell (checker).
function baseColour(scene, hit) {
  const m = scene?.materials?.[hit.material];
  if (!m) return null;
  const c = m.color || [1, 1, 1];
  const tex = m.texture;
  if (!tex) return c;
  if (tex.type !== "checker" || !hit.texture_point && !hit.point) return null;
  const p = hit.texture_point || hit.point, size = tex.size || 1;
  const k = (Math.floor(p[0] / size) + Math.floor(p[1] / size) + Math.floor(p[2] / size)) & 1;
  return c.map((v, j) => v * tex.colors[k][j]);
}

/// A hit's local term split into ambient and one part per light that reaches it, by the
/// contract's shading formula; null where the split does not add up to the local term the
/// server returned (a shading normal, a texture the explorer does not evaluate).
export function splitLocal(scene, node) {
  const h = node.hit;
  if (!h || !scene) return null;
  const m = scene.materials?.[h.material], base = baseColour(scene, h);
  if (!m || !base) return null;
  const ka = m.ambient ?? 0.1, kd = m.diffuse ?? 0.7, ks = m.specular ?? 0, sh = m.shininess ?? 50;
  const amb = scene.ambient || [0.1, 0.1, 0.1];
  const V = node.direction.map((x) => -x);
  let N = h.normal;
  const nv = N[0] * V[0] + N[1] * V[1] + N[2] * V[2];
  if (nv < 0) N = N.map((x) => -x);
  const parts = [{ name: "ambient", value: amb.map((a, j) => ka * base[j] * a) }];
  for (const s of node.shadow_rays || []) {
    const light = scene.lights?.[s.light];
    if (!light) return null;
    const L = s.direction, nl = N[0] * L[0] + N[1] * L[1] + N[2] * L[2];
    if (nl <= 0) continue;
    const R = [0, 1, 2].map((j) => 2 * nl * N[j] - L[j]);
    const rv = Math.max(0, R[0] * V[0] + R[1] * V[1] + R[2] * V[2]);
    const spec = ks * rv ** sh;
    const lc = light.color || [1, 1, 1];
    parts.push({ name: `light #${s.light}`, light: s.light, value: [0, 1, 2].map((j) => s.transmittance[j] * lc[j] * (kd * base[j] * nl + spec)) });
  }
  return close(sumOf(parts), node.local) ? parts : null;
}

/// The pixel's colour as a list of contributions, largest first: each hit's local term (by
/// light where it splits) and each ending's background or light, times the weight the path
/// carries to the pixel, over the number of samples. They add up to the pixel.
export function contributions(tree, scene) {
  const rows = [], n = tree.samples.length;
  const chain = (path) => {
    const steps = path.split("."), kinds = [];
    for (let i = 1; i <= steps.length; i++) kinds.push(nodeAt(tree, steps.slice(0, i).join(".")).kind);
    return kinds.join(" › ");
  };
  const visit = (node, path) => {
    const w = node.weight.map((x) => x / n);
    const at = node.hit ? `#${node.hit.object} ${objectName(scene, node.hit)} (${node.hit.material})` : "";
    if (node.terminated === "total_internal_reflection") return;
    if (node.terminated) {
      for (const t of termsOf(node, scene)) rows.push({ path, what: t.kind === "light" ? t.name.replace(/, whose.*/, "") + ", seen directly" : node.terminated === "miss" ? "background" : `background (${node.terminated.replace("_", " ")} cut)`, via: chain(path), value: t.value.map((v, j) => v * w[j]) });
    } else {
      const parts = splitLocal(scene, node);
      if (parts) for (const p of parts) rows.push({ path, what: `${p.name} on ${at}`, via: chain(path), value: p.value.map((v, j) => v * w[j]) });
      else rows.push({ path, what: `local term of ${at}`, via: chain(path), value: node.local.map((v, j) => v * w[j]) });
    }
    (node.children || []).forEach((c, i) => visit(c, `${path}.${i}`));
  };
  tree.samples.forEach((s, i) => visit(s.ray, `${i}`));
  const kept = rows.filter((r) => r.value.some((v) => v !== 0));
  kept.sort((a, b) => Math.abs(lum(b.value)) - Math.abs(lum(a.value)));
  return kept;
}

export function renderHistory(root, tree, scene, onSelect) {
  root.replaceChildren();
  if (!tree) { root.append(el("p", { class: "hint", text: "Click a pixel of the image." })); return; }
  const rows = contributions(tree, scene);
  const total = sumOf(rows), ok = close(total, tree.color), whole = Math.abs(lum(tree.color)) || 1;
  root.append(el("p", { class: "meta", text: `Pixel ${tree.pixel[0]}, ${tree.pixel[1]}: what its colour is made of, largest first (${rows.length} contributions; each is a term times the weight its path carries to the pixel${tree.samples.length > 1 ? `, over ${tree.samples.length} samples` : ""}).` }));
  const t = el("table", { class: "history" },
    el("caption", { class: "visually-hidden", text: "Contributions to the pixel, ranked" }),
    el("thead", {}, el("tr", {}, ...["#", "what", "through", "adds", "share"].map((x) => el("th", { scope: "col", text: x })))));
  const body = el("tbody");
  rows.slice(0, 200).forEach((r, i) => {
    const b = el("button", { type: "button", text: r.via });
    b.addEventListener("click", () => onSelect(r.path));
    body.append(el("tr", { "data-path": r.path, "data-value": JSON.stringify(r.value) },
      el("td", { text: String(i + 1) }), el("td", { text: r.what }), el("td", {}, b), el("td", {}, colour(r.value)),
      el("td", { text: `${(100 * lum(r.value) / whole).toFixed(1)}%` })));
  });
  body.append(el("tr", { class: "total" }, el("td", {}), el("td", { text: "the pixel" }), el("td", {}),
    el("td", { "data-term": "history-total", "data-value": JSON.stringify(total) }, colour(total)),
    el("td", {}, el("span", { class: ok ? "check-ok" : "check-bad", text: ok ? "✓" : `✗ pixel ${fmtColour(tree.color)}` }))));
  t.append(body);
  root.append(t);
}

// ---- two trees of the same pixel ---------------------------------------------------------

const near3 = (a, b) => (!a && !b) || (a && b && close(a, b));

/// Whether two nodes are the same ray with the same outcome at their own level: kind,
/// direction, what they hit and where, how they ended, their local term and their number of
/// children (a colour that differs only because a descendant does is not a difference here).
const sameNode = (a, b) => a && b && a.kind === b.kind && a.terminated === b.terminated &&
  (a.hit?.object ?? null) === (b.hit?.object ?? null) && (a.hit?.material ?? null) === (b.hit?.material ?? null) &&
  near3(a.hit?.point, b.hit?.point) && near3(a.direction, b.direction) && close(a.local, b.local) &&
  (a.children?.length ?? 0) === (b.children?.length ?? 0) && (a.wavelength ?? null) === (b.wavelength ?? null);

/// The first node, depth first, where two trees of a pixel differ in themselves, or null
/// when they agree everywhere (colours included).
export function firstDifference(a, b) {
  const pa = allPaths(a), pb = new Set(allPaths(b));
  for (const p of pa) if (!pb.has(p) || !sameNode(nodeAt(a, p), nodeAt(b, p))) return p;
  for (const p of pb) if (!pa.includes(p)) return p;
  for (const p of pa) if (!close(nodeAt(a, p).color, nodeAt(b, p).color)) return p;
  return null;
}

export function renderCompareTrees(root, a, b, scene, diffPath, onSelect) {
  root.replaceChildren();
  const col = (tree, name) => {
    const ul = el("ul", { class: "flat-tree", "aria-label": `${name}: ray tree of pixel ${tree.pixel[0]}, ${tree.pixel[1]}` });
    for (const p of allPaths(tree)) {
      const n = nodeAt(tree, p), depth = p.split(".").length - 1;
      const li = el("li", { "data-path": p, class: p === diffPath ? "differs" : "" });
      li.style.paddingLeft = `${depth * 0.8}rem`;
      const bt = el("button", { type: "button", class: "linklike", text: nodeLabel(n, scene) });
      bt.addEventListener("click", () => onSelect(p));
      li.append(bt, " ", colour(n.color));
      ul.append(li);
    }
    return el("div", { class: "compare-col" }, el("h3", {}, name, " ", colour(tree.color)), ul);
  };
  root.append(el("p", { id: "tree-diff", "data-first-difference": diffPath ?? "", class: diffPath ? "bad" : "ok",
    text: diffPath ? `The trees first differ at node ${diffPath} (highlighted).` : "The two trees agree node for node." }));
  root.append(el("div", { class: "compare-trees" }, col(a, "A (pinned)"), col(b, "B (this render)")));
}
