//! A general quadric clipped to its bounds.

use super::*;

pub(super) fn add(path: &dyn Display, q: &QuadricDesc, cx: &mut Cx) -> R<()> {
    let Cx {
        id, ref mut geo, ..
    } = *cx;
    let p = |f| Field(path, f);
    check_count(path, geo.quadrics.len())?;
    for (i, k) in q.coefficients.iter().enumerate() {
        num(&Index(&p("coefficients"), i), *k)?;
    }
    if q.coefficients[..9].iter().all(|k| *k == 0.0) {
        return Err(bad(
            &p("coefficients"),
            "must have a non-zero quadratic or linear term (A..I all zero)",
        ));
    }
    let b = bounds(&p("bounds"), &q.bounds)?;
    geo.quadrics.push((Quadric::new(q.coefficients, b), id));
    Ok(())
}
