//! The one recursive tracer of the contract's Shading section, generic over a recorder.

use super::record::{HitRecord, NodeStart, RayKind, Recorder, ShadowRecord, Termination};
use super::stats::Stats;
use super::world::{LightKind, PrimRef, World};
use crate::accel::Visit;
use crate::material::{Material, fresnel_dielectric, reflect, refract};
use crate::math::{DVec3, Ray, Rgb, gamma, offset_origin};
use std::sync::atomic::{AtomicBool, Ordering};

/// Nested transparent media the ray is inside, innermost last (material indices). Fixed
/// size so spawning a ray allocates nothing; deeper nesting than this is treated as leaving
/// into the innermost medium still recorded.
#[derive(Clone, Copy, Debug)]
pub struct Media {
    stack: [u32; Media::CAP],
    len: u8,
}

impl Media {
    const CAP: usize = 8;
    pub const EMPTY: Media = Media {
        stack: [0; Media::CAP],
        len: 0,
    };

    #[inline]
    fn ior(&self, world: &World, channel: usize) -> f64 {
        match self.len {
            0 => 1.0,
            n => world.materials[self.stack[n as usize - 1] as usize]
                .ior
                .channel(channel),
        }
    }
    #[inline]
    fn entered(mut self, material: u32) -> Media {
        if (self.len as usize) < Media::CAP {
            self.stack[self.len as usize] = material;
            self.len += 1;
        }
        self
    }
    #[inline]
    fn left(mut self, material: u32) -> Media {
        let n = self.len as usize;
        if let Some(i) = self.stack[..n].iter().rposition(|&m| m == material) {
            self.stack.copy_within(i + 1..n, i);
            self.len -= 1;
        }
        self
    }
}

/// Everything a ray inherits from its parent.
#[derive(Clone, Copy, Debug)]
pub struct RayState {
    pub kind: RayKind,
    pub channel: Option<u8>,
    pub depth: u32,
    pub weight: Rgb,
    pub coefficient: Rgb,
    pub media: Media,
    pub ior: Option<(f64, f64)>,
}

impl RayState {
    pub fn primary() -> Self {
        RayState {
            kind: RayKind::Primary,
            channel: None,
            depth: 0,
            weight: Rgb::WHITE,
            coefficient: Rgb::WHITE,
            media: Media::EMPTY,
            ior: None,
        }
    }
}

pub struct Tracer<'w> {
    pub world: &'w World,
    pub stats: Stats,
    /// Per light, the last opaque primitive that blocked a shadow ray to it: neighbouring
    /// shadow rays are usually blocked by the same one, so it is tried before the BVH.
    shadow_cache: Vec<Option<PrimRef>>,
    /// Scratch of `transmittance`.
    seen_transparent: Vec<u32>,
    /// A render's cancel flag: once set, `primary` returns black at once (the caller then
    /// throws the image away), so a cancel waits for one sample, not for a row of them.
    cancel: Option<&'w AtomicBool>,
}

impl<'w> Tracer<'w> {
    pub fn new(world: &'w World) -> Self {
        Tracer {
            world,
            stats: Stats::default(),
            shadow_cache: vec![None; world.lights.len()],
            seen_transparent: Vec::new(),
            cancel: None,
        }
    }

    /// A tracer whose `primary` stops tracing once `cancel` is set.
    pub fn cancellable(world: &'w World, cancel: Option<&'w AtomicBool>) -> Self {
        Tracer {
            cancel,
            ..Tracer::new(world)
        }
    }

    /// Whether the render this tracer works for was cancelled.
    #[inline]
    pub fn cancelled(&self) -> bool {
        self.cancel.is_some_and(|c| c.load(Ordering::Relaxed))
    }

    /// The colour of the primary ray through film position (px, py). Once the render is
    /// cancelled this is black without tracing (checked here, per sample, not per ray).
    #[inline]
    pub fn primary<R: Recorder>(&mut self, px: f64, py: f64, rec: &mut R) -> Rgb {
        if self.cancelled() {
            return Rgb::BLACK;
        }
        let ray = self.world.camera.ray(px, py);
        self.trace(&ray, RayState::primary(), rec)
    }

    /// The colour seen along `ray`: step 1–5 of the contract's `intensity`.
    pub fn trace<R: Recorder>(&mut self, ray: &Ray, st: RayState, rec: &mut R) -> Rgb {
        let world = self.world;
        let s = &world.settings;
        if rec.exhausted() {
            return world.background;
        }
        rec.begin(NodeStart {
            kind: st.kind,
            channel: st.channel,
            depth: st.depth,
            weight: st.weight,
            coefficient: st.coefficient,
            ray,
            ior: st.ior,
        });
        if st.depth > s.max_depth {
            self.stats.terminated.max_depth += 1;
            rec.end(world.background, Some(Termination::MaxDepth));
            return world.background;
        }
        if st.weight.max_channel() < s.min_weight {
            self.stats.terminated.min_weight += 1;
            rec.end(world.background, Some(Termination::MinWeight));
            return world.background;
        }
        match st.kind {
            RayKind::Primary => self.stats.rays.primary += 1,
            RayKind::Reflection => self.stats.rays.reflection += 1,
            RayKind::Refraction => self.stats.rays.refraction += 1,
        }

        let Some(hit) = world.geometry.closest(ray, f64::INFINITY) else {
            self.stats.terminated.miss += 1;
            let c = self.escaped(ray.dir);
            rec.end(c, Some(Termination::Miss));
            return c;
        };

        let surf = world.geometry.surface(ray, &hit);
        let object = world.geometry.object(hit.prim);
        let info = &world.objects[object as usize];
        let mat_index = info.material;
        let mat = &world.materials[mat_index as usize];
        let inside = ray.dir.dot(surf.n) > 0.0;
        let (ng, ns) = if inside {
            (-surf.n, -surf.ns)
        } else {
            (surf.n, surf.ns)
        };
        // An interpolated normal can tilt away from the viewer at a silhouette; shade with
        // the geometric one there, as refraction needs a normal facing the ray.
        let ns = if ray.dir.dot(ns) < 0.0 { ns } else { ng };
        if R::RECORDS {
            rec.hit(HitRecord {
                object,
                name: info.name.as_deref(),
                primitive: if info.is_mesh {
                    world.geometry.mesh_triangle(hit.prim)
                } else {
                    None
                },
                t: hit.local.t,
                point: surf.p,
                normal: ns,
                inside,
                material: &world.material_names[mat_index as usize],
            });
        }

        let base = match &mat.texture {
            Some(tex) => {
                // Nudged inside the surface by the error bound, so a plane on a cell boundary
                // reads one cell and never flickers.
                let p_in = offset_origin(surf.p, surf.p_err, surf.n, -surf.n);
                mat.color * tex.at(p_in)
            }
            None => mat.color,
        };

        let local = self.local(
            ray,
            &surf.p,
            surf.p_err,
            ng,
            ns,
            mat,
            base,
            (!inside).then_some(object),
            rec,
        );
        rec.local(local);
        let mut color = local;

        // Coefficients of the recursive rays (the contract's Ks / Kt, or the Fresnel split).
        let spec_total = mat.specular + mat.transmission;
        let mut refl_coef = if mat.fresnel {
            Rgb::BLACK
        } else {
            Rgb::splat(mat.specular)
        };
        let v = ray.dir;
        // Only a specular or transmissive material can spawn a reflected ray (Ks, Fresnel or
        // TIR); a diffuse hit skips the mirror direction.
        let refl_dir = if mat.specular > 0.0 || mat.transmission > 0.0 {
            reflect(v, ns).normalize()
        } else {
            v
        };

        // The medium past the surface: a volume is entered or left, a thin surface only bends
        // the ray. Worked out only for the materials that need it.
        let media_after = || {
            if !info.encloses {
                st.media
            } else if inside {
                st.media.left(mat_index)
            } else {
                st.media.entered(mat_index)
            }
        };
        // Indices of refraction on this side and the far side, for channel c.
        let iors = |c: usize, after: &Media| {
            if inside {
                (mat.ior.channel(c), after.ior(world, c))
            } else {
                (st.media.ior(world, c), mat.ior.channel(c))
            }
        };

        if mat.fresnel && mat.transmission == 0.0 && mat.specular > 0.0 {
            // An opaque Fresnel surface: Ks + Kt = Ks, reflected by F (nothing refracts, Kt
            // being 0); F per channel for an ior triple.
            let after = media_after();
            let reflectance = |c: usize| {
                let (n1, n2) = iors(c, &after);
                match refract(v, ns, n1, n2) {
                    Some((_, cos_t)) => fresnel_dielectric(-v.dot(ns), cos_t, n1, n2),
                    None => 1.0,
                }
            };
            refl_coef = match st.channel {
                Some(c) => Rgb::splat(reflectance(c as usize)),
                None if mat.ior.is_dispersive() => Rgb(std::array::from_fn(reflectance)),
                None => Rgb::splat(reflectance(0)),
            } * mat.specular;
        }

        if mat.transmission > 0.0 {
            let dispersive = st.channel.is_none() && mat.ior.is_dispersive();
            let media_after = media_after();
            let channels: &[usize] = if dispersive {
                &[0, 1, 2]
            } else {
                match st.channel {
                    Some(0) | None => &[0],
                    Some(1) => &[1],
                    Some(_) => &[2],
                }
            };
            for &c in channels {
                let (n1, n2) = iors(c, &media_after);
                // The channels this refracted ray carries: one for a split, all otherwise.
                let mask = |x: Rgb| {
                    if dispersive || st.channel.is_some() {
                        x.only(c)
                    } else {
                        x
                    }
                };
                match refract(v, ns, n1, n2) {
                    None => {
                        // Total internal reflection: the refracted weight goes to reflection.
                        let add = mask(Rgb::splat(if mat.fresnel {
                            spec_total
                        } else {
                            mat.transmission
                        }));
                        refl_coef += add;
                        self.stats.terminated.total_internal_reflection += 1;
                        if R::RECORDS {
                            let r = Ray::new(surf.p, refl_dir);
                            rec.begin(NodeStart {
                                kind: RayKind::Refraction,
                                channel: dispersive.then_some(c as u8).or(st.channel),
                                depth: st.depth + 1,
                                weight: Rgb::BLACK,
                                coefficient: Rgb::BLACK,
                                ray: &r,
                                ior: Some((n1, n2)),
                            });
                            rec.end(Rgb::BLACK, Some(Termination::TotalInternalReflection));
                        }
                    }
                    Some((t_dir, cos_t)) => {
                        let kt = if mat.fresnel {
                            let f = fresnel_dielectric(-v.dot(ns), cos_t, n1, n2);
                            refl_coef += mask(Rgb::splat(spec_total * f));
                            spec_total * (1.0 - f)
                        } else {
                            mat.transmission
                        };
                        let coef = mask(Rgb::splat(kt));
                        let origin = offset_origin(surf.p, surf.p_err, ng, t_dir);
                        let child = RayState {
                            kind: RayKind::Refraction,
                            channel: if dispersive {
                                Some(c as u8)
                            } else {
                                st.channel
                            },
                            depth: st.depth + 1,
                            weight: st.weight * coef,
                            coefficient: coef,
                            media: media_after,
                            ior: Some((n1, n2)),
                        };
                        let c_col = self.trace(&Ray::new(origin, t_dir), child, rec);
                        color += coef * c_col;
                    }
                }
            }
        }

        if !refl_coef.is_black() {
            let refl_coef = match st.channel {
                Some(c) => refl_coef.only(c as usize),
                None => refl_coef,
            };
            let origin = offset_origin(surf.p, surf.p_err, ng, refl_dir);
            let child = RayState {
                kind: RayKind::Reflection,
                channel: st.channel,
                depth: st.depth + 1,
                weight: st.weight * refl_coef,
                coefficient: refl_coef,
                media: st.media,
                ior: None,
            };
            let r_col = self.trace(&Ray::new(origin, refl_dir), child, rec);
            color += refl_coef * r_col;
        }

        rec.end(color, None);
        color
    }

    /// A ray that left the scene: the first directional light whose disc holds its
    /// direction, else the background.
    #[inline]
    fn escaped(&self, dir: DVec3) -> Rgb {
        let world = self.world;
        if world.features.visible_lights {
            for l in &world.lights {
                if let LightKind::Directional {
                    to_light,
                    cos_radius,
                } = l.kind
                    && dir.dot(to_light) >= cos_radius
                {
                    return l.color;
                }
            }
        }
        world.background
    }

    /// The Phong local term with shadow feelers.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn local<R: Recorder>(
        &mut self,
        ray: &Ray,
        p: &DVec3,
        p_err: DVec3,
        ng: DVec3,
        ns: DVec3,
        mat: &Material,
        base: Rgb,
        // The object hit from outside (None from inside: a solid can shadow its own inner
        // surface, so the per-object shortcut below does not apply there).
        outside_of: Option<u32>,
        rec: &mut R,
    ) -> Rgb {
        let world = self.world;
        let mut local = base * world.ambient * mat.ambient;
        let view = -ray.dir;
        for (li, light) in world.lights.iter().enumerate() {
            let (to_light, distance) = match light.kind {
                LightKind::Point { position } => {
                    let d = position - *p;
                    let len = d.length();
                    (d / len, Some(len))
                }
                LightKind::Directional { to_light, .. } => (to_light, None),
            };
            let n_dot_l = ns.dot(to_light);
            if n_dot_l <= 0.0 {
                continue;
            }
            // Nothing can stand between this surface and this light (see scene::features):
            // the feeler's answer is known without casting it.
            let unshadowed = outside_of.is_some_and(|o| world.features.unshadowed(o, li));
            if unshadowed && !R::RECORDS {
                // WHITE × colour is the colour exactly: the same bits as the cast path.
                local += Rgb::WHITE
                    * light.color
                    * self.diffuse_and_highlight(mat, base, n_dot_l, to_light, ns, view);
                continue;
            }
            let origin = offset_origin(*p, p_err, ng, to_light);
            let (dir, t_max) = match (light.kind, distance) {
                (LightKind::Point { position }, Some(_)) => {
                    let d = position - origin;
                    let len = d.length();
                    // Stop short of the light by the rounding bound of |light − origin|
                    // (subtract, square, sum, root: γ₄), so nothing at the light's own
                    // position can count as an occluder.
                    (d / len, len * (1.0 - gamma(4)))
                }
                _ => (to_light, f64::INFINITY),
            };
            let (vis, occluder) = if unshadowed {
                (Rgb::WHITE, None)
            } else {
                self.stats.rays.shadow += 1;
                self.transmittance::<R>(li, &Ray::new(origin, dir), t_max)
            };
            if R::RECORDS {
                rec.shadow(ShadowRecord {
                    light: li,
                    direction: dir,
                    distance,
                    occluded_by: occluder,
                    transmittance: vis,
                });
            }
            if vis.is_black() {
                continue;
            }
            local += vis
                * light.color
                * self.diffuse_and_highlight(mat, base, n_dot_l, to_light, ns, view);
        }
        local
    }

    /// Kd·base·(N·L) + Ks·max(0, R_L·V)^S for one light.
    #[inline]
    fn diffuse_and_highlight(
        &self,
        mat: &Material,
        base: Rgb,
        n_dot_l: f64,
        to_light: DVec3,
        ns: DVec3,
        view: DVec3,
    ) -> Rgb {
        let diffuse = base * (mat.diffuse * n_dot_l);
        let highlight = if mat.specular > 0.0 {
            mat.specular
                * reflect(-to_light, ns)
                    .dot(view)
                    .max(0.0)
                    .powf(mat.shininess)
        } else {
            0.0
        };
        diffuse + Rgb::splat(highlight)
    }

    /// Shadow-ray transmittance over (0, t_max): zero at an opaque occluder, else the product
    /// of transmission × colour of each transparent object passed (each object once). With
    /// a recording recorder the nearest opaque occluder is found, for the ray tree.
    #[inline]
    fn transmittance<R: Recorder>(
        &mut self,
        light: usize,
        ray: &Ray,
        t_max: f64,
    ) -> (Rgb, Option<u32>) {
        let world = self.world;
        // Any opaque occluder gives the same answer, so the cached one may answer first
        // (not when recording: the tree names the nearest).
        if !R::RECORDS
            && let Some(p) = self.shadow_cache[light]
            && world.geometry.intersect(p, ray, t_max).is_some()
        {
            return (Rgb::BLACK, Some(world.geometry.object(p)));
        }
        // Nothing in the scene lets light through: the first hit decides, with no material
        // lookups (the specialised path for opaque scenes).
        if !R::RECORDS && !world.features.transmissive {
            let mut blocker: Option<PrimRef> = None;
            world.geometry.each_hit(ray, t_max, |prim, _| {
                blocker = Some(prim);
                Visit::Stop
            });
            return match blocker {
                Some(p) => {
                    self.shadow_cache[light] = Some(p);
                    (Rgb::BLACK, Some(world.geometry.object(p)))
                }
                None => (Rgb::WHITE, None),
            };
        }
        let mut blocker: Option<PrimRef> = None;
        let mut vis = Rgb::WHITE;
        // Transparent objects already counted (a solid is crossed twice); a buffer kept by
        // the tracer, so after the first rays it never allocates.
        let seen = &mut self.seen_transparent;
        seen.clear();
        let mut nearest_opaque: Option<(f64, u32)> = None;
        world.geometry.each_hit(ray, t_max, |prim, t| {
            let object = world.geometry.object(prim);
            let mat = world.material_of(object);
            if !mat.is_transparent() {
                if !R::RECORDS {
                    nearest_opaque = Some((t, object));
                    blocker = Some(prim);
                    return Visit::Stop;
                }
                if nearest_opaque.is_none_or(|(t0, _)| t < t0) {
                    nearest_opaque = Some((t, object));
                }
                return Visit::Continue;
            }
            if seen.contains(&object) {
                return Visit::Continue;
            }
            seen.push(object);
            vis *= mat.shadow_filter();
            Visit::Continue
        });
        if blocker.is_some() {
            self.shadow_cache[light] = blocker;
        }
        match nearest_opaque {
            Some((_, o)) => (Rgb::BLACK, Some(o)),
            None => (vis, None),
        }
    }
}
