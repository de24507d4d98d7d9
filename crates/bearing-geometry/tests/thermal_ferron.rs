//! A published thermal case: the plain journal bearing with one axial groove of Ferron,
//! Frene & Boncompain (1983), its measured maximum bush temperature and eccentricity
//! against the thermal equilibrium (bearing_geometry::thermal::journal). Parameters, source
//! and uncertainties in tests/data/ferron1983.txt. Nothing is fitted to the measurements:
//! the model's defaults (carry-over 0.7) and the paper's data only.

use bearing_geometry::thermal::land::BushData;
use bearing_geometry::thermal::{
    JournalOperating, Lubricant, PicardOptions, ThermalJournal, ThermalJournalSolution,
    ThermalWalls,
};
use bearing_geometry::{GridSpec, JournalBearing, Model, NewtonOptions};
use reynolds_core::Cavitation;

const DATA: &str = include_str!("data/ferron1983.txt");
const R: f64 = 0.05;
const C: f64 = 145e-6;
const LD: f64 = 0.8;
const SUPPLY_C: f64 = 40.0;
const SUPPLY_PA: f64 = 0.70e5;
const RHO: f64 = 860.0;

/// Ferron's viscosity law `mu/mu_40 = 3.287 - 3.064 (T/40) + 0.777 (T/40)^2` (T in degC).
fn ferron_mu(t_c: f64) -> f64 {
    let t = t_c / 40.0;
    0.0277 * (3.287 - 3.064 * t + 0.777 * t * t)
}

/// The Walther law through Ferron's law at 40 and 60 degC (kinematic, cSt): the ends of the
/// range the measured temperatures span (40 to 58 degC).
fn lubricant() -> Lubricant {
    let cst = |t: f64| ferron_mu(t) / RHO * 1e6;
    Lubricant::walther([(40.0, cst(40.0)), (60.0, cst(60.0))], RHO, 2000.0, 0.13).unwrap()
}

fn rows(kind: &str) -> Vec<(f64, f64, f64)> {
    DATA.lines()
        .filter(|l| !l.starts_with('#') && l.starts_with(kind))
        .map(|l| {
            let v: Vec<f64> = l
                .split(',')
                .skip(1)
                .map(|x| x.trim().parse().unwrap())
                .collect();
            (v[0], v[1], v[2])
        })
        .collect()
}

fn rad_s(rpm: f64) -> f64 {
    rpm * std::f64::consts::PI / 30.0
}

/// The bearing at `rpm` (the groove pressure is dimensionless, scaled with the speed), one
/// 18-degree groove centred 90 degrees upstream of the load line (+x).
fn solve(
    rpm: f64,
    load: f64,
    walls: &ThermalWalls,
    grid: (usize, usize),
) -> ThermalJournalSolution {
    let lub = lubricant();
    let om = rad_s(rpm);
    let p_groove = SUPPLY_PA * C * C / (lub.viscosity_pa_s(SUPPLY_C) * om * R * R);
    let bearing = JournalBearing::grooved(LD, 1, 18.0, -90.0, p_groove, 0.0, 0.5).unwrap();
    let g = GridSpec {
        mid_plane_symmetry: false,
        ..GridSpec::uniform(grid.0, grid.1)
    };
    let model = Model::new(&bearing, &g, Cavitation::SwiftStieber).unwrap();
    let op = JournalOperating {
        radius_m: R,
        clearance_m: C,
        speed_rad_s: om,
        load_n: load,
        supply_temperature_c: SUPPLY_C,
        carry_over: 0.7,
    };
    ThermalJournal::new(model)
        .unwrap()
        .solve(
            &lub,
            &op,
            walls,
            &PicardOptions::default(),
            &NewtonOptions::default(),
        )
        .unwrap()
}

/// The bush 50 mm thick (outer radius 0.10 m), steel-like 50 W/(m K), to 40 degC through
/// 80 W/(m^2 K): the paper's axial-face coefficient used for the outer cylinder, whose
/// temperature the paper prescribes instead (an approximation, stated).
fn conducting() -> ThermalWalls {
    ThermalWalls {
        shaft_balanced: false,
        shaft_temperature_c: None,
        bush: Some(BushData {
            thickness_m: 0.05,
            conductivity_w_per_m_k: 50.0,
            outer_htc_w_per_m2_k: 80.0,
            ambient_c: 40.0,
        }),
    }
}

#[test]
fn walther_fit_of_ferrons_viscosity_law() {
    let lub = lubricant();
    for t in [40.0, 45.0, 50.0, 55.0, 60.0] {
        let (w, f) = (lub.viscosity_pa_s(t), ferron_mu(t));
        println!(
            "{t} degC: Walther {w:.5} Pa s, Ferron {f:.5} Pa s, {:+.2} %",
            100.0 * (w / f - 1.0)
        );
        // Equal at 40 and 60 degC by construction; the two shapes (Walther, Ferron's
        // quadratic) part by a few per cent between (measured: -4.2 % at 50 degC), more
        // beyond (+3.5 % at 70, -11.8 % at 80 degC: above every measured temperature).
        if t == 40.0 || t == 60.0 {
            assert!((w / f - 1.0).abs() < 1e-9, "{t}: {w} vs {f}");
        }
        assert!((w / f - 1.0).abs() < 0.10, "{t}: {w} vs {f}");
    }
}

#[test]
fn ferron_frene_boncompain_1983_temperatures_and_eccentricities() {
    let grid = (90, 25);
    for (rpm, load, measured) in rows("max_bush_temperature_c") {
        for (name, walls) in [
            ("adiabatic", ThermalWalls::default()),
            ("conducting", conducting()),
        ] {
            let s = solve(rpm, load, &walls, grid);
            println!(
                "{rpm} rpm, {load} N, {name}: max bush {:.2} degC (measured {measured}, difference {:+.2} K), max film {:.2}, outlet {:.2}, e = {:.4}, {} Picard, residual {:.1e}, {} frozen nodes at pressure {:.1e}",
                s.tpad_max_c,
                s.tpad_max_c - measured,
                s.tmax_c,
                s.tout_c,
                s.point.x.hypot(s.point.y),
                s.picard_iterations,
                s.picard_residual,
                s.frozen_nodes,
                s.frozen_pressure
            );
            assert!(s.picard_residual <= 1e-9 && s.frozen_pressure <= 1e-5);
            // The measured rise over the supply is 9 K and 18 K; the computed one must be of
            // the same order (within half the measured rise plus the thermocouple's 1 K):
            // a check that the physics is right, not a fit.
            let rise = measured - SUPPLY_C;
            assert!(
                (s.tpad_max_c - measured).abs() < 0.5 * rise + 1.0,
                "{name} {rpm} rpm: {} vs {measured}",
                s.tpad_max_c
            );
        }
    }
    for (rpm, load, measured) in rows("eccentricity") {
        let s = solve(rpm, load, &conducting(), grid);
        let e = s.point.x.hypot(s.point.y);
        println!(
            "{rpm} rpm, {load} N, conducting: e = {e:.4} (measured {measured}, difference {:+.4}), max bush {:.2} degC",
            e - measured,
            s.tpad_max_c
        );
        // The clearance basis of the measurement moves it by about 0.10 (data file).
        assert!((e - measured).abs() < 0.10, "{load} N: {e} vs {measured}");
    }
}
