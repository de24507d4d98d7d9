//! Evaluate a [`Plan`]: every equilibrium point in parallel (rayon), then the
//! frequency axis by small algebra, into a [`Table`].
//!
//! Each point is solved on its own from the same starting guess, so the result does not
//! depend on the number of threads or on the order in which points finish: the output is
//! bit-for-bit the same for any thread count.

use crate::accuracy::{self, annotate::Estimates, solve::Solvers, Refinement};
use crate::config::{Plan, Rotation};
use crate::family::PointRow;
use crate::table::Table;
use bearing_geometry::GeometryError;
use rayon::prelude::*;
use std::collections::BTreeMap;

pub use crate::assemble::finite::NON_FINITE;
pub use crate::assemble::{
    build_table, DEFINITIONS, EQUILIBRIUM_AXES_ATTRIBUTE, FRAME, FRICTION_MODEL,
};
pub use crate::family::Coefficients;
pub use crate::table::SATURATED;

/// Outcome of a sweep: the table and a summary.
#[derive(Debug, Clone)]
pub struct SweepResult {
    pub table: Table,
    /// Equilibrium points solved.
    pub points: usize,
    /// Failed equilibrium points by reason kind.
    pub failures: BTreeMap<String, usize>,
    /// Total factorizations over all points (on every grid of their estimates).
    pub factorizations: usize,
    /// The estimates: the worst `err_max` of the valid rows, the points without one, the
    /// grids the points' values come from.
    pub accuracy: AccuracySummary,
}

/// What a sweep's summary says of its discretization errors.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct AccuracySummary {
    /// The largest `err_max` over the `ok` rows (None: no estimate).
    pub worst: Option<f64>,
    /// The largest `err_max` over the [`SATURATED`] rows of an active table (None: none):
    /// their coefficients are held at the valve's linear-range limit, where the coarse
    /// grids may saturate at other gains, so it is reported apart.
    pub worst_saturated: Option<f64>,
    /// Valid rows without an estimate (a coarse point failed).
    pub unavailable: usize,
    /// Valid rows whose estimate exceeds `solver.accuracy` (at the last grid of the ladder).
    pub above_target: usize,
    /// Grids the computed points' values come from, with their point counts.
    pub grids: Vec<(bearing_geometry::GridSpec, usize)>,
}

/// The summary of a table's `err_max` column.
fn accuracy_summary(
    plan: &Plan,
    table: &Table,
    grids: &[Option<bearing_geometry::GridSpec>],
) -> AccuracySummary {
    let mut s = AccuracySummary {
        grids: accuracy::annotate::grids_used(grids),
        ..AccuracySummary::default()
    };
    let Some(q) = table
        .quantities
        .iter()
        .find(|q| q.name == accuracy::annotate::ERR_MAX)
    else {
        return s;
    };
    let target = match plan.refinement {
        Refinement::Target { accuracy, .. } => accuracy,
        _ => f64::INFINITY,
    };
    for (r, &e) in q.values.iter().enumerate() {
        if crate::table::is_failure(&table.status[r]) {
            continue;
        }
        if e.is_nan() {
            s.unavailable += 1;
            continue;
        }
        let worst = if table.status[r] == SATURATED {
            &mut s.worst_saturated
        } else {
            &mut s.worst
        };
        *worst = Some(worst.map_or(e, |w: f64| w.max(e)));
        s.above_target += usize::from(e > target);
    }
    s
}

/// Kind of a failure, for the summary.
fn failure_kind(e: &GeometryError) -> &'static str {
    match e {
        GeometryError::Invalid(_) => "invalid input",
        GeometryError::Reynolds(_) => "Reynolds solver failed",
        GeometryError::NotConverged { .. } => "equilibrium did not converge",
        GeometryError::OutsideClearance { .. } => "no equilibrium inside the clearance",
        GeometryError::NoLoad { .. } => "no load capacity",
    }
}

/// Add to `failures` the points with a row that the table builder failed for a non-finite
/// value ([`crate::assemble::finite`]).
fn count_non_finite(table: &Table, rows_per_point: usize, failures: &mut BTreeMap<String, usize>) {
    let mut points: Vec<usize> = (0..table.status.len())
        .filter(|&r| table.status[r].starts_with(NON_FINITE))
        .map(|r| r / rows_per_point.max(1))
        .collect();
    points.dedup();
    if !points.is_empty() {
        *failures.entry(NON_FINITE.to_string()).or_insert(0) += points.len();
    }
}

/// A deterministic share of a table's equilibrium points: point `i` (its index along the
/// equilibrium axes, row-major) belongs to shard `index` of `count` when
/// `i % count == index`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    /// Whether equilibrium point `point` belongs to this shard.
    pub fn owns(&self, point: usize) -> bool {
        point % self.count == self.index
    }
}

/// `status` of the rows of points that a shard does not compute.
pub const NOT_IN_SHARD: &str = "not computed in this shard";

/// Root attribute of a table whose coefficients hold for one running speed (rpm) only
/// (actively lubricated bearings among them).
pub const ACTIVE_SPEED_ATTRIBUTE: &str = crate::actuation::SPEED_ATTRIBUTE;

/// Root attribute naming the shard of a shard table (`"K/N"`); absent in a whole table.
pub const SHARD_ATTRIBUTE: &str = "shard";

/// Run the sweep. `progress` is called once per finished equilibrium point (from worker
/// threads).
pub fn run(plan: &Plan, progress: &(dyn Fn() + Sync)) -> Result<SweepResult, GeometryError> {
    run_shard(plan, None, progress)
}

/// Run the share `shard` of the sweep (all of it for `None`). The table has every row; the
/// rows of points outside the shard hold NaN and the status [`NOT_IN_SHARD`], and the root
/// attribute [`SHARD_ATTRIBUTE`] says which shard it is. `SweepResult::points` counts the
/// points computed.
pub fn run_shard(
    plan: &Plan,
    shard: Option<Shard>,
    progress: &(dyn Fn() + Sync),
) -> Result<SweepResult, GeometryError> {
    let speeds = plan.speeds_rad_s();
    let grids = accuracy::solve::grids(plan);
    let solvers = Solvers::new(plan, &speeds, &grids)?;
    let n = plan.n_equilibrium_points();
    let owned: Vec<usize> = (0..n)
        .filter(|&i| shard.is_none_or(|s| s.owns(i)))
        .collect();
    let mut estimates = Estimates {
        errors: vec![None; n],
        grids: vec![None; n],
    };
    let results: Vec<(usize, Result<PointRow, GeometryError>, usize)> = owned
        .par_iter()
        .map(|&i| {
            let solved = solvers.solve(&plan.point(i));
            // A machine turning from y towards x was solved as its mirror image (the
            // estimates are magnitudes, the same in both frames).
            let r = solved
                .row
                .map(|(row, f)| match plan.operating.map(|o| o.rotation) {
                    Some(Rotation::YToX) => (row.mirrored(), f),
                    _ => (row, f),
                });
            progress();
            (i, r, solved.errors, solved.grid)
        })
        .collect::<Vec<_>>()
        .into_iter()
        .map(|(i, r, errors, grid)| {
            estimates.errors[i] = errors;
            estimates.grids[i] = r.is_ok().then_some(grid);
            match r {
                Ok((row, f)) => (i, Ok(row), f),
                Err(e) => (i, Err(e), 0),
            }
        })
        .collect();
    let mut failures = BTreeMap::new();
    for (_, r, _) in &results {
        if let Err(e) = r {
            *failures.entry(failure_kind(e).to_string()).or_insert(0) += 1;
        }
    }
    let factorizations = results.iter().map(|(_, _, f)| f).sum();
    let mut rows: Vec<Result<PointRow, String>> = vec![Err(NOT_IN_SHARD.to_string()); n];
    for (i, r, _) in results {
        rows[i] = r.map_err(|e| e.to_string());
    }
    let mut table = build_table(plan, &rows);
    count_non_finite(&table, plan.n_algebra_points(), &mut failures);
    if plan.refinement.estimates() {
        accuracy::annotate::annotate(
            &mut table,
            &plan.refinement,
            &estimates,
            plan.n_algebra_points(),
        );
    }
    let accuracy = accuracy_summary(plan, &table, &estimates.grids);
    if let Some(s) = shard {
        table.attributes.push((
            SHARD_ATTRIBUTE.to_string(),
            format!("{}/{}", s.index, s.count),
        ));
    }
    Ok(SweepResult {
        table,
        points: owned.len(),
        failures,
        factorizations,
        accuracy,
    })
}
