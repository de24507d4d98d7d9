//! Issue 14, tilting-pad tables with `solver.cavitation = "jfo"` against the Swift-Stieber
//! table of the same points (docs/jfo-tilting-pad.md, "Tables"): the 5-pad LBP bearing of
//! configs/tpjb_5pad_lbp.toml. No film re-forms inside any of its pads, and its top pad (pivot
//! at 180 deg) carries no pressure in either model from S = 1 on. So the two models solve the same
//! discrete problem for the journal and the four lower pads
//! (`bearing-geometry/tests/jfo_tilting_pad.rs`, (a)). The JFO table must equal the
//! Swift-Stieber one in every coefficient at every frequency, the equilibrium and the lower
//! pads' tilts. The top pad's tilt may differ: Swift-Stieber leaves it anywhere in its
//! pressure-free band, JFO holds it at its just-diverging tilt. With it its inflow and shear
//! differ, so friction and flow_in are compared where the two tilts agree (S 2 and 1).

mod support;
use support::{col, sweep};

fn config(cavitation: &str) -> String {
    format!(
        r#"[bearing]
type = "tilting-pad"
length-to-diameter = 0.5
pads = {{ count = 5, arc-deg = 60.0, offset = 0.5, preload = 0.25, load = "between-pads" }}
pivot = {{ type = "rigid" }}
[sweep]
sommerfeld = [2.0, 1.0, 0.5, 0.25, 0.1]
frequency-ratio = [0.5, 1.0, 2.0]
[solver]
cavitation = "{cavitation}"
grid = {{ circumferential = 30, axial = 30 }}
tolerance = 1e-10
max-iterations = 100
error-estimate = false
[output]
name = "tp_{cavitation}"
"#
    )
}

/// Two equilibria to the Newton tolerance 1e-10 from different iteration paths: the
/// coordinates agree to 1e-8 (measured 1e-10), the coefficients relative to the largest of
/// their matrix likewise.
const SAME_POINT: f64 = 1e-8;

#[track_caller]
fn assert_close(got: f64, want: f64, scale: f64, what: &str) {
    assert!(
        got.is_finite() && (got - want).abs() <= SAME_POINT * scale,
        "{what}: {got} against {want} (scale {scale})"
    );
}

#[test]
fn five_pad_lbp_jfo_table_equals_swift_stieber() {
    let j = sweep(&config("jfo"));
    let r = sweep(&config("reynolds"));
    let s = col(&j, "sommerfeld");
    let n = s.len();
    assert_eq!(n, 15, "5 points x 3 frequencies");
    let coefficients = ["kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"];
    for (row, &sr) in s.iter().enumerate() {
        let scale = coefficients
            .iter()
            .map(|c| col(&r, c)[row].abs())
            .fold(0.0f64, f64::max);
        for name in coefficients {
            let what = format!("{name}, S {}, row {row}", sr);
            assert_close(col(&j, name)[row], col(&r, name)[row], scale, &what);
        }
        for name in ["eccentricity", "hmin", "pmax"] {
            let (a, b) = (col(&j, name)[row], col(&r, name)[row]);
            assert_close(a, b, b.abs().max(1.0), &format!("{name}, S {}", sr));
        }
        // A pad's tilt is fixed by its moment to the tolerance over its tilt stiffness,
        // looser than the journal (measured 3.3e-8 at S 0.1).
        for name in ["tilt_1", "tilt_2", "tilt_4", "tilt_5"] {
            let (a, b) = (col(&j, name)[row], col(&r, name)[row]);
            assert!((a - b).abs() < 1e-7, "{name}, S {}: {a} vs {b}", sr);
        }
        let att = (col(&j, "attitude_deg")[row] - col(&r, "attitude_deg")[row]).abs();
        assert!(att < 1e-6, "attitude, S {}: {att:e} deg", sr);
        if sr >= 1.0 {
            for name in ["friction", "flow_in", "tilt_3"] {
                let (a, b) = (col(&j, name)[row], col(&r, name)[row]);
                assert_close(a, b, b.abs().max(1.0), &format!("{name}, S {}", sr));
            }
        }
    }
}

#[test]
fn five_pad_lbp_jfo_table_has_the_pads_cavities_and_outflows() {
    let j = sweep(&config("jfo"));
    let s = col(&j, "sommerfeld");
    for (row, &sr) in s.iter().enumerate() {
        let flow_in = col(&j, "flow_in")[row];
        let flow_side = col(&j, "flow_side")[row];
        let mut out = 0.0;
        for k in 1..=5 {
            out += col(&j, &format!("flow_out_{k}"))[row];
            let f = col(&j, &format!("film_fraction_out_{k}"))[row];
            assert!(f > 0.0 && f.is_finite(), "film_fraction_out_{k}: {f}");
        }
        // What enters the pads leaves through their trailing edges or their ends.
        let lhs = flow_in * (1.0 - flow_side);
        assert!((lhs - out).abs() < 1e-10 * lhs, "S {}: {lhs} vs {out}", sr);
        let start = col(&j, "cavity_start_deg_3")[row];
        let end = col(&j, "cavity_end_deg_3")[row];
        // The top pad spans 150 to 210 deg; from S = 1 on it is cavitated from its first
        // interior node (150 + 60/29 deg) to its trailing edge, carrying the leading edge's
        // oil through at h_lead / h < 1.
        if sr <= 1.0 {
            assert!(
                (start - (150.0 + 60.0 / 29.0)).abs() < 1e-9,
                "S {}: {start}",
                sr
            );
            assert!((end - 210.0).abs() < 1e-9, "S {}: {end}", sr);
            assert_eq!(col(&j, "unloaded_3")[row], 1.0);
            let f = col(&j, "film_fraction_out_3")[row];
            assert!(f < 1.0, "S {}: {f}", sr);
        }
    }
}
