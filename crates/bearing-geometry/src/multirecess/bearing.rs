//! The multirecess hybrid journal bearing (MRJB): recesses, restrictors, feed and the
//! physical operating point, with the validation of every input (errors name the field as
//! the config will spell it).

use crate::error::GeometryError;
use std::f64::consts::PI;

/// Geometry of the recesses and how they are fed.
#[derive(Debug, Clone, PartialEq)]
pub struct MultirecessBearing {
    /// Number of recesses `N`, equally spaced.
    pub recess_count: usize,
    /// Arc of each recess (rad).
    pub arc: f64,
    /// Fraction of the bearing length each recess spans, centred on the mid-plane, in (0, 1];
    /// 1 (recesses over the full length, i.e. axial grooves) only with the supply off
    /// ([`Feed::is_off`]).
    pub length_fraction: f64,
    /// Centre of the first recess (rad, from the load line x in the direction of rotation):
    /// 0 puts the load on a recess, `pi / N` between two recesses.
    pub first_center: f64,
    /// Recess depth (m): enters the recess volume (compressibility) and the friction.
    pub depth_m: f64,
    /// The restrictor of every recess.
    pub restrictor: Restrictor,
}

/// The restrictor between the supply and one recess.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Restrictor {
    /// Capillary tube, Hagen-Poiseuille: `Q = pi d^4 / (128 mu l) (P_s - P_r)`.
    Capillary { diameter_m: f64, length_m: f64 },
    /// Sharp-edged orifice: `Q = C_d (pi d^2 / 4) sqrt(2 (P_s - P_r) / rho)`.
    Orifice {
        diameter_m: f64,
        discharge_coefficient: f64,
        /// Lubricant density (kg/m^3); required.
        density_kg_m3: Option<f64>,
    },
    /// A restrictor of this kind sized so that, with the journal centred at zero speed,
    /// every recess is at `pressure_ratio * P_s` (the design pressure ratio beta).
    Design {
        kind: RestrictorKind,
        pressure_ratio: f64,
    },
}

/// The flow law of a restrictor given by its design pressure ratio.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RestrictorKind {
    /// Flow linear in the pressure drop.
    Capillary,
    /// Flow proportional to the square root of the pressure drop.
    Orifice,
}

/// What feeds the recesses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Feed {
    /// Supply at gauge pressure `pressure_pa >= 0` upstream of the restrictors. `0` is the
    /// **supply off** of a running journal: the supply line at ambient pressure, every
    /// recess a deep pocket connected through its restrictor to that ambient reservoir. A
    /// recess the converging film pressurizes returns oil through its restrictor
    /// (`Q_R(-P_r) < 0`); a recess the film would draw below ambient sits at ambient
    /// (cavitation pressure), its restrictor carrying no flow (Swift-Stieber conserves no
    /// flow at ambient pressure: the lands draw from such a recess as from a groove at
    /// ambient). Refused at rest (no load).
    Supplied { pressure_pa: f64 },
    /// Recesses vented straight to ambient (a restrictor of zero resistance, modelled as a
    /// conductance [`super::model::VENT`] times the land's): the limit of the supply off
    /// with negligible restrictor resistance.
    Vented,
}

impl Feed {
    /// Whether the recesses are fed from ambient pressure (supply off or vented).
    pub fn is_off(&self) -> bool {
        match *self {
            Feed::Supplied { pressure_pa } => pressure_pa == 0.0,
            Feed::Vented => true,
        }
    }
}

/// The physical bearing and operating point (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Operating {
    pub diameter_m: f64,
    pub length_m: f64,
    /// Radial clearance C.
    pub clearance_m: f64,
    pub viscosity_pa_s: f64,
    /// Running speed (rad/s); 0 for a purely hydrostatic bearing.
    pub speed_rad_s: f64,
    pub feed: Feed,
    /// Bulk modulus of the lubricant (Pa) for the compressibility of the recess volume;
    /// `None`: incompressible.
    pub bulk_modulus_pa: Option<f64>,
}

fn invalid(field: &str, rule: String) -> GeometryError {
    GeometryError::Invalid(format!("{field}: {rule}"))
}

fn positive(field: &str, v: f64) -> Result<(), GeometryError> {
    if !(v > 0.0) || !v.is_finite() {
        return Err(invalid(
            field,
            format!("must be positive and finite, got {v}"),
        ));
    }
    Ok(())
}

impl MultirecessBearing {
    /// The thesis's bearing (seed 3.3.3): four recesses aligned in pairs with x and y, the
    /// load on a recess.
    pub fn four_recess_on_recess(
        arc: f64,
        length_fraction: f64,
        depth_m: f64,
        restrictor: Restrictor,
    ) -> Result<MultirecessBearing, GeometryError> {
        let b = MultirecessBearing {
            recess_count: 4,
            arc,
            length_fraction,
            first_center: 0.0,
            depth_m,
            restrictor,
        };
        b.validate()?;
        Ok(b)
    }

    /// Check every field (see the module docs).
    pub fn validate(&self) -> Result<(), GeometryError> {
        let n = self.recess_count;
        if n == 0 {
            return Err(invalid("recesses.count", "must be at least 1".into()));
        }
        positive("recesses.arc-deg", self.arc)?;
        if self.arc * n as f64 >= 2.0 * PI * (1.0 - 1e-9) {
            return Err(invalid(
                "recesses.arc-deg",
                format!(
                    "{n} recesses of {:.3} deg overlap or leave no land between them \
                     (need count * arc < 360 deg)",
                    self.arc.to_degrees()
                ),
            ));
        }
        let lf = self.length_fraction;
        if !(lf > 0.0 && lf <= 1.0) {
            return Err(invalid(
                "recesses.length-fraction",
                format!("must lie in (0, 1], got {lf}"),
            ));
        }
        if !self.first_center.is_finite() {
            return Err(invalid(
                "recesses.first-center-deg",
                "must be finite".into(),
            ));
        }
        positive("recesses.depth-m", self.depth_m)?;
        self.restrictor.validate()
    }

    /// Centre of recess `k` (rad).
    pub fn centre(&self, k: usize) -> f64 {
        self.first_center + 2.0 * PI * k as f64 / self.recess_count as f64
    }

    /// Arc of each land between two recesses (rad).
    pub fn land_arc(&self) -> f64 {
        2.0 * PI / self.recess_count as f64 - self.arc
    }
}

impl Restrictor {
    /// Check the restrictor's fields.
    pub fn validate(&self) -> Result<(), GeometryError> {
        match *self {
            Restrictor::Capillary {
                diameter_m,
                length_m,
            } => {
                positive("restrictor.diameter-m", diameter_m)?;
                positive("restrictor.length-m", length_m)
            }
            Restrictor::Orifice {
                diameter_m,
                discharge_coefficient,
                density_kg_m3,
            } => {
                positive("restrictor.diameter-m", diameter_m)?;
                if !(discharge_coefficient > 0.0 && discharge_coefficient <= 1.0) {
                    return Err(invalid(
                        "restrictor.discharge-coefficient",
                        format!("must lie in (0, 1], got {discharge_coefficient}"),
                    ));
                }
                match density_kg_m3 {
                    None => Err(invalid(
                        "restrictor.density-kg-m3",
                        "an orifice restrictor needs the lubricant density".into(),
                    )),
                    Some(rho) => positive("restrictor.density-kg-m3", rho),
                }
            }
            Restrictor::Design { pressure_ratio, .. } => {
                if !(pressure_ratio > 0.0 && pressure_ratio < 1.0) {
                    return Err(invalid(
                        "restrictor.design-pressure-ratio",
                        format!("must lie in (0, 1), got {pressure_ratio}"),
                    ));
                }
                Ok(())
            }
        }
    }
}

impl Operating {
    /// Check the operating point together with the bearing.
    pub fn validate_for(&self, b: &MultirecessBearing) -> Result<(), GeometryError> {
        self.validate()?;
        if b.length_fraction >= 1.0 && !self.feed.is_off() {
            return Err(invalid(
                "recesses.length-fraction",
                "a supplied recess must leave an axial land (length fraction < 1): over the \
                 full length it would discharge straight to the bearing ends"
                    .into(),
            ));
        }
        Ok(())
    }

    /// Check the operating point.
    pub fn validate(&self) -> Result<(), GeometryError> {
        positive("operating.diameter-m", self.diameter_m)?;
        positive("operating.length-m", self.length_m)?;
        positive("operating.clearance-m", self.clearance_m)?;
        positive("operating.viscosity-pa-s", self.viscosity_pa_s)?;
        let w = self.speed_rad_s;
        if !(w >= 0.0) || !w.is_finite() {
            return Err(invalid(
                "operating.speed",
                format!("must be >= 0 and finite, got {w}"),
            ));
        }
        if let Some(k) = self.bulk_modulus_pa {
            positive("lubricant.bulk-modulus-pa", k)?;
        }
        match self.feed {
            Feed::Supplied { pressure_pa } if w > 0.0 && pressure_pa == 0.0 => Ok(()),
            Feed::Supplied { pressure_pa } if !(pressure_pa >= 0.0) || !pressure_pa.is_finite() => {
                Err(invalid(
                    "supply.pressure-pa",
                    format!("must be >= 0 and finite, got {pressure_pa}"),
                ))
            }
            Feed::Supplied { pressure_pa } if w == 0.0 && pressure_pa == 0.0 => Err(invalid(
                "supply.pressure-pa",
                "with the supply off (0) and the journal at rest the film carries no load".into(),
            )),
            Feed::Supplied { .. } => Ok(()),
            Feed::Vented if w == 0.0 => Err(invalid(
                "supply.pressure-pa",
                "with the supply off and the journal at rest the film carries no load".into(),
            )),
            Feed::Vented => Ok(()),
        }
    }

    /// Journal radius R (m).
    pub fn radius_m(&self) -> f64 {
        0.5 * self.diameter_m
    }
}
