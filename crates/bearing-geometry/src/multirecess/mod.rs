//! Multirecess hybrid journal bearings (MRJB, seed 2.2.3, 3.3.3, 4.1.2): `N` deep recesses
//! of uniform pressure, each fed from the supply through a capillary or orifice restrictor,
//! lands solved by Reynolds with cavitation; hydrostatic at rest, hybrid at speed,
//! hydrodynamic with the supply off. Physical inputs throughout (`P_s`, viscosity, speed,
//! clearance, D, L): the bearing has coefficients at zero speed, where the journal-bearing
//! dimensionless groups do not exist. See `docs/multirecess.md`.
//!
//! - [`bearing`]: the description ([`MultirecessBearing`], [`Restrictor`], [`Feed`],
//!   [`Operating`]) and its validation;
//! - [`restrictor`]: the flow laws and their sizing from a design pressure ratio;
//! - [`model`]: the grid, the recesses as lumped ports of the land film, solver units;
//! - [`equilibrium`]: the recess closure at a journal position, equilibrium for a load;
//! - [`mass_conserving`]: the same bearing with a mass-conserving (JFO) land film, the
//!   recesses as ports of `reynolds_core::jfo` (docs/jfo-injection.md);
//! - [`ports`]: the lands at prescribed recess pressures (the seam for servo-valve feeds);
//! - [`coefficients`]: stiffness and damping per excitation frequency, recess compressibility
//!   included, with no factorization per frequency;
//! - [`active`]: servo valves on opposed recess pairs, the gains by superposition.
//!
//! ```
//! use bearing_geometry::multirecess::*;
//! use bearing_geometry::GridSpec;
//! use reynolds_core::Cavitation;
//! let restrictor = Restrictor::Design { kind: RestrictorKind::Capillary, pressure_ratio: 0.5 };
//! let bearing = MultirecessBearing::four_recess_on_recess(
//!     60f64.to_radians(), 0.5, 1e-3, restrictor).unwrap();
//! let op = Operating {
//!     diameter_m: 0.1, length_m: 0.1, clearance_m: 1e-4, viscosity_pa_s: 0.02,
//!     speed_rad_s: 0.0, feed: Feed::Supplied { pressure_pa: 2e6 }, bulk_modulus_pa: None,
//! };
//! let model = MultirecessModel::new(&bearing, &op, &GridSpec::uniform(12, 6),
//!     Cavitation::SwiftStieber).unwrap();
//! let centred = model.at_position(0.0, 0.0).unwrap();
//! assert!((centred.recess_pressures_pa[0] / 1e6 - 1.0).abs() < 1e-9);
//! let k = model.coefficients(&centred, 0.0).unwrap();
//! assert!(k.stiffness_n_per_m[0][0] > 0.0);
//! ```

pub mod active;
pub mod bearing;
mod closure;
pub mod coefficients;
pub mod equilibrium;
pub mod mass_conserving;
pub mod model;
pub mod ports;
pub mod restrictor;

pub use bearing::{Feed, MultirecessBearing, Operating, Restrictor, RestrictorKind};
pub use coefficients::{Coefficients, HeldRecess};
pub use equilibrium::MultirecessSolution;
pub use mass_conserving::MassConservingFilm;
pub use model::{MultirecessModel, SolverUnits};
pub use ports::LandState;
