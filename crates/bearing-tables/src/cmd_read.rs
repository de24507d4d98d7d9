//! `interp`, `info` and `export ross`: reading tables (issue 5). The work is done by
//! `tablegen::read`, `tablegen::interp` and `tablegen::ross`; this module parses options
//! and prints.

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{anyhow, bail};
use clap::{Args, Subcommand, ValueEnum};
use tablegen::interp::{GridTable, InterpError, Method, Options, Source};
use tablegen::io::{self, IoError};
use tablegen::read::{self, Answer, Query, ReadError};
use tablegen::ross::{self, ExportOptions, PhysicalBearing, RossError};

/// The physical bearing (all SI), shared by `interp` and `export ross`.
#[derive(Args, Debug, Clone)]
pub struct BearingOpts {
    /// Journal diameter D (m).
    #[arg(long = "diameter-m", value_name = "D")]
    diameter_m: Option<f64>,
    /// Bearing length L (m); L/D must be the table's.
    #[arg(long = "length-m", value_name = "L")]
    length_m: Option<f64>,
    /// Radial clearance C (m): the C of the table (for lobed bearings the assembled one).
    #[arg(long = "clearance-m", value_name = "C")]
    clearance_m: Option<f64>,
    /// Oil dynamic viscosity mu (Pa s).
    #[arg(long = "viscosity-pa-s", value_name = "MU")]
    viscosity_pa_s: Option<f64>,
    /// Static load W (N).
    #[arg(long = "load-n", value_name = "W")]
    load_n: Option<f64>,
}

const BEARING_OPTIONS: &str =
    "--diameter-m, --length-m, --clearance-m, --viscosity-pa-s, --load-n and --speed-rpm";

impl BearingOpts {
    /// `None` when no bearing option is given; an error naming the missing ones when
    /// only some are (`speed_given` counts `--speed-rpm`).
    fn bearing(&self, speed_given: bool) -> anyhow::Result<Option<PhysicalBearing>> {
        let all = [
            ("--diameter-m", self.diameter_m),
            ("--length-m", self.length_m),
            ("--clearance-m", self.clearance_m),
            ("--viscosity-pa-s", self.viscosity_pa_s),
            ("--load-n", self.load_n),
        ];
        let missing: Vec<&str> = all
            .iter()
            .filter(|(_, v)| v.is_none())
            .map(|(n, _)| *n)
            .chain((!speed_given).then_some("--speed-rpm"))
            .collect();
        if missing.len() == all.len() + 1 {
            return Ok(None);
        }
        if !missing.is_empty() {
            bail!(
                "a physical bearing needs all of {BEARING_OPTIONS}; missing {}",
                missing.join(", ")
            );
        }
        let v = |i: usize| all[i].1.unwrap_or(f64::NAN);
        Ok(Some(PhysicalBearing::new(v(0), v(1), v(2), v(3), v(4))?))
    }
}

/// Output format of `interp`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Aligned `name value unit` lines.
    Text,
    /// One JSON object (full precision; NaN and infinities as null).
    Json,
}

/// Arguments of `bearing-tables interp`.
#[derive(Args)]
pub struct InterpArgs {
    /// The table (.h5 or .csv).
    table: PathBuf,
    /// Coordinate of an axis, NAME=VALUE (repeatable), e.g. --at sommerfeld=0.5
    /// --at freq_ratio=1. An axis with one value may be omitted; with a physical bearing
    /// the Sommerfeld number follows from it and --at omits sommerfeld.
    #[arg(long = "at", value_name = "NAME=VALUE")]
    at: Vec<String>,
    /// Quantities to print (repeatable or comma-separated; default: the CSV columns).
    #[arg(
        short = 'q',
        long = "quantity",
        value_name = "Q",
        value_delimiter = ','
    )]
    quantity: Vec<String>,
    /// Print every quantity, also those only in the HDF5 file (full matrices, pad tilts).
    #[arg(long, conflicts_with = "quantity")]
    all_quantities: bool,
    /// Monotone cubic (PCHIP) interpolation along the axes other than sommerfeld (which is
    /// always linear in ln S).
    #[arg(long)]
    cubic: bool,
    /// Extrapolate beyond the axes instead of failing.
    #[arg(long)]
    extrapolate: bool,
    #[command(flatten)]
    bearing: BearingOpts,
    /// Running speed N (rpm) of the physical bearing.
    #[arg(long = "speed-rpm", value_name = "N")]
    speed_rpm: Option<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// The point axis: sommerfeld or eccentricity. For a CSV file, which column is the
    /// axis (default: sommerfeld when its rows form a grid); for any table, a point axis
    /// that is a quantity of the table reads the table over it.
    #[arg(long = "point-axis", value_name = "AXIS")]
    point_axis: Option<String>,
}

/// Arguments of `bearing-tables info`.
#[derive(Args)]
pub struct InfoArgs {
    /// The table (.h5 or .csv).
    table: PathBuf,
    /// Print every axis value (default: at most 12 per axis).
    #[arg(long)]
    all_values: bool,
    /// CSV only: the point axis (sommerfeld or eccentricity; default: sommerfeld when its
    /// rows form a grid).
    #[arg(long = "point-axis", value_name = "AXIS")]
    point_axis: Option<String>,
}

/// Arguments of `bearing-tables export`.
#[derive(Args)]
pub struct ExportArgs {
    #[command(subcommand)]
    target: ExportTarget,
}

#[derive(Subcommand)]
enum ExportTarget {
    /// A ROSS BearingElement (TOML for `ross.BearingElement.load`) of a physical bearing:
    /// coefficients over speed (and excitation frequency), ROSS frame, SI units.
    Ross(RossArgs),
}

#[derive(Args)]
struct RossArgs {
    /// The table (.h5 or .csv).
    table: PathBuf,
    #[command(flatten)]
    bearing: BearingOpts,
    /// Speeds (rpm), comma-separated or repeated. A table over speed_rpm x load_n needs
    /// no physical option: the speeds default to its speed_rpm axis, D, L, C and mu come
    /// from its attributes (options given are checked), and --load-n is required only
    /// when it has several loads.
    #[arg(
        long = "speed-rpm",
        value_name = "RPM[,RPM...]",
        value_delimiter = ',',
        conflicts_with = "speed_rpm_range"
    )]
    speed_rpm: Vec<f64>,
    /// COUNT speeds evenly spaced from MIN to MAX rpm (ends included).
    #[arg(long = "speed-rpm-range", value_name = "MIN:MAX:COUNT")]
    speed_rpm_range: Option<String>,
    /// Excitation frequencies (rad/s) of a table with several freq_ratio values (default:
    /// every freq_ratio times every speed); each (speed, frequency) pair is read at
    /// freq_ratio = frequency / speed.
    #[arg(
        long = "frequency-rad-s",
        value_name = "F[,F...]",
        value_delimiter = ','
    )]
    frequency_rad_s: Vec<f64>,
    /// Coordinate NAME=VALUE of a further axis of the table (repeatable).
    #[arg(long = "at", value_name = "NAME=VALUE")]
    at: Vec<String>,
    /// Element tag (letters, digits, '_', '-'): the section is [BearingElement_<tag>].
    /// Default: the table name.
    #[arg(long)]
    tag: Option<String>,
    /// ROSS node of the bearing.
    #[arg(long = "n", value_name = "NODE", default_value_t = 0)]
    node: usize,
    /// Output file (.toml).
    #[arg(short = 'o', long = "output", value_name = "FILE.toml")]
    output: PathBuf,
    /// Monotone cubic interpolation along freq_ratio (and further axes).
    #[arg(long)]
    cubic: bool,
    /// Allow speeds and frequencies outside the table.
    #[arg(long)]
    extrapolate: bool,
    /// CSV only: the point axis (sommerfeld or eccentricity).
    #[arg(long = "point-axis", value_name = "AXIS")]
    point_axis: Option<String>,
}

fn print(text: &str) {
    // A closed stdout (`| head`) is not an error.
    let _ = std::io::stdout().write_all(text.as_bytes());
}

/// A number to 7 significant digits, trailing zeros dropped: fixed point for magnitudes
/// 1e-3 to 1e6, else scientific (`2.087958`, `3.67064e-5`).
fn sig(x: f64) -> String {
    sig_digits(x, 7)
}

/// A number to `n` significant digits (1 to 17), trailing zeros dropped.
fn sig_digits(x: f64, n: usize) -> String {
    fn trim(t: &str) -> &str {
        if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.')
        } else {
            t
        }
    }
    if !x.is_finite() {
        return format!("{x}");
    }
    let a = x.abs();
    if a == 0.0 {
        "0".to_string()
    } else if (1e-3..1e6).contains(&a) {
        let decimals = (n as i32 - 1 - a.log10().floor() as i32).max(0) as usize;
        trim(&format!("{x:.decimals$}")).to_string()
    } else {
        let t = format!("{x:.prec$e}", prec = n.saturating_sub(1));
        match t.split_once('e') {
            Some((m, e)) => format!("{}e{e}", trim(m)),
            None => t,
        }
    }
}

/// Parse `NAME=VALUE` options.
fn parse_at(specs: &[String]) -> anyhow::Result<Vec<(String, f64)>> {
    specs
        .iter()
        .map(|spec| {
            let (name, value) = spec
                .split_once('=')
                .ok_or_else(|| anyhow!("--at {spec}: expected NAME=VALUE, e.g. sommerfeld=0.5"))?;
            let v: f64 = value
                .trim()
                .parse()
                .map_err(|_| anyhow!("--at {spec}: {:?} is not a number", value.trim()))?;
            Ok((name.trim().to_string(), v))
        })
        .collect()
}

/// Open a table (`tablegen::read::open`).
fn open(path: &Path, point_axis: Option<&str>) -> anyhow::Result<GridTable> {
    read::open(path, point_axis).map_err(read_error)
}

/// A reading error with the command-line hint.
fn read_error(e: ReadError) -> anyhow::Error {
    match e {
        ReadError::Interp(
            e @ (InterpError::OutsideAxis { .. } | InterpError::SingleValue { .. }),
        )
        | ReadError::Ross(RossError::Interp(
            e @ (InterpError::OutsideAxis { .. } | InterpError::SingleValue { .. }),
        )) => anyhow!("{e}; pass --extrapolate to extrapolate"),
        ReadError::Ross(
            e @ (RossError::SpeedOutside { .. } | RossError::FrequencyOutside { .. }),
        ) => {
            anyhow!("{e}; pass --extrapolate to extrapolate")
        }
        ReadError::Interp(e) => e.into(),
        ReadError::Ross(e) => e.into(),
        other => other.into(),
    }
}

fn options(cubic: bool, extrapolate: bool) -> Options {
    Options {
        method: if cubic {
            Method::MonotoneCubic
        } else {
            Method::Linear
        },
        allow_extrapolation: extrapolate,
    }
}

/// `bearing-tables interp`.
pub fn interp(args: InterpArgs) -> anyhow::Result<()> {
    let table = open(&args.table, args.point_axis.as_deref())?;
    let b = &args.bearing;
    let bearing = if ross::is_speed_load(&table) && args.speed_rpm.is_some() {
        // The table records D, L, C and mu (given ones are checked): the speed and the
        // load (default: a single load_n value) map onto its axes.
        let load = ross::speed_load::request_load(&table, b.load_n)?;
        let given = [b.diameter_m, b.length_m, b.clearance_m, b.viscosity_pa_s];
        Some(ross::speed_load::recorded_bearing(
            table.table(),
            load,
            &given,
        )?)
    } else {
        b.bearing(args.speed_rpm.is_some())?
    };
    let query = Query {
        at: parse_at(&args.at)?,
        quantities: args.quantity.clone(),
        all_quantities: args.all_quantities,
        options: options(args.cubic, args.extrapolate),
        bearing: bearing.zip(args.speed_rpm),
    };
    let source = args.table.display().to_string();
    let answer = read::interpolate(table, &source, &query).map_err(read_error)?;
    match args.format {
        Format::Text => print(&interp_text(&answer)),
        Format::Json => print(&format!("{}\n", read::json::to_line(&answer))),
    }
    Ok(())
}

/// The text output of `interp`.
fn interp_text(a: &Answer) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "table     {} ({}, {})", a.table, a.format, a.name);
    let coords: Vec<String> = a
        .point
        .iter()
        .map(|(n, v)| format!("{n} = {}", sig_digits(*v, 12)))
        .collect();
    let node = if a.is_node { " (a table point)" } else { "" };
    let _ = writeln!(out, "point     {}{node}", coords.join(", "));
    if let Some(b) = &a.bearing {
        let _ = writeln!(
            out,
            "bearing   D = {} m, L = {} m, C = {} m, mu = {} Pa s, W = {} N, N = {} rpm \
             (Omega = {} rad/s): S = {}",
            b.diameter_m,
            b.length_m,
            b.clearance_m,
            b.viscosity_pa_s,
            b.load_n,
            b.speed_rpm,
            sig(b.speed_rad_s),
            sig(b.sommerfeld)
        );
    }
    let _ = writeln!(out, "method    {}", a.method);
    // The journal frame applies to tables with journal coefficients (`kxx`, ...); a thrust
    // table's coordinates (`z`, `phix`, `phiy`) are the collar's, named in its columns.
    let journal = a
        .dimensionless
        .iter()
        .any(|(n, _)| n.starts_with("kx") || n.starts_with("cx") || n == "eccentricity");
    if journal {
        let _ = writeln!(
            out,
            "frame     table frame: x along the load (down), y horizontal, rotation from x to y"
        );
    }
    for n in &a.notes {
        let _ = writeln!(out, "note      {n}");
    }
    out.push('\n');
    let w = a
        .dimensionless
        .iter()
        .map(|r| r.0.len())
        .max()
        .unwrap_or(8)
        .max(8);
    if a.physical.is_empty() {
        let _ = writeln!(out, "{:<w$}  {:>15}  unit", "quantity", "value");
    } else {
        let _ = writeln!(
            out,
            "{:<w$}  {:>15}  {:<5}  {:>15}  unit",
            "quantity", "dimensionless", "unit", "physical"
        );
    }
    for (name, v) in &a.dimensionless {
        let unit = &v.unit;
        match a.physical(name) {
            Some(p) => {
                let _ = writeln!(
                    out,
                    "{name:<w$}  {:>15}  {unit:<5}  {:>15}  {}",
                    sig(v.value),
                    sig(p.value),
                    p.unit
                );
            }
            None => {
                let _ = writeln!(out, "{name:<w$}  {:>15}  {unit}", sig(v.value));
            }
        }
    }
    if !a.failed_nodes.is_empty() {
        let _ = writeln!(
            out,
            "\nnote: the point touches failed table points ({}); their NaN values reach it",
            a.failed_nodes.join("; ")
        );
    }
    out
}

/// The values of an axis for `info`: all, or the first and last few.
fn axis_values(values: &[f64], all: bool) -> String {
    const MAX: usize = 12;
    let s: Vec<String> = values.iter().map(|v| format!("{v}")).collect();
    if all || s.len() <= MAX {
        s.join(", ")
    } else {
        format!(
            "{}, ... ({} more) ..., {}",
            s[..MAX / 2].join(", "),
            s.len() - MAX,
            s[s.len() - MAX / 2..].join(", ")
        )
    }
}

/// `bearing-tables info`.
pub fn info(args: InfoArgs) -> anyhow::Result<()> {
    let table = open(&args.table, args.point_axis.as_deref())?;
    let t = table.table();
    let csv = table.source() == Source::Csv;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{:<12} {} ({})",
        "table",
        args.table.display(),
        read::source_name(table.source())
    );
    let _ = writeln!(out, "{:<12} {}", "name", t.name);
    for (label, text) in read::identity::identity_lines(&args.table) {
        let _ = writeln!(out, "{label:<12} {text}");
    }
    if csv {
        let _ = writeln!(
            out,
            "metadata     none: a CSV file records no units, descriptions, config, tool version or \
             frame (the HDF5 table of the same sweep does); the axes below are inferred from the \
             rows (sommerfeld or eccentricity, then freq_ratio and further axes, when the rows form \
             a full grid over them)"
        );
    } else {
        for key in ["tool_version", "frame", "definitions"] {
            let _ = writeln!(
                out,
                "{key:<12} {}",
                t.attribute(key).unwrap_or("(not recorded)")
            );
        }
    }
    let shape: Vec<String> = t.shape().iter().map(|n| n.to_string()).collect();
    let _ = writeln!(
        out,
        "\naxes ({}; {} = {} points)",
        t.axes.len(),
        shape.join(" x "),
        t.len()
    );
    let aw = t
        .axes
        .iter()
        .map(|a| a.name.len())
        .max()
        .unwrap_or(0)
        .max(14);
    for (d, a) in t.axes.iter().enumerate() {
        let n = a.values.len();
        let range = if n == 1 {
            format!("1 value: {}", a.values[0])
        } else {
            format!("{n} values from {} to {}", a.values[0], a.values[n - 1])
        };
        let order = if table.axis_was_reordered(d) {
            " (stored unsorted; sorted here)"
        } else {
            ""
        };
        let _ = writeln!(out, "  {:<aw$} {range}, unit {}{order}", a.name, a.unit);
        if !a.description.is_empty() {
            let _ = writeln!(out, "  {:<aw$} {}", "", a.description);
        }
        if n > 1 {
            let _ = writeln!(
                out,
                "  {:<aw$} values: {}",
                "",
                axis_values(&a.values, args.all_values)
            );
        }
    }
    info_quantities(&mut out, t, csv);
    print(&out);
    Ok(())
}

/// The quantities, failed points, attributes and config of `info`.
fn info_quantities(out: &mut String, t: &tablegen::Table, csv: bool) {
    let only_h5 = t
        .quantities
        .iter()
        .filter(|q| !t.csv_columns.iter().any(|c| c == &q.name))
        .count();
    if only_h5 > 0 && !csv {
        let _ = writeln!(
            out,
            "\nquantities ({}; {only_h5} of them only in the HDF5 file, not in the CSV)",
            t.quantities.len()
        );
    } else {
        let _ = writeln!(out, "\nquantities ({})", t.quantities.len());
    }
    let w = t.quantities.iter().map(|q| q.name.len()).max().unwrap_or(8);
    for q in &t.quantities {
        let _ = writeln!(
            out,
            "  {:<w$}  {:<4}  {}",
            q.name,
            q.unit,
            if csv {
                "(unit from the column name)"
            } else {
                q.description.as_str()
            }
        );
    }
    let failed = t.failed_points();
    let _ = writeln!(out, "\nfailed points: {failed} of {}", t.len());
    for (reason, count) in &read::failure_reasons(t) {
        let _ = writeln!(out, "  {count} x {reason}");
    }
    if !csv {
        let skip = ["config", "tool_version", "frame", "definitions"];
        let others: Vec<&(String, String)> = t
            .attributes
            .iter()
            .filter(|(k, _)| !skip.contains(&k.as_str()))
            .collect();
        if !others.is_empty() {
            let _ = writeln!(out, "\nattributes");
            let w = others.iter().map(|(k, _)| k.len()).max().unwrap_or(8);
            for (k, v) in others {
                let _ = writeln!(out, "  {k:<w$}  {v}");
            }
        }
        match t.attribute("config") {
            Some(config) => {
                let _ = writeln!(out, "\nconfig (the text the table came from)");
                for line in config.lines() {
                    let _ = writeln!(out, "  | {line}");
                }
            }
            None => {
                let _ = writeln!(out, "\nconfig: not recorded");
            }
        }
    }
}

/// `bearing-tables export`.
pub fn export(args: ExportArgs) -> anyhow::Result<()> {
    match args.target {
        ExportTarget::Ross(a) => export_ross(a),
    }
}

/// `MIN:MAX:COUNT` evenly spaced, ends included.
fn parse_range(spec: &str) -> anyhow::Result<Vec<f64>> {
    let bad = || anyhow!("--speed-rpm-range {spec}: expected MIN:MAX:COUNT, e.g. 1000:6000:11");
    let parts: Vec<&str> = spec.split(':').collect();
    let [min, max, count] = parts.as_slice() else {
        return Err(bad());
    };
    let min: f64 = min.trim().parse().map_err(|_| bad())?;
    let max: f64 = max.trim().parse().map_err(|_| bad())?;
    let count: usize = count.trim().parse().map_err(|_| bad())?;
    if count == 0 || !(max >= min) || (count == 1 && min != max) || (count > 1 && min == max) {
        return Err(anyhow!(
            "--speed-rpm-range {spec}: need MIN < MAX and COUNT >= 2 (or MIN = MAX and COUNT = 1)"
        ));
    }
    tablegen::ross::size::check(count, 1)?;
    if count == 1 {
        return Ok(vec![min]);
    }
    Ok((0..count)
        .map(|i| {
            if i == count - 1 {
                max
            } else {
                min + (max - min) * i as f64 / (count - 1) as f64
            }
        })
        .collect())
}

/// Numbers in full for the file's comment.
fn list(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// At most 8 numbers on a summary line.
fn brief(v: &[f64]) -> String {
    let s: Vec<String> = v.iter().map(|x| sig(*x)).collect();
    if s.len() <= 8 {
        s.join(", ")
    } else {
        format!(
            "{}, ... ({} in all), {}",
            s[..3].join(", "),
            s.len(),
            s[s.len() - 2..].join(", ")
        )
    }
}

/// How the coefficients depend on frequency, for the file's comment and the summary.
fn frequency_text(export: &ross::RossBearing, table: &GridTable) -> (String, String) {
    match (&export.frequency_rad_s, export.freq_ratio) {
        (Some(f), _) if table.axis(ross::FREQUENCY_HZ).is_some() => (
            "coefficients: len(speed) x len(frequency), each at its excitation frequency (the \
             table's frequency_hz axis)"
                .to_string(),
            format!("  frequencies {} rad/s", brief(f)),
        ),
        (Some(f), _) => (
            "coefficients: len(speed) x len(frequency), each at freq_ratio = frequency / speed"
                .to_string(),
            format!("  frequencies {} rad/s", brief(f)),
        ),
        (None, Some(1.0)) => (
            "coefficients: over speed only, at synchronous whirl (freq_ratio = 1) at each speed; \
             ROSS holds them constant in frequency"
                .to_string(),
            "  over speed only, synchronous (freq_ratio = 1 at each speed; give \
             --frequency-rad-s for a frequency axis)"
                .to_string(),
        ),
        (None, Some(r)) => (
            format!(
                "coefficients: over speed only, at freq_ratio = {r} at each speed; ROSS holds \
                 them constant in frequency"
            ),
            format!("  over speed only, at freq_ratio = {r}"),
        ),
        (None, None) if table.axis(ross::FREQUENCY_HZ).is_some() => {
            let f = table
                .axis(ross::FREQUENCY_HZ)
                .map(|a| a.values[0])
                .unwrap_or(f64::NAN);
            (
                format!(
                    "coefficients: over speed only (the table has the single frequency_hz {f}; \
                     ROSS holds them constant in frequency)"
                ),
                "  over speed only (one frequency_hz in the table)".to_string(),
            )
        }
        (None, None) => {
            let r = table
                .axis(ross::FREQ_RATIO)
                .map(|a| a.values[0])
                .unwrap_or(1.0);
            (
                format!(
                    "coefficients: over speed only (the table has the single freq_ratio {r}; \
                     ROSS holds them constant in frequency)"
                ),
                "  over speed only (one freq_ratio in the table)".to_string(),
            )
        }
    }
}

/// The comment at the top of the ROSS file.
fn ross_comment(
    a: &RossArgs,
    table: &GridTable,
    bearing: &PhysicalBearing,
    export: &ross::RossBearing,
) -> String {
    let mut comment = String::new();
    let _ = writeln!(
        comment,
        "ROSS BearingElement written by bearing-tables {} (export ross)",
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(
        comment,
        "table: {} ({})",
        a.table.display(),
        table.table().name
    );
    let _ = writeln!(
        comment,
        "bearing: D = {} m, L = {} m, C = {} m, mu = {} Pa s, W = {} N (load along -y)",
        bearing.diameter_m,
        bearing.length_m,
        bearing.clearance_m,
        bearing.viscosity_pa_s,
        bearing.load_n
    );
    let _ = writeln!(comment, "speeds (rpm): {}", list(&export.speed_rpm));
    let _ = writeln!(comment, "Sommerfeld numbers: {}", list(&export.sommerfeld));
    let _ = writeln!(
        comment,
        "units: speed and frequency rad/s, k N/m, c N s/m; k = K W / C, c = B W / (C Omega){}",
        if export.speed_rpm.contains(&0.0) {
            " (at speed 0, the journal at rest, the table's physical coefficients)"
        } else {
            ""
        }
    );
    let _ = writeln!(
        comment,
        "frame: ROSS (x horizontal, y up, rotation from x to y) from the table's (x_t along the load, down; y_t horizontal):"
    );
    let _ = writeln!(
        comment,
        "  x_t = -y, y_t = x: kxx = kyy_t, kxy = -kyx_t, kyx = -kxy_t, kyy = kxx_t (damping alike)"
    );
    let _ = writeln!(comment, "{}", frequency_text(export, table).0);
    comment
}

fn export_ross(a: RossArgs) -> anyhow::Result<()> {
    let speeds = match &a.speed_rpm_range {
        Some(spec) => parse_range(spec)?,
        None => a.speed_rpm.clone(),
    };
    let table = open(&a.table, a.point_axis.as_deref())?;
    let opts = ExportOptions {
        node: a.node,
        tag: a
            .tag
            .clone()
            .unwrap_or_else(|| ross::default_tag(&table.table().name)),
        frequencies_rad_s: (!a.frequency_rad_s.is_empty()).then(|| a.frequency_rad_s.clone()),
        at: parse_at(&a.at)?,
        interp: options(a.cubic, a.extrapolate),
    };
    let (export, bearing, ld_recorded) = if ross::is_speed_load(&table) {
        // The table records its bearing: the options are optional, and checked.
        let b = &a.bearing;
        let req = ross::SpeedLoadRequest {
            speeds_rpm: speeds,
            load_n: b.load_n,
            given: [b.diameter_m, b.length_m, b.clearance_m, b.viscosity_pa_s],
        };
        let (export, bearing) = ross::ross_bearing_speed_load(&table, &req, &opts)
            .map_err(|e| read_error(ReadError::Ross(e)))?;
        (export, bearing, true)
    } else {
        if speeds.is_empty() {
            bail!("give the speeds: --speed-rpm RPM[,RPM...] or --speed-rpm-range MIN:MAX:COUNT");
        }
        let bearing = a
            .bearing
            .bearing(true)?
            .ok_or_else(|| anyhow!("export ross needs {BEARING_OPTIONS}"))?;
        let ld_recorded = bearing.check_table(&table)?;
        let export = ross::ross_bearing(&table, &bearing, &speeds, &opts)
            .map_err(|e| read_error(ReadError::Ross(e)))?;
        (export, bearing, ld_recorded)
    };
    let text = export.to_toml(&ross_comment(&a, &table, &bearing, &export));
    let path = &a.output;
    io::write_atomically(path, |tmp| {
        std::fs::write(tmp, &text).map_err(|e| IoError::Write {
            path: path.clone(),
            what: "the ROSS file".to_string(),
            detail: e.to_string(),
        })
    })?;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "wrote {}: [{}], node {}, speeds {} rpm (S = {})",
        path.display(),
        export.section(),
        export.node,
        brief(&export.speed_rpm),
        brief(&export.sommerfeld),
    );
    let _ = writeln!(out, "{}", frequency_text(&export, &table).1);
    if !ld_recorded {
        let _ = writeln!(
            out,
            "note: the table does not record its L/D: check that it is for L/D = {}",
            bearing.length_to_diameter()
        );
    }
    if export.speed_rpm.len() < 5 {
        let _ = writeln!(
            out,
            "note: ROSS interpolates between the speeds and warns below 5 speeds per axis"
        );
    }
    print(&out);
    Ok(())
}
