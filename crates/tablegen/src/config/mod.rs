//! The TOML config: raw structs that mirror the file (kebab-case keys, unknown keys are
//! errors), validated into a [`Plan`] that the sweep runs.
//!
//! The `[bearing]` table belongs to its family: [`FAMILIES`] maps each `bearing.type` to the
//! module that reads that family's keys (each with its own raw struct, so a key of another
//! family is an unknown key) and validates them into a [`Family`]. The sections every table
//! has (`[sweep]` point and frequency axes, `[solver]`, `[output]`, `[operating]`) are read
//! here and in [`common`] and [`operating`]; `[active]` in [`active`].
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
//! assert_eq!(plan.points.len(), 2);
//! ```

pub mod active;
pub mod active_recess;
pub mod budget;
pub mod common;
pub mod journal;
pub mod lubricant;
pub mod multirecess;
pub mod operating;
pub mod ranges;
pub mod thermal;
pub mod thrust;
pub mod tilting;

pub use crate::actuation::{GainAxes, GainSet};
pub use common::{
    CavitationModel, FrequencyAxis, PointAxis, DEFAULT_GRID, MAX_NODES, MIN_AXIAL,
    MIN_CIRCUMFERENTIAL,
};
pub use operating::{Operating, Rotation};

use crate::family::{Family, PointSpec, SolveContext, Target};
use bearing_geometry::{GridSpec, NewtonOptions};
use reynolds_core::Cavitation;
use serde::Deserialize;
use std::sync::Arc;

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

/// The error of `key` breaking `rule`.
pub fn rule(key: &str, rule: impl Into<String>) -> ConfigError {
    ConfigError::Rule {
        key: key.to_string(),
        rule: rule.into(),
    }
}

/// What a family's config module reads: its `[bearing]` table and the rest of the config.
pub struct Section<'a> {
    /// The `[bearing]` table (with its `type`).
    pub bearing: &'a toml::Table,
    pub raw: &'a RawConfig,
    /// `[operating]`, validated (None without it).
    pub operating: Option<&'a Operating>,
}

impl Section<'_> {
    /// The first speed of a speed axis (`sweep.speed-rpm`): the speed a bearing is built
    /// with before each speed's models set their own.
    pub fn first_speed(&self) -> Option<f64> {
        self.raw
            .sweep
            .speed_rpm
            .as_ref()
            .and_then(|v| v.first().copied())
    }

    /// The `[bearing]` table as the family's raw struct (unknown keys are errors).
    pub fn bearing_as<T: serde::de::DeserializeOwned>(&self) -> Result<T, ConfigError> {
        toml::Value::Table(self.bearing.clone())
            .try_into()
            .map_err(|e: toml::de::Error| ConfigError::Parse(format!("[bearing]: {}", e.message())))
    }
}

/// Reads one family's config into the family.
pub type FamilyReader = fn(&Section) -> Result<Arc<dyn Family>, ConfigError>;

/// The geometry families: `bearing.type` and the module that reads it. A new family adds
/// one line here.
pub const FAMILIES: &[(&str, FamilyReader)] = &[
    ("plain", journal::read_plain),
    ("lobed", journal::read_lobed),
    ("tilting-pad", tilting::read),
    ("multirecess", multirecess::read),
    ("thrust-pad", thrust::read),
];

/// The families whose rows are their own ([`crate::family::RowKind::Own`]): their
/// `[operating]` is read without the journal diameter and clearance, before the family.
pub const OWN_ROWS: &[&str] = &["thrust-pad"];

/// Whether the config's `bearing.type` is one of [`OWN_ROWS`].
pub fn own_rows(raw: &RawConfig) -> bool {
    matches!(raw.bearing.get("type"), Some(toml::Value::String(s)) if OWN_ROWS.contains(&s.as_str()))
}

/// Bearing types that the design names but that are not built yet.
pub const PLANNED: &[&str] = &[];

/// The whole file, each section as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawConfig {
    pub bearing: toml::Table,
    pub operating: Option<operating::RawOperating>,
    pub active: Option<active::RawActive>,
    pub sweep: common::RawSweep,
    #[serde(default)]
    pub solver: common::RawSolver,
    pub output: common::RawOutput,
    /// `[lubricant]` and `[thermal]` of a thermal table (read in [`thermal`]).
    pub lubricant: Option<toml::Value>,
    pub thermal: Option<toml::Value>,
    /// `[active]` of a multirecess bearing (valves on recess pairs), set aside before the
    /// pad-oriented `active` is read ([`active_recess::split`]).
    #[serde(skip)]
    pub active_pockets: Option<toml::Table>,
}

/// A validated sweep: everything the solver needs, in the solver's types.
#[derive(Debug, Clone)]
pub struct Plan {
    /// Output name (`<name>.h5`, `<name>.csv`).
    pub name: String,
    /// The geometry family.
    pub family: Arc<dyn Family>,
    /// The config's `bearing.type`.
    pub bearing_kind: String,
    pub grid: GridSpec,
    pub cavitation: Cavitation,
    /// The cavitation model (JFO, or the pressure-only `cavitation`); with listed models the
    /// first of them (the family wrapper sets each model's).
    pub cavitation_model: CavitationModel,
    /// The listed models (`solver.cavitation` a list, the axis `cavitation`) or the starved
    /// JFO model (`solver.supply-film-fraction`), solved by the family wrapper
    /// [`crate::family::cavitation_axis`]; None for one flooded model.
    pub cavitation_listed: Option<common::Listed>,
    pub newton: NewtonOptions,
    /// The discretization-error estimate and the refinement to `solver.accuracy`.
    pub refinement: crate::accuracy::Refinement,
    /// The equilibrium points.
    pub points: PointAxis,
    /// Excitation frequencies: ratios to the running speed, or hertz.
    pub frequency: FrequencyAxis,
    /// The actuation's gain axes (empty without active lubrication).
    pub gains: GainAxes,
    /// The physical bearing (`[operating]`), None for a purely dimensionless table.
    pub operating: Option<Operating>,
    /// The config text the plan came from (stored in the tables).
    pub config_text: String,
}

impl Plan {
    /// Number of equilibrium points: the point axes times the family's axes.
    pub fn n_equilibrium_points(&self) -> usize {
        self.points.len() * self.n_family_points()
    }

    /// Number of points along the family's own equilibrium axes.
    pub fn n_family_points(&self) -> usize {
        self.family
            .equilibrium_axes()
            .iter()
            .map(|a| a.values.len())
            .product()
    }

    /// Number of table rows per equilibrium point: frequencies x gains.
    pub fn n_algebra_points(&self) -> usize {
        self.frequency.len() * crate::actuation::gain_points(&self.gains)
    }

    /// The distinct running speeds (rad/s) of a table over speed; empty otherwise.
    pub fn speeds_rad_s(&self) -> Vec<f64> {
        match &self.points {
            PointAxis::SpeedLoad { speed_rpm, .. } => {
                speed_rpm.iter().map(|n| operating::rad_s(*n)).collect()
            }
            _ => Vec::new(),
        }
    }

    /// The root attribute `cavitation` of the plan's table (`pressure_only`: the description
    /// of the pressure-only condition).
    pub fn cavitation_attribute(&self, pressure_only: &str) -> String {
        match &self.cavitation_listed {
            Some(l) => l.attribute(),
            None => self.cavitation_model.attribute(pressure_only),
        }
    }

    /// L/D of the bearing.
    pub fn length_to_diameter(&self) -> f64 {
        self.family.length_to_diameter()
    }

    /// What the family's solver needs of the plan (`speeds_rad_s` from
    /// [`Plan::speeds_rad_s`]).
    pub fn context<'a>(&'a self, speeds_rad_s: &'a [f64]) -> SolveContext<'a> {
        SolveContext {
            grid: &self.grid,
            cavitation: self.cavitation,
            cavitation_model: self.cavitation_model,
            supply_film_fraction: 1.0,
            newton: &self.newton,
            speeds_rad_s,
            gains: &self.gains,
        }
    }

    /// Equilibrium point `i` (row-major over the point axes, then the family's axes).
    pub fn point(&self, i: usize) -> PointSpec {
        let nf = self.n_family_points();
        let (ip, family_index) = (i / nf, i % nf);
        let op = self.operating.as_ref();
        let (target, speed_rpm) = match &self.points {
            PointAxis::Eccentricity(e) => {
                (Target::Eccentricity(e[ip]), op.and_then(|o| o.speed_rpm))
            }
            PointAxis::Sommerfeld(s) => (Target::Sommerfeld(s[ip]), op.and_then(|o| o.speed_rpm)),
            PointAxis::SpeedLoad { speed_rpm, load_n } => {
                let (n, w) = (speed_rpm[ip / load_n.len()], load_n[ip % load_n.len()]);
                let op = op.expect("a speed x load plan has [operating]");
                (Target::Sommerfeld(op.sommerfeld(n, w)), Some(n))
            }
        };
        let load_n = match &self.points {
            PointAxis::SpeedLoad { load_n, .. } => Some(load_n[ip % load_n.len()]),
            _ => None,
        };
        PointSpec {
            target,
            speed_rad_s: speed_rpm.map(operating::rad_s),
            load_n,
            family_index,
            frequency_ratio: self.frequency.ratios(speed_rpm),
        }
    }
}

/// The discretization-error estimate of a family with its own rows: none (the estimate of
/// [`crate::accuracy`] is written over the journal columns). Without `solver.accuracy` or
/// `solver.error-estimate` in the file the table has none; asking for one is an error.
fn own_rows_refinement(
    s: &common::RawSolver,
    refinement: crate::accuracy::Refinement,
) -> Result<crate::accuracy::Refinement, ConfigError> {
    let no = "this bearing type has no discretization-error estimate yet";
    if s.accuracy.is_some() {
        return Err(rule("solver.accuracy", no));
    }
    if s.error_estimate == Some(true) {
        return Err(rule(
            "solver.error-estimate",
            format!("{no}: remove the key or give false"),
        ));
    }
    let _ = refinement;
    Ok(crate::accuracy::Refinement::Off)
}

/// Parse and validate a config.
pub fn parse(text: &str) -> Result<Plan, ConfigError> {
    if let Some(table) = thermal::prepare(text)? {
        let raw: RawConfig = toml::Value::Table(table)
            .try_into()
            .map_err(|e: toml::de::Error| ConfigError::Parse(e.to_string()))?;
        return validate(&raw, text);
    }
    let raw: RawConfig = match active_recess::split(text) {
        Some((rest, pockets)) => {
            let mut raw: RawConfig = toml::Value::Table(rest)
                .try_into()
                .map_err(|e: toml::de::Error| ConfigError::Parse(e.to_string()))?;
            raw.active_pockets = Some(pockets);
            raw
        }
        None => toml::from_str(text).map_err(|e| ConfigError::Parse(e.to_string()))?,
    };
    validate(&raw, text)
}

/// The family of the `[bearing]` table.
fn family_of(
    raw: &RawConfig,
    op: Option<&Operating>,
) -> Result<(String, Arc<dyn Family>), ConfigError> {
    let kind = match raw.bearing.get("type") {
        Some(toml::Value::String(s)) => s.clone(),
        Some(_) => return Err(rule("bearing.type", "must be a string")),
        None => return Err(ConfigError::Parse("[bearing]: missing field `type`".into())),
    };
    let names = || {
        FAMILIES
            .iter()
            .map(|(n, _)| format!("\"{n}\""))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let Some((_, reader)) = FAMILIES.iter().find(|(n, _)| *n == kind) else {
        if PLANNED.contains(&kind.as_str()) {
            return Err(rule(
                "bearing.type",
                format!(
                    "\"{kind}\" is not implemented yet (implemented: {})",
                    names()
                ),
            ));
        }
        return Err(ConfigError::Parse(format!(
            "[bearing]: unknown variant `{kind}` of `type`, expected one of {}",
            names()
        )));
    };
    let section = Section {
        bearing: &raw.bearing,
        raw,
        operating: op,
    };
    Ok((kind, reader(&section)?))
}

fn validate(raw: &RawConfig, text: &str) -> Result<Plan, ConfigError> {
    common::check_length_to_diameter(&raw.bearing)?;
    let operating = operating::read(raw)?;
    let (bearing_kind, family) = family_of(raw, operating.as_ref())?;
    operating::check_family_keys(raw, family.as_ref())?;
    let points = common::points(&raw.sweep, operating.as_ref(), family.runs_at_rest())?;
    let at_rest = operating::at_rest(raw);
    let frequency = common::frequency(&raw.sweep, operating.as_ref(), &points, at_rest)?;
    let gains = match &raw.active_pockets {
        Some(_) => active_recess::gains(&raw.sweep)?,
        None => active::gains(raw, family.as_ref())?,
    };
    let solver = common::solver(&raw.solver)?;
    let family = match thermal::read(raw)? {
        Some(th) => {
            if solver.listed.is_some() {
                return Err(ConfigError::Rule {
                    key: "solver.cavitation".into(),
                    rule: "a list of models (the cavitation axis) or solver.supply-film-fraction is not implemented with [thermal]; give \"reynolds\"".into(),
                });
            }
            thermal::attach(
                th,
                family,
                &bearing_kind,
                &points,
                solver.cavitation_model,
                operating.as_ref(),
            )?
        }
        None => family,
    };
    let family = common::cavitation_family(&solver, family, &bearing_kind, &frequency)?;
    let common::Solver {
        cavitation,
        cavitation_model,
        listed: cavitation_listed,
        grid,
        newton,
        mut refinement,
        ..
    } = solver;
    if family.row_kind() == crate::family::RowKind::Own {
        refinement = own_rows_refinement(&raw.solver, refinement)?;
    }
    let name = common::output_name(&raw.output)?;
    let plan = Plan {
        name,
        family,
        bearing_kind,
        grid,
        cavitation,
        cavitation_model,
        cavitation_listed,
        newton,
        refinement,
        points,
        frequency,
        gains,
        operating,
        config_text: text.to_string(),
    };
    budget::check(&plan, raw)?;
    Ok(plan)
}
