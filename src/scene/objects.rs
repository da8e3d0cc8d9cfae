//! Each object of a scene, checked and added to the geometry: the per-primitive rules
//! (degenerate shapes, bounded polyhedra, simple polygons, closed meshes), placements baked
//! into vertices, and a mesh's runs of materials.

use super::desc::*;
use super::error::SceneError;
use super::rules::*;
use crate::geometry::{AxisBox, Cone, Plane, Polygon, Polyhedron, Quadric, Sphere};
use crate::math::{Aabb, DVec3, Placement, gamma};
use crate::render::world::{Geometry, MAX_PRIMS_PER_KIND, SmoothMesh, Tri};
use std::collections::HashMap;
use std::fmt::Display;

/// Relative tolerance of the planarity and degeneracy rules: input is refused when its
/// defect is above this fraction of its own size (well above f64 rounding, well below any
/// deviation a person would mean).
const SHAPE_TOLERANCE: f64 = 1e-9;

fn check_count(path: &dyn Display, n: usize) -> R<()> {
    if n >= MAX_PRIMS_PER_KIND {
        return Err(SceneError::limit(
            path.to_string(),
            format!(
                "too many primitives of this kind (at most {})",
                MAX_PRIMS_PER_KIND - 1
            ),
        ));
    }
    Ok(())
}

/// Whether the object bounds a volume a ray can be inside of: solids and half-spaces do, a
/// polygon or a lone triangle does not, and a mesh does when it is closed (every edge shared
/// by exactly two of its triangles).
pub(super) fn encloses(o: &ObjectDesc) -> bool {
    match o {
        ObjectDesc::Polygon(_) | ObjectDesc::Triangle(_) | ObjectDesc::Cone(_) => false,
        ObjectDesc::Mesh(m) => {
            // Every undirected edge, sorted: closed when each appears exactly twice (a sort
            // of 3n packed keys is several times faster than counting them in a hash map).
            let mut edges: Vec<u64> = Vec::with_capacity(m.triangles.len() * 3);
            for t in &m.triangles {
                for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                    edges.push((u64::from(a.min(b)) << 32) | u64::from(a.max(b)));
                }
            }
            edges.sort_unstable();
            !edges.is_empty() && edges.chunk_by(|a, b| a == b).all(|run| run.len() == 2)
        }
        _ => true,
    }
}

/// The internal objects a mesh's `groups` make: one per run's material, numbered from `next`.
/// Where the geometry is shared (instances) there are none: the whole mesh takes the
/// object's (or the instance's) material; the groups are still checked.
pub(super) struct Parts<'a> {
    pub next: u32,
    pub made: Vec<u32>,
    pub by_name: &'a HashMap<&'a str, u32>,
    pub keep: bool,
}

impl<'a> Parts<'a> {
    pub fn none(by_name: &'a HashMap<&'a str, u32>) -> Parts<'a> {
        Parts {
            next: 0,
            made: Vec::new(),
            by_name,
            keep: false,
        }
    }
}

/// Map an object's points into world space, refusing a placement that overflows.
fn placed(path: &dyn Display, place: Option<&Placement>, v: DVec3) -> R<DVec3> {
    let Some(pl) = place else { return Ok(v) };
    let w = pl.to_world.transform_point3(v);
    if !w.is_finite() {
        return Err(bad(
            &Field(path, "transform"),
            "places the object beyond the range of f64",
        ));
    }
    Ok(w)
}

pub(super) fn object(
    path: &dyn Display,
    o: &ObjectDesc,
    id: u32,
    closed: bool,
    geo: &mut Geometry,
    place: Option<&Placement>,
    parts: &mut Parts,
) -> R<()> {
    let p = |f| Field(path, f);
    match o {
        ObjectDesc::Sphere(s) => {
            check_count(path, geo.spheres.len())?;
            let center = vec3(&p("center"), s.center)?;
            let radius = positive(&p("radius"), s.radius)?;
            geo.spheres.push((Sphere { center, radius }, id));
        }
        ObjectDesc::Plane(pl) => {
            check_count(path, geo.planes.len())?;
            let n = vec3(&p("normal"), pl.normal)?;
            direction(&p("normal"), pl.normal)?;
            let c = num(&p("offset"), pl.offset)?;
            // n·q + c = 0 with q = A⁻¹w + g: (A⁻ᵀn)·w + (n·g + c) = 0.
            let (n, c) = match place {
                None => (n, c),
                Some(pl) => {
                    let inv = pl.to_object;
                    let (n2, c2) = (
                        inv.matrix3.transpose().mul_vec3(n),
                        n.dot(inv.translation) + c,
                    );
                    if !(n2.is_finite() && c2.is_finite() && n2 != DVec3::ZERO) {
                        return Err(bad(
                            &p("transform"),
                            "places the plane beyond the range of f64",
                        ));
                    }
                    (n2, c2)
                }
            };
            geo.planes.push((Plane::new(n, c), id));
        }
        ObjectDesc::Quadric(q) => {
            check_count(path, geo.quadrics.len())?;
            for (i, k) in q.coefficients.iter().enumerate() {
                num(&Index(&p("coefficients"), i), *k)?;
            }
            if q.coefficients[..9].iter().all(|k| *k == 0.0) {
                return Err(bad(
                    &p("coefficients"),
                    "must have a non-zero quadratic or linear term (A..I all zero)",
                ));
            }
            let b = bounds(&p("bounds"), &q.bounds)?;
            geo.quadrics.push((Quadric::new(q.coefficients, b), id));
        }
        ObjectDesc::Polyhedron(ph) => {
            check_count(path, geo.polyhedra.len())?;
            geo.polyhedra.push((polyhedron(path, ph)?, id));
        }
        ObjectDesc::Box(b) => {
            check_count(path, geo.boxes.len())?;
            let bb = bounds(
                path,
                &BoundsDesc {
                    min: b.min,
                    max: b.max,
                },
            )?;
            geo.boxes.push((AxisBox { bounds: bb }, id));
        }
        ObjectDesc::Polygon(pg) => {
            check_count(path, geo.polygons.len())?;
            let pg = match place {
                None => std::borrow::Cow::Borrowed(pg),
                Some(_) => {
                    let mut moved = pg.clone();
                    for (i, v) in moved.vertices.iter_mut().enumerate() {
                        let x = vec3(&Index(&p("vertices"), i), *v)?;
                        *v = placed(path, place, x)?.to_array();
                    }
                    std::borrow::Cow::Owned(moved)
                }
            };
            geo.polygons.push((polygon(path, &pg)?, id));
        }
        ObjectDesc::Cone(c) => {
            check_count(path, geo.cones.len())?;
            let base = vec3(&p("base"), c.base)?;
            let apex = vec3(&p("apex"), c.apex)?;
            let r0 = non_negative(&p("base_radius"), c.base_radius)?;
            let r1 = non_negative(&p("apex_radius"), c.apex_radius)?;
            if r0 == 0.0 && r1 == 0.0 {
                return Err(bad(path, "base_radius and apex_radius must not both be 0"));
            }
            let h = (apex - base).length();
            if !(h > SHAPE_TOLERANCE * base.abs().max(apex.abs()).max_element()) || !h.is_finite() {
                return Err(bad(
                    &p("apex"),
                    "must differ from base (the cone has no height)",
                ));
            }
            geo.cones.push((Cone::new(base, r0, apex, r1), id));
        }
        ObjectDesc::Triangle(t) => {
            let v = t
                .vertices
                .iter()
                .enumerate()
                .map(|(i, v)| placed(path, place, vec3(&Index(&p("vertices"), i), *v)?))
                .collect::<R<Vec<_>>>()?;
            if degenerate(v[0], v[1], v[2]) {
                return Err(bad(
                    &p("vertices"),
                    "must not be collinear (the triangle has no area)",
                ));
            }
            add_mesh(geo, id, &v, None, &[[0, 1, 2]], false, None, path)?;
        }
        ObjectDesc::Mesh(m) => {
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
            let owners = groups(path, m, id, parts)?;
            add_mesh(
                geo,
                id,
                &pos,
                normals.as_deref(),
                &m.triangles,
                closed,
                owners.as_deref(),
                path,
            )?;
        }
    }
    Ok(())
}

/// The object of each triangle of a mesh with `groups` (None without): a run with a material
/// other than the mesh's is an internal object of its own, one per material.
fn groups(path: &dyn Display, m: &MeshDesc, id: u32, parts: &mut Parts) -> R<Option<Vec<u32>>> {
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

/// Add a mesh's triangles (each of object `owners[i]` when given, else `id`). A closed mesh
/// wound inside out (negative signed volume) is turned outward, so that its volume is the
/// inside whichever way it was wound.
#[allow(clippy::too_many_arguments)]
fn add_mesh(
    geo: &mut Geometry,
    id: u32,
    pos: &[DVec3],
    normals: Option<&[DVec3]>,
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
    let inside_out = closed && signed_volume(pos, tris) < 0.0;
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
fn signed_volume(pos: &[DVec3], tris: &[[u32; 3]]) -> f64 {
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

fn degenerate(a: DVec3, b: DVec3, c: DVec3) -> bool {
    let area2 = (b - a).cross(c - a).length();
    let scale = (b - a).length().max((c - a).length()).max((c - b).length());
    !(area2 > SHAPE_TOLERANCE * scale * scale)
}

fn bounds(path: &dyn Display, b: &BoundsDesc) -> R<Aabb> {
    let min = vec3(&Field(path, "min"), b.min)?;
    let max = vec3(&Field(path, "max"), b.max)?;
    for i in 0..3 {
        if !(min[i] < max[i]) {
            return Err(bad(
                &format!("{path}.max[{i}]"),
                format!(
                    "must be greater than min[{i}] (got {} <= {})",
                    short(max[i]),
                    short(min[i])
                ),
            ));
        }
    }
    Ok(Aabb::new(min, max))
}

/// The most half-spaces a polyhedron may have: finding its vertices tries every triple.
pub const MAX_POLYHEDRON_PLANES: usize = 128;

fn polyhedron(path: &dyn Display, ph: &PolyhedronDesc) -> R<Polyhedron> {
    let n = ph.planes.len();
    if n < 4 {
        return Err(bad(
            &format!("{path}.planes"),
            format!("must have at least 4 half-spaces to be bounded (got {n})"),
        ));
    }
    if n > MAX_POLYHEDRON_PLANES {
        return Err(SceneError::limit(
            format!("{path}.planes"),
            format!("at most {MAX_POLYHEDRON_PLANES} half-spaces are allowed (got {n})"),
        ));
    }
    let mut planes = Vec::with_capacity(n);
    for (i, h) in ph.planes.iter().enumerate() {
        let at = format!("{path}.planes[{i}]");
        let nrm = vec3(&format!("{at}.normal"), h.normal)?;
        direction(&format!("{at}.normal"), h.normal)?;
        let c = num(&format!("{at}.offset"), h.offset)?;
        planes.push(Plane::new(nrm, c));
    }
    if let Some(d) = recession_direction(&planes) {
        return Err(bad(
            &format!("{path}.planes"),
            format!(
                "must bound a finite solid: it is unbounded towards [{:.3}, {:.3}, {:.3}]",
                d.x, d.y, d.z
            ),
        ));
    }
    let verts = vertices(&planes);
    if verts.is_empty() {
        return Err(bad(
            &format!("{path}.planes"),
            "must enclose a non-empty solid (the half-spaces do not intersect)",
        ));
    }
    // A polyhedron of zero volume (x <= 0 and x >= 0, say) has an implicit equality: one of
    // its planes holds every vertex. A ray would enter it and never find the way out. The
    // tolerance is relative to the offsets themselves (no floor of 1 as in the solve), so a
    // tiny solid is not taken for a flat one.
    let offsets = planes.iter().map(|p| p.c.abs()).fold(0.0, f64::max);
    if let Some(i) = planes.iter().position(|pl| {
        verts
            .iter()
            .all(|&v| (pl.n.dot(v) + pl.c).abs() <= vertex_tolerance(offsets, v))
    }) {
        return Err(bad(
            &format!("{path}.planes"),
            format!(
                "must enclose a solid of non-zero volume: every vertex lies on planes[{i}] (it \
                 is flat)"
            ),
        ));
    }
    let b = Aabb::from_points(verts.iter().copied());
    let scale = b
        .min
        .abs()
        .max(b.max.abs())
        .max_element()
        .max(b.extent().max_element());
    // Vertices come from 3×3 solves with a tolerance: pad by that tolerance and more, as the
    // box only has to be conservative.
    let pad = DVec3::splat(scale * SHAPE_TOLERANCE * 16.0);
    Ok(Polyhedron {
        planes,
        bounds: b.padded(pad),
    })
}

/// A direction d ≠ 0 with nᵢ·d <= 0 for every plane (the polyhedron is unbounded along it),
/// or None. The cone {d : N d <= 0} is non-trivial iff the normals do not span R³ or some
/// edge direction ±(nᵢ × nⱼ) satisfies every constraint.
fn recession_direction(planes: &[Plane]) -> Option<DVec3> {
    let n = planes.len();
    let mut best_rank_vec: Option<DVec3> = None;
    let mut spans = false;
    for i in 0..n {
        for j in i + 1..n {
            let e = planes[i].n.cross(planes[j].n);
            if e.length() <= SHAPE_TOLERANCE {
                continue;
            }
            best_rank_vec.get_or_insert(e);
            if planes.iter().any(|p| p.n.dot(e).abs() > SHAPE_TOLERANCE) {
                spans = true;
            }
            let e = e.normalize();
            for d in [e, -e] {
                if planes.iter().all(|p| p.n.dot(d) <= SHAPE_TOLERANCE) {
                    return Some(d);
                }
            }
        }
    }
    if !spans {
        // All normals in one plane (or all parallel): unbounded along its normal.
        return Some(match best_rank_vec {
            Some(e) => e.normalize(),
            None => crate::math::orthogonal(planes[0].n).normalize(),
        });
    }
    None
}

/// How far from a plane a solved vertex p may lie and still be on it: the solve's tolerance
/// at the scale of the offsets and of p, and the rounding of evaluating n·p + c.
fn vertex_tolerance(scale: f64, p: DVec3) -> f64 {
    SHAPE_TOLERANCE * (scale + p.abs().max_element()) + gamma(8) * p.abs().max_element()
}

fn vertices(planes: &[Plane]) -> Vec<DVec3> {
    let n = planes.len();
    let scale = planes.iter().map(|p| p.c.abs()).fold(1.0, f64::max);
    let mut out = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            let nij = planes[i].n.cross(planes[j].n);
            for k in j + 1..n {
                let det = planes[k].n.dot(nij);
                if det.abs() <= SHAPE_TOLERANCE {
                    continue;
                }
                let (a, b, c) = (planes[i], planes[j], planes[k]);
                let p = (b.n.cross(c.n) * -a.c + c.n.cross(a.n) * -b.c + nij * -c.c) / det;
                let tol = vertex_tolerance(scale, p);
                if planes.iter().all(|pl| pl.n.dot(p) + pl.c <= tol) {
                    out.push(p);
                }
            }
        }
    }
    out
}

fn polygon(path: &dyn Display, pg: &PolygonDesc) -> R<Polygon> {
    let vp = format!("{path}.vertices");
    if pg.vertices.len() < 3 {
        return Err(bad(
            &vp,
            format!("must have at least 3 vertices (got {})", pg.vertices.len()),
        ));
    }
    let v = pg
        .vertices
        .iter()
        .enumerate()
        .map(|(i, x)| vec3(&format!("{vp}[{i}]"), *x))
        .collect::<R<Vec<_>>>()?;
    let nrm = crate::geometry::newell_normal(&v);
    let b = Aabb::from_points(v.iter().copied());
    let size = b.extent().max_element();
    if !(nrm.length() > SHAPE_TOLERANCE * size * size) {
        // Zero net area: collinear, or a figure-eight whose lobes cancel. Tell them apart with
        // the plane of any non-collinear corner.
        let corner = (0..v.len())
            .map(|i| (v[(i + 1) % v.len()] - v[i]).cross(v[(i + 2) % v.len()] - v[i]))
            .max_by(|a, b| a.length().total_cmp(&b.length()));
        if let Some(n) = corner.filter(|n| n.length() > SHAPE_TOLERANCE * size * size)
            && let Some((i, j)) = self_intersection(Polygon::new(&v, n.normalize()).vertices_2d())
        {
            return Err(bad(
                &vp,
                format!("must form a simple polygon: edges {i} and {j} cross"),
            ));
        }
        return Err(bad(
            &vp,
            "must enclose a non-zero area (the vertices are collinear or coincide)",
        ));
    }
    let n = nrm.normalize();
    let c = crate::geometry::centroid(&v);
    for (i, x) in v.iter().enumerate() {
        let off = (*x - c).dot(n);
        if off.abs() > SHAPE_TOLERANCE * size.max(f64::MIN_POSITIVE) * 1e3 {
            return Err(bad(
                &format!("{vp}[{i}]"),
                format!("must lie in the polygon's plane (it is {off:.3e} off it)"),
            ));
        }
    }
    let poly = Polygon::new(&v, n);
    if let Some((i, j)) = self_intersection(poly.vertices_2d()) {
        return Err(bad(
            &vp,
            format!("must form a simple polygon: edges {i} and {j} cross"),
        ));
    }
    Ok(Polygon::canonical(&v))
}

/// Two non-adjacent edges of the closed 2-D polyline that touch or cross, if any.
fn self_intersection(p: &[[f64; 2]]) -> Option<(usize, usize)> {
    let n = p.len();
    let orient = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| {
        (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    };
    for i in 0..n {
        let (a, b) = (p[i], p[(i + 1) % n]);
        for j in i + 1..n {
            if j == i || (j + 1) % n == i || (i + 1) % n == j {
                continue;
            }
            let (c, d) = (p[j], p[(j + 1) % n]);
            let (o1, o2) = (orient(a, b, c), orient(a, b, d));
            let (o3, o4) = (orient(c, d, a), orient(c, d, b));
            if (o1 > 0.0) != (o2 > 0.0)
                && (o3 > 0.0) != (o4 > 0.0)
                && o1 != 0.0
                && o2 != 0.0
                && o3 != 0.0
                && o4 != 0.0
            {
                return Some((i, j));
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mesh(triangles: serde_json::Value) -> ObjectDesc {
        serde_json::from_value(serde_json::json!({
            "type": "mesh",
            "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]],
            "triangles": triangles,
            "material": "m"
        }))
        .unwrap()
    }

    #[test]
    fn closed_meshes_enclose_and_open_ones_do_not() {
        let tetrahedron = mesh(serde_json::json!([
            [0, 2, 1],
            [0, 1, 3],
            [0, 3, 2],
            [1, 2, 3]
        ]));
        assert!(encloses(&tetrahedron));
        let open = mesh(serde_json::json!([[0, 2, 1], [0, 1, 3], [0, 3, 2]]));
        assert!(!encloses(&open));
        assert!(!encloses(&mesh(serde_json::json!([[0, 1, 2]]))));
    }
}
