//! The harmonic linearization of a converged mass-conserving film at an excitation
//! frequency, with the cavity's storage.
//!
//! The time-dependent balances carry `12 dth dz d(theta h)/dtau`. For a small harmonic
//! motion `q = Re(q^ e^{j w tau})` of a coordinate whose film derivative is `dh`, its first
//! order is `j w 12 dth dz (theta0 dh + h0 dtheta)`. The first part is the quasi-static
//! squeeze term of [`JfoSolution::perturb`]. The second is the storage of the cavity, where
//! `dtheta` is an unknown. The complex responses solve
//!
//! ```text
//! (J + j w D) dx = -(dR/dh) dh - j w 12 dth dz theta0 dh,    D = 12 dth dz h0 on cavitated columns
//! ```
//!
//! This takes one complex sparse LU per frequency, on the symbolic analysis of the grid.
//! Without a reformation front inside the domain, the full rows do not see the cavity, and
//! the pressures (hence the forces) equal the quasi-static ones. With a front, the film
//! fraction arriving at the front lags the motion, and the coefficients depend on `w`.
//! `tests/jfo_harmonic.rs` checks this against time-stepped nonlinear solutions
//! ([`super::Jfo::step`]).

use super::factor::{column_coefficients, general_values};
use super::solve::{balances, coefficients};
use super::JfoSolution;
use crate::assembly::Entry;
use crate::error::ReynoldsError;
use crate::grid::Field;
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::Lu;
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{c64, Mat};

/// Complex first-order response to a unit complex amplitude of one coordinate, at every node:
/// the pressure (zero in the cavity and on the edges) and the film fraction (zero in the full
/// film and on the edges).
#[derive(Debug, Clone, PartialEq)]
pub struct HarmonicResponse {
    pub pressure: Vec<c64>,
    pub theta: Vec<c64>,
}

impl JfoSolution {
    /// Harmonic responses at the excitation frequency `omega` (in units of the running
    /// speed, `tau = Omega t`) to each coordinate whose film derivative `dh/dq` is given, the
    /// cavity's storage included (see the module docs). The film force per unit amplitude is
    /// the integral of `pressure`, and `-(K + j omega B)` for the frequency-dependent
    /// coefficients. Only for a steady solution (no film rate, no time step).
    pub fn harmonic(
        &self,
        dh: &[&Field],
        omega: f64,
    ) -> Result<Vec<HarmonicResponse>, ReynoldsError> {
        if self.hdot.is_some() || self.source.is_some() {
            return Err(ReynoldsError::Shape(
                "harmonic responses need a steady solution (no film rate)".into(),
            ));
        }
        let pat = &*self.reynolds.pattern;
        let g = &pat.grid;
        let nt = g.nt();
        let n = pat.node.len();
        let c = coefficients(pat, &self.film, None, &self.starved_rows);
        let cav = &self.cavitated;
        let (diag, own, east) = column_coefficients(pat, &c, &self.film, None, cav);
        let real = general_values(pat, &c, &diag, &own, &east, cav);
        let values: Vec<c64> = pat
            .entries
            .iter()
            .zip(&real)
            .map(|(&(col, e), &v)| {
                let m = pat.node[col];
                let storage = match e {
                    Entry::Diag if cav[col] => {
                        let (i, j) = (m % nt, m / nt);
                        12.0 * g.area(i, j) * self.film.node[m]
                    }
                    _ => 0.0,
                };
                c64::new(v, omega * storage)
            })
            .collect();
        let sym = SymbolicSparseColMatRef::new_checked(n, n, &pat.col_ptr, None, &pat.row_idx);
        let lu =
            Lu::try_new_with_symbolic(self.symbolic.clone(), SparseColMatRef::new(sym, &values))
                .map_err(|e| {
                    ReynoldsError::LuFactorization(format!(
                        "complex, mass-conserving harmonic response: {e:?}"
                    ))
                })?;
        let mut rhs = Mat::<c64>::zeros(n, dh.len());
        for (k, d) in dh.iter().enumerate() {
            pat.check_field(d, "film derivative")?;
            let dc = coefficients(pat, &self.film, Some(d), &self.starved_rows);
            let dr = balances(pat, &dc, d, None, &self.p, &self.theta);
            for u in 0..n {
                let m = pat.node[u];
                let (i, j) = (m % nt, m / nt);
                let squeeze = 12.0 * g.area(i, j) * self.theta[m] * d.node[m];
                rhs[(u, k)] = c64::new(-dr[u], -omega * squeeze);
            }
        }
        lu.solve_in_place(rhs.as_mut());
        Ok((0..dh.len())
            .map(|k| {
                let mut pressure = vec![c64::new(0.0, 0.0); g.len()];
                let mut theta = vec![c64::new(0.0, 0.0); g.len()];
                for u in 0..n {
                    let m = pat.node[u];
                    if cav[u] {
                        theta[m] = rhs[(u, k)];
                    } else {
                        pressure[m] = rhs[(u, k)];
                    }
                }
                HarmonicResponse { pressure, theta }
            })
            .collect())
    }
}
