//! Each object of a scene, checked and added to the geometry: the per-primitive rules (one
//! file a kind), placements baked into vertices or equations, a mesh's runs of materials.

use crate::geometry::{AxisBox, Cone, Plane, Polygon, Polyhedron, Quadric, Sphere};
use crate::math::{Aabb, DVec3, Placement, Rgb, gamma};
use crate::render::world::{Geometry, MAX_PRIMS_PER_KIND, SmoothMesh, Tri};
use crate::scene::desc::*;
use crate::scene::error::SceneError;
use crate::scene::rules::*;
use std::collections::HashMap;
use std::fmt::Display;

mod boxes;
mod cone;
mod mesh;
mod plane;
mod polygon;
mod polyhedron;
mod quadric;
mod sphere;
mod triangle;

use mesh::add_mesh;
pub use polyhedron::MAX_POLYHEDRON_PLANES;

/// Relative tolerance of the planarity and degeneracy rules: input is refused when its
/// defect is above this fraction of its own size (well above f64 rounding, well below any
/// deviation a person would mean).
pub(super) const SHAPE_TOLERANCE: f64 = 1e-9;

pub(super) fn check_count(path: &dyn Display, n: usize) -> R<()> {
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
        // Seen from one side only: a sheet, bounding no medium.
        ObjectDesc::Sphere(s) if s.inside_only => false,
        ObjectDesc::Mesh(m) => {
            // Every undirected edge, packed in a key.
            let edges = || {
                m.triangles.iter().flat_map(|t| {
                    [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])]
                        .map(|(a, b)| (u64::from(a.min(b)) << 32) | u64::from(a.max(b)))
                })
            };
            // An edge met an odd number of times (an open mesh's border: one) leaves the XOR
            // of the keys' hashes nonzero, whatever the others: such a mesh is known open in
            // one pass, without the sort (7% of loading a million-triangle terrain).
            if edges().fold(0, |x, k| x ^ mix(k)) != 0 {
                return false;
            }
            // Closed when each appears exactly twice, sorted (a sort of 3n packed keys is
            // several times faster than counting them in a hash map).
            let mut sorted: Vec<u64> = Vec::with_capacity(m.triangles.len() * 3);
            sorted.extend(edges());
            sorted.sort_unstable();
            !sorted.is_empty() && sorted.chunk_by(|a, b| a == b).all(|run| run.len() == 2)
        }
        _ => true,
    }
}

/// A bijective mix of a key's bits (splitmix64's finalizer): keys that differ in a few bits
/// hash far apart, so that distinct odd-count edges do not cancel in `encloses`' XOR.
fn mix(mut k: u64) -> u64 {
    k = (k ^ (k >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    k = (k ^ (k >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    k ^ (k >> 31)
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
pub(super) fn placed(path: &dyn Display, place: Option<&Placement>, v: DVec3) -> R<DVec3> {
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

pub use polygon::zero_area_polygon;

/// Whether a mesh's triangle of these vertices has no area (collinear or coincident
/// vertices): kept but never hit in a mesh; what a reader may leave out with a warning.
pub fn zero_area_triangle(v: [Vec3; 3]) -> bool {
    let [a, b, c] = v.map(DVec3::from_array);
    degenerate(a, b, c)
}

pub(super) fn degenerate(a: DVec3, b: DVec3, c: DVec3) -> bool {
    let area2 = (b - a).cross(c - a).length();
    let scale = (b - a).length().max((c - a).length()).max((c - b).length());
    !(area2 > SHAPE_TOLERANCE * scale * scale)
}

pub(super) fn bounds(path: &dyn Display, b: &BoundsDesc) -> R<Aabb> {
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

/// Where an object is being added: its number, whether it bounds a volume, the geometry it
/// goes into, the placement baked into it (None: stored as written), and its mesh's parts.
pub(in crate::scene::compile) struct Cx<'g, 'p, 'a> {
    pub id: u32,
    pub closed: bool,
    pub geo: &'g mut Geometry,
    pub place: Option<&'p Placement>,
    pub parts: &'p mut Parts<'a>,
}

/// Object `o` (number `id`, bounding a volume if `closed`) checked at `path` and added to
/// `geo`, moved by `place` where given.
pub(in crate::scene::compile) fn object(
    path: &dyn Display,
    o: &ObjectDesc,
    id: u32,
    closed: bool,
    geo: &mut Geometry,
    place: Option<&Placement>,
    parts: &mut Parts,
) -> R<()> {
    let cx = &mut Cx {
        id,
        closed,
        geo,
        place,
        parts,
    };
    match o {
        ObjectDesc::Sphere(d) => sphere::add(path, d, cx),
        ObjectDesc::Plane(d) => plane::add(path, d, cx),
        ObjectDesc::Quadric(d) => quadric::add(path, d, cx),
        ObjectDesc::Polyhedron(d) => polyhedron::add(path, d, cx),
        ObjectDesc::Box(d) => boxes::add(path, d, cx),
        ObjectDesc::Polygon(d) => polygon::add(path, d, cx),
        ObjectDesc::Cone(d) => cone::add(path, d, cx),
        ObjectDesc::Triangle(d) => triangle::add(path, d, cx),
        ObjectDesc::Mesh(d) => mesh::add(path, d, cx),
    }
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
        // Every edge met an even number of times, but one four times: not closed (the XOR
        // passes it on to the count).
        let doubled = mesh(serde_json::json!([
            [0, 2, 1],
            [0, 1, 3],
            [0, 3, 2],
            [1, 2, 3],
            [0, 2, 1],
            [0, 1, 3],
            [0, 3, 2],
            [1, 2, 3]
        ]));
        assert!(!encloses(&doubled));
        assert!(!encloses(&mesh(serde_json::json!([]))));
    }
}
