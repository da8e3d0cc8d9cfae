use clap::{Parser, Subcommand};

/// mimalloc gives memory back to the system after a burst of large scenes (measured in
/// BENCHMARKS.md, "Memory"); glibc's malloc kept most of it.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;
use raytree::film::BitDepth;
use raytree::server::ServerConfig;
use std::path::PathBuf;

#[derive(Parser)]
#[command(
    name = "raytree",
    version,
    about = "A recursive ray tracer as a render service, with per-pixel ray trees"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Serve the HTTP API (the default).
    Serve(Box<ServerConfig>),
    /// Render a scene (scene v1 JSON, or NFF for a .nff file) to a PNG.
    Render {
        scene: PathBuf,
        /// The PNG to write; `-` writes it to standard output.
        #[arg(short, long, default_value = "out.png")]
        output: PathBuf,
        /// Replace the scene's camera.width.
        #[arg(long)]
        width: Option<u32>,
        /// Replace the scene's camera.height.
        #[arg(long)]
        height: Option<u32>,
        /// Replace the scene's render.samples.
        #[arg(long)]
        samples: Option<u32>,
        /// Render threads (0 = one per core).
        #[arg(long, default_value_t = 0)]
        threads: usize,
        /// Write a 16-bit PNG.
        #[arg(long)]
        sixteen_bit: bool,
        /// Render on the workers of this Redis (`raytree worker`) instead of here: the
        /// scene is queued as tiles and the PNG assembled from them (the same bytes).
        #[arg(long, env = "RAYTREE_REDIS_URL")]
        redis: Option<String>,
        /// With --redis: the tiles' side in pixels.
        #[arg(long, default_value_t = 64)]
        tile: u32,
        /// With --redis: give up (and cancel the job) after this many seconds.
        #[arg(long, default_value_t = 600)]
        timeout_secs: u64,
    },
    /// Render tiles queued on Redis (by `render --redis`) until stopped.
    Worker {
        /// The Redis to take tiles from, e.g. redis://127.0.0.1:6379/.
        #[arg(long, env = "RAYTREE_REDIS_URL")]
        redis: String,
        /// Render threads (0 = one per core).
        #[arg(long, default_value_t = 0)]
        threads: usize,
        /// This worker's name in the consumer group (default: host and process id).
        #[arg(long)]
        consumer: Option<String>,
        /// Claim a tile another worker has held this long without finishing (it died).
        #[arg(long, default_value_t = 5000)]
        claim_idle_ms: u64,
        /// How long tiles' pixels stay in Redis, in seconds.
        #[arg(long, default_value_t = 3600)]
        tile_ttl_secs: u64,
        /// Serve Prometheus metrics (tiles done, duplicates, skipped, reclaimed, tile time)
        /// at http://ADDR/metrics.
        #[arg(long)]
        metrics_addr: Option<String>,
    },
    /// Write an NFF scene (the SPD's format) as scene v1 JSON.
    Convert {
        input: PathBuf,
        /// The JSON file to write; `-` for standard output.
        #[arg(short, long)]
        output: PathBuf,
    },
    /// Check scene files as the server would: each one's size and ray bound, or its error at
    /// its JSON path. Exit code 2 when any is invalid.
    Validate {
        #[arg(required = true)]
        scenes: Vec<PathBuf>,
    },
    /// Print the OpenAPI document (JSON) a server with the default settings serves at
    /// /openapi.json (code generators read it; clients/python is made from it).
    Openapi,
    /// Print a shell completion script, e.g. `raytree completions bash > /etc/bash_completion.d/raytree`.
    Completions { shell: clap_complete::Shell },
    /// Run the numerical stress suite and print its table (every count should be 0).
    Stress {
        /// Rays shot at the closed icosphere's vertices and edges.
        #[arg(long, default_value_t = 1_000_000)]
        mesh_rays: u64,
    },
    /// Run the benchmarks and print their tables (the figures of BENCHMARKS.md).
    Bench {
        /// Small sizes and one repetition: a smoke run.
        #[arg(long)]
        quick: bool,
        #[arg(long, default_value_t = 3)]
        repeat: u32,
    },
    /// Ray throughput on a million-triangle mesh (closest hit on camera and random rays, any
    /// hit on random ones); with --export, write the mesh and rays for another ray tracer.
    BenchRays {
        #[arg(long, value_enum, default_value = "sphere")]
        mesh: raytree::bench::rays::BenchMesh,
        #[arg(long, default_value_t = 3)]
        repeat: u32,
        /// Trace every n-th ray of each set only (of the camera rays, every n-th packet of 64),
        /// for instruction counts under callgrind.
        #[arg(long, default_value_t = 1)]
        every: usize,
        /// Write positions.f64, triangles.u32 and rays-*.f64 to this folder instead.
        #[arg(long)]
        export: Option<PathBuf>,
    },
    /// Loading figures: a million-triangle binary PLY, the SPD balls level 5 as NFF and a
    /// million instances, by phase, best of --repeat.
    BenchLoad {
        #[arg(long)]
        quick: bool,
        #[arg(long, default_value_t = 3)]
        repeat: u32,
    },
    /// Run time against error: setting ladders against a high-sample reference; writes
    /// OUT_DIR/error.csv and OUT_DIR/error.svg and prints the tables.
    BenchError {
        /// 64×48 images against a 16-sample reference: a smoke test of the pipeline.
        #[arg(long)]
        quick: bool,
        #[arg(long, default_value = "bench/out/error")]
        out_dir: PathBuf,
        #[arg(long, default_value_t = 640)]
        width: u32,
        #[arg(long, default_value_t = 480)]
        height: u32,
        /// Uniform samples per pixel of the reference images.
        #[arg(long, default_value_t = 256)]
        reference_samples: u32,
        /// Only these scenes (comma-separated: whitted, dispersion, mesh, quadrics, spectral,
        /// sphereflake-4).
        #[arg(long, value_delimiter = ',')]
        scenes: Vec<String>,
        /// Only these setting families (comma-separated: uniform, adaptive, min_weight, max_depth,
        /// wavelengths).
        #[arg(long, value_delimiter = ',')]
        families: Vec<String>,
        /// Keeps reference images between runs; they are most of the run time.
        #[arg(long, default_value = "bench/out/reference")]
        cache: PathBuf,
    },
    /// Make an API key for `serve --api-keys FILE`: prints the key (give it to its user; it is
    /// not kept) and the line to add to the file (its name and SHA-256).
    ApiKey {
        /// The key's name: its jobs are its own.
        name: String,
    },
    /// Write a scene of the Standard Procedural Databases (balls, tetra, mount, rings, gears,
    /// tree) at a size: JSON, and optionally NFF and POV-Ray.
    Generate {
        /// Which SPD scene.
        #[arg(long, default_value = "balls", value_parser = ["balls", "tetra", "mount", "rings", "gears", "tree"])]
        scene: String,
        /// The size parameter (balls: the sphereflake's level); each scene's default if absent.
        #[arg(long, visible_alias = "size")]
        level: Option<u32>,
        #[arg(long, default_value_t = 640)]
        width: u32,
        #[arg(long, default_value_t = 480)]
        height: u32,
        /// Scene v1 JSON output.
        #[arg(short, long)]
        output: PathBuf,
        /// Also write the same scene for POV-Ray 3.7.
        #[arg(long)]
        pov: Option<PathBuf>,
        /// Also write it as NFF (the SPD's format; the floor plane as a square polygon).
        #[arg(long)]
        nff: Option<PathBuf>,
    },
    /// Write a scene (spheres, planes, boxes, point lights) in POV-Ray 3.7's language.
    Pov {
        scene: PathBuf,
        #[arg(short, long)]
        output: PathBuf,
    },
    /// Print the ray tree of one pixel as JSON.
    Trace {
        scene: PathBuf,
        /// The pixel as X,Y (x to the right, y down from the top row).
        #[arg(long)]
        pixel: String,
        /// Refuse a tree of more nodes than this (all samples together): deep dispersive
        /// trees grow exponentially, and their JSON with them.
        #[arg(long, default_value_t = 1_000_000)]
        max_nodes: usize,
    },
}

fn main() {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            std::process::exit(code);
        }
    };
    let result = match cli.command {
        None => serve(ServerConfig::default()),
        Some(Command::Serve(config)) => serve(*config),
        Some(Command::Render {
            scene,
            output,
            redis: Some(url),
            tile,
            timeout_secs,
            width,
            height,
            samples,
            ..
        }) => raytree::cli::render_distributed_command(
            &scene,
            &output,
            &url,
            tile,
            std::time::Duration::from_secs(timeout_secs),
            &raytree::cli::Overrides {
                width,
                height,
                samples,
            },
        ),
        Some(Command::Worker {
            redis,
            threads,
            consumer,
            claim_idle_ms,
            tile_ttl_secs,
            metrics_addr,
        }) => {
            if threads > 0 {
                let _ = rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build_global();
            }
            let host = std::fs::read_to_string("/proc/sys/kernel/hostname").unwrap_or_default();
            raytree::cli::worker_command(
                raytree::jobs::redis::worker::WorkerConfig {
                    redis_url: redis,
                    consumer: consumer
                        .unwrap_or_else(|| format!("{}-{}", host.trim(), std::process::id())),
                    claim_idle: std::time::Duration::from_millis(claim_idle_ms),
                    tile_ttl: std::time::Duration::from_secs(tile_ttl_secs),
                    scene_cache: 8,
                },
                metrics_addr.as_deref(),
            )
        }
        Some(Command::Render {
            scene,
            output,
            sixteen_bit,
            width,
            height,
            samples,
            threads,
            ..
        }) => {
            if threads > 0 {
                let _ = rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build_global();
            }
            raytree::cli::render_command(
                &scene,
                &output,
                if sixteen_bit {
                    BitDepth::Sixteen
                } else {
                    BitDepth::Eight
                },
                &raytree::cli::Overrides {
                    width,
                    height,
                    samples,
                },
            )
        }
        Some(Command::Validate { scenes }) => raytree::cli::validate_command(&scenes),
        Some(Command::Convert { input, output }) => raytree::cli::convert_command(&input, &output),
        Some(Command::Openapi) => {
            println!(
                "{}",
                raytree::server::openapi_document(&ServerConfig::default())
            );
            Ok(())
        }
        Some(Command::Completions { shell }) => {
            use clap::CommandFactory;
            clap_complete::generate(
                shell,
                &mut Cli::command(),
                "raytree",
                &mut std::io::stdout(),
            );
            Ok(())
        }
        Some(Command::Trace {
            scene,
            pixel,
            max_nodes,
        }) => raytree::cli::trace_command(&scene, &pixel, max_nodes),
        Some(Command::Stress { mesh_rays }) => raytree::cli::stress_command(mesh_rays),
        Some(Command::Pov { scene, output }) => raytree::cli::pov_command(&scene, &output),
        Some(Command::BenchError {
            quick,
            out_dir,
            width,
            height,
            reference_samples,
            scenes,
            families,
            cache,
        }) => raytree::cli::bench_error_command(
            raytree::bench::error::ErrorOptions {
                width,
                height,
                reference_samples,
                scenes,
                families,
                cache: Some(cache),
            },
            quick,
            &out_dir,
        ),
        Some(Command::Bench { quick, repeat }) => raytree::cli::bench_command(quick, repeat),
        Some(Command::BenchRays {
            mesh,
            repeat,
            every,
            export,
        }) => raytree::cli::bench_rays_command(mesh, repeat, every, export.as_deref()),
        Some(Command::BenchLoad { quick, repeat }) => raytree::bench::load::run(repeat, quick)
            .map(|s| print!("{s}"))
            .map_err(raytree::cli::CliError::Other),
        Some(Command::ApiKey { name }) => raytree::cli::api_key_command(&name),
        Some(Command::Generate {
            scene,
            level,
            width,
            height,
            output,
            pov,
            nff,
        }) => raytree::cli::generate_command(
            &scene,
            level,
            width,
            height,
            &output,
            pov.as_deref(),
            nff.as_deref(),
        ),
    };
    if let Err(e) = result {
        eprintln!("error: {e}");
        std::process::exit(e.exit_code());
    }
}

fn serve(config: ServerConfig) -> Result<(), raytree::cli::CliError> {
    tracing_subscriber::fmt()
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_env("RAYTREE_LOG")
                .unwrap_or_else(|_| "info,tower_http=info".into()),
        )
        .with_writer(std::io::stderr)
        // Colour codes only on a terminal, not in a log file.
        .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stderr()))
        .init();
    let rt = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .map_err(|e| raytree::cli::CliError::Other(e.to_string()))?;
    rt.block_on(raytree::server::serve(config))
        .map_err(|e| raytree::cli::CliError::Other(format!("server: {e}")))
}
