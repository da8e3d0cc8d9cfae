//! A packet's camera rays, four at a time in AVX2 where the processor has it: lane by lane
//! the very operations of `Camera::direction` and `Ray::new` (IEEE, in their order, none
//! fused), so the same rays to the bit (a test compares them with the ones made one by one).
#![allow(unsafe_code)]

use super::world::World;
use crate::math::{DVec3, Ray};
use std::mem::MaybeUninit;

/// `Ray::new`'s axes (kx, ky, kz) by kz, then by whether dir[kz] < 0 (kx and ky swapped).
const PERMS: [[u8; 3]; 6] = [[1, 2, 0], [2, 1, 0], [2, 0, 1], [0, 2, 1], [0, 1, 2], [1, 0, 2]];

/// The camera ray through each film position of `pos`, written into `out` (one a position).
#[inline]
pub(super) fn camera_rays(world: &World, pos: &[[f64; 2]], out: &mut [MaybeUninit<Ray>]) {
    let n = pos.len().min(out.len());
    let mut done = 0;
    #[cfg(target_arch = "x86_64")]
    if crate::accel::has_avx2() {
        // SAFETY: the processor has AVX2 (`has_avx2` asked it).
        done = unsafe { fours_avx2(world, &pos[..n], &mut out[..n]) };
    }
    let (camera, geometry) = (&world.camera, &world.geometry);
    for (&[px, py], ray) in pos[done..n].iter().zip(&mut out[done..n]) {
        ray.write(geometry.ray(camera.eye, camera.direction(px, py)));
    }
}

/// The rays of `pos` four at a time; returns how many it made (the rest, fewer than four,
/// are the caller's).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn fours_avx2(world: &World, pos: &[[f64; 2]], out: &mut [MaybeUninit<Ray>]) -> usize {
    use std::arch::x86_64::*;
    let camera = &world.camera;
    let shear = world.geometry.shears();
    let [f, r, u] = camera.frame();
    let splat = |v: f64| _mm256_set1_pd(v);
    let (w, h) = (splat(camera.width as f64), splat(camera.height as f64));
    let (one, two) = (splat(1.0), splat(2.0));
    let abs_mask = _mm256_castsi256_pd(_mm256_set1_epi64x(i64::MAX));
    let zero = _mm256_setzero_pd();
    let store = |v: __m256d| {
        let mut a = [0.0; 4];
        // SAFETY: `a` holds four f64.
        unsafe { _mm256_storeu_pd(a.as_mut_ptr(), v) };
        a
    };
    let mut made = 0;
    for (p, o) in pos.chunks_exact(4).zip(out.chunks_exact_mut(4)) {
        // SAFETY: `p` is four [f64; 2], eight f64 in a row.
        let (a, b) = unsafe {
            let q = p.as_ptr().cast::<f64>();
            (_mm256_loadu_pd(q), _mm256_loadu_pd(q.add(4)))
        };
        // [p0 p2 p1 p3] within the lanes, put in order.
        let px = _mm256_permute4x64_pd::<0b11_01_10_00>(_mm256_unpacklo_pd(a, b));
        let py = _mm256_permute4x64_pd::<0b11_01_10_00>(_mm256_unpackhi_pd(a, b));
        // direction: 2·px/w − 1, 1 − 2·py/h, (f + r·sx) + u·sy, times 1/√((x² + y²) + z²).
        let sx = _mm256_sub_pd(_mm256_div_pd(_mm256_mul_pd(two, px), w), one);
        let sy = _mm256_sub_pd(one, _mm256_div_pd(_mm256_mul_pd(two, py), h));
        let axis = |a: usize| {
            let fr = _mm256_add_pd(splat(f[a]), _mm256_mul_pd(splat(r[a]), sx));
            _mm256_add_pd(fr, _mm256_mul_pd(splat(u[a]), sy))
        };
        let (vx, vy, vz) = (axis(0), axis(1), axis(2));
        let dot = _mm256_add_pd(
            _mm256_add_pd(_mm256_mul_pd(vx, vx), _mm256_mul_pd(vy, vy)),
            _mm256_mul_pd(vz, vz),
        );
        let inv_len = _mm256_div_pd(one, _mm256_sqrt_pd(dot));
        let d = [vx, vy, vz].map(|v| _mm256_mul_pd(v, inv_len));
        let inv = d.map(|v| _mm256_div_pd(one, v));
        let (dx, dy, dz) = (store(d[0]), store(d[1]), store(d[2]));
        let (ix, iy, iz) = (store(inv[0]), store(inv[1]), store(inv[2]));
        if !shear {
            for (i, ray) in o.iter_mut().enumerate() {
                ray.write(Ray {
                    origin: camera.eye,
                    dir: DVec3::new(dx[i], dy[i], dz[i]),
                    inv_dir: DVec3::new(ix[i], iy[i], iz[i]),
                    perm: [0, 1, 2],
                    shear: DVec3::NAN,
                });
            }
            made += 4;
            continue;
        }
        // Ray::new's frame: kz where x, else y, dominates; (kx, ky) the next axes cyclically,
        // swapped where dir[kz] < 0.
        let a = d.map(|v| _mm256_and_pd(v, abs_mask));
        let gt = |p: __m256d, q: __m256d| _mm256_cmp_pd::<_CMP_GT_OQ>(p, q);
        let on_x = _mm256_and_pd(gt(a[0], a[1]), gt(a[0], a[2]));
        let on_y = _mm256_andnot_pd(on_x, gt(a[1], a[2]));
        let pick = |x: __m256d, y: __m256d, z: __m256d| {
            _mm256_blendv_pd(_mm256_blendv_pd(z, y, on_y), x, on_x)
        };
        let kz_d = pick(d[0], d[1], d[2]);
        let (next, after) = (pick(d[1], d[2], d[0]), pick(d[2], d[0], d[1]));
        let flip = _mm256_cmp_pd::<_CMP_LT_OQ>(kz_d, zero);
        let sx = _mm256_div_pd(_mm256_blendv_pd(next, after, flip), kz_d);
        let sy = _mm256_div_pd(_mm256_blendv_pd(after, next, flip), kz_d);
        let (sx, sy, sz) = (store(sx), store(sy), store(pick(inv[0], inv[1], inv[2])));
        let (x_bits, y_bits) = (_mm256_movemask_pd(on_x), _mm256_movemask_pd(on_y));
        let flip_bits = _mm256_movemask_pd(flip);
        for (i, ray) in o.iter_mut().enumerate() {
            // kz is 0 on x, 1 on y (never both: `on_y` excludes x), else 2.
            let kz = 2 - 2 * (x_bits >> i & 1) - (y_bits >> i & 1);
            let flipped = flip_bits >> i & 1;
            let [kx, ky, kz] = PERMS[(2 * kz + flipped) as usize];
            ray.write(Ray {
                origin: camera.eye,
                dir: DVec3::new(dx[i], dy[i], dz[i]),
                inv_dir: DVec3::new(ix[i], iy[i], iz[i]),
                perm: [kx, ky, kz],
                shear: DVec3::new(sx[i], sy[i], sz[i]),
            });
        }
        made += 4;
    }
    made
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Scene;

    fn world(with_triangles: bool) -> World {
        let mut objects = vec![serde_json::json!({"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"})];
        if with_triangles {
            objects.push(serde_json::json!({"type": "triangle", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "material": "m"}));
        }
        let v = serde_json::json!({
            "camera": {"eye": [0.3, -2.0, 7.5], "look_at": [0.1, 0.2, 0], "up": [0.2, 1, 0.1], "fov_y": 70, "width": 37, "height": 23},
            "materials": {"m": {}},
            "objects": objects
        });
        Scene::from_desc(serde_json::from_value(v).unwrap(), &Default::default()).unwrap().world
    }

    #[test]
    fn rays_made_four_at_a_time_are_the_rays_made_one_by_one() {
        for shear in [true, false] {
            let w = world(shear);
            assert_eq!(w.geometry.shears(), shear);
            // Every pixel corner and centre of the film, and positions beyond it, in runs that
            // are not multiples of four.
            let mut pos = Vec::new();
            for y in -2..26 {
                for x in -3..41 {
                    pos.push([x as f64 * 0.5, y as f64 * 0.5 + 0.25]);
                }
            }
            let mut out = vec![MaybeUninit::<Ray>::uninit(); pos.len()];
            for run in [1, 3, 4, 7, 64] {
                for (p, o) in pos.chunks(run).zip(out.chunks_mut(run)) {
                    camera_rays(&w, p, o);
                }
                for (&[px, py], o) in pos.iter().zip(&out) {
                    // SAFETY: `camera_rays` wrote each of them.
                    let got = unsafe { o.assume_init_ref() };
                    let want = w.geometry.ray(w.camera.eye, w.camera.direction(px, py));
                    let bits = |v: DVec3| v.to_array().map(f64::to_bits);
                    assert_eq!(bits(got.origin), bits(want.origin));
                    assert_eq!(bits(got.dir), bits(want.dir), "at {px}, {py}");
                    assert_eq!(bits(got.inv_dir), bits(want.inv_dir));
                    assert_eq!(got.perm, want.perm, "at {px}, {py}");
                    assert_eq!(bits(got.shear), bits(want.shear), "at {px}, {py}");
                }
            }
        }
    }
}
