//! Issue 14, `solver.cavitation` as a list: the cavitation model as a table axis
//! (`family::cavitation_axis`, docs/jfo.md "Tables").
//!
//! The mixed table's rows of each model are those of the table of that model alone, bit for
//! bit (every quantity, its error estimates and status); the readers work on it: interp
//! picks a model's rows and refuses values between the codes, shards merge into the whole
//! table, the ROSS export reads one model's rows (and refuses a missing one).

mod support;

use tablegen::config::ConfigError;
use tablegen::interp::{GridTable, InterpError, Options};
use tablegen::ross::{ross_bearing, ExportOptions, PhysicalBearing};
use tablegen::sweep::{run_shard, Shard};
use tablegen::Table;

fn config(cavitation: &str, extra: &str) -> String {
    format!(
        r#"[bearing]
type = "plain"
length-to-diameter = 0.5
grooves = {{ count = 2, width-deg = 20.0, first-center-deg = 90.0 }}
[sweep]
sommerfeld = [2.03, 0.5, 0.151]
frequency-ratio = [0.5, 1.0]
[solver]
cavitation = {cavitation}
grid = {{ circumferential = 40, axial = 20 }}
{extra}
[output]
name = "axis"
"#
    )
}

fn sweep(text: &str) -> Table {
    support::sweep(text)
}

/// The row of the table of one model alone that row `r` of `mixed` (model `m` of its axis
/// `cavitation`) corresponds to.
fn single_row(mixed: &Table, r: usize) -> (usize, usize) {
    let d = mixed
        .axes
        .iter()
        .position(|a| a.name == "cavitation")
        .unwrap();
    let shape = mixed.shape();
    let inner: usize = shape[d + 1..].iter().product();
    let n = shape[d];
    let (outer, m, i) = (r / (inner * n), (r / inner) % n, r % inner);
    (outer * inner + i, m)
}

/// Every quantity and status of `single`'s rows equals the mixed table's rows of model `m`
/// bit for bit; the mixed table's other quantities (another model's) are NaN there.
fn assert_rows_equal(mixed: &Table, single: &Table, m: usize) {
    let mut compared = 0;
    for r in 0..mixed.len() {
        let (rs, model) = single_row(mixed, r);
        if model != m {
            continue;
        }
        compared += 1;
        assert_eq!(mixed.status[r], single.status[rs]);
        assert_eq!(mixed.status[r], "ok");
        for q in &mixed.quantities {
            let got = q.values[r];
            match single.quantities.iter().find(|x| x.name == q.name) {
                Some(t) => assert_eq!(
                    got.to_bits(),
                    t.values[rs].to_bits(),
                    "{} at row {r} (model {m}): {got} against {}",
                    q.name,
                    t.values[rs]
                ),
                None => {
                    // A JFO-only value, or its error estimate.
                    assert!(got.is_nan(), "{} on model {m}: {got}", q.name);
                    let of = q.name.strip_prefix("err_").unwrap_or(&q.name);
                    let base = mixed.quantities.iter().find(|x| x.name == of).unwrap();
                    assert!(base.description.starts_with("JFO:"), "{}", q.name);
                }
            }
        }
    }
    assert_eq!(compared, single.len());
    // Every quantity of the single table is in the mixed one, and so are its axes.
    for t in &single.quantities {
        assert!(
            mixed.quantities.iter().any(|q| q.name == t.name),
            "{} missing",
            t.name
        );
    }
    let names = |t: &Table| -> Vec<String> {
        t.axes
            .iter()
            .map(|a| a.name.clone())
            .filter(|n| n != "cavitation")
            .collect()
    };
    assert_eq!(names(mixed), names(single));
}

#[test]
fn mixed_rows_equal_each_model_alone() {
    let mixed = sweep(&config(r#"["reynolds", "jfo"]"#, ""));
    let reynolds = sweep(&config(r#""reynolds""#, ""));
    let jfo = sweep(&config(r#""jfo""#, ""));
    assert_rows_equal(&mixed, &reynolds, 0);
    assert_rows_equal(&mixed, &jfo, 1);
    // The JFO rows carry the lands' values (finite), the Swift-Stieber rows NaN.
    assert!(mixed
        .quantities
        .iter()
        .any(|q| q.name == "film_fraction_out_1"));
    let axis = mixed.axes.iter().find(|a| a.name == "cavitation").unwrap();
    assert_eq!(axis.values, vec![0.0, 1.0]);
    assert_eq!(
        mixed.attribute("cavitation_values"),
        Some("0: reynolds (Swift-Stieber), 1: jfo (mass-conserving, Jakobsson-Floberg-Olsson / Elrod-Adams)")
    );
    let attr = mixed.attribute("cavitation").unwrap();
    assert!(attr.starts_with("per row"), "{attr}");
    assert!(
        attr.contains(tablegen::config::common::JFO_ATTRIBUTE),
        "{attr}"
    );
    // The CSV has the axis among its columns, between the static columns and the frequency.
    let c = &mixed.csv_columns;
    let at = |n: &str| c.iter().position(|x| x == n).unwrap();
    assert!(at("flow_side") < at("cavitation") && at("cavitation") < at("freq_ratio"));
}

#[test]
fn models_keep_the_listed_order() {
    // The codes follow the list: jfo first here.
    let mixed = sweep(&config(r#"["jfo", "gumbel"]"#, ""));
    let gumbel = sweep(&config(r#""gumbel""#, ""));
    let jfo = sweep(&config(r#""jfo""#, ""));
    assert_rows_equal(&mixed, &jfo, 0);
    assert_rows_equal(&mixed, &gumbel, 1);
    assert_eq!(
        mixed.attribute("cavitation_values"),
        Some("0: jfo (mass-conserving, Jakobsson-Floberg-Olsson / Elrod-Adams), 1: gumbel (half-Sommerfeld)")
    );
}

#[track_caller]
fn refused(text: &str, key: &str, words: &str) {
    match tablegen::parse(text) {
        Err(ConfigError::Rule { key: k, rule }) => {
            assert_eq!(k, key, "{rule}");
            assert!(rule.contains(words), "{rule}");
        }
        Err(e) => panic!("not a rule error: {e}"),
        Ok(_) => panic!("accepted:\n{text}"),
    }
}

#[test]
fn config_rules() {
    refused(
        &config(r#"["reynolds", "jfo", "reynolds"]"#, ""),
        "solver.cavitation",
        "must not repeat",
    );
    refused(&config("[]", ""), "solver.cavitation", "at least one");
    // Every listed model must be one the family takes.
    let plain = config(r#"["reynolds", "jfo"]"#, "").replace(
        "grooves = { count = 2, width-deg = 20.0, first-center-deg = 90.0 }",
        "",
    );
    refused(&plain, "solver.cavitation", "\"jfo\" in the list");
    // The JFO frequency rule holds with jfo in the list.
    let zero = config(r#"["reynolds", "jfo"]"#, "").replace(
        "frequency-ratio = [0.5, 1.0]",
        "frequency-ratio = [0.0, 1.0]",
    );
    refused(
        &zero,
        "sweep.frequency-ratio",
        "\"jfo\" in solver.cavitation",
    );
    // Without jfo, 0 stays allowed.
    let zero_ss = zero.replace(r#"["reynolds", "jfo"]"#, r#"["reynolds", "gumbel"]"#);
    assert!(tablegen::parse(&zero_ss).is_ok());
    // An unknown name is a parse error naming the variants.
    match tablegen::parse(&config(r#"["reynolds", "elrod"]"#, "")) {
        Err(ConfigError::Parse(m)) => assert!(m.contains("elrod") && m.contains("jfo"), "{m}"),
        other => panic!("{other:?}"),
    }
    // A single string is no axis.
    let plan = tablegen::parse(&config(r#""jfo""#, "")).unwrap();
    assert_eq!(plan.family.equilibrium_axes().len(), 0);
    let plan = tablegen::parse(&config(r#"["jfo"]"#, "")).unwrap();
    assert_eq!(plan.family.equilibrium_axes().len(), 1);
    assert_eq!(plan.n_equilibrium_points(), 3);
}

#[test]
fn interp_picks_a_model_and_refuses_between_codes() {
    let mixed = GridTable::from_table(sweep(&config(r#"["reynolds", "jfo"]"#, ""))).unwrap();
    let reynolds = GridTable::from_table(sweep(&config(r#""reynolds""#, ""))).unwrap();
    let jfo = GridTable::from_table(sweep(&config(r#""jfo""#, ""))).unwrap();
    let opts = Options::default();
    for (code, single) in [(0.0, &reynolds), (1.0, &jfo)] {
        for s in [0.3, 0.5, 1.2] {
            for name in ["kxx", "cyx", "attitude_deg", "eccentricity"] {
                let got = mixed
                    .interpolate(
                        name,
                        &[("sommerfeld", s), ("cavitation", code), ("freq_ratio", 0.7)],
                        &opts,
                    )
                    .unwrap();
                let want = single
                    .interpolate(name, &[("sommerfeld", s), ("freq_ratio", 0.7)], &opts)
                    .unwrap();
                assert_eq!(got.to_bits(), want.to_bits(), "{name} at S = {s}");
            }
        }
    }
    // Between the codes, beyond them, or none given: refused, also with extrapolation.
    let extrapolate = Options {
        allow_extrapolation: true,
        ..Options::default()
    };
    for at in [Some(0.5), Some(2.0), Some(-1.0), None] {
        let mut point = vec![("sommerfeld", 0.5), ("freq_ratio", 1.0)];
        point.extend(at.map(|c| ("cavitation", c)));
        for o in [&opts, &extrapolate] {
            match mixed.interpolate("kxx", &point, o) {
                Err(e @ InterpError::NotAValue { .. }) => {
                    let m = e.to_string();
                    assert!(m.contains("one of 0, 1") && m.contains("1: jfo"), "{m}");
                }
                other => panic!("cavitation = {at:?}: {other:?}"),
            }
        }
    }
}

#[test]
fn csv_of_a_mixed_table_reads_back_over_the_axis() {
    let table = sweep(&config(r#"["reynolds", "jfo"]"#, ""));
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("axis.csv");
    tablegen::io::write_csv(&table, &path).unwrap();
    let g = GridTable::open(&path).unwrap();
    let names: Vec<&str> = g.axes().iter().map(|a| a.name.as_str()).collect();
    assert_eq!(names, ["sommerfeld", "cavitation", "freq_ratio"]);
    let at = [
        ("sommerfeld", 0.5),
        ("cavitation", 1.0),
        ("freq_ratio", 1.0),
    ];
    let h5 = GridTable::from_table(table).unwrap();
    let opts = Options::default();
    assert_eq!(
        g.interpolate("kxy", &at, &opts).unwrap(),
        h5.interpolate("kxy", &at, &opts).unwrap()
    );
    assert!(matches!(
        g.interpolate("kxy", &[("sommerfeld", 0.5), ("cavitation", 0.5)], &opts),
        Err(InterpError::NotAValue { .. })
    ));
}

#[test]
fn shards_merge_into_the_whole_table() {
    let text = config(r#"["reynolds", "jfo"]"#, "");
    let plan = tablegen::parse(&text).unwrap();
    let whole = tablegen::run(&plan, &|| {}).unwrap().table;
    // Two shards: one holds every Swift-Stieber point, the other every JFO point (points
    // alternate models); three shards mix them.
    for count in [2, 3] {
        let shards: Vec<Table> = (0..count)
            .map(|index| {
                run_shard(&plan, Some(Shard { index, count }), &|| {})
                    .unwrap()
                    .table
            })
            .collect();
        let merged = tablegen::merge::merge(&shards).unwrap();
        assert_eq!(merged.status, whole.status);
        assert_eq!(merged.quantities.len(), whole.quantities.len());
        for (a, b) in merged.quantities.iter().zip(&whole.quantities) {
            assert_eq!(a.name, b.name);
            let same = a
                .values
                .iter()
                .zip(&b.values)
                .all(|(x, y)| x.to_bits() == y.to_bits());
            assert!(same, "{} differs after merging {count} shards", a.name);
        }
        assert_eq!(
            tablegen::io::table_id(&merged),
            tablegen::io::table_id(&whole)
        );
    }
}

#[test]
fn ross_export_reads_one_model() {
    let bearing = PhysicalBearing::new(0.1, 0.05, 1e-4, 0.02, 2000.0).unwrap();
    let speeds = [3000.0, 4000.0];
    let mixed = GridTable::from_table(sweep(&config(r#"["reynolds", "jfo"]"#, ""))).unwrap();
    for (code, single) in [(0.0, r#""reynolds""#), (1.0, r#""jfo""#)] {
        let single = GridTable::from_table(sweep(&config(single, ""))).unwrap();
        let opts = ExportOptions {
            at: vec![("cavitation".into(), code)],
            ..ExportOptions::default()
        };
        let got = ross_bearing(&mixed, &bearing, &speeds, &opts).unwrap();
        let want = ross_bearing(&single, &bearing, &speeds, &ExportOptions::default()).unwrap();
        assert_eq!(got.stiffness, want.stiffness);
        assert_eq!(got.damping, want.damping);
    }
    // Without a model, or between two: refused, naming the axis.
    for at in [vec![], vec![("cavitation".to_string(), 0.5)]] {
        let opts = ExportOptions {
            at,
            ..ExportOptions::default()
        };
        let e = ross_bearing(&mixed, &bearing, &speeds, &opts).unwrap_err();
        assert!(e.to_string().contains("cavitation"), "{e}");
    }
}

/// A family with its own equilibrium axis (a multirecess bearing over supply pressure): the
/// cavitation axis comes after it, and each model's rows are those of the model alone.
#[test]
fn composes_with_the_family_axes() {
    let text = |cavitation: &str| {
        format!(
            r#"[bearing]
type = "multirecess"
length-to-diameter = 1.0
recesses = {{ count = 4, arc-deg = 60.0, length-fraction = 0.5, first-center-deg = 0.0, depth-m = 5.0e-4 }}
restrictor = {{ type = "capillary", design-pressure-ratio = 0.5 }}
[operating]
diameter-m = 0.1
clearance-m = 1.0e-4
viscosity-pa-s = 0.02
supply-pressure-pa = 2.0e6
bulk-modulus-pa = 1.5e9
[sweep]
speed-rpm = [3000.0]
load-n = [2000.0, 5000.0]
supply-pressure-pa = [1.0e6, 2.0e6]
frequency-hz = [0.0, 50.0]
[solver]
cavitation = {cavitation}
grid = {{ circumferential = 20, axial = 10 }}
[output]
name = "mr"
"#
        )
    };
    let mixed = sweep(&text(r#"["reynolds", "gumbel"]"#));
    let names: Vec<&str> = mixed.axes.iter().map(|a| a.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "speed_rpm",
            "load_n",
            "supply_pressure",
            "cavitation",
            "frequency_hz"
        ]
    );
    assert_eq!(mixed.attribute("equilibrium_axes"), Some("4"));
    assert_rows_equal(&mixed, &sweep(&text(r#""reynolds""#)), 0);
    assert_rows_equal(&mixed, &sweep(&text(r#""gumbel""#)), 1);
    // JFO beside Swift-Stieber (positive frequencies: a JFO row's damping is Im Z / w): the
    // JFO rows' cavity angles are declared by the family, NaN on the Swift-Stieber rows.
    let positive = |c: &str| text(c).replace("frequency-hz = [0.0, 50.0]", "frequency-hz = [50.0]");
    let mixed = sweep(&positive(r#"["reynolds", "jfo"]"#));
    assert_rows_equal(&mixed, &sweep(&positive(r#""reynolds""#)), 0);
    assert_rows_equal(&mixed, &sweep(&positive(r#""jfo""#)), 1);
    assert!(mixed
        .quantities
        .iter()
        .any(|q| q.name == "cavity_start_deg_1"));
}

/// A tilting-pad bearing: the JFO rows' per-pad values (`Family::model_extras`) are NaN on
/// the Swift-Stieber rows, and each model's rows equal the model alone.
#[test]
fn tilting_pads_list_both_models() {
    let text = |cavitation: &str| {
        format!(
            r#"[bearing]
type = "tilting-pad"
length-to-diameter = 0.5
pads = {{ count = 5, arc-deg = 60.0, offset = 0.5, preload = 0.25, load = "between-pads" }}
[sweep]
sommerfeld = [2.0, 0.5]
frequency-ratio = [0.5, 1.0]
[solver]
cavitation = {cavitation}
grid = {{ circumferential = 20, axial = 10 }}
tolerance = 1e-7
max-iterations = 100
[output]
name = "tp"
"#
        )
    };
    let mixed = sweep(&text(r#"["reynolds", "jfo"]"#));
    assert_rows_equal(&mixed, &sweep(&text(r#""reynolds""#)), 0);
    assert_rows_equal(&mixed, &sweep(&text(r#""jfo""#)), 1);
    assert!(mixed
        .quantities
        .iter()
        .any(|q| q.name == "film_fraction_out_5"));
}
