//! Hydraulic-chamber control (thesis 2.1, 3.3.1, 4.2.1): sealed and leaking chambers,
//! chamber feedback gains.

use super::*;

/// Chamber rig: four pads, load on pad (pads at 0, 90, 180, 270 degrees), the two pads on
/// the load line (x, vertical in the thesis's rig) on hydraulic chambers fed by one servo
/// valve on the x axis; membrane 1e8 N/m, area 4 cm^2, 4 bar static chamber pressure.
fn chamber_rig(lap: Lap, kpq: f64, cap: f64) -> TiltingPadBearing {
    let mut b = TiltingPadBearing::equal_pads(0.5, 4, 80.0, 0.5, 0.25, 0.0, Pivot::Rigid, 0.0, 0.0)
        .unwrap();
    let mut ph = physical();
    ph.clearance_m = 1.0e-4;
    b.physical = Some(ph);
    for k in [0, 2] {
        b.pads[k].pivot = Pivot::Chamber {
            membrane_stiffness_n_per_m: 1.0e8,
            area_m2: 4.0e-4,
            pressure_pa: 4.0e5,
        };
        b.pads[k].mass_kg = 0.3;
    }
    let valve = ServoValve::new(4.0e-5, 2.0 * PI * 400.0, 0.7, kpq, lap).unwrap();
    b.active = Some(ActiveLubrication {
        orifices: Vec::new(),
        valves: vec![ValveLine {
            valve,
            axis_deg: 0.0,
            sensor_axis_deg: None,
            pad_a: 0,
            pad_b: 2,
            line_capacitance_m3_per_pa: cap,
            gain_scale: 1.0,
            pressure_gain_v_per_pa: 0.0,
        }],
        mode: Mode::Active,
        cells_across: 4.0,
        range: LinearRange::thesis(1.0e-4).unwrap(),
        chambers: true,
    });
    b
}

/// A sealed chamber (zero-lapped valve, no load-pressure flow, gains zero) is a hydraulic
/// spring `beta A^2 / V` on its pad: the coefficients equal the passive reduction of the
/// same equilibrium with that spring added to the membrane, at every frequency, to 1e-9.
#[test]
fn sealed_chamber_is_a_hydraulic_spring() {
    let (v, beta, area) = (2.0e-5, 1.5e9, 4.0e-4);
    let b = chamber_rig(Lap::ZeroLapped, 0.0, v / beta);
    let (model, sol) = solve(&b, 1.0);
    let ph = b.physical.unwrap();
    let spring = beta * area * area / v * ph.clearance_m / ph.force_unit();
    let mut passive = sol.clone();
    let names = model.bearing().dof_names();
    for pad in ["radial1", "radial3"] {
        let k = names.iter().position(|n| n == pad).unwrap();
        passive.support_stiffness[(k, k)] += spring;
    }
    let act = b.active.as_ref().unwrap();
    let dynm = ActiveDynamics::new(&sol, act, &ph).unwrap();
    for w in [0.3, 1.0, 2.5, 7.0] {
        let (a, _) = dynm.at_frequency(w).unwrap().coefficients(Gains {
            p_v_per_m: 0.0,
            d_v_s_per_m: 0.0,
        });
        let p = passive.reduced_dense(w).unwrap();
        let scale =
            p.k.iter()
                .flatten()
                .chain(p.b.iter().flatten())
                .fold(0.0f64, |s, x| s.max(x.abs()));
        for i in 0..2 {
            for j in 0..2 {
                assert!(
                    (a.k[i][j] - p.k[i][j]).abs() < 1e-9 * scale,
                    "k{i}{j} at {w}"
                );
                assert!(
                    (a.b[i][j] - p.b[i][j]).abs() < 1e-9 * scale,
                    "c{i}{j} at {w}"
                );
            }
        }
    }
    // The spring stiffens the bearing along the chambers' axis only.
    let open = sol.reduced_dense(1.0).unwrap();
    let sealed = passive.reduced_dense(1.0).unwrap();
    assert!(
        sealed.k[0][0] > open.k[0][0]
            && (sealed.k[1][1] - open.k[1][1]).abs() < 1e-6 * open.k[1][1].abs()
    );
}

/// A leaking chamber (under-lapped valve) cannot hold a pressure change at low frequency:
/// as w -> 0 the coefficients return to the passive bearing's (membrane alone).
#[test]
fn leaking_chamber_relaxes_at_low_frequency() {
    let lap = Lap::UnderLapped {
        leakage_m3_per_s_per_pa: 1.0e-11,
        supply_pressure_pa: 1.0e6,
    };
    let b = chamber_rig(lap, 2.0e-12, 2.0e-5 / 1.5e9);
    let (_, sol) = solve(&b, 1.0);
    let dynm = ActiveDynamics::new(
        &sol,
        b.active.as_ref().unwrap(),
        b.physical.as_ref().unwrap(),
    )
    .unwrap();
    let (a, _) = dynm.at_frequency(1e-4).unwrap().coefficients(Gains {
        p_v_per_m: 0.0,
        d_v_s_per_m: 0.0,
    });
    let p = sol.reduced(1e-4);
    for i in 0..2 {
        assert!(
            (a.k[i][i] - p.k[i][i]).abs() < 1e-3 * p.k[i][i].abs(),
            "k{i}{i}: {} vs {}",
            a.k[i][i],
            p.k[i][i]
        );
    }
}

/// Chamber feedback (thesis 4.2.1): displacement, velocity and chamber-pressure gains. The
/// affine gain path equals the lumped system with the controller inside (1e-8, pressure
/// feedback included); a positive displacement gain stiffens the chambers' axis (x) and
/// leaves y alone; a velocity gain adds x damping.
#[test]
fn chamber_feedback_gains() {
    let lap = Lap::UnderLapped {
        leakage_m3_per_s_per_pa: 1.0e-12,
        supply_pressure_pa: 1.0e6,
    };
    let base = chamber_rig(lap, 2.0e-12, 2.0e-5 / 1.5e9);
    let (_, sol) = solve(&base, 1.0);
    let ph = base.physical.unwrap();
    let omega = ph.speed_rad_s;
    for gc in [0.0, -2.0e-7] {
        let act = base.active.as_ref().unwrap().with_pressure_gain(gc);
        let dynm = ActiveDynamics::new(&sol, &act, &ph).unwrap();
        for (w, gp, gd) in [(0.7, 6.0e3, 0.0), (2.0, 0.0, 10.0), (4.5, -5.0e3, 5.0)] {
            let (fast, sat) = dynm.at_frequency(w).unwrap().coefficients(Gains {
                p_v_per_m: gp,
                d_v_s_per_m: gd,
            });
            assert!(!sat, "keep the check inside the linear range");
            let g = nalgebra::Complex::new(gp, w * omega * gd);
            let z = dynm.impedance_with_gains(w, &[g]).unwrap();
            let d = bearing_geometry::active::reduce_dense(&z, w).unwrap();
            let scale =
                d.k.iter()
                    .flatten()
                    .chain(d.b.iter().flatten())
                    .fold(0.0f64, |s, x| s.max(x.abs()));
            for i in 0..2 {
                for j in 0..2 {
                    assert!(
                        (fast.k[i][j] - d.k[i][j]).abs() < 1e-8 * scale,
                        "gc {gc} k{i}{j} at {w}"
                    );
                    assert!(
                        (fast.b[i][j] - d.b[i][j]).abs() < 1e-8 * scale,
                        "gc {gc} c{i}{j} at {w}"
                    );
                }
            }
        }
        let t = dynm.at_frequency(1.0).unwrap();
        let zero = t
            .coefficients(Gains {
                p_v_per_m: 0.0,
                d_v_s_per_m: 0.0,
            })
            .0;
        let stiff = t
            .coefficients(Gains {
                p_v_per_m: 1.0e4,
                d_v_s_per_m: 0.0,
            })
            .0;
        let damp = t
            .coefficients(Gains {
                p_v_per_m: 0.0,
                d_v_s_per_m: 20.0,
            })
            .0;
        assert!(
            stiff.k[0][0] > 1.02 * zero.k[0][0],
            "gc {gc}: {} vs {}",
            stiff.k[0][0],
            zero.k[0][0]
        );
        assert!((stiff.k[1][1] - zero.k[1][1]).abs() < 1e-9 * zero.k[1][1].abs());
        assert!(
            damp.b[0][0] > 1.02 * zero.b[0][0],
            "gc {gc}: {} vs {}",
            damp.b[0][0],
            zero.b[0][0]
        );
    }
}
