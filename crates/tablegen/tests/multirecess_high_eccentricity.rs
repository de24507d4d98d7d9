//! Multirecess tables over eccentricity up to 0.95 (issue 12): every point converges, for
//! orifices (physical and designed) and capillaries, load on a recess and between recesses.
//!
//! Two failures were found and fixed: the orifice closure's Newton iteration in the port
//! pressures oscillated where a recess passed through the supply pressure (infinite
//! conductance of the square-root law: now solved in the square roots of the drops,
//! bearing-geometry `closure_converges_up_to_eps_095`), and the attitude search of a
//! prescribed eccentricity cycled at eps 0.94 with the load between recesses, its Newton
//! slope (the stiffness with the rupture boundary held) having the wrong sign (now
//! safeguarded by the secant and a bracket). Besides `status = ok`, the rows must lie on
//! one branch: the Sommerfeld number falls strictly as the eccentricity rises.

const BASE: &str = include_str!("../../../configs/multirecess_orifice.toml");

const ECCENTRICITIES: &str = "eccentricity = [0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9, 0.91, 0.92, 0.93, 0.94, 0.95]";

#[test]
fn every_point_converges_up_to_eps_095() {
    let restrictors = [
        r#"restrictor = { type = "orifice", diameter-m = 1.0e-3, discharge-coefficient = 0.6 }"#,
        r#"restrictor = { type = "orifice", design-pressure-ratio = 0.5 }"#,
        r#"restrictor = { type = "capillary", design-pressure-ratio = 0.5 }"#,
    ];
    for restrictor in restrictors {
        for first in ["0.0", "45.0"] {
            let text = BASE
                .replace(
                    r#"restrictor = { type = "orifice", diameter-m = 1.0e-3, discharge-coefficient = 0.6 }"#,
                    restrictor,
                )
                .replace(
                    "first-center-deg = 45.0",
                    &format!("first-center-deg = {first}"),
                )
                .replace("sommerfeld = [0.5, 1.0, 2.0]", ECCENTRICITIES)
                .replace("frequency-ratio = [0.5, 1.0]", "frequency-ratio = [1.0]");
            assert!(text.contains(ECCENTRICITIES) && text.contains(restrictor));
            let plan = tablegen::parse(&text).unwrap();
            let t = tablegen::run(&plan, &|| {}).unwrap().table;
            let t = tablegen::FlatTable::from_table(&t);
            let e = t.column("eccentricity").unwrap();
            let s = t.column("sommerfeld").unwrap();
            for r in 0..t.len() {
                assert_eq!(
                    t.status[r], "ok",
                    "{restrictor}, first centre {first} deg, eps {}",
                    e[r]
                );
                if r > 0 {
                    assert!(
                        s[r] < s[r - 1],
                        "{restrictor}, first {first}: S {} at eps {} after {} at {}",
                        s[r],
                        e[r],
                        s[r - 1],
                        e[r - 1]
                    );
                }
            }
            assert_eq!(e.len(), 23);
        }
    }
}
