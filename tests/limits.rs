//! Issue 10, item 1, end to end: work beyond the memory limit is refused by the binary with
//! exit 2 and a message naming the key or option, within seconds and before anything is
//! written (the audit cases aborted with "memory allocation failed" after 30-40 s or were
//! killed by the OOM killer). `--max-memory GIB` moves the limit.

mod support;

use std::fs;
use std::path::Path;
use std::time::{Duration, Instant};
use support::*;

/// A refusal comes before any work: a few seconds at most on a loaded machine.
const FAST: Duration = Duration::from_secs(5);

/// Run `args` and check: exit 2, fast, stderr holding each of `expect`.
#[track_caller]
fn refused(args: &[&str], expect: &[&str]) {
    let start = Instant::now();
    let r = run(args);
    let took = start.elapsed();
    r.expect_code(EXIT_BAD_INPUT).expect_stderr(expect);
    assert!(took < FAST, "`{}` took {took:?}", r.what);
}

fn write_config(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(format!("{name}.toml"));
    fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

const SIXTEEN_PADS: &str = r#"
[bearing]
type = "tilting-pad"
length-to-diameter = 0.5
pads = { count = 16, arc-deg = 20.0, offset = 0.5, preload = 0.25 }
pivot = { type = "rigid" }
[sweep]
sommerfeld = [1.0]
[solver]
grid = { circumferential = 2000, axial = 2000 }
[output]
name = "p16"
"#;

#[test]
fn a_sweep_beyond_the_memory_limit_exits_2_naming_solver_grid_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let config = write_config(dir.path(), "p16", SIXTEEN_PADS);
    let out_s = out.to_string_lossy().into_owned();
    refused(
        &["sweep", &config, "-o", &out_s, "--no-progress"],
        &["solver.grid", "GiB", "--max-memory"],
    );
    assert!(!out.exists() || file_names(&out).is_empty());
}

#[test]
fn max_memory_moves_the_limit() {
    // The bundled plain bearing (120 x 40 nodes) passes at the default 8 GiB and is refused
    // under a limit of 1 MiB.
    let config = repo_root().join("configs/plain_ld1.toml");
    let config = config.to_string_lossy();
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_string_lossy().into_owned();
    refused(
        &[
            "--max-memory",
            "0.001",
            "sweep",
            &config,
            "-o",
            &out,
            "--no-progress",
        ],
        &["solver.grid", "limit of 0.00 GiB"],
    );
    assert!(file_names(dir.path()).is_empty());
}

#[test]
fn bench_with_huge_node_counts_is_refused() {
    refused(
        &["bench", "--circumferential", "100000", "--axial", "100000"],
        &["--circumferential 100000 --axial 100000", "GiB"],
    );
    refused(
        &["bench", "--reps", "1000000000"],
        &["--reps", "at most 1000"],
    );
}

#[test]
fn a_ross_export_of_1e8_speeds_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let table = repo_root().join("tables/golden/lund_thomsen_ld05.h5");
    let output = dir.path().join("ross.toml");
    let (table, output) = (table.to_string_lossy(), output.to_string_lossy());
    refused(
        &[
            "export",
            "ross",
            &table,
            "--speed-rpm-range",
            "1000:6000:100000000",
            "--diameter-m",
            "0.1",
            "--length-m",
            "0.05",
            "--clearance-m",
            "1e-4",
            "--viscosity-pa-s",
            "0.03",
            "--load-n",
            "2000",
            "-o",
            &output,
        ],
        &["100000000 speeds", "GiB"],
    );
    assert!(file_names(dir.path()).is_empty());
}

/// The estimate counts one factorization per worker thread of the run (`--threads`), not
/// per core: the config is parsed inside the sweep's thread pool.
#[test]
fn the_estimate_counts_the_threads_of_the_run() {
    let dir = tempfile::tempdir().unwrap();
    let plain = fs::read_to_string(repo_root().join("configs/plain_ld1.toml")).unwrap();
    let big: String = plain
        .lines()
        .map(|l| {
            if l.starts_with("grid") {
                "grid = { circumferential = 1000, axial = 500 }"
            } else {
                l
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    let config = write_config(dir.path(), "big", &big);
    let out = dir.path().join("out").to_string_lossy().into_owned();
    for (threads, expect) in [("1", "on 1 thread,"), ("3", "on 3 threads,")] {
        refused(
            &[
                "--max-memory",
                "0.1",
                "sweep",
                &config,
                "-o",
                &out,
                "-j",
                threads,
            ],
            &["solver.grid", expect],
        );
    }
}
