//! What the tracer asks of the geometry: the closest hit of a ray or of a packet of rays,
//! every hit of a segment, the occluded of a packet of feelers.

use super::*;
use crate::accel::{Kernel, LeafFilter};
use crate::geometry::triangle_packet::{self, PacketRays};

/// Rays of a packet a leaf's triangle must be handed for its f32 test of them all at once to
/// run (fewer: the exact tests one by one cost less than the test and its set-up).
const FILTER_FROM: u32 = 3;

const _: () = assert!(triangle_packet::LANES == crate::accel::PACKET);

/// `closest_packet`'s leaf filter: a triangle's f32 test of the packet's rays at once.
struct TriangleFilter<'a> {
    geometry: &'a Geometry,
    rays: Option<PacketRays>,
}

impl<'a> TriangleFilter<'a> {
    /// The packet's rays in f32, where the scene has triangles to test them against.
    fn new(geometry: &'a Geometry, rays: &[Ray]) -> Self {
        TriangleFilter {
            geometry,
            rays: (!geometry.tris.is_empty())
                .then(|| PacketRays::new(rays.iter().map(|r| (r.origin, r.dir)))),
        }
    }
}

impl LeafFilter for TriangleFilter<'_> {
    #[inline(always)]
    fn filter(&self, slot: u32, mask: u64) -> u64 {
        let Some(rays) = &self.rays else { return mask };
        if mask.count_ones() < FILTER_FROM {
            return mask;
        }
        let g = self.geometry;
        let p = g.slot_prim(slot);
        match p.kind() {
            PrimKind::Triangle => g.bvh.run_kernel(TriangleTest {
                v: g.tri_vertices(p.index()),
                rays,
                mask,
                wide: g.bvh.sixteen_lanes(),
            }),
            _ => mask,
        }
    }
}

/// One triangle's f32 test of a packet, compiled for the tree's instruction set.
struct TriangleTest<'a> {
    v: [DVec3; 3],
    rays: &'a PacketRays,
    mask: u64,
    /// Sixteen lanes a group (in AVX-512), else eight.
    wide: bool,
}

impl Kernel for TriangleTest<'_> {
    type Out = u64;
    #[inline(always)]
    fn run(self) -> u64 {
        use triangle_packet::{GROUP, WIDE_GROUP, may_hit};
        if self.wide {
            may_hit::<WIDE_GROUP>(&self.v, self.rays, self.mask)
        } else {
            may_hit::<GROUP>(&self.v, self.rays, self.mask)
        }
    }
}

/// The directions of a packet of rays from one origin (camera rays), as a cone around their
/// mean: what a sphere outside it cannot meet.
pub(super) struct RayCone {
    origin: DVec3,
    axis: DVec3,
    half: HalfAngle,
    /// |origin|, for the rounding the rays carry.
    reach: f64,
}

impl RayCone {
    /// None unless every ray starts at the very same point.
    pub(super) fn of(rays: &[Ray]) -> Option<Self> {
        let origin = rays.first()?.origin;
        if rays.iter().any(|r| r.origin != origin) {
            return None;
        }
        let axis = rays.iter().fold(DVec3::ZERO, |s, r| s + r.dir).normalize();
        if !axis.is_finite() {
            return None;
        }
        let cos = rays.iter().fold(1.0f64, |m, r| m.min(axis.dot(r.dir)));
        Some(RayCone {
            origin,
            axis,
            half: HalfAngle::of_cos(cos),
            reach: origin.abs().max_element(),
        })
    }

    /// Whether no ray of the cone can meet sphere `s`: the origin outside it and the cone
    /// from the origin around it apart from this one, by the rays' rounding (the sphere
    /// test's, as an angle at the sphere's distance) and the trigonometry's.
    pub(super) fn clear_of(&self, s: &Sphere) -> bool {
        let v = s.center - self.origin;
        if !cone::measurable(v) {
            return false;
        }
        let d = v.length();
        let m = self.reach + s.center.abs().max_element() + s.radius;
        if !(d > s.radius + tracer_slack(m)) {
            return false;
        }
        cone::apart(
            self.axis.dot(v / d),
            self.half,
            HalfAngle::around_ball(s.radius, d),
            tracer_slack(m) / d,
        )
    }
}

/// No BVH slot (no tree primitive is the best hit yet).
pub(super) const NO_SLOT: u32 = u32::MAX;

impl Geometry {
    /// The triangle's index within its mesh, for triangle primitives (and instances of them).
    pub fn mesh_triangle(&self, hit: &Hit) -> Option<u32> {
        match hit.prim.kind() {
            PrimKind::Triangle => Some(self.tri_info[hit.prim.index()].index()),
            PrimKind::Instance => {
                let proto = &self.protos[self.instances[hit.prim.index()].proto as usize];
                let inner = PrimRef(hit.local.inner);
                (inner.kind() == PrimKind::Triangle).then(|| proto.tri_info[inner.index()].index())
            }
            _ => None,
        }
    }

    /// Nearest hit with 0 < t < t_max over the whole database. Among hits at the very same
    /// distance the first plane wins, then the primitive of the lowest BVH slot (`take`), so
    /// the answer does not depend on the order the tree is walked in: `closest_packet` and
    /// the reference path without the tree find the same hit.
    #[inline]
    pub fn closest(&self, ray: &Ray, t_max: f64) -> Option<Hit> {
        let mut best = self.closest_plane(ray, t_max);
        let mut t_best = best.map_or(t_max, |h| h.local.t);
        let mut slot_best = NO_SLOT;
        if self.use_bvh {
            self.bvh.closest_touching(
                ray,
                t_best,
                |slot, tm| self.take(ray, slot, tm, &mut best, &mut slot_best),
                |first| self.touch(first),
            );
        } else {
            for slot in 0..self.prims.len() as u32 {
                if let Some(t) = self.take(ray, slot, t_best, &mut best, &mut slot_best) {
                    t_best = t;
                }
            }
        }
        best
    }

    /// `closest` for each of up to `PACKET` rays (coherent ones: camera rays of a tile), the
    /// tree walked once for all of them: `out[k]` is exactly `closest(&rays[k], ∞)`.
    pub fn closest_packet(&self, rays: &[Ray], out: &mut [Option<Hit>]) {
        let n = rays.len().min(out.len()).min(PACKET);
        if !self.use_bvh {
            for k in 0..n {
                out[k] = self.closest(&rays[k], f64::INFINITY);
            }
            return;
        }
        let mut t_best = [f64::INFINITY; PACKET];
        let mut slot_best = [NO_SLOT; PACKET];
        for k in 0..n {
            out[k] = self.closest_plane(&rays[k], f64::INFINITY);
            t_best[k] = out[k].map_or(f64::INFINITY, |h| h.local.t);
        }
        if let Some(slots) = self.bvh.root_leaf() {
            return self.closest_packet_one_leaf(slots, rays, &mut t_best, out, &mut slot_best);
        }
        // Triangles tested against the packet's rays at once in f32 first, where it has
        // enough of them in a leaf to pay for it: the exact test then runs only for the rays
        // that may hit (the same hits).
        let filter = TriangleFilter::new(self, &rays[..n]);
        self.bvh
            .closest_packet(&rays[..n], &mut t_best[..n], filter, |k, slot, tm| {
                self.take(&rays[k], slot, tm, &mut out[k], &mut slot_best[k])
            });
    }

    /// `closest_packet`'s rays in a tree of one leaf of `slots` primitives (a scene of a few
    /// objects), their plane hits found: out of line, so that the tree walk's code is laid out
    /// as it was without it.
    #[inline(never)]
    pub(super) fn closest_packet_one_leaf(
        &self,
        slots: u32,
        rays: &[Ray],
        t_best: &mut [f64; PACKET],
        out: &mut [Option<Hit>],
        slot_best: &mut [u32; PACKET],
    ) {
        let n = rays.len().min(out.len()).min(PACKET);
        // A tree of one leaf (a scene of a few objects): each ray is handed every slot in
        // order, as `closest` hands them, but a sphere the packet's cone of directions
        // passes clear of is skipped for all its rays (its test would refuse each).
        let cone = (!self.spheres.is_empty())
            .then(|| RayCone::of(&rays[..n]))
            .flatten();
        let entering: [bool; PACKET] =
            std::array::from_fn(|k| k < n && self.bvh.enters_root(&rays[k], t_best[k]));
        for slot in 0..slots {
            let p = self.slot_prim(slot);
            if let (Some(cone), PrimKind::Sphere) = (&cone, p.kind())
                && cone.clear_of(&self.spheres[p.index()].0)
            {
                continue;
            }
            for k in (0..n).filter(|&k| entering[k]) {
                let found = self.take(&rays[k], slot, t_best[k], &mut out[k], &mut slot_best[k]);
                if let Some(t) = found {
                    t_best[k] = t;
                }
            }
        }
    }

    /// The nearest plane hit below `t_max` (the first plane of equal ones).
    #[inline]
    pub(super) fn closest_plane(&self, ray: &Ray, t_max: f64) -> Option<Hit> {
        let mut best = None;
        let mut t_best = t_max;
        for (i, (pl, _)) in self.planes.iter().enumerate() {
            if let Some(h) = pl.intersect(ray, t_best) {
                t_best = h.t;
                best = Some(Hit {
                    prim: PrimRef::new(PrimKind::Plane, i),
                    local: h,
                });
            }
        }
        best
    }

    /// Slot `slot`'s hit if it beats `best` (nearer than `tm`, the best distance so far; or
    /// at exactly that distance with a lower slot than the best's, a primitive of the tree):
    /// the order-free choice among ties that `closest` promises.
    #[inline(always)]
    pub(super) fn take(
        &self,
        ray: &Ray,
        slot: u32,
        tm: f64,
        best: &mut Option<Hit>,
        slot_best: &mut u32,
    ) -> Option<f64> {
        let p = self.slot_prim(slot);
        let tie_possible = *slot_best != NO_SLOT;
        // Intersectors take hits strictly below their bound: the next double up admits a tie.
        let bound = if tie_possible { tm.next_up() } else { tm };
        let h = self.intersect(p, ray, bound)?;
        if h.t == tm && slot > *slot_best {
            return None;
        }
        *slot_best = slot;
        *best = Some(Hit { prim: p, local: h });
        Some(h.t)
    }

    /// Every primitive hit by the segment (0, t_max), in no particular order, until `visit`
    /// says stop. Returns true if stopped.
    #[inline]
    pub fn each_hit(
        &self,
        ray: &Ray,
        t_max: f64,
        mut visit: impl FnMut(PrimRef, f64) -> Visit,
    ) -> bool {
        for (i, (pl, _)) in self.planes.iter().enumerate() {
            if let Some(h) = pl.intersect(ray, t_max)
                && let Visit::Stop = visit(PrimRef::new(PrimKind::Plane, i), h.t)
            {
                return true;
            }
        }
        let mut test = |p: PrimRef| match self.intersect(p, ray, t_max) {
            Some(h) => visit(p, h.t),
            None => Visit::Continue,
        };
        if self.use_bvh {
            self.bvh.any_touching(
                ray,
                t_max,
                |i| test(self.slot_prim(i)),
                |first| self.touch(first),
            )
        } else {
            self.prims.iter().any(|&p| matches!(test(p), Visit::Stop))
        }
    }

    /// For each of up to `PACKET` segments (0, t_max[k]) whether some primitive meets it
    /// (bit k), and one primitive that did: `each_hit` stopped at its first hit, for many
    /// rays at once, the tree walked once for all of them.
    pub fn occluded_packet(&self, rays: &[Ray], t_max: &[f64]) -> (u64, Option<PrimRef>) {
        let n = rays.len().min(t_max.len()).min(PACKET);
        let mut blocked = 0u64;
        let mut blocker = None;
        for k in 0..n {
            for (i, (pl, _)) in self.planes.iter().enumerate() {
                if pl.intersect(&rays[k], t_max[k]).is_some() {
                    blocked |= 1 << k;
                    blocker = Some(PrimRef::new(PrimKind::Plane, i));
                    break;
                }
            }
        }
        let mut test = |k: usize, p: PrimRef| {
            let hit = self.intersect(p, &rays[k], t_max[k]).is_some();
            if hit {
                blocker = Some(p);
            }
            hit
        };
        if self.use_bvh {
            // A triangle tests the feelers at once in f32 first, as for `closest_packet`.
            let filter = TriangleFilter::new(self, &rays[..n]);
            blocked = self
                .bvh
                .any_packet(&rays[..n], &t_max[..n], blocked, filter, |k, slot| {
                    test(k, self.slot_prim(slot))
                });
        } else {
            for k in 0..n {
                if blocked >> k & 1 == 0 && self.prims.iter().any(|&p| test(k, p)) {
                    blocked |= 1 << k;
                }
            }
        }
        (blocked, blocker)
    }
}
