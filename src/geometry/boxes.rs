use super::{LocalHit, Surface, entry_or_exit};
use crate::math::{Aabb, DVec3, Ray, gamma};

/// An axis-aligned solid box. Faces are numbered 0..6 as (axis, side): 2·axis + (max side).
#[derive(Clone, Copy, Debug)]
pub struct AxisBox {
    pub bounds: Aabb,
}

impl AxisBox {
    /// Entry at the farthest near slab, exit at the nearest far slab. A ray parallel to a
    /// face is decided by its origin alone (no 0·∞ arithmetic), so rays in a face plane or
    /// through an edge are consistent.
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_max: f64) -> Option<LocalHit> {
        let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
        let (mut f0, mut f1) = (0u32, 0u32);
        for a in 0..3 {
            let (o, d) = (ray.origin[a], ray.dir[a]);
            let (lo, hi) = (self.bounds.min[a], self.bounds.max[a]);
            if d == 0.0 {
                if o < lo || o > hi {
                    return None;
                }
                continue;
            }
            let inv = ray.inv_dir[a];
            let (mut ta, mut tb) = ((lo - o) * inv, (hi - o) * inv);
            let (mut fa, mut fb) = (2 * a as u32, 2 * a as u32 + 1);
            if ta > tb {
                std::mem::swap(&mut ta, &mut tb);
                std::mem::swap(&mut fa, &mut fb);
            }
            if ta > t0 {
                t0 = ta;
                f0 = fa;
            }
            if tb < t1 {
                t1 = tb;
                f1 = fb;
            }
        }
        if t0 > t1 {
            return None;
        }
        entry_or_exit(t0, f0, t1, f1, t_max)
    }

    /// The hit point is snapped onto its face plane (exact), the other two coordinates carry
    /// the rounding of o + t·d (γ₂ relative, t itself being one division: γ₃ in all).
    pub fn surface(&self, ray: &Ray, hit: &LocalHit) -> Surface {
        let axis = (hit.face / 2) as usize;
        let max_side = hit.face % 2 == 1;
        let mut p = ray.at(hit.t);
        p[axis] = if max_side {
            self.bounds.max[axis]
        } else {
            self.bounds.min[axis]
        };
        let mut n = DVec3::ZERO;
        n[axis] = if max_side { 1.0 } else { -1.0 };
        let mut p_err = (ray.origin.abs() + (ray.dir * hit.t).abs()) * gamma(3);
        p_err[axis] = 0.0;
        Surface::flat(p, p_err, n)
    }
}

shape!(AxisBox, convex: true, bounds: field, surface of hit);

#[cfg(test)]
mod tests {
    use super::*;

    fn cube() -> AxisBox {
        AxisBox {
            bounds: Aabb::new(DVec3::splat(-1.0), DVec3::splat(1.0)),
        }
    }

    #[test]
    fn hit_from_outside_reports_the_entry_face() {
        let r = Ray::new(DVec3::new(0.2, 0.3, -5.0), DVec3::Z);
        let h = cube().intersect(&r, f64::INFINITY).unwrap();
        assert_eq!(h.t, 4.0);
        assert_eq!(cube().surface(&r, &h).n, -DVec3::Z);
    }

    #[test]
    fn ray_from_inside_hits_the_exit_face() {
        let r = Ray::new(DVec3::ZERO, DVec3::X);
        let h = cube().intersect(&r, f64::INFINITY).unwrap();
        assert_eq!(h.t, 1.0);
        assert_eq!(cube().surface(&r, &h).n, DVec3::X);
    }

    #[test]
    fn ray_parallel_to_a_face_outside_misses_and_inside_hits() {
        let out = Ray::new(DVec3::new(0.0, 1.5, -5.0), DVec3::Z);
        let inside = Ray::new(DVec3::new(0.0, 0.5, -5.0), DVec3::Z);
        assert!(cube().intersect(&out, f64::INFINITY).is_none());
        assert!(cube().intersect(&inside, f64::INFINITY).is_some());
    }

    #[test]
    fn ray_through_an_edge_hits() {
        let d = DVec3::new(1.0, 1.0, 0.0).normalize();
        let r = Ray::new(DVec3::new(-2.0, -2.0, 0.0), d);
        let h = cube().intersect(&r, f64::INFINITY).unwrap();
        assert!((r.at(h.t) - DVec3::new(-1.0, -1.0, 0.0)).length() < 1e-12);
    }
}
