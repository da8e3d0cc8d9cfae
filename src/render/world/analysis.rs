//! What a compiled scene uses, so the tracer can skip what it does not need: found once, when
//! the scene is compiled (`features`).

use super::{Features, LightKind, PrimKind, World};
use crate::math::cone::{self, BlockerCone, HalfAngle, tracer_slack, trig_slack};
use crate::math::{Aabb, DVec3, gamma};

/// Scenes with more objects than this are not analysed pairwise for shadowing (quadratic);
/// every shadow feeler is then cast.
const PAIRWISE_MAX_OBJECTS: usize = 64;

/// The most blockers a feeler is tested against by their cones: past that, its own walk is
/// the cheaper test.
const MAX_CONES: usize = 8;

pub fn features(w: &World) -> Features {
    let used: Vec<&crate::material::Material> = w
        .objects
        .iter()
        .map(|o| &w.materials[o.material as usize])
        .collect();
    let pairwise = w.objects.len() <= PAIRWISE_MAX_OBJECTS && !w.lights.is_empty();
    let shapes = if pairwise { shapes(w) } else { Vec::new() };
    let blockers = blockers(w, &shapes);
    let unshadowed = unshadowed(w, &blockers);
    let (cone_lists, cones) = blocker_cones(w, &shapes, &blockers);
    Features {
        transmissive: used.iter().any(|m| m.transmission > 0.0),
        visible_lights: w.lights.iter().any(
            |l| matches!(l.kind, LightKind::Directional { cos_radius, .. } if cos_radius <= 1.0),
        ),
        spectral: w.materials.iter().any(|m| m.ior.is_spectral()),
        unshadowed,
        cone_lists,
        cones,
        lights: w.lights.len(),
        placed: !w.placements.is_empty() || !w.geometry.instances.is_empty(),
        colored: !w.geometry.colors.is_empty()
            || w.geometry.protos.iter().any(|p| !p.colors.is_empty()),
        unlit: w.lights.is_empty()
            && used
                .iter()
                .all(|m| m.specular == 0.0 && m.transmission == 0.0 && m.texture.is_none()),
    }
}

/// The shape of an object as far as shadowing goes.
#[derive(Clone, Copy)]
enum Shape {
    /// A plane p·n + c = 0.
    Plane(DVec3, f64),
    /// Bounded; `convex` when a point lit from outside cannot be shadowed by the object itself.
    Bounded { bounds: Aabb, convex: bool },
    /// One sphere (convex), whose lit cap and whose cone from a light are known exactly.
    Sphere {
        bounds: Aabb,
        center: DVec3,
        radius: f64,
    },
}

impl Shape {
    fn bounds(&self) -> Option<Aabb> {
        match *self {
            Shape::Plane(..) => None,
            Shape::Bounded { bounds, .. } | Shape::Sphere { bounds, .. } => Some(bounds),
        }
    }

    /// A ball holding it: a sphere's own, else the one around its box (the half diagonal,
    /// rounded up, plus the rounding of the box's centre).
    fn ball(&self) -> Option<(DVec3, f64)> {
        match *self {
            Shape::Plane(..) => None,
            Shape::Sphere { center, radius, .. } => Some((center, radius)),
            Shape::Bounded { bounds, .. } => {
                let c = bounds.centroid();
                let r = bounds.extent().length() * 0.5 * (1.0 + gamma(4)) + c.length() * gamma(2);
                Some((c, r))
            }
        }
    }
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
            // A placed convex solid stays convex (an affine map keeps segments segments).
            PrimKind::Instance => {
                let sub = &g.protos[g.instances[p.index()].proto as usize];
                sub.prims.len() == 1 && sub.prims[0].kind().convex()
            }
            // A mesh's triangles merge below into a non-convex whole.
            k => k.convex(),
        };
        // An instance's parts (a mesh's runs of materials) are objects of their own, each
        // anywhere in its bounds.
        if p.kind() == PrimKind::Instance {
            let inst = &g.instances[p.index()];
            let convex = convex && inst.part_count == 0;
            for o in inst.objects() {
                add(o, inst.bounds, convex);
            }
        } else {
            add(g.object(p), g.bounds(p), convex);
        }
    }
    // An object of one sphere is that sphere (its box as above, for the other tests).
    let mut prims_of = vec![0u32; w.objects.len()];
    for &p in &g.prims {
        if p.kind() == PrimKind::Instance {
            for o in g.instances[p.index()].objects() {
                prims_of[o as usize] += 1;
            }
        } else {
            prims_of[g.object(p) as usize] += 1;
        }
    }
    for (sphere, object) in &g.spheres {
        let o = *object as usize;
        if let (1, Some(Shape::Bounded { bounds, .. })) = (prims_of[o], out[o]) {
            out[o] = Some(Shape::Sphere {
                bounds,
                center: sphere.center,
                radius: sphere.radius,
            });
        }
    }
    for (pl, object) in &g.planes {
        out[*object as usize] = Some(Shape::Plane(pl.n, pl.c));
    }
    out
}

/// Per object and light (the first 64), the objects that may shadow the object's surface
/// from that light (itself included where it can); empty where the scene is not analysed.
fn blockers(w: &World, shapes: &[Option<Shape>]) -> Vec<Vec<Vec<usize>>> {
    if shapes.is_empty() {
        return Vec::new();
    }
    let n = w.objects.len();
    (0..n)
        .map(|a| {
            w.lights
                .iter()
                .take(64)
                .map(|light| {
                    (0..n)
                        .filter(|&b| may_shadow(shapes, a, b, &light.kind))
                        .collect()
                })
                .collect()
        })
        .collect()
}

/// Per object, the lights that no object (itself included) can shadow on its surface.
fn unshadowed(w: &World, blockers: &[Vec<Vec<usize>>]) -> Vec<u64> {
    if blockers.is_empty() {
        return vec![0; w.objects.len()];
    }
    blockers
        .iter()
        .map(|per_light| {
            per_light
                .iter()
                .enumerate()
                .filter(|(_, b)| b.is_empty())
                .fold(0u64, |mask, (li, _)| mask | 1 << li)
        })
        .collect()
}

/// Per object and point light that something may shadow it from (`object × lights +
/// light`), the cones from the light around every such object, where each of them is
/// bounded and there are at most `MAX_CONES`; and the cones themselves.
type ConeLists = (Vec<Option<(u32, u32)>>, Vec<BlockerCone>);

fn blocker_cones(w: &World, shapes: &[Option<Shape>], blockers: &[Vec<Vec<usize>>]) -> ConeLists {
    let (mut lists, mut cones) = (Vec::new(), Vec::new());
    if blockers.is_empty() {
        return (lists, cones);
    }
    for per_light in blockers {
        for (li, light) in w.lights.iter().enumerate() {
            let list = match (light.kind, per_light.get(li)) {
                (LightKind::Point { position }, Some(b))
                    if !b.is_empty() && b.len() <= MAX_CONES =>
                {
                    let around: Option<Vec<BlockerCone>> = b
                        .iter()
                        .map(|&k| {
                            let (c, r) = shapes[k]?.ball()?;
                            BlockerCone::new(position, c, r)
                        })
                        .collect();
                    around.map(|v| {
                        let first = cones.len() as u32;
                        cones.extend_from_slice(&v);
                        (first, v.len() as u32)
                    })
                }
                _ => None,
            };
            lists.push(list);
        }
    }
    (lists, cones)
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
            Shape::Plane(..) | Shape::Sphere { .. } => false,
            Shape::Bounded { convex, .. } => !convex,
        };
    }
    match (sa, sb) {
        // A plane blocks only points on the other side of it from the light: for a sphere,
        // only if its lit cap reaches there; for other solids, if their box does.
        (_, Shape::Plane(n, c)) => {
            let Some(bounds) = sa.bounds() else {
                return plane_may_shadow_plane(sa, n, c, light);
            };
            if let Shape::Sphere { center, radius, .. } = sa
                && cap_clear_of_plane(center, radius, n, c, light)
            {
                return false;
            }
            let side = light_side(n, c, light);
            side == 0.0
                || corners(&bounds)
                    .iter()
                    .any(|p| (p.dot(n) + c) * side <= 0.0)
        }
        (Shape::Plane(..), _) => true,
        // A bounded blocker must touch the region between the receiver and the light, and a
        // sphere the cone from the light around a receiving sphere.
        _ => {
            if let (
                Shape::Sphere {
                    center: ca,
                    radius: ra,
                    ..
                },
                Shape::Sphere {
                    center: cb,
                    radius: rb,
                    ..
                },
            ) = (sa, sb)
                && cones_apart(ca, ra, cb, rb, light)
            {
                return false;
            }
            match (sa.bounds(), sb.bounds()) {
                (Some(ra), Some(rb)) => swept(&ra, light).overlaps(&rb),
                _ => true,
            }
        }
    }
}

/// Parallel planes with the receiver on the light's side cannot interfere.
fn plane_may_shadow_plane(sa: Shape, nb: DVec3, cb: f64, light: &LightKind) -> bool {
    let Shape::Plane(na, ca) = sa else {
        return true;
    };
    let side = light_side(nb, cb, light);
    let parallel = na.cross(nb).length() == 0.0;
    let offset = if na.dot(nb) > 0.0 { cb - ca } else { cb + ca };
    !(parallel && side != 0.0 && offset * side > 0.0)
}

/// Whether every feeler from the lit cap of sphere (c, r) towards `light` stays on the
/// light's side of the plane p·n + k = 0, so the plane cannot block it. The cap is the points
/// c + r·u with u·a ≥ cos θ (a the way from c to a point light at distance d, cos θ = r/d; for
/// a directional light a = the way to it and θ = 90°): where the light's ray meets the sphere
/// from outside. Its lowest point over the plane is at the angle φ + θ from the normal (φ the
/// angle between n and a), at most π: c·n + k + r·cos(min(π, φ + θ)). The segment from a cap
/// point to a point light has both ends on the light's side, so all of it is there; a
/// directional light's feeler goes along `to_light`, away from the plane.
fn cap_clear_of_plane(c: DVec3, r: f64, n: DVec3, k: f64, light: &LightKind) -> bool {
    let side = light_side(n, k, light);
    if side == 0.0 {
        return false;
    }
    let (n, k) = (n * side, k * side);
    // θ by its cosine r/d (the complement of the cone's half-angle from the light).
    let (a, cos_t, m) = match *light {
        LightKind::Point { position } => {
            if !cone::measurable(position - c) {
                return false;
            }
            let d = (position - c).length();
            if !(d > r) {
                return false;
            }
            (
                (position - c) / d,
                r / d,
                c.abs().max_element() + r + position.abs().max_element(),
            )
        }
        LightKind::Directional { to_light, .. } => (to_light, 0.0, c.abs().max_element() + r),
    };
    // cos(min(π, φ + θ)).
    let cos_sum =
        cone::cos_of_sum(HalfAngle::of_cos(n.dot(a)), HalfAngle::of_cos(cos_t)).unwrap_or(-1.0);
    let lowest = c.dot(n) + k + r * (cos_sum - trig_slack());
    lowest > tracer_slack(m + k.abs())
}

/// Whether sphere (cb, rb) cannot block any feeler from sphere (ca, ra) to a point light:
/// every such segment lies in the cone from the light around ca of half-angle asin(ra/da),
/// and the blocker in the cone around cb of half-angle asin(rb/db). Cones whose axes are
/// further apart than the two half-angles meet only at the light, which no feeler reaches
/// (it stops short of it) and the blocker does not hold (db > rb). Nor can a blocker wholly
/// beyond the lit cap's farthest point from the light (the tangent length √(da² − ra²)).
/// Directional lights are left to the box test.
fn cones_apart(ca: DVec3, ra: f64, cb: DVec3, rb: f64, light: &LightKind) -> bool {
    let LightKind::Point { position: l } = *light else {
        return false;
    };
    if !(cone::measurable(ca - l) && cone::measurable(cb - l)) {
        return false;
    }
    let (da, db) = ((ca - l).length(), (cb - l).length());
    if !(da > ra && db > rb) {
        return false;
    }
    let (half_a, half_b) = (
        HalfAngle::around_ball(ra, da),
        HalfAngle::around_ball(rb, db),
    );
    let m = l.abs().max_element() + ca.abs().max_element() + cb.abs().max_element() + ra + rb;
    // The tangent length da·cos α, without squaring da.
    if db - rb > da * half_a.cos + tracer_slack(m) * 2.0 {
        return true;
    }
    let cos_g = ((ca - l) / da).dot((cb - l) / db);
    // The feeler and blocker may sit off their exact cones by the tracer's rounding, as an
    // angle: that distance over the distance from the light.
    let off = tracer_slack(m) / da + tracer_slack(m) / db;
    cone::apart(cos_g, half_a, half_b, off)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Plane, Sphere};
    use crate::math::{Ray, Rng, gamma, offset_origin};

    /// Points of sphere `s`'s lit cap as the tracer finds them (a ray from the light to a
    /// point of the cap, its hit and error bound) and the feelers the tracer casts from them
    /// back to the light (`Tracer::feeler`): their origin off the surface, their direction,
    /// their stopping distance.
    fn feelers(s: &Sphere, light: DVec3, rng: &mut Rng, n: usize) -> Vec<(Ray, f64)> {
        let mut out = Vec::new();
        let a = (light - s.center).normalize();
        while out.len() < n {
            let u = (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5).normalize();
            // Near the cap's rim most often, where a blocker comes closest.
            let u = (u + a * (rng.next_f64() * 0.3)).normalize();
            let ray = Ray::new(light, (s.center + u * s.radius - light).normalize());
            let Some(h) = s.intersect(&ray, f64::INFINITY) else {
                continue;
            };
            let surf = s.surface(&ray, h.t);
            let toward = light - surf.p;
            if surf.n.dot(toward) <= 0.0 {
                continue;
            }
            let origin = offset_origin(surf.p, surf.p_err, surf.n, toward);
            let d = light - origin;
            let len = d.length();
            out.push((Ray::new(origin, d / len), len * (1.0 - gamma(4))));
        }
        out
    }

    /// For random spheres, planes and lights at scales from 1e-100 to 1e100: wherever the
    /// analysis says a plane or a second sphere cannot shadow a sphere's lit cap, no feeler
    /// the tracer casts from it is blocked; and both verdicts come often (the tests decide
    /// something).
    #[test]
    fn what_cannot_shadow_a_sphere_blocks_none_of_its_feelers() {
        let mut rng = Rng::for_pixel(17, 3, 5);
        let (mut clear, mut not_clear, mut blocked) = ([0; 2], [0; 2], [0u32; 2]);
        for scale in [1e-100, 1e-3, 1.0, 7.0, 1e5, 1e100] {
            for _ in 0..300 {
                let mut v = || DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64());
                let (c, r) = (v() * 4.0 * scale, (0.2 + v().x) * scale);
                let light = (v() * 10.0 + DVec3::new(-5.0, 2.0, -5.0)) * scale;
                let receiver = Sphere {
                    center: c,
                    radius: r,
                };
                if (light - c).length() <= r * 1.01 {
                    continue;
                }
                // A plane under the sphere, tilted, from a little below its lowest point to
                // halfway up (the light may be under it too).
                let n = (DVec3::Y + (v() - 0.5) * 0.6).normalize();
                let plane = Plane::new(n, -(c.dot(n) - r * (1.02 - 0.52 * v().x)));
                let b = Sphere {
                    center: c + (v() - 0.5) * 6.0 * scale,
                    radius: (0.2 + v().x) * scale,
                };
                let point = LightKind::Point { position: light };
                let cases = [
                    cap_clear_of_plane(c, r, plane.n, plane.c, &point),
                    cones_apart(c, r, b.center, b.radius, &point),
                ];
                for (k, verdict) in cases.into_iter().enumerate() {
                    match verdict {
                        true => clear[k] += 1,
                        false => not_clear[k] += 1,
                    }
                    for (ray, t_max) in feelers(&receiver, light, &mut rng, 40) {
                        let hit = match k {
                            0 => plane.intersect(&ray, t_max).is_some(),
                            _ => b.intersect(&ray, t_max).is_some(),
                        };
                        assert!(
                            !(hit && verdict),
                            "case {k} at scale {scale}: {c} {r} {light} {ray:?}"
                        );
                        blocked[k] += hit as u32;
                    }
                }
            }
        }
        assert!(
            clear.iter().chain(&not_clear).all(|&n| n > 100),
            "{clear:?} {not_clear:?}"
        );
        // Where the analysis cannot rule a blocker out, the feelers often do meet it.
        assert!(blocked.iter().all(|&n| n > 1000), "{blocked:?}");
    }

    /// For random lights, receiving spheres and blockers (a sphere and a box, each by its
    /// ball) at scales from 1e-100 to 1e100, receivers up to 1e12 times further from the light
    /// than the blocker, and blockers placed to graze one feeler's path (their distance from
    /// it their radius times 1 ± 10⁻ᵏ, k up to 16): no feeler a blocker's cone clears meets
    /// the blocker, and both verdicts come often.
    #[test]
    fn a_feeler_outside_a_blockers_cone_never_meets_it() {
        let mut rng = Rng::for_pixel(23, 7, 11);
        let (mut cleared, mut kept, mut met) = ([0u32; 2], [0u32; 2], [0u32; 2]);
        for scale in [1e-100, 1e-3, 1.0, 7.0, 1e5, 1e100] {
            for far in [1.0, 1e3, 1e6, 1e12] {
                for _ in 0..60 {
                    let mut v = || DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64());
                    let light = (v() * 10.0 + DVec3::new(-5.0, 2.0, -5.0)) * scale;
                    let (c, r) = (
                        light + (v() - 0.5) * 8.0 * scale * far,
                        (0.2 + v().x) * scale,
                    );
                    if (light - c).length() <= r * 1.01 {
                        continue;
                    }
                    let receiver = Sphere {
                        center: c,
                        radius: r,
                    };
                    let paths = feelers(&receiver, light, &mut rng, 24);
                    let (ray0, t0) = paths[0];
                    // Within a few radii of the light, along the first feeler's path.
                    let rb = (0.05 + 0.3 * rng.next_f64()) * scale;
                    let along = light - ray0.dir * (rb * (1.5 + 4.0 * rng.next_f64())).min(t0);
                    let w = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5;
                    let perp = (w - ray0.dir * w.dot(ray0.dir)).normalize();
                    let rel = 10f64.powi(-(rng.below(17) as i32));
                    let off = rb * (1.0 + (rng.next_f64() - 0.5) * 2.0 * rel);
                    let center = along + perp * off;
                    let ball = Sphere { center, radius: rb };
                    let h = DVec3::splat(rb / 3f64.sqrt());
                    let bounds = Aabb::new(center - h, center + h);
                    let cube = crate::geometry::AxisBox { bounds };
                    let shapes = [
                        Shape::Sphere {
                            bounds: ball.bounds(),
                            center,
                            radius: rb,
                        },
                        Shape::Bounded {
                            bounds,
                            convex: true,
                        },
                    ];
                    for (k, shape) in shapes.iter().enumerate() {
                        let (bc, br) = shape.ball().unwrap();
                        let Some(cone) = BlockerCone::new(light, bc, br) else {
                            continue;
                        };
                        for &(ray, t_max) in &paths {
                            let hit = match k {
                                0 => ball.intersect(&ray, t_max).is_some(),
                                _ => cube.intersect(&ray, t_max).is_some(),
                            };
                            let clear = cone.clears(ray.dir, t_max);
                            assert!(
                                !(hit && clear),
                                "shape {k}, scale {scale}, far {far}: {center} {rb} {light} {ray:?}"
                            );
                            cleared[k] += clear as u32;
                            kept[k] += !clear as u32;
                            met[k] += hit as u32;
                        }
                    }
                }
            }
        }
        assert!(
            cleared.iter().chain(&kept).all(|&n| n > 2000),
            "{cleared:?} {kept:?}"
        );
        assert!(met.iter().all(|&n| n > 300), "{met:?}");
    }

    #[test]
    fn a_sphere_resting_on_a_floor_lit_from_above_is_not_shadowed_by_it() {
        let point = LightKind::Point {
            position: DVec3::new(-4.0, 8.0, -6.0),
        };
        // The Whitted scene's glass ball on its floor: the lit cap is above y = 0.4.
        let (c, r) = (DVec3::new(-0.6, 1.0, -0.8), 1.0);
        assert!(cap_clear_of_plane(c, r, DVec3::Y, 0.0, &point));
        // Lit from beside, low, the cap reaches below y = 0.2 (though not down to 0).
        let low = LightKind::Point {
            position: DVec3::new(-40.0, 0.5, -0.8),
        };
        assert!(!cap_clear_of_plane(c, r, DVec3::Y, -0.2, &low));
        assert!(cap_clear_of_plane(c, r, DVec3::Y, -0.2, &point));
        assert!(cap_clear_of_plane(c, r, DVec3::Y, 0.0, &low));
        // Its mirror ball neighbour is 1.1° clear of the glass ball's cone from the light.
        assert!(cones_apart(DVec3::new(1.0, 1.3, 2.2), 1.3, c, r, &point));
        assert!(!cones_apart(DVec3::new(1.0, 1.3, 2.2), 1.6, c, r, &point));
        // Scaled down to 1e-170, lengths lose their digits to underflow: no answer.
        let k = 1e-170;
        let tiny = LightKind::Point {
            position: DVec3::new(-4.0, 8.0, -6.0) * k,
        };
        assert!(!cap_clear_of_plane(c * k, r * k, DVec3::Y, 0.0, &tiny));
        let mirror = DVec3::new(1.0, 1.3, 2.2) * k;
        assert!(!cones_apart(mirror, 1.3 * k, c * k, r * k, &tiny));
        assert!(cones_apart(
            mirror * 1e20,
            1.3e-150,
            c * 1e20,
            1e-150,
            &LightKind::Point {
                position: DVec3::new(-4.0, 8.0, -6.0) * 1e-150,
            }
        ));
    }
}
