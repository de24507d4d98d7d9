//! `[active]` of a multirecess bearing (active pockets, thesis figure 2.2.6 and 4.1.2):
//! zero-lapped servo valves on opposed recess pairs, each controlling the journal along x
//! or y, and the gain axes `sweep.gain-p`, `gain-d`, `gain-cross` (k_g). The pad-oriented
//! `[active]` of tilting pads is [`super::active`]; a multirecess config's `[active]` is set
//! aside before that one is read ([`split`]).
//!
//! ```toml
//! [active]
//! valve = { gain-m3-per-s-per-v = 4.0e-5, natural-frequency-hz = 400.0, damping-ratio = 0.7 }
//! valves = [
//!     { axis = "x", port-a-recess = 1, port-b-recess = 3 },
//!     { axis = "y", port-a-recess = 2, port-b-recess = 4 },
//! ]
//! linear-range = { max-voltage-v = 0.25, amplitude-fraction = 0.3 }   # optional
//! ```

use super::active::{check_valve_dynamics, RawRange};
use super::common::{self, Range};
use super::{rule, ConfigError, GainAxes, Section};
use crate::number::num;
use bearing_geometry::multirecess::active::{ActivePockets, PocketValve};
use bearing_geometry::multirecess::MultirecessBearing;
use serde::Deserialize;

/// Active pockets of a multirecess bearing, validated.
#[derive(Debug, Clone, PartialEq)]
pub struct RecessPockets {
    pub pockets: ActivePockets,
    /// The axis each valve controls (in the order of `pockets.valves`).
    pub axes: Vec<servo::Axis>,
    /// The valves' linear range (the saturation flag and the gain held at its limit).
    pub range: servo::LinearRange,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawPockets {
    valve: RawValve,
    valves: Vec<RawLine>,
    linear_range: Option<RawRange>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawValve {
    gain_m3_per_s_per_v: f64,
    natural_frequency_hz: f64,
    damping_ratio: f64,
    #[serde(default)]
    pressure_flow_m3_per_s_per_pa: f64,
}

#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
enum RawAxis {
    X,
    Y,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawLine {
    axis: RawAxis,
    port_a_recess: i64,
    port_b_recess: i64,
}

/// A config whose `bearing.type` is `"multirecess"` and that has an `[active]` table: the
/// config without it, and the table. `None` otherwise (or if the text is not TOML: the
/// ordinary parse reports it).
pub fn split(text: &str) -> Option<(toml::Table, toml::Table)> {
    let mut table: toml::Table = toml::from_str(text).ok()?;
    let kind = table.get("bearing")?.get("type")?.as_str()?;
    if kind != "multirecess" {
        return None;
    }
    match table.remove("active")? {
        toml::Value::Table(active) => Some((table, active)),
        other => {
            // Not a table: put it back for the ordinary parse to report.
            table.insert("active".into(), other);
            None
        }
    }
}

/// Read the active pockets of a multirecess bearing (None without `[active]`).
pub fn read(
    s: &Section,
    bearing: &MultirecessBearing,
    clearance_m: f64,
) -> Result<Option<RecessPockets>, ConfigError> {
    let Some(table) = &s.raw.active_pockets else {
        return Ok(None);
    };
    let raw: RawPockets = toml::Value::Table(table.clone())
        .try_into()
        .map_err(|e: toml::de::Error| ConfigError::Parse(format!("[active]: {}", e.message())))?;
    running_only(s)?;
    let valve = valve_of(&raw.valve)?;
    let (valves, axes) = lines_of(&raw.valves, bearing)?;
    let range = range_of(raw.linear_range.as_ref(), clearance_m)?;
    Ok(Some(RecessPockets {
        pockets: ActivePockets { valve, valves },
        axes,
        range,
    }))
}

/// Active pockets need a running journal, positive frequencies and the rotation x to y.
fn running_only(s: &Section) -> Result<(), ConfigError> {
    if super::operating::at_rest(s.raw) {
        return Err(rule(
            "active",
            "active pockets need a running journal (operating.speed-rpm > 0): the table at rest has no frequency rows",
        ));
    }
    if super::operating::turns_y_to_x(s.operating) {
        return Err(rule(
            "operating.rotation",
            "active pockets are tabulated for rotation = \"x-to-y\" only (the sign of k_g is defined for that sense)",
        ));
    }
    let sw = &s.raw.sweep;
    for (key, list) in [
        ("sweep.frequency-ratio", &sw.frequency_ratio),
        ("sweep.frequency-hz", &sw.frequency_hz),
    ] {
        if list.as_ref().is_some_and(|l| l.iter().any(|&f| !(f > 0.0))) {
            return Err(rule(
                key,
                "must be positive with active pockets (the valve's damping is defined at a frequency)",
            ));
        }
    }
    Ok(())
}

fn valve_of(v: &RawValve) -> Result<servo::ServoValve, ConfigError> {
    check_valve_dynamics(
        v.gain_m3_per_s_per_v,
        v.natural_frequency_hz,
        v.damping_ratio,
        v.pressure_flow_m3_per_s_per_pa,
    )?;
    servo::ServoValve::new(
        v.gain_m3_per_s_per_v,
        2.0 * std::f64::consts::PI * v.natural_frequency_hz,
        v.damping_ratio,
        v.pressure_flow_m3_per_s_per_pa,
        servo::Lap::ZeroLapped,
    )
    .map_err(|e| rule("active.valve", e.to_string()))
}

/// The valves: each on two distinct recesses not fed by another valve, port A on the
/// positive side of its axis and port B on the negative side, one valve per axis.
fn lines_of(
    lines: &[RawLine],
    b: &MultirecessBearing,
) -> Result<(Vec<PocketValve>, Vec<servo::Axis>), ConfigError> {
    let n = b.recess_count;
    if lines.is_empty() || lines.len() > 2 {
        return Err(rule("active.valves", "give one or two valves (axes x, y)"));
    }
    let mut fed = vec![false; n];
    let (mut valves, mut axes) = (Vec::new(), Vec::new());
    for (k, l) in lines.iter().enumerate() {
        let key = format!("active.valves[{k}]");
        let axis = match l.axis {
            RawAxis::X => servo::Axis::X,
            RawAxis::Y => servo::Axis::Y,
        };
        if axes.contains(&axis) {
            return Err(rule(&format!("{key}.axis"), "one valve per axis"));
        }
        let mut ports = [0usize; 2];
        for (i, (port, r, side)) in [
            ("port-a-recess", l.port_a_recess, 1.0),
            ("port-b-recess", l.port_b_recess, -1.0),
        ]
        .into_iter()
        .enumerate()
        {
            let pk = format!("{key}.{port}");
            if r < 1 || r as usize > n {
                return Err(rule(&pk, format!("recesses run from 1 to {n}, got {r}")));
            }
            let r = (r - 1) as usize;
            if fed[r] {
                return Err(rule(
                    &pk,
                    format!("recess {} is fed by another port", r + 1),
                ));
            }
            fed[r] = true;
            let c = b.first_center + 2.0 * std::f64::consts::PI * r as f64 / n as f64;
            let along = match axis {
                servo::Axis::X => c.cos(),
                servo::Axis::Y => c.sin(),
            };
            if !(side * along > 1e-9) {
                return Err(rule(
                    &pk,
                    format!(
                        "recess {} (centred at {} deg) must lie on the {} side of the valve's axis",
                        r + 1,
                        num(c.to_degrees()),
                        if side > 0.0 { "positive" } else { "negative" }
                    ),
                ));
            }
            ports[i] = r;
        }
        valves.push(PocketValve {
            port_a: ports[0],
            port_b: ports[1],
        });
        axes.push(axis);
    }
    Ok((valves, axes))
}

fn range_of(r: Option<&RawRange>, clearance_m: f64) -> Result<servo::LinearRange, ConfigError> {
    let key = "active.linear-range";
    match r {
        Some(r) => {
            if !(r.max_voltage_v > 0.0) || !r.max_voltage_v.is_finite() {
                return Err(rule(
                    &format!("{key}.max-voltage-v"),
                    format!("must be positive and finite, got {}", num(r.max_voltage_v)),
                ));
            }
            if !(r.amplitude_fraction > 0.0 && r.amplitude_fraction <= 1.0) {
                return Err(rule(
                    &format!("{key}.amplitude-fraction"),
                    format!("must be in (0, 1], got {}", num(r.amplitude_fraction)),
                ));
            }
            servo::LinearRange::from_clearance(r.max_voltage_v, r.amplitude_fraction, clearance_m)
        }
        None => servo::LinearRange::thesis(clearance_m),
    }
    .map_err(|e| rule(key, e.to_string()))
}

/// The gain axes of active pockets: `sweep.gain-p` (V/m), `gain-d` (V s/m) applied to every
/// valve (default 0), and `gain-cross` (k_g, no axis without it: uncoupled).
pub fn gains(sweep: &common::RawSweep) -> Result<GainAxes, ConfigError> {
    for (key, present) in [
        ("sweep.gain-pressure", sweep.gain_pressure.is_some()),
        ("sweep.gain-sets", sweep.gain_sets.is_some()),
    ] {
        if present {
            return Err(rule(
                key,
                "not read by the active pockets of a multirecess bearing (gain-p, gain-d, gain-cross)",
            ));
        }
    }
    let mut out = GainAxes::default();
    for (key, list, target) in [
        ("sweep.gain-p", &sweep.gain_p, &mut out.gain_p),
        ("sweep.gain-d", &sweep.gain_d, &mut out.gain_d),
        ("sweep.gain-cross", &sweep.gain_cross, &mut out.gain_cross),
    ] {
        if let Some(l) = list {
            common::axis(key, l, Range::Finite)?;
            *target = l.clone();
        }
    }
    for v in [&mut out.gain_p, &mut out.gain_d] {
        if v.is_empty() {
            *v = vec![0.0];
        }
    }
    Ok(out)
}
