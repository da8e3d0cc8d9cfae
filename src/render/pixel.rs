//! One pixel's samples, and the bands of pixels whose camera rays are traced as packets
//! (uniform sampling's, and adaptive sampling's across pixels).

use super::adaptive::{self, Base, BaseGrid, Pending, Step, Treatment};
use super::camera_rays::Centres;
use super::record::Recorder;
use super::stats::PixelCounts;
use super::tracer::Tracer;
use super::world::Adaptive;
use crate::accel::PACKET;
use crate::math::{Rgb, SamplePattern, pixel_samples};
use std::mem::MaybeUninit;

/// The colour of pixel (x, y). `after_sample(position, colour)` runs after each sample so a
/// recorder can collect it; the render path passes a no-op. Uniform sampling: the mean of
/// the samples (`permutation` is the n-rooks pattern's buffer, reused between pixels).
/// Adaptive: `base` holds the pixel's corners when the caller already has them (shared with
/// the neighbours in the render loop); otherwise they are traced here.
#[inline]
pub(super) fn shade_pixel<R: Recorder>(
    tracer: &mut Tracer<'_>,
    x: u32,
    y: u32,
    permutation: &mut Vec<u32>,
    rec: &mut R,
    base: Option<Base>,
    mut after_sample: impl FnMut(&mut R, [f64; 2], Rgb),
) -> Rgb {
    let world = tracer.world;
    let s = world.settings;
    if let Some(a) = s.adaptive {
        let base = base.unwrap_or_else(|| {
            // The neighbourhood only steers the decision: traced apart, so that this pixel's
            // tree and stats hold its own samples alone, which are traced again to record them.
            let grid = BaseGrid::trace(&mut Tracer::new(world), a.threshold, x, y, x + 1, y + 1);
            for [px, py] in Base::positions(s.seed, x, y) {
                sample(tracer, rec, &mut after_sample, px, py);
            }
            grid.pixel(x, y)
        });
        let (colour, treatment) = adaptive::shade(&a, s.seed, x, y, &base, |pos, out| {
            if R::RECORDS {
                // One by one: the recorder sees each sample's tree, then `after_sample`.
                for (&[px, py], o) in pos.iter().zip(out) {
                    *o = sample(tracer, rec, &mut after_sample, px, py);
                }
            } else {
                tracer.primaries(pos, out, rec);
                for (&p, &c) in pos.iter().zip(out.iter()) {
                    after_sample(rec, p, c);
                }
            }
        });
        treatment.count(&mut tracer.stats.pixels);
        return colour;
    }
    let pattern = s.samples;
    let mut sum = Rgb::BLACK;
    pixel_samples(pattern, s.seed, x, y, permutation, |px, py| {
        sum += sample(tracer, rec, &mut after_sample, px, py);
    });
    sum * (1.0 / pattern.count() as f64)
}

/// Buffers of `shade_adaptive_band`, kept for a band's pixels.
#[derive(Default)]
pub(super) struct AdaptiveScratch {
    /// Pixels still sampling: where they are, and what they took.
    pending: Vec<(u32, u32, Pending)>,
    /// The samples of the current stage: their pixel's place in `pending`, and where.
    queue: Vec<(u32, [f64; 2])>,
}

/// Columns of the strips a band's pixels are taken in: a packet of probes (four a pixel)
/// then comes from a patch of 8 × 2 pixels, not from a stretch of one row.
pub(super) const STRIP: u32 = 8;

/// Adaptive sampling of the pixels of `rect` (a band of an adaptive tile) into its rows `out`
/// and `classes`; returns the pixels written. The pixels' stages (`Pending`) run side by
/// side: the first stage of every pixel that needs one, its samples in packets of `PACKET`
/// across pixels (`adaptive::shade` alone gives a pixel's four probes, too few for a packet),
/// then the refinement of those whose probes disagreed. A pixel takes its samples in its own
/// order, so its colour and treatment are those `shade` gives.
pub(super) fn shade_adaptive_band<R: Recorder>(
    tracer: &mut Tracer<'_>,
    rec: &mut R,
    (grid, a): (&BaseGrid, &Adaptive),
    Rect { x0, y0, x1, y1 }: Rect,
    scratch: &mut AdaptiveScratch,
    out: &mut [&mut [MaybeUninit<Rgb>]],
    mut classes: Option<&mut [&mut [u8]]>,
) -> usize {
    let seed = tracer.world.settings.seed;
    let AdaptiveScratch { pending, queue } = scratch;
    let mut writes = 0;
    let mut finish = |tracer: &mut Tracer<'_>, x: u32, y: u32, colour: Rgb, t: Treatment| {
        let (i, j) = ((x - x0) as usize, (y - y0) as usize);
        out[j][i].write(colour);
        if let Some(c) = classes.as_mut() {
            c[j][i] = PixelClass::of(t);
        }
        t.count(&mut tracer.stats.pixels);
        writes += 1;
    };
    pending.clear();
    for sx in (x0..x1).step_by(STRIP as usize) {
        for y in y0..y1 {
            for x in sx..(sx + STRIP).min(x1) {
                match Pending::start(a, seed, x, y, &grid.pixel(x, y)) {
                    Step::Done(c, t) => finish(tracer, x, y, c, t),
                    Step::Shoot(p) => pending.push((x, y, p)),
                }
            }
        }
    }
    let (mut pos, mut colour) = ([[0.0; 2]; PACKET], [Rgb::BLACK; PACKET]);
    while !pending.is_empty() {
        queue.clear();
        for (j, (_, _, p)) in pending.iter().enumerate() {
            queue.extend(p.stage().map(|i| (j as u32, p.position(i))));
        }
        for chunk in queue.chunks(PACKET) {
            let n = chunk.len();
            for (q, &(_, at)) in pos.iter_mut().zip(chunk) {
                *q = at;
            }
            tracer.primaries(&pos[..n], &mut colour[..n], rec);
            for (&(j, _), &c) in chunk.iter().zip(&colour[..n]) {
                pending[j as usize].2.take(c);
            }
        }
        let mut kept = 0;
        for j in 0..pending.len() {
            let (x, y, p) = pending[j];
            match p.next(a.threshold) {
                Step::Done(c, t) => finish(tracer, x, y, c, t),
                Step::Shoot(p) => {
                    pending[kept] = (x, y, p);
                    kept += 1;
                }
            }
        }
        pending.truncate(kept);
    }
    writes
}

/// Buffers of `shade_band`, kept for a band's pixels.
#[derive(Default)]
pub(super) struct BandScratch {
    permutation: Vec<u32>,
    /// Every pixel's sample positions, pixel after pixel.
    positions: Vec<[f64; 2]>,
    sums: Vec<Rgb>,
}

/// Uniform sampling of the pixels of `rect` (a band of a tile) into its rows `out`; returns
/// the pixels written. Sample i of every pixel traced together, the camera rays in packets of
/// `PACKET` (4 rows of 16 pixels: one packet per sample). Each pixel's colour is its samples
/// summed in their order and scaled, exactly as `shade_pixel` computes it.
pub(super) fn shade_band<R: Recorder>(
    tracer: &mut Tracer<'_>,
    rec: &mut R,
    Rect { x0, y0, x1, y1 }: Rect,
    scratch: &mut BandScratch,
    out: &mut [&mut [MaybeUninit<Rgb>]],
) -> usize {
    let s = tracer.world.settings;
    if s.samples == SamplePattern::Centre {
        return shade_band_centres(tracer, rec, Rect { x0, y0, x1, y1 }, out);
    }
    let BandScratch {
        permutation,
        positions,
        sums,
    } = scratch;
    let pixels = ((x1 - x0) * (y1 - y0)) as usize;
    let n = s.samples.count() as usize;
    positions.clear();
    positions.reserve(pixels * n);
    for y in y0..y1 {
        for x in x0..x1 {
            pixel_samples(s.samples, s.seed, x, y, permutation, |px, py| {
                positions.push([px, py])
            });
        }
    }
    debug_assert_eq!(positions.len(), pixels * n);
    sums.clear();
    sums.resize(pixels, Rgb::BLACK);
    let mut pos = [[0.0; 2]; PACKET];
    let mut colour = [Rgb::BLACK; PACKET];
    for i in 0..n {
        for start in (0..pixels).step_by(PACKET) {
            let m = (pixels - start).min(PACKET);
            for k in 0..m {
                pos[k] = positions[(start + k) * n + i];
            }
            tracer.primaries(&pos[..m], &mut colour[..m], rec);
            for k in 0..m {
                sums[start + k] += colour[k];
            }
        }
    }
    let scale = 1.0 / n as f64;
    let mut writes = 0;
    for (row, sums) in out.iter_mut().zip(sums.chunks_exact((x1 - x0) as usize)) {
        for (px, &sum) in row.iter_mut().zip(sums) {
            px.write(sum * scale);
            writes += 1;
        }
    }
    writes
}

/// `shade_band` with one sample a pixel, at its centre: the packets' positions made where
/// their rays are (`Centres`), and each colour written as it comes (no lists of positions and
/// sums). The colour is the same sum of one sample, scaled by 1, so the same bits.
fn shade_band_centres<R: Recorder>(
    tracer: &mut Tracer<'_>,
    rec: &mut R,
    Rect { x0, y0, x1, y1 }: Rect,
    out: &mut [&mut [MaybeUninit<Rgb>]],
) -> usize {
    let mut colour = [Rgb::BLACK; PACKET];
    let width = (x1 - x0) as usize;
    let total = width * (y1 - y0) as usize;
    let mut start = 0;
    while start < total {
        let n = (total - start).min(PACKET);
        let centres = Centres {
            x0,
            y0,
            width: x1 - x0,
            start,
            n,
        };
        tracer.primaries(&centres, &mut colour[..n], rec);
        // Row by row: the part of each row the packet covers.
        let mut k = 0;
        while k < n {
            let (row, col) = ((start + k) / width, (start + k) % width);
            let take = (width - col).min(n - k);
            for (px, &c) in out[row][col..col + take].iter_mut().zip(&colour[k..k + take]) {
                // 0 + c as the sum of one sample is (a −0 made +0); its scaling by 1 is no
                // operation (c is no signalling NaN: arithmetic makes none).
                px.write(Rgb::BLACK + c);
            }
            k += take;
        }
        start += n;
    }
    total
}

/// One primary ray through film position (px, py): a pure function of the position.
#[inline]
pub(super) fn sample<R: Recorder>(
    tracer: &mut Tracer<'_>,
    rec: &mut R,
    after_sample: &mut impl FnMut(&mut R, [f64; 2], Rgb),
    px: f64,
    py: f64,
) -> Rgb {
    let c = tracer.primary(px, py, rec);
    after_sample(rec, [px, py], c);
    c
}

/// What adaptive sampling did with a pixel (`stats::PixelCounts` counts them).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum PixelClass {
    Smooth = 1,
    Checked = 2,
    Refined = 3,
}

impl PixelClass {
    /// The class of a pixel adaptive sampling treated so.
    pub(super) fn of(t: Treatment) -> u8 {
        (match t {
            Treatment::Smooth => PixelClass::Smooth,
            Treatment::Checked => PixelClass::Checked,
            Treatment::Refined => PixelClass::Refined,
        }) as u8
    }

    /// The class of the pixel shaded between two readings of the counters.
    pub(super) fn between(before: PixelCounts, after: PixelCounts) -> u8 {
        if after.refined > before.refined {
            PixelClass::Refined as u8
        } else if after.checked > before.checked {
            PixelClass::Checked as u8
        } else {
            PixelClass::Smooth as u8
        }
    }
}

/// A rectangle of pixels, `x0..x1` × `y0..y1`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rect {
    pub x0: u32,
    pub y0: u32,
    pub x1: u32,
    pub y1: u32,
}
