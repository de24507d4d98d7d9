//! Issue 10, item 2: no row keeps the status "ok" with a NaN. The physical inputs that
//! overflowed (valve keys of 1e300, frequency ratios of 1e300 on tilting pads) are refused
//! with key and range; and whatever gets through, the table builder fails a valid-status row
//! with a non-finite value, naming its first such quantity.

use tablegen::{ConfigError, Plan};

fn config(name: &str) -> String {
    let path = format!("{}/../../configs/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

#[track_caller]
fn rule_of(text: &str) -> (String, String) {
    match tablegen::parse(text) {
        Err(ConfigError::Rule { key, rule }) => (key, rule),
        other => panic!("expected a rule error, got {other:?}"),
    }
}

#[test]
fn valve_keys_of_1e300_are_refused_with_key_and_range() {
    let text = config("active_tpjb_4pad_lbp");
    let valve = "valve = { gain-m3-per-s-per-v = 4.0e-5, natural-frequency-hz = 400.0, damping-ratio = 0.7, pressure-flow-m3-per-s-per-pa = 2.0e-12, leakage-m3-per-s-per-pa = 1.0e-12 }";
    assert!(text.contains(valve));
    for (key, from, to, range) in [
        (
            "gain-m3-per-s-per-v",
            "gain-m3-per-s-per-v = 4.0e-5",
            "gain-m3-per-s-per-v = 1e300",
            "(0, 1]",
        ),
        (
            "natural-frequency-hz",
            "natural-frequency-hz = 400.0",
            "natural-frequency-hz = 1e300",
            "(0, 100000]",
        ),
        (
            "damping-ratio",
            "damping-ratio = 0.7",
            "damping-ratio = 1e300",
            "(0, 100]",
        ),
        (
            "pressure-flow-m3-per-s-per-pa",
            "pressure-flow-m3-per-s-per-pa = 2.0e-12",
            "pressure-flow-m3-per-s-per-pa = 1e300",
            "[0, 1e-6]",
        ),
        (
            "line-capacitance-m3-per-pa",
            "leakage-m3-per-s-per-pa = 1.0e-12",
            "leakage-m3-per-s-per-pa = 1.0e-12, line-capacitance-m3-per-pa = 1e300",
            "[0, 1e-6]",
        ),
    ] {
        let (k, rule) = rule_of(&text.replace(from, to));
        assert_eq!(k, format!("active.valve.{key}"), "{rule}");
        assert!(
            rule.contains(range) && rule.ends_with("got 1e300"),
            "{key}: {rule}"
        );
    }
}

#[test]
fn frequencies_and_pressure_gains_beyond_their_ranges_are_refused() {
    let tpjb = config("tpjb_4pad_lbp");
    let line = tpjb
        .lines()
        .find(|l| l.starts_with("frequency-ratio"))
        .unwrap();
    let (k, rule) = rule_of(&tpjb.replace(line, "frequency-ratio = [1.0, 1e300]"));
    assert_eq!(k, "sweep.frequency-ratio", "{rule}");
    assert!(rule.contains("[0, 1000]"), "{rule}");
    let chamber = config("active_tpjb_4pad_chamber");
    for bad in ["inf", "1e300"] {
        let text = chamber.replace(
            "gain-pressure = [0.0, -2.0e-7]",
            &format!("gain-pressure = [{bad}]"),
        );
        assert_eq!(rule_of(&text).0, "sweep.gain-pressure");
    }
}

/// The first point of `plan`, solved.
fn solved_point(plan: &Plan) -> tablegen::row::PointRow {
    let speeds = plan.speeds_rad_s();
    let solver = plan.family.solver(plan.context(&speeds)).unwrap();
    solver.solve(&plan.point(0)).unwrap().0
}

#[test]
fn a_row_with_a_nan_coefficient_fails_naming_it() {
    let plan = tablegen::parse(&config("plain_ld1")).unwrap();
    let row = solved_point(&plan);
    let n = plan.n_equilibrium_points();
    let mut bad = row.clone();
    bad.statics.k[0][1] = f64::NAN;
    bad.statics.pmax = f64::INFINITY;
    // Stable for any rotor mass: mcrit = inf, wfr NaN (written 0), a result.
    let mut stable = row.clone();
    stable.statics.stability.mcrit = f64::INFINITY;
    stable.statics.stability.wfr = f64::NAN;
    let mut rows: Vec<Result<_, String>> = vec![Ok(row); n];
    rows[1] = Ok(bad);
    rows[2] = Ok(stable);
    let table = tablegen::sweep::build_table(&plan, &rows);
    // pmax comes before the coefficients in the table: the first non-finite quantity.
    assert_eq!(table.status[1], "non-finite result: pmax = inf");
    assert!(table.quantities.iter().all(|q| q.values[1].is_nan()));
    assert_eq!(
        (table.status[0].as_str(), table.status[2].as_str()),
        ("ok", "ok")
    );
    let mcrit = table.quantities.iter().find(|q| q.name == "mcrit").unwrap();
    assert_eq!(mcrit.values[2], f64::INFINITY);
    assert_eq!(table.failed_points(), 1);
}
