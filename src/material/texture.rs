use crate::math::{DVec3, Rgb, gamma, offset_origin};

/// A 3-D checkerboard: `colors[k]`, k the parity of ⌊x/s⌋ + ⌊y/s⌋ + ⌊z/s⌋.
#[derive(Clone, Copy, Debug)]
pub struct Checker {
    pub size: f64,
    pub colors: [Rgb; 2],
}

impl Checker {
    /// The colour at the hit point `p` (true surface within `p_err` of it, per axis), read just
    /// inside the surface, against the unit normal `outward`: a plane lying on a cell boundary
    /// then reads one cell consistently instead of flickering between two.
    ///
    /// The nudge is made in cell coordinates q = p / size, after the division: a point nudged
    /// before it by one ulp at 0 (5e-324) would divide back to 0 for any size >= 2 and land
    /// in the cell above again.
    #[inline]
    pub fn at(&self, p: DVec3, p_err: DVec3, outward: DVec3) -> Rgb {
        // p / size as the contract writes it (a reciprocal would move a boundary by an ulp).
        let q = p / self.size;
        // Where the true surface is in q: p_err / size (itself rounded: one more γ₁), plus
        // the rounding of q's own division (γ₁·|q|).
        let q_err = p_err / self.size * (1.0 + gamma(1)) + q.abs() * gamma(1);
        let c = offset_origin(q, q_err, outward, -outward);
        let k = floor_i64(c.x)
            .wrapping_add(floor_i64(c.y))
            .wrapping_add(floor_i64(c.z));
        self.colors[(k & 1) as usize]
    }
}

/// `x.floor() as i64`, without calling `floor` (a library call on x86-64 without SSE4.1, three
/// per checker lookup): truncate, and step down once where that rounded up (a negative
/// non-integer). Saturating as the cast is: the step from i64::MIN, for x below −2⁶³, stays
/// there; from x ≥ 2⁶³ none is taken (its truncation, 2⁶³ as a double, is not above it); NaN
/// gives 0 both ways.
#[inline]
fn floor_i64(x: f64) -> i64 {
    let t = x as i64;
    t.saturating_sub((x < t as f64) as i64)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn checker(size: f64) -> Checker {
        Checker {
            size,
            colors: [Rgb::BLACK, Rgb::WHITE],
        }
    }

    #[test]
    fn floor_i64_is_floor_then_cast() {
        let mut rng = crate::math::Rng::for_pixel(11, 12, 13);
        let edges = [
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.0,
            -1.0,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            4503599627370495.5,
            -4503599627370495.5,
            9007199254740993.0,
            2f64.powi(63),
            -2f64.powi(63),
            9.3e18,
            -9.3e18,
            f64::MAX,
            f64::MIN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ];
        let random = (0..200_000).map(|i| match i % 2 {
            0 => f64::from_bits(rng.next_u64()),
            _ => (rng.next_f64() - 0.5) * 10f64.powi(rng.below(40) as i32 - 20),
        });
        for x in edges.into_iter().chain(random) {
            assert_eq!(floor_i64(x), x.floor() as i64, "{x:e}");
            for y in [x.next_up(), x.next_down()] {
                assert_eq!(floor_i64(y), y.floor() as i64, "{y:e}");
            }
        }
    }

    #[test]
    fn neighbouring_cells_alternate() {
        let ch = checker(1.0);
        let at = |x, y, z| ch.at(DVec3::new(x, y, z), DVec3::ZERO, DVec3::Y);
        assert_eq!(at(0.5, -0.5, 0.5), Rgb::WHITE);
        assert_eq!(at(1.5, -0.5, 0.5), Rgb::BLACK);
        assert_eq!(at(-0.5, -0.5, 0.5), Rgb::BLACK);
    }

    #[test]
    fn cells_are_counted_by_division() {
        // 0.3 · (1 / 0.1) rounds to 3 and lands in cell 3; 0.3 / 0.1 is 2.9999999999999996.
        assert_eq!((0.3f64 / 0.1).floor(), 2.0);
        let ch = checker(0.1);
        assert_eq!(
            ch.at(DVec3::new(0.3, 0.05, 0.05), DVec3::ZERO, DVec3::Y),
            Rgb::BLACK
        );
    }

    #[test]
    fn a_point_on_a_cell_boundary_reads_the_cell_behind_its_normal_at_every_size() {
        for size in [0.5, 1.0, 2.0, 3.0, 1e3, 1e-3, 1e300, 1e-300] {
            let ch = checker(size);
            for k in [-3.0, 0.0, 2.0] {
                // The boundary y = k·size, exactly representable for these k.
                let y = k * size;
                let p = DVec3::new(0.25 * size, y, 0.25 * size);
                for err in [0.0, y.abs() * 1e-15] {
                    let up = ch.at(p, DVec3::splat(err), DVec3::Y);
                    let down = ch.at(p, DVec3::splat(err), -DVec3::Y);
                    // Behind +y is cell k − 1, behind −y cell k.
                    let want_up = if (k as i64 - 1) & 1 == 0 {
                        Rgb::BLACK
                    } else {
                        Rgb::WHITE
                    };
                    assert_eq!(up, want_up, "size {size}, y {y}, err {err}");
                    assert_ne!(up, down, "size {size}, y {y}, err {err}");
                }
            }
        }
    }
}
