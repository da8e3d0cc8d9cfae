//! Triangle meshes: triangles in a canonical order, their vertices numbered in the order the
//! tree's leaves read them, smooth meshes' normals.

use super::*;

/// A triangle of a mesh: vertex indices into `Geometry::positions`, in a canonical order
/// (see `Tri::new`), so that a triangle's hits and normal do not depend on how it was wound.
/// `Geometry` keeps the vertex indices (all an intersection test reads) apart from the rest.
#[derive(Clone, Copy, Debug)]
pub struct Tri {
    pub v: [u32; 3],
    pub info: TriInfo,
}

/// What a triangle's hit needs beyond its vertices.
#[derive(Clone, Copy, Debug)]
pub struct TriInfo {
    pub object: u32,
    /// Index within its mesh (the ray tree's `primitive`) in the low 31 bits; the top bit
    /// says the outward normal is the reverse of `v`'s right-hand normal.
    index_and_flip: u32,
}

pub(super) const FLIP_BIT: u32 = 1 << 31;

impl Tri {
    /// The triangle `v` (indices into `positions`), number `index` of its mesh, stored with
    /// its vertices sorted by position: its two windings, and the three rotations of each,
    /// become the same three vertices in the same order (so the intersector computes the
    /// very same sums), the winding kept as a flip of the normal.
    pub fn new(v: [u32; 3], positions: &[DVec3], object: u32, index: u32) -> Tri {
        let before = |a: u32, b: u32| {
            let (pa, pb) = (positions[a as usize], positions[b as usize]);
            pa.x.total_cmp(&pb.x)
                .then(pa.y.total_cmp(&pb.y))
                .then(pa.z.total_cmp(&pb.z))
                .then(a.cmp(&b))
                .is_gt()
        };
        let mut s = v;
        let mut odd = false;
        for (i, j) in [(0, 1), (1, 2), (0, 1)] {
            if before(s[i], s[j]) {
                s.swap(i, j);
                odd = !odd;
            }
        }
        debug_assert!(index < FLIP_BIT);
        Tri {
            v: s,
            info: TriInfo {
                object,
                index_and_flip: index | if odd { FLIP_BIT } else { 0 },
            },
        }
    }

    /// The same triangle wound the other way.
    pub fn reversed(mut self) -> Tri {
        self.info.index_and_flip ^= FLIP_BIT;
        self
    }
}

impl TriInfo {
    /// Index within its mesh.
    #[inline]
    pub fn index(&self) -> u32 {
        self.index_and_flip & !FLIP_BIT
    }

    /// Whether the outward (wound) normal is −(v1 − v0) × (v2 − v0).
    #[inline]
    pub fn flipped(&self) -> bool {
        self.index_and_flip & FLIP_BIT != 0
    }
}

/// Where a smooth mesh's normals are: vertex k's normal is `normals[k − vertex_base + normal_base]`.
#[derive(Clone, Copy, Debug)]
pub struct SmoothMesh {
    pub vertex_base: u32,
    pub normal_base: u32,
}

impl Geometry {
    pub fn set_vertex_owner(&mut self, object: u32, owner: u32) {
        let o = object as usize;
        if self.vertex_owner.len() <= o {
            let n = self.vertex_owner.len() as u32;
            self.vertex_owner.extend(n..=object);
        }
        self.vertex_owner[o] = owner;
    }

    #[inline]
    pub(super) fn owner(&self, object: u32) -> usize {
        self.vertex_owner
            .get(object as usize)
            .map_or(object, |&o| o) as usize
    }

    /// Number each mesh's vertices in the order its triangles (now in slot order) first use
    /// them, within the mesh's own range of `positions` (and of `normals`, for a smooth one):
    /// the vertices a leaf's triangles read, and the next leaves', are then neighbours.
    pub(super) fn renumber_vertices(&mut self) {
        let n = self.positions.len();
        if n == 0 {
            return;
        }
        // Each object's range of vertex indices.
        let objects = self
            .tri_info
            .iter()
            .map(|t| self.owner(t.object) + 1)
            .max()
            .unwrap_or(0);
        let mut range = vec![(u32::MAX, 0u32); objects];
        for (v, t) in self.tris.iter().zip(&self.tri_info) {
            let r = &mut range[self.owner(t.object)];
            for &k in v {
                r.0 = r.0.min(k);
                r.1 = r.1.max(k);
            }
        }
        const NONE: u32 = u32::MAX;
        let mut new_of = vec![NONE; n];
        let mut next: Vec<u32> = range.iter().map(|r| r.0).collect();
        for (v, t) in self.tris.iter().zip(&self.tri_info) {
            for &k in v {
                if new_of[k as usize] == NONE {
                    let c = &mut next[self.owner(t.object)];
                    new_of[k as usize] = *c;
                    *c += 1;
                }
            }
        }
        // Vertices no triangle uses keep the rest of their mesh's range, in their order.
        for (o, &(lo, hi)) in range.iter().enumerate() {
            if lo == u32::MAX {
                continue;
            }
            for k in lo..=hi {
                if new_of[k as usize] == NONE {
                    new_of[k as usize] = next[o];
                    next[o] += 1;
                }
            }
        }
        for (k, v) in new_of.iter_mut().enumerate() {
            if *v == NONE {
                *v = k as u32;
            }
        }
        let mut positions = vec![DVec3::ZERO; n];
        for (k, &p) in self.positions.iter().enumerate() {
            positions[new_of[k] as usize] = p;
        }
        self.positions = positions;
        renumber_runs(&mut self.normals, &self.smooth, &range, &new_of);
        renumber_runs(&mut self.colors, &self.colored, &range, &new_of);
        for v in &mut self.tris {
            *v = v.map(|k| new_of[k as usize]);
        }
    }

    /// Triangle `i`'s colour at barycentrics `uv`, where its mesh has vertex colours.
    #[inline]
    pub(crate) fn vertex_color(&self, i: usize, uv: [f64; 2]) -> Option<Rgb> {
        let (t, idx) = (self.tri_info.get(i)?, self.tris[i]);
        let m = self.colored.get(t.object as usize).copied().flatten()?;
        let [a, b, c] = idx.map(|k| self.colors[(k - m.vertex_base + m.normal_base) as usize]);
        let b0 = 1.0 - uv[0] - uv[1];
        Some(a * b0 + b * uv[0] + c * uv[1])
    }

    #[inline]
    pub fn tri_vertices(&self, i: usize) -> [DVec3; 3] {
        self.tris[i].map(|k| self.positions[k as usize])
    }

    /// Triangle `i`'s vertex normals, where its mesh has them.
    #[inline(always)]
    pub(super) fn vertex_normals(&self, i: usize) -> Option<[DVec3; 3]> {
        let (t, idx) = (&self.tri_info[i], self.tris[i]);
        let m = self.smooth.get(t.object as usize).copied().flatten()?;
        Some(idx.map(|k| self.normals[(k - m.vertex_base + m.normal_base) as usize]))
    }

    /// Triangle `i`'s surface at barycentrics `uv` with its geometric normal alone.
    #[inline]
    pub(super) fn flat_triangle_surface(&self, i: usize, uv: [f64; 2]) -> Surface {
        triangle_surface(self.tri_vertices(i), uv, None, self.tri_info[i].flipped())
    }
}

/// Per-vertex data kept in runs, one a mesh (`runs[object]`: where its run starts), moved
/// with its vertices' new numbers `new_of` within each object's `range`.
fn renumber_runs<T: Copy>(
    data: &mut Vec<T>,
    runs: &[Option<SmoothMesh>],
    range: &[(u32, u32)],
    new_of: &[u32],
) {
    if data.is_empty() {
        return;
    }
    let mut out = data.clone();
    for (object, m) in runs.iter().enumerate() {
        let (Some(m), Some(&(lo, hi))) = (m, range.get(object)) else {
            continue;
        };
        if lo == u32::MAX {
            continue;
        }
        for k in lo..=hi {
            let from = (k - m.vertex_base + m.normal_base) as usize;
            let to = (new_of[k as usize] - m.vertex_base + m.normal_base) as usize;
            out[to] = data[from];
        }
    }
    *data = out;
}

/// A smooth triangle's outward geometric normal `n` and shading normal from its unit vertex
/// normals `nv` at barycentrics `uv` (`triangle_surface`'s rule): the interpolated normal
/// made unit, the geometric one turned to its side; where the interpolation vanishes, the
/// geometric normal for both.
#[inline]
pub(super) fn smooth_normals(n: DVec3, nv: [DVec3; 3], uv: [f64; 2]) -> (DVec3, DVec3) {
    let b0 = 1.0 - uv[0] - uv[1];
    let ns = (nv[0] * b0 + nv[1] * uv[0] + nv[2] * uv[1]).normalize_or_zero();
    if ns == DVec3::ZERO {
        (n, n)
    } else if ns.dot(n) < 0.0 {
        (-n, ns)
    } else {
        (n, ns)
    }
}
