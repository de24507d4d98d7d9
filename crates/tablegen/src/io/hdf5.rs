//! HDF5 tables.
//!
//! Layout of a file (all objects at the root group):
//!
//! - one 1-D `f64` dataset per axis, named after the axis and made a dimension scale
//!   (`H5DSset_scale`) whose scale name is the axis name;
//! - one N-D `f64` dataset per quantity, of shape [`Table::shape`] (row-major, the last
//!   axis varies fastest), with the scale of axis `d` attached to dimension `d`;
//! - `status`: an N-D dataset of variable-length UTF-8 strings, scales attached the same way;
//! - on every dataset the string attributes `units` and `description`;
//! - on the root group one string attribute per entry of [`Table::attributes`] (`config`,
//!   `tool_version`, `frame`, ...) and the layout attributes `name`, `axes`, `quantities`
//!   and `csv_columns` (names in order, comma-separated), and the identities `table_id`
//!   and `file_digest` ([`super::identity`]);
//! - every `f64` dataset chunked ([`chunk_shape`]) with HDF5's Fletcher32 checksum filter,
//!   so a corrupted chunk fails to read instead of giving changed values (HDF5 applies no
//!   filter to the variable-length strings of `status`: the identities cover it).
//!
//! All attributes are scalar variable-length UTF-8 strings, which h5py reads as `str`.
//! Object modification times are not recorded, so the file depends only on the table.

use std::ffi::{c_char, c_uint, CString};
use std::path::Path;
use std::str::FromStr;

use ::hdf5::types::VarLenUnicode;
use ::hdf5::{Dataset, File, Location};

use super::identity::{file_digest, table_id, FILE_DIGEST, TABLE_ID};
use super::{check_table, IoError, STATUS};
use crate::table::Table;

/// The two HDF5 high-level dimension-scale functions this module needs; hdf5-metno has no
/// safe API for them. They live in `libhdf5_hl`, which `hdf5-sys` links with its `hl`
/// feature.
mod ds_ffi {
    use hdf5_sys::h5::herr_t;
    use hdf5_sys::h5i::hid_t;
    use std::ffi::{c_char, c_uint};

    extern "C" {
        /// Turn dataset `dsid` into a dimension scale named `dimname` (NUL-terminated).
        pub fn H5DSset_scale(dsid: hid_t, dimname: *const c_char) -> herr_t;
        /// Attach dimension scale `dsid` to dimension `idx` of dataset `did`.
        pub fn H5DSattach_scale(did: hid_t, dsid: hid_t, idx: c_uint) -> herr_t;
    }
}

/// Make `scale` (a 1-D dataset) a dimension scale named `name`.
fn set_scale(scale: &Dataset, name: &str, path: &Path) -> Result<(), IoError> {
    let fail = |detail: String| IoError::Write {
        path: path.to_path_buf(),
        what: format!("dimension scale {name:?}"),
        detail,
    };
    let cname = CString::new(name).map_err(|_| fail("name contains NUL".to_string()))?;
    let ptr: *const c_char = cname.as_ptr();
    // SAFETY: `scale.id()` is a valid open dataset id for the lifetime of `scale`, and `ptr`
    // points to a NUL-terminated string that outlives the call (`cname`). The call runs
    // under hdf5-metno's global library lock like every other HDF5 call of this process.
    let rc = ::hdf5::sync::sync(|| unsafe { ds_ffi::H5DSset_scale(scale.id(), ptr) });
    if rc < 0 {
        return Err(fail(format!("H5DSset_scale failed ({})", hdf5_stack())));
    }
    Ok(())
}

/// Attach the dimension scale `scale` to dimension `dim` of `data`.
fn attach_scale(
    data: &Dataset,
    scale: &Dataset,
    dim: usize,
    what: &str,
    path: &Path,
) -> Result<(), IoError> {
    let fail = |detail: String| IoError::Write {
        path: path.to_path_buf(),
        what: format!("the dimension scale of dimension {dim} of {what}"),
        detail,
    };
    let idx = c_uint::try_from(dim).map_err(|_| fail("too many dimensions".to_string()))?;
    // SAFETY: both ids are valid open dataset ids for the lifetime of `data` and `scale`;
    // the call runs under hdf5-metno's global library lock.
    let rc = ::hdf5::sync::sync(|| unsafe { ds_ffi::H5DSattach_scale(data.id(), scale.id(), idx) });
    if rc < 0 {
        return Err(fail(format!("H5DSattach_scale failed ({})", hdf5_stack())));
    }
    Ok(())
}

/// The current HDF5 error stack as text, for a failed raw call.
pub(super) fn hdf5_stack() -> String {
    match ::hdf5::Error::query() {
        Ok(e) => e.to_string(),
        Err(_) => "no HDF5 error stack available".to_string(),
    }
}

fn to_vlu(s: &str, what: &str, path: &Path) -> Result<VarLenUnicode, IoError> {
    VarLenUnicode::from_str(s).map_err(|e| IoError::InvalidTable {
        path: path.to_path_buf(),
        reason: format!("{what} cannot be stored as an HDF5 string: {e}"),
    })
}

/// Write a scalar variable-length UTF-8 string attribute `name` on `loc`.
fn write_str_attr(
    loc: &Location,
    owner: &str,
    name: &str,
    value: &str,
    path: &Path,
) -> Result<(), IoError> {
    let what = format!("attribute {name:?} of {owner}");
    let v = to_vlu(value, &what, path)?;
    loc.new_attr::<VarLenUnicode>()
        .shape(())
        .create(name)
        .and_then(|a| a.write_scalar(&v))
        .map_err(|e| IoError::Write {
            path: path.to_path_buf(),
            what,
            detail: e.to_string(),
        })
}

/// Largest chunk, in elements (1 MiB of `f64`): small tables are one chunk, large ones
/// are split so that a read never holds more than a few chunks beyond the data.
pub const MAX_CHUNK_ELEMENTS: usize = 1 << 17;

/// Chunk shape of a dataset of `shape`: the whole dataset up to [`MAX_CHUNK_ELEMENTS`];
/// beyond, whole trailing dimensions and as many leading rows as fit (the last dimension
/// itself split when it alone is larger). `None` for a dataset with no elements, which
/// HDF5 cannot chunk (it has no data to protect).
pub fn chunk_shape(shape: &[usize]) -> Option<Vec<usize>> {
    if shape.is_empty() || shape.contains(&0) {
        return None;
    }
    let mut chunk = shape.to_vec();
    for d in 0..shape.len() {
        let inner: usize = shape[d + 1..].iter().product();
        if inner <= MAX_CHUNK_ELEMENTS {
            chunk[d] = shape[d].min((MAX_CHUNK_ELEMENTS / inner).max(1));
            break;
        }
        chunk[d] = 1;
    }
    Some(chunk)
}

/// A builder of an `f64` dataset with the layout every dataset of a table gets:
/// chunked by [`chunk_shape`] with the Fletcher32 checksum filter.
fn checked_layout(file: &File, shape: &[usize]) -> ::hdf5::DatasetBuilderEmpty {
    let builder = file.new_dataset::<f64>();
    match chunk_shape(shape) {
        Some(chunk) => builder.chunk(chunk).fletcher32(),
        None => builder,
    }
}

/// Create an N-D `f64` dataset `name` of `shape` holding `values` (row-major).
fn write_f64_dataset(
    file: &File,
    name: &str,
    shape: &[usize],
    values: &[f64],
    path: &Path,
) -> Result<Dataset, IoError> {
    checked_layout(file, shape)
        .shape(shape.to_vec())
        .create(name)
        .and_then(|ds| ds.write_raw(values).map(|()| ds))
        .map_err(|e| IoError::Write {
            path: path.to_path_buf(),
            what: format!("dataset {name:?}"),
            detail: e.to_string(),
        })
}

/// Write `table` as HDF5 to `path` (created or truncated); see the module documentation
/// for the layout. Use [`write_atomically`](super::write_atomically) to protect an existing
/// file.
pub fn write_hdf5(table: &Table, path: &Path) -> Result<(), IoError> {
    check_table(table, path)?;
    let file = File::with_options()
        // A chunk index node per dataset of the smallest size (the datasets are one chunk
        // or few): chunking with the default size would make small tables 4x larger.
        .with_fcpl(|p| p.obj_track_times(false).istore_k(1))
        .create(path)
        .map_err(|e| IoError::Create {
            path: path.to_path_buf(),
            detail: e.to_string(),
        })?;

    let join = |names: &mut dyn Iterator<Item = &str>| names.collect::<Vec<_>>().join(",");
    let root = "the root group";
    write_str_attr(&file, root, "name", &table.name, path)?;
    for (k, v) in &table.attributes {
        write_str_attr(&file, root, k, v, path)?;
    }
    let axes = join(&mut table.axes.iter().map(|a| a.name.as_str()));
    let quantities = join(&mut table.quantities.iter().map(|q| q.name.as_str()));
    let columns = join(&mut table.csv_columns.iter().map(String::as_str));
    write_str_attr(&file, root, "axes", &axes, path)?;
    write_str_attr(&file, root, "quantities", &quantities, path)?;
    write_str_attr(&file, root, "csv_columns", &columns, path)?;
    let id = table_id(table);
    write_str_attr(&file, root, TABLE_ID, &id, path)?;
    write_str_attr(&file, root, FILE_DIGEST, &file_digest(table, &id), path)?;

    let mut scales = Vec::with_capacity(table.axes.len());
    for axis in &table.axes {
        let ds = write_f64_dataset(&file, &axis.name, &[axis.values.len()], &axis.values, path)?;
        let owner = format!("axis {:?}", axis.name);
        write_str_attr(&ds, &owner, "units", &axis.unit, path)?;
        write_str_attr(&ds, &owner, "description", &axis.description, path)?;
        set_scale(&ds, &axis.name, path)?;
        scales.push(ds);
    }

    let shape = table.shape();
    let attach_all = |ds: &Dataset, what: &str| -> Result<(), IoError> {
        for (dim, scale) in scales.iter().enumerate() {
            attach_scale(ds, scale, dim, what, path)?;
        }
        Ok(())
    };
    for q in &table.quantities {
        let ds = write_f64_dataset(&file, &q.name, &shape, &q.values, path)?;
        let owner = format!("quantity {:?}", q.name);
        write_str_attr(&ds, &owner, "units", &q.unit, path)?;
        write_str_attr(&ds, &owner, "description", &q.description, path)?;
        attach_all(&ds, &owner)?;
    }

    let status = table
        .status
        .iter()
        .enumerate()
        .map(|(i, s)| to_vlu(s, &format!("the status of point {i}"), path))
        .collect::<Result<Vec<_>, _>>()?;
    // HDF5 applies no filter to variable-length strings: the status has no Fletcher32
    // checksum; `table_id` and `file_digest` cover it.
    let ds = file
        .new_dataset::<VarLenUnicode>()
        .shape(shape.clone())
        .create(STATUS)
        .and_then(|ds| ds.write_raw(status.as_slice()).map(|()| ds))
        .map_err(|e| IoError::Write {
            path: path.to_path_buf(),
            what: format!("dataset {STATUS:?}"),
            detail: e.to_string(),
        })?;
    let owner = "the status dataset";
    write_str_attr(&ds, owner, "units", "", path)?;
    write_str_attr(
        &ds,
        owner,
        "description",
        "\"ok\" or the reason the point failed (its values are then NaN)",
        path,
    )?;
    attach_all(&ds, owner)?;
    drop(ds);
    drop(scales);

    file.close().map_err(|e| IoError::Write {
        path: path.to_path_buf(),
        what: "the end of the file (close)".to_string(),
        detail: e.to_string(),
    })
}
