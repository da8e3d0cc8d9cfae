//! A sphere: a centre and a radius > 0.

use super::*;

pub(super) fn add(path: &dyn Display, s: &SphereDesc, cx: &mut Cx) -> R<()> {
    let Cx {
        id, ref mut geo, ..
    } = *cx;
    let p = |f| Field(path, f);
    check_count(path, geo.spheres.len())?;
    let center = vec3(&p("center"), s.center)?;
    let radius = positive(&p("radius"), s.radius)?;
    geo.spheres.push((Sphere { center, radius }, id));
    Ok(())
}
