//! Injection through orifices fed by lumped ports ([`crate::inject`]) into a mass-conserving
//! film: the same [`Injection`] the Reynolds path takes, on the active-set iteration of
//! [`super`].
//!
//! # Balances
//!
//! An orifice `o` on port `k` with footprint weights `w_o` and conductance `G_o` delivers
//! `G_o (P_k - w_o^T p)` into the film, spread over its footprint with the same weights; the
//! port balances are those of [`crate::inject`]. In the universal variable of the active set
//! the film pressure of a cavitated node is zero, so `w_o^T p` is the sum over the
//! footprint's full nodes; the orifice's flow enters **every** footprint node's balance,
//! full or cavitated. A cavitated footprint node thus receives the port's oil into its film
//! fraction (the cavity's balance `theta_P h_e - theta_W h_w` gains the inflow) and turns
//! full once that fraction would exceed one: a port that feeds oil fills its footprint, and
//! the film downstream of it re-forms with the oil it delivers. Nothing is dropped, so the
//! port inflow equals the film's outflow through its edges and ends to round-off at every
//! partition ([`JfoInjectedSolution::mass_balance`]).
//!
//! With the ports eliminated (`P_k = (F_k + sum_o G_o w_o^T p) / D_k`) the matrix of a
//! partition is `J + U C V^T`: `J` the matrix of the film alone ([`super`]), `U` the footprint
//! weights on all footprint rows, `V` the same weights restricted to the full columns (a
//! cavitated column's unknown is its film fraction, which has no pressure) and `C` the port
//! matrix of [`crate::inject`] (`C_static` for the solve, `C_held = 12 diag(G)` with the port
//! pressures held). `J` is factored as without injection (Cholesky of the full block and the
//! cavity sweep, or sparse LU), and the rank-`n_o` term is applied by the Woodbury identity
//! for a non-symmetric update:
//!
//! ```text
//! (J + U C V^T)^-1 r = y - Z C (I + T C)^-1 V^T y,   y = J^-1 r,  Z = J^-1 U,  T = V^T Z
//! ```
//!
//! (`n_o` extra solves per factorization and an `n_o x n_o` dense solve).
//!
//! # Linear responses
//!
//! As for the Reynolds path, the linear responses hold the port pressures:
//! [`JfoInjectedSolution::perturb`] (displacement and quasi-static velocity, the film
//! fraction's response in the cavity included) and [`JfoInjectedSolution::port_responses`]
//! (a unit pressure at each port, the others held at zero: the right-hand side
//! `12 sum_{o in k} G_o w_o`), both on the factorization of the converged partition, with
//! `C_held`. A bearing model closes its port balances (restrictors, valves) on these by small
//! dense algebra, as it does on [`crate::StaticSolution::perturb`] and
//! [`crate::StaticSolution::port_responses`]. They are the exact derivatives of the discrete
//! nonlinear solution as long as no node sits on its switch (`tests/jfo_injection.rs`).
//!
//! # Limits
//!
//! Flooded leading edges only (`Supply::leading = 1`; a starved pad with injection is
//! refused), steady films (no time step), and no harmonic (cavity storage) linearization
//! with injection yet.

use super::factor::Factor;
use super::solve::{balances, coefficients};
use super::{FilmPerturbation, Jfo, JfoOptions, JfoSolution, MassBalance, Supply};
use crate::assembly::{Edges, Pattern};
use crate::error::ReynoldsError;
use crate::grid::{Field, Grid};
use crate::inject::{dense_solve, Injection, Lumped};
use crate::solve::{Cavitation, LcpOptions};
use faer::Mat;

/// A converged mass-conserving solution with injection: the film, the port pressures and
/// orifice flows, and the Woodbury factors of the last partition for the linear responses.
#[derive(Debug, Clone)]
pub struct JfoInjectedSolution {
    film: JfoSolution,
    ports: PortFactors,
    /// Static port pressures (solver units), one per port of the injection.
    pub port_pressures: Vec<f64>,
    /// Static orifice flows into the film (solver flow units, whole film), one per orifice.
    pub orifice_flows: Vec<f64>,
}

/// Response of the film to a unit pressure at one port (the others held at zero): the
/// pressure (zero in the cavity and on the edges) and the film fraction (zero in the full
/// film and on the edges), at every node.
#[derive(Debug, Clone, PartialEq)]
pub struct PortResponse {
    pub pressure: Vec<f64>,
    pub theta: Vec<f64>,
}

/// The flows of an injected film: the film's boundary flows and what the orifices deliver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InjectedMassBalance {
    /// Flows through the film's edges and ends ([`MassBalance`]).
    pub film: MassBalance,
    /// Sum of the orifice flows into the film (whole film).
    pub injected: f64,
}

impl InjectedMassBalance {
    /// `(inflow + injected - outflow - side) / (gross + |injected|)`: zero to round-off.
    pub fn relative_imbalance(&self) -> f64 {
        let f = &self.film;
        let net = f.inflow + self.injected - f.outflow - f.side[0] - f.side[1];
        net / (f.gross + self.injected.abs()).max(1e-300)
    }
}

/// The Woodbury factors of one partition (see the module docs).
#[derive(Debug, Clone)]
struct PortFactors {
    lumped: Lumped,
    /// Cavitated flag per unknown (the partition of `z` and `t`).
    cav: Vec<bool>,
    /// Column `o`: `J^-1 U e_o` per unknown.
    z: Vec<Vec<f64>>,
    /// `T = V^T Z`, row-major.
    t: Vec<f64>,
}

impl PortFactors {
    fn build(lumped: Lumped, cav: &[bool], factor: &Factor) -> PortFactors {
        let n = cav.len();
        let no = lumped.n();
        let mut x = Mat::<f64>::zeros(n, no);
        for (o, row) in lumped.rows.iter().enumerate() {
            for &(u, w) in row {
                x[(u, o)] += w;
            }
        }
        if no > 0 {
            factor.solve_in_place(cav, x.as_mut());
        }
        let z: Vec<Vec<f64>> = (0..no)
            .map(|o| (0..n).map(|u| x[(u, o)]).collect())
            .collect();
        let mut pf = PortFactors {
            lumped,
            cav: cav.to_vec(),
            z,
            t: vec![0.0; no * no],
        };
        for b in 0..no {
            let m = pf.means_full(&pf.z[b]);
            for (a, v) in m.into_iter().enumerate() {
                pf.t[a * no + b] = v;
            }
        }
        pf
    }

    /// `V^T x`: each orifice's footprint mean over the full unknowns.
    fn means_full(&self, x: &[f64]) -> Vec<f64> {
        self.lumped
            .rows
            .iter()
            .map(|row| {
                row.iter()
                    .filter(|&&(u, _)| !self.cav[u])
                    .map(|&(u, w)| w * x[u])
                    .sum()
            })
            .collect()
    }

    /// Replace `y = J^-1 r` by `(J + U C V^T)^-1 r`.
    fn correct(&self, c: &[f64], y: &mut [f64]) -> Result<(), ReynoldsError> {
        let no = self.lumped.n();
        if no == 0 {
            return Ok(());
        }
        let mut m = vec![0.0; no * no];
        for a in 0..no {
            for b in 0..no {
                let tc: f64 = (0..no).map(|k| self.t[a * no + k] * c[k * no + b]).sum();
                m[a * no + b] = if a == b { 1.0 } else { 0.0 } + tc;
            }
        }
        let mut v = vec![self.means_full(y)];
        dense_solve(m, no, &mut v)?;
        for (o, col) in self.z.iter().enumerate() {
            let cs: f64 = (0..no).map(|b| c[o * no + b] * v[0][b]).sum();
            if cs != 0.0 {
                for (yi, zi) in y.iter_mut().zip(col) {
                    *yi -= cs * zi;
                }
            }
        }
        Ok(())
    }
}

impl Jfo {
    /// Solve the mass-conserving problem of film `h` (film rate `hdot`, None when steady) with
    /// `edges`, a flooded `supply` and the orifices and ports of `injection` (see the module
    /// docs). `warm` is the partition of a nearby solution; without it the Swift-Stieber set
    /// of the same injected film is the start.
    #[allow(clippy::too_many_arguments)]
    pub fn solve_injected(
        &self,
        h: &Field,
        hdot: Option<&Field>,
        edges: &Edges,
        supply: &Supply,
        injection: &Injection,
        warm: Option<&[bool]>,
        opts: &JfoOptions,
    ) -> Result<JfoInjectedSolution, ReynoldsError> {
        let pat = &*self.reynolds.pattern;
        let g = &pat.grid;
        let n = pat.node.len();
        pat.check_field(h, "film thickness")?;
        if let Some(hd) = hdot {
            pat.check_field(hd, "film rate")?;
        }
        if !g.is_periodic() && supply.leading != 1.0 {
            return Err(ReynoldsError::Injection(format!(
                "injection into a mass-conserving film needs a flooded supply, got a leading \
                 film fraction {}",
                supply.leading
            )));
        }
        let lumped = Lumped::new(&self.reynolds, injection)?;
        let mut cold_start_factorizations = 0;
        let mut cav = match warm {
            Some(w) if w.len() == n => w.to_vec(),
            _ => {
                let ss = self.reynolds.solve_injected(
                    h,
                    Cavitation::SwiftStieber,
                    edges,
                    Some(injection),
                    None,
                    &LcpOptions::default(),
                )?;
                cold_start_factorizations = ss.factorizations + ss.coarse_factorizations;
                ss.active_set().to_vec()
            }
        };
        let starved = vec![false; g.nz()];
        let c = coefficients(pat, h, None, &starved);
        let (mut p, mut theta) = (vec![0.0; g.len()], vec![1.0; g.len()]);
        for (m, pm) in p.iter_mut().enumerate() {
            if pat.unknown[m] == usize::MAX {
                *pm = pat.edge_value(m, edges);
            }
        }
        let src = lumped.static_source(n);
        let c_static = lumped.c_static();
        let (mut iterations, mut lu_factorizations) = (0, 0);
        loop {
            iterations += 1;
            let factor = Factor::new(pat, &self.symbolic, &c, h, hdot, &cav)?;
            lu_factorizations += usize::from(factor.is_lu());
            for (&m, &cu) in pat.node.iter().zip(&cav) {
                p[m] = 0.0;
                theta[m] = if cu { 0.0 } else { 1.0 };
            }
            let r0 = balances(pat, &c, h, hdot, &p, &theta);
            let mut x = Mat::<f64>::zeros(n, 1);
            for u in 0..n {
                x[(u, 0)] = src[u] - r0[u];
            }
            factor.solve_in_place(&cav, x.as_mut());
            let ports = PortFactors::build(lumped.clone(), &cav, &factor);
            let mut y: Vec<f64> = (0..n).map(|u| x[(u, 0)]).collect();
            ports.correct(&c_static, &mut y)?;
            scatter(pat, &cav, &y, &mut p, &mut theta);
            // Iterative refinement: the deep films of recesses (conductances 1e6 times the
            // land's) leave the sparse LU's residual at ~1e-10 of the Couette terms.
            for _ in 0..REFINEMENTS {
                let mut r = balances(pat, &c, h, hdot, &p, &theta);
                let a = ports.means_full(&y);
                for (o, row) in lumped.rows.iter().enumerate() {
                    let q: f64 = (0..lumped.n())
                        .map(|b| c_static[o * lumped.n() + b] * a[b])
                        .sum();
                    for &(u, w) in row {
                        r[u] += w * q;
                    }
                }
                let mut d = Mat::<f64>::zeros(n, 1);
                for u in 0..n {
                    d[(u, 0)] = src[u] - r[u];
                }
                factor.solve_in_place(&cav, d.as_mut());
                let mut dy: Vec<f64> = (0..n).map(|u| d[(u, 0)]).collect();
                ports.correct(&c_static, &mut dy)?;
                y.iter_mut().zip(&dy).for_each(|(a, b)| *a += b);
                scatter(pat, &cav, &y, &mut p, &mut theta);
            }
            let pscale = p.iter().fold(0.0f64, |s, v| s.max(v.abs())).max(1e-300);
            let mut changed = 0;
            for (&m, cu) in pat.node.iter().zip(cav.iter_mut()) {
                let flip = if *cu {
                    theta[m] > 1.0 + opts.tol
                } else {
                    p[m] < -opts.tol * pscale
                };
                if flip {
                    *cu = !*cu;
                    changed += 1;
                }
            }
            if changed == 0 {
                let film = JfoSolution {
                    starved_rows: starved,
                    reynolds: self.reynolds.clone(),
                    film: h.clone(),
                    hdot: hdot.cloned(),
                    supply: *supply,
                    edges: *edges,
                    source: None,
                    symbolic: self.symbolic.clone(),
                    p,
                    theta,
                    cavitated: cav,
                    iterations,
                    cold_start_factorizations,
                    lu_factorizations,
                    factor,
                };
                return Ok(JfoInjectedSolution::new(film, ports));
            }
            if iterations >= opts.max_iterations {
                return Err(ReynoldsError::ActiveSetNotConverged {
                    iterations,
                    changed,
                });
            }
        }
    }
}

/// Steps of iterative refinement of each partition's solve.
const REFINEMENTS: usize = 1;

/// Unknowns `y` into the node fields: pressure of full nodes, film fraction of cavitated ones.
fn scatter(pat: &Pattern, cav: &[bool], y: &[f64], p: &mut [f64], theta: &mut [f64]) {
    for (u, &yu) in y.iter().enumerate() {
        let m = pat.node[u];
        if cav[u] {
            theta[m] = yu;
        } else {
            p[m] = yu;
        }
    }
}

impl JfoInjectedSolution {
    fn new(film: JfoSolution, ports: PortFactors) -> JfoInjectedSolution {
        let pat = &*film.reynolds.pattern;
        let pu: Vec<f64> = pat.node.iter().map(|&m| film.p[m]).collect();
        let l = &ports.lumped;
        let a = l.means(&pu);
        let port_pressures = l.port_pressures(&a);
        let orifice_flows = (0..l.n())
            .map(|o| l.g_full[o] * (port_pressures[l.port[o]] - a[o]))
            .collect();
        JfoInjectedSolution {
            film,
            ports,
            port_pressures,
            orifice_flows,
        }
    }

    /// The grid of the solution.
    pub fn grid(&self) -> &Grid {
        self.film.grid()
    }

    /// Pressure at every node (edge values on the edges, zero in the cavity).
    pub fn p(&self) -> &[f64] {
        &self.film.p
    }

    /// Film fraction at every node.
    pub fn theta(&self) -> &[f64] {
        &self.film.theta
    }

    /// The film thickness the solution was computed for.
    pub fn film(&self) -> &Field {
        self.film.film()
    }

    /// The partition (cavitated flag per unknown), to warm-start a nearby solve.
    pub fn cavitated_set(&self) -> &[bool] {
        self.film.cavitated_set()
    }

    /// Cavitated flag per node (edges false).
    pub fn cavitated_nodes(&self) -> Vec<bool> {
        self.film.cavitated_nodes()
    }

    /// Active-set iterations (each one factorization of this grid).
    pub fn iterations(&self) -> usize {
        self.film.iterations
    }

    /// How many of the iterations were sparse LU factorizations.
    pub fn lu_factorizations(&self) -> usize {
        self.film.lu_factorizations
    }

    /// Factorizations of the Swift-Stieber cold start (this grid and coarser ones).
    pub fn cold_start_factorizations(&self) -> usize {
        self.film.cold_start_factorizations
    }

    /// Whether the last partition was factored by sparse LU.
    pub fn factored_by_lu(&self) -> bool {
        self.film.factored_by_lu()
    }

    /// Film force on the journal `[Fx, Fy] = -sum p (cos, sin) dA`.
    pub fn force(&self) -> [f64; 2] {
        self.film.force()
    }

    /// Flow-weighted mean `w_o^T f` of a node field over each orifice's footprint.
    pub fn orifice_means(&self, f: &[f64]) -> Vec<f64> {
        let pat = &*self.film.reynolds.pattern;
        let fu: Vec<f64> = pat.node.iter().map(|&m| f[m]).collect();
        self.ports.lumped.means(&fu)
    }

    /// The film's boundary flows and the orifices' inflow (they balance to round-off).
    pub fn mass_balance(&self) -> InjectedMassBalance {
        InjectedMassBalance {
            film: self.film.mass_balance(),
            injected: self.orifice_flows.iter().sum(),
        }
    }

    /// Largest residual of the node balances with the orifice flows at the solution's port
    /// pressures (the un-eliminated form), relative to the largest Couette term `6 dz h_e`.
    pub fn max_balance_residual(&self) -> f64 {
        let f = &self.film;
        let pat = &*f.reynolds.pattern;
        let c = coefficients(pat, &f.film, None, &f.starved_rows);
        let mut r = balances(pat, &c, &f.film, f.hdot.as_ref(), &f.p, &f.theta);
        let l = &self.ports.lumped;
        let pu: Vec<f64> = pat.node.iter().map(|&m| f.p[m]).collect();
        let a = l.means(&pu);
        for (o, row) in l.rows.iter().enumerate() {
            let q = 12.0 * l.g[o] * (a[o] - self.port_pressures[l.port[o]]);
            for &(u, w) in row {
                r[u] += q * w;
            }
        }
        let g = &pat.grid;
        let scale = (0..pat.node.len())
            .map(|u| {
                let (e, _) = super::solve::east_west(pat, u);
                6.0 * g.dz(pat.node[u] / g.nt()) * f.film.face_t[e]
            })
            .fold(0.0f64, f64::max);
        r.iter().fold(0.0f64, |s, v| s.max(v.abs())) / scale.max(1e-300)
    }

    /// The linear responses to each generalized coordinate whose film derivative is given,
    /// the port pressures held (see the module docs): no new factorization.
    pub fn perturb(&self, dh: &[&Field]) -> Result<Vec<FilmPerturbation>, ReynoldsError> {
        let mut out = self.film.perturb(dh)?;
        let c_held = self.ports.lumped.c_held();
        for fp in &mut out {
            self.correct_fields(&c_held, &mut fp.displacement, &mut fp.displacement_theta)?;
            self.correct_fields(&c_held, &mut fp.velocity, &mut fp.velocity_theta)?;
        }
        Ok(out)
    }

    /// The film's response to a unit pressure at each port, the others held at zero (see
    /// the module docs): one response per port.
    pub fn port_responses(&self) -> Result<Vec<PortResponse>, ReynoldsError> {
        let l = &self.ports.lumped;
        let n = self.ports.cav.len();
        let c_held = l.c_held();
        (0..l.d.len())
            .map(|k| {
                let mut y = vec![0.0; n];
                for o in (0..l.n()).filter(|&o| l.port[o] == k) {
                    let s = 12.0 * l.g[o];
                    for (yi, zi) in y.iter_mut().zip(&self.ports.z[o]) {
                        *yi += s * zi;
                    }
                }
                self.ports.correct(&c_held, &mut y)?;
                let (pressure, theta) = self.split(&y);
                Ok(PortResponse { pressure, theta })
            })
            .collect()
    }

    /// Apply the Woodbury correction with `c` to a response given as node fields (pressure
    /// on the full nodes, film fraction on the cavitated ones), in place.
    fn correct_fields(
        &self,
        c: &[f64],
        p: &mut [f64],
        theta: &mut [f64],
    ) -> Result<(), ReynoldsError> {
        let pat = &*self.film.reynolds.pattern;
        let cav = &self.ports.cav;
        let mut y: Vec<f64> = (0..cav.len())
            .map(|u| {
                let m = pat.node[u];
                if cav[u] {
                    theta[m]
                } else {
                    p[m]
                }
            })
            .collect();
        self.ports.correct(c, &mut y)?;
        let (np, nt) = self.split(&y);
        p.copy_from_slice(&np);
        theta.copy_from_slice(&nt);
        Ok(())
    }

    /// Node fields (pressure, film fraction) of a vector of unknowns.
    fn split(&self, y: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let pat = &*self.film.reynolds.pattern;
        let len = pat.grid.len();
        let (mut p, mut t) = (vec![0.0; len], vec![0.0; len]);
        for (u, &yu) in y.iter().enumerate() {
            let m = pat.node[u];
            if self.ports.cav[u] {
                t[m] = yu;
            } else {
                p[m] = yu;
            }
        }
        (p, t)
    }
}
