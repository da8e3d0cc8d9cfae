//! The scene's lists counted while its text is read. A body far past the limits (a million
//! instances where a hundred thousand are allowed) is refused at the first entry too many,
//! with the count the limit check would give, before the rest of its tree is built: the
//! reader's memory stays within what a scene at the limits takes.

use super::error::SceneError;
use super::limits::Limits;
use super::strict::{ArrayBuilder, Json, JsonVisitor, read_map};
use serde::de::{self, DeserializeSeed, Deserializer, IgnoredAny, MapAccess, SeqAccess, Visitor};
use std::cell::{Cell, RefCell};
use std::fmt;

/// The longest lists a scene within its limits holds, as `compile` checks them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Bounds {
    pub objects: usize,
    pub instances: usize,
    pub lights: usize,
    /// Over all meshes together.
    pub triangles: usize,
}

impl Bounds {
    pub(crate) fn of(limits: &Limits) -> Bounds {
        Bounds {
            objects: limits.max_objects,
            instances: limits.max_objects,
            lights: limits.max_lights,
            triangles: limits.max_triangles,
        }
    }
}

/// Where the scene is in the text being read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Root {
    /// The text is the scene.
    Scene,
    /// The scene is the member `scene` of the text's object (the trace endpoint's body).
    SceneMember,
}

/// What is counted so far, and the limit error that stopped the reading, if one did.
pub(super) struct Counter {
    bounds: Bounds,
    /// The JSON path of the scene in the text: "" or "scene.".
    prefix: &'static str,
    triangles: Cell<usize>,
    refused: RefCell<Option<SceneError>>,
}

impl Counter {
    pub(super) fn new(bounds: Bounds, root: Root) -> Counter {
        Counter {
            bounds,
            prefix: match root {
                Root::Scene => "",
                Root::SceneMember => "scene.",
            },
            triangles: Cell::new(0),
            refused: RefCell::new(None),
        }
    }

    /// The limit error that stopped the reading (the reader's own error only says it stopped).
    pub(super) fn refused(&self) -> Option<SceneError> {
        self.refused.borrow_mut().take()
    }

    fn refuse<E: de::Error>(&self, path: &str, message: String) -> E {
        *self.refused.borrow_mut() = Some(SceneError::limit(
            format!("{}{path}", self.prefix),
            message,
        ));
        E::custom("past a limit of the scene")
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum List {
    Objects,
    Instances,
    Lights,
}

impl List {
    fn name(self) -> &'static str {
        match self {
            List::Objects => "objects",
            List::Instances => "instances",
            List::Lights => "lights",
        }
    }
}

/// The value being read, where a bound applies; any other value is read as plain `Json`.
#[derive(Clone, Copy, Debug)]
pub(super) enum At {
    /// An object with the scene in its member `scene`.
    Body,
    Scene,
    List(List),
    /// An entry of `objects`.
    Object,
    /// A mesh's `triangles`.
    Triangles,
}

impl At {
    pub(super) fn root(root: Root) -> At {
        match root {
            Root::Scene => At::Scene,
            Root::SceneMember => At::Body,
        }
    }
}

/// Reads the value at `at` into `Json`, counting what `at` counts.
pub(super) struct Counted<'c> {
    pub at: At,
    pub counter: &'c Counter,
}

impl<'c> Counted<'c> {
    fn at(&self, at: At) -> Counted<'c> {
        Counted {
            at,
            counter: self.counter,
        }
    }
}

impl<'de> DeserializeSeed<'de> for Counted<'_> {
    type Value = Json;
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Json, D::Error> {
        d.deserialize_any(self)
    }
}

impl<'de> Visitor<'de> for Counted<'_> {
    type Value = Json;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("any JSON value")
    }
    fn visit_bool<E: de::Error>(self, v: bool) -> Result<Json, E> {
        JsonVisitor.visit_bool(v)
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Json, E> {
        JsonVisitor.visit_i64(v)
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Json, E> {
        JsonVisitor.visit_u64(v)
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Json, E> {
        JsonVisitor.visit_f64(v)
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<Json, E> {
        JsonVisitor.visit_str(v)
    }
    fn visit_string<E: de::Error>(self, v: String) -> Result<Json, E> {
        JsonVisitor.visit_string(v)
    }
    fn visit_unit<E: de::Error>(self) -> Result<Json, E> {
        JsonVisitor.visit_unit()
    }
    fn visit_none<E: de::Error>(self) -> Result<Json, E> {
        JsonVisitor.visit_none()
    }
    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Json, D::Error> {
        d.deserialize_any(self)
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Json, A::Error> {
        let member = |key: &str| match (self.at, key) {
            (At::Body, "scene") => Some(At::Scene),
            (At::Scene, "objects") => Some(At::List(List::Objects)),
            (At::Scene, "instances") => Some(At::List(List::Instances)),
            (At::Scene, "lights") => Some(At::List(List::Lights)),
            (At::Object, "triangles") => Some(At::Triangles),
            _ => None,
        };
        match self.at {
            At::Body | At::Scene | At::Object => read_map(&mut map, |key, map| match member(key) {
                Some(at) => map.next_value_seed(self.at(at)),
                None => map.next_value(),
            }),
            At::List(_) | At::Triangles => JsonVisitor.visit_map(map),
        }
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Json, A::Error> {
        match self.at {
            At::List(list) => {
                let max = match list {
                    List::Objects => self.counter.bounds.objects,
                    List::Instances => self.counter.bounds.instances,
                    List::Lights => self.counter.bounds.lights,
                };
                let mut items = ArrayBuilder::default();
                let mut n = 0usize;
                loop {
                    let item = match list {
                        List::Objects => seq.next_element_seed(self.at(At::Object))?,
                        _ => seq.next_element::<Json>()?,
                    };
                    let Some(item) = item else { break };
                    n += 1;
                    if n > max {
                        // The rest counted without being kept, for the count the compiled
                        // check would name.
                        while seq.next_element::<IgnoredAny>()?.is_some() {
                            n += 1;
                        }
                        let name = list.name();
                        return Err(self.counter.refuse(
                            name,
                            format!("at most {max} {name} are allowed (got {n})"),
                        ));
                    }
                    items.push(item);
                }
                Ok(items.finish())
            }
            At::Triangles => {
                let max = self.counter.bounds.triangles;
                let mut items = ArrayBuilder::default();
                while let Some(item) = seq.next_element::<Json>()? {
                    let n = self.counter.triangles.get() + 1;
                    self.counter.triangles.set(n);
                    if n > max {
                        let mut n = n;
                        while seq.next_element::<IgnoredAny>()?.is_some() {
                            n += 1;
                        }
                        return Err(self.counter.refuse(
                            "objects",
                            format!(
                                "at most {max} triangles are allowed in all (got {n} by the \
                                 end of this mesh)"
                            ),
                        ));
                    }
                    items.push(item);
                }
                Ok(items.finish())
            }
            At::Body | At::Scene | At::Object => JsonVisitor.visit_seq(seq),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(json: &str, bounds: Bounds, root: Root) -> Result<Json, SceneError> {
        super::super::strict::read(json, &bounds, root)
    }

    const SMALL: Bounds = Bounds {
        objects: 2,
        instances: 3,
        lights: 1,
        triangles: 4,
    };

    #[test]
    fn a_list_past_its_bound_is_refused_with_its_full_count() {
        let text = r#"{"instances": [{"of": "a"}, {"of": "a"}, {"of": "a"}, {"of": "a"}, {"of": "a"}]}"#;
        let e = read(text, SMALL, Root::Scene).unwrap_err();
        assert_eq!(e.kind, super::super::SceneErrorKind::Limit);
        assert_eq!(e.path, "instances");
        assert_eq!(e.message, "at most 3 instances are allowed (got 5)");
        let e = read(r#"{"lights": [{}, {}]}"#, SMALL, Root::Scene).unwrap_err();
        assert_eq!(
            (e.path.as_str(), e.message.as_str()),
            ("lights", "at most 1 lights are allowed (got 2)")
        );
    }

    #[test]
    fn triangles_are_counted_over_every_mesh_and_inside_a_trace_body() {
        let mesh = |n: usize| {
            let t = vec!["[0, 1, 2]"; n].join(", ");
            format!(r#"{{"type": "mesh", "triangles": [{t}]}}"#)
        };
        let within = format!(r#"{{"objects": [{}, {}]}}"#, mesh(2), mesh(2));
        assert!(read(&within, SMALL, Root::Scene).is_ok());
        let past = format!(r#"{{"scene": {{"objects": [{}, {}]}}, "pixel": [0, 0]}}"#, mesh(3), mesh(3));
        let e = read(&past, SMALL, Root::SceneMember).unwrap_err();
        assert_eq!(e.path, "scene.objects");
        assert!(e.message.contains("at most 4 triangles"), "{}", e.message);
        assert!(e.message.contains("got 6"), "{}", e.message);
    }

    #[test]
    fn lists_elsewhere_and_lists_within_bounds_read_as_before() {
        // `instances` below the top level is not the scene's list; a list at its bound passes.
        let text = r#"{"materials": {"instances": [1, 2, 3, 4, 5]}, "instances": [{}, {}, {}]}"#;
        let v = read(text, SMALL, Root::Scene).unwrap();
        let plain: Json = serde_json::from_str(text).unwrap();
        assert_eq!(v, plain);
        // A repeated key is still refused at the counted levels.
        let e = read(r#"{"objects": [{"a": 1, "a": 2}]}"#, SMALL, Root::Scene).unwrap_err();
        assert_eq!(e.path, "objects[0].a");
        assert!(e.message.contains("more than once"), "{e}");
    }
}
