//! Timing of the benchmark point (run with `--ignored --nocapture`): an 8-pad
//! tilting thrust bearing (point pivots) at 30 x 30 nodes per pad, one load equilibrium with
//! its axial coefficients. Not a pass/fail test of speed (shared machines): it prints the
//! median of repeated solves and checks only that the point converged.

use bearing_geometry::thrust::{Operating, PivotKind, Support, ThrustBearing, ThrustModel};
use bearing_geometry::NewtonOptions;
use reynolds_core::Cavitation;
use std::time::Instant;

#[test]
#[ignore]
fn eight_pad_tilting_point_30x30() {
    let b = ThrustBearing::new(
        8,
        36f64.to_radians(),
        0.06,
        0.12,
        Support::Tilting {
            radial: 0.5,
            circumferential: 0.6,
            pivot: PivotKind::Point,
        },
    )
    .unwrap();
    let m = ThrustModel::new(b, 30, 30, Cavitation::SwiftStieber).unwrap();
    let op = Operating::new(0.03, 300.0).unwrap();
    let nw = NewtonOptions::default();
    let mut times = Vec::new();
    let mut last = None;
    for _ in 0..21 {
        let t = Instant::now();
        let p = m.for_load(20000.0, &op, 1.0, &nw).unwrap();
        times.push(t.elapsed().as_secs_f64() * 1e3);
        last = Some(p);
    }
    times.sort_by(f64::total_cmp);
    let p = last.unwrap();
    eprintln!(
        "8-pad tilting (point) 30x30, 20 kN: median {:.2} ms (min {:.2}, max {:.2}); {} Newton \
         iterations, {} factorizations; kzz {:.4e} N/m czz {:.4e} N s/m",
        times[10],
        times[0],
        times[20],
        p.iterations,
        p.factorizations,
        p.kzz_n_per_m,
        p.czz_n_s_per_m
    );
    assert!((p.outputs.load_n - 20000.0).abs() < 1e-6 * 20000.0);
}

/// A fed-pocket point: the same bearing with a capillary-fed pocket over the pivot (2 MPa),
/// hybrid at 300 rad/s and at rest (pads held), 30 x 30 nodes per pad.
#[test]
#[ignore]
fn eight_pad_fed_pocket_point_30x30() {
    use bearing_geometry::thrust::{Pocket, PocketFeed, Restrictor};
    let b = ThrustBearing::new(
        8,
        36f64.to_radians(),
        0.06,
        0.12,
        Support::Tilting {
            radial: 0.5,
            circumferential: 0.6,
            pivot: PivotKind::Point,
        },
    )
    .unwrap();
    let feed = PocketFeed::new(
        2e6,
        Restrictor::Capillary {
            diameter_m: 0.8e-3,
            length_m: 0.05,
        },
        None,
    )
    .unwrap();
    let p = Pocket::new([0.35, 0.65], [0.45, 0.75], 0.5e-3)
        .unwrap()
        .fed(feed);
    let m = ThrustModel::with_pockets(b, &[p], 30, 30, Cavitation::SwiftStieber).unwrap();
    let nw = NewtonOptions::default();
    for (what, speed, load) in [
        ("hybrid 300 rad/s", 300.0, 20000.0),
        ("at rest", 0.0, 10000.0),
    ] {
        let op = Operating::new(0.03, speed).unwrap();
        let mut times = Vec::new();
        let mut last = None;
        for _ in 0..21 {
            let t = Instant::now();
            let p = m.for_load(load, &op, 1.0, &nw).unwrap();
            times.push(t.elapsed().as_secs_f64() * 1e3);
            last = Some(p);
        }
        times.sort_by(f64::total_cmp);
        let p = last.unwrap();
        eprintln!(
            "8-pad fed pocket 30x30, {what}, {load} N: median {:.2} ms (min {:.2}, max {:.2}); \
             {} Newton iterations, {} factorizations; kzz {:.4e} N/m",
            times[10], times[0], times[20], p.iterations, p.factorizations, p.kzz_n_per_m
        );
        assert!((p.outputs.load_n - load).abs() < 1e-6 * load);
    }
}
