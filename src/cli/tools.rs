//! The tools' commands: the stress suite, the benchmarks, the SPD scenes and POV-Ray's
//! language (the `tools` feature).

use super::CliError;
use super::output::load_scene;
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
    #[arg(long, value_enum, default_value = "sphere")]
    pub mesh: crate::bench::rays::BenchMesh,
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
        bench_rays_command(self.mesh, self.repeat, self.every, self.export.as_deref())
    }
}

#[derive(clap::Args)]
pub struct BenchLoadArgs {
    #[arg(long)]
    pub quick: bool,
    #[arg(long, default_value_t = 3)]
    pub repeat: u32,
}

impl BenchLoadArgs {
    pub fn run(self) -> Result<(), CliError> {
        crate::bench::load::run(self.repeat, self.quick)
            .map(|s| print!("{s}"))
            .map_err(CliError::Other)
    }
}

#[derive(clap::Args)]
pub struct BenchErrorArgs {
    /// 64×48 images against a 16-sample reference: a smoke test of the pipeline.
    #[arg(long)]
    pub quick: bool,
    #[arg(long, default_value = "bench/out/error")]
    pub out_dir: PathBuf,
    #[arg(long, default_value_t = 640)]
    pub width: u32,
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
    #[arg(long, default_value_t = 640)]
    pub width: u32,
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
    pub scene: PathBuf,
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
    print!("{}", crate::stress::table(&rows));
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
    print!("{}", crate::bench::run(&opts));
    Ok(())
}

/// `raytree bench-rays`: ray throughput on a million-triangle mesh, or (`export`) the mesh and
/// ray sets written to a folder for another ray tracer.
pub fn bench_rays_command(
    mesh: crate::bench::rays::BenchMesh,
    repeat: u32,
    every: usize,
    export: Option<&Path>,
) -> Result<(), CliError> {
    match export {
        Some(dir) => crate::bench::rays::export(mesh, dir).map_err(|source| CliError::Io {
            path: dir.display().to_string(),
            source,
        }),
        None => {
            print!("{}", crate::bench::rays::run(mesh, repeat, every));
            Ok(())
        }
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
        write(p, crate::bench::to_pov(&scene).map_err(CliError::Other)?)?;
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
    let pov = crate::bench::to_pov(&v).map_err(CliError::Other)?;
    std::fs::write(out, pov).map_err(|source| CliError::Io {
        path: out.display().to_string(),
        source,
    })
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
    println!(
        "Reference: uniform {} samples per pixel (stratified), min_weight 0, max_depth >= 10; images {}x{}.\n\
         The spectral scene: the same 4 samples per pixel as each run, {} wavelengths.\n",
        opts.reference_samples,
        opts.width,
        opts.height,
        error::REFERENCE_WAVELENGTHS
    );
    println!("{}", error::adaptive_verdict(&runs));
    println!("{}", error::table(&runs));
    eprintln!(
        "{} runs in {:.1} s -> {} and {}",
        runs.len(),
        start.elapsed().as_secs_f64(),
        csv.display(),
        svg.display()
    );
    Ok(())
}
