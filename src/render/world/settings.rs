//! What a render is asked for, and its lights.

use super::*;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    pub max_depth: u32,
    pub min_weight: f64,
    pub samples: SamplePattern,
    pub seed: u64,
    /// Wavelengths per sample where a spectral material splits a refracted ray.
    pub wavelengths: u32,
    /// Most rays the render may cast (the scene's and the limits' budget, the lower).
    pub max_rays: u64,
    /// Contrast-driven refinement instead of uniform sampling.
    pub adaptive: Option<Adaptive>,
}

/// Adaptive supersampling (see `render::adaptive`): pixels whose corner samples differ by more
/// than `threshold` (largest sRGB channel difference), and their neighbours, are supersampled
/// along a progressive sequence, up to `max_samples` samples; pixels whose corners differ by
/// more than a quarter of it are checked first.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Adaptive {
    pub threshold: f64,
    pub max_samples: u32,
}

#[derive(Clone, Copy, Debug)]
pub enum LightKind {
    Point {
        position: DVec3,
    },
    /// `to_light` is the unit vector against the light's travel; a ray that misses everything
    /// sees the light when its direction is within the disc: dir·to_light >= cos_radius.
    Directional {
        to_light: DVec3,
        cos_radius: f64,
    },
}

#[derive(Clone, Copy, Debug)]
pub struct Light {
    pub kind: LightKind,
    pub color: Rgb,
}
