//! The physical bearing and operating point (SI units), and the units of the solver's
//! dimensionless quantities (shared by every bearing family and by the actuation).

/// The physical bearing and operating point, needed when pads have inertia or pivots
/// have stiffness (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Physical {
    pub radius_m: f64,
    pub length_m: f64,
    /// Bearing (assembled) clearance C.
    pub clearance_m: f64,
    pub pad_thickness_m: f64,
    pub viscosity_pa_s: f64,
    /// Running speed (rad/s).
    pub speed_rad_s: f64,
}

impl Physical {
    /// Newtons per solver force unit: `mu Omega R^3 L / (2 C^2)`.
    pub fn force_unit(&self) -> f64 {
        self.viscosity_pa_s * self.speed_rad_s * self.radius_m.powi(3) * self.length_m
            / (2.0 * self.clearance_m.powi(2))
    }
}

/// Physical units of the solver quantities.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Units {
    /// Pa per solver pressure unit, `mu Omega R^2 / C^2`.
    pub pressure: f64,
    /// m^3/s per solver flow unit, `Omega R C L / 2`.
    pub flow: f64,
    /// m per solver length unit (the clearance).
    pub length: f64,
    /// Running speed, rad/s.
    pub speed: f64,
}

impl Units {
    pub fn new(ph: &Physical) -> Units {
        Units {
            pressure: ph.viscosity_pa_s * ph.speed_rad_s * ph.radius_m.powi(2)
                / ph.clearance_m.powi(2),
            flow: ph.speed_rad_s * ph.radius_m * ph.clearance_m * ph.length_m / 2.0,
            length: ph.clearance_m,
            speed: ph.speed_rad_s,
        }
    }
}
