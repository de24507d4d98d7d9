//! Thermohydrodynamic (THD) films: lubricant properties against temperature
//! ([`lubricant`]), the coupled Reynolds-energy iteration on one fixed-geometry journal
//! land at a fixed journal position ([`land`]), and the thermal equilibrium of a whole
//! fixed-geometry journal bearing for a load ([`journal`]). The energy equation itself is
//! in `reynolds_core::thermal`; the model, scalings and conventions are written down in
//! docs/thermal.md.

pub mod journal;
pub mod land;
pub mod lubricant;

pub use journal::{JournalOperating, LandThermal, ThermalJournal, ThermalJournalSolution};
pub use land::{
    BushData, LandOperating, PicardOptions, ThermalLand, ThermalLandSolution, ThermalWalls,
};
pub use lubricant::{IsoGrade, Lubricant, ViscosityLaw};
