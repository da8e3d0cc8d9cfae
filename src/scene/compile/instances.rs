//! Instances: which objects they copy (by name), and the prototypes they share.

use super::*;

/// Which objects instances copy (by their `name`, which must then be unique), checked.
pub(super) struct Instanced<'a> {
    flags: Vec<bool>,
    pub(super) by_name: HashMap<&'a str, usize>,
}

impl Instanced<'_> {
    /// No object copied (for checking the objects when the instances are at fault).
    pub(super) fn none(objects: usize) -> Self {
        Instanced {
            flags: vec![false; objects],
            by_name: HashMap::new(),
        }
    }
}

impl std::ops::Index<usize> for Instanced<'_> {
    type Output = bool;
    fn index(&self, i: usize) -> &bool {
        &self.flags[i]
    }
}

pub(super) fn instanced_objects<'a>(desc: &'a SceneDesc, limits: &Limits) -> R<Instanced<'a>> {
    let mut flags = vec![false; desc.objects.len()];
    let mut by_name = HashMap::new();
    if desc.instances.is_empty() {
        return Ok(Instanced { flags, by_name });
    }
    if desc.instances.len() > limits.max_objects {
        return Err(SceneError::limit(
            "instances",
            format!(
                "at most {} instances are allowed (got {})",
                limits.max_objects,
                desc.instances.len()
            ),
        ));
    }
    let mut twice = HashSet::new();
    for (i, o) in desc.objects.iter().enumerate() {
        if let Some(name) = o.name()
            && by_name.insert(name, i).is_some()
        {
            twice.insert(name);
        }
    }
    for (k, inst) in desc.instances.iter().enumerate() {
        let path = Field(&Index(&"instances", k), "of");
        let name = inst.of.as_str();
        if twice.contains(name) {
            return Err(bad(
                &path,
                format!("several objects are named {name:?}: an instance needs one"),
            ));
        }
        let Some(&i) = by_name.get(name) else {
            let mut known: Vec<&str> = by_name.keys().copied().collect();
            known.sort_unstable();
            return Err(bad(
                &path,
                format!(
                    "no object named {name:?} (named objects: {})",
                    if known.is_empty() {
                        "none".into()
                    } else {
                        known.join(", ")
                    }
                ),
            ));
        };
        flags[i] = true;
    }
    Ok(Instanced { flags, by_name })
}

/// The prototypes instances share: each an object's geometry in its own space (object 0 the
/// object itself, 1.. the runs of a mesh's `groups` in materials of their own), its bounds
/// there, and its parts' materials.
#[derive(Default)]
pub(super) struct Protos {
    bounds: Vec<Aabb>,
    pub(super) part_materials: Vec<Vec<u32>>,
}

impl Protos {
    /// Object `o`'s geometry as a new prototype of `geo`: its number.
    pub(super) fn add(
        &mut self,
        path: &dyn Display,
        o: &ObjectDesc,
        closed: bool,
        by_name: &HashMap<&str, u32>,
        geo: &mut Geometry,
    ) -> R<u32> {
        let mut sub = Geometry::default();
        let mut ps = Parts {
            next: 1,
            made: Vec::new(),
            by_name,
            keep: true,
        };
        object(path, o, 0, closed, &mut sub, None, &mut ps)?;
        sub.finish();
        let bounds = sub
            .prims
            .iter()
            .fold(Aabb::EMPTY, |b, &p| b.union(sub.bounds(p)));
        self.bounds.push(bounds);
        self.part_materials.push(ps.made);
        geo.protos.push(sub);
        Ok(geo.protos.len() as u32 - 1)
    }

    /// The instance placing prototype `proto` by `placement`, as scene object `object`, its
    /// parts numbered from `parts`.
    pub(super) fn instance(
        &self,
        proto: u32,
        placement: Placement,
        object: u32,
        parts: u32,
    ) -> Instance {
        Instance {
            bounds: placement.bounds_to_world(&self.bounds[proto as usize]),
            placement,
            proto,
            object,
            parts,
            part_count: self.part_materials[proto as usize].len() as u32,
        }
    }
}
