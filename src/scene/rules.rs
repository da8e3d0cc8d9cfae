//! The rules every number of a scene must follow, with the JSON path of a value that breaks
//! one. Magnitudes are bounded per kind of number so that no product the tracer forms can
//! overflow f64 (max ≈ 1.8e308) and turn into ∞ or NaN:
//! - coordinates, sizes and quadric coefficients up to 1e100: products of three stay ≤ 1e300;
//! - light colours, the ambient light and the background up to 1e6, Ka and Kd up to 1e6: a
//!   local term stays below 1e6 · 1e6 per light;
//! - Ks and Kt up to 1000: a level of recursion multiplies a colour by at most Ks + 3·Kt
//!   (three channel rays of a split, or N wavelengths carrying 1/N each), so 64 levels (the
//!   deepest `max_depth`) stay below 4000⁶⁴ ≈ 1e230;
//! - a shadow feeler's transmittance, a product over the transparent objects it passes (Kt ×
//!   colour each, up to 1000), is held at `render::local::MAX_TRANSMITTANCE` (1e50), so that
//!   with 10 000 lights (`Limits::max_lights`) a local term stays below 1e6 · 1e6 · 1e4 · 1e50
//!   and a colour below 1e300;
//! - indices of refraction between 0.01 and 100, shininess up to 1e6.

use super::desc::{Color, Vec3};
use super::error::SceneError;
use crate::math::{DVec3, Rgb};
use std::fmt::Display;

pub(super) type R<T> = Result<T, SceneError>;

/// Coordinates, sizes and quadric coefficients.
pub(super) const MAX_MAGNITUDE: f64 = 1e100;
/// Light colours, the ambient light, the background, Ka and Kd.
pub(super) const MAX_RADIANCE: f64 = 1e6;
/// Ks and Kt.
pub(super) const MAX_RECURSIVE: f64 = 1e3;
/// Shininess.
pub(super) const MAX_SHININESS: f64 = 1e6;
/// Indices of refraction, also each wavelength's of a dispersion formula.
pub(super) const IOR_RANGE: (f64, f64) = (0.01, 100.0);

pub(super) fn bad(path: &dyn Display, rule: impl Into<String>) -> SceneError {
    SceneError::invalid(path.to_string(), rule)
}

/// The path `base.field`, spelled out only when an error needs it: a scene of many objects
/// checks every number of every one, and formatting each path up front cost more than the
/// checks.
pub(super) struct Field<'a>(pub &'a dyn Display, pub &'a str);

impl Display for Field<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "{}.{}", self.0, self.1)
    }
}

/// The path `base[index]`, spelled out only when an error needs it.
pub(super) struct Index<'a>(pub &'a dyn Display, pub usize);

impl Display for Index<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "{}[{}]", self.0, self.1)
    }
}

/// A number as a person reads it: `1e300`, not three hundred digits.
pub fn short(v: f64) -> String {
    if v == 0.0 || (1e-4..1e5).contains(&v.abs()) || !v.is_finite() {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// `lo <= v <= hi`, `v` finite; the message names the bound that is broken.
pub(super) fn within(path: &dyn Display, v: f64, lo: f64, hi: f64) -> R<f64> {
    if v.is_finite() && v >= lo && v <= hi {
        return Ok(v);
    }
    let rule = if v > hi {
        format!("must be at most {}", short(hi))
    } else if lo == -MAX_MAGNITUDE {
        format!("must be a finite number of magnitude at most {}", short(hi))
    } else {
        format!("must be a finite number >= {}", short(lo))
    };
    Err(bad(path, format!("{rule} (got {})", short(v))))
}

/// `0 < v <= hi`, `v` finite.
pub(super) fn positive_up_to(path: &dyn Display, v: f64, hi: f64) -> R<f64> {
    if v.is_finite() && v > 0.0 && v <= hi {
        return Ok(v);
    }
    let rule = if v > hi {
        format!("must be at most {}", short(hi))
    } else {
        "must be a finite number > 0".to_owned()
    };
    Err(bad(path, format!("{rule} (got {})", short(v))))
}

/// A coordinate, offset or coefficient: |v| <= 1e100.
pub(super) fn num(path: &dyn Display, v: f64) -> R<f64> {
    within(path, v, -MAX_MAGNITUDE, MAX_MAGNITUDE)
}

/// A size: 0 < v <= 1e100.
pub(super) fn positive(path: &dyn Display, v: f64) -> R<f64> {
    positive_up_to(path, v, MAX_MAGNITUDE)
}

/// 0 <= v <= 1e100.
pub(super) fn non_negative(path: &dyn Display, v: f64) -> R<f64> {
    within(path, v, 0.0, MAX_MAGNITUDE)
}

pub(super) fn vec3(path: &dyn Display, v: Vec3) -> R<DVec3> {
    for (i, c) in v.iter().enumerate() {
        num(&Index(path, i), *c)?;
    }
    Ok(DVec3::from_array(v))
}

/// The shortest direction that normalises exactly: below √(smallest normal f64) the squares
/// underflow and the length loses its digits.
pub(super) fn min_length() -> f64 {
    f64::MIN_POSITIVE.sqrt()
}

pub(super) fn direction(path: &dyn Display, v: Vec3) -> R<DVec3> {
    let d = vec3(path, v)?;
    let len = d.length();
    if d == DVec3::ZERO {
        return Err(bad(path, format!("must be a non-zero vector (got {v:?})")));
    }
    let min = min_length();
    if !(len >= min && len.is_finite()) {
        return Err(bad(
            path,
            format!(
                "must have a length of at least {} to be normalised (got {v:?})",
                short(min)
            ),
        ));
    }
    Ok(d / len)
}

/// A reflectance: each channel in [0, 1].
pub(super) fn reflectance(path: &dyn Display, v: Color) -> R<Rgb> {
    for (i, c) in v.iter().enumerate() {
        within(&Index(path, i), *c, 0.0, 1.0)?;
    }
    Ok(Rgb(v))
}

/// A light colour, the ambient light or the background: each channel in [0, 1e6].
pub(super) fn radiance(path: &dyn Display, v: Color) -> R<Rgb> {
    for (i, c) in v.iter().enumerate() {
        within(&Index(path, i), *c, 0.0, MAX_RADIANCE)?;
    }
    Ok(Rgb(v))
}

/// An index of refraction.
pub(super) fn ior(path: &dyn Display, v: f64) -> R<f64> {
    within(path, v, IOR_RANGE.0, IOR_RANGE.1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_in_messages_are_short_and_name_the_bound() {
        assert_eq!(short(1e300), "1e300");
        assert_eq!(short(0.25), "0.25");
        assert_eq!(short(-3e-9), "-3e-9");
        let e = radiance(&"lights[0].color", [1.0, 1e200, 0.0]).unwrap_err();
        assert_eq!(e.path, "lights[0].color[1]");
        assert_eq!(e.message, "must be at most 1e6 (got 1e200)");
        let e = positive(&"objects[3].radius", -1.0).unwrap_err();
        assert_eq!(e.message, "must be a finite number > 0 (got -1)");
    }
}
