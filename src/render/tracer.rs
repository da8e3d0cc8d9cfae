//! The one recursive tracer of the contract's Shading section, generic over a recorder.
//! `trace` reads as the contract's steps: terminate, hit, local (`local.rs`), then the
//! recursive rays (the Fresnel split, refraction, reflection: `recursion.rs`), each a method
//! of its own.

use super::budget::Budget;
use super::media::Media;
use super::record::{HitRecord, NodeStart, Recorder};
use super::tree::{RayKind, Termination};
use super::stats::Stats;
use super::world::{Hit, LightKind, PrimRef, World};
use super::camera_rays::{FilmPositions, camera_rays};
use crate::accel::PACKET;
use crate::geometry::Surface;
use crate::material::Band;
use crate::math::{DVec3, Ray, Rgb, Rng};
use std::mem::MaybeUninit;
use std::sync::atomic::{AtomicBool, Ordering};

/// Everything a ray inherits from its parent.
#[derive(Clone, Copy, Debug)]
pub struct RayState {
    pub kind: RayKind,
    /// The channel or wavelength the ray carries, after a dispersive split.
    pub band: Band,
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
            band: Band::ALL,
            depth: 0,
            weight: Rgb::WHITE,
            coefficient: Rgb::WHITE,
            media: Media::EMPTY,
            ior: None,
        }
    }

    fn start<'a>(&self, ray: &'a Ray) -> NodeStart<'a> {
        NodeStart {
            kind: self.kind,
            band: self.band,
            depth: self.depth,
            weight: self.weight,
            coefficient: self.coefficient,
            ray,
            ior: self.ior,
        }
    }
}

/// Where in its stratum of 380–780 nm each wavelength of the sample at film position (px, py)
/// lies, in [0, 1): a function of the seed and the sample's position only, like the position.
pub fn wavelength_jitter(seed: u64, px: f64, py: f64) -> f64 {
    Rng::for_sample(seed, px, py).next_f64()
}

/// Rays a tracer casts between two charges to its render's budget: an atomic add every few
/// thousand rays, nothing on the others (the render path's cost stays a subtraction and a
/// compare a sample).
const CHARGE_EVERY: u64 = 4096;

/// The fewest rays `primaries` traces as a packet: below it a packet's walk costs more than
/// the rays' own (measured: an adaptive sphereflake 4 with up to 4 samples a pixel, whose
/// probes come in fours, took 13% more instructions as packets).
const MIN_PACKET: usize = 8;

/// How far a ray's tracing was done before `trace_from`.
#[derive(Clone, Copy)]
enum Start {
    /// Nothing: find the closest hit.
    Search,
    /// Its closest hit (None: a miss).
    Hit(Option<Hit>),
    /// Its hit's site, and its shadow feelers cast as site k of `cast_feelers`.
    Shaded(Site, usize),
}

impl Start {
    /// The closest hit, where it was found.
    #[inline(always)]
    fn found(self) -> Option<Option<Hit>> {
        match self {
            Start::Hit(h) => Some(h),
            _ => None,
        }
    }
}

/// Where a ray met a surface, as the shading steps see it.
#[derive(Clone, Copy, Debug)]
pub(super) struct Site {
    pub surf: Surface,
    /// The geometric and the shading normal, both facing the ray.
    pub ng: DVec3,
    pub ns: DVec3,
    /// The ray arrives from inside the volume the surface bounds (never at a thin sheet).
    pub inside: bool,
    /// A thin sheet (polygon, lone triangle, open mesh): no inside, no medium of its own.
    pub sheet: bool,
    pub object: u32,
    pub material: u32,
    /// The primitive hit (an instance's placement carries a texture's point back).
    pub prim: PrimRef,
    /// Inside an instance, the primitive hit there; and the hit's barycentrics on a
    /// triangle (its vertex colours are read there).
    pub inner: u32,
    pub uv: [f64; 2],
}

pub struct Tracer<'w> {
    pub world: &'w World,
    pub stats: Stats,
    /// Per light, the last opaque primitive that blocked a shadow ray to it: neighbouring
    /// shadow rays are usually blocked by the same one, so it is tried before the BVH.
    pub(super) shadow_cache: Vec<Option<PrimRef>>,
    /// Scratch of `transmittance`.
    pub(super) seen_transparent: Vec<u32>,
    /// Per light, which of a packet's primary hits have their shadow feeler blocked (bit k,
    /// written by `cast_feelers`, read by `local`).
    pub(super) feelers_blocked: Vec<u64>,
    /// `primaries` traces each ray on its own (the reference the packet path is tested
    /// against: `RenderControl::single_rays`).
    pub(super) single_rays: bool,
    /// While recording: a ray was not cast because the render's ray budget was spent
    /// (`Settings::max_rays`); the tree is then refused, not returned cut short.
    pub(super) over_budget: bool,
    /// The render's shared ray budget, where it has one, charged every `CHARGE_EVERY` rays
    /// from `primary` (so a render stops within a few thousand rays of its budget, not a band
    /// of pixels later); `charged`: the rays charged so far; `budget_spent`: it is spent, and
    /// `primary` returns black at once (the caller then fails the render).
    budget: Option<&'w Budget>,
    charged: u64,
    pub(super) budget_spent: bool,
    /// A render's cancel flag: once set, `primary` returns black at once (the caller then
    /// throws the image away), so a cancel waits for one sample, not for a row of them.
    cancel: Option<&'w AtomicBool>,
    /// Where in its stratum each wavelength of the current sample lies (spectral scenes).
    pub(super) wavelength_jitter: f64,
}

impl<'w> Tracer<'w> {
    pub fn new(world: &'w World) -> Self {
        Tracer {
            world,
            stats: Stats::default(),
            shadow_cache: vec![None; world.lights.len()],
            seen_transparent: Vec::new(),
            feelers_blocked: vec![0; world.lights.len()],
            single_rays: false,
            over_budget: false,
            budget: None,
            charged: 0,
            budget_spent: false,
            cancel: None,
            wavelength_jitter: 0.5,
        }
    }

    /// A tracer whose `primary` stops tracing once `cancel` is set.
    pub fn cancellable(world: &'w World, cancel: Option<&'w AtomicBool>) -> Self {
        Tracer {
            cancel,
            ..Tracer::new(world)
        }
    }

    /// A fresh tracer for the same render (its world, cancel flag and packet choice), for work
    /// split off to another thread; its stats start at zero.
    pub fn sibling(&self) -> Self {
        Tracer {
            single_rays: self.single_rays,
            budget: self.budget,
            ..Tracer::cancellable(self.world, self.cancel)
        }
    }

    /// This tracer charging the rays it casts to `budget` (a render's, shared by its tracers).
    pub(super) fn with_budget(mut self, budget: &'w Budget) -> Self {
        self.budget = budget.limited().then_some(budget);
        self
    }

    /// Charges the rays cast since the last charge, once they are `CHARGE_EVERY` or more.
    #[inline(always)]
    fn charge_budget(&mut self) {
        if self.budget.is_some() {
            self.charge_budget_now();
        }
    }

    #[inline(never)]
    fn charge_budget_now(&mut self) {
        if let Some(b) = self.budget {
            let cast = self.stats.rays.total();
            if cast - self.charged >= CHARGE_EVERY {
                self.budget_spent |= !b.charge(cast - self.charged);
                self.charged = cast;
            }
        }
    }

    /// Charges every ray cast and not charged yet: false once the budget is spent (by this
    /// tracer or another of the render's).
    pub(super) fn settle_budget(&mut self) -> bool {
        if let Some(b) = self.budget {
            let cast = self.stats.rays.total();
            self.budget_spent |= !b.charge(cast - self.charged);
            self.charged = cast;
        }
        !self.budget_spent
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
        self.charge_budget();
        if self.cancelled() || self.budget_spent {
            return Rgb::BLACK;
        }
        if self.world.features.spectral {
            self.wavelength_jitter = wavelength_jitter(self.world.settings.seed, px, py);
        }
        let ray = self.camera_ray([px, py]);
        self.trace(&ray, RayState::primary(), rec)
    }

    /// The camera ray through film position `[px, py]`, made for this scene's geometry.
    #[inline(always)]
    fn camera_ray(&self, [px, py]: [f64; 2]) -> Ray {
        let camera = &self.world.camera;
        self.world
            .geometry
            .ray(camera.eye, camera.direction(px, py))
    }

    /// `primary` for several film positions at once (at most `PACKET`), their camera rays'
    /// closest hits found as one packet, and in an opaque scene their hits' shadow feelers
    /// too (`cast_feelers`); fewer than `MIN_PACKET` are traced one by one. `out[k]` is
    /// `primary(pos.at(k))`: the same colour, the same recorder calls and stats, the samples
    /// taken in order.
    /// (Out of line: one call a packet, and a function of its own in profiles.)
    #[inline(never)]
    pub(super) fn primaries<R: Recorder, P: FilmPositions + ?Sized>(
        &mut self,
        pos: &P,
        out: &mut [Rgb],
        rec: &mut R,
    ) {
        let n = pos.len().min(out.len()).min(PACKET);
        if n == 0 {
            return;
        }
        self.charge_budget();
        if self.cancelled() || self.budget_spent {
            out[..n].fill(Rgb::BLACK);
            return;
        }
        if n < MIN_PACKET || self.single_rays {
            for (k, o) in out[..n].iter_mut().enumerate() {
                let [px, py] = pos.at(k);
                *o = self.primary(px, py, rec);
            }
            return;
        }
        let mut made = [MaybeUninit::<Ray>::uninit(); PACKET];
        camera_rays(self.world, pos, &mut made[..n]);
        #[allow(unsafe_code)]
        // SAFETY: `camera_rays` wrote each of the first n (it writes one ray a position).
        let rays = unsafe { made[..n].assume_init_ref() };
        let mut hits = [None; PACKET];
        self.world
            .geometry
            .closest_packet(rays, &mut hits[..n]);
        // No light reaches and nothing reflects: each colour is its hit's ambient term, read
        // from the hit as the walk found it. (A recorder that records nothing sees no calls
        // here: it would learn no more than the stats say.)
        if self.world.features.unlit && !R::RECORDS && self.stop(&RayState::primary()).is_none()
        {
            self.shade_unlit(rays, &hits[..n], &mut out[..n]);
            return;
        }
        // The primary hits' shadow feelers cast as packets too, where that gives the same
        // answers (`feelers_in_packets`) and the primary rays are not cut off at once.
        if self.feelers_in_packets::<R>() && self.stop(&RayState::primary()).is_none() {
            let mut sites = [None; PACKET];
            for k in 0..n {
                sites[k] = self.hit(&rays[k], Some(hits[k]), rec);
            }
            self.cast_feelers(&sites[..n]);
            self.shade_primaries(rays, pos, out, rec, |k| match sites[k] {
                Some(site) => Start::Shaded(site, k),
                None => Start::Hit(None),
            });
        } else {
            self.shade_primaries(rays, pos, out, rec, |k| Start::Hit(hits[k]));
        }
    }

    /// The colours `trace_from` gives a packet's primary rays in an unlit scene
    /// (`Features::unlit`), and its stats, without making the hits' surfaces: a hit's colour
    /// is `local`'s ambient term, a miss's what `escaped` says.
    #[inline(always)]
    fn shade_unlit(&mut self, rays: &[Ray], hits: &[Option<Hit>], out: &mut [Rgb]) {
        let world = self.world;
        for ((ray, hit), o) in rays.iter().zip(hits).zip(out.iter_mut()) {
            *o = match hit {
                Some(hit) if !world.features.colored => world.ambient_colour(hit),
                Some(hit) => {
                    let object = world.geometry.hit_object(hit);
                    let info = &world.objects[object as usize];
                    let mat = &world.materials[info.material as usize];
                    let (inner, uv) = (hit.local.inner, hit.local.uv);
                    let base = self.untextured_base(hit.prim, inner, uv, mat);
                    self.ambient_term(base, mat)
                }
                None => {
                    self.stats.terminated.miss += 1;
                    self.escaped(ray.dir)
                }
            };
        }
        self.stats.rays.primary += rays.len() as u64;
    }

    /// The rest of `primaries`: each ray traced on from `start(k)`, in order.
    #[inline(always)]
    fn shade_primaries<R: Recorder, P: FilmPositions + ?Sized>(
        &mut self,
        rays: &[Ray],
        pos: &P,
        out: &mut [Rgb],
        rec: &mut R,
        start: impl Fn(usize) -> Start,
    ) {
        for k in 0..rays.len() {
            if self.cancelled() {
                out[k] = Rgb::BLACK;
                continue;
            }
            if self.world.features.spectral {
                let [px, py] = pos.at(k);
                self.wavelength_jitter = wavelength_jitter(self.world.settings.seed, px, py);
            }
            out[k] = self.trace_from(&rays[k], RayState::primary(), start(k), rec);
        }
    }

    /// The colour seen along `ray`: step 1–5 of the contract's `intensity`.
    pub fn trace<R: Recorder>(&mut self, ray: &Ray, st: RayState, rec: &mut R) -> Rgb {
        self.trace_from(ray, st, Start::Search, rec)
    }

    /// `trace`, from as far as `start` says the work was done already.
    #[inline(always)]
    fn trace_from<R: Recorder>(
        &mut self,
        ray: &Ray,
        st: RayState,
        start: Start,
        rec: &mut R,
    ) -> Rgb {
        let world = self.world;
        if rec.exhausted() {
            return world.background;
        }
        // A recorded tree stops where the ray budget is spent, not after it (a trace has no
        // render loop to check the budget between its rays).
        if R::RECORDS && self.stats.rays.total() >= world.settings.max_rays {
            self.over_budget = true;
            return world.background;
        }
        rec.begin(st.start(ray));
        if let Some(why) = self.terminated(&st) {
            rec.end(world.background, Some(why));
            return world.background;
        }
        let (site, cast) = match start {
            Start::Shaded(site, k) => (Some(site), Some(k)),
            // One call of `hit` for both (it is inlined here).
            other => (self.hit(ray, other.found(), rec), None),
        };
        let Some(site) = site else {
            self.stats.terminated.miss += 1;
            let c = self.escaped(ray.dir);
            rec.end(c, Some(Termination::Miss));
            return c;
        };
        let mat = &world.materials[site.material as usize];
        let local = self.local(ray, &site, mat, cast, rec);
        rec.local(local);
        let mut color = local;
        if mat.specular > 0.0 || mat.transmission > 0.0 {
            self.recurse(ray, &st, &site, mat, &mut color, rec);
        }
        rec.end(color, None);
        color
    }

    /// Whether step 1 stops a ray: the depth limit, else the weight cutoff.
    #[inline(always)]
    fn stop(&self, st: &RayState) -> Option<Termination> {
        let s = &self.world.settings;
        if st.depth > s.max_depth {
            return Some(Termination::MaxDepth);
        }
        // The largest channel in magnitude: a spectral ray's weight can be negative in one.
        if st.weight.max_abs_channel() < s.min_weight {
            return Some(Termination::MinWeight);
        }
        None
    }

    /// Step 1: the depth limit and the weight cutoff (counted), else the ray is counted as cast.
    #[inline]
    fn terminated(&mut self, st: &RayState) -> Option<Termination> {
        if let Some(why) = self.stop(st) {
            match why {
                Termination::MaxDepth => self.stats.terminated.max_depth += 1,
                _ => self.stats.terminated.min_weight += 1,
            }
            return Some(why);
        }
        match st.kind {
            RayKind::Primary => self.stats.rays.primary += 1,
            RayKind::Reflection => self.stats.rays.reflection += 1,
            RayKind::Refraction => self.stats.rays.refraction += 1,
        }
        None
    }

    /// Step 2: the closest hit and the surface there, normals turned to face the ray.
    #[inline(always)]
    fn hit<R: Recorder>(
        &mut self,
        ray: &Ray,
        found: Option<Option<Hit>>,
        rec: &mut R,
    ) -> Option<Site> {
        let world = self.world;
        let hit = found.unwrap_or_else(|| world.geometry.closest(ray, f64::INFINITY))?;
        let surf = world.geometry.surface(ray, &hit);
        let object = world.geometry.hit_object(&hit);
        let info = &world.objects[object as usize];
        let sheet = !info.encloses;
        let behind = ray.dir.dot(surf.n) > 0.0;
        let (ng, ns) = if behind {
            (-surf.n, -surf.ns)
        } else {
            (surf.n, surf.ns)
        };
        // An interpolated normal can tilt away from the viewer at a silhouette; shade with
        // the geometric one there (the contract's "Shading normals").
        let ns = if ray.dir.dot(ns) < 0.0 { ns } else { ng };
        let site = Site {
            surf,
            ng,
            ns,
            inside: behind && !sheet,
            sheet,
            object,
            material: info.material,
            prim: hit.prim,
            inner: hit.local.inner,
            uv: hit.local.uv,
        };
        if R::RECORDS {
            let textured = world.materials[info.material as usize].texture.is_some();
            rec.hit(HitRecord {
                object: info.index,
                instance: info.instance,
                name: info.name.as_deref(),
                primitive: if info.is_mesh {
                    world.geometry.mesh_triangle(&hit)
                } else {
                    None
                },
                t: hit.local.t,
                point: surf.p,
                normal: ns,
                inside: site.inside,
                material: &world.material_names[info.material as usize],
                texture_point: textured.then(|| world.texture_point(hit.prim, &surf, object).p),
            });
        }
        Some(site)
    }

    /// Step 3: a ray that left the scene: the first directional light whose disc holds its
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
}
