//! The nested equilibrium iteration of earlier versions (per journal position, every pad
//! brought into equilibrium by safeguarded 1-D root searches; Newton on the journal with the
//! condensed stiffness), kept as the fallback of the coupled iteration
//! ([`super::coupled`]) for a point where that one fails. A pad that carries no pressure has
//! no moment for any tilt; a regularizing tilt stiffness of `1e-6 W` drives such a pad to
//! zero tilt. For an injected pad the regularization is the coupled iteration's
//! ([`super::injected`]: only where its film diverges everywhere), so that both paths solve
//! one problem.

use super::coefficients::TiltingPadSolution;
use super::injected::TILT_REGULARIZATION;
use super::kinematics::follow_tilt;
use super::model::TiltingPadModel;
use crate::error::GeometryError;
use crate::newton::NewtonOptions;
use reynolds_core::LcpOptions;

/// Largest change of any coordinate (units of C) in one Newton step.
const MAX_STEP: f64 = 0.25;

/// Most Gauss-Seidel sweeps over a pad's (tilt, radial) per journal position.
const PAD_SWEEPS: usize = 30;

/// Most residual evaluations of one 1-D root search.
const ROOT_EVALUATIONS: usize = 60;

/// Root of a decreasing residual `r(z)` near `z0`: Newton steps (with the slope `-dr/dz`)
/// while they go the way the residual's sign says and stay inside the bracket found so far;
/// otherwise expansion (doubling steps) until the sign changes, then bisection. `eval`
/// returns `None` where the film would close (treated as beyond the root). Returns the root
/// and the residual there (the best point found if the evaluation budget runs out).
fn root_1d(
    eval: &mut dyn FnMut(f64) -> Result<Option<(f64, f64)>, GeometryError>,
    z0: f64,
    tol: f64,
) -> Result<(f64, f64), GeometryError> {
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    let mut z = z0;
    let mut expand = 0.05;
    let mut best = (z0, f64::INFINITY);
    for _ in 0..ROOT_EVALUATIONS {
        let Some((r, slope)) = eval(z)? else {
            // Film closed: the root lies back towards the last good point.
            if z > best.0 {
                hi = hi.min(z);
            } else {
                lo = lo.max(z);
            }
            z = if lo.is_finite() && hi.is_finite() {
                0.5 * (lo + hi)
            } else {
                0.5 * (z + best.0)
            };
            continue;
        };
        if r.abs() < best.1.abs() {
            best = (z, r);
        }
        if r.abs() < tol {
            return Ok((z, r));
        }
        if r > 0.0 {
            lo = z;
        } else {
            hi = z;
        }
        let newton = z + r / slope;
        let goes_right_way = slope > 0.0 && (newton - z) * r > 0.0;
        let inside = newton > lo && newton < hi;
        z = if goes_right_way && inside && (newton - z).abs() <= MAX_STEP {
            newton
        } else if lo.is_finite() && hi.is_finite() {
            0.5 * (lo + hi)
        } else {
            let zz = z + expand * r.signum();
            expand = (2.0 * expand).min(MAX_STEP);
            zz
        };
    }
    Ok(best)
}

/// Where a Newton iteration on the journal goes next.
enum Step {
    /// The residual is below the tolerance: the solution is the equilibrium.
    Converged,
    /// No usable Jacobian.
    Stuck,
    /// Move the journal by `(dx, dy)`.
    Move(f64, f64),
}

impl TiltingPadModel {
    /// Bring every pad into equilibrium with the journal held at `(x, y)` (the pads are
    /// independent of each other): per pad, Newton on its own coordinates with its film
    /// stiffness plus support as Jacobian, steps bounded by [`MAX_STEP`], halved while the
    /// residual does not fall. `pads[i]` holds (tilt, radial) on entry (the start) and on
    /// return. `w` is the load (solver units) that scales the residuals.
    #[allow(clippy::too_many_arguments)]
    fn equilibrate_pads(
        &self,
        x: f64,
        y: f64,
        pads: &mut [(f64, f64)],
        warm: &mut [Vec<bool>],
        w: f64,
        tol: f64,
        fact: &mut usize,
    ) -> Result<(), GeometryError> {
        for i in 0..self.bearing.pads.len() {
            self.equilibrate_pad(i, x, y, &mut pads[i], &mut warm[i], w, tol, fact)?;
        }
        Ok(())
    }

    /// [`TiltingPadModel::equilibrate_pads`] for pad `i`, its (tilt, radial) in `state`.
    #[allow(clippy::too_many_arguments)]
    fn equilibrate_pad(
        &self,
        i: usize,
        x: f64,
        y: f64,
        state: &mut (f64, f64),
        warm: &mut Vec<bool>,
        w: f64,
        tol: f64,
        fact: &mut usize,
    ) -> Result<(), GeometryError> {
        let lcp = LcpOptions::default();
        let pad = self.bearing.pads[i];
        let dy = self.dynamics[i];
        let tilt_free = !self.bearing.lock_tilt;
        let radial_free = pad.moves_radially();
        if !tilt_free && !radial_free {
            return Ok(());
        }
        // Local coordinates: [tilt?, radial?].
        let pack = |t: f64, r: f64| -> Vec<f64> {
            let mut v = Vec::new();
            if tilt_free {
                v.push(t);
            }
            if radial_free {
                v.push(r);
            }
            v
        };
        let unpack = |v: &[f64]| -> (f64, f64) {
            let t = if tilt_free { v[0] } else { 0.0 };
            let r = if radial_free { v[v.len() - 1] } else { 0.0 };
            (t, r)
        };
        let follow = follow_tilt(pad.pivot_angle, x, y);
        // One coordinate at a time (Gauss-Seidel over tilt and radial), each by a
        // safeguarded 1-D root search: the residual falls as the coordinate grows
        // (a restoring film moment or force), so its sign says which way the root lies.
        let mut v = pack(state.0, state.1);
        let nloc = v.len();
        for _sweep in 0..if nloc == 1 { 1 } else { PAD_SWEEPS } {
            let mut worst: f64 = 0.0;
            for c in 0..nloc {
                let mut eval = |z: f64| -> Result<Option<(f64, f64)>, GeometryError> {
                    let mut vv = v.clone();
                    vv[c] = z;
                    let (t, r) = unpack(&vv);
                    let (xe, ye) = pad.effective(x, y, t, r);
                    if !(pad.land().min_film(xe, ye) > 1e-4) {
                        return Ok(None);
                    }
                    let blk = self.pad_block(i, x, y, t, r, Some(warm.as_slice()), &lcp, false)?;
                    *fact += blk.factorizations;
                    *warm = blk.active.clone();
                    let mut res = blk.q[2 + c];
                    let mut slope = blk.k[(2 + c, 2 + c)];
                    if tilt_free && c == 0 && self.injection[i].is_some() {
                        // An injected pad: the coupled iteration's regularization
                        // (`super::injected`), so that both paths solve one problem.
                        let (reg, dreg) = self.regularization(i, x, y, t, r);
                        res -= w * reg;
                        slope += w * dreg[2];
                    } else if tilt_free && c == 0 {
                        res -= TILT_REGULARIZATION * w * (z - follow);
                        slope += TILT_REGULARIZATION * w;
                    } else {
                        res -= dy.pivot_stiffness * z + dy.chamber_force;
                        slope += dy.pivot_stiffness;
                    }
                    Ok(Some((res, slope)))
                };
                let (z, r0) = root_1d(&mut eval, v[c], tol * w)?;
                worst = worst.max(r0.abs() / w);
                v[c] = z;
            }
            if worst < tol {
                break;
            }
        }
        *state = unpack(&v);
        Ok(())
    }

    /// Equilibrium with the load along +x: Newton on the journal position (prescribed load
    /// `w`, solver units) or on its attitude (prescribed eccentricity), with the pads brought
    /// into equilibrium at every journal position ([`TiltingPadModel::equilibrate_pads`]) and
    /// the statically condensed stiffness (`Z_red` at zero frequency) as Jacobian.
    /// Its factorizations are added to `fact` (whether it converges or not); a solution's
    /// count is `fact`'s total.
    pub(super) fn legacy_newton(
        &self,
        w_or_none: Option<f64>,
        fixed_eccentricity: Option<f64>,
        u0: Vec<f64>,
        opts: &NewtonOptions,
        fact: &mut usize,
    ) -> Result<TiltingPadSolution, GeometryError> {
        let settled = LcpOptions::default();
        let npads = self.bearing.pads.len();
        let (t0, r0) = self.dofs.unpack(&u0);
        let mut pads: Vec<(f64, f64)> = t0.into_iter().zip(r0).collect();
        let mut warm: Vec<Vec<bool>> = vec![Vec::new(); npads];
        let (mut x, mut y) = (u0[0], u0[1]);
        // Load scale for the pad residuals: the prescribed load, or the film force of the
        // starting state.
        let mut w = match w_or_none {
            Some(w) => w,
            None => {
                let (s0, _) = self.at_state(&u0, None, &settled)?;
                *fact += s0.factorizations;
                s0.load().max(1e-12)
            }
        };
        let pad_tol = 0.01 * opts.tolerance;
        let mut res = f64::INFINITY;
        let mut previous: Option<(f64, f64, f64)> = None;
        let mut backtracks = 0;
        for _ in 0..opts.max_iterations {
            self.equilibrate_pads(x, y, &mut pads, &mut warm, w, pad_tol, fact)?;
            let u = self.dofs.pack(x, y, &pads);
            let (mut sol, w2) = self.at_state(&u, Some(&warm), &settled)?;
            *fact += sol.factorizations;
            warm = w2;
            let [fx, fy] = sol.force;
            // Backtrack when the residual grew: a pad that starts or stops carrying load
            // makes the condensed stiffness jump, and full Newton steps then oscillate about
            // the transition.
            let now = match fixed_eccentricity {
                None => (fx + w).hypot(fy) / w,
                Some(_) => fy.atan2(-fx).abs(),
            };
            if let Some((xp, yp, rp)) = previous {
                if now > rp && backtracks < opts.max_halvings {
                    backtracks += 1;
                    x = 0.5 * (x + xp);
                    y = 0.5 * (y + yp);
                    if let Some(eps) = fixed_eccentricity {
                        let phi = y.atan2(x);
                        x = eps * phi.cos();
                        y = eps * phi.sin();
                    }
                    continue;
                }
            }
            backtracks = 0;
            previous = Some((x, y, now));
            let step = match fixed_eccentricity {
                None => load_step(&sol, w, opts, &mut res),
                Some(eps) => {
                    w = sol.load().max(1e-12);
                    attitude_step(&sol, eps, x, y, opts, &mut res)
                }
            };
            let (dx, dy) = match step {
                Step::Converged => {
                    sol.factorizations = *fact;
                    return Ok(sol);
                }
                Step::Stuck => break,
                Step::Move(dx, dy) => (dx, dy),
            };
            (x, y) = self.bounded_move(x, y, dx, dy, &pads, opts)?;
        }
        Err(GeometryError::NotConverged {
            target: String::new(),
            residual: res,
            iterations: opts.max_iterations,
        })
    }

    /// The state with the journal held at `(x, y)` and every pad brought into equilibrium by
    /// [`TiltingPadModel::equilibrate_pads`] (pad residuals below `tol` of `w`).
    pub(super) fn legacy_pads_at(
        &self,
        x: f64,
        y: f64,
        w: f64,
        tol: f64,
    ) -> Result<TiltingPadSolution, GeometryError> {
        let u0 = self.start(x, y);
        let (t0, r0) = self.dofs.unpack(&u0);
        let mut pads: Vec<(f64, f64)> = t0.into_iter().zip(r0).collect();
        let mut warm: Vec<Vec<bool>> = vec![Vec::new(); pads.len()];
        let mut fact = 0;
        self.equilibrate_pads(x, y, &mut pads, &mut warm, w, tol, &mut fact)?;
        let u = self.dofs.pack(x, y, &pads);
        Ok(self.at_state(&u, Some(&warm), &LcpOptions::default())?.0)
    }

    /// The journal moved by `(dx, dy)` within the trust region ([`MAX_STEP`]), the step
    /// halved while a film would close.
    fn bounded_move(
        &self,
        x: f64,
        y: f64,
        dx: f64,
        dy: f64,
        pads: &[(f64, f64)],
        opts: &NewtonOptions,
    ) -> Result<(f64, f64), GeometryError> {
        let big = dx.abs().max(dy.abs());
        let mut scale = if big > MAX_STEP { MAX_STEP / big } else { 1.0 };
        for _ in 0..=opts.max_halvings {
            let u2 = self.dofs.pack(x + scale * dx, y + scale * dy, pads);
            if self.min_film(&u2) > 1e-4 {
                return Ok((x + scale * dx, y + scale * dy));
            }
            scale *= 0.5;
        }
        Err(GeometryError::OutsideClearance {
            target: String::new(),
            eccentricity: x.hypot(y),
        })
    }
}

/// Newton step on the journal position for the load `w` along +x:
/// `F(q + d) ~ F(q) - K0 d = (-w, 0)`; `res` receives the relative force residual.
fn load_step(sol: &TiltingPadSolution, w: f64, opts: &NewtonOptions, res: &mut f64) -> Step {
    let [fx, fy] = sol.force;
    *res = (fx + w).hypot(fy) / w;
    if *res < opts.tolerance {
        return Step::Converged;
    }
    let k0 = sol.reduced(0.0).k;
    let det = k0[0][0] * k0[1][1] - k0[0][1] * k0[1][0];
    if !(det.abs() > 0.0) || !det.is_finite() {
        return Step::Stuck;
    }
    let (rx, ry) = (fx + w, fy);
    Step::Move(
        (k0[1][1] * rx - k0[0][1] * ry) / det,
        (-k0[1][0] * rx + k0[0][0] * ry) / det,
    )
}

/// Newton step on the journal's attitude at eccentricity `eps` (the film force along -x);
/// `res` receives the attitude residual (rad).
fn attitude_step(
    sol: &TiltingPadSolution,
    eps: f64,
    x: f64,
    y: f64,
    opts: &NewtonOptions,
    res: &mut f64,
) -> Step {
    let [fx, fy] = sol.force;
    let (g, h) = (-fx, fy);
    let psi = h.atan2(g);
    *res = psi.abs();
    if *res < opts.tolerance {
        return Step::Converged;
    }
    let k0 = sol.reduced(0.0).k;
    let phi = y.atan2(x);
    let (qx, qy) = (-eps * phi.sin(), eps * phi.cos());
    let dfx = -(k0[0][0] * qx + k0[0][1] * qy);
    let dfy = -(k0[1][0] * qx + k0[1][1] * qy);
    let dpsi = (g * dfy + h * dfx) / (g * g + h * h);
    if !(dpsi.abs() > 0.0) || !dpsi.is_finite() {
        return Step::Stuck;
    }
    let phi2 = phi + (-psi / dpsi).clamp(-0.5, 0.5);
    Step::Move(eps * phi2.cos() - x, eps * phi2.sin() - y)
}
