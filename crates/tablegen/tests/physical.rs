//! Tables over physical operating points (`sweep.speed-rpm` x `sweep.load-n`,
//! `sweep.frequency-hz`) and the dimensional columns: each checked against the
//! dimensionless table it must equal, with the scales written out here independently of
//! the library (DESIGN.md's groups: S = mu N L D (R/C)^2 / W, K = k C / W,
//! B = b C Omega / W).

use std::f64::consts::PI;
use tablegen::ConfigError;

/// The physical bearing of these tests: D = 0.1 m, C = 0.1 mm, mu = 0.02 Pa s, L/D = 0.5.
const D: f64 = 0.1;
const C: f64 = 1.0e-4;
const MU: f64 = 0.02;
const LD: f64 = 0.5;

/// Two values the same computation reaches by another order of floating-point operations.
const SAME: f64 = 1e-9;

fn close(got: f64, want: f64, rel: f64, what: &str) {
    assert!(
        (got - want).abs() <= rel * want.abs().max(1e-300),
        "{what}: got {got}, want {want} (rel {:e})",
        ((got - want) / want).abs()
    );
}

mod support;
use support::{col, sweep};

fn grooved(operating: &str, sweep: &str) -> String {
    format!(
        r#"
[bearing]
type = "plain"
length-to-diameter = {LD}
grooves = {{ count = 2, width-deg = 20.0, first-center-deg = 90.0 }}
[operating]
diameter-m = {D}
clearance-m = {C}
viscosity-pa-s = {MU}
{operating}
[sweep]
{sweep}
[solver]
grid = {{ circumferential = 30, axial = 10 }}
[output]
name = "t"
"#
    )
}

fn sommerfeld(n_rpm: f64, w: f64) -> f64 {
    let r = 0.5 * D;
    MU * (n_rpm / 60.0) * (LD * D) * D * (r / C).powi(2) / w
}

const DIMENSIONLESS: [&str; 16] = [
    "sommerfeld",
    "eccentricity",
    "attitude_deg",
    "hmin",
    "pmax",
    "friction",
    "flow_in",
    "flow_side",
    "kxx",
    "kxy",
    "kyx",
    "kyy",
    "cxx",
    "cxy",
    "cyx",
    "cyy",
];

#[test]
fn speed_load_table_equals_the_sommerfeld_table_point_by_point() {
    let speeds = [1500.0, 4000.0];
    let loads = [800.0, 3000.0, 12000.0];
    let t = sweep(&grooved(
        "",
        "speed-rpm = [1500.0, 4000.0]\nload-n = [800.0, 3000.0, 12000.0]",
    ));
    assert_eq!(
        t.axes.iter().map(|a| a.name.as_str()).collect::<Vec<_>>(),
        ["speed_rpm", "load_n", "freq_ratio"]
    );
    for (i, &n) in speeds.iter().enumerate() {
        // The same speed's points as a Sommerfeld table at that speed.
        let s: Vec<f64> = loads.iter().map(|&w| sommerfeld(n, w)).collect();
        let list = s
            .iter()
            .map(|x| format!("{x:e}"))
            .collect::<Vec<_>>()
            .join(", ");
        let reference = sweep(&grooved(
            &format!("speed-rpm = {n:?}"),
            &format!("sommerfeld = [{list}]"),
        ));
        for (j, &w) in loads.iter().enumerate() {
            let row = i * loads.len() + j;
            for q in DIMENSIONLESS {
                close(
                    col(&t, q)[row],
                    col(&reference, q)[j],
                    SAME,
                    &format!("{q} at {n} rpm, {w} N"),
                );
            }
            for q in [
                "kxx_n_per_m",
                "cyy_n_s_per_m",
                "hmin_m",
                "pmax_pa",
                "friction_power_w",
            ] {
                close(
                    col(&t, q)[row],
                    col(&reference, q)[j],
                    SAME,
                    &format!("{q} at {n} rpm, {w} N"),
                );
            }
            close(
                col(&reference, "load_n")[j],
                w,
                SAME,
                "load_n of the Sommerfeld table",
            );
        }
    }
}

#[test]
fn dimensional_columns_are_the_dimensionless_ones_times_their_scales() {
    let t = sweep(&grooved(
        "",
        "speed-rpm = [3000.0]\nload-n = [2500.0, 9000.0]",
    ));
    let (r, l) = (0.5 * D, LD * D);
    let omega = 3000.0 * PI / 30.0;
    for (row, w) in [2500.0, 9000.0].into_iter().enumerate() {
        close(
            col(&t, "sommerfeld")[row],
            sommerfeld(3000.0, w),
            SAME,
            "S of the pair",
        );
        for (dim, k) in [
            ("kxx_n_per_m", "kxx"),
            ("kxy_n_per_m", "kxy"),
            ("kyx_n_per_m", "kyx"),
            ("kyy_n_per_m", "kyy"),
        ] {
            close(col(&t, dim)[row], col(&t, k)[row] * w / C, SAME, dim);
        }
        for (dim, b) in [
            ("cxx_n_s_per_m", "cxx"),
            ("cxy_n_s_per_m", "cxy"),
            ("cyx_n_s_per_m", "cyx"),
            ("cyy_n_s_per_m", "cyy"),
        ] {
            close(
                col(&t, dim)[row],
                col(&t, b)[row] * w / (C * omega),
                SAME,
                dim,
            );
        }
        close(
            col(&t, "eccentricity_m")[row],
            col(&t, "eccentricity")[row] * C,
            SAME,
            "e",
        );
        close(
            col(&t, "hmin_m")[row],
            col(&t, "hmin")[row] * C,
            SAME,
            "hmin",
        );
        close(
            col(&t, "pmax_pa")[row],
            col(&t, "pmax")[row] * w / (l * D),
            SAME,
            "pmax",
        );
        // friction = (R/C) f, power = f W Omega R.
        let f = col(&t, "friction")[row] * C / r;
        close(
            col(&t, "friction_power_w")[row],
            f * w * omega * r,
            SAME,
            "friction power",
        );
        // flow_in = Q / (R C N L).
        let q = col(&t, "flow_in")[row] * r * C * (3000.0 / 60.0) * l;
        close(col(&t, "flow_in_m3_per_s")[row], q, SAME, "flow");
    }
}

fn tilting(operating: &str, sweep: &str) -> String {
    format!(
        r#"
[bearing]
type = "tilting-pad"
length-to-diameter = {LD}
pads = {{ count = 4, arc-deg = 72.0, offset = 0.5, preload = 0.25, load = "between-pads" }}
pad-mass-kg = 0.4
pad-inertia-kg-m2 = 2.0e-4
[operating]
diameter-m = {D}
clearance-m = {C}
viscosity-pa-s = {MU}
pad-thickness-m = 0.015
{operating}
[sweep]
{sweep}
[solver]
grid = {{ circumferential = 16, axial = 8 }}
[output]
name = "t"
"#
    )
}

#[test]
fn frequency_hz_table_equals_the_frequency_ratio_table() {
    // 3000 rpm = 50 Hz: 25, 50, 100 Hz are the ratios 0.5, 1, 2 exactly.
    let hz = sweep(&tilting(
        "speed-rpm = 3000.0",
        "sommerfeld = [0.8, 0.3]\nfrequency-hz = [25.0, 50.0, 100.0]",
    ));
    let ratio = sweep(&tilting(
        "speed-rpm = 3000.0",
        "sommerfeld = [0.8, 0.3]\nfrequency-ratio = [0.5, 1.0, 2.0]",
    ));
    assert_eq!(hz.axes.last().unwrap().name, "frequency_hz");
    assert_eq!(col(&hz, "freq_ratio"), [0.5, 1.0, 2.0, 0.5, 1.0, 2.0]);
    for q in DIMENSIONLESS
        .iter()
        .chain(&["wfr", "mcrit", "kxx_n_per_m", "cxx_n_s_per_m"])
    {
        assert_eq!(col(&hz, q), col(&ratio, q), "{q}");
    }
    // The pad inertia makes the coefficients depend on frequency (the test means something).
    let kxx = col(&ratio, "kxx");
    assert!((kxx[0] - kxx[2]).abs() > 1e-6 * kxx[0].abs(), "kxx {kxx:?}");
}

#[test]
fn speed_bound_bearing_over_speed_equals_its_tables_at_each_speed() {
    // Pad inertia: the dimensionless coefficients depend on the speed itself, so each speed
    // of the axis needs its own model; the table must equal one sweep per speed.
    let loads = "load-n = [1500.0, 6000.0]";
    let t = sweep(&tilting(
        "",
        &format!("speed-rpm = [2000.0, 8000.0]\n{loads}\nfrequency-hz = [40.0, 120.0]"),
    ));
    let mut previous: Option<Vec<f64>> = None;
    for (i, n) in [2000.0, 8000.0].into_iter().enumerate() {
        let one = sweep(&tilting(
            &format!("speed-rpm = {n:?}"),
            &format!("{loads}\nfrequency-hz = [40.0, 120.0]"),
        ));
        let rows = 4; // 2 loads x 2 frequencies
        for q in DIMENSIONLESS
            .iter()
            .chain(&["freq_ratio", "kxy_n_per_m", "cyy_n_s_per_m"])
        {
            let got = &col(&t, q)[i * rows..(i + 1) * rows];
            assert_eq!(got, &col(&one, q)[..], "{q} at {n} rpm");
        }
        let kxx = col(&one, "kxx");
        if let Some(p) = previous.replace(kxx.clone()) {
            assert_ne!(p, kxx, "the speed changes the dimensionless coefficients");
        }
    }
}

fn refused(text: &str, key: &str, rule: &str) {
    match tablegen::parse(text) {
        Err(ConfigError::Rule { key: k, rule: r }) => {
            assert_eq!(k, key, "{r}");
            assert!(r.contains(rule), "{key}: {r}");
        }
        other => panic!("expected {key}: {rule}, got {other:?}"),
    }
}

#[test]
fn bad_physical_axes_name_the_key_and_the_rule() {
    let no_op = grooved("", "load-n = [1.0]").replace("[operating]", "[unused]");
    assert!(matches!(
        tablegen::parse(&no_op),
        Err(ConfigError::Parse(_))
    ));
    let text = format!(
        r#"
[bearing]
type = "plain"
length-to-diameter = {LD}
[sweep]
load-n = [100.0]
speed-rpm = [1000.0]
[output]
name = "t"
"#
    );
    refused(&text, "sweep.load-n", "[operating]");
    refused(
        &grooved("", "load-n = [100.0]"),
        "sweep.speed-rpm",
        "running speed",
    );
    refused(
        &grooved(
            "speed-rpm = 1000.0",
            "speed-rpm = [1000.0]\nload-n = [100.0]",
        ),
        "sweep.speed-rpm",
        "not both",
    );
    refused(
        &grooved("", "speed-rpm = [1000.0]\nload-n = [100.0, -5.0]"),
        "sweep.load-n",
        "positive",
    );
    refused(
        &grooved("", "speed-rpm = [1000.0, 1000.0]\nload-n = [100.0]"),
        "sweep.speed-rpm",
        "repeat",
    );
    refused(
        &grooved("", "speed-rpm = [0.0]\nload-n = [100.0]"),
        "sweep.speed-rpm",
        "positive",
    );
    refused(
        &grooved("", "speed-rpm = [1000.0]\nsommerfeld = [1.0]"),
        "sweep.speed-rpm",
        "load-n",
    );
    refused(
        &grooved("", "sommerfeld = [1.0]\nload-n = [100.0]"),
        "sweep.load-n",
        "not two",
    );
    refused(
        &grooved("", "sommerfeld = [1.0]\nfrequency-hz = [10.0]"),
        "sweep.frequency-hz",
        "running speed",
    );
    refused(
        &grooved(
            "speed-rpm = 1000.0",
            "sommerfeld = [1.0]\nfrequency-hz = [10.0]\nfrequency-ratio = [1.0]",
        ),
        "sweep.frequency-hz",
        "not both",
    );
    refused(
        &grooved(
            "speed-rpm = 1000.0",
            "sommerfeld = [1.0]\nfrequency-hz = [-1.0]",
        ),
        "sweep.frequency-hz",
        ">= 0",
    );
    refused(
        &grooved("speed-rpm = -3.0", "sommerfeld = [1.0]"),
        "operating.speed-rpm",
        "positive",
    );
}
