//! Time steps of the mass-conserving film: the storage `12 d(theta h)/dtau` discretized by
//! the trapezoidal rule (Crank-Nicolson), so that a film whose thickness moves in time can be
//! followed from a converged state, one active-set solve per step.
//!
//! From state `n` (pressures, film fractions, film `h^n`) to `n + 1` over `dtau`:
//!
//! ```text
//! (S^{n+1}(p, theta) + S^n(p^n, theta^n)) / 2 + 12 dth dz (theta h^{n+1} - theta^n h^n) / dtau = 0
//! ```
//!
//! with `S` the steady balances (diffusion and Couette, [`super`]). Times two, this is the
//! steady problem of film `h^{n+1}` with the film rate `2 h^{n+1} / dtau` in its squeeze term
//! (`12 dth dz theta hdot`) and the fixed source `S^n - 24 dth dz theta^n h^n / dtau`, so each
//! step is a [`Jfo::solve`] with that source, warm-started from the previous partition.

use super::solve::{balances, coefficients};
use super::{Jfo, JfoOptions, JfoSolution};
use crate::error::ReynoldsError;
use crate::grid::Field;

impl Jfo {
    /// One trapezoidal time step of length `dtau` (`tau = Omega t`) from the converged state
    /// `prev` (a steady solution or a previous step, on this solver's grid) to the film `h`.
    pub fn step(
        &self,
        prev: &JfoSolution,
        h: &Field,
        dtau: f64,
        opts: &JfoOptions,
    ) -> Result<JfoSolution, ReynoldsError> {
        if !(dtau > 0.0) || !dtau.is_finite() {
            return Err(ReynoldsError::Grid(format!(
                "time step must be positive and finite, got {dtau}"
            )));
        }
        let pat = &*self.reynolds.pattern;
        let g = &pat.grid;
        let nt = g.nt();
        let c = coefficients(pat, &prev.film, None, &prev.starved_rows);
        let s_prev = balances(pat, &c, &prev.film, None, &prev.p, &prev.theta);
        let source: Vec<f64> = (0..pat.node.len())
            .map(|u| {
                let m = pat.node[u];
                let (i, j) = (m % nt, m / nt);
                s_prev[u] - 24.0 * g.area(i, j) * prev.theta[m] * prev.film.node[m] / dtau
            })
            .collect();
        let scale = 2.0 / dtau;
        let rate = Field {
            node: h.node.iter().map(|v| v * scale).collect(),
            face_t: h.face_t.iter().map(|v| v * scale).collect(),
            face_z: h.face_z.iter().map(|v| v * scale).collect(),
        };
        self.solve_with_source(
            h,
            Some(&rate),
            &prev.edges,
            &prev.supply,
            Some(&source),
            Some(&prev.cavitated),
            opts,
        )
    }
}
