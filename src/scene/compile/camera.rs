//! The camera, checked: a view direction, an `up` not along it, a field of view, a size.

use super::*;

/// Cameras with `up` within this angle (radians, as its sine) of the view direction are
/// refused: the image's right vector would be mostly rounding.
pub(super) const CAMERA_PARALLEL_SINE: f64 = 1e-6;

pub(super) fn camera(c: &CameraDesc, limits: &Limits) -> R<Camera> {
    let eye = vec3(&"camera.eye", c.eye)?;
    let look_at = vec3(&"camera.look_at", c.look_at)?;
    let up = direction(&"camera.up", c.up)?;
    if !(c.fov_y.is_finite() && c.fov_y > 0.0 && c.fov_y < 180.0) {
        return Err(bad(
            &"camera.fov_y",
            format!(
                "must be a number in (0, 180) degrees (got {})",
                short(c.fov_y)
            ),
        ));
    }
    let f = look_at - eye;
    let len = f.length();
    if !(len > 0.0 && len.is_finite()) {
        return Err(bad(
            &"camera.look_at",
            "must differ from camera.eye (the view direction is zero)",
        ));
    }
    if (f / len).cross(up).length() < CAMERA_PARALLEL_SINE {
        return Err(bad(
            &"camera.up",
            "must not be parallel to the view direction (look_at - eye)",
        ));
    }
    for (name, v) in [("width", c.width), ("height", c.height)] {
        if v == 0 {
            return Err(bad(
                &format!("camera.{name}"),
                "must be an integer >= 1 (got 0)",
            ));
        }
        if v > limits.max_dimension {
            return Err(SceneError::limit(
                format!("camera.{name}"),
                format!("must be <= {} (got {v})", limits.max_dimension),
            ));
        }
    }
    let pixels = c.width as u64 * c.height as u64;
    if pixels > limits.max_pixels {
        return Err(SceneError::limit(
            "camera",
            format!(
                "width × height must be <= {} pixels (got {} × {} = {pixels})",
                limits.max_pixels, c.width, c.height
            ),
        ));
    }
    Ok(Camera::new(eye, look_at, up, c.fov_y, c.width, c.height))
}
