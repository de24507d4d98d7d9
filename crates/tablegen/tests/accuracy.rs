//! `solver.accuracy` and `solver.error-estimate` as config keys, and the estimates as table
//! contents (docs/error-estimates.md): which datasets and columns a table gets, and that the
//! CSV and HDF5 readers take them.

use tablegen::accuracy::annotate::ERR_MAX;
use tablegen::accuracy::Refinement;
use tablegen::{parse, ConfigError};

fn plain(solver: &str) -> String {
    format!(
        "[bearing]\ntype = \"plain\"\nlength-to-diameter = 0.5\n\
         grooves = {{ count = 2, width-deg = 20.0, first-center-deg = 90.0 }}\n\
         [sweep]\nsommerfeld = [1.0, 0.2]\n[solver]\n{solver}\n[output]\nname = \"t\"\n"
    )
}

fn rule(text: &str) -> (String, String) {
    match parse(text) {
        Err(ConfigError::Rule { key, rule }) => (key, rule),
        other => panic!("expected a rule error, got {other:?}"),
    }
}

#[test]
fn accuracy_and_grid_are_exclusive_and_accuracy_has_a_range() {
    let (key, msg) = rule(&plain(
        "accuracy = 0.01\ngrid = { circumferential = 40, axial = 20 }",
    ));
    assert_eq!(key, "solver.accuracy, solver.grid", "{msg}");
    for bad in ["0.0", "1e-6", "0.6", "nan", "-0.01"] {
        let (key, msg) = rule(&plain(&format!("accuracy = {bad}")));
        assert_eq!(key, "solver.accuracy", "{bad}: {msg}");
    }
    let (key, _) = rule(&plain("accuracy = 0.01\nerror-estimate = false"));
    assert_eq!(key, "solver.accuracy, solver.error-estimate");
}

#[test]
fn accuracy_plans_the_ladder_and_counts_its_largest_grid() {
    let plan = parse(&plain("accuracy = 0.005")).unwrap();
    let Refinement::Target { accuracy, ladder } = &plan.refinement else {
        panic!("{:?}", plan.refinement)
    };
    assert_eq!(*accuracy, 0.005);
    assert_eq!(
        ladder.first().map(|g| (g.circumferential, g.axial)),
        Some((9, 5))
    );
    // The plan's grid is the largest the refinement can reach: the memory estimate's.
    let last = ladder[ladder.len() - 1];
    assert_eq!(
        (plan.grid.circumferential, plan.grid.axial),
        (last.circumferential, last.axial)
    );
    assert_eq!(parse(&plain("")).unwrap().refinement, Refinement::Estimate);
    assert_eq!(
        parse(&plain("error-estimate = false")).unwrap().refinement,
        Refinement::Off
    );
}

#[test]
fn estimates_are_hdf5_datasets_and_err_max_the_last_csv_column_before_status() {
    let plan = parse(&plain("grid = { circumferential = 41, axial = 21 }")).unwrap();
    let t = tablegen::run(&plan, &|| {}).unwrap().table;
    assert_eq!(t.csv_columns.last().map(String::as_str), Some(ERR_MAX));
    for name in [
        "err_eccentricity",
        "err_attitude_deg",
        "err_kxx",
        "err_cyy",
        "err_mcrit",
        ERR_MAX,
    ] {
        let q = t
            .quantities
            .iter()
            .find(|q| q.name == name)
            .unwrap_or_else(|| panic!("{name}"));
        assert!(
            q.values.iter().all(|v| v.is_finite() && *v >= 0.0),
            "{name}: {:?}",
            q.values
        );
    }
    assert!(
        !t.csv_columns.iter().any(|c| c == "err_kxx"),
        "err_kxx is HDF5 only"
    );
    assert!(t.attribute("error_estimate").is_some());
    let dir = tempfile::tempdir().unwrap();
    let (h5, csv) = (dir.path().join("t.h5"), dir.path().join("t.csv"));
    tablegen::io::write_table_pair(&t, &h5, &csv).unwrap();
    let (a, b) = (
        tablegen::io::read_flat(&h5).unwrap(),
        tablegen::io::read_flat(&csv).unwrap(),
    );
    assert_eq!(a.column(ERR_MAX), b.column(ERR_MAX));
    assert_eq!(
        b.column(ERR_MAX),
        Some(
            &t.quantities
                .iter()
                .find(|q| q.name == ERR_MAX)
                .unwrap()
                .values[..]
        )
    );

    let off = parse(&plain(
        "grid = { circumferential = 41, axial = 21 }\nerror-estimate = false",
    ))
    .unwrap();
    let t_off = tablegen::run(&off, &|| {}).unwrap().table;
    assert!(!t_off.quantities.iter().any(|q| q.name.starts_with("err_")));
    // The estimate changes no value of the table's own grid.
    for q in &t_off.quantities {
        let with = t.quantities.iter().find(|p| p.name == q.name).unwrap();
        assert_eq!(with.values, q.values, "{}", q.name);
    }
}
