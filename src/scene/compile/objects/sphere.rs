//! A sphere: a centre and a radius > 0; seen from both sides, or from inside only.

use super::*;

pub(super) fn add(path: &dyn Display, s: &SphereDesc, cx: &mut Cx) -> R<()> {
    let Cx {
        id, ref mut geo, ..
    } = *cx;
    let p = |f| Field(path, f);
    let center = vec3(&p("center"), s.center)?;
    let radius = positive(&p("radius"), s.radius)?;
    if s.inside_only {
        // A quadric that a ray meets only on its way out.
        check_count(path, geo.quadrics.len())?;
        geo.quadrics
            .push((Quadric::inside_sphere(center, radius), id));
    } else {
        check_count(path, geo.spheres.len())?;
        geo.spheres.push((Sphere { center, radius }, id));
    }
    Ok(())
}
