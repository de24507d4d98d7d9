//! Helpers shared by the tablegen test binaries that sweep configs in memory.
#![allow(dead_code)]

use tablegen::Table;

/// The table of a config, every point converged.
pub fn sweep(text: &str) -> Table {
    let plan = tablegen::parse(text).unwrap_or_else(|e| panic!("{e}\n{text}"));
    let r = tablegen::run(&plan, &|| {}).unwrap();
    assert!(r.failures.is_empty(), "failures {:?}", r.failures);
    r.table
}

/// A quantity's or an axis's value at every row.
pub fn col(t: &Table, name: &str) -> Vec<f64> {
    (0..t.len())
        .map(|r| {
            t.value(name, r)
                .unwrap_or_else(|| panic!("no value {name}"))
        })
        .collect()
}
