//! The materials, checked: their coefficients, indices of refraction and textures.

use super::*;

pub(super) fn material_path(name: &str) -> String {
    let plain = !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    if plain {
        format!("materials.{name}")
    } else {
        format!("materials[{name:?}]")
    }
}

pub(super) fn material(path: &dyn Display, m: &MaterialDesc) -> R<Material> {
    let p = |f: &str| format!("{path}.{f}");
    let ior = match m.ior {
        IorDesc::Single(v) => Ior::Single(ior(&p("ior"), v)?),
        IorDesc::PerChannel(v) => {
            for (i, c) in v.iter().enumerate() {
                ior(&format!("{}[{i}]", p("ior")), *c)?;
            }
            Ior::PerChannel(v)
        }
        IorDesc::Spectral(s) => Ior::Spectral(dispersion(&p("ior"), s)?),
    };
    let texture = match &m.texture {
        None => None,
        Some(t) => {
            let TextureKind::Checker = t.kind;
            let size = positive(&p("texture.size"), t.size)?;
            let a = reflectance(&p("texture.colors[0]"), t.colors[0])?;
            let b = reflectance(&p("texture.colors[1]"), t.colors[1])?;
            Some(Checker {
                size,
                colors: [a, b],
            })
        }
    };
    let shininess = within(&p("shininess"), m.shininess, 0.0, MAX_SHININESS)?;
    Ok(Material {
        color: reflectance(&p("color"), m.color)?,
        ambient: within(&p("ambient"), m.ambient, 0.0, MAX_RADIANCE)?,
        diffuse: within(&p("diffuse"), m.diffuse, 0.0, MAX_RADIANCE)?,
        specular: within(&p("specular"), m.specular, 0.0, MAX_RECURSIVE)?,
        shininess,
        whole_shininess: Material::whole(shininess),
        transmission: within(&p("transmission"), m.transmission, 0.0, MAX_RECURSIVE)?,
        ior,
        fresnel: m.fresnel,
        texture,
    })
}

/// A dispersion formula whose index is real, finite and positive over the whole visible
/// range, with each step of the argument below.
pub(super) fn dispersion(path: &dyn Display, s: SpectralIorDesc) -> R<Dispersion> {
    use crate::material::spectrum::{LAMBDA_MAX, LAMBDA_MIN};
    let (lo, hi) = (LAMBDA_MIN * 1e-3, LAMBDA_MAX * 1e-3);
    let d = match s {
        SpectralIorDesc::Cauchy([a, b]) => Dispersion::Cauchy {
            a: within(
                &format!("{path}.cauchy[0]"),
                a,
                -MAX_RECURSIVE,
                MAX_RECURSIVE,
            )?,
            b: within(
                &format!("{path}.cauchy[1]"),
                b,
                -MAX_RECURSIVE,
                MAX_RECURSIVE,
            )?,
        },
        SpectralIorDesc::Sellmeier(SellmeierDesc { b, c }) => {
            for i in 0..3 {
                within(
                    &format!("{path}.sellmeier.b[{i}]"),
                    b[i],
                    0.0,
                    MAX_RECURSIVE,
                )?;
                let ci = within(&format!("{path}.sellmeier.c[{i}]"), c[i], 0.0, MAX_RADIANCE)?;
                if ci >= lo * lo && ci <= hi * hi {
                    return Err(bad(
                        &format!("{path}.sellmeier.c[{i}]"),
                        format!(
                            "must not put a resonance inside 380-780 nm (c is λ² in µm²: \
                             outside [{:.4}, {:.4}], got {})",
                            lo * lo,
                            hi * hi,
                            short(ci)
                        ),
                    ));
                }
            }
            Dispersion::Sellmeier { b, c }
        }
    };
    // Cauchy's n is monotonic in λ; with bᵢ, cᵢ >= 0 and no resonance in range every
    // Sellmeier term falls as λ grows. So n over the range lies between its two ends, and
    // checking them checks it all.
    for lambda in [LAMBDA_MIN, LAMBDA_MAX] {
        let n = d.at(lambda);
        if !(n.is_finite() && n >= IOR_RANGE.0 && n <= IOR_RANGE.1) {
            return Err(bad(
                path,
                format!(
                    "must give an index from {} to {} over 380-780 nm (got {} at {lambda} nm)",
                    short(IOR_RANGE.0),
                    short(IOR_RANGE.1),
                    short(n)
                ),
            ));
        }
    }
    Ok(d)
}

/// The scene's materials, checked, in its order, with their names and a name's index.
pub(super) struct Materials<'a> {
    pub list: Vec<Material>,
    pub names: Vec<String>,
    pub by_name: HashMap<&'a str, u32>,
}

impl<'a> Materials<'a> {
    pub(super) fn of(materials: &'a std::collections::BTreeMap<String, MaterialDesc>) -> R<Self> {
        let mut out = Materials {
            list: Vec::with_capacity(materials.len()),
            names: Vec::with_capacity(materials.len()),
            by_name: HashMap::new(),
        };
        for (name, m) in materials {
            let path = material_path(name);
            out.by_name.insert(name.as_str(), out.list.len() as u32);
            out.list.push(material(&path, m)?);
            out.names.push(name.clone());
        }
        Ok(out)
    }
}
