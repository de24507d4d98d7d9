//! Checks of the inputs, the walls in the energy equation's units, and the friction integral
//! with a viscosity ratio.

use super::JournalOperating;
use crate::error::GeometryError;
use crate::thermal::land::ThermalWalls;
use crate::thermal::lubricant::Lubricant;
use reynolds_core::grid::{Field, Grid};
use reynolds_core::thermal::{Bush, Walls};

/// Friction integral with the viscosity ratio: `sum (m/h + (h/2) dp/dtheta) dA`, the
/// formula of `reynolds_core::integrate::friction` (equal to it bit for bit at `m = 1`).
pub(super) fn viscous_friction(grid: &Grid, h: &Field, p: &[f64], ratio: Option<&[f64]>) -> f64 {
    let nt = grid.nt();
    let mut s = 0.0;
    for j in 0..grid.nz() {
        for i in 0..nt {
            let m = grid.idx(i, j);
            let hp = h.node[m];
            let pe = if i + 1 < nt {
                0.5 * (p[m] + p[grid.idx(i + 1, j)])
            } else {
                p[m]
            };
            let pw = if i > 0 {
                0.5 * (p[m] + p[grid.idx(i - 1, j)])
            } else {
                p[m]
            };
            let mu = ratio.map_or(1.0, |r| r[m]);
            s += mu * grid.area(i, j) / hp + 0.5 * hp * (pe - pw) * grid.dz(j);
        }
    }
    s
}

/// The walls in the energy equation's units.
pub(super) fn dimensionless_walls(
    lub: &Lubricant,
    op: &JournalOperating,
    walls: &ThermalWalls,
    dt0: f64,
) -> Walls {
    let (rho, cp, k) = (
        lub.density_kg_m3,
        lub.specific_heat_j_per_kg_k,
        lub.conductivity_w_per_m_k,
    );
    let (c, om, ts) = (op.clearance_m, op.speed_rad_s, op.supply_temperature_c);
    let bar = |t_c: f64| (t_c - ts) / dt0;
    Walls {
        kappa: k / (rho * cp * om * c * c),
        shaft: walls.shaft_temperature_c.map(bar),
        bush: walls.bush.map(|b| Bush {
            resistance: rho
                * cp
                * om
                * c
                * (b.thickness_m / b.conductivity_w_per_m_k + 1.0 / b.outer_htc_w_per_m2_k),
            ambient: bar(b.ambient_c),
        }),
    }
}

pub(super) fn check_walls(w: &ThermalWalls) -> Result<(), GeometryError> {
    if w.shaft_balanced && w.shaft_temperature_c.is_some() {
        return Err(GeometryError::Invalid(
            "give the shaft a temperature or balance it, not both".into(),
        ));
    }
    Ok(())
}

pub(super) fn check_operating(op: &JournalOperating) -> Result<(), GeometryError> {
    for (v, what) in [
        (op.radius_m, "radius"),
        (op.clearance_m, "clearance"),
        (op.speed_rad_s, "speed"),
        (op.load_n, "load"),
    ] {
        if !(v > 0.0) || !v.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "{what} must be positive, got {v}"
            )));
        }
    }
    if !(0.0..1.0).contains(&op.carry_over) {
        return Err(GeometryError::Invalid(format!(
            "carry-over must lie in [0, 1), got {}",
            op.carry_over
        )));
    }
    if !op.supply_temperature_c.is_finite() {
        return Err(GeometryError::Invalid(
            "supply temperature must be finite".into(),
        ));
    }
    Ok(())
}
