//! Frequency reduction of a tilting-pad bearing's coefficients to the journal.
//!
//! With `Z = K + j w B` (w = excitation / running speed) over journal (j) and pad (p)
//! coordinates, pad inertia `M_p` and pivot impedance `Z_pivot`:
//! `Z_red(w) = Z_jj - Z_jp (Z_pp + Z_pivot - w^2 M_p)^-1 Z_pj`, `K = Re Z_red`,
//! `B = Im Z_red / w`. The pad blocks are independent, so the inverse is block diagonal:
//! small dense algebra per frequency, no Reynolds solve.

use super::coefficients::TiltingPadSolution;
use crate::actuation::{ActuatedSolution, PortLinearization};
use crate::reduced::{off_zero, Reduced};
use nalgebra::{Complex, DMatrix};

impl TiltingPadSolution {
    /// Full impedance `Z(w) = K + K_s + j w (B + B_s) - w^2 M` over all coordinates, at
    /// frequency ratio `w` (excitation / running speed).
    pub fn impedance(&self, w: f64) -> DMatrix<Complex<f64>> {
        let n = self.film_stiffness.nrows();
        DMatrix::from_fn(n, n, |r, c| {
            Complex::new(
                self.film_stiffness[(r, c)] + self.support_stiffness[(r, c)]
                    - w * w * self.inertia[(r, c)],
                w * (self.film_damping[(r, c)] + self.support_damping[(r, c)]),
            )
        })
    }

    /// Reduced journal coefficients at frequency ratio `w`: pad coordinates condensed with
    /// the pad blocks inverted one pad at a time (module docs). At `w = 0`, `B` is the limit
    /// `Im Z_red / w` for small `w`, evaluated at `w = 1e-6`.
    pub fn reduced(&self, w: f64) -> Reduced {
        let wz = off_zero(w);
        let z = self.impedance(wz);
        let mut zr = [[z[(0, 0)], z[(0, 1)]], [z[(1, 0)], z[(1, 1)]]];
        for &(a, m) in &self.pad_blocks {
            let zpp = z.view((a, a), (m, m)).clone_owned();
            if zpp.iter().all(|v| v.norm() < 1e-300) {
                continue;
            }
            if let Some(inv) = zpp.try_inverse() {
                let zjp = z.view((0, a), (2, m)).clone_owned();
                let zpj = z.view((a, 0), (m, 2)).clone_owned();
                let corr = &zjp * inv * &zpj;
                for (r, row) in zr.iter_mut().enumerate() {
                    for (c, v) in row.iter_mut().enumerate() {
                        *v -= corr[(r, c)];
                    }
                }
            }
        }
        Reduced::from_impedance(&zr, wz)
    }

    /// Reduced coefficients by inverting the whole pad block at once (a check of
    /// [`TiltingPadSolution::reduced`]); coordinates with no impedance at all (an empty row
    /// and column: the tilt of an unloaded massless pad, whose film carries nothing) are
    /// left out, as there (a pad block that cannot be inverted carries no film coupling to
    /// the journal).
    pub fn reduced_dense(&self, w: f64) -> Option<Reduced> {
        let wz = off_zero(w);
        let z = self.impedance(wz);
        let keep = carrying(&z);
        let n = keep.len();
        let zpp = DMatrix::from_fn(n, n, |r, c| z[(keep[r], keep[c])]);
        let inv = zpp.try_inverse()?;
        let zjp = DMatrix::from_fn(2, n, |r, c| z[(r, keep[c])]);
        let zpj = DMatrix::from_fn(n, 2, |r, c| z[(keep[r], c)]);
        let corr = zjp * inv * zpj;
        let zr = [
            [z[(0, 0)] - corr[(0, 0)], z[(0, 1)] - corr[(0, 1)]],
            [z[(1, 0)] - corr[(1, 0)], z[(1, 1)] - corr[(1, 1)]],
        ];
        Some(Reduced::from_impedance(&zr, wz))
    }
}

/// The coordinates beyond the journal's whose row or column of `z` is not empty.
fn carrying(z: &DMatrix<Complex<f64>>) -> Vec<usize> {
    let n = z.nrows();
    (2..n)
        .filter(|&k| (0..n).any(|j| z[(k, j)].norm() >= 1e-300 || z[(j, k)].norm() >= 1e-300))
        .collect()
}

impl ActuatedSolution for TiltingPadSolution {
    fn port_linearization(&self) -> Option<&PortLinearization> {
        self.ports.as_ref()
    }

    fn full_impedance(&self, w: f64) -> DMatrix<Complex<f64>> {
        self.impedance(w)
    }
}
