use crate::math::{DVec3, Rgb};

/// A 3-D checkerboard: `colors[k]`, k the parity of ⌊x/s⌋ + ⌊y/s⌋ + ⌊z/s⌋.
#[derive(Clone, Copy, Debug)]
pub struct Checker {
    pub size: f64,
    pub colors: [Rgb; 2],
}

impl Checker {
    /// `p` must already be nudged inside the surface (see the tracer), so a plane lying on a
    /// cell boundary reads one cell consistently instead of flickering between two.
    #[inline]
    pub fn at(&self, p: DVec3) -> Rgb {
        // p / size as the contract writes it: a reciprocal would move a cell boundary by an ulp.
        let c = (p / self.size).floor();
        let k = (c.x as i64)
            .wrapping_add(c.y as i64)
            .wrapping_add(c.z as i64);
        self.colors[(k & 1) as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn neighbouring_cells_alternate() {
        let ch = Checker {
            size: 1.0,
            colors: [Rgb::BLACK, Rgb::WHITE],
        };
        assert_eq!(ch.at(DVec3::new(0.5, -0.5, 0.5)), Rgb::WHITE);
        assert_eq!(ch.at(DVec3::new(1.5, -0.5, 0.5)), Rgb::BLACK);
        assert_eq!(ch.at(DVec3::new(-0.5, -0.5, 0.5)), Rgb::BLACK);
    }

    #[test]
    fn cells_are_counted_by_division() {
        // 0.3 · (1 / 0.1) rounds to 3 and lands in cell 3; 0.3 / 0.1 is 2.9999999999999996.
        let ch = Checker {
            size: 0.1,
            colors: [Rgb::BLACK, Rgb::WHITE],
        };
        assert_eq!((0.3f64 / 0.1).floor(), 2.0);
        assert_eq!(ch.at(DVec3::new(0.3, 0.05, 0.05)), Rgb::BLACK);
    }
}
