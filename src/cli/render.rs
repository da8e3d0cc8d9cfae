//! `raytree render`: a scene to a PNG, here or on Redis workers.

use super::CliError;
use super::output::{load_scene_with, print_warnings, write_output};
use crate::film::{BitDepth, encode_png};
use crate::formats::load::Overrides;
use crate::render::{RenderControl, render};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

#[derive(clap::Args)]
pub struct RenderArgs {
    /// The scene file: scene v1 JSON, or NFF for a .nff file (its mesh files read beside it).
    pub scene: PathBuf,
    /// The PNG to write; `-` writes it to standard output.
    #[arg(short, long, default_value = "out.png")]
    pub output: PathBuf,
    /// Replace the scene's camera.width.
    #[arg(long)]
    pub width: Option<u32>,
    /// Replace the scene's camera.height.
    #[arg(long)]
    pub height: Option<u32>,
    /// Replace the scene's render.samples.
    #[arg(long)]
    pub samples: Option<u32>,
    /// Render threads (0 = one per core).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Write a 16-bit PNG.
    #[arg(long)]
    pub sixteen_bit: bool,
    /// Render on the workers of this Redis (`raytree worker`) instead of here: the
    /// scene is queued as tiles and the PNG assembled from them (the same bytes).
    #[arg(long, env = "RAYTREE_REDIS_URL")]
    pub redis: Option<String>,
    /// With --redis: the tiles' side in pixels.
    #[arg(long, default_value_t = 64)]
    pub tile: u32,
    /// With --redis: give up (and cancel the job) after this many seconds.
    #[arg(long, default_value_t = 600)]
    pub timeout_secs: u64,
}

impl RenderArgs {
    pub fn run(self) -> Result<(), CliError> {
        let overrides = Overrides {
            width: self.width,
            height: self.height,
            samples: self.samples,
        };
        if let Some(url) = &self.redis {
            return render_distributed_command(
                &self.scene,
                &self.output,
                url,
                self.tile,
                std::time::Duration::from_secs(self.timeout_secs),
                &overrides,
            );
        }
        super::threads(self.threads);
        let depth = if self.sixteen_bit {
            BitDepth::Sixteen
        } else {
            BitDepth::Eight
        };
        render_command(&self.scene, &self.output, depth, &overrides)
    }
}

/// A progress bar with the time left, on a terminal, for renders longer than half a second
/// (none without the `tools` feature).
#[cfg(not(feature = "tools"))]
fn progress_bar() -> Option<Bar> {
    None
}

#[cfg(not(feature = "tools"))]
struct Bar;

#[cfg(not(feature = "tools"))]
impl Bar {
    fn set_position(&self, _: u64) {}
    fn finish_and_clear(&self) {}
}

#[cfg(not(feature = "tools"))]
fn show(_: &Bar) {}

/// The bar drawn from now on.
#[cfg(feature = "tools")]
fn show(bar: &indicatif::ProgressBar) {
    bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
}

#[cfg(feature = "tools")]
/// A progress bar with the time left, on a terminal, for renders longer than half a second.
fn progress_bar() -> Option<indicatif::ProgressBar> {
    if !std::io::IsTerminal::is_terminal(&std::io::stderr()) {
        return None;
    }
    // Hidden until the render has run half a second.
    let bar = indicatif::ProgressBar::with_draw_target(
        Some(1000),
        indicatif::ProgressDrawTarget::hidden(),
    );
    let style = indicatif::ProgressStyle::with_template(
        "rendering {bar:40.cyan/blue} {percent:>3}% {elapsed_precise} elapsed, ETA {eta}",
    )
    .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar());
    bar.set_style(style);
    Some(bar)
}

/// `raytree render SCENE -o OUT.png` (`-o -` for standard output): a progress bar on
/// stderr (when it is a terminal), then one summary line with size, time and rays cast.
pub fn render_command(
    scene: &Path,
    out: &Path,
    depth: BitDepth,
    overrides: &Overrides,
) -> Result<(), CliError> {
    let file = scene;
    let scene = load_scene_with(file, overrides)?;
    print_warnings(file, &scene.warnings);
    let w = &scene.world;
    let start = Instant::now();
    let bar = progress_bar();
    let shown = AtomicU64::new(0);
    let progress = |f: f64| {
        if let Some(bar) = &bar {
            // Shown once the render has taken half a second: short ones print nothing.
            if start.elapsed().as_secs_f64() > 0.5 && shown.swap(1, Ordering::Relaxed) == 0 {
                show(bar);
            }
            bar.set_position((f * 1000.0) as u64);
        }
    };
    let img = render(
        w,
        RenderControl {
            progress: Some(&progress),
            ..Default::default()
        },
    )
    .map_err(|e| CliError::Other(e.to_string()))?;
    let secs = start.elapsed().as_secs_f64();
    if let Some(bar) = &bar {
        bar.finish_and_clear();
    }
    let png = encode_png(&img.pixels, img.width, img.height, depth)
        .map_err(|e| CliError::Other(e.to_string()))?;
    write_output(out, &png)?;
    let r = img.stats.rays;
    let t = img.stats.terminated;
    let to = if out == Path::new("-") {
        "standard output".to_owned()
    } else {
        out.display().to_string()
    };
    eprintln!(
        "rendered {}x{} in {:.3} s: {} rays ({} primary, {} shadow, {} reflection, {} refraction; {:.2} M rays/s, traversal in {}); \
         branches ended by miss {}, max_depth {}, min_weight {}, total internal reflection {} -> {to}",
        img.width,
        img.height,
        secs,
        r.total(),
        r.primary,
        r.shadow,
        r.reflection,
        r.refraction,
        r.total() as f64 / secs / 1e6,
        crate::accel::isa_name(),
        t.miss,
        t.max_depth,
        t.min_weight,
        t.total_internal_reflection,
    );
    let p = img.stats.pixels;
    if p.smooth + p.checked + p.refined > 0 {
        eprintln!(
            "adaptive sampling: {} pixels smooth, {} checked, {} refined",
            p.smooth, p.checked, p.refined
        );
    }
    Ok(())
}

/// `raytree render --redis URL`: the scene queued as tiles on Redis, rendered by whichever
/// workers run (`raytree worker`), assembled here into the PNG the local render would write.
/// It is submitted as the API nodes submit (`jobs::submit`), with no bound on the queue.
///
/// Load, submit and wait in order, in one async block around the backend.
pub fn render_distributed_command(
    scene: &Path,
    out: &Path,
    redis_url: &str,
    tile: u32,
    timeout: std::time::Duration,
    overrides: &Overrides,
) -> Result<(), CliError> {
    use crate::formats::assets::Assets;
    use crate::formats::load::{Source, load};
    use crate::jobs::redis::{Queueing, RedisConfig, RedisJobs};
    use crate::jobs::submit::{Submission, submit};
    use crate::jobs::{JobBackend, JobState, wait_terminal};
    let limits = crate::Limits::default();
    let loaded = load(
        Source::File(scene),
        &Assets::beside(scene),
        &limits,
        overrides,
    )
    .map_err(|e| CliError::load(scene, e))?;
    print_warnings(scene, &loaded.warnings);
    let config = RedisConfig {
        url: redis_url.to_owned(),
        // Kept a day: long enough to fetch the result again by its id.
        queueing: Queueing::unbounded(tile, std::time::Duration::from_secs(24 * 3600)),
        limits: limits.clone(),
    };
    let jobs = RedisJobs::new(config).map_err(|e| CliError::Usage(e.to_string()))?;
    let job =
        Submission::new(loaded, None, None, true).map_err(|e| CliError::Other(e.to_string()))?;
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .map_err(|e| CliError::Other(e.to_string()))?;
    let start = Instant::now();
    let file = scene.display().to_string();
    runtime.block_on(async {
        let compile = async |loaded: crate::formats::load::Loaded| {
            loaded.compile(&limits).map_err(|source| CliError::Scene {
                file: file.clone(),
                source,
            })
        };
        let submitted = submit(&jobs, job, false, compile).await?;
        let id = submitted.snapshot().id;
        let job = wait_terminal(&jobs, id, timeout).await?;
        match job.status {
            JobState::Done => {}
            JobState::Failed | JobState::Cancelled => {
                return Err(CliError::Other(format!(
                    "job {id} {}: {}",
                    job.status.as_str(),
                    job.error.unwrap_or_default()
                )));
            }
            _ => {
                let _ = jobs.delete(id).await;
                return Err(CliError::Other(format!(
                    "job {id}: {:.0}% rendered after {} s (are workers running?); cancelled",
                    job.progress * 100.0,
                    timeout.as_secs()
                )));
            }
        }
        let png = jobs.image(id).await?;
        write_output(out, &png)?;
        eprintln!(
            "rendered by workers in {:.3} s (job {id}) -> {}",
            start.elapsed().as_secs_f64(),
            out.display()
        );
        Ok(())
    })
}
