//! Tables over physical operating points (`speed_rpm` x `load_n` axes, the bearing in the
//! root attributes): `export ross` without physical options against the equivalent
//! Sommerfeld table, an off-node load against linear interpolation, physical options
//! checked against the recorded ones, a `frequency_hz` axis, and `interp`'s method line and
//! physical options on such a table.

use super::*;

/// The bearing of these tests: D = 0.1 m, L/D = 0.5, C = 0.1 mm, mu = 0.02 Pa s.
const D: f64 = 0.1;
const LD: f64 = 0.5;
const C: f64 = 1.0e-4;
const MU: f64 = 0.02;
const SPEEDS: [f64; 3] = [1500.0, 3000.0, 6000.0];
const LOADS: [f64; 2] = [2000.0, 5000.0];

/// S = mu N L D (R/C)^2 / W, N in rev/s, written out independently of the library.
fn sommerfeld(rpm: f64, w: f64) -> f64 {
    let r = 0.5 * D;
    MU * (rpm / 60.0) * (LD * D) * D * (r / C).powi(2) / w
}

fn list(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:?}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Sweep a two-groove bearing; `operating` and `sweep` are the bodies of those sections
/// (`operating` empty: no `[operating]`). Returns the HDF5 table.
fn sweep_table(dir: &Path, name: &str, operating: &str, sweep: &str) -> PathBuf {
    let operating = if operating.is_empty() {
        String::new()
    } else {
        format!("[operating]\n{operating}\n")
    };
    let text = format!(
        "[bearing]\ntype = \"plain\"\nlength-to-diameter = {LD:?}\n\
         grooves = {{ count = 2, width-deg = 20.0, first-center-deg = 90.0 }}\n\
         {operating}[sweep]\n{sweep}\n\
         [solver]\ngrid = {{ circumferential = 30, axial = 10 }}\n\
         [output]\nname = \"{name}\"\n"
    );
    let config = dir.join(format!("{name}.toml"));
    fs::write(&config, text).unwrap();
    let out = dir.join("out");
    run(&[
        OsStr::new("sweep"),
        config.as_os_str(),
        OsStr::new("-o"),
        out.as_os_str(),
        OsStr::new("--no-progress"),
    ])
    .expect_code(0);
    out.join(format!("{name}.h5"))
}

fn operating() -> String {
    format!("diameter-m = {D:?}\nclearance-m = {C:?}\nviscosity-pa-s = {MU:?}")
}

/// The speed x load table of [`SPEEDS`] x [`LOADS`] x freq_ratio 0.5, 1, 2.
fn speed_load_table(dir: &Path) -> PathBuf {
    sweep_table(
        dir,
        "sl",
        &operating(),
        &format!(
            "speed-rpm = [{}]\nload-n = [{}]\nfrequency-ratio = [0.5, 1.0, 2.0]",
            list(&SPEEDS),
            list(&LOADS)
        ),
    )
}

/// `export ross TABLE ARGS -o dir/NAME.toml`, read back.
fn export_to(dir: &Path, name: &str, table: &Path, args: &[&str]) -> RossBearing {
    let out = dir.join(format!("{name}.toml"));
    let mut all: Vec<&str> = vec!["export", "ross", table.to_str().unwrap()];
    all.extend(args);
    all.extend(["-o", out.to_str().unwrap()]);
    run(&all).expect_code(0);
    RossBearing::from_toml(&fs::read_to_string(&out).unwrap()).unwrap()
}

const NAMES: [&str; 8] = ["kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"];

fn close(got: f64, want: f64, rel: f64, what: &str) {
    assert!(
        (got - want).abs() <= rel * want.abs().max(1e-300),
        "{what}: got {got}, want {want}"
    );
}

/// The speeds of a file read back (rpm from rad/s) are `want`.
fn same_speeds(got: &[f64], want: &[f64], what: &str) {
    assert_eq!(got.len(), want.len(), "{what}: {got:?}");
    for (g, w) in got.iter().zip(want) {
        close(*g, *w, 1e-12, what);
    }
}

/// Every coefficient of `a` equals `b`'s within `rel`.
fn same_coefficients(a: &RossBearing, b: &RossBearing, rel: f64, what: &str) {
    assert_eq!(a.speed_rpm.len(), b.speed_rpm.len(), "{what}");
    assert_eq!(a.frequency_rad_s, b.frequency_rad_s, "{what}");
    for name in NAMES {
        let (ma, mb) = (a.coefficient(name).unwrap(), b.coefficient(name).unwrap());
        for (s, (ra, rb)) in ma.iter().zip(mb).enumerate() {
            for (f, (x, y)) in ra.iter().zip(rb).enumerate() {
                close(*x, *y, rel, &format!("{what}: {name}[{s}][{f}]"));
            }
        }
    }
}

#[test]
fn export_ross_of_a_speed_load_table_needs_no_physical_options_and_equals_the_sommerfeld_table() {
    let tmp = tempfile::tempdir().unwrap();
    let sl = speed_load_table(tmp.path());
    // The equivalent Sommerfeld table: S of every (speed, load) node.
    let mut s: Vec<f64> = LOADS
        .iter()
        .flat_map(|&w| SPEEDS.iter().map(move |&n| sommerfeld(n, w)))
        .collect();
    s.sort_by(f64::total_cmp);
    let som = sweep_table(
        tmp.path(),
        "som",
        "",
        &format!(
            "sommerfeld = [{}]\nfrequency-ratio = [0.5, 1.0, 2.0]",
            list(&s)
        ),
    );
    let physical = |w: &str, speeds: &str| -> Vec<String> {
        [
            ("--diameter-m", format!("{D:?}")),
            ("--length-m", format!("{:?}", LD * D)),
            ("--clearance-m", format!("{C:?}")),
            ("--viscosity-pa-s", format!("{MU:?}")),
            ("--load-n", w.to_string()),
            ("--speed-rpm", speeds.to_string()),
        ]
        .into_iter()
        .flat_map(|(k, v)| [k.to_string(), v])
        .collect()
    };
    let all_speeds = list(&SPEEDS).replace(' ', "");
    for w in LOADS {
        let w = format!("{w}");
        // Synchronous over the speed axis (the default speeds), and a speed x frequency
        // table at one speed (ratios 0.64 to 1.9, inside the table).
        let cases: [(&str, &str, &[f64], Vec<&str>); 2] = [
            ("sync", &all_speeds, &SPEEDS, vec![]),
            (
                "2d",
                "3000",
                &[3000.0],
                vec!["--frequency-rad-s", "200,300,600"],
            ),
        ];
        for (tag, speeds, speed_values, extra) in cases {
            let p = physical(&w, speeds);
            let p: Vec<&str> = p.iter().map(String::as_str).collect();
            let with_physical = [&p[..], &extra].concat();
            // The end nodes' S, written out here, may differ from the library's by an
            // ulp: --extrapolate lets the Sommerfeld export reach them.
            let som_args = [&with_physical[..], &["--extrapolate"]].concat();
            let want = export_to(tmp.path(), &format!("som_{w}_{tag}"), &som, &som_args);
            let mut args = vec!["--load-n", w.as_str()];
            if tag != "sync" {
                args.extend(["--speed-rpm", speeds]);
            }
            args.extend(&extra);
            let got = export_to(tmp.path(), &format!("sl_{w}_{tag}"), &sl, &args);
            same_speeds(&got.speed_rpm, speed_values, "the speeds");
            assert_eq!(got.freq_ratio, want.freq_ratio);
            same_coefficients(&got, &want, 1e-9, &format!("W = {w} N, {tag}"));
            // The physical options given anyway, matching: the same file.
            let checked = export_to(tmp.path(), &format!("chk_{w}_{tag}"), &sl, &with_physical);
            same_coefficients(&checked, &got, 0.0, "options that match the attributes");
        }
    }
}

#[test]
fn export_ross_of_an_off_node_load_interpolates_linearly_between_the_loads() {
    let tmp = tempfile::tempdir().unwrap();
    let sl = speed_load_table(tmp.path());
    let at = |w: &str, name: &str| export_to(tmp.path(), name, &sl, &["--load-n", w]);
    let (lo, hi) = (at("2000", "lo"), at("5000", "hi"));
    let mid = at("3500", "mid");
    let t = (3500.0 - 2000.0) / (5000.0 - 2000.0);
    for name in NAMES {
        let (a, b, m) = (
            lo.coefficient(name).unwrap(),
            hi.coefficient(name).unwrap(),
            mid.coefficient(name).unwrap(),
        );
        for s in 0..SPEEDS.len() {
            let want = a[s][0] + t * (b[s][0] - a[s][0]);
            close(m[s][0], want, 1e-9, &format!("{name} at {} rpm", SPEEDS[s]));
        }
    }
    // Speeds inside the axis: interpolated too; the summary names the load's S.
    let some = export_to(
        tmp.path(),
        "some",
        &sl,
        &["--load-n", "3500", "--speed-rpm", "2000,4000"],
    );
    same_speeds(&some.speed_rpm, &[2000.0, 4000.0], "speeds inside the axis");
}

#[test]
fn export_ross_of_a_speed_load_table_refuses_what_does_not_fit_it() {
    let tmp = tempfile::tempdir().unwrap();
    let sl = speed_load_table(tmp.path());
    let out = tmp.path().join("x.toml");
    let export = |args: &[&str]| {
        let mut all = vec![
            "export",
            "ross",
            sl.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ];
        all.extend(args);
        run(&all)
    };
    let r = export(&[]);
    r.expect_code(2);
    assert!(
        r.stderr.contains("give the load, --load-n W"),
        "{}",
        r.stderr
    );
    for (option, value, attribute) in [
        ("--viscosity-pa-s", "0.03", "viscosity_pa_s"),
        ("--clearance-m", "2e-4", "clearance_m"),
        ("--diameter-m", "0.12", "diameter_m"),
    ] {
        let r = export(&["--load-n", "2000", option, value]);
        r.expect_code(2);
        assert!(
            r.stderr
                .contains(&format!("(root attribute {attribute}); {option} asks for")),
            "{}",
            r.stderr
        );
    }
    let r = export(&["--load-n", "2000", "--speed-rpm", "7000"]);
    r.expect_code(2);
    assert!(
        r.stderr.contains("speed_rpm = 7000 is outside") && r.stderr.contains("--extrapolate"),
        "{}",
        r.stderr
    );
    let r = export(&["--load-n", "9000"]);
    r.expect_code(2);
    assert!(
        r.stderr.contains("load_n = 9000 is outside"),
        "{}",
        r.stderr
    );
    let r = export(&["--load-n", "2000", "--at", "load_n=2000"]);
    r.expect_code(2);
    assert!(r.stderr.contains("not by --at"), "{}", r.stderr);
}

#[test]
fn export_ross_of_a_frequency_hz_axis_maps_it_to_the_ross_frequencies() {
    let tmp = tempfile::tempdir().unwrap();
    let hz = [25.0, 50.0, 100.0];
    let table = sweep_table(
        tmp.path(),
        "hz",
        &operating(),
        &format!(
            "speed-rpm = [3000.0, 6000.0]\nload-n = [4000.0]\nfrequency-hz = [{}]",
            list(&hz)
        ),
    );
    // One load: no option at all.
    let got = export_to(tmp.path(), "hz", &table, &[]);
    let want: Vec<f64> = hz.iter().map(|h| 2.0 * std::f64::consts::PI * h).collect();
    assert_eq!(got.frequency_rad_s.as_deref(), Some(&want[..]));
    same_speeds(&got.speed_rpm, &[3000.0, 6000.0], "the speed axis");
    // At the nodes the coefficients are the table's dimensional columns, in ROSS's frame.
    let raw = raw_hdf5(&table);
    let kxx = got.coefficient("kxx").unwrap();
    let cyy = got.coefficient("cyy").unwrap();
    for (s, _) in [3000.0, 6000.0].iter().enumerate() {
        for f in 0..hz.len() {
            // Row-major over speed (2) x load (1) x frequency_hz (3).
            let row = s * hz.len() + f;
            // ROSS kxx is the table's kyy, ROSS cyy the table's cxx.
            close(
                kxx[s][f],
                raw.value("kyy_n_per_m", row).unwrap(),
                1e-12,
                "kxx",
            );
            close(
                cyy[s][f],
                raw.value("cxx_n_s_per_m", row).unwrap(),
                1e-12,
                "cyy",
            );
        }
    }
    // --at freq_ratio=1: over speed only, at frequency_hz = N / 60 (50 and 100 Hz: nodes).
    let sync = export_to(tmp.path(), "hz_sync", &table, &["--at", "freq_ratio=1"]);
    assert_eq!(sync.frequency_rad_s, None);
    let k = sync.coefficient("kxx").unwrap();
    close(k[0][0], kxx[0][1], 1e-12, "3000 rpm at 50 Hz");
    close(k[1][0], kxx[1][2], 1e-12, "6000 rpm at 100 Hz");
}

#[test]
fn interp_of_a_speed_load_table_names_the_axes_it_interpolates_along() {
    let tmp = tempfile::tempdir().unwrap();
    let sl = speed_load_table(tmp.path());
    let p = sl.to_str().unwrap();
    let r = run(&[
        "interp",
        p,
        "--at",
        "speed_rpm=3000",
        "--at",
        "load_n=3500",
        "--at",
        "freq_ratio=1",
        "-q",
        "kxx,kxx_n_per_m",
    ]);
    r.expect_code(0);
    let method = r.stdout.lines().find(|l| l.starts_with("method")).unwrap();
    assert_eq!(
        method, "method    linear along speed_rpm, load_n and freq_ratio",
        "{}",
        r.stdout
    );
    let r = run(&[
        "interp",
        p,
        "--at",
        "speed_rpm=3000",
        "--at",
        "load_n=3500",
        "--at",
        "freq_ratio=1",
        "--cubic",
        "-q",
        "kxx",
    ]);
    r.expect_code(0);
    assert!(
        r.stdout
            .contains("method    monotone cubic (PCHIP) along speed_rpm, load_n and freq_ratio"),
        "{}",
        r.stdout
    );
    // A Sommerfeld table keeps ln S along sommerfeld.
    let g = golden("lund_thomsen_ld05.h5");
    let r = run(&[
        "interp",
        g.to_str().unwrap(),
        "--at",
        "sommerfeld=0.9",
        "-q",
        "kxx",
    ]);
    assert!(
        r.stdout
            .contains("method    linear in ln S along sommerfeld\n"),
        "{}",
        r.stdout
    );
}

#[test]
fn interp_maps_the_physical_options_onto_the_axes_of_a_speed_load_table() {
    let tmp = tempfile::tempdir().unwrap();
    let sl = speed_load_table(tmp.path());
    let p = sl.to_str().unwrap();
    let r = run(&[
        "interp",
        p,
        "--at",
        "speed_rpm=3000",
        "--at",
        "load_n=3500",
        "--at",
        "freq_ratio=1",
        "-q",
        "kxx,kxx_n_per_m",
    ]);
    r.expect_code(0);
    let by_axes = text_value(&r.stdout, "kxx_n_per_m");
    // The physical options: speed and load onto the axes (synchronous by default), the
    // bearing from the attributes; the same point as by the axes.
    let r = run(&[
        "interp",
        p,
        "--speed-rpm",
        "3000",
        "--load-n",
        "3500",
        "--format",
        "json",
    ]);
    r.expect_code(0);
    assert!(
        r.stdout.contains(
            "\"point\": {\"speed_rpm\": 3000.0, \"load_n\": 3500.0, \"freq_ratio\": 1.0}"
        ),
        "{}",
        r.stdout
    );
    close(
        json_value(&r.stdout, "dimensionless", "kxx_n_per_m"),
        by_axes,
        1e-6,
        "kxx_n_per_m",
    );
    // Given anyway: checked against the recorded values.
    let r = run(&[
        "interp",
        p,
        "--speed-rpm",
        "3000",
        "--load-n",
        "3500",
        "--viscosity-pa-s",
        "0.02",
        "-q",
        "kxx",
    ]);
    r.expect_code(0);
    let r = run(&[
        "interp",
        p,
        "--speed-rpm",
        "3000",
        "--load-n",
        "3500",
        "--clearance-m",
        "2e-4",
        "-q",
        "kxx",
    ]);
    r.expect_code(2);
    assert!(
        r.stderr
            .contains("(root attribute clearance_m); --clearance-m asks for 0.0002"),
        "{}",
        r.stderr
    );
    let r = run(&["interp", p, "--speed-rpm", "3000", "-q", "kxx"]);
    r.expect_code(2);
    assert!(
        r.stderr.contains("give the load, --load-n W"),
        "{}",
        r.stderr
    );
    let r = run(&[
        "interp",
        p,
        "--speed-rpm",
        "3000",
        "--load-n",
        "3500",
        "--at",
        "speed_rpm=3000",
        "-q",
        "kxx",
    ]);
    r.expect_code(2);
    assert!(r.stderr.contains("give one"), "{}", r.stderr);
}

#[test]
fn the_csv_file_of_a_speed_load_table_reads_over_its_axes_and_exports_alike() {
    let tmp = tempfile::tempdir().unwrap();
    let sl = speed_load_table(tmp.path());
    let csv = sl.with_extension("csv");
    let t = open(&csv);
    let axes: Vec<&str> = t.table().axes.iter().map(|a| a.name.as_str()).collect();
    assert_eq!(axes, ["speed_rpm", "load_n", "freq_ratio"]);
    // The CSV records no bearing: the options are needed, and give the HDF5 export.
    let r = run(&[
        "export",
        "ross",
        csv.to_str().unwrap(),
        "--load-n",
        "3500",
        "-o",
        tmp.path().join("x.toml").to_str().unwrap(),
    ]);
    r.expect_code(2);
    assert!(r.stderr.contains("give --diameter-m"), "{}", r.stderr);
    let bearing = [
        "--load-n",
        "3500",
        "--diameter-m",
        "0.1",
        "--length-m",
        "0.05",
        "--clearance-m",
        "1e-4",
        "--viscosity-pa-s",
        "0.02",
    ];
    let from_csv = export_to(tmp.path(), "csv", &csv, &bearing);
    let from_h5 = export_to(tmp.path(), "h5", &sl, &["--load-n", "3500"]);
    same_coefficients(&from_csv, &from_h5, 1e-12, "CSV against HDF5");
}
