//! The ray tree as the contract writes it (the trace endpoint's answer): data only, read and
//! written by serde, so the HTTP client deserialises the very types the server serialises.
//! `record::RayTree` builds it as the tracer runs.

use crate::math::Rgb;
use crate::render::stats::Stats;
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum RayKind {
    Primary,
    Reflection,
    Refraction,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Termination {
    Miss,
    MaxDepth,
    MinWeight,
    TotalInternalReflection,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, schemars::JsonSchema)]
pub struct IorPair {
    pub from: f64,
    pub to: f64,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, schemars::JsonSchema)]
pub struct HitJson {
    pub object: u32,
    /// For a hit on an instance: its index in the scene's `instances` (`object` is then the
    /// object it copies).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub instance: Option<u32>,
    pub name: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub primitive: Option<u32>,
    pub t: f64,
    pub point: [f64; 3],
    pub normal: [f64; 3],
    pub inside: bool,
    pub material: String,
    /// On a textured object: where, in the object's own space (before its `transform` and
    /// its instance's), the texture was read.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub texture_point: Option<[f64; 3]>,
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, schemars::JsonSchema)]
pub struct ShadowJson {
    pub light: usize,
    pub direction: [f64; 3],
    /// Null for a directional light (at infinity).
    pub distance: Option<f64>,
    pub occluded_by: Option<u32>,
    pub transmittance: Rgb,
}

/// One NODE of the contract's ray tree. `coefficient` and `ior` are additions: the factor
/// this node's colour is multiplied by in its parent's, and the indices of refraction on
/// both sides for refraction rays, so a client can check the colour sum and Snell's law.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, schemars::JsonSchema)]
pub struct Node {
    pub kind: RayKind,
    pub channel: Option<u8>,
    /// The wavelength in nm of a ray of a spectral split (absent otherwise).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wavelength: Option<f64>,
    pub depth: u32,
    pub weight: Rgb,
    pub coefficient: Rgb,
    pub origin: [f64; 3],
    pub direction: [f64; 3],
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ior: Option<IorPair>,
    pub hit: Option<HitJson>,
    pub shadow_rays: Vec<ShadowJson>,
    pub local: Rgb,
    pub color: Rgb,
    pub terminated: Option<Termination>,
    pub children: Vec<Node>,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct SampleTree {
    pub position: [f64; 2],
    pub color: Rgb,
    pub ray: Node,
}

/// The ray tree of one pixel: the response of the trace endpoint.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct PixelTree {
    pub pixel: [u32; 2],
    pub color: Rgb,
    /// The samples whose mean is `color`.
    pub samples: Vec<SampleTree>,
    /// Adaptive sampling, refined pixels only: the samples near the pixel's four corners (top
    /// left, top right, bottom left, bottom right; each within a quarter pixel of its corner
    /// and shared with the pixels that meet there), which decided to supersample it and are
    /// not part of its colour. Other pixels list their corners first among `samples`.
    pub probes: Vec<SampleTree>,
    /// Rays cast for this pixel, probes included.
    pub stats: Stats,
}
