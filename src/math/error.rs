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
    let po = p + n * d;
    // One more ulp away from the surface on every axis the normal has a part in: this
    // covers the rounding of the addition above, and a point exactly on the surface (d = 0).
    DVec3::new(
        step_towards(po.x, n.x),
        step_towards(po.y, n.y),
        step_towards(po.z, n.z),
    )
}

/// `x.next_up()` for `s > 0`, `x.next_down()` for `s < 0`, and `x` for `s` = ±0 or NaN, for
/// a finite `x` (a hit point). Without std's tests for NaN and infinity, and with selects, not
/// branches: these steps run on every axis of every secondary ray's origin, on signs no
/// predictor learns. From ±0 the least subnormal of
/// `s`'s sign; otherwise the bits one up when `x` and `s` share a sign (away from 0), one down
/// when not (±MAX steps out to ±∞, as next_up does).
#[inline(always)]
fn step_towards(x: f64, s: f64) -> f64 {
    let x0 = if x == 0.0 { 0.0f64.copysign(s) } else { x };
    let b = x0.to_bits();
    let stepped = if (b ^ s.to_bits()) >> 63 == 0 {
        b.wrapping_add(1)
    } else {
        b.wrapping_sub(1)
    };
    // False for ±0 and NaN.
    if s.abs() > 0.0 {
        f64::from_bits(stepped)
    } else {
        x
    }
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
    fn steps_towards_a_sign_are_std_s_next_up_and_next_down() {
        let want = |x: f64, s: f64| {
            if s > 0.0 {
                x.next_up()
            } else if s < 0.0 {
                x.next_down()
            } else {
                x
            }
        };
        let specials = [
            0.0,
            -0.0,
            f64::from_bits(1),
            -f64::from_bits(1),
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            f64::MAX,
            f64::MIN,
            1.0,
            -1.0,
            1e300,
            -1e-300,
        ];
        let signs = [1.0, -1.0, 0.0, -0.0, 1e-320, -3e300, f64::NAN];
        // A small xorshift: finite doubles of every exponent, and both signs.
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let random = (0..200_000).filter_map(|_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            Some(f64::from_bits(state)).filter(|x| x.is_finite())
        });
        for x in specials.into_iter().chain(random) {
            for s in signs {
                let (got, w) = (step_towards(x, s), want(x, s));
                assert_eq!(got.to_bits(), w.to_bits(), "x = {x:e}, s = {s}");
            }
        }
    }

    #[test]
    fn offset_origin_with_zero_error_still_leaves_the_surface() {
        let p = DVec3::new(0.5, 2.0, 0.0);
        let up = offset_origin(p, DVec3::ZERO, DVec3::Y, DVec3::Y);
        assert!(up.y > p.y);
    }
}
