//! The valve and controller side of the lumped dynamics about an equilibrium, and the
//! superposition of the [`super`] docs: `Z_red(w, g) = Z_0(w) + sum_v g_v R_v(w)`.

use super::lubrication::ActiveLubrication;
use super::ports::ActuatedSolution;
use crate::error::GeometryError;
use crate::physical::{Physical, Units};
use crate::reduced::{off_zero, Reduced};
use nalgebra::{Complex, DMatrix};
use servo::LinearRange;

/// The valve and controller side of the lumped dynamics, in solver units, for one
/// equilibrium: see the module docs.
#[derive(Debug, Clone)]
pub struct ActiveDynamics<'a> {
    sol: &'a dyn ActuatedSolution,
    lub: &'a ActiveLubrication,
    units: Units,
}

/// `Z_0(w)` and `R_v(w)` at one frequency, and what a gain point needs to evaluate its
/// coefficients.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyTerms {
    /// Frequency ratio.
    pub w: f64,
    /// Excitation frequency, rad/s.
    pub w_rad_s: f64,
    pub z0: [[Complex<f64>; 2]; 2],
    /// Per valve: the change of `Z_red` per unit complex gain (V/m).
    pub r: Vec<[[Complex<f64>; 2]; 2]>,
    /// Per valve: its gain scale.
    pub scale: Vec<f64>,
    pub range: LinearRange,
}

/// Controller gains of one table point: proportional (V/m) and derivative (V s/m), applied to
/// every valve (times its gain scale).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gains {
    pub p_v_per_m: f64,
    pub d_v_s_per_m: f64,
}

impl FrequencyTerms {
    /// Reduced coefficients for `gains`, with the linear range applied per valve, and whether
    /// any valve saturated.
    pub fn coefficients(&self, gains: Gains) -> (Reduced, bool) {
        self.coefficients_with(&mut |_| gains)
    }

    /// [`FrequencyTerms::coefficients`] with gains per valve (`gains[v]` for valve `v`,
    /// times its gain scale): a named gain set.
    pub fn coefficients_per_valve(&self, gains: &[Gains]) -> (Reduced, bool) {
        self.coefficients_with(&mut |v| {
            gains.get(v).copied().unwrap_or(Gains {
                p_v_per_m: 0.0,
                d_v_s_per_m: 0.0,
            })
        })
    }

    fn coefficients_with(&self, gains: &mut dyn FnMut(usize) -> Gains) -> (Reduced, bool) {
        let mut z = self.z0;
        let mut saturated = false;
        for (v, (r, &s)) in self.r.iter().zip(&self.scale).enumerate() {
            let gv = gains(v);
            let g = Complex::new(s * gv.p_v_per_m, s * self.w_rad_s * gv.d_v_s_per_m);
            if g.norm() == 0.0 {
                continue;
            }
            let limit = self.range.max_gain_v_per_m();
            let g = if g.norm() > limit {
                saturated = true;
                g * (limit / g.norm())
            } else {
                g
            };
            for a in 0..2 {
                for b in 0..2 {
                    z[a][b] += g * r[a][b];
                }
            }
        }
        (Reduced::from_impedance(&z, self.w), saturated)
    }
}

impl<'a> ActiveDynamics<'a> {
    /// The lumped dynamics of `sol` (which must carry a
    /// [`super::PortLinearization`]).
    pub fn new(
        sol: &'a dyn ActuatedSolution,
        lub: &'a ActiveLubrication,
        ph: &Physical,
    ) -> Result<Self, GeometryError> {
        if sol.port_linearization().is_none() {
            return Err(GeometryError::Invalid(
                "the solution carries no port linearization".into(),
            ));
        }
        Ok(ActiveDynamics {
            sol,
            lub,
            units: Units::new(ph),
        })
    }

    /// The port matrix `M = F + Y + j w Cap` and the journal spool-flow matrix `Gamma_v` per
    /// unit gain for each valve (n_ports x 2), at frequency ratio `w`.
    fn lumped(&self, w: f64) -> (DMatrix<Complex<f64>>, Vec<DMatrix<Complex<f64>>>) {
        let pl = self.sol.port_linearization().expect("checked in new");
        let np = self.lub.n_ports();
        let u = &self.units;
        let w_rad = w * u.speed;
        let mut m = DMatrix::from_fn(np, np, |r, c| {
            Complex::new(pl.flow_per_pressure[(r, c)], 0.0)
        });
        let mut gammas = Vec::with_capacity(self.lub.valves.len());
        for (v, l) in self.lub.valves.iter().enumerate() {
            let (a, b) = (2 * v, 2 * v + 1);
            let y = l.valve.port_admittance_m3_per_s_per_pa();
            let ys = u.pressure / u.flow;
            m[(a, a)] += y[0][0] * ys;
            m[(a, b)] += y[0][1] * ys;
            m[(b, a)] += y[1][0] * ys;
            m[(b, b)] += y[1][1] * ys;
            let cap = Complex::new(0.0, w * u.speed * l.line_capacitance_m3_per_pa * ys);
            m[(a, a)] += cap;
            m[(b, b)] += cap;
            let hv_raw = l.valve.at_frequency(w_rad);
            if self.lub.mode.controlled() && l.pressure_gain_v_per_pa != 0.0 {
                // u += G_c (P_A - P_B): spool flow H_v u into A, out of B; moved to the left.
                let hp = Complex::new(hv_raw.re, hv_raw.im) * l.pressure_gain_v_per_pa * ys;
                m[(a, a)] -= hp;
                m[(a, b)] += hp;
                m[(b, a)] += hp;
                m[(b, b)] -= hp;
            }
            // Spool flow per unit gain (V/m) per unit journal displacement (C):
            // H_v(j w) * C / flow unit, along the axis.
            let hv = Complex::new(hv_raw.re, hv_raw.im) * (u.length / u.flow);
            let (sa, ca) = l
                .sensor_axis_deg
                .unwrap_or(l.axis_deg)
                .to_radians()
                .sin_cos();
            let mut g = DMatrix::zeros(np, 2);
            if self.lub.mode.controlled() {
                g[(a, 0)] = hv * ca;
                g[(a, 1)] = hv * sa;
                g[(b, 0)] = -hv * ca;
                g[(b, 1)] = -hv * sa;
            }
            gammas.push(g);
        }
        (m, gammas)
    }

    /// `Z_eff(w)` for explicit complex gains per valve (V/m), without the affine shortcut:
    /// the controller inside the lumped linear system. Used to check
    /// [`ActiveDynamics::at_frequency`]. Over the journal and every coordinate that carries
    /// impedance: a coordinate with an empty row and column (the tilt of an unloaded massless
    /// pad) is left out, as [`ActiveDynamics::at_frequency`] leaves it out of the
    /// condensation, so that the matrix can be condensed by a dense inverse.
    pub fn impedance_with_gains(
        &self,
        w: f64,
        gains: &[Complex<f64>],
    ) -> Result<DMatrix<Complex<f64>>, GeometryError> {
        let w = off_zero(w);
        let pl = self.sol.port_linearization().expect("checked in new");
        let (m, gammas) = self.lumped(w);
        let z = self.sol.full_impedance(w);
        let n = z.nrows();
        let np = m.nrows();
        let mut rhs = DMatrix::from_fn(np, n, |r, c| {
            -Complex::new(
                pl.flow_per_displacement[(r, c)],
                w * pl.flow_per_velocity[(r, c)],
            )
        });
        for (g, gv) in gammas.iter().zip(gains) {
            for r in 0..np {
                for c in 0..2 {
                    rhs[(r, c)] += g[(r, c)] * gv;
                }
            }
        }
        let dp = m
            .lu()
            .solve(&rhs)
            .ok_or_else(|| GeometryError::Invalid("singular port system".into()))?;
        let e = DMatrix::from_fn(n, np, |r, c| {
            Complex::new(pl.force_per_pressure[(r, c)], 0.0)
        });
        let full = z - e * dp;
        let keep: Vec<usize> = (0..2).chain(carrying_coordinates(&full)).collect();
        Ok(DMatrix::from_fn(keep.len(), keep.len(), |r, c| {
            full[(keep[r], keep[c])]
        }))
    }

    /// `Z_0(w)` and the per-valve gain terms `R_v(w)` (module docs).
    /// At `w = 0` the damping is the limit `Im Z / w` for small `w`, evaluated at `w = 1e-6`
    /// (as [`crate::TiltingPadSolution::reduced`]).
    pub fn at_frequency(&self, w: f64) -> Result<FrequencyTerms, GeometryError> {
        if !(w >= 0.0) || !w.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "frequency ratio must be >= 0 and finite, got {w}"
            )));
        }
        let w = off_zero(w);
        let pl = self.sol.port_linearization().expect("checked in new");
        let (m, gammas) = self.lumped(w);
        let z = self.sol.full_impedance(w);
        let n = z.nrows();
        let np = m.nrows();
        let e = DMatrix::from_fn(n, np, |r, c| {
            Complex::new(pl.force_per_pressure[(r, c)], 0.0)
        });
        let nw = DMatrix::from_fn(np, n, |r, c| {
            Complex::new(
                pl.flow_per_displacement[(r, c)],
                w * pl.flow_per_velocity[(r, c)],
            )
        });
        let lu = m.lu();
        let minv_n = lu
            .solve(&nw)
            .ok_or_else(|| GeometryError::Invalid("singular port system".into()))?;
        // Passive-with-ports impedance: Z + E M^-1 N(w).
        let zp = &z + &e * minv_n;
        // Per valve: Delta_v = -E M^-1 Gamma_v (n x 2).
        let deltas: Vec<DMatrix<Complex<f64>>> = gammas
            .iter()
            .map(|g| {
                let s = lu.solve(g).unwrap_or_else(|| DMatrix::zeros(np, 2));
                -(&e * s)
            })
            .collect();
        let mut z0 = [[zp[(0, 0)], zp[(0, 1)]], [zp[(1, 0)], zp[(1, 1)]]];
        let mut r: Vec<[[Complex<f64>; 2]; 2]> = deltas
            .iter()
            .map(|d| [[d[(0, 0)], d[(0, 1)]], [d[(1, 0)], d[(1, 1)]]])
            .collect();
        condense_coordinates(&zp, &deltas, &mut z0, &mut r)?;
        Ok(FrequencyTerms {
            w,
            w_rad_s: w * self.units.speed,
            z0,
            r,
            scale: self.lub.valves.iter().map(|l| l.gain_scale).collect(),
            range: self.lub.range,
        })
    }
}

/// The coordinates beyond the journal's whose row or column of `z` is not empty.
fn carrying_coordinates(z: &DMatrix<Complex<f64>>) -> Vec<usize> {
    let n = z.nrows();
    (2..n)
        .filter(|&k| (0..n).any(|j| z[(k, j)].norm() > 1e-300 || z[(j, k)].norm() > 1e-300))
        .collect()
}

/// Condense the coordinates other than the journal's out of `Z_0` and every `R_v`, given the
/// passive-with-ports impedance `zp` over all coordinates and the per-valve `Delta_v`.
fn condense_coordinates(
    zp: &DMatrix<Complex<f64>>,
    deltas: &[DMatrix<Complex<f64>>],
    z0: &mut [[Complex<f64>; 2]; 2],
    r: &mut [[[Complex<f64>; 2]; 2]],
) -> Result<(), GeometryError> {
    // The ports couple the pads of a pair (the valve's load-pressure term), so the pad
    // coordinates are condensed together, not pad by pad. A coordinate with an empty
    // row and column (a fully cavitated pad with nothing holding it) carries nothing and
    // is left out, as the passive reduction skips such a pad.
    let keep = carrying_coordinates(zp);
    if !keep.is_empty() {
        let m = keep.len();
        let zpp = DMatrix::from_fn(m, m, |a, b| zp[(keep[a], keep[b])]);
        let inv = zpp
            .try_inverse()
            .ok_or_else(|| GeometryError::Invalid("singular pad impedance".into()))?;
        let zjp = DMatrix::from_fn(2, m, |a, b| zp[(a, keep[b])]);
        let zpj = DMatrix::from_fn(m, 2, |a, b| zp[(keep[a], b)]);
        let zjp_inv = zjp * inv;
        let corr = &zjp_inv * zpj;
        for i in 0..2 {
            for j in 0..2 {
                z0[i][j] -= corr[(i, j)];
            }
        }
        for (rv, d) in r.iter_mut().zip(deltas) {
            let dp = DMatrix::from_fn(m, 2, |a, b| d[(keep[a], b)]);
            let c = &zjp_inv * dp;
            for i in 0..2 {
                for j in 0..2 {
                    rv[i][j] -= c[(i, j)];
                }
            }
        }
    }
    Ok(())
}
