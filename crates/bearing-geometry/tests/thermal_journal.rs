//! Thermal equilibrium of a whole fixed-geometry journal bearing
//! (bearing_geometry::thermal::journal): beta = 0 against the isoviscous model, the energy
//! balance and the groove mixing at every point, grid convergence, and the frozen-temperature
//! coefficients against central differences of the equilibrium's forces.

use bearing_geometry::thermal::land::BushData;
use bearing_geometry::thermal::{
    IsoGrade, JournalOperating, Lubricant, PicardOptions, ThermalJournal, ThermalWalls,
};
use bearing_geometry::{GridSpec, JournalBearing, Model, NewtonOptions};
use reynolds_core::Cavitation;

/// Two 20-degree axial grooves at the horizontal split (90 and 270 deg from the load line x),
/// L/D = 0.5, D = 100 mm, C = 0.1 mm.
fn bearing() -> JournalBearing {
    JournalBearing::grooved(0.5, 2, 20.0, 90.0, 0.0, 0.0, 0.5).unwrap()
}

fn grid(nt: usize, nz: usize) -> GridSpec {
    GridSpec {
        mid_plane_symmetry: false,
        ..GridSpec::uniform(nt, nz)
    }
}

fn thermal(nt: usize, nz: usize) -> ThermalJournal {
    let model = Model::new(&bearing(), &grid(nt, nz), Cavitation::SwiftStieber).unwrap();
    ThermalJournal::new(model).unwrap()
}

fn operating(load_n: f64, carry_over: f64) -> JournalOperating {
    JournalOperating {
        radius_m: 0.05,
        clearance_m: 1e-4,
        speed_rad_s: 3000.0 * std::f64::consts::PI / 30.0,
        load_n,
        supply_temperature_c: 40.0,
        carry_over,
    }
}

fn conducting() -> ThermalWalls {
    ThermalWalls {
        shaft_balanced: false,
        shaft_temperature_c: Some(55.0),
        bush: Some(BushData {
            thickness_m: 0.02,
            conductivity_w_per_m_k: 50.0,
            outer_htc_w_per_m2_k: 50.0,
            ambient_c: 25.0,
        }),
    }
}

fn rho_c(lub: &Lubricant) -> f64 {
    lub.density_kg_m3 * lub.specific_heat_j_per_kg_k
}

#[test]
fn beta_zero_gives_the_isoviscous_coefficients_and_the_global_energy_balance() {
    let tj = thermal(40, 21);
    let lub = Lubricant::exponential(0.03, 40.0, 0.0, 860.0, 2000.0, 0.13).unwrap();
    let op = operating(5000.0, 0.7);
    let newton = NewtonOptions::default();
    let s = tj
        .solve(
            &lub,
            &op,
            &ThermalWalls::default(),
            &PicardOptions::default(),
            &newton,
        )
        .unwrap();
    assert!(s
        .lands
        .iter()
        .all(|l| l.viscosity_ratio.iter().all(|&m| m == 1.0)));
    // The same position on the isoviscous model: the same bits.
    let (iso, _) = tj.model().at_position(s.point.x, s.point.y, None).unwrap();
    assert_eq!(s.point.force, iso.force);
    assert_eq!(s.point.stiffness, iso.stiffness);
    assert_eq!(s.point.damping, iso.damping);
    assert_eq!(s.point.friction, iso.friction);
    assert!((s.point.flow_in - iso.flow_in).abs() < 1e-12 * iso.flow_in);
    // And the isoviscous equilibrium for the same load: the same journal position to the
    // Newton tolerance (1e-9 relative force residual).
    let w = iso.force[0].hypot(iso.force[1]);
    let eq = tj
        .model()
        .at_sommerfeld(2.0 / (std::f64::consts::PI * w), &newton)
        .unwrap();
    let de = (eq.x - s.point.x).hypot(eq.y - s.point.y);
    assert!(de < 1e-7, "position differs by {de}");
    // Adiabatic: the oil leaving the bearing carries all the friction power,
    // rise = P / (rho c Q_supply).
    let rise = s.tout_c - op.supply_temperature_c;
    let want = s.friction_power_w / (rho_c(&lub) * s.flow_required_m3_per_s);
    println!(
        "beta = 0: e = {:.5}, rise {rise:.6} K, P/(rho c Q) {want:.6} K, P = {:.2} W, Q = {:.4e} m^3/s, {} Picard iterations",
        s.point.x.hypot(s.point.y),
        s.friction_power_w,
        s.flow_required_m3_per_s,
        s.picard_iterations
    );
    assert!((rise - want).abs() < 1e-9 * want, "rise {rise} vs {want}");
    assert!(rise > 1.0);
    // The shaft's friction power (torque, the full-width friction integral, times speed)
    // is the dissipation plus the cavitated regions' undissipated Couette shear (the same
    // integrals discretized differently).
    let (r, c, om) = (op.radius_m, op.clearance_m, op.speed_rad_s);
    let area = r * (2.0 * r * 0.5) / 2.0;
    let shaft = s.point.friction * s.mu_ref_pa_s * om * om * r * r / c * area;
    let film = s.friction_power_w + s.cavity_shear_w;
    println!(
        "dissipation {:.4} W + cavity shear {:.4} W = {film:.4} W, shaft friction {shaft:.4} W, rel {:.2e}",
        s.friction_power_w,
        s.cavity_shear_w,
        (shaft - film) / shaft
    );
    assert!((shaft - film).abs() < 2e-3 * shaft);
    assert!(s.cavity_shear_w > 0.0);
}

/// The balances of one converged point, to `tol` relative.
fn check_balances(
    lub: &Lubricant,
    op: &JournalOperating,
    s: &bearing_geometry::thermal::ThermalJournalSolution,
    tol: f64,
) {
    let n = s.lands.len();
    for (k, l) in s.lands.iter().enumerate() {
        let b = &l.balance;
        assert!(
            b.max_residual < tol,
            "land {k}: control-volume residual {}",
            b.max_residual
        );
        assert!(
            b.balance_error().abs() < tol,
            "land {k}: balance {}",
            b.balance_error()
        );
        // Mixing at the groove ahead of land k.
        let prev = &s.lands[(k + n - 1) % n]; // numbered in the direction of rotation
        let mixed = (l.carried_m3_per_s * prev.trailing_temperature_c
            + l.supply_m3_per_s * op.supply_temperature_c)
            / l.inflow_m3_per_s;
        assert!(
            (mixed - l.inlet_temperature_c).abs() < 1e-9 * (s.tmax_c - op.supply_temperature_c),
            "land {k}: inlet {} vs mix {mixed}",
            l.inlet_temperature_c
        );
        assert!(l.carried_m3_per_s <= op.carry_over * prev.trailing_m3_per_s * (1.0 + 1e-12));
    }
    // Global: dissipation = heat carried away by the oil leaving + conducted to the walls.
    let carried = rho_c(lub) * s.flow_required_m3_per_s * (s.tout_c - op.supply_temperature_c);
    let total = carried + s.shaft_heat_w + s.bush_heat_w;
    let err = (total - s.friction_power_w) / s.friction_power_w;
    println!(
        "P = {:.3} W: oil {carried:.3} W, shaft {:.3} W, bush {:.3} W, relative error {err:.2e}",
        s.friction_power_w, s.shaft_heat_w, s.bush_heat_w
    );
    assert!(err.abs() < tol);
}

#[test]
fn energy_balance_and_mixing_hold_at_every_point() {
    let tj = thermal(40, 21);
    let lub = Lubricant::iso_vg(IsoGrade::Vg32);
    let newton = NewtonOptions::default();
    for (load, walls) in [
        (2000.0, ThermalWalls::default()),
        (10000.0, ThermalWalls::default()),
        (5000.0, conducting()),
    ] {
        let op = operating(load, 0.7);
        let s = tj
            .solve(&lub, &op, &walls, &PicardOptions::default(), &newton)
            .unwrap();
        println!(
            "{load} N, conducting {}: e = {:.4}, Tmax {:.3}, Tpad {:.3}, Tout {:.3} C, mu_eff {:.5} Pa s, {} Picard, {} factorizations, {} sweeps, {} LU",
            walls.bush.is_some(),
            s.point.x.hypot(s.point.y),
            s.tmax_c,
            s.tpad_max_c,
            s.tout_c,
            s.effective_viscosity_pa_s,
            s.picard_iterations,
            s.reynolds_factorizations,
            s.energy_sweeps,
            s.energy_factorizations
        );
        check_balances(&lub, &op, &s, 1e-6);
        // The load is carried: the frozen equilibrium's force balances it.
        let scale = s.mu_ref_pa_s * op.speed_rad_s * 0.05f64.powi(2) / 1e-8 * 0.05 * 0.05 / 2.0;
        let f = [s.point.force[0] * scale, s.point.force[1] * scale];
        assert!((f[0] + load).hypot(f[1]) < 1e-8 * load, "force {f:?}");
        // Hotter than the supply, cooler viscosity; the bush surface never hotter than the film.
        assert!(s.tmax_c > s.tout_c && s.tout_c > op.supply_temperature_c);
        assert!(s.effective_viscosity_pa_s < s.mu_ref_pa_s);
        assert!(s.tpad_max_c <= s.tmax_c + 1e-9);
        if walls.bush.is_some() {
            assert!(s.bush_heat_w > 0.0 && s.tpad_max_c < s.tmax_c);
        }
    }
}

#[test]
fn coefficients_equal_central_differences_of_the_frozen_equilibrium_forces() {
    let tj = thermal(40, 21);
    let lub = Lubricant::iso_vg(IsoGrade::Vg32);
    let op = operating(5000.0, 0.7);
    let s = tj
        .solve(
            &lub,
            &op,
            &conducting(),
            &PicardOptions::default(),
            &NewtonOptions::default(),
        )
        .unwrap();
    let (x, y) = (s.point.x, s.point.y);
    let d = 1e-5;
    let f = |x: f64, y: f64| s.frozen.at_position(x, y, None).unwrap().0.force;
    let k = s.point.stiffness;
    let norm = k.iter().flatten().fold(0.0f64, |a, b| a.max(b.abs()));
    let mut worst = 0.0f64;
    for (j, (dx, dy)) in [(d, 0.0), (0.0, d)].into_iter().enumerate() {
        let (fp, fm) = (f(x + dx, y + dy), f(x - dx, y - dy));
        for i in 0..2 {
            let fd = -(fp[i] - fm[i]) / (2.0 * d);
            worst = worst.max((fd - k[i][j]).abs() / norm);
        }
    }
    println!("stiffness {k:?}, worst central-difference deviation {worst:.2e} of the largest");
    assert!(worst < 1e-5, "deviation {worst}");
    // The viscosity is not isoviscous: the frozen model differs from the isoviscous one.
    let (iso, _) = tj.model().at_position(x, y, None).unwrap();
    assert!((iso.stiffness[0][0] - k[0][0]).abs() > 0.05 * k[0][0].abs());
}

#[test]
fn temperature_field_converges_with_the_grid() {
    let lub = Lubricant::iso_vg(IsoGrade::Vg32);
    let op = operating(5000.0, 0.7);
    let mut tmax = Vec::new();
    let mut tout = Vec::new();
    let mut ecc = Vec::new();
    for (nt, nz) in [(40, 17), (80, 33), (160, 65)] {
        let s = thermal(nt, nz)
            .solve(
                &lub,
                &op,
                &ThermalWalls::default(),
                &PicardOptions::default(),
                &NewtonOptions::default(),
            )
            .unwrap();
        println!(
            "{nt} x {nz}: Tmax {:.4} C, Tout {:.4} C, e {:.5}, {} Picard",
            s.tmax_c,
            s.tout_c,
            s.point.x.hypot(s.point.y),
            s.picard_iterations
        );
        println!(
            "  residual {:.2e}, {} frozen nodes at pressure {:.2e}",
            s.picard_residual, s.frozen_nodes, s.frozen_pressure
        );
        assert!(s.picard_residual <= 1e-9 && s.frozen_pressure <= 1e-5);
        tmax.push(s.tmax_c);
        tout.push(s.tout_c);
        ecc.push(s.point.x.hypot(s.point.y));
    }
    for (what, v) in [("Tmax", &tmax), ("Tout", &tout), ("e", &ecc)] {
        let (d1, d2) = (v[1] - v[0], v[2] - v[1]);
        let order = (d1 / d2).abs().log2();
        println!("{what}: differences {d1:.4e}, {d2:.4e}, observed order {order:.2}");
        assert!(
            d2.abs() < 0.75 * d1.abs(),
            "{what} does not converge: {v:?}"
        );
        assert!(order > 0.5, "{what}: order {order}");
    }
}

/// At 4000 rpm and 8000 N on 30 x 15 nodes two nodes next to the bearing ends, on the
/// unloaded land's reformation, used to toggle between full film and rupture: cavitated,
/// the full-width Couette shear heated the little oil left (film fraction 0.40) to 6.03
/// (units of the temperature scale); reformed, 3.85: the temperature had no fixed point.
/// With the striated film shearing in proportion to its oil, every grid reaches the
/// tolerance plainly (no halving), the balances hold, and T_max rises with the grid.
#[test]
fn the_formerly_toggling_point_converges_plainly_on_every_grid() {
    let lub = Lubricant::iso_vg(IsoGrade::Vg32);
    let mut op = operating(8000.0, 0.7);
    op.speed_rad_s = 4000.0 * std::f64::consts::PI / 30.0;
    let mut tmax = Vec::new();
    for (nt, nz) in [(22, 11), (30, 15), (40, 20)] {
        let s = thermal(nt, nz)
            .solve(
                &lub,
                &op,
                &conducting_no_shaft(),
                &PicardOptions::default(),
                &NewtonOptions::default(),
            )
            .unwrap();
        println!(
            "{nt} x {nz}: {} iterations, residual {:.2e}, {} frozen nodes at pressure {:.2e}, Tmax {:.3} C",
            s.picard_iterations, s.picard_residual, s.frozen_nodes, s.frozen_pressure, s.tmax_c
        );
        check_balances(&lub, &op, &s, 1e-6);
        assert!(s.picard_residual < 1e-9 && s.frozen_nodes == 0);
        tmax.push(s.tmax_c);
    }
    assert!(tmax[0] < tmax[1] && tmax[1] < tmax[2], "{tmax:?}");
}

fn conducting_no_shaft() -> ThermalWalls {
    ThermalWalls {
        shaft_balanced: false,
        shaft_temperature_c: None,
        ..conducting()
    }
}

/// Benchmark (BENCHMARKS.md, 2026-12-15): one thermal point of the two-groove bearing at
/// 40 x 20 nodes per land (VG32, 3000 rpm, 5 kN, adiabatic and conducting), against the
/// isoviscous equilibrium on the same grid. Run with
/// `cargo test --release -p bearing-geometry --test thermal_journal bench -- --ignored --nocapture`.
#[test]
#[ignore]
fn bench_thermal_point_40x20_per_land() {
    use std::time::Instant;
    let tj = thermal(40, 20);
    let lub = Lubricant::iso_vg(IsoGrade::Vg32);
    let op = operating(5000.0, 0.7);
    let newton = NewtonOptions::default();
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let reps = 21;
    let iso: Vec<f64> = (0..reps)
        .map(|_| {
            let t = Instant::now();
            let s = tj.model().at_sommerfeld(0.3, &newton).unwrap();
            std::hint::black_box(s);
            t.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    println!(
        "isoviscous equilibrium (S = 0.3): median {:.2} ms",
        median(iso)
    );
    for (name, walls) in [
        ("adiabatic", ThermalWalls::default()),
        ("conducting", conducting()),
    ] {
        let mut times = Vec::new();
        let mut last = None;
        for _ in 0..reps {
            let t = Instant::now();
            let s = tj
                .solve(&lub, &op, &walls, &PicardOptions::default(), &newton)
                .unwrap();
            times.push(t.elapsed().as_secs_f64() * 1e3);
            last = Some(s);
        }
        let s = last.unwrap();
        println!(
            "thermal point, {name}: median {:.2} ms over {reps}; {} Picard iterations, {} Cholesky factorizations, {} energy sweeps, {} energy LU",
            median(times),
            s.picard_iterations,
            s.reynolds_factorizations,
            s.energy_sweeps,
            s.energy_factorizations
        );
    }
}

/// A shaft at the uniform temperature of zero net heat: the net heat is zero, the
/// temperature lies inside the film's range, the balances hold, and a shaft given that
/// temperature reproduces the point (an independent solve; measured: T_max 60.1569 against
/// 60.1567 degC, the given shaft takes -3.4e-3 W of 868 W).
#[test]
fn a_balanced_shaft_takes_no_net_heat() {
    let tj = thermal(40, 21);
    let lub = Lubricant::iso_vg(IsoGrade::Vg32);
    let op = operating(5000.0, 0.7);
    let balanced = ThermalWalls {
        shaft_balanced: true,
        shaft_temperature_c: None,
        ..conducting()
    };
    let (p, n) = (PicardOptions::default(), NewtonOptions::default());
    let s = tj.solve(&lub, &op, &balanced, &p, &n).unwrap();
    let ts = s.shaft_temperature_c.unwrap();
    let tmin = s
        .lands
        .iter()
        .flat_map(|l| l.temperature_c.iter().copied())
        .fold(f64::MAX, f64::min);
    println!(
        "balanced shaft {ts:.4} degC (film {tmin:.3} to {:.3}), shaft heat {:.3e} W of {:.3} W, bush {:.3} W, Tmax {:.4}, {} Picard",
        s.tmax_c, s.shaft_heat_w, s.friction_power_w, s.bush_heat_w, s.tmax_c, s.picard_iterations
    );
    assert!(s.shaft_heat_w.abs() < 1e-9 * s.friction_power_w);
    assert!(ts > tmin && ts < s.tmax_c);
    check_balances(&lub, &op, &s, 1e-6);
    let given = ThermalWalls {
        shaft_balanced: false,
        shaft_temperature_c: Some(ts),
        ..conducting()
    };
    let g = tj.solve(&lub, &op, &given, &p, &n).unwrap();
    println!(
        "shaft given {ts:.4} degC: Tmax {:.4}, shaft heat {:.3e} W, {} Picard, residual {:.2e} / {:.2e}, frozen nodes {} / {}",
        g.tmax_c, g.shaft_heat_w, g.picard_iterations, s.picard_residual, g.picard_residual, s.frozen_nodes, g.frozen_nodes
    );
    // Both points converge to the Picard tolerance (1e-9 of the rise); the two solves reach
    // their fixed points from different iterates.
    assert!((g.tmax_c - s.tmax_c).abs() < 1e-4 * (s.tmax_c - 40.0));
    assert!(g.shaft_heat_w.abs() < 1e-4 * g.friction_power_w);
    // Refused: both a temperature and the balance.
    let both = ThermalWalls {
        shaft_balanced: true,
        ..conducting()
    };
    assert!(tj.solve(&lub, &op, &both, &p, &n).is_err());
}
