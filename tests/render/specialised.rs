//! The tracer skips what a scene does not need (render::world::features); every such shortcut must
//! leave the image bit for bit as the general path draws it.

use raytree::render::world::Features;
use raytree::{Scene, render, trace_pixel};
use serde_json::json;

fn general(s: &Scene) -> raytree::World {
    let mut w = s.world.clone();
    w.features = Features::general(w.objects.len());
    w
}

fn small(text: &str, w: u32, h: u32) -> Scene {
    let mut desc: raytree::scene::SceneDesc = serde_json::from_str(text).unwrap();
    desc.camera.width = w;
    desc.camera.height = h;
    Scene::from_desc(desc, &Default::default()).unwrap()
}

/// A ball over a floor, lit from above, and a second ball off to the side: the floor can never
/// shadow the balls, and each ball is shadowed only by the other if at all.
fn skippable() -> String {
    json!({
        "camera": {"eye": [0, 2, -6], "look_at": [0, 0.8, 0], "up": [0, 1, 0], "fov_y": 45, "width": 64, "height": 48},
        "lights": [{"type": "point", "position": [0, 8, -2]}, {"type": "directional", "direction": [0, -1, 0.2], "color": [0.3, 0.3, 0.3]}],
        "materials": {"m": {"specular": 0.3, "shininess": 30}, "floor": {"texture": {"type": "checker", "size": 1, "colors": [[1, 1, 1], [0.2, 0.2, 0.2]]}}},
        "objects": [
            {"type": "plane", "normal": [0, 1, 0], "material": "floor"},
            {"type": "sphere", "center": [-1, 1.01, 0], "radius": 1, "material": "m"},
            {"type": "box", "min": [1.5, 0, -0.5], "max": [2.5, 1, 0.5], "material": "m"}
        ]
    })
    .to_string()
}

#[test]
fn every_specialised_path_draws_the_general_image() {
    let mut scenes: Vec<(String, String)> =
        ["whitted", "quadrics", "polyhedra", "dispersion", "mesh"]
            .iter()
            .map(|n| {
                (
                    n.to_string(),
                    std::fs::read_to_string(format!("scenes/{n}.json")).unwrap(),
                )
            })
            .collect();
    scenes.push(("skippable".into(), skippable()));
    for (name, text) in scenes {
        let s = small(&text, 48, 36);
        let fast = render(&s.world, Default::default()).unwrap();
        let slow = render(&general(&s), Default::default()).unwrap();
        assert!(
            fast.pixels == slow.pixels,
            "{name}: the specialised image differs"
        );
        assert!(fast.stats.rays.shadow <= slow.stats.rays.shadow);
        // The ray trees agree too, shadow records included (the skipped ones are reported
        // with the answer the feeler would have given).
        let g = general(&s);
        for (x, y) in [(10, 10), (24, 18), (40, 30)] {
            let (a, b) = (trace_pixel(&s.world, x, y), trace_pixel(&g, x, y));
            assert_eq!(
                serde_json::to_value(&a.samples).unwrap(),
                serde_json::to_value(&b.samples).unwrap(),
                "{name} ({x}, {y})"
            );
        }
    }
}

#[test]
fn shadow_feelers_nothing_can_block_are_not_cast() {
    let s = small(&skippable(), 64, 48);
    let fast = render(&s.world, Default::default()).unwrap();
    let slow = render(&general(&s), Default::default()).unwrap();
    assert!(
        fast.stats.rays.shadow < slow.stats.rays.shadow,
        "{} vs {}",
        fast.stats.rays.shadow,
        slow.stats.rays.shadow
    );
    assert_eq!(fast.stats.rays.primary, slow.stats.rays.primary);
    // The floor can be shadowed by the balls: its feelers are still cast.
    assert!(!s.world.features.unshadowed(0, 0));
    assert!(
        s.world.features.unshadowed(1, 0),
        "the ball cannot be shadowed by the floor or the box"
    );
}

#[test]
fn balls_on_a_floor_lit_from_above_cast_no_feelers_where_nothing_can_reach_their_light() {
    // The Whitted scene: both balls rest on the floor, and the mirror ball stands behind the
    // glass one as the light sees them, their cones from it 1.1° apart.
    let s = small(
        &std::fs::read_to_string("scenes/whitted.json").unwrap(),
        32,
        24,
    );
    let f = &s.world.features;
    assert!(!f.unshadowed(0, 0), "the balls can shadow the floor");
    assert!(f.unshadowed(1, 0), "nothing can shadow the mirror ball");
    assert!(f.unshadowed(2, 0), "nothing can shadow the glass ball");
    // The floor's feelers are tested against the balls' cones from the light: one from far
    // off to the side clears them, one from under the glass ball's shadow does not.
    let light = raytree::math::DVec3::new(-4.0, 8.0, -6.0);
    let feeler = |p: raytree::math::DVec3| ((light - p).normalize(), (light - p).length() * 0.99);
    let (dir, t) = feeler(raytree::math::DVec3::new(5.0, 0.0, 5.0));
    assert!(f.clear_by_cones(0, 0, dir, t));
    let (dir, t) = feeler(raytree::math::DVec3::new(-0.114, 0.0, -0.057));
    assert!(!f.clear_by_cones(0, 0, dir, t));
    // Nor are the balls' own feelers tested by cones: they need none.
    assert!(!f.clear_by_cones(1, 0, dir, t) && !f.clear_by_cones(2, 0, dir, t));
    let fast = render(&s.world, Default::default()).unwrap();
    let slow = render(&general(&s), Default::default()).unwrap();
    assert!(fast.pixels == slow.pixels);
    assert!(fast.stats.rays.shadow < slow.stats.rays.shadow);
}
