//! The shape of a JSON document ([`super::detect`]'s answer) read without building the document:
//! serde_json checks the whole text (the same syntax errors at the same places as a full
//! parse), but only the top-level keys and the first list item's keys are kept. A merged
//! network of a million units as a `serde_json::Value` would take several times the file's
//! size in memory just to be told it is a subgraph.

use super::{SUBGRAPH_FORMAT, Shape};
use serde::de::{Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};
use std::fmt;

/// What a document's top level says about its shape.
pub struct Probe(pub Option<Shape>);

impl<'de> Deserialize<'de> for Probe {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Probe, D::Error> {
        deserializer.deserialize_any(TopLevel)
    }
}

struct TopLevel;

impl<'de> Visitor<'de> for TopLevel {
    type Value = Probe;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("any JSON value")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Probe, A::Error> {
        // As `Value` keeps it: the last `format` wins.
        let mut format: Option<bool> = None;
        let mut foon_api = false;
        while let Some(key) = map.next_key::<std::borrow::Cow<'de, str>>()? {
            match key.as_ref() {
                "format" => format = Some(map.next_value::<Word>()?.0),
                "functional_units" => {
                    foon_api = true;
                    map.next_value::<Skip>()?;
                }
                _ => {
                    map.next_value::<Skip>()?;
                }
            }
        }
        Ok(Probe(if format == Some(true) {
            Some(Shape::Subgraph)
        } else if foon_api {
            Some(Shape::FoonApi)
        } else {
            None
        }))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Probe, A::Error> {
        let shape = match seq.next_element::<FirstItem>()? {
            None => Some(Shape::Objects),
            Some(FirstItem(shape)) => shape,
        };
        while seq.next_element::<Skip>()?.is_some() {}
        Ok(Probe(shape))
    }

    fn visit_bool<E>(self, _: bool) -> Result<Probe, E> {
        Ok(Probe(None))
    }
    fn visit_i64<E>(self, _: i64) -> Result<Probe, E> {
        Ok(Probe(None))
    }
    fn visit_u64<E>(self, _: u64) -> Result<Probe, E> {
        Ok(Probe(None))
    }
    fn visit_f64<E>(self, _: f64) -> Result<Probe, E> {
        Ok(Probe(None))
    }
    fn visit_str<E>(self, _: &str) -> Result<Probe, E> {
        Ok(Probe(None))
    }
    fn visit_unit<E>(self) -> Result<Probe, E> {
        Ok(Probe(None))
    }
}

/// Any value, read and dropped. Unlike `serde::de::IgnoredAny` (which serde_json skips without
/// its nesting limit), it nests through `deserialize_any`, so a document nested too deeply is
/// refused with the error a full parse gives.
struct Skip;

impl<'de> Deserialize<'de> for Skip {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Skip, D::Error> {
        struct Any;
        impl<'de> Visitor<'de> for Any {
            type Value = Skip;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("any JSON value")
            }
            fn visit_bool<E>(self, _: bool) -> Result<Skip, E> {
                Ok(Skip)
            }
            fn visit_i64<E>(self, _: i64) -> Result<Skip, E> {
                Ok(Skip)
            }
            fn visit_u64<E>(self, _: u64) -> Result<Skip, E> {
                Ok(Skip)
            }
            fn visit_f64<E>(self, _: f64) -> Result<Skip, E> {
                Ok(Skip)
            }
            fn visit_str<E>(self, _: &str) -> Result<Skip, E> {
                Ok(Skip)
            }
            fn visit_unit<E>(self) -> Result<Skip, E> {
                Ok(Skip)
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Skip, A::Error> {
                while map.next_entry::<Skip, Skip>()?.is_some() {}
                Ok(Skip)
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Skip, A::Error> {
                while seq.next_element::<Skip>()?.is_some() {}
                Ok(Skip)
            }
        }
        deserializer.deserialize_any(Any)
    }
}

/// Whether a value is the string [`SUBGRAPH_FORMAT`] (any other value is read and dropped).
struct Word(bool);

impl<'de> Deserialize<'de> for Word {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Word, D::Error> {
        struct IsFormat;
        impl<'de> Visitor<'de> for IsFormat {
            type Value = Word;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("any JSON value")
            }
            fn visit_str<E>(self, s: &str) -> Result<Word, E> {
                Ok(Word(s == SUBGRAPH_FORMAT))
            }
            fn visit_bool<E>(self, _: bool) -> Result<Word, E> {
                Ok(Word(false))
            }
            fn visit_i64<E>(self, _: i64) -> Result<Word, E> {
                Ok(Word(false))
            }
            fn visit_u64<E>(self, _: u64) -> Result<Word, E> {
                Ok(Word(false))
            }
            fn visit_f64<E>(self, _: f64) -> Result<Word, E> {
                Ok(Word(false))
            }
            fn visit_unit<E>(self) -> Result<Word, E> {
                Ok(Word(false))
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Word, A::Error> {
                while map.next_entry::<Skip, Skip>()?.is_some() {}
                Ok(Word(false))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Word, A::Error> {
                while seq.next_element::<Skip>()?.is_some() {}
                Ok(Word(false))
            }
        }
        deserializer.deserialize_any(IsFormat)
    }
}

/// The shape a list's first item makes it: a public subgraph list, a kitchen or goal list, or
/// none.
struct FirstItem(Option<Shape>);

impl<'de> Deserialize<'de> for FirstItem {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<FirstItem, D::Error> {
        struct Item;
        impl<'de> Visitor<'de> for Item {
            type Value = FirstItem;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("any JSON value")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<FirstItem, A::Error> {
                let (mut public, mut labelled) = (false, false);
                while let Some(key) = map.next_key::<std::borrow::Cow<'de, str>>()? {
                    match key.as_ref() {
                        "input_nodes" | "motion_node" => public = true,
                        "label" => labelled = true,
                        _ => {}
                    }
                    map.next_value::<Skip>()?;
                }
                Ok(FirstItem(if public {
                    Some(Shape::PublicList)
                } else if labelled {
                    Some(Shape::Objects)
                } else {
                    None
                }))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<FirstItem, A::Error> {
                while seq.next_element::<Skip>()?.is_some() {}
                Ok(FirstItem(None))
            }
            fn visit_bool<E>(self, _: bool) -> Result<FirstItem, E> {
                Ok(FirstItem(None))
            }
            fn visit_i64<E>(self, _: i64) -> Result<FirstItem, E> {
                Ok(FirstItem(None))
            }
            fn visit_u64<E>(self, _: u64) -> Result<FirstItem, E> {
                Ok(FirstItem(None))
            }
            fn visit_f64<E>(self, _: f64) -> Result<FirstItem, E> {
                Ok(FirstItem(None))
            }
            fn visit_str<E>(self, _: &str) -> Result<FirstItem, E> {
                Ok(FirstItem(None))
            }
            fn visit_unit<E>(self) -> Result<FirstItem, E> {
                Ok(FirstItem(None))
            }
        }
        deserializer.deserialize_any(Item)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The probe and `detect` over a full `Value` agree, and so do their errors.
    #[test]
    fn agrees_with_detect_on_a_value() {
        let cases = [
            r#"{"format": "foon-subgraph", "version": 1, "units": []}"#,
            r#"{"format": "foon-subgraph", "format": "other", "units": []}"#,
            r#"{"format": "other", "format": "foon-subgraph"}"#,
            r#"{"format": ["foon-subgraph"]}"#,
            r#"{"functional_units": []}"#,
            r#"{"format": 3, "functional_units": {"a": [1, 2]}}"#,
            r#"{"recipe": "pancakes"}"#,
            r#"[]"#,
            r#"[{"input_nodes": [], "motion_node": "x"}]"#,
            r#"[{"motion_node": "x"}, 3]"#,
            r#"[{"label": "egg", "states": []}, {"x": 1}]"#,
            r#"[{"x": 1}, {"label": "egg"}]"#,
            r#"[[1], {"label": "egg"}]"#,
            r#"["egg"]"#,
            r#""text""#,
            r#"3.5"#,
            r#"null"#,
            r#"true"#,
            r#"{"a": {"b": [{"c": null}]}, "format": "foon-subgraph"}"#,
            // Broken documents: the same error at the same place.
            r#"{"format": "foon-subgraph",}"#,
            r#"[{"label": "egg",}]"#,
            r#"[1, 2"#,
            r#"{"a": "\x"}"#,
            r#"{"a": 1} x"#,
            "",
        ];
        for text in cases {
            let value: Result<serde_json::Value, _> = serde_json::from_str(text);
            let probe: Result<Probe, _> = serde_json::from_str(text);
            match (value, probe) {
                (Ok(value), Ok(probe)) => {
                    assert_eq!(super::super::detect(&value), probe.0, "{text}");
                }
                (Err(a), Err(b)) => assert_eq!(
                    (a.line(), a.column(), a.to_string()),
                    (b.line(), b.column(), b.to_string()),
                    "{text}"
                ),
                (a, b) => panic!("{text}: {:?} / {:?}", a.is_ok(), b.is_ok()),
            }
        }
        // Nested too deep for serde_json's limit: both refuse it alike.
        let deep = "[".repeat(200) + &"]".repeat(200);
        let a = serde_json::from_str::<serde_json::Value>(&deep).unwrap_err();
        let b = serde_json::from_str::<Probe>(&deep)
            .map(|_| ())
            .unwrap_err();
        assert_eq!(a.to_string(), b.to_string());
    }
}
