//! The static stiffness of injected pads with their ports closed (docs/
//! tilting-pad-equilibrium.md, "Injected pads").
//!
//! An injected pad's film is solved with its port pressure `P` as a lumped unknown, closed by
//! the valve's static supply: the flow into the film `N(q, P)` equals the supply
//! `Q_s - G_s P` (`G_s` the under-lapped valve's leakage conductance of the port). The film
//! fields of Lund's perturbation hold `P` fixed, so `K = -dQ/dq` at fixed `P` is not the
//! static problem's Jacobian: moving a coordinate changes the port flow and with it `P`. With
//! the port responses that the state carries (no new factorization: they are solves with the
//! pad's factorization), `E = dQ/dP`, `N_q = dN/dq`, `F = dN/dP`:
//!
//!     dP = -(F + G_s)^-1 N_q dq,    K_closed = -dQ/dq = K + E (F + G_s)^-1 N_q
//!
//! exact on the discrete problem wherever the cavitation set does not change. The chambers'
//! ports (hydraulic chambers, whose static pressure is prescribed) are left as they are.

/// Regularizing tilt stiffness (relative to the load, per C of tilt) that ties a pad's tilt
/// to the journal's motion across its pivot line: the nested iteration's (`super::legacy`,
/// every pad) and the coupled iteration's for injected pads (module docs).
pub(super) const TILT_REGULARIZATION: f64 = 1e-6;

use super::coefficients::TiltingPadSolution;
use super::model::TiltingPadModel;
use nalgebra::DMatrix;

impl TiltingPadModel {
    /// Per port: the static supply conductance `G_s` of an injected pad's port (solver
    /// units), `None` for a port that feeds no injected pad.
    fn injected_ports(&self) -> Vec<Option<f64>> {
        let np = self.bearing.active.as_ref().map_or(0, |a| a.n_ports());
        let mut out = vec![None; np];
        for (i, pi) in self.injection.iter().enumerate() {
            let (Some(pi), Some(inj)) = (pi, self.pad_injection(i)) else {
                continue;
            };
            if let (Some(slot), Some(port)) = (out.get_mut(pi.port), inj.ports.first()) {
                *slot = Some(port.supply_conductance);
            }
        }
        out
    }

    /// The film stiffness of state `s` over all coordinates with every injected port closed
    /// by its static supply (module docs); the film stiffness itself where no pad injects or
    /// the state carries no port responses.
    pub(super) fn closed_stiffness(&self, s: &TiltingPadSolution) -> DMatrix<f64> {
        let mut k = s.film_stiffness.clone();
        let Some(pl) = &s.ports else {
            return k;
        };
        let ports: Vec<(usize, f64)> = self
            .injected_ports()
            .into_iter()
            .enumerate()
            .filter_map(|(p, g)| g.map(|g| (p, g)))
            .collect();
        if ports.is_empty() {
            return k;
        }
        let n = ports.len();
        let nd = k.nrows();
        // M = F + G_s over the injected ports; E (nd x n), N (n x nd).
        let m = DMatrix::from_fn(n, n, |r, c| {
            pl.flow_per_pressure[(ports[r].0, ports[c].0)] + if r == c { ports[r].1 } else { 0.0 }
        });
        let nq = DMatrix::from_fn(n, nd, |r, c| pl.flow_per_displacement[(ports[r].0, c)]);
        let e = DMatrix::from_fn(nd, n, |r, c| pl.force_per_pressure[(r, ports[c].0)]);
        // A port whose film takes no flow and whose valve has no leakage (M singular) cannot
        // change its flow: its pressure is then fixed by nothing static; keep K there.
        if let Some(dp) = m.lu().solve(&nq) {
            if dp.iter().all(|v| v.is_finite()) {
                k += e * dp;
            }
        }
        k
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actuation::{ActiveLubrication, Mode, OrificeSite, ValveLine};
    use crate::grid_spec::GridSpec;
    use crate::newton::NewtonOptions;
    use crate::physical::Physical;
    use crate::tilting_pad::bearing::{Pivot, TiltingPadBearing};
    use reynolds_core::Cavitation;
    use servo::{Lap, LinearRange, ServoValve};
    use std::f64::consts::PI;

    /// configs/active_tpjb_4pad_lbp.toml's bearing at supply `supply_pa`.
    pub(crate) fn lbp_rig(supply_pa: f64) -> TiltingPadBearing {
        let mut b =
            TiltingPadBearing::equal_pads(0.5, 4, 80.0, 0.5, 0.25, 45.0, Pivot::Rigid, 0.0, 0.0)
                .unwrap();
        b.physical = Some(Physical {
            radius_m: 0.05,
            length_m: 0.05,
            clearance_m: 5.556e-5,
            pad_thickness_m: 0.015,
            viscosity_pa_s: 0.03,
            speed_rad_s: 2400.0 / 60.0 * 2.0 * PI,
        });
        let valve = ServoValve::new(
            4.0e-5,
            2.0 * PI * 400.0,
            0.7,
            2.0e-12,
            Lap::UnderLapped {
                leakage_m3_per_s_per_pa: 1.0e-12,
                supply_pressure_pa: supply_pa,
            },
        )
        .unwrap();
        let line = |axis_deg: f64, pad_a: usize, pad_b: usize| ValveLine {
            valve: valve.clone(),
            axis_deg,
            sensor_axis_deg: None,
            pad_a,
            pad_b,
            line_capacitance_m3_per_pa: 0.0,
            gain_scale: 1.0,
            pressure_gain_v_per_pa: 0.0,
        };
        b.active = Some(ActiveLubrication {
            orifices: (0..4)
                .map(|pad| OrificeSite {
                    pad,
                    position: 0.5,
                    zbar: 0.0,
                    diameter_m: 2.0e-3,
                    length_m: 2.0e-2,
                })
                .collect(),
            valves: vec![line(45.0, 0, 2), line(135.0, 1, 3)],
            mode: Mode::Active,
            cells_across: 4.0,
            range: LinearRange::thesis(5.556e-5).unwrap(),
            chambers: false,
        });
        b
    }

    #[test]
    fn probe() {
        let b = lbp_rig(2e6);
        let m = TiltingPadModel::new(&b, &GridSpec::uniform(30, 30), Cavitation::SwiftStieber)
            .unwrap();
        let s = 0.2577;
        let w = crate::groups::load_of_sommerfeld(s);
        let x = 0.817;
        let lcp = reynolds_core::LcpOptions::default();
        for k in 0..25 {
            let tilt = 0.8 - 0.15 * k as f64;
            let u = vec![x, 0.0, 1.0218, tilt, -1.2, -0.1337];
            let (sol, _) = m.at_state(&u, None, &lcp).unwrap();
            let kf = m.closed_stiffness(&sol);
            let t = -x * (135f64.to_radians()).sin() + tilt;
            eprintln!(
                "tilt {tilt:.3} t {t:.3} Q_d/w {:.4e} Kdd(closed)/w {:.4e} Kdd(held)/w {:.4e} Qx/w {:.6e} Qy/w {:.6e} P {:.4e}",
                sol.generalized_force[3] / w,
                kf[(3, 3)] / w,
                sol.film_stiffness[(3, 3)] / w,
                sol.generalized_force[0] / w,
                sol.generalized_force[1] / w,
                sol.ports.as_ref().unwrap().pressures[2],
            );
        }
    }

    #[test]
    fn diag() {
        let b = lbp_rig(2e6);
        let m = TiltingPadModel::new(&b, &GridSpec::uniform(30, 30), Cavitation::SwiftStieber)
            .unwrap();
        let opts = NewtonOptions {
            tolerance: 1e-7,
            max_iterations: 100,
            ..NewtonOptions::default()
        };
        for k in 0..20 {
            let s = 3.0 * 0.8f64.powi(k);
            let w = crate::groups::load_of_sommerfeld(s);
            let mut f = 0;
            let old = m.legacy_newton(Some(w), None, m.start(0.3, 0.0), &opts, &mut f).unwrap();
            let kf = m.closed_stiffness(&old);
            eprintln!(
                "S {s:.4} nested fact {} x {:.6} y {:.6} tilts {:?} kdd {:?} q {:?}",
                old.factorizations, old.x, old.y, old.tilts,
                (2..6).map(|k| kf[(k, k)] / w).collect::<Vec<_>>(),
                (2..6).map(|k| old.generalized_force[k] / w).collect::<Vec<_>>()
            );
            let sol = m.at_sommerfeld(s, &opts).unwrap();
            eprintln!(
                "S {s:.4} fact {} fallback {} x {:.6} y {:.6} tilts {:?}",
                sol.factorizations, sol.nested_fallback, sol.x, sol.y, sol.tilts
            );
        }
    }
}
