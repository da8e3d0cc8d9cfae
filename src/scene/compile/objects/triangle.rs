//! A lone triangle, placed by moving its vertices.

use super::*;

pub(super) fn add(path: &dyn Display, t: &TriangleDesc, cx: &mut Cx) -> R<()> {
    let Cx {
        id,
        ref mut geo,
        place,
        ..
    } = *cx;
    let p = |f| Field(path, f);
    let v = t
        .vertices
        .iter()
        .enumerate()
        .map(|(i, v)| placed(path, place, vec3(&Index(&p("vertices"), i), *v)?))
        .collect::<R<Vec<_>>>()?;
    if degenerate(v[0], v[1], v[2]) {
        return Err(bad(
            &p("vertices"),
            "must not be collinear (the triangle has no area)",
        ));
    }
    add_mesh(geo, id, &v, (None, None), &[[0, 1, 2]], false, None, path)?;
    Ok(())
}
