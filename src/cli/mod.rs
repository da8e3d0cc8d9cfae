//! The command line: `Cli` and its commands, each an `Args` struct that runs itself (and
//! `serve`, the default). A thin layer: it reads arguments and files, calls the library and
//! writes what it returns.

use crate::server::ServerConfig;
use clap::{Parser, Subcommand};

mod error;
mod files;
mod keys;
mod output;
mod render;
#[cfg(feature = "tools")]
mod tools;
mod trace;
mod worker;

pub use error::CliError;
pub use output::{load_scene, load_scene_with};
pub use trace::{parse_pixel, trace_command};

#[derive(Parser)]
#[command(
    name = "raytree",
    version,
    about = "A recursive ray tracer as a render service, with per-pixel ray trees"
)]
pub struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Serve the HTTP API (the default).
    Serve(Box<ServerConfig>),
    /// Render a scene (scene v1 JSON, or NFF for a .nff file) to a PNG.
    Render(render::RenderArgs),
    /// Render tiles queued on Redis (by `render --redis`) until stopped.
    Worker(worker::WorkerArgs),
    /// Write an NFF scene (the SPD's format) as scene v1 JSON.
    Convert(files::ConvertArgs),
    /// Check scene files as the server would: each one's size and ray bound, or its error at
    /// its JSON path. Exit code 2 when any is invalid.
    Validate(files::ValidateArgs),
    /// Print the OpenAPI document (JSON) a server with the default limits and API keys serves
    /// at /openapi.json (code generators read it; clients/python is made from it). Without
    /// --api-keys a server serves it without the bearer scheme.
    Openapi,
    /// Print a shell completion script, e.g. `raytree completions bash > /etc/bash_completion.d/raytree`.
    Completions {
        /// The shell to write the script for.
        shell: clap_complete::Shell,
    },
    /// Run the numerical stress suite and print its table (every count should be 0).
    #[cfg(feature = "tools")]
    Stress(tools::StressArgs),
    /// Run the benchmarks and print their tables (the figures of BENCHMARKS.md).
    #[cfg(feature = "tools")]
    Bench(tools::BenchArgs),
    /// Ray throughput on a million-triangle mesh (closest hit on camera and random rays, any
    /// hit on random ones); with --export, write the mesh and rays for another ray tracer.
    #[cfg(feature = "tools")]
    BenchRays(tools::BenchRaysArgs),
    /// Loading figures: a million-triangle binary PLY, the SPD balls level 5 as NFF and a
    /// million instances, by phase, best of --repeat.
    #[cfg(feature = "tools")]
    BenchLoad(tools::BenchLoadArgs),
    /// Run time against error: setting ladders against a high-sample reference; writes
    /// OUT_DIR/error.csv and OUT_DIR/error.svg and prints the tables.
    #[cfg(feature = "tools")]
    BenchError(tools::BenchErrorArgs),
    /// Make an API key for `serve --api-keys FILE`: prints the key (give it to its user; it is
    /// not kept) and the line to add to the file (its name and SHA-256).
    ApiKey(keys::ApiKeyArgs),
    /// Write a scene of the Standard Procedural Databases (balls, tetra, mount, rings, gears,
    /// tree) at a size: JSON, and optionally NFF and POV-Ray.
    #[cfg(feature = "tools")]
    Generate(tools::GenerateArgs),
    /// Write a scene (spheres, planes, boxes, point lights) in POV-Ray 3.7's language.
    #[cfg(feature = "tools")]
    Pov(tools::PovArgs),
    /// Print the ray tree of one pixel as JSON.
    Trace(trace::TraceArgs),
}

impl Cli {
    /// Run the command (serve when none is given).
    pub fn run(self) -> Result<(), CliError> {
        let Some(command) = self.command else {
            return serve(ServerConfig::default());
        };
        match command {
            Command::Serve(config) => serve(*config),
            Command::Render(a) => a.run(),
            Command::Worker(a) => a.run(),
            Command::Convert(a) => a.run(),
            Command::Validate(a) => a.run(),
            Command::Openapi => output::print(format_args!(
                "{}\n",
                crate::server::reference_openapi_document()
            )),
            Command::Completions { shell } => {
                use clap::CommandFactory;
                let mut cli = Cli::command();
                clap_complete::generate(shell, &mut cli, "raytree", &mut std::io::stdout());
                Ok(())
            }
            #[cfg(feature = "tools")]
            Command::Stress(a) => a.run(),
            #[cfg(feature = "tools")]
            Command::Bench(a) => a.run(),
            #[cfg(feature = "tools")]
            Command::BenchRays(a) => a.run(),
            #[cfg(feature = "tools")]
            Command::BenchLoad(a) => a.run(),
            #[cfg(feature = "tools")]
            Command::BenchError(a) => a.run(),
            Command::ApiKey(a) => a.run(),
            #[cfg(feature = "tools")]
            Command::Generate(a) => a.run(),
            #[cfg(feature = "tools")]
            Command::Pov(a) => a.run(),
            Command::Trace(a) => a.run(),
        }
    }
}

/// The process: parse the arguments (help and version to stdout, exit 0; a usage error to
/// stderr, exit 2), run the command, report its error (exit 1 or 2).
pub fn main() -> i32 {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return code;
        }
    };
    match cli.run() {
        Ok(()) => 0,
        // The reader of standard output went away (`| head`): what it wanted it has.
        Err(CliError::Io { source, .. }) if source.kind() == std::io::ErrorKind::BrokenPipe => 0,
        Err(e) => {
            eprintln!("error: {e}");
            e.exit_code()
        }
    }
}

/// The global render pool's size (0: one thread per core, rayon's default).
fn threads(n: usize) {
    if n > 0 {
        let _ = rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global();
    }
}

/// `raytree serve`: logging to stderr (`RAYTREE_LOG` filters it), then the server until a
/// signal stops it.
fn serve(config: ServerConfig) -> Result<(), CliError> {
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
        .map_err(|e| CliError::Other(e.to_string()))?;
    rt.block_on(crate::server::serve(config))
        .map_err(|e| CliError::Other(format!("server: {e}")))
}

#[cfg(test)]
mod tests {
    use super::Cli;
    use clap::CommandFactory;

    /// Every argument of every command says what it is in `--help`.
    #[test]
    fn every_argument_has_help_text() {
        fn walk(cmd: &clap::Command, path: &str, missing: &mut Vec<String>) {
            for arg in cmd.get_arguments() {
                let id = arg.get_id().as_str();
                if matches!(id, "help" | "version") {
                    continue;
                }
                if arg.get_help().is_none() && arg.get_long_help().is_none() {
                    missing.push(format!("{path} {id}"));
                }
            }
            for sub in cmd.get_subcommands() {
                if sub.get_about().is_none() {
                    missing.push(format!("{path} {} (the command)", sub.get_name()));
                }
                walk(sub, &format!("{path} {}", sub.get_name()), missing);
            }
        }
        let mut missing = Vec::new();
        walk(&Cli::command(), "raytree", &mut missing);
        assert!(missing.is_empty(), "no help text: {missing:?}");
    }
}
