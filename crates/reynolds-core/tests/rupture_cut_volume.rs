//! The solver's cut-control-volume rupture boundary (`LcpOptions::cut_volume_rupture`,
//! `solve/front.rs`; docs/rupture-boundary.md): its perturbation solves are the exact
//! derivatives of its discrete static force (boundary motion included), and the default path
//! is untouched by the option's existence.

use reynolds_core::grid::{Grid, Nodes};
use reynolds_core::{integrate, Cavitation, Edges, LcpOptions, Reynolds};

/// Step of the central differences of the static force.
const STEP: f64 = 1e-5;
/// Agreement of the perturbation stiffness with the central differences, relative to the
/// largest |K|: the differences' truncation error is about `STEP^2` (1e-10) and the Newton
/// tolerance (1e-12 of the largest pressure) divided by the step at most 1e-7 (measured: 4e-10
/// to 1.3e-9). A held-boundary perturbation misses the boundary motion by far more.
const K_TOL: f64 = 1e-7;

/// The loaded land of the two-groove bearing (280..440 deg), half grid, L/D 1.
fn solver(nt: usize, nz: usize) -> Reynolds {
    let theta = Nodes::uniform(280f64.to_radians(), 440f64.to_radians(), nt).unwrap();
    let grid = Grid::half(theta, Nodes::uniform(0.0, 1.0, nz).unwrap(), false).unwrap();
    Reynolds::new(grid, 1.0).unwrap()
}

fn opts() -> LcpOptions {
    LcpOptions {
        cut_volume_rupture: true,
        ..LcpOptions::default()
    }
}

fn force(s: &Reynolds, x: f64, y: f64) -> [f64; 2] {
    let h = s.grid().sample(&|t, _| 1.0 - x * t.cos() - y * t.sin());
    let sol = s
        .solve_with(
            &h,
            Cavitation::SwiftStieber,
            &Edges::ambient(),
            None,
            &opts(),
        )
        .unwrap();
    assert!(sol.uses_cut_volumes(), "fell back at ({x}, {y})");
    sol.force()
}

/// At two journal positions and two grids, `K = -dF/dq` from [`StaticSolution::perturb`]
/// matches central differences of the cut-volume force within [`K_TOL`] of the largest |K|.
#[test]
fn cut_volume_stiffness_is_the_derivative_of_its_force() {
    for (nt, nz) in [(41, 11), (81, 21)] {
        let s = solver(nt, nz);
        for (eps, att) in [(0.7, 40.0f64), (0.6, 50.0)] {
            let (x, y) = (eps * att.to_radians().cos(), eps * att.to_radians().sin());
            let g = s.grid();
            let h = g.sample(&|t, _| 1.0 - x * t.cos() - y * t.sin());
            let sol = s
                .solve_with(
                    &h,
                    Cavitation::SwiftStieber,
                    &Edges::ambient(),
                    None,
                    &opts(),
                )
                .unwrap();
            assert!(sol.uses_cut_volumes());
            let dx = g.sample(&|t, _| -t.cos());
            let dy = g.sample(&|t, _| -t.sin());
            let pert = sol.perturb(&[&dx, &dy]).unwrap();
            let mut k = [[0.0; 2]; 2];
            let mut kfd = [[0.0; 2]; 2];
            for c in 0..2 {
                let f = integrate::force(g, &pert[c].displacement);
                let (xp, yp, xm, ym) = if c == 0 {
                    (x + STEP, y, x - STEP, y)
                } else {
                    (x, y + STEP, x, y - STEP)
                };
                let (fp, fm) = (force(&s, xp, yp), force(&s, xm, ym));
                for i in 0..2 {
                    k[i][c] = -f[i];
                    kfd[i][c] = -(fp[i] - fm[i]) / (2.0 * STEP);
                }
            }
            let big = k.iter().flatten().fold(0.0f64, |a, b| a.max(b.abs()));
            let worst = (0..4)
                .map(|q| (k[q / 2][q % 2] - kfd[q / 2][q % 2]).abs() / big)
                .fold(0.0f64, f64::max);
            eprintln!(
                "{nt} x {nz}, eps {eps} att {att}: K {k:?}, differences {kfd:?}, worst {worst:.2e}"
            );
            assert!(
                worst < K_TOL,
                "K differs from the force's derivative by {worst:.2e}"
            );
        }
    }
}

/// Without the option a solve never uses cut volumes (the default path).
#[test]
fn default_solve_does_not_use_cut_volumes() {
    let s = solver(41, 11);
    let h = s.grid().sample(&|t, _| 1.0 - 0.5 * t.cos() - 0.4 * t.sin());
    let sol = s
        .solve(&h, Cavitation::SwiftStieber, &Edges::ambient(), None)
        .unwrap();
    assert!(!LcpOptions::default().cut_volume_rupture);
    assert!(!sol.uses_cut_volumes());
}

/// Cost of one static solve and its two perturbation solves on the loaded land (L/D 1,
/// eccentricity 0.7, attitude 40 deg) at 40 x 20 and 80 x 40 nodes per land (half grids),
/// cold start, default against the cut-volume option, alternating, with the factorizations
/// per solve. Printed (timing on a shared machine).
#[test]
#[ignore]
fn cost_per_static_solve() {
    let (x, y) = (
        0.7 * 40f64.to_radians().cos(),
        0.7 * 40f64.to_radians().sin(),
    );
    for (nt, nz) in [(41, 11), (81, 21)] {
        let s = solver(nt, nz);
        let g = s.grid();
        let h = g.sample(&|t, _| 1.0 - x * t.cos() - y * t.sin());
        let dx = g.sample(&|t, _| -t.cos());
        let dy = g.sample(&|t, _| -t.sin());
        let reps = 40;
        let mut ms = [0.0; 2];
        let mut facs = [0u64; 2];
        for _ in 0..reps {
            for (k, on) in [false, true].into_iter().enumerate() {
                let o = LcpOptions {
                    cut_volume_rupture: on,
                    ..LcpOptions::default()
                };
                let f0 = reynolds_core::factorizations_on_this_thread();
                let t0 = std::time::Instant::now();
                let sol = s
                    .solve_with(&h, Cavitation::SwiftStieber, &Edges::ambient(), None, &o)
                    .unwrap();
                let pert = sol.perturb(&[&dx, &dy]).unwrap();
                ms[k] += t0.elapsed().as_secs_f64() * 1e3 / reps as f64;
                facs[k] += reynolds_core::factorizations_on_this_thread() - f0;
                assert_eq!(sol.uses_cut_volumes(), on);
                assert_eq!(pert.len(), 2);
            }
        }
        eprintln!(
            "{nt} x {nz} (half grid): default {:.3} ms, {:.1} factorizations; cut volumes {:.3} ms, {:.1} factorizations",
            ms[0],
            facs[0] as f64 / reps as f64,
            ms[1],
            facs[1] as f64 / reps as f64
        );
    }
}
