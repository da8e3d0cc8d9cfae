//! The lights, checked.

use super::*;

pub(super) fn light(path: &dyn Display, l: &LightDesc) -> R<Light> {
    Ok(match l {
        LightDesc::Point(p) => Light {
            kind: LightKind::Point {
                position: vec3(&format!("{path}.position"), p.position)?,
            },
            color: radiance(&format!("{path}.color"), p.color)?,
        },
        LightDesc::Directional(d) => {
            let dir = direction(&format!("{path}.direction"), d.direction)?;
            let r = d.angular_radius;
            if !(r.is_finite() && (0.0..90.0).contains(&r)) {
                return Err(bad(
                    &format!("{path}.angular_radius"),
                    format!("must be a number of degrees in [0, 90) (got {})", short(r)),
                ));
            }
            // A zero radius is a single direction no ray can hit exactly: invisible.
            let cos_radius = if r > 0.0 {
                r.to_radians().cos()
            } else {
                f64::INFINITY
            };
            Light {
                kind: LightKind::Directional {
                    to_light: -dir,
                    cos_radius,
                },
                color: radiance(&format!("{path}.color"), d.color)?,
            }
        }
    })
}

/// Every light, checked, within the limit on their number.
pub(super) fn lights(lights: &[LightDesc], limits: &Limits) -> R<Vec<Light>> {
    if lights.len() > limits.max_lights {
        return Err(SceneError::limit(
            "lights",
            format!(
                "at most {} lights are allowed (got {})",
                limits.max_lights,
                lights.len()
            ),
        ));
    }
    lights
        .iter()
        .enumerate()
        .map(|(i, l)| light(&Index(&"lights", i), l))
        .collect()
}
