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
    /// Per vertex, linear RGB in 0..1, when the file gives a colour for every vertex (a PLY's
    /// red/green/blue).
    pub colors: Option<Vec<[f64; 3]>>,
    /// The material libraries an OBJ names (`mtllib`), with the line naming each.
    pub mtllibs: Vec<(usize, String)>,
    /// Each material name an OBJ's `usemtl` gives, with the first line giving it.
    pub usemtl: Vec<(usize, String)>,
    /// What was read past (ignored attributes, non-planar faces), with its line (a PLY's
    /// header line) and what it is.
    pub warnings: Vec<(usize, String)>,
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

/// How a face of more than three vertices lies in space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum FaceShape {
    /// Planar and simple (convex or concave), or a triangle: its triangles cover it exactly.
    Planar,
    /// A vertex lies this far off the face's mean plane (relative to the face's size): it
    /// was triangulated in that plane.
    NonPlanar(f64),
    /// Its outline crosses itself (or encloses no area): what ear clipping could not cut was
    /// fanned.
    NotSimple,
}

/// Distances off the mean plane at most this share of the face's size count as planar.
const PLANAR_TOLERANCE: f64 = 1e-3;

/// Triangulation of a face of `n >= 3` vertices by ear clipping in its plane (the plane of
/// its Newell normal), keeping its winding: a convex face gives the fan (0, i, i + 1), a
/// concave one only triangles inside its outline.
pub(crate) fn triangulate(
    face: &[u32],
    point: impl Fn(u32) -> [f64; 3],
    out: &mut Vec<[u32; 3]>,
) -> FaceShape {
    if face.len() == 3 {
        out.push([face[0], face[1], face[2]]);
        return FaceShape::Planar;
    }
    let p: Vec<[f64; 3]> = face.iter().map(|&i| point(i)).collect();
    // Newell's normal: the vector area of the outline.
    let mut n = [0.0f64; 3];
    let mut centre = [0.0f64; 3];
    for (i, a) in p.iter().enumerate() {
        let b = p[(i + 1) % p.len()];
        n[0] += (a[1] - b[1]) * (a[2] + b[2]);
        n[1] += (a[2] - b[2]) * (a[0] + b[0]);
        n[2] += (a[0] - b[0]) * (a[1] + b[1]);
        for k in 0..3 {
            centre[k] += a[k] / p.len() as f64;
        }
    }
    let len = dot(n, n).sqrt();
    if len == 0.0 || !len.is_finite() {
        fan(face, out);
        return FaceShape::NotSimple;
    }
    let n = n.map(|c| c / len);
    let size = p
        .iter()
        .map(|a| dot(sub(*a, centre), sub(*a, centre)).sqrt())
        .fold(0.0, f64::max);
    let off = p
        .iter()
        .map(|a| dot(sub(*a, centre), n).abs())
        .fold(0.0, f64::max);
    // A basis (u, v) of the plane with u × v = n: the outline runs counter-clockwise in it.
    let helper = if n[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let u = unit(cross(helper, n));
    let v = cross(n, u);
    let q: Vec<[f64; 2]> = p
        .iter()
        .map(|a| {
            let d = sub(*a, centre);
            [dot(d, u), dot(d, v)]
        })
        .collect();
    let simple = clip_ears(face, &q, out);
    if !simple {
        FaceShape::NotSimple
    } else if off > PLANAR_TOLERANCE * size {
        FaceShape::NonPlanar(off / size)
    } else {
        FaceShape::Planar
    }
}

/// Ear clipping of a counter-clockwise outline `q` (in 2-D) of the vertices `face`. Returns
/// false where no ear was left to cut before the end (the rest is then fanned).
fn clip_ears(face: &[u32], q: &[[f64; 2]], out: &mut Vec<[u32; 3]>) -> bool {
    let mut left: Vec<usize> = (0..face.len()).collect();
    // Scale of the outline, for what counts as a turn rather than a straight on.
    let scale = q
        .iter()
        .map(|a| a[0].abs().max(a[1].abs()))
        .fold(0.0, f64::max);
    let eps = 1e-12 * scale * scale;
    let mut i = 1;
    let mut tried = 0;
    while left.len() > 3 {
        let m = left.len();
        let (a, b, c) = (left[(i + m - 1) % m], left[i % m], left[(i + 1) % m]);
        let ear = turn(q[a], q[b], q[c]) > eps
            && !left
                .iter()
                .any(|&k| k != a && k != b && k != c && inside(q[k], q[a], q[b], q[c]));
        if ear {
            out.push([face[a], face[b], face[c]]);
            left.remove(i % m);
            i %= left.len();
            tried = 0;
        } else {
            i = (i + 1) % m;
            tried += 1;
            if tried >= m {
                let rest: Vec<u32> = left.iter().map(|&k| face[k]).collect();
                fan(&rest, out);
                return false;
            }
        }
    }
    out.push([face[left[0]], face[left[1]], face[left[2]]]);
    true
}

/// Twice the signed area of (a, b, c): > 0 for a left turn.
fn turn(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// Whether `p` lies inside or on the counter-clockwise triangle (a, b, c).
fn inside(p: [f64; 2], a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> bool {
    turn(a, b, p) >= 0.0 && turn(b, c, p) >= 0.0 && turn(c, a, p) >= 0.0
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn unit(a: [f64; 3]) -> [f64; 3] {
    let l = dot(a, a).sqrt();
    a.map(|c| c / l)
}

/// A normal is usable when it is finite and not zero (it is normalised when compiled).
pub(crate) fn usable_normal(n: [f64; 3]) -> bool {
    n.iter().all(|c| c.is_finite()) && n.iter().any(|&c| c != 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(pts: &[[f64; 3]]) -> (Vec<[u32; 3]>, FaceShape) {
        let face: Vec<u32> = (0..pts.len() as u32).collect();
        let mut out = Vec::new();
        let shape = triangulate(&face, |i| pts[i as usize], &mut out);
        (out, shape)
    }

    fn area(pts: &[[f64; 3]], t: [u32; 3]) -> f64 {
        let [a, b, c] = t.map(|i| pts[i as usize]);
        dot(cross(sub(b, a), sub(c, a)), [0.0, 0.0, 1.0]) / 2.0
    }

    #[test]
    fn a_convex_face_is_its_fan() {
        let quad = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
        ];
        assert_eq!(run(&quad), (vec![[0, 1, 2], [0, 2, 3]], FaceShape::Planar));
    }

    #[test]
    fn an_l_shaped_face_is_cut_into_triangles_inside_the_l_only() {
        // The L: a 2x2 square without its top right quarter.
        // It starts at (2, 1), beside the notch: the fan from there would cover it.
        let l = [
            [2.0, 1.0, 0.0],
            [1.0, 1.0, 0.0],
            [1.0, 2.0, 0.0],
            [0.0, 2.0, 0.0],
            [0.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
        ];
        let (tris, shape) = run(&l);
        assert_eq!(shape, FaceShape::Planar);
        assert_eq!(tris.len(), 4);
        // Every triangle keeps the winding, and together they cover the L's area (3) exactly.
        assert!(tris.iter().all(|&t| area(&l, t) > 0.0), "{tris:?}");
        let total: f64 = tris.iter().map(|&t| area(&l, t)).sum();
        assert!((total - 3.0).abs() < 1e-12, "{total}");
        // None covers the notch's centre (1.5, 1.5).
        for t in tris {
            let [a, b, c] = t.map(|i| [l[i as usize][0], l[i as usize][1]]);
            assert!(!inside([1.5, 1.5], a, b, c), "{t:?}");
        }
    }

    #[test]
    fn a_concave_face_facing_the_other_way_keeps_its_winding() {
        let l: Vec<[f64; 3]> = [
            [0.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [2.0, 1.0, 0.0],
            [1.0, 1.0, 0.0],
            [1.0, 2.0, 0.0],
            [0.0, 2.0, 0.0],
        ]
        .into_iter()
        .rev()
        .collect();
        let (tris, shape) = run(&l);
        assert_eq!(shape, FaceShape::Planar);
        let total: f64 = tris.iter().map(|&t| area(&l, t)).sum();
        assert!((total + 3.0).abs() < 1e-12, "{total}");
        assert!(tris.iter().all(|&t| area(&l, t) < 0.0));
    }

    #[test]
    fn a_warped_face_is_said_to_be_non_planar_and_a_crossed_one_not_simple() {
        let warped = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.3],
            [0.0, 1.0, 0.0],
        ];
        let (tris, shape) = run(&warped);
        assert_eq!(tris.len(), 2);
        assert!(
            matches!(shape, FaceShape::NonPlanar(d) if d > 0.05),
            "{shape:?}"
        );
        let bow = [
            [0.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
        ];
        let (tris, shape) = run(&bow);
        assert_eq!(tris.len(), 2);
        assert_eq!(shape, FaceShape::NotSimple);
    }
}
