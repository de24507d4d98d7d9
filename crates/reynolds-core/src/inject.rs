//! Injection through orifices: the film coupled to lumped port pressures by mass conservation.
//!
//! # Model
//!
//! An orifice is a channel of hydraulic conductance `G_o` (Hagen-Poiseuille,
//! `pi d_o^4 / (128 mu l_o)` in physical units) from a *port* (the line behind it, at the
//! lumped pressure `P_k`) to the film. Its flow `Q_o = G_o (P_k - pbar_o)` is driven by the
//! flow-weighted mean film pressure over its footprint, `pbar_o = sum_i w_i p_i`, and enters
//! the film with the same weights (`w_i` proportional to the control-volume area times the
//! Poiseuille exit profile `1 - r^2/r_o^2`, summing to 1). Each port is fed by a valve whose
//! static flow is `Q_k = F_k - Y_k P_k` (for a servo valve: the leakage of its centred spool).
//! Mass conservation at the port, `sum_{o in k} Q_o = F_k - Y_k P_k`, closes the system.
//!
//! Using the same weights for the source and for the mean pressure keeps the operator
//! symmetric; and the film pressure is free to vary over the footprint (the thesis's model
//! [7] takes it constant there, equal to its value at the orifice centre).
//!
//! # Discrete system (solver units)
//!
//! Pressures in units of `mu Omega R^2 / C^2`, flows in units of `Omega R C L / 2` (the units
//! of [`crate::integrate::theta_flow`]). Node balances (12 times the flow balance, as in
//! [`crate::assembly`]) and port balances:
//!
//! ```text
//! A p + 12 sum_o G_o w_o (w_o^T p - P_k(o)) = b
//! sum_{o in k} G_o (P_k - w_o^T p) + Y_k P_k = F_k
//! ```
//!
//! Eliminating `P_k = (F_k + sum_{o in k} G_o w_o^T p) / D_k`, `D_k = sum_{o in k} G_o + Y_k`:
//!
//! ```text
//! (A + U C U^T) p = b + 12 sum_k g_k F_k / D_k,   U = [w_1 .. w_n],
//! C = 12 (diag(G) - [G_o G_o' / D_k for o, o' on the same port k]),   g_k = sum_{o in k} G_o w_o
//! ```
//!
//! `C` is positive semi-definite, so the operator stays symmetric positive definite (it is
//! no longer an M-matrix where a port has a valve conductance: `U C U^T` couples footprint
//! nodes with positive entries; the complementarity problem then starts from the full film,
//! see [`crate::solve`]). The large sparse
//! factorization of `A` is unchanged; the rank-`n_o` term is applied by the Woodbury identity
//! `(A + U C U^T)^-1 r = y - Z C (I + T C)^-1 U^T y` with `y = A^-1 r`, `Z = A^-1 U`,
//! `T = U^T Z`: `n_o` extra triangular solves per factorization and an `n_o x n_o` dense solve.
//!
//! Perturbation solves hold the port pressures (`C = 12 diag(G)`): the response to a unit port
//! pressure is one more right-hand side (`12 sum_{o in k} G_o w_o`), and the port balances,
//! with the valve's dynamics and the controller, are closed by small dense algebra in the
//! bearing model, so that no frequency or gain needs a factorization.
//!
//! On a half grid (mid-plane symmetry) an orifice on the mid-plane has its half footprint on
//! the grid and stands for the whole orifice; every quantity of an [`Injection`] is for the
//! whole film. An orifice off the mid-plane has no mirror image and needs a full grid (the
//! bearing models refuse it on a half grid).

use crate::assembly::{Coarse, Reynolds};
use crate::error::ReynoldsError;
use crate::grid::Grid;

/// One orifice: its footprint weights over grid nodes (node index, weight; summing to 1),
/// its conductance and the port that feeds it.
#[derive(Debug, Clone, PartialEq)]
pub struct Orifice {
    pub weights: Vec<(usize, f64)>,
    /// Channel conductance, solver units (flow per pressure).
    pub conductance: f64,
    /// Index into [`Injection::ports`].
    pub port: usize,
}

/// The valve side of a port at equilibrium: flow into the port `supply_flow - supply_conductance
/// P` (solver units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Port {
    pub supply_flow: f64,
    pub supply_conductance: f64,
}

/// Orifices and ports of one film domain.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Injection {
    pub orifices: Vec<Orifice>,
    pub ports: Vec<Port>,
}

/// Dimensionless orifice conductance in solver units from physical values: `2 mu R G /
/// (C^3 L)` with `G = pi d^4 / (128 mu l)`, i.e. `pi d^4 R / (64 l C^3 L)` (independent of
/// the viscosity).
pub fn orifice_conductance(
    diameter_m: f64,
    length_m: f64,
    radius_m: f64,
    clearance_m: f64,
    bearing_length_m: f64,
) -> f64 {
    std::f64::consts::PI * diameter_m.powi(4) * radius_m
        / (64.0 * length_m * clearance_m.powi(3) * bearing_length_m)
}

/// Solver units of a physical hydraulic conductance `G` (m^3/(s Pa)): `2 mu R G / (C^3 L)`.
pub fn conductance_to_solver(
    g_m3_per_s_pa: f64,
    viscosity_pa_s: f64,
    radius_m: f64,
    clearance_m: f64,
    bearing_length_m: f64,
) -> f64 {
    2.0 * viscosity_pa_s * radius_m * g_m3_per_s_pa / (clearance_m.powi(3) * bearing_length_m)
}

impl Injection {
    /// Check the injection against a solver's grid: weights on unknown nodes, positive and
    /// summing to 1; conductances positive; ports that exist; every port conducting somewhere.
    pub fn validate(&self, solver: &Reynolds) -> Result<(), ReynoldsError> {
        let pat = &*solver.pattern;
        let bad = |s: String| Err(ReynoldsError::Injection(s));
        for (o, orf) in self.orifices.iter().enumerate() {
            if orf.port >= self.ports.len() {
                return bad(format!(
                    "orifice {o} feeds port {} of {}",
                    orf.port,
                    self.ports.len()
                ));
            }
            if !(orf.conductance > 0.0) || !orf.conductance.is_finite() {
                return bad(format!(
                    "orifice {o}: conductance must be positive, got {}",
                    orf.conductance
                ));
            }
            if orf.weights.is_empty() {
                return bad(format!("orifice {o}: empty footprint"));
            }
            let mut sum = 0.0;
            for &(m, w) in &orf.weights {
                if m >= pat.unknown.len() || pat.unknown[m] == usize::MAX {
                    return bad(format!(
                        "orifice {o}: node {m} is not an unknown of the grid (edge or outside)"
                    ));
                }
                if !(w > 0.0) || !w.is_finite() {
                    return bad(format!("orifice {o}: weight {w} must be positive"));
                }
                sum += w;
            }
            if (sum - 1.0).abs() > 1e-9 {
                return bad(format!("orifice {o}: weights sum to {sum}, not 1"));
            }
        }
        for (k, port) in self.ports.iter().enumerate() {
            if !port.supply_flow.is_finite()
                || !(port.supply_conductance >= 0.0)
                || !port.supply_conductance.is_finite()
            {
                return bad(format!(
                    "port {k}: supply flow {} and conductance {} must be finite, conductance >= 0",
                    port.supply_flow, port.supply_conductance
                ));
            }
            let feeds = self.orifices.iter().any(|o| o.port == k);
            if !feeds && !(port.supply_conductance > 0.0) {
                return bad(format!(
                    "port {k}: feeds no orifice and has no valve conductance (pressure undefined)"
                ));
            }
        }
        Ok(())
    }
}

impl Reynolds {
    /// Footprint weights of a circular orifice centred at (`theta_c`, `z_c`) with radii
    /// `r_theta` (rad) and `r_z` (zbar units) — an ellipse in the solver's coordinates —
    /// over the unknown nodes inside it: control-volume area times the Poiseuille exit profile
    /// `1 - r^2`, normalized to sum 1. An orifice narrower than the grid spacing (no node
    /// inside) is an error: refine the grid around it.
    pub fn orifice_footprint(
        &self,
        theta_c: f64,
        z_c: f64,
        r_theta: f64,
        r_z: f64,
    ) -> Result<Vec<(usize, f64)>, ReynoldsError> {
        let pat = &*self.pattern;
        let g = &pat.grid;
        let mut out = Vec::new();
        for &m in &pat.node {
            let (i, j) = (m % g.nt(), m / g.nt());
            let dt = (g.theta()[i] - theta_c) / r_theta;
            let dz = (g.z()[j] - z_c) / r_z;
            let r2 = dt * dt + dz * dz;
            if r2 < 1.0 {
                out.push((m, g.area(i, j) * (1.0 - r2)));
            }
        }
        let s: f64 = out.iter().map(|x| x.1).sum();
        if out.is_empty() || !(s > 0.0) {
            return Err(ReynoldsError::Injection(format!(
                "orifice at theta = {:.3} deg, zbar = {z_c:.3} (radii {:.3} deg, {r_z:.4}) covers \
                 no interior node: refine the grid around it",
                theta_c.to_degrees(),
                r_theta.to_degrees()
            )));
        }
        for x in &mut out {
            x.1 /= s;
        }
        Ok(out)
    }
}

/// The injection of one solve in the grid's units (conductances and flows divided by the
/// grid's mirror factor), with the footprints as unknown indices.
#[derive(Debug, Clone)]
pub(crate) struct Lumped {
    /// Per orifice: (unknown, weight).
    pub rows: Vec<Vec<(usize, f64)>>,
    /// Conductance of each orifice (grid units).
    pub g: Vec<f64>,
    /// Full-film conductance of each orifice (for reported flows).
    pub g_full: Vec<f64>,
    pub port: Vec<usize>,
    /// Per port: supply flow and `D_k` (grid units).
    pub supply: Vec<f64>,
    pub d: Vec<f64>,
}

impl Lumped {
    pub fn new(solver: &Reynolds, inj: &Injection) -> Result<Lumped, ReynoldsError> {
        inj.validate(solver)?;
        let pat = &*solver.pattern;
        let mirror = pat.grid.mirror();
        let rows = inj
            .orifices
            .iter()
            .map(|o| {
                o.weights
                    .iter()
                    .map(|&(m, w)| (pat.unknown[m], w))
                    .collect()
            })
            .collect();
        let g: Vec<f64> = inj
            .orifices
            .iter()
            .map(|o| o.conductance / mirror)
            .collect();
        let port: Vec<usize> = inj.orifices.iter().map(|o| o.port).collect();
        let supply = inj.ports.iter().map(|p| p.supply_flow / mirror).collect();
        let d = (0..inj.ports.len())
            .map(|k| {
                inj.ports[k].supply_conductance / mirror
                    + port
                        .iter()
                        .zip(&g)
                        .filter(|(pk, _)| **pk == k)
                        .map(|(_, gg)| gg)
                        .sum::<f64>()
            })
            .collect();
        Ok(Lumped {
            rows,
            g_full: inj.orifices.iter().map(|o| o.conductance).collect(),
            g,
            port,
            supply,
            d,
        })
    }

    pub fn n(&self) -> usize {
        self.g.len()
    }

    /// `C` of the static problem (ports eliminated), row-major `n_o x n_o`.
    pub fn c_static(&self) -> Vec<f64> {
        let n = self.n();
        let mut c = vec![0.0; n * n];
        for a in 0..n {
            c[a * n + a] = 12.0 * self.g[a];
            for b in 0..n {
                let k = self.port[a];
                if self.port[b] == k && self.d[k] > 0.0 {
                    c[a * n + b] -= 12.0 * self.g[a] * self.g[b] / self.d[k];
                }
            }
        }
        c
    }

    /// `C` with the port pressures held (perturbation solves).
    pub fn c_held(&self) -> Vec<f64> {
        let n = self.n();
        let mut c = vec![0.0; n * n];
        for a in 0..n {
            c[a * n + a] = 12.0 * self.g[a];
        }
        c
    }

    /// Static source of each unknown: `12 sum_k g_k F_k / D_k`.
    pub fn static_source(&self, n_unknowns: usize) -> Vec<f64> {
        let mut r = vec![0.0; n_unknowns];
        for (o, row) in self.rows.iter().enumerate() {
            let k = self.port[o];
            if !(self.d[k] > 0.0) {
                continue;
            }
            let s = 12.0 * self.g[o] * self.supply[k] / self.d[k];
            for &(u, w) in row {
                r[u] += s * w;
            }
        }
        r
    }

    /// `w_o^T x` for every orifice, `x` per unknown.
    pub fn means(&self, x: &[f64]) -> Vec<f64> {
        self.rows
            .iter()
            .map(|row| row.iter().map(|&(u, w)| w * x[u]).sum())
            .collect()
    }

    /// `U v` per unknown (free-node restriction by `skip`).
    pub fn spread(&self, v: &[f64], n_unknowns: usize, skip: &[bool]) -> Vec<f64> {
        let mut out = vec![0.0; n_unknowns];
        for (o, row) in self.rows.iter().enumerate() {
            for &(u, w) in row {
                if !skip[u] {
                    out[u] += w * v[o];
                }
            }
        }
        out
    }

    /// Port pressures for film means `a` (`a_o = w_o^T p`).
    pub fn port_pressures(&self, a: &[f64]) -> Vec<f64> {
        (0..self.d.len())
            .map(|k| {
                if !(self.d[k] > 0.0) {
                    return 0.0;
                }
                let s: f64 = (0..self.n())
                    .filter(|&o| self.port[o] == k)
                    .map(|o| self.g[o] * a[o])
                    .sum();
                (self.supply[k] + s) / self.d[k]
            })
            .collect()
    }
}

/// Solve the small dense system `a x = b` (row-major `n x n`, several right-hand sides stored
/// column by column in `b`, each of length `n`) by Gaussian elimination with partial pivoting.
pub(crate) fn dense_solve(
    mut a: Vec<f64>,
    n: usize,
    b: &mut [Vec<f64>],
) -> Result<(), ReynoldsError> {
    for col in 0..n {
        let (piv, big) = (col..n)
            .map(|r| (r, a[r * n + col].abs()))
            .fold((col, -1.0), |acc, x| if x.1 > acc.1 { x } else { acc });
        if !(big > 0.0) {
            return Err(ReynoldsError::Injection(
                "singular orifice/port system".to_string(),
            ));
        }
        if piv != col {
            for c in 0..n {
                a.swap(piv * n + c, col * n + c);
            }
            for rhs in b.iter_mut() {
                rhs.swap(piv, col);
            }
        }
        let d = a[col * n + col];
        for r in col + 1..n {
            let f = a[r * n + col] / d;
            if f == 0.0 {
                continue;
            }
            for c in col..n {
                a[r * n + c] -= f * a[col * n + c];
            }
            for rhs in b.iter_mut() {
                rhs[r] -= f * rhs[col];
            }
        }
    }
    for rhs in b.iter_mut() {
        for r in (0..n).rev() {
            let s: f64 = (r + 1..n).map(|c| a[r * n + c] * rhs[c]).sum();
            rhs[r] = (rhs[r] - s) / a[r * n + r];
        }
    }
    Ok(())
}

/// The Woodbury correction of one factorization: `Z = A^-1 U`, `T = U^T Z` over the free
/// unknowns of the factored set.
#[derive(Debug, Clone)]
pub(crate) struct Woodbury {
    pub lumped: Lumped,
    /// Column `o`: `A^-1 U e_o` per unknown.
    pub z: Vec<Vec<f64>>,
    /// `T` row-major.
    pub t: Vec<f64>,
}

impl Woodbury {
    /// Build from a factorization `solve` (in-place solve of one right-hand side per unknown)
    /// and the set it was made with.
    pub fn build(
        lumped: Lumped,
        n: usize,
        skip: &[bool],
        solve: &dyn Fn(&mut Vec<Vec<f64>>),
    ) -> Woodbury {
        let no = lumped.n();
        let mut z: Vec<Vec<f64>> = (0..no)
            .map(|o| {
                let mut e = vec![0.0; no];
                e[o] = 1.0;
                lumped.spread(&e, n, skip)
            })
            .collect();
        solve(&mut z);
        let mut t = vec![0.0; no * no];
        for b in 0..no {
            let m = lumped.means(&z[b]);
            for a in 0..no {
                t[a * no + b] = m[a];
            }
        }
        Woodbury { lumped, z, t }
    }

    /// Replace `y = A^-1 r` by `(A + U C U^T)^-1 r = y - Z C (I + T C)^-1 U^T y`.
    pub fn correct(&self, c: &[f64], y: &mut [f64]) -> Result<(), ReynoldsError> {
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
        let mut v = vec![self.lumped.means(y)];
        dense_solve(m, no, &mut v)?;
        let cs: Vec<f64> = (0..no)
            .map(|a| (0..no).map(|b| c[a * no + b] * v[0][b]).sum())
            .collect();
        for (o, col) in self.z.iter().enumerate() {
            if cs[o] != 0.0 {
                for (yi, zi) in y.iter_mut().zip(col) {
                    *yi -= cs[o] * zi;
                }
            }
        }
        Ok(())
    }
}

impl Coarse {
    /// An injection on the coarse grid: each fine footprint weight spread bilinearly to the
    /// coarse nodes around it (coarse edge nodes dropped, weights renormalized); the same
    /// conductances and ports. `None` when an orifice keeps no coarse interior node.
    pub fn restrict_injection(&self, fine: &Grid, inj: &Injection) -> Option<Injection> {
        let cs = &self.solver;
        let cg = cs.grid();
        let frac = |x: f64, a: f64, b: f64| -> f64 {
            if b > a {
                ((x - a) / (b - a)).clamp(0.0, 1.0)
            } else {
                0.5
            }
        };
        let mut orifices = Vec::with_capacity(inj.orifices.len());
        for o in &inj.orifices {
            let mut acc: std::collections::BTreeMap<usize, f64> = Default::default();
            for &(m, w) in &o.weights {
                let (i, j) = (m % fine.nt(), m / fine.nt());
                let (i0, i1) = self.bracket_t[i];
                let (j0, j1) = self.bracket_z[j];
                let ft = if i0 == i1 {
                    0.0
                } else {
                    frac(fine.theta()[i], cg.theta()[i0], cg.theta()[i1])
                };
                let fz = if j0 == j1 {
                    0.0
                } else {
                    frac(fine.z()[j], cg.z()[j0], cg.z()[j1])
                };
                for (ic, wt) in [(i0, 1.0 - ft), (i1, ft)] {
                    for (jc, wz) in [(j0, 1.0 - fz), (j1, fz)] {
                        let mc = cg.idx(ic, jc);
                        if wt * wz > 0.0 && cs.pattern.unknown[mc] != usize::MAX {
                            *acc.entry(mc).or_insert(0.0) += w * wt * wz;
                        }
                    }
                }
            }
            let sum: f64 = acc.values().sum();
            if !(sum > 0.0) {
                return None;
            }
            orifices.push(Orifice {
                weights: acc.into_iter().map(|(m, w)| (m, w / sum)).collect(),
                conductance: o.conductance,
                port: o.port,
            });
        }
        Some(Injection {
            orifices,
            ports: inj.ports.clone(),
        })
    }
}
