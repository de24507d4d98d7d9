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
