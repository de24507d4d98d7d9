//! The `interp` and `info` commands.

use super::*;

// ---------------------------------------------------------------------------------------
// Command line.
// ---------------------------------------------------------------------------------------

#[test]
fn cli_interp_prints_the_node_values_at_a_node() {
    let path = golden("lund_thomsen_ld05.h5");
    let raw = raw_hdf5(&path);
    let row = raw.axes[0].values.iter().position(|&s| s == 0.917).unwrap();
    let p = path.to_str().unwrap();
    let text = run(&["interp", p, "--at", "sommerfeld=0.917"]);
    text.expect_code(0);
    assert!(text.stdout.contains("(a table point)"), "{}", text.stdout);
    let json = run(&["interp", p, "--at", "sommerfeld=0.917", "--format", "json"]);
    json.expect_code(0);
    // The HDF5-only estimates (err_* but err_max) are not among interp's headline values.
    let headline = |n: &str| !n.starts_with("err_") || n == "err_max";
    for q in raw.quantities.iter().filter(|q| headline(&q.name)) {
        let want = q.values[row];
        // Text: 7 significant digits.
        let t = text_value(&text.stdout, &q.name);
        assert!(
            same(t, want) || (t - want).abs() <= 5e-7 * want.abs(),
            "{}: text {t} table {want}",
            q.name
        );
        // JSON: the exact number (NaN and inf as null).
        let j = json_value(&json.stdout, "dimensionless", &q.name);
        assert!(
            same(j, want) || (!want.is_finite() && j.is_nan()),
            "{}: json {j} table {want}",
            q.name
        );
    }
    // Chosen quantities only, from the CSV file, with monotone cubic interpolation.
    let csv = golden("lund_thomsen_ld05.csv");
    let r = run(&[
        "interp",
        csv.to_str().unwrap(),
        "--at",
        "sommerfeld=0.917",
        "-q",
        "kxx,cyy",
        "--cubic",
    ]);
    r.expect_code(0);
    assert_eq!(
        text_value(&r.stdout, "kxx"),
        text_value(&text.stdout, "kxx")
    );
    assert!(
        r.stdout.lines().all(|l| !l.starts_with("kyy")),
        "{}",
        r.stdout
    );
}

#[test]
fn cli_interp_converts_to_a_physical_bearing() {
    let p = golden("lund_thomsen_ld05.h5");
    let mut args: Vec<&str> = vec!["interp", p.to_str().unwrap(), "--format", "json"];
    for (k, v) in BEARING {
        args.extend([k, v]);
    }
    args.extend(["--speed-rpm", "3000"]);
    let r = run(&args);
    r.expect_code(0);
    // S = mu N L D (R/C)^2 / W = 0.03 * 50 * 0.05 * 0.1 * 500^2 / 2000 = 0.9375.
    let bearing = &r.stdout[r
        .stdout
        .find("\"bearing\": {")
        .expect("bearing in the JSON")..];
    let key = "\"sommerfeld\": ";
    let at = bearing.find(key).expect("sommerfeld of the bearing") + key.len();
    let s: f64 = bearing[at..]
        .split([',', '}'])
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!((s - 0.9375).abs() < 1e-12, "S = {s}");
    let grid = open(&p);
    let kxx = grid
        .interpolate("kxx", &[("sommerfeld", 0.9375)], &linear())
        .unwrap();
    assert_eq!(json_value(&r.stdout, "dimensionless", "kxx"), kxx);
    // k = K W / C; b = B W / (C Omega), Omega = 2 pi 3000 / 60.
    let k = json_value(&r.stdout, "physical", "kxx");
    assert!((k - kxx * W_OVER_C).abs() <= 1e-12 * k.abs(), "{k}");
    let cyy = json_value(&r.stdout, "dimensionless", "cyy");
    let b = json_value(&r.stdout, "physical", "cyy");
    let omega = 2.0 * std::f64::consts::PI * 50.0;
    assert!((b - cyy * W_OVER_C / omega).abs() <= 1e-12 * b.abs(), "{b}");

    // Outside the table: the speed, the Sommerfeld range and the speeds it means.
    let mut args: Vec<&str> = vec!["interp", p.to_str().unwrap()];
    for (k, v) in BEARING {
        args.extend([k, v]);
    }
    args.extend(["--speed-rpm", "30000"]);
    let r = run(&args);
    r.expect_code(2);
    assert!(
        r.stderr.contains("speed 30000 rpm gives S = 9.375")
            && r.stderr.contains("[0.042, 6.43]")
            && r.stderr.contains("--extrapolate"),
        "{}",
        r.stderr
    );
    // Half a bearing is an error that lists what is missing.
    let r = run(&["interp", p.to_str().unwrap(), "--diameter-m", "0.1"]);
    r.expect_code(2);
    assert!(r.stderr.contains("missing --length-m"), "{}", r.stderr);
    // Out of range without a bearing.
    let r = run(&["interp", p.to_str().unwrap(), "--at", "sommerfeld=0.01"]);
    r.expect_code(2);
    assert!(
        r.stderr.contains(
            "sommerfeld = 0.01 is outside the table's range of sommerfeld, [0.042, 6.43]"
        ),
        "{}",
        r.stderr
    );
}

/// A sweep with failed points: eccentricity 0 has no load ("no load" in its status).
fn failing_table(dir: &Path) -> PathBuf {
    let config = dir.join("f.toml");
    fs::write(
        &config,
        r#"[bearing]
type = "plain"
length-to-diameter = 0.5
[sweep]
eccentricity = [0.0, 0.3, 0.6]
frequency-ratio = [0.5, 1.0]
[solver]
grid = { circumferential = 36, axial = 11 }
[output]
name = "reading_failures"
"#,
    )
    .unwrap();
    let out = dir.join("out");
    run(&[
        OsStr::new("sweep"),
        config.as_os_str(),
        OsStr::new("-o"),
        out.as_os_str(),
        OsStr::new("--no-progress"),
    ])
    .expect_code(0);
    out.join("reading_failures.h5")
}

#[test]
fn cli_info_lists_axes_quantities_config_and_failed_points() {
    let p = golden("lund_thomsen_ld05.h5");
    let r = run(&["info", p.to_str().unwrap()]);
    r.expect_code(0);
    for want in [
        "sommerfeld     16 values from 0.042 to 6.43, unit 1 (stored unsorted; sorted here)",
        "freq_ratio     1 value: 1, unit 1",
        "kxy               1     stiffness kxy C / W",
        "attitude_deg      deg",
        "failed points: 0 of 16",
        "tool_version bearing-tables",
        "frame        x along the static load",
        "  | name = \"lund_thomsen_ld05\"",
    ] {
        assert!(r.stdout.contains(want), "no {want:?} in\n{}", r.stdout);
    }
    // The attribute column is as wide as the longest attribute name.
    assert!(
        r.stdout.lines().any(|l| {
            let mut w = l.split_whitespace();
            w.next() == Some("length_to_diameter") && w.next() == Some("0.5")
        }),
        "no length_to_diameter 0.5 in\n{}",
        r.stdout
    );
    let r = run(&["info", golden("three_lobe_ld05.csv").to_str().unwrap()]);
    r.expect_code(0);
    assert!(
        r.stdout.contains("metadata     none: a CSV file"),
        "{}",
        r.stdout
    );
    assert!(
        r.stdout.contains("freq_ratio     3 values from 0.5 to 2"),
        "{}",
        r.stdout
    );

    let tmp = tempfile::tempdir().unwrap();
    let failing = failing_table(tmp.path());
    let r = run(&["info", failing.to_str().unwrap()]);
    r.expect_code(0);
    assert!(r.stdout.contains("failed points: 2 of 6"), "{}", r.stdout);
    let reason = r
        .stdout
        .lines()
        .find(|l| l.trim_start().starts_with("2 x "))
        .unwrap_or_else(|| panic!("no reason line in\n{}", r.stdout));
    assert!(reason.contains("load"), "{reason}");
}

#[test]
fn a_failed_point_spoils_only_the_cells_that_touch_it() {
    let tmp = tempfile::tempdir().unwrap();
    let failing = failing_table(tmp.path());
    let grid = open(&failing);
    for opts in [linear(), cubic()] {
        for r in [0.5, 0.75, 1.0] {
            let bad = grid
                .interpolate("kxx", &[("eccentricity", 0.15), ("freq_ratio", r)], &opts)
                .unwrap();
            assert!(bad.is_nan(), "{bad}");
            let good = grid
                .interpolate("kxx", &[("eccentricity", 0.45), ("freq_ratio", r)], &opts)
                .unwrap();
            assert!(good.is_finite(), "{opts:?}: {good}");
        }
    }
    let r = run(&[
        "interp",
        failing.to_str().unwrap(),
        "--at",
        "eccentricity=0.15",
        "--at",
        "freq_ratio=1",
    ]);
    r.expect_code(0);
    assert!(
        r.stdout.contains("touches failed table points"),
        "{}",
        r.stdout
    );
}
