//! Wavefront OBJ: `v`, `vt`, `vn` and `f` (any number of vertices per face, `v`, `v/vt`,
//! `v//vn`, `v/vt/vn`, negative indices counting back from the last one), a line ending in
//! `\` continuing on the next. A face of more than three vertices is cut into triangles by
//! ear clipping in its plane, so a concave face is covered exactly (a non-planar one, cut in
//! its mean plane, and one whose outline crosses itself are each warned of). `usemtl` names the
//! material of the faces that follow, and a group (`g`) names it where no `usemtl` has;
//! `mtllib` names the material libraries (read by `assets`, see `mtl`). Normals are kept when
//! every face vertex gives one; a file that mixes faces with and without normals is shaded
//! flat. Texture coordinates are checked, then read past with a warning (raytree has no image
//! textures), as are smoothing groups, lines, points and other statements (silently).
use super::mesh::{FaceShape, MeshData, MeshError, too_many, triangulate, usable_normal};
use std::borrow::Cow;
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

/// The file's logical lines: a line ending in `\\` goes on with the next one. Each comes with
/// the number of its first physical line.
fn logical_lines(text: &str) -> impl Iterator<Item = (usize, Cow<'_, str>)> {
    let mut physical = text.lines().enumerate();
    std::iter::from_fn(move || {
        let (n, first) = physical.next()?;
        if !first.trim_end().ends_with('\\') {
            return Some((n + 1, Cow::Borrowed(first)));
        }
        let mut joined = String::new();
        let mut part = first;
        loop {
            let t = part.trim_end();
            match t.strip_suffix('\\') {
                Some(head) => {
                    joined.push_str(head);
                    joined.push(' ');
                    match physical.next() {
                        Some((_, next)) => part = next,
                        None => break,
                    }
                }
                None => {
                    joined.push_str(part);
                    break;
                }
            }
        }
        Some((n + 1, Cow::Owned(joined)))
    })
}

/// One loop over the OBJ lines, an arm a keyword.
pub fn read(text: &str, max_triangles: usize) -> Result<MeshData, MeshError> {
    let mut positions: Vec<[f64; 3]> = Vec::new();
    let mut file_normals: Vec<[f64; 3]> = Vec::new();
    let mut textures = 0usize;
    // Face corners as (position, normal or u32::MAX); resolved to vertices at the end.
    let mut corners: Vec<(u32, u32)> = Vec::new();
    let mut faces: Vec<[u32; 3]> = Vec::new();
    let mut groups: Vec<(u32, String)> = Vec::new();
    let (mut usemtl, mut group): (Option<String>, Option<String>) = (None, None);
    let mut used: Vec<(usize, String)> = Vec::new();
    let mut mtllibs: Vec<(usize, String)> = Vec::new();
    let mut warnings: Vec<(usize, String)> = Vec::new();
    let mut vt_warned = false;
    let mut vt_range_warned = false;
    let mut face: Vec<u32> = Vec::new();
    const NO_NORMAL: u32 = u32::MAX;
    for (number, raw) in logical_lines(text) {
        let line = Line { number, text: &raw };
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
            "vt" => {
                let mut uvw = Vec::with_capacity(3);
                for t in toks {
                    let x = t
                        .parse::<f64>()
                        .ok()
                        .filter(|x| x.is_finite())
                        .ok_or_else(|| line.err(t, format!("{t:?} is not a finite number")))?;
                    uvw.push(x);
                }
                if uvw.is_empty() {
                    return Err(line.err(keyword, "vt needs a number (u [v [w]]); the line ends"));
                }
                textures += 1;
                if !vt_warned {
                    vt_warned = true;
                    warnings.push((
                        number,
                        "texture coordinates (vt) are ignored: raytree has no image textures"
                            .into(),
                    ));
                }
                if !vt_range_warned && uvw.iter().any(|x| !(0.0..=1.0).contains(x)) {
                    vt_range_warned = true;
                    warnings.push((
                        number,
                        format!(
                            "texture coordinate {} lies outside 0..1 (a texture would repeat \
                             there); ignored, as every vt",
                            uvw.iter().map(f64::to_string).collect::<Vec<_>>().join(" ")
                        ),
                    ));
                }
            }
            "f" => {
                face.clear();
                let mut last = keyword;
                for t in toks {
                    let mut parts = t.split('/');
                    let v = parts.next().unwrap_or("");
                    let vt = parts.next().filter(|s| !s.is_empty());
                    let vn = parts.next().filter(|s| !s.is_empty());
                    let p = index(&line, v, "position", positions.len())?;
                    if let Some(s) = vt {
                        index(&line, s, "texture coordinate", textures)?;
                    }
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
                let name = usemtl.as_deref().or(group.as_deref());
                if groups.last().map(|g| g.1.as_str()) != name
                    && let Some(name) = name
                {
                    groups.push((faces.len() as u32, name.to_owned()));
                }
                let point = |c: u32| positions[corners[c as usize].0 as usize];
                match triangulate(&face, point, &mut faces) {
                    FaceShape::Planar => {}
                    FaceShape::NonPlanar(off) => warnings.push((
                        number,
                        format!(
                            "the face of {} vertices is not planar (a vertex lies {:.2}% of \
                             its size off its mean plane): triangulated in that plane",
                            face.len(),
                            100.0 * off
                        ),
                    )),
                    FaceShape::NotSimple => warnings.push((
                        number,
                        format!(
                            "the face of {} vertices is not simple (its outline crosses itself \
                             or encloses no area): fanned from its first vertex",
                            face.len()
                        ),
                    )),
                }
                if faces.len() > max_triangles {
                    return Err(too_many(max_triangles));
                }
            }
            "usemtl" => {
                usemtl = toks.next().map(str::to_owned);
                if let Some(name) = &usemtl
                    && !used.iter().any(|u| &u.1 == name)
                {
                    used.push((number, name.clone()));
                }
            }
            "g" => group = toks.next().map(str::to_owned),
            "mtllib" => {
                // File names may hold spaces only where the line has one name.
                let rest: Vec<&str> = toks.collect();
                if rest.is_empty() {
                    return Err(line.err(keyword, "mtllib needs a file name; the line ends"));
                }
                for name in rest {
                    mtllibs.push((number, name.to_owned()));
                }
            }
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
            mtllibs,
            usemtl: used,
            warnings,
            ..MeshData::default()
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
        mtllibs,
        usemtl: used,
        warnings,
        ..MeshData::default()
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
                    vt 0 0\nf 1//1 2//1 3//1\nf 1/1/2 3//2 2//2\n";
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
    fn an_l_shaped_face_is_cut_by_ear_clipping_not_fanned_across_its_notch() {
        // From (2, 1), beside the notch: the fan from there would start with (1, 2, 3), the
        // triangle (2, 1), (1, 1), (1, 2) that fills half the notch.
        let text = "v 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nv 0 0 0\nv 2 0 0\nf 1 2 3 4 5 6\n";
        let m = read(text, 10).unwrap();
        assert_eq!(m.triangles.len(), 4);
        assert!(
            m.triangles
                .iter()
                .all(|t| !(t.contains(&0) && t.contains(&1) && t.contains(&2))),
            "{:?}",
            m.triangles
        );
        assert!(m.warnings.is_empty(), "{:?}", m.warnings);
    }

    #[test]
    fn texture_and_normal_indices_out_of_range_are_refused_like_positions() {
        let e = read("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n", 10).unwrap_err();
        assert_eq!(
            e.to_string(),
            "line 5, column 9: texture coordinate index 2 out of range (there are 1 so far)"
        );
        let e = read("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n", 10).unwrap_err();
        assert!(e.to_string().contains("normal index 1 out of range"), "{e}");
        let e = read("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/0 2/1 3/1\n", 10).unwrap_err();
        assert!(e.to_string().contains("counts from 1"), "{e}");
    }

    #[test]
    fn a_backslash_at_the_end_of_a_line_continues_it() {
        let text = "v 0 0 0\nv 1 \\\n  0 0\nv 1 1 0\nv 0 1 0\nf 1 2 \\\n3 4\nf 1 2 9\n";
        let m = read(text, 10).unwrap_err();
        // The continued lines count as one; errors name the first line of the next ones.
        assert_eq!(
            m.to_string(),
            "line 8, column 7: position index 9 out of range (there are 4 so far)"
        );
        let m = read(
            "v 0 0 0\nv 1 \\\n  0 0\nv 1 1 0\nv 0 1 0\nf 1 2 \\\n3 4\n",
            10,
        )
        .unwrap();
        assert_eq!(m.positions[1], [1.0, 0.0, 0.0]);
        assert_eq!(m.triangles, vec![[0, 1, 2], [0, 2, 3]]);
    }

    #[test]
    fn ignored_texture_coordinates_and_warped_faces_are_warned_of_by_line() {
        let text = "mtllib a.mtl b.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0.5\nv 0 1 0\nvt 0 0\nvt 2 0.5\n\
                    usemtl skin\nf 1/1 2/2 3/1 4/1\n";
        let m = read(text, 10).unwrap();
        assert_eq!(m.mtllibs, vec![(1, "a.mtl".into()), (1, "b.mtl".into())]);
        assert_eq!(m.usemtl, vec![(8, "skin".into())]);
        let lines: Vec<usize> = m.warnings.iter().map(|w| w.0).collect();
        assert_eq!(lines, vec![6, 7, 9], "{:?}", m.warnings);
        assert!(
            m.warnings[0]
                .1
                .contains("texture coordinates (vt) are ignored")
        );
        assert!(m.warnings[1].1.contains("2 0.5 lies outside 0..1"));
        assert!(m.warnings[2].1.contains("not planar"));
    }

    #[test]
    fn the_triangle_limit_is_enforced_while_reading() {
        let e = read("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 3\n", 1).unwrap_err();
        assert!(e.is_limit());
    }
}
