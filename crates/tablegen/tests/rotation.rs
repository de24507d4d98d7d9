//! `operating.rotation = "y-to-x"`: a machine turning the other way. The layout stays where
//! the config puts it; the table (same frame) must be the mirror image y -> -y of the
//! mirrored bearing turning from x towards y: attitude and cross-coupled terms change sign,
//! direct terms, films, loads, flows and stability do not.

use tablegen::Table;

/// The mirrored layout is sampled at angles that differ by whole turns: equal to rounding.
const SAME: f64 = 1e-9;

mod support;
use support::{col, sweep};

/// Columns even and odd under the mirror y -> -y.
const EVEN: [&str; 13] = [
    "eccentricity",
    "hmin",
    "pmax",
    "friction",
    "flow_in",
    "flow_side",
    "kxx",
    "kyy",
    "cxx",
    "cyy",
    "wfr",
    "mcrit",
    "kxx_n_per_m",
];
const ODD: [&str; 6] = ["attitude_deg", "kxy", "kyx", "cxy", "cyx", "kxy_n_per_m"];

fn assert_mirrored(turned: &Table, reference: &Table, what: &str) {
    let largest = |q: &str| col(reference, q).iter().fold(0.0f64, |a, b| a.max(b.abs()));
    let (scale, scale_n_per_m) = (largest("kxx"), largest("kxx_n_per_m"));
    for (names, sign) in [(&EVEN[..], 1.0), (&ODD[..], -1.0)] {
        for q in names {
            for (r, (a, b)) in col(turned, q).iter().zip(col(reference, q)).enumerate() {
                let tol = SAME
                    * if q.starts_with('k') || q.starts_with('c') {
                        scale
                    } else {
                        b.abs().max(1.0)
                    };
                let tol = if q.ends_with("_n_per_m") {
                    SAME * scale_n_per_m
                } else {
                    tol
                };
                let want = sign * b;
                if want.is_infinite() {
                    assert_eq!(*a, want, "{what}: {q} row {r}");
                } else {
                    assert!(
                        (a - want).abs() <= tol,
                        "{what}: {q} row {r}: {a} vs {want}"
                    );
                }
            }
        }
    }
    // The odd columns are not zero: the check has something to check.
    let odd = ["attitude_deg", "kxy", "kyx"]
        .map(|q| col(reference, q).iter().fold(0.0f64, |a, b| a.max(b.abs())));
    assert!(
        odd.iter().any(|&x| x > 1e-3),
        "{what}: largest |attitude|, |kxy|, |kyx| {odd:?}"
    );
}

const OPERATING: &str =
    "diameter-m = 0.1\nclearance-m = 1.0e-4\nviscosity-pa-s = 0.02\nspeed-rpm = 3000.0";

fn grooved(rotation: &str) -> String {
    format!(
        r#"
[bearing]
type = "plain"
length-to-diameter = 0.5
grooves = {{ count = 2, width-deg = 20.0, first-center-deg = 90.0 }}
[operating]
{OPERATING}
rotation = "{rotation}"
[sweep]
sommerfeld = [2.0, 0.5, 0.1]
[solver]
grid = {{ circumferential = 30, axial = 10 }}
[output]
name = "t"
"#
    )
}

#[test]
fn symmetric_bearing_turning_the_other_way_is_its_mirror_image() {
    let turned = sweep(&grooved("y-to-x"));
    let reference = sweep(&grooved("x-to-y"));
    assert_mirrored(&turned, &reference, "two-axial-groove bearing");
}

fn tilting(offset: f64, first_pivot_deg: f64, rotation: &str) -> String {
    format!(
        r#"
[bearing]
type = "tilting-pad"
length-to-diameter = 0.5
pads = {{ count = 4, arc-deg = 72.0, offset = {offset}, preload = 0.25, first-pivot-deg = {first_pivot_deg} }}
[operating]
{OPERATING}
rotation = "{rotation}"
[sweep]
sommerfeld = [1.0, 0.25]
frequency-ratio = [0.5, 1.0]
[solver]
grid = {{ circumferential = 20, axial = 8 }}
[output]
name = "t"
"#
    )
}

#[test]
fn offset_pivot_bearing_turning_the_other_way_is_the_mirrored_bearing_mirrored() {
    // Pivots at 0.6 of the arc from the edge at the smaller angle, the first at 30 deg (an
    // arrangement that is not its own mirror image, so the load couples x and y). Turning
    // from y to x the oil meets the pads from the other edge: the mirror image has its
    // pivots at 0.4 from its leading edge, at -30, -120, -210, -300 deg: the reference with
    // its first pivot at -30 deg, whose pad 1, 4, 3, 2 are the mirrored pads 1, 2, 3, 4.
    let turned = sweep(&tilting(0.6, 30.0, "y-to-x"));
    let reference = sweep(&tilting(0.4, -30.0, "x-to-y"));
    assert_mirrored(&turned, &reference, "4-pad bearing, pivot offset 0.6");
    for (k, j) in [(1, 1), (2, 4), (3, 3), (4, 2)] {
        let (a, b) = (
            col(&turned, &format!("tilt_{k}")),
            col(&reference, &format!("tilt_{j}")),
        );
        for (x, y) in a.iter().zip(&b) {
            assert!(
                (x + y).abs() <= SAME * y.abs().max(1e-3),
                "tilt_{k}: {x} vs -{y}"
            );
        }
    }
    // And it is not the same bearing as turning x to y with offset 0.6.
    let same_way = sweep(&tilting(0.6, 30.0, "x-to-y"));
    let (a, b) = (col(&turned, "kxx"), col(&same_way, "kxx"));
    assert!(
        (a[0] - b[0]).abs() > 1e-3 * b[0].abs(),
        "kxx {} vs {}",
        a[0],
        b[0]
    );
}

fn active(rotation: &str, offset: f64, position: f64, valves: &str) -> String {
    format!(
        r#"
[bearing]
type = "tilting-pad"
length-to-diameter = 0.5
pads = {{ count = 4, arc-deg = 80.0, offset = {offset}, preload = 0.25, first-pivot-deg = 45.0 }}
[operating]
diameter-m = 0.1
clearance-m = 5.556e-5
viscosity-pa-s = 0.03
speed-rpm = 2400.0
rotation = "{rotation}"
[active]
mode = "active"
orifice = {{ position = {position}, zbar = 0.0, diameter-m = 2.0e-3, length-m = 2.0e-2 }}
valve = {{ gain-m3-per-s-per-v = 4.0e-5, natural-frequency-hz = 400.0, damping-ratio = 0.7, pressure-flow-m3-per-s-per-pa = 2.0e-12, leakage-m3-per-s-per-pa = 1.0e-12 }}
valves = [{valves}]
[sweep]
sommerfeld = [2.0, 1.0]
supply-pressure-pa = [2.0e6]
frequency-ratio = [0.5, 1.0]
gain-p = [0.0, 1.5e4]
gain-d = [0.0, 20.0]
[solver]
grid = {{ circumferential = 20, axial = 20 }}
tolerance = 1e-10
max-iterations = 100
[output]
name = "t"
"#
    )
}

#[test]
fn actively_lubricated_bearing_turning_the_other_way_is_the_mirrored_bearing_mirrored() {
    // Pivots at 0.45 of the arc, orifices at 0.55, valve 1 sensing along 90 deg
    // (cross-coupled feedback): nothing is its own mirror image. Pads at 45, 135, 225, 315
    // deg; the mirror image has pad k at -45 - 90 (k - 1) deg, the reference's pad 5 - k,
    // with pivots at 0.55 and orifices at 0.45 from the leading edge, valve axes and the
    // sensor axis negated and their ports renumbered. (Turning from x to y, this hybrid
    // bearing with pivots behind the middle, 0.45, finds no equilibrium: the mirror pair is
    // chosen so that the bearing turning the other way has its pivots past the middle.)
    let turned = sweep(&active(
        "y-to-x",
        0.45,
        0.55,
        "{ axis-deg = 45.0, sensor-axis-deg = 90.0, port-a-pad = 1, port-b-pad = 3 }, { axis-deg = 135.0, port-a-pad = 2, port-b-pad = 4 }",
    ));
    let reference = sweep(&active(
        "x-to-y",
        0.55,
        0.45,
        "{ axis-deg = -45.0, sensor-axis-deg = -90.0, port-a-pad = 4, port-b-pad = 2 }, { axis-deg = -135.0, port-a-pad = 3, port-b-pad = 1 }",
    ));
    assert_mirrored(&turned, &reference, "actively lubricated 4-pad bearing");
    for q in [
        "port_pressure_1a",
        "port_pressure_1b",
        "port_pressure_2a",
        "port_pressure_2b",
    ] {
        for (a, b) in col(&turned, q).iter().zip(col(&reference, q)) {
            assert!((a - b).abs() <= SAME * b.abs().max(1.0), "{q}: {a} vs {b}");
        }
    }
    // The gains change the coefficients (the controller is in the check).
    let kxx = col(&reference, "kxx");
    assert!(
        kxx.iter()
            .any(|&k| (k - kxx[0]).abs() > 1e-3 * kxx[0].abs()),
        "kxx {kxx:?}"
    );
}
