//! Active-set steps solved on an earlier factorization (`LcpOptions::max_set_update`, the
//! capacitance correction of solve/update.rs) equal the refactored solves to round-off:
//! static pressures, port pressures and orifice flows, Lund's perturbation solves and the
//! port responses, with and without injection, and `Reynolds::resolve_injected` (the same
//! film at other port pressures, from the previous solution's factorization).
//!
//! Exact algebra (the correction solves the same linear systems), so the tolerance is
//! round-off: 1e-10 of each field's largest value (observed below 1e-12).

use reynolds_core::grid::Grid;
use reynolds_core::{
    Cavitation, Edges, Injection, LcpOptions, Orifice, Port, Reynolds, StaticSolution,
    DEFAULT_SET_UPDATE,
};

const TOL: f64 = 1e-10;

fn refactored() -> LcpOptions {
    LcpOptions {
        max_set_update: 0,
        ..LcpOptions::default()
    }
}

fn corrected() -> LcpOptions {
    LcpOptions {
        max_set_update: DEFAULT_SET_UPDATE,
        ..LcpOptions::default()
    }
}

fn assert_fields_close(a: &[f64], b: &[f64], what: &str) {
    let scale = a.iter().fold(0.0f64, |s, v| s.max(v.abs())).max(1e-300);
    let diff = a
        .iter()
        .zip(b)
        .fold(0.0f64, |s, (x, y)| s.max((x - y).abs()));
    println!(
        "{what}: largest difference {:.2e} of {scale:.3e}",
        diff / scale
    );
    assert!(
        diff <= TOL * scale,
        "{what}: differ by {:.2e}",
        diff / scale
    );
}

/// Static pressures, ports, flows, perturbations and port responses of two solutions.
fn assert_same(a: &StaticSolution, b: &StaticSolution, solver: &Reynolds) {
    assert_eq!(a.cavitated, b.cavitated, "cavitated sets");
    assert_fields_close(&a.p, &b.p, "static pressure");
    assert_fields_close(&a.port_pressures, &b.port_pressures, "port pressures");
    assert_fields_close(&a.orifice_flows, &b.orifice_flows, "orifice flows");
    let g = solver.grid();
    let dx = g.sample(&|t, _| -t.cos());
    let dy = g.sample(&|t, _| -t.sin());
    let (pa, pb) = (
        a.perturb(&[&dx, &dy]).unwrap(),
        b.perturb(&[&dx, &dy]).unwrap(),
    );
    for (k, (x, y)) in pa.iter().zip(&pb).enumerate() {
        assert_fields_close(
            &x.displacement,
            &y.displacement,
            &format!("displacement {k}"),
        );
        assert_fields_close(&x.velocity, &y.velocity, &format!("velocity {k}"));
    }
    let (ra, rb) = (a.port_responses().unwrap(), b.port_responses().unwrap());
    assert_eq!(ra.len(), rb.len());
    for (k, (x, y)) in ra.iter().zip(&rb).enumerate() {
        assert_fields_close(x, y, &format!("port response {k}"));
    }
}

fn solver() -> Reynolds {
    Reynolds::new(Grid::uniform_periodic(0.0, 72, 21).unwrap(), 1.0).unwrap()
}

/// Two orifices at 90 and 200 degrees on the mid-plane, one port each: one held near a
/// pressure (a large valve conductance), one fed by a valve of moderate conductance.
fn injection(solver: &Reynolds, p_held: f64) -> Injection {
    let mut orifices = Vec::new();
    for (k, deg) in [90.0f64, 200.0].into_iter().enumerate() {
        let w = solver
            .orifice_footprint(deg.to_radians(), 0.0, 0.15, 0.2)
            .unwrap();
        orifices.push(Orifice {
            weights: w,
            conductance: 0.5,
            port: k,
        });
    }
    Injection {
        orifices,
        ports: vec![
            Port {
                supply_flow: 1e6 * p_held,
                supply_conductance: 1e6,
            },
            Port {
                supply_flow: 0.8,
                supply_conductance: 0.3,
            },
        ],
    }
}

#[test]
fn warm_steps_on_a_corrected_factorization_equal_refactored_ones() {
    let s = solver();
    let e = Edges::ambient();
    let film = |eps: f64, att: f64| s.grid().sample(&|t, _| 1.0 - eps * (t - att).cos());
    for inj in [None, Some(injection(&s, 1.5))] {
        let inj = inj.as_ref();
        let o = corrected();
        let c = Cavitation::SwiftStieber;
        let near = s
            .solve_injected(&film(0.6, 0.0), c, &e, inj, None, &o)
            .unwrap();
        let h = film(0.62, 0.05);
        let warm = Some(near.active_set());
        let upd = s.solve_injected(&h, c, &e, inj, warm, &o).unwrap();
        let re = s
            .solve_injected(&h, c, &e, inj, warm, &refactored())
            .unwrap();
        println!(
            "injection {}: corrected {} factorizations + {} set updates, refactored {} + {}",
            inj.is_some(),
            upd.factorizations,
            upd.set_updates,
            re.factorizations,
            re.set_updates
        );
        assert!(upd.set_updates >= 1, "the correction was not exercised");
        assert!(upd.factorizations < re.factorizations);
        assert_eq!(re.set_updates, 0);
        assert_same(&upd, &re, &s);
    }
}

#[test]
fn resolve_at_other_port_pressures_equals_a_new_solve() {
    let s = solver();
    let e = Edges::ambient();
    let h = s.grid().sample(&|t, _| 1.0 - 0.7 * t.cos());
    let c = Cavitation::SwiftStieber;
    let o = corrected();
    let first = s
        .solve_injected(&h, c, &e, Some(&injection(&s, 1.5)), None, &o)
        .unwrap();
    // Another held pressure moves the rupture boundary by a few nodes.
    let inj = injection(&s, 2.5);
    let warm = Some(first.active_set());
    let again = s
        .resolve_injected(&first, &e, Some(&inj), warm, &o)
        .unwrap();
    let fresh = s
        .solve_injected(&h, c, &e, Some(&inj), warm, &refactored())
        .unwrap();
    println!(
        "resolve: {} factorizations + {} set updates; new solve {} + {}",
        again.factorizations, again.set_updates, fresh.factorizations, fresh.set_updates
    );
    assert!(again.factorizations < fresh.factorizations);
    assert_same(&again, &fresh, &s);
    // Another solver's solution is refused.
    let other = solver();
    assert!(other
        .resolve_injected(&first, &e, Some(&inj), warm, &o)
        .is_err());
}
