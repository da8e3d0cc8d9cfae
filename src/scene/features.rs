//! What a compiled scene uses, so the tracer can skip what it does not need.

use crate::render::world::{Features, LightKind, World};

pub fn features(w: &World) -> Features {
    let used: Vec<&crate::material::Material> = w
        .objects
        .iter()
        .map(|o| &w.materials[o.material as usize])
        .collect();
    Features {
        reflective: used
            .iter()
            .any(|m| m.specular > 0.0 || (m.fresnel && m.transmission > 0.0)),
        transmissive: used.iter().any(|m| m.transmission > 0.0),
        dispersive: used
            .iter()
            .any(|m| m.transmission > 0.0 && m.ior.is_dispersive()),
        textured: used.iter().any(|m| m.texture.is_some()),
        fresnel: used.iter().any(|m| m.fresnel),
        visible_lights: w.lights.iter().any(
            |l| matches!(l.kind, LightKind::Directional { cos_radius, .. } if cos_radius <= 1.0),
        ),
    }
}
