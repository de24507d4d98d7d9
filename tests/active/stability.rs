//! `wfr` and `mcrit` of an active table row follow Lund's closed forms.

use super::*;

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
