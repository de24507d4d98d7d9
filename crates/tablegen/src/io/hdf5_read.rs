//! Reading HDF5 tables back: the layout is checked and the memory the table needs is
//! estimated from the datasets' shapes before any dataset is read (a small crafted file
//! can declare datasets of billions of never-written values), and the identities
//! `table_id` and `file_digest` ([`super::identity`]) are verified after.

use std::path::Path;

use ::hdf5::types::{TypeDescriptor, VarLenAscii, VarLenUnicode};
use ::hdf5::{Dataset, File, Location};

use super::identity::{file_digest, mismatch, table_id, FILE_DIGEST, TABLE_ID};
use super::{IoError, BOOKKEEPING_ATTRIBUTES, STATUS};
use crate::limits;
use crate::table::{Axis, FlatTable, Quantity, Table};

/// Read a scalar string attribute (variable-length UTF-8 or ASCII) `name` of `loc`.
fn read_str_attr(loc: &Location, owner: &str, name: &str, path: &Path) -> Result<String, IoError> {
    let what = format!("attribute {name:?} of {owner}");
    let read_err = |e: ::hdf5::Error| IoError::Read {
        path: path.to_path_buf(),
        what: what.clone(),
        detail: e.to_string(),
    };
    let attr = loc.attr(name).map_err(|_| IoError::Malformed {
        path: path.to_path_buf(),
        reason: format!("{what} is missing"),
    })?;
    let desc = attr
        .dtype()
        .and_then(|t| t.to_descriptor())
        .map_err(read_err)?;
    if !attr.is_scalar() {
        return Err(IoError::Malformed {
            path: path.to_path_buf(),
            reason: format!("{what} is not a scalar"),
        });
    }
    match desc {
        TypeDescriptor::VarLenUnicode => attr
            .read_scalar::<VarLenUnicode>()
            .map_err(read_err)
            .and_then(|s| utf8(s.as_bytes(), &what, path)),
        TypeDescriptor::VarLenAscii => attr
            .read_scalar::<VarLenAscii>()
            .map_err(read_err)
            .and_then(|s| utf8(s.as_bytes(), &what, path)),
        other => Err(IoError::Malformed {
            path: path.to_path_buf(),
            reason: format!("{what} is not a variable-length string but {other:?}"),
        }),
    }
}

/// The text of an HDF5 string, refused when it is not UTF-8 (hdf5-metno's `as_str` does
/// not check: a corrupted file would give an invalid `str`).
fn utf8(bytes: &[u8], what: &str, path: &Path) -> Result<String, IoError> {
    String::from_utf8(bytes.to_vec()).map_err(|_| IoError::Malformed {
        path: path.to_path_buf(),
        reason: format!("{what} is not valid UTF-8 text"),
    })
}

/// Split a comma-separated name list ("" is the empty list).
fn split_names(list: &str) -> Vec<String> {
    if list.is_empty() {
        Vec::new()
    } else {
        list.split(',').map(str::to_string).collect()
    }
}

/// Open dataset `name` and check its shape.
fn open_dataset(
    file: &File,
    name: &str,
    what: &str,
    shape: Option<&[usize]>,
    path: &Path,
) -> Result<Dataset, IoError> {
    let ds = file.dataset(name).map_err(|_| IoError::Malformed {
        path: path.to_path_buf(),
        reason: format!("the dataset {name:?} of {what} is missing"),
    })?;
    let got = ds.shape();
    if let Some(want) = shape {
        if got != want {
            return Err(IoError::Malformed {
                path: path.to_path_buf(),
                reason: format!(
                    "the dataset {name:?} of {what} has shape {got:?}, expected {want:?}"
                ),
            });
        }
    } else if got.len() != 1 {
        return Err(IoError::Malformed {
            path: path.to_path_buf(),
            reason: format!("the dataset {name:?} of {what} has shape {got:?}, expected 1-D"),
        });
    }
    Ok(ds)
}

fn read_f64(ds: &Dataset, name: &str, path: &Path) -> Result<Vec<f64>, IoError> {
    ds.read_raw::<f64>().map_err(|e| IoError::Read {
        path: path.to_path_buf(),
        what: format!("dataset {name:?}"),
        detail: e.to_string(),
    })
}

/// Bytes per table point beyond its `f64` values in the memory estimate: the status
/// `String` (24) and its HDF5 variable-length pointer (16), and a short text.
const STATUS_BYTES_PER_POINT: u64 = 48;

/// The datasets of a table file, opened (shapes known) but not read.
struct Opened {
    name: String,
    axes: Vec<(String, Dataset)>,
    quantities: Vec<(String, Dataset)>,
    status: Dataset,
    csv_columns: Vec<String>,
}

fn open_file(path: &Path) -> Result<File, IoError> {
    File::open(path).map_err(|e| IoError::Open {
        path: path.to_path_buf(),
        detail: e.to_string(),
    })
}

/// Open the datasets the layout attributes name and check every shape: axes 1-D,
/// quantities and status of the shape the axes make.
fn open_layout(file: &File, path: &Path) -> Result<Opened, IoError> {
    let root = "the root group";
    let name = read_str_attr(file, root, "name", path)?;
    let axis_names = split_names(&read_str_attr(file, root, "axes", path)?);
    let quantity_names = split_names(&read_str_attr(file, root, "quantities", path)?);
    let csv_columns = split_names(&read_str_attr(file, root, "csv_columns", path)?);
    let mut axes = Vec::with_capacity(axis_names.len());
    for a in axis_names {
        let ds = open_dataset(file, &a, &format!("axis {a:?}"), None, path)?;
        axes.push((a, ds));
    }
    let shape: Vec<usize> = axes.iter().map(|(_, ds)| ds.shape()[0]).collect();
    let mut quantities = Vec::with_capacity(quantity_names.len());
    for q in quantity_names {
        let ds = open_dataset(file, &q, &format!("quantity {q:?}"), Some(&shape), path)?;
        quantities.push((q, ds));
    }
    let status = open_dataset(file, STATUS, "the status", Some(&shape), path)?;
    Ok(Opened {
        name,
        axes,
        quantities,
        status,
        csv_columns,
    })
}

/// Refuse a table whose values would need more memory than [`limits`] allows: the
/// quantities and the flat columns of [`read_hdf5`] (8 bytes a value), the status, the
/// axes.
fn check_memory(t: &Opened, path: &Path) -> Result<(), IoError> {
    let points = t
        .axes
        .iter()
        .fold(1u128, |n, (_, ds)| n.saturating_mul(ds.shape()[0] as u128));
    let values = (t.quantities.len() + t.csv_columns.len()) as u64;
    let per_point = 8 * values + STATUS_BYTES_PER_POINT;
    let axis_values: u128 = t.axes.iter().map(|(_, ds)| ds.shape()[0] as u128).sum();
    let bytes = limits::times(points, per_point).saturating_add(limits::times(axis_values, 8));
    let what = format!(
        "the table {} ({points} points x {} quantities)",
        path.display(),
        t.quantities.len()
    );
    limits::check(what, bytes).map_err(|limit| IoError::TooLarge {
        path: path.to_path_buf(),
        limit,
    })
}

fn read_status(ds: &Dataset, path: &Path) -> Result<Vec<String>, IoError> {
    let status_err = |e: ::hdf5::Error| IoError::Read {
        path: path.to_path_buf(),
        what: format!("dataset {STATUS:?}"),
        detail: e.to_string(),
    };
    let is_ascii = matches!(
        ds.dtype().and_then(|t| t.to_descriptor()),
        Ok(TypeDescriptor::VarLenAscii)
    );
    let what = |i: usize| format!("the status of point {i}");
    if is_ascii {
        let raw = ds.read_raw::<VarLenAscii>().map_err(status_err)?;
        raw.iter()
            .enumerate()
            .map(|(i, s)| utf8(s.as_bytes(), &what(i), path))
            .collect()
    } else {
        let raw = ds.read_raw::<VarLenUnicode>().map_err(status_err)?;
        raw.iter()
            .enumerate()
            .map(|(i, s)| utf8(s.as_bytes(), &what(i), path))
            .collect()
    }
}

/// The root attributes that are not layout or identity, sorted by name.
fn read_attributes(file: &File, path: &Path) -> Result<Vec<(String, String)>, IoError> {
    let names = file.attr_names().map_err(|e| IoError::Read {
        path: path.to_path_buf(),
        what: "the list of root attributes".to_string(),
        detail: e.to_string(),
    })?;
    let mut attributes = Vec::new();
    for attr_name in names {
        if BOOKKEEPING_ATTRIBUTES.contains(&attr_name.as_str()) {
            continue;
        }
        let value = read_str_attr(file, "the root group", &attr_name, path)?;
        attributes.push((attr_name, value));
    }
    attributes.sort();
    Ok(attributes)
}

/// Read the opened datasets (after [`check_memory`]).
fn read_values(t: Opened, path: &Path) -> Result<Table, IoError> {
    let mut axes = Vec::with_capacity(t.axes.len());
    for (name, ds) in t.axes {
        let what = format!("axis {name:?}");
        axes.push(Axis {
            unit: read_str_attr(&ds, &what, "units", path)?,
            description: read_str_attr(&ds, &what, "description", path)?,
            values: read_f64(&ds, &name, path)?,
            name,
        });
    }
    let mut quantities = Vec::with_capacity(t.quantities.len());
    for (name, ds) in t.quantities {
        let what = format!("quantity {name:?}");
        quantities.push(Quantity {
            unit: read_str_attr(&ds, &what, "units", path)?,
            description: read_str_attr(&ds, &what, "description", path)?,
            values: read_f64(&ds, &name, path)?,
            name,
        });
    }
    Ok(Table {
        name: t.name,
        axes,
        quantities,
        status: read_status(&t.status, path)?,
        csv_columns: t.csv_columns,
        attributes: Vec::new(),
    })
}

/// A root attribute that may be absent (older tables).
fn optional_attr(file: &File, name: &str, path: &Path) -> Result<Option<String>, IoError> {
    if file.attr(name).is_err() {
        return Ok(None);
    }
    read_str_attr(file, "the root group", name, path).map(Some)
}

/// Check the stored `table_id` and `file_digest` against the content read: both or
/// neither must be present (a file of this tool has both; an older one neither).
fn verify_identity(file: &File, table: &Table, path: &Path) -> Result<(), IoError> {
    let malformed = |reason: String| IoError::Malformed {
        path: path.to_path_buf(),
        reason,
    };
    let id = optional_attr(file, TABLE_ID, path)?;
    let digest = optional_attr(file, FILE_DIGEST, path)?;
    match (id, digest) {
        (None, None) => Ok(()),
        (Some(id), Some(digest)) => {
            if table_id(table) != id {
                return Err(malformed(mismatch(TABLE_ID)));
            }
            if file_digest(table, &id) != digest {
                return Err(malformed(mismatch(FILE_DIGEST)));
            }
            Ok(())
        }
        (Some(_), None) | (None, Some(_)) => Err(malformed(format!(
            "it records only one of the root attributes {TABLE_ID:?} and {FILE_DIGEST:?}: corrupt or edited"
        ))),
    }
}

/// Check that every CSV column names an axis or a quantity.
fn check_csv_columns(table: &Table, path: &Path) -> Result<(), IoError> {
    for c in &table.csv_columns {
        let known = table.axes.iter().any(|a| &a.name == c)
            || table.quantities.iter().any(|q| &q.name == c);
        if !known {
            return Err(IoError::Malformed {
                path: path.to_path_buf(),
                reason: format!(
                    "CSV column {c:?} of the csv_columns attribute is neither an axis nor a quantity"
                ),
            });
        }
    }
    Ok(())
}

/// Read an HDF5 table written by [`write_hdf5`](super::write_hdf5) back into a [`Table`].
///
/// Axes, quantities (with units and descriptions), status, name and CSV column order are
/// restored exactly. [`Table::attributes`] holds every root attribute except the layout
/// and identity attributes ([`BOOKKEEPING_ATTRIBUTES`]), **sorted by name** (HDF5 does not
/// keep the order in which attributes were written).
///
/// Before any dataset is read, every shape is checked against the axes and the memory the
/// table needs is checked against [`limits`] ([`IoError::TooLarge`]). After, the stored
/// `table_id` and `file_digest` must match the content ([`IoError::Malformed`] otherwise);
/// a dataset whose Fletcher32 checksum fails is an [`IoError::Read`].
pub fn read_hdf5_table(path: &Path) -> Result<Table, IoError> {
    let file = open_file(path)?;
    let opened = open_layout(&file, path)?;
    check_memory(&opened, path)?;
    let mut table = read_values(opened, path)?;
    table.attributes = read_attributes(&file, path)?;
    check_csv_columns(&table, path)?;
    verify_identity(&file, &table, path)?;
    Ok(table)
}

/// The `table_id` root attribute of `path`, unverified (`None` when absent).
pub(super) fn stored_table_id(path: &Path) -> Result<Option<String>, IoError> {
    optional_attr(&open_file(path)?, TABLE_ID, path)
}

/// Read an HDF5 table as flat columns: columns in the order of the `csv_columns` root
/// attribute, axes expanded to one value per point in row-major order, exactly as
/// [`read_csv`](super::read_csv) presents the CSV file of the same table.
pub fn read_hdf5(path: &Path) -> Result<FlatTable, IoError> {
    read_hdf5_table(path).map(|t| FlatTable::from_table(&t))
}
