// Scene text the explorer reads for itself: NFF (the Standard Procedural Databases' format)
// into scene v1, only to draw it (the server reads NFF for the render, and its reading is
// the one that counts), and an inline OBJ mesh's vertices and faces, for its wireframe.

/// True when `text` is NFF rather than scene v1 JSON (which starts with `{`).
export const isNff = (text) => /^\s*[a-z#]/i.test(text) && !/^\s*\{/.test(text);

/// NFF → scene v1, as the server reads it: one object per `s`, `p`, `pp` and `c` in file
/// order (so object indices match the ray tree's), materials `f0`, `f1`, ... per `f` line.
/// Throws an Error with `line` and `column` where the text does not read.
export function readNff(text) {
  const toks = [];
  text.split("\n").forEach((l, i) => {
    const hash = l.indexOf("#"), body = hash >= 0 ? l.slice(0, hash) : l;
    for (const m of body.matchAll(/\S+/g)) toks.push({ t: m[0], line: i + 1, column: m.index + 1 });
  });
  let at = 0;
  const fail = (msg, k = at) => {
    const tok = toks[Math.min(k, toks.length - 1)] || { line: 1, column: 1 };
    throw Object.assign(new Error(`line ${tok.line}, column ${tok.column}: ${msg}`), { line: tok.line, column: tok.column });
  };
  const next = (what) => { if (at >= toks.length) fail(`the file ends where ${what} belongs`); return toks[at++].t; };
  const num = (what) => { const v = Number(next(what)); if (!Number.isFinite(v)) fail(`${what}: not a number`, at - 1); return v; };
  const vec = (what) => [num(what), num(what), num(what)];
  const word = (w) => { if (next(w) !== w) fail(`expected \`${w}\``, at - 1); };
  const numberFollows = () => at < toks.length && Number.isFinite(Number(toks[at].t));
  const scene = { camera: null, render: {}, background: [0, 0, 0], ambient: [0, 0, 0], lights: [], materials: {}, objects: [] };
  let material = null;
  const need = () => { if (!material) fail("an object before any `f` line"); return material; };
  while (at < toks.length) {
    const e = next("an entity");
    if (e === "v") {
      word("from"); const eye = vec("from"); word("at"); const look = vec("at"); word("up"); const up = vec("up");
      word("angle"); const fov = num("angle"); word("hither"); num("hither"); word("resolution");
      scene.camera = { eye, look_at: look, up, fov_y: fov, width: num("width"), height: num("height") };
    } else if (e === "b") scene.background = vec("the background colour");
    else if (e === "l") scene.lights.push({ type: "point", position: vec("the light's position"), color: numberFollows() ? vec("the light's colour") : [1, 1, 1] });
    else if (e === "f") {
      const color = vec("the fill colour"), kd = num("Kd"), ks = num("Ks"), shine = num("Shine"), t = num("T"), ior = num("ior");
      material = `f${Object.keys(scene.materials).length}`;
      scene.materials[material] = { color, ambient: 0, diffuse: kd, specular: ks, shininess: shine, transmission: t, ior };
    } else if (e === "s") { const m = need(); scene.objects.push({ type: "sphere", center: vec("centre"), radius: num("radius"), material: m }); }
    else if (e === "p") {
      const m = need(), n = num("vertex count"), vertices = [];
      for (let i = 0; i < n; i++) vertices.push(vec("a vertex"));
      scene.objects.push({ type: "polygon", vertices, material: m });
    } else if (e === "pp") {
      const m = need(), n = num("vertex count"), positions = [], normals = [];
      for (let i = 0; i < n; i++) { positions.push(vec("a vertex")); normals.push(vec("a normal")); }
      const triangles = [];
      for (let i = 1; i + 1 < n; i++) triangles.push([0, i, i + 1]);
      scene.objects.push({ type: "mesh", positions, normals, triangles, material: m });
    } else if (e === "c") {
      const m = need();
      scene.objects.push({ type: "cone", base: vec("base"), base_radius: num("base radius"), apex: vec("apex"), apex_radius: num("apex radius"), material: m });
    } else fail(`unknown entity \`${e}\` (NFF has v, b, l, f, s, p, pp, c)`, at - 1);
  }
  if (!scene.camera) fail("no viewpoint: an NFF scene needs a `v` block", 0);
  return scene;
}

/// An OBJ text's vertices and faces (fanned into triangles), for drawing only.
export function readObj(text) {
  const positions = [], triangles = [];
  for (const line of text.split("\n")) {
    const w = line.trim().split(/\s+/);
    if (w[0] === "v") positions.push([Number(w[1]), Number(w[2]), Number(w[3])]);
    else if (w[0] === "f") {
      const idx = w.slice(1).map((s) => { const k = parseInt(s, 10); return k < 0 ? positions.length + k : k - 1; });
      for (let i = 1; i + 1 < idx.length; i++) triangles.push([idx[0], idx[i], idx[i + 1]]);
    }
  }
  return { positions, triangles };
}

/// A copy of scene v1 JSON text at 1/`f` of its resolution, one sample a pixel: the coarse
/// pass shown while the full render runs.
export function coarseJson(scene, f) {
  const s = structuredClone(scene);
  s.camera.width = Math.max(1, Math.round(scene.camera.width / f));
  s.camera.height = Math.max(1, Math.round(scene.camera.height / f));
  s.render = { ...(s.render || {}), samples: 1 };
  delete s.render.adaptive;
  delete s.render.max_rays;
  return s;
}
