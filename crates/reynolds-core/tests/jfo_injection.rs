//! Injection through orifices fed by lumped ports into the mass-conserving (JFO) film
//! (`reynolds_core::jfo`, module `injection`), against the Reynolds path and against central
//! finite differences of the nonlinear solve.
//!
//! - A land (a 160-degree pad, ambient edges, L/D 1, journal at (0.5, 0.2)) with an orifice in
//!   its converging film, whose cavity runs into the trailing edge: no film re-forms inside,
//!   so JFO and Swift-Stieber solve the same problem (the full rows do not see the cavity).
//!   Both paths must agree to round-off, with a held port and with a valve-fed port, in the
//!   pressures, the port pressures, the perturbation pressures and the port responses.
//! - A 360-degree film with ambient ends fed only by one orifice in its diverging part
//!   (a single-hole-fed journal bearing): the oil the orifice delivers re-forms a full film
//!   behind the cavity, so JFO and Swift-Stieber differ, and the partition's matrix is
//!   factored by sparse LU. The linear responses (displacement, velocity, unit port
//!   pressure, the film fraction's response in the cavity included) must equal central
//!   differences of the nonlinear JFO solve, the port pressure held by a port conductance
//!   1e12 times the orifice's.
//! - Mass balance on every solution: orifice inflow = side leakage + trailing-edge outflow -
//!   leading-edge inflow, to 1e-10 relative.

use reynolds_core::grid::{Field, Grid, Nodes};
use reynolds_core::jfo::{Jfo, JfoInjectedSolution, JfoOptions, Supply};
use reynolds_core::{integrate, Cavitation, Edges, Injection, LcpOptions, Orifice, Port, Reynolds};
use std::f64::consts::PI;

/// Central-difference step (units of C, C Omega, or of the solver's pressure unit).
const STEP: f64 = 1e-6;
/// Linear responses against central differences, relative to the largest value: truncation
/// O(STEP^2), round-off about 1e-15 / STEP ~ 1e-9, the held port's pressure moving by 1e-12
/// of the orifice's drop.
const FD_TOL: f64 = 1e-6;
/// JFO against Swift-Stieber where no film re-forms: round-off of two factorizations.
const SAME_TOL: f64 = 1e-11;
/// Mass balance, relative.
const MASS_TOL: f64 = 1e-10;
/// Port conductance of a held port, relative to its orifice's.
const HOLD: f64 = 1e12;

/// Orifice conductance (solver units).
const G_ORIFICE: f64 = 0.5;

struct Case {
    jfo: Jfo,
    edges: Edges,
    /// The orifice footprint.
    weights: Vec<(usize, f64)>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Film {
    /// The land of the module docs, orifice at 340 deg.
    Land,
    /// The single-hole-fed 360-degree film, orifice at 150 deg.
    Fed,
}

fn case(nt: usize, nz: usize, half: bool, film: Film) -> Case {
    let (grid, edges, centre) = match film {
        Film::Land => {
            let theta = Nodes::uniform(280f64.to_radians(), 440f64.to_radians(), nt).unwrap();
            let z = if half {
                Nodes::uniform(0.0, 1.0, nz).unwrap()
            } else {
                Nodes::uniform(-1.0, 1.0, nz).unwrap()
            };
            let grid = if half {
                Grid::half(theta, z, false).unwrap()
            } else {
                Grid::pad(theta, z).unwrap()
            };
            (grid, Edges::ambient(), 340f64.to_radians())
        }
        Film::Fed => {
            let theta = Nodes::from_vec((0..nt).map(|k| 2.0 * PI * k as f64 / nt as f64).collect())
                .unwrap();
            let grid = if half {
                Grid::half(theta, Nodes::uniform(0.0, 1.0, nz).unwrap(), true).unwrap()
            } else {
                Grid::periodic(theta, Nodes::uniform(-1.0, 1.0, nz).unwrap()).unwrap()
            };
            (grid, Edges::ambient(), 150f64.to_radians())
        }
    };
    let solver = Reynolds::new(grid, 1.0).unwrap();
    let weights = solver
        .orifice_footprint(centre, 0.0, 12f64.to_radians(), 0.25)
        .unwrap();
    Case {
        jfo: Jfo::new(&solver).unwrap(),
        edges,
        weights,
    }
}

impl Case {
    /// One orifice on one port: held at `p_port` (`held`) or fed by a valve of flow `p_port`
    /// and conductance 0.2.
    fn injection(&self, p_port: f64, held: bool) -> Injection {
        let (f, y) = if held {
            (HOLD * G_ORIFICE * p_port, HOLD * G_ORIFICE)
        } else {
            (p_port, 0.2)
        };
        Injection {
            orifices: vec![Orifice {
                weights: self.weights.clone(),
                conductance: G_ORIFICE,
                port: 0,
            }],
            ports: vec![Port {
                supply_flow: f,
                supply_conductance: y,
            }],
        }
    }

    fn films(&self, q: [f64; 4]) -> (Field, Field) {
        let g = self.jfo.grid();
        (
            g.sample_theta(&|t| 1.0 - q[0] * t.cos() - q[1] * t.sin()),
            g.sample_theta(&|t| -q[2] * t.cos() - q[3] * t.sin()),
        )
    }

    fn solve(&self, q: [f64; 4], inj: &Injection, warm: Option<&[bool]>) -> JfoInjectedSolution {
        let (h, hdot) = self.films(q);
        let moving = q[2] != 0.0 || q[3] != 0.0;
        self.jfo
            .solve_injected(
                &h,
                moving.then_some(&hdot),
                &self.edges,
                &Supply::flooded(),
                inj,
                warm,
                &JfoOptions::default(),
            )
            .unwrap()
    }
}

fn derivatives(g: &Grid) -> [Field; 2] {
    [g.sample_theta(&|t| -t.cos()), g.sample_theta(&|t| -t.sin())]
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |s, x| s.max(x.abs()))
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0f64, |s, (x, y)| s.max((x - y).abs()))
}

fn check_mass(s: &JfoInjectedSolution, what: &str) {
    let mb = s.mass_balance();
    let res = s.max_balance_residual();
    println!(
        "  {what}: injected {:.6}, inflow {:.6}, outflow {:.6}, side {:.6?}, imbalance {:.1e}, \
         residual {res:.1e}, iterations {} (LU {})",
        mb.injected,
        mb.film.inflow,
        mb.film.outflow,
        mb.film.side,
        mb.relative_imbalance(),
        s.iterations(),
        s.lu_factorizations()
    );
    assert!(mb.relative_imbalance().abs() < MASS_TOL, "{what}");
    assert!(res < MASS_TOL, "{what}: balance residual {res:e}");
    assert!(mb.injected > 0.0, "{what}: the orifice feeds the film");
}

/// Where no film re-forms inside the domain, JFO with injection is the Swift-Stieber
/// solution with injection: statics, port pressures, perturbations and port responses.
#[test]
fn land_with_orifice_equals_swift_stieber() {
    for half in [false, true] {
        let c = case(61, if half { 11 } else { 21 }, half, Film::Land);
        for held in [true, false] {
            let inj = c.injection(if held { 5.0 } else { 3.0 }, held);
            let q = [0.5, 0.2, 0.0, 0.0];
            let s = c.solve(q, &inj, None);
            let what = format!("land, half {half}, held {held}");
            check_mass(&s, &what);
            assert!(!s.factored_by_lu(), "{what}: no reformation inside");
            let (h, _) = c.films(q);
            let r = c
                .jfo
                .reynolds()
                .solve_injected(
                    &h,
                    Cavitation::SwiftStieber,
                    &c.edges,
                    Some(&inj),
                    None,
                    &LcpOptions::default(),
                )
                .unwrap();
            let scale = max_abs(&r.p);
            let dp = max_diff(s.p(), &r.p) / scale;
            let dport = (s.port_pressures[0] - r.port_pressures[0]).abs() / scale;
            let dflow = (s.orifice_flows[0] - r.orifice_flows[0]).abs() / r.orifice_flows[0];
            let cav = s.cavitated_nodes().iter().filter(|&&b| b).count();
            println!(
                "  pressures {dp:.1e}, port {dport:.1e}, flow {dflow:.1e} (port {:.6}, {cav} cavitated)",
                s.port_pressures[0]
            );
            assert!(cav > 0, "{what}: a cavity");
            assert!(
                dp < SAME_TOL && dport < SAME_TOL && dflow < SAME_TOL,
                "{what}"
            );
            let dh = derivatives(c.jfo.grid());
            let pj = s.perturb(&[&dh[0], &dh[1]]).unwrap();
            let pr = r.perturb(&[&dh[0], &dh[1]]).unwrap();
            for k in 0..2 {
                for (a, b) in [
                    (&pj[k].displacement, &pr[k].displacement),
                    (&pj[k].velocity, &pr[k].velocity),
                ] {
                    let d = max_diff(a, b) / max_abs(b);
                    assert!(d < SAME_TOL, "{what}: perturbation {k}: {d:e}");
                }
            }
            let phi_j = s.port_responses().unwrap();
            let phi_r = r.port_responses().unwrap();
            let d = max_diff(&phi_j[0].pressure, &phi_r[0]) / max_abs(&phi_r[0]);
            println!("  perturbations and port response agree ({d:.1e})");
            assert!(d < SAME_TOL, "{what}: port response {d:e}");
        }
    }
}

/// The single-hole-fed film: oil re-forms behind the cavity; the linear responses equal
/// central differences of the nonlinear solve.
#[test]
fn fed_film_responses_equal_finite_differences() {
    for (nt, nz, half) in [(72, 15, false), (72, 8, true)] {
        let c = case(nt, nz, half, Film::Fed);
        let p_port = 2.0;
        let inj = c.injection(p_port, true);
        let q0 = [0.5, 0.2, 0.0, 0.0];
        let base = c.solve(q0, &inj, None);
        let what = format!("fed film {nt} x {nz}, half {half}");
        check_mass(&base, &what);
        assert!(base.factored_by_lu(), "{what}: a film re-forms inside");
        // The cavity ends inside the film: some row of the mid-plane goes from cavitated to
        // full in the direction of rotation.
        let g = base.grid().clone();
        let mid = if g.is_half() { 0 } else { g.nz() / 2 };
        let cav = base.cavitated_nodes();
        let reformations = (0..nt)
            .filter(|&i| cav[g.idx(i, mid)] && !cav[g.idx((i + 1) % nt, mid)])
            .count();
        assert!(reformations >= 1, "{what}: a reformation front");
        // Swift-Stieber differs (it re-forms the film out of nothing).
        let (h, _) = c.films(q0);
        let ss = c
            .jfo
            .reynolds()
            .solve_injected(
                &h,
                Cavitation::SwiftStieber,
                &c.edges,
                Some(&inj),
                None,
                &LcpOptions::default(),
            )
            .unwrap();
        let (fj, fs) = (base.force(), ss.force());
        let rel = (fj[0] - fs[0]).hypot(fj[1] - fs[1]) / fs[0].hypot(fs[1]);
        println!(
            "  force JFO {fj:.5?}, Swift-Stieber {fs:.5?} ({rel:.3} apart); orifice flow JFO {:.5}, SS {:.5}",
            base.orifice_flows[0], ss.orifice_flows[0]
        );
        assert!(rel > 1e-3, "{what}: JFO and Swift-Stieber differ");

        let dh = derivatives(&g);
        let pert = base.perturb(&[&dh[0], &dh[1]]).unwrap();
        let mut lin = [[0.0; 4]; 2];
        for (j, pj) in pert.iter().enumerate() {
            let (fd, fv) = (
                integrate::force(&g, &pj.displacement),
                integrate::force(&g, &pj.velocity),
            );
            for i in 0..2 {
                lin[i][j] = fd[i];
                lin[i][j + 2] = fv[i];
            }
        }
        let mut fd = [[0.0; 4]; 2];
        let (mut terr, mut tscale) = (0.0f64, 0.0f64);
        for j in 0..4 {
            let (mut qp, mut qm) = (q0, q0);
            qp[j] += STEP;
            qm[j] -= STEP;
            let sp = c.solve(qp, &inj, Some(base.cavitated_set()));
            let sm = c.solve(qm, &inj, Some(base.cavitated_set()));
            assert_eq!(
                sp.cavitated_set(),
                base.cavitated_set(),
                "{what}: +step {j}"
            );
            assert_eq!(
                sm.cavitated_set(),
                base.cavitated_set(),
                "{what}: -step {j}"
            );
            let (fp, fm) = (sp.force(), sm.force());
            for i in 0..2 {
                fd[i][j] = (fp[i] - fm[i]) / (2.0 * STEP);
            }
            let l = if j < 2 {
                &pert[j].displacement_theta
            } else {
                &pert[j - 2].velocity_theta
            };
            for (m, lm) in l.iter().enumerate() {
                let d = (sp.theta()[m] - sm.theta()[m]) / (2.0 * STEP);
                terr = terr.max((d - lm).abs());
                tscale = tscale.max(d.abs());
            }
        }
        let scale = lin.iter().flatten().fold(0.0f64, |s, v| s.max(v.abs()));
        let err = (0..2)
            .flat_map(|i| (0..4).map(move |j| (i, j)))
            .map(|(i, j)| (lin[i][j] - fd[i][j]).abs())
            .fold(0.0f64, f64::max);
        println!(
            "  dF/dq (x, y, x', y'): linear {lin:.5?}\n  max |linear - fd| {:.1e} of {scale:.4}; film fractions {:.1e} of {tscale:.4}",
            err, terr
        );
        assert!(err < FD_TOL * scale, "{what}: forces");
        assert!(
            tscale > 0.0 && terr < FD_TOL * tscale,
            "{what}: film fractions"
        );

        // The unit port response against a change of the held port pressure.
        let phi = &base.port_responses().unwrap()[0];
        let sp = c.solve(
            q0,
            &c.injection(p_port + STEP, true),
            Some(base.cavitated_set()),
        );
        let sm = c.solve(
            q0,
            &c.injection(p_port - STEP, true),
            Some(base.cavitated_set()),
        );
        assert_eq!(sp.cavitated_set(), base.cavitated_set());
        assert_eq!(sm.cavitated_set(), base.cavitated_set());
        let dport = sp.port_pressures[0] - sm.port_pressures[0];
        let (mut perr, mut pscale) = (0.0f64, 0.0f64);
        let (mut terr, mut tscale) = (0.0f64, 0.0f64);
        for m in 0..g.len() {
            let dp = (sp.p()[m] - sm.p()[m]) / dport;
            let dt = (sp.theta()[m] - sm.theta()[m]) / dport;
            perr = perr.max((dp - phi.pressure[m]).abs());
            pscale = pscale.max(dp.abs());
            terr = terr.max((dt - phi.theta[m]).abs());
            tscale = tscale.max(dt.abs());
        }
        println!("  port response: pressure {perr:.1e} of {pscale:.4}, film fraction {terr:.1e} of {tscale:.4}");
        assert!(perr < FD_TOL * pscale, "{what}: port response");
        assert!(
            tscale > 0.0 && terr < FD_TOL * tscale,
            "{what}: port response theta"
        );
    }
}

/// A valve-fed port (its pressure eliminated): the port balance holds, the film balances,
/// and the response to the valve's flow is the unit port response scaled by the port's
/// closed-loop gain `dP/dF = 1 / (Y + G (1 - dpbar/dP))`.
#[test]
fn valve_fed_port_balances() {
    let c = case(72, 15, false, Film::Fed);
    let q0 = [0.5, 0.2, 0.0, 0.0];
    let inj = c.injection(0.8, false);
    let s = c.solve(q0, &inj, None);
    check_mass(&s, "valve-fed film");
    let pbar = s.orifice_means(s.p())[0];
    let valve = 0.8 - 0.2 * s.port_pressures[0];
    let orifice = G_ORIFICE * (s.port_pressures[0] - pbar);
    println!(
        "  port {:.6}, valve flow {valve:.6}, orifice flow {orifice:.6} / {:.6}",
        s.port_pressures[0], s.orifice_flows[0]
    );
    assert!((valve - orifice).abs() < 1e-12 * valve.abs());
    assert!((orifice - s.orifice_flows[0]).abs() < 1e-12 * orifice.abs());
    // dP/dF from the unit port response.
    let phi = &s.port_responses().unwrap()[0];
    let dpbar = s.orifice_means(&phi.pressure)[0];
    let gain = 1.0 / (0.2 + G_ORIFICE * (1.0 - dpbar));
    let sp = c.solve(q0, &c.injection(0.8 + STEP, false), Some(s.cavitated_set()));
    let sm = c.solve(q0, &c.injection(0.8 - STEP, false), Some(s.cavitated_set()));
    let fd = (sp.port_pressures[0] - sm.port_pressures[0]) / (2.0 * STEP);
    println!("  dP/dF: from the port response {gain:.9}, central differences {fd:.9}");
    assert!((gain - fd).abs() < FD_TOL * gain);
}
