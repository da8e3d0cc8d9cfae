//! Spectral dispersion: `ior` as a Cauchy or Sellmeier formula, `render.wavelengths` rays per
//! refraction, each with its wavelength in the ray tree and Snell's law at that wavelength.

use raytree::material::spectrum::{LAMBDA_MAX, LAMBDA_MIN};
use raytree::render::{Node, RayKind};
use raytree::{Scene, render, trace_pixel};
use serde_json::{Value, json};

fn scene(v: Value) -> Scene {
    Scene::from_json(&v.to_string()).expect("valid scene")
}

fn ball(ior: Value, wavelengths: u32) -> Value {
    json!({
        "camera": {"eye": [0, 0, -5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 30, "width": 16, "height": 16},
        "render": {"wavelengths": wavelengths, "max_depth": 4},
        "background": [0.4, 0.5, 0.7],
        "lights": [{"type": "point", "position": [3, 4, -5]}],
        "materials": {"glass": {"diffuse": 0, "specular": 0.05, "transmission": 0.95, "ior": ior},
                      "floor": {"texture": {"type": "checker", "size": 0.5}}},
        "objects": [
            {"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "glass"},
            {"type": "plane", "normal": [0, 1, 0], "offset": 1, "material": "floor"}
        ]
    })
}

fn sellmeier_bk7() -> Value {
    json!({"sellmeier": {"b": [1.03961212, 0.231792344, 1.01046945], "c": [0.00600069867, 0.0200179144, 103.560653]}})
}

fn n_bk7(lambda_nm: f64) -> f64 {
    let (b, c) = (
        [1.03961212, 0.231792344, 1.01046945],
        [0.00600069867, 0.0200179144, 103.560653],
    );
    let l2 = (lambda_nm / 1000.0).powi(2);
    (1.0 + (0..3).map(|i| b[i] * l2 / (l2 - c[i])).sum::<f64>()).sqrt()
}

fn refractions(n: &Node) -> Vec<&Node> {
    n.children
        .iter()
        .filter(|c| c.kind == RayKind::Refraction)
        .collect()
}

#[test]
fn a_spectral_refraction_splits_into_one_ray_per_wavelength_stratum() {
    let s = scene(ball(sellmeier_bk7(), 12));
    let t = trace_pixel(&s.world, 8, 8);
    let root = &t.samples[0].ray;
    let split = refractions(root);
    assert_eq!(split.len(), 12);
    let width = (LAMBDA_MAX - LAMBDA_MIN) / 12.0;
    for (i, r) in split.iter().enumerate() {
        let l = r.wavelength.expect("a spectral ray has a wavelength");
        let stratum = LAMBDA_MIN + width * i as f64;
        assert!(l >= stratum && l < stratum + width, "ray {i} at {l} nm");
        assert_eq!(r.channel, None);
        // Snell's law at the ray's own wavelength.
        let ior = r.ior.as_ref().unwrap();
        assert_eq!(ior.from, 1.0);
        assert!(
            (ior.to - n_bk7(l)).abs() < 1e-12,
            "{} vs {}",
            ior.to,
            n_bk7(l)
        );
        let n = root.hit.as_ref().unwrap().normal;
        let (d, o) = (root.direction, r.direction);
        let sin = |v: [f64; 3]| {
            let c = v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
            (1.0 - c * c).max(0.0).sqrt()
        };
        assert!((sin(d) * ior.from - sin(o) * ior.to).abs() < 1e-12);
        // Further down, the ray keeps its wavelength and never splits again.
        let mut stack = vec![*r];
        while let Some(m) = stack.pop() {
            assert_eq!(m.wavelength, Some(l));
            assert!(refractions(m).len() <= 1);
            stack.extend(m.children.iter());
        }
    }
    // Short waves bend more.
    assert!(split[0].ior.as_ref().unwrap().to > split[11].ior.as_ref().unwrap().to);
}

#[test]
fn the_wavelengths_are_a_function_of_the_seed_and_the_sample() {
    let s = scene(ball(json!({"cauchy": [1.5, 0.01]}), 8));
    let lambdas = |s: &Scene, x, y| -> Vec<f64> {
        refractions(&trace_pixel(&s.world, x, y).samples[0].ray)
            .iter()
            .map(|r| r.wavelength.unwrap())
            .collect()
    };
    assert_eq!(lambdas(&s, 8, 8), lambdas(&s, 8, 8));
    assert_ne!(lambdas(&s, 8, 8), lambdas(&s, 7, 8), "jittered per sample");
    let mut other = ball(json!({"cauchy": [1.5, 0.01]}), 8);
    other["render"]["seed"] = json!(9);
    assert_ne!(lambdas(&s, 8, 8), lambdas(&scene(other), 8, 8));
}

#[test]
fn without_dispersion_the_wavelengths_recombine_to_the_plain_image() {
    // Cauchy with B = 0: every wavelength takes the same path, and the weights of the
    // wavelengths (the CIE observer in linear sRGB, white-balanced to E) sum to about white.
    let plain = render(&scene(ball(json!(1.5), 1)).world, Default::default()).unwrap();
    let spectral = render(
        &scene(ball(json!({"cauchy": [1.5, 0.0]}), 32)).world,
        Default::default(),
    )
    .unwrap();
    let mut worst: f64 = 0.0;
    for (a, b) in plain.pixels.iter().zip(&spectral.pixels) {
        for c in 0..3 {
            worst = worst.max((a.0[c] - b.0[c]).abs());
        }
    }
    assert!(worst < 0.03, "worst channel difference {worst}");
    assert!(worst > 0.0, "the spectral path was taken");
}

#[test]
fn the_ray_tree_of_a_spectral_pixel_sums_to_its_colour() {
    let s = scene(ball(sellmeier_bk7(), 16));
    fn check(n: &Node) {
        if n.terminated.is_some() {
            return; // the background (or a light), no local term
        }
        let mut sum = n.local.0;
        for c in &n.children {
            for (k, s) in sum.iter_mut().enumerate() {
                *s += c.coefficient.0[k] * c.color.0[k];
            }
            check(c);
        }
        for k in 0..3 {
            assert!(
                (sum[k] - n.color.0[k]).abs() < 1e-12,
                "{sum:?} vs {:?}",
                n.color.0
            );
        }
    }
    for (x, y) in [(8, 8), (5, 9), (11, 4)] {
        let t = trace_pixel(&s.world, x, y);
        check(&t.samples[0].ray);
        assert_eq!(t.color, raytree::render::pixel_color(&s.world, x, y));
    }
}

#[test]
fn spectral_iors_are_validated_at_their_path() {
    let bad = |ior: Value, path: &str| {
        let e = Scene::from_json(&ball(ior, 16).to_string()).expect_err("refused");
        assert_eq!(e.path, path, "{e}");
    };
    // A resonance at 0.3 µm² (548 nm) inside the visible range.
    bad(
        json!({"sellmeier": {"b": [1, 0, 0], "c": [0.3, 0, 0]}}),
        "materials.glass.ior.sellmeier.c[0]",
    );
    bad(
        json!({"sellmeier": {"b": [-1, 0, 0], "c": [0.01, 0, 0]}}),
        "materials.glass.ior.sellmeier.b[0]",
    );
    bad(json!({"cauchy": [-2, 0.01]}), "materials.glass.ior");
    bad(json!({"cauchy": [1.5]}), "materials.glass.ior.cauchy");
    bad(json!({"abbe": [1.5, 60]}), "materials.glass.ior.abbe");
    let mut v = ball(json!(1.5), 16);
    v["render"]["wavelengths"] = json!(0);
    let e = Scene::from_json(&v.to_string()).expect_err("refused");
    assert_eq!(e.path, "render.wavelengths");
}
