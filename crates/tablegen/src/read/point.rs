//! `interp`: a table's quantities at one point, in dimensionless and, for a physical
//! bearing, physical units.

use serde::Serialize;

use super::json::ordered;
use super::open::{reread_over, source_name, ReadError};
use crate::interp::{
    GridTable, InterpError, Location, Method, Options, ECCENTRICITY, EXACT_AXES, SOMMERFELD,
};
use crate::ross::{
    self, units_hint, PhysicalBearing, RossError, FREQUENCY_HZ, FREQ_RATIO, LOAD_AXIS, SPEED_AXIS,
};

/// What to read from a table.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Query {
    /// Coordinates `NAME = VALUE`; an axis with one value may be omitted, and with a
    /// physical bearing the Sommerfeld number follows from it (no `sommerfeld` here).
    pub at: Vec<(String, f64)>,
    /// Quantities to read; empty: the table's CSV columns (all with `all_quantities`).
    pub quantities: Vec<String>,
    pub all_quantities: bool,
    pub options: Options,
    /// A physical bearing and its running speed (rpm).
    pub bearing: Option<(PhysicalBearing, f64)>,
}

/// A value and its unit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Valued {
    pub value: f64,
    pub unit: String,
}

/// The physical bearing of an [`Answer`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BearingAnswer {
    pub diameter_m: f64,
    pub length_m: f64,
    pub clearance_m: f64,
    pub viscosity_pa_s: f64,
    pub load_n: f64,
    pub speed_rpm: f64,
    pub speed_rad_s: f64,
    pub sommerfeld: f64,
}

/// The answer of [`interpolate`]; serialized (with [`super::json::to_line`]) it is the
/// JSON that `interp --format json` prints.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Answer {
    /// Where the table came from (the path given).
    pub table: String,
    /// `HDF5`, `CSV` or `memory`.
    pub format: String,
    pub name: String,
    /// The coordinate used on every axis, in axis order.
    #[serde(serialize_with = "ordered")]
    pub point: Vec<(String, f64)>,
    pub method: String,
    pub bearing: Option<BearingAnswer>,
    /// Every quantity read, in dimensionless form (as the table holds it).
    #[serde(serialize_with = "ordered")]
    pub dimensionless: Vec<(String, Valued)>,
    /// The quantities that have a physical form ([`PhysicalBearing::dimensional`]).
    #[serde(serialize_with = "ordered")]
    pub physical: Vec<(String, Valued)>,
    /// The failed table points whose values reach the point.
    pub failed_nodes: Vec<String>,
    /// Remarks on how the point was read (one line each).
    pub notes: Vec<String>,
    /// Whether the point is a node of the table on every axis.
    #[serde(skip)]
    pub is_node: bool,
}

impl Answer {
    /// The physical value of quantity `name`, if it has one.
    pub fn physical(&self, name: &str) -> Option<&Valued> {
        self.physical
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v)
    }
}

/// The interpolation method in words, naming the axes of `axes` it applies to: linear in
/// ln S along `sommerfeld`, linear or monotone cubic along each other axis of several
/// values (an axis of one value is not interpolated).
pub fn method_text(axes: &[(&str, usize)], method: Method) -> String {
    let along = |names: &[&str]| match names {
        [] => String::new(),
        [one] => one.to_string(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    };
    let others: Vec<&str> = axes
        .iter()
        .filter(|(n, len)| *n != SOMMERFELD && *len > 1 && !EXACT_AXES.contains(n))
        .map(|(n, _)| *n)
        .collect();
    let exact: Vec<&str> = axes
        .iter()
        .filter(|(n, len)| *len > 1 && EXACT_AXES.contains(n))
        .map(|(n, _)| *n)
        .collect();
    let mut parts = Vec::new();
    if axes.iter().any(|(n, len)| *n == SOMMERFELD && *len > 1) {
        parts.push("linear in ln S along sommerfeld".to_string());
    }
    if !others.is_empty() {
        let how = match method {
            Method::MonotoneCubic => "monotone cubic (PCHIP)",
            Method::Linear => "linear",
        };
        parts.push(format!("{how} along {}", along(&others)));
    }
    if !exact.is_empty() {
        parts.push(format!("none along {} (its values only)", along(&exact)));
    }
    if parts.is_empty() {
        "none (every axis has one value)".to_string()
    } else {
        parts.join("; ")
    }
}

/// Set the coordinates that a physical bearing gives on a table over `speed_rpm` x
/// `load_n`: its speed and load on those axes (D, L, C and mu checked against the recorded
/// ones), and synchronous whirl where the frequency axis spans it and none is given.
fn speed_load_point(
    table: &GridTable,
    b: &PhysicalBearing,
    rpm: f64,
    at: &mut Vec<(String, f64)>,
    notes: &mut Vec<String>,
) -> Result<(), ReadError> {
    if let Some((n, _)) = at.iter().find(|(n, _)| n == SPEED_AXIS || n == LOAD_AXIS) {
        return Err(ReadError::Request(format!(
            "--at {n} and the physical options (--speed-rpm, --load-n) both set {n}: give one"
        )));
    }
    b.check_recorded(table.table(), &[rpm])?;
    b.check_table(table)?;
    at.insert(0, (LOAD_AXIS.to_string(), b.load_n));
    at.insert(0, (SPEED_AXIS.to_string(), rpm));
    let synchronous = [(FREQ_RATIO, 1.0), (FREQUENCY_HZ, rpm / 60.0)];
    for (axis, value) in synchronous {
        let Some(v) = table.axis(axis).map(|a| a.values.as_slice()) else {
            continue;
        };
        let spans = v.len() > 1 && v[0] <= value && value <= v[v.len() - 1];
        let given = at.iter().any(|(n, _)| n == FREQ_RATIO || n == FREQUENCY_HZ);
        if spans && !given {
            at.push((axis.to_string(), value));
            notes.push(format!(
                "{axis} = {value} (synchronous whirl) by default for a physical bearing; give \
                 --at {axis}=VALUE for another excitation frequency"
            ));
        }
    }
    Ok(())
}

/// Set the coordinates that a physical bearing gives: the Sommerfeld number of its speed,
/// and synchronous whirl (`freq_ratio = 1`) where the table has several frequency ratios
/// around 1 and none is given. Checks the bearing against what the table records.
fn physical_point(
    table: &GridTable,
    b: &PhysicalBearing,
    rpm: f64,
    at: &mut Vec<(String, f64)>,
    notes: &mut Vec<String>,
) -> Result<(), ReadError> {
    if !(rpm > 0.0) || !rpm.is_finite() {
        return Err(ReadError::Request(format!(
            "--speed-rpm must be positive and finite, got {rpm}"
        )));
    }
    if ross::is_speed_load(table) {
        return speed_load_point(table, b, rpm, at, notes);
    }
    if at.iter().any(|(n, _)| n == SOMMERFELD) {
        return Err(ReadError::Request(
            "--at sommerfeld and a physical bearing both set the Sommerfeld number: give one"
                .into(),
        ));
    }
    b.check_recorded(table.table(), &[rpm])?;
    if !b.check_table(table)? {
        notes.push(format!(
            "the table does not record its L/D: check that it is for L/D = {}",
            b.length_to_diameter()
        ));
    }
    at.insert(0, (SOMMERFELD.to_string(), b.sommerfeld(rpm)));
    let ratios = table.axis(FREQ_RATIO).map(|a| a.values.as_slice());
    if let Some(r) = ratios.filter(|r| r.len() > 1) {
        let around_one = r[0] <= 1.0 && 1.0 <= r[r.len() - 1];
        if around_one && !at.iter().any(|(n, _)| n == FREQ_RATIO) {
            at.push((FREQ_RATIO.to_string(), 1.0));
            notes.push(
                "freq_ratio = 1 (synchronous whirl) by default for a physical bearing; give \
                 --at freq_ratio=R for another excitation frequency"
                    .to_string(),
            );
        }
    }
    Ok(())
}

/// Locate the point; a Sommerfeld number outside the table of a physical bearing is
/// reported as its speed.
fn locate(table: &GridTable, at: &[(String, f64)], q: &Query) -> Result<Location, ReadError> {
    let point: Vec<(&str, f64)> = at.iter().map(|(n, v)| (n.as_str(), *v)).collect();
    match (table.locate(&point, &q.options), &q.bearing) {
        (Ok(loc), _) => Ok(loc),
        (Err(InterpError::OutsideAxis { axis, value, .. }), Some((b, rpm)))
            if axis == SOMMERFELD =>
        {
            let s = table
                .axis(SOMMERFELD)
                .map(|a| a.values.clone())
                .unwrap_or_default();
            let (min, max) = (s[0], s[s.len() - 1]);
            Err(RossError::SpeedOutside {
                rpm: *rpm,
                sommerfeld: value,
                min,
                max,
                rpm_min: b.speed_rpm_at(min),
                rpm_max: b.speed_rpm_at(max),
                hint: units_hint(value, (min, max), b.speed_rpm_at(max)),
            }
            .into())
        }
        (Err(e), _) => Err(e.into()),
    }
}

/// Read `q` from `table` (`source`: where it came from, for the answer).
pub fn interpolate(mut table: GridTable, source: &str, q: &Query) -> Result<Answer, ReadError> {
    let mut notes = Vec::new();
    let mut at = q.at.clone();
    if let Some((b, rpm)) = &q.bearing {
        physical_point(&table, b, *rpm, &mut at, &mut notes)?;
    }
    // A coordinate that is a quantity of the table (sommerfeld of an eccentricity table,
    // or the reverse) reads the table over it.
    for name in [SOMMERFELD, ECCENTRICITY] {
        if at.iter().any(|(n, _)| n == name)
            && table.axis(name).is_none()
            && table.quantity(name).is_some()
        {
            table = reread_over(&table, name)?;
            notes.push(format!(
                "{name} is a quantity of this table: read over its values at the table's points"
            ));
        }
    }
    let loc = locate(&table, &at, q)?;
    let names: Vec<String> = if q.quantities.is_empty() {
        let t = table.table();
        // The headline quantities are the CSV columns (the HDF5 file may hold more).
        let in_csv = |n: &str| t.csv_columns.is_empty() || t.csv_columns.iter().any(|c| c == n);
        t.quantities
            .iter()
            .filter(|x| q.all_quantities || in_csv(&x.name))
            .map(|x| x.name.clone())
            .collect()
    } else {
        q.quantities.iter().map(|x| x.trim().to_string()).collect()
    };
    let mut dimensionless = Vec::with_capacity(names.len());
    let mut physical = Vec::new();
    for name in &names {
        let value = table.eval(name, &loc)?;
        let unit = table
            .quantity(name)
            .map(|x| x.unit.clone())
            .unwrap_or_default();
        if let Some((b, rpm)) = &q.bearing {
            if let Some((v, u)) = b.dimensional(name, value, *rpm) {
                let unit = u.to_string();
                physical.push((name.clone(), Valued { value: v, unit }));
            }
        }
        dimensionless.push((name.clone(), Valued { value, unit }));
    }
    let axes: Vec<(&str, usize)> = table
        .table()
        .axes
        .iter()
        .map(|a| (a.name.as_str(), a.values.len()))
        .collect();
    let bearing = q.bearing.as_ref().map(|(b, rpm)| BearingAnswer {
        diameter_m: b.diameter_m,
        length_m: b.length_m,
        clearance_m: b.clearance_m,
        viscosity_pa_s: b.viscosity_pa_s,
        load_n: b.load_n,
        speed_rpm: *rpm,
        speed_rad_s: ross::rad_per_s(*rpm),
        sommerfeld: b.sommerfeld(*rpm),
    });
    Ok(Answer {
        table: source.to_string(),
        format: source_name(table.source()).to_string(),
        name: table.table().name.clone(),
        point: loc.coordinates().to_vec(),
        method: method_text(&axes, q.options.method),
        bearing,
        dimensionless,
        physical,
        failed_nodes: table.failed_nodes(&loc),
        notes,
        is_node: loc.is_node(),
    })
}
