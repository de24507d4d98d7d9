//! Multirecess tables with `solver.cavitation = "jfo"` (issue 14, docs/jfo-injection.md):
//! the example config against the same config with Reynolds (Swift-Stieber), the JFO
//! cavity angles, and the configs JFO refuses.
//!
//! - Where no land film re-forms before a recess the two models solve the same problem, so
//!   the rows agree to the equilibrium Newton's tolerance ([`SAME_TOL`]); at the low supply
//!   pressure and the larger load a land cavitates and re-forms, and they differ.
//! - Each row carries `cavity_start_deg_k <= cavity_end_deg_k` within land k's range.
//! - Active pockets and the supply off are refused with `solver.cavitation`.

use tablegen::{ConfigError, FlatTable, Table};

const CONFIG: &str = include_str!("../../../configs/multirecess_capillary_hybrid_jfo.toml");

/// Two Newton runs on the same forces (tolerance 1e-9 relative residual) and the JFO solve's
/// refinement (round-off 1e-12 against 1e-10 of the Reynolds solve): observed 2e-9.
const SAME_TOL: f64 = 1e-7;

fn table(text: &str) -> (FlatTable, Table) {
    let plan = tablegen::parse(text).unwrap();
    let result = tablegen::run(&plan, &|| {}).unwrap();
    (FlatTable::from_table(&result.table), result.table)
}

/// An HDF5-only value of row `r`.
fn hdf5(t: &Table, name: &str, r: usize) -> f64 {
    t.value(name, r)
        .unwrap_or_else(|| panic!("no quantity {name}"))
}

fn col<'a>(t: &'a FlatTable, name: &str) -> &'a [f64] {
    t.column(name).unwrap_or_else(|| panic!("no column {name}"))
}

const COMPARED: [&str; 11] = [
    "eccentricity",
    "attitude_deg",
    "kxx",
    "kxy",
    "kyx",
    "kyy",
    "cxx",
    "cxy",
    "cyx",
    "cyy",
    "supply_flow_m3_per_s",
];

#[test]
fn jfo_rows_against_reynolds_and_cavity_angles() {
    let (jfo, full) = table(CONFIG);
    let (re, _) = table(&CONFIG.replacen("cavitation = \"jfo\"", "cavitation = \"reynolds\"", 1));
    let n = jfo.status.len();
    assert!(jfo.status.iter().all(|s| s == "ok"), "{:?}", jfo.status);
    let (ps, load) = (col(&jfo, "supply_pressure"), col(&jfo, "load_n"));
    for r in 0..n {
        let off = COMPARED
            .iter()
            .map(|c| {
                let (a, b) = (col(&jfo, c)[r], col(&re, c)[r]);
                let scale = if c.starts_with('k') || c.starts_with('c') {
                    ["kxx", "kxy", "kyx", "kyy", "cxx", "cyy"]
                        .iter()
                        .map(|k| col(&re, k)[r].abs())
                        .fold(0.0, f64::max)
                } else {
                    b.abs().max(1e-300)
                };
                (a - b).abs() / scale
            })
            .fold(0.0f64, f64::max);
        let cavitated = hdf5(&full, "cavitated_fraction", r);
        println!(
            "P_s {:.1e} Pa, W {} N: JFO against Reynolds {off:.1e}, cavitated {cavitated:.3}",
            ps[r], load[r]
        );
        if ps[r] == 0.5e6 && load[r] == 2500.0 {
            assert!(off > 1e-3, "a film re-forms: the models differ ({off:e})");
        } else {
            assert!(off < SAME_TOL, "row {r}: {off:e}");
        }
        for k in 1..=4 {
            let a = hdf5(&full, &format!("cavity_start_deg_{k}"), r);
            let b = hdf5(&full, &format!("cavity_end_deg_{k}"), r);
            // Land k from recess k (centre 90 (k - 1) deg, 60 deg arc) to the next.
            let (lo, hi) = (90.0 * (k - 1) as f64 + 30.0, 90.0 * k as f64 - 30.0);
            assert!(lo <= a && a <= b && b <= hi + 1e-9, "land {k}: {a} .. {b}");
        }
    }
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
fn active_pockets_and_the_supply_off_are_refused() {
    let jfo = |name: &str, text: &str| {
        assert!(text.contains("cavitation = \"reynolds\""), "{name}");
        text.replacen("cavitation = \"reynolds\"", "cavitation = \"jfo\"", 1)
    };
    refused(
        &jfo(
            "active",
            include_str!("../../../configs/multirecess_active.toml"),
        ),
        "solver.cavitation",
        "not yet with active pockets",
    );
    refused(
        &jfo(
            "supply off",
            include_str!("../../../configs/multirecess_supply_off.toml"),
        ),
        "solver.cavitation",
        "supply off",
    );
}
