//! Finite-volume solver for the Reynolds equation of thin fluid films on one domain
//! (a pad, a land or a full 360-degree film), with Gumbel and Swift-Stieber cavitation,
//! Lund's perturbation solves, and the integrals a bearing model needs (forces, moments,
//! friction, flows). It knows nothing of bearing types: the film thickness and its
//! derivatives come in as sampled [`grid::Field`]s.
//!
//! The equation, in the dimensionless form of the solver (see [`assembly`] for the
//! discretization):
//!
//! ```text
//! d/dtheta(h^3 dp/dtheta) + a d/dz(h^3 dp/dz) = 6 dh/dtheta + 12 dh/dtau
//! ```
//!
//! with `h = h/C`, `p = p C^2 / (mu Omega R^2)`, `z = 2 z / L in [-1, 1]`, `tau = Omega t`
//! and `a = (D/L)^2`.
//!
//! ```
//! use reynolds_core::{grid::Grid, Cavitation, Edges, Reynolds};
//! // Plain 360-degree bearing, L/D = 1, journal displaced by eps = 0.5 along x.
//! let grid = Grid::uniform_periodic(0.0, 72, 21).unwrap();
//! let solver = Reynolds::new(grid, 1.0).unwrap();
//! let h = solver.grid().sample(&|t, _z| 1.0 - 0.5 * t.cos());
//! let sol = solver.solve(&h, Cavitation::SwiftStieber, &Edges::ambient(), None).unwrap();
//! let [fx, fy] = sol.force();
//! // The film pushes the journal back (-x) and, ahead of the minimum film, towards +y.
//! assert!(fx < 0.0 && fy > 0.0);
//! ```

pub mod assembly;
pub mod error;
pub mod grid;
pub mod inject;
pub mod integrate;
pub mod jfo;
pub mod polar;
mod solve;
pub mod thermal;

pub use assembly::{Edges, Reynolds};
pub use error::ReynoldsError;
pub use inject::{Injection, Orifice, Port};
pub use solve::{
    cut_volume_statistics_on_this_thread, factorizations_on_this_thread,
    with_cut_volume_rupture_default, with_subcell_rupture_default, Cavitation, DenseOrifice,
    DenseSystem, LcpOptions, Perturbation, StaticSolution, DEFAULT_SET_UPDATE,
};
