//! CSV layout: the header is the documented column list, in the `pandas.read_csv` layout.

use super::*;

#[test]
fn csv_header_is_the_documented_column_list() {
    let mut seen_axes = BTreeSet::new();
    let golden = repo_root().join("tables/golden");
    for config in bundled_configs().into_iter().filter(|c| !is_thrust(c)) {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("out");
        sweep(&config, &out, &[]).expect_code(0);
        let (stem, csv) = written_table(&out);
        for path in [csv, golden.join(format!("{stem}.csv"))] {
            let (header, rows) = without_family_columns(read_csv(&path));
            // DESIGN.md: the axes a bearing type adds (chamber pressure, supply pressure,
            // gains) stand between the static columns and `freq_ratio`; the rest is the
            // documented list.
            let physical = header.iter().any(|h| h == "kxx_n_per_m");
            // A table over speed and load starts with its two axes and has its frequencies
            // in hertz before the ratio (README, "Physical tables").
            let speed_load = header[..2] == ["speed_rpm", "load_n"];
            let (header_rest, dimensional): (&[String], Vec<&str>) = if speed_load {
                (&header[2..], DIMENSIONAL_COLUMNS[1..].to_vec())
            } else {
                (&header[..], DIMENSIONAL_COLUMNS.to_vec())
            };
            let core: Vec<String> = header_rest
                .iter()
                .filter(|h| !EXTRA_AXES.contains(&h.as_str()))
                .filter(|h| !DIMENSIONAL_COLUMNS.contains(&h.as_str()))
                .filter(|h| !(speed_load && h.as_str() == "frequency_hz"))
                .cloned()
                .collect();
            assert_eq!(core, CSV_HEADER, "{}", path.display());
            if physical {
                // The dimensional block stands just before `err_max`, `status` and `table_id`, in
                // the documented order ("load_n" first where the load is not an axis).
                let n = header.len();
                let m = dimensional.len();
                assert_eq!(header[n - 3 - m..n - 3], dimensional, "{}", path.display());
            }
            let fr = header.iter().position(|h| h == "freq_ratio").unwrap();
            for (k, h) in header.iter().enumerate() {
                if EXTRA_AXES.contains(&h.as_str()) {
                    assert!(
                        k < fr && k > 7,
                        "{}: axis {h} at column {k}",
                        path.display()
                    );
                }
            }
            assert!(!rows.is_empty(), "{}: no rows", path.display());
            for (i, r) in rows.iter().enumerate() {
                for (name, f) in header.iter().zip(r) {
                    if name != "status" && name != "table_id" {
                        number(f, &format!("{} row {i} {name}", path.display()));
                    }
                }
                // "saturated": a valid row whose valve reached its linear range's limit.
                let status = &r[header.len() - 2];
                let id = &r[header.len() - 1];
                assert!(
                    id.len() == 64 && id == &rows[0][header.len() - 1],
                    "{} row {i}: table_id {id:?}",
                    path.display()
                );
                assert!(
                    status == "ok" || status == "saturated",
                    "{} row {i}: {status}",
                    path.display()
                );
            }
        }
        let text = fs::read_to_string(&config).unwrap();
        seen_axes.insert(if text.contains("\neccentricity =") {
            "eccentricity"
        } else if text.contains("\nload-n =") {
            "speed x load"
        } else {
            "sommerfeld"
        });
    }
    // Every kind of sweep (prescribed eccentricity, prescribed load, speed x load) is
    // covered.
    assert!(
        seen_axes.len() == 3,
        "bundled configs cover only {seen_axes:?}"
    );
}

/// The CSV columns a family adds after the documented list (`Extra::in_csv`; the multirecess
/// family's per-recess pressures and flows, supply flow and pumping power, README), removed
/// from a table's header and rows: the rest is the documented layout.
fn without_family_columns(
    (header, rows): (Vec<String>, Vec<Vec<String>>),
) -> (Vec<String>, Vec<Vec<String>>) {
    let family = |h: &str| {
        h.starts_with("recess_pressure_")
            || h.starts_with("recess_flow_")
            || h == "supply_flow_m3_per_s"
            || h == "pumping_power_w"
            // A thermal table's columns (README, "Thermal tables").
            || matches!(
                h,
                "tmax_c" | "tpad_max_c" | "tout_c" | "effective_viscosity_pa_s" | "flow_required_m3_per_s"
            )
    };
    let keep: Vec<bool> = header.iter().map(|h| !family(h)).collect();
    let pick = |r: Vec<String>| {
        r.into_iter()
            .zip(&keep)
            .filter_map(|(v, &k)| k.then_some(v))
            .collect::<Vec<_>>()
    };
    (pick(header), rows.into_iter().map(pick).collect())
}
