//! An open cone or cylinder (no caps, as NFF's `c` defines it): the surface between a base
//! circle and an apex circle, radii changing linearly along the axis. It is a quadric in its
//! own frame (axis on z, base at 0) clipped to the slab 0 <= z <= h, reached through a rigid
//! placement: the quadric's error-bounded intersection and surface do the work, the
//! placement carries the error bounds back (see `math::Placement::point_to_world`).

use super::{LocalHit, Quadric, Surface};
use crate::math::{Aabb, DVec3, Placement, Ray};
use glam::{DAffine3, DQuat};

#[derive(Clone, Copy, Debug)]
pub struct Cone {
    local: Quadric,
    frame: Placement,
    pub bounds: Aabb,
}

impl Cone {
    /// The radii must be >= 0, not both 0, and base and apex distinct (checked by the scene).
    pub fn new(base: DVec3, base_radius: f64, apex: DVec3, apex_radius: f64) -> Cone {
        let axis = apex - base;
        let h = axis.length();
        let a = axis / h;
        let k = (apex_radius - base_radius) / h;
        let (r0, r) = (base_radius, base_radius.max(apex_radius));
        // x² + y² − (r0 + k z)² = 0
        let coefficients = [
            1.0,
            1.0,
            -k * k,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            -2.0 * r0 * k,
            -r0 * r0,
        ];
        // Only the slab clips: the radial sides sit well outside the widest circle, so a
        // rim point rounded outward is never cut off.
        let side = DVec3::new(2.0 * r, 2.0 * r, 0.0);
        let local = Quadric::new(
            coefficients,
            Aabb::new(-side, side + DVec3::new(0.0, 0.0, h)),
        );
        let frame = Placement::new(DAffine3::from_rotation_translation(
            DQuat::from_rotation_arc(DVec3::Z, a),
            base,
        ));
        let bounds =
            frame.bounds_to_world(&Aabb::new(DVec3::new(-r, -r, 0.0), DVec3::new(r, r, h)));
        Cone {
            local,
            frame,
            bounds,
        }
    }

    #[inline]
    pub fn intersect(&self, ray: &Ray, t_max: f64) -> Option<LocalHit> {
        let (r, k) = self.frame.object_ray(ray);
        let h = self.local.intersect(&r, t_max * k)?;
        Placement::t_to_world(h.t, k, t_max).map(LocalHit::at)
    }

    /// The same cone seen from inside only (the side toward its axis; NFF's negative radii).
    pub fn inside_only(mut self) -> Cone {
        self.local.inside_only = true;
        self
    }

    pub fn surface(&self, ray: &Ray, t: f64) -> Surface {
        let (r, k) = self.frame.object_ray(ray);
        let tl = Placement::object_t(t, k);
        super::surface_to_world(&self.frame, self.local.surface(&r, tl), &r, tl)
    }
}

shape!(Cone, convex: false, bounds: field, surface of t);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cylinder_is_hit_at_its_radius_and_open_at_its_ends() {
        let c = Cone::new(DVec3::ZERO, 1.0, DVec3::new(0.0, 2.0, 0.0), 1.0);
        let r = Ray::new(DVec3::new(-5.0, 1.0, 0.0), DVec3::X);
        let h = c.intersect(&r, f64::INFINITY).unwrap();
        assert!((h.t - 4.0).abs() < 1e-12, "{}", h.t);
        let s = c.surface(&r, h.t);
        assert!((s.n - -DVec3::X).length() < 1e-9, "{}", s.n);
        // Down the axis: through the open ends, nothing.
        let down = Ray::new(DVec3::new(0.0, 5.0, 0.0), -DVec3::Y);
        assert!(c.intersect(&down, f64::INFINITY).is_none());
        // Above the top: the cone's surface continues there only in the equation.
        let above = Ray::new(DVec3::new(-5.0, 2.5, 0.0), DVec3::X);
        assert!(c.intersect(&above, f64::INFINITY).is_none());
    }

    #[test]
    fn a_cone_narrows_to_its_apex_radius() {
        let c = Cone::new(DVec3::ZERO, 2.0, DVec3::new(0.0, 0.0, 4.0), 0.0);
        // Halfway up the radius is 1.
        let r = Ray::new(DVec3::new(-5.0, 0.0, 2.0), DVec3::X);
        let h = c.intersect(&r, f64::INFINITY).unwrap();
        let p = r.at(h.t);
        assert!((p.x + 1.0).abs() < 1e-12, "{p}");
        let s = c.surface(&r, h.t);
        assert!(s.p_err.max_element() < 1e-12);
        // The normal leans up, away from the apex side.
        assert!(s.n.z > 0.0 && s.n.x < 0.0, "{}", s.n);
    }

    #[test]
    fn spawned_rays_do_not_hit_the_surface_they_leave() {
        let c = Cone::new(
            DVec3::new(1e5, 2e5, -3e5),
            3.0,
            DVec3::new(1e5 + 1.0, 2e5 + 7.0, -3e5 + 2.0),
            1.0,
        );
        let mut misses = 0;
        for i in 0..2000 {
            let f = i as f64 / 2000.0;
            let target = DVec3::new(1e5 + f, 2e5 + 7.0 * f, -3e5 + 2.0 * f);
            let o = target + DVec3::new(50.0, -20.0 + 40.0 * f, 30.0);
            let r = Ray::new(o, (target - o).normalize());
            let Some(h) = c.intersect(&r, f64::INFINITY) else {
                continue;
            };
            let s = c.surface(&r, h.t);
            // Leaving outward, towards where the ray came from.
            let back = -r.dir;
            let origin = crate::math::offset_origin(s.p, s.p_err, s.n, back);
            let out = Ray::new(origin, back);
            if c.intersect(&out, f64::INFINITY).is_some() {
                misses += 1;
            }
        }
        assert_eq!(misses, 0);
    }

    #[test]
    fn a_cone_seen_from_inside_is_met_only_going_outward() {
        let c = Cone::new(DVec3::ZERO, 1.0, DVec3::new(0.0, 2.0, 0.0), 1.0).inside_only();
        // Across the cylinder from outside: the far wall, at x = 1.
        let r = Ray::new(DVec3::new(-5.0, 1.0, 0.0), DVec3::X);
        let h = c.intersect(&r, f64::INFINITY).unwrap();
        assert!((h.t - 6.0).abs() < 1e-12, "{}", h.t);
        assert!(c.surface(&r, h.t).n.dot(r.dir) > 0.0, "met from inside");
        // From the axis outward: the wall.
        let r = Ray::new(DVec3::new(0.0, 1.0, 0.0), DVec3::Z);
        assert!((c.intersect(&r, f64::INFINITY).unwrap().t - 1.0).abs() < 1e-12);
        // Narrowing to its apex: through the side from outside, the far side.
        let c = Cone::new(DVec3::ZERO, 2.0, DVec3::new(0.0, 0.0, 4.0), 0.0).inside_only();
        let r = Ray::new(DVec3::new(-5.0, 0.0, 2.0), DVec3::X);
        let p = r.at(c.intersect(&r, f64::INFINITY).unwrap().t);
        assert!((p.x - 1.0).abs() < 1e-12, "{p}");
    }
}
