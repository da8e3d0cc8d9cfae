use super::{LocalHit, Surface, plane_distance_bound};
use crate::math::{DVec3, Ray};

/// The points p with p·n + c = 0; `n` is unit (compiled from the scene's normal) and points
/// to the outside.
#[derive(Clone, Copy, Debug)]
pub struct Plane {
    pub n: DVec3,
    pub c: f64,
}

impl Plane {
    /// From any non-zero normal: both sides scaled so that the normal is unit.
    pub fn new(normal: DVec3, offset: f64) -> Self {
        let len = normal.length();
        Plane {
            n: normal / len,
            c: offset / len,
        }
    }

    #[inline]
    pub fn intersect(&self, ray: &Ray, t_max: f64) -> Option<LocalHit> {
        let dn = ray.dir.dot(self.n);
        if dn == 0.0 {
            return None;
        }
        // 0 < num/dn < t_max decided without the division, which only a hit pays for.
        let num = -(ray.origin.dot(self.n) + self.c);
        if !(num * dn > 0.0 && num.abs() < t_max * dn.abs()) {
            return None;
        }
        let t = num / dn;
        (t > 0.0 && t < t_max).then(|| LocalHit::at(t))
    }

    pub fn surface(&self, ray: &Ray, t: f64) -> Surface {
        let p = ray.at(t);
        let d = plane_distance_bound(p, self.n, self.c);
        Surface::flat(p, DVec3::splat(d), self.n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ray_down_hits_the_floor() {
        let p = Plane::new(DVec3::new(0.0, 2.0, 0.0), 0.0);
        let r = Ray::new(DVec3::new(0.0, 3.0, 0.0), -DVec3::Y);
        assert_eq!(p.intersect(&r, f64::INFINITY).unwrap().t, 3.0);
        let s = p.surface(&r, 3.0);
        assert_eq!(s.n, DVec3::Y);
        assert!(s.p.y.abs() <= s.p_err.y);
    }

    #[test]
    fn parallel_ray_misses() {
        let p = Plane::new(DVec3::Y, 0.0);
        let r = Ray::new(DVec3::new(0.0, 1.0, 0.0), DVec3::X);
        assert!(p.intersect(&r, f64::INFINITY).is_none());
    }

    #[test]
    fn ray_in_the_plane_misses() {
        let p = Plane::new(DVec3::Y, 0.0);
        let r = Ray::new(DVec3::ZERO, DVec3::X);
        assert!(p.intersect(&r, f64::INFINITY).is_none());
    }

    #[test]
    fn offset_is_scaled_with_the_normal() {
        let p = Plane::new(DVec3::new(0.0, 0.0, 4.0), -8.0);
        let r = Ray::new(DVec3::ZERO, DVec3::Z);
        assert_eq!(p.intersect(&r, f64::INFINITY).unwrap().t, 2.0);
    }
}
