//! From linear colours to an sRGB-encoded PNG.

use crate::math::Rgb;
use std::io::Cursor;
use std::sync::OnceLock;

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum BitDepth {
    #[default]
    Eight,
    Sixteen,
}

/// The sRGB transfer function (IEC 61966-2-1) of a linear value in [0, 1].
#[inline]
pub fn srgb_encode(v: f64) -> f64 {
    if v <= 0.003_130_8 {
        12.92 * v
    } else {
        1.055 * v.powf(1.0 / 2.4) - 0.055
    }
}

/// Inverse of `srgb_encode`.
#[inline]
pub fn srgb_decode(v: f64) -> f64 {
    if v <= 0.040_45 {
        v / 12.92
    } else {
        ((v + 0.055) / 1.055).powf(2.4)
    }
}

/// The 8-bit code of a linear value in [0, 1] by the formula: round(255·encode(v)).
#[inline]
fn srgb8_by_formula(v: f64) -> u8 {
    (srgb_encode(v) * 255.0).round() as u8
}

/// Where the 8-bit code steps up: `steps[k]` is the least double in [0, 1] whose code is
/// above k. Found once by bisection over the doubles' bits (non-negative doubles order as
/// their bit patterns do), with the formula itself: between the doubles 64 apart around where
/// the inverse puts the step (decode((k + ½)/255), a few ulps off), where they hold it, else
/// over all of [0, 1]. Seven steps a code instead of 62: this table was three fifths of a
/// small render's whole command.
fn srgb8_steps() -> &'static [f64; 255] {
    static STEPS: OnceLock<[f64; 255]> = OnceLock::new();
    STEPS.get_or_init(|| {
        std::array::from_fn(|k| {
            let code = |bits: u64| srgb8_by_formula(f64::from_bits(bits)) as usize;
            let guess = srgb_decode((k as f64 + 0.5) / 255.0).to_bits();
            let (near_lo, near_hi) = (guess.saturating_sub(64), guess + 64);
            let (mut lo, mut hi) = if code(near_lo) <= k && code(near_hi) > k {
                (near_lo, near_hi)
            } else {
                (0u64, 1.0f64.to_bits())
            };
            // Invariant: code(lo) ≤ k < code(hi).
            while hi - lo > 1 {
                let mid = lo + (hi - lo) / 2;
                if srgb8_by_formula(f64::from_bits(mid)) as usize > k {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            f64::from_bits(hi)
        })
    })
}

/// Buckets of [0, 1] for the code search. The code rises by at most 12.92 · 255 per unit
/// (the slope of sRGB's linear segment, its steepest), 0.8 of a code a bucket: from a
/// bucket's first code at most one step remains (a test checks it).
const SRGB8_BUCKETS: usize = 4096;

/// Per bucket, the code of its least value `b / SRGB8_BUCKETS`.
fn srgb8_first() -> &'static [u8; SRGB8_BUCKETS] {
    static FIRST: OnceLock<[u8; SRGB8_BUCKETS]> = OnceLock::new();
    FIRST.get_or_init(|| {
        let steps = srgb8_steps();
        std::array::from_fn(|b| {
            let low = b as f64 / SRGB8_BUCKETS as f64;
            steps.partition_point(|&t| t <= low) as u8
        })
    })
}

/// `srgb8_steps`, and +∞ for the step above 255 that no value takes: indexed by any code.
fn srgb8_next_step() -> &'static [f64; 256] {
    static NEXT: OnceLock<[f64; 256]> = OnceLock::new();
    NEXT.get_or_init(|| {
        let steps = srgb8_steps();
        std::array::from_fn(|k| steps.get(k).copied().unwrap_or(f64::INFINITY))
    })
}

/// The number of code steps at or below `v` (in [0, 1], or NaN: code 0): its bucket's first
/// code, and the one step that may remain, without a branch. The bucket index converts to
/// u32, whose saturating cast is a few instructions fewer than usize's.
#[inline]
fn srgb8_code(next: &[f64; 256], first: &[u8; SRGB8_BUCKETS], v: f64) -> u8 {
    // v · 2¹² is exact, so the bucket's least value is ≤ v and its code a lower bound.
    let b = ((v * SRGB8_BUCKETS as f64) as u32).min(SRGB8_BUCKETS as u32 - 1);
    let code = first[b as usize];
    code + (next[code as usize] <= v) as u8
}

/// Each channel clamped to [0, 1], encoded, rounded to the nearest 8-bit value: the number of
/// code steps at or below the value, found from its bucket's first code in at most one step
/// instead of a `powf` per channel (a tenth of a small scene's whole command). The same bytes
/// as the formula wherever the formula is monotone (a test checks it densely and at every
/// step).
pub fn to_srgb8(pixels: &[Rgb]) -> Vec<u8> {
    let (next, first) = (srgb8_next_step(), srgb8_first());
    encode_pieces(pixels, |c| c.0.map(|v| srgb8_code(next, first, v)))
}

/// Intervals of [0, 1] in the table of `srgb_encode_close` and `srgb_encode_chord`.
const SRGB_STEPS: usize = 4096;

/// sRGB's power branch, 1.055·v^(1/2.4) − 0.055, and its slope, at k/4096 (k ≥ 1).
fn srgb_table() -> &'static [[f64; 2]; SRGB_STEPS + 1] {
    static TABLE: OnceLock<[[f64; 2]; SRGB_STEPS + 1]> = OnceLock::new();
    TABLE.get_or_init(|| {
        std::array::from_fn(|k| {
            let v = k.max(1) as f64 / SRGB_STEPS as f64;
            [
                1.055 * v.powf(1.0 / 2.4) - 0.055,
                1.055 / 2.4 * v.powf(1.0 / 2.4 - 1.0),
            ]
        })
    })
}

/// How far `srgb_encode_close` may be from `srgb_encode`. Above the linear segment, the cubic
/// through two table points with their slopes is within h⁴/384 · max|f⁗| of the curve
/// (h = 2⁻¹²; |f⁗| = 1.055 · (5/12)(7/12)(19/12)(31/12) · v^(−43/12) ≤ 1.3·10⁹ from
/// v = 12/4096, the first interval that reaches above the segment): 1.2·10⁻⁸; the linear
/// segment is the formula itself. A test checks it densely.
const SRGB_CLOSE_ERROR: f64 = 1.2e-8;

/// Per interval k of the table, the coefficients c₀..c₃ of the cubic through its two ends with
/// their slopes, in s = 4096·v − k ∈ [0, 1] (Hermite's basis gathered by powers of s, so that
/// `srgb_encode_close` takes three multiply-adds).
fn srgb_cubics() -> &'static [[f64; 4]; SRGB_STEPS] {
    static CUBICS: OnceLock<[[f64; 4]; SRGB_STEPS]> = OnceLock::new();
    CUBICS.get_or_init(|| {
        let t = srgb_table();
        let h = 1.0 / SRGB_STEPS as f64;
        std::array::from_fn(|k| {
            let ([p0, d0], [p1, d1]) = (t[k], t[k + 1]);
            let (m0, m1) = (h * d0, h * d1);
            [
                p0,
                m0,
                3.0 * (p1 - p0) - 2.0 * m0 - m1,
                2.0 * (p0 - p1) + m0 + m1,
            ]
        })
    })
}

/// `srgb_encode` of v clamped to [0, 1] (NaN stays NaN), within `SRGB_CLOSE_ERROR`, without a
/// `powf`: for every pixel of a 16-bit PNG (`srgb16_code`).
#[inline]
pub fn srgb_encode_close(v: f64) -> f64 {
    srgb_encode_close_by(srgb_cubics(), v)
}

/// `srgb_encode_close` with the table in hand (read once for a whole frame).
#[inline]
fn srgb_encode_close_by(cubics: &[[f64; 4]; SRGB_STEPS], v: f64) -> f64 {
    let v = v.clamp(0.0, 1.0);
    if !(v > 0.003_130_8) {
        return srgb_encode(v); // the linear segment: no `powf` there
    }
    let x = v * SRGB_STEPS as f64; // exact: a power of two
    let k = (x as usize).min(SRGB_STEPS - 1);
    let s = x - k as f64;
    let [c0, c1, c2, c3] = cubics[k];
    // Horner's rounding, a few units of 2⁻⁵³ on values below 1, is far inside the margin
    // `SRGB16_MARGIN` leaves beyond `SRGB_CLOSE_ERROR` (2·10⁻⁴ of a 16-bit code).
    ((c3 * s + c2) * s + c1) * s + c0
}

/// `srgb_encode` of v clamped to [0, 1] within 1.8·10⁻⁵, from the chord between the same table
/// points: for adaptive sampling's contrast test, which reads it for every corner and probe
/// and needs no more (1/200 of an 8-bit step; the cubic cost 1.5–3.6% more instructions of a
/// coarse adaptive render). Above the linear segment a chord's error is at most
/// h²/8 · max|f''| with h = 2⁻¹² and |f''| = 1.055 · (5/12)(7/12) · v^(−19/12) ≤ 2.4·10³ (at the
/// segment's end; a test checks the bound).
#[inline]
pub fn srgb_encode_chord(v: f64) -> f32 {
    let v = v.clamp(0.0, 1.0);
    if !(v > 0.003_130_8) {
        return srgb_encode(v) as f32;
    }
    let x = v * SRGB_STEPS as f64;
    let k = (x as usize).min(SRGB_STEPS - 1);
    let t = srgb_table();
    let (p0, p1) = (t[k][0], t[k + 1][0]);
    (p0 + (x - k as f64) * (p1 - p0)) as f32
}

/// Codes whose close value lies this near a half are found by the formula itself: above
/// `SRGB_CLOSE_ERROR` · 65535 (7.6·10⁻⁴ of a code), so that elsewhere the nearest code of the
/// close value is the formula's.
const SRGB16_MARGIN: f64 = 1e-3;
const _: () = assert!(SRGB_CLOSE_ERROR * 65535.0 < SRGB16_MARGIN);

/// `round(65535 · srgb_encode(v))` for v in [0, 1] (or NaN: 0), the same as the formula to the
/// bit, from `srgb_encode_close` instead of a `powf`.
#[inline]
fn srgb16_code(cubics: &[[f64; 4]; SRGB_STEPS], v: f64) -> u16 {
    let a = srgb_encode_close_by(cubics, v) * 65535.0;
    // The cast takes NaN to 0, as the formula's does; a ≥ 0 otherwise.
    let whole = a as u32;
    let frac = a - whole as f64;
    if (frac - 0.5).abs() < SRGB16_MARGIN {
        return (srgb_encode(v) * 65535.0).round() as u16;
    }
    (whole + (frac > 0.5) as u32) as u16
}

/// Each channel clamped to [0, 1], encoded and rounded to 16 bits, as native-endian bytes
/// (the encoder writes PNG's big-endian itself). `srgb16_code` spares a `powf` a channel,
/// which was 7% of a one-sample 320×240 Whitted render's whole command.
fn to_srgb16_ne(pixels: &[Rgb]) -> Vec<u8> {
    let cubics = srgb_cubics();
    encode_pieces(pixels, |c| {
        let [r, g, b] = c.0.map(|v| srgb16_code(cubics, v).to_ne_bytes());
        [r[0], r[1], g[0], g[1], b[0], b[1]]
    })
}

/// `BYTES` bytes a pixel, `pixel(its colour clamped to [0, 1])`, in parallel over pieces of
/// the frame.
fn encode_pieces<const BYTES: usize>(
    pixels: &[Rgb],
    pixel: impl Fn(Rgb) -> [u8; BYTES] + Sync,
) -> Vec<u8> {
    use rayon::prelude::*;
    /// Pixels per parallel piece: enough to outweigh a task's cost.
    const PIECE: usize = 16 * 1024;
    let mut out = vec![0u8; pixels.len() * BYTES];
    out.par_chunks_mut(BYTES * PIECE)
        .zip(pixels.par_chunks(PIECE))
        .for_each(|(bytes, px)| {
            for (b, c) in bytes.as_chunks_mut::<BYTES>().0.iter_mut().zip(px) {
                *b = pixel(c.clamp01());
            }
        });
    out
}

#[derive(Debug, thiserror::Error)]
#[error("PNG encoding failed: {0}")]
pub struct EncodeError(String);

/// Encode an RGB PNG, top row first.
pub fn encode_png(
    pixels: &[Rgb],
    width: u32,
    height: u32,
    depth: BitDepth,
) -> Result<Vec<u8>, EncodeError> {
    use image::ImageEncoder;
    match depth {
        BitDepth::Eight => encode_srgb8_png(&to_srgb8(pixels), width, height),
        BitDepth::Sixteen => {
            let bytes = to_srgb16_ne(pixels);
            let mut out = Vec::with_capacity(png_room(bytes.len(), height));
            image::codecs::png::PngEncoder::new(Cursor::new(&mut out))
                .write_image(&bytes, width, height, image::ExtendedColorType::Rgb16)
                .map_err(|e| EncodeError(e.to_string()))?;
            Ok(out)
        }
    }
}

/// Room for a PNG at its largest: the samples stored uncompressed with a filter byte a row,
/// deflate's stored blocks (5 bytes a 65 535: below a 1024th), and the zlib and chunk framing
/// (within 64 KiB). A buffer of it is not grown: each growth copied what was written into
/// fresh memory, a serial cost at the end of every render.
fn png_room(sample_bytes: usize, height: u32) -> usize {
    let stored = sample_bytes + height as usize;
    stored + stored / 1024 + (64 << 10)
}

/// A PNG of 8-bit sRGB triples, rows top first (`to_srgb8`'s output, or tiles of it).
pub fn encode_srgb8_png(rgb: &[u8], width: u32, height: u32) -> Result<Vec<u8>, EncodeError> {
    use image::ImageEncoder;
    let mut out = Vec::with_capacity(png_room(rgb.len(), height));
    image::codecs::png::PngEncoder::new(Cursor::new(&mut out))
        .write_image(rgb, width, height, image::ExtendedColorType::Rgb8)
        .map_err(|e| EncodeError(e.to_string()))?;
    Ok(out)
}

/// Adaptive sampling's pixel classes (`render::PixelClass`, 0..=3) as a grey PNG, each
/// class × 85 so the file is also a readable picture: black uniform, then darker to lighter
/// grey for smooth, checked, refined.
pub fn encode_classes_png(classes: &[u8], width: u32, height: u32) -> Result<Vec<u8>, EncodeError> {
    use image::ImageEncoder;
    let grey: Vec<u8> = classes.iter().map(|&c| c.min(3) * 85).collect();
    let mut out = Vec::new();
    image::codecs::png::PngEncoder::new(Cursor::new(&mut out))
        .write_image(&grey, width, height, image::ExtendedColorType::L8)
        .map_err(|e| EncodeError(e.to_string()))?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eight_bit_codes_by_steps_are_the_formula_s() {
        let code = |v: f64| to_srgb8(&[Rgb::splat(v)])[0];
        // Every step, and the doubles right around it.
        for &t in srgb8_steps() {
            let mut v = t.next_down().next_down();
            for _ in 0..5 {
                assert_eq!(code(v), srgb8_by_formula(v.clamp(0.0, 1.0)), "at {v:e}");
                v = v.next_up();
            }
        }
        // A dense sweep of [0, 1], and the ends.
        for i in 0..=200_000 {
            let v = i as f64 / 200_000.0;
            assert_eq!(code(v), srgb8_by_formula(v), "at {v}");
        }
        assert_eq!(
            (code(0.0), code(1.0), code(-1.0), code(2.0)),
            (0, 255, 0, 255)
        );
        assert_eq!(code(f64::NAN), srgb8_by_formula(f64::NAN));
        assert!(srgb8_steps().windows(2).all(|w| w[0] < w[1]));
        // Each bucket's edges, and the claim that a bucket spans at most one code step.
        for b in 0..=SRGB8_BUCKETS {
            let edge = b as f64 / SRGB8_BUCKETS as f64;
            for v in [edge.next_down(), edge, edge.next_up()] {
                assert_eq!(code(v), srgb8_by_formula(v.clamp(0.0, 1.0)), "at {v:e}");
            }
        }
        assert!(srgb8_first().windows(2).all(|w| w[1] - w[0] <= 1));
    }

    #[test]
    fn eight_bit_codes_of_a_long_image_come_in_pixel_order() {
        // Longer than several parallel pieces, each pixel different.
        let n = 100_003;
        let pixels: Vec<Rgb> = (0..n)
            .map(|i| {
                let v = i as f64 / n as f64;
                Rgb([v, 1.0 - v, (v * 7.0).fract()])
            })
            .collect();
        let bytes = to_srgb8(&pixels);
        assert_eq!(bytes.len(), 3 * n);
        for (i, c) in pixels.iter().enumerate() {
            let want = c.0.map(srgb8_by_formula);
            assert_eq!(bytes[3 * i..3 * i + 3], want, "pixel {i}");
        }
    }

    #[test]
    fn srgb_round_trips_and_hits_known_values() {
        assert_eq!(srgb_encode(0.0), 0.0);
        assert!((srgb_encode(1.0) - 1.0).abs() < 1e-15);
        assert!((srgb_encode(0.5) - 0.735_356_983_052).abs() < 1e-9);
        for v in [0.001, 0.2, 0.9] {
            assert!((srgb_decode(srgb_encode(v)) - v).abs() < 1e-12);
        }
    }

    #[test]
    fn sixteen_bit_codes_are_the_formulas() {
        let formula = |v: f64| (srgb_encode(v) * 65535.0).round() as u16;
        let mut checked = 0;
        // Densely, then at and beside every value that encodes to a half code (the ties and
        // near-ties, where the cubic must defer to the formula).
        let n = 2_000_003;
        for v in (0..=n)
            .map(|i| i as f64 / n as f64)
            .chain([0.003_130_8, 1.0, 0.0])
        {
            assert_eq!(srgb16_code(srgb_cubics(), v), formula(v), "at {v:e}");
            checked += 1;
        }
        for c in 0..65535 {
            let half = srgb_decode((c as f64 + 0.5) / 65535.0);
            for v in [half.next_down(), half, half.next_up()] {
                if (0.0..=1.0).contains(&v) {
                    assert_eq!(srgb16_code(srgb_cubics(), v), formula(v), "at {v:e}");
                    checked += 1;
                }
            }
        }
        assert!(checked > 2_100_000);
        assert_eq!(srgb16_code(srgb_cubics(), f64::NAN), 0);
    }

    #[test]
    fn the_close_encodings_are_within_their_bounds() {
        // Densely (a million points, prime spacing) and at every table point and between.
        let n = 1_000_003;
        let dense = (0..=n).map(|i| i as f64 / n as f64);
        let table = (0..=2 * SRGB_STEPS).map(|i| i as f64 / (2 * SRGB_STEPS) as f64);
        let (mut cubic, mut chord) = (0.0f64, 0.0f64);
        for v in dense
            .chain(table)
            .chain([0.003_130_8, 0.003_130_9, 1e-300, 1.0])
        {
            cubic = cubic.max((srgb_encode_close(v) - srgb_encode(v)).abs());
            chord = chord.max((srgb_encode_chord(v) as f64 - srgb_encode(v)).abs());
        }
        assert!(cubic < SRGB_CLOSE_ERROR, "cubic's worst error {cubic:e}");
        assert!(chord < 1.8e-5 + 6e-8, "chord's worst error {chord:e}");
        // Neither bound is vacuous.
        assert!(cubic > 1e-11 && chord > 1e-6, "{cubic:e} {chord:e}");
        assert_eq!(srgb_encode_close(-1.0), 0.0);
        assert_eq!(srgb_encode_close(2.0), srgb_encode(1.0));
        assert!(srgb_encode_close(f64::NAN).is_nan());
        assert_eq!(srgb_encode_chord(-1.0), 0.0);
        assert_eq!(srgb_encode_chord(2.0), 1.0);
    }

    #[test]
    fn png_decodes_to_the_encoded_bytes() {
        let px = vec![Rgb::new(1.0, 0.0, 0.5), Rgb::new(2.0, -1.0, 0.0)];
        let png = encode_png(&px, 2, 1, BitDepth::Eight).unwrap();
        let img = image::load_from_memory(&png).unwrap().to_rgb8();
        assert_eq!(img.get_pixel(0, 0).0, [255, 0, 188]);
        assert_eq!(img.get_pixel(1, 0).0, [255, 0, 0]);
    }

    #[test]
    fn sixteen_bit_png_decodes_to_the_encoded_values() {
        let px = vec![Rgb::new(0.2, 0.0, 0.5), Rgb::new(1.0, 0.001, 0.9)];
        let png = encode_png(&px, 2, 1, BitDepth::Sixteen).unwrap();
        let img = image::load_from_memory(&png).unwrap().to_rgb16();
        for (i, p) in px.iter().enumerate() {
            let want = p.0.map(|v| (srgb_encode(v) * 65535.0).round() as u16);
            assert_eq!(img.get_pixel(i as u32, 0).0, want);
        }
    }
}
