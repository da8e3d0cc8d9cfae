//! `"transform"` of an object or an instance → the affine map it stands for, checked: finite,
//! invertible, affine (a matrix's last row 0 0 0 1).

use super::desc::{ScaleDesc, TransformDesc, TransformStepDesc};
use super::rules::*;
use crate::math::DVec3;
use glam::{DAffine3, DMat3, DQuat};
use std::fmt::Display;

/// A linear part is refused as singular when its determinant is below this fraction of the
/// product of its column lengths (the volume it keeps of a unit cube, relative to its
/// stretch): below it, inverting it loses all but a few significant digits.
const SINGULAR: f64 = 1e-12;

pub(super) fn transform(path: &dyn Display, t: &TransformDesc) -> R<DAffine3> {
    let m = match t {
        TransformDesc::Step(s) => step(path, s)?,
        // Applied first to last: the first step is the innermost.
        TransformDesc::Steps(list) => {
            let mut m = DAffine3::IDENTITY;
            for (i, s) in list.iter().enumerate() {
                m = step(&Index(path, i), s)? * m;
            }
            m
        }
    };
    check(path, m)
}

fn step(path: &dyn Display, s: &TransformStepDesc) -> R<DAffine3> {
    let m = match s {
        TransformStepDesc::Matrix(m) => {
            let rows = m.matrix;
            for (i, r) in rows.iter().enumerate() {
                for (j, v) in r.iter().enumerate() {
                    num(&Index(&Index(&Field(path, "matrix"), i), j), *v)?;
                }
            }
            if rows[3] != [0.0, 0.0, 0.0, 1.0] {
                return Err(bad(
                    &format!("{path}.matrix[3]"),
                    format!(
                        "must be [0, 0, 0, 1]: only affine maps place objects (got {:?})",
                        rows[3]
                    ),
                ));
            }
            let col = |j: usize| DVec3::new(rows[0][j], rows[1][j], rows[2][j]);
            DAffine3::from_mat3_translation(DMat3::from_cols(col(0), col(1), col(2)), col(3))
        }
        TransformStepDesc::Srt(s) => {
            let scale = match &s.scale {
                None => DVec3::ONE,
                Some(ScaleDesc::Uniform(k)) => DVec3::splat(num(&Field(path, "scale"), *k)?),
                Some(ScaleDesc::PerAxis(v)) => vec3(&Field(path, "scale"), *v)?,
            };
            if scale.cmpeq(DVec3::ZERO).any() {
                return Err(bad(
                    &format!("{path}.scale"),
                    "must not be zero on any axis (the object would have no volume)",
                ));
            }
            let rotation = match &s.rotate {
                None => DQuat::IDENTITY,
                Some(r) => {
                    let rotate = Field(path, "rotate");
                    let axis = direction(&Field(&rotate, "axis"), r.axis)?;
                    let deg = num(&Field(&rotate, "degrees"), r.degrees)?;
                    DQuat::from_axis_angle(axis, deg.to_radians())
                }
            };
            let translate = match s.translate {
                None => DVec3::ZERO,
                Some(v) => vec3(&Field(path, "translate"), v)?,
            };
            DAffine3::from_scale_rotation_translation(scale, rotation, translate)
        }
    };
    check(path, m)
}

fn check(path: &dyn Display, m: DAffine3) -> R<DAffine3> {
    let l = m.matrix3;
    let finite = l.is_finite() && m.translation.is_finite();
    let stretch = l.x_axis.length() * l.y_axis.length() * l.z_axis.length();
    if !finite || !stretch.is_finite() {
        return Err(bad(path, "overflows: the map is beyond the range of f64"));
    }
    if !(l.determinant().abs() > SINGULAR * stretch) {
        return Err(bad(
            path,
            "must be invertible (it flattens space onto a plane or a line)",
        ));
    }
    let inv = m.inverse();
    if !(inv.matrix3.is_finite() && inv.translation.is_finite()) {
        return Err(bad(path, "its inverse overflows f64"));
    }
    Ok(m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::desc::TransformDesc;

    fn parse(json: &str) -> TransformDesc {
        serde_json::from_str(json).unwrap()
    }

    #[test]
    fn scale_rotate_translate_apply_in_that_order_and_lists_first_to_last() {
        let m = transform(
            &"t",
            &parse(r#"{"scale": 2, "rotate": {"axis": [0, 0, 1], "degrees": 90}, "translate": [1, 0, 0]}"#),
        )
        .unwrap();
        let p = m.transform_point3(DVec3::new(1.0, 0.0, 0.0));
        assert!((p - DVec3::new(1.0, 2.0, 0.0)).length() < 1e-12, "{p}");
        let m = transform(
            &"t",
            &parse(r#"[{"translate": [1, 0, 0]}, {"scale": [2, 1, 1]}]"#),
        )
        .unwrap();
        let p = m.transform_point3(DVec3::ZERO);
        assert_eq!(p, DVec3::new(2.0, 0.0, 0.0));
        let m = transform(
            &"t",
            &parse(r#"{"matrix": [[1, 0, 0, 5], [0, 1, 0, 6], [0, 0, 1, 7], [0, 0, 0, 1]]}"#),
        )
        .unwrap();
        assert_eq!(m.transform_point3(DVec3::ZERO), DVec3::new(5.0, 6.0, 7.0));
    }

    #[test]
    fn bad_maps_are_refused_at_their_path() {
        let e = transform(&"objects[0].transform", &parse(r#"{"scale": [1, 0, 1]}"#)).unwrap_err();
        assert_eq!(e.path, "objects[0].transform.scale");
        let e = transform(
            &"t",
            &parse(r#"{"matrix": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1]]}"#),
        )
        .unwrap_err();
        assert_eq!(e.path, "t.matrix[3]");
        let e = transform(
            &"t",
            &parse(r#"{"matrix": [[1, 2, 3, 0], [2, 4, 6, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}"#),
        )
        .unwrap_err();
        assert!(e.message.contains("invertible"), "{e}");
        let e = transform(
            &"t",
            &parse(r#"[{}, {"rotate": {"axis": [0, 0, 0], "degrees": 3}}]"#),
        )
        .unwrap_err();
        assert_eq!(e.path, "t[1].rotate.axis");
        let e = transform(
            &"t",
            &parse(r#"[{"scale": 1e100}, {"scale": 1e100}, {"scale": 1e100}, {"scale": 1e100}]"#),
        )
        .unwrap_err();
        assert!(e.message.contains("overflows"), "{e}");
    }
}
