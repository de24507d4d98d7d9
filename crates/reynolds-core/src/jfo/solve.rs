//! The primal-dual active-set iteration of the mass-conserving problem (see [`super`]): the
//! balances, the matrix of one partition, and the iteration.

use super::factor::Factor;
use super::{Jfo, JfoOptions, JfoSolution, Supply};
use crate::assembly::{Edges, Face, Pattern};
use crate::error::ReynoldsError;
use crate::grid::Field;
use crate::solve::Cavitation;
use faer::Mat;

/// The film-dependent coefficients of the balances: face conductances and the Couette and
/// squeeze coefficients.
pub(super) struct Coefficients {
    pub gt: Vec<f64>,
    pub gz: Vec<f64>,
}

/// Conductances of film `h` (or, with `dh`, their derivatives) with the leading faces of
/// the rows whose leading edge is starved removed (see "Starved leading edge" in the module
/// docs of [`super`]); `starved` has one flag per row.
pub(super) fn coefficients(
    pat: &Pattern,
    h: &Field,
    dh: Option<&Field>,
    starved: &[bool],
) -> Coefficients {
    let (mut gt, gz) = pat.conductances(h, dh);
    let nft = pat.grid.n_theta_faces();
    for (j, &s) in starved.iter().enumerate() {
        if s {
            gt[j * nft] = 0.0;
        }
    }
    Coefficients { gt, gz }
}

/// East and west circumferential face indices of unknown `u`.
#[inline]
pub(super) fn east_west(pat: &Pattern, u: usize) -> (usize, usize) {
    match (pat.faces[u][0].0, pat.faces[u][1].0) {
        (Face::T(e), Face::T(w)) => (e, w),
        _ => unreachable!("east and west faces are circumferential"),
    }
}

/// The balances `R_u` of every unknown for full-node fields `p`, `theta` (see the module
/// docs of [`super`]), with film `h`, its rate `hdot` (None: steady) and conductances `c`.
/// Linear in `(p, theta)`; also the derivative of the balances with respect to the film when
/// `c` holds the conductance derivatives and `h`/`hdot` the film derivatives (the caller
/// chooses which terms it wants).
pub(super) fn balances(
    pat: &Pattern,
    c: &Coefficients,
    h: &Field,
    hdot: Option<&Field>,
    p: &[f64],
    theta: &[f64],
) -> Vec<f64> {
    let g = &pat.grid;
    let nt = g.nt();
    (0..pat.node.len())
        .map(|u| {
            let m = pat.node[u];
            let (i, j) = (m % nt, m / nt);
            let diff: f64 = pat.faces[u]
                .iter()
                .map(|&(f, nb)| Pattern::g_of(f, &c.gt, &c.gz) * (p[m] - p[nb]))
                .sum();
            let (e, w) = east_west(pat, u);
            let west = pat.faces[u][1].1;
            let couette = 6.0 * g.dz(j) * (theta[m] * h.face_t[e] - theta[west] * h.face_t[w]);
            let squeeze = hdot.map_or(0.0, |hd| 12.0 * g.area(i, j) * theta[m] * hd.node[m]);
            diff + couette + squeeze
        })
        .collect()
}

impl Jfo {
    /// Solve the mass-conserving problem for film `h` (and film rate `hdot = dh/dtau`, None
    /// for a steady film) with edge pressures `edges` and leading-edge `supply`. `warm` is the
    /// partition of a nearby solution ([`JfoSolution::cavitated_set`]); without it the
    /// Swift-Stieber set of the same film is the start.
    pub fn solve(
        &self,
        h: &Field,
        hdot: Option<&Field>,
        edges: &Edges,
        supply: &Supply,
        warm: Option<&[bool]>,
        opts: &JfoOptions,
    ) -> Result<JfoSolution, ReynoldsError> {
        self.solve_with_source(h, hdot, edges, supply, None, warm, opts)
    }

    /// [`Jfo::solve`] with a fixed source added to every balance (one value per unknown):
    /// the history terms of a time step ([`Jfo::step`]).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn solve_with_source(
        &self,
        h: &Field,
        hdot: Option<&Field>,
        edges: &Edges,
        supply: &Supply,
        source: Option<&[f64]>,
        warm: Option<&[bool]>,
        opts: &JfoOptions,
    ) -> Result<JfoSolution, ReynoldsError> {
        let pat = &*self.reynolds.pattern;
        let n = pat.node.len();
        pat.check_field(h, "film thickness")?;
        if let Some(hd) = hdot {
            pat.check_field(hd, "film rate")?;
        }
        if !(supply.leading >= 0.0 && supply.leading <= 1.0) {
            return Err(ReynoldsError::Grid(format!(
                "supply film fraction must be in [0, 1], got {}",
                supply.leading
            )));
        }
        let mut cold_start_factorizations = 0;
        let mut cav = match warm {
            Some(w) if w.len() == n => w.to_vec(),
            _ => {
                // Checks the film (positive) as well.
                let ss = self
                    .reynolds
                    .solve(h, Cavitation::SwiftStieber, edges, None)?;
                cold_start_factorizations = ss.factorizations + ss.coarse_factorizations;
                ss.active_set().to_vec()
            }
        };
        let g = &pat.grid;
        let (nt, nz, nft) = (g.nt(), g.nz(), g.n_theta_faces());
        // Rows whose leading edge is starved (a pad with a supply below full film): every
        // row with balances to start with.
        let starving = !g.is_periodic() && supply.leading < 1.0;
        let mut starved: Vec<bool> = (0..nz)
            .map(|j| starving && j >= g.first_unknown_row() && j + 1 < nz)
            .collect();
        let (gt_full, _) = pat.conductances(h, None);
        let mut c = coefficients(pat, h, None, &starved);
        // Edge values: pressures and film fractions of the Dirichlet nodes.
        let mut p = vec![0.0; g.len()];
        let mut theta = vec![1.0; g.len()];
        for m in 0..g.len() {
            if pat.unknown[m] == usize::MAX {
                p[m] = pat.edge_value(m, edges);
                if starved[m / nt] && m % nt == 0 {
                    theta[m] = supply.leading;
                }
            }
        }
        let mut iterations = 0;
        let mut lu_factorizations = 0;
        loop {
            iterations += 1;
            let factor = Factor::new(pat, &self.symbolic, &c, h, hdot, &cav)?;
            lu_factorizations += usize::from(factor.is_lu());
            // Right-hand side: minus the balances with the unknowns at zero.
            for (&m, &c) in pat.node.iter().zip(&cav) {
                p[m] = 0.0;
                theta[m] = if c { 0.0 } else { 1.0 };
            }
            let mut r0 = balances(pat, &c, h, hdot, &p, &theta);
            if let Some(src) = source {
                for (r, s) in r0.iter_mut().zip(src) {
                    *r += s;
                }
            }
            let mut x = Mat::<f64>::zeros(n, 1);
            for u in 0..n {
                x[(u, 0)] = -r0[u];
            }
            factor.solve_in_place(&cav, x.as_mut());
            for u in 0..n {
                let m = pat.node[u];
                if cav[u] {
                    theta[m] = x[(u, 0)];
                } else {
                    p[m] = x[(u, 0)];
                }
            }
            let pscale = p.iter().fold(0.0f64, |s, v| s.max(v.abs())).max(1e-300);
            let mut changed = 0;
            for (&m, c) in pat.node.iter().zip(cav.iter_mut()) {
                let flip = if *c {
                    theta[m] > 1.0 + opts.tol
                } else {
                    p[m] < -opts.tol * pscale
                };
                if flip {
                    *c = !*c;
                    changed += 1;
                }
            }
            // Starved leading edges: the edge's film fraction with the backflow `b` it
            // receives, `theta_s + 2 b / (dz h)`, may not exceed one (then the edge is
            // flooded); a flooded edge may not take in more than the supply.
            let mut modes_changed = false;
            if starving {
                for j in g.first_unknown_row()..nz - 1 {
                    let k = j * nft;
                    let b = gt_full[k] * (p[g.idx(1, j)] - p[g.idx(0, j)]) / 12.0;
                    let cap = 0.5 * (1.0 - supply.leading) * g.dz(j) * h.face_t[k];
                    let margin = opts.tol * (b.abs() + cap.abs());
                    let flip = if starved[j] {
                        b > cap + margin
                    } else {
                        b < cap - margin
                    };
                    if flip {
                        starved[j] = !starved[j];
                        theta[g.idx(0, j)] = if starved[j] { supply.leading } else { 1.0 };
                        changed += 1;
                        modes_changed = true;
                    }
                }
            }
            if modes_changed {
                c = coefficients(pat, h, None, &starved);
            }
            if changed == 0 {
                return Ok(JfoSolution {
                    starved_rows: starved,
                    reynolds: self.reynolds.clone(),
                    film: h.clone(),
                    hdot: hdot.cloned(),
                    supply: *supply,
                    edges: *edges,
                    source: source.map(|s| s.to_vec()),
                    symbolic: self.symbolic.clone(),
                    p,
                    theta,
                    cavitated: cav,
                    iterations,
                    cold_start_factorizations,
                    lu_factorizations,
                    factor,
                });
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
