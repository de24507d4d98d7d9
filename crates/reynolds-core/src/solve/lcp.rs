//! The static solve: Gumbel (the linear problem, negative pressures discarded) or
//! Swift-Stieber (the complementarity problem by the primal-dual active-set iteration of the
//! [`super`] docs), with injection eliminated by the Woodbury identity.

use super::anderson::Anderson;
use super::update::Factor;
use super::{front, rupture, Cavitation, LcpOptions, StaticSolution};

/// Most solves of the ghost-value iteration of a settled Swift-Stieber solution, and the
/// change of the pressures (relative to the largest) at which it stops: well below the
/// equilibrium iterations' force tolerance (1e-9), so that they see a smooth force.
const GHOST_ITERATIONS: usize = 30;
const GHOST_TOL: f64 = 1e-12;
/// History of the Anderson acceleration of the ghost values.
const GHOST_DEPTH: usize = 6;
use crate::assembly::{Edges, Entry, Pattern, Reynolds};
use crate::error::ReynoldsError;
use crate::grid::{Field, Grid};
use crate::inject::{Injection, Lumped, Woodbury};
use faer::sparse::linalg::solvers::Llt;
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Mat, Side};

/// The linear problem of one static solve, before any cavitation set: face conductances,
/// sources, Dirichlet values and the injection.
struct Problem {
    lumped: Option<Lumped>,
    gt: Vec<f64>,
    gz: Vec<f64>,
    /// Couette source of each unknown.
    couette: Vec<f64>,
    /// Full-field pressure: the Dirichlet values, and the unknowns of the last linear solve.
    p: Vec<f64>,
    /// Right-hand side per unknown: Couette source, Dirichlet neighbours, injection source.
    b: Vec<f64>,
    /// Injection source per unknown (empty without injection).
    src: Vec<f64>,
    /// `C` of the static problem (ports eliminated), row-major.
    c_static: Vec<f64>,
    /// Scale of `b` for the complementarity tolerance.
    bscale: f64,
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
        self.solve_from(h, cavitation, edges, injection, warm, opts, None)
    }

    /// [`Reynolds::solve_injected`] again on the film of `prev` (a solution of this solver)
    /// with another injection (other port pressures, for example) and edge pressures, from
    /// `prev`'s factorization: its first active-set step needs no new factorization when
    /// its set is within [`LcpOptions::max_set_update`] nodes of the factored one (corrected,
    /// see the `update` module, as every later step of every solve).
    pub fn resolve_injected(
        &self,
        prev: &StaticSolution,
        edges: &Edges,
        injection: Option<&Injection>,
        warm: Option<&[bool]>,
        opts: &LcpOptions,
    ) -> Result<StaticSolution, ReynoldsError> {
        if !std::sync::Arc::ptr_eq(&prev.pattern, &self.pattern) {
            return Err(ReynoldsError::Grid(
                "resolve_injected: the previous solution is of another solver".into(),
            ));
        }
        let reuse = (prev.front.is_none()).then_some(&prev.factor);
        let (h, cavitation) = (&prev.film, prev.cavitation);
        self.solve_from(h, cavitation, edges, injection, warm, opts, reuse)
    }

    /// [`Reynolds::solve_injected`], starting from the factorization `reuse` of the same
    /// film if given.
    #[allow(clippy::too_many_arguments)]
    fn solve_from(
        &self,
        h: &Field,
        cavitation: Cavitation,
        edges: &Edges,
        injection: Option<&Injection>,
        warm: Option<&[bool]>,
        opts: &LcpOptions,
        reuse: Option<&Factor>,
    ) -> Result<StaticSolution, ReynoldsError> {
        let mut prob = self.problem(h, edges, injection)?;
        let n = self.pattern.node.len();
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
        let (mut factorizations, mut set_updates) = (0, 0);
        let mut iterations = 0;
        let mut last: Option<Factor> = reuse.cloned();
        loop {
            let corrected = last.as_ref().and_then(|f| {
                f.updated(
                    &self.pattern,
                    (&prob.gt, &prob.gz),
                    &active,
                    opts.max_set_update,
                )
            });
            let llt = match corrected {
                Some(f) => {
                    set_updates += usize::from(f.is_corrected());
                    f
                }
                None => {
                    factorizations += 1;
                    Factor::new(self.factorize(&prob.gt, &prob.gz, &active)?, &active)
                }
            };
            last = Some(llt.clone());
            let woodbury = self.linear_solve(&mut prob, &active, &llt, opts.refine)?;
            if cavitation == Cavitation::Gumbel {
                let mut sol = self.finish_gumbel(h, prob.p, active, factorizations, llt, woodbury);
                sol.set_updates = set_updates;
                return Ok(sol);
            }
            iterations += 1;
            let (next, changed) = self.update_set(&prob, &active, opts);
            let settled = changed == 0;
            if settled || iterations >= opts.max_iterations {
                if !settled && !opts.return_unsettled {
                    return Err(ReynoldsError::ActiveSetNotConverged {
                        iterations,
                        changed,
                    });
                }
                let cut_volumes = settled
                    && opts.cut_volume_rupture
                    && prob.lumped.is_none()
                    && cavitation == Cavitation::SwiftStieber;
                if settled && opts.subcell_rupture && !cut_volumes && prob.lumped.is_none() {
                    self.ghost_correct(&mut prob, &active, &llt);
                }
                let mut p = prob.p;
                if settled {
                    for (u, &a) in active.iter().enumerate() {
                        if a {
                            p[self.pattern.node[u]] = 0.0;
                        }
                    }
                }
                let mut front_state = None;
                if cut_volumes {
                    let cav = node_flags(&self.pattern, &active);
                    if let Some((fr, nodal, set)) = front::solve(&self.pattern, h, &p, &cav)? {
                        factorizations += fr.iterations;
                        p = nodal;
                        active = set;
                        front_state = Some(std::sync::Arc::new(fr));
                    }
                }
                // Unsettled, the last iterate: pressures of the current set (negative free
                // pressures kept, so that the perturbation solves see the operator they were
                // factored with), the updated set as the warm start of the next solve.
                let cavitated = node_flags(&self.pattern, &active);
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
                sol.set_updates = set_updates;
                sol.subcell = opts.subcell_rupture;
                sol.front = front_state;
                return Ok(sol);
            }
            active = next;
        }
    }

    /// The linear problem of film `h` with `edges` and `injection` (see [`Problem`]).
    fn problem(
        &self,
        h: &Field,
        edges: &Edges,
        injection: Option<&Injection>,
    ) -> Result<Problem, ReynoldsError> {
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
        Ok(Problem {
            lumped,
            gt,
            gz,
            couette,
            p,
            b,
            src,
            c_static,
            bscale,
        })
    }

    /// Solve the linear problem with the cavitated set `active` (its unknowns held at zero)
    /// on the factorization `llt`, the injection by the Woodbury identity, with one step of
    /// iterative refinement if asked ([`LcpOptions::refine`]); the pressures go to `prob.p`.
    /// Returns the Woodbury factors of the injection.
    ///
    /// The refinement step (the residual in the difference form of the fluxes, one more
    /// triangular solve) matters where face conductances differ by orders of magnitude (the
    /// deep-film recesses of a multirecess bearing, `DEEP_FILM^3 = 1e6` times the land):
    /// there the factorization's forward error put a noise of ~1e-9 of the load on the
    /// film force, which after refinement is ~1e-13 (measured at the table benchmark point
    /// of docs/multirecess.md).
    fn linear_solve(
        &self,
        prob: &mut Problem,
        active: &[bool],
        llt: &Factor,
        refine: bool,
    ) -> Result<Option<Woodbury>, ReynoldsError> {
        let pat = &*self.pattern;
        let n = pat.node.len();
        let woodbury = prob
            .lumped
            .as_ref()
            .map(|l| Woodbury::build(l.clone(), n, active, &|cols| solve_columns(llt, cols)));
        let rhs: Vec<f64> = (0..n)
            .map(|u| if active[u] { 0.0 } else { prob.b[u] })
            .collect();
        let x = solve_static(llt, woodbury.as_ref(), &prob.c_static, rhs)?;
        for (&m, &v) in pat.node.iter().zip(&x) {
            prob.p[m] = v;
        }
        if !refine {
            return Ok(woodbury);
        }
        let r = self.residual(prob, active);
        let d = solve_static(llt, woodbury.as_ref(), &prob.c_static, r)?;
        for (&m, &v) in pat.node.iter().zip(&d) {
            prob.p[m] += v;
        }
        Ok(woodbury)
    }

    /// Residual `b - M x` of the linear problem of set `active` at the unknowns of `prob.p`
    /// (zero on the cavitated rows): `M` the operator with the cavitated rows and columns
    /// reduced to their diagonal plus the injection term, applied in the difference form
    /// of the fluxes (no cancellation of large diagonal entries).
    fn residual(&self, prob: &Problem, active: &[bool]) -> Vec<f64> {
        let pat = &*self.pattern;
        let n = pat.node.len();
        let mut q = vec![0.0; pat.grid.len()];
        for u in (0..n).filter(|&u| !active[u]) {
            q[pat.node[u]] = prob.p[pat.node[u]];
        }
        let ax = pat.apply(&prob.gt, &prob.gz, &q);
        let mut r: Vec<f64> = (0..n)
            .map(|u| if active[u] { 0.0 } else { prob.b[u] - ax[u] })
            .collect();
        if let Some(l) = &prob.lumped {
            let xu: Vec<f64> = pat.node.iter().map(|&m| q[m]).collect();
            let a = l.means(&xu);
            let no = l.n();
            let ca: Vec<f64> = (0..no)
                .map(|o| (0..no).map(|k| prob.c_static[o * no + k] * a[k]).sum())
                .collect();
            let extra = l.spread(&ca, n, active);
            for u in 0..n {
                r[u] -= extra[u];
            }
        }
        r
    }

    /// The static pressures with the ghost values of the sub-cell rupture boundary at the
    /// first cavitated nodes (see [`super::rupture`]): the fixed point `g = Phi(p(g))` of the
    /// ghost values `g`, where `p(g)` is the solve on the factorization of the settled set
    /// (only the right-hand side changes) and `Phi` the double-root fit, by Anderson
    /// acceleration (the map's derivative is near -1 where the boundary lies well before the
    /// cavitated node, so plain iteration oscillates).
    fn ghost_correct(&self, prob: &mut Problem, active: &[bool], llt: &Factor) {
        let pat = &*self.pattern;
        let pscale = prob
            .p
            .iter()
            .fold(0.0f64, |s, v| s.max(v.abs()))
            .max(1e-300);
        let cuts = rupture::cuts(pat, &prob.p, active);
        if cuts.is_empty() {
            return;
        }
        let mut g: Vec<f64> = cuts.iter().map(|c| c.ghost).collect();
        let mut acc = Anderson::new(GHOST_DEPTH);
        for _ in 0..GHOST_ITERATIONS {
            let change = self.ghost_solve(prob, active, llt, &cuts, &g);
            if change <= GHOST_TOL * pscale {
                break;
            }
            let image: Vec<f64> = rupture::cuts(pat, &prob.p, active)
                .iter()
                .map(|c| c.ghost)
                .collect();
            g = acc.step(&g, &image);
        }
    }

    /// One solve of [`Reynolds::ghost_correct`]: the pressures with ghost values `g` at the
    /// cut faces `cuts` into `prob.p`; returns the largest change of a pressure.
    fn ghost_solve(
        &self,
        prob: &mut Problem,
        active: &[bool],
        llt: &Factor,
        cuts: &[rupture::Cut],
        g: &[f64],
    ) -> f64 {
        let pat = &*self.pattern;
        let n = pat.node.len();
        let mut x = Mat::<f64>::zeros(n, 1);
        for u in (0..n).filter(|&u| !active[u]) {
            x[(u, 0)] = prob.b[u];
        }
        for (c, &gc) in cuts.iter().zip(g) {
            let (f, _) = pat.faces[c.u][c.side];
            x[(c.u, 0)] += Pattern::g_of(f, &prob.gt, &prob.gz) * gc;
        }
        llt.solve_in_place(x.as_mut());
        let mut change = 0.0f64;
        for u in 0..n {
            let m = pat.node[u];
            change = change.max((x[(u, 0)] - prob.p[m]).abs());
            prob.p[m] = x[(u, 0)];
        }
        change
    }

    /// One active-set update: free nodes with negative pressure join the cavitated set,
    /// cavitated nodes with negative complementary flow `w = A p - b` leave it. Returns the
    /// next set and how many nodes changed.
    fn update_set(&self, prob: &Problem, active: &[bool], opts: &LcpOptions) -> (Vec<bool>, usize) {
        let pat = &*self.pattern;
        let n = pat.node.len();
        let p = &prob.p;
        let pscale = pat
            .node
            .iter()
            .fold(0.0f64, |s, &m| s.max(p[m].abs()))
            .max(1e-300);
        let mut ap = pat.apply(&prob.gt, &prob.gz, p);
        if let Some(l) = &prob.lumped {
            // The rank-n_o term and the injection source belong to the operator and the
            // right-hand side of the complementarity problem.
            let pu: Vec<f64> = pat.node.iter().map(|&m| p[m]).collect();
            let a = l.means(&pu);
            let no = l.n();
            let ca: Vec<f64> = (0..no)
                .map(|o| (0..no).map(|q| prob.c_static[o * no + q] * a[q]).sum())
                .collect();
            let extra = l.spread(&ca, n, &vec![false; n]);
            for u in 0..n {
                ap[u] += extra[u] - prob.src[u];
            }
        }
        let mut changed = 0;
        let mut next = active.to_vec();
        for u in 0..n {
            let m = pat.node[u];
            if active[u] {
                let w = ap[u] - prob.couette[u];
                if w < -opts.tol * prob.bscale {
                    next[u] = false;
                    changed += 1;
                }
            } else if p[m] < -opts.tol * pscale {
                next[u] = true;
                changed += 1;
            }
        }
        (next, changed)
    }

    /// The Gumbel solution: the linear solution with negative pressures discarded.
    fn finish_gumbel(
        &self,
        h: &Field,
        mut p: Vec<f64>,
        active: Vec<bool>,
        factorizations: usize,
        llt: Factor,
        woodbury: Option<Woodbury>,
    ) -> StaticSolution {
        let p_linear = p.clone();
        let mut cavitated = vec![false; p.len()];
        for &m in &self.pattern.node {
            if p[m] < 0.0 {
                p[m] = 0.0;
                cavitated[m] = true;
            }
        }
        let mut sol = self.finish(
            h,
            Cavitation::Gumbel,
            p,
            p_linear,
            active,
            cavitated,
            factorizations,
            llt,
            true,
        );
        sol.set_injection(woodbury);
        sol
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
        llt: Factor,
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
            set_updates: 0,
            settled,
            subcell: false,
            factor: llt,
            woodbury: None,
            port_pressures: Vec::new(),
            orifice_flows: Vec::new(),
            front: None,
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
        // Only the coarse set is used: no sub-cell boundary there.
        let lcp = LcpOptions {
            return_unsettled: true,
            subcell_rupture: false,
            cut_volume_rupture: false,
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
        factorize_shifted(&self.pattern, gt, gz, active, None)
    }
}

/// [`Reynolds::factorize`] with an optional increment of the diagonal per unknown (the cut
/// faces of the sub-cell rupture boundary, [`super::rupture`]).
pub(super) fn factorize_shifted(
    pat: &Pattern,
    gt: &[f64],
    gz: &[f64],
    active: &[bool],
    shift: Option<&[f64]>,
) -> Result<Llt<usize, f64>, ReynoldsError> {
    FACTORIZATIONS.with(|c| c.set(c.get() + 1));
    let n = pat.node.len();
    let mut diag = vec![0.0; n];
    for (u, fs) in pat.faces.iter().enumerate() {
        diag[u] = fs.iter().map(|&(f, _)| Pattern::g_of(f, gt, gz)).sum();
    }
    if let Some(s) = shift {
        for (d, v) in diag.iter_mut().zip(s) {
            *d += v;
        }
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

thread_local! {
    static FACTORIZATIONS: std::cell::Cell<u64> = const { std::cell::Cell::new(0) };
}

/// Sparse factorizations performed on the calling thread so far (every grid, coarse levels
/// included): lets a test show that some work needs none.
pub fn factorizations_on_this_thread() -> u64 {
    FACTORIZATIONS.with(|c| c.get())
}

/// `(A + U C U^T)^-1 rhs` (one value per unknown) on the factorization of `A` with the
/// Woodbury factors of the injection (`C` = `c`), or `A^-1 rhs` without injection.
fn solve_static(
    llt: &Factor,
    woodbury: Option<&Woodbury>,
    c: &[f64],
    rhs: Vec<f64>,
) -> Result<Vec<f64>, ReynoldsError> {
    let mut cols = vec![rhs];
    solve_columns(llt, &mut cols);
    let mut y = cols.pop().expect("one column");
    if let Some(wb) = woodbury {
        wb.correct(c, &mut y)?;
    }
    Ok(y)
}

/// Solve each column (one value per unknown) in place with a factorization.
fn solve_columns(llt: &Factor, cols: &mut [Vec<f64>]) {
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
}
