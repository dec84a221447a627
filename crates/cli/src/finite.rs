//! The check that no non-finite number reaches a JSON output: `serde_json` writes NaN and
//! infinities as `null`, silently, so every value is walked once before it is written.
//!
//! [`check_finite`] serializes the value into a serializer that keeps only the path of the
//! field being written (`optimisation.front[3].f[1]`) and stops at the first `f32`/`f64` that
//! is not finite. One exception, documented where it is written: a setting whose infinity means
//! "no limit" ([`NO_LIMIT_FIELDS`]), which JSON writes as `null`.

use std::fmt::{self, Write as _};

use serde::ser::{self, Serialize};

/// Fields where `+inf` is a documented value ("no limit"), written `null`.
pub(crate) const NO_LIMIT_FIELDS: &[&str] = &["max_compliance_factor"];

/// `Ok` if every number of `value` is finite; else the path of the first that is not.
pub(crate) fn check_finite<T: Serialize + ?Sized>(value: &T) -> Result<(), String> {
    let mut checker = Checker { path: Vec::new() };
    match value.serialize(&mut checker) {
        Ok(()) => Ok(()),
        Err(Found(path)) => Err(path),
    }
}

/// The path of the first non-finite number.
#[derive(Debug)]
struct Found(String);

impl fmt::Display for Found {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Found {}

impl ser::Error for Found {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        Self(msg.to_string())
    }
}

/// One step of a path: a field name or an index.
enum Step {
    Field(String),
    Index(usize),
}

struct Checker {
    path: Vec<Step>,
}

impl Checker {
    fn path_text(&self) -> String {
        let mut s = String::new();
        for step in &self.path {
            match step {
                Step::Field(name) => {
                    if !s.is_empty() {
                        s.push('.');
                    }
                    s.push_str(name);
                }
                Step::Index(i) => {
                    // Writing into a String cannot fail.
                    let _ = write!(s, "[{i}]");
                }
            }
        }
        if s.is_empty() {
            "the value".to_owned()
        } else {
            s
        }
    }

    fn number(&self, v: f64) -> Result<(), Found> {
        if v.is_finite() {
            return Ok(());
        }
        let no_limit = v == f64::INFINITY
            && matches!(self.path.last(), Some(Step::Field(n)) if NO_LIMIT_FIELDS.contains(&n.as_str()));
        if no_limit {
            Ok(())
        } else {
            Err(Found(self.path_text()))
        }
    }

    fn nested<T: Serialize + ?Sized>(&mut self, step: Step, value: &T) -> Result<(), Found> {
        self.path.push(step);
        let r = value.serialize(&mut *self);
        self.path.pop();
        r
    }
}

/// A compound value being walked: the checker and the next index.
struct Compound<'a> {
    checker: &'a mut Checker,
    index: usize,
    key: Option<String>,
}

impl<'a> ser::Serializer for &'a mut Checker {
    type Ok = ();
    type Error = Found;
    type SerializeSeq = Compound<'a>;
    type SerializeTuple = Compound<'a>;
    type SerializeTupleStruct = Compound<'a>;
    type SerializeTupleVariant = Compound<'a>;
    type SerializeMap = Compound<'a>;
    type SerializeStruct = Compound<'a>;
    type SerializeStructVariant = Compound<'a>;

    fn serialize_bool(self, _: bool) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_i8(self, _: i8) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_i16(self, _: i16) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_i32(self, _: i32) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_i64(self, _: i64) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_u8(self, _: u8) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_u16(self, _: u16) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_u32(self, _: u32) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_u64(self, _: u64) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_f32(self, v: f32) -> Result<(), Found> {
        self.number(f64::from(v))
    }
    fn serialize_f64(self, v: f64) -> Result<(), Found> {
        self.number(v)
    }
    fn serialize_char(self, _: char) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_str(self, _: &str) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_bytes(self, _: &[u8]) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_none(self) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_some<T: Serialize + ?Sized>(self, value: &T) -> Result<(), Found> {
        value.serialize(self)
    }
    fn serialize_unit(self) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_unit_variant(self, _: &'static str, _: u32, _: &'static str) -> Result<(), Found> {
        Ok(())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        value: &T,
    ) -> Result<(), Found> {
        value.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        value: &T,
    ) -> Result<(), Found> {
        self.nested(Step::Field(variant.to_owned()), value)
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Compound<'a>, Found> {
        Ok(self.compound())
    }
    fn serialize_tuple(self, _: usize) -> Result<Compound<'a>, Found> {
        Ok(self.compound())
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Compound<'a>, Found> {
        Ok(self.compound())
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Compound<'a>, Found> {
        Ok(self.compound())
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Compound<'a>, Found> {
        Ok(self.compound())
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Compound<'a>, Found> {
        Ok(self.compound())
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Compound<'a>, Found> {
        Ok(self.compound())
    }
}

impl Checker {
    fn compound(&mut self) -> Compound<'_> {
        Compound {
            checker: self,
            index: 0,
            key: None,
        }
    }
}

impl Compound<'_> {
    fn element<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Found> {
        let i = self.index;
        self.index += 1;
        self.checker.nested(Step::Index(i), value)
    }

    fn field<T: Serialize + ?Sized>(&mut self, name: &str, value: &T) -> Result<(), Found> {
        self.checker.nested(Step::Field(name.to_owned()), value)
    }
}

macro_rules! sequence_like {
    ($($trait:ident :: $method:ident),*) => {$(
        impl ser::$trait for Compound<'_> {
            type Ok = ();
            type Error = Found;
            fn $method<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Found> {
                self.element(value)
            }
            fn end(self) -> Result<(), Found> {
                Ok(())
            }
        }
    )*};
}

sequence_like!(
    SerializeSeq::serialize_element,
    SerializeTuple::serialize_element,
    SerializeTupleStruct::serialize_field,
    SerializeTupleVariant::serialize_field
);

macro_rules! struct_like {
    ($($trait:ident),*) => {$(
        impl ser::$trait for Compound<'_> {
            type Ok = ();
            type Error = Found;
            fn serialize_field<T: Serialize + ?Sized>(
                &mut self,
                name: &'static str,
                value: &T,
            ) -> Result<(), Found> {
                self.field(name, value)
            }
            fn end(self) -> Result<(), Found> {
                Ok(())
            }
        }
    )*};
}

struct_like!(SerializeStruct, SerializeStructVariant);

impl ser::SerializeMap for Compound<'_> {
    type Ok = ();
    type Error = Found;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, key: &T) -> Result<(), Found> {
        // A map key is shown as its JSON text (a string key without its quotes).
        let text = serde_json::to_string(key).unwrap_or_default();
        self.key = Some(text.trim_matches('"').to_owned());
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Found> {
        let name = self.key.take().unwrap_or_default();
        self.field(&name, value)
    }
    fn end(self) -> Result<(), Found> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::check_finite;
    use serde::Serialize;

    #[derive(Serialize)]
    struct Inner {
        f: [f64; 2],
        max_compliance_factor: f64,
    }

    #[derive(Serialize)]
    struct Outer {
        name: &'static str,
        front: Vec<Inner>,
        map: std::collections::BTreeMap<String, f64>,
    }

    #[test]
    fn the_first_non_finite_number_is_found_by_its_path() {
        let ok = |f1: f64| Inner {
            f: [0.5, f1],
            max_compliance_factor: f64::INFINITY,
        };
        let mut v = Outer {
            name: "x",
            front: vec![ok(1.0), ok(2.0)],
            map: [("a".to_owned(), 1.0)].into_iter().collect(),
        };
        assert_eq!(check_finite(&v), Ok(()));
        v.front[1].f[1] = f64::NAN;
        assert_eq!(check_finite(&v).unwrap_err(), "front[1].f[1]");
        v.front[1].f[1] = 3.0;
        v.front[0].max_compliance_factor = f64::NEG_INFINITY;
        assert_eq!(
            check_finite(&v).unwrap_err(),
            "front[0].max_compliance_factor"
        );
        v.front[0].max_compliance_factor = 2.0;
        v.map.insert("b".to_owned(), f64::INFINITY);
        assert_eq!(check_finite(&v).unwrap_err(), "map.b");
        assert_eq!(check_finite(&f64::NAN).unwrap_err(), "the value");
    }
}
