//! Multirecess hybrid journal bearing (issue 12): recess closure, closed-form recessed pad,
//! grid convergence, coefficients against finite differences, supply off, bad input.

// Index loops over 2 x 2 matrices read as the formulas they check.
#![allow(clippy::needless_range_loop)]

use bearing_geometry::multirecess::*;
use bearing_geometry::{GeometryError, GridSpec};
use reynolds_core::Cavitation;

fn assert_close(got: f64, want: f64, tol: f64, what: &str) {
    assert!(
        got.is_finite() && want.is_finite() && (got - want).abs() <= tol * want.abs().max(1e-300),
        "{what}: got {got:.9e}, want {want:.9e} (relative tolerance {tol:.1e}, off by {:.2e})",
        (got - want).abs() / want.abs()
    );
}

fn design(kind: RestrictorKind, beta: f64) -> Restrictor {
    Restrictor::Design {
        kind,
        pressure_ratio: beta,
    }
}

fn four(restrictor: Restrictor) -> MultirecessBearing {
    MultirecessBearing::four_recess_on_recess(60f64.to_radians(), 0.5, 5e-4, restrictor).unwrap()
}

fn op(speed_rad_s: f64, feed: Feed, bulk: Option<f64>) -> Operating {
    Operating {
        diameter_m: 0.1,
        length_m: 0.1,
        clearance_m: 1e-4,
        viscosity_pa_s: 0.02,
        speed_rad_s,
        feed,
        bulk_modulus_pa: bulk,
    }
}

const PS: f64 = 2.0e6;
/// "Exact" in this model: round-off amplified by the deep-film conductance ratio
/// (`DEEP_FILM^3 = 1e6`) and the held ports (`HOLD = 1e12`); observed up to 3e-10.
const EXACT: f64 = 1e-9;

fn supplied() -> Feed {
    Feed::Supplied { pressure_pa: PS }
}

/// At rest with the journal centred every recess is at beta P_s, for both restrictor kinds,
/// on the thesis layout and the between-recesses layout (exact: the design uses the same
/// discretized land conductance; tolerance round-off).
#[test]
fn centred_at_rest_recesses_at_design_ratio() {
    for kind in [RestrictorKind::Capillary, RestrictorKind::Orifice] {
        for first in [0.0, 45f64.to_radians()] {
            let mut b = four(design(kind, 0.4));
            b.first_center = first;
            let m = MultirecessModel::new(
                &b,
                &op(0.0, supplied(), None),
                &GridSpec::uniform(20, 10),
                Cavitation::SwiftStieber,
            )
            .unwrap();
            let s = m.at_position(0.0, 0.0).unwrap();
            for (k, p) in s.recess_pressures_pa.iter().enumerate() {
                assert_close(*p, 0.4 * PS, EXACT, &format!("{kind:?} recess {k}"));
            }
            let q: f64 = s.supply_flow_m3_per_s();
            let want = 4.0 * m.land_conductance_m3_per_s_pa() * 0.4 * PS;
            assert_close(q, want, 1e-9, "supply flow");
            println!(
                "{kind:?} first {first:.3}: P_r/P_s = {:?}, Q = {q:.4e}",
                s.recess_pressures_pa
                    .iter()
                    .map(|p| p / PS)
                    .collect::<Vec<_>>()
            );
        }
    }
}

fn model(b: &MultirecessBearing, o: &Operating, n: (usize, usize)) -> MultirecessModel {
    MultirecessModel::new(b, o, &GridSpec::uniform(n.0, n.1), Cavitation::SwiftStieber).unwrap()
}

/// Central differences of the nonlinear force (recesses re-balanced by the closure):
/// `-dF/dq` (N/m).
fn fd_stiffness(m: &MultirecessModel, x: f64, y: f64, d: f64) -> [[f64; 2]; 2] {
    let c = m.operating().clearance_m;
    let mut k = [[0.0; 2]; 2];
    for j in 0..2 {
        let (dx, dy) = if j == 0 { (d, 0.0) } else { (0.0, d) };
        let p = m.at_position(x + dx, y + dy).unwrap().force_n;
        let q = m.at_position(x - dx, y - dy).unwrap().force_n;
        for i in 0..2 {
            k[i][j] = -(p[i] - q[i]) / (2.0 * d * c);
        }
    }
    k
}

fn norm(k: &[[f64; 2]; 2]) -> f64 {
    k.iter().flatten().map(|v| v * v).sum::<f64>().sqrt()
}

fn matrix_close(got: &[[f64; 2]; 2], want: &[[f64; 2]; 2], tol: f64, what: &str) {
    let scale = norm(want);
    for i in 0..2 {
        for j in 0..2 {
            assert!(
                (got[i][j] - want[i][j]).abs() <= tol * scale,
                "{what}[{i}][{j}]: got {:.6e}, want {:.6e} (tolerance {tol:.1e} of the norm {scale:.3e})",
                got[i][j],
                want[i][j]
            );
        }
    }
}

/// The stiffness of [`MultirecessModel::coefficients`] at zero frequency equals the central
/// difference (step 1e-3 C) of the nonlinear force with the recesses re-balanced by the
/// closure, at rest and at speed, capillary and orifice. Tolerance 2e-6 of the matrix norm:
/// truncation O(d^2) and round-off of the closure (~1e-9 of the force, divided by 2d);
/// observed <= 1.6e-6.
#[test]
fn stiffness_equals_finite_differences() {
    for (speed, tol) in [(0.0, 2e-6), (300.0, 2e-6)] {
        for kind in [RestrictorKind::Capillary, RestrictorKind::Orifice] {
            let m = model(
                &four(design(kind, 0.5)),
                &op(speed, supplied(), None),
                (40, 20),
            );
            let (x, y) = (0.25, 0.1);
            let s = m.at_position(x, y).unwrap();
            let k = m.coefficients(&s, 0.0).unwrap().stiffness_n_per_m;
            let fd = fd_stiffness(&m, x, y, 1e-3);
            println!("speed {speed}, {kind:?}: K = {k:?}\n   FD = {fd:?}");
            matrix_close(&k, &fd, tol, &format!("K at speed {speed}, {kind:?}"));
        }
    }
}

use nalgebra::{Complex, DMatrix};

const BULK: f64 = 1.5e9;
const BETA: f64 = 0.5;

/// Central differences of the lands at prescribed recess pressures check the held-recess
/// responses: `dF/dq`, `dQ_L/dq` (step 1e-3 C) and `dF/dr`, `dQ_L/dr` (step 1e-3 r).
fn check_held_against_lands(m: &MultirecessModel, s: &MultirecessSolution, h: &HeldRecess) {
    let c = m.operating().clearance_m;
    let r0 = s.recess_pressures_pa.clone();
    let d = 1e-3;
    let fscale = norm(&h.force_per_displacement);
    for j in 0..2 {
        let (dx, dy) = if j == 0 { (d, 0.0) } else { (0.0, d) };
        let a = m.lands_at(s.x + dx, s.y + dy, &r0).unwrap();
        let b = m.lands_at(s.x - dx, s.y - dy, &r0).unwrap();
        for i in 0..2 {
            let fd = (a.force_n[i] - b.force_n[i]) / (2.0 * d * c);
            let got = h.force_per_displacement[i][j];
            assert!(
                (got - fd).abs() < 2e-5 * fscale,
                "dF{i}/dq{j}: {got:e} vs FD {fd:e}"
            );
        }
        for k in 0..r0.len() {
            let fd = (a.land_flows_m3_per_s[k] - b.land_flows_m3_per_s[k]) / (2.0 * d * c);
            let got = h.flow_per_displacement[k][j];
            let scale = h
                .flow_per_displacement
                .iter()
                .flatten()
                .fold(0.0f64, |x, v| x.max(v.abs()));
            assert!(
                (got - fd).abs() < 2e-5 * scale,
                "dQ{k}/dq{j}: {got:e} vs FD {fd:e}"
            );
        }
    }
    for l in 0..r0.len() {
        let dr = 1e-3 * r0[l];
        let (mut up, mut dn) = (r0.clone(), r0.clone());
        up[l] += dr;
        dn[l] -= dr;
        let a = m.lands_at(s.x, s.y, &up).unwrap();
        let b = m.lands_at(s.x, s.y, &dn).unwrap();
        for i in 0..2 {
            let fd = (a.force_n[i] - b.force_n[i]) / (2.0 * dr);
            let got = h.force_per_recess_pressure[i][l];
            let scale = h.force_per_recess_pressure[i]
                .iter()
                .fold(0.0f64, |x, v| x.max(v.abs()));
            assert!(
                (got - fd).abs() < 2e-5 * scale,
                "dF{i}/dr{l}: {got:e} vs FD {fd:e}"
            );
        }
        for k in 0..r0.len() {
            let fd = (a.land_flows_m3_per_s[k] - b.land_flows_m3_per_s[k]) / (2.0 * dr);
            let got = h.flow_per_recess_pressure[k][l];
            let scale = h.flow_per_recess_pressure[k][k].abs();
            assert!(
                (got - fd).abs() < 2e-5 * scale,
                "dQ{k}/dr{l}: {got:e} vs FD {fd:e}"
            );
        }
    }
}

/// `Z = K + j w B` composed from the held-recess responses and the recess balances
/// `-g_R dr - j w c dr = dQ_L` (a path independent of the model's port-held algebra).
fn composed(h: &HeldRecess, g_r: &[f64], c: f64, w: f64) -> [[Complex<f64>; 2]; 2] {
    let n = g_r.len();
    let jw = Complex::new(0.0, w);
    let a = DMatrix::from_fn(n, n, |k, l| {
        let d = if k == l {
            g_r[k] + jw * c
        } else {
            Complex::from(0.0)
        };
        Complex::from(h.flow_per_recess_pressure[k][l]) + d
    });
    let rhs = DMatrix::from_fn(n, 2, |k, j| {
        -(Complex::from(h.flow_per_displacement[k][j]) + jw * h.flow_per_velocity[k][j])
    });
    let dr = a.lu().solve(&rhs).unwrap();
    let mut z = [[Complex::from(0.0); 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            let mut v =
                Complex::from(h.force_per_displacement[i][j]) + jw * h.force_per_velocity[i][j];
            for l in 0..n {
                v += h.force_per_recess_pressure[i][l] * dr[(l, j)];
            }
            z[i][j] = -v;
        }
    }
    z
}

/// Orifice restrictor conductance `-dQ/dr` of the design (restrictor.rs's sizing).
fn orifice_conductance(m: &MultirecessModel, r: f64) -> f64 {
    let k = m.land_conductance_m3_per_s_pa() * BETA * PS / ((1.0 - BETA) * PS).sqrt();
    0.5 * k / (PS - r).sqrt()
}

/// The coefficients at every frequency, with and without recess compressibility, at rest and
/// at speed, equal the composition of the held-recess responses with the recess balances
/// (orifice restrictor, displacement and velocity columns); the held-recess displacement and
/// recess-pressure responses are checked against central differences of the nonlinear lands
/// at prescribed recess pressures. Tolerance 1e-6 of the matrix norm for the composition
/// (two algebraic paths on the same responses: round-off), 2e-5 for the differences
/// (truncation O(d^2) and round-off of the closures, observed <= 7e-6).
#[test]
fn coefficients_equal_recess_balances_with_compressibility() {
    for speed in [0.0, 300.0] {
        for bulk in [None, Some(BULK)] {
            let b = four(design(RestrictorKind::Orifice, BETA));
            let m = model(&b, &op(speed, supplied(), bulk), (40, 20));
            let s = m.at_position(0.25, 0.1).unwrap();
            let h = m.held_recess(&s).unwrap();
            check_held_against_lands(&m, &s, &h);
            let g_r: Vec<f64> = s
                .recess_pressures_pa
                .iter()
                .map(|&r| orifice_conductance(&m, r))
                .collect();
            let c = bulk.map_or(0.0, |k| m.recess_volume_m3() / k);
            for w in [0.0, 300.0, 1e4, 1e5] {
                let co = m.coefficients(&s, w).unwrap();
                let wz = if w > 0.0 { w } else { 1e-6 };
                let z = composed(&h, &g_r, c, wz);
                let k: [[f64; 2]; 2] = [[z[0][0].re, z[0][1].re], [z[1][0].re, z[1][1].re]];
                let bb: [[f64; 2]; 2] = [
                    [z[0][0].im / wz, z[0][1].im / wz],
                    [z[1][0].im / wz, z[1][1].im / wz],
                ];
                let what = format!("speed {speed}, bulk {bulk:?}, w {w}");
                matrix_close(&co.stiffness_n_per_m, &k, 1e-6, &format!("K, {what}"));
                matrix_close(&co.damping_n_s_per_m, &bb, 1e-6, &format!("B, {what}"));
                println!(
                    "{what}: Kxx {:.5e} Kxy {:.5e} Bxx {:.5e} Bxy {:.5e}",
                    k[0][0], k[0][1], bb[0][0], bb[0][1]
                );
            }
        }
    }
}

/// Supply off, recesses spanning the full length: the lands are exactly the lands of the
/// axially grooved bearing of `journal/` with the same groove arcs (grooves at ambient
/// pressure), solved on the same land nodes; force, stiffness and damping agree. A recess
/// at ambient over part of the length is *not* a groove (the axial lands beside it carry
/// film and close the land around it), so only the full-length case is an equivalence; it
/// holds for any restrictor, since a full-length recess is held at ambient by the bearing
/// ends through its own deep film. Cases: vented (zero resistance) and the supply off
/// through a capillary and an orifice (`Feed::Supplied { pressure_pa: 0 }`).
///
/// Tolerance vented 1e-5 of the norms: the recess pressure is uniform only to the deep
/// film's conductance ratio `DEEP_FILM^3 = 1e6` and the vent holds it at ambient to
/// `1 / VENT = 1e-6` of the land flow; observed <= 3e-7 (force), 5e-8 (K, B). Supply off
/// through a restrictor: [`OFF_TOL`].
#[test]
fn vented_full_length_recesses_are_the_grooved_bearing() {
    use bearing_geometry::{JournalBearing, Model};
    let (n, m_ax) = (40, 13);
    let orifice = Restrictor::Orifice {
        diameter_m: 3e-4,
        discharge_coefficient: 0.6,
        density_kg_m3: Some(870.0),
    };
    let off = Feed::Supplied { pressure_pa: 0.0 };
    let cases = [
        (Feed::Vented, design(RestrictorKind::Capillary, 0.5)),
        (off, design(RestrictorKind::Capillary, 0.5)),
        (off, orifice),
    ];
    for ((feed, restrictor), first) in cases.into_iter().zip([45.0f64, 0.0, 45.0]) {
        let mut b = four(restrictor);
        b.arc = 30f64.to_radians();
        b.length_fraction = 1.0;
        b.first_center = first.to_radians();
        let mr = model(&b, &op(300.0, feed, None), (n, m_ax));
        let ld = mr.operating().length_m / mr.operating().diameter_m;
        let jb = JournalBearing::grooved(ld, 4, 30.0, first, 0.0, 0.0, 0.5).unwrap();
        let jm = Model::new(
            &jb,
            &GridSpec::uniform(n, 2 * (m_ax - 1)),
            Cavitation::SwiftStieber,
        )
        .unwrap();
        let u = mr.units();
        for (x, y) in [(0.5, 0.2), (0.1, -0.3)] {
            let s = mr.at_position(x, y).unwrap();
            let co = mr.coefficients(&s, 300.0).unwrap();
            let (js, _) = jm.at_position(x, y, None).unwrap();
            let f = [s.force_n[0] / u.force_n, s.force_n[1] / u.force_n];
            let ks = u.force_n / u.length_m;
            let k = co.stiffness_n_per_m.map(|r| r.map(|v| v / ks));
            let bd = co.damping_n_s_per_m.map(|r| r.map(|v| v / (ks * u.time_s)));
            let fe =
                (f[0] - js.force[0]).hypot(f[1] - js.force[1]) / js.force[0].hypot(js.force[1]);
            println!("{feed:?} {restrictor:?} first {first}, ({x}, {y}): F {f:?} vs {:?} (rel {fe:.2e})\n K {k:?}\n vs {:?}\n B {bd:?}\n vs {:?}", js.force, js.stiffness, js.damping);
            let tol = if feed == Feed::Vented { 1e-5 } else { OFF_TOL };
            assert!(fe < tol, "force off by {fe:e}");
            matrix_close(&k, &js.stiffness, tol, "K vented vs grooved");
            matrix_close(&bd, &js.damping, tol, "B vented vs grooved");
            for p in &s.recess_pressures_pa {
                assert!(p.abs() < tol * s.pmax_pa, "vented recess at {p} Pa");
            }
        }
    }
}

/// Tolerance of the supply-off equivalence through a restrictor: the deep film's Couette
/// flux, `DEEP_FILM` times the land's, is created where the recess's upstream edge
/// cavitates and leaves through the bearing ends along the recess, raising its pressure by
/// about `3 (L/D)^2 / DEEP_FILM^2 = 3e-4` of the pressure unit (the vent drains it instead);
/// observed at 40 x 13: force <= 1.0e-3 of its norm (2.4e-4 of the pressure unit, absolute,
/// at the lightly loaded position); K and B pass at this tolerance (largest printed
/// differences 1.9e-3 in K, 3.7e-3 in B, absolute, at that position).
const OFF_TOL: f64 = 3e-3;

/// Bad input is refused with the field named.
#[test]
fn bad_input_names_the_field() {
    let expect = |r: Result<MultirecessModel, GeometryError>, field: &str| match r {
        Err(GeometryError::Invalid(msg)) => assert!(msg.contains(field), "{msg} lacks {field}"),
        other => panic!("expected an error naming {field}, got {other:?}"),
    };
    let g = GridSpec::uniform(12, 6);
    let build = |b: &MultirecessBearing, o: &Operating| {
        MultirecessModel::new(b, o, &g, Cavitation::SwiftStieber)
    };
    let good = four(design(RestrictorKind::Capillary, 0.5));
    let o = op(0.0, supplied(), None);
    let mut b = good.clone();
    b.arc = 95f64.to_radians();
    expect(build(&b, &o), "recesses.arc-deg");
    b.arc = 90f64.to_radians();
    expect(build(&b, &o), "recesses.arc-deg");
    let mut b = good.clone();
    b.length_fraction = 1.0;
    expect(build(&b, &o), "recesses.length-fraction");
    b.length_fraction = 0.0;
    expect(build(&b, &o), "recesses.length-fraction");
    for beta in [0.0, 1.0, -0.2, 1.5, f64::NAN] {
        let mut b = good.clone();
        b.restrictor = design(RestrictorKind::Orifice, beta);
        expect(build(&b, &o), "restrictor.design-pressure-ratio");
    }
    let orifice = Restrictor::Orifice {
        diameter_m: 5e-4,
        discharge_coefficient: 0.6,
        density_kg_m3: None,
    };
    let mut b = good.clone();
    b.restrictor = orifice;
    expect(build(&b, &o), "restrictor.density-kg-m3");
    expect(
        build(&good, &op(0.0, Feed::Vented, None)),
        "supply.pressure-pa",
    );
    expect(build(&good, &op(-1.0, supplied(), None)), "operating.speed");
    expect(
        build(&good, &op(0.0, Feed::Supplied { pressure_pa: 0.0 }, None)),
        "supply.pressure-pa",
    );
    expect(
        build(&good, &op(0.0, supplied(), Some(-1.0))),
        "lubricant.bulk-modulus-pa",
    );
    let mut b = good.clone();
    b.depth_m = 0.0;
    expect(build(&b, &o), "recesses.depth-m");
}

/// Closed form of a single recess in the short-bearing limit (docs/multirecess.md, section
/// "Closed form"): `k_xx = 6 beta (1 - beta) P_s R L (1 + l) sin^2(alpha/2) / (alpha C)`.
fn single_recess_stiffness(beta: f64, o: &Operating, l: f64, alpha: f64) -> f64 {
    let r = o.radius_m();
    6.0 * beta * (1.0 - beta) * PS * r * o.length_m * (1.0 + l) * (0.5 * alpha).sin().powi(2)
        / (alpha * o.clearance_m)
}

fn single_recess_kxx(ld: f64, n: usize) -> (f64, f64) {
    let alpha = 60f64.to_radians();
    let l = 0.5;
    let b = MultirecessBearing {
        recess_count: 1,
        arc: alpha,
        length_fraction: l,
        first_center: 0.0,
        depth_m: 5e-4,
        restrictor: design(RestrictorKind::Capillary, BETA),
    };
    let mut o = op(0.0, supplied(), None);
    o.length_m = ld * o.diameter_m;
    let mut g = GridSpec::uniform(n, n / 8);
    g.circumferential_clustering = 6.0;
    let m = MultirecessModel::new(&b, &o, &g, Cavitation::SwiftStieber).unwrap();
    let s = m.at_position(0.0, 0.0).unwrap();
    let k = m.coefficients(&s, 0.0).unwrap().stiffness_n_per_m[0][0];
    (k, single_recess_stiffness(BETA, &o, l, alpha))
}

/// A single recess with a capillary restrictor reproduces the closed-form stiffness of the
/// recessed pad (short-bearing limit, derivation in docs/multirecess.md): the model's error
/// is first order in L/D (the circumferential leakage round the recess, absent from the
/// 1-D axial-land pad), so the linear extrapolation from L/D = 0.05 and 0.025 must meet the
/// closed form. Tolerance 1 %: grid error at 160 nodes per land (<= 0.3 %, the recess corners
/// converge at order ~2/3) plus the O((L/D)^2) remainder of the extrapolation; observed 0.06 %.
#[test]
fn single_recess_matches_the_recessed_pad_closed_form() {
    let (k1, w1) = single_recess_kxx(0.05, 160);
    let (k2, w2) = single_recess_kxx(0.025, 160);
    let (e1, e2) = (k1 / w1 - 1.0, k2 / w2 - 1.0);
    let extrapolated = 2.0 * (k2 / w2) - k1 / w1;
    println!("L/D 0.05: k/k_closed = {:.5}; L/D 0.025: {:.5}; extrapolated to L/D = 0: {extrapolated:.5}", k1 / w1, k2 / w2);
    assert!(
        (e1 / e2 - 2.0).abs() < 0.2,
        "error not first order in L/D: {e1:.4} vs {e2:.4}"
    );
    assert_close(
        extrapolated,
        1.0,
        1e-2,
        "single recess k_xx / closed form at L/D -> 0",
    );
}

/// Observed order of `(f_2h - f_4h) / (f_h - f_2h)` over three grid doublings.
fn observed_order(f: &[f64]) -> f64 {
    ((f[1] - f[0]) / (f[2] - f[1])).abs().log2()
}

/// Load, stiffness and flow of the 4-recess bearing converge with the grid (20 to 160 nodes
/// per land, axial nodes half as many), at rest (hydrostatic) and at speed (hybrid), journal
/// at (0.3, 0.15) C. (On the x axis the hybrid film has no cavitation and its hydrodynamic
/// part is antisymmetric: load along x, kxx and total flow are then exactly the hydrostatic
/// ones, which the first version of this test showed to 11 digits.) The scheme is second order on smooth fields, but every recess corner is a
/// re-entrant corner of the land (the land wraps 270 degrees round it), where the pressure
/// behaves as `r^(2/3)`, and at speed the film thickness jumps at every recess edge: the
/// corner and edge fluxes converge at about first order. Expected observed orders between
/// 2/3 and 2 once the grid resolves the recesses; asserted on the finest triple (40, 80, 160):
/// order > 0.8, and finest change below 1 %. Observed (printed): load 2.4 / 1.6 (rest /
/// speed), kxx 3.2 / 1.3, flow 1.3 / 1.3.
#[test]
fn grid_convergence_of_load_stiffness_and_flow() {
    for speed in [0.0, 300.0] {
        let b = four(design(RestrictorKind::Capillary, BETA));
        let o = op(speed, supplied(), None);
        let mut rows = Vec::new();
        for n in [20, 40, 80, 160] {
            let m = model(&b, &o, (n, n / 2));
            let s = m.at_position(0.3, 0.15).unwrap();
            let k = m.coefficients(&s, 0.0).unwrap().stiffness_n_per_m[0][0];
            rows.push([
                s.force_n[0].hypot(s.force_n[1]),
                k,
                s.supply_flow_m3_per_s(),
            ]);
        }
        for (q, name) in ["load", "kxx", "flow"].iter().enumerate() {
            let f: Vec<f64> = rows.iter().map(|r| r[q]).collect();
            let (p1, p2) = (observed_order(&f[0..3]), observed_order(&f[1..4]));
            let last = (f[3] / f[2] - 1.0).abs();
            println!("speed {speed}: {name} {f:?}: observed order {p1:.2}, {p2:.2}; last change {last:.2e}");
            assert!(p2 > 0.8, "{name} at speed {speed}: orders {p1:.2}, {p2:.2}");
            assert!(last < 1e-2, "{name} at speed {speed}: last change {last:e}");
        }
    }
}

/// Benchmark (run with `--ignored --nocapture`; timing is not asserted on a shared machine;
/// the best of 20 repetitions is printed, the least disturbed by other load):
/// one 4-recess hybrid point, 40 x 20 nodes per land segment, at eps 0.5: the static closure
/// plus the coefficients at one frequency, for both restrictors; prints the land solves and
/// factorizations the closure needed.
#[test]
#[ignore]
fn bench_hybrid_point() {
    for kind in [RestrictorKind::Capillary, RestrictorKind::Orifice] {
        let m = model(
            &four(design(kind, BETA)),
            &op(300.0, supplied(), Some(BULK)),
            (40, 20),
        );
        let g = m.grid();
        let reps = 20;
        // The unit of cost: one Gumbel solve (one factorization) of the same grid, no ports.
        let solver = reynolds_core::Reynolds::new(g.clone(), 1.0).unwrap();
        let h = g.sample(&|t, _| 1.0 - 0.5 * t.cos());
        let mut unit = f64::INFINITY;
        for _ in 0..reps {
            let t = std::time::Instant::now();
            let e = reynolds_core::Edges::ambient();
            solver.solve(&h, Cavitation::Gumbel, &e, None).unwrap();
            unit = unit.min(t.elapsed().as_secs_f64());
        }
        println!(
            "one factorization + solve of the film grid: {:.2} ms",
            unit * 1e3
        );
        let mut last = None;
        let mut dt = f64::INFINITY;
        for _ in 0..reps {
            let t = std::time::Instant::now();
            let s = m.at_eccentricity(0.5, 0.6).unwrap();
            let c = m.coefficients(&s, 300.0).unwrap();
            dt = dt.min(t.elapsed().as_secs_f64());
            last = Some((s, c));
        }
        let (s, _) = last.unwrap();
        println!(
            "{kind:?}, cold: {:.2} ms per point ({} x {} nodes), {} land solves, {} factorizations (+{} coarse), {} set updates",
            dt * 1e3, g.nt(), g.nz(), s.land_solves, s.factorizations, s.coarse_factorizations, s.set_updates
        );
        // Along a sweep: warm-started from the neighbouring point (attitude 0.01 rad away).
        let mut w = None;
        let mut dt = f64::INFINITY;
        for _ in 0..reps {
            let t = std::time::Instant::now();
            let n = m
                .at_position_near(0.5 * 0.61f64.cos(), 0.5 * 0.61f64.sin(), &s)
                .unwrap();
            let c = m.coefficients(&n, 300.0).unwrap();
            dt = dt.min(t.elapsed().as_secs_f64());
            w = Some((n, c));
        }
        let (n, _) = w.unwrap();
        println!(
            "{kind:?}, warm: {:.2} ms per point, {} land solves, {} factorizations (+{} coarse), {} set updates",
            dt * 1e3,
            n.land_solves,
            n.factorizations,
            n.coarse_factorizations,
            n.set_updates
        );
    }
}

/// Equilibrium under a load along x: the film force balances the load to the Newton
/// tolerance, at rest (by symmetry of the on-recess layout the journal moves along x only)
/// and at speed (the hybrid journal moves towards +y, the direction of rotation, as a
/// hydrodynamic bearing's does; observed attitude 54.5 deg at 5 kN, eps 0.24).
#[test]
fn equilibrium_balances_the_load() {
    let opts = bearing_geometry::NewtonOptions::default();
    for (speed, load) in [(0.0, 3000.0), (300.0, 5000.0)] {
        let m = model(
            &four(design(RestrictorKind::Orifice, BETA)),
            &op(speed, supplied(), None),
            (40, 20),
        );
        let s = m.equilibrium(load, &opts).unwrap();
        let res = (s.force_n[0] + load).hypot(s.force_n[1]) / load;
        println!("speed {speed}, load {load} N: eps {:.5}, attitude {:.3} deg, residual {res:.1e}, P_r {:?}", s.eccentricity(), s.attitude().to_degrees(), s.recess_pressures_pa);
        assert!(res < 1e-8, "residual {res:e}");
        assert!(s.x > 0.0);
        if speed == 0.0 {
            assert!(s.y.abs() < 1e-9, "y = {}", s.y);
        } else {
            assert!(s.y > 0.0, "attitude {} deg", s.attitude().to_degrees());
        }
    }
}

/// A hybrid point whose lands cavitate (low supply, eps 0.63): the perturbation solves hold
/// the rupture boundary fixed (Lund's practice, as every family of the crate), the central
/// differences let it move, so they agree only to the grid's O(h) share of the moving
/// boundary. Tolerance 2e-3 of the norm at 40 x 20: ten times the observed 2e-4 (a margin
/// for that O(h) share, which is not known in closed form); 22 % of the film is cavitated
/// (asserted > 5 %).
#[test]
fn stiffness_with_cavitation_close_to_finite_differences() {
    let b = four(design(RestrictorKind::Capillary, BETA));
    let m = model(
        &b,
        &op(300.0, Feed::Supplied { pressure_pa: 2e5 }, None),
        (40, 20),
    );
    let (x, y) = (0.6, 0.2);
    let s = m.at_position(x, y).unwrap();
    let k = m.coefficients(&s, 0.0).unwrap().stiffness_n_per_m;
    let fd = fd_stiffness(&m, x, y, 1e-3);
    println!(
        "K = {k:?}\nFD = {fd:?}; cavitated fraction {:.3}, P_r {:?}",
        s.cavitated_fraction, s.recess_pressures_pa
    );
    assert!(
        s.cavitated_fraction > 0.05,
        "no cavitation: {}",
        s.cavitated_fraction
    );
    matrix_close(&k, &fd, 2e-3, "K with cavitation");
}

/// A model moved to another speed, supply pressure and bulk modulus (`at_operating`, no
/// factorization) gives the same solution and coefficients as a model built there, for a
/// designed capillary (its size does not depend on P_s) and a physical orifice; a change of
/// viscosity is refused with the field named. Tolerance: round-off (1e-9).
#[test]
fn at_operating_equals_a_new_model() {
    let orifice = Restrictor::Orifice {
        diameter_m: 4e-4,
        discharge_coefficient: 0.62,
        density_kg_m3: Some(860.0),
    };
    for r in [design(RestrictorKind::Capillary, BETA), orifice] {
        let mut b = four(r);
        b.restrictor = r;
        let base = model(&b, &op(0.0, supplied(), None), (20, 10));
        let there = op(200.0, Feed::Supplied { pressure_pa: 1.2e6 }, Some(BULK));
        let moved = base.at_operating(&there).unwrap();
        let fresh = model(&b, &there, (20, 10));
        let (s1, s2) = (
            moved.at_position(0.3, 0.2).unwrap(),
            fresh.at_position(0.3, 0.2).unwrap(),
        );
        for i in 0..2 {
            assert_close(
                s1.force_n[i],
                s2.force_n[i],
                1e-9,
                &format!("{r:?} force {i}"),
            );
        }
        let (c1, c2) = (
            moved.coefficients(&s1, 150.0).unwrap(),
            fresh.coefficients(&s2, 150.0).unwrap(),
        );
        matrix_close(
            &c1.stiffness_n_per_m,
            &c2.stiffness_n_per_m,
            1e-9,
            "K moved vs fresh",
        );
        matrix_close(
            &c1.damping_n_s_per_m,
            &c2.damping_n_s_per_m,
            1e-9,
            "B moved vs fresh",
        );
        let mut bad = there;
        bad.viscosity_pa_s = 0.03;
        match base.at_operating(&bad) {
            Err(GeometryError::Invalid(m)) => {
                assert!(m.contains("operating.viscosity-pa-s"), "{m}")
            }
            other => panic!("viscosity change accepted: {other:?}"),
        }
    }
}

/// The full grid (no mid-plane symmetry) has the half grid's nodes mirrored: the same
/// solution (forces, recess pressures, stiffness) to round-off, at speed. Tolerance 1e-8.
#[test]
fn full_grid_equals_half_grid() {
    let b = four(design(RestrictorKind::Orifice, BETA));
    let o = op(300.0, supplied(), None);
    let half = model(&b, &o, (20, 10));
    let mut spec = GridSpec::uniform(20, 10);
    spec.mid_plane_symmetry = false;
    let full = MultirecessModel::new(&b, &o, &spec, Cavitation::SwiftStieber).unwrap();
    let (s1, s2) = (
        half.at_position(0.4, 0.1).unwrap(),
        full.at_position(0.4, 0.1).unwrap(),
    );
    for i in 0..2 {
        assert_close(s2.force_n[i], s1.force_n[i], 1e-8, &format!("force {i}"));
    }
    for (a, b) in s2.recess_pressures_pa.iter().zip(&s1.recess_pressures_pa) {
        assert_close(*a, *b, 1e-8, "recess pressure");
    }
    let k1 = half.coefficients(&s1, 0.0).unwrap().stiffness_n_per_m;
    let k2 = full.coefficients(&s2, 0.0).unwrap().stiffness_n_per_m;
    matrix_close(&k2, &k1, 1e-8, "K full vs half grid");
}

/// The nonlinear force at running speed `w` (rad/s) with the recesses re-balanced, the
/// journal at `(x, y)` (units of C), from the model moved to that speed.
fn force_at_speed(m: &MultirecessModel, w: f64, x: f64, y: f64) -> [f64; 2] {
    let o = Operating {
        speed_rad_s: w,
        ..*m.operating()
    };
    m.at_operating(&o)
        .unwrap()
        .at_position(x, y)
        .unwrap()
        .force_n
}

/// The velocity columns against finite differences of the nonlinear force. The Couette
/// term of Reynolds' equation, `(Omega / 2) dh/dtheta` with `dh/dtheta = X sin - Y cos`
/// (X, Y the journal position, m), is the squeeze term `dh/dt = -X' cos - Y' sin` of the
/// velocity `(X', Y') = (Omega / 2) (Y, -X)`; over a recess too (its net Couette inflow is
/// the land film's at its edges, its squeeze the journal's `dh/dt` over its area). A change
/// `dOmega` of the speed at a fixed position is therefore, to the film and to the recess
/// balances, the velocity `(dOmega / 2) (Y, -X)`, and with `F = -K q - B q'`:
///
///     B (Y, -X)^T = -2 dF/dOmega   (recesses re-balanced; steady: no compliance term).
///
/// Checked at rest (one-sided three-point difference from Omega = 0: the rest solve and two
/// running solves at 0.5 and 1 rad/s; the capillary's force is affine in Omega there) and at
/// 300 rad/s (central, step 0.3 rad/s), capillary and orifice, at three positions (on each
/// axis one column of B, off the axes both), no cavitation (supply 2 MPa).
///
/// The two sides are different discretizations of the same term: Lund's velocity response
/// takes `dh/dt` at the nodes, the speed difference the Couette fluxes at the faces, which
/// inside a recess carry `6 DEEP_FILM` per unit length across the deep film and leave a
/// pressure variation there of order `6 DEEP_FILM arc / DEEP_FILM^3` of the pressure unit
/// (about 6e-4; the uniform recess of the Lund side has none). The difference must fall as
/// the grid is refined (20, 40, 80 nodes per land) towards that floor, and stay below 1e-3 of
/// `|B (Y, -X)|` on the finest grid. Observed (largest over the cases) 1.7e-3 / 8.2e-4 /
/// 5.5e-4 (capillary) and 1.9e-3 / 8.6e-4 / 5.7e-4 (orifice); with DEEP_FILM = 300 (a trial,
/// not kept: it costs round-off) 3.9e-4 / 1.4e-4 on the (0.3, 0) case at 40 / 80 nodes
/// against 7.6e-4 / 5.4e-4, the floor falling with the deep film.
#[test]
fn velocity_columns_equal_speed_differences() {
    for kind in [RestrictorKind::Capillary, RestrictorKind::Orifice] {
        let mut worst = Vec::new();
        for n in [20, 40, 80] {
            worst.push(speed_difference_mismatch(kind, n));
        }
        println!("{kind:?}: largest mismatch at 20, 40, 80 nodes per land: {worst:?}");
        assert!(
            worst[0] > worst[1] && worst[1] > worst[2],
            "{kind:?}: the mismatch does not fall with the grid: {worst:?}"
        );
        assert!(
            worst[2] <= 1e-3,
            "{kind:?}: mismatch {:.2e} on the finest grid",
            worst[2]
        );
    }
}

/// The largest relative mismatch of `B (Y, -X)` and `-2 dF/dOmega` over the speeds and
/// positions of [`velocity_columns_equal_speed_differences`] on `n` nodes per land.
fn speed_difference_mismatch(kind: RestrictorKind, n: usize) -> f64 {
    let m0 = model(
        &four(design(kind, BETA)),
        &op(0.0, supplied(), None),
        (n, n / 2),
    );
    let c = m0.operating().clearance_m;
    let mut worst = 0.0f64;
    for speed in [0.0, 300.0] {
        let m = m0.at_operating(&op(speed, supplied(), None)).unwrap();
        for (x, y) in [(0.3, 0.0), (0.0, 0.3), (0.25, 0.1)] {
            let s = m.at_position(x, y).unwrap();
            assert!(
                s.cavitated_fraction == 0.0,
                "cavitated: {}",
                s.cavitated_fraction
            );
            let b = m.coefficients(&s, 0.0).unwrap().damping_n_s_per_m;
            let dfdw: Vec<f64> = if speed == 0.0 {
                let (h, f0) = (0.5, s.force_n);
                let f1 = force_at_speed(&m, h, x, y);
                let f2 = force_at_speed(&m, 2.0 * h, x, y);
                (0..2)
                    .map(|i| (-3.0 * f0[i] + 4.0 * f1[i] - f2[i]) / (2.0 * h))
                    .collect()
            } else {
                let h = 1e-3 * speed;
                let fp = force_at_speed(&m, speed + h, x, y);
                let fm = force_at_speed(&m, speed - h, x, y);
                (0..2).map(|i| (fp[i] - fm[i]) / (2.0 * h)).collect()
            };
            let v = [y * c, -x * c];
            let bv: Vec<f64> = (0..2).map(|i| b[i][0] * v[0] + b[i][1] * v[1]).collect();
            let want: Vec<f64> = dfdw.iter().map(|d| -2.0 * d).collect();
            let off = (bv[0] - want[0]).hypot(bv[1] - want[1]) / want[0].hypot(want[1]);
            println!("{n} {kind:?}, speed {speed}, ({x}, {y}): B v = {bv:?}, -2 dF/dOmega = {want:?}, off {off:.2e}");
            worst = worst.max(off);
        }
    }
    worst
}

/// Closed form of the single recessed pad's impedance at rest, short-bearing limit, with
/// recess compressibility (docs/multirecess.md, "Closed form: dynamics"): `(K, B)` at
/// excitation `w` (rad/s; `w = 0`: the limit `B = Im Z / w`).
fn single_recess_impedance(o: &Operating, l: f64, alpha: f64, c_v: f64, w: f64) -> (f64, f64) {
    let (r, len, cl, mu) = (o.radius_m(), o.length_m, o.clearance_m, o.viscosity_pa_s);
    let s = (0.5 * alpha).sin();
    let kappa = r / (3.0 * mu * (1.0 - l) * len);
    let g = kappa * cl.powi(3) * alpha / (1.0 - BETA);
    let a_eff = r * len * (1.0 + l) * s;
    let a = 6.0 * kappa * BETA * PS * cl * cl * s;
    let i_rec = 0.5 * alpha + 0.5 * alpha.sin();
    let b_land = mu * r * len.powi(3) / cl.powi(3)
        * ((1.0 - l).powi(3) * i_rec / 4.0 + (std::f64::consts::PI - i_rec));
    if w == 0.0 {
        return (
            a_eff * a / g,
            a_eff * a_eff / g - a_eff * a * c_v / (g * g) + b_land,
        );
    }
    let z = Complex::new(a_eff, 0.0) * Complex::new(a, w * a_eff) / Complex::new(g, w * c_v)
        + Complex::new(0.0, w * b_land);
    (z.re, z.im / w)
}

/// The model's `(K, B)` of the single recess at `L/D = ld` at the dimensionless
/// frequencies `w c / G` (G the centred recess conductance, c = V / K_oil), with the closed
/// form's.
fn single_recess_dynamics(ld: f64, n: usize, ratios: &[f64]) -> Vec<((f64, f64), (f64, f64))> {
    let (alpha, l) = (60f64.to_radians(), 0.5);
    let b = MultirecessBearing {
        recess_count: 1,
        arc: alpha,
        length_fraction: l,
        first_center: 0.0,
        depth_m: 5e-4,
        restrictor: design(RestrictorKind::Capillary, BETA),
    };
    let mut o = op(0.0, supplied(), Some(BULK));
    o.length_m = ld * o.diameter_m;
    let mut grid = GridSpec::uniform(n, n / 8);
    grid.circumferential_clustering = 6.0;
    let m = MultirecessModel::new(&b, &o, &grid, Cavitation::SwiftStieber).unwrap();
    let s = m.at_position(0.0, 0.0).unwrap();
    let c_v = m.recess_volume_m3() / BULK;
    let kappa = o.radius_m() / (3.0 * o.viscosity_pa_s * (1.0 - l) * o.length_m);
    let g = kappa * o.clearance_m.powi(3) * alpha / (1.0 - BETA);
    ratios
        .iter()
        .map(|&q| {
            let w = q * g / c_v;
            let co = m.coefficients(&s, w).unwrap();
            let got = (co.stiffness_n_per_m[0][0], co.damping_n_s_per_m[0][0]);
            (got, single_recess_impedance(&o, l, alpha, c_v, w))
        })
        .collect()
}

/// The displacement and velocity columns of a single recess with a capillary restrictor,
/// at rest, with recess compressibility, reproduce the closed form of the recessed pad
/// (short-bearing limit, derived in docs/multirecess.md) over frequency: `w c / G` = 0, 0.3
/// and 3 (where the compliance already carries most of the recess's flow). The damping has
/// three parts: the squeeze of the recess volume and of the half-lands that drains through
/// the restrictor-land balance, the compliance's phase lag (negative), and the squeeze
/// films of the lands. As for the stiffness, the model's error is first order in L/D (the
/// circumferential flow round the recess), so the linear extrapolation from L/D = 0.05 and
/// 0.025 must meet the closed form. Tolerance 1.5 % (the stiffness test's 1 % with the
/// squeeze films' own grid error; 160 nodes per land); observed (printed) <= 0.63 % (K at
/// w c/G = 0.3), B within 0.2 %.
#[test]
fn single_recess_dynamics_match_the_closed_form() {
    let ratios = [0.0, 0.3, 3.0];
    let a = single_recess_dynamics(0.05, 160, &ratios);
    let b = single_recess_dynamics(0.025, 160, &ratios);
    for (k, q) in ratios.iter().enumerate() {
        let ((ka, ba), (kwa, bwa)) = a[k];
        let ((kb, bb), (kwb, bwb)) = b[k];
        let k_ex = 2.0 * kb / kwb - ka / kwa;
        let b_ex = 2.0 * bb / bwb - ba / bwa;
        println!(
            "w c/G = {q}: K/K_closed {:.5} (L/D 0.05), {:.5} (0.025), {k_ex:.5} (L/D -> 0); B/B_closed {:.5}, {:.5}, {b_ex:.5}",
            ka / kwa, kb / kwb, ba / bwa, bb / bwb
        );
        assert_close(
            k_ex,
            1.0,
            1.5e-2,
            &format!("K / closed form at w c/G = {q}"),
        );
        assert_close(
            b_ex,
            1.0,
            1.5e-2,
            &format!("B / closed form at w c/G = {q}"),
        );
    }
}

/// Benchmark (run with `--ignored --nocapture`): a table point, the load equilibrium of the
/// 4-recess hybrid bearing (capillary and orifice, beta 0.5, 40 x 20 per land segment,
/// 3000 rpm, 5 kN, P_s 2 MPa, compressible recesses) by Newton from the centred journal,
/// plus the coefficients at three frequencies; prints the time, the Newton closures' land
/// solves and factorizations.
#[test]
#[ignore]
fn bench_table_point() {
    let omega = 3000.0 * std::f64::consts::PI / 30.0;
    for kind in [RestrictorKind::Capillary, RestrictorKind::Orifice] {
        let m = model(
            &four(design(kind, BETA)),
            &op(omega, supplied(), Some(BULK)),
            (40, 20),
        );
        let (mut best, mut mean, reps) = (f64::INFINITY, 0.0, 10);
        let mut last = None;
        for _ in 0..reps {
            let t = std::time::Instant::now();
            let s = m
                .equilibrium(5000.0, &bearing_geometry::NewtonOptions::default())
                .unwrap();
            for f in [0.5, 1.0, 2.0] {
                m.coefficients(&s, f * omega).unwrap();
            }
            let dt = t.elapsed().as_secs_f64();
            (best, mean) = (best.min(dt), mean + dt / reps as f64);
            last = Some(s);
        }
        let s = last.unwrap();
        println!(
            "{kind:?} table point: best {:.2} ms, mean {:.2} ms, eps {:.6}, {} land solves, {} factorizations (+{} coarse), {} set updates",
            best * 1e3,
            mean * 1e3,
            s.eccentricity(),
            s.land_solves,
            s.factorizations,
            s.coarse_factorizations,
            s.set_updates
        );
    }
}

/// The supply off (`Feed::Supplied { pressure_pa: 0 }`, the line at ambient, restrictors in
/// place) at 300 rad/s, capillary (designed) and orifice (physical), four positions:
///
/// - it is the limit of the supplied bearing as `P_s -> 0` (the model moved to 1e-3 Pa by
///   `at_operating`): force within 1e-6 of its norm (the closure's changes are O(P_s));
/// - every restrictor flow equals the flow the lands take from its recess at the recess
///   pressures found (`lands_at`, an independent prescribed-pressure solve): 1e-9 of the
///   largest flow;
/// - a recess the film pressurizes returns oil to the line (`Q_R = -g P_r < 0`); a recess
///   at ambient sits there to the deep film's resolution: below `6 arc / DEEP_FILM^2` of
///   the pressure unit (the Couette pressure rise across a recess of depth `DEEP_FILM C`).
#[test]
fn supply_off_flows_balance_and_are_the_limit_of_the_supply() {
    let omega = 300.0;
    let orifice = Restrictor::Orifice {
        diameter_m: 3e-4,
        discharge_coefficient: 0.6,
        density_kg_m3: Some(870.0),
    };
    let resolution = 6.0 * 60f64.to_radians() / (model::DEEP_FILM * model::DEEP_FILM);
    for r in [design(RestrictorKind::Capillary, 0.5), orifice] {
        let b = four(r);
        let off = op(omega, Feed::Supplied { pressure_pa: 0.0 }, None);
        let m = model(&b, &off, (40, 20));
        let tiny = m
            .at_operating(&op(omega, Feed::Supplied { pressure_pa: 1e-3 }, None))
            .unwrap();
        let u = m.units();
        for (x, y) in [(0.0, 0.0), (0.5, 0.2), (0.8, 0.3), (0.3, -0.5)] {
            let s = m.at_position(x, y).unwrap();
            let t = tiny.at_position(x, y).unwrap();
            let fnorm = s.force_n[0].hypot(s.force_n[1]).max(1e-300);
            let df = (s.force_n[0] - t.force_n[0]).hypot(s.force_n[1] - t.force_n[1]);
            let pr: Vec<f64> = s
                .recess_pressures_pa
                .iter()
                .map(|p| p / u.pressure_pa)
                .collect();
            println!(
                "{r:?} ({x}, {y}): F {:?} N (P_s 1e-3 Pa: off by {:.1e}), P_r/p_u {pr:?}, Q_R {:?} m^3/s",
                s.force_n,
                df / fnorm,
                s.restrictor_flows_m3_per_s
            );
            if x.hypot(y) > 0.0 {
                assert!(
                    df <= 1e-6 * fnorm,
                    "supply off vs P_s -> 0: {df:e} N of {fnorm:e}"
                );
            }
            let lands = m.lands_at(x, y, &s.recess_pressures_pa).unwrap();
            let qmax = s
                .restrictor_flows_m3_per_s
                .iter()
                .fold(0.0f64, |a, q| a.max(q.abs()));
            for k in 0..4 {
                let (q, ql) = (s.restrictor_flows_m3_per_s[k], lands.land_flows_m3_per_s[k]);
                assert!(
                    (q - ql).abs() <= 1e-9 * qmax,
                    "recess {k}: restrictor {q:e} vs lands {ql:e}"
                );
                assert!(pr[k] >= 0.0, "recess {k} below ambient: {}", pr[k]);
                if pr[k] > resolution {
                    assert!(
                        q < 0.0,
                        "pressurized recess {k} draws {q:e} m^3/s from the line"
                    );
                }
            }
            // Some recess is at ambient at every position here (the diverging film).
            let at_ambient = pr.iter().filter(|&&p| p <= resolution).count();
            assert!(at_ambient >= 1, "no recess at ambient: {pr:?}");
        }
    }
}

/// The recess closure converges at every attitude (every 30 deg) at eps 0.75, 0.9, 0.94 and
/// 0.95 for orifices (designed, beta 0.5) and capillaries at 3000 rpm, P_s 2 MPa, 20 x 10:
/// the Newton iteration in the port pressures failed where a recess passed through the
/// supply pressure (eps 0.75, attitude 0: `P_r / P_s = 0.99997`), at the orifice's infinite
/// conductance; the closure in the square roots of the drops has no singular point there.
/// Each state is checked against an independent solve: the restrictor flows equal the flows
/// the lands take at the recess pressures found (`lands_at`), 1e-8 of the largest flow
/// (two closures to CLOSURE_TOL = 1e-9).
#[test]
fn closure_converges_up_to_eps_095() {
    let omega = 3000.0 * std::f64::consts::PI / 30.0;
    let mut through_supply = 0;
    for kind in [RestrictorKind::Orifice, RestrictorKind::Capillary] {
        let m = model(
            &four(design(kind, 0.5)),
            &op(omega, supplied(), None),
            (20, 10),
        );
        for e in [0.75, 0.9, 0.94, 0.95] {
            for a in 0..12 {
                let att = (30.0 * a as f64).to_radians();
                let s = m
                    .at_eccentricity(e, att)
                    .unwrap_or_else(|er| panic!("{kind:?} eps {e} attitude {a}x30 deg: {er}"));
                let lands = m.lands_at(s.x, s.y, &s.recess_pressures_pa).unwrap();
                let q = &s.restrictor_flows_m3_per_s;
                let qmax = q.iter().fold(0.0f64, |a, v| a.max(v.abs()));
                for k in 0..4 {
                    let d = (q[k] - lands.land_flows_m3_per_s[k]).abs();
                    assert!(
                        d <= 1e-8 * qmax,
                        "{kind:?} eps {e} att {a}: recess {k} off by {d:e}"
                    );
                }
                through_supply += s
                    .recess_pressures_pa
                    .iter()
                    .filter(|&&p| (p / PS - 1.0).abs() < 0.05)
                    .count();
            }
        }
    }
    // The sweep passes through recesses near the supply pressure (the former failures).
    assert!(through_supply > 0);
    println!("{through_supply} recess states within 5 % of the supply pressure");
}
