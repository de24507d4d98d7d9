//! Continuation of the coupled equilibrium ([`super::coupled`]) from a fixed easy point to
//! the prescribed one, tried by [`super::equilibrium`] for a point that the coupled
//! iteration does not find from its starts (before the nested iteration).
//!
//! A prescribed load is approached in the logarithm of the load from `S = 1`, a prescribed
//! eccentricity in the eccentricity from `0.3`, each stage started from the converged state
//! of the stage before (pads, cavitation set and unloaded state re-derived there). A stage
//! that fails halves the step. The sequence depends on the point alone (deterministic, no
//! other point of a sweep enters).

use super::coefficients::TiltingPadSolution;
use super::coupled::Target;
use super::model::TiltingPadModel;
use crate::error::GeometryError;
use crate::groups::load_of_sommerfeld;
use crate::newton::NewtonOptions;

/// The Sommerfeld numbers tried, in order, as the first stage of a load continuation.
const LOAD_STARTS: [f64; 3] = [1.0, 3.0, 0.3];

/// The eccentricities tried, in order, as the first stage of an eccentricity continuation.
const ECCENTRICITY_STARTS: [f64; 3] = [0.3, 0.5, 0.1];

/// Largest stage of a load continuation: a factor of `10^(1/4)` in the load.
const LOAD_STAGE: f64 = 0.25 * std::f64::consts::LN_10;

/// Largest stage of an eccentricity continuation.
const ECCENTRICITY_STAGE: f64 = 0.1;

/// A continuation's parameter at the goal, its first values to try, its largest stage and
/// the target at a parameter value.
type Plan = (f64, Vec<f64>, f64, fn(f64) -> Target);

/// Most halvings of the stage over a continuation.
const MAX_HALVINGS: usize = 6;

impl TiltingPadModel {
    /// Equilibrium for `target` by continuation (see the module docs); `start` is the
    /// light-load starting state for a journal guess.
    pub(super) fn by_continuation(
        &self,
        target: Target,
        start: &dyn Fn(f64) -> Vec<f64>,
        opts: &NewtonOptions,
        fact: &mut usize,
    ) -> Result<TiltingPadSolution, GeometryError> {
        let (goal, firsts, stage, param): Plan = match target {
            Target::Load(w) => (
                w.ln(),
                LOAD_STARTS
                    .iter()
                    .map(|&s| load_of_sommerfeld(s).ln())
                    .collect(),
                LOAD_STAGE,
                |l| Target::Load(l.exp()),
            ),
            Target::Eccentricity(e) => (
                e,
                ECCENTRICITY_STARTS.to_vec(),
                ECCENTRICITY_STAGE,
                Target::Eccentricity,
            ),
            Target::Journal(_) => {
                return Err(GeometryError::Invalid(
                    "no continuation for a held journal".into(),
                ))
            }
        };
        let mut last = Err(GeometryError::Invalid("no starting point".into()));
        for p0 in firsts {
            let guess = match target {
                Target::Load(_) => 0.3,
                _ => p0,
            };
            match self.coupled(param(p0), start(guess), opts, fact) {
                Ok(s) => return self.march(s, p0, goal, stage, param, opts, fact),
                Err(e) => last = Err(e),
            }
        }
        last
    }

    /// The stages from the solution `s` at parameter `p` to `goal`.
    #[allow(clippy::too_many_arguments)]
    fn march(
        &self,
        mut s: TiltingPadSolution,
        mut p: f64,
        goal: f64,
        mut stage: f64,
        param: fn(f64) -> Target,
        opts: &NewtonOptions,
        fact: &mut usize,
    ) -> Result<TiltingPadSolution, GeometryError> {
        let mut halvings = 0;
        loop {
            if p == goal {
                s.factorizations = *fact;
                return Ok(s);
            }
            let next = if (goal - p).abs() <= stage {
                goal
            } else {
                p + stage * (goal - p).signum()
            };
            let u = on_circle(self.state_of(&s), param(next));
            match self.coupled(param(next), u, opts, fact) {
                Ok(t) => {
                    s = t;
                    p = next;
                }
                Err(e) => {
                    if halvings == MAX_HALVINGS {
                        return Err(e);
                    }
                    halvings += 1;
                    stage *= 0.5;
                }
            }
        }
    }

    /// The coordinates of a solution's state.
    pub(super) fn state_of(&self, s: &TiltingPadSolution) -> Vec<f64> {
        let pads: Vec<(f64, f64)> = s
            .tilts
            .iter()
            .copied()
            .zip(s.radial.iter().copied())
            .collect();
        self.dofs.pack(s.x, s.y, &pads)
    }
}

/// The state `u` with the journal moved radially onto the prescribed eccentricity of
/// `target` (unchanged for a prescribed load): the coupled iteration moves the journal along
/// its circle only.
fn on_circle(mut u: Vec<f64>, target: Target) -> Vec<f64> {
    if let Target::Eccentricity(eps) = target {
        let phi = u[1].atan2(u[0]);
        u[0] = eps * phi.cos();
        u[1] = eps * phi.sin();
    }
    u
}
