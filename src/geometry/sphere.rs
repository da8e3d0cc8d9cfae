use super::{LocalHit, Surface};
use crate::math::{Aabb, DVec3, Ray, gamma};

/// 1 + 8u, u the unit roundoff (see `Sphere::intersect`).
const CLEAR_MISS: f64 = 1.0 + 4.0 * f64::EPSILON;

#[derive(Clone, Copy, Debug)]
pub struct Sphere {
    pub center: DVec3,
    pub radius: f64,
}

impl Sphere {
    pub fn bounds(&self) -> Aabb {
        let r = DVec3::splat(self.radius);
        Aabb::new(self.center - r, self.center + r).padded(self.center.abs() * gamma(1))
    }

    /// Ray Tracing Gems ch. 7: the discriminant from the ray's closest approach to the centre
    /// (r² − |l|² factored as (r − |l|)(r + |l|)), and the near root from c/q, so neither
    /// tiny far spheres nor huge near ones lose their digits.
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_max: f64) -> Option<LocalHit> {
        let f = ray.origin - self.center;
        let b = -f.dot(ray.dir);
        let l = f + ray.dir * b;
        let ll2 = l.length_squared();
        // A clear miss without the square root: below, ll = fl(√ll2) and the test is ll > r.
        // If ll2 > fl(fl(r²)·(1 + 8u)) ≥ r²(1 − u)²(1 + 8u) > r²(1 + u)², then √ll2 > r(1 + u),
        // beyond the midpoint from r to the next double (at most 2u·r above it), so the
        // rounded root exceeds r too: this never refuses a ray the full test takes.
        if ll2 > self.radius * self.radius * CLEAR_MISS {
            return None;
        }
        // Leaving the sphere, or moving away from it: the closest approach is behind the
        // origin (b < 0) and the origin not inside (|f| ≥ r). Then, below, q = b − √disc < 0
        // and c = (|f| − r)(|f| + r) ≥ 0, so both roots c/q and q are ≤ 0 and the full test
        // refuses the ray too; refused here without two roots and a division. Every shadow
        // feeler and reflected ray meets this first, at the surface it leaves.
        let len = f.length();
        if b < 0.0 && len >= self.radius {
            return None;
        }
        let ll = ll2.sqrt();
        let disc = (self.radius - ll) * (self.radius + ll);
        if disc < 0.0 {
            return None;
        }
        let c = (len - self.radius) * (len + self.radius);
        let q = b + disc.sqrt().copysign(b);
        let (t0, t1) = if q == 0.0 { (0.0, 0.0) } else { (c / q, q) };
        let (near, far) = if t0 <= t1 { (t0, t1) } else { (t1, t0) };
        if near > 0.0 && near < t_max {
            Some(LocalHit::at(near))
        } else if far > 0.0 && far < t_max {
            Some(LocalHit::at(far))
        } else {
            None
        }
    }

    /// The hit point re-projected onto the sphere: its error is then γ₅·|p − c| (pbrt-v4),
    /// plus one rounding for adding the centre back.
    ///
    /// The point relative to the centre is built from the ray's closest approach `l` and
    /// the half chord, as in `intersect`, not as origin − centre + t·dir: from far away
    /// (|origin − centre| ≫ radius) those terms cancel to the origin's rounding, which can
    /// exceed the radius and even leave exactly zero, whose direction is NaN.
    pub fn surface(&self, ray: &Ray, t: f64) -> Surface {
        let f = ray.origin - self.center;
        let b = -f.dot(ray.dir);
        let l = f + ray.dir * b;
        let ll = l.length();
        let half = ((self.radius - ll) * (self.radius + ll)).max(0.0).sqrt();
        let side = if t <= b { -1.0 } else { 1.0 };
        let local = l + ray.dir * (side * half);
        let len = local.length();
        // Both parts underflow only for a radius near the smallest f64: take the point
        // facing the ray.
        let local = if len > 0.0 && len.is_finite() {
            local * (self.radius / len)
        } else {
            ray.dir * (side * self.radius)
        };
        let p = self.center + local;
        let p_err = local.abs() * gamma(5) + p.abs() * gamma(1);
        Surface::flat(p, p_err, local / self.radius)
    }
}

shape!(Sphere, convex: true, bounds: method, surface of t);

#[cfg(test)]
mod tests {
    use super::*;

    fn unit() -> Sphere {
        Sphere {
            center: DVec3::ZERO,
            radius: 1.0,
        }
    }

    #[test]
    fn ray_from_outside_hits_the_near_side() {
        let r = Ray::new(DVec3::new(0.0, 0.0, -5.0), DVec3::Z);
        assert_eq!(unit().intersect(&r, f64::INFINITY).unwrap().t, 4.0);
    }

    #[test]
    fn ray_from_inside_hits_the_far_side() {
        let r = Ray::new(DVec3::ZERO, DVec3::X);
        let h = unit().intersect(&r, f64::INFINITY).unwrap();
        assert!((h.t - 1.0).abs() < 1e-15);
        let s = unit().surface(&r, h.t);
        assert!(s.n.dot(r.dir) > 0.0);
    }

    #[test]
    fn ray_missing_and_ray_pointing_away_do_not_hit() {
        let miss = Ray::new(DVec3::new(0.0, 2.0, -5.0), DVec3::Z);
        let away = Ray::new(DVec3::new(0.0, 0.0, -5.0), -DVec3::Z);
        assert!(unit().intersect(&miss, f64::INFINITY).is_none());
        assert!(unit().intersect(&away, f64::INFINITY).is_none());
    }

    #[test]
    fn tangent_ray_touches_at_one_point() {
        let r = Ray::new(DVec3::new(0.0, 1.0, -5.0), DVec3::Z);
        let h = unit().intersect(&r, f64::INFINITY).unwrap();
        assert!((h.t - 5.0).abs() < 1e-7);
    }

    #[test]
    fn t_max_cuts_off_hits() {
        let r = Ray::new(DVec3::new(0.0, 0.0, -5.0), DVec3::Z);
        assert!(unit().intersect(&r, 3.9).is_none());
    }

    #[test]
    fn a_small_sphere_hit_from_very_far_has_a_unit_normal() {
        // From 1.8e19 away the origin's rounding (~2e3) dwarfs the radius: the old
        // origin + t·dir − centre could cancel to zero and give a NaN normal.
        let s = Sphere {
            center: DVec3::new(0.0, 1.0, 0.0),
            radius: 0.9,
        };
        for k in 0..200 {
            let a = k as f64 * 0.0314;
            let o = DVec3::new(a.cos(), 0.3 * a.sin(), a.sin()) * 1.8446744073709552e19;
            let r = Ray::new(o, (s.center - o).normalize());
            if let Some(h) = s.intersect(&r, f64::INFINITY) {
                let surf = s.surface(&r, h.t);
                assert!((surf.n.length() - 1.0).abs() < 1e-12, "{:?}", surf.n);
                assert!(((surf.p - s.center).length() - s.radius).abs() <= surf.p_err.length());
            }
        }
    }

    #[test]
    fn tiny_sphere_far_away_is_hit_accurately() {
        let s = Sphere {
            center: DVec3::new(1e6, 1e6, 1e6),
            radius: 1e-4,
        };
        let o = DVec3::new(1e6, 1e6, 1e6 - 10.0);
        let r = Ray::new(o, DVec3::Z);
        let h = s.intersect(&r, f64::INFINITY).unwrap();
        assert!((h.t - (10.0 - 1e-4)).abs() < 1e-9);
        let surf = s.surface(&r, h.t);
        assert!(((surf.p - s.center).length() - 1e-4).abs() <= surf.p_err.length());
    }

    /// The test without the clear-miss shortcut, as it was before it.
    fn full_test(s: &Sphere, ray: &Ray, t_max: f64) -> Option<f64> {
        let f = ray.origin - s.center;
        let b = -f.dot(ray.dir);
        let l = f + ray.dir * b;
        let ll = l.length();
        let disc = (s.radius - ll) * (s.radius + ll);
        if disc < 0.0 {
            return None;
        }
        let c = (f.length() - s.radius) * (f.length() + s.radius);
        let q = b + disc.sqrt().copysign(b);
        let (t0, t1) = if q == 0.0 { (0.0, 0.0) } else { (c / q, q) };
        let (near, far) = if t0 <= t1 { (t0, t1) } else { (t1, t0) };
        [near, far].into_iter().find(|&t| t > 0.0 && t < t_max)
    }

    /// For 20 000 random spheres at each scale from 1e-80 to 1e80, the ray `aim` makes for
    /// sphere number i (from `unit_random`'s draws): the verdict and the distance must be the
    /// full test's, bit for bit, and both verdicts must occur often enough to cover the
    /// boundary between them.
    fn agrees_with_full_test(
        seed: u64,
        mut aim: impl FnMut(&Sphere, usize, &mut dyn FnMut() -> f64) -> Ray,
    ) {
        let mut state = seed;
        let mut unit_random = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut hits, mut misses) = (0, 0);
        for scale in [1e-80, 1e-3, 1.0, 0.7, 3.0, 1e5, 1e80] {
            for i in 0..20_000 {
                let r = scale * (0.5 + unit_random());
                let s = Sphere {
                    center: DVec3::new(unit_random(), unit_random(), unit_random()) * scale,
                    radius: r,
                };
                let ray = aim(&s, i, &mut unit_random);
                let got = s.intersect(&ray, f64::INFINITY).map(|h| h.t);
                let want = full_test(&s, &ray, f64::INFINITY);
                assert_eq!(
                    got.map(f64::to_bits),
                    want.map(f64::to_bits),
                    "{s:?} {ray:?}"
                );
                if want.is_some() {
                    hits += 1
                } else {
                    misses += 1
                }
            }
        }
        assert!(
            hits > 10_000 && misses > 10_000,
            "{hits} hits, {misses} misses"
        );
    }

    #[test]
    fn the_clear_miss_shortcut_refuses_no_ray_the_full_test_takes() {
        // Rays grazing the silhouette within a few ulps.
        agrees_with_full_test(0x2545_f491_4f6c_dd1d, |s, _, unit_random| {
            let dir = DVec3::new(unit_random() - 0.5, unit_random() - 0.5, 1.0).normalize();
            let side = dir.any_orthonormal_vector();
            let ulps = (unit_random() * 32.0).floor() - 16.0;
            let reach = s.radius * (1.0 + ulps * f64::EPSILON);
            Ray::new(s.center + side * reach - dir * (4.0 * s.radius), dir)
        });
    }

    #[test]
    fn rays_leaving_or_moving_away_are_refused_as_the_full_test_refuses_them() {
        // Origins on the surface (within a few ulps of the radius, inside and out) and a
        // little off it, directions all round: leaving, entering, grazing.
        agrees_with_full_test(0x9e37_79b9_7f4a_7c15, |s, i, unit_random| {
            let mut v = [0.0; 6];
            v.iter_mut().for_each(|x| *x = unit_random() - 0.5);
            let n = DVec3::new(v[0], v[1], v[2]).normalize();
            let ulps = (unit_random() * 32.0).floor() - 16.0;
            let off = match i % 4 {
                0 => 1.0 + ulps * f64::EPSILON,
                1 => 1.0 + unit_random() * 1e-6,
                2 => 1.0 - unit_random() * 1e-6,
                _ => 1.0 + 2.0 * unit_random(),
            };
            let origin = s.center + n * (s.radius * off);
            let dir = (DVec3::new(v[3], v[4], v[5]) + n * (unit_random() - 0.5)).normalize();
            Ray::new(origin, dir)
        });
    }
}
