//! `raytree bench`: every figure of BENCHMARKS.md from one command.

use super::{bumpy_sphere_mesh, sphereflake, sphereflake_count};
use crate::accel::{Bvh, Visit};
use crate::math::Rgb;
use crate::math::{Aabb, DVec3, Ray, Rng};
use crate::render::record::{HitRecord, NodeStart, Recorder, ShadowRecord};
use crate::render::tree::Termination;
use crate::render::{RenderControl, World, render, render_with};
use crate::scene::desc::{MeshDesc, ObjectDesc, SceneDesc};
use crate::scene::{Limits, Scene};
use rayon::prelude::*;
use std::fmt::Write;
use std::time::Instant;

#[derive(Clone, Debug)]
pub struct BenchOptions {
    /// Fewer repetitions and smaller sizes (a smoke run).
    pub quick: bool,
    /// Repetitions per figure; the best is reported.
    pub repeat: u32,
}

pub(super) fn best_of<T>(n: u32, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut best = f64::INFINITY;
    let mut last = None;
    for _ in 0..n.max(1) {
        let t = Instant::now();
        let r = f();
        best = best.min(t.elapsed().as_secs_f64());
        last = Some(r);
    }
    (best, last.expect("ran at least once"))
}

fn compile(v: &serde_json::Value) -> Scene {
    match Scene::from_json(&v.to_string()) {
        Ok(s) => s,
        Err(e) => panic!("benchmark scene: {e}"),
    }
}

/// A recorder whose hooks are real (not inlined) calls doing nothing: what the render path
/// would pay for the recording hooks if `NoRecord`'s did not compile away.
#[derive(Default)]
struct OpaqueRecorder;

impl Recorder for OpaqueRecorder {
    const RECORDS: bool = false;
    #[inline(never)]
    fn begin(&mut self, s: NodeStart<'_>) {
        std::hint::black_box(&s);
    }
    #[inline(never)]
    fn hit(&mut self, h: HitRecord<'_>) {
        std::hint::black_box(&h);
    }
    #[inline(never)]
    fn shadow(&mut self, s: ShadowRecord) {
        std::hint::black_box(&s);
    }
    #[inline(never)]
    fn local(&mut self, l: Rgb) {
        std::hint::black_box(&l);
    }
    #[inline(never)]
    fn end(&mut self, c: Rgb, t: Option<Termination>) {
        std::hint::black_box((&c, &t));
    }
}

pub fn run(opts: &BenchOptions) -> String {
    let mut out = String::new();
    let threads = rayon::current_num_threads();
    let _ = writeln!(
        out,
        "raytree bench: {threads} threads, best of {}\n",
        opts.repeat
    );
    mesh_section(opts, &mut out);
    scenes_section(opts, &mut out);
    scaling_section(opts, &mut out);
    recorder_section(opts, &mut out);
    specialised_section(opts, &mut out);
    precision_section(opts, &mut out);
    out
}

/// f32 against f64 for the ray–sphere test (the most common primitive): speed on the same
/// rays, and the error of the hit point far from the origin, where the stress suite works.
fn precision_section(opts: &BenchOptions, out: &mut String) {
    let n = if opts.quick { 200_000 } else { 2_000_000 };
    let _ = writeln!(
        out,
        "## Precision: the ray–sphere test in f32 and f64 ({n} rays)\n"
    );
    let _ = writeln!(
        out,
        "| scene offset | f64 Mrays/s | f32 Mrays/s | f64 worst hit error / radius | f32 worst hit error / radius |\n| --- | --- | --- | --- | --- |"
    );
    for offset in [0.0, 1e4, 1e6] {
        let c = DVec3::splat(offset);
        let r = 0.5;
        let mut rng = Rng::for_pixel(77, 0, 0);
        let rays: Vec<(DVec3, DVec3)> = (0..n)
            .map(|_| {
                let o = c + DVec3::new(rng.next_f64() - 0.5, rng.next_f64() - 0.5, -5.0);
                let target =
                    c + (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5) * 0.6;
                (o, (target - o).normalize())
            })
            .collect();
        let s64 = crate::geometry::Sphere {
            center: c,
            radius: r,
        };
        let (t64, hits64) = best_of(opts.repeat, || {
            rays.iter()
                .map(|(o, d)| s64.intersect(&Ray::new(*o, *d), f64::INFINITY).map(|h| h.t))
                .collect::<Vec<_>>()
        });
        let cf = c.as_vec3();
        let (t32, hits32) = best_of(opts.repeat, || {
            rays.iter()
                .map(|(o, d)| {
                    // The same stable formulation, in f32.
                    let (o, d) = (o.as_vec3(), d.as_vec3());
                    let f = o - cf;
                    let b = -f.dot(d);
                    let l = f + d * b;
                    let disc = (r as f32 - l.length()) * (r as f32 + l.length());
                    if disc < 0.0 {
                        return None;
                    }
                    let cc = (f.length() - r as f32) * (f.length() + r as f32);
                    let q = b + disc.sqrt().copysign(b);
                    let t = (cc / q).min(q);
                    (t > 0.0).then_some(t)
                })
                .collect::<Vec<Option<f32>>>()
        });
        // Error of each hit point's distance from the sphere, relative to the radius.
        let err = |o: DVec3, d: DVec3, t: f64| (((o + d * t) - c).length() - r).abs() / r;
        let mut worst64: f64 = 0.0;
        let mut worst32: f64 = 0.0;
        for (i, (o, d)) in rays.iter().enumerate() {
            if let Some(t) = hits64[i] {
                worst64 = worst64.max(err(*o, *d, t));
            }
            match (hits32[i], hits64[i]) {
                (Some(t), _) => worst32 = worst32.max(err(*o, *d, t as f64)),
                (None, Some(_)) => worst32 = worst32.max(1.0),
                _ => {}
            }
        }
        let _ = writeln!(
            out,
            "| {offset:e} | {:.1} | {:.1} | {worst64:.1e} | {worst32:.1e} |",
            n as f64 / t64 / 1e6,
            n as f64 / t32 / 1e6
        );
    }
    let _ = writeln!(out);
}

/// The tracer's per-scene shortcuts against the general path (identical images, see
/// tests/render/specialised.rs): shadow feelers not cast, and time.
fn specialised_section(opts: &BenchOptions, out: &mut String) {
    let _ = writeln!(
        out,
        "## Specialised paths against the general one (640×480)\n"
    );
    let _ = writeln!(
        out,
        "| scene | what is skipped | shadow rays general → specialised | time general → specialised |\n| --- | --- | --- | --- |"
    );
    let ball_and_box = serde_json::json!({
        "camera": {"eye": [0, 2, -6], "look_at": [0, 0.8, 0], "up": [0, 1, 0], "fov_y": 45, "width": 640, "height": 480},
        "lights": [{"type": "point", "position": [0, 8, -2]}, {"type": "point", "position": [-6, 3, -4], "color": [0.4, 0.4, 0.4]}],
        "materials": {"m": {"color": [0.8, 0.3, 0.2], "specular": 0.3}, "floor": {"color": [0.8, 0.8, 0.8]}},
        "objects": [
            {"type": "plane", "normal": [0, 1, 0], "material": "floor"},
            {"type": "sphere", "center": [-1, 1.01, 0], "radius": 1, "material": "m"},
            {"type": "box", "min": [1.5, 0.01, -0.5], "max": [2.5, 1, 0.5], "material": "m"}
        ]
    });
    let text = std::fs::read_to_string("scenes/polyhedra.json").unwrap_or_default();
    let mut cases: Vec<(&str, &str, serde_json::Value)> = vec![
        (
            "ball and box over a floor",
            "feelers from surfaces nothing can shadow; opaque shadow test",
            ball_and_box,
        ),
        (
            "sphereflake 3",
            "opaque shadow test (no material lookups)",
            sphereflake(3, 640, 480),
        ),
    ];
    if let Ok(mut v) = serde_json::from_str::<serde_json::Value>(&text) {
        v["render"]["samples"] = serde_json::json!(1);
        cases.push(("polyhedra", "feelers from surfaces nothing can shadow", v));
    }
    for (name, what, v) in cases {
        let s = compile(&v);
        let mut general = s.world.clone();
        general.features = crate::render::world::Features::general(general.objects.len());
        let (tg, ig) = best_of(opts.repeat, || {
            render(&general, Default::default()).expect("not cancelled")
        });
        let (ts, is) = best_of(opts.repeat, || {
            render(&s.world, Default::default()).expect("not cancelled")
        });
        let _ = writeln!(
            out,
            "| {name} | {what} | {} → {} ({:+.0}%) | {tg:.3} s → {ts:.3} s ({:+.0}%) |",
            ig.stats.rays.shadow,
            is.stats.rays.shadow,
            (is.stats.rays.shadow as f64 / ig.stats.rays.shadow.max(1) as f64 - 1.0) * 100.0,
            (ts / tg - 1.0) * 100.0
        );
    }
    let _ = writeln!(out);
}

/// A benchmark section: the table it prints, row by row.
fn mesh_section(opts: &BenchOptions, out: &mut String) {
    let n = if opts.quick { 100 } else { 707 };
    let (pos, tris) = bumpy_sphere_mesh(n, n);
    let ntri = tris.len();
    let mut desc: SceneDesc = serde_json::from_value(serde_json::json!({
        "camera": {"eye": [0, 0.4, -3.2], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_y": 40, "width": 1024, "height": 1024},
        "materials": {"m": {}},
        "objects": []
    }))
    .expect("bench scene");
    desc.objects
        .push(ObjectDesc::Mesh(MeshDesc::arrays(pos, tris, "m")));
    let (compile_s, scene) = best_of(1, || {
        Scene::from_desc(desc.clone(), &Limits::default()).expect("mesh scene")
    });
    let w = &scene.world;
    let g = &w.geometry;
    let bounds: Vec<Aabb> = (0..g.tris.len())
        .map(|i| Aabb::from_points(g.tri_vertices(i)))
        .collect();
    let (build_s, _) = best_of(opts.repeat, || Bvh::build(&bounds));
    let bytes = g.tris.len()
        * (std::mem::size_of::<[u32; 3]>() + std::mem::size_of::<crate::render::world::TriInfo>())
        + g.positions.len() * std::mem::size_of::<DVec3>()
        + g.bvh.memory_bytes()
        + g.prims.len() * 4;
    let _ = writeln!(out, "## Mesh: {ntri} triangles (bumpy sphere)\n");
    let _ = writeln!(out, "| figure | value |\n| --- | --- |");
    let _ = writeln!(
        out,
        "| BVH build (binned SAH, parallel) | {:.3} s |",
        build_s
    );
    let _ = writeln!(
        out,
        "| whole scene compile (validation + BVH) | {:.3} s |",
        compile_s
    );
    let _ = writeln!(
        out,
        "| BVH nodes | {} ({} bytes each) |",
        g.bvh.node_count(),
        g.bvh.memory_bytes() / g.bvh.node_count().max(1)
    );
    let _ = writeln!(
        out,
        "| mesh + BVH memory | {:.1} bytes/triangle |",
        bytes as f64 / ntri as f64
    );

    let side = if opts.quick { 256 } else { 1024 };
    let cam = crate::camera::Camera::new(
        DVec3::new(0.0, 0.4, -3.2),
        DVec3::ZERO,
        DVec3::Y,
        40.0,
        side,
        side,
    );
    let (coh_s, hits) = best_of(opts.repeat, || {
        (0..side)
            .into_par_iter()
            .map(|y| {
                (0..side)
                    .filter(|&x| {
                        g.closest(&cam.ray(x as f64 + 0.5, y as f64 + 0.5), f64::INFINITY)
                            .is_some()
                    })
                    .count()
            })
            .sum::<usize>()
    });
    let coherent = (side * side) as f64;
    let _ = writeln!(
        out,
        "| closest hit, coherent camera rays | {:.2} M rays/s ({} of {} hit) |",
        coherent / coh_s / 1e6,
        hits,
        side * side
    );
    // The same rays 8×8 pixels a packet, as the renderer traces camera rays.
    let (pkt_s, pkt_hits) = best_of(opts.repeat, || {
        (0..side / 8)
            .into_par_iter()
            .map(|by| {
                let mut rays = [cam.ray(0.5, 0.5); crate::accel::PACKET];
                let mut found = [None; crate::accel::PACKET];
                (0..side / 8)
                    .map(|bx| {
                        for (k, r) in rays.iter_mut().enumerate() {
                            let (x, y) = (bx * 8 + k as u32 % 8, by * 8 + k as u32 / 8);
                            *r = cam.ray(x as f64 + 0.5, y as f64 + 0.5);
                        }
                        g.closest_packet(&rays, &mut found);
                        found.iter().filter(|h| h.is_some()).count()
                    })
                    .sum::<usize>()
            })
            .sum::<usize>()
    });
    let _ = writeln!(
        out,
        "| closest hit, the same rays in packets of 8×8 | {:.2} M rays/s ({} hit) |",
        coherent / pkt_s / 1e6,
        pkt_hits
    );
    let rays = random_rays(if opts.quick { 100_000 } else { 1_000_000 });
    let (inc_s, _) = best_of(opts.repeat, || {
        rays.par_iter()
            .filter(|r| g.closest(r, f64::INFINITY).is_some())
            .count()
    });
    let _ = writeln!(
        out,
        "| closest hit, incoherent random rays | {:.2} M rays/s |",
        rays.len() as f64 / inc_s / 1e6
    );
    let (any_s, _) = best_of(opts.repeat, || {
        rays.par_iter()
            .filter(|r| g.each_hit(r, f64::INFINITY, |_, _| Visit::Stop))
            .count()
    });
    let _ = writeln!(
        out,
        "| any hit, incoherent random rays | {:.2} M rays/s |\n",
        rays.len() as f64 / any_s / 1e6
    );
}

/// Rays from a sphere of radius 3 towards random points within the unit ball.
fn random_rays(n: usize) -> Vec<Ray> {
    let mut rng = Rng::for_pixel(42, 0, 0);
    let mut sphere = || loop {
        let p = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 2.0 - 1.0;
        if p.length_squared() <= 1.0 && p.length_squared() > 1e-6 {
            return p;
        }
    };
    (0..n)
        .map(|_| {
            let o = sphere().normalize() * 3.0;
            let t = sphere();
            Ray::new(o, (t - o).normalize())
        })
        .collect()
}

fn render_figure(opts: &BenchOptions, w: &World) -> (f64, u64) {
    let (s, img) = best_of(opts.repeat, || {
        render(w, Default::default()).expect("not cancelled")
    });
    (s, img.stats.rays.total())
}

/// `render_figure`, and the best time with camera rays traced one by one.
fn render_figures(opts: &BenchOptions, w: &World) -> (f64, u64, f64) {
    let (s, rays) = render_figure(opts, w);
    let single = RenderControl {
        single_rays: true,
        ..Default::default()
    };
    let (s1, _) = best_of(opts.repeat, || render(w, single).expect("not cancelled"));
    (s, rays, s1)
}

fn scenes_section(opts: &BenchOptions, out: &mut String) {
    let _ = writeln!(
        out,
        "## Scenes\n\n| scene | primitives | size | time | rays | M rays/s | time, camera rays one by one |\n| --- | --- | --- | --- | --- | --- | --- |"
    );
    let sizes: &[(u32, u32)] = if opts.quick {
        &[(160, 120)]
    } else {
        &[(640, 480), (1280, 960)]
    };
    let levels: &[u32] = if opts.quick { &[3] } else { &[3, 4, 5] };
    for &level in levels {
        for &(w, h) in sizes {
            let s = compile(&sphereflake(level, w, h));
            let (t, rays, t1) = render_figures(opts, &s.world);
            let _ = writeln!(
                out,
                "| sphereflake {level} | {} | {w}×{h} | {t:.3} s | {rays} | {:.2} | {t1:.3} s |",
                sphereflake_count(level) + 1,
                rays as f64 / t / 1e6
            );
        }
    }
    for (name, full) in [("whitted", (1920, 1080)), ("mesh", (1280, 960))] {
        let path = format!("scenes/{name}.json");
        let text = std::fs::read_to_string(&path).unwrap_or_default();
        let Ok(mut desc) = serde_json::from_str::<SceneDesc>(&text) else {
            continue;
        };
        (desc.camera.width, desc.camera.height) = if opts.quick { (192, 108) } else { full };
        let (w, h) = (desc.camera.width, desc.camera.height);
        if let Ok(s) = Scene::from_desc(desc, &Limits::default()) {
            let prims = s.world.geometry.prims.len() + s.world.geometry.planes.len();
            let (t, rays, t1) = render_figures(opts, &s.world);
            let _ = writeln!(
                out,
                "| {name} | {prims} | {w}×{h} | {t:.3} s | {rays} | {:.2} | {t1:.3} s |",
                rays as f64 / t / 1e6
            );
        }
    }
    let _ = writeln!(out);
}

fn scaling_section(opts: &BenchOptions, out: &mut String) {
    let _ = writeln!(
        out,
        "## Time against primitive count (sphereflake, 320×240)\n\n| level | spheres | time | µs per ray |\n| --- | --- | --- | --- |"
    );
    let top = if opts.quick { 3 } else { 5 };
    for level in 0..=top {
        let s = compile(&sphereflake(level, 320, 240));
        let (t, rays) = render_figure(opts, &s.world);
        let _ = writeln!(
            out,
            "| {level} | {} | {t:.4} s | {:.3} |",
            sphereflake_count(level),
            t / rays as f64 * 1e6 * rayon::current_num_threads() as f64
        );
    }
    let _ = writeln!(out);
}

fn recorder_section(opts: &BenchOptions, out: &mut String) {
    let s = compile(&sphereflake(if opts.quick { 2 } else { 4 }, 640, 480));
    let (t_no, _) = best_of(opts.repeat, || {
        render(&s.world, Default::default()).expect("not cancelled")
    });
    let (t_op, _) = best_of(opts.repeat, || {
        render_with::<OpaqueRecorder>(&s.world, Default::default()).expect("not cancelled")
    });
    let _ = writeln!(
        out,
        "## The cost of ray-tree recording on the render path (sphereflake 4, 640×480)\n"
    );
    let _ = writeln!(out, "| recorder | time |\n| --- | --- |");
    let _ = writeln!(out, "| `NoRecord` (the render path) | {t_no:.3} s |");
    let _ = writeln!(
        out,
        "| hooks as real calls that do nothing | {t_op:.3} s ({:+.1}%) |\n",
        (t_op / t_no - 1.0) * 100.0
    );
}
