//! `plot` (line plots of a quantity against an axis) and `merge` (join the shards of a
//! sharded sweep).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{anyhow, bail, Context};
use clap::Args;
use plotters::coord::ranged1d::{Ranged, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use tablegen::io;
use tablegen::sweep::EQUILIBRIUM_AXES_ATTRIBUTE;
use tablegen::Table;

/// Print a line on stdout, ignoring a closed stdout (`bearing-tables ... | head`).
fn say(line: &str) {
    use std::io::Write;
    let _ = writeln!(std::io::stdout(), "{line}");
}

// ---------------------------------------------------------------------------------------
// plot
// ---------------------------------------------------------------------------------------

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

/// Smallest and largest image side accepted, in pixels.
const MIN_SIDE: u32 = 100;
const MAX_SIDE: u32 = 8000;

/// The font of every text of a plot: DejaVu Sans, bundled so that no system font or
/// fontconfig is needed (assets/fonts/README.md).
static FONT: &[u8] = include_bytes!("../../../assets/fonts/DejaVuSans.ttf");

/// Line colours (the "tab10" palette).
const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

#[derive(Clone, Copy, PartialEq, Eq)]
enum Format {
    Svg,
    Png,
}

/// One curve: points sorted by x; y is NaN (or infinite) where the line breaks.
struct Curve {
    label: String,
    points: Vec<(f64, f64)>,
}

/// Everything drawn, independent of the backend.
struct Figure {
    title: String,
    x_label: String,
    y_label: String,
    curves: Vec<Curve>,
    x_range: (f64, f64),
    y_range: (f64, f64),
    logx: bool,
    logy: bool,
    width: u32,
    height: u32,
    legend: bool,
}

/// A list of names for messages: `a, b, c`.
fn names<'a>(items: impl Iterator<Item = &'a str>) -> String {
    items.collect::<Vec<_>>().join(", ")
}

fn axis_names(t: &Table) -> String {
    names(t.axes.iter().map(|a| a.name.as_str()))
}

fn quantity_names(t: &Table) -> String {
    names(t.quantities.iter().map(|q| q.name.as_str()))
}

/// Index of the axis `name`, or an error for option `option` naming the valid axes.
fn find_axis(t: &Table, path: &Path, option: &str, name: &str) -> anyhow::Result<usize> {
    if let Some(d) = t.axes.iter().position(|a| a.name == name) {
        return Ok(d);
    }
    let hint = if t.quantities.iter().any(|q| q.name == name) {
        format!(" ({name} is a quantity: plot it with --y)")
    } else {
        String::new()
    };
    bail!(
        "{option} {name}: {} has no axis {name:?}{hint}; its axes are: {}",
        path.display(),
        axis_names(t)
    )
}

/// The values of an axis for messages.
fn show_values(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A short form of a dataset description for an axis label: without a trailing
/// parenthetical remark and without what follows a first ": ".
fn short_description(description: &str) -> String {
    let mut s = description.trim();
    if s.ends_with(')') {
        let mut depth = 0usize;
        for (i, c) in s.char_indices().rev() {
            match c {
                ')' => depth += 1,
                '(' => {
                    depth -= 1;
                    if depth == 0 {
                        if i > 0 {
                            s = s[..i].trim_end();
                        }
                        break;
                    }
                }
                _ => {}
            }
        }
    }
    if let Some(i) = s.find(": ") {
        s = &s[..i];
    }
    const MAX: usize = 70;
    if s.chars().count() > MAX {
        let cut: String = s.chars().take(MAX).collect();
        let cut = cut.rsplit_once(' ').map_or(cut.as_str(), |(a, _)| a);
        return format!("{cut} ...");
    }
    s.to_string()
}

/// Axis label: the description (prefixed by the name unless it says it) and the unit in
/// brackets (`[-]` for a dimensionless value).
fn label(name: &str, unit: &str, description: &str) -> String {
    let short = short_description(description);
    let text = if short.is_empty() {
        name.to_string()
    } else if short.to_lowercase().contains(&name.to_lowercase()) {
        short
    } else {
        format!("{name}: {short}")
    };
    let unit = match unit.trim() {
        "" | "1" => "-",
        u => u,
    };
    format!("{text} [{unit}]")
}

/// Tick label: the value rounded to 6 significant digits, in its shortest form, with an
/// exponent from 1e5 up and below 1e-3 (`1.4e6`).
fn tick(v: &f64) -> String {
    let r: f64 = format!("{v:.5e}").parse().unwrap_or(*v);
    if r == 0.0 {
        "0".to_string()
    } else if r.abs() >= 1e5 || r.abs() < 1e-3 {
        format!("{r:e}")
    } else {
        format!("{r}")
    }
}

/// Value range with a margin of `pad` of its width on each side (in log space for a log
/// axis); a single value gets a range around it.
fn padded_range(values: impl Iterator<Item = f64>, log: bool, pad: f64) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !(lo <= hi) {
        return None;
    }
    if log {
        let (l, h) = (lo.log10(), hi.log10());
        let d = if h > l { pad * (h - l) } else { 0.1 };
        Some((10f64.powf(l - d), 10f64.powf(h + d)))
    } else {
        let d = if hi > lo {
            pad * (hi - lo)
        } else {
            (0.1 * lo.abs()).max(0.5)
        };
        Some((lo - d, hi + d))
    }
}

/// Parse `--at NAME=VALUE` into (axis index, value index).
fn parse_at(t: &Table, path: &Path, spec: &str) -> anyhow::Result<(usize, usize)> {
    let (name, value) = spec
        .split_once('=')
        .ok_or_else(|| anyhow!("--at {spec}: expected NAME=VALUE, e.g. --at freq_ratio=1"))?;
    let (name, value) = (name.trim(), value.trim());
    let d = find_axis(t, path, "--at", name)?;
    let axis = &t.axes[d];
    let v: f64 = value
        .parse()
        .map_err(|_| anyhow!("--at {spec}: {value:?} is not a number"))?;
    let close = |a: f64| a == v || (a - v).abs() <= 1e-9 * a.abs().max(v.abs());
    axis.values
        .iter()
        .position(|&a| close(a))
        .map(|i| (d, i))
        .ok_or_else(|| {
            anyhow!(
                "--at {spec}: {value} is not a value of axis {name}; its values are: {}",
                show_values(&axis.values)
            )
        })
}

/// Build the figure from the table and the options (no drawing yet).
fn figure(t: &Table, args: &PlotArgs) -> anyhow::Result<Figure> {
    let path = args.table.as_path();
    let xd = find_axis(t, path, "--x", &args.x)?;
    let mut quantities = Vec::new();
    for y in &args.y {
        let Some(q) = t.quantities.iter().find(|q| &q.name == y) else {
            let hint = if t.axes.iter().any(|a| &a.name == y) {
                format!(" ({y} is an axis: use it with --x or --series)")
            } else {
                String::new()
            };
            bail!(
                "--y {y}: {} has no quantity {y:?}{hint}; its quantities are: {}",
                path.display(),
                quantity_names(t)
            );
        };
        if quantities
            .iter()
            .any(|p: &&tablegen::Quantity| p.name == q.name)
        {
            bail!("--y {y} is given twice");
        }
        quantities.push(q);
    }
    let sd = match &args.series {
        Some(s) => {
            let d = find_axis(t, path, "--series", s)?;
            if d == xd {
                bail!("--series {s}: {s} is already the --x axis; choose another axis");
            }
            Some(d)
        }
        None => None,
    };

    // Every other axis fixed at one index.
    let mut fixed: Vec<Option<usize>> = vec![None; t.axes.len()];
    for spec in &args.at {
        let (d, i) = parse_at(t, path, spec)?;
        let name = &t.axes[d].name;
        if d == xd {
            bail!("--at {spec}: {name} is the --x axis; it cannot also be fixed");
        }
        if Some(d) == sd {
            bail!("--at {spec}: {name} is the --series axis; it cannot also be fixed");
        }
        if fixed[d].is_some() {
            bail!("--at {spec}: axis {name} is fixed twice");
        }
        fixed[d] = Some(i);
    }
    let mut fixed_text = Vec::new();
    for (d, axis) in t.axes.iter().enumerate() {
        if d == xd || Some(d) == sd {
            continue;
        }
        if fixed[d].is_none() {
            if axis.values.len() == 1 {
                fixed[d] = Some(0);
            } else {
                bail!(
                    "axis {} has {} values ({}): fix it with --at {}=VALUE or draw one curve per \
                     value with --series {}",
                    axis.name,
                    axis.values.len(),
                    show_values(&axis.values),
                    axis.name,
                    axis.name
                );
            }
        }
        if let Some(i) = fixed[d] {
            fixed_text.push(format!("{} = {}", axis.name, axis.values[i]));
        }
    }

    let xaxis = &t.axes[xd];
    if xaxis.values.is_empty() {
        bail!("axis {} has no values: nothing to plot", xaxis.name);
    }
    if args.logx {
        if let Some(v) = xaxis.values.iter().find(|v| !(**v > 0.0)) {
            bail!(
                "--logx: axis {} has the value {v}, which a logarithmic axis cannot show",
                xaxis.name
            );
        }
    }
    // Points along x in increasing x (axes may be listed in any order, e.g. Sommerfeld
    // numbers descending).
    let mut order: Vec<usize> = (0..xaxis.values.len())
        .filter(|&i| xaxis.values[i].is_finite())
        .collect();
    order.sort_by(|&a, &b| xaxis.values[a].total_cmp(&xaxis.values[b]));

    let shape = t.shape();
    let mut strides = vec![1usize; shape.len()];
    for d in (0..shape.len().saturating_sub(1)).rev() {
        strides[d] = strides[d + 1] * shape[d + 1];
    }
    let series_indices: Vec<Option<usize>> = match sd {
        Some(d) => (0..shape[d]).map(Some).collect(),
        None => vec![None],
    };
    let mut curves = Vec::new();
    for q in &quantities {
        for &si in &series_indices {
            let mut base = 0;
            for (d, f) in fixed.iter().enumerate() {
                if let Some(i) = f {
                    base += i * strides[d];
                }
            }
            if let (Some(d), Some(i)) = (sd, si) {
                base += i * strides[d];
            }
            let points: Vec<(f64, f64)> = order
                .iter()
                .map(|&i| (xaxis.values[i], q.values[base + i * strides[xd]]))
                .collect();
            let series_label = match (sd, si) {
                (Some(d), Some(i)) => Some(format!("{} = {}", t.axes[d].name, t.axes[d].values[i])),
                _ => None,
            };
            let label = match (quantities.len() > 1, series_label) {
                (true, Some(s)) => format!("{}, {s}", q.name),
                (false, Some(s)) => s,
                _ => q.name.clone(),
            };
            curves.push(Curve { label, points });
        }
    }

    if args.logy {
        for c in &curves {
            if let Some(&(x, y)) = c.points.iter().find(|(_, y)| y.is_finite() && !(*y > 0.0)) {
                bail!(
                    "--logy: {} has the value {y} at {} = {x}, which a logarithmic axis cannot show",
                    c.label,
                    xaxis.name
                );
            }
        }
    }
    let finite_y = || {
        curves
            .iter()
            .flat_map(|c| c.points.iter().map(|p| p.1))
            .filter(|y| y.is_finite())
    };
    let y_range = padded_range(finite_y(), args.logy, 0.05).ok_or_else(|| {
        anyhow!(
            "nothing to plot: every value of {} at the selected points is NaN or infinite \
             (failed points)",
            names(quantities.iter().map(|q| q.name.as_str()))
        )
    })?;
    let x_range = padded_range(order.iter().map(|&i| xaxis.values[i]), args.logx, 0.02)
        .ok_or_else(|| anyhow!("axis {} has no finite values", xaxis.name))?;

    let y_label = if quantities.len() == 1 {
        let q = quantities[0];
        label(&q.name, &q.unit, &q.description)
    } else {
        let units: Vec<&str> = quantities.iter().map(|q| q.unit.as_str()).collect();
        let unit = if units.iter().all(|u| *u == units[0]) {
            match units[0].trim() {
                "" | "1" => "-",
                u => u,
            }
        } else {
            "mixed units"
        };
        format!(
            "{} [{unit}]",
            names(quantities.iter().map(|q| q.name.as_str()))
        )
    };
    let title = match &args.title {
        Some(t) => t.clone(),
        None if fixed_text.is_empty() => t.name.clone(),
        None => format!("{} ({})", t.name, fixed_text.join(", ")),
    };
    let legend = curves.len() > 1;
    Ok(Figure {
        title,
        x_label: label(&xaxis.name, &xaxis.unit, &xaxis.description),
        y_label,
        curves,
        x_range,
        y_range,
        logx: args.logx,
        logy: args.logy,
        width: args.width,
        height: args.height,
        legend,
    })
}

/// The corner of the plot area where the legend covers the least of the curves: the
/// curves are sampled along their segments, and the legend's box is estimated from the
/// label lengths and the image size.
fn legend_corner(f: &Figure) -> SeriesLabelPosition {
    let norm = |v: f64, (lo, hi): (f64, f64), log: bool| {
        if log {
            (v.log10() - lo.log10()) / (hi.log10() - lo.log10())
        } else {
            (v - lo) / (hi - lo)
        }
    };
    // Box of the legend as fractions of the plot area (sizes as in `draw_on`).
    let scale = f64::from(f.width.min(f.height)) / 600.0;
    let plot_w = (f64::from(f.width) - 116.0 * scale).max(1.0);
    let plot_h = (f64::from(f.height) - 120.0 * scale).max(1.0);
    let chars = f.curves.iter().map(|c| c.label.chars().count()).max();
    let legend_w = (chars.unwrap_or(0) as f64 * 7.5 + 50.0) * scale;
    let legend_h = (f.curves.len() as f64 * 20.0 + 20.0) * scale;
    let (lw, lh) = ((legend_w / plot_w).min(0.95), (legend_h / plot_h).min(0.95));
    // upper right, upper left, lower right, lower left
    let inside = |k: usize, u: f64, v: f64| {
        let x_ok = if k % 2 == 0 { u > 1.0 - lw } else { u < lw };
        let y_ok = if k < 2 { v > 1.0 - lh } else { v < lh };
        x_ok && y_ok
    };
    let mut counts = [0usize; 4];
    for c in &f.curves {
        for seg in segments(c) {
            let pts: Vec<(f64, f64)> = seg
                .iter()
                .map(|&(x, y)| (norm(x, f.x_range, f.logx), norm(y, f.y_range, f.logy)))
                .collect();
            let mut samples = vec![pts[0]];
            for w in pts.windows(2) {
                for i in 1..=32 {
                    let t = f64::from(i) / 32.0;
                    samples.push((
                        w[0].0 + t * (w[1].0 - w[0].0),
                        w[0].1 + t * (w[1].1 - w[0].1),
                    ));
                }
            }
            for (u, v) in samples {
                for (k, n) in counts.iter_mut().enumerate() {
                    if inside(k, u, v) {
                        *n += 1;
                    }
                }
            }
        }
    }
    let best = (0..4).min_by_key(|&i| counts[i]).unwrap_or(0);
    match best {
        0 => SeriesLabelPosition::UpperRight,
        1 => SeriesLabelPosition::UpperLeft,
        2 => SeriesLabelPosition::LowerRight,
        _ => SeriesLabelPosition::LowerLeft,
    }
}

/// The runs of consecutive finite points of a curve (NaN and infinite values break it).
fn segments(c: &Curve) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    let mut run = Vec::new();
    for &(x, y) in &c.points {
        if y.is_finite() {
            run.push((x, y));
        } else if !run.is_empty() {
            out.push(std::mem::take(&mut run));
        }
    }
    if !run.is_empty() {
        out.push(run);
    }
    out
}

fn drawing_error(e: impl std::fmt::Display) -> anyhow::Error {
    anyhow!("cannot draw the plot: {e}")
}

/// Draw `f` on `root` with the coordinate systems `x` and `y` (linear or logarithmic).
fn draw_on<DB, X, Y>(root: &DrawingArea<DB, Shift>, f: &Figure, x: X, y: Y) -> anyhow::Result<()>
where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let scale = f64::from(f.width.min(f.height)) / 600.0;
    // Sizes in pixels, scaled with the image (fonts no smaller than 8 px).
    let px = |v: f64| ((v * scale).round() as u32).max(1);
    let font = |size: f64| ("sans-serif", px(size).max(8)).into_font();
    root.fill(&WHITE).map_err(drawing_error)?;
    let mut chart = ChartBuilder::on(root)
        .caption(&f.title, font(20.0))
        .margin(px(16.0))
        .x_label_area_size(px(56.0))
        .y_label_area_size(px(84.0))
        .build_cartesian_2d(x, y)
        .map_err(drawing_error)?;
    chart
        .configure_mesh()
        .x_desc(f.x_label.as_str())
        .y_desc(f.y_label.as_str())
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .label_style(font(13.0))
        .axis_desc_style(font(15.0))
        .max_light_lines(4)
        .light_line_style(RGBColor(238, 238, 238))
        .bold_line_style(RGBColor(210, 210, 210))
        .draw()
        .map_err(drawing_error)?;
    let width = px(2.0);
    let radius = px(3.5);
    for (i, c) in f.curves.iter().enumerate() {
        let color = PALETTE[i % PALETTE.len()];
        let line = color.stroke_width(width);
        chart
            .draw_series(
                segments(c)
                    .into_iter()
                    .map(|seg| PathElement::new(seg, line)),
            )
            .map_err(drawing_error)?;
        let markers = chart
            .draw_series(
                c.points
                    .iter()
                    .filter(|p| p.1.is_finite())
                    .map(|&p| Circle::new(p, radius, color.filled())),
            )
            .map_err(drawing_error)?;
        if f.legend {
            let len = px(24.0) as i32;
            markers.label(c.label.as_str()).legend(move |(lx, ly)| {
                PathElement::new(vec![(lx, ly), (lx + len, ly)], color.stroke_width(width))
            });
        }
    }
    if f.legend {
        chart
            .configure_series_labels()
            .position(legend_corner(f))
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(160, 160, 160))
            .label_font(font(13.0))
            .draw()
            .map_err(drawing_error)?;
    }
    root.present().map_err(drawing_error)
}

/// Tick values of a logarithmic axis over `lo..hi` (0 < lo < hi): labelled ticks at
/// 1, 2 and 5 (or 1 to 9, or only 1) times powers of ten, whichever first gives at least
/// four in the range (powers of ten spread out over many decades), and light grid lines at
/// 1 to 9 times powers of ten when the range spans at most 8 decades.
fn log_ticks(lo: f64, hi: f64) -> (Vec<f64>, Vec<f64>) {
    let (k0, k1) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    let decades = (k1 - k0).max(1);
    let within = |mantissas: &[f64], step: i32| -> Vec<f64> {
        let mut v = Vec::new();
        let mut k = k0;
        while k <= k1 {
            for &m in mantissas {
                let x: f64 = format!("{m}e{k}").parse().unwrap_or(f64::NAN);
                if x >= lo && x <= hi {
                    v.push(x);
                }
            }
            k += step;
        }
        v
    };
    let all: &[f64] = &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0];
    let light = if decades <= 8 {
        within(all, 1)
    } else {
        Vec::new()
    };
    if decades > 8 {
        return (within(&[1.0], (decades + 7) / 8), light);
    }
    for mantissas in [&[1.0][..], &[1.0, 2.0, 5.0][..]] {
        let bold = within(mantissas, 1);
        if bold.len() >= 4 {
            return (bold, light);
        }
    }
    let bold = within(all, 1);
    if bold.len() >= 2 {
        return (bold, light);
    }
    // Less than a factor of two: five values evenly spaced in log, rounded.
    let bold = (0..5)
        .map(|i| {
            let x = lo * (hi / lo).powf(f64::from(i) / 4.0);
            format!("{x:.1e}").parse().unwrap_or(x)
        })
        .filter(|x| *x >= lo && *x <= hi)
        .collect();
    (bold, Vec::new())
}

/// Draw `f` on `root`, choosing linear or logarithmic coordinates.
fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, f: &Figure) -> anyhow::Result<()> {
    let (x0, x1) = f.x_range;
    let (y0, y1) = f.y_range;
    let lin = |a: f64, b: f64| RangedCoordf64::from(a..b);
    let log = |a: f64, b: f64| {
        let (bold, light) = log_ticks(a, b);
        LogCoord::<f64>::from((a..b).log_scale())
            .with_key_points(bold)
            .with_light_points(light)
    };
    match (f.logx, f.logy) {
        (false, false) => draw_on(&root, f, lin(x0, x1), lin(y0, y1)),
        (true, false) => draw_on(&root, f, log(x0, x1), lin(y0, y1)),
        (false, true) => draw_on(&root, f, lin(x0, x1), log(y0, y1)),
        (true, true) => draw_on(&root, f, log(x0, x1), log(y0, y1)),
    }
}

/// Register the bundled font under the family name the plots use (once per process).
fn register_font() -> anyhow::Result<()> {
    static DONE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let ok = *DONE.get_or_init(|| {
        plotters::style::register_font("sans-serif", FontStyle::Normal, FONT).is_ok()
    });
    if ok {
        Ok(())
    } else {
        bail!("the bundled font (DejaVu Sans) cannot be loaded")
    }
}

/// The image file of `f` in memory.
fn render(f: &Figure, format: Format) -> anyhow::Result<Vec<u8>> {
    register_font()?;
    let (w, h) = (f.width, f.height);
    match format {
        Format::Svg => {
            let mut text = String::new();
            draw(
                SVGBackend::with_string(&mut text, (w, h)).into_drawing_area(),
                f,
            )?;
            Ok(text.into_bytes())
        }
        Format::Png => {
            let mut rgb = vec![0u8; w as usize * h as usize * 3];
            draw(
                BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area(),
                f,
            )?;
            let mut out = Vec::new();
            let mut encoder = png::Encoder::new(&mut out, w, h);
            encoder.set_color(png::ColorType::Rgb);
            encoder.set_depth(png::BitDepth::Eight);
            encoder
                .write_header()
                .and_then(|mut wr| wr.write_image_data(&rgb))
                .map_err(|e| anyhow!("cannot encode the PNG image: {e}"))?;
            Ok(out)
        }
    }
}

/// `bearing-tables plot`.
pub fn plot(args: PlotArgs) -> anyhow::Result<()> {
    let ext = args
        .output
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let format = match ext.as_deref() {
        Some("svg") => Format::Svg,
        Some("png") => Format::Png,
        _ => bail!(
            "-o {}: the output file must end in .svg or .png",
            args.output.display()
        ),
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
    let fig = figure(&table, &args)?;
    let bytes = render(&fig, format)?;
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
    let gaps = fig
        .curves
        .iter()
        .flat_map(|c| &c.points)
        .filter(|p| !p.1.is_finite())
        .count();
    let points: usize = fig.curves.iter().map(|c| c.points.len()).sum();
    let mut line = format!(
        "wrote {} ({} x {} px, {} curve{}, {} points",
        args.output.display(),
        fig.width,
        fig.height,
        fig.curves.len(),
        if fig.curves.len() == 1 { "" } else { "s" },
        points
    );
    if gaps > 0 {
        line += &format!(", {gaps} NaN or infinite left as gaps");
    }
    line.push(')');
    say(&line);
    Ok(())
}

// ---------------------------------------------------------------------------------------
// merge
// ---------------------------------------------------------------------------------------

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
    // Both tables are written to temporary files before either is renamed into place (as
    // `sweep` does).
    io::write_atomically(&h5, |p| {
        io::write_hdf5(&merged, p)?;
        io::write_atomically(&csv, |q| io::write_csv(&merged, q))
    })
    .map_err(anyhow::Error::from)?;

    // Summary: equilibrium points, failed points by reason.
    let rows = merged.len();
    let eq_axes = merged
        .attribute(EQUILIBRIUM_AXES_ATTRIBUTE)
        .and_then(|v| v.trim().parse::<usize>().ok())
        .unwrap_or(0)
        .min(merged.axes.len());
    let per_point: usize = merged.axes[eq_axes..]
        .iter()
        .map(|a| a.values.len())
        .product();
    let per_point = per_point.max(1);
    let points = rows / per_point;
    let mut failures: BTreeMap<&str, usize> = BTreeMap::new();
    for p in 0..points {
        let s = merged.status[p * per_point].as_str();
        if tablegen::table::is_failure(s) {
            *failures.entry(s).or_insert(0) += 1;
        }
    }
    let failed: usize = failures.values().sum();
    let count = tables.len();
    say(&format!(
        "{}: merged {count} shard{} into {points} equilibrium points ({rows} rows), {failed} failed",
        merged.name,
        if count == 1 { "" } else { "s" }
    ));
    for (reason, n) in &failures {
        say(&format!("  {n} failed: {reason}"));
    }
    say(&format!("wrote {}", h5.display()));
    say(&format!("wrote {}", csv.display()));
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels() {
        assert_eq!(
            label(
                "sommerfeld",
                "1",
                "Sommerfeld number S = mu N L D (R/C)^2 / W (prescribed; load along x)"
            ),
            "Sommerfeld number S = mu N L D (R/C)^2 / W [-]"
        );
        assert_eq!(
            label(
                "attitude_deg",
                "deg",
                "attitude angle: from the load line (x) to the line of centres, in the direction \
                 of rotation (deg)"
            ),
            "attitude_deg: attitude angle [deg]"
        );
        assert_eq!(
            label(
                "kxy",
                "1",
                "stiffness kxy C / W (force along x per displacement along y)"
            ),
            "stiffness kxy C / W [-]"
        );
        assert_eq!(
            label("freq_ratio", "1", "excitation frequency / running speed"),
            "freq_ratio: excitation frequency / running speed [-]"
        );
        assert_eq!(log_ticks(0.09, 2.1).0, vec![0.1, 0.2, 0.5, 1.0, 2.0]);
        assert_eq!(
            log_ticks(0.01, 1000.0).0,
            vec![0.01, 0.1, 1.0, 10.0, 100.0, 1000.0]
        );
        assert_eq!(
            log_ticks(1.3, 9.5).0,
            vec![2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]
        );
        assert!(log_ticks(1.31, 1.52).0.len() >= 2);
        assert_eq!(tick(&0.30000000000000004), "0.3");
        assert_eq!(tick(&0.0), "0");
        assert_eq!(tick(&1_400_000.0), "1.4e6");
        assert_eq!(tick(&-2.5e-4), "-2.5e-4");
        assert_eq!(tick(&40_000.0), "40000");
    }
}
