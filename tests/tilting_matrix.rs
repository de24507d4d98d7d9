//! Issue 11, part 1: the coupled tilting-pad equilibrium converges over the whole matrix of
//! textbook bearings: 3 to 8 pads, preload 0 to 0.5, pivot offset 0.5 and 0.65, load on and
//! between pads, rigid, flexible and chamber pivots, prescribed Sommerfeld numbers 0.02 to 10
//! and prescribed eccentricities 0.02 to 0.95, on coarse grids (16 x 8 nodes per pad).
//! Counted: points where no equilibrium was found at all, and points where the coupled
//! iteration needed the nested fallback.

use bearing_geometry::{
    GridSpec, NewtonOptions, Physical, Pivot, TiltingPadBearing, TiltingPadModel,
    TiltingPadSolution,
};
use reynolds_core::Cavitation;
use std::f64::consts::PI;

const SOMMERFELD: [f64; 6] = [10.0, 3.0, 1.0, 0.3, 0.1, 0.02];
const ECCENTRICITY: [f64; 5] = [0.02, 0.3, 0.6, 0.8, 0.95];

fn opts() -> NewtonOptions {
    NewtonOptions {
        tolerance: 1e-8,
        max_iterations: 100,
        ..NewtonOptions::default()
    }
}

/// The physical bearing of configs/tpjb_4pad_chamber.toml (needed by moving pivots).
fn physical() -> Physical {
    Physical {
        radius_m: 0.05,
        length_m: 0.05,
        clearance_m: 1e-4,
        pad_thickness_m: 0.015,
        viscosity_pa_s: 0.03,
        speed_rad_s: 2400.0 * PI / 30.0,
    }
}

/// `count` pads of `320/count` degrees.
fn bearing(
    count: usize,
    preload: f64,
    offset: f64,
    on_pad: bool,
    pivot: Pivot,
) -> TiltingPadBearing {
    let pitch = 360.0 / count as f64;
    let first = if on_pad { 0.0 } else { 0.5 * pitch };
    let moving = !matches!(pivot, Pivot::Rigid);
    let (mass, inertia) = if moving { (0.3, 1e-4) } else { (0.0, 0.0) };
    let mut b = TiltingPadBearing::equal_pads(
        0.5,
        count,
        320.0 / count as f64,
        offset,
        preload,
        first,
        pivot,
        mass,
        inertia,
    )
    .unwrap();
    if moving {
        b.physical = Some(physical());
    }
    b
}

/// The checks of a converged point: finite coefficients, pads balanced.
fn check(m: &TiltingPadModel, s: &TiltingPadSolution) -> Result<(), String> {
    let r = s.reduced(1.0);
    let finite =
        r.k.iter()
            .chain(r.b.iter())
            .flatten()
            .all(|v| v.is_finite());
    let pads = m.pad_residual(s, s.load());
    if !finite || !(pads < 1e-5) {
        return Err(format!(
            "finite coefficients {finite}, pad residual {pads:.2e}"
        ));
    }
    Ok(())
}

#[derive(Default)]
struct Tally {
    points: usize,
    failed: Vec<String>,
    fallback: Vec<String>,
    factorizations: usize,
}

impl Tally {
    fn point(&mut self, m: &TiltingPadModel, what: String, r: Result<TiltingPadSolution, String>) {
        self.points += 1;
        match r.and_then(|s| check(m, &s).map(|_| s)) {
            Ok(s) => {
                self.factorizations += s.factorizations;
                if s.nested_fallback {
                    self.fallback.push(what);
                }
            }
            Err(e) => self.failed.push(format!("{what}: {e}")),
        }
    }

    fn sweep(&mut self, b: &TiltingPadBearing, name: &str) {
        let m =
            TiltingPadModel::new(b, &GridSpec::uniform(16, 8), Cavitation::SwiftStieber).unwrap();
        for s in SOMMERFELD {
            let r = m.at_sommerfeld(s, &opts()).map_err(|e| e.to_string());
            self.point(&m, format!("{name} S {s}"), r);
        }
        for e in ECCENTRICITY {
            let r = m.at_eccentricity(e, &opts()).map_err(|e| e.to_string());
            self.point(&m, format!("{name} eps {e}"), r);
        }
    }
}

#[test]
fn every_point_of_the_matrix_converges() {
    let mut t = Tally::default();
    for count in [3, 4, 5, 6, 8] {
        for preload in [0.0, 0.25, 0.5] {
            for offset in [0.5, 0.65] {
                for on_pad in [true, false] {
                    let b = bearing(count, preload, offset, on_pad, Pivot::Rigid);
                    let load = if on_pad { "LOP" } else { "LBP" };
                    t.sweep(
                        &b,
                        &format!("{count} pads m {preload} off {offset} {load} rigid"),
                    );
                }
            }
        }
    }
    let flexible = Pivot::Flexible {
        stiffness_n_per_m: 1e8,
        damping_n_s_per_m: 0.0,
    };
    let chamber = |p: f64| Pivot::Chamber {
        membrane_stiffness_n_per_m: 1e8,
        area_m2: 4e-4,
        pressure_pa: p,
    };
    for (pivot, pname) in [
        (flexible, "flexible"),
        (chamber(0.0), "chamber 0 bar"),
        (chamber(8e5), "chamber 8 bar"),
    ] {
        for count in [4, 5] {
            for offset in [0.5, 0.65] {
                for on_pad in [true, false] {
                    let b = bearing(count, 0.25, offset, on_pad, pivot);
                    let load = if on_pad { "LOP" } else { "LBP" };
                    t.sweep(
                        &b,
                        &format!("{count} pads m 0.25 off {offset} {load} {pname}"),
                    );
                }
            }
        }
    }
    eprintln!(
        "{} points, {} failed, {} by the nested fallback, {:.1} factorizations per point",
        t.points,
        t.failed.len(),
        t.fallback.len(),
        t.factorizations as f64 / t.points as f64
    );
    for f in &t.failed {
        eprintln!("FAILED {f}");
    }
    for f in &t.fallback {
        eprintln!("FALLBACK {f}");
    }
    // Every point converges (issue 11, part 1): no point of the matrix is known to fail.
    assert!(
        t.failed.is_empty(),
        "{} of {} points failed: {:?}",
        t.failed.len(),
        t.points,
        t.failed
    );
}
