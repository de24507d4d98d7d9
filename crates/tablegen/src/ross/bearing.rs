//! [`PhysicalBearing`]: a bearing's size, oil and load (SI), the tables' dimensionless
//! groups in physical units, and the checks against the values a table records.

use super::{RossError, SPEED_ATTRIBUTE};
use crate::assemble::PHYSICAL_ATTRIBUTES;
use crate::interp::GridTable;
use crate::table::Table;
use std::f64::consts::PI;

/// Root attributes of the physical bearing a table was computed for (when its config's
/// `[operating]` gives one: [`PHYSICAL_ATTRIBUTES`]), with the option that sets each, its
/// symbol and unit.
pub const RECORDED_BEARING: [(&str, &str, &str, &str); 4] = [
    (PHYSICAL_ATTRIBUTES[0], "--diameter-m", "D", "m"),
    (PHYSICAL_ATTRIBUTES[1], "--length-m", "L", "m"),
    (PHYSICAL_ATTRIBUTES[2], "--clearance-m", "C", "m"),
    (PHYSICAL_ATTRIBUTES[3], "--viscosity-pa-s", "mu", "Pa s"),
];

/// Relative difference beyond which a value differs from a recorded one.
pub const RECORDED_RTOL: f64 = 1e-9;

/// A physical journal bearing and its load (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhysicalBearing {
    pub diameter_m: f64,
    pub length_m: f64,
    /// The clearance C of the tables (radial; for lobed bearings the assembled one).
    pub clearance_m: f64,
    pub viscosity_pa_s: f64,
    /// Static load W (N).
    pub load_n: f64,
}

/// Running speed in rad/s of a speed in rpm.
pub fn rad_per_s(rpm: f64) -> f64 {
    2.0 * PI * rpm / 60.0
}

impl PhysicalBearing {
    /// A bearing; every value must be positive and finite.
    pub fn new(
        diameter_m: f64,
        length_m: f64,
        clearance_m: f64,
        viscosity_pa_s: f64,
        load_n: f64,
    ) -> Result<PhysicalBearing, RossError> {
        for (name, value) in [
            ("diameter (m)", diameter_m),
            ("length (m)", length_m),
            ("clearance (m)", clearance_m),
            ("viscosity (Pa s)", viscosity_pa_s),
            ("load (N)", load_n),
        ] {
            if !(value > 0.0) || !value.is_finite() {
                return Err(RossError::BadInput {
                    name: name.to_string(),
                    value,
                });
            }
        }
        Ok(PhysicalBearing {
            diameter_m,
            length_m,
            clearance_m,
            viscosity_pa_s,
            load_n,
        })
    }

    /// L / D.
    pub fn length_to_diameter(&self) -> f64 {
        self.length_m / self.diameter_m
    }

    /// S per rev/s: `mu L D (R/C)^2 / W`.
    fn sommerfeld_per_rev_s(&self) -> f64 {
        let r_over_c = 0.5 * self.diameter_m / self.clearance_m;
        self.viscosity_pa_s * self.length_m * self.diameter_m * r_over_c * r_over_c / self.load_n
    }

    /// Sommerfeld number `S = mu N L D (R/C)^2 / W` at `speed_rpm` (N = rpm / 60 rev/s).
    pub fn sommerfeld(&self, speed_rpm: f64) -> f64 {
        self.sommerfeld_per_rev_s() * speed_rpm / 60.0
    }

    /// The speed (rpm) at which the bearing runs at Sommerfeld number `s`.
    pub fn speed_rpm_at(&self, s: f64) -> f64 {
        60.0 * s / self.sommerfeld_per_rev_s()
    }

    /// Stiffness `k = K W / C` (N/m) of a dimensionless stiffness `K`.
    pub fn stiffness_n_per_m(&self, k: f64) -> f64 {
        k * self.load_n / self.clearance_m
    }

    /// Damping `b = B W / (C Omega)` (N s/m) of a dimensionless damping `B` at `speed_rpm`.
    pub fn damping_n_s_per_m(&self, b: f64, speed_rpm: f64) -> f64 {
        b * self.load_n / (self.clearance_m * rad_per_s(speed_rpm))
    }

    /// The physical value and unit of table quantity `name` of value `value` at
    /// `speed_rpm`, for the quantities that have one (`None` for the others: `wfr`,
    /// `flow_side`, `freq_ratio`, ...). Definitions: DESIGN.md "Table contents".
    pub fn dimensional(
        &self,
        name: &str,
        value: f64,
        speed_rpm: f64,
    ) -> Option<(f64, &'static str)> {
        let (w, c) = (self.load_n, self.clearance_m);
        let r = 0.5 * self.diameter_m;
        let omega = rad_per_s(speed_rpm);
        Some(match name {
            "kxx" | "kxy" | "kyx" | "kyy" => (self.stiffness_n_per_m(value), "N/m"),
            "cxx" | "cxy" | "cyx" | "cyy" => (self.damping_n_s_per_m(value, speed_rpm), "N s/m"),
            // e = eps C; h_min = hmin C.
            "eccentricity" | "hmin" => (value * c, "m"),
            // p_max = pmax W / (L D).
            "pmax" => (value * w / (self.length_m * self.diameter_m), "Pa"),
            // friction force = f W with (R/C) f = friction.
            "friction" => (value * c / r * w, "N"),
            // Q = flow_in R C N L.
            "flow_in" => (value * r * c * speed_rpm / 60.0 * self.length_m, "m^3/s"),
            // M = mcrit W / (C Omega^2).
            "mcrit" => (value * w / (c * omega * omega), "kg"),
            _ => return None,
        })
    }

    /// Refuse a bearing or speed that differs (relative [`RECORDED_RTOL`]) from the
    /// physical values the table records it holds for: the root attributes
    /// [`SPEED_ATTRIBUTE`] (every speed of `speeds_rpm`) and [`RECORDED_BEARING`]. An
    /// absent (or unreadable) attribute is not checked.
    pub fn check_recorded(&self, table: &Table, speeds_rpm: &[f64]) -> Result<(), RossError> {
        let recorded = |name: &str| {
            table
                .attribute(name)
                .and_then(|t| t.trim().parse::<f64>().ok())
        };
        let differs = |a: f64, b: f64| (a - b).abs() > RECORDED_RTOL * a.abs().max(b.abs());
        if let Some(rpm) = recorded(SPEED_ATTRIBUTE) {
            if let Some(&v) = speeds_rpm.iter().find(|&&v| differs(v, rpm)) {
                return Err(RossError::Recorded {
                    held: format!("{rpm} rpm"),
                    attribute: SPEED_ATTRIBUTE.to_string(),
                    option: "--speed-rpm".to_string(),
                    given: v,
                    why: " (parts of the bearing act in physical units, so its coefficients \
                          do not carry over to other speeds by the Sommerfeld number; sweep \
                          the config at the other speed)"
                        .to_string(),
                });
            }
        }
        let mine = [
            self.diameter_m,
            self.length_m,
            self.clearance_m,
            self.viscosity_pa_s,
        ];
        for ((attribute, option, symbol, unit), given) in RECORDED_BEARING.iter().zip(mine) {
            if let Some(v) = recorded(attribute) {
                if differs(v, given) {
                    return Err(RossError::Recorded {
                        held: format!("{symbol} = {v} {unit}"),
                        attribute: attribute.to_string(),
                        option: option.to_string(),
                        given,
                        why: String::new(),
                    });
                }
            }
        }
        Ok(())
    }

    /// Check the bearing against the table's `length_to_diameter` attribute (relative
    /// 1e-6). `Ok(false)` when the table does not record it (CSV).
    pub fn check_table(&self, table: &GridTable) -> Result<bool, RossError> {
        let Some(text) = table.table().attribute("length_to_diameter") else {
            return Ok(false);
        };
        let Ok(ld) = text.trim().parse::<f64>() else {
            return Ok(false);
        };
        let mine = self.length_to_diameter();
        if (mine - ld).abs() > 1e-6 * ld.abs() {
            return Err(RossError::LengthToDiameter {
                bearing: mine,
                table: ld,
            });
        }
        Ok(true)
    }
}
