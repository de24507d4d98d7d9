//! Orifice resolution: grid refinement converges, and an orifice off the mid-plane needs
//! the full length.

use super::*;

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
