//! Property tests: each intersector against an independent reference (a different formula
//! or a brute-force decomposition) on random rays. Near-ambiguous cases — where the reference
//! itself is within its tolerance of the decision (tangent rays, points on an edge) — are
//! skipped; everywhere else: the same hit within a relative 1e-9 of the distance, no hit
//! missed, no hit invented.

use proptest::prelude::*;
use raytree::accel::Bvh;
use raytree::geometry::{AxisBox, Plane, Polygon, Polyhedron, Quadric, Sphere, intersect_triangle};
use raytree::math::{Aabb, DVec3, Ray};

const REL: f64 = 1e-9;

fn vec3(r: std::ops::Range<f64>) -> impl Strategy<Value = DVec3> {
    (r.clone(), r.clone(), r).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}
fn unit() -> impl Strategy<Value = DVec3> {
    vec3(-1.0..1.0)
        .prop_filter("non-zero", |v| v.length() > 0.1)
        .prop_map(|v| v.normalize())
}
fn same_t(a: f64, b: f64) -> bool {
    (a - b).abs() <= REL * a.abs().max(b.abs()).max(1.0)
}

/// The sphere by the geometric method: project the centre on the ray.
fn sphere_reference(c: DVec3, r: f64, ray: &Ray) -> Option<(f64, f64)> {
    let oc = c - ray.origin;
    let tca = oc.dot(ray.dir);
    let d2 = (oc - ray.dir * tca).length_squared();
    let margin = r * r - d2;
    if margin.abs() < 1e-6 * r * r {
        return None; // nearly tangent: ambiguous
    }
    if margin < 0.0 {
        return Some((f64::NAN, f64::NAN));
    }
    let thc = margin.sqrt();
    Some((tca - thc, tca + thc))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn sphere_matches_the_geometric_reference(c in vec3(-10.0..10.0), r in 0.01f64..5.0, o in vec3(-20.0..20.0), d in unit()) {
        let ray = Ray::new(o, d);
        let s = Sphere { center: c, radius: r };
        let got = s.intersect(&ray, f64::INFINITY).map(|h| h.t);
        if let Some((t0, t1)) = sphere_reference(c, r, &ray) {
            let want = [t0, t1].into_iter().find(|t| *t > 1e-6 * (1.0 + o.length()));
            match (got, want) {
                (Some(g), Some(w)) => prop_assert!(same_t(g, w), "{g} vs {w}"),
                (None, None) => {}
                (Some(g), None) => prop_assert!(g.abs() < 1e-6 * (1.0 + o.length()), "invented hit at {g}"),
                (None, Some(w)) => prop_assert!(false, "missed hit at {w}"),
            }
        }
        if let Some(t) = got {
            let surf = s.surface(&ray, t);
            prop_assert!(((surf.p - c).length() - r).abs() <= surf.p_err.length() + 1e-15 * (c.length() + r));
        }
    }

    #[test]
    fn quadric_sphere_matches_the_sphere(c in vec3(-5.0..5.0), r in 0.1f64..3.0, o in vec3(-20.0..20.0), d in unit()) {
        let k = [1.0, 1.0, 1.0, 0.0, 0.0, 0.0, -2.0 * c.x, -2.0 * c.y, -2.0 * c.z, c.length_squared() - r * r];
        let q = Quadric::new(k, Aabb::new(c - r * 1.01, c + r * 1.01));
        let ray = Ray::new(o, d);
        if sphere_reference(c, r, &ray).is_none() {
            return Ok(());
        }
        let s = Sphere { center: c, radius: r };
        let a = q.intersect(&ray, f64::INFINITY).map(|h| h.t);
        let b = s.intersect(&ray, f64::INFINITY).map(|h| h.t);
        let near = |t: Option<f64>| t.is_some_and(|t| t < 1e-6 * (1.0 + o.length()));
        if near(a) || near(b) {
            return Ok(());
        }
        match (a, b) {
            (Some(x), Some(y)) => prop_assert!((x - y).abs() <= 1e-7 * (1.0 + x.abs()), "{x} vs {y}"),
            (None, None) => {}
            _ => prop_assert!(false, "{a:?} vs {b:?}"),
        }
    }

    #[test]
    fn triangle_matches_moller_trumbore(v0 in vec3(-5.0..5.0), v1 in vec3(-5.0..5.0), v2 in vec3(-5.0..5.0), o in vec3(-10.0..10.0), d in unit()) {
        let e1 = v1 - v0;
        let e2 = v2 - v0;
        prop_assume!(e1.cross(e2).length() > 1e-2);
        let ray = Ray::new(o, d);
        let p = d.cross(e2);
        let det = e1.dot(p);
        prop_assume!(det.abs() > 1e-6);
        let s = o - v0;
        let u = s.dot(p) / det;
        let q = s.cross(e1);
        let v = d.dot(q) / det;
        let t = e2.dot(q) / det;
        let m = 1e-7;
        let got = intersect_triangle(&ray, v0, v1, v2, f64::INFINITY).map(|h| h.t);
        let inside = u > m && v > m && u + v < 1.0 - m && t > m;
        let outside = u < -m || v < -m || u + v > 1.0 + m || t < -m;
        if inside {
            prop_assert!(got.is_some_and(|g| same_t(g, t)), "missed: {got:?} vs {t}");
        } else if outside {
            prop_assert!(got.is_none(), "invented: {got:?}");
        }
    }

    #[test]
    fn box_matches_the_same_box_as_six_half_spaces(lo in vec3(-5.0..0.0), size in vec3(0.1..5.0), o in vec3(-10.0..10.0), d in unit()) {
        let b = AxisBox { bounds: Aabb::new(lo, lo + size) };
        let planes = vec![
            Plane::new(DVec3::X, -(lo.x + size.x)), Plane::new(-DVec3::X, lo.x),
            Plane::new(DVec3::Y, -(lo.y + size.y)), Plane::new(-DVec3::Y, lo.y),
            Plane::new(DVec3::Z, -(lo.z + size.z)), Plane::new(-DVec3::Z, lo.z),
        ];
        let p = Polyhedron { planes, bounds: b.bounds };
        let ray = Ray::new(o, d);
        let (x, y) = (b.intersect(&ray, f64::INFINITY).map(|h| h.t), p.intersect(&ray, f64::INFINITY).map(|h| h.t));
        match (x, y) {
            (Some(x), Some(y)) => prop_assert!(same_t(x, y), "{x} vs {y}"),
            (None, None) => {}
            // Through an edge the two may decide differently only within rounding of it.
            (Some(t), None) | (None, Some(t)) => {
                let q = ray.at(t);
                let edge = (0..3).filter(|&i| (q[i] - lo[i]).abs() < 1e-9 || (q[i] - lo[i] - size[i]).abs() < 1e-9).count();
                prop_assert!(edge >= 2, "{x:?} vs {y:?} at {q}");
            }
        }
    }

    #[test]
    fn polyhedron_matches_brute_force_over_its_faces(n in prop::collection::vec(unit(), 8..16), o in vec3(-6.0..6.0), d in unit()) {
        // Half-spaces tangent to the unit sphere, plus a cube to keep it bounded.
        let mut planes: Vec<Plane> = n.iter().map(|n| Plane::new(*n, -1.0)).collect();
        for a in [DVec3::X, DVec3::Y, DVec3::Z] {
            planes.push(Plane::new(a, -1.5));
            planes.push(Plane::new(-a, -1.5));
        }
        let poly = Polyhedron { planes: planes.clone(), bounds: Aabb::new(DVec3::splat(-1.5), DVec3::splat(1.5)) };
        let ray = Ray::new(o, d);
        let got = poly.intersect(&ray, f64::INFINITY).map(|h| h.t);
        // Brute force: every plane crossing whose point is inside all the other half-spaces.
        let m = 1e-7;
        let mut want: Option<f64> = None;
        let mut ambiguous = false;
        for (i, pl) in planes.iter().enumerate() {
            let dn = d.dot(pl.n);
            if dn.abs() < 1e-9 { continue; }
            let t = -(o.dot(pl.n) + pl.c) / dn;
            if t <= m { ambiguous |= t > -m; continue; }
            let q = ray.at(t);
            let worst = planes.iter().enumerate().filter(|(j, _)| *j != i).map(|(_, p)| q.dot(p.n) + p.c).fold(f64::NEG_INFINITY, f64::max);
            if worst.abs() < m { ambiguous = true; }
            if worst < 0.0 && want.is_none_or(|w| t < w) { want = Some(t); }
        }
        if !ambiguous {
            match (got, want) {
                (Some(g), Some(w)) => prop_assert!(same_t(g, w), "{g} vs {w}"),
                (None, None) => {}
                _ => prop_assert!(false, "{got:?} vs {want:?}"),
            }
        }
    }

    #[test]
    fn convex_polygon_matches_its_two_triangles(x in 0.5f64..3.0, y in 0.5f64..3.0, o in vec3(-5.0..5.0), d in unit()) {
        let v = [DVec3::new(0.0, 0.0, 0.0), DVec3::new(x, 0.0, 0.2), DVec3::new(x, y, 0.4), DVec3::new(0.0, y, 0.2)];
        let n = (v[1] - v[0]).cross(v[3] - v[0]).normalize();
        let poly = Polygon::new(&v, n);
        let ray = Ray::new(o, d);
        let a = intersect_triangle(&ray, v[0], v[1], v[2], f64::INFINITY);
        let b = intersect_triangle(&ray, v[0], v[2], v[3], f64::INFINITY);
        let tri = a.or(b).map(|h| h.t);
        let got = poly.intersect(&ray, f64::INFINITY).map(|h| h.t);
        match (got, tri) {
            (Some(g), Some(w)) => prop_assert!(same_t(g, w), "{g} vs {w}"),
            (None, None) => {}
            (Some(t), None) | (None, Some(t)) => {
                // Only on the outline, within rounding.
                let q = ray.at(t);
                let on_edge = [(v[0], v[1]), (v[1], v[2]), (v[2], v[3]), (v[3], v[0])].iter().any(|(a, b)| {
                    let e = *b - *a;
                    (q - *a).cross(e).length() / e.length() < 1e-7
                });
                prop_assert!(on_edge, "{got:?} vs {tri:?}");
            }
        }
    }

    #[test]
    fn bvh_closest_hit_equals_brute_force(seed in 0u64..10_000, n in 1usize..300) {
        let mut rng = raytree::math::Rng::for_pixel(seed, 0, 0);
        let mut p = || DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64());
        let tris: Vec<[DVec3; 3]> = (0..n).map(|_| { let c = p() * 20.0 - 10.0; [c, c + p() - 0.5, c + p() - 0.5] }).collect();
        let bounds: Vec<Aabb> = tris.iter().map(|t| Aabb::from_points(t.iter().copied())).collect();
        let (bvh, order) = Bvh::build(&bounds);
        let tris: Vec<[DVec3; 3]> = order.iter().map(|&i| tris[i as usize]).collect();
        for _ in 0..50 {
            let o = p() * 30.0 - 15.0;
            let d = (p() - 0.5).normalize();
            let ray = Ray::new(o, d);
            let brute = tris.iter().filter_map(|t| intersect_triangle(&ray, t[0], t[1], t[2], f64::INFINITY)).map(|h| h.t).fold(f64::INFINITY, f64::min);
            let fast = bvh.closest(&ray, f64::INFINITY, |i, tm| { let t = &tris[i as usize]; intersect_triangle(&ray, t[0], t[1], t[2], tm).map(|h| h.t) });
            prop_assert_eq!(brute, fast);
        }
    }
}
