//! The static solve's iterative refinement step (`LcpOptions::refine`): a film with a
//! deep pocket (100 C, face conductances 1e6 times the land's) fed through an orifice from
//! a port held at a pressure (port conductance 1e12 times the orifice's), as the recesses
//! of the multirecess bearing, has a force that is smooth at the scale of round-off. Before
//! the refinement the forward error of the solve put a noise of ~1e-9 of the force on it
//! (observed on the multirecess bearing), so that a difference quotient over 1e-9 C was
//! wrong by order one.
//!
//! Check: the difference quotient of the force over a displacement `d = 1e-9` (units of C)
//! equals the stiffness of Lund's perturbation solve. The exact difference quotient
//! differs from the derivative by `O(d)` relative (~1e-9); a noise of `1e-13` of the force
//! would contribute `1e-13 / d ~ 1e-4`: tolerance 1e-3. Observed: 7e-7 with the
//! refinement, 0.16 without it (the test fails then).

use reynolds_core::grid::{Grid, Nodes};
use reynolds_core::{integrate, Cavitation, Edges, Injection, LcpOptions, Orifice, Port, Reynolds};

const DEEP: f64 = 100.0;
const HOLD: f64 = 1e12;

fn pocket(t: f64, z: f64) -> f64 {
    if (0.6..1.4).contains(&t) && z < 0.5 {
        DEEP
    } else {
        0.0
    }
}

#[test]
fn deep_pocket_force_is_smooth_at_round_off() {
    let nt = 96;
    let theta: Vec<f64> = (0..nt)
        .map(|k| 2.0 * std::f64::consts::PI * k as f64 / nt as f64)
        .collect();
    let grid = Grid::half(
        Nodes::from_vec(theta).unwrap(),
        Nodes::uniform(0.0, 1.0, 16).unwrap(),
        true,
    )
    .unwrap();
    let solver = Reynolds::new(grid, 1.0).unwrap();
    let g = solver.grid();
    let film = |x: f64| g.sample(&|t, z| 1.0 - x * t.cos() - 0.2 * t.sin() + pocket(t, z));
    let x0 = 0.5;
    let e = Edges::ambient();
    // The pocket's footprint, area weights (its mean is the pocket pressure).
    let mut weights = Vec::new();
    for j in 0..g.nz() - 1 {
        for i in 0..g.nt() {
            if pocket(g.theta()[i], g.z()[j]) > 0.0 {
                weights.push((g.idx(i, j), g.area(i, j)));
            }
        }
    }
    let total: f64 = weights.iter().map(|w| w.1).sum();
    weights.iter_mut().for_each(|w| w.1 /= total);
    let (gc, port_pressure) = (1.0, 2.0);
    let inj = Injection {
        orifices: vec![Orifice {
            weights,
            conductance: gc,
            port: 0,
        }],
        ports: vec![Port {
            supply_flow: HOLD * gc * port_pressure,
            supply_conductance: HOLD * gc,
        }],
    };
    let solve = |x: f64, warm: Option<&[bool]>| {
        let o = LcpOptions {
            refine: true,
            ..LcpOptions::default()
        };
        let c = Cavitation::SwiftStieber;
        solver
            .solve_injected(&film(x), c, &e, Some(&inj), warm, &o)
            .unwrap()
    };
    let s0 = solve(x0, None);
    let dh = g.sample(&|t, _| -t.cos());
    let per = s0.perturb(&[&dh]).unwrap();
    let k = integrate::force(g, &per[0].displacement);
    let d = 1e-9;
    let s1 = solve(x0 + d, Some(s0.active_set()));
    assert_eq!(s0.active_set(), s1.active_set(), "the set must not move");
    let (f0, f1) = (s0.force(), s1.force());
    let knorm = k[0].hypot(k[1]);
    for c in 0..2 {
        let q = (f1[c] - f0[c]) / d;
        let err = (q - k[c]).abs() / knorm;
        println!(
            "component {c}: difference quotient {q:.9e}, perturbation {:.9e}, error {err:.2e}",
            k[c]
        );
        assert!(err < 1e-3, "component {c}: {q:e} vs {:e} ({err:.2e})", k[c]);
    }
}
