//! Options of the equilibrium (Newton) iterations, and the error a failed search reports,
//! shared by every bearing family.

use crate::error::GeometryError;

/// Options of the equilibrium iterations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonOptions {
    /// Most Newton iterations.
    pub max_iterations: usize,
    /// Relative force residual (prescribed S) or attitude residual in radians (prescribed
    /// eccentricity) at which the iteration stops.
    pub tolerance: f64,
    /// Largest eccentricity a Newton iterate may reach.
    pub max_eccentricity: f64,
    /// Most step halvings per Newton iteration.
    pub max_halvings: usize,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        NewtonOptions {
            max_iterations: 30,
            tolerance: 1e-9,
            max_eccentricity: 0.995,
            max_halvings: 8,
        }
    }
}

/// The error of a failed equilibrium search, with its target (what was prescribed) named.
pub(crate) fn retarget(e: GeometryError, target: String) -> GeometryError {
    match e {
        GeometryError::NotConverged {
            residual,
            iterations,
            ..
        } => GeometryError::NotConverged {
            target,
            residual,
            iterations,
        },
        GeometryError::OutsideClearance { eccentricity, .. } => GeometryError::OutsideClearance {
            target,
            eccentricity,
        },
        e => e,
    }
}
