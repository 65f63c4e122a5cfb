//! The check that a report holds no figure that does not exist: every key of railride's JSON
//! holds a value, and serde writes a NaN or an infinity as `null`, so a non-finite number or a
//! `null` anywhere in a report is refused, naming where (`.outputs.body_vertical.psd[17]`).
//!
//! The check is a serde serializer that reads the report without writing anything: it visits
//! every number once and builds the path only of a failure (a map's keys, names, are kept as it
//! goes), so that a report of thousands of spectral values is checked in a fraction of the time
//! its JSON takes to write.

use std::fmt;

use serde::ser::{self, Serialize};

/// Where the report holds no finite value, as a JSON path.
#[derive(Debug)]
pub struct NotFinite {
    /// The path's segments, leaf first (each failing level adds its own on the way out).
    segments: Vec<Segment>,
    /// The serialisation's own error, where the report could not be read at all.
    other: Option<String>,
}

#[derive(Debug)]
enum Segment {
    Key(String),
    Index(usize),
}

impl NotFinite {
    /// The path, `.a.b[3]`, or `.` for the report itself.
    pub fn path(&self) -> String {
        if self.segments.is_empty() {
            return ".".to_string();
        }
        self.segments
            .iter()
            .rev()
            .map(|s| match s {
                Segment::Key(k) => format!(".{k}"),
                Segment::Index(i) => format!("[{i}]"),
            })
            .collect()
    }

    fn within(mut self, segment: Segment) -> NotFinite {
        self.segments.push(segment);
        self
    }
}

impl fmt::Display for NotFinite {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.other {
            Some(why) => write!(
                f,
                "no value that can be written at `{}`: {why}",
                self.path()
            ),
            None => write!(f, "no finite value at `{}`", self.path()),
        }
    }
}

impl std::error::Error for NotFinite {}

impl ser::Error for NotFinite {
    fn custom<T: fmt::Display>(why: T) -> NotFinite {
        NotFinite {
            segments: Vec::new(),
            other: Some(why.to_string()),
        }
    }
}

/// `Ok` when every number of `value` is finite and nothing in it serialises as `null`.
pub fn check(value: &impl Serialize) -> Result<(), NotFinite> {
    value.serialize(Check)
}

/// The checking serializer.
struct Check;

fn null() -> Result<(), NotFinite> {
    Err(NotFinite {
        segments: Vec::new(),
        other: None,
    })
}

fn number(v: f64) -> Result<(), NotFinite> {
    if v.is_finite() { Ok(()) } else { null() }
}

/// A sequence or a tuple: each element checked under its index.
struct Elements(usize);

impl Elements {
    fn element<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), NotFinite> {
        let index = self.0;
        self.0 += 1;
        value
            .serialize(Check)
            .map_err(|e| e.within(Segment::Index(index)))
    }
}

/// A map or a struct: each value checked under its key; a map's last key kept as text.
struct Fields {
    key: String,
}

impl Fields {
    fn field<T: Serialize + ?Sized>(&mut self, key: &str, value: &T) -> Result<(), NotFinite> {
        value
            .serialize(Check)
            .map_err(|e| e.within(Segment::Key(key.to_string())))
    }
}

impl ser::Serializer for Check {
    type Ok = ();
    type Error = NotFinite;
    type SerializeSeq = Elements;
    type SerializeTuple = Elements;
    type SerializeTupleStruct = Elements;
    type SerializeTupleVariant = Elements;
    type SerializeMap = Fields;
    type SerializeStruct = Fields;
    type SerializeStructVariant = Fields;

    fn serialize_bool(self, _: bool) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_i8(self, _: i8) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_i16(self, _: i16) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_i32(self, _: i32) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_i64(self, _: i64) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_u8(self, _: u8) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_u16(self, _: u16) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_u32(self, _: u32) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_u64(self, _: u64) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_f32(self, v: f32) -> Result<(), NotFinite> {
        number(f64::from(v))
    }
    fn serialize_f64(self, v: f64) -> Result<(), NotFinite> {
        number(v)
    }
    fn serialize_char(self, _: char) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_str(self, _: &str) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_bytes(self, _: &[u8]) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_none(self) -> Result<(), NotFinite> {
        null()
    }
    fn serialize_some<T: Serialize + ?Sized>(self, value: &T) -> Result<(), NotFinite> {
        value.serialize(Check)
    }
    fn serialize_unit(self) -> Result<(), NotFinite> {
        null()
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<(), NotFinite> {
        null()
    }
    fn serialize_unit_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
    ) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        value: &T,
    ) -> Result<(), NotFinite> {
        value.serialize(Check)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        value: &T,
    ) -> Result<(), NotFinite> {
        value
            .serialize(Check)
            .map_err(|e| e.within(Segment::Key(variant.to_string())))
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Elements, NotFinite> {
        Ok(Elements(0))
    }
    fn serialize_tuple(self, _: usize) -> Result<Elements, NotFinite> {
        Ok(Elements(0))
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Elements, NotFinite> {
        Ok(Elements(0))
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Elements, NotFinite> {
        Ok(Elements(0))
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Fields, NotFinite> {
        Ok(Fields { key: String::new() })
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Fields, NotFinite> {
        Ok(Fields { key: String::new() })
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Fields, NotFinite> {
        Ok(Fields { key: String::new() })
    }
}

/// The four sequence-like states of serde, which all check their elements in order.
macro_rules! elements {
    ($($state:ident :: $method:ident),*) => {$(
        impl ser::$state for Elements {
            type Ok = ();
            type Error = NotFinite;
            fn $method<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), NotFinite> {
                self.element(value)
            }
            fn end(self) -> Result<(), NotFinite> {
                Ok(())
            }
        }
    )*};
}

elements!(
    SerializeSeq::serialize_element,
    SerializeTuple::serialize_element,
    SerializeTupleStruct::serialize_field,
    SerializeTupleVariant::serialize_field
);

impl ser::SerializeMap for Fields {
    type Ok = ();
    type Error = NotFinite;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, key: &T) -> Result<(), NotFinite> {
        // A key is text (railride's maps are keyed by names); its JSON is written only to name
        // a failure, so it is kept as its JSON text without the quotes.
        self.key = serde_json::to_string(key)
            .map(|k| k.trim_matches('"').to_string())
            .unwrap_or_default();
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), NotFinite> {
        let key = std::mem::take(&mut self.key);
        self.field(&key, value)
    }
    fn end(self) -> Result<(), NotFinite> {
        Ok(())
    }
}

impl ser::SerializeStruct for Fields {
    type Ok = ();
    type Error = NotFinite;
    fn serialize_field<T: Serialize + ?Sized>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), NotFinite> {
        self.field(key, value)
    }
    fn end(self) -> Result<(), NotFinite> {
        Ok(())
    }
}

impl ser::SerializeStructVariant for Fields {
    type Ok = ();
    type Error = NotFinite;
    fn serialize_field<T: Serialize + ?Sized>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), NotFinite> {
        self.field(key, value)
    }
    fn end(self) -> Result<(), NotFinite> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeMap;

    #[derive(serde::Serialize)]
    struct Figures {
        rms: f64,
        bands: Vec<f64>,
        #[serde(skip_serializing_if = "Option::is_none")]
        absent: Option<f64>,
        outputs: BTreeMap<String, Vec<f64>>,
    }

    fn figures() -> Figures {
        Figures {
            rms: 0.25,
            bands: vec![0.1, 0.2],
            absent: None,
            outputs: [("body".to_string(), vec![1.0, 2.0])].into(),
        }
    }

    #[test]
    fn a_report_of_finite_figures_passes() {
        assert!(super::check(&figures()).is_ok());
    }

    #[test]
    fn a_figure_that_does_not_exist_is_refused_naming_it() {
        let mut inf = figures();
        inf.bands[1] = f64::INFINITY;
        assert_eq!(super::check(&inf).unwrap_err().path(), ".bands[1]");
        let mut nan = figures();
        nan.outputs.insert("pivot".into(), vec![0.0, 1.0, f64::NAN]);
        assert_eq!(super::check(&nan).unwrap_err().path(), ".outputs.pivot[2]");
        // A `null` that serde would write: an option that is not skipped.
        #[derive(serde::Serialize)]
        struct Null {
            value: Option<f64>,
        }
        assert_eq!(
            super::check(&Null { value: None }).unwrap_err().path(),
            ".value"
        );
        assert_eq!(super::check(&f64::NAN).unwrap_err().path(), ".");
    }
}
