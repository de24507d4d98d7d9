//! Timing of a mass-conserving (JFO) tilting-pad point against the Swift-Stieber one
//! (BENCHMARKS.md, "JFO tilting-pad point"), not a check: run with
//! `cargo test --release -p bearing-geometry --test jfo_tilting_bench -- --ignored --nocapture --test-threads 1`.
//!
//! The bearing of configs/tpjb_5pad_lbp.toml (5 pads LBP, 60 deg, preload 0.25, rigid
//! pivots, L/D 0.5), 30 x 30 nodes per pad, tolerance 1e-7, S = 2, 1, 0.5, 0.2 (as the
//! Swift-Stieber bench point of `bearing-tables bench`). A point: the equilibrium and the
//! reduced coefficients at the frequency ratios 0.5, 1, 2 (for JFO: the pads' films at the
//! equilibrium and one harmonic film impedance per frequency).

use bearing_geometry::{GridSpec, NewtonOptions, Pivot, TiltingPadBearing, TiltingPadModel};
use reynolds_core::Cavitation;
use std::time::Instant;

const SOMMERFELD: [f64; 4] = [2.0, 1.0, 0.5, 0.2];
const FREQUENCY: [f64; 3] = [0.5, 1.0, 2.0];

/// Mean time (s) per point (with the coefficients, or the equilibrium alone) and the
/// equilibrium's factorizations per point.
fn points(m: &TiltingPadModel, reps: usize, coefficients: bool) -> (f64, f64) {
    let o = NewtonOptions {
        tolerance: 1e-7,
        max_iterations: 100,
        ..NewtonOptions::default()
    };
    let mut fact = 0;
    let t0 = Instant::now();
    for _ in 0..reps {
        fact = 0;
        for &s in &SOMMERFELD {
            let sol = m.at_sommerfeld(s, &o).unwrap();
            fact += sol.factorizations;
            if !coefficients {
                continue;
            }
            if m.is_mass_conserving() {
                let films = m.mass_conserving_films(&sol).unwrap();
                for &w in &FREQUENCY {
                    let h = m.mass_conserving_harmonic(&sol, &films, w).unwrap();
                    std::hint::black_box(h.reduced(w));
                }
            } else {
                for &w in &FREQUENCY {
                    std::hint::black_box(sol.reduced(w));
                }
            }
        }
    }
    let n = (reps * SOMMERFELD.len()) as f64;
    (
        t0.elapsed().as_secs_f64() / n,
        fact as f64 / SOMMERFELD.len() as f64,
    )
}

#[test]
#[ignore]
fn bench_five_pad_point() {
    let b = TiltingPadBearing::equal_pads(0.5, 5, 60.0, 0.5, 0.25, 36.0, Pivot::Rigid, 0.0, 0.0)
        .unwrap();
    let g = GridSpec::uniform(30, 30);
    let ss = TiltingPadModel::new(&b, &g, Cavitation::SwiftStieber).unwrap();
    let jf = TiltingPadModel::new_mass_conserving(&b, &g).unwrap();
    let reps = 10;
    // Alternate to share the machine's load between the two.
    let mut t = [[0.0; 2]; 2];
    let mut f = [0.0; 2];
    for _ in 0..3 {
        for (k, m) in [&ss, &jf].into_iter().enumerate() {
            for (c, coefficients) in [true, false].into_iter().enumerate() {
                let (dt, fk) = points(m, reps, coefficients);
                t[k][c] += dt / 3.0;
                f[k] = fk;
            }
        }
    }
    for (k, name) in ["Swift-Stieber", "JFO"].into_iter().enumerate() {
        println!(
            "{name:>13} point: {:.2} ms ({:.2} ms equilibrium alone), {:.1} equilibrium factorizations",
            1e3 * t[k][0],
            1e3 * t[k][1],
            f[k]
        );
    }
    println!(
        "JFO / Swift-Stieber: x {:.2} per point, x {:.2} equilibrium alone",
        t[1][0] / t[0][0],
        t[1][1] / t[0][1]
    );
}
