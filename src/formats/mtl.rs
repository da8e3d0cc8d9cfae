//! Wavefront material libraries (`.mtl`, named by an OBJ's `mtllib`): each `newmtl NAME` and
//! the statements after it made a scene material.
//!
//! | .mtl | material |
//! | --- | --- |
//! | `Kd r g b` | `color` (with `diffuse` = 1: the colour is the diffuse reflectance) |
//! | `Ka r g b` | `ambient` = the mean of r, g, b (the ambient term is Ka × `color`) |
//! | `Ks r g b` | `specular` = their mean (in raytree the highlight's and the mirror ray's weight) |
//! | `Ns s` | `shininess` |
//! | `d a` / `Tr t` | `transmission` = 1 − a (or t), with `diffuse` and `ambient` scaled by a |
//! | `Ni n` | `ior`, read where the material lets light through (as NFF's) |
//! | `illum 0`, `1` | no specular term; `5`, `7`: `fresnel`; others as they are |
//!
//! Texture maps (`map_Kd`, `bump`, ...) and every other statement are read past, each
//! keyword with a warning at its first line.

use super::mesh::MeshError;
use crate::scene::desc::{IorDesc, MaterialDesc};

/// What a .mtl holds: its materials in order, each with the line of its `newmtl`, and what
/// was read past.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MtlData {
    pub materials: Vec<(usize, String, MaterialDesc)>,
    pub warnings: Vec<(usize, String)>,
}

/// One material's statements as read, turned into a `MaterialDesc` once it ends.
#[derive(Default)]
struct Read {
    kd: Option<[f64; 3]>,
    ka: Option<[f64; 3]>,
    ks: Option<[f64; 3]>,
    ns: Option<f64>,
    d: Option<f64>,
    ni: Option<f64>,
    illum: Option<u32>,
}

impl Read {
    fn material(&self) -> MaterialDesc {
        let mut m = MaterialDesc::default();
        let mean = |c: [f64; 3]| (c[0] + c[1] + c[2]) / 3.0;
        let opacity = self.d.unwrap_or(1.0);
        if let Some(kd) = self.kd {
            m.color = kd;
            m.diffuse = 1.0;
        }
        if let Some(ka) = self.ka {
            m.ambient = mean(ka);
        }
        m.diffuse *= opacity;
        m.ambient *= opacity;
        m.transmission = 1.0 - opacity;
        m.specular = match self.illum {
            Some(0 | 1) => 0.0,
            _ => self.ks.map_or(0.0, mean),
        };
        if let Some(ns) = self.ns {
            m.shininess = ns;
        }
        if m.transmission > 0.0
            && let Some(ni) = self.ni
        {
            m.ior = IorDesc::Single(ni);
        }
        m.fresnel = matches!(self.illum, Some(5 | 7));
        m
    }
}

fn err(line: usize, text: &str, at: &str, message: String) -> MeshError {
    let column = (at.as_ptr() as usize).saturating_sub(text.as_ptr() as usize) + 1;
    MeshError::Text {
        line,
        column,
        message,
    }
}

/// The numbers after a keyword, each within `lo..=hi`: `n` of them (a colour may give one
/// number for all three channels).
fn numbers<'a>(
    (line, text): (usize, &'a str),
    keyword: &'a str,
    toks: &mut impl Iterator<Item = &'a str>,
    n: usize,
    (lo, hi): (f64, f64),
) -> Result<Vec<f64>, MeshError> {
    let mut v = Vec::with_capacity(n);
    let mut last = keyword;
    for t in toks.by_ref().take(n) {
        let x = t
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| err(line, text, t, format!("{t:?} is not a finite number")))?;
        if !(lo..=hi).contains(&x) {
            return Err(err(
                line,
                text,
                t,
                format!("{keyword} must be within {lo}..={hi} (got {x})"),
            ));
        }
        v.push(x);
        last = t;
    }
    if v.is_empty() {
        return Err(err(
            line,
            text,
            last,
            format!("{keyword} needs a number; the line ends"),
        ));
    }
    Ok(v)
}

/// A colour statement's numbers: three, or one for all three channels.
fn color((line, text): (usize, &str), keyword: &str, v: Vec<f64>) -> Result<[f64; 3], MeshError> {
    match v[..] {
        [r, g, b] => Ok([r, g, b]),
        [x] => Ok([x; 3]),
        _ => Err(err(
            line,
            text,
            keyword,
            format!("{keyword} needs 3 numbers (r g b) or 1 (got {})", v.len()),
        )),
    }
}

/// Read a .mtl file. Errors name the line and column; a statement before any `newmtl` is one.
///
/// One loop over the statements, an arm each, the material being read shared by all.
pub fn read(text: &str) -> Result<MtlData, MeshError> {
    let mut out = MtlData::default();
    let mut current: Option<(usize, String, Read)> = None;
    let mut warned: Vec<String> = Vec::new();
    for (n, raw) in text.lines().enumerate() {
        let number = n + 1;
        let content = raw.split('#').next().unwrap_or("");
        let mut toks = content.split_ascii_whitespace();
        let Some(keyword) = toks.next() else { continue };
        let at = (number, raw);
        if keyword == "newmtl" {
            let Some(name) = toks.next() else {
                return Err(err(
                    number,
                    raw,
                    keyword,
                    "newmtl needs a name; the line ends".into(),
                ));
            };
            if let Some((line, name, r)) = current.take() {
                out.materials.push((line, name, r.material()));
            }
            current = Some((number, name.to_owned(), Read::default()));
            continue;
        }
        let Some((_, _, r)) = current.as_mut() else {
            return Err(err(
                number,
                raw,
                keyword,
                format!("{keyword} comes before any newmtl: it belongs to no material"),
            ));
        };
        let unit = (0.0, 1.0);
        match keyword {
            "Kd" => {
                r.kd = Some(color(
                    at,
                    keyword,
                    numbers(at, keyword, &mut toks, 3, unit)?,
                )?)
            }
            "Ka" => {
                r.ka = Some(color(
                    at,
                    keyword,
                    numbers(at, keyword, &mut toks, 3, unit)?,
                )?)
            }
            "Ks" => {
                r.ks = Some(color(
                    at,
                    keyword,
                    numbers(at, keyword, &mut toks, 3, unit)?,
                )?)
            }
            "Ns" => r.ns = Some(numbers(at, keyword, &mut toks, 1, (0.0, 1e6))?[0]),
            "d" => r.d = Some(numbers(at, keyword, &mut toks, 1, unit)?[0]),
            "Tr" => r.d = Some(1.0 - numbers(at, keyword, &mut toks, 1, unit)?[0]),
            "Ni" => r.ni = Some(numbers(at, keyword, &mut toks, 1, (0.01, 100.0))?[0]),
            "illum" => {
                let v = numbers(at, keyword, &mut toks, 1, (0.0, 10.0))?[0];
                if v.fract() != 0.0 {
                    return Err(err(
                        number,
                        raw,
                        keyword,
                        format!("illum must be a whole number 0..10 (got {v})"),
                    ));
                }
                r.illum = Some(v as u32);
            }
            other => {
                if !warned.iter().any(|w| w == other) {
                    warned.push(other.to_owned());
                    let what = if other.starts_with("map_")
                        || matches!(other, "bump" | "disp" | "decal" | "refl" | "norm")
                    {
                        "a texture map: raytree has no image textures"
                    } else {
                        "not read by raytree"
                    };
                    out.warnings
                        .push((number, format!("{other} is ignored ({what})")));
                }
            }
        }
    }
    if let Some((line, name, r)) = current.take() {
        out.materials.push((line, name, r.material()));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    const SUZANNE: &str = "# Blender MTL File\nnewmtl Skin\nNs 250\nKa 1 1 1\nKd 0.8 0.2 0.1\n\
                           Ks 0.5 0.5 0.5\nKe 0 0 0\nNi 1.45\nd 1\nillum 2\nmap_Kd skin.png\n\
                           newmtl Glass\nKd 1 1 1\nd 0.25\nNi 1.5\nillum 7\nmap_Bump n.png\n";

    #[test]
    fn each_statement_becomes_its_material_field() {
        let m = read(SUZANNE).unwrap();
        assert_eq!(m.materials.len(), 2);
        let (line, name, skin) = &m.materials[0];
        assert_eq!((*line, name.as_str()), (2, "Skin"));
        assert_eq!(skin.color, [0.8, 0.2, 0.1]);
        assert_eq!(skin.diffuse, 1.0);
        assert_eq!(skin.ambient, 1.0);
        assert_eq!(skin.specular, 0.5);
        assert_eq!(skin.shininess, 250.0);
        assert_eq!(skin.transmission, 0.0);
        // Opaque: its Ni is not read.
        assert_eq!(skin.ior, MaterialDesc::default().ior);
        let glass = &m.materials[1].2;
        assert_eq!(glass.transmission, 0.75);
        assert_eq!(glass.diffuse, 0.25);
        assert_eq!(glass.ior, IorDesc::Single(1.5));
        assert!(glass.fresnel);
    }

    #[test]
    fn texture_maps_and_other_statements_are_warned_of_once_at_their_line() {
        let m = read(SUZANNE).unwrap();
        let w: Vec<(usize, &str)> = m.warnings.iter().map(|w| (w.0, w.1.as_str())).collect();
        assert_eq!(
            w,
            vec![
                (7, "Ke is ignored (not read by raytree)"),
                (
                    11,
                    "map_Kd is ignored (a texture map: raytree has no image textures)"
                ),
                (
                    17,
                    "map_Bump is ignored (a texture map: raytree has no image textures)"
                ),
            ]
        );
    }

    #[test]
    fn errors_name_line_and_column() {
        let e = read("newmtl a\nKd 0.5 2 0\n").unwrap_err().to_string();
        assert_eq!(e, "line 2, column 8: Kd must be within 0..=1 (got 2)");
        let e = read("Kd 1 1 1\n").unwrap_err().to_string();
        assert!(
            e.starts_with("line 1, column 1: Kd comes before any newmtl"),
            "{e}"
        );
        let e = read("newmtl a\nNs x\n").unwrap_err().to_string();
        assert_eq!(e, "line 2, column 4: \"x\" is not a finite number");
        let e = read("newmtl a\nKs 0.5 0.5\n").unwrap_err().to_string();
        assert_eq!(
            e,
            "line 2, column 1: Ks needs 3 numbers (r g b) or 1 (got 2)"
        );
        let e = read("newmtl\n").unwrap_err().to_string();
        assert!(e.contains("newmtl needs a name"), "{e}");
    }
}
