//! The film's lumped responses at an equilibrium, and what a bearing family's solution
//! provides to the actuation.

use nalgebra::{Complex, DMatrix};

/// The film's lumped responses at an equilibrium (solver units).
#[derive(Debug, Clone, PartialEq)]
pub struct PortLinearization {
    /// Generalized film force on every coordinate per unit port pressure (n_dof x n_ports).
    pub force_per_pressure: DMatrix<f64>,
    /// Film-side port flow per coordinate displacement and velocity (n_ports x n_dof).
    pub flow_per_displacement: DMatrix<f64>,
    pub flow_per_velocity: DMatrix<f64>,
    /// Film-side port flow per unit port pressure (n_ports x n_ports).
    pub flow_per_pressure: DMatrix<f64>,
    /// Static port pressures and flows into the film.
    pub pressures: Vec<f64>,
    pub flows: Vec<f64>,
}

/// A bearing family's linearized solution at an equilibrium, as the actuation sees it: its
/// lumped port responses and its full mechanical impedance over every coordinate (journal
/// `x`, `y` first, then the family's own coordinates). `Send + Sync` so that an
/// [`super::ActiveDynamics`] can be shared between threads.
pub trait ActuatedSolution: std::fmt::Debug + Send + Sync {
    /// The lumped port responses, when the solution carries them.
    fn port_linearization(&self) -> Option<&PortLinearization>;
    /// Full impedance `Z(w) = K + K_s + j w (B + B_s) - w^2 M` at frequency ratio `w`.
    fn full_impedance(&self, w: f64) -> DMatrix<Complex<f64>>;
}
