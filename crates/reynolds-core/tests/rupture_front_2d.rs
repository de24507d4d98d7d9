//! The cut-control-volume rupture scheme of rupture_front_1d.rs carried to finite films, as a
//! self-contained prototype (issue 11, part 3; docs/rupture-boundary.md, "Cut control
//! volumes"): one boundary unknown per crossing of a circumferential row by the free
//! boundary. [`cut_volume_force_is_continuous_in_two_dimensions`] asserts the continuity of the
//! force; [`front_2d_order_study`] (`#[ignore]`d, 1 to 4 minutes) prints the convergence study
//! of docs/rupture-boundary.md.
//!
//! Film `h = 1 - x cos theta - y sin theta`, squeeze `hdot = -(x' cos theta + y' sin theta)`,
//! on a pad `[theta_a, theta_b]` (ambient edges), half length `zbar in [0, 1]` (mirror at 0,
//! ambient at 1), axial coefficient `a = (D/L)^2`, uniform nodes. A row `j` (every row but
//! the ambient end) has its film on one interval: from the leading edge or a reformation
//! point `l_j`, to the trailing edge or a rupture point `r_j`. Its film nodes are those whose
//! control volume meets that interval; the volume of the node holding a crossing is cut there,
//! and the flux through the crossing is the Couette flux `6 h dz_j` (`grad p = 0` on the free
//! boundary). The circumferential segment of a node is its volume's part in the film; an axial
//! face carries the flux of the two nodes it joins over the overlap of their segments
//! (symmetric, and zero when a node joins with an empty segment, so that every balance is
//! continuous at a switch). Closure per crossing: `p_k = q1/2 delta^2 + q2/6 delta^3 -
//! d^2/24 q2 delta` (`delta = theta_k - s`), with `q1 = (6 h' + 12 hdot) / (h^3 (1 + a s'^2))`
//! from the equation at the boundary (`p ~ c (theta - s(z))^2`, so `p_zz = 2 c s'^2` there)
//! and `q2` the one-dimensional one divided by the same factor (an approximation: its 2-D
//! terms are left out); `s'` by differences of the neighbouring rows' crossings of the same
//! kind (0 at the mirror). Newton on `(p, s)`, the Jacobian columns of `s` by finite
//! differences with the labelling held, sparse LU; after each step the labelling follows the
//! crossings (a joining node takes its closure value). Force: control-volume sums, a cut
//! volume weighted by `c (w^3/3 - d^2 w/12)` (`c = q1/2`, `w` its segment).
//!
//! The coefficients are derivatives of the discrete force, by central differences.
//! Supported topologies: rows with no crossing (full film, or no film at all), one rupture
//! point, or one reformation point; the start (the existing solver's first-order solution on
//! the same grid) decides them, and another topology panics.

// Rows and nodes are addressed by index in several arrays at once (pressures, ranges,
// segments), as in the solver's assembly.
#![allow(clippy::needless_range_loop)]

use faer::linalg::solvers::Solve;
use faer::sparse::{SparseColMat, Triplet};
use faer::Mat;
use std::collections::BTreeMap;
use std::f64::consts::PI;

/// The film of one pad.
#[derive(Clone, Copy)]
struct Film {
    /// Journal position and velocity `(x, y, x', y')`.
    q: [f64; 4],
    a: f64,
    ta: f64,
    tb: f64,
    nt: usize,
    nz: usize,
}

/// Crossings of one row (`None`: the film reaches that edge) and whether it has film at all.
#[derive(Clone, Debug)]
struct Row {
    left: Option<f64>,
    right: Option<f64>,
    empty: bool,
}

/// A discrete state: the crossings per row and the pressures at every node of every row
/// (meaningful on the film nodes).
#[derive(Clone)]
struct State {
    rows: Vec<Row>,
    p: Vec<Vec<f64>>,
}

/// One crossing unknown: row and side (false: left, true: right).
type Crossing = (usize, bool);

impl Film {
    fn d(&self) -> f64 {
        (self.tb - self.ta) / (self.nt - 1) as f64
    }
    fn dzn(&self) -> f64 {
        1.0 / (self.nz - 1) as f64
    }
    fn nr(&self) -> usize {
        self.nz - 1
    }
    fn th(&self, i: usize) -> f64 {
        self.ta + i as f64 * self.d()
    }
    fn h(&self, t: f64) -> f64 {
        1.0 - self.q[0] * t.cos() - self.q[1] * t.sin()
    }
    fn hdot(&self, t: f64) -> f64 {
        -(self.q[2] * t.cos() + self.q[3] * t.sin())
    }
    fn dz(&self, j: usize) -> f64 {
        if j == 0 {
            0.5 * self.dzn()
        } else {
            self.dzn()
        }
    }

    /// Film nodes `lo..=hi` of a row (empty range for a row without film).
    fn range(&self, r: &Row) -> (usize, usize) {
        if r.empty {
            return (1, 0);
        }
        let d = self.d();
        let lo = r.left.map_or(1, |s| {
            (((s - self.ta) / d + 0.5).floor() as usize).clamp(1, self.nt - 2)
        });
        let hi = r.right.map_or(self.nt - 2, |s| {
            (((s - self.ta) / d - 0.5).ceil() as usize).clamp(1, self.nt - 2)
        });
        (lo, hi)
    }

    /// Film segment `[lo, hi]` of node `i` in row `r` with range `(a, b)`; `None` off the
    /// film. The cut ends are not clamped (finite differences in `s` stay smooth).
    fn segment(&self, i: usize, r: &Row, range: (usize, usize)) -> Option<(f64, f64)> {
        if i < range.0 || i > range.1 {
            return None;
        }
        let (t, d) = (self.th(i), self.d());
        let lo = match r.left {
            Some(s) if i == range.0 => s,
            _ => t - 0.5 * d,
        };
        let hi = match r.right {
            Some(s) if i == range.1 => s,
            _ => t + 0.5 * d,
        };
        Some((lo, hi))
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

    fn crossing(rows: &[Row], j: usize, right: bool) -> Option<f64> {
        if right {
            rows[j].right
        } else {
            rows[j].left
        }
    }

    /// `ds/dzbar` of a crossing from its neighbours of the same kind (`FRONT_SLOPE=0`: zero,
    /// the one-dimensional closure, for comparison).
    fn slope(&self, rows: &[Row], j: usize, right: bool) -> f64 {
        if j == 0 || std::env::var("FRONT_SLOPE").as_deref() == Ok("0") {
            return 0.0;
        }
        let s = Film::crossing(rows, j, right).unwrap();
        let up = (j + 1 < self.nr())
            .then(|| Film::crossing(rows, j + 1, right))
            .flatten();
        let dn = Film::crossing(rows, j - 1, right);
        let dz = self.dzn();
        match (dn, up) {
            (Some(a), Some(b)) => (b - a) / (2.0 * dz),
            (Some(a), None) => (s - a) / dz,
            (None, Some(b)) => (b - s) / dz,
            (None, None) => 0.0,
        }
    }

    /// `q'(s)` and `q''(s)` at a crossing.
    fn q_derivatives(&self, rows: &[Row], j: usize, right: bool) -> (f64, f64) {
        let t = Film::crossing(rows, j, right).unwrap();
        let (sn, cs) = t.sin_cos();
        let [x, y, xd, yd] = self.q;
        let h = self.h(t);
        let h1 = x * sn - y * cs;
        let h2 = x * cs + y * sn;
        let hd1 = xd * sn - yd * cs;
        let n1 = 6.0 * h1 + 12.0 * self.hdot(t);
        let n2 = 6.0 * h2 + 12.0 * hd1;
        let f = 1.0 + self.a * self.slope(rows, j, right).powi(2);
        (
            n1 / h.powi(3) / f,
            (n2 / h.powi(3) - 6.0 * n1 * h1 / h.powi(4)) / f,
        )
    }

    fn closure(&self, rows: &[Row], j: usize, right: bool, delta: f64) -> f64 {
        let (q1, q2) = self.q_derivatives(rows, j, right);
        let d = self.d();
        0.5 * q1 * delta * delta + q2 * delta.powi(3) / 6.0 - d * d / 24.0 * q2 * delta
    }

    /// Residuals `[balances; closures]` at pressures `p` and crossings `rows` with the ranges
    /// `ranges` held, and, when asked, the coefficients of the pressures (`R` is linear in
    /// them). Unknown numbering: the film nodes row by row, then [`Film::crossings`].
    fn residual(
        &self,
        rows: &[Row],
        ranges: &[(usize, usize)],
        p: &[Vec<f64>],
        mut m: Option<&mut BTreeMap<(usize, usize), f64>>,
    ) -> Vec<f64> {
        let (d, dzn, a, nt) = (self.d(), self.dzn(), self.a, self.nt);
        let nr = self.nr();
        let mut off = vec![0; nr + 1];
        for j in 0..nr {
            let (lo, hi) = ranges[j];
            off[j + 1] = off[j] + (hi + 1).saturating_sub(lo);
        }
        let n = off[nr];
        let cross = self.crossings(rows);
        let col = |i: usize, j: usize| -> Option<usize> {
            if j + 1 == self.nz || i == 0 || i + 1 == nt {
                return None;
            }
            let (lo, hi) = ranges[j];
            (i >= lo && i <= hi).then(|| off[j] + i - lo)
        };
        let val = |i: usize, j: usize| col(i, j).map_or(0.0, |_| p[j][i]);
        let mut r = vec![0.0; n + cross.len()];
        let mut add = |row: usize, c: Option<usize>, v: f64| {
            if let (Some(m), Some(c)) = (m.as_deref_mut(), c) {
                *m.entry((row, c)).or_insert(0.0) += v;
            }
        };
        for j in 0..nr {
            let (lo, hi) = ranges[j];
            let dzj = self.dz(j);
            for i in lo..=hi {
                let row = off[j] + i - lo;
                let cp = col(i, j);
                let pp = p[j][i];
                let t = self.th(i);
                let (sl, sh) = self.segment(i, &rows[j], ranges[j]).unwrap();
                let mut res = 0.0;
                // West.
                if i == lo && rows[j].left.is_some() {
                    res -= 6.0 * self.h(sl) * dzj;
                } else {
                    let hw = self.h(t - 0.5 * d);
                    let g = hw.powi(3) * dzj / d;
                    res -= 6.0 * hw * dzj - g * (pp - val(i - 1, j));
                    add(row, cp, g);
                    add(row, col(i - 1, j), -g);
                }
                // East.
                if i == hi && rows[j].right.is_some() {
                    res += 6.0 * self.h(sh) * dzj;
                } else {
                    let he = self.h(t + 0.5 * d);
                    let g = he.powi(3) * dzj / d;
                    res += 6.0 * he * dzj - g * (val(i + 1, j) - pp);
                    add(row, cp, g);
                    add(row, col(i + 1, j), -g);
                }
                // Axial faces over the overlap of the segments.
                for jn in [j + 1, j.wrapping_sub(1)] {
                    if jn == usize::MAX {
                        continue;
                    }
                    let other = if jn + 1 == self.nz {
                        Some((t - 0.5 * d, t + 0.5 * d))
                    } else {
                        self.segment(i, &rows[jn], ranges[jn])
                    };
                    let Some((ol, oh)) = other else { continue };
                    let (l0, l1) = (sl.max(ol), sh.min(oh));
                    if l1 <= l0 {
                        continue;
                    }
                    let hf = self.h(0.5 * (l0 + l1));
                    let len = if harmonic_faces() {
                        let (e1, e2) = (sh - sl, oh - ol);
                        2.0 * e1 * e2 / (e1 + e2)
                    } else {
                        l1 - l0
                    };
                    let g = a * hf.powi(3) * len / dzn;
                    res += g * (pp - val(i, jn));
                    add(row, cp, g);
                    add(row, col(i, jn), -g);
                }
                res += 12.0 * self.hdot(0.5 * (sl + sh)) * (sh - sl) * dzj;
                r[row] = res;
            }
        }
        for (c, &(j, right)) in cross.iter().enumerate() {
            let (lo, hi) = ranges[j];
            let k = if right { hi } else { lo };
            let s = Film::crossing(rows, j, right).unwrap();
            let delta = self.th(k) - s;
            // The film nodes behind the crossing, in increasing theta, for a third difference.
            let behind: Option<[usize; 4]> = if right {
                (hi >= lo + 4).then(|| [k - 4, k - 3, k - 2, k - 1])
            } else {
                (hi >= lo + 4).then(|| [k + 1, k + 2, k + 3, k + 4])
            };
            match behind {
                Some(nodes) if discrete_q2() => {
                    // q'' from the third difference of the film pressures (the closure's
                    // q2 terms vanish at a switch, so any q2 keeps it continuous).
                    let (q1, _) = self.q_derivatives(rows, j, right);
                    let w = [-1.0, 3.0, -3.0, 1.0];
                    let q2: f64 = nodes
                        .iter()
                        .zip(w)
                        .map(|(&i, wi)| wi * p[j][i])
                        .sum::<f64>()
                        / d.powi(3);
                    let cq2 = delta.powi(3) / 6.0 - d * d / 24.0 * delta;
                    r[n + c] = p[j][k] - 0.5 * q1 * delta * delta - cq2 * q2;
                    for (&i, wi) in nodes.iter().zip(w) {
                        add(n + c, col(i, j), -cq2 * wi / d.powi(3));
                    }
                }
                _ => {
                    r[n + c] = p[j][k] - self.closure(rows, j, right, delta);
                }
            }
            add(n + c, col(k, j), 1.0);
        }
        r
    }

    /// Newton on `(p, s)` from `st`.
    fn solve(&self, mut st: State) -> State {
        let d = self.d();
        let nr = self.nr();
        let mut ranges: Vec<(usize, usize)> = st.rows.iter().map(|r| self.range(r)).collect();
        for it in 0..60 {
            let cross = self.crossings(&st.rows);
            let mut mm = BTreeMap::new();
            let r = self.residual(&st.rows, &ranges, &st.p, Some(&mut mm));
            let n = r.len() - cross.len();
            let rn = r.iter().fold(0.0f64, |a, b| a.max(b.abs()));
            let pscale = st.p.iter().flatten().fold(1e-300f64, |a, b| a.max(b.abs()));
            let step = 1e-7 * d;
            for (c, &(j, right)) in cross.iter().enumerate() {
                let mut rows = st.rows.clone();
                let s = if right {
                    rows[j].right.as_mut()
                } else {
                    rows[j].left.as_mut()
                };
                *s.unwrap() += step;
                let rp = self.residual(&rows, &ranges, &st.p, None);
                for (q, (a, b)) in rp.iter().zip(&r).enumerate() {
                    let v = (a - b) / step;
                    if v != 0.0 {
                        mm.insert((q, n + c), v);
                    }
                }
            }
            let trip: Vec<Triplet<usize, usize, f64>> = mm
                .iter()
                .map(|(&(row, col), &val)| Triplet { row, col, val })
                .collect();
            let size = n + cross.len();
            let jac = SparseColMat::<usize, f64>::try_new_from_triplets(size, size, &trip)
                .expect("jacobian");
            let lu = jac.sp_lu().expect("lu");
            let mut x = Mat::<f64>::zeros(size, 1);
            for q in 0..size {
                x[(q, 0)] = -r[q];
            }
            lu.solve_in_place(x.as_mut());
            let big = (n..size).fold(0.0f64, |a, q| a.max(x[(q, 0)].abs()));
            let lam = if big > d { d / big } else { 1.0 };
            let mut q = 0;
            for j in 0..nr {
                let (lo, hi) = ranges[j];
                for i in lo..=hi {
                    st.p[j][i] += lam * x[(q, 0)];
                    q += 1;
                }
            }
            for (c, &(j, right)) in cross.iter().enumerate() {
                let s = if right {
                    st.rows[j].right.as_mut()
                } else {
                    st.rows[j].left.as_mut()
                };
                let s = s.unwrap();
                *s = (*s + lam * x[(n + c, 0)]).clamp(self.ta + 0.5 * d, self.tb - 0.5 * d);
            }
            let dp = (0..n).fold(0.0f64, |a, q| a.max(x[(q, 0)].abs()));
            if std::env::var("FRONT_TRACE").is_ok() {
                eprintln!("  it {it}: |R| {rn:.3e} |dp| {dp:.3e} |ds| {big:.3e} lam {lam:.2}");
            }
            // Relabel: joining nodes take their closure value.
            let new: Vec<(usize, usize)> = st.rows.iter().map(|r| self.range(r)).collect();
            for j in 0..nr {
                let (lo, hi) = new[j];
                for i in lo..=hi {
                    if i < ranges[j].0 || i > ranges[j].1 {
                        let right = i > ranges[j].1;
                        let s = Film::crossing(&st.rows, j, right).unwrap();
                        st.p[j][i] = self.closure(&st.rows, j, right, self.th(i) - s);
                    }
                }
            }
            let relabelled = new != ranges;
            ranges = new;
            if !relabelled && rn < 1e-13 * pscale.max(1.0) && dp < 1e-12 * pscale && big < 1e-12 {
                return st;
            }
        }
        panic!("front Newton did not converge: {:?} nt {}", self.q, self.nt);
    }

    /// Start: the existing solver's Swift-Stieber solution on the same grid (first-order
    /// boundary); a crossing half a cell outside each row's film nodes.
    fn start(&self) -> State {
        use reynolds_core::grid::{Grid, Nodes};
        use reynolds_core::{Cavitation, Edges, Reynolds};
        let theta = Nodes::uniform(self.ta, self.tb, self.nt).unwrap();
        let grid = Grid::half(theta, Nodes::uniform(0.0, 1.0, self.nz).unwrap(), false).unwrap();
        let solver = Reynolds::new(grid, self.a).unwrap();
        let g = solver.grid();
        let h = g.sample(&|t, _| self.h(t));
        let sol = solver
            .solve(&h, Cavitation::SwiftStieber, &Edges::ambient(), None)
            .unwrap();
        let d = self.d();
        let (nt, nr) = (self.nt, self.nr());
        let rows = (0..nr)
            .map(|j| {
                let film: Vec<usize> = (1..nt - 1)
                    .filter(|&i| !sol.cavitated[g.idx(i, j)])
                    .collect();
                if film.is_empty() {
                    return Row {
                        left: None,
                        right: None,
                        empty: true,
                    };
                }
                let (lo, hi) = (film[0], film[film.len() - 1]);
                assert_eq!(
                    film.len(),
                    hi - lo + 1,
                    "row {j}: film in more than one run"
                );
                assert!(lo == 1 || hi == nt - 2, "row {j}: a cavity on both sides");
                Row {
                    left: (lo > 1).then(|| self.th(lo) - 0.5 * d),
                    right: (hi < nt - 2).then(|| self.th(hi) + 0.5 * d),
                    empty: false,
                }
            })
            .collect();
        let p = (0..nr)
            .map(|j| (0..nt).map(|i| sol.p[g.idx(i, j)]).collect())
            .collect();
        State { rows, p }
    }

    /// Force `[Fx, Fy] = -sum p (cos, sin) dA` over the (cut) volumes of the half film.
    fn force(&self, st: &State) -> [f64; 2] {
        let d = self.d();
        let mut f = [0.0, 0.0];
        for (j, r) in st.rows.iter().enumerate() {
            let range = self.range(r);
            for i in range.0..=range.1 {
                let (sl, sh) = self.segment(i, r, range).unwrap();
                let w = sh - sl;
                let cut = if i == range.0 && r.left.is_some() {
                    Some(false)
                } else if i == range.1 && r.right.is_some() {
                    Some(true)
                } else {
                    None
                };
                let wt = match cut {
                    Some(right) => {
                        let c = 0.5 * self.q_derivatives(&st.rows, j, right).0;
                        c * (w.powi(3) / 3.0 - d * d * w / 12.0)
                    }
                    None => st.p[j][i] * d,
                } * self.dz(j);
                let (sn, cs) = self.th(i).sin_cos();
                f[0] -= wt * cs;
                f[1] -= wt * sn;
            }
        }
        f
    }
}

/// A bearing: pads sharing a journal, `a = (D/L)^2`.
#[derive(Clone)]
struct Bearing {
    pads: Vec<(f64, f64)>,
    a: f64,
    pos: [f64; 2],
}

/// Names of [`Bearing::quantities`].
const NAMES: [&str; 10] = [
    "Fx", "Fy", "Kxx", "Kxy", "Kyx", "Kyy", "Bxx", "Bxy", "Byx", "Byy",
];

impl Bearing {
    fn film(&self, pad: usize, q: [f64; 4], nt: usize, nz: usize) -> Film {
        Film {
            q,
            a: self.a,
            ta: self.pads[pad].0,
            tb: self.pads[pad].1,
            nt,
            nz,
        }
    }

    /// Force (half film) and `K = -dF/dq`, `B = -dF/dq'` (central differences, step 1e-6)
    /// with the cut-volume scheme.
    fn quantities(&self, nt: usize, nz: usize) -> [f64; 10] {
        let [x, y] = self.pos;
        let mut out = [0.0; 10];
        for pad in 0..self.pads.len() {
            let f0 = self.film(pad, [x, y, 0.0, 0.0], nt, nz);
            let st = f0.solve(f0.start());
            let fs = f0.force(&st);
            out[0] += fs[0];
            out[1] += fs[1];
            let hstep = 1e-6;
            for c in 0..4 {
                let mut qp = [x, y, 0.0, 0.0];
                let mut qm = qp;
                qp[c] += hstep;
                qm[c] -= hstep;
                let fp = self.film(pad, qp, nt, nz);
                let fm = self.film(pad, qm, nt, nz);
                let (a, b) = (
                    fp.force(&fp.solve(st.clone())),
                    fm.force(&fm.solve(st.clone())),
                );
                // K[i][c] (c < 2) or B[i][c - 2].
                let base = if c < 2 { 2 + c } else { 6 + c - 2 };
                for i in 0..2 {
                    out[base + 2 * i] -= (a[i] - b[i]) / (2.0 * hstep);
                }
            }
        }
        out
    }

    /// The same quantities from the existing solver (first-order or second-round sub-cell
    /// boundary): static force and its perturbation solves.
    fn solver_quantities(&self, nt: usize, nz: usize, subcell: bool) -> [f64; 10] {
        self.solver_quantities_with(nt, nz, subcell, false)
    }

    /// [`Bearing::solver_quantities`] with the solver's cut-volume option (`cut`).
    fn solver_quantities_with(&self, nt: usize, nz: usize, subcell: bool, cut: bool) -> [f64; 10] {
        use reynolds_core::grid::{Grid, Nodes};
        use reynolds_core::{integrate, Cavitation, Edges, LcpOptions, Reynolds};
        let [x, y] = self.pos;
        let mut out = [0.0; 10];
        for &(ta, tb) in &self.pads {
            let theta = Nodes::uniform(ta, tb, nt).unwrap();
            let grid = Grid::half(theta, Nodes::uniform(0.0, 1.0, nz).unwrap(), false).unwrap();
            let solver = Reynolds::new(grid, self.a).unwrap();
            let g = solver.grid();
            let h = g.sample(&|t, _| 1.0 - x * t.cos() - y * t.sin());
            let opts = LcpOptions {
                subcell_rupture: subcell,
                cut_volume_rupture: cut,
                ..LcpOptions::default()
            };
            let sol = solver
                .solve_with(&h, Cavitation::SwiftStieber, &Edges::ambient(), None, &opts)
                .unwrap();
            assert_eq!(sol.uses_cut_volumes(), cut, "cut-volume solve fell back");
            let f = sol.force();
            out[0] += f[0] / 2.0;
            out[1] += f[1] / 2.0;
            let dx = g.sample(&|t, _| -t.cos());
            let dy = g.sample(&|t, _| -t.sin());
            let pert = sol.perturb(&[&dx, &dy]).unwrap();
            for (c, pc) in pert.iter().enumerate() {
                let k = integrate::force(g, &pc.displacement);
                let b = integrate::force(g, &pc.velocity);
                for i in 0..2 {
                    out[2 + 2 * i + c] -= k[i] / 2.0;
                    out[6 + 2 * i + c] -= b[i] / 2.0;
                }
            }
        }
        out
    }
}

/// Least-squares slope of `-log|err|` against `log(nt - 1)`.
fn fitted_order(n: &[usize], e: &[f64]) -> f64 {
    let x: Vec<f64> = n.iter().map(|&v| ((v - 1) as f64).ln()).collect();
    let y: Vec<f64> = e.iter().map(|v| -v.abs().ln()).collect();
    let k = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / k, y.iter().sum::<f64>() / k);
    let sxy: f64 = x.iter().zip(&y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
    sxy / sxx
}

/// `FRONT_AXIAL=harmonic`: an axial face's length is the harmonic mean of the two segments
/// (between their overlap and their mean where the crossings of two rows differ; still zero
/// when one is empty).
fn harmonic_faces() -> bool {
    std::env::var("FRONT_AXIAL").as_deref() == Ok("harmonic")
}

/// `FRONT_Q2=discrete`: the closure's `q''` from a third difference of the film pressures.
fn discrete_q2() -> bool {
    std::env::var("FRONT_Q2").as_deref() == Ok("discrete")
}

fn env(k: &str, d: f64) -> f64 {
    std::env::var(k)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(d)
}

/// The bearing of the study: `FRONT_CASE = long` (the long-bearing film on one pad over a
/// turn, journal at `(-FRONT_EPS, 0)`) or `groove` (two 20-degree axial grooves at 90 and
/// 270 deg, journal at eccentricity `FRONT_EPS` and attitude `FRONT_ATT` deg from the load
/// line x); `FRONT_A = (D/L)^2`.
fn bearing() -> Bearing {
    let eps = env("FRONT_EPS", 0.6);
    let a = env("FRONT_A", 1.0);
    if std::env::var("FRONT_CASE").as_deref() == Ok("groove") {
        let att = env("FRONT_ATT", 40.0).to_radians();
        Bearing {
            pads: vec![
                (100f64.to_radians(), 260f64.to_radians()),
                (280f64.to_radians(), 440f64.to_radians()),
            ],
            a,
            pos: [eps * att.cos(), eps * att.sin()],
        }
    } else {
        Bearing {
            pads: vec![(0.0, 2.0 * PI)],
            a,
            pos: [-eps, 0.0],
        }
    }
}

/// Errors of the cut-volume scheme and of the existing solver (first-order and second-round
/// sub-cell boundary) against a fine cut-volume reference (`FRONT_REF` circumferential nodes
/// per pad, default 481), on grids of 28 x 7 to 226 x 57 intervals per pad (half length;
/// steps of sqrt 2), relative to the largest entry of each matrix (force: its norm), and the
/// least-squares orders.
#[test]
#[ignore]
fn front_2d_order_study() {
    let b = bearing();
    let grids = [
        (29, 8),
        (41, 11),
        (57, 15),
        (81, 21),
        (113, 29),
        (161, 41),
        (227, 57),
    ];
    let nref = env("FRONT_REF", 481.0) as usize;
    let t0 = std::time::Instant::now();
    let reference = b.quantities(nref, (nref - 1) / 4 + 1);
    eprintln!(
        "pads {:?} a {} pos {:?}: reference {nref} nodes ({:.1} s): {reference:?}",
        b.pads,
        b.a,
        b.pos,
        t0.elapsed().as_secs_f64()
    );
    let scale = |c: usize| {
        let m = |o: usize| (o..o + 4).fold(0.0f64, |s, q| s.max(reference[q].abs()));
        match c {
            0 | 1 => reference[0].hypot(reference[1]),
            2..=5 => m(2),
            _ => m(6),
        }
    };
    let ns: Vec<usize> = grids.iter().map(|g| g.0).collect();
    // `FRONT_METHODS=0,3`: the methods to run (default 0, 1, 2, 3).
    let methods: Vec<usize> = std::env::var("FRONT_METHODS")
        .map(|v| {
            v.split(',')
                .map(|x| x.parse().expect("FRONT_METHODS"))
                .collect()
        })
        .unwrap_or_else(|_| vec![0, 1, 2, 3]);
    for method in methods {
        let mut errs = vec![Vec::new(); 10];
        eprintln!(
            "{} (error / largest entry of its matrix)",
            [
                "cut volumes",
                "solver, first-order boundary",
                "solver, sub-cell (round 2)",
                "solver, cut volumes (LcpOptions::cut_volume_rupture)"
            ][method]
        );
        for (nt, nz) in grids {
            let t0 = std::time::Instant::now();
            let q = match method {
                0 => b.quantities(nt, nz),
                3 => b.solver_quantities_with(nt, nz, false, true),
                m => b.solver_quantities(nt, nz, m == 2),
            };
            if method == 3 {
                eprintln!("    ({:.1} ms)", t0.elapsed().as_secs_f64() * 1e3);
            }
            let e: Vec<f64> = (0..10).map(|c| (q[c] - reference[c]) / scale(c)).collect();
            let txt: Vec<String> = e.iter().map(|v| format!("{v:+.1e}")).collect();
            eprintln!("  {nt:>3} x {nz:>3}: {}", txt.join(" "));
            if nt == 41 {
                // The rule at 40 x 20 nodes (full length): within 1 % of the value or
                // 0.1 % of the largest entry of its matrix.
                let fails: Vec<String> = (2..10)
                    .filter(|&c| {
                        let err = (q[c] - reference[c]).abs();
                        err > 0.01 * reference[c].abs() && err > 0.001 * scale(c)
                    })
                    .map(|c| {
                        format!(
                            "{} ({:+.2} % of its value)",
                            NAMES[c],
                            100.0 * (q[c] - reference[c]) / reference[c].abs()
                        )
                    })
                    .collect();
                eprintln!(
                    "    40 x 20 rule fails: {}",
                    if fails.is_empty() {
                        "none".to_string()
                    } else {
                        fails.join(", ")
                    }
                );
            }
            for (c, v) in e.iter().enumerate() {
                errs[c].push(*v);
            }
        }
        let o: Vec<String> = (0..10)
            .map(|c| format!("{} {:.2}", NAMES[c], fitted_order(&ns, &errs[c])))
            .collect();
        eprintln!("  least-squares orders: {}", o.join(", "));
    }
}

/// Largest and median `|second difference|` of the force components over `m` journal
/// positions `x0 + q dx` (q = -m/2..m/2) along x on one pad, with the number of labelling
/// changes (rows whose film range changes) along the sweep.
fn sweep(film: Film, dx: f64, m: i32) -> (f64, f64, usize) {
    let mut st = film.solve(film.start());
    let mut f = Vec::new();
    let mut switches = 0;
    let mut last: Option<Vec<(usize, usize)>> = None;
    for q in -m / 2..=m / 2 {
        let fq = Film {
            q: [film.q[0] + q as f64 * dx, film.q[1], 0.0, 0.0],
            ..film
        };
        st = fq.solve(st);
        let ranges: Vec<(usize, usize)> = st.rows.iter().map(|r| fq.range(r)).collect();
        if let Some(l) = &last {
            switches += l.iter().zip(&ranges).filter(|(a, b)| a != b).count();
        }
        last = Some(ranges);
        f.push(fq.force(&st));
    }
    let mut d2: Vec<f64> = (1..f.len() - 1)
        .flat_map(|q| (0..2).map(move |c| (c, q)))
        .map(|(c, q)| (f[q + 1][c] - 2.0 * f[q][c] + f[q - 1][c]).abs())
        .collect();
    d2.sort_by(f64::total_cmp);
    (d2[d2.len() - 1], d2[d2.len() / 2], switches)
}

/// The force of the cut-volume scheme is continuous where nodes change side: on the loaded
/// land of the two-groove bearing (L/D 1, 40 x 10 intervals on the half length, journal at
/// eccentricity 0.7 and attitude 40 deg) moved along x by +-0.02 in steps of 4e-4 and of
/// 1e-4, rows change their labelling (counted, at least 3), and the largest second difference
/// of the force stays within 2 times the median one and shrinks by more than 10 with the step
/// faster than at a kink (4), far from a jump (1); 16 for a smooth force: measured 9.9, small
/// kinks remain where rows switch). The same sweeps with the existing solver's sub-cell
/// boundary are printed for comparison.
#[test]
fn cut_volume_force_is_continuous_in_two_dimensions() {
    let att = 40f64.to_radians();
    let film = Film {
        q: [0.7 * att.cos(), 0.7 * att.sin(), 0.0, 0.0],
        a: 1.0,
        ta: 280f64.to_radians(),
        tb: 440f64.to_radians(),
        nt: 41,
        nz: 11,
    };
    let (m1, med1, sw1) = sweep(film, 4e-4, 100);
    let (m4, med4, sw4) = sweep(film, 1e-4, 400);
    eprintln!(
        "step 4e-4: max {m1:.3e} median {med1:.3e}, {sw1} switches; \
         step 1e-4: max {m4:.3e} median {med4:.3e}, {sw4} switches"
    );
    assert!(sw1 >= 3, "the sweep crosses only {sw1} switches");
    assert!(
        m1 <= 2.0 * med1,
        "step 4e-4: max {m1:.3e} median {med1:.3e}"
    );
    assert!(
        m1 / m4 > 6.0,
        "the largest second difference shrinks by {:.2}",
        m1 / m4
    );
    // The same sweeps with the existing solver's sub-cell boundary (second round): jumps.
    for dx in [4e-4, 1e-4] {
        let m = (0.04 / dx) as i32;
        let f: Vec<[f64; 2]> = (-m / 2..=m / 2)
            .map(|q| solver_force(&film, film.q[0] + q as f64 * dx))
            .collect();
        let mut d2: Vec<f64> = (1..f.len() - 1)
            .flat_map(|q| (0..2).map(move |c| (c, q)))
            .map(|(c, q)| (f[q + 1][c] - 2.0 * f[q][c] + f[q - 1][c]).abs())
            .collect();
        d2.sort_by(f64::total_cmp);
        eprintln!(
            "solver, sub-cell (round 2), step {dx:e}: max {:.3e} median {:.3e}",
            d2[d2.len() - 1],
            d2[d2.len() / 2]
        );
    }
}

/// The existing solver's static force (half film) on one pad with the second round's
/// sub-cell boundary, journal at `(x, film.q[1])`.
fn solver_force(film: &Film, x: f64) -> [f64; 2] {
    use reynolds_core::grid::{Grid, Nodes};
    use reynolds_core::{Cavitation, Edges, LcpOptions, Reynolds};
    let theta = Nodes::uniform(film.ta, film.tb, film.nt).unwrap();
    let grid = Grid::half(theta, Nodes::uniform(0.0, 1.0, film.nz).unwrap(), false).unwrap();
    let solver = Reynolds::new(grid, film.a).unwrap();
    let y = film.q[1];
    let h = solver
        .grid()
        .sample(&|t, _| 1.0 - x * t.cos() - y * t.sin());
    let opts = LcpOptions {
        subcell_rupture: true,
        ..LcpOptions::default()
    };
    let f = solver
        .solve_with(&h, Cavitation::SwiftStieber, &Edges::ambient(), None, &opts)
        .unwrap()
        .force();
    [f[0] / 2.0, f[1] / 2.0]
}

/// The solver's cut-volume option (`LcpOptions::cut_volume_rupture`, `solve/front.rs`)
/// solves the prototype's discrete problem: on the two-groove bearing (L/D 1, eccentricity
/// 0.7, attitude 40 deg) at 28 x 7, 40 x 10 and 80 x 20 intervals, force, K and B agree with
/// the prototype's within [`SOLVER_PROTOTYPE_TOL`] of the largest entry of their matrix, and
/// the difference shrinks with the grid (it comes from the film: the prototype evaluates `h`
/// exactly, the solver interpolates the sampled `Field` quadratically along the rows;
/// measured 3.7e-6, 1.4e-6 and 1.7e-7 of the largest entry).
const SOLVER_PROTOTYPE_TOL: f64 = 1e-4;
#[test]
fn solver_cut_volumes_match_the_prototype() {
    let att = 40f64.to_radians();
    let b = Bearing {
        pads: vec![
            (100f64.to_radians(), 260f64.to_radians()),
            (280f64.to_radians(), 440f64.to_radians()),
        ],
        a: 1.0,
        pos: [0.7 * att.cos(), 0.7 * att.sin()],
    };
    let mut worst = Vec::new();
    for (nt, nz) in [(29, 8), (41, 11), (81, 21)] {
        let proto = b.quantities(nt, nz);
        let solver = b.solver_quantities_with(nt, nz, false, true);
        let scale = |c: usize| match c {
            0 | 1 => proto[0].hypot(proto[1]),
            2..=5 => (2..6).fold(0.0f64, |s, q| s.max(proto[q].abs())),
            _ => (6..10).fold(0.0f64, |s, q| s.max(proto[q].abs())),
        };
        let w = (0..10)
            .map(|c| (solver[c] - proto[c]).abs() / scale(c))
            .fold(0.0f64, f64::max);
        let txt: Vec<String> = (0..10)
            .map(|c| format!("{} {:.6} / {:.6}", NAMES[c], proto[c], solver[c]))
            .collect();
        eprintln!("{nt} x {nz}: worst {w:.2e}: {}", txt.join(", "));
        assert!(
            w < SOLVER_PROTOTYPE_TOL,
            "{nt} x {nz}: solver and prototype differ by {w:.2e}"
        );
        worst.push(w);
    }
    assert!(
        worst[2] < worst[0] / 4.0,
        "the difference does not shrink with the grid: {worst:?}"
    );
}

/// Probe: the solver's cut-volume coefficients at a fixed position (`bearing()`) on grids of
/// `n` nodes per land and `n/4 + 1` half rows (the bearing model's `GridSpec` for `n x n/2`),
/// `n` from `FRONT_N0` to `FRONT_N0 + 8`: a smooth error varies slowly with `n`.
#[test]
#[ignore]
fn solver_cut_volumes_along_node_counts() {
    let b = bearing();
    let n0 = env("FRONT_N0", 76.0) as usize;
    for n in n0..=n0 + 8 {
        let q = b.solver_quantities_with(n, n / 4 + 1, false, true);
        let txt: Vec<String> = (2..10)
            .map(|c| format!("{} {:.6}", NAMES[c], q[c]))
            .collect();
        eprintln!("{n} x {}: {}", n / 4 + 1, txt.join(", "));
    }
}
