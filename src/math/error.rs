//! Floating-point error bounds (Higham's γₙ, as used by pbrt) and robust ray spawning.

use glam::DVec3;

/// Unit roundoff of f64 round-to-nearest: 2⁻⁵³.
pub const UNIT_ROUNDOFF: f64 = f64::EPSILON * 0.5;

/// γₙ = n·u / (1 − n·u): a bound on the relative error of n chained f64 operations.
#[inline]
pub const fn gamma(n: u32) -> f64 {
    let nu = n as f64 * UNIT_ROUNDOFF;
    nu / (1.0 - nu)
}

/// Move a hit point off its surface along the normal `n` (unit, on the side the new ray
/// leaves towards) by the projection of the point's error box `p_err` onto the normal.
/// The true surface lies inside the box around `p`, so any point further than
/// `dot(|n|, p_err)` along `n` is strictly on the leaving side; the result is then rounded
/// away from the surface by one ulp per component so that the rounding of `p + offset`
/// itself cannot bring it back (pbrt-v4's `OffsetRayOrigin`).
#[inline]
pub fn offset_origin(p: DVec3, p_err: DVec3, n: DVec3, dir: DVec3) -> DVec3 {
    let d = n.abs().dot(p_err);
    let n = if dir.dot(n) < 0.0 { -n } else { n };
    let mut po = p + n * d;
    // One more ulp away from the surface on every axis the normal has a part in: this
    // covers the rounding of the addition above, and a point exactly on the surface (d = 0).
    for i in 0..3 {
        if n[i] > 0.0 {
            po[i] = po[i].next_up();
        } else if n[i] < 0.0 {
            po[i] = po[i].next_down();
        }
    }
    po
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gamma_grows_with_operation_count() {
        assert!(gamma(1) > UNIT_ROUNDOFF && gamma(1) < 1.01 * UNIT_ROUNDOFF);
        assert!(gamma(5) > gamma(3));
    }

    #[test]
    fn offset_origin_moves_to_the_side_of_the_direction() {
        let p = DVec3::new(1e6, 0.0, 1e6);
        let err = DVec3::splat(1e-9);
        let n = DVec3::Y;
        let up = offset_origin(p, err, n, DVec3::new(0.0, 1.0, 1.0));
        let down = offset_origin(p, err, n, DVec3::new(0.0, -1.0, 1.0));
        assert!(up.y > 1e-9 && down.y < -1e-9);
        assert_eq!(up.x, p.x);
    }

    #[test]
    fn offset_origin_with_zero_error_still_leaves_the_surface() {
        let p = DVec3::new(0.5, 2.0, 0.0);
        let up = offset_origin(p, DVec3::ZERO, DVec3::Y, DVec3::Y);
        assert!(up.y > p.y);
    }
}
