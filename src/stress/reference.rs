//! An independent float64 reference renderer for scenes of spheres and planes with one point
//! light: closed-form intersections, the contract's Phong shading and mirror recursion, and
//! the analytic fact that a ray leaving a sphere or plane outward can never hit it again (so
//! it excludes the object it leaves instead of using any offset). The stress suite renders
//! its scenes at the origin, unit scale, with this, and compares the tracer's renders of the
//! same scenes moved and scaled.

use crate::math::{DVec3, Rgb};

#[derive(Clone, Copy, Debug)]
pub struct RefMaterial {
    pub color: [f64; 3],
    pub ka: f64,
    pub kd: f64,
    pub ks: f64,
    pub shininess: f64,
}

#[derive(Clone, Copy, Debug)]
pub enum RefShape {
    Sphere {
        c: DVec3,
        r: f64,
    },
    /// p·n + d = 0 with n unit.
    Plane {
        n: DVec3,
        d: f64,
    },
}

#[derive(Clone, Debug)]
pub struct RefScene {
    pub eye: DVec3,
    pub look_at: DVec3,
    pub up: DVec3,
    pub fov_y: f64,
    pub width: u32,
    pub height: u32,
    pub background: [f64; 3],
    pub ambient: [f64; 3],
    pub light: DVec3,
    pub light_color: [f64; 3],
    pub max_depth: u32,
    pub min_weight: f64,
    pub objects: Vec<(RefShape, RefMaterial)>,
}

fn hit(shape: &RefShape, o: DVec3, d: DVec3) -> Option<f64> {
    match *shape {
        RefShape::Sphere { c, r } => {
            let oc = c - o;
            let tca = oc.dot(d);
            let d2 = oc.dot(oc) - tca * tca;
            if d2 > r * r {
                return None;
            }
            let thc = (r * r - d2).sqrt();
            [tca - thc, tca + thc].into_iter().find(|t| *t > 0.0)
        }
        RefShape::Plane { n, d: off } => {
            let dn = d.dot(n);
            if dn == 0.0 {
                return None;
            }
            let t = -(o.dot(n) + off) / dn;
            (t > 0.0).then_some(t)
        }
    }
}

fn normal(shape: &RefShape, p: DVec3) -> DVec3 {
    match *shape {
        RefShape::Sphere { c, .. } => (p - c).normalize(),
        RefShape::Plane { n, .. } => n,
    }
}

impl RefScene {
    fn closest(&self, o: DVec3, d: DVec3, skip: Option<usize>) -> Option<(usize, f64)> {
        let mut best: Option<(usize, f64)> = None;
        for (i, (s, _)) in self.objects.iter().enumerate() {
            if Some(i) == skip {
                continue;
            }
            if let Some(t) = hit(s, o, d)
                && best.is_none_or(|(_, bt)| t < bt)
            {
                best = Some((i, t));
            }
        }
        best
    }

    fn shade(&self, o: DVec3, d: DVec3, depth: u32, weight: f64, skip: Option<usize>) -> Rgb {
        if depth > self.max_depth || weight < self.min_weight {
            return Rgb(self.background);
        }
        let Some((i, t)) = self.closest(o, d, skip) else {
            return Rgb(self.background);
        };
        let (shape, m) = &self.objects[i];
        let p = o + d * t;
        let mut n = normal(shape, p);
        if n.dot(d) > 0.0 {
            n = -n;
        }
        let mut c = Rgb(m.color) * Rgb(self.ambient) * m.ka;
        let to = self.light - p;
        let dist = to.length();
        let l = to / dist;
        let ndl = n.dot(l);
        if ndl > 0.0
            && !self
                .objects
                .iter()
                .enumerate()
                .any(|(j, (s, _))| j != i && hit(s, p, l).is_some_and(|t| t < dist))
        {
            let r = n * (2.0 * ndl) - l;
            let hl = if m.ks > 0.0 {
                m.ks * r.dot(-d).max(0.0).powf(m.shininess)
            } else {
                0.0
            };
            c += Rgb(self.light_color) * (Rgb(m.color) * (m.kd * ndl) + Rgb::splat(hl));
        }
        if m.ks > 0.0 {
            let rd = (d - n * (2.0 * d.dot(n))).normalize();
            c += self.shade(p, rd, depth + 1, weight * m.ks, Some(i)) * m.ks;
        }
        c
    }

    /// Linear colours at the pixel centres, top row first.
    pub fn render(&self) -> Vec<Rgb> {
        let f = (self.look_at - self.eye).normalize();
        let r = f.cross(self.up).normalize();
        let u = r.cross(f);
        let t = (self.fov_y.to_radians() / 2.0).tan();
        let a = self.width as f64 / self.height as f64;
        let mut out = Vec::with_capacity((self.width * self.height) as usize);
        for y in 0..self.height {
            for x in 0..self.width {
                let sx = 2.0 * (x as f64 + 0.5) / self.width as f64 - 1.0;
                let sy = 1.0 - 2.0 * (y as f64 + 0.5) / self.height as f64;
                let d = (f + r * (sx * a * t) + u * (sy * t)).normalize();
                out.push(self.shade(self.eye, d, 0, 1.0, None));
            }
        }
        out
    }
}
