//! `[thermal]`: a thermohydrodynamic (THD) table of a fixed-geometry journal bearing
//! (docs/thermal.md). Keys: `model = "adiabatic" | "conducting"`, `supply-temperature-c`,
//! `carry-over` (default 0.7, [`LandOperating::DEFAULT_CARRY_OVER`]); with
//! `"conducting"`: `bush-thickness-m`, `bush-conductivity-w-per-m-k`,
//! `bush-outer-htc-w-per-m2-k`, `ambient-temperature-c` (a 1-D conduction through the bush
//! to ambient) and optionally `shaft-temperature-c` (a temperature, or `"balanced"`: the
//! uniform temperature at which the shaft exchanges no net heat; absent: adiabatic shaft). It needs
//! `[lubricant]`, a physical table (`sweep.speed-rpm` x `sweep.load-n`), Swift-Stieber
//! cavitation and a bearing of lands; the reference viscosity (`operating.viscosity-pa-s`,
//! which the file must not give) is the lubricant's at the supply temperature.

use super::lubricant::{self, RawLubricant};
use super::{rule, CavitationModel, ConfigError, Operating, PointAxis, RawConfig};
use crate::family::journal::Journal;
use crate::family::thermal_journal::ThermalJournalFamily;
use crate::family::Family;
use crate::number::num;
use bearing_geometry::thermal::land::BushData;
use bearing_geometry::thermal::{LandOperating, ThermalWalls};
use bearing_geometry::Layout;
use reynolds_core::Cavitation;
use serde::Deserialize;
use std::sync::Arc;

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawThermal {
    pub model: String,
    pub supply_temperature_c: f64,
    pub carry_over: Option<f64>,
    /// A temperature (degC), or "balanced": the uniform temperature of zero net heat.
    pub shaft_temperature_c: Option<toml::Value>,
    pub bush_thickness_m: Option<f64>,
    pub bush_conductivity_w_per_m_k: Option<f64>,
    pub bush_outer_htc_w_per_m2_k: Option<f64>,
    pub ambient_temperature_c: Option<f64>,
}

/// A validated `[thermal]` with its `[lubricant]`.
pub use crate::family::thermal_journal::ThermalSettings as Thermal;

/// Temperatures a table may take (degC).
const T_RANGE: (f64, f64) = (-40.0, 200.0);

fn temperature(key: &str, t: f64) -> Result<f64, ConfigError> {
    if !(t >= T_RANGE.0 && t <= T_RANGE.1) {
        return Err(rule(
            key,
            format!(
                "must be in [{}, {}] degC, got {}",
                T_RANGE.0,
                T_RANGE.1,
                num(t)
            ),
        ));
    }
    Ok(t)
}

fn positive(key: &str, v: Option<f64>) -> Result<f64, ConfigError> {
    let Some(x) = v else {
        return Err(rule(key, "is required with thermal.model = \"conducting\""));
    };
    if !(x > 0.0) || !x.is_finite() {
        return Err(rule(
            key,
            format!("must be positive and finite, got {}", num(x)),
        ));
    }
    Ok(x)
}

fn from_value<T: serde::de::DeserializeOwned>(
    v: &toml::Value,
    what: &str,
) -> Result<T, ConfigError> {
    v.clone()
        .try_into()
        .map_err(|e: toml::de::Error| ConfigError::Parse(format!("[{what}]: {}", e.message())))
}

/// `thermal.shaft-temperature-c`: absent (adiabatic shaft), a temperature, or "balanced".
fn shaft(v: Option<&toml::Value>) -> Result<(bool, Option<f64>), ConfigError> {
    const KEY: &str = "thermal.shaft-temperature-c";
    match v {
        None => Ok((false, None)),
        Some(toml::Value::String(s)) if s == "balanced" => Ok((true, None)),
        Some(toml::Value::Float(x)) => Ok((false, Some(temperature(KEY, *x)?))),
        Some(toml::Value::Integer(x)) => Ok((false, Some(temperature(KEY, *x as f64)?))),
        Some(other) => Err(rule(
            KEY,
            format!("must be a temperature in degC or \"balanced\", got {other}"),
        )),
    }
}

fn walls(t: &RawThermal) -> Result<ThermalWalls, ConfigError> {
    let bush_keys = [
        ("thermal.bush-thickness-m", t.bush_thickness_m),
        (
            "thermal.bush-conductivity-w-per-m-k",
            t.bush_conductivity_w_per_m_k,
        ),
        (
            "thermal.bush-outer-htc-w-per-m2-k",
            t.bush_outer_htc_w_per_m2_k,
        ),
        ("thermal.ambient-temperature-c", t.ambient_temperature_c),
    ];
    match t.model.as_str() {
        "adiabatic" => {
            let given = bush_keys
                .iter()
                .map(|(k, v)| (*k, v.is_some()))
                .chain([(
                    "thermal.shaft-temperature-c",
                    t.shaft_temperature_c.is_some(),
                )])
                .find(|(_, g)| *g);
            if let Some((key, _)) = given {
                return Err(rule(
                    key,
                    "is read with thermal.model = \"conducting\" only (\"adiabatic\": both walls adiabatic)",
                ));
            }
            Ok(ThermalWalls::default())
        }
        "conducting" => {
            let ambient = t.ambient_temperature_c.ok_or_else(|| {
                rule(
                    "thermal.ambient-temperature-c",
                    "is required with thermal.model = \"conducting\"",
                )
            })?;
            let (shaft_balanced, shaft_temperature_c) = shaft(t.shaft_temperature_c.as_ref())?;
            Ok(ThermalWalls {
                shaft_balanced,
                shaft_temperature_c,
                bush: Some(BushData {
                    thickness_m: positive(bush_keys[0].0, bush_keys[0].1)?,
                    conductivity_w_per_m_k: positive(bush_keys[1].0, bush_keys[1].1)?,
                    outer_htc_w_per_m2_k: positive(bush_keys[2].0, bush_keys[2].1)?,
                    ambient_c: temperature("thermal.ambient-temperature-c", ambient)?,
                }),
            })
        }
        other => Err(rule(
            "thermal.model",
            format!("must be \"adiabatic\" or \"conducting\", got \"{other}\""),
        )),
    }
}

/// `[thermal]` and `[lubricant]` of a config table, validated (None without `[thermal]`).
fn read_tables(table: &toml::Table) -> Result<Option<Thermal>, ConfigError> {
    let lub = table.get("lubricant");
    let Some(t) = table.get("thermal") else {
        if lub.is_some() {
            return Err(rule(
                "lubricant",
                "is read with [thermal] only (an isoviscous table takes operating.viscosity-pa-s)",
            ));
        }
        return Ok(None);
    };
    let t: RawThermal = from_value(t, "thermal")?;
    let Some(lub) = lub else {
        return Err(rule("lubricant", "is required with [thermal]"));
    };
    let raw_lub: RawLubricant = from_value(lub, "lubricant")?;
    let lubricant = lubricant::read(&raw_lub)?;
    let supply = temperature("thermal.supply-temperature-c", t.supply_temperature_c)?;
    let carry_over = t.carry_over.unwrap_or(LandOperating::DEFAULT_CARRY_OVER);
    if !(0.0..1.0).contains(&carry_over) {
        return Err(rule(
            "thermal.carry-over",
            format!("must be in [0, 1), got {}", num(carry_over)),
        ));
    }
    let walls = walls(&t)?;
    let lubricant_text = match (&raw_lub.grade, &raw_lub.viscosity_points) {
        (Some(g), _) => format!("ISO {g} (built-in typical values)"),
        (_, Some(p)) => format!("Walther law through {p:?} (degC, cSt)"),
        _ => String::new(),
    };
    Ok(Some(Thermal {
        model: t.model.clone(),
        lubricant,
        lubricant_text: format!(
            "{lubricant_text}; density {} kg/m^3, specific heat {} J/(kg K), conductivity {} W/(m K)",
            num(lubricant.density_kg_m3),
            num(lubricant.specific_heat_j_per_kg_k),
            num(lubricant.conductivity_w_per_m_k)
        ),
        walls,
        supply_temperature_c: supply,
        carry_over,
    }))
}

/// A thermal config's table with `operating.viscosity-pa-s` set to the lubricant's
/// viscosity at the supply temperature (the reference of the dimensionless groups); None
/// for a config without `[thermal]` (or one that is not valid TOML: the usual parse reports
/// it).
pub fn prepare(text: &str) -> Result<Option<toml::Table>, ConfigError> {
    let Ok(mut table) = text.parse::<toml::Table>() else {
        return Ok(None);
    };
    let Some(th) = read_tables(&table)? else {
        return Ok(None);
    };
    if let Some(toml::Value::Table(op)) = table.get_mut("operating") {
        if op.contains_key("viscosity-pa-s") {
            return Err(rule(
                "operating.viscosity-pa-s",
                "is not read with [thermal]: the reference viscosity is [lubricant]'s at thermal.supply-temperature-c",
            ));
        }
        let mu = th.lubricant.viscosity_pa_s(th.supply_temperature_c);
        op.insert("viscosity-pa-s".into(), toml::Value::Float(mu));
    }
    Ok(Some(table))
}

/// The config's `[thermal]` (None without it).
pub fn read(raw: &RawConfig) -> Result<Option<Thermal>, ConfigError> {
    let mut table = toml::Table::new();
    for (key, v) in [("lubricant", &raw.lubricant), ("thermal", &raw.thermal)] {
        if let Some(v) = v {
            table.insert(key.into(), v.clone());
        }
    }
    read_tables(&table)
}

/// The family of a thermal table: the fixed-geometry `family` wrapped in its thermal
/// solver, or the key and rule that refuse it.
pub fn attach(
    th: Thermal,
    family: Arc<dyn Family>,
    kind: &str,
    points: &PointAxis,
    cavitation: CavitationModel,
    operating: Option<&Operating>,
) -> Result<Arc<dyn Family>, ConfigError> {
    let Some(journal) = Journal::of(family.as_ref()) else {
        let what = if family.active().is_some() {
            "active lubrication ([active])".to_string()
        } else {
            format!("bearing.type = \"{kind}\"")
        };
        return Err(rule(
            "thermal",
            format!("is implemented for fixed-geometry journal bearings only (type = \"plain\" with grooves or a partial arc, \"lobed\"), not yet for {what}"),
        ));
    };
    if !matches!(journal.bearing.layout, Layout::Lands(_)) {
        return Err(rule(
            "thermal",
            "needs a bearing of lands: give bearing.grooves (count = 1 for a plain bearing with one axial groove) or bearing.partial-arc; an ungrooved 360-degree film has no inlet for the energy equation yet",
        ));
    }
    let (PointAxis::SpeedLoad { .. }, Some(op)) = (points, operating) else {
        return Err(rule(
            "thermal",
            "thermal tables are physical: give [operating] and sweep.speed-rpm x sweep.load-n (not sweep.eccentricity or sweep.sommerfeld)",
        ));
    };
    if cavitation != CavitationModel::Pressure(Cavitation::SwiftStieber) {
        return Err(rule(
            "solver.cavitation",
            "[thermal] needs \"reynolds\" (Swift-Stieber: the energy equation's cavitated-region convention)",
        ));
    }
    Ok(Arc::new(ThermalJournalFamily::new(
        journal.clone(),
        th,
        0.5 * op.diameter_m,
        op.clearance_m,
    )))
}
