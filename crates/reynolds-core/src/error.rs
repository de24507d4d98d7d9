//! Errors of the Reynolds solver.

/// Everything that can go wrong in a Reynolds solve; each variant says what and with which
/// numbers, so that a sweep can record it as the reason a point failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReynoldsError {
    /// The grid is unusable (too few nodes, not increasing, wrong axial range).
    #[error("invalid grid: {0}")]
    Grid(String),
    /// A sampled field does not match the grid it is used with.
    #[error("field does not match the grid: {0}")]
    Shape(String),
    /// The film thickness is not positive somewhere (journal touching the wall).
    #[error("film thickness {h:.3e} <= 0 at theta = {theta_deg:.2} deg, zbar = {z:.3}")]
    NonPositiveFilm { h: f64, theta_deg: f64, z: f64 },
    /// The Swift-Stieber active set kept changing.
    #[error("cavitation active set did not settle after {iterations} iterations ({changed} nodes still changing)")]
    ActiveSetNotConverged { iterations: usize, changed: usize },
    /// The sparse Cholesky factorization failed (operator not positive definite).
    #[error("sparse Cholesky factorization failed: {0}")]
    Factorization(String),
    /// A sparse LU factorization or its symbolic analysis failed (the mass-conserving
    /// solver's non-symmetric matrices, `crate::jfo`).
    #[error("sparse LU factorization failed: {0}")]
    LuFactorization(String),
    /// Orifices and ports that do not fit the grid or are inconsistent.
    #[error("injection: {0}")]
    Injection(String),
}
