//! The local term of the contract's step 4: ambient, and per light the diffuse and highlight
//! terms weighted by the shadow feeler's transmittance.

use super::record::{Recorder, ShadowRecord};
use super::tracer::{Site, Tracer};
use super::world::{Light, LightKind, PrimRef, World};
use crate::accel::{PACKET, Visit};
use crate::material::{Checker, Material, reflect};
use crate::math::{DVec3, Ray, Rgb, gamma, offset_origin};

/// The most a feeler's transmittance may grow to. Each transparent object it passes
/// multiplies it by Kt × colour, up to 1000 (`scene::rules`), so a feeler through many of them
/// could overflow to ∞ however few levels of recursion there are. Held here, a light's term
/// stays below 1e12 × 1e50 and the scene's colours below the bound `scene::rules` derives,
/// times 1e50: under 1e300. Only a feeler through a chain of objects with Kt × colour above 1
/// (which no physical material has) can reach it.
pub(super) const MAX_TRANSMITTANCE: f64 = 1e50;

/// The way from a hit point to a light it faces.
struct Aim {
    /// Unit.
    to_light: DVec3,
    /// Unnormalised: its sign against the normal picks the feeler's side (see `Tracer::aim`).
    toward: DVec3,
    /// To a point light.
    distance: Option<f64>,
    n_dot_l: f64,
}

impl Tracer<'_> {
    /// The base colour at the hit: the material's colour (a mesh's interpolated vertex
    /// colour in its stead, where the mesh has them) times its texture, read just inside the
    /// surface (see `Checker::at`). A sheet has no inside: its cells are read behind the
    /// orientation of its normal whose largest component is positive, whichever way it is
    /// wound and from whichever side it is seen.
    #[inline]
    fn base(&self, site: &Site, mat: &Material) -> Rgb {
        let color = self.untextured_base(site.prim, site.inner, site.uv, mat);
        match &mat.texture {
            // Read in the object's own space: the pattern moves with the object (the scene
            // point, where nothing is placed).
            Some(tex) if self.world.features.placed => self.placed_base(site, color, tex),
            Some(tex) => {
                color * Self::checker(tex, site.surf.p, site.surf.p_err, site.surf.n, site)
            }
            None => color,
        }
    }

    /// `base` before the texture: the material's colour, or the mesh's vertex colour at
    /// barycentrics `uv` of the triangle hit (`prim`, `inner` inside an instance).
    #[inline(always)]
    pub(super) fn untextured_base(
        &self,
        prim: PrimRef,
        inner: u32,
        uv: [f64; 2],
        mat: &Material,
    ) -> Rgb {
        if self.world.features.colored {
            self.world
                .vertex_color(prim, inner, uv)
                .unwrap_or(mat.color)
        } else {
            mat.color
        }
    }

    #[inline(always)]
    pub(super) fn ambient_term(&self, base: Rgb, mat: &Material) -> Rgb {
        self.world.ambient_term(base, mat)
    }

    /// `base` in a scene with placed objects, out of line: the common case stays small.
    #[inline(never)]
    fn placed_base(&self, site: &Site, color: Rgb, tex: &Checker) -> Rgb {
        let at = self.world.texture_point(site.prim, &site.surf, site.object);
        color * Self::checker(tex, at.p, at.p_err, at.n, site)
    }

    /// The checker at point `p` (error box `p_err`) with outward normal `n`, in whatever space
    /// the three are given in.
    #[inline(always)]
    fn checker(tex: &Checker, p: DVec3, p_err: DVec3, n: DVec3, site: &Site) -> Rgb {
        let outward = if site.sheet {
            let a = n.abs();
            let k = if a.x >= a.y && a.x >= a.z {
                0
            } else if a.y >= a.z {
                1
            } else {
                2
            };
            if n[k] < 0.0 { -n } else { n }
        } else {
            n
        };
        tex.at(p, p_err, outward)
    }

    /// The way from surface point `p` with shading normal `ns` to `light`, or None where the
    /// surface faces away from it (no feeler, no light).
    #[inline(always)]
    fn aim(light: &Light, p: DVec3, ns: DVec3) -> Option<Aim> {
        // `toward` is the way to the light unnormalised: the feeler's side of the surface
        // is its sign against the normal, known before the square root and the division.
        // It can differ from the normalised direction's sign only where that dot product
        // is at the level of its own rounding, where neither side is the better one.
        let (to_light, distance, toward) = match light.kind {
            LightKind::Point { position } => {
                let d = position - p;
                let len = d.length();
                (d / len, Some(len), d)
            }
            LightKind::Directional { to_light, .. } => (to_light, None, to_light),
        };
        let n_dot_l = ns.dot(to_light);
        (n_dot_l > 0.0).then_some(Aim {
            to_light,
            distance,
            toward,
            n_dot_l,
        })
    }

    /// The shadow feeler toward `light` from the hit point `p` (error box `p_err`, geometric
    /// normal `ng`), and the distance it stops at.
    #[inline(always)]
    fn feeler(
        world: &World,
        light: &Light,
        p: DVec3,
        p_err: DVec3,
        ng: DVec3,
        aim: &Aim,
    ) -> (Ray, f64) {
        let origin = offset_origin(p, p_err, ng, aim.toward);
        let (dir, t_max) = match (light.kind, aim.distance) {
            (LightKind::Point { position }, Some(_)) => {
                let d = position - origin;
                let len = d.length();
                // Stop short of the light by the rounding bound of |light − origin|
                // (subtract, square, sum, root: γ₄), so nothing at the light's own
                // position can count as an occluder.
                (d / len, len * (1.0 - gamma(4)))
            }
            _ => (aim.to_light, f64::INFINITY),
        };
        (world.geometry.ray(origin, dir), t_max)
    }

    /// Whether the packet path may cast the shadow feelers of a packet's primary hits
    /// together (`cast_feelers`): an opaque scene (a feeler's answer is then one bit, found in
    /// any order), with a tree to walk, not recording.
    #[inline]
    pub(super) fn feelers_in_packets<R: Recorder>(&self) -> bool {
        let w = self.world;
        !R::RECORDS && !w.features.transmissive && w.geometry.use_bvh && !w.lights.is_empty()
    }

    /// The shadow feelers `local` would cast from each of `sites` (a packet's primary hits),
    /// cast light by light as packets: afterwards bit k of `feelers_blocked[light]` says
    /// whether site k's feeler to that light is blocked (where `local` casts one). The same
    /// feelers as `local` makes, the same answers as `transmittance` gives, so the colour is
    /// the same to the bit. The tree alone answers them: trying each feeler against the last
    /// blocker first (as `transmittance` does) cost more than the walk it saved, which the
    /// packet shares (sphereflake 4, 4 samples: 1.0% more instructions). A blocker found
    /// is still kept for the single feelers that follow.
    pub(super) fn cast_feelers(&mut self, sites: &[Option<Site>]) {
        let world = self.world;
        let n = sites.len().min(PACKET);
        // Filled again for each light, up to the count `m` of its feelers.
        let mut rays = [Ray::without_shear(DVec3::ZERO, DVec3::Z); PACKET];
        let mut t_max = [0.0; PACKET];
        let mut owner = [0u8; PACKET];
        for (li, light) in world.lights.iter().enumerate() {
            let mut blocked = 0u64;
            let mut m = 0;
            for (k, site) in sites[..n].iter().enumerate() {
                let Some(site) = site else { continue };
                let Some(aim) = Self::aim(light, site.surf.p, site.ns) else {
                    continue;
                };
                if !site.inside && world.features.unshadowed(site.object, li) {
                    continue;
                }
                let (ray, tm) =
                    Self::feeler(world, light, site.surf.p, site.surf.p_err, site.ng, &aim);
                // Outside every cone a blocker could be in: unblocked, as its bit says.
                if !site.inside && world.features.clear_by_cones(site.object, li, ray.dir, tm) {
                    continue;
                }
                (rays[m], t_max[m], owner[m]) = (ray, tm, k as u8);
                m += 1;
            }
            let (hit, blocker) = world.geometry.occluded_packet(&rays[..m], &t_max[..m]);
            let mut b = hit;
            while b != 0 {
                let j = b.trailing_zeros() as usize;
                b &= b - 1;
                blocked |= 1 << owner[j];
            }
            if blocker.is_some() {
                self.shadow_cache[li] = blocker;
            }
            self.feelers_blocked[li] = blocked;
        }
    }

    /// The Phong local term with shadow feelers. With `cast` = Some(k) the feelers were cast
    /// already, as site k of `cast_feelers`.
    ///
    /// The contract's local term, light by light, its shortcuts (known unshadowed, packets,
    /// cones) each a few lines in place: split up, the hot loop would carry its state across
    /// calls.
    #[inline]
    pub(super) fn local<R: Recorder>(
        &mut self,
        ray: &Ray,
        site: &Site,
        mat: &Material,
        cast: Option<usize>,
        rec: &mut R,
    ) -> Rgb {
        let world = self.world;
        let base = self.base(site, mat);
        let (p, p_err, ng, ns) = (site.surf.p, site.surf.p_err, site.ng, site.ns);
        // The object hit from outside (not from inside: a solid can shadow its own inner
        // surface, so the per-object shortcut below does not apply there).
        let outside_of = (!site.inside).then_some(site.object);
        let mut local = self.ambient_term(base, mat);
        let view = -ray.dir;
        for (li, light) in world.lights.iter().enumerate() {
            let Some(aim) = Self::aim(light, p, ns) else {
                continue;
            };
            // Nothing can stand between this surface and this light (see render::world::features):
            // the feeler's answer is known without casting it.
            let unshadowed = outside_of.is_some_and(|o| world.features.unshadowed(o, li));
            if unshadowed && !R::RECORDS {
                // WHITE × colour is the colour exactly: the same bits as the cast path.
                local += Rgb::WHITE
                    * light.color
                    * Self::diffuse_and_highlight(mat, base, aim.n_dot_l, aim.to_light, ns, view);
                continue;
            }
            // A surface this light cannot brighten (no diffuse term, and its highlight
            // turned away) takes nothing from it, seen or not: the feeler's answer would be
            // multiplied by zero, so it is not cast, nor counted where a packet cast it
            // (when recording it is, for the tree).
            if !R::RECORDS && Self::dark_to(mat, aim.to_light, ns, view) {
                continue;
            }
            // The feeler was cast already, with its neighbours' (`cast_feelers`; never when
            // recording): its answer is a bit, as in an opaque scene the answer is.
            if let Some(k) = cast {
                self.stats.rays.shadow += 1;
                if self.feelers_blocked[li] >> k & 1 == 0 {
                    local += Rgb::WHITE
                        * light.color
                        * Self::diffuse_and_highlight(
                            mat,
                            base,
                            aim.n_dot_l,
                            aim.to_light,
                            ns,
                            view,
                        );
                }
                continue;
            }
            let (feeler, t_max) = Self::feeler(world, light, p, p_err, ng, &aim);
            let dir = feeler.dir;
            let (vis, occluder) = if unshadowed {
                (Rgb::WHITE, None)
            } else {
                self.stats.rays.shadow += 1;
                // Tested against the cones of what could block it (`BlockerCone`): outside
                // them all it meets nothing, the answer its walk would give.
                if outside_of
                    .is_some_and(|o| world.features.clear_by_cones(o, li, feeler.dir, t_max))
                {
                    (Rgb::WHITE, None)
                } else {
                    self.transmittance::<R>(li, &feeler, t_max)
                }
            };
            if R::RECORDS {
                rec.shadow(ShadowRecord {
                    light: li,
                    direction: dir,
                    distance: aim.distance,
                    // Named as the ray tree names objects (an instance by what it copies).
                    occluded_by: occluder.map(|o| self.world.objects[o as usize].index),
                    transmittance: vis,
                });
            }
            if vis.is_black() {
                continue;
            }
            local += vis
                * light.color
                * Self::diffuse_and_highlight(mat, base, aim.n_dot_l, aim.to_light, ns, view);
        }
        local
    }

    /// Whether `diffuse_and_highlight` is exactly zero for this light: no diffuse term, and
    /// no highlight (none, or mirrored away from the eye with S > 0, where max(0, c)^S is 0).
    /// Then the light adds vis × colour × 0 = +0 to a non-negative sum: nothing, whatever the
    /// feeler would find.
    #[inline]
    fn dark_to(mat: &Material, to_light: DVec3, ns: DVec3, view: DVec3) -> bool {
        mat.diffuse == 0.0
            && (mat.specular == 0.0
                || (mat.shininess != 0.0 && reflect(-to_light, ns).dot(view) <= 0.0))
    }

    /// Kd·base·(N·L) + Ks·max(0, R_L·V)^S for one light.
    #[inline]
    fn diffuse_and_highlight(
        mat: &Material,
        base: Rgb,
        n_dot_l: f64,
        to_light: DVec3,
        ns: DVec3,
        view: DVec3,
    ) -> Rgb {
        let diffuse = base * (mat.diffuse * n_dot_l);
        let highlight = if mat.specular > 0.0 {
            let c = reflect(-to_light, ns).dot(view);
            // max(0, c)^S without calling pow where it is known: 0^S is 0 (S > 0) or 1 (S = 0,
            // as powf has it), and half the lights a surface faces mirror away from the eye.
            let h = if c > 0.0 {
                mat.highlight(c)
            } else if mat.shininess == 0.0 {
                1.0
            } else {
                0.0
            };
            mat.specular * h
        } else {
            0.0
        };
        diffuse + Rgb::splat(highlight)
    }

    /// Shadow-ray transmittance over (0, t_max): zero at an opaque occluder, else the product
    /// of transmission × colour of each transparent object passed (each object once). With
    /// a recording recorder the nearest opaque occluder is found, for the ray tree.
    ///
    /// The shadow feeler's three paths (a cached blocker, an opaque scene, the transparent
    /// walk) side by side, for the hot path.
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
        let mut met = |prim: PrimRef, object: u32, t: f64| {
            let mat = world.material_of(object);
            if !mat.is_transparent() {
                if !R::RECORDS {
                    nearest_opaque = Some((t, object));
                    // Tried first by the next feeler: only where any hit of it is opaque.
                    if world.geometry.one_object(prim) {
                        blocker = Some(prim);
                    }
                    return Visit::Stop;
                }
                if nearest_opaque.is_none_or(|(t0, _)| t < t0) {
                    nearest_opaque = Some((t, object));
                }
                return Visit::Continue;
            }
            // Each (object, material) once, however its parts are stored.
            let tally = world.objects[object as usize].tally;
            if seen.contains(&tally) {
                return Visit::Continue;
            }
            seen.push(tally);
            vis = Rgb((vis * mat.shadow_filter())
                .0
                .map(|c| c.min(MAX_TRANSMITTANCE)));
            Visit::Continue
        };
        world.geometry.each_hit(ray, t_max, |prim, t| {
            if world.geometry.one_object(prim) {
                met(prim, world.geometry.object(prim), t)
            } else {
                // An instance of several objects (a mesh's runs): each part it crosses.
                world
                    .geometry
                    .each_part_hit(prim, ray, t_max, |object, t| met(prim, object, t))
            }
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
