//! The in-memory table: axes, quantities over those axes, a status per point, and the
//! root attributes that make a file explain itself.
//!
//! Layout: a table with axes `a_0 .. a_{n-1}` of lengths `n_0 .. n_{n-1}` has
//! `n_0 * .. * n_{n-1}` points, stored in row-major (C) order: the last axis varies fastest.
//! Every quantity holds one `f64` per point in that order (NaN where a point failed), and
//! `status` holds one string per point (`"ok"` or the reason the point failed).
//!
//! The CSV writer emits one row per point with the columns named by [`Table::csv_columns`]
//! (each an axis or a quantity name) followed by `status`; the HDF5 writer emits every
//! quantity as an N-dimensional dataset with the axes attached as dimension scales.

/// One axis of a table (a 1-D coordinate such as `sommerfeld` or `freq_ratio`).
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    pub name: String,
    /// Unit string; `"1"` for dimensionless values.
    pub unit: String,
    pub description: String,
    pub values: Vec<f64>,
}

/// One tabulated quantity, one value per table point in row-major order.
#[derive(Debug, Clone, PartialEq)]
pub struct Quantity {
    pub name: String,
    /// Unit string; `"1"` for dimensionless values.
    pub unit: String,
    pub description: String,
    pub values: Vec<f64>,
}

/// A complete table as the sweep produces it and the writers consume it.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// Table name (the `[output] name` of the config); files are `<name>.h5` and `<name>.csv`.
    pub name: String,
    pub axes: Vec<Axis>,
    pub quantities: Vec<Quantity>,
    /// One entry per point, row-major: `"ok"` or the reason the point failed.
    pub status: Vec<String>,
    /// Column order of the CSV file (names of axes or quantities); `status` is always last
    /// and is not listed here.
    pub csv_columns: Vec<String>,
    /// Root attributes (name, text): `config`, `tool_version`, `frame`, ...
    pub attributes: Vec<(String, String)>,
}

impl Table {
    /// Axis lengths, in axis order.
    pub fn shape(&self) -> Vec<usize> {
        self.axes.iter().map(|a| a.values.len()).collect()
    }

    /// Number of table points (product of the axis lengths).
    pub fn len(&self) -> usize {
        self.axes.iter().map(|a| a.values.len()).product()
    }

    /// True when the table has no points.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Multi-index of the point with flat (row-major) index `flat`.
    pub fn unravel(&self, flat: usize) -> Vec<usize> {
        let shape = self.shape();
        let mut idx = vec![0; shape.len()];
        let mut rest = flat;
        for (d, &n) in shape.iter().enumerate().rev() {
            idx[d] = rest % n;
            rest /= n;
        }
        idx
    }

    /// The value of axis or quantity `name` at flat point index `flat`.
    pub fn value(&self, name: &str, flat: usize) -> Option<f64> {
        if let Some(q) = self.quantities.iter().find(|q| q.name == name) {
            return q.values.get(flat).copied();
        }
        let d = self.axes.iter().position(|a| a.name == name)?;
        let idx = self.unravel(flat);
        Some(self.axes[d].values[idx[d]])
    }

    /// Root attribute by name.
    pub fn attribute(&self, name: &str) -> Option<&str> {
        self.attributes
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }

    /// Number of points that failed (status neither `"ok"` nor [`SATURATED`]).
    pub fn failed_points(&self) -> usize {
        self.status.iter().filter(|s| is_failure(s)).count()
    }
}

/// A table read back from disk as flat columns (one value per point, row-major order),
/// the form that `compare` works on. Both readers (CSV and HDF5) produce it, so a CSV
/// and an HDF5 file of the same table compare equal.
#[derive(Debug, Clone, PartialEq)]
pub struct FlatTable {
    /// Column name and values, in file order (axes expanded to one value per point).
    pub columns: Vec<(String, Vec<f64>)>,
    pub status: Vec<String>,
}

impl FlatTable {
    /// Number of points (rows).
    pub fn len(&self) -> usize {
        self.status.len()
    }

    /// True when there are no rows.
    pub fn is_empty(&self) -> bool {
        self.status.is_empty()
    }

    /// Column values by name.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.columns
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_slice())
    }

    /// Flatten an in-memory table the way the readers present files.
    pub fn from_table(t: &Table) -> FlatTable {
        let n = t.len();
        let columns = t
            .csv_columns
            .iter()
            .map(|name| {
                let v = (0..n)
                    .map(|i| t.value(name, i).unwrap_or(f64::NAN))
                    .collect();
                (name.clone(), v)
            })
            .collect();
        FlatTable {
            columns,
            status: t.status.clone(),
        }
    }
}

/// `status` of a valid row whose valve voltage reached the limit of its linear range
/// (regions II and III of thesis figs. 4.1.2 and 4.1.3): its values are those of the limit.
pub const SATURATED: &str = "saturated";

/// Whether a row's `status` says the point failed (anything but `"ok"` and [`SATURATED`]).
pub fn is_failure(status: &str) -> bool {
    status != "ok" && status != SATURATED
}
