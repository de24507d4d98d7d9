//! Compare a candidate table with a reference (golden) table, column by column, with
//! per-quantity tolerances.
//!
//! A candidate value `b` matches the reference value `a` when
//! `|a - b| <= atol + rtol * |a|`; NaN matches only NaN, and an infinite value matches only
//! the same infinity. Columns are matched by name (their order does not matter), rows by
//! index. Rows are numbered from 0, the first data row after the header (as in
//! `pandas.DataFrame.iloc`).
//!
//! ```
//! use tablegen::compare::{compare, Tolerances};
//! use tablegen::FlatTable;
//!
//! let a = FlatTable {
//!     columns: vec![("kxx".into(), vec![1.0, 2.0])],
//!     status: vec!["ok".into(), "ok".into()],
//! };
//! let mut b = a.clone();
//! b.columns[0].1[1] = 2.1;
//! let report = compare(&a, &b, &Tolerances::default());
//! assert!(!report.is_match());
//! assert!(report.to_string().contains("kxx at row 1"));
//! ```

use std::collections::BTreeMap;
use std::fmt;
use std::str::FromStr;

use crate::table::FlatTable;

/// Columns that locate a point in a report, when the reference has them.
pub const POINT_COLUMNS: [&str; 7] = [
    "sommerfeld",
    "eccentricity",
    "freq_ratio",
    "supply_pressure",
    "gain_p",
    "gain_d",
    "gain_cross",
];

/// Most detail lines that [`CompareReport`]'s `Display` prints after the verdict.
pub const MAX_REPORT_LINES: usize = 20;

/// A relative and an absolute tolerance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tol {
    pub rtol: f64,
    pub atol: f64,
}

impl Tol {
    /// The largest difference allowed from reference value `reference`.
    pub fn allowed(&self, reference: f64) -> f64 {
        self.atol + self.rtol * reference.abs()
    }

    /// Whether `candidate` matches `reference` within this tolerance.
    pub fn matches(&self, reference: f64, candidate: f64) -> bool {
        if reference.is_nan() || candidate.is_nan() {
            return reference.is_nan() && candidate.is_nan();
        }
        if reference.is_infinite() || candidate.is_infinite() {
            return reference == candidate;
        }
        (reference - candidate).abs() <= self.allowed(reference)
    }
}

impl Default for Tol {
    /// `rtol = 1e-6`, `atol = 1e-9`.
    fn default() -> Self {
        Tol {
            rtol: 1e-6,
            atol: 1e-9,
        }
    }
}

impl fmt::Display for Tol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "rtol {:e}, atol {:e}", self.rtol, self.atol)
    }
}

/// A tolerance specification that could not be parsed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("invalid tolerance {spec:?}: {reason}")]
pub struct ToleranceError {
    pub spec: String,
    pub reason: String,
}

fn parse_tol_number(spec: &str, text: &str, what: &str) -> Result<f64, ToleranceError> {
    let v: f64 = text.trim().parse().map_err(|_| ToleranceError {
        spec: spec.to_string(),
        reason: format!("{what} {:?} is not a number", text.trim()),
    })?;
    if !(v >= 0.0 && v.is_finite()) {
        return Err(ToleranceError {
            spec: spec.to_string(),
            reason: format!("{what} must be finite and >= 0, got {v}"),
        });
    }
    Ok(v)
}

impl Tol {
    /// Parse `"RTOL"` (keeping `atol` from `base`) or `"RTOL:ATOL"`.
    pub fn parse_with_base(spec: &str, base: Tol) -> Result<Tol, ToleranceError> {
        match spec.split_once(':') {
            Some((r, a)) => Ok(Tol {
                rtol: parse_tol_number(spec, r, "rtol")?,
                atol: parse_tol_number(spec, a, "atol")?,
            }),
            None => Ok(Tol {
                rtol: parse_tol_number(spec, spec, "rtol")?,
                atol: base.atol,
            }),
        }
    }
}

impl FromStr for Tol {
    type Err = ToleranceError;

    /// `"RTOL"` (with the default `atol`, 1e-9) or `"RTOL:ATOL"`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Tol::parse_with_base(s, Tol::default())
    }
}

/// The tolerance of each column: a default and overrides by column name.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Tolerances {
    pub default: Tol,
    pub per_quantity: BTreeMap<String, Tol>,
}

impl Tolerances {
    /// The tolerance that applies to column `name`.
    pub fn get(&self, name: &str) -> Tol {
        self.per_quantity.get(name).copied().unwrap_or(self.default)
    }

    /// The names of the overrides that are a column of neither table (a typo would
    /// otherwise be a tolerance that applies to nothing).
    pub fn unknown_names(&self, a: &FlatTable, b: &FlatTable) -> Vec<String> {
        self.per_quantity
            .keys()
            .filter(|n| a.column(n).is_none() && b.column(n).is_none())
            .cloned()
            .collect()
    }

    /// Add an override given as `"NAME=RTOL"` or `"NAME=RTOL:ATOL"` (for example
    /// `"kxx=1e-3"` or `"kxx=1e-3:1e-6"`). Without an explicit `atol` the current default
    /// `atol` is used. Tolerances must be finite and non-negative.
    pub fn add_override(&mut self, spec: &str) -> Result<(), ToleranceError> {
        let (name, tol) = spec.split_once('=').ok_or_else(|| ToleranceError {
            spec: spec.to_string(),
            reason: "expected NAME=RTOL or NAME=RTOL:ATOL".to_string(),
        })?;
        let name = name.trim();
        if name.is_empty() {
            return Err(ToleranceError {
                spec: spec.to_string(),
                reason: "the column name is empty".to_string(),
            });
        }
        let tol = Tol::parse_with_base(tol, self.default).map_err(|e| ToleranceError {
            spec: spec.to_string(),
            reason: e.reason,
        })?;
        self.per_quantity.insert(name.to_string(), tol);
        Ok(())
    }
}

/// A value of the candidate that does not match the reference.
#[derive(Debug, Clone, PartialEq)]
pub struct ValueMismatch {
    pub column: String,
    /// Row index (0 = first data row).
    pub row: usize,
    /// The reference's [`POINT_COLUMNS`] values of this row (name, value), in the
    /// reference's column order.
    pub point: Vec<(String, f64)>,
    pub reference: f64,
    pub candidate: f64,
    /// `|reference - candidate|` (NaN when one side is NaN).
    pub abs_diff: f64,
    /// `abs_diff / |reference|` (infinite when the reference is 0).
    pub rel_diff: f64,
    /// The tolerance that was applied.
    pub tol: Tol,
    /// `abs_diff / tol.allowed(reference)`: how many times over the tolerance (infinite for
    /// NaN or infinity mismatches and for zero tolerance); the sort key of the report.
    pub excess: f64,
}

/// A row whose status differs.
#[derive(Debug, Clone, PartialEq)]
pub struct StatusMismatch {
    pub row: usize,
    pub point: Vec<(String, f64)>,
    pub reference: String,
    pub candidate: String,
}

/// The outcome of [`compare`]. Its `Display` is a report meant for people.
#[derive(Debug, Clone, PartialEq)]
pub struct CompareReport {
    pub reference_rows: usize,
    pub candidate_rows: usize,
    /// Columns of the reference that the candidate lacks (reference order).
    pub missing_in_candidate: Vec<String>,
    /// Columns of the candidate that the reference lacks (candidate order).
    pub missing_in_reference: Vec<String>,
    /// Number of values compared (0 when the row counts differ).
    pub values_compared: usize,
    /// Number of columns compared.
    pub columns_compared: usize,
    pub status_mismatches: Vec<StatusMismatch>,
    /// Sorted by [`ValueMismatch::excess`], largest first.
    pub value_mismatches: Vec<ValueMismatch>,
}

impl CompareReport {
    /// True when both tables have the same rows, columns and statuses and every value
    /// matches within tolerance.
    pub fn is_match(&self) -> bool {
        self.reference_rows == self.candidate_rows
            && self.missing_in_candidate.is_empty()
            && self.missing_in_reference.is_empty()
            && self.status_mismatches.is_empty()
            && self.value_mismatches.is_empty()
    }

    /// Columns with mismatches: (column, number of mismatches, worst mismatch), worst first.
    pub fn mismatches_by_column(&self) -> Vec<(&str, usize, &ValueMismatch)> {
        let mut out: Vec<(&str, usize, &ValueMismatch)> = Vec::new();
        // value_mismatches is sorted worst first, so the first seen per column is its worst.
        for m in &self.value_mismatches {
            match out.iter_mut().find(|(c, _, _)| *c == m.column) {
                Some(entry) => entry.1 += 1,
                None => out.push((m.column.as_str(), 1, m)),
            }
        }
        out
    }
}

/// The reference's point coordinates of `row`.
fn point_of(reference: &FlatTable, row: usize) -> Vec<(String, f64)> {
    reference
        .columns
        .iter()
        .filter(|(name, _)| POINT_COLUMNS.contains(&name.as_str()))
        .filter_map(|(name, values)| values.get(row).map(|&v| (name.clone(), v)))
        .collect()
}

/// Compare `candidate` with `reference` using `tol`.
///
/// Reports columns missing on either side and a differing row count; when the row counts
/// agree, also every status that differs and every value outside its column's tolerance.
pub fn compare(reference: &FlatTable, candidate: &FlatTable, tol: &Tolerances) -> CompareReport {
    let missing_in_candidate = reference
        .columns
        .iter()
        .filter(|(n, _)| candidate.column(n).is_none())
        .map(|(n, _)| n.clone())
        .collect();
    let missing_in_reference = candidate
        .columns
        .iter()
        .filter(|(n, _)| reference.column(n).is_none())
        .map(|(n, _)| n.clone())
        .collect();
    let mut report = CompareReport {
        reference_rows: reference.len(),
        candidate_rows: candidate.len(),
        missing_in_candidate,
        missing_in_reference,
        values_compared: 0,
        columns_compared: 0,
        status_mismatches: Vec::new(),
        value_mismatches: Vec::new(),
    };
    if reference.len() != candidate.len() {
        return report;
    }

    for (row, (a, b)) in reference.status.iter().zip(&candidate.status).enumerate() {
        if a != b {
            report.status_mismatches.push(StatusMismatch {
                row,
                point: point_of(reference, row),
                reference: a.clone(),
                candidate: b.clone(),
            });
        }
    }

    let n = reference.len();
    for (name, ref_values) in &reference.columns {
        let Some(cand_values) = candidate.column(name) else {
            continue;
        };
        report.columns_compared += 1;
        let t = tol.get(name);
        for (row, (&a, &b)) in ref_values.iter().zip(cand_values).take(n).enumerate() {
            report.values_compared += 1;
            if t.matches(a, b) {
                continue;
            }
            let abs_diff = (a - b).abs();
            let rel_diff = if abs_diff == 0.0 {
                0.0
            } else {
                abs_diff / a.abs()
            };
            let allowed = t.allowed(a);
            let excess = if abs_diff.is_finite() && allowed > 0.0 {
                abs_diff / allowed
            } else {
                f64::INFINITY
            };
            report.value_mismatches.push(ValueMismatch {
                column: name.clone(),
                row,
                point: point_of(reference, row),
                reference: a,
                candidate: b,
                abs_diff,
                rel_diff,
                tol: t,
                excess,
            });
        }
    }
    // Worst first; ties keep the reference column order and row order (stable sort).
    report
        .value_mismatches
        .sort_by(|x, y| y.excess.total_cmp(&x.excess));
    report
}

/// A number in its shortest round-trip form: `{}` (`1.24`, `1`, `NaN`, `inf`) for
/// magnitudes from 1e-4 to 1e15, `{:e}` (`1e-8`, `6.02e23`) beyond, so that reports stay
/// exact and short.
struct Num(f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if !self.0.is_finite() || a == 0.0 || (1e-4..1e15).contains(&a) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

/// `(sommerfeld=0.5, freq_ratio=1)`, or nothing when the point has no coordinates.
struct Point<'a>(&'a [(String, f64)]);

impl fmt::Display for Point<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.0.is_empty() {
            return Ok(());
        }
        f.write_str(" (")?;
        for (i, (name, v)) in self.0.iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            write!(f, "{name}={}", Num(*v))?;
        }
        f.write_str(")")
    }
}

impl fmt::Display for ValueMismatch {
    /// `kxx at row 3 (sommerfeld=0.5, freq_ratio=1): reference 1.234 candidate 1.24
    /// (rel 4.9e-3 > 1e-6)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} at row {}{}: reference {} candidate {} ",
            self.column,
            self.row,
            Point(&self.point),
            Num(self.reference),
            Num(self.candidate)
        )?;
        let (a, b) = (self.reference, self.candidate);
        if a.is_nan() || b.is_nan() {
            f.write_str("(NaN matches only NaN)")
        } else if a.is_infinite() || b.is_infinite() {
            f.write_str("(an infinite value matches only the same infinity)")
        } else if self.tol.rtol * a.abs() >= self.tol.atol && a != 0.0 {
            write!(f, "(rel {:.1e} > {:e})", self.rel_diff, self.tol.rtol)
        } else {
            write!(
                f,
                "(abs {:.1e} > {:.1e} = atol {:e} + rtol {:e} * |reference|)",
                self.abs_diff,
                self.tol.allowed(a),
                self.tol.atol,
                self.tol.rtol
            )
        }
    }
}

impl fmt::Display for StatusMismatch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "status at row {}{}: reference {:?} candidate {:?}",
            self.row,
            Point(&self.point),
            self.reference,
            self.candidate
        )
    }
}

fn plural(n: usize, one: &str, many: &str) -> String {
    if n == 1 {
        format!("{n} {one}")
    } else {
        format!("{n} {many}")
    }
}

impl fmt::Display for CompareReport {
    /// A one-line verdict, then at most [`MAX_REPORT_LINES`] lines: missing columns, the
    /// row counts, for each differing column its worst mismatch and count (worst column
    /// first), and the differing statuses.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let by_column = self.mismatches_by_column();
        if self.is_match() {
            return writeln!(
                f,
                "tables match: {} in {} and {} agree",
                plural(self.values_compared, "value", "values"),
                plural(self.columns_compared, "column", "columns"),
                plural(self.reference_rows, "status", "statuses"),
            );
        }

        let mut problems = Vec::new();
        if self.reference_rows != self.candidate_rows {
            problems.push(format!(
                "row counts differ ({} vs {})",
                self.reference_rows, self.candidate_rows
            ));
        }
        let missing = self.missing_in_candidate.len() + self.missing_in_reference.len();
        if missing > 0 {
            problems.push(format!(
                "{} missing on one side",
                plural(missing, "column", "columns")
            ));
        }
        if !self.value_mismatches.is_empty() {
            problems.push(format!(
                "{} of {} values out of tolerance in {}",
                self.value_mismatches.len(),
                self.values_compared,
                plural(by_column.len(), "column", "columns"),
            ));
        }
        if !self.status_mismatches.is_empty() {
            problems.push(plural(
                self.status_mismatches.len(),
                "status differs",
                "statuses differ",
            ));
        }
        writeln!(f, "tables differ: {}", problems.join("; "))?;

        let mut lines = Vec::new();
        if !self.missing_in_candidate.is_empty() {
            lines.push(format!(
                "columns missing in the candidate: {}",
                self.missing_in_candidate.join(", ")
            ));
        }
        if !self.missing_in_reference.is_empty() {
            lines.push(format!(
                "columns missing in the reference (only in the candidate): {}",
                self.missing_in_reference.join(", ")
            ));
        }
        if self.reference_rows != self.candidate_rows {
            lines.push(format!(
                "row count: reference {}, candidate {} (values and statuses not compared)",
                self.reference_rows, self.candidate_rows
            ));
        }
        for (column, count, worst) in &by_column {
            lines.push(format!(
                "{worst}; {} in {column}",
                plural(*count, "value differs", "values differ")
            ));
        }
        for s in &self.status_mismatches {
            lines.push(s.to_string());
        }

        let shown = if lines.len() > MAX_REPORT_LINES {
            MAX_REPORT_LINES - 1
        } else {
            lines.len()
        };
        for line in &lines[..shown] {
            writeln!(f, "  {line}")?;
        }
        if shown < lines.len() {
            writeln!(f, "  ... and {} more lines", lines.len() - shown)?;
        }
        Ok(())
    }
}
