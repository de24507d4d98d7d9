//! The factorization of one partition's matrix: sparse LU in general, or, when no full node
//! is fed by a cavitated west neighbour (no reformation front inside the domain: a cavity
//! that ends at a groove), a block lower-triangular solve, a Cholesky factorization of the
//! full film's block followed by a sweep of the cavity.
//!
//! Why the triangular case exists: the columns of a cavitated node P hold entries on its own
//! row and on its east neighbour's row only. If no east neighbour of a cavitated node is a
//! full node, the full rows see full columns only, and their block is the Swift-Stieber
//! operator with the cavitated nodes held at zero (symmetric positive definite; the Reynolds
//! solver's symbolic Cholesky analysis serves it). The cavitated rows then give each film
//! fraction from its west neighbour's and the full neighbours' values, row by row in the
//! direction of the surface motion: `theta_P own_P = rhs_P + 6 dz h_w theta_W + sum g p_nb`.
//! One Cholesky costs about a tenth of one LU on the same grid (DESIGN.md), which is what
//! makes a flooded grooved bearing cost about what its Swift-Stieber solution costs.

use super::solve::{east_west, Coefficients};
use crate::assembly::{Entry, Pattern};
use crate::error::ReynoldsError;
use crate::grid::Field;
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::{Llt, Lu, SymbolicLu};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{MatMut, Side};

/// The factorization of one partition.
#[derive(Debug, Clone)]
pub(super) enum Factor {
    /// The whole matrix by sparse LU.
    Lu(Box<Lu<usize, f64>>),
    /// Cholesky of the full block, then the cavity sweep.
    Triangular(Box<Triangular>),
}

#[derive(Debug, Clone)]
pub(super) struct Triangular {
    llt: Llt<usize, f64>,
    /// Per cavitated unknown, in sweep order: the unknown, its diagonal coefficient, its
    /// cavitated west neighbour with the coefficient of its film fraction (`-6 dz h_w`), and
    /// its full neighbours with their entries (`-g`).
    sweep: Vec<Step>,
}

#[derive(Debug, Clone)]
struct Step {
    u: usize,
    own: f64,
    west: Option<(usize, f64)>,
    full: Vec<(usize, f64)>,
}

/// The cavitated unknowns in sweep order (each after its west neighbour), or None when the
/// partition couples a cavity into a full node (a reformation front) or a periodic row is
/// cavitated all round.
fn sweep_order(pat: &Pattern, cav: &[bool]) -> Option<Vec<usize>> {
    let g = &pat.grid;
    let nt = g.nt();
    for (u, &c) in cav.iter().enumerate() {
        if c {
            let e = pat.unknown[pat.faces[u][0].1];
            if e != usize::MAX && !cav[e] {
                return None;
            }
        }
    }
    let mut order = Vec::new();
    let rows = g.first_unknown_row()..g.nz() - 1;
    for j in rows {
        let cols: Vec<usize> = (0..nt).filter(|&i| g.column_has_equations(i)).collect();
        let start = if g.is_periodic() {
            // After a full column (the row's cavity is fed from it).
            match cols.iter().position(|&i| !cav[pat.unknown[g.idx(i, j)]]) {
                Some(k) => k + 1,
                None => {
                    if cols.iter().any(|&i| cav[pat.unknown[g.idx(i, j)]]) {
                        return None;
                    }
                    0
                }
            }
        } else {
            0
        };
        for k in 0..cols.len() {
            let u = pat.unknown[g.idx(cols[(start + k) % cols.len()], j)];
            if cav[u] {
                order.push(u);
            }
        }
    }
    Some(order)
}

/// The stored values (pattern order) of the general matrix of a partition: full columns
/// hold `diag` and `-g`, cavitated ones `own` and `east` (see the module docs of [`super`]).
pub(super) fn general_values(
    pat: &Pattern,
    c: &Coefficients,
    diag: &[f64],
    own: &[f64],
    east: &[f64],
    cav: &[bool],
) -> Vec<f64> {
    pat.entries
        .iter()
        .zip(&pat.row_idx)
        .map(|(&(col, e), &row)| match (cav[col], e) {
            (false, Entry::Diag) => diag[col],
            (false, Entry::Off(f)) => -Pattern::g_of(f, &c.gt, &c.gz),
            (true, Entry::Diag) => own[col],
            (true, Entry::Off(f)) => {
                if f == pat.faces[col][0].0 && pat.unknown[pat.faces[col][0].1] == row {
                    east[col]
                } else {
                    0.0
                }
            }
        })
        .collect()
}

/// Per unknown: the full column's diagonal, and a cavitated column's own-row and east-row
/// coefficients (zero for full columns).
pub(super) fn column_coefficients(
    pat: &Pattern,
    c: &Coefficients,
    h: &Field,
    hdot: Option<&Field>,
    cav: &[bool],
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let g = &pat.grid;
    let nt = g.nt();
    let n = pat.node.len();
    let mut own = vec![0.0; n];
    let mut east = vec![0.0; n];
    let mut diag = vec![0.0; n];
    for u in 0..n {
        let m = pat.node[u];
        let (i, j) = (m % nt, m / nt);
        // The full column's diagonal; the Cholesky of the triangular case keeps it on the
        // cavitated rows too, which it holds at zero (any positive value would do).
        diag[u] = pat.faces[u]
            .iter()
            .map(|&(f, _)| Pattern::g_of(f, &c.gt, &c.gz))
            .sum();
        if cav[u] {
            let (e, _) = east_west(pat, u);
            let he = h.face_t[e];
            own[u] = 6.0 * g.dz(j) * he + hdot.map_or(0.0, |hd| 12.0 * g.area(i, j) * hd.node[m]);
            east[u] = -6.0 * g.dz(j) * he;
        }
    }
    (diag, own, east)
}

impl Factor {
    /// Factor the matrix of partition `cav` (see the module docs of [`super`]).
    pub(super) fn new(
        pat: &Pattern,
        symbolic_lu: &SymbolicLu<usize>,
        c: &Coefficients,
        h: &Field,
        hdot: Option<&Field>,
        cav: &[bool],
    ) -> Result<Factor, ReynoldsError> {
        let n = pat.node.len();
        let (diag, own, east) = column_coefficients(pat, c, h, hdot, cav);
        let sym = SymbolicSparseColMatRef::new_checked(n, n, &pat.col_ptr, None, &pat.row_idx);
        if let Some(order) = sweep_order(pat, cav) {
            let values: Vec<f64> = pat
                .entries
                .iter()
                .zip(&pat.row_idx)
                .map(|(&(col, e), &row)| match e {
                    Entry::Diag => diag[col],
                    Entry::Off(f) => {
                        if cav[col] || cav[row] {
                            0.0
                        } else {
                            -Pattern::g_of(f, &c.gt, &c.gz)
                        }
                    }
                })
                .collect();
            let llt = Llt::try_new_with_symbolic(
                pat.symbolic.clone(),
                SparseColMatRef::new(sym, &values),
                Side::Lower,
            )
            .map_err(|e| ReynoldsError::Factorization(format!("{e:?}")))?;
            let sweep = order
                .into_iter()
                .map(|u| {
                    let west_node = pat.faces[u][1].1;
                    let w = pat.unknown[west_node];
                    let west = (w != usize::MAX && cav[w]).then(|| (w, east[w]));
                    let full = pat.faces[u]
                        .iter()
                        .filter_map(|&(f, nb)| {
                            let q = pat.unknown[nb];
                            (q != usize::MAX && q != u && !cav[q])
                                .then(|| (q, -Pattern::g_of(f, &c.gt, &c.gz)))
                        })
                        .collect();
                    Step {
                        u,
                        own: own[u],
                        west,
                        full,
                    }
                })
                .collect();
            return Ok(Factor::Triangular(Box::new(Triangular { llt, sweep })));
        }
        let values = general_values(pat, c, &diag, &own, &east, cav);
        let lu = Lu::try_new_with_symbolic(symbolic_lu.clone(), SparseColMatRef::new(sym, &values))
            .map_err(|e| ReynoldsError::LuFactorization(format!("mass-conserving film: {e:?}")))?;
        Ok(Factor::Lu(Box::new(lu)))
    }

    /// Whether this is a sparse LU (not the triangular case).
    pub(super) fn is_lu(&self) -> bool {
        matches!(self, Factor::Lu(_))
    }

    /// Solve in place for every column of `x` (one value per unknown); `cav` is the
    /// partition the factorization was made for.
    pub(super) fn solve_in_place(&self, cav: &[bool], mut x: MatMut<'_, f64>) {
        match self {
            Factor::Lu(lu) => lu.solve_in_place(x.as_mut()),
            Factor::Triangular(t) => {
                // Full block first (the cavitated rows held at zero), keeping their
                // right-hand sides for the sweep.
                let k = x.ncols();
                let saved: Vec<Vec<f64>> = t
                    .sweep
                    .iter()
                    .map(|s| (0..k).map(|c| x[(s.u, c)]).collect())
                    .collect();
                for (u, &c) in cav.iter().enumerate() {
                    if c {
                        for col in 0..k {
                            x[(u, col)] = 0.0;
                        }
                    }
                }
                t.llt.solve_in_place(x.as_mut());
                for (s, rhs) in t.sweep.iter().zip(&saved) {
                    for col in 0..k {
                        let mut r = rhs[col];
                        for &(q, a) in &s.full {
                            r -= a * x[(q, col)];
                        }
                        if let Some((w, a)) = s.west {
                            r -= a * x[(w, col)];
                        }
                        x[(s.u, col)] = r / s.own;
                    }
                }
            }
        }
    }
}
