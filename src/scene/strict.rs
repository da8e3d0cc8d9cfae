//! Strict JSON for scenes. serde_json alone lets a repeated key silently replace the first
//! (a typo'd scene then renders something else), and serde's derived structs also accept an
//! array of their fields in order (`[eye, look_at, ...]` for a camera), which the contract does
//! not allow. `read` parses text into a `Value` refusing repeated keys; `typed` deserializes a
//! `Value` refusing arrays where an object is expected. Both keep the JSON path of an error
//! (through serde_path_to_error), and numbers beyond f64 are reported at their path.

use super::error::SceneError;
use super::parse::{path_error, syntax};
use serde::de::value::StringDeserializer;
use serde::de::{
    self, DeserializeOwned, DeserializeSeed, Deserializer, IntoDeserializer, MapAccess, SeqAccess,
    Visitor,
};
use serde_json::{Map, Value};
use std::fmt;

/// The message of a repeated key; `parse::path_error` turns it into the key's path.
pub(crate) const DUPLICATE_KEY: &str = "duplicate key `";

/// JSON text → `Value`, refusing repeated keys, with the path of any error.
pub(crate) fn read(json: &str) -> Result<Value, SceneError> {
    let mut de = serde_json::Deserializer::from_str(json);
    let v: StrictValue =
        serde_path_to_error::deserialize(&mut de).map_err(|e| path_error("", e))?;
    de.end().map_err(|e| syntax(&e))?;
    Ok(v.0)
}

/// `Value` → `T`, refusing an array (or anything else) where `T` has a struct.
pub(crate) fn typed<T: DeserializeOwned>(
    v: Value,
) -> Result<T, serde_path_to_error::Error<serde_json::Error>> {
    serde_path_to_error::deserialize(Strict(v))
}

pub(crate) fn json_kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

/// A `Value` whose objects had no repeated key.
struct StrictValue(Value);

impl<'de> de::Deserialize<'de> for StrictValue {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(StrictVisitor).map(StrictValue)
    }
}

struct StrictVisitor;

impl<'de> Visitor<'de> for StrictVisitor {
    type Value = Value;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("any JSON value")
    }
    fn visit_bool<E>(self, v: bool) -> Result<Value, E> {
        Ok(Value::Bool(v))
    }
    fn visit_i64<E>(self, v: i64) -> Result<Value, E> {
        Ok(Value::from(v))
    }
    fn visit_u64<E>(self, v: u64) -> Result<Value, E> {
        Ok(Value::from(v))
    }
    fn visit_f64<E>(self, v: f64) -> Result<Value, E> {
        // serde_json only hands over finite doubles (beyond range it errors itself).
        Ok(serde_json::Number::from_f64(v).map_or(Value::Null, Value::Number))
    }
    fn visit_str<E>(self, v: &str) -> Result<Value, E> {
        Ok(Value::String(v.to_owned()))
    }
    fn visit_string<E>(self, v: String) -> Result<Value, E> {
        Ok(Value::String(v))
    }
    fn visit_unit<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }
    fn visit_none<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Value, A::Error> {
        let mut out = Vec::with_capacity(seq.size_hint().unwrap_or(0).min(4096));
        while let Some(StrictValue(v)) = seq.next_element()? {
            out.push(v);
        }
        Ok(Value::Array(out))
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Value, A::Error> {
        let mut out = Map::new();
        while let Some(key) = map.next_key::<String>()? {
            if out.contains_key(&key) {
                return Err(de::Error::custom(format!("{DUPLICATE_KEY}{key}`")));
            }
            let StrictValue(v) = map.next_value()?;
            out.insert(key, v);
        }
        Ok(Value::Object(out))
    }
}

/// A deserializer over a `Value` whose structs must be JSON objects.
struct Strict(Value);

type Error = serde_json::Error;

impl<'de> Deserializer<'de> for Strict {
    type Error = Error;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Error> {
        match self.0 {
            Value::Array(items) => {
                let len = items.len();
                let mut seq = Seq(items.into_iter());
                let out = visitor.visit_seq(&mut seq)?;
                if seq.0.len() == 0 {
                    Ok(out)
                } else {
                    Err(de::Error::invalid_length(len, &"fewer elements in array"))
                }
            }
            Value::Object(map) => {
                let len = map.len();
                let mut access = Entries {
                    iter: map.into_iter(),
                    value: None,
                };
                let out = visitor.visit_map(&mut access)?;
                if access.iter.len() == 0 {
                    Ok(out)
                } else {
                    Err(de::Error::invalid_length(len, &"fewer elements in map"))
                }
            }
            scalar => scalar.deserialize_any(visitor),
        }
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        _fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, Error> {
        match self.0 {
            Value::Object(_) => self.deserialize_any(visitor),
            other => Err(de::Error::custom(format!(
                "must be an object (got {})",
                json_kind(&other)
            ))),
        }
    }

    fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Error> {
        match self.0 {
            Value::Null => visitor.visit_none(),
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
        // The scene's enums are plain strings (texture kinds).
        self.0.deserialize_enum(name, variants, visitor)
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf
        unit unit_struct seq tuple tuple_struct map identifier ignored_any
    }
}

struct Seq(std::vec::IntoIter<Value>);

impl<'de> SeqAccess<'de> for Seq {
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

struct Entries {
    iter: serde_json::map::IntoIter,
    value: Option<Value>,
}

impl<'de> MapAccess<'de> for Entries {
    type Error = Error;

    fn next_key_seed<K: DeserializeSeed<'de>>(
        &mut self,
        seed: K,
    ) -> Result<Option<K::Value>, Error> {
        let Some((k, v)) = self.iter.next() else {
            return Ok(None);
        };
        self.value = Some(v);
        let key: StringDeserializer<Error> = k.into_deserializer();
        seed.deserialize(key).map(Some)
    }

    fn next_value_seed<V: DeserializeSeed<'de>>(&mut self, seed: V) -> Result<V::Value, Error> {
        match self.value.take() {
            Some(v) => seed.deserialize(Strict(v)),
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
    use crate::scene::desc::CameraDesc;

    #[test]
    fn a_repeated_key_is_named_by_its_path() {
        let e = read(r#"{"a": {"b": [{"r": 1, "r": 2}]}}"#).unwrap_err();
        assert_eq!(e.path, "a.b[0].r");
        assert!(e.message.contains("more than once"), "{e}");
        assert!(read(r#"{"a": 1, "b": {"a": 2}}"#).is_ok());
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
        let e = typed::<CameraDesc>(v).unwrap_err();
        assert!(e.inner().to_string().contains("must be an object"), "{e}");
        let v = read(r#"{"eye": [0, 0, 5], "width": 8}"#).unwrap();
        let c: CameraDesc = typed(v).unwrap();
        assert_eq!((c.eye, c.width), ([0.0, 0.0, 5.0], 8));
    }

    #[test]
    fn arrays_keep_their_length_checks() {
        let v = read(r#"{"eye": [0, 0, 5, 1]}"#).unwrap();
        let e = typed::<CameraDesc>(v).unwrap_err();
        assert_eq!(e.path().to_string(), "eye");
        let v = read(r#"{"eye": [0, 0]}"#).unwrap();
        assert!(typed::<CameraDesc>(v).is_err());
    }
}
