//! Closed injection equals the passive bearing, the port flows balance the valves, and
//! both hold on a fixed-geometry (locked-pad) bearing.

use super::*;

/// Injection closed: zero-lapped valves (no leakage), no load-pressure flow, stiff lines.
/// Each port is a dead end, so no oil flows through any orifice, statically or dynamically,
/// and the bearing is the passive one — equilibrium and coefficients at any gains-zero
/// frequency — to solver tolerance.
#[test]
fn closed_injection_equals_the_passive_bearing() {
    let mut b = rig(Mode::Hybrid, 5.0e6);
    for l in &mut b.active.as_mut().unwrap().valves {
        l.valve = ServoValve::new(4.0e-5, 2.0 * PI * 150.0, 0.7, 0.0, Lap::ZeroLapped).unwrap();
    }
    let (_, sol) = solve(&b, 1.0);
    let (_, passive) = solve(&rig(Mode::Passive, 5.0e6), 1.0);
    assert!(sol.ports.is_some() && passive.ports.is_none());
    let flows = &sol.ports.as_ref().unwrap().flows;
    assert!(
        flows.iter().all(|q| q.abs() < 1e-9),
        "orifice flows {flows:?}"
    );
    assert!(rel(sol.x, passive.x) < 1e-7 && (sol.y - passive.y).abs() < 1e-7);
    let w = sol.load();
    for f in [0.5, 1.0, 3.0] {
        let t = terms(&b, &sol, f);
        let (a, sat) = t.coefficients(Gains {
            p_v_per_m: 0.0,
            d_v_s_per_m: 0.0,
        });
        assert!(!sat);
        let p = passive.reduced(f);
        for i in 0..2 {
            for j in 0..2 {
                assert!(
                    (a.k[i][j] - p.k[i][j]).abs() < 1e-6 * w * 2.0,
                    "k{i}{j} at {f}"
                );
                assert!(
                    (a.b[i][j] - p.b[i][j]).abs() < 1e-6 * w * 2.0,
                    "c{i}{j} at {f}"
                );
            }
        }
    }
}

/// Mass conservation at every port: the flow that enters the film through a pad's orifice
/// is the valve's static flow at the port pressure, `c_l (P_s - 2 P)`, and the flow that
/// enters the films leaves them (checked per pad in reynolds-core); here to 1e-9 of the
/// largest flow.
#[test]
fn port_flows_balance_the_valve() {
    let b = rig(Mode::Hybrid, 5.0e6);
    let (_, sol) = solve(&b, 1.0);
    let ph = physical();
    let pu = ph.viscosity_pa_s * ph.speed_rad_s * ph.radius_m.powi(2) / ph.clearance_m.powi(2);
    let qu = ph.speed_rad_s * ph.radius_m * ph.clearance_m * ph.length_m / 2.0;
    let pl = sol.ports.as_ref().unwrap();
    let big = pl.flows.iter().fold(0.0f64, |s, q| s.max(q.abs()));
    for k in 0..4 {
        let p = pl.pressures[k] * pu;
        let valve = 1.0e-12 * (5.0e6 - 2.0 * p) / qu;
        assert!(
            (pl.flows[k] - valve).abs() < 1e-9 * big,
            "port {k}: {} vs {valve}",
            pl.flows[k]
        );
    }
}

/// Fixed geometry: the same pads with their tilts locked are a four-lobe bearing (the
/// tilting-pad tests show locked pads equal the lobed bearing). Active lubrication works
/// there unchanged: closed injection gives the passive coefficients, the superposition path
/// equals the direct solve with the controller inside, and the P gain adds direct stiffness.
#[test]
fn fixed_geometry_lobed_bearing_with_injection() {
    let mut b = rig(Mode::Active, 5.0e6);
    b.lock_tilt = true;
    b.active.as_mut().unwrap().cells_across = 2.0;
    let grid = GridSpec::uniform(12, 7);
    let model = TiltingPadModel::new(&b, &grid, Cavitation::SwiftStieber).unwrap();
    let sol = model.at_sommerfeld(1.0, &opts()).unwrap();
    assert_eq!(
        sol.film_stiffness.nrows(),
        2,
        "no pad coordinates when locked"
    );
    let act = b.active.as_ref().unwrap();
    let dynm = ActiveDynamics::new(&sol, act, b.physical.as_ref().unwrap()).unwrap();
    let omega = physical().speed_rad_s;
    for (w, gp, gd) in [(1.0, 8.0e3, 10.0), (3.3, -5.0e3, 4.0)] {
        let (fast, sat) = dynm.at_frequency(w).unwrap().coefficients(Gains {
            p_v_per_m: gp,
            d_v_s_per_m: gd,
        });
        assert!(!sat);
        let g = nalgebra::Complex::new(gp, w * omega * gd);
        let z = model.direct_active_impedance(&sol, w, &[g, g]).unwrap();
        assert_equals_direct(&fast, &z, w, 1e-8);
    }
    let t = dynm.at_frequency(1.0).unwrap();
    let k0 = t
        .coefficients(Gains {
            p_v_per_m: 0.0,
            d_v_s_per_m: 0.0,
        })
        .0
        .k;
    let k1 = t
        .coefficients(Gains {
            p_v_per_m: 1.0e4,
            d_v_s_per_m: 0.0,
        })
        .0
        .k;
    assert!(
        k1[0][0] > 1.05 * k0[0][0] && k1[1][1] > 1.05 * k0[1][1],
        "{k0:?} -> {k1:?}"
    );
}
