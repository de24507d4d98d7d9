//! Thrust bearings: N identical sector pads around a collar (thesis 3.3.4, 4.1.4).
//!
//! - [`bearing`]: the geometry and support (tilting pads on point or line pivots, taper-land
//!   and Rayleigh-step fixed pads), validated;
//! - [`film`]: one pad's grid and film in its own polar coordinates, the step's
//!   conductances, the pad's generalized coordinates (film at the pivot, pitch, roll);
//! - [`model`]: the polar Reynolds solve of a pad ([`reynolds_core::polar`]) and the
//!   bearing's values (load, films, pressure, friction, flows);
//! - [`equilibrium`]: a prescribed film or the collar position and pad tilts for a load, a
//!   misaligned collar with every pad re-equilibrated;
//! - [`coefficients`]: the collar's 3 x 3 coefficients (axial, two tilts), pad coordinates
//!   condensed exactly per excitation frequency.
//!
//! - [`support`]: an elastic pivot, the pad's mass and inertia (condensed per frequency);
//! - [`feed`]: fed pockets (jacking, hybrid): lumped recesses closed by their restrictors.
//!
//! Not modelled yet: thermal films (docs/thrust.md).

pub mod bearing;
pub mod coefficients;
pub mod equilibrium;
pub mod feed;
pub mod film;
pub mod model;
pub mod nested;
pub mod pocket;
pub mod support;

pub use bearing::{PivotKind, Support, ThrustBearing};
pub use coefficients::CollarCoefficients;
pub use equilibrium::{PadEquilibrium, ThrustPoint};
pub use feed::{PocketFeed, Restrictor, RestrictorKind};
pub use film::{PadGeometry, PadState};
pub use model::{Operating, Outputs, PadMatrices, PadSolve, Recess, ThrustModel, Units};
pub use pocket::Pocket;
pub use support::PadDynamics;
