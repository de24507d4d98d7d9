//! Physical units: the scales of the dimensionless groups (DESIGN.md), each written once
//! here, and the dimensional columns of a table whose `[operating]` gives the physical
//! bearing and a running speed.
//!
//! With W the load (N), C the clearance, R = D/2, L the length, Omega the running speed
//! (rad/s) and N = Omega / (2 pi) (rev/s):
//!
//! - `k = K W / C` (N/m), `b = B W / (C Omega)` (N s/m);
//! - `e = eps C`, `h_min = hmin C` (m); `p_max = pmax W / (L D)` (Pa);
//! - friction power `P = f W Omega R = friction C W Omega` (W), with `friction = (R/C) f`;
//! - inlet flow `Q = flow_in R C N L` (m^3/s).

use crate::config::Operating;
use crate::family::Coefficients;
use bearing_geometry::Dimensionless;

/// The physical scales of one equilibrium point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scales {
    pub load_n: f64,
    pub clearance_m: f64,
    pub radius_m: f64,
    pub length_m: f64,
    pub speed_rad_s: f64,
}

impl Scales {
    /// The scales of a point of Sommerfeld number `sommerfeld` at `speed_rpm`.
    pub fn new(op: &Operating, speed_rpm: f64, sommerfeld: f64) -> Scales {
        Scales {
            load_n: op.load_n(speed_rpm, sommerfeld),
            clearance_m: op.clearance_m,
            radius_m: 0.5 * op.diameter_m,
            length_m: op.length_m,
            speed_rad_s: crate::config::operating::rad_s(speed_rpm),
        }
    }

    /// N/m per unit of `K = k C / W`.
    pub fn stiffness(&self) -> f64 {
        self.load_n / self.clearance_m
    }

    /// N s/m per unit of `B = b C Omega / W`.
    pub fn damping(&self) -> f64 {
        self.load_n / (self.clearance_m * self.speed_rad_s)
    }
}

/// A dimensional column: name, unit, description, value from a point's row.
pub struct DimensionalColumn {
    pub name: &'static str,
    pub unit: &'static str,
    pub description: &'static str,
    pub get: fn(&Dimensionless, &Scales) -> f64,
}

/// The static dimensional columns (one value per equilibrium point).
pub const STATIC: &[DimensionalColumn] = &[
    DimensionalColumn {
        name: "eccentricity_m",
        unit: "m",
        description: "journal eccentricity e",
        get: |d, s| d.eccentricity * s.clearance_m,
    },
    DimensionalColumn {
        name: "hmin_m",
        unit: "m",
        description: "minimum film thickness h_min",
        get: |d, s| d.hmin * s.clearance_m,
    },
    DimensionalColumn {
        name: "pmax_pa",
        unit: "Pa",
        description: "peak film pressure p_max (gauge)",
        get: |d, s| d.pmax * s.load_n / (s.length_m * 2.0 * s.radius_m),
    },
    DimensionalColumn {
        name: "friction_power_w",
        unit: "W",
        description: "friction power f W Omega R",
        get: |d, s| d.friction * s.clearance_m * s.load_n * s.speed_rad_s,
    },
    DimensionalColumn {
        name: "flow_in_m3_per_s",
        unit: "m^3/s",
        description: "flow entering the film Q (as flow_in)",
        get: |d, s| {
            d.flow_in * s.radius_m * s.clearance_m * s.length_m * s.speed_rad_s
                / (2.0 * std::f64::consts::PI)
        },
    },
];

/// The dimensional coefficient columns: name, description, index (i, j), damping.
pub const COEFFICIENTS: &[(&str, &str, usize, usize, bool)] = &[
    ("kxx_n_per_m", "stiffness kxx", 0, 0, false),
    (
        "kxy_n_per_m",
        "stiffness kxy (force along x per displacement along y)",
        0,
        1,
        false,
    ),
    (
        "kyx_n_per_m",
        "stiffness kyx (force along y per displacement along x)",
        1,
        0,
        false,
    ),
    ("kyy_n_per_m", "stiffness kyy", 1, 1, false),
    ("cxx_n_s_per_m", "damping cxx", 0, 0, true),
    ("cxy_n_s_per_m", "damping cxy", 0, 1, true),
    ("cyx_n_s_per_m", "damping cyx", 1, 0, true),
    ("cyy_n_s_per_m", "damping cyy", 1, 1, true),
];

/// A dimensional coefficient of a row.
pub fn coefficient(kc: &Coefficients, s: &Scales, i: usize, j: usize, damping: bool) -> f64 {
    if damping {
        kc.1[i][j] * s.damping()
    } else {
        kc.0[i][j] * s.stiffness()
    }
}
