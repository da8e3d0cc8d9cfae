//! `raytree bench-rays`: closest-hit and any-hit throughput on a million-triangle mesh, for
//! ray sets that can also be written to files, so that another ray tracer (Embree, in
//! `bench/embree/`) traces the very same rays through the very same mesh.
//!
//! Files of `--export DIR` (little-endian, no header): `positions.f64` (n × 3), `triangles.u32`
//! (m × 3), and per ray set `rays-NAME.f64` (k × 6: origin, unit direction).

use super::bumpy_sphere_mesh;
use crate::accel::PACKET;
use crate::camera::Camera;
use crate::math::{DVec3, Ray, Rng};
use crate::render::world::Hit;
use crate::scene::desc::{CameraDesc, MeshDesc, ObjectDesc, RenderDesc, SceneDesc};
use crate::scene::{Limits, Scene};
use rayon::prelude::*;
use std::fmt::Write;
use std::path::Path;
use std::time::Instant;

/// Which mesh: the bumpy sphere of `raytree bench`, or a heightfield seen at a slant that
/// fills the frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum BenchMesh {
    Sphere,
    Heightfield,
}

pub struct RaySet {
    pub name: &'static str,
    pub rays: Vec<[f64; 6]>,
}

const WIDTH: u32 = 1920;
const HEIGHT: u32 = 1080;

fn heightfield(n: u32) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let mut pos = Vec::with_capacity(((n + 1) * (n + 1)) as usize);
    for j in 0..=n {
        for i in 0..=n {
            let (x, z) = (
                i as f64 / n as f64 * 2.0 - 1.0,
                j as f64 / n as f64 * 2.0 - 1.0,
            );
            let y = 0.08 * (9.0 * x).sin() * (7.0 * z).cos() + 0.03 * (31.0 * x + 17.0 * z).sin();
            pos.push([x, y, z]);
        }
    }
    let mut tris = Vec::with_capacity((2 * n * n) as usize);
    for j in 0..n {
        for i in 0..n {
            let a = j * (n + 1) + i;
            let (b, c, d) = (a + 1, a + n + 1, a + n + 2);
            tris.push([a, c, b]);
            tris.push([b, c, d]);
        }
    }
    (pos, tris)
}

/// Where the camera of `which` looks from and at: the view that fills the frame.
fn view(which: BenchMesh) -> CameraDesc {
    let (eye, look_at, fov_y) = match which {
        BenchMesh::Sphere => ([0.0, 0.4, -3.2], [0.0; 3], 40.0),
        BenchMesh::Heightfield => ([0.0, 1.1, -1.6], [0.0, -0.1, 0.1], 45.0),
    };
    CameraDesc {
        eye,
        look_at,
        up: [0.0, 1.0, 0.0],
        fov_y,
        width: WIDTH,
        height: HEIGHT,
    }
}

/// The triangles of the default benchmark mesh: about a million (707 × 707 cells of two).
pub const DEFAULT_TRIANGLES: usize = 1_000_000;

/// The mesh of about `triangles` triangles (two a cell of a square grid) and the camera that
/// looks at it.
pub fn mesh(which: BenchMesh, triangles: usize) -> (Vec<[f64; 3]>, Vec<[u32; 3]>, Camera) {
    let n = ((triangles as f64 / 2.0).sqrt().round() as u32).max(1);
    let (p, t) = match which {
        BenchMesh::Sphere => bumpy_sphere_mesh(n, n),
        BenchMesh::Heightfield => heightfield(n),
    };
    let v = view(which);
    let cam = Camera::new(
        DVec3::from(v.eye),
        DVec3::from(v.look_at),
        DVec3::from(v.up),
        v.fov_y,
        v.width,
        v.height,
    );
    (p, t, cam)
}

/// Side of the square blocks of pixels whose camera rays are listed together (one packet).
const BLOCK: u32 = 8;

/// Camera rays through every pixel centre (coherent), block by block of 8×8 pixels (the
/// blocks in rows, the pixels of a block in rows), and a million random rays between points
/// of the mesh's neighbourhood (incoherent).
pub fn ray_sets(cam: &Camera) -> Vec<RaySet> {
    let mut camera = Vec::with_capacity((WIDTH * HEIGHT) as usize);
    for by in (0..HEIGHT).step_by(BLOCK as usize) {
        for bx in (0..WIDTH).step_by(BLOCK as usize) {
            for y in by..(by + BLOCK).min(HEIGHT) {
                for x in bx..(bx + BLOCK).min(WIDTH) {
                    let r = cam.ray(x as f64 + 0.5, y as f64 + 0.5);
                    camera.push([
                        r.origin.x, r.origin.y, r.origin.z, r.dir.x, r.dir.y, r.dir.z,
                    ]);
                }
            }
        }
    }
    let mut rng = Rng::for_pixel(42, 0, 0);
    let mut ball = || loop {
        let p = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 2.0 - 1.0;
        if p.length_squared() <= 1.0 && p.length_squared() > 1e-6 {
            return p;
        }
    };
    let random = (0..1_000_000)
        .map(|_| {
            let o = ball().normalize() * 3.0;
            let d = (ball() - o).normalize();
            [o.x, o.y, o.z, d.x, d.y, d.z]
        })
        .collect();
    vec![
        RaySet {
            name: "camera",
            rays: camera,
        },
        RaySet {
            name: "random",
            rays: random,
        },
    ]
}

fn write_f64s(path: &Path, v: impl Iterator<Item = f64>) -> std::io::Result<()> {
    let bytes: Vec<u8> = v.flat_map(f64::to_le_bytes).collect();
    std::fs::write(path, bytes)
}

/// Write the mesh and the ray sets to `dir`; and the view `run` renders as a scene
/// (`view.json`, its mesh the binary PLY `view.ply`), for `raytree render`.
pub fn export(which: BenchMesh, triangles: usize, dir: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    let (pos, tris, cam) = mesh(which, triangles);
    write_f64s(&dir.join("positions.f64"), pos.iter().flatten().copied())?;
    let bytes: Vec<u8> = tris
        .iter()
        .flatten()
        .flat_map(|v| v.to_le_bytes())
        .collect();
    std::fs::write(dir.join("triangles.u32"), bytes)?;
    write_view(which, &pos, &tris, dir)?;
    for set in ray_sets(&cam) {
        write_f64s(
            &dir.join(format!("rays-{}.f64", set.name)),
            set.rays.iter().flatten().copied(),
        )?;
    }
    Ok(())
}

/// A mesh as a binary little-endian PLY: f64 vertices, u8-counted u32 faces.
pub fn binary_ply(pos: &[[f64; 3]], tris: &[[u32; 3]]) -> Vec<u8> {
    let mut ply = format!(
        "ply\nformat binary_little_endian 1.0\nelement vertex {}\nproperty double x\n\
         property double y\nproperty double z\nelement face {}\n\
         property list uchar uint vertex_indices\nend_header\n",
        pos.len(),
        tris.len()
    )
    .into_bytes();
    ply.reserve(pos.len() * 24 + tris.len() * 13);
    ply.extend(pos.iter().flatten().flat_map(|v| v.to_le_bytes()));
    for t in tris {
        ply.push(3);
        ply.extend(t.iter().flat_map(|v| v.to_le_bytes()));
    }
    ply
}

/// The scene `run` renders, written as files: `view.ply` (binary, f64 positions) and
/// `view.json`.
fn write_view(
    which: BenchMesh,
    pos: &[[f64; 3]],
    tris: &[[u32; 3]],
    dir: &Path,
) -> std::io::Result<()> {
    std::fs::write(dir.join("view.ply"), binary_ply(pos, tris))?;
    let desc = view_scene(which, Vec::new());
    let mut json = serde_json::to_value(&desc).map_err(std::io::Error::other)?;
    json["objects"] = serde_json::json!([{"type": "mesh", "file": "view.ply", "material": "m"}]);
    std::fs::write(dir.join("view.json"), json.to_string())
}

/// The camera's view, primary rays only, no lights, of `objects`: a render of it casts the
/// camera set's rays (pixel centres) through the whole render path, the trivial shade and the
/// image.
fn view_scene(which: BenchMesh, objects: Vec<ObjectDesc>) -> SceneDesc {
    SceneDesc {
        camera: view(which),
        render: RenderDesc {
            max_depth: 0,
            ..Default::default()
        },
        background: [0.0; 3],
        ambient: [0.1; 3],
        lights: Vec::new(),
        materials: [("m".to_owned(), Default::default())].into_iter().collect(),
        objects,
        instances: Vec::new(),
    }
}

/// Rays per second over `rays` on the rayon pool, best of `repeat`, and how many hit:
/// `hits(chunk)` traces a chunk of rays and counts its hits.
fn rate_chunks(rays: &[Ray], repeat: u32, hits: impl Fn(&[Ray]) -> usize + Sync) -> (f64, usize) {
    let mut best = f64::INFINITY;
    let mut n = 0;
    for _ in 0..repeat.max(1) {
        let t = Instant::now();
        n = rays.par_chunks(4096).map(&hits).sum();
        best = best.min(t.elapsed().as_secs_f64());
    }
    (rays.len() as f64 / best, n)
}

/// `rate_chunks` for a test of one ray.
fn rate(rays: &[Ray], repeat: u32, f: impl Fn(&Ray) -> bool + Sync) -> (f64, usize) {
    rate_chunks(rays, repeat, |c| c.iter().filter(|r| f(r)).count())
}

/// `rate_chunks` for a tracer of packets: `f(rays, hits)` over consecutive runs of `PACKET` rays.
fn rate_packets(
    rays: &[Ray],
    repeat: u32,
    f: impl Fn(&[Ray], &mut [Option<Hit>]) + Sync,
) -> (f64, usize) {
    rate_chunks(rays, repeat, |c| {
        let mut out = [None; PACKET];
        c.chunks(PACKET)
            .map(|p| {
                f(p, &mut out);
                out[..p.len()].iter().filter(|h| h.is_some()).count()
            })
            .sum()
    })
}

/// Trace the ray sets through the mesh: closest hit for every set, any hit for the random one.
/// `every` > 1 keeps every n-th ray of each set (for instruction counts under callgrind).
///
/// A benchmark: the table's rows, one ray set after another.
pub fn run(which: BenchMesh, triangles: usize, repeat: u32, every: usize) -> String {
    let (pos, tris, cam) = mesh(which, triangles);
    let ntri = tris.len();
    let desc = view_scene(
        which,
        vec![ObjectDesc::Mesh(MeshDesc::arrays(pos, tris, "m"))],
    );
    let t = Instant::now();
    let scene = match Scene::from_desc(desc, &Limits::default()) {
        Ok(s) => s,
        Err(e) => return format!("benchmark mesh refused: {e}\n"),
    };
    let build = t.elapsed().as_secs_f64();
    let g = &scene.world.geometry;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "raytree: {which:?} mesh, {ntri} triangles, scene compiled in {build:.3} s, {} threads, best of {repeat}, traversal in {}",
        rayon::current_num_threads(),
        crate::accel::isa_name()
    );
    for set in ray_sets(&cam) {
        let rays: Vec<Ray> = set
            .rays
            .iter()
            .map(|r| Ray::new(DVec3::new(r[0], r[1], r[2]), DVec3::new(r[3], r[4], r[5])))
            .collect();
        let rays: Vec<Ray> = if set.name == "camera" {
            // Whole blocks (packets) kept, so that a thinned set is as coherent as the whole.
            rays.chunks(PACKET)
                .step_by(every.max(1))
                .flatten()
                .copied()
                .collect()
        } else {
            rays.into_iter().step_by(every.max(1)).collect()
        };
        if set.name == "camera" {
            let (packets, hits) = rate_packets(&rays, repeat, |p, out| g.closest_packet(p, out));
            let _ = writeln!(
                out,
                "{}_closest_mrays {:.3} (hits {hits} of {}; packets of {PACKET})",
                set.name,
                packets / 1e6,
                rays.len()
            );
        }
        let (closest, hits) = rate(&rays, repeat, |r| g.closest(r, f64::INFINITY).is_some());
        let name = if set.name == "camera" {
            "camera_single"
        } else {
            set.name
        };
        let _ = writeln!(
            out,
            "{name}_closest_mrays {:.3} (hits {hits} of {})",
            closest / 1e6,
            rays.len()
        );
        if set.name == "random" {
            let (any, _) = rate(&rays, repeat, |r| {
                g.each_hit(r, f64::INFINITY, |_, _| crate::accel::Visit::Stop)
            });
            let _ = writeln!(out, "{}_any_mrays {:.3}", set.name, any / 1e6);
        }
    }
    if every <= 1 {
        let _ = writeln!(out, "{}", render_rate(&scene, repeat));
    }
    out
}

/// The camera set's rays cast by a render of the view (`render::render`: tiles, camera rays,
/// packets, the shade, the image), in rays a second, best of `repeat`.
fn render_rate(scene: &Scene, repeat: u32) -> String {
    let mut best = f64::INFINITY;
    let mut hits = 0;
    for _ in 0..repeat.max(1) {
        let t = Instant::now();
        match crate::render::render(&scene.world, Default::default()) {
            Ok(r) => hits = r.stats.rays.primary - r.stats.terminated.miss,
            Err(e) => return format!("render_mrays failed: {e:?}"),
        }
        best = best.min(t.elapsed().as_secs_f64());
    }
    let rays = f64::from(WIDTH) * f64::from(HEIGHT);
    format!(
        "render_mrays {:.3} (hits {hits} of {rays}; primary-only render of the view, {WIDTH}x{HEIGHT})",
        rays / best / 1e6
    )
}
