//! The last guard of a table: a row whose status says its values are valid (`"ok"`,
//! [`SATURATED`]) holds finite values only. Whatever input got through validation and
//! overflowed inside a solve, such a row becomes a failed row: status
//! `non-finite result: <quantity> = <value>` naming its first non-finite quantity, and NaN
//! in every quantity, as any failed row.
//!
//! Not checked: the error estimates (`err_*`, [`crate::accuracy`]) and the grid of a point
//! refined to `solver.accuracy` (`grid_*`). A NaN estimate means that no estimate could be
//! made (a coarse-grid point failed) and never fails a row whose values are valid; the
//! sweep adds them after this guard has run, and the guard skips them when run again.

use crate::table::{is_failure, Table};

#[cfg(doc)]
use crate::table::SATURATED;

/// Quantities whose infinite value is a result, not an overflow: Lund's critical mass
/// (`mcrit = inf`: stable for any rotor mass).
pub const MAY_BE_INFINITE: &[&str] = &["mcrit"];

/// Quantities undefined, and written NaN, in a table of a journal at rest (root attribute
/// `at_rest`: multirecess hydrostatic tables, or rows at speed 0 of a speed axis):
/// `flow_in = Q / (R C N L)` divides by the speed, and so does `freq_ratio` = excitation /
/// running speed of a row over `frequency_hz`, and so does a thrust table's `load_number`.
/// That NaN is not an overflow.
pub const UNDEFINED_AT_REST: &[&str] = &["flow_in", "freq_ratio", "load_number"];

/// Start of the status of a row failed by this guard.
pub const NON_FINITE: &str = "non-finite result";

/// Prefixes of the quantities this guard does not check (see the module doc).
pub const NOT_CHECKED: &[&str] = &["err_", "grid_"];

/// The first quantity of row `r` whose value is not a valid result, with the value.
fn first_non_finite(table: &Table, r: usize) -> Option<(&str, f64)> {
    let at_rest = table.attribute("at_rest").is_some();
    let checked = |name: &str| !NOT_CHECKED.iter().any(|p| name.starts_with(p));
    table
        .quantities
        .iter()
        .filter(|q| checked(&q.name))
        .find_map(|q| {
            let x = q.values[r];
            let name = q.name.as_str();
            let allowed = (x == f64::INFINITY && MAY_BE_INFINITE.contains(&name))
                || (x.is_nan() && at_rest && UNDEFINED_AT_REST.contains(&name))
                || (x.is_nan() && crate::family::cavitation_axis::undefined_in_row(table, r, q));
            (!x.is_finite() && !allowed).then_some((name, x))
        })
}

/// Fail every valid-status row of `table` that holds a non-finite value; returns the rows
/// failed.
pub fn fail_non_finite(table: &mut Table) -> Vec<usize> {
    let mut failed = Vec::new();
    for r in 0..table.status.len() {
        if is_failure(&table.status[r]) {
            continue;
        }
        if let Some((name, x)) = first_non_finite(table, r) {
            table.status[r] = format!("{NON_FINITE}: {name} = {}", crate::number::num(x));
            failed.push(r);
        }
    }
    for q in &mut table.quantities {
        for &r in &failed {
            q.values[r] = f64::NAN;
        }
    }
    failed
}
