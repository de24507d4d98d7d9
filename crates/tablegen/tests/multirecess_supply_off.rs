//! The supply off in multirecess tables (issue 12): `supply-pressure-pa = 0`, the supply line
//! at ambient pressure with the restrictors in place.
//!
//! - With recesses over the full length (`length-fraction = 1`, allowed only when every
//!   supply pressure of the table is 0) the lands are those of the axially grooved
//!   fixed-geometry bearing with grooves at ambient pressure at the recess positions (groove
//!   width = recess arc, same first centre): the table's rows equal an independent solve of
//!   `bearing_geometry::JournalBearing::grooved` with the journal family's `Model` at each
//!   row's position, on the same land nodes. Source: the equivalence itself (both are the
//!   Reynolds equation on the same lands with ambient pressure on the groove edges);
//!   tolerance [`OFF_TOL`].
//! - The supply-off rows of the bundled `configs/multirecess_supply_off.toml` have honest
//!   flows: no pumping power, every recess the film pressurizes returns oil to the line,
//!   the recesses at ambient sit there to the deep film's resolution.
//! - Bad input: the supply off at rest, a designed orifice with no positive design
//!   pressure, full-length recesses with a supply.

use bearing_geometry::{GridSpec, JournalBearing, Model};
use reynolds_core::Cavitation;
use tablegen::{ConfigError, FlatTable};

/// The deep recess film's Couette flux is created where a recess edge cavitates and leaves
/// through the bearing ends along the full-length recess, which raises the recess pressure
/// by about `3 (L/D)^2 / DEEP_FILM^2 = 3e-4` of the pressure unit mu Omega (R/C)^2 (as in
/// `bearing-geometry`'s `OFF_TOL` test). That error is absolute: relative to the table's
/// groups it grows as the load falls. Observed (40 x 13): S within 9e-4, K and B within
/// 1.8e-4 of their norms at eps 0.6 (S 0.58) but 1.1e-2 and 1.3e-2 at eps 0.3 (S 2.5, the
/// orifice; 7.6e-3, 8.5e-3 the capillary): 2e-2.
const OFF_TOL: f64 = 2e-2;

const GROOVED: &str = r#"
[bearing]
type = "multirecess"
length-to-diameter = 1.0
recesses = { count = 4, arc-deg = 30.0, length-fraction = 1.0, first-center-deg = 45.0, depth-m = 5.0e-4 }
restrictor = { type = "capillary", design-pressure-ratio = 0.5 }
[operating]
diameter-m = 0.1
clearance-m = 1.0e-4
viscosity-pa-s = 0.02
speed-rpm = 3000.0
supply-pressure-pa = 0.0
[sweep]
eccentricity = [0.3, 0.6]
frequency-ratio = [1.0]
[solver]
cavitation = "reynolds"
grid = { circumferential = 40, axial = 13 }
[output]
name = "grooved"
"#;

fn table(text: &str) -> FlatTable {
    let plan = tablegen::parse(text).unwrap();
    let result = tablegen::run(&plan, &|| {}).unwrap();
    FlatTable::from_table(&result.table)
}

fn col<'a>(t: &'a FlatTable, name: &str) -> &'a [f64] {
    t.column(name).unwrap_or_else(|| panic!("no column {name}"))
}

fn matrix(t: &FlatTable, r: usize, k: char) -> [[f64; 2]; 2] {
    let v = |ij: &str| col(t, &format!("{k}{ij}"))[r];
    [[v("xx"), v("xy")], [v("yx"), v("yy")]]
}

fn off_by(got: &[[f64; 2]; 2], want: &[[f64; 2]; 2]) -> f64 {
    let norm = want.iter().flatten().map(|v| v * v).sum::<f64>().sqrt();
    let diff = (0..4)
        .map(|i| got[i / 2][i % 2] - want[i / 2][i % 2])
        .map(|d| d * d)
        .sum::<f64>()
        .sqrt();
    diff / norm
}

/// Full-length recesses with the supply off = the axially grooved bearing (module doc).
#[test]
fn supply_off_full_length_recesses_are_the_grooved_bearing() {
    for restrictor in [
        r#"restrictor = { type = "capillary", design-pressure-ratio = 0.5 }"#,
        r#"restrictor = { type = "orifice", diameter-m = 3.0e-4, discharge-coefficient = 0.6 }"#,
    ] {
        let text = if restrictor.contains("orifice") {
            GROOVED
                .replace(
                    r#"restrictor = { type = "capillary", design-pressure-ratio = 0.5 }"#,
                    r#"restrictor = { type = "orifice", diameter-m = 3.0e-4, discharge-coefficient = 0.6 }"#,
                )
                .replace("supply-pressure-pa = 0.0", "supply-pressure-pa = 0.0\ndensity-kg-m3 = 870.0")
        } else {
            GROOVED.to_string()
        };
        let t = table(&text);
        let jb = JournalBearing::grooved(1.0, 4, 30.0, 45.0, 0.0, 0.0, 0.5).unwrap();
        // The multirecess grid over the half length (13 nodes, mid-plane symmetry) has the
        // nodes of the journal family's grid of 2 (13 - 1) axial intervals.
        let jm = Model::new(&jb, &GridSpec::uniform(40, 24), Cavitation::SwiftStieber).unwrap();
        for r in 0..t.len() {
            assert_eq!(t.status[r], "ok", "row {r}");
            let (e, att) = (
                col(&t, "eccentricity")[r],
                col(&t, "attitude_deg")[r].to_radians(),
            );
            let (js, _) = jm.at_position(e * att.cos(), e * att.sin(), None).unwrap();
            let d = js.dimensionless();
            // The grooved film's force at the table's position is along the load line.
            let fy = js.force[1].abs() / js.force[0].hypot(js.force[1]);
            let s = col(&t, "sommerfeld")[r];
            let ds = (s - d.sommerfeld).abs() / d.sommerfeld;
            let (k, b) = (matrix(&t, r, 'k'), matrix(&t, r, 'c'));
            let (dk, db) = (off_by(&k, &d.k), off_by(&b, &d.c));
            println!(
                "{restrictor:.40} e {e}: S {s:.6} vs {:.6} ({ds:.1e}), F_y/|F| {fy:.1e}, K off {dk:.1e}, B off {db:.1e}",
                d.sommerfeld
            );
            assert!(
                js.force[0] < 0.0,
                "the grooved film carries no load along x"
            );
            assert!(fy < OFF_TOL, "grooved force off the load line by {fy:e}");
            assert!(ds < OFF_TOL, "S {s} vs grooved {}", d.sommerfeld);
            assert!(dk < OFF_TOL, "K {k:?} vs grooved {:?}", d.k);
            assert!(db < OFF_TOL, "B {b:?} vs grooved {:?}", d.c);
            // Recesses at ambient: no recess above the deep film's resolution.
            let pu = 0.02 * 3000.0 * std::f64::consts::PI / 30.0 * (0.05f64 / 1e-4).powi(2);
            for k in 1..=4 {
                let p = col(&t, &format!("recess_pressure_{k}_pa"))[r];
                assert!(p.abs() < OFF_TOL * pu, "recess {k} at {p} Pa");
            }
        }
    }
}

/// The supply-off rows of the bundled config: no pumping power, a net flow returned to the
/// line, every recess above the deep film's resolution returning oil, recesses at ambient
/// (`6 arc / DEEP_FILM^2` of the pressure unit: 6.3e-4 for 60 deg) carrying next to none.
#[test]
fn supply_off_rows_have_honest_flows() {
    let text = include_str!("../../../configs/multirecess_supply_off.toml");
    let t = table(text);
    let pu = 0.02 * 3000.0 * std::f64::consts::PI / 30.0 * (0.05f64 / 1e-4).powi(2);
    let resolution = 6.0 * 60f64.to_radians() / 1e4 * pu;
    let mut off_rows = 0;
    for r in 0..t.len() {
        assert_eq!(t.status[r], "ok", "row {r}");
        let ps = col(&t, "supply_pressure")[r];
        let q = col(&t, "supply_flow_m3_per_s")[r];
        let power = col(&t, "pumping_power_w")[r];
        if ps > 0.0 {
            assert!(
                q > 0.0 && power > 0.0,
                "supplied row {r}: Q {q}, power {power}"
            );
            continue;
        }
        off_rows += 1;
        assert_eq!(
            power.to_bits(),
            0f64.to_bits(),
            "row {r}: pumping power {power}"
        );
        assert!(
            q < 0.0,
            "row {r}: the supply-off bearing draws {q} m^3/s from the line"
        );
        let mut sum = 0.0;
        let mut pressurized = 0;
        for k in 1..=4 {
            let p = col(&t, &format!("recess_pressure_{k}_pa"))[r];
            let qk = col(&t, &format!("recess_flow_{k}_m3_per_s"))[r];
            sum += qk;
            assert!(p >= 0.0, "row {r}: recess {k} below ambient ({p} Pa)");
            if p > resolution {
                pressurized += 1;
                assert!(qk < 0.0, "row {r}: pressurized recess {k} draws {qk}");
            }
        }
        assert!(
            pressurized >= 1,
            "row {r}: no recess pressurized by the film"
        );
        assert!(
            (sum - q).abs() <= 1e-12 * q.abs(),
            "row {r}: sum {sum} vs {q}"
        );
        let flow_in = col(&t, "flow_in")[r];
        assert!(
            flow_in < 0.0,
            "row {r}: flow_in {flow_in}: the net supply flow is returned"
        );
    }
    assert_eq!(off_rows, 6);
}

fn rule_of(text: &str) -> (String, String) {
    match tablegen::parse(text) {
        Err(ConfigError::Rule { key, rule }) => (key, rule),
        other => panic!("expected a rule error, got {other:?}"),
    }
}

/// The supply off's rules: a running journal, a sized restrictor, full-length recesses only
/// without a supply.
#[test]
fn supply_off_rules_name_their_key() {
    let rest = GROOVED
        .replace("length-fraction = 1.0", "length-fraction = 0.5")
        .replace("speed-rpm = 3000.0", "speed-rpm = 0.0")
        .replace("frequency-ratio = [1.0]\n", "");
    let (key, rule) = rule_of(&rest);
    assert_eq!(key, "operating.supply-pressure-pa", "{rule}");
    assert!(rule.contains("running journal"), "{rule}");
    let orifice = GROOVED
        .replace("length-fraction = 1.0", "length-fraction = 0.5")
        .replace(
            r#"type = "capillary", design-pressure-ratio"#,
            r#"type = "orifice", design-pressure-ratio"#,
        )
        .replace(
            "supply-pressure-pa = 0.0",
            "supply-pressure-pa = 0.0\ndensity-kg-m3 = 870.0",
        );
    let (key, rule) = rule_of(&orifice);
    assert_eq!(key, "operating.supply-pressure-pa", "{rule}");
    assert!(rule.contains("design supply pressure"), "{rule}");
    let supplied = GROOVED.replace(
        "eccentricity = [0.3, 0.6]",
        "eccentricity = [0.3, 0.6]\nsupply-pressure-pa = [0.0, 1.0e6]",
    );
    let (key, rule) = rule_of(&supplied);
    assert_eq!(key, "bearing.recesses.length-fraction", "{rule}");
    assert!(rule.contains("supply off"), "{rule}");
}
