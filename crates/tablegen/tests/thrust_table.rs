//! The thrust-pad table is a thin wrapper: its values are those of `bearing-geometry`'s
//! thrust model solved directly on the same grid (bit for bit), its load number is the
//! group stated in `family::thrust` computed from its own columns, and the journal configs
//! keep their `[operating]` rules.

mod support;

use bearing_geometry::thrust::{Operating, PivotKind, Support, ThrustBearing, ThrustModel};
use bearing_geometry::NewtonOptions;
use reynolds_core::Cavitation;
use support::{col, sweep};

const CONFIG: &str = include_str!("../../../configs/thrust_8pad_tilting.toml");

/// The bundled tilting bearing as the library builds it.
fn bundled() -> ThrustBearing {
    ThrustBearing::new(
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
    .unwrap()
}

#[test]
fn table_rows_are_the_model_solved_directly() {
    let t = sweep(CONFIG);
    let plan = tablegen::parse(CONFIG).unwrap();
    let model = ThrustModel::new(bundled(), 30, 30, Cavitation::SwiftStieber).unwrap();
    let newton = plan.newton;
    let (speed, load, nu) = (
        col(&t, "speed_rpm"),
        col(&t, "load_n"),
        col(&t, "freq_ratio"),
    );
    // Rows 0..27: check the first point of each speed and its three frequencies.
    for row in [0usize, 1, 2, 9, 10, 11, 24, 25, 26] {
        let op = Operating::new(0.03, speed[row] * std::f64::consts::PI / 30.0).unwrap();
        // The sweep solves at the point's first frequency ratio, then reduces at each.
        let p = model.for_load(load[row], &op, 0.5, &newton).unwrap();
        let c = model
            .collar_coefficients(&p.matrices, nu[row], &op)
            .unwrap();
        let o = p.outputs;
        for (name, want) in [
            ("hmin_m", o.hmin_m),
            ("hpivot_m", o.hpivot_m),
            ("pmax_pa", o.pmax_pa),
            ("friction_power_w", o.friction_power_w),
            ("flow_in_m3_per_s", o.flow_in_m3_per_s),
            ("kzz_n_per_m", c.k[0][0]),
            ("czz_n_s_per_m", c.c[0][0]),
            ("k_phix_phix_n_m_per_rad", c.k[1][1]),
            ("c_phiy_phiy_n_m_s_per_rad", c.c[2][2]),
            ("k_phix_phiy", c.k[1][2]),
            ("c_z_phix", c.c[0][1]),
        ] {
            assert_eq!(col(&t, name)[row], want, "row {row}: {name}");
        }
    }
}

#[test]
fn load_number_is_the_stated_group() {
    let t = sweep(CONFIG);
    let b = bundled();
    let rm = 0.5 * (b.inner_m + b.outer_m);
    let (speed, load, hmin) = (col(&t, "speed_rpm"), col(&t, "load_n"), col(&t, "hmin_m"));
    let n = col(&t, "load_number");
    for r in 0..t.len() {
        let u = speed[r] * std::f64::consts::PI / 30.0 * rm;
        let (l, w) = (b.arc_rad * rm, b.outer_m - b.inner_m);
        let want = load[r] / 8.0 * hmin[r] * hmin[r] / (0.03 * u * l * l * w);
        // The group takes the load the film carries, the axis the target: they agree to the
        // load Newton's tolerance (1e-9 on ln W; 1e-8 allowed).
        assert!(
            (n[r] - want).abs() <= 1e-8 * want,
            "row {r}: {} vs {want}",
            n[r]
        );
    }
    // A finite sector pad carries less than the infinitely wide plane slider of the same
    // film ratio, and far more than nothing: 0 < load number < 0.16 (the wide slider's
    // optimum, `6 (ln a - 2 (a - 1)/(a + 1)) / (a - 1)^2` at a = 2.2).
    assert!(n[0] > 0.0 && n[0] < 0.16, "{}", n[0]);
}

#[test]
fn fixed_pads_with_a_pocket_make_a_table() {
    let text = include_str!("../../../configs/thrust_6pad_taper_land.toml").replacen(
        "land-fraction = 0.2 }",
        "land-fraction = 0.2 }\npockets = [{ radial = [0.3, 0.7], circumferential = [0.5, 0.75], depth-m = 2.0e-4 }]",
        1,
    );
    let plain = sweep(include_str!("../../../configs/thrust_6pad_taper_land.toml"));
    let pocket = sweep(&text);
    // A deep recess over the taper end at equal load lowers the friction (docs/thrust.md).
    let (a, b) = (
        col(&plain, "friction_power_w"),
        col(&pocket, "friction_power_w"),
    );
    for r in 0..a.len() {
        assert!(b[r] < a[r], "row {r}: {} with the pocket vs {}", b[r], a[r]);
    }
}

#[test]
fn journal_operating_still_needs_the_diameter() {
    let text = r#"
[bearing]
type = "plain"
length-to-diameter = 0.5
[operating]
clearance-m = 1.0e-4
viscosity-pa-s = 0.02
[sweep]
speed-rpm = [3000.0]
load-n = [1000.0]
[output]
name = "x"
"#;
    let e = tablegen::parse(text).unwrap_err().to_string();
    assert!(e.contains("diameter-m"), "{e}");
    let ok = text.replace("[operating]", "[operating]\ndiameter-m = 0.1");
    assert!(tablegen::parse(&ok).is_ok());
}

#[test]
fn thrust_newton_options_are_the_plan_s() {
    // The plan's Newton options reach the solver (defaults unless [solver] sets them).
    let plan = tablegen::parse(CONFIG).unwrap();
    assert_eq!(plan.newton, NewtonOptions::default());
    assert_eq!(plan.bearing_kind, "thrust-pad");
    assert_eq!(plan.family.unknowns(), ["z", "phix", "phiy"]);
    // The family's row kind and the list [operating] is read by agree.
    assert_eq!(plan.family.row_kind(), tablegen::family::RowKind::Own);
    assert!(tablegen::config::OWN_ROWS.contains(&plan.bearing_kind.as_str()));
    let journal = tablegen::parse(include_str!("../../../configs/plain_ld1.toml")).unwrap();
    assert_eq!(
        journal.family.row_kind(),
        tablegen::family::RowKind::Journal
    );
    assert!(!tablegen::config::OWN_ROWS.contains(&journal.bearing_kind.as_str()));
}
