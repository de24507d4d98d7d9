//! Static equilibrium of a tilting-pad bearing.
//!
//! Unknowns: journal position, each pad's tilt and, where it moves, its radial coordinate
//! (the thesis's 2 + 2N equations). Residuals: journal force balance, zero moment about each
//! pivot, radial balance `Q_s - k_pivot s - P_chamber A_chamber = 0` (the chamber pushes the
//! pad towards the journal). They are solved together by one Newton iteration over every
//! coordinate, with the pads' unloaded state as an active set ([`super::coupled`], and
//! docs/tilting-pad-equilibrium.md): a pad whose film diverges over the whole pad carries no
//! pressure for a range of tilts and is held at the tilt at which its film is just diverging
//! (uniform, for a journal whose approach to the pad equals the pad's preload offset).

use super::coefficients::TiltingPadSolution;
use super::coupled::Target;
use super::kinematics::{follow_tilt, Dof};
use super::model::TiltingPadModel;
use crate::error::GeometryError;
use crate::groups::load_of_sommerfeld;
use crate::newton::{retarget, NewtonOptions};

/// Starting attitude (rad) of the journal: off the load line, so that a pad exactly at
/// the loaded/unloaded transition on a symmetric bearing (a side pad of a load-on-pad
/// bearing without preload) is approached from one side, where its stiffness is defined,
/// rather than sat on (see docs/tilting-pad-equilibrium.md).
const START_ATTITUDE: f64 = 0.02;

impl TiltingPadModel {
    /// Starting state: the journal guess, pads untilted, radial coordinates at their
    /// pressure-free balance.
    pub(super) fn start(&self, x: f64, y: f64) -> Vec<f64> {
        let mut u = vec![0.0; self.dofs.len()];
        u[0] = x;
        u[1] = y;
        for (kk, d) in self.dofs.iter().enumerate() {
            match *d {
                Dof::Radial(i) => {
                    let dy = &self.dynamics[i];
                    // Without film force the pad would sit at -F_chamber / k.
                    u[kk] = (-dy.chamber_force / dy.pivot_stiffness).clamp(-0.5, 0.5);
                }
                Dof::Tilt(i) => {
                    // The pad follows the journal's motion across its pivot line: the film
                    // then depends on the radial motion only (see `follow_tilt`).
                    u[kk] = follow_tilt(self.bearing.pads[i].pivot_angle, x, y);
                }
                _ => {}
            }
        }
        u
    }

    /// [`TiltingPadModel::start`] with the journal at eccentricity `e`, [`START_ATTITUDE`]
    /// off the load line; with `tilted`, every pad that the journal approaches (`a > 0`)
    /// tilted further by `a tan(phi_e)`, to the tilt at which its film converges over the
    /// whole pad with its minimum at the trailing edge (nearer a centrally pivoted pad's
    /// loaded root than the film symmetric about the pivot, where its moment grows with the
    /// tilt).
    pub(super) fn start_near(&self, e: f64, tilted: bool) -> Vec<f64> {
        let a0 = START_ATTITUDE;
        let mut u = self.start(e * a0.cos(), e * a0.sin());
        for (kk, d) in self.dofs.iter().enumerate() {
            let Dof::Tilt(i) = *d else { continue };
            let pad = &self.bearing.pads[i];
            let r = self
                .dofs
                .iter()
                .position(|q| *q == Dof::Radial(i))
                .map_or(0.0, |k| u[k]);
            let a = pad.transition(u[0], u[1], u[kk], r).a;
            if tilted && a > 0.0 {
                u[kk] += a * (pad.end - pad.pivot_angle).tan();
            }
        }
        u
    }

    /// Film force on the journal at `(x, y)` with every pad brought into equilibrium there
    /// (what a finite-difference check of the reduced stiffness differentiates), and the
    /// largest pad residual over the load `w` that scales it. The pads are balanced one at a
    /// time by the nested iteration's 1-D root searches, independently of the coupled
    /// iteration whose linearization the check judges.
    pub fn force_with_pads_in_equilibrium(
        &self,
        x: f64,
        y: f64,
        w: f64,
        tol: f64,
    ) -> Result<([f64; 2], f64), GeometryError> {
        let s = self.legacy_pads_at(x, y, w, tol)?;
        Ok((s.force, self.pad_residual(&s, w)))
    }

    /// Largest pad equilibrium residual (moment about the pivot, radial balance) over `w`.
    pub fn pad_residual(&self, s: &TiltingPadSolution, w: f64) -> f64 {
        let mut worst: f64 = 0.0;
        for (k, d) in self.dofs.iter().enumerate() {
            let r = match *d {
                Dof::Tilt(_) => s.generalized_force[k],
                Dof::Radial(i) => {
                    let dy = &self.dynamics[i];
                    s.generalized_force[k] - dy.pivot_stiffness * s.radial[i] - dy.chamber_force
                }
                _ => continue,
            };
            worst = worst.max(r.abs() / w);
        }
        worst
    }

    /// Equilibrium for a prescribed Sommerfeld number (load along +x).
    pub fn at_sommerfeld(
        &self,
        s: f64,
        opts: &NewtonOptions,
    ) -> Result<TiltingPadSolution, GeometryError> {
        if !(s > 0.0) || !s.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "Sommerfeld number must be positive and finite, got {s}"
            )));
        }
        let w = load_of_sommerfeld(s);
        // Start from a light-load guess below the pads' clearance, near the load line.
        let e0 = 0.3;
        let nested =
            |f: &mut usize| self.legacy_newton(Some(w), None, self.start(e0, 0.0), opts, f);
        self.solve(Target::Load(w), e0, nested, opts)
            .map_err(|e| retarget(e, format!("Sommerfeld number {s}")))
    }

    /// [`TiltingPadModel::at_sommerfeld`] by the nested iteration alone (the fallback of the
    /// coupled one, see docs/tilting-pad-equilibrium.md), for comparisons of the two paths.
    /// The solution is marked `nested_fallback`.
    pub fn at_sommerfeld_nested(
        &self,
        s: f64,
        opts: &NewtonOptions,
    ) -> Result<TiltingPadSolution, GeometryError> {
        if !(s > 0.0) || !s.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "Sommerfeld number must be positive and finite, got {s}"
            )));
        }
        let w = load_of_sommerfeld(s);
        fallback(self.legacy_newton(Some(w), None, self.start(0.3, 0.0), opts, &mut 0))
            .map_err(|e| retarget(e, format!("Sommerfeld number {s}")))
    }

    /// Equilibrium for a prescribed eccentricity ratio (load along +x): the pads in
    /// equilibrium, the journal's attitude such that the film force points along -x.
    pub fn at_eccentricity(
        &self,
        eps: f64,
        opts: &NewtonOptions,
    ) -> Result<TiltingPadSolution, GeometryError> {
        // Pads that tilt away let the journal pass e = C when the preload is small: the
        // limit is a closing film, which the Newton iteration reports.
        if !(eps > 0.0) || !eps.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "eccentricity must be positive and finite, got {eps}"
            )));
        }
        let nested =
            |f: &mut usize| self.legacy_newton(None, Some(eps), self.start(eps, 0.0), opts, f);
        self.solve(Target::Eccentricity(eps), eps, nested, opts)
            .map_err(|e| retarget(e, format!("eccentricity {eps}")))
    }
}

impl TiltingPadModel {
    /// The coupled iteration from the journal at eccentricity `e0`, the pads tilted and then
    /// untilted ([`TiltingPadModel::start_near`]); where both fail, the continuation of the
    /// coupled iteration ([`super::continuation`]); where that fails too, the nested
    /// iteration `nested`. A solution's factorizations count every attempt's.
    fn solve(
        &self,
        target: Target,
        e0: f64,
        nested: impl Fn(&mut usize) -> Result<TiltingPadSolution, GeometryError>,
        opts: &NewtonOptions,
    ) -> Result<TiltingPadSolution, GeometryError> {
        let mut fact = 0;
        for tilted in [true, false] {
            let r = self.coupled(target, self.start_near(e0, tilted), opts, &mut fact);
            if let Ok(s) = r {
                return self.hold_pressure_free(s);
            }
        }
        if let Ok(s) = self.by_continuation(target, &|e| self.start_near(e, false), opts, &mut fact)
        {
            return self.hold_pressure_free(s);
        }
        fallback(nested(&mut fact)).and_then(|s| self.hold_pressure_free(s))
    }
}

/// A solution of the nested iteration, marked as such.
fn fallback(
    r: Result<TiltingPadSolution, GeometryError>,
) -> Result<TiltingPadSolution, GeometryError> {
    r.map(|mut s| {
        s.nested_fallback = true;
        s
    })
}
