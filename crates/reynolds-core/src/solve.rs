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

use crate::assembly::{Edges, Entry, Pattern, Reynolds};
use crate::error::ReynoldsError;
use crate::grid::{Field, Grid};
use crate::inject::{Injection, Lumped, Woodbury};
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::Llt;
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Mat, Side};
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
}

impl Default for LcpOptions {
    fn default() -> Self {
        LcpOptions {
            max_iterations: 60,
            tol: 1e-10,
            return_unsettled: false,
        }
    }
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
    /// Whether the active set satisfied the complementarity conditions (always true for
    /// Gumbel and unless [`LcpOptions::return_unsettled`] was asked for).
    pub settled: bool,
    llt: Llt<usize, f64>,
    /// Orifices and ports, with the Woodbury factors of the factored set.
    woodbury: Option<Woodbury>,
    /// Static port pressures (solver units), one per port of the injection.
    pub port_pressures: Vec<f64>,
    /// Static orifice flows into the film (solver flow units, whole film), one per orifice.
    pub orifice_flows: Vec<f64>,
}

/// Response of the film to one generalized coordinate `q` of the film thickness: pressure
/// per unit displacement (`dp/dq`) and per unit velocity (`dp/dq'`, with `q' = dq/dtau`), at
/// every node (zero on the edges and in the cavitated zone).
#[derive(Debug, Clone, PartialEq)]
pub struct Perturbation {
    pub displacement: Vec<f64>,
    pub velocity: Vec<f64>,
}

impl Reynolds {
    /// Solve the static problem for film `h` with the given cavitation condition and edge
    /// pressures. `warm` is the active set of a nearby Swift-Stieber solution
    /// ([`StaticSolution::active_set`]) to start from.
    pub fn solve(
        &self,
        h: &Field,
        cavitation: Cavitation,
        edges: &Edges,
        warm: Option<&[bool]>,
    ) -> Result<StaticSolution, ReynoldsError> {
        self.solve_with(h, cavitation, edges, warm, &LcpOptions::default())
    }

    /// [`Reynolds::solve`] with explicit active-set options.
    pub fn solve_with(
        &self,
        h: &Field,
        cavitation: Cavitation,
        edges: &Edges,
        warm: Option<&[bool]>,
        opts: &LcpOptions,
    ) -> Result<StaticSolution, ReynoldsError> {
        self.solve_injected(h, cavitation, edges, None, warm, opts)
    }

    /// [`Reynolds::solve_with`] with injection through orifices fed by ports at lumped
    /// pressures (see [`crate::inject`]): the port pressures are eliminated by the Woodbury
    /// identity on the same sparse factorization.
    pub fn solve_injected(
        &self,
        h: &Field,
        cavitation: Cavitation,
        edges: &Edges,
        injection: Option<&Injection>,
        warm: Option<&[bool]>,
        opts: &LcpOptions,
    ) -> Result<StaticSolution, ReynoldsError> {
        let pat = &*self.pattern;
        let lumped = match injection {
            Some(inj) if !inj.orifices.is_empty() || !inj.ports.is_empty() => {
                Some(Lumped::new(self, inj)?)
            }
            _ => None,
        };
        pat.check_field(h, "film thickness")?;
        check_positive(&pat.grid, h)?;
        let n = pat.node.len();
        let (gt, gz) = pat.conductances(h, None);
        let couette = pat.couette(h);
        // Full-field pressure with the Dirichlet values in place.
        let mut p = vec![0.0; pat.grid.len()];
        for (m, pm) in p.iter_mut().enumerate() {
            if pat.unknown[m] == usize::MAX {
                *pm = pat.edge_value(m, edges);
            }
        }
        // Right-hand side without cavitation: Couette source plus Dirichlet neighbours.
        let b: Vec<f64> = (0..n)
            .map(|u| {
                couette[u]
                    + pat.faces[u]
                        .iter()
                        .filter(|(_, nb)| pat.unknown[*nb] == usize::MAX)
                        .map(|&(f, nb)| Pattern::g_of(f, &gt, &gz) * p[nb])
                        .sum::<f64>()
            })
            .collect();
        let src = lumped
            .as_ref()
            .map(|l| l.static_source(n))
            .unwrap_or_default();
        let c_static = lumped.as_ref().map(|l| l.c_static()).unwrap_or_default();
        let b: Vec<f64> = if src.is_empty() {
            b
        } else {
            b.iter().zip(&src).map(|(x, y)| x + y).collect()
        };
        let bscale = b.iter().fold(0.0f64, |s, v| s.max(v.abs())).max(1e-300);

        // Cold start: the set of the same problem on the next coarser grid (recursively),
        // prolonged; PDAS then corrects the one or two node layers it is off by. Without a
        // coarse level: the linear (full-Sommerfeld) solution's negative region.
        let mut coarse_factorizations = 0;
        // With injection the coarse levels carry it too (restricted footprints): without it
        // they would start from the passive cavitated zone, far larger than the injected one,
        // and the set would free about one column per iteration. Where an orifice keeps no
        // coarse node, the full film is the start.
        let mut active = match (cavitation, warm) {
            (Cavitation::SwiftStieber, Some(w)) if w.len() == n => w.to_vec(),
            (Cavitation::SwiftStieber, _) => {
                match self.cold_start_set(h, edges, injection, opts, &mut coarse_factorizations)? {
                    Some(set) => set,
                    None => vec![false; n],
                }
            }
            _ => vec![false; n],
        };
        let mut factorizations = 0;
        let mut iterations = 0;
        loop {
            let llt = self.factorize(&gt, &gz, &active)?;
            factorizations += 1;
            let mut x = Mat::<f64>::zeros(n, 1);
            for u in 0..n {
                x[(u, 0)] = if active[u] { 0.0 } else { b[u] };
            }
            llt.solve_in_place(x.as_mut());
            let woodbury = match &lumped {
                Some(l) => {
                    let wb =
                        Woodbury::build(l.clone(), n, &active, &|cols| solve_columns(&llt, cols));
                    let mut y: Vec<f64> = (0..n).map(|u| x[(u, 0)]).collect();
                    wb.correct(&c_static, &mut y)?;
                    for u in 0..n {
                        x[(u, 0)] = y[u];
                    }
                    Some(wb)
                }
                None => None,
            };
            for u in 0..n {
                p[pat.node[u]] = x[(u, 0)];
            }
            if cavitation == Cavitation::Gumbel {
                let p_linear = p.clone();
                let mut cavitated = vec![false; p.len()];
                for &m in &pat.node {
                    if p[m] < 0.0 {
                        p[m] = 0.0;
                        cavitated[m] = true;
                    }
                }
                let mut sol = self.finish(
                    h,
                    cavitation,
                    p,
                    p_linear,
                    active,
                    cavitated,
                    factorizations,
                    llt,
                    true,
                );
                sol.set_injection(woodbury);
                return Ok(sol);
            }
            iterations += 1;
            let pscale = pat
                .node
                .iter()
                .fold(0.0f64, |s, &m| s.max(p[m].abs()))
                .max(1e-300);
            let mut ap = pat.apply(&gt, &gz, &p);
            if let Some(l) = &lumped {
                // The rank-n_o term and the injection source belong to the operator and the
                // right-hand side of the complementarity problem.
                let pu: Vec<f64> = pat.node.iter().map(|&m| p[m]).collect();
                let a = l.means(&pu);
                let no = l.n();
                let ca: Vec<f64> = (0..no)
                    .map(|o| (0..no).map(|q| c_static[o * no + q] * a[q]).sum())
                    .collect();
                let extra = l.spread(&ca, n, &vec![false; n]);
                for u in 0..n {
                    ap[u] += extra[u] - src[u];
                }
            }
            let mut changed = 0;
            let mut next = active.clone();
            for u in 0..n {
                let m = pat.node[u];
                if active[u] {
                    let w = ap[u] - couette[u];
                    if w < -opts.tol * bscale {
                        next[u] = false;
                        changed += 1;
                    }
                } else if p[m] < -opts.tol * pscale {
                    next[u] = true;
                    changed += 1;
                }
            }
            let settled = changed == 0;
            if settled || iterations >= opts.max_iterations {
                if !settled && !opts.return_unsettled {
                    return Err(ReynoldsError::ActiveSetNotConverged {
                        iterations,
                        changed,
                    });
                }
                if settled {
                    for (u, &a) in active.iter().enumerate() {
                        if a {
                            p[pat.node[u]] = 0.0;
                        }
                    }
                }
                // Unsettled, the last iterate: pressures of the current set (negative free
                // pressures kept, so that the perturbation solves see the operator they were
                // factored with), the updated set as the warm start of the next solve.
                let cavitated = node_flags(pat, &active);
                let p_linear = p.clone();
                let mut sol = self.finish(
                    h,
                    cavitation,
                    p,
                    p_linear,
                    active,
                    cavitated,
                    factorizations,
                    llt,
                    settled,
                );
                if !settled {
                    sol.active = next;
                }
                sol.set_injection(woodbury);
                sol.coarse_factorizations = coarse_factorizations;
                return Ok(sol);
            }
            active = next;
        }
    }

    /// Assemble the operator of film `h` (no cavitation) and factorize it once: what one
    /// factorization costs, for benchmarks.
    pub fn factorize_film(&self, h: &Field) -> Result<(), ReynoldsError> {
        let pat = &*self.pattern;
        pat.check_field(h, "film thickness")?;
        let (gt, gz) = pat.conductances(h, None);
        self.factorize(&gt, &gz, &vec![false; pat.node.len()])
            .map(|_| ())
    }

    #[allow(clippy::too_many_arguments)]
    fn finish(
        &self,
        h: &Field,
        cavitation: Cavitation,
        p: Vec<f64>,
        p_linear: Vec<f64>,
        active: Vec<bool>,
        cavitated: Vec<bool>,
        factorizations: usize,
        llt: Llt<usize, f64>,
        settled: bool,
    ) -> StaticSolution {
        StaticSolution {
            pattern: self.pattern.clone(),
            film: h.clone(),
            cavitation,
            p,
            p_linear,
            factored: active.clone(),
            active,
            cavitated,
            factorizations,
            coarse_factorizations: 0,
            settled,
            llt,
            woodbury: None,
            port_pressures: Vec::new(),
            orifice_flows: Vec::new(),
        }
    }

    /// Cavitation set to start a cold Swift-Stieber solve from: solve on the coarse grid and
    /// prolong its set (a fine node is cavitated when most of the coarse nodes around it are).
    fn cold_start_set(
        &self,
        h: &Field,
        edges: &Edges,
        injection: Option<&Injection>,
        opts: &LcpOptions,
        coarse_factorizations: &mut usize,
    ) -> Result<Option<Vec<bool>>, ReynoldsError> {
        let pat = &*self.pattern;
        let n = pat.node.len();
        let Some(c) = &self.coarse else {
            return Ok(Some(vec![false; n]));
        };
        let coarse_injection = match injection {
            Some(inj) if !inj.orifices.is_empty() => match c.restrict_injection(&pat.grid, inj) {
                Some(ci) => Some(ci),
                None => return Ok(None),
            },
            _ => None,
        };
        let hc = c.restrict(&pat.grid, h);
        let lcp = LcpOptions {
            return_unsettled: true,
            ..*opts
        };
        let sc = c.solver.solve_injected(
            &hc,
            Cavitation::SwiftStieber,
            edges,
            coarse_injection.as_ref(),
            None,
            &lcp,
        )?;
        *coarse_factorizations += sc.factorizations + sc.coarse_factorizations;
        let cg = c.solver.grid();
        let flag = |ic: usize, jc: usize| -> f64 {
            if sc.cavitated[cg.idx(ic, jc)] {
                1.0
            } else {
                0.0
            }
        };
        let fine_nt = pat.grid.nt();
        Ok(Some(
            pat.node
                .iter()
                .map(|&m| {
                    let (i, j) = (m % fine_nt, m / fine_nt);
                    let (i0, i1) = c.bracket_t[i];
                    let (j0, j1) = c.bracket_z[j];
                    let v = 0.25 * (flag(i0, j0) + flag(i1, j0) + flag(i0, j1) + flag(i1, j1));
                    v > 0.5
                })
                .collect(),
        ))
    }

    /// Numeric Cholesky factorization of the operator with the cavitated unknowns' rows and
    /// columns reduced to their diagonal.
    fn factorize(
        &self,
        gt: &[f64],
        gz: &[f64],
        active: &[bool],
    ) -> Result<Llt<usize, f64>, ReynoldsError> {
        FACTORIZATIONS.with(|c| c.set(c.get() + 1));
        let pat = &*self.pattern;
        let n = pat.node.len();
        let mut diag = vec![0.0; n];
        for (u, fs) in pat.faces.iter().enumerate() {
            diag[u] = fs.iter().map(|&(f, _)| Pattern::g_of(f, gt, gz)).sum();
        }
        let values: Vec<f64> = pat
            .entries
            .iter()
            .zip(&pat.row_idx)
            .map(|(&(col, e), &row)| match e {
                Entry::Diag => diag[col],
                Entry::Off(f) => {
                    if active[col] || active[row] {
                        0.0
                    } else {
                        -Pattern::g_of(f, gt, gz)
                    }
                }
            })
            .collect();
        let sym = SymbolicSparseColMatRef::new_checked(n, n, &pat.col_ptr, None, &pat.row_idx);
        let mat = SparseColMatRef::new(sym, &values);
        Llt::try_new_with_symbolic(pat.symbolic.clone(), mat, Side::Lower)
            .map_err(|e| ReynoldsError::Factorization(format!("{e:?}")))
    }
}

thread_local! {
    static FACTORIZATIONS: std::cell::Cell<u64> = const { std::cell::Cell::new(0) };
}

/// Sparse factorizations performed on the calling thread so far (every grid, coarse levels
/// included): lets a test show that some work needs none.
pub fn factorizations_on_this_thread() -> u64 {
    FACTORIZATIONS.with(|c| c.get())
}

/// Solve each column (one value per unknown) in place with a factorization.
fn solve_columns(llt: &Llt<usize, f64>, cols: &mut [Vec<f64>]) {
    if cols.is_empty() {
        return;
    }
    let n = cols[0].len();
    let mut m = Mat::<f64>::zeros(n, cols.len());
    for (c, col) in cols.iter().enumerate() {
        for (u, v) in col.iter().enumerate() {
            m[(u, c)] = *v;
        }
    }
    llt.solve_in_place(m.as_mut());
    for (c, col) in cols.iter_mut().enumerate() {
        for (u, v) in col.iter_mut().enumerate() {
            *v = m[(u, c)];
        }
    }
}

/// Per-node flags from per-unknown flags (Dirichlet nodes false).
fn node_flags(pat: &Pattern, per_unknown: &[bool]) -> Vec<bool> {
    let mut v = vec![false; pat.grid.len()];
    for (u, &a) in per_unknown.iter().enumerate() {
        v[pat.node[u]] = a;
    }
    v
}

fn check_positive(grid: &Grid, h: &Field) -> Result<(), ReynoldsError> {
    for (m, &v) in h.node.iter().enumerate() {
        if !(v > 0.0) {
            let (i, j) = (m % grid.nt(), m / grid.nt());
            return Err(ReynoldsError::NonPositiveFilm {
                h: v,
                theta_deg: grid.theta()[i].to_degrees(),
                z: grid.z()[j],
            });
        }
    }
    let bad = h.face_t.iter().chain(&h.face_z).find(|v| !(**v > 0.0));
    if let Some(&v) = bad {
        return Err(ReynoldsError::NonPositiveFilm {
            h: v,
            theta_deg: f64::NAN,
            z: f64::NAN,
        });
    }
    Ok(())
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

    /// Film force on the journal `[Fx, Fy] = -sum p (cos, sin) dA` (dimensionless,
    /// `dA = dtheta dzbar`).
    pub fn force(&self) -> [f64; 2] {
        crate::integrate::force(self.grid(), &self.p)
    }

    /// Lund's perturbation solves for each generalized coordinate whose film derivative
    /// `dh/dq` is given: displacement and velocity responses, with the factorization of the
    /// converged operator (no new factorization).
    ///
    /// Displacement: `A p_q = -6 dz (dh_e - dh_w) - (dA/dq) p0`, where `dA/dq` has the face
    /// conductances of `3 h^2 dh/dq`. Velocity: `A p_q' = -12 (dh/dq) dth dz`. With
    /// Swift-Stieber both are zero on the cavitated nodes (the rupture boundary is held
    /// fixed, as in the classical tables); with Gumbel they are solved on the whole domain
    /// and discarded where the linear static pressure is negative.
    pub fn perturb(&self, dh: &[&Field]) -> Result<Vec<Perturbation>, ReynoldsError> {
        let pat = &*self.pattern;
        let g = &pat.grid;
        let n = pat.node.len();
        let k = dh.len();
        let mut rhs = Mat::<f64>::zeros(n, 2 * k);
        for (c, d) in dh.iter().enumerate() {
            pat.check_field(d, "film derivative")?;
            let (dgt, dgz) = pat.conductances(&self.film, Some(d));
            let dcouette = pat.couette(d);
            let dap = pat.apply(&dgt, &dgz, &self.p_linear);
            for u in 0..n {
                if self.factored[u] {
                    continue;
                }
                let m = pat.node[u];
                let (i, j) = (m % g.nt(), m / g.nt());
                rhs[(u, 2 * c)] = dcouette[u] - dap[u];
                rhs[(u, 2 * c + 1)] = -12.0 * d.node[m] * g.area(i, j);
            }
        }
        self.llt.solve_in_place(rhs.as_mut());
        if let Some(wb) = &self.woodbury {
            let c_held = wb.lumped.c_held();
            for c in 0..2 * k {
                let mut y: Vec<f64> = (0..n).map(|u| rhs[(u, c)]).collect();
                wb.correct(&c_held, &mut y)?;
                for u in 0..n {
                    rhs[(u, c)] = y[u];
                }
            }
        }
        let out = (0..k)
            .map(|c| {
                let mut disp = vec![0.0; g.len()];
                let mut vel = vec![0.0; g.len()];
                for u in 0..n {
                    let m = pat.node[u];
                    if !self.cavitated[m] {
                        disp[m] = rhs[(u, 2 * c)];
                        vel[m] = rhs[(u, 2 * c + 1)];
                    }
                }
                Perturbation {
                    displacement: disp,
                    velocity: vel,
                }
            })
            .collect();
        Ok(out)
    }
}

impl StaticSolution {
    fn set_injection(&mut self, woodbury: Option<Woodbury>) {
        let Some(wb) = woodbury else {
            return;
        };
        let pat = &*self.pattern;
        // The linear solution (Gumbel: before negative pressures are discarded) is the one
        // the port balances hold for.
        let pu: Vec<f64> = pat.node.iter().map(|&m| self.p_linear[m]).collect();
        let a = wb.lumped.means(&pu);
        self.port_pressures = wb.lumped.port_pressures(&a);
        self.orifice_flows = (0..wb.lumped.n())
            .map(|o| wb.lumped.g_full[o] * (self.port_pressures[wb.lumped.port[o]] - a[o]))
            .collect();
        self.woodbury = Some(wb);
    }

    /// Number of orifices of the injection (0 without).
    pub fn n_orifices(&self) -> usize {
        self.woodbury.as_ref().map_or(0, |w| w.lumped.n())
    }

    /// Flow-weighted mean `w_o^T f` of a node field over each orifice's footprint.
    pub fn orifice_means(&self, f: &[f64]) -> Vec<f64> {
        let Some(wb) = &self.woodbury else {
            return Vec::new();
        };
        let pat = &*self.pattern;
        let fu: Vec<f64> = pat.node.iter().map(|&m| f[m]).collect();
        wb.lumped.means(&fu)
    }

    /// Film response to a unit pressure at each port (the others held at zero), with the
    /// factorization of the converged operator: one field per port (zero on the edges and
    /// in the cavitated zone). Together with [`StaticSolution::perturb`] (port pressures
    /// held) these are the responses that the port balances combine.
    pub fn port_responses(&self) -> Result<Vec<Vec<f64>>, ReynoldsError> {
        let Some(wb) = &self.woodbury else {
            return Ok(Vec::new());
        };
        let pat = &*self.pattern;
        let n = pat.node.len();
        let l = &wb.lumped;
        let c_held = l.c_held();
        (0..l.d.len())
            .map(|k| {
                let mut y = vec![0.0; n];
                for o in (0..l.n()).filter(|&o| l.port[o] == k) {
                    let s = 12.0 * l.g[o];
                    for (yi, zi) in y.iter_mut().zip(&wb.z[o]) {
                        *yi += s * zi;
                    }
                }
                wb.correct(&c_held, &mut y)?;
                let mut f = vec![0.0; pat.grid.len()];
                for (&m, &yu) in pat.node.iter().zip(&y) {
                    if !self.cavitated[m] {
                        f[m] = yu;
                    }
                }
                Ok(f)
            })
            .collect()
    }
}

/// The perturbation problem of a [`StaticSolution`] as dense matrices over its unknowns, for
/// checks that solve it independently of the factorization and of the Woodbury path (small
/// grids only: `n x n` storage).
#[derive(Debug, Clone)]
pub struct DenseSystem {
    /// Node of each unknown.
    pub node: Vec<usize>,
    /// Row-major `n x n` operator with the port pressures held: the film operator of the
    /// factored cavitation set (identity rows and columns on cavitated unknowns) plus
    /// `12 sum_o G_o w_o w_o^T` on the free unknowns (grid units).
    pub matrix: Vec<f64>,
    /// Right-hand sides per film derivative: displacement and velocity (as
    /// [`StaticSolution::perturb`]).
    pub displacement_rhs: Vec<Vec<f64>>,
    pub velocity_rhs: Vec<Vec<f64>>,
    /// Per port: the right-hand side of a unit port pressure, `12 sum_{o in k} G_o w_o`.
    pub port_rhs: Vec<Vec<f64>>,
    /// Per orifice: weights per unknown (free unknowns), whole-film conductance, port.
    pub orifices: Vec<DenseOrifice>,
}

/// One orifice of a [`DenseSystem`].
#[derive(Debug, Clone)]
pub struct DenseOrifice {
    /// (unknown, weight) over the free unknowns of its footprint.
    pub weights: Vec<(usize, f64)>,
    /// Whole-film conductance (solver units).
    pub conductance: f64,
    pub port: usize,
}

impl StaticSolution {
    /// The dense form of the perturbation problem (see [`DenseSystem`]).
    #[doc(hidden)]
    pub fn dense_perturbation_system(&self, dh: &[&Field]) -> Result<DenseSystem, ReynoldsError> {
        let pat = &*self.pattern;
        let g = &pat.grid;
        let n = pat.node.len();
        let (gt, gz) = pat.conductances(&self.film, None);
        let mut a = vec![0.0; n * n];
        for (u, fs) in pat.faces.iter().enumerate() {
            a[u * n + u] = fs.iter().map(|&(f, _)| Pattern::g_of(f, &gt, &gz)).sum();
        }
        for (&(col, e), &row) in pat.entries.iter().zip(&pat.row_idx) {
            if let Entry::Off(f) = e {
                if !(self.factored[col] || self.factored[row]) {
                    a[row * n + col] = -Pattern::g_of(f, &gt, &gz);
                }
            }
        }
        let mut orifices = Vec::new();
        let mut port_rhs = Vec::new();
        if let Some(wb) = &self.woodbury {
            let l = &wb.lumped;
            port_rhs = vec![vec![0.0; n]; l.d.len()];
            for o in 0..l.n() {
                let w: Vec<(usize, f64)> = l.rows[o]
                    .iter()
                    .copied()
                    .filter(|&(u, _)| !self.factored[u])
                    .collect();
                for &(u, wu) in &w {
                    for &(v, wv) in &w {
                        a[u * n + v] += 12.0 * l.g[o] * wu * wv;
                    }
                    port_rhs[l.port[o]][u] += 12.0 * l.g[o] * wu;
                }
                orifices.push(DenseOrifice {
                    weights: w,
                    conductance: l.g_full[o],
                    port: l.port[o],
                });
            }
        }
        let mut displacement_rhs = Vec::new();
        let mut velocity_rhs = Vec::new();
        for d in dh {
            pat.check_field(d, "film derivative")?;
            let (dgt, dgz) = pat.conductances(&self.film, Some(d));
            let dcouette = pat.couette(d);
            let dap = pat.apply(&dgt, &dgz, &self.p_linear);
            let mut rd = vec![0.0; n];
            let mut rv = vec![0.0; n];
            for u in 0..n {
                if self.factored[u] {
                    continue;
                }
                let m = pat.node[u];
                let (i, j) = (m % g.nt(), m / g.nt());
                rd[u] = dcouette[u] - dap[u];
                rv[u] = -12.0 * d.node[m] * g.area(i, j);
            }
            displacement_rhs.push(rd);
            velocity_rhs.push(rv);
        }
        Ok(DenseSystem {
            node: pat.node.clone(),
            matrix: a,
            displacement_rhs,
            velocity_rhs,
            port_rhs,
            orifices,
        })
    }
}
