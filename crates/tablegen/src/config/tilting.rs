//! The `[bearing]` table of tilting-pad journal bearings (`type = "tilting-pad"`): pads,
//! pivots (rigid, flexible, chamber), pad mass and inertia, per-pad overrides, and the
//! chamber-pressure axis; `[active]` attaches the actuation to the pads.

use super::{active, common, ranges, rule, ConfigError, Section};
use crate::family::tilting::TiltingPad;
use crate::family::Family;
use crate::number::num;
use bearing_geometry::{Pad, Physical, Pivot, TiltingPadBearing};
use serde::Deserialize;
use std::sync::Arc;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawTilting {
    #[serde(rename = "type")]
    _kind: String,
    length_to_diameter: f64,
    pads: Option<RawPads>,
    #[serde(default, deserialize_with = "strict_pivot")]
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

fn half() -> f64 {
    0.5
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawPadOverride {
    /// Pad number, from 1.
    pad: i64,
    preload: Option<f64>,
    #[serde(default, deserialize_with = "strict_pivot")]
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

/// The keys each pivot type takes (serde does not refuse unknown keys of an internally
/// tagged enum, so a pivot table is checked here before it is read).
const PIVOT_KEYS: &[(&str, &[&str])] = &[
    ("rigid", &["type"]),
    (
        "flexible",
        &["type", "stiffness-n-per-m", "damping-n-s-per-m"],
    ),
    (
        "chamber",
        &[
            "type",
            "membrane-stiffness-n-per-m",
            "area-m2",
            "pressure-pa",
            "pressurized-pads",
        ],
    ),
];

/// A pivot table whose every key belongs to its type.
fn strict_pivot<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<RawPivot>, D::Error> {
    use serde::de::Error;
    let table = toml::Table::deserialize(d)?;
    if let Some(toml::Value::String(kind)) = table.get("type") {
        if let Some((_, keys)) = PIVOT_KEYS.iter().find(|(k, _)| k == kind) {
            if let Some(bad) = table.keys().find(|k| !keys.contains(&k.as_str())) {
                let list = keys.iter().map(|k| format!("`{k}`")).collect::<Vec<_>>();
                return Err(D::Error::custom(format!(
                    "unknown field `{bad}` of a pivot of type \"{kind}\", expected one of {}",
                    list.join(", ")
                )));
            }
        }
    }
    toml::Value::Table(table)
        .try_into()
        .map(Some)
        .map_err(|e: toml::de::Error| D::Error::custom(e.message()))
}

/// Validated `pads`: count, arc, offset, preload and the first pivot's angle (deg).
struct Pads {
    count: usize,
    arc_deg: f64,
    offset: f64,
    preload: f64,
    first_pivot_deg: f64,
}

fn pads(p: &RawPads) -> Result<Pads, ConfigError> {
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
                num(p.arc_deg)
            ),
        ));
    }
    if !(0.0..=1.0).contains(&p.offset) {
        return Err(rule(
            "bearing.pads.offset",
            format!("must be in [0, 1], got {}", num(p.offset)),
        ));
    }
    if !(0.0..1.0).contains(&p.preload) {
        return Err(rule(
            "bearing.pads.preload",
            format!("must be in [0, 1), got {}", num(p.preload)),
        ));
    }
    let first_pivot_deg = match (p.load, p.first_pivot_deg) {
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
    Ok(Pads {
        count: p.count as usize,
        arc_deg: p.arc_deg,
        offset: p.offset,
        preload: p.preload,
        first_pivot_deg,
    })
}

fn non_negative(key: &str, v: f64) -> Result<f64, ConfigError> {
    if !(v >= 0.0) || !v.is_finite() {
        return Err(rule(
            key,
            format!("must be finite and >= 0, got {}", num(v)),
        ));
    }
    Ok(v)
}

/// Apply `pad-overrides`; returns each pad's moment of inertia about its centre of mass.
fn overrides(
    b: &RawTilting,
    bearing: &mut TiltingPadBearing,
    count: usize,
) -> Result<Vec<f64>, ConfigError> {
    let mut inertia_cg = vec![b.pad_inertia_kg_m2; bearing.pads.len()];
    for (k, o) in b.pad_overrides.iter().flatten().enumerate() {
        let key = format!("bearing.pad-overrides[{k}]");
        if o.pad < 1 || o.pad as usize > count {
            return Err(rule(
                &format!("{key}.pad"),
                format!("pad numbers run from 1 to {count}, got {}", o.pad),
            ));
        }
        let pad = &mut bearing.pads[(o.pad - 1) as usize];
        if let Some(m) = o.preload {
            if !(0.0..1.0).contains(&m) {
                return Err(rule(
                    &format!("{key}.preload"),
                    format!("must be in [0, 1), got {}", num(m)),
                ));
            }
            pad.preload = m;
        }
        if let Some(raw) = &o.pivot {
            pad.pivot = pivot_of(raw, &format!("{key}.pivot"))?;
        }
        if let Some(m) = o.mass_kg {
            pad.mass_kg = non_negative(&format!("{key}.mass-kg"), m)?;
        }
        if let Some(i) = o.inertia_kg_m2 {
            inertia_cg[(o.pad - 1) as usize] = non_negative(&format!("{key}.inertia-kg-m2"), i)?;
        }
    }
    Ok(inertia_cg)
}

/// Which pads' chambers are pressurized (default all); the others keep their membrane at
/// zero pressure.
fn pressurized(
    b: &RawTilting,
    bearing: &mut TiltingPadBearing,
    count: usize,
) -> Result<Vec<bool>, ConfigError> {
    let on: Vec<bool> = match b.pivot.as_ref() {
        Some(RawPivot::Chamber {
            pressurized_pads: Some(list),
            ..
        }) => {
            let mut v = vec![false; count];
            for &k in list {
                if k < 1 || k as usize > count {
                    return Err(rule(
                        "bearing.pivot.pressurized-pads",
                        format!("pad numbers run from 1 to {count}, got {k}"),
                    ));
                }
                v[(k - 1) as usize] = true;
            }
            v
        }
        _ => vec![true; count],
    };
    for (pad, on) in bearing.pads.iter_mut().zip(&on) {
        if let Pivot::Chamber { pressure_pa, .. } = &mut pad.pivot {
            if !on {
                *pressure_pa = 0.0;
            }
        }
    }
    Ok(on)
}

/// The physical bearing where the pads need one (mass, inertia, moving pivots), with the
/// moments of inertia moved to the pivots.
fn physical(
    s: &Section,
    bearing: &mut TiltingPadBearing,
    inertia_cg: &[f64],
) -> Result<(), ConfigError> {
    let needs_physical = bearing
        .pads
        .iter()
        .any(|p| p.moves_radially() || p.mass_kg > 0.0)
        || inertia_cg.iter().any(|&i| i > 0.0);
    let op = s.operating;
    let has_speed = op.is_some_and(|o| o.speed_rpm.is_some()) || s.raw.sweep.speed_rpm.is_some();
    if needs_physical && !(op.is_some() && has_speed) {
        return Err(rule(
            "operating",
            "pad mass or inertia and flexible or chamber pivots need [operating] diameter-m, clearance-m, viscosity-pa-s, speed-rpm",
        ));
    }
    let Some(op) = op else {
        return Ok(());
    };
    // A table over speed: the first speed here (each speed's models set their own).
    let speed = op.speed_rpm.or_else(|| s.first_speed());
    let ph = op.physical(speed);
    // Moment of inertia about the pivot: about the centre of mass plus m d^2, d from the
    // centroid of the pad (a thick circular arc) to the pivot on its back.
    for (pad, icg) in bearing.pads.iter_mut().zip(inertia_cg) {
        pad.inertia_kg_m2 = icg + pad.mass_kg * pivot_distance_sq(pad, &ph);
    }
    bearing.physical = Some(ph);
    Ok(())
}

fn description(p: &Pads, lock_tilt: bool) -> String {
    let pitch = 360.0 / p.count as f64;
    let first = p.first_pivot_deg;
    let load = if first == 0.0 {
        "load on pad".to_string()
    } else if (first - 0.5 * pitch).abs() < 1e-12 {
        "load between pads".to_string()
    } else {
        format!("first pivot at {first} deg")
    };
    format!(
        "tilting-pad, {} pads of {} deg, offset {}, preload {}, {load}{}",
        p.count,
        p.arc_deg,
        p.offset,
        p.preload,
        if lock_tilt { ", tilt locked" } else { "" }
    )
}

/// `type = "tilting-pad"`.
pub fn read(s: &Section) -> Result<Arc<dyn Family>, ConfigError> {
    let b: RawTilting = s.bearing_as()?;
    let p = pads(b.pads.as_ref().ok_or_else(|| {
        rule(
            "bearing.pads",
            "a tilting-pad bearing needs pads = { count, arc-deg, ... }",
        )
    })?)?;
    let pivot = pivot_of(
        b.pivot.as_ref().unwrap_or(&RawPivot::Rigid),
        "bearing.pivot",
    )?;
    non_negative("bearing.pad-mass-kg", b.pad_mass_kg)?;
    non_negative("bearing.pad-inertia-kg-m2", b.pad_inertia_kg_m2)?;
    let mut bearing = TiltingPadBearing::equal_pads(
        b.length_to_diameter,
        p.count,
        p.arc_deg,
        p.offset,
        p.preload,
        p.first_pivot_deg,
        pivot,
        b.pad_mass_kg,
        0.0,
    )
    .map_err(|e| rule("bearing.pads", e.to_string()))?;
    bearing.lock_tilt = b.lock_tilt;
    let inertia_cg = overrides(&b, &mut bearing, p.count)?;
    physical(s, &mut bearing, &inertia_cg)?;
    let pressurized = pressurized(&b, &mut bearing, p.count)?;
    let chamber_pressure_pa = match (&s.raw.sweep.chamber_pressure_pa, pivot) {
        (Some(v), Pivot::Chamber { .. }) => {
            let key = "sweep.chamber-pressure-pa";
            let values = common::axis(key, v, common::Range::Finite)?;
            ranges::CHAMBER_PRESSURE_PA.check_all(key, &values)?;
            values
        }
        (Some(_), _) => {
            return Err(rule(
                "sweep.chamber-pressure-pa",
                "only with bearing.pivot type = \"chamber\"",
            ))
        }
        (None, _) => Vec::new(),
    };
    let supply_pressure_pa = match &s.raw.active {
        Some(a) => active::on_pads(s, a, &mut bearing, p.arc_deg)?,
        None => {
            active::no_gain_axes(s.raw)?;
            Vec::new()
        }
    };
    if super::operating::turns_y_to_x(s.operating) {
        crate::family::tilting::mirror(&mut bearing);
    }
    bearing
        .validate()
        .map_err(|e| rule("bearing", e.to_string()))?;
    Ok(Arc::new(TiltingPad {
        bearing,
        chamber_pressure_pa,
        pressurized,
        supply_pressure_pa,
        description: description(&p, b.lock_tilt),
    }))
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
                    format!("must be positive, got {}", num(*stiffness_n_per_m)),
                ));
            }
            if !(*damping_n_s_per_m >= 0.0) || !damping_n_s_per_m.is_finite() {
                return Err(rule(
                    &format!("{key}.damping-n-s-per-m"),
                    format!("must be >= 0, got {}", num(*damping_n_s_per_m)),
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
                    format!("must be positive, got {}", num(*membrane_stiffness_n_per_m)),
                ));
            }
            ranges::CHAMBER_AREA_M2.check(&format!("{key}.area-m2"), *area_m2)?;
            ranges::CHAMBER_PRESSURE_PA.check(&format!("{key}.pressure-pa"), *pressure_pa)?;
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
