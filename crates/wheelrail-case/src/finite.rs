//! Every number of a result is finite: the check all results pass before
//! they are printed, written or handed to Python.

use anyhow::{bail, Result};

/// The environment variable that makes [`non_finite`] take the first
/// number of every result for a NaN (for tests; docs/errors.md).
pub const INJECT_NON_FINITE: &str = "WHEELRAIL_INJECT_NAN";

/// The one check every result passes before it is printed or written: the
/// first number in `value` (walked as it is serialised to JSON, so every
/// field the JSON, the text summary and the CSV files are made from) that is
/// NaN or infinite, with its path (`points[3].contacts[0].fx`); `None` when
/// all are finite. An absent value is `None` (JSON `null`), never NaN:
/// serde_json would print a NaN as `null` without a word.
///
/// With [`INJECT_NON_FINITE`] set, the first number is taken for a NaN:
/// the tests check with it that every command passes its results here
/// (docs/errors.md).
pub fn non_finite<T: serde::Serialize + ?Sized>(value: &T) -> Option<(String, f64)> {
    let mut walk = walk::Walk {
        inject: std::env::var_os(INJECT_NON_FINITE).is_some(),
        ..Default::default()
    };
    match value.serialize(&mut walk) {
        Ok(()) => None,
        Err(walk::Stop::Found(path, v)) => Some((path, v)),
        // a value serde cannot walk is no number of ours
        Err(walk::Stop::Other(_)) => None,
    }
}

/// [`non_finite`] as an error naming the quantity: `what` is the result
/// (`the Hertz solution`), and the message says that nothing was written.
pub fn check_finite<T: serde::Serialize + ?Sized>(what: &str, value: &T) -> Result<()> {
    match non_finite(value) {
        None => Ok(()),
        Some((path, v)) => bail!(
            "{what}: {path} = {} is not a finite number; nothing written (an input beyond the model's range, or a defect: please report the case)",
            wheelrail_core::fmt::Sig(v)
        ),
    }
}

/// The serde walk of [`non_finite`].
mod walk {
    use serde::ser::{self, Serialize};
    use std::fmt;

    /// The path to the value being serialised.
    #[derive(Default)]
    pub struct Walk {
        pub path: Vec<String>,
        /// take the first number for a NaN ([`super::INJECT_NON_FINITE`])
        pub inject: bool,
    }

    /// Why the walk stopped.
    #[derive(Debug)]
    pub enum Stop {
        /// a non-finite number at this path
        Found(String, f64),
        /// serde's own error
        Other(String),
    }

    impl fmt::Display for Stop {
        fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            match self {
                Stop::Found(p, v) => write!(f, "{p} = {v}"),
                Stop::Other(m) => f.write_str(m),
            }
        }
    }

    impl std::error::Error for Stop {}

    impl ser::Error for Stop {
        fn custom<T: fmt::Display>(msg: T) -> Self {
            Stop::Other(msg.to_string())
        }
    }

    impl Walk {
        fn here(&self) -> String {
            let mut s = String::new();
            for part in &self.path {
                if !part.starts_with('[') && !s.is_empty() {
                    s.push('.');
                }
                s.push_str(part);
            }
            if s.is_empty() {
                "the value".into()
            } else {
                s
            }
        }
        fn number(&mut self, v: f64) -> Result<(), Stop> {
            if self.inject {
                Err(Stop::Found(self.here(), f64::NAN))
            } else if v.is_finite() {
                Ok(())
            } else {
                Err(Stop::Found(self.here(), v))
            }
        }
        fn inside<T: Serialize + ?Sized>(&mut self, part: String, value: &T) -> Result<(), Stop> {
            self.path.push(part);
            let r = value.serialize(&mut *self);
            self.path.pop();
            r
        }
    }

    /// A sequence, tuple, map or struct being walked: the index of the next
    /// element, or the key of the next map value.
    pub struct Compound<'a> {
        walk: &'a mut Walk,
        index: usize,
        key: Option<String>,
    }

    impl<'a> Compound<'a> {
        fn new(walk: &'a mut Walk) -> Self {
            Compound {
                walk,
                index: 0,
                key: None,
            }
        }
        fn element<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Stop> {
            let part = format!("[{}]", self.index);
            self.index += 1;
            self.walk.inside(part, value)
        }
    }

    /// A map key, as text (numbers of ours are never keys).
    struct Key(String);

    impl ser::Serializer for &mut Key {
        type Ok = ();
        type Error = Stop;
        type SerializeSeq = ser::Impossible<(), Stop>;
        type SerializeTuple = ser::Impossible<(), Stop>;
        type SerializeTupleStruct = ser::Impossible<(), Stop>;
        type SerializeTupleVariant = ser::Impossible<(), Stop>;
        type SerializeMap = ser::Impossible<(), Stop>;
        type SerializeStruct = ser::Impossible<(), Stop>;
        type SerializeStructVariant = ser::Impossible<(), Stop>;
        fn serialize_str(self, v: &str) -> Result<(), Stop> {
            self.0 = v.to_string();
            Ok(())
        }
        fn serialize_bool(self, v: bool) -> Result<(), Stop> {
            self.0 = v.to_string();
            Ok(())
        }
        fn serialize_i64(self, v: i64) -> Result<(), Stop> {
            self.0 = v.to_string();
            Ok(())
        }
        fn serialize_u64(self, v: u64) -> Result<(), Stop> {
            self.0 = v.to_string();
            Ok(())
        }
        fn serialize_i8(self, v: i8) -> Result<(), Stop> {
            self.serialize_i64(v.into())
        }
        fn serialize_i16(self, v: i16) -> Result<(), Stop> {
            self.serialize_i64(v.into())
        }
        fn serialize_i32(self, v: i32) -> Result<(), Stop> {
            self.serialize_i64(v.into())
        }
        fn serialize_u8(self, v: u8) -> Result<(), Stop> {
            self.serialize_u64(v.into())
        }
        fn serialize_u16(self, v: u16) -> Result<(), Stop> {
            self.serialize_u64(v.into())
        }
        fn serialize_u32(self, v: u32) -> Result<(), Stop> {
            self.serialize_u64(v.into())
        }
        fn serialize_f32(self, v: f32) -> Result<(), Stop> {
            self.0 = v.to_string();
            Ok(())
        }
        fn serialize_f64(self, v: f64) -> Result<(), Stop> {
            self.0 = v.to_string();
            Ok(())
        }
        fn serialize_char(self, v: char) -> Result<(), Stop> {
            self.0 = v.to_string();
            Ok(())
        }
        fn serialize_bytes(self, _: &[u8]) -> Result<(), Stop> {
            Ok(())
        }
        fn serialize_none(self) -> Result<(), Stop> {
            Ok(())
        }
        fn serialize_some<T: Serialize + ?Sized>(self, v: &T) -> Result<(), Stop> {
            v.serialize(self)
        }
        fn serialize_unit(self) -> Result<(), Stop> {
            Ok(())
        }
        fn serialize_unit_struct(self, _: &'static str) -> Result<(), Stop> {
            Ok(())
        }
        fn serialize_unit_variant(self, _: &'static str, _: u32, v: &'static str) -> Result<(), Stop> {
            self.serialize_str(v)
        }
        fn serialize_newtype_struct<T: Serialize + ?Sized>(self, _: &'static str, v: &T) -> Result<(), Stop> {
            v.serialize(self)
        }
        fn serialize_newtype_variant<T: Serialize + ?Sized>(
            self,
            _: &'static str,
            _: u32,
            _: &'static str,
            _: &T,
        ) -> Result<(), Stop> {
            Ok(())
        }
        fn serialize_seq(self, _: Option<usize>) -> Result<Self::SerializeSeq, Stop> {
            Err(Stop::Other("a sequence as a map key".into()))
        }
        fn serialize_tuple(self, _: usize) -> Result<Self::SerializeTuple, Stop> {
            Err(Stop::Other("a tuple as a map key".into()))
        }
        fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Self::SerializeTupleStruct, Stop> {
            Err(Stop::Other("a tuple as a map key".into()))
        }
        fn serialize_tuple_variant(
            self,
            _: &'static str,
            _: u32,
            _: &'static str,
            _: usize,
        ) -> Result<Self::SerializeTupleVariant, Stop> {
            Err(Stop::Other("a tuple as a map key".into()))
        }
        fn serialize_map(self, _: Option<usize>) -> Result<Self::SerializeMap, Stop> {
            Err(Stop::Other("a map as a map key".into()))
        }
        fn serialize_struct(self, _: &'static str, _: usize) -> Result<Self::SerializeStruct, Stop> {
            Err(Stop::Other("a struct as a map key".into()))
        }
        fn serialize_struct_variant(
            self,
            _: &'static str,
            _: u32,
            _: &'static str,
            _: usize,
        ) -> Result<Self::SerializeStructVariant, Stop> {
            Err(Stop::Other("a struct as a map key".into()))
        }
    }

    impl<'a> ser::Serializer for &'a mut Walk {
        type Ok = ();
        type Error = Stop;
        type SerializeSeq = Compound<'a>;
        type SerializeTuple = Compound<'a>;
        type SerializeTupleStruct = Compound<'a>;
        type SerializeTupleVariant = Compound<'a>;
        type SerializeMap = Compound<'a>;
        type SerializeStruct = Compound<'a>;
        type SerializeStructVariant = Compound<'a>;
        fn serialize_f64(self, v: f64) -> Result<(), Stop> {
            self.number(v)
        }
        fn serialize_f32(self, v: f32) -> Result<(), Stop> {
            self.number(v.into())
        }
        fn serialize_bool(self, _: bool) -> Result<(), Stop> {
            Ok(())
        }
        fn serialize_i8(self, _: i8) -> Result<(), Stop> {
            Ok(())
        }
        fn serialize_i16(self, _: i16) -> Result<(), Stop> {
            Ok(())
        }
        fn serialize_i32(self, _: i32) -> Result<(), Stop> {
            Ok(())
        }
        fn serialize_i64(self, _: i64) -> Result<(), Stop> {
            Ok(())
        }
        fn serialize_u8(self, _: u8) -> Result<(), Stop> {
            Ok(())
        }
        fn serialize_u16(self, _: u16) -> Result<(), Stop> {
            Ok(())
        }
        fn serialize_u32(self, _: u32) -> Result<(), Stop> {
            Ok(())
        }
        fn serialize_u64(self, _: u64) -> Result<(), Stop> {
            Ok(())
        }
        fn serialize_char(self, _: char) -> Result<(), Stop> {
            Ok(())
        }
        fn serialize_str(self, _: &str) -> Result<(), Stop> {
            Ok(())
        }
        fn serialize_bytes(self, _: &[u8]) -> Result<(), Stop> {
            Ok(())
        }
        fn serialize_none(self) -> Result<(), Stop> {
            Ok(())
        }
        fn serialize_some<T: Serialize + ?Sized>(self, v: &T) -> Result<(), Stop> {
            v.serialize(self)
        }
        fn serialize_unit(self) -> Result<(), Stop> {
            Ok(())
        }
        fn serialize_unit_struct(self, _: &'static str) -> Result<(), Stop> {
            Ok(())
        }
        fn serialize_unit_variant(self, _: &'static str, _: u32, _: &'static str) -> Result<(), Stop> {
            Ok(())
        }
        fn serialize_newtype_struct<T: Serialize + ?Sized>(self, _: &'static str, v: &T) -> Result<(), Stop> {
            v.serialize(self)
        }
        fn serialize_newtype_variant<T: Serialize + ?Sized>(
            self,
            _: &'static str,
            _: u32,
            variant: &'static str,
            v: &T,
        ) -> Result<(), Stop> {
            self.inside(variant.to_string(), v)
        }
        fn serialize_seq(self, _: Option<usize>) -> Result<Compound<'a>, Stop> {
            Ok(Compound::new(self))
        }
        fn serialize_tuple(self, _: usize) -> Result<Compound<'a>, Stop> {
            Ok(Compound::new(self))
        }
        fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Compound<'a>, Stop> {
            Ok(Compound::new(self))
        }
        fn serialize_tuple_variant(
            self,
            _: &'static str,
            _: u32,
            variant: &'static str,
            _: usize,
        ) -> Result<Compound<'a>, Stop> {
            self.path.push(variant.to_string());
            Ok(Compound::new(self))
        }
        fn serialize_map(self, _: Option<usize>) -> Result<Compound<'a>, Stop> {
            Ok(Compound::new(self))
        }
        fn serialize_struct(self, _: &'static str, _: usize) -> Result<Compound<'a>, Stop> {
            Ok(Compound::new(self))
        }
        fn serialize_struct_variant(
            self,
            _: &'static str,
            _: u32,
            variant: &'static str,
            _: usize,
        ) -> Result<Compound<'a>, Stop> {
            self.path.push(variant.to_string());
            Ok(Compound::new(self))
        }
    }

    impl ser::SerializeSeq for Compound<'_> {
        type Ok = ();
        type Error = Stop;
        fn serialize_element<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Stop> {
            self.element(v)
        }
        fn end(self) -> Result<(), Stop> {
            Ok(())
        }
    }

    impl ser::SerializeTuple for Compound<'_> {
        type Ok = ();
        type Error = Stop;
        fn serialize_element<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Stop> {
            self.element(v)
        }
        fn end(self) -> Result<(), Stop> {
            Ok(())
        }
    }

    impl ser::SerializeTupleStruct for Compound<'_> {
        type Ok = ();
        type Error = Stop;
        fn serialize_field<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Stop> {
            self.element(v)
        }
        fn end(self) -> Result<(), Stop> {
            Ok(())
        }
    }

    impl ser::SerializeTupleVariant for Compound<'_> {
        type Ok = ();
        type Error = Stop;
        fn serialize_field<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Stop> {
            self.element(v)
        }
        fn end(self) -> Result<(), Stop> {
            self.walk.path.pop();
            Ok(())
        }
    }

    impl ser::SerializeMap for Compound<'_> {
        type Ok = ();
        type Error = Stop;
        fn serialize_key<T: Serialize + ?Sized>(&mut self, k: &T) -> Result<(), Stop> {
            let mut key = Key(String::new());
            k.serialize(&mut key)?;
            self.key = Some(key.0);
            Ok(())
        }
        fn serialize_value<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Stop> {
            let key = self.key.take().unwrap_or_default();
            self.walk.inside(key, v)
        }
        fn end(self) -> Result<(), Stop> {
            Ok(())
        }
    }

    impl ser::SerializeStruct for Compound<'_> {
        type Ok = ();
        type Error = Stop;
        fn serialize_field<T: Serialize + ?Sized>(&mut self, key: &'static str, v: &T) -> Result<(), Stop> {
            self.walk.inside(key.to_string(), v)
        }
        fn end(self) -> Result<(), Stop> {
            Ok(())
        }
    }

    impl ser::SerializeStructVariant for Compound<'_> {
        type Ok = ();
        type Error = Stop;
        fn serialize_field<T: Serialize + ?Sized>(&mut self, key: &'static str, v: &T) -> Result<(), Stop> {
            self.walk.inside(key.to_string(), v)
        }
        fn end(self) -> Result<(), Stop> {
            self.walk.path.pop();
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The check finds a NaN or an infinity wherever it sits and names it
    /// by its JSON path; absent values (`None`) and finite numbers pass.
    #[test]
    fn the_boundary_check_names_a_non_finite_quantity() {
        #[derive(serde::Serialize)]
        struct Contact {
            fx: f64,
            mz: Option<f64>,
        }
        #[derive(serde::Serialize)]
        struct Point {
            speed: f64,
            contacts: Vec<Contact>,
            residuals: [f64; 2],
            by_name: std::collections::BTreeMap<String, f64>,
        }
        let good = || Point {
            speed: 20.0,
            contacts: vec![
                Contact { fx: 1.0, mz: None },
                Contact {
                    fx: -2.0,
                    mz: Some(0.5),
                },
            ],
            residuals: [0.0, 1e-300],
            by_name: [("a".to_string(), 1.0)].into_iter().collect(),
        };
        assert_eq!(non_finite(&good()), None);
        assert!(check_finite("the point", &good()).is_ok());
        let mut p = good();
        p.contacts[1].mz = Some(f64::NAN);
        let (path, v) = non_finite(&p).unwrap();
        assert_eq!(path, "contacts[1].mz");
        assert!(v.is_nan());
        let mut p = good();
        p.residuals[1] = f64::NEG_INFINITY;
        assert_eq!(non_finite(&p), Some(("residuals[1]".to_string(), f64::NEG_INFINITY)));
        let mut p = good();
        p.by_name.insert("b".into(), f64::INFINITY);
        assert_eq!(non_finite(&p), Some(("by_name.b".to_string(), f64::INFINITY)));
        let mut p = good();
        p.speed = f64::NAN;
        let e = check_finite("the point", &p).unwrap_err().to_string();
        assert!(
            e.starts_with("the point: speed = NaN is not a finite number; nothing written"),
            "{e}"
        );
        assert_eq!(non_finite(&[1.0, f64::NAN]).unwrap().0, "[1]");
        assert_eq!(non_finite(&f64::NAN).unwrap().0, "the value");
    }
}
