use super::{LocalHit, Plane, Surface, entry_or_exit, plane_distance_bound};
use crate::math::{Aabb, DVec3, Ray};

/// A convex polyhedron: the intersection of the half-spaces p·nᵢ + cᵢ <= 0 (nᵢ unit, outward).
#[derive(Clone, Debug)]
pub struct Polyhedron {
    pub planes: Vec<Plane>,
    /// Box around its vertices, padded by their rounding error (found by the scene compiler).
    pub bounds: Aabb,
}

impl Polyhedron {
    /// The ray enters at the farthest front-facing plane and leaves at the nearest back-facing
    /// one; a plane parallel to the ray is decided by which side the origin lies on.
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_max: f64) -> Option<LocalHit> {
        let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
        let (mut f0, mut f1) = (0u32, 0u32);
        for (i, pl) in self.planes.iter().enumerate() {
            let dn = ray.dir.dot(pl.n);
            let s = ray.origin.dot(pl.n) + pl.c;
            if dn == 0.0 {
                if s > 0.0 {
                    return None;
                }
                continue;
            }
            let t = -s / dn;
            if dn < 0.0 {
                if t > t0 {
                    t0 = t;
                    f0 = i as u32;
                }
            } else if t < t1 {
                t1 = t;
                f1 = i as u32;
            }
            if t0 > t1 {
                return None;
            }
        }
        entry_or_exit(t0, f0, t1, f1, t_max)
    }

    pub fn surface(&self, ray: &Ray, hit: &LocalHit) -> Surface {
        let pl = self.planes[hit.face as usize];
        let p = ray.at(hit.t);
        Surface::flat(p, DVec3::splat(plane_distance_bound(p, pl.n, pl.c)), pl.n)
    }
}

impl super::Shape for Polyhedron {
    const CONVEX: bool = true;
    #[inline(always)]
    fn bounds(&self) -> Aabb {
        self.bounds
    }
    #[inline(always)]
    fn intersect(&self, ray: &Ray, t_max: f64) -> Option<LocalHit> {
        Polyhedron::intersect(self, ray, t_max)
    }
    #[inline(always)]
    fn surface(&self, ray: &Ray, hit: &LocalHit) -> Surface {
        Polyhedron::surface(self, ray, hit)
    }
    fn heap_bytes(&self) -> usize {
        self.planes.len() * std::mem::size_of::<Plane>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn octahedron() -> Polyhedron {
        let mut planes = Vec::new();
        for sx in [-1.0, 1.0] {
            for sy in [-1.0, 1.0] {
                for sz in [-1.0, 1.0] {
                    planes.push(Plane::new(DVec3::new(sx, sy, sz), -1.0));
                }
            }
        }
        Polyhedron {
            planes,
            bounds: Aabb::new(DVec3::splat(-1.0), DVec3::splat(1.0)),
        }
    }

    #[test]
    fn ray_along_an_axis_hits_a_vertex_of_the_octahedron() {
        let r = Ray::new(DVec3::new(0.0, 0.0, -5.0), DVec3::Z);
        let h = octahedron().intersect(&r, f64::INFINITY).unwrap();
        assert!((h.t - 4.0).abs() < 1e-12);
    }

    #[test]
    fn ray_from_inside_leaves_through_a_back_face() {
        let r = Ray::new(DVec3::ZERO, DVec3::new(1.0, 1.0, 1.0).normalize());
        let p = octahedron();
        let h = p.intersect(&r, f64::INFINITY).unwrap();
        let s = p.surface(&r, &h);
        assert!(s.n.dot(r.dir) > 0.0);
        assert!((h.t - 1.0 / 3f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn ray_parallel_to_a_face_outside_misses() {
        let p = Polyhedron {
            planes: vec![Plane::new(DVec3::Y, -1.0), Plane::new(-DVec3::Y, -1.0)],
            bounds: Aabb::EMPTY,
        };
        let r = Ray::new(DVec3::new(0.0, 2.0, 0.0), DVec3::X);
        assert!(p.intersect(&r, f64::INFINITY).is_none());
    }

    #[test]
    fn missing_ray_misses() {
        let r = Ray::new(DVec3::new(0.0, 2.0, -5.0), DVec3::Z);
        assert!(octahedron().intersect(&r, f64::INFINITY).is_none());
    }
}
