//! The last start of a tilting pad's load equilibrium: nested, one unknown at a time.
//!
//! With a deep (unfed) recess near the pivot the pitch moment about the pivot changes sign
//! twice along the tilt at a fixed pivot film: closing for a nearly parallel film (the
//! recess's own step pressure lies downstream of the pivot), opening at moderate tilts and
//! closing again at film ratios of about 3 to 5 across the pad (measured, docs/thrust.md).
//! The second change is the stable tilt, and it exists at every pivot film; but the coupled
//! Newton over the film and the tilt, started far from the target load, steps across the
//! middle branch and fails. Here the tilt is solved first for each film (the stable root of
//! the pitch moment in the film ratio, bracketed by a scan and bisected), and the film for
//! the load by a secant on `ln W(ln h)` along that branch; the coupled Newton then finishes
//! from there (roll included).

use super::film::PadState;
use super::model::{Operating, ThrustModel};
use crate::error::GeometryError;

/// Film ratios (leading over trailing edge at the outer radius, minus 1) scanned.
const SCAN: usize = 25;
/// Bisection steps in the log of the film ratio.
const BISECT: usize = 40;
/// Secant iterations on the film, and the relative load at which they stop (the coupled
/// Newton then converges to the caller's tolerance).
const SECANT: usize = 40;
const SECANT_TOL: f64 = 1e-4;
/// Halvings of a secant step into a film without a stable tilt.
const HALVINGS: usize = 8;

impl ThrustModel {
    /// Pitch of film ratio `1 + k` at the outer radius for pivot film `h`.
    fn pitch_of_ratio(&self, h: f64, k: f64) -> f64 {
        let p = &self.pad;
        let (xl, xt) = (p.xy(0.0, 1.0).0, p.xy(p.beta, 1.0).0);
        k * h / ((1.0 + k) * xt - xl)
    }

    /// The pitch moment over the load and the load at pivot film `h`, film ratio `1 + k`.
    fn moment_at(
        &self,
        h: f64,
        k: f64,
        collar: [f64; 2],
        op: &Operating,
    ) -> Result<(f64, f64), GeometryError> {
        let mut st = PadState::aligned(h, self.pitch_of_ratio(h, k), 0.0);
        st.collar = collar;
        let ps = self.solve_pad(&st, None, op)?;
        Ok((ps.q[1] / ps.q[0].max(1e-300), ps.q[0]))
    }

    /// The stable tilt at pivot film `h`: the last change of the pitch moment from opening
    /// to closing over film ratios `1 + 1e-3 .. 1 + 10`, bisected; returns the pitch and the
    /// pad load there.
    pub(crate) fn stable_pitch(
        &self,
        h: f64,
        collar: [f64; 2],
        op: &Operating,
    ) -> Result<(f64, f64), GeometryError> {
        let ks: Vec<f64> = (0..SCAN)
            .map(|i| 1e-3 * 1e4f64.powf(i as f64 / (SCAN - 1) as f64))
            .collect();
        let ms: Vec<f64> = ks
            .iter()
            .map(|&k| self.moment_at(h, k, collar, op).map(|m| m.0))
            .collect::<Result<_, _>>()?;
        let Some(i) = (1..SCAN).rev().find(|&i| ms[i - 1] > 0.0 && ms[i] <= 0.0) else {
            return Err(GeometryError::NotConverged {
                target: format!("a stable pad tilt at the pivot film {h}"),
                residual: f64::NAN,
                iterations: 0,
            });
        };
        let (mut lo, mut hi) = (ks[i - 1].ln(), ks[i].ln());
        for _ in 0..BISECT {
            let mid = 0.5 * (lo + hi);
            if self.moment_at(h, mid.exp(), collar, op)?.0 > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let k = (0.5 * (lo + hi)).exp();
        let (_, w) = self.moment_at(h, k, collar, op)?;
        Ok((self.pitch_of_ratio(h, k), w))
    }

    /// The pivot film and stable tilt that carry the pad load `target` (secant on `ln W`
    /// against `ln h` along the stable branch, from `h0`).
    pub(crate) fn nested_start(
        &self,
        h0: f64,
        target: f64,
        collar: [f64; 2],
        op: &Operating,
    ) -> Result<(f64, f64), GeometryError> {
        let mut a = h0.ln();
        let (_, wa) = self.stable_pitch(a.exp(), collar, op)?;
        let mut fa = (wa / target).ln();
        // A film's load falls about as h^-2: the second point.
        let mut b = a + (0.5 * fa).clamp(-1.0, 1.0);
        for _ in 0..SECANT {
            // Where the branch has no stable tilt (too thick a film for the recess to
            // matter), step back towards the last film that had one.
            let mut found = self.stable_pitch(b.exp(), collar, op);
            for _ in 0..HALVINGS {
                if found.is_ok() {
                    break;
                }
                b = 0.5 * (a + b);
                found = self.stable_pitch(b.exp(), collar, op);
            }
            let Ok((pb, wb)) = found else {
                let unit = self.bearing.pads as f64 * self.force_unit(op);
                return Err(GeometryError::NotConverged {
                    target: format!(
                        "{:.6e} N: the pads have a stable tilt only at pivot films up to about \
                         {:.4e} m, carrying {:.6e} N there; at thicker films the pitch moment \
                         closes the pad at every film ratio from 1.001 to 11 across it, so a \
                         lighter load has no equilibrium",
                        target * unit,
                        a.exp() * self.c(),
                        (fa.exp() * target) * unit,
                    ),
                    residual: fa,
                    iterations: 0,
                });
            };
            let fb = (wb / target).ln();
            if fb.abs() < SECANT_TOL {
                return Ok((b.exp(), pb));
            }
            let slope = if fb != fa { (fb - fa) / (b - a) } else { -2.0 };
            let next = b - fb / slope.min(-1e-3);
            (a, fa) = (b, fb);
            b = next.clamp(a - 1.0, a + 1.0);
        }
        Err(GeometryError::NotConverged {
            target: format!("the pivot film for the pad load {target} on the stable tilt"),
            residual: fa,
            iterations: SECANT,
        })
    }
}
