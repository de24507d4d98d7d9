//! Reading tables back and interpolating them: [`GridTable`] opens an HDF5 or CSV table,
//! lists its axes and quantities, and interpolates any quantity at a point inside the axes.
//!
//! ```
//! use std::path::Path;
//! use tablegen::interp::{GridTable, Options};
//!
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tables/golden/lund_thomsen_ld05.h5");
//! let table = GridTable::open(Path::new(path)).unwrap();
//! // Between the nodes S = 0.917 and S = 1.656; freq_ratio has one value and may be omitted.
//! let kxx = table.interpolate("kxx", &[("sommerfeld", 1.2)], &Options::default()).unwrap();
//! println!("kxx at S = 1.2: {kxx:.4}");
//! let opts = Options::default();
//! let at = |s: f64| table.interpolate("kxx", &[("sommerfeld", s)], &opts).unwrap();
//! assert!(at(1.656) < kxx && kxx < at(0.917)); // kxx grows with the load
//! // Outside the axis: an error that names the axis and its range.
//! let err = table.interpolate("kxx", &[("sommerfeld", 10.0)], &Options::default()).unwrap_err();
//! assert!(err.to_string().contains("sommerfeld = 10 is outside"));
//! ```
//!
//! # Interpolation rule
//!
//! Tensor-product interpolation, one axis after the other (the last axis first):
//!
//! - along a `sommerfeld` axis, linear in ln S (the Sommerfeld numbers of a table span
//!   decades; every value must be positive);
//! - along every other axis, linear ([`Method::Linear`], the default) or monotone cubic
//!   ([`Method::MonotoneCubic`]: piecewise cubic Hermite with Fritsch-Carlson slopes, the
//!   PCHIP of SciPy and ROSS: weighted harmonic mean of the neighbouring secants, zero at a
//!   local extremum, SciPy's three-point formula at the ends; two nodes give a line);
//! - at a node (the coordinate equal to a tabulated value) the table's own value, exactly;
//! - an axis of one value needs no coordinate; a coordinate given for it must equal that
//!   value, unless extrapolation is allowed (the single value then holds everywhere);
//! - a coordinate outside an axis is an error ([`InterpError::OutsideAxis`], naming the
//!   axis and its range) unless [`Options::allow_extrapolation`] is set: linear
//!   interpolation then continues the end cell's line, the cubic a straight line with its
//!   end slope (as ROSS extrapolates its tables);
//! - along an axis of [`EXACT_AXES`] (`cavitation`, whose values code models), never: the
//!   coordinate must be one of its values (a one-value axis may be omitted), also with
//!   extrapolation allowed ([`InterpError::NotAValue`]);
//! - a NaN value (a failed point) propagates only to the cells that touch its node: the
//!   cubic's slopes treat a non-finite neighbour outside the cell as absent (one-sided
//!   slope), so a failed point does not spoil the cells beyond its neighbours. An infinite
//!   value (`mcrit = inf`) makes the cells that touch it infinite.
//!
//! Axis values may be stored in any order (a config lists Sommerfeld numbers in any
//! order, often descending): [`GridTable`] sorts every axis ascending, and permutes the
//! values with it, when it opens a table.
//!
//! # CSV files
//!
//! A CSV table has one row per point but does not say which columns are axes (HDF5 does).
//! The rule: the axis columns are the point axis, `sommerfeld` or `eccentricity`, followed
//! by those of [`TRAILING_AXES`] (`freq_ratio`, `cavitation`, `supply_pressure`, `gain_pressure`, `gain_set`, `gain_p`, `gain_d`,
//! `gain_cross`, `chamber_pressure`) that the file has, in the file's column order; they are axes when
//! the rows form a full row-major grid over them in that order (the last one fastest, every
//! combination once, every value finite). `sommerfeld` is tried first, then
//! `eccentricity` (in a table of prescribed eccentricities both usually qualify, as every
//! point has its own Sommerfeld number: the table is then read over S, which is what a
//! user of a physical bearing wants; pass the point axis to [`GridTable::from_flat`] to
//! choose). Units come from the column names of DESIGN.md and the README (`attitude_deg`
//! in degrees, `chamber_pressure` in Pa, the others dimensionless; `?` for a column it
//! does not know); descriptions and root attributes are empty.

use std::borrow::Cow;
use std::collections::BTreeSet;
use std::path::Path;

mod cells;

use crate::io::{read_csv, read_hdf5_table, IoError};
use crate::table::{Axis, FlatTable, Quantity, Table};
use cells::{linear, pchip_cell};

/// Name of the Sommerfeld number (axis or quantity).
pub const SOMMERFELD: &str = "sommerfeld";
/// Name of the eccentricity ratio (axis or quantity).
pub const ECCENTRICITY: &str = "eccentricity";
/// The leading axes of a CSV table over physical operating points (speed, load), and its
/// excitation-frequency axis (Hz), when present.
const SPEED_RPM: &str = "speed_rpm";
const LOAD_N: &str = "load_n";
const FREQUENCY_HZ: &str = "frequency_hz";

/// Axes that follow the point axis in a CSV file, when present (see the module docs).
pub const TRAILING_AXES: [&str; 9] = [
    "freq_ratio",
    "cavitation",
    "supply_pressure",
    "gain_pressure",
    "gain_set",
    "gain_p",
    "gain_d",
    "gain_cross",
    "chamber_pressure",
];

/// Axes whose values code categories (the cavitation model of a row): never interpolated
/// or extrapolated along; a coordinate must be one of their values.
pub const EXACT_AXES: [&str; 1] = [crate::family::cavitation_axis::AXIS];

/// How to interpolate along axes other than `sommerfeld` (always linear in ln S).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// Piecewise linear.
    #[default]
    Linear,
    /// Monotone piecewise cubic Hermite (Fritsch-Carlson, PCHIP).
    MonotoneCubic,
}

/// Interpolation options.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Options {
    pub method: Method,
    /// Continue the end cells' interpolants beyond the axes instead of returning
    /// [`InterpError::OutsideAxis`].
    pub allow_extrapolation: bool,
}

/// The file format a [`GridTable`] was read from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    Hdf5,
    Csv,
    /// Built in memory ([`GridTable::from_table`]).
    Memory,
}

/// Everything that can go wrong while opening or interpolating a table.
#[derive(Debug, thiserror::Error)]
pub enum InterpError {
    #[error(transparent)]
    Io(#[from] IoError),
    /// The file is not a grid that can be interpolated (CSV axes not inferred, ...).
    #[error("cannot interpolate table {path}: {reason}")]
    Layout { path: String, reason: String },
    /// An axis cannot be interpolated over (repeated, non-finite or non-positive values).
    #[error("axis {axis:?}: {reason}")]
    BadAxis { axis: String, reason: String },
    #[error("{name:?} is not a quantity of this table (quantities: {available})")]
    UnknownQuantity { name: String, available: String },
    #[error("{name:?} is not an axis of this table (axes: {axes}){hint}")]
    UnknownAxis {
        name: String,
        axes: String,
        hint: String,
    },
    #[error("no coordinate for axis {axis:?}, which runs from {min} to {max}: give {axis}=VALUE")]
    MissingCoordinate { axis: String, min: f64, max: f64 },
    /// A coordinate missing on, or not a value of, an axis of [`EXACT_AXES`].
    #[error("axis {axis:?}: {given}; its values code {meaning} and are not interpolated or extrapolated: give {axis}=VALUE, one of {values}")]
    NotAValue {
        axis: String,
        /// What was given: "no coordinate", or "VALUE is not one of its values".
        given: String,
        values: String,
        meaning: String,
    },
    #[error("coordinate {axis:?} is given twice")]
    DuplicateCoordinate { axis: String },
    #[error("{axis} = {value} is not a usable coordinate ({reason})")]
    BadCoordinate {
        axis: String,
        value: f64,
        reason: String,
    },
    /// A coordinate outside its axis while extrapolation is off.
    #[error("{axis} = {value} is outside the table's range of {axis}, [{min}, {max}] (extrapolation is off)")]
    OutsideAxis {
        axis: String,
        value: f64,
        min: f64,
        max: f64,
    },
    /// A coordinate different from the single value of a one-value axis.
    #[error(
        "{axis} = {value}: the table has the single value {axis} = {only} (extrapolation is off)"
    )]
    SingleValue { axis: String, value: f64, only: f64 },
    /// [`GridTable::reaxis`] cannot use the quantity as an axis.
    #[error("cannot use quantity {quantity:?} as the axis instead of {axis:?}: {reason}")]
    Reaxis {
        axis: String,
        quantity: String,
        reason: String,
    },
}

/// Where a coordinate lies along one axis.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Pos {
    /// On node `k`.
    Node(usize),
    /// In (or, extrapolating, beyond) the cell between nodes `i` and `i + 1`, at the
    /// interpolation coordinate `u` (ln S on a `sommerfeld` axis).
    Cell { i: usize, u: f64 },
}

/// A point located on the axes of a [`GridTable`] (see [`GridTable::locate`]): evaluate
/// many quantities there with [`GridTable::eval`].
#[derive(Debug, Clone, PartialEq)]
pub struct Location {
    pos: Vec<Pos>,
    method: Method,
    coordinates: Vec<(String, f64)>,
}

impl Location {
    /// The coordinate used on every axis, in axis order (for a one-value axis without a
    /// coordinate, its value).
    pub fn coordinates(&self) -> &[(String, f64)] {
        &self.coordinates
    }

    /// Whether the point is a node of the table on every axis.
    pub fn is_node(&self) -> bool {
        self.pos.iter().all(|p| matches!(p, Pos::Node(_)))
    }
}

/// A table ready for interpolation: axes sorted ascending, quantities permuted with them.
#[derive(Debug, Clone, PartialEq)]
pub struct GridTable {
    table: Table,
    source: Source,
    /// Interpolation coordinate of every node, per axis (ln S on `sommerfeld`).
    coords: Vec<Vec<f64>>,
    /// Whether the file stored the axis in another order.
    reordered: Vec<bool>,
}

fn list(names: impl IntoIterator<Item = impl AsRef<str>>) -> String {
    names
        .into_iter()
        .map(|n| n.as_ref().to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

/// Unit of a CSV column (DESIGN.md "Table contents").
fn csv_unit(name: &str) -> &'static str {
    const DIMENSIONLESS: [&str; 21] = [
        "sommerfeld",
        "eccentricity",
        "hmin",
        "pmax",
        "friction",
        "flow_in",
        "flow_side",
        "freq_ratio",
        "kxx",
        "kxy",
        "kyx",
        "kyy",
        "cxx",
        "cxy",
        "cyx",
        "cyy",
        "wfr",
        "mcrit",
        "whirl_ratio",
        "load",
        "cavitation",
    ];
    if name == "attitude_deg" {
        "deg"
    } else if name == "chamber_pressure" {
        "Pa"
    } else if name == SPEED_RPM {
        "rpm"
    } else if name == LOAD_N {
        "N"
    } else if name == FREQUENCY_HZ {
        "Hz"
    } else if name.ends_with("_n_per_m") {
        "N/m"
    } else if name.ends_with("_n_s_per_m") {
        "N s/m"
    } else if DIMENSIONLESS.contains(&name) {
        "1"
    } else {
        "?"
    }
}

/// The distinct values of `column` in first-appearance order if the rows form a row-major
/// grid over `axes` (in that order); `None` otherwise.
fn grid_axes(flat: &FlatTable, axes: &[&str]) -> Option<Vec<Vec<f64>>> {
    let n = flat.len();
    let mut values = Vec::with_capacity(axes.len());
    for name in axes {
        let col = flat.column(name)?;
        if col.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let mut distinct: Vec<f64> = Vec::new();
        for &v in col {
            if !distinct.contains(&v) {
                distinct.push(v);
            }
        }
        values.push(distinct);
    }
    let total: usize = values.iter().map(Vec::len).product();
    if total != n || n == 0 {
        return None;
    }
    let mut stride = 1;
    for (name, vals) in axes.iter().zip(&values).rev() {
        let col = flat.column(name)?;
        let len = vals.len();
        if col
            .iter()
            .enumerate()
            .any(|(r, &v)| v != vals[(r / stride) % len])
        {
            return None;
        }
        stride *= len;
    }
    Some(values)
}

impl GridTable {
    /// Open a table by extension: `.h5`/`.hdf5` ([`read_hdf5_table`]) or `.csv`
    /// ([`read_csv`], axes inferred as the module docs say).
    pub fn open(path: &Path) -> Result<GridTable, InterpError> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(|e| e.to_ascii_lowercase());
        match ext.as_deref() {
            Some("h5") | Some("hdf5") => {
                let mut g = GridTable::from_table(read_hdf5_table(path)?)?;
                g.source = Source::Hdf5;
                Ok(g)
            }
            Some("csv") => {
                let flat = read_csv(path)?;
                let name = path
                    .file_stem()
                    .map(|s| s.to_string_lossy().into_owned())
                    .unwrap_or_default();
                GridTable::from_flat(&flat, &name, None).map_err(|e| match e {
                    InterpError::Layout { reason, .. } => InterpError::Layout {
                        path: path.display().to_string(),
                        reason,
                    },
                    other => other,
                })
            }
            _ => Err(IoError::UnknownFormat {
                path: path.to_path_buf(),
            }
            .into()),
        }
    }

    /// Rebuild the grid of a CSV table read as flat columns (see the module docs for the
    /// rule). `point_axis` (`sommerfeld` or `eccentricity`) forces the point axis; `None`
    /// tries `sommerfeld`, then `eccentricity`. `name` becomes the table name.
    pub fn from_flat(
        flat: &FlatTable,
        name: &str,
        point_axis: Option<&str>,
    ) -> Result<GridTable, InterpError> {
        let layout = |reason: String| InterpError::Layout {
            path: name.to_string(),
            reason,
        };
        let trailing: Vec<&str> = flat
            .columns
            .iter()
            .map(|(n, _)| n.as_str())
            .filter(|n| TRAILING_AXES.contains(n))
            .collect();
        let candidates: Vec<&str> = match point_axis {
            Some(a) if a == SOMMERFELD || a == ECCENTRICITY => vec![a],
            Some(a) => {
                return Err(layout(format!(
                    "the point axis must be {SOMMERFELD:?} or {ECCENTRICITY:?}, got {a:?}"
                )))
            }
            None => vec![SOMMERFELD, ECCENTRICITY],
        };
        // Column order decides the axis order.
        let build = |mut axis_names: Vec<&str>| -> Result<Option<GridTable>, InterpError> {
            axis_names.sort_by_key(|a| flat.columns.iter().position(|(n, _)| n == a));
            let Some(values) = grid_axes(flat, &axis_names) else {
                return Ok(None);
            };
            let axes = axis_names
                .iter()
                .zip(values)
                .map(|(n, values)| Axis {
                    name: n.to_string(),
                    unit: csv_unit(n).to_string(),
                    description: String::new(),
                    values,
                })
                .collect();
            let quantities = flat
                .columns
                .iter()
                .filter(|(n, _)| !axis_names.contains(&n.as_str()))
                .map(|(n, v)| Quantity {
                    name: n.clone(),
                    unit: csv_unit(n).to_string(),
                    description: String::new(),
                    values: v.clone(),
                })
                .collect();
            let table = Table {
                name: name.to_string(),
                axes,
                quantities,
                status: flat.status.clone(),
                csv_columns: flat.columns.iter().map(|(n, _)| n.clone()).collect(),
                attributes: Vec::new(),
            };
            let mut g = GridTable::from_table(table)?;
            g.source = Source::Csv;
            Ok(Some(g))
        };
        // A table over physical operating points: speed_rpm and load_n lead, and with a
        // frequency_hz axis freq_ratio is a quantity.
        let has = |n: &str| flat.column(n).is_some();
        if point_axis.is_none() && has(SPEED_RPM) && has(LOAD_N) {
            let mut axis_names = vec![SPEED_RPM, LOAD_N];
            if has(FREQUENCY_HZ) {
                axis_names.push(FREQUENCY_HZ);
                axis_names.extend(trailing.iter().filter(|n| **n != "freq_ratio"));
            } else {
                axis_names.extend(&trailing);
            }
            if let Some(g) = build(axis_names)? {
                return Ok(g);
            }
        }
        for point in &candidates {
            if flat.column(point).is_none() {
                continue;
            }
            let mut axis_names = vec![*point];
            axis_names.extend(&trailing);
            if let Some(g) = build(axis_names)? {
                return Ok(g);
            }
        }
        let tried: Vec<String> = candidates
            .iter()
            .map(|p| {
                let mut a = vec![*p];
                a.extend(&trailing);
                format!("({})", list(a))
            })
            .collect();
        Err(layout(format!(
            "its rows do not form a full row-major grid over {} in column order \
             (every combination once, the last axis fastest, finite values); \
             the CSV does not record its axes: use the HDF5 table",
            tried.join(" or ")
        )))
    }

    /// Prepare an in-memory table: sort every axis ascending (permuting the quantities and
    /// statuses with it) and check that every axis is finite, without repeated values, and
    /// positive along `sommerfeld`.
    pub fn from_table(table: Table) -> Result<GridTable, InterpError> {
        let n = table.len();
        for q in &table.quantities {
            if q.values.len() != n {
                return Err(InterpError::Layout {
                    path: table.name.clone(),
                    reason: format!(
                        "quantity {:?} has {} values for {} points",
                        q.name,
                        q.values.len(),
                        n
                    ),
                });
            }
        }
        if table.status.len() != n {
            return Err(InterpError::Layout {
                path: table.name.clone(),
                reason: format!("{} statuses for {} points", table.status.len(), n),
            });
        }
        let mut perms = Vec::with_capacity(table.axes.len());
        let mut reordered = Vec::with_capacity(table.axes.len());
        for a in &table.axes {
            let bad = |reason: String| InterpError::BadAxis {
                axis: a.name.clone(),
                reason,
            };
            if a.values.is_empty() {
                return Err(bad("it has no values".into()));
            }
            if let Some(v) = a.values.iter().find(|v| !v.is_finite()) {
                return Err(bad(format!("value {v} is not finite")));
            }
            if a.name == SOMMERFELD {
                if let Some(v) = a.values.iter().find(|v| !(**v > 0.0)) {
                    return Err(bad(format!(
                        "value {v} is not positive (interpolation is in ln S)"
                    )));
                }
            }
            let mut p: Vec<usize> = (0..a.values.len()).collect();
            p.sort_by(|&i, &j| a.values[i].total_cmp(&a.values[j]));
            if let Some(w) = p.windows(2).find(|w| a.values[w[0]] == a.values[w[1]]) {
                return Err(bad(format!("value {} appears twice", a.values[w[0]])));
            }
            reordered.push(p.iter().enumerate().any(|(k, &i)| k != i));
            perms.push(p);
        }
        let mut table = table;
        if reordered.iter().any(|&r| r) {
            let shape = table.shape();
            // New flat index -> old flat index.
            let old_of_new: Vec<usize> = (0..n)
                .map(|new| {
                    let mut rest = new;
                    let mut old = 0;
                    let mut stride = 1;
                    for d in (0..shape.len()).rev() {
                        let k = rest % shape[d];
                        rest /= shape[d];
                        old += perms[d][k] * stride;
                        stride *= shape[d];
                    }
                    old
                })
                .collect();
            for q in &mut table.quantities {
                q.values = old_of_new.iter().map(|&o| q.values[o]).collect();
            }
            table.status = old_of_new
                .iter()
                .map(|&o| table.status[o].clone())
                .collect();
            for (a, p) in table.axes.iter_mut().zip(&perms) {
                a.values = p.iter().map(|&i| a.values[i]).collect();
            }
        }
        let coords = table
            .axes
            .iter()
            .map(|a| {
                if a.name == SOMMERFELD {
                    a.values.iter().map(|v| v.ln()).collect()
                } else {
                    a.values.clone()
                }
            })
            .collect();
        Ok(GridTable {
            table,
            source: Source::Memory,
            coords,
            reordered,
        })
    }

    /// The table, with its axes sorted ascending.
    pub fn table(&self) -> &Table {
        &self.table
    }

    /// Where the table came from.
    pub fn source(&self) -> Source {
        self.source
    }

    /// The axes, each sorted ascending.
    pub fn axes(&self) -> &[Axis] {
        &self.table.axes
    }

    /// Axis by name.
    pub fn axis(&self, name: &str) -> Option<&Axis> {
        self.table.axes.iter().find(|a| a.name == name)
    }

    /// Whether the file stored axis `d` in another order than ascending.
    pub fn axis_was_reordered(&self, d: usize) -> bool {
        self.reordered.get(d).copied().unwrap_or(false)
    }

    /// The quantities (values in the sorted axes' row-major order).
    pub fn quantities(&self) -> &[Quantity] {
        &self.table.quantities
    }

    /// Quantity by name.
    pub fn quantity(&self, name: &str) -> Option<&Quantity> {
        self.table.quantities.iter().find(|q| q.name == name)
    }

    /// Replace axis `axis` by quantity `quantity`, which must be a one-to-one function of
    /// it: the same value along every other axis at each node of `axis`. The old axis
    /// becomes a quantity. Nodes where the quantity is not finite (failed points) are
    /// dropped; the remaining values must be distinct (and positive for `sommerfeld`).
    ///
    /// This reads a table of prescribed eccentricities over its Sommerfeld numbers:
    /// `table.reaxis("eccentricity", "sommerfeld")`.
    pub fn reaxis(&self, axis: &str, quantity: &str) -> Result<GridTable, InterpError> {
        let err = |reason: String| InterpError::Reaxis {
            axis: axis.to_string(),
            quantity: quantity.to_string(),
            reason,
        };
        let d = self
            .table
            .axes
            .iter()
            .position(|a| a.name == axis)
            .ok_or_else(|| err(format!("{axis:?} is not an axis")))?;
        let q = self
            .quantity(quantity)
            .ok_or_else(|| err(format!("{quantity:?} is not a quantity")))?;
        let shape = self.table.shape();
        let inner: usize = shape[d + 1..].iter().product();
        let outer: usize = shape[..d].iter().product();
        let nd = shape[d];
        // The quantity's value at each node of the axis (checked constant along the rest).
        let mut at_node = Vec::with_capacity(nd);
        for k in 0..nd {
            let first = q.values[k * inner];
            for o in 0..outer {
                for i in 0..inner {
                    let v = q.values[(o * nd + k) * inner + i];
                    let same = v == first || (v.is_nan() && first.is_nan());
                    if !same {
                        return Err(err(format!(
                            "its value at {axis} = {} is not the same along the other axes ({first} and {v})",
                            self.table.axes[d].values[k]
                        )));
                    }
                }
            }
            at_node.push(first);
        }
        let kept: Vec<usize> = (0..nd).filter(|&k| at_node[k].is_finite()).collect();
        if kept.is_empty() {
            return Err(err("it has no finite value".into()));
        }
        let keep_flat: Vec<usize> = (0..self.table.len())
            .filter(|&f| kept.contains(&((f / inner) % nd)))
            .collect();
        let pick = |v: &[f64]| keep_flat.iter().map(|&f| v[f]).collect::<Vec<f64>>();
        let old_axis = &self.table.axes[d];
        let mut quantities: Vec<Quantity> = Vec::with_capacity(self.table.quantities.len());
        for other in &self.table.quantities {
            if other.name == quantity {
                // Replaced by the old axis (broadcast), at the same place.
                let values = keep_flat
                    .iter()
                    .map(|&f| old_axis.values[(f / inner) % nd])
                    .collect();
                quantities.push(Quantity {
                    name: old_axis.name.clone(),
                    unit: old_axis.unit.clone(),
                    description: old_axis.description.clone(),
                    values,
                });
            } else {
                quantities.push(Quantity {
                    values: pick(&other.values),
                    ..other.clone()
                });
            }
        }
        let mut axes = self.table.axes.clone();
        axes[d] = Axis {
            name: q.name.clone(),
            unit: q.unit.clone(),
            description: q.description.clone(),
            values: kept.iter().map(|&k| at_node[k]).collect(),
        };
        let table = Table {
            name: self.table.name.clone(),
            axes,
            quantities,
            status: keep_flat
                .iter()
                .map(|&f| self.table.status[f].clone())
                .collect(),
            csv_columns: self.table.csv_columns.clone(),
            attributes: self.table.attributes.clone(),
        };
        let mut g = GridTable::from_table(table).map_err(|e| err(e.to_string()))?;
        g.source = self.source;
        Ok(g)
    }

    /// The table over the Sommerfeld number: itself when `sommerfeld` is an axis, else a
    /// table of prescribed eccentricities read over its Sommerfeld numbers
    /// ([`reaxis`](Self::reaxis)`("eccentricity", "sommerfeld")`).
    pub fn over_sommerfeld(&self) -> Result<Cow<'_, GridTable>, InterpError> {
        if self.axis(SOMMERFELD).is_some() {
            return Ok(Cow::Borrowed(self));
        }
        if self.axis(ECCENTRICITY).is_some() && self.quantity(SOMMERFELD).is_some() {
            return self.reaxis(ECCENTRICITY, SOMMERFELD).map(Cow::Owned);
        }
        Err(InterpError::UnknownAxis {
            name: SOMMERFELD.to_string(),
            axes: list(self.table.axes.iter().map(|a| &a.name)),
            hint: "; the table has neither a sommerfeld axis nor eccentricity and sommerfeld to read it over S".to_string(),
        })
    }

    /// Locate `point` (axis name, coordinate) on the axes. Every axis of more than one
    /// value needs a coordinate; names that are not axes are errors.
    pub fn locate(&self, point: &[(&str, f64)], opts: &Options) -> Result<Location, InterpError> {
        let axes = &self.table.axes;
        let mut seen = BTreeSet::new();
        for (name, _) in point {
            if !seen.insert(*name) {
                return Err(InterpError::DuplicateCoordinate {
                    axis: name.to_string(),
                });
            }
            if !axes.iter().any(|a| a.name == *name) {
                let hint = if self.quantity(name).is_some() {
                    format!(
                        "; {name:?} is a quantity of this table (GridTable::reaxis reads the table over it)"
                    )
                } else {
                    String::new()
                };
                return Err(InterpError::UnknownAxis {
                    name: name.to_string(),
                    axes: list(axes.iter().map(|a| &a.name)),
                    hint,
                });
            }
        }
        let mut pos = Vec::with_capacity(axes.len());
        let mut coordinates = Vec::with_capacity(axes.len());
        for (a, c) in axes.iter().zip(&self.coords) {
            let n = a.values.len();
            let (min, max) = (a.values[0], a.values[n - 1]);
            let given = point.iter().find(|(name, _)| *name == a.name).map(|p| p.1);
            if let Some(k) = self.exact_node(a, given)? {
                pos.push(Pos::Node(k));
                coordinates.push((a.name.clone(), a.values[k]));
                continue;
            }
            let Some(x) = given else {
                if n == 1 {
                    pos.push(Pos::Node(0));
                    coordinates.push((a.name.clone(), min));
                    continue;
                }
                return Err(InterpError::MissingCoordinate {
                    axis: a.name.clone(),
                    min,
                    max,
                });
            };
            let bad = |reason: &str| InterpError::BadCoordinate {
                axis: a.name.clone(),
                value: x,
                reason: reason.to_string(),
            };
            if !x.is_finite() {
                return Err(bad("not finite"));
            }
            if a.name == SOMMERFELD && !(x > 0.0) {
                return Err(bad("a Sommerfeld number must be positive"));
            }
            coordinates.push((a.name.clone(), x));
            if let Some(k) = a.values.iter().position(|&v| v == x) {
                pos.push(Pos::Node(k));
                continue;
            }
            if n == 1 {
                if !opts.allow_extrapolation {
                    return Err(InterpError::SingleValue {
                        axis: a.name.clone(),
                        value: x,
                        only: min,
                    });
                }
                pos.push(Pos::Node(0));
                continue;
            }
            if (x < min || x > max) && !opts.allow_extrapolation {
                return Err(InterpError::OutsideAxis {
                    axis: a.name.clone(),
                    value: x,
                    min,
                    max,
                });
            }
            let u = if a.name == SOMMERFELD { x.ln() } else { x };
            // The cell [i, i+1] holding u (the end cells beyond the axis).
            let i = c[1..n - 1].iter().take_while(|&&ck| ck <= u).count();
            pos.push(Pos::Cell { i, u });
        }
        Ok(Location {
            pos,
            method: opts.method,
            coordinates,
        })
    }

    /// On an axis of [`EXACT_AXES`]: the node of coordinate `given` (the single value
    /// where none is given), or the error that names the values and what they code. `None`
    /// for the other axes.
    fn exact_node(&self, a: &Axis, given: Option<f64>) -> Result<Option<usize>, InterpError> {
        if !EXACT_AXES.contains(&a.name.as_str()) {
            return Ok(None);
        }
        let node = match given {
            None if a.values.len() == 1 => Some(0),
            None => None,
            Some(x) => a.values.iter().position(|&v| v == x),
        };
        if node.is_some() {
            return Ok(node);
        }
        let meaning = match self
            .table
            .attribute(crate::family::cavitation_axis::VALUES_ATTRIBUTE)
        {
            Some(v) => format!("cavitation models ({v})"),
            None => {
                "cavitation models (named in the HDF5 table's root attribute cavitation_values)"
                    .into()
            }
        };
        Err(InterpError::NotAValue {
            axis: a.name.clone(),
            given: given.map_or("no coordinate".into(), |x| {
                format!("{x} is not one of its values")
            }),
            values: list(a.values.iter().map(|v| v.to_string())),
            meaning,
        })
    }

    /// Interpolate `quantity` at `point` (see the module docs).
    pub fn interpolate(
        &self,
        quantity: &str,
        point: &[(&str, f64)],
        opts: &Options,
    ) -> Result<f64, InterpError> {
        let loc = self.locate(point, opts)?;
        self.eval(quantity, &loc)
    }

    /// Evaluate `quantity` at a located point.
    pub fn eval(&self, quantity: &str, loc: &Location) -> Result<f64, InterpError> {
        let q = self
            .quantity(quantity)
            .ok_or_else(|| InterpError::UnknownQuantity {
                name: quantity.to_string(),
                available: list(self.table.quantities.iter().map(|q| &q.name)),
            })?;
        Ok(self.eval_dim(&q.values, loc, 0, 0))
    }

    /// The statuses other than `ok` of the nodes that the linear stencil of `loc` touches
    /// (the corners of its cell), without repeats: why an interpolated value is NaN.
    pub fn failed_nodes(&self, loc: &Location) -> Vec<String> {
        let mut flats = vec![0usize];
        let shape = self.table.shape();
        for (d, p) in loc.pos.iter().enumerate() {
            let ks: Vec<usize> = match *p {
                Pos::Node(k) => vec![k],
                Pos::Cell { i, .. } => vec![i, i + 1],
            };
            flats = flats
                .iter()
                .flat_map(|&f| {
                    let n = shape[d];
                    ks.iter().map(move |&k| f * n + k)
                })
                .collect();
        }
        let mut out: Vec<String> = Vec::new();
        for f in flats {
            let s = &self.table.status[f];
            if crate::table::is_failure(s) && !out.contains(s) {
                out.push(s.clone());
            }
        }
        out
    }

    /// Interpolate along axes `d..` at the block of flat offset `base` (row-major: the
    /// offset of node k of axis d is `(base * n_d + k)` for the next level).
    fn eval_dim(&self, values: &[f64], loc: &Location, d: usize, base: usize) -> f64 {
        let Some(&p) = loc.pos.get(d) else {
            return values[base];
        };
        let n = self.table.axes[d].values.len();
        let at = |k: usize| self.eval_dim(values, loc, d + 1, base * n + k);
        match p {
            Pos::Node(k) => at(k),
            Pos::Cell { i, u } => {
                let x = &self.coords[d];
                let cubic = loc.method == Method::MonotoneCubic
                    && self.table.axes[d].name != SOMMERFELD
                    && n > 2;
                if !cubic {
                    return linear(x[i], x[i + 1], at(i), at(i + 1), u);
                }
                let lo = i.saturating_sub(1);
                let hi = (i + 2).min(n - 1);
                let ys: Vec<f64> = (lo..=hi).map(at).collect();
                pchip_cell(&x[lo..=hi], &ys, i - lo, u)
            }
        }
    }
}

#[cfg(test)]
mod tests;
