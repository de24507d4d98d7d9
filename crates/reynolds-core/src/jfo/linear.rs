//! The linearization of a converged mass-conserving solution and its flows.

use super::solve::{balances, coefficients, Coefficients};
use super::JfoSolution;
use crate::assembly::Pattern;
use crate::error::ReynoldsError;
use crate::grid::Field;
use faer::Mat;

/// First-order response of a mass-conserving film to one generalized coordinate `q` of the
/// film thickness, at every node: the pressure (`dp/dq`, `dp/dq'` with `q' = dq/dtau`; zero
/// in the cavity and on the edges) and the film fraction (`dtheta/dq`, `dtheta/dq'`; zero in
/// the full film and on the edges).
#[derive(Debug, Clone, PartialEq)]
pub struct FilmPerturbation {
    pub displacement: Vec<f64>,
    pub velocity: Vec<f64>,
    pub displacement_theta: Vec<f64>,
    pub velocity_theta: Vec<f64>,
}

/// The discrete flows of a solution over the control volumes that carry balances, whole film
/// (a half grid's counted twice), in the flow units of [`crate::integrate`]
/// (`q_theta = theta h/2 - h^3/12 dp/dtheta` per unit zbar, `q_z = -a h^3/12 dp/dzbar` per
/// unit theta).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassBalance {
    /// Flow entering through a pad's leading edge (0 for a periodic film).
    pub inflow: f64,
    /// Flow leaving through a pad's trailing edge (liquid share included; 0 for a periodic
    /// film): the oil the next groove receives.
    pub outflow: f64,
    /// Flows leaving through the low and high bearing ends.
    pub side: [f64; 2],
    /// The sum of the magnitudes of every boundary face's flow (edges and ends): the scale of
    /// [`MassBalance::relative_imbalance`], which stays meaningful when the net flows vanish
    /// (a periodic film fed and drained through its ends).
    pub gross: f64,
}

impl MassBalance {
    /// `(inflow - outflow - side) / gross`: zero to round-off for a conservative scheme.
    pub fn relative_imbalance(&self) -> f64 {
        let side = self.side[0] + self.side[1];
        (self.inflow - self.outflow - side) / self.gross.max(1e-300)
    }
}

impl JfoSolution {
    /// The linear responses to each generalized coordinate whose film derivative `dh/dq` is
    /// given (displacement and velocity), on the LU of the converged partition: no new
    /// factorization. See the module docs of [`super`].
    pub fn perturb(&self, dh: &[&Field]) -> Result<Vec<FilmPerturbation>, ReynoldsError> {
        let pat = &*self.reynolds.pattern;
        let g = &pat.grid;
        let nt = g.nt();
        let n = pat.node.len();
        let mut rhs = Mat::<f64>::zeros(n, 2 * dh.len());
        for (c, d) in dh.iter().enumerate() {
            pat.check_field(d, "film derivative")?;
            let dc = coefficients(pat, &self.film, Some(d), &self.starved_rows);
            // d/dq of the diffusion and Couette terms (the steady squeeze term does not
            // depend on the film; with a film rate, its derivative is that of theta only).
            let dr = balances(pat, &dc, d, None, &self.p, &self.theta);
            for u in 0..n {
                let m = pat.node[u];
                let (i, j) = (m % nt, m / nt);
                rhs[(u, 2 * c)] = -dr[u];
                rhs[(u, 2 * c + 1)] = -12.0 * g.area(i, j) * self.theta[m] * d.node[m];
            }
        }
        self.factor.solve_in_place(&self.cavitated, rhs.as_mut());
        let split = |col: usize| {
            let mut dp = vec![0.0; g.len()];
            let mut dt = vec![0.0; g.len()];
            for u in 0..n {
                let m = pat.node[u];
                if self.cavitated[u] {
                    dt[m] = rhs[(u, col)];
                } else {
                    dp[m] = rhs[(u, col)];
                }
            }
            (dp, dt)
        };
        Ok((0..dh.len())
            .map(|c| {
                let (displacement, displacement_theta) = split(2 * c);
                let (velocity, velocity_theta) = split(2 * c + 1);
                FilmPerturbation {
                    displacement,
                    velocity,
                    displacement_theta,
                    velocity_theta,
                }
            })
            .collect())
    }

    /// Largest balance residual of the solution relative to the largest Couette term
    /// `6 dz h_e` (a check of the solve).
    pub fn max_balance_residual(&self) -> f64 {
        let pat = &*self.reynolds.pattern;
        let c = coefficients(pat, &self.film, None, &self.starved_rows);
        let r = balances(
            pat,
            &c,
            &self.film,
            self.hdot.as_ref(),
            &self.p,
            &self.theta,
        );
        let r: Vec<f64> = match &self.source {
            Some(src) => r.iter().zip(src).map(|(a, b)| a + b).collect(),
            None => r,
        };
        let g = &pat.grid;
        let scale = (0..pat.node.len())
            .map(|u| {
                let (e, _) = super::solve::east_west(pat, u);
                6.0 * g.dz(pat.node[u] / g.nt()) * self.film.face_t[e]
            })
            .fold(0.0f64, f64::max);
        r.iter().fold(0.0f64, |s, v| s.max(v.abs())) / scale.max(1e-300)
    }

    /// The flows through the edges of the control volumes that carry balances (see
    /// [`MassBalance`]); they balance to round-off.
    pub fn mass_balance(&self) -> MassBalance {
        let pat = &*self.reynolds.pattern;
        let g = &pat.grid;
        let (nt, nz) = (g.nt(), g.nz());
        let nft = g.n_theta_faces();
        let Coefficients { gt, gz } = coefficients(pat, &self.film, None, &self.starved_rows);
        let rows = g.first_unknown_row()..nz - 1;
        // Flow through circumferential face `i` of row `j`.
        let face_flow = |i: usize, j: usize| -> f64 {
            let k = i + j * nft;
            let (a, b) = (g.idx(i, j), g.idx(g.east_of_face(i), j));
            0.5 * g.dz(j) * self.theta[a] * self.film.face_t[k]
                - gt[k] * (self.p[b] - self.p[a]) / 12.0
        };
        let mut gross = 0.0;
        let (inflow, outflow) = if g.is_periodic() {
            (0.0, 0.0)
        } else {
            let (mut a, mut b) = (0.0, 0.0);
            for j in rows.clone() {
                let (fi, fo) = (face_flow(0, j), face_flow(nft - 1, j));
                a += fi;
                b += fo;
                gross += fi.abs() + fo.abs();
            }
            (a, b)
        };
        // Flow out through the axial face between row `ji` (unknowns) and end row `je`, and
        // the sum of its magnitudes.
        let end = |ji: usize, je: usize, jf: usize| -> (f64, f64) {
            (0..nt)
                .filter(|&i| g.column_has_equations(i))
                .map(|i| {
                    Pattern::g_of(crate::assembly::Face::Z(i + jf * nt), &gt, &gz)
                        * (self.p[g.idx(i, ji)] - self.p[g.idx(i, je)])
                        / 12.0
                })
                .fold((0.0, 0.0), |(s, a), q| (s + q, a + q.abs()))
        };
        let (hi, hi_gross) = end(nz - 2, nz - 1, nz - 2);
        let mirror = g.mirror();
        let side = if g.is_half() {
            gross = gross * mirror + 2.0 * hi_gross;
            [hi, hi]
        } else {
            let (lo, lo_gross) = end(1, 0, 0);
            gross += hi_gross + lo_gross;
            [lo, hi]
        };
        MassBalance {
            inflow: inflow * mirror,
            outflow: outflow * mirror,
            side,
            gross,
        }
    }

    /// The supply of this solution.
    pub fn supply(&self) -> super::Supply {
        self.supply
    }
}
