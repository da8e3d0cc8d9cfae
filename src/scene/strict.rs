//! Strict JSON for scenes. serde_json alone lets a repeated key silently replace the first
//! (a typo'd scene then renders something else), and serde's derived structs also accept an
//! array of their fields in order (`[eye, look_at, ...]` for a camera), which the contract does
//! not allow. `read` parses text into a `Json` (a `Value` with number triples packed) refusing
//! repeated keys; `typed` deserializes a `Json` refusing arrays where an object is expected.
//! Both keep the JSON path of an error (through serde_path_to_error), and numbers beyond f64
//! are reported at their path.

use super::counted::{At, Bounds, Counted, Counter, Root};
use super::error::SceneError;
use super::read_errors::{DUPLICATE_KEY, path_error, syntax};
use serde::de::value::StrDeserializer;
use serde::de::{
    self, DeserializeOwned, DeserializeSeed, Deserializer, IntoDeserializer, MapAccess, SeqAccess,
    Visitor,
};
use serde_json::{Number, Value};
use std::borrow::Cow;
use std::collections::HashSet;
use std::fmt;

/// A JSON document as the scene reader holds it: `serde_json::Value`, except that an array
/// of number triples (a mesh's positions, normals and triangles; a polygon's vertices) is
/// packed into 25 bytes a triple. As `Value`s a triple takes ~130 bytes (a `Vec` of three
/// 32-byte values and its allocation), which made a mesh body peak at ~7× its text.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Json {
    Null,
    Bool(bool),
    Number(Number),
    String(String),
    Array(Vec<Json>),
    /// Entries in the order of the text, keys unique. A vector, not a map: a scene's objects
    /// have a handful of keys each, and a B-tree node was ~600 bytes of fresh memory apiece.
    Object(Vec<(String, Json)>),
    Triples(Box<Triples>),
}

/// Number triples, each number with the kind serde_json gave it (an integer stays an
/// integer: an index written `1.0` must still be refused where an integer is expected).
#[derive(Debug, Clone, PartialEq, Default)]
pub(crate) struct Triples {
    values: Vec<[f64; 3]>,
    /// Two bits a number: 0 float, 1 non-negative integer, 2 negative integer.
    kinds: Vec<u8>,
}

/// Integers packed as f64 must come back exactly.
const EXACT_INT: u64 = 1 << 53;

impl Triples {
    /// Packs `[a, b, c]` of numbers; `None` for anything else.
    fn pack(v: &Json) -> Option<([f64; 3], u8)> {
        let Json::Array(items) = v else { return None };
        let [a, b, c] = items.as_slice() else {
            return None;
        };
        let mut out = [0.0; 3];
        let mut kinds = 0u8;
        for (i, item) in [a, b, c].into_iter().enumerate() {
            let Json::Number(n) = item else { return None };
            let (x, k) = if let Some(u) = n.as_u64() {
                (u <= EXACT_INT).then_some((u as f64, 1))?
            } else if let Some(i) = n.as_i64() {
                (i.unsigned_abs() <= EXACT_INT).then_some((i as f64, 2))?
            } else {
                (n.as_f64()?, 0)
            };
            out[i] = x;
            kinds |= k << (2 * i);
        }
        Some((out, kinds))
    }

    fn push(&mut self, (values, kinds): ([f64; 3], u8)) {
        self.values.push(values);
        self.kinds.push(kinds);
    }

    fn len(&self) -> usize {
        self.values.len()
    }

    fn number(x: f64, kind: u8) -> Number {
        match kind {
            1 => Number::from(x as u64),
            2 => Number::from(x as i64),
            _ => Number::from_f64(x).unwrap_or_else(|| Number::from(0)),
        }
    }

    fn triple(values: [f64; 3], kinds: u8) -> Json {
        Json::Array(
            (0..3)
                .map(|i| Json::Number(Triples::number(values[i], (kinds >> (2 * i)) & 3)))
                .collect(),
        )
    }

    fn items(&self) -> impl ExactSizeIterator<Item = Json> + '_ {
        self.values
            .iter()
            .zip(&self.kinds)
            .map(|(v, k)| Triples::triple(*v, *k))
    }

    fn into_items(self) -> impl ExactSizeIterator<Item = Json> {
        self.values
            .into_iter()
            .zip(self.kinds)
            .map(|(v, k)| Triples::triple(v, k))
    }
}

/// Builds an array, packing it while every element is a number triple.
#[derive(Default)]
pub(super) struct ArrayBuilder {
    packed: Triples,
    items: Option<Vec<Json>>,
}

impl ArrayBuilder {
    pub(super) fn push(&mut self, v: Json) {
        if let Some(items) = &mut self.items {
            items.push(v);
        } else if let Some(t) = Triples::pack(&v) {
            self.packed.push(t);
        } else {
            let packed = std::mem::take(&mut self.packed);
            let mut items = Vec::with_capacity(packed.len() + 1);
            items.extend(packed.into_items());
            items.push(v);
            self.items = Some(items);
        }
    }

    pub(super) fn finish(self) -> Json {
        match self.items {
            Some(items) => Json::Array(items),
            None if self.packed.len() == 0 => Json::Array(Vec::new()),
            // One triple is smaller unpacked (one allocation, not three).
            None if self.packed.len() == 1 => Json::Array(self.packed.into_items().collect()),
            None => Json::Triples(Box::new(self.packed)),
        }
    }
}

impl From<Value> for Json {
    fn from(v: Value) -> Json {
        match v {
            Value::Null => Json::Null,
            Value::Bool(b) => Json::Bool(b),
            Value::Number(n) => Json::Number(n),
            Value::String(s) => Json::String(s),
            Value::Array(items) => {
                let mut b = ArrayBuilder::default();
                for item in items {
                    b.push(Json::from(item));
                }
                b.finish()
            }
            Value::Object(map) => {
                Json::Object(map.into_iter().map(|(k, v)| (k, Json::from(v))).collect())
            }
        }
    }
}

impl From<Json> for Value {
    fn from(v: Json) -> Value {
        match v {
            Json::Null => Value::Null,
            Json::Bool(b) => Value::Bool(b),
            Json::Number(n) => Value::Number(n),
            Json::String(s) => Value::String(s),
            Json::Array(items) => Value::Array(items.into_iter().map(Value::from).collect()),
            Json::Triples(t) => Value::Array(t.into_items().map(Value::from).collect()),
            Json::Object(map) => {
                Value::Object(map.into_iter().map(|(k, v)| (k, Value::from(v))).collect())
            }
        }
    }
}

/// JSON text → `Json`, refusing repeated keys, with the path of any error; the scene's lists
/// counted as they are read (`counted`), refused past `bounds`.
pub(crate) fn read(json: &str, bounds: &Bounds, root: Root) -> Result<Json, SceneError> {
    // Tracking the path costs a quarter of the reading (a key copied at every level), and
    // almost every scene is well formed: read without it, and only after an error read again
    // with it, which stops at the same place (the same reader, only observed). A list past
    // its bound stops the first reading, with its own error.
    let counter = Counter::new(*bounds, root);
    let mut de = serde_json::Deserializer::from_str(json);
    let first = Counted {
        at: At::root(root),
        counter: &counter,
    }
    .deserialize(&mut de);
    if let Ok(v) = first
        && de.end().is_ok()
    {
        return Ok(v);
    }
    if let Some(e) = counter.refused() {
        return Err(e);
    }
    let mut de = serde_json::Deserializer::from_str(json);
    let v: Json = serde_path_to_error::deserialize(&mut de).map_err(|e| path_error("", e))?;
    de.end().map_err(|e| syntax(&e))?;
    Ok(v)
}

/// JSON text → `Value`, read as `read` does (for bodies that carry a scene in `scene`).
pub(crate) fn read_value(json: &str, bounds: &Bounds) -> Result<Value, SceneError> {
    read(json, bounds, Root::SceneMember).map(Value::from)
}

/// `Json` → `T`, refusing an array (or anything else) where `T` has a struct.
impl super::desc::Fields for &Json {
    type Error = serde_path_to_error::Error<serde_json::Error>;
    fn typed<T: DeserializeOwned>(&self) -> Result<T, Self::Error> {
        typed(self)
    }
}

pub(crate) fn typed<T: DeserializeOwned>(
    v: &Json,
) -> Result<T, serde_path_to_error::Error<serde_json::Error>> {
    // As in `read`: the path is only tracked to explain an error.
    if let Ok(t) = T::deserialize(Strict(Cow::Borrowed(v))) {
        return Ok(t);
    }
    serde_path_to_error::deserialize(Strict(Cow::Borrowed(v)))
}

pub(crate) fn json_kind(v: &Json) -> &'static str {
    match v {
        Json::Null => "null",
        Json::Bool(_) => "a boolean",
        Json::Number(_) => "a number",
        Json::String(_) => "a string",
        Json::Array(_) | Json::Triples(_) => "an array",
        Json::Object(_) => "an object",
    }
}

impl<'de> de::Deserialize<'de> for Json {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(JsonVisitor)
    }
}

/// Reads any JSON value into `Json`, refusing repeated keys.
pub(super) struct JsonVisitor;

/// Objects up to this many keys are searched for a repeat key by key.
const SCANNED_KEYS: usize = 16;

impl<'de> Visitor<'de> for JsonVisitor {
    type Value = Json;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("any JSON value")
    }
    fn visit_bool<E>(self, v: bool) -> Result<Json, E> {
        Ok(Json::Bool(v))
    }
    fn visit_i64<E>(self, v: i64) -> Result<Json, E> {
        Ok(Json::Number(v.into()))
    }
    fn visit_u64<E>(self, v: u64) -> Result<Json, E> {
        Ok(Json::Number(v.into()))
    }
    fn visit_f64<E>(self, v: f64) -> Result<Json, E> {
        // serde_json only hands over finite doubles (beyond range it errors itself).
        Ok(Number::from_f64(v).map_or(Json::Null, Json::Number))
    }
    fn visit_str<E>(self, v: &str) -> Result<Json, E> {
        Ok(Json::String(v.to_owned()))
    }
    fn visit_string<E>(self, v: String) -> Result<Json, E> {
        Ok(Json::String(v))
    }
    fn visit_unit<E>(self) -> Result<Json, E> {
        Ok(Json::Null)
    }
    fn visit_none<E>(self) -> Result<Json, E> {
        Ok(Json::Null)
    }
    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Json, D::Error> {
        d.deserialize_any(self)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Json, A::Error> {
        let mut b = ArrayBuilder::default();
        while let Some(v) = seq.next_element::<Json>()? {
            b.push(v);
        }
        Ok(b.finish())
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Json, A::Error> {
        read_map(&mut map, |_, map| map.next_value())
    }
}

/// An object read into `Json`, refusing a repeated key; `value` reads the value of each key
/// (the counting reader reads some keys' values its own way).
pub(super) fn read_map<'de, A: MapAccess<'de>>(
    map: &mut A,
    mut value: impl FnMut(&str, &mut A) -> Result<Json, A::Error>,
) -> Result<Json, A::Error> {
    let mut out: Vec<(String, Json)> = Vec::new();
    // Repeats are looked for by a scan while the object is small, by a set beyond.
    let mut seen: Option<HashSet<String>> = None;
    while let Some(key) = map.next_key::<String>()? {
        let repeated = match &mut seen {
            Some(set) => !set.insert(key.clone()),
            None => out.iter().any(|(k, _)| *k == key),
        };
        if repeated {
            return Err(de::Error::custom(format!("{DUPLICATE_KEY}{key}`")));
        }
        if seen.is_none() && out.len() >= SCANNED_KEYS {
            let mut set: HashSet<String> = out.iter().map(|(k, _)| k.clone()).collect();
            set.insert(key.clone());
            seen = Some(set);
        }
        let v = value(&key, map)?;
        out.push((key, v));
    }
    Ok(Json::Object(out))
}

/// A deserializer over `Json` whose structs must be JSON objects. It reads the tree in place
/// (owned only for the triples it unpacks), so that a failed untracked attempt can be run again
/// with the path tracked.
struct Strict<'a>(Cow<'a, Json>);

type Error = serde_json::Error;

/// Visits a sequence, and refuses one the visitor did not read to its end.
fn visit_items<'de, 'a, V: Visitor<'de>, I: ExactSizeIterator<Item = Cow<'a, Json>>>(
    visitor: V,
    items: I,
) -> Result<V::Value, Error> {
    let len = items.len();
    let mut seq = Seq(items);
    let out = visitor.visit_seq(&mut seq)?;
    if seq.0.len() == 0 {
        Ok(out)
    } else {
        Err(de::Error::invalid_length(len, &"fewer elements in array"))
    }
}

impl<'de> Deserializer<'de> for Strict<'_> {
    type Error = Error;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Error> {
        match &*self.0 {
            Json::Null => visitor.visit_unit(),
            Json::Bool(b) => visitor.visit_bool(*b),
            Json::Number(n) => n.clone().deserialize_any(visitor),
            Json::String(s) => visitor.visit_str(s),
            Json::Array(items) => visit_items(visitor, items.iter().map(Cow::Borrowed)),
            Json::Triples(t) => visit_items(visitor, t.items().map(Cow::Owned)),
            Json::Object(map) => {
                let len = map.len();
                let mut access = Entries {
                    iter: map.iter(),
                    value: None,
                };
                let out = visitor.visit_map(&mut access)?;
                if access.iter.len() == 0 {
                    Ok(out)
                } else {
                    Err(de::Error::invalid_length(len, &"fewer elements in map"))
                }
            }
        }
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        _fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, Error> {
        match &*self.0 {
            Json::Object(_) => self.deserialize_any(visitor),
            other => Err(de::Error::custom(format!(
                "must be an object (got {})",
                json_kind(other)
            ))),
        }
    }

    fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Error> {
        match &*self.0 {
            Json::Null => visitor.visit_none(),
            _ => visitor.visit_some(self),
        }
    }

    fn deserialize_newtype_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        visitor: V,
    ) -> Result<V::Value, Error> {
        visitor.visit_newtype_struct(self)
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        name: &'static str,
        variants: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, Error> {
        // The scene's enums are plain strings (texture kinds): small, read as `Value` reads them.
        Value::from(self.0.into_owned()).deserialize_enum(name, variants, visitor)
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf
        unit unit_struct seq tuple tuple_struct map identifier ignored_any
    }
}

struct Seq<I>(I);

impl<'de, 'a, I: ExactSizeIterator<Item = Cow<'a, Json>>> SeqAccess<'de> for Seq<I> {
    type Error = Error;

    fn next_element_seed<T: DeserializeSeed<'de>>(
        &mut self,
        seed: T,
    ) -> Result<Option<T::Value>, Error> {
        self.0
            .next()
            .map(|v| seed.deserialize(Strict(v)))
            .transpose()
    }

    fn size_hint(&self) -> Option<usize> {
        Some(self.0.len())
    }
}

struct Entries<'a> {
    iter: std::slice::Iter<'a, (String, Json)>,
    value: Option<&'a Json>,
}

impl<'de> MapAccess<'de> for Entries<'_> {
    type Error = Error;

    fn next_key_seed<K: DeserializeSeed<'de>>(
        &mut self,
        seed: K,
    ) -> Result<Option<K::Value>, Error> {
        let Some((k, v)) = self.iter.next() else {
            return Ok(None);
        };
        self.value = Some(v);
        let key: StrDeserializer<Error> = k.as_str().into_deserializer();
        seed.deserialize(key).map(Some)
    }

    fn next_value_seed<V: DeserializeSeed<'de>>(&mut self, seed: V) -> Result<V::Value, Error> {
        match self.value.take() {
            Some(v) => seed.deserialize(Strict(Cow::Borrowed(v))),
            None => Err(de::Error::custom("value requested before its key")),
        }
    }

    fn size_hint(&self) -> Option<usize> {
        Some(self.iter.len())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Limits;
    use crate::scene::desc::CameraDesc;

    fn read(json: &str) -> Result<Json, SceneError> {
        super::read(json, &Bounds::of(&Limits::default()), Root::Scene)
    }

    #[test]
    fn a_repeated_key_is_named_by_its_path() {
        let e = read(r#"{"a": {"b": [{"r": 1, "r": 2}]}}"#).unwrap_err();
        assert_eq!(e.path, "a.b[0].r");
        assert!(e.message.contains("more than once"), "{e}");
        assert!(read(r#"{"a": 1, "b": {"a": 2}}"#).is_ok());
    }

    #[test]
    fn a_repeat_among_many_keys_is_found_and_keys_keep_their_order() {
        let keys: Vec<String> = (0..40).map(|i| format!("\"k{i}\": {i}")).collect();
        let ok = read(&format!("{{{}}}", keys.join(", "))).unwrap();
        let Json::Object(fields) = &ok else {
            panic!("{ok:?}")
        };
        let names: Vec<&str> = fields.iter().map(|(k, _)| k.as_str()).collect();
        let want: Vec<String> = (0..40).map(|i| format!("k{i}")).collect();
        assert_eq!(names, want);
        // A repeat before, at and after the switch from a scan to a set.
        for repeat in [3, 16, 17, 39] {
            let mut with = keys.clone();
            with.push(format!("\"k{repeat}\": 0"));
            let e = read(&format!(r#"{{"a": [{{{}}}]}}"#, with.join(", "))).unwrap_err();
            assert_eq!(e.path, format!("a[0].k{repeat}"));
        }
    }

    #[test]
    fn typing_in_place_leaves_the_tree_for_a_second_attempt() {
        let v = read(r#"{"eye": [0, 0, 5], "width": "wide"}"#).unwrap();
        let e = typed::<CameraDesc>(&v).unwrap_err();
        assert_eq!(e.path().to_string(), "width");
        let again = typed::<CameraDesc>(&v).unwrap_err();
        assert_eq!(again.to_string(), e.to_string());
    }

    #[test]
    fn a_number_beyond_f64_is_named_by_its_path() {
        let e = read(r#"{"scene": {"objects": [{"radius": 1e400}]}}"#).unwrap_err();
        assert_eq!(e.path, "scene.objects[0].radius");
        assert!(e.message.contains("finite"), "{e}");
    }

    #[test]
    fn trailing_text_is_malformed() {
        let e = read(r#"{"a": 1} x"#).unwrap_err();
        assert_eq!(e.kind, crate::scene::SceneErrorKind::Syntax);
    }

    #[test]
    fn a_struct_must_be_an_object_not_an_array_of_its_fields() {
        let v = read(r#"[[0, 0, 5], [0, 0, 0], [0, 1, 0], 45, 8, 6]"#).unwrap();
        let e = typed::<CameraDesc>(&v).unwrap_err();
        assert!(e.inner().to_string().contains("must be an object"), "{e}");
        let v = read(r#"{"eye": [0, 0, 5], "width": 8}"#).unwrap();
        let c: CameraDesc = typed(&v).unwrap();
        assert_eq!((c.eye, c.width), ([0.0, 0.0, 5.0], 8));
    }

    #[test]
    fn packed_triples_read_back_as_the_numbers_they_were() {
        let text = r#"[[1, -2, 3.5], [9007199254740992, -9007199254740992, 0.1], [1e300, 0, 2]]"#;
        let v = read(text).unwrap();
        assert!(matches!(v, Json::Triples(_)));
        let want: Value = serde_json::from_str(text).unwrap();
        assert_eq!(Value::from(v), want);
        // Beyond 2^53 an integer is not packed (it would not come back exactly).
        let v = read("[[9007199254740993, 0, 0]]").unwrap();
        assert!(matches!(v, Json::Array(_)));
        // A non-triple after triples unpacks them, in order.
        let text = r#"[[1, 2, 3], [4, 5, 6], [7, 8], "x", [1, 2, 3]]"#;
        let want: Value = serde_json::from_str(text).unwrap();
        assert_eq!(Value::from(read(text).unwrap()), want);
        assert_eq!(Value::from(read("[]").unwrap()), Value::Array(vec![]));
    }

    #[test]
    fn packed_integers_stay_integers_and_errors_keep_their_path() {
        let ok: Vec<[u32; 3]> = typed(&read("[[0, 1, 2], [3, 4, 5]]").unwrap()).unwrap();
        assert_eq!(ok, [[0, 1, 2], [3, 4, 5]]);
        let f: Vec<[f64; 3]> = typed(&read("[[0, 1, 2.5]]").unwrap()).unwrap();
        assert_eq!(f, [[0.0, 1.0, 2.5]]);
        for (text, at) in [
            ("[[0, 1, 2], [3, 4.0, 5]]", "[1][1]"),
            ("[[0, 1, -2]]", "[0][2]"),
        ] {
            let e = typed::<Vec<[u32; 3]>>(&read(text).unwrap()).unwrap_err();
            assert_eq!(e.path().to_string(), at, "{text}: {e}");
        }
        let e = typed::<Vec<[f64; 2]>>(&read("[[0, 1, 2]]").unwrap()).unwrap_err();
        assert_eq!(e.path().to_string(), "[0]");
    }

    #[test]
    fn arrays_keep_their_length_checks() {
        let v = read(r#"{"eye": [0, 0, 5, 1]}"#).unwrap();
        let e = typed::<CameraDesc>(&v).unwrap_err();
        assert_eq!(e.path().to_string(), "eye");
        let v = read(r#"{"eye": [0, 0]}"#).unwrap();
        assert!(typed::<CameraDesc>(&v).is_err());
    }
}
