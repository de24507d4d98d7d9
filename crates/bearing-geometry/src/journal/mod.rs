//! Fixed-geometry journal bearings (plain, axially grooved, partial-arc and multi-lobe).
//!
//! - [`bearing`]: the geometry (which arcs carry film);
//! - [`kinematics`]: the film of each land and its derivatives per journal coordinate;
//! - [`model`]: the discretized bearing and its static film solves;
//! - [`coefficients`]: the solution at a journal position with its stiffness and damping;
//! - [`equilibrium`]: the journal's static equilibrium for a prescribed eccentricity or
//!   Sommerfeld number.

pub mod bearing;
pub mod coefficients;
pub mod equilibrium;
pub mod kinematics;
pub mod model;
pub mod viscosity;

pub use bearing::{JournalBearing, Land, Layout};
pub use coefficients::{HarmonicCoefficients, PointSolution};
pub use model::{Model, WarmStart};
