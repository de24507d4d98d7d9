//! The dynamics of a tilting pad on its pivot: an elastic pivot, the pad's mass and inertia.
//!
//! A pivot of axial stiffness `k_p` lets the pad move by `u` towards the collar (the film
//! at the pivot is `z - u`); the pad's mass `m` moves with it, and its moment of inertia
//! `I` about the pivot (the same for pitch and roll) turns with its tilts. At the excitation
//! `w` the pad adds `k_p - w^2 m` on `u` and `-w^2 I` on each free tilt to its film
//! impedance, and `u` is condensed with the tilts per pad and per frequency
//! ([`super::coefficients`]). The static equilibrium is unchanged (the pivot's deflection
//! `W / (N k_p)` moves the collar, not the film). The rigid, massless pad is
//! `k_p = inf`, `m = I = 0`.

use crate::error::GeometryError;

/// A pad's pivot stiffness, mass and inertia (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PadDynamics {
    /// Axial stiffness of the pivot (N/m); `f64::INFINITY` is rigid.
    pub pivot_stiffness_n_per_m: f64,
    /// Pad mass (kg), moving with `u` (only with an elastic pivot).
    pub pad_mass_kg: f64,
    /// Pad moment of inertia about the pivot (kg m^2), for pitch and roll.
    pub pad_inertia_kg_m2: f64,
}

impl Default for PadDynamics {
    fn default() -> Self {
        PadDynamics {
            pivot_stiffness_n_per_m: f64::INFINITY,
            pad_mass_kg: 0.0,
            pad_inertia_kg_m2: 0.0,
        }
    }
}

impl PadDynamics {
    /// Checked: stiffness positive (or infinite), mass and inertia non-negative and finite.
    pub fn new(
        pivot_stiffness_n_per_m: f64,
        pad_mass_kg: f64,
        pad_inertia_kg_m2: f64,
    ) -> Result<PadDynamics, GeometryError> {
        let bad = |s: String| Err(GeometryError::Invalid(s));
        if !(pivot_stiffness_n_per_m > 0.0) {
            return bad(format!(
                "pivot-stiffness-n-per-m must be positive, got {pivot_stiffness_n_per_m}"
            ));
        }
        for (name, v) in [
            ("pad-mass-kg", pad_mass_kg),
            ("pad-inertia-kg-m2", pad_inertia_kg_m2),
        ] {
            if !(v >= 0.0) || !v.is_finite() {
                return bad(format!("{name} must be non-negative and finite, got {v}"));
            }
        }
        Ok(PadDynamics {
            pivot_stiffness_n_per_m,
            pad_mass_kg,
            pad_inertia_kg_m2,
        })
    }
}
