use super::{LocalHit, Surface};
use crate::math::{DVec3, Ray, gamma};

/// Watertight ray–triangle test (Woop, Benthin & Wald, JCGT 2013). The vertices are moved into
/// a frame where the ray is the +z axis, and the three 2-D edge functions are evaluated
/// there. An edge shared by two triangles gives exactly negated values in both (the same
/// products, subtracted in the other order), so a ray through a shared edge or vertex can
/// never slip between them. Barycentrics of v0, v1, v2 are returned in `uv` (b1, b2).
#[inline]
pub fn intersect_triangle(
    ray: &Ray,
    v0: DVec3,
    v1: DVec3,
    v2: DVec3,
    t_max: f64,
) -> Option<LocalHit> {
    // One body per axis permutation, so that the permuted coordinates are plain fields (the
    // ray's permutation is the same for every triangle it meets: the branch is predicted).
    match ray.perm {
        [1, 2, 0] => permuted::<1, 2, 0>(ray, v0, v1, v2, t_max),
        [2, 1, 0] => permuted::<2, 1, 0>(ray, v0, v1, v2, t_max),
        [2, 0, 1] => permuted::<2, 0, 1>(ray, v0, v1, v2, t_max),
        [0, 2, 1] => permuted::<0, 2, 1>(ray, v0, v1, v2, t_max),
        [0, 1, 2] => permuted::<0, 1, 2>(ray, v0, v1, v2, t_max),
        _ => permuted::<1, 0, 2>(ray, v0, v1, v2, t_max),
    }
}

#[inline(always)]
fn permuted<const KX: usize, const KY: usize, const KZ: usize>(
    ray: &Ray,
    v0: DVec3,
    v1: DVec3,
    v2: DVec3,
    t_max: f64,
) -> Option<LocalHit> {
    let s = ray.shear;
    let (a, b, c) = (v0 - ray.origin, v1 - ray.origin, v2 - ray.origin);
    let (ax, ay) = (a[KX] - s.x * a[KZ], a[KY] - s.y * a[KZ]);
    let (bx, by) = (b[KX] - s.x * b[KZ], b[KY] - s.y * b[KZ]);
    let (cx, cy) = (c[KX] - s.x * c[KZ], c[KY] - s.y * c[KZ]);
    let u = cx * by - cy * bx;
    let v = ax * cy - ay * cx;
    let w = bx * ay - by * ax;
    // The signs combined without short-circuits: one branch, where six made by an incoherent
    // ray's triangles went either way (a quarter of them mispredicted, by valgrind's model).
    let negative = (u < 0.0) | (v < 0.0) | (w < 0.0);
    let positive = (u > 0.0) | (v > 0.0) | (w > 0.0);
    if negative & positive {
        return None;
    }
    let det = u + v + w;
    if det == 0.0 {
        return None;
    }
    let t_scaled = s.z * (u * a[KZ] + v * b[KZ] + w * c[KZ]);
    let t = t_scaled / det;
    if !(t > 0.0 && t < t_max) {
        return None;
    }
    // t itself carries rounding error, of the order of the sheared coordinates' magnitude
    // times u: a ray leaving this very triangle (its origin one ulp off the plane, as
    // `offset_origin` puts it when the plane is axis-aligned and the hit point exact) can
    // find it again at a t of 1e-16. Only a t above its own error bound is a hit. The bound
    // follows pbrt-v4's for this test (Pharr, Jakob & Humphreys, 4th ed., 6.5.3): errors of
    // the translated and sheared x, y (γ₅), of z (γ₄ here: translate, then the product with
    // Sz after the sum), through the edge functions and the sum for t.
    let max_z = a[KZ].abs().max(b[KZ].abs()).max(c[KZ].abs()) * s.z.abs();
    let max_x = ax.abs().max(bx.abs()).max(cx.abs());
    let max_y = ay.abs().max(by.abs()).max(cy.abs());
    let dz = gamma(4) * max_z;
    let dx = gamma(5) * (max_x + max_z);
    let dy = gamma(5) * (max_y + max_z);
    let de = 2.0 * (gamma(2) * max_x * max_y + dy * max_x + dx * max_y);
    let max_e = u.abs().max(v.abs()).max(w.abs());
    let dt = 3.0 * (gamma(3) * max_e * max_z + de * max_z + dz * max_e) / det.abs();
    if !(t > dt) {
        return None;
    }
    let inv = 1.0 / det;
    Some(LocalHit {
        t,
        face: 0,
        inner: 0,
        uv: [v * inv, w * inv],
    })
}

/// The hit point from the barycentrics (not from o + t·d): its error is bounded by
/// γ₇·Σ|bᵢ·vᵢ| (pbrt-v4). `n` follows the winding (the right-hand normal of `v`, reversed
/// when `flipped`), turned to agree with the interpolated shading normal when vertex normals
/// are given.
#[inline(always)]
pub fn triangle_surface(
    v: [DVec3; 3],
    uv: [f64; 2],
    normals: Option<[DVec3; 3]>,
    flipped: bool,
) -> Surface {
    let b0 = 1.0 - uv[0] - uv[1];
    let (t0, t1, t2) = (v[0] * b0, v[1] * uv[0], v[2] * uv[1]);
    let p = t0 + t1 + t2;
    let p_err = (t0.abs() + t1.abs() + t2.abs()) * gamma(7);
    let mut n = (v[1] - v[0]).cross(v[2] - v[0]).normalize();
    if flipped {
        n = -n;
    }
    let ns = match normals {
        Some(nv) => {
            let ns = (nv[0] * b0 + nv[1] * uv[0] + nv[2] * uv[1]).normalize_or_zero();
            if ns == DVec3::ZERO {
                n
            } else {
                if ns.dot(n) < 0.0 {
                    n = -n;
                }
                ns
            }
        }
        None => n,
    };
    Surface { p, p_err, n, ns }
}

#[cfg(test)]
mod tests {
    use super::*;

    const V: [DVec3; 3] = [
        DVec3::new(0.0, 0.0, 0.0),
        DVec3::new(1.0, 0.0, 0.0),
        DVec3::new(0.0, 1.0, 0.0),
    ];

    fn down(x: f64, y: f64) -> Ray {
        Ray::new(DVec3::new(x, y, 3.0), -DVec3::Z)
    }

    #[test]
    fn ray_through_the_interior_hits_with_barycentrics() {
        let h = intersect_triangle(&down(0.25, 0.25), V[0], V[1], V[2], f64::INFINITY).unwrap();
        assert_eq!(h.t, 3.0);
        assert_eq!(h.uv, [0.25, 0.25]);
        let s = triangle_surface(V, h.uv, None, false);
        assert_eq!(s.n, DVec3::Z);
        assert!((s.p - DVec3::new(0.25, 0.25, 0.0)).length() < 1e-15);
    }

    #[test]
    fn a_ray_made_without_the_shear_meets_no_triangle() {
        // Rays through the interior from all round, each hitting with its shear and missing
        // without it: a scene whose rays are made so must have no triangles of its own.
        let mut hits = 0;
        for i in 0..2000 {
            let a = i as f64 * 0.618_033_988_749_895;
            let target = DVec3::new(0.1 + 0.3 * a.fract(), 0.1 + 0.3 * (a * 7.0).fract(), 0.0);
            let from = DVec3::new(a.cos() * 3.0, a.sin() * 2.0, (a * 3.0).cos() * 4.0 + 0.5);
            let dir = (target - from).normalize();
            let full = Ray::new(from, dir);
            let bare = Ray::without_shear(from, dir);
            hits += intersect_triangle(&full, V[0], V[1], V[2], f64::INFINITY).is_some() as u32;
            assert!(intersect_triangle(&bare, V[0], V[1], V[2], f64::INFINITY).is_none());
            assert_eq!(
                (bare.origin, bare.dir, bare.inv_dir),
                (full.origin, full.dir, full.inv_dir)
            );
        }
        assert!(hits > 1900, "{hits}");
    }

    #[test]
    fn ray_outside_misses() {
        assert!(intersect_triangle(&down(0.8, 0.8), V[0], V[1], V[2], f64::INFINITY).is_none());
    }

    #[test]
    fn ray_parallel_to_the_plane_misses() {
        let r = Ray::new(DVec3::new(-1.0, 0.2, 0.0), DVec3::X);
        assert!(intersect_triangle(&r, V[0], V[1], V[2], f64::INFINITY).is_none());
    }

    #[test]
    fn ray_through_a_shared_edge_hits_at_least_one_of_two_triangles() {
        let q = DVec3::new(1.0, 1.0, 0.0);
        for i in 0..100 {
            let x = i as f64 / 100.0 + 0.003;
            let r = down(x, 1.0 - x);
            let a = intersect_triangle(&r, V[0], V[1], V[2], f64::INFINITY).is_some();
            let b = intersect_triangle(&r, V[1], q, V[2], f64::INFINITY).is_some();
            assert!(a || b, "leak at x = {x}");
        }
    }

    #[test]
    fn ray_from_the_back_hits_too() {
        let r = Ray::new(DVec3::new(0.2, 0.2, -1.0), DVec3::Z);
        assert_eq!(
            intersect_triangle(&r, V[0], V[1], V[2], f64::INFINITY)
                .unwrap()
                .t,
            1.0
        );
    }
}
