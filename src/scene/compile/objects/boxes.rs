//! An axis-aligned box.

use super::*;

pub(super) fn add(path: &dyn Display, b: &BoxDesc, cx: &mut Cx) -> R<()> {
    let Cx {
        id, ref mut geo, ..
    } = *cx;
    check_count(path, geo.boxes.len())?;
    let bb = bounds(
        path,
        &BoundsDesc {
            min: b.min,
            max: b.max,
        },
    )?;
    geo.boxes.push((AxisBox { bounds: bb }, id));
    Ok(())
}
