//! Tilting-pad journal bearings (thesis 2.1, 3.3.1, eqs. 3.3.8 to 3.3.12): pads on rigid,
//! flexible or hydraulic-chamber pivots, with pad inertia, and optionally actuated
//! ([`crate::actuation`]).
//!
//! - [`bearing`]: pads, pivots and the bearing's parameter checks;
//! - [`support`]: pad masses and supports in solver units;
//! - [`kinematics`]: the generalized coordinates, the pad films and their derivatives;
//! - [`model`]: the discretized bearing (one Reynolds domain per pad);
//! - [`ports`]: the actuation attached to the pads (orifices, port responses, chambers);
//! - [`coefficients`]: generalized film forces and full stiffness and damping at a state;
//! - [`equilibrium`]: journal and pads in static equilibrium (the coupled Newton iteration
//!   in `coupled`, the pads' unloaded state in `transition`);
//! - [`reduction`]: the pad coordinates condensed per frequency;
//! - [`jfo`]: mass-conserving (JFO) pad films, their harmonic linearization and cavities
//!   (docs/jfo-tilting-pad.md);
//! - [`jfo_injected`]: JFO films of pads with orifices fed by servo valves, their port
//!   responses (docs/jfo-tilting-pad.md, "Active lubrication");
//! - [`direct`]: an independent dense check of the actuation's superposition.

pub mod bearing;
pub mod coefficients;
mod continuation;
mod coupled;
pub mod direct;
pub mod equilibrium;
mod injected;
pub mod jfo;
pub mod jfo_injected;
pub mod kinematics;
mod legacy;
pub mod model;
pub mod ports;
pub mod reduction;
pub mod support;
mod transition;

pub use crate::physical::Physical;
pub use crate::reduced::Reduced;
pub use bearing::{Pad, Pivot, TiltingPadBearing};
pub use coefficients::{attitude_deg, TiltingPadSolution};
pub use model::TiltingPadModel;
