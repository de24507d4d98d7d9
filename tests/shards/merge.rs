//! `merge` refuses shards that do not make one table: exit 2, a message naming the
//! problem, nothing written.

use super::*;

/// The shards of `SMALL_CONFIG` cut in `n`, in `dir`; returns their paths (shard k at k).
fn small_shards(dir: &Path, config_text: &str, n: usize) -> Vec<PathBuf> {
    fs::create_dir_all(dir).unwrap();
    let config = dir.join("config.toml");
    fs::write(&config, config_text).unwrap();
    (0..n)
        .map(|k| {
            sweep(&config, dir, Some((k, n)));
            shard_file(dir, "small_shards", k, n)
        })
        .collect()
}

/// `merge` must fail with exit status 2, a message containing `parts`, and write nothing.
#[track_caller]
fn expect_merge_refused(shards: &[PathBuf], out: &Path, parts: &[&str]) {
    let r = merge(shards, out);
    r.expect_code(EXIT_BAD_INPUT).expect_stderr(parts);
    for ext in ["h5", "csv"] {
        let f = out.join(format!("small_shards.{ext}"));
        assert!(
            !f.exists(),
            "{} was written by a refused merge",
            f.display()
        );
    }
    eprintln!("  ok refused: {}", r.stderr.trim());
}

#[test]
fn merge_refuses_shards_of_different_configs() {
    let tmp = temp_dir();
    let a = small_shards(&tmp.path().join("a"), SMALL_CONFIG, 2);
    // The same config with one number changed.
    let edited = SMALL_CONFIG.replace("length-to-diameter = 0.5", "length-to-diameter = 0.6");
    assert_ne!(edited, SMALL_CONFIG);
    let b = small_shards(&tmp.path().join("b"), &edited, 2);
    expect_merge_refused(
        &[a[0].clone(), b[1].clone()],
        &tmp.path().join("out"),
        &[
            "different configs",
            "line 4",
            "length-to-diameter = 0.5",
            "length-to-diameter = 0.6",
            &a[0].display().to_string(),
            &b[1].display().to_string(),
        ],
    );
}

#[test]
fn merge_refuses_missing_duplicated_and_whole_tables() {
    let tmp = temp_dir();
    let dir = tmp.path().join("shards");
    let s = small_shards(&dir, SMALL_CONFIG, 3);
    let out = tmp.path().join("out");
    // Shard 1 of 3 missing.
    expect_merge_refused(
        &[s[0].clone(), s[2].clone()],
        &out,
        &["shard 1 of 3 missing", "given 0, 2"],
    );
    // Shards 1 and 2 missing.
    expect_merge_refused(&[s[0].clone()], &out, &["shards 1, 2 of 3 missing"]);
    // Shard 2 given twice (the same file, and a copy of it).
    let copy = tmp.path().join("copy.h5");
    fs::copy(&s[2], &copy).unwrap();
    expect_merge_refused(
        &[s[0].clone(), s[1].clone(), s[2].clone(), copy.clone()],
        &out,
        &[
            "shard 2/3 is given more than once",
            "tables 3, 4",
            &copy.display().to_string(),
        ],
    );
    expect_merge_refused(
        &[s[0].clone(), s[1].clone(), s[1].clone(), s[2].clone()],
        &out,
        &["shard 1/3 is given more than once"],
    );
    // A whole (unsharded) table among the shards.
    let whole_dir = tmp.path().join("whole");
    sweep(&dir.join("config.toml"), &whole_dir, None);
    let whole = whole_dir.join("small_shards.h5");
    expect_merge_refused(
        &[s[0].clone(), whole.clone(), s[1].clone(), s[2].clone()],
        &out,
        &["table 2", "is a whole table, not a shard", "shard"],
    );
    // A shard of another cut (2 shards) among shards of 3.
    let other = small_shards(&tmp.path().join("two"), SMALL_CONFIG, 2);
    expect_merge_refused(
        &[s[0].clone(), s[1].clone(), other[1].clone()],
        &out,
        &["different numbers of shards", "one of 3", "one of 2"],
    );
    // A CSV file is not a shard.
    let csv = whole_dir.join("small_shards.csv");
    expect_merge_refused(&[csv], &out, &["HDF5 shard tables"]);
    // The complete set still merges.
    merge(&s, &out).expect_code(0);
}

#[test]
fn merge_refuses_shards_of_different_tool_versions() {
    let tmp = temp_dir();
    let s = small_shards(&tmp.path().join("shards"), SMALL_CONFIG, 2);
    let forged = tmp.path().join("forged.shard-1-of-2.h5");
    {
        let _no_fork = FORK_GUARD.write().unwrap_or_else(|e| e.into_inner());
        let mut t = read_hdf5_table(&s[1]).unwrap();
        let v = t
            .attributes
            .iter_mut()
            .find(|(k, _)| k == "tool_version")
            .expect("tool_version attribute");
        v.1 = "bearing-tables 0.0.1-forged".to_string();
        write_hdf5(&t, &forged).unwrap();
    }
    expect_merge_refused(
        &[s[0].clone(), forged.clone()],
        &tmp.path().join("out"),
        &[
            "different tool versions",
            "bearing-tables 0.0.1-forged",
            &format!("bearing-tables {}", env!("CARGO_PKG_VERSION")),
            &forged.display().to_string(),
        ],
    );
}
