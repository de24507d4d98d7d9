//! The coupled Reynolds-energy iteration on one journal land (bearing_geometry::thermal).

use bearing_geometry::land::Land;
use bearing_geometry::thermal::land::BushData;
use bearing_geometry::thermal::{
    IsoGrade, LandOperating, Lubricant, PicardOptions, ThermalLand, ThermalWalls,
};
use reynolds_core::{Cavitation, Edges};

/// A 150-degree partial arc centred on the load line (x), L/D = 0.5.
fn arc() -> Land {
    Land {
        start: -75f64.to_radians(),
        end: 75f64.to_radians(),
        preload: 0.0,
        offset_angle: 0.0,
    }
}

fn operating(carry_over: f64) -> LandOperating {
    LandOperating {
        radius_m: 0.05,
        clearance_m: 75e-6,
        speed_rad_s: 3000.0 * std::f64::consts::PI / 30.0,
        x: 0.6,
        y: 0.25,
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

#[test]
fn beta_zero_reproduces_the_isoviscous_solve_and_the_global_energy_balance() {
    let tl = ThermalLand::new(arc(), 0.5, 61, 21).unwrap();
    let lub = Lubricant::exponential(0.03, 40.0, 0.0, 860.0, 2000.0, 0.13).unwrap();
    let op = operating(0.0);
    let s = tl
        .solve(
            &lub,
            &op,
            &ThermalWalls::default(),
            &PicardOptions::default(),
        )
        .unwrap();
    let h = tl.film(op.x, op.y);
    let iso = tl
        .solver()
        .solve(&h, Cavitation::SwiftStieber, &Edges::ambient(), None)
        .unwrap();
    // Exactly: the viscosity ratio is 1.0 everywhere, so the operator is the same bits.
    assert_eq!(s.pressure, iso.p);
    assert_eq!(s.force, iso.force());
    assert!(s.viscosity_ratio.iter().all(|&m| m == 1.0));
    // Adiabatic, no carry-over: the mixed outlet rise is the friction power over rho c Q.
    // Flow unit Omega R C L / 2, L = 2 R (L/D).
    let length = 2.0 * op.radius_m * 0.5;
    let q_out = s.balance.outflow * op.speed_rad_s * op.radius_m * op.clearance_m * length / 2.0;
    let rise = s.outlet_temperature_c - s.inlet_temperature_c;
    let want = s.friction_power_w / (lub.density_kg_m3 * lub.specific_heat_j_per_kg_k * q_out);
    println!(
        "beta = 0: rise {rise:.6} K, P/(rho c Q) {want:.6} K, P = {:.2} W, Q = {:.3e} m^3/s, iterations {}",
        s.friction_power_w, q_out, s.picard_iterations
    );
    assert!((rise - want).abs() < 1e-10 * want, "rise {rise} vs {want}");
    assert!(rise > 1.0, "a real temperature rise: {rise}");
    assert_eq!(s.inlet_temperature_c, 40.0);
    // beta = 0: the field T* is the same at every iteration; the first step moves by
    // omega0 = 0.7 of it, the second residual is 0.3 T*, so Aitken's rule gives omega = 1
    // and lands on T*; the third iteration confirms it: exactly 3.
    assert_eq!(s.picard_iterations, 3);
}

/// beta = 0 with carry-over: the leading-edge temperature is the mix of the supply and the
/// carried-over trailing oil, and the oil leaving the system (side flow plus the trailing
/// oil not carried over) is heated by exactly the friction power over rho c Q_supply.
#[test]
fn beta_zero_with_carry_over_mixes_and_balances_the_system() {
    let tl = ThermalLand::new(arc(), 0.5, 61, 21).unwrap();
    let lub = Lubricant::exponential(0.03, 40.0, 0.0, 860.0, 2000.0, 0.13).unwrap();
    let lambda = 0.6;
    let op = operating(lambda);
    let s = tl
        .solve(
            &lub,
            &op,
            &ThermalWalls::default(),
            &PicardOptions::default(),
        )
        .unwrap();
    let (qs, qtr, ttr) = (
        s.flow_required_m3_per_s,
        s.trailing_flow_m3_per_s,
        s.trailing_temperature_c,
    );
    let mix = (qs * 40.0 + lambda * qtr * ttr) / (qs + lambda * qtr);
    assert!(
        (s.inlet_temperature_c - mix).abs() < 1e-9,
        "{} vs {mix}",
        s.inlet_temperature_c
    );
    assert!(s.inlet_temperature_c > 40.0);
    // Everything leaving the land at T_out (flow Q_out = Q_supply + lambda Q_tr) minus the
    // carried part is what leaves the system: Q_supply at T_sys.
    let length = 2.0 * op.radius_m * 0.5;
    let q_out = s.balance.outflow * op.speed_rad_s * op.radius_m * op.clearance_m * length / 2.0;
    assert!((q_out - (qs + lambda * qtr)).abs() < 1e-9 * q_out);
    let t_sys = (q_out * s.outlet_temperature_c - lambda * qtr * ttr) / qs;
    let want = 40.0 + s.friction_power_w / (lub.density_kg_m3 * lub.specific_heat_j_per_kg_k * qs);
    println!(
        "carry-over 0.6: T_in {:.4} C, system outlet {t_sys:.6} C, 40 + P/(rho c Qs) {want:.6} C",
        s.inlet_temperature_c
    );
    assert!((t_sys - want).abs() < 1e-9 * (want - 40.0));
}

#[test]
fn vg32_land_converges_with_conducting_walls_and_balances_everywhere() {
    let tl = ThermalLand::new(arc(), 0.5, 61, 21).unwrap();
    let lub = Lubricant::iso_vg(IsoGrade::Vg32);
    let op = operating(LandOperating::DEFAULT_CARRY_OVER);
    let s = tl
        .solve(&lub, &op, &conducting(), &PicardOptions::default())
        .unwrap();
    println!(
        "VG32: {} Picard iterations, {} + {} coarse Cholesky, {} sweeps, {} LU; Tin {:.2} C Tout {:.2} C Tmax {:.2} C; P {:.1} W; Fx {:.1} N; supply {:.3e} m^3/s; bush heat {:.3} shaft heat {:.3} of dissipation",
        s.picard_iterations, s.reynolds_factorizations, s.coarse_factorizations,
        s.energy_sweeps, s.energy_factorizations, s.inlet_temperature_c, s.outlet_temperature_c, s.tmax_c,
        s.friction_power_w, s.force_n[0], s.flow_required_m3_per_s,
        s.balance.bush_heat / s.balance.dissipation, s.balance.shaft_heat / s.balance.dissipation
    );
    assert!(
        s.balance.max_residual < 1e-6,
        "node balance {}",
        s.balance.max_residual
    );
    assert!(
        s.balance.balance_error().abs() < 1e-6,
        "{}",
        s.balance.balance_error()
    );
    assert!(s.picard_iterations < 40);
    // Two solves per iteration (field, inlet response), at least two sweeps each.
    assert!(s.energy_sweeps >= 4 * s.picard_iterations);
    assert!(s.tmax_c > s.inlet_temperature_c && s.inlet_temperature_c > 40.0);
    // Hot oil is thinner: the thermal film carries less than the isoviscous one at 40 C.
    let iso = ThermalLand::new(arc(), 0.5, 61, 21).unwrap();
    let flat =
        Lubricant::exponential(lub.viscosity_pa_s(40.0), 40.0, 0.0, 860.0, 2000.0, 0.13).unwrap();
    let si = iso
        .solve(&flat, &op, &conducting(), &PicardOptions::default())
        .unwrap();
    println!("isoviscous at 40 C: Fx {:.1} N", si.force_n[0]);
    assert!(s.force_n[0].abs() < 0.9 * si.force_n[0].abs());
    // The bush surface lies between the film and ambient.
    for (b, t) in s.bush_surface_c.iter().zip(&s.temperature_c) {
        assert!(*b <= *t + 1e-9 && *b >= 25.0 - 1e-9);
    }
}

#[test]
fn thermal_land_temperature_converges_with_the_grid() {
    let lub = Lubricant::iso_vg(IsoGrade::Vg32);
    let op = operating(LandOperating::DEFAULT_CARRY_OVER);
    let grids = [(31, 11), (61, 21), (121, 41)];
    let mut tmax = Vec::new();
    let mut tout = Vec::new();
    for &(nt, nz) in &grids {
        let s = ThermalLand::new(arc(), 0.5, nt, nz)
            .unwrap()
            .solve(
                &lub,
                &op,
                &ThermalWalls::default(),
                &PicardOptions::default(),
            )
            .unwrap();
        println!(
            "{nt} x {nz}: Tmax {:.4} C, Tout {:.4} C, {} iterations",
            s.tmax_c, s.outlet_temperature_c, s.picard_iterations
        );
        tmax.push(s.tmax_c);
        tout.push(s.outlet_temperature_c);
    }
    let order = |v: &[f64]| ((v[1] - v[0]) / (v[2] - v[1])).abs().log2();
    let (ot, oo) = (order(&tmax), order(&tout));
    println!("observed order: Tmax {ot:.2}, Tout {oo:.2}");
    // First-order upwind convection (and a first-order rupture set): order near 1.
    assert!(ot > 0.7 && ot < 2.3, "Tmax order {ot}");
    assert!(oo > 0.7 && oo < 2.3, "Tout order {oo}");
    assert!(
        (tout[2] - tout[1]).abs() < 0.5,
        "fine-grid change {}",
        tout[2] - tout[1]
    );
}

#[test]
#[ignore = "exploration: Picard iterations against relaxation"]
fn picard_relaxation_scan() {
    let tl = ThermalLand::new(arc(), 0.5, 61, 21).unwrap();
    let lub = Lubricant::iso_vg(IsoGrade::Vg32);
    for carry in [0.0, 0.7] {
        for aitken in [false, true] {
            for w in [1.0, 0.9, 0.8, 0.7, 0.6, 0.5] {
                let r = tl.solve(
                    &lub,
                    &operating(carry),
                    &ThermalWalls::default(),
                    &PicardOptions {
                        relaxation: w,
                        aitken,
                        ..Default::default()
                    },
                );
                println!(
                    "carry {carry} aitken {aitken} omega {w}: {:?}",
                    r.map(|s| s.picard_iterations)
                );
            }
        }
    }
}

/// Timing of one thermal land point (run with `--ignored --nocapture`; BENCHMARKS.md).
#[test]
#[ignore = "timing"]
fn thermal_land_point_timing() {
    let lub = Lubricant::iso_vg(IsoGrade::Vg32);
    let op = operating(LandOperating::DEFAULT_CARRY_OVER);
    for (nt, nz) in [(30, 30), (61, 21)] {
        let tl = ThermalLand::new(arc(), 0.5, nt, nz).unwrap();
        let mut times = Vec::new();
        let mut last = None;
        for _ in 0..21 {
            let t0 = std::time::Instant::now();
            let s = tl
                .solve(&lub, &op, &conducting(), &PicardOptions::default())
                .unwrap();
            times.push(t0.elapsed().as_secs_f64() * 1e3);
            last = Some(s);
        }
        times.sort_by(|a, b| a.partial_cmp(b).unwrap());
        let s = last.unwrap();
        println!(
            "thermal land {nt} x {nz}: median {:.2} ms, min {:.2} ms, max {:.2} ms; {} Picard iterations, {} + {} coarse Cholesky, {} sweeps, {} LU",
            times[10], times[0], times[20], s.picard_iterations, s.reynolds_factorizations,
            s.coarse_factorizations, s.energy_sweeps, s.energy_factorizations
        );
    }
}
