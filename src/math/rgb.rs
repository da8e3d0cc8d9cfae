use std::ops::{Add, AddAssign, Mul, MulAssign};

/// A linear RGB triple in f64 (colours, weights and transmittances alike).
#[derive(
    Clone,
    Copy,
    Debug,
    PartialEq,
    Default,
    serde::Serialize,
    serde::Deserialize,
    schemars::JsonSchema,
)]
pub struct Rgb(pub [f64; 3]);

impl Rgb {
    pub const BLACK: Rgb = Rgb([0.0; 3]);
    pub const WHITE: Rgb = Rgb([1.0; 3]);

    #[inline]
    pub const fn new(r: f64, g: f64, b: f64) -> Self {
        Rgb([r, g, b])
    }
    #[inline]
    pub const fn splat(v: f64) -> Self {
        Rgb([v; 3])
    }
    /// The channel `c` of `self`, others zero.
    #[inline]
    pub fn only(self, c: usize) -> Self {
        let mut o = [0.0; 3];
        o[c] = self.0[c];
        Rgb(o)
    }
    #[inline]
    pub fn max_channel(self) -> f64 {
        self.0[0].max(self.0[1]).max(self.0[2])
    }
    /// The largest channel in magnitude (a spectral weight can be negative in a channel).
    #[inline]
    pub fn max_abs_channel(self) -> f64 {
        self.0[0].abs().max(self.0[1].abs()).max(self.0[2].abs())
    }
    #[inline]
    pub fn is_black(self) -> bool {
        self.0 == [0.0; 3]
    }
    #[inline]
    pub fn clamp01(self) -> Self {
        Rgb(self.0.map(|v| v.clamp(0.0, 1.0)))
    }
}

impl Add for Rgb {
    type Output = Rgb;
    #[inline]
    fn add(self, o: Rgb) -> Rgb {
        Rgb([self.0[0] + o.0[0], self.0[1] + o.0[1], self.0[2] + o.0[2]])
    }
}
impl AddAssign for Rgb {
    #[inline]
    fn add_assign(&mut self, o: Rgb) {
        *self = *self + o;
    }
}
impl Mul for Rgb {
    type Output = Rgb;
    #[inline]
    fn mul(self, o: Rgb) -> Rgb {
        Rgb([self.0[0] * o.0[0], self.0[1] * o.0[1], self.0[2] * o.0[2]])
    }
}
impl MulAssign for Rgb {
    #[inline]
    fn mul_assign(&mut self, o: Rgb) {
        *self = *self * o;
    }
}
impl Mul<f64> for Rgb {
    type Output = Rgb;
    #[inline]
    fn mul(self, s: f64) -> Rgb {
        Rgb(self.0.map(|v| v * s))
    }
}
