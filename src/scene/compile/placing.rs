//! Where each object's geometry goes: moved into the scene (meshes, polygons, triangles,
//! planes), kept in its own space behind a placement (the solids), and, for the objects
//! instances copy, once more in a prototype of its own that every instance of it shares (the
//! contract's "Placed objects": an instance never changes the object it copies).

use super::*;

/// The objects being placed and what they have made so far.
pub(super) struct Placer<'d> {
    desc: &'d SceneDesc,
    by_name: &'d HashMap<&'d str, u32>,
    instanced: Instanced<'d>,
    geo: Geometry,
    objects: Vec<ObjectInfo>,
    /// Internal objects past the scene's objects and instances: the runs of a mesh's
    /// triangles with a material of their own (`groups`), the object's and each instance's.
    parts: Vec<ObjectInfo>,
    /// Placements baked into geometry, for textures read in the object's own space.
    placements: Vec<Placement>,
    /// Per object: its own placement, whether it bounds a volume, and the prototype its
    /// instances share.
    own: Vec<DAffine3>,
    closed_of: Vec<bool>,
    proto_of: Vec<Option<u32>>,
    protos: Protos,
}

impl<'d> Placer<'d> {
    /// Every object and instance of `desc`, checked and placed: the objects' records (the
    /// scene's objects, its instances, then their parts), the placements baked into them, and
    /// the geometry with its tree built.
    pub(super) fn place(
        desc: &'d SceneDesc,
        limits: &Limits,
        by_name: &'d HashMap<&'d str, u32>,
    ) -> R<(Vec<ObjectInfo>, Vec<Placement>, Geometry)> {
        let n = desc.objects.len();
        let mut geo = Geometry::default();
        // The spheres' list at its full length at once (an upper bound: some may go into a
        // prototype), not grown by doubling, each doubling a copy into fresh memory.
        let spheres = desc
            .objects
            .iter()
            .filter(|o| matches!(o, ObjectDesc::Sphere(_)));
        geo.spheres.reserve(spheres.count());
        // A fault of the instances does not hide the objects': they are checked all the same,
        // as if nothing copied them.
        let mut errors = Vec::new();
        let instanced = instanced_objects(desc, limits).unwrap_or_else(|e| {
            errors.push(e);
            Instanced::none(n)
        });
        let mut p = Placer {
            desc,
            by_name,
            instanced,
            geo,
            objects: Vec::with_capacity(n + desc.instances.len()),
            parts: Vec::new(),
            placements: Vec::new(),
            own: Vec::with_capacity(n),
            closed_of: Vec::with_capacity(n),
            proto_of: vec![None; n],
            protos: Protos::default(),
        };
        for (i, o) in desc.objects.iter().enumerate() {
            if errors.len() >= MAX_ERRORS {
                break;
            }
            if let Err(e) = p.object(i, o) {
                errors.push(e);
            }
        }
        // Instances read the objects' records by index: only once every object is placed.
        if let Some(e) = SceneError::gathered(errors) {
            return Err(e);
        }
        for (k, inst) in desc.instances.iter().enumerate() {
            p.instance(k, inst)?;
        }
        let Placer {
            mut objects,
            parts,
            placements,
            mut geo,
            ..
        } = p;
        objects.extend(parts);
        tally(&mut objects);
        geo.finish();
        Ok((objects, placements, geo))
    }

    /// The number the next part will have.
    fn next_part(&self) -> u32 {
        (self.desc.objects.len() + self.desc.instances.len() + self.parts.len()) as u32
    }

    /// Scene object `i`, `o`.
    fn object(&mut self, i: usize, o: &ObjectDesc) -> R<()> {
        let by_name = self.by_name;
        let path = Index(&"objects", i);
        let Some(&mat) = by_name.get(o.material()) else {
            let known: Vec<&str> = by_name.keys().copied().collect();
            return Err(bad(
                &format!("{path}.material"),
                format!(
                    "no material named {:?} (defined: {})",
                    o.material(),
                    if known.is_empty() {
                        "none".into()
                    } else {
                        sorted(known)
                    }
                ),
            ));
        };
        let id = i as u32;
        let closed = encloses(o);
        self.closed_of.push(closed);
        let m = match o.transform() {
            Some(t) => transform(&Field(&path, "transform"), t)?,
            None => DAffine3::IDENTITY,
        };
        self.own.push(m);
        // Meshes, polygons and planes are placed by mapping their vertices (or equation):
        // exact geometry in world space, nothing per ray. The solids keep their own space and
        // are reached through a placement, and so is whatever instances share: a prototype
        // of its own, so that an instance never changes how the object it copies is stored,
        // nor so its pixels (the contract's "Placed objects").
        let bakes = matches!(
            o,
            ObjectDesc::Plane(_)
                | ObjectDesc::Polygon(_)
                | ObjectDesc::Triangle(_)
                | ObjectDesc::Mesh(_)
        );
        let plane = matches!(o, ObjectDesc::Plane(_));
        let placement = if o.transform().is_some() && !bakes {
            let proto = self.protos.add(&path, o, closed, by_name, &mut self.geo)?;
            self.geo
                .instances
                .push(self.protos.instance(proto, Placement::new(m), id, 0));
            if self.instanced[i] {
                self.proto_of[i] = Some(proto);
            }
            None
        } else {
            let place = o.transform().map(|_| Placement::new(m));
            let mut ps = Parts {
                next: self.next_part(),
                made: Vec::new(),
                by_name,
                keep: true,
            };
            object(&path, o, id, closed, &mut self.geo, place.as_ref(), &mut ps)?;
            if self.instanced[i] && !plane {
                self.proto_of[i] =
                    Some(self.protos.add(&path, o, closed, by_name, &mut self.geo)?);
            }
            let placement = place.map(|p| {
                self.placements.push(p);
                self.placements.len() as u32 - 1
            });
            self.parts.extend(
                ps.made
                    .into_iter()
                    .map(|material| info(o, id, closed, material, placement)),
            );
            placement
        };
        self.objects.push(info(o, id, closed, mat, placement));
        Ok(())
    }

    /// Instance `k`, `inst`.
    fn instance(&mut self, k: usize, inst: &InstanceDesc) -> R<()> {
        let (by_name, n) = (self.by_name, self.desc.objects.len());
        let path = Index(&"instances", k);
        let Some(&i) = self.instanced.by_name.get(inst.of.as_str()) else {
            return Err(bad(&Field(&path, "of"), "no object of that name"));
        };
        let m = match &inst.transform {
            Some(t) => transform(&Field(&path, "transform"), t)?,
            None => DAffine3::IDENTITY,
        };
        let base = &self.desc.objects[i];
        let material = match &inst.material {
            None => self.objects[i].material,
            Some(name) => *by_name.get(name.as_str()).ok_or_else(|| {
                bad(
                    &Field(&path, "material"),
                    format!(
                        "no material named {name:?} (defined: {})",
                        sorted(by_name.keys().copied().collect())
                    ),
                )
            })?,
        };
        let id = (n + k) as u32;
        let named = |mut o: ObjectInfo| {
            o.instance = Some(k as u32);
            o.name = inst.name.clone().or(o.name);
            o
        };
        let placed = m * self.own[i];
        let placement = match self.proto_of[i] {
            Some(proto) => {
                // The prototype's parts keep their runs' materials; the instance's own
                // `material` replaces only the mesh's (the triangles no group covers).
                let first = self.next_part();
                self.parts.extend(
                    self.protos.part_materials[proto as usize]
                        .iter()
                        .map(|&pm| named(info(base, i as u32, self.closed_of[i], pm, None))),
                );
                let inst = self
                    .protos
                    .instance(proto, Placement::new(placed), id, first);
                self.geo.instances.push(inst);
                None
            }
            // A plane is never shared: each copy is its own equation.
            None => {
                let mut no_parts = Parts::none(by_name);
                let place = Placement::new(placed);
                object(
                    &path,
                    base,
                    id,
                    true,
                    &mut self.geo,
                    Some(&place),
                    &mut no_parts,
                )?;
                self.placements.push(place);
                Some(self.placements.len() as u32 - 1)
            }
        };
        self.objects.push(named(info(
            base,
            i as u32,
            self.closed_of[i],
            material,
            placement,
        )));
        Ok(())
    }
}

/// The record of scene object `o` (number `index`, bounding a volume if `closed`) in
/// `material`.
pub(super) fn info(
    o: &ObjectDesc,
    index: u32,
    closed: bool,
    material: u32,
    placement: Option<u32>,
) -> ObjectInfo {
    ObjectInfo {
        index,
        instance: None,
        name: o.name().map(str::to_owned),
        material,
        is_mesh: matches!(o, ObjectDesc::Mesh(_)),
        encloses: closed,
        placement,
        tally: 0,
    }
}

/// Each object's `tally`: the first object of the same scene object, instance and material.
pub(super) fn tally(objects: &mut [ObjectInfo]) {
    let mut first: HashMap<(u32, Option<u32>, u32), u32> = HashMap::new();
    for (i, o) in objects.iter_mut().enumerate() {
        o.tally = *first
            .entry((o.index, o.instance, o.material))
            .or_insert(i as u32);
    }
}
