//! `raytree bench-load`: how long scenes made elsewhere take to become a compiled world — a
//! million-triangle binary PLY, the SPD balls at level 5 as NFF, a million instances — by
//! phase, best of `repeat`, and what the compiled world holds in memory.

use super::run::best_of as best;
use super::{bumpy_sphere_mesh, sphereflake};
use crate::formats::assets::{Assets, resolve};
use crate::scene::{Limits, Scene};
use serde_json::json;
use std::fmt::Write;

fn ms(s: f64) -> String {
    format!("{:.0} ms", s * 1e3)
}

/// A benchmark: its phases, timed one after the other, and their table.
pub fn run(repeat: u32, quick: bool) -> Result<String, String> {
    let mut out = String::new();
    let dir = std::env::temp_dir().join(format!("raytree-bench-load-{}", std::process::id()));
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let limits = Limits::default();

    // A million triangles (707 × 707 × 2 = 999 698), binary PLY, float positions.
    let side = if quick { 100 } else { 707 };
    let (pos, tris) = bumpy_sphere_mesh(side, side);
    let ply_path = dir.join("mesh.ply");
    let bytes = crate::formats::ply::write_binary(&pos, None, &tris);
    std::fs::write(&ply_path, &bytes).map_err(|e| e.to_string())?;
    let scene_path = dir.join("mesh.json");
    let scene = json!({
        "camera": {}, "materials": {"m": {}},
        "objects": [{"type": "mesh", "file": "mesh.ply", "material": "m"}]
    })
    .to_string();
    std::fs::write(&scene_path, &scene).map_err(|e| e.to_string())?;
    let (read_s, data) = best(repeat, || std::fs::read(&ply_path));
    let data = data.map_err(|e| e.to_string())?;
    let (parse_s, mesh) = best(repeat, || crate::formats::ply::read(&data, usize::MAX));
    let mesh = mesh.map_err(|e| e.to_string())?;
    drop(mesh);
    let assets = Assets::beside(&scene_path);
    let (total_s, world) = best(repeat, || {
        let mut desc = Scene::parse(&scene).map_err(|e| e.to_string())?;
        resolve(&mut desc, &assets, usize::MAX).map_err(|e| e.to_string())?;
        Scene::from_desc(desc, &limits).map_err(|e| e.to_string())
    });
    let world = world?.world;
    let _ = writeln!(
        out,
        "binary PLY, {} triangles ({:.1} MB): read {}, parse {}, whole load (read, parse, \
         check, BVH) {}; compiled world {:.0} MB ({:.0} bytes per triangle)",
        world.triangle_count(),
        bytes.len() as f64 / 1e6,
        ms(read_s),
        ms(parse_s),
        ms(total_s),
        world.approx_bytes() as f64 / 1e6,
        world.approx_bytes() as f64 / world.triangle_count() as f64,
    );
    drop(world);

    // The SPD balls at level 5: 66 430 spheres as NFF.
    let level = if quick { 3 } else { 5 };
    let nff = crate::formats::nff::write(&sphereflake(level, 512, 512), 12.0)?;
    let (nff_read_s, read) = best(repeat, || crate::formats::nff::read_scene(&nff));
    let desc = read.map_err(|e| e.to_string())?.desc;
    let (compile_s, scene) = best(repeat, || Scene::from_desc(desc.clone(), &limits));
    let scene = scene.map_err(|e| e.to_string())?;
    let (whole_s, _) = best(repeat, || {
        let d = crate::formats::nff::read_scene(&nff).map(|s| s.desc);
        d.map(|d| Scene::from_desc(d, &limits).is_ok())
    });
    let _ = writeln!(
        out,
        "NFF balls level {level} ({} objects, {:.1} MB): NFF read into the scene description {}, \
         compile (checks, BVH) {}; whole load {}",
        scene.world.objects.len(),
        nff.len() as f64 / 1e6,
        ms(nff_read_s),
        ms(compile_s),
        ms(whole_s)
    );
    drop(scene);

    // A million instances of one 5k-triangle mesh.
    let n = if quick { 10_000 } else { 1_000_000 };
    let (p, t) = bumpy_sphere_mesh(40, 64);
    let per_row = (n as f64).sqrt().ceil() as usize;
    let instances: Vec<_> = (0..n)
        .map(|i| {
            json!({"of": "ball", "transform": {"scale": 0.4, "translate": [(i % per_row) as f64, 0, (i / per_row) as f64]}})
        })
        .collect();
    let text = json!({
        "camera": {}, "materials": {"m": {}},
        "objects": [{"type": "mesh", "name": "ball", "positions": p, "triangles": t, "material": "m"}],
        "instances": instances
    })
    .to_string();
    let (inst_s, scene) = best(repeat.min(2), || Scene::from_json(&text));
    let scene = scene.map_err(|e| e.to_string())?;
    let w = &scene.world;
    let mesh_bytes = w.geometry.protos.first().map_or(0, |g| g.approx_bytes());
    let _ = writeln!(
        out,
        "{n} instances of a {}-triangle mesh ({:.0} MB of JSON): parse and compile {}; compiled \
         world {:.0} MB, of which the mesh {:.2} MB once ({} copies of it would be {:.0} GB); \
         {:.0} bytes per instance",
        t.len(),
        text.len() as f64 / 1e6,
        ms(inst_s),
        w.approx_bytes() as f64 / 1e6,
        mesh_bytes as f64 / 1e6,
        n,
        mesh_bytes as f64 * n as f64 / 1e9,
        (w.approx_bytes() - mesh_bytes) as f64 / n as f64
    );
    let _ = std::fs::remove_dir_all(&dir);
    Ok(out)
}
