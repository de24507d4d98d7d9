//! The interpolation library on the golden tables: nodes, continuity, range errors.

use super::*;

// ---------------------------------------------------------------------------------------
// Library: nodes, continuity, range errors.
// ---------------------------------------------------------------------------------------

#[test]
fn interpolation_returns_every_node_value_of_every_golden_table_exactly() {
    for stem in golden_stems() {
        let path = golden(&format!("{stem}.h5"));
        // The file as stored (axes possibly unsorted) is the reference.
        let raw = raw_hdf5(&path);
        let grid = open(&path);
        let shape = raw.shape();
        let mut checked = 0;
        for idx in nodes(&shape) {
            let point: Vec<(&str, f64)> = raw
                .axes
                .iter()
                .zip(&idx)
                .map(|(a, &k)| (a.name.as_str(), a.values[k]))
                .collect();
            let f = flat(&shape, &idx);
            for q in &raw.quantities {
                for opts in [linear(), cubic()] {
                    let got = grid.interpolate(&q.name, &point, &opts).unwrap();
                    assert!(
                        same(got, q.values[f]),
                        "{stem}: {} at {point:?} ({:?}): got {got}, table {}",
                        q.name,
                        opts.method,
                        q.values[f]
                    );
                    checked += 1;
                }
            }
        }
        assert_eq!(checked, 2 * raw.len() * raw.quantities.len());
    }
}

#[test]
fn interpolation_is_continuous_at_the_nodes_and_stays_between_them() {
    for (name, grid) in golden_grids() {
        let shape: Vec<usize> = grid.axes().iter().map(|a| a.values.len()).collect();
        for idx in nodes(&shape) {
            let node: Vec<f64> = grid
                .axes()
                .iter()
                .zip(&idx)
                .map(|(a, &k)| a.values[k])
                .collect();
            for (d, axis) in grid.axes().iter().enumerate() {
                if tablegen::interp::EXACT_AXES.contains(&axis.name.as_str()) {
                    continue; // codes (the cavitation model), never interpolated between
                }
                let n = axis.values.len();
                let k = idx[d];
                // Steps towards each neighbour, and the midpoint of that cell.
                for nb in [k.checked_sub(1), (k + 1 < n).then_some(k + 1)]
                    .into_iter()
                    .flatten()
                {
                    let (x, y) = (axis.values[k], axis.values[nb]);
                    let near = x + EPS * (y - x);
                    let mid = 0.5 * (x + y);
                    let at = |c: f64| -> Vec<(&str, f64)> {
                        grid.axes()
                            .iter()
                            .enumerate()
                            .map(|(e, a)| (a.name.as_str(), if e == d { c } else { node[e] }))
                            .collect()
                    };
                    for q in grid.quantities() {
                        for opts in [linear(), cubic()] {
                            let v0 = grid.interpolate(&q.name, &at(x), &opts).unwrap();
                            let v1 = grid.interpolate(&q.name, &at(y), &opts).unwrap();
                            if !(v0.is_finite() && v1.is_finite()) {
                                continue;
                            }
                            let ve = grid.interpolate(&q.name, &at(near), &opts).unwrap();
                            // Relative to the cell's larger end value: a quantity that
                            // crosses zero near a node of a wide cell (the cancelled
                            // kxy - kyx of multirecess_active) moves EPS of the cell's
                            // difference, which the node value alone does not bound.
                            let scale = v0.abs().max(v1.abs()).max(1.0);
                            assert!(
                                (ve - v0).abs() <= CONTINUITY_TOL * scale,
                                "{name}: {} ({:?}) jumps at {}={x}: {v0} there, {ve} at {near}",
                                q.name,
                                opts.method,
                                axis.name
                            );
                            // Linear and monotone cubic stay within the cell's end values.
                            let vm = grid.interpolate(&q.name, &at(mid), &opts).unwrap();
                            let (lo, hi) = (v0.min(v1), v0.max(v1));
                            let slack = 1e-12 * hi.abs().max(lo.abs()).max(1.0);
                            assert!(
                                vm >= lo - slack && vm <= hi + slack,
                                "{name}: {} ({:?}) overshoots at {}={mid}: {vm} outside [{lo}, {hi}]",
                                q.name,
                                opts.method,
                                axis.name
                            );
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn a_sommerfeld_axis_is_interpolated_linearly_in_ln_s() {
    // Lund & Thomsen: S = 0.917 and 1.656 are neighbouring nodes (stored descending).
    let grid = open(&golden("lund_thomsen_ld05.h5"));
    let s = (0.917f64 * 1.656f64).sqrt(); // halfway in ln S
    let at = |s: f64| {
        grid.interpolate("kxx", &[("sommerfeld", s)], &linear())
            .unwrap()
    };
    let want = 0.5 * (at(0.917) + at(1.656));
    assert!((at(s) - want).abs() <= 1e-12 * want, "{} vs {want}", at(s));
    assert_eq!(grid.axes()[0].values.first(), Some(&0.042));
    assert_eq!(grid.axes()[0].values.last(), Some(&6.43));
    assert!(grid.axis_was_reordered(0));
}

#[test]
fn interpolation_errors_outside_the_axes_name_the_axis_and_its_range() {
    let grid = open(&golden("three_lobe_ld05.h5"));
    let cases: [(f64, f64, &str); 4] = [
        (
            0.05,
            1.0,
            "sommerfeld = 0.05 is outside the table's range of sommerfeld, [0.1, 2]",
        ),
        (
            2.5,
            1.0,
            "sommerfeld = 2.5 is outside the table's range of sommerfeld, [0.1, 2]",
        ),
        (
            1.0,
            0.25,
            "freq_ratio = 0.25 is outside the table's range of freq_ratio, [0.5, 2]",
        ),
        (
            1.0,
            3.0,
            "freq_ratio = 3 is outside the table's range of freq_ratio, [0.5, 2]",
        ),
    ];
    for (s, r, message) in cases {
        let point = [("sommerfeld", s), ("freq_ratio", r)];
        for opts in [linear(), cubic()] {
            let e = grid.interpolate("kxx", &point, &opts).unwrap_err();
            assert!(matches!(e, InterpError::OutsideAxis { .. }), "{e:?}");
            assert!(e.to_string().contains(message), "{e}");
            let allowed = Options {
                allow_extrapolation: true,
                ..opts
            };
            assert!(grid
                .interpolate("kxx", &point, &allowed)
                .unwrap()
                .is_finite());
        }
    }
    // Linear extrapolation continues the end cell's line (in ln S).
    let allowed = Options {
        allow_extrapolation: true,
        ..linear()
    };
    let k = |s: f64| {
        grid.interpolate("kxx", &[("sommerfeld", s), ("freq_ratio", 1.0)], &allowed)
            .unwrap()
    };
    let (x0, x1, x) = (1f64.ln(), 2f64.ln(), 4f64.ln());
    let want = k(1.0) + (x - x0) / (x1 - x0) * (k(2.0) - k(1.0));
    assert!((k(4.0) - want).abs() <= 1e-12 * want.abs());

    // A missing coordinate, an unknown axis, a quantity that is not an axis.
    let e = grid
        .interpolate("kxx", &[("sommerfeld", 1.0)], &linear())
        .unwrap_err();
    assert!(
        e.to_string()
            .contains("no coordinate for axis \"freq_ratio\", which runs from 0.5 to 2"),
        "{e}"
    );
    let e = grid
        .interpolate(
            "kxx",
            &[("sommerfeld", 1.0), ("freq_ratio", 1.0), ("gain_p", 1.0)],
            &linear(),
        )
        .unwrap_err();
    assert!(e.to_string().contains("\"gain_p\" is not an axis"), "{e}");
    let e = grid
        .interpolate(
            "nope",
            &[("sommerfeld", 1.0), ("freq_ratio", 1.0)],
            &linear(),
        )
        .unwrap_err();
    assert!(e.to_string().contains("\"nope\" is not a quantity"), "{e}");

    // An axis of one value needs no coordinate, and one given must be its value.
    let lund = open(&golden("lund_thomsen_ld05.h5"));
    assert!(lund
        .interpolate("kxx", &[("sommerfeld", 1.0)], &linear())
        .is_ok());
    assert!(lund
        .interpolate(
            "kxx",
            &[("sommerfeld", 1.0), ("freq_ratio", 1.0)],
            &linear()
        )
        .is_ok());
    let e = lund
        .interpolate(
            "kxx",
            &[("sommerfeld", 1.0), ("freq_ratio", 2.0)],
            &linear(),
        )
        .unwrap_err();
    assert!(
        e.to_string().contains("the single value freq_ratio = 1"),
        "{e}"
    );
}

#[test]
fn an_eccentricity_table_reads_over_its_sommerfeld_numbers() {
    let h5 = open(&golden("plain_ld1.h5"));
    assert!(h5.axis("eccentricity").is_some());
    let over_s = h5.over_sommerfeld().unwrap();
    let s_nodes = over_s.axis("sommerfeld").unwrap().values.clone();
    // At each node: the eccentricity and coefficients of that table point.
    for (k, &eps) in h5.axis("eccentricity").unwrap().values.iter().enumerate() {
        let s = h5
            .interpolate("sommerfeld", &[("eccentricity", eps)], &linear())
            .unwrap();
        assert!(s_nodes.contains(&s));
        for q in ["eccentricity", "kxx", "cyy"] {
            let a = over_s
                .interpolate(q, &[("sommerfeld", s)], &linear())
                .unwrap();
            let b = if q == "eccentricity" {
                eps
            } else {
                h5.interpolate(q, &[("eccentricity", eps)], &linear())
                    .unwrap()
            };
            assert!(same(a, b), "node {k}: {q} {a} vs {b}");
        }
    }
    // The CSV of the same table does not say its axis: read over S (sommerfeld first), it
    // is the same grid as the HDF5 table read over S.
    let csv = open(&golden("plain_ld1.csv"));
    assert_eq!(csv.axis("sommerfeld").unwrap().values, s_nodes);
    // The HDF5-only estimates (err_* but err_max) are not CSV columns.
    let in_csv = |n: &str| !n.starts_with("err_") || n == "err_max";
    for q in over_s.quantities().iter().filter(|q| in_csv(&q.name)) {
        let a = &csv.quantity(&q.name).unwrap().values;
        assert!(
            a.iter().zip(&q.values).all(|(x, y)| same(*x, *y)),
            "{}",
            q.name
        );
    }
}
