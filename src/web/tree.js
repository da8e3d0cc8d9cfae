// The ray tree as a collapsible tree of <details>, and the sum that makes a node's colour.

export const fmt = (v) => {
  if (v === null || v === undefined) return "—";
  if (Array.isArray(v)) return `[${v.map(fmt).join(", ")}]`;
  if (typeof v === "number") return Number.isInteger(v) ? String(v) : v.toPrecision(5);
  return String(v);
};

export const el = (tag, attrs = {}, ...kids) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") e.className = v; else if (k === "text") e.textContent = v; else e.setAttribute(k, v);
  }
  for (const k of kids) if (k !== null && k !== undefined) e.append(k);
  return e;
};

const swatch = (c) => {
  const s = el("span", { class: "swatch", "aria-hidden": "true" });
  const enc = (x) => Math.round(255 * Math.min(1, Math.max(0, x)) ** (1 / 2.2));
  s.style.background = `rgb(${enc(c[0])},${enc(c[1])},${enc(c[2])})`;
  return s;
};

/// A node by its path ("0" = sample 0's primary ray, "0.1" = its second child, ...).
export function nodeAt(tree, path) {
  const [s, ...rest] = path.split(".").map(Number);
  let n = tree.samples[s]?.ray;
  for (const i of rest) n = n?.children?.[i];
  return n;
}

function field(dl, name, value, raw) {
  dl.append(el("dt", { text: name }));
  const dd = el("dd", { "data-field": name });
  if (raw !== undefined) dd.setAttribute("data-value", JSON.stringify(raw));
  if (value instanceof Node) dd.append(value); else dd.textContent = value;
  dl.append(dd);
}

function colour(c) {
  const span = el("span");
  span.append(swatch(c), fmt(c));
  return span;
}

function nodeFields(node, scene) {
  const dl = el("dl", { class: "fields" });
  field(dl, "kind", node.kind);
  field(dl, "depth", String(node.depth), node.depth);
  if (node.channel !== null && node.channel !== undefined) field(dl, "channel", ["red", "green", "blue"][node.channel] ?? node.channel, node.channel);
  if (node.wavelength !== undefined) field(dl, "wavelength", `${fmt(node.wavelength)} nm`, node.wavelength);
  field(dl, "weight", fmt(node.weight), node.weight);
  if (node.coefficient) field(dl, "coefficient", fmt(node.coefficient), node.coefficient);
  field(dl, "origin", fmt(node.origin), node.origin);
  field(dl, "direction", fmt(node.direction), node.direction);
  const h = node.hit;
  if (h) {
    const obj = scene?.objects?.[h.object];
    field(dl, "object", `#${h.object} ${obj?.type ?? ""}${h.name ? ` “${h.name}”` : ""}`, h.object);
    if (h.primitive !== undefined && h.primitive !== null) field(dl, "primitive", String(h.primitive), h.primitive);
    field(dl, "material", h.material, h.material);
    field(dl, "t", fmt(h.t), h.t);
    field(dl, "point", fmt(h.point), h.point);
    field(dl, "normal", fmt(h.normal), h.normal);
    field(dl, "inside", String(h.inside), h.inside);
  } else {
    field(dl, "hit", "nothing");
  }
  field(dl, "local", colour(node.local), node.local);
  field(dl, "color", colour(node.color), node.color);
  field(dl, "terminated", node.terminated ?? "—", node.terminated);
  const parts = [dl];
  if (node.shadow_rays?.length) {
    const t = el("table", { class: "shadows" },
      el("caption", { class: "meta", text: "shadow feelers" }),
      el("tr", {}, ...["light", "distance", "occluded by", "transmittance"].map((x) => el("th", { text: x }))));
    for (const s of node.shadow_rays) {
      t.append(el("tr", { "data-light": String(s.light) },
        el("td", { text: `#${s.light}` }),
        el("td", { text: fmt(s.distance) }),
        el("td", { text: s.occluded_by === null || s.occluded_by === undefined ? "—" : `#${s.occluded_by}` }),
        el("td", {}, colour(s.transmittance))));
    }
    parts.push(t);
  }
  return parts;
}

function summaryOf(node) {
  const s = el("summary", {});
  s.append(el("span", { class: `kind kind-${node.kind}`, text: node.kind }));
  if (node.channel !== null && node.channel !== undefined) s.append(" ", el("span", { class: "meta", text: ["R", "G", "B"][node.channel] }));
  s.append(" ", el("span", { class: "meta", text: `d${node.depth}` }), " ");
  if (node.hit) s.append(el("span", { text: `→ #${node.hit.object} ${node.hit.material}` }), " ", el("span", { class: "meta", text: `t=${fmt(node.hit.t)}` }));
  else s.append(el("span", { class: "meta", text: "→ no hit" }));
  if (node.terminated) s.append(" ", el("span", { class: "ended", text: node.terminated }));
  s.append(" ", swatch(node.color));
  return s;
}

/// Fill `root` with the tree; `on.select(path)` when a node is chosen, `on.hover(path|null)`.
export function renderTree(root, tree, scene, on) {
  root.replaceChildren();
  const head = el("p", {}, el("strong", { text: `pixel ${tree.pixel[0]}, ${tree.pixel[1]}` }), " ",
    colour(tree.color), el("span", { class: "meta", text: ` · ${tree.samples.length} sample${tree.samples.length === 1 ? "" : "s"}` }));
  root.append(head);
  const wrap = el("div", { class: "tree", role: "tree" });
  const build = (node, path, open) => {
    const d = el("details", { "data-path": path, "data-kind": node.kind, "data-depth": String(node.depth), role: "treeitem" });
    if (open) d.open = true;
    const s = summaryOf(node);
    s.addEventListener("click", () => on.select(path));
    s.addEventListener("focus", () => on.select(path));
    s.addEventListener("mouseenter", () => on.hover(path));
    s.addEventListener("mouseleave", () => on.hover(null));
    d.append(s, ...nodeFields(node, scene));
    (node.children || []).forEach((c, i) => d.append(build(c, `${path}.${i}`, node.depth < 1)));
    return d;
  };
  tree.samples.forEach((smp, i) => {
    if (tree.samples.length > 1) wrap.append(el("p", { class: "meta", text: `sample ${i} at (${fmt(smp.position)})` }));
    wrap.append(build(smp.ray, `${i}`, true));
  });
  root.append(wrap);
}

export function markTree(root, selected, hovered) {
  for (const s of root.querySelectorAll("summary")) {
    const p = s.parentElement.dataset.path;
    s.classList.toggle("selected", p === selected);
    s.classList.toggle("hovered", p === hovered && p !== selected);
  }
}

/// `color = local + Σ coefficient × child.color`, in numbers, for the node at `path`.
export function renderSum(root, tree, path, onSelect) {
  root.replaceChildren();
  const node = nodeAt(tree, path);
  if (!node) { root.append(el("p", { class: "hint", text: "Select a node of the tree." })); return; }
  const crumbs = el("p", { class: "crumbs" });
  const steps = path.split(".");
  steps.forEach((_, i) => {
    const p = steps.slice(0, i + 1).join(".");
    const n = nodeAt(tree, p);
    const b = el("button", { type: "button", text: `${n.kind} d${n.depth}` });
    b.addEventListener("click", () => onSelect(p));
    crumbs.append(b, i + 1 < steps.length ? " › " : "");
  });
  root.append(crumbs);
  const t = el("table", { class: "sum" },
    el("tr", {}, el("th", {}), el("th", { text: "term" }), el("th", { text: "value" })));
  t.append(el("tr", {}, el("td", { class: "op" }), el("td", { text: "local (ambient + lights)" }), el("td", { "data-term": "local" }, colour(node.local))));
  const sum = [...node.local];
  (node.children || []).forEach((c, i) => {
    const k = c.coefficient || [1, 1, 1];
    const term = c.color.map((v, j) => v * k[j]);
    term.forEach((v, j) => { sum[j] += v; });
    const name = el("button", { type: "button", text: `${c.kind}${c.channel !== null && c.channel !== undefined ? " " + "RGB"[c.channel] : ""}` });
    name.addEventListener("click", () => onSelect(`${path}.${i}`));
    t.append(el("tr", { "data-child": String(i) }, el("td", { class: "op", text: "+" }),
      el("td", {}, fmt(k), " × ", name, " ", colour(c.color)),
      el("td", { "data-term": `child-${i}` }, colour(term))));
  });
  const ok = sum.every((v, j) => Math.abs(v - node.color[j]) <= 1e-9 * Math.max(1, Math.abs(v)));
  t.append(el("tr", { class: "total" }, el("td", { class: "op", text: "=" }), el("td", { text: "colour returned" }),
    el("td", { "data-term": "color" }, colour(node.color), " ",
      el("span", { class: ok ? "check-ok" : "check-bad", text: ok ? "✓ the sum" : `✗ the sum is ${fmt(sum)}` }))));
  root.append(t);
  if (node.terminated) root.append(el("p", { class: "ended", text: `This branch ended: ${node.terminated}.` }));
  if (node.shadow_rays?.length) {
    const lit = node.shadow_rays.filter((s) => !s.occluded_by && s.occluded_by !== 0).length;
    root.append(el("p", { class: "meta", text: `${lit} of ${node.shadow_rays.length} shadow feelers reach their light; the local term adds those lights' diffuse and highlight, times their transmittance.` }));
  }
}
