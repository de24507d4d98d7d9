//! Static solves (Gumbel, Swift-Stieber) and Lund's perturbation solves.
//!
//! Swift-Stieber is the linear complementarity problem `p >= 0, w = A p - b >= 0, p w = 0`,
//! solved by a primal-dual active-set method: with the cavitated set `C` fixed, solve the
//! reduced SPD system (one Cholesky factorization with the shared symbolic analysis); then
//! move free nodes with `p < -tol max|p|` into `C` and cavitated nodes with
//! `w < -tol max|b|` out of it; stop when the set no longer changes. For an M-matrix this
//! terminates in a few iterations; a warm start (the set of a nearby solution) usually needs
//! one or two. (With injection the operator is symmetric positive definite but no longer an
//! M-matrix; started from the full film the iteration still settles in a handful of steps.)
//! On return every free node has `p >= -tol max|p|` and every cavitated node
//! `w >= -tol max|b|` (`tol` = [`LcpOptions::tol`]).
//!
//! - [`lcp`]: the static solve (Gumbel, or the Swift-Stieber active-set iteration started
//!   from a coarse grid's set);
//! - [`perturb`]: Lund's perturbation solves and the port responses of an injected film;
//! - [`dense`]: the perturbation problem as dense matrices, for independent checks (it does
//!   not mirror the cut-volume boundary of [`front`]);
//! - [`front`]: the cut-control-volume rupture boundary ([`LcpOptions::cut_volume_rupture`]).

mod anderson;
mod dense;
mod front;
#[cfg(test)]
mod injection_tests;
mod lcp;
#[cfg(test)]
mod ordering_bench;
mod perturb;
mod rupture;
mod update;

pub use dense::{DenseOrifice, DenseSystem};
pub use front::cut_volume_statistics_on_this_thread;
pub use lcp::factorizations_on_this_thread;

pub use perturb::Perturbation;
pub use update::DEFAULT_SET_UPDATE;

use crate::assembly::Pattern;
use crate::grid::{Field, Grid};
use crate::inject::Woodbury;
use std::sync::Arc;

/// Cavitation condition of a static solve.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cavitation {
    /// Half-Sommerfeld: solve the linear problem, then discard negative pressures.
    Gumbel,
    /// Reynolds (Swift-Stieber): `p >= 0` with zero gradient at rupture, as a complementarity
    /// problem.
    SwiftStieber,
}

/// Options of the Swift-Stieber active-set iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LcpOptions {
    /// Most active-set iterations (each one factorization).
    pub max_iterations: usize,
    /// Relative tolerance of the complementarity conditions.
    pub tol: f64,
    /// When the set has not settled after `max_iterations`: return the last iterate
    /// (with [`StaticSolution::settled`] false and the updated set as its warm start) instead
    /// of an error. An outer Newton iteration uses this to update the journal position and the
    /// active set together, one factorization per iteration.
    pub return_unsettled: bool,
    /// Locate the rupture boundary inside its cell and hold the perturbation pressures at
    /// zero there (a cut-cell Dirichlet condition) instead of on the first cavitated node, and
    /// give the static stencil ghost values there (see the `rupture` module docs and
    /// docs/rupture-boundary.md). Applies to settled solutions without injection. Off by
    /// default (see [`with_subcell_rupture_default`]).
    pub subcell_rupture: bool,
    /// The cut-control-volume rupture boundary (the `front` module, docs/rupture-boundary.md
    /// "Cut control volumes"): the crossings of the free boundary with the rows are unknowns
    /// beside the pressures, solved by a bordered Newton from the settled first-order
    /// solution; the perturbation solves are the exact derivatives of that discrete problem,
    /// and the cut volumes' weights are carried as nodal values of [`StaticSolution::p`].
    /// Applies to settled solutions without injection on uniform non-periodic grids with the
    /// simple topology (else the first-order solution is kept, counted by
    /// [`cut_volume_statistics_on_this_thread`]); takes precedence over `subcell_rupture`. Off
    /// by default (see [`with_cut_volume_rupture_default`]).
    pub cut_volume_rupture: bool,
    /// One step of iterative refinement after every linear solve of the static problem
    /// (the residual in the difference form of the fluxes, one more triangular solve). For
    /// films whose face conductances differ by orders of magnitude (deep recesses, 1e6
    /// times the land's) fed through held ports: there the forward error of the solve put
    /// a noise of ~1e-9 of the force on the solution, ~1e-13 after refinement
    /// (tests/deep_film_refinement.rs). Off by default (it changes other films' results at
    /// round-off, and their goldens hold near-zero values at that level).
    pub refine: bool,
    /// Most nodes by which an active-set step's set may differ from the set of the last
    /// numeric factorization and still be solved on it, by a capacitance correction of
    /// those nodes (exact to round-off: the `update` module, tests/set_update.rs); beyond,
    /// the step is refactored. 0 (the default): a factorization per step. 16
    /// ([`DEFAULT_SET_UPDATE`]) is what the multirecess closure uses. Off by default only
    /// because it moves, at round-off, values of other families' goldens that are zero by
    /// symmetry (cross-couplings of tilting pads with chambers, 1e-7 of the direct ones),
    /// beyond `compare`'s relative tolerance on them.
    pub max_set_update: usize,
}

impl Default for LcpOptions {
    fn default() -> Self {
        LcpOptions {
            max_iterations: 60,
            tol: 1e-10,
            return_unsettled: false,
            subcell_rupture: SUBCELL_DEFAULT.with(|c| c.get()),
            cut_volume_rupture: CUT_VOLUME_DEFAULT.with(|c| c.get()),
            refine: false,
            max_set_update: 0,
        }
    }
}

thread_local! {
    /// [`LcpOptions::subcell_rupture`] of [`LcpOptions::default`] on this thread.
    static SUBCELL_DEFAULT: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
    /// [`LcpOptions::cut_volume_rupture`] of [`LcpOptions::default`] on this thread.
    static CUT_VOLUME_DEFAULT: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Run `f` with [`LcpOptions::default`] asking for the cut-volume rupture boundary (`on`) or
/// not on this thread (as [`with_subcell_rupture_default`]); the previous default is restored
/// afterwards. Off by default.
pub fn with_cut_volume_rupture_default<R>(on: bool, f: impl FnOnce() -> R) -> R {
    struct Restore(bool);
    impl Drop for Restore {
        fn drop(&mut self) {
            CUT_VOLUME_DEFAULT.with(|c| c.set(self.0));
        }
    }
    let _restore = Restore(CUT_VOLUME_DEFAULT.with(|c| c.replace(on)));
    f()
}

/// Run `f` with [`LcpOptions::default`] asking for the sub-cell rupture boundary (`on`) or
/// not on this thread, so that a caller whose library builds its own options (a bearing
/// model's equilibrium iteration) can use it; the previous default is restored afterwards.
/// The default is off: the sub-cell boundary does not yet reach second order for every
/// coefficient on two-dimensional films (docs/rupture-boundary.md).
pub fn with_subcell_rupture_default<R>(on: bool, f: impl FnOnce() -> R) -> R {
    struct Restore(bool);
    impl Drop for Restore {
        fn drop(&mut self) {
            SUBCELL_DEFAULT.with(|c| c.set(self.0));
        }
    }
    let _restore = Restore(SUBCELL_DEFAULT.with(|c| c.replace(on)));
    f()
}

/// A converged static solution on one domain, holding the factorization of its operator so
/// that perturbation solves cost only triangular solves.
#[derive(Debug, Clone)]
pub struct StaticSolution {
    pattern: Arc<Pattern>,
    film: Field,
    cavitation: Cavitation,
    /// Pressure at every node (Dirichlet values on the edges; zero where cavitated).
    pub p: Vec<f64>,
    /// The linear solution before negative pressures were discarded (Gumbel); equal to `p`
    /// for Swift-Stieber.
    p_linear: Vec<f64>,
    /// Cavitated flag per unknown: the active set to warm-start from (all false for Gumbel).
    active: Vec<bool>,
    /// The set the factorization was made with (equal to `active` once settled).
    factored: Vec<bool>,
    /// Cavitated (zero-pressure, non-Dirichlet) flag per node.
    pub cavitated: Vec<bool>,
    /// Factorizations of this grid that this solve performed.
    pub factorizations: usize,
    /// Factorizations of the coarser grids used to find the starting cavitation set (each
    /// a quarter or half the size of the next finer one).
    pub coarse_factorizations: usize,
    /// Active-set steps of this grid solved by a correction of an existing factorization
    /// for a few changed nodes instead of a new factorization (see the `update` module).
    pub set_updates: usize,
    /// Whether the perturbation solves use the sub-cell rupture boundary
    /// ([`LcpOptions::subcell_rupture`]).
    subcell: bool,
    /// Whether the active set satisfied the complementarity conditions (always true for
    /// Gumbel and unless [`LcpOptions::return_unsettled`] was asked for).
    pub settled: bool,
    factor: update::Factor,
    /// Orifices and ports, with the Woodbury factors of the factored set.
    woodbury: Option<Woodbury>,
    /// Static port pressures (solver units), one per port of the injection.
    pub port_pressures: Vec<f64>,
    /// Static orifice flows into the film (solver flow units, whole film), one per orifice.
    pub orifice_flows: Vec<f64>,
    /// The converged cut-volume state ([`LcpOptions::cut_volume_rupture`]) with the factors
    /// its perturbation solves use.
    front: Option<Arc<front::Front>>,
}

impl StaticSolution {
    /// The grid of the solution.
    pub fn grid(&self) -> &Grid {
        &self.pattern.grid
    }

    /// The film thickness the solution was computed for.
    pub fn film(&self) -> &Field {
        &self.film
    }

    /// The cavitation condition used.
    pub fn cavitation(&self) -> Cavitation {
        self.cavitation
    }

    /// The active (cavitated) set per unknown, to warm-start a nearby solve.
    pub fn active_set(&self) -> &[bool] {
        &self.active
    }

    /// The sub-cell rupture boundary: one point `(theta, zbar)` per face joining a free node
    /// to a cavitated one (empty unless the perturbation solves use it: Swift-Stieber,
    /// settled, no injection, [`LcpOptions::subcell_rupture`]).
    pub fn rupture_points(&self) -> Vec<(f64, f64)> {
        rupture::points(&self.pattern, &self.rupture_cuts())
    }

    /// Whether this solution uses the cut-volume rupture boundary
    /// ([`LcpOptions::cut_volume_rupture`]; false where it fell back).
    pub fn uses_cut_volumes(&self) -> bool {
        self.front.is_some()
    }

    /// The cut faces the perturbation solves use (see [`StaticSolution::rupture_points`]).
    fn rupture_cuts(&self) -> Vec<rupture::Cut> {
        if self.front.is_some()
            || self.cavitation != Cavitation::SwiftStieber
            || !self.subcell
            || !self.settled
            || self.woodbury.is_some()
        {
            return Vec::new();
        }
        rupture::cuts(&self.pattern, &self.p, &self.factored)
    }

    /// Film force on the journal `[Fx, Fy] = -sum p (cos, sin) dA` (dimensionless,
    /// `dA = dtheta dzbar`).
    pub fn force(&self) -> [f64; 2] {
        crate::integrate::force(self.grid(), &self.p)
    }
}
