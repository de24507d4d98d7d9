//! Tests of static solves with injection through orifices ([`crate::inject`]): the Woodbury
//! path against a bordered dense solve, mass conservation, dead-ended ports, cold starts and
//! the port responses.
#![allow(clippy::needless_range_loop)]
use crate::assembly::{Edges, Reynolds};
use crate::grid::{Grid, Nodes};
use crate::inject::{dense_solve, Injection, Orifice, Port};
use crate::integrate;
use crate::solve::Cavitation;

/// A pad of 60 degrees, L/D = 1, refined nothing: 31 x 15 nodes, one orifice in the middle.
fn pad(half: bool) -> (Reynolds, f64, f64) {
    let (a, b) = (0.2, 0.2 + 60f64.to_radians());
    let t = Nodes::uniform(a, b, 31).unwrap();
    let grid = if half {
        Grid::half(t, Nodes::uniform(0.0, 1.0, 8).unwrap(), false).unwrap()
    } else {
        Grid::pad(t, Nodes::uniform(-1.0, 1.0, 15).unwrap()).unwrap()
    };
    (Reynolds::new(grid, 1.0).unwrap(), a, b)
}

fn injection(s: &Reynolds, tc: f64, f: f64, y: f64) -> Injection {
    let w = s
        .orifice_footprint(tc, 0.0, 5f64.to_radians(), 0.3)
        .unwrap();
    Injection {
        orifices: vec![Orifice {
            weights: w,
            conductance: 2.0,
            port: 0,
        }],
        ports: vec![Port {
            supply_flow: f,
            supply_conductance: y,
        }],
    }
}

/// Dense bordered system `[A + 12 G w w^T, -12 G w; -12 G w^T, 12 D] [p; P] = [b; 12 F]`
/// solved directly: the Woodbury path must give the same pressures and port pressure.
#[test]
fn woodbury_equals_the_bordered_dense_solve() {
    let (s, a, b) = pad(false);
    let tc = 0.5 * (a + b);
    let inj = injection(&s, tc, 0.3, 0.5);
    let h = s.grid().sample_theta(&|t| 1.0 - 0.4 * (t - tc - 0.3).cos());
    let sol = s
        .solve_injected(
            &h,
            Cavitation::Gumbel,
            &Edges::ambient(),
            Some(&inj),
            None,
            &Default::default(),
        )
        .unwrap();
    assert!(sol.cavitated.iter().all(|c| !c), "test wants a full film");
    let pat = &*s.pattern;
    let n = pat.node.len();
    let (gt, gz) = pat.conductances(&h, None);
    let couette = pat.couette(&h);
    let nn = n + 1;
    let mut m = vec![0.0; nn * nn];
    for c in 0..n {
        let mut e = vec![0.0; pat.grid.len()];
        e[pat.node[c]] = 1.0;
        let col = pat.apply(&gt, &gz, &e);
        for r in 0..n {
            m[r * nn + c] = col[r];
        }
    }
    let g = 2.0;
    let w: Vec<(usize, f64)> = inj.orifices[0]
        .weights
        .iter()
        .map(|&(node, wt)| (pat.unknown[node], wt))
        .collect();
    for &(u, wu) in &w {
        for &(v, wv) in &w {
            m[u * nn + v] += 12.0 * g * wu * wv;
        }
        m[u * nn + n] -= 12.0 * g * wu;
        m[n * nn + u] -= 12.0 * g * wu;
    }
    m[n * nn + n] = 12.0 * (g + 0.5);
    let mut rhs = vec![couette.clone()];
    rhs[0].push(12.0 * 0.3);
    dense_solve(m, nn, &mut rhs).unwrap();
    let scale = rhs[0].iter().fold(0.0f64, |s, v| s.max(v.abs()));
    for u in 0..n {
        let d = (sol.p[pat.node[u]] - rhs[0][u]).abs();
        assert!(
            d < 1e-10 * scale,
            "node {u}: {} vs {}",
            sol.p[pat.node[u]],
            rhs[0][u]
        );
    }
    assert!((sol.port_pressures[0] - rhs[0][n]).abs() < 1e-10 * scale);
    // The orifice flow is the valve's flow at that port pressure.
    let q = 0.3 - 0.5 * sol.port_pressures[0];
    assert!((sol.orifice_flows[0] - q).abs() < 1e-10 * q.abs());
}

/// Mass conservation: in a full film the injected flow leaves through the pad's edges
/// (trailing minus leading edge flow plus both side flows), to round-off. Full and half
/// grids.
#[test]
fn injected_flow_leaves_the_film() {
    for half in [false, true] {
        let (s, a, b) = pad(half);
        let tc = 0.5 * (a + b);
        let inj = injection(&s, tc, 5.0, 0.1);
        let h = s.grid().sample_theta(&|t| 1.0 - 0.3 * (t - tc - 0.3).cos());
        let sol = s
            .solve_injected(
                &h,
                Cavitation::SwiftStieber,
                &Edges::ambient(),
                Some(&inj),
                None,
                &Default::default(),
            )
            .unwrap();
        assert!(sol.cavitated.iter().all(|c| !c), "test wants a full film");
        let g = s.grid();
        let out = integrate::trailing_edge_outflow(g, &h, &sol.p)
            - integrate::leading_edge_inflow(g, &h, &sol.p);
        let [lo, hi] = integrate::side_flow(g, &h, &sol.p, 1.0);
        let q = sol.orifice_flows[0];
        assert!(q > 0.1, "injection flows: {q}");
        let err = (out + lo + hi - q).abs() / q;
        assert!(
            err < 1e-9,
            "half {half}: out {} vs injected {q}",
            out + lo + hi
        );
    }
}

/// A dead-ended port (no valve flow, no valve conductance) with one orifice carries no
/// flow: the film is the passive film to round-off.
#[test]
fn dead_ended_orifice_is_passive() {
    let (s, a, b) = pad(true);
    let tc = 0.5 * (a + b);
    let inj = injection(&s, tc, 0.0, 0.0);
    let h = s.grid().sample_theta(&|t| 1.0 - 0.6 * (t - tc - 0.2).cos());
    let opts = Default::default();
    let e = Edges::ambient();
    let with = s
        .solve_injected(&h, Cavitation::SwiftStieber, &e, Some(&inj), None, &opts)
        .unwrap();
    let without = s
        .solve_with(&h, Cavitation::SwiftStieber, &e, None, &opts)
        .unwrap();
    let scale = without.p.iter().fold(0.0f64, |s, v| s.max(v.abs()));
    for (x, y) in with.p.iter().zip(&without.p) {
        assert!((x - y).abs() < 1e-11 * scale);
    }
    assert!(with.orifice_flows[0].abs() < 1e-11 * scale);
}

/// A cold injected solve on a fine grid with a large cavitated zone settles in a handful
/// of factorizations (started from the full film; from the passive coarse-grid set it
/// used to free one column per iteration and run out of iterations).
#[test]
fn cold_injected_solve_settles_on_a_fine_grid() {
    let (a, b) = (0.2, 0.2 + 80f64.to_radians());
    let t = Nodes::uniform(a, b, 241).unwrap();
    let grid = Grid::half(t, Nodes::uniform(0.0, 1.0, 51).unwrap(), false).unwrap();
    let s = Reynolds::new(grid, 4.0).unwrap();
    let tc = 0.5 * (a + b);
    let inj = injection(&s, tc, 0.5, 0.2);
    let h = s.grid().sample_theta(&|t| 1.0 - 0.7 * (t - tc - 0.2).cos());
    let sol = s
        .solve_injected(
            &h,
            Cavitation::SwiftStieber,
            &Edges::ambient(),
            Some(&inj),
            None,
            &Default::default(),
        )
        .unwrap();
    let cav = sol.cavitated.iter().filter(|c| **c).count();
    assert!(cav > 100, "test wants a cavitated zone, got {cav} nodes");
    eprintln!(
        "fine injected solve: {} + {} coarse factorizations",
        sol.factorizations, sol.coarse_factorizations
    );
    assert!(
        sol.settled && sol.factorizations <= 8,
        "{} factorizations",
        sol.factorizations
    );
}

/// The port response is the derivative of the film pressure with respect to a held port
/// pressure: a port with a huge valve conductance holds its pressure at `F / Y`, and the
/// film's change between two such pressures matches the response (full film, linear).
#[test]
fn port_response_is_the_derivative_in_port_pressure() {
    let (s, a, b) = pad(true);
    let tc = 0.5 * (a + b);
    let h = s.grid().sample_theta(&|t| 1.0 - 0.3 * (t - tc - 0.3).cos());
    let y = 1e9;
    let solve = |p0: f64| {
        let inj = injection(&s, tc, y * p0, y);
        s.solve_injected(
            &h,
            Cavitation::Gumbel,
            &Edges::ambient(),
            Some(&inj),
            None,
            &Default::default(),
        )
        .unwrap()
    };
    let (s1, s2) = (solve(1.0), solve(1.5));
    let held = injection(&s, tc, 0.0, 0.0);
    let base = s
        .solve_injected(
            &h,
            Cavitation::Gumbel,
            &Edges::ambient(),
            Some(&held),
            None,
            &Default::default(),
        )
        .unwrap();
    let r = &base.port_responses().unwrap()[0];
    let dp = s2.port_pressures[0] - s1.port_pressures[0];
    let scale = r.iter().fold(0.0f64, |s, v| s.max(v.abs()));
    for m in 0..r.len() {
        let fd = (s2.p[m] - s1.p[m]) / dp;
        assert!(
            (fd - r[m]).abs() < 1e-6 * scale,
            "node {m}: {fd} vs {}",
            r[m]
        );
    }
}
