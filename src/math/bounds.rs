use super::{Ray, gamma};
use glam::DVec3;

/// An axis-aligned box. The empty box has min = +inf, max = -inf.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    pub min: DVec3,
    pub max: DVec3,
}

impl Aabb {
    pub const EMPTY: Aabb = Aabb {
        min: DVec3::splat(f64::INFINITY),
        max: DVec3::splat(f64::NEG_INFINITY),
    };

    pub fn new(min: DVec3, max: DVec3) -> Self {
        Aabb { min, max }
    }
    pub fn from_points(pts: impl IntoIterator<Item = DVec3>) -> Self {
        pts.into_iter().fold(Aabb::EMPTY, |b, p| b.grow(p))
    }
    #[inline]
    pub fn grow(self, p: DVec3) -> Self {
        Aabb {
            min: self.min.min(p),
            max: self.max.max(p),
        }
    }
    #[inline]
    pub fn union(self, o: Aabb) -> Self {
        Aabb {
            min: self.min.min(o.min),
            max: self.max.max(o.max),
        }
    }
    /// Enlarge by `pad` on every side.
    pub fn padded(self, pad: DVec3) -> Self {
        Aabb {
            min: self.min - pad,
            max: self.max + pad,
        }
    }
    #[inline]
    pub fn centroid(&self) -> DVec3 {
        (self.min + self.max) * 0.5
    }
    #[inline]
    pub fn extent(&self) -> DVec3 {
        self.max - self.min
    }
    pub fn is_empty(&self) -> bool {
        self.min.x > self.max.x || self.min.y > self.max.y || self.min.z > self.max.z
    }
    pub fn surface_area(&self) -> f64 {
        if self.is_empty() {
            return 0.0;
        }
        let e = self.extent();
        2.0 * (e.x * e.y + e.y * e.z + e.z * e.x)
    }
    /// Do the boxes share a point (touching counts)?
    pub fn overlaps(&self, o: &Aabb) -> bool {
        self.min.cmple(o.max).all() && o.min.cmple(self.max).all()
    }
    pub fn contains(&self, p: DVec3) -> bool {
        p.cmpge(self.min).all() && p.cmple(self.max).all()
    }

    /// Slab test: the parameter interval `[t0, t1]` of the ray inside the box, clipped to
    /// `[t_min, t_max]`. The far distance is enlarged by 1 + 2γ₃ so that rounding in the
    /// three operations of each slab cannot make a ray that touches the box miss it
    /// (pbrt-v4, "robust ray–bounds intersection").
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<(f64, f64)> {
        let t_a = (self.min - ray.origin) * ray.inv_dir;
        let t_b = (self.max - ray.origin) * ray.inv_dir;
        // Order each slab by the direction's sign, not by comparing: a ray lying in a slab
        // plane gives 0·∞ = NaN there, and f64::max/min below then ignore that bound.
        let neg = ray.inv_dir.cmplt(DVec3::ZERO);
        let near = DVec3::select(neg, t_b, t_a);
        let far = DVec3::select(neg, t_a, t_b) * (1.0 + 2.0 * gamma(3));
        let t0 = t_min.max(near.x).max(near.y).max(near.z);
        let t1 = t_max.min(far.x).min(far.y).min(far.z);
        if t0 <= t1 { Some((t0, t1)) } else { None }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ray_through_box_gives_entry_and_exit() {
        let b = Aabb::new(DVec3::splat(-1.0), DVec3::splat(1.0));
        let r = Ray::new(DVec3::new(0.0, 0.0, -5.0), DVec3::Z);
        let (t0, t1) = b.intersect(&r, 0.0, f64::INFINITY).unwrap();
        assert!((t0 - 4.0).abs() < 1e-12 && (t1 - 6.0).abs() < 1e-9);
    }

    #[test]
    fn ray_in_a_face_plane_still_hits() {
        let b = Aabb::new(DVec3::splat(-1.0), DVec3::splat(1.0));
        let r = Ray::new(DVec3::new(1.0, 0.0, -5.0), DVec3::Z);
        assert!(b.intersect(&r, 0.0, f64::INFINITY).is_some());
    }

    #[test]
    fn ray_past_box_misses() {
        let b = Aabb::new(DVec3::splat(-1.0), DVec3::splat(1.0));
        let r = Ray::new(DVec3::new(2.0, 0.0, -5.0), DVec3::Z);
        assert!(b.intersect(&r, 0.0, f64::INFINITY).is_none());
    }
}
