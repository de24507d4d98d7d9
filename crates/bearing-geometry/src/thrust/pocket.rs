//! Pockets on a pad and the pad grid that resolves their edges.
//!
//! A pocket is the region `radial in [a, b]` (fractions of the radial width from the inner
//! radius) by `circumferential in [c, d]` (fractions of the arc from the leading edge),
//! recessed by `depth_m`: a shallow pocket acts as a step in two directions; a deep one has a
//! nearly uniform pressure (its film conductance is `(depth/h)^3` times the land's).
//!
//! The grid puts a node on every circumferential edge (as on a step: each circumferential
//! face lies on one side) and a control-volume face on every radial edge (two nodes placed
//! symmetrically about it: each row's control volume lies on one side, so the circumferential
//! faces' Couette flow and conductance see one film each, and the radial face on the edge
//! takes the series (harmonic) conductance of its two half-gaps).

use super::feed::PocketFeed;
use crate::error::GeometryError;
use reynolds_core::grid::Nodes;

/// A pocket on every pad (module docs); `feed` makes it a fed recess ([`super::feed`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pocket {
    pub radial: [f64; 2],
    pub circumferential: [f64; 2],
    pub depth_m: f64,
    pub feed: Option<PocketFeed>,
}

impl Pocket {
    /// Checked: strictly inside the pad, non-empty, positive depth.
    pub fn new(
        radial: [f64; 2],
        circumferential: [f64; 2],
        depth_m: f64,
    ) -> Result<Pocket, GeometryError> {
        for (what, [lo, hi]) in [("radial", radial), ("circumferential", circumferential)] {
            if !(lo > 0.0 && hi < 1.0 && hi > lo) {
                return Err(GeometryError::Invalid(format!(
                    "pocket {what} extent [{lo}, {hi}] must satisfy 0 < a < b < 1 (inside the pad)"
                )));
            }
        }
        if !(depth_m > 0.0) || !depth_m.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "pocket depth must be positive, got {depth_m} m"
            )));
        }
        Ok(Pocket {
            radial,
            circumferential,
            depth_m,
            feed: None,
        })
    }

    /// The same pocket fed through a restrictor (jacking, hybrid operation).
    pub fn fed(self, feed: PocketFeed) -> Pocket {
        Pocket {
            feed: Some(feed),
            ..self
        }
    }

    /// Whether two pockets overlap (share more than an edge).
    pub fn overlaps(&self, o: &Pocket) -> bool {
        let apart = |a: [f64; 2], b: [f64; 2]| a[1] <= b[0] || b[1] <= a[0];
        !(apart(self.radial, o.radial) || apart(self.circumferential, o.circumferential))
    }
}

/// Refuse overlapping pockets.
pub fn check_pockets(pockets: &[Pocket]) -> Result<(), GeometryError> {
    for (i, p) in pockets.iter().enumerate() {
        for (j, q) in pockets.iter().enumerate().skip(i + 1) {
            if p.overlaps(q) {
                return Err(GeometryError::Invalid(format!(
                    "pockets {i} and {j} overlap"
                )));
            }
        }
    }
    Ok(())
}

/// About `n` nodes over `[a, b]` with a node on every breakpoint (strictly inside), uniform
/// between breakpoints, at least two cells per segment.
pub fn nodes_through(a: f64, b: f64, n: usize, breaks: &[f64]) -> Result<Nodes, GeometryError> {
    let mut pts: Vec<f64> = breaks.iter().copied().filter(|&x| x > a && x < b).collect();
    pts.sort_by(f64::total_cmp);
    pts.dedup_by(|x, y| (*x - *y).abs() < 1e-12 * (b - a));
    let mut ends = vec![a];
    ends.extend(pts);
    ends.push(b);
    let cells = n.max(5) - 1;
    let mut v = vec![a];
    for w in ends.windows(2) {
        let k = ((cells as f64 * (w[1] - w[0]) / (b - a)).round() as usize).max(2);
        for i in 1..=k {
            v.push(w[0] + (w[1] - w[0]) * i as f64 / k as f64);
        }
    }
    Ok(Nodes::from_vec(v)?)
}

/// About `n` nodes over `[-1, 1]` with a control-volume face (the midpoint of two nodes) on
/// every edge in `faces` (strictly inside): the two nodes at `edge -+ delta`, `delta` half the
/// base spacing (less where edges are close), the gaps between filled uniformly.
pub fn nodes_with_faces(n: usize, faces: &[f64]) -> Result<Nodes, GeometryError> {
    let mut e: Vec<f64> = faces
        .iter()
        .copied()
        .filter(|&x| x > -1.0 && x < 1.0)
        .collect();
    e.sort_by(f64::total_cmp);
    e.dedup_by(|x, y| (*x - *y).abs() < 1e-12);
    if e.is_empty() {
        return Ok(Nodes::uniform(-1.0, 1.0, n)?);
    }
    let d0 = 2.0 / (n.max(3) - 1) as f64;
    let mut gaps = vec![e[0] + 1.0, 1.0 - e[e.len() - 1]];
    gaps.extend(e.windows(2).map(|w| w[1] - w[0]));
    let delta = (0.5 * d0).min(0.25 * gaps.iter().copied().fold(f64::INFINITY, f64::min));
    // Breakpoints: -1, (edge - delta, edge + delta) per edge, 1; fill between the pairs.
    let mut v = vec![-1.0];
    let mut from = -1.0;
    for &x in &e {
        let to = x - delta;
        let k = (((to - from) / d0).round() as usize).max(1);
        for i in 1..=k {
            v.push(from + (to - from) * i as f64 / k as f64);
        }
        v.push(x + delta);
        from = x + delta;
    }
    let k = (((1.0 - from) / d0).round() as usize).max(1);
    for i in 1..=k {
        v.push(from + (1.0 - from) * i as f64 / k as f64);
    }
    Ok(Nodes::from_vec(v)?)
}
