//! A plane p·normal + offset = 0, placed by carrying its equation.

use super::*;

pub(super) fn add(path: &dyn Display, pl: &PlaneDesc, cx: &mut Cx) -> R<()> {
    let Cx {
        id,
        ref mut geo,
        place,
        ..
    } = *cx;
    let p = |f| Field(path, f);
    check_count(path, geo.planes.len())?;
    let n = vec3(&p("normal"), pl.normal)?;
    direction(&p("normal"), pl.normal)?;
    let c = num(&p("offset"), pl.offset)?;
    // n·q + c = 0 with q = A⁻¹w + g: (A⁻ᵀn)·w + (n·g + c) = 0.
    let (n, c) = match place {
        None => (n, c),
        Some(pl) => {
            let inv = pl.to_object;
            let (n2, c2) = (
                inv.matrix3.transpose().mul_vec3(n),
                n.dot(inv.translation) + c,
            );
            if !(n2.is_finite() && c2.is_finite() && n2 != DVec3::ZERO) {
                return Err(bad(
                    &p("transform"),
                    "places the plane beyond the range of f64",
                ));
            }
            (n2, c2)
        }
    };
    geo.planes.push((Plane::new(n, c), id));
    Ok(())
}
