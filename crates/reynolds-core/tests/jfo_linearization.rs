//! The linearization of the mass-conserving (JFO) solver against central finite differences
//! of its nonlinear forces, in displacement and velocity. No published JFO coefficients
//! exist, so this is the validation of the coefficients: the linear responses (the pressure
//! in the full film, the film fraction in the cavity, on the LU of the converged partition)
//! must be the exact derivative of the discrete nonlinear forces.
//!
//! The film: a finite bearing (L/D = 1) with one flooded axial supply line at pi, at pressure
//! 1 (solver units), the film running once around from it back to it, the journal at
//! (0.5, 0.2): a cavity with a rupture front after the smallest film and a reformation front
//! before the supply, both inside the domain. Forces as functions of the journal position
//! `(x, y)` and velocity `(x', y')` (`h = 1 - x cos - y sin`, `dh/dtau = -x' cos - y' sin`);
//! `K_ij = -dF_i/dq_j`, `B_ij = -dF_i/dq'_j`. A third film, a land whose cavity runs into
//! its trailing edge, exercises the block-triangular factorization; a periodic film fed
//! through its ends, the upwind flux across the seam. The film fractions'
//! responses are checked against central differences as well.

use reynolds_core::grid::{Field, Grid, Nodes};
use reynolds_core::jfo::{Jfo, JfoOptions, JfoSolution, Supply};
use reynolds_core::{integrate, Edges, Reynolds};
use std::f64::consts::PI;

/// Central-difference step (units of C, or of C Omega for velocities).
const STEP: f64 = 1e-6;
/// Linearized against central differences, relative to the largest coefficient: the
/// difference quotient's truncation error is O(STEP^2) and its round-off about
/// 1e-15 |F| / STEP ~ 1e-9 |F|; the partition must not change within +-STEP (checked).
const COEFF_TOL: f64 = 1e-6;
/// Mass balance, relative (the figure).
const MASS_TOL: f64 = 1e-8;

struct Case {
    jfo: Jfo,
    edges: Edges,
}

/// Which film.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Film {
    /// The film of the module docs.
    SupplyLine,
    /// A 160-degree land from 280 to 80 deg with ambient edges whose cavity runs into its
    /// trailing edge (no reformation inside: the partition's matrix is block triangular,
    /// factored by Cholesky and a cavity sweep).
    Land,
    /// A periodic 360-degree film fed through both ends at pressure 0.5 (end plenums), with a
    /// cavity between the ends that re-forms: the upwind Couette flux crosses the seam.
    Periodic,
}

fn case(nt: usize, nz: usize, half: bool, film: Film) -> Case {
    let theta = match film {
        Film::SupplyLine => Nodes::uniform(PI, 3.0 * PI, nt).unwrap(),
        Film::Land => Nodes::uniform(280f64.to_radians(), 440f64.to_radians(), nt).unwrap(),
        Film::Periodic => {
            Nodes::from_vec((0..nt).map(|k| 2.0 * PI * k as f64 / nt as f64).collect()).unwrap()
        }
    };
    let periodic = film == Film::Periodic;
    let grid = if half {
        Grid::half(theta, Nodes::uniform(0.0, 1.0, nz).unwrap(), periodic).unwrap()
    } else if periodic {
        Grid::periodic(theta, Nodes::uniform(-1.0, 1.0, nz).unwrap()).unwrap()
    } else {
        Grid::pad(theta, Nodes::uniform(-1.0, 1.0, nz).unwrap()).unwrap()
    };
    let solver = Reynolds::new(grid, 1.0).unwrap();
    let edges = match film {
        Film::SupplyLine => Edges {
            z_low: 0.0,
            z_high: 0.0,
            leading: 1.0,
            trailing: 1.0,
        },
        Film::Land => Edges::ambient(),
        Film::Periodic => Edges {
            z_low: 0.5,
            z_high: 0.5,
            leading: 0.0,
            trailing: 0.0,
        },
    };
    Case {
        jfo: Jfo::new(&solver).unwrap(),
        edges,
    }
}

impl Case {
    fn solve(&self, q: [f64; 4], warm: Option<&[bool]>) -> JfoSolution {
        let g = self.jfo.grid();
        let h = g.sample_theta(&|t| 1.0 - q[0] * t.cos() - q[1] * t.sin());
        let hdot = g.sample_theta(&|t| -q[2] * t.cos() - q[3] * t.sin());
        let moving = q[2] != 0.0 || q[3] != 0.0;
        self.jfo
            .solve(
                &h,
                moving.then_some(&hdot),
                &self.edges,
                &Supply::flooded(),
                warm,
                &JfoOptions::default(),
            )
            .unwrap()
    }
}

fn derivatives(g: &Grid) -> [Field; 2] {
    [g.sample_theta(&|t| -t.cos()), g.sample_theta(&|t| -t.sin())]
}

fn check(nt: usize, nz: usize, half: bool, film: Film) {
    let c = case(nt, nz, half, film);
    let q0 = [0.5, 0.2, 0.0, 0.0];
    let base = c.solve(q0, None);
    let mb = base.mass_balance();
    println!(
        "{nt} x {nz} (half {half}): iterations {} (+{} Cholesky of the cold start), cavitated {} of {}, imbalance {:.2e}, inflow {:.6}, outflow {:.6}, side {:.6?}",
        base.iterations,
        base.cold_start_factorizations,
        base.cavitated_set().iter().filter(|&&b| b).count(),
        base.cavitated_set().len(),
        mb.relative_imbalance(),
        mb.inflow,
        mb.outflow,
        mb.side
    );
    assert!(mb.relative_imbalance().abs() < MASS_TOL);
    // The cavity must hold both fronts inside the domain: liquid shares below one, and full
    // film before the supply line.
    let g = base.grid();
    let mid = if g.is_half() { 0 } else { g.nz() / 2 };
    let row: Vec<bool> = (0..nt).map(|i| base.theta[g.idx(i, mid)] < 1.0).collect();
    let first = row.iter().position(|&b| b).expect("a cavity");
    let last = row.iter().rposition(|&b| b).unwrap();
    match film {
        Film::SupplyLine | Film::Periodic => {
            assert!(first > 0 && last + 5 < nt, "cavity from {first} to {last}");
            assert!(base.factored_by_lu());
        }
        Film::Land => {
            assert!(first > 0 && last + 2 == nt, "cavity from {first} to {last}");
            assert!(!base.factored_by_lu());
        }
    }
    let dh = derivatives(g);
    let pert = base.perturb(&[&dh[0], &dh[1]]).unwrap();
    let mut k_lin = [[0.0; 2]; 2];
    let mut b_lin = [[0.0; 2]; 2];
    for (j, pj) in pert.iter().enumerate() {
        let fd = integrate::force(g, &pj.displacement);
        let fv = integrate::force(g, &pj.velocity);
        for i in 0..2 {
            k_lin[i][j] = -fd[i];
            b_lin[i][j] = -fv[i];
        }
    }
    let mut k_fd = [[0.0; 2]; 2];
    let mut theta_err = 0.0f64;
    let mut theta_scale = 0.0f64;
    let mut b_fd = [[0.0; 2]; 2];
    for j in 0..4 {
        let mut qp = q0;
        let mut qm = q0;
        qp[j] += STEP;
        qm[j] -= STEP;
        let sp = c.solve(qp, Some(base.cavitated_set()));
        let sm = c.solve(qm, Some(base.cavitated_set()));
        assert_eq!(
            sp.cavitated_set(),
            base.cavitated_set(),
            "partition moved at +step {j}"
        );
        assert_eq!(
            sm.cavitated_set(),
            base.cavitated_set(),
            "partition moved at -step {j}"
        );
        let (fp, fm) = (sp.force(), sm.force());
        // The cavity's film fractions too (they carry no force where no film re-forms).
        let lin = if j < 2 {
            &pert[j].displacement_theta
        } else {
            &pert[j - 2].velocity_theta
        };
        for (m, l) in lin.iter().enumerate() {
            let d = (sp.theta[m] - sm.theta[m]) / (2.0 * STEP);
            theta_err = theta_err.max((d - l).abs());
            theta_scale = theta_scale.max(d.abs());
        }
        for i in 0..2 {
            let d = -(fp[i] - fm[i]) / (2.0 * STEP);
            if j < 2 {
                k_fd[i][j] = d;
            } else {
                b_fd[i][j - 2] = d;
            }
        }
    }
    println!("  film fractions: max |linear - fd| {theta_err:.1e} of {theta_scale:.3}");
    assert!(theta_scale > 0.0 && theta_err < COEFF_TOL * theta_scale);
    let scale_k = k_lin.iter().flatten().fold(0.0f64, |s, v| s.max(v.abs()));
    let scale_b = b_lin.iter().flatten().fold(0.0f64, |s, v| s.max(v.abs()));
    for i in 0..2 {
        for j in 0..2 {
            let name = ["x", "y"];
            let (ek, eb) = (
                (k_lin[i][j] - k_fd[i][j]).abs() / scale_k,
                (b_lin[i][j] - b_fd[i][j]).abs() / scale_b,
            );
            println!(
                "  K{}{}: linear {:.9} fd {:.9} ({ek:.1e})   B{}{}: linear {:.9} fd {:.9} ({eb:.1e})",
                name[i], name[j], k_lin[i][j], k_fd[i][j], name[i], name[j], b_lin[i][j], b_fd[i][j]
            );
            assert!(ek < COEFF_TOL, "K{i}{j}: {} vs {}", k_lin[i][j], k_fd[i][j]);
            assert!(eb < COEFF_TOL, "B{i}{j}: {} vs {}", b_lin[i][j], b_fd[i][j]);
        }
    }
}

#[test]
fn jfo_coefficients_equal_central_differences_full_grid() {
    check(73, 11, false, Film::SupplyLine);
}

#[test]
fn jfo_coefficients_equal_central_differences_half_grid() {
    check(97, 8, true, Film::SupplyLine);
}

#[test]
fn jfo_coefficients_equal_central_differences_cavity_into_the_groove() {
    check(61, 9, true, Film::Land);
}

#[test]
fn jfo_coefficients_equal_central_differences_periodic() {
    check(72, 11, false, Film::Periodic);
    check(90, 7, true, Film::Periodic);
}
