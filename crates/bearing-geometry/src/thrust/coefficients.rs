//! The collar's 3 x 3 stiffness and damping over its axial motion and two tilts, the pad
//! coordinates condensed exactly per excitation frequency.
//!
//! Every pad sees the same film under the aligned collar, so one pad's matrices over the five
//! film modes ([`super::film`]) serve all pads: pad `k`, leading edge at `psi_k = 2 pi k / N`,
//! maps the coordinates `c = (z, phi_x, phi_y, pitch_k, roll_k)` (dimensionless: `z / C`,
//! `phi R / C`) to its mode amplitudes by `T_k`: `(z, pitch_k, roll_k, phi_x sin psi_k - phi_y
//! cos psi_k, phi_x cos psi_k + phi_y sin psi_k)`, and its impedance over `c` is
//! `T_k^T (K + j nu B) T_k` (`nu` the excitation over the running speed) plus the pad's own
//! impedance ([`super::support`]: an elastic pivot adds the pad's axial motion `u`, the film
//! at the pivot being `z - u`, with `k_p - w^2 m`; the tilts carry `-w^2 I`). Condensing the
//! free pad coordinates `f` (`u` on an elastic pivot; pitch and roll of a point pivot, pitch
//! of a line pivot, none for a fixed pad) per pad,
//!
//! ```text
//! Z_red = sum_k [ Z_cc - Z_cf Z_ff^-1 Z_fc ]_k,   K = Re Z_red,   B = Im Z_red / nu
//! ```
//!
//! and the dimensional entries are `K_ij u_Qi / u_qj` (and `/ omega` for damping) with the
//! force units `u_Q = (F, F R, F R)`, `F = mu omega R^4 / C^2`, and the coordinate units
//! `u_q = (C, C/R, C/R)`. The moments are `M_x = int p y dA`, `M_y = -int p x dA` (conjugate
//! to the tilts: the film grows by `phi_x y - phi_y x`), so `k_ij = -dQ_i/dq_j` as for the
//! axial force.

use super::film::MODES;
use super::model::{Operating, PadMatrices, ThrustModel};
pub use super::support::PadDynamics;
use crate::error::GeometryError;
use nalgebra::{Complex, DMatrix};

/// Collar coordinates: axial position and two tilts.
pub const COLLAR_DOFS: usize = 3;
/// Coordinates of the collar and one pad: `z, phi_x, phi_y, u, pitch, roll`.
pub const PAD_COORDS: usize = 6;

/// The collar block of `z` (over [`PAD_COORDS`]) with the coordinates `free` condensed:
/// `Z_cc - Z_cf Z_ff^-1 Z_fc`.
pub fn condense(
    z: &DMatrix<Complex<f64>>,
    free: &[usize],
) -> Result<DMatrix<Complex<f64>>, GeometryError> {
    let zcc = z.view((0, 0), (COLLAR_DOFS, COLLAR_DOFS)).clone_owned();
    if free.is_empty() {
        return Ok(zcc);
    }
    let nf = free.len();
    let zff = DMatrix::from_fn(nf, nf, |a, b| z[(free[a], free[b])]);
    let zfc = DMatrix::from_fn(nf, COLLAR_DOFS, |a, j| z[(free[a], j)]);
    let zcf = DMatrix::from_fn(COLLAR_DOFS, nf, |i, b| z[(i, free[b])]);
    let x = zff
        .lu()
        .solve(&zfc)
        .ok_or_else(|| GeometryError::Invalid("the pad's impedance is singular".into()))?;
    Ok(zcc - zcf * x)
}

/// The collar's coefficients (SI): row/column order `z, phi_x, phi_y`; `k[0][0]` in N/m,
/// `k[1][1]` in N m/rad, `k[0][1]` in N/rad, `k[1][0]` in N m/m; damping likewise per
/// unit rate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CollarCoefficients {
    pub k: [[f64; COLLAR_DOFS]; COLLAR_DOFS],
    pub c: [[f64; COLLAR_DOFS]; COLLAR_DOFS],
}

impl ThrustModel {
    /// The pad's own impedance on its coordinates `u, pitch, roll` (dimensionless, as the
    /// film's): pivot stiffness minus mass times the excitation squared on `u`, minus the
    /// inertia about the pivot times it on the tilts (module docs).
    pub fn pad_impedance(&self, nu: f64, op: &Operating) -> [f64; 3] {
        let d = &self.dynamics;
        let (f, r, c) = (self.force_unit(op), self.bearing.outer_m, self.c());
        let w = nu / self.units(op).time_s;
        let axial = match d.pivot_stiffness_n_per_m.is_finite() {
            true => (d.pivot_stiffness_n_per_m - w * w * d.pad_mass_kg) * c / f,
            false => 0.0,
        };
        let tilt = -w * w * d.pad_inertia_kg_m2 * c / (f * r * r);
        [axial, tilt, tilt]
    }

    /// The collar's coefficients at the excitation `nu` (the excitation frequency times the
    /// time unit `t_u`: the frequency ratio when running, [`ThrustModel::units`]) from one
    /// pad's matrices over all film modes (module docs).
    pub fn collar_coefficients(
        &self,
        m: &PadMatrices,
        nu: f64,
        op: &Operating,
    ) -> Result<CollarCoefficients, GeometryError> {
        if !(nu > 0.0) || !nu.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "frequency ratio must be positive, got {nu}"
            )));
        }
        // Coordinates per pad: z, phi_x, phi_y, u (the pad's axial motion on its pivot),
        // pitch, roll; free: u on an elastic pivot, the free tilts.
        let elastic = self.dynamics.pivot_stiffness_n_per_m.is_finite();
        let mut free: Vec<usize> = if elastic { vec![3] } else { vec![] };
        free.extend(self.free_for(op).iter().map(|&d| d + 3));
        let pad = self.pad_impedance(nu, op);
        let n = self.bearing.pads;
        let zl = DMatrix::from_fn(MODES, MODES, |i, j| Complex::new(m.k[i][j], nu * m.b[i][j]));
        let mut red = DMatrix::<Complex<f64>>::zeros(COLLAR_DOFS, COLLAR_DOFS);
        for k in 0..n {
            let (s, c) = (2.0 * std::f64::consts::PI * k as f64 / n as f64).sin_cos();
            // T_k: mode amplitudes (rows) of the coordinates (columns) z, phi_x, phi_y, u,
            // pitch, roll (the film at the pivot is z - u).
            let mut t = DMatrix::<Complex<f64>>::zeros(MODES, PAD_COORDS);
            let one = |v: f64| Complex::new(v, 0.0);
            t[(0, 0)] = one(1.0);
            t[(0, 3)] = one(-1.0);
            t[(1, 4)] = one(1.0);
            t[(2, 5)] = one(1.0);
            t[(3, 1)] = one(s);
            t[(3, 2)] = one(-c);
            t[(4, 1)] = one(c);
            t[(4, 2)] = one(s);
            let mut z = t.transpose() * &zl * &t;
            for (d, zp) in pad.iter().enumerate() {
                z[(3 + d, 3 + d)] += zp;
            }
            red += condense(&z, &free)?;
        }
        let (f, r, cc) = (self.force_unit(op), self.bearing.outer_m, self.c());
        let uq = [f, f * r, f * r];
        let uc = [cc, cc / r, cc / r];
        let t_u = self.units(op).time_s;
        let mut out = CollarCoefficients {
            k: [[0.0; COLLAR_DOFS]; COLLAR_DOFS],
            c: [[0.0; COLLAR_DOFS]; COLLAR_DOFS],
        };
        for i in 0..COLLAR_DOFS {
            for j in 0..COLLAR_DOFS {
                let s = uq[i] / uc[j];
                out.k[i][j] = red[(i, j)].re * s;
                out.c[i][j] = red[(i, j)].im / nu * s * t_u;
            }
        }
        Ok(out)
    }
}
