//! Issue 14, starvation through configs: `solver.supply-film-fraction` (the film fraction of
//! the oil at every land's leading edge, JFO) on Lund & Thomsen's two-axial-groove bearing,
//! L/D 0.5 (docs/jfo.md, "Starved bearings in tables").
//!
//! What the issue asks, on tables: lowering the supply lowers the load capacity at a given
//! eccentricity (raises the eccentricity at a given S) and moves the loaded land's full film
//! downstream, monotonically; fraction 1 is the flooded table exactly; every point balances
//! its mass (supply = side flow + what leaves the lands) to 1e-8 relative.

mod support;
use support::{col, sweep};
use tablegen::config::ConfigError;
use tablegen::Table;

fn config(points: &str, cavitation: &str, supply: Option<f64>) -> String {
    let supply = supply.map_or(String::new(), |f| {
        let v = if f.is_nan() {
            "nan".into()
        } else {
            format!("{f:?}")
        };
        format!("supply-film-fraction = {v}")
    });
    format!(
        r#"[bearing]
type = "plain"
length-to-diameter = 0.5
grooves = {{ count = 2, width-deg = 20.0, first-center-deg = 90.0 }}
[sweep]
{points}
frequency-ratio = [1.0]
[solver]
cavitation = {cavitation}
{supply}
grid = {{ circumferential = 40, axial = 20 }}
error-estimate = false
[output]
name = "starved"
"#
    )
}

const AT_ECCENTRICITY: &str = "eccentricity = [0.6]";
/// Flooded first, then lower supplies.
const FRACTIONS: [f64; 5] = [1.0, 0.9, 0.7, 0.6, 0.5];

/// The loaded land (land 2, 280 to 440 deg): where its full film starts on the mid-plane
/// row. A starved inlet is cavitated from the first interior node to the reformation
/// (`cavity_end_deg_2`); otherwise the full film starts at the leading edge.
fn full_film_start(t: &Table, row: usize) -> f64 {
    let first_interior = 280.0 + 160.0 / 39.0;
    let start = t.value("cavity_start_deg_2", row).unwrap();
    if (start - first_interior).abs() < 1e-9 {
        t.value("cavity_end_deg_2", row).unwrap()
    } else {
        280.0
    }
}

fn starved(points: &str, f: f64) -> Table {
    let supply = (f < 1.0).then_some(f);
    sweep(&config(points, r#""jfo""#, supply))
}

#[test]
fn lower_supply_lowers_the_load_and_moves_the_full_film_downstream() {
    let tables: Vec<Table> = FRACTIONS
        .iter()
        .map(|&f| starved(AT_ECCENTRICITY, f))
        .collect();
    // At eps 0.6, measured at 40 x 20: S = 0.32685, 0.32692, 0.34852, 0.38852, 0.51795 (the
    // load W ~ 1/S falls to 0.63 of the flooded one at 0.5), the full film starting at 280,
    // 280, 296.4, 308.7, 325.1 deg.
    let s: Vec<f64> = tables.iter().map(|t| col(t, "sommerfeld")[0]).collect();
    let start: Vec<f64> = tables.iter().map(|t| full_film_start(t, 0)).collect();
    for k in 1..FRACTIONS.len() {
        assert!(s[k] > s[k - 1], "S {:?} at fractions {FRACTIONS:?}", s);
        assert!(start[k] >= start[k - 1], "full film from {start:?}");
    }
    assert!(s[4] > 1.4 * s[0], "S {s:?}");
    assert_eq!(start[0], 280.0);
    assert!(start[2] > 280.0 && start[4] > start[2] + 20.0, "{start:?}");
    // The unloaded land passes less oil into the next groove as the supply falls.
    let carried: Vec<f64> = tables.iter().map(|t| col(t, "flow_out_1")[0]).collect();
    for k in 1..FRACTIONS.len() {
        assert!(carried[k] < carried[k - 1], "{carried:?}");
    }
}

#[test]
fn lower_supply_raises_the_eccentricity_at_a_given_load() {
    let points = "sommerfeld = [0.5, 0.3]";
    let e: Vec<Vec<f64>> = FRACTIONS
        .iter()
        .map(|&f| col(&starved(points, f), "eccentricity"))
        .collect();
    for k in 1..FRACTIONS.len() {
        for p in 0..2 {
            assert!(e[k][p] > e[k - 1][p], "eccentricity {e:?}");
        }
    }
}

#[test]
fn full_supply_is_the_flooded_table() {
    let points = "sommerfeld = [2.03, 0.5, 0.151]";
    let flooded = sweep(&config(points, r#""jfo""#, None));
    let one = sweep(&config(points, r#""jfo""#, Some(1.0)));
    assert_eq!(one.quantities.len(), flooded.quantities.len());
    for (a, b) in one.quantities.iter().zip(&flooded.quantities) {
        let same = a
            .values
            .iter()
            .zip(&b.values)
            .all(|(x, y)| x.to_bits() == y.to_bits());
        assert!(same && a.name == b.name, "{}", a.name);
    }
    assert_eq!(one.attribute("cavitation"), flooded.attribute("cavitation"));
    assert_eq!(one.attribute("supply_film_fraction"), None);
}

/// supply = side flow + what leaves the lands, per point, from the table: `flow_in` (the
/// model's supply) against the lands' side flows and outflows, which come from each land's
/// face flows (docs/jfo.md); and `mass_imbalance`, the lands' discrete balance.
#[track_caller]
fn assert_balanced(t: &Table, lands: usize) {
    for row in 0..t.len() {
        let q = t.value("flow_in", row).unwrap();
        let (mut supplied, mut left) = (0.0, 0.0);
        for k in 1..=lands {
            supplied += t.value(&format!("flow_in_{k}"), row).unwrap();
            left += t.value(&format!("flow_side_{k}"), row).unwrap()
                + t.value(&format!("flow_out_{k}"), row).unwrap();
        }
        assert!(
            (q - left).abs() <= 1e-8 * q,
            "row {row}: supply {q}, side + out {left}"
        );
        assert!(
            (q - supplied).abs() <= 1e-12 * q,
            "row {row}: {q} vs {supplied}"
        );
        let side = t.value("flow_side", row).unwrap() * q;
        let out: f64 = (1..=lands)
            .map(|k| t.value(&format!("flow_out_{k}"), row).unwrap())
            .sum();
        assert!((q - side - out).abs() <= 1e-8 * q, "row {row}");
        let imbalance = t.value("mass_imbalance", row).unwrap();
        assert!(imbalance <= 1e-12, "row {row}: {imbalance:e}");
    }
}

#[test]
fn every_point_balances_its_mass() {
    // At fraction 0.6 the light load S = 2.03 finds no equilibrium (Newton's residual stays
    // 1 after 30 iterations, measured); 0.8 has it.
    for (points, f) in [
        ("sommerfeld = [2.03, 0.5, 0.151, 0.086]", 1.0),
        ("sommerfeld = [2.03, 0.5, 0.151, 0.086]", 0.8),
        ("sommerfeld = [0.5, 0.151, 0.086]", 0.6),
    ] {
        let t = starved(points, f);
        assert_balanced(&t, 2);
        if f < 1.0 {
            // The film takes at most what the grooves supply, the fraction's share of a full
            // film's Couette flow through the lands' leading edges (2 pi f in the group):
            // all of it where every edge is starved, less where an edge floods (its
            // backflow exceeds the supply's shortfall, docs/jfo.md "Starved leading edge").
            let supplied = 2.0 * std::f64::consts::PI * f;
            let q = col(&t, "flow_in");
            assert!(q.iter().all(|&q| q <= supplied * (1.0 + 1e-12)), "{q:?}");
            assert!((q[0] - supplied).abs() < 1e-12 * supplied, "{q:?}");
        }
    }
}

#[test]
fn starved_jfo_beside_swift_stieber() {
    let points = "sommerfeld = [0.5, 0.151]";
    let mixed = sweep(&config(points, r#"["reynolds", "jfo"]"#, Some(0.6)));
    let jfo = sweep(&config(points, r#""jfo""#, Some(0.6)));
    let reynolds = sweep(&config(points, r#""reynolds""#, None));
    for (m, single) in [(0, &reynolds), (1, &jfo)] {
        for q in &single.quantities {
            for r in 0..single.len() {
                let got = mixed.value(&q.name, 2 * r + m).unwrap();
                assert_eq!(got.to_bits(), q.values[r].to_bits(), "{}", q.name);
            }
        }
    }
    let attr = mixed.attribute("cavitation").unwrap();
    assert!(attr.contains("film fraction 0.6"), "{attr}");
    assert!(mixed
        .attribute("supply_film_fraction")
        .unwrap()
        .starts_with("0.6 "));
    assert!(jfo
        .attribute("cavitation")
        .unwrap()
        .contains("starved grooves"));
}

#[track_caller]
fn refused(text: &str, words: &str) {
    match tablegen::parse(text) {
        Err(ConfigError::Rule { key, rule }) => {
            assert_eq!(key, "solver.supply-film-fraction", "{rule}");
            assert!(rule.contains(words), "{rule}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn supply_rules() {
    let p = AT_ECCENTRICITY;
    refused(
        &config(p, r#""reynolds""#, Some(0.5)),
        "needs mass-conserving",
    );
    refused(
        &config(p, r#"["reynolds", "gumbel"]"#, Some(0.5)),
        "needs mass-conserving",
    );
    for bad in [0.0, -0.1, 1.5, f64::NAN] {
        refused(&config(p, r#""jfo""#, Some(bad)), "(0, 1]");
    }
    assert!(tablegen::parse(&config(p, r#"["reynolds", "jfo"]"#, Some(0.5))).is_ok());
}
