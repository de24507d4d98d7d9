//! Static equilibrium of a tilting-pad bearing as one coupled problem (docs/
//! tilting-pad-equilibrium.md).
//!
//! Unknowns `v`: the journal (its position for a prescribed load, its attitude for a
//! prescribed eccentricity, none when it is held) and every pad coordinate. Residuals, each
//! scaled by the load `w`:
//!
//! - journal: `(Q_x + w, Q_y) / w` (prescribed load) or the attitude of the film force,
//!   `atan2(Q_y, -Q_x)` (prescribed eccentricity: the force along -x);
//! - tilt of a loaded pad: its moment `Q_d / w`; of an unloaded pad: `-g`, the distance of its
//!   tilt from the tilt at which its film is just diverging ([`super::transition`]);
//! - radial coordinate: `(Q_s - k_pivot s - F_chamber) / w`.
//!
//! The Jacobian is exact apart from the cavitation boundary's motion: `-K / w` for the film
//! rows (`K` the film stiffness over all coordinates, journal-pad cross terms included, as
//! for the coefficients), `-dg` for an unloaded pad. Each evaluation takes one
//! Swift-Stieber active-set step per pad (warm-started), so the cavitation sets and the
//! coordinates converge together. The step is solved in the least-squares sense (a pad
//! exactly at the transition makes the Jacobian singular), limited to [`MAX_STEP`] per
//! coordinate, and halved while the residual norm does not fall or a film would close.
//!
//! The pads' state is an active set: a loaded pad whose step would leave its film diverging
//! everywhere (`g <= 0`) becomes unloaded, its tilt projected to `g = 0`. An unloaded pad
//! whose journal approaches it (`a > 0`: the film's narrowest point on its leading side) is
//! released: a diverging film that starts to converge at its leading edge has its pressure
//! ahead of the pivot, so its moment tilts it forward into the loaded region, where it has a
//! root; it restarts at the tilt whose film is symmetric about the pivot (`t = 0`).
//!
//! Injected pads (active lubrication, [`super::injected`]): their film rows use the
//! stiffness with the ports closed by their static supply, a pad whose film diverges
//! everywhere is regularized as in the nested iteration (its orifice's island gives it a
//! moment without a root), a coordinate of theirs that the step would move by more than
//! [`MAX_STEP`] is held there with the rest of the step solved again, and the cavitation
//! sets settle below [`SETTLE_INJECTED`].

use super::coefficients::TiltingPadSolution;
use super::kinematics::Dof;
use super::model::TiltingPadModel;
use super::transition::{FilmState, AT_TRANSITION, DIVERGING};
use crate::error::GeometryError;
use crate::newton::NewtonOptions;
use nalgebra::{DMatrix, DVector};
use reynolds_core::LcpOptions;

/// Largest change of any coordinate (units of C) in one Newton step.
const MAX_STEP: f64 = 0.25;

/// Largest change of the attitude (rad) in one Newton step.
const MAX_TURN: f64 = 0.5;

/// Smallest film (units of C) an iterate may have.
const MIN_FILM: f64 = 1e-4;

/// Most times one pad may be released from the unloaded state (against cycling).
const MAX_RELEASES: usize = 4;

/// Most Swift-Stieber active-set steps per pad and evaluation far from the solution.
const LCP_STEPS: usize = 2;

/// Residual below which every evaluation settles the cavitation sets.
const SETTLE_BELOW: f64 = 1e-3;

/// [`SETTLE_BELOW`] for a bearing with injected pads: a receding injected pad's pressure
/// island changes its cavitation set with every step of its tilt, and settling the sets
/// before the pads have walked to their roots cost several active-set steps per pad and
/// evaluation (measured on the bench's active example, S 3 .. 0.04: 77.9 factorizations per
/// point at 1e-3, 54.5 at 1e-5, 53.9 at 3e-6; 67.6 at 3e-5, where one point took 336).
const SETTLE_INJECTED: f64 = 1e-5;

/// Tilt step (units of C) of a pad whose moment grows with its tilt: the slope that the
/// step assumes is the moment over this.
const TILT_NUDGE: f64 = 0.25;

/// Most restarts of pads found at a non-restoring root.
const MAX_RESTARTS: usize = 2;

/// Smallest tilt stiffness (relative to the load) of a loaded pad at a solution.
const RESTORING: f64 = 1e-9;

/// Iterations without the residual halving after which the iteration gives up (the next
/// start, or the nested iteration, is tried).
const STALL: usize = 30;

/// Relative singular-value cutoff of the least-squares Newton step.
const RCOND: f64 = 1e-13;

/// What an equilibrium prescribes besides the pads' balance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Target {
    /// The load `w` (solver units) along +x; unknowns: x, y and the pads.
    Load(f64),
    /// The eccentricity ratio; unknowns: the attitude and the pads.
    Eccentricity(f64),
    /// The journal held at its starting position; unknowns: the pads, residuals scaled
    /// by the load `w` (used by the unit tests: the pads alone).
    #[cfg_attr(not(test), allow(dead_code))]
    Journal(f64),
}

/// The coupled iteration's state: coordinates, the pads' unloaded flags, the cavitation
/// sets.
struct Iterate {
    u: Vec<f64>,
    unloaded: Vec<bool>,
    releases: Vec<usize>,
    warm: Vec<Vec<bool>>,
}

/// The scaled residual and Jacobian over the unknowns, and the convergence measures.
struct System {
    r: DVector<f64>,
    j: DMatrix<f64>,
    journal: f64,
    pads: f64,
    /// Per row of `r`: 1, or 0 for a pad whose moment grows with its tilt (its step follows
    /// the moment, not Newton's, so its residual need not fall on the way).
    merit_rows: DVector<f64>,
    /// The load that scales the residuals.
    scale: f64,
}

impl System {
    /// The line search's merit: the norm of the residual over `rows` (see `merit_rows`).
    fn merit(&self, rows: &DVector<f64>) -> f64 {
        self.r.component_mul(rows).norm()
    }
}

/// The best residual so far and the iterations since it last halved.
#[derive(Default)]
struct Progress {
    best: Option<f64>,
    since: usize,
}

impl Progress {
    /// Record the residual `worst`; whether the iteration has stalled ([`STALL`]).
    fn stalled(&mut self, worst: f64) -> bool {
        match self.best {
            Some(b) if !(worst < 0.5 * b) => self.since += 1,
            _ => {
                self.best = Some(worst);
                self.since = 0;
            }
        }
        self.since >= STALL
    }
}

impl Target {
    /// The load scale of a state's residuals.
    fn scale(&self, s: &TiltingPadSolution) -> f64 {
        match *self {
            Target::Load(w) | Target::Journal(w) => w,
            Target::Eccentricity(_) => s.load().max(1e-12),
        }
    }

    /// Index of the first pad coordinate among the unknowns minus 2 (the unknowns are
    /// `journal unknowns ++ u[2..]`).
    fn journal_unknowns(&self) -> usize {
        match self {
            Target::Load(_) => 2,
            Target::Eccentricity(_) => 1,
            Target::Journal(_) => 0,
        }
    }

    /// The state `u` moved by the unknowns' step `dv` (scaled by `alpha`).
    fn moved(&self, u: &[f64], dv: &DVector<f64>, alpha: f64) -> Vec<f64> {
        let nj = self.journal_unknowns();
        let mut out = u.to_vec();
        match *self {
            Target::Load(_) => {
                out[0] += alpha * dv[0];
                out[1] += alpha * dv[1];
            }
            Target::Eccentricity(eps) => {
                let phi = u[1].atan2(u[0]) + alpha * dv[0];
                out[0] = eps * phi.cos();
                out[1] = eps * phi.sin();
            }
            Target::Journal(_) => {}
        }
        for k in 2..u.len() {
            out[k] += alpha * dv[nj + k - 2];
        }
        out
    }

    /// The largest step factor that keeps every coordinate's change within the limits.
    fn step_limit(&self, dv: &DVector<f64>) -> f64 {
        let nj = self.journal_unknowns();
        let mut worst: f64 = 0.0;
        for (k, v) in dv.iter().enumerate() {
            let lim = if nj == 1 && k == 0 {
                MAX_TURN
            } else {
                MAX_STEP
            };
            worst = worst.max(v.abs() / lim);
        }
        if worst > 1.0 {
            1.0 / worst
        } else {
            1.0
        }
    }
}

impl TiltingPadModel {
    /// Equilibrium for `target` from the state `u0` (see the module docs). Its
    /// factorizations are added to `fact` (whether it converges or not); a solution's count
    /// is `fact`'s total.
    pub(super) fn coupled(
        &self,
        target: Target,
        u0: Vec<f64>,
        opts: &NewtonOptions,
        fact: &mut usize,
    ) -> Result<TiltingPadSolution, GeometryError> {
        let mut lcp = LcpOptions {
            max_iterations: LCP_STEPS,
            return_unsettled: true,
            ..LcpOptions::default()
        };
        let npads = self.bearing.pads.len();
        let mut it = Iterate {
            unloaded: vec![false; npads],
            releases: vec![0; npads],
            warm: vec![Vec::new(); npads],
            u: u0,
        };
        self.switch_pads(&mut it);
        let mut sol = self.evaluate(&mut it, &lcp, fact)?;
        let mut sys = self.system(&target, &sol, &it.unloaded);
        let mut worst = f64::INFINITY;
        let mut restarts = 0;
        let mut progress = Progress::default();
        let settle_below = if self.injection.iter().any(|p| p.is_some()) {
            SETTLE_INJECTED
        } else {
            SETTLE_BELOW
        };
        for _ in 0..opts.max_iterations {
            worst = sys.journal.max(sys.pads);
            if progress.stalled(worst) {
                break;
            }
            if self.drop_receding(&sol, &mut it) {
                sol = self.evaluate(&mut it, &lcp, fact)?;
                sys = self.system(&target, &sol, &it.unloaded);
                continue;
            }
            if worst < settle_below {
                // Near the solution the sets change little: settle them at every evaluation
                // (with a good warm start that is one factorization per pad anyway).
                lcp.max_iterations = LcpOptions::default().max_iterations;
            }
            if worst < opts.tolerance && sol.settled {
                if self.held_approached(&it) {
                    // A pad that the journal approaches held unloaded (its releases spent):
                    // not an equilibrium of the films.
                    break;
                }
                let bad = self.non_restoring(&sol, &it.unloaded, target.scale(&sol));
                if bad.is_empty() {
                    sol.factorizations = *fact;
                    return Ok(sol);
                }
                if restarts == MAX_RESTARTS {
                    break;
                }
                // Restart those pads at the tilt whose film is symmetric about the pivot.
                restarts += 1;
                for k in bad {
                    let Dof::Tilt(i) = self.dofs[k] else { continue };
                    let r = self.radial_of(&it.u, i);
                    it.u[k] -= self.bearing.pads[i]
                        .transition(it.u[0], it.u[1], it.u[k], r)
                        .t;
                }
                sol = self.evaluate(&mut it, &lcp, fact)?;
                sys = self.system(&target, &sol, &it.unloaded);
                continue;
            }
            let Some(dv) = least_squares_step(&sys) else {
                if sol.settled {
                    break;
                }
                // Every film of this set carries nothing: take the set's next step here.
                sol = self.evaluate(&mut it, &lcp, fact)?;
                sys = self.system(&target, &sol, &it.unloaded);
                continue;
            };
            let dv = self.clip_injected(&target, &mut sys, dv);
            let settled = sol.settled;
            (sol, sys) =
                self.line_search(&target, &mut it, &sys, settled, &dv, &lcp, opts, fact)?;
        }
        Err(GeometryError::NotConverged {
            target: String::new(),
            residual: worst,
            iterations: opts.max_iterations,
        })
    }

    /// One globalized step: the step `dv` within the limits, halved while a film would close
    /// or the residual norm does not fall. Accepted anyway when a pad changes state (which
    /// changes the residual's definition), when the cavitation set of either point has not
    /// settled (the residual of an unsettled set is not comparable), or at the last
    /// halving.
    #[allow(clippy::too_many_arguments)]
    fn line_search(
        &self,
        target: &Target,
        it: &mut Iterate,
        sys: &System,
        settled: bool,
        dv: &DVector<f64>,
        lcp: &LcpOptions,
        opts: &NewtonOptions,
        fact: &mut usize,
    ) -> Result<(TiltingPadSolution, System), GeometryError> {
        let merit = sys.merit(&sys.merit_rows);
        let mut alpha = target.step_limit(dv);
        for h in 0..=opts.max_halvings {
            let mut trial = Iterate {
                u: target.moved(&it.u, dv, alpha),
                unloaded: it.unloaded.clone(),
                releases: it.releases.clone(),
                warm: it.warm.clone(),
            };
            let changed = self.switch_pads(&mut trial);
            if !(self.min_film(&trial.u) > MIN_FILM) {
                alpha *= 0.5;
                continue;
            }
            let sol = self.evaluate(&mut trial, lcp, fact)?;
            let next = self.system(target, &sol, &trial.unloaded);
            let same_scale = self.system_scaled(target, &sol, &trial.unloaded, sys.scale);
            let falls = same_scale.merit(&sys.merit_rows) <= (1.0 - 1e-4 * alpha) * merit;
            it.warm = trial.warm.clone();
            let comparable = settled && sol.settled;
            if falls || changed || !comparable || h == opts.max_halvings {
                *it = trial;
                return Ok((sol, next));
            }
            alpha *= 0.5;
        }
        Err(GeometryError::OutsideClearance {
            target: String::new(),
            eccentricity: it.u[0].hypot(it.u[1]),
        })
    }

    /// The Newton step `dv` with the coordinates of injected pads that it would move by more
    /// than [`MAX_STEP`] held at that limit and the other unknowns solved again with them
    /// held (their rows dropped): a receding injected pad carries only the small pressure
    /// island of its orifice, its moment is nearly flat in its tilt (`K_dd` 1e-5 to 1e-6 of the
    /// load per C on the bench's example) and Newton's step for it is long; scaling the whole
    /// step to it (as [`Target::step_limit`] does) left the journal still. The held rows
    /// leave the merit of this step (`sys.merit_rows`): the pad walks towards its root by
    /// [`MAX_STEP`] per iteration while the rest converges.
    fn clip_injected(&self, target: &Target, sys: &mut System, dv: DVector<f64>) -> DVector<f64> {
        let nj = target.journal_unknowns();
        let n = dv.len();
        let injected = |c: usize| {
            c >= nj
                && match self.dofs.get(c + 2 - nj) {
                    Some(&Dof::Tilt(i)) | Some(&Dof::Radial(i)) => self.injection[i].is_some(),
                    _ => false,
                }
        };
        let mut held = vec![false; n];
        let mut dv = dv;
        loop {
            let mut more = false;
            for c in 0..n {
                if !held[c] && injected(c) && dv[c].abs() > MAX_STEP {
                    held[c] = true;
                    dv[c] = MAX_STEP * dv[c].signum();
                    more = true;
                }
            }
            if !more {
                break;
            }
            let free: Vec<usize> = (0..n).filter(|&c| !held[c]).collect();
            if free.is_empty() {
                break;
            }
            let jf = DMatrix::from_fn(free.len(), free.len(), |r, c| sys.j[(free[r], free[c])]);
            let rhs = DVector::from_fn(free.len(), |r, _| {
                let row = free[r];
                -sys.r[row]
                    - (0..n)
                        .filter(|&c| held[c])
                        .map(|c| sys.j[(row, c)] * dv[c])
                        .sum::<f64>()
            });
            let Some(sub) = least_squares(&jf, &rhs) else {
                break;
            };
            for (r, &c) in free.iter().enumerate() {
                dv[c] = sub[r];
            }
        }
        for (row, &h) in sys.merit_rows.iter_mut().zip(&held) {
            if h {
                *row = 0.0;
            }
        }
        dv
    }

    /// Update the pads' states at `it.u`: a loaded pad whose film diverges everywhere
    /// becomes unloaded, an unloaded pad is projected to its just-diverging tilt and, when
    /// the journal approaches it, released. Returns whether any pad changed state.
    fn switch_pads(&self, it: &mut Iterate) -> bool {
        let mut changed = false;
        for (kk, d) in self.dofs.iter().enumerate() {
            let Dof::Tilt(i) = *d else { continue };
            if self.injection[i].is_some() {
                continue;
            }
            let (x, y, r) = (it.u[0], it.u[1], self.radial_of(&it.u, i));
            let pad = &self.bearing.pads[i];
            let tr = pad.transition(x, y, it.u[kk], r);
            // A pad at the transition on its receding side (`a <= 0`) joins the unloaded
            // set, held there. (On the approached side it stays loaded: a journal passing
            // through the transition towards a pad's loaded root must not be stopped; its
            // pressure-free moment row is replaced in `system`.)
            let uniform = tr.a <= 0.0 && pad.film_state(x, y, it.u[kk], r) == FilmState::Uniform;
            if !it.unloaded[i] && (tr.g <= DIVERGING || uniform) {
                it.unloaded[i] = true;
                changed = true;
            }
            if it.unloaded[i] {
                if tr.a > AT_TRANSITION && it.releases[i] < MAX_RELEASES {
                    it.unloaded[i] = false;
                    it.releases[i] += 1;
                    it.u[kk] -= tr.t;
                    changed = true;
                } else {
                    it.u[kk] -= tr.g;
                }
            }
        }
        changed
    }

    /// Move to the unloaded set every loaded pad that the journal recedes from (`a < 0`)
    /// whose moment drives it towards its diverging film (`Q_d < 0`, `g` falls with the
    /// tilt) without restoring (`K_dd <= 0`): between its tilt and the just-diverging one
    /// its moment has no stable root on the way (a root on a branch with `K_dd <= 0` is
    /// unstable), and the moment, whose magnitude grows on the way before it vanishes at
    /// `g = 0`, would stall the line search. The pad is projected to `g = 0`. Returns
    /// whether any pad moved.
    fn drop_receding(&self, s: &TiltingPadSolution, it: &mut Iterate) -> bool {
        let mut moved = false;
        for (k, d) in self.dofs.iter().enumerate() {
            let Dof::Tilt(i) = *d else { continue };
            if it.unloaded[i] || self.injection[i].is_some() {
                continue;
            }
            let r = self.radial_of(&it.u, i);
            let tr = self.bearing.pads[i].transition(it.u[0], it.u[1], it.u[k], r);
            let pushed = s.generalized_force[k] < 0.0 && !(s.film_stiffness[(k, k)] > 0.0);
            if tr.a < -AT_TRANSITION && pushed {
                it.unloaded[i] = true;
                it.u[k] -= tr.g;
                moved = true;
            }
        }
        moved
    }

    /// The tilt coordinates of the loaded pads that the journal approaches (`a > 0`, beyond
    /// [`AT_TRANSITION`]: a pad closer to the uniform film carries vanishing pressure) but
    /// that do not sit at a restoring root of their moment (`K_dd > 0`): a root with
    /// `K_dd <= 0` is unstable, or a film whose converging part is too thin for the grid to
    /// carry pressure (a pad just past the transition, where the discrete moment vanishes).
    /// (A pad with `a <= 0` may approach its unloaded state from the loaded side, its moment
    /// and stiffness vanishing together.)
    fn non_restoring(&self, s: &TiltingPadSolution, unloaded: &[bool], w: f64) -> Vec<usize> {
        let u = self.dofs.pack(s.x, s.y, &pad_pairs(s));
        let kf = self.closed_stiffness(s);
        let mut out = Vec::new();
        for (k, d) in self.dofs.iter().enumerate() {
            let Dof::Tilt(i) = *d else { continue };
            let r = self.radial_of(&u, i);
            let a = self.bearing.pads[i].transition(s.x, s.y, s.tilts[i], r).a;
            if a > AT_TRANSITION && !unloaded[i] && !(kf[(k, k)] > RESTORING * w) {
                out.push(k);
            }
        }
        out
    }

    /// Whether a pad of the unloaded set is approached by the journal beyond the transition
    /// (`a > AT_TRANSITION`): its film converges at its leading edge, so it carries
    /// pressure and may not be held pressure-free.
    fn held_approached(&self, it: &Iterate) -> bool {
        self.dofs.iter().enumerate().any(|(k, d)| match *d {
            Dof::Tilt(i) if it.unloaded[i] => {
                let r = self.radial_of(&it.u, i);
                self.bearing.pads[i]
                    .transition(it.u[0], it.u[1], it.u[k], r)
                    .a
                    > AT_TRANSITION
            }
            _ => false,
        })
    }

    /// Whether pad `i`'s film is uniform (the pad at the transition) in the state of `s`.
    fn uniform_at(&self, s: &TiltingPadSolution, i: usize) -> bool {
        self.injection[i].is_none()
            && self.bearing.pads[i].film_state(s.x, s.y, s.tilts[i], s.radial[i])
                == FilmState::Uniform
    }

    /// Pad `i`'s radial coordinate in state `u` (zero for a rigid pivot).
    fn radial_of(&self, u: &[f64], i: usize) -> f64 {
        self.dofs
            .iter()
            .position(|d| *d == Dof::Radial(i))
            .map_or(0.0, |k| u[k])
    }

    /// The films at `it.u`, one active-set step per pad; updates the warm starts.
    fn evaluate(
        &self,
        it: &mut Iterate,
        lcp: &LcpOptions,
        fact: &mut usize,
    ) -> Result<TiltingPadSolution, GeometryError> {
        let (sol, warm) = self.at_state(&it.u, Some(&it.warm), lcp)?;
        *fact += sol.factorizations;
        for (w, new) in it.warm.iter_mut().zip(warm) {
            if !new.is_empty() {
                *w = new;
            }
        }
        Ok(sol)
    }

    /// The scaled residual and Jacobian of `target` at the state of `s` (for the tests).
    #[cfg(test)]
    pub(super) fn residual_and_jacobian(
        &self,
        target: &Target,
        s: &TiltingPadSolution,
        unloaded: &[bool],
    ) -> (DVector<f64>, DMatrix<f64>) {
        let sys = self.system(target, s, unloaded);
        (sys.r, sys.j)
    }

    /// The scaled residual and Jacobian of `target` at the state of `s`, with the pads'
    /// states `unloaded` (see the module docs).
    fn system(&self, target: &Target, s: &TiltingPadSolution, unloaded: &[bool]) -> System {
        self.system_scaled(target, s, unloaded, target.scale(s))
    }

    /// [`TiltingPadModel::system`] with the residuals scaled by the load `w` (the line
    /// search compares a trial with the scale of the point it starts from: at a prescribed
    /// eccentricity the scale is the film force, which the step changes and the Jacobian
    /// does not follow).
    fn system_scaled(
        &self,
        target: &Target,
        s: &TiltingPadSolution,
        unloaded: &[bool],
        w: f64,
    ) -> System {
        let nd = self.dofs.len();
        let mut r = DVector::zeros(nd);
        let mut j = DMatrix::zeros(nd, nd);
        let mut pads: f64 = 0.0;
        let mut rows = DVector::from_element(nd, 1.0);
        let u = self.dofs.pack(s.x, s.y, &pad_pairs(s));
        // Injected ports closed by their static supply (`super::injected`).
        let kf = self.closed_stiffness(s);
        for (k, d) in self.dofs.iter().enumerate() {
            let film_row = |r: &mut DVector<f64>, j: &mut DMatrix<f64>| {
                for c in 0..nd {
                    j[(k, c)] = -(kf[(k, c)] + s.support_stiffness[(k, c)]) / w;
                }
                r[k] = s.generalized_force[k] / w;
            };
            match *d {
                Dof::X => {
                    film_row(&mut r, &mut j);
                    r[k] += 1.0;
                }
                Dof::Y => film_row(&mut r, &mut j),
                Dof::Tilt(i) if unloaded[i] || self.uniform_at(s, i) => {
                    let tr = self.bearing.pads[i].transition(s.x, s.y, u[k], s.radial[i]);
                    // A loaded pad whose film is uniform has no moment at all; its moment's
                    // row (the uniform film's Couette terms, zero in the tilt) would pin the
                    // journal: it keeps its distance from the transition instead.
                    r[k] = if unloaded[i] { -tr.g } else { 0.0 };
                    j[(k, 0)] = -tr.dg[0];
                    j[(k, 1)] = -tr.dg[1];
                    j[(k, k)] = -tr.dg[2];
                    if let Some(kr) = self.dofs.iter().position(|q| *q == Dof::Radial(i)) {
                        j[(k, kr)] = -tr.dg[3];
                    }
                }
                Dof::Tilt(i) => {
                    film_row(&mut r, &mut j);
                    // An injected pad's tilt regularization (`super::injected`).
                    let (reg, dreg) = self.regularization(i, s.x, s.y, u[k], s.radial[i]);
                    if reg != 0.0 || dreg.iter().any(|v| *v != 0.0) {
                        r[k] -= reg;
                        j[(k, 0)] -= dreg[0];
                        j[(k, 1)] -= dreg[1];
                        j[(k, k)] -= dreg[2];
                        if let Some(kr) = self.dofs.iter().position(|q| *q == Dof::Radial(i)) {
                            j[(k, kr)] -= dreg[3];
                        }
                    }
                    // A moment that grows with the tilt (near the transition, on the way to
                    // the unstable root at the just-diverging tilt) would send the Newton
                    // step away from the stable root: step along the moment instead.
                    if !(kf[(k, k)] > 0.0) {
                        rows[k] = 0.0;
                        j[(k, k)] = -(kf[(k, k)].abs() + r[k].abs() * w / TILT_NUDGE) / w;
                    }
                }
                Dof::Radial(i) => {
                    film_row(&mut r, &mut j);
                    let dy = &self.dynamics[i];
                    r[k] -= (dy.pivot_stiffness * s.radial[i] + dy.chamber_force) / w;
                }
            }
            if k >= 2 {
                pads = pads.max(r[k].abs());
            }
        }
        let mut sys = self.reduce(target, s, r, j, pads, rows);
        sys.scale = w;
        sys
    }

    /// The residual and Jacobian over the state condensed to `target`'s unknowns.
    fn reduce(
        &self,
        target: &Target,
        s: &TiltingPadSolution,
        r: DVector<f64>,
        j: DMatrix<f64>,
        pads: f64,
        rows: DVector<f64>,
    ) -> System {
        let nd = r.len();
        let [fx, fy] = s.force;
        match *target {
            Target::Load(_) => System {
                journal: r[0].hypot(r[1]),
                r,
                j,
                pads,
                merit_rows: rows,
                scale: 0.0,
            },
            Target::Eccentricity(eps) => {
                // The attitude residual psi = atan2(Q_y, -Q_x) (zero with the force along
                // -x), d psi = (-Q_x dQ_y + Q_y dQ_x) / |Q|^2, from the rows of Q_x, Q_y.
                let (w, f2) = (self::Target::scale(target, s), fx * fx + fy * fy);
                let mut r = r;
                let mut j = j;
                r[1] = fy.atan2(-fx);
                for c in 0..nd {
                    j[(1, c)] = w * (-fx * j[(1, c)] + fy * j[(0, c)]) / f2;
                }
                let phi = s.y.atan2(s.x);
                let (dx, dy) = (-eps * phi.sin(), eps * phi.cos());
                let mut jr = j.view((1, 1), (nd - 1, nd - 1)).clone_owned();
                for row in 0..nd - 1 {
                    jr[(row, 0)] = j[(row + 1, 0)] * dx + j[(row + 1, 1)] * dy;
                }
                System {
                    journal: r[1].abs(),
                    r: r.rows(1, nd - 1).clone_owned(),
                    j: jr,
                    pads,
                    merit_rows: rows.rows(1, nd - 1).clone_owned(),
                    scale: 0.0,
                }
            }
            Target::Journal(_) => System {
                journal: 0.0,
                r: r.rows(2, nd - 2).clone_owned(),
                j: j.view((2, 2), (nd - 2, nd - 2)).clone_owned(),
                pads,
                merit_rows: rows.rows(2, nd - 2).clone_owned(),
                scale: 0.0,
            },
        }
    }
}

/// The pads' (tilt, radial) of a solution.
fn pad_pairs(s: &TiltingPadSolution) -> Vec<(f64, f64)> {
    s.tilts
        .iter()
        .copied()
        .zip(s.radial.iter().copied())
        .collect()
}

/// The Newton step `J dv = -r` in the least-squares sense (minimum norm where `J` is
/// singular); `None` without a usable Jacobian.
fn least_squares_step(sys: &System) -> Option<DVector<f64>> {
    least_squares(&sys.j, &(-&sys.r))
}

/// `j x = b` in the least-squares sense (minimum norm where `j` is singular); `None`
/// without a usable matrix.
fn least_squares(j: &DMatrix<f64>, b: &DVector<f64>) -> Option<DVector<f64>> {
    let n = b.len();
    if n == 0 {
        return Some(DVector::zeros(0));
    }
    let svd = j.clone().svd(true, true);
    let smax = svd.singular_values.max();
    if !(smax > 0.0) || !smax.is_finite() {
        return None;
    }
    svd.solve(b, RCOND * smax).ok()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid_spec::GridSpec;
    use crate::tilting_pad::bearing::{Pivot, TiltingPadBearing};
    use reynolds_core::Cavitation;

    /// The coupled Jacobian (journal-pad cross terms, the unloaded pads' rows) against
    /// central differences of the residual, off the equilibrium of a 4-pad LBP bearing with
    /// an unloaded pad, for the whole system and for the pads alone. Tolerance: 1e-3 of the
    /// largest entry (the cavitation boundary's motion, neglected in `K`, moves by less than a
    /// node for the step of 1e-6).
    #[test]
    fn jacobian_matches_finite_differences() {
        let b =
            TiltingPadBearing::equal_pads(0.5, 4, 80.0, 0.5, 0.25, 45.0, Pivot::Rigid, 0.0, 0.0)
                .unwrap();
        let m =
            TiltingPadModel::new(&b, &GridSpec::uniform(30, 15), Cavitation::SwiftStieber).unwrap();
        let sol = m.at_sommerfeld(0.5, &NewtonOptions::default()).unwrap();
        let unloaded = sol.unloaded.clone();
        // The upper pads recede (a < 0): one is unloaded, its mirror image may sit on its weak
        // loaded root (a thin converging strip at its trailing edge, K_dd > 0), both
        // equilibria of a receding pad (docs/tilting-pad-equilibrium.md). The test needs an
        // unloaded pad's rows.
        assert!(unloaded.iter().any(|&u| u), "{unloaded:?}");
        let mut u0 = m.dofs.pack(sol.x, sol.y, &pad_pairs(&sol));
        u0[0] += 0.01;
        u0[2] += 0.01;
        for (k, d) in m.dofs.iter().enumerate() {
            if let Dof::Tilt(i) = *d {
                if unloaded[i] {
                    u0[k] -= m.bearing.pads[i].transition(u0[0], u0[1], u0[k], 0.0).g + 0.05;
                }
            }
        }
        let lcp = LcpOptions::default();
        let at =
            |u: &[f64], t: &Target| m.system(t, &m.at_state(u, None, &lcp).unwrap().0, &unloaded);
        for target in [Target::Load(sol.load()), Target::Journal(sol.load())] {
            let sys = at(&u0, &target);
            let scale = sys.j.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            let first = 2 - target.journal_unknowns();
            for c in 0..sys.r.len() {
                let h = 1e-6;
                let (mut up, mut um) = (u0.clone(), u0.clone());
                up[c + first] += h;
                um[c + first] -= h;
                let (rp, rm) = (at(&up, &target).r, at(&um, &target).r);
                for row in 0..sys.r.len() {
                    let fd = (rp[row] - rm[row]) / (2.0 * h);
                    let got = sys.j[(row, c)];
                    assert!(
                        (fd - got).abs() < 1e-3 * scale,
                        "{target:?} J[{row}][{c}] = {got} vs difference {fd}"
                    );
                }
            }
        }
    }
}
