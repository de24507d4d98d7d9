//! Journal bearing geometries (plain, axially grooved, partial-arc and multi-lobe),
//! their static equilibrium for a prescribed eccentricity or Sommerfeld number, and their
//! dynamic coefficients. Knows nothing of files: configs and tables live in `tablegen`.
//!
//! Frame (DESIGN.md): x along the static load (downward), y horizontal, the journal rotating
//! from x towards y, angles measured from x in the direction of rotation.
//!
//! ```
//! use bearing_geometry::{JournalBearing, Model, GridSpec};
//! use reynolds_core::Cavitation;
//! let bearing = JournalBearing::plain(1.0).unwrap();
//! let model = Model::new(&bearing, &GridSpec::uniform(72, 21), Cavitation::SwiftStieber).unwrap();
//! let point = model.at_eccentricity(0.6, &Default::default()).unwrap();
//! let table_row = point.dimensionless();
//! // Raimondi & Boyd (1958), L/D = 1, eps = 0.6: S = 0.121.
//! assert!((table_row.sommerfeld - 0.121).abs() < 0.01);
//! ```

pub mod active;
pub mod bearing;
pub mod equilibrium;
pub mod error;
pub mod groups;
pub mod model;
pub mod stability;
pub mod tilting;

pub use active::{ActiveLubrication, Gains, Mode, OrificeSite, ValveLine};
pub use bearing::{JournalBearing, Land, Layout};
pub use equilibrium::NewtonOptions;
pub use error::GeometryError;
pub use groups::Dimensionless;
pub use model::{GridSpec, Model, PointSolution};
pub use tilting::{Pad, Physical, Pivot, TiltingPadBearing, TiltingPadModel, TiltingPadSolution};
