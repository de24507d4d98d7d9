//! The sections every table has: the point and frequency axes of `[sweep]`, `[solver]` and
//! `[output]`, and the one rule set that every axis of a table obeys ([`axis`]).

use super::{ranges, rule, ConfigError, Operating};
use crate::accuracy::{self, Refinement};
use crate::number::num;
use bearing_geometry::{GridSpec, NewtonOptions};
use reynolds_core::Cavitation;
use serde::Deserialize;

/// Default nodes per land (circumferential, axial).
pub const DEFAULT_GRID: (usize, usize) = (40, 20);
/// Fewest circumferential nodes per land (or over 360 degrees).
pub const MIN_CIRCUMFERENTIAL: usize = 8;
/// Fewest axial nodes.
pub const MIN_AXIAL: usize = 5;
/// Most nodes of one domain (keeps a mistyped grid from exhausting memory).
pub const MAX_NODES: usize = 4_000_000;
/// Most Newton iterations of an equilibrium (`solver.max-iterations`): a count beyond it is
/// a typo that would never end on a point that does not converge.
pub const MAX_ITERATIONS: i64 = 1000;
/// Longest `output.name`, bytes: every file written for it fits the 255-byte file names of
/// common file systems. The longest is the temporary `.<name>.shard-K-of-N.h5.tmp-<pid>-<n>`
/// of a shard (K, N and n of up to 20 digits, the process id of up to 10): 91 bytes more.
pub const MAX_NAME_BYTES: usize = 255
    - (".".len()
        + ".shard-".len()
        + 20
        + "-of-".len()
        + 20
        + ".h5".len()
        + ".tmp-".len()
        + 10
        + "-".len()
        + 20);

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawSweep {
    pub eccentricity: Option<Vec<f64>>,
    pub sommerfeld: Option<Vec<f64>>,
    pub speed_rpm: Option<Vec<f64>>,
    pub load_n: Option<Vec<f64>>,
    pub frequency_ratio: Option<Vec<f64>>,
    pub frequency_hz: Option<Vec<f64>>,
    pub chamber_pressure_pa: Option<Vec<f64>>,
    pub supply_pressure_pa: Option<Vec<f64>>,
    pub gain_p: Option<Vec<f64>>,
    pub gain_d: Option<Vec<f64>>,
    /// Cross-coupling gain k_g of the X-Y coupled feedback (multirecess active pockets).
    pub gain_cross: Option<Vec<f64>>,
    pub gain_pressure: Option<Vec<f64>>,
    pub gain_sets: Option<Vec<RawGainSet>>,
}

/// A named set of gains, one value per valve.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawGainSet {
    pub name: String,
    pub gain_p: Vec<f64>,
    #[serde(default)]
    pub gain_d: Option<Vec<f64>>,
}

#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum RawCavitation {
    Gumbel,
    Reynolds,
    Jfo,
}

/// `solver.cavitation` as written: one model, or a list of them (a table axis `cavitation`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum RawCavitationSpec {
    One(RawCavitation),
    List(Vec<RawCavitation>),
}

/// `solver.cavitation`: a string, or an array of strings.
fn cavitation_spec<'de, D>(d: D) -> Result<RawCavitationSpec, D::Error>
where
    D: serde::Deserializer<'de>,
{
    use serde::de::Error;
    let one = |v: toml::Value| -> Result<RawCavitation, D::Error> {
        v.try_into()
            .map_err(|e: toml::de::Error| D::Error::custom(e.message()))
    };
    match toml::Value::deserialize(d)? {
        toml::Value::Array(a) => Ok(RawCavitationSpec::List(
            a.into_iter().map(one).collect::<Result<_, _>>()?,
        )),
        v => Ok(RawCavitationSpec::One(one(v)?)),
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawSolver {
    #[serde(default = "default_cavitation", deserialize_with = "cavitation_spec")]
    pub cavitation: RawCavitationSpec,
    /// Film fraction of the oil at every land's leading edge with JFO, in (0, 1] (default
    /// 1: flooded grooves); a starved bearing below 1.
    pub supply_film_fraction: Option<f64>,
    #[serde(default, deserialize_with = "grid_table")]
    pub grid: RawGrid,
    pub max_iterations: Option<i64>,
    pub tolerance: Option<f64>,
    /// Relative accuracy each point is refined to (exclusive with `grid`).
    pub accuracy: Option<f64>,
    /// Whether to estimate the discretization errors (default true).
    pub error_estimate: Option<bool>,
}

fn default_cavitation() -> RawCavitationSpec {
    RawCavitationSpec::One(RawCavitation::Reynolds)
}

impl Default for RawSolver {
    fn default() -> Self {
        RawSolver {
            cavitation: default_cavitation(),
            supply_film_fraction: None,
            grid: RawGrid::default(),
            max_iterations: None,
            tolerance: None,
            accuracy: None,
            error_estimate: None,
        }
    }
}

/// A section that must be written as a table (serde would also read a struct from an array:
/// `grid = [40, 20]` must not pass as 40 x 20).
fn table_only<'de, D, T>(d: D) -> Result<T, D::Error>
where
    D: serde::Deserializer<'de>,
    T: serde::de::DeserializeOwned,
{
    use serde::de::Error;
    match toml::Value::deserialize(d)? {
        t @ toml::Value::Table(_) => t
            .try_into()
            .map_err(|e: toml::de::Error| D::Error::custom(e.message())),
        other => Err(D::Error::custom(format!(
            "expected a table {{ key = value, ... }}, got {} {other}",
            other.type_str()
        ))),
    }
}

/// `solver.grid`, marked as given.
fn grid_table<'de, D>(d: D) -> Result<RawGrid, D::Error>
where
    D: serde::Deserializer<'de>,
{
    let mut g: RawGrid = table_only(d)?;
    g.given = true;
    Ok(g)
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawGrid {
    /// Whether the config gave `solver.grid` (not a key).
    #[serde(skip)]
    pub given: bool,
    #[serde(default = "default_circ")]
    pub circumferential: i64,
    #[serde(default = "default_axial")]
    pub axial: i64,
    #[serde(default)]
    pub circumferential_clustering: f64,
    #[serde(default)]
    pub axial_clustering: f64,
    #[serde(default = "yes")]
    pub mid_plane_symmetry: bool,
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
            given: false,
        }
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawOutput {
    pub name: String,
}

/// The range an axis's values must lie in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Range {
    /// Any finite value.
    Finite,
    /// `> 0`.
    Positive,
    /// `>= 0`.
    NonNegative,
    /// `[0, 1)`.
    UnitInterval,
}

/// The rule every axis of a table obeys, checked here once: at least one value, every
/// value finite and in `range`, no value repeated.
pub fn axis(key: &str, values: &[f64], range: Range) -> Result<Vec<f64>, ConfigError> {
    if values.is_empty() {
        return Err(rule(key, "must list at least one value"));
    }
    if let Some(x) = values.iter().find(|x| !x.is_finite()) {
        return Err(rule(key, format!("values must be finite, got {}", num(*x))));
    }
    let (ok, what): (fn(f64) -> bool, &str) = match range {
        Range::Finite => (|_| true, ""),
        Range::Positive => (|x| x > 0.0, "values must be positive"),
        Range::NonNegative => (|x| x >= 0.0, "values must be >= 0"),
        Range::UnitInterval => (|x| (0.0..1.0).contains(&x), "values must be in [0, 1)"),
    };
    if let Some(x) = values.iter().find(|&&x| !ok(x)) {
        return Err(rule(key, format!("{what}, got {}", num(*x))));
    }
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    if sorted.windows(2).any(|w| w[0] == w[1]) {
        return Err(rule(key, "values must not repeat"));
    }
    Ok(values.to_vec())
}

/// How the table's equilibrium points are prescribed.
#[derive(Debug, Clone, PartialEq)]
pub enum PointAxis {
    /// Eccentricity ratios, load along x (Raimondi-Boyd, Someya).
    Eccentricity(Vec<f64>),
    /// Sommerfeld numbers (equilibrium for the load).
    Sommerfeld(Vec<f64>),
    /// Physical operating points: running speeds (rpm) x loads (N), row-major (speed
    /// slowest); each point's Sommerfeld number follows from the pair and `[operating]`.
    SpeedLoad {
        speed_rpm: Vec<f64>,
        load_n: Vec<f64>,
    },
}

impl PointAxis {
    /// Number of equilibrium points along the point axes.
    pub fn len(&self) -> usize {
        match self {
            PointAxis::Eccentricity(v) | PointAxis::Sommerfeld(v) => v.len(),
            PointAxis::SpeedLoad { speed_rpm, load_n } => speed_rpm.len() * load_n.len(),
        }
    }

    /// Whether there is no point.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The values of a one-dimensional point axis (eccentricity or Sommerfeld); empty for a
    /// speed x load table.
    pub fn values(&self) -> &[f64] {
        match self {
            PointAxis::Eccentricity(v) | PointAxis::Sommerfeld(v) => v,
            PointAxis::SpeedLoad { .. } => &[],
        }
    }
}

/// The excitation frequencies of a table.
#[derive(Debug, Clone, PartialEq)]
pub enum FrequencyAxis {
    /// Excitation / running speed (axis `freq_ratio`).
    Ratio(Vec<f64>),
    /// Excitation frequency in hertz (axis `frequency_hz`); each point's ratios follow from
    /// its running speed.
    Hertz(Vec<f64>),
}

impl FrequencyAxis {
    /// Number of frequencies.
    pub fn len(&self) -> usize {
        self.values().len()
    }

    /// Whether there is no frequency.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The axis values (ratios or hertz).
    pub fn values(&self) -> &[f64] {
        match self {
            FrequencyAxis::Ratio(v) | FrequencyAxis::Hertz(v) => v,
        }
    }

    /// The frequency ratios at running speed `speed_rpm` (needed for an axis in hertz).
    pub fn ratios(&self, speed_rpm: Option<f64>) -> Vec<f64> {
        match (self, speed_rpm) {
            (FrequencyAxis::Ratio(v), _) => v.clone(),
            // No ratio at rest (a multirecess journal at speed 0 of a speed axis).
            (FrequencyAxis::Hertz(v), Some(0.0)) => vec![f64::NAN; v.len()],
            (FrequencyAxis::Hertz(v), Some(n)) => v.iter().map(|f| f * 60.0 / n).collect(),
            (FrequencyAxis::Hertz(v), None) => vec![f64::NAN; v.len()],
        }
    }
}

/// `bearing.length-to-diameter` as written (None where it is missing or not a number: the
/// family's raw struct reports that).
pub fn length_to_diameter(bearing: &toml::Table) -> Option<f64> {
    match bearing.get("length-to-diameter") {
        Some(toml::Value::Float(x)) => Some(*x),
        Some(toml::Value::Integer(i)) => Some(*i as f64),
        _ => None,
    }
}

/// Smallest and largest L/D accepted: real journal bearings lie within 0.1 to 2; beyond
/// 1e-2 and 1e2 the film's axial coefficient (D/L)^2 spans more than eight decades from the
/// circumferential one, where the discretization means little.
pub const LENGTH_TO_DIAMETER_RANGE: (f64, f64) = (0.01, 100.0);

/// L/D, read before the family so that every family shares its rule.
pub fn check_length_to_diameter(bearing: &toml::Table) -> Result<(), ConfigError> {
    let Some(ld) = length_to_diameter(bearing) else {
        return Ok(());
    };
    let (lo, hi) = LENGTH_TO_DIAMETER_RANGE;
    if !(ld > 0.0) || !ld.is_finite() {
        return Err(rule(
            "bearing.length-to-diameter",
            format!("must be positive and finite, got {}", num(ld)),
        ));
    }
    if !(lo..=hi).contains(&ld) {
        return Err(rule(
            "bearing.length-to-diameter",
            format!("must be in [{}, {}], got {}", num(lo), num(hi), num(ld)),
        ));
    }
    Ok(())
}

/// The point axes: eccentricity, Sommerfeld, or speed x load. `runs_at_rest`: the family
/// runs with the journal at rest (a speed axis may hold 0).
pub fn points(
    s: &RawSweep,
    op: Option<&Operating>,
    runs_at_rest: bool,
) -> Result<PointAxis, ConfigError> {
    match (&s.eccentricity, &s.sommerfeld, &s.load_n) {
        (Some(_), Some(_), _) => Err(rule(
            "sweep",
            "give either eccentricity or sommerfeld, not both",
        )),
        (Some(_), _, Some(_)) | (_, Some(_), Some(_)) => Err(rule(
            "sweep.load-n",
            "give load-n (with speed-rpm) or eccentricity or sommerfeld, not two of them",
        )),
        (None, None, None) => Err(rule(
            "sweep",
            "give eccentricity or sommerfeld (or load-n with speed-rpm)",
        )),
        (Some(e), None, None) => {
            no_speed_axis(s)?;
            Ok(PointAxis::Eccentricity(axis(
                "sweep.eccentricity",
                e,
                Range::UnitInterval,
            )?))
        }
        (None, Some(v), None) => {
            no_speed_axis(s)?;
            let values = axis("sweep.sommerfeld", v, Range::Positive)?;
            ranges::SOMMERFELD.check_all("sweep.sommerfeld", &values)?;
            Ok(PointAxis::Sommerfeld(values))
        }
        (None, None, Some(w)) => speed_load(s, w, op, runs_at_rest),
    }
}

fn no_speed_axis(s: &RawSweep) -> Result<(), ConfigError> {
    if s.speed_rpm.is_some() {
        return Err(rule(
            "sweep.speed-rpm",
            "a speed axis goes with load-n (a table over speed x load); with eccentricity or sommerfeld give operating.speed-rpm",
        ));
    }
    Ok(())
}

fn speed_load(
    s: &RawSweep,
    w: &[f64],
    op: Option<&Operating>,
    runs_at_rest: bool,
) -> Result<PointAxis, ConfigError> {
    let Some(op) = op else {
        return Err(rule(
            "sweep.load-n",
            "a table over load needs the physical bearing: [operating] diameter-m, clearance-m, viscosity-pa-s",
        ));
    };
    let load_n = axis("sweep.load-n", w, Range::Positive)?;
    ranges::LOAD_N.check_all("sweep.load-n", &load_n)?;
    let speed_rpm = match (&s.speed_rpm, op.speed_rpm) {
        (Some(_), Some(_)) => {
            return Err(rule(
                "sweep.speed-rpm",
                "give the speed in sweep.speed-rpm (an axis) or operating.speed-rpm, not both",
            ))
        }
        (Some(v), None) => {
            let key = "sweep.speed-rpm";
            let values = if runs_at_rest && v.contains(&0.0) {
                // 0 is the journal at rest (a multirecess bearing: hydrostatic there).
                let values = axis(key, v, Range::NonNegative)?;
                let running: Vec<f64> = values.iter().copied().filter(|&n| n != 0.0).collect();
                ranges::SPEED_RPM.check_all(key, &running)?;
                values
            } else if v.contains(&0.0) {
                return Err(rule(
                    key,
                    "values must be positive: only a multirecess bearing runs at rest (speed 0) on a speed axis",
                ));
            } else {
                let values = axis(key, v, Range::Positive)?;
                ranges::SPEED_RPM.check_all(key, &values)?;
                values
            };
            values
        }
        (None, Some(n)) => vec![n],
        (None, None) => {
            return Err(rule(
                "sweep.speed-rpm",
                "a table over load needs the running speed: sweep.speed-rpm = [...] or operating.speed-rpm",
            ))
        }
    };
    Ok(PointAxis::SpeedLoad { speed_rpm, load_n })
}

/// The frequency axis: ratios (default `[1.0]`) or hertz.
pub fn frequency(
    s: &RawSweep,
    op: Option<&Operating>,
    points: &PointAxis,
    at_rest: bool,
) -> Result<FrequencyAxis, ConfigError> {
    match (&s.frequency_ratio, &s.frequency_hz) {
        (Some(_), Some(_)) => Err(rule(
            "sweep.frequency-hz",
            "give frequency-ratio or frequency-hz, not both",
        )),
        (Some(r), None) => {
            let key = "sweep.frequency-ratio";
            let values = axis(key, r, Range::NonNegative)?;
            ranges::FREQUENCY_RATIO.check_all(key, &values)?;
            Ok(FrequencyAxis::Ratio(values))
        }
        (None, None) => Ok(FrequencyAxis::Ratio(vec![1.0])),
        (None, Some(f)) => {
            // At rest (operating.speed-rpm = 0, a family that runs at rest) the excitation
            // frequency is physical with no ratio.
            let has_speed = matches!(points, PointAxis::SpeedLoad { .. })
                || op.is_some_and(|o| o.speed_rpm.is_some())
                || at_rest;
            if !has_speed {
                return Err(rule(
                    "sweep.frequency-hz",
                    "frequencies in hertz need the running speed: operating.speed-rpm, or sweep.speed-rpm with load-n",
                ));
            }
            let values = axis("sweep.frequency-hz", f, Range::NonNegative)?;
            ranges::FREQUENCY_HZ.check_all("sweep.frequency-hz", &values)?;
            Ok(FrequencyAxis::Hertz(values))
        }
    }
}

/// The cavitation model of a table's films, as tablegen sees it: the pressure-only
/// conditions of the Reynolds solver (`reynolds_core::Cavitation`: Gumbel, Swift-Stieber), or
/// mass-conserving cavitation (JFO / Elrod-Adams, `reynolds_core::jfo`), which has its own
/// solver and reaches a family through [`crate::family::SolveContext::cavitation_model`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CavitationModel {
    /// A pressure-only condition (`solver.cavitation = "gumbel" | "reynolds"`).
    Pressure(Cavitation),
    /// Mass-conserving JFO (`solver.cavitation = "jfo"`); the plan's `cavitation` is then
    /// Swift-Stieber, the cold start of each JFO solve (the two share the rupture condition).
    Jfo,
}

/// The cavitation models of a plan that lists them (in the listed order, each once), whether
/// they make a table axis, and the JFO supply: a table over the cavitation model
/// (`solver.cavitation` a list) or a starved JFO film (`solver.supply-film-fraction` below
/// 1), whose family the wrapper [`crate::family::cavitation_axis`] solves
/// ([`crate::config::Plan::cavitation_listed`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Listed {
    models: [Option<RawCavitation>; 3],
    axis: bool,
    /// `solver.supply-film-fraction` (bits of the f64; 1: flooded).
    supply_bits: u64,
}

impl Listed {
    /// The models, in the listed order (the codes 0, 1, ... of the axis `cavitation`).
    pub fn models(&self) -> Vec<CavitationModel> {
        self.models.iter().flatten().map(|&r| model_of(r)).collect()
    }

    /// Whether the models make a table axis (`solver.cavitation` a list).
    pub fn is_axis(&self) -> bool {
        self.axis
    }

    /// The film fraction of the oil at every land's leading edge of a JFO film (1: flooded).
    pub fn supply_film_fraction(&self) -> f64 {
        f64::from_bits(self.supply_bits)
    }

    /// Root attribute `cavitation_values` of a table over the model: `"0: reynolds
    /// (Swift-Stieber), 1: jfo (mass-conserving, ...)"`.
    pub fn values_attribute(&self) -> String {
        self.models()
            .iter()
            .enumerate()
            .map(|(k, &m)| format!("{k}: {}", model_label(m)))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// The model of a `solver.cavitation` value.
fn model_of(r: RawCavitation) -> CavitationModel {
    match r {
        RawCavitation::Gumbel => CavitationModel::Pressure(Cavitation::Gumbel),
        RawCavitation::Reynolds => CavitationModel::Pressure(Cavitation::SwiftStieber),
        RawCavitation::Jfo => CavitationModel::Jfo,
    }
}

/// The `solver.cavitation` name of a single model.
pub fn model_name(m: CavitationModel) -> &'static str {
    match m {
        CavitationModel::Pressure(Cavitation::Gumbel) => "gumbel",
        CavitationModel::Pressure(Cavitation::SwiftStieber) => "reynolds",
        CavitationModel::Jfo => "jfo",
    }
}

/// A single model's name and what it is, as the attributes write it.
pub fn model_label(m: CavitationModel) -> &'static str {
    match m {
        CavitationModel::Pressure(Cavitation::Gumbel) => "gumbel (half-Sommerfeld)",
        CavitationModel::Pressure(Cavitation::SwiftStieber) => "reynolds (Swift-Stieber)",
        CavitationModel::Jfo => JFO_LABEL,
    }
}

/// The JFO model's label in `cavitation_values`.
pub const JFO_LABEL: &str = "jfo (mass-conserving, Jakobsson-Floberg-Olsson / Elrod-Adams)";

/// Root attribute `cavitation` of a JFO table: the model and which coefficients its rows
/// report (docs/jfo.md, "Tables").
pub const JFO_ATTRIBUTE: &str = "jfo (mass-conserving, Jakobsson-Floberg-Olsson / Elrod-Adams; flooded grooves). Coefficients: the cavity's storage makes them depend on the excitation frequency; each row reports the harmonic ones at its excitation frequency w = freq_ratio x Omega: K = Re Z, B = Im Z / (w / Omega), Z = -dF/dq per unit complex amplitude, in the groups K = k C / W, B = b C Omega / W. Where no film re-forms inside a land (a cavity that runs into the next groove) they equal the quasi-static coefficients (checked against central differences) at every w; where one re-forms, K tends to the quasi-static stiffness as w -> 0 and B keeps the storage's share. The headline (static row) K, B and wfr, mcrit are synchronous and Lund's stability at the whirl frequency (fixed-point iteration on the harmonic coefficients).";

/// The words of [`JFO_ATTRIBUTE`] that a starved film replaces.
const FLOODED: &str = "flooded grooves";

/// What the rows of a pressure-only model hold in a table over the cavitation model.
const PRESSURE_ROWS: &str = "their coefficients do not depend on the excitation frequency (every row of a point holds its static row's), and the JFO-only values (HDF5 datasets whose description starts with \"JFO:\": cavity_start_deg_k, cavity_end_deg_k, flow_out_k, film_fraction_out_k, ...) are NaN on them.";

impl CavitationModel {
    /// The root attribute `cavitation` of a table: `pressure_only`, the description of the
    /// pressure-only condition, unless the model is JFO.
    pub fn attribute(self, pressure_only: &str) -> String {
        match self {
            CavitationModel::Pressure(_) => pressure_only.to_string(),
            CavitationModel::Jfo => JFO_ATTRIBUTE.to_string(),
        }
    }
}

/// The JFO description with its supply.
fn jfo_attribute(supply: f64) -> String {
    if supply == 1.0 {
        return JFO_ATTRIBUTE.to_string();
    }
    JFO_ATTRIBUTE.replacen(
        FLOODED,
        &format!("starved grooves: the oil reaches every land's leading edge with film fraction {} (solver.supply-film-fraction; 1 = flooded)", num(supply)),
        1,
    )
}

impl Listed {
    /// The root attribute `cavitation` of the plan's table.
    pub fn attribute(&self) -> String {
        listed_attribute(self)
    }
}

fn listed_attribute(l: &Listed) -> String {
    let models = l.models();
    if !l.is_axis() {
        return jfo_attribute(l.supply_film_fraction());
    }
    let mut parts = vec![format!(
        "per row: the table axis `{}` holds each row's model, coded as the root attribute cavitation_values says ({}).",
        crate::family::cavitation_axis::AXIS,
        l.values_attribute()
    )];
    for m in models {
        let what = match m {
            CavitationModel::Jfo => jfo_attribute(l.supply_film_fraction()),
            _ => PRESSURE_ROWS.to_string(),
        };
        parts.push(format!("Rows of {}: {what}", model_label(m)));
    }
    parts.join(" ")
}

/// Whether the family and the frequency axis can use the cavitation model: JFO only for a
/// fixed-geometry journal bearing with an oil supply (grooves or a partial arc), at positive
/// excitation frequencies (its damping is `Im Z / w`). `kind` is the config's `bearing.type`;
/// `listed`: the model is one of a list (`solver.cavitation = [...]`).
pub fn check_cavitation(
    model: CavitationModel,
    family: &dyn crate::family::Family,
    kind: &str,
    frequency: &FrequencyAxis,
    listed: bool,
) -> Result<(), ConfigError> {
    if model != CavitationModel::Jfo {
        return Ok(());
    }
    let jfo = if listed {
        "\"jfo\" in the list"
    } else {
        "\"jfo\""
    };
    if let Err(why) = family.mass_conserving() {
        let why = if why.is_empty() {
            let what = if family.active().is_some() {
                "active lubrication ([active])".to_string()
            } else {
                format!("bearing.type = \"{kind}\"")
            };
            format!("is not implemented yet for {what} (it is for fixed-geometry journal bearings with grooves or a partial arc, tilting-pad bearings, passive or with active orifices or chambers, and passive multirecess bearings); use \"reynolds\"")
        } else {
            why
        };
        return Err(rule(
            "solver.cavitation",
            format!("{jfo} (mass-conserving) {why}"),
        ));
    }
    let key = match frequency {
        FrequencyAxis::Ratio(_) => "sweep.frequency-ratio",
        FrequencyAxis::Hertz(_) => "sweep.frequency-hz",
    };
    if frequency.values().contains(&0.0) {
        let with = if listed {
            "with \"jfo\" in solver.cavitation"
        } else {
            "with solver.cavitation = \"jfo\""
        };
        return Err(rule(
            key,
            format!("0 {with}: the damping of a JFO row is Im Z / w at its excitation frequency w, which must be positive"),
        ));
    }
    Ok(())
}

/// Check every model of the plan against the family and the frequency axis, and wrap the
/// family where the models are listed or the JFO supply is starved
/// ([`crate::family::cavitation_axis`]). Returns the family the sweep uses.
pub fn cavitation_family(
    solver: &Solver,
    family: std::sync::Arc<dyn crate::family::Family>,
    kind: &str,
    frequency: &FrequencyAxis,
) -> Result<std::sync::Arc<dyn crate::family::Family>, ConfigError> {
    let Some(listed) = solver.listed else {
        check_cavitation(
            solver.cavitation_model,
            family.as_ref(),
            kind,
            frequency,
            false,
        )?;
        return Ok(family);
    };
    for m in listed.models() {
        check_cavitation(m, family.as_ref(), kind, frequency, listed.is_axis())?;
    }
    // Beside another model, the JFO rows' own values must be declared, or a table (or shard)
    // whose first point is another model's would lose them.
    let models = listed.models();
    if listed.is_axis()
        && models.len() > 1
        && models.contains(&CavitationModel::Jfo)
        && family.model_extras(CavitationModel::Jfo).is_empty()
    {
        return Err(rule(
            "solver.cavitation",
            format!("a list holding \"jfo\" beside another model is not implemented yet for bearing.type = \"{kind}\" (the family does not declare its JFO-only values); give one model"),
        ));
    }
    let wrapped = crate::family::cavitation_axis::CavitationModels::new(family, listed);
    Ok(std::sync::Arc::new(wrapped))
}

/// The validated `[solver]` section.
#[derive(Debug, Clone)]
pub struct Solver {
    /// The pressure-only condition (for JFO: Swift-Stieber, its cold start).
    pub cavitation: Cavitation,
    /// The model (with listed models: the first, which the wrapper replaces per model).
    pub cavitation_model: CavitationModel,
    /// The listed models (`solver.cavitation` a list) or the starved JFO model; None for one
    /// flooded model.
    pub listed: Option<Listed>,
    /// The table's grid; with `solver.accuracy`, the largest grid of the ladder.
    pub grid: GridSpec,
    pub newton: NewtonOptions,
    pub refinement: Refinement,
}

/// `solver.cavitation` and `solver.supply-film-fraction`: the pressure-only condition, the
/// plan's model and the listed models.
fn cavitation(s: &RawSolver) -> Result<(Cavitation, CavitationModel, Option<Listed>), ConfigError> {
    let key = "solver.cavitation";
    let raw: Vec<RawCavitation> = match &s.cavitation {
        RawCavitationSpec::One(r) => vec![*r],
        RawCavitationSpec::List(v) => v.clone(),
    };
    let axis = matches!(s.cavitation, RawCavitationSpec::List(_));
    if raw.is_empty() {
        return Err(rule(
            key,
            "must list at least one model (\"gumbel\", \"reynolds\", \"jfo\")",
        ));
    }
    if (1..raw.len()).any(|i| raw[..i].contains(&raw[i])) {
        return Err(rule(key, "models must not repeat"));
    }
    let has_jfo = raw.contains(&RawCavitation::Jfo);
    let supply = match s.supply_film_fraction {
        None => 1.0,
        Some(_) if !has_jfo => {
            return Err(rule(
                "solver.supply-film-fraction",
                "needs mass-conserving cavitation: solver.cavitation = \"jfo\" (or a list holding \"jfo\")",
            ))
        }
        Some(f) if !(f > 0.0 && f <= 1.0) => {
            return Err(rule(
                "solver.supply-film-fraction",
                format!("must be in (0, 1] (1: flooded), got {}", num(f)),
            ))
        }
        Some(f) => f,
    };
    // The pressure-only condition of the context: the first pressure-only model listed, else
    // Swift-Stieber (the cold start of JFO).
    let cavitation = raw
        .iter()
        .find_map(|&r| match model_of(r) {
            CavitationModel::Pressure(c) => Some(c),
            _ => None,
        })
        .unwrap_or(Cavitation::SwiftStieber);
    if !axis && supply == 1.0 {
        return Ok((cavitation, model_of(raw[0]), None));
    }
    let mut models = [None; 3];
    for (slot, r) in models.iter_mut().zip(&raw) {
        *slot = Some(*r);
    }
    let listed = Listed {
        models,
        axis,
        supply_bits: supply.to_bits(),
    };
    Ok((cavitation, model_of(raw[0]), Some(listed)))
}

/// `solver.accuracy`, `solver.error-estimate` and the grid of the table (with a target, the
/// largest of the ladder, which the memory estimate counts).
fn refinement(s: &RawSolver, grid: GridSpec) -> Result<(Refinement, GridSpec), ConfigError> {
    let estimate = s.error_estimate.unwrap_or(true);
    let Some(a) = s.accuracy else {
        let r = if estimate {
            Refinement::Estimate
        } else {
            Refinement::Off
        };
        return Ok((r, grid));
    };
    if s.grid.given {
        return Err(rule(
            "solver.accuracy, solver.grid",
            "give one of them: solver.accuracy refines each point's grid itself",
        ));
    }
    if !estimate {
        return Err(rule(
            "solver.accuracy, solver.error-estimate",
            "solver.accuracy needs the error estimate: remove error-estimate = false",
        ));
    }
    ranges::ACCURACY.check("solver.accuracy", a)?;
    let ladder = accuracy::ladder::ladder(&grid);
    let largest = ladder[ladder.len() - 1];
    Ok((
        Refinement::Target {
            accuracy: a,
            ladder,
        },
        largest,
    ))
}

/// `[solver]`: cavitation model, grid, Newton options, error estimate.
pub fn solver(s: &RawSolver) -> Result<Solver, ConfigError> {
    let (cavitation, cavitation_model, listed) = cavitation(s)?;
    let grid = grid(&s.grid)?;
    let mut newton = NewtonOptions::default();
    if let Some(n) = s.max_iterations {
        if !(1..=MAX_ITERATIONS).contains(&n) {
            return Err(rule(
                "solver.max-iterations",
                format!("must be between 1 and {MAX_ITERATIONS}, got {n}"),
            ));
        }
        newton.max_iterations = n as usize;
    }
    if let Some(t) = s.tolerance {
        if !(t > 0.0) || !(t < 1e-2) {
            return Err(rule(
                "solver.tolerance",
                format!("must be in (0, 1e-2), got {}", num(t)),
            ));
        }
        newton.tolerance = t;
    }
    let (refinement, grid) = refinement(s, grid)?;
    Ok(Solver {
        cavitation,
        cavitation_model,
        listed,
        grid,
        newton,
        refinement,
    })
}

fn grid(g: &RawGrid) -> Result<GridSpec, ConfigError> {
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
            return Err(rule(key, format!("must be in [0, 10], got {}", num(v))));
        }
    }
    Ok(GridSpec {
        circumferential: g.circumferential as usize,
        axial: g.axial as usize,
        circumferential_clustering: g.circumferential_clustering,
        axial_clustering: g.axial_clustering,
        mid_plane_symmetry: g.mid_plane_symmetry,
    })
}

/// `output.name`: a plain file name.
pub fn output_name(o: &RawOutput) -> Result<String, ConfigError> {
    let name = o.name.clone();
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
    if name.len() > MAX_NAME_BYTES {
        return Err(rule(
            "output.name",
            format!(
                "must be at most {MAX_NAME_BYTES} characters (the files written for it, such as the temporary .<name>.shard-K-of-N.h5.tmp-<pid>-<n>, must fit 255 bytes), got {}",
                name.len()
            ),
        ));
    }
    Ok(name)
}
