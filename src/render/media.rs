//! What a refracted ray carries: the media it is inside, and the sub-rays a refraction splits
//! into (one per channel of an ior triple, one per wavelength of a spectral material).

use super::world::World;
use crate::material::spectrum::{rgb_of, stratified};
use crate::material::{Band, Ior};
use crate::math::Rgb;

/// Nested transparent media the ray is inside, innermost last (material indices). Fixed
/// size so spawning a ray allocates nothing; deeper nesting than this is treated as leaving
/// into the innermost medium still recorded.
#[derive(Clone, Copy, Debug)]
pub struct Media {
    stack: [u32; Media::CAP],
    len: u8,
}

impl Media {
    const CAP: usize = 8;
    pub const EMPTY: Media = Media {
        stack: [0; Media::CAP],
        len: 0,
    };

    /// The index of the medium the ray is in, for band `b` (outside everything: 1).
    #[inline]
    pub fn ior(&self, world: &World, b: Band) -> f64 {
        match self.len {
            0 => 1.0,
            n => world.materials[self.stack[n as usize - 1] as usize]
                .ior
                .at(b),
        }
    }
    #[inline]
    pub fn entered(mut self, material: u32) -> Media {
        if (self.len as usize) < Media::CAP {
            self.stack[self.len as usize] = material;
            self.len += 1;
        }
        self
    }
    #[inline]
    pub fn left(mut self, material: u32) -> Media {
        let n = self.len as usize;
        if let Some(i) = self.stack[..n].iter().rposition(|&m| m == material) {
            self.stack.copy_within(i + 1..n, i);
            self.len -= 1;
        }
        self
    }
}

/// How the light of a ray divides at a surface it refracts through.
#[derive(Clone, Copy, Debug)]
pub enum Split {
    /// It stays one ray, of the band it had.
    One(Band),
    /// An ior triple meets a ray of all channels: one ray per channel.
    Channels,
    /// A spectral material meets a ray without a wavelength: `n` rays at stratified
    /// wavelengths (jittered by `jitter` in [0, 1)), each keeping the ray's channel if any.
    Wavelengths {
        channel: Option<u8>,
        n: u32,
        jitter: f64,
    },
}

impl Split {
    /// The split a ray of band `band` makes at a material of index `ior`.
    #[inline]
    pub fn of(band: Band, ior: Ior, wavelengths: u32, jitter: f64) -> Split {
        if band.wavelength.is_none() && ior.is_spectral() {
            Split::Wavelengths {
                channel: band.channel,
                n: wavelengths,
                jitter,
            }
        } else if band == Band::ALL && ior.is_dispersive() {
            Split::Channels
        } else {
            Split::One(band)
        }
    }

    #[inline]
    pub fn count(self) -> usize {
        match self {
            Split::One(_) => 1,
            Split::Channels => 3,
            Split::Wavelengths { n, .. } => n as usize,
        }
    }

    /// The i-th sub-ray.
    #[inline]
    pub fn get(self, i: usize) -> SubRay {
        match self {
            Split::One(band) => SubRay {
                band,
                share: match band.channel {
                    Some(c) => Share::Only(c as usize),
                    None => Share::All,
                },
            },
            Split::Channels => SubRay {
                band: Band::channel(i),
                share: Share::Only(i),
            },
            Split::Wavelengths { channel, n, jitter } => {
                let lambda = stratified(i, n as usize, jitter);
                let w = Rgb(rgb_of(lambda)) * (1.0 / n as f64);
                SubRay {
                    band: Band {
                        channel,
                        wavelength: Some(lambda),
                    },
                    share: Share::Spectral(match channel {
                        Some(c) => w.only(c as usize),
                        None => w,
                    }),
                }
            }
        }
    }

    /// Σ over the sub-rays of their share of `f(band)`: a quantity that depends on the band
    /// (a Fresnel reflectance) as the RGB weight of a ray that does not split.
    #[inline]
    pub fn combine(self, mut f: impl FnMut(Band) -> f64) -> Rgb {
        match self {
            // No sum for one sub-ray: the same bits as the value itself.
            Split::One(_) => {
                let s = self.get(0);
                s.coefficient(f(s.band))
            }
            _ => {
                let mut sum = Rgb::BLACK;
                for i in 0..self.count() {
                    let s = self.get(i);
                    sum += s.coefficient(f(s.band));
                }
                sum
            }
        }
    }
}

/// One ray of a split: its band and its share of the light.
#[derive(Clone, Copy, Debug)]
pub struct SubRay {
    pub band: Band,
    share: Share,
}

#[derive(Clone, Copy, Debug)]
enum Share {
    All,
    Only(usize),
    /// The wavelength's RGB weight over the number of wavelengths (`spectrum::rgb_of`).
    Spectral(Rgb),
}

impl SubRay {
    /// The RGB coefficient of this sub-ray for a scalar coefficient `k` of the whole ray.
    #[inline]
    pub fn coefficient(&self, k: f64) -> Rgb {
        match self.share {
            Share::All => Rgb::splat(k),
            Share::Only(c) => Rgb::splat(k).only(c),
            Share::Spectral(w) => w * k,
        }
    }
}
