//! The Swift-Stieber rupture boundary located inside its cell, and the cut-cell (ghost-fluid)
//! Dirichlet condition that the perturbation solves put there.
//!
//! # Where the boundary lies
//!
//! Near a rupture boundary `Gamma` the static pressure vanishes with its normal gradient, so
//! along any grid line that crosses `Gamma` it behaves like `c (s - s_Gamma)^2`: a parabola
//! whose vertex is the crossing. For every face joining a free unknown `P` to a cavitated
//! unknown `C` (one layer of the discrete free boundary), take the node `W` behind `P` on the
//! same grid line and fit the parabola through `(s_W, p_W)`, `(s_P, p_P)`, `(s_C, 0)`; its
//! vertex is the crossing. In one dimension with a constant source the discrete
//! complementarity solution is exactly such a parabola, whose vertex is the exact rupture
//! point (it lies within half a cell of `C`, so the fraction below is in `[1/2, 3/2]`); in two
//! dimensions the vertex inherits the second-order accuracy of the nodal pressures.
//!
//! The crossing is stored as the fraction `t = |s_Gamma - s_P| / |s_C - s_P|` of the face.
//! Faces where the fit is not defined (the node behind `P` is an edge, cavitated or the
//! mirror image of `C`, or the three values are not convex) keep `t = 1`, the first-order
//! boundary at the cavitated node.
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

/// Vertex of the parabola through `(-d0, a)`, `(0, b)`, `(d1, 0)` as a fraction of `d1`, if
/// the parabola opens upwards.
fn vertex_fraction(d0: f64, d1: f64, a: f64, b: f64) -> Option<f64> {
    let f01 = (b - a) / d0;
    let f12 = -b / d1;
    let f2 = (f12 - f01) / (d0 + d1);
    if !(f2 > 0.0) || !(b > 0.0) {
        return None;
    }
    let x = -0.5 * d0 - f01 / (2.0 * f2);
    Some((x / d1).clamp(T_MIN, T_MAX))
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
            let t = if usable {
                vertex_fraction(
                    face_length(g, fb),
                    face_length(g, f),
                    p[behind],
                    p[pat.node[u]],
                )
                .unwrap_or(1.0)
            } else {
                1.0
            };
            out.push(Cut {
                u,
                side,
                node: nb,
                t,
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
    use super::vertex_fraction;

    /// The parabola `(s - s0)^2` sampled at -1, 0 and (as the cavitated node) zero at 1 has
    /// its vertex where the fit says only when the third value is the parabola's: check the
    /// formula on an exact parabola `c (x - x0)^2 + k (x - x0)` through (1, 0).
    #[test]
    fn vertex_of_sampled_parabola() {
        for &x0 in &[0.6, 1.0, 1.3] {
            // Through (1, 0) with vertex at x0: c (x - x0)^2 - c (1 - x0)^2.
            let f = |x: f64| (x - x0).powi(2) - (1.0 - x0).powi(2);
            let t = vertex_fraction(1.0, 1.0, f(-1.0), f(0.0)).unwrap();
            assert!((t - x0).abs() < 1e-12, "{t} vs {x0}");
            // Unequal spacings.
            let t = vertex_fraction(0.5, 1.0, f(-0.5), f(0.0)).unwrap();
            assert!((t - x0).abs() < 1e-12, "{t} vs {x0}");
        }
        assert_eq!(vertex_fraction(1.0, 1.0, 0.0, 1.0), None);
    }
}
