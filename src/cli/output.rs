//! Where the commands write, and how they read a scene file.

use super::CliError;
use crate::formats::load::{Overrides, load_file};
use crate::scene::{Scene, Warning};
use std::io::Write;
use std::path::Path;

/// The compiled scene of a file (mesh files beside it), `o` written in.
pub fn load_scene_with(path: &Path, o: &Overrides) -> Result<Scene, CliError> {
    load_file(path, o).map_err(|e| CliError::load(path, e))
}

pub fn load_scene(path: &Path) -> Result<Scene, CliError> {
    load_scene_with(path, &Overrides::default())
}

/// What the readers of scene file `file` skipped or did not use, one line each on stderr:
/// `scene.nff: warning: line 12: the polygon ... skipped`.
pub fn print_warnings(file: &Path, warnings: &[Warning]) {
    for w in warnings {
        eprintln!("{}: warning: {w}", file.display());
    }
}

/// `text` on standard output. A reader that went away (`raytree trace ... | head`) is a
/// `BrokenPipe` error, which `main` ends on quietly.
pub fn print(text: impl std::fmt::Display) -> Result<(), CliError> {
    let mut stdout = std::io::stdout().lock();
    write!(stdout, "{text}")
        .and_then(|()| stdout.flush())
        .map_err(stdout_error)
}

/// A failed write to standard output.
pub fn stdout_error(source: std::io::Error) -> CliError {
    CliError::Io {
        path: "standard output".into(),
        source,
    }
}

/// Where `render` writes: a file, or standard output for `-o -`.
pub fn write_output(out: &Path, bytes: &[u8]) -> Result<(), CliError> {
    if out == Path::new("-") {
        let mut stdout = std::io::stdout().lock();
        return stdout
            .write_all(bytes)
            .and_then(|()| stdout.flush())
            .map_err(stdout_error);
    }
    std::fs::write(out, bytes).map_err(|source| CliError::Io {
        path: out.display().to_string(),
        source,
    })
}
