//! Issue 15, tables: thermal (THD) tables of fixed-geometry journal bearings
//! (`[lubricant]`, `[thermal]`, family/thermal_journal.rs, docs/thermal.md): the config's
//! rules, and a table's thermal columns against the direct solve of the same points.

mod support;
use bearing_geometry::thermal::land::BushData;
use bearing_geometry::thermal::{
    IsoGrade, JournalOperating, Lubricant, PicardOptions, ThermalJournal, ThermalWalls,
};
use bearing_geometry::{GridSpec, JournalBearing, Model, NewtonOptions};
use reynolds_core::Cavitation;
use support::{col, sweep};
use tablegen::config::ConfigError;

const BEARING: &str = r#"[bearing]
type = "plain"
length-to-diameter = 0.5
grooves = { count = 2, width-deg = 20.0, first-center-deg = 90.0 }
"#;

const OPERATING: &str = "[operating]\ndiameter-m = 0.1\nclearance-m = 1.0e-4\n";
const LUBRICANT: &str = "[lubricant]\ngrade = \"VG32\"\n";
const THERMAL: &str = r#"[thermal]
model = "conducting"
supply-temperature-c = 40.0
carry-over = 0.7
bush-thickness-m = 0.02
bush-conductivity-w-per-m-k = 50.0
bush-outer-htc-w-per-m2-k = 50.0
ambient-temperature-c = 25.0
"#;
const SWEEP: &str = "[sweep]\nspeed-rpm = [2000.0, 4000.0]\nload-n = [2000.0, 8000.0]\n";
const SOLVER: &str = "[solver]\ncavitation = \"reynolds\"\ngrid = { circumferential = 24, axial = 11 }\nerror-estimate = false\n";
const OUTPUT: &str = "[output]\nname = \"thermal\"\n";

fn config(parts: &[&str]) -> String {
    parts.concat()
}

fn base() -> Vec<&'static str> {
    vec![
        BEARING, OPERATING, LUBRICANT, THERMAL, SWEEP, SOLVER, OUTPUT,
    ]
}

fn rule_key(text: &str) -> (String, String) {
    match tablegen::parse(text) {
        Err(ConfigError::Rule { key, rule }) => (key, rule),
        Err(e) => panic!("not a rule error: {e}"),
        Ok(_) => panic!("accepted:\n{text}"),
    }
}

#[test]
fn thermal_columns_equal_the_direct_solve() {
    let text = config(&base());
    let t = sweep(&text);
    let bearing = JournalBearing::grooved(0.5, 2, 20.0, 90.0, 0.0, 0.0, 0.5).unwrap();
    let grid = GridSpec {
        mid_plane_symmetry: false,
        ..GridSpec::uniform(24, 11)
    };
    let tj = ThermalJournal::new(Model::new(&bearing, &grid, Cavitation::SwiftStieber).unwrap())
        .unwrap();
    let lub = Lubricant::iso_vg(IsoGrade::Vg32);
    let walls = ThermalWalls {
        shaft_balanced: false,
        shaft_temperature_c: None,
        bush: Some(BushData {
            thickness_m: 0.02,
            conductivity_w_per_m_k: 50.0,
            outer_htc_w_per_m2_k: 50.0,
            ambient_c: 25.0,
        }),
    };
    let (speeds, loads) = (col(&t, "speed_rpm"), col(&t, "load_n"));
    for r in 0..t.len() {
        let op = JournalOperating {
            radius_m: 0.05,
            clearance_m: 1e-4,
            speed_rad_s: speeds[r] * std::f64::consts::PI / 30.0,
            load_n: loads[r],
            supply_temperature_c: 40.0,
            carry_over: 0.7,
        };
        let s = tj
            .solve(
                &lub,
                &op,
                &walls,
                &PicardOptions::default(),
                &NewtonOptions::default(),
            )
            .unwrap();
        let d = s.point.dimensionless();
        println!(
            "{} rpm, {} N: Tmax {:.3}, Tpad {:.3}, Tout {:.3} degC, {} Picard, residual {:.2e}, {} frozen nodes at pressure {:.2e}",
            speeds[r], loads[r], s.tmax_c, s.tpad_max_c, s.tout_c, s.picard_iterations, s.picard_residual, s.frozen_nodes, s.frozen_pressure
        );
        for (name, want) in [
            ("tmax_c", s.tmax_c),
            ("tpad_max_c", s.tpad_max_c),
            ("tout_c", s.tout_c),
            ("effective_viscosity_pa_s", s.effective_viscosity_pa_s),
            ("flow_required_m3_per_s", s.flow_required_m3_per_s),
            ("eccentricity", d.eccentricity),
            ("kxx", d.k[0][0]),
            ("cyy", d.c[1][1]),
            ("tmax_c_2", s.lands[1].tmax_c),
            ("picard_iterations", s.picard_iterations as f64),
        ] {
            let got = t.value(name, r).unwrap();
            assert_eq!(got, want, "{name} at row {r}");
        }
        // The load in the table is the point's: the groups' viscosity is VG32's at 40 degC.
        let w = 8.0 * lub.viscosity_pa_s(40.0) * speeds[r] / 60.0 * 0.05 * 0.1 * 500.0f64.powi(2)
            / t.value("sommerfeld", r).unwrap();
        assert!(
            (w / 8.0 - loads[r]).abs() < 1e-7 * loads[r],
            "load {w} vs {}",
            loads[r]
        );
        // The friction power column is the variable-viscosity film's full-width shear: the
        // dissipation plus the cavitated regions' undissipated shear (to the discretization).
        let p = t.value("friction_power_w", r).unwrap();
        let film = s.friction_power_w + s.cavity_shear_w;
        assert!((p - film).abs() < 1e-3 * p, "{p} vs {film}");
        assert_eq!(t.value("cavity_shear_w", r).unwrap(), s.cavity_shear_w);
        assert_eq!(t.value("frozen_pressure", r).unwrap(), s.frozen_pressure);
    }
    let attrs: Vec<&str> = t.attributes.iter().map(|(k, _)| k.as_str()).collect();
    for a in [
        "thermal_model",
        "lubricant",
        "supply_temperature_c",
        "carry_over",
        "thermal_convention",
    ] {
        assert!(attrs.contains(&a), "attribute {a}");
    }
    for c in [
        "tmax_c",
        "tpad_max_c",
        "tout_c",
        "effective_viscosity_pa_s",
        "flow_required_m3_per_s",
    ] {
        assert!(t.csv_columns.iter().any(|x| x == c), "CSV column {c}");
    }
}

#[test]
fn thermal_keys_are_checked() {
    let replace = |from: &str, to: &str| {
        let mut p = base();
        let owned: Vec<String> = p.iter().map(|s| s.replace(from, to)).collect();
        p.clear();
        owned.concat()
    };
    let cases: Vec<(String, &str)> = vec![
        (
            replace("grade = \"VG32\"", "grade = \"VG100\""),
            "lubricant.grade",
        ),
        (
            replace(
                "grade = \"VG32\"",
                "viscosity-points = [[40.0, 32.0], [100.0, 5.4]]",
            ),
            "lubricant.density-kg-m3",
        ),
        (
            replace(
                "grade = \"VG32\"",
                "grade = \"VG32\"\nviscosity-points = [[40.0, 32.0], [100.0, 5.4]]",
            ),
            "lubricant.viscosity-points",
        ),
        (
            replace("carry-over = 0.7", "carry-over = 1.0"),
            "thermal.carry-over",
        ),
        (
            replace("model = \"conducting\"", "model = \"adiabatic\""),
            "thermal.bush-thickness-m",
        ),
        (
            replace("model = \"conducting\"", "model = \"isothermal\""),
            "thermal.model",
        ),
        (
            replace("bush-thickness-m = 0.02\n", ""),
            "thermal.bush-thickness-m",
        ),
        (
            replace(
                "ambient-temperature-c = 25.0",
                "ambient-temperature-c = 900.0",
            ),
            "thermal.ambient-temperature-c",
        ),
        (
            replace(
                "supply-temperature-c = 40.0",
                "supply-temperature-c = -100.0",
            ),
            "thermal.supply-temperature-c",
        ),
        (
            replace(
                "clearance-m = 1.0e-4\n",
                "clearance-m = 1.0e-4\nviscosity-pa-s = 0.02\n",
            ),
            "operating.viscosity-pa-s",
        ),
        (
            replace("cavitation = \"reynolds\"", "cavitation = \"jfo\""),
            "solver.cavitation",
        ),
        (
            replace("cavitation = \"reynolds\"", "cavitation = \"gumbel\""),
            "solver.cavitation",
        ),
        (
            replace(
                "grooves = { count = 2, width-deg = 20.0, first-center-deg = 90.0 }",
                "",
            ),
            "thermal",
        ),
    ];
    let cases = cases.into_iter().chain([(
        replace(
            "ambient-temperature-c = 25.0",
            "ambient-temperature-c = 25.0\nshaft-temperature-c = \"hot\"",
        ),
        "thermal.shaft-temperature-c",
    )]);
    for (text, key) in cases {
        let (k, r) = rule_key(&text);
        assert_eq!(k, key, "{r}\n{text}");
    }
    // A balanced shaft or a given temperature are accepted.
    for v in ["\"balanced\"", "55.0", "55"] {
        let text = replace(
            "ambient-temperature-c = 25.0",
            &format!("ambient-temperature-c = 25.0\nshaft-temperature-c = {v}"),
        );
        tablegen::parse(&text).unwrap_or_else(|e| panic!("{v}: {e}"));
    }
    // Without [thermal], [lubricant] is refused; without [lubricant], [thermal] is.
    let no_thermal = config(&[BEARING, OPERATING, LUBRICANT, SWEEP, SOLVER, OUTPUT]).replace(
        "clearance-m = 1.0e-4\n",
        "clearance-m = 1.0e-4\nviscosity-pa-s = 0.02\n",
    );
    assert_eq!(rule_key(&no_thermal).0, "lubricant");
    let no_lubricant = config(&[BEARING, OPERATING, THERMAL, SWEEP, SOLVER, OUTPUT]);
    assert_eq!(rule_key(&no_lubricant).0, "lubricant");
    // Non-physical tables are refused.
    let sommerfeld = config(&[
        BEARING,
        OPERATING,
        LUBRICANT,
        THERMAL,
        "[sweep]\nsommerfeld = [0.5, 1.0]\n",
        SOLVER,
        OUTPUT,
    ]);
    let (k, r) = rule_key(&sommerfeld);
    assert_eq!(k, "thermal");
    assert!(r.contains("physical"), "{r}");
    // Unknown keys of [thermal] are parse errors naming them.
    let unknown = replace("carry-over = 0.7", "carry-over = 0.7\nsupply-flow = 1.0");
    let e = tablegen::parse(&unknown).unwrap_err().to_string();
    assert!(e.contains("supply-flow"), "{e}");
}

#[test]
fn thermal_is_refused_for_the_families_not_done() {
    let tilting = r#"[bearing]
type = "tilting-pad"
length-to-diameter = 0.5
pads = { count = 4, arc-deg = 80.0, offset = 0.5, preload = 0.25, load = "between-pads" }
pivot = { type = "rigid" }
"#;
    let text = config(&[
        tilting, OPERATING, LUBRICANT, THERMAL, SWEEP, SOLVER, OUTPUT,
    ]);
    match tablegen::parse(&text) {
        Err(ConfigError::Rule { key, rule }) => {
            assert_eq!(key, "thermal", "{rule}");
            assert!(rule.contains("tilting-pad"), "{rule}");
        }
        // A tilting-pad [bearing] written differently from this crate's schema fails to
        // parse before the thermal check: the check itself is then unreached.
        Err(e) => panic!("tilting-pad config did not parse: {e}"),
        Ok(_) => panic!("accepted"),
    }
}
