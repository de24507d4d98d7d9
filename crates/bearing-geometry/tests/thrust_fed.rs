//! Fed pockets on thrust pads (jacking, hybrid operation): mass balance, the lift-off at
//! zero speed against the closed form of a recessed pad, coefficients against central
//! finite differences with the recess pressures re-balanced, hybrid tilting pads.

use bearing_geometry::thrust::{
    Operating, PivotKind, Pocket, PocketFeed, Restrictor, RestrictorKind, Support,
    ThrustBearing, ThrustModel,
};
use bearing_geometry::NewtonOptions;
use reynolds_core::Cavitation;

const MU: f64 = 0.03;

fn tilting(circ: f64) -> ThrustBearing {
    ThrustBearing::new(
        6,
        40f64.to_radians(),
        0.05,
        0.1,
        Support::Tilting {
            radial: 0.5,
            circumferential: circ,
            pivot: PivotKind::Point,
        },
    )
    .unwrap()
}

fn capillary() -> Restrictor {
    Restrictor::Capillary {
        diameter_m: 0.8e-3,
        length_m: 0.05,
    }
}

fn pocket(r: Restrictor, ps: f64, design: Option<f64>) -> Pocket {
    Pocket::new([0.3, 0.7], [0.3, 0.7], 0.5e-3)
        .unwrap()
        .fed(PocketFeed::new(ps, r, design).unwrap())
}

fn model(b: ThrustBearing, p: &[Pocket], n: usize) -> ThrustModel {
    ThrustModel::with_pockets(b, p, n, n, Cavitation::SwiftStieber).unwrap()
}

fn rest() -> Operating {
    Operating::new(MU, 0.0).unwrap()
}

/// Mass balance of the fed pad, at rest and running: restrictor flow plus the flow entering
/// at the leading edges equals the flow leaving at the trailing edges and the two arcs
/// (the solver-unit conversion of the restrictor flow, `q_u w`, checked).
#[test]
fn fed_pad_conserves_mass() {
    let m = model(tilting(0.6), &[pocket(capillary(), 2e6, None)], 31);
    let nw = NewtonOptions::default();
    for op in [Operating::new(MU, 300.0).unwrap(), rest()] {
        let t = m.at_film(30e-6, &op, 1.0, &nw).unwrap();
        let o = t.outputs;
        let out = o.flow_trailing_m3_per_s + o.flow_inner_m3_per_s + o.flow_outer_m3_per_s;
        let inflow = o.flow_supply_m3_per_s + o.flow_in_m3_per_s;
        eprintln!(
            "speed {}: supply {:.6e}, in {:.6e}, out {:.6e} m^3/s, pocket {:.4e} Pa, load {:.2} N",
            op.speed_rad_s,
            o.flow_supply_m3_per_s,
            o.flow_in_m3_per_s,
            out,
            o.pocket_pressure_pa,
            o.load_n
        );
        assert!((inflow - out).abs() < 1e-9 * inflow, "{inflow} vs {out}");
        // The capillary law: Q = g (Ps - Pr) per pad.
        let g = std::f64::consts::PI * 0.8e-3f64.powi(4) / (128.0 * MU * 0.05);
        let q = 6.0 * g * (2e6 - o.pocket_pressure_pa);
        assert!((q / o.flow_supply_m3_per_s - 1.0).abs() < 1e-9, "{q}");
    }
}

