//! Active pockets on the multirecess bearing (issue 12, seed 2.2.6 and 4.1.2): the
//! coefficients at any gains by superposition equal a direct solve with the controller
//! inside the (nonlinear) recess closure, and the trends of the thesis's cross-coupled
//! feedback.

#![allow(clippy::needless_range_loop)]

use bearing_geometry::multirecess::active::{law_at, ActivePockets};
use bearing_geometry::multirecess::*;
use bearing_geometry::stability::lund_stability;
use bearing_geometry::GridSpec;
use nalgebra::{Complex, DMatrix, DVector};
use reynolds_core::Cavitation;
use servo::{CrossCoupled, Lap, Pd, ServoValve};

type C64 = Complex<f64>;

const PS: f64 = 1.0e6;
const BETA: f64 = 0.5;

/// The test valve: 4e-5 m^3/(s V), 400 Hz, damping ratio 0.7, pressure-flow coefficient
/// 2e-12 m^3/(s Pa) (the values of configs/active_tpjb_4pad_lbp.toml), zero-lapped.
fn valve() -> ServoValve {
    ServoValve::new(
        4e-5,
        2.0 * std::f64::consts::PI * 400.0,
        0.7,
        2e-12,
        Lap::ZeroLapped,
    )
    .unwrap()
}

fn bearing() -> MultirecessBearing {
    let r = Restrictor::Design {
        kind: RestrictorKind::Capillary,
        pressure_ratio: BETA,
    };
    MultirecessBearing::four_recess_on_recess(60f64.to_radians(), 0.5, 5e-4, r).unwrap()
}

fn op(speed_rad_s: f64) -> Operating {
    op_at(speed_rad_s, PS)
}

fn op_at(speed_rad_s: f64, supply_pa: f64) -> Operating {
    Operating {
        diameter_m: 0.1,
        length_m: 0.1,
        clearance_m: 1e-4,
        viscosity_pa_s: 0.02,
        speed_rad_s,
        feed: Feed::Supplied {
            pressure_pa: supply_pa,
        },
        bulk_modulus_pa: None,
    }
}

fn model(speed: f64) -> MultirecessModel {
    model_at(op(speed))
}

fn model_at(o: Operating) -> MultirecessModel {
    MultirecessModel::new(
        &bearing(),
        &o,
        &GridSpec::uniform(40, 20),
        Cavitation::SwiftStieber,
    )
    .unwrap()
}

/// The cross-coupled PD law of both valves (x valve first) at `w`, V/m.
fn laws(g: f64, d: f64, k_g: f64, w: f64) -> Vec<[C64; 2]> {
    let pd = Pd::new(g, d).unwrap();
    let law = CrossCoupled::new(pd, pd, k_g).unwrap();
    [servo::Axis::X, servo::Axis::Y]
        .iter()
        .map(|&a| law_at(&law.valve_law(a), w))
        .collect()
}

/// The recess closure at `(x, y)` (units of C) with the valves driven statically
/// (`u_v = l_v . (q - q0)`, spool flow `K_V u_v`, load-pressure term `-Y (r - r0)` about the
/// base solution) and the capillaries' exact linear law; Newton on the recess pressures
/// with the lands solved nonlinearly (`lands_at`) at every step. Returns the film force.
fn closed_force(
    m: &MultirecessModel,
    base: &MultirecessSolution,
    pockets: &ActivePockets,
    volts_per_m: &[[f64; 2]],
    (x, y): (f64, f64),
) -> [f64; 2] {
    let n = base.recess_pressures_pa.len();
    let c = m.operating().clearance_m;
    let dq = [(x - base.x) * c, (y - base.y) * c];
    let g_r = m.restrictor_conductances_m3_per_s_pa(base);
    let held = m.held_recess(base).unwrap();
    let yv = pockets.valve.port_admittance_m3_per_s_per_pa();
    let r0 = DVector::from_column_slice(&base.recess_pressures_pa);
    // Valve port flows into each recess at recess pressures r.
    let valve_flows = |r: &DVector<f64>| {
        let mut q = DVector::<f64>::zeros(n);
        for (v, pv) in pockets.valves.iter().enumerate() {
            let u = volts_per_m[v][0] * dq[0] + volts_per_m[v][1] * dq[1];
            let spool = pockets.valve.gain_m3_per_s_per_v() * u;
            let (da, db) = (r[pv.port_a] - r0[pv.port_a], r[pv.port_b] - r0[pv.port_b]);
            q[pv.port_a] += spool - (yv[0][0] * da + yv[0][1] * db);
            q[pv.port_b] += -spool - (yv[1][0] * da + yv[1][1] * db);
        }
        q
    };
    // Jacobian of the residual at the base: -g_R - Y - dQ_L/dr.
    let mut jac = DMatrix::from_fn(n, n, |k, l| -held.flow_per_recess_pressure[k][l]);
    for k in 0..n {
        jac[(k, k)] -= g_r[k];
    }
    for pv in &pockets.valves {
        let p = [pv.port_a, pv.port_b];
        for a in 0..2 {
            for b in 0..2 {
                jac[(p[a], p[b])] -= yv[a][b];
            }
        }
    }
    let lu = jac.lu();
    let mut r = r0.clone();
    for _ in 0..60 {
        let lands = m.lands_at(x, y, r.as_slice()).unwrap();
        let q_v = valve_flows(&r);
        let res = DVector::from_fn(n, |k, _| {
            base.restrictor_flows_m3_per_s[k] - g_r[k] * (r[k] - r0[k]) + q_v[k]
                - lands.land_flows_m3_per_s[k]
        });
        let step = lu.solve(&res).unwrap();
        r -= &step;
        if step.amax() <= 1e-13 * PS {
            return m.lands_at(x, y, r.as_slice()).unwrap().force_n;
        }
    }
    panic!("closure with the valves did not converge at ({x}, {y})");
}

/// The superposed coefficients at (nearly) zero frequency equal the central differences
/// (1e-3 C) of the force of the recess closure with the controller inside, for proportional
/// gains with and without the cross-coupling `k_g`, at rest and at speed: the valves'
/// action enters the nonlinear lands through the recess pressures, not through the
/// linearization the superposition uses. Tolerance 2e-5 of the matrix norm (as the
/// held-recess check of tests/multirecess.rs: truncation O(d^2) and the closures'
/// round-off); observed (printed) <= 7e-7. Supply 2 MPa: no cavitation at this point (a
/// rupture boundary moving with the differences would differ from Lund's held one by ~1e-4).
#[test]
fn superposition_equals_the_closure_with_the_controller_inside() {
    let pockets = ActivePockets::four_recess_xy(valve());
    for speed in [0.0, 300.0] {
        let m = model_at(op_at(speed, 2.0e6));
        let base = m.at_position(0.25, 0.1).unwrap();
        assert_eq!(base.cavitated_fraction, 0.0);
        let w = 1e-3;
        let resp = m.valve_response(&base, &pockets, w).unwrap();
        for (g, k_g) in [(0.0, 0.0), (1e4, 0.0), (1e4, 3.0), (-5e3, 1.5)] {
            let l = laws(g, 0.0, k_g, w);
            let (k, _) = resp.coefficients(&l);
            let volts: Vec<[f64; 2]> = l.iter().map(|v| [v[0].re, v[1].re]).collect();
            let c = m.operating().clearance_m;
            let d = 1e-3;
            let mut fd = [[0.0; 2]; 2];
            for j in 0..2 {
                let (dx, dy) = if j == 0 { (d, 0.0) } else { (0.0, d) };
                let p = closed_force(&m, &base, &pockets, &volts, (base.x + dx, base.y + dy));
                let q = closed_force(&m, &base, &pockets, &volts, (base.x - dx, base.y - dy));
                for i in 0..2 {
                    fd[i][j] = -(p[i] - q[i]) / (2.0 * d * c);
                }
            }
            let norm = fd.iter().flatten().map(|v| v * v).sum::<f64>().sqrt();
            let off = (0..4)
                .map(|e| (k[e / 2][e % 2] - fd[e / 2][e % 2]).abs())
                .fold(0.0, f64::max)
                / norm;
            println!("speed {speed}, g {g}, k_g {k_g}: K = {k:?}\n   direct {fd:?}, off {off:.2e}");
            assert!(
                off <= 2e-5,
                "speed {speed}, g {g}, k_g {k_g}: off by {off:.2e}"
            );
        }
    }
}

/// The impedance by superposition equals one solve of the recess balances with the
/// controller inside, assembled here from the held-recess responses (the spool flows
/// `H_v(j w) l_v . dq` on the right-hand side of each column, the valves' port admittance,
/// the restrictors and the recess compliance in the matrix), at several frequencies, PD
/// gains with cross-coupling, at speed with compressibility. Two algebraic paths on the same
/// responses: round-off, 1e-9 of the norm.
#[test]
fn superposition_equals_the_solve_with_the_controller_inside() {
    let pockets = ActivePockets::four_recess_xy(valve());
    let mut o = op(300.0);
    let bulk = 1.5e9;
    o.bulk_modulus_pa = Some(bulk);
    let m = MultirecessModel::new(
        &bearing(),
        &o,
        &GridSpec::uniform(40, 20),
        Cavitation::SwiftStieber,
    )
    .unwrap();
    let base = m.at_position(0.25, 0.1).unwrap();
    let h = m.held_recess(&base).unwrap();
    let g_r = m.restrictor_conductances_m3_per_s_pa(&base);
    let c = m.recess_volume_m3() / bulk;
    let yv = pockets.valve.port_admittance_m3_per_s_per_pa();
    let n = g_r.len();
    for w in [10.0, 300.0, 3000.0] {
        let (g, d, k_g) = (2e4, 5.0, 2.0);
        let l = laws(g, d, k_g, w);
        let z = m.valve_response(&base, &pockets, w).unwrap().impedance(&l);
        let jw = C64::new(0.0, w);
        let mut a = DMatrix::from_fn(n, n, |k, j| {
            C64::from(h.flow_per_recess_pressure[k][j])
                + if k == j {
                    g_r[k] + jw * c
                } else {
                    C64::from(0.0)
                }
        });
        let mut rhs = DMatrix::from_fn(n, 2, |k, j| {
            -(C64::from(h.flow_per_displacement[k][j]) + jw * h.flow_per_velocity[k][j])
        });
        let hv = pockets.valve.at_frequency(w);
        for (v, pv) in pockets.valves.iter().enumerate() {
            let p = [pv.port_a, pv.port_b];
            for x in 0..2 {
                for y in 0..2 {
                    a[(p[x], p[y])] += yv[x][y];
                }
            }
            for j in 0..2 {
                rhs[(pv.port_a, j)] += hv * l[v][j];
                rhs[(pv.port_b, j)] -= hv * l[v][j];
            }
        }
        let dr = a.lu().solve(&rhs).unwrap();
        let norm = z.iter().flatten().map(|v| v.norm_sqr()).sum::<f64>().sqrt();
        for i in 0..2 {
            for j in 0..2 {
                let mut f =
                    C64::from(h.force_per_displacement[i][j]) + jw * h.force_per_velocity[i][j];
                for k in 0..n {
                    f += h.force_per_recess_pressure[i][k] * dr[(k, j)];
                }
                let off = (z[i][j] + f).norm() / norm;
                assert!(
                    off <= 1e-9,
                    "w {w}, Z[{i}][{j}]: {} vs {}, off {off:.2e}",
                    z[i][j],
                    -f
                );
            }
        }
    }
}

/// Lund's stability (whirl frequency ratio, critical mass M C Omega^2 / W) and the
/// dimensionless cross-coupling `(k_xy - k_yx) C / W` at the gains `(g, k_g)`, the
/// coefficients taken at the whirl frequency (fixed point, the valve makes them depend on
/// frequency).
fn stability(
    m: &MultirecessModel,
    s: &MultirecessSolution,
    pockets: &ActivePockets,
    (load, omega): (f64, f64),
    (g, k_g): (f64, f64),
) -> (f64, f64, f64) {
    let c = m.operating().clearance_m;
    let at = |f: f64| {
        let w = f * omega;
        let (k, b) = m
            .valve_response(s, pockets, w)
            .unwrap()
            .coefficients(&laws(g, 0.0, k_g, w));
        let kd = k.map(|r| r.map(|v| v * c / load));
        let bd = b.map(|r| r.map(|v| v * c * omega / load));
        (kd, bd)
    };
    let (k1, b1) = at(1.0);
    let mut st = lund_stability(&k1, &b1);
    for _ in 0..50 {
        if !(st.wfr > 0.0) {
            break;
        }
        let (k, b) = at(st.wfr);
        let next = lund_stability(&k, &b);
        let done = (next.wfr - st.wfr).abs() < 1e-10 * st.wfr;
        st = next;
        if done {
            break;
        }
    }
    (st.wfr, st.mcrit, k1[0][1] - k1[1][0])
}

/// One row of the trend table: k_g, g (V/m), wfr, mcrit, (kxy - kyx) C / W.
type Row<'a> = &'a (f64, f64, f64, f64, f64);

/// The trends of the thesis's active MRJB (4.1.2), on the bearing of these tests at 1500 rpm
/// under 2 kN (hybrid, P_s = 1 MPa, passive WFR 0.49; the thesis's bearing parameters are
/// not available, so its numbers are not the target). With `k_g = 0` the whirl frequency
/// ratio changes little with the proportional gain (it adds direct stiffness on both axes;
/// observed 0.49 to 0.53 over 0 to 2e4 V/m). With `k_g = 3` the crossed feedback adds the
/// skew-symmetric stiffness `-(k_xy - k_yx)`: as the gain grows the WFR falls and the
/// critical mass rises while it cancels the film's cross-coupling, which passes through zero
/// in a narrow gain range (here between 4e3 and 5e3 V/m with this valve, 4e-5 m^3/(s V));
/// beyond, the over-compensation destabilizes again (WFR rises: observed 0.73 at 1e4 V/m).
/// Zero-lapped valve of [`valve`]; P feedback only. Printed: the whole table.
#[test]
fn cross_coupled_feedback_trends() {
    let omega = 1500.0 * std::f64::consts::PI / 30.0;
    let m = model(omega);
    let load = 2000.0;
    let s = m
        .equilibrium(load, &bearing_geometry::NewtonOptions::default())
        .unwrap();
    let pockets = ActivePockets::four_recess_xy(valve());
    let gains = [0.0, 1e3, 2e3, 3e3, 4e3, 5e3, 1e4, 2e4];
    let mut rows = Vec::new();
    for k_g in [0.0, 3.0] {
        for &g in &gains {
            let (wfr, mcrit, skew) = stability(&m, &s, &pockets, (load, omega), (g, k_g));
            println!("k_g {k_g}, g {g:8.0} V/m: wfr {wfr:.4}, mcrit {mcrit:.4}, (kxy - kyx) C/W {skew:.4}");
            rows.push((k_g, g, wfr, mcrit, skew));
        }
    }
    let (uncoupled, coupled): (Vec<Row>, Vec<Row>) = rows.iter().partition(|r| r.0 == 0.0);
    let w0 = uncoupled[0].2;
    // k_g = 0: changes little (within 10 % of the passive value over the range).
    for r in &uncoupled {
        assert!(
            (r.2 / w0 - 1.0).abs() < 0.1,
            "k_g = 0, g {}: wfr {} vs {w0}",
            r.1,
            r.2
        );
    }
    // k_g = 3: while the skew stiffness is still positive (film cross-coupling not yet
    // cancelled), WFR falls and the critical mass rises with the gain.
    let cancelling: Vec<Row> = coupled.iter().copied().take_while(|r| r.4 > 0.0).collect();
    assert!(
        cancelling.len() >= 4,
        "too few gains before the cancellation: {cancelling:?}"
    );
    for p in cancelling.windows(2) {
        let (a, b) = (p[0], p[1]);
        assert!(
            b.2 < a.2,
            "k_g = 3: wfr does not fall from g {} to {}: {} -> {}",
            a.1,
            b.1,
            a.2,
            b.2
        );
        assert!(
            b.3 > a.3,
            "k_g = 3: mcrit does not rise from g {} to {}: {} -> {}",
            a.1,
            b.1,
            a.3,
            b.3
        );
    }
    // The cross-coupled stiffness passes through zero within the range, where the WFR is
    // far below the passive one; beyond it the over-compensation raises it again.
    let k = cancelling.len();
    assert!(k < coupled.len(), "(kxy - kyx) does not pass through zero");
    let best = coupled.iter().map(|r| r.2).fold(f64::INFINITY, f64::min);
    assert!(
        best < 0.5 * w0,
        "k_g = 3: smallest wfr {best} vs passive {w0}"
    );
    assert!(
        coupled.last().unwrap().2 > best,
        "no over-compensation at the largest gain"
    );
}

/// Benchmark (not a timed test): the gain and frequency axes of an active point, 30
/// frequencies x 21 x 21 (P gain, cross-coupling) gains, at the hybrid point of the trend
/// test: the per-frequency responses (no factorization of the film) and the coefficients
/// at every gain.
#[test]
#[ignore]
fn bench_gain_frequency_points() {
    let omega = 1500.0 * std::f64::consts::PI / 30.0;
    let m = model(omega);
    let s = m
        .equilibrium(2000.0, &bearing_geometry::NewtonOptions::default())
        .unwrap();
    let pockets = ActivePockets::four_recess_xy(valve());
    let freqs: Vec<f64> = (1..=30).map(|k| k as f64 * 0.1 * omega).collect();
    let gains: Vec<(f64, f64)> = (0..21)
        .flat_map(|a| (0..21).map(move |b| (a as f64 * 1e3, b as f64 * 0.2)))
        .collect();
    let t = std::time::Instant::now();
    let responses: Vec<_> = freqs
        .iter()
        .map(|&w| m.valve_response(&s, &pockets, w).unwrap())
        .collect();
    let t_resp = t.elapsed().as_secs_f64();
    let t = std::time::Instant::now();
    let mut acc = 0.0;
    for (r, &w) in responses.iter().zip(&freqs) {
        for &(g, k_g) in &gains {
            let (k, b) = r.coefficients(&laws(g, 0.0, k_g, w));
            acc += k[0][1] + b[1][0];
        }
    }
    let t_gain = t.elapsed().as_secs_f64();
    let n = (freqs.len() * gains.len()) as f64;
    println!(
        "{} frequencies: responses {:.2} ms ({:.3} ms each); {} gain-frequency points: {:.2} ms, {:.2e} points/s (checksum {acc:.3e})",
        freqs.len(), t_resp * 1e3, t_resp * 1e3 / freqs.len() as f64, n, t_gain * 1e3, n / t_gain
    );
}
