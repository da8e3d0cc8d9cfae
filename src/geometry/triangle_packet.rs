//! One triangle against a packet of up to 64 rays at once, in f32, as a filter in front of the
//! exact f64 test (`intersect_triangle`): it leaves out only rays that test is sure to refuse,
//! so the hits found are the same, and most of a leaf's misses cost a few vector operations
//! instead of the f64 test each.
//!
//! The values are Möller–Trumbore's: with the edges e₁ = v₁ − v₀, e₂ = v₂ − v₀, T = o − v₀,
//! P = d × e₂ and Q = T × e₁, u = T·P, v = d·Q, det = e₁·P and w = det − u − v. These are
//! exactly −d·(b×c), −d·(c×a), −d·(a×b) for w, u, v (a = v₀ − o, ...), and those triple
//! products are the sheared edge functions of `intersect_triangle` times the one factor −d_kz
//! (the shear is linear of determinant 1, taking d to the kz axis; the axis permutation is
//! cyclic). So where w, u, v have strictly mixed signs, so have the exact edge functions, and
//! the f64 test, whose values are within far less of the exact ones than the margins below,
//! refuses the ray. The edges are taken in f64 before the rounding to f32, so that a small
//! triangle far from the origin keeps its shape: u and v then carry an error relative to
//! |T|·|d|·|e| (not |T|²), far below what a miss by a pixel gives them.
//!
//! The margins. Each term of u, v or det carries at most eight f32 roundings (conversions of
//! the vertex, origin, direction and edge; the subtraction for T; the cross product's product
//! and difference; the dot product's product and two sums), so |ũ − u| ≤ γ₈·Σ|T||d||e₂| taken
//! componentwise with |T| replaced by |o| + |v₀| (the subtraction's error is relative to
//! that); that is at most γ₈ times the product of the L1 norms. The edge, taken in f64, also
//! carries that subtraction's absolute error ε₆₄·(|v₂| + |v₀|), added to its norm (at 2⁻²⁹:
//! with the factor below, more than ε₆₄). w adds its two subtractions. `MARGIN` is 32 f32 ulps,
//! four times γ₈, which also covers the roundings of the margins' own products and the f64
//! test's error (γ₇ of f64 on magnitudes no larger, in these units, than
//! Σ|d|·(Σ|T| + Σ|e|)²: the `F64_MARGIN` term). Conversions that underflow (coordinates below
//! 1e-38) have an absolute error instead, `f32::MIN_POSITIVE` times the magnitudes it is
//! multiplied by, which the same term covers. A value that overflows f32 makes its margin infinite
//! (the margin's product is of the larger magnitudes, so it overflows first) or NaN, and
//! neither refuses: the f64 test decides those rays.

use crate::math::DVec3;

/// Rays a packet holds (the accelerator's `PACKET`).
pub const LANES: usize = 64;

/// 32 f32 ulps (2⁻¹⁹) of relative margin, and the f64 test's share: see the module's comment.
const MARGIN: f32 = 1.0 / 524_288.0;
const F64_MARGIN: f32 = 1.0 / 1_099_511_627_776.0;
/// The f64 edge's absolute error, per unit of its vertices' magnitude (with `MARGIN`: above ε₆₄).
const EDGE_ERROR: f64 = 1.0 / 536_870_912.0;

/// Lanes tested together, `may_hit`'s `G`: one AVX2 register of f32 (a row of an 8×8 block
/// of camera rays), or one AVX-512 register (two rows). A group that holds none of the
/// mask's rays is skipped; each lane's answer is its own, whatever the group.
pub const GROUP: usize = 8;
pub const WIDE_GROUP: usize = 16;

/// A packet's rays in f32, per axis and lane, with the sums of their components' magnitudes.
pub struct PacketRays {
    o: [[f32; LANES]; 3],
    d: [[f32; LANES]; 3],
    o_sum: [f32; LANES],
    d_sum: [f32; LANES],
}

impl PacketRays {
    /// `rays[k]` is ray k's origin and direction; lanes past the end test nothing (their
    /// values are zero: every value is zero, so none is refused, and no caller asks for them).
    pub fn new(rays: impl Iterator<Item = (DVec3, DVec3)>) -> Self {
        let mut p = PacketRays {
            o: [[0.0; LANES]; 3],
            d: [[0.0; LANES]; 3],
            o_sum: [0.0; LANES],
            d_sum: [0.0; LANES],
        };
        for (k, (o, d)) in rays.take(LANES).enumerate() {
            for a in 0..3 {
                p.o[a][k] = o[a] as f32;
                p.d[a][k] = d[a] as f32;
            }
            p.o_sum[k] = p.o[0][k].abs() + p.o[1][k].abs() + p.o[2][k].abs();
            p.d_sum[k] = p.d[0][k].abs() + p.d[1][k].abs() + p.d[2][k].abs();
        }
        p
    }
}

/// The rays of `mask` that may hit triangle `v`: all but those whose f32 values show them to
/// pass beside it (which `intersect_triangle` refuses). Inlined, so that it is compiled for
/// the instruction set of the walk that calls it (AVX2's eight lanes and variable shifts).
#[inline(always)]
pub fn may_hit<const G: usize>(v: &[DVec3; 3], r: &PacketRays, mask: u64) -> u64 {
    const { assert!(G <= 32 && LANES.is_multiple_of(G)) };
    let group_bits = (1u64 << G) - 1;
    let f = |p: DVec3| [p.x as f32, p.y as f32, p.z as f32];
    let l1 = |p: DVec3| p.x.abs() + p.y.abs() + p.z.abs();
    let (e1, e2) = (v[1] - v[0], v[2] - v[0]);
    let (v0s, v1s, v2s) = (l1(v[0]), l1(v[1]), l1(v[2]));
    // The edges' norms with their f64 subtraction's error.
    let e1n = (l1(e1) + EDGE_ERROR * (v1s + v0s)) as f32;
    let e2n = (l1(e2) + EDGE_ERROR * (v2s + v0s)) as f32;
    let (v0, e1, e2, v0s) = (f(v[0]), f(e1), f(e2), v0s as f32);
    let mut keep = 0u64;
    for g in 0..LANES / G {
        if (mask >> (G * g)) & group_bits == 0 {
            continue;
        }
        let group = |row| group::<G>(row, g);
        let (ox, oy, oz) = (group(&r.o[0]), group(&r.o[1]), group(&r.o[2]));
        let (dx, dy, dz) = (group(&r.d[0]), group(&r.d[1]), group(&r.d[2]));
        let (o_sum, d_sum) = (group(&r.o_sum), group(&r.d_sum));
        let mut kept = [0u32; G];
        for j in 0..G {
            let (dx, dy, dz) = (dx[j], dy[j], dz[j]);
            let (tx, ty, tz) = (ox[j] - v0[0], oy[j] - v0[1], oz[j] - v0[2]);
            let (px, py, pz) = (
                dy * e2[2] - dz * e2[1],
                dz * e2[0] - dx * e2[2],
                dx * e2[1] - dy * e2[0],
            );
            let (qx, qy, qz) = (
                ty * e1[2] - tz * e1[1],
                tz * e1[0] - tx * e1[2],
                tx * e1[1] - ty * e1[0],
            );
            let u = tx * px + ty * py + tz * pz;
            let v = dx * qx + dy * qy + dz * qz;
            let det = e1[0] * px + e1[1] * py + e1[2] * pz;
            let w = det - u - v;
            let (ts, ds) = (o_sum[j] + v0s, d_sum[j]);
            // The f64 test's share and the underflow floor in one term: with wide + 1 ≥ 1,
            // F64_MARGIN·(wide + 1)² is also above f32::MIN_POSITIVE·(wide + 1).
            let wide = ts + e1n + e2n + 1.0;
            let extra = F64_MARGIN * ((ds + 1.0) * (wide * wide));
            // One margin for u, v and det: their bounds are ts·e₂, ts·e₁ and e₁·e₂ (times
            // ds), each at most wide·(e₁ + e₂).
            let m = MARGIN * (ds * (wide * (e1n + e2n))) + extra;
            let mw = 3.0 * m + MARGIN * (det.abs() + u.abs() + v.abs());
            let (mu, mv) = (m, m);
            let negative = (u < -mu) | (v < -mv) | (w < -mw);
            let positive = (u > mu) | (v > mv) | (w > mw);
            kept[j] = u32::from(!(negative & positive)) << j;
        }
        let bits = kept.iter().fold(0u32, |acc, &b| acc | b);
        keep |= u64::from(bits) << (G * g);
    }
    keep & mask
}

/// Lanes `G·g .. G·g + G` of a row.
#[inline(always)]
fn group<const G: usize>(row: &[f32; LANES], g: usize) -> &[f32; G] {
    &row.as_chunks::<G>().0[g]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::intersect_triangle;
    use crate::math::Ray;
    use proptest::prelude::*;

    fn packet(rays: &[Ray]) -> PacketRays {
        PacketRays::new(rays.iter().map(|r| (r.origin, r.dir)))
    }

    /// Every ray the f64 test finds a hit for is kept, at scales from 1e-30 to 1e30, for
    /// rays aimed at the triangle's corners and edges (where the f32 values are least sure)
    /// and at random points around it.
    fn check(v: [DVec3; 3], o: DVec3, aims: &[DVec3]) -> (usize, usize) {
        let rays: Vec<Ray> = aims
            .iter()
            .map(|&p| Ray::new(o, (p - o).normalize()))
            .filter(|r| r.dir.is_finite())
            .take(LANES)
            .collect();
        let p = packet(&rays);
        let all = if rays.len() == LANES {
            u64::MAX
        } else {
            (1u64 << rays.len()) - 1
        };
        let keep = may_hit::<GROUP>(&v, &p, all);
        assert_eq!(keep, may_hit::<WIDE_GROUP>(&v, &p, all));
        let mut hits = 0;
        for (k, r) in rays.iter().enumerate() {
            if intersect_triangle(r, v[0], v[1], v[2], f64::INFINITY).is_some() {
                hits += 1;
                assert!(
                    keep >> k & 1 == 1,
                    "ray {k} hits {v:?} but was left out: {r:?}"
                );
            }
        }
        (hits, rays.len() - keep.count_ones() as usize)
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(400))]
        #[test]
        fn no_ray_the_exact_test_hits_is_left_out(
            scale_exp in -30i32..=30,
            offset in prop::array::uniform3(-4.0f64..4.0),
            corners in prop::array::uniform9(-1.0f64..1.0),
            eye in prop::array::uniform3(-5.0f64..5.0),
            seed in 0u64..1000,
        ) {
            let s = 10f64.powi(scale_exp);
            let at = |i: usize| DVec3::new(corners[3*i], corners[3*i+1], corners[3*i+2]);
            let off = DVec3::from(offset);
            let v = [0, 1, 2].map(|i| (at(i) + off) * s);
            let o = DVec3::from(eye) * s;
            let mut aims = Vec::new();
            // Corners and points on the edges, then nudged by an ulp or so either way.
            for i in 0..3 {
                let (p, q) = (v[i], v[(i + 1) % 3]);
                for t in [0.0, 0.25, 0.5, 1.0 / 3.0] {
                    let e = p + (q - p) * t;
                    aims.push(e);
                    aims.push(e * (1.0 + 1e-15));
                    aims.push(e * (1.0 - 1e-15));
                }
            }
            let mut rng = crate::math::Rng::for_pixel(seed, 0, 0);
            while aims.len() < LANES {
                let (a, b) = (rng.next_f64(), rng.next_f64());
                let (a, b) = if a + b > 1.0 { (1.0 - a, 1.0 - b) } else { (a, b) };
                let p = v[0] + (v[1] - v[0]) * (a * 1.2 - 0.1) + (v[2] - v[0]) * (b * 1.2 - 0.1);
                aims.push(p);
            }
            check(v, o, &aims);
        }
    }

    #[test]
    fn most_rays_that_pass_beside_are_left_out_and_the_hits_kept() {
        let v = [
            DVec3::new(-1.0, -1.0, 5.0),
            DVec3::new(1.0, -1.0, 5.0),
            DVec3::new(0.0, 1.0, 5.0),
        ];
        let aims: Vec<DVec3> = (0..LANES)
            .map(|k| DVec3::new((k % 8) as f64 * 0.5 - 2.0, (k / 8) as f64 * 0.5 - 2.0, 5.0))
            .collect();
        let (hits, left_out) = check(v, DVec3::ZERO, &aims);
        assert!(hits > 4, "{hits}");
        // Every ray that misses by more than the margin is left out.
        assert!(hits + left_out >= 60, "{hits} hits, {left_out} left out");
    }

    #[test]
    fn values_beyond_f32_leave_every_ray_to_the_exact_test() {
        let big = 1e39;
        let v = [
            DVec3::new(-big, -big, big),
            DVec3::new(big, -big, big),
            DVec3::new(0.0, big, big),
        ];
        let rays: Vec<Ray> = (0..8)
            .map(|k| {
                Ray::new(
                    DVec3::ZERO,
                    DVec3::new(k as f64 - 4.0, 3.0, 1.0).normalize(),
                )
            })
            .collect();
        assert_eq!(may_hit::<GROUP>(&v, &packet(&rays), 0xff), 0xff);
        assert_eq!(may_hit::<WIDE_GROUP>(&v, &packet(&rays), 0xff), 0xff);
    }
}
