//! Image error metrics for the run-time-against-error benchmark: RMSE and PSNR in linear and
//! sRGB space, and SSIM (Wang, Bovik, Sheikh & Simoncelli 2004) on sRGB luma with the
//! paper's 11×11 Gaussian window (σ = 1.5), K₁ = 0.01, K₂ = 0.03 and dynamic range 1.

use crate::film::srgb_encode;
use crate::math::Rgb;

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ImageError {
    pub rmse_linear: f64,
    pub psnr_linear: f64,
    pub rmse_srgb: f64,
    pub psnr_srgb: f64,
    pub ssim: f64,
}

fn psnr(rmse: f64) -> f64 {
    if rmse > 0.0 {
        -20.0 * rmse.log10()
    } else {
        f64::INFINITY
    }
}

/// `a` against the reference `b`, both width × height, colours clamped to [0, 1] first
/// (what the PNG shows).
pub fn compare(a: &[Rgb], b: &[Rgb], width: usize, height: usize) -> ImageError {
    let n = (a.len() * 3).max(1) as f64;
    let (mut lin, mut srgb) = (0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        for k in 0..3 {
            let (p, q) = (x.0[k].clamp(0.0, 1.0), y.0[k].clamp(0.0, 1.0));
            lin += (p - q) * (p - q);
            let (p, q) = (srgb_encode(p), srgb_encode(q));
            srgb += (p - q) * (p - q);
        }
    }
    let (rl, rs) = ((lin / n).sqrt(), (srgb / n).sqrt());
    ImageError {
        rmse_linear: rl,
        psnr_linear: psnr(rl),
        rmse_srgb: rs,
        psnr_srgb: psnr(rs),
        ssim: ssim(a, b, width, height),
    }
}

fn luma(c: &Rgb) -> f64 {
    let e = c.0.map(|v| srgb_encode(v.clamp(0.0, 1.0)));
    0.2126 * e[0] + 0.7152 * e[1] + 0.0722 * e[2]
}

/// Mean SSIM over every pixel whose 11×11 window fits in the image.
pub fn ssim(a: &[Rgb], b: &[Rgb], width: usize, height: usize) -> f64 {
    const R: usize = 5;
    let (c1, c2) = (0.01f64.powi(2), 0.03f64.powi(2));
    let w: Vec<f64> = (0..=2 * R)
        .map(|i| (-((i as f64 - R as f64).powi(2)) / (2.0 * 1.5 * 1.5)).exp())
        .collect();
    let wsum: f64 = w.iter().sum::<f64>().powi(2);
    let la: Vec<f64> = a.iter().map(luma).collect();
    let lb: Vec<f64> = b.iter().map(luma).collect();
    if width <= 2 * R || height <= 2 * R {
        return 1.0
            - (la.iter().zip(&lb).map(|(x, y)| (x - y).abs()).sum::<f64>()
                / la.len().max(1) as f64);
    }
    let mut total = 0.0;
    let mut count = 0usize;
    for y in R..height - R {
        for x in R..width - R {
            let (mut ma, mut mb, mut saa, mut sbb, mut sab) = (0.0, 0.0, 0.0, 0.0, 0.0);
            for j in 0..=2 * R {
                for i in 0..=2 * R {
                    let k = w[i] * w[j] / wsum;
                    let idx = (y + j - R) * width + (x + i - R);
                    let (p, q) = (la[idx], lb[idx]);
                    ma += k * p;
                    mb += k * q;
                    saa += k * p * p;
                    sbb += k * q * q;
                    sab += k * p * q;
                }
            }
            let (va, vb, cov) = (saa - ma * ma, sbb - mb * mb, sab - ma * mb);
            total += ((2.0 * ma * mb + c1) * (2.0 * cov + c2))
                / ((ma * ma + mb * mb + c1) * (va + vb + c2));
            count += 1;
        }
    }
    total / count as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    fn noise(n: usize, amp: f64) -> Vec<Rgb> {
        let mut r = crate::math::Rng::for_pixel(1, 1, 1);
        (0..n)
            .map(|i| {
                Rgb::splat(((i % 7) as f64 / 7.0 + amp * (r.next_f64() - 0.5)).clamp(0.0, 1.0))
            })
            .collect()
    }

    #[test]
    fn identical_images_have_zero_error_and_ssim_one() {
        let a = noise(32 * 24, 0.0);
        let e = compare(&a, &a, 32, 24);
        assert_eq!(e.rmse_linear, 0.0);
        assert!(e.psnr_srgb.is_infinite());
        assert!((e.ssim - 1.0).abs() < 1e-12);
    }

    #[test]
    fn more_noise_is_more_error_and_less_ssim() {
        let base = noise(32 * 24, 0.0);
        let (a, b) = (noise(32 * 24, 0.1), noise(32 * 24, 0.4));
        let (ea, eb) = (compare(&a, &base, 32, 24), compare(&b, &base, 32, 24));
        assert!(ea.rmse_srgb < eb.rmse_srgb && ea.psnr_linear > eb.psnr_linear);
        assert!(ea.ssim > eb.ssim && eb.ssim < 0.99);
    }

    #[test]
    fn a_constant_offset_gives_the_expected_rmse() {
        let a = vec![Rgb::splat(0.5); 100];
        let b = vec![Rgb::splat(0.6); 100];
        assert!((compare(&a, &b, 10, 10).rmse_linear - 0.1).abs() < 1e-12);
    }
}
