//! `[active]` on a fixed-geometry lobed bearing (equal to the locked-pad bearing) and
//! named gain sets (one gain per valve).

use super::*;

/// Fixed geometry: `[active]` on a four-lobe bearing (grooves between the lobes) solves its
/// lands as locked pads; the table equals that of the tilting-pad config with the same pads
/// and `lock-tilt = true` (the same films), value for value.
#[test]
fn active_lobed_bearing_equals_the_locked_pad_bearing() {
    let example = fs::read_to_string(repo_root().join(ACTIVE_EXAMPLE)).unwrap();
    let tail = &example[example.find("[operating]").unwrap()..];
    let tail = tail
        .replace("sommerfeld = [2.0, 1.0, 0.5]", "sommerfeld = [1.0]")
        .replace(
            "supply-pressure-pa = [2.0e6, 5.0e6, 1.0e7]",
            "supply-pressure-pa = [5.0e6]",
        )
        .replace(
            "grid = { circumferential = 30, axial = 30 }",
            "grid = { circumferential = 16, axial = 9 }",
        );
    let lobed = format!(
        "[bearing]\ntype = \"lobed\"\nlength-to-diameter = 0.5\ngrooves = {{ count = 4, width-deg = 10.0, first-center-deg = 0.0 }}\nlobes = {{ preload = 0.25, offset = 0.5 }}\n\n{tail}"
    );
    let locked = format!(
        "[bearing]\ntype = \"tilting-pad\"\nlength-to-diameter = 0.5\npads = {{ count = 4, arc-deg = 80.0, offset = 0.5, preload = 0.25, first-pivot-deg = 45.0 }}\nlock-tilt = true\n\n{tail}"
    );
    let tmp = tempfile::tempdir().unwrap();
    let mut tables = Vec::new();
    for (name, text) in [("lobed", &lobed), ("locked", &locked)] {
        let config = tmp.path().join(format!("{name}.toml"));
        fs::write(&config, text).unwrap();
        let out = tmp.path().join(name);
        run([
            OsStr::new("sweep"),
            config.as_os_str(),
            OsStr::new("-o"),
            out.as_os_str(),
            OsStr::new("--no-progress"),
        ])
        .expect_code(0);
        tables.push(fs::read_to_string(out.join("active_tpjb_4pad_lbp.csv")).unwrap());
    }
    assert!(tables[0].lines().count() > 10);
    assert_eq!(tables[0], tables[1], "lobed and locked-pad tables differ");
}

/// Named gain sets (one gain per valve) in place of the gain_p x gain_d axes: a set with the
/// same gains on both valves reproduces the common-gain table's row; a set that drives only
/// the 45-degree valve stiffens the bearing along 45 degrees, which shows as kxy = kyx
/// growing with kxx (for both valves the cross terms cancel).
#[test]
fn named_gain_sets_give_per_valve_gains() {
    let example = fs::read_to_string(repo_root().join(ACTIVE_EXAMPLE)).unwrap();
    let common = example
        .replace("sommerfeld = [2.0, 1.0, 0.5]", "sommerfeld = [1.0]")
        .replace(
            "supply-pressure-pa = [2.0e6, 5.0e6, 1.0e7]",
            "supply-pressure-pa = [5.0e6]",
        )
        .replace(
            "grid = { circumferential = 30, axial = 30 }",
            "grid = { circumferential = 16, axial = 9 }",
        )
        .replace(
            "frequency-ratio = [0.5, 1.0, 2.0, 4.0]",
            "frequency-ratio = [1.0]",
        );
    let sets = common
        .replace("gain-p = [-3.0e4, -1.5e4, -7.5e3, 0.0, 7.5e3, 1.5e4, 3.0e4]\n", "")
        .replace(
            "gain-d = [0.0, 20.0]",
            "gain-sets = [\n  { name = \"off\", gain-p = [0.0, 0.0] },\n  { name = \"both\", gain-p = [7.5e3, 7.5e3], gain-d = [20.0, 20.0] },\n  { name = \"valve1\", gain-p = [1.0e4, 0.0] },\n]",
        );
    assert_ne!(sets, common);
    let tmp = tempfile::tempdir().unwrap();
    let mut csvs = Vec::new();
    for (name, text) in [("common", &common), ("sets", &sets)] {
        let config = tmp.path().join(format!("{name}.toml"));
        fs::write(&config, text).unwrap();
        let out = tmp.path().join(name);
        run([
            OsStr::new("sweep"),
            config.as_os_str(),
            OsStr::new("-o"),
            out.as_os_str(),
            OsStr::new("--no-progress"),
        ])
        .expect_code(0);
        csvs.push(fs::read_to_string(out.join("active_tpjb_4pad_lbp.csv")).unwrap());
    }
    let rows = |text: &str| -> Vec<BTreeMap<String, String>> {
        let mut lines = text.lines();
        let header: Vec<String> = lines
            .next()
            .unwrap()
            .split(',')
            .map(str::to_string)
            .collect();
        lines
            .map(|l| {
                header
                    .iter()
                    .cloned()
                    .zip(l.split(',').map(str::to_string))
                    .collect()
            })
            .collect()
    };
    let (common, sets) = (rows(&csvs[0]), rows(&csvs[1]));
    assert_eq!(sets.len(), 3);
    assert!(sets[0].contains_key("gain_set") && !sets[0].contains_key("gain_p"));
    let find = |gp: &str, gd: &str| {
        common
            .iter()
            .find(|r| r["gain_p"] == gp && r["gain_d"] == gd)
            .unwrap()
            .clone()
    };
    let num = |r: &BTreeMap<String, String>, k: &str| r[k].parse::<f64>().unwrap();
    for (set, gp, gd) in [(0, "0.0", "0.0"), (1, "7500.0", "20.0")] {
        let c = find(gp, gd);
        for k in ["kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"] {
            assert_eq!(sets[set][k], c[k], "set {set} {k}");
        }
    }
    let (off, one) = (&sets[0], &sets[2]);
    let dkxx = num(one, "kxx") - num(off, "kxx");
    let dkxy = num(one, "kxy") - num(off, "kxy");
    let dkyx = num(one, "kyx") - num(off, "kyx");
    assert!(dkxx > 0.0, "kxx {dkxx}");
    assert!(
        dkxy > 0.5 * dkxx && dkyx > 0.5 * dkxx,
        "dkxx {dkxx}, dkxy {dkxy}, dkyx {dkyx}"
    );
    let both = &sets[1];
    assert!((num(both, "kxy") - num(off, "kxy")).abs() < 0.05 * dkxx);
}
