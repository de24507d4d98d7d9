//! Config shapes that serde alone lets through: unknown keys inside an internally tagged
//! table (a pivot), and a struct written as an array (`grid = [40, 20]`). Each must be refused
//! with a message that names the key.

use tablegen::ConfigError;

fn tilting(pivot: &str, solver: &str) -> String {
    format!(
        r#"
[bearing]
type = "tilting-pad"
length-to-diameter = 0.5
pads = {{ count = 4, arc-deg = 72.0, offset = 0.5, preload = 0.25 }}
{pivot}
[operating]
diameter-m = 0.1
clearance-m = 1.0e-4
viscosity-pa-s = 0.02
speed-rpm = 3000.0
[sweep]
sommerfeld = [1.0]
[solver]
{solver}
[output]
name = "t"
"#
    )
}

fn parse_error(text: &str) -> String {
    match tablegen::parse(text) {
        Err(ConfigError::Parse(m)) => m,
        other => panic!("expected a parse error, got {other:?}"),
    }
}

#[test]
fn unknown_keys_of_a_pivot_are_refused() {
    for (pivot, bad) in [
        (
            r#"pivot = { type = "rigid", anything = "goes" }"#,
            "anything",
        ),
        (
            r#"pivot = { type = "flexible", stiffness-n-per-m = 1e6, colour = 1 }"#,
            "colour",
        ),
        (
            r#"pivot = { type = "chamber", membrane-stiffness-n-per-m = 1e6, area-m2 = 1e-3, stiffness-n-per-m = 1.0 }"#,
            "stiffness-n-per-m",
        ),
        (
            r#"pad-overrides = [{ pad = 2, pivot = { type = "rigid", damping-n-s-per-m = 5.0 } }]"#,
            "damping-n-s-per-m",
        ),
    ] {
        let m = parse_error(&tilting(pivot, ""));
        assert!(
            m.contains(&format!("unknown field `{bad}`")),
            "{pivot}: {m}"
        );
    }
    // The same pivots without the stray key are accepted.
    for pivot in [
        r#"pivot = { type = "rigid" }"#,
        r#"pivot = { type = "flexible", stiffness-n-per-m = 1e6, damping-n-s-per-m = 10.0 }"#,
        r#"pad-overrides = [{ pad = 2, pivot = { type = "flexible", stiffness-n-per-m = 1e6 } }]"#,
    ] {
        tablegen::parse(&tilting(pivot, "")).unwrap_or_else(|e| panic!("{pivot}: {e}"));
    }
}

#[test]
fn a_grid_written_as_an_array_is_refused() {
    let m = parse_error(&tilting("", "grid = [40, 20]"));
    assert!(m.contains("grid") && m.contains("expected a table"), "{m}");
    let plan =
        tablegen::parse(&tilting("", "grid = { circumferential = 40, axial = 20 }")).unwrap();
    assert_eq!((plan.grid.circumferential, plan.grid.axial), (40, 20));
}

#[test]
fn a_pressure_feedback_gain_outside_active_mode_is_refused() {
    let text = include_str!("../../../configs/active_tpjb_4pad_chamber.toml");
    assert!(text.contains("mode = \"active\"") && text.contains("gain-pressure = [0.0, -2.0e-7]"));
    tablegen::parse(text).unwrap();
    // In passive mode the P and D gains are refused; so is the pressure-feedback gain, which
    // would do nothing.
    let passive = text
        .replace("mode = \"active\"", "mode = \"passive\"")
        .replace("gain-p = ", "# gain-p = ")
        .replace("gain-d = ", "# gain-d = ");
    for (text, key) in [
        (passive.clone(), "sweep.gain-pressure"),
        (
            passive
                .replace("gain-pressure = [0.0, -2.0e-7]", "")
                .replace("valve = { ", "valve = { pressure-gain-v-per-pa = 1.0e-7, "),
            "active.valve.pressure-gain-v-per-pa",
        ),
    ] {
        match tablegen::parse(&text) {
            Err(ConfigError::Rule { key: k, rule }) => {
                assert_eq!(k, key, "{rule}");
                assert!(rule.contains("active.mode = \"active\""), "{rule}");
            }
            other => panic!("{key}: {other:?}"),
        }
    }
}

fn rule_error(text: &str) -> (String, String) {
    match tablegen::parse(text) {
        Err(ConfigError::Rule { key, rule }) => (key, rule),
        other => panic!("expected a rule error, got {other:?}"),
    }
}

#[test]
fn huge_values_are_printed_compactly_in_messages() {
    // `{}` of 1e300 prints 301 digits.
    let text = tilting("", "").replace("sommerfeld = [1.0]", "sommerfeld = [1.0, 1e300]");
    let (key, rule) = rule_error(&text);
    assert_eq!(key, "sweep.sommerfeld");
    assert!(rule.ends_with("got 1e300") && rule.len() < 80, "{rule}");
    let text = tilting("", "").replace("preload = 0.25", "preload = 1e300");
    let (key, rule) = rule_error(&text);
    assert_eq!(key, "bearing.pads.preload");
    assert!(rule.ends_with("got 1e300"), "{rule}");
}

#[test]
fn an_output_name_too_long_for_its_files_is_refused() {
    let max = tablegen::config::common::MAX_NAME_BYTES;
    // The longest file: `.<name>.shard-K-of-N.h5.tmp-<pid>-<n>` with 20-digit K, N, n and
    // a 10-digit process id fits 255 bytes at the limit.
    let longest = format!(
        ".{0}.shard-{1}-of-{1}.h5.tmp-{2}-{1}",
        "n".repeat(max),
        usize::MAX,
        u32::MAX
    );
    assert!(longest.len() <= 255, "{}", longest.len());
    let named = |n: usize| {
        tilting("", "").replace("name = \"t\"", &format!("name = \"{}\"", "n".repeat(n)))
    };
    tablegen::parse(&named(max)).unwrap();
    let (key, rule) = rule_error(&named(240));
    assert_eq!(key, "output.name");
    assert!(
        rule.contains(&format!("at most {max} characters")),
        "{rule}"
    );
}

#[test]
fn counts_have_an_upper_bound() {
    let (key, rule) = rule_error(&tilting("", "max-iterations = 1000000000"));
    assert_eq!(key, "solver.max-iterations");
    assert!(rule.contains("between 1 and 1000"), "{rule}");
    tablegen::parse(&tilting("", "max-iterations = 1000")).unwrap();
}

#[test]
fn values_the_model_could_not_be_built_from_are_refused_at_validation() {
    // An orifice of 1e-9 m covered no grid node ("cannot set up the bearing model"); a
    // chamber of 1e300 m^2 made the equilibrium search run forever.
    let active = include_str!("../../../configs/active_tpjb_4pad_lbp.toml");
    let (key, rule) = rule_error(&active.replace("diameter-m = 2.0e-3", "diameter-m = 1e-9"));
    assert_eq!(key, "active.orifices[0].diameter-m", "{rule}");
    let chamber = include_str!("../../../configs/tpjb_4pad_chamber.toml");
    let (key, rule) = rule_error(&chamber.replace("area-m2 = 4.0e-4", "area-m2 = 1e300"));
    assert_eq!(key, "bearing.pivot.area-m2", "{rule}");
}

#[test]
fn length_to_diameter_has_a_range() {
    // L/D = 1e-300 was accepted and failed only when the model was built ("axial coefficient
    // (D/L)^2 must be positive and finite, got inf"), found by tests/fuzz_config.rs.
    let plain = include_str!("../../../configs/plain_ld1.toml");
    for bad in ["1e-300", "0.001", "1000.0"] {
        let (key, rule) = rule_error(&plain.replace(
            "length-to-diameter = 1.0",
            &format!("length-to-diameter = {bad}"),
        ));
        assert_eq!(key, "bearing.length-to-diameter", "{rule}");
        assert!(rule.contains("[0.01, 100]"), "{rule}");
    }
    tablegen::parse(&plain.replace("length-to-diameter = 1.0", "length-to-diameter = 0.01"))
        .unwrap();
}
