//! A starved long bearing: the mass-conserving (JFO) solver with a leading-edge film fraction
//! below one, against its semi-analytic solution (derived below); lowering the supply lowers
//! the load and moves the leading edge of the full film downstream, monotonically, and the
//! limit of full supply is the flooded solution.
//!
//! # The problem
//!
//! Film `h = 1 - eps cos(theta)` on a pad `theta in [pi, 3 pi]` (leading edge at the largest
//! film `h_0 = 1 + eps`), ambient pressure at both edges, the lubricant arriving at the
//! leading edge with film fraction `theta_s` (infinitely long: no axial flow).
//!
//! # The semi-analytic solution
//!
//! The flow per unit length is the same at every section (one dimension, steady state). A
//! starved inlet sets it: `q = theta_s h_0 / 2`, carried as a cavity (`p = 0`, film fraction
//! `theta_s h_0 / h`) from the leading edge to the reformation `theta_f`. From there the film
//! is full, `p' = 6/h^2 - 12 q/h^3`, up to the rupture `theta_r` where `p = p' = 0`, i.e.
//! `h(theta_r) = 2 q` (`theta_r = 2 pi + acos((1 - 2q)/eps)`); the pressure must start and
//! end at zero, `int_theta_f^theta_r p' = 0`, which fixes `theta_f` (bisection; `p' >= 0` at
//! the front since `h(theta_f) >= 2q`). Then a cavity at `2q/h` to the trailing edge. The
//! force by parts: `Fx = int p' sin`, `Fy = -int p' cos` over `[theta_f, theta_r]`.
//!
//! Flooded (`theta_s = 1`), the film is full from the leading edge and `q` follows from
//! `int_pi^theta_r(q) p' = 0`. Starvation begins below `theta_* = 2 q_flooded / h_0`; at
//! `theta_s = theta_*` the starved solution is the flooded one (`theta_f = pi`). Below
//! `(1 - eps)/(1 + eps)` no gap is ever filled (`2 q < h_min`): a cavity everywhere. With
//! `eps = 0.6` starvation thus spans `theta_s in (0.25, 0.3108)`, and the load falls from the
//! flooded 8.17 to zero across it.
//!
//! A supply between `theta_*` and 1 is more than the film takes: the edge floods and the
//! solution is the flooded one (the discrete edge rule of `reynolds_core::jfo` makes this
//! exact: the backflow the edge receives would raise its film fraction above one).
//!
//! The discrete problem: as in `jfo_long_bearing.rs` (three axial nodes, `(D/L)^2 = 1e-12`).

use reynolds_core::grid::{Grid, Nodes};
use reynolds_core::jfo::{Jfo, JfoOptions, Supply};
use reynolds_core::{Edges, Reynolds};
use std::f64::consts::PI;

mod jfo_support;
use jfo_support::{bisect, quad};

const EPS: f64 = 0.6;
const NT: usize = 641;

/// Starved load, relative to the exact one (measured: at most 1.0e-4 at 641 nodes, at
/// `theta_s = 0.95 theta_*`).
const LOAD_TOL: f64 = 3e-4;
/// Sub-cell reformation angle, in cells (measured: at most 0.017 cell).
const REFORMATION_CELLS: f64 = 0.1;
/// Flooded limit `theta_s -> theta_*`: the exact starved solution tends to the flooded one
/// with its front on the leading edge; the discrete starved load at `theta_* (1 - 1e-6)`
/// within this of the discrete flooded one, relative (measured 4.7e-5 at 641 nodes; before
/// the starved leading edge had its own rule, 2.7e-3, a first-order error).
const LIMIT_TOL: f64 = 3e-4;
/// Mass balance, relative (the figure).
const MASS_TOL: f64 = 1e-8;

fn film(t: f64) -> f64 {
    1.0 - EPS * t.cos()
}

fn dp(t: f64, q: f64) -> f64 {
    6.0 / film(t).powi(2) - 12.0 * q / film(t).powi(3)
}

fn rupture(q: f64) -> f64 {
    2.0 * PI + ((1.0 - 2.0 * q) / EPS).acos()
}

/// Flooded flow.
fn flooded_flow() -> f64 {
    bisect(
        &|q| quad(&|t| dp(t, q), PI, rupture(q)),
        0.5 * (1.0 - EPS) + 1e-12,
        0.5 * (1.0 + EPS) - 1e-12,
    )
}

/// Exact starved reformation angle and load for supply fraction `ts` (below `theta_*`).
fn exact(ts: f64) -> (f64, f64) {
    let q = 0.5 * ts * (1.0 + EPS);
    let tr = rupture(q);
    let tf = bisect(&|f| quad(&|t| dp(t, q), f, tr), PI + 1e-12, tr - 1e-9);
    let fx = quad(&|t| dp(t, q) * t.sin(), tf, tr);
    let fy = -quad(&|t| dp(t, q) * t.cos(), tf, tr);
    (tf, fx.hypot(fy))
}

struct Discrete {
    reformation: f64,
    load: f64,
    imbalance: f64,
    inflow: f64,
}

fn discrete(ts: f64, nt: usize) -> Discrete {
    let grid = Grid::pad(
        Nodes::uniform(PI, 3.0 * PI, nt).unwrap(),
        Nodes::uniform(-1.0, 1.0, 3).unwrap(),
    )
    .unwrap();
    let solver = Reynolds::new(grid, 1e-12).unwrap();
    let h = solver.grid().sample_theta(&film);
    let sol = Jfo::new(&solver)
        .unwrap()
        .solve(
            &h,
            None,
            &Edges::ambient(),
            &Supply { leading: ts },
            None,
            &JfoOptions::default(),
        )
        .unwrap();
    let g = sol.grid();
    let p: Vec<f64> = (0..nt).map(|i| sol.p[g.idx(i, 1)]).collect();
    // Leading edge of the full film: `p` rises linearly from zero there; extrapolate from the
    // first two nodes with pressure (the leading edge itself when the film is full there).
    let Some(c) = (1..nt).find(|&i| p[i] > 0.0) else {
        let [fx, fy] = sol.force();
        return Discrete {
            reformation: f64::NAN,
            load: fx.hypot(fy),
            imbalance: sol.mass_balance().relative_imbalance(),
            inflow: sol.mass_balance().inflow,
        };
    };
    let th = g.theta();
    let reformation = if c == 1 {
        th[0]
    } else {
        th[c] - p[c] * (th[c + 1] - th[c]) / (p[c + 1] - p[c])
    };
    let [fx, fy] = sol.force();
    let mb = sol.mass_balance();
    Discrete {
        reformation,
        load: fx.hypot(fy),
        imbalance: mb.relative_imbalance(),
        inflow: mb.inflow,
    }
}

#[test]
fn starved_long_bearing_matches_semi_analytic_solution_and_is_monotone() {
    let qf = flooded_flow();
    let t_star = 2.0 * qf / (1.0 + EPS);
    let cell = 2.0 * PI / (NT - 1) as f64;
    println!("flooded q {qf:.8}, starvation below theta_s = {t_star:.6}");
    let flooded = discrete(1.0, NT);
    let mut last: Option<Discrete> = None;
    for frac in [1.0 - 1e-6, 0.99, 0.95, 0.9, 0.85] {
        let ts = frac * t_star;
        let (tf, w) = exact(ts);
        let d = discrete(ts, NT);
        println!(
            "theta_s {ts:.5}: reformation {:.5} / {:.5} deg, load {:.7} / {:.7}, inflow {:.7} (q {:.7}), imbalance {:.1e}",
            d.reformation.to_degrees(),
            tf.to_degrees(),
            d.load,
            w,
            d.inflow,
            0.5 * ts * (1.0 + EPS),
            d.imbalance
        );
        assert!(d.imbalance.abs() < MASS_TOL);
        if frac > 0.99 {
            // The flooded limit: the front on the leading edge.
            let rel = (d.load - flooded.load).abs() / flooded.load;
            println!("  against flooded: {rel:.1e}");
            assert!(rel < LIMIT_TOL, "flooded limit: {rel:.2e}");
        }
        assert!(
            (d.load - w).abs() < LOAD_TOL * w,
            "theta_s {ts}: load {} vs {w}",
            d.load
        );
        assert!(
            (d.reformation - tf).abs() < REFORMATION_CELLS * cell,
            "theta_s {ts}: reformation {} vs {tf}",
            d.reformation
        );
        if let Some(l) = &last {
            assert!(d.load < l.load, "load must fall with the supply");
            assert!(
                d.reformation > l.reformation,
                "the full film must start further downstream"
            );
        }
        last = Some(d);
    }
    // Below `(1 - eps)/(1 + eps)` the flow `theta_s h_0 / 2` fills no gap (`2q < h_min`):
    // the whole film is a cavity and carries nothing.
    let dry = discrete(0.9 * (1.0 - EPS) / (1.0 + EPS), NT);
    assert_eq!(dry.load, 0.0);
    assert!(dry.imbalance.abs() < MASS_TOL);
    // More than the film takes (theta_* < theta_s < 1): the edge floods, and the solution
    // is the flooded one.
    let over = discrete(0.5 * (1.0 + t_star), NT);
    println!(
        "oversupplied (theta_s {:.4}): load {:.7}, flooded {:.7}",
        0.5 * (1.0 + t_star),
        over.load,
        flooded.load
    );
    assert_eq!(over.load, flooded.load, "an oversupplied edge floods");
    assert_eq!(
        over.reformation, flooded.reformation,
        "full film from the leading edge"
    );
}
