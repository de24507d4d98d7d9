//! The multirecess bearing with a mass-conserving (JFO) land film
//! (`MultirecessModel::new_mass_conserving`, docs/jfo-injection.md).
//!
//! - At rest the film is hydrostatic, without a cavity: JFO must equal the Reynolds model
//!   (forces, recess pressures, coefficients with compressibility at 0 and 300 rad/s) to the
//!   round-off of the deep-film operator and held ports.
//! - Running, with a cavity in the diverging lands and a film re-forming before the next
//!   recess: the coefficients (quasi-static JFO film, recesses re-balanced) must equal central
//!   differences of the nonlinear JFO forces with the closure solved at every step, in
//!   displacement and velocity (the recess closure as a function of the journal's velocity:
//!   `mass_conserving_force_moving`), for a capillary and an orifice.
//! - Mass balance: restrictor flows = recess inflow = side leakage, to 1e-8.
//! - A load equilibrium.

#![allow(clippy::needless_range_loop)]

use bearing_geometry::multirecess::*;
use bearing_geometry::{GridSpec, NewtonOptions};
use reynolds_core::Cavitation;

fn design(kind: RestrictorKind, beta: f64) -> Restrictor {
    Restrictor::Design {
        kind,
        pressure_ratio: beta,
    }
}

fn four(restrictor: Restrictor) -> MultirecessBearing {
    MultirecessBearing::four_recess_on_recess(60f64.to_radians(), 0.5, 5e-4, restrictor).unwrap()
}

fn op(speed_rad_s: f64, ps: f64, bulk: Option<f64>) -> Operating {
    Operating {
        diameter_m: 0.1,
        length_m: 0.1,
        clearance_m: 1e-4,
        viscosity_pa_s: 0.02,
        speed_rad_s,
        feed: Feed::Supplied { pressure_pa: ps },
        bulk_modulus_pa: bulk,
    }
}

const BULK: f64 = 1.5e9;
/// Round-off of the deep-film operator (`DEEP_FILM^3 = 1e6`) and the held ports (`1e12`),
/// as in tests/multirecess.rs.
const EXACT: f64 = 1e-9;

/// Coefficients at rest: the displacement responses are differences of two solves whose
/// ports differ by 1e12 times the supply scale, divided back, so the solves' round-off is
/// amplified; the JFO solves are refined once, the Reynolds ones not (observed 1.1e-9).
const REST_COEFF: f64 = 1e-8;

fn norm(k: &[[f64; 2]; 2]) -> f64 {
    k.iter().flatten().map(|v| v * v).sum::<f64>().sqrt()
}

fn max_off(a: &[[f64; 2]; 2], b: &[[f64; 2]; 2]) -> f64 {
    let mut e = 0.0f64;
    for i in 0..2 {
        for j in 0..2 {
            e = e.max((a[i][j] - b[i][j]).abs());
        }
    }
    e / norm(b)
}

fn models(b: &MultirecessBearing, o: &Operating, n: (usize, usize)) -> [MultirecessModel; 2] {
    let spec = GridSpec::uniform(n.0, n.1);
    [
        MultirecessModel::new_mass_conserving(b, o, &spec).unwrap(),
        MultirecessModel::new(b, o, &spec, Cavitation::SwiftStieber).unwrap(),
    ]
}

fn orifice() -> Restrictor {
    Restrictor::Orifice {
        diameter_m: 4e-4,
        discharge_coefficient: 0.62,
        density_kg_m3: Some(860.0),
    }
}

/// At rest (hydrostatic, no cavity) the JFO model is the Reynolds model.
#[test]
fn at_rest_equals_reynolds() {
    for r in [design(RestrictorKind::Capillary, 0.5), orifice()] {
        let [mc, re] = models(&four(r), &op(0.0, 2e6, Some(BULK)), (40, 20));
        let (x, y) = (0.3, 0.1);
        let (a, b) = (
            mc.mass_conserving_at_position(x, y).unwrap(),
            re.at_position(x, y).unwrap(),
        );
        let fscale = b.force_n[0].hypot(b.force_n[1]);
        let df = (a.force_n[0] - b.force_n[0]).hypot(a.force_n[1] - b.force_n[1]) / fscale;
        let dr = a
            .recess_pressures_pa
            .iter()
            .zip(&b.recess_pressures_pa)
            .map(|(p, q)| (p - q).abs() / 2e6)
            .fold(0.0f64, f64::max);
        println!(
            "{r:?}: force {:?} N, off by {df:.1e}; recesses off by {dr:.1e}",
            a.force_n
        );
        assert!(df < EXACT && dr < EXACT, "{r:?}");
        for w in [0.0, 300.0] {
            let (ca, cb) = (
                mc.coefficients(&a, w).unwrap(),
                re.coefficients(&b, w).unwrap(),
            );
            let (dk, db) = (
                max_off(&ca.stiffness_n_per_m, &cb.stiffness_n_per_m),
                max_off(&ca.damping_n_s_per_m, &cb.damping_n_s_per_m),
            );
            println!("  w {w}: K off by {dk:.1e}, B off by {db:.1e}");
            assert!(dk < REST_COEFF && db < REST_COEFF, "{r:?} at {w} rad/s");
        }
    }
}

/// Central differences of the nonlinear JFO force (closure at every step), displacement
/// and velocity, against the zero-frequency coefficients (incompressible recesses).
fn fd_check(m: &MultirecessModel, x: f64, y: f64, what: &str) -> f64 {
    let s = m.mass_conserving_at_position(x, y).unwrap();
    let co = m.coefficients(&s, 0.0).unwrap();
    let u = m.units();
    let c = u.length_m;
    // Step: the partition stays the same at +-d (checked), truncation O(d^2) ~ 1e-10, the
    // round-off of the refined solves ~1e-12 of the force, so ~1e-7 of K at this step.
    let d = 1e-5;
    let dv = d * u.length_m / u.time_s;
    let (mut k, mut b) = ([[0.0; 2]; 2], [[0.0; 2]; 2]);
    for j in 0..2 {
        let (dx, dy) = if j == 0 { (d, 0.0) } else { (0.0, d) };
        let sp = m
            .mass_conserving_at_position_near(x + dx, y + dy, &s)
            .unwrap();
        let sm = m
            .mass_conserving_at_position_near(x - dx, y - dy, &s)
            .unwrap();
        assert!(
            sp.cavitation_set() == s.cavitation_set() && sm.cavitation_set() == s.cavitation_set(),
            "{what}: the partition moved within +-{d} C"
        );
        let (vx, vy) = if j == 0 { (dv, 0.0) } else { (0.0, dv) };
        let fp = m
            .mass_conserving_force_moving(x, y, vx, vy, Some(&s))
            .unwrap();
        let fm = m
            .mass_conserving_force_moving(x, y, -vx, -vy, Some(&s))
            .unwrap();
        for i in 0..2 {
            k[i][j] = -(sp.force_n[i] - sm.force_n[i]) / (2.0 * d * c);
            b[i][j] = -(fp[i] - fm[i]) / (2.0 * dv);
        }
    }
    let (ek, eb) = (
        max_off(&co.stiffness_n_per_m, &k),
        max_off(&co.damping_n_s_per_m, &b),
    );
    println!(
        "{what}: cavitated {:.3}, land solves {}, factorizations {}\n  K {:.6?}\n  FD {:.6?}\n  B {:.6?}\n  FD {:.6?}\n  off by {ek:.1e} (K), {eb:.1e} (B)",
        s.cavitated_fraction,
        s.land_solves,
        s.factorizations,
        co.stiffness_n_per_m,
        k,
        co.damping_n_s_per_m,
        b
    );
    ek.max(eb)
}

/// Running with a cavity that re-forms before the next recess: coefficients = central
/// differences, capillary and orifice; the JFO film differs from Swift-Stieber there, and
/// the mass balances.
#[test]
fn running_coefficients_equal_finite_differences() {
    for r in [design(RestrictorKind::Capillary, 0.5), orifice()] {
        let [mc, re] = models(&four(r), &op(300.0, 2e5, None), (40, 20));
        let (x, y) = (0.6, 0.2);
        let err = fd_check(&mc, x, y, &format!("{r:?}"));
        assert!(
            err < 1e-7,
            "{r:?}: coefficients against differences {err:e}"
        );
        let s = mc.mass_conserving_at_position(x, y).unwrap();
        let film = mc.mass_conserving_film(&s).unwrap();
        let q = film.supply_flow_m3_per_s;
        println!(
            "  balance residual {:.1e}",
            film.film.max_balance_residual()
        );
        println!(
            "  supply {q:.6e}, recess inflow {:.6e}, side {:.6e} m^3/s, film imbalance {:.1e}, LU {}, cavities {:.1?}",
            film.recess_inflow_m3_per_s,
            film.side_flow_m3_per_s,
            film.film_imbalance,
            film.film.factored_by_lu(),
            film.cavities_deg
        );
        assert!((film.recess_inflow_m3_per_s - q).abs() < 1e-8 * q.abs());
        assert!((film.side_flow_m3_per_s - q).abs() < 1e-8 * q.abs());
        assert!(film.film_imbalance.abs() < 1e-10);
        assert!(film.film.factored_by_lu(), "a film re-forms inside");
        let rs = re.at_position(x, y).unwrap();
        let df = (s.force_n[0] - rs.force_n[0]).hypot(s.force_n[1] - rs.force_n[1])
            / rs.force_n[0].hypot(rs.force_n[1]);
        println!(
            "  force JFO {:.6?}, Swift-Stieber {:.6?} ({df:.2e} apart); supply JFO {q:.6e}, SS {:.6e}",
            s.force_n,
            rs.force_n,
            rs.supply_flow_m3_per_s()
        );
        assert!(df > 1e-4, "the models differ where a film re-forms");
    }
}

/// At rest, displacement differences of the JFO model (velocity: the Reynolds model's,
/// which `at_rest_equals_reynolds` equals).
#[test]
fn at_rest_stiffness_equals_finite_differences() {
    let [mc, _] = models(
        &four(design(RestrictorKind::Capillary, 0.5)),
        &op(0.0, 2e6, None),
        (40, 20),
    );
    let (x, y) = (0.25, 0.1);
    let s = mc.mass_conserving_at_position(x, y).unwrap();
    let k = mc.coefficients(&s, 0.0).unwrap().stiffness_n_per_m;
    // As tests/multirecess.rs: step 1e-3 C (the rest solves' round-off is amplified by the
    // ports at 1e12 times the supply), tolerance 2e-6 of the norm.
    let (d, c) = (1e-3, mc.operating().clearance_m);
    let mut fd = [[0.0; 2]; 2];
    for j in 0..2 {
        let (dx, dy) = if j == 0 { (d, 0.0) } else { (0.0, d) };
        let p = mc.mass_conserving_at_position(x + dx, y + dy).unwrap();
        let q = mc.mass_conserving_at_position(x - dx, y - dy).unwrap();
        for i in 0..2 {
            fd[i][j] = -(p.force_n[i] - q.force_n[i]) / (2.0 * d * c);
        }
    }
    let e = max_off(&k, &fd);
    println!("at rest: K {k:.6?}\n  FD {fd:.6?}, off by {e:.1e}");
    assert!(e < 2e-6);
}

/// The mass-conserving equilibrium for a load at speed balances it.
#[test]
fn equilibrium_balances_the_load() {
    let [mc, re] = models(
        &four(design(RestrictorKind::Capillary, 0.5)),
        &op(300.0, 2e5, None),
        (40, 20),
    );
    let opts = NewtonOptions::default();
    let load = 3000.0;
    let s = mc.mass_conserving_equilibrium(load, &opts).unwrap();
    let rs = re.equilibrium(load, &opts).unwrap();
    let res = (s.force_n[0] + load).hypot(s.force_n[1]) / load;
    println!(
        "JFO eps {:.5}, attitude {:.3} deg, residual {res:.1e}, land solves {}, factorizations {} (+{} cold); Reynolds eps {:.5}, attitude {:.3} deg",
        s.eccentricity(),
        s.attitude().to_degrees(),
        s.land_solves,
        s.factorizations,
        s.coarse_factorizations,
        rs.eccentricity(),
        rs.attitude().to_degrees()
    );
    assert!(res < 1e-8);
    let film = mc.mass_conserving_film(&s).unwrap();
    let q = film.supply_flow_m3_per_s;
    assert!((film.side_flow_m3_per_s - q).abs() < 1e-8 * q.abs());
}

/// Benchmark (ignored; `cargo test --release -p bearing-geometry --test multirecess_jfo --
/// --ignored --nocapture bench`): one 4-recess hybrid point, 40 x 20 nodes per land segment,
/// with JFO and with Reynolds in the same run: the point of tests/multirecess.rs's
/// `bench_hybrid_point` (beta 0.5, P_s 2 MPa, 300 rad/s, compressible recesses, eps 0.5 at
/// 0.6 rad: closure plus coefficients at one frequency, cold and warm from a point 0.01 rad
/// away), the same at P_s 0.2 MPa (a cavity re-forming in the lands), and a load equilibrium
/// (3000 rpm, 5 kN, P_s 2 MPa) plus coefficients at three frequencies.
#[test]
#[ignore]
fn bench_jfo_point() {
    let reps = 10;
    let best = |f: &mut dyn FnMut() -> MultirecessSolution| {
        let mut dt = f64::INFINITY;
        let mut last = None;
        for _ in 0..reps {
            let t = std::time::Instant::now();
            last = Some(f());
            dt = dt.min(t.elapsed().as_secs_f64());
        }
        (dt * 1e3, last.unwrap())
    };
    for kind in [RestrictorKind::Capillary, RestrictorKind::Orifice] {
        for ps in [2e6, 2e5] {
            let ms = models(
                &four(design(kind, 0.5)),
                &op(300.0, ps, Some(BULK)),
                (40, 20),
            );
            for (name, m) in ["JFO", "Reynolds"].iter().zip(&ms) {
                let jfo = m.is_mass_conserving();
                let at = |x: f64, y: f64, near: Option<&MultirecessSolution>| match (jfo, near) {
                    (true, None) => m.mass_conserving_at_position(x, y).unwrap(),
                    (true, Some(n)) => m.mass_conserving_at_position_near(x, y, n).unwrap(),
                    (false, None) => m.at_position(x, y).unwrap(),
                    (false, Some(n)) => m.at_position_near(x, y, n).unwrap(),
                };
                let (cold, s) = best(&mut || {
                    let s = at(0.5 * 0.6f64.cos(), 0.5 * 0.6f64.sin(), None);
                    m.coefficients(&s, 300.0).unwrap();
                    s
                });
                let (warm, n) = best(&mut || {
                    let n = at(0.5 * 0.61f64.cos(), 0.5 * 0.61f64.sin(), Some(&s));
                    m.coefficients(&n, 300.0).unwrap();
                    n
                });
                println!(
                    "{kind:?}, P_s {ps:.0e} Pa, {name}: cold {cold:.2} ms ({} land solves, {} factorizations +{} cold start), warm {warm:.2} ms ({} / {}), cavitated {:.3}",
                    s.land_solves, s.factorizations, s.coarse_factorizations,
                    n.land_solves, n.factorizations, s.cavitated_fraction
                );
            }
        }
        let omega = 3000.0 * std::f64::consts::PI / 30.0;
        let ms = models(
            &four(design(kind, 0.5)),
            &op(omega, 2e6, Some(BULK)),
            (40, 20),
        );
        for (name, m) in ["JFO", "Reynolds"].iter().zip(&ms) {
            let (t, s) = best(&mut || {
                let o = NewtonOptions::default();
                let s = if m.is_mass_conserving() {
                    m.mass_conserving_equilibrium(5000.0, &o).unwrap()
                } else {
                    m.equilibrium(5000.0, &o).unwrap()
                };
                for f in [0.5, 1.0, 2.0] {
                    m.coefficients(&s, f * omega).unwrap();
                }
                s
            });
            println!(
                "{kind:?} table point (3000 rpm, 5 kN), {name}: {t:.2} ms, eps {:.6}, {} land solves, {} factorizations (+{} cold start)",
                s.eccentricity(), s.land_solves, s.factorizations, s.coarse_factorizations
            );
        }
    }
}
