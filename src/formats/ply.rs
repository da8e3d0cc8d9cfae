//! PLY (Stanford polygon files), ASCII and binary (little- or big-endian): the `vertex`
//! element's `x y z` (and `nx ny nz` when all three are there, `red green blue` — or
//! `diffuse_red` ... — as `uchar`, `ushort`, `float` or `double` for the vertex colours) and
//! the `face` element's list `vertex_indices` (or `vertex_index`), each face cut into
//! triangles by ear clipping in its plane (a convex one: its fan). Other elements and properties are read past.
//!
//! Vertex colours are display values (sRGB-encoded, as scanners and modellers write them:
//! 0..255 for `uchar`, 0..65535 for `ushort`, 0..1 for a float), decoded to linear RGB: a
//! vertex of red 128 lit at full strength shows 128. Errors give line and column in the header and an ASCII body,
//! the byte offset in a binary body.

use super::mesh::{MeshData, MeshError, too_many, triangulate, usable_normal};

#[derive(Clone, Copy, Debug, PartialEq)]
enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    fn named(s: &str) -> Option<Scalar> {
        Some(match s {
            "char" | "int8" => Scalar::I8,
            "uchar" | "uint8" => Scalar::U8,
            "short" | "int16" => Scalar::I16,
            "ushort" | "uint16" => Scalar::U16,
            "int" | "int32" => Scalar::I32,
            "uint" | "uint32" => Scalar::U32,
            "float" | "float32" => Scalar::F32,
            "double" | "float64" => Scalar::F64,
            _ => return None,
        })
    }
    fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }
    fn integral(self) -> bool {
        !matches!(self, Scalar::F32 | Scalar::F64)
    }
}

#[derive(Clone, Debug)]
enum Property {
    Scalar(Scalar, String),
    List(Scalar, Scalar, String),
}

#[derive(Clone, Debug)]
struct Element {
    name: String,
    count: usize,
    props: Vec<Property>,
    /// The header line of the element and of each of its properties (for warnings).
    line: usize,
    prop_lines: Vec<usize>,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Format {
    Ascii,
    Little,
    Big,
}

fn text_err(line: usize, column: usize, message: impl Into<String>) -> MeshError {
    MeshError::Text {
        line,
        column,
        message: message.into(),
    }
}

struct Header {
    format: Format,
    elements: Vec<Element>,
    /// Byte offset of the body, and the number of header lines (for ASCII bodies).
    body: usize,
    lines: usize,
}

/// One loop over the header's lines, an arm a keyword of the PLY format.
fn header(bytes: &[u8]) -> Result<Header, MeshError> {
    let mut format = None;
    let mut elements: Vec<Element> = Vec::new();
    let mut at = 0;
    let mut number = 0;
    loop {
        let Some(len) = bytes[at..].iter().position(|&b| b == b'\n') else {
            return Err(text_err(
                number + 1,
                1,
                "the header does not end (no end_header line)",
            ));
        };
        number += 1;
        let raw = &bytes[at..at + len];
        at += len + 1;
        let line = std::str::from_utf8(raw)
            .map_err(|_| text_err(number, 1, "the header is not text"))?
            .trim_end_matches('\r');
        let col = |tok: &str| (tok.as_ptr() as usize - line.as_ptr() as usize) + 1;
        let toks: Vec<&str> = line.split_ascii_whitespace().collect();
        if number == 1 {
            if line.trim() != "ply" {
                return Err(text_err(
                    1,
                    1,
                    "not a PLY file (the first line must be \"ply\")",
                ));
            }
            continue;
        }
        match toks.first().copied() {
            None | Some("comment") | Some("obj_info") => {}
            Some("format") => {
                format = Some(match (toks.get(1).copied(), toks.get(2).copied()) {
                    (Some("ascii"), Some("1.0")) => Format::Ascii,
                    (Some("binary_little_endian"), Some("1.0")) => Format::Little,
                    (Some("binary_big_endian"), Some("1.0")) => Format::Big,
                    _ => {
                        return Err(text_err(
                            number,
                            toks.get(1).map_or(1, |t| col(t)),
                            "format must be ascii, binary_little_endian or binary_big_endian, version 1.0",
                        ));
                    }
                })
            }
            Some("element") => {
                let (Some(name), Some(count)) = (toks.get(1), toks.get(2)) else {
                    return Err(text_err(number, 1, "element needs a name and a count"));
                };
                let count = count.parse::<usize>().map_err(|_| {
                    text_err(number, col(count), format!("{count:?} is not a count"))
                })?;
                elements.push(Element {
                    name: name.to_string(),
                    count,
                    props: Vec::new(),
                    line: number,
                    prop_lines: Vec::new(),
                });
            }
            Some("property") => {
                let Some(e) = elements.last_mut() else {
                    return Err(text_err(number, 1, "property before any element"));
                };
                let scalar = |t: &str| {
                    Scalar::named(t).ok_or_else(|| {
                        text_err(number, col(t), format!("unknown property type {t:?}"))
                    })
                };
                let prop = match toks.get(1).copied() {
                    Some("list") => match (toks.get(2), toks.get(3), toks.get(4)) {
                        (Some(c), Some(i), Some(name)) => {
                            let c = scalar(c)?;
                            if !c.integral() {
                                return Err(text_err(
                                    number,
                                    col(toks[2]),
                                    "a list's count must be an integer type",
                                ));
                            }
                            Property::List(c, scalar(i)?, name.to_string())
                        }
                        _ => {
                            return Err(text_err(
                                number,
                                1,
                                "property list needs a count type, an item type and a name",
                            ));
                        }
                    },
                    Some(t) => match toks.get(2) {
                        Some(name) => Property::Scalar(scalar(t)?, name.to_string()),
                        None => {
                            return Err(text_err(number, 1, "property needs a type and a name"));
                        }
                    },
                    None => return Err(text_err(number, 1, "property needs a type and a name")),
                };
                e.props.push(prop);
                e.prop_lines.push(number);
            }
            Some("end_header") => break,
            Some(other) => {
                return Err(text_err(
                    number,
                    col(other),
                    format!("unknown header keyword {other:?}"),
                ));
            }
        }
    }
    let format = format.ok_or_else(|| text_err(2, 1, "the header has no format line"))?;
    Ok(Header {
        format,
        elements,
        body: at,
        lines: number,
    })
}

/// Reads values of an element's properties from the body, ASCII or binary.
trait Body {
    fn scalar(&mut self, s: Scalar) -> Result<f64, MeshError>;
    fn err(&self, message: String) -> MeshError;
}

struct Binary<'a> {
    bytes: &'a [u8],
    at: usize,
    big: bool,
}

impl Body for Binary<'_> {
    #[inline]
    fn scalar(&mut self, s: Scalar) -> Result<f64, MeshError> {
        let n = s.size();
        let Some(raw) = self.bytes.get(self.at..self.at + n) else {
            return Err(self.err("the file ends inside its data".into()));
        };
        self.at += n;
        let mut b = [0u8; 8];
        b[..n].copy_from_slice(raw);
        if self.big {
            b[..n].reverse();
        }
        Ok(match s {
            Scalar::I8 => b[0] as i8 as f64,
            Scalar::U8 => b[0] as f64,
            Scalar::I16 => i16::from_le_bytes([b[0], b[1]]) as f64,
            Scalar::U16 => u16::from_le_bytes([b[0], b[1]]) as f64,
            Scalar::I32 => i32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Scalar::U32 => u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Scalar::F32 => f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Scalar::F64 => f64::from_le_bytes(b),
        })
    }
    fn err(&self, message: String) -> MeshError {
        MeshError::Binary {
            offset: self.at,
            message,
        }
    }
}

struct Ascii<'a> {
    text: &'a str,
    /// Byte offset in `text`, line number (1-based) and where the line starts.
    at: usize,
    line: usize,
    line_start: usize,
    /// Where the last token read starts.
    tok: usize,
}

impl Ascii<'_> {
    fn token(&mut self) -> Result<&str, MeshError> {
        let b = self.text.as_bytes();
        while self.at < b.len() && b[self.at].is_ascii_whitespace() {
            if b[self.at] == b'\n' {
                self.line += 1;
                self.line_start = self.at + 1;
            }
            self.at += 1;
        }
        if self.at >= b.len() {
            self.tok = self.at;
            return Err(self.err("the file ends inside its data".into()));
        }
        let start = self.at;
        while self.at < b.len() && !b[self.at].is_ascii_whitespace() {
            self.at += 1;
        }
        self.tok = start;
        Ok(&self.text[start..self.at])
    }
}

impl Body for Ascii<'_> {
    fn scalar(&mut self, s: Scalar) -> Result<f64, MeshError> {
        let t = self.token()?;
        let v = if s.integral() {
            t.parse::<i64>().ok().map(|v| v as f64)
        } else {
            t.parse::<f64>().ok()
        };
        match v {
            Some(v) => Ok(v),
            None => {
                let t = t.to_owned();
                Err(self.err(format!("{t:?} is not a {s:?} value")))
            }
        }
    }
    fn err(&self, message: String) -> MeshError {
        text_err(
            self.line,
            self.tok.saturating_sub(self.line_start) + 1,
            message,
        )
    }
}

/// Where the mesh's properties are in the vertex element.
struct VertexLayout {
    xyz: [usize; 3],
    normal: Option<[usize; 3]>,
    /// The colour's properties and what each channel's full value is.
    color: Option<([usize; 3], [f64; 3])>,
}

fn find(props: &[Property], name: &str) -> Option<usize> {
    props
        .iter()
        .position(|p| matches!(p, Property::Scalar(_, n) if n == name))
}

/// The vertex layout found in the header, then the elements read: one pass, its checks in
/// the order of the header, each naming its line.
pub fn read(bytes: &[u8], max_triangles: usize) -> Result<MeshData, MeshError> {
    let h = header(bytes)?;
    let Some(vertex) = h.elements.iter().find(|e| e.name == "vertex") else {
        return Err(text_err(h.lines, 1, "the header has no vertex element"));
    };
    let layout = {
        let f = |n| find(&vertex.props, n);
        let (Some(x), Some(y), Some(z)) = (f("x"), f("y"), f("z")) else {
            return Err(text_err(
                h.lines,
                1,
                "the vertex element needs x, y and z properties",
            ));
        };
        let normal = match (f("nx"), f("ny"), f("nz")) {
            (Some(a), Some(b), Some(c)) => Some([a, b, c]),
            _ => None,
        };
        let color = match (f("red"), f("green"), f("blue")) {
            (Some(a), Some(b), Some(c)) => Some([a, b, c]),
            _ => match (f("diffuse_red"), f("diffuse_green"), f("diffuse_blue")) {
                (Some(a), Some(b), Some(c)) => Some([a, b, c]),
                _ => None,
            },
        };
        let color = match color {
            None => None,
            Some(at) => {
                let mut full = [1.0; 3];
                for (k, &i) in at.iter().enumerate() {
                    let Property::Scalar(s, name) = &vertex.props[i] else {
                        continue;
                    };
                    full[k] = match s {
                        Scalar::U8 => 255.0,
                        Scalar::U16 => 65535.0,
                        Scalar::F32 | Scalar::F64 => 1.0,
                        other => {
                            return Err(text_err(
                                h.lines,
                                1,
                                format!(
                                    "the vertex colour property {name} is {other:?}: it must be \
                                     uchar, ushort, float or double"
                                ),
                            ));
                        }
                    };
                }
                Some((at, full))
            }
        };
        VertexLayout {
            xyz: [x, y, z],
            normal,
            color,
        }
    };
    let ignored = ignored(&h.elements, &layout);
    let mut data = match h.format {
        Format::Ascii => {
            let text = std::str::from_utf8(&bytes[h.body..]).map_err(|e| {
                text_err(h.lines + 1, 1, format!("the ASCII body is not text ({e})"))
            })?;
            let mut body = Ascii {
                text,
                at: 0,
                line: h.lines + 1,
                line_start: 0,
                tok: 0,
            };
            elements(&h.elements, &layout, &mut body, max_triangles)?
        }
        Format::Little | Format::Big => {
            let mut body = Binary {
                bytes,
                at: h.body,
                big: h.format == Format::Big,
            };
            elements(&h.elements, &layout, &mut body, max_triangles)?
        }
    };
    data.warnings.extend(ignored);
    Ok(data)
}

/// What the header declares that the mesh does not use, at its header line: vertex
/// properties other than the position, normal and colour (texture coordinates, confidence,
/// ...), face properties other than the index list, and other elements (edges, materials).
fn ignored(elements: &[Element], layout: &VertexLayout) -> Vec<(usize, String)> {
    let mut used: Vec<usize> = layout.xyz.to_vec();
    used.extend(layout.normal.iter().flatten());
    used.extend(layout.color.iter().flat_map(|(at, _)| at.iter().copied()));
    let mut out = Vec::new();
    for e in elements {
        match e.name.as_str() {
            "vertex" => {
                for (i, p) in e.props.iter().enumerate() {
                    if !used.contains(&i) {
                        out.push((
                            e.prop_lines[i],
                            format!("the vertex property {} is not used: ignored", prop_name(p)),
                        ));
                    }
                }
            }
            "face" => {
                for (i, p) in e.props.iter().enumerate() {
                    let index_list = matches!(p, Property::List(_, _, n) if n == "vertex_indices" || n == "vertex_index");
                    if !index_list {
                        out.push((
                            e.prop_lines[i],
                            format!("the face property {} is not used: ignored", prop_name(p)),
                        ));
                    }
                }
            }
            other => out.push((
                e.line,
                format!(
                    "the element {other} ({} of them) is not used: read past",
                    e.count
                ),
            )),
        }
    }
    out
}

fn prop_name(p: &Property) -> &str {
    match p {
        Property::Scalar(_, n) | Property::List(_, _, n) => n,
    }
}

/// One loop over the elements, ASCII and both binary orders read alike.
fn elements(
    elements: &[Element],
    layout: &VertexLayout,
    body: &mut impl Body,
    max_triangles: usize,
) -> Result<MeshData, MeshError> {
    let mut positions: Vec<[f64; 3]> = Vec::new();
    let mut normals: Vec<[f64; 3]> = Vec::new();
    let mut colors: Vec<[f64; 3]> = Vec::new();
    let mut triangles: Vec<[u32; 3]> = Vec::new();
    let mut faces_seen = false;
    let mut row = Vec::new();
    let mut face: Vec<u32> = Vec::new();
    for e in elements {
        let is_vertex = e.name == "vertex";
        let is_face = e.name == "face" && !faces_seen;
        let list_at = e.props.iter().position(
            |p| matches!(p, Property::List(_, _, n) if n == "vertex_indices" || n == "vertex_index"),
        );
        if is_face && list_at.is_none() {
            return Err(body.err("the face element has no vertex_indices list".into()));
        }
        faces_seen |= is_face;
        if is_vertex {
            // The count is the file's word: capacity is not reserved from it (a lying header
            // would claim memory it never fills).
            positions.reserve(e.count.min(1 << 20));
        }
        for _ in 0..e.count {
            row.clear();
            face.clear();
            for (k, p) in e.props.iter().enumerate() {
                match p {
                    Property::Scalar(s, _) => row.push(body.scalar(*s)?),
                    Property::List(c, item, _) => {
                        row.push(0.0);
                        let n = body.scalar(*c)?;
                        if !(n >= 0.0) {
                            return Err(body.err(format!("a list's count is negative ({n})")));
                        }
                        for _ in 0..n as usize {
                            let v = body.scalar(*item)?;
                            if is_face && Some(k) == list_at {
                                if !(v >= 0.0 && v < positions.len() as f64) || v.fract() != 0.0 {
                                    return Err(body.err(format!(
                                        "vertex index {v} out of range (there are {} vertices)",
                                        positions.len()
                                    )));
                                }
                                face.push(v as u32);
                            }
                        }
                    }
                }
            }
            if is_vertex {
                let p = layout.xyz.map(|i| row[i]);
                if p.iter().any(|c| !c.is_finite()) {
                    return Err(body.err(format!("vertex {} is not finite", positions.len())));
                }
                positions.push(p);
                if let Some(ni) = layout.normal {
                    normals.push(ni.map(|i| row[i]));
                }
                if let Some((at, full)) = layout.color {
                    let mut c = [0.0; 3];
                    for k in 0..3 {
                        let v = row[at[k]] / full[k];
                        if !(0.0..=1.0).contains(&v) {
                            return Err(body.err(format!(
                                "vertex {}'s colour {} is outside 0..{}",
                                positions.len() - 1,
                                row[at[k]],
                                full[k]
                            )));
                        }
                        c[k] = crate::film::srgb_decode(v);
                    }
                    colors.push(c);
                }
            } else if is_face {
                if face.len() < 3 {
                    return Err(body.err(format!(
                        "face {} has {} vertices (at least 3 are needed)",
                        triangles.len(),
                        face.len()
                    )));
                }
                triangulate(&face, |i| positions[i as usize], &mut triangles);
                if triangles.len() > max_triangles {
                    return Err(too_many(max_triangles));
                }
            }
        }
    }
    if triangles.is_empty() {
        return Err(body.err("the file has no faces".into()));
    }
    // Unusable normals (zero, as some exporters write for unused vertices) drop them all:
    // a vertex without a direction cannot be smooth-shaded.
    let normals =
        (!normals.is_empty() && normals.iter().all(|&n| usable_normal(n))).then_some(normals);
    let colors = (!colors.is_empty()).then_some(colors);
    Ok(MeshData {
        positions,
        normals,
        triangles,
        colors,
        ..MeshData::default()
    })
}

/// A binary little-endian PLY of a mesh (for tests and benchmarks): float positions,
/// optional float normals, uchar-counted int indices.
pub fn write_binary(
    positions: &[[f64; 3]],
    normals: Option<&[[f64; 3]]>,
    triangles: &[[u32; 3]],
) -> Vec<u8> {
    let mut out = format!(
        "ply\nformat binary_little_endian 1.0\ncomment written by raytree\nelement vertex {}\n\
         property float x\nproperty float y\nproperty float z\n{}element face {}\n\
         property list uchar int vertex_indices\nend_header\n",
        positions.len(),
        if normals.is_some() {
            "property float nx\nproperty float ny\nproperty float nz\n"
        } else {
            ""
        },
        triangles.len()
    )
    .into_bytes();
    for (i, p) in positions.iter().enumerate() {
        for c in p {
            out.extend_from_slice(&(*c as f32).to_le_bytes());
        }
        if let Some(n) = normals {
            for c in n[i] {
                out.extend_from_slice(&(c as f32).to_le_bytes());
            }
        }
    }
    for t in triangles {
        out.push(3);
        for k in t {
            out.extend_from_slice(&(*k as i32).to_le_bytes());
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const ASCII: &str = "ply\nformat ascii 1.0\ncomment a square\nelement vertex 4\n\
        property float x\nproperty float y\nproperty float z\nelement face 1\n\
        property list uchar int vertex_indices\nend_header\n\
        0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";

    #[test]
    fn ascii_quads_are_fans() {
        let m = read(ASCII.as_bytes(), 10).unwrap();
        assert_eq!(m.positions.len(), 4);
        assert_eq!(m.triangles, vec![[0, 1, 2], [0, 2, 3]]);
    }

    #[test]
    fn binary_reads_back_what_was_written_in_either_byte_order() {
        let pos = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.5]];
        let nrm = [[0.0, 0.0, 1.0]; 3];
        let bytes = write_binary(&pos, Some(&nrm), &[[0, 1, 2]]);
        let m = read(&bytes, 10).unwrap();
        assert_eq!(m.positions, pos.to_vec());
        assert_eq!(m.normals, Some(nrm.to_vec()));
        assert_eq!(m.triangles, vec![[0, 1, 2]]);
        // The same file big-endian: every value's bytes reversed.
        let head_end = bytes
            .windows(11)
            .position(|w| w == b"end_header\n")
            .unwrap()
            + 11;
        let mut big = String::from_utf8(bytes[..head_end].to_vec())
            .unwrap()
            .replace("binary_little_endian", "binary_big_endian")
            .into_bytes();
        let mut at = head_end;
        for _ in 0..3 * 6 {
            big.extend(bytes[at..at + 4].iter().rev());
            at += 4;
        }
        big.push(3);
        at += 1;
        for _ in 0..3 {
            big.extend(bytes[at..at + 4].iter().rev());
            at += 4;
        }
        assert_eq!(read(&big, 10).unwrap(), m);
    }

    #[test]
    fn other_elements_and_properties_are_read_past() {
        let text = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty uchar red\n\
            property float y\nproperty float z\nelement edge 1\nproperty int a\nproperty int b\n\
            element face 1\nproperty uchar flags\nproperty list uchar uint vertex_index\nend_header\n\
            0 9 0 0\n1 9 0 0\n0 9 1 0\n0 1\n7 3 0 1 2\n";
        let m = read(text.as_bytes(), 10).unwrap();
        assert_eq!(m.positions[2], [0.0, 1.0, 0.0]);
        assert_eq!(m.triangles, vec![[0, 1, 2]]);
        // Each thing read past is said, at its header line: a lone `red` is no colour.
        let said: Vec<(usize, &str)> = m.warnings.iter().map(|(l, w)| (*l, w.as_str())).collect();
        assert_eq!(
            said,
            [
                (5, "the vertex property red is not used: ignored"),
                (8, "the element edge (1 of them) is not used: read past"),
                (12, "the face property flags is not used: ignored"),
            ]
        );
    }

    #[test]
    fn vertex_colours_are_read_as_uchar_or_float_and_decoded_to_linear() {
        let text = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
                    property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n\
                    element face 1\nproperty list uchar int vertex_indices\nend_header\n\
                    0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 128 128 128\n3 0 1 2\n";
        let m = read(text.as_bytes(), 10).unwrap();
        let c = m.colors.unwrap();
        assert_eq!(c[0], [1.0, 0.0, 0.0]);
        assert_eq!(c[1], [0.0, 1.0, 0.0]);
        assert!((c[2][0] - crate::film::srgb_decode(128.0 / 255.0)).abs() < 1e-15);
        let floats = text
            .replace("uchar red", "float red")
            .replace("uchar green", "float green")
            .replace("uchar blue", "float blue")
            .replace("255", "1")
            .replace("128 128 128", "0.5 0.5 0.5");
        let m = read(floats.as_bytes(), 10).unwrap();
        assert_eq!(m.colors.unwrap()[0], [1.0, 0.0, 0.0]);
        let e = read(floats.replace("0.5 0.5 0.5", "0.5 2 0.5").as_bytes(), 10).unwrap_err();
        assert!(
            e.to_string()
                .contains("vertex 2's colour 2 is outside 0..1"),
            "{e}"
        );
        let e = read(text.replace("uchar green", "int green").as_bytes(), 10).unwrap_err();
        assert!(
            e.to_string()
                .contains("must be uchar, ushort, float or double"),
            "{e}"
        );
    }

    #[test]
    fn errors_say_where() {
        let e = read(ASCII.replace("1 1 0\n", "1 one 0\n").as_bytes(), 10).unwrap_err();
        assert_eq!(
            e.to_string(),
            "line 13, column 3: \"one\" is not a F32 value"
        );
        let e = read(ASCII.replace("4 0 1 2 3", "3 0 1 9").as_bytes(), 10).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("line 15, column 7: vertex index 9 out of range"),
            "{e}"
        );
        let e = read(b"ply\nformat ascii 2.0\nend_header\n", 10).unwrap_err();
        assert!(e.to_string().starts_with("line 2, column 8"), "{e}");
        let e = read(b"obj\n", 10).unwrap_err();
        assert!(e.to_string().contains("not a PLY file"), "{e}");
        let bytes = write_binary(
            &[[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            None,
            &[[0, 1, 2]],
        );
        let e = read(&bytes[..bytes.len() - 2], 10).unwrap_err();
        assert!(matches!(e, MeshError::Binary { .. }), "{e}");
        assert!(e.to_string().contains("ends inside its data"), "{e}");
        assert!(read(ASCII.as_bytes(), 1).unwrap_err().is_limit());
    }
}
