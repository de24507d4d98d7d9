//! Thrust pads: limits derived here (the infinitely wide plane slider and Rayleigh step),
//! second-order convergence through the step, load equilibrium, axial coefficients against
//! finite differences of the nonlinear load, tilting-pad equilibrium.

use bearing_geometry::thrust::{Operating, PivotKind, Support, ThrustBearing, ThrustModel};
use bearing_geometry::NewtonOptions;
use reynolds_core::Cavitation;

fn op() -> Operating {
    Operating::new(0.03, 300.0).unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// A pad of radial width `b` and mid-radius arc length `l = b / aspect` at mean radius
/// `r_m = 1000 b` (nearly Cartesian: curvature `b / r_m = 1e-3`), one pad.
fn wide(aspect: f64, support: Support) -> ThrustBearing {
    let b = 0.01;
    let rm = 1000.0 * b;
    ThrustBearing::new(1, b / aspect / rm, rm - b / 2.0, rm + b / 2.0, support).unwrap()
}

/// `W h0^2 / (mu U L^2 B)` of one pad at land film `h0`, `U = omega r_m`.
fn load_number(m: &ThrustModel, h0: f64) -> f64 {
    let o = op();
    let p = m.at_film(h0, &o, 1.0, &NewtonOptions::default()).unwrap();
    let b = m.bearing.outer_m - m.bearing.inner_m;
    let rm = 0.5 * (m.bearing.outer_m + m.bearing.inner_m);
    let l = rm * m.bearing.arc_rad;
    p.outputs.load_n * h0 * h0 / (o.viscosity_pa_s * o.speed_rad_s * rm * l * l * b)
}

/// Infinitely wide Rayleigh step, from the linear pressure on each side of the step
/// (`p_s = 6 mu U (h1 - h0) / (h1^3 / L1 + h0^3 / L2)`, `W = p_s L B / 2`):
/// `W h0^2 / (mu U L^2 B) = 3 (H - 1) / (H^3 / l1 + 1 / (1 - l1))`, `H = h1 / h0`, `l1` the
/// step's fraction; its optimum (setting both partial derivatives to zero) is H = 1.866,
/// l1 = 0.718, where it is 0.2063. The finite pad loses load at its inner and outer arcs,
/// a deficit of order `L / B`: it falls by 3 to 5 each time the width quadruples
/// (measured 3.4 and 3.8), and extrapolating `w(16) + (w(16) - w(4)) / 3` (deficit
/// proportional to `L / B`) lands within 1 % of the limit (measured 0.3 %).
#[test]
fn step_pad_approaches_the_rayleigh_optimum_as_it_widens() {
    let (hh, l1): (f64, f64) = (1.866, 0.7182);
    let limit = 3.0 * (hh - 1.0) / (hh.powi(3) / l1 + 1.0 / (1.0 - l1));
    assert!((limit - 0.2063).abs() < 1e-4, "{limit}");
    let h0 = 20e-6;
    let support = Support::Step {
        step_m: (hh - 1.0) * h0,
        step_fraction: l1,
    };
    let mut deficits = Vec::new();
    for aspect in [1.0, 4.0, 16.0] {
        let m = ThrustModel::new(wide(aspect, support), 61, 61, Cavitation::SwiftStieber).unwrap();
        let w = load_number(&m, h0);
        eprintln!("Rayleigh step B/L = {aspect}: load number {w:.5} (limit {limit:.5})");
        assert!(w < limit);
        deficits.push(1.0 - w / limit);
    }
    let ws: Vec<f64> = deficits.iter().map(|d| (1.0 - d) * limit).collect();
    let extrapolated = ws[2] + (ws[2] - ws[1]) / 3.0;
    assert!(
        rel(extrapolated, limit) < 0.01,
        "extrapolated {extrapolated} vs {limit}"
    );
    for d in deficits.windows(2) {
        let ratio = d[0] / d[1];
        assert!(
            ratio > 3.0 && ratio < 5.0,
            "deficit ratio {ratio} ({deficits:?})"
        );
    }
}

/// Infinitely wide plane slider (a taper over the whole arc, inlet/outlet film ratio a):
/// from `dp/dx = 6 mu U (h - h*) / h^3`, `W h0^2 / (mu U L^2 B) = 6 (ln a - 2 (a - 1) /
/// (a + 1)) / (a - 1)^2`. At `B / L = 16` the deficit at the arcs is of order `L / B`
/// (measured 4.2 %), it falls by 3 to 5 from `B / L = 4`, and the extrapolation in `L / B`
/// lands within 1 % of the limit (measured 0.5 %).
#[test]
fn tapered_pad_approaches_the_plane_slider_as_it_widens() {
    let a: f64 = 2.2;
    let limit = 6.0 * (a.ln() - 2.0 * (a - 1.0) / (a + 1.0)) / ((a - 1.0) * (a - 1.0));
    let h0 = 20e-6;
    let support = Support::TaperLand {
        taper_m: (a - 1.0) * h0,
        land_fraction: 0.0,
    };
    let mut deficits = Vec::new();
    for aspect in [4.0, 16.0] {
        let m = ThrustModel::new(wide(aspect, support), 61, 61, Cavitation::SwiftStieber).unwrap();
        let w = load_number(&m, h0);
        eprintln!("plane slider B/L = {aspect}: load number {w:.5} (limit {limit:.5})");
        deficits.push(1.0 - w / limit);
    }
    assert!(deficits[1] > 0.0 && deficits[1] < 0.06, "{deficits:?}");
    let ratio = deficits[0] / deficits[1];
    assert!(
        ratio > 3.0 && ratio < 5.0,
        "deficit ratio {ratio} ({deficits:?})"
    );
    let ws: Vec<f64> = deficits.iter().map(|d| (1.0 - d) * limit).collect();
    let extrapolated = ws[1] + (ws[1] - ws[0]) / 3.0;
    assert!(
        rel(extrapolated, limit) < 0.01,
        "extrapolated {extrapolated} vs {limit}"
    );
}

fn step_bearing() -> ThrustBearing {
    ThrustBearing::new(
        6,
        40f64.to_radians(),
        0.05,
        0.1,
        Support::Step {
            step_m: 15e-6,
            step_fraction: 0.7,
        },
    )
    .unwrap()
}

/// The load of a Rayleigh-step sector pad on three grids (spacing halved each time, a node
/// on the step) converges at second order: the step's faces keep the scheme's order.
#[test]
fn step_pad_load_converges_at_second_order() {
    let mut w = Vec::new();
    for n in [21usize, 41, 81] {
        let m = ThrustModel::new(step_bearing(), n, n, Cavitation::SwiftStieber).unwrap();
        let p = m
            .at_film(20e-6, &op(), 1.0, &NewtonOptions::default())
            .unwrap();
        w.push(p.outputs.load_n);
    }
    let order = ((w[0] - w[1]) / (w[1] - w[2])).log2();
    eprintln!("step pad loads {w:?}, observed order {order:.3}");
    assert!(order > 1.7 && order < 2.5, "order {order} ({w:?})");
}

/// Load equilibrium: the film found for a load carries it (1e-8, the Newton tolerance
/// 1e-9 on ln W) and equals the prescribed-film point that gave the load; the flows of
/// the solved bearing balance (in = trailing + inner + outer, round-off).
#[test]
fn load_equilibrium_round_trip_and_flow_balance() {
    let m = ThrustModel::new(step_bearing(), 41, 31, Cavitation::SwiftStieber).unwrap();
    let nw = NewtonOptions::default();
    let at = m.at_film(25e-6, &op(), 1.0, &nw).unwrap();
    let w = at.outputs.load_n;
    let back = m.for_load(w, &op(), 1.0, &nw).unwrap();
    assert!(rel(back.outputs.load_n, w) < 1e-8);
    assert!(
        rel(back.outputs.hpivot_m, 25e-6) < 1e-8,
        "{}",
        back.outputs.hpivot_m
    );
    let o = at.outputs;
    let out = o.flow_trailing_m3_per_s + o.flow_inner_m3_per_s + o.flow_outer_m3_per_s;
    assert!(rel(out, o.flow_in_m3_per_s) < 1e-10);
    assert!(o.hmin_m == 25e-6 && o.pmax_pa > 0.0 && o.friction_power_w > 0.0);
    eprintln!(
        "step bearing at 25 um: {o:?}, kzz {:.4e} czz {:.4e}",
        at.kzz_n_per_m, at.czz_n_s_per_m
    );
}

/// kzz of a fixed pad equals the central finite difference of the nonlinear load over the
/// film (step 1e-4 of the film: truncation ~1e-8; the perturbation solves hold the
/// cavitated set fixed, which the static solves move by whole nodes, so the tolerance is
/// 1e-3 relative).
#[test]
fn fixed_pad_kzz_is_the_derivative_of_the_load() {
    let m = ThrustModel::new(step_bearing(), 41, 31, Cavitation::SwiftStieber).unwrap();
    let nw = NewtonOptions::default();
    let h = 25e-6;
    let d = 1e-4 * h;
    let w = |x: f64| m.at_film(x, &op(), 1.0, &nw).unwrap().outputs.load_n;
    let fd = -(w(h + d) - w(h - d)) / (2.0 * d);
    let p = m.at_film(h, &op(), 1.0, &nw).unwrap();
    eprintln!("fixed pad kzz {:.6e} vs fd {fd:.6e}", p.kzz_n_per_m);
    assert!(rel(p.kzz_n_per_m, fd) < 1e-3, "{} vs {fd}", p.kzz_n_per_m);
    assert!(p.czz_n_s_per_m > 0.0);
}

fn tilting(c: f64, pivot: PivotKind) -> ThrustBearing {
    ThrustBearing::new(
        8,
        36f64.to_radians(),
        0.06,
        0.12,
        Support::Tilting {
            radial: 0.5,
            circumferential: c,
            pivot,
        },
    )
    .unwrap()
}

/// A centrally pivoted flat pad: for every converging pitch the pitch moment about the pivot
/// has one sign (the centre of pressure lies downstream of the middle), so no tilt carries
/// load with zero moment, and the load equilibrium says so; an offset pivot (0.6) carries the
/// load at a positive pitch.
#[test]
fn central_pivot_carries_no_load_offset_pivot_does() {
    let nw = NewtonOptions::default();
    let m = ThrustModel::new(
        tilting(0.5, PivotKind::Line),
        31,
        31,
        Cavitation::SwiftStieber,
    )
    .unwrap();
    for pitch in [0.05, 0.2, 0.5, 1.0] {
        let ps = m
            .solve_pad(
                &bearing_geometry::thrust::PadState::aligned(1.0, pitch, 0.0),
                None,
                &op(),
            )
            .unwrap();
        assert!(ps.q[0] > 0.0 && ps.q[1] < 0.0, "pitch {pitch}: {:?}", ps.q);
    }
    let err = m.for_load(20000.0, &op(), 1.0, &nw).unwrap_err();
    eprintln!("central pivot: {err}");
    assert!(err.to_string().contains("carry no load"), "{err}");
    for pivot in [PivotKind::Line, PivotKind::Point] {
        let m = ThrustModel::new(tilting(0.6, pivot), 31, 31, Cavitation::SwiftStieber).unwrap();
        let p = m.for_load(20000.0, &op(), 1.0, &nw).unwrap();
        eprintln!(
            "offset pivot {pivot:?}: {:?} kzz {:.4e} czz {:.4e} ({} iterations, {} factorizations)",
            p.outputs, p.kzz_n_per_m, p.czz_n_s_per_m, p.iterations, p.factorizations
        );
        assert!(rel(p.outputs.load_n, 20000.0) < 1e-8);
        assert!(p.outputs.pitch_rad > 0.0 && p.outputs.hmin_m < p.outputs.hpivot_m);
        // Zero pitch moment about the pivot; zero roll moment too on a point pivot (a line
        // pivot holds the roll and takes its moment).
        assert!(p.pad.q[1].abs() < 1e-8 * p.pad.q[0], "{:?}", p.pad.q);
        if pivot == PivotKind::Point {
            assert!(p.pad.q[2].abs() < 1e-8 * p.pad.q[0], "{:?}", p.pad.q);
            assert!(p.outputs.roll_rad != 0.0);
        } else {
            assert!(p.outputs.roll_rad == 0.0);
        }
    }
}

/// kzz of tilting pads (pad tilts condensed, excitation ratio 1e-6 so the condensation is
/// the static one to O(1e-12)) equals the central difference of the load with the pads
/// re-equilibrated at each collar position (tolerance 1e-3 as for the fixed pad).
#[test]
fn tilting_pad_kzz_is_the_derivative_of_the_reequilibrated_load() {
    let nw = NewtonOptions::default();
    for pivot in [PivotKind::Line, PivotKind::Point] {
        let m = ThrustModel::new(tilting(0.6, pivot), 31, 31, Cavitation::SwiftStieber).unwrap();
        let h = 30e-6;
        let d = 1e-4 * h;
        let w = |x: f64| m.at_film(x, &op(), 1.0, &nw).unwrap().outputs.load_n;
        let fd = -(w(h + d) - w(h - d)) / (2.0 * d);
        let p = m.at_film(h, &op(), 1e-6, &nw).unwrap();
        eprintln!("tilting {pivot:?} kzz {:.6e} vs fd {fd:.6e}", p.kzz_n_per_m);
        assert!(
            rel(p.kzz_n_per_m, fd) < 1e-3,
            "{pivot:?}: {} vs {fd}",
            p.kzz_n_per_m
        );
    }
}

/// Bad geometry is refused with the rule and the value.
#[test]
fn bad_geometry_is_refused() {
    let s = Support::Step {
        step_m: 1e-5,
        step_fraction: 0.7,
    };
    let e = ThrustBearing::new(4, 0.5, 0.1, 0.05, s).unwrap_err();
    assert!(e.to_string().contains("inner < outer"), "{e}");
    let e = ThrustBearing::new(12, 0.6, 0.05, 0.1, s).unwrap_err();
    assert!(e.to_string().contains("fit in 360"), "{e}");
    let piv = Support::Tilting {
        radial: 1.2,
        circumferential: 0.6,
        pivot: PivotKind::Point,
    };
    let e = ThrustBearing::new(4, 0.5, 0.05, 0.1, piv).unwrap_err();
    assert!(e.to_string().contains("inside the pad"), "{e}");
}

/// The collar's tilt coefficients (pads condensed, excitation ratio 1e-6: the static
/// condensation to O(1e-12)) equal central differences of the nonlinear force and moments of
/// a misaligned collar with every pad re-equilibrated (tilt step 1e-4 of h/R; tolerance
/// 1e-3 of the direct tilt stiffness, as for kzz), for a point-pivot tilting bearing and a
/// fixed step bearing.
#[test]
fn tilt_coefficients_are_derivatives_of_the_misaligned_collar() {
    let nw = NewtonOptions::default();
    for b in [tilting(0.6, PivotKind::Point), step_bearing()] {
        let m = ThrustModel::new(b, 25, 21, Cavitation::SwiftStieber).unwrap();
        let h = 30e-6;
        let d = 1e-4 * h / b.outer_m;
        let p = m.at_film(h, &op(), 1e-6, &nw).unwrap();
        let k = p.collar.k;
        for (axis, (px, py)) in [(1usize, (d, 0.0)), (2, (0.0, d))] {
            let plus = m.misaligned(h, px, py, &op(), &nw).unwrap();
            let minus = m.misaligned(h, -px, -py, &op(), &nw).unwrap();
            let scale = k[axis][axis].abs();
            for i in 0..3 {
                let fd = -(plus[i] - minus[i]) / (2.0 * d);
                // Rows of different units: compare the moment rows with the direct tilt
                // stiffness, the force row with it divided by the outer radius.
                let s = if i == 0 { scale / b.outer_m } else { scale };
                eprintln!(
                    "{:?} k[{i}][{axis}] = {:.6e}, fd {fd:.6e}",
                    b.support, k[i][axis]
                );
                assert!(
                    (k[i][axis] - fd).abs() < 1e-3 * s,
                    "k[{i}][{axis}] {} vs {fd}",
                    k[i][axis]
                );
            }
        }
        assert!(k[1][1] > 0.0 && k[2][2] > 0.0);
        // An axial displacement and the aligned tilts do not couple (equally spaced pads).
        assert!(k[0][1].abs() < 1e-9 * k[1][1] / b.outer_m && k[1][0].abs() < 1e-9 * k[1][1]);
    }
}

/// The per-pad condensation equals the dense algebra: the impedance over the collar and
/// every pad's free coordinates assembled as one matrix and condensed by one Schur
/// complement (round-off, 1e-9), at the synchronous frequency.
#[test]
fn per_pad_condensation_equals_the_dense_schur_complement() {
    use nalgebra::{Complex, DMatrix};
    let nw = NewtonOptions::default();
    let b = tilting(0.6, PivotKind::Point);
    let m = ThrustModel::new(b, 25, 21, Cavitation::SwiftStieber).unwrap();
    let p = m.at_film(30e-6, &op(), 1.0, &nw).unwrap();
    let n = b.pads;
    let dim = 3 + 2 * n;
    let zl = |i: usize, j: usize| Complex::new(p.matrices.k[i][j], p.matrices.b[i][j]);
    let mut z = DMatrix::<Complex<f64>>::zeros(dim, dim);
    for k in 0..n {
        let (s, c) = (2.0 * std::f64::consts::PI * k as f64 / n as f64).sin_cos();
        // Mode amplitudes of the global coordinates (z, phi_x, phi_y, pads' pitch/roll).
        let mut t = DMatrix::<f64>::zeros(5, dim);
        t[(0, 0)] = 1.0;
        t[(1, 3 + 2 * k)] = 1.0;
        t[(2, 4 + 2 * k)] = 1.0;
        t[(3, 1)] = s;
        t[(3, 2)] = -c;
        t[(4, 1)] = c;
        t[(4, 2)] = s;
        let tc = t.map(|v| Complex::new(v, 0.0));
        let zk = DMatrix::from_fn(5, 5, zl);
        z += tc.transpose() * zk * &tc;
    }
    let zcc = z.view((0, 0), (3, 3)).clone_owned();
    let zcp = z.view((0, 3), (3, 2 * n)).clone_owned();
    let zpc = z.view((3, 0), (2 * n, 3)).clone_owned();
    let zpp = z.view((3, 3), (2 * n, 2 * n)).clone_owned();
    let red = zcc - zcp * zpp.lu().solve(&zpc).unwrap();
    let f = m.force_unit(&op());
    let (r, cc) = (b.outer_m, m.c());
    let uq = [f, f * r, f * r];
    let uc = [cc, cc / r, cc / r];
    for i in 0..3 {
        for j in 0..3 {
            let s = uq[i] / uc[j];
            let (kd, cd) = (red[(i, j)].re * s, red[(i, j)].im * s / op().speed_rad_s);
            let (kk, ck) = (p.collar.k[i][j], p.collar.c[i][j]);
            let (sk, sc) = (p.collar.k[1][1].abs() / r, p.collar.c[1][1].abs() / r);
            assert!(
                (kd - kk).abs() < 1e-9 * sk.max(kk.abs()),
                "k[{i}][{j}] {kk} vs {kd}"
            );
            assert!(
                (cd - ck).abs() < 1e-9 * sc.max(ck.abs()),
                "c[{i}][{j}] {ck} vs {cd}"
            );
        }
    }
}

/// Symmetry invariances of the collar coefficients: with N >= 3 equally spaced identical
/// pads the tilt block is isotropic (k_xx = k_yy, k_xy = -k_yx, and the same for damping, to
/// round-off), axial motion and tilts decouple, and the per-pad axial coefficients do not
/// depend on N (the same pad at the same film).
#[test]
fn collar_coefficients_are_isotropic_and_per_pad_invariant() {
    let nw = NewtonOptions::default();
    let mut per_pad = Vec::new();
    for n in [3usize, 5, 8] {
        let b = ThrustBearing::new(
            n,
            36f64.to_radians(),
            0.06,
            0.12,
            Support::Tilting {
                radial: 0.5,
                circumferential: 0.6,
                pivot: PivotKind::Point,
            },
        )
        .unwrap();
        let m = ThrustModel::new(b, 25, 21, Cavitation::SwiftStieber).unwrap();
        let p = m.at_film(30e-6, &op(), 1.0, &nw).unwrap();
        for mat in [p.collar.k, p.collar.c] {
            let s = mat[1][1].abs();
            assert!(
                (mat[1][1] - mat[2][2]).abs() < 1e-10 * s,
                "{n} pads: {mat:?}"
            );
            assert!(
                (mat[1][2] + mat[2][1]).abs() < 1e-10 * s,
                "{n} pads: {mat:?}"
            );
            let r = b.outer_m;
            for (j, row) in mat.iter().enumerate().skip(1) {
                assert!(mat[0][j].abs() < 1e-10 * s / r && row[0].abs() < 1e-10 * s);
            }
        }
        per_pad.push((p.kzz_n_per_m / n as f64, p.czz_n_s_per_m / n as f64));
    }
    for w in per_pad.windows(2) {
        assert!(
            rel(w[0].0, w[1].0) < 1e-12 && rel(w[0].1, w[1].1) < 1e-12,
            "{per_pad:?}"
        );
    }
}
