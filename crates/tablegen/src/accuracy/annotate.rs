//! The estimates in a table: the HDF5 datasets `err_<quantity>`, the CSV column `err_max`
//! (the last before `status`), the grid of each point of a table refined to a target
//! accuracy, and the root attributes that say how the estimates were made.

use super::estimate::{PointErrors, PER_ROW, STATIC_NAMES};
use super::Refinement;
use crate::table::{is_failure, Quantity, Table};
use bearing_geometry::GridSpec;

/// The CSV column of a row's estimate.
pub const ERR_MAX: &str = "err_max";

/// Prefix of the estimate datasets.
pub const ERR_PREFIX: &str = "err_";

/// Root attribute: the rule of the estimates.
pub const ERROR_ESTIMATE_ATTRIBUTE: &str = "error_estimate";

/// Root attribute of a table refined per point: the target (`solver.accuracy`).
pub const ACCURACY_ATTRIBUTE: &str = "accuracy_target";

/// Root attribute of a table refined per point: the grids used, with their point counts.
pub const GRIDS_ATTRIBUTE: &str = "grids";

/// The rule of the estimates, as stored in the tables.
pub const RULE: &str = "from two coarser grids H ~ 2h and HH ~ 4h (circumferential spacing ratios r1 = H/h, r2 = HH/H; d1 = q_h - q_H, d2 = q_H - q_HH): err = 1.25 max(|d1| / (r1^p - 1), |d2| / (r1^p (r2^p - 1))), p observed from d2/d1 and clamped to [1, 2], p = 1 where d1 and d2 differ in sign; coefficients relative to the largest |coefficient| of their matrix (K or B) in the row, entries of a full matrix (<m>_full_<i>_<j>) to its largest |entry|, per-pad values (<name>_<pad>) to their largest over the pads, other values to their own magnitude (attitude_deg: to at least 1 deg; a zero value: NaN); NaN: no estimate (a coarse point failed); see docs/error-estimates.md";

/// Per-point outcome of the estimates: the errors (None where the point failed or was not
/// computed) and the grid the point's values come from.
pub struct Estimates {
    pub errors: Vec<Option<PointErrors>>,
    pub grids: Vec<Option<GridSpec>>,
}

fn quantity(name: String, description: String, unit: &str, values: Vec<f64>) -> Quantity {
    Quantity {
        name,
        unit: unit.into(),
        description,
        values,
    }
}

/// A value per table row from each point's errors (`get(errors, row in point)`); NaN for
/// failed rows.
fn per_row(
    table: &Table,
    est: &Estimates,
    nf: usize,
    get: &dyn Fn(&PointErrors, usize) -> f64,
) -> Vec<f64> {
    (0..table.status.len())
        .map(|r| {
            let e = est.errors.get(r / nf).and_then(Option::as_ref);
            match e {
                Some(e) if !is_failure(&table.status[r]) => get(e, r % nf),
                _ => f64::NAN,
            }
        })
        .collect()
}

fn describe(name: &str) -> String {
    format!("estimated relative discretization error of {name} (see the root attribute {ERROR_ESTIMATE_ATTRIBUTE}; NaN: no estimate)")
}

/// Add the estimate datasets, the `err_max` column and the attributes to `table`
/// (`nf` rows per equilibrium point).
///
/// Order: the estimates of the values every table has, `err_max` (and the grids of a table
/// refined to a target) stand before the family's HDF5-only values, the estimates of those
/// after them; so the quantities of a shard that computed no point (which has no family
/// values) are a prefix of those of a shard that did ([`crate::merge`] fills in the rest).
pub fn annotate(table: &mut Table, refinement: &Refinement, est: &Estimates, nf: usize) {
    let nf = nf.max(1);
    let n_extras = family_extras(table);
    let mut known = Vec::new();
    let names: Vec<String> = table.quantities.iter().map(|q| q.name.clone()).collect();
    for (k, name) in STATIC_NAMES.iter().enumerate() {
        if names.iter().any(|n| n == name) {
            let v = per_row(table, est, nf, &|e, _| e.statics[k].1);
            known.push(quantity(
                format!("{ERR_PREFIX}{name}"),
                describe(name),
                "1",
                v,
            ));
        }
    }
    for (i, name) in PER_ROW.iter().enumerate() {
        let v = per_row(table, est, nf, &|e, a| e.per_row[a][i]);
        known.push(quantity(
            format!("{ERR_PREFIX}{name}"),
            describe(name),
            "1",
            v,
        ));
    }
    let v = per_row(table, est, nf, &|e, a| e.max_coefficient(a));
    known.push(quantity(
        ERR_MAX.into(),
        "the row's largest estimated coefficient error, each relative to the largest |coefficient| of its matrix (K or B); NaN: no estimate".into(),
        "1",
        v,
    ));
    if let Refinement::Target { accuracy, .. } = refinement {
        known.extend(grid_quantities(table, est, nf));
        grid_attributes(table, est, *accuracy);
    }
    let mut extras: Vec<Quantity> = Vec::new();
    let extra_names: Vec<String> = table.quantities[table.quantities.len() - n_extras..]
        .iter()
        .map(|q| q.name.clone())
        .collect();
    for (k, name) in extra_names.iter().enumerate() {
        // By name: points may carry different extras (rows at rest beside running ones,
        // whose extras also supply columns of the table: assemble::family_values).
        let v = per_row(table, est, nf, &|e, _| {
            match e.extras.get(k) {
                Some(x) if x.0 == *name => Some(x.1),
                _ => e.extras.iter().find(|x| x.0 == *name).map(|x| x.1),
            }
            .unwrap_or(f64::NAN)
        });
        extras.push(quantity(
            format!("{ERR_PREFIX}{name}"),
            describe(name),
            "1",
            v,
        ));
    }
    let at = table.quantities.len() - n_extras;
    table.quantities.splice(at..at, known);
    table.quantities.extend(extras);
    table.csv_columns.push(ERR_MAX.into());
    table
        .attributes
        .push((ERROR_ESTIMATE_ATTRIBUTE.into(), RULE.into()));
}

/// The number of the family's HDF5-only values at the end of `table`'s quantities: those
/// after the last of the quantities every journal table has (the dimensionless and
/// dimensional columns). Counted on the table, not on a point's extras: a point's extras
/// may also supply columns of the table (a multirecess row at rest gives its physical
/// coefficients so), and those are no HDF5-only values.
fn family_extras(table: &Table) -> usize {
    use crate::assemble::{columns, dimensional};
    let standard = |n: &str| {
        columns::STATIC_COLUMNS.iter().any(|c| c.name == n)
            || columns::COEFF_COLUMNS.iter().any(|c| c.name == n)
            || dimensional::STATIC.iter().any(|c| c.name == n)
            || dimensional::COEFFICIENTS.iter().any(|c| c.0 == n)
            || [
                "sommerfeld",
                "eccentricity",
                "freq_ratio",
                "frequency_hz",
                "load_n",
                "speed_rpm",
                "wfr",
                "mcrit",
            ]
            .contains(&n)
    };
    table
        .quantities
        .iter()
        .rev()
        .take_while(|q| !standard(&q.name))
        .count()
}

/// `"129 x 65"`.
pub fn grid_text(g: &GridSpec) -> String {
    format!("{} x {}", g.circumferential, g.axial)
}

/// The grids used by the points of `est`, in increasing size, with their point counts.
pub fn grids_used(grids: &[Option<GridSpec>]) -> Vec<(GridSpec, usize)> {
    let mut used: Vec<(GridSpec, usize)> = Vec::new();
    for g in grids.iter().flatten() {
        match used.iter_mut().find(|(u, _)| u == g) {
            Some((_, n)) => *n += 1,
            None => used.push((*g, 1)),
        }
    }
    used.sort_by_key(|(g, _)| (g.circumferential, g.axial));
    used
}

/// The nodes of a grid in one direction.
type NodesOf = fn(&GridSpec) -> usize;

/// The per-point grid datasets of a table refined to a target.
fn grid_quantities(table: &Table, est: &Estimates, nf: usize) -> Vec<Quantity> {
    let per: [(&str, NodesOf); 2] = [
        ("circumferential", |g| g.circumferential),
        ("axial", |g| g.axial),
    ];
    per.iter()
        .map(|(what, get)| {
            let values = (0..table.status.len())
                .map(|r| {
                    let g = est.grids.get(r / nf).copied().flatten();
                    g.map_or(f64::NAN, |g| get(&g) as f64)
                })
                .collect();
            quantity(
                format!("grid_{what}"),
                format!("{what} nodes per land of the grid the point was solved on (refined to solver.accuracy); NaN: not computed"),
                "1",
                values,
            )
        })
        .collect()
}

/// The root attributes of a table refined to `accuracy`.
fn grid_attributes(table: &mut Table, est: &Estimates, accuracy: f64) {
    table
        .attributes
        .push((ACCURACY_ATTRIBUTE.into(), format!("{accuracy}")));
    let used: Vec<String> = grids_used(&est.grids)
        .iter()
        .map(|(g, n)| format!("{} ({n} points)", grid_text(g)))
        .collect();
    table
        .attributes
        .push((GRIDS_ATTRIBUTE.into(), used.join(", ")));
    if let Some((_, v)) = table.attributes.iter_mut().find(|(k, _)| k == "grid") {
        *v = format!("refined per point to solver.accuracy = {accuracy} (nodes per land, circumferential x axial; per point: grid_circumferential, grid_axial): {}", used.join(", "));
    }
}
