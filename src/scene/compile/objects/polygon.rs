//! A planar, simple polygon, placed by moving its vertices.

use super::*;

pub(super) fn add(path: &dyn Display, pg: &PolygonDesc, cx: &mut Cx) -> R<()> {
    let Cx {
        id,
        ref mut geo,
        place,
        ..
    } = *cx;
    let p = |f| Field(path, f);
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
    Ok(())
}

pub(super) fn polygon(path: &dyn Display, pg: &PolygonDesc) -> R<Polygon> {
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
    let nrm = match area(&v) {
        Area::Some(nrm) => nrm,
        Area::Crossed(i, j) => {
            return Err(bad(
                &vp,
                format!("must form a simple polygon: edges {i} and {j} cross"),
            ));
        }
        Area::None => {
            return Err(bad(
                &vp,
                "must enclose a non-zero area (the vertices are collinear or coincide)",
            ));
        }
    };
    let b = Aabb::from_points(v.iter().copied());
    let size = b.extent().max_element();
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

/// A polygon's area as the rules judge it.
enum Area {
    /// Its Newell normal (twice the vector area), of a length above the tolerance.
    Some(DVec3),
    /// None: the vertices are collinear or coincide.
    None,
    /// Zero net area from edges `i` and `j` crossing (a figure-eight whose lobes cancel).
    Crossed(usize, usize),
}

fn area(v: &[DVec3]) -> Area {
    let nrm = crate::geometry::newell_normal(v);
    let size = Aabb::from_points(v.iter().copied()).extent().max_element();
    if nrm.length() > SHAPE_TOLERANCE * size * size {
        return Area::Some(nrm);
    }
    // Zero net area: collinear, or a figure-eight whose lobes cancel. Tell them apart with
    // the plane of any non-collinear corner.
    let corner = (0..v.len())
        .map(|i| (v[(i + 1) % v.len()] - v[i]).cross(v[(i + 2) % v.len()] - v[i]))
        .max_by(|a, b| a.length().total_cmp(&b.length()));
    if let Some(n) = corner.filter(|n| n.length() > SHAPE_TOLERANCE * size * size)
        && let Some((i, j)) = self_intersection(Polygon::new(v, n.normalize()).vertices_2d())
    {
        return Area::Crossed(i, j);
    }
    Area::None
}

/// Whether a polygon of these vertices (at least 3) would be refused for enclosing no area
/// (collinear or coincident vertices): what a reader of a format that writes such polygons
/// (NFF) skips with a warning. Vertices beyond the scene's bound on coordinates are left to
/// the rule that refuses them.
pub fn zero_area_polygon(vertices: &[Vec3]) -> bool {
    let v: Vec<DVec3> = vertices.iter().map(|&x| DVec3::from_array(x)).collect();
    v.len() >= 3
        && v.iter().all(|x| x.abs().max_element() <= MAX_MAGNITUDE)
        && matches!(area(&v), Area::None)
}

/// Two non-adjacent edges of the closed 2-D polyline that touch or cross, if any.
pub(super) fn self_intersection(p: &[[f64; 2]]) -> Option<(usize, usize)> {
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
