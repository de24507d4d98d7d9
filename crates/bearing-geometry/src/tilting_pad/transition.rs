//! The loaded/unloaded transition of a pad, in closed form.
//!
//! With `phi = theta - theta_i` and the pad's motion folded into the effective journal
//! position (see [`super::kinematics`]), the film of a pad is
//!
//! ```text
//! h = c_p - (c_p - 1 + r) cos(phi) - t sin(phi)
//! dh/dphi = a sin(phi) - t cos(phi),     a = c_p - 1 + r
//! ```
//!
//! with `c_p = C_p/C`, `r = x cos(theta_i) + y sin(theta_i) - s` the journal's approach to the
//! pad along its pivot line and `t = -x sin(theta_i) + y cos(theta_i) + d` the tangential
//! offset of the journal from the pad's centre of curvature (tilt `d` included). On a pad of
//! less than 180 degrees `cos(phi) > 0`, so the film diverges over the whole pad
//! (`dh/dphi >= 0`) exactly when `t <= a tan(phi)` for every `phi` of the pad, i.e.
//!
//! ```text
//! g = t - t*(a) <= 0,    t*(a) = a tan(phi_s) (a > 0),  a tan(phi_e) (a <= 0)
//! ```
//!
//! (`phi_s < 0 < phi_e` the pad's edges about its pivot). A diverging film carries no
//! Swift-Stieber pressure: the pad is unloaded and its moment vanishes for every tilt with
//! `g <= 0`. `g = 0` is the tilt at which the film is just diverging (its slope zero at the
//! leading edge for `a > 0`, at the trailing edge for `a < 0`); for `a = 0` it is the uniform
//! film `h = 1 - r`. `g` is piecewise linear in the coordinates.

use super::bearing::Pad;

/// Below this `g` (units of C) a pad's film counts as diverging everywhere.
pub(super) const DIVERGING: f64 = 1e-12;

/// Half-width (units of C) of the band of `a` and `g` in which a pad counts as exactly at the
/// transition (its film uniform). A pad there carries pressures below what the equilibrium
/// iteration resolves (its moment scales with `a`, below `1e-6` of the load at the
/// tolerances used), and its linearization is within `O(sqrt(a))` of the uniform film's
/// (docs/tilting-pad-equilibrium.md, measured there).
pub(super) const AT_TRANSITION: f64 = 1e-6;

/// A pad's film with respect to the transition (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Transition {
    /// Distance beyond the just-diverging tilt (units of C): `g <= 0` is unloaded.
    pub(super) g: f64,
    /// `a = c_p - 1 + r`: positive when the film's narrowest point lies on the pad's
    /// leading side.
    pub(super) a: f64,
    /// Tangential offset `t` (tilt included).
    pub(super) t: f64,
    /// `dg/d(x, y, tilt, radial)`.
    pub(super) dg: [f64; 4],
}

/// What a pad's film is at a state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum FilmState {
    /// Converging somewhere: carries pressure.
    Loaded,
    /// Diverging over the whole pad: no pressure, cavitated.
    Diverging,
    /// Uniform (the pad at the transition, `|a|, |g| <= AT_TRANSITION`): no static pressure;
    /// linearized as the full uniform film `h = c_p` (Couette and squeeze terms on every
    /// node), the limit of a loaded pad's linearization as `a -> 0`.
    Uniform,
}

impl Pad {
    /// The pad's transition quantities with the journal at `(x, y)` and the pad at `tilt`,
    /// `radial`.
    pub(super) fn transition(&self, x: f64, y: f64, tilt: f64, radial: f64) -> Transition {
        let (s, c) = self.pivot_angle.sin_cos();
        let cp = 1.0 / (1.0 - self.preload);
        let a = cp - 1.0 + x * c + y * s - radial;
        let t = -x * s + y * c + tilt;
        let edge = if a > 0.0 { self.start } else { self.end };
        let tan = (edge - self.pivot_angle).tan();
        Transition {
            g: t - a * tan,
            a,
            t,
            dg: [-s - tan * c, c - tan * s, 1.0, tan],
        }
    }

    /// The pad's film state at a state.
    pub(super) fn film_state(&self, x: f64, y: f64, tilt: f64, radial: f64) -> FilmState {
        let tr = self.transition(x, y, tilt, radial);
        if tr.a.abs() <= AT_TRANSITION && tr.g.abs() <= AT_TRANSITION.sqrt() {
            FilmState::Uniform
        } else if tr.g > DIVERGING {
            FilmState::Loaded
        } else {
            FilmState::Diverging
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tilting_pad::bearing::Pivot;

    fn pad(offset: f64, preload: f64, pivot_deg: f64) -> Pad {
        let arc = 80f64.to_radians();
        let p = pivot_deg.to_radians();
        Pad {
            start: p - offset * arc,
            end: p + (1.0 - offset) * arc,
            pivot_angle: p,
            preload,
            pivot: Pivot::Rigid,
            mass_kg: 0.0,
            inertia_kg_m2: 0.0,
        }
    }

    /// `g` against the film itself: `g <= 0` exactly when the sampled film never
    /// decreases, and `dg` against central differences.
    #[test]
    fn transition_matches_the_film_and_its_derivatives() {
        for (k, &(off, m, piv)) in [(0.5, 0.0, 90.0), (0.65, 0.3, 200.0), (0.5, 0.5, 10.0)]
            .iter()
            .enumerate()
        {
            let p = pad(off, m, piv);
            let land = p.land();
            for j in 0..200 {
                let q = [
                    0.3 * ((j * 7 + k) as f64).sin(),
                    0.3 * ((j * 3) as f64).cos(),
                    0.6 * ((j * 5) as f64).sin(),
                    0.1 * ((j * 11) as f64).cos(),
                ];
                let tr = p.transition(q[0], q[1], q[2], q[3]);
                let (xe, ye) = p.effective(q[0], q[1], q[2], q[3]);
                let n = 400;
                let h: Vec<f64> = (0..=n)
                    .map(|i| land.film(p.start + (p.end - p.start) * i as f64 / n as f64, xe, ye))
                    .collect();
                let rises = h.windows(2).all(|w| w[1] >= w[0] - 1e-12);
                if tr.g.abs() > 1e-3 {
                    assert_eq!(rises, tr.g <= 0.0, "g = {} at {q:?}", tr.g);
                }
                for (d, &want) in tr.dg.iter().enumerate() {
                    let hstep = 1e-6;
                    let mut qp = q;
                    let mut qm = q;
                    qp[d] += hstep;
                    qm[d] -= hstep;
                    let (gp, gm) = (
                        p.transition(qp[0], qp[1], qp[2], qp[3]),
                        p.transition(qm[0], qm[1], qm[2], qm[3]),
                    );
                    if gp.a * gm.a > 0.0 {
                        let fd = (gp.g - gm.g) / (2.0 * hstep);
                        assert!((fd - want).abs() < 1e-6, "dg[{d}] {fd} vs {want}");
                    }
                }
            }
        }
    }
}
