//! The parallel render loop: tiles over rayon, a progress callback, a cancellation flag
//! checked per tile, and the per-pixel sample loop shared with the ray-tree endpoint.

use super::record::{NoRecord, Node, RayTree, Recorder};
use super::stats::Stats;
use super::tracer::{RayState, Tracer};
use super::world::World;
use crate::math::{Rgb, SamplePattern, pixel_samples};
use rayon::prelude::*;
use serde::Serialize;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

const TILE: u32 = 16;

/// A finished render: linear colours, top row first.
#[derive(Clone, Debug)]
pub struct Rendered {
    pub width: u32,
    pub height: u32,
    pub pixels: Vec<Rgb>,
    pub stats: Stats,
}

#[derive(Debug, thiserror::Error, PartialEq, Eq)]
#[error("render cancelled")]
pub struct Cancelled;

/// Hooks a caller can give a render.
#[derive(Default, Clone, Copy)]
pub struct RenderControl<'a> {
    /// Checked before each tile: once set, the render stops and returns `Cancelled`.
    pub cancel: Option<&'a AtomicBool>,
    /// Called with the fraction of tiles done, from worker threads.
    pub progress: Option<&'a (dyn Fn(f64) + Sync)>,
}

/// Render the whole image on the current rayon pool.
pub fn render(world: &World, control: RenderControl<'_>) -> Result<Rendered, Cancelled> {
    render_with::<NoRecord>(world, control)
}

/// `render` with another recorder per pixel (the benchmark uses this to price the hooks).
pub fn render_with<R: Recorder + Default>(
    world: &World,
    control: RenderControl<'_>,
) -> Result<Rendered, Cancelled> {
    let (w, h) = (world.camera.width, world.camera.height);
    let tiles_x = w.div_ceil(TILE);
    let tiles_y = h.div_ceil(TILE);
    let n_tiles = (tiles_x * tiles_y) as usize;
    let done = AtomicUsize::new(0);
    let tiles: Vec<(Vec<Rgb>, Stats)> = (0..n_tiles)
        .into_par_iter()
        .map(|i| {
            if control.cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                return Err(Cancelled);
            }
            let (tx, ty) = (i as u32 % tiles_x, i as u32 / tiles_x);
            let (x0, y0) = (tx * TILE, ty * TILE);
            let (x1, y1) = ((x0 + TILE).min(w), (y0 + TILE).min(h));
            let mut tracer = Tracer::new(world);
            let mut scratch = Vec::new();
            let mut out = Vec::with_capacity(((x1 - x0) * (y1 - y0)) as usize);
            let mut rec = R::default();
            // Adaptive sampling shares each pixel corner with its neighbours: the tile's
            // corner grid is traced once up front.
            // The grid reaches one corner beyond the tile on every side, for the neighbours'
            // contrast.
            let cw = (x1 - x0 + 3) as usize;
            let grid: Vec<Rgb> = match world.settings.adaptive {
                Some(_) => (y0 as i64 - 1..=y1 as i64 + 1)
                    .flat_map(|y| (x0 as i64 - 1..=x1 as i64 + 1).map(move |x| (x, y)))
                    .map(|(x, y)| {
                        sample(&mut tracer, &mut rec, &mut |_, _, _| {}, x as f64, y as f64)
                    })
                    .collect(),
                None => Vec::new(),
            };
            for y in y0..y1 {
                // Checked per row as well, so that a heavy tile cannot hold up a cancel.
                if control.cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                    return Err(Cancelled);
                }
                for x in x0..x1 {
                    let corners = (!grid.is_empty()).then(|| {
                        let (i, j) = ((x - x0) as usize, (y - y0) as usize);
                        std::array::from_fn(|k| grid[(j + k / 4) * cw + i + k % 4])
                    });
                    out.push(shade_pixel(
                        &mut tracer,
                        x,
                        y,
                        &mut scratch,
                        &mut rec,
                        corners,
                        |_, _, _| {},
                    ));
                }
            }
            let k = done.fetch_add(1, Ordering::Relaxed) + 1;
            if let Some(p) = control.progress {
                p(k as f64 / n_tiles as f64);
            }
            Ok((out, tracer.stats))
        })
        .collect::<Result<_, _>>()?;

    let mut pixels = vec![Rgb::BLACK; (w * h) as usize];
    let mut stats = Stats::default();
    for (i, (tile, st)) in tiles.into_iter().enumerate() {
        stats += st;
        let (tx, ty) = (i as u32 % tiles_x, i as u32 / tiles_x);
        let (x0, y0) = (tx * TILE, ty * TILE);
        let tw = (x0 + TILE).min(w) - x0;
        for (j, row) in tile.chunks(tw as usize).enumerate() {
            let start = ((y0 + j as u32) * w + x0) as usize;
            pixels[start..start + tw as usize].copy_from_slice(row);
        }
    }
    Ok(Rendered {
        width: w,
        height: h,
        pixels,
        stats,
    })
}

/// The colour of pixel (x, y). `after_sample(position, colour)` runs after each sample so a
/// recorder can collect it; the render path passes a no-op. Uniform sampling: the mean of
/// the samples. Adaptive: `corners` are the pixel's corner samples when the caller already
/// has them (shared with the neighbours in the render loop); otherwise they are traced here.
#[inline]
fn shade_pixel<R: Recorder>(
    tracer: &mut Tracer<'_>,
    x: u32,
    y: u32,
    scratch: &mut Vec<u32>,
    rec: &mut R,
    corners: Option<[Rgb; 16]>,
    mut after_sample: impl FnMut(&mut R, [f64; 2], Rgb),
) -> Rgb {
    let world = tracer.world;
    let s = world.settings;
    let pattern = s.samples;
    if let Some(a) = s.adaptive {
        let (fx, fy) = (x as f64, y as f64);
        // The 4×4 corners around the pixel, row by row; the pixel's own are 5, 6, 9, 10.
        let c: [Rgb; 16] = match corners {
            Some(c) => c,
            None => {
                let mut c = [Rgb::BLACK; 16];
                for (k, v) in c.iter_mut().enumerate() {
                    let (px, py) = (fx + (k % 4) as f64 - 1.0, fy + (k / 4) as f64 - 1.0);
                    *v = if matches!(k, 5 | 6 | 9 | 10) {
                        sample(tracer, rec, &mut after_sample, px, py)
                    } else {
                        // Neighbours' corners only steer the decision: not in this pixel's tree.
                        tracer.trace(
                            &world.camera.ray(px, py),
                            RayState::primary(),
                            &mut NoRecord,
                        )
                    };
                }
                c
            }
        };
        // Refine where this pixel's or a neighbour's corners differ: a pixel whose own
        // corners agree by chance in a busy region (a checkerboard at the horizon) still is.
        if contrast(&c) <= a.threshold {
            return (c[5] + c[6] + c[9] + c[10]) * 0.25;
        }
        // Stage one: a 2×2 jittered grid inside the pixel. Where it agrees with the pixel's
        // corners (often the neighbours of an edge, refined only by the rule above), four
        // samples are enough.
        let mut first = [
            c[5],
            c[6],
            c[9],
            c[10],
            Rgb::BLACK,
            Rgb::BLACK,
            Rgb::BLACK,
            Rgb::BLACK,
        ];
        let mut k = 4;
        let mut sum1 = Rgb::BLACK;
        pixel_samples(
            SamplePattern::Grid(2),
            s.seed ^ STAGE_ONE_SEED,
            x,
            y,
            scratch,
            |px, py| {
                let v = sample(tracer, rec, &mut after_sample, px, py);
                first[k] = v;
                k += 1;
                sum1 += v;
            },
        );
        if contrast(&first) <= a.threshold {
            return sum1 * 0.25;
        }
        // Stage two: the full stratified pattern; the pixel is the mean of both stages.
        let mut sum = sum1;
        pixel_samples(a.refine, s.seed, x, y, scratch, |px, py| {
            sum += sample(tracer, rec, &mut after_sample, px, py);
        });
        return sum * (1.0 / (4 + a.refine.count()) as f64);
    }
    let mut sum = Rgb::BLACK;
    pixel_samples(pattern, s.seed, x, y, scratch, |px, py| {
        sum += sample(tracer, rec, &mut after_sample, px, py);
    });
    sum * (1.0 / pattern.count() as f64)
}

/// Decorrelates the adaptive first stage from the final pattern of the same pixel.
const STAGE_ONE_SEED: u64 = 0x51A6_E0E1_5EED_0001;

/// One primary ray through film position (px, py): a pure function of the position.
#[inline]
fn sample<R: Recorder>(
    tracer: &mut Tracer<'_>,
    rec: &mut R,
    after_sample: &mut impl FnMut(&mut R, [f64; 2], Rgb),
    px: f64,
    py: f64,
) -> Rgb {
    let ray = tracer.world.camera.ray(px, py);
    let c = tracer.trace(&ray, RayState::primary(), rec);
    after_sample(rec, [px, py], c);
    c
}

/// Largest difference between the corners in any sRGB-encoded channel (what a viewer sees).
fn contrast(c: &[Rgb]) -> f64 {
    let mut worst = 0.0f64;
    for k in 0..3 {
        let (lo, hi) = c
            .iter()
            .map(|x| crate::film::srgb_encode(x.0[k].clamp(0.0, 1.0)))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                (lo.min(x), hi.max(x))
            });
        worst = worst.max(hi - lo);
    }
    worst
}

#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct SampleTree {
    pub position: [f64; 2],
    pub color: Rgb,
    pub ray: Node,
}

/// The ray tree of one pixel: the response of the trace endpoint.
#[derive(Clone, Debug, Serialize, schemars::JsonSchema)]
pub struct PixelTree {
    pub pixel: [u32; 2],
    pub color: Rgb,
    pub samples: Vec<SampleTree>,
    /// Rays cast for this pixel.
    pub stats: Stats,
}

/// Trace one pixel with the recording recorder. `x < width`, `y < height` (checked by the caller).
pub fn trace_pixel(world: &World, x: u32, y: u32) -> PixelTree {
    trace_with(world, x, y, RayTree::default())
}

#[derive(Debug, thiserror::Error, PartialEq, Eq)]
#[error(
    "the ray tree of this pixel has more than {max_nodes} nodes; lower render.max_depth or raise render.min_weight"
)]
pub struct TreeTooLarge {
    pub max_nodes: usize,
}

/// `trace_pixel`, refusing trees of more than `max_nodes` nodes (all samples together).
pub fn trace_pixel_limited(
    world: &World,
    x: u32,
    y: u32,
    max_nodes: usize,
) -> Result<PixelTree, TreeTooLarge> {
    let t = trace_with(world, x, y, RayTree::with_budget(max_nodes + 1));
    let nodes = count_nodes_of(&t);
    if nodes > max_nodes {
        Err(TreeTooLarge { max_nodes })
    } else {
        Ok(t)
    }
}

fn count_nodes_of(t: &PixelTree) -> usize {
    fn count(n: &Node) -> usize {
        1 + n.children.iter().map(count).sum::<usize>()
    }
    t.samples.iter().map(|s| count(&s.ray)).sum()
}

fn trace_with(world: &World, x: u32, y: u32, mut tree: RayTree) -> PixelTree {
    let mut tracer = Tracer::new(world);
    let mut samples = Vec::new();
    let color = shade_pixel(
        &mut tracer,
        x,
        y,
        &mut Vec::new(),
        &mut tree,
        None,
        |t, position, color| {
            if let Some(ray) = t.take_root() {
                samples.push(SampleTree {
                    position,
                    color,
                    ray,
                });
            }
        },
    );
    PixelTree {
        pixel: [x, y],
        color,
        samples,
        stats: tracer.stats,
    }
}

/// The colour of one pixel on the render path (for tests comparing it with `trace_pixel`).
pub fn pixel_color(world: &World, x: u32, y: u32) -> Rgb {
    let mut tracer = Tracer::new(world);
    shade_pixel(
        &mut tracer,
        x,
        y,
        &mut Vec::new(),
        &mut NoRecord,
        None,
        |_, _, _| {},
    )
}
