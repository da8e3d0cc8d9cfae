use crate::math::DVec3;

/// Mirror `d` about the unit normal `n` (either side).
#[inline]
pub fn reflect(d: DVec3, n: DVec3) -> DVec3 {
    d - n * (2.0 * d.dot(n))
}

/// Snell refraction of the unit direction `d` through a surface with unit normal `n` facing
/// the incoming ray (d·n <= 0), from index `n1` into `n2`. Returns the unit refracted
/// direction and cos θt, or None on total internal reflection.
#[inline]
pub fn refract(d: DVec3, n: DVec3, n1: f64, n2: f64) -> Option<(DVec3, f64)> {
    let eta = n1 / n2;
    let cos_i = (-d.dot(n)).min(1.0);
    // sin²θi as (1 − cos)(1 + cos): no cancellation near normal incidence.
    let sin2_i = ((1.0 - cos_i) * (1.0 + cos_i)).max(0.0);
    let sin2_t = eta * eta * sin2_i;
    if sin2_t >= 1.0 {
        return None;
    }
    let cos_t = ((1.0 - sin2_t).max(0.0)).sqrt();
    let t = d * eta + n * (eta * cos_i - cos_t);
    Some((t.normalize(), cos_t))
}

/// Exact unpolarised dielectric Fresnel reflectance from the incident and transmitted cosines.
#[inline]
pub fn fresnel_dielectric(cos_i: f64, cos_t: f64, n1: f64, n2: f64) -> f64 {
    let rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t);
    let rp = (n2 * cos_i - n1 * cos_t) / (n2 * cos_i + n1 * cos_t);
    0.5 * (rs * rs + rp * rp)
}

/// Reflectance of a thin sheet (a surface with no inside) at incidence cos θi between the
/// media of indices n1 and n2: the dielectric F from the lower index to the higher, whichever
/// side the ray comes from, so a sheet never totally reflects and both faces agree.
#[inline]
pub fn fresnel_sheet(cos_i: f64, n1: f64, n2: f64) -> f64 {
    let (lo, hi) = if n1 <= n2 { (n1, n2) } else { (n2, n1) };
    let eta = lo / hi;
    let sin2_i = ((1.0 - cos_i) * (1.0 + cos_i)).max(0.0);
    let cos_t = (1.0 - eta * eta * sin2_i).max(0.0).sqrt();
    fresnel_dielectric(cos_i, cos_t, lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reflection_keeps_the_tangent_and_flips_the_normal_part() {
        let d = DVec3::new(1.0, -1.0, 0.0).normalize();
        let r = reflect(d, DVec3::Y);
        assert!((r - DVec3::new(1.0, 1.0, 0.0).normalize()).length() < 1e-15);
    }

    #[test]
    fn refraction_obeys_snells_law() {
        let d = DVec3::new(0.6, -0.8, 0.0);
        let (t, cos_t) = refract(d, DVec3::Y, 1.0, 1.5).unwrap();
        let sin_i = d.x;
        let sin_t = t.x;
        assert!((sin_i - 1.5 * sin_t).abs() < 1e-15);
        assert!((t.y + cos_t).abs() < 1e-15);
        assert!((t.length() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn total_internal_reflection_just_past_the_critical_angle() {
        let crit = (1.0f64 / 1.5).asin();
        let dir = |a: f64| DVec3::new(a.sin(), -a.cos(), 0.0);
        assert!(refract(dir(crit - 1e-9), DVec3::Y, 1.5, 1.0).is_some());
        assert!(refract(dir(crit + 1e-9), DVec3::Y, 1.5, 1.0).is_none());
    }

    #[test]
    fn fresnel_at_normal_incidence_is_the_schlick_r0() {
        let f = fresnel_dielectric(1.0, 1.0, 1.0, 1.5);
        assert!((f - 0.04).abs() < 1e-15);
    }

    #[test]
    fn fresnel_goes_to_one_at_grazing_incidence() {
        let (_, cos_t) =
            refract(DVec3::new(1.0, -1e-9, 0.0).normalize(), DVec3::Y, 1.0, 1.5).unwrap();
        assert!(fresnel_dielectric(1e-9, cos_t, 1.0, 1.5) > 0.999_999);
    }

    #[test]
    fn a_sheet_reflects_the_same_from_either_side_and_never_totally() {
        for cos_i in [1.0, 0.7, 0.2, 1e-3] {
            let a = fresnel_sheet(cos_i, 1.0, 1.5);
            let b = fresnel_sheet(cos_i, 1.5, 1.0);
            assert_eq!(a, b);
            assert!((0.04 - 1e-15..1.0).contains(&a));
        }
        assert_eq!(fresnel_sheet(0.5, 1.3, 1.3), 0.0);
    }
}
