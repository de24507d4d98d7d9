//! Issue 10: the README's promise under bad and huge input. Work too large for the memory
//! limit is refused when the config is read (naming the keys, before any allocation);
//! physical inputs outside their documented ranges are refused with key and range; a row
//! whose values are not finite never keeps the status "ok".

use std::time::{Duration, Instant};
use tablegen::ConfigError;

/// Refusals happen at parse time: far below a second (the audit cases aborted after 30-40 s).
const FAST: Duration = Duration::from_secs(2);

fn config(name: &str) -> String {
    let path = format!("{}/../../configs/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Parse on a pool of 2 worker threads (the estimate counts one factorization per worker:
/// the outcome must not depend on the cores of the machine running the test).
fn parse(text: &str) -> Result<tablegen::Plan, ConfigError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    pool.install(|| tablegen::parse(text))
}

/// The key and rule of a refused config, checked to come fast.
#[track_caller]
fn refused(text: &str) -> (String, String) {
    let start = Instant::now();
    let outcome = parse(text);
    assert!(start.elapsed() < FAST, "took {:?}", start.elapsed());
    match outcome {
        Err(ConfigError::Rule { key, rule }) => (key, rule),
        Err(other) => panic!("expected a rule error, got {other}"),
        Ok(_) => panic!("expected a refusal, the config was accepted"),
    }
}

fn with_grid(text: &str, nt: usize, nz: usize) -> String {
    format!("{text}\n[solver]\ngrid = {{ circumferential = {nt}, axial = {nz} }}\n")
}

fn grooved(count: usize) -> String {
    format!(
        "[bearing]\ntype = \"plain\"\nlength-to-diameter = 0.5\n\
         grooves = {{ count = {count}, width-deg = 2.0, first-center-deg = 0.0 }}\n\
         [sweep]\neccentricity = [0.5]\n[output]\nname = \"g\"\n"
    )
}

fn tilting(pads: usize) -> String {
    let arc = 300.0 / pads as f64;
    format!(
        "[bearing]\ntype = \"tilting-pad\"\nlength-to-diameter = 0.5\n\
         pads = {{ count = {pads}, arc-deg = {arc}, offset = 0.5, preload = 0.25 }}\n\
         pivot = {{ type = \"rigid\" }}\n[sweep]\nsommerfeld = [1.0]\n[output]\nname = \"t\"\n"
    )
}

#[test]
fn film_grids_beyond_the_memory_limit_are_refused_naming_solver_grid() {
    // The audit: 36 grooves or 16 pads of 2000 x 2000 nodes passed the per-domain cap of
    // 4e6 nodes and aborted ("memory allocation failed") after 30-40 s.
    for text in [grooved(36), tilting(16)] {
        let (key, rule) = refused(&with_grid(&text, 2000, 2000));
        assert_eq!(key, "solver.grid", "{rule}");
        assert!(
            rule.contains("GiB") && rule.contains("--max-memory"),
            "{rule}"
        );
    }
    // One domain of the same size is 4e6 nodes: allowed by the cap, refused by the estimate
    // (1 KiB per node held and 1 KiB per node and thread, 11.4 GiB on 2 threads); 1000 x 1000
    // (2.9 GiB) is not.
    let plain = grooved(1).replace(
        "grooves = { count = 1, width-deg = 2.0, first-center-deg = 0.0 }\n",
        "",
    );
    assert_eq!(refused(&with_grid(&plain, 2000, 2000)).0, "solver.grid");
    parse(&with_grid(&plain, 1000, 1000)).unwrap();
}

#[test]
fn a_table_of_1e8_rows_is_refused_naming_its_axes() {
    let list = |n: usize, step: f64| {
        (0..n)
            .map(|i| format!("{}", step * (i + 1) as f64))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let text = config("active_tpjb_4pad_lbp");
    let mut huge = String::new();
    for line in text.lines() {
        let line = match line.split(" = ").next() {
            Some("gain-p") => format!("gain-p = [{}]", list(1000, 1.0)),
            Some("gain-d") => format!("gain-d = [{}]", list(1000, 1.0)),
            Some("frequency-ratio") => format!("frequency-ratio = [{}]", list(100, 0.1)),
            Some("sommerfeld") => "sommerfeld = [1.0]".to_string(),
            Some("supply-pressure-pa") => "supply-pressure-pa = [5.0e6]".to_string(),
            _ => line.to_string(),
        };
        huge.push_str(&line);
        huge.push('\n');
    }
    let (key, rule) = refused(&huge);
    for k in ["sweep.gain-p", "sweep.gain-d", "sweep.frequency-ratio"] {
        assert!(key.contains(k), "{key}: {rule}");
    }
    assert!(rule.contains("100000000 rows"), "{rule}");
}

#[test]
fn bundled_and_reasonably_big_configs_pass_the_estimate() {
    let dir = format!("{}/../../configs", env!("CARGO_MANIFEST_DIR"));
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap();
        parse(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    }
    // 16 pads of 300 x 100 nodes; a table of 20 000 rows.
    parse(&with_grid(&tilting(16), 300, 100)).unwrap();
    let ecc: Vec<String> = (0..200).map(|i| format!("{}", 0.004 * i as f64)).collect();
    let ratios: Vec<String> = (0..100).map(|i| format!("{}", 0.05 * i as f64)).collect();
    let rows = grooved(2).replace(
        "eccentricity = [0.5]",
        &format!(
            "eccentricity = [{}]\nfrequency-ratio = [{}]",
            ecc.join(", "),
            ratios.join(", ")
        ),
    );
    assert_eq!(parse(&rows).unwrap().n_equilibrium_points(), 200);
}

#[test]
fn a_speed_bound_bearing_counts_one_model_per_speed_and_chamber_pressure() {
    let plan = parse(&config("tpjb_4pad_chamber")).unwrap();
    assert!(plan.family.speed_bound());
    let chambers = plan.n_family_points();
    let d = plan.family.film_domains(7);
    assert_eq!((d.per_model, d.models), (4, 7 * chambers));
    let rigid = parse(&tilting(5)).unwrap();
    assert_eq!(rigid.family.film_domains(7).models, 1);
}
