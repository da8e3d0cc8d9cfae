//! The parallel render loop: tiles over rayon, a progress callback, a cancellation flag
//! (checked per tile, per pixel or band of pixels, and by the tracer per sample), the ray
//! budget; whole images and rectangles of them (a Redis worker's tiles).

use super::adaptive::BaseGrid;
use super::budget::Budget;
use super::pixel::*;
use super::record::{NoRecord, Recorder};
use super::stats::Stats;
use super::tracer::Tracer;
use super::world::World;
use crate::math::Rgb;
use rayon::prelude::*;
use std::mem::MaybeUninit;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

/// Tile side. Adaptive tiles are larger: each traces a one-pixel ring of corners around
/// itself for its edge pixels' decisions ((w + 3)² for w² pixels: 64, 10% more; 16, 41%).
pub(super) const TILE: u32 = 16;

pub(super) const ADAPTIVE_TILE: u32 = 64;

/// Rows of a tile traced together with uniform sampling: a band of 4 × 16 pixels is one
/// packet of camera rays per sample.
pub(super) const BAND: u32 = 4;
/// Tiles a thread of a frame, at least, for a uniformly sampled tile's bands to be traced one
/// after another (`render_rect`): fewer, and they go in parallel.
const TILES_A_THREAD: usize = 8;

/// A finished render: linear colours, top row first.
#[derive(Clone, Debug)]
pub struct Rendered {
    pub width: u32,
    pub height: u32,
    pub pixels: Vec<Rgb>,
    pub stats: Stats,
    /// What adaptive sampling did with each pixel (`PixelClass` as u8, top row first);
    /// empty for uniform sampling.
    pub classes: Vec<u8>,
}

/// Why a render stopped before the end.
#[derive(Debug, thiserror::Error, PartialEq, Eq, Clone, Copy)]
pub enum Stopped {
    #[error("render cancelled")]
    Cancelled,
    #[error(
        "the render cast more than its budget of {limit} rays (render.max_rays, or the \
         server's --max-rays-per-job)"
    )]
    BudgetExceeded { limit: u64 },
}

/// The rays a band cast before the budget stopped it, reported (a failed job says what it
/// spent).
fn report_spent(control: RenderControl<'_>, tracer: &Tracer<'_>) {
    if let Some(report) = control.stats {
        report(&tracer.stats);
    }
}

/// Hooks a caller can give a render.
#[derive(Default, Clone, Copy)]
pub struct RenderControl<'a> {
    /// Once set, the render stops within about one sample's time and returns `Stopped::Cancelled`.
    pub cancel: Option<&'a AtomicBool>,
    /// Called with the fraction of rows done (per tile column), from worker threads.
    pub progress: Option<&'a (dyn Fn(f64) + Sync)>,
    /// Called with the counts of each piece of work as it finishes (a tile's corner grid, a
    /// row), from worker threads: their sum is the render's stats, so a caller can show
    /// them while it runs.
    pub stats: Option<&'a (dyn Fn(&Stats) + Sync)>,
    /// Trace every camera ray on its own, never in packets: the reference the packet path
    /// is checked against (the two give the same bytes).
    pub single_rays: bool,
}

/// Render the whole image on the current rayon pool.
pub fn render(world: &World, control: RenderControl<'_>) -> Result<Rendered, Stopped> {
    render_with::<NoRecord>(world, control)
}

/// `render` with another recorder per pixel (the benchmark uses this to price the hooks).
pub fn render_with<R: Recorder + Default>(
    world: &World,
    control: RenderControl<'_>,
) -> Result<Rendered, Stopped> {
    let (w, h) = (world.camera.width, world.camera.height);
    let tile = match world.settings.adaptive {
        Some(_) => ADAPTIVE_TILE,
        None => TILE,
    };
    let tiles_x = w.div_ceil(tile);
    let tiles_y = h.div_ceil(tile);
    let n_tiles = (tiles_x * tiles_y) as usize;
    // Progress counts rows of tiles (every tile column has all h rows): finer than tiles, so
    // a small image of heavy pixels still reports it.
    let n_rows = tiles_x as usize * h as usize;
    let rows_done = AtomicUsize::new(0);
    let budget = Budget::new(world.settings.max_rays);
    let rows = Rows {
        done: &rows_done,
        total: n_rows,
    };
    let adaptive = world.settings.adaptive.is_some();
    // Every tile writes its own rows of the frame: each pixel written once, by the worker
    // that traced it, into memory the allocator hands over untouched. (Tiles returned as
    // blocks and copied into the frame after, the frame's fresh pages were first touched on
    // one thread, serially, and the blocks' 24 bytes a pixel walked a second time: a tenth of
    // a large frame's whole command.)
    let n = (w * h) as usize;
    let mut frame = unwritten_frame(n);
    let mut classes = vec![0u8; if adaptive { n } else { 0 }];
    let (w_, tile_) = (w as usize, tile as usize);
    let pixel_tiles = tile_rows(&mut frame, w_, tile_);
    let class_tiles = match adaptive {
        true => tile_rows(&mut classes, w_, tile_),
        false => (0..n_tiles).map(|_| Vec::new()).collect(),
    };
    let tile_stats: Vec<(Stats, usize)> = pixel_tiles
        .into_par_iter()
        .zip(class_tiles)
        .enumerate()
        .map(|(i, (pixels, classes))| {
            let (tx, ty) = (i as u32 % tiles_x, i as u32 / tiles_x);
            let (x0, y0) = (tx * tile, ty * tile);
            let rect = Rect {
                x0,
                y0,
                x1: (x0 + tile).min(w),
                y1: (y0 + tile).min(h),
            };
            let out = RectOut { pixels, classes };
            render_rect::<R>(world, control, &budget, &rows, rect, out)
        })
        .collect::<Result<_, _>>()?;
    let mut stats = Stats::default();
    let mut writes = 0;
    for (st, n) in &tile_stats {
        stats += *st;
        writes += n;
    }
    Ok(Rendered {
        width: w,
        height: h,
        pixels: written(frame, writes),
        stats,
        classes,
    })
}

/// A frame of `n` pixels yet to be written, in memory the allocator hands over untouched
/// (zeroing it would touch every page on this thread, before the render).
pub(super) fn unwritten_frame(n: usize) -> Box<[MaybeUninit<Rgb>]> {
    Box::new_uninit_slice(n)
}

/// The frame once every pixel is written, `writes` the pixels written into it as
/// `render_rect` counts them. The rows it hands out are disjoint slices of the frame, and
/// each is walked once, by one iterator, each step writing one pixel: no pixel is written
/// twice, so as many writes as pixels mean every pixel was written.
#[allow(unsafe_code)]
pub(super) fn written(frame: Box<[MaybeUninit<Rgb>]>, writes: usize) -> Vec<Rgb> {
    assert_eq!(writes, frame.len(), "a render left pixels unwritten");
    // SAFETY: every element was written (above).
    unsafe { frame.assume_init() }.into_vec()
}

/// The rows of a `w`-wide frame cut at the edges of `tile`-square tiles: per tile, in the
/// tiles' row-major order, its rows (clipped to the frame).
pub(super) fn tile_rows<T>(frame: &mut [T], w: usize, tile: usize) -> Vec<Vec<&mut [T]>> {
    let tiles_x = w.div_ceil(tile);
    let mut tiles: Vec<Vec<&mut [T]>> = Vec::new();
    for (y, row) in frame.chunks_mut(w).enumerate() {
        if y % tile == 0 {
            tiles.extend((0..tiles_x).map(|_| Vec::with_capacity(tile)));
        }
        let first = tiles.len() - tiles_x;
        for (piece, rows) in row.chunks_mut(tile).zip(&mut tiles[first..]) {
            rows.push(piece);
        }
    }
    tiles
}

/// Where a rectangle's pixels go: its rows in the frame, and its rows of pixel classes
/// (adaptive sampling; empty otherwise).
pub(super) struct RectOut<'a> {
    pixels: Vec<&'a mut [MaybeUninit<Rgb>]>,
    classes: Vec<&'a mut [u8]>,
}

/// Rows done against rows to do, for the progress callback.
pub(super) struct Rows<'a> {
    done: &'a AtomicUsize,
    total: usize,
}

/// Render the pixels of `rect` (clipped to the image), top row first, on the current rayon
/// pool: the same bytes as those pixels of `render`, wherever the rectangle lies, adaptive
/// sampling included. Each pixel's colour depends only on the scene and its position: its
/// samples are seeded by position, and an adaptive rectangle traces the ring of corners
/// around itself that its edge pixels' decisions need (the neighbours' corners). So an image
/// can be rendered in pieces anywhere and assembled. Only the stats depend on the pieces (a
/// ring is traced by both rectangles it borders). The budget (`render.max_rays`) applies to
/// the rectangle on its own.
pub fn render_region(
    world: &World,
    rect: Rect,
    control: RenderControl<'_>,
) -> Result<Rendered, Stopped> {
    render_region_within(world, rect, control, world.settings.max_rays)
}

/// `render_region` with at most `max_rays` rays (what is left of a job's budget when its
/// tiles render apart).
pub fn render_region_within(
    world: &World,
    rect: Rect,
    control: RenderControl<'_>,
    max_rays: u64,
) -> Result<Rendered, Stopped> {
    let (w, h) = (world.camera.width, world.camera.height);
    let rect = Rect {
        x0: rect.x0.min(w),
        y0: rect.y0.min(h),
        x1: rect.x1.min(w),
        y1: rect.y1.min(h),
    };
    let width = rect.x1.saturating_sub(rect.x0);
    let height = rect.y1.saturating_sub(rect.y0);
    if width == 0 || height == 0 {
        return Ok(Rendered {
            width,
            height,
            pixels: Vec::new(),
            stats: Stats::default(),
            classes: Vec::new(),
        });
    }
    let budget = Budget::new(max_rays);
    let done = AtomicUsize::new(0);
    let rows = Rows {
        done: &done,
        total: height as usize,
    };
    let n = (width * height) as usize;
    let mut frame = unwritten_frame(n);
    let mut classes = vec![
        0u8;
        if world.settings.adaptive.is_some() {
            n
        } else {
            0
        }
    ];
    let out = RectOut {
        pixels: frame.chunks_mut(width as usize).collect(),
        classes: classes.chunks_mut(width as usize).collect(),
    };
    let (stats, writes) = render_rect::<NoRecord>(world, control, &budget, &rows, rect, out)?;
    Ok(Rendered {
        width,
        height,
        pixels: written(frame, writes),
        stats,
        classes,
    })
}

/// The pixels of one rectangle (a tile of `render`, or `render_region`'s), rows in parallel,
/// written into `out`; its stats and the pixels written (all of them when it returns `Ok`).
///
/// Kept whole: the band loop, the adaptive grid and the budget share one set of per-rectangle
/// counters that a split would pass around by the handful.
pub(super) fn render_rect<R: Recorder + Default>(
    world: &World,
    control: RenderControl<'_>,
    budget: &Budget,
    rows_done: &Rows<'_>,
    Rect { x0, y0, x1, y1 }: Rect,
    mut out: RectOut<'_>,
) -> Result<(Stats, usize), Stopped> {
    let over = || Stopped::BudgetExceeded {
        limit: budget.limit,
    };
    if control.cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
        return Err(Stopped::Cancelled);
    }
    let mut tracer = Tracer::cancellable(world, control.cancel).with_budget(budget);
    tracer.single_rays = control.single_rays;
    let grid = world
        .settings
        .adaptive
        .map(|a| BaseGrid::trace(&mut tracer, a.threshold, x0, y0, x1, y1));
    if tracer.cancelled() {
        return Err(Stopped::Cancelled);
    }
    let within = tracer.settle_budget();
    if let Some(report) = control.stats {
        report(&tracer.stats);
    }
    if !within {
        return Err(over());
    }
    // The rows of a tile in parallel too: an adaptive tile's cost follows the picture,
    // and without this the last heavy tile of a render runs on one thread alone.
    // Sampling goes by bands of rows, their camera rays in packets (uniform: sample i of every
    // pixel; adaptive: each stage of every pixel that needs one), the reference path and
    // recorded adaptive renders (whose recorder takes a pixel's samples together) by single
    // rows, pixel by pixel.
    let recorded_adaptive = grid.is_some() && R::RECORDS;
    let packets = !control.single_rays && !recorded_adaptive;
    let band = if packets { BAND } else { 1 };
    let mut class_bands = out.classes.chunks_mut(band as usize);
    let bands: Vec<_> = out
        .pixels
        .chunks_mut(band as usize)
        .zip((y0..y1).step_by(band as usize))
        .map(|(rows, y)| (y, rows, class_bands.next()))
        .collect();
    type Pixels<'a, 'b> = &'a mut [&'b mut [MaybeUninit<Rgb>]];
    type Band<'a, 'b> = (u32, Pixels<'a, 'b>, Option<&'a mut [&'b mut [u8]]>);
    let shade = |(y, rows, classes): Band<'_, '_>| {
        let y_end = (y + band).min(y1);
        let mut tracer = Tracer::cancellable(world, control.cancel).with_budget(budget);
        tracer.single_rays = control.single_rays;
        let mut rec = R::default();
        let mut writes = 0;
        if packets {
            let rect = Rect {
                x0,
                y0: y,
                x1,
                y1: y_end,
            };
            writes = match (&grid, world.settings.adaptive) {
                (Some(grid), Some(a)) => shade_adaptive_band(
                    &mut tracer,
                    &mut rec,
                    (grid, &a),
                    rect,
                    &mut AdaptiveScratch::default(),
                    rows,
                    classes,
                ),
                _ => shade_band(
                    &mut tracer,
                    &mut rec,
                    rect,
                    &mut BandScratch::default(),
                    rows,
                ),
            };
            if tracer.cancelled() {
                return Err(Stopped::Cancelled);
            }
            if !tracer.settle_budget() {
                report_spent(control, &tracer);
                return Err(over());
            }
        } else {
            let mut permutation = Vec::new();
            let mut classes = classes.and_then(|c| c.first_mut()).map(|c| c.iter_mut());
            for (x, px) in (x0..x1).zip(rows[0].iter_mut()) {
                let before = tracer.stats.pixels;
                px.write(shade_pixel(
                    &mut tracer,
                    x,
                    y,
                    &mut permutation,
                    &mut rec,
                    grid.as_ref().map(|g| g.pixel(x, y)),
                    |_, _, _| {},
                ));
                writes += 1;
                if let Some(class) = classes.as_mut().and_then(|c| c.next()) {
                    *class = PixelClass::between(before, tracer.stats.pixels);
                }
                // Once cancelled, the samples since came back black: drop the image.
                if tracer.cancelled() {
                    return Err(Stopped::Cancelled);
                }
                if !tracer.settle_budget() {
                    report_spent(control, &tracer);
                    return Err(over());
                }
            }
        }
        if let Some(report) = control.stats {
            report(&tracer.stats);
        }
        let k = rows_done
            .done
            .fetch_add((y_end - y) as usize, Ordering::Relaxed)
            + (y_end - y) as usize;
        if let Some(p) = control.progress {
            p(k as f64 / rows_done.total as f64);
        }
        Ok((tracer.stats, writes))
    };
    // Uniform sampling's bands one after another where the frame has tiles enough to keep
    // every thread busy: a band is one packet there, and a parallel task for each cost 8
    // instructions a ray (of 1337, a primary-only render of a mesh). An adaptive tile's bands
    // (whose cost follows the picture) and a small frame's go in parallel.
    let tiles = world.camera.width.div_ceil(TILE) as usize * world.camera.height.div_ceil(TILE) as usize;
    let band_stats: Vec<(Stats, usize)> =
        if grid.is_none() && tiles >= TILES_A_THREAD * rayon::current_num_threads() {
            bands.into_iter().map(shade).collect::<Result<_, _>>()?
        } else {
            bands.into_par_iter().map(shade).collect::<Result<_, _>>()?
        };
    let mut writes = 0;
    for (st, n) in band_stats {
        tracer.stats += st;
        writes += n;
    }
    Ok((tracer.stats, writes))
}
