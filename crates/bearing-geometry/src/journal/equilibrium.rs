//! Static equilibrium of the journal.
//!
//! - Prescribed eccentricity (Raimondi-Boyd, Someya): find the attitude angle `phi` at which
//!   the film force points along -x (the load along +x), by Newton on the angle `psi` of
//!   `-F` with the derivative from the perturbation stiffness:
//!   `dF/dphi = -K (-eps sin phi, eps cos phi)`.
//! - Prescribed Sommerfeld number: find the journal centre `q = (x, y)` with
//!   `F(q) = (-W*, 0)`, `W* = 2/(pi S)`, by Newton with the stiffness as Jacobian
//!   (`dF/dq = -K`, so the step is `dq = K^-1 (F(q) - F_target)`). Safeguards: a step is
//!   shortened until the journal stays inside `max_eccentricity`, then halved (up to
//!   `max_halvings` times) while the residual does not decrease.
//!
//! The starting point is the short-bearing (Ocvirk) solution for the same load, with the
//! eccentricity capped at 0.8: cheap and in the right quadrant for any L/D.

use super::coefficients::PointSolution;
use super::model::{Model, WarmStart};
use crate::error::GeometryError;
use crate::groups::load_of_sommerfeld;
use crate::newton::{retarget, NewtonOptions};
use reynolds_core::LcpOptions;
use std::f64::consts::PI;

/// Short-bearing (Ocvirk) eccentricity for Ocvirk number `ss`, by bisection on the
/// monotone relation `Ss = (1 - e^2)^2 / (e sqrt(16 e^2 + pi^2 (1 - e^2)))`.
fn ocvirk_eccentricity(ss: f64) -> f64 {
    let f = |e: f64| {
        let q = 1.0 - e * e;
        q * q / (e * (16.0 * e * e + PI * PI * q).sqrt())
    };
    let (mut lo, mut hi) = (1e-6, 1.0 - 1e-9);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > ss {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Short-bearing attitude angle, `tan(phi) = pi sqrt(1 - e^2) / (4 e)`.
fn ocvirk_attitude(e: f64) -> f64 {
    (PI * (1.0 - e * e).sqrt()).atan2(4.0 * e)
}

/// One active-set step per Newton iteration: the journal position (or attitude) and the
/// cavitation set converge together, one factorization per domain and iteration.
fn one_step() -> LcpOptions {
    LcpOptions {
        max_iterations: 1,
        return_unsettled: true,
        ..LcpOptions::default()
    }
}

impl Model {
    /// Equilibrium for a prescribed eccentricity ratio with the load along +x.
    ///
    /// Newton on the attitude angle; each iteration takes one active-set step at the current
    /// angle, and the iteration stops when the set has settled and `|psi| < tolerance`.
    pub fn at_eccentricity(
        &self,
        eps: f64,
        opts: &NewtonOptions,
    ) -> Result<PointSolution, GeometryError> {
        if !(0.0..1.0).contains(&eps) {
            return Err(GeometryError::Invalid(format!(
                "eccentricity must be in [0, 1), got {eps}"
            )));
        }
        if eps == 0.0 {
            return Err(GeometryError::NoLoad { eccentricity: eps });
        }
        let target = format!("eccentricity {eps}");
        let lcp = one_step();
        let mut phi = ocvirk_attitude(eps);
        let mut warm: Option<WarmStart> = None;
        let mut residual = f64::INFINITY;
        let mut fact = 0;
        let mut last_step: Option<(f64, f64)> = None;
        // `max_iterations` positions, each with one active-set step (the set settles along
        // with the angle).
        for it in 0..opts.max_iterations {
            let (x, y) = (eps * phi.cos(), eps * phi.sin());
            // The first position settles its set from the cold start; later ones take one
            // active-set step from the previous set.
            let l = if it == 0 { LcpOptions::default() } else { lcp };
            let (mut sol, w) = self.at_position_with(x, y, warm.as_ref(), &l)?;
            fact += sol.factorizations;
            let [fx, fy] = sol.force;
            let (g, h) = (-fx, fy);
            if !(g.hypot(h) > 0.0) {
                // A starved mass-conserving film can carry nothing at some attitudes (the
                // groove's oil fills no gap): go back half way from the last loaded angle.
                if let (true, Some((phi_prev, step))) = (self.mass_conserving, last_step) {
                    phi = phi_prev + 0.5 * step;
                    last_step = Some((phi_prev, 0.5 * step));
                    continue;
                }
                return Err(GeometryError::NoLoad { eccentricity: eps });
            }
            warm = Some(w);
            let psi = h.atan2(g);
            residual = psi.abs();
            if sol.settled && residual < opts.tolerance {
                sol.factorizations = fact;
                return Ok(sol);
            }
            // dF/dphi = -K dq/dphi, dq/dphi = eps (-sin phi, cos phi).
            let (dqx, dqy) = (-eps * phi.sin(), eps * phi.cos());
            let k = sol.stiffness;
            let dfx = -(k[0][0] * dqx + k[0][1] * dqy);
            let dfy = -(k[1][0] * dqx + k[1][1] * dqy);
            let dpsi = (g * dfy + h * dfx) / (g * g + h * h);
            if !(dpsi.abs() > 0.0) || !dpsi.is_finite() {
                break;
            }
            let step = (-psi / dpsi).clamp(-0.5, 0.5);
            last_step = Some((phi, step));
            phi += step;
        }
        Err(GeometryError::NotConverged {
            target,
            residual,
            iterations: opts.max_iterations,
        })
    }

    /// Equilibrium for a prescribed Sommerfeld number `S = mu N L D (R/C)^2 / W`, load along +x.
    ///
    /// First Newton with one active-set step per iteration (cheap, and enough from the
    /// short-bearing start in the cases tried); if that does not converge, Newton again from
    /// the start with the cavitation set settled at every iterate and the residual-decrease
    /// safeguard.
    pub fn at_sommerfeld(
        &self,
        s: f64,
        opts: &NewtonOptions,
    ) -> Result<PointSolution, GeometryError> {
        if !(s > 0.0) || !s.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "Sommerfeld number must be positive and finite, got {s}"
            )));
        }
        let w = load_of_sommerfeld(s);
        let ld = self.bearing().length_to_diameter;
        let e0 = ocvirk_eccentricity(PI * s * ld * ld).clamp(0.05, 0.8);
        let phi0 = ocvirk_attitude(e0);
        // Start from the equilibrium on the coarse grid (itself started from a coarser one),
        // a second-order-accurate guess for a quarter of the cost per factorization; the
        // short-bearing (Ocvirk) solution where there is no coarse grid or it fails.
        let q0 = self
            .coarse
            .as_ref()
            .and_then(|c| c.at_sommerfeld(s, opts).ok())
            .map(|c| (c.x, c.y))
            .unwrap_or((e0 * phi0.cos(), e0 * phi0.sin()));
        let mut fact = 0;
        match self.newton_load(w, q0, opts, false, &mut fact) {
            Ok(mut sol) => {
                sol.factorizations = fact;
                Ok(sol)
            }
            Err(_) => {
                let mut sol = self
                    .newton_load(w, q0, opts, true, &mut fact)
                    .map_err(|e| retarget(e, format!("Sommerfeld number {s}")))?;
                sol.factorizations = fact;
                Ok(sol)
            }
        }
    }

    /// Newton on the journal position for the load `w` (solver units) along +x.
    pub(super) fn newton_load(
        &self,
        w: f64,
        q0: (f64, f64),
        opts: &NewtonOptions,
        robust: bool,
        fact: &mut usize,
    ) -> Result<PointSolution, GeometryError> {
        let lcp = if robust {
            LcpOptions::default()
        } else {
            one_step()
        };
        let (mut x, mut y) = q0;
        let res = |f: [f64; 2]| (f[0] + w).hypot(f[1]) / w;
        let (mut sol, mut warm) = self.at_position_with(x, y, None, &LcpOptions::default())?;
        *fact += sol.factorizations;
        let mut r = res(sol.force);
        for _ in 0..opts.max_iterations {
            if sol.settled && r < opts.tolerance {
                return Ok(sol);
            }
            let k = sol.stiffness;
            let det = k[0][0] * k[1][1] - k[0][1] * k[1][0];
            if !(det.abs() > 0.0) || !det.is_finite() {
                break;
            }
            let (rx, ry) = (sol.force[0] + w, sol.force[1]);
            let mut dx = (k[1][1] * rx - k[0][1] * ry) / det;
            let mut dy = (-k[1][0] * rx + k[0][0] * ry) / det;
            // Keep the iterate inside the clearance.
            let e_now = x.hypot(y);
            if (x + dx).hypot(y + dy) > opts.max_eccentricity {
                let lim = 0.5 * (e_now + opts.max_eccentricity);
                let scale = shrink_to(x, y, dx, dy, lim);
                dx *= scale;
                dy *= scale;
            }
            if !robust {
                let (sn, wn) = self.at_position_with(x + dx, y + dy, Some(&warm), &lcp)?;
                *fact += sn.factorizations;
                x += dx;
                y += dy;
                sol = sn;
                warm = wn;
                r = res(sol.force);
                continue;
            }
            // Halve the step while the residual does not decrease.
            let mut accepted = false;
            for _ in 0..=opts.max_halvings {
                let (xn, yn) = (x + dx, y + dy);
                match self.at_position_with(xn, yn, Some(&warm), &lcp) {
                    Ok((sn, wn)) => {
                        *fact += sn.factorizations;
                        let rn = res(sn.force);
                        if rn < r || rn < opts.tolerance {
                            x = xn;
                            y = yn;
                            warm = wn;
                            sol = sn;
                            r = rn;
                            accepted = true;
                            break;
                        }
                    }
                    Err(GeometryError::OutsideClearance { .. }) => {}
                    Err(e) => return Err(e),
                }
                dx *= 0.5;
                dy *= 0.5;
            }
            if !accepted {
                break;
            }
        }
        if sol.settled && r < opts.tolerance {
            return Ok(sol);
        }
        let e = x.hypot(y);
        if e > 0.99 * opts.max_eccentricity {
            return Err(GeometryError::OutsideClearance {
                target: String::new(),
                eccentricity: e,
            });
        }
        Err(GeometryError::NotConverged {
            target: String::new(),
            residual: r,
            iterations: opts.max_iterations,
        })
    }
}

/// Largest factor `t` in (0, 1] with `|(x, y) + t (dx, dy)| <= lim`.
fn shrink_to(x: f64, y: f64, dx: f64, dy: f64, lim: f64) -> f64 {
    // Solve |q + t d|^2 = lim^2 for the positive root.
    let a = dx * dx + dy * dy;
    let b = 2.0 * (x * dx + y * dy);
    let c = x * x + y * y - lim * lim;
    if a == 0.0 {
        return 1.0;
    }
    let disc = (b * b - 4.0 * a * c).max(0.0);
    ((-b + disc.sqrt()) / (2.0 * a)).clamp(0.0, 1.0)
}
