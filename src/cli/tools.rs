//! The tools' commands: the stress suite, the benchmarks, the SPD scenes and POV-Ray's
//! language (the `tools` feature).

use super::CliError;
use super::output::{load_scene, print};
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(clap::Args)]
pub struct StressArgs {
    /// Rays shot at the closed icosphere's vertices and edges.
    #[arg(long, default_value_t = 1_000_000)]
    pub mesh_rays: u64,
}

impl StressArgs {
    pub fn run(self) -> Result<(), CliError> {
        stress_command(self.mesh_rays)
    }
}

#[derive(clap::Args)]
pub struct BenchArgs {
    /// Small sizes and one repetition: a smoke run.
    #[arg(long)]
    pub quick: bool,
    /// Runs of each measurement; the tables give the best.
    #[arg(long, default_value_t = 3)]
    pub repeat: u32,
}

impl BenchArgs {
    pub fn run(self) -> Result<(), CliError> {
        bench_command(self.quick, self.repeat)
    }
}

#[derive(clap::Args)]
pub struct BenchRaysArgs {
    /// Which million-triangle mesh the rays are cast at.
    #[arg(long, value_enum, default_value = "sphere")]
    pub mesh: crate::bench::rays::BenchMesh,
    /// About how many triangles the mesh has (two a cell of a square grid).
    #[arg(long, default_value_t = crate::bench::rays::DEFAULT_TRIANGLES as u64,
          value_parser = clap::value_parser!(u64).range(2..=100_000_000))]
    pub triangles: u64,
    /// Runs of each ray set; the table gives the best.
    #[arg(long, default_value_t = 3)]
    pub repeat: u32,
    /// Trace every n-th ray of each set only (of the camera rays, every n-th packet of 64),
    /// for instruction counts under callgrind.
    #[arg(long, default_value_t = 1)]
    pub every: usize,
    /// Write positions.f64, triangles.u32 and rays-*.f64 to this folder instead.
    #[arg(long)]
    pub export: Option<PathBuf>,
}

impl BenchRaysArgs {
    pub fn run(self) -> Result<(), CliError> {
        bench_rays_command(
            self.mesh,
            self.triangles as usize,
            self.repeat,
            self.every,
            self.export.as_deref(),
        )
    }
}

#[derive(clap::Args)]
pub struct BenchLoadArgs {
    /// Small inputs (a 20,000-triangle PLY, balls level 3, 10,000 instances): a smoke run.
    #[arg(long)]
    pub quick: bool,
    /// Loads of each input; the table gives the best.
    #[arg(long, default_value_t = 3)]
    pub repeat: u32,
}

impl BenchLoadArgs {
    pub fn run(self) -> Result<(), CliError> {
        crate::bench::load::run(self.repeat, self.quick)
            .map_err(CliError::Other)
            .and_then(print)
    }
}

#[derive(clap::Args)]
pub struct BenchErrorArgs {
    /// 64×48 images against a 16-sample reference: a smoke test of the pipeline.
    #[arg(long)]
    pub quick: bool,
    /// Where error.csv, error.svg and the rendered images go.
    #[arg(long, default_value = "bench/out/error")]
    pub out_dir: PathBuf,
    /// Width in pixels of every image, the references included.
    #[arg(long, default_value_t = 640)]
    pub width: u32,
    /// Height in pixels of every image, the references included.
    #[arg(long, default_value_t = 480)]
    pub height: u32,
    /// Uniform samples per pixel of the reference images.
    #[arg(long, default_value_t = 256)]
    pub reference_samples: u32,
    /// Only these scenes (comma-separated: whitted, dispersion, mesh, quadrics, spectral,
    /// sphereflake-4).
    #[arg(long, value_delimiter = ',')]
    pub scenes: Vec<String>,
    /// Only these setting families (comma-separated: uniform, adaptive, min_weight, max_depth,
    /// wavelengths).
    #[arg(long, value_delimiter = ',')]
    pub families: Vec<String>,
    /// Keeps reference images between runs; they are most of the run time.
    #[arg(long, default_value = "bench/out/reference")]
    pub cache: PathBuf,
}

impl BenchErrorArgs {
    pub fn run(self) -> Result<(), CliError> {
        bench_error_command(
            crate::bench::error::ErrorOptions {
                width: self.width,
                height: self.height,
                reference_samples: self.reference_samples,
                scenes: self.scenes,
                families: self.families,
                cache: Some(self.cache),
            },
            self.quick,
            &self.out_dir,
        )
    }
}

#[derive(clap::Args)]
pub struct GenerateArgs {
    /// Which SPD scene.
    #[arg(long, default_value = "balls", value_parser = ["balls", "tetra", "mount", "rings", "gears", "tree"])]
    pub scene: String,
    /// The size parameter (balls: the sphereflake's level); each scene's default if absent.
    #[arg(long, visible_alias = "size")]
    pub level: Option<u32>,
    /// The camera's width in pixels.
    #[arg(long, default_value_t = 640)]
    pub width: u32,
    /// The camera's height in pixels.
    #[arg(long, default_value_t = 480)]
    pub height: u32,
    /// Scene v1 JSON output.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Also write the same scene for POV-Ray 3.7.
    #[arg(long)]
    pub pov: Option<PathBuf>,
    /// Also write it as NFF (the SPD's format; the floor plane as a square polygon).
    #[arg(long)]
    pub nff: Option<PathBuf>,
}

impl GenerateArgs {
    pub fn run(self) -> Result<(), CliError> {
        generate_command(
            &self.scene,
            self.level,
            self.width,
            self.height,
            &self.output,
            self.pov.as_deref(),
            self.nff.as_deref(),
        )
    }
}

#[derive(clap::Args)]
pub struct PovArgs {
    /// The scene v1 JSON file to write in POV-Ray's language.
    pub scene: PathBuf,
    /// The .pov file to write (render it with `povray +I<file>`).
    #[arg(short, long)]
    pub output: PathBuf,
}

impl PovArgs {
    pub fn run(self) -> Result<(), CliError> {
        pov_command(&self.scene, &self.output)
    }
}

/// `raytree stress`: the numerical stress table; fails when any count is non-zero.
pub fn stress_command(mesh_rays: u64) -> Result<(), CliError> {
    let start = Instant::now();
    let rows = crate::stress::run_all(mesh_rays);
    print(crate::stress::table(&rows))?;
    let failures: u64 = rows.iter().map(|r| r.failures()).sum();
    eprintln!(
        "stress suite: {} cases in {:.1} s, {failures} failures",
        rows.len(),
        start.elapsed().as_secs_f64()
    );
    if failures > 0 {
        return Err(CliError::Other(format!("{failures} stress failures")));
    }
    Ok(())
}

/// `raytree bench`: the benchmark tables on stdout.
pub fn bench_command(quick: bool, repeat: u32) -> Result<(), CliError> {
    let opts = crate::bench::BenchOptions {
        quick,
        repeat: if quick { 1 } else { repeat },
    };
    print(crate::bench::run(&opts))
}

/// `raytree bench-rays`: ray throughput on a million-triangle mesh, or (`export`) the mesh and
/// ray sets written to a folder for another ray tracer.
pub fn bench_rays_command(
    mesh: crate::bench::rays::BenchMesh,
    triangles: usize,
    repeat: u32,
    every: usize,
    export: Option<&Path>,
) -> Result<(), CliError> {
    match export {
        Some(dir) => crate::bench::rays::export(mesh, triangles, dir).map_err(|source| CliError::Io {
            path: dir.display().to_string(),
            source,
        }),
        None => print(crate::bench::rays::run(mesh, triangles, repeat, every)),
    }
}

/// `raytree generate`: an SPD scene as JSON, and optionally as NFF and for POV-Ray.
pub fn generate_command(
    name: &str,
    level: Option<u32>,
    width: u32,
    height: u32,
    out: &Path,
    pov: Option<&Path>,
    nff: Option<&Path>,
) -> Result<(), CliError> {
    let Some(&(_, default)) = crate::bench::SPD_SCENES.iter().find(|s| s.0 == name) else {
        return Err(CliError::Usage(format!(
            "--scene: no SPD scene named {name:?}"
        )));
    };
    let size = level.unwrap_or(default);
    let max = crate::bench::spd::max_size(name);
    if size > max {
        return Err(CliError::Usage(format!(
            "--level must be <= {max} for {name} (got {size})"
        )));
    }
    let Some(scene) = crate::bench::spd(name, size, width, height) else {
        return Err(CliError::Usage(format!(
            "--scene: no SPD scene named {name:?}"
        )));
    };
    let write = |p: &Path, text: String| {
        std::fs::write(p, text).map_err(|source| CliError::Io {
            path: p.display().to_string(),
            source,
        })
    };
    write(
        out,
        serde_json::to_string(&scene).map_err(|e| CliError::Other(e.to_string()))? + "\n",
    )?;
    if let Some(p) = pov {
        write(
            p,
            crate::bench::to_pov(&scene, "raytree generate --pov").map_err(CliError::Other)?,
        )?;
    }
    if let Some(p) = nff {
        // The SPD's scenes stand on a square floor of side 24 (their objects within ~10).
        write(
            p,
            crate::formats::nff::write(&scene, 12.0).map_err(CliError::Other)?,
        )?;
    }
    Ok(())
}

/// `raytree pov SCENE -o OUT.pov`: the scene for POV-Ray (after validating it).
pub fn pov_command(scene: &Path, out: &Path) -> Result<(), CliError> {
    load_scene(scene)?;
    let text = std::fs::read_to_string(scene).map_err(|source| CliError::Io {
        path: scene.display().to_string(),
        source,
    })?;
    let v: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| CliError::Other(e.to_string()))?;
    let pov = crate::bench::to_pov(&v, "raytree pov").map_err(CliError::Other)?;
    std::fs::write(out, pov).map_err(|source| CliError::Io {
        path: out.display().to_string(),
        source,
    })
}

/// What `bench-error` is about to take, said before it starts. Scaled from the measured
/// default run on a 2-core machine (BENCHMARKS.md): 13 minutes at 640×480 for every scene and
/// family, and 15 more for the 256-sample references when they are not cached yet; both
/// grow with the pixel count, the references with their samples too.
fn bench_error_eta(opts: &crate::bench::error::ErrorOptions) -> String {
    let pixels = f64::from(opts.width) * f64::from(opts.height) / (640.0 * 480.0);
    let cached = opts
        .cache
        .as_deref()
        .and_then(|d| std::fs::read_dir(d).ok())
        .is_some_and(|mut d| d.next().is_some());
    let runs = 13.0 * pixels;
    let references = if cached {
        0.0
    } else {
        15.0 * pixels * f64::from(opts.reference_samples) / 256.0
    };
    let part = if opts.scenes.is_empty() && opts.families.is_empty() {
        ""
    } else {
        " (less: only some scenes or families are run)"
    };
    let minutes = runs + references;
    let refs = if cached {
        "references cached".to_string()
    } else {
        format!("{references:.0} of it computing the references, kept for the next run")
    };
    if minutes < 1.0 {
        format!(
            "bench-error: {}x{}, about {:.0} s on a 2-core machine{part} ({refs})",
            opts.width,
            opts.height,
            minutes * 60.0
        )
    } else {
        format!(
            "bench-error: {}x{}, about {minutes:.0} minutes on a 2-core machine{part} ({refs}; \
             --quick takes seconds)",
            opts.width, opts.height
        )
    }
}

/// `raytree bench-error`: the error-against-time tables, CSV and plot.
pub fn bench_error_command(
    mut opts: crate::bench::error::ErrorOptions,
    quick: bool,
    out_dir: &Path,
) -> Result<(), CliError> {
    use crate::bench::error;
    if quick {
        (opts.width, opts.height, opts.reference_samples) = (64, 48, 16);
    }
    eprintln!("{}", bench_error_eta(&opts));
    let start = Instant::now();
    let runs = error::run(&opts);
    let io = |p: std::path::PathBuf| {
        move |source| CliError::Io {
            path: p.display().to_string(),
            source,
        }
    };
    std::fs::create_dir_all(out_dir).map_err(io(out_dir.to_path_buf()))?;
    let csv = out_dir.join("error.csv");
    std::fs::write(&csv, error::csv(&runs)).map_err(io(csv.clone()))?;
    let svg = out_dir.join("error.svg");
    error::plot(&runs, &svg).map_err(CliError::Other)?;
    print(format_args!(
        "Reference: uniform {} samples per pixel (stratified), min_weight 0, max_depth >= 10; images {}x{}.\n\
         The spectral scene: the same 4 samples per pixel as each run, {} wavelengths.\n\n",
        opts.reference_samples,
        opts.width,
        opts.height,
        error::REFERENCE_WAVELENGTHS
    ))?;
    print(format_args!("{}\n", error::adaptive_verdict(&runs)))?;
    print(format_args!("{}\n", error::table(&runs)))?;
    eprintln!(
        "{} runs in {:.1} s -> {} and {}",
        runs.len(),
        start.elapsed().as_secs_f64(),
        csv.display(),
        svg.display()
    );
    Ok(())
}
