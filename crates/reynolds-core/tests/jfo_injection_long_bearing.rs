//! The infinitely long journal bearing fed by a recess at a prescribed pressure through an
//! orifice (`Jfo::solve_injected`), a cavity between the smallest film and the recess:
//! against the semi-analytic solution of tests/jfo_long_bearing.rs (derived there; the
//! same equations are evaluated here) and against the JFO solution of the same film with the
//! supply as Dirichlet edges.
//!
//! The film: `h = 1 - 0.6 cos(theta)`, a periodic grid over 360 degrees starting at pi (the
//! largest film), three axial nodes and `(D/L)^2 = 1e-12` (the middle row is the 1-D problem,
//! the end rows ambient). The recess is the node column at pi, one orifice (conductance 1)
//! fed by a port held at `p_s = 1` (port conductance 1e12). In one dimension the steady flow
//! `q` is the same at every section, so the recess delivers no net flow (only the 1e-12
//! axial leak): its pressure is the port's, and the problem is the supply-line problem of
//! tests/jfo_long_bearing.rs: from the recess a full film to the rupture (`h = 2 q`,
//! `p = p' = 0`), a cavity carrying `q = theta h / 2`, and a film re-formed by that oil
//! before the recess (`int_theta_f^{3 pi} p' = p_s`). Swift-Stieber re-forms the film
//! elsewhere (checked: the forces differ).

use reynolds_core::grid::{Grid, Nodes};
use reynolds_core::jfo::{Jfo, JfoOptions, Supply};
use reynolds_core::{Cavitation, Edges, Injection, LcpOptions, Orifice, Port, Reynolds};
use std::f64::consts::PI;

mod jfo_support;
use jfo_support::{bisect, quad};

const EPS: f64 = 0.6;
const P_SUPPLY: f64 = 1.0;
/// Load against the semi-analytic solution, relative, from 161 nodes on: the discretization
/// error of tests/jfo_long_bearing.rs (measured there at most 4.7e-5).
const LOAD_TOL: f64 = 1e-4;
/// Sub-cell fronts within this many cells (tests/jfo_long_bearing.rs: 0.32 and 0.015 cell).
const RUPTURE_CELLS: f64 = 0.5;
const REFORMATION_CELLS: f64 = 0.05;
/// The recess against Dirichlet edges at the same pressure: the port holds its pressure to
/// 1e-12, the recess delivers 1e-12 of the flows; round-off of two different solves.
const SAME_TOL: f64 = 1e-9;
/// Flow, relative, from 161 nodes on (second order; tests/jfo_long_bearing.rs's figure).
const FLOW_TOL: f64 = 1e-4;

fn film(t: f64) -> f64 {
    1.0 - EPS * t.cos()
}

/// The semi-analytic solution (tests/jfo_long_bearing.rs): flow, rupture, reformation, force.
fn exact() -> (f64, f64, f64, [f64; 2]) {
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
    (q, rupture, reformation, [fx, fy])
}

/// Sub-cell fronts along a row from pi to 3 pi (tests/jfo_long_bearing.rs `fronts`).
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

#[test]
fn long_bearing_fed_by_a_recess_matches_semi_analytic_solution() {
    let (q, tr, tf, f) = exact();
    println!(
        "exact: q {q:.9}, rupture {:.5} deg, reformation {:.5} deg, force {f:.7?}",
        tr.to_degrees(),
        tf.to_degrees()
    );
    for nt in [161, 321, 641] {
        // Periodic: nt - 1 nodes from pi (the pad's nt nodes without the one at 3 pi).
        let d = 2.0 * PI / (nt - 1) as f64;
        let theta: Vec<f64> = (0..nt - 1).map(|k| PI + d * k as f64).collect();
        let z = Nodes::uniform(-1.0, 1.0, 3).unwrap();
        let grid = Grid::periodic(Nodes::from_vec(theta).unwrap(), z.clone()).unwrap();
        let solver = Reynolds::new(grid, 1e-12).unwrap();
        let jfo = Jfo::new(&solver).unwrap();
        let h = solver.grid().sample_theta(&film);
        let g = solver.grid().clone();
        let inj = Injection {
            orifices: vec![Orifice {
                weights: vec![(g.idx(0, 1), 1.0)],
                conductance: 1.0,
                port: 0,
            }],
            ports: vec![Port {
                supply_flow: 1e12 * P_SUPPLY,
                supply_conductance: 1e12,
            }],
        };
        let opts = JfoOptions::default();
        let s = jfo
            .solve_injected(
                &h,
                None,
                &Edges::ambient(),
                &Supply::flooded(),
                &inj,
                None,
                &opts,
            )
            .unwrap();
        let mb = s.mass_balance();
        // The row from pi to 3 pi (the recess node again at the end).
        let mut row: Vec<f64> = (0..nt - 1).map(|i| s.p()[g.idx(i, 1)]).collect();
        row.push(row[0]);
        let angles: Vec<f64> = (0..nt).map(|k| PI + d * k as f64).collect();
        let (r, ff) = fronts(&angles, &row);
        // The flow from the cavity's film fraction: the upwind Couette flux theta_P h_e / 2
        // (per unit length) through the east face of the cavity's middle node.
        let cav: Vec<usize> = (0..nt - 1)
            .filter(|&i| s.cavitated_nodes()[g.idx(i, 1)])
            .collect();
        let k = cav[cav.len() / 2];
        let qd = 0.5 * s.theta()[g.idx(k, 1)] * h.face_t[k + g.n_theta_faces()];
        let fd = s.force();
        let load = (fd[0] - f[0]).hypot(fd[1] - f[1]) / f[0].hypot(f[1]);
        println!(
            "{nt} nodes: q {qd:.9} ({:.1e}), rupture {:.3} cell, reformation {:.3} cell, load {load:.1e}, recess {:.12}, injected {:.1e}, net {:.1e}, iterations {} (LU {})",
            (qd - q).abs() / q,
            (r - tr) / d,
            (ff - tf) / d,
            row[0],
            mb.injected,
            mb.injected - mb.film.side[0] - mb.film.side[1],
            s.iterations(),
            s.lu_factorizations()
        );
        assert!(load < LOAD_TOL, "{nt}: load {load:e}");
        assert!(((r - tr) / d).abs() < RUPTURE_CELLS && ((ff - tf) / d).abs() < REFORMATION_CELLS);
        // The recess and the ends carry 1e-12 flows (the axial leak): their balance is measured
        // against the film's flow q (relative_imbalance's scale, the boundary flows, is 1e-12).
        let net = mb.injected - mb.film.side[0] - mb.film.side[1];
        assert!(net.abs() < 1e-10 * q, "net {net:e}");
        assert!((qd - q).abs() < FLOW_TOL * q, "flow");
        // The same film with the supply as Dirichlet edges (pad from pi to 3 pi).
        let pad = Grid::pad(Nodes::uniform(PI, 3.0 * PI, nt).unwrap(), z).unwrap();
        let ps = Reynolds::new(pad, 1e-12).unwrap();
        let edges = Edges {
            z_low: 0.0,
            z_high: 0.0,
            leading: P_SUPPLY,
            trailing: P_SUPPLY,
        };
        let hp = ps.grid().sample_theta(&film);
        let dirichlet = Jfo::new(&ps)
            .unwrap()
            .solve(&hp, None, &edges, &Supply::flooded(), None, &opts)
            .unwrap();
        let off = (0..nt - 1)
            .map(|i| (dirichlet.p[ps.grid().idx(i, 1)] - row[i]).abs())
            .fold(0.0f64, f64::max);
        let scale = row.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        println!("  against Dirichlet edges: {:.1e}", off / scale);
        assert!(off < SAME_TOL * scale);
        // Swift-Stieber re-forms the film out of nothing: another answer.
        let ss = solver
            .solve_injected(
                &h,
                Cavitation::SwiftStieber,
                &Edges::ambient(),
                Some(&inj),
                None,
                &LcpOptions::default(),
            )
            .unwrap()
            .force();
        let apart = (ss[0] - fd[0]).hypot(ss[1] - fd[1]) / fd[0].hypot(fd[1]);
        assert!(apart > 1e-3, "Swift-Stieber {apart:e} apart");
    }
}
