//! Deterministic sample patterns: every pixel seeds its own generator from (seed, x, y), so a
//! pixel's samples never depend on which thread renders it or in what order.

use super::Progressive;

/// SplitMix64's increment: 2⁶⁴ / golden ratio, odd, so that consecutive inputs spread over
/// all bits.
pub(super) const GOLDEN: u64 = 0x9E37_79B9_7F4A_7C15;

/// SplitMix64's finaliser: a bijective mix of 64 bits.
#[inline]
pub(super) fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// SplitMix64: tiny, fast, and good enough to jitter samples (passes BigCrush as a stream).
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    /// The stream that starts from `seed`.
    pub fn new(seed: u64) -> Self {
        Rng(seed)
    }
    pub fn for_pixel(seed: u64, x: u32, y: u32) -> Self {
        let mut r = Rng(seed ^ GOLDEN);
        let a = r.next_u64();
        let mut r = Rng(a ^ ((x as u64) << 32 | y as u64).wrapping_mul(0xD1B5_4A32_D192_ED03));
        r.next_u64();
        r
    }
    /// A generator for one sample at film position (px, py): what a sample draws beyond its
    /// position (its wavelengths) depends only on the seed and where the sample is.
    pub fn for_sample(seed: u64, px: f64, py: f64) -> Self {
        let mut r = Rng(seed ^ GOLDEN.rotate_left(17));
        let a = r.next_u64();
        let mut r = Rng(a ^ mix(px.to_bits()) ^ mix(py.to_bits()).rotate_left(32));
        r.next_u64();
        r
    }
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(GOLDEN);
        mix(self.0)
    }
    /// Uniform in [0, 1) with 53 random bits.
    #[inline]
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
    /// Uniform integer in [0, n).
    #[inline]
    pub fn below(&mut self, n: u32) -> u32 {
        (((self.next_u64() >> 32) * n as u64) >> 32) as u32
    }
}

/// How the samples of one pixel are placed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SamplePattern {
    /// One sample at the pixel centre.
    Centre,
    /// The first n points (n a power of two) of the pixel's scrambled (0,2)-sequence: a net,
    /// stratified like the k×k grid when n = k² and like n-rooks, and in every other box of
    /// area 1/n as well (see `Progressive`).
    Net(u32),
    /// k×k jittered grid (n a perfect square, not a power of two).
    Grid(u32),
    /// n-rooks (Latin hypercube): one sample per row and per column stratum of an n×n grid.
    Rooks(u32),
}

impl SamplePattern {
    pub fn for_count(n: u32) -> Self {
        let k = (n as f64).sqrt().round() as u32;
        match n {
            0 | 1 => SamplePattern::Centre,
            _ if n.is_power_of_two() => SamplePattern::Net(n),
            _ if k * k == n => SamplePattern::Grid(k),
            _ => SamplePattern::Rooks(n),
        }
    }
    pub fn count(self) -> u32 {
        match self {
            SamplePattern::Centre => 1,
            SamplePattern::Net(n) => n,
            SamplePattern::Grid(k) => k * k,
            SamplePattern::Rooks(n) => n,
        }
    }
}

/// Calls `f(px, py)` with the film position of every sample of pixel (x, y), in a fixed order.
/// `scratch` holds the row permutation of the n-rooks pattern and is reused between pixels.
#[inline]
pub fn pixel_samples(
    pattern: SamplePattern,
    seed: u64,
    x: u32,
    y: u32,
    scratch: &mut Vec<u32>,
    mut f: impl FnMut(f64, f64),
) {
    let (fx, fy) = (x as f64, y as f64);
    match pattern {
        SamplePattern::Centre => f(fx + 0.5, fy + 0.5),
        SamplePattern::Net(n) => {
            let sequence = Progressive::for_pixel(seed, x, y, n);
            for i in 0..n {
                let [u, v] = sequence.point(i);
                f(fx + u, fy + v);
            }
        }
        SamplePattern::Grid(k) => {
            let mut rng = Rng::for_pixel(seed, x, y);
            let inv = 1.0 / k as f64;
            for j in 0..k {
                for i in 0..k {
                    let sx = (i as f64 + rng.next_f64()) * inv;
                    let sy = (j as f64 + rng.next_f64()) * inv;
                    f(fx + sx, fy + sy);
                }
            }
        }
        SamplePattern::Rooks(n) => {
            let mut rng = Rng::for_pixel(seed, x, y);
            scratch.clear();
            scratch.extend(0..n);
            for i in (1..n).rev() {
                let j = rng.below(i + 1);
                scratch.swap(i as usize, j as usize);
            }
            let inv = 1.0 / n as f64;
            for i in 0..n {
                let sx = (i as f64 + rng.next_f64()) * inv;
                let sy = (scratch[i as usize] as f64 + rng.next_f64()) * inv;
                f(fx + sx, fy + sy);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn collect(n: u32) -> Vec<(f64, f64)> {
        let mut v = Vec::new();
        pixel_samples(
            SamplePattern::for_count(n),
            7,
            3,
            4,
            &mut Vec::new(),
            |a, b| v.push((a, b)),
        );
        v
    }

    #[test]
    fn one_sample_is_the_pixel_centre() {
        assert_eq!(collect(1), vec![(3.5, 4.5)]);
    }

    /// Which of the `nx` × `ny` cells of pixel (3, 4) each sample is in, sorted.
    fn cells(s: &[(f64, f64)], nx: u32, ny: u32) -> Vec<u32> {
        let mut c: Vec<u32> = s
            .iter()
            .map(|(px, py)| {
                let (i, j) = ((px - 3.0) * nx as f64, (py - 4.0) * ny as f64);
                j.floor() as u32 * nx + i.floor() as u32
            })
            .collect();
        c.sort();
        c
    }

    #[test]
    fn square_counts_give_one_sample_per_grid_cell() {
        for k in [2u32, 3, 4, 5, 8] {
            let s = collect(k * k);
            assert_eq!(cells(&s, k, k), (0..k * k).collect::<Vec<_>>(), "{k}×{k}");
        }
        // The grid's samples come row by row.
        for (idx, (px, py)) in collect(9).iter().enumerate() {
            let (i, j) = ((px - 3.0) * 3.0, (py - 4.0) * 3.0);
            assert_eq!((i.floor() as usize, j.floor() as usize), (idx % 3, idx / 3));
        }
    }

    #[test]
    fn other_counts_are_latin_hypercube_stratified() {
        for n in [2u32, 5, 8, 12, 32] {
            let s = collect(n);
            assert_eq!(s.len(), n as usize);
            let all: Vec<u32> = (0..n).collect();
            assert_eq!(cells(&s, 1, n), all, "rows of {n}");
            assert_eq!(cells(&s, n, 1), all, "columns of {n}");
        }
    }

    #[test]
    fn powers_of_two_are_stratified_in_every_box_of_their_area() {
        let s = collect(32);
        for i in 0..=5 {
            let (nx, ny) = (1 << i, 1 << (5 - i));
            assert_eq!(cells(&s, nx, ny), (0..32).collect::<Vec<_>>(), "{nx}×{ny}");
        }
    }

    #[test]
    fn samples_depend_only_on_seed_and_pixel() {
        assert_eq!(collect(9), collect(9));
        let mut other = Vec::new();
        pixel_samples(
            SamplePattern::for_count(9),
            8,
            3,
            4,
            &mut Vec::new(),
            |a, b| other.push((a, b)),
        );
        assert_ne!(collect(9), other);
    }
}
