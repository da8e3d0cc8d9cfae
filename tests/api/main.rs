//! HTTP integration tests: the real router on a random port, spoken to through reqwest.

mod helpers;

mod auth;
mod bad_input;
mod cache;
mod client;
mod connections;
mod explorer;
mod lifecycle;
mod limits;
mod meshes;
mod persistence;
mod reliability;
mod robustness;
mod store;
mod traces;
mod work;
