//! Operating points: a prescribed film, or the collar position (and the pads' tilts) that
//! carry a given load; the axial coefficients with the pad tilts condensed.
//!
//! # Load equilibrium
//!
//! Unknowns `u = ln h_p` (the film at the pivot, or on a fixed pad's land: the collar's axial
//! position) and, for tilting pads, the pitch (and the roll of a point pivot). Residuals
//! `ln(W(q) / W_target)` and the pad's moments about the pivot divided by its load
//! (`Q_pitch / Q_z`, `Q_roll / Q_z`, lengths in `R`). Newton's Jacobian comes from the
//! perturbation solves on the converged factorization (the pad matrices
//! [`PadMatrices`]), with step halving while the residual does not fall or the collar would
//! touch a pad. Every pad is identical, so one pad's unknowns serve the bearing.
//!
//! A centrally pivoted flat pad has no solution: its pressure's centre lies downstream of
//! the pad's middle for every converging tilt, so the pitch moment vanishes only at zero or
//! negative pitch, where the film carries no load; the iteration reports that
//! ([`GeometryError::NotConverged`] naming the pivot) rather than a load.
//!
//! # Axial coefficients
//!
//! With `Z = K + j nu B` over the pad's coordinates (`nu` the excitation over the running
//! speed, no pad inertia) and `f` the free pad coordinates (pitch, roll of a point pivot;
//! none for a fixed pad), `Z_zz,red = Z_zz - Z_zf Z_ff^-1 Z_fz`; `kzz = N Re Z_red F/C`,
//! `czz = N Im Z_red / nu F/(C omega)` with `F = mu omega R^4 / C^2` the force unit.

use super::bearing::{PivotKind, Support};
use super::film::PadState;
use super::model::{Operating, Outputs, PadMatrices, PadSolve, ThrustModel};
use crate::error::GeometryError;
use crate::newton::NewtonOptions;
use nalgebra::{Complex, DMatrix, DVector};

/// A solved operating point.
#[derive(Debug, Clone)]
pub struct ThrustPoint {
    pub outputs: Outputs,
    pub pad: PadSolve,
    pub matrices: PadMatrices,
    /// Axial stiffness (N/m) and damping (N s/m) at the frequency ratio asked for, pad
    /// coordinates condensed.
    pub kzz_n_per_m: f64,
    pub czz_n_s_per_m: f64,
    pub iterations: usize,
    pub factorizations: usize,
}

impl ThrustModel {
    /// The free pad coordinates (indices into the pad's three).
    pub fn free_dofs(&self) -> Vec<usize> {
        match self.bearing.support {
            Support::Tilting {
                pivot: PivotKind::Point,
                ..
            } => vec![1, 2],
            Support::Tilting {
                pivot: PivotKind::Line,
                ..
            } => vec![1],
            _ => vec![],
        }
    }

    /// A fixed pad at the prescribed land film (m), or a tilting pad at the prescribed pivot
    /// film with its tilts in equilibrium.
    pub fn at_film(
        &self,
        film_m: f64,
        op: &Operating,
        frequency_ratio: f64,
        newton: &NewtonOptions,
    ) -> Result<ThrustPoint, GeometryError> {
        if !(film_m > 0.0) {
            return Err(GeometryError::Invalid(format!(
                "film thickness must be positive, got {film_m} m"
            )));
        }
        self.equilibrium(film_m / self.c(), None, op, frequency_ratio, newton)
    }

    /// The point that carries `load_n` (N).
    pub fn for_load(
        &self,
        load_n: f64,
        op: &Operating,
        frequency_ratio: f64,
        newton: &NewtonOptions,
    ) -> Result<ThrustPoint, GeometryError> {
        if !(load_n > 0.0) || !load_n.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "load must be positive, got {load_n} N"
            )));
        }
        let w = load_n / (self.bearing.pads as f64 * self.force_unit(op));
        self.equilibrium(1.0, Some(w), op, frequency_ratio, newton)
    }

    /// The starting pitch: leading-edge film twice the trailing one at the pivot film `h`.
    fn start_pitch(&self, h: f64) -> f64 {
        if self.free_dofs().is_empty() {
            return 0.0;
        }
        let p = &self.pad;
        let (xl, _) = p.xy(0.0, p.rho_p);
        let (xt, _) = p.xy(p.beta, p.rho_p);
        // h - pitch xl = 2 (h - pitch xt)  =>  pitch = h / (2 xt - xl)
        h / (2.0 * xt - xl)
    }

    /// Whether a tilting pad can carry load: at a nearly parallel film (film ratio
    /// `1 + 1e-3` across the pad) the centre of pressure lies at its most upstream position
    /// (it moves downstream as the tilt grows, from the middle of a flat pad at zero tilt
    /// towards the trailing edge, as on the plane slider); if it already lies downstream of
    /// the pivot there (`Q_pitch <= 0`), no converging tilt has zero moment about the pivot
    /// and the pad carries no load (a centrally pivoted flat pad). Returns the
    /// factorizations it took.
    fn check_pivot(&self, h: f64, target: Option<f64>, op: &Operating) -> Result<usize, GeometryError> {
        let st = PadState {
            h_pivot: h,
            pitch: 1e-3 * h / self.pitch_lever(),
            roll: 0.0,
        };
        let ps = self.solve_pad(&st, None)?;
        if ps.q[1] > 0.0 {
            return Ok(ps.sol.factorizations);
        }
        let circ = match self.bearing.support {
            Support::Tilting {
                circumferential, ..
            } => circumferential,
            _ => f64::NAN,
        };
        Err(GeometryError::NotConverged {
            target: format!(
                "{} N: the pads pivoted at {circ:.3} of the arc carry no load (at a nearly \
                 parallel film the centre of pressure already lies downstream of the pivot, \
                 so no converging tilt has zero moment about it)",
                target.map_or(f64::NAN, |w| w * self.bearing.pads as f64 * self.force_unit(op))
            ),
            residual: ps.q[1] / ps.q[0],
            iterations: 0,
        })
    }

    /// `X_trailing - X_leading` at the pivot radius (units of `R`).
    fn pitch_lever(&self) -> f64 {
        let p = &self.pad;
        p.xy(p.beta, p.rho_p).0 - p.xy(0.0, p.rho_p).0
    }

    fn residual(&self, ps: &PadSolve, target: Option<f64>) -> Vec<f64> {
        let mut r = Vec::new();
        if let Some(w) = target {
            r.push((ps.q[0].max(1e-300) / w).ln());
        }
        for &k in &self.free_dofs() {
            r.push(ps.q[k] / ps.q[0].max(1e-300));
        }
        r
    }

    fn equilibrium(
        &self,
        h0: f64,
        target: Option<f64>,
        op: &Operating,
        nu: f64,
        newton: &NewtonOptions,
    ) -> Result<ThrustPoint, GeometryError> {
        let free = self.free_dofs();
        let mut st = PadState {
            h_pivot: h0,
            pitch: self.start_pitch(h0),
            roll: 0.0,
        };
        let mut factorizations = 0;
        if !free.is_empty() {
            factorizations += self.check_pivot(h0, target, op)?;
        }
        let mut ps = self.solve_pad(&st, None)?;
        factorizations += ps.sol.factorizations;
        let mut mats = self.matrices(&ps)?;
        let mut res = self.residual(&ps, target);
        let norm = |r: &[f64]| r.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        let mut iterations = 0;
        let describe = || match self.bearing.support {
            Support::Tilting {
                circumferential, ..
            } => format!(
                "{} N on pads pivoted at {circumferential:.3} of the arc",
                target.map_or(f64::NAN, |w| w * self.bearing.pads as f64 * self.force_unit(op))
            ),
            _ => format!(
                "{} N",
                target.map_or(f64::NAN, |w| w * self.bearing.pads as f64 * self.force_unit(op))
            ),
        };
        let fail = |res: &[f64], iterations: usize| GeometryError::NotConverged {
            target: describe(),
            residual: norm(res),
            iterations,
        };
        while norm(&res) > newton.tolerance {
            if iterations == newton.max_iterations {
                return Err(fail(&res, iterations));
            }
            iterations += 1;
            // Unknowns: [ln h_p if target] + free tilts.
            let cols: Vec<usize> = target.iter().map(|_| 0).chain(free.iter().copied()).collect();
            let n = cols.len();
            let q0 = ps.q[0];
            let mut jac = DMatrix::<f64>::zeros(n, n);
            for (b, &j) in cols.iter().enumerate() {
                let chain = if j == 0 { st.h_pivot } else { 1.0 };
                // dQ_i/dq_j = -K_ij
                let dq = |i: usize| -mats.k[i][j] * chain;
                let mut a = 0;
                if target.is_some() {
                    jac[(0, b)] = dq(0) / q0;
                    a = 1;
                }
                for (row, &k) in free.iter().enumerate() {
                    jac[(a + row, b)] = dq(k) / q0 - ps.q[k] * dq(0) / (q0 * q0);
                }
            }
            let step = jac
                .lu()
                .solve(&-DVector::from_vec(res.clone()))
                .ok_or_else(|| fail(&res, iterations))?;
            let mut t = 1.0;
            let mut accepted = false;
            for _ in 0..=newton.max_halvings {
                let mut trial = st;
                for (b, &j) in cols.iter().enumerate() {
                    match j {
                        0 => trial.h_pivot = st.h_pivot * (t * step[b]).clamp(-2.0, 2.0).exp(),
                        1 => trial.pitch += t * step[b],
                        _ => trial.roll += t * step[b],
                    }
                }
                if let Ok(tp) = self.solve_pad(&trial, Some(ps.sol.active_set())) {
                    factorizations += tp.sol.factorizations;
                    let tr = self.residual(&tp, target);
                    if tp.q[0] > 0.0 && norm(&tr) < norm(&res) {
                        st = trial;
                        ps = tp;
                        res = tr;
                        accepted = true;
                        break;
                    }
                }
                t *= 0.5;
            }
            if !accepted || (!free.is_empty() && !(st.pitch > 0.0)) {
                return Err(fail(&res, iterations));
            }
            mats = self.matrices(&ps)?;
        }
        let (kzz, czz) = self.axial(&mats, &free, nu, op)?;
        Ok(ThrustPoint {
            outputs: self.outputs(&ps, op),
            pad: ps,
            matrices: mats,
            kzz_n_per_m: kzz,
            czz_n_s_per_m: czz,
            iterations,
            factorizations,
        })
    }

    /// Axial coefficients with the free pad coordinates condensed (module docs).
    pub fn axial(
        &self,
        m: &PadMatrices,
        free: &[usize],
        nu: f64,
        op: &Operating,
    ) -> Result<(f64, f64), GeometryError> {
        if !(nu > 0.0) {
            return Err(GeometryError::Invalid(format!(
                "frequency ratio must be positive, got {nu}"
            )));
        }
        let z = |i: usize, j: usize| Complex::new(m.k[i][j], nu * m.b[i][j]);
        let mut red = z(0, 0);
        if !free.is_empty() {
            let n = free.len();
            let zff = DMatrix::from_fn(n, n, |a, b| z(free[a], free[b]));
            let zfz = DVector::from_fn(n, |a, _| z(free[a], 0));
            let zzf = DMatrix::from_fn(1, n, |_, b| z(0, free[b]));
            let x = zff.lu().solve(&zfz).ok_or_else(|| {
                GeometryError::Invalid("the pad's tilt impedance is singular".into())
            })?;
            red -= (zzf * x)[(0, 0)];
        }
        let n = self.bearing.pads as f64;
        let f = self.force_unit(op);
        let c = self.c();
        Ok((n * red.re * f / c, n * red.im / nu * f / (c * op.speed_rad_s)))
    }
}
