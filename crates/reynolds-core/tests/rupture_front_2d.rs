//! The cut-control-volume rupture scheme of rupture_front_1d.rs carried to a finite film, as a
//! self-contained prototype (issue 11, part 3; docs/rupture-boundary.md, "Cut control volumes
//! in 2-D"): one boundary unknown per circumferential row.
//!
//! Film `h = 1 + eps cos theta`, squeeze `v cos theta`, on `theta in [0, 2 pi]` (ambient at
//! both ends), half length `zbar in [0, 1]` (mirror at 0, ambient at 1), axial coefficient
//! `a = (D/L)^2`, uniform nodes. Row `j` (`zbar_j`, every row but the ambient end) has a
//! rupture point `s_j`; its film nodes are `i = 1..k_j` with `theta_{k-1/2} < s_j <=
//! theta_{k+1/2}`, node `k_j`'s volume cut to `[theta_{k-1/2}, s_j]` (width `w_j`) with the
//! Couette flux `6 h(s_j) dz_j` at the boundary. The circumferential extent of node `(i, j)`
//! is `d` (full), `w_j` (cut) or 0 (beyond the boundary); an axial face carries the flux of
//! the two nodes it joins over the shorter of their extents (symmetric, and zero when a node
//! joins, so that every balance is continuous at a switch). Closure per row:
//! `p_{k_j} = q1/2 delta^2 + q2/6 delta^3 - d^2/24 q2 delta` (`delta = theta_k - s_j`), with
//! `q1 = (6 h' + 12 hdot) / (h^3 (1 + a s'^2))` from the equation at the boundary
//! (`p ~ c (theta - s(z))^2`, so `p_zz = 2 c s'^2` there) and `q2` the long bearing's divided
//! by the same factor (an approximation: its 2-D terms are left out); `s'` by central
//! differences of the rows (0 at the mirror, one-sided next to the end). Newton on `(p, s)`
//! with the Jacobian columns of `s` by finite differences (labelling held), sparse LU.
//!
//! The coefficients are the derivatives of the discrete force, by central differences.

use faer::linalg::solvers::Solve;
use faer::sparse::{SparseColMat, Triplet};
use faer::Mat;
use std::collections::BTreeMap;
use std::f64::consts::PI;

struct Film {
    eps: f64,
    v: f64,
    a: f64,
    nt: usize,
    nz: usize,
}

/// A discrete state: rupture point per row and the film pressures, row by row (`p[j][i-1]`
/// for `i = 1..=k_j`).
#[derive(Clone)]
struct State {
    s: Vec<f64>,
    p: Vec<Vec<f64>>,
}

impl Film {
    fn dt(&self) -> f64 {
        2.0 * PI / (self.nt - 1) as f64
    }
    fn dzn(&self) -> f64 {
        1.0 / (self.nz - 1) as f64
    }
    fn rows(&self) -> usize {
        self.nz - 1
    }
    fn h(&self, t: f64) -> f64 {
        1.0 + self.eps * t.cos()
    }
    fn hdot(&self, t: f64) -> f64 {
        self.v * t.cos()
    }
    fn dz(&self, j: usize) -> f64 {
        if j == 0 {
            0.5 * self.dzn()
        } else {
            self.dzn()
        }
    }
    fn last(&self, s: f64) -> usize {
        ((s / self.dt() - 0.5).ceil() as usize).clamp(1, self.nt - 2)
    }

    /// Extent of node `i` of row `j` for labels `k` and points `s`.
    fn extent(&self, i: usize, j: usize, k: &[usize], s: &[f64]) -> f64 {
        let d = self.dt();
        if j + 1 == self.nz {
            return d;
        }
        if i < k[j] {
            d
        } else if i == k[j] {
            s[j] - (k[j] as f64 - 0.5) * d
        } else {
            0.0
        }
    }

    fn slope(&self, j: usize, s: &[f64]) -> f64 {
        let n = self.rows();
        if j == 0 || n < 2 {
            0.0
        } else if j + 1 < n {
            (s[j + 1] - s[j - 1]) / (2.0 * self.dzn())
        } else {
            (s[j] - s[j - 1]) / self.dzn()
        }
    }

    /// `q'(s)` and `q''(s)` of row `j`.
    fn q_derivatives(&self, j: usize, s: &[f64]) -> (f64, f64) {
        let t = s[j];
        let (sn, cs) = t.sin_cos();
        let h = self.h(t);
        let (h1, h2) = (-self.eps * sn, -self.eps * cs);
        let n1 = 6.0 * h1 + 12.0 * self.v * cs;
        let n2 = 6.0 * h2 - 12.0 * self.v * sn;
        let f = 1.0 + self.a * self.slope(j, s).powi(2);
        (
            n1 / h.powi(3) / f,
            (n2 / h.powi(3) - 6.0 * n1 * h1 / h.powi(4)) / f,
        )
    }

    fn closure(&self, j: usize, s: &[f64], delta: f64) -> f64 {
        let (q1, q2) = self.q_derivatives(j, s);
        let d = self.dt();
        0.5 * q1 * delta * delta + q2 * delta.powi(3) / 6.0 - d * d / 24.0 * q2 * delta
    }

    /// Unknown numbering for labels `k`: offset of each row.
    fn offsets(&self, k: &[usize]) -> Vec<usize> {
        let mut o = vec![0; k.len() + 1];
        for j in 0..k.len() {
            o[j + 1] = o[j] + k[j];
        }
        o
    }

    /// Residuals `[balances; closures]` of `x = [p; s]` with labels `k`, and (when asked) the
    /// linear part in `p`: `R = M p - b(s)`, `M` as `(row, col) -> value`.
    fn residual(
        &self,
        k: &[usize],
        x: &[f64],
        mut m: Option<&mut BTreeMap<(usize, usize), f64>>,
    ) -> Vec<f64> {
        let (d, dzn, a) = (self.dt(), self.dzn(), self.a);
        let nr = self.rows();
        let off = self.offsets(k);
        let n = off[nr];
        let s = &x[n..];
        let pv = |i: usize, j: usize| -> (f64, Option<usize>) {
            if j + 1 == self.nz || i == 0 {
                (0.0, None)
            } else {
                debug_assert!(i <= k[j]);
                (x[off[j] + i - 1], Some(off[j] + i - 1))
            }
        };
        let mut r = vec![0.0; n + nr];
        let add = |m: &mut Option<&mut BTreeMap<(usize, usize), f64>>,
                       row: usize,
                       col: Option<usize>,
                       v: f64| {
            if let (Some(m), Some(c)) = (m.as_deref_mut(), col) {
                *m.entry((row, c)).or_insert(0.0) += v;
            }
        };
        for j in 0..nr {
            let dzj = self.dz(j);
            for i in 1..=k[j] {
                let row = off[j] + i - 1;
                let (pp, cp) = pv(i, j);
                let ti = i as f64 * d;
                let e = self.extent(i, j, k, s);
                // West face.
                let hw = self.h(ti - 0.5 * d);
                let gw = hw.powi(3) * dzj / d;
                let (pw, cw) = pv(i - 1, j);
                let fw = 6.0 * hw * dzj - gw * (pp - pw);
                add(&mut m, row, cp, gw);
                add(&mut m, row, cw, -gw);
                // East face or boundary.
                let fe = if i < k[j] {
                    let he = self.h(ti + 0.5 * d);
                    let ge = he.powi(3) * dzj / d;
                    let (pe, ce) = pv(i + 1, j);
                    add(&mut m, row, cp, ge);
                    add(&mut m, row, ce, -ge);
                    6.0 * he * dzj - ge * (pe - pp)
                } else {
                    6.0 * self.h(s[j]) * dzj
                };
                // Axial faces over the shorter extent.
                let mut axial = 0.0;
                let face = |jn: usize, axial: &mut f64, m: &mut Option<&mut BTreeMap<_, _>>| {
                    let en = if jn + 1 == self.nz || i <= k[jn] {
                        self.extent(i, jn, k, s)
                    } else {
                        0.0
                    };
                    let l = e.min(en);
                    if l <= 0.0 {
                        return;
                    }
                    let hf = self.h(ti - 0.5 * d + 0.5 * l);
                    let g = a * hf.powi(3) * l / dzn;
                    let (pn, cn) = pv(i, jn);
                    *axial += g * (pp - pn);
                    add(m, row, cp, g);
                    add(m, row, cn, -g);
                };
                face(j + 1, &mut axial, &mut m);
                if j > 0 {
                    face(j - 1, &mut axial, &mut m);
                }
                let sq = 12.0 * self.hdot(ti - 0.5 * d + 0.5 * e) * e * dzj;
                r[row] = fe - fw + axial + sq;
            }
            // Closure.
            let kj = k[j];
            let (pk, ck) = pv(kj, j);
            r[n + j] = pk - self.closure(j, s, kj as f64 * d - s[j]);
            add(&mut m, n + j, ck, 1.0);
        }
        r
    }

    fn labels(&self, s: &[f64]) -> Vec<usize> {
        s.iter().map(|&v| self.last(v)).collect()
    }

    fn pack(&self, st: &State) -> Vec<f64> {
        let mut x: Vec<f64> = st.p.iter().flatten().copied().collect();
        x.extend_from_slice(&st.s);
        x
    }

    /// Newton on `(p, s)` from `st`; relabels after every step (a joining node takes its
    /// row's closure value). Returns the converged state.
    fn solve(&self, mut st: State) -> State {
        let nr = self.rows();
        let d = self.dt();
        for _it in 0..60 {
            let k = self.labels(&st.s);
            // Relabel the pressures.
            for j in 0..nr {
                let old = st.p[j].len();
                st.p[j].truncate(k[j]);
                for i in old + 1..=k[j] {
                    let v = self.closure(j, &st.s, i as f64 * d - st.s[j]);
                    st.p[j].push(v);
                }
            }
            let x = self.pack(&st);
            let n = x.len() - nr;
            let mut mm = BTreeMap::new();
            let r = self.residual(&k, &x, Some(&mut mm));
            let rn = r.iter().fold(0.0f64, |a, b| a.max(b.abs()));
            let pscale = x[..n].iter().fold(1e-300f64, |a, b| a.max(b.abs()));
            // Columns of s by finite differences.
            let step = 1e-7 * d;
            for j in 0..nr {
                let mut xp = x.clone();
                xp[n + j] += step;
                let rp = self.residual(&k, &xp, None);
                for (q, (a, b)) in rp.iter().zip(&r).enumerate() {
                    let v = (a - b) / step;
                    if v != 0.0 {
                        mm.insert((q, n + j), v);
                    }
                }
            }
            let trip: Vec<Triplet<usize, usize, f64>> = mm
                .iter()
                .map(|(&(row, col), &val)| Triplet { row, col, val })
                .collect();
            let jac = SparseColMat::<usize, f64>::try_new_from_triplets(n + nr, n + nr, &trip)
                .expect("jacobian");
            let lu = jac.sp_lu().expect("lu");
            let mut rhs = Mat::<f64>::zeros(n + nr, 1);
            for q in 0..n + nr {
                rhs[(q, 0)] = -r[q];
            }
            lu.solve_in_place(rhs.as_mut());
            // Limit the boundary steps to one cell.
            let big = (0..nr).fold(0.0f64, |a, j| a.max(rhs[(n + j, 0)].abs()));
            let lam = if big > d { d / big } else { 1.0 };
            let mut q = 0;
            for j in 0..nr {
                for v in st.p[j].iter_mut() {
                    *v += lam * rhs[(q, 0)];
                    q += 1;
                }
            }
            for j in 0..nr {
                st.s[j] += lam * rhs[(n + j, 0)];
                st.s[j] = st.s[j].clamp(PI, 2.0 * PI - 1.5 * d);
            }
            let dx = (0..n).fold(0.0f64, |a, q| a.max(rhs[(q, 0)].abs()));
            if std::env::var("FRONT_TRACE").is_ok() {
                eprintln!("  it {_it}: |R| {rn:.3e} |dp| {dx:.3e} |ds| {big:.3e} lam {lam:.2} pscale {pscale:.3e}");
            }
            if rn < 1e-13 * pscale.max(1.0) && dx < 1e-12 * pscale && big < 1e-12 {
                return st;
            }
        }
        panic!("front Newton did not converge: eps {} nt {}", self.eps, self.nt);
    }

    /// Start: the existing solver's Swift-Stieber solution on the same grid (first-order
    /// boundary): on each row the boundary half a cell before the first cavitated node past
    /// `pi`, its pressures.
    fn start(&self) -> State {
        use reynolds_core::grid::{Grid, Nodes};
        use reynolds_core::{Cavitation, Edges, Reynolds};
        let theta = Nodes::uniform(0.0, 2.0 * PI, self.nt).unwrap();
        let grid = Grid::half(theta, Nodes::uniform(0.0, 1.0, self.nz).unwrap(), false).unwrap();
        let solver = Reynolds::new(grid, self.a).unwrap();
        let g = solver.grid();
        let h = g.sample(&|t, _| self.h(t));
        let sol = solver
            .solve(&h, Cavitation::SwiftStieber, &Edges::ambient(), None)
            .unwrap();
        let d = self.dt();
        let nr = self.rows();
        let s: Vec<f64> = (0..nr)
            .map(|j| {
                let i = (1..self.nt - 1)
                    .find(|&i| g.theta()[i] > PI && sol.cavitated[g.idx(i, j)])
                    .unwrap_or(self.nt - 2);
                (i as f64 - 0.5) * d
            })
            .collect();
        let k = self.labels(&s);
        State {
            p: (0..nr)
                .map(|j| (1..=k[j]).map(|i| sol.p[g.idx(i, j)]).collect())
                .collect(),
            s,
        }
    }

    /// Force `[Fx, Fy] = -sum p (cos, sin) dA` over the (cut) volumes of the half film.
    fn force(&self, st: &State) -> [f64; 2] {
        let d = self.dt();
        let mut f = [0.0, 0.0];
        for j in 0..self.rows() {
            let k = st.p[j].len();
            let w = st.s[j] - (k as f64 - 0.5) * d;
            let c = 0.5 * self.q_derivatives(j, &st.s).0;
            for i in 1..=k {
                let wt = if i == k {
                    c * (w.powi(3) / 3.0 - d * d * w / 12.0)
                } else {
                    st.p[j][i - 1] * d
                } * self.dz(j);
                let (sn, cs) = (i as f64 * d).sin_cos();
                f[0] -= wt * cs;
                f[1] -= wt * sn;
            }
        }
        f
    }
}

/// Static force, stiffness `dF/deps` and damping `dF/dv` (central differences, step 1e-5).
fn film_quantities(eps: f64, a: f64, nt: usize, nz: usize) -> [f64; 6] {
    let film = |e: f64, v: f64| Film {
        eps: e,
        v,
        a,
        nt,
        nz,
    };
    let f0 = film(eps, 0.0);
    let st = f0.solve(f0.start());
    let fs = f0.force(&st);
    let h = 1e-5;
    let g = |e: f64, v: f64| {
        let f = film(e, v);
        f.force(&f.solve(st.clone()))
    };
    let (kp, km, bp, bm) = (g(eps + h, 0.0), g(eps - h, 0.0), g(eps, h), g(eps, -h));
    [
        fs[0],
        fs[1],
        (kp[0] - km[0]) / (2.0 * h),
        (kp[1] - km[1]) / (2.0 * h),
        (bp[0] - bm[0]) / (2.0 * h),
        (bp[1] - bm[1]) / (2.0 * h),
    ]
}

/// The existing solver on the same film: static force (half film) with the first-order or
/// the second round's sub-cell boundary.
fn solver_quantities(eps: f64, a: f64, nt: usize, nz: usize, subcell: bool) -> [f64; 6] {
    use reynolds_core::grid::{Grid, Nodes};
    use reynolds_core::{Cavitation, Edges, LcpOptions, Reynolds};
    let theta = Nodes::uniform(0.0, 2.0 * PI, nt).unwrap();
    let grid = Grid::half(theta, Nodes::uniform(0.0, 1.0, nz).unwrap(), false).unwrap();
    let solver = Reynolds::new(grid, a).unwrap();
    let h = solver.grid().sample(&|t, _| 1.0 + eps * t.cos());
    let opts = LcpOptions {
        subcell_rupture: subcell,
        ..LcpOptions::default()
    };
    let sol = solver
        .solve_with(&h, Cavitation::SwiftStieber, &Edges::ambient(), None, &opts)
        .unwrap();
    let f = sol.force();
    let dh = solver.grid().sample(&|t, _| t.cos());
    let pert = sol.perturb(&[&dh]).unwrap();
    let k = reynolds_core::integrate::force(solver.grid(), &pert[0].displacement);
    let b = reynolds_core::integrate::force(solver.grid(), &pert[0].velocity);
    [f[0], f[1], k[0], k[1], b[0], b[1]].map(|v| v / 2.0)
}

#[test]
#[ignore]
fn front_2d_sanity() {
    let env = |k: &str, d: usize| std::env::var(k).ok().and_then(|v| v.parse().ok()).unwrap_or(d);
    let m = env("FRONT_NT", 0);
    let grids: Vec<(usize, usize)> = if m > 0 { vec![(m, (m - 1) / 4 + 1)] } else { vec![(41, 11), (81, 21), (161, 41)] };
    for (nt, nz) in grids {
        let f = Film { eps: 0.6, v: 0.0, a: 1.0, nt, nz };
        let t0 = std::time::Instant::now();
        let st = f.solve(f.start());
        let s_deg: Vec<String> = st.s.iter().map(|v| format!("{:.2}", v.to_degrees())).collect();
        eprintln!(
            "{nt} x {nz}: force {:?} ({:.2} s), solver first-order {:?}, sub-cell {:?}\n  s = {}",
            f.force(&st),
            t0.elapsed().as_secs_f64(),
            &solver_quantities(0.6, 1.0, nt, nz, false)[..2],
            &solver_quantities(0.6, 1.0, nt, nz, true)[..2],
            s_deg.join(" ")
        );
    }
}

/// Least-squares slope of `-log(err)` against `log(nt - 1)`.
fn fitted_order(n: &[usize], e: &[f64]) -> f64 {
    let x: Vec<f64> = n.iter().map(|&v| ((v - 1) as f64).ln()).collect();
    let y: Vec<f64> = e.iter().map(|v| -v.abs().ln()).collect();
    let k = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / k, y.iter().sum::<f64>() / k);
    let sxy: f64 = x.iter().zip(&y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
    sxy / sxx
}

const NAMES: [&str; 6] = ["Fx", "Fy", "Kx", "Ky", "Bx", "By"];

/// Grids of the study: 40 x 10 to 226 x 57 intervals (half length), steps of sqrt 2.
const GRIDS: [(usize, usize); 6] = [(41, 11), (58, 15), (81, 21), (114, 29), (161, 41), (227, 58)];

/// Errors of the cut-volume scheme and of the existing solver (first-order and second-round
/// sub-cell boundary) against a 640 x 160 cut-volume reference, on [`GRIDS`]; env
/// `FRONT_EPS`, `FRONT_A` choose the film (default 0.6, 1).
#[test]
#[ignore]
fn front_2d_order_study() {
    let env = |k: &str, d: f64| std::env::var(k).ok().and_then(|v| v.parse().ok()).unwrap_or(d);
    let (eps, a) = (env("FRONT_EPS", 0.6), env("FRONT_A", 1.0));
    let reference = film_quantities(eps, a, 641, 161);
    eprintln!("eps {eps} a {a}: reference 640 x 160: {reference:?}");
    let ns: Vec<usize> = GRIDS.iter().map(|g| g.0).collect();
    for method in 0..3 {
        let mut errs = vec![Vec::new(); 6];
        eprintln!("{}", ["cut volumes", "solver, first-order boundary", "solver, sub-cell (round 2)"][method]);
        for (nt, nz) in GRIDS {
            let q = match method {
                0 => film_quantities(eps, a, nt, nz),
                m => solver_quantities(eps, a, nt, nz, m == 2),
            };
            let e: Vec<f64> = q.iter().zip(&reference).map(|(x, y)| (x - y) / y.abs()).collect();
            let txt: Vec<String> = e.iter().map(|v| format!("{v:+.2e}")).collect();
            eprintln!("  {nt:>3} x {nz:>3}: {}", txt.join(" "));
            for (c, v) in e.iter().enumerate() {
                errs[c].push(*v);
            }
        }
        let o: Vec<String> = (0..6).map(|c| format!("{} {:.2}", NAMES[c], fitted_order(&ns, &errs[c]))).collect();
        eprintln!("  least-squares orders: {}", o.join(", "));
    }
}
