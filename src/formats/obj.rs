//! Wavefront OBJ: `v`, `vn` and `f` (any number of vertices per face, `v`, `v/vt`, `v//vn`,
//! `v/vt/vn`, negative indices counting back from the last vertex), triangulated as a fan
//! from each face's first vertex (a face is taken to be convex, as OBJ exporters write them).
//! `usemtl` names the material of the faces that follow, and a group (`g`) names it where no
//! `usemtl` has. Normals are kept when every face vertex gives one; a file that mixes faces
//! with and without normals is shaded flat. Texture coordinates, `mtllib`, smoothing groups,
//! lines, points and other statements are read past.

use super::mesh::{MeshData, MeshError, fan, too_many, usable_normal};
use std::collections::HashMap;

struct Line<'a> {
    number: usize,
    text: &'a str,
}

impl Line<'_> {
    fn err(&self, at: &str, message: impl Into<String>) -> MeshError {
        // `at` is a sub-slice of the line: its offset is its column.
        let column = (at.as_ptr() as usize).saturating_sub(self.text.as_ptr() as usize) + 1;
        MeshError::Text {
            line: self.number,
            column,
            message: message.into(),
        }
    }
}

/// Index of a face vertex's position or normal: 1-based, or negative from the end.
fn index(line: &Line, tok: &str, what: &str, count: usize) -> Result<u32, MeshError> {
    let bad = || {
        line.err(
            tok,
            format!("{what} index {tok:?} is not an index (1..{count}, or negative)"),
        )
    };
    let k: i64 = tok.parse().map_err(|_| bad())?;
    let i = if k > 0 {
        k - 1
    } else if k < 0 {
        count as i64 + k
    } else {
        return Err(line.err(tok, format!("{what} index 0: OBJ counts from 1")));
    };
    if i < 0 || i >= count as i64 {
        return Err(line.err(
            tok,
            format!("{what} index {k} out of range (there are {count} so far)"),
        ));
    }
    Ok(i as u32)
}

fn numbers<'a>(
    line: &Line<'a>,
    mut toks: impl Iterator<Item = &'a str>,
    keyword: &'a str,
) -> Result<[f64; 3], MeshError> {
    let mut v = [0.0; 3];
    let mut last = keyword;
    for c in &mut v {
        let Some(t) = toks.next() else {
            return Err(line.err(
                last,
                format!("{keyword} needs 3 numbers (x y z); the line ends"),
            ));
        };
        *c = t
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| line.err(t, format!("{t:?} is not a finite number")))?;
        last = t;
    }
    Ok(v)
}

/// One loop over the OBJ lines, an arm a keyword.
pub fn read(text: &str, max_triangles: usize) -> Result<MeshData, MeshError> {
    let mut positions: Vec<[f64; 3]> = Vec::new();
    let mut file_normals: Vec<[f64; 3]> = Vec::new();
    // Face corners as (position, normal or u32::MAX); resolved to vertices at the end.
    let mut corners: Vec<(u32, u32)> = Vec::new();
    let mut faces: Vec<[u32; 3]> = Vec::new();
    let mut groups: Vec<(u32, String)> = Vec::new();
    let (mut usemtl, mut group): (Option<&str>, Option<&str>) = (None, None);
    let mut face: Vec<u32> = Vec::new();
    const NO_NORMAL: u32 = u32::MAX;
    for (n, raw) in text.lines().enumerate() {
        let line = Line {
            number: n + 1,
            text: raw,
        };
        let content = raw.split('#').next().unwrap_or("");
        let mut toks = content.split_ascii_whitespace();
        let Some(keyword) = toks.next() else { continue };
        match keyword {
            "v" => positions.push(numbers(&line, toks, keyword)?),
            "vn" => {
                let v = numbers(&line, toks, keyword)?;
                if !usable_normal(v) {
                    return Err(line.err(keyword, "a normal must not be zero"));
                }
                file_normals.push(v);
            }
            "f" => {
                face.clear();
                let mut last = keyword;
                for t in toks {
                    let mut parts = t.split('/');
                    let v = parts.next().unwrap_or("");
                    let _texture = parts.next();
                    let vn = parts.next().filter(|s| !s.is_empty());
                    let p = index(&line, v, "position", positions.len())?;
                    let nrm = match vn {
                        Some(s) => index(&line, s, "normal", file_normals.len())?,
                        None => NO_NORMAL,
                    };
                    face.push(corners.len() as u32);
                    corners.push((p, nrm));
                    last = t;
                }
                if face.len() < 3 {
                    return Err(line.err(
                        last,
                        format!("a face needs at least 3 vertices (got {})", face.len()),
                    ));
                }
                let name = usemtl.or(group);
                if groups.last().map(|g| g.1.as_str()) != name
                    && let Some(name) = name
                {
                    groups.push((faces.len() as u32, name.to_owned()));
                }
                fan(&face, &mut faces);
                if faces.len() > max_triangles {
                    return Err(too_many(max_triangles));
                }
            }
            "usemtl" => usemtl = toks.next(),
            "g" => group = toks.next(),
            _ => {}
        }
    }
    if faces.is_empty() {
        return Err(MeshError::Text {
            line: text.lines().count().max(1),
            column: 1,
            message: "the file has no faces (f)".into(),
        });
    }
    let with_normals = corners.iter().all(|c| c.1 != NO_NORMAL);
    if !with_normals {
        let triangles = faces
            .iter()
            .map(|t| t.map(|c| corners[c as usize].0))
            .collect();
        return Ok(MeshData {
            positions,
            normals: None,
            triangles,
            groups,
        });
    }
    // One vertex per distinct (position, normal) pair: normals are per vertex in a scene.
    let mut vertex_of: HashMap<(u32, u32), u32> = HashMap::new();
    let mut out_pos = Vec::new();
    let mut out_nrm = Vec::new();
    let mut corner_vertex = Vec::with_capacity(corners.len());
    for &(p, nrm) in &corners {
        let v = *vertex_of.entry((p, nrm)).or_insert_with(|| {
            out_pos.push(positions[p as usize]);
            out_nrm.push(file_normals[nrm as usize]);
            out_pos.len() as u32 - 1
        });
        corner_vertex.push(v);
    }
    let triangles = faces
        .iter()
        .map(|t| t.map(|c| corner_vertex[c as usize]))
        .collect();
    Ok(MeshData {
        positions: out_pos,
        normals: Some(out_nrm),
        triangles,
        groups,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quad_is_two_triangles_and_indices_may_be_negative() {
        let m = read("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 -2 -1\n", 10).unwrap();
        assert_eq!(m.positions.len(), 4);
        assert_eq!(m.triangles, vec![[0, 1, 2], [0, 2, 3]]);
        assert!(m.normals.is_none());
    }

    #[test]
    fn normals_make_one_vertex_per_position_and_normal_pair() {
        let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 0 0 -1\n\
                    f 1//1 2//1 3//1\nf 1/5/2 3//2 2//2\n";
        let m = read(text, 10).unwrap();
        assert_eq!(m.positions.len(), 6);
        assert_eq!(m.normals.as_ref().unwrap().len(), 6);
        assert_eq!(m.triangles.len(), 2);
    }

    #[test]
    fn usemtl_and_groups_name_runs_of_triangles() {
        let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\ng body\nf 1 2 3\nusemtl red\nf 1 2 3\nf 1 2 3\n\
                    usemtl blue\nf 3 2 1\n";
        let m = read(text, 10).unwrap();
        assert_eq!(
            m.groups,
            vec![(0, "body".into()), (1, "red".into()), (3, "blue".into())]
        );
    }

    #[test]
    fn errors_name_line_and_column() {
        let e = read("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n", 10).unwrap_err();
        assert_eq!(
            e,
            MeshError::Text {
                line: 4,
                column: 7,
                message: "position index 7 out of range (there are 3 so far)".into()
            }
        );
        let e = read("v 0 0 zero\n", 10).unwrap_err().to_string();
        assert_eq!(e, "line 1, column 7: \"zero\" is not a finite number");
        let e = read("v 0 0\n", 10).unwrap_err().to_string();
        assert!(e.starts_with("line 1, column 5: v needs 3 numbers"), "{e}");
        let e = read("v 0 0 0\nf 1 1\n", 10).unwrap_err().to_string();
        assert!(e.contains("at least 3 vertices"), "{e}");
        assert!(
            read("v 0 0 0\n", 10)
                .unwrap_err()
                .to_string()
                .contains("no faces")
        );
        assert!(
            read("v 0 0 0\nf 1 0 1\n", 10)
                .unwrap_err()
                .to_string()
                .contains("counts from 1")
        );
    }

    #[test]
    fn the_triangle_limit_is_enforced_while_reading() {
        let e = read("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 3\n", 1).unwrap_err();
        assert!(e.is_limit());
    }
}
