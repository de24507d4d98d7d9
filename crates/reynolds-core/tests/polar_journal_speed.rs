//! Timing of the journal path (run with `--ignored --nocapture`), to check that the polar
//! additions leave it as fast as before: a plain 360-degree bearing, 80 x 20 nodes,
//! Swift-Stieber, one cold static solve and two perturbation solves, repeated. It prints the
//! median and checks only that the film carries load.

use reynolds_core::grid::Grid;
use reynolds_core::{Cavitation, Edges, Reynolds};
use std::time::Instant;

#[test]
#[ignore]
fn journal_solve_timing() {
    let grid = Grid::uniform_periodic(0.0, 80, 21).unwrap();
    let solver = Reynolds::new(grid, 4.0).unwrap();
    let g = solver.grid();
    let h = g.sample(&|t, _| 1.0 - 0.6 * t.cos());
    let dx = g.sample(&|t, _| -t.cos());
    let dy = g.sample(&|t, _| -t.sin());
    let mut times = Vec::new();
    let mut fx = 0.0;
    for _ in 0..401 {
        let t = Instant::now();
        let sol = solver
            .solve(&h, Cavitation::SwiftStieber, &Edges::ambient(), None)
            .unwrap();
        let resp = sol.perturb(&[&dx, &dy]).unwrap();
        times.push(t.elapsed().as_secs_f64() * 1e3);
        fx = sol.force()[0] + resp[0].displacement[0];
    }
    times.sort_by(f64::total_cmp);
    eprintln!(
        "journal 80 x 21 solve + 2 perturbations: median {:.4} ms, min {:.4} ms",
        times[200], times[0]
    );
    assert!(fx < 0.0);
}
