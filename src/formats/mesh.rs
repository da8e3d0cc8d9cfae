//! What the OBJ and PLY readers produce: one triangle mesh in plain arrays, and their errors.

/// A triangle mesh read from a file. `groups` are runs of triangles by material name: triangle
/// `i` belongs to the last run whose first triangle is at most `i` (none before the first run).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MeshData {
    pub positions: Vec<[f64; 3]>,
    /// Per vertex, when the file gives a normal for every vertex a face uses.
    pub normals: Option<Vec<[f64; 3]>>,
    pub triangles: Vec<[u32; 3]>,
    pub groups: Vec<(u32, String)>,
}

/// Where a mesh file is wrong: line and column (1-based) of a text file, the byte offset of
/// a binary one.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum MeshError {
    #[error("line {line}, column {column}: {message}")]
    Text {
        line: usize,
        column: usize,
        message: String,
    },
    #[error("byte {offset}: {message}")]
    Binary { offset: usize, message: String },
    /// Over the caller's triangle limit (a scene's limits): refused while reading, before
    /// the rest is held in memory.
    #[error("{message}")]
    Limit { message: String },
}

impl MeshError {
    pub fn is_limit(&self) -> bool {
        matches!(self, MeshError::Limit { .. })
    }
}

pub(crate) fn too_many(max_triangles: usize) -> MeshError {
    MeshError::Limit {
        message: format!("the mesh has more than {max_triangles} triangles (the limit)"),
    }
}

/// Fan triangulation of a face of `n >= 3` vertices: (0, i, i + 1).
pub(crate) fn fan(face: &[u32], out: &mut Vec<[u32; 3]>) {
    for i in 1..face.len().saturating_sub(1) {
        out.push([face[0], face[i], face[i + 1]]);
    }
}

/// A normal is usable when it is finite and not zero (it is normalised when compiled).
pub(crate) fn usable_normal(n: [f64; 3]) -> bool {
    n.iter().all(|c| c.is_finite()) && n.iter().any(|&c| c != 0.0)
}
