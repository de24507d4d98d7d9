//! Multirecess hybrid journal bearing (issue 12): recess closure, closed-form recessed pad,
//! grid convergence, coefficients against finite differences, supply off, bad input.

use bearing_geometry::multirecess::*;
use bearing_geometry::{GeometryError, GridSpec};
use reynolds_core::Cavitation;

fn assert_close(got: f64, want: f64, tol: f64, what: &str) {
    assert!(
        got.is_finite() && want.is_finite() && (got - want).abs() <= tol * want.abs().max(1e-300),
        "{what}: got {got:.9e}, want {want:.9e} (relative tolerance {tol:.1e}, off by {:.2e})",
        (got - want).abs() / want.abs()
    );
}

fn design(kind: RestrictorKind, beta: f64) -> Restrictor {
    Restrictor::Design {
        kind,
        pressure_ratio: beta,
    }
}

fn four(restrictor: Restrictor) -> MultirecessBearing {
    MultirecessBearing::four_recess_on_recess(60f64.to_radians(), 0.5, 5e-4, restrictor).unwrap()
}

fn op(speed_rad_s: f64, feed: Feed, bulk: Option<f64>) -> Operating {
    Operating {
        diameter_m: 0.1,
        length_m: 0.1,
        clearance_m: 1e-4,
        viscosity_pa_s: 0.02,
        speed_rad_s,
        feed,
        bulk_modulus_pa: bulk,
    }
}

const PS: f64 = 2.0e6;
/// "Exact" in this model: round-off amplified by the deep-film conductance ratio
/// (`DEEP_FILM^3 = 1e6`) and the held ports (`HOLD = 1e12`); observed up to 3e-10.
const EXACT: f64 = 1e-9;

fn supplied() -> Feed {
    Feed::Supplied { pressure_pa: PS }
}

/// At rest with the journal centred every recess is at beta P_s, for both restrictor kinds,
/// on the thesis layout and the between-recesses layout (exact: the design uses the same
/// discretized land conductance; tolerance round-off).
#[test]
fn centred_at_rest_recesses_at_design_ratio() {
    for kind in [RestrictorKind::Capillary, RestrictorKind::Orifice] {
        for first in [0.0, 45f64.to_radians()] {
            let mut b = four(design(kind, 0.4));
            b.first_center = first;
            let m = MultirecessModel::new(
                &b,
                &op(0.0, supplied(), None),
                &GridSpec::uniform(20, 10),
                Cavitation::SwiftStieber,
            )
            .unwrap();
            let s = m.at_position(0.0, 0.0).unwrap();
            for (k, p) in s.recess_pressures_pa.iter().enumerate() {
                assert_close(*p, 0.4 * PS, EXACT, &format!("{kind:?} recess {k}"));
            }
            let q: f64 = s.supply_flow_m3_per_s();
            let want = 4.0 * m.land_conductance_m3_per_s_pa() * 0.4 * PS;
            assert_close(q, want, 1e-9, "supply flow");
            println!(
                "{kind:?} first {first:.3}: P_r/P_s = {:?}, Q = {q:.4e}",
                s.recess_pressures_pa
                    .iter()
                    .map(|p| p / PS)
                    .collect::<Vec<_>>()
            );
        }
    }
}

fn model(b: &MultirecessBearing, o: &Operating, n: (usize, usize)) -> MultirecessModel {
    MultirecessModel::new(b, o, &GridSpec::uniform(n.0, n.1), Cavitation::SwiftStieber).unwrap()
}

/// Central differences of the nonlinear force (recesses re-balanced by the closure):
/// `-dF/dq` (N/m).
fn fd_stiffness(m: &MultirecessModel, x: f64, y: f64, d: f64) -> [[f64; 2]; 2] {
    let c = m.operating().clearance_m;
    let mut k = [[0.0; 2]; 2];
    for j in 0..2 {
        let (dx, dy) = if j == 0 { (d, 0.0) } else { (0.0, d) };
        let p = m.at_position(x + dx, y + dy).unwrap().force_n;
        let q = m.at_position(x - dx, y - dy).unwrap().force_n;
        for i in 0..2 {
            k[i][j] = -(p[i] - q[i]) / (2.0 * d * c);
        }
    }
    k
}

fn norm(k: &[[f64; 2]; 2]) -> f64 {
    k.iter().flatten().map(|v| v * v).sum::<f64>().sqrt()
}

fn matrix_close(got: &[[f64; 2]; 2], want: &[[f64; 2]; 2], tol: f64, what: &str) {
    let scale = norm(want);
    for i in 0..2 {
        for j in 0..2 {
            assert!(
                (got[i][j] - want[i][j]).abs() <= tol * scale,
                "{what}[{i}][{j}]: got {:.6e}, want {:.6e} (tolerance {tol:.1e} of the norm {scale:.3e})",
                got[i][j],
                want[i][j]
            );
        }
    }
}

/// The stiffness of [`MultirecessModel::coefficients`] at zero frequency equals the central
/// difference (step 1e-3 C) of the nonlinear force with the recesses re-balanced by the
/// closure, at rest and at speed, capillary and orifice. Tolerance 2e-6 of the matrix norm:
/// truncation O(d^2) and round-off of the closure (~1e-9 of the force, divided by 2d);
/// observed <= 1.6e-6.
#[test]
fn stiffness_equals_finite_differences() {
    for (speed, tol) in [(0.0, 2e-6), (300.0, 2e-6)] {
        for kind in [RestrictorKind::Capillary, RestrictorKind::Orifice] {
            let m = model(
                &four(design(kind, 0.5)),
                &op(speed, supplied(), None),
                (40, 20),
            );
            let (x, y) = (0.25, 0.1);
            let s = m.at_position(x, y).unwrap();
            let k = m.coefficients(&s, 0.0).unwrap().stiffness_n_per_m;
            let fd = fd_stiffness(&m, x, y, 1e-3);
            println!("speed {speed}, {kind:?}: K = {k:?}\n   FD = {fd:?}");
            matrix_close(&k, &fd, tol, &format!("K at speed {speed}, {kind:?}"));
        }
    }
}
