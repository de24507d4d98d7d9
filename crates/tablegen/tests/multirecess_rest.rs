//! Multirecess tables at rest over physical axes (issue 12): `operating.speed-rpm = 0` with
//! `sweep.frequency-hz`, and a speed axis `sweep.speed-rpm` through 0.
//!
//! - At rest, the rows over `frequency-hz` hold the physical coefficients of
//!   `bearing_geometry::multirecess::MultirecessModel::coefficients` at each row's
//!   frequency, computed here directly from a bearing described by hand (tolerance
//!   [`DIRECT_TOL`]); with recess compressibility they depend on the frequency, without it
//!   they do not (within [`FLAT_TOL`]).
//! - A speed axis `[0, N]`: the rows at N equal those of the table at N alone bit for bit,
//!   the rows at 0 equal those of a table at rest solved for the same loads (the equilibrium
//!   positions of two Newton runs, within [`REST_TOL`]).
//! - Bad input: a speed axis through 0 for another family, with active pockets, a frequency
//!   ratio at rest.

use bearing_geometry::multirecess::{
    Feed, MultirecessBearing, MultirecessModel, Operating, Restrictor, RestrictorKind,
};
use reynolds_core::Cavitation;
use tablegen::{ConfigError, FlatTable};

/// The table's coefficients and the direct computation run the same code on the same
/// position, but the table's position comes back through the attitude in degrees (and the
/// eccentricity ratio): round-off only.
const DIRECT_TOL: f64 = 1e-9;

/// Without compressibility the recess balance is frequency independent, so Z = K + j w B
/// exactly and the rows differ by round-off of the complex solve.
const FLAT_TOL: f64 = 1e-9;

/// Rows at 0 of a mixed axis against a table at rest: the same loads, solved by Newton
/// (axis load) in one and at the prescribed eccentricity (Newton on the attitude) in the
/// other; both converge to the solver tolerance (1e-8 relative residual at most).
const REST_TOL: f64 = 1e-6;

const AT_REST: &str = r#"
[bearing]
type = "multirecess"
length-to-diameter = 1.0
recesses = { count = 4, arc-deg = 60.0, length-fraction = 0.5, first-center-deg = 0.0, depth-m = 5.0e-4 }
restrictor = { type = "capillary", design-pressure-ratio = 0.5 }
[operating]
diameter-m = 0.1
clearance-m = 1.0e-4
viscosity-pa-s = 0.02
speed-rpm = 0.0
supply-pressure-pa = 2.0e6
bulk-modulus-pa = 1.5e9
[sweep]
eccentricity = [0.2, 0.5]
frequency-hz = [0.0, 100.0, 1000.0]
[solver]
cavitation = "reynolds"
grid = { circumferential = 20, axial = 10 }
[output]
name = "rest"
"#;

const FREQS_HZ: [f64; 3] = [0.0, 100.0, 1000.0];
const COEFFS: [&str; 8] = [
    "kxx_n_per_m",
    "kxy_n_per_m",
    "kyx_n_per_m",
    "kyy_n_per_m",
    "cxx_n_s_per_m",
    "cxy_n_s_per_m",
    "cyx_n_s_per_m",
    "cyy_n_s_per_m",
];

fn table(text: &str) -> FlatTable {
    let plan = tablegen::parse(text).unwrap();
    let result = tablegen::run(&plan, &|| {}).unwrap();
    FlatTable::from_table(&result.table)
}

fn col<'a>(t: &'a FlatTable, name: &str) -> &'a [f64] {
    t.column(name).unwrap_or_else(|| panic!("no column {name}"))
}

fn status(t: &FlatTable, r: usize) -> &str {
    &t.status[r]
}

/// The physical coefficients of row `r` as [k (2x2), b (2x2)] flattened.
fn physical(t: &FlatTable, r: usize) -> [f64; 8] {
    COEFFS.map(|c| col(t, c)[r])
}

/// Largest difference relative to the largest entry of each matrix.
fn off_by(got: &[f64; 8], want: &[f64; 8]) -> f64 {
    let mut worst: f64 = 0.0;
    for m in [0..4, 4..8] {
        let norm = want[m.clone()].iter().fold(0.0f64, |a, v| a.max(v.abs()));
        for i in m {
            let d = (got[i] - want[i]).abs() / norm;
            assert!(d.is_finite(), "non-finite: {} vs {}", got[i], want[i]);
            worst = worst.max(d);
        }
    }
    worst
}

fn model(bulk_modulus_pa: Option<f64>) -> MultirecessModel {
    let bearing = MultirecessBearing::four_recess_on_recess(
        60f64.to_radians(),
        0.5,
        5.0e-4,
        Restrictor::Design {
            kind: RestrictorKind::Capillary,
            pressure_ratio: 0.5,
        },
    )
    .unwrap();
    let op = Operating {
        diameter_m: 0.1,
        length_m: 0.1,
        clearance_m: 1.0e-4,
        viscosity_pa_s: 0.02,
        speed_rad_s: 0.0,
        feed: Feed::Supplied { pressure_pa: 2.0e6 },
        bulk_modulus_pa,
    };
    let grid = tablegen::parse(AT_REST).unwrap().grid;
    MultirecessModel::new(&bearing, &op, &grid, Cavitation::SwiftStieber).unwrap()
}

/// The table at rest over frequency-hz equals the core's coefficients at each frequency;
/// with compressibility they change with it, without it they do not.
#[test]
fn rest_rows_over_frequency_equal_the_core() {
    for bulk in [Some(1.5e9), None] {
        let text = match bulk {
            Some(_) => AT_REST.to_string(),
            None => AT_REST.replace("bulk-modulus-pa = 1.5e9\n", ""),
        };
        let t = table(&text);
        let m = model(bulk);
        assert_eq!(t.len(), 2 * FREQS_HZ.len());
        let mut worst: f64 = 0.0;
        for r in 0..t.len() {
            assert_eq!(status(&t, r), "ok", "row {r}");
            let f = FREQS_HZ[r % FREQS_HZ.len()];
            assert_eq!(col(&t, "frequency_hz")[r], f);
            assert!(col(&t, "freq_ratio")[r].is_nan(), "no ratio at rest");
            let e = col(&t, "eccentricity")[r];
            let att = col(&t, "attitude_deg")[r].to_radians();
            let sol = m.at_eccentricity(e, att).unwrap();
            let co = m
                .coefficients(&sol, 2.0 * std::f64::consts::PI * f)
                .unwrap();
            let (k, b) = (co.stiffness_n_per_m, co.damping_n_s_per_m);
            let want = [
                k[0][0], k[0][1], k[1][0], k[1][1], b[0][0], b[0][1], b[1][0], b[1][1],
            ];
            worst = worst.max(off_by(&physical(&t, r), &want));
            // The dimensionless stiffness is k C / W of the same row.
            let w = col(&t, "load_n")[r];
            let kxx = col(&t, "kxx")[r];
            assert!(((kxx * w / 1.0e-4) - k[0][0]).abs() <= DIRECT_TOL * k[0][0].abs());
        }
        println!("bulk {bulk:?}: table vs core {worst:.2e}");
        assert!(worst <= DIRECT_TOL, "table vs core {worst:.3e}");
        // Frequency dependence: the rows of point 0 at 0 Hz and at 1000 Hz.
        let spread = off_by(&physical(&t, 2), &physical(&t, 0));
        println!("bulk {bulk:?}: 1000 Hz vs 0 Hz {spread:.3e}");
        match bulk {
            Some(_) => assert!(spread > 0.1, "compressibility: {spread:.3e}"),
            None => assert!(spread <= FLAT_TOL, "incompressible: {spread:.3e}"),
        }
    }
}

const MIXED: &str = r#"
[bearing]
type = "multirecess"
length-to-diameter = 1.0
recesses = { count = 4, arc-deg = 60.0, length-fraction = 0.5, first-center-deg = 0.0, depth-m = 5.0e-4 }
restrictor = { type = "capillary", design-pressure-ratio = 0.5 }
[operating]
diameter-m = 0.1
clearance-m = 1.0e-4
viscosity-pa-s = 0.02
supply-pressure-pa = 2.0e6
bulk-modulus-pa = 1.5e9
[sweep]
speed-rpm = [0.0, 3000.0]
load-n = [2000.0, 5000.0]
frequency-hz = [0.0, 100.0, 1000.0]
[solver]
cavitation = "reynolds"
grid = { circumferential = 20, axial = 10 }
[output]
name = "mixed"
"#;

/// Names of every column (axes and quantities) of a table.
fn names(t: &FlatTable) -> Vec<String> {
    t.columns.iter().map(|(n, _)| n.clone()).collect()
}

/// A speed axis through 0: rows at N are those of the table at N alone, bit for bit; rows
/// at 0 are those of the table at rest.
#[test]
fn mixed_speed_axis_rows_equal_their_own_tables() {
    let t = table(MIXED);
    let alone = table(&MIXED.replace("speed-rpm = [0.0, 3000.0]", "speed-rpm = [3000.0]"));
    let nr = alone.len();
    assert_eq!(t.len(), 2 * nr);
    let speed = col(&t, "speed_rpm");
    assert!(speed[..nr].iter().all(|&n| n == 0.0));
    assert!(speed[nr..].iter().all(|&n| n == 3000.0));
    // Running rows: every column of the table at N alone, bit for bit.
    for name in names(&alone) {
        let (a, b) = (&col(&t, &name)[nr..], col(&alone, &name));
        for r in 0..nr {
            assert!(
                a[r].to_bits() == b[r].to_bits() || (a[r].is_nan() && b[r].is_nan()),
                "{name} row {r}: {} vs {}",
                a[r],
                b[r]
            );
        }
        assert_eq!(&t.status[nr..], &alone.status[..]);
    }
    // Rows at rest: the table at rest at the eccentricities the loads produced.
    let ecc: Vec<f64> = (0..2).map(|p| col(&t, "eccentricity")[p * 3]).collect();
    let rest = table(&AT_REST.replace(
        "eccentricity = [0.2, 0.5]",
        &format!("eccentricity = [{:?}, {:?}]", ecc[0], ecc[1]),
    ));
    for r in 0..nr {
        assert_eq!(status(&t, r), "ok");
        assert_eq!(status(&rest, r), "ok");
        assert!(col(&t, "freq_ratio")[r].is_nan() && col(&t, "flow_in")[r].is_nan());
        assert_eq!(col(&t, "sommerfeld")[r], 0.0);
        assert_eq!(col(&t, "cxx")[r], 0.0);
        let d = off_by(&physical(&t, r), &physical(&rest, r));
        let w = (col(&t, "load_n")[r], col(&rest, "load_n")[r]);
        assert!((w.0 - w.1).abs() <= REST_TOL * w.0, "load {w:?}");
        assert!(d <= REST_TOL, "row {r}: mixed vs rest {d:.3e}");
        for q in [
            "hmin_m",
            "pmax_pa",
            "flow_in_m3_per_s",
            "kxx",
            "recess_pressure_1_pa",
        ] {
            let (a, b) = (col(&t, q)[r], col(&rest, q)[r]);
            assert!(
                (a - b).abs() <= REST_TOL * b.abs(),
                "{q} row {r}: {a} vs {b}"
            );
        }
    }
    let h = tablegen::parse(MIXED).unwrap();
    let result = tablegen::run(&h, &|| {}).unwrap();
    let attr = result
        .table
        .attribute("at_rest")
        .expect("at_rest attribute");
    assert!(
        attr.contains("speed_rpm = 0") && attr.contains("NaN"),
        "{attr}"
    );
}

fn refused(text: &str, key: &str, words: &str) {
    match tablegen::parse(text) {
        Err(ConfigError::Rule { key: k, rule }) => {
            assert_eq!(k, key, "{rule}");
            assert!(rule.contains(words), "{key}: {rule}");
        }
        Err(e) => panic!("{key}: wrong error {e}"),
        Ok(_) => panic!("{key}: accepted"),
    }
}

#[test]
fn bad_rest_axes_are_refused() {
    refused(
        &AT_REST.replace(
            "frequency-hz = [0.0, 100.0, 1000.0]",
            "frequency-ratio = [1.0, 2.0]",
        ),
        "sweep.frequency-ratio",
        "at rest",
    );
    refused(
        &AT_REST.replace(
            "frequency-hz = [0.0, 100.0, 1000.0]",
            "frequency-hz = [-1.0]",
        ),
        "sweep.frequency-hz",
        ">= 0",
    );
    refused(
        &MIXED.replace("speed-rpm = [0.0, 3000.0]", "speed-rpm = [-1.0, 3000.0]"),
        "sweep.speed-rpm",
        "positive",
    );
}
