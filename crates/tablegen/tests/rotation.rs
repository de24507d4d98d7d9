//! `operating.rotation = "y-to-x"`: a machine turning the other way. The layout stays where
//! the config puts it; the table (same frame) must be the mirror image y -> -y of the
//! mirrored bearing turning from x towards y: attitude and cross-coupled terms change sign,
//! direct terms, films, loads, flows and stability do not.

use tablegen::Table;

/// The mirrored layout is sampled at angles that differ by whole turns: equal to rounding.
const SAME: f64 = 1e-9;

fn sweep(text: &str) -> Table {
    let plan = tablegen::parse(text).unwrap_or_else(|e| panic!("{e}\n{text}"));
    let r = tablegen::run(&plan, &|| {}).unwrap();
    assert!(r.failures.is_empty(), "failures {:?}", r.failures);
    r.table
}

fn col(t: &Table, name: &str) -> Vec<f64> {
    (0..t.len())
        .map(|r| {
            t.value(name, r)
                .unwrap_or_else(|| panic!("no value {name}"))
        })
        .collect()
}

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
    let scale = col(reference, "kxx")
        .iter()
        .fold(0.0f64, |a, b| a.max(b.abs()));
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
                    SAME * b.abs().max(1.0)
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
        odd.iter().all(|&x| x > 1e-3),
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

#[test]
fn rotation_with_active_lubrication_is_refused_with_the_key() {
    let text = include_str!("../../../configs/active_tpjb_4pad_lbp.toml")
        .replace("[operating]\n", "[operating]\nrotation = \"y-to-x\"\n");
    match tablegen::parse(&text) {
        Err(tablegen::ConfigError::Rule { key, rule }) => {
            assert_eq!(key, "operating.rotation");
            assert!(rule.contains("active lubrication"), "{rule}");
        }
        other => panic!("{other:?}"),
    }
}
