//! Which data a plot shows: the curves a [`PlotRequest`] picks from a table.

use super::figure::{Curve, Figure, PlotError, PointKind};
use super::format::{label, padded_range, unit_text, value_with_unit};
use crate::table::{Axis, Quantity, Table};

/// What to plot, as the options of `bearing-tables plot` give it.
#[derive(Debug, Clone, PartialEq)]
pub struct PlotRequest {
    /// Where the table came from, for messages (`<table>` in "... has no axis ...").
    pub source: String,
    /// Axis along the horizontal axis.
    pub x: String,
    /// Quantities along the vertical axis.
    pub y: Vec<String>,
    /// One curve per value of this axis.
    pub series: Option<String>,
    /// Other axes fixed at one of their values, `NAME=VALUE`.
    pub at: Vec<String>,
    pub width: u32,
    pub height: u32,
    pub logx: bool,
    pub logy: bool,
    /// Title (default: the table name and the fixed axes).
    pub title: Option<String>,
}

impl PlotRequest {
    /// A request for quantities `y` against axis `x`, 800 x 600 px, linear axes.
    pub fn new(x: &str, y: &[&str]) -> PlotRequest {
        PlotRequest {
            source: "the table".to_string(),
            x: x.to_string(),
            y: y.iter().map(|s| s.to_string()).collect(),
            series: None,
            at: Vec::new(),
            width: 800,
            height: 600,
            logx: false,
            logy: false,
            title: None,
        }
    }
}

fn request(message: String) -> PlotError {
    PlotError::Request(message)
}

/// A list of names for messages: `a, b, c`.
fn names<'a>(items: impl Iterator<Item = &'a str>) -> String {
    items.collect::<Vec<_>>().join(", ")
}

/// The values of an axis for messages.
fn show_values(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Index of the axis `name`, or an error for option `option` naming the valid axes.
fn find_axis(t: &Table, req: &PlotRequest, option: &str, name: &str) -> Result<usize, PlotError> {
    if let Some(d) = t.axes.iter().position(|a| a.name == name) {
        return Ok(d);
    }
    let hint = if t.quantities.iter().any(|q| q.name == name) {
        format!(" ({name} is a quantity: plot it with --y)")
    } else {
        String::new()
    };
    Err(request(format!(
        "{option} {name}: {} has no axis {name:?}{hint}; its axes are: {}",
        req.source,
        names(t.axes.iter().map(|a| a.name.as_str()))
    )))
}

/// Parse `--at NAME=VALUE` into (axis index, value index).
fn parse_at(t: &Table, req: &PlotRequest, spec: &str) -> Result<(usize, usize), PlotError> {
    let (name, value) = spec.split_once('=').ok_or_else(|| {
        request(format!(
            "--at {spec}: expected NAME=VALUE, e.g. --at freq_ratio=1"
        ))
    })?;
    let (name, value) = (name.trim(), value.trim());
    let d = find_axis(t, req, "--at", name)?;
    let axis = &t.axes[d];
    let v: f64 = value
        .parse()
        .map_err(|_| request(format!("--at {spec}: {value:?} is not a number")))?;
    let close = |a: f64| a == v || (a - v).abs() <= 1e-9 * a.abs().max(v.abs());
    axis.values
        .iter()
        .position(|&a| close(a))
        .map(|i| (d, i))
        .ok_or_else(|| {
            request(format!(
                "--at {spec}: {value} is not a value of axis {name}; its values are: {}",
                show_values(&axis.values)
            ))
        })
}

/// The quantities of `--y`, in order.
fn quantities<'t>(t: &'t Table, req: &PlotRequest) -> Result<Vec<&'t Quantity>, PlotError> {
    let mut out: Vec<&Quantity> = Vec::new();
    for y in &req.y {
        let Some(q) = t.quantities.iter().find(|q| &q.name == y) else {
            let hint = if t.axes.iter().any(|a| &a.name == y) {
                format!(" ({y} is an axis: use it with --x or --series)")
            } else {
                String::new()
            };
            return Err(request(format!(
                "--y {y}: {} has no quantity {y:?}{hint}; its quantities are: {}",
                req.source,
                names(t.quantities.iter().map(|q| q.name.as_str()))
            )));
        };
        if out.iter().any(|p| p.name == q.name) {
            return Err(request(format!("--y {y} is given twice")));
        }
        out.push(q);
    }
    Ok(out)
}

/// The axes of a plot: x, series, and the index every other axis is fixed at.
struct Selection {
    x: usize,
    series: Option<usize>,
    fixed: Vec<Option<usize>>,
    /// `name = value` of each fixed axis of several values (for the title).
    fixed_text: Vec<String>,
}

fn select_axes(t: &Table, req: &PlotRequest) -> Result<Selection, PlotError> {
    let xd = find_axis(t, req, "--x", &req.x)?;
    let sd = match &req.series {
        Some(s) => {
            let d = find_axis(t, req, "--series", s)?;
            if d == xd {
                return Err(request(format!(
                    "--series {s}: {s} is already the --x axis; choose another axis"
                )));
            }
            Some(d)
        }
        None => None,
    };
    let mut fixed: Vec<Option<usize>> = vec![None; t.axes.len()];
    for spec in &req.at {
        let (d, i) = parse_at(t, req, spec)?;
        let name = &t.axes[d].name;
        let clash = if d == xd {
            Some("the --x axis; it cannot also be fixed")
        } else if Some(d) == sd {
            Some("the --series axis; it cannot also be fixed")
        } else if fixed[d].is_some() {
            None
        } else {
            fixed[d] = Some(i);
            continue;
        };
        return Err(request(match clash {
            Some(what) => format!("--at {spec}: {name} is {what}"),
            None => format!("--at {spec}: axis {name} is fixed twice"),
        }));
    }
    let mut fixed_text = Vec::new();
    for (d, axis) in t.axes.iter().enumerate() {
        if d == xd || Some(d) == sd {
            continue;
        }
        if fixed[d].is_none() {
            if axis.values.len() != 1 {
                return Err(request(format!(
                    "axis {} has {} values ({}): fix it with --at {}=VALUE or draw one curve per \
                     value with --series {}",
                    axis.name,
                    axis.values.len(),
                    show_values(&axis.values),
                    axis.name,
                    axis.name
                )));
            }
            fixed[d] = Some(0);
        }
        if let Some(i) = fixed[d] {
            fixed_text.push(axis_value(axis, axis.values[i]));
        }
    }
    Ok(Selection {
        x: xd,
        series: sd,
        fixed,
        fixed_text,
    })
}

/// `name = value unit` of an axis value (titles and legends).
fn axis_value(axis: &Axis, v: f64) -> String {
    format!("{} = {}", axis.name, value_with_unit(v, &axis.unit))
}

/// The curves: one per quantity and value of the series axis, points in increasing x.
fn curves(t: &Table, sel: &Selection, quantities: &[&Quantity], order: &[usize]) -> Vec<Curve> {
    let xaxis = &t.axes[sel.x];
    let shape = t.shape();
    let mut strides = vec![1usize; shape.len()];
    for d in (0..shape.len().saturating_sub(1)).rev() {
        strides[d] = strides[d + 1] * shape[d + 1];
    }
    let series_indices: Vec<Option<usize>> = match sel.series {
        Some(d) => (0..shape[d]).map(Some).collect(),
        None => vec![None],
    };
    let mut base = 0;
    for (d, f) in sel.fixed.iter().enumerate() {
        if let Some(i) = f {
            base += i * strides[d];
        }
    }
    let mut out = Vec::new();
    for q in quantities {
        for &si in &series_indices {
            let start = match (sel.series, si) {
                (Some(d), Some(i)) => base + i * strides[d],
                _ => base,
            };
            let rows: Vec<usize> = order.iter().map(|&i| start + i * strides[sel.x]).collect();
            let points = order
                .iter()
                .zip(&rows)
                .map(|(&i, &row)| (xaxis.values[i], q.values[row]))
                .collect();
            let kinds = rows
                .iter()
                .map(|&row| {
                    t.status
                        .get(row)
                        .map_or(PointKind::Ok, |s| PointKind::of_status(s))
                })
                .collect();
            let series_label = match (sel.series, si) {
                (Some(d), Some(i)) => Some(axis_value(&t.axes[d], t.axes[d].values[i])),
                _ => None,
            };
            let label = match (quantities.len() > 1, series_label) {
                (true, Some(s)) => format!("{}, {s}", q.name),
                (false, Some(s)) => s,
                _ => q.name.clone(),
            };
            out.push(Curve {
                label,
                points,
                kinds,
            });
        }
    }
    out
}

/// The label of the vertical axis.
fn y_label(quantities: &[&Quantity]) -> String {
    if let [q] = quantities {
        return label(&q.name, &q.unit, &q.description);
    }
    let units: Vec<&str> = quantities.iter().map(|q| q.unit.as_str()).collect();
    let unit = if units.iter().all(|u| *u == units[0]) {
        unit_text(units[0])
    } else {
        "mixed units"
    };
    format!(
        "{} [{unit}]",
        names(quantities.iter().map(|q| q.name.as_str()))
    )
}

/// The vertical range of the drawn points, or why there is nothing to draw.
fn y_range(
    curves: &[Curve],
    quantities: &[&Quantity],
    xname: &str,
    logy: bool,
) -> Result<(f64, f64), PlotError> {
    if logy {
        for c in curves {
            let bad = (0..c.points.len()).find(|&i| c.drawn(i) && !(c.points[i].1 > 0.0));
            if let Some(i) = bad {
                let (x, y) = c.points[i];
                return Err(request(format!(
                    "--logy: {} has the value {y} at {xname} = {x}, which a logarithmic axis \
                     cannot show",
                    c.label
                )));
            }
        }
    }
    let drawn = curves.iter().flat_map(|c| {
        (0..c.points.len())
            .filter(|&i| c.drawn(i))
            .map(|i| c.points[i].1)
    });
    padded_range(drawn, logy, 0.05).ok_or_else(|| {
        let all = curves.iter().flat_map(|c| &c.kinds);
        let failed = all.clone().filter(|k| **k == PointKind::Failed).count();
        let total = all.count();
        let why = if failed == total {
            "every selected point failed (see its status)".to_string()
        } else if failed == 0 {
            "every value at the selected points is NaN or infinite".to_string()
        } else {
            format!(
                "{failed} of the {total} selected points failed (see their status) and the \
                 others are NaN or infinite"
            )
        };
        request(format!(
            "nothing to plot: {why} for {}",
            names(quantities.iter().map(|q| q.name.as_str()))
        ))
    })
}

/// Build the figure of `req` from table `t` (no drawing yet).
pub fn figure(t: &Table, req: &PlotRequest) -> Result<Figure, PlotError> {
    let sel = select_axes(t, req)?;
    let quantities = quantities(t, req)?;
    let xaxis = &t.axes[sel.x];
    if xaxis.values.is_empty() {
        return Err(request(format!(
            "axis {} has no values: nothing to plot",
            xaxis.name
        )));
    }
    if req.logx {
        if let Some(v) = xaxis.values.iter().find(|v| !(**v > 0.0)) {
            return Err(request(format!(
                "--logx: axis {} has the value {v:?}, which a logarithmic axis cannot show",
                xaxis.name
            )));
        }
    }
    // Points along x in increasing x (axes may be listed in any order, e.g. Sommerfeld
    // numbers descending).
    let mut order: Vec<usize> = (0..xaxis.values.len())
        .filter(|&i| xaxis.values[i].is_finite())
        .collect();
    order.sort_by(|&a, &b| xaxis.values[a].total_cmp(&xaxis.values[b]));
    let curves = curves(t, &sel, &quantities, &order);
    let y_range = y_range(&curves, &quantities, &xaxis.name, req.logy)?;
    let x_range = padded_range(order.iter().map(|&i| xaxis.values[i]), req.logx, 0.02)
        .ok_or_else(|| request(format!("axis {} has no finite values", xaxis.name)))?;
    let title = match &req.title {
        Some(title) => title.clone(),
        None if sel.fixed_text.is_empty() => t.name.clone(),
        None => format!("{} ({})", t.name, sel.fixed_text.join(", ")),
    };
    let mut fig = Figure {
        title,
        x_label: label(&xaxis.name, &xaxis.unit, &xaxis.description),
        y_label: y_label(&quantities),
        curves,
        x_range,
        y_range,
        logx: req.logx,
        logy: req.logy,
        width: req.width,
        height: req.height,
        legend: false,
    };
    fig.legend = fig.curves.len() > 1 || fig.has_saturated();
    fig.make_printable();
    Ok(fig)
}
