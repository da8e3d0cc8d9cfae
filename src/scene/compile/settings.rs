//! The render settings, checked against the limits.

use super::*;

pub(super) fn settings(r: &RenderDesc, limits: &Limits, spectral: bool) -> R<Settings> {
    if r.max_depth > limits.max_depth {
        return Err(SceneError::limit(
            "render.max_depth",
            format!("must be <= {} (got {})", limits.max_depth, r.max_depth),
        ));
    }
    non_negative(&"render.min_weight", r.min_weight)?;
    if r.samples == 0 {
        return Err(bad(&"render.samples", "must be an integer >= 1 (got 0)"));
    }
    if r.samples > limits.max_samples {
        return Err(SceneError::limit(
            "render.samples",
            format!("must be <= {} (got {})", limits.max_samples, r.samples),
        ));
    }
    let adaptive = if let Some(a) = &r.adaptive {
        positive(&"render.adaptive.threshold", a.threshold)?;
        if a.max_samples == 0 {
            return Err(bad(
                &"render.adaptive.max_samples",
                "must be an integer >= 1 (got 0)",
            ));
        }
        if a.max_samples > limits.max_samples {
            return Err(SceneError::limit(
                "render.adaptive.max_samples",
                format!("must be <= {} (got {})", limits.max_samples, a.max_samples),
            ));
        }
        // Pixels whose corners differ get the first max_samples points of their sequence.
        Some(Adaptive {
            threshold: a.threshold,
            max_samples: a.max_samples,
        })
    } else {
        None
    };
    if r.wavelengths == 0 {
        return Err(bad(
            &"render.wavelengths",
            "must be an integer >= 1 (got 0)",
        ));
    }
    let default = r.wavelengths == RenderDesc::default().wavelengths;
    if (spectral || !default) && r.wavelengths > limits.max_wavelengths {
        return Err(SceneError::limit(
            "render.wavelengths",
            format!(
                "must be <= {} (got {})",
                limits.max_wavelengths, r.wavelengths
            ),
        ));
    }
    if let Some(n) = r.max_rays
        && n > limits.max_rays
    {
        return Err(SceneError::limit(
            "render.max_rays",
            format!(
                "must be at most the server's budget of {} rays (got {n})",
                limits.max_rays
            ),
        ));
    }
    if r.max_rays == Some(0) {
        return Err(bad(&"render.max_rays", "must be an integer >= 1 (got 0)"));
    }
    Ok(Settings {
        max_depth: r.max_depth,
        wavelengths: r.wavelengths,
        max_rays: r.max_rays.unwrap_or(u64::MAX).min(limits.max_rays),
        min_weight: r.min_weight,
        samples: SamplePattern::for_count(r.samples),
        seed: r.seed,
        adaptive,
    })
}
