//! Adaptive supersampling, after Mitchell ("Generating antialiased images at low sampling
//! densities", SIGGRAPH 1987): every pixel corner is traced once (a little off the corner, see
//! `CORNER_JITTER`) and shared by the four pixels that meet there, and only pixels whose
//! corners differ, even faintly, or that touch one whose corners do, are supersampled.
//!
//! A pixel's colour is the plain mean of its samples, as the contract has it. A smooth pixel's
//! samples are its four corners, so one ray per pixel renders the flat parts of a picture; a
//! checked pixel adds four inside (`max_samples`, if fewer); a refined pixel is its first
//! `max_samples` alone, its corners then only probes (they lie on the boundary of four
//! pixels, and counting them next to the pattern would weight the boundary over the inside).

use super::record::NoRecord;
use super::stats::{PixelCounts, Stats};
use super::tracer::Tracer;
use super::world::Adaptive;
use crate::accel::PACKET;
use crate::math::{Progressive, Rgb, Rng};
use rayon::prelude::*;

/// A sample's colour and its sRGB encoding, which the contrast test reads.
#[derive(Clone, Copy, Debug)]
pub(super) struct Probe {
    linear: Rgb,
    seen: [f32; 3],
}

impl Probe {
    fn new(linear: Rgb) -> Self {
        Probe {
            linear,
            seen: linear.0.map(crate::film::srgb_encode_chord),
        }
    }
}

/// Per-channel range of a set of probes.
#[derive(Clone, Copy)]
struct Range {
    lo: [f32; 3],
    hi: [f32; 3],
}

impl Range {
    const EMPTY: Range = Range {
        lo: [f32::INFINITY; 3],
        hi: [f32::NEG_INFINITY; 3],
    };
    #[inline]
    fn add(&mut self, p: &Probe) {
        for k in 0..3 {
            self.lo[k] = self.lo[k].min(p.seen[k]);
            self.hi[k] = self.hi[k].max(p.seen[k]);
        }
    }
    /// Largest difference in any sRGB channel: what a viewer would see.
    #[inline]
    fn contrast(&self) -> f64 {
        (0..3)
            .map(|k| self.hi[k] - self.lo[k])
            .fold(0.0f32, f32::max) as f64
    }
}

/// The samples every pixel gets before any refinement.
#[derive(Clone, Copy, Debug)]
pub(super) struct Base {
    /// Top left, top right, bottom left, bottom right.
    corners: [Probe; 4],
    /// Its corners differ by more than the threshold.
    busy: bool,
    /// How many of its eight neighbours are busy.
    busy_neighbours: u8,
    /// Its corners differ by more than `FAINT` of the threshold.
    faint: bool,
}

impl Base {
    /// How many base samples a pixel has (they are recorded first).
    pub const CORNERS: usize = 4;

    /// Film positions of the corners of pixel (x, y), in the order they are recorded.
    pub fn positions(seed: u64, x: u32, y: u32) -> [[f64; 2]; Self::CORNERS] {
        let (i, j) = (x as i64, y as i64);
        [
            corner(seed, i, j),
            corner(seed, i + 1, j),
            corner(seed, i, j + 1),
            corner(seed, i + 1, j + 1),
        ]
    }

    fn mean(&self) -> Rgb {
        self.corners.iter().fold(Rgb::BLACK, |s, p| s + p.linear) * 0.25
    }
}

/// Decorrelates the corners' jitter from the pixels' sample patterns.
const CORNER_SEED: u64 = 0xC0E2_4E25_5EED_0002;

/// How far a corner sample may move from its corner, in pixels, along each axis.
///
/// A regular lattice of probes aliases with detail near its own frequency: a checker floor
/// towards the horizon draws moiré bands in which every probe of a pixel and of its
/// neighbours lands on one colour, so nothing looks busy. Jitter turns the bands into noise,
/// which the contrast test sees. A quarter keeps the sample in the quarter of each of its four
/// pixels nearest the corner. Measured (bench-error, threshold 0.05, max 16): without jitter
/// whitted, quadrics and mesh lose 1.0-1.5 dB PSNR (±1/2, tried with an earlier base that
/// added pixel centres, did 0.07-0.2 dB worse than ±1/4).
const CORNER_JITTER: f64 = 0.25;

/// Film position of the sample at pixel corner (i, j): a function of the corner alone, so the
/// four pixels that meet there share it.
fn corner(seed: u64, i: i64, j: i64) -> [f64; 2] {
    // Wrapping the ring's corner −1 to u32::MAX only picks another seed.
    let mut r = Rng::for_pixel(seed ^ CORNER_SEED, i as u32, j as u32);
    let (u, v) = (r.next_f64() - 0.5, r.next_f64() - 0.5);
    [
        i as f64 + 2.0 * CORNER_JITTER * u,
        j as f64 + 2.0 * CORNER_JITTER * v,
    ]
}

/// A pixel with at least this many busy neighbours (of eight) is refined whether or not its
/// own corners differ: it lies in detail finer than the corners, whose agreement is then
/// more likely aliasing than smoothness. Before this rule, the checked pixels of whitted with
/// seven or eight refined neighbours (0.3% of its pixels) held two thirds of the error of all
/// checked pixels. Five, a majority: four costs 4% more rays for less than 4% more uniform
/// samples gain (measured with bench-error, threshold 0.05, max 16, on an earlier base that
/// added pixel centres); six, with the corner base and faint pixels, saves 2% of quadrics'
/// rays at threshold 0.1, max 24 for 0.18 dB less, a worse trade than the ladder's (a one-off
/// run).
const SURROUNDED: u8 = 5;

/// Side of the blocks of corners traced together: 8 × 8 = `PACKET`.
const CORNER_BLOCK: usize = 8;

/// The corners of a block of pixels and of a one-pixel ring around it (the ring only steers
/// the decision of the block's edge pixels).
pub(super) struct BaseGrid {
    /// Pixel coordinates of the ring's first pixel.
    x0: i64,
    y0: i64,
    /// Pixels across and down, ring included.
    w: usize,
    h: usize,
    /// (w + 1) × (h + 1) corners, row by row.
    corners: Vec<Probe>,
    busy: Vec<bool>,
    faint: Vec<bool>,
}

/// A pixel whose corners differ by more than this fraction of the threshold, but not by the
/// threshold, takes the four probes a busy pixel's neighbour takes: an edge of low contrast
/// (a reflected checker, a silhouette against a surface of a similar shade) can pass between
/// its corners, and four rays check it where lowering the threshold would refine it in full.
/// Measured with bench-error against the build without it: at threshold 0.1, max 24, quadrics
/// gains 1.06 dB for 3.1% more rays, mesh 0.48 dB for 1.7%, whitted 0.18 dB for 3.5%; less at
/// lower thresholds, where fewer edges are faint. Fractions 0.2, 0.3 and 0.5 (one-off runs)
/// came within 0.1 dB and 1.5% of the rays of one another.
const FAINT: f64 = 0.25;

impl BaseGrid {
    /// Traces the corners of pixels x0..x1 × y0..y1 and their ring (not recorded: the caller
    /// records a pixel's own samples when it wants its ray tree).
    pub fn trace(
        tracer: &mut Tracer<'_>,
        threshold: f64,
        x0: u32,
        y0: u32,
        x1: u32,
        y1: u32,
    ) -> Self {
        let seed = tracer.world.settings.seed;
        let (gx, gy) = (x0 as i64 - 1, y0 as i64 - 1);
        let (w, h) = ((x1 - x0 + 2) as usize, (y1 - y0 + 2) as usize);
        // The corners traced as packets (`primaries`: the colours `primary` gives), a block
        // of 8 × 8 at a time: a compact patch of the picture, where a packet along a row
        // would be a thin line of it.
        let cw = w + 1;
        let mut corners = vec![Probe::new(Rgb::BLACK); cw * (h + 1)];
        // Each row of blocks on its own tracer, in parallel. On one thread, a tile's corners
        // held its rows back (they need them) while the other threads had no other tile to
        // take: an image or region of one tile, as a distributed worker renders, took 15%
        // longer (sphereflake 4 at 64×64, threshold 0.3, max 8: 20 against 17 ms).
        let stats: Vec<Stats> = corners
            .par_chunks_mut(cw * CORNER_BLOCK)
            .enumerate()
            .map(|(b, rows)| {
                let mut own = tracer.sibling();
                let bj = b * CORNER_BLOCK;
                let (mut pos, mut colour) = ([[0.0; 2]; PACKET], [Rgb::BLACK; PACKET]);
                let mut index = [0usize; PACKET];
                for bi in (0..cw).step_by(CORNER_BLOCK) {
                    let mut n = 0;
                    for j in bj..(bj + CORNER_BLOCK).min(h + 1) {
                        for i in bi..(bi + CORNER_BLOCK).min(cw) {
                            pos[n] = corner(seed, gx + i as i64, gy + j as i64);
                            index[n] = (j - bj) * cw + i;
                            n += 1;
                        }
                    }
                    own.primaries(&pos[..n], &mut colour[..n], &mut NoRecord);
                    for (&k, &c) in index[..n].iter().zip(&colour[..n]) {
                        rows[k] = Probe::new(c);
                    }
                }
                own.stats
            })
            .collect();
        for st in stats {
            tracer.stats += st;
        }
        let (busy, faint) = (0..w * h)
            .map(|k| {
                let (i, j) = (k % w, k / w);
                let mut r = Range::EMPTY;
                for c in [
                    j * cw + i,
                    j * cw + i + 1,
                    (j + 1) * cw + i,
                    (j + 1) * cw + i + 1,
                ] {
                    r.add(&corners[c]);
                }
                let c = r.contrast();
                (c > threshold, c > FAINT * threshold)
            })
            .unzip();
        BaseGrid {
            x0: gx,
            y0: gy,
            w,
            h,
            corners,
            busy,
            faint,
        }
    }

    /// The base of pixel (x, y), one of the block's (not the ring's).
    pub fn pixel(&self, x: u32, y: u32) -> Base {
        let (i, j) = ((x as i64 - self.x0) as usize, (y as i64 - self.y0) as usize);
        debug_assert!(i >= 1 && j >= 1 && i + 1 < self.w && j + 1 < self.h);
        let cw = self.w + 1;
        let k = j * self.w + i;
        Base {
            corners: [
                self.corners[j * cw + i],
                self.corners[j * cw + i + 1],
                self.corners[(j + 1) * cw + i],
                self.corners[(j + 1) * cw + i + 1],
            ],
            busy: self.busy[k],
            faint: self.faint[k],
            busy_neighbours: {
                // The rows above and below, and the two beside (an iterator over the 3 × 3
                // was 1–3% of a coarse adaptive render's instructions).
                let row = |r: usize| &self.busy[r * self.w + i - 1..r * self.w + i + 2];
                let (above, level, below) = (row(j - 1), row(j), row(j + 1));
                [
                    above[0], above[1], above[2], level[0], level[2], below[0], below[1], below[2],
                ]
                .iter()
                .map(|&b| b as u8)
                .sum()
            },
        }
    }
}

/// What `shade` did with a pixel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Treatment {
    Smooth,
    Checked,
    Refined,
}

impl Treatment {
    pub fn count(self, p: &mut PixelCounts) {
        match self {
            Treatment::Smooth => p.smooth += 1,
            Treatment::Checked => p.checked += 1,
            Treatment::Refined => p.refined += 1,
        }
    }
}

/// Samples a pixel that is only next to a busy one takes first: the sequence's first four,
/// one per quadrant.
const QUADRANT_PROBES: u32 = 4;

/// The colour of pixel (x, y) from its base samples, supersampling it where they differ,
/// and what was done. `shoot(positions, colours)` traces the samples at those film positions,
/// in order (several at once: they lie in one pixel, a coherent packet). The colour is the
/// mean of the corners and the samples `shoot` traced, or of the latter alone when the pixel
/// was refined.
///
/// Supersamples are the points of the pixel's `Progressive` sequence, in order (every prefix
/// is well spread, the first four lie one per quadrant). A pixel that is only next to a busy
/// one, or whose corners differ faintly, first takes those four (or the first `max_samples`,
/// when that is fewer): if they agree with its corners within the threshold it stops there.
/// Otherwise, and for a busy or surrounded pixel, it goes on to the first `max_samples` (the
/// four reused). Neighbours are checked because a
/// feature thinner than a pixel (a checkerboard towards the horizon) can slip between all four
/// corners of one pixel but rarely between those of three in a row.
///
/// The same steps as `Pending`, which the render loop drives for many pixels at once.
pub(super) fn shade(
    a: &Adaptive,
    seed: u64,
    x: u32,
    y: u32,
    base: &Base,
    mut shoot: impl FnMut(&[[f64; 2]], &mut [Rgb]),
) -> (Rgb, Treatment) {
    let (mut pos, mut colour) = ([[0.0; 2]; PACKET], [Rgb::BLACK; PACKET]);
    let mut step = Pending::start(a, seed, x, y, base);
    loop {
        let mut p = match step {
            Step::Done(c, t) => return (c, t),
            Step::Shoot(p) => p,
        };
        // The stage's samples, a packet at a time, in the sequence's order.
        let stage = p.stage();
        let mut i = stage.start;
        while i < stage.end {
            let n = ((stage.end - i) as usize).min(PACKET);
            for (k, q) in pos[..n].iter_mut().enumerate() {
                *q = p.position(i + k as u32);
            }
            shoot(&pos[..n], &mut colour[..n]);
            colour[..n].iter().for_each(|&c| p.take(c));
            i += n as u32;
        }
        step = p.next(a.threshold);
    }
}

/// What a pixel needs next: nothing (its colour and treatment), or the samples of
/// `Pending::stage` traced.
pub(super) enum Step {
    Done(Rgb, Treatment),
    Shoot(Pending),
}

/// A pixel being supersampled (see `shade`), between its stages: the samples it has taken
/// and what it must take next. Its samples are handed to `take` in the sequence's order.
#[derive(Clone, Copy)]
pub(super) struct Pending {
    sequence: Progressive,
    at: [f64; 2],
    max: u32,
    /// Busy and surrounded pixels are refined whatever their probes show: no test for them.
    tested: bool,
    /// The corners' mean, kept with the probes when they agree.
    corners: Rgb,
    /// The corners' and probes' range, for the test.
    range: Range,
    sum: Rgb,
    /// Samples taken, and the end of the current stage.
    taken: u32,
    until: u32,
}

impl Pending {
    /// The first step of pixel (x, y): done if it is smooth, else its first stage (the probes
    /// of a tested pixel, or the whole pattern).
    pub fn start(a: &Adaptive, seed: u64, x: u32, y: u32, base: &Base) -> Step {
        if !base.busy && base.busy_neighbours == 0 && !base.faint {
            return Step::Done(base.mean(), Treatment::Smooth);
        }
        let max = a.max_samples;
        // The others are tested, even where the probes are the whole pattern
        // (`max_samples` <= 4): the same rays, and a pixel they find quiet keeps its corners,
        // twice the samples.
        let tested = !base.busy && base.busy_neighbours < SURROUNDED;
        let mut range = Range::EMPTY;
        for p in &base.corners {
            range.add(p);
        }
        Step::Shoot(Pending {
            sequence: Progressive::for_pixel(seed, x, y, max),
            at: [x as f64, y as f64],
            max,
            tested,
            corners: base.mean(),
            range,
            sum: Rgb::BLACK,
            taken: 0,
            // Untested, the probes are only the first samples of the pattern: traced with
            // the rest.
            until: if tested { Self::probes(max) } else { max },
        })
    }

    fn probes(max: u32) -> u32 {
        QUADRANT_PROBES.min(max)
    }

    /// The indices of the samples this stage takes.
    pub fn stage(&self) -> std::ops::Range<u32> {
        self.taken..self.until
    }

    /// Film position of sample `i`.
    #[inline]
    pub fn position(&self, i: u32) -> [f64; 2] {
        let [u, v] = self.sequence.point(i);
        [self.at[0] + u, self.at[1] + v]
    }

    /// The colour of the next sample of the stage.
    #[inline]
    pub fn take(&mut self, c: Rgb) {
        if self.tested && self.taken < Self::probes(self.max) {
            self.range.add(&Probe::new(c));
        }
        self.sum += c;
        self.taken += 1;
    }

    /// After the stage's samples were taken: the pixel's colour, or its next stage.
    pub fn next(mut self, threshold: f64) -> Step {
        debug_assert_eq!(self.taken, self.until);
        let probes = Self::probes(self.max);
        if self.tested && self.taken == probes && self.range.contrast() <= threshold {
            let k = Base::CORNERS as f64;
            return Step::Done(
                (self.corners * k + self.sum) * (1.0 / (k + probes as f64)),
                Treatment::Checked,
            );
        }
        if self.taken == self.max {
            return Step::Done(self.sum * (1.0 / self.max as f64), Treatment::Refined);
        }
        self.until = self.max;
        Step::Shoot(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn base_of(f: impl Fn(f64, f64) -> f64, busy: bool, busy_neighbours: u8) -> Base {
        let p = |x: f64, y: f64| Probe::new(Rgb([f(x, y); 3]));
        Base {
            corners: [p(0.0, 0.0), p(1.0, 0.0), p(0.0, 1.0), p(1.0, 1.0)],
            busy,
            busy_neighbours,
            faint: false,
        }
    }

    /// The samples `shade` traced, after checking that it reports what it did and that its
    /// colour is the plain mean of its samples: the corners and those, or those alone when
    /// the pixel was refined.
    fn shot(base: &Base, max_samples: u32, colour: impl Fn(f64, f64) -> f64) -> Vec<[f64; 2]> {
        shot_treated(base, max_samples, colour).0
    }

    /// `shot`, and what `shade` did.
    fn shot_treated(
        base: &Base,
        max_samples: u32,
        colour: impl Fn(f64, f64) -> f64,
    ) -> (Vec<[f64; 2]>, Treatment) {
        let a = Adaptive {
            threshold: 0.05,
            max_samples,
        };
        let mut v = Vec::new();
        let mut sum = 0.0;
        let (mean, treatment) = shade(&a, 7, 0, 0, base, |pos, out| {
            for ([x, y], o) in pos.iter().copied().zip(out) {
                v.push([x, y]);
                sum += colour(x, y);
                *o = Rgb([colour(x, y); 3]);
            }
        });
        let refined = treatment == Treatment::Refined;
        let corners: f64 = base.corners.iter().map(|p| p.linear.0[0]).sum();
        let plain = match refined {
            true => sum / v.len() as f64,
            false => (corners + sum) / (v.len() + 4) as f64,
        };
        assert!((mean.0[0] - plain).abs() <= 1e-15, "{mean:?} vs {plain}");
        let expected = match treatment {
            Treatment::Smooth => 0,
            Treatment::Checked => QUADRANT_PROBES.min(max_samples),
            Treatment::Refined => max_samples,
        };
        assert_eq!(v.len(), expected as usize, "{treatment:?}");
        (v, treatment)
    }

    #[test]
    fn flat_pixels_are_not_refined() {
        assert!(shot(&base_of(|_, _| 0.5, false, 0), 16, |_, _| 0.5).is_empty());
    }

    #[test]
    fn faint_corners_are_checked_by_four_probes() {
        let faint = Base {
            faint: true,
            ..base_of(|_, _| 0.5, false, 0)
        };
        assert_eq!(shot(&faint, 16, |_, _| 0.5).len(), 4);
        // An edge the corners only hinted at is refined in full.
        let edge = |x: f64, _: f64| if x > 0.5 { 1.0 } else { 0.5 };
        assert_eq!(shot(&faint, 16, edge).len(), 16);
    }

    #[test]
    fn a_quiet_neighbour_of_a_busy_pixel_stops_after_one_sample_per_quadrant() {
        let s = shot(&base_of(|_, _| 0.5, false, 1), 16, |_, _| 0.5);
        assert_eq!(s.len(), 4);
        let mut quadrants: Vec<_> = s.iter().map(|p| (p[0] >= 0.5, p[1] >= 0.5)).collect();
        quadrants.sort();
        quadrants.dedup();
        assert_eq!(quadrants.len(), 4);
    }

    #[test]
    fn busy_pixels_get_the_whole_pattern_once() {
        let sequence = Progressive::for_pixel(7, 0, 0, 16);
        let pattern: Vec<_> = (0..16).map(|i| sequence.point(i)).collect();
        let sort = |mut v: Vec<[f64; 2]>| {
            v.sort_by(|a, b| a.partial_cmp(b).unwrap());
            v
        };
        let busy = shot(&base_of(|_, _| 0.5, true, 1), 16, |_, _| 0.5);
        assert_eq!(sort(busy), sort(pattern.clone()));
        // A neighbour whose first four samples see an edge goes on to the whole pattern.
        let edge = |x: f64, _: f64| if x > 0.5 { 1.0 } else { 0.0 };
        let near = shot(&base_of(|_, _| 0.0, false, 1), 16, edge);
        assert_eq!(sort(near), sort(pattern.clone()));
        // A flat pixel among mostly busy ones is taken for aliasing and refined in full.
        let surrounded = shot(&base_of(|_, _| 0.5, false, SURROUNDED), 16, |_, _| 0.5);
        assert_eq!(sort(surrounded), sort(pattern));
    }

    #[test]
    fn refinement_follows_the_sequence_up_to_max_samples() {
        let sequence = Progressive::for_pixel(7, 0, 0, 25);
        let busy = shot(&base_of(|_, _| 0.5, true, 0), 25, |_, _| 0.5);
        assert_eq!(busy, (0..25).map(|i| sequence.point(i)).collect::<Vec<_>>());
        // Below five samples the probes are the whole pattern: a busy pixel is the mean of
        // them alone, a quiet neighbour whose probes agree keeps its corners too.
        let edge = |x: f64, _: f64| if x > 0.5 { 1.0 } else { 0.5 };
        let mut refined_at_edge = 0;
        for m in [1, 3, 4] {
            let busy = base_of(|_, _| 0.5, true, 0);
            let quiet = base_of(|_, _| 0.5, false, 1);
            let (s, t) = shot_treated(&busy, m, |_, _| 0.5);
            assert_eq!((s.len(), t), (m as usize, Treatment::Refined));
            let (s, t) = shot_treated(&quiet, m, |_, _| 0.5);
            assert_eq!((s.len(), t), (m as usize, Treatment::Checked));
            // Probes that see the edge make the pixel all of them, its corners dropped; a
            // probe may fall on the corners' side and see none.
            let (s, t) = shot_treated(&quiet, m, edge);
            let seen = s.iter().any(|&[x, _]| x > 0.5);
            assert_eq!(t == Treatment::Refined, seen, "max {m}");
            refined_at_edge += seen as u32;
        }
        assert!(refined_at_edge >= 2);
    }

    #[test]
    fn corners_are_shared_and_stay_within_their_jitter() {
        let mut moved = false;
        for (x, y) in [(0, 0), (5, 9), (639, 479)] {
            let p = Base::positions(3, x, y);
            // Top right of (x, y) is top left of (x + 1, y); bottom left is top left of (x, y + 1).
            assert_eq!(p[1], Base::positions(3, x + 1, y)[0]);
            assert_eq!(p[2], Base::positions(3, x, y + 1)[0]);
            let corners = [(0, 0), (1, 0), (0, 1), (1, 1)];
            for (q, (dx, dy)) in p.iter().zip(corners) {
                let c = [(x + dx) as f64, (y + dy) as f64];
                for k in 0..2 {
                    assert!((q[k] - c[k]).abs() <= CORNER_JITTER, "{q:?} from {c:?}");
                    moved |= q[k] != c[k];
                }
            }
        }
        assert!(moved);
        // The seed moves them, as it moves every other sample.
        assert_ne!(Base::positions(3, 5, 9)[0], Base::positions(4, 5, 9)[0]);
    }
}
