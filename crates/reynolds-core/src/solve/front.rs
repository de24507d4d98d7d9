//! Cut-control-volume Swift-Stieber rupture boundary (issue 11, part 3; the scheme of
//! `tests/rupture_front_2d.rs` and docs/rupture-boundary.md, "Cut control volumes"), behind
//! [`super::LcpOptions::cut_volume_rupture`].
//!
//! Every row `j` of unknowns has its film on one interval: from the leading edge or a
//! reformation point `l_j` to the trailing edge or a rupture point `r_j`. The crossings are
//! unknowns beside the pressures. A row's film nodes are those whose control volume meets the
//! film; the volume holding a crossing is cut there and the flux through the crossing is the
//! Couette flux `6 h dz_j` (`grad p = 0` on the free boundary). An axial face carries the flux
//! over the overlap of the two nodes' segments (symmetric; zero when a node joins). Squeeze
//! over the segment. Closure per crossing (the equation that fixes it):
//! `p_k = q1/2 delta^2 + q2/6 delta^3 - d^2/24 q2 delta`, `delta = theta_k - s`,
//! `q1 = (6 h' + 12 hdot) / (h^3 (1 + a s'^2))`, `q2` the one-dimensional `q''` over the same
//! factor, `s'` from the neighbouring rows' crossings of the same kind. Along a row `h` is the
//! piecewise quadratic through the node and face samples of the [`Field`].
//!
//! Newton on the bordered system `[A B; C D] [dp; ds] = -R`: `A` the symmetric cut-volume
//! operator on the film nodes (the 5-point pattern: one Cholesky factorization per step with
//! the shared symbolic analysis), `B`, `D` the columns of the crossings (central differences
//! of the local residuals, the labelling held), `C` the unit rows of the closures; the
//! crossings are eliminated by the dense Schur complement `S = D - C A^-1 B` (`n_s`
//! triangular solves). The start is the settled first-order solution (its set).
//!
//! The coefficients are the derivatives of the discrete problem, boundary motion included:
//! for a film derivative `dh`, `J dX = -dR/dq` on the converged factors (two triangular
//! solves per right-hand side), and the returned fields are the derivatives of the nodal
//! values below. Cut weights: the node of a cut volume carries `c (w^3/3 - d^2 w/12) / d`
//! (`c = q1/2`, `w` its segment) in place of its pressure, so that nodal quadrature
//! ([`crate::integrate`]) gives the cut-volume force.
//!
//! Supported: uniform circumferential spacing, non-periodic grids, no injection, rows with no
//! crossing, one rupture point or one reformation point. Anything else, or a Newton that does
//! not converge, falls back to the first-order solution (counted,
//! [`cut_volume_statistics_on_this_thread`]).

use super::lcp::factorize_shifted;
use crate::assembly::Pattern;
use crate::error::ReynoldsError;
use crate::grid::Field;
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::Llt;
use faer::Mat;

/// Most Newton steps of the bordered iteration.
const MAX_NEWTON: usize = 40;
/// Relative tolerance on the residual and on the steps (of the largest pressure).
const NEWTON_TOL: f64 = 1e-12;
/// Step of the central differences in a crossing, in cells.
const S_STEP: f64 = 1e-6;
/// Relative step of the central differences in a film derivative.
const Q_STEP: f64 = 1e-5;

/// Crossings of one row (`None`: the film reaches that edge) and whether it has film.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Row {
    left: Option<f64>,
    right: Option<f64>,
    empty: bool,
}

/// One crossing unknown: row and side (false: left, true: right).
type Crossing = (usize, bool);

thread_local! {
    static STATS: std::cell::Cell<[u64; 4]> = const { std::cell::Cell::new([0; 4]) };
}

fn count(k: usize) {
    STATS.with(|c| {
        let mut v = c.get();
        v[k] += 1;
        c.set(v);
    });
}

/// Settled Swift-Stieber solves on this thread that asked for the cut-volume boundary:
/// `[used, fell back (grid), fell back (topology), fell back (Newton)]`.
pub fn cut_volume_statistics_on_this_thread() -> [u64; 4] {
    STATS.with(|c| c.get())
}

/// The converged cut-volume state of one static solution, with the factors of its bordered
/// Jacobian for the perturbation solves.
#[derive(Debug)]
pub(super) struct Front {
    rows: Vec<Row>,
    ranges: Vec<(usize, usize)>,
    /// Full-field pressures (film unknowns; Dirichlet values on the edges).
    p: Vec<f64>,
    film: Vec<bool>,
    llt: Llt<usize, f64>,
    /// `B` columns (sparse: unknown, value), `D` and the LU of the Schur complement.
    bcols: Vec<Vec<(usize, f64)>>,
    schur: DenseLu,
    /// Newton steps (each one factorization).
    pub(super) iterations: usize,
}

/// Evaluation context: the grid, film and squeeze.
struct Ctx<'a> {
    pat: &'a Pattern,
    h: &'a Field,
    hdot: Option<&'a Field>,
    d: f64,
    t0: f64,
    nt: usize,
    nz: usize,
    j0: usize,
}

impl<'a> Ctx<'a> {
    fn new(pat: &'a Pattern, h: &'a Field, hdot: Option<&'a Field>) -> Ctx<'a> {
        let g = &pat.grid;
        let nt = g.nt();
        let th = g.theta();
        Ctx {
            pat,
            h,
            hdot,
            d: (th[nt - 1] - th[0]) / (nt - 1) as f64,
            t0: th[0],
            nt,
            nz: g.nz(),
            j0: g.first_unknown_row(),
        }
    }
    fn th(&self, i: usize) -> f64 {
        self.t0 + i as f64 * self.d
    }
    fn idx(&self, i: usize, j: usize) -> usize {
        i + j * self.nt
    }
    fn is_row(&self, j: usize) -> bool {
        j >= self.j0 && j + 1 < self.nz
    }
    /// Value, first and second derivative at `t` along row `j` of the piecewise quadratic
    /// through the node and face samples of `f`.
    fn along(&self, f: &Field, j: usize, t: f64) -> (f64, f64, f64) {
        let nft = self.nt - 1;
        let c = (((t - self.t0) / self.d).floor().max(0.0) as usize).min(self.nt - 2);
        let x = (t - self.th(c)) / self.d;
        let (y0, ym, y1) = (
            f.node[self.idx(c, j)],
            f.face_t[c + j * nft],
            f.node[self.idx(c + 1, j)],
        );
        // Lagrange basis at 0, 1/2, 1.
        let l0 = 2.0 * (x - 0.5) * (x - 1.0);
        let lm = -4.0 * x * (x - 1.0);
        let l1 = 2.0 * x * (x - 0.5);
        let d0 = 4.0 * x - 3.0;
        let dm = -8.0 * x + 4.0;
        let d1 = 4.0 * x - 1.0;
        (
            y0 * l0 + ym * lm + y1 * l1,
            (y0 * d0 + ym * dm + y1 * d1) / self.d,
            (4.0 * y0 - 8.0 * ym + 4.0 * y1) / (self.d * self.d),
        )
    }
    fn hdot_at(&self, j: usize, t: f64) -> (f64, f64) {
        match self.hdot {
            Some(f) => {
                let (v, d1, _) = self.along(f, j, t);
                (v, d1)
            }
            None => (0.0, 0.0),
        }
    }

    fn range(&self, r: &Row) -> (usize, usize) {
        if r.empty {
            return (1, 0);
        }
        let (d, nt) = (self.d, self.nt);
        let lo = r.left.map_or(1, |s| {
            (((s - self.t0) / d + 0.5).floor() as usize).clamp(1, nt - 2)
        });
        let hi = r.right.map_or(nt - 2, |s| {
            (((s - self.t0) / d - 0.5).ceil() as usize).clamp(1, nt - 2)
        });
        (lo, hi)
    }

    fn segment(&self, i: usize, r: &Row, range: (usize, usize)) -> Option<(f64, f64)> {
        if i < range.0 || i > range.1 {
            return None;
        }
        let t = self.th(i);
        let lo = match r.left {
            Some(s) if i == range.0 => s,
            _ => t - 0.5 * self.d,
        };
        let hi = match r.right {
            Some(s) if i == range.1 => s,
            _ => t + 0.5 * self.d,
        };
        Some((lo, hi))
    }

    fn crossing(rows: &[Row], j: usize, right: bool) -> Option<f64> {
        if right {
            rows[j].right
        } else {
            rows[j].left
        }
    }

    fn slope(&self, rows: &[Row], j: usize, right: bool) -> f64 {
        if self.pat.grid.is_half() && j == 0 {
            return 0.0;
        }
        let z = self.pat.grid.z();
        let s = Ctx::crossing(rows, j, right).unwrap_or(0.0);
        let up = (self.is_row(j + 1))
            .then(|| Ctx::crossing(rows, j + 1, right))
            .flatten();
        let dn = (j >= 1 && self.is_row(j - 1))
            .then(|| Ctx::crossing(rows, j - 1, right))
            .flatten();
        match (dn, up) {
            (Some(a), Some(b)) => (b - a) / (z[j + 1] - z[j - 1]),
            (Some(a), None) => (s - a) / (z[j] - z[j - 1]),
            (None, Some(b)) => (b - s) / (z[j + 1] - z[j]),
            (None, None) => 0.0,
        }
    }

    /// `q'(s)` and `q''(s)` at a crossing.
    fn q_derivatives(&self, rows: &[Row], j: usize, right: bool) -> (f64, f64) {
        let t = Ctx::crossing(rows, j, right).unwrap_or(0.0);
        let (h, h1, h2) = self.along(self.h, j, t);
        let (hd, hd1) = self.hdot_at(j, t);
        let n1 = 6.0 * h1 + 12.0 * hd;
        let n2 = 6.0 * h2 + 12.0 * hd1;
        let f = 1.0 + self.pat.axial_coeff * self.slope(rows, j, right).powi(2);
        (
            n1 / h.powi(3) / f,
            (n2 / h.powi(3) - 6.0 * n1 * h1 / h.powi(4)) / f,
        )
    }

    fn closure(&self, rows: &[Row], j: usize, right: bool, delta: f64) -> f64 {
        let (q1, q2) = self.q_derivatives(rows, j, right);
        let d = self.d;
        0.5 * q1 * delta * delta + q2 * delta.powi(3) / 6.0 - d * d / 24.0 * q2 * delta
    }

    /// Conductance of the axial face between film node `(i, j)` and row `jn`, and the node
    /// across it; `None` without a face (mirror, or no overlap).
    fn axial(
        &self,
        i: usize,
        j: usize,
        jn: usize,
        rows: &[Row],
        ranges: &[(usize, usize)],
    ) -> Option<(f64, usize)> {
        let g = &self.pat.grid;
        let (sl, sh) = self.segment(i, &rows[j], ranges[j])?;
        let t = self.th(i);
        let other = if self.is_row(jn) {
            self.segment(i, &rows[jn], ranges[jn])?
        } else {
            (t - 0.5 * self.d, t + 0.5 * self.d)
        };
        let (l0, l1) = (sl.max(other.0), sh.min(other.1));
        if l1 <= l0 {
            return None;
        }
        let lo = j.min(jn);
        let k = i + lo * self.nt;
        let mid = 0.5 * (l0 + l1);
        let shift = 0.5
            * (self.along(self.h, j, mid).0 - self.h.node[self.idx(i, j)]
                + self.along(self.h, jn, mid).0
                - self.h.node[self.idx(i, jn)]);
        let hf = self.h.face_z[k] + shift;
        let gz = self.pat.axial_coeff * hf.powi(3) * (l1 - l0) / (g.z()[lo + 1] - g.z()[lo]);
        Some((gz, self.idx(i, jn)))
    }

    /// Neighbour rows of row `j` across axial faces (not the mirror).
    fn axial_rows(&self, j: usize) -> impl Iterator<Item = usize> {
        let below = (j >= 1).then(|| j - 1);
        [Some(j + 1), below].into_iter().flatten()
    }

    /// Circumferential conductance of the face between columns `i` and `i + 1`, row `j`.
    fn gt(&self, i: usize, j: usize) -> f64 {
        let hf = self.h.face_t[i + j * (self.nt - 1)];
        hf.powi(3) * self.pat.grid.dz(j) / self.d
    }

    /// Balance of film node `(i, j)`.
    fn balance(
        &self,
        i: usize,
        j: usize,
        rows: &[Row],
        ranges: &[(usize, usize)],
        p: &[f64],
    ) -> f64 {
        let m = self.idx(i, j);
        let pp = p[m];
        let (sl, sh) = self.segment(i, &rows[j], ranges[j]).unwrap_or((0.0, 0.0));
        let (lo, hi) = ranges[j];
        let dzj = self.pat.grid.dz(j);
        let nft = self.nt - 1;
        let mut res = 0.0;
        if i == lo && rows[j].left.is_some() {
            res -= 6.0 * self.along(self.h, j, sl).0 * dzj;
        } else {
            let hw = self.h.face_t[i - 1 + j * nft];
            res -= 6.0 * hw * dzj - self.gt(i - 1, j) * (pp - p[m - 1]);
        }
        if i == hi && rows[j].right.is_some() {
            res += 6.0 * self.along(self.h, j, sh).0 * dzj;
        } else {
            let he = self.h.face_t[i + j * nft];
            res += 6.0 * he * dzj - self.gt(i, j) * (p[m + 1] - pp);
        }
        for jn in self.axial_rows(j) {
            if let Some((g, nb)) = self.axial(i, j, jn, rows, ranges) {
                res += g * (pp - p[nb]);
            }
        }
        if self.hdot.is_some() {
            res += 12.0 * self.hdot_at(j, 0.5 * (sl + sh)).0 * (sh - sl) * dzj;
        }
        res
    }

    fn closure_residual(
        &self,
        rows: &[Row],
        ranges: &[(usize, usize)],
        p: &[f64],
        (j, right): Crossing,
    ) -> f64 {
        let (lo, hi) = ranges[j];
        let k = if right { hi } else { lo };
        let s = Ctx::crossing(rows, j, right).unwrap_or(0.0);
        p[self.idx(k, j)] - self.closure(rows, j, right, self.th(k) - s)
    }

    fn crossings(&self, rows: &[Row]) -> Vec<Crossing> {
        let mut c = Vec::new();
        for (j, r) in rows.iter().enumerate() {
            if r.left.is_some() {
                c.push((j, false));
            }
            if r.right.is_some() {
                c.push((j, true));
            }
        }
        c
    }

    /// Film flag per unknown.
    fn film(&self, ranges: &[(usize, usize)]) -> Vec<bool> {
        let pat = self.pat;
        pat.node
            .iter()
            .map(|&m| {
                let (i, j) = (m % self.nt, m / self.nt);
                self.is_row(j) && i >= ranges[j].0 && i <= ranges[j].1
            })
            .collect()
    }

    /// Residuals: balances per unknown (zero off the film), then closures.
    fn residual(&self, rows: &[Row], ranges: &[(usize, usize)], p: &[f64]) -> Vec<f64> {
        let pat = self.pat;
        let n = pat.node.len();
        let cross = self.crossings(rows);
        let mut r = vec![0.0; n + cross.len()];
        for (u, &m) in pat.node.iter().enumerate() {
            let (i, j) = (m % self.nt, m / self.nt);
            if self.is_row(j) && i >= ranges[j].0 && i <= ranges[j].1 {
                r[u] = self.balance(i, j, rows, ranges, p);
            }
        }
        for (c, &x) in cross.iter().enumerate() {
            r[n + c] = self.closure_residual(rows, ranges, p, x);
        }
        r
    }

    /// Nodal values whose quadrature gives the cut-volume force: pressures on the film
    /// nodes, cut weights on the cut nodes, zero elsewhere (Dirichlet values on the edges).
    fn nodal(&self, rows: &[Row], ranges: &[(usize, usize)], p: &[f64]) -> Vec<f64> {
        let pat = self.pat;
        let mut v = p.to_vec();
        for &m in &pat.node {
            let (i, j) = (m % self.nt, m / self.nt);
            let on = self.is_row(j) && i >= ranges[j].0 && i <= ranges[j].1;
            if !on {
                v[m] = 0.0;
                continue;
            }
            let (lo, hi) = ranges[j];
            let cut = if i == lo && rows[j].left.is_some() {
                Some(false)
            } else if i == hi && rows[j].right.is_some() {
                Some(true)
            } else {
                None
            };
            if let Some(right) = cut {
                let (sl, sh) = self.segment(i, &rows[j], ranges[j]).unwrap_or((0.0, 0.0));
                let w = sh - sl;
                let c = 0.5 * self.q_derivatives(rows, j, right).0;
                v[m] = c * (w.powi(3) / 3.0 - self.d * self.d * w / 12.0) / self.d;
            }
        }
        v
    }

    /// Conductances of the cut-volume operator per face (zero on cut faces and faces between
    /// a film node and a node off the film), for [`factorize_shifted`].
    fn operator(&self, rows: &[Row], ranges: &[(usize, usize)]) -> (Vec<f64>, Vec<f64>) {
        let nft = self.nt - 1;
        let mut gt = vec![0.0; nft * self.nz];
        let mut gz = vec![0.0; self.nt * (self.nz - 1)];
        for j in (0..self.nz).filter(|&j| self.is_row(j)) {
            let (lo, hi) = ranges[j];
            for i in lo..=hi {
                if !(i == lo && rows[j].left.is_some()) {
                    gt[i - 1 + j * nft] = self.gt(i - 1, j);
                }
                if !(i == hi && rows[j].right.is_some()) {
                    gt[i + j * nft] = self.gt(i, j);
                }
                for jn in self.axial_rows(j) {
                    if let Some((g, _)) = self.axial(i, j, jn, rows, ranges) {
                        gz[i + j.min(jn) * self.nt] = g;
                    }
                }
            }
        }
        (gt, gz)
    }
}

/// Dense LU with partial pivoting (the Schur complement on the crossings).
#[derive(Debug, Clone)]
pub(super) struct DenseLu {
    n: usize,
    a: Vec<f64>,
    piv: Vec<usize>,
}

impl DenseLu {
    pub(super) fn new(n: usize, mut a: Vec<f64>) -> Option<DenseLu> {
        let mut piv: Vec<usize> = (0..n).collect();
        for k in 0..n {
            let (mut best, mut r) = (0.0, k);
            for i in k..n {
                if a[i * n + k].abs() > best {
                    best = a[i * n + k].abs();
                    r = i;
                }
            }
            if !(best > 0.0) {
                return None;
            }
            if r != k {
                for c in 0..n {
                    a.swap(k * n + c, r * n + c);
                }
                piv.swap(k, r);
            }
            for i in k + 1..n {
                let f = a[i * n + k] / a[k * n + k];
                a[i * n + k] = f;
                for c in k + 1..n {
                    a[i * n + c] -= f * a[k * n + c];
                }
            }
        }
        Some(DenseLu { n, a, piv })
    }
    /// Largest over smallest magnitude of the pivots (`U`'s diagonal): a cheap lower bound
    /// of the condition number.
    pub(super) fn pivot_ratio(&self) -> f64 {
        let d = (0..self.n).map(|i| self.a[i * self.n + i].abs());
        let (lo, hi) = d.fold((f64::INFINITY, 0.0f64), |(l, h), v| (l.min(v), h.max(v)));
        hi / lo
    }

    pub(super) fn solve(&self, b: &[f64]) -> Vec<f64> {
        let n = self.n;
        let mut x: Vec<f64> = self.piv.iter().map(|&q| b[q]).collect();
        for i in 0..n {
            for c in 0..i {
                x[i] -= self.a[i * n + c] * x[c];
            }
        }
        for i in (0..n).rev() {
            for c in i + 1..n {
                x[i] -= self.a[i * n + c] * x[c];
            }
            x[i] /= self.a[i * n + i];
        }
        x
    }
}

/// Columns of the crossings (`B` sparse over unknowns, `D` dense over crossings) by central
/// differences of the local residuals, the labelling held.
fn crossing_columns(
    ctx: &Ctx,
    rows: &[Row],
    ranges: &[(usize, usize)],
    p: &[f64],
    cross: &[Crossing],
) -> (Vec<Vec<(usize, f64)>>, Vec<f64>) {
    let pat = ctx.pat;
    let ns = cross.len();
    let step = S_STEP * ctx.d;
    let mut bcols = Vec::with_capacity(ns);
    let mut dmat = vec![0.0; ns * ns];
    for (c, &(j, right)) in cross.iter().enumerate() {
        let k = if right { ranges[j].1 } else { ranges[j].0 };
        let eval = |sgn: f64| {
            let mut rs = rows.to_vec();
            let s = if right {
                rs[j].right.as_mut()
            } else {
                rs[j].left.as_mut()
            };
            if let Some(s) = s {
                *s += sgn * step;
            }
            let mut bal = Vec::new();
            for jr in j.saturating_sub(1)..=j + 1 {
                if !ctx.is_row(jr) {
                    continue;
                }
                for i in k.saturating_sub(1)..=k + 1 {
                    if i >= ranges[jr].0 && i <= ranges[jr].1 {
                        let u = pat.unknown[ctx.idx(i, jr)];
                        bal.push((u, ctx.balance(i, jr, &rs, ranges, p)));
                    }
                }
            }
            let clo: Vec<(usize, f64)> = cross
                .iter()
                .enumerate()
                .filter(|(_, x)| x.0 + 1 >= j && x.0 <= j + 1)
                .map(|(q, &x)| (q, ctx.closure_residual(&rs, ranges, p, x)))
                .collect();
            (bal, clo)
        };
        let (bp, cp) = eval(1.0);
        let (bm, cm) = eval(-1.0);
        bcols.push(
            bp.iter()
                .zip(&bm)
                .map(|(a, b)| (a.0, (a.1 - b.1) / (2.0 * step)))
                .filter(|x| x.1 != 0.0)
                .collect(),
        );
        for (a, b) in cp.iter().zip(&cm) {
            dmat[a.0 * ns + c] = (a.1 - b.1) / (2.0 * step);
        }
    }
    (bcols, dmat)
}

/// The bordered solve `J [x_p; x_s] = [r_p; r_s]` on the factors: `x_s = S^-1 (r_s - C A^-1
/// r_p)`, `x_p = A^-1 (r_p - B x_s)`.
fn bordered_solve(
    llt: &Llt<usize, f64>,
    bcols: &[Vec<(usize, f64)>],
    schur: &DenseLu,
    kidx: &[usize],
    film: &[bool],
    r: &[f64],
) -> Vec<f64> {
    let n = film.len();
    let ns = bcols.len();
    let mut y = Mat::<f64>::zeros(n, 1);
    for u in (0..n).filter(|&u| film[u]) {
        y[(u, 0)] = r[u];
    }
    llt.solve_in_place(y.as_mut());
    let rs: Vec<f64> = (0..ns).map(|c| r[n + c] - y[(kidx[c], 0)]).collect();
    let xs = schur.solve(&rs);
    let mut z = Mat::<f64>::zeros(n, 1);
    for u in (0..n).filter(|&u| film[u]) {
        z[(u, 0)] = r[u];
    }
    for (c, col) in bcols.iter().enumerate() {
        for &(u, v) in col {
            z[(u, 0)] -= v * xs[c];
        }
    }
    llt.solve_in_place(z.as_mut());
    let mut x: Vec<f64> = (0..n)
        .map(|u| if film[u] { z[(u, 0)] } else { 0.0 })
        .collect();
    x.extend(xs);
    x
}

/// Factors of the bordered Jacobian at a state.
struct Factors {
    llt: Llt<usize, f64>,
    bcols: Vec<Vec<(usize, f64)>>,
    schur: DenseLu,
    kidx: Vec<usize>,
    film: Vec<bool>,
}

fn factor(
    ctx: &Ctx,
    rows: &[Row],
    ranges: &[(usize, usize)],
    p: &[f64],
) -> Result<Option<Factors>, ReynoldsError> {
    let pat = ctx.pat;
    let n = pat.node.len();
    let film = ctx.film(ranges);
    let (gt, gz) = ctx.operator(rows, ranges);
    let active: Vec<bool> = film.iter().map(|f| !f).collect();
    let shift: Vec<f64> = film.iter().map(|&f| if f { 0.0 } else { 1.0 }).collect();
    let llt = factorize_shifted(pat, &gt, &gz, &active, Some(&shift))?;
    let cross = ctx.crossings(rows);
    let ns = cross.len();
    let (bcols, dmat) = crossing_columns(ctx, rows, ranges, p, &cross);
    let kidx: Vec<usize> = cross
        .iter()
        .map(|&(j, right)| {
            let k = if right { ranges[j].1 } else { ranges[j].0 };
            pat.unknown[ctx.idx(k, j)]
        })
        .collect();
    // S = D - C A^-1 B, in batches of columns.
    let mut s = dmat;
    const BATCH: usize = 32;
    for c0 in (0..ns).step_by(BATCH) {
        let c1 = (c0 + BATCH).min(ns);
        let mut y = Mat::<f64>::zeros(n, c1 - c0);
        for c in c0..c1 {
            for &(u, v) in &bcols[c] {
                y[(u, c - c0)] = v;
            }
        }
        llt.solve_in_place(y.as_mut());
        for q in 0..ns {
            for c in c0..c1 {
                s[q * ns + c] -= y[(kidx[q], c - c0)];
            }
        }
    }
    Ok(DenseLu::new(ns, s).map(|schur| Factors {
        llt,
        bcols,
        schur,
        kidx,
        film,
    }))
}

/// The start from a settled first-order set: per row, its film nodes and a crossing half a
/// cell outside them. `Err` where the topology is not supported.
fn start(ctx: &Ctx, cavitated: &[bool]) -> Option<Vec<Row>> {
    let (nt, d) = (ctx.nt, ctx.d);
    (0..ctx.nz)
        .map(|j| {
            let empty = Row {
                left: None,
                right: None,
                empty: true,
            };
            if !ctx.is_row(j) {
                return Some(empty);
            }
            let film: Vec<usize> = (1..nt - 1).filter(|&i| !cavitated[ctx.idx(i, j)]).collect();
            if film.is_empty() {
                return Some(empty);
            }
            let (lo, hi) = (film[0], film[film.len() - 1]);
            if film.len() != hi - lo + 1 || (lo > 1 && hi < nt - 2) {
                return None;
            }
            Some(Row {
                left: (lo > 1).then(|| ctx.th(lo) - 0.5 * d),
                right: (hi < nt - 2).then(|| ctx.th(hi) + 0.5 * d),
                empty: false,
            })
        })
        .collect()
}

/// A converged cut-volume solve: the state, the nodal values (the returned pressure field)
/// and the cavitated (off-film) flag per unknown.
pub(super) type Solved = (Front, Vec<f64>, Vec<bool>);

/// Solve the cut-volume problem of film `h` from the settled first-order pressures `p0`
/// (full field, Dirichlet values on the edges) and cavitated flags per node. `Ok(None)`:
/// fall back (counted).
pub(super) fn solve(
    pat: &Pattern,
    h: &Field,
    p0: &[f64],
    cavitated: &[bool],
) -> Result<Option<Solved>, ReynoldsError> {
    let g = &pat.grid;
    let nt = g.nt();
    let ctx = Ctx::new(pat, h, None);
    let uniform = !g.is_periodic()
        && nt >= 5
        && g.theta()
            .windows(2)
            .all(|w| ((w[1] - w[0]) - ctx.d).abs() <= 1e-9 * ctx.d);
    if !uniform {
        count(1);
        return Ok(None);
    }
    let mut rows = match start(&ctx, cavitated) {
        Some(r) => r,
        None => {
            count(2);
            return Ok(None);
        }
    };
    let (ta, tb) = (ctx.th(0), ctx.th(nt - 1));
    let mut p = p0.to_vec();
    let mut ranges: Vec<(usize, usize)> = rows.iter().map(|r| ctx.range(r)).collect();
    let n = pat.node.len();
    for it in 0..MAX_NEWTON {
        let cross = ctx.crossings(&rows);
        let r = ctx.residual(&rows, &ranges, &p);
        let Some(f) = factor(&ctx, &rows, &ranges, &p)? else {
            count(3);
            return Ok(None);
        };
        let pscale = pat.node.iter().fold(1e-300f64, |a, &m| a.max(p[m].abs()));
        let rn = r.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        let neg: Vec<f64> = r.iter().map(|v| -v).collect();
        let x = bordered_solve(&f.llt, &f.bcols, &f.schur, &f.kidx, &f.film, &neg);
        let big = x[n..].iter().fold(0.0f64, |a, b| a.max(b.abs()));
        let dp = x[..n].iter().fold(0.0f64, |a, b| a.max(b.abs()));
        let d = ctx.d;
        if rn < NEWTON_TOL * pscale.max(1.0) && dp < NEWTON_TOL * pscale && big < NEWTON_TOL {
            let nodal = ctx.nodal(&rows, &ranges, &p);
            let film = f.film.clone();
            let active: Vec<bool> = film.iter().map(|f| !f).collect();
            count(0);
            return Ok(Some((
                Front {
                    rows,
                    ranges,
                    p,
                    film,
                    llt: f.llt,
                    bcols: f.bcols,
                    schur: f.schur,
                    iterations: it + 1,
                },
                nodal,
                active,
            )));
        }
        let lam = if big > d { d / big } else { 1.0 };
        for u in (0..n).filter(|&u| f.film[u]) {
            p[pat.node[u]] += lam * x[u];
        }
        for (c, &(j, right)) in cross.iter().enumerate() {
            let s = if right {
                rows[j].right.as_mut()
            } else {
                rows[j].left.as_mut()
            };
            if let Some(s) = s {
                *s = (*s + lam * x[n + c]).clamp(ta + 0.5 * d, tb - 0.5 * d);
            }
        }
        // Relabel: joining nodes take their closure value, leaving ones zero.
        let new: Vec<(usize, usize)> = rows.iter().map(|r| ctx.range(r)).collect();
        for j in (0..ctx.nz).filter(|&j| ctx.is_row(j)) {
            let (lo, hi) = new[j];
            for i in 1..nt - 1 {
                let m = ctx.idx(i, j);
                if i < lo || i > hi {
                    p[m] = 0.0;
                } else if i < ranges[j].0 || i > ranges[j].1 {
                    let right = i > ranges[j].1;
                    let s = Ctx::crossing(&rows, j, right).unwrap_or(0.0);
                    p[m] = ctx.closure(&rows, j, right, ctx.th(i) - s);
                }
            }
        }
        ranges = new;
    }
    count(3);
    Ok(None)
}

impl Front {
    /// Displacement and velocity responses (derivatives of the nodal values) for film
    /// derivative `dh` of the film `h` this state was solved for.
    pub(super) fn perturb(&self, pat: &Pattern, h: &Field, dh: &Field) -> (Vec<f64>, Vec<f64>) {
        let n = pat.node.len();
        let ctx0 = Ctx::new(pat, h, None);
        let kidx: Vec<usize> = ctx0
            .crossings(&self.rows)
            .iter()
            .map(|&(j, right)| {
                let k = if right {
                    self.ranges[j].1
                } else {
                    self.ranges[j].0
                };
                pat.unknown[ctx0.idx(k, j)]
            })
            .collect();
        let scale = dh
            .node
            .iter()
            .fold(0.0f64, |a, b| a.max(b.abs()))
            .max(1e-300);
        let e = Q_STEP / scale;
        let shifted = |sgn: f64| Field {
            node: h
                .node
                .iter()
                .zip(&dh.node)
                .map(|(a, b)| a + sgn * e * b)
                .collect(),
            face_t: h
                .face_t
                .iter()
                .zip(&dh.face_t)
                .map(|(a, b)| a + sgn * e * b)
                .collect(),
            face_z: h
                .face_z
                .iter()
                .zip(&dh.face_z)
                .map(|(a, b)| a + sgn * e * b)
                .collect(),
        };
        let (hp, hm) = (shifted(1.0), shifted(-1.0));
        let cp = Ctx::new(pat, &hp, None);
        let cm = Ctx::new(pat, &hm, None);
        let cv = Ctx::new(pat, h, Some(dh));
        let (rows, ranges, p) = (&self.rows, &self.ranges, &self.p);
        let rp = cp.residual(rows, ranges, p);
        let rm = cm.residual(rows, ranges, p);
        let r0 = ctx0.residual(rows, ranges, p);
        let rv = cv.residual(rows, ranges, p);
        let rd: Vec<f64> = rp
            .iter()
            .zip(&rm)
            .map(|(a, b)| -(a - b) / (2.0 * e))
            .collect();
        let rvel: Vec<f64> = rv.iter().zip(&r0).map(|(a, b)| -(a - b)).collect();
        let solve =
            |r: &[f64]| bordered_solve(&self.llt, &self.bcols, &self.schur, &kidx, &self.film, r);
        let xd = solve(&rd);
        let xv = solve(&rvel);
        // Derivative of the nodal values along (dX, dq).
        let moved = |x: &[f64], sgn: f64, step: f64| {
            let mut pr = p.clone();
            for u in (0..n).filter(|&u| self.film[u]) {
                pr[pat.node[u]] += sgn * step * x[u];
            }
            let mut rs = rows.clone();
            for (c, &(j, right)) in ctx0.crossings(rows).iter().enumerate() {
                let s = if right {
                    rs[j].right.as_mut()
                } else {
                    rs[j].left.as_mut()
                };
                if let Some(s) = s {
                    *s += sgn * step * x[n + c];
                }
            }
            (pr, rs)
        };
        let sd = {
            let xs = xd.iter().fold(0.0f64, |a, b| a.max(b.abs())).max(1e-300);
            (S_STEP * ctx0.d / xs).min(e)
        };
        let disp = {
            let (pa, ra) = moved(&xd, 1.0, sd);
            let (pb, rb) = moved(&xd, -1.0, sd);
            let ha = Field {
                node: h
                    .node
                    .iter()
                    .zip(&dh.node)
                    .map(|(a, b)| a + sd * b)
                    .collect(),
                face_t: h
                    .face_t
                    .iter()
                    .zip(&dh.face_t)
                    .map(|(a, b)| a + sd * b)
                    .collect(),
                face_z: h
                    .face_z
                    .iter()
                    .zip(&dh.face_z)
                    .map(|(a, b)| a + sd * b)
                    .collect(),
            };
            let hb = Field {
                node: h
                    .node
                    .iter()
                    .zip(&dh.node)
                    .map(|(a, b)| a - sd * b)
                    .collect(),
                face_t: h
                    .face_t
                    .iter()
                    .zip(&dh.face_t)
                    .map(|(a, b)| a - sd * b)
                    .collect(),
                face_z: h
                    .face_z
                    .iter()
                    .zip(&dh.face_z)
                    .map(|(a, b)| a - sd * b)
                    .collect(),
            };
            let va = Ctx::new(pat, &ha, None).nodal(&ra, ranges, &pa);
            let vb = Ctx::new(pat, &hb, None).nodal(&rb, ranges, &pb);
            va.iter()
                .zip(&vb)
                .map(|(a, b)| (a - b) / (2.0 * sd))
                .collect::<Vec<f64>>()
        };
        let vel = {
            let xs = xv.iter().fold(0.0f64, |a, b| a.max(b.abs())).max(1e-300);
            let sv = (S_STEP * ctx0.d / xs).min(e);
            let (pa, ra) = moved(&xv, 1.0, sv);
            let (pb, rb) = moved(&xv, -1.0, sv);
            let da: Field = Field {
                node: dh.node.iter().map(|b| sv * b).collect(),
                face_t: dh.face_t.iter().map(|b| sv * b).collect(),
                face_z: dh.face_z.iter().map(|b| sv * b).collect(),
            };
            let db: Field = Field {
                node: dh.node.iter().map(|b| -sv * b).collect(),
                face_t: dh.face_t.iter().map(|b| -sv * b).collect(),
                face_z: dh.face_z.iter().map(|b| -sv * b).collect(),
            };
            let va = Ctx::new(pat, h, Some(&da)).nodal(&ra, ranges, &pa);
            let vb = Ctx::new(pat, h, Some(&db)).nodal(&rb, ranges, &pb);
            va.iter()
                .zip(&vb)
                .map(|(a, b)| (a - b) / (2.0 * sv))
                .collect::<Vec<f64>>()
        };
        let mut disp = disp;
        let mut vel = vel;
        // Edges carry no perturbation.
        for (m, (a, b)) in disp.iter_mut().zip(vel.iter_mut()).enumerate() {
            if pat.unknown[m] == usize::MAX {
                *a = 0.0;
                *b = 0.0;
            }
        }
        (disp, vel)
    }
}
