//! `plot` (line plots of a quantity against an axis) and `merge` (join the shards of a
//! sharded sweep): options and printing; the work is done by `tablegen::plot` and
//! `tablegen::merge`.

use std::path::PathBuf;

use anyhow::{anyhow, bail, Context};
use clap::Args;
use tablegen::io;
use tablegen::plot::{self, ImageFormat, PlotRequest, MAX_SIDE, MIN_SIDE};

/// Print a line on stdout, ignoring a closed stdout (`bearing-tables ... | head`).
fn say(line: &str) {
    use std::io::Write;
    let _ = writeln!(std::io::stdout(), "{line}");
}

/// `s` for a count other than one.
fn plural(n: usize) -> &'static str {
    if n == 1 {
        ""
    } else {
        "s"
    }
}

/// Arguments of `bearing-tables plot`.
#[derive(Args)]
pub struct PlotArgs {
    /// The table, an HDF5 file (.h5) as `sweep` or `merge` writes it (the CSV file has no
    /// units or descriptions).
    pub table: PathBuf,
    /// Axis along the horizontal axis of the plot (e.g. sommerfeld).
    #[arg(long, value_name = "AXIS")]
    pub x: String,
    /// Quantity along the vertical axis (e.g. kxx); repeat it to draw several quantities.
    #[arg(long, value_name = "QUANTITY", required = true)]
    pub y: Vec<String>,
    /// Draw one curve per value of this axis (e.g. freq_ratio).
    #[arg(long, value_name = "AXIS")]
    pub series: Option<String>,
    /// Fix another axis at one of its values, NAME=VALUE (repeatable). Every axis other than
    /// --x and --series must be fixed, unless it has a single value.
    #[arg(long = "at", value_name = "NAME=VALUE")]
    pub at: Vec<String>,
    /// Output file; the format follows the extension: .svg or .png.
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    pub output: PathBuf,
    /// Width of the image in pixels.
    #[arg(long, default_value_t = 800)]
    pub width: u32,
    /// Height of the image in pixels.
    #[arg(long, default_value_t = 600)]
    pub height: u32,
    /// Logarithmic horizontal axis (the axis values must be positive).
    #[arg(long)]
    pub logx: bool,
    /// Logarithmic vertical axis (the plotted values must be positive).
    #[arg(long)]
    pub logy: bool,
    /// Title of the plot (default: the table name and the fixed axes).
    #[arg(long)]
    pub title: Option<String>,
}

/// `bearing-tables plot`.
pub fn plot(args: PlotArgs) -> anyhow::Result<()> {
    let Some(format) = ImageFormat::of_path(&args.output) else {
        bail!(
            "-o {}: the output file must end in .svg or .png",
            args.output.display()
        );
    };
    for (what, v) in [("--width", args.width), ("--height", args.height)] {
        if !(MIN_SIDE..=MAX_SIDE).contains(&v) {
            bail!("{what} {v}: must be {MIN_SIDE} to {MAX_SIDE} pixels");
        }
    }
    let is_csv = args
        .table
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("csv"));
    if is_csv {
        bail!(
            "{}: plot reads the HDF5 table (.h5), which holds the axes, units and descriptions; \
             the CSV file does not",
            args.table.display()
        );
    }
    let table = io::read_hdf5_table(&args.table).map_err(anyhow::Error::from)?;
    let request = PlotRequest {
        source: args.table.display().to_string(),
        x: args.x,
        y: args.y,
        series: args.series,
        at: args.at,
        width: args.width,
        height: args.height,
        logx: args.logx,
        logy: args.logy,
        title: args.title,
    };
    let fig = plot::figure(&table, &request)?;
    let bytes = plot::render(&fig, format)?;
    if let Some(dir) = args.output.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("cannot create directory {}", dir.display()))?;
    }
    io::write_atomically(&args.output, |tmp| {
        std::fs::write(tmp, &bytes).map_err(|e| io::IoError::Write {
            path: args.output.clone(),
            what: "the image".to_string(),
            detail: e.to_string(),
        })
    })
    .map_err(anyhow::Error::from)?;
    let s = fig.summary();
    let mut line = format!(
        "wrote {} ({} x {} px, {} curve{}, {} point{}",
        args.output.display(),
        fig.width,
        fig.height,
        s.curves,
        plural(s.curves),
        s.points,
        plural(s.points)
    );
    if s.failed > 0 {
        line += &format!(
            ", {} failed point{} (by status) left as gaps",
            s.failed,
            plural(s.failed)
        );
    }
    if s.not_finite > 0 {
        line += &format!(", {} NaN or infinite left as gaps", s.not_finite);
    }
    if s.saturated > 0 {
        line += &format!(
            ", {} saturated point{} drawn hollow",
            s.saturated,
            plural(s.saturated)
        );
    }
    line.push(')');
    say(&line);
    Ok(())
}

/// Arguments of `bearing-tables merge`.
#[derive(Args)]
pub struct MergeArgs {
    /// The shard tables <name>.shard-K-of-N.h5 that `sweep --shard K/N` wrote: all N of
    /// them, in any order (e.g. shards/plain.shard-*-of-8.h5).
    #[arg(required = true, value_name = "SHARDS")]
    pub shards: Vec<PathBuf>,
    /// Directory for the merged tables <name>.h5 and <name>.csv (created if missing).
    #[arg(
        short = 'o',
        long = "output-dir",
        default_value = ".",
        value_name = "DIR"
    )]
    pub output_dir: PathBuf,
}

/// `bearing-tables merge`.
pub fn merge(args: MergeArgs) -> anyhow::Result<()> {
    let mut tables = Vec::with_capacity(args.shards.len());
    for path in &args.shards {
        let is_hdf5 = path
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| e.eq_ignore_ascii_case("h5") || e.eq_ignore_ascii_case("hdf5"));
        if !is_hdf5 {
            bail!(
                "{}: merge reads the HDF5 shard tables (<name>.shard-K-of-N.h5) that \
                 `sweep --shard K/N` writes",
                path.display()
            );
        }
        tables.push(io::read_hdf5_table(path).map_err(anyhow::Error::from)?);
    }
    let merged = tablegen::merge::merge(&tables).map_err(|e| {
        let mut msg = format!("cannot merge the shards: {e}");
        for p in e.positions() {
            msg += &format!("\n  table {}: {}", p + 1, args.shards[p].display());
        }
        anyhow!(msg)
    })?;

    std::fs::create_dir_all(&args.output_dir).with_context(|| {
        format!(
            "cannot create output directory {}",
            args.output_dir.display()
        )
    })?;
    let h5 = args.output_dir.join(format!("{}.h5", merged.name));
    let csv = args.output_dir.join(format!("{}.csv", merged.name));
    // Both tables are written and synced as temporaries before either is renamed into
    // place (as `sweep` does), so a failed write leaves both previous files untouched.
    io::write_table_pair(&merged, &h5, &csv).map_err(anyhow::Error::from)?;

    let s = tablegen::merge::summary(&merged);
    let count = tables.len();
    say(&format!(
        "{}: merged {count} shard{} into {} equilibrium point{} ({} row{}), {} failed",
        merged.name,
        plural(count),
        s.points,
        plural(s.points),
        s.rows,
        plural(s.rows),
        s.failed()
    ));
    for (reason, n) in &s.failures {
        say(&format!("  {n} failed: {reason}"));
    }
    say(&format!("wrote {}", h5.display()));
    say(&format!("wrote {}", csv.display()));
    Ok(())
}
