//! The tables' dimensionless groups (DESIGN.md), each defined once, here.
//!
//! The solver works with `p* = p C^2/(mu Omega R^2)`, `zbar = 2z/L` and areas `dtheta dzbar`,
//! so a dimensionless force integral `F*` stands for the load
//! `W = mu Omega R^3 L F* / (2 C^2)`. From that:
//!
//! - Sommerfeld number `S = mu N L D (R/C)^2 / W = 2 / (pi F*)` (N in rev/s);
//! - stiffness `K = k C / W = K* / F*`, damping `B = b C Omega / W = B* / F*`;
//! - peak pressure `p_max L D / W = 4 p*_max / F*`;
//! - friction `(R/C) f = I* / F*` with `I*` the shear integral;
//! - inlet flow `Q / (R C N L) = pi Q*` with `Q* = int q_theta dzbar`;
//! - side-flow ratio `Qs / Q = Qs* / Q*`.

use crate::stability::Stability;
use std::f64::consts::PI;

/// One row of a journal-bearing table (frame of DESIGN.md; `k[i][j]` is the force along
/// axis i per unit displacement along axis j, axes x then y).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dimensionless {
    pub sommerfeld: f64,
    pub eccentricity: f64,
    pub attitude_deg: f64,
    pub hmin: f64,
    pub pmax: f64,
    pub friction: f64,
    pub flow_in: f64,
    pub flow_side: f64,
    pub k: [[f64; 2]; 2],
    pub c: [[f64; 2]; 2],
    pub stability: Stability,
}

/// Sommerfeld number of a dimensionless load `F*`.
pub fn sommerfeld_of_load(load: f64) -> f64 {
    2.0 / (PI * load)
}

/// Dimensionless load `F*` of a Sommerfeld number.
pub fn load_of_sommerfeld(s: f64) -> f64 {
    2.0 / (PI * s)
}

/// Stiffness `K = K* / F*` or damping `B = B* / F*` of the solver's coefficients and load `w`.
pub fn coefficient_group(m: [[f64; 2]; 2], w: f64) -> [[f64; 2]; 2] {
    [[m[0][0] / w, m[0][1] / w], [m[1][0] / w, m[1][1] / w]]
}

/// Peak pressure `p_max L D / W = 4 p*_max / F*`.
pub fn peak_pressure_group(peak: f64, w: f64) -> f64 {
    4.0 * peak / w
}

/// Friction `(R/C) f = I* / F*`.
pub fn friction_group(friction: f64, w: f64) -> f64 {
    friction / w
}

/// Inlet flow `Q / (R C N L) = pi Q*`.
pub fn inlet_flow_group(flow_in: f64) -> f64 {
    PI * flow_in
}

/// Side-flow ratio `Qs / Q = Qs* / Q*`.
pub fn side_flow_ratio(flow_side: f64, flow_in: f64) -> f64 {
    flow_side / flow_in
}
