//! Superposition (stored responses, affine in the gains) equals the system solved with
//! the controller inside it, pressure feedback included.

use super::*;

/// Superposition is exact: the affine gain form `Z_0 + sum g_v R_v` equals the lumped system
/// solved with the controller inside it, at random frequencies and complex gains, to 1e-8;
/// and evaluating frequencies and gains performs no factorization.
#[test]
fn superposition_equals_the_controller_inside_the_system() {
    let b = rig(Mode::Active, 5.0e6);
    let (_, sol) = solve(&b, 1.0);
    let act = b.active.as_ref().unwrap();
    let dynm = ActiveDynamics::new(&sol, act, b.physical.as_ref().unwrap()).unwrap();
    let before = reynolds_core::factorizations_on_this_thread();
    let mut seed = 12345u64;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..20 {
        let w = 0.2 + 10.0 * rnd();
        let gp = 2.0e4 * (rnd() - 0.5);
        let gd = 40.0 * (rnd() - 0.5);
        let t = dynm.at_frequency(w).unwrap();
        let (fast, sat) = t.coefficients(Gains {
            p_v_per_m: gp,
            d_v_s_per_m: gd,
        });
        if sat {
            continue;
        }
        let g = nalgebra::Complex::new(gp, w * physical().speed_rad_s * gd);
        let z = dynm.impedance_with_gains(w, &[g, g]).unwrap();
        let direct = bearing_geometry::active::reduce_dense(&z, w).unwrap();
        let scale = direct
            .k
            .iter()
            .flatten()
            .chain(direct.b.iter().flatten())
            .fold(0.0f64, |s, v| s.max(v.abs()));
        for i in 0..2 {
            for j in 0..2 {
                assert!(
                    (fast.k[i][j] - direct.k[i][j]).abs() < 1e-8 * scale,
                    "k{i}{j} w {w} gp {gp} gd {gd}"
                );
                assert!(
                    (fast.b[i][j] - direct.b[i][j]).abs() < 1e-8 * scale,
                    "c{i}{j} w {w}"
                );
            }
        }
    }
    // 30 frequencies x 21 x 21 gains: no factorization.
    for f in 1..=30 {
        let t = dynm.at_frequency(0.25 * f as f64).unwrap();
        for a in 0..21 {
            for d in 0..21 {
                let _ = t.coefficients(Gains {
                    p_v_per_m: -1.5e4 + 1.5e3 * a as f64,
                    d_v_s_per_m: -20.0 + 2.0 * d as f64,
                });
            }
        }
    }
    assert_eq!(reynolds_core::factorizations_on_this_thread(), before);
}

/// Superposition against a direct solve: one complex dense linear system over every pad's
/// film unknowns, the four port pressures and the pad tilts, with the valves and the PD
/// controller inside it (the thesis's modified Reynolds equation with the gains in it), the
/// journal motion prescribed. The coefficients of the superposition path (stored responses,
/// affine in the gains) agree with it to 1e-8 at random frequencies and gains.
#[test]
fn superposition_equals_the_direct_solve_with_the_controller_inside() {
    // A coarse grid keeps the dense system small (about 600 unknowns).
    let mut b = rig(Mode::Active, 5.0e6);
    b.active.as_mut().unwrap().cells_across = 2.0;
    let model =
        TiltingPadModel::new(&b, &GridSpec::uniform(12, 7), Cavitation::SwiftStieber).unwrap();
    let sol = model.at_sommerfeld(1.0, &opts()).unwrap();
    let act = b.active.as_ref().unwrap();
    let dynm = ActiveDynamics::new(&sol, act, b.physical.as_ref().unwrap()).unwrap();
    let omega = physical().speed_rad_s;
    let mut seed = 987654321u64;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..3 {
        let w = 0.3 + 12.0 * rnd();
        let gp = 1.4e4 * (2.0 * rnd() - 1.0);
        let gd = 1.0e4 / (w * omega) * (2.0 * rnd() - 1.0);
        let t = dynm.at_frequency(w).unwrap();
        let (fast, sat) = t.coefficients(Gains {
            p_v_per_m: gp,
            d_v_s_per_m: gd,
        });
        assert!(!sat);
        let g = nalgebra::Complex::new(gp, w * omega * gd);
        let z = model.direct_active_impedance(&sol, w, &[g, g]).unwrap();
        assert_equals_direct(&fast, &z, w, 1e-8);
    }
}

/// Pressure feedback (u += G_c (P_A - P_B)) in the direct solve as well: the superposition
/// path with its own set of frequency terms per G_c agrees with the complex dense system to
/// 1e-8, and the feedback does change the coefficients.
#[test]
fn pressure_feedback_equals_the_direct_solve() {
    let mut b = rig(Mode::Active, 5.0e6);
    b.active.as_mut().unwrap().cells_across = 2.0;
    let gc = -2.0e-7;
    let lub0 = b.active.clone().unwrap();
    b.active = Some(lub0.with_pressure_gain(gc));
    let model =
        TiltingPadModel::new(&b, &GridSpec::uniform(12, 7), Cavitation::SwiftStieber).unwrap();
    let sol = model.at_sommerfeld(1.0, &opts()).unwrap();
    let ph = physical();
    let with = ActiveDynamics::new(&sol, b.active.as_ref().unwrap(), &ph).unwrap();
    let without = ActiveDynamics::new(&sol, &lub0, &ph).unwrap();
    for (w, gp, gd) in [(0.8, 6.0e3, 5.0), (3.1, -4.0e3, 2.0)] {
        let g = Gains {
            p_v_per_m: gp,
            d_v_s_per_m: gd,
        };
        let (fast, sat) = with.at_frequency(w).unwrap().coefficients(g);
        assert!(!sat);
        let gz = nalgebra::Complex::new(gp, w * ph.speed_rad_s * gd);
        let z = model.direct_active_impedance(&sol, w, &[gz, gz]).unwrap();
        assert_equals_direct(&fast, &z, w, 1e-8);
        let (plain, _) = without.at_frequency(w).unwrap().coefficients(g);
        assert!(
            (plain.k[0][0] - fast.k[0][0]).abs() > 1e-3 * fast.k[0][0].abs(),
            "G_c changes nothing"
        );
    }
}
