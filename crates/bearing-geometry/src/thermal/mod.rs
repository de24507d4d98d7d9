//! Thermohydrodynamic (THD) films: lubricant properties against temperature
//! ([`lubricant`]) and the coupled Reynolds-energy iteration on one fixed-geometry journal
//! land ([`land`]). The energy equation itself is in `reynolds_core::thermal`; the model,
//! scalings and conventions are written down in docs/thermal.md.

pub mod land;
pub mod lubricant;

pub use land::{
    BushData, LandOperating, PicardOptions, ThermalLand, ThermalLandSolution, ThermalWalls,
};
pub use lubricant::{IsoGrade, Lubricant, ViscosityLaw};
