//! What a compiled scene uses, so the tracer can skip what it does not need.

use crate::math::{Aabb, DVec3};
use crate::render::world::{Features, LightKind, PrimKind, World};

/// Scenes with more objects than this are not analysed pairwise for shadowing (quadratic);
/// every shadow feeler is then cast.
const PAIRWISE_MAX_OBJECTS: usize = 64;

pub fn features(w: &World) -> Features {
    let used: Vec<&crate::material::Material> = w
        .objects
        .iter()
        .map(|o| &w.materials[o.material as usize])
        .collect();
    Features {
        transmissive: used.iter().any(|m| m.transmission > 0.0),
        visible_lights: w.lights.iter().any(
            |l| matches!(l.kind, LightKind::Directional { cos_radius, .. } if cos_radius <= 1.0),
        ),
        spectral: w.materials.iter().any(|m| m.ior.is_spectral()),
        unshadowed: unshadowed(w),
    }
}

/// The shape of an object as far as shadowing goes.
#[derive(Clone, Copy)]
enum Shape {
    /// A plane p·n + c = 0.
    Plane(DVec3, f64),
    /// Bounded; `convex` when a point lit from outside cannot be shadowed by the object itself.
    Bounded { bounds: Aabb, convex: bool },
}

fn shapes(w: &World) -> Vec<Option<Shape>> {
    let g = &w.geometry;
    let mut out: Vec<Option<Shape>> = vec![None; w.objects.len()];
    let mut add = |object: u32, b: Aabb, convex: bool| {
        let e = &mut out[object as usize];
        *e = Some(match *e {
            Some(Shape::Bounded { bounds, .. }) => Shape::Bounded {
                bounds: bounds.union(b),
                convex: false,
            },
            _ => Shape::Bounded { bounds: b, convex },
        });
    };
    for &p in &g.prims {
        let convex = match p.kind() {
            PrimKind::Sphere | PrimKind::Box | PrimKind::Polyhedron | PrimKind::Polygon => true,
            // A lone triangle is flat; a mesh's triangles merge above into a non-convex whole.
            PrimKind::Triangle => true,
            PrimKind::Quadric | PrimKind::Plane | PrimKind::Cone => false,
            // A placed convex solid stays convex (an affine map keeps segments segments).
            PrimKind::Instance => {
                let sub = &g.protos[g.instances[p.index()].proto as usize];
                sub.prims.len() == 1
                    && matches!(
                        sub.prims[0].kind(),
                        PrimKind::Sphere | PrimKind::Box | PrimKind::Polyhedron | PrimKind::Polygon
                    )
            }
        };
        add(g.object(p), g.bounds(p), convex);
    }
    for (pl, object) in &g.planes {
        out[*object as usize] = Some(Shape::Plane(pl.n, pl.c));
    }
    out
}

/// Per object, the lights that no object (itself included) can shadow on its surface.
fn unshadowed(w: &World) -> Vec<u64> {
    let n = w.objects.len();
    if n > PAIRWISE_MAX_OBJECTS || w.lights.is_empty() {
        return vec![0; n];
    }
    let shapes = shapes(w);
    (0..n)
        .map(|a| {
            let mut mask = 0u64;
            for (li, light) in w.lights.iter().enumerate().take(64) {
                let free = (0..n).all(|b| !may_shadow(&shapes, a, b, &light.kind));
                if free {
                    mask |= 1 << li;
                }
            }
            mask
        })
        .collect()
}

/// Which side of the plane (p·n + c) the light is on: +1, −1, or 0 when on it or parallel.
fn light_side(n: DVec3, c: f64, light: &LightKind) -> f64 {
    let s = match *light {
        LightKind::Point { position } => position.dot(n) + c,
        LightKind::Directional { to_light, .. } => to_light.dot(n),
    };
    if s > 0.0 {
        1.0
    } else if s < 0.0 {
        -1.0
    } else {
        0.0
    }
}

fn corners(b: &Aabb) -> [DVec3; 8] {
    let (l, h) = (b.min, b.max);
    [
        DVec3::new(l.x, l.y, l.z),
        DVec3::new(h.x, l.y, l.z),
        DVec3::new(l.x, h.y, l.z),
        DVec3::new(h.x, h.y, l.z),
        DVec3::new(l.x, l.y, h.z),
        DVec3::new(h.x, l.y, h.z),
        DVec3::new(l.x, h.y, h.z),
        DVec3::new(h.x, h.y, h.z),
    ]
}

/// Conservatively: can object `b` block a shadow feeler from a lit point of object `a`?
/// "No" only when it provably cannot; every doubt says yes.
fn may_shadow(shapes: &[Option<Shape>], a: usize, b: usize, light: &LightKind) -> bool {
    let (Some(sa), Some(sb)) = (shapes[a], shapes[b]) else {
        return false;
    };
    if a == b {
        // A feeler leaves a lit point towards the light's side: a convex or flat surface is
        // never in its way again (the tracer starts it outside the error bound).
        return match sa {
            Shape::Plane(..) => false,
            Shape::Bounded { convex, .. } => !convex,
        };
    }
    match (sa, sb) {
        // A plane blocks only points on the other side of it from the light.
        (Shape::Bounded { bounds, .. }, Shape::Plane(n, c)) => {
            let side = light_side(n, c, light);
            side == 0.0
                || corners(&bounds)
                    .iter()
                    .any(|p| (p.dot(n) + c) * side <= 0.0)
        }
        (Shape::Plane(na, ca), Shape::Plane(nb, cb)) => {
            // Parallel planes with the receiver on the light's side cannot interfere.
            let side = light_side(nb, cb, light);
            let parallel = na.cross(nb).length() == 0.0;
            let offset = if na.dot(nb) > 0.0 { cb - ca } else { cb + ca };
            !(parallel && side != 0.0 && offset * side > 0.0)
        }
        // A bounded blocker must touch the region between the receiver and the light.
        (Shape::Bounded { bounds: ra, .. }, Shape::Bounded { bounds: rb, .. }) => {
            swept(&ra, light).overlaps(&rb)
        }
        (Shape::Plane(..), Shape::Bounded { .. }) => true,
    }
}

/// A box holding every segment from the receiver's box to the light.
fn swept(b: &Aabb, light: &LightKind) -> Aabb {
    match *light {
        LightKind::Point { position } => b.grow(position),
        LightKind::Directional { to_light, .. } => {
            let mut out = *b;
            for i in 0..3 {
                if to_light[i] > 0.0 {
                    out.max[i] = f64::INFINITY;
                } else if to_light[i] < 0.0 {
                    out.min[i] = f64::NEG_INFINITY;
                }
            }
            out
        }
    }
}
