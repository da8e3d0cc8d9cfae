use super::*;
use crate::geometry::Sphere;
use crate::math::{DVec3, Rng};

fn spheres(n: usize, scale: f64, offset: f64) -> Vec<Sphere> {
    let mut rng = Rng::for_pixel(1, 2, 3);
    (0..n)
        .map(|_| Sphere {
            center: (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 20.0 - 10.0)
                * scale
                + DVec3::splat(offset),
            radius: (0.05 + rng.next_f64() * 0.5) * scale,
        })
        .collect()
}

fn build(s: &[Sphere]) -> (WideBvh, Vec<Sphere>) {
    let (bvh, order) = WideBvh::build(&s.iter().map(|s| s.bounds()).collect::<Vec<_>>());
    (bvh, order.iter().map(|&i| s[i as usize]).collect())
}

#[test]
fn closest_hit_matches_brute_force_at_every_scale() {
    for (n, scale, offset, weight) in [
        (1, 1.0, 0.0, 1),
        (3, 1.0, 0.0, 1),
        (20_000, 1.0, 0.0, 1),
        (20_000, 1.0, 0.0, 4),
        (5000, 1e-4, 1e6, 1),
        (5000, 1e5, -1e7, 4),
    ] {
        let s = spheres(n, scale, offset);
        let (bvh, order) =
            WideBvh::build_weighted(&s.iter().map(|s| s.bounds()).collect::<Vec<_>>(), |_| {
                weight
            });
        let slots: Vec<Sphere> = order.iter().map(|&i| s[i as usize]).collect();
        let mut rng = Rng::for_pixel(9, 9, 9);
        for _ in 0..2000 {
            let r = random_ray(&mut rng, scale, offset);
            let brute = s
                .iter()
                .filter_map(|s| s.intersect(&r, f64::INFINITY))
                .map(|h| h.t)
                .fold(f64::INFINITY, f64::min);
            let fast = bvh.closest(&r, f64::INFINITY, |i, tm| {
                slots[i as usize].intersect(&r, tm).map(|h| h.t)
            });
            assert_eq!(brute, fast, "{n} spheres at scale {scale}, offset {offset}");
        }
    }
}

#[test]
fn walks_that_ask_ahead_find_what_the_others_find_and_touch_every_leaf_they_visit() {
    // A tree too small to ask ahead on its own, made to: the same walk otherwise.
    let s = spheres(3000, 1.0, 0.0);
    let (plain, slots) = build(&s);
    assert!(!plain.prefetch);
    let ahead = WideBvh {
        prefetch: true,
        ..plain.clone()
    };
    // The first slot of the leaf holding slot i.
    let leaf_of = |i: u32| {
        let lanes = plain
            .nodes
            .iter()
            .flat_map(|n| n.child.iter().zip(&n.count));
        lanes
            .filter(|&(&c, _)| c != EMPTY && c & LEAF != 0)
            .map(|(&c, &k)| (c & !LEAF, k))
            .find(|&(f, k)| f <= i && i < f + k)
            .map(|(f, _)| f)
            .expect("every slot is in a leaf")
    };
    let mut rng = Rng::for_pixel(4, 5, 6);
    for _ in 0..2000 {
        let r = random_ray(&mut rng, 1.0, 0.0);
        let test = |i: u32, tm: f64| slots[i as usize].intersect(&r, tm).map(|h| h.t);
        // Leaves are known by their first slot; a slot is visited inside one.
        let touched = std::cell::RefCell::new(Vec::new());
        let visited = std::cell::RefCell::new(Vec::new());
        let t = ahead.closest_touching(
            &r,
            f64::INFINITY,
            |i, tm| {
                visited.borrow_mut().push(i);
                test(i, tm)
            },
            |first| touched.borrow_mut().push(first),
        );
        assert_eq!(t, plain.closest(&r, f64::INFINITY, test));
        let touched = touched.into_inner();
        for &i in visited.borrow().iter() {
            let first = leaf_of(i);
            assert!(
                touched.contains(&first),
                "slot {i}'s leaf {first} not touched"
            );
        }
        let blocked = |i: u32| match slots[i as usize].intersect(&r, t) {
            Some(_) => Visit::Stop,
            None => Visit::Continue,
        };
        assert_eq!(
            ahead.any_touching(&r, t, blocked, |_| {}),
            plain.any(&r, t, blocked)
        );
    }
}

#[test]
fn the_portable_walks_find_what_the_avx2_and_avx512_ones_find() {
    // On a processor with AVX2 (or AVX-512) the trees walk in it; the same tree told
    // otherwise takes the AVX2 or the portable code, whose slots, order and hits must be the
    // same.
    for (n, scale, offset) in [(3000, 1.0, 0.0), (2000, 1e-4, 1e6)] {
        let s = spheres(n, scale, offset);
        let (best, slots) = build(&s);
        let avx2 = WideBvh {
            avx512: false,
            ..best.clone()
        };
        let portable = WideBvh {
            avx2: false,
            avx512: false,
            ..best.clone()
        };
        for bvh in [&best, &avx2] {
        let mut rng = Rng::for_pixel(7, 8, 9);
        for _ in 0..1000 {
            let r = random_ray(&mut rng, scale, offset);
            let walk = |tree: &WideBvh| {
                let mut seen = Vec::new();
                let t = tree.closest(&r, f64::INFINITY, |i, tm| {
                    seen.push(i);
                    slots[i as usize].intersect(&r, tm).map(|h| h.t)
                });
                (t, seen)
            };
            assert_eq!(walk(bvh), walk(&portable));
            let blockers = |tree: &WideBvh| {
                let mut seen = Vec::new();
                tree.any(&r, f64::INFINITY, |i| {
                    seen.push(i);
                    Visit::Continue
                });
                seen
            };
            assert_eq!(blockers(bvh), blockers(&portable));
        }
        }
    }
}

#[test]
fn any_hit_visits_every_candidate_until_stopped() {
    let s = spheres(200, 1.0, 0.0);
    let (bvh, slots) = build(&s);
    let r = Ray::new(DVec3::new(-15.0, 0.0, 0.0), DVec3::X);
    let brute = s
        .iter()
        .filter(|s| s.intersect(&r, f64::INFINITY).is_some())
        .count();
    let mut seen = 0;
    bvh.any(&r, f64::INFINITY, |i| {
        seen += slots[i as usize].intersect(&r, f64::INFINITY).is_some() as usize;
        Visit::Continue
    });
    assert_eq!(seen, brute);
}

#[test]
fn a_box_the_ray_grazes_exactly_is_not_culled() {
    // Unit boxes side by side; rays along their shared faces and through their corners,
    // with axis-parallel directions (inv = ±∞) and origins on the planes (0·∞ = NaN).
    let boxes: Vec<Aabb> = (0..64)
        .map(|i| {
            let p = DVec3::new((i % 4) as f64, ((i / 4) % 4) as f64, (i / 16) as f64);
            Aabb::new(p, p + DVec3::ONE)
        })
        .collect();
    let (bvh, order) = WideBvh::build(&boxes);
    for (o, d) in [
        (DVec3::new(1.0, 2.0, -5.0), DVec3::Z),
        (DVec3::new(-5.0, 1.0, 3.0), DVec3::X),
        (DVec3::new(2.0, 9.0, 2.0), -DVec3::Y),
        (DVec3::new(-1.0, -1.0, -1.0), DVec3::ONE.normalize()),
    ] {
        let r = Ray::new(o, d);
        let mut seen = std::collections::HashSet::new();
        bvh.any(&r, f64::INFINITY, |i| {
            seen.insert(order[i as usize]);
            Visit::Continue
        });
        for (i, b) in boxes.iter().enumerate() {
            // Does the ray touch the closed box in exact arithmetic? (these are exact)
            let touches = (0..3).all(|a| {
                if d[a] == 0.0 {
                    o[a] >= b.min[a] && o[a] <= b.max[a]
                } else {
                    true
                }
            }) && {
                let (mut t0, mut t1) = (0.0f64, f64::INFINITY);
                for a in 0..3 {
                    if d[a] != 0.0 {
                        let (x, y) = ((b.min[a] - o[a]) / d[a], (b.max[a] - o[a]) / d[a]);
                        t0 = t0.max(x.min(y));
                        t1 = t1.min(x.max(y));
                    }
                }
                t0 <= t1
            };
            if touches {
                assert!(
                    seen.contains(&(i as u32)),
                    "box {i} culled for ray {o:?} {d:?}"
                );
            }
        }
    }
}

#[test]
fn origins_beyond_f32_use_the_f64_test() {
    let s = vec![
        Sphere {
            center: DVec3::new(1e39, 0.0, 0.0),
            radius: 1e37,
        };
        10
    ];
    let (bvh, slots) = build(&s);
    let r = Ray::new(DVec3::new(0.5e39, 0.0, 0.0), DVec3::X);
    let t = bvh.closest(&r, f64::INFINITY, |i, tm| {
        slots[i as usize].intersect(&r, tm).map(|h| h.t)
    });
    assert!(t < f64::INFINITY);
}

/// The packet tests' trees: one sphere, a few, many, and many small ones far from the
/// origin (sphere count, scale, offset as for `spheres`).
const PACKET_CASES: [(usize, f64, f64); 4] = [
    (1, 1.0, 0.0),
    (3, 1.0, 0.0),
    (20_000, 1.0, 0.0),
    (5000, 1e-4, 1e6),
];

/// A random point of the cube of side 30 around the spheres (theirs is 20), scaled and
/// offset as they are.
/// A ray from `around` in a uniformly random direction.
fn random_ray(rng: &mut Rng, scale: f64, offset: f64) -> Ray {
    let o = around(rng, scale, offset);
    let d = (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5).normalize();
    Ray::new(o, d)
}

fn around(rng: &mut Rng, scale: f64, offset: f64) -> DVec3 {
    (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 30.0 - 15.0) * scale
        + DVec3::splat(offset)
}

#[test]
fn packets_find_what_single_rays_find_at_every_scale() {
    for (n, scale, offset) in PACKET_CASES {
        let s = spheres(n, scale, offset);
        let (bvh, slots) = build(&s);
        let mut rng = Rng::for_pixel(4, 5, 6);
        // A camera-like fan of rays, and a packet of unrelated ones.
        let eye = DVec3::new(0.0, 0.0, -30.0) * scale + DVec3::splat(offset);
        let mut rays: Vec<Ray> = (0..64)
            .map(|k| {
                let d = DVec3::new((k % 8) as f64 - 3.5, (k / 8) as f64 - 3.5, 40.0);
                Ray::new(eye, d.normalize())
            })
            .collect();
        rays.extend((0..64).map(|_| {
            let o = around(&mut rng, scale, offset);
            let d = (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5).normalize();
            Ray::new(o, d)
        }));
        for packet in rays.chunks(PACKET) {
            let mut t = vec![f64::INFINITY; packet.len()];
            bvh.closest_packet(packet, &mut t, super::packet::NoFilter, |k, i, tm| {
                slots[i as usize].intersect(&packet[k], tm).map(|h| h.t)
            });
            for (r, &tp) in packet.iter().zip(&t) {
                let single = bvh.closest(r, f64::INFINITY, |i, tm| {
                    slots[i as usize].intersect(r, tm).map(|h| h.t)
                });
                assert_eq!(tp, single, "{n} spheres at scale {scale}");
            }
        }
    }
}

#[test]
fn any_hit_packets_find_what_single_rays_find_at_every_scale() {
    for (n, scale, offset) in PACKET_CASES {
        let s = spheres(n, scale, offset);
        let (bvh, slots) = build(&s);
        let mut rng = Rng::for_pixel(8, 9, 10);
        // Feelers from the spheres' neighbourhood to one point (converging, as to a point
        // light), then unrelated ones; segments of every length, some ending short.
        let light = DVec3::new(3.0, 20.0, -10.0) * scale + DVec3::splat(offset);
        let mut rays = Vec::new();
        let mut t_max = Vec::new();
        for k in 0..192 {
            let o = around(&mut rng, scale, offset);
            let (d, t) = if k < 128 {
                ((light - o).normalize(), (light - o).length())
            } else {
                let d = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5;
                (d.normalize(), rng.next_f64() * 20.0 * scale)
            };
            rays.push(Ray::new(o, d));
            t_max.push(if k % 7 == 0 { f64::INFINITY } else { t });
        }
        let mut blocked_rays = 0;
        for (packet, t) in rays.chunks(PACKET).zip(t_max.chunks(PACKET)) {
            let single: u64 = packet
                .iter()
                .zip(t)
                .enumerate()
                .fold(0, |acc, (k, (r, &t))| {
                    let blocked = bvh.any(r, t, |i| match slots[i as usize].intersect(r, t) {
                        Some(_) => Visit::Stop,
                        None => Visit::Continue,
                    });
                    acc | (blocked as u64) << k
                });
            blocked_rays += single.count_ones();
            for done in [0u64, 0x8000_0000_0000_0001, rng.next_u64()] {
                let mut handed_after_blocked = false;
                let mut blocked = done;
                let got = bvh.any_packet(packet, t, done, super::packet::NoFilter, |k, i| {
                    handed_after_blocked |= blocked >> k & 1 == 1;
                    let hit = slots[i as usize].intersect(&packet[k], t[k]).is_some();
                    blocked |= (hit as u64) << k;
                    hit
                });
                let all = if packet.len() == PACKET {
                    u64::MAX
                } else {
                    (1u64 << packet.len()) - 1
                };
                assert_eq!(got, (single | done) & all, "{n} spheres at scale {scale}");
                assert!(
                    !handed_after_blocked,
                    "a blocked ray was handed another slot"
                );
            }
        }
        // Both answers arise, not only one.
        assert!(n < 100 || (0 < blocked_rays && blocked_rays < rays.len() as u32));
    }
}

#[test]
fn the_avx2_and_the_portable_packet_setups_agree() {
    #[cfg(target_arch = "x86_64")]
    if simd::has_avx2() {
        let mut rng = Rng::for_pixel(2, 3, 4);
        let tiny = f32::from_bits(1) as f64;
        let edges = [
            0.0,
            -0.0,
            tiny * 0.75,
            -tiny / 4.0,
            1.0,
            -1.0 - f64::EPSILON,
            f32::MAX as f64,
            -(f32::MAX as f64) * (1.0 + f64::EPSILON),
            1e39,
            -1e300,
        ];
        let pick = |rng: &mut Rng| match rng.below(3) {
            0 => edges[rng.below(edges.len() as u32) as usize],
            1 => f64::from_bits(rng.next_u64()),
            _ => (rng.next_f64() - 0.5) * 10f64.powi(rng.below(40) as i32 - 20),
        };
        let dirs = [
            DVec3::X,
            -DVec3::Y,
            DVec3::new(0.0, 0.6, -0.8),
            DVec3::new(1e-30, 1.0, 0.0).normalize(),
        ];
        for _ in 0..200 {
            let mut rays = Vec::new();
            let mut t_max = Vec::new();
            for _ in 0..PACKET {
                let mut o = DVec3::new(pick(&mut rng), pick(&mut rng), pick(&mut rng));
                if !o.is_finite() {
                    o = DVec3::splat(0.5);
                }
                let d = if rng.below(3) == 0 {
                    dirs[rng.below(4) as usize]
                } else {
                    (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5).normalize()
                };
                rays.push(Ray::new(o, d));
                let t = pick(&mut rng).abs();
                t_max.push(if t.is_nan() { f64::INFINITY } else { t });
            }
            for n in [PACKET, 13, 4, 3] {
                let a = Packet::new(&rays[..n], &t_max[..n], true);
                let b = Packet::new(&rays[..n], &t_max[..n], false);
                let bits = |p: &Packet| {
                    let rows = [&p.o_up, &p.o_down, &p.inv];
                    let mut v: Vec<u32> = rows
                        .iter()
                        .flat_map(|r| r.iter().flatten().flatten().map(|x| x.to_bits()))
                        .collect();
                    v.extend(p.t_far.iter().flatten().map(|x| x.to_bits()));
                    (v, p.slow)
                };
                assert_eq!(bits(&a), bits(&b), "{n} rays");
            }
        }
    }
}

#[test]
fn the_avx2_and_the_portable_packet_tests_agree() {
    let s = spheres(2000, 1.0, 0.0);
    let (bvh, _) = build(&s);
    let mut rng = Rng::for_pixel(1, 1, 1);
    let rays: Vec<Ray> = (0..PACKET)
        .map(|_| {
            let o = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 30.0 - 15.0;
            Ray::new(o, (DVec3::ZERO - o).normalize())
        })
        .collect();
    let p = Packet::new(&rays, &[f64::INFINITY; PACKET], simd::has_avx2());
    for node in &bvh.nodes {
        let portable = p.test_lanes(node, u64::MAX);
        assert_eq!(portable, p.test(node, u64::MAX));
        #[cfg(target_arch = "x86_64")]
        if simd::has_avx2() {
            assert_eq!(portable, simd::packet_test_avx2(&p, node, u64::MAX));
        }
    }
    // AVX-512 against AVX2 under masks that leave chunks empty (which AVX2 skips): the same
    // hit lanes, and entries equal as values.
    #[cfg(target_arch = "x86_64")]
    if simd::has_avx512() {
        for k in 0..2000u64 {
            let mask = match k % 4 {
                0 => rng.next_u64(),
                1 => rng.next_u64() & rng.next_u64() & rng.next_u64(),
                2 => 1 << (k % 64),
                _ => (rng.next_u64() & 0x00ff_00ff_00ff_00ff) | 1,
            };
            for node in bvh.nodes.iter().step_by(7) {
                let (lanes, entry) = simd::packet_test_avx2(&p, node, mask);
                let (wide_lanes, wide_entry) = simd::packet_test_avx512(&p, node, mask);
                assert_eq!(lanes, wide_lanes, "mask {mask:x}");
                assert_eq!(entry, wide_entry, "mask {mask:x}");
            }
        }
    }
}

#[test]
fn the_avx2_and_the_portable_single_ray_tests_agree() {
    #[cfg(target_arch = "x86_64")]
    if simd::has_avx2() {
        let s = spheres(2000, 1.0, 0.0);
        let (bvh, _) = build(&s);
        let mut rng = Rng::for_pixel(2, 2, 2);
        for _ in 0..200 {
            let portable = WideRay::new(&random_ray(&mut rng, 1.0, 0.0));
            let wide = WideRay {
                avx2: true,
                ..portable
            };
            let t_far = round_f32(rng.next_f64() * 40.0, true);
            for node in &bvh.nodes {
                for far in [t_far, f32::INFINITY] {
                    assert_eq!(portable.test(node, far), wide.test(node, far));
                }
            }
        }
    }
}

#[test]
fn f32_roundings_are_the_directed_ones() {
    let mut rng = Rng::for_pixel(5, 6, 7);
    // The edges: zeros of both signs, values that round to a zero, to the least
    // subnormal, to ±f32::MAX and beyond it, and exact f32s.
    let tiny = f32::from_bits(1) as f64;
    let max = f32::MAX as f64;
    let edges = [
        0.0,
        -0.0,
        tiny / 4.0,
        -tiny / 4.0,
        tiny * 0.75,
        -tiny * 0.75,
        tiny,
        -tiny,
        f32::MIN_POSITIVE as f64,
        1.0,
        -1.0,
        1.0 + f64::EPSILON,
        -1.0 - f64::EPSILON,
        max,
        -max,
        max * (1.0 + f64::EPSILON),
        -max * (1.0 + f64::EPSILON),
        max * 1.5,
        -max * 1.5,
        f64::MAX,
        -f64::MAX,
    ];
    for v in edges {
        let (down, up) = round_f32_both(v);
        assert!((down as f64) <= v && (down.next_up() as f64) > v, "{v:e}");
        assert!((up as f64) >= v && (up.next_down() as f64) < v, "{v:e}");
        if (v as f32) as f64 == v {
            assert_eq!(
                (down.to_bits(), up.to_bits()),
                ((v as f32).to_bits(), (v as f32).to_bits())
            );
        }
    }
    for _ in 0..200_000 {
        // Any double half the time, else one of ordinary size.
        let bits = f64::from_bits(rng.next_u64());
        let ordinary = (rng.next_f64() - 0.5) * 10f64.powi(rng.below(40) as i32 - 20);
        let v = if rng.below(2) == 0 { bits } else { ordinary };
        if !v.is_finite() {
            continue;
        }
        let (down, up) = round_f32_both(v);
        // The largest f32 at or below v and the least at or above it.
        assert!((down as f64) <= v && (down.next_up() as f64) > v, "{v:e}");
        assert!((up as f64) >= v && (up.next_down() as f64) < v, "{v:e}");
    }
}

#[test]
fn the_sorting_network_orders_lanes_as_an_insertion_sort_does() {
    // The reference: lanes in mask order, each inserted after the entries not above it,
    // entries compared as the keys do: to eight units in the last place (their lowest
    // three bits dropped), −0 as +0.
    let coarse = |t: f32| (t + 0.0).to_bits() & !LANE;
    let insertion = |mask: u32, t0: [f32; W]| {
        let mut order = Vec::new();
        for i in (0..W).filter(|&i| mask >> i & 1 != 0) {
            let at = order
                .iter()
                .take_while(|&&j: &&usize| coarse(t0[j]) <= coarse(t0[i]))
                .count();
            order.insert(at, i);
        }
        order
    };
    let mut rng = Rng::for_pixel(5, 0, 0);
    // Few distinct values, so that ties (and −0 against +0, and entries a few units in
    // the last place apart) are common.
    let half = 0.5f32;
    let values = [
        0.0f32,
        -0.0,
        1e-30,
        half,
        half.next_up(),
        f32::from_bits(half.to_bits() + 8),
        f32::from_bits(half.to_bits() + 9),
        2.0,
        3.0e38,
    ];
    for _ in 0..50_000 {
        let mask = (rng.next_f64() * (1 << W) as f64) as u32 & ((1 << W) - 1);
        let t0: [f32; W] =
            std::array::from_fn(|_| values[(rng.next_f64() * values.len() as f64) as usize]);
        let (order, k) = nearest_first(mask, t0);
        assert_eq!(k, mask.count_ones() as usize);
        assert_eq!(
            order[..k],
            insertion(mask, t0)[..],
            "mask {mask:b}, entries {t0:?}"
        );
        #[cfg(target_arch = "x86_64")]
        if simd::has_avx2() {
            assert_eq!(simd::nearest_first(mask, t0), (order, k), "{mask:b} {t0:?}");
        }
    }
}

#[test]
fn nodes_are_four_cache_lines() {
    assert_eq!(std::mem::size_of::<Node>(), 256);
    assert_eq!(std::mem::align_of::<Node>(), 64);
}
