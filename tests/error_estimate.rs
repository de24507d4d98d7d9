//! The discretization-error estimates are honest (issue 11, part 2; docs/error-estimates.md).
//!
//! For validation configs of `configs/` (Lund & Thomsen's two-axial-groove bearing, Raimondi
//! & Boyd's plain bearing, the three-lobe bearing, the four-pad LBP tilting-pad bearing),
//! the table is computed on 40 x 20 nodes per land with its estimates, and again on a grid
//! eight times finer each way (320 x 160) without. The true error of a row is the largest
//! coefficient difference from the fine table, each relative to the largest |coefficient|
//! of its matrix (K or B) on the fine grid: the definition of `err_max`. The issue's
//! criterion: the true error is never more than 2x above the estimate ([`MAX_ABOVE`]).
//! The reference's own error (first order at worst: about 1/8 of the tested grid's) is in
//! the true error; the criterion has room for it.
//!
//! The estimates are also checked to be pessimistic by at most [`MAX_PESSIMISM`] for the
//! table's worst row: the table's worst true error is at least that fraction of its worst
//! estimate. Point by point an estimate can be far above the true error where the error
//! happens to cancel (the rupture boundary's error oscillates with the grid): measured
//! figures in docs/error-estimates.md.

use tablegen::accuracy::annotate::ERR_MAX;
use tablegen::table::is_failure;
use tablegen::{parse, Table};

/// The true error is at most this multiple of the estimate (the criterion).
const MAX_ABOVE: f64 = 2.0;

/// The table's worst true error is at least this fraction of its worst estimate (measured
/// 0.12 to 0.75 over the seven validation configs at 40 x 20 and 80 x 40).
const MAX_PESSIMISM: f64 = 0.04;

const K: [&str; 4] = ["kxx", "kxy", "kyx", "kyy"];
const B: [&str; 4] = ["cxx", "cxy", "cyx", "cyy"];

fn config(name: &str) -> String {
    let path = format!("{}/../../configs/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The config with its `[solver]` grid replaced (and extra `[solver]` lines).
fn on_grid(text: &str, nt: usize, nz: usize, extra: &str) -> String {
    let grid = format!("grid = {{ circumferential = {nt}, axial = {nz} }}\n{extra}");
    let kept: Vec<&str> = text
        .lines()
        .filter(|l| !l.trim_start().starts_with("grid ="))
        .collect();
    kept.join("\n")
        .replace("[solver]\n", &format!("[solver]\n{grid}"))
}

fn sweep(text: &str) -> Table {
    let plan = parse(text).unwrap_or_else(|e| panic!("{e}"));
    tablegen::run(&plan, &|| {}).unwrap().table
}

fn column<'a>(t: &'a Table, name: &str) -> &'a [f64] {
    &t.quantities
        .iter()
        .find(|q| q.name == name)
        .unwrap_or_else(|| panic!("no quantity {name}"))
        .values
}

/// The true coefficient error of row `r` of `t` against `fine`, as `err_max` defines it.
fn true_error(t: &Table, fine: &Table, r: usize) -> f64 {
    [K, B]
        .iter()
        .map(|m| {
            let scale = m
                .iter()
                .map(|q| column(fine, q)[r].abs())
                .fold(0.0, f64::max);
            m.iter()
                .map(|q| (column(t, q)[r] - column(fine, q)[r]).abs() / scale)
                .fold(0.0, f64::max)
        })
        .fold(0.0, f64::max)
}

/// Check one config: every row's true error within [`MAX_ABOVE`] of its estimate.
fn check(name: &str) {
    let text = config(name);
    let t = sweep(&on_grid(&text, 40, 20, ""));
    let fine = sweep(&on_grid(&text, 320, 160, "error-estimate = false\n"));
    let est = column(&t, ERR_MAX);
    let (mut worst_true, mut worst_est, mut rows, mut bad) = (0.0f64, 0.0f64, 0, Vec::new());
    for (r, &e) in est.iter().enumerate() {
        if is_failure(&t.status[r]) || is_failure(&fine.status[r]) || e.is_nan() {
            continue;
        }
        let truth = true_error(&t, &fine, r);
        println!(
            "{name} row {r}: estimate {e:.2e} true {truth:.2e} ratio {:.2}",
            truth / e
        );
        rows += 1;
        worst_true = worst_true.max(truth);
        worst_est = worst_est.max(e);
        if truth > MAX_ABOVE * e {
            bad.push(format!(
                "row {r}: true {truth:.3e} > {MAX_ABOVE} x estimate {e:.3e}"
            ));
        }
    }
    assert!(
        rows >= t.status.len() / 2,
        "{name}: only {rows} rows with an estimate"
    );
    assert!(bad.is_empty(), "{name}: {}", bad.join("; "));
    assert!(
        worst_true >= MAX_PESSIMISM * worst_est,
        "{name}: worst true error {worst_true:.3e} below {MAX_PESSIMISM} x worst estimate {worst_est:.3e}"
    );
}

#[test]
fn lund_thomsen_estimates_are_honest() {
    check("lund_thomsen_ld05");
}

#[test]
fn raimondi_boyd_plain_estimates_are_honest() {
    check("plain_ld1");
}

#[test]
fn three_lobe_estimates_are_honest() {
    check("three_lobe_ld05");
}

#[test]
fn tilting_pad_estimates_are_honest() {
    check("tpjb_4pad_lbp");
}

/// A point whose coarse grids fail keeps its fine row: `ok`, with `err_max = NaN`
/// (Raimondi & Boyd's bearing at e/C = 0.9 on 40 x 20 over 360 degrees: its 10-node
/// coarsest grid has no equilibrium).
#[test]
fn a_failed_coarse_point_leaves_its_row_valid_without_an_estimate() {
    let t = sweep(&on_grid(&config("plain_ld1"), 40, 20, ""));
    let est = column(&t, ERR_MAX);
    let without: Vec<usize> = (0..t.status.len()).filter(|&r| est[r].is_nan()).collect();
    assert!(
        !without.is_empty(),
        "every row has an estimate: the test needs another case"
    );
    for r in without {
        assert_eq!(t.status[r], "ok", "row {r}");
        assert!(column(&t, "kxx")[r].is_finite());
    }
}

/// `solver.accuracy`: every valid row meets the target or sits on the largest grid, and
/// the table is the same on one thread and on two.
#[test]
fn accuracy_refines_each_point_deterministically() {
    let text = config("lund_thomsen_ld05");
    let kept: Vec<&str> = text
        .lines()
        .filter(|l| !l.trim_start().starts_with("grid ="))
        .collect();
    let text = kept
        .join("\n")
        .replace("[solver]\n", "[solver]\naccuracy = 0.02\n")
        .replace(
            "0.917, 0.580, 0.378, 0.244, 0.194, 0.151, 0.133, 0.126, 0.116, 0.086, 0.042",
            "0.244, 0.042",
        );
    let plan = parse(&text).unwrap();
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| tablegen::run(&plan, &|| {}).unwrap())
    };
    let (one, two) = (run(1), run(2));
    assert_eq!(one.table, two.table);
    let t = &one.table;
    let est = column(t, ERR_MAX);
    let nt = column(t, "grid_circumferential");
    for (r, (&e, &n)) in est.iter().zip(nt).enumerate() {
        assert_eq!(t.status[r], "ok");
        assert!(e <= 0.02 || n == 513.0, "row {r}: {e} on {n}");
    }
    assert!(t.attribute("accuracy_target") == Some("0.02"));
    assert!(!one.accuracy.grids.is_empty());
}
