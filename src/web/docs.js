// The API reference: /openapi.json (this server's copy, with its limits) read and laid out
// as a page: every operation with its parameters, body and answers, and the schemas.

import { el } from "./tree.js";

let spec;
const resolve = (s) => {
  let seen = 0;
  while (s && s.$ref && seen++ < 20) {
    s = s.$ref.replace(/^#\//, "").split("/").reduce((o, k) => o?.[k.replace(/~1/g, "/").replace(/~0/g, "~")], spec);
  }
  return s || {};
};
const refName = (s) => s?.$ref?.split("/").pop();

// The descriptions' Markdown, the little of it the document uses: paragraphs, `- ` lists,
// `code`, **bold** and [links](url). Built as elements, never as HTML text: a description
// cannot inject markup.
function inline(text) {
  const out = [];
  const re = /`([^`]+)`|\*\*([^*]+)\*\*|\[([^\]]+)\]\(([^)\s]+)\)/g;
  let at = 0;
  for (const m of text.matchAll(re)) {
    if (m.index > at) out.push(document.createTextNode(text.slice(at, m.index)));
    if (m[1] !== undefined) out.push(el("code", { text: m[1] }));
    else if (m[2] !== undefined) out.push(el("strong", { text: m[2] }));
    else {
      const safe = /^(https?:\/\/|\/|#|\.)/.test(m[4]) || !/^[a-z]+:/i.test(m[4]);
      out.push(safe ? el("a", { href: m[4], text: m[3] }) : document.createTextNode(m[3]));
    }
    at = m.index + m[0].length;
  }
  if (at < text.length) out.push(document.createTextNode(text.slice(at)));
  return out;
}

function markdown(text, cls) {
  const box = el("div", { class: `md ${cls || ""}` });
  for (const block of String(text).split(/\n\s*\n/)) {
    const lines = block.split("\n").map((l) => l.trim()).filter(Boolean);
    if (!lines.length) continue;
    if (lines.every((l) => l.startsWith("- "))) {
      box.append(el("ul", {}, ...lines.map((l) => el("li", {}, ...inline(l.slice(2))))));
    } else {
      box.append(el("p", {}, ...inline(lines.join(" "))));
    }
  }
  return box;
}

// The operations in the order a client meets them: submit, poll, image, trace first.
const TASK_ORDER = [
  "renders_create", "renders_get", "renders_image", "renders_trace", "renders_events",
  "renders_delete", "trace_create", "validate_create", "renders_classes",
];

function typeOf(s) {
  if (s.$ref) return refName(s);
  if (Array.isArray(s.type)) return s.type.join(" | ");
  if (s.type === "array") return `array of ${s.items ? typeOf(s.items) : "any"}`;
  if (s.enum) return s.enum.map((v) => JSON.stringify(v)).join(" | ");
  if (s.const !== undefined) return JSON.stringify(s.const);
  if (s.oneOf || s.anyOf) return (s.oneOf || s.anyOf).map(typeOf).join(" | ");
  return s.type || "any";
}

function bounds(s) {
  const b = [];
  for (const [k, sym] of [["minimum", "≥"], ["exclusiveMinimum", ">"], ["maximum", "≤"], ["exclusiveMaximum", "<"], ["minItems", "items ≥"], ["maxItems", "items ≤"]]) {
    if (typeof s[k] === "number") b.push(`${sym} ${s[k]}`);
  }
  if (s.default !== undefined) b.push(`default ${JSON.stringify(s.default)}`);
  return b.join(", ");
}

/// A schema as nested <details>, a few levels deep (refs followed, cycles cut).
function schemaView(s, depth = 0, seen = new Set()) {
  const box = el("div", { class: "schema" });
  const name = refName(s);
  const r = resolve(s);
  if (name && (seen.has(name) || depth > 4)) { box.append(el("span", { class: "type", text: name })); return box; }
  const next = new Set(seen); if (name) next.add(name);
  const head = el("span", { class: "type", text: typeOf(s.$ref ? r : s) + (name ? ` (${name})` : "") });
  box.append(head);
  const b = bounds(r); if (b) box.append(" ", el("span", { class: "hint", text: b }));
  if (r.description) box.append(markdown(r.description, "schema-doc"));
  const props = r.properties || {};
  const req = new Set(r.required || []);
  for (const [k, v] of Object.entries(props)) {
    const d = el("details", {}, el("summary", {}, el("strong", { text: k }), " ", el("span", { class: "type", text: typeOf(v) }), req.has(k) ? el("span", { class: "req", text: " required" }) : null));
    d.addEventListener("toggle", () => { if (d.open && d.children.length === 1) d.append(schemaView(v, depth + 1, next)); }, { once: true });
    box.append(d);
  }
  const items = r.items && !r.items.$ref ? resolve(r.items) : null;
  if (items?.properties) box.append(schemaView(r.items, depth + 1, next));
  for (const alt of r.oneOf || r.anyOf || []) if (resolve(alt).properties) box.append(schemaView(alt, depth + 1, next));
  return box;
}

function operation(path, method, op) {
  const id = op.operationId || `${method}-${path}`;
  const card = el("section", { class: "op", id, "data-operation": id });
  card.append(el("h3", {}, el("span", { class: `method m-${method}`, text: method.toUpperCase() }), path));
  if (op.summary) card.append(el("strong", { text: op.summary }));
  if (op.description) card.append(markdown(op.description, "op-doc"));
  const params = [...(spec.paths[path].parameters || []), ...(op.parameters || [])].map(resolve);
  if (params.length) {
    const t = el("table", {}, el("tr", {}, ...["parameter", "in", "type", "meaning"].map((h) => el("th", { text: h }))));
    for (const p of params) t.append(el("tr", {}, el("td", { text: p.name + (p.required ? " *" : "") }), el("td", { text: p.in }), el("td", { text: typeOf(p.schema || {}) + (bounds(p.schema || {}) ? `, ${bounds(p.schema)}` : "") }), el("td", {}, ...inline(p.description || ""))));
    card.append(el("div", { class: "table-wrap" }, t));
  }
  const body = op.requestBody && resolve(op.requestBody);
  if (body?.content) {
    for (const [type, c] of Object.entries(body.content)) {
      card.append(el("div", { class: "hint", text: `body: ${type}` }), schemaView(c.schema || {}));
    }
  }
  const t = el("table", {}, el("tr", {}, ...["status", "answer"].map((h) => el("th", { text: h }))));
  for (const [status, r0] of Object.entries(op.responses || {})) {
    const r = resolve(r0);
    const types = Object.keys(r.content || {}).join(", ");
    t.append(el("tr", {}, el("td", { text: status }), el("td", {}, ...inline(r.description || ""), types ? el("span", { class: "hint", text: ` (${types})` }) : null)));
  }
  card.append(el("div", { class: "table-wrap" }, t));
  return card;
}

async function main() {
  const root = document.getElementById("reference"), toc = document.getElementById("toc");
  try {
    spec = await (await fetch("/openapi.json")).json();
  } catch (e) {
    root.replaceChildren(el("p", { class: "error", text: `could not read /openapi.json: ${e.message}` }));
    return;
  }
  root.replaceChildren(el("h2", { text: `${spec.info.title} ${spec.info.version}` }), markdown(spec.info.description || "", "intro"));
  const ops = [];
  for (const [path, item] of Object.entries(spec.paths)) {
    for (const method of ["get", "post", "delete", "put", "patch"]) {
      if (item[method]) ops.push({ path, method, op: item[method], at: ops.length });
    }
  }
  const rank = (o) => { const i = TASK_ORDER.indexOf(o.op.operationId); return i < 0 ? TASK_ORDER.length + o.at : i; };
  ops.sort((a, b) => rank(a) - rank(b));
  for (const { path, method, op } of ops) {
    const card = operation(path, method, op);
    root.append(card);
    toc.append(el("a", { href: `#${card.id}`, text: `${method.toUpperCase()} ${path}` }));
  }
  root.append(el("h2", { id: "schemas", text: "Schemas" }));
  toc.append(el("a", { href: "#schemas", text: "Schemas" }));
  for (const [name, s] of Object.entries(spec.components?.schemas || {})) {
    root.append(el("section", { class: "op", id: `schema-${name}` }, el("h3", { text: name }), schemaView({ $ref: `#/components/schemas/${name}` })));
  }
  root.dataset.ready = "true";
}

main();
