//! Sharded then merged equals unsharded: byte for byte on disk, field by field in memory.

use super::*;

/// Sweep `config` whole, then for each N sharded into N shards and merged (the shards given
/// in reverse order); the merged HDF5 and CSV files must be byte-identical to the whole ones.
/// Returns the CSV text of the whole table.
fn check_sharded_equals_whole(config: &Path, counts: &[usize]) -> String {
    let name = config_name(config);
    let tmp = temp_dir();
    let whole = tmp.path().join("whole");
    sweep(config, &whole, None);
    for &n in counts {
        let shards_dir = tmp.path().join(format!("shards-{n}"));
        for k in 0..n {
            sweep(config, &shards_dir, Some((k, n)));
        }
        let mut shards: Vec<PathBuf> = (0..n)
            .map(|k| shard_file(&shards_dir, &name, k, n))
            .collect();
        shards.reverse();
        let out = tmp.path().join(format!("merged-{n}"));
        let r = merge(&shards, &out);
        r.expect_code(0);
        assert!(
            r.stdout.contains(&format!("merged {n} shard")),
            "merge summary: {}",
            r.stdout
        );
        for ext in ["h5", "csv"] {
            let file = format!("{name}.{ext}");
            assert_same_bytes(&whole.join(&file), &out.join(&file));
        }
        eprintln!("  ok {name}: {n} shard(s) merged byte-identical (HDF5 and CSV)");
    }
    fs::read_to_string(whole.join(format!("{name}.csv"))).expect("whole CSV table")
}

#[test]
fn sharded_then_merged_equals_unsharded_for_bundled_configs() {
    let dir = repo_root().join("configs");
    let mut configs: Vec<PathBuf> = fs::read_dir(&dir)
        .expect("configs/")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension() == Some(OsStr::new("toml")))
        .collect();
    configs.sort();
    assert!(configs.len() >= 2, "expected bundled configs in {dir:?}");
    for config in &configs {
        check_sharded_equals_whole(config, &[1, 2, 3]);
    }
}

#[test]
fn sharded_then_merged_equals_unsharded_with_failed_points_and_empty_shards() {
    let tmp = temp_dir();
    let config = tmp.path().join("small.toml");
    fs::write(&config, SMALL_CONFIG).unwrap();
    // 7 points: N = 8 leaves shard 7 without any point.
    let whole = check_sharded_equals_whole(&config, &[1, 2, 3, 8]);
    // The whole table does hold a failed point (eps = 0), merged like the others.
    assert!(
        whole.lines().skip(1).any(|l| !l.ends_with(",ok")),
        "expected a failed point in the small table:\n{whole}"
    );
}

#[test]
fn merged_table_equals_unsharded_in_memory() {
    let plan = tablegen::parse(SMALL_CONFIG).unwrap();
    let whole = run_sweep(&plan, &|| ()).unwrap().table;
    for n in 1..=3 {
        let mut shards: Vec<_> = (0..n)
            .map(|index| {
                run_shard(&plan, Some(Shard { index, count: n }), &|| ())
                    .unwrap()
                    .table
            })
            .collect();
        shards.rotate_left(1);
        let merged = tablegen::merge::merge(&shards).unwrap();
        assert_eq!(merged.attribute(SHARD_ATTRIBUTE), None);
        // NaN != NaN: compare the failed rows' values by bits, everything else with ==.
        assert_eq!(merged.status, whole.status);
        assert_eq!(merged.attributes, whole.attributes);
        assert_eq!(merged.axes, whole.axes);
        assert_eq!(merged.csv_columns, whole.csv_columns);
        for (q, w) in merged.quantities.iter().zip(&whole.quantities) {
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(
                (&q.name, &q.unit, &q.description, bits(&q.values)),
                (&w.name, &w.unit, &w.description, bits(&w.values)),
                "quantity {} of {n} merged shards",
                q.name
            );
        }
    }
}
