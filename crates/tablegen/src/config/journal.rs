//! The `[bearing]` table of fixed-geometry journal bearings: `type = "plain"` (360-degree,
//! axially grooved or partial arc) and `type = "lobed"`. With `[active]`, the lands become
//! locked pads that carry the actuation (`on_lands`).

use super::{active, operating, rule, ConfigError, Section};
use crate::family::journal::Journal;
use crate::family::tilting::TiltingPad;
use crate::family::Family;
use crate::number::num;
use bearing_geometry::{JournalBearing, Pivot, TiltingPadBearing};
use serde::Deserialize;
use std::sync::Arc;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawPlain {
    #[serde(rename = "type")]
    _kind: String,
    length_to_diameter: f64,
    grooves: Option<RawGrooves>,
    partial_arc: Option<RawPartialArc>,
    #[serde(default)]
    inlet: RawInlet,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawLobed {
    #[serde(rename = "type")]
    _kind: String,
    length_to_diameter: f64,
    grooves: Option<RawGrooves>,
    lobes: Option<RawLobes>,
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

/// Validated grooves.
#[derive(Debug, Clone, Copy)]
pub struct Grooves {
    pub count: usize,
    pub width_deg: f64,
    pub first_center_deg: f64,
    pub pressure: f64,
}

fn grooves(g: &RawGrooves) -> Result<Grooves, ConfigError> {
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
                num(g.width_deg)
            ),
        ));
    }
    if !g.first_center_deg.is_finite() {
        return Err(rule("bearing.grooves.first-center-deg", "must be finite"));
    }
    if !(g.pressure >= 0.0) || !g.pressure.is_finite() {
        return Err(rule(
            "bearing.grooves.pressure",
            format!("must be finite and >= 0, got {}", num(g.pressure)),
        ));
    }
    Ok(Grooves {
        count: g.count as usize,
        width_deg: g.width_deg,
        first_center_deg: g.first_center_deg,
        pressure: g.pressure,
    })
}

fn no_tilting_pad_axes(s: &Section) -> Result<(), ConfigError> {
    if s.raw.sweep.chamber_pressure_pa.is_some() {
        return Err(rule(
            "sweep.chamber-pressure-pa",
            "only for type = \"tilting-pad\"",
        ));
    }
    Ok(())
}

/// The family of a fixed-geometry bearing, or of its lands as locked pads with `[active]`.
fn family(
    s: &Section,
    bearing: JournalBearing,
    description: String,
    lands: Option<(Grooves, f64, f64)>,
) -> Result<Arc<dyn Family>, ConfigError> {
    no_tilting_pad_axes(s)?;
    let mut bearing = bearing;
    if operating::turns_y_to_x(s.operating) {
        crate::family::journal::mirror(&mut bearing);
    }
    match (&s.raw.active, lands) {
        (None, _) => {
            active::no_gain_axes(s.raw)?;
            Ok(Arc::new(Journal {
                bearing,
                description,
            }))
        }
        (Some(_), None) => Err(rule(
            "active",
            "active lubrication of a fixed-geometry bearing needs its lands: give bearing.grooves (an ungrooved 360-degree or partial-arc bearing is not supported)",
        )),
        (Some(a), Some((g, preload, offset))) => {
            on_lands(s, a, &g, preload, offset, bearing.length_to_diameter, description)
        }
    }
}

/// `type = "plain"`.
pub fn read_plain(s: &Section) -> Result<Arc<dyn Family>, ConfigError> {
    let b: RawPlain = s.bearing_as()?;
    let ld = b.length_to_diameter;
    let g = b.grooves.as_ref().map(grooves).transpose()?;
    if b.inlet != RawInlet::None && (g.is_some() || b.partial_arc.is_some()) {
        return Err(rule(
            "bearing.inlet",
            "only for an ungrooved plain 360-degree bearing (no grooves, no partial-arc)",
        ));
    }
    let (bearing, description) = match (g, &b.partial_arc) {
        (Some(_), Some(_)) => {
            return Err(rule(
                "bearing.partial-arc",
                "cannot be combined with bearing.grooves",
            ))
        }
        (Some(g), None) => (
            JournalBearing::grooved(
                ld,
                g.count,
                g.width_deg,
                g.first_center_deg,
                g.pressure,
                0.0,
                0.5,
            )
            .map_err(|e| rule("bearing.grooves", e.to_string()))?,
            format!("plain, {} axial grooves", g.count),
        ),
        (None, Some(a)) => {
            if !(a.arc_deg > 0.0) || !(a.arc_deg < 360.0) {
                return Err(rule(
                    "bearing.partial-arc.arc-deg",
                    format!("must be in (0, 360), got {}", num(a.arc_deg)),
                ));
            }
            if !a.center_deg.is_finite() {
                return Err(rule("bearing.partial-arc.center-deg", "must be finite"));
            }
            (
                JournalBearing::partial_arc(ld, a.center_deg, a.arc_deg)
                    .map_err(|e| rule("bearing.partial-arc", e.to_string()))?,
                format!("partial arc of {} deg", a.arc_deg),
            )
        }
        (None, None) if b.inlet == RawInlet::MaxFilm => (
            JournalBearing::plain_max_film_inlet(ld)
                .map_err(|e| rule("bearing.length-to-diameter", e.to_string()))?,
            "plain 360-degree, film starting at the section of largest film".to_string(),
        ),
        (None, None) => (
            JournalBearing::plain(ld)
                .map_err(|e| rule("bearing.length-to-diameter", e.to_string()))?,
            "plain 360-degree, periodic film".to_string(),
        ),
    };
    family(s, bearing, description, g.map(|g| (g, 0.0, 0.5)))
}

/// `type = "lobed"`: one lobe between each pair of grooves.
pub fn read_lobed(s: &Section) -> Result<Arc<dyn Family>, ConfigError> {
    let b: RawLobed = s.bearing_as()?;
    let g = b
        .grooves
        .as_ref()
        .ok_or_else(|| {
            rule(
                "bearing.grooves",
                "a lobed bearing needs grooves (one lobe between each pair)",
            )
        })
        .and_then(grooves)?;
    let l = b.lobes.as_ref().ok_or_else(|| {
        rule(
            "bearing.lobes",
            "a lobed bearing needs lobes = { preload, offset }",
        )
    })?;
    if !(0.0..1.0).contains(&l.preload) {
        return Err(rule(
            "bearing.lobes.preload",
            format!("must be in [0, 1), got {}", num(l.preload)),
        ));
    }
    if !(0.0..=1.0).contains(&l.offset) {
        return Err(rule(
            "bearing.lobes.offset",
            format!("must be in [0, 1], got {}", num(l.offset)),
        ));
    }
    let bearing = JournalBearing::grooved(
        b.length_to_diameter,
        g.count,
        g.width_deg,
        g.first_center_deg,
        g.pressure,
        l.preload,
        l.offset,
    )
    .map_err(|e| rule("bearing.lobes", e.to_string()))?;
    let description = format!(
        "{}-lobe, preload {}, offset {}",
        g.count, l.preload, l.offset
    );
    family(s, bearing, description, Some((g, l.preload, l.offset)))
}

/// Active lubrication of a grooved or lobed bearing: its lands as locked pads (the same
/// films: tests/tilting.rs shows locked pads equal the lobed bearing), with the orifices
/// and valves on them.
fn on_lands(
    s: &Section,
    a: &active::RawActive,
    g: &Grooves,
    preload: f64,
    offset: f64,
    ld: f64,
    description: String,
) -> Result<Arc<dyn Family>, ConfigError> {
    if g.pressure != 0.0 {
        return Err(rule(
            "bearing.grooves.pressure",
            "must be 0 with [active] (the lands are solved with ambient edges)",
        ));
    }
    if a.feeds_chambers() {
        return Err(rule(
            "active.actuator",
            "\"chambers\" needs tilting pads on chamber pivots",
        ));
    }
    let pitch = 360.0 / g.count as f64;
    let arc = pitch - g.width_deg;
    let first = g.first_center_deg + 0.5 * g.width_deg + offset * arc;
    let mut pads = TiltingPadBearing::equal_pads(
        ld,
        g.count,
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
    let supply_pressure_pa = active::on_pads(s, a, &mut pads, arc)?;
    if operating::turns_y_to_x(s.operating) {
        crate::family::tilting::mirror(&mut pads);
    }
    pads.validate()
        .map_err(|e| rule("bearing", e.to_string()))?;
    Ok(Arc::new(TiltingPad {
        bearing: pads,
        chamber_pressure_pa: Vec::new(),
        pressurized: vec![false; g.count],
        supply_pressure_pa,
        description: format!(
            "{description}; lands numbered from the first groove as pads 1..{} (solved as locked pads) with active lubrication",
            g.count
        ),
    }))
}
