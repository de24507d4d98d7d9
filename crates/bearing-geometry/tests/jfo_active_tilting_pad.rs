//! Issue 14: mass-conserving (JFO) cavitation on actively lubricated tilting-pad journal
//! bearings (docs/jfo-tilting-pad.md, "Active lubrication"): orifices on the pads fed by
//! servo valves (`configs/active_tpjb_4pad_lbp.toml`) and hydraulic chambers
//! (`configs/active_tpjb_4pad_chamber.toml`). No published JFO coefficients exist; the checks
//! are exact properties and independent computations of our own.

use bearing_geometry::active::ActiveDynamics;
use bearing_geometry::actuation::{ActiveLubrication, Gains, Mode, OrificeSite, ValveLine};
use bearing_geometry::{
    GridSpec, NewtonOptions, Physical, Pivot, TiltingPadBearing, TiltingPadModel,
    TiltingPadSolution,
};
use reynolds_core::Cavitation;
use servo::{Lap, LinearRange, ServoValve};
use std::f64::consts::PI;

/// The bearing of configs/active_tpjb_4pad_lbp.toml (4 pads LBP, 80 deg, preload 0.25, an
/// orifice mid-pad, two valves on the 45 and 135 degree axes) supplied at `supply_pa`.
fn lbp_rig(supply_pa: f64) -> TiltingPadBearing {
    let mut b =
        TiltingPadBearing::equal_pads(0.5, 4, 80.0, 0.5, 0.25, 45.0, Pivot::Rigid, 0.0, 0.0)
            .unwrap();
    b.physical = Some(Physical {
        radius_m: 0.05,
        length_m: 0.05,
        clearance_m: 5.556e-5,
        pad_thickness_m: 0.015,
        viscosity_pa_s: 0.03,
        speed_rad_s: 2400.0 / 60.0 * 2.0 * PI,
    });
    let valve = ServoValve::new(
        4.0e-5,
        2.0 * PI * 400.0,
        0.7,
        2.0e-12,
        Lap::UnderLapped {
            leakage_m3_per_s_per_pa: 1.0e-12,
            supply_pressure_pa: supply_pa,
        },
    )
    .unwrap();
    let line = |axis_deg: f64, pad_a: usize, pad_b: usize| ValveLine {
        valve,
        axis_deg,
        sensor_axis_deg: None,
        pad_a,
        pad_b,
        line_capacitance_m3_per_pa: 0.0,
        gain_scale: 1.0,
        pressure_gain_v_per_pa: 0.0,
    };
    b.active = Some(ActiveLubrication {
        orifices: (0..4)
            .map(|pad| OrificeSite {
                pad,
                position: 0.5,
                zbar: 0.0,
                diameter_m: 2.0e-3,
                length_m: 2.0e-2,
            })
            .collect(),
        valves: vec![line(45.0, 0, 2), line(135.0, 1, 3)],
        mode: Mode::Active,
        cells_across: 4.0,
        range: LinearRange::thesis(5.556e-5).unwrap(),
        chambers: false,
    });
    b
}

fn opts(tolerance: f64) -> NewtonOptions {
    NewtonOptions {
        tolerance,
        max_iterations: 100,
        ..NewtonOptions::default()
    }
}

fn state(s: &TiltingPadSolution) -> Vec<f64> {
    let mut u = vec![s.x, s.y];
    for (i, t) in s.tilts.iter().enumerate() {
        u.push(*t);
        if s.pad_blocks[i].1 == 2 {
            u.push(s.radial[i]);
        }
    }
    u
}

fn max_abs(m: &nalgebra::DMatrix<f64>) -> f64 {
    m.iter().fold(0.0f64, |a, v| a.max(v.abs()))
}

/// Every pad film of `m` at `sol` balances its mass: leading-edge inflow + port inflow =
/// trailing outflow + side leakage, to 1e-8 of its gross boundary flow; returns the worst.
fn mass_balance(m: &TiltingPadModel, sol: &TiltingPadSolution) -> f64 {
    let films = m.mass_conserving_pad_films(sol).unwrap();
    let worst = films
        .iter()
        .map(|f| f.relative_imbalance().abs())
        .fold(0.0f64, f64::max);
    assert!(worst < 1e-8, "mass balance {worst:e}");
    worst
}

/// The reduced active coefficients (gains by superposition) of an equilibrium at `freqs`
/// for each gain pair: rows of the table.
fn active_rows(sol: &TiltingPadSolution, b: &TiltingPadBearing, freqs: &[f64]) -> Vec<[f64; 8]> {
    let lub = b.active.as_ref().unwrap();
    let ph = b.physical.as_ref().unwrap();
    let dynm = ActiveDynamics::new(sol, lub, ph).unwrap();
    let mut out = Vec::new();
    for &f in freqs {
        let t = dynm.at_frequency(f).unwrap();
        for (gp, gd) in [(0.0, 0.0), (1.5e4, 20.0), (-7.5e3, 0.0)] {
            let g = vec![
                Gains {
                    p_v_per_m: gp,
                    d_v_s_per_m: gd,
                };
                lub.valves.len()
            ];
            let (r, _) = t.coefficients_per_valve(&g);
            out.push([
                r.k[0][0], r.k[0][1], r.k[1][0], r.k[1][1], r.b[0][0], r.b[0][1], r.b[1][0],
                r.b[1][1],
            ]);
        }
    }
    out
}

/// (a) Where no film re-forms inside a pad, JFO equals Swift-Stieber: the active 4-pad LBP
/// bearing (30 x 30 per pad) at S 2 and 1, supply 2 and 10 MPa. Every pad's JFO film is
/// factored by the Cholesky path (asserted): the orifice sits in the full film and the
/// cavities run into the trailing edges. Both equilibria to Newton tolerance 1e-10 from their
/// own iterations: journal and tilts within 1e-8, port pressures and flows within 1e-8
/// relative, and every coefficient of the gain/frequency rows (w = 0.5, 1, 2, 4; gains
/// (G_P, G_D) = (0, 0), (1.5e4, 20), (-7.5e3, 0)) within 1e-8 of its matrix's largest entry.
#[test]
fn jfo_equals_swift_stieber_where_no_film_reforms() {
    let g = GridSpec::uniform(30, 30);
    let freqs = [0.5, 1.0, 2.0, 4.0];
    for ps in [2e6, 1e7] {
        let b = lbp_rig(ps);
        let ss = TiltingPadModel::new(&b, &g, Cavitation::SwiftStieber).unwrap();
        let jf = TiltingPadModel::new_mass_conserving(&b, &g).unwrap();
        for s in [2.0, 1.0] {
            let a = ss.at_sommerfeld(s, &opts(1e-10)).unwrap();
            let j = jf.at_sommerfeld(s, &opts(1e-10)).unwrap();
            let films = jf.mass_conserving_pad_films(&j).unwrap();
            assert!(films.iter().all(|f| !f.factored_by_lu()), "ps {ps} S {s}");
            let mut d = (a.x - j.x).abs().max((a.y - j.y).abs());
            for (ta, tj) in a.tilts.iter().zip(&j.tilts) {
                d = d.max((ta - tj).abs());
            }
            let (pa, pj) = (a.ports.as_ref().unwrap(), j.ports.as_ref().unwrap());
            let mut dp: f64 = 0.0;
            for k in 0..pa.pressures.len() {
                dp = dp.max((pa.pressures[k] - pj.pressures[k]).abs() / pa.pressures[k].abs());
                dp = dp.max((pa.flows[k] - pj.flows[k]).abs() / pa.flows[k].abs());
            }
            let (ra, rj) = (active_rows(&a, &b, &freqs), active_rows(&j, &b, &freqs));
            let mut dc: f64 = 0.0;
            for (x, y) in ra.iter().zip(&rj) {
                let sc = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                for (u, v) in x.iter().zip(y) {
                    dc = dc.max((u - v).abs() / sc);
                }
            }
            let mb = mass_balance(&jf, &j);
            eprintln!(
                "ps {ps:e} S {s}: state {d:.1e}, ports {dp:.1e}, rows {dc:.1e}, mass balance {mb:.1e}, factorizations SS {} JFO {}",
                a.factorizations, j.factorizations
            );
            assert!(d < 1e-8, "ps {ps} S {s}: state {d:e}");
            assert!(dp < 1e-8, "ps {ps} S {s}: ports {dp:e}");
            assert!(dc < 1e-8, "ps {ps} S {s}: rows {dc:e}");
        }
    }
}

/// (b) Where a film re-forms: the active 4-pad LBP bearing at its JFO equilibrium for S 0.5,
/// supply 2 MPa (30 x 30). The upper pads (2 and 3) recede; their orifices feed the cavity,
/// fill their footprints and the film re-forms downstream of them inside the pad (sparse LU
/// path, asserted), and JFO's equilibrium differs from Swift-Stieber's. With the ports held at
/// their static pressures, every entry of the film stiffness and damping over the 6
/// coordinates, of the port responses (force per port pressure `E`, port flow per
/// displacement, per velocity and per port pressure) equals central differences (step 1e-6)
/// of the nonlinear JFO solve (`mass_conserving_forces_with_ports`, cold solves; the
/// partitions at +-step equal the equilibrium's, asserted) within 1e-6 of the largest entry
/// of its matrix. With the ports closed by the valves' static supply, the static stiffness
/// (`static_stiffness`, the Newton Jacobian) equals central differences of the generalized
/// forces of `at_state` likewise. Every pad film balances its mass (1e-8).
#[test]
fn reformed_films_linearizations_equal_finite_differences() {
    let b = lbp_rig(2e6);
    let g = GridSpec::uniform(30, 30);
    let jf = TiltingPadModel::new_mass_conserving(&b, &g).unwrap();
    let ss = TiltingPadModel::new(&b, &g, Cavitation::SwiftStieber).unwrap();
    let j = jf.at_sommerfeld(0.5, &opts(1e-10)).unwrap();
    let a = ss.at_sommerfeld(0.5, &opts(1e-10)).unwrap();
    let films = jf.mass_conserving_pad_films(&j).unwrap();
    let lu: Vec<bool> = films.iter().map(|f| f.factored_by_lu()).collect();
    assert!(lu[1] && lu[2], "upper pads not re-forming: {lu:?}");
    let differ = (a.x - j.x).abs().max((a.tilts[1] - j.tilts[1]).abs());
    assert!(differ > 1e-4, "JFO and Swift-Stieber agree to {differ:e}");
    let mb = mass_balance(&jf, &j);
    eprintln!("mass balance {mb:.1e}");
    let u0 = state(&j);
    let nd = u0.len();
    let zero = vec![0.0; nd];
    let pl = j.ports.as_ref().unwrap();
    let p0 = pl.pressures.clone();
    let np = p0.len();
    let h = 1e-6;
    let cav0: Vec<Vec<bool>> = films.iter().map(|f| f.cavitated_nodes()).collect();
    let same_partition = |u: &[f64]| {
        let (s, _) = jf.at_state(u, None, &Default::default()).unwrap();
        let f = jf.mass_conserving_pad_films(&s).unwrap();
        for (a, b) in f.iter().zip(&cav0) {
            assert_eq!(&a.cavitated_nodes(), b, "partition moved at +-step");
        }
    };
    let eval = |u: &[f64], r: &[f64], p: &[f64]| {
        jf.mass_conserving_forces_with_ports(u, r, Some(p)).unwrap()
    };
    // Held at P0, the nonlinear forces equal the closed state's.
    let (q0, pp0, _) = eval(&u0, &zero, &p0);
    for (a, b) in q0.iter().zip(&j.generalized_force) {
        assert!((a - b).abs() < 1e-9 * j.load());
    }
    for k in 0..np {
        assert!((pp0[k] - p0[k]).abs() < 1e-9 * p0[k].abs(), "held port {k}");
    }
    let mut kfd = nalgebra::DMatrix::zeros(nd, nd);
    let mut bfd = nalgebra::DMatrix::zeros(nd, nd);
    let mut nq = nalgebra::DMatrix::zeros(np, nd);
    let mut nv = nalgebra::DMatrix::zeros(np, nd);
    let mut e = nalgebra::DMatrix::zeros(nd, np);
    let mut f = nalgebra::DMatrix::zeros(np, np);
    for c in 0..nd {
        let (mut up, mut um) = (u0.clone(), u0.clone());
        up[c] += h;
        um[c] -= h;
        same_partition(&up);
        same_partition(&um);
        let (qp, _, fp) = eval(&up, &zero, &p0);
        let (qm, _, fm) = eval(&um, &zero, &p0);
        let (mut rp, mut rm) = (zero.clone(), zero.clone());
        rp[c] = h;
        rm[c] = -h;
        let (vp, _, gp) = eval(&u0, &rp, &p0);
        let (vm, _, gm) = eval(&u0, &rm, &p0);
        for r in 0..nd {
            kfd[(r, c)] = -(qp[r] - qm[r]) / (2.0 * h);
            bfd[(r, c)] = -(vp[r] - vm[r]) / (2.0 * h);
        }
        for k in 0..np {
            nq[(k, c)] = (fp[k] - fm[k]) / (2.0 * h);
            nv[(k, c)] = (gp[k] - gm[k]) / (2.0 * h);
        }
    }
    for k in 0..np {
        let (mut pp, mut pm) = (p0.clone(), p0.clone());
        let hp = h * p0[k].abs();
        pp[k] += hp;
        pm[k] -= hp;
        let (qp, _, fp) = eval(&u0, &zero, &pp);
        let (qm, _, fm) = eval(&u0, &zero, &pm);
        for r in 0..nd {
            e[(r, k)] = (qp[r] - qm[r]) / (2.0 * hp);
        }
        for kk in 0..np {
            f[(kk, k)] = (fp[kk] - fm[kk]) / (2.0 * hp);
        }
    }
    let check = |name: &str, model: &nalgebra::DMatrix<f64>, fd: &nalgebra::DMatrix<f64>| {
        let sc = max_abs(fd);
        let d = max_abs(&(model - fd));
        eprintln!("{name}: {:.1e} of {sc:.3e}", d / sc);
        assert!(
            d < 1e-6 * sc,
            "{name}: {d:e} of {sc:e}\nmodel {model}\nfd {fd}"
        );
    };
    check("film stiffness", &j.film_stiffness, &kfd);
    check("film damping", &j.film_damping, &bfd);
    check("force per port pressure", &pl.force_per_pressure, &e);
    check("port flow per displacement", &pl.flow_per_displacement, &nq);
    check("port flow per velocity", &pl.flow_per_velocity, &nv);
    check("port flow per port pressure", &pl.flow_per_pressure, &f);
    // Ports closed by the valves' static supply: the Newton Jacobian.
    let mut kc = nalgebra::DMatrix::zeros(nd, nd);
    for c in 0..nd {
        let (mut up, mut um) = (u0.clone(), u0.clone());
        up[c] += h;
        um[c] -= h;
        let sp = jf.at_state(&up, None, &Default::default()).unwrap().0;
        let sm = jf.at_state(&um, None, &Default::default()).unwrap().0;
        for r in 0..nd {
            kc[(r, c)] = -(sp.generalized_force[r] - sm.generalized_force[r]) / (2.0 * h);
        }
    }
    check("closed static stiffness", &jf.static_stiffness(&j), &kc);
}
