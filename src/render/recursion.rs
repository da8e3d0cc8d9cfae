//! Step 4's recursive rays of the contract's Shading section: the normal they use, the
//! Fresnel split, refraction through a volume's surface (total internal reflection, a
//! dispersive split), a thin sheet's undeviated transmission, and the mirror reflection.

use super::media::{Media, Split, SubRay};
use super::record::{NodeStart, Recorder};
use super::tree::{RayKind, Termination};
use super::tracer::{RayState, Site, Tracer};
use crate::material::{Band, Material, fresnel_dielectric, fresnel_sheet, reflect, refract};
use crate::math::{DVec3, Ray, Rgb, offset_origin};

impl Tracer<'_> {
    /// Step 4's recursive rays: the Fresnel split, refraction and reflection, added to
    /// `color` in that order (refracted rays first, as the tree lists them).
    pub(super) fn recurse<R: Recorder>(
        &mut self,
        ray: &Ray,
        st: &RayState,
        site: &Site,
        mat: &Material,
        color: &mut Rgb,
        rec: &mut R,
    ) {
        let v = ray.dir;
        let n = self.recursion_normal(v, st, site, mat);
        let refl_dir = reflect(v, n).normalize();
        // Ks, or with Fresnel what F gives reflection of Ks + Kt (added below by refraction,
        // and by total internal reflection).
        let mut refl_coef = if mat.fresnel {
            Rgb::BLACK
        } else {
            Rgb::splat(mat.specular)
        };
        if site.sheet {
            self.sheet(ray, st, site, mat, n, &mut refl_coef, color, rec);
        } else {
            if mat.fresnel && mat.transmission == 0.0 {
                refl_coef = self.opaque_fresnel(v, st, site, mat, n) * mat.specular;
            }
            if mat.transmission > 0.0 {
                self.refract_all(v, st, site, mat, n, &mut refl_coef, color, rec);
            }
        }
        if !refl_coef.is_black() {
            let refl_coef = match st.band.channel {
                Some(c) => refl_coef.only(c as usize),
                None => refl_coef,
            };
            let origin = offset_origin(site.surf.p, site.surf.p_err, site.ng, refl_dir);
            let child = RayState {
                kind: RayKind::Reflection,
                band: st.band,
                depth: st.depth + 1,
                weight: st.weight * refl_coef,
                coefficient: refl_coef,
                media: st.media,
                ior: None,
            };
            let r_col = self.trace(&self.world.geometry.ray(origin, refl_dir), child, rec);
            *color += refl_coef * r_col;
        }
    }

    /// The normal the recursive rays use: the shading normal, unless (a smooth mesh) the
    /// mirror direction about it lies on or below the geometric surface, or a refracted
    /// direction about it on or above: then the geometric normal, for every recursive ray of
    /// this hit (the contract's "Shading normals").
    #[inline]
    pub(super) fn recursion_normal(
        &self,
        v: DVec3,
        st: &RayState,
        site: &Site,
        mat: &Material,
    ) -> DVec3 {
        let (ng, ns) = (site.ng, site.ns);
        if ns == ng {
            return ns;
        }
        if reflect(v, ns).normalize().dot(ng) <= 0.0 {
            return ng;
        }
        if mat.transmission > 0.0 && !site.sheet {
            let split = self.split(st, mat);
            let after = self.media_after(st, site);
            for i in 0..split.count() {
                let (n1, n2) = self.iors(st, site, mat, &after, split.get(i).band);
                if let Some((t, _)) = refract(v, ns, n1, n2)
                    && t.dot(ng) >= 0.0
                {
                    return ng;
                }
            }
        }
        ns
    }

    /// How the light of this ray divides when it refracts through `mat`.
    #[inline]
    pub(super) fn split(&self, st: &RayState, mat: &Material) -> Split {
        let s = &self.world.settings;
        Split::of(st.band, mat.ior, s.wavelengths, self.wavelength_jitter)
    }

    /// The media past a volume's surface: entered from outside, left from inside.
    #[inline]
    pub(super) fn media_after(&self, st: &RayState, site: &Site) -> Media {
        if site.inside {
            st.media.left(site.material)
        } else {
            st.media.entered(site.material)
        }
    }

    /// Indices of refraction on this side and the far side of a volume's surface, for band b.
    #[inline]
    pub(super) fn iors(
        &self,
        st: &RayState,
        site: &Site,
        mat: &Material,
        after: &Media,
        b: Band,
    ) -> (f64, f64) {
        if site.inside {
            (mat.ior.at(b), after.ior(self.world, b))
        } else {
            (st.media.ior(self.world, b), mat.ior.at(b))
        }
    }

    /// An opaque Fresnel volume (Kt = 0): the reflectance F of its surface, per channel for
    /// a dispersive material (F for each sub-ray a refraction would make, in its share).
    #[inline]
    pub(super) fn opaque_fresnel(
        &self,
        v: DVec3,
        st: &RayState,
        site: &Site,
        mat: &Material,
        n: DVec3,
    ) -> Rgb {
        let after = self.media_after(st, site);
        self.split(st, mat).combine(|b| {
            let (n1, n2) = self.iors(st, site, mat, &after, b);
            match refract(v, n, n1, n2) {
                Some((_, cos_t)) => fresnel_dielectric(-v.dot(n), cos_t, n1, n2),
                None => 1.0,
            }
        })
    }

    /// Refraction through a volume's surface: one refracted ray per sub-ray of the split,
    /// Snell's law with the indices of both sides; on total internal reflection, or with
    /// Fresnel, the reflected share goes to `refl_coef`.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn refract_all<R: Recorder>(
        &mut self,
        v: DVec3,
        st: &RayState,
        site: &Site,
        mat: &Material,
        n: DVec3,
        refl_coef: &mut Rgb,
        color: &mut Rgb,
        rec: &mut R,
    ) {
        let spec_total = mat.specular + mat.transmission;
        let split = self.split(st, mat);
        let after = self.media_after(st, site);
        for i in 0..split.count() {
            let sub = split.get(i);
            let (n1, n2) = self.iors(st, site, mat, &after, sub.band);
            match refract(v, n, n1, n2) {
                None => {
                    // Total internal reflection: the refracted weight goes to reflection.
                    *refl_coef += sub.coefficient(if mat.fresnel {
                        spec_total
                    } else {
                        mat.transmission
                    });
                    self.stats.terminated.total_internal_reflection += 1;
                    if R::RECORDS {
                        let r = self
                            .world
                            .geometry
                            .ray(site.surf.p, reflect(v, n).normalize());
                        rec.begin(NodeStart {
                            kind: RayKind::Refraction,
                            band: sub.band,
                            depth: st.depth + 1,
                            weight: Rgb::BLACK,
                            coefficient: Rgb::BLACK,
                            ray: &r,
                            ior: Some((n1, n2)),
                        });
                        rec.end(Rgb::BLACK, Some(Termination::TotalInternalReflection));
                    }
                }
                Some((t_dir, cos_t)) => {
                    let kt = if mat.fresnel {
                        let f = fresnel_dielectric(-v.dot(n), cos_t, n1, n2);
                        *refl_coef += sub.coefficient(spec_total * f);
                        spec_total * (1.0 - f)
                    } else {
                        mat.transmission
                    };
                    let coef = sub.coefficient(kt);
                    self.transmitted(st, site, &sub, t_dir, coef, after, (n1, n2), color, rec);
                }
            }
        }
    }

    /// A thin sheet: the one transmitted ray goes on undeviated in the medium the ray is in;
    /// the reflectance (with Fresnel) is F from the lower of the two indices to the higher,
    /// per channel where the material disperses (the contract's "Volumes and thin surfaces").
    #[allow(clippy::too_many_arguments)]
    pub(super) fn sheet<R: Recorder>(
        &mut self,
        ray: &Ray,
        st: &RayState,
        site: &Site,
        mat: &Material,
        n: DVec3,
        refl_coef: &mut Rgb,
        color: &mut Rgb,
        rec: &mut R,
    ) {
        let spec_total = mat.specular + mat.transmission;
        let cos_i = -ray.dir.dot(n);
        let reflectance = || {
            self.split(st, mat)
                .combine(|b| fresnel_sheet(cos_i, st.media.ior(self.world, b), mat.ior.at(b)))
        };
        let kt = if mat.fresnel {
            let f = reflectance();
            *refl_coef = f * spec_total;
            if mat.transmission == 0.0 {
                return;
            }
            // The complement per channel: reflected and transmitted shares sum to Ks + Kt.
            Rgb(f.0.map(|fc| spec_total * (1.0 - fc)))
        } else if mat.transmission > 0.0 {
            Rgb::splat(mat.transmission)
        } else {
            return;
        };
        let coef = match st.band.channel {
            Some(c) => kt.only(c as usize),
            None => kt,
        };
        let n1 = st.media.ior(self.world, st.band);
        let sub = Split::One(st.band).get(0);
        self.transmitted(
            st,
            site,
            &sub,
            ray.dir,
            coef,
            st.media,
            (n1, n1),
            color,
            rec,
        );
    }

    /// Trace one transmitted ray of coefficient `coef` into `media` and add its colour.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub(super) fn transmitted<R: Recorder>(
        &mut self,
        st: &RayState,
        site: &Site,
        sub: &SubRay,
        dir: DVec3,
        coef: Rgb,
        media: Media,
        ior: (f64, f64),
        color: &mut Rgb,
        rec: &mut R,
    ) {
        let origin = offset_origin(site.surf.p, site.surf.p_err, site.ng, dir);
        let child = RayState {
            kind: RayKind::Refraction,
            band: sub.band,
            depth: st.depth + 1,
            weight: st.weight * coef,
            coefficient: coef,
            media,
            ior: Some(ior),
        };
        let c = self.trace(&self.world.geometry.ray(origin, dir), child, rec);
        *color += coef * c;
    }
}
