//! Issue 14, tables: JFO tables against the Swift-Stieber tables of the same points
//! (docs/jfo.md, "Tables").
//!
//! - Lund & Thomsen's loaded land alone (a 160-degree partial arc centred on the load line,
//!   ambient edges): its cavity runs into the trailing edge, where the two models share the
//!   rupture condition and no film re-forms, so the JFO table equals the Swift-Stieber one.
//! - The whole two-groove bearing: the unloaded land diverges from its groove; JFO carries the
//!   groove's oil through it without pressure, Swift-Stieber re-forms a small hump out of
//!   nothing, and the equilibria differ by a physical amount that does not shrink with the
//!   grid.

mod support;
use support::{col, sweep};

const SOMMERFELD: &str = "[2.03, 0.5, 0.151, 0.086]";

fn config(bearing: &str, cavitation: &str, grid: (usize, usize)) -> String {
    format!(
        r#"[bearing]
type = "plain"
length-to-diameter = 0.5
{bearing}
[sweep]
sommerfeld = {SOMMERFELD}
frequency-ratio = [0.5, 1.0, 2.0]
[solver]
cavitation = "{cavitation}"
grid = {{ circumferential = {}, axial = {} }}
error-estimate = false
[output]
name = "lt_{cavitation}"
"#,
        grid.0, grid.1
    )
}

const TWO_GROOVES: &str = "grooves = { count = 2, width-deg = 20.0, first-center-deg = 90.0 }";
const LOADED_LAND: &str = "partial-arc = { center-deg = 0.0, arc-deg = 160.0 }";

/// Two equilibria found by Newton to its default tolerance (1e-10 relative) from the same
/// start agree to this; the coefficients at them as well (at 1e-11 the attitude at S = 0.5 fails by 3e-11).
const SAME_POINT: f64 = 1e-9;

/// The columns of a point that both models compute.
const COMPARED: [&str; 14] = [
    "eccentricity",
    "attitude_deg",
    "hmin",
    "pmax",
    "friction",
    "flow_in",
    "kxx",
    "kxy",
    "kyx",
    "kyy",
    "cxx",
    "cxy",
    "cyx",
    "cyy",
];

#[track_caller]
fn assert_close(got: f64, want: f64, tol: f64, what: &str) {
    assert!(
        got.is_finite() && want.is_finite() && (got - want).abs() <= tol * want.abs().max(1.0),
        "{what}: {got} against {want} (tolerance {tol:e})"
    );
}

#[test]
fn loaded_land_alone_jfo_table_equals_swift_stieber() {
    let g = (80, 20);
    let j = sweep(&config(LOADED_LAND, "jfo", g));
    let r = sweep(&config(LOADED_LAND, "reynolds", g));
    for name in COMPARED {
        let (a, b) = (col(&j, name), col(&r, name));
        for row in 0..a.len() {
            assert_close(a[row], b[row], SAME_POINT, &format!("{name}, row {row}"));
        }
    }
    // The cavity runs into the trailing edge at every point (80 deg, reported as 440: a
    // land's angles run from its start in [0, 360), here 280), and on the mid-plane row
    // starts farther upstream as the load grows.
    let (start, end) = (col(&j, "cavity_start_deg_1"), col(&j, "cavity_end_deg_1"));
    for row in 0..start.len() {
        assert_eq!(end[row], 440.0, "row {row}: cavity ends at {}", end[row]);
        assert!(
            start[row] <= 440.0 && start[row] > 360.0,
            "start {}",
            start[row]
        );
        if row >= 3 {
            assert!(
                start[row] <= start[row - 3],
                "start {} after {}",
                start[row],
                start[row - 3]
            );
        }
    }
    assert!(
        start[start.len() - 1] < 420.0,
        "heaviest load: cavity from {}",
        start[start.len() - 1]
    );
}

/// The attitude difference JFO - Swift-Stieber of the two-groove bearing per point.
fn attitude_gap(g: (usize, usize)) -> Vec<f64> {
    let j = sweep(&config(TWO_GROOVES, "jfo", g));
    let r = sweep(&config(TWO_GROOVES, "reynolds", g));
    let (a, b) = (col(&j, "attitude_deg"), col(&r, "attitude_deg"));
    a.iter().zip(&b).step_by(3).map(|(a, b)| a - b).collect()
}

#[test]
fn two_groove_bearing_differs_physically_on_its_unloaded_land() {
    // Measured (docs/jfo.md): -0.033 to -0.27 deg over these points, changing by under 2 %
    // from 80 x 20 to 160 x 40 where it is above 0.1 deg: a difference of the models, not a
    // discretization error, which would halve at least.
    let (coarse, fine) = (attitude_gap((80, 20)), attitude_gap((160, 40)));
    for (c, f) in coarse.iter().zip(&fine) {
        assert!(*f < -0.02 && *f > -0.5, "gap {f} deg");
        if f.abs() > 0.1 {
            assert!((c - f).abs() < 0.05 * f.abs(), "gap {c} -> {f} deg");
        }
    }
    let j = sweep(&config(TWO_GROOVES, "jfo", (80, 20)));
    // With JFO the unloaded land carries no pressure, so the bearing's point is its loaded
    // land's alone, except for friction and flows, to which the unloaded land adds.
    let alone = sweep(&config(LOADED_LAND, "jfo", (80, 20)));
    for name in &COMPARED[..4] {
        let (a, b) = (col(&j, name), col(&alone, name));
        for row in 0..a.len() {
            assert_close(
                a[row],
                b[row],
                SAME_POINT,
                &format!("two grooves / loaded land: {name}"),
            );
        }
    }
    for name in &COMPARED[6..] {
        let (a, b) = (col(&j, name), col(&alone, name));
        for row in 0..a.len() {
            assert_close(
                a[row],
                b[row],
                SAME_POINT,
                &format!("two grooves / loaded land: {name}"),
            );
        }
    }
    let nf = 3;
    // Land 1 (100 to 260 deg, the unloaded one): cavitated from its first interior node to
    // its trailing edge at every point, a fraction of the groove's oil carried out. Land 2
    // (280 to 440 deg, loaded): the cavity, where there is one, runs into the groove.
    let lead = 100.0 + 160.0 / 79.0;
    for row in 0..j.len() {
        assert!((j.value("cavity_start_deg_1", row).unwrap() - lead).abs() < 1e-9);
        assert_eq!(j.value("cavity_end_deg_1", row), Some(260.0));
        assert_eq!(j.value("cavity_end_deg_2", row), Some(440.0));
        let carried = j.value("film_fraction_out_1", row).unwrap();
        assert!(carried > 0.4 && carried < 0.8, "carried out {carried}");
        // No film re-forms inside a land: the harmonic coefficients are those of every
        // frequency (docs/jfo.md: 2e-15 on the flooded bearing).
        if row % nf != 0 {
            for k in ["kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"] {
                let (a, b) = (
                    j.value(k, row).unwrap(),
                    j.value(k, row - row % nf).unwrap(),
                );
                assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{k}: {a} vs {b}");
            }
        }
        // Supply = side flow + what leaves the lands (the outflow datasets are the flows
        // the model's flow_side is made of).
        let q = j.value("flow_in", row).unwrap();
        let side = j.value("flow_side", row).unwrap() * q;
        let out = j.value("flow_out_1", row).unwrap() + j.value("flow_out_2", row).unwrap();
        assert!((q - side - out).abs() < 1e-10 * q, "{q} != {side} + {out}");
    }
}
