//! Elastic pivots, pad mass and inertia of tilting thrust pads (docs/thrust.md): the
//! reduction equals the dense algebra, the rigid massless limit equals the rigid pads, and
//! the axial coefficients are the series combination of the film and the pivot.

use bearing_geometry::thrust::{
    Operating, PadDynamics, PivotKind, Support, ThrustBearing, ThrustModel,
};
use bearing_geometry::NewtonOptions;
use nalgebra::{Complex, DMatrix};
use reynolds_core::Cavitation;

fn op() -> Operating {
    Operating::new(0.03, 300.0).unwrap()
}

fn bearing() -> ThrustBearing {
    ThrustBearing::new(
        8,
        36f64.to_radians(),
        0.06,
        0.12,
        Support::Tilting {
            radial: 0.5,
            circumferential: 0.6,
            pivot: PivotKind::Point,
        },
    )
    .unwrap()
}

fn model(d: PadDynamics) -> ThrustModel {
    ThrustModel::new(bearing(), 25, 21, Cavitation::SwiftStieber)
        .unwrap()
        .with_dynamics(d)
        .unwrap()
}

const NU: f64 = 1.3;
const FILM: f64 = 30e-6;

/// The per-pad condensation with an elastic pivot, pad mass and inertia equals one Schur
/// complement of the dense impedance over the collar and all pads' (u, pitch, roll), each
/// pad's structural terms on its diagonal (round-off, 1e-9).
#[test]
fn elastic_pad_reduction_equals_the_dense_algebra() {
    let nw = NewtonOptions::default();
    let d = PadDynamics::new(3e9, 1.5, 2e-3).unwrap();
    let m = model(d);
    let p = m.at_film(FILM, &op(), NU, &nw).unwrap();
    let n = m.bearing.pads;
    let dim = 3 + 3 * n;
    let pad = m.pad_impedance(NU, &op());
    let zl = |i: usize, j: usize| Complex::new(p.matrices.k[i][j], NU * p.matrices.b[i][j]);
    let mut z = DMatrix::<Complex<f64>>::zeros(dim, dim);
    for k in 0..n {
        let (s, c) = (2.0 * std::f64::consts::PI * k as f64 / n as f64).sin_cos();
        let mut t = DMatrix::<f64>::zeros(5, dim);
        t[(0, 0)] = 1.0;
        t[(0, 3 + 3 * k)] = -1.0;
        t[(1, 4 + 3 * k)] = 1.0;
        t[(2, 5 + 3 * k)] = 1.0;
        t[(3, 1)] = s;
        t[(3, 2)] = -c;
        t[(4, 1)] = c;
        t[(4, 2)] = s;
        let tc = t.map(|v| Complex::new(v, 0.0));
        z += tc.transpose() * DMatrix::from_fn(5, 5, zl) * &tc;
        for (q, zp) in pad.iter().enumerate() {
            z[(3 + 3 * k + q, 3 + 3 * k + q)] += zp;
        }
    }
    let np = 3 * n;
    let zcc = z.view((0, 0), (3, 3)).clone_owned();
    let zcp = z.view((0, 3), (3, np)).clone_owned();
    let zpc = z.view((3, 0), (np, 3)).clone_owned();
    let zpp = z.view((3, 3), (np, np)).clone_owned();
    let red = zcc - zcp * zpp.lu().solve(&zpc).unwrap();
    let f = m.force_unit(&op());
    let (r, cc) = (m.bearing.outer_m, m.c());
    let (uq, uc) = ([f, f * r, f * r], [cc, cc / r, cc / r]);
    for i in 0..3 {
        for j in 0..3 {
            let s = uq[i] / uc[j];
            let kd = red[(i, j)].re * s;
            let cd = red[(i, j)].im * s / NU / op().speed_rad_s;
            let (kk, ck) = (p.collar.k[i][j], p.collar.c[i][j]);
            let sk = (p.collar.k[1][1] / r).abs().max(p.collar.k[0][0].abs() * r);
            let sc = (p.collar.c[1][1] / r).abs().max(p.collar.c[0][0].abs() * r);
            assert!((kd - kk).abs() < 1e-9 * sk, "k[{i}][{j}] {kk} vs {kd}");
            assert!((cd - ck).abs() < 1e-9 * sc, "c[{i}][{j}] {ck} vs {cd}");
        }
    }
}

/// The rigid, massless limit: a pivot 1e9 times stiffer than the film's per-pad kzz and no
/// mass or inertia reproduces the rigid pads' 3 x 3 coefficients (to 1e-7 relative of the
/// direct terms); the default dynamics are the rigid pads exactly.
#[test]
fn rigid_limit_is_the_rigid_pad() {
    let nw = NewtonOptions::default();
    let rigid = model(PadDynamics::default())
        .at_film(FILM, &op(), NU, &nw)
        .unwrap()
        .collar;
    let kf = rigid.k[0][0] / 8.0;
    let stiff = model(PadDynamics::new(1e9 * kf, 0.0, 0.0).unwrap())
        .at_film(FILM, &op(), NU, &nw)
        .unwrap()
        .collar;
    for i in 0..3 {
        for j in 0..3 {
            let sk = rigid.k[i.max(j)][i.max(j)].abs();
            let sc = rigid.c[i.max(j)][i.max(j)].abs();
            assert!(
                (stiff.k[i][j] - rigid.k[i][j]).abs() < 1e-7 * sk,
                "k[{i}][{j}]"
            );
            assert!(
                (stiff.c[i][j] - rigid.c[i][j]).abs() < 1e-7 * sc,
                "c[{i}][{j}]"
            );
        }
    }
}

/// The axial impedance is the film's and the pivot's in series, per pad: with the film's
/// condensed axial impedance `Z_f = (kzz + i w czz) / N` of the rigid pads (with the same
/// pad inertia on the tilts) and the pivot's `Z_p = k_p - w^2 m`, the elastic pads give
/// `N Z_f Z_p / (Z_f + Z_p)` (the axial motion does not couple with the collar tilts;
/// 1e-9).
#[test]
fn axial_coefficients_are_film_and_pivot_in_series() {
    let nw = NewtonOptions::default();
    let inertia = 2e-3;
    let rigid = model(PadDynamics::new(f64::INFINITY, 0.0, inertia).unwrap());
    let n = 8.0;
    for (kp, mass) in [(2e9, 0.0), (2e9, 1.5), (5e8, 3.0)] {
        let el = model(PadDynamics::new(kp, mass, inertia).unwrap());
        for nu in [0.3, 1.0, 2.5] {
            let w = nu * op().speed_rad_s;
            let r = rigid.at_film(FILM, &op(), nu, &nw).unwrap().collar;
            let e = el.at_film(FILM, &op(), nu, &nw).unwrap().collar;
            let zf = Complex::new(r.k[0][0], w * r.c[0][0]) / n;
            let zp = Complex::new(kp - w * w * mass, 0.0);
            let want = zf * zp / (zf + zp) * n;
            let got = Complex::new(e.k[0][0], w * e.c[0][0]);
            eprintln!(
                "k_p {kp:e}, m {mass}, nu {nu}: elastic {got:.6e}, series {want:.6e}, rigid {:.6e}",
                zf * n
            );
            assert!((got - want).norm() < 1e-9 * want.norm(), "{got} vs {want}");
            assert!(e.k[0][1].abs() < 1e-9 * e.k[1][1].abs());
        }
    }
}

/// Pad dynamics on fixed pads are refused.
#[test]
fn fixed_pads_take_no_pad_dynamics() {
    let b = ThrustBearing::new(
        6,
        0.6,
        0.05,
        0.1,
        Support::Step {
            step_m: 15e-6,
            step_fraction: 0.7,
        },
    )
    .unwrap();
    let m = ThrustModel::new(b, 21, 21, Cavitation::SwiftStieber).unwrap();
    assert!(m
        .with_dynamics(PadDynamics::new(1e9, 1.0, 0.0).unwrap())
        .is_err());
    assert!(PadDynamics::new(-1.0, 0.0, 0.0).is_err());
    assert!(PadDynamics::new(1e9, -1.0, 0.0).is_err());
}
