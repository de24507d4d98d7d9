//! Active pockets in multirecess tables (issue 12): the table's coefficients, made by
//! superposition of the valves' responses over the gain axes, equal a direct solve of the
//! recess balances with the controller inside at several gain points; the thesis's trends
//! (4.1.2) hold along the table's gain axes; bad `[active]` input is refused with its key.

#![allow(clippy::needless_range_loop)]

use bearing_geometry::multirecess::MultirecessModel;
use servo::Complex64 as C64;
use tablegen::family::multirecess::Multirecess;
use tablegen::{ConfigError, FlatTable};

const CONFIG: &str = include_str!("../../../configs/multirecess_active.toml");

fn table() -> (tablegen::Plan, FlatTable) {
    let plan = tablegen::parse(CONFIG).unwrap();
    let result = tablegen::run(&plan, &|| {}).unwrap();
    (plan, FlatTable::from_table(&result.table))
}

/// Gaussian elimination with partial pivoting of `a x = b` (complex, square, columns of b).
fn solve(mut a: Vec<Vec<C64>>, mut b: Vec<Vec<C64>>) -> Vec<Vec<C64>> {
    let n = a.len();
    for c in 0..n {
        let p = (c..n)
            .max_by(|&i, &j| a[i][c].norm().total_cmp(&a[j][c].norm()))
            .unwrap();
        a.swap(c, p);
        b.swap(c, p);
        for r in c + 1..n {
            let f = a[r][c] / a[c][c];
            for k in c..n {
                let v = a[c][k];
                a[r][k] -= f * v;
            }
            for k in 0..b[r].len() {
                let v = b[c][k];
                b[r][k] -= f * v;
            }
        }
    }
    for c in (0..n).rev() {
        for k in 0..b[c].len() {
            let mut v = b[c][k];
            for j in c + 1..n {
                v -= a[c][j] * b[j][k];
            }
            b[c][k] = v / a[c][c];
        }
    }
    b
}

/// `Z = K + j w B` (N/m) with the cross-coupled PD law inside the recess balances,
/// assembled here from the held-recess responses of the equilibrium (no superposition).
fn direct(
    m: &MultirecessModel,
    s: &bearing_geometry::multirecess::MultirecessSolution,
    fam: &Multirecess,
    (g, d, k_g): (f64, f64, f64),
    w: f64,
) -> [[C64; 2]; 2] {
    let p = fam.pockets.as_ref().unwrap();
    let h = m.held_recess(s).unwrap();
    let g_r = m.restrictor_conductances_m3_per_s_pa(s);
    let n = g_r.len();
    let jw = C64::new(0.0, w);
    let mut a: Vec<Vec<C64>> = (0..n)
        .map(|k| {
            (0..n)
                .map(|j| {
                    C64::from(h.flow_per_recess_pressure[k][j] + if k == j { g_r[k] } else { 0.0 })
                })
                .collect()
        })
        .collect();
    let mut rhs: Vec<Vec<C64>> = (0..n)
        .map(|k| {
            (0..2)
                .map(|j| {
                    -(C64::from(h.flow_per_displacement[k][j]) + jw * h.flow_per_velocity[k][j])
                })
                .collect()
        })
        .collect();
    let valve = &p.pockets.valve;
    let (yv, hv) = (
        valve.port_admittance_m3_per_s_per_pa(),
        valve.at_frequency(w),
    );
    let pd = servo::Pd::new(g, d).unwrap();
    let law = servo::CrossCoupled::new(pd, pd, k_g).unwrap();
    for (pv, &axis) in p.pockets.valves.iter().zip(&p.axes) {
        let ports = [pv.port_a, pv.port_b];
        for x in 0..2 {
            for y in 0..2 {
                a[ports[x]][ports[y]] += yv[x][y];
            }
        }
        for j in 0..2 {
            let excitation = if j == 0 {
                servo::Axis::X
            } else {
                servo::Axis::Y
            };
            let volts = law.voltage_per_metre(axis, excitation, w);
            rhs[pv.port_a][j] += hv * volts;
            rhs[pv.port_b][j] -= hv * volts;
        }
    }
    let dr = solve(a, rhs);
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let mut f = C64::from(h.force_per_displacement[i][j]) + jw * h.force_per_velocity[i][j];
            for k in 0..n {
                f += h.force_per_recess_pressure[i][k] * dr[k][j];
            }
            -f
        })
    })
}

const NAMES: [&str; 8] = ["kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"];

/// Every unsaturated row of the first equilibrium point at six gain points (P, PD, crossed,
/// negative) and every frequency: the table's K, B equal the direct solve's
/// `k C / W`, `b C Omega / W` to 1e-9 of the norm (the same equilibrium, re-solved here from
/// the family's bearing; two algebraic paths on the same responses).
#[test]
fn table_coefficients_equal_the_solve_with_the_controller_inside() {
    let (plan, t) = table();
    let fam = Multirecess::of(plan.family.as_ref()).unwrap();
    let m =
        MultirecessModel::new(&fam.bearing, &fam.operating, &plan.grid, plan.cavitation).unwrap();
    let col = |n: &str| t.column(n).unwrap();
    let load = col("load_n")[0];
    let s = m.equilibrium(load, &plan.newton).unwrap();
    let (c, omega) = (fam.operating.clearance_m, fam.operating.speed_rad_s);
    let picks = [
        (0.0, 0.0, 0.0),
        (4e3, 0.0, 0.0),
        (2e3, 5.0, 0.0),
        (4e3, 0.0, 3.0),
        (8e3, 5.0, 3.0),
        (2e4, 5.0, 0.0),
    ];
    let mut checked = 0;
    for r in 0..t.len() {
        let gp = (col("gain_p")[r], col("gain_d")[r], col("gain_cross")[r]);
        if col("load_n")[r] != load || !picks.contains(&gp) {
            continue;
        }
        assert_eq!(t.status[r], "ok", "row {r} at gains {gp:?}");
        let w = col("freq_ratio")[r] * omega;
        let z = direct(&m, &s, fam, gp, w);
        let want = [
            z[0][0].re,
            z[0][1].re,
            z[1][0].re,
            z[1][1].re,
            z[0][0].im / w,
            z[0][1].im / w,
            z[1][0].im / w,
            z[1][1].im / w,
        ];
        let scaled: Vec<f64> = want
            .iter()
            .enumerate()
            .map(|(i, v)| {
                if i < 4 {
                    v * c / load
                } else {
                    v * c * omega / load
                }
            })
            .collect();
        let norm = scaled.iter().map(|v| v * v).sum::<f64>().sqrt();
        for (i, name) in NAMES.iter().enumerate() {
            let off = (col(name)[r] - scaled[i]).abs() / norm;
            assert!(
                off <= 1e-9,
                "row {r} {gp:?} w {w}: {name} {} vs {} (off {off:.2e})",
                col(name)[r],
                scaled[i]
            );
        }
        checked += 1;
    }
    assert_eq!(
        checked,
        picks.len() * 3,
        "every picked gain point at the three frequencies"
    );
}

/// The thesis's trends (4.1.2) along the table's gain axes at S 0.625 (2 kN), G_D = 0, at the
/// synchronous row (wfr and mcrit are the point's, at its own whirl frequency): with
/// k_g = 0 the whirl frequency ratio stays within 10 % of the passive one over
/// G_P = 0..2e4 V/m (measured 0.492 to 0.529); with k_g = 3 it falls and the critical mass
/// rises up to G_P = 4e3 V/m (measured 0.492, 0.254, 0.0086; mcrit 9.9, 47, 4.8e4), where
/// k_xy - k_yx is nearly cancelled, and over-compensation beyond raises the wfr again.
/// The saturated row (k_g = 3, G_P = 2e4: |l_x| = 6.3e4 V/m beyond 3.3e4) is flagged.
#[test]
fn table_shows_the_thesis_trends() {
    let (_, t) = table();
    let col = |n: &str| t.column(n).unwrap();
    let rows = |k_g: f64| -> Vec<(f64, f64, f64, f64, String)> {
        (0..t.len())
            .filter(|&r| {
                col("sommerfeld")[r] == 0.625
                    && col("gain_d")[r] == 0.0
                    && col("gain_cross")[r] == k_g
                    && col("freq_ratio")[r] == 1.0
            })
            .map(|r| {
                (
                    col("gain_p")[r],
                    col("wfr")[r],
                    col("mcrit")[r],
                    col("kxy")[r] - col("kyx")[r],
                    t.status[r].clone(),
                )
            })
            .collect()
    };
    let uncoupled = rows(0.0);
    let wfr0 = uncoupled[0].1;
    assert!(wfr0 > 0.3, "passive wfr {wfr0}");
    for r in &uncoupled {
        assert_eq!(r.4, "ok");
        assert!(
            (r.1 / wfr0 - 1.0).abs() < 0.1,
            "k_g = 0, G_P {}: wfr {} vs {wfr0}",
            r.0,
            r.1
        );
    }
    let crossed = rows(3.0);
    let upto: Vec<_> = crossed.iter().filter(|r| r.0 <= 4e3).collect();
    assert_eq!(upto.len(), 3);
    for pair in upto.windows(2) {
        assert!(pair[1].1 < pair[0].1, "wfr falls: {:?}", pair);
        assert!(pair[1].2 > pair[0].2, "mcrit rises: {:?}", pair);
    }
    let at4 = upto[2];
    assert!(
        at4.1 < 0.1 * wfr0 && at4.3.abs() < 0.05 * uncoupled[0].3.abs(),
        "near cancellation: {at4:?}"
    );
    let beyond = crossed.iter().find(|r| r.0 == 8e3).unwrap();
    assert!(
        beyond.1 > 10.0 * at4.1 && beyond.3 < 0.0,
        "over-compensated: {beyond:?}"
    );
    let last = crossed.iter().find(|r| r.0 == 2e4).unwrap();
    assert_eq!(last.4, tablegen::sweep::SATURATED);
}

fn rule_of(text: &str) -> (String, String) {
    match tablegen::parse(text) {
        Err(ConfigError::Rule { key, rule }) => (key, rule),
        other => panic!("expected a rule error, got {other:?}"),
    }
}

#[test]
fn bad_active_pockets_are_refused_with_the_key() {
    let cases = [
        (
            "port-a-recess = 1, port-b-recess = 3",
            "port-a-recess = 3, port-b-recess = 1",
            "active.valves[0].port-a-recess",
        ),
        (
            "port-a-recess = 2, port-b-recess = 4",
            "port-a-recess = 2, port-b-recess = 5",
            "active.valves[1].port-b-recess",
        ),
        (
            "port-a-recess = 2, port-b-recess = 4",
            "port-a-recess = 1, port-b-recess = 4",
            "active.valves[1].port-a-recess",
        ),
        ("axis = \"y\"", "axis = \"x\"", "active.valves[1].axis"),
        (
            "frequency-ratio = [0.5, 1.0, 2.0]",
            "frequency-ratio = [0.0, 1.0]",
            "sweep.frequency-ratio",
        ),
        (
            "gain-cross = [0.0, 3.0]",
            "gain-cross = []",
            "sweep.gain-cross",
        ),
        (
            "gain-cross = [0.0, 3.0]",
            "gain-cross = [0.0]\ngain-pressure = [0.0]",
            "sweep.gain-pressure",
        ),
        (
            "damping-ratio = 0.7",
            "damping-ratio = -0.7",
            "active.valve.damping-ratio",
        ),
        (
            "speed-rpm = 1500.0",
            "speed-rpm = 1500.0\nrotation = \"y-to-x\"",
            "operating.rotation",
        ),
    ];
    for (from, to, key) in cases {
        assert!(CONFIG.contains(from), "{from}");
        let (k, r) = rule_of(&CONFIG.replacen(from, to, 1));
        assert_eq!(k, key, "{to}: {r}");
    }
    // Gain axes without [active], and k_g on a tilting-pad bearing's valves.
    let start = CONFIG.find("[active]").unwrap();
    let end = CONFIG.find("[sweep]").unwrap();
    let passive = format!("{}{}", &CONFIG[..start], &CONFIG[end..]);
    assert_eq!(rule_of(&passive).0, "sweep.gain-p");
    let tilting = include_str!("../../../configs/active_tpjb_4pad_lbp.toml").replacen(
        "gain-d = [0.0, 20.0]",
        "gain-d = [0.0, 20.0]\ngain-cross = [1.0]",
        1,
    );
    assert_eq!(rule_of(&tilting).0, "sweep.gain-cross");
    // An unknown key of the recess-pair section.
    let unknown = CONFIG.replacen("axis = \"x\",", "axis = \"x\", port-a-pad = 1,", 1);
    assert!(
        matches!(tablegen::parse(&unknown), Err(ConfigError::Parse(e)) if e.contains("port-a-pad"))
    );
}
