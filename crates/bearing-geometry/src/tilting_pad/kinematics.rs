//! Kinematics of a tilting-pad bearing: its generalized coordinates and the film of each pad.
//!
//! Pad `i` pivots at angle `theta_i`. Its generalized coordinates, in units of the bearing
//! clearance `C`, are the tilt `d_i = (R_p + t) delta_i / C` (`delta_i` the tilt angle,
//! positive in the direction of rotation, `R_p + t` the distance from the pad's centre of
//! curvature to the pivot) and, for a flexible pivot or a hydraulic chamber, the radial pivot
//! displacement `s_i` (positive outwards). The film of pad `i` with the journal at `(x, y)`:
//!
//! ```text
//! h = C_p/C - (C_p/C - 1) cos(theta - theta_i) - x cos(theta) - y sin(theta)
//!     - d_i sin(theta - theta_i) + s_i cos(theta - theta_i)
//! ```
//!
//! (a rotation `delta` of the pad about the pivot moves its centre of curvature by
//! `(R_p + t) delta` perpendicular to the pivot line, hence the `sin` term; the sign is checked
//! against finite differences in the tests). So `dh/dd_i = -sin(theta - theta_i)`,
//! `dh/ds_i = cos(theta - theta_i)`, and a pad's film depends on the journal and its own
//! coordinates only.

use super::bearing::{Pad, TiltingPadBearing};
use crate::land::{d_film_dx, d_film_dy, Land};
use reynolds_core::grid::{Field, Grid};
use std::ops::Deref;

impl Pad {
    /// The pad's surface as a film arc (its lobe offset towards the pivot).
    pub(super) fn land(&self) -> Land {
        Land {
            start: self.start,
            end: self.end,
            preload: self.preload,
            offset_angle: self.pivot_angle,
        }
    }

    /// The journal position that gives the same film without the pad's own motion.
    pub(super) fn effective(&self, x: f64, y: f64, tilt: f64, radial: f64) -> (f64, f64) {
        let (s, c) = self.pivot_angle.sin_cos();
        (x - tilt * s - radial * c, y + tilt * c - radial * s)
    }

    /// The film of the pad on `grid` with the journal at `(x, y)` and the pad at `tilt`,
    /// `radial`.
    pub(super) fn film(&self, grid: &Grid, x: f64, y: f64, tilt: f64, radial: f64) -> Field {
        let (xe, ye) = self.effective(x, y, tilt, radial);
        let land = self.land();
        grid.sample_theta(&|t| land.film(t, xe, ye))
    }
}

/// `dh/dd` of a pad pivoting at `pivot_angle`, at angle `theta`.
#[inline]
fn d_film_d_tilt(theta: f64, pivot_angle: f64) -> f64 {
    -(theta - pivot_angle).sin()
}

/// `dh/ds` of a pad pivoting at `pivot_angle`, at angle `theta`.
#[inline]
fn d_film_d_radial(theta: f64, pivot_angle: f64) -> f64 {
    (theta - pivot_angle).cos()
}

/// What a generalized coordinate is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Dof {
    X,
    Y,
    Tilt(usize),
    Radial(usize),
}

/// The generalized coordinates of a bearing, in the order of the full matrices
/// ([`TiltingPadBearing::dof_names`]): `x`, `y`, then per pad its tilt (unless locked) and,
/// for a moving pivot, its radial coordinate.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(super) struct Coordinates {
    dofs: Vec<Dof>,
    n_pads: usize,
}

impl Deref for Coordinates {
    type Target = [Dof];
    fn deref(&self) -> &[Dof] {
        &self.dofs
    }
}

/// The coordinates a pad's film depends on (global numbering) and `dh/dq` for each, sampled
/// on the pad's grid.
pub(super) struct PadDerivatives {
    pub(super) dofs: Vec<usize>,
    pub(super) fields: Vec<Field>,
}

impl Coordinates {
    pub(super) fn of(bearing: &TiltingPadBearing) -> Coordinates {
        let mut dofs = vec![Dof::X, Dof::Y];
        for (i, p) in bearing.pads.iter().enumerate() {
            if !bearing.lock_tilt {
                dofs.push(Dof::Tilt(i));
            }
            if p.moves_radially() {
                dofs.push(Dof::Radial(i));
            }
        }
        Coordinates {
            dofs,
            n_pads: bearing.pads.len(),
        }
    }

    /// The pads' (tilts, radial coordinates) of state `u`.
    pub(super) fn unpack(&self, u: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let n = self.n_pads;
        let (mut t, mut r) = (vec![0.0; n], vec![0.0; n]);
        for (k, d) in self.dofs.iter().enumerate() {
            match *d {
                Dof::Tilt(i) => t[i] = u[k],
                Dof::Radial(i) => r[i] = u[k],
                _ => {}
            }
        }
        (t, r)
    }

    /// The state vector from the journal position and the pads' (tilt, radial).
    pub(super) fn pack(&self, x: f64, y: f64, pads: &[(f64, f64)]) -> Vec<f64> {
        self.dofs
            .iter()
            .map(|d| match *d {
                Dof::X => x,
                Dof::Y => y,
                Dof::Tilt(i) => pads[i].0,
                Dof::Radial(i) => pads[i].1,
            })
            .collect()
    }

    /// (first coordinate, count) of each pad's coordinates.
    pub(super) fn pad_blocks(&self) -> Vec<(usize, usize)> {
        let mut out: Vec<(usize, usize)> = Vec::new();
        let mut last = None;
        for (k, d) in self.dofs.iter().enumerate() {
            let pad = match *d {
                Dof::Tilt(i) | Dof::Radial(i) => i,
                _ => continue,
            };
            if last == Some(pad) {
                if let Some(b) = out.last_mut() {
                    b.1 += 1;
                }
            } else {
                out.push((k, 1));
                last = Some(pad);
            }
        }
        out
    }

    /// Smallest film over `pads` for state `u`.
    pub(super) fn min_film(&self, pads: &[Pad], u: &[f64]) -> f64 {
        let (t, r) = self.unpack(u);
        pads.iter()
            .enumerate()
            .map(|(i, p)| {
                let (xe, ye) = p.effective(u[0], u[1], t[i], r[i]);
                p.land().min_film(xe, ye)
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// The coordinates pad `i`'s film depends on (`x`, `y` and its own) and their film
    /// derivatives on `grid`.
    pub(super) fn pad_derivatives(&self, i: usize, pad: &Pad, grid: &Grid) -> PadDerivatives {
        let tp = pad.pivot_angle;
        let mut dofs = Vec::new();
        let mut fields = Vec::new();
        for (kk, d) in self.dofs.iter().enumerate() {
            let f = match *d {
                Dof::X => grid.sample_theta(&d_film_dx),
                Dof::Y => grid.sample_theta(&d_film_dy),
                Dof::Tilt(j) if j == i => grid.sample_theta(&|t: f64| d_film_d_tilt(t, tp)),
                Dof::Radial(j) if j == i => grid.sample_theta(&|t: f64| d_film_d_radial(t, tp)),
                _ => continue,
            };
            dofs.push(kk);
            fields.push(f);
        }
        PadDerivatives { dofs, fields }
    }
}

/// The tilt that cancels the journal's displacement across the pivot line: the film of a
/// pad depends on the journal position and the tilt only through the radial component
/// `x cos(theta_i) + y sin(theta_i)` and the sum `t + d` of the tangential component
/// `t = -x sin(theta_i) + y cos(theta_i)` and the tilt `d`; `d = -t` is where a pad with a
/// central pivot has a film symmetric about its pivot.
pub(super) fn follow_tilt(pivot_angle: f64, x: f64, y: f64) -> f64 {
    let (s, c) = pivot_angle.sin_cos();
    x * s - y * c
}
