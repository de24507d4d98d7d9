//! Fluid-film bearing geometries, their static equilibrium for a prescribed eccentricity or
//! Sommerfeld number, and their dynamic coefficients: fixed-geometry journal bearings (plain,
//! axially grooved, partial-arc and multi-lobe, [`journal`]) and tilting-pad journal bearings
//! ([`tilting_pad`]), optionally actuated ([`actuation`]). Knows nothing of files: configs
//! and tables live in `tablegen`.
//!
//! Frame (DESIGN.md): x along the static load (downward), y horizontal, the journal rotating
//! from x towards y, angles measured from x in the direction of rotation.
//!
//! # Layout
//!
//! One folder per bearing family, each with its geometry, kinematics, model, coefficients,
//! equilibrium (and, for pads, reduction) in files of their own; the actuation in its own
//! folder, attachable to any family whose solution implements
//! [`actuation::ActuatedSolution`]; the pieces every family shares at the top: film arcs
//! ([`land`]), grids ([`grid_spec`]), Newton options ([`newton`]), physical units
//! ([`physical`]), reduced coefficients ([`reduced`]), dimensionless groups ([`groups`]),
//! stability ([`stability`]) and errors ([`error`]). The modules form no import cycle.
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

pub mod actuation;
pub mod error;
pub mod grid_spec;
pub mod groups;
pub mod journal;
pub mod land;
pub mod multirecess;
pub mod newton;
pub mod physical;
pub mod reduced;
pub mod stability;
pub mod thermal;
pub mod thrust;
pub mod tilting_pad;

pub use actuation::{ActiveLubrication, Gains, Mode, OrificeSite, ValveLine};
pub use error::GeometryError;
pub use grid_spec::GridSpec;
pub use groups::Dimensionless;
pub use journal::{JournalBearing, Land, Layout, Model, PointSolution};
pub use newton::NewtonOptions;
pub use physical::{Physical, Units};
pub use reduced::Reduced;
pub use tilting_pad::{Pad, Pivot, TiltingPadBearing, TiltingPadModel, TiltingPadSolution};

/// Compatibility path (layout before issue 9): [`actuation`].
pub mod active {
    pub use crate::actuation::{
        ActiveDynamics, ActiveLubrication, FrequencyTerms, Gains, Mode, OrificeSite,
        PortLinearization, ValveLine,
    };
    pub use crate::physical::Units;
    pub use crate::reduced::reduce_dense;
}

/// Compatibility path (layout before issue 9): [`journal::bearing`] and [`land`].
pub mod bearing {
    pub use crate::journal::bearing::{JournalBearing, Layout};
    pub use crate::land::Land;
}

/// Compatibility path (layout before issue 9): [`journal::model`],
/// [`journal::coefficients`] and [`grid_spec`].
pub mod model {
    pub use crate::grid_spec::GridSpec;
    pub use crate::journal::coefficients::PointSolution;
    pub use crate::journal::model::{Model, WarmStart};
}

/// Compatibility path (layout before issue 9): [`newton`].
pub mod equilibrium {
    pub use crate::newton::NewtonOptions;
}

/// Compatibility path (layout before issue 9): [`tilting_pad`], [`physical`] and
/// [`reduced`].
pub mod tilting {
    pub use crate::physical::Physical;
    pub use crate::reduced::Reduced;
    pub use crate::tilting_pad::{
        attitude_deg, Pad, Pivot, TiltingPadBearing, TiltingPadModel, TiltingPadSolution,
    };
}
