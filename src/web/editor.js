// The scene editor: CodeMirror 6 (vendored: codemirror.min.js) with JSON highlighting,
// folding, line numbers, error markers at a line and column or at the JSON path a server
// error names; NFF text is edited as plain text. Scenes are laid out compactly: short
// arrays and objects on one line, long lists of numbers packed.

import {
  EditorView, EditorState, EditorSelection, Compartment, keymap, lineNumbers, highlightActiveLine,
  highlightActiveLineGutter, drawSelection, highlightSpecialChars, dropCursor, defaultKeymap, history,
  historyKeymap, foldGutter, foldKeymap, indentOnInput, bracketMatching, syntaxHighlighting,
  HighlightStyle, searchKeymap, highlightSelectionMatches, lintGutter, setDiagnostics, lintKeymap, json, tags,
} from "./codemirror.min.js";

let WIDTH = 64;

function inline(v) {
  if (Array.isArray(v)) return `[${v.map(inline).join(", ")}]`;
  if (v && typeof v === "object") {
    const e = Object.entries(v);
    return e.length ? `{${e.map(([k, x]) => `${JSON.stringify(k)}: ${inline(x)}`).join(", ")}}` : "{}";
  }
  return JSON.stringify(v);
}

const scalarish = (v) => v === null || typeof v !== "object" || (Array.isArray(v) && v.every((x) => x === null || typeof x !== "object"));

/// Scene JSON laid out to be read: what fits in a line stays on one; a long array of numbers
/// or of short number arrays (a mesh's positions) is packed several to a line.
export function formatScene(v, indent = "", width = null) {
  if (width) WIDTH = width;
  const one = inline(v);
  if (indent.length + one.length <= WIDTH) return one;
  const inner = indent + "  ";
  const pack = (items, open, close) => {
    const lines = [];
    let line = "";
    for (const x of items) {
      if (line && inner.length + line.length + x.length + 2 > WIDTH) { lines.push(line); line = ""; }
      line += (line ? " " : "") + x + ",";
    }
    if (line) lines.push(line);
    lines[lines.length - 1] = lines[lines.length - 1].replace(/,$/, "");
    return `${open}\n${lines.map((l) => inner + l).join("\n")}\n${indent}${close}`;
  };
  if (Array.isArray(v)) {
    if (v.every(scalarish)) return pack(v.map(inline), "[", "]");
    return `[\n${v.map((x) => inner + formatScene(x, inner)).join(",\n")}\n${indent}]`;
  }
  // An object of numbers, strings and short arrays (a camera, a material): several a line.
  if (v && typeof v === "object" && Object.values(v).every(scalarish)) {
    return pack(Object.entries(v).map(([k, x]) => `${JSON.stringify(k)}: ${inline(x)}`), "{", "}");
  }
  if (v && typeof v === "object") {
    return `{\n${Object.entries(v).map(([k, x]) => `${inner}${JSON.stringify(k)}: ${formatScene(x, inner + " ".repeat(0))}`).join(",\n")}\n${indent}}`;
  }
  return one;
}

const highlight = HighlightStyle.define([
  { tag: tags.propertyName, color: "#8ecbff" },
  { tag: tags.string, color: "#a5e075" },
  { tag: tags.number, color: "#f5b86a" },
  { tag: [tags.bool, tags.null], color: "#ff9ac1" },
  { tag: [tags.brace, tags.squareBracket, tags.separator, tags.punctuation], color: "#aab1c2" },
]);

const theme = EditorView.theme({
  "&": { color: "#e6e8ee", backgroundColor: "#111318", fontSize: "12px", height: "100%" },
  ".cm-content": { fontFamily: "ui-monospace, SFMono-Regular, Menlo, monospace", caretColor: "#fff" },
  ".cm-scroller": { fontFamily: "ui-monospace, SFMono-Regular, Menlo, monospace", lineHeight: "1.4" },
  ".cm-gutters": { backgroundColor: "#171a20", color: "#9aa1b2", borderRight: "1px solid #343946" },
  ".cm-activeLine": { backgroundColor: "#1b1f27" },
  ".cm-activeLineGutter": { backgroundColor: "#222733", color: "#e6e8ee" },
  "&.cm-focused .cm-selectionBackground, .cm-selectionBackground, ::selection": { backgroundColor: "#2f4a6e !important" },
  ".cm-cursor": { borderLeftColor: "#fff" },
  ".cm-foldPlaceholder": { backgroundColor: "#2a2f3b", color: "#e6e8ee", border: "none" },
  ".cm-tooltip": { backgroundColor: "#1e2128", color: "#e6e8ee", border: "1px solid #343946" },
  ".cm-diagnostic-error": { borderLeft: "4px solid #ff7b72" },
  ".cm-lintRange-error": { backgroundColor: "#ff7b7233" },
  ".cm-panels": { backgroundColor: "#1e2128", color: "#e6e8ee" },
}, { dark: true });

export class SceneEditor {
  /// `parent`: the element the editor fills; `onChange(text)` after each edit.
  constructor(host, { onChange, label, describedBy }) {
    this.lang = new Compartment(); this.undo = new Compartment();
    this.silent = false; this.nff = false;
    // In a shadow root of its own: CodeMirror's styles are then constructed style sheets, which
    // the page's content security policy (style-src 'self', no inline styles) allows.
    const shadow = host.attachShadow({ mode: "open" });
    const sheet = new CSSStyleSheet();
    sheet.replaceSync(":host { display: block; } .wrap { height: 100%; } .cm-editor { height: 100%; } .cm-editor.cm-focused { outline: 2px solid #6cb6ff; outline-offset: -2px; }");
    shadow.adoptedStyleSheets = [sheet];
    const parent = document.createElement("div");
    parent.className = "wrap";
    shadow.append(parent);
    this.view = new EditorView({
      parent, root: shadow,
      state: EditorState.create({ doc: "", extensions: [...(this.base = [
          lineNumbers(), foldGutter({ markerDOM: (open) => { const s = document.createElement("span"); s.textContent = open ? "▾" : "▸"; s.setAttribute("aria-hidden", "true"); return s; } }),
          lintGutter(), highlightActiveLineGutter(), highlightSpecialChars(), drawSelection(), dropCursor(),
          indentOnInput(), bracketMatching(), highlightActiveLine(), highlightSelectionMatches(),
          syntaxHighlighting(highlight), theme, EditorView.lineWrapping,
          keymap.of([...defaultKeymap, ...historyKeymap, ...foldKeymap, ...searchKeymap, ...lintKeymap]),
          EditorView.contentAttributes.of({ "aria-label": label, tabindex: "0", ...(describedBy ? { "aria-describedby": describedBy } : {}) }),
          EditorView.updateListener.of((u) => { if (u.docChanged && !this.silent) onChange?.(this.text); }),
        ]), this.lang.of(json()), this.undo.of(history())] }),
    });
  }

  get text() { return this.view.state.doc.toString(); }

  /// Replace the whole text (a new scene: its own undo history); NFF is edited as plain text.
  set(text, { nff = false } = {}) {
    this.silent = true;
    this.nff = nff;
    // One edit of the view, not a new state: a new state redraws the whole editor. The undo
    // history is dropped with this edit and started afresh after it.
    const st = this.view.state;
    this.view.dispatch({
      changes: { from: 0, to: st.doc.length, insert: text }, selection: { anchor: 0 },
      effects: [this.lang.reconfigure(nff ? [] : json()), this.undo.reconfigure([]),
        ...[].concat(setDiagnostics(st, []).effects), EditorView.scrollIntoView(0)],
    });
    this.view.dispatch({ effects: this.undo.reconfigure(history()) });
    this.silent = false;
  }

  /// Replace the whole text as one edit (undoable).
  replace(text) {
    this.view.dispatch({ changes: { from: 0, to: this.view.state.doc.length, insert: text } });
  }

  setNff(nff) {
    if (this.nff === nff) return;
    this.nff = nff;
    this.view.dispatch({ effects: this.lang.reconfigure(nff ? [] : json()) });
  }

  /// Error markers: [{from, to, message}] (offsets in the text).
  mark(errors) {
    const len = this.view.state.doc.length;
    const diags = errors.map((e) => {
      const from = Math.max(0, Math.min(len, e.from)), to = Math.max(from, Math.min(len, e.to ?? e.from + 1));
      return { from, to: to === from && to < len ? to + 1 : to, severity: "error", message: e.message };
    });
    this.view.dispatch(setDiagnostics(this.view.state, diags));
  }

  /// Offset → {line, column}, both from 1.
  lineCol(pos) {
    const l = this.view.state.doc.lineAt(Math.max(0, Math.min(pos, this.view.state.doc.length)));
    return { line: l.number, column: pos - l.from + 1 };
  }

  /// {line, column} (from 1) → offset.
  offset(line, column) {
    const doc = this.view.state.doc, l = doc.line(Math.max(1, Math.min(line, doc.lines)));
    return Math.min(l.to, l.from + Math.max(0, column - 1));
  }

  /// Select [from, to), scroll it to the middle of the editor and focus it.
  reveal(from, to = from) {
    const len = this.view.state.doc.length;
    from = Math.max(0, Math.min(from, len)); to = Math.max(from, Math.min(to, len));
    this.view.dispatch({ selection: EditorSelection.single(from, to), effects: EditorView.scrollIntoView(from, { y: "center" }) });
    this.view.focus();
    this.view.dom.scrollIntoView({ block: "nearest" });
  }

  focus() { this.view.focus(); }

  /// How many characters a line of the editor holds without wrapping (at least 24).
  columns() {
    const gutters = this.view.dom.querySelector(".cm-gutters")?.offsetWidth ?? 40;
    const w = this.view.scrollDOM.clientWidth - gutters - 12;
    return Math.max(24, Math.floor(w / (this.view.defaultCharacterWidth || 7.2)));
  }
}
