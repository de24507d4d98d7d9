//! Points that do not converge: status and NaN, the sweep goes on and counts them.

use super::*;

/// A plain-bearing Sommerfeld sweep over two frequencies with extra `[solver]` lines.
fn sommerfeld_config(sommerfeld: &str, solver: &str) -> String {
    format!(
        r#"[bearing]
type = "plain"
length-to-diameter = 0.5
[sweep]
sommerfeld = {sommerfeld}
frequency-ratio = [0.5, 1.0]
[solver]
{solver}grid = {{ circumferential = 36, axial = 11 }}
[output]
name = "failures"
"#
    )
}

/// Frequencies per point in [`sommerfeld_config`].
const FREQUENCIES: usize = 2;

/// One CSV row: the Sommerfeld number, the status and every other number except
/// `freq_ratio` (in file order, so `wfr` and `mcrit` are last).
struct Row {
    sommerfeld: f64,
    status: String,
    values: Vec<f64>,
}

/// Sweep `config_text` with `threads`; return the rows, stdout and the CSV bytes. Checks
/// that the sweep exits 0 and that the HDF5 file holds the same values and statuses.
fn sweep_rows(config_text: &str, threads: &str) -> (Vec<Row>, String, Vec<u8>) {
    let tmp = tempfile::tempdir().unwrap();
    let config = tmp.path().join("c.toml");
    fs::write(&config, config_text).unwrap();
    let out = tmp.path().join("out");
    let r = sweep(&config, &out, &["--threads", threads]);
    r.expect_code(0);
    let (_, csv) = written_table(&out);
    compare(&csv, &csv.with_extension("h5")).expect_code(0);
    let (header, rows) = read_csv(&csv);
    assert_eq!(header, CSV_HEADER);
    let s = column(&header, "sommerfeld");
    let st = column(&header, "status");
    let id = column(&header, "table_id");
    let rows = rows
        .iter()
        .map(|r| Row {
            sommerfeld: number(&r[s], "sommerfeld"),
            status: r[st].clone(),
            values: r
                .iter()
                .enumerate()
                .filter(|&(i, _)| {
                    i != s
                        && i != st
                        && i != id
                        && !["freq_ratio", "err_max"].contains(&header[i].as_str())
                })
                .map(|(i, f)| number(f, &header[i]))
                .collect(),
        })
        .collect();
    (rows, r.stdout, fs::read(&csv).unwrap())
}

/// Check the rows of a sweep in which the points `failed` (Sommerfeld numbers) fail:
/// their rows carry a status that names the point and contains `status_text`, and NaN in
/// every computed column; every other row is `ok` and finite (except `wfr`, NaN when there
/// is no threshold, and `mcrit`, infinite for a bearing stable at any mass). Stdout's
/// summary counts the failed points and gives `summary_reason` for them.
fn check_failures(
    rows: &[Row],
    stdout: &str,
    failed: &[f64],
    status_text: &str,
    summary_reason: &str,
) {
    for row in rows {
        let s = row.sommerfeld;
        if failed.contains(&s) {
            assert!(
                row.status.contains(status_text) && row.status.contains(&format!("{s}")),
                "S = {s}: status {:?} should contain {status_text:?} and the point",
                row.status
            );
            assert!(
                row.values.iter().all(|v| v.is_nan()),
                "S = {s}: failed point has numbers {:?}",
                row.values
            );
        } else {
            assert_eq!(row.status, "ok", "S = {s}: this point should converge");
            let n = row.values.len() - 2;
            assert!(
                row.values[..n].iter().all(|v| v.is_finite()),
                "S = {s}: status ok but non-finite values {:?}",
                row.values
            );
        }
    }
    let failed_rows = rows.iter().filter(|r| r.status != "ok").count();
    assert_eq!(failed_rows, failed.len() * FREQUENCIES, "failed rows");
    let n = failed.len();
    assert!(
        stdout.contains(&format!(", {n} failed\n")),
        "summary does not count {n} failed points:\n{stdout}"
    );
    if n > 0 {
        assert!(
            stdout.contains(&format!("  {n} failed: {summary_reason}\n")),
            "summary does not say why {n} points failed ({summary_reason:?}):\n{stdout}"
        );
    }
}

#[test]
fn non_converged_points_get_status_and_nan_and_the_sweep_goes_on() {
    // One Newton iteration and a tolerance that no double-precision residual reaches:
    // every point fails, the sweep still exits 0, writes both tables and counts them.
    let config = sommerfeld_config(
        "[2.0, 0.5, 0.1, 0.02]",
        "max-iterations = 1\ntolerance = 1e-300\n",
    );
    let (rows, stdout, _) = sweep_rows(&config, "2");
    assert_eq!(rows.len(), 4 * FREQUENCIES);
    check_failures(
        &rows,
        &stdout,
        &[2.0, 0.5, 0.1, 0.02],
        "did not converge",
        "equilibrium did not converge",
    );
}

#[test]
fn max_iterations_limits_the_newton_iterations() {
    // At S = 0.02 the equilibrium (e/C about 0.93) lies far from the short-bearing start
    // (clamped to e/C = 0.8): one Newton iteration cannot bring the relative force residual
    // to the default 1e-9. The other points may or may not make it in one iteration; the
    // summary must count whatever failed.
    let config = sommerfeld_config("[2.0, 0.5, 0.1, 0.02]", "max-iterations = 1\n");
    let (rows, stdout, _) = sweep_rows(&config, "2");
    let mut failed: Vec<f64> = rows
        .iter()
        .filter(|r| r.status != "ok")
        .map(|r| r.sommerfeld)
        .collect();
    // The rows of one point are consecutive.
    failed.dedup();
    assert!(
        failed.contains(&0.02),
        "S = 0.02 converged within max-iterations = 1:\n{stdout}"
    );
    check_failures(
        &rows,
        &stdout,
        &failed,
        "did not converge",
        "equilibrium did not converge",
    );
    // Without the limit the same points converge.
    let (rows, stdout, _) = sweep_rows(&sommerfeld_config("[2.0, 0.5, 0.1, 0.02]", ""), "2");
    check_failures(&rows, &stdout, &[], "", "");
}

#[test]
fn a_point_without_equilibrium_fails_alone() {
    // S = 1e-6 would need e/C beyond the solver's limit (0.995): that point fails, its
    // neighbours are unaffected, and the table is still the same for any thread count.
    let config = sommerfeld_config("[2.0, 0.5, 1e-6]", "");
    let (rows, stdout, bytes_2) = sweep_rows(&config, "2");
    check_failures(
        &rows,
        &stdout,
        &[1e-6],
        "no equilibrium inside the clearance",
        "no equilibrium inside the clearance",
    );
    let (_, _, bytes_1) = sweep_rows(&config, "1");
    assert!(bytes_1 == bytes_2, "CSV differs between 1 and 2 threads");
}
