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
  if (r.description) box.append(el("div", { class: "schema-doc", text: r.description }));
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
  if (op.description) card.append(el("p", { text: op.description }));
  const params = [...(spec.paths[path].parameters || []), ...(op.parameters || [])].map(resolve);
  if (params.length) {
    const t = el("table", {}, el("tr", {}, ...["parameter", "in", "type", "meaning"].map((h) => el("th", { text: h }))));
    for (const p of params) t.append(el("tr", {}, el("td", { text: p.name + (p.required ? " *" : "") }), el("td", { text: p.in }), el("td", { text: typeOf(p.schema || {}) + (bounds(p.schema || {}) ? `, ${bounds(p.schema)}` : "") }), el("td", { text: p.description || "" })));
    card.append(t);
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
    t.append(el("tr", {}, el("td", { text: status }), el("td", {}, r.description || "", types ? el("span", { class: "hint", text: ` (${types})` }) : null)));
  }
  card.append(t);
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
  root.replaceChildren(el("h2", { text: `${spec.info.title} ${spec.info.version}` }), el("div", { class: "intro", text: spec.info.description || "" }));
  for (const [path, item] of Object.entries(spec.paths)) {
    for (const method of ["get", "post", "delete", "put", "patch"]) {
      if (!item[method]) continue;
      const card = operation(path, method, item[method]);
      root.append(card);
      toc.append(el("a", { href: `#${card.id}`, text: `${method.toUpperCase()} ${path}` }));
    }
  }
  root.append(el("h2", { id: "schemas", text: "Schemas" }));
  toc.append(el("a", { href: "#schemas", text: "Schemas" }));
  for (const [name, s] of Object.entries(spec.components?.schemas || {})) {
    root.append(el("section", { class: "op", id: `schema-${name}` }, el("h3", { text: name }), schemaView({ $ref: `#/components/schemas/${name}` })));
  }
  root.dataset.ready = "true";
}

main();
