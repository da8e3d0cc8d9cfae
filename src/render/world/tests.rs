use super::query::RayCone;
use super::*;
use crate::geometry::Sphere;

/// Packets of rays from one point, narrow and wide, and spheres around them at scales
/// from 1e-100 to 1e100: a sphere the packet's cone is said to pass clear of is met by
/// none of its rays, and both verdicts come often.
#[test]
fn a_sphere_clear_of_a_packets_cone_is_met_by_none_of_its_rays() {
    let mut rng = crate::math::Rng::for_pixel(9, 8, 7);
    let (mut clear, mut met) = (0, 0);
    for scale in [1e-100, 1e-3, 1.0, 1e5, 1e100] {
        for i in 0..400 {
            let mut v = || DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5;
            let eye = v() * 10.0 * scale;
            let axis = v().normalize();
            let spread = [0.01, 0.1, 0.5][i % 3];
            let rays: Vec<Ray> = (0..PACKET)
                .map(|_| Ray::new(eye, (axis + v() * spread).normalize()))
                .collect();
            let s = Sphere {
                center: eye + (axis + v() * 1.5).normalize() * (3.0 + v().x) * scale,
                radius: (0.6 + v().x) * 0.5 * scale,
            };
            let Some(cone) = RayCone::of(&rays) else {
                panic!("one origin")
            };
            let hits = rays
                .iter()
                .filter(|r| s.intersect(r, f64::INFINITY).is_some());
            if cone.clear_of(&s) {
                clear += 1;
                assert_eq!(hits.count(), 0, "{s:?} from {eye} at scale {scale}");
            } else {
                met += (hits.count() > 0) as u32;
            }
        }
    }
    assert!(clear > 300 && met > 150, "{clear} clear, {met} met");
    // Rays from two origins make no cone.
    let two = [
        Ray::new(DVec3::ZERO, DVec3::Z),
        Ray::new(DVec3::X, DVec3::Z),
    ];
    assert!(RayCone::of(&two).is_none());
}

/// `n` spheres on a scattered grid (object 0), and a geometry holding them.
fn spheres(n: usize) -> Geometry {
    let mut g = Geometry::default();
    for i in 0..n {
        let c = DVec3::new((i * 7 % 13) as f64, (i * 5 % 11) as f64, (i % 3) as f64);
        g.spheres.push((
            Sphere {
                center: c,
                radius: 0.4,
            },
            0,
        ));
    }
    g
}

/// The shortcut past `prims` holds only where every slot's primitive is the one `prims`
/// names: in a scene of one kind it is taken, in a mixed one it must not be.
#[test]
fn a_slot_is_found_without_the_primitive_list_only_in_a_scene_of_one_kind() {
    let mut one = spheres(300);
    one.finish();
    assert_eq!(one.uniform, Some(PrimKind::Sphere));
    let mut mixed = spheres(300);
    mixed.positions = vec![DVec3::ZERO, DVec3::X, DVec3::Y];
    let t = Tri::new([0, 1, 2], &mixed.positions, 1, 0);
    mixed.tris.push(t.v);
    mixed.tri_info.push(t.info);
    mixed.finish();
    assert_eq!(mixed.uniform, None);
    for g in [&one, &mixed] {
        assert_eq!(g.prims.len(), g.spheres.len() + g.tris.len());
        for slot in 0..g.prims.len() as u32 {
            assert_eq!(g.slot_prim(slot), g.prims[slot as usize]);
        }
    }
}
