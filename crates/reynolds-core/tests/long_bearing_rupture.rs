//! The sub-cell rupture boundary on the infinitely long journal bearing with Swift-Stieber
//! (Reynolds) conditions, against its semi-analytic solution.
//!
//! Film `h = 1 + eps cos theta` on a pad `theta in [0, 2 pi]` with ambient pressure at both
//! ends (inflow at the largest film, theta = 0). The long-bearing equation
//! `d/dtheta(h^3 dp/dtheta) = 6 dh/dtheta` integrates to `p' = 6 (h - h_r)/h^3` with
//! `h_r = h(theta_r)`, and the Reynolds condition `p = p' = 0` at the rupture angle fixes
//! `theta_r` by `int_0^theta_r (h - h_r)/h^3 dtheta = 0` (e.g. Hamrock, Fundamentals of Fluid
//! Film Lubrication, ch. 8; solved here by bisection on a Simpson quadrature). The force per
//! unit length follows by parts, `Fx = 6 int_0^theta_r (h - h_r)/h^3 sin`, `Fy = -6 int_0^theta_r
//! (h - h_r)/h^3 cos`, and `dF/d eps` by a central difference of it (the exact linearization,
//! the boundary's motion included).
//!
//! The solver's long bearing: a half grid (mid-plane symmetry) with three axial nodes and
//! `(D/L)^2 = 1e-12`, so that both unknown rows solve the one-dimensional problem (the end row
//! is ambient): the solver's force is `2 (dz_0 + dz_1) = 1.5` times the one-dimensional one.

use reynolds_core::grid::{Grid, Nodes};
use reynolds_core::{integrate, Cavitation, Edges, LcpOptions, Reynolds};
use std::f64::consts::PI;

/// Simpson's rule of `f` over `[a, b]` with `n` (even) intervals.
fn simpson(f: &dyn Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let hs = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for k in 1..n {
        s += if k % 2 == 1 { 4.0 } else { 2.0 } * f(a + k as f64 * hs);
    }
    s * hs / 3.0
}

/// Rupture angle of the long bearing at `eps`.
fn rupture_angle(eps: f64) -> f64 {
    let h = |t: f64| 1.0 + eps * t.cos();
    let g = |tr: f64| simpson(&|t| (h(t) - h(tr)) / h(t).powi(3), 0.0, tr, 20_000);
    let (mut lo, mut hi) = (PI, 2.0 * PI - 1e-9);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// One-dimensional force `[Fx, Fy]` of the long bearing at `eps`.
fn long_force(eps: f64) -> [f64; 2] {
    let tr = rupture_angle(eps);
    let h = |t: f64| 1.0 + eps * t.cos();
    let q = |t: f64| 6.0 * (h(t) - h(tr)) / h(t).powi(3);
    [
        simpson(&|t| q(t) * t.sin(), 0.0, tr, 20_000),
        -simpson(&|t| q(t) * t.cos(), 0.0, tr, 20_000),
    ]
}

/// Solver's rupture angle (mid-plane row) and `dF/d eps` (one-dimensional) on `nt` nodes.
fn solve(eps: f64, nt: usize, subcell: bool) -> (f64, [f64; 2]) {
    let theta = Nodes::uniform(0.0, 2.0 * PI, nt).unwrap();
    let grid = Grid::half(theta, Nodes::uniform(0.0, 1.0, 3).unwrap(), false).unwrap();
    let solver = Reynolds::new(grid, 1e-12).unwrap();
    let g = solver.grid();
    let h = g.sample(&|t, _| 1.0 + eps * t.cos());
    let opts = LcpOptions {
        subcell_rupture: subcell,
        ..LcpOptions::default()
    };
    let sol = solver
        .solve_with(&h, Cavitation::SwiftStieber, &Edges::ambient(), None, &opts)
        .unwrap();
    let dh = g.sample(&|t, _| t.cos());
    let pert = sol.perturb(&[&dh]).unwrap();
    let f = integrate::force(g, &pert[0].displacement);
    // Rupture: the sub-cell point of the mid-plane row, or the first cavitated node.
    let tr = if subcell {
        sol.rupture_points()
            .iter()
            .filter(|(t, z)| *z == 0.0 && *t > PI)
            .map(|p| p.0)
            .fold(f64::NAN, f64::min)
    } else {
        (0..g.nt())
            .find(|&i| g.theta()[i] > PI && sol.cavitated[g.idx(i, 0)])
            .map_or(f64::NAN, |i| g.theta()[i])
    };
    (tr, [f[0] / 1.5, f[1] / 1.5])
}

/// Least-squares slope of `-log(err)` against `log(n)`: the observed order over many grids
/// (the error of one grid depends on where the boundary falls in its cell, so the ratio of two
/// grids alone scatters around the order).
fn fitted_order(n: &[usize], e: &[f64]) -> f64 {
    let x: Vec<f64> = n.iter().map(|&v| (v as f64).ln()).collect();
    let y: Vec<f64> = e.iter().map(|v| -v.ln()).collect();
    let k = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / k, y.iter().sum::<f64>() / k);
    let sxy: f64 = x.iter().zip(&y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
    sxy / sxx
}

/// Grids from 50 to 800 intervals, each about sqrt(2) finer than the last.
const INTERVALS: [usize; 9] = [50, 71, 100, 141, 200, 283, 400, 566, 800];

/// The sub-cell rupture angle converges at second order to the semi-analytic one
/// (eps = 0.6, [`INTERVALS`]): the least-squares order of its error is >= 1.8 (the scheme's 2
/// less the scatter of where the boundary falls in a cell), and so is that of the
/// perturbation `dF/d eps` (boundary held at the sub-cell point) against the exact
/// linearization, which is within 0.1 % from 200 intervals on. The first-order boundary (the
/// first cavitated node) is printed for comparison: its orders are about 1.
#[test]
fn long_bearing_rupture_angle_and_stiffness_converge_at_second_order() {
    let eps = 0.6;
    let tr = rupture_angle(eps);
    let dstep = 1e-4;
    let (fp, fm) = (long_force(eps + dstep), long_force(eps - dstep));
    let dfde = [
        (fp[0] - fm[0]) / (2.0 * dstep),
        (fp[1] - fm[1]) / (2.0 * dstep),
    ];
    eprintln!(
        "semi-analytic: theta_r = {:.6} deg, dF/deps = {dfde:?}",
        tr.to_degrees()
    );
    let rel = |f: [f64; 2]| (f[0] - dfde[0]).hypot(f[1] - dfde[1]) / dfde[0].hypot(dfde[1]);
    let (mut e_t, mut e_f, mut e_t1, mut e_f1) = (vec![], vec![], vec![], vec![]);
    for n in INTERVALS {
        let (t, f) = solve(eps, n + 1, true);
        let (t1, f1) = solve(eps, n + 1, false);
        eprintln!(
            "{n:>4} intervals: theta_r err {:+.3e} deg (first cavitated node {:+.3e}), \
             dF/deps rel err {:.3e} (first-order boundary {:.3e})",
            (t - tr).to_degrees(),
            (t1 - tr).to_degrees(),
            rel(f),
            rel(f1)
        );
        e_t.push((t - tr).abs());
        e_f.push(rel(f));
        e_t1.push((t1 - tr).abs());
        e_f1.push(rel(f1));
    }
    let (ot, of) = (
        fitted_order(&INTERVALS, &e_t),
        fitted_order(&INTERVALS, &e_f),
    );
    eprintln!(
        "fitted orders: rupture angle {ot:.2}, dF/deps {of:.2}; first-order boundary {:.2}, {:.2}",
        fitted_order(&INTERVALS, &e_t1),
        fitted_order(&INTERVALS, &e_f1)
    );
    assert!(ot >= 1.8, "rupture angle: fitted order {ot:.3} < 1.8");
    assert!(of >= 1.8, "dF/deps: fitted order {of:.3} < 1.8");
}
