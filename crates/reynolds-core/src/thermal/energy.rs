//! The upwind finite-volume energy equation (see [`crate::thermal`]).

use super::FilmFlows;
use crate::error::ReynoldsError;
use crate::grid::{Field, Grid};
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat, SymbolicSparseColMatRef};
use faer::Mat;

/// A bush (or pad) conducting to ambient: film half-thickness in series with a 1-D
/// resistance (dimensionless, see [`crate::thermal`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bush {
    /// `r_bush = rho c Omega C (t_b / k_b + 1 / h_out)`.
    pub resistance: f64,
    /// Ambient temperature `Tb_amb`.
    pub ambient: f64,
}

/// Heat transfer to the walls (dimensionless, see [`crate::thermal`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Walls {
    /// `kappa = k / (rho c Omega C^2)` of the lubricant.
    pub kappa: f64,
    /// Shaft at this temperature `Tb_shaft`; `None`: adiabatic shaft.
    pub shaft: Option<f64>,
    /// Conducting bush; `None`: adiabatic bush.
    pub bush: Option<Bush>,
}

impl Walls {
    /// Both walls adiabatic.
    pub fn adiabatic() -> Walls {
        Walls {
            kappa: 0.0,
            shaft: None,
            bush: None,
        }
    }
}

/// The energy equation's pattern on one grid and its symbolic LU analysis, built once and
/// reused by every solve (every Picard iteration) on that grid.
#[derive(Debug, Clone)]
pub struct EnergySolver {
    grid: Grid,
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    symbolic: SymbolicLu<usize>,
    max_sweeps: usize,
}

/// A solved temperature field and its heat balance (dimensionless, [`crate::thermal`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Temperature {
    /// Film temperature `Tb` at every node.
    pub t: Vec<f64>,
    /// Bush surface temperature at every node (the film temperature where the bush is
    /// adiabatic).
    pub bush_surface: Vec<f64>,
    /// Total dissipation `sum Phib dA`.
    pub dissipation: f64,
    /// Heat carried out by the flow leaving the domain, `sum F_out Tb`.
    pub convected_out: f64,
    /// Heat brought in by the flow entering, `sum F_in Tb_in`.
    pub convected_in: f64,
    /// Flow leaving and flow entering the domain.
    pub outflow: f64,
    pub inflow: f64,
    /// Heat conducted into the shaft and into the bush.
    pub shaft_heat: f64,
    pub bush_heat: f64,
    /// Largest control-volume residual of the balance, relative to the total dissipation.
    pub max_residual: f64,
    /// Column sweeps of the two solves (field and inlet response).
    pub sweeps: usize,
    /// Whether the sweeps stalled and the sparse LU solved instead.
    pub used_lu: bool,
}

/// Most column sweeps before the sparse LU takes over.
const MAX_SWEEPS: usize = 60;

impl Temperature {
    /// Flow-weighted (mixed) temperature of the oil leaving the domain.
    pub fn mixed_outlet(&self) -> f64 {
        self.convected_out / self.outflow
    }

    /// Global balance: `(dissipation - convected net - conducted) / dissipation`.
    pub fn balance_error(&self) -> f64 {
        (self.dissipation
            - (self.convected_out - self.convected_in)
            - self.shaft_heat
            - self.bush_heat)
            / self.dissipation
    }
}

impl EnergySolver {
    /// Build the 5-point pattern over every node of `grid` (pad grids) and its symbolic LU.
    pub fn new(grid: &Grid) -> Result<EnergySolver, ReynoldsError> {
        if grid.is_periodic() || grid.is_half() {
            return Err(ReynoldsError::Grid(
                "energy equation: pad or land grids only".into(),
            ));
        }
        let (nt, nz) = (grid.nt(), grid.nz());
        let n = nt * nz;
        let mut col_ptr = vec![0];
        let mut row_idx = Vec::with_capacity(5 * n);
        for c in 0..n {
            let (i, j) = (c % nt, c / nt);
            if j > 0 {
                row_idx.push(c - nt);
            }
            if i > 0 {
                row_idx.push(c - 1);
            }
            row_idx.push(c);
            if i + 1 < nt {
                row_idx.push(c + 1);
            }
            if j + 1 < nz {
                row_idx.push(c + nt);
            }
            col_ptr.push(row_idx.len());
        }
        let sym = SymbolicSparseColMat::new_checked(n, n, col_ptr.clone(), None, row_idx.clone());
        let symbolic = SymbolicLu::try_new(sym.as_ref())
            .map_err(|e| ReynoldsError::Factorization(format!("energy symbolic LU: {e:?}")))?;
        Ok(EnergySolver {
            grid: grid.clone(),
            col_ptr,
            row_idx,
            symbolic,
            max_sweeps: MAX_SWEEPS,
        })
    }

    /// The same solver with at most `n` column sweeps before the sparse LU takes over
    /// (`n < 2`: always the LU; default 60).
    pub fn with_max_sweeps(mut self, n: usize) -> EnergySolver {
        self.max_sweeps = n;
        self
    }

    fn at(&self, row: usize, col: usize) -> usize {
        let s = self.col_ptr[col];
        s + self.row_idx[s..self.col_ptr[col + 1]]
            .iter()
            .position(|&r| r == row)
            .expect("5-point neighbour")
    }

    /// Solve the energy equation for `flows` (from [`super::film_flows`] on the same grid),
    /// film `h`, walls and inlet temperature `t_in`: column sweeps (block Gauss-Seidel in
    /// the direction of rotation), the sparse LU if they stall.
    pub fn solve(
        &self,
        flows: &FilmFlows,
        h: &Field,
        walls: &Walls,
        t_in: f64,
    ) -> Result<Temperature, ReynoldsError> {
        self.solve_mixed(flows, h, walls, t_in, &[]).map(|(t, _)| t)
    }

    /// [`EnergySolver::solve`] with an inlet temperature that mixes in the domain's own
    /// outflow: `Tb_in = t0 + sum_m c[m] Tb[m]` (`c` empty: `Tb_in = t0`), as a hot-oil
    /// carry-over from the trailing edge gives. The equation is linear in `Tb_in`, so two
    /// solves with the same operator (the field at `Tb_in = 0` and its response to `Tb_in`)
    /// give the mixed solution exactly. Returns the field and `Tb_in`.
    pub fn solve_mixed(
        &self,
        flows: &FilmFlows,
        h: &Field,
        walls: &Walls,
        t0: f64,
        c: &[f64],
    ) -> Result<(Temperature, f64), ReynoldsError> {
        let g = &self.grid;
        let (nt, nz, nft) = (g.nt(), g.nz(), g.n_theta_faces());
        let n = nt * nz;
        if flows.external.len() != n || h.node.len() != n {
            return Err(ReynoldsError::Shape(
                "energy: flows or film of another grid".into(),
            ));
        }
        if (walls.shaft.is_some() || walls.bush.is_some()) && !(walls.kappa > 0.0) {
            return Err(ReynoldsError::Shape(format!(
                "energy: conducting walls need kappa > 0, got {}",
                walls.kappa
            )));
        }
        let (beta_s, beta_b) = self.wall_coefficients(h, walls);
        let mut values = vec![0.0; self.row_idx.len()];
        let mut rhs = vec![0.0; n];
        let mut rhs_in = vec![0.0; n];
        for j in 0..nz {
            for i in 0..nt {
                let m = g.idx(i, j);
                let area = g.area(i, j);
                // Face flows out of m, with the neighbour they join.
                let mut faces: [(f64, usize); 4] = [(0.0, m); 4];
                if i < nft {
                    faces[0] = (flows.face_t[i + j * nft], m + 1);
                }
                if i > 0 {
                    faces[1] = (-flows.face_t[i - 1 + j * nft], m - 1);
                }
                if j + 1 < nz {
                    faces[2] = (flows.face_z[i + j * nt], m + nt);
                }
                if j > 0 {
                    faces[3] = (-flows.face_z[i + (j - 1) * nt], m - nt);
                }
                let mut diag = 0.0;
                for &(f, nb) in &faces {
                    if nb == m {
                        continue;
                    }
                    if f > 0.0 {
                        diag += f;
                    } else {
                        values[self.at(m, nb)] += f;
                    }
                }
                let e = flows.external[m];
                if e > 0.0 {
                    diag += e;
                } else {
                    rhs_in[m] -= e;
                }
                diag += (beta_s[m] + beta_b[m]) * area;
                rhs[m] += flows.dissipation[m];
                if let Some(ts) = walls.shaft {
                    rhs[m] += beta_s[m] * area * ts;
                }
                if let Some(b) = walls.bush {
                    rhs[m] += beta_b[m] * area * b.ambient;
                }
                values[self.at(m, m)] += diag;
            }
        }
        if !c.is_empty() && c.len() != n {
            return Err(ReynoldsError::Shape(
                "energy: mixing weights of another grid".into(),
            ));
        }
        // Column-by-column block Gauss-Seidel in the direction of rotation (tridiagonal
        // solves along each column): exact after one sweep when no face carries oil
        // against the rotation, a few sweeps otherwise; the sparse LU if it stalls.
        let mut x = Mat::<f64>::zeros(n, 2);
        let mut x0 = vec![0.0; n];
        let mut x1 = vec![0.0; n];
        let s0 = self.sweep_solve(&values, &rhs, &mut x0);
        let s1 = self.sweep_solve(&values, &rhs_in, &mut x1);
        let (sweeps, used_lu) = match (s0, s1) {
            (Some(a), Some(b)) => {
                for k in 0..n {
                    x[(k, 0)] = x0[k];
                    x[(k, 1)] = x1[k];
                }
                (a + b, false)
            }
            _ => {
                let sym =
                    SymbolicSparseColMatRef::new_checked(n, n, &self.col_ptr, None, &self.row_idx);
                let mat = SparseColMatRef::new(sym, &values);
                let lu = Lu::try_new_with_symbolic(self.symbolic.clone(), mat)
                    .map_err(|e| ReynoldsError::Factorization(format!("energy LU: {e:?}")))?;
                for k in 0..n {
                    x[(k, 0)] = rhs[k];
                    x[(k, 1)] = rhs_in[k];
                }
                lu.solve_in_place(x.as_mut());
                (2 * self.max_sweeps, true)
            }
        };
        let (c0, c1): (f64, f64) = c.iter().enumerate().fold((0.0, 0.0), |(a, b), (k, w)| {
            (a + w * x[(k, 0)], b + w * x[(k, 1)])
        });
        if !(1.0 - c1 > 0.0) {
            return Err(ReynoldsError::Shape(format!(
                "energy: mixing weights feed back more than all the heat (gain {c1})"
            )));
        }
        let t_in = (t0 + c0) / (1.0 - c1);
        let t: Vec<f64> = (0..n).map(|k| x[(k, 0)] + t_in * x[(k, 1)]).collect();
        for k in 0..n {
            rhs[k] += t_in * rhs_in[k];
        }
        // Residuals and the balance, from the assembled rows.
        let mut max_res: f64 = 0.0;
        let mut ax = vec![0.0; n];
        for (c, tc) in t.iter().enumerate() {
            for k in self.col_ptr[c]..self.col_ptr[c + 1] {
                ax[self.row_idx[k]] += values[k] * tc;
            }
        }
        let dissipation: f64 = flows.dissipation.iter().sum();
        for m in 0..n {
            max_res = max_res.max((ax[m] - rhs[m]).abs() / dissipation.abs());
        }
        let (mut cout, mut cin, mut qout, mut qin, mut qs, mut qb) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        let mut bush_surface = t.clone();
        for m in 0..n {
            let e = flows.external[m];
            if e > 0.0 {
                cout += e * t[m];
                qout += e;
            } else {
                cin -= e * t_in;
                qin -= e;
            }
            let area = g.area(m % nt, m / nt);
            if let Some(ts) = walls.shaft {
                qs += beta_s[m] * area * (t[m] - ts);
            }
            if let Some(b) = walls.bush {
                let flux = beta_b[m] * (t[m] - b.ambient);
                qb += flux * area;
                bush_surface[m] = t[m] - flux * h.node[m] / (2.0 * walls.kappa);
            }
        }
        Ok((
            Temperature {
                t,
                bush_surface,
                dissipation,
                convected_out: cout,
                convected_in: cin,
                outflow: qout,
                inflow: qin,
                shaft_heat: qs,
                bush_heat: qb,
                max_residual: max_res,
                sweeps,
                used_lu,
            },
            t_in,
        ))
    }

    /// Block Gauss-Seidel by columns for `A x = b` (`x` in: start, out: solution); the
    /// number of sweeps, `None` if it did not settle within `max_sweeps`.
    fn sweep_solve(&self, values: &[f64], b: &[f64], x: &mut [f64]) -> Option<usize> {
        let g = &self.grid;
        let (nt, nz) = (g.nt(), g.nz());
        let v = |r: usize, c: usize| values[self.at(r, c)];
        let (mut cp, mut dp) = (vec![0.0; nz], vec![0.0; nz]);
        for sweep in 1..=self.max_sweeps {
            let mut change: f64 = 0.0;
            let mut size: f64 = 0.0;
            for i in 0..nt {
                // Thomas algorithm along column i.
                for j in 0..nz {
                    let m = i + j * nt;
                    let mut d = b[m];
                    if i > 0 {
                        d -= v(m, m - 1) * x[m - 1];
                    }
                    if i + 1 < nt {
                        d -= v(m, m + 1) * x[m + 1];
                    }
                    let a = if j > 0 { v(m, m - nt) } else { 0.0 };
                    let c = if j + 1 < nz { v(m, m + nt) } else { 0.0 };
                    let (cprev, dprev) = if j > 0 {
                        (cp[j - 1], dp[j - 1])
                    } else {
                        (0.0, 0.0)
                    };
                    let den = v(m, m) - a * cprev;
                    cp[j] = c / den;
                    dp[j] = (d - a * dprev) / den;
                }
                for j in (0..nz).rev() {
                    let m = i + j * nt;
                    let new = if j + 1 < nz {
                        dp[j] - cp[j] * x[m + nt]
                    } else {
                        dp[j]
                    };
                    change = change.max((new - x[m]).abs());
                    size = size.max(new.abs());
                    x[m] = new;
                }
            }
            if !change.is_finite() {
                return None;
            }
            if sweep > 1 && change <= 1e-14 * size {
                return Some(sweep);
            }
        }
        None
    }

    /// Per-node wall coefficients `(beta_shaft, beta_bush)`.
    fn wall_coefficients(&self, h: &Field, walls: &Walls) -> (Vec<f64>, Vec<f64>) {
        let n = h.node.len();
        let bs = match walls.shaft {
            Some(_) => h.node.iter().map(|hb| 2.0 * walls.kappa / hb).collect(),
            None => vec![0.0; n],
        };
        let bb = match walls.bush {
            Some(b) => h
                .node
                .iter()
                .map(|hb| 1.0 / (hb / (2.0 * walls.kappa) + b.resistance))
                .collect(),
            None => vec![0.0; n],
        };
        (bs, bb)
    }
}
