//! The renderer through its library API, in one test binary (one link instead of eleven):
//! golden images, numerics, packets against single rays, shading rules, sheets, the tracer's
//! shortcuts, spectra, the stress suite, placed objects, extreme scales.

mod extremes;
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
