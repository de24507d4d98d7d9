//! Timing of mass-conserving (JFO) points against Swift-Stieber ones (BENCHMARKS.md), not a
//! check: run with
//! `cargo test --release -p bearing-geometry --test jfo_bench -- --ignored --nocapture --test-threads 1`.

use bearing_geometry::{GridSpec, JournalBearing, Model};
use reynolds_core::grid::Grid;
use reynolds_core::jfo::{Jfo, JfoOptions, Supply};
use reynolds_core::{Cavitation, Edges, Reynolds};
use std::time::Instant;

fn bearing() -> JournalBearing {
    JournalBearing::grooved(0.5, 2, 20.0, 90.0, 0.0, 0.0, 0.5).unwrap()
}

/// Mean time (s) and factorizations per Sommerfeld point over S = 5 / 2^k, k = 0..7.
fn sommerfeld_points(m: &Model, reps: usize) -> (f64, f64) {
    let som: Vec<f64> = (0..8).map(|k| 5.0 * 0.5f64.powi(k)).collect();
    let mut fact = 0;
    let t0 = Instant::now();
    for _ in 0..reps {
        fact = 0;
        for &s in &som {
            fact += m
                .at_sommerfeld(s, &Default::default())
                .unwrap()
                .factorizations;
        }
    }
    (
        t0.elapsed().as_secs_f64() / (reps * som.len()) as f64,
        fact as f64 / som.len() as f64,
    )
}

#[test]
#[ignore]
fn bench_two_groove_point_40x20() {
    let grid = GridSpec::uniform(40, 20);
    let ss = Model::new(&bearing(), &grid, Cavitation::SwiftStieber).unwrap();
    let jfo = Model::new_mass_conserving(&bearing(), &grid).unwrap();
    let reps = 20;
    let (ts, fs) = sommerfeld_points(&ss, reps);
    let (tj, fj) = sommerfeld_points(&jfo, reps);
    println!(
        "Swift-Stieber point: {:.3} ms, {fs:.1} factorizations",
        1e3 * ts
    );
    println!(
        "JFO point:           {:.3} ms, {fj:.1} factorizations (LU and cold-start Cholesky)",
        1e3 * tj
    );
    // Per-position counts at the JFO equilibrium of S = 0.5: cold and warm.
    let p = jfo.at_sommerfeld(0.5, &Default::default()).unwrap();
    let cold = jfo.mass_conserving_solve(p.x, p.y, None).unwrap();
    let warm: Vec<Vec<bool>> = cold.iter().map(|s| s.cavitated_set().to_vec()).collect();
    let again = jfo
        .mass_conserving_solve(p.x + 1e-3, p.y, Some(&warm))
        .unwrap();
    for (k, (c, w)) in cold.iter().zip(&again).enumerate() {
        println!(
            "  land {k}: cold {} iterations ({} LU) + {} Cholesky of the cold start, warm (dx 1e-3) {} iterations ({} LU)",
            c.iterations, c.lu_factorizations, c.cold_start_factorizations, w.iterations, w.lu_factorizations
        );
    }
}

/// One land of 40 x 11 (half grid of 40 x 20): one LU of the JFO matrix against one
/// Cholesky of the Reynolds one.
#[test]
#[ignore]
fn bench_one_factorization() {
    let land = Grid::uniform_pad(100f64.to_radians(), 260f64.to_radians(), 40, 20).unwrap();
    let solver = Reynolds::new(land, 4.0).unwrap();
    let jfo = Jfo::new(&solver).unwrap();
    let h = solver.grid().sample(&|t, _| 1.0 - 0.5 * t.cos());
    let n = 2000;
    let t0 = Instant::now();
    for _ in 0..n {
        solver.factorize_film(&h).unwrap();
    }
    let tc = t0.elapsed().as_secs_f64() / n as f64;
    let ss = solver
        .solve(&h, Cavitation::SwiftStieber, &Edges::ambient(), None)
        .unwrap();
    let warm = ss.active_set().to_vec();
    let t0 = Instant::now();
    let mut it = (0, 0);
    for _ in 0..n {
        let s = jfo
            .solve(
                &h,
                None,
                &Edges::ambient(),
                &Supply::flooded(),
                Some(&warm),
                &JfoOptions::default(),
            )
            .unwrap();
        it = (s.iterations, s.lu_factorizations);
    }
    let tj = t0.elapsed().as_secs_f64() / n as f64;
    println!(
        "40 x 20 land: one Cholesky {:.4} ms; JFO solve from the Swift-Stieber set {:.4} ms ({} iterations, {} LU; {:.4} ms per iteration)",
        1e3 * tc,
        1e3 * tj,
        it.0,
        it.1,
        1e3 * tj / it.0 as f64
    );
}

/// A grid of the size of Woloszynski et al.'s (2015) anchor, 360,000 cells: one land of
/// 1200 x 300 nodes, journal at eps 0.6.
#[test]
#[ignore]
fn bench_large_grid() {
    let land = Grid::uniform_pad(100f64.to_radians(), 260f64.to_radians(), 1200, 300).unwrap();
    let solver = Reynolds::new(land, 4.0).unwrap();
    let t0 = Instant::now();
    let jfo = Jfo::new(&solver).unwrap();
    let ts = t0.elapsed().as_secs_f64();
    let h = solver
        .grid()
        .sample(&|t, _| 1.0 - 0.6 * (t - 200f64.to_radians()).cos());
    let t0 = Instant::now();
    let s = jfo
        .solve(
            &h,
            None,
            &Edges::ambient(),
            &Supply::flooded(),
            None,
            &JfoOptions::default(),
        )
        .unwrap();
    let t = t0.elapsed().as_secs_f64();
    println!(
        "1200 x 300 land: symbolic LU {:.2} s, solve {:.2} s ({} iterations, {} LU, + {} Cholesky cold start), imbalance {:.1e}",
        ts,
        t,
        s.iterations,
        s.lu_factorizations,
        s.cold_start_factorizations,
        s.mass_balance().relative_imbalance()
    );
    // The same size with a reformation front inside (the long-bearing film of
    // reynolds-core's tests, L/D 1: a supply line at pi, pressure 1): sparse LU iterations.
    let land =
        Grid::uniform_pad(std::f64::consts::PI, 3.0 * std::f64::consts::PI, 1200, 300).unwrap();
    let solver = Reynolds::new(land, 1.0).unwrap();
    let jfo = Jfo::new(&solver).unwrap();
    let h = solver
        .grid()
        .sample(&|t, _| 1.0 - 0.5 * t.cos() - 0.2 * t.sin());
    let edges = Edges {
        z_low: 0.0,
        z_high: 0.0,
        leading: 1.0,
        trailing: 1.0,
    };
    let t0 = Instant::now();
    let s = jfo
        .solve(
            &h,
            None,
            &edges,
            &Supply::flooded(),
            None,
            &JfoOptions::default(),
        )
        .unwrap();
    let t = t0.elapsed().as_secs_f64();
    println!(
        "1200 x 300 supply-line film: solve {:.2} s ({} iterations, {} LU, + {} Cholesky cold start), imbalance {:.1e}",
        t,
        s.iterations,
        s.lu_factorizations,
        s.cold_start_factorizations,
        s.mass_balance().relative_imbalance()
    );
}
