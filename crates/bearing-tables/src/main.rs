//! `bearing-tables`: controllable journal bearing tables from a TOML config.
//!
//! A thin binary: parse the command line, call the library, map errors to exit codes
//! (0 success, 1 tables differ, 2 bad input or I/O failure).

mod bench;
mod cmd_read;
mod cmd_shard;

/// `println!` that ignores a closed stdout (`bearing-tables ... | head` must not panic).
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write;
        let _ = writeln!(std::io::stdout(), $($arg)*);
    }};
}

use anyhow::Context;
use clap::{Parser, Subcommand};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;
use tablegen::compare::{compare, Tolerances};
use tablegen::io;

#[derive(Parser)]
#[command(
    name = "bearing-tables",
    version,
    about = "Generate stiffness and damping tables of fluid-film journal bearings",
    long_about = "Generate stiffness and damping tables of fluid-film journal bearings against \
Sommerfeld number or eccentricity (and excitation frequency), as HDF5 and CSV files that \
rotordynamics codes read. Frame: x along the static load, y horizontal, rotation from x to y."
)]
struct Cli {
    /// Memory limit in GiB (default 8): work or a file estimated to need more is refused
    /// before anything is allocated (exit 2).
    #[arg(long, global = true, value_name = "GIB")]
    max_memory: Option<f64>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Generate the tables a config describes: writes <name>.h5 and <name>.csv.
    Sweep {
        /// The TOML config (see README.md for the keys).
        config: PathBuf,
        /// Directory for the tables (created if missing).
        #[arg(short = 'o', long = "output-dir", default_value = ".")]
        output_dir: PathBuf,
        /// Worker threads (default: one per core). The tables do not depend on it.
        #[arg(short = 'j', long)]
        threads: Option<usize>,
        /// Do not draw the progress bar.
        #[arg(long)]
        no_progress: bool,
        /// Compute only shard K of N (K = 0 .. N-1): the equilibrium points i with
        /// i % N == K, written to DIR/<name>.shard-K-of-N.h5; join the shards with `merge`.
        #[arg(long, value_name = "K/N")]
        shard: Option<String>,
    },
    /// Compare two tables (CSV or HDF5, any mix) value by value; exit 1 if they differ.
    Compare {
        /// Reference table (for example a golden table).
        reference: PathBuf,
        /// Table to check against it.
        candidate: PathBuf,
        /// Default relative tolerance.
        #[arg(long, default_value_t = 1e-6)]
        rtol: f64,
        /// Default absolute tolerance.
        #[arg(long, default_value_t = 1e-9)]
        atol: f64,
        /// Tolerance of one quantity, NAME=RTOL or NAME=RTOL:ATOL (repeatable),
        /// e.g. --tol kxy=1e-3.
        #[arg(long = "tol", value_name = "NAME=RTOL[:ATOL]")]
        tol: Vec<String>,
    },
    /// Interpolate a table's quantities at a point inside its axes.
    Interp(cmd_read::InterpArgs),
    /// Describe a table: axes, quantities, the config it came from, version, failed points.
    Info(cmd_read::InfoArgs),
    /// Export a table for another code (ROSS).
    Export(cmd_read::ExportArgs),
    /// Plot a quantity against an axis (SVG or PNG).
    Plot(cmd_shard::PlotArgs),
    /// Join the shards of a sharded sweep into the table of the whole sweep.
    Merge(cmd_shard::MergeArgs),
    /// Time the solver on three bearings (run it on an otherwise idle machine).
    ///
    /// 1. Lund & Thomsen's two-axial-groove bearing (L/D = 0.5, the grid of
    ///    --circumferential x --axial nodes per land): one factorization of a land, one
    ///    equilibrium point at prescribed eccentricity and at prescribed Sommerfeld number,
    ///    and a 40-point Sommerfeld sweep on 1 and 2 threads (points per second, speed-up).
    ///
    /// 2. A 5-pad tilting-pad bearing (LBP, 60 deg pads, preload 0.25, 30 x 30 nodes per
    ///    pad): one equilibrium point at prescribed Sommerfeld number, its pad
    ///    factorizations, and the cost of each extra excitation frequency.
    ///
    /// 3. The active example configs/active_tpjb_4pad_lbp.toml (4 pads, 2 servo valves): one
    ///    equilibrium point, the port and pad algebra of 30 frequencies, the coefficients of
    ///    264600 gain-frequency points, and the whole sweep in memory on all threads.
    Bench {
        /// Circumferential nodes per land.
        #[arg(long, default_value_t = 40)]
        circumferential: usize,
        /// Axial nodes.
        #[arg(long, default_value_t = 20)]
        axial: usize,
        /// Repetitions of each timing.
        #[arg(long, default_value_t = 5)]
        reps: usize,
    },
}

/// Failure of a command, with its exit status.
enum Failure {
    /// Bad input (config, file, option): exit 2.
    Input(anyhow::Error),
    /// Tables differ: exit 1 (the report is already printed).
    Differ,
}

impl From<anyhow::Error> for Failure {
    fn from(e: anyhow::Error) -> Self {
        Failure::Input(e)
    }
}

fn main() -> ExitCode {
    // Ctrl-C and SIGTERM remove this run's temporary files and exit with 130 and 143.
    if let Err(e) = io::install_signal_cleanup() {
        eprintln!("warning: cannot install the SIGINT/SIGTERM handler: {e}");
    }
    let cli = Cli::parse();
    if let Some(gib) = cli.max_memory {
        if !(gib > 0.0) || !gib.is_finite() {
            eprintln!("error: --max-memory {gib}: expected a positive number of GiB");
            return ExitCode::from(2);
        }
        tablegen::limits::set_max_memory_bytes(
            (gib * (1u64 << 30) as f64).min(u64::MAX as f64) as u64
        );
    }
    let result = match cli.command {
        Command::Sweep {
            config,
            output_dir,
            threads,
            no_progress,
            shard,
        } => sweep(&config, &output_dir, threads, no_progress, shard.as_deref()),
        Command::Interp(a) => cmd_read::interp(a).map_err(Failure::Input),
        Command::Info(a) => cmd_read::info(a).map_err(Failure::Input),
        Command::Export(a) => cmd_read::export(a).map_err(Failure::Input),
        Command::Plot(a) => cmd_shard::plot(a).map_err(Failure::Input),
        Command::Merge(a) => cmd_shard::merge(a).map_err(Failure::Input),
        Command::Compare {
            reference,
            candidate,
            rtol,
            atol,
            tol,
        } => compare_cmd(&reference, &candidate, rtol, atol, &tol),
        Command::Bench {
            circumferential,
            axial,
            reps,
        } => bench::run(circumferential, axial, reps.max(1)).map_err(Failure::Input),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Differ) => ExitCode::from(1),
        Err(Failure::Input(e)) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}

fn sweep(
    config: &Path,
    output_dir: &Path,
    threads: Option<usize>,
    no_progress: bool,
    shard: Option<&str>,
) -> Result<(), Failure> {
    let shard = shard.map(parse_shard).transpose()?;
    let text = std::fs::read_to_string(config)
        .with_context(|| format!("cannot read config {}", config.display()))?;
    let pool = {
        let mut b = rayon::ThreadPoolBuilder::new();
        if let Some(t) = threads {
            if t == 0 {
                return Err(anyhow::anyhow!("--threads must be at least 1").into());
            }
            b = b.num_threads(t);
        }
        b.build().context("cannot start worker threads")?
    };
    // Parsed inside the pool: the memory estimate counts one factorization per worker
    // thread of this run (--threads), not per core.
    let plan = pool
        .install(|| tablegen::parse(&text))
        .map_err(|e| anyhow::anyhow!("invalid config {}: {e}", config.display()))?;
    let n = match shard {
        Some(s) => (0..plan.n_equilibrium_points())
            .filter(|&i| s.owns(i))
            .count(),
        None => plan.n_equilibrium_points(),
    };
    let bar = if no_progress {
        indicatif::ProgressBar::hidden()
    } else {
        let bar = indicatif::ProgressBar::new(n as u64);
        bar.set_style(
            indicatif::ProgressStyle::with_template(
                "{spinner} [{elapsed_precise}] {bar:40} {pos}/{len} equilibrium points ({eta} left)",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar
    };
    let start = Instant::now();
    let result = pool
        .install(|| tablegen::sweep::run_shard(&plan, shard, &|| bar.inc(1)))
        .map_err(|e| {
            // What validation cannot see (it does not build the grids): the model of the
            // keys of [bearing], [active] and solver.grid.
            anyhow::anyhow!(
                "invalid config {}: [bearing], [active], solver.grid: cannot set up the bearing model: {e}",
                config.display()
            )
        })?;
    bar.finish_and_clear();
    let elapsed = start.elapsed();

    std::fs::create_dir_all(output_dir)
        .with_context(|| format!("cannot create output directory {}", output_dir.display()))?;
    let mut written = Vec::new();
    if let Some(s) = shard {
        let h5 = output_dir.join(format!("{}.shard-{}-of-{}.h5", plan.name, s.index, s.count));
        io::write_atomically(&h5, |p| io::write_hdf5(&result.table, p))
            .map_err(anyhow::Error::from)?;
        written.push(h5);
    } else {
        let h5 = output_dir.join(format!("{}.h5", plan.name));
        let csv = output_dir.join(format!("{}.csv", plan.name));
        // Both tables are written and synced as temporaries before either is renamed into
        // place, so a failed write leaves both previous files untouched.
        io::write_table_pair(&result.table, &h5, &csv).map_err(anyhow::Error::from)?;
        written.push(h5);
        written.push(csv);
    }
    let failed: usize = result.failures.values().sum();
    let rows_per_point = plan.n_algebra_points();
    let per_point = if rows_per_point == plan.frequency.len() {
        count(rows_per_point, "frequency", "frequencies")
    } else {
        count(rows_per_point, "frequency-gain row", "frequency-gain rows")
    };
    let saturated = result
        .table
        .status
        .iter()
        .filter(|s| s.as_str() == tablegen::table::SATURATED)
        .count();
    say!(
        "{}: {} x {} in {:.3} s ({:.2} ms per point, {}), {} failed",
        plan.name,
        count(result.points, "equilibrium point", "equilibrium points"),
        per_point,
        elapsed.as_secs_f64(),
        1e3 * elapsed.as_secs_f64() / result.points.max(1) as f64,
        count(pool.current_num_threads(), "thread", "threads"),
        failed
    );
    if saturated > 0 {
        say!(
            "{}: {saturated} of {} saturated (gain beyond the valves' linear range; status \"saturated\")",
            plan.name,
            count(result.table.len(), "row", "rows")
        );
    }
    for (reason, count) in &result.failures {
        say!("  {count} failed: {reason}");
    }
    for line in accuracy_lines(&plan, &result.accuracy) {
        say!("{}: {line}", plan.name);
    }
    for path in &written {
        say!("wrote {}", path.display());
    }
    Ok(())
}

/// The summary's lines on the error estimates: the worst estimate, the rows without one
/// and, for a table refined to `solver.accuracy`, the grids used and the rows that did not
/// meet the target.
fn accuracy_lines(plan: &tablegen::Plan, a: &tablegen::sweep::AccuracySummary) -> Vec<String> {
    use tablegen::accuracy::Refinement;
    if plan.family.row_kind() == tablegen::family::RowKind::Own {
        return vec![format!(
            "no error estimate (not available for {} tables)",
            plan.bearing_kind
        )];
    }
    if !plan.refinement.estimates() {
        return vec!["no error estimate (solver.error-estimate = false)".into()];
    }
    let mut lines = Vec::new();
    match a.worst {
        Some(w) => lines.push(format!(
            "worst estimated coefficient error err_max = {:.3} % (relative to the largest coefficient of its matrix)",
            100.0 * w
        )),
        None => lines.push("no error estimate available".into()),
    }
    if let Some(w) = a.worst_saturated {
        lines.push(format!(
            "saturated rows (coefficients held at the valves' linear-range limit): worst err_max = {:.3} %",
            100.0 * w
        ));
    }
    if a.unavailable > 0 {
        lines.push(format!(
            "{} without an estimate (a coarse-grid point failed; err_max = NaN)",
            count(a.unavailable, "row", "rows")
        ));
    }
    if let Refinement::Target { accuracy, .. } = plan.refinement {
        let grids: Vec<String> = a
            .grids
            .iter()
            .map(|(g, n)| {
                format!(
                    "{} x {} ({})",
                    g.circumferential,
                    g.axial,
                    count(*n, "point", "points")
                )
            })
            .collect();
        lines.push(format!(
            "solver.accuracy = {accuracy}: grids used {}",
            grids.join(", ")
        ));
        if a.above_target > 0 {
            lines.push(format!(
                "{} above the target at the largest grid",
                count(a.above_target, "row", "rows")
            ));
        }
    }
    lines
}

/// `n` and the singular or plural noun: `1 thread`, `2 threads`.
pub(crate) fn count(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

/// Parse `K/N` with 0 <= K < N.
fn parse_shard(text: &str) -> Result<tablegen::sweep::Shard, Failure> {
    let bad = || anyhow::anyhow!("--shard {text}: expected K/N with 0 <= K < N, e.g. 0/4");
    let (k, n) = text.split_once('/').ok_or_else(bad)?;
    let index: usize = k.trim().parse().map_err(|_| bad())?;
    let count: usize = n.trim().parse().map_err(|_| bad())?;
    if count == 0 || index >= count {
        return Err(bad().into());
    }
    Ok(tablegen::sweep::Shard { index, count })
}

fn compare_cmd(
    reference: &Path,
    candidate: &Path,
    rtol: f64,
    atol: f64,
    tol: &[String],
) -> Result<(), Failure> {
    if !(rtol >= 0.0) || !(atol >= 0.0) || !rtol.is_finite() || !atol.is_finite() {
        return Err(anyhow::anyhow!("--rtol and --atol must be finite and >= 0").into());
    }
    let mut tolerances = Tolerances::default();
    tolerances.default.rtol = rtol;
    tolerances.default.atol = atol;
    for spec in tol {
        tolerances
            .add_override(spec)
            .map_err(|e| anyhow::anyhow!("--tol {spec}: {e}"))?;
    }
    let a = io::read_flat(reference).map_err(anyhow::Error::from)?;
    let b = io::read_flat(candidate).map_err(anyhow::Error::from)?;
    if let Some(name) = tolerances.unknown_names(&a, &b).first() {
        let columns: Vec<&str> = a.columns.iter().map(|(n, _)| n.as_str()).collect();
        return Err(anyhow::anyhow!(
            "--tol {name}=...: no column {name:?} in either table (columns: {})",
            columns.join(", ")
        )
        .into());
    }
    let report = compare(&a, &b, &tolerances);
    {
        use std::io::Write;
        let _ = write!(std::io::stdout(), "{report}");
    }
    if report.is_match() {
        Ok(())
    } else {
        Err(Failure::Differ)
    }
}
