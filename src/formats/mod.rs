//! Readers of scene files made elsewhere, into scene v1 descriptions (JSON) that `scene`
//! validates and compiles like any other: they never build runtime objects themselves.

pub mod assets;
pub mod load;
pub mod mesh;
pub mod mtl;
pub mod nff;
pub mod obj;
pub mod ply;

/// Whether a file or a request body is NFF: by its name (`.nff`) or its media type
/// (`application/x-nff`, or `text/plain`).
pub fn is_nff_media_type(content_type: &str) -> bool {
    let essence = content_type
        .split(';')
        .next()
        .unwrap_or("")
        .trim()
        .to_ascii_lowercase();
    essence == "application/x-nff" || essence == "text/plain"
}
