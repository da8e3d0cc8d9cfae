//! `raytree convert` and `raytree validate`: scene files read as the server reads them.

use super::CliError;
use super::output::{load_scene, print, print_warnings, write_output};
use crate::formats::assets::Assets;
use crate::formats::load::{Overrides, Source, load};
use crate::scene::Limits;
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct ConvertArgs {
    /// The NFF file to read.
    pub input: PathBuf,
    /// The JSON file to write; `-` for standard output.
    #[arg(short, long)]
    pub output: PathBuf,
}

impl ConvertArgs {
    pub fn run(self) -> Result<(), CliError> {
        convert_command(&self.input, &self.output)
    }
}

#[derive(clap::Args)]
pub struct ValidateArgs {
    /// The scene files to check (scene v1 JSON, or NFF for .nff files).
    #[arg(required = true)]
    pub scenes: Vec<PathBuf>,
}

impl ValidateArgs {
    pub fn run(self) -> Result<(), CliError> {
        validate_command(&self.scenes)
    }
}

/// `raytree convert IN.nff -o OUT.json`: the NFF scene written as scene v1 (a JSON scene
/// is written with its mesh files read in); what its reader skipped printed to stderr.
pub fn convert_command(input: &Path, out: &Path) -> Result<(), CliError> {
    let limits = Limits::default();
    let loaded = load(
        Source::File(input),
        &Assets::beside(input),
        &limits,
        &Overrides::default(),
    )
    .map_err(|e| CliError::load(input, e))?;
    print_warnings(input, &loaded.warnings);
    let json =
        serde_json::to_string_pretty(&loaded.desc).map_err(|e| CliError::Other(e.to_string()))?;
    let (objects, materials) = (loaded.desc.objects.len(), loaded.desc.materials.len());
    // Checked as a render would check it, so a file that converts also renders.
    loaded.compile(&limits).map_err(|source| CliError::Scene {
        file: input.display().to_string(),
        source,
    })?;
    write_output(out, json.as_bytes())?;
    eprintln!(
        "{objects} objects, {materials} materials -> {}",
        out.display()
    );
    Ok(())
}

/// `raytree validate SCENE...`: each file checked as the server would; the error of each
/// invalid one printed with its JSON path. Exit code 2 when any is invalid.
pub fn validate_command(scenes: &[std::path::PathBuf]) -> Result<(), CliError> {
    let mut bad = 0;
    for path in scenes {
        match load_scene(path) {
            Ok(s) => {
                print_warnings(path, &s.warnings);
                let w = &s.world;
                print(format_args!(
                    "{}: valid, {}x{}, at most {:.3e} rays\n",
                    path.display(),
                    w.camera.width,
                    w.camera.height,
                    crate::render::cost::max_rays(w)
                ))?;
            }
            Err(e) => {
                bad += 1;
                match &e {
                    CliError::Scene { file, source } if !source.path.is_empty() => {
                        // Every fault found, one line each.
                        for f in source.all() {
                            print(format_args!(
                                "{file}: invalid at {}: {}\n",
                                f.path, f.message
                            ))?;
                        }
                    }
                    other => print(format_args!("{other}\n"))?,
                }
            }
        }
    }
    match bad {
        0 => Ok(()),
        n => Err(CliError::Invalid(format!(
            "{n} of {} scene{} invalid",
            scenes.len(),
            if scenes.len() == 1 { " is" } else { "s are" }
        ))),
    }
}
