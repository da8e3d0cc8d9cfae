//! Cones from one apex (a light, an eye) and how far rounding lets two be told apart: the
//! scene analysis proves a sphere cannot shadow another this way, and a packet of camera rays
//! that a sphere lies outside of skips its test.

use super::{DVec3, UNIT_ROUNDOFF};

/// How far the analysis' own trigonometry may be off, in units of a cosine: a cosine or sine
/// found as √(1 − x²) from an x that carries a few roundings (k·u, k ≤ 4) is off by at most
/// √(2k·u) = √(8u) ≈ 3·10⁻⁸ (the root's sensitivity where x nears 1), and each test combines
/// at most four such terms.
pub fn trig_slack() -> f64 {
    4.0 * (8.0 * UNIT_ROUNDOFF).sqrt()
}

/// How far the tracer's own rounding may carry a ray from the exact one, relative to the
/// scene's magnitudes `m`: a hit point is within its error bound of the surface
/// (γ₅·|p − c| + γ₁·|p|), a ray's origin is moved off it by about that again, and its
/// direction and the primitive's test carry a few roundings more; 64u · m covers them all with
/// room (each is below 16u · m).
pub fn tracer_slack(m: f64) -> f64 {
    64.0 * UNIT_ROUNDOFF * m
}

/// Whether the length of `v` comes out to within a few roundings: its largest component
/// between 1e-150 and 1e150, so that the squares summed neither overflow nor lose digits to
/// underflow (the squares of components far below the largest are below u of the sum).
/// Outside that range the tests here give no answer (they say "may meet").
pub fn measurable(v: DVec3) -> bool {
    (1e-150..=1e150).contains(&v.abs().max_element())
}

/// A cone's half-angle by its sine and cosine.
#[derive(Clone, Copy, Debug)]
pub struct HalfAngle {
    pub sin: f64,
    pub cos: f64,
}

impl HalfAngle {
    /// The half-angle of the cone from a point at distance `d` around a ball of radius r < d.
    pub fn around_ball(r: f64, d: f64) -> Self {
        let sin = r / d;
        HalfAngle {
            sin,
            cos: (1.0 - sin * sin).sqrt(),
        }
    }

    /// From its cosine.
    pub fn of_cos(cos: f64) -> Self {
        let cos = cos.clamp(-1.0, 1.0);
        HalfAngle {
            sin: (1.0 - cos * cos).sqrt(),
            cos,
        }
    }
}

/// cos(α + β) for angles α, β in [0, π], or None where α + β passes π (sin(α + β) < 0).
pub fn cos_of_sum(a: HalfAngle, b: HalfAngle) -> Option<f64> {
    let sin_sum = a.sin * b.cos + a.cos * b.sin;
    (sin_sum >= 0.0).then_some(a.cos * b.cos - a.sin * b.sin)
}

/// Whether two cones from one apex, their axes at an angle of cosine `cos_between`, share no
/// direction: the axes further apart than the two half-angles together (which must stay
/// below π: past it they cover every direction), by the trigonometry's slack and `off` more
/// (the rays' own rounding, as an angle).
pub fn apart(cos_between: f64, a: HalfAngle, b: HalfAngle, off: f64) -> bool {
    cos_of_sum(a, b).is_some_and(|c| cos_between < c - trig_slack() - off)
}

/// The cone from a point light around a ball that holds a possible blocker of its shadow
/// feelers: a feeler whose direction lies outside it cannot meet the blocker, which
/// `clears` tells from the feeler's direction and length, as the tracer cast it.
///
/// Why the test is sound. Take the feeler o + t·d (d the unit direction the tracer computed,
/// 0 < t < t_max), the ball's centre c at distance D from the light L, its radius R.
/// - A hit reported by the blocker's test puts some point of the feeler within R + ς of c,
///   ς the tracer's rounding: `tracer_slack` of the magnitudes it meets, |c| + R and the
///   origin's |o| ≤ |L| + t_max·(1 + γ₈).
/// - The line through L along d is within u·t_max of the feeler's: d is the rounded L − o
///   over its length, off that vector's direction by its rounding alone. The feeler's points
///   are on the light's near side of it, L − s·d with s > 0.
/// - Those points are at least D·sin θ from c, θ the angle between −d and the axis from L
///   to c (at least D where θ ≥ 90°).
///
/// So a hit needs D·sin θ ≤ R + ς + u·t_max ≤ D·σ, with σ = (A + B·t_max) / D,
/// A = R + 64u·(2|L| + |c| + R) and B = 128u (twice what the terms in t_max need): the feeler
/// is clear where max(cos θ, 0)² + σ² < 1. The cosine as computed is within 13u of cos θ
/// (the axis and d each within γ₅ of unit vectors, the dot product γ₃), the sum within 33u
/// all told, so the comparison is made against 1 − 64u.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlockerCone {
    /// Unit, from the light towards the ball's centre.
    axis: DVec3,
    /// σ = a + b·t_max.
    a: f64,
    b: f64,
}

impl BlockerCone {
    /// The cone from a point light at `light` around the ball (`center`, `radius`), or None
    /// where the light is within the ball and its slack (every direction may meet it) or
    /// the lengths are not measurable.
    pub fn new(light: DVec3, center: DVec3, radius: f64) -> Option<Self> {
        let v = center - light;
        if !measurable(v) || !radius.is_finite() {
            return None;
        }
        let d = v.length();
        let m = 2.0 * light.length() + center.length() + radius;
        let a = radius + tracer_slack(m);
        if !(a < d) {
            return None;
        }
        // The divisions' and D's own roundings (γ₄), taken up front.
        let up = 1.0 + super::gamma(4);
        Some(BlockerCone {
            axis: v / d,
            a: a / d * up,
            b: 2.0 * tracer_slack(1.0) / d * up,
        })
    }

    /// Whether a feeler along unit `dir` towards the light, stopping at `t_max`, certainly
    /// misses the ball (see the type). Its origin enters only through `t_max`, which bounds
    /// how far from the light it starts.
    #[inline]
    pub fn clears(&self, dir: DVec3, t_max: f64) -> bool {
        let c = (-dir).dot(self.axis).max(0.0);
        let s = self.a + self.b * t_max;
        c * c + s * s < 1.0 - 64.0 * UNIT_ROUNDOFF
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cones_apart_by_more_than_their_half_angles_are_told_apart() {
        let deg = |x: f64| x.to_radians();
        let h = |x: f64| HalfAngle::of_cos(deg(x).cos());
        assert!(apart(deg(30.0).cos(), h(10.0), h(19.0), 0.0));
        assert!(!apart(deg(30.0).cos(), h(10.0), h(21.0), 0.0));
        // Half-angles past π together cover everything.
        assert!(!apart(-1.0, h(100.0), h(85.0), 0.0));
        // The ball's cone: radius 1 at distance 2 is 30°.
        let b = HalfAngle::around_ball(1.0, 2.0);
        assert!((b.sin - 0.5).abs() < 1e-15 && (b.cos - deg(30.0).cos()).abs() < 1e-15);
        // Lengths whose squares would underflow or overflow are not measured.
        assert!(measurable(DVec3::new(1e-150, 0.0, 0.0)) && measurable(DVec3::splat(-1e150)));
        assert!(!measurable(DVec3::splat(1e-160)) && !measurable(DVec3::new(0.0, 1e160, 1.0)));
        assert!(!measurable(DVec3::ZERO) && !measurable(DVec3::splat(f64::NAN)));
    }
}
