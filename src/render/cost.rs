//! An upper bound on the rays a render casts, from the scene alone: pixels × samples per pixel
//! × the largest ray tree a sample can grow × the rays each node of it casts. It decides which
//! lane a job waits in (a short job does not queue behind a long one) and is reported with the
//! job; the budget (`Settings::max_rays`) is what bounds the work itself.

use super::world::World;
use crate::material::spectrum::{LAMBDA_MAX, LAMBDA_MIN, rgb_of};

/// The most rays a render of `world` can cast (as f64: the bound of a deep branching tree
/// exceeds every integer type).
pub fn max_rays(world: &World) -> f64 {
    let s = &world.settings;
    let pixels = world.camera.width as f64 * world.camera.height as f64;
    let samples = match s.adaptive {
        // Its corners (shared by four pixels: one per pixel, plus the image's last row and
        // column), its four probes, and at most max_samples more.
        Some(a) => 1.0 + 4.0 + a.max_samples as f64,
        None => s.samples.count() as f64,
    };
    // Per hit: how many recursive rays a surface can spawn, and the largest coefficient any of
    // them carries (a branch's weight is the product of those down to it).
    let mut branch = 0.0f64;
    let mut coefficient = 0.0f64;
    let spectral_peak = spectral_weight_peak();
    for o in &world.objects {
        let m = &world.materials[o.material as usize];
        if m.specular <= 0.0 && m.transmission <= 0.0 {
            continue;
        }
        // A reflected ray (Ks, Fresnel, or total internal reflection).
        let mut b = 1.0;
        let mut c = m.specular + m.transmission;
        if m.transmission > 0.0 {
            if m.ior.is_spectral() {
                b += s.wavelengths as f64;
                // A wavelength's ray carries rgb(λ)/N of the coefficient: a channel of it can
                // exceed 1/N where the observer peaks.
                c = c.max(c * spectral_peak);
            } else if m.ior.is_dispersive() {
                b += 3.0;
            } else {
                b += 1.0;
            }
        }
        branch = branch.max(b);
        coefficient = coefficient.max(c);
    }
    // Deeper than the weight cutoff no ray is traced: coefficient^d < min_weight.
    let mut depth = s.max_depth as f64;
    if s.min_weight > 0.0 && coefficient > 0.0 && coefficient < 1.0 {
        depth = depth.min((s.min_weight.ln() / coefficient.ln()).ceil());
    }
    if branch == 0.0 {
        depth = 0.0;
    }
    // Nodes of a full tree of that depth and branching: Σ branch^d, d = 0..=depth.
    let nodes = if branch <= 1.0 {
        depth + 1.0
    } else {
        (branch.powf(depth + 1.0) - 1.0) / (branch - 1.0)
    };
    // Each node: its own ray and a shadow feeler per light.
    let per_node = 1.0 + world.lights.len() as f64;
    pixels * samples * nodes * per_node
}

/// The largest channel of rgb(λ) over the visible range (a few samples per nm suffice: the
/// curves are piecewise linear on a 5 nm grid, so their maxima lie on it).
fn spectral_weight_peak() -> f64 {
    let steps = ((LAMBDA_MAX - LAMBDA_MIN) / 5.0) as usize;
    (0..=steps)
        .map(|k| rgb_of(LAMBDA_MIN + 5.0 * k as f64))
        .flat_map(|c| c.map(f64::abs))
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Scene;

    fn world(v: serde_json::Value) -> World {
        Scene::from_json(&v.to_string()).unwrap().world
    }

    #[test]
    fn the_bound_holds_and_follows_the_tree() {
        let matte = world(serde_json::json!({
            "camera": {"width": 10, "height": 10},
            "render": {"samples": 4},
            "lights": [{"type": "point", "position": [0, 5, 0]}, {"type": "point", "position": [1, 5, 0]}],
            "materials": {"m": {}},
            "objects": [{"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "m"}]
        }));
        // 100 pixels × 4 samples × 1 node × (1 + 2 lights).
        assert_eq!(max_rays(&matte), 1200.0);
        let glass = |depth: u32, min_weight: f64| {
            world(serde_json::json!({
                "camera": {"width": 4, "height": 4},
                "render": {"max_depth": depth, "min_weight": min_weight},
                "materials": {"g": {"diffuse": 0, "specular": 0.1, "transmission": 0.8, "ior": 1.5}},
                "objects": [{"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "g"}]
            }))
        };
        // Two children a hit, no cutoff: 16 × (2^17 − 1) nodes, no lights.
        assert_eq!(max_rays(&glass(16, 0.0)), 16.0 * 131071.0);
        // The cutoff: 0.9^d < 0.001 from d = 66, beyond the depth; 0.9^d < 0.5 from d = 7.
        assert_eq!(max_rays(&glass(3, 0.001)), 16.0 * 15.0);
        assert_eq!(max_rays(&glass(16, 0.5)), 16.0 * 255.0);
        let scene = glass(5, 0.0);
        let img = crate::render::render(&scene, Default::default()).unwrap();
        assert!((img.stats.rays.total() as f64) <= max_rays(&scene));
    }
}
