use super::{LocalHit, Plane, Surface, plane_distance_bound};
use crate::math::{Aabb, DVec3, Ray, gamma};

/// A planar simple polygon (convex or concave). The inside test runs in 2-D, on the two axes
/// the plane is least inclined to, with the crossing-number rule; each edge is half-open
/// (its lower endpoint included, its upper one not) and a point on an edge counts as left of it
/// only strictly, so two polygons sharing an edge claim each point on it exactly once.
#[derive(Clone, Debug)]
pub struct Polygon {
    pub plane: Plane,
    pub bounds: Aabb,
    /// Projection axes (u, v).
    axes: (usize, usize),
    pts: Vec<[f64; 2]>,
}

impl Polygon {
    /// `vertices` must be planar (checked by the scene compiler); `normal` is the unit normal
    /// from their winding (right-hand rule).
    pub fn new(vertices: &[DVec3], normal: DVec3) -> Self {
        let plane = Plane {
            n: normal,
            c: -normal.dot(centroid(vertices)),
        };
        let a = normal.abs();
        let drop = if a.x >= a.y && a.x >= a.z {
            0
        } else if a.y >= a.z {
            1
        } else {
            2
        };
        let axes = ((drop + 1) % 3, (drop + 2) % 3);
        let pts = vertices.iter().map(|v| [v[axes.0], v[axes.1]]).collect();
        let bounds = Aabb::from_points(vertices.iter().copied());
        // The hit point o + t·d may stray from the plane by its rounding; pad the box by it.
        let bounds = bounds.padded((bounds.min.abs().max(bounds.max.abs())) * gamma(4));
        Polygon {
            plane,
            bounds,
            axes,
            pts,
        }
    }

    /// The polygon through `vertices` (planar, simple, checked by the scene compiler) with
    /// the normal of their winding, built from them in a canonical order: from the smallest
    /// vertex (by x, then y, then z) towards its smaller neighbour. Both windings and every
    /// rotation of the list then give the same plane sums and the same edge tests, the
    /// winding kept only as the sign of the normal.
    pub fn canonical(vertices: &[DVec3]) -> Self {
        let n = vertices.len();
        let less = |a: DVec3, b: DVec3| {
            a.x.total_cmp(&b.x)
                .then(a.y.total_cmp(&b.y))
                .then(a.z.total_cmp(&b.z))
                .is_lt()
        };
        let start = (0..n).fold(0, |m, i| if less(vertices[i], vertices[m]) { i } else { m });
        let (next, prev) = (vertices[(start + 1) % n], vertices[(start + n - 1) % n]);
        let backwards = less(prev, next);
        let canon: Vec<DVec3> = (0..n)
            .map(|k| {
                let i = if backwards { start + n - k } else { start + k };
                vertices[i % n]
            })
            .collect();
        let normal = newell_normal(&canon).normalize();
        let mut p = Polygon::new(&canon, normal);
        if backwards {
            p.plane = Plane {
                n: -p.plane.n,
                c: -p.plane.c,
            };
        }
        p
    }

    pub fn vertices_2d(&self) -> &[[f64; 2]] {
        &self.pts
    }

    #[inline]
    pub fn intersect(&self, ray: &Ray, t_max: f64) -> Option<LocalHit> {
        let h = self.plane.intersect(ray, t_max)?;
        let p = ray.at(h.t);
        self.contains(p[self.axes.0], p[self.axes.1]).then_some(h)
    }

    fn contains(&self, u: f64, v: f64) -> bool {
        let mut inside = false;
        let n = self.pts.len();
        let mut j = n - 1;
        for i in 0..n {
            let (a, b) = (self.pts[j], self.pts[i]);
            if (a[1] <= v) != (b[1] <= v) {
                // Is (u, v) strictly left of the edge at height v? Compared without dividing:
                // the sign of the cross product, flipped for downward edges.
                let cross = (b[0] - a[0]) * (v - a[1]) - (u - a[0]) * (b[1] - a[1]);
                let left = if b[1] > a[1] {
                    cross > 0.0
                } else {
                    cross < 0.0
                };
                if left {
                    inside = !inside;
                }
            }
            j = i;
        }
        inside
    }

    pub fn surface(&self, ray: &Ray, t: f64) -> Surface {
        let p = ray.at(t);
        let d = plane_distance_bound(p, self.plane.n, self.plane.c);
        Surface::flat(p, DVec3::splat(d), self.plane.n)
    }
}

/// Newell's normal of a polygon (not normalised): robust for concave and nearly collinear ones.
pub fn newell_normal(vertices: &[DVec3]) -> DVec3 {
    let c = centroid(vertices);
    let mut n = DVec3::ZERO;
    for i in 0..vertices.len() {
        let a = vertices[i] - c;
        let b = vertices[(i + 1) % vertices.len()] - c;
        n += a.cross(b);
    }
    n
}

pub fn centroid(vertices: &[DVec3]) -> DVec3 {
    vertices.iter().copied().sum::<DVec3>() / vertices.len() as f64
}

impl super::Shape for Polygon {
    const CONVEX: bool = true;
    #[inline(always)]
    fn bounds(&self) -> Aabb {
        self.bounds
    }
    #[inline(always)]
    fn intersect(&self, ray: &Ray, t_max: f64) -> Option<LocalHit> {
        Polygon::intersect(self, ray, t_max)
    }
    #[inline(always)]
    fn surface(&self, ray: &Ray, hit: &LocalHit) -> Surface {
        Polygon::surface(self, ray, hit.t)
    }
    fn heap_bytes(&self) -> usize {
        self.pts.len() * std::mem::size_of::<[f64; 2]>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn l_shape() -> Polygon {
        let v: Vec<DVec3> = [[0., 0.], [2., 0.], [2., 1.], [1., 1.], [1., 2.], [0., 2.]]
            .iter()
            .map(|p| DVec3::new(p[0], p[1], 0.0))
            .collect();
        Polygon::new(&v, newell_normal(&v).normalize())
    }

    fn down_z(x: f64, y: f64) -> Ray {
        Ray::new(DVec3::new(x, y, 5.0), -DVec3::Z)
    }

    #[test]
    fn concave_polygon_hits_inside_and_misses_the_notch() {
        let p = l_shape();
        assert!(p.intersect(&down_z(0.5, 1.5), f64::INFINITY).is_some());
        assert!(p.intersect(&down_z(1.5, 0.5), f64::INFINITY).is_some());
        assert!(p.intersect(&down_z(1.5, 1.5), f64::INFINITY).is_none());
    }

    #[test]
    fn normal_follows_the_winding() {
        assert_eq!(l_shape().plane.n, DVec3::Z);
    }

    #[test]
    fn parallel_ray_misses() {
        let r = Ray::new(DVec3::new(-1.0, 0.5, 0.0), DVec3::X);
        assert!(l_shape().intersect(&r, f64::INFINITY).is_none());
    }

    #[test]
    fn two_polygons_sharing_an_edge_claim_a_point_on_it_once() {
        let a: Vec<DVec3> = [[0., 0.], [1., 0.], [1., 1.], [0., 1.]]
            .iter()
            .map(|p| DVec3::new(p[0], p[1], 0.0))
            .collect();
        let b: Vec<DVec3> = [[1., 0.], [2., 0.], [2., 1.], [1., 1.]]
            .iter()
            .map(|p| DVec3::new(p[0], p[1], 0.0))
            .collect();
        let (pa, pb) = (Polygon::new(&a, DVec3::Z), Polygon::new(&b, DVec3::Z));
        for y in [0.1, 0.5, 0.9] {
            let r = down_z(1.0, y);
            let hits = pa.intersect(&r, f64::INFINITY).is_some() as u32
                + pb.intersect(&r, f64::INFINITY).is_some() as u32;
            assert_eq!(hits, 1, "y = {y}");
        }
    }

    #[test]
    fn both_windings_and_every_rotation_give_the_same_polygon_but_the_normal() {
        let v: Vec<DVec3> = [
            [0.1, 0.3, 0.7],
            [2.2, 0.1, 0.9],
            [2.0, 1.3, 1.1],
            [1.1, 0.9, 0.4],
            [0.3, 2.1, 1.9],
        ]
        .iter()
        .map(|p| DVec3::from_array(*p))
        .collect();
        let a = Polygon::canonical(&v);
        assert!(
            a.plane.n.dot(newell_normal(&v)) > 0.0,
            "the normal follows the winding"
        );
        for k in 0..v.len() {
            let mut w = v.clone();
            w.rotate_left(k);
            let b = Polygon::canonical(&w);
            assert_eq!((b.plane.n, b.plane.c), (a.plane.n, a.plane.c));
            assert_eq!(b.pts, a.pts);
            w.reverse();
            let r = Polygon::canonical(&w);
            assert_eq!((r.plane.n, r.plane.c), (-a.plane.n, -a.plane.c));
            assert_eq!(r.pts, a.pts);
        }
    }
}
