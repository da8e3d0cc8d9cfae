//! The Whitted/Phong material, its texture, and the optics of reflection and refraction.

mod optics;
pub mod spectrum;
mod texture;

pub use optics::{fresnel_dielectric, fresnel_sheet, reflect, refract};
pub use spectrum::Dispersion;
pub use texture::Checker;

use crate::math::Rgb;

/// Index of refraction: one value, one per colour channel (dispersion in three bands), or a
/// function of wavelength (spectral dispersion).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Ior {
    Single(f64),
    PerChannel([f64; 3]),
    Spectral(Dispersion),
}

/// The part of the light a ray carries: all of it, one colour channel of a three-band split,
/// one wavelength of a spectral split, or (a channel ray split again) both.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Band {
    pub channel: Option<u8>,
    /// In nm.
    pub wavelength: Option<f64>,
}

impl Band {
    pub const ALL: Band = Band {
        channel: None,
        wavelength: None,
    };
    pub fn channel(c: usize) -> Band {
        Band {
            channel: Some(c as u8),
            wavelength: None,
        }
    }
}

impl Ior {
    /// The index a ray of band `b` sees. An ior triple gives a channel ray its channel, a
    /// spectral ray the channel its wavelength is strongest in (`spectrum::dominant_channel`),
    /// and any other ray its first value (a triple that does not split has three equal ones).
    /// A spectral material gives a ray without a wavelength its index at the d line.
    #[inline]
    pub fn at(self, b: Band) -> f64 {
        match self {
            Ior::Single(v) => v,
            Ior::PerChannel(v) => match (b.channel, b.wavelength) {
                (Some(c), _) => v[c as usize],
                (None, Some(l)) => v[spectrum::dominant_channel(l)],
                (None, None) => v[0],
            },
            Ior::Spectral(d) => d.at(b.wavelength.unwrap_or(spectrum::LAMBDA_D)),
        }
    }
    /// An ior triple whose values differ: a refracted ray of all channels splits in three.
    pub fn is_dispersive(self) -> bool {
        matches!(self, Ior::PerChannel(v) if v[0] != v[1] || v[1] != v[2])
    }
    /// A function of wavelength: a refracted ray without a wavelength splits into the
    /// scene's `render.wavelengths`.
    pub fn is_spectral(self) -> bool {
        matches!(self, Ior::Spectral(_))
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
