//! Groove mixing: the heat through a land's trailing edge and the cyclic inlet temperatures.

use crate::error::GeometryError;
use reynolds_core::grid::Grid;
use reynolds_core::thermal::FilmFlows;

/// Heat carried through the trailing edge (last column) by `t`.
pub(super) fn trailing(g: &Grid, flows: &FilmFlows, t: &[f64]) -> (f64, f64) {
    let nt = g.nt();
    (0..g.nz())
        .map(|j| g.idx(nt - 1, j))
        .filter(|&m| flows.external[m] > 0.0)
        .fold((0.0, 0.0), |(q, h), m| {
            (q + flows.external[m], h + flows.external[m] * t[m])
        })
}

/// The inlet temperatures of the lands (dimensionless, supply at 0) with land `k` fed by
/// the carry-over of land `k - 1` (cyclic): `t_k = c_k (a_{k-1} + b_{k-1} t_{k-1})`, `a + b t`
/// the trailing-edge temperature of a land at inlet temperature `t`, `c_k` the carried
/// share of land `k`'s inflow. Solved around the cycle (affine in `t_0`).
pub fn mix_around(c: &[f64], a: &[f64], b: &[f64]) -> Result<Vec<f64>, GeometryError> {
    let n = c.len();
    let (mut u, mut v) = (vec![0.0; n], vec![0.0; n]);
    v[0] = 1.0;
    for k in 1..n {
        u[k] = c[k] * (a[k - 1] + b[k - 1] * u[k - 1]);
        v[k] = c[k] * b[k - 1] * v[k - 1];
    }
    let den = 1.0 - c[0] * b[n - 1] * v[n - 1];
    if !(den > 1e-12) {
        return Err(GeometryError::Invalid(format!(
            "carry-over feeds back all the heat (loop gain {})",
            1.0 - den
        )));
    }
    let t0 = c[0] * (a[n - 1] + b[n - 1] * u[n - 1]) / den;
    Ok((0..n).map(|k| u[k] + v[k] * t0).collect())
}
