//! [`ross_bearing_speed_load`]: the ROSS export of a table over physical operating points,
//! whose first axes are `speed_rpm` and `load_n` and whose root attributes record the
//! bearing (D, L, C, mu: [`crate::assemble::PHYSICAL_ATTRIBUTES`]).
//!
//! No physical option is needed: the speeds default to the `speed_rpm` axis values, the
//! load is the single `load_n` value or the one asked for (interpolated between the axis
//! values), and D, L, C and mu come from the attributes (values given anyway are checked
//! against them, [`PhysicalBearing::check_recorded`]). The coefficients are the table's
//! dimensional columns (`kxx_n_per_m` .., `cxx_n_s_per_m` ..), interpolated at each
//! (speed, load, frequency) point, in ROSS's frame.

use super::export::{frequency_axis, valid_tag};
use super::{
    rad_per_s, to_ross_frame, ExportOptions, PhysicalBearing, RossBearing, RossError, DAMPING,
    FREQ_RATIO, RECORDED_BEARING, STIFFNESS,
};
use crate::interp::{GridTable, Location};
use crate::table::Table;
use std::f64::consts::PI;

/// The running-speed axis of a table over physical operating points.
pub const SPEED_AXIS: &str = "speed_rpm";
/// The load axis of a table over physical operating points.
pub const LOAD_AXIS: &str = "load_n";
/// The excitation-frequency axis (Hz) of a table swept over `frequency-hz`.
pub const FREQUENCY_HZ: &str = "frequency_hz";

/// Whether `table` is over physical operating points (has `speed_rpm` and `load_n` axes).
pub fn is_speed_load(table: &GridTable) -> bool {
    table.axis(SPEED_AXIS).is_some() && table.axis(LOAD_AXIS).is_some()
}

/// What to export from a speed x load table.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SpeedLoadRequest {
    /// Speeds (rpm, any order, no repeats); empty: the table's `speed_rpm` values.
    pub speeds_rpm: Vec<f64>,
    /// The static load (N); required when the `load_n` axis has several values.
    pub load_n: Option<f64>,
    /// D, L, C, mu (the order of [`RECORDED_BEARING`]) given anyway: each is checked
    /// against the table's root attribute.
    pub given: [Option<f64>; 4],
}

/// The bearing a speed x load table records, at load `load_n`, with the values of `given`
/// where set (D, L, C, mu; checked against the recorded ones by the caller).
pub fn recorded_bearing(
    table: &Table,
    load_n: f64,
    given: &[Option<f64>; 4],
) -> Result<PhysicalBearing, RossError> {
    let mut v = [0.0; 4];
    for (i, (attribute, option, _, _)) in RECORDED_BEARING.iter().enumerate() {
        let recorded = table
            .attribute(attribute)
            .and_then(|t| t.trim().parse::<f64>().ok());
        v[i] = match (given[i], recorded) {
            (Some(g), _) => g,
            (None, Some(r)) => r,
            (None, None) => {
                return Err(RossError::Request(format!(
                    "the table does not record its {attribute} (root attribute): give {option}"
                )))
            }
        };
    }
    PhysicalBearing::new(v[0], v[1], v[2], v[3], load_n)
}

/// The load of a request: the one given, or the single value of the `load_n` axis.
pub fn request_load(table: &GridTable, load_n: Option<f64>) -> Result<f64, RossError> {
    let loads = table
        .axis(LOAD_AXIS)
        .map(|a| a.values.clone())
        .unwrap_or_default();
    match (load_n, loads.as_slice()) {
        (Some(w), _) => Ok(w),
        (None, [w]) => Ok(*w),
        (None, _) => Err(RossError::Request(format!(
            "the table is over the loads {} N (axis load_n): give the load, --load-n W \
             (interpolated between them)",
            loads
                .iter()
                .map(|w| format!("{w}"))
                .collect::<Vec<_>>()
                .join(", ")
        ))),
    }
}

/// How the frequency axis of the table is read: `(frequencies rad/s, fixed freq_ratio,
/// frequency_hz axis)`.
type FrequencyPlan = (Option<Vec<f64>>, Option<f64>, bool);

/// The frequencies of the export: as [`ExportOptions::frequencies_rad_s`] for a
/// `freq_ratio` axis; for a `frequency_hz` axis with several values its values (rad/s) by
/// default, `--at freq_ratio=R` the frequency `R` times each speed.
fn frequency_plan(
    table: &GridTable,
    opts: &ExportOptions,
    omegas: &[f64],
) -> Result<FrequencyPlan, RossError> {
    let Some(hz) = table.axis(FREQUENCY_HZ).map(|a| a.values.clone()) else {
        let ratios = table.axis(FREQ_RATIO).map(|a| a.values.clone());
        let (f, r) = frequency_axis(&ratios, opts, omegas)?;
        return Ok((f, r, false));
    };
    let ratio: Vec<f64> = opts
        .at
        .iter()
        .filter(|(n, _)| n == FREQ_RATIO)
        .map(|(_, v)| *v)
        .collect();
    if ratio.len() > 1 {
        return Err(RossError::BadSpeeds("freq_ratio is given twice".into()));
    }
    match (&opts.frequencies_rad_s, ratio.first()) {
        (Some(_), Some(_)) => Err(RossError::BadSpeeds(
            "give the frequencies or a freq_ratio, not both".into(),
        )),
        (Some(f), None) => {
            let mut f = f.clone();
            if let Some(v) = f.iter().find(|v| !(**v >= 0.0) || !v.is_finite()) {
                return Err(RossError::BadSpeeds(format!(
                    "frequencies must be finite and >= 0, got {v} rad/s"
                )));
            }
            f.sort_by(f64::total_cmp);
            if f.is_empty() || f.windows(2).any(|w| w[0] == w[1]) {
                return Err(RossError::BadSpeeds(
                    "frequencies must be distinct (ROSS needs a strictly increasing axis)".into(),
                ));
            }
            Ok((Some(f), None, true))
        }
        (None, Some(&r)) => Ok((None, Some(r), true)),
        (None, None) if hz.len() > 1 => {
            Ok((Some(hz.iter().map(|h| 2.0 * PI * h).collect()), None, true))
        }
        (None, None) => Ok((None, None, true)),
    }
}

/// The sorted speeds of a request (the `speed_rpm` values by default). Speed 0 (the
/// journal at rest: a hydrostatic bearing) is allowed only for a table over
/// `frequency_hz`, whose rows at rest carry physical coefficients at their excitation
/// frequency; a `freq_ratio` has no frequency at rest.
fn request_speeds(table: &GridTable, req: &SpeedLoadRequest) -> Result<Vec<f64>, RossError> {
    let mut speeds = if req.speeds_rpm.is_empty() {
        table
            .axis(SPEED_AXIS)
            .map(|a| a.values.clone())
            .unwrap_or_default()
    } else {
        req.speeds_rpm.clone()
    };
    let at_rest_allowed = table.axis(FREQUENCY_HZ).is_some();
    if let Some(v) = speeds.iter().find(|v| !(**v >= 0.0) || !v.is_finite()) {
        return Err(RossError::BadSpeeds(format!(
            "speeds must be finite and >= 0, got {v} rpm"
        )));
    }
    if !at_rest_allowed && speeds.contains(&0.0) {
        return Err(RossError::BadSpeeds(
            "speed 0 rpm: this table's excitation axis is freq_ratio (excitation / running \
             speed), which has no value at rest; give positive speeds (--speed-rpm), or sweep \
             the config over sweep.frequency-hz"
                .into(),
        ));
    }
    speeds.sort_by(f64::total_cmp);
    if let Some(w) = speeds.windows(2).find(|w| w[0] == w[1]) {
        return Err(RossError::BadSpeeds(format!(
            "speed {} rpm is given twice (ROSS needs strictly increasing speeds)",
            w[0]
        )));
    }
    Ok(speeds)
}

/// One coefficient at `loc`: the dimensional column `dimensional` where the table has
/// it, else the dimensionless `name` converted for `bearing` at `rpm`; finite.
fn coefficient(
    table: &GridTable,
    loc: &Location,
    (name, dimensional): (&str, &str),
    bearing: &PhysicalBearing,
    rpm: f64,
) -> Result<f64, RossError> {
    let v = if table.quantity(dimensional).is_some() {
        table.eval(dimensional, loc)?
    } else {
        let v = table.eval(name, loc)?;
        bearing
            .dimensional(name, v, rpm)
            .map_or(f64::NAN, |(v, _)| v)
    };
    if !v.is_finite() {
        let failed = table.failed_nodes(loc);
        let why = if failed.is_empty() {
            String::new()
        } else {
            format!(": the table failed next to it ({})", failed.join("; "))
        };
        return Err(RossError::NotFinite {
            quantity: dimensional.to_string(),
            value: v,
            rpm,
            sommerfeld: bearing.sommerfeld(rpm),
            why,
        });
    }
    Ok(v)
}

/// Evaluate a speed x load table ([`is_speed_load`]) at the speeds and load of `req` and
/// the frequencies of `opts`; the bearing (recorded D, L, C, mu and the load) comes back
/// with the export. `opts.at` gives the family's further axes; `speed_rpm` and `load_n`
/// are set by `req` only.
pub fn ross_bearing_speed_load(
    table: &GridTable,
    req: &SpeedLoadRequest,
    opts: &ExportOptions,
) -> Result<(RossBearing, PhysicalBearing), RossError> {
    if !valid_tag(&opts.tag) {
        return Err(RossError::BadTag(opts.tag.clone()));
    }
    if let Some((n, _)) = opts
        .at
        .iter()
        .find(|(n, _)| n == SPEED_AXIS || n == LOAD_AXIS)
    {
        return Err(RossError::Request(format!(
            "{n} is set by the speeds and the load (--speed-rpm, --load-n), not by --at"
        )));
    }
    let load = request_load(table, req.load_n)?;
    let bearing = recorded_bearing(table.table(), load, &req.given)?;
    let speeds = request_speeds(table, req)?;
    bearing.check_recorded(table.table(), &speeds)?;
    bearing.check_table(table)?;
    let omegas: Vec<f64> = speeds.iter().map(|&r| rad_per_s(r)).collect();
    let (frequencies, fixed_ratio, hz) = frequency_plan(table, opts, &omegas)?;
    let at = super::export::fixed_at(opts);
    let n_f = frequencies.as_ref().map_or(1, Vec::len);
    let (mut stiffness, mut damping) = super::export::zero_grids(speeds.len(), n_f)?;
    for (si, (&rpm, &omega)) in speeds.iter().zip(&omegas).enumerate() {
        for fi in 0..n_f {
            let mut point: Vec<(&str, f64)> = vec![(SPEED_AXIS, rpm), (LOAD_AXIS, load)];
            let frequency = frequencies.as_ref().map(|f| f[fi]);
            match (frequency, fixed_ratio, hz) {
                (Some(f), _, true) => point.push((FREQUENCY_HZ, f / (2.0 * PI))),
                (Some(f), _, false) => point.push((FREQ_RATIO, f / omega)),
                (None, Some(r), true) => point.push((FREQUENCY_HZ, r * rpm / 60.0)),
                (None, Some(r), false) => point.push((FREQ_RATIO, r)),
                (None, None, _) => {}
            }
            point.extend(at.iter().copied());
            let loc = table.locate(&point, &opts.interp)?;
            let mut k = [[0.0; 2]; 2];
            let mut c = [[0.0; 2]; 2];
            for i in 0..2 {
                for j in 0..2 {
                    let (kn, cn) = (STIFFNESS[i][j], DAMPING[i][j]);
                    let kd = format!("{kn}_n_per_m");
                    let cd = format!("{cn}_n_s_per_m");
                    k[i][j] = coefficient(table, &loc, (kn, &kd), &bearing, rpm)?;
                    c[i][j] = coefficient(table, &loc, (cn, &cd), &bearing, rpm)?;
                }
            }
            let (k, c) = (to_ross_frame(k), to_ross_frame(c));
            for i in 0..2 {
                for j in 0..2 {
                    stiffness[i][j][si][fi] = k[i][j];
                    damping[i][j][si][fi] = c[i][j];
                }
            }
        }
    }
    let several = |name: &str| table.axis(name).is_some_and(|a| a.values.len() > 1);
    let export = RossBearing {
        tag: opts.tag.clone(),
        node: opts.node,
        sommerfeld: speeds.iter().map(|&r| bearing.sommerfeld(r)).collect(),
        speed_rad_s: omegas,
        speed_rpm: speeds,
        frequency_rad_s: frequencies,
        freq_ratio: fixed_ratio.filter(|_| several(FREQ_RATIO) || several(FREQUENCY_HZ)),
        stiffness,
        damping,
    };
    Ok((export, bearing))
}
