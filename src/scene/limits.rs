/// Bounds on what one scene may ask for. The library's defaults only keep a scene within
/// what the tracer's data structures can hold; the service configures tighter ones.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Limits {
    pub max_dimension: u32,
    pub max_pixels: u64,
    pub max_samples: u32,
    /// Most wavelengths per sample (`render.wavelengths`).
    pub max_wavelengths: u32,
    /// Most rays one render may cast (`render.max_rays` below it).
    pub max_rays: u64,
    pub max_depth: u32,
    pub max_objects: usize,
    pub max_triangles: usize,
    pub max_lights: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_dimension: 32_768,
            max_pixels: 1 << 28,
            max_samples: 4096,
            max_wavelengths: 4096,
            max_rays: u64::MAX,
            // Deeper trees are exponential in work and recursion; 64 is far past any
            // visible contribution at the default min_weight.
            max_depth: 64,
            max_objects: 10_000_000,
            max_triangles: 100_000_000,
            max_lights: 10_000,
        }
    }
}
