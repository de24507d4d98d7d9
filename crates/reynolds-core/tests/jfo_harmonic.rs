//! The frequency-dependent linearization of the mass-conserving (JFO) film
//! (`JfoSolution::harmonic`, the cavity's storage included) against time-stepped nonlinear
//! solutions (`Jfo::step`, trapezoidal rule) of a small harmonic motion of the journal.
//!
//! The film is the one of `jfo_linearization.rs`: L/D 1, one flooded supply line at pi at
//! pressure 1, the journal at (0.5, 0.2), with a rupture and a reformation front inside the
//! domain. The journal moves along x, `x = 0.5 + a sin(w tau)`, from the steady state. After
//! four periods the cavity's start-up transient has left the film (the liquid crosses it at
//! half the surface speed in about 2 time units). The first Fourier coefficient of the force
//! over the last period is compared with the linear prediction `Re(F^ e^{j w tau})`,
//! `F^ = -j a F_1` with `F_1` the force of the unit complex response.

use reynolds_core::grid::{Grid, Nodes};
use reynolds_core::jfo::{Jfo, JfoOptions, Supply};
use reynolds_core::{integrate, Edges, Reynolds};
use std::f64::consts::PI;

/// Amplitude of the motion (units of C): small enough that the partition does not change
/// (checked) and the nonlinearity (relative O(a)) stays below the tolerance.
const AMPLITUDE: f64 = 1e-5;
/// Steps per period and periods.
const STEPS: usize = 400;
const PERIODS: usize = 4;
/// Time-stepped against linear complex force amplitude, relative to its modulus (measured
/// 4e-6 to 2.1e-5). The trapezoidal rule's phase error is about `(w dtau)^2 / 12`, 2e-5 at
/// w = 2 with 400 steps; the residual start-up transient and the O(a) nonlinearity add less.
const TOL: f64 = 1e-4;
/// The storage must matter here, or the test would not tell the harmonic linearization from
/// the quasi-static one: the quasi-static amplitude differs from the linear one by more than
/// this, relative (measured 6.5e-3 to 2.1e-2).
const STORAGE_MIN: f64 = 3e-3;

fn setup() -> (Jfo, Edges) {
    let grid = Grid::half(
        Nodes::uniform(PI, 3.0 * PI, 61).unwrap(),
        Nodes::uniform(0.0, 1.0, 6).unwrap(),
        false,
    )
    .unwrap();
    let solver = Reynolds::new(grid, 1.0).unwrap();
    let edges = Edges {
        z_low: 0.0,
        z_high: 0.0,
        leading: 1.0,
        trailing: 1.0,
    };
    (Jfo::new(&solver).unwrap(), edges)
}

#[test]
fn harmonic_linearization_matches_time_stepped_film() {
    let (jfo, edges) = setup();
    let g = jfo.grid().clone();
    let film = |x: f64| g.sample_theta(&|t| 1.0 - x * t.cos() - 0.2 * t.sin());
    let opts = JfoOptions::default();
    let base = jfo
        .solve(&film(0.5), None, &edges, &Supply::flooded(), None, &opts)
        .unwrap();
    assert!(base.factored_by_lu(), "a reformation front inside the film");
    let f0 = base.force();
    let dhx = g.sample_theta(&|t| -t.cos());
    let qs = base.perturb(&[&dhx]).unwrap();
    for omega in [0.5, 1.0, 2.0] {
        let lin = base.harmonic(&[&dhx], omega).unwrap();
        let f1 = integrate::force(
            &g,
            &lin[0].pressure.iter().map(|c| c.re).collect::<Vec<_>>(),
        );
        let f1i = integrate::force(
            &g,
            &lin[0].pressure.iter().map(|c| c.im).collect::<Vec<_>>(),
        );
        // Quasi-static prediction (no storage): F_1 = F(dp/dx) + j w F(dp/dx').
        let qd = integrate::force(&g, &qs[0].displacement);
        let qv = integrate::force(&g, &qs[0].velocity);
        let period = 2.0 * PI / omega;
        let dtau = period / STEPS as f64;
        let mut state = base.clone();
        let mut acc = [[0.0f64; 2]; 2]; // [component][re, im] of (2/T) sum (F - F0) e^{-j w tau} dtau
        for k in 1..=STEPS * PERIODS {
            let tau = k as f64 * dtau;
            let x = 0.5 + AMPLITUDE * (omega * tau).sin();
            state = jfo.step(&state, &film(x), dtau, &opts).unwrap();
            assert_eq!(
                state.cavitated_set(),
                base.cavitated_set(),
                "partition moved at step {k}"
            );
            if k > STEPS * (PERIODS - 1) {
                let f = state.force();
                for i in 0..2 {
                    let d = f[i] - f0[i];
                    acc[i][0] += 2.0 / period * d * (omega * tau).cos() * dtau;
                    acc[i][1] -= 2.0 / period * d * (omega * tau).sin() * dtau;
                }
            }
        }
        for i in 0..2 {
            // Linear: F^ = -j a (f1 + j f1i) = a (f1i - j f1).
            let (lr, li) = (AMPLITUDE * f1i[i], -AMPLITUDE * f1[i]);
            // Quasi-static: -j a (qd + j w qv) = a (w qv - j qd).
            let (qr, qi) = (AMPLITUDE * omega * qv[i], -AMPLITUDE * qd[i]);
            let (tr, ti) = (acc[i][0], acc[i][1]);
            let modulus = lr.hypot(li);
            let err = (tr - lr).hypot(ti - li) / modulus;
            let storage = (qr - lr).hypot(qi - li) / modulus;
            println!(
                "w {omega}, F{}: stepped ({:.6e}, {:.6e}) linear ({:.6e}, {:.6e}) quasi-static ({:.6e}, {:.6e}); |stepped - linear| {err:.1e}, |quasi-static - linear| {storage:.1e}",
                ["x", "y"][i], tr, ti, lr, li, qr, qi
            );
            assert!(err < TOL, "w {omega}, F{i}: {err:.2e}");
            assert!(
                storage > STORAGE_MIN,
                "w {omega}, F{i}: storage effect {storage:.2e}"
            );
        }
    }
}
