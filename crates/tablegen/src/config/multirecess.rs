//! The `[bearing]` table of the multirecess hybrid journal bearing (`type = "multirecess"`,
//! issue 12) and the `[operating]` / `[sweep]` keys it reads: the recesses, the restrictor,
//! the supply pressure (`operating.supply-pressure-pa` or the axis
//! `sweep.supply-pressure-pa`), the lubricant density and bulk modulus.
//!
//! The bearing is physical throughout: `[operating]` is required, with `speed-rpm = 0` for a
//! purely hydrostatic bearing (journal at rest: a table over `sweep.eccentricity`, with
//! `sweep.frequency-hz` as its only frequency axis, see [`crate::family::multirecess`]) or a
//! running speed (`operating.speed-rpm`, or `sweep.speed-rpm` with `load-n`, where 0 is a
//! point at rest beside the running ones).

use super::common::{self, Range};
use super::ranges::{self, Bounds};
use super::{operating, rule, ConfigError, Section};
use crate::family::multirecess::Multirecess;
use crate::family::Family;
use crate::number::num;
use bearing_geometry::multirecess::{
    Feed, MultirecessBearing, Operating as MrOperating, Restrictor, RestrictorKind,
};
use serde::Deserialize;
use std::sync::Arc;

/// Supply pressure (Pa, gauge), `operating.supply-pressure-pa` and `sweep.supply-pressure-pa`:
/// (0, 1e9], or 0: the **supply off** of a running journal (the supply line at ambient
/// pressure, the restrictors in place: `Feed::Supplied { pressure_pa: 0 }`, see
/// `bearing_geometry::multirecess::Feed`), refused at rest (no load).
pub const SUPPLY_PRESSURE_PA: Bounds = ranges::positive_up_to(1e9);
/// Lubricant density (kg/m^3): (0, 1e5].
pub const DENSITY_KG_M3: Bounds = ranges::positive_up_to(1e5);
/// Recess depth (m): (0, 0.1].
pub const DEPTH_M: Bounds = ranges::positive_up_to(0.1);
/// Capillary and orifice diameters and capillary length (m): [1e-6, 1].
pub const RESTRICTOR_SIZE_M: Bounds = ranges::within(1e-6, 1.0);
/// Most recesses.
pub const MAX_RECESSES: i64 = 36;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawMultirecess {
    #[serde(rename = "type")]
    _kind: String,
    #[serde(rename = "length-to-diameter")]
    _length_to_diameter: f64,
    recesses: RawRecesses,
    restrictor: RawRestrictor,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawRecesses {
    #[serde(default = "four")]
    count: i64,
    arc_deg: f64,
    length_fraction: f64,
    #[serde(default)]
    first_center_deg: f64,
    depth_m: f64,
}

fn four() -> i64 {
    4
}

#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
enum RawKind {
    Capillary,
    Orifice,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawRestrictor {
    #[serde(rename = "type")]
    kind: RawKind,
    design_pressure_ratio: Option<f64>,
    diameter_m: Option<f64>,
    length_m: Option<f64>,
    discharge_coefficient: Option<f64>,
}

/// Read `type = "multirecess"`.
pub fn read(s: &Section) -> Result<Arc<dyn Family>, ConfigError> {
    let raw: RawMultirecess = s.bearing_as()?;
    let Some(op) = s.operating else {
        return Err(rule(
            "operating",
            "a multirecess bearing is physical: give [operating] diameter-m, clearance-m, viscosity-pa-s, speed-rpm (0 at rest) and supply-pressure-pa",
        ));
    };
    let ro = s.raw.operating.as_ref().expect("[operating] was validated");
    no_other_axes(s)?;
    let at_rest = operating::at_rest(s.raw);
    let mut bearing = MultirecessBearing {
        recess_count: recess_count(raw.recesses.count)?,
        arc: raw.recesses.arc_deg.to_radians(),
        length_fraction: raw.recesses.length_fraction,
        first_center: raw.recesses.first_center_deg.to_radians(),
        depth_m: raw.recesses.depth_m,
        restrictor: restrictor(&raw.restrictor, ro.density_kg_m3)?,
    };
    let (design_pa, supply_axis) = supply(s, ro.supply_pressure_pa)?;
    // Every supply pressure of the table (and the design one) 0.
    let supply_off_only = design_pa == 0.0 && supply_axis.iter().all(|&p| p == 0.0);
    recesses(&raw.recesses, bearing.recess_count, supply_off_only)?;
    bearing.validate().map_err(geometry_rule)?;
    supply_off_rules(s, &bearing, at_rest, design_pa, &supply_axis)?;
    if let Some(k) = ro.bulk_modulus_pa {
        ranges::BULK_MODULUS_PA.check("operating.bulk-modulus-pa", k)?;
    }
    // A speed axis through 0: hydrostatic rows at 0, hybrid rows above (the supply off
    // and active pockets refuse it in their own rules).
    let speeds_include_rest = (s.raw.sweep.speed_rpm.as_ref()).is_some_and(|v| v.contains(&0.0));
    // Checked before a model is built at the first speed (whose error would name no key).
    if let Some(v) = &s.raw.sweep.speed_rpm {
        if let Some(n) = v.iter().find(|&&n| !(n >= 0.0) || !n.is_finite()) {
            return Err(rule(
                "sweep.speed-rpm",
                format!("values must be positive (or 0: the journal at rest) and finite, got {n}"),
            ));
        }
    }
    if speeds_include_rest && s.raw.active_pockets.is_some() {
        return Err(rule(
            "sweep.speed-rpm",
            "0 (the journal at rest) is not available with active pockets: they need a running journal",
        ));
    }
    if at_rest {
        rest_rules(s)?;
    } else if op.speed_rpm.is_none() && s.raw.sweep.speed_rpm.is_none() {
        return Err(rule(
            "operating.speed-rpm",
            "a multirecess bearing needs its running speed: operating.speed-rpm (0 at rest) or sweep.speed-rpm with load-n",
        ));
    }
    if let Some(e) = &s.raw.sweep.eccentricity {
        if e.contains(&0.0) {
            return Err(rule(
                "sweep.eccentricity",
                "values must be positive: the centred journal carries no load",
            ));
        }
    }
    let description = description(&bearing, &raw.restrictor);
    let mirrored = operating::turns_y_to_x(Some(op));
    if mirrored {
        bearing.first_center = -bearing.first_center;
    }
    // The base model at the first running speed of an axis (its rows then equal those of a
    // table at that speed alone), at rest only where no speed runs.
    let first_running =
        (s.raw.sweep.speed_rpm.as_ref()).and_then(|v| v.iter().copied().find(|&n| n != 0.0));
    let speed_rpm = if at_rest {
        Some(0.0)
    } else {
        op.speed_rpm.or(first_running).or_else(|| s.first_speed())
    };
    // The excitation frequencies (Hz) of rows at rest, where the ratio has no meaning.
    let rest_frequency_hz = s.raw.sweep.frequency_hz.clone().unwrap_or_default();
    let base = MrOperating {
        diameter_m: op.diameter_m,
        length_m: op.length_m,
        clearance_m: op.clearance_m,
        viscosity_pa_s: op.viscosity_pa_s,
        speed_rad_s: operating::rad_s(speed_rpm.unwrap_or(0.0)),
        feed: feed(design_pa),
        bulk_modulus_pa: ro.bulk_modulus_pa,
    };
    base.validate_for(&bearing).map_err(geometry_rule)?;
    let pockets = super::active_recess::read(s, &bearing, op.clearance_m)?;
    Ok(Arc::new(Multirecess {
        pockets,
        bearing,
        operating: base,
        table_operating: *op,
        supply_pressure_pa: supply_axis,
        design_supply_pa: design_pa,
        at_rest,
        speeds_include_rest,
        rest_frequency_hz,
        mirrored,
        mass_conserving: s.raw.solver.cavitation == super::common::RawCavitation::Jfo,
        description,
    }))
}

/// The feed of a supply pressure: 0 is the supply off (the line at ambient pressure, the
/// restrictors in place).
pub fn feed(pressure_pa: f64) -> Feed {
    Feed::Supplied { pressure_pa }
}

/// The rules of the supply off (a supply pressure of 0): only for a running journal, and a
/// restrictor given by its design pressure ratio of an orifice is sized at a positive
/// design pressure.
fn supply_off_rules(
    s: &Section,
    b: &MultirecessBearing,
    at_rest: bool,
    design_pa: f64,
    axis: &[f64],
) -> Result<(), ConfigError> {
    let key = if axis.contains(&0.0) {
        "sweep.supply-pressure-pa"
    } else {
        "operating.supply-pressure-pa"
    };
    if !(axis.contains(&0.0) || design_pa == 0.0) {
        return Ok(());
    }
    if at_rest || (s.raw.sweep.speed_rpm.as_ref()).is_some_and(|v| v.contains(&0.0)) {
        return Err(rule(
            key,
            "the supply off (0) needs a running journal: with the journal at rest the film carries no load",
        ));
    }
    let designed_orifice = matches!(
        b.restrictor,
        Restrictor::Design {
            kind: RestrictorKind::Orifice,
            ..
        }
    );
    if designed_orifice && design_pa == 0.0 {
        return Err(rule(
            "operating.supply-pressure-pa",
            "an orifice given by design-pressure-ratio is sized at a positive design supply pressure: give operating.supply-pressure-pa > 0 (with the axis sweep.supply-pressure-pa it is only the design pressure), or the orifice physically",
        ));
    }
    Ok(())
}

/// A rule broken inside the geometry's validation (its message starts with the key).
fn geometry_rule(e: bearing_geometry::GeometryError) -> ConfigError {
    let text = e.to_string();
    let text = text
        .strip_prefix("invalid bearing geometry: ")
        .unwrap_or(&text)
        .to_string();
    match text.split_once(": ") {
        Some((key, r)) if !key.contains(' ') => {
            let key = match key {
                k if k.starts_with("recesses.") || k.starts_with("restrictor.") => {
                    format!("bearing.{k}")
                }
                "supply.pressure-pa" => "operating.supply-pressure-pa".into(),
                "lubricant.bulk-modulus-pa" => "operating.bulk-modulus-pa".into(),
                "restrictor.density-kg-m3" => "operating.density-kg-m3".into(),
                k => k.to_string(),
            };
            rule(&key, r)
        }
        _ => rule("bearing", text),
    }
}

fn recess_count(n: i64) -> Result<usize, ConfigError> {
    if !(1..=MAX_RECESSES).contains(&n) {
        return Err(rule(
            "bearing.recesses.count",
            format!("must be between 1 and {MAX_RECESSES}, got {n}"),
        ));
    }
    Ok(n as usize)
}

/// The recess rules that the messages of the geometry do not spell as the config does
/// (`supply_off`: every supply pressure of the table is 0, where recesses over the full
/// length, axial grooves at ambient pressure, are allowed).
fn recesses(r: &RawRecesses, n: usize, supply_off: bool) -> Result<(), ConfigError> {
    let pitch = 360.0 / n as f64;
    if !(r.arc_deg > 0.0) || !(r.arc_deg < pitch) {
        return Err(rule(
            "bearing.recesses.arc-deg",
            format!(
                "{n} recesses of {} deg overlap or leave no land between them: the arc must be positive and below the pitch 360/count = {} deg",
                num(r.arc_deg),
                num(pitch)
            ),
        ));
    }
    let full_length_allowed = supply_off && r.length_fraction == 1.0;
    let with_land = r.length_fraction > 0.0 && r.length_fraction < 1.0;
    if !(with_land || full_length_allowed) {
        return Err(rule(
            "bearing.recesses.length-fraction",
            format!(
                "must lie in (0, 1): a supplied recess must leave an axial land to the bearing ends (1, axial grooves, only with the supply off: every supply pressure 0), got {}",
                num(r.length_fraction)
            ),
        ));
    }
    if !r.first_center_deg.is_finite() {
        return Err(rule("bearing.recesses.first-center-deg", "must be finite"));
    }
    DEPTH_M.check("bearing.recesses.depth-m", r.depth_m)
}

/// The restrictor: by its design pressure ratio, or physically.
fn restrictor(r: &RawRestrictor, density: Option<f64>) -> Result<Restrictor, ConfigError> {
    let key = |k: &str| format!("bearing.restrictor.{k}");
    let physical =
        r.diameter_m.is_some() || r.length_m.is_some() || r.discharge_coefficient.is_some();
    if let Some(beta) = r.design_pressure_ratio {
        if physical {
            return Err(rule(
                &key("design-pressure-ratio"),
                "give the design pressure ratio or the physical restrictor (diameter-m, ...), not both",
            ));
        }
        if !(beta > 0.0 && beta < 1.0) {
            return Err(rule(
                &key("design-pressure-ratio"),
                format!(
                    "beta = P_recess / P_supply must lie in (0, 1), got {}",
                    num(beta)
                ),
            ));
        }
        let kind = match r.kind {
            RawKind::Capillary => RestrictorKind::Capillary,
            RawKind::Orifice => RestrictorKind::Orifice,
        };
        return Ok(Restrictor::Design {
            kind,
            pressure_ratio: beta,
        });
    }
    let need = |name: &str, v: Option<f64>| {
        let v = v.ok_or_else(|| {
            rule(
                &key(name),
                "missing: give design-pressure-ratio or the physical restrictor",
            )
        })?;
        Ok::<f64, ConfigError>(v)
    };
    match r.kind {
        RawKind::Capillary => {
            if r.discharge_coefficient.is_some() {
                return Err(rule(&key("discharge-coefficient"), "only for an orifice"));
            }
            let d = need("diameter-m", r.diameter_m)?;
            let l = need("length-m", r.length_m)?;
            RESTRICTOR_SIZE_M.check(&key("diameter-m"), d)?;
            RESTRICTOR_SIZE_M.check(&key("length-m"), l)?;
            Ok(Restrictor::Capillary {
                diameter_m: d,
                length_m: l,
            })
        }
        RawKind::Orifice => {
            if r.length_m.is_some() {
                return Err(rule(&key("length-m"), "only for a capillary"));
            }
            let d = need("diameter-m", r.diameter_m)?;
            let cd = need("discharge-coefficient", r.discharge_coefficient)?;
            RESTRICTOR_SIZE_M.check(&key("diameter-m"), d)?;
            if !(cd > 0.0 && cd <= 1.0) {
                return Err(rule(
                    &key("discharge-coefficient"),
                    format!("must lie in (0, 1], got {}", num(cd)),
                ));
            }
            let Some(rho) = density else {
                return Err(rule(
                    "operating.density-kg-m3",
                    "an orifice restrictor (flow ~ sqrt(2 dP / rho)) needs the lubricant density",
                ));
            };
            DENSITY_KG_M3.check("operating.density-kg-m3", rho)?;
            Ok(Restrictor::Orifice {
                diameter_m: d,
                discharge_coefficient: cd,
                density_kg_m3: Some(rho),
            })
        }
    }
}

/// The supply pressure a designed restrictor is sized at, and the axis (empty: none).
/// `operating.supply-pressure-pa` alone is the table's one supply pressure; with the axis
/// `sweep.supply-pressure-pa` it is only the design pressure (default: the axis's first
/// value).
fn supply(s: &Section, single: Option<f64>) -> Result<(f64, Vec<f64>), ConfigError> {
    let positive = |key: &str, p: f64| {
        if p == 0.0 {
            return Ok(());
        }
        SUPPLY_PRESSURE_PA.check(key, p)
    };
    if let Some(p) = single {
        positive("operating.supply-pressure-pa", p)?;
    }
    let axis = match &s.raw.sweep.supply_pressure_pa {
        Some(v) => {
            let key = "sweep.supply-pressure-pa";
            let v = common::axis(key, v, Range::Finite)?;
            v.iter().try_for_each(|&p| positive(key, p))?;
            v
        }
        None => Vec::new(),
    };
    match (single, axis.first()) {
        (Some(p), _) => Ok((p, axis)),
        (None, Some(&p)) => Ok((p, axis)),
        (None, None) => Err(rule(
            "operating.supply-pressure-pa",
            "missing: give the supply pressure (Pa, gauge) or the axis sweep.supply-pressure-pa",
        )),
    }
}

/// What a table at rest cannot hold: groups scaled by the speed, frequencies.
fn rest_rules(s: &Section) -> Result<(), ConfigError> {
    let sw = &s.raw.sweep;
    for (key, given) in [
        ("sweep.sommerfeld", sw.sommerfeld.is_some()),
        ("sweep.load-n", sw.load_n.is_some()),
        ("sweep.frequency-ratio", sw.frequency_ratio.is_some()),
    ] {
        if given {
            return Err(rule(
                key,
                "not available at rest (operating.speed-rpm = 0): a hydrostatic table is over sweep.eccentricity, with the coefficients at zero frequency or at the excitation frequencies of sweep.frequency-hz",
            ));
        }
    }
    Ok(())
}

/// Axes and sections of other families.
fn no_other_axes(s: &Section) -> Result<(), ConfigError> {
    let sw = &s.raw.sweep;
    if s.raw.sweep.chamber_pressure_pa.is_some() {
        return Err(rule(
            "sweep.chamber-pressure-pa",
            "not read by a multirecess bearing",
        ));
    }
    if s.raw.active_pockets.is_none() {
        for (key, given) in [
            ("sweep.gain-p", sw.gain_p.is_some()),
            ("sweep.gain-d", sw.gain_d.is_some()),
            ("sweep.gain-cross", sw.gain_cross.is_some()),
            ("sweep.gain-pressure", sw.gain_pressure.is_some()),
            ("sweep.gain-sets", sw.gain_sets.is_some()),
        ] {
            if given {
                return Err(rule(key, "only with an [active] section (active pockets)"));
            }
        }
    }
    if s.raw
        .operating
        .as_ref()
        .is_some_and(|o| o.pad_thickness_m != 0.0)
    {
        return Err(rule(
            "operating.pad-thickness-m",
            "not read by a multirecess bearing",
        ));
    }
    Ok(())
}

fn description(b: &MultirecessBearing, r: &RawRestrictor) -> String {
    let kind = match r.kind {
        RawKind::Capillary => "capillary",
        RawKind::Orifice => "orifice",
    };
    let sizing = match r.design_pressure_ratio {
        Some(beta) => format!("sized for beta = {} (centred, at rest)", num(beta)),
        None => "given physically".into(),
    };
    format!(
        "multirecess hybrid journal bearing, {} recesses of {} deg over {} of the length, {} m deep, first centred at {} deg from the load line; {kind} restrictors {sizing}",
        b.recess_count,
        num(b.arc.to_degrees()),
        num(b.length_fraction),
        num(b.depth_m),
        num(b.first_center.to_degrees()),
    )
}
