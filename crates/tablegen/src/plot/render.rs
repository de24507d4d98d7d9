//! Drawing a [`Figure`] with plotters, to SVG text or a PNG image.
//!
//! Layout: the title on top, the plot area with tick labels, the axis labels below and to
//! the left. The title and the axis labels are fitted into the space they have
//! ([`fit_text`]): a smaller font, then several lines, so that long labels stay whole.
//! Failed rows and NaN or infinite values leave gaps; saturated rows get hollow markers
//! and a legend entry that says so.

use std::path::Path;

use plotters::coord::ranged1d::{Ranged, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::FontTransform;

use super::figure::{Curve, Figure, PlotError, PointKind};
use super::format::{fit_text, linear_ticks, log_ticks, tick_on, Fitted};
use super::glyphs::{StraightText, FONT};
use super::style::{curve_style, Marker, Rgb};

/// The legend's text for saturated rows.
pub const SATURATED_LEGEND: &str = "hollow marker: saturated row (valve voltage at its limit)";

/// Image file formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ImageFormat {
    Svg,
    Png,
}

impl ImageFormat {
    /// The format of a file name's extension (`.svg`, `.png`, any case).
    pub fn of_path(path: &Path) -> Option<ImageFormat> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "svg" => Some(ImageFormat::Svg),
            "png" => Some(ImageFormat::Png),
            _ => None,
        }
    }
}

fn drawing_error(e: impl std::fmt::Display) -> PlotError {
    PlotError::Draw(e.to_string())
}

fn color(c: Rgb) -> RGBColor {
    RGBColor(c.0, c.1, c.2)
}

/// Sizes in pixels of a figure, scaled with the image.
struct Scale(f64);

impl Scale {
    fn of(f: &Figure) -> Scale {
        Scale(f64::from(f.width.min(f.height)) / 600.0)
    }
    fn px(&self, v: f64) -> u32 {
        ((v * self.0).round() as u32).max(1)
    }
    /// Font sizes from `largest` down to `smallest` (scaled, no smaller than 8 px).
    fn sizes(&self, largest: f64, smallest: f64) -> Vec<f64> {
        let mut v = Vec::new();
        let mut s = largest;
        while s >= smallest - 1e-9 {
            v.push((s * self.0).round().max(8.0));
            s -= 1.0;
        }
        v.dedup();
        v
    }
}

fn font(size: f64) -> TextStyle<'static> {
    ("sans-serif", size).into_font().into()
}

/// Line height of a text of `size`.
fn line_height(size: f64) -> f64 {
    (1.2 * size).ceil()
}

/// Where the texts around the plot area go.
struct Layout {
    margin: u32,
    title: Fitted,
    x_desc: Fitted,
    y_desc: Fitted,
    title_area: u32,
    x_area: u32,
    y_area: u32,
}

fn fitted_height(f: &Fitted) -> u32 {
    (f.lines.len() as f64 * line_height(f.size)).ceil() as u32
}

/// Fit the title and the axis labels (two passes: the space of each depends on the
/// others' number of lines).
fn layout<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, f: &Figure) -> Layout {
    let s = Scale::of(f);
    let width = |text: &str, size: f64| -> f64 {
        root.estimate_text_size(text, &font(size))
            .map_or(text.chars().count() as f64 * 0.6 * size, |(w, _)| {
                f64::from(w)
            })
    };
    let margin = s.px(16.0);
    let (title_sizes, desc_sizes) = (s.sizes(20.0, 12.0), s.sizes(15.0, 10.0));
    // The tick labels of the vertical axis: as wide as the widest of them.
    let (y0, y1) = f.y_range;
    let ticks = if f.logy {
        log_ticks(y0, y1).0
    } else {
        linear_ticks(y0, y1)
    };
    let tick_size = f64::from(s.px(13.0).max(8));
    let widest = ticks
        .iter()
        .map(|&v| width(&tick_on(v, f.y_range), tick_size))
        .fold(0.0, f64::max);
    let tick_x = s.px(34.0);
    let tick_y = (widest.ceil() as u32 + s.px(14.0)).max(s.px(40.0));
    let mut l = Layout {
        margin,
        title: Fitted {
            size: title_sizes[0],
            lines: vec![f.title.clone()],
        },
        x_desc: Fitted {
            size: desc_sizes[0],
            lines: vec![f.x_label.clone()],
        },
        y_desc: Fitted {
            size: desc_sizes[0],
            lines: vec![f.y_label.clone()],
        },
        title_area: 0,
        x_area: 0,
        y_area: 0,
    };
    for _ in 0..2 {
        l.title_area = fitted_height(&l.title) + s.px(8.0);
        l.x_area = tick_x + fitted_height(&l.x_desc) + s.px(4.0);
        l.y_area = tick_y + fitted_height(&l.y_desc) + s.px(4.0);
        let plot_w = f64::from(f.width) - f64::from(2 * margin + l.y_area);
        let plot_h = f64::from(f.height) - f64::from(2 * margin + l.title_area + l.x_area);
        let full_w = f64::from(f.width) - f64::from(2 * margin);
        l.title = fit_text(&f.title, full_w, &title_sizes, 2, &width);
        l.x_desc = fit_text(&f.x_label, plot_w.max(10.0), &desc_sizes, 3, &width);
        l.y_desc = fit_text(&f.y_label, plot_h.max(10.0), &desc_sizes, 3, &width);
    }
    l.title_area = fitted_height(&l.title) + s.px(8.0);
    l.x_area = tick_x + fitted_height(&l.x_desc) + s.px(4.0);
    l.y_area = tick_y + fitted_height(&l.y_desc) + s.px(4.0);
    l
}

/// Draw the title and the axis labels of `l` around the plot area `(xs, ys)` (pixels).
fn draw_texts<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    f: &Figure,
    l: &Layout,
    (xs, ys): (std::ops::Range<i32>, std::ops::Range<i32>),
) -> Result<(), PlotError> {
    let m = l.margin as i32;
    let lh = |t: &Fitted| line_height(t.size) as i32;
    let top_centre = Pos::new(HPos::Center, VPos::Top);
    for (i, line) in l.title.lines.iter().enumerate() {
        let style = font(l.title.size).pos(top_centre);
        let y = m + i as i32 * lh(&l.title);
        root.draw_text(line, &style, (f.width as i32 / 2, y))
            .map_err(drawing_error)?;
    }
    let n = l.x_desc.lines.len() as i32;
    for (i, line) in l.x_desc.lines.iter().enumerate() {
        let style = font(l.x_desc.size).pos(top_centre);
        let y = f.height as i32 - m - (n - i as i32) * lh(&l.x_desc);
        root.draw_text(line, &style, ((xs.start + xs.end) / 2, y))
            .map_err(drawing_error)?;
    }
    for (i, line) in l.y_desc.lines.iter().enumerate() {
        let style = font(l.y_desc.size)
            .transform(FontTransform::Rotate270)
            .pos(Pos::new(HPos::Center, VPos::Center));
        let x = m + i as i32 * lh(&l.y_desc) + lh(&l.y_desc) / 2;
        root.draw_text(line, &style, (x, (ys.start + ys.end) / 2))
            .map_err(drawing_error)?;
    }
    Ok(())
}

/// Fill and edge of a marker: filled, or hollow (white inside) for a saturated row.
fn marker_styles(c: RGBColor, hollow: bool, stroke: u32) -> (ShapeStyle, ShapeStyle) {
    if hollow {
        (WHITE.filled(), c.stroke_width(stroke))
    } else {
        (c.filled(), c.stroke_width(1))
    }
}

/// The outline of a legend marker of radius `r` (a circle as a 12-gon).
fn legend_marker(marker: Marker, r: i32) -> Vec<(i32, i32)> {
    let q = (r * 9) / 10;
    match marker {
        Marker::Circle => (0..12)
            .map(|k| {
                let a = std::f64::consts::PI * f64::from(k) / 6.0;
                let rf = f64::from(r);
                ((rf * a.cos()).round() as i32, (rf * a.sin()).round() as i32)
            })
            .collect(),
        Marker::Square => vec![(-q, -q), (q, -q), (q, q), (-q, q)],
        Marker::Triangle => vec![(0, -r - 1), (r + 1, r), (-r - 1, r)],
        Marker::Diamond => vec![(0, -r - 1), (r + 1, 0), (0, r + 1), (-r - 1, 0)],
    }
}

/// A closed outline through `pts`.
fn closed(pts: &[(i32, i32)]) -> Vec<(i32, i32)> {
    let mut v = pts.to_vec();
    v.extend(pts.first());
    v
}

/// Draw curve `i` of `f` on `chart` (lines, then markers), with its legend entry.
fn draw_curve<'a, DB, X, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    f: &Figure,
    i: usize,
    c: &Curve,
    s: &Scale,
) -> Result<(), PlotError>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let st = curve_style(i);
    let line = color(st.color).stroke_width(s.px(2.0));
    let (dash, gap) = (s.px(7.0), s.px(4.0));
    for seg in c.segments() {
        if st.dashed {
            chart
                .draw_series(std::iter::once(DashedPathElement::new(
                    seg, dash, gap, line,
                )))
                .map_err(drawing_error)?;
        } else {
            chart
                .draw_series(std::iter::once(PathElement::new(seg, line)))
                .map_err(drawing_error)?;
        }
    }
    let r = s.px(3.5) as i32;
    let stroke = s.px(1.5);
    let c_rgb = color(st.color);
    let pts: Vec<((f64, f64), bool)> = (0..c.points.len())
        .filter(|&k| c.drawn(k))
        .map(|k| (c.points[k], c.kinds[k] == PointKind::Saturated))
        .collect();
    let style = |hollow: bool| marker_styles(c_rgb, hollow, stroke);
    let q = (r * 9) / 10;
    let triangle = [(0, -r - 1), (r + 1, r), (-r - 1, r)];
    let diamond = [(0, -r - 1), (r + 1, 0), (0, r + 1), (-r - 1, 0)];
    let anno = match st.marker {
        Marker::Circle => chart.draw_series(pts.iter().map(|&(p, h)| {
            let (fill, edge) = style(h);
            EmptyElement::at(p) + Circle::new((0, 0), r, fill) + Circle::new((0, 0), r, edge)
        })),
        Marker::Square => chart.draw_series(pts.iter().map(|&(p, h)| {
            let (fill, edge) = style(h);
            EmptyElement::at(p)
                + Rectangle::new([(-q, -q), (q, q)], fill)
                + Rectangle::new([(-q, -q), (q, q)], edge)
        })),
        Marker::Triangle | Marker::Diamond => {
            let shape: &[(i32, i32)] = if st.marker == Marker::Triangle {
                &triangle
            } else {
                &diamond
            };
            chart.draw_series(pts.iter().map(|&(p, h)| {
                let (fill, edge) = style(h);
                EmptyElement::at(p)
                    + Polygon::new(shape.to_vec(), fill)
                    + PathElement::new(closed(shape), edge)
            }))
        }
    }
    .map_err(drawing_error)?;
    if f.legend {
        // The curve's line (dashed: with a gap either side of the marker) and marker shape.
        let len = s.px(24.0) as i32;
        let gap = if st.dashed { r + s.px(3.0) as i32 } else { 0 };
        let outline = legend_marker(st.marker, r.max(2));
        anno.label(c.label.as_str()).legend(move |(lx, ly)| {
            EmptyElement::at((lx, ly))
                + PathElement::new(vec![(0, 0), (len / 2 - gap, 0)], line)
                + PathElement::new(vec![(len / 2 + gap, 0), (len, 0)], line)
                + Polygon::new(
                    outline
                        .iter()
                        .map(|&(x, y)| (x + len / 2, y))
                        .collect::<Vec<_>>(),
                    color(st.color).filled(),
                )
        });
    }
    Ok(())
}

/// The legend entry that explains hollow markers.
fn saturated_entry<'a, DB, X, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    s: &Scale,
) -> Result<(), PlotError>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let (len, r, stroke) = (s.px(24.0) as i32, s.px(3.5), s.px(1.5));
    let grey = RGBColor(90, 90, 90);
    chart
        .draw_series(std::iter::empty::<Circle<(f64, f64), u32>>())
        .map_err(drawing_error)?
        .label(SATURATED_LEGEND)
        .legend(move |(lx, ly)| {
            EmptyElement::at((lx, ly))
                + Circle::new((len / 2, 0), r, WHITE.filled())
                + Circle::new((len / 2, 0), r, grey.stroke_width(stroke))
        });
    Ok(())
}

/// Draw `f` on `root` with the coordinate systems `x` and `y` (linear or logarithmic).
fn draw_on<DB, X, Y>(root: &DrawingArea<DB, Shift>, f: &Figure, x: X, y: Y) -> Result<(), PlotError>
where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let s = Scale::of(f);
    root.fill(&WHITE).map_err(drawing_error)?;
    let l = layout(root, f);
    let mut chart = ChartBuilder::on(root)
        .margin(l.margin)
        .margin_top(l.margin + l.title_area)
        .x_label_area_size(l.x_area)
        .y_label_area_size(l.y_area)
        .build_cartesian_2d(x, y)
        .map_err(drawing_error)?;
    let (x_range, y_range) = (f.x_range, f.y_range);
    let x_tick = move |v: &f64| tick_on(*v, x_range);
    let y_tick = move |v: &f64| tick_on(*v, y_range);
    chart
        .configure_mesh()
        .x_label_formatter(&x_tick)
        .y_label_formatter(&y_tick)
        .label_style(font(f64::from(s.px(13.0).max(8))))
        .max_light_lines(4)
        .light_line_style(RGBColor(238, 238, 238))
        .bold_line_style(RGBColor(210, 210, 210))
        .draw()
        .map_err(drawing_error)?;
    for (i, c) in f.curves.iter().enumerate() {
        draw_curve(&mut chart, f, i, c, &s)?;
    }
    if f.legend && f.has_saturated() {
        saturated_entry(&mut chart, &s)?;
    }
    if f.legend {
        chart
            .configure_series_labels()
            .position(legend_corner(f))
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(160, 160, 160))
            .label_font(font(f64::from(s.px(13.0).max(8))))
            .draw()
            .map_err(drawing_error)?;
    }
    draw_texts(root, f, &l, chart.plotting_area().get_pixel_range())?;
    root.present().map_err(drawing_error)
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
    let saturated = f.has_saturated();
    let mut chars = f.curves.iter().map(|c| c.label.chars().count()).max();
    if saturated {
        chars = chars.max(Some(SATURATED_LEGEND.chars().count()));
    }
    let entries = f.curves.len() + usize::from(saturated);
    let legend_w = (chars.unwrap_or(0) as f64 * 7.5 + 50.0) * scale;
    let legend_h = (entries as f64 * 20.0 + 20.0) * scale;
    let (lw, lh) = ((legend_w / plot_w).min(0.95), (legend_h / plot_h).min(0.95));
    // upper right, upper left, lower right, lower left
    let inside = |k: usize, u: f64, v: f64| {
        let x_ok = if k % 2 == 0 { u > 1.0 - lw } else { u < lw };
        let y_ok = if k < 2 { v > 1.0 - lh } else { v < lh };
        x_ok && y_ok
    };
    let mut counts = [0usize; 4];
    for c in &f.curves {
        for seg in c.segments() {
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

/// Draw `f` on `root`, choosing linear or logarithmic coordinates.
fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, f: &Figure) -> Result<(), PlotError> {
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

/// The bundled font, registered under the family name the plots use (once per process).
fn bundled_font() -> Result<ab_glyph::FontRef<'static>, PlotError> {
    static DONE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let ok = *DONE.get_or_init(|| {
        plotters::style::register_font("sans-serif", FontStyle::Normal, FONT).is_ok()
    });
    if !ok {
        return Err(PlotError::Font);
    }
    ab_glyph::FontRef::try_from_slice(FONT).map_err(|_| PlotError::Font)
}

/// The image file of `f` in memory.
pub fn render(f: &Figure, format: ImageFormat) -> Result<Vec<u8>, PlotError> {
    let font = bundled_font()?;
    let (w, h) = (f.width, f.height);
    match format {
        ImageFormat::Svg => {
            let mut text = String::new();
            draw(
                SVGBackend::with_string(&mut text, (w, h)).into_drawing_area(),
                f,
            )?;
            Ok(text.into_bytes())
        }
        ImageFormat::Png => {
            let mut rgb = vec![0u8; w as usize * h as usize * 3];
            let backend = StraightText::new(BitMapBackend::with_buffer(&mut rgb, (w, h)), font);
            draw(backend.into_drawing_area(), f)?;
            let mut out = Vec::new();
            let mut encoder = png::Encoder::new(&mut out, w, h);
            encoder.set_color(png::ColorType::Rgb);
            encoder.set_depth(png::BitDepth::Eight);
            encoder
                .write_header()
                .and_then(|mut wr| wr.write_image_data(&rgb))
                .map_err(|e| PlotError::Png(e.to_string()))?;
            Ok(out)
        }
    }
}
