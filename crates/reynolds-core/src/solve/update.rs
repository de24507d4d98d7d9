//! The factorization of one cavitated set used for a nearby set: a capacitance correction
//! instead of a new numeric factorization when the active set changes by a few nodes.
//!
//! # Method
//!
//! `A_F` is factored for the set `F` (cavitated unknowns reduced to their diagonal). The
//! operator `A_S` of a set `S` differs from it only in the rows and columns of
//! `C = S \ F` (newly cavitated) and `N = F \ S` (newly freed). For `S`:
//!
//! - a node `c` of `C` is held at zero: its equation is replaced by a multiplier, `A_F x =
//!   r + e_c mu_c` with `e_c^T x = 0` (the other rows of `A_F` then are those of `A_S`: the
//!   column of `c` multiplies `x_c = 0`);
//! - a node `f` of `N` is a new unknown `x_f` outside `A_F` (whose row `f` is its diagonal
//!   alone): it enters the free rows through its column `G e_f` (`G_uf = A_uf`, `u` free in
//!   `F`) and has its own row `G^T x + A_NN x_N = r_N`.
//!
//! With `B = [E_C, G]` (`k = |C| + |N|` sparse columns), `z = [-mu; x_N]` and `D =
//! diag(0_CC, A_NN)`:
//!
//! ```text
//! A_F x + B z = r~            (r~: r with its N entries moved to r_N)
//! B^T x + D z = [0; r_N]
//! ```
//!
//! so that with `Z = A_F^-1 B` (`k` triangular solves, once) and the capacitance matrix
//! `K = B^T Z - D` (`k x k`, symmetric, indefinite: positive on `C`, negative on `N`),
//! every solve is `y = A_F^-1 r~`, `K z = B^T y - [0; r_N]`, `x = y - Z z`, `x_N = z_N`,
//! `x_C = 0`: one triangular solve and `O(n k)`. This is the solve of `A_S` exactly (to
//! round-off: `tests/set_update.rs` compares it with the refactored operator, static
//! solves with injection, perturbation solves and port responses).

use super::front::DenseLu;
use crate::assembly::{Entry, Pattern};
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::Llt;
use faer::{Mat, MatMut};
use std::sync::Arc;

/// A good [`crate::LcpOptions::max_set_update`]: most changed nodes (newly cavitated plus
/// newly freed, relative to the factored set) that are corrected instead of refactored. An
/// update costs `k` triangular solves (about 0.05 ms each in a batch, against 1.3 ms for
/// the numeric factorization of the 4416-unknown multirecess film) and `O(n k)` per later
/// solve.
pub const DEFAULT_SET_UPDATE: usize = 16;

/// Largest ratio of the capacitance matrix's pivots for which the correction is used
/// (beyond, the step is refactored): a guard, the correction's round-off grows with the
/// conditioning of `K`. Observed on the multirecess film (supply-off test): ratios of 1 to
/// 1e2 where the changed nodes lie on the lands, 2e4 and 1.4e6 where they touch a deep
/// recess (1e6 times the land's conductance); whether those corrections would have been
/// less accurate than a refactorization was not measured.
const MAX_PIVOT_RATIO: f64 = 1e3;

/// A factorization and the set it was made for, possibly corrected to another set.
#[derive(Debug, Clone)]
pub(crate) struct Factor {
    llt: Arc<Llt<usize, f64>>,
    /// The set the numeric factorization was made with.
    base: Arc<Vec<bool>>,
    update: Option<Arc<Update>>,
}

/// The capacitance correction from the base set to another one.
#[derive(Debug)]
struct Update {
    /// Newly cavitated unknowns, then newly freed ones (`B`'s columns in this order).
    held: Vec<usize>,
    freed: Vec<usize>,
    /// `B`'s columns as (unknown, value) lists.
    cols: Vec<Vec<(usize, f64)>>,
    /// `Z = A_F^-1 B`, column-major `n x k`.
    z: Mat<f64>,
    /// LU factors of `K = B^T Z - D`.
    k: DenseLu,
}

impl Factor {
    pub fn new(llt: Llt<usize, f64>, set: &[bool]) -> Factor {
        Factor {
            llt: Arc::new(llt),
            base: Arc::new(set.to_vec()),
            update: None,
        }
    }

    /// Whether this is a corrected factorization (not the factored set itself).
    pub fn is_corrected(&self) -> bool {
        self.update.is_some()
    }

    /// This factorization corrected to the set `set` (operator of conductances `gt`,
    /// `gz`); `None` when it differs from the factored set by more than `limit` nodes (or
    /// its capacitance matrix is singular).
    pub fn updated(
        &self,
        pat: &Pattern,
        (gt, gz): (&[f64], &[f64]),
        set: &[bool],
        limit: usize,
    ) -> Option<Factor> {
        let held: Vec<usize> = (0..set.len())
            .filter(|&u| set[u] && !self.base[u])
            .collect();
        let freed: Vec<usize> = (0..set.len())
            .filter(|&u| !set[u] && self.base[u])
            .collect();
        let k = held.len() + freed.len();
        if k > limit {
            return None;
        }
        let base = Factor {
            update: None,
            ..self.clone()
        };
        if k == 0 {
            return Some(base);
        }
        let update = Update::build(pat, gt, gz, &self.llt, &self.base, held, freed)?;
        Some(Factor {
            update: Some(Arc::new(update)),
            ..base
        })
    }

    /// Solve every column of `rhs` (values per unknown, zero on the cavitated unknowns of
    /// the corrected set) in place.
    pub fn solve_in_place(&self, mut rhs: MatMut<'_, f64>) {
        let Some(up) = &self.update else {
            self.llt.solve_in_place(rhs);
            return;
        };
        let (nc, k) = (up.held.len(), up.cols.len());
        let ncols = rhs.ncols();
        // r_N, then r~ (zero on N: those rows of A_F are their diagonal, x there is x_N).
        let mut rn = vec![vec![0.0; up.freed.len()]; ncols];
        for (c, r) in rn.iter_mut().enumerate() {
            for (i, &f) in up.freed.iter().enumerate() {
                r[i] = rhs[(f, c)];
                rhs[(f, c)] = 0.0;
            }
        }
        self.llt.solve_in_place(rhs.as_mut());
        for c in 0..ncols {
            let bty: Vec<f64> = (0..k)
                .map(|j| {
                    let v: f64 = up.cols[j].iter().map(|&(u, v)| v * rhs[(u, c)]).sum();
                    if j < nc {
                        v
                    } else {
                        v - rn[c][j - nc]
                    }
                })
                .collect();
            let z = up.k.solve(&bty);
            for (j, &zj) in z.iter().enumerate() {
                if zj != 0.0 {
                    for u in 0..rhs.nrows() {
                        rhs[(u, c)] -= zj * up.z[(u, j)];
                    }
                }
            }
            for &h in &up.held {
                rhs[(h, c)] = 0.0;
            }
            for (i, &f) in up.freed.iter().enumerate() {
                rhs[(f, c)] = z[nc + i];
            }
        }
    }
}

impl Update {
    fn build(
        pat: &Pattern,
        gt: &[f64],
        gz: &[f64],
        llt: &Llt<usize, f64>,
        base: &[bool],
        held: Vec<usize>,
        freed: Vec<usize>,
    ) -> Option<Update> {
        let n = base.len();
        let mut cols: Vec<Vec<(usize, f64)>> = held.iter().map(|&c| vec![(c, 1.0)]).collect();
        for &f in &freed {
            // Column f of the operator without cavitation, rows free in the base set.
            let col = (pat.col_ptr[f]..pat.col_ptr[f + 1])
                .filter_map(|e| match pat.entries[e].1 {
                    Entry::Off(face) if !base[pat.row_idx[e]] => {
                        Some((pat.row_idx[e], -Pattern::g_of(face, gt, gz)))
                    }
                    _ => None,
                })
                .collect();
            cols.push(col);
        }
        let k = cols.len();
        let mut z = Mat::<f64>::zeros(n, k);
        for (j, col) in cols.iter().enumerate() {
            for &(u, v) in col {
                z[(u, j)] = v;
            }
        }
        llt.solve_in_place(z.as_mut());
        let mut kk = vec![0.0; k * k];
        for i in 0..k {
            for j in 0..k {
                kk[i * k + j] = cols[i].iter().map(|&(u, v)| v * z[(u, j)]).sum();
            }
        }
        // D: the freed nodes' block of the operator (diagonal and their mutual faces).
        let nc = held.len();
        for (a, &f) in freed.iter().enumerate() {
            for e in pat.col_ptr[f]..pat.col_ptr[f + 1] {
                let row = pat.row_idx[e];
                let Some(b) = freed.iter().position(|&g| g == row) else {
                    continue;
                };
                let v = match pat.entries[e].1 {
                    Entry::Diag => pat.faces[f]
                        .iter()
                        .map(|&(face, _)| Pattern::g_of(face, gt, gz))
                        .sum(),
                    Entry::Off(face) => -Pattern::g_of(face, gt, gz),
                };
                kk[(nc + b) * k + nc + a] -= v;
            }
        }
        let lu = DenseLu::new(k, kk)?;
        if !(lu.pivot_ratio() <= MAX_PIVOT_RATIO) {
            return None;
        }
        Some(Update {
            held,
            freed,
            cols,
            z,
            k: lu,
        })
    }
}
