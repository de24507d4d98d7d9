//! The thesis's findings (section 4.1.1 (a) to (e)) as tests.

use super::*;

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
