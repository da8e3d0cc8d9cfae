//! `raytree convert` and `raytree validate`: scene files read as the server reads them.

use super::CliError;
use super::output::{load_scene, write_output};
use crate::scene::Scene;
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct ConvertArgs {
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
    #[arg(required = true)]
    pub scenes: Vec<PathBuf>,
}

impl ValidateArgs {
    pub fn run(self) -> Result<(), CliError> {
        validate_command(&self.scenes)
    }
}

/// `raytree convert IN.nff -o OUT.json`: the NFF scene written as scene v1.
pub fn convert_command(input: &Path, out: &Path) -> Result<(), CliError> {
    let file = input.display().to_string();
    let text = std::fs::read_to_string(input).map_err(|source| CliError::Io {
        path: file.clone(),
        source,
    })?;
    let converted =
        crate::formats::nff::read(&text).map_err(|e| CliError::Nff { file, source: e })?;
    // Checked as a render would check it, so a file that converts also renders.
    let json = serde_json::to_string_pretty(&converted.scene)
        .map_err(|e| CliError::Other(e.to_string()))?;
    Scene::from_json(&json).map_err(|source| CliError::Scene {
        file: input.display().to_string(),
        source: crate::formats::nff::explain(source, &converted.lines),
    })?;
    write_output(out, json.as_bytes())?;
    eprintln!(
        "{} objects, {} materials -> {}",
        converted.lines.len(),
        converted.scene["materials"]
            .as_object()
            .map_or(0, |m| m.len()),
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
                let w = &s.world;
                println!(
                    "{}: valid, {}x{}, at most {:.3e} rays",
                    path.display(),
                    w.camera.width,
                    w.camera.height,
                    crate::render::cost::max_rays(w)
                );
            }
            Err(e) => {
                bad += 1;
                match &e {
                    CliError::Scene { file, source } if !source.path.is_empty() => {
                        println!("{file}: invalid at {}: {}", source.path, source.message)
                    }
                    other => println!("{other}"),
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
