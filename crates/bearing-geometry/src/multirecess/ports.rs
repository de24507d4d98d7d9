//! The recesses as ports of the land film: land solves at prescribed recess pressures.
//!
//! This is the seam for recesses or pockets fed by something other than a fixed restrictor
//! (a servo valve, seed 4.1.2): given the recess pressures, the lands return the force on the
//! journal and the flow each recess delivers to them; the feeding device closes the balance.
//! The restrictor closure of [`super::equilibrium`] is one such device.

use super::equilibrium::{CLOSURE_TOL, MAX_CLOSURE, REST_SCALE};
use super::model::MultirecessModel;
use crate::error::GeometryError;
use nalgebra::DVector;
use reynolds_core::{integrate, Cavitation};

/// The lands at prescribed recess pressures (physical units).
#[derive(Debug, Clone, PartialEq)]
pub struct LandState {
    /// Film force on the journal `[Fx, Fy]` (N).
    pub force_n: [f64; 2],
    /// Flow from each recess into the lands (m^3/s).
    pub land_flows_m3_per_s: Vec<f64>,
    /// Land solves used.
    pub land_solves: usize,
}

impl MultirecessModel {
    /// The lands with the journal at `(x, y)` (units of C) and the recesses at
    /// `recess_pressures_pa`.
    pub fn lands_at(
        &self,
        x: f64,
        y: f64,
        recess_pressures_pa: &[f64],
    ) -> Result<LandState, GeometryError> {
        if recess_pressures_pa.len() != self.recess.len() {
            return Err(GeometryError::Invalid(format!(
                "recess pressures: {} given for {} recesses",
                recess_pressures_pa.len(),
                self.recess.len()
            )));
        }
        let u = self.units;
        let target = DVector::from_iterator(
            self.recess.len(),
            recess_pressures_pa.iter().map(|p| p / u.pressure_pa),
        );
        let g = self.device();
        let (force, ports, solves) = if self.running() {
            self.running_ports(x, y, &g, &target)?
        } else {
            let base = vec![REST_SCALE * self.supply.max(1.0); g.len()];
            let a = self.land_solve(x, y, &g, &base, Cavitation::Gumbel, None)?;
            let p = a.j.clone().lu().solve(&target).ok_or_else(singular)?;
            let mut f = [0.0; 2];
            for (pk, phi) in p.iter().zip(&a.phi) {
                let fk = integrate::force(self.grid(), phi);
                f[0] += pk * fk[0];
                f[1] += pk * fk[1];
            }
            (f, p, 1)
        };
        Ok(LandState {
            force_n: [force[0] * u.force_n, force[1] * u.force_n],
            land_flows_m3_per_s: (0..g.len())
                .map(|k| g[k] * (ports[k] - target[k]) * u.flow_m3_per_s)
                .collect(),
            land_solves: solves,
        })
    }

    fn running_ports(
        &self,
        x: f64,
        y: f64,
        g: &[f64],
        target: &DVector<f64>,
    ) -> Result<([f64; 2], DVector<f64>, usize), GeometryError> {
        let mut p = target.clone();
        let mut warm: Option<Vec<bool>> = None;
        for it in 1..=MAX_CLOSURE {
            let ps: Vec<f64> = p.iter().copied().collect();
            let ls = self.land_solve(x, y, g, &ps, self.cavitation, warm.as_deref())?;
            let r = DVector::from_column_slice(&ls.r);
            let step =
                ls.j.clone()
                    .lu()
                    .solve(&(target - r))
                    .ok_or_else(singular)?;
            p += &step;
            if step.amax() <= CLOSURE_TOL * target.amax().max(1.0) {
                return Ok((integrate::force(self.grid(), &ls.sol.p), p, it));
            }
            warm = Some(ls.sol.active_set().to_vec());
        }
        Err(GeometryError::NotConverged {
            target: format!("prescribed recess pressures at ({x}, {y})"),
            residual: f64::NAN,
            iterations: MAX_CLOSURE,
        })
    }
}

fn singular() -> GeometryError {
    GeometryError::Invalid("recess ports: singular response matrix".into())
}
