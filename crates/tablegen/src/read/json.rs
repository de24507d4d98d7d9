//! The one-line JSON of the reading commands: serde_json with `", "` and `": "` between
//! items and numbers in Rust's shortest round-trip form (`{:?}`: `2.0`, `1e-7`), the
//! layout `interp --format json` has always printed; NaN and infinities as `null`
//! (serde_json's rule for non-finite numbers).

use serde::Serialize;
use serde_json::ser::Formatter;
use std::io;

/// A compact formatter with a space after each `,` and `:`.
struct OneLine;

impl Formatter for OneLine {
    fn begin_array_value<W: ?Sized + io::Write>(
        &mut self,
        w: &mut W,
        first: bool,
    ) -> io::Result<()> {
        if first {
            Ok(())
        } else {
            w.write_all(b", ")
        }
    }
    fn begin_object_key<W: ?Sized + io::Write>(
        &mut self,
        w: &mut W,
        first: bool,
    ) -> io::Result<()> {
        if first {
            Ok(())
        } else {
            w.write_all(b", ")
        }
    }
    fn begin_object_value<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        w.write_all(b": ")
    }
    /// Finite values only: serde_json writes `null` for the others itself.
    fn write_f64<W: ?Sized + io::Write>(&mut self, w: &mut W, value: f64) -> io::Result<()> {
        write!(w, "{value:?}")
    }
}

/// `value` as one line of JSON (no trailing newline).
pub fn to_line<T: Serialize>(value: &T) -> String {
    let mut out = Vec::new();
    let mut ser = serde_json::Serializer::with_formatter(&mut out, OneLine);
    // Serializing plain structs of numbers and strings into memory cannot fail.
    let _ = value.serialize(&mut ser);
    String::from_utf8(out).unwrap_or_default()
}

/// Serialize `(name, value)` pairs as a JSON object in their order.
pub fn ordered<S, T>(pairs: &[(String, T)], s: S) -> Result<S::Ok, S::Error>
where
    S: serde::Serializer,
    T: Serialize,
{
    use serde::ser::SerializeMap;
    let mut map = s.serialize_map(Some(pairs.len()))?;
    for (k, v) in pairs {
        map.serialize_entry(k, v)?;
    }
    map.end()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Serialize)]
    struct T {
        a: f64,
        b: Vec<String>,
        #[serde(serialize_with = "ordered")]
        c: Vec<(String, f64)>,
        d: Option<f64>,
    }

    #[test]
    fn one_line_layout_and_non_finite_numbers() {
        let t = T {
            a: f64::NAN,
            b: vec!["x\"y".into(), "z".into()],
            c: vec![("z".into(), 0.5), ("a".into(), f64::INFINITY)],
            d: None,
        };
        assert_eq!(
            to_line(&t),
            r#"{"a": null, "b": ["x\"y", "z"], "c": {"z": 0.5, "a": null}, "d": null}"#
        );
        for x in [
            2.0,
            1e-7,
            1e-5,
            123456.0,
            1e15,
            1e16,
            1.5e300,
            -0.0,
            0.1 + 0.2,
        ] {
            assert_eq!(to_line(&x), format!("{x:?}"));
        }
    }
}
