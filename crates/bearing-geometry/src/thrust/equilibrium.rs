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
//! negative pitch, where the film carries no load (the iterates tilt back towards parallel
//! and thin the film without end). When the iteration fails on tilting pads, a scan from a
//! nearly parallel film up to a film ratio of 11 ([`ThrustModel::scan_pitch`]) either
//! brackets a stable tilt to start again from (pads with pockets can have the pitch moment
//! change sign more than once) or shows the moment closing the pad at every tilt, and the
//! error then says the pads carry no load ([`GeometryError::NotConverged`] naming the pivot).
//!
//! The coefficients at the solved point are in [`super::coefficients`].

use super::bearing::{PivotKind, Support};
use super::coefficients::CollarCoefficients;
use super::film::{PadState, MODES, PAD_DOFS};
use super::model::{Operating, Outputs, PadMatrices, PadSolve, ThrustModel};
use crate::error::GeometryError;
use crate::newton::NewtonOptions;
use nalgebra::{DMatrix, DVector};

/// The film (units of `C`) at which the hydrostatic capacity at rest is taken.
pub const LIFT_OFF_FILM: f64 = 1e-3;

/// A solved operating point.
#[derive(Debug, Clone)]
pub struct ThrustPoint {
    pub outputs: Outputs,
    pub pad: PadSolve,
    /// The pad's matrices over every film mode.
    pub matrices: PadMatrices,
    /// The collar's 3 x 3 coefficients (axial, two tilts) at the frequency ratio asked for,
    /// pad coordinates condensed; `kzz_n_per_m`, `czz_n_s_per_m` are their first entries.
    pub collar: CollarCoefficients,
    pub kzz_n_per_m: f64,
    pub czz_n_s_per_m: f64,
    pub iterations: usize,
    pub factorizations: usize,
}

/// One pad in equilibrium (its moments about the pivot zero, and its load the target's
/// share where a load is prescribed).
#[derive(Debug, Clone)]
pub struct PadEquilibrium {
    pub pad: PadSolve,
    /// The matrices of the pad coordinates' modes (columns 0..3).
    pub matrices: PadMatrices,
    pub iterations: usize,
    pub factorizations: usize,
}

impl ThrustModel {
    /// The free pad coordinates at `op`: none at rest (the pads held level for the
    /// hydrostatic lift-off), else [`ThrustModel::free_dofs`].
    pub fn free_for(&self, op: &Operating) -> Vec<usize> {
        match op.running() {
            true => self.free_dofs(),
            false => Vec::new(),
        }
    }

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
        self.check_operating(op)?;
        if !(film_m > 0.0) {
            return Err(GeometryError::Invalid(format!(
                "film thickness must be positive, got {film_m} m"
            )));
        }
        let eq = self.equilibrium(film_m / self.c(), None, [0.0, 0.0], op, newton)?;
        self.point(eq, op, frequency_ratio)
    }

    /// The point that carries `load_n` (N).
    pub fn for_load(
        &self,
        load_n: f64,
        op: &Operating,
        frequency_ratio: f64,
        newton: &NewtonOptions,
    ) -> Result<ThrustPoint, GeometryError> {
        self.check_operating(op)?;
        if !(load_n > 0.0) || !load_n.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "load must be positive, got {load_n} N"
            )));
        }
        let w = load_n / (self.bearing.pads as f64 * self.force_unit(op));
        if !op.running() {
            self.check_lift_off(load_n, w, op, newton)?;
        }
        let eq = self.equilibrium(1.0, Some(w), [0.0, 0.0], op, newton)?;
        self.point(eq, op, frequency_ratio)
    }

    /// At rest: refuse a load beyond the hydrostatic capacity, the load at a closing film
    /// ([`LIFT_OFF_FILM`] of `C`), where every pocket is at its supply pressure. The error
    /// gives the lift-off supply pressure of the load (every supply scaled in proportion).
    fn check_lift_off(
        &self,
        load_n: f64,
        w: f64,
        op: &Operating,
        newton: &NewtonOptions,
    ) -> Result<(), GeometryError> {
        let eq = self.equilibrium(LIFT_OFF_FILM, None, [0.0, 0.0], op, newton)?;
        let cap = eq.pad.q[0];
        if w < cap {
            return Ok(());
        }
        let cap_n = cap * self.bearing.pads as f64 * self.force_unit(op);
        let ps = self.feeds.max_supply_pa();
        Err(GeometryError::Invalid(format!(
            "{load_n} N exceeds the hydrostatic capacity at rest, {cap_n:.6e} N (the load at a \
             closing film, every pocket at its supply pressure): the pads do not lift; lifting \
             {load_n} N needs a supply of {:.6e} Pa",
            ps * w / cap
        )))
    }

    /// The point's outputs and coefficients from a pad in equilibrium under the aligned
    /// collar (the responses to the collar-tilt modes added on the same factorization).
    fn point(
        &self,
        eq: PadEquilibrium,
        op: &Operating,
        frequency_ratio: f64,
    ) -> Result<ThrustPoint, GeometryError> {
        let matrices = self.matrices(&eq.pad, MODES)?;
        let collar = self.collar_coefficients(&matrices, frequency_ratio, op)?;
        Ok(ThrustPoint {
            outputs: self.outputs(&eq.pad, op),
            kzz_n_per_m: collar.k[0][0],
            czz_n_s_per_m: collar.c[0][0],
            collar,
            pad: eq.pad,
            matrices,
            iterations: eq.iterations,
            factorizations: eq.factorizations,
        })
    }

    /// The collar's force and moments `[F_z (N), M_x, M_y (N m)]` (`M = int p (y, -x) dA`,
    /// conjugate to the tilts `phi_x`, `phi_y`) with the collar at the pivot film `film_m`
    /// and tilted by `phi_x`, `phi_y` (rad), every pad in its own equilibrium (a fixed pad:
    /// as it is). The pad whose leading edge is at `2 pi k / N` is pad `k`.
    pub fn misaligned(
        &self,
        film_m: f64,
        phi_x: f64,
        phi_y: f64,
        op: &Operating,
        newton: &NewtonOptions,
    ) -> Result<[f64; 3], GeometryError> {
        let n = self.bearing.pads;
        let r = self.bearing.outer_m;
        let scale = r / self.c();
        let (fu, mu) = (self.force_unit(op), self.force_unit(op) * r);
        let mut out = [0.0; 3];
        for k in 0..n {
            let (s, c) = (2.0 * std::f64::consts::PI * k as f64 / n as f64).sin_cos();
            let collar = [
                (phi_x * s - phi_y * c) * scale,
                (phi_x * c + phi_y * s) * scale,
            ];
            let eq = self.equilibrium(film_m / self.c(), None, collar, op, newton)?;
            let q = eq.pad.q;
            out[0] += q[0] * fu;
            out[1] += (s * q[3] + c * q[4]) * mu;
            out[2] += (-c * q[3] + s * q[4]) * mu;
        }
        Ok(out)
    }

    /// The starting pitch: leading-edge film twice the trailing one at the pivot film `h`.
    fn start_pitch(&self, h: f64, op: &Operating) -> f64 {
        if self.free_for(op).is_empty() {
            return 0.0;
        }
        let p = &self.pad;
        let (xl, _) = p.xy(0.0, p.rho_p);
        let (xt, _) = p.xy(p.beta, p.rho_p);
        // h - pitch xl = 2 (h - pitch xt)  =>  pitch = h / (2 xt - xl)
        h / (2.0 * xt - xl)
    }

    /// A starting pitch for tilting pads whose first iteration failed: the pitch moment
    /// about the pivot at the pivot film `h` over film ratios `1 + K` across the pad at its
    /// outer radius (leading over trailing edge), `K = 1e-3 .. 10`; the first change from a moment that opens the pad (`Q_pitch > 0`) to
    /// one that closes it brackets a stable tilt, and the start is its geometric middle. With
    /// the moment closing at every ratio (the centre of pressure downstream of the pivot: a
    /// centrally pivoted flat pad) no converging tilt has zero moment and the pads carry no
    /// load: that is the error. Returns the start and the factorizations taken.
    fn scan_pitch(
        &self,
        h: f64,
        collar: [f64; 2],
        target: Option<f64>,
        op: &Operating,
    ) -> Result<(f64, usize), GeometryError> {
        const RATIOS: [f64; 9] = [1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.3, 1.0, 3.0, 10.0];
        let p = &self.pad;
        // At the outer radius, where the tilt moves the film most.
        let (xl, xt) = (p.xy(0.0, 1.0).0, p.xy(p.beta, 1.0).0);
        let mut factorizations = 0;
        let mut last: Option<(f64, f64)> = None;
        let mut warm: Option<Vec<bool>> = None;
        let mut worst = f64::NEG_INFINITY;
        for k in RATIOS {
            // (h - pitch xl) / (h - pitch xt) = 1 + k
            let pitch = k * h / ((1.0 + k) * xt - xl);
            let mut st = PadState::aligned(h, pitch, 0.0);
            st.collar = collar;
            let ps = self.solve_pad(&st, warm.as_deref(), op)?;
            factorizations += ps.sol.factorizations;
            let m = ps.q[1] / ps.q[0].max(1e-300);
            worst = worst.max(m);
            if let Some((p0, m0)) = last {
                if m0 > 0.0 && m <= 0.0 {
                    return Ok(((p0 * pitch).sqrt(), factorizations));
                }
            }
            last = Some((pitch, m));
            warm = Some(ps.sol.active_set().to_vec());
        }
        let circ = match self.bearing.support {
            Support::Tilting {
                circumferential, ..
            } => circumferential,
            _ => f64::NAN,
        };
        let load = target.map_or(f64::NAN, |w| {
            w * self.bearing.pads as f64 * self.force_unit(op)
        });
        let why = if worst <= 0.0 {
            "carry no load (the centre of pressure lies downstream of the pivot at every film \
             ratio from 1.001 to 11 across the pad, so no converging tilt has zero moment about \
             it)"
        } else {
            "found no stable tilt (the pitch moment about the pivot does not change from \
             opening to closing between film ratios 1.001 and 11 across the pad)"
        };
        Err(GeometryError::NotConverged {
            target: format!("{load} N: the pads pivoted at {circ:.3} of the arc {why}"),
            residual: worst,
            iterations: 0,
        })
    }

    fn residual(&self, ps: &PadSolve, target: Option<f64>, op: &Operating) -> Vec<f64> {
        let mut r = Vec::new();
        if let Some(w) = target {
            r.push((ps.q[0].max(1e-300) / w).ln());
        }
        for &k in &self.free_for(op) {
            r.push(ps.q[k] / ps.q[0].max(1e-300));
        }
        r
    }

    /// One pad in equilibrium from the pivot film `h0` (dimensionless; the start where a
    /// pad load `target` is prescribed) under the collar-tilt components `collar`. Tilting
    /// pads start with the leading-edge film twice the trailing one; if that iteration fails,
    /// once more from the tilt that [`ThrustModel::scan_pitch`] brackets (or its error: the
    /// pads carry no load).
    pub fn equilibrium(
        &self,
        h0: f64,
        target: Option<f64>,
        collar: [f64; 2],
        op: &Operating,
        newton: &NewtonOptions,
    ) -> Result<PadEquilibrium, GeometryError> {
        let first = self.newton_from(h0, self.start_pitch(h0, op), target, collar, op, newton);
        if first.is_ok() || self.free_for(op).is_empty() {
            return first;
        }
        let (pitch, spent) = self.scan_pitch(h0, collar, target, op)?;
        let second = self.newton_from(h0, pitch, target, collar, op, newton);
        let Some(w) = target else {
            let mut eq = second?;
            eq.factorizations += spent;
            return Ok(eq);
        };
        if let Ok(mut eq) = second {
            eq.factorizations += spent;
            return Ok(eq);
        }
        // Last: the tilt for each film, then the film for the load ([`super::nested`]).
        let (h, pitch) = self.nested_start(h0, w, collar, op)?;
        let mut eq = self.newton_from(h, pitch, target, collar, op, newton)?;
        eq.factorizations += spent;
        Ok(eq)
    }

    fn newton_from(
        &self,
        h0: f64,
        pitch0: f64,
        target: Option<f64>,
        collar: [f64; 2],
        op: &Operating,
        newton: &NewtonOptions,
    ) -> Result<PadEquilibrium, GeometryError> {
        let free = self.free_for(op);
        let mut st = PadState {
            h_pivot: h0,
            pitch: pitch0,
            roll: 0.0,
            collar,
        };
        let mut factorizations = 0;
        let mut ps = self.solve_pad(&st, None, op)?;
        factorizations += ps.sol.factorizations;
        let mut mats = self.matrices(&ps, PAD_DOFS)?;
        let mut res = self.residual(&ps, target, op);
        let norm = |r: &[f64]| r.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        let mut iterations = 0;
        let describe = || match self.bearing.support {
            Support::Tilting {
                circumferential, ..
            } => format!(
                "{} N on pads pivoted at {circumferential:.3} of the arc",
                target.map_or(f64::NAN, |w| w
                    * self.bearing.pads as f64
                    * self.force_unit(op))
            ),
            _ => format!(
                "{} N",
                target.map_or(f64::NAN, |w| w
                    * self.bearing.pads as f64
                    * self.force_unit(op))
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
            let cols: Vec<usize> = target
                .iter()
                .map(|_| 0)
                .chain(free.iter().copied())
                .collect();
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
                if let Ok(tp) = self.solve_pad(&trial, Some(ps.sol.active_set()), op) {
                    factorizations += tp.sol.factorizations;
                    let tr = self.residual(&tp, target, op);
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
            mats = self.matrices(&ps, PAD_DOFS)?;
        }
        Ok(PadEquilibrium {
            pad: ps,
            matrices: mats,
            iterations,
            factorizations,
        })
    }
}
