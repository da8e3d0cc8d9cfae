//! The ray tree of one pixel (the trace endpoint's answer): every sample's tree, within a
//! budget of nodes, and the pixel's colour as the render computes it.

use super::adaptive::Base;
use super::pixel::*;
use super::record::{NoRecord, RayTree};
use super::tree::{Node, PixelTree, SampleTree};
use super::tracer::Tracer;
use super::world::World;
use crate::math::Rgb;

/// Trace one pixel with the recording recorder. `x < width`, `y < height` (checked by the caller).
pub fn trace_pixel(world: &World, x: u32, y: u32) -> PixelTree {
    trace_with(world, x, y, RayTree::default())
}

/// Why a pixel's ray tree was refused.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum TreeTooLarge {
    #[error(
        "the ray tree of this pixel has more than {max_nodes} nodes and shadow feelers; lower render.max_depth, raise render.min_weight or use fewer lights"
    )]
    Nodes { max_nodes: usize },
    /// The render's ray budget, which the pixel's rays alone exceed.
    #[error(
        "the ray tree of this pixel casts more than the budget of {limit} rays (render.max_rays, or the server's --max-rays-per-job)"
    )]
    Budget { limit: u64 },
}

/// `trace_pixel`, refusing trees of more than `max_nodes` nodes (all samples together), or
/// whose rays alone exceed the render's ray budget (`Settings::max_rays`).
pub fn trace_pixel_limited(
    world: &World,
    x: u32,
    y: u32,
    max_nodes: usize,
) -> Result<PixelTree, TreeTooLarge> {
    let (t, over_budget) = trace_with_tracer(world, x, y, RayTree::with_budget(max_nodes + 1));
    if count_nodes_of(&t) > max_nodes {
        return Err(TreeTooLarge::Nodes { max_nodes });
    }
    let limit = world.settings.max_rays;
    if over_budget || t.stats.rays.total() > limit {
        return Err(TreeTooLarge::Budget { limit });
    }
    Ok(t)
}

/// The elements of a pixel's trees: nodes and their shadow feelers.
pub(super) fn count_nodes_of(t: &PixelTree) -> usize {
    fn count(n: &Node) -> usize {
        1 + n.shadow_rays.len() + n.children.iter().map(count).sum::<usize>()
    }
    t.samples
        .iter()
        .chain(&t.probes)
        .map(|s| count(&s.ray))
        .sum()
}

pub(super) fn trace_with(world: &World, x: u32, y: u32, tree: RayTree) -> PixelTree {
    trace_with_tracer(world, x, y, tree).0
}

/// `trace_with`, and whether a ray went uncast for the ray budget.
fn trace_with_tracer(world: &World, x: u32, y: u32, mut tree: RayTree) -> (PixelTree, bool) {
    let mut tracer = Tracer::new(world);
    let mut samples = Vec::new();
    let color = shade_pixel(
        &mut tracer,
        x,
        y,
        &mut Vec::new(),
        &mut tree,
        None,
        |t, position, color| {
            if let Some(ray) = t.take_root() {
                samples.push(SampleTree {
                    position,
                    color,
                    ray,
                });
            }
        },
    );
    // Adaptive sampling records the pixel's corners first (`Base::positions`). A refined pixel
    // is the mean of its pattern alone: there they only steered the decision.
    let probes = match tracer.stats.pixels.refined > 0 {
        true => samples.drain(..Base::CORNERS.min(samples.len())).collect(),
        false => Vec::new(),
    };
    let tree = PixelTree {
        pixel: [x, y],
        color,
        samples,
        probes,
        stats: tracer.stats,
    };
    (tree, tracer.over_budget)
}

/// The colour of one pixel on the render path (for tests comparing it with `trace_pixel`).
pub fn pixel_color(world: &World, x: u32, y: u32) -> Rgb {
    let mut tracer = Tracer::new(world);
    shade_pixel(
        &mut tracer,
        x,
        y,
        &mut Vec::new(),
        &mut NoRecord,
        None,
        |_, _, _| {},
    )
}
