//! Reading the active table: `info` lists its axes and `interp` reads it at an interior
//! point.

use super::*;

/// The axis lines of `info`'s "axes" block: (name, number of values, whole line).
fn info_axes(stdout: &str) -> Vec<(String, usize, String)> {
    stdout
        .lines()
        .skip_while(|l| !l.starts_with("axes ("))
        .skip(1)
        .take_while(|l| !l.trim().is_empty())
        // Axis lines are indented by two spaces; their descriptions further.
        .filter(|l| l.starts_with("  ") && !l.starts_with("   "))
        .map(|l| {
            let mut w = l.split_whitespace();
            let name = w.next().unwrap().to_string();
            let count = w.next().and_then(|c| c.parse().ok()).unwrap_or_else(|| {
                panic!("axis line without a count: {l:?}");
            });
            (name, count, l.to_string())
        })
        .collect()
}

#[test]
fn info_lists_the_active_axes_of_the_table() {
    let tmp = tempfile::tempdir().unwrap();
    let (cfg, _, h5) = sweep_example(tmp.path());
    let r = run([OsStr::new("info"), h5.as_os_str()]);
    r.expect_code(0);
    let axes = info_axes(&r.stdout);
    let names: Vec<&str> = axes.iter().map(|(n, _, _)| n.as_str()).collect();
    // The point axis first, the frequency last, the active axes between (the CSV's order).
    assert_eq!(
        names,
        [
            "sommerfeld",
            "supply_pressure",
            "gain_p",
            "gain_d",
            "freq_ratio"
        ],
        "axes of `info`:\n{}",
        r.stdout
    );
    for ((name, count, line), (cfg_name, values)) in axes.iter().zip(&cfg.axes) {
        assert_eq!(name, cfg_name);
        assert_eq!(*count, values.len(), "{name}: {line:?}");
    }
    for (name, unit) in [
        ("supply_pressure", "unit Pa"),
        ("gain_p", "unit V/m"),
        ("gain_d", "unit V s/m"),
    ] {
        let line = &axes.iter().find(|(n, _, _)| n == name).unwrap().2;
        assert!(line.contains(unit), "{name}: no {unit:?} in {line:?}");
    }
}

/// One interior coordinate of the example's grid: the point and its two neighbours.
struct Coordinate {
    axis: &'static str,
    at: f64,
    lower: f64,
    upper: f64,
}

impl Coordinate {
    /// Weight of the upper neighbour: linear in the value, along sommerfeld in ln S (as
    /// `interp` prints its method).
    fn weight(&self) -> f64 {
        if self.axis == "sommerfeld" {
            (self.at / self.lower).ln() / (self.upper / self.lower).ln()
        } else {
            (self.at - self.lower) / (self.upper - self.lower)
        }
    }
}

/// `interp TABLE --at AXIS=VALUE ...` for the coordinates of `point`, but `skip`.
fn interp_args(table: &Path, point: &[Coordinate], skip: Option<&str>) -> Vec<String> {
    let mut args = vec!["interp".to_string(), table.to_string_lossy().into_owned()];
    for c in point.iter().filter(|c| Some(c.axis) != skip) {
        args.extend(["--at".to_string(), format!("{}={}", c.axis, c.at)]);
    }
    args
}

#[test]
fn interp_reads_the_active_table_at_an_interior_point() {
    let tmp = tempfile::tempdir().unwrap();
    let (cfg, csv, h5) = sweep_example(tmp.path());
    // Between table nodes on every axis, and with every neighbouring node inside the linear
    // range, where multilinear interpolation of the nodes is what `interp` must give.
    let point = [
        Coordinate {
            axis: "sommerfeld",
            at: 0.8,
            lower: 0.5,
            upper: 1.0,
        },
        Coordinate {
            axis: "supply_pressure",
            at: 4e6,
            lower: 2e6,
            upper: 5e6,
        },
        Coordinate {
            axis: "gain_p",
            at: 5e3,
            lower: 0.0,
            upper: 7.5e3,
        },
        Coordinate {
            axis: "gain_d",
            at: 10.0,
            lower: 0.0,
            upper: 20.0,
        },
        Coordinate {
            axis: "freq_ratio",
            at: 1.5,
            lower: 1.0,
            upper: 2.0,
        },
    ];
    for (c, (name, values)) in point.iter().zip(&cfg.axes) {
        assert_eq!(c.axis, *name);
        assert!(
            values.contains(&c.lower)
                && values.contains(&c.upper)
                && c.lower < c.at
                && c.at < c.upper,
            "{name}: {} is not between neighbouring nodes {} and {} of {values:?}",
            c.at,
            c.lower,
            c.upper
        );
    }

    // kxx at the nodes, keyed by the five axis values.
    let mut kxx: BTreeMap<Vec<u64>, (f64, String)> = BTreeMap::new();
    for i in 0..csv.rows.len() {
        let key: Vec<f64> = point.iter().map(|c| csv.value(i, c.axis)).collect();
        kxx.insert(bits(&key), (csv.value(i, "kxx"), csv.status(i).to_string()));
    }
    // Multilinear interpolation over the 32 neighbouring nodes.
    let mut want = 0.0;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for corner in 0..(1 << point.len()) {
        let mut key = Vec::new();
        let mut weight = 1.0;
        for (k, c) in point.iter().enumerate() {
            let upper = corner & (1 << k) != 0;
            key.push(if upper { c.upper } else { c.lower });
            weight *= if upper { c.weight() } else { 1.0 - c.weight() };
        }
        let (v, status) = &kxx[&bits(&key)];
        assert_eq!(status, "ok", "neighbouring node {key:?} is {status}");
        want += weight * v;
        lo = lo.min(*v);
        hi = hi.max(*v);
    }

    let args = interp_args(&h5, &point, None);
    // Text output: exit 0 and a finite kxx.
    let text = run(&args);
    text.expect_code(0);
    let line = text
        .stdout
        .lines()
        .find(|l| l.split_whitespace().next() == Some("kxx"))
        .unwrap_or_else(|| panic!("no kxx line:\n{}", text.stdout));
    let kxx_text = number(line.split_whitespace().nth(1).unwrap(), "kxx (text)");
    assert!(kxx_text.is_finite(), "kxx {kxx_text}:\n{}", text.stdout);

    // JSON output: the full-precision value, which must be the interpolation of the nodes.
    let mut json_args = args.clone();
    json_args.extend(["--format".to_string(), "json".to_string()]);
    let json = run(&json_args);
    json.expect_code(0);
    let v: serde_json::Value = serde_json::from_str(&json.stdout)
        .unwrap_or_else(|e| panic!("interp --format json: {e}\n{}", json.stdout));
    let have = v["dimensionless"]["kxx"]["value"]
        .as_f64()
        .unwrap_or_else(|| panic!("no finite kxx in\n{}", json.stdout));
    assert!(have.is_finite());
    assert!(
        lo <= have && have <= hi,
        "kxx {have} outside the neighbouring nodes' range [{lo}, {hi}]"
    );
    assert!(
        (have - want).abs() <= 1e-9 * want.abs(),
        "kxx {have}, multilinear interpolation of the nodes gives {want}"
    );
    assert!(
        (kxx_text - have).abs() <= 1e-6 * have.abs(),
        "text kxx {kxx_text} vs JSON {have}"
    );

    // The gain is a real axis of the table: leaving it out is an error that names it.
    let without = interp_args(&h5, &point, Some("gain_p"));
    let r = run(&without);
    r.expect_code(EXIT_BAD_INPUT);
    r.expect_stderr(&["\"gain_p\"", "gain_p=VALUE"]);
}
