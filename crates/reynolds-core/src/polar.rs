//! Polar (sector) films: the Reynolds equation of a thrust pad on the journal solver.
//!
//! # Equation
//!
//! A collar turning at `omega` over a film `h(r, theta, t)` between the radii `r_1 < r_2`:
//!
//! ```text
//! d/dr(r h^3 dp/dr) + (1/r) d/dtheta(h^3 dp/dtheta) = 6 mu omega r dh/dtheta + 12 mu r dh/dt
//! ```
//!
//! With `s = ln r` (so `r d/dr = d/ds`), multiplied by `r`:
//!
//! ```text
//! d/ds(h^3 dp/ds) + d/dtheta(h^3 dp/dtheta) = r^2 (6 mu omega dh/dtheta + 12 mu dh/dt)
//! ```
//!
//! a Cartesian operator on `(theta, s)` whose sources carry the weight `r^2`. Dimensionless
//! with a reference radius `R` and film `C` (`rho = r/R`, `h = h/C`,
//! `p = p C^2 / (mu omega R^2)`, `tau = omega t`) and `s = s_mid + w zbar` mapping the radial
//! width onto the solver's `zbar in [-1, 1]` ([`RadialMap`]):
//!
//! ```text
//! d/dtheta(h^3 dp/dtheta) + (1/w^2) d/dzbar(h^3 dp/dzbar) = rho^2 (6 dh/dtheta + 12 dh/dtau)
//! ```
//!
//! which is the journal solver's equation with `a = 1/w^2` and the source widths
//! `int rho^2 dzbar` of each row's control volume in place of `dz_j`
//! ([`crate::Reynolds::polar`]). The face conductances, the Swift-Stieber complementarity
//! problem and the perturbation operator are unchanged, so the static solve and the
//! factorization are the journal ones.
//!
//! # Integrals (this module)
//!
//! Area `dA = r dr dtheta = R^2 rho^2 ds dtheta`; each row's `int rho^k ds` is computed
//! exactly ([`RadialMap::row_weights`]). In the dimensionless units above:
//!
//! - load `F = (mu omega R^4 / C^2) sum p dtheta_i W2_j` ([`load`], [`weighted`] for
//!   moments: the weight `rho cos theta` etc. gives `R` times that unit);
//! - collar friction torque `T = (mu omega R^4 / C) sum [W4_j dtheta_i / h + (h/2) W2_j
//!   (p_e - p_w)]`, from the collar-surface shear `tau = mu omega r / h + (h / 2r) dp/dtheta`
//!   ([`friction_torque`]; the Couette part counted over the cavitated zone too, as
//!   [`crate::integrate::friction`]);
//! - flows in units `omega R^2 C`: through a radial line `Q = int (omega r^2 h/2 -
//!   h^3/(12 mu) dp/dtheta) ds` ([`theta_flow`]), through the inner and outer arcs
//!   `Q = -int h^3/(12 mu) dp/ds dtheta` ([`radial_flows`]), with the scheme's own face
//!   values, so that in the full film inflow = outflow + radial flows exactly.
//!
//! # Perturbations
//!
//! The squeeze source `12 rho^2 dh/dtau` needs the same weight; the solver's
//! [`crate::StaticSolution::perturb`] weighs it by the plain area, so [`perturb`] solves the
//! velocity responses with the film derivative scaled by `rho^2` per row (one extra
//! right-hand side per coordinate, the same factorization).

use crate::error::ReynoldsError;
use crate::grid::{Field, Grid, RadialMap};
use crate::solve::{Perturbation, StaticSolution};

/// `sum p f(theta, rho) dtheta_i W2_j` over the control volumes (`W2_j = int rho^2 ds`):
/// the integral of `p f` over the sector's area in units of `R^2`.
pub fn weighted(grid: &Grid, map: &RadialMap, p: &[f64], f: &dyn Fn(f64, f64) -> f64) -> f64 {
    let w2 = map.row_weights(grid, 2);
    let mut s = 0.0;
    for (j, &wj) in w2.iter().enumerate() {
        let rho = map.radius(grid.z()[j]);
        for i in 0..grid.nt() {
            let v = p[grid.idx(i, j)];
            if v != 0.0 {
                s += v * f(grid.theta()[i], rho) * grid.dtheta(i) * wj;
            }
        }
    }
    s
}

/// Load `sum p dtheta_i W2_j` (the dimensional load is this times `mu omega R^4 / C^2`).
pub fn load(grid: &Grid, map: &RadialMap, p: &[f64]) -> f64 {
    weighted(grid, map, p, &|_, _| 1.0)
}

/// Friction torque on the collar in units of `mu omega R^4 / C` (module docs).
pub fn friction_torque(grid: &Grid, map: &RadialMap, h: &Field, p: &[f64]) -> f64 {
    let (w2, w4) = (map.row_weights(grid, 2), map.row_weights(grid, 4));
    let nt = grid.nt();
    let mut s = 0.0;
    for j in 0..grid.nz() {
        for i in 0..nt {
            let m = grid.idx(i, j);
            let hp = h.node[m];
            let pe = if i + 1 < nt {
                0.5 * (p[m] + p[grid.idx(i + 1, j)])
            } else {
                p[m]
            };
            let pw = if i > 0 {
                0.5 * (p[m] + p[grid.idx(i - 1, j)])
            } else {
                p[m]
            };
            s += w4[j] * grid.dtheta(i) / hp + 0.5 * hp * w2[j] * (pe - pw);
        }
    }
    s
}

/// Flow through circumferential face `i` (between columns `i` and `i + 1`) in units of
/// `omega R^2 C`, positive in the direction of rotation.
pub fn theta_flow(grid: &Grid, map: &RadialMap, h: &Field, p: &[f64], i: usize) -> f64 {
    let w2 = map.row_weights(grid, 2);
    let w = map.half_width();
    let nft = grid.n_theta_faces();
    let dt = grid.face_spacing_theta(i);
    (0..grid.nz())
        .map(|j| {
            let hf = h.face_t[i + j * nft];
            let dp = p[grid.idx(i + 1, j)] - p[grid.idx(i, j)];
            0.5 * w2[j] * hf - w * grid.dz(j) * hf * hf * hf * dp / (12.0 * dt)
        })
        .sum()
}

/// Flows `[inner, outer]` through the pad's inner and outer arcs, positive outwards of the
/// pad, in units of `omega R^2 C`: per column with equations whose node next to the arc is
/// in the full film, the pressure flux through the axial face next to the arc plus the
/// change of Couette flow along the arc row's half volume (as [`crate::integrate::side_flow`]).
pub fn radial_flows(grid: &Grid, map: &RadialMap, h: &Field, p: &[f64]) -> [f64; 2] {
    let (nt, nz) = (grid.nt(), grid.nz());
    let nft = grid.n_theta_faces();
    let z = grid.z();
    let w2 = map.row_weights(grid, 2);
    let w = map.half_width();
    let end = |je: usize, ji: usize, jf: usize| -> f64 {
        let mut q = 0.0;
        for i in (0..nt).filter(|&i| grid.column_has_equations(i)) {
            let pi = p[grid.idx(i, ji)];
            if !(pi > 0.0) {
                continue;
            }
            let hf = h.face_z[i + jf * nt];
            let dz = (z[ji] - z[je]).abs();
            let pressure =
                hf * hf * hf * grid.dtheta(i) * (pi - p[grid.idx(i, je)]) / (12.0 * w * dz);
            let couette = 0.5 * w2[je] * (h.face_t[i - 1 + je * nft] - h.face_t[i + je * nft]);
            q += pressure + couette;
        }
        q
    };
    [end(0, 1, 0), end(nz - 1, nz - 2, nz - 2)]
}

/// Lund's perturbation solves of a polar film (see the module docs): the displacement
/// responses of [`StaticSolution::perturb`] and velocity responses with the squeeze source
/// weighted by `rho^2`, on the converged factorization.
pub fn perturb(
    sol: &StaticSolution,
    map: &RadialMap,
    dh: &[&Field],
) -> Result<Vec<Perturbation>, ReynoldsError> {
    let grid = sol.grid();
    let w2 = map.row_weights_zbar(grid, 2);
    let weighted: Vec<Field> = dh
        .iter()
        .map(|d| {
            let mut f = (*d).clone();
            for (j, wj) in w2.iter().enumerate() {
                let s = wj / grid.dz(j);
                for i in 0..grid.nt() {
                    f.node[grid.idx(i, j)] *= s;
                }
            }
            f
        })
        .collect();
    let mut all: Vec<&Field> = dh.to_vec();
    all.extend(weighted.iter());
    let k = dh.len();
    let mut out = sol.perturb(&all)?;
    let vel: Vec<Vec<f64>> = out.drain(k..).map(|p| p.velocity).collect();
    Ok(out
        .into_iter()
        .zip(vel)
        .map(|(p, v)| Perturbation {
            displacement: p.displacement,
            velocity: v,
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::Nodes;
    use crate::Reynolds;

    /// Manufactured solution of the polar operator: for `p = sin(pi x) (1 - zbar^2) e^zbar`
    /// on the pad `theta in [0, 1]` and a smooth film `h = 1 + 0.3 theta + 0.2 zbar`,
    /// the discrete operator `(A p)_P / (control area)` against the exact
    /// `-d_theta(h^3 p_theta) - a d_zbar(h^3 p_zbar)` at the interior nodes: its largest
    /// error falls by ~4 per halving of the spacing (second order; the truncation error of
    /// the 5-point stencil with face-sampled conductances is O(dx^2)).
    #[test]
    fn polar_operator_is_second_order() {
        let map = RadialMap::new(0.5, 1.0).unwrap();
        let a = map.axial_coeff();
        let h = |t: f64, z: f64| 1.0 + 0.3 * t + 0.2 * z;
        let p = |t: f64, z: f64| (std::f64::consts::PI * t).sin() * (1.0 - z * z) * z.exp();
        // Exact operator by central differences of the exact fluxes (step 1e-4: error ~1e-8).
        let e = 1e-4;
        let flux_t = |t: f64, z: f64| h(t, z).powi(3) * (p(t + e, z) - p(t - e, z)) / (2.0 * e);
        let flux_z = |t: f64, z: f64| h(t, z).powi(3) * (p(t, z + e) - p(t, z - e)) / (2.0 * e);
        let op = |t: f64, z: f64| {
            -(flux_t(t + e, z) - flux_t(t - e, z)) / (2.0 * e)
                - a * (flux_z(t, z + e) - flux_z(t, z - e)) / (2.0 * e)
        };
        let mut errs = Vec::new();
        for n in [21usize, 41, 81] {
            let grid = Grid::pad(
                Nodes::uniform(0.0, 1.0, n).unwrap(),
                Nodes::uniform(-1.0, 1.0, n).unwrap(),
            )
            .unwrap();
            let s = Reynolds::polar(grid.clone(), map).unwrap();
            let pat = &*s.pattern;
            let hf = grid.sample(&h);
            let pf: Vec<f64> = (0..grid.len())
                .map(|m| p(grid.theta()[m % n], grid.z()[m / n]))
                .collect();
            let (gt, gz) = pat.conductances(&hf, None);
            let ap = pat.apply(&gt, &gz, &pf);
            let mut worst = 0.0f64;
            for (u, &m) in pat.node.iter().enumerate() {
                let (i, j) = (m % n, m / n);
                let got = ap[u] / grid.area(i, j);
                worst = worst.max((got - op(grid.theta()[i], grid.z()[j])).abs());
            }
            errs.push(worst);
        }
        eprintln!("polar operator truncation errors (n = 21, 41, 81): {errs:?}");
        for w in errs.windows(2) {
            let order = (w[0] / w[1]).log2();
            assert!(order > 1.8 && order < 2.3, "order {order} ({errs:?})");
        }
    }

    /// The source widths are `int rho^2 dzbar` per row and sum to the sector's
    /// `(rho_2^2 - rho_1^2) / (2 w)`; the journal constructor leaves them unset.
    #[test]
    fn source_widths_integrate_rho_squared() {
        let map = RadialMap::new(0.4, 1.0).unwrap();
        let grid = Grid::uniform_pad(0.0, 0.5, 7, 9).unwrap();
        let s = Reynolds::polar(grid.clone(), map).unwrap();
        let w = s.pattern.source_dz.as_ref().unwrap();
        let total: f64 = w.iter().sum();
        let want = (1.0 - 0.16) / 2.0 / map.half_width();
        assert!((total - want).abs() < 1e-14 * want, "{total} vs {want}");
        assert!(Reynolds::new(grid, 1.0)
            .unwrap()
            .pattern
            .source_dz
            .is_none());
        assert!((map.radius(-1.0) - 0.4).abs() < 1e-15 && (map.radius(1.0) - 1.0).abs() < 1e-15);
        assert!((map.zbar(map.radius(0.3)) - 0.3).abs() < 1e-14);
    }
}
