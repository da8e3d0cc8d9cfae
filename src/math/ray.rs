use glam::DVec3;

/// A ray with a unit direction. `inv_dir` (slab tests) and the shear of the watertight
/// triangle test (`perm`, `shear`) are computed once per ray, not per primitive.
#[derive(Clone, Copy, Debug)]
pub struct Ray {
    pub origin: DVec3,
    pub dir: DVec3,
    pub inv_dir: DVec3,
    /// Axis indices (kx, ky, kz): kz the dominant axis of `dir`, (kx, ky) keep the winding.
    pub perm: [u8; 3],
    /// (Sx, Sy, Sz) = (dx/dz, dy/dz, 1/dz) in the permuted axes (Woop, Benthin & Wald 2013).
    pub shear: DVec3,
}

impl Ray {
    /// `dir` must be unit length (the caller normalises once, where the direction is made).
    #[inline]
    pub fn new(origin: DVec3, dir: DVec3) -> Self {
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
        Ray {
            origin,
            dir,
            inv_dir: dir.recip(),
            perm: [kx as u8, ky as u8, kz as u8],
            shear,
        }
    }

    /// `new` without the triangle test's frame: `perm` the identity and `shear` NaN, with
    /// which no triangle test can pass (every comparison of its edge functions and distance
    /// is false). For a scene with no triangles of its own (an instance's are met by a ray
    /// made anew in its object space), where the dominant axis, a branch on every ray's
    /// direction, and two divisions are spared.
    #[inline]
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
