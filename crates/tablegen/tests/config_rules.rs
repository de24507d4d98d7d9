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
