//! Active lubrication (issue 4): injection through servo-valve-controlled orifices on a
//! four-pad tilting-pad bearing modelled on the thesis's rig, and the thesis's findings
//! (section 4.1.1) as tests.
#![allow(clippy::needless_range_loop)]

use bearing_geometry::active::{ActiveDynamics, FrequencyTerms};
use bearing_geometry::{
    ActiveLubrication, Gains, GridSpec, Mode, NewtonOptions, OrificeSite, Physical, Pivot,
    TiltingPadBearing, TiltingPadModel, TiltingPadSolution, ValveLine,
};
use reynolds_core::Cavitation;
use servo::{Lap, LinearRange, ServoValve};
use std::f64::consts::PI;

/// The rig: D = 100 mm, L = 50 mm, C = 55.6 um (the clearance that the thesis's region I of
/// +-1.5e4 V/m implies with eq. 4.1.1), 2400 rpm, 0.03 Pa s; four 80-degree pads, load
/// between pads, preload 0.25, one orifice (2 mm, 20 mm long) in the middle of each pad;
/// two valves on the 45 and 135 degree axes (pads 1/3 and 2/4).
fn physical() -> Physical {
    Physical {
        radius_m: 0.05,
        length_m: 0.05,
        clearance_m: 5.556e-5,
        pad_thickness_m: 0.015,
        viscosity_pa_s: 0.03,
        speed_rad_s: 2400.0 / 60.0 * 2.0 * PI,
    }
}

fn valve(supply_pa: f64) -> ServoValve {
    ServoValve::new(
        4.0e-5,
        2.0 * PI * 400.0,
        0.7,
        2.0e-12,
        Lap::UnderLapped {
            leakage_m3_per_s_per_pa: 1.0e-12,
            supply_pressure_pa: supply_pa,
        },
    )
    .unwrap()
}

fn rig(mode: Mode, supply_pa: f64) -> TiltingPadBearing {
    let mut b =
        TiltingPadBearing::equal_pads(0.5, 4, 80.0, 0.5, 0.25, 45.0, Pivot::Rigid, 0.0, 0.0)
            .unwrap();
    b.physical = Some(physical());
    let orifices = (0..4)
        .map(|pad| OrificeSite {
            pad,
            position: 0.5,
            zbar: 0.0,
            diameter_m: 2.0e-3,
            length_m: 2.0e-2,
        })
        .collect();
    let line = |axis_deg: f64, pad_a: usize, pad_b: usize| ValveLine {
        valve: valve(supply_pa),
        axis_deg,
        sensor_axis_deg: None,
        pad_a,
        pad_b,
        line_capacitance_m3_per_pa: 0.0,
        gain_scale: 1.0,
        pressure_gain_v_per_pa: 0.0,
    };
    b.active = Some(ActiveLubrication {
        orifices,
        valves: vec![line(45.0, 0, 2), line(135.0, 1, 3)],
        mode,
        cells_across: 4.0,
        range: LinearRange::thesis(5.556e-5).unwrap(),
        chambers: false,
    });
    b
}

fn grid() -> GridSpec {
    GridSpec::uniform(20, 11)
}

fn opts() -> NewtonOptions {
    NewtonOptions {
        tolerance: 1e-9,
        max_iterations: 100,
        ..Default::default()
    }
}

fn solve(b: &TiltingPadBearing, s: f64) -> (TiltingPadModel, TiltingPadSolution) {
    let m = TiltingPadModel::new(b, &grid(), Cavitation::SwiftStieber).unwrap();
    let sol = m.at_sommerfeld(s, &opts()).unwrap();
    (m, sol)
}

fn terms(b: &TiltingPadBearing, sol: &TiltingPadSolution, w: f64) -> FrequencyTerms {
    let act = b.active.as_ref().unwrap();
    ActiveDynamics::new(sol, act, b.physical.as_ref().unwrap())
        .unwrap()
        .at_frequency(w)
        .unwrap()
}

/// The reduced coefficients `fast` (superposition) equal the directly solved impedance `z` at
/// frequency ratio `w` (K = Re Z, B = Im Z / w) to `tol` of the largest entry of `z`.
#[track_caller]
fn assert_equals_direct(
    fast: &bearing_geometry::tilting::Reduced,
    z: &[[nalgebra::Complex<f64>; 2]; 2],
    w: f64,
    tol: f64,
) {
    let scale = z.iter().flatten().fold(0.0f64, |s, v| s.max(v.norm()));
    for i in 0..2 {
        for j in 0..2 {
            let (k, c) = (z[i][j].re, z[i][j].im / w);
            assert!(
                (fast.k[i][j] - k).abs() < tol * scale,
                "k{i}{j} at w {w}: {} vs {k}",
                fast.k[i][j]
            );
            assert!(
                (fast.b[i][j] - c).abs() * w < tol * scale,
                "c{i}{j} at w {w}: {} vs {c}",
                fast.b[i][j]
            );
        }
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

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

/// Superposition is exact: the affine gain form `Z_0 + sum g_v R_v` equals the lumped system
/// solved with the controller inside it, at random frequencies and complex gains, to 1e-8;
/// and evaluating frequencies and gains performs no factorization.
#[test]
fn superposition_equals_the_controller_inside_the_system() {
    let b = rig(Mode::Active, 5.0e6);
    let (_, sol) = solve(&b, 1.0);
    let act = b.active.as_ref().unwrap();
    let dynm = ActiveDynamics::new(&sol, act, b.physical.as_ref().unwrap()).unwrap();
    let before = reynolds_core::factorizations_on_this_thread();
    let mut seed = 12345u64;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..20 {
        let w = 0.2 + 10.0 * rnd();
        let gp = 2.0e4 * (rnd() - 0.5);
        let gd = 40.0 * (rnd() - 0.5);
        let t = dynm.at_frequency(w).unwrap();
        let (fast, sat) = t.coefficients(Gains {
            p_v_per_m: gp,
            d_v_s_per_m: gd,
        });
        if sat {
            continue;
        }
        let g = nalgebra::Complex::new(gp, w * physical().speed_rad_s * gd);
        let z = dynm.impedance_with_gains(w, &[g, g]).unwrap();
        let direct = bearing_geometry::active::reduce_dense(&z, w).unwrap();
        let scale = direct
            .k
            .iter()
            .flatten()
            .chain(direct.b.iter().flatten())
            .fold(0.0f64, |s, v| s.max(v.abs()));
        for i in 0..2 {
            for j in 0..2 {
                assert!(
                    (fast.k[i][j] - direct.k[i][j]).abs() < 1e-8 * scale,
                    "k{i}{j} w {w} gp {gp} gd {gd}"
                );
                assert!(
                    (fast.b[i][j] - direct.b[i][j]).abs() < 1e-8 * scale,
                    "c{i}{j} w {w}"
                );
            }
        }
    }
    // 30 frequencies x 21 x 21 gains: no factorization.
    for f in 1..=30 {
        let t = dynm.at_frequency(0.25 * f as f64).unwrap();
        for a in 0..21 {
            for d in 0..21 {
                let _ = t.coefficients(Gains {
                    p_v_per_m: -1.5e4 + 1.5e3 * a as f64,
                    d_v_s_per_m: -20.0 + 2.0 * d as f64,
                });
            }
        }
    }
    assert_eq!(reynolds_core::factorizations_on_this_thread(), before);
}

/// Relative change `(b - a) / |a|`.
fn change(a: f64, b: f64) -> f64 {
    (b - a) / a.abs()
}

/// Thesis 4.1.1 (a), fig. 4.1.2: with a P-controller, the direct stiffness varies linearly
/// with G_P inside region I (|G_P| <= 0.25 V / (0.3 C) = 1.5e4 V/m here) and stays at its
/// boundary value beyond (regions II and III, every such point flagged); damping changes
/// little (here: stiffness +30 %, damping -2 % across region I at the synchronous frequency).
#[test]
fn finding_a_p_gain_moves_stiffness_linearly_inside_region_i() {
    let b = rig(Mode::Active, 5.0e6);
    let (_, sol) = solve(&b, 1.0);
    let t = terms(&b, &sol, 1.0);
    let limit = b.active.as_ref().unwrap().range.max_gain_v_per_m();
    assert!((limit - 1.5e4).abs() < 10.0, "region I half width {limit}");
    let at = |gp: f64| {
        t.coefficients(Gains {
            p_v_per_m: gp,
            d_v_s_per_m: 0.0,
        })
    };
    let gps: Vec<f64> = (-4..=4).map(|k| 0.24 * limit * k as f64).collect();
    let vals: Vec<_> = gps.iter().map(|&g| at(g)).collect();
    assert!(vals.iter().all(|(_, sat)| !sat));
    for (i, j) in [(0, 0), (1, 1)] {
        let k: Vec<f64> = vals.iter().map(|(r, _)| r.k[i][j]).collect();
        // Linear: constant first differences (second differences at round-off).
        let d1 = k[1] - k[0];
        for w in k.windows(2) {
            assert!(
                ((w[1] - w[0]) - d1).abs() < 1e-9 * d1.abs(),
                "k{i}{j} not linear: {k:?}"
            );
        }
        let span = change(k[4], k[8]);
        assert!(
            span > 0.2,
            "k{i}{j} rises by {span} over G_P in [0, 0.96 G_max]"
        );
        let c: Vec<f64> = vals.iter().map(|(r, _)| r.b[i][j]).collect();
        assert!(
            change(c[4], c[8]).abs() < 0.1 * span,
            "damping moved by {}",
            change(c[4], c[8])
        );
        // Regions II and III: the boundary value, flagged.
        for g in [1.2 * limit, 2.0 * limit, 5.0 * limit] {
            for sign in [1.0, -1.0] {
                let (r, sat) = at(sign * g);
                let (edge, _) = at(sign * limit * (1.0 - 1e-12));
                assert!(sat);
                assert!((r.k[i][j] - edge.k[i][j]).abs() < 1e-9 * edge.k[i][j].abs());
            }
        }
    }
}

/// Thesis 4.1.1 (b), fig. 4.1.3: with a D-controller, the direct damping varies linearly
/// with G_D in region I; the region narrows as 1/w (G_D,max = 0.25 / (0.3 C w)), and the
/// stiffness changes little (here +2 % against +15 % of damping at w = Omega).
#[test]
fn finding_b_d_gain_moves_damping_and_region_i_narrows_as_one_over_w() {
    let b = rig(Mode::Active, 5.0e6);
    let (_, sol) = solve(&b, 1.0);
    let limit = b.active.as_ref().unwrap().range.max_gain_v_per_m();
    let omega = physical().speed_rad_s;
    let mut onset = Vec::new();
    for f in [0.5, 1.0, 2.0] {
        let t = terms(&b, &sol, f);
        let gd_max = limit / (f * omega);
        let at = |gd: f64| {
            t.coefficients(Gains {
                p_v_per_m: 0.0,
                d_v_s_per_m: gd,
            })
        };
        let vals: Vec<_> = (0..=4).map(|k| at(0.24 * gd_max * k as f64)).collect();
        assert!(vals.iter().all(|(_, sat)| !sat));
        let c: Vec<f64> = vals.iter().map(|(r, _)| r.b[0][0]).collect();
        let d1 = c[1] - c[0];
        for w in c.windows(2) {
            assert!(
                ((w[1] - w[0]) - d1).abs() < 1e-9 * d1.abs(),
                "cxx not linear: {c:?}"
            );
        }
        let k: Vec<f64> = vals.iter().map(|(r, _)| r.k[0][0]).collect();
        if f == 1.0 {
            assert!(change(c[0], c[4]) > 0.1, "damping +{}", change(c[0], c[4]));
            assert!(
                change(k[0], k[4]).abs() < 0.25 * change(c[0], c[4]),
                "stiffness {}",
                change(k[0], k[4])
            );
        }
        // Onset of saturation by bisection on G_D.
        let (mut lo, mut hi) = (0.0, 10.0 * gd_max);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if at(mid).1 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        onset.push((f, lo));
    }
    for w in onset.windows(2) {
        let ratio = w[0].1 / w[1].1;
        let expect = w[1].0 / w[0].0;
        assert!((ratio - expect).abs() < 1e-9 * expect, "onset {onset:?}");
    }
}

/// Thesis 4.1.1 (c): hybrid mode (gains zero), raising the supply (static injection)
/// pressure changes the stiffness more than the damping. Measured here, 1 -> 20 MPa at
/// S = 1: kxx -6.6 %, cxx -2.6 %; asserted: |dK| > 5 % and |dK| > 2 |dC|.
#[test]
fn finding_c_supply_pressure_moves_stiffness_more_than_damping() {
    let coeffs = |ps: f64| {
        let b = rig(Mode::Hybrid, ps);
        let (_, s) = solve(&b, 1.0);
        let (r, _) = terms(&b, &s, 1.0).coefficients(Gains {
            p_v_per_m: 0.0,
            d_v_s_per_m: 0.0,
        });
        let w = s.load();
        (r.k[0][0] / w, r.b[0][0] / w)
    };
    let (k1, c1) = coeffs(1.0e6);
    let (k2, c2) = coeffs(2.0e7);
    let (dk, dc) = (change(k1, k2), change(c1, c2));
    assert!(dk.abs() > 0.05, "stiffness changed by {dk}");
    assert!(dk.abs() > 2.0 * dc.abs(), "stiffness {dk} vs damping {dc}");
}

/// Thesis 4.1.1 (d) and [7]: a control failure that loses the supply (ports draining to tank
/// through the spool's leakage) carries less load at the same eccentricity than the hybrid
/// bearing (here 0.608 against 0.639 in solver units at eps = 0.4, -4.8 %).
#[test]
fn finding_d_control_failure_lowers_load_capacity() {
    let load = |mode: Mode| {
        let b = rig(mode, 5.0e6);
        let m = TiltingPadModel::new(&b, &grid(), Cavitation::SwiftStieber).unwrap();
        m.at_eccentricity(0.4, &opts()).unwrap().load()
    };
    let (hybrid, failed) = (load(Mode::Hybrid), load(Mode::SupplyLost));
    assert!(
        failed < 0.98 * hybrid,
        "failure {failed} vs hybrid {hybrid}"
    );
    // Stuck at null with the supply on is the hybrid bearing.
    assert!(rel(load(Mode::StuckAtNull), hybrid) < 1e-9);
}

/// Thesis 4.1.1 (e), fig. 4.1.7: the active force per volt falls with the excitation
/// frequency beyond the valve's natural frequency (400 Hz = 10 x the running speed here):
/// monotonically from 1 to 3 times it, to below a quarter of its low-frequency value.
#[test]
fn finding_e_force_per_volt_falls_beyond_the_valve_frequency() {
    let b = rig(Mode::Active, 5.0e6);
    let (_, sol) = solve(&b, 1.0);
    let wv = 2.0 * PI * 400.0 / physical().speed_rad_s;
    let low = terms(&b, &sol, 0.5).r[0][0][0].norm();
    let mags: Vec<f64> = (0..=8)
        .map(|k| terms(&b, &sol, wv * (1.0 + 0.25 * k as f64)).r[0][0][0].norm())
        .collect();
    for w in mags.windows(2) {
        assert!(w[1] < w[0], "{mags:?}");
    }
    assert!(mags[8] < 0.25 * low, "{} vs {low}", mags[8]);
}

/// Superposition against a direct solve: one complex dense linear system over every pad's
/// film unknowns, the four port pressures and the pad tilts, with the valves and the PD
/// controller inside it (the thesis's modified Reynolds equation with the gains in it), the
/// journal motion prescribed. The coefficients of the superposition path (stored responses,
/// affine in the gains) agree with it to 1e-8 at random frequencies and gains.
#[test]
fn superposition_equals_the_direct_solve_with_the_controller_inside() {
    // A coarse grid keeps the dense system small (about 600 unknowns).
    let mut b = rig(Mode::Active, 5.0e6);
    b.active.as_mut().unwrap().cells_across = 2.0;
    let model =
        TiltingPadModel::new(&b, &GridSpec::uniform(12, 7), Cavitation::SwiftStieber).unwrap();
    let sol = model.at_sommerfeld(1.0, &opts()).unwrap();
    let act = b.active.as_ref().unwrap();
    let dynm = ActiveDynamics::new(&sol, act, b.physical.as_ref().unwrap()).unwrap();
    let omega = physical().speed_rad_s;
    let mut seed = 987654321u64;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..3 {
        let w = 0.3 + 12.0 * rnd();
        let gp = 1.4e4 * (2.0 * rnd() - 1.0);
        let gd = 1.0e4 / (w * omega) * (2.0 * rnd() - 1.0);
        let t = dynm.at_frequency(w).unwrap();
        let (fast, sat) = t.coefficients(Gains {
            p_v_per_m: gp,
            d_v_s_per_m: gd,
        });
        assert!(!sat);
        let g = nalgebra::Complex::new(gp, w * omega * gd);
        let z = model.direct_active_impedance(&sol, w, &[g, g]).unwrap();
        assert_equals_direct(&fast, &z, w, 1e-8);
    }
}

/// `wfr` and `mcrit` of a table row reproduce Lund's closed forms (PHYSICS.md), written out
/// here: with cross-coupled feedback (each valve senses the displacement 90 degrees ahead of
/// its axis, G_P = 1e4 V/m) the bearing has a stability threshold; at the tabulated whirl
/// frequency ratio the coefficients give back the tabulated wfr (the fixed point) and mcrit.
#[test]
fn wfr_and_mcrit_follow_lunds_closed_forms() {
    // By hand first: K = [[1, 0.5], [-0.5, 1]], B = 2 I: K_eq = (1*2 + 1*2)/4 = 1,
    // wfr^2 = ((1-1)(1-1) + 0.25) / 4 = 1/16, mcrit = K_eq / wfr^2 = 16.
    let st = bearing_geometry::stability::lund_stability(
        &[[1.0, 0.5], [-0.5, 1.0]],
        &[[2.0, 0.0], [0.0, 2.0]],
    );
    assert!(
        (st.wfr - 0.25).abs() < 1e-14 && (st.mcrit - 16.0).abs() < 1e-12,
        "{st:?}"
    );
    let text =
        std::fs::read_to_string(support_root().join("configs/active_tpjb_4pad_lbp.toml")).unwrap();
    let text = text
        .replace(
            "{ axis-deg = 45.0,",
            "{ axis-deg = 45.0, sensor-axis-deg = 135.0,",
        )
        .replace(
            "{ axis-deg = 135.0,",
            "{ axis-deg = 135.0, sensor-axis-deg = 225.0,",
        );
    let mut plan = tablegen::parse(&text).unwrap();
    plan.points = tablegen::config::PointAxis::Sommerfeld(vec![1.0]);
    plan.frequency = tablegen::config::FrequencyAxis::Ratio(vec![1.0]);
    plan.gains.gain_p = vec![1.0e4];
    plan.gains.gain_d = vec![0.0];
    let mut tp = tablegen::family::tilting::TiltingPad::of(plan.family.as_ref())
        .unwrap()
        .clone();
    tp.supply_pressure_pa.truncate(1);
    plan.family = std::sync::Arc::new(tp.clone());
    let table = tablegen::run(&plan, &|| {}).unwrap().table;
    let wfr = table.value("wfr", 0).unwrap();
    let mcrit = table.value("mcrit", 0).unwrap();
    assert!(
        wfr > 0.0 && wfr.is_finite() && mcrit.is_finite(),
        "wfr {wfr}, mcrit {mcrit}"
    );
    // The same point again, its coefficients at w = wfr.
    let (bearing, supply_pressure_pa) = (&tp.bearing, &tp.supply_pressure_pa);
    let model = TiltingPadModel::new(bearing, &plan.grid, plan.cavitation)
        .unwrap()
        .with_supply_pressure(supply_pressure_pa[0])
        .unwrap();
    let sol = model.at_sommerfeld(1.0, &plan.newton).unwrap();
    let w = sol.load();
    let (r, _) = terms(bearing, &sol, wfr).coefficients(Gains {
        p_v_per_m: 1.0e4,
        d_v_s_per_m: 0.0,
    });
    let k = r.k.map(|row| row.map(|v| v / w));
    let b = r.b.map(|row| row.map(|v| v / w));
    let k_eq = (k[0][0] * b[1][1] + k[1][1] * b[0][0] - k[0][1] * b[1][0] - k[1][0] * b[0][1])
        / (b[0][0] + b[1][1]);
    let wfr2 = ((k[0][0] - k_eq) * (k[1][1] - k_eq) - k[0][1] * k[1][0])
        / (b[0][0] * b[1][1] - b[0][1] * b[1][0]);
    assert!(
        (wfr2.sqrt() - wfr).abs() < 1e-8 * wfr,
        "{} vs {wfr}",
        wfr2.sqrt()
    );
    assert!(
        (k_eq / wfr2 - mcrit).abs() < 1e-6 * mcrit,
        "{} vs {mcrit}",
        k_eq / wfr2
    );
}

fn support_root() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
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

// ---------------------------------------------------------------------------------------
// Hydraulic-chamber control (thesis 2.1, 3.3.1, 4.2.1).
// ---------------------------------------------------------------------------------------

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

/// Grid refinement around the orifices converges: with 2, 4 and 8 cells across each
/// orifice (hybrid mode, S = 1), the injected flow and kxx change less from 4 to 8 cells than
/// from 2 to 4, and by less than 2 % (flow) and 0.5 % (kxx) from 4 to 8 (measured: 1.2 % and
/// 0.2 %) — the resolution the example configs use (4 cells) carries an orifice error of
/// that size.
#[test]
fn orifice_refinement_converges() {
    let at = |cells: f64| {
        let mut b = rig(Mode::Hybrid, 5.0e6);
        b.active.as_mut().unwrap().cells_across = cells;
        let (_, sol) = solve(&b, 1.0);
        let q = sol.ports.as_ref().unwrap().flows[1];
        let r = terms(&b, &sol, 1.0)
            .coefficients(Gains {
                p_v_per_m: 1.0e4,
                d_v_s_per_m: 0.0,
            })
            .0;
        (q, r.k[0][0] / sol.load())
    };
    let (q2, k2) = at(2.0);
    let (q4, k4) = at(4.0);
    let (q8, k8) = at(8.0);
    assert!((q8 - q4).abs() < (q4 - q2).abs() && (k8 - k4).abs() < (k4 - k2).abs());
    assert!(((q8 - q4) / q8).abs() < 0.02, "flow {q4} -> {q8}");
    assert!(((k8 - k4) / k8).abs() < 0.005, "kxx {k4} -> {k8}");
}

/// An orifice off the mid-plane needs the full length (no mirror image on a half grid): the
/// model refuses it with mid-plane symmetry and solves it without, the orifice flows then
/// balancing the valves as for the mid-plane orifice.
#[test]
fn orifice_off_the_mid_plane_needs_the_full_length() {
    let mut b = rig(Mode::Hybrid, 5.0e6);
    for o in &mut b.active.as_mut().unwrap().orifices {
        o.zbar = 0.4;
    }
    let err = TiltingPadModel::new(&b, &grid(), Cavitation::SwiftStieber).unwrap_err();
    assert!(err.to_string().contains("mid-plane"), "{err}");
    let mut full = grid();
    full.mid_plane_symmetry = false;
    let model = TiltingPadModel::new(&b, &full, Cavitation::SwiftStieber).unwrap();
    let sol = model.at_sommerfeld(1.0, &opts()).unwrap();
    let ph = physical();
    let pu = ph.viscosity_pa_s * ph.speed_rad_s * ph.radius_m.powi(2) / ph.clearance_m.powi(2);
    let qu = ph.speed_rad_s * ph.radius_m * ph.clearance_m * ph.length_m / 2.0;
    let pl = sol.ports.as_ref().unwrap();
    let big = pl.flows.iter().fold(0.0f64, |s, q| s.max(q.abs()));
    for k in 0..4 {
        let valve = 1.0e-12 * (5.0e6 - 2.0 * pl.pressures[k] * pu) / qu;
        assert!((pl.flows[k] - valve).abs() < 1e-9 * big, "port {k}");
    }
}

/// Pressure feedback (u += G_c (P_A - P_B)) in the direct solve as well: the superposition
/// path with its own set of frequency terms per G_c agrees with the complex dense system to
/// 1e-8, and the feedback does change the coefficients.
#[test]
fn pressure_feedback_equals_the_direct_solve() {
    let mut b = rig(Mode::Active, 5.0e6);
    b.active.as_mut().unwrap().cells_across = 2.0;
    let gc = -2.0e-7;
    let lub0 = b.active.clone().unwrap();
    b.active = Some(lub0.with_pressure_gain(gc));
    let model =
        TiltingPadModel::new(&b, &GridSpec::uniform(12, 7), Cavitation::SwiftStieber).unwrap();
    let sol = model.at_sommerfeld(1.0, &opts()).unwrap();
    let ph = physical();
    let with = ActiveDynamics::new(&sol, b.active.as_ref().unwrap(), &ph).unwrap();
    let without = ActiveDynamics::new(&sol, &lub0, &ph).unwrap();
    for (w, gp, gd) in [(0.8, 6.0e3, 5.0), (3.1, -4.0e3, 2.0)] {
        let g = Gains {
            p_v_per_m: gp,
            d_v_s_per_m: gd,
        };
        let (fast, sat) = with.at_frequency(w).unwrap().coefficients(g);
        assert!(!sat);
        let gz = nalgebra::Complex::new(gp, w * ph.speed_rad_s * gd);
        let z = model.direct_active_impedance(&sol, w, &[gz, gz]).unwrap();
        assert_equals_direct(&fast, &z, w, 1e-8);
        let (plain, _) = without.at_frequency(w).unwrap().coefficients(g);
        assert!(
            (plain.k[0][0] - fast.k[0][0]).abs() > 1e-3 * fast.k[0][0].abs(),
            "G_c changes nothing"
        );
    }
}
