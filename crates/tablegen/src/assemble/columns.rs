//! The dimensionless columns of every journal-bearing table: static characteristics,
//! coefficients and stability measures, with their descriptions (DESIGN.md's table
//! contents).

use bearing_geometry::Dimensionless;

/// The `wfr` column: Lund's whirl frequency ratio, and 0 where there is no instability
/// threshold (`wfr^2 <= 0`, `mcrit = inf`: stable for any rotor mass). 0 is the limit
/// that `mcrit = K_eq / wfr^2 = inf` implies, and it keeps NaN for failed points only.
pub fn wfr(s: &bearing_geometry::stability::Stability) -> f64 {
    if s.wfr.is_nan() && s.mcrit == f64::INFINITY {
        0.0
    } else {
        s.wfr
    }
}

/// A column computed from a point's dimensionless row.
pub struct Column {
    pub name: &'static str,
    pub description: &'static str,
    pub get: fn(&Dimensionless) -> f64,
}

pub const STATIC_COLUMNS: &[Column] = &[
    Column { name: "attitude_deg", description: "attitude angle: from the load line (x) to the line of centres, in the direction of rotation (deg)", get: |d| d.attitude_deg },
    Column { name: "hmin", description: "minimum film thickness h_min / C", get: |d| d.hmin },
    Column { name: "pmax", description: "peak film pressure p_max L D / W", get: |d| d.pmax },
    Column { name: "friction", description: "friction variable (R/C) f, f = friction force / W (full Couette shear over the cavitated zone)", get: |d| d.friction },
    Column { name: "flow_in", description: "flow entering the film Q / (R C N L): through the section of largest film (360-degree film) or through the land leading edges (grooved bearings)", get: |d| d.flow_in },
    Column { name: "flow_side", description: "side-flow ratio Qs / Q, the fraction of the inlet flow leaving through the bearing ends", get: |d| d.flow_side },
];

pub const COEFF_COLUMNS: &[Column] = &[
    Column {
        name: "kxx",
        description: "stiffness kxx C / W",
        get: |d| d.k[0][0],
    },
    Column {
        name: "kxy",
        description: "stiffness kxy C / W (force along x per displacement along y)",
        get: |d| d.k[0][1],
    },
    Column {
        name: "kyx",
        description: "stiffness kyx C / W (force along y per displacement along x)",
        get: |d| d.k[1][0],
    },
    Column {
        name: "kyy",
        description: "stiffness kyy C / W",
        get: |d| d.k[1][1],
    },
    Column {
        name: "cxx",
        description: "damping cxx C Omega / W",
        get: |d| d.c[0][0],
    },
    Column {
        name: "cxy",
        description: "damping cxy C Omega / W",
        get: |d| d.c[0][1],
    },
    Column {
        name: "cyx",
        description: "damping cyx C Omega / W",
        get: |d| d.c[1][0],
    },
    Column {
        name: "cyy",
        description: "damping cyy C Omega / W",
        get: |d| d.c[1][1],
    },
    Column {
        name: "wfr",
        description: "Lund's whirl frequency ratio at the stability threshold (0 with mcrit = inf: no instability threshold, stable for any rotor mass; NaN only for a failed point)",
        get: |d| wfr(&d.stability),
    },
    Column {
        name: "mcrit",
        description: "Lund's critical mass M C Omega^2 / W per bearing (inf: stable for any mass)",
        get: |d| d.stability.mcrit,
    },
];
