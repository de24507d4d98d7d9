//! Opening a table for reading, and the errors of the reading commands.

use std::collections::BTreeMap;
use std::path::Path;

use crate::interp::{GridTable, InterpError, Source, ECCENTRICITY, SOMMERFELD};
use crate::io;
use crate::ross::RossError;
use crate::table::Table;

/// Everything that can go wrong while reading a table.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    #[error(transparent)]
    Interp(#[from] InterpError),
    #[error(transparent)]
    Ross(#[from] RossError),
    /// A request that cannot be answered (conflicting options, ...).
    #[error("{0}")]
    Request(String),
}

/// The name of a [`Source`] in messages and JSON: `HDF5`, `CSV`, `memory`.
pub fn source_name(s: Source) -> &'static str {
    match s {
        Source::Hdf5 => "HDF5",
        Source::Csv => "CSV",
        Source::Memory => "memory",
    }
}

/// Open a table (.h5 or .csv). `point_axis` (`sommerfeld` or `eccentricity`) picks a CSV
/// file's point axis, and reads any table over it when it is a quantity of the table.
pub fn open(path: &Path, point_axis: Option<&str>) -> Result<GridTable, ReadError> {
    if let Some(a) = point_axis {
        if a != SOMMERFELD && a != ECCENTRICITY {
            return Err(ReadError::Request(format!(
                "--point-axis must be {SOMMERFELD} or {ECCENTRICITY}, got {a:?}"
            )));
        }
    }
    let is_csv = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("csv"));
    let table = if is_csv && point_axis.is_some() {
        let flat = io::read_csv(path).map_err(InterpError::from)?;
        let name = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        GridTable::from_flat(&flat, &name, point_axis)
            .map_err(|e| ReadError::Request(format!("cannot read {}: {e}", path.display())))?
    } else {
        GridTable::open(path)?
    };
    match point_axis {
        Some(a) if table.axis(a).is_none() => Ok(reread_over(&table, a)?),
        _ => Ok(table),
    }
}

/// The table read over `axis` (`sommerfeld` or `eccentricity`, a quantity of it) instead
/// of its other point axis.
pub fn reread_over(table: &GridTable, axis: &str) -> Result<GridTable, InterpError> {
    let from = if axis == SOMMERFELD {
        ECCENTRICITY
    } else {
        SOMMERFELD
    };
    table.reaxis(from, axis)
}

/// The failed points of a table by reason (status), with their counts.
pub fn failure_reasons(t: &Table) -> BTreeMap<&str, usize> {
    let mut reasons: BTreeMap<&str, usize> = BTreeMap::new();
    for s in t.status.iter().filter(|s| crate::table::is_failure(s)) {
        *reasons.entry(s.as_str()).or_insert(0) += 1;
    }
    reasons
}
