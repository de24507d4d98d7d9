//! The config of a multirecess bearing (issue 12): bad input is refused with the key and
//! the rule it breaks (recesses that overlap or leave no land, beta outside (0, 1), an
//! orifice without density, and the rules of a table at rest), and a good config becomes
//! the family with its supply-pressure axis.

use tablegen::family::multirecess::Multirecess;
use tablegen::ConfigError;

const BASE: &str = r#"
[bearing]
type = "multirecess"
length-to-diameter = 1.0
recesses = { count = 4, arc-deg = 60.0, length-fraction = 0.5, first-center-deg = 0.0, depth-m = 5.0e-4 }
restrictor = { type = "capillary", design-pressure-ratio = 0.5 }
[operating]
diameter-m = 0.1
clearance-m = 1.0e-4
viscosity-pa-s = 0.02
speed-rpm = 3000.0
supply-pressure-pa = 2.0e6
[sweep]
eccentricity = [0.2]
[solver]
grid = { circumferential = 12, axial = 6 }
[output]
name = "m"
"#;

/// The base config with the first occurrence of `from` replaced by `to`.
fn edited(from: &str, to: &str) -> String {
    assert!(BASE.contains(from), "{from} not in the base config");
    BASE.replacen(from, to, 1)
}

fn rule_of(text: &str) -> (String, String) {
    match tablegen::parse(text) {
        Err(ConfigError::Rule { key, rule }) => (key, rule),
        other => panic!("expected a rule error, got {other:?}"),
    }
}

#[test]
fn the_base_config_is_a_multirecess_family() {
    let plan = tablegen::parse(BASE).unwrap();
    let m = Multirecess::of(plan.family.as_ref()).expect("a multirecess family");
    assert_eq!(m.bearing.recess_count, 4);
    assert!(!m.at_rest);
    assert_eq!(m.design_supply_pa, 2.0e6);
    assert!(plan.family.equilibrium_axes().is_empty());
    let swept = edited(
        "eccentricity = [0.2]",
        "eccentricity = [0.2]\nsupply-pressure-pa = [5.0e5, 1.0e6]",
    );
    let plan = tablegen::parse(&swept).unwrap();
    let axes = plan.family.equilibrium_axes();
    assert_eq!(axes.len(), 1);
    assert_eq!(axes[0].name, "supply_pressure");
    assert_eq!(axes[0].values, vec![5.0e5, 1.0e6]);
    assert_eq!(plan.n_equilibrium_points(), 2);
}

#[test]
fn bad_input_names_the_key_and_the_rule() {
    let arc = "arc-deg = 60.0";
    let beta = "design-pressure-ratio = 0.5";
    let capillary = r#"restrictor = { type = "capillary", design-pressure-ratio = 0.5 }"#;
    let cases: &[(&str, String, &str, &str)] = &[
        (
            "recesses overlap",
            edited(arc, "arc-deg = 100.0"),
            "bearing.recesses.arc-deg",
            "overlap or leave no land",
        ),
        (
            "recesses leave no land",
            edited(arc, "arc-deg = 90.0"),
            "bearing.recesses.arc-deg",
            "overlap or leave no land",
        ),
        (
            "zero arc",
            edited(arc, "arc-deg = 0.0"),
            "bearing.recesses.arc-deg",
            "must be positive",
        ),
        (
            "no axial land",
            edited("length-fraction = 0.5", "length-fraction = 1.0"),
            "bearing.recesses.length-fraction",
            "(0, 1)",
        ),
        (
            "beta = 1",
            edited(beta, "design-pressure-ratio = 1.0"),
            "bearing.restrictor.design-pressure-ratio",
            "(0, 1)",
        ),
        (
            "beta = 0",
            edited(beta, "design-pressure-ratio = 0.0"),
            "bearing.restrictor.design-pressure-ratio",
            "(0, 1)",
        ),
        (
            "beta < 0",
            edited(beta, "design-pressure-ratio = -0.2"),
            "bearing.restrictor.design-pressure-ratio",
            "(0, 1)",
        ),
        (
            "beta NaN",
            edited(beta, "design-pressure-ratio = nan"),
            "bearing.restrictor.design-pressure-ratio",
            "(0, 1)",
        ),
        (
            "orifice without density",
            edited(
                capillary,
                r#"restrictor = { type = "orifice", diameter-m = 1.0e-3, discharge-coefficient = 0.6 }"#,
            ),
            "operating.density-kg-m3",
            "needs the lubricant density",
        ),
        (
            "beta and a physical restrictor",
            edited(beta, "design-pressure-ratio = 0.5, diameter-m = 1.0e-3"),
            "bearing.restrictor.design-pressure-ratio",
            "not both",
        ),
        (
            "capillary without length",
            edited(
                capillary,
                r#"restrictor = { type = "capillary", diameter-m = 1.0e-3 }"#,
            ),
            "bearing.restrictor.length-m",
            "missing",
        ),
        (
            "no supply pressure",
            edited("supply-pressure-pa = 2.0e6\n", ""),
            "operating.supply-pressure-pa",
            "missing",
        ),
        (
            "negative supply",
            edited("supply-pressure-pa = 2.0e6", "supply-pressure-pa = -1.0"),
            "operating.supply-pressure-pa",
            "must be positive",
        ),
        (
            "zero depth",
            edited("depth-m = 5.0e-4", "depth-m = 0.0"),
            "bearing.recesses.depth-m",
            "positive",
        ),
        (
            "no recesses",
            edited("count = 4", "count = 0"),
            "bearing.recesses.count",
            "between 1 and",
        ),
        (
            "at rest with a Sommerfeld axis",
            edited("speed-rpm = 3000.0", "speed-rpm = 0.0").replacen(
                "eccentricity = [0.2]",
                "sommerfeld = [1.0]",
                1,
            ),
            "sweep.sommerfeld",
            "not available at rest",
        ),
        (
            "at rest with the supply off",
            edited("speed-rpm = 3000.0", "speed-rpm = 0.0").replacen(
                "supply-pressure-pa = 2.0e6",
                "supply-pressure-pa = 0.0",
                1,
            ),
            "operating.supply-pressure-pa",
            "needs a running journal",
        ),
        (
            "a speed axis through 0 with the supply off",
            edited("speed-rpm = 3000.0\n", "")
                .replacen(
                    "eccentricity = [0.2]",
                    "load-n = [1000.0]\nspeed-rpm = [0.0, 3000.0]",
                    1,
                )
                .replacen("supply-pressure-pa = 2.0e6", "supply-pressure-pa = 0.0", 1),
            "operating.supply-pressure-pa",
            "needs a running journal",
        ),
        (
            "centred journal",
            edited("eccentricity = [0.2]", "eccentricity = [0.0, 0.2]"),
            "sweep.eccentricity",
            "carries no load",
        ),
        (
            "bulk modulus",
            edited(
                "supply-pressure-pa = 2.0e6",
                "supply-pressure-pa = 2.0e6\nbulk-modulus-pa = 1.0",
            ),
            "operating.bulk-modulus-pa",
            "[100000",
        ),
    ];
    for (what, text, key, rule) in cases {
        let (k, r) = rule_of(text);
        assert_eq!(k, *key, "{what}: {k}: {r}");
        assert!(r.contains(rule), "{what}: {k}: {r}");
    }
}

#[test]
fn keys_of_other_families_and_of_the_multirecess_family_are_refused_where_they_do_not_belong() {
    // An orifice key on a capillary: an unknown key would be silently meaningless.
    let (k, r) = rule_of(&edited(
        r#"restrictor = { type = "capillary", design-pressure-ratio = 0.5 }"#,
        r#"restrictor = { type = "capillary", diameter-m = 1.0e-3, length-m = 0.05, discharge-coefficient = 0.6 }"#,
    ));
    assert_eq!(
        (k.as_str(), r.as_str()),
        (
            "bearing.restrictor.discharge-coefficient",
            "only for an orifice"
        )
    );
    match tablegen::parse(&edited(
        "depth-m = 5.0e-4 }",
        "depth-m = 5.0e-4, colour = 1 }",
    )) {
        Err(ConfigError::Parse(m)) => assert!(m.contains("unknown field `colour`"), "{m}"),
        other => panic!("expected a parse error, got {other:?}"),
    }
    // The new [operating] keys are refused by a family that does not read them, and a
    // plain bearing does not run at rest.
    let plain = r#"
[bearing]
type = "plain"
length-to-diameter = 1.0
[operating]
diameter-m = 0.1
clearance-m = 1.0e-4
viscosity-pa-s = 0.02
speed-rpm = SPEED
EXTRA
[sweep]
eccentricity = [0.2]
[output]
name = "p"
"#;
    let (k, r) = rule_of(
        &plain
            .replace("SPEED", "3000.0")
            .replace("EXTRA", "supply-pressure-pa = 1.0e6"),
    );
    assert_eq!(k, "operating.supply-pressure-pa", "{r}");
    assert!(r.contains("is not read by"), "{r}");
    let (k, r) = rule_of(&plain.replace("SPEED", "0.0").replace("EXTRA", ""));
    assert_eq!(k, "operating.speed-rpm", "{r}");
    assert!(r.contains("must be positive"), "{r}");
}
