use super::{LocalHit, Surface, solve_quadratic};
use crate::math::{Aabb, DVec3, Ray, gamma};

/// A x² + B y² + C z² + D xy + E xz + F yz + G x + H y + I z + J = 0 (POV-Ray's order), clipped
/// to `bounds`. The coefficients are stored translated to the centre of the bounds so that a
/// quadric far from the origin is evaluated in small local coordinates.
#[derive(Clone, Copy, Debug)]
pub struct Quadric {
    pub k: [f64; 10],
    pub bounds: Aabb,
    pub center: DVec3,
    /// Seen from inside only (NFF's negative radii, on a sphere or a cone): a ray meets the
    /// surface only where it leaves the inside (where the polynomial is negative).
    pub inside_only: bool,
}

impl Quadric {
    pub fn new(k: [f64; 10], bounds: Aabb) -> Self {
        let m = bounds.centroid();
        let [a, b, c, d, e, f, g, h, i, _] = k;
        let mut t = k;
        t[6] = g + 2.0 * a * m.x + d * m.y + e * m.z;
        t[7] = h + 2.0 * b * m.y + d * m.x + f * m.z;
        t[8] = i + 2.0 * c * m.z + e * m.x + f * m.y;
        t[9] = eval(&k, m);
        Quadric {
            k: t,
            bounds,
            center: m,
            inside_only: false,
        }
    }

    /// A sphere of `radius` seen from inside only, as a quadric: its coefficients taken
    /// about its own centre (no cancellation for a sphere far from the origin), clipped to a
    /// box twice its size (the root search alone is clipped: its surface lies well inside).
    pub fn inside_sphere(center: DVec3, radius: f64) -> Self {
        let side = DVec3::splat(2.0 * radius);
        Quadric {
            k: [
                1.0,
                1.0,
                1.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                -radius * radius,
            ],
            bounds: Aabb::new(center - side, center + side),
            center,
            inside_only: true,
        }
    }

    /// The nearest root with t in (0, t_max) that lies inside the bounds: a ray may enter the
    /// box, cross the surface twice, leave.
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_max: f64) -> Option<LocalHit> {
        if self.inside_only {
            return self.intersect_leaving(ray, t_max);
        }
        let r = self.roots(ray, t_max)?;
        for s in [r.s0, r.s1] {
            let t = r.t_in + s;
            if t > 0.0 && t < t_max && t >= r.t_in && t <= r.t_out {
                return Some(LocalHit::at(t));
            }
        }
        None
    }

    /// The nearest hit where the ray leaves the quadric's inside (where the polynomial is
    /// negative) for its outside: the only side of a surface seen from inside alone. The
    /// polynomial along the ray, a s² + b s + c, rises through a root it leaves by: 2 a s + b
    /// > 0 there. Out of line: `intersect`'s common path stays as small as it was.
    #[inline(never)]
    fn intersect_leaving(&self, ray: &Ray, t_max: f64) -> Option<LocalHit> {
        let r = self.roots(ray, t_max)?;
        for s in [r.s0, r.s1] {
            let t = r.t_in + s;
            if t > 0.0 && t < t_max && t >= r.t_in && t <= r.t_out && 2.0 * r.a * s + r.b > 0.0 {
                return Some(LocalHit::at(t));
            }
        }
        None
    }

    /// The ray's span in the bounds and the roots of the quadric along it, solved from the
    /// ray's entry into the bounds (small coordinates, no cancellation against a far origin).
    #[inline(always)]
    fn roots(&self, ray: &Ray, t_max: f64) -> Option<Roots> {
        let (t_in, t_out) = self.bounds.intersect(ray, 0.0, t_max)?;
        let o = ray.origin + ray.dir * t_in - self.center;
        let d = ray.dir;
        let [ka, kb, kc, kd, ke, kf, kg, kh, ki, _] = self.k;
        let a = ka * d.x * d.x
            + kb * d.y * d.y
            + kc * d.z * d.z
            + kd * d.x * d.y
            + ke * d.x * d.z
            + kf * d.y * d.z;
        let b = 2.0 * (ka * o.x * d.x + kb * o.y * d.y + kc * o.z * d.z)
            + kd * (o.x * d.y + o.y * d.x)
            + ke * (o.x * d.z + o.z * d.x)
            + kf * (o.y * d.z + o.z * d.y)
            + kg * d.x
            + kh * d.y
            + ki * d.z;
        let c = eval(&self.k, o);
        let (s0, s1) = solve_quadratic(a, b, c)?;
        Some(Roots {
            t_in,
            t_out,
            s0,
            s1,
            a,
            b,
        })
    }

    /// One Newton step puts the point on the surface to rounding; the remaining distance is
    /// bounded to first order by (|f(p)| + ε_f) / |∇f(p)| with ε_f = γ₈ · (f with all terms
    /// taken absolute), the rounding bound of evaluating f's at most 8 chained operations.
    pub fn surface(&self, ray: &Ray, t: f64) -> Surface {
        let mut q = ray.at(t) - self.center;
        let g = self.gradient(q);
        let gg = g.length_squared();
        if gg > 0.0 && gg.is_finite() {
            q -= g * (eval(&self.k, q) / gg);
        }
        let g = self.gradient(q);
        let glen = g.length();
        let p = q + self.center;
        let abs_k = self.k.map(f64::abs);
        let eps_f = gamma(8) * eval(&abs_k, q.abs());
        let (n, dist) = if glen > 0.0 && glen.is_finite() {
            (g / glen, (eval(&self.k, q).abs() + eps_f) / glen)
        } else {
            // A singular point (a cone's apex): no normal; face the ray and use the
            // coordinate rounding alone.
            (-ray.dir, 0.0)
        };
        Surface::flat(
            p,
            DVec3::splat(dist) + p.abs() * gamma(2) + q.abs() * gamma(1),
            n,
        )
    }

    fn gradient(&self, q: DVec3) -> DVec3 {
        let [a, b, c, d, e, f, g, h, i, _] = self.k;
        DVec3::new(
            2.0 * a * q.x + d * q.y + e * q.z + g,
            2.0 * b * q.y + d * q.x + f * q.z + h,
            2.0 * c * q.z + e * q.x + f * q.y + i,
        )
    }
}

/// A ray's span [t_in, t_out] in a quadric's bounds, the roots s0 <= s1 of a s² + b s + c
/// along it counted from t_in.
struct Roots {
    t_in: f64,
    t_out: f64,
    s0: f64,
    s1: f64,
    a: f64,
    b: f64,
}

#[inline]
fn eval(k: &[f64; 10], p: DVec3) -> f64 {
    let [a, b, c, d, e, f, g, h, i, j] = *k;
    p.x * (a * p.x + d * p.y + e * p.z + g)
        + p.y * (b * p.y + f * p.z + h)
        + p.z * (c * p.z + i)
        + j
}

shape!(Quadric, convex: false, bounds: field, surface of t);

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_sphere() -> Quadric {
        Quadric::new(
            [1., 1., 1., 0., 0., 0., 0., 0., 0., -1.],
            Aabb::new(DVec3::splat(-2.0), DVec3::splat(2.0)),
        )
    }

    #[test]
    fn sphere_as_a_quadric_is_hit_like_a_sphere() {
        let r = Ray::new(DVec3::new(0.0, 0.0, -5.0), DVec3::Z);
        let q = unit_sphere();
        let h = q.intersect(&r, f64::INFINITY).unwrap();
        assert!((h.t - 4.0).abs() < 1e-12);
        let s = q.surface(&r, h.t);
        assert!((s.n - -DVec3::Z).length() < 1e-12);
    }

    #[test]
    fn ray_from_inside_hits_the_far_side() {
        let r = Ray::new(DVec3::ZERO, DVec3::Y);
        let h = unit_sphere().intersect(&r, f64::INFINITY).unwrap();
        assert!((h.t - 1.0).abs() < 1e-12);
    }

    #[test]
    fn cylinder_clipped_by_bounds_is_open_at_the_ends() {
        // x² + z² = 1, |y| <= 1: a ray along the axis passes through the open ends.
        let cyl = Quadric::new(
            [1., 0., 1., 0., 0., 0., 0., 0., 0., -1.],
            Aabb::new(DVec3::new(-1., -1., -1.), DVec3::new(1., 1., 1.)),
        );
        let along = Ray::new(DVec3::new(0.0, -5.0, 0.0), DVec3::Y);
        assert!(cyl.intersect(&along, f64::INFINITY).is_none());
        let across = Ray::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::X);
        assert!((cyl.intersect(&across, f64::INFINITY).unwrap().t - 4.0).abs() < 1e-12);
    }

    #[test]
    fn ray_entering_the_box_can_cross_the_surface_twice() {
        // Hyperboloid of one sheet x² + z² − y² = 1 in a box: a ray along x through y = 0
        // hits at x = −1 first.
        let h = Quadric::new(
            [1., -1., 1., 0., 0., 0., 0., 0., 0., -1.],
            Aabb::new(DVec3::splat(-2.0), DVec3::splat(2.0)),
        );
        let r = Ray::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::X);
        assert!((h.intersect(&r, f64::INFINITY).unwrap().t - 4.0).abs() < 1e-12);
    }

    #[test]
    fn degenerate_linear_case_along_a_paraboloid_axis() {
        // y = x² + z² (A = C = 1, H = −1); a ray straight down the axis has a = 0.
        let p = Quadric::new(
            [1., 0., 1., 0., 0., 0., 0., -1., 0., 0.],
            Aabb::new(DVec3::new(-2., -1., -2.), DVec3::new(2., 4., 2.)),
        );
        let r = Ray::new(DVec3::new(0.0, 3.0, 0.0), -DVec3::Y);
        assert!((p.intersect(&r, f64::INFINITY).unwrap().t - 3.0).abs() < 1e-12);
    }

    #[test]
    fn far_away_quadric_is_still_exact() {
        let m = DVec3::splat(1e6);
        let k = [1., 1., 1., 0., 0., 0., -2e6, -2e6, -2e6, 3e12 - 1.0];
        let q = Quadric::new(k, Aabb::new(m - 2.0, m + 2.0));
        let r = Ray::new(m - DVec3::new(0.0, 0.0, 5.0), DVec3::Z);
        let h = q.intersect(&r, f64::INFINITY).unwrap();
        assert!((h.t - 4.0).abs() < 1e-6);
    }

    #[test]
    fn a_sphere_seen_from_inside_is_met_only_at_its_far_wall() {
        let s = Quadric::inside_sphere(DVec3::new(1e6, 0.0, 0.0), 1.0);
        // From outside: through the near wall, met at the far one.
        let r = Ray::new(DVec3::new(1e6, 0.0, -5.0), DVec3::Z);
        assert!((s.intersect(&r, f64::INFINITY).unwrap().t - 6.0).abs() < 1e-9);
        assert!(s.intersect(&r, 5.5).is_none(), "the near wall is not there");
        // From inside: the wall ahead.
        let r = Ray::new(DVec3::new(1e6, 0.0, 0.5), DVec3::Z);
        assert!((s.intersect(&r, f64::INFINITY).unwrap().t - 0.5).abs() < 1e-9);
        // Moving away from outside: nothing.
        let r = Ray::new(DVec3::new(1e6, 0.0, 2.0), DVec3::Z);
        assert!(s.intersect(&r, f64::INFINITY).is_none());
    }
}
