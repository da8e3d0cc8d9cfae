//! The Whitted/Phong material, its texture, and the optics of reflection and refraction.

mod optics;
mod texture;

pub use optics::{fresnel_dielectric, reflect, refract};
pub use texture::Checker;

use crate::math::Rgb;

/// Index of refraction: one value, or one per colour channel (dispersion).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Ior {
    Single(f64),
    PerChannel([f64; 3]),
}

impl Ior {
    #[inline]
    pub fn channel(self, c: usize) -> f64 {
        match self {
            Ior::Single(v) => v,
            Ior::PerChannel(v) => v[c],
        }
    }
    pub fn is_dispersive(self) -> bool {
        matches!(self, Ior::PerChannel(v) if v[0] != v[1] || v[1] != v[2])
    }
}

#[derive(Clone, Debug)]
pub struct Material {
    pub color: Rgb,
    /// Ka, Kd, Ks, Kt of the contract.
    pub ambient: f64,
    pub diffuse: f64,
    pub specular: f64,
    pub shininess: f64,
    pub transmission: f64,
    pub ior: Ior,
    pub fresnel: bool,
    pub texture: Option<Checker>,
}

impl Material {
    /// What a shadow ray keeps after passing this material: transmission × colour.
    #[inline]
    pub fn shadow_filter(&self) -> Rgb {
        self.color * self.transmission
    }
    #[inline]
    pub fn is_transparent(&self) -> bool {
        self.transmission > 0.0
    }
}
