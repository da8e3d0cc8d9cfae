//! The pinhole camera of the contract.

use crate::math::{DVec3, Ray};

#[derive(Clone, Debug)]
pub struct Camera {
    pub eye: DVec3,
    pub width: u32,
    pub height: u32,
    /// f, a·t·r and t·u: the film spans f ± a·t·r ± t·u.
    forward: DVec3,
    right: DVec3,
    up: DVec3,
}

impl Camera {
    /// `look_at − eye` and `up` must be non-zero and not parallel (checked by the compiler).
    pub fn new(
        eye: DVec3,
        look_at: DVec3,
        up: DVec3,
        fov_y_deg: f64,
        width: u32,
        height: u32,
    ) -> Self {
        let f = (look_at - eye).normalize();
        let r = f.cross(up).normalize();
        let u = r.cross(f);
        let t = (fov_y_deg.to_radians() * 0.5).tan();
        let a = width as f64 / height as f64;
        Camera {
            eye,
            width,
            height,
            forward: f,
            right: r * (a * t),
            up: u * t,
        }
    }

    /// The primary ray through film position (px, py), y counted down from the top row.
    #[inline]
    pub fn ray(&self, px: f64, py: f64) -> Ray {
        Ray::new(self.eye, self.direction(px, py))
    }

    /// f, a·t·r and t·u: `direction`'s frame, for code that makes its rays several at once.
    pub(crate) fn frame(&self) -> [DVec3; 3] {
        [self.forward, self.right, self.up]
    }

    /// The unit direction of `ray(px, py)`.
    #[inline(always)]
    pub fn direction(&self, px: f64, py: f64) -> DVec3 {
        let sx = 2.0 * px / self.width as f64 - 1.0;
        let sy = 1.0 - 2.0 * py / self.height as f64;
        (self.forward + self.right * sx + self.up * sy).normalize()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn centre_ray_looks_at_the_target() {
        let c = Camera::new(
            DVec3::new(0.0, 2.0, -8.0),
            DVec3::new(0.0, 2.0, 0.0),
            DVec3::Y,
            40.0,
            64,
            48,
        );
        let r = c.ray(32.0, 24.0);
        assert!((r.dir - DVec3::Z).length() < 1e-15);
    }

    #[test]
    fn top_edge_is_half_the_fov_up_and_right_is_f_cross_up() {
        let c = Camera::new(DVec3::ZERO, DVec3::Z, DVec3::Y, 90.0, 100, 100);
        let top = c.ray(50.0, 0.0);
        assert!((top.dir.y - top.dir.z).abs() < 1e-12 && top.dir.y > 0.0);
        // f × up = z × y = −x: the right edge of the picture is towards −x.
        let right = c.ray(100.0, 50.0);
        assert!(right.dir.x < 0.0);
    }
}
