//! The numerical stress suite: the same measurements at every scale, as a table. Run by
//! `raytree stress` and asserted all-zero by `tests/render/stress.rs`.

mod reference;

pub use reference::{RefMaterial, RefScene, RefShape};

use crate::film::to_srgb8;
use crate::geometry::Surface;
use crate::math::{DVec3, Ray, Rng, gamma};
use crate::render::record::RayTree;
use crate::render::tree::{Node, RayKind, Termination};
use crate::render::world::{PrimKind, World};
use crate::render::{RayState, Tracer, render, trace_pixel};
use crate::scene::Scene;
use serde_json::{Value, json};

mod cases;
mod lit;

pub use cases::icosphere;
use cases::*;
use lit::*;

/// One row of the table: what was measured for one case. Every count must be zero.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct StressRow {
    pub case: String,
    pub rays: u64,
    /// Shadow rays from a lit point stopped by the surface they left.
    pub self_shadow: u64,
    /// Rays aimed through a closed mesh's surface that got through without a hit.
    pub leaks: u64,
    /// NaN or infinite values in pixels or ray trees.
    pub non_finite: u64,
    /// Pixels differing by more than one 8-bit level from the float64 reference.
    pub pixels_off: u64,
    /// Refraction children violating n₁ sin θ₁ = n₂ sin θ₂ by more than 1e-9 (or wrong TIR decisions).
    pub snell: u64,
    /// Hit points farther from their surface than their error bound.
    pub off_surface: u64,
}

impl StressRow {
    fn new(case: impl Into<String>) -> Self {
        StressRow {
            case: case.into(),
            ..Default::default()
        }
    }
    pub fn failures(&self) -> u64 {
        self.self_shadow
            + self.leaks
            + self.non_finite
            + self.pixels_off
            + self.snell
            + self.off_surface
    }
}

pub fn table(rows: &[StressRow]) -> String {
    let mut s = format!(
        "{:<34} {:>10} {:>11} {:>6} {:>10} {:>10} {:>6} {:>11}\n",
        "case", "rays", "self_shadow", "leaks", "non_finite", "pixels_off", "snell", "off_surface"
    );
    for r in rows {
        s += &format!(
            "{:<34} {:>10} {:>11} {:>6} {:>10} {:>10} {:>6} {:>11}\n",
            r.case,
            r.rays,
            r.self_shadow,
            r.leaks,
            r.non_finite,
            r.pixels_off,
            r.snell,
            r.off_surface
        );
    }
    s
}

/// Every case. `mesh_rays` is the number of rays shot at the icosphere's vertices and edges.
pub fn run_all(mesh_rays: u64) -> Vec<StressRow> {
    let mut rows = Vec::new();
    for (name, scale, offset) in [
        ("lit scene at the origin", 1.0, 0.0),
        ("lit scene moved to 1e4", 1.0, 1e4),
        ("lit scene moved to 1e6", 1.0, 1e6),
        ("lit scene scaled by 1e-4", 1e-4, 0.0),
        ("lit scene scaled by 1e4", 1e4, 0.0),
        ("lit scene scaled 1e-4 at 1e6", 1e-4, 1e6),
    ] {
        rows.push(lit_scene_case(name, scale, offset));
    }
    // The same scene placed by each object's `transform` (scale, a rotation, a move) with the
    // camera and light mapped alike: the spheres are then reached through placements.
    for (name, scale, offset) in [
        ("lit scene by transforms", 1.0, 0.0),
        ("lit scene by transforms at 1e6", 1.0, 1e6),
        ("lit scene by transforms, 1e-4 at 1e6", 1e-4, 1e6),
        ("lit scene by transforms, 1e4", 1e4, 0.0),
    ] {
        rows.push(placed_scene_case(name, scale, offset));
    }
    rows.push(ground_sphere_case());
    rows.push(grazing_case());
    rows.push(inside_case());
    rows.push(icosphere_case(mesh_rays, false));
    rows.push(icosphere_case(mesh_rays / 4, true));
    rows.push(nested_glass_case());
    rows.push(critical_angle_case());
    rows
}
