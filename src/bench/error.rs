//! Run time against error: ladders of render settings on the benchmark scenes, each image
//! compared with a high-sample reference, with the Pareto frontier of time and error.

use super::metrics::{ImageError, compare};
use super::sphereflake;
use crate::math::Rgb;
use crate::render::render;
use crate::render::stats::{PixelCounts, RayCounts};
use crate::scene::desc::{AdaptiveDesc, SceneDesc};
use crate::scene::{Limits, Scene};
use std::fmt::Write;
use std::time::Instant;

#[derive(Clone, Debug)]
pub struct ErrorOptions {
    pub width: u32,
    pub height: u32,
    /// Uniform samples of the reference image.
    pub reference_samples: u32,
    /// Only these scenes (all when empty).
    pub scenes: Vec<String>,
    /// Only these setting families: uniform, adaptive, min_weight, max_depth (all when empty).
    pub families: Vec<String>,
    /// Where reference images are kept between runs (they are most of the run time).
    pub cache: Option<std::path::PathBuf>,
}

#[derive(Clone, Debug)]
pub struct ErrorRun {
    pub scene: String,
    pub family: &'static str,
    pub setting: String,
    pub seconds: f64,
    pub rays: RayCounts,
    /// What adaptive sampling did with the pixels (zero for the other families).
    pub pixels: PixelCounts,
    pub error: ImageError,
}

fn scenes(opts: &ErrorOptions) -> Vec<(String, SceneDesc)> {
    let mut out = Vec::new();
    for name in ["whitted", "dispersion", "mesh", "quadrics", "spectral"] {
        let path = format!("scenes/{name}.json");
        if let Ok(text) = std::fs::read_to_string(&path)
            && let Ok(d) = serde_json::from_str::<SceneDesc>(&text)
        {
            out.push((name.to_owned(), d));
        }
    }
    if let Ok(d) = serde_json::from_value::<SceneDesc>(sphereflake(4, opts.width, opts.height)) {
        out.push(("sphereflake-4".to_owned(), d));
    }
    out.retain(|(name, _)| opts.scenes.is_empty() || opts.scenes.contains(name));
    for (_, d) in &mut out {
        d.camera.width = opts.width;
        d.camera.height = opts.height;
        d.render.adaptive = None;
        d.render.samples = 1;
    }
    out
}

/// Pixel samples of the `wavelengths` family and of its reference.
const SPECTRAL_SAMPLES: u32 = 4;
/// Wavelengths per sample of the spectral reference.
pub const REFERENCE_WAVELENGTHS: u32 = 256;

/// The spectral scene is measured for its wavelengths alone: against a reference with the
/// very same pixel samples (same seed, same positions) and 256 wavelengths, so the error left
/// is the spectral sampling's. Every other family runs on the other scenes.
fn spectral(name: &str) -> bool {
    name == "spectral"
}

/// One rung of a ladder: (family, label, edit of the scene's render settings).
type Rung = (&'static str, String, Box<dyn Fn(&mut SceneDesc)>);

/// The settings ladders.
fn ladder() -> Vec<Rung> {
    let mut v: Vec<Rung> = Vec::new();
    for n in [1u32, 4, 16, 64] {
        v.push((
            "uniform",
            format!("samples {n}"),
            Box::new(move |d| d.render.samples = n),
        ));
    }
    // Maxima between 16 and 24 are 16 + 4 (the next four points lie one per quadrant) and
    // 16 + 4 + 2: where the sequence's prefix stays balanced (21, one point more, measured
    // worse than 20 on mesh and quadrics).
    for (t, m) in [
        (0.2, 16u32),
        (0.1, 16),
        (0.05, 16),
        (0.02, 16),
        (0.1, 20),
        (0.07, 20),
        (0.05, 20),
        (0.07, 22),
        (0.05, 22),
        (0.1, 24),
        (0.07, 24),
        (0.05, 24),
        (0.1, 32),
        (0.07, 32),
        (0.05, 32),
        (0.02, 32),
        (0.05, 64),
        (0.02, 64),
    ] {
        v.push((
            "adaptive",
            format!("threshold {t}, max {m}"),
            Box::new(move |d| {
                d.render.adaptive = Some(AdaptiveDesc {
                    threshold: t,
                    max_samples: m,
                })
            }),
        ));
    }
    for w in [0.0, 1e-3, 1e-2, 0.1] {
        v.push((
            "min_weight",
            format!("min_weight {w}, samples 4"),
            Box::new(move |d| {
                d.render.samples = 4;
                d.render.min_weight = w;
            }),
        ));
    }
    // Spectral sampling alone: the same pixel samples as the reference, fewer wavelengths.
    for n in [1u32, 2, 4, 8, 16, 32, 64] {
        v.push((
            "wavelengths",
            format!("wavelengths {n}, samples {SPECTRAL_SAMPLES}"),
            Box::new(move |d| {
                d.render.samples = SPECTRAL_SAMPLES;
                d.render.wavelengths = n;
            }),
        ));
    }
    for depth in 1..=10u32 {
        v.push((
            "max_depth",
            format!("max_depth {depth}, samples 4"),
            Box::new(move |d| {
                d.render.samples = 4;
                d.render.max_depth = depth;
            }),
        ));
    }
    v
}

/// Wall time of a render: the best of three when it is short (below two seconds the spread
/// between runs on a shared two-core machine is ±15%), a single run otherwise.
fn render_timed(desc: &SceneDesc) -> Option<(f64, crate::render::Rendered)> {
    let scene = Scene::from_desc(desc.clone(), &Limits::default()).ok()?;
    let mut best = f64::INFINITY;
    let mut image = None;
    for _ in 0..3 {
        let t = Instant::now();
        let img = render(&scene.world, Default::default()).ok()?;
        best = best.min(t.elapsed().as_secs_f64());
        image = Some(img);
        if best >= 2.0 {
            break;
        }
    }
    Some((best, image?))
}

pub fn run(opts: &ErrorOptions) -> Vec<ErrorRun> {
    let mut runs = Vec::new();
    let (w, h) = (opts.width as usize, opts.height as usize);
    for (name, base) in scenes(opts) {
        let mut reference = base.clone();
        if spectral(&name) {
            reference.render.samples = SPECTRAL_SAMPLES;
            reference.render.wavelengths = REFERENCE_WAVELENGTHS;
        } else {
            reference.render.samples = opts.reference_samples;
            reference.render.min_weight = 0.0;
            reference.render.max_depth = reference.render.max_depth.max(10);
            // Independent samples: the same seed would share its first samples with the ladder.
            reference.render.seed ^= 0x5EED_5EED;
        }
        let Some(ref_pixels) = reference_image(&reference, opts.cache.as_deref()) else {
            continue;
        };
        let first = runs.len();
        let mut descs = Vec::new();
        for (family, setting, edit) in ladder() {
            if !opts.families.is_empty() && !opts.families.iter().any(|f| f == family) {
                continue;
            }
            if spectral(&name) != (family == "wavelengths") {
                continue;
            }
            let mut d = base.clone();
            edit(&mut d);
            let Some((seconds, img)) = render_timed(&d) else {
                continue;
            };
            let error = compare(&img.pixels, &ref_pixels, w, h);
            descs.push(d);
            runs.push(ErrorRun {
                scene: name.clone(),
                family,
                setting,
                seconds,
                rays: img.stats.rays,
                pixels: img.stats.pixels,
                error,
            });
        }
        retime_verdict(&mut runs[first..], &descs);
    }
    runs
}

/// Times uniform 16 again, alternating with the fastest adaptive runs at least as accurate,
/// and keeps each one's best: the machine's speed drifts over a run of the ladder (by up to
/// a factor of two here), and the verdict's ratio must compare renders timed side by side.
fn retime_verdict(runs: &mut [ErrorRun], descs: &[SceneDesc]) {
    const CANDIDATES: usize = 3;
    const ROUNDS: usize = 3;
    let Some(u) = runs.iter().position(|r| r.setting == "samples 16") else {
        return;
    };
    let mut candidates: Vec<usize> = (0..runs.len())
        .filter(|&i| {
            runs[i].family == "adaptive" && runs[i].error.rmse_srgb <= runs[u].error.rmse_srgb
        })
        .collect();
    candidates.sort_by(|&a, &b| runs[a].seconds.total_cmp(&runs[b].seconds));
    candidates.truncate(CANDIDATES);
    if candidates.is_empty() {
        return;
    }
    let scenes: Vec<(usize, Scene)> = std::iter::once(u)
        .chain(candidates)
        .filter_map(|i| {
            Some((
                i,
                Scene::from_desc(descs[i].clone(), &Limits::default()).ok()?,
            ))
        })
        .collect();
    for _ in 0..ROUNDS {
        for (i, scene) in &scenes {
            let t = Instant::now();
            if render(&scene.world, Default::default()).is_ok() {
                runs[*i].seconds = runs[*i].seconds.min(t.elapsed().as_secs_f64());
            }
        }
    }
}

/// The reference render of `desc`, from the cache when it holds one for exactly this scene.
fn reference_image(desc: &SceneDesc, cache: Option<&std::path::Path>) -> Option<Vec<Rgb>> {
    let n = (desc.camera.width * desc.camera.height) as usize;
    let file = cache.map(|dir| {
        // FNV-1a of the scene's JSON: stable across runs and builds, unlike std's hasher.
        let text = serde_json::to_string(desc).unwrap_or_default();
        let key = text.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
            (h ^ b as u64).wrapping_mul(0x0100_0000_01b3)
        });
        dir.join(format!("reference-{key:016x}.f64"))
    });
    if let Some(bytes) = file.as_ref().and_then(|f| std::fs::read(f).ok())
        && bytes.len() == n * 24
    {
        let v: Vec<f64> = bytes
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().unwrap_or_default()))
            .collect();
        return Some(v.chunks_exact(3).map(|c| Rgb([c[0], c[1], c[2]])).collect());
    }
    // Rendered once: its time is not reported.
    let scene = Scene::from_desc(desc.clone(), &Limits::default()).ok()?;
    let img = render(&scene.world, Default::default()).ok()?;
    if let Some(f) = &file {
        let bytes: Vec<u8> = img
            .pixels
            .iter()
            .flat_map(|p| p.0)
            .flat_map(f64::to_le_bytes)
            .collect();
        // A cache that cannot be written only costs the next run time.
        let _ = f.parent().map(std::fs::create_dir_all);
        let _ = std::fs::write(f, bytes);
    }
    Some(img.pixels)
}

pub fn csv(runs: &[ErrorRun]) -> String {
    let mut s = String::from(
        "scene,family,setting,seconds,rays_primary,rays_shadow,rays_reflection,rays_refraction,rmse_linear,psnr_linear,rmse_srgb,psnr_srgb,ssim,pixels_smooth,pixels_checked,pixels_refined\n",
    );
    for r in runs {
        let _ = writeln!(
            s,
            "{},{},\"{}\",{:.6},{},{},{},{},{:.6e},{:.3},{:.6e},{:.3},{:.6},{},{},{}",
            r.scene,
            r.family,
            r.setting,
            r.seconds,
            r.rays.primary,
            r.rays.shadow,
            r.rays.reflection,
            r.rays.refraction,
            r.error.rmse_linear,
            r.error.psnr_linear,
            r.error.rmse_srgb,
            r.error.psnr_srgb,
            r.error.ssim,
            r.pixels.smooth,
            r.pixels.checked,
            r.pixels.refined
        );
    }
    s
}

/// Runs of one scene on the Pareto frontier of (time, sRGB RMSE): nothing is both faster
/// and more accurate.
pub fn pareto(runs: &[&ErrorRun]) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..runs.len()).collect();
    idx.sort_by(|&a, &b| runs[a].seconds.total_cmp(&runs[b].seconds));
    let mut best = f64::INFINITY;
    let mut out = Vec::new();
    for i in idx {
        if runs[i].error.rmse_srgb < best {
            best = runs[i].error.rmse_srgb;
            out.push(i);
        }
    }
    out
}

pub fn table(runs: &[ErrorRun]) -> String {
    let mut s = String::from(
        "| scene | setting | time (s) | rays | RMSE sRGB | PSNR sRGB (dB) | PSNR linear (dB) | SSIM | Pareto |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n",
    );
    let mut names: Vec<&str> = runs.iter().map(|r| r.scene.as_str()).collect();
    names.dedup();
    for name in names {
        let rs: Vec<&ErrorRun> = runs.iter().filter(|r| r.scene == name).collect();
        let front = pareto(&rs);
        for (i, r) in rs.iter().enumerate() {
            let _ = writeln!(
                s,
                "| {} | {} | {:.3} | {} | {:.4} | {:.2} | {:.2} | {:.4} | {} |",
                r.scene,
                r.setting,
                r.seconds,
                r.rays.total(),
                r.error.rmse_srgb,
                r.error.psnr_srgb,
                r.error.psnr_linear,
                r.error.ssim,
                if front.contains(&i) { "●" } else { "" }
            );
        }
    }
    s
}

/// Per scene: uniform 16 samples against the cheapest adaptive run at least as accurate.
pub fn adaptive_verdict(runs: &[ErrorRun]) -> String {
    let mut s = String::from(
        "| scene | uniform 16: time, RMSE | cheapest adaptive as accurate | pixels refined | time ratio |\n| --- | --- | --- | --- | --- |\n",
    );
    let mut names: Vec<&str> = runs.iter().map(|r| r.scene.as_str()).collect();
    names.dedup();
    for name in names {
        let Some(u) = runs
            .iter()
            .find(|r| r.scene == name && r.setting == "samples 16")
        else {
            continue;
        };
        let best = runs
            .iter()
            .filter(|r| {
                r.scene == name && r.family == "adaptive" && r.error.rmse_srgb <= u.error.rmse_srgb
            })
            .min_by(|a, b| a.seconds.total_cmp(&b.seconds));
        match best {
            Some(a) => {
                let p = a.pixels;
                let all = (p.smooth + p.checked + p.refined).max(1);
                let _ = writeln!(
                    s,
                    "| {name} | {:.3} s, {:.4} | {}: {:.3} s, {:.4} | {:.1}% | {:.2} |",
                    u.seconds,
                    u.error.rmse_srgb,
                    a.setting,
                    a.seconds,
                    a.error.rmse_srgb,
                    100.0 * p.refined as f64 / all as f64,
                    a.seconds / u.seconds
                );
            }
            None => {
                let _ = writeln!(
                    s,
                    "| {name} | {:.3} s, {:.4} | none as accurate | – | – |",
                    u.seconds, u.error.rmse_srgb
                );
            }
        }
    }
    s
}

/// Log-log plot of sRGB RMSE against time, one panel per scene, frontier drawn as a line.
///
/// A plot: its axes, series and labels.
pub fn plot(runs: &[ErrorRun], path: &std::path::Path) -> Result<(), String> {
    use plotters::prelude::*;
    let mut names: Vec<&str> = runs.iter().map(|r| r.scene.as_str()).collect();
    names.dedup();
    let root = SVGBackend::new(path, (1500, 900)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let panels = root.split_evenly((2, 3));
    let colour = |f: &str| match f {
        "uniform" => RGBColor(31, 119, 180),
        "adaptive" => RGBColor(214, 39, 40),
        "min_weight" => RGBColor(44, 160, 44),
        "wavelengths" => RGBColor(255, 127, 14),
        _ => RGBColor(148, 103, 189),
    };
    for (panel, name) in panels.iter().zip(names) {
        let rs: Vec<&ErrorRun> = runs.iter().filter(|r| r.scene == name).collect();
        let (tmin, tmax) = rs.iter().fold((f64::INFINITY, 0.0f64), |(a, b), r| {
            (a.min(r.seconds), b.max(r.seconds))
        });
        let (emin, emax) = rs.iter().fold((f64::INFINITY, 0.0f64), |(a, b), r| {
            (a.min(r.error.rmse_srgb.max(1e-5)), b.max(r.error.rmse_srgb))
        });
        let mut chart = ChartBuilder::on(panel)
            .caption(
                format!("{name}: sRGB RMSE against time"),
                ("sans-serif", 18),
            )
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(55)
            .build_cartesian_2d(
                (tmin * 0.8..tmax * 1.25).log_scale(),
                (emin * 0.8..emax * 1.25).log_scale(),
            )
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc("seconds")
            .y_desc("RMSE (sRGB)")
            .x_labels(6)
            .y_labels(6)
            .light_line_style(TRANSPARENT)
            .x_label_formatter(&|v| format!("{v:.3}"))
            .y_label_formatter(&|v| format!("{v:.4}"))
            .draw()
            .map_err(|e| e.to_string())?;
        for family in [
            "uniform",
            "adaptive",
            "min_weight",
            "max_depth",
            "wavelengths",
        ] {
            let c = colour(family);
            chart
                .draw_series(
                    rs.iter().filter(|r| r.family == family).map(|r| {
                        Circle::new((r.seconds, r.error.rmse_srgb.max(1e-5)), 4, c.filled())
                    }),
                )
                .map_err(|e| e.to_string())?
                .label(family)
                .legend(move |(x, y)| Circle::new((x, y), 4, c.filled()));
        }
        let mut front: Vec<(f64, f64)> = pareto(&rs)
            .iter()
            .map(|&i| (rs[i].seconds, rs[i].error.rmse_srgb.max(1e-5)))
            .collect();
        front.sort_by(|a, b| a.0.total_cmp(&b.0));
        chart
            .draw_series(LineSeries::new(front, &BLACK))
            .map_err(|e| e.to_string())?
            .label("Pareto frontier")
            .legend(|(x, y)| PathElement::new(vec![(x - 8, y), (x + 8, y)], BLACK));
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(|e| e.to_string())?;
    }
    root.present().map_err(|e| e.to_string())
}
