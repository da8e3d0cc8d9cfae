use glam::DVec3;

/// A ray with a unit direction. `inv_dir` (slab tests) and the shear of the watertight
/// triangle test (`perm`, `shear`) are computed once per ray, not per primitive. Laid out as
/// declared, its twelve f64 in a row: the AVX2 camera rays store them four at a time.
#[derive(Clone, Copy, Debug)]
#[repr(C)]
pub struct Ray {
    pub origin: DVec3,
    pub dir: DVec3,
    pub inv_dir: DVec3,
    /// (Sx, Sy, Sz) = (dx/dz, dy/dz, 1/dz) in the permuted axes (Woop, Benthin & Wald 2013).
    pub shear: DVec3,
    /// Axis indices (kx, ky, kz): kz the dominant axis of `dir`, (kx, ky) keep the winding.
    pub perm: [u8; 3],
}

impl Ray {
    /// `dir` must be unit length (the caller normalises once, where the direction is made).
    #[inline(always)]
    pub fn new(origin: DVec3, dir: DVec3) -> Self {
        let a = dir.abs();
        let inv_dir = dir.recip();
        // Each axis with its component and reciprocal carried along, chosen by comparisons
        // alone (no indexing by a computed axis): kz the dominant axis, (kx, ky) the next
        // two in cyclic order, swapped where dir[kz] < 0 to keep the winding.
        let (x, y, z) = ((0u8, dir.x), (1u8, dir.y), (2u8, dir.z));
        let ((kz, dz), px, py, iz) = if a.x > a.y && a.x > a.z {
            (x, y, z, inv_dir.x)
        } else if a.y > a.z {
            (y, z, x, inv_dir.y)
        } else {
            (z, x, y, inv_dir.z)
        };
        let ((kx, dx), (ky, dy)) = if dz < 0.0 { (py, px) } else { (px, py) };
        // 1/dz is inv_dir's component on kz, the same division.
        let shear = DVec3::new(dx / dz, dy / dz, iz);
        Ray {
            origin,
            dir,
            inv_dir,
            perm: [kx, ky, kz],
            shear,
        }
    }

    /// `new` without the triangle test's frame: `perm` the identity and `shear` NaN, with
    /// which no triangle test can pass (every comparison of its edge functions and distance
    /// is false). For a scene with no triangles of its own (an instance's are met by a ray
    /// made anew in its object space), where the dominant axis, a branch on every ray's
    /// direction, and two divisions are spared.
    #[inline(always)]
    pub fn without_shear(origin: DVec3, dir: DVec3) -> Self {
        Ray {
            origin,
            dir,
            inv_dir: dir.recip(),
            perm: [0, 1, 2],
            shear: DVec3::NAN,
        }
    }

    #[inline]
    pub fn at(&self, t: f64) -> DVec3 {
        self.origin + self.dir * t
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The shear frame as Woop, Benthin & Wald write it, by indexing.
    fn by_index(dir: DVec3) -> ([u8; 3], DVec3) {
        let a = dir.abs();
        let kz = if a.x > a.y && a.x > a.z {
            0
        } else if a.y > a.z {
            1
        } else {
            2
        };
        let (mut kx, mut ky) = ((kz + 1) % 3, (kz + 2) % 3);
        if dir[kz] < 0.0 {
            std::mem::swap(&mut kx, &mut ky);
        }
        let shear = DVec3::new(dir[kx] / dir[kz], dir[ky] / dir[kz], 1.0 / dir[kz]);
        ([kx as u8, ky as u8, kz as u8], shear)
    }

    #[test]
    fn the_shear_frame_is_the_indexed_one_bit_for_bit() {
        let mut dirs = Vec::new();
        // Every sign and tie among the axes, and general directions.
        for x in [-1.0, -0.5, 0.0, 0.5, 1.0] {
            for y in [-1.0, -0.5, 0.0, 0.5, 1.0] {
                for z in [-1.0, -0.5, 0.0, 0.5, 1.0] {
                    dirs.push(DVec3::new(x, y, z));
                }
            }
        }
        let mut rng = crate::math::Rng::new(7);
        for _ in 0..10_000 {
            let v = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 2.0 - 1.0;
            dirs.push(v);
        }
        for d in dirs {
            if d == DVec3::ZERO {
                continue;
            }
            let d = d.normalize();
            let r = Ray::new(DVec3::ZERO, d);
            let (perm, shear) = by_index(d);
            assert_eq!(r.perm, perm, "{d}");
            assert_eq!(
                r.shear.to_array().map(f64::to_bits),
                shear.to_array().map(f64::to_bits),
                "{d}"
            );
            assert_eq!(r.inv_dir, d.recip());
        }
    }
}
