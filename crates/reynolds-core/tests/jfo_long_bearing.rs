//! The mass-conserving (JFO) solver on the infinitely long journal bearing with an axial
//! supply line, against its semi-analytic solution (derived below), with the observed order
//! of convergence over a grid sequence.
//!
//! # The problem
//!
//! Film `h = 1 - eps cos(theta)` (journal displaced along x, smallest film at theta = 0),
//! one supply line at `theta_s = pi` (the largest film) at pressure `p_s`, flooded (full film
//! there). The film runs once around, `theta in [pi, 3 pi]`, from the supply back to it.
//!
//! # The semi-analytic solution
//!
//! In one dimension and steady state the flow `q` (per unit length, solver units) is the same
//! at every section, `q = h/2 - h^3 p'/12` in the full film and `q = theta h/2` in the cavity
//! (the liquid share carried at half the surface speed). So:
//!
//! 1. From the supply the film is full, `p' = 6/h^2 - 12 q/h^3`, `p(pi) = p_s`, up to the
//!    rupture `theta_r` where `p = 0` and `p' = 0`, i.e. `h(theta_r) = 2 q`
//!    (`theta_r = 2 pi + acos((1 - 2q)/eps)`, after the smallest film). The pressure must
//!    reach zero there: `p_s + int_pi^theta_r p' = 0` fixes `q` (bisection).
//! 2. In the cavity `p = 0`, `theta = 2q/h < 1` (the film diverges).
//! 3. The film re-forms at `theta_f` where the flow that the cavity carries, `q`, fills the
//!    gap again under a pressure that must rise from 0 to `p_s` at the supply:
//!    `int_theta_f^{3 pi} p' = p_s` with the same `q` (bisection). The pressure gradient
//!    jumps there (`p' = 6/h^2 (1 - 2q/h) > 0`) while the film fraction jumps from `2q/h` to 1.
//!
//! The force on the journal per unit length, by parts (`p` vanishes at the fronts and equals
//! `p_s` at both ends, where `sin` vanishes and `cos = -1`):
//! `Fx = -int p cos = int p' sin`, `Fy = -int p sin = -int p' cos + p_s (cos 3pi - cos pi) = -int p' cos`
//! over the two full-film regions. The quadratures are composite Gauss-Legendre (exact to
//! round-off here).
//!
//! # The discrete problem
//!
//! A pad grid with three axial nodes and `(D/L)^2 = 1e-12`: the middle row (control-volume
//! width 1 in zbar) solves the one-dimensional problem, the end rows are ambient; the axial
//! leak is 1e-12 of the flows. Leading and trailing edges at `p_s`, the leading edge flooded.

use reynolds_core::grid::{Grid, Nodes};
use reynolds_core::jfo::{Jfo, JfoOptions, Supply};
use reynolds_core::{integrate, Edges, Reynolds};
use std::f64::consts::PI;

mod jfo_support;
use jfo_support::{bisect, fitted_order, quad};

const EPS: f64 = 0.6;

// Tolerances. The exact solution is computed to round-off, so every tolerance is the
// discretization error measured on the grid sequence (81 to 1281 nodes over 360 deg) with a
// margin, and the order windows bracket second order, which the scheme reaches here: the
// first-order upwind Couette flux is exact in the cavity of a one-dimensional film (there the
// discrete balance `theta_P h_e = theta_W h_w` carries the flow unchanged from face to face),
// so its first-order error does not show; the fronts fall anywhere inside their cells, which
// makes the errors scatter about the O(dtheta^2) trend (hence fitted orders, not ratios).
/// Mass balance (supply = outflow + side leakage), relative: the figure; measured
/// 1e-14 to 8e-12 (round-off of the solve).
const MASS_TOL: f64 = 1e-8;
/// Sub-cell rupture angle within this many cells (measured: at most 0.32 cell, at 121 nodes).
const RUPTURE_CELLS: f64 = 0.5;
/// Sub-cell reformation angle within this many cells (measured: at most 0.015 cell).
const REFORMATION_CELLS: f64 = 0.05;
/// Load, relative, from 161 nodes on (measured: at most 4.7e-5, at 241 nodes).
const LOAD_TOL: f64 = 1e-4;
/// Fitted observed order of the flow, the reformation angle and the load (measured 2.06,
/// 2.21 and 1.62) and of the rupture angle (measured 1.76, from the square root of pressures
/// that are themselves O(dtheta^2) near the rupture), against second order; a first-order
/// scheme would fail the lower bound.
const ORDER_MIN: f64 = 1.4;
const RUPTURE_ORDER_MIN: f64 = 1.3;
const ORDER_MAX: f64 = 3.0;
const P_SUPPLY: f64 = 1.0;

fn film(t: f64) -> f64 {
    1.0 - EPS * t.cos()
}

/// The semi-analytic solution: flow, rupture and reformation angles, force.
struct Exact {
    q: f64,
    rupture: f64,
    reformation: f64,
    force: [f64; 2],
}

fn exact() -> Exact {
    let dp = |t: f64, q: f64| 6.0 / film(t).powi(2) - 12.0 * q / film(t).powi(3);
    let tr = |q: f64| 2.0 * PI + ((1.0 - 2.0 * q) / EPS).acos();
    let f1 = |q: f64| P_SUPPLY + quad(&|t| dp(t, q), PI, tr(q));
    let q = bisect(&f1, 0.5 * (1.0 - EPS) + 1e-12, 0.5 * (1.0 + EPS) - 1e-12);
    let rupture = tr(q);
    let f2 = |f: f64| quad(&|t| dp(t, q), f, 3.0 * PI) - P_SUPPLY;
    let reformation = bisect(&f2, rupture + 1e-9, 3.0 * PI - 1e-9);
    let fx = quad(&|t| dp(t, q) * t.sin(), PI, rupture)
        + quad(&|t| dp(t, q) * t.sin(), reformation, 3.0 * PI);
    let fy = -quad(&|t| dp(t, q) * t.cos(), PI, rupture)
        - quad(&|t| dp(t, q) * t.cos(), reformation, 3.0 * PI);
    Exact {
        q,
        rupture,
        reformation,
        force: [fx, fy],
    }
}

/// The discrete solution on `nt` nodes: flow, rupture and reformation angles (sub-cell, see
/// `fronts`), force, relative mass imbalance, iterations.
struct Discrete {
    q: f64,
    rupture: f64,
    reformation: f64,
    force: [f64; 2],
    imbalance: f64,
    iterations: usize,
    residual: f64,
}

/// Sub-cell fronts along the middle row: rupture, where `p ~ c (theta - theta_r)^2`, by
/// extrapolating `sqrt(p)` linearly to zero from the last two full nodes before the cavity;
/// reformation, where `p` rises linearly from zero, by extrapolating `p` linearly to zero from
/// the first two full nodes after it.
fn fronts(theta: &[f64], p: &[f64]) -> (f64, f64) {
    let n = theta.len();
    let first_cav = (1..n - 1).find(|&i| p[i] == 0.0).expect("a cavity");
    let last_cav = (first_cav..n - 1)
        .take_while(|&i| p[i] == 0.0)
        .last()
        .unwrap();
    let (a, b) = (first_cav - 2, first_cav - 1);
    let (sa, sb) = (p[a].sqrt(), p[b].sqrt());
    let rupture = theta[b] + sb * (theta[b] - theta[a]) / (sa - sb);
    let (c, d) = (last_cav + 1, last_cav + 2);
    let reformation = theta[c] - p[c] * (theta[d] - theta[c]) / (p[d] - p[c]);
    (rupture, reformation)
}

fn discrete(nt: usize) -> Discrete {
    let grid = Grid::pad(
        Nodes::uniform(PI, 3.0 * PI, nt).unwrap(),
        Nodes::uniform(-1.0, 1.0, 3).unwrap(),
    )
    .unwrap();
    let solver = Reynolds::new(grid, 1e-12).unwrap();
    let jfo = Jfo::new(&solver).unwrap();
    let h = solver.grid().sample_theta(&film);
    let edges = Edges {
        z_low: 0.0,
        z_high: 0.0,
        leading: P_SUPPLY,
        trailing: P_SUPPLY,
    };
    let sol = jfo
        .solve(
            &h,
            None,
            &edges,
            &Supply::flooded(),
            None,
            &JfoOptions::default(),
        )
        .unwrap();
    let g = sol.grid();
    let row: Vec<f64> = (0..nt).map(|i| sol.p[g.idx(i, 1)]).collect();
    let (rupture, reformation) = fronts(g.theta(), &row);
    let mb = sol.mass_balance();
    let _ = integrate::force(g, &sol.p);
    Discrete {
        q: mb.inflow,
        rupture,
        reformation,
        force: sol.force(),
        imbalance: mb.relative_imbalance(),
        iterations: sol.iterations,
        residual: sol.max_balance_residual(),
    }
}

#[test]
fn long_bearing_with_supply_line_matches_semi_analytic_solution() {
    let ex = exact();
    println!(
        "exact: q = {:.10}, rupture = {:.6} deg, reformation = {:.6} deg, F = [{:.8}, {:.8}]",
        ex.q,
        ex.rupture.to_degrees(),
        ex.reformation.to_degrees(),
        ex.force[0],
        ex.force[1]
    );
    let grids = [81, 121, 161, 241, 321, 481, 641, 961, 1281];
    let mut e_q = Vec::new();
    let mut e_r = Vec::new();
    let mut e_f = Vec::new();
    let mut e_w = Vec::new();
    let w_exact = ex.force[0].hypot(ex.force[1]);
    for &nt in &grids {
        let d = discrete(nt);
        let w = d.force[0].hypot(d.force[1]);
        println!(
            "nt {nt:5}: q {:.10} rupture {:.6} reform {:.6} F [{:.8}, {:.8}] imbalance {:.2e} residual {:.2e} iterations {}",
            d.q,
            d.rupture.to_degrees(),
            d.reformation.to_degrees(),
            d.force[0],
            d.force[1],
            d.imbalance,
            d.residual,
            d.iterations
        );
        assert!(
            d.imbalance.abs() < MASS_TOL,
            "nt {nt}: mass imbalance {}",
            d.imbalance
        );
        let cell = 2.0 * PI / (nt - 1) as f64;
        assert!(
            (d.rupture - ex.rupture).abs() < RUPTURE_CELLS * cell,
            "nt {nt}: rupture {} vs {}",
            d.rupture,
            ex.rupture
        );
        assert!(
            (d.reformation - ex.reformation).abs() < REFORMATION_CELLS * cell,
            "nt {nt}: reformation {} vs {}",
            d.reformation,
            ex.reformation
        );
        if nt >= 161 {
            let rel = (w - w_exact).abs() / w_exact;
            assert!(
                rel < LOAD_TOL,
                "nt {nt}: load {w} vs {w_exact} (rel {rel:.2e})"
            );
        }
        e_q.push(d.q - ex.q);
        e_r.push(d.rupture - ex.rupture);
        e_f.push(d.reformation - ex.reformation);
        e_w.push(w - w_exact);
    }
    println!("errors q {e_q:?}\n  rupture {e_r:?}\n  reform {e_f:?}\n  load {e_w:?}");
    let dt: Vec<f64> = grids.iter().map(|&n| 2.0 * PI / (n - 1) as f64).collect();
    println!(
        "fitted orders q {:.2} rupture {:.2} reform {:.2} load {:.2}",
        fitted_order(&dt, &e_q),
        fitted_order(&dt, &e_r),
        fitted_order(&dt, &e_f),
        fitted_order(&dt, &e_w)
    );
    for (what, e, lo) in [
        ("flow", &e_q, ORDER_MIN),
        ("reformation", &e_f, ORDER_MIN),
        ("load", &e_w, ORDER_MIN),
        ("rupture", &e_r, RUPTURE_ORDER_MIN),
    ] {
        let k = fitted_order(&dt, e);
        assert!(
            k > lo && k < ORDER_MAX,
            "{what}: observed order {k:.2} outside ({lo}, {ORDER_MAX})"
        );
    }
}
