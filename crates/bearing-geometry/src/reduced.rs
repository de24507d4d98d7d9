//! Reduced 2 x 2 journal coefficients, and the condensation of a full impedance over journal
//! and other coordinates (pads, ports) to them: with `Z` split into journal (j) and other (p)
//! coordinates, `Z_red = Z_jj - Z_jp Z_pp^-1 Z_pj`, `K = Re Z_red`, `B = Im Z_red / w`
//! (w = excitation / running speed). Shared by every bearing family and by the actuation.

use nalgebra::{Complex, DMatrix};

/// Reduced 2 x 2 journal coefficients at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reduced {
    pub k: [[f64; 2]; 2],
    pub b: [[f64; 2]; 2],
}

impl Reduced {
    /// `K = Re Z_red`, `B = Im Z_red / w` of a reduced impedance at frequency ratio `w`
    /// (already moved off zero by the caller).
    pub(crate) fn from_impedance(zr: &[[Complex<f64>; 2]; 2], w: f64) -> Reduced {
        let mut k = [[0.0; 2]; 2];
        let mut b = [[0.0; 2]; 2];
        for i in 0..2 {
            for j in 0..2 {
                k[i][j] = zr[i][j].re;
                b[i][j] = zr[i][j].im / w;
            }
        }
        Reduced { k, b }
    }
}

/// The frequency ratio at which coefficients at `w` are evaluated: `w`, or `1e-6` at `w = 0`
/// (there `B` is the limit `Im Z_red / w` for small `w`).
pub(crate) fn off_zero(w: f64) -> f64 {
    if w == 0.0 {
        1e-6
    } else {
        w
    }
}

/// Reduce a full impedance over journal and pad coordinates to the journal's 2 x 2 (pad blocks
/// inverted as a whole), as coefficients at frequency ratio `w`.
pub fn reduce_dense(z: &DMatrix<Complex<f64>>, w: f64) -> Option<Reduced> {
    let w = off_zero(w);
    let n = z.nrows();
    let mut zr = [[z[(0, 0)], z[(0, 1)]], [z[(1, 0)], z[(1, 1)]]];
    if n > 2 {
        let zpp = z.view((2, 2), (n - 2, n - 2)).clone_owned();
        let inv = zpp.try_inverse()?;
        let corr = z.view((0, 2), (2, n - 2)).clone_owned() * inv * z.view((2, 0), (n - 2, 2));
        for i in 0..2 {
            for j in 0..2 {
                zr[i][j] -= corr[(i, j)];
            }
        }
    }
    Some(Reduced::from_impedance(&zr, w))
}
