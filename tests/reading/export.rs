//! `export ross` of Sommerfeld tables, and the recorded physical values.

use super::*;

// ---------------------------------------------------------------------------------------
// export ross
// ---------------------------------------------------------------------------------------

fn export(table: &Path, out: &Path, extra: &[&str]) -> Run {
    let mut args: Vec<&str> = vec!["export", "ross", table.to_str().unwrap()];
    for (k, v) in BEARING {
        args.extend([k, v]);
    }
    args.extend(extra);
    args.extend(["-o", out.to_str().unwrap()]);
    run(&args)
}

/// `interp` of `table` at `rpm` for [`BEARING`], as JSON.
fn interp_json(table: &Path, rpm: &str) -> String {
    let mut args: Vec<&str> = vec!["interp", table.to_str().unwrap(), "--format", "json"];
    for (k, v) in BEARING {
        args.extend([k, v]);
    }
    args.extend(["--speed-rpm", rpm]);
    let r = run(&args);
    r.expect_code(0);
    r.stdout
}

#[test]
fn export_ross_writes_the_toml_that_ross_reads_over_speed() {
    let tmp = tempfile::tempdir().unwrap();
    let table = golden("lund_thomsen_ld05.h5");
    let out = tmp.path().join("brg.toml");
    export(
        &table,
        &out,
        &["--speed-rpm", "6000,1000,3000", "--tag", "lt", "--n", "3"],
    )
    .expect_code(0);
    let text = fs::read_to_string(&out).unwrap();
    let sections: Vec<&str> = text.lines().filter(|l| l.starts_with('[')).collect();
    assert_eq!(sections, ["[BearingElement_lt]"]);
    let brg = RossBearing::from_toml(&text).unwrap();
    assert_eq!((brg.tag.as_str(), brg.node), ("lt", 3));
    let omega = |rpm: f64| 2.0 * std::f64::consts::PI * rpm / 60.0;
    assert_eq!(
        brg.speed_rad_s,
        vec![omega(1000.0), omega(3000.0), omega(6000.0)]
    );
    assert!(brg.frequency_rad_s.is_none());
    // The keys of ROSS 3.1's BearingElement.save(), each coefficient a list over speed.
    for key in [
        "kxx", "kxy", "kyx", "kyy", "kzz", "cxx", "cxy", "cyx", "cyy", "czz", "mxx", "mxy", "myx",
        "myy", "mzz",
    ] {
        let line = text
            .lines()
            .find(|l| l.starts_with(&format!("{key} = [")))
            .unwrap_or_else(|| panic!("no {key} in\n{text}"));
        assert_eq!(line.matches(',').count(), 2, "{line}");
        assert!(!line.contains("[["), "{line}");
    }
    for key in [
        "n = 3",
        "tag = \"lt\"",
        "speed = [",
        "interpolation = \"pchip\"",
    ] {
        assert!(
            text.lines().any(|l| l.starts_with(key)),
            "no {key} in\n{text}"
        );
    }
    assert!(!text.contains("frequency ="), "{text}");

    // Against `interp` at 3000 rpm (the table's frame, physical units): the frame map.
    let json = interp_json(&table, "3000");
    let t = |q: &str| json_value(&json, "physical", q);
    let kt = [[t("kxx"), t("kxy")], [t("kyx"), t("kyy")]];
    let ct = [[t("cxx"), t("cxy")], [t("cyx"), t("cyy")]];
    let (kr, cr) = (to_ross_frame(kt), to_ross_frame(ct));
    let names = [["xx", "xy"], ["yx", "yy"]];
    for i in 0..2 {
        for j in 0..2 {
            let k = brg.coefficient(&format!("k{}", names[i][j])).unwrap()[1][0];
            let c = brg.coefficient(&format!("c{}", names[i][j])).unwrap()[1][0];
            assert!(
                (k - kr[i][j]).abs() <= 1e-12 * k.abs(),
                "k{}: {k} vs {}",
                names[i][j],
                kr[i][j]
            );
            assert!(
                (c - cr[i][j]).abs() <= 1e-12 * c.abs(),
                "c{}: {c} vs {}",
                names[i][j],
                cr[i][j]
            );
        }
    }
    // By hand: ROSS's horizontal kxx is the table's horizontal kyy times W / C, its kyx
    // minus the table's kxy, and its cxx the table's cyy times W / (C Omega).
    let dimensionless = |q: &str| json_value(&json, "dimensionless", q);
    let kxx = brg.coefficient("kxx").unwrap()[1][0];
    assert!((kxx - dimensionless("kyy") * 2000.0 / 1e-4).abs() <= 1e-9 * kxx.abs());
    let kyx = brg.coefficient("kyx").unwrap()[1][0];
    assert!((kyx + dimensionless("kxy") * 2000.0 / 1e-4).abs() <= 1e-9 * kyx.abs());
    let cxx = brg.coefficient("cxx").unwrap()[1][0];
    assert!((cxx - dimensionless("cyy") * 2000.0 / (1e-4 * omega(3000.0))).abs() <= 1e-9 * cxx);
    // The Lund & Thomsen bearing turning from x to y: the cross-coupling pattern of
    // forward whirl in ROSS's frame (kxy > 0 > kyx), as ROSS's own solver gives it.
    assert!(brg.coefficient("kxy").unwrap()[1][0] > 0.0 && kyx < 0.0);
}

#[test]
fn export_ross_writes_speed_by_frequency_tables() {
    let tmp = tempfile::tempdir().unwrap();
    let table = golden("three_lobe_ld05.h5");
    // One speed: the default frequencies are the table's ratios times the speed.
    let out = tmp.path().join("one.toml");
    export(&table, &out, &["--speed-rpm", "3000"]).expect_code(0);
    let brg = RossBearing::from_toml(&fs::read_to_string(&out).unwrap()).unwrap();
    let w = 2.0 * std::f64::consts::PI * 50.0;
    assert_eq!(brg.frequency_rad_s, Some(vec![0.5 * w, w, 2.0 * w]));
    assert_eq!(brg.coefficient("kxx").unwrap().len(), 1);
    assert_eq!(brg.coefficient("kxx").unwrap()[0].len(), 3);

    // Several speeds and chosen frequencies: len(speed) x len(frequency) nested lists.
    let out = tmp.path().join("grid.toml");
    let r = export(
        &table,
        &out,
        &[
            "--speed-rpm-range",
            "3000:5000:3",
            "--frequency-rad-s",
            "300,400,500,600",
        ],
    );
    r.expect_code(0);
    let text = fs::read_to_string(&out).unwrap();
    assert!(text.lines().any(|l| l.starts_with("kxx = [[")), "{text}");
    let brg = RossBearing::from_toml(&text).unwrap();
    assert_eq!(brg.speed_rpm.len(), 3);
    assert_eq!(
        brg.frequency_rad_s.as_deref(),
        Some(&[300.0, 400.0, 500.0, 600.0][..])
    );
    for name in ["kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"] {
        let m = brg.coefficient(name).unwrap();
        assert_eq!(m.len(), 3, "{name}");
        assert!(m.iter().all(|row| row.len() == 4), "{name}");
    }
    // Each pair is the table at freq_ratio = frequency / Omega, through the frame map.
    let grid = open(&table);
    let speed_rpm = 4000.0;
    let omega = 2.0 * std::f64::consts::PI * speed_rpm / 60.0;
    let s = 0.03 * (speed_rpm / 60.0) * 0.05 * 0.1 * 500.0f64.powi(2) / 2000.0;
    let kyy = grid
        .interpolate(
            "kyy",
            &[("sommerfeld", s), ("freq_ratio", 500.0 / omega)],
            &linear(),
        )
        .unwrap();
    let got = brg.coefficient("kxx").unwrap()[1][2];
    assert!(
        (got - kyy * W_OVER_C).abs() <= 1e-9 * got.abs(),
        "{got} vs {}",
        kyy * W_OVER_C
    );

    // A frequency outside the table's ratios at some speed, given explicitly: refused,
    // naming the frequencies that suit every speed.
    let r = export(
        &table,
        &out,
        &["--speed-rpm", "3000,4000", "--frequency-rad-s", "100,400"],
    );
    r.expect_code(2);
    assert!(
        r.stderr
            .contains("outside the table's freq_ratio values [0.5, 2]")
            && r.stderr.contains("rad/s suit every speed"),
        "{}",
        r.stderr
    );
}

#[test]
fn export_ross_over_a_speed_range_defaults_to_synchronous_whirl() {
    // Issue 9: every freq_ratio times every speed fell outside the table for any two
    // speeds, so the default export of a speed range failed. Now: synchronous whirl
    // (freq_ratio = 1) at each speed, over speed only.
    let tmp = tempfile::tempdir().unwrap();
    let table = golden("three_lobe_ld05.h5");
    let out = tmp.path().join("sync.toml");
    let r = export(&table, &out, &["--speed-rpm-range", "1000:6000:6"]);
    r.expect_code(0);
    assert!(r.stdout.contains("synchronous"), "{}", r.stdout);
    let text = fs::read_to_string(&out).unwrap();
    assert!(!text.contains("frequency ="), "{text}");
    assert!(
        text.contains("synchronous whirl (freq_ratio = 1)"),
        "{text}"
    );
    let brg = RossBearing::from_toml(&text).unwrap();
    assert!(brg.frequency_rad_s.is_none());
    assert_eq!(brg.speed_rpm.len(), 6);
    let grid = open(&table);
    for (i, rpm) in [1000.0, 2000.0, 3000.0, 4000.0, 5000.0, 6000.0]
        .iter()
        .enumerate()
    {
        let s = 0.03 * (rpm / 60.0) * 0.05 * 0.1 * 500.0f64.powi(2) / 2000.0;
        let kyy = grid
            .interpolate("kyy", &[("sommerfeld", s), ("freq_ratio", 1.0)], &linear())
            .unwrap();
        let got = brg.coefficient("kxx").unwrap()[i][0];
        assert!(
            (got - kyy * W_OVER_C).abs() <= 1e-9 * got.abs(),
            "{rpm} rpm: {got} vs {}",
            kyy * W_OVER_C
        );
    }
    // An explicit --at freq_ratio=1 (once "coordinate freq_ratio is given twice") gives the
    // same file, for one speed as for several.
    let explicit = tmp.path().join("explicit.toml");
    export(
        &table,
        &explicit,
        &["--speed-rpm-range", "1000:6000:6", "--at", "freq_ratio=1"],
    )
    .expect_code(0);
    assert_eq!(fs::read_to_string(&explicit).unwrap(), text);
    let one = tmp.path().join("one.toml");
    export(
        &table,
        &one,
        &["--speed-rpm", "3000", "--at", "freq_ratio=1"],
    )
    .expect_code(0);
    let brg = RossBearing::from_toml(&fs::read_to_string(&one).unwrap()).unwrap();
    assert!(brg.frequency_rad_s.is_none());
    // Another ratio at every speed; a ratio outside the table; both ways at once.
    export(
        &table,
        &one,
        &["--speed-rpm", "3000,4000", "--at", "freq_ratio=2"],
    )
    .expect_code(0);
    let r = export(
        &table,
        &one,
        &["--speed-rpm", "3000", "--at", "freq_ratio=3"],
    );
    r.expect_code(2);
    assert!(r.stderr.contains("freq_ratio 3 is outside"), "{}", r.stderr);
    let r = export(
        &table,
        &one,
        &[
            "--speed-rpm",
            "3000",
            "--at",
            "freq_ratio=1",
            "--frequency-rad-s",
            "300",
        ],
    );
    r.expect_code(2);
    assert!(r.stderr.contains("not both"), "{}", r.stderr);
}

/// `interp` of `table` for [`BEARING`] with load `load` at `rpm`, with `extra` options.
fn interp_physical(table: &Path, load: &str, rpm: &str, extra: &[&str]) -> Run {
    let mut args: Vec<&str> = vec!["interp", table.to_str().unwrap()];
    for (k, v) in BEARING {
        args.extend([k, if k == "--load-n" { load } else { v }]);
    }
    args.extend(["--speed-rpm", rpm]);
    args.extend(extra);
    run(&args)
}

#[test]
fn interp_of_a_physical_bearing_defaults_to_synchronous_whirl() {
    let table = golden("three_lobe_ld05.h5");
    // Once "no coordinate for axis freq_ratio": now freq_ratio = 1, said in one line.
    let r = interp_physical(&table, "2000", "3000", &[]);
    r.expect_code(0);
    let notes: Vec<&str> = r
        .stdout
        .lines()
        .filter(|l| l.contains("synchronous"))
        .collect();
    assert_eq!(notes.len(), 1, "{}", r.stdout);
    assert!(notes[0].starts_with("note"), "{}", r.stdout);
    assert!(r.stdout.contains("freq_ratio = 1"), "{}", r.stdout);
    let s = 0.03 * 50.0 * 0.05 * 0.1 * 500.0f64.powi(2) / 2000.0;
    let want = open(&table)
        .interpolate("kxx", &[("sommerfeld", s), ("freq_ratio", 1.0)], &linear())
        .unwrap();
    let got = text_value(&r.stdout, "kxx");
    assert!((got - want).abs() <= 1e-6 * want.abs(), "{got} vs {want}");
    // A given freq_ratio is kept, without the note.
    let r = interp_physical(&table, "2000", "3000", &["--at", "freq_ratio=2"]);
    r.expect_code(0);
    assert!(!r.stdout.contains("synchronous"), "{}", r.stdout);
    // JSON: the note is in "notes".
    let r = interp_physical(&table, "2000", "3000", &["--format", "json"]);
    r.expect_code(0);
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(v["point"]["freq_ratio"].as_f64(), Some(1.0));
    assert!(
        v["notes"].to_string().contains("synchronous"),
        "{}",
        r.stdout
    );
}

/// The golden active chamber table holds for 2400 rpm (root attribute
/// operating_speed_rpm); with W = 1500 N, 2400 rpm is S = 1 and 3000 rpm S = 1.25, both
/// inside its Sommerfeld axis.
const CHAMBER_AT: [&str; 6] = [
    "--at",
    "gain_pressure=0",
    "--at",
    "gain_p=0",
    "--at",
    "gain_d=0",
];

#[test]
fn reading_an_active_table_at_another_speed_is_refused() {
    let table = golden("active_tpjb_4pad_chamber.h5");
    let r = interp_physical(&table, "1500", "2400", &CHAMBER_AT);
    r.expect_code(0);
    let r = interp_physical(&table, "1500", "3000", &CHAMBER_AT);
    r.expect_code(2);
    let want = "the table holds for 2400 rpm only (root attribute operating_speed_rpm); \
                --speed-rpm asks for 3000";
    assert!(r.stderr.contains(want), "{}", r.stderr);
    // export ross: the same check, the same message.
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("x.toml");
    let mut args: Vec<&str> = vec!["export", "ross", table.to_str().unwrap()];
    for (k, v) in BEARING {
        args.extend([k, if k == "--load-n" { "1500" } else { v }]);
    }
    args.extend(["--speed-rpm", "2400,3000", "-o", out.to_str().unwrap()]);
    args.extend(CHAMBER_AT);
    let r = run(&args);
    r.expect_code(2);
    assert!(r.stderr.contains(want), "{}", r.stderr);
    assert!(!out.exists());
}

#[test]
fn reading_a_table_for_another_physical_bearing_is_refused() {
    // A table that records the physical bearing it holds for (as the sweep writes them
    // when the config's [operating] gives it): the Lund & Thomsen golden table with the
    // attributes of BEARING added.
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("recorded.h5");
    {
        let _no_fork = FORK_GUARD.write().unwrap_or_else(|e| e.into_inner());
        let mut t = read_hdf5_table(&golden("lund_thomsen_ld05.h5")).unwrap();
        for (k, v) in [
            ("diameter_m", "0.1"),
            ("clearance_m", "0.0001"),
            ("viscosity_pa_s", "0.03"),
            ("length_m", "0.05"),
        ] {
            t.attributes.push((k.to_string(), v.to_string()));
        }
        tablegen::io::write_hdf5(&t, &path).unwrap();
    }
    // The recorded bearing: read as before (and within 1e-9 relative).
    interp_physical(&path, "2000", "3000", &[]).expect_code(0);
    let cases: [(&str, &str, &str); 3] = [
        (
            "--clearance-m",
            "1.2e-4",
            "C = 0.0001 m only (root attribute clearance_m); --clearance-m asks for 0.00012",
        ),
        (
            "--viscosity-pa-s",
            "0.02",
            "mu = 0.03 Pa s only (root attribute viscosity_pa_s); --viscosity-pa-s asks for 0.02",
        ),
        (
            "--diameter-m",
            "0.2",
            "D = 0.1 m only (root attribute diameter_m); --diameter-m asks for 0.2",
        ),
    ];
    for (option, value, message) in cases {
        let mut args: Vec<&str> = vec!["interp", path.to_str().unwrap()];
        for (k, v) in BEARING {
            let v = if k == option { value } else { v };
            // Keep L/D at the table's 0.5 when D changes.
            let v = if option == "--diameter-m" && k == "--length-m" {
                "0.1"
            } else {
                v
            };
            args.extend([k, v]);
        }
        args.extend(["--speed-rpm", "3000"]);
        let r = run(&args);
        r.expect_code(2);
        assert!(r.stderr.contains(message), "{option}: {}", r.stderr);
        // export ross refuses the same bearing with the same message.
        let out = tmp.path().join("x.toml");
        args[0] = "ross";
        let mut export_args = vec!["export"];
        export_args.extend(args.iter().copied());
        export_args.extend(["-o", out.to_str().unwrap()]);
        let r = run(&export_args);
        r.expect_code(2);
        assert!(r.stderr.contains(message), "export {option}: {}", r.stderr);
    }
}

#[test]
fn a_diameter_in_millimetres_gets_a_hint_on_the_units() {
    let table = golden("lund_thomsen_ld05.h5");
    let r = run(&[
        "interp",
        table.to_str().unwrap(),
        "--diameter-m",
        "100",
        "--length-m",
        "50",
        "--clearance-m",
        "1e-4",
        "--viscosity-pa-s",
        "0.03",
        "--load-n",
        "2000",
        "--speed-rpm",
        "3000",
    ]);
    r.expect_code(2);
    assert!(r.stderr.contains("0.0 to 0.0 rpm"), "{}", r.stderr);
    assert!(
        r.stderr.contains("D, L and C are in metres"),
        "{}",
        r.stderr
    );
    // A plausible bearing outside the table gets no such hint.
    let r = interp_physical(&table, "2000", "30000", &[]);
    r.expect_code(2);
    assert!(!r.stderr.contains("metres"), "{}", r.stderr);
}

#[test]
fn export_ross_refuses_speeds_outside_the_table_and_a_wrong_bearing() {
    let tmp = tempfile::tempdir().unwrap();
    let table = golden("lund_thomsen_ld05.h5");
    let out = tmp.path().join("x.toml");
    let r = export(&table, &out, &["--speed-rpm", "3000,30000"]);
    r.expect_code(2);
    assert!(
        r.stderr.contains("speed 30000 rpm gives S = 9.375")
            && r.stderr
                .contains("[0.042, 6.43], which is 134.4 to 20576.0 rpm"),
        "{}",
        r.stderr
    );
    assert!(!out.exists(), "a failed export wrote {}", out.display());
    export(
        &table,
        &out,
        &["--speed-rpm", "3000,30000", "--extrapolate"],
    )
    .expect_code(0);
    // L/D of the bearing must be the table's.
    let r = run(&[
        "export",
        "ross",
        table.to_str().unwrap(),
        "--diameter-m",
        "0.1",
        "--length-m",
        "0.1",
        "--clearance-m",
        "1e-4",
        "--viscosity-pa-s",
        "0.03",
        "--load-n",
        "2000",
        "--speed-rpm",
        "3000",
        "-o",
        out.to_str().unwrap(),
    ]);
    r.expect_code(2);
    assert!(
        r.stderr.contains("L/D = 1 but the table is for L/D = 0.5"),
        "{}",
        r.stderr
    );
    // A table of prescribed eccentricities is read over its Sommerfeld numbers.
    let plain = golden("plain_ld1.h5");
    let r = run(&[
        "export",
        "ross",
        plain.to_str().unwrap(),
        "--diameter-m",
        "0.1",
        "--length-m",
        "0.1",
        "--clearance-m",
        "1e-4",
        "--viscosity-pa-s",
        "0.03",
        "--load-n",
        "20000",
        "--speed-rpm-range",
        "1000:5000:5",
        "-o",
        out.to_str().unwrap(),
    ]);
    r.expect_code(0);
    let brg = RossBearing::from_toml(&fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(brg.speed_rpm.len(), 5);
}
