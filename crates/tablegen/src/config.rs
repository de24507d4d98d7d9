//! The TOML config: raw structs that mirror the file (kebab-case keys, unknown keys are
//! errors), validated into a [`Plan`] that the sweep runs.
//!
//! ```
//! let text = r#"
//! [bearing]
//! type = "plain"
//! length-to-diameter = 1.0
//! [sweep]
//! eccentricity = [0.2, 0.6]
//! [solver]
//! grid = { circumferential = 36, axial = 11 }
//! [output]
//! name = "doc"
//! "#;
//! let plan = tablegen::config::parse(text).unwrap();
//! assert_eq!(plan.points.values().len(), 2);
//! ```

use bearing_geometry::{
    ActiveLubrication, GridSpec, JournalBearing, NewtonOptions, Pad, Physical, Pivot,
    TiltingPadBearing,
};
use reynolds_core::Cavitation;
use serde::Deserialize;

/// A config that cannot be used: the key (dotted path) and the rule it breaks.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ConfigError {
    /// The file is not valid TOML or does not match the schema (unknown key, wrong type).
    #[error("{0}")]
    Parse(String),
    /// A key holds a value outside its rule.
    #[error("{key}: {rule}")]
    Rule { key: String, rule: String },
}

fn rule(key: &str, rule: impl Into<String>) -> ConfigError {
    ConfigError::Rule {
        key: key.to_string(),
        rule: rule.into(),
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawConfig {
    bearing: RawBearing,
    operating: Option<RawOperating>,
    active: Option<RawActive>,
    sweep: RawSweep,
    #[serde(default)]
    solver: RawSolver,
    output: RawOutput,
}

#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
enum BearingType {
    Plain,
    Lobed,
    TiltingPad,
    Multirecess,
    ThrustPad,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawBearing {
    #[serde(rename = "type")]
    kind: BearingType,
    length_to_diameter: f64,
    grooves: Option<RawGrooves>,
    partial_arc: Option<RawPartialArc>,
    lobes: Option<RawLobes>,
    #[serde(default)]
    inlet: RawInlet,
    pads: Option<RawPads>,
    pivot: Option<RawPivot>,
    #[serde(default)]
    pad_mass_kg: f64,
    /// About the pad's centre of mass; the parallel-axis term to the pivot is added.
    #[serde(default)]
    pad_inertia_kg_m2: f64,
    #[serde(default)]
    lock_tilt: bool,
    /// Per-pad properties that differ from the common ones.
    pad_overrides: Option<Vec<RawPadOverride>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawPadOverride {
    /// Pad number, from 1.
    pad: i64,
    preload: Option<f64>,
    pivot: Option<RawPivot>,
    mass_kg: Option<f64>,
    inertia_kg_m2: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawPads {
    count: i64,
    arc_deg: f64,
    #[serde(default = "half")]
    offset: f64,
    #[serde(default)]
    preload: f64,
    load: Option<RawPadLoad>,
    first_pivot_deg: Option<f64>,
}

#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
enum RawPadLoad {
    OnPad,
    BetweenPads,
}

#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    rename_all = "kebab-case",
    rename_all_fields = "kebab-case",
    tag = "type"
)]
enum RawPivot {
    Rigid,
    Flexible {
        stiffness_n_per_m: f64,
        #[serde(default)]
        damping_n_s_per_m: f64,
    },
    Chamber {
        membrane_stiffness_n_per_m: f64,
        area_m2: f64,
        #[serde(default)]
        pressure_pa: f64,
        /// Pads (numbered from 1) whose chambers are pressurized; default all.
        pressurized_pads: Option<Vec<i64>>,
    },
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawOperating {
    diameter_m: f64,
    clearance_m: f64,
    #[serde(default)]
    pad_thickness_m: f64,
    viscosity_pa_s: f64,
    speed_rpm: f64,
}

/// Where an ungrooved plain 360-degree film starts.
#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Eq, Default)]
#[serde(rename_all = "kebab-case")]
enum RawInlet {
    /// No inlet: a periodic 360-degree film.
    #[default]
    None,
    /// The film starts at ambient pressure at the section of largest film (Raimondi & Boyd).
    MaxFilm,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawGrooves {
    count: i64,
    width_deg: f64,
    first_center_deg: f64,
    /// Dimensionless groove pressure p C^2 / (mu Omega R^2).
    #[serde(default)]
    pressure: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawPartialArc {
    center_deg: f64,
    arc_deg: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawLobes {
    preload: f64,
    #[serde(default = "half")]
    offset: f64,
}

fn half() -> f64 {
    0.5
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawSweep {
    eccentricity: Option<Vec<f64>>,
    sommerfeld: Option<Vec<f64>>,
    frequency_ratio: Option<Vec<f64>>,
    chamber_pressure_pa: Option<Vec<f64>>,
    supply_pressure_pa: Option<Vec<f64>>,
    gain_p: Option<Vec<f64>>,
    gain_d: Option<Vec<f64>>,
    gain_pressure: Option<Vec<f64>>,
    gain_sets: Option<Vec<RawGainSet>>,
}

/// A named set of gains, one value per valve.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawGainSet {
    name: String,
    gain_p: Vec<f64>,
    #[serde(default)]
    gain_d: Option<Vec<f64>>,
}

/// Active lubrication (tilting pads): orifices, servo valves, mode.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawActive {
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
struct RawRange {
    #[serde(default = "thesis_voltage")]
    max_voltage_v: f64,
    #[serde(default = "thesis_fraction")]
    amplitude_fraction: f64,
}

fn thesis_voltage() -> f64 {
    servo::THESIS_MAX_VOLTAGE_V
}
fn thesis_fraction() -> f64 {
    servo::THESIS_AMPLITUDE_FRACTION
}

#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
enum RawCavitation {
    Gumbel,
    Reynolds,
    Jfo,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawSolver {
    #[serde(default = "default_cavitation")]
    cavitation: RawCavitation,
    #[serde(default)]
    grid: RawGrid,
    max_iterations: Option<i64>,
    tolerance: Option<f64>,
}

fn default_cavitation() -> RawCavitation {
    RawCavitation::Reynolds
}

impl Default for RawSolver {
    fn default() -> Self {
        RawSolver {
            cavitation: RawCavitation::Reynolds,
            grid: RawGrid::default(),
            max_iterations: None,
            tolerance: None,
        }
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawGrid {
    #[serde(default = "default_circ")]
    circumferential: i64,
    #[serde(default = "default_axial")]
    axial: i64,
    #[serde(default)]
    circumferential_clustering: f64,
    #[serde(default)]
    axial_clustering: f64,
    #[serde(default = "yes")]
    mid_plane_symmetry: bool,
}

fn yes() -> bool {
    true
}

fn default_circ() -> i64 {
    DEFAULT_GRID.0 as i64
}
fn default_axial() -> i64 {
    DEFAULT_GRID.1 as i64
}

impl Default for RawGrid {
    fn default() -> Self {
        RawGrid {
            circumferential: default_circ(),
            axial: default_axial(),
            circumferential_clustering: 0.0,
            axial_clustering: 0.0,
            mid_plane_symmetry: true,
        }
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawOutput {
    name: String,
}

/// Default nodes per land (circumferential, axial).
pub const DEFAULT_GRID: (usize, usize) = (40, 20);
/// Fewest circumferential nodes per land (or over 360 degrees).
pub const MIN_CIRCUMFERENTIAL: usize = 8;
/// Fewest axial nodes.
pub const MIN_AXIAL: usize = 5;
/// Most nodes of one domain (keeps a mistyped grid from exhausting memory).
pub const MAX_NODES: usize = 4_000_000;

/// How the table's equilibrium points are prescribed.
#[derive(Debug, Clone, PartialEq)]
pub enum PointAxis {
    /// Eccentricity ratios, load along x (Raimondi-Boyd, Someya).
    Eccentricity(Vec<f64>),
    /// Sommerfeld numbers (equilibrium for the load).
    Sommerfeld(Vec<f64>),
}

impl Plan {
    /// Number of equilibrium points: the point axis times the chamber-pressure axis.
    pub fn n_equilibrium_points(&self) -> usize {
        let n = self.points.values().len();
        match &self.bearing {
            BearingKind::TiltingPad {
                chamber_pressure_pa,
                supply_pressure_pa,
                ..
            } => n * chamber_pressure_pa.len().max(1) * supply_pressure_pa.len().max(1),
            _ => n,
        }
    }

    /// Number of table rows per equilibrium point: frequencies x gains.
    pub fn n_algebra_points(&self) -> usize {
        let gains = if self.gain_sets.is_empty() {
            self.gain_p.len().max(1) * self.gain_d.len().max(1)
        } else {
            self.gain_sets.len()
        };
        self.frequency_ratio.len() * gains * self.gain_pressure.len().max(1)
    }
}

impl PointAxis {
    /// The axis values.
    pub fn values(&self) -> &[f64] {
        match self {
            PointAxis::Eccentricity(v) | PointAxis::Sommerfeld(v) => v,
        }
    }
}

/// The bearing of a plan.
#[derive(Debug, Clone)]
#[allow(clippy::large_enum_variant)]
pub enum BearingKind {
    /// A fixed-geometry journal bearing.
    Fixed(JournalBearing),
    /// A tilting-pad journal bearing; with chamber-supported pads, the static chamber
    /// pressures (Pa) form a table axis (empty: the pressure of the pivot table).
    TiltingPad {
        bearing: TiltingPadBearing,
        chamber_pressure_pa: Vec<f64>,
        /// Which pads' chambers the chamber-pressure axis pressurizes.
        pressurized: Vec<bool>,
        /// Supply pressures of the valves (Pa), a table axis (empty: no axis).
        supply_pressure_pa: Vec<f64>,
    },
}

impl BearingKind {
    /// L/D of the bearing.
    pub fn length_to_diameter(&self) -> f64 {
        match self {
            BearingKind::Fixed(b) => b.length_to_diameter,
            BearingKind::TiltingPad { bearing, .. } => bearing.length_to_diameter,
        }
    }
}

/// A named gain set: proportional (V/m) and derivative (V s/m) gains per valve.
#[derive(Debug, Clone, PartialEq)]
pub struct GainSet {
    pub name: String,
    pub per_valve: Vec<bearing_geometry::Gains>,
}

/// A validated sweep: everything the solver needs, in the solver's types.
#[derive(Debug, Clone)]
pub struct Plan {
    /// Output name (`<name>.h5`, `<name>.csv`).
    pub name: String,
    pub bearing: BearingKind,
    /// Human-readable description of the bearing type for the table's attributes.
    pub bearing_type: String,
    pub grid: GridSpec,
    pub cavitation: Cavitation,
    pub newton: NewtonOptions,
    /// The equilibrium points.
    pub points: PointAxis,
    /// Excitation / running speed.
    pub frequency_ratio: Vec<f64>,
    /// Controller gains (active lubrication): proportional (V/m) and derivative (V s/m)
    /// axes; empty without active lubrication.
    pub gain_p: Vec<f64>,
    pub gain_d: Vec<f64>,
    /// Pressure-feedback gains (V/Pa), an axis before the other gains; empty: the config's
    /// `active.valve.pressure-gain-v-per-pa`, no axis.
    pub gain_pressure: Vec<f64>,
    /// Named gain sets (per valve), in place of the `gain_p` and `gain_d` axes (which are then
    /// empty): the axis `gain_set` indexes them.
    pub gain_sets: Vec<GainSet>,
    /// The config text the plan came from (stored in the tables).
    pub config_text: String,
}

fn fixed(
    b: Result<JournalBearing, bearing_geometry::GeometryError>,
) -> Result<BearingKind, bearing_geometry::GeometryError> {
    b.map(BearingKind::Fixed)
}

/// The `[operating]` section as a physical bearing (None without it).
fn physical_of(raw: &RawConfig, ld: f64) -> Result<Option<Physical>, ConfigError> {
    Ok(match &raw.operating {
        Some(o) => {
            for (key, v) in [
                ("operating.diameter-m", o.diameter_m),
                ("operating.clearance-m", o.clearance_m),
                ("operating.viscosity-pa-s", o.viscosity_pa_s),
                ("operating.speed-rpm", o.speed_rpm),
            ] {
                if !(v > 0.0) || !v.is_finite() {
                    return Err(rule(key, format!("must be positive and finite, got {v}")));
                }
            }
            if !(o.pad_thickness_m >= 0.0) || !o.pad_thickness_m.is_finite() {
                return Err(rule("operating.pad-thickness-m", "must be finite and >= 0"));
            }
            if !(o.clearance_m < 0.1 * o.diameter_m) {
                return Err(rule(
                    "operating.clearance-m",
                    "must be well below the diameter",
                ));
            }
            Some(Physical {
                radius_m: 0.5 * o.diameter_m,
                length_m: ld * o.diameter_m,
                clearance_m: o.clearance_m,
                pad_thickness_m: o.pad_thickness_m,
                viscosity_pa_s: o.viscosity_pa_s,
                speed_rad_s: o.speed_rpm * std::f64::consts::PI / 30.0,
            })
        }
        None => None,
    })
}

/// The tilting-pad part of a config.
fn tilting_pad(raw: &RawConfig, ld: f64) -> Result<(BearingKind, String), ConfigError> {
    let b = &raw.bearing;
    for (key, present) in [
        ("bearing.grooves", b.grooves.is_some()),
        ("bearing.partial-arc", b.partial_arc.is_some()),
        ("bearing.lobes", b.lobes.is_some()),
    ] {
        if present {
            return Err(rule(key, "not for type = \"tilting-pad\""));
        }
    }
    let p = b.pads.as_ref().ok_or_else(|| {
        rule(
            "bearing.pads",
            "a tilting-pad bearing needs pads = { count, arc-deg, ... }",
        )
    })?;
    if p.count < 1 || p.count > 16 {
        return Err(rule(
            "bearing.pads.count",
            format!("must be between 1 and 16, got {}", p.count),
        ));
    }
    let pitch = 360.0 / p.count as f64;
    if !(p.arc_deg > 0.0) || !(p.arc_deg < pitch) {
        return Err(rule(
            "bearing.pads.arc-deg",
            format!(
                "must be positive and below the pad pitch {pitch} deg, got {}",
                p.arc_deg
            ),
        ));
    }
    if !(0.0..=1.0).contains(&p.offset) {
        return Err(rule(
            "bearing.pads.offset",
            format!("must be in [0, 1], got {}", p.offset),
        ));
    }
    if !(0.0..1.0).contains(&p.preload) {
        return Err(rule(
            "bearing.pads.preload",
            format!("must be in [0, 1), got {}", p.preload),
        ));
    }
    let first = match (p.load, p.first_pivot_deg) {
        (Some(_), Some(_)) => {
            return Err(rule(
                "bearing.pads",
                "give load or first-pivot-deg, not both",
            ))
        }
        (Some(RawPadLoad::OnPad), None) => 0.0,
        (Some(RawPadLoad::BetweenPads), None) | (None, None) => 0.5 * pitch,
        (None, Some(f)) => {
            if !f.is_finite() {
                return Err(rule("bearing.pads.first-pivot-deg", "must be finite"));
            }
            f
        }
    };
    let pivot = pivot_of(
        b.pivot.as_ref().unwrap_or(&RawPivot::Rigid),
        "bearing.pivot",
    )?;
    for (key, v) in [
        ("bearing.pad-mass-kg", b.pad_mass_kg),
        ("bearing.pad-inertia-kg-m2", b.pad_inertia_kg_m2),
    ] {
        if !(v >= 0.0) || !v.is_finite() {
            return Err(rule(key, format!("must be finite and >= 0, got {v}")));
        }
    }
    let physical = physical_of(raw, ld)?;
    let mut bearing = TiltingPadBearing::equal_pads(
        ld,
        p.count as usize,
        p.arc_deg,
        p.offset,
        p.preload,
        first,
        pivot,
        b.pad_mass_kg,
        0.0,
    )
    .map_err(|e| rule("bearing.pads", e.to_string()))?;
    bearing.physical = physical;
    bearing.lock_tilt = b.lock_tilt;
    // Per-pad overrides; inertia about the centre of mass per pad.
    let mut inertia_cg = vec![b.pad_inertia_kg_m2; bearing.pads.len()];
    for (k, o) in b.pad_overrides.iter().flatten().enumerate() {
        let key = format!("bearing.pad-overrides[{k}]");
        if o.pad < 1 || o.pad > p.count {
            return Err(rule(
                &format!("{key}.pad"),
                format!("pad numbers run from 1 to {}, got {}", p.count, o.pad),
            ));
        }
        let pad = &mut bearing.pads[(o.pad - 1) as usize];
        if let Some(m) = o.preload {
            if !(0.0..1.0).contains(&m) {
                return Err(rule(
                    &format!("{key}.preload"),
                    format!("must be in [0, 1), got {m}"),
                ));
            }
            pad.preload = m;
        }
        if let Some(raw) = &o.pivot {
            pad.pivot = pivot_of(raw, &format!("{key}.pivot"))?;
        }
        if let Some(m) = o.mass_kg {
            if !(m >= 0.0) || !m.is_finite() {
                return Err(rule(
                    &format!("{key}.mass-kg"),
                    format!("must be finite and >= 0, got {m}"),
                ));
            }
            pad.mass_kg = m;
        }
        if let Some(i) = o.inertia_kg_m2 {
            if !(i >= 0.0) || !i.is_finite() {
                return Err(rule(
                    &format!("{key}.inertia-kg-m2"),
                    format!("must be finite and >= 0, got {i}"),
                ));
            }
            inertia_cg[(o.pad - 1) as usize] = i;
        }
    }
    let needs_physical = bearing
        .pads
        .iter()
        .any(|p| p.moves_radially() || p.mass_kg > 0.0 || inertia_cg.iter().any(|&i| i > 0.0));
    if needs_physical && physical.is_none() {
        return Err(rule(
            "operating",
            "pad mass or inertia and flexible or chamber pivots need [operating] diameter-m, clearance-m, viscosity-pa-s, speed-rpm",
        ));
    }
    // Moment of inertia about the pivot: about the centre of mass plus m d^2, d from the
    // centroid of the pad (a thick circular arc) to the pivot on its back.
    if let Some(ph) = &physical {
        for (pad, icg) in bearing.pads.iter_mut().zip(&inertia_cg) {
            pad.inertia_kg_m2 = icg + pad.mass_kg * pivot_distance_sq(pad, ph);
        }
    }
    // Chambers that are not pressurized keep their membrane at zero pressure.
    let pressurized: Vec<bool> = match b.pivot.as_ref() {
        Some(RawPivot::Chamber {
            pressurized_pads: Some(list),
            ..
        }) => {
            let mut v = vec![false; p.count as usize];
            for &k in list {
                if k < 1 || k > p.count {
                    return Err(rule(
                        "bearing.pivot.pressurized-pads",
                        format!("pad numbers run from 1 to {}, got {k}", p.count),
                    ));
                }
                v[(k - 1) as usize] = true;
            }
            v
        }
        _ => vec![true; p.count as usize],
    };
    for (pad, on) in bearing.pads.iter_mut().zip(&pressurized) {
        if let Pivot::Chamber { pressure_pa, .. } = &mut pad.pivot {
            if !on {
                *pressure_pa = 0.0;
            }
        }
    }
    let chamber_pressure_pa = match (&raw.sweep.chamber_pressure_pa, pivot) {
        (Some(v), Pivot::Chamber { .. }) => {
            check_finite_list("sweep.chamber-pressure-pa", v)?;
            v.clone()
        }
        (Some(_), _) => {
            return Err(rule(
                "sweep.chamber-pressure-pa",
                "only with bearing.pivot type = \"chamber\"",
            ))
        }
        (None, _) => Vec::new(),
    };
    let supply_pressure_pa = match &raw.active {
        Some(a) => {
            let ph = physical.as_ref().ok_or_else(|| {
                rule(
                    "operating",
                    "active lubrication needs [operating] diameter-m, clearance-m, viscosity-pa-s, speed-rpm",
                )
            })?;
            let (lub, supply) = active_of(
                a,
                &raw.sweep,
                p.count as usize,
                p.arc_deg,
                ph,
                raw.solver.grid.mid_plane_symmetry,
            )?;
            bearing.active = Some(lub);
            supply
        }
        None => {
            for (key, present) in [
                (
                    "sweep.supply-pressure-pa",
                    raw.sweep.supply_pressure_pa.is_some(),
                ),
                ("sweep.gain-p", raw.sweep.gain_p.is_some()),
                ("sweep.gain-d", raw.sweep.gain_d.is_some()),
                ("sweep.gain-pressure", raw.sweep.gain_pressure.is_some()),
                ("sweep.gain-sets", raw.sweep.gain_sets.is_some()),
            ] {
                if present {
                    return Err(rule(key, "only with an [active] section"));
                }
            }
            Vec::new()
        }
    };
    bearing
        .validate()
        .map_err(|e| rule("bearing", e.to_string()))?;
    let load = if first == 0.0 {
        "load on pad".to_string()
    } else if (first - 0.5 * pitch).abs() < 1e-12 {
        "load between pads".to_string()
    } else {
        format!("first pivot at {first} deg")
    };
    let desc = format!(
        "tilting-pad, {} pads of {} deg, offset {}, preload {}, {load}{}",
        p.count,
        p.arc_deg,
        p.offset,
        p.preload,
        if b.lock_tilt { ", tilt locked" } else { "" }
    );
    Ok((
        BearingKind::TiltingPad {
            bearing,
            chamber_pressure_pa,
            pressurized,
            supply_pressure_pa,
        },
        desc,
    ))
}

/// The `[active]` section: orifices, valves and mode, and the supply-pressure axis.
fn active_of(
    a: &RawActive,
    sweep: &RawSweep,
    n_pads: usize,
    arc_deg: f64,
    ph: &Physical,
    grid_symmetric: bool,
) -> Result<(ActiveLubrication, Vec<f64>), ConfigError> {
    use bearing_geometry::active::{Mode, OrificeSite, ValveLine};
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
            format!("must be in [1, 20], got {}", a.cells_across_orifice),
        ));
    }
    let v = &a.valve;
    for (key, x) in [
        ("active.valve.gain-m3-per-s-per-v", v.gain_m3_per_s_per_v),
        ("active.valve.natural-frequency-hz", v.natural_frequency_hz),
        ("active.valve.damping-ratio", v.damping_ratio),
    ] {
        if !(x > 0.0) || !x.is_finite() {
            return Err(rule(key, format!("must be positive and finite, got {x}")));
        }
    }
    for (key, x) in [
        (
            "active.valve.pressure-flow-m3-per-s-per-pa",
            v.pressure_flow_m3_per_s_per_pa,
        ),
        (
            "active.valve.leakage-m3-per-s-per-pa",
            v.leakage_m3_per_s_per_pa,
        ),
        (
            "active.valve.line-capacitance-m3-per-pa",
            v.line_capacitance_m3_per_pa,
        ),
    ] {
        if !(x >= 0.0) || !x.is_finite() {
            return Err(rule(key, format!("must be finite and >= 0, got {x}")));
        }
    }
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
            check_finite_list("sweep.supply-pressure-pa", list)?;
            if let Some(x) = list.iter().find(|x| !(**x > 0.0)) {
                return Err(rule(
                    "sweep.supply-pressure-pa",
                    format!("values must be positive, got {x}"),
                ));
            }
            let mut sorted = list.clone();
            sorted.sort_by(f64::total_cmp);
            if sorted.windows(2).any(|w| w[0] == w[1]) {
                return Err(rule("sweep.supply-pressure-pa", "values must not repeat"));
            }
            list.clone()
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
            if !(v > 0.0) || !v.is_finite() {
                return Err(rule(
                    "active.chamber-volume-m3",
                    format!("must be positive, got {v}"),
                ));
            }
            if !(b > 0.0) || !b.is_finite() {
                return Err(rule(
                    "active.bulk-modulus-pa",
                    format!("must be positive, got {b}"),
                ));
            }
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
    if !v.pressure_gain_v_per_pa.is_finite() {
        return Err(rule(
            "active.valve.pressure-gain-v-per-pa",
            "must be finite",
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
        let key = format!("active.orifices[{k}]");
        if !(o.position > 0.0 && o.position < 1.0) {
            return Err(rule(
                &format!("{key}.position"),
                format!("must be in (0, 1) of the arc, got {}", o.position),
            ));
        }
        if !(o.zbar.abs() < 1.0) {
            return Err(rule(
                &format!("{key}.zbar"),
                format!("must be in (-1, 1), got {}", o.zbar),
            ));
        }
        if !(o.diameter_m > 0.0)
            || !(o.length_m > 0.0)
            || !o.diameter_m.is_finite()
            || !o.length_m.is_finite()
        {
            return Err(rule(&key, "diameter-m and length-m must be positive"));
        }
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
                    o.diameter_m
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
    }
    if let Some(r) = &a.linear_range {
        if !(r.max_voltage_v > 0.0) || !r.max_voltage_v.is_finite() {
            return Err(rule(
                "active.linear-range.max-voltage-v",
                format!("must be positive and finite, got {}", r.max_voltage_v),
            ));
        }
        if !(r.amplitude_fraction > 0.0 && r.amplitude_fraction <= 1.0) {
            return Err(rule(
                "active.linear-range.amplitude-fraction",
                format!("must be in (0, 1], got {}", r.amplitude_fraction),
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
            check_finite_list(key, l)?;
            let mut sorted = l.clone();
            sorted.sort_by(f64::total_cmp);
            if sorted.windows(2).any(|w| w[0] == w[1]) {
                return Err(rule(key, "values must not repeat"));
            }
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

/// A validated pivot; `key` names it in errors.
fn pivot_of(raw: &RawPivot, key: &str) -> Result<Pivot, ConfigError> {
    Ok(match raw {
        RawPivot::Rigid => Pivot::Rigid,
        RawPivot::Flexible {
            stiffness_n_per_m,
            damping_n_s_per_m,
        } => {
            if !(*stiffness_n_per_m > 0.0) || !stiffness_n_per_m.is_finite() {
                return Err(rule(
                    &format!("{key}.stiffness-n-per-m"),
                    format!("must be positive, got {stiffness_n_per_m}"),
                ));
            }
            if !(*damping_n_s_per_m >= 0.0) || !damping_n_s_per_m.is_finite() {
                return Err(rule(
                    &format!("{key}.damping-n-s-per-m"),
                    format!("must be >= 0, got {damping_n_s_per_m}"),
                ));
            }
            Pivot::Flexible {
                stiffness_n_per_m: *stiffness_n_per_m,
                damping_n_s_per_m: *damping_n_s_per_m,
            }
        }
        RawPivot::Chamber {
            membrane_stiffness_n_per_m,
            area_m2,
            pressure_pa,
            ..
        } => {
            if !(*membrane_stiffness_n_per_m > 0.0) || !membrane_stiffness_n_per_m.is_finite() {
                return Err(rule(
                    &format!("{key}.membrane-stiffness-n-per-m"),
                    format!("must be positive, got {membrane_stiffness_n_per_m}"),
                ));
            }
            if !(*area_m2 > 0.0) || !area_m2.is_finite() {
                return Err(rule(
                    &format!("{key}.area-m2"),
                    format!("must be positive, got {area_m2}"),
                ));
            }
            if !pressure_pa.is_finite() {
                return Err(rule(&format!("{key}.pressure-pa"), "must be finite"));
            }
            Pivot::Chamber {
                membrane_stiffness_n_per_m: *membrane_stiffness_n_per_m,
                area_m2: *area_m2,
                pressure_pa: *pressure_pa,
            }
        }
    })
}

/// Squared distance from a pad's centre of mass (a thick arc of the pad's radius and
/// thickness) to its pivot (on the pad's back at the pivot angle).
fn pivot_distance_sq(pad: &Pad, ph: &Physical) -> f64 {
    let r1 = ph.radius_m + ph.clearance_m / (1.0 - pad.preload);
    let r2 = r1 + ph.pad_thickness_m;
    let half = 0.5 * (pad.end - pad.start);
    let rc = if r2 > r1 {
        (2.0 / 3.0) * (r2.powi(3) - r1.powi(3)) / (r2 * r2 - r1 * r1) * half.sin() / half
    } else {
        r1 * half.sin() / half
    };
    let mid = 0.5 * (pad.start + pad.end);
    let (cx, cy) = (rc * mid.cos(), rc * mid.sin());
    let (px, py) = (r2 * pad.pivot_angle.cos(), r2 * pad.pivot_angle.sin());
    (cx - px).powi(2) + (cy - py).powi(2)
}

/// Parse and validate a config.
pub fn parse(text: &str) -> Result<Plan, ConfigError> {
    let raw: RawConfig = toml::from_str(text).map_err(|e| ConfigError::Parse(e.to_string()))?;
    validate(raw, text)
}

fn check_finite_list(key: &str, v: &[f64]) -> Result<(), ConfigError> {
    if v.is_empty() {
        return Err(rule(key, "must list at least one value"));
    }
    if let Some(x) = v.iter().find(|x| !x.is_finite()) {
        return Err(rule(key, format!("values must be finite, got {x}")));
    }
    Ok(())
}

fn validate(raw: RawConfig, text: &str) -> Result<Plan, ConfigError> {
    let b = &raw.bearing;
    let ld = b.length_to_diameter;
    if !(ld > 0.0) || !ld.is_finite() {
        return Err(rule(
            "bearing.length-to-diameter",
            format!("must be positive and finite, got {ld}"),
        ));
    }
    let grooves = match &b.grooves {
        Some(g) => {
            if g.count < 1 || g.count > 36 {
                return Err(rule(
                    "bearing.grooves.count",
                    format!("must be between 1 and 36, got {}", g.count),
                ));
            }
            let pitch = 360.0 / g.count as f64;
            if !(g.width_deg > 0.0) || !(g.width_deg < pitch) {
                return Err(rule(
                    "bearing.grooves.width-deg",
                    format!(
                        "must be positive and below the groove pitch {pitch} deg, got {}",
                        g.width_deg
                    ),
                ));
            }
            if !g.first_center_deg.is_finite() {
                return Err(rule("bearing.grooves.first-center-deg", "must be finite"));
            }
            if !(g.pressure >= 0.0) || !g.pressure.is_finite() {
                return Err(rule(
                    "bearing.grooves.pressure",
                    format!("must be finite and >= 0, got {}", g.pressure),
                ));
            }
            Some(g)
        }
        None => None,
    };
    if b.inlet != RawInlet::None
        && (b.kind != BearingType::Plain || b.grooves.is_some() || b.partial_arc.is_some())
    {
        return Err(rule(
            "bearing.inlet",
            "only for an ungrooved plain 360-degree bearing (no grooves, no partial-arc)",
        ));
    }
    if b.kind != BearingType::TiltingPad {
        for (key, present) in [
            ("bearing.pads", b.pads.is_some()),
            ("bearing.pivot", b.pivot.is_some()),
            ("bearing.pad-mass-kg", b.pad_mass_kg != 0.0),
            ("bearing.pad-inertia-kg-m2", b.pad_inertia_kg_m2 != 0.0),
            ("bearing.lock-tilt", b.lock_tilt),
            ("bearing.pad-overrides", b.pad_overrides.is_some()),
            (
                "sweep.chamber-pressure-pa",
                raw.sweep.chamber_pressure_pa.is_some(),
            ),
            (
                "sweep.supply-pressure-pa",
                raw.active.is_none() && raw.sweep.supply_pressure_pa.is_some(),
            ),
            (
                "sweep.gain-p",
                raw.active.is_none() && raw.sweep.gain_p.is_some(),
            ),
            (
                "sweep.gain-d",
                raw.active.is_none() && raw.sweep.gain_d.is_some(),
            ),
            (
                "sweep.gain-pressure",
                raw.active.is_none() && raw.sweep.gain_pressure.is_some(),
            ),
            (
                "sweep.gain-sets",
                raw.active.is_none() && raw.sweep.gain_sets.is_some(),
            ),
        ] {
            if present {
                return Err(rule(key, "only for type = \"tilting-pad\""));
            }
        }
    }
    let (bearing, bearing_type) = match b.kind {
        BearingType::Plain => {
            if b.lobes.is_some() {
                return Err(rule("bearing.lobes", "only for type = \"lobed\""));
            }
            match (grooves, &b.partial_arc) {
                (Some(_), Some(_)) => {
                    return Err(rule(
                        "bearing.partial-arc",
                        "cannot be combined with bearing.grooves",
                    ))
                }
                (Some(g), None) => (
                    fixed(JournalBearing::grooved(
                        ld,
                        g.count as usize,
                        g.width_deg,
                        g.first_center_deg,
                        g.pressure,
                        0.0,
                        0.5,
                    ))
                    .map_err(|e| rule("bearing.grooves", e.to_string()))?,
                    format!("plain, {} axial grooves", g.count),
                ),
                (None, Some(a)) => {
                    if !(a.arc_deg > 0.0) || !(a.arc_deg < 360.0) {
                        return Err(rule(
                            "bearing.partial-arc.arc-deg",
                            format!("must be in (0, 360), got {}", a.arc_deg),
                        ));
                    }
                    if !a.center_deg.is_finite() {
                        return Err(rule("bearing.partial-arc.center-deg", "must be finite"));
                    }
                    (
                        fixed(JournalBearing::partial_arc(ld, a.center_deg, a.arc_deg))
                            .map_err(|e| rule("bearing.partial-arc", e.to_string()))?,
                        format!("partial arc of {} deg", a.arc_deg),
                    )
                }
                (None, None) if b.inlet == RawInlet::MaxFilm => (
                    fixed(JournalBearing::plain_max_film_inlet(ld))
                        .map_err(|e| rule("bearing.length-to-diameter", e.to_string()))?,
                    "plain 360-degree, film starting at the section of largest film".to_string(),
                ),
                (None, None) => (
                    fixed(JournalBearing::plain(ld))
                        .map_err(|e| rule("bearing.length-to-diameter", e.to_string()))?,
                    "plain 360-degree, periodic film".to_string(),
                ),
            }
        }
        BearingType::Lobed => {
            let g = grooves.ok_or_else(|| {
                rule(
                    "bearing.grooves",
                    "a lobed bearing needs grooves (one lobe between each pair)",
                )
            })?;
            let l = b.lobes.as_ref().ok_or_else(|| {
                rule(
                    "bearing.lobes",
                    "a lobed bearing needs lobes = { preload, offset }",
                )
            })?;
            if !(0.0..1.0).contains(&l.preload) {
                return Err(rule(
                    "bearing.lobes.preload",
                    format!("must be in [0, 1), got {}", l.preload),
                ));
            }
            if !(0.0..=1.0).contains(&l.offset) {
                return Err(rule(
                    "bearing.lobes.offset",
                    format!("must be in [0, 1], got {}", l.offset),
                ));
            }
            if b.partial_arc.is_some() {
                return Err(rule("bearing.partial-arc", "only for type = \"plain\""));
            }
            (
                fixed(JournalBearing::grooved(
                    ld,
                    g.count as usize,
                    g.width_deg,
                    g.first_center_deg,
                    g.pressure,
                    l.preload,
                    l.offset,
                ))
                .map_err(|e| rule("bearing.lobes", e.to_string()))?,
                format!(
                    "{}-lobe, preload {}, offset {}",
                    g.count, l.preload, l.offset
                ),
            )
        }
        BearingType::TiltingPad => tilting_pad(&raw, ld)?,
        other => {
            let name = match other {
                BearingType::Multirecess => "multirecess",
                _ => "thrust-pad",
            };
            return Err(rule(
                "bearing.type",
                format!("\"{name}\" is not implemented yet (implemented: \"plain\", \"lobed\")"),
            ));
        }
    };
    // Active lubrication of a grooved or lobed bearing: its lands as locked pads (the same
    // films: tests/tilting.rs shows locked pads equal the lobed bearing), with the orifices
    // and valves on them.
    let (bearing, bearing_type) = match (bearing, &raw.active) {
        (BearingKind::Fixed(_), Some(a)) => {
            let Some(g) = grooves else {
                return Err(rule(
                    "active",
                    "active lubrication of a fixed-geometry bearing needs its lands: give bearing.grooves (an ungrooved 360-degree or partial-arc bearing is not supported)",
                ));
            };
            if g.pressure != 0.0 {
                return Err(rule(
                    "bearing.grooves.pressure",
                    "must be 0 with [active] (the lands are solved with ambient edges)",
                ));
            }
            if a.actuator == RawActuator::Chambers {
                return Err(rule(
                    "active.actuator",
                    "\"chambers\" needs tilting pads on chamber pivots",
                ));
            }
            let (preload, offset) = b
                .lobes
                .as_ref()
                .map_or((0.0, 0.5), |l| (l.preload, l.offset));
            let pitch = 360.0 / g.count as f64;
            let arc = pitch - g.width_deg;
            let first = g.first_center_deg + 0.5 * g.width_deg + offset * arc;
            let mut pads = TiltingPadBearing::equal_pads(
                ld,
                g.count as usize,
                arc,
                offset,
                preload,
                first,
                Pivot::Rigid,
                0.0,
                0.0,
            )
            .map_err(|e| rule("bearing.grooves", e.to_string()))?;
            pads.lock_tilt = true;
            let ph = physical_of(&raw, ld)?.ok_or_else(|| {
                rule(
                    "operating",
                    "active lubrication needs [operating] diameter-m, clearance-m, viscosity-pa-s, speed-rpm",
                )
            })?;
            pads.physical = Some(ph);
            let (lub, supply) = active_of(
                a,
                &raw.sweep,
                g.count as usize,
                arc,
                &ph,
                raw.solver.grid.mid_plane_symmetry,
            )?;
            pads.active = Some(lub);
            pads.validate()
                .map_err(|e| rule("bearing", e.to_string()))?;
            (
                BearingKind::TiltingPad {
                    bearing: pads,
                    chamber_pressure_pa: Vec::new(),
                    pressurized: vec![false; g.count as usize],
                    supply_pressure_pa: supply,
                },
                format!("{bearing_type}; lands numbered from the first groove as pads 1..{} (solved as locked pads) with active lubrication", g.count),
            )
        }
        (other, _) => (other, bearing_type),
    };

    let points = match (&raw.sweep.eccentricity, &raw.sweep.sommerfeld) {
        (Some(_), Some(_)) => {
            return Err(rule(
                "sweep",
                "give either eccentricity or sommerfeld, not both",
            ))
        }
        (None, None) => return Err(rule("sweep", "give eccentricity or sommerfeld")),
        (Some(e), None) => {
            check_finite_list("sweep.eccentricity", e)?;
            if let Some(x) = e.iter().find(|x| !(0.0..1.0).contains(*x)) {
                return Err(rule(
                    "sweep.eccentricity",
                    format!("values must be in [0, 1), got {x}"),
                ));
            }
            PointAxis::Eccentricity(e.clone())
        }
        (None, Some(s)) => {
            check_finite_list("sweep.sommerfeld", s)?;
            if let Some(x) = s.iter().find(|x| !(**x > 0.0)) {
                return Err(rule(
                    "sweep.sommerfeld",
                    format!("values must be positive, got {x}"),
                ));
            }
            PointAxis::Sommerfeld(s.clone())
        }
    };
    let frequency_ratio = raw
        .sweep
        .frequency_ratio
        .clone()
        .unwrap_or_else(|| vec![1.0]);
    check_finite_list("sweep.frequency-ratio", &frequency_ratio)?;
    if let Some(x) = frequency_ratio.iter().find(|x| !(**x >= 0.0)) {
        return Err(rule(
            "sweep.frequency-ratio",
            format!("values must be >= 0, got {x}"),
        ));
    }
    for (key, v) in [
        ("sweep.eccentricity", points.values()),
        ("sweep.frequency-ratio", &frequency_ratio[..]),
    ] {
        let mut sorted = v.to_vec();
        sorted.sort_by(f64::total_cmp);
        if sorted.windows(2).any(|w| w[0] == w[1]) {
            let key = if key == "sweep.eccentricity" && matches!(points, PointAxis::Sommerfeld(_)) {
                "sweep.sommerfeld"
            } else {
                key
            };
            return Err(rule(key, "values must not repeat"));
        }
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
    let gain_sets = match (&raw.sweep.gain_sets, &bearing) {
        (None, _) => Vec::new(),
        (Some(_), _) if raw.active.is_none() => {
            return Err(rule("sweep.gain-sets", "only with an [active] section"))
        }
        (
            Some(sets),
            BearingKind::TiltingPad {
                bearing:
                    TiltingPadBearing {
                        active: Some(lub), ..
                    },
                ..
            },
        ) => {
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
    let s = &raw.solver;
    let cavitation =
        match s.cavitation {
            RawCavitation::Gumbel => Cavitation::Gumbel,
            RawCavitation::Reynolds => Cavitation::SwiftStieber,
            RawCavitation::Jfo => return Err(rule(
                "solver.cavitation",
                "\"jfo\" (mass-conserving) is not implemented yet; use \"reynolds\" or \"gumbel\"",
            )),
        };
    let g = &s.grid;
    if g.circumferential < MIN_CIRCUMFERENTIAL as i64 {
        return Err(rule(
            "solver.grid.circumferential",
            format!(
                "must be at least {MIN_CIRCUMFERENTIAL} nodes, got {}",
                g.circumferential
            ),
        ));
    }
    if g.axial < MIN_AXIAL as i64 {
        return Err(rule(
            "solver.grid.axial",
            format!("must be at least {MIN_AXIAL} nodes, got {}", g.axial),
        ));
    }
    if (g.circumferential as u128) * (g.axial as u128) > MAX_NODES as u128 {
        return Err(rule(
            "solver.grid",
            format!("at most {MAX_NODES} nodes per domain"),
        ));
    }
    for (key, v) in [
        (
            "solver.grid.circumferential-clustering",
            g.circumferential_clustering,
        ),
        ("solver.grid.axial-clustering", g.axial_clustering),
    ] {
        if !(0.0..=10.0).contains(&v) {
            return Err(rule(key, format!("must be in [0, 10], got {v}")));
        }
    }
    let mut newton = NewtonOptions::default();
    if let Some(n) = s.max_iterations {
        if n < 1 {
            return Err(rule(
                "solver.max-iterations",
                format!("must be at least 1, got {n}"),
            ));
        }
        newton.max_iterations = n as usize;
    }
    if let Some(t) = s.tolerance {
        if !(t > 0.0) || !(t < 1e-2) {
            return Err(rule(
                "solver.tolerance",
                format!("must be in (0, 1e-2), got {t}"),
            ));
        }
        newton.tolerance = t;
    }
    let name = raw.output.name.clone();
    if name.is_empty()
        || !name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-' || c == '.')
        || name.starts_with('.')
    {
        return Err(rule(
            "output.name",
            format!("must be a plain file name of letters, digits, '_', '-', '.', got {name:?}"),
        ));
    }
    Ok(Plan {
        name,
        bearing,
        bearing_type,
        grid: GridSpec {
            circumferential: g.circumferential as usize,
            axial: g.axial as usize,
            circumferential_clustering: g.circumferential_clustering,
            axial_clustering: g.axial_clustering,
            mid_plane_symmetry: g.mid_plane_symmetry,
        },
        cavitation,
        newton,
        points,
        frequency_ratio,
        gain_p,
        gain_d,
        gain_pressure,
        gain_sets,
        config_text: text.to_string(),
    })
}
