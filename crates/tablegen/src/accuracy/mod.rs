//! Estimated discretization errors beside every value of a table, and tables refined per
//! point to a target accuracy (`solver.accuracy`); docs/error-estimates.md gives the rule,
//! how it was verified and the measured figures.
//!
//! Every equilibrium point is solved on the table's grid `h` and on two coarser grids
//! `H` and `HH` of about half and a quarter of the intervals each way ([`ladder`]); the
//! sweep does this for every family alike. For a value `q`, with the circumferential
//! spacing ratios `r1 = H / h`, `r2 = HH / H` and the differences `d1 = q_h - q_H`,
//! `d2 = q_H - q_HH`, the estimate of the error of `q_h` is ([`estimate::three_grid`])
//!
//! ```text
//! err(q_h) = 1.25 max( |d1| / (r1^p - 1),  |d2| / (r1^p (r2^p - 1)) )
//! ```
//!
//! with the order `p` observed from `d2 / d1` and clamped to [1, 2], and `p = 1` where `d1`
//! and `d2` have opposite signs. Order 1 is that of the discrete Swift-Stieber rupture
//! boundary, whose error oscillates as the boundary crosses the nodes (so one pair of grids
//! can agree by chance: the second pair guards against it, and an oscillation shows as a
//! change of sign); order 2 that of the five-point scheme in a smooth film; 1.25 is the
//! safety factor of Roache's Grid Convergence Index for three grids.
//!
//! Relative errors ([`estimate`]): a coefficient's relative to the largest |coefficient|
//! of its matrix (K or B) in the same row, a static value's relative to its own magnitude,
//! a family value's relative to the largest of its full matrix or of its pads.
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
    Target {
        accuracy: f64,
        ladder: Vec<GridSpec>,
    },
}

impl Refinement {
    /// Whether the sweep estimates errors.
    pub fn estimates(&self) -> bool {
        !matches!(self, Refinement::Off)
    }
}
