//! Mass-conserving cavitation (Jakobsson-Floberg-Olsson / Elrod-Adams) on one domain.
//!
//! # Model
//!
//! Two fields per node: the pressure `p >= 0` and the film fraction `theta in [0, 1]` (the
//! share of the gap filled with liquid), with the complementarity condition
//! `p (1 - theta) = 0`: in the full film `theta = 1` and `p >= 0` is unknown, in the cavity
//! `p = 0` and `theta <= 1` is unknown. One equation, mass conservation, holds everywhere
//! (dimensionless as in [`crate::assembly`]):
//!
//! ```text
//! -d/dtheta(h^3 dp/dtheta) - a d/dz(h^3 dp/dz) + 6 d(theta h)/dtheta + 12 theta dh/dtau = 0
//! ```
//!
//! The Couette flux `theta h / 2` is carried by the liquid share only; in the cavity the
//! pressure terms vanish and the liquid is advected at half the surface speed.
//!
//! # Discretization
//!
//! The same vertex-centred finite volumes, face conductances and sparsity pattern as the
//! Reynolds solver ([`crate::assembly`]). The balance of the control volume of unknown
//! node P (west neighbour W, east face e, west face w, row j):
//!
//! ```text
//! R_P = sum_f g_f (p_P - p_nb) + 6 dz_j (theta_P h_e - theta_W h_w) + 12 dth dz theta_P hdot_P
//! ```
//!
//! The Couette flux through a circumferential face is first-order upwind (the surface moves
//! towards +theta, so face e takes `theta_P`): the only choice that keeps the cavity's
//! transport monotone and `theta` in [0, 1]. The squeeze term of a steady solve is
//! quasi-static (`theta` frozen, `d(theta h)/dt ~ theta dh/dt`; see "Linearization"). Dirichlet nodes carry the
//! edge pressure and, for the leading edge of a pad, the supply film fraction
//! ([`Supply::leading`], 1 for a flooded groove). The trailing edge only receives flow.
//!
//! # Starved leading edge
//!
//! With a supply below full film (`Supply::leading < 1`) the leading edge of each row is in
//! one of two modes, chosen like the partition. *Starved*: its face carries the supply's
//! Couette flow `theta_s h / 2` and no pressure flow, the backflow `b` that the first node
//! pushes into the edge's half cell staying there (the edge's film fraction is
//! `theta_s + 2 b / (dz h)`). *Flooded*: the edge is full film at the groove pressure (as for
//! `theta_s = 1`). An edge is starved while that film fraction stays at or below one, and
//! flooded while its net inflow does not exceed the supply: one criterion, the backflow
//! against `(1 - theta_s) dz h / 2`. A supply above what the film takes thus gives the
//! flooded solution exactly, and a front next to the edge is resolved like any other
//! (without the rule the edge lost the backflow, a first-order error).
//!
//! # Solution: primal-dual active set
//!
//! Each unknown node is either *full* (`theta = 1`, unknown `p`) or *cavitated* (`p = 0`,
//! unknown `theta`). For a fixed partition the balances are linear in the unknowns: the column
//! of a full node holds the diffusion stencil (its 5-point column of `A`), the column of a
//! cavitated node its Couette coefficients (`6 dz h_e + 12 dth dz hdot` on its own row,
//! `-6 dz h_e` on its east neighbour's row), so every partition fits the 5-point pattern of
//! [`crate::assembly`]; one factorization solves it (see "Factorization"). The partition is
//! then updated by the signs of
//! the complementarity pair: a full node with `p < -tol max|p|` is cavitated, a cavitated node
//! with `theta > 1 + tol` is filled; stop when nothing changes. The solution then satisfies
//! `p >= -tol max|p|`, `theta <= 1 + tol` and every balance to round-off. This is Newton's
//! method on the semismooth equation `min(p, 1 - theta) = 0` with the universal variable
//! (Giacopini et al. 2010 write the same complementarity pair): each iteration one
//! factorization.
//!
//! # Factorization
//!
//! When no full node is fed by a cavitated west neighbour (no reformation front inside the
//! domain, as in a land whose cavity ends at a groove) the matrix is block lower triangular:
//! the full rows form the Swift-Stieber operator (symmetric positive definite, one Cholesky
//! with the Reynolds solver's symbolic analysis) and the cavity's film fractions follow by a
//! sweep in the direction of the surface motion (`factor` module). Otherwise the matrix is
//! not symmetric: one sparse LU, with a symbolic analysis made once per grid ([`Jfo::new`]).
//!
//! The cold start is the Swift-Stieber set of the same film (its Cholesky solves are cheap);
//! its rupture boundary is the JFO one in the limit (both put `p = dp/dn = 0` there), so the
//! active-set iteration mostly moves the reformation fronts.
//!
//! # Linearization
//!
//! At the converged partition the balances are smooth in the film and its rate: perturbing
//! the film by `dh` and its rate by `dhdot`, the first-order changes of the unknowns (`dp` in
//! the full film, `dtheta` in the cavity) solve `J dx = -dR/dh dh - dR/dhdot dhdot` with the
//! same factorization `J` of the last iteration: no new factorization. This is the exact derivative of the
//! discrete nonlinear forces as long as no node sits on its switch (`p = 0` and `theta = 1`
//! at once), which central differences of the nonlinear solve confirm
//! (`tests/jfo_linearization.rs`). The rupture and reformation fronts move through the
//! cavity's `dtheta`: a node next to a front changes its liquid share, the discrete front's
//! motion. These are the coefficients of the quasi-static squeeze term ([`JfoSolution::perturb`]):
//! the storage `12 h dtheta/dtau` of the cavity is left out. With it the coefficients depend
//! on the excitation frequency ([`JfoSolution::harmonic`], one complex LU per frequency);
//! the two agree where no film re-forms inside the domain. [`Jfo::step`] advances a film in
//! time (trapezoidal rule), the independent check of the harmonic linearization.

mod factor;
mod harmonic;
mod injection;
mod linear;
mod solve;
mod transient;

use crate::assembly::{Edges, Reynolds};
use crate::error::ReynoldsError;
use crate::grid::{Field, Grid};
use faer::sparse::linalg::solvers::SymbolicLu;
use faer::sparse::SymbolicSparseColMatRef;

pub use harmonic::HarmonicResponse;
pub use injection::{InjectedMassBalance, JfoInjectedSolution, PortResponse};
pub use linear::{FilmPerturbation, MassBalance};

/// A mass-conserving solver for one grid: the Reynolds solver's pattern and a symbolic LU
/// analysis of it, built once and shared by every solve (cheap to clone).
#[derive(Debug, Clone)]
pub struct Jfo {
    reynolds: Reynolds,
    symbolic: SymbolicLu<usize>,
}

/// What enters the film through a pad's leading edge.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Supply {
    /// Film fraction of the lubricant at the leading edge (1: a flooded groove).
    pub leading: f64,
}

impl Supply {
    /// A flooded groove: full film at the leading edge.
    pub fn flooded() -> Supply {
        Supply { leading: 1.0 }
    }
}

/// Options of the active-set iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JfoOptions {
    /// Most active-set iterations (each one LU factorization).
    pub max_iterations: usize,
    /// Relative tolerance of the complementarity conditions.
    pub tol: f64,
}

impl Default for JfoOptions {
    fn default() -> Self {
        JfoOptions {
            max_iterations: 60,
            tol: 1e-10,
        }
    }
}

/// A converged mass-conserving solution on one domain, holding the LU of its last partition
/// for the linearization.
#[derive(Debug, Clone)]
pub struct JfoSolution {
    reynolds: Reynolds,
    film: Field,
    hdot: Option<Field>,
    supply: Supply,
    edges: Edges,
    /// The fixed source of a time step's balances (None for a static solve).
    source: Option<Vec<f64>>,
    symbolic: SymbolicLu<usize>,
    /// Pressure at every node (edge values on the edges, zero in the cavity).
    pub p: Vec<f64>,
    /// Film fraction at every node (1 in the full film and on the edges, the supply fraction
    /// on a pad's leading edge).
    pub theta: Vec<f64>,
    /// Cavitated flag per unknown: the partition, to warm-start a nearby solve.
    cavitated: Vec<bool>,
    /// Per row: whether its leading edge is starved (its leading face carries the supply's
    /// Couette flow only).
    starved_rows: Vec<bool>,
    /// Active-set iterations (each one factorization of this grid).
    pub iterations: usize,
    /// How many of them were sparse LU factorizations (the others: Cholesky factorizations
    /// of the full block, see "Factorization" in the module docs).
    pub lu_factorizations: usize,
    /// Cholesky factorizations of the Swift-Stieber cold start (this grid and coarser ones).
    pub cold_start_factorizations: usize,
    factor: factor::Factor,
}

impl Jfo {
    /// The mass-conserving solver on the grid of `reynolds` (sharing its pattern): one
    /// symbolic LU analysis.
    pub fn new(reynolds: &Reynolds) -> Result<Jfo, ReynoldsError> {
        let pat = &*reynolds.pattern;
        let n = pat.node.len();
        let sym = SymbolicSparseColMatRef::new_checked(n, n, &pat.col_ptr, None, &pat.row_idx);
        let symbolic = SymbolicLu::try_new(sym)
            .map_err(|e| ReynoldsError::LuFactorization(format!("symbolic analysis: {e:?}")))?;
        Ok(Jfo {
            reynolds: reynolds.clone(),
            symbolic,
        })
    }

    /// The grid of the solver.
    pub fn grid(&self) -> &Grid {
        self.reynolds.grid()
    }

    /// The Reynolds solver whose pattern this one shares.
    pub fn reynolds(&self) -> &Reynolds {
        &self.reynolds
    }
}

impl JfoSolution {
    /// The grid of the solution.
    pub fn grid(&self) -> &Grid {
        self.reynolds.grid()
    }

    /// The film thickness the solution was computed for.
    pub fn film(&self) -> &Field {
        &self.film
    }

    /// The partition (cavitated flag per unknown), to warm-start a nearby solve.
    pub fn cavitated_set(&self) -> &[bool] {
        &self.cavitated
    }

    /// Cavitated (zero-pressure, film fraction below one) flag per node (edges false).
    pub fn cavitated_nodes(&self) -> Vec<bool> {
        let pat = &*self.reynolds.pattern;
        let mut v = vec![false; pat.grid.len()];
        for (u, &c) in self.cavitated.iter().enumerate() {
            v[pat.node[u]] = c;
        }
        v
    }

    /// Whether the last partition was factored by sparse LU (a reformation front inside the
    /// domain) rather than by the Cholesky factorization of its full block.
    pub fn factored_by_lu(&self) -> bool {
        self.factor.is_lu()
    }

    /// Film force on the journal `[Fx, Fy] = -sum p (cos, sin) dA`.
    pub fn force(&self) -> [f64; 2] {
        crate::integrate::force(self.grid(), &self.p)
    }
}
