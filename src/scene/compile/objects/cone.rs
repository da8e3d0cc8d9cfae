//! An open cone or cylinder, seen from both sides or from inside only.

use super::*;

pub(super) fn add(path: &dyn Display, c: &ConeDesc, cx: &mut Cx) -> R<()> {
    let Cx {
        id, ref mut geo, ..
    } = *cx;
    let p = |f| Field(path, f);
    let base = vec3(&p("base"), c.base)?;
    let apex = vec3(&p("apex"), c.apex)?;
    let r0 = non_negative(&p("base_radius"), c.base_radius)?;
    let r1 = non_negative(&p("apex_radius"), c.apex_radius)?;
    if r0 == 0.0 && r1 == 0.0 {
        return Err(bad(path, "base_radius and apex_radius must not both be 0"));
    }
    let h = (apex - base).length();
    if !(h > SHAPE_TOLERANCE * base.abs().max(apex.abs()).max_element()) || !h.is_finite() {
        return Err(bad(
            &p("apex"),
            "must differ from base (the cone has no height)",
        ));
    }
    check_count(path, geo.cones.len())?;
    let cone = Cone::new(base, r0, apex, r1);
    let cone = if c.inside_only {
        cone.inside_only()
    } else {
        cone
    };
    geo.cones.push((cone, id));
    Ok(())
}
