//! Pad masses and supports (pivot stiffness and damping, chamber force) in solver units:
//! forces in `mu Omega R^3 L / (2 C^2)`, coordinates in `C`, time in `1 / Omega`.

use super::bearing::{Pivot, TiltingPadBearing};

/// Pad mass and support in solver units (see [`TiltingPadModel`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(super) struct PadDynamics {
    pub(super) tilt_inertia: f64,
    pub(super) radial_mass: f64,
    pub(super) pivot_stiffness: f64,
    pub(super) pivot_damping: f64,
    pub(super) chamber_force: f64,
}

impl TiltingPadBearing {
    /// Pad masses and supports in solver units.
    pub(super) fn dynamics(&self) -> Vec<PadDynamics> {
        self.pads
            .iter()
            .map(|p| {
                let Some(ph) = &self.physical else {
                    return PadDynamics::default();
                };
                let fu = ph.force_unit();
                let c = ph.clearance_m;
                let w = ph.speed_rad_s;
                let arm = ph.radius_m + c / (1.0 - p.preload) + ph.pad_thickness_m;
                let (k, b, f) = match p.pivot {
                    Pivot::Rigid => (0.0, 0.0, 0.0),
                    Pivot::Flexible {
                        stiffness_n_per_m,
                        damping_n_s_per_m,
                    } => (stiffness_n_per_m, damping_n_s_per_m, 0.0),
                    Pivot::Chamber {
                        membrane_stiffness_n_per_m,
                        area_m2,
                        pressure_pa,
                    } => (membrane_stiffness_n_per_m, 0.0, pressure_pa * area_m2),
                };
                PadDynamics {
                    tilt_inertia: p.inertia_kg_m2 * c * w * w / (arm * arm * fu),
                    radial_mass: p.mass_kg * c * w * w / fu,
                    pivot_stiffness: k * c / fu,
                    pivot_damping: b * c * w / fu,
                    chamber_force: f / fu,
                }
            })
            .collect()
    }
}
