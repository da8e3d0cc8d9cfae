//! The renderer through its library API, in one test binary (one link instead of eleven):
//! golden images, meshes read from files, numerics, packets against single rays, shading rules, sheets, the tracer's
//! shortcuts, spectra, the stress suite, placed objects, extreme scales.

mod extremes;
mod formats;
mod golden;
mod numerics;
mod packets;
mod render;
mod shading;
mod sheets;
mod specialised;
mod spectral;
mod stress;
mod transforms;
