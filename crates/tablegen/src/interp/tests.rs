//! Unit tests of the grid interpolation.

use super::*;

fn table(axes: Vec<(&str, Vec<f64>)>, q: Vec<f64>) -> GridTable {
    let n = q.len();
    GridTable::from_table(Table {
        name: "t".into(),
        axes: axes
            .into_iter()
            .map(|(name, values)| Axis {
                name: name.into(),
                unit: "1".into(),
                description: String::new(),
                values,
            })
            .collect(),
        quantities: vec![Quantity {
            name: "q".into(),
            unit: "1".into(),
            description: String::new(),
            values: q,
        }],
        status: vec!["ok".into(); n],
        csv_columns: vec![],
        attributes: vec![],
    })
    .unwrap()
}

#[test]
fn linear_in_log_sommerfeld_and_sorted_axes() {
    // Descending S: q = ln S, so interpolation in ln S is exact.
    let s = [10.0, 1.0, 0.1];
    let g = table(
        vec![("sommerfeld", s.to_vec())],
        s.iter().map(|v: &f64| v.ln()).collect(),
    );
    assert_eq!(g.axes()[0].values, vec![0.1, 1.0, 10.0]);
    let v = g
        .interpolate("q", &[("sommerfeld", 3.0)], &Options::default())
        .unwrap();
    assert!((v - 3f64.ln()).abs() < 1e-14, "{v}");
}

#[test]
fn pchip_reproduces_monotone_data_without_overshoot() {
    let x = vec![0.0, 1.0, 2.0, 3.0];
    let y = vec![0.0, 0.0, 1.0, 1.0];
    let g = table(vec![("a", x)], y);
    let opts = Options {
        method: Method::MonotoneCubic,
        ..Options::default()
    };
    for k in 0..=30 {
        let u = k as f64 * 0.1;
        let v = g.interpolate("q", &[("a", u)], &opts).unwrap();
        assert!((-1e-15..=1.0 + 1e-15).contains(&v), "overshoot {v} at {u}");
    }
    // Flat cells stay flat (zero slopes at the local extrema of the secants).
    assert_eq!(g.interpolate("q", &[("a", 0.5)], &opts).unwrap(), 0.0);
}

#[test]
fn nan_reaches_only_touching_cells() {
    let x = vec![0.0, 1.0, 2.0, 3.0, 4.0];
    let y = vec![0.0, f64::NAN, 2.0, 3.0, 4.0];
    let g = table(vec![("a", x)], y);
    for method in [Method::Linear, Method::MonotoneCubic] {
        let opts = Options {
            method,
            ..Options::default()
        };
        assert!(g.interpolate("q", &[("a", 0.5)], &opts).unwrap().is_nan());
        assert!(g.interpolate("q", &[("a", 1.5)], &opts).unwrap().is_nan());
        let v = g.interpolate("q", &[("a", 2.5)], &opts).unwrap();
        assert!((v - 2.5).abs() < 1e-12, "{method:?}: {v}");
    }
}
