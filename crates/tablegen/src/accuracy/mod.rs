//! Estimated discretization errors beside every value of a table, and tables refined per
//! point to a target accuracy (`solver.accuracy`); docs/error-estimates.md gives the rule,
//! how it was verified and the measured figures.
//!
//! Every equilibrium point is solved on the table's grid `h` and on two coarser grids
//! `H` and `HH` of about half and a quarter of the nodes each way ([`ladder`]); the
//! sweep does this for every family alike. For a value `q`, with the circumferential
//! spacing ratios `r1 = H / h` and `r2 = HH / H`, the estimate of the error of `q_h` is
//! ([`estimate::first_order`])
//!
//! ```text
//! err(q_h) = max( |q_h - q_H| / (r1 - 1),  |q_H - q_HH| / (r1 (r2 - 1)) )
//! ```
//!
//! the error of a first-order scheme (`e = C h`) from each of the two grid pairs, the
//! larger of the two. First order because the discrete Swift-Stieber rupture boundary is
//! resolved to first order (with an error that oscillates as the boundary crosses the
//! nodes, so a single pair of grids can agree by chance); the second pair guards against
//! such a chance agreement. Where the error is second order the estimate is pessimistic by
//! up to 3 (measured figures in the doc).
//!
//! Relative errors ([`estimate`]): a coefficient's relative to the largest |coefficient|
//! of its matrix (K or B) in the same row, a static value's relative to its own magnitude.
//! An estimate that cannot be formed (a coarse point failed, a coarse grid below the
//! smallest grid, an infinite value on one grid only) is NaN; it never fails its row.

pub mod annotate;
pub mod estimate;
pub mod ladder;
pub mod solve;

use bearing_geometry::GridSpec;

/// How a sweep estimates its discretization errors.
#[derive(Debug, Clone, PartialEq)]
pub enum Refinement {
    /// The table's grid only, no estimate (`solver.error-estimate = false`).
    Off,
    /// The table's grid, estimated from two coarser grids ([`ladder::coarser`]).
    Estimate,
    /// Each point refined along `ladder` until its estimate meets `accuracy`
    /// (`solver.accuracy`): the first grid whose row's `err_max` is at most the target, or
    /// the last grid.
    Target { accuracy: f64, ladder: Vec<GridSpec> },
}

impl Refinement {
    /// Whether the sweep estimates errors.
    pub fn estimates(&self) -> bool {
        !matches!(self, Refinement::Off)
    }
}
