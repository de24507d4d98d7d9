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
//! ```text
//! dP = -(F + G_s)^-1 N_q dq,    K_closed = -dQ/dq = K + E (F + G_s)^-1 N_q
//! ```
//!
//! exact on the discrete problem wherever the cavitation set does not change. The chambers'
//! ports (hydraulic chambers, whose static pressure is prescribed) are left as they are.
//!
//! An injected pad that the journal recedes from so far that its film diverges everywhere
//! (`g <= 0`) carries only the pressure island of its orifice. Its moment then decays
//! monotonically as it tilts away, without a root (measured on configs/active_tpjb_4pad_lbp
//! .toml at S 0.26: `Q_d / W` from -1.4e-5 just past the diverging tilt to below 1e-7 a C
//! further, zero only at the 1e-8 level of the discretization's noise), so the tilt at which
//! the moment falls below a tolerance depends on the tolerance. Such a pad is tied to the
//! journal's motion across its pivot line by the nested iteration's regularizing tilt
//! stiffness, `eps (d - follow(x, y))` with `eps` = [`TILT_REGULARIZATION`] of the load per C,
//! ramped in from nothing at `g = 0` over [`REGULARIZED_BEYOND`] so that the residual stays
//! continuous; a pad with a converging part balances its moment alone.

use super::coefficients::TiltingPadSolution;
use super::model::TiltingPadModel;
#[cfg(test)]
use crate::newton::NewtonOptions;
use nalgebra::DMatrix;

/// Regularizing tilt stiffness (relative to the load, per C of tilt) that ties a pad's tilt
/// to the journal's motion across its pivot line: the nested iteration's (`super::legacy`,
/// every pad without injection) and, ramped, that of injected pads (module docs).
pub(super) const TILT_REGULARIZATION: f64 = 1e-6;

/// Width (units of C, in `g`) over which the regularization of an injected pad whose film
/// diverges everywhere grows from nothing (at `g = 0`) to [`TILT_REGULARIZATION`]
/// (measured on the bench's example: 0.005 and 0.02 gave 56.1 and 56.9 pad factorizations
/// per point, 0.1 gave 73.1, one point's pads sitting inside the ramp).
const REGULARIZED_BEYOND: f64 = 0.02;

impl TiltingPadModel {
    /// The tilt regularization of pad `i` at a state, relative to the load: `eps(g) (d -
    /// follow(x, y))`, and its derivatives with respect to `(x, y, tilt, radial)`. Zero for a
    /// pad without injection and for an injected pad whose film converges somewhere
    /// (`g > 0`: it is loaded and balances its moment alone); `eps` ramps linearly to
    /// [`TILT_REGULARIZATION`] over [`REGULARIZED_BEYOND`] of `g` beyond the just-diverging
    /// tilt (module docs).
    pub(super) fn regularization(
        &self,
        i: usize,
        x: f64,
        y: f64,
        tilt: f64,
        radial: f64,
    ) -> (f64, [f64; 4]) {
        if self.injection[i].is_none() {
            return (0.0, [0.0; 4]);
        }
        let pad = &self.bearing.pads[i];
        let tr = pad.transition(x, y, tilt, radial);
        let z = -tr.g / REGULARIZED_BEYOND;
        let (ramp, dramp_dg) = if z <= 0.0 {
            (0.0, 0.0)
        } else if z >= 1.0 {
            (1.0, 0.0)
        } else {
            (z, -1.0 / REGULARIZED_BEYOND)
        };
        let (sn, cs) = pad.pivot_angle.sin_cos();
        let off = tilt - super::kinematics::follow_tilt(pad.pivot_angle, x, y);
        let eps = TILT_REGULARIZATION;
        let doff = [-sn, cs, 1.0, 0.0];
        let mut d = [0.0; 4];
        for (q, dq) in d.iter_mut().enumerate() {
            *dq = eps * (dramp_dg * tr.dg[q] * off + ramp * doff[q]);
        }
        (eps * ramp * off, d)
    }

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
    /// by its static supply (module docs): with the support stiffness, the Jacobian of the
    /// static equilibrium, `-dQ/dq`. The film stiffness itself where no pad injects or the
    /// state carries no port responses.
    pub fn static_stiffness(&self, s: &TiltingPadSolution) -> DMatrix<f64> {
        self.closed_stiffness(s)
    }

    /// See [`TiltingPadModel::static_stiffness`].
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
    use crate::groups::load_of_sommerfeld;
    use crate::physical::Physical;
    use crate::tilting_pad::bearing::{Pivot, TiltingPadBearing};
    use crate::tilting_pad::coupled::Target;
    use reynolds_core::{Cavitation, LcpOptions};
    use servo::{Lap, LinearRange, ServoValve};
    use std::f64::consts::PI;

    /// The bearing of configs/active_tpjb_4pad_lbp.toml (4 pads LBP, an orifice mid-pad,
    /// two valves on the 45 and 135 degree axes) supplied at `supply_pa`.
    fn lbp_rig(supply_pa: f64) -> TiltingPadBearing {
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
            valve,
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

    /// The coupled Jacobian of an injected bearing (ports closed by their static supply,
    /// the injected pads' tilt regularization) against central differences of its residual,
    /// off the equilibrium at S 0.63, where the upper pads recede and carry only their
    /// orifices' pressure islands (tilt stiffness about 1e-5 of the load per C). Tolerance:
    /// 1e-4 of each entry plus 1e-9 (the step of 1e-5 C moves no cavitation boundary across
    /// a node here; measured agreement 7 digits). The same entries with the ports held at
    /// their pressure (the film stiffness as it comes from Lund's fields) are off by more
    /// than 1e-3 of the largest entry: the closure is what makes Newton exact.
    #[test]
    fn closed_jacobian_matches_finite_differences() {
        let b = lbp_rig(2e6);
        let m =
            TiltingPadModel::new(&b, &GridSpec::uniform(30, 30), Cavitation::SwiftStieber).unwrap();
        let w = load_of_sommerfeld(0.63);
        let u0 = vec![0.5365, 0.0001, 0.8052, -0.12, -0.88, 0.0466];
        let lcp = LcpOptions::default();
        let unloaded = vec![false; 4];
        let target = Target::Load(w);
        let state = |u: &[f64]| m.at_state(u, None, &lcp).unwrap().0;
        let s0 = state(&u0);
        let (_, j0) = m.residual_and_jacobian(&target, &s0, &unloaded);
        let scale = j0.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let mut held_off: f64 = 0.0;
        for c in 0..u0.len() {
            let h = 1e-5;
            let (mut up, mut um) = (u0.clone(), u0.clone());
            up[c] += h;
            um[c] -= h;
            let (rp, _) = m.residual_and_jacobian(&target, &state(&up), &unloaded);
            let (rm, _) = m.residual_and_jacobian(&target, &state(&um), &unloaded);
            for row in 0..u0.len() {
                let fd = (rp[row] - rm[row]) / (2.0 * h);
                let got = j0[(row, c)];
                assert!(
                    (fd - got).abs() < 1e-4 * fd.abs() + 1e-9,
                    "J[{row}][{c}] = {got:e}, central difference {fd:e}"
                );
                if row < 2 {
                    // The journal rows with the ports held: -K / w.
                    let held = -s0.film_stiffness[(row, c)] / w;
                    held_off = held_off.max((held - fd).abs());
                }
            }
        }
        assert!(
            held_off > 1e-3 * scale,
            "held ports agree to {held_off:e} of {scale:e}: the closure is not tested"
        );
    }

    /// The coupled iteration and the nested one find the same equilibrium of the injected
    /// bearing over the bench's loads (S 3 .. 0.04): light loads with every pad loaded, heavy
    /// ones whose upper pads carry only their orifices' islands. Both solve the same
    /// equations (the regularized tilt rows) to tolerance 1e-7 (the nested one its pads to
    /// 1e-9), so the journal agrees within 2e-6 C (measured: 2.5e-7 at most) and each tilt
    /// within `4 tol / (K_dd / w + eps)` or 2e-6 C, whichever is larger (a pad residual of
    /// `tol` moves the tilt by `tol / (K_dd / w + eps)`; measured: loaded pads 3.4e-7, weak
    /// upper pads 1.5e-3 at S 0.043, where their bound is about 0.15). The coupled iteration
    /// needs no nested fallback and at most 120 pad factorizations per point (measured: 20
    /// to 72 at these five loads).
    #[test]
    fn coupled_matches_nested_on_the_active_example() {
        let b = lbp_rig(2e6);
        let m =
            TiltingPadModel::new(&b, &GridSpec::uniform(30, 30), Cavitation::SwiftStieber).unwrap();
        let opts = NewtonOptions {
            tolerance: 1e-7,
            max_iterations: 100,
            ..NewtonOptions::default()
        };
        for k in [0, 6, 7, 11, 19] {
            let s = 3.0 * 0.8f64.powi(k);
            let w = load_of_sommerfeld(s);
            let new = m.at_sommerfeld(s, &opts).unwrap();
            let old = m.at_sommerfeld_nested(s, &opts).unwrap();
            eprintln!(
                "S {s:.4}: coupled {} factorizations, nested {}; dx {:.1e} dy {:.1e} dtilt {:?}",
                new.factorizations,
                old.factorizations,
                new.x - old.x,
                new.y - old.y,
                new.tilts
                    .iter()
                    .zip(&old.tilts)
                    .map(|(a, b)| format!("{:.1e}", a - b))
                    .collect::<Vec<_>>()
            );
            assert!(!new.nested_fallback, "S {s}: nested fallback");
            assert!(new.factorizations <= 120, "S {s}: {}", new.factorizations);
            assert!(
                (new.x - old.x).abs() < 2e-6 && (new.y - old.y).abs() < 2e-6,
                "S {s}"
            );
            let kf = m.closed_stiffness(&new);
            for (i, (a, b)) in new.tilts.iter().zip(&old.tilts).enumerate() {
                let kdd = kf[(2 + i, 2 + i)] / w + TILT_REGULARIZATION;
                let bound = (4.0 * opts.tolerance / kdd.abs()).max(2e-6);
                assert!(
                    (a - b).abs() < bound,
                    "S {s} pad {}: {a} vs {b} (bound {bound:e})",
                    i + 1
                );
            }
        }
    }
}
