//! What the scene uses, so the tracer can skip what it does not need.

use super::*;

/// What the scene uses, so the tracer can skip what it does not need.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Features {
    /// Some object lets light through: otherwise a shadow feeler's first hit decides.
    /// (Reflection, refraction, dispersion and textures are skipped per material, where the
    /// tracer already looks; only what needs a scene-wide answer is recorded here.)
    pub transmissive: bool,
    /// Some directional light has a disc a missing ray can see.
    pub visible_lights: bool,
    /// Some material's index is a function of wavelength: samples draw their wavelengths.
    pub spectral: bool,
    /// Per object, a bit per light (lights 0..64) that nothing in the scene can shadow
    /// from that object's surface: those shadow feelers are known unoccluded without casting.
    pub unshadowed: Vec<u64>,
    /// Per object and point light (`object × lights + light`, lights 0..64), where every
    /// object that may shadow that object's surface from that light is bounded: the range of
    /// `cones` around them. A feeler outside them all meets nothing (`clear_by_cones`).
    pub cone_lists: Vec<Option<(u32, u32)>>,
    pub cones: Vec<BlockerCone>,
    /// The scene's light count, the stride of `cone_lists`.
    pub lights: usize,
    /// Some object is placed (a transform or an instance): textures may be read elsewhere
    /// than at the scene point.
    pub placed: bool,
    /// Some mesh has vertex colours: a hit's base colour may be its mesh's, not its
    /// material's.
    pub colored: bool,
    /// A hit's colour is its ambient term alone: no lights, and no material that reflects,
    /// refracts or is textured. A primary ray's colour is then its base colour × ambient ×
    /// Ka, which needs no surface (point, normals) at the hit: `Tracer::primaries` skips it.
    pub unlit: bool,
}

impl Features {
    /// Everything on: the general path, which the specialised ones must equal bit for bit.
    pub fn general(objects: usize) -> Self {
        Features {
            transmissive: true,
            visible_lights: true,
            spectral: true,
            unshadowed: vec![0; objects],
            cone_lists: Vec::new(),
            cones: Vec::new(),
            lights: 0,
            placed: true,
            colored: true,
            unlit: false,
        }
    }

    /// Whether the shadow feeler along `dir` (stopping at `t_max`) from the outside of
    /// `object`'s surface to point light `light` is known to meet nothing: it lies outside the
    /// cone of every object that could block it (see `BlockerCone`).
    #[inline]
    pub fn clear_by_cones(&self, object: u32, light: usize, dir: DVec3, t_max: f64) -> bool {
        // One test for scenes without cones (most large ones), before the lookup.
        if self.cones.is_empty() || light >= self.lights {
            return false;
        }
        let Some(&Some((first, n))) = self.cone_lists.get(object as usize * self.lights + light)
        else {
            return false;
        };
        self.cones[first as usize..(first + n) as usize]
            .iter()
            .all(|c| c.clears(dir, t_max))
    }

    #[inline]
    pub fn unshadowed(&self, object: u32, light: usize) -> bool {
        light < 64
            && self
                .unshadowed
                .get(object as usize)
                .is_some_and(|m| m >> light & 1 == 1)
    }
}
