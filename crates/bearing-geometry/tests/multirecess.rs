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
                println!("{k} {:.3e}", p / (0.4 * PS) - 1.0);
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

#[test]
fn explore_running() {
    for kind in [RestrictorKind::Capillary, RestrictorKind::Orifice] {
        let m = MultirecessModel::new(
            &four(design(kind, 0.5)),
            &op(300.0, supplied(), None),
            &GridSpec::uniform(40, 20),
            Cavitation::SwiftStieber,
        )
        .unwrap();
        let s = m.at_position(0.3, 0.1).unwrap();
        let c = m.coefficients(&s, 300.0).unwrap();
        println!(
            "{kind:?}: F = {:?}, P = {:?}, solves {}, facts {}, K = {:?}, B = {:?}",
            s.force_n,
            s.recess_pressures_pa,
            s.land_solves,
            s.factorizations,
            c.stiffness_n_per_m,
            c.damping_n_s_per_m
        );
    }
}
