//! `[operating]`: the physical bearing (diameter, clearance, viscosity, the length from
//! L/D), an optional single running speed, and the direction of rotation. A family with its
//! own rows ([`crate::family::RowKind::Own`], listed in [`super::OWN_ROWS`]: a thrust
//! bearing, whose geometry is all in `[bearing]`) reads the lubricant only: its
//! `diameter-m` and `clearance-m` are refused, and they are NaN in its [`Operating`].

use super::{rule, ConfigError, RawConfig};
use crate::number::num;
use bearing_geometry::Physical;
use serde::Deserialize;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawOperating {
    /// Required by the journal families (checked in [`read`]).
    pub diameter_m: Option<f64>,
    pub clearance_m: Option<f64>,
    #[serde(default)]
    pub pad_thickness_m: f64,
    pub viscosity_pa_s: f64,
    pub speed_rpm: Option<f64>,
    #[serde(default)]
    pub rotation: Rotation,
    /// Read by the families that name them ([`crate::family::Family::operating_keys`]):
    /// supply pressure (Pa, gauge), lubricant density (kg/m^3) and bulk modulus (Pa).
    pub supply_pressure_pa: Option<f64>,
    pub density_kg_m3: Option<f64>,
    pub bulk_modulus_pa: Option<f64>,
}

/// The direction in which the journal turns, seen in the tables' frame.
#[derive(Debug, Deserialize, Clone, Copy, PartialEq, Eq, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Rotation {
    /// From x towards y: the tables' frame.
    #[default]
    XToY,
    /// From y towards x: a machine turning the other way. The bearing's layout stays
    /// where the config puts it (angles from x towards y); it is solved as its mirror image
    /// y -> -y turning from x towards y, and the table is mirrored back: the tables' frame
    /// is the same for both directions.
    YToX,
}

/// A validated `[operating]` section (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Operating {
    pub diameter_m: f64,
    /// Bearing length, from L/D.
    pub length_m: f64,
    /// Bearing (assembled) clearance C.
    pub clearance_m: f64,
    pub pad_thickness_m: f64,
    pub viscosity_pa_s: f64,
    /// The running speed where the table holds for one (rpm); None where the speed is an
    /// axis or not given, or is 0 (`speed-rpm = 0`: at rest, no speed-scaled groups; only a
    /// family that runs at rest accepts it, [`check_family_keys`]).
    pub speed_rpm: Option<f64>,
    pub rotation: Rotation,
}

/// rpm to rad/s.
pub fn rad_s(rpm: f64) -> f64 {
    rpm * std::f64::consts::PI / 30.0
}

impl Operating {
    /// The Sommerfeld number `S = mu N L D (R/C)^2 / W` (N in rev/s) of a speed and a load.
    pub fn sommerfeld(&self, speed_rpm: f64, load_n: f64) -> f64 {
        let r_over_c = 0.5 * self.diameter_m / self.clearance_m;
        self.viscosity_pa_s
            * (speed_rpm / 60.0)
            * self.length_m
            * self.diameter_m
            * r_over_c
            * r_over_c
            / load_n
    }

    /// The load (N) of a Sommerfeld number at a speed.
    pub fn load_n(&self, speed_rpm: f64, sommerfeld: f64) -> f64 {
        self.sommerfeld(speed_rpm, 1.0) / sommerfeld
    }

    /// The physical bearing at running speed `speed_rpm` (0 where none is given: a model
    /// that needs one refuses it).
    pub fn physical(&self, speed_rpm: Option<f64>) -> Physical {
        Physical {
            radius_m: 0.5 * self.diameter_m,
            length_m: self.length_m,
            clearance_m: self.clearance_m,
            pad_thickness_m: self.pad_thickness_m,
            viscosity_pa_s: self.viscosity_pa_s,
            speed_rad_s: rad_s(speed_rpm.unwrap_or(0.0)),
        }
    }
}

/// The `[operating]` section (None without it).
pub fn read(raw: &RawConfig) -> Result<Option<Operating>, ConfigError> {
    let Some(o) = &raw.operating else {
        return Ok(None);
    };
    let journal = !super::own_rows(raw);
    let (diameter_m, clearance_m) = match (journal, o.diameter_m, o.clearance_m) {
        (true, Some(d), Some(c)) => (d, c),
        (true, None, _) => return Err(missing("diameter-m")),
        (true, _, None) => return Err(missing("clearance-m")),
        (false, None, None) => (f64::NAN, f64::NAN),
        (false, d, _) => {
            let key = if d.is_some() {
                "diameter-m"
            } else {
                "clearance-m"
            };
            return Err(rule(
                &format!("operating.{key}"),
                "is not read by this bearing type: its geometry is all in [bearing]",
            ));
        }
    };
    let journal_keys = [
        ("operating.diameter-m", diameter_m),
        ("operating.clearance-m", clearance_m),
    ];
    for (key, v) in journal_keys.into_iter().filter(|_| journal).chain([
        ("operating.viscosity-pa-s", o.viscosity_pa_s),
        (
            "operating.speed-rpm",
            o.speed_rpm.filter(|&n| n != 0.0).unwrap_or(1.0),
        ),
    ]) {
        if !(v > 0.0) || !v.is_finite() {
            return Err(rule(
                key,
                format!("must be positive and finite, got {}", num(v)),
            ));
        }
    }
    if let Some(n) = o.speed_rpm.filter(|&n| n != 0.0) {
        super::ranges::SPEED_RPM.check("operating.speed-rpm", n)?;
    }
    if !(o.pad_thickness_m >= 0.0) || !o.pad_thickness_m.is_finite() {
        return Err(rule("operating.pad-thickness-m", "must be finite and >= 0"));
    }
    if journal && !(clearance_m < 0.1 * diameter_m) {
        return Err(rule(
            "operating.clearance-m",
            "must be well below the diameter",
        ));
    }
    let ld = super::common::length_to_diameter(&raw.bearing).unwrap_or(f64::NAN);
    Ok(Some(Operating {
        diameter_m,
        length_m: ld * diameter_m,
        clearance_m,
        pad_thickness_m: o.pad_thickness_m,
        viscosity_pa_s: o.viscosity_pa_s,
        speed_rpm: o.speed_rpm.filter(|&n| n != 0.0),
        rotation: o.rotation,
    }))
}

/// A journal bearing's required `[operating]` key that the file does not give.
fn missing(key: &str) -> ConfigError {
    ConfigError::Parse(format!("[operating]: missing field `{key}`"))
}

/// Whether the config gives `operating.speed-rpm = 0` (a journal at rest).
pub fn at_rest(raw: &RawConfig) -> bool {
    raw.operating.as_ref().and_then(|o| o.speed_rpm) == Some(0.0)
}

/// The `[operating]` keys that only some families read, and a speed of 0, checked against
/// the family: a key the family does not read is refused, not ignored.
pub fn check_family_keys(
    raw: &RawConfig,
    family: &dyn crate::family::Family,
) -> Result<(), ConfigError> {
    let Some(o) = &raw.operating else {
        return Ok(());
    };
    let known = family.operating_keys();
    for (key, given) in [
        (
            "operating.supply-pressure-pa",
            o.supply_pressure_pa.is_some(),
        ),
        ("operating.density-kg-m3", o.density_kg_m3.is_some()),
        ("operating.bulk-modulus-pa", o.bulk_modulus_pa.is_some()),
    ] {
        if given && !known.contains(&key) {
            return Err(rule(
                key,
                format!("is not read by a {} bearing", family.description()),
            ));
        }
    }
    if at_rest(raw) && !family.runs_at_rest() {
        return Err(rule(
            "operating.speed-rpm",
            "must be positive: only a supplied multirecess bearing runs at rest (speed-rpm = 0)",
        ));
    }
    Ok(())
}

/// Whether a config asks for the other direction of rotation (`operating.rotation = "y-to-x"`).
pub fn turns_y_to_x(op: Option<&Operating>) -> bool {
    op.is_some_and(|o| o.rotation == Rotation::YToX)
}
