//! What the tracer tells an observer about each ray. `NoRecord` is zero-sized with empty
//! inline hooks, so the render path compiles to the tracer alone; `RayTree` builds the
//! contract's NODE JSON.

use crate::material::Band;
use super::tree::{HitJson, IorPair, Node, RayKind, ShadowJson, Termination};
use crate::math::{DVec3, Ray, Rgb};

/// How a node came to be: everything its parent decided.
#[derive(Clone, Copy, Debug)]
pub struct NodeStart<'a> {
    pub kind: RayKind,
    /// The channel and wavelength the ray carries.
    pub band: Band,
    pub depth: u32,
    pub weight: Rgb,
    pub coefficient: Rgb,
    pub ray: &'a Ray,
    /// For refraction rays: the indices of refraction (from, to).
    pub ior: Option<(f64, f64)>,
}

#[derive(Clone, Copy, Debug)]
pub struct HitRecord<'a> {
    pub object: u32,
    pub instance: Option<u32>,
    pub name: Option<&'a str>,
    pub primitive: Option<u32>,
    pub t: f64,
    pub point: DVec3,
    pub normal: DVec3,
    pub inside: bool,
    pub material: &'a str,
    pub texture_point: Option<DVec3>,
}

#[derive(Clone, Copy, Debug)]
pub struct ShadowRecord {
    pub light: usize,
    pub direction: DVec3,
    pub distance: Option<f64>,
    pub occluded_by: Option<u32>,
    pub transmittance: Rgb,
}

pub trait Recorder {
    /// True when the recorder keeps what it is told: the tracer then also finds the nearest
    /// opaque occluder of a shadow ray instead of stopping at the first one it meets.
    const RECORDS: bool;
    fn begin(&mut self, start: NodeStart<'_>);
    fn hit(&mut self, hit: HitRecord<'_>);
    fn shadow(&mut self, shadow: ShadowRecord);
    fn local(&mut self, local: Rgb);
    fn end(&mut self, color: Rgb, terminated: Option<Termination>);
    /// True once the recorder will keep no more nodes; the tracer then stops recursing.
    #[inline(always)]
    fn exhausted(&self) -> bool {
        false
    }
}

/// The render path's recorder: nothing, at no cost.
#[derive(Clone, Copy, Debug, Default)]
pub struct NoRecord;

impl Recorder for NoRecord {
    const RECORDS: bool = false;
    #[inline(always)]
    fn begin(&mut self, _: NodeStart<'_>) {}
    #[inline(always)]
    fn hit(&mut self, _: HitRecord<'_>) {}
    #[inline(always)]
    fn shadow(&mut self, _: ShadowRecord) {}
    #[inline(always)]
    fn local(&mut self, _: Rgb) {}
    #[inline(always)]
    fn end(&mut self, _: Rgb, _: Option<Termination>) {}
}

/// Builds the tree of one sample: a stack of open nodes, each closed into its parent.
#[derive(Debug, Default)]
pub struct RayTree {
    open: Vec<Node>,
    root: Option<Node>,
    nodes: usize,
    max_nodes: Option<usize>,
}

impl RayTree {
    /// A tree that stops growing after `max_nodes` elements, nodes and shadow feelers together
    /// (a ray tree is exponential in depth, and each node holds a feeler per light).
    pub fn with_budget(max_nodes: usize) -> Self {
        RayTree {
            max_nodes: Some(max_nodes),
            ..Default::default()
        }
    }
    pub fn take_root(&mut self) -> Option<Node> {
        self.open.clear();
        self.root.take()
    }
    pub fn node_count(&self) -> usize {
        self.nodes
    }
}

impl Recorder for RayTree {
    const RECORDS: bool = true;
    fn exhausted(&self) -> bool {
        self.max_nodes.is_some_and(|m| self.nodes >= m)
    }
    fn begin(&mut self, s: NodeStart<'_>) {
        self.nodes += 1;
        self.open.push(Node {
            kind: s.kind,
            channel: s.band.channel,
            wavelength: s.band.wavelength,
            depth: s.depth,
            weight: s.weight,
            coefficient: s.coefficient,
            origin: s.ray.origin.to_array(),
            direction: s.ray.dir.to_array(),
            ior: s.ior.map(|(from, to)| IorPair { from, to }),
            hit: None,
            shadow_rays: Vec::new(),
            local: Rgb::BLACK,
            color: Rgb::BLACK,
            terminated: None,
            children: Vec::new(),
        });
    }
    fn hit(&mut self, h: HitRecord<'_>) {
        if let Some(n) = self.open.last_mut() {
            n.hit = Some(HitJson {
                object: h.object,
                instance: h.instance,
                name: h.name.map(str::to_owned),
                primitive: h.primitive,
                t: h.t,
                point: h.point.to_array(),
                normal: h.normal.to_array(),
                inside: h.inside,
                material: h.material.to_owned(),
                texture_point: h.texture_point.map(|p| p.to_array()),
            });
        }
    }
    fn shadow(&mut self, s: ShadowRecord) {
        // A feeler is an element of the tree as a node is: counted against the budget, so a
        // scene of many lights cannot grow a tree (and its JSON) past it.
        self.nodes += 1;
        if let Some(n) = self.open.last_mut() {
            n.shadow_rays.push(ShadowJson {
                light: s.light,
                direction: s.direction.to_array(),
                distance: s.distance,
                occluded_by: s.occluded_by,
                transmittance: s.transmittance,
            });
        }
    }
    fn local(&mut self, local: Rgb) {
        if let Some(n) = self.open.last_mut() {
            n.local = local;
        }
    }
    fn end(&mut self, color: Rgb, terminated: Option<Termination>) {
        let Some(mut n) = self.open.pop() else { return };
        n.color = color;
        n.terminated = terminated;
        match self.open.last_mut() {
            Some(parent) => parent.children.push(n),
            None => self.root = Some(n),
        }
    }
}
