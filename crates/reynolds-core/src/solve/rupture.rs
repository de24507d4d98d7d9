//! The Swift-Stieber rupture boundary located inside its cell, and the cut-cell (ghost-fluid)
//! Dirichlet condition that the perturbation solves put there.
//!
//! # Where the boundary lies
//!
//! Near a rupture boundary `Gamma` the static pressure vanishes with its normal gradient, so
//! along any grid line that crosses `Gamma` it behaves like `c (s - s_Gamma)^2`: a parabola
//! with a double root at the crossing, whose square root is linear. For every face joining a
//! free unknown `P` to a cavitated unknown `C` (one layer of the discrete free boundary), take
//! the node `W` behind `P` on the same grid line and extrapolate `sqrt(p)` linearly from
//! `W` and `P` to zero: that is the crossing, stored as the fraction
//! `t = |s_Gamma - s_P| / |s_C - s_P|` of the face (the discrete complementarity solution puts
//! `C` within about half a cell of the boundary, so `t` is near `[1/2, 3/2]`; it is clamped to
//! `[0.4, 1.6]`). Faces where the fit is not defined (the node behind `P` is an edge,
//! cavitated or the mirror image of `C`, or `p_W <= p_P`) keep `t = 1`, the first-order
//! boundary at the cavitated node.
//!
//! # The static solve
//!
//! The complementarity solution is the Dirichlet solution with zero pressure on the first
//! cavitated nodes, a boundary off by up to half a cell: its pressures err by `O(h^2)`, but by
//! an amount that depends on where the boundary falls in its cell, so that they do not
//! converge smoothly. Once the set has settled, the static stencil of `P` takes instead the
//! ghost value `c (s_C - s_Gamma)^2` at `C`, the smooth extension of the double-root parabola
//! (the ghost-fluid idea: the equation at `P` sees the pressure continued across `Gamma`).
//! The ghost values depend on the pressures, so the solve is repeated on the same
//! factorization (only the right-hand side changes) until they settle, a few triangular
//! solves. The cavitated nodes keep zero pressure.
//!
//! # The perturbation solves
//!
//! The linearized Swift-Stieber problem holds the pressure perturbation at zero on the
//! (perturbed) boundary; the boundary's own motion `delta s_Gamma` contributes
//! `-dp0/dn delta s_Gamma = 0` to first order because the static gradient vanishes there, so
//! the perturbation is the solution of a Dirichlet problem on the static film region. With
//! the boundary at a fraction `t` of the face `P-C`, the flux of that face becomes
//! `g (p_P - 0) / t` (Gibou et al. 2002, a ghost value linearly extrapolated through the
//! boundary): only the diagonal of `P` changes, so the operator stays symmetric positive
//! definite and keeps its sparsity pattern. Where `t > 1` the node `C` lies in the film: its
//! perturbation is the linear profile's value there, `p_P (t - 1) / t`, so that the nodal
//! force integrals see it.

use crate::assembly::{Face, Pattern};
use crate::grid::Grid;

/// Fractions outside this range are clamped (the one-dimensional analysis gives
/// `[1/2, 3/2]`; a little margin for two-dimensional boundaries).
const T_MIN: f64 = 0.4;
const T_MAX: f64 = 1.6;

/// One face of the discrete free boundary cut by the sub-cell rupture boundary.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Cut {
    /// Free unknown `P`.
    pub u: usize,
    /// Which of `P`'s faces (E, W, N, S order of [`Pattern::faces`]).
    pub side: usize,
    /// Cavitated node `C` across the face.
    pub node: usize,
    /// Fraction of the face `P-C` at which the boundary lies.
    pub t: f64,
    /// The static pressure's smooth extension across the boundary at `C` (the double-root
    /// parabola's value there), the ghost value of the static stencil.
    pub ghost: f64,
}

/// The face opposite to side `k` (E <-> W, N <-> S).
fn opposite(k: usize) -> usize {
    k ^ 1
}

/// Distance between the two nodes of a face (theta or zbar).
fn face_length(g: &Grid, f: Face) -> f64 {
    match f {
        Face::T(k) => g.face_spacing_theta(k % g.n_theta_faces()),
        Face::Z(k) => {
            let j = k / g.nt();
            g.z()[j + 1] - g.z()[j]
        }
        Face::Mirror => 0.0,
    }
}

/// The double-root parabola `c (x - x_Gamma)^2` through `(-d0, a)` and `(0, b)` (its square
/// root is linear): the fraction `t = x_Gamma / d1` (clamped) and the parabola's value at
/// `d1`, `c (d1 - x_Gamma)^2` (the ghost value at the cavitated node), when `a > b > 0`.
fn double_root(d0: f64, d1: f64, a: f64, b: f64) -> Option<(f64, f64)> {
    if !(b > 0.0) || !(a > b) {
        return None;
    }
    let (ra, rb) = (a.sqrt(), b.sqrt());
    let slope = (ra - rb) / d0;
    let t = (rb / (slope * d1)).clamp(T_MIN, T_MAX);
    Some((t, (slope * d1 * (t - 1.0)).powi(2)))
}

/// The cut faces of a settled Swift-Stieber solution: full-field pressure `p` and the
/// cavitated flag per unknown `cav`.
pub(crate) fn cuts(pat: &Pattern, p: &[f64], cav: &[bool]) -> Vec<Cut> {
    let g = &pat.grid;
    let mut out = Vec::new();
    for (u, fs) in pat.faces.iter().enumerate() {
        if cav[u] {
            continue;
        }
        for (side, &(f, nb)) in fs.iter().enumerate() {
            let q = pat.unknown[nb];
            if f == Face::Mirror || q == usize::MAX || !cav[q] {
                continue;
            }
            let (fb, behind) = fs[opposite(side)];
            let usable = fb != Face::Mirror
                && pat.unknown[behind] != usize::MAX
                && !cav[pat.unknown[behind]];
            let (t, ghost) = if usable {
                double_root(
                    face_length(g, fb),
                    face_length(g, f),
                    p[behind],
                    p[pat.node[u]],
                )
                .unwrap_or((1.0, 0.0))
            } else {
                (1.0, 0.0)
            };
            out.push(Cut {
                u,
                side,
                node: nb,
                t,
                ghost,
            });
        }
    }
    out
}

/// Diagonal increment of each unknown for the cut faces: `g (1/t - 1)` per cut face.
pub(crate) fn diagonal_shift(pat: &Pattern, gt: &[f64], gz: &[f64], cuts: &[Cut]) -> Vec<f64> {
    let mut d = vec![0.0; pat.node.len()];
    for c in cuts {
        let (f, _) = pat.faces[c.u][c.side];
        d[c.u] += Pattern::g_of(f, gt, gz) * (1.0 / c.t - 1.0);
    }
    d
}

/// The sub-cell boundary points `(theta, zbar)` of the cuts.
pub(crate) fn points(pat: &Pattern, cuts: &[Cut]) -> Vec<(f64, f64)> {
    let g = &pat.grid;
    let nt = g.nt();
    cuts.iter()
        .map(|c| {
            let m = pat.node[c.u];
            let (i, j) = (m % nt, m / nt);
            let (f, nb) = pat.faces[c.u][c.side];
            let (ti, zj) = (g.theta()[i], g.z()[j]);
            match (f, c.side) {
                (Face::T(k), 0) => (ti + c.t * face_length(g, Face::T(k)), zj),
                (Face::T(k), _) => (ti - c.t * face_length(g, Face::T(k)), zj),
                _ => (ti, zj + c.t * (g.z()[nb / nt] - zj)),
            }
        })
        .collect()
}

/// Extend a perturbation field (zero on cavitated nodes) into the cavitated nodes that the
/// sub-cell boundary puts in the film (`t > 1`): the linear profile's value `p_P (t-1)/t`,
/// averaged over the cut faces that reach a node.
pub(crate) fn extend(pat: &Pattern, cuts: &[Cut], f: &mut [f64]) {
    let mut sum: Vec<(usize, f64, usize)> = Vec::new();
    for c in cuts.iter().filter(|c| c.t > 1.0) {
        let v = f[pat.node[c.u]] * (c.t - 1.0) / c.t;
        match sum.iter_mut().find(|s| s.0 == c.node) {
            Some(s) => {
                s.1 += v;
                s.2 += 1;
            }
            None => sum.push((c.node, v, 1)),
        }
    }
    for (m, v, k) in sum {
        f[m] = v / k as f64;
    }
}

#[cfg(test)]
mod tests {
    use super::double_root;

    /// The double-root parabola `c (x - x0)^2` sampled at `-d0` and 0 gives back `x0` (as a
    /// fraction of `d1`) and its value at `d1`, on either side of the cavitated node.
    #[test]
    fn double_root_of_sampled_parabola() {
        for &(d0, d1) in &[(1.0, 1.0), (0.5, 1.0), (1.0, 0.7)] {
            for &t0 in &[0.6, 1.0, 1.3] {
                let x0 = t0 * d1;
                let f = |x: f64| 2.5 * (x - x0).powi(2);
                let (t, ghost) = double_root(d0, d1, f(-d0), f(0.0)).unwrap();
                assert!((t - t0).abs() < 1e-12, "{t} vs {t0}");
                assert!((ghost - f(d1)).abs() < 1e-12, "{ghost} vs {}", f(d1));
            }
        }
        assert_eq!(double_root(1.0, 1.0, 1.0, 1.0), None);
        assert_eq!(double_root(1.0, 1.0, 1.0, 0.0), None);
    }
}
