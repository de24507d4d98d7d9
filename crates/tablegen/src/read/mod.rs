//! Reading tables for the reading commands (`interp`, `info`, `export ross`): opening a
//! table ([`open`]), interpolating it at a point, optionally for a physical bearing
//! ([`point::interpolate`], a [`Query`] in, an [`Answer`] out), a table's failed points by
//! reason ([`failure_reasons`]), a table's identity beside its other file
//! ([`identity::identity_lines`]), and the one-line JSON of an answer ([`json::to_line`]).
//!
//! ```
//! use std::path::Path;
//! use tablegen::read::{open, interpolate, Query};
//!
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tables/golden/lund_thomsen_ld05.h5");
//! let table = open(Path::new(path), None).unwrap();
//! let mut query = Query::default();
//! query.at.push(("sommerfeld".to_string(), 0.917));
//! let answer = interpolate(table, path, &query).unwrap();
//! assert!(answer.is_node);
//! assert!(tablegen::read::json::to_line(&answer).contains("\"kxx\": {\"value\": "));
//! ```

pub mod identity;
pub mod json;
pub mod open;
pub mod point;

pub use open::{failure_reasons, open, reread_over, source_name, ReadError};

pub use point::{interpolate, Answer, BearingAnswer, Query, Valued};
