//! Properties of the render loop: determinism across thread counts, the ray-tree path equal
//! to the render path, and the BVH equal to brute force, bit for bit.

use raytree::render::pixel_color;
use raytree::{Scene, render, trace_pixel};
use std::path::Path;

fn small_desc(name: &str, w: u32, h: u32) -> raytree::scene::SceneDesc {
    let text = std::fs::read_to_string(Path::new("scenes").join(name)).unwrap();
    let mut desc: raytree::scene::SceneDesc = serde_json::from_str(&text).unwrap();
    desc.camera.width = w;
    desc.camera.height = h;
    desc
}

fn small(name: &str, w: u32, h: u32) -> Scene {
    Scene::from_desc(small_desc(name, w, h), &Default::default()).unwrap()
}

const SCENES: &[&str] = &[
    "whitted.json",
    "quadrics.json",
    "polyhedra.json",
    "dispersion.json",
    "mesh.json",
    "spectral.json",
];

/// Render on a pool of its own with `threads` threads.
fn render_on(threads: usize, world: &raytree::World) -> raytree::Rendered {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| render(world, Default::default()).unwrap())
}

#[test]
fn one_thread_and_many_threads_give_bit_identical_images() {
    for name in SCENES {
        let s = small(name, 64, 48);
        let (one, many) = (render_on(1, &s.world), render_on(5, &s.world));
        assert!(one.pixels == many.pixels, "{name}");
        assert_eq!(one.stats, many.stats, "{name}");
    }
}

#[test]
fn the_ray_tree_colour_equals_the_rendered_colour_of_every_pixel() {
    for name in SCENES {
        let s = small(name, 24, 18);
        let img = render(&s.world, Default::default()).unwrap();
        for y in 0..18 {
            for x in 0..24 {
                let tree = trace_pixel(&s.world, x, y);
                assert_eq!(
                    tree.color,
                    img.pixels[(y * 24 + x) as usize],
                    "{name} ({x}, {y})"
                );
                assert_eq!(pixel_color(&s.world, x, y), tree.color);
                let mean = tree
                    .samples
                    .iter()
                    .map(|s| s.color)
                    .fold(raytree::math::Rgb::BLACK, |a, b| a + b);
                assert_eq!(mean * (1.0 / tree.samples.len() as f64), tree.color);
            }
        }
    }
}

#[test]
fn the_bvh_changes_no_pixel() {
    for name in SCENES {
        let s = small(name, 48, 36);
        let fast = render(&s.world, Default::default()).unwrap();
        let mut brute = s.world.clone();
        brute.geometry.use_bvh = false;
        let slow = render(&brute, Default::default()).unwrap();
        assert!(fast.pixels == slow.pixels, "{name}");
    }
}

#[test]
fn a_cancelled_render_stops_with_an_error() {
    let s = small("whitted.json", 64, 48);
    let flag = std::sync::atomic::AtomicBool::new(true);
    let r = render(
        &s.world,
        raytree::RenderControl {
            cancel: Some(&flag),
            ..Default::default()
        },
    );
    assert!(r.is_err());
}

#[test]
fn progress_reaches_one() {
    let s = small("whitted.json", 64, 48);
    let last = std::sync::Mutex::new(0.0f64);
    let cb = |f: f64| {
        let mut l = last.lock().unwrap();
        *l = l.max(f);
    };
    render(
        &s.world,
        raytree::RenderControl {
            progress: Some(&cb),
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(*last.lock().unwrap(), 1.0);
}

fn adaptive(name: &str, w: u32, h: u32, threshold: f64, max_samples: u32) -> Scene {
    let mut desc = small_desc(name, w, h);
    desc.render.adaptive = Some(raytree::scene::desc::AdaptiveDesc {
        threshold,
        max_samples,
    });
    Scene::from_desc(desc, &Default::default()).unwrap()
}

#[test]
fn adaptive_sampling_is_deterministic_and_the_ray_tree_matches_it() {
    let s = adaptive("whitted.json", 40, 30, 0.05, 16);
    let (one, many) = (render_on(1, &s.world), render_on(4, &s.world));
    assert!(one.pixels == many.pixels);
    // The corner grid's rows of blocks are traced on tracers of their own: their counts
    // summed in any order are the same.
    assert_eq!(one.stats, many.stats);
    let mut kinds = std::collections::BTreeMap::new();
    // Camera rays beyond the corners, pixel by pixel.
    let mut beyond_corners = 0u64;
    let mut counted = raytree::render::stats::PixelCounts::default();
    for y in 0..30 {
        for x in 0..40 {
            let t = trace_pixel(&s.world, x, y);
            assert_eq!(t.color, one.pixels[(y * 40 + x) as usize], "({x}, {y})");
            // The four corners; 4 more next to a busy pixel; the whole pattern of 16 in a busy
            // pixel, or in its neighbour when the 4 see a change, and then the corners are
            // probes, traced but not averaged.
            let n = t.samples.len();
            assert!([4, 8, 16].contains(&n), "({x}, {y}): {n} samples");
            let refined = n == 16;
            assert_eq!(t.probes.len(), if refined { 4 } else { 0 });
            assert_eq!(t.stats.rays.primary, n as u64 + t.probes.len() as u64);
            let corners = if refined { &t.probes } else { &t.samples[..4] };
            let (fx, fy) = (x as f64, y as f64);
            // Each corner within a quarter pixel of it (jittered against moiré), and the same
            // ray for the pixels that share it.
            let offsets = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]];
            for (p, c) in corners.iter().zip(offsets) {
                let d = [p.position[0] - fx - c[0], p.position[1] - fy - c[1]];
                assert!(d[0].abs() <= 0.25 && d[1].abs() <= 0.25, "({x}, {y}) {p:?}");
            }
            if x > 0 {
                let left = trace_pixel(&s.world, x - 1, y);
                let left = match left.probes.is_empty() {
                    true => &left.samples,
                    false => &left.probes,
                };
                assert_eq!(left[1].position, corners[0].position, "shared corner");
                assert_eq!(left[1].color, corners[0].color, "shared corner");
            }
            // The contract: a pixel's colour is the mean of its samples' colours.
            for c in 0..3 {
                let mean = t.samples.iter().map(|s| s.color.0[c]).sum::<f64>() / n as f64;
                assert!((mean - t.color.0[c]).abs() <= 1e-12, "({x}, {y})");
            }
            *kinds.entry(n).or_insert(0) += 1;
            beyond_corners += if refined { n as u64 } else { n as u64 - 4 };
            // The pixel's stats say which it was.
            let p = t.stats.pixels;
            assert_eq!(
                [p.smooth, p.checked, p.refined],
                [(n == 4) as u64, (n == 8) as u64, refined as u64],
                "({x}, {y})"
            );
            counted.smooth += p.smooth;
            counted.checked += p.checked;
            counted.refined += p.refined;
        }
    }
    assert_eq!(kinds.len(), 3, "every kind of pixel occurs: {kinds:?}");
    assert_eq!(
        one.stats.pixels, counted,
        "the render counts what the trees show"
    );
    // One tile: the corners of its 40 × 30 pixels and of their one-pixel ring, each traced
    // once and counted once, and every sample beyond them.
    assert_eq!(
        one.stats.rays.primary,
        43 * 33 + beyond_corners,
        "the render counts every camera ray once"
    );
}

#[test]
fn adaptive_sampling_refines_only_where_the_picture_changes() {
    let s = adaptive("whitted.json", 64, 48, 0.05, 16);
    let img = render(&s.world, Default::default()).unwrap();
    let primary = img.stats.rays.primary;
    // Corners are shared: a tile of w×h pixels traces the corners of its pixels and of a
    // one-pixel ring, (w + 3)(h + 3); here one 64×48 tile. Refined pixels add 4 or 16:
    // fewer than uniform 16 here too.
    let corners = 67 * 51;
    assert!(primary > corners && primary < 64 * 48 * 16, "{primary}");
    let p = img.stats.pixels;
    assert_eq!(p.smooth + p.checked + p.refined, 64 * 48);
    assert_eq!(primary, corners + 4 * p.checked + 16 * p.refined);
    // With a threshold no contrast exceeds (sRGB differences are at most 1), nothing is busy:
    // only faint pixels, corners apart by more than a quarter of it, take their four probes,
    // and as those cannot disagree by more than the threshold either, none is refined.
    let faint = adaptive("whitted.json", 64, 48, 1.0, 16);
    let st = render(&faint.world, Default::default()).unwrap().stats;
    assert!(
        st.pixels.checked > 0 && st.pixels.refined == 0,
        "{:?}",
        st.pixels
    );
    assert_eq!(st.rays.primary, corners + 4 * st.pixels.checked);
    // With one whose quarter no contrast exceeds, nothing is checked: the corners alone.
    let flat = adaptive("whitted.json", 64, 48, 4.0, 16);
    let st = render(&flat.world, Default::default()).unwrap().stats;
    assert_eq!(st.rays.primary, corners);
    assert_eq!(st.pixels.smooth, 64 * 48);
}

/// Renders `world` in the rectangles cut at `xs` × `ys` and assembles them.
fn render_in_pieces(world: &raytree::World, xs: &[u32], ys: &[u32]) -> Vec<raytree::math::Rgb> {
    let (w, h) = (world.camera.width, world.camera.height);
    let mut out = vec![raytree::math::Rgb::BLACK; (w * h) as usize];
    for yy in ys.windows(2) {
        for xx in xs.windows(2) {
            let rect = raytree::render::Rect {
                x0: xx[0],
                y0: yy[0],
                x1: xx[1],
                y1: yy[1],
            };
            let piece = raytree::render::render_region(world, rect, Default::default()).unwrap();
            let x1 = xx[1].min(w);
            assert_eq!(piece.width, x1 - xx[0]);
            for (j, row) in piece.pixels.chunks(piece.width as usize).enumerate() {
                let at = ((yy[0] + j as u32) * w + xx[0]) as usize;
                out[at..at + row.len()].copy_from_slice(row);
            }
        }
    }
    out
}

#[test]
fn an_image_rendered_in_pieces_anywhere_is_bit_identical_to_the_whole() {
    // Cuts off the render's own tile grid (16, or 64 adaptive), the last piece reaching past
    // the image edge: a piece's pixels do not depend on where it lies.
    let (xs, ys) = ([0, 13, 40, 51, 70], [0, 7, 29, 48]);
    for name in SCENES {
        let s = small(name, 64, 48);
        let whole = render(&s.world, Default::default()).unwrap();
        assert!(
            render_in_pieces(&s.world, &xs, &ys) == whole.pixels,
            "{name}"
        );
    }
    for name in ["whitted.json", "quadrics.json"] {
        let s = adaptive(name, 64, 48, 0.02, 16);
        let whole = render(&s.world, Default::default()).unwrap();
        assert!(
            render_in_pieces(&s.world, &xs, &ys) == whole.pixels,
            "adaptive {name}"
        );
    }
    let s = small("whitted.json", 8, 6);
    let empty = raytree::render::Rect {
        x0: 9,
        y0: 0,
        x1: 12,
        y1: 6,
    };
    let none = raytree::render::render_region(&s.world, empty, Default::default()).unwrap();
    assert_eq!((none.width, none.pixels.len()), (0, 0));
}
