//! Pockets on thrust pads: order of convergence through the pocket's edges, the vanishing
//! pocket, and the friction of a deep recess (thesis 4.1.4's trend, isothermal).

use bearing_geometry::thrust::{Operating, Pocket, Support, ThrustBearing, ThrustModel};
use bearing_geometry::NewtonOptions;
use reynolds_core::Cavitation;

fn op() -> Operating {
    Operating::new(0.03, 300.0).unwrap()
}

fn taper() -> ThrustBearing {
    ThrustBearing::new(
        6,
        40f64.to_radians(),
        0.05,
        0.1,
        Support::TaperLand {
            taper_m: 20e-6,
            land_fraction: 0.3,
        },
    )
    .unwrap()
}

fn load(b: ThrustBearing, pockets: &[Pocket], n: usize, film: f64) -> f64 {
    let m = ThrustModel::with_pockets(b, pockets, n, n, Cavitation::SwiftStieber).unwrap();
    m.at_film(film, &op(), 1.0, &NewtonOptions::default())
        .unwrap()
        .outputs
        .load_n
}

/// A shallow pocket (half the land film deep) across the taper's end: the load on three
/// grids (spacing halved each time, the pocket's edges on nodes and faces) converges at
/// second order.
#[test]
fn shallow_pocket_load_converges_at_second_order() {
    let p = [Pocket::new([0.3, 0.7], [0.5, 0.85], 10e-6).unwrap()];
    let w: Vec<f64> = [21, 41, 81]
        .iter()
        .map(|&n| load(taper(), &p, n, 20e-6))
        .collect();
    let order = ((w[0] - w[1]) / (w[1] - w[2])).log2();
    eprintln!("shallow pocket loads {w:?}, observed order {order:.3}");
    assert!(order > 1.7 && order < 2.5, "order {order} ({w:?})");
}

/// A pocket whose depth goes to zero reproduces the plain pad: at depth 1e-9 of the film the
/// load differs from the plain pad's (on its own uniform grid) by less than the plain pad's
/// discretization error at that resolution (estimated as |W(81) - W(41)| / 3, second order).
#[test]
fn vanishing_pocket_is_the_plain_pad() {
    let p = [Pocket::new([0.3, 0.7], [0.5, 0.85], 20e-15).unwrap()];
    let plain41 = load(taper(), &[], 41, 20e-6);
    let plain81 = load(taper(), &[], 81, 20e-6);
    let pocket81 = load(taper(), &p, 81, 20e-6);
    let err = (plain81 - plain41).abs() / 3.0;
    eprintln!("plain {plain81}, vanishing pocket {pocket81}, plain error estimate {err:.3e}");
    assert!(
        (pocket81 - plain81).abs() < err,
        "{pocket81} vs {plain81} (err {err})"
    );
}

/// Taper-land pads (taper 30 um over 60 % of the arc) with a deep recess (0.2 mm, about ten
/// films) over the high-pressure region around the taper's end, at equal load: the friction power falls, and by more on the short pad (arc length L over radial
/// width B of 0.2) than on the long one (L/B = 2) — the trend of thesis 4.1.4 (10 % at
/// L/B = 2, 24 % at 0.2 in a thermo-elastic model). The isothermal figures are printed, not
/// tuned; the assertions are the trend and that the recess lowers friction in both.
/// Measured (41 x 41 nodes per pad, 1 MPa mean pressure): 7.7 % at L/B = 2 (hmin 55.9 to
/// 53.8 um), 8.9 % at L/B = 0.2 (hmin 40.8 to 38.5 um): the trend holds, much weaker than the
/// thesis's, and the minimum film is not held equal (about 4 to 6 % thinner with the recess).
#[test]
fn deep_recess_lowers_friction_more_on_short_pads() {
    let nw = NewtonOptions::default();
    let (r1, r2) = (0.10, 0.15);
    let b = r2 - r1;
    let rm = 0.5 * (r1 + r2);
    let recess = [Pocket::new([0.2, 0.8], [0.5, 0.85], 0.2e-3).unwrap()];
    let mut reductions = Vec::new();
    for l_over_b in [2.0, 0.2] {
        let arc = l_over_b * b / rm;
        let bearing = ThrustBearing::new(
            6,
            arc,
            r1,
            r2,
            Support::TaperLand {
                taper_m: 30e-6,
                land_fraction: 0.4,
            },
        )
        .unwrap();
        // Mean pressure 1 MPa over the pads.
        let w = 1e6 * 6.0 * l_over_b * b * b;
        let solve = |p: &[Pocket]| {
            let m =
                ThrustModel::with_pockets(bearing, p, 41, 41, Cavitation::SwiftStieber).unwrap();
            m.for_load(w, &op(), 1.0, &nw).unwrap().outputs
        };
        let (plain, deep) = (solve(&[]), solve(&recess));
        let red = 1.0 - deep.friction_power_w / plain.friction_power_w;
        eprintln!(
            "L/B = {l_over_b}: load {w:.0} N; plain: power {:.1} W, hmin {:.2} um; recess: \
             power {:.1} W, hmin {:.2} um; friction reduction {:.1} %",
            plain.friction_power_w,
            plain.hmin_m * 1e6,
            deep.friction_power_w,
            deep.hmin_m * 1e6,
            100.0 * red
        );
        reductions.push(red);
    }
    assert!(
        reductions[0] > 0.0 && reductions[1] > reductions[0],
        "{reductions:?}"
    );
}

/// Tilting pads with a deep unfed recess over the pivot (0.35 to 0.8 of the arc around a
/// 0.6 pivot, 0.2 mm deep): the pitch moment changes sign twice along the tilt (closing,
/// opening, closing), and the stable tilt (the second change) exists only up to a pivot
/// film of about 5.7 C. A heavy load (50 kN) has an equilibrium (found by the nested start
/// when the coupled Newton fails); a light one (20 kN) has none, and the error says up to
/// which film a stable tilt exists. Checked independently: beyond that film the moment
/// closes the pad at every film ratio from 1.01 to 101 (direct solves).
#[test]
fn deep_recess_over_the_pivot_has_a_stable_tilt_only_for_heavy_loads() {
    use bearing_geometry::thrust::{PadState, PivotKind};
    let op = op();
    let nw = NewtonOptions::default();
    let b = ThrustBearing::new(
        8,
        36f64.to_radians(),
        0.06,
        0.12,
        Support::Tilting {
            radial: 0.5,
            circumferential: 0.6,
            pivot: PivotKind::Line,
        },
    )
    .unwrap();
    let p = [Pocket::new([0.2, 0.8], [0.35, 0.8], 0.2e-3).unwrap()];
    let m = ThrustModel::with_pockets(b, &p, 31, 31, Cavitation::SwiftStieber).unwrap();
    let t = m.for_load(50e3, &op, 1.0, &nw).unwrap();
    assert!((t.outputs.load_n / 50e3 - 1.0).abs() < 1e-8);
    assert!(t.pad.q[1].abs() < 1e-8 * t.pad.q[0] && t.outputs.pitch_rad > 0.0);
    assert!(
        t.matrices.k[1][1] > 0.0,
        "stable: the pitch stiffness is positive"
    );
    let e = m.for_load(20e3, &op, 1.0, &nw).unwrap_err().to_string();
    eprintln!("20 kN: {e}");
    assert!(e.contains("stable tilt only at pivot films up to"), "{e}");
    let g = &m.pad;
    let (xl, xt) = (g.xy(0.0, 1.0).0, g.xy(g.beta, 1.0).0);
    let worst = (0..30)
        .map(|i| {
            let k = 1e-2 * 10f64.powf(i as f64 * 4.0 / 29.0);
            let h = 6.0;
            let st = PadState::aligned(h, k * h / ((1.0 + k) * xt - xl), 0.0);
            let ps = m.solve_pad(&st, None, &op).unwrap();
            ps.q[1] / ps.q[0]
        })
        .fold(f64::NEG_INFINITY, f64::max);
    eprintln!("largest pitch moment over load at the pivot film 6 C: {worst:.3e}");
    assert!(worst < 0.0);
}
