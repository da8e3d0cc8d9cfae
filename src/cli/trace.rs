//! `raytree trace`: one pixel's ray tree as JSON.

use super::CliError;
use super::output::load_scene;
use crate::render::trace_pixel_limited;
use std::io::Write;
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct TraceArgs {
    /// The scene file: scene v1 JSON, or NFF for a .nff file (its mesh files read beside it).
    pub scene: PathBuf,
    /// The pixel as X,Y (x to the right, y down from the top row).
    #[arg(long)]
    pub pixel: String,
    /// Refuse a tree of more nodes than this (all samples together): deep dispersive
    /// trees grow exponentially, and their JSON with them.
    #[arg(long, default_value_t = 1_000_000)]
    pub max_nodes: usize,
}

impl TraceArgs {
    pub fn run(self) -> Result<(), CliError> {
        trace_command(&self.scene, &self.pixel, self.max_nodes)
    }
}

/// `raytree trace SCENE --pixel X,Y`: the pixel's ray tree as JSON on stdout, refused past
/// `max_nodes` nodes.
pub fn trace_command(scene: &Path, pixel: &str, max_nodes: usize) -> Result<(), CliError> {
    let (x, y) = parse_pixel(pixel)?;
    let scene = load_scene(scene)?;
    let cam = &scene.world.camera;
    if x >= cam.width || y >= cam.height {
        return Err(CliError::Usage(format!(
            "--pixel {x},{y} is outside the {}x{} image",
            cam.width, cam.height
        )));
    }
    let tree = trace_pixel_limited(&scene.world, x, y, max_nodes)
        .map_err(|e| CliError::Usage(format!("{e} (or pass a larger --max-nodes)")))?;
    let mut out = std::io::stdout().lock();
    serde_json::to_writer_pretty(&mut out, &tree)
        .map_err(std::io::Error::from)
        .and_then(|()| writeln!(out))
        .and_then(|()| out.flush())
        .map_err(super::output::stdout_error)
}

pub fn parse_pixel(s: &str) -> Result<(u32, u32), CliError> {
    let bad = || {
        CliError::Usage(format!(
            "--pixel must be X,Y with non-negative integers (got {s:?})"
        ))
    };
    let (a, b) = s.split_once(',').ok_or_else(bad)?;
    Ok((
        a.trim().parse().map_err(|_| bad())?,
        b.trim().parse().map_err(|_| bad())?,
    ))
}
