//! A triangle mesh: its indices checked, its normals carried by the inverse transpose, its
//! groups of materials made objects of their own, a closed one turned outward.

use super::*;

/// A mesh's rules in the order they are checked (positions, indices, areas, normals, groups),
/// each naming its path.
pub(super) fn add(path: &dyn Display, m: &MeshDesc, cx: &mut Cx) -> R<()> {
    let Cx {
        id,
        closed,
        ref mut geo,
        place,
        ref mut parts,
    } = *cx;
    let p = |f| Field(path, f);
    if m.obj.is_some() || m.file.is_some() {
        let field = if m.obj.is_some() { "obj" } else { "file" };
        return Err(bad(
            &p(field),
            "a mesh source must be read before the scene is compiled (scene::assets)",
        ));
    }
    if m.positions.is_empty() {
        return Err(bad(&p("positions"), "must have at least 3 positions"));
    }
    if m.triangles.is_empty() {
        return Err(bad(&p("triangles"), "must have at least one triangle"));
    }
    let pos = m
        .positions
        .iter()
        .enumerate()
        .map(|(i, v)| vec3(&Index(&p("positions"), i), *v))
        .collect::<R<Vec<_>>>()?;
    let pos = match place {
        None => pos,
        Some(_) => pos
            .into_iter()
            .map(|v| placed(path, place, v))
            .collect::<R<Vec<_>>>()?,
    };
    for (i, t) in m.triangles.iter().enumerate() {
        for (k, &ix) in t.iter().enumerate() {
            if ix as usize >= pos.len() {
                return Err(bad(
                    &format!("{}[{i}][{k}]", p("triangles")),
                    format!(
                        "index {ix} out of range (the mesh has {} positions)",
                        pos.len()
                    ),
                ));
            }
        }
    }
    // Zero-area triangles are allowed (generated meshes have them), not a mesh of
    // nothing else: it could never be hit.
    if m.triangles.iter().all(|t| {
        let [a, b, c] = t.map(|k| pos[k as usize]);
        degenerate(a, b, c)
    }) {
        return Err(bad(
            &p("triangles"),
            "must have a triangle with a non-zero area (all are collinear or coincide)",
        ));
    }
    let normals = match &m.normals {
        None => None,
        Some(ns) => {
            if ns.len() != pos.len() {
                return Err(bad(
                    &p("normals"),
                    format!(
                        "must have one normal per position ({} positions, got {})",
                        pos.len(),
                        ns.len()
                    ),
                ));
            }
            Some(
                ns.iter()
                    .enumerate()
                    .map(|(i, n)| {
                        let n = direction(&Index(&p("normals"), i), *n)?;
                        Ok(place.map_or(n, |pl| pl.normal_to_world(n)))
                    })
                    .collect::<R<Vec<_>>>()?,
            )
        }
    };
    let colors = match &m.colors {
        None => None,
        Some(cs) => {
            if cs.len() != pos.len() {
                return Err(bad(
                    &p("colors"),
                    format!(
                        "must have one colour per position ({} positions, got {})",
                        pos.len(),
                        cs.len()
                    ),
                ));
            }
            Some(
                cs.iter()
                    .enumerate()
                    .map(|(i, c)| reflectance(&Index(&p("colors"), i), *c))
                    .collect::<R<Vec<_>>>()?,
            )
        }
    };
    let owners = groups(path, m, id, parts)?;
    add_mesh(
        geo,
        id,
        &pos,
        (normals.as_deref(), colors.as_deref()),
        &m.triangles,
        closed,
        owners.as_deref(),
        path,
    )?;
    Ok(())
}

/// The object of each triangle of a mesh with `groups` (None without): a run with a material
/// other than the mesh's is an internal object of its own, one per material.
pub(super) fn groups(
    path: &dyn Display,
    m: &MeshDesc,
    id: u32,
    parts: &mut Parts,
) -> R<Option<Vec<u32>>> {
    if m.groups.is_empty() {
        return Ok(None);
    }
    let mut part_of: HashMap<u32, u32> = HashMap::new();
    let mut owners = vec![id; m.triangles.len()];
    let mut last_first = None;
    for (j, g) in m.groups.iter().enumerate() {
        let gp = format!("{path}.groups[{j}]");
        if g.first as usize >= m.triangles.len() || last_first.is_some_and(|f| g.first < f) {
            return Err(bad(
                &format!("{gp}.first"),
                format!(
                    "must be a triangle index (below {}) no smaller than the run before's",
                    m.triangles.len()
                ),
            ));
        }
        last_first = Some(g.first);
        let Some(&mat) = parts.by_name.get(g.material.as_str()) else {
            return Err(bad(
                &format!("{gp}.material"),
                format!("no material named {:?}", g.material),
            ));
        };
        if !parts.keep {
            continue;
        }
        let owner = *part_of.entry(mat).or_insert_with(|| {
            parts.made.push(mat);
            parts.next + parts.made.len() as u32 - 1
        });
        let end = m.groups.get(j + 1).map_or(m.triangles.len(), |n| {
            (n.first as usize).min(m.triangles.len())
        });
        for o in owners.iter_mut().take(end).skip(g.first as usize) {
            *o = owner;
        }
    }
    Ok(parts.keep.then_some(owners))
}

/// Add a mesh's triangles (each of object `owners[i]` when given, else `id`), with its
/// vertex normals and colours where it has them. A closed mesh
/// wound inside out (negative signed volume) is turned outward, so that its volume is the
/// inside whichever way it was wound.
#[allow(clippy::too_many_arguments)]
pub(super) fn add_mesh(
    geo: &mut Geometry,
    id: u32,
    pos: &[DVec3],
    (normals, colors): (Option<&[DVec3]>, Option<&[Rgb]>),
    tris: &[[u32; 3]],
    closed: bool,
    owners: Option<&[u32]>,
    path: &dyn Display,
) -> R<()> {
    let base = geo.positions.len();
    if base + pos.len() > u32::MAX as usize || geo.tris.len() + tris.len() >= MAX_PRIMS_PER_KIND {
        return Err(SceneError::limit(
            path.to_string(),
            "too many vertices or triangles in the scene",
        ));
    }
    geo.positions.extend_from_slice(pos);
    // Parts share the mesh's vertices (and normals): they are numbered as the mesh's.
    let mut ids: Vec<u32> = owners.map_or_else(Vec::new, |o| o.to_vec());
    ids.push(id);
    ids.sort_unstable();
    ids.dedup();
    for &o in &ids {
        if o != id {
            geo.set_vertex_owner(o, id);
        }
    }
    if let Some(n) = normals {
        for &o in &ids {
            if geo.smooth.len() <= o as usize {
                geo.smooth.resize(o as usize + 1, None);
            }
            geo.smooth[o as usize] = Some(SmoothMesh {
                vertex_base: base as u32,
                normal_base: geo.normals.len() as u32,
            });
        }
        geo.normals.extend_from_slice(n);
    }
    if let Some(c) = colors {
        for &o in &ids {
            if geo.colored.len() <= o as usize {
                geo.colored.resize(o as usize + 1, None);
            }
            geo.colored[o as usize] = Some(SmoothMesh {
                vertex_base: base as u32,
                normal_base: geo.colors.len() as u32,
            });
        }
        geo.colors.extend_from_slice(c);
    }
    let inside_out = closed && signed_volume(pos, tris) < 0.0;
    // Reserved, not grown by doubling (which holds the old and the new list at once).
    geo.tris.reserve(tris.len());
    geo.tri_info.reserve(tris.len());
    for (i, t) in tris.iter().enumerate() {
        // Zero-area triangles are kept (a generated mesh may have them) but can never be hit:
        // the watertight test's determinant is zero for them.
        let object = owners.map_or(id, |o| o[i]);
        let tri = Tri::new(t.map(|k| k + base as u32), &geo.positions, object, i as u32);
        let tri = if inside_out { tri.reversed() } else { tri };
        geo.tris.push(tri.v);
        geo.tri_info.push(tri.info);
    }
    Ok(())
}

/// Six times the signed volume of a closed mesh (positive when wound outward), on positions
/// scaled to at most 1 so that the triple products cannot overflow (only the sign is used).
pub(super) fn signed_volume(pos: &[DVec3], tris: &[[u32; 3]]) -> f64 {
    let scale = pos
        .iter()
        .map(|p| p.abs().max_element())
        .fold(0.0, f64::max);
    if !(scale > 0.0) {
        return 0.0;
    }
    let c = crate::geometry::centroid(pos) / scale;
    tris.iter()
        .map(|t| {
            let [a, b, d] = t.map(|k| pos[k as usize] / scale - c);
            a.dot(b.cross(d))
        })
        .sum()
}
