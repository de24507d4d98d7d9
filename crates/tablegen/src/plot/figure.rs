//! What a plot draws, independent of the backend: the [`Figure`], its [`Curve`]s and
//! the kind of each point's row.

/// Smallest and largest image side accepted, in pixels.
pub const MIN_SIDE: u32 = 100;
pub const MAX_SIDE: u32 = 8000;

/// Everything that can go wrong while building or drawing a plot. The messages name the
/// command-line options (`--x`, `--y`, `--at`, ...) of `bearing-tables plot`.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// A request that does not fit the table (unknown name, axis not fixed, ...).
    #[error("{0}")]
    Request(String),
    #[error("cannot draw the plot: {0}")]
    Draw(String),
    #[error("cannot encode the PNG image: {0}")]
    Png(String),
    #[error("the bundled font (DejaVu Sans) cannot be loaded")]
    Font,
}

/// What a row of the table says about a plotted point (its `status` column).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PointKind {
    /// A valid point (`"ok"`).
    Ok,
    /// A valid point whose valve voltage reached its limit (`"saturated"`): drawn with a
    /// hollow marker.
    Saturated,
    /// A failed point (any other status): a gap in the line, whatever its value.
    Failed,
}

impl PointKind {
    /// The kind of a row of status `status`.
    pub fn of_status(status: &str) -> PointKind {
        if status == crate::table::SATURATED {
            PointKind::Saturated
        } else if crate::table::is_failure(status) {
            PointKind::Failed
        } else {
            PointKind::Ok
        }
    }
}

/// One curve: points sorted by x. The line breaks at failed points and where y is NaN or
/// infinite.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    /// The kind of each point's row, parallel to `points`.
    pub kinds: Vec<PointKind>,
}

impl Curve {
    /// Whether point `i` is drawn (a valid row with a finite value).
    pub fn drawn(&self, i: usize) -> bool {
        self.kinds[i] != PointKind::Failed && self.points[i].1.is_finite()
    }

    /// The runs of consecutive drawn points (failed rows and NaN or infinite values break
    /// the line).
    pub fn segments(&self) -> Vec<Vec<(f64, f64)>> {
        let mut out = Vec::new();
        let mut run = Vec::new();
        for (i, &p) in self.points.iter().enumerate() {
            if self.drawn(i) {
                run.push(p);
            } else if !run.is_empty() {
                out.push(std::mem::take(&mut run));
            }
        }
        if !run.is_empty() {
            out.push(run);
        }
        out
    }
}

/// Everything drawn, independent of the backend.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub curves: Vec<Curve>,
    pub x_range: (f64, f64),
    pub y_range: (f64, f64),
    pub logx: bool,
    pub logy: bool,
    pub width: u32,
    pub height: u32,
    /// Whether a legend is drawn (several curves, or saturated points to explain).
    pub legend: bool,
}

/// Counts of a figure's points for the command's summary line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Summary {
    pub curves: usize,
    pub points: usize,
    /// Points of failed rows (by their status), left as gaps.
    pub failed: usize,
    /// Points of valid rows whose value is NaN or infinite (e.g. `mcrit = inf` where there
    /// is no instability threshold), left as gaps.
    pub not_finite: usize,
    /// Points of saturated rows (hollow markers).
    pub saturated: usize,
}

/// `text` with every control character (tab, line feed, escape, ... and the C1 controls)
/// replaced by U+FFFD: XML 1.0, and so SVG, cannot hold most of them, and none draws as
/// anything meaningful in a title or label.
pub fn printable(text: &str) -> String {
    text.chars()
        .map(|c| if c.is_control() { '\u{FFFD}' } else { c })
        .collect()
}

impl Figure {
    /// Replace the control characters of every text drawn (title, axis labels, legend
    /// entries) with U+FFFD (see [`printable`]).
    pub fn make_printable(&mut self) {
        self.title = printable(&self.title);
        self.x_label = printable(&self.x_label);
        self.y_label = printable(&self.y_label);
        for c in &mut self.curves {
            c.label = printable(&c.label);
        }
    }

    /// Whether any drawn point is of a saturated row.
    pub fn has_saturated(&self) -> bool {
        self.curves
            .iter()
            .any(|c| (0..c.points.len()).any(|i| c.drawn(i) && c.kinds[i] == PointKind::Saturated))
    }

    /// The counts of the figure's points.
    pub fn summary(&self) -> Summary {
        let mut s = Summary {
            curves: self.curves.len(),
            ..Summary::default()
        };
        for c in &self.curves {
            for (i, (&(_, y), &k)) in c.points.iter().zip(&c.kinds).enumerate() {
                s.points += 1;
                match k {
                    PointKind::Failed => s.failed += 1,
                    _ if !y.is_finite() => s.not_finite += 1,
                    PointKind::Saturated if c.drawn(i) => s.saturated += 1,
                    _ => {}
                }
            }
        }
        s
    }
}
