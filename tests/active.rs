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

// The test groups, one file each in tests/active/ (`#[path]`: a crate root's `mod x;` would
// look for tests/x.rs).
#[path = "active/chambers.rs"]
mod chambers;
#[path = "active/findings.rs"]
mod findings;
#[path = "active/injection.rs"]
mod injection;
#[path = "active/orifices.rs"]
mod orifices;
#[path = "active/stability.rs"]
mod stability;
#[path = "active/superposition.rs"]
mod superposition;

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

/// The two active example configs (configs/active_tpjb_4pad_lbp.toml at each of its supply
/// pressures, configs/active_tpjb_4pad_chamber.toml) at each of their Sommerfeld numbers:
/// the coupled iteration, now the path of actively lubricated bearings, finds the
/// equilibrium of the nested iteration (its fallback, docs/tilting-pad-equilibrium.md)
/// without falling back. Both solve the same equations to the config's tolerance `tol`
/// (1e-7; the nested one its pads to 1e-9), so their states differ by `du` with
/// `|J du| <= 2 tol` row by row, `J = (K_static + K_support) / W` the Jacobian of the static
/// equilibrium (ports closed): checked against `3 tol` (the regularization of the injected
/// pads, at most 1e-6 of the load per C, is left out of `J`), plus, on the tilt rows of
/// pads without orifices, the nested iteration's regularization of every pad (`1e-6 W (d -
/// follow)`, which the coupled iteration does not apply to them). Measured: `|J du|` 1.6e-7
/// at most. That leaves the upper pads of the heavy points, which carry only their
/// orifices' islands (tilt stiffness about 1e-5 of the load per C), free by up to
/// `tol / 1e-5`: their tilts differ by up to 1.2e-3 C (LBP, supply 10 MPa, S 0.5), and
/// the receding upper pad of the chamber bearing at S 0.8, which the coupled iteration
/// holds unloaded and the nested one leaves on a weak loaded root (a non-uniqueness that
/// docs/tilting-pad-equilibrium.md describes), by 1.7e-2 C. The coefficients at frequency
/// ratio 1 (gains zero and one gain point of the table) agree within `COEFF_TOL` of their
/// largest entry (measured: 2.0e-5 there, 1.2e-5 for the LBP point, below 1e-6 elsewhere).
#[test]
fn example_configs_coupled_equals_nested() {
    const COEFF_TOL: f64 = 5e-5;
    let configs = [
        (
            "lbp",
            include_str!("../configs/active_tpjb_4pad_lbp.toml"),
            Gains {
                p_v_per_m: 1.5e4,
                d_v_s_per_m: 20.0,
            },
        ),
        (
            "chamber",
            include_str!("../configs/active_tpjb_4pad_chamber.toml"),
            Gains {
                p_v_per_m: 8.0e3,
                d_v_s_per_m: 10.0,
            },
        ),
    ];
    for (name, text, gain) in configs {
        let plan = tablegen::parse(text).unwrap();
        let tp = tablegen::family::tilting::TiltingPad::of(plan.family.as_ref()).unwrap();
        let base = TiltingPadModel::new(&tp.bearing, &plan.grid, plan.cavitation).unwrap();
        let models: Vec<TiltingPadModel> = if tp.supply_pressure_pa.is_empty() {
            vec![base]
        } else {
            tp.supply_pressure_pa
                .iter()
                .map(|&p| base.with_supply_pressure(p).unwrap())
                .collect()
        };
        let act = tp.bearing.active.as_ref().unwrap();
        let ph = tp.bearing.physical.as_ref().unwrap();
        let tol = plan.newton.tolerance;
        for m in &models {
            for &s in plan.points.values() {
                let new = m.at_sommerfeld(s, &plan.newton).unwrap();
                let old = m.at_sommerfeld_nested(s, &plan.newton).unwrap();
                assert!(!new.nested_fallback, "{name} S {s}: nested fallback");
                let w = new.load();
                let pack = |sol: &TiltingPadSolution| {
                    let mut u = vec![sol.x, sol.y];
                    for (i, n) in m.bearing().dof_names().iter().enumerate().skip(2) {
                        let pad: usize = n.trim_start_matches(char::is_alphabetic).parse().unwrap();
                        u.push(if n.starts_with("tilt") {
                            sol.tilts[pad - 1]
                        } else {
                            sol.radial[pad - 1]
                        });
                        assert_eq!(u.len(), i + 1);
                    }
                    u
                };
                let du: Vec<f64> = pack(&new)
                    .iter()
                    .zip(pack(&old))
                    .map(|(a, b)| a - b)
                    .collect();
                let j = (m.static_stiffness(&new) + &new.support_stiffness) / w;
                // The nested iteration's regularization of the pads without orifices (its
                // own convention for every pad; the coupled one balances their moments
                // alone): `1e-6 W (d - follow)` more on their tilt rows.
                let names = m.bearing().dof_names();
                let allowance = |r: usize| -> f64 {
                    let Some(pad) = names[r].strip_prefix("tilt") else {
                        return 0.0;
                    };
                    let i: usize = pad.parse::<usize>().unwrap() - 1;
                    if act.orifices.iter().any(|o| o.pad == i) {
                        return 0.0;
                    }
                    let (sn, cs) = m.bearing().pads[i].pivot_angle.sin_cos();
                    1e-6 * (old.tilts[i] - (old.x * sn - old.y * cs)).abs()
                };
                let mut worst_row: f64 = 0.0;
                for r in 0..du.len() {
                    let jr: f64 = (0..du.len()).map(|c| j[(r, c)] * du[c]).sum();
                    worst_row = worst_row.max(jr.abs() - allowance(r));
                }
                let worst_du = du.iter().fold(0.0f64, |a, v| a.max(v.abs()));
                let mut worst_coef: f64 = 0.0;
                for g in [
                    Gains {
                        p_v_per_m: 0.0,
                        d_v_s_per_m: 0.0,
                    },
                    gain,
                ] {
                    let c = |sol: &TiltingPadSolution| {
                        ActiveDynamics::new(sol, act, ph)
                            .unwrap()
                            .at_frequency(1.0)
                            .unwrap()
                            .coefficients(g)
                            .0
                    };
                    let (a, b) = (c(&new), c(&old));
                    let scale =
                        a.k.iter()
                            .flatten()
                            .chain(a.b.iter().flatten())
                            .fold(0.0f64, |m, v| m.max(v.abs()));
                    for i in 0..2 {
                        for k in 0..2 {
                            let d = (a.k[i][k] - b.k[i][k])
                                .abs()
                                .max((a.b[i][k] - b.b[i][k]).abs());
                            worst_coef = worst_coef.max(d / scale);
                        }
                    }
                }
                eprintln!(
                    "{name} S {s}: factorizations coupled {} nested {}; |du| {worst_du:.1e}, |J du| {worst_row:.1e}, coefficients {worst_coef:.1e} of the largest",
                    new.factorizations, old.factorizations
                );
                assert!(
                    worst_row < 3.0 * tol,
                    "{name} S {s}: |J du| = {worst_row:e}"
                );
                assert!(worst_coef < COEFF_TOL, "{name} S {s}: {worst_coef:e}");
            }
        }
    }
}
