//! Affine placements of objects: world = L·object + t, with the inverse kept beside it, and
//! what a point's error becomes when it crosses from one space to the other.

use super::{Aabb, DVec3, Ray, gamma};
use glam::{DAffine3, DMat3};

/// An invertible affine map and its inverse, each applied as computed (never re-derived per
/// ray).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placement {
    pub to_world: DAffine3,
    pub to_object: DAffine3,
}

fn abs(m: DMat3) -> DMat3 {
    DMat3::from_cols(m.x_axis.abs(), m.y_axis.abs(), m.z_axis.abs())
}

impl Placement {
    /// `m` must be invertible (the scene's validation refuses singular transforms).
    pub fn new(m: DAffine3) -> Placement {
        let inv = m.inverse();
        Placement {
            to_world: m,
            to_object: inv,
        }
    }

    pub fn identity() -> Placement {
        Placement::new(DAffine3::IDENTITY)
    }

    /// The ray in object space, its direction normalised, and the factor k that turns a
    /// world distance into an object one (t_object = k · t_world).
    #[inline]
    pub fn object_ray(&self, ray: &Ray) -> (Ray, f64) {
        let o = self.to_object.transform_point3(ray.origin);
        let d = self.to_object.transform_vector3(ray.dir);
        let k = d.length();
        (Ray::new(o, d / k), k)
    }

    /// An object-space hit's t (of `object_ray`'s ray, scale `k`) as a world t, if it is
    /// still inside (0, t_max) once divided (the division may round to or past an end).
    #[inline]
    pub fn t_to_world(t_object: f64, k: f64, t_max: f64) -> Option<f64> {
        let t = t_object / k;
        (t > 0.0 && t < t_max).then_some(t)
    }

    /// A world hit's t as the object ray's (what its intersector is given back).
    #[inline]
    pub fn object_t(t: f64, k: f64) -> f64 {
        t * k
    }

    /// A world point's error box `err` as an object-space one: |L⁻¹|·err plus the rounding
    /// of mapping the point there (γ₄, as in `point_to_world`).
    pub fn error_to_object(&self, p: DVec3, err: DVec3) -> DVec3 {
        abs(self.to_object.matrix3)
            * (err + (p.abs() + self.to_object.translation.abs()) * gamma(4))
    }

    /// The world point of an object point `p` whose error box is `err`, and the error box
    /// of the world point, wide enough that a ray spawned outside it starts outside the
    /// object-space box once mapped back.
    ///
    /// With p_w = fl(L·p + t): the true surface point s (|p − s| <= err) maps to L·s + t, and
    /// |fl(L·p + t) − (L·s + t)| <= |L|·err + γ₃(|L|·|p| + |t|) (a three-term dot product and
    /// an add per row). A spawned origin o_w is mapped back by fl(L⁻¹(o_w − t)), off by at most
    /// γ₄|L⁻¹|(|o_w| + |t|) in object space, which is |L| times that in world terms; o_w lies
    /// within a few error boxes of p_w, and 2|p_w| stands for |o_w| with room to spare. The
    /// tangent plane's value is the same in both spaces, so a world offset past this box is
    /// past the object box too.
    #[inline]
    pub fn point_to_world(&self, p: DVec3, err: DVec3) -> (DVec3, DVec3) {
        let t = self.to_world.translation;
        let (abs_l, abs_inv) = (abs(self.to_world.matrix3), abs(self.to_object.matrix3));
        let pw = self.to_world.transform_point3(p);
        let forward = abs_l * err + (abs_l * p.abs() + t.abs()) * gamma(3);
        let back_obj = abs_inv * (pw.abs() * 2.0 + t.abs()) * gamma(4);
        let back = abs_l * back_obj;
        (pw, forward + back)
    }

    /// A normal mapped by the inverse transpose, normalised.
    #[inline]
    pub fn normal_to_world(&self, n: DVec3) -> DVec3 {
        self.to_object.matrix3.transpose().mul_vec3(n).normalize()
    }

    /// The world box holding the object box `b` (its corners mapped, rounded outward by the
    /// forward error of a point).
    pub fn bounds_to_world(&self, b: &Aabb) -> Aabb {
        let mut out = Aabb::EMPTY;
        for i in 0..8 {
            let c = DVec3::new(
                if i & 1 == 0 { b.min.x } else { b.max.x },
                if i & 2 == 0 { b.min.y } else { b.max.y },
                if i & 4 == 0 { b.min.z } else { b.max.z },
            );
            let (p, e) = self.point_to_world(c, DVec3::ZERO);
            out = out.union(Aabb::new(p - e, p + e));
        }
        out
    }

    /// Whether the linear part only scales (and permutes) axes, with no rotation in between:
    /// an axis-aligned box then stays one.
    pub fn keeps_axes(&self) -> bool {
        let m = self.to_world.matrix3;
        [m.x_axis, m.y_axis, m.z_axis]
            .iter()
            .all(|c| [c.x, c.y, c.z].iter().filter(|&&v| v != 0.0).count() == 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn object_rays_keep_their_points() {
        let m = DAffine3::from_scale_rotation_translation(
            DVec3::new(2.0, 0.5, 3.0),
            glam::DQuat::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), 0.7),
            DVec3::new(5.0, -1.0, 2.0),
        );
        let p = Placement::new(m);
        let ray = Ray::new(DVec3::new(1.0, 2.0, 3.0), DVec3::new(0.0, 0.6, 0.8));
        let (r, k) = p.object_ray(&ray);
        let t = 4.0;
        let back = p.to_world.transform_point3(r.at(t * k));
        assert!((back - ray.at(t)).length() < 1e-12);
    }

    #[test]
    fn a_world_error_box_contains_the_mapped_object_box() {
        let m = DAffine3::from_scale_rotation_translation(
            DVec3::splat(1e6),
            glam::DQuat::from_rotation_z(0.3),
            DVec3::new(1e9, 0.0, 0.0),
        );
        let p = Placement::new(m);
        let err = DVec3::splat(1e-12);
        let (_, e) = p.point_to_world(DVec3::new(1.0, 1.0, 1.0), err);
        assert!(e.min_element() >= 1e6 * 1e-12);
    }
}
