//! A progressive sample pattern: the 2D Sobol (0,2)-sequence in base 2 with a nested uniform
//! (Owen) scramble per pixel.
//!
//! Every prefix of 2^m points is a (0,m,2)-net: each box [a/2^i, (a+1)/2^i) × [b/2^j,
//! (b+1)/2^j) with i + j = m holds exactly one point. So the first 4 points are one per
//! quadrant, the first 16 stratify a 4×4 grid and its rows and columns at once, and a pixel
//! that stops after any number of samples has taken the best-spread prefix of the pattern it
//! would have gone on with. The scramble keeps that structure and makes each point uniform
//! over the pixel, so the plain mean of any prefix is an unbiased estimate of the pixel.

use super::sampling::{GOLDEN, mix};

/// One pixel's scrambled sequence.
#[derive(Clone, Copy, Debug)]
pub struct Progressive {
    seeds: [u64; 2],
    /// Digits scrambled through the tree; below them every point's digits are zero, and the
    /// scramble there is a random fill chosen by the node the point is in.
    depth: u32,
}

/// Decorrelates this pattern from the pixel's other random choices.
const SEQUENCE_SEED: u64 = 0x50B0_1F1E_5EED_0003;

/// Direction numbers of the Sobol sequence's second dimension (primitive polynomial x + 1):
/// v₀ = 1/2 and v_k = v_{k−1} ⊕ v_{k−1}/2, the rows of Pascal's triangle mod 2.
const DIRECTIONS: [u32; 32] = {
    let mut v = [0u32; 32];
    v[0] = 1 << 31;
    let mut k = 1;
    while k < 32 {
        v[k] = v[k - 1] ^ (v[k - 1] >> 1);
        k += 1;
    }
    v
};

impl Progressive {
    /// The sequence of pixel (x, y) for at most `n` points (n ≥ 1).
    pub fn for_pixel(seed: u64, x: u32, y: u32, n: u32) -> Self {
        let mut r = super::Rng::for_pixel(seed ^ SEQUENCE_SEED, x, y);
        Progressive {
            seeds: [r.next_u64(), r.next_u64()],
            depth: u32::BITS - n.saturating_sub(1).leading_zeros(),
        }
    }

    /// Point `i` (`i < n`), in [0, 1)² of the pixel.
    #[inline]
    pub fn point(&self, i: u32) -> [f64; 2] {
        let mut y = 0u32;
        let mut bits = i;
        while bits != 0 {
            y ^= DIRECTIONS[bits.trailing_zeros() as usize];
            bits &= bits - 1;
        }
        [self.scramble(i.reverse_bits(), 0), self.scramble(y, 1)]
    }

    /// Owen's scramble of the binary fraction `v`/2³²: each digit is flipped by a coin drawn
    /// for the subtree the digits above it name, so points in different subtrees stay in
    /// different subtrees and the net property holds.
    #[inline]
    fn scramble(&self, v: u32, dim: usize) -> f64 {
        let seed = self.seeds[dim];
        let mut out = 0u64;
        for d in 0..self.depth {
            // The node at depth d: a leading 1 then the d digits above this one.
            let node = (1u64 << d) | (v as u64) >> (32 - d);
            let digit = (v >> (31 - d)) & 1;
            out = out << 1 | (digit as u64 ^ (mix(seed ^ node.wrapping_mul(GOLDEN)) & 1));
        }
        // The remaining digits of the first 2^depth points are all zero: their scramble is
        // one random fill per node at this depth.
        let node = (1u64 << self.depth) | (v as u64) >> (32 - self.depth);
        let fill = mix(seed ^ node.wrapping_mul(GOLDEN)) >> (11 + self.depth);
        ((out << (53 - self.depth)) | fill) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every elementary box of area 2^-m holds exactly one of the first 2^m points.
    fn is_net(points: &[[f64; 2]], m: u32) -> bool {
        (0..=m).all(|i| {
            let (nx, ny) = (1u32 << i, 1u32 << (m - i));
            let mut seen = vec![false; 1 << m];
            points.iter().all(|p| {
                let (a, b) = ((p[0] * nx as f64) as u32, (p[1] * ny as f64) as u32);
                let k = (b * nx + a) as usize;
                !std::mem::replace(&mut seen[k], true)
            })
        })
    }

    #[test]
    fn every_power_of_two_prefix_is_a_net() {
        for (seed, x, y) in [(0, 0, 0), (7, 3, 4), (u64::MAX, 639, 479)] {
            for n in [4u32, 16, 25, 64, 4096] {
                let s = Progressive::for_pixel(seed, x, y, n);
                let points: Vec<_> = (0..n).map(|i| s.point(i)).collect();
                assert!(points.iter().flatten().all(|&c| (0.0..1.0).contains(&c)));
                let mut m = 0;
                while 1u32 << m <= n {
                    assert!(is_net(&points[..1 << m], m), "{n} points, prefix 2^{m}");
                    m += 1;
                }
            }
        }
    }

    #[test]
    fn unscrambled_digits_follow_sobol() {
        // With the scramble's coins all heads-down the points are Sobol's: check the
        // directions against the sequence's known start (0, 0), (1/2, 1/2), (1/4, 3/4), (3/4, 1/4).
        let y: Vec<u32> = (0..4u32)
            .map(|i| {
                (0..32)
                    .filter(|k| i >> k & 1 == 1)
                    .fold(0, |a, k| a ^ DIRECTIONS[k])
            })
            .collect();
        assert_eq!(y, vec![0, 1 << 31, 3 << 30, 1 << 30]);
        let x: Vec<u32> = (0..4u32).map(u32::reverse_bits).collect();
        assert_eq!(x, vec![0, 1 << 31, 1 << 30, 3 << 30]);
    }

    #[test]
    fn the_pixel_and_seed_choose_the_scramble() {
        let p = |seed, x, y| Progressive::for_pixel(seed, x, y, 16).point(5);
        assert_eq!(p(1, 2, 3), p(1, 2, 3));
        assert_ne!(p(1, 2, 3), p(2, 2, 3));
        assert_ne!(p(1, 2, 3), p(1, 3, 2));
    }

    #[test]
    fn each_point_is_uniform_over_the_pixel() {
        // Point 3 over many pixels: its mean and its spread over quadrants are those of a
        // uniform point, as the unbiased mean of a prefix needs.
        let n = 4096u32;
        let mut quadrants = [0u32; 4];
        let mut sum = [0.0; 2];
        for x in 0..n {
            let p = Progressive::for_pixel(9, x, 1, 25).point(3);
            sum[0] += p[0];
            sum[1] += p[1];
            quadrants[(p[0] >= 0.5) as usize + 2 * (p[1] >= 0.5) as usize] += 1;
        }
        for s in sum {
            // The mean of 4096 uniforms has a standard deviation of 0.0045: 4.5 of those.
            assert!((s / n as f64 - 0.5).abs() < 0.02, "{s}");
        }
        for q in quadrants {
            assert!((q as i64 - 1024).abs() < 160, "{quadrants:?}");
        }
    }
}
