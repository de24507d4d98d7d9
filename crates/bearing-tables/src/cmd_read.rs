//! `interp`, `info` and `export ross`: reading tables (issue 5). The work is done by
//! `tablegen::interp` and `tablegen::ross`; this module parses options and prints.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{anyhow, bail, Context};
use clap::{Args, Subcommand, ValueEnum};
use tablegen::interp::{GridTable, InterpError, Method, Options, Source, ECCENTRICITY, SOMMERFELD};
use tablegen::io::{self, IoError};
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
    /// Speeds (rpm), comma-separated or repeated.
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

/// A JSON number (shortest round-trip), `null` for NaN and infinities.
fn json_num(x: f64) -> String {
    if x.is_finite() {
        format!("{x:?}")
    } else {
        "null".to_string()
    }
}

fn json_str(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c if (c as u32) < 0x20 => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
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

/// Open a table; `point_axis` picks a CSV's point axis, or re-reads any table over it.
fn open(path: &Path, point_axis: Option<&str>) -> anyhow::Result<GridTable> {
    if let Some(a) = point_axis {
        if a != SOMMERFELD && a != ECCENTRICITY {
            bail!("--point-axis must be {SOMMERFELD} or {ECCENTRICITY}, got {a:?}");
        }
    }
    let is_csv = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("csv"));
    let table = if is_csv && point_axis.is_some() {
        let flat = io::read_csv(path)?;
        let name = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        GridTable::from_flat(&flat, &name, point_axis)
            .with_context(|| format!("cannot read {}", path.display()))?
    } else {
        GridTable::open(path)?
    };
    match point_axis {
        Some(a) if table.axis(a).is_none() => reread_over(&table, a),
        _ => Ok(table),
    }
}

/// The table read over `axis` (a quantity of it) instead of its other point axis.
fn reread_over(table: &GridTable, axis: &str) -> anyhow::Result<GridTable> {
    let from = if axis == SOMMERFELD {
        ECCENTRICITY
    } else {
        SOMMERFELD
    };
    Ok(table.reaxis(from, axis)?)
}

fn source_name(s: Source) -> &'static str {
    match s {
        Source::Hdf5 => "HDF5",
        Source::Csv => "CSV",
        Source::Memory => "memory",
    }
}

/// An interpolation error with the command-line hint.
fn interp_error(e: InterpError) -> anyhow::Error {
    match e {
        InterpError::OutsideAxis { .. } | InterpError::SingleValue { .. } => {
            anyhow!("{e}; pass --extrapolate to extrapolate")
        }
        other => other.into(),
    }
}

/// `bearing-tables interp`.
pub fn interp(args: InterpArgs) -> anyhow::Result<()> {
    let bearing = args.bearing.bearing(args.speed_rpm.is_some())?;
    let mut table = open(&args.table, args.point_axis.as_deref())?;
    let mut notes = Vec::new();
    let mut at = parse_at(&args.at)?;
    if let (Some(b), Some(rpm)) = (&bearing, args.speed_rpm) {
        if !(rpm > 0.0) || !rpm.is_finite() {
            bail!("--speed-rpm must be positive and finite, got {rpm}");
        }
        if at.iter().any(|(n, _)| n == SOMMERFELD) {
            bail!(
                "--at sommerfeld and a physical bearing both set the Sommerfeld number: give one"
            );
        }
        if !b.check_table(&table)? {
            notes.push(format!(
                "the table does not record its L/D: check that it is for L/D = {}",
                b.length_to_diameter()
            ));
        }
        at.insert(0, (SOMMERFELD.to_string(), b.sommerfeld(rpm)));
    }
    // A coordinate that is a quantity of the table (sommerfeld of an eccentricity table,
    // or the reverse) reads the table over it.
    for name in [SOMMERFELD, ECCENTRICITY] {
        if at.iter().any(|(n, _)| n == name) && table.axis(name).is_none() {
            if table.quantity(name).is_none() {
                continue;
            }
            table = reread_over(&table, name)?;
            notes.push(format!(
                "{name} is a quantity of this table: read over its values at the table's points"
            ));
        }
    }
    let opts = Options {
        method: if args.cubic {
            Method::MonotoneCubic
        } else {
            Method::Linear
        },
        allow_extrapolation: args.extrapolate,
    };
    let point: Vec<(&str, f64)> = at.iter().map(|(n, v)| (n.as_str(), *v)).collect();
    let loc = match (table.locate(&point, &opts), &bearing, args.speed_rpm) {
        (Ok(loc), _, _) => loc,
        (Err(InterpError::OutsideAxis { axis, value, .. }), Some(b), Some(rpm))
            if axis == SOMMERFELD =>
        {
            let s = &table
                .axis(SOMMERFELD)
                .map(|a| a.values.clone())
                .unwrap_or_default();
            let (min, max) = (s[0], s[s.len() - 1]);
            return Err(anyhow!(
                "{}; pass --extrapolate to extrapolate",
                RossError::SpeedOutside {
                    rpm,
                    sommerfeld: value,
                    min,
                    max,
                    rpm_min: b.speed_rpm_at(min),
                    rpm_max: b.speed_rpm_at(max),
                }
            ));
        }
        (Err(e), _, _) => return Err(interp_error(e)),
    };
    let names: Vec<String> = if args.quantity.is_empty() {
        let t = table.table();
        // The headline quantities are the CSV columns (the HDF5 file may hold more).
        let in_csv = |n: &str| t.csv_columns.is_empty() || t.csv_columns.iter().any(|c| c == n);
        t.quantities
            .iter()
            .filter(|q| args.all_quantities || in_csv(&q.name))
            .map(|q| q.name.clone())
            .collect()
    } else {
        args.quantity.iter().map(|q| q.trim().to_string()).collect()
    };
    let mut rows = Vec::with_capacity(names.len());
    for name in &names {
        let value = table.eval(name, &loc).map_err(interp_error)?;
        let unit = table
            .quantity(name)
            .map(|q| q.unit.clone())
            .unwrap_or_default();
        let physical = match (&bearing, args.speed_rpm) {
            (Some(b), Some(rpm)) => b.dimensional(name, value, rpm),
            _ => None,
        };
        rows.push((name.clone(), value, unit, physical));
    }
    let failed = table.failed_nodes(&loc);
    let method = if args.cubic {
        "linear in ln S along sommerfeld; monotone cubic (PCHIP) along the other axes"
    } else {
        "linear in ln S along sommerfeld; linear along the other axes"
    };
    let mut out = String::new();
    match args.format {
        Format::Text => {
            let _ = writeln!(
                out,
                "table     {} ({}, {})",
                args.table.display(),
                source_name(table.source()),
                table.table().name
            );
            let coords: Vec<String> = loc
                .coordinates()
                .iter()
                .map(|(n, v)| format!("{n} = {}", sig_digits(*v, 12)))
                .collect();
            let _ = writeln!(
                out,
                "point     {}{}",
                coords.join(", "),
                if loc.is_node() {
                    " (a table point)"
                } else {
                    ""
                }
            );
            if let (Some(b), Some(rpm)) = (&bearing, args.speed_rpm) {
                let _ = writeln!(
                    out,
                    "bearing   D = {} m, L = {} m, C = {} m, mu = {} Pa s, W = {} N, N = {} rpm \
                     (Omega = {} rad/s): S = {}",
                    b.diameter_m,
                    b.length_m,
                    b.clearance_m,
                    b.viscosity_pa_s,
                    b.load_n,
                    rpm,
                    sig(ross::rad_per_s(rpm)),
                    sig(b.sommerfeld(rpm))
                );
            }
            let _ = writeln!(out, "method    {method}");
            let _ = writeln!(out, "frame     table frame: x along the load (down), y horizontal, rotation from x to y");
            for n in &notes {
                let _ = writeln!(out, "note      {n}");
            }
            out.push('\n');
            let w = rows.iter().map(|r| r.0.len()).max().unwrap_or(8).max(8);
            let physical = rows.iter().any(|r| r.3.is_some());
            if physical {
                let _ = writeln!(
                    out,
                    "{:<w$}  {:>15}  {:<5}  {:>15}  unit",
                    "quantity", "dimensionless", "unit", "physical"
                );
            } else {
                let _ = writeln!(out, "{:<w$}  {:>15}  unit", "quantity", "value");
            }
            for (name, value, unit, phys) in &rows {
                match phys {
                    Some((pv, pu)) => {
                        let _ = writeln!(
                            out,
                            "{name:<w$}  {:>15}  {unit:<5}  {:>15}  {pu}",
                            sig(*value),
                            sig(*pv)
                        );
                    }
                    None => {
                        let _ = writeln!(out, "{name:<w$}  {:>15}  {unit}", sig(*value));
                    }
                }
            }
            if !failed.is_empty() {
                let _ = writeln!(
                    out,
                    "\nnote: the point touches failed table points ({}); their NaN values reach it",
                    failed.join("; ")
                );
            }
        }
        Format::Json => {
            let _ = write!(
                out,
                "{{\"table\": {}, \"format\": {}, \"name\": {}, \"point\": {{",
                json_str(&args.table.display().to_string()),
                json_str(source_name(table.source())),
                json_str(&table.table().name)
            );
            let coords: Vec<String> = loc
                .coordinates()
                .iter()
                .map(|(n, v)| format!("{}: {}", json_str(n), json_num(*v)))
                .collect();
            let _ = write!(
                out,
                "{}}}, \"method\": {}",
                coords.join(", "),
                json_str(method)
            );
            match (&bearing, args.speed_rpm) {
                (Some(b), Some(rpm)) => {
                    let _ = write!(
                        out,
                        ", \"bearing\": {{\"diameter_m\": {}, \"length_m\": {}, \"clearance_m\": {}, \
                         \"viscosity_pa_s\": {}, \"load_n\": {}, \"speed_rpm\": {}, \
                         \"speed_rad_s\": {}, \"sommerfeld\": {}}}",
                        json_num(b.diameter_m),
                        json_num(b.length_m),
                        json_num(b.clearance_m),
                        json_num(b.viscosity_pa_s),
                        json_num(b.load_n),
                        json_num(rpm),
                        json_num(ross::rad_per_s(rpm)),
                        json_num(b.sommerfeld(rpm))
                    );
                }
                _ => out.push_str(", \"bearing\": null"),
            }
            let dimless: Vec<String> = rows
                .iter()
                .map(|(n, v, u, _)| {
                    format!(
                        "{}: {{\"value\": {}, \"unit\": {}}}",
                        json_str(n),
                        json_num(*v),
                        json_str(u)
                    )
                })
                .collect();
            let _ = write!(out, ", \"dimensionless\": {{{}}}", dimless.join(", "));
            let phys: Vec<String> = rows
                .iter()
                .filter_map(|(n, _, _, p)| {
                    p.map(|(v, u)| {
                        format!(
                            "{}: {{\"value\": {}, \"unit\": {}}}",
                            json_str(n),
                            json_num(v),
                            json_str(u)
                        )
                    })
                })
                .collect();
            let _ = write!(out, ", \"physical\": {{{}}}", phys.join(", "));
            let f: Vec<String> = failed.iter().map(|s| json_str(s)).collect();
            let n: Vec<String> = notes.iter().map(|s| json_str(s)).collect();
            let _ = writeln!(
                out,
                ", \"failed_nodes\": [{}], \"notes\": [{}]}}",
                f.join(", "),
                n.join(", ")
            );
        }
    }
    print(&out);
    Ok(())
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
        source_name(table.source())
    );
    let _ = writeln!(out, "{:<12} {}", "name", t.name);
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
    let mut reasons: BTreeMap<&str, usize> = BTreeMap::new();
    for s in t.status.iter().filter(|s| tablegen::table::is_failure(s)) {
        *reasons.entry(s.as_str()).or_insert(0) += 1;
    }
    for (reason, count) in &reasons {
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
    print(&out);
    Ok(())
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

fn export_ross(a: RossArgs) -> anyhow::Result<()> {
    let speeds = match &a.speed_rpm_range {
        Some(spec) => parse_range(spec)?,
        None => a.speed_rpm.clone(),
    };
    if speeds.is_empty() {
        bail!("give the speeds: --speed-rpm RPM[,RPM...] or --speed-rpm-range MIN:MAX:COUNT");
    }
    let bearing = a
        .bearing
        .bearing(true)?
        .ok_or_else(|| anyhow!("export ross needs {BEARING_OPTIONS}"))?;
    let table = open(&a.table, a.point_axis.as_deref())?;
    let tag = match &a.tag {
        Some(t) => t.clone(),
        None => {
            let t: String = table
                .table()
                .name
                .chars()
                .map(|c| {
                    if c.is_ascii_alphanumeric() || c == '-' {
                        c
                    } else {
                        '_'
                    }
                })
                .collect();
            if t.is_empty() {
                "bearing".to_string()
            } else {
                t
            }
        }
    };
    let opts = ExportOptions {
        node: a.node,
        tag,
        frequencies_rad_s: (!a.frequency_rad_s.is_empty()).then(|| a.frequency_rad_s.clone()),
        at: parse_at(&a.at)?,
        interp: Options {
            method: if a.cubic {
                Method::MonotoneCubic
            } else {
                Method::Linear
            },
            allow_extrapolation: a.extrapolate,
        },
    };
    let ld_recorded = bearing.check_table(&table)?;
    let export = ross::ross_bearing(&table, &bearing, &speeds, &opts).map_err(|e| match e {
        RossError::SpeedOutside { .. } | RossError::FrequencyOutside { .. } => {
            anyhow!("{e}; pass --extrapolate to extrapolate")
        }
        other => other.into(),
    })?;
    let list = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    // At most 8 numbers on a summary line.
    let brief = |v: &[f64]| {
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
    };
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
        "units: speed and frequency rad/s, k N/m, c N s/m; k = K W / C, c = B W / (C Omega)"
    );
    let _ = writeln!(
        comment,
        "frame: ROSS (x horizontal, y up, rotation from x to y) from the table's (x_t along the load, down; y_t horizontal):"
    );
    let _ = writeln!(
        comment,
        "  x_t = -y, y_t = x: kxx = kyy_t, kxy = -kyx_t, kyx = -kxy_t, kyy = kxx_t (damping alike)"
    );
    match &export.frequency_rad_s {
        Some(_) => {
            let _ = writeln!(
                comment,
                "coefficients: len(speed) x len(frequency), each at freq_ratio = frequency / speed"
            );
        }
        None => {
            let r = table
                .axis(ross::FREQ_RATIO)
                .map(|a| a.values[0])
                .unwrap_or(1.0);
            let _ = writeln!(
                comment,
                "coefficients: over speed only (the table has the single freq_ratio {r}; ROSS holds them constant in frequency)"
            );
        }
    }
    let text = export.to_toml(&comment);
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
    match &export.frequency_rad_s {
        Some(f) => {
            let _ = writeln!(out, "  frequencies {} rad/s", brief(f));
        }
        None => {
            let _ = writeln!(out, "  over speed only (one freq_ratio in the table)");
        }
    }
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
