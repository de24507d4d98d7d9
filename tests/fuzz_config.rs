//! Fuzz test of the config parser (issue 10): mutants of the bundled example configs, run
//! through the real command line.
//!
//! Each case takes one configs/*.toml, makes it cheap (coarse grid, at most two values per
//! sweep axis) and applies one to four random mutations: a value replaced by an extreme or
//! ill-typed one (NaN, inf, 1e300, -1, 0, "", [], [0, 0], ...), a key deleted, an unknown key
//! added, an array element repeated, a number scaled. Then:
//!
//! - `bearing-tables sweep` never panics or aborts: it exits 0 or 2 (2 with an `error:` line);
//! - the library's `tablegen::parse` and the binary agree on accepting it;
//! - for every accepted config that is cheap enough to sweep here, the tables written are
//!   read by `info` (both files) and by `interp` at the first value of every axis (exit 0).
//!
//! The suite runs 48 cases (about a minute in release). A longer run:
//!
//! ```text
//! PROPTEST_CASES=2000 FUZZ_SEED=7 cargo test --release -p bearing-tables --test fuzz_config
//! ```
//!
//! (`FUZZ_SEED` picks the random cases: the suite always runs the same ones, seed 2026;
//! `FUZZ_VERBOSE=1` prints whether each mutant was refused, swept or too expensive to sweep.)
//!
//! Failures are not persisted to a file; proptest prints the shrunk mutant's config.

#[path = "support/mod.rs"]
mod support;

use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence, RngSeed};
use std::path::Path;
use support::{repo_root, run};
use toml::Value;

/// The example configs the mutants start from.
const CONFIGS: [&str; 10] = [
    "plain_ld1.toml",
    "lund_thomsen_ld05.toml",
    "three_lobe_ld05.toml",
    "grooved_ld05_speed_load.toml",
    "tpjb_4pad_lbp.toml",
    "tpjb_4pad_lop.toml",
    "tpjb_5pad_lbp.toml",
    "tpjb_4pad_chamber.toml",
    "active_tpjb_4pad_lbp.toml",
    "active_tpjb_4pad_chamber.toml",
];

/// Values a mutation puts in place of another, of every type TOML has.
fn replacement(k: usize) -> Value {
    let f = Value::Float;
    let pool: [Value; 22] = [
        f(0.0),
        f(-1.0),
        f(1e-300),
        f(1e300),
        f(f64::NAN),
        f(f64::INFINITY),
        f(f64::NEG_INFINITY),
        f(0.5),
        f(2.0),
        f(7.3),
        Value::Integer(0),
        Value::Integer(-3),
        Value::Integer(1_000_000_000),
        Value::Integer(i64::MAX),
        Value::String(String::new()),
        Value::String("garbage".into()),
        Value::Boolean(true),
        Value::Array(vec![]),
        Value::Array(vec![f(0.0), f(0.0)]),
        Value::Array(vec![f(f64::NAN), f(1.0)]),
        Value::Array(vec![f(1e300), f(2.0), f(3.0)]),
        Value::Table(toml::Table::new()),
    ];
    pool[k % pool.len()].clone()
}

/// One mutation: which place (an index into the config's places, modulo their count), what
/// to do there, and a number for the value chosen.
#[derive(Debug, Clone)]
struct Mutation {
    place: usize,
    op: u8,
    pick: usize,
}

fn mutation() -> impl Strategy<Value = Mutation> {
    (any::<usize>(), 0u8..5, any::<usize>()).prop_map(|(place, op, pick)| Mutation {
        place,
        op,
        pick,
    })
}

/// A path to a value: keys of tables and indices of arrays.
#[derive(Debug, Clone)]
enum Step {
    Key(String),
    Index(usize),
}

/// Every place of `v` (each table entry and array element, depth first).
fn places(v: &Value, path: &mut Vec<Step>, out: &mut Vec<Vec<Step>>) {
    match v {
        Value::Table(t) => {
            for (k, x) in t {
                path.push(Step::Key(k.clone()));
                out.push(path.clone());
                places(x, path, out);
                path.pop();
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                path.push(Step::Index(i));
                out.push(path.clone());
                places(x, path, out);
                path.pop();
            }
        }
        _ => {}
    }
}

/// The value that holds the last step of `path` (a table or an array).
fn parent<'a>(root: &'a mut Value, path: &[Step]) -> &'a mut Value {
    let mut v = root;
    for s in &path[..path.len() - 1] {
        v = match (s, v) {
            (Step::Key(k), Value::Table(t)) => t.get_mut(k).expect("path exists"),
            (Step::Index(i), Value::Array(a)) => &mut a[*i],
            _ => unreachable!("paths come from the same value"),
        };
    }
    v
}

fn apply(root: &mut Value, m: &Mutation) {
    let mut all = Vec::new();
    places(root, &mut Vec::new(), &mut all);
    let path = &all[m.place % all.len()];
    let holder = parent(root, path);
    match (path.last().expect("non-empty path"), holder) {
        (Step::Key(k), Value::Table(t)) => match m.op {
            0 | 1 => {
                t.insert(k.clone(), replacement(m.pick));
            }
            2 => {
                t.remove(k);
            }
            3 => {
                t.insert(format!("{k}-unknown"), replacement(m.pick));
            }
            _ => scale(t.get_mut(k).expect("key exists"), m.pick),
        },
        (Step::Index(i), Value::Array(a)) => match m.op {
            0 | 1 => a[*i] = replacement(m.pick),
            2 => {
                a.remove(*i);
            }
            3 => {
                let x = a[*i].clone();
                a.insert(*i, x);
            }
            _ => scale(&mut a[*i], m.pick),
        },
        _ => unreachable!("a path's last step matches its holder"),
    }
}

/// Multiply a number by a factor from 0 to 1e6 (and -1); other values are left alone.
fn scale(v: &mut Value, pick: usize) {
    let factor = [0.0, -1.0, 1e-6, 10.0, 1e6][pick % 5];
    match v {
        Value::Float(x) => *x *= factor,
        Value::Integer(n) => *n = (*n as f64 * factor) as i64,
        _ => {}
    }
}

/// The example config `name`, made cheap: a coarse grid and at most two values per axis.
fn cheap_config(name: &str) -> Value {
    let path = repo_root().join("configs").join(name);
    let text = std::fs::read_to_string(&path).expect("example config");
    let mut v: Value = toml::from_str(&text).expect("example config is TOML");
    let table = v.as_table_mut().expect("a TOML document is a table");
    if let Some(Value::Table(solver)) = table.get_mut("solver") {
        let mut grid = toml::Table::new();
        grid.insert("circumferential".into(), Value::Integer(12));
        grid.insert("axial".into(), Value::Integer(6));
        solver.insert("grid".into(), Value::Table(grid));
    }
    if let Some(Value::Table(sweep)) = table.get_mut("sweep") {
        for (_, axis) in sweep.iter_mut() {
            if let Value::Array(a) = axis {
                a.truncate(2);
            }
        }
    }
    v
}

/// Whether an accepted plan is cheap enough to sweep in the test (a few seconds at most).
fn cheap(plan: &tablegen::Plan) -> bool {
    let nodes = plan.grid.circumferential * plan.grid.axial;
    nodes <= 40 * 20 && plan.n_equilibrium_points() <= 8 && plan.n_algebra_points() <= 5_000
}

/// Check one mutant config; an `Err` describes the broken promise.
fn check_mutant(text: &str, dir: &Path) -> Result<(), String> {
    let config = dir.join("mutant.toml");
    std::fs::write(&config, text).map_err(|e| e.to_string())?;
    let accepted = match std::panic::catch_unwind(|| tablegen::parse(text)) {
        Ok(r) => r.ok(),
        Err(_) => return Err("tablegen::parse panicked".into()),
    };
    if std::env::var_os("FUZZ_VERBOSE").is_some() {
        eprintln!(
            "FUZZ {}",
            match &accepted {
                None => "refused",
                Some(p) if cheap(p) => "swept",
                Some(_) => "expensive",
            }
        );
    }
    if let Some(plan) = &accepted {
        if !cheap(plan) {
            return Ok(());
        }
    }
    let out = dir.join("out");
    let sweep = run([
        "sweep",
        config.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--no-progress",
        "-j",
        "1",
    ]);
    match (accepted.is_some(), sweep.code) {
        (true, 0) => {}
        (false, 2) if sweep.stderr.starts_with("error:") => return Ok(()),
        (a, code) => {
            return Err(format!(
                "parse accepted: {a}, sweep exited {code}\n{}\n{}",
                sweep.stdout, sweep.stderr
            ))
        }
    }
    let plan = accepted.expect("accepted");
    readable(&out.join(format!("{}.h5", plan.name)))?;
    readable(&out.join(format!("{}.csv", plan.name)))
}

/// `info` and `interp` (at the first value of every axis) read the table `path`.
fn readable(path: &Path) -> Result<(), String> {
    let p = path.to_str().unwrap();
    let info = run(["info", p]);
    if info.code != 0 {
        return Err(format!("info {p} exited {}: {}", info.code, info.stderr));
    }
    let table = {
        let _guard = support::FORK_GUARD.write().unwrap();
        tablegen::io::read_flat(path).map_err(|e| e.to_string())?
    };
    let mut args = vec!["interp".to_string(), p.to_string()];
    for name in first_row_axes(&info.stdout) {
        let (_, values) = table
            .columns
            .iter()
            .find(|(n, _)| *n == name)
            .ok_or_else(|| format!("info names axis {name} that is no column"))?;
        args.push("--at".into());
        args.push(format!("{name}={:?}", values[0]));
    }
    let interp = run(&args);
    if interp.code != 0 {
        return Err(format!(
            "{} exited {}: {}",
            args.join(" "),
            interp.code,
            interp.stderr
        ));
    }
    Ok(())
}

/// The axis names of `info`'s `axes` lines (`  name  N values ...`).
fn first_row_axes(info: &str) -> Vec<String> {
    let mut names = Vec::new();
    let mut in_axes = false;
    for line in info.lines() {
        if line.starts_with("axes") {
            in_axes = true;
            continue;
        }
        if in_axes {
            if !line.starts_with(' ') {
                break;
            }
            // Axis lines are indented by two spaces, their continuation lines by more.
            if line.starts_with("  ") && !line.starts_with("   ") {
                if let Some(name) = line.split_whitespace().next() {
                    names.push(name.to_string());
                }
            }
        }
    }
    names
}

proptest! {
    #![proptest_config(Config {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(48),
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        // The same cases on every run of the suite; FUZZ_SEED=N draws others.
        rng_seed: RngSeed::Fixed(std::env::var("FUZZ_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(2026)),
        ..Config::default()
    })]

    #[test]
    fn mutated_configs_are_refused_or_give_readable_tables(
        which in 0..CONFIGS.len(),
        mutations in proptest::collection::vec(mutation(), 1..5),
    ) {
        let mut v = cheap_config(CONFIGS[which]);
        for m in &mutations {
            apply(&mut v, m);
        }
        let text = toml::to_string(&v).expect("a TOML value serializes");
        let dir = tempfile::tempdir().unwrap();
        if let Err(e) = check_mutant(&text, dir.path()) {
            prop_assert!(false, "{} mutated by {:?}:\n{}\n---\n{}", CONFIGS[which], mutations, text, e);
        }
    }
}
