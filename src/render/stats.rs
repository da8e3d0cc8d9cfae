//! Ray counters, kept per worker and summed, so counting costs no synchronisation.

use serde::Serialize;
use std::ops::AddAssign;

#[derive(
    Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, serde::Deserialize, schemars::JsonSchema,
)]
pub struct RayCounts {
    pub primary: u64,
    pub shadow: u64,
    pub reflection: u64,
    pub refraction: u64,
}

impl RayCounts {
    pub fn total(&self) -> u64 {
        self.primary + self.shadow + self.reflection + self.refraction
    }
}

/// Why branches of the ray tree ended.
#[derive(
    Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, serde::Deserialize, schemars::JsonSchema,
)]
pub struct Terminations {
    pub miss: u64,
    pub max_depth: u64,
    pub min_weight: u64,
    pub total_internal_reflection: u64,
}

/// How adaptive sampling treated the pixels (all zero for uniform sampling).
#[derive(
    Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, serde::Deserialize, schemars::JsonSchema,
)]
pub struct PixelCounts {
    /// Its corners agreed within a quarter of the threshold, its neighbours' within the
    /// threshold: the mean of its four corners.
    pub smooth: u64,
    /// Next to a busy pixel, or its corners faintly apart: four more samples, which agreed;
    /// the mean of all eight.
    pub checked: u64,
    /// Supersampled: the mean of the whole `max_samples` pattern, the corners only probes.
    pub refined: u64,
}

#[derive(
    Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, serde::Deserialize, schemars::JsonSchema,
)]
pub struct Stats {
    pub rays: RayCounts,
    pub terminated: Terminations,
    /// Adaptive sampling's decisions, pixel by pixel.
    pub pixels: PixelCounts,
}

impl AddAssign for Stats {
    fn add_assign(&mut self, o: Stats) {
        self.rays.primary += o.rays.primary;
        self.rays.shadow += o.rays.shadow;
        self.rays.reflection += o.rays.reflection;
        self.rays.refraction += o.rays.refraction;
        self.terminated.miss += o.terminated.miss;
        self.terminated.max_depth += o.terminated.max_depth;
        self.terminated.min_weight += o.terminated.min_weight;
        self.terminated.total_internal_reflection += o.terminated.total_internal_reflection;
        self.pixels.smooth += o.pixels.smooth;
        self.pixels.checked += o.pixels.checked;
        self.pixels.refined += o.pixels.refined;
    }
}
