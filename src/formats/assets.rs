//! Mesh sources of a scene (`"obj"` text, `"file"` paths) read into its arrays, so that the
//! rest of the pipeline only ever sees meshes given as arrays. Where files may come from is
//! the caller's choice: next to a scene file (the CLI), only under one folder (a server's
//! `--assets`), from parts uploaded with the request, or nowhere.

use super::mesh::{MeshData, MeshError};
use crate::scene::desc::{MaterialDesc, MeshDesc, MeshGroupDesc, ObjectDesc, SceneDesc};
use crate::scene::{SceneError, Warning};
use std::collections::HashMap;
use std::path::{Component, Path, PathBuf};

/// Where `"file"` references are read from.
#[derive(Clone, Debug, Default)]
pub struct Assets {
    dir: Option<Dir>,
    /// Files sent with the request, by name: read before the folder.
    uploads: HashMap<String, Vec<u8>>,
    /// Files every scene may name (a server's example models), read when the folder has no
    /// file of that name.
    builtin: &'static [(&'static str, &'static [u8])],
}

#[derive(Clone, Debug)]
struct Dir {
    root: PathBuf,
    /// Only files inside `root` (after resolving symlinks), named by relative paths without `..`.
    confined: bool,
}

impl Assets {
    /// No files at all (a server started without `--assets`).
    pub fn none() -> Assets {
        Assets::default()
    }

    /// Files next to a scene file: relative paths from its folder, any path the user names.
    pub fn beside(scene_file: &Path) -> Assets {
        let root = scene_file
            .parent()
            .map_or_else(|| PathBuf::from("."), Path::to_path_buf);
        Assets {
            dir: Some(Dir {
                root,
                confined: false,
            }),
            uploads: HashMap::new(),
            builtin: &[],
        }
    }

    /// Only files under `root`, which must exist (resolved once, here).
    pub fn confined(root: &Path) -> std::io::Result<Assets> {
        Ok(Assets {
            dir: Some(Dir {
                root: root.canonicalize()?,
                confined: true,
            }),
            uploads: HashMap::new(),
            builtin: &[],
        })
    }

    /// The same, with `files` available to every scene by those names.
    pub fn with_builtin(mut self, files: &'static [(&'static str, &'static [u8])]) -> Assets {
        self.builtin = files;
        self
    }

    /// The same, with files uploaded beside the scene.
    pub fn with_uploads(mut self, uploads: HashMap<String, Vec<u8>>) -> Assets {
        self.uploads = uploads;
        self
    }

    fn read(&self, path: &str, name: &str) -> Result<std::borrow::Cow<'_, [u8]>, SceneError> {
        if let Some(b) = self.uploads.get(name) {
            return Ok(std::borrow::Cow::Borrowed(b));
        }
        let builtin = self.builtin.iter().find(|(n, _)| *n == name).map(|f| f.1);
        let in_dir = |d: &Dir| d.root.join(name).exists();
        if let Some(b) = builtin
            && self.dir.as_ref().is_none_or(|d| !in_dir(d))
        {
            return Ok(std::borrow::Cow::Borrowed(b));
        }
        let Some(dir) = &self.dir else {
            return Err(SceneError::invalid(
                path,
                format!(
                    "{name:?}: this server reads no mesh files (it was started without --assets); \
                     send the file as a multipart part of that name, or the mesh inline"
                ),
            ));
        };
        let rel = Path::new(name);
        if dir.confined {
            if rel.is_absolute() || rel.has_root() {
                return Err(SceneError::invalid(
                    path,
                    format!("{name:?}: must be a path relative to the assets folder"),
                ));
            }
            if rel
                .components()
                .any(|c| !matches!(c, Component::Normal(_) | Component::CurDir))
            {
                return Err(SceneError::invalid(
                    path,
                    format!("{name:?}: must not leave the assets folder (no \"..\")"),
                ));
            }
        }
        let full = dir.root.join(rel);
        let not_found = |e: std::io::Error| {
            SceneError::invalid(path, format!("{name:?}: cannot be read ({e})"))
        };
        if dir.confined {
            // Symlinks are followed, then the target must still be inside.
            let real = full.canonicalize().map_err(not_found)?;
            if !real.starts_with(&dir.root) {
                return Err(SceneError::invalid(
                    path,
                    format!("{name:?}: leads outside the assets folder (through a symlink)"),
                ));
            }
            return std::fs::read(&real).map(Into::into).map_err(not_found);
        }
        std::fs::read(&full).map(Into::into).map_err(not_found)
    }
}

/// Read every mesh source of `desc` into its arrays. Returns whether anything was read (the
/// description then differs from the text it came from). What the readers read past is
/// dropped: [`read_sources`] keeps it.
pub fn resolve(
    desc: &mut SceneDesc,
    assets: &Assets,
    max_triangles: usize,
) -> Result<bool, SceneError> {
    read_sources(desc, assets, max_triangles).map(|(changed, _)| changed)
}

/// [`resolve`], with the warnings of the mesh files and their material libraries: each at
/// the mesh's JSON path, with the line of the file it concerns, its message starting with
/// that file's name.
///
/// One loop over the scene's meshes: each source (inline OBJ, a file by its extension, its
/// .mtl) read in its arm, the warnings and the added materials shared by all.
pub fn read_sources(
    desc: &mut SceneDesc,
    assets: &Assets,
    max_triangles: usize,
) -> Result<(bool, Vec<Warning>), SceneError> {
    let scene_materials: Vec<String> = desc.materials.keys().cloned().collect();
    let mut warnings = Vec::new();
    // Materials added from .mtl files: (library, name in it) -> the scene's name for it.
    let mut added: Vec<((String, String), String)> = Vec::new();
    let mut changed = false;
    for (i, o) in desc.objects.iter_mut().enumerate() {
        let ObjectDesc::Mesh(m) = o else { continue };
        let (field, data, file) = match (&m.obj, &m.file) {
            (None, None) => continue,
            (Some(_), Some(_)) => {
                return Err(SceneError::invalid(
                    format!("objects[{i}]"),
                    "a mesh has one source: \"obj\" or \"file\", not both",
                ));
            }
            (Some(text), None) => {
                let path = format!("objects[{i}].obj");
                let data = super::obj::read(text, max_triangles).map_err(|e| told(&path, e))?;
                (path, data, None)
            }
            (None, Some(name)) => {
                let path = format!("objects[{i}].file");
                let bytes = assets.read(&path, name)?;
                let ext = Path::new(name)
                    .extension()
                    .and_then(|e| e.to_str())
                    .map(str::to_ascii_lowercase);
                let data = match ext.as_deref() {
                    Some("obj") => {
                        let text = std::str::from_utf8(&bytes).map_err(|_| {
                            SceneError::invalid(
                                &path,
                                format!("{name:?}: an OBJ file must be text"),
                            )
                        })?;
                        super::obj::read(text, max_triangles)
                    }
                    Some("ply") => super::ply::read(&bytes, max_triangles),
                    _ => {
                        return Err(SceneError::invalid(
                            &path,
                            format!("{name:?}: must name an .obj or a .ply file"),
                        ));
                    }
                }
                .map_err(|e| told(&path, e))?;
                (path, data, Some(name.clone()))
            }
        };
        if !m.positions.is_empty()
            || !m.triangles.is_empty()
            || m.normals.is_some()
            || m.colors.is_some()
        {
            return Err(SceneError::invalid(
                field,
                "a mesh read from a source has no positions, triangles, normals or colors of its \
                 own",
            ));
        }
        let said = |what: &str| match &file {
            Some(f) => format!("{f}: {what}"),
            None => what.to_owned(),
        };
        for (line, w) in &data.warnings {
            warnings.push(Warning::new(&field, Some(*line), said(w)));
        }
        // The .mtl's materials, by the names `usemtl` gives.
        let mut library: Vec<(String, String)> = Vec::new();
        for (line, lib) in &data.mtllibs {
            let name = beside(file.as_deref(), lib);
            let bytes = match assets.read(&field, &name) {
                Ok(b) => b,
                Err(e) => {
                    warnings.push(Warning::new(
                        &field,
                        Some(*line),
                        said(&format!(
                            "mtllib {lib}: {}: its materials are not used",
                            e.message
                        )),
                    ));
                    continue;
                }
            };
            let text = std::str::from_utf8(&bytes).map_err(|_| {
                SceneError::invalid(&field, format!("{name:?}: an .mtl file must be text"))
            })?;
            let mtl = super::mtl::read(text)
                .map_err(|e| SceneError::invalid(&field, format!("{name}: {e}")))?;
            for (line, w) in mtl.warnings {
                warnings.push(Warning::new(&field, Some(line), format!("{name}: {w}")));
            }
            for (_, material, md) in mtl.materials {
                let key = (name.clone(), material.clone());
                let scene_name = match added.iter().find(|a| a.0 == key) {
                    Some(a) => a.1.clone(),
                    None => {
                        let scene_name = free_name(&desc.materials, &material, &name, &md);
                        desc.materials.insert(scene_name.clone(), md);
                        added.push((key, scene_name.clone()));
                        scene_name
                    }
                };
                library.retain(|l| l.0 != material);
                library.push((material, scene_name));
            }
        }
        for (line, name) in &data.usemtl {
            let known =
                scene_materials.binary_search(name).is_ok() || library.iter().any(|l| &l.0 == name);
            if !known {
                warnings.push(Warning::new(
                    &field,
                    Some(*line),
                    said(&format!(
                        "usemtl {name}: no material of that name in the scene or its .mtl: \
                         the mesh's material {:?} is used",
                        m.material
                    )),
                ));
            }
        }
        fill(m, data, &scene_materials, &library);
        changed = true;
    }
    Ok((changed, warnings))
}

/// A library named by an OBJ file, as the assets name it: beside the OBJ file (inline OBJ
/// text: beside the scene).
fn beside(obj_file: Option<&str>, lib: &str) -> String {
    match obj_file.and_then(|f| Path::new(f).parent()) {
        Some(dir) if !dir.as_os_str().is_empty() => dir.join(lib).to_string_lossy().into_owned(),
        _ => lib.to_owned(),
    }
}

/// The scene's name for a .mtl's material: its own where that is free (or holds the same
/// material), else `LIBRARY:NAME`.
fn free_name(
    materials: &std::collections::BTreeMap<String, MaterialDesc>,
    name: &str,
    library: &str,
    md: &MaterialDesc,
) -> String {
    match materials.get(name) {
        None => name.to_owned(),
        Some(m) if m == md => name.to_owned(),
        Some(_) => format!("{library}:{name}"),
    }
}

fn told(path: &str, e: MeshError) -> SceneError {
    if e.is_limit() {
        SceneError::limit(path, e.to_string())
    } else {
        SceneError::invalid(path, e.to_string())
    }
}

/// The mesh's arrays from `data`; the file's material names that the scene defines, or else
/// its .mtl (`library`: the name there and the scene's name for it), become `groups`, the
/// rest take the mesh's own material.
fn fill(m: &mut MeshDesc, data: MeshData, materials: &[String], library: &[(String, String)]) {
    m.positions = data.positions;
    m.triangles = data.triangles;
    m.normals = data.normals;
    m.colors = data.colors;
    m.obj = None;
    m.file = None;
    let mut groups: Vec<MeshGroupDesc> = Vec::new();
    for (first, name) in data.groups {
        let material = if materials.binary_search(&name).is_ok() {
            name
        } else if let Some(l) = library.iter().find(|l| l.0 == name) {
            l.1.clone()
        } else {
            m.material.clone()
        };
        let previous = groups.last().map_or(&m.material, |g| &g.material);
        if *previous != material {
            groups.push(MeshGroupDesc { first, material });
        }
    }
    m.groups = groups;
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene(mesh: serde_json::Value) -> SceneDesc {
        let v = serde_json::json!({
            "camera": {},
            "materials": {"m": {}, "red": {"color": [1, 0, 0]}},
            "objects": [mesh],
        });
        crate::scene::Scene::parse(&v.to_string()).unwrap()
    }

    const CUBE_OBJ: &str =
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nusemtl red\nf 1 2 3 4\nusemtl wood\nf 4 3 2 1\n";

    #[test]
    fn inline_obj_becomes_arrays_with_groups_of_known_materials() {
        let mut d = scene(serde_json::json!({"type": "mesh", "obj": CUBE_OBJ, "material": "m"}));
        assert!(resolve(&mut d, &Assets::none(), 100).unwrap());
        let ObjectDesc::Mesh(m) = &d.objects[0] else {
            panic!()
        };
        assert_eq!(m.triangles.len(), 4);
        assert_eq!(
            m.groups,
            vec![
                MeshGroupDesc {
                    first: 0,
                    material: "red".into()
                },
                MeshGroupDesc {
                    first: 2,
                    material: "m".into()
                }
            ]
        );
        assert!(m.obj.is_none());
    }

    #[test]
    fn files_are_refused_without_a_folder_and_outside_a_confined_one() {
        let mut d = scene(serde_json::json!({"type": "mesh", "file": "a.ply", "material": "m"}));
        let e = resolve(&mut d, &Assets::none(), 100).unwrap_err();
        assert_eq!(e.path, "objects[0].file");
        assert!(e.message.contains("--assets"), "{e}");
        let dir = std::env::temp_dir().join(format!("raytree-assets-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("in")).unwrap();
        std::fs::write(dir.join("secret.obj"), CUBE_OBJ).unwrap();
        std::fs::write(dir.join("in/ok.obj"), CUBE_OBJ).unwrap();
        let assets = Assets::confined(&dir.join("in")).unwrap();
        for (name, says) in [
            ("../secret.obj", "no \"..\""),
            ("/etc/passwd", "relative"),
            ("missing.obj", "cannot be read"),
        ] {
            let mut d = scene(serde_json::json!({"type": "mesh", "file": name, "material": "m"}));
            let e = resolve(&mut d, &assets, 100).unwrap_err();
            assert!(e.message.contains(says), "{name}: {e}");
        }
        #[cfg(unix)]
        {
            let link = dir.join("in/link.obj");
            let _ = std::fs::remove_file(&link);
            std::os::unix::fs::symlink(dir.join("secret.obj"), &link).unwrap();
            let mut d =
                scene(serde_json::json!({"type": "mesh", "file": "link.obj", "material": "m"}));
            let e = resolve(&mut d, &assets, 100).unwrap_err();
            assert!(e.message.contains("symlink"), "{e}");
        }
        let mut d = scene(serde_json::json!({"type": "mesh", "file": "ok.obj", "material": "m"}));
        assert!(resolve(&mut d, &assets, 100).unwrap());
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn file_errors_carry_the_line_and_the_json_path() {
        let mut d = scene(
            serde_json::json!({"type": "mesh", "obj": "v 0 0 0\nf 1 2 3\n", "material": "m"}),
        );
        let e = resolve(&mut d, &Assets::none(), 100).unwrap_err();
        assert_eq!(e.path, "objects[0].obj");
        assert!(e.message.starts_with("line 2, column 5"), "{e}");
        let mut d = scene(serde_json::json!({"type": "mesh", "obj": CUBE_OBJ, "material": "m"}));
        let e = resolve(&mut d, &Assets::none(), 3).unwrap_err();
        assert_eq!(e.kind, crate::scene::SceneErrorKind::Limit);
    }
}
