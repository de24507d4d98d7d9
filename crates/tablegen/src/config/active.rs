//! `[active]`: active lubrication — servo valves feeding orifices on pads or the pads'
//! hydraulic chambers, their mode and linear range — attached to a family's pads
//! ([`on_pads`]; grooved and lobed bearings through their lands as locked pads,
//! [`on_lands`]), and the gain axes of `[sweep]` ([`gains`]).

use super::{common, ranges, rule, ConfigError, GainAxes, GainSet, RawConfig, Section};
use crate::family::Family;
use crate::number::num;
use bearing_geometry::active::{Mode, OrificeSite, ValveLine};
use bearing_geometry::{ActiveLubrication, Physical, TiltingPadBearing};
use serde::Deserialize;

/// Active lubrication (tilting pads): orifices, servo valves, mode.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawActive {
    mode: RawMode,
    /// What the valves feed: orifices on the pads (default) or the pads' hydraulic chambers.
    #[serde(default)]
    actuator: RawActuator,
    /// Chamber actuation: volume of each chamber with its line, and the oil's bulk modulus.
    chamber_volume_m3: Option<f64>,
    bulk_modulus_pa: Option<f64>,
    #[serde(default = "four")]
    cells_across_orifice: f64,
    /// The same orifice on every pad fed by a valve ...
    orifice: Option<RawOrifice>,
    /// ... or a list, each with its pad.
    orifices: Option<Vec<RawOrifice>>,
    valve: RawValve,
    valves: Vec<RawValveLine>,
    linear_range: Option<RawRange>,
}

fn half() -> f64 {
    0.5
}

fn four() -> f64 {
    4.0
}

#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Eq, Default)]
#[serde(rename_all = "kebab-case")]
enum RawActuator {
    #[default]
    Orifices,
    Chambers,
}

#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
enum RawMode {
    Passive,
    Hybrid,
    Active,
    SupplyLost,
    StuckAtNull,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawOrifice {
    pad: Option<i64>,
    #[serde(default = "half")]
    position: f64,
    #[serde(default)]
    zbar: f64,
    diameter_m: f64,
    length_m: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawValve {
    gain_m3_per_s_per_v: f64,
    natural_frequency_hz: f64,
    damping_ratio: f64,
    #[serde(default)]
    pressure_flow_m3_per_s_per_pa: f64,
    /// Leakage conductance of each metering edge of an under-lapped spool; 0: zero-lapped.
    #[serde(default)]
    leakage_m3_per_s_per_pa: f64,
    #[serde(default)]
    line_capacitance_m3_per_pa: f64,
    /// Feedback of the port (chamber) pressure difference, V/Pa.
    #[serde(default)]
    pressure_gain_v_per_pa: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawValveLine {
    axis_deg: f64,
    /// Direction of the sensed displacement (default: the valve's axis).
    sensor_axis_deg: Option<f64>,
    port_a_pad: i64,
    port_b_pad: i64,
    #[serde(default = "one")]
    gain_scale: f64,
}

fn one() -> f64 {
    1.0
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub(super) struct RawRange {
    #[serde(default = "thesis_voltage")]
    pub(super) max_voltage_v: f64,
    #[serde(default = "thesis_fraction")]
    pub(super) amplitude_fraction: f64,
}

fn thesis_voltage() -> f64 {
    servo::THESIS_MAX_VOLTAGE_V
}
fn thesis_fraction() -> f64 {
    servo::THESIS_AMPLITUDE_FRACTION
}

/// The documented ranges of the keys every valve has (`active.valve.*`): gain, natural
/// frequency, damping ratio, pressure-flow coefficient.
pub(super) fn check_valve_dynamics(
    gain_m3_per_s_per_v: f64,
    natural_frequency_hz: f64,
    damping_ratio: f64,
    pressure_flow_m3_per_s_per_pa: f64,
) -> Result<(), ConfigError> {
    for (key, x, bounds) in [
        (
            "gain-m3-per-s-per-v",
            gain_m3_per_s_per_v,
            ranges::VALVE_GAIN,
        ),
        (
            "natural-frequency-hz",
            natural_frequency_hz,
            ranges::VALVE_NATURAL_FREQUENCY_HZ,
        ),
        ("damping-ratio", damping_ratio, ranges::VALVE_DAMPING_RATIO),
        (
            "pressure-flow-m3-per-s-per-pa",
            pressure_flow_m3_per_s_per_pa,
            ranges::VALVE_CONDUCTANCE,
        ),
    ] {
        bounds.check(&format!("active.valve.{key}"), x)?;
    }
    Ok(())
}

/// The documented ranges of the valve's keys ([`ranges`]).
fn valve_ranges(v: &RawValve) -> Result<(), ConfigError> {
    check_valve_dynamics(
        v.gain_m3_per_s_per_v,
        v.natural_frequency_hz,
        v.damping_ratio,
        v.pressure_flow_m3_per_s_per_pa,
    )?;
    for (key, x, bounds) in [
        (
            "leakage-m3-per-s-per-pa",
            v.leakage_m3_per_s_per_pa,
            ranges::VALVE_CONDUCTANCE,
        ),
        (
            "line-capacitance-m3-per-pa",
            v.line_capacitance_m3_per_pa,
            ranges::VALVE_CONDUCTANCE,
        ),
        (
            "pressure-gain-v-per-pa",
            v.pressure_gain_v_per_pa,
            ranges::PRESSURE_GAIN,
        ),
    ] {
        bounds.check(&format!("active.valve.{key}"), x)?;
    }
    Ok(())
}

/// The mode, the valve and the supply pressures (the first sets the valve's static state).
struct Valve {
    mode: Mode,
    valve: servo::ServoValve,
    supply: Vec<f64>,
    chambers: bool,
    no_supply: bool,
}

fn valve_of(a: &RawActive, sweep: &common::RawSweep) -> Result<Valve, ConfigError> {
    let mode = match a.mode {
        RawMode::Passive => Mode::Passive,
        RawMode::Hybrid => Mode::Hybrid,
        RawMode::Active => Mode::Active,
        RawMode::SupplyLost => Mode::SupplyLost,
        RawMode::StuckAtNull => Mode::StuckAtNull,
    };
    if !(a.cells_across_orifice >= 1.0 && a.cells_across_orifice <= 20.0) {
        return Err(rule(
            "active.cells-across-orifice",
            format!("must be in [1, 20], got {}", num(a.cells_across_orifice)),
        ));
    }
    let v = &a.valve;
    valve_ranges(v)?;
    let under_lapped = v.leakage_m3_per_s_per_pa > 0.0;
    let chambers = a.actuator == RawActuator::Chambers;
    if chambers && sweep.supply_pressure_pa.is_some() {
        return Err(rule(
            "sweep.supply-pressure-pa",
            "has no effect with actuator = \"chambers\": the static chamber pressure is the pivot's pressure-pa (the valve's leakage enters its admittance only)",
        ));
    }
    // Without injection from the supply (passive: orifices closed; supply lost) the supply
    // pressure changes nothing either.
    let no_supply = matches!(mode, Mode::Passive | Mode::SupplyLost);
    if no_supply && !chambers && sweep.supply_pressure_pa.is_some() {
        return Err(rule(
            "sweep.supply-pressure-pa",
            format!(
                "has no effect in mode {:?} (no injection from the supply)",
                a.mode
            ),
        ));
    }
    let supply = match (&sweep.supply_pressure_pa, under_lapped) {
        // Chambers, passive, supply lost: the supply pressure does not enter (a placeholder).
        (None, true) if chambers || no_supply => vec![1.0],
        (Some(list), true) => {
            common::axis("sweep.supply-pressure-pa", list, common::Range::Positive)?
        }
        (None, true) => {
            return Err(rule(
                "sweep.supply-pressure-pa",
                "an under-lapped valve (active.valve.leakage-m3-per-s-per-pa > 0) needs the supply pressure(s)",
            ))
        }
        (Some(_), false) => {
            return Err(rule(
                "sweep.supply-pressure-pa",
                "a zero-lapped valve (no leakage) has no static supply; set active.valve.leakage-m3-per-s-per-pa",
            ))
        }
        (None, false) => Vec::new(),
    };
    let lap = if under_lapped {
        servo::Lap::UnderLapped {
            leakage_m3_per_s_per_pa: v.leakage_m3_per_s_per_pa,
            supply_pressure_pa: supply[0],
        }
    } else {
        servo::Lap::ZeroLapped
    };
    let valve = servo::ServoValve::new(
        v.gain_m3_per_s_per_v,
        2.0 * std::f64::consts::PI * v.natural_frequency_hz,
        v.damping_ratio,
        v.pressure_flow_m3_per_s_per_pa,
        lap,
    )
    .map_err(|e| rule("active.valve", e.to_string()))?;
    if matches!(mode, Mode::Hybrid | Mode::StuckAtNull) && !under_lapped {
        return Err(rule(
            "active.mode",
            "hybrid injection needs an under-lapped valve (active.valve.leakage-m3-per-s-per-pa > 0)",
        ));
    }
    Ok(Valve {
        mode,
        valve,
        supply,
        chambers,
        no_supply,
    })
}

/// The valve lines: axes, ports on pads, gain scales, line capacitance.
fn valve_lines(a: &RawActive, v: &Valve, n_pads: usize) -> Result<Vec<ValveLine>, ConfigError> {
    let (valve, chambers, mode) = (v.valve, v.chambers, v.mode);
    let v = &a.valve;
    let pad = |k: i64, key: &str| -> Result<usize, ConfigError> {
        if k < 1 || k as usize > n_pads {
            return Err(rule(
                key,
                format!("pad numbers run from 1 to {n_pads}, got {k}"),
            ));
        }
        Ok((k - 1) as usize)
    };
    if a.valves.is_empty() {
        return Err(rule("active.valves", "must list at least one valve"));
    }
    let chamber_cap = match (chambers, a.chamber_volume_m3, a.bulk_modulus_pa) {
        (true, Some(v), Some(b)) => {
            ranges::CHAMBER_VOLUME_M3.check("active.chamber-volume-m3", v)?;
            ranges::BULK_MODULUS_PA.check("active.bulk-modulus-pa", b)?;
            v / b
        }
        (true, _, _) => {
            return Err(rule(
                "active.chamber-volume-m3",
                "chamber actuation needs chamber-volume-m3 and bulk-modulus-pa",
            ))
        }
        (false, None, None) => 0.0,
        (false, _, _) => {
            return Err(rule(
                "active.chamber-volume-m3",
                "chamber-volume-m3 and bulk-modulus-pa only with actuator = \"chambers\"",
            ))
        }
    };
    if mode != Mode::Active && v.pressure_gain_v_per_pa != 0.0 {
        return Err(rule(
            "active.valve.pressure-gain-v-per-pa",
            "a non-zero gain needs active.mode = \"active\"",
        ));
    }
    let mut lines = Vec::new();
    for (k, l) in a.valves.iter().enumerate() {
        let key = format!("active.valves[{k}]");
        if !l.axis_deg.is_finite() || !l.gain_scale.is_finite() {
            return Err(rule(&key, "axis-deg and gain-scale must be finite"));
        }
        if !l.sensor_axis_deg.unwrap_or(0.0).is_finite() {
            return Err(rule(&format!("{key}.sensor-axis-deg"), "must be finite"));
        }
        lines.push(ValveLine {
            valve,
            axis_deg: l.axis_deg,
            sensor_axis_deg: l.sensor_axis_deg,
            pad_a: pad(l.port_a_pad, &format!("{key}.port-a-pad"))?,
            pad_b: pad(l.port_b_pad, &format!("{key}.port-b-pad"))?,
            line_capacitance_m3_per_pa: v.line_capacitance_m3_per_pa + chamber_cap,
            gain_scale: l.gain_scale,
            pressure_gain_v_per_pa: v.pressure_gain_v_per_pa * l.gain_scale,
        });
    }
    let mut fed = vec![None; n_pads];
    for (k, l) in lines.iter().enumerate() {
        if l.pad_a == l.pad_b {
            return Err(rule(
                &format!("active.valves[{k}].port-b-pad"),
                format!("must differ from port-a-pad (pad {})", l.pad_a + 1),
            ));
        }
        for (port, pad) in [("port-a-pad", l.pad_a), ("port-b-pad", l.pad_b)] {
            if let Some(other) = &fed[pad] {
                return Err(rule(
                    &format!("active.valves[{k}].{port}"),
                    format!("pad {} is already fed by {other}", pad + 1),
                ));
            }
            fed[pad] = Some(format!("active.valves[{k}].{port}"));
        }
    }
    Ok(lines)
}

/// The orifices: one per pad fed by a valve, or a list; each must lie on its pad.
fn orifices_of(
    a: &RawActive,
    lines: &[ValveLine],
    n_pads: usize,
    arc_deg: f64,
    ph: &Physical,
    grid_symmetric: bool,
) -> Result<Vec<OrificeSite>, ConfigError> {
    let chambers = a.actuator == RawActuator::Chambers;
    let pad = |k: i64, key: &str| -> Result<usize, ConfigError> {
        if k < 1 || k as usize > n_pads {
            return Err(rule(
                key,
                format!("pad numbers run from 1 to {n_pads}, got {k}"),
            ));
        }
        Ok((k - 1) as usize)
    };
    let site = |o: &RawOrifice, pad: usize| OrificeSite {
        pad,
        position: o.position,
        zbar: o.zbar,
        diameter_m: o.diameter_m,
        length_m: o.length_m,
    };
    let orifices: Vec<OrificeSite> = match (&a.orifice, &a.orifices) {
        (Some(_), _) | (_, Some(_)) if chambers => {
            return Err(rule(
                "active.orifice",
                "actuator = \"chambers\" has no orifices",
            ))
        }
        (None, None) if chambers => Vec::new(),
        (Some(_), Some(_)) => {
            return Err(rule(
                "active.orifices",
                "give orifice or orifices, not both",
            ))
        }
        (Some(o), None) => {
            if o.pad.is_some() {
                return Err(rule(
                    "active.orifice.pad",
                    "the single orifice goes on every pad fed by a valve; use orifices = [...] to place them per pad",
                ));
            }
            let mut fed: Vec<usize> = lines.iter().flat_map(|l| [l.pad_a, l.pad_b]).collect();
            fed.sort_unstable();
            fed.dedup();
            fed.into_iter().map(|p| site(o, p)).collect()
        }
        (None, Some(list)) => list
            .iter()
            .enumerate()
            .map(|(k, o)| {
                let key = format!("active.orifices[{k}].pad");
                let p = o
                    .pad
                    .ok_or_else(|| rule(&key, "each orifice of the list needs its pad"))?;
                Ok(site(o, pad(p, &key)?))
            })
            .collect::<Result<_, ConfigError>>()?,
        (None, None) => {
            return Err(rule(
                "active.orifice",
                "give orifice = { ... } or orifices = [...]",
            ))
        }
    };
    for (k, o) in orifices.iter().enumerate() {
        check_orifice(k, o, arc_deg, ph, grid_symmetric)?;
    }
    Ok(orifices)
}

/// One orifice must lie on its pad, inside the arc and the length, and (on a half grid) on
/// the mid-plane.
fn check_orifice(
    k: usize,
    o: &OrificeSite,
    arc_deg: f64,
    ph: &Physical,
    grid_symmetric: bool,
) -> Result<(), ConfigError> {
    let key = format!("active.orifices[{k}]");
    if !(o.position > 0.0 && o.position < 1.0) {
        return Err(rule(
            &format!("{key}.position"),
            format!("must be in (0, 1) of the arc, got {}", num(o.position)),
        ));
    }
    if !(o.zbar.abs() < 1.0) {
        return Err(rule(
            &format!("{key}.zbar"),
            format!("must be in (-1, 1), got {}", num(o.zbar)),
        ));
    }
    if !(o.diameter_m > 0.0)
        || !(o.length_m > 0.0)
        || !o.diameter_m.is_finite()
        || !o.length_m.is_finite()
    {
        return Err(rule(&key, "diameter-m and length-m must be positive"));
    }
    ranges::ORIFICE_DIAMETER_M.check(&format!("{key}.diameter-m"), o.diameter_m)?;
    if !(o.diameter_m < 0.5 * ph.length_m) {
        return Err(rule(
            &format!("{key}.diameter-m"),
            "must be well below the bearing length",
        ));
    }
    if grid_symmetric && o.zbar != 0.0 {
        return Err(rule(
            &format!("{key}.zbar"),
            "an orifice off the mid-plane has no mirror image: set solver.grid.mid-plane-symmetry = false (or place it on the mid-plane, zbar = 0)",
        ));
    }
    // The whole orifice lies on its pad: inside the arc and the bearing's length.
    let half_arc = 0.5 * o.diameter_m / ph.radius_m / arc_deg.to_radians();
    if !(o.position - half_arc > 0.0 && o.position + half_arc < 1.0) {
        return Err(rule(
            &format!("{key}.position"),
            format!(
                "the orifice (diameter {} m) must lie on the pad: its edge reaches past the arc",
                num(o.diameter_m)
            ),
        ));
    }
    if !(o.zbar.abs() + o.diameter_m / ph.length_m < 1.0) {
        return Err(rule(
            &format!("{key}.zbar"),
            format!(
                "the orifice (diameter {} m) must lie on the pad: its edge reaches past the bearing's end",
                o.diameter_m
            ),
        ));
    }
    Ok(())
}

/// The `[active]` section: orifices, valves and mode, and the supply-pressure axis.
fn active_of(
    a: &RawActive,
    sweep: &common::RawSweep,
    n_pads: usize,
    arc_deg: f64,
    ph: &Physical,
    grid_symmetric: bool,
) -> Result<(ActiveLubrication, Vec<f64>), ConfigError> {
    let v = valve_of(a, sweep)?;
    let lines = valve_lines(a, &v, n_pads)?;
    let orifices = orifices_of(a, &lines, n_pads, arc_deg, ph, grid_symmetric)?;
    let Valve {
        mode,
        supply,
        chambers,
        no_supply,
        ..
    } = v;
    if let Some(r) = &a.linear_range {
        if !(r.max_voltage_v > 0.0) || !r.max_voltage_v.is_finite() {
            return Err(rule(
                "active.linear-range.max-voltage-v",
                format!("must be positive and finite, got {}", num(r.max_voltage_v)),
            ));
        }
        if !(r.amplitude_fraction > 0.0 && r.amplitude_fraction <= 1.0) {
            return Err(rule(
                "active.linear-range.amplitude-fraction",
                format!("must be in (0, 1], got {}", num(r.amplitude_fraction)),
            ));
        }
    }
    let range = match &a.linear_range {
        Some(r) => servo::LinearRange::from_clearance(
            r.max_voltage_v,
            r.amplitude_fraction,
            ph.clearance_m,
        ),
        None => servo::LinearRange::thesis(ph.clearance_m),
    }
    .map_err(|e| rule("active.linear-range", e.to_string()))?;
    for (key, list) in [
        ("sweep.gain-p", &sweep.gain_p),
        ("sweep.gain-d", &sweep.gain_d),
    ] {
        if let Some(l) = list {
            common::axis(key, l, common::Range::Finite)?;
            if mode != Mode::Active && l.iter().any(|&g| g != 0.0) {
                return Err(rule(key, "non-zero gains need active.mode = \"active\""));
            }
        }
    }
    let lub = ActiveLubrication {
        orifices,
        valves: lines,
        mode,
        cells_across: a.cells_across_orifice,
        range,
        chambers,
    };
    lub.validate(n_pads)
        .map_err(|e| rule("active", e.to_string()))?;
    // No supply axis where the supply changes nothing (the valve keeps its placeholder).
    let supply = if chambers || no_supply {
        Vec::new()
    } else {
        supply
    };
    Ok((lub, supply))
}

fn needs_operating() -> ConfigError {
    rule(
        "operating",
        "active lubrication needs [operating] diameter-m, clearance-m, viscosity-pa-s, speed-rpm",
    )
}

/// Attach `[active]` to a bearing's pads; returns the supply-pressure axis.
pub fn on_pads(
    s: &Section,
    a: &RawActive,
    bearing: &mut TiltingPadBearing,
    arc_deg: f64,
) -> Result<Vec<f64>, ConfigError> {
    let has_speed =
        s.operating.is_some_and(|o| o.speed_rpm.is_some()) || s.raw.sweep.speed_rpm.is_some();
    let ph = match (bearing.physical, has_speed) {
        (Some(ph), true) => ph,
        (None, true) => s
            .operating
            .map(|o| o.physical(o.speed_rpm.or_else(|| s.first_speed())))
            .ok_or_else(needs_operating)?,
        _ => return Err(needs_operating()),
    };
    bearing.physical = Some(ph);
    let (lub, supply) = active_of(
        a,
        &s.raw.sweep,
        bearing.pads.len(),
        arc_deg,
        &ph,
        s.raw.solver.grid.mid_plane_symmetry,
    )?;
    bearing.active = Some(if super::operating::turns_y_to_x(s.operating) {
        mirror(lub)
    } else {
        lub
    });
    Ok(supply)
}

/// The mirror image y -> -y of the actuation on mirrored pads (each pad, valve and orifice
/// keeps its number): valve and sensor axes at `a` go to `-a` (a displacement's projection
/// on an axis is unchanged, so port A stays on the positive side), an orifice at the
/// fraction `p` of its pad's arc from the leading edge goes to `1 - p`.
fn mirror(mut lub: ActiveLubrication) -> ActiveLubrication {
    for v in &mut lub.valves {
        v.axis_deg = -v.axis_deg;
        v.sensor_axis_deg = v.sensor_axis_deg.map(|a| -a);
    }
    for o in &mut lub.orifices {
        o.position = 1.0 - o.position;
    }
    lub
}

impl RawActive {
    /// Whether the valves feed the pads' hydraulic chambers (not orifices).
    pub fn feeds_chambers(&self) -> bool {
        self.actuator == RawActuator::Chambers
    }
}

/// Without `[active]`: no supply or gain axis.
pub fn no_gain_axes(raw: &RawConfig) -> Result<(), ConfigError> {
    let s = &raw.sweep;
    for (key, present) in [
        ("sweep.supply-pressure-pa", s.supply_pressure_pa.is_some()),
        ("sweep.gain-p", s.gain_p.is_some()),
        ("sweep.gain-d", s.gain_d.is_some()),
        ("sweep.gain-cross", s.gain_cross.is_some()),
        ("sweep.gain-pressure", s.gain_pressure.is_some()),
        ("sweep.gain-sets", s.gain_sets.is_some()),
    ] {
        if present {
            return Err(rule(key, "only with an [active] section"));
        }
    }
    Ok(())
}

/// The gain axes of `[sweep]`, checked against the family's actuation.
pub fn gains(raw: &RawConfig, family: &dyn Family) -> Result<GainAxes, ConfigError> {
    if raw.active.is_some() && raw.sweep.gain_cross.is_some() {
        return Err(rule(
            "sweep.gain-cross",
            "only with the active pockets of a multirecess bearing",
        ));
    }
    let (gain_p, gain_d, gain_pressure) = match &raw.active {
        Some(_) if raw.sweep.gain_sets.is_some() => {
            for (key, present) in [
                ("sweep.gain-p", raw.sweep.gain_p.is_some()),
                ("sweep.gain-d", raw.sweep.gain_d.is_some()),
            ] {
                if present {
                    return Err(rule(key, "give gain-p and gain-d or gain-sets, not both"));
                }
            }
            (
                Vec::new(),
                Vec::new(),
                raw.sweep.gain_pressure.clone().unwrap_or_default(),
            )
        }
        Some(_) => (
            raw.sweep.gain_p.clone().unwrap_or_else(|| vec![0.0]),
            raw.sweep.gain_d.clone().unwrap_or_else(|| vec![0.0]),
            raw.sweep.gain_pressure.clone().unwrap_or_default(),
        ),
        None => (Vec::new(), Vec::new(), Vec::new()),
    };
    if let Some(g) = &raw.sweep.gain_pressure {
        common::axis("sweep.gain-pressure", g, common::Range::Finite)?;
        ranges::PRESSURE_GAIN.check_all("sweep.gain-pressure", g)?;
        // As the P and D gains: a feedback gain acts only in active mode.
        let active_mode = family.active().is_some_and(|a| a.mode == Mode::Active);
        if !active_mode && g.iter().any(|&x| x != 0.0) {
            return Err(rule(
                "sweep.gain-pressure",
                "non-zero gains need active.mode = \"active\"",
            ));
        }
    }
    let gain_sets = match (&raw.sweep.gain_sets, family.active()) {
        (None, _) => Vec::new(),
        (Some(_), _) if raw.active.is_none() => {
            return Err(rule("sweep.gain-sets", "only with an [active] section"))
        }
        (Some(sets), Some(lub)) => {
            let nv = lub.valves.len();
            if sets.is_empty() {
                return Err(rule("sweep.gain-sets", "must list at least one set"));
            }
            let mut out: Vec<GainSet> = Vec::new();
            for (k, g) in sets.iter().enumerate() {
                let key = format!("sweep.gain-sets[{k}]");
                if g.name.is_empty() || out.iter().any(|o| o.name == g.name) {
                    return Err(rule(
                        &format!("{key}.name"),
                        "names must be non-empty and distinct",
                    ));
                }
                let d = g.gain_d.clone().unwrap_or_else(|| vec![0.0; nv]);
                for (sub, list) in [("gain-p", &g.gain_p), ("gain-d", &d)] {
                    if list.len() != nv {
                        return Err(rule(
                            &format!("{key}.{sub}"),
                            format!("needs one value per valve ({nv}), got {}", list.len()),
                        ));
                    }
                    if list.iter().any(|x| !x.is_finite()) {
                        return Err(rule(&format!("{key}.{sub}"), "values must be finite"));
                    }
                }
                if lub.mode != bearing_geometry::Mode::Active
                    && g.gain_p.iter().chain(&d).any(|&x| x != 0.0)
                {
                    return Err(rule(&key, "non-zero gains need active.mode = \"active\""));
                }
                out.push(GainSet {
                    name: g.name.clone(),
                    per_valve: g
                        .gain_p
                        .iter()
                        .zip(&d)
                        .map(|(&p, &dd)| bearing_geometry::Gains {
                            p_v_per_m: p,
                            d_v_s_per_m: dd,
                        })
                        .collect(),
                });
            }
            out
        }
        (Some(_), _) => return Err(rule("sweep.gain-sets", "only with an [active] section")),
    };
    Ok(GainAxes {
        gain_p,
        gain_d,
        gain_pressure,
        gain_sets,
        gain_cross: Vec::new(),
    })
}
