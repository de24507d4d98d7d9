//! The `[bearing]` table of a thrust bearing (`type = "thrust-pad"`, issue 13), validated
//! into [`ThrustBearing`]:
//!
//! ```toml
//! [bearing]
//! type = "thrust-pad"
//! pads = { count = 8, arc-deg = 36.0, inner-radius-m = 0.06, outer-radius-m = 0.12 }
//! support = { type = "tilting", pivot-radial = 0.5, pivot-circumferential = 0.6, pivot = "point" }
//! # or { type = "taper-land", taper-m = 20e-6, land-fraction = 0.2 }
//! # or { type = "step", step-m = 15e-6, step-fraction = 0.7 }
//! ```
//!
//! Fractions are of the pad's radial width from the inner radius and of its arc from the
//! leading edge. `pockets = [{ radial = [a, b], circumferential = [c, d], depth-m }]` (the
//! same on every pad, strictly inside it, not overlapping); a pocket with
//! `supply-pressure-pa` and `restrictor = { type = "capillary" | "orifice", diameter-m,
//! length-m | discharge-coefficient }` or `{ type, design-pressure-ratio, design-film-m }` is
//! fed (jacking, hybrid: `bearing_geometry::thrust::feed`; an orifice reads
//! `operating.density-kg-m3`). A tilting support takes `pivot-stiffness-n-per-m`,
//! `pad-mass-kg` and `pad-inertia-kg-m2` (`bearing_geometry::thrust::support`).
//!
//! The rest of a thrust config ([`read`]): `[operating]` gives the lubricant
//! (`viscosity-pa-s`; no `diameter-m` or `clearance-m`, the geometry is in `[bearing]`), the
//! points are `sweep.speed-rpm` (or `operating.speed-rpm`; 0, at rest, only with fed
//! pockets, and then `sweep.frequency-hz`) x `sweep.load-n`, the excitation
//! `sweep.frequency-ratio` or `sweep.frequency-hz` (positive: the tilts are condensed at a
//! nonzero frequency), and `solver.grid` is the nodes per pad (circumferential x radial,
//! `axial` in the key). Rotation y-to-x and pad thickness are refused (not modelled).

use super::{rule, ConfigError, Section};
use crate::family::thrust::ThrustPads;
use crate::family::Family;
use crate::number::num;
use bearing_geometry::thrust::{
    PadDynamics, PivotKind, Pocket, PocketFeed, Restrictor, RestrictorKind, Support, ThrustBearing,
};
use serde::Deserialize;
use std::sync::Arc;

/// Most pads.
pub const MAX_PADS: i64 = 36;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawThrust {
    #[serde(rename = "type")]
    _kind: String,
    pads: RawPads,
    support: RawSupport,
    #[serde(default)]
    pockets: Vec<RawPocket>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawPocket {
    radial: [f64; 2],
    circumferential: [f64; 2],
    depth_m: f64,
    supply_pressure_pa: Option<f64>,
    restrictor: Option<RawRestrictor>,
}

#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
enum RawKind {
    Capillary,
    Orifice,
}

/// A fed pocket's restrictor: the multirecess keys, and `design-film-m` (the level film at
/// rest at which a design pressure ratio holds).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawRestrictor {
    #[serde(rename = "type")]
    kind: RawKind,
    design_pressure_ratio: Option<f64>,
    design_film_m: Option<f64>,
    diameter_m: Option<f64>,
    length_m: Option<f64>,
    discharge_coefficient: Option<f64>,
}

/// A validated thrust `[bearing]`: the pads and their pockets.
#[derive(Debug, Clone, PartialEq)]
pub struct ThrustConfig {
    pub bearing: ThrustBearing,
    pub pockets: Vec<Pocket>,
    /// Tilting pads: pivot stiffness, pad mass and inertia (default rigid, massless).
    pub dynamics: PadDynamics,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
struct RawPads {
    count: i64,
    arc_deg: f64,
    inner_radius_m: f64,
    outer_radius_m: f64,
}

#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
enum RawPivot {
    Point,
    Line,
}

#[derive(Debug, Deserialize)]
#[serde(tag = "type", rename_all = "kebab-case", deny_unknown_fields)]
enum RawSupport {
    #[serde(rename_all = "kebab-case")]
    Tilting {
        pivot_radial: f64,
        pivot_circumferential: f64,
        pivot: RawPivot,
        pivot_stiffness_n_per_m: Option<f64>,
        pad_mass_kg: Option<f64>,
        pad_inertia_kg_m2: Option<f64>,
    },
    #[serde(rename_all = "kebab-case")]
    TaperLand { taper_m: f64, land_fraction: f64 },
    #[serde(rename_all = "kebab-case")]
    Step { step_m: f64, step_fraction: f64 },
}

/// The thrust family of a config (see the module doc).
pub fn read(section: &Section) -> Result<Arc<dyn Family>, ConfigError> {
    let density = section.raw.operating.as_ref().and_then(|o| o.density_kg_m3);
    let config = bearing_with(section.bearing, density)?;
    let Some(op) = section.operating else {
        return Err(rule(
            "operating",
            "a thrust bearing is physical: give [operating] viscosity-pa-s (and sweep.speed-rpm, sweep.load-n)",
        ));
    };
    let sweep = &section.raw.sweep;
    for (key, given) in [
        ("sweep.eccentricity", sweep.eccentricity.is_some()),
        ("sweep.sommerfeld", sweep.sommerfeld.is_some()),
    ] {
        if given {
            return Err(rule(
                key,
                "a thrust table is over sweep.speed-rpm x sweep.load-n (journal axes are not read)",
            ));
        }
    }
    if sweep.load_n.is_none() {
        return Err(rule(
            "sweep.load-n",
            "a thrust table is over sweep.speed-rpm x sweep.load-n: give the loads (N)",
        ));
    }
    for (key, values) in [
        ("sweep.frequency-ratio", &sweep.frequency_ratio),
        ("sweep.frequency-hz", &sweep.frequency_hz),
    ] {
        if let Some(v) = values.iter().flatten().find(|&&v| !(v > 0.0)) {
            return Err(rule(
                key,
                format!(
                    "must be positive for a thrust bearing (the pad tilts are condensed at a nonzero frequency), got {}",
                    num(*v)
                ),
            ));
        }
    }
    if op.rotation != super::Rotation::XToY {
        return Err(rule(
            "operating.rotation",
            "a thrust bearing turns from x towards y (the other direction is the mirrored pad layout, not modelled)",
        ));
    }
    if op.pad_thickness_m != 0.0 {
        return Err(rule(
            "operating.pad-thickness-m",
            "is not read by a thrust bearing",
        ));
    }
    let fed = config.pockets.iter().any(|p| p.feed.is_some());
    let rest = super::operating::at_rest(section.raw)
        || sweep.speed_rpm.iter().flatten().any(|&n| n == 0.0);
    if rest && !fed {
        return Err(rule(
            "operating.speed-rpm",
            "a thrust pad at rest (speed 0) carries load only through fed pockets: give a pocket supply-pressure-pa and restrictor, or positive speeds",
        ));
    }
    if rest && sweep.frequency_hz.is_none() {
        return Err(rule(
            "sweep.frequency-hz",
            "rows at rest (speed 0) have no frequency ratio: give the excitation in sweep.frequency-hz",
        ));
    }
    let mut family = ThrustPads::new(config, op.viscosity_pa_s);
    family.speeds_include_rest = rest;
    family.frequency_hz = sweep.frequency_hz.clone().unwrap_or_default();
    Ok(Arc::new(family))
}

/// The thrust bearing of a `[bearing]` table; every rule names its key.
pub fn bearing(table: &toml::Table) -> Result<ThrustConfig, ConfigError> {
    bearing_with(table, None)
}

/// The same with the lubricant's density (`operating.density-kg-m3`, for orifices).
pub fn bearing_with(
    table: &toml::Table,
    density: Option<f64>,
) -> Result<ThrustConfig, ConfigError> {
    let raw: RawThrust = toml::Value::Table(table.clone())
        .try_into()
        .map_err(|e: toml::de::Error| ConfigError::Parse(format!("[bearing]: {}", e.message())))?;
    let mut pockets = Vec::new();
    for (k, p) in raw.pockets.iter().enumerate() {
        let key = |s: &str| format!("bearing.pockets[{k}].{s}");
        for (name, [a, b]) in [("radial", p.radial), ("circumferential", p.circumferential)] {
            if !(a > 0.0 && b < 1.0 && b > a) {
                return Err(rule(
                    &key(name),
                    format!(
                        "[{}, {}] must satisfy 0 < a < b < 1 (inside the pad)",
                        num(a),
                        num(b)
                    ),
                ));
            }
        }
        if !(p.depth_m > 0.0) || !p.depth_m.is_finite() {
            return Err(rule(
                &key("depth-m"),
                format!("must be positive and finite, got {}", num(p.depth_m)),
            ));
        }
        let mut pocket = Pocket::new(p.radial, p.circumferential, p.depth_m)
            .map_err(|e| rule(&key("radial"), e.to_string()))?;
        if let Some(feed) = feed(p, density, &key)? {
            pocket = pocket.fed(feed);
        }
        if let Some(j) = pockets.iter().position(|q: &Pocket| q.overlaps(&pocket)) {
            return Err(rule(
                "bearing.pockets",
                format!("pockets {j} and {k} overlap"),
            ));
        }
        pockets.push(pocket);
    }
    let p = &raw.pads;
    if !(1..=MAX_PADS).contains(&p.count) {
        return Err(rule(
            "bearing.pads.count",
            format!("must be in [1, {MAX_PADS}], got {}", p.count),
        ));
    }
    let positive = |key: &str, v: f64| {
        if v > 0.0 && v.is_finite() {
            Ok(())
        } else {
            Err(rule(
                key,
                format!("must be positive and finite, got {}", num(v)),
            ))
        }
    };
    positive("bearing.pads.arc-deg", p.arc_deg)?;
    if p.arc_deg * p.count as f64 > 360.0 {
        return Err(rule(
            "bearing.pads.arc-deg",
            format!(
                "{} pads of {} deg do not fit in 360 deg",
                p.count,
                num(p.arc_deg)
            ),
        ));
    }
    positive("bearing.pads.inner-radius-m", p.inner_radius_m)?;
    positive("bearing.pads.outer-radius-m", p.outer_radius_m)?;
    if !(p.outer_radius_m > p.inner_radius_m) {
        return Err(rule(
            "bearing.pads.outer-radius-m",
            format!(
                "must exceed inner-radius-m ({} m), got {} m",
                num(p.inner_radius_m),
                num(p.outer_radius_m)
            ),
        ));
    }
    let open_fraction = |key: &str, v: f64| {
        if v > 0.0 && v < 1.0 {
            Ok(())
        } else {
            Err(rule(
                key,
                format!("must be in (0, 1) (inside the pad), got {}", num(v)),
            ))
        }
    };
    let mut dynamics = PadDynamics::default();
    let support = match raw.support {
        RawSupport::Tilting {
            pivot_radial,
            pivot_circumferential,
            pivot,
            pivot_stiffness_n_per_m,
            pad_mass_kg,
            pad_inertia_kg_m2,
        } => {
            dynamics = pad_dynamics(pivot_stiffness_n_per_m, pad_mass_kg, pad_inertia_kg_m2)?;
            open_fraction("bearing.support.pivot-radial", pivot_radial)?;
            open_fraction(
                "bearing.support.pivot-circumferential",
                pivot_circumferential,
            )?;
            Support::Tilting {
                radial: pivot_radial,
                circumferential: pivot_circumferential,
                pivot: match pivot {
                    RawPivot::Point => PivotKind::Point,
                    RawPivot::Line => PivotKind::Line,
                },
            }
        }
        RawSupport::TaperLand {
            taper_m,
            land_fraction,
        } => {
            positive("bearing.support.taper-m", taper_m)?;
            if !(0.0..1.0).contains(&land_fraction) {
                return Err(rule(
                    "bearing.support.land-fraction",
                    format!("must be in [0, 1), got {}", num(land_fraction)),
                ));
            }
            Support::TaperLand {
                taper_m,
                land_fraction,
            }
        }
        RawSupport::Step {
            step_m,
            step_fraction,
        } => {
            positive("bearing.support.step-m", step_m)?;
            open_fraction("bearing.support.step-fraction", step_fraction)?;
            Support::Step {
                step_m,
                step_fraction,
            }
        }
    };
    let bearing = ThrustBearing::new(
        p.count as usize,
        p.arc_deg.to_radians(),
        p.inner_radius_m,
        p.outer_radius_m,
        support,
    )
    .map_err(|e| rule("bearing", e.to_string()))?;
    Ok(ThrustConfig {
        bearing,
        pockets,
        dynamics,
    })
}

/// `support.pivot-stiffness-n-per-m` (N/m, positive; absent: rigid), `pad-mass-kg` (with an
/// elastic pivot only), `pad-inertia-kg-m2` (about the pivot, pitch and roll).
fn pad_dynamics(
    stiffness: Option<f64>,
    mass: Option<f64>,
    inertia: Option<f64>,
) -> Result<PadDynamics, ConfigError> {
    let key = |k: &str| format!("bearing.support.{k}");
    if let Some(k) = stiffness {
        if !(k > 0.0) || !k.is_finite() {
            return Err(rule(
                &key("pivot-stiffness-n-per-m"),
                format!(
                    "must be positive and finite (leave it out for a rigid pivot), got {}",
                    num(k)
                ),
            ));
        }
    }
    if mass.is_some() && stiffness.is_none() {
        return Err(rule(
            &key("pad-mass-kg"),
            "moves only on an elastic pivot: give pivot-stiffness-n-per-m",
        ));
    }
    for (name, v) in [("pad-mass-kg", mass), ("pad-inertia-kg-m2", inertia)] {
        if let Some(v) = v.filter(|v| !(*v >= 0.0) || !v.is_finite()) {
            return Err(rule(
                &key(name),
                format!("must be non-negative and finite, got {}", num(v)),
            ));
        }
    }
    PadDynamics::new(
        stiffness.unwrap_or(f64::INFINITY),
        mass.unwrap_or(0.0),
        inertia.unwrap_or(0.0),
    )
    .map_err(|e| rule(&key("pivot-stiffness-n-per-m"), e.to_string()))
}

/// A pocket's feed: `supply-pressure-pa` and `restrictor` together, or neither.
fn feed(
    p: &RawPocket,
    density: Option<f64>,
    key: &dyn Fn(&str) -> String,
) -> Result<Option<PocketFeed>, ConfigError> {
    let (ps, r) = match (p.supply_pressure_pa, &p.restrictor) {
        (None, None) => return Ok(None),
        (Some(_), None) => {
            return Err(rule(
                &key("restrictor"),
                "missing: a fed pocket (supply-pressure-pa) needs its restrictor { type = \"capillary\" | \"orifice\", ... }",
            ))
        }
        (None, Some(_)) => {
            return Err(rule(
                &key("supply-pressure-pa"),
                "missing: a pocket with a restrictor needs its supply pressure (Pa, gauge)",
            ))
        }
        (Some(ps), Some(r)) => (ps, r),
    };
    if !(ps > 0.0) || !ps.is_finite() {
        return Err(rule(
            &key("supply-pressure-pa"),
            format!("must be positive and finite, got {}", num(ps)),
        ));
    }
    let rk = |k: &str| key(&format!("restrictor.{k}"));
    let positive = |k: &str, v: Option<f64>| -> Result<f64, ConfigError> {
        match v {
            None => Err(rule(
                &rk(k),
                "missing: give design-pressure-ratio (with design-film-m) or the physical restrictor",
            )),
            Some(v) if v > 0.0 && v.is_finite() => Ok(v),
            Some(v) => Err(rule(&rk(k), format!("must be positive and finite, got {}", num(v)))),
        }
    };
    let physical =
        r.diameter_m.is_some() || r.length_m.is_some() || r.discharge_coefficient.is_some();
    let (restrictor, design) = if let Some(beta) = r.design_pressure_ratio {
        if physical {
            return Err(rule(
                &rk("design-pressure-ratio"),
                "give the design pressure ratio or the physical restrictor (diameter-m, ...), not both",
            ));
        }
        if !(beta > 0.0 && beta < 1.0) {
            return Err(rule(
                &rk("design-pressure-ratio"),
                format!(
                    "beta = P_pocket / P_supply must lie in (0, 1), got {}",
                    num(beta)
                ),
            ));
        }
        let film = positive("design-film-m", r.design_film_m)?;
        let kind = match r.kind {
            RawKind::Capillary => RestrictorKind::Capillary,
            RawKind::Orifice => RestrictorKind::Orifice,
        };
        (
            Restrictor::Design {
                kind,
                pressure_ratio: beta,
            },
            Some(film),
        )
    } else {
        if r.design_film_m.is_some() {
            return Err(rule(
                &rk("design-film-m"),
                "only with design-pressure-ratio",
            ));
        }
        match r.kind {
            RawKind::Capillary => {
                if r.discharge_coefficient.is_some() {
                    return Err(rule(&rk("discharge-coefficient"), "only for an orifice"));
                }
                let d = positive("diameter-m", r.diameter_m)?;
                let l = positive("length-m", r.length_m)?;
                (
                    Restrictor::Capillary {
                        diameter_m: d,
                        length_m: l,
                    },
                    None,
                )
            }
            RawKind::Orifice => {
                if r.length_m.is_some() {
                    return Err(rule(&rk("length-m"), "only for a capillary"));
                }
                let d = positive("diameter-m", r.diameter_m)?;
                let cd = positive("discharge-coefficient", r.discharge_coefficient)?;
                if cd > 1.0 {
                    return Err(rule(
                        &rk("discharge-coefficient"),
                        format!("must lie in (0, 1], got {}", num(cd)),
                    ));
                }
                let Some(rho) = density.filter(|d| *d > 0.0 && d.is_finite()) else {
                    return Err(rule(
                        "operating.density-kg-m3",
                        "an orifice restrictor (flow ~ sqrt(2 dP / rho)) needs the lubricant density (positive)",
                    ));
                };
                (
                    Restrictor::Orifice {
                        diameter_m: d,
                        discharge_coefficient: cd,
                        density_kg_m3: Some(rho),
                    },
                    None,
                )
            }
        }
    };
    PocketFeed::new(ps, restrictor, design)
        .map(Some)
        .map_err(|e| rule(&key("restrictor"), e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<ThrustBearing, ConfigError> {
        parse_all(text).map(|c| c.bearing)
    }

    fn parse_all(text: &str) -> Result<ThrustConfig, ConfigError> {
        let t: toml::Table = toml::from_str(text).unwrap();
        bearing(t["bearing"].as_table().unwrap())
    }

    const TILTING: &str = r#"
[bearing]
type = "thrust-pad"
pads = { count = 8, arc-deg = 36.0, inner-radius-m = 0.06, outer-radius-m = 0.12 }
support = { type = "tilting", pivot-radial = 0.5, pivot-circumferential = 0.6, pivot = "point" }
"#;

    #[test]
    fn reads_each_support() {
        let b = parse(TILTING).unwrap();
        assert_eq!(b.pads, 8);
        assert!((b.arc_rad - 36f64.to_radians()).abs() < 1e-15);
        assert_eq!(
            b.support,
            Support::Tilting {
                radial: 0.5,
                circumferential: 0.6,
                pivot: PivotKind::Point
            }
        );
        let taper = TILTING.replace(
            r#"{ type = "tilting", pivot-radial = 0.5, pivot-circumferential = 0.6, pivot = "point" }"#,
            r#"{ type = "taper-land", taper-m = 2e-5, land-fraction = 0.2 }"#,
        );
        assert_eq!(
            parse(&taper).unwrap().support,
            Support::TaperLand {
                taper_m: 2e-5,
                land_fraction: 0.2
            }
        );
        let step = TILTING.replace(
            r#"{ type = "tilting", pivot-radial = 0.5, pivot-circumferential = 0.6, pivot = "point" }"#,
            r#"{ type = "step", step-m = 1.5e-5, step-fraction = 0.7 }"#,
        );
        assert_eq!(
            parse(&step).unwrap().support,
            Support::Step {
                step_m: 1.5e-5,
                step_fraction: 0.7
            }
        );
    }

    /// Bad input names its key and the rule (the CLI maps these to exit 2).
    #[test]
    fn bad_input_names_the_key() {
        let cases = [
            (
                "pivot-radial = 0.5",
                "pivot-radial = 1.2",
                "bearing.support.pivot-radial",
            ),
            (
                "pivot-circumferential = 0.6",
                "pivot-circumferential = 0.0",
                "bearing.support.pivot-circumferential",
            ),
            (
                "outer-radius-m = 0.12",
                "outer-radius-m = 0.05",
                "bearing.pads.outer-radius-m",
            ),
            (
                "inner-radius-m = 0.06",
                "inner-radius-m = -0.06",
                "bearing.pads.inner-radius-m",
            ),
            ("count = 8", "count = 0", "bearing.pads.count"),
            ("arc-deg = 36.0", "arc-deg = 50.0", "bearing.pads.arc-deg"),
        ];
        for (from, to, key) in cases {
            let text = TILTING.replace(from, to);
            match parse(&text) {
                Err(ConfigError::Rule { key: k, rule }) => {
                    assert_eq!(k, key, "{to}: {rule}")
                }
                other => panic!("{to}: {other:?}"),
            }
        }
        let unknown = TILTING.replace("pivot = \"point\"", "pivot = \"point\", stiffness = 1.0");
        let e = parse(&unknown).unwrap_err();
        assert!(e.to_string().contains("stiffness"), "{e}");
        let pocket = |p: &str| format!("{TILTING}pockets = [{p}]\n");
        let ok = parse_all(&pocket(
            "{ radial = [0.2, 0.8], circumferential = [0.4, 0.8], depth-m = 2e-4 }",
        ))
        .unwrap();
        assert_eq!(ok.pockets.len(), 1);
        for (p, key) in [
            (
                "{ radial = [0.2, 1.1], circumferential = [0.4, 0.8], depth-m = 2e-4 }",
                "bearing.pockets[0].radial",
            ),
            (
                "{ radial = [0.2, 0.8], circumferential = [0.8, 0.4], depth-m = 2e-4 }",
                "bearing.pockets[0].circumferential",
            ),
            (
                "{ radial = [0.2, 0.8], circumferential = [0.4, 0.8], depth-m = 0.0 }",
                "bearing.pockets[0].depth-m",
            ),
            (
                "{ radial = [0.2, 0.8], circumferential = [0.4, 0.8], depth-m = 2e-4, supply-pressure-pa = 1e6 }",
                "bearing.pockets[0].restrictor",
            ),
            (
                "{ radial = [0.2, 0.8], circumferential = [0.4, 0.8], depth-m = 2e-4, supply-pressure-pa = -1e6, restrictor = { type = \"capillary\", diameter-m = 1e-3, length-m = 0.05 } }",
                "bearing.pockets[0].supply-pressure-pa",
            ),
            (
                "{ radial = [0.2, 0.8], circumferential = [0.4, 0.8], depth-m = 2e-4, supply-pressure-pa = 1e6, restrictor = { type = \"capillary\", design-pressure-ratio = 0.5 } }",
                "bearing.pockets[0].restrictor.design-film-m",
            ),
            (
                "{ radial = [0.2, 0.8], circumferential = [0.4, 0.8], depth-m = 2e-4, supply-pressure-pa = 1e6, restrictor = { type = \"orifice\", diameter-m = 1e-3, discharge-coefficient = 0.7 } }",
                "operating.density-kg-m3",
            ),
            (
                "{ radial = [0.2, 0.8], circumferential = [0.4, 0.8], depth-m = 2e-4, supply-pressure-pa = 1e6, restrictor = { type = \"capillary\", diameter-m = 1e-3 } }",
                "bearing.pockets[0].restrictor.length-m",
            ),
            (
                "{ radial = [0.2, 0.5], circumferential = [0.4, 0.8], depth-m = 2e-4 }, { radial = [0.4, 0.8], circumferential = [0.5, 0.9], depth-m = 2e-4 }",
                "bearing.pockets",
            ),
        ] {
            match parse_all(&pocket(p)) {
                Err(ConfigError::Rule { key: k, .. }) => assert_eq!(k, key, "{p}"),
                other => panic!("{p}: {other:?}"),
            }
        }
        let pivot = TILTING.replace("\"point\"", "\"ball\"");
        assert!(parse(&pivot).is_err());
        let elastic = TILTING.replace(
            "pivot = \"point\"",
            "pivot = \"point\", pivot-stiffness-n-per-m = 2e9, pad-mass-kg = 1.5, pad-inertia-kg-m2 = 2e-3",
        );
        let d = parse_all(&elastic).unwrap().dynamics;
        assert_eq!(d, PadDynamics::new(2e9, 1.5, 2e-3).unwrap());
        for (edit, key) in [
            ("pad-mass-kg = 1.5", "bearing.support.pad-mass-kg"),
            (
                "pivot-stiffness-n-per-m = -1.0",
                "bearing.support.pivot-stiffness-n-per-m",
            ),
            (
                "pad-inertia-kg-m2 = -1.0",
                "bearing.support.pad-inertia-kg-m2",
            ),
        ] {
            let text = TILTING.replace("pivot = \"point\"", &format!("pivot = \"point\", {edit}"));
            match parse_all(&text) {
                Err(ConfigError::Rule { key: k, .. }) => assert_eq!(k, key, "{edit}"),
                other => panic!("{edit}: {other:?}"),
            }
        }
    }
}
