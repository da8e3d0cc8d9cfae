//! Light as a spectrum: the CIE 1931 colour-matching functions, the RGB basis a single
//! wavelength is drawn in, and the dispersion formulas of spectral materials.
//!
//! A spectral ray carries one wavelength λ. What it brings back (an RGB colour, as the rest
//! of the scene is RGB) counts in its pixel with the weight `rgb_of(λ) / N`, N the wavelengths
//! traced: `rgb_of` is the colour of monochromatic light of unit power at λ in **linear sRGB**
//! (ITU-R BT.709 primaries: XYZ → RGB by the matrix of IEC 61966-2-1), each channel scaled so
//! that the equal-energy spectrum (illuminant E) over 380–780 nm is [1, 1, 1]. So white light
//! split into its wavelengths and recombined is white again, and a prism's spectrum is the
//! colours of the CIE observer, out-of-gamut parts included (a pure spectral colour has a
//! negative channel in sRGB; the pixel clamps what is left after all its rays are summed).

/// The visible range the wavelengths are stratified over, in nm.
pub const LAMBDA_MIN: f64 = 380.0;
pub const LAMBDA_MAX: f64 = 780.0;
/// The helium d line, where glass catalogues quote n_d: the index a spectral material shows
/// a ray that carries no wavelength (see `Dispersion::at`).
pub const LAMBDA_D: f64 = 587.5618;

const STEP: f64 = 5.0;

/// CIE 1931 2° standard colorimetric observer x̄, ȳ, z̄ from 380 to 780 nm every 5 nm
/// (CIE 015:2018 "Colorimetry", 4th ed., Table 1 / the CIE data set DOI 10.25039/CIE.DS.xvudnb9b).
/// Between the tabulated wavelengths the functions are interpolated linearly.
#[rustfmt::skip]
const CIE_1931: [[f64; 3]; 81] = [
    [0.001368, 3.9e-05, 0.006450001], // 380
    [0.002236, 6.4e-05, 0.01054999], // 385
    [0.004243, 0.00012, 0.02005001], // 390
    [0.00765, 0.000217, 0.03621], // 395
    [0.01431, 0.000396, 0.06785001], // 400
    [0.02319, 0.00064, 0.1102], // 405
    [0.04351, 0.00121, 0.2074], // 410
    [0.07763, 0.00218, 0.3713], // 415
    [0.13438, 0.004, 0.6456], // 420
    [0.21477, 0.0073, 1.0390501], // 425
    [0.2839, 0.0116, 1.3856], // 430
    [0.3285, 0.01684, 1.62296], // 435
    [0.34828, 0.023, 1.74706], // 440
    [0.34806, 0.0298, 1.7826], // 445
    [0.3362, 0.038, 1.77211], // 450
    [0.3187, 0.048, 1.7441], // 455
    [0.2908, 0.06, 1.6692], // 460
    [0.2511, 0.0739, 1.5281], // 465
    [0.19536, 0.09098, 1.28764], // 470
    [0.1421, 0.1126, 1.0419], // 475
    [0.09564, 0.13902, 0.8129501], // 480
    [0.05795001, 0.1693, 0.6162], // 485
    [0.03201, 0.20802, 0.46518], // 490
    [0.0147, 0.2586, 0.3533], // 495
    [0.0049, 0.323, 0.272], // 500
    [0.0024, 0.4073, 0.2123], // 505
    [0.0093, 0.503, 0.1582], // 510
    [0.0291, 0.6082, 0.1117], // 515
    [0.06327, 0.71, 0.07824999], // 520
    [0.1096, 0.7932, 0.05725001], // 525
    [0.1655, 0.862, 0.04216], // 530
    [0.2257499, 0.9148501, 0.02984], // 535
    [0.2904, 0.954, 0.0203], // 540
    [0.3597, 0.9803, 0.0134], // 545
    [0.4334499, 0.9949501, 0.008749999], // 550
    [0.5120501, 1.0, 0.005749999], // 555
    [0.5945, 0.995, 0.0039], // 560
    [0.6784, 0.9786, 0.002749999], // 565
    [0.7621, 0.952, 0.0021], // 570
    [0.8425, 0.9154, 0.0018], // 575
    [0.9163, 0.87, 0.001650001], // 580
    [0.9786, 0.8163, 0.0014], // 585
    [1.0263, 0.757, 0.0011], // 590
    [1.0567, 0.6949, 0.001], // 595
    [1.0622, 0.631, 0.0008], // 600
    [1.0456, 0.5668, 0.0006], // 605
    [1.0026, 0.503, 0.00034], // 610
    [0.9384, 0.4412, 0.00024], // 615
    [0.8544499, 0.381, 0.00019], // 620
    [0.7514, 0.321, 0.0001], // 625
    [0.6424, 0.265, 4.999999e-05], // 630
    [0.5419, 0.217, 3e-05], // 635
    [0.4479, 0.175, 2e-05], // 640
    [0.3608, 0.1382, 1e-05], // 645
    [0.2835, 0.107, 0.0], // 650
    [0.2187, 0.0816, 0.0], // 655
    [0.1649, 0.061, 0.0], // 660
    [0.1212, 0.04458, 0.0], // 665
    [0.0874, 0.032, 0.0], // 670
    [0.0636, 0.0232, 0.0], // 675
    [0.04677, 0.017, 0.0], // 680
    [0.0329, 0.01192, 0.0], // 685
    [0.0227, 0.00821, 0.0], // 690
    [0.01584, 0.005723, 0.0], // 695
    [0.01135916, 0.004102, 0.0], // 700
    [0.008110916, 0.002929, 0.0], // 705
    [0.005790346, 0.002091, 0.0], // 710
    [0.004109457, 0.001484, 0.0], // 715
    [0.002899327, 0.001047, 0.0], // 720
    [0.00204919, 0.00074, 0.0], // 725
    [0.001439971, 0.00052, 0.0], // 730
    [0.0009999493, 0.0003611, 0.0], // 735
    [0.0006900786, 0.0002492, 0.0], // 740
    [0.0004760213, 0.0001719, 0.0], // 745
    [0.0003323011, 0.00012, 0.0], // 750
    [0.0002348261, 8.48e-05, 0.0], // 755
    [0.0001661505, 6e-05, 0.0], // 760
    [0.000117413, 4.24e-05, 0.0], // 765
    [8.307527e-05, 3e-05, 0.0], // 770
    [5.870652e-05, 2.12e-05, 0.0], // 775
    [4.150994e-05, 1.499e-05, 0.0], // 780
];

/// XYZ → linear sRGB (IEC 61966-2-1:1999, BT.709 primaries, D65).
const XYZ_TO_SRGB: [[f64; 3]; 3] = [
    [3.2406, -1.5372, -0.4986],
    [-0.9689, 1.8758, 0.0415],
    [0.0557, -0.2040, 1.0570],
];

/// x̄, ȳ, z̄ at λ (nm), 0 outside 380–780.
pub fn cie_xyz(lambda: f64) -> [f64; 3] {
    if !(LAMBDA_MIN..=LAMBDA_MAX).contains(&lambda) {
        return [0.0; 3];
    }
    let x = (lambda - LAMBDA_MIN) / STEP;
    let i = (x as usize).min(CIE_1931.len() - 2);
    let f = x - i as f64;
    let (a, b) = (CIE_1931[i], CIE_1931[i + 1]);
    [0, 1, 2].map(|k| a[k] + (b[k] - a[k]) * f)
}

const fn srgb_unscaled(xyz: [f64; 3]) -> [f64; 3] {
    let m = XYZ_TO_SRGB;
    [
        m[0][0] * xyz[0] + m[0][1] * xyz[1] + m[0][2] * xyz[2],
        m[1][0] * xyz[0] + m[1][1] * xyz[1] + m[1][2] * xyz[2],
        m[2][0] * xyz[0] + m[2][1] * xyz[1] + m[2][2] * xyz[2],
    ]
}

/// The mean of `srgb_unscaled(cie_xyz(λ))` over 380–780 nm: the integral of the piecewise
/// linear interpolant (the trapezoid rule on the table is exact for it) over the range.
const fn white_of_equal_energy() -> [f64; 3] {
    let mut sum = [0.0; 3];
    let last = CIE_1931.len() - 1;
    let mut i = 0;
    while i <= last {
        let w = if i == 0 || i == last { 0.5 } else { 1.0 };
        let rgb = srgb_unscaled(CIE_1931[i]);
        sum[0] += w * rgb[0];
        sum[1] += w * rgb[1];
        sum[2] += w * rgb[2];
        i += 1;
    }
    let n = last as f64;
    [sum[0] / n, sum[1] / n, sum[2] / n]
}

const WHITE: [f64; 3] = white_of_equal_energy();

/// The linear-sRGB colour of unit-power light at λ, scaled so that its mean over 380–780 nm
/// is [1, 1, 1] (see the module notes). Channels may be negative.
#[inline]
pub fn rgb_of(lambda: f64) -> [f64; 3] {
    let rgb = srgb_unscaled(cie_xyz(lambda));
    [rgb[0] / WHITE[0], rgb[1] / WHITE[1], rgb[2] / WHITE[2]]
}

/// The RGB channel light at λ is strongest in: the channel of an ior triple a spectral ray
/// takes.
pub fn dominant_channel(lambda: f64) -> usize {
    let c = rgb_of(lambda);
    if c[0] >= c[1] && c[0] >= c[2] {
        0
    } else if c[1] >= c[2] {
        1
    } else {
        2
    }
}

/// Index of refraction as a function of wavelength.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Dispersion {
    /// n(λ) = A + B / λ², λ in µm.
    Cauchy { a: f64, b: f64 },
    /// n(λ)² = 1 + Σ bᵢ λ² / (λ² − cᵢ), λ in µm, cᵢ in µm².
    Sellmeier { b: [f64; 3], c: [f64; 3] },
}

impl Dispersion {
    /// n at λ nm.
    #[inline]
    pub fn at(&self, lambda_nm: f64) -> f64 {
        let l = lambda_nm * 1e-3;
        let l2 = l * l;
        match *self {
            Dispersion::Cauchy { a, b } => a + b / l2,
            Dispersion::Sellmeier { b, c } => {
                let n2 = 1.0
                    + b[0] * l2 / (l2 - c[0])
                    + b[1] * l2 / (l2 - c[1])
                    + b[2] * l2 / (l2 - c[2]);
                n2.sqrt()
            }
        }
    }
}

/// The i-th of n wavelengths of a sample: stratum i of 380–780 nm, at fraction `jitter` of it.
#[inline]
pub fn stratified(i: usize, n: usize, jitter: f64) -> f64 {
    LAMBDA_MIN + (LAMBDA_MAX - LAMBDA_MIN) * ((i as f64 + jitter) / n as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_is_the_cie_1931_observer() {
        // ȳ peaks at 1 at 555 nm; the three functions have equal integrals (E is white:
        // x = y = 1/3), to the table's rounding.
        assert_eq!(cie_xyz(555.0)[1], 1.0);
        let sums = CIE_1931
            .iter()
            .fold([0.0; 3], |s, r| [s[0] + r[0], s[1] + r[1], s[2] + r[2]]);
        for s in sums {
            assert!((s - 21.3714).abs() < 1e-3, "{sums:?}");
        }
        assert_eq!(cie_xyz(300.0), [0.0; 3]);
    }

    #[test]
    fn the_mean_of_the_basis_over_the_range_is_white() {
        // Midpoint rule with many strata: converges to the exact mean [1, 1, 1].
        let n = 40_000;
        let mut sum = [0.0; 3];
        for i in 0..n {
            let c = rgb_of(stratified(i, n, 0.5));
            for k in 0..3 {
                sum[k] += c[k] / n as f64;
            }
        }
        for s in sum {
            assert!((s - 1.0).abs() < 1e-6, "{sum:?}");
        }
    }

    #[test]
    fn long_waves_are_red_short_blue_and_the_middle_green() {
        assert_eq!(dominant_channel(650.0), 0);
        assert_eq!(dominant_channel(530.0), 1);
        assert_eq!(dominant_channel(450.0), 2);
        assert!(
            rgb_of(500.0)[0] < 0.0,
            "spectral cyan is outside the sRGB gamut"
        );
    }

    #[test]
    fn bk7_sellmeier_gives_its_catalogue_index() {
        // Schott N-BK7: n_d = 1.5168, n_F (486.1 nm) = 1.5224, n_C (656.3 nm) = 1.5143.
        let bk7 = Dispersion::Sellmeier {
            b: [1.03961212, 0.231792344, 1.01046945],
            c: [0.00600069867, 0.0200179144, 103.560653],
        };
        assert!((bk7.at(LAMBDA_D) - 1.5168).abs() < 1e-4);
        assert!((bk7.at(486.1327) - 1.5224).abs() < 1e-4);
        assert!((bk7.at(656.2725) - 1.5143).abs() < 1e-4);
        let cauchy = Dispersion::Cauchy { a: 1.5, b: 0.004 };
        assert!((cauchy.at(500.0) - 1.516).abs() < 1e-12);
    }
}
