//! Benchmark scenes (the SPD sphereflake, a generated million-triangle mesh), their POV-Ray
//! twins, and `raytree bench`: the figures of BENCHMARKS.md.

pub mod error;
pub mod load;
pub mod metrics;
mod pov;
pub mod rays;
mod run;
mod scenes;
pub mod spd;

pub use pov::to_pov;
pub use run::{BenchOptions, run};
pub use scenes::{bumpy_sphere_mesh, sphereflake, sphereflake_count};
pub use spd::{SPD_SCENES, spd};
