//! Primitive intersectors: each knows its bounds, its closest hit along a ray, and the surface
//! (point, error bound, outward normals) at a hit. Nothing here knows about scenes or materials.
//!
//! Every intersector reports hits with `0 < t < t_max`; spawned rays avoid re-hitting the
//! surface they leave by starting outside its error bound (`math::offset_origin`), never by a
//! distance epsilon.

/// A primitive that is a shape of its own: its bounds, its nearest hit along a ray, and the
/// surface at a hit. Each kind of `render::world`'s kind table is one (triangles, whose
/// vertices a mesh shares, and planes, which are unbounded, are met by hand).
pub trait Shape {
    /// Whether a point lit from outside cannot be shadowed by the shape itself (a convex
    /// solid, or flat): the scene analysis then pairs it with nothing but other objects.
    const CONVEX: bool;
    fn bounds(&self) -> Aabb;
    fn intersect(&self, ray: &Ray, t_max: f64) -> Option<LocalHit>;
    fn surface(&self, ray: &Ray, hit: &LocalHit) -> Surface;
    /// Bytes it holds on the heap, beyond its own size (for the result store's bound).
    fn heap_bytes(&self) -> usize {
        0
    }
}

/// `Shape` for a type whose inherent methods already are its answers: `bounds` a field or a
/// method, `surface` of a hit's `t` or of the whole hit.
macro_rules! shape {
    ($ty:ty, convex: $convex:expr, bounds: $b:ident, surface of $arg:ident) => {
        impl $crate::geometry::Shape for $ty {
            const CONVEX: bool = $convex;
            #[inline(always)]
            fn bounds(&self) -> $crate::math::Aabb {
                shape!(@bounds self $b)
            }
            #[inline(always)]
            fn intersect(
                &self,
                ray: &$crate::math::Ray,
                t_max: f64,
            ) -> Option<$crate::geometry::LocalHit> {
                <$ty>::intersect(self, ray, t_max)
            }
            #[inline(always)]
            fn surface(
                &self,
                ray: &$crate::math::Ray,
                hit: &$crate::geometry::LocalHit,
            ) -> $crate::geometry::Surface {
                <$ty>::surface(self, ray, shape!(@hit hit $arg))
            }
        }
    };
    (@bounds $s:ident field) => { $s.bounds };
    (@bounds $s:ident method) => { <Self>::bounds(&$s) };
    (@hit $h:ident t) => { $h.t };
    (@hit $h:ident hit) => { $h };
}

mod boxes;
mod cone;
mod plane;
mod polygon;
mod polyhedron;
mod quadric;
mod sphere;
mod triangle;
pub mod triangle_packet;

pub use boxes::AxisBox;
pub use cone::Cone;
pub use plane::Plane;
pub use polygon::{Polygon, centroid, newell_normal};
pub use polyhedron::Polyhedron;
pub use quadric::Quadric;
pub use sphere::Sphere;
pub use triangle::{intersect_triangle, triangle_surface};

use crate::math::{Aabb, DVec3, Ray};

/// What an intersector reports: the ray parameter and enough to build the surface later
/// (the face of a box or polyhedron, the barycentrics of a triangle).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LocalHit {
    pub t: f64,
    pub face: u32,
    /// For a hit inside a placed copy of an object (an instance): the primitive it hit
    /// there, as the scene's acceleration structure numbers it. Unused otherwise.
    pub inner: u32,
    pub uv: [f64; 2],
}

impl LocalHit {
    #[inline]
    pub fn at(t: f64) -> Self {
        LocalHit {
            t,
            face: 0,
            inner: 0,
            uv: [0.0; 2],
        }
    }
}

/// The surface at a hit. `p_err` bounds, per axis, how far the true surface point may be from
/// `p`; `n` is the unit outward geometric normal and `ns` the unit outward shading normal.
#[derive(Clone, Copy, Debug)]
pub struct Surface {
    pub p: DVec3,
    pub p_err: DVec3,
    pub n: DVec3,
    pub ns: DVec3,
}

impl Surface {
    pub fn flat(p: DVec3, p_err: DVec3, n: DVec3) -> Self {
        Surface { p, p_err, n, ns: n }
    }
}

/// The surface `s` an intersector found at `t_object` along the object ray `r` of placement
/// `pl`, in world space: the two roundings of t/k·k moved the point along the unit object ray
/// by at most γ₂·t, added to its error box before `Placement::point_to_world` carries it out.
#[inline]
pub fn surface_to_world(
    pl: &crate::math::Placement,
    s: Surface,
    r: &crate::math::Ray,
    t_object: f64,
) -> Surface {
    let err = s.p_err + r.dir.abs() * (t_object * crate::math::gamma(2));
    let (p, p_err) = pl.point_to_world(s.p, err);
    Surface {
        p,
        p_err,
        n: pl.normal_to_world(s.n),
        ns: pl.normal_to_world(s.ns),
    }
}

/// The hit of a convex solid whose ray interval is [t0, t1], entering through face f0 and
/// leaving through f1: the entry when it lies ahead, else the exit (a ray from inside).
#[inline]
pub(crate) fn entry_or_exit(t0: f64, f0: u32, t1: f64, f1: u32, t_max: f64) -> Option<LocalHit> {
    if t0 > 0.0 && t0 < t_max {
        Some(LocalHit {
            t: t0,
            face: f0,
            inner: 0,
            uv: [0.0; 2],
        })
    } else if t1 > 0.0 && t1 < t_max {
        Some(LocalHit {
            t: t1,
            face: f1,
            inner: 0,
            uv: [0.0; 2],
        })
    } else {
        None
    }
}

/// Bound on the distance from `p` to the plane `x·n + c = 0` (n unit): the evaluated
/// residual plus the rounding error of evaluating it (a 3-term dot product and one add: γ₄).
#[inline]
pub(crate) fn plane_distance_bound(p: DVec3, n: DVec3, c: f64) -> f64 {
    let r = p.dot(n) + c;
    r.abs() + crate::math::gamma(4) * (p.abs().dot(n.abs()) + c.abs())
}

/// Roots of a t² + b t + c = 0 without catastrophic cancellation: Kahan's fma discriminant
/// and the near root from c/q. A zero `a` (the linear case) falls out as q/a = ±∞.
#[inline]
pub(crate) fn solve_quadratic(a: f64, b: f64, c: f64) -> Option<(f64, f64)> {
    let w = 4.0 * a * c;
    let e = (-4.0 * a).mul_add(c, w);
    let disc = b.mul_add(b, -w) + e;
    if disc < 0.0 || !disc.is_finite() {
        return None;
    }
    let q = -0.5 * (b + disc.sqrt().copysign(b));
    if q == 0.0 {
        // b = 0 and disc = 0: either a double root at 0 or (a = 0) no equation at all.
        return if a != 0.0 { Some((0.0, 0.0)) } else { None };
    }
    let (t0, t1) = (c / q, q / a);
    Some(if t0 <= t1 { (t0, t1) } else { (t1, t0) })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quadratic_roots_are_accurate_when_b_dominates() {
        let (t0, t1) = solve_quadratic(1.0, 1e8, 1.0).unwrap();
        assert!((t0 - -1e8).abs() / 1e8 < 1e-15);
        assert!((t1 - -1e-8).abs() / 1e-8 < 1e-15);
    }

    #[test]
    fn quadratic_with_zero_a_is_linear() {
        let (t0, t1) = solve_quadratic(0.0, 2.0, -4.0).unwrap();
        assert!(t0 == 2.0 || t1 == 2.0);
    }

    #[test]
    fn quadratic_with_negative_discriminant_has_no_roots() {
        assert!(solve_quadratic(1.0, 0.0, 1.0).is_none());
    }
}
