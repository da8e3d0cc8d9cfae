//! A convex polyhedron: bounded, of non-zero volume; its vertices found to bound it.

use super::*;

pub(super) fn add(path: &dyn Display, ph: &PolyhedronDesc, cx: &mut Cx) -> R<()> {
    let Cx {
        id, ref mut geo, ..
    } = *cx;
    check_count(path, geo.polyhedra.len())?;
    geo.polyhedra.push((polyhedron(path, ph)?, id));
    Ok(())
}

/// The most half-spaces a polyhedron may have: finding its vertices tries every triple.
pub const MAX_POLYHEDRON_PLANES: usize = 128;

pub(super) fn polyhedron(path: &dyn Display, ph: &PolyhedronDesc) -> R<Polyhedron> {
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
pub(super) fn recession_direction(planes: &[Plane]) -> Option<DVec3> {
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
pub(super) fn vertex_tolerance(scale: f64, p: DVec3) -> f64 {
    SHAPE_TOLERANCE * (scale + p.abs().max_element()) + gamma(8) * p.abs().max_element()
}

pub(super) fn vertices(planes: &[Plane]) -> Vec<DVec3> {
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
