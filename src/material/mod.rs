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
    /// `shininess` where it is a whole number up to `MAX_WHOLE_SHININESS`, for `highlight`.
    pub whole_shininess: Option<i32>,
    pub transmission: f64,
    pub ior: Ior,
    pub fresnel: bool,
    pub texture: Option<Checker>,
}

/// The largest exponent `Material::highlight` raises to by multiplications (see there).
pub const MAX_WHOLE_SHININESS: f64 = 1024.0;

impl Material {
    /// `whole_shininess` for a shininess `s`: Some where `s` is a whole number no larger than
    /// `MAX_WHOLE_SHININESS`.
    pub fn whole(s: f64) -> Option<i32> {
        ((0.0..=MAX_WHOLE_SHININESS).contains(&s) && s.fract() == 0.0).then_some(s as i32)
    }

    /// c^S for 0 < c ≤ 1, the highlight's power. A whole S (the usual case: 20, 50, 120)
    /// is raised by repeated squaring and multiplying (`powi`), without `powf`'s logarithm
    /// and exponential. Its error: a product of c^a and c^b, carried with relative errors
    /// (a − 1)u and (b − 1)u, rounds once more, so by induction c^S comes out within
    /// γ₍S−1₎ relative: under 1.2e-13 for S ≤ 1024, a millionth of a 16-bit PNG step on a
    /// highlight no larger than Ks.
    #[inline]
    pub fn highlight(&self, c: f64) -> f64 {
        match self.whole_shininess {
            Some(n) => c.powi(n),
            None => c.powf(self.shininess),
        }
    }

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{Rng, gamma};

    fn with_shininess(s: f64) -> Material {
        Material {
            color: Rgb::WHITE,
            ambient: 0.1,
            diffuse: 0.7,
            specular: 0.3,
            shininess: s,
            whole_shininess: Material::whole(s),
            transmission: 0.0,
            ior: Ior::Single(1.5),
            fresnel: false,
            texture: None,
        }
    }

    #[test]
    fn only_whole_shininess_up_to_the_bound_is_raised_by_multiplying() {
        assert_eq!(Material::whole(0.0), Some(0));
        assert_eq!(Material::whole(120.0), Some(120));
        assert_eq!(Material::whole(MAX_WHOLE_SHININESS), Some(1024));
        assert_eq!(Material::whole(28.2), None);
        assert_eq!(Material::whole(1025.0), None);
        assert_eq!(Material::whole(1e6), None);
    }

    #[test]
    fn the_highlight_power_is_within_its_bound_of_powf() {
        let mut rng = Rng::for_pixel(3, 5, 7);
        for _ in 0..20_000 {
            let s = rng.below(1025) as f64;
            // Down to c^S ~ 1e-300, past which both underflow alike.
            let c = 1.0 - rng.next_f64() * (1.0 - (-690.0 / s.max(1.0)).exp());
            let m = with_shininess(s);
            let (fast, exact) = (m.highlight(c), c.powf(s));
            // powf is within an ulp or so of c^S; allow it two.
            let bound = exact * (gamma(s.max(1.0) as u32) + 4.0 * f64::EPSILON);
            assert!(
                (fast - exact).abs() <= bound,
                "c {c} S {s}: {fast} vs {exact}"
            );
        }
        // Whole or not, S = 0 gives 1, as powf has it.
        assert_eq!(with_shininess(0.0).highlight(0.3), 1.0);
        assert_eq!(with_shininess(28.2).highlight(0.5), 0.5f64.powf(28.2));
    }
}
