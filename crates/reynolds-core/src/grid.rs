//! Node grids for one Reynolds domain (a pad, a land, or a whole 360-degree film).
//!
//! A domain is the rectangle `theta in [theta_0, theta_1]`, `zbar in [-1, 1]` (zbar = 2 z / L),
//! covered by a tensor grid of nodes. Nodes lie on the domain edges (vertex-centred finite
//! volumes), so Dirichlet edges are exact. Spacing may be uniform or graded (any strictly
//! increasing node list). A periodic domain covers a full turn: its `nt` nodes are
//! `theta_0 + 2 pi k / nt`-like (any increasing list within one turn) and node `nt - 1` is
//! joined to node 0 across `theta_0 + 2 pi`.
//!
//! A film symmetric about the mid-plane (aligned journal, symmetric geometry) may be solved on
//! the half `zbar in [0, 1]`: a *half* grid, whose first row lies on the mid-plane with zero
//! axial flux through it (a symmetry condition, not a Dirichlet edge). Integrals over a half
//! grid count both halves ([`Grid::mirror`]).

use crate::error::ReynoldsError;
use std::f64::consts::PI;

/// Strictly increasing node coordinates along one direction.
#[derive(Debug, Clone, PartialEq)]
pub struct Nodes(Vec<f64>);

impl Nodes {
    /// `n` equally spaced nodes from `a` to `b`, both ends included.
    pub fn uniform(a: f64, b: f64, n: usize) -> Result<Nodes, ReynoldsError> {
        if n < 2 {
            return Err(ReynoldsError::Grid(format!(
                "need at least 2 nodes, got {n}"
            )));
        }
        Nodes::from_vec(
            (0..n)
                .map(|k| a + (b - a) * k as f64 / (n - 1) as f64)
                .collect(),
        )
    }

    /// `n` nodes from `a` to `b` clustered towards both ends by the map
    /// `x(s) = a + (b - a) (1 + tanh(beta (s - 1/2)) / tanh(beta / 2)) / 2`, `s` uniform in
    /// [0, 1]. `beta = 0` gives uniform spacing; `beta = 3` makes the end cells about five
    /// times smaller than the middle ones. Used to resolve edge boundary layers.
    pub fn clustered(a: f64, b: f64, n: usize, beta: f64) -> Result<Nodes, ReynoldsError> {
        if !(beta >= 0.0) {
            return Err(ReynoldsError::Grid(format!(
                "clustering parameter must be >= 0, got {beta}"
            )));
        }
        if beta < 1e-9 {
            return Nodes::uniform(a, b, n);
        }
        if n < 2 {
            return Err(ReynoldsError::Grid(format!(
                "need at least 2 nodes, got {n}"
            )));
        }
        let t = (beta / 2.0).tanh();
        Nodes::from_vec(
            (0..n)
                .map(|k| {
                    let s = k as f64 / (n - 1) as f64;
                    a + (b - a) * 0.5 * (1.0 + (beta * (s - 0.5)).tanh() / t)
                })
                .collect(),
        )
    }

    /// Any strictly increasing list of at least two finite coordinates.
    pub fn from_vec(v: Vec<f64>) -> Result<Nodes, ReynoldsError> {
        if v.len() < 2 {
            return Err(ReynoldsError::Grid(format!(
                "need at least 2 nodes, got {}",
                v.len()
            )));
        }
        if v.iter().any(|x| !x.is_finite()) || v.windows(2).any(|w| !(w[1] > w[0])) {
            return Err(ReynoldsError::Grid(
                "node coordinates must be finite and strictly increasing".into(),
            ));
        }
        Ok(Nodes(v))
    }

    /// These nodes refined around features (orifices): each feature `(centre, radius)` gets a
    /// band `|x - centre| <= 1.5 radius` of spacing `2 radius / cells_across`, from which the
    /// spacing grows by at most 15 % per cell until it meets this list's own spacing, which it
    /// keeps elsewhere. Nodes are placed by equidistributing the node density
    /// `max(base density, feature densities)`; the count follows from it (rounded up to an odd
    /// count when `odd`, so that a list symmetric about 0 keeps a node at 0). Features outside
    /// `[first, last]` are ignored. Without features the nodes are returned unchanged.
    pub fn refined(
        &self,
        features: &[(f64, f64)],
        cells_across: f64,
        odd: bool,
    ) -> Result<Nodes, ReynoldsError> {
        let (a, b) = (self.0[0], self.0[self.0.len() - 1]);
        let feats: Vec<(f64, f64)> = features
            .iter()
            .copied()
            .filter(|&(c, r)| c >= a && c <= b && r > 0.0)
            .collect();
        if feats.is_empty() {
            return Ok(self.clone());
        }
        if !(cells_across >= 1.0) {
            return Err(ReynoldsError::Grid(format!(
                "cells across a feature must be >= 1, got {cells_across}"
            )));
        }
        // Density (nodes per unit length) on a fine sampling.
        let samples = 20_000;
        let dx = (b - a) / samples as f64;
        let base = |x: f64| -> f64 {
            let k = self
                .0
                .partition_point(|&v| v <= x)
                .clamp(1, self.0.len() - 1);
            1.0 / (self.0[k] - self.0[k - 1])
        };
        let density = |x: f64| -> f64 {
            let mut d = base(x);
            for &(c, r) in &feats {
                let s0 = 2.0 * r / cells_across;
                let dist = ((x - c).abs() - 1.5 * r).max(0.0);
                d = d.max(1.0 / (s0 + 0.15 * dist));
            }
            d
        };
        let mut cum = Vec::with_capacity(samples + 1);
        cum.push(0.0);
        for k in 0..samples {
            let x = a + (k as f64 + 0.5) * dx;
            cum.push(cum[k] + density(x) * dx);
        }
        let total = cum[samples];
        let mut n = total.ceil() as usize + 1;
        if odd && n % 2 == 0 {
            n += 1;
        }
        let mut v = Vec::with_capacity(n);
        for k in 0..n {
            let target = total * k as f64 / (n - 1) as f64;
            let i = cum.partition_point(|&c| c < target).clamp(1, samples);
            let (c0, c1) = (cum[i - 1], cum[i]);
            let f = if c1 > c0 {
                (target - c0) / (c1 - c0)
            } else {
                0.0
            };
            v.push(a + (i as f64 - 1.0 + f) * dx);
        }
        v[0] = a;
        v[n - 1] = b;
        if odd && a < 0.0 && b > 0.0 && (a + b).abs() < 1e-12 {
            v[n / 2] = 0.0;
        }
        Nodes::from_vec(v)
    }

    /// The coordinates.
    pub fn as_slice(&self) -> &[f64] {
        &self.0
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.0.len()
    }

    /// Always false: a node list has at least two nodes.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
}

/// The node grid of one domain: circumferential nodes (radians), axial nodes (zbar in
/// [-1, 1]), and whether the circumferential direction is periodic (a full 360-degree film).
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    theta: Vec<f64>,
    z: Vec<f64>,
    periodic: bool,
    /// Control-volume widths, circumferential.
    dtheta: Vec<f64>,
    /// Control-volume widths, axial.
    dz: Vec<f64>,
    /// Half grid: `z` runs from the mid-plane 0 to 1.
    half: bool,
}

/// Smallest grid: a domain needs interior nodes in both directions.
pub const MIN_NODES_THETA: usize = 5;
/// Smallest grid: a domain needs interior nodes in both directions.
pub const MIN_NODES_Z: usize = 3;

impl Grid {
    /// A pad or land from `theta` nodes (first and last on the Dirichlet edges) and axial
    /// nodes `z` that must run from -1 to 1.
    pub fn pad(theta: Nodes, z: Nodes) -> Result<Grid, ReynoldsError> {
        Grid::build(theta.0, z.0, false, false)
    }

    /// The same as [`Grid::pad`] or [`Grid::periodic`] on the half `zbar in [0, 1]` of a film
    /// symmetric about the mid-plane (`z` must run from 0 to 1).
    pub fn half(theta: Nodes, z: Nodes, periodic: bool) -> Result<Grid, ReynoldsError> {
        let t = &theta.0;
        if periodic && t[t.len() - 1] - t[0] >= 2.0 * PI - 1e-12 {
            return Err(ReynoldsError::Grid(
                "periodic grid: nodes must lie within one turn (do not repeat the first node)"
                    .into(),
            ));
        }
        Grid::build(theta.0, z.0, periodic, true)
    }

    /// A full 360-degree periodic film: `theta` nodes within one turn
    /// (`theta[nt-1] - theta[0] < 2 pi`), joined across `theta[0] + 2 pi`.
    pub fn periodic(theta: Nodes, z: Nodes) -> Result<Grid, ReynoldsError> {
        let t = &theta.0;
        if t[t.len() - 1] - t[0] >= 2.0 * PI - 1e-12 {
            return Err(ReynoldsError::Grid(
                "periodic grid: nodes must lie within one turn (do not repeat the first node)"
                    .into(),
            ));
        }
        Grid::build(theta.0, z.0, true, false)
    }

    /// A uniform periodic grid of `nt` x `nz` nodes starting at `theta0`.
    pub fn uniform_periodic(theta0: f64, nt: usize, nz: usize) -> Result<Grid, ReynoldsError> {
        let theta: Vec<f64> = (0..nt)
            .map(|k| theta0 + 2.0 * PI * k as f64 / nt as f64)
            .collect();
        Grid::periodic(Nodes::from_vec(theta)?, Nodes::uniform(-1.0, 1.0, nz)?)
    }

    /// A uniform pad grid of `nt` x `nz` nodes over `[theta0, theta1]`.
    pub fn uniform_pad(
        theta0: f64,
        theta1: f64,
        nt: usize,
        nz: usize,
    ) -> Result<Grid, ReynoldsError> {
        Grid::pad(
            Nodes::uniform(theta0, theta1, nt)?,
            Nodes::uniform(-1.0, 1.0, nz)?,
        )
    }

    fn build(
        theta: Vec<f64>,
        z: Vec<f64>,
        periodic: bool,
        half: bool,
    ) -> Result<Grid, ReynoldsError> {
        if theta.len() < MIN_NODES_THETA {
            return Err(ReynoldsError::Grid(format!(
                "need at least {MIN_NODES_THETA} circumferential nodes, got {}",
                theta.len()
            )));
        }
        if z.len() < MIN_NODES_Z {
            return Err(ReynoldsError::Grid(format!(
                "need at least {MIN_NODES_Z} axial nodes, got {}",
                z.len()
            )));
        }
        let z0 = if half { 0.0 } else { -1.0 };
        if (z[0] - z0).abs() > 1e-12 || (z[z.len() - 1] - 1.0).abs() > 1e-12 {
            return Err(ReynoldsError::Grid(format!(
                "axial nodes must run from zbar = {z0} to zbar = 1"
            )));
        }
        let nt = theta.len();
        let dtheta = (0..nt)
            .map(|i| {
                if periodic {
                    let next = if i + 1 < nt {
                        theta[i + 1]
                    } else {
                        theta[0] + 2.0 * PI
                    };
                    let prev = if i > 0 {
                        theta[i - 1]
                    } else {
                        theta[nt - 1] - 2.0 * PI
                    };
                    0.5 * (next - prev)
                } else {
                    half_widths(&theta, i)
                }
            })
            .collect();
        let dz = (0..z.len()).map(|j| half_widths(&z, j)).collect();
        Ok(Grid {
            theta,
            z,
            periodic,
            dtheta,
            dz,
            half,
        })
    }

    /// The same grid turned by `dtheta` radians (every node angle plus `dtheta`): spacings,
    /// control volumes and the sparsity pattern are unchanged.
    pub fn shifted(&self, dtheta: f64) -> Grid {
        let mut g = self.clone();
        for t in &mut g.theta {
            *t += dtheta;
        }
        g
    }

    /// Circumferential node angles (rad).
    pub fn theta(&self) -> &[f64] {
        &self.theta
    }
    /// Axial node positions (zbar in [-1, 1]).
    pub fn z(&self) -> &[f64] {
        &self.z
    }
    /// Whether this is a half grid (mid-plane symmetry; first row on the mid-plane).
    pub fn is_half(&self) -> bool {
        self.half
    }

    /// Factor that turns an integral over the grid into one over the whole film: 2 for a
    /// half grid, 1 otherwise.
    pub fn mirror(&self) -> f64 {
        if self.half {
            2.0
        } else {
            1.0
        }
    }

    /// First row that carries equations: 0 on a half grid (the mid-plane), 1 otherwise.
    pub fn first_unknown_row(&self) -> usize {
        if self.half {
            0
        } else {
            1
        }
    }

    /// Whether the circumferential direction wraps around.
    pub fn is_periodic(&self) -> bool {
        self.periodic
    }
    /// Number of circumferential nodes.
    pub fn nt(&self) -> usize {
        self.theta.len()
    }
    /// Number of axial nodes.
    pub fn nz(&self) -> usize {
        self.z.len()
    }
    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.theta.len() * self.z.len()
    }
    /// Always false (a grid has at least the minimum number of nodes).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Flat index of node (i, j): `m = i + j nt` (theta fastest).
    #[inline]
    pub fn idx(&self, i: usize, j: usize) -> usize {
        i + j * self.theta.len()
    }
    /// Control-volume width in theta of column `i`.
    #[inline]
    pub fn dtheta(&self, i: usize) -> f64 {
        self.dtheta[i]
    }
    /// Control-volume width in zbar of row `j`.
    #[inline]
    pub fn dz(&self, j: usize) -> f64 {
        self.dz[j]
    }
    /// Control-volume area (in theta x zbar) of node (i, j).
    #[inline]
    pub fn area(&self, i: usize, j: usize) -> f64 {
        self.dtheta[i] * self.dz[j]
    }

    /// Number of circumferential faces: `nt` when periodic, `nt - 1` otherwise. Face `i`
    /// joins column `i` to column `i + 1` (mod `nt` when periodic).
    pub fn n_theta_faces(&self) -> usize {
        if self.periodic {
            self.nt()
        } else {
            self.nt() - 1
        }
    }

    /// Column to the east of face `i`.
    #[inline]
    pub fn east_of_face(&self, i: usize) -> usize {
        if i + 1 == self.nt() {
            0
        } else {
            i + 1
        }
    }

    /// Angle of the east node of face `i`, unwrapped (`theta[0] + 2 pi` across the seam).
    #[inline]
    pub fn theta_east_of_face(&self, i: usize) -> f64 {
        if i + 1 == self.nt() {
            self.theta[0] + 2.0 * PI
        } else {
            self.theta[i + 1]
        }
    }

    /// Distance in theta between the two nodes of face `i`.
    #[inline]
    pub fn face_spacing_theta(&self, i: usize) -> f64 {
        self.theta_east_of_face(i) - self.theta[i]
    }

    /// Midpoint angle of circumferential face `i`.
    #[inline]
    pub fn theta_face(&self, i: usize) -> f64 {
        0.5 * (self.theta[i] + self.theta_east_of_face(i))
    }

    /// Midpoint of axial face `j` (between rows `j` and `j + 1`).
    #[inline]
    pub fn z_face(&self, j: usize) -> f64 {
        0.5 * (self.z[j] + self.z[j + 1])
    }

    /// Whether column `i` carries equations (every column when periodic; all but the two
    /// edge columns otherwise).
    #[inline]
    pub fn column_has_equations(&self, i: usize) -> bool {
        self.periodic || (i > 0 && i + 1 < self.nt())
    }

    /// Sample a field that depends on theta only (a film of an aligned journal and its
    /// derivatives): one evaluation per column and face column, copied along the rows.
    pub fn sample_theta(&self, f: &dyn Fn(f64) -> f64) -> Field {
        let (nt, nz) = (self.nt(), self.nz());
        let col: Vec<f64> = self.theta.iter().map(|&t| f(t)).collect();
        let nft = self.n_theta_faces();
        let fcol: Vec<f64> = (0..nft).map(|i| f(self.theta_face(i))).collect();
        let mut node = Vec::with_capacity(nt * nz);
        let mut face_t = Vec::with_capacity(nft * nz);
        for _ in 0..nz {
            node.extend_from_slice(&col);
            face_t.extend_from_slice(&fcol);
        }
        let mut face_z = Vec::with_capacity(nt * (nz - 1));
        for _ in 0..nz - 1 {
            face_z.extend_from_slice(&col);
        }
        Field {
            node,
            face_t,
            face_z,
        }
    }

    /// Sample a field given as a function of (theta, zbar) at the nodes and faces of the grid.
    pub fn sample(&self, f: &dyn Fn(f64, f64) -> f64) -> Field {
        let (nt, nz) = (self.nt(), self.nz());
        let mut node = Vec::with_capacity(nt * nz);
        for j in 0..nz {
            for i in 0..nt {
                node.push(f(self.theta[i], self.z[j]));
            }
        }
        let nft = self.n_theta_faces();
        let mut face_t = Vec::with_capacity(nft * nz);
        for j in 0..nz {
            for i in 0..nft {
                face_t.push(f(self.theta_face(i), self.z[j]));
            }
        }
        let mut face_z = Vec::with_capacity(nt * (nz - 1));
        for j in 0..nz - 1 {
            for i in 0..nt {
                face_z.push(f(self.theta[i], self.z_face(j)));
            }
        }
        Field {
            node,
            face_t,
            face_z,
        }
    }
}

fn half_widths(x: &[f64], k: usize) -> f64 {
    let n = x.len();
    let lo = if k > 0 { 0.5 * (x[k] + x[k - 1]) } else { x[0] };
    let hi = if k + 1 < n {
        0.5 * (x[k] + x[k + 1])
    } else {
        x[n - 1]
    };
    hi - lo
}

/// The radial coordinate of a polar (sector) domain: its rows `zbar in [-1, 1]` are the
/// logarithmic radii `s = ln(r / R) = s_mid + w zbar`, `s_mid = (s_inner + s_outer)/2`,
/// `w = (s_outer - s_inner)/2`, with `R` the reference radius of the dimensionless
/// variables (radii here are `rho = r / R`). See `crate::polar` for the equation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RadialMap {
    inner: f64,
    outer: f64,
}

impl RadialMap {
    /// Map for radii `inner < outer` (in units of the reference radius, both positive).
    pub fn new(inner: f64, outer: f64) -> Result<RadialMap, ReynoldsError> {
        if !(inner > 0.0) || !(outer > inner) || !outer.is_finite() {
            return Err(ReynoldsError::Grid(format!(
                "polar domain: radii must satisfy 0 < inner < outer, got {inner} and {outer}"
            )));
        }
        Ok(RadialMap { inner, outer })
    }
    /// Inner radius `rho_inner`.
    pub fn inner(&self) -> f64 {
        self.inner
    }
    /// Outer radius `rho_outer`.
    pub fn outer(&self) -> f64 {
        self.outer
    }
    /// `w = ln(outer / inner) / 2`, so that `ds = w dzbar`.
    pub fn half_width(&self) -> f64 {
        0.5 * (self.outer / self.inner).ln()
    }
    /// The axial coefficient of the `(theta, zbar)` operator, `a = 1 / w^2`.
    pub fn axial_coeff(&self) -> f64 {
        let w = self.half_width();
        1.0 / (w * w)
    }
    /// Radius `rho` at `zbar`.
    pub fn radius(&self, zbar: f64) -> f64 {
        (self.inner * self.outer).sqrt() * (self.half_width() * zbar).exp()
    }
    /// `zbar` of radius `rho`.
    pub fn zbar(&self, rho: f64) -> f64 {
        (rho / (self.inner * self.outer).sqrt()).ln() / self.half_width()
    }
    /// Per row `j` of `grid`, `int rho^k ds` over the row's control volume, exactly:
    /// `(rho_hi^k - rho_lo^k) / k` (`ln(rho_hi / rho_lo)` for `k = 0`). With `k = 2` it is
    /// the area `int rho drho` per unit angle; `k = 3` and `k = 4` weigh moments and the
    /// friction torque.
    pub fn row_weights(&self, grid: &Grid, k: i32) -> Vec<f64> {
        let z = grid.z();
        let n = z.len();
        (0..n)
            .map(|j| {
                let lo = if j > 0 { 0.5 * (z[j - 1] + z[j]) } else { z[0] };
                let hi = if j + 1 < n {
                    0.5 * (z[j] + z[j + 1])
                } else {
                    z[n - 1]
                };
                let (a, b) = (self.radius(lo), self.radius(hi));
                if k == 0 {
                    (b / a).ln()
                } else {
                    (b.powi(k) - a.powi(k)) / k as f64
                }
            })
            .collect()
    }
    /// The same per unit `zbar` (`int rho^k dzbar = (int rho^k ds) / w`): the source widths
    /// of the assembly for `k = 2`.
    pub fn row_weights_zbar(&self, grid: &Grid, k: i32) -> Vec<f64> {
        let w = self.half_width();
        self.row_weights(grid, k)
            .into_iter()
            .map(|v| v / w)
            .collect()
    }
}

/// A scalar field (film thickness or one of its derivatives) sampled at the nodes and at the
/// face midpoints of a [`Grid`].
///
/// - `node[i + j nt]`: at node (i, j);
/// - `face_t[i + j nft]`: at the circumferential face between columns i and i + 1, row j
///   (`nft` = [`Grid::n_theta_faces`]);
/// - `face_z[i + j nt]`: at the axial face between rows j and j + 1, column i.
#[derive(Debug, Clone, PartialEq)]
pub struct Field {
    pub node: Vec<f64>,
    pub face_t: Vec<f64>,
    pub face_z: Vec<f64>,
}

#[cfg(test)]
mod refine_tests {
    use super::Nodes;

    /// An orifice of radius 0.01 on [0, 1] with 21 base nodes (spacing 0.05, wider than the
    /// orifice): after refinement at least 4 cells lie across it, spacing grows by at most
    /// ~15 % per cell, and far from it the base spacing is kept.
    #[test]
    fn refinement_resolves_a_small_feature() {
        let base = Nodes::uniform(0.0, 1.0, 21).unwrap();
        let r = base.refined(&[(0.5, 0.01)], 4.0, true).unwrap();
        let v = r.as_slice();
        assert!(v.len() % 2 == 1);
        let inside = v.iter().filter(|&&x| (x - 0.5).abs() < 0.01).count();
        assert!(inside >= 3, "{inside} nodes inside the orifice");
        for w in v.windows(3) {
            let ratio = (w[2] - w[1]) / (w[1] - w[0]);
            assert!(ratio < 1.2 && ratio > 1.0 / 1.2, "ratio {ratio}");
        }
        assert!(
            (v[1] - v[0] - 0.05).abs() < 0.005,
            "first cell {}",
            v[1] - v[0]
        );
        // Symmetric base and feature keep a node at the centre of a symmetric list.
        let zb = Nodes::uniform(-1.0, 1.0, 11).unwrap();
        let zr = zb.refined(&[(0.0, 0.05)], 4.0, true).unwrap();
        assert_eq!(zr.as_slice()[zr.len() / 2], 0.0);
    }
}
