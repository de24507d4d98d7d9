//! Merging the shards of a sharded sweep into the table of the whole sweep.
//!
//! `sweep --shard K/N` ([`crate::sweep::run_shard`]) writes a table of the full shape in
//! which only the equilibrium points `p` with `p % N == K` are computed; the other rows hold
//! NaN and the status [`NOT_IN_SHARD`], and the root attribute [`SHARD_ATTRIBUTE`] is `"K/N"`.
//! [`merge`] checks that a set of such tables are the `N` shards of one sweep and joins them:
//!
//! - every table is a shard (has a valid `shard` attribute), and all have the same `N`;
//! - all come from the same tool version (`tool_version`) and config (`config`), and have the
//!   same name, axes (names, units, descriptions, values), quantities (names, units,
//!   descriptions, order), CSV columns and other root attributes;
//! - shards `0 .. N-1` are each present exactly once;
//! - every equilibrium point is computed by its owner and by no other shard. Rows are
//!   grouped by equilibrium point: the first `E` axes span the points (`E` is the root
//!   attribute [`EQUILIBRIUM_AXES_ATTRIBUTE`]), so flat row `r` belongs to point
//!   `p = r / m`, `m` the product of the lengths of the other axes, whose owner is `p % N`.
//!
//! The merged table takes each point's rows from its owner and drops the `shard` attribute.
//! It equals the table of the unsharded sweep field by field, so the writers of
//! [`crate::io`] produce byte-identical HDF5 and CSV files from it.
//!
//! Root attribute order: the sweep writes its root attributes in a fixed order, while
//! [`crate::io::read_hdf5_table`] returns them sorted by name (HDF5 does not keep the order).
//! The HDF5 file depends on that order, so the merged table puts them back in the order of
//! the sweep ([`crate::sweep::build_table`] for the shards' config), any attribute the sweep
//! does not write after them in the order of the first shard.
//!
//! ```
//! use tablegen::sweep::{run, run_shard, Shard};
//! let plan = tablegen::parse(r#"
//! [bearing]
//! type = "plain"
//! length-to-diameter = 0.5
//! [sweep]
//! eccentricity = [0.3, 0.6]
//! [solver]
//! grid = { circumferential = 24, axial = 9 }
//! [output]
//! name = "doc"
//! "#).unwrap();
//! let shards: Vec<_> = (0..2)
//!     .map(|index| run_shard(&plan, Some(Shard { index, count: 2 }), &|| ()).unwrap().table)
//!     .collect();
//! let merged = tablegen::merge::merge(&shards).unwrap();
//! assert_eq!(merged, run(&plan, &|| ()).unwrap().table);
//! ```

use std::collections::BTreeMap;
use std::fmt;

use crate::sweep::{build_table, EQUILIBRIUM_AXES_ATTRIBUTE, NOT_IN_SHARD, SHARD_ATTRIBUTE};
use crate::table::{Quantity, Table};

/// A shard table among the tables given to [`merge`]: its position in the slice (0-based)
/// and its shard `index` of `count`. Displays as `table 2 (shard 1/3)`, the table counted
/// from 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ShardRef {
    /// Position of the table in the slice given to [`merge`] (0-based).
    pub position: usize,
    /// `K` of its `shard` attribute `K/N`.
    pub index: usize,
    /// `N` of its `shard` attribute `K/N`.
    pub count: usize,
}

impl fmt::Display for ShardRef {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "table {} (shard {}/{})",
            self.position + 1,
            self.index,
            self.count
        )
    }
}

/// Why a set of tables cannot be merged. Tables are named by their position in the slice
/// given to [`merge`], counted from 1 (`table 2`), and their shard (`shard 1/3`);
/// [`MergeError::positions`] lists the positions an error is about, so that a caller can
/// name the files.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MergeError {
    /// The slice is empty.
    #[error("no shard tables to merge")]
    NoShards,
    /// A whole table (without a `shard` attribute) among the shards.
    #[error(
        "table {} ({name:?}) is a whole table, not a shard: it has no {SHARD_ATTRIBUTE:?} root \
         attribute (shards are the files <name>.shard-K-of-N.h5 that `sweep --shard K/N` writes)",
        position + 1
    )]
    NotAShard { position: usize, name: String },
    /// A `shard` attribute that is not `K/N` with `0 <= K < N`.
    #[error(
        "table {} has an invalid {SHARD_ATTRIBUTE:?} root attribute {value:?} (expected K/N with 0 <= K < N)",
        position + 1
    )]
    InvalidShardAttribute { position: usize, value: String },
    /// A shard lacks a root attribute that merging needs (`config`, `tool_version`,
    /// `equilibrium_axes`).
    #[error("{shard} has no {attribute:?} root attribute")]
    MissingAttribute { shard: ShardRef, attribute: String },
    /// The shards were written by different versions of the tool.
    #[error(
        "the shards come from different tool versions: {first} has tool_version {first_version:?}, \
         {other} has {other_version:?}"
    )]
    ToolVersionDiffers {
        first: ShardRef,
        other: ShardRef,
        first_version: String,
        other_version: String,
    },
    /// The shards come from different configs (the `config` attribute, the whole config
    /// text); `line` is the first line (from 1) where they differ.
    #[error(
        "the shards come from different configs: {first} and {other} differ at line {line} of \
         the config: {first_line:?} against {other_line:?}"
    )]
    ConfigDiffers {
        first: ShardRef,
        other: ShardRef,
        line: usize,
        first_line: String,
        other_line: String,
    },
    /// The shards were cut into different numbers of shards.
    #[error(
        "the shards come from sweeps cut into different numbers of shards: {first} is one of {}, \
         {other} one of {}",
        first.count,
        other.count
    )]
    ShardCountDiffers { first: ShardRef, other: ShardRef },
    /// The shards agree on version and config but not on the table layout or another root
    /// attribute (`what` names it).
    #[error("the shards differ in {what}: {first} has {first_value}, {other} has {other_value}")]
    LayoutDiffers {
        first: ShardRef,
        other: ShardRef,
        what: String,
        first_value: String,
        other_value: String,
    },
    /// A shard table whose quantities or status do not have one entry per row.
    #[error("{shard} is inconsistent: {reason}")]
    Inconsistent { shard: ShardRef, reason: String },
    /// A shard is given more than once.
    #[error(
        "shard {index}/{count} is given more than once: tables {}",
        list(&positions.iter().map(|p| p + 1).collect::<Vec<_>>())
    )]
    DuplicateShard {
        index: usize,
        count: usize,
        positions: Vec<usize>,
    },
    /// Some of the shards `0 .. count-1` are missing.
    #[error(
        "{} of {count} missing (sweep --shard K/{count} writes <name>.shard-K-of-{count}.h5): \
         given {}",
        if missing.len() == 1 { format!("shard {}", missing[0]) } else { format!("shards {}", list(missing)) },
        if present.is_empty() { "none".to_string() } else { list(present) }
    )]
    MissingShards {
        count: usize,
        missing: Vec<usize>,
        present: Vec<usize>,
    },
    /// The `equilibrium_axes` attribute is not a number of leading axes of the table.
    #[error(
        "{shard} has an invalid {EQUILIBRIUM_AXES_ATTRIBUTE:?} root attribute {value:?} \
         (expected a number of leading axes, 0 to {axes})"
    )]
    InvalidEquilibriumAxes {
        shard: ShardRef,
        value: String,
        axes: usize,
    },
    /// A shard did not compute a point it owns (its rows have the status
    /// [`NOT_IN_SHARD`]).
    #[error(
        "{shard} does not hold equilibrium point {point}, which it owns (point p belongs to shard \
         p % {}): row {row} has the status {NOT_IN_SHARD:?}",
        shard.count
    )]
    OwnedPointMissing {
        shard: ShardRef,
        point: usize,
        row: usize,
    },
    /// A shard holds a point (status or value) that belongs to another shard.
    #[error(
        "{shard} holds equilibrium point {point}, which belongs to shard {owner}/{}: row {row} has \
         {detail}",
        shard.count
    )]
    ForeignPoint {
        shard: ShardRef,
        point: usize,
        owner: usize,
        row: usize,
        detail: String,
    },
}

impl MergeError {
    /// Positions (0-based, in the slice given to [`merge`]) of the tables the error is
    /// about, in the order the message names them.
    pub fn positions(&self) -> Vec<usize> {
        match self {
            MergeError::NoShards => Vec::new(),
            MergeError::NotAShard { position, .. }
            | MergeError::InvalidShardAttribute { position, .. } => vec![*position],
            MergeError::MissingAttribute { shard, .. }
            | MergeError::InvalidEquilibriumAxes { shard, .. }
            | MergeError::Inconsistent { shard, .. }
            | MergeError::OwnedPointMissing { shard, .. }
            | MergeError::ForeignPoint { shard, .. } => vec![shard.position],
            MergeError::ToolVersionDiffers { first, other, .. }
            | MergeError::ConfigDiffers { first, other, .. }
            | MergeError::ShardCountDiffers { first, other }
            | MergeError::LayoutDiffers { first, other, .. } => {
                vec![first.position, other.position]
            }
            MergeError::DuplicateShard { positions, .. } => positions.clone(),
            MergeError::MissingShards { .. } => Vec::new(),
        }
    }
}

/// `0, 1, 2`.
fn list(items: &[usize]) -> String {
    items
        .iter()
        .map(usize::to_string)
        .collect::<Vec<_>>()
        .join(", ")
}

/// Parse a `shard` attribute `K/N` (0 <= K < N).
fn parse_shard(value: &str) -> Option<(usize, usize)> {
    let (k, n) = value.split_once('/')?;
    let k: usize = k.trim().parse().ok()?;
    let n: usize = n.trim().parse().ok()?;
    (n > 0 && k < n).then_some((k, n))
}

/// The first line (from 1) where two texts differ, with both lines (`""` past the end).
fn first_difference(a: &str, b: &str) -> (usize, String, String) {
    let mut la = a.lines();
    let mut lb = b.lines();
    let mut line = 1;
    loop {
        match (la.next(), lb.next()) {
            (Some(x), Some(y)) if x == y => line += 1,
            (None, None) => {
                // Same lines: the line endings or the final newline differ.
                let what = "(the same lines; line endings or the final newline differ)";
                return (line - 1, what.to_string(), what.to_string());
            }
            (x, y) => {
                return (
                    line,
                    x.unwrap_or("").to_string(),
                    y.unwrap_or("").to_string(),
                )
            }
        }
    }
}

/// Short form of a list of floats for messages: `[0.1, 0.2, 0.4]` (at most 8 values).
fn show_values(v: &[f64]) -> String {
    let shown: Vec<String> = v.iter().take(8).map(|x| format!("{x}")).collect();
    let more = if v.len() > 8 {
        format!(", ... ({} values)", v.len())
    } else {
        String::new()
    };
    format!("[{}{more}]", shown.join(", "))
}

/// Bit-exact equality of two float slices (NaN equals NaN of the same bits).
fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// Compare the layout and attributes of `t` (shard `other`) with the first shard `t0`.
fn check_same_layout(
    t0: &Table,
    first: ShardRef,
    t: &Table,
    other: ShardRef,
) -> Result<(), MergeError> {
    let differs = |what: String, a: String, b: String| MergeError::LayoutDiffers {
        first,
        other,
        what,
        first_value: a,
        other_value: b,
    };
    if t.name != t0.name {
        return Err(differs(
            "the table name".into(),
            format!("{:?}", t0.name),
            format!("{:?}", t.name),
        ));
    }
    let names = |t: &Table| -> Vec<String> { t.axes.iter().map(|a| a.name.clone()).collect() };
    if names(t) != names(t0) {
        return Err(differs(
            "the axes".into(),
            format!("{:?}", names(t0)),
            format!("{:?}", names(t)),
        ));
    }
    for (a0, a) in t0.axes.iter().zip(&t.axes) {
        if !same_bits(&a0.values, &a.values) {
            return Err(differs(
                format!("the values of axis {:?}", a.name),
                show_values(&a0.values),
                show_values(&a.values),
            ));
        }
        if a0.unit != a.unit {
            return Err(differs(
                format!("the unit of axis {:?}", a.name),
                format!("{:?}", a0.unit),
                format!("{:?}", a.unit),
            ));
        }
        if a0.description != a.description {
            return Err(differs(
                format!("the description of axis {:?}", a.name),
                format!("{:?}", a0.description),
                format!("{:?}", a.description),
            ));
        }
    }
    let qnames =
        |t: &Table| -> Vec<String> { t.quantities.iter().map(|q| q.name.clone()).collect() };
    if qnames(t) != qnames(t0) {
        return Err(differs(
            "the quantities".into(),
            format!("{:?}", qnames(t0)),
            format!("{:?}", qnames(t)),
        ));
    }
    for (q0, q) in t0.quantities.iter().zip(&t.quantities) {
        if q0.unit != q.unit {
            return Err(differs(
                format!("the unit of quantity {:?}", q.name),
                format!("{:?}", q0.unit),
                format!("{:?}", q.unit),
            ));
        }
        if q0.description != q.description {
            return Err(differs(
                format!("the description of quantity {:?}", q.name),
                format!("{:?}", q0.description),
                format!("{:?}", q.description),
            ));
        }
    }
    if t.csv_columns != t0.csv_columns {
        return Err(differs(
            "the CSV columns".into(),
            format!("{:?}", t0.csv_columns),
            format!("{:?}", t.csv_columns),
        ));
    }
    // Every other root attribute (the shard attribute excepted), in any order.
    let attrs = |t: &Table| -> BTreeMap<String, String> {
        t.attributes
            .iter()
            .filter(|(k, _)| k != SHARD_ATTRIBUTE)
            .cloned()
            .collect()
    };
    let (m0, m) = (attrs(t0), attrs(t));
    for key in m0.keys().chain(m.keys()) {
        let (v0, v) = (m0.get(key), m.get(key));
        if v0 != v {
            let show = |v: Option<&String>| match v {
                Some(s) => format!("{s:?}"),
                None => "none".to_string(),
            };
            return Err(differs(
                format!("the root attribute {key:?}"),
                show(v0),
                show(v),
            ));
        }
    }
    Ok(())
}

/// Root attribute names in the order the sweep writes them, for the config text `config`
/// (`None` if the config does not parse with this version).
fn sweep_attribute_order(config: &str) -> Option<Vec<String>> {
    let plan = crate::config::parse(config).ok()?;
    Some(
        build_table(&plan, &[])
            .attributes
            .into_iter()
            .map(|(k, _)| k)
            .collect(),
    )
}

/// What a merged table holds, for the command's summary.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MergeSummary {
    /// Equilibrium points (rows of the table's leading equilibrium axes).
    pub points: usize,
    pub rows: usize,
    /// Failed equilibrium points by reason (the status of a point's first row).
    pub failures: BTreeMap<String, usize>,
}

impl MergeSummary {
    /// The number of failed equilibrium points.
    pub fn failed(&self) -> usize {
        self.failures.values().sum()
    }
}

/// The equilibrium points of `merged` and its failed points by reason: the first `E`
/// axes (root attribute [`EQUILIBRIUM_AXES_ATTRIBUTE`], 0 when absent) span the points.
pub fn summary(merged: &Table) -> MergeSummary {
    let rows = merged.len();
    let eq_axes = merged
        .attribute(EQUILIBRIUM_AXES_ATTRIBUTE)
        .and_then(|v| v.trim().parse::<usize>().ok())
        .unwrap_or(0)
        .min(merged.axes.len());
    let per_point: usize = merged.axes[eq_axes..]
        .iter()
        .map(|a| a.values.len())
        .product();
    let per_point = per_point.max(1);
    let points = rows / per_point;
    let mut failures: BTreeMap<String, usize> = BTreeMap::new();
    for p in 0..points {
        let s = merged.status[p * per_point].as_str();
        if crate::table::is_failure(s) {
            *failures.entry(s.to_string()).or_insert(0) += 1;
        }
    }
    MergeSummary {
        points,
        rows,
        failures,
    }
}

/// A shard that computed no point (more shards than points, or only failed points) lacks
/// the HDF5-only quantities named after a computed point: give it the richest shard's
/// extra quantities, all NaN, as the whole sweep writes for such rows.
fn pad_shards(shards: &[Table]) -> Vec<Table> {
    // The HDF5-only quantities are named after a computed point: a shard that computed none
    // (more shards than points, or only failed points) has only the common ones. Give it the
    // richest shard's extra quantities, all NaN, as the whole sweep writes for such rows.
    let richest = shards.iter().fold(&shards[0], |a, t| {
        if t.quantities.len() > a.quantities.len() {
            t
        } else {
            a
        }
    });
    shards
        .iter()
        .map(|t| {
            let n = t.quantities.len();
            let computed_none = t
                .status
                .iter()
                .all(|s| s == NOT_IN_SHARD || crate::table::is_failure(s));
            let prefix = richest.quantities[..n.min(richest.quantities.len())]
                .iter()
                .zip(&t.quantities)
                .all(|(a, b)| a.name == b.name);
            if n < richest.quantities.len() && computed_none && prefix {
                let mut t2 = t.clone();
                for q in &richest.quantities[n..] {
                    t2.quantities.push(Quantity {
                        values: vec![f64::NAN; t.status.len()],
                        ..q.clone()
                    });
                }
                t2
            } else {
                t.clone()
            }
        })
        .collect()
}

/// Every table is a shard: its `shard` attribute.
fn shard_refs(shards: &[Table]) -> Result<Vec<ShardRef>, MergeError> {
    let mut refs = Vec::with_capacity(shards.len());
    for (position, t) in shards.iter().enumerate() {
        let value = t
            .attribute(SHARD_ATTRIBUTE)
            .ok_or_else(|| MergeError::NotAShard {
                position,
                name: t.name.clone(),
            })?;
        let (index, count) =
            parse_shard(value).ok_or_else(|| MergeError::InvalidShardAttribute {
                position,
                value: value.to_string(),
            })?;
        refs.push(ShardRef {
            position,
            index,
            count,
        });
    }
    Ok(refs)
}

/// A root attribute the merge needs.
fn required(t: &Table, r: ShardRef, attribute: &str) -> Result<String, MergeError> {
    t.attribute(attribute)
        .map(str::to_string)
        .ok_or_else(|| MergeError::MissingAttribute {
            shard: r,
            attribute: attribute.to_string(),
        })
}

/// The shards come from one sweep: tool version, config, shard count and layout. Returns
/// the config.
fn check_same_sweep(shards: &[Table], refs: &[ShardRef]) -> Result<String, MergeError> {
    let (t0, r0) = (&shards[0], refs[0]);
    let version0 = required(t0, r0, "tool_version")?;
    let config0 = required(t0, r0, "config")?;
    for (t, &r) in shards.iter().zip(refs).skip(1) {
        let version = required(t, r, "tool_version")?;
        if version != version0 {
            return Err(MergeError::ToolVersionDiffers {
                first: r0,
                other: r,
                first_version: version0,
                other_version: version,
            });
        }
    }
    for (t, &r) in shards.iter().zip(refs).skip(1) {
        let config = required(t, r, "config")?;
        if config != config0 {
            let (line, first_line, other_line) = first_difference(&config0, &config);
            return Err(MergeError::ConfigDiffers {
                first: r0,
                other: r,
                line,
                first_line,
                other_line,
            });
        }
    }
    for &r in &refs[1..] {
        if r.count != r0.count {
            return Err(MergeError::ShardCountDiffers {
                first: r0,
                other: r,
            });
        }
    }
    for (t, &r) in shards.iter().zip(refs).skip(1) {
        check_same_layout(t0, r0, t, r)?;
    }
    Ok(config0)
}

/// The position of the table of each shard index, each index present exactly once.
fn owner_tables(refs: &[ShardRef]) -> Result<Vec<usize>, MergeError> {
    let count = refs[0].count;
    let mut by_index: Vec<Vec<usize>> = vec![Vec::new(); count];
    for r in refs {
        by_index[r.index].push(r.position);
    }
    if let Some((index, positions)) = by_index.iter().enumerate().find(|(_, p)| p.len() > 1) {
        return Err(MergeError::DuplicateShard {
            index,
            count,
            positions: positions.clone(),
        });
    }
    let missing: Vec<usize> = (0..count).filter(|&k| by_index[k].is_empty()).collect();
    if !missing.is_empty() {
        let present = (0..count).filter(|&k| !by_index[k].is_empty()).collect();
        return Err(MergeError::MissingShards {
            count,
            missing,
            present,
        });
    }
    Ok(by_index.iter().map(|p| p[0]).collect())
}

/// Rows per equilibrium point: the product of the axes after the equilibrium axes.
fn rows_per_point(t0: &Table, r0: ShardRef) -> Result<usize, MergeError> {
    let value = required(t0, r0, EQUILIBRIUM_AXES_ATTRIBUTE)?;
    let naxes = t0.axes.len();
    let eq_axes = value
        .trim()
        .parse::<usize>()
        .ok()
        .filter(|&e| e <= naxes)
        .ok_or_else(|| MergeError::InvalidEquilibriumAxes {
            shard: r0,
            value: value.clone(),
            axes: naxes,
        })?;
    Ok(t0.axes[eq_axes..].iter().map(|a| a.values.len()).product())
}

/// Every point computed by its owner and by no other shard.
fn check_ownership(
    shards: &[Table],
    refs: &[ShardRef],
    rows_per_point: usize,
) -> Result<(), MergeError> {
    let (rows, count) = (shards[0].len(), refs[0].count);
    for (t, &r) in shards.iter().zip(refs) {
        let inconsistent = |what: &str, n: usize| MergeError::Inconsistent {
            shard: r,
            reason: format!("{what} has {n} entries, the table has {rows} rows"),
        };
        if t.status.len() != rows {
            return Err(inconsistent("the status", t.status.len()));
        }
        if let Some(q) = t.quantities.iter().find(|q| q.values.len() != rows) {
            return Err(inconsistent(
                &format!("quantity {:?}", q.name),
                q.values.len(),
            ));
        }
        for row in 0..rows {
            let point = row / rows_per_point;
            let owner = point % count;
            let not_in_shard = t.status[row] == NOT_IN_SHARD;
            if owner == r.index {
                if not_in_shard {
                    return Err(MergeError::OwnedPointMissing {
                        shard: r,
                        point,
                        row,
                    });
                }
            } else if !not_in_shard {
                return Err(MergeError::ForeignPoint {
                    shard: r,
                    point,
                    owner,
                    row,
                    detail: format!("the status {:?}", t.status[row]),
                });
            } else if let Some(q) = t.quantities.iter().find(|q| !q.values[row].is_nan()) {
                return Err(MergeError::ForeignPoint {
                    shard: r,
                    point,
                    owner,
                    row,
                    detail: format!("{} = {} where NaN is expected", q.name, q.values[row]),
                });
            }
        }
    }

    Ok(())
}

/// Merge the shards of one sharded sweep (in any order) into the table of the whole sweep;
/// see the module documentation for the checks. The result equals the table of the
/// unsharded sweep field by field.
pub fn merge(shards: &[Table]) -> Result<Table, MergeError> {
    if shards.is_empty() {
        return Err(MergeError::NoShards);
    }
    let padded = pad_shards(shards);
    let shards = &padded[..];
    let refs = shard_refs(shards)?;
    let config0 = check_same_sweep(shards, &refs)?;
    let owner_table = owner_tables(&refs)?;
    let (t0, r0) = (&shards[0], refs[0]);
    let rows_per_point = rows_per_point(t0, r0)?;
    check_ownership(shards, &refs, rows_per_point)?;
    let (rows, count) = (t0.len(), r0.count);

    // Each point's rows from its owner.
    let template = &shards[owner_table[0]];
    let mut merged = template.clone();
    for row in 0..rows {
        let owner = (row / rows_per_point) % count;
        let src = &shards[owner_table[owner]];
        for (q, sq) in merged.quantities.iter_mut().zip(&src.quantities) {
            q.values[row] = sq.values[row];
        }
        merged.status[row].clone_from(&src.status[row]);
    }

    // Drop the shard attribute; put the others in the order the sweep writes them.
    let mut attributes: Vec<(String, String)> = template
        .attributes
        .iter()
        .filter(|(k, _)| k != SHARD_ATTRIBUTE)
        .cloned()
        .collect();
    if let Some(order) = sweep_attribute_order(&config0) {
        let rank = |k: &str| order.iter().position(|o| o == k).unwrap_or(order.len());
        // Stable: attributes the sweep does not write keep their relative order, after it.
        attributes.sort_by_key(|(k, _)| rank(k));
    }
    merged.attributes = attributes;
    Ok(merged)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::{Axis, Quantity};

    /// A synthetic shard `index/count` of a table with `points` equilibrium points and 2
    /// frequencies (the values of point p are p).
    fn shard(index: usize, count: usize, points: usize) -> Table {
        let nf = 2;
        let mut values = Vec::new();
        let mut status = Vec::new();
        for p in 0..points {
            for _ in 0..nf {
                if p % count == index {
                    values.push(p as f64);
                    status.push("ok".to_string());
                } else {
                    values.push(f64::NAN);
                    status.push(NOT_IN_SHARD.to_string());
                }
            }
        }
        Table {
            name: "t".into(),
            axes: vec![
                Axis {
                    name: "eccentricity".into(),
                    unit: "1".into(),
                    description: "e/C".into(),
                    values: (0..points).map(|p| 0.1 * (p + 1) as f64).collect(),
                },
                Axis {
                    name: "freq_ratio".into(),
                    unit: "1".into(),
                    description: "w/W".into(),
                    values: vec![1.0, 2.0],
                },
            ],
            quantities: vec![Quantity {
                name: "kxx".into(),
                unit: "1".into(),
                description: "k".into(),
                values,
            }],
            status,
            csv_columns: vec!["eccentricity".into(), "freq_ratio".into(), "kxx".into()],
            attributes: vec![
                ("config".into(), "a = 1\nb = 2\n".into()),
                ("tool_version".into(), "bearing-tables 0.1.0".into()),
                (EQUILIBRIUM_AXES_ATTRIBUTE.into(), "1".into()),
                (SHARD_ATTRIBUTE.into(), format!("{index}/{count}")),
            ],
        }
    }

    fn set_attr(t: &mut Table, k: &str, v: &str) {
        t.attributes.iter_mut().find(|(n, _)| n == k).unwrap().1 = v.into();
    }

    #[test]
    fn merges_in_any_order() {
        let shards = vec![shard(2, 3, 7), shard(0, 3, 7), shard(1, 3, 7)];
        let m = merge(&shards).unwrap();
        let want: Vec<f64> = (0..7).flat_map(|p| [p as f64, p as f64]).collect();
        assert_eq!(m.quantities[0].values, want);
        assert!(m.status.iter().all(|s| s == "ok"));
        assert!(m.attribute(SHARD_ATTRIBUTE).is_none());
        // More shards than points: the empty shards merge too.
        let shards: Vec<Table> = (0..4).map(|k| shard(k, 4, 2)).collect();
        assert_eq!(
            merge(&shards).unwrap().quantities[0].values,
            [0.0, 0.0, 1.0, 1.0]
        );
    }

    #[test]
    fn refuses_bad_sets() {
        assert_eq!(merge(&[]), Err(MergeError::NoShards));
        let e = merge(&[shard(0, 3, 5), shard(2, 3, 5)]).unwrap_err();
        assert!(e.to_string().contains("shard 1 of 3 missing"), "{e}");
        let e = merge(&[shard(0, 2, 5), shard(1, 2, 5), shard(1, 2, 5)]).unwrap_err();
        assert!(
            matches!(e, MergeError::DuplicateShard { index: 1, .. }),
            "{e}"
        );
        assert_eq!(e.positions(), vec![1, 2]);
        let mut whole = shard(0, 1, 5);
        whole.attributes.retain(|(k, _)| k != SHARD_ATTRIBUTE);
        let e = merge(&[shard(0, 2, 5), whole]).unwrap_err();
        assert!(
            e.to_string().contains("is a whole table, not a shard"),
            "{e}"
        );
        let e = merge(&[shard(0, 2, 5), shard(1, 3, 5)]).unwrap_err();
        assert!(matches!(e, MergeError::ShardCountDiffers { .. }), "{e}");
        let mut other = shard(1, 2, 5);
        set_attr(&mut other, "config", "a = 1\nb = 3\n");
        let e = merge(&[shard(0, 2, 5), other]).unwrap_err();
        assert!(e.to_string().contains("line 2"), "{e}");
        assert!(e.to_string().contains("b = 3"), "{e}");
        let mut other = shard(1, 2, 5);
        set_attr(&mut other, "tool_version", "bearing-tables 9.9.9");
        let e = merge(&[shard(0, 2, 5), other]).unwrap_err();
        assert!(e.to_string().contains("9.9.9"), "{e}");
        let mut bad = shard(1, 2, 5);
        set_attr(&mut bad, SHARD_ATTRIBUTE, "2/2");
        assert!(matches!(
            merge(&[shard(0, 2, 5), bad]),
            Err(MergeError::InvalidShardAttribute { position: 1, .. })
        ));
        let mut bad = shard(1, 2, 5);
        bad.axes[0].values[3] = 0.45;
        let e = merge(&[shard(0, 2, 5), bad]).unwrap_err();
        assert!(e.to_string().contains("axis \"eccentricity\""), "{e}");
    }

    #[test]
    fn checks_ownership() {
        let mut bad = shard(1, 2, 5);
        bad.status[2] = NOT_IN_SHARD.into();
        let e = merge(&[shard(0, 2, 5), bad]).unwrap_err();
        assert!(
            matches!(
                e,
                MergeError::OwnedPointMissing {
                    point: 1,
                    row: 2,
                    ..
                }
            ),
            "{e}"
        );
        let mut bad = shard(1, 2, 5);
        bad.status[0] = "ok".into();
        let e = merge(&[shard(0, 2, 5), bad]).unwrap_err();
        assert!(
            matches!(
                e,
                MergeError::ForeignPoint {
                    point: 0,
                    owner: 0,
                    ..
                }
            ),
            "{e}"
        );
        let mut bad = shard(1, 2, 5);
        bad.quantities[0].values[1] = 0.0;
        let e = merge(&[shard(0, 2, 5), bad]).unwrap_err();
        assert!(
            e.to_string().contains("kxx = 0 where NaN is expected"),
            "{e}"
        );
        // Two leading axes span the points: 10 points of one row each.
        let mut shards = vec![shard(0, 2, 5), shard(1, 2, 5)];
        for s in &mut shards {
            set_attr(s, EQUILIBRIUM_AXES_ATTRIBUTE, "2");
        }
        assert!(matches!(
            merge(&shards),
            Err(MergeError::ForeignPoint {
                point: 1,
                owner: 1,
                ..
            })
        ));
        for s in &mut shards {
            set_attr(s, EQUILIBRIUM_AXES_ATTRIBUTE, "3");
        }
        assert!(matches!(
            merge(&shards),
            Err(MergeError::InvalidEquilibriumAxes { .. })
        ));
    }
}
