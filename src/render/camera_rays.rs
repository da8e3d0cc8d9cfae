//! A packet's camera rays, four at a time in AVX2 where the processor has it: lane by lane
//! the very operations of `Camera::direction` and `Ray::new` (IEEE, in their order, none
//! fused), so the same rays to the bit (a test compares them with the ones made one by one).
#![allow(unsafe_code)]

use super::world::World;
use crate::math::{DVec3, Ray};
use std::mem::MaybeUninit;

/// `Ray::new`'s axes (kx, ky, kz) by kz, then by whether dir[kz] < 0 (kx and ky swapped).
const PERMS: [[u8; 3]; 6] = [[1, 2, 0], [2, 1, 0], [2, 0, 1], [0, 2, 1], [0, 1, 2], [1, 0, 2]];

// `fours_avx2` stores a ray's f64 as the twelve in a row from its start.
const _: () = {
    use std::mem::{offset_of, size_of};
    // glam's DVec3 is `repr(C)` x, y, z.
    assert!(size_of::<DVec3>() == 24);
    assert!(offset_of!(Ray, origin) == 0 && offset_of!(Ray, dir) == 24);
    assert!(offset_of!(Ray, inv_dir) == 48 && offset_of!(Ray, shear) == 72);
};

/// Rows of the 4×4 matrix whose columns are a, b, c, e: [a_i b_i c_i e_i] for lane i.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn transpose(
    a: std::arch::x86_64::__m256d,
    b: std::arch::x86_64::__m256d,
    c: std::arch::x86_64::__m256d,
    e: std::arch::x86_64::__m256d,
) -> [std::arch::x86_64::__m256d; 4] {
    use std::arch::x86_64::*;
    // [a0 b0 a2 b2], [a1 b1 a3 b3], and the same of c and e.
    let (ab0, ab1) = (_mm256_unpacklo_pd(a, b), _mm256_unpackhi_pd(a, b));
    let (ce0, ce1) = (_mm256_unpacklo_pd(c, e), _mm256_unpackhi_pd(c, e));
    [
        _mm256_permute2f128_pd::<0x20>(ab0, ce0),
        _mm256_permute2f128_pd::<0x20>(ab1, ce1),
        _mm256_permute2f128_pd::<0x31>(ab0, ce0),
        _mm256_permute2f128_pd::<0x31>(ab1, ce1),
    ]
}

/// `PERMS` by a lane's code: 1 where x dominates (kz = 0), 2 where y does (kz = 1), neither
/// for z, plus 4 where dir[kz] < 0. Codes 3 and 7 (both x and y) do not occur.
const PERM_BY_CODE: [[u8; 3]; 8] = {
    let mut t = [[0; 3]; 8];
    let mut c = 0;
    while c < 8 {
        let kz = if c & 1 != 0 { 0 } else if c & 2 != 0 { 1 } else { 2 };
        t[c] = PERMS[2 * kz + (c >> 2)];
        c += 1;
    }
    t
};

/// The film positions of a packet's camera rays: a list, or the centres of a run of pixels
/// (`Centres`), which are not written out as a list first.
pub(super) trait FilmPositions {
    fn len(&self) -> usize;
    /// Position k (k < len).
    fn at(&self, k: usize) -> [f64; 2];
    /// `f` of the positions in fours, in order (the len / 4 whole fours).
    #[inline(always)]
    fn each_four(&self, f: impl FnMut(Four)) {
        listed_fours(self, f);
    }
}

/// Four film positions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Four {
    /// x's and y's.
    Listed([f64; 4], [f64; 4]),
    /// The centres of pixels (x, y) to (x + 3, y): (x + 0.5 + l, y + 0.5) for l = 0..4.
    Row(u32, u32),
}

impl Four {
    /// The x's and y's (as the AVX2 code makes them).
    #[cfg(test)]
    fn xy(self) -> ([f64; 4], [f64; 4]) {
        match self {
            Four::Listed(x, y) => (x, y),
            // x + 0.5 + l is (x + l) + 0.5: both exact (integers far below 2⁵²).
            Four::Row(x, y) => {
                let (x, y) = (x as f64, y as f64 + 0.5);
                ([x + 0.5, x + 1.5, x + 2.5, x + 3.5], [y; 4])
            }
        }
    }
}

/// `each_four` by `at`.
#[inline(always)]
fn listed_fours<P: FilmPositions + ?Sized>(pos: &P, mut f: impl FnMut(Four)) {
    for j in 0..pos.len() / 4 {
        let p: [[f64; 2]; 4] = std::array::from_fn(|i| pos.at(4 * j + i));
        f(Four::Listed(p.map(|p| p[0]), p.map(|p| p[1])));
    }
}

impl FilmPositions for [[f64; 2]] {
    #[inline(always)]
    fn len(&self) -> usize {
        <[_]>::len(self)
    }
    #[inline(always)]
    fn at(&self, k: usize) -> [f64; 2] {
        self[k]
    }
}

/// The centres of `n` pixels in row order from pixel `start` of a `width`-wide rectangle
/// whose first pixel is (x0, y0): pixel (x, y)'s centre (x + 0.5, y + 0.5), exactly.
#[derive(Clone, Copy)]
pub(super) struct Centres {
    pub x0: u32,
    pub y0: u32,
    pub width: u32,
    pub start: usize,
    pub n: usize,
}

impl FilmPositions for Centres {
    #[inline(always)]
    fn len(&self) -> usize {
        self.n
    }
    #[inline(always)]
    fn at(&self, k: usize) -> [f64; 2] {
        let (i, w) = (self.start + k, self.width as usize);
        [
            (self.x0 as usize + i % w) as f64 + 0.5,
            (self.y0 as usize + i / w) as f64 + 0.5,
        ]
    }
    #[inline(always)]
    fn each_four(&self, mut f: impl FnMut(Four)) {
        let w = self.width as usize;
        if !w.is_multiple_of(4) || !self.start.is_multiple_of(4) {
            return listed_fours(self, f);
        }
        // Whole fours along each row: row by row, from the packet's first pixel.
        let mut left = self.n / 4;
        let (mut x, mut y) = (self.x0 + (self.start % w) as u32, self.y0 + (self.start / w) as u32);
        let x_end = self.x0 + self.width;
        while left > 0 {
            let take = (((x_end - x) / 4) as usize).min(left);
            for q in 0..take as u32 {
                f(Four::Row(x + 4 * q, y));
            }
            left -= take;
            (x, y) = (self.x0, y + 1);
        }
    }
}

/// The camera ray through each film position of `pos`, written into `out` (one a position).
#[inline]
pub(super) fn camera_rays<P: FilmPositions + ?Sized>(
    world: &World,
    pos: &P,
    out: &mut [MaybeUninit<Ray>],
) {
    let n = pos.len().min(out.len());
    let mut done = 0;
    #[cfg(target_arch = "x86_64")]
    if crate::accel::has_avx2() {
        // SAFETY: the processor has AVX2 (`has_avx2` asked it).
        done = unsafe { fours_avx2(world, pos, &mut out[..n]) };
    }
    let (camera, geometry) = (&world.camera, &world.geometry);
    for (k, ray) in out.iter_mut().enumerate().take(n).skip(done) {
        let [px, py] = pos.at(k);
        ray.write(geometry.ray(camera.eye, camera.direction(px, py)));
    }
}

/// The rays of `pos` four at a time, into `out` (no longer than `pos`); returns how many it
/// made (the rest, fewer than four, are the caller's).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn fours_avx2<P: FilmPositions + ?Sized>(
    world: &World,
    pos: &P,
    out: &mut [MaybeUninit<Ray>],
) -> usize {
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
    let centre_offsets = _mm256_setr_pd(0.5, 1.5, 2.5, 3.5);
    let mut made = 0;
    pos.each_four(|four| {
        let Some(o) = out.get_mut(made..made + 4) else {
            return;
        };
        made += 4;
        let (px, py) = match four {
            // As `Four::xy` makes them.
            Four::Row(x, y) => (
                _mm256_add_pd(splat(x as f64), centre_offsets),
                splat(y as f64 + 0.5),
            ),
            Four::Listed(xs, ys) => {
                // SAFETY: each is four f64.
                unsafe { (_mm256_loadu_pd(xs.as_ptr()), _mm256_loadu_pd(ys.as_ptr())) }
            }
        };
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
        if !shear {
            let (dx, dy, dz) = (store(d[0]), store(d[1]), store(d[2]));
            let (ix, iy, iz) = (store(inv[0]), store(inv[1]), store(inv[2]));
            for (i, ray) in o.iter_mut().enumerate() {
                ray.write(Ray {
                    origin: camera.eye,
                    dir: DVec3::new(dx[i], dy[i], dz[i]),
                    inv_dir: DVec3::new(ix[i], iy[i], iz[i]),
                    perm: [0, 1, 2],
                    shear: DVec3::NAN,
                });
            }
            return;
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
        let sz = store(pick(inv[0], inv[1], inv[2]));
        // Each lane's `PERM_BY_CODE` index, from its masks.
        let bit = |m: __m256d, b: i64| _mm256_and_si256(_mm256_castpd_si256(m), _mm256_set1_epi64x(b));
        let code = _mm256_or_si256(_mm256_or_si256(bit(on_x, 1), bit(on_y, 2)), bit(flip, 4));
        let mut codes = [0i64; 4];
        // SAFETY: `codes` holds four i64.
        unsafe { _mm256_storeu_si256(codes.as_mut_ptr().cast(), code) };
        // Each ray's f64 after its origin, [dx dy dz ix] and [iy iz sx sy], as the rows of
        // two 4×4 transposes, stored where `Ray` holds them; then sz and the permutation.
        let first = transpose(d[0], d[1], d[2], inv[0]);
        let second = transpose(inv[1], inv[2], sx, sy);
        for (i, ray) in o.iter_mut().enumerate() {
            let p = ray.as_mut_ptr();
            // SAFETY: `p` is one `Ray`, whose f64 lie in a row from its start (`repr(C)`,
            // checked at the top of this file): 3..7 and 7..11 are dir and inv_dir.x, and
            // inv_dir.yz and shear.xy.
            unsafe {
                let f = p.cast::<f64>();
                (&raw mut (*p).origin).write(camera.eye);
                _mm256_storeu_pd(f.add(3), first[i]);
                _mm256_storeu_pd(f.add(7), second[i]);
                f.add(11).write(sz[i]);
                (&raw mut (*p).perm).write(PERM_BY_CODE[(codes[i] & 7) as usize]);
            }
        }
    });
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

    #[test]
    fn centres_are_the_pixel_centres_and_give_their_rays() {
        let w = world(true);
        for width in [1, 3, 4, 5, 8, 16, 17] {
            for (y0, start, n) in [(0, 0, 64), (5, 4, 13), (22, 64, 7), (1, 3, 1)] {
                let x0 = 2;
                let c = Centres { x0, y0, width, start, n };
                let list: Vec<[f64; 2]> = (start..start + n)
                    .map(|i| {
                        let (x, y) = (x0 + i as u32 % width, y0 + i as u32 / width);
                        [x as f64 + 0.5, y as f64 + 0.5]
                    })
                    .collect();
                for (k, &p) in list.iter().enumerate() {
                    assert_eq!(c.at(k), p);
                }
                let (mut from_centres, mut listed) = (Vec::new(), Vec::new());
                c.each_four(|f| from_centres.push(f.xy()));
                list[..].each_four(|f| listed.push(f.xy()));
                assert_eq!(from_centres.len(), n / 4);
                assert_eq!(from_centres, listed, "width {width}");
                let mut a = vec![MaybeUninit::<Ray>::uninit(); n];
                let mut b = vec![MaybeUninit::<Ray>::uninit(); n];
                camera_rays(&w, &c, &mut a);
                camera_rays(&w, &list[..], &mut b);
                for (a, b) in a.iter().zip(&b) {
                    // SAFETY: `camera_rays` wrote each of them.
                    let (a, b) = unsafe { (a.assume_init_ref(), b.assume_init_ref()) };
                    assert_eq!(format!("{a:?}"), format!("{b:?}"));
                }
            }
        }
    }
}
