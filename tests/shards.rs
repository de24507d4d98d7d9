//! Sharded sweeps, `merge` and `plot` (issue 5, items 4 and 5), through the real binary
//! (`CARGO_BIN_EXE_bearing-tables`) in temporary directories:
//!
//! - `sweep --shard K/N` for every K, then `merge`, writes HDF5 and CSV files byte-identical
//!   to the unsharded `sweep`, for N = 1, 2, 3 and every bundled config (plus a small config
//!   with a failed point and three frequencies, also cut into more shards than it has points);
//!   in memory, the merged table equals the unsharded one field by field;
//! - `merge` refuses (exit status 2, a message naming the problem, no table written) shards of
//!   different configs, a missing shard, a duplicated shard, a shard of another tool version
//!   and a whole table given as a shard;
//! - `plot` writes a well-formed SVG with the axis labels and legend, and a PNG of the
//!   requested size, for golden tables; NaN values break the line, and points are joined in
//!   increasing x whatever the order of the axis; unknown names exit 2 naming the valid ones;
//!   a point is failed by its status (a gap), never by its value (`mcrit = inf` of a valid row
//!   is not "failed"); saturated rows get hollow markers and a legend entry; more than ten
//!   curves keep distinct colours; numbers in titles carry SI prefixes and units; long
//!   titles wrap instead of being cut.

mod support;

use std::ffi::OsStr;
use std::fs;
use std::path::{Path, PathBuf};
use support::*;

use tablegen::io::{read_hdf5_table, write_hdf5};
use tablegen::sweep::{run as run_sweep, run_shard, Shard, SHARD_ATTRIBUTE};
use tablegen::table::{Axis, Quantity, Table};

/// A small config: prescribed eccentricity (eps = 0 fails with "no load", so the tables
/// hold a failed point), three frequencies, 7 equilibrium points, a coarse grid.
const SMALL_CONFIG: &str = r#"# small config of tests/shards.rs
[bearing]
type = "plain"
length-to-diameter = 0.5
grooves = { count = 2, width-deg = 20.0, first-center-deg = 90.0 }

[sweep]
eccentricity = [0.6, 0.0, 0.2, 0.8, 0.4, 0.1, 0.7]
frequency-ratio = [0.5, 1.0, 2.0]

[solver]
cavitation = "reynolds"
grid = { circumferential = 24, axial = 7 }

[output]
name = "small_shards"
"#;

fn golden(name: &str) -> PathBuf {
    repo_root().join("tables/golden").join(name)
}

fn temp_dir() -> tempfile::TempDir {
    tempfile::tempdir().expect("temporary directory")
}

/// `bearing-tables sweep CONFIG -o OUT --no-progress [--shard K/N]`, expected to succeed.
fn sweep(config: &Path, out: &Path, shard: Option<(usize, usize)>) {
    let mut args = vec![
        OsStr::new("sweep").to_os_string(),
        config.as_os_str().to_os_string(),
        "-o".into(),
        out.as_os_str().to_os_string(),
        "--no-progress".into(),
    ];
    if let Some((k, n)) = shard {
        args.push("--shard".into());
        args.push(format!("{k}/{n}").into());
    }
    run(args).expect_code(0);
}

/// `bearing-tables merge SHARDS... -o OUT`.
fn merge(shards: &[PathBuf], out: &Path) -> Run {
    let mut args = vec![OsStr::new("merge").to_os_string()];
    args.extend(shards.iter().map(|p| p.as_os_str().to_os_string()));
    args.push("-o".into());
    args.push(out.as_os_str().to_os_string());
    run(args)
}

fn shard_file(dir: &Path, name: &str, k: usize, n: usize) -> PathBuf {
    dir.join(format!("{name}.shard-{k}-of-{n}.h5"))
}

/// Output name of a config file (`[output] name`).
fn config_name(config: &Path) -> String {
    let text = fs::read_to_string(config).expect("config");
    tablegen::parse(&text)
        .unwrap_or_else(|e| panic!("{}: {e}", config.display()))
        .name
}

#[track_caller]
fn assert_same_bytes(a: &Path, b: &Path) {
    let (x, y) = (
        fs::read(a).unwrap_or_else(|e| panic!("{}: {e}", a.display())),
        fs::read(b).unwrap_or_else(|e| panic!("{}: {e}", b.display())),
    );
    if x != y {
        let first = x.iter().zip(&y).position(|(p, q)| p != q);
        panic!(
            "{} ({} bytes) and {} ({} bytes) differ (first differing byte: {first:?})",
            a.display(),
            x.len(),
            b.display(),
            y.len()
        );
    }
}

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

// ---------------------------------------------------------------------------------------
// plot
// ---------------------------------------------------------------------------------------

/// Check that `text` is well-formed XML as far as elements go: one root element, every
/// start tag closed by a matching end tag in order, no `<` or `&` outside markup other than
/// entity references. Returns the element names in document order.
fn check_xml(text: &str) -> Result<Vec<String>, String> {
    let mut stack: Vec<String> = Vec::new();
    let mut names = Vec::new();
    let mut roots = 0;
    let mut rest = text.trim();
    if let Some(r) = rest.strip_prefix("<?xml") {
        rest = &r[r.find("?>").ok_or("unterminated XML declaration")? + 2..];
    }
    while !rest.is_empty() {
        let Some(lt) = rest.find('<') else {
            if !rest.trim().is_empty() && stack.is_empty() {
                return Err(format!("text after the root element: {rest:?}"));
            }
            break;
        };
        let content = &rest[..lt];
        if stack.is_empty() && !content.trim().is_empty() {
            return Err(format!("text outside the root element: {content:?}"));
        }
        for (i, _) in content.match_indices('&') {
            let ent = &content[i..];
            let end = ent.find(';').ok_or(format!("bare '&' in {content:?}"))?;
            let body = &ent[1..end];
            let ok = ["amp", "lt", "gt", "quot", "apos"].contains(&body)
                || body.starts_with('#') && body.len() > 1;
            if !ok {
                return Err(format!("unknown entity &{body};"));
            }
        }
        let gt = rest[lt..].find('>').ok_or("unterminated tag")? + lt;
        let tag = &rest[lt + 1..gt];
        if tag.contains('<') {
            return Err(format!("'<' inside tag {tag:?}"));
        }
        if let Some(name) = tag.strip_prefix('/') {
            let open = stack
                .pop()
                .ok_or(format!("end tag </{name}> without start"))?;
            if open != name.trim() {
                return Err(format!("<{open}> closed by </{name}>"));
            }
        } else if tag.starts_with('!') || tag.starts_with('?') {
            // comment, doctype or processing instruction
        } else {
            let name: String = tag
                .chars()
                .take_while(|c| !c.is_whitespace() && *c != '/')
                .collect();
            if name.is_empty() {
                return Err(format!("tag without a name: <{tag}>"));
            }
            if tag.matches('"').count() % 2 != 0 {
                return Err(format!("unbalanced quotes in <{tag}>"));
            }
            if stack.is_empty() {
                roots += 1;
            }
            names.push(name.clone());
            if !tag.ends_with('/') {
                stack.push(name);
            }
        }
        rest = &rest[gt + 1..];
    }
    if let Some(open) = stack.pop() {
        return Err(format!("<{open}> is never closed"));
    }
    if roots != 1 {
        return Err(format!("{roots} root elements"));
    }
    Ok(names)
}

/// Width and height from a PNG's IHDR chunk, after checking the signature.
fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert!(
        bytes.len() > 33,
        "PNG file too short: {} bytes",
        bytes.len()
    );
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&bytes[8..12], &[0, 0, 0, 13], "IHDR length");
    assert_eq!(&bytes[12..16], b"IHDR", "first chunk is IHDR");
    let be = |b: &[u8]| u32::from_be_bytes([b[0], b[1], b[2], b[3]]);
    assert_eq!(
        &bytes[bytes.len() - 8..bytes.len() - 4],
        b"IEND",
        "last chunk is IEND"
    );
    (be(&bytes[16..20]), be(&bytes[20..24]))
}

/// `bearing-tables plot TABLE ARGS...`.
fn plot(table: &Path, args: &[&str]) -> Run {
    let mut all = vec![OsStr::new("plot").to_os_string(), table.as_os_str().into()];
    all.extend(args.iter().map(|a| OsStr::new(a).to_os_string()));
    run(all)
}

/// The `points` of the SVG polylines drawn in colour `stroke` (as `x,y` pairs).
fn polylines(svg: &str, stroke: &str) -> Vec<Vec<(f64, f64)>> {
    svg.split("<polyline")
        .skip(1)
        .filter(|el| {
            el[..el.find("/>").unwrap_or(el.len())].contains(&format!("stroke=\"{stroke}\""))
        })
        .map(|el| {
            let start = el.find("points=\"").expect("points") + 8;
            let end = start + el[start..].find('"').expect("end of points");
            el[start..end]
                .split_whitespace()
                .map(|p| {
                    let (x, y) = p.split_once(',').expect("x,y");
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect()
        })
        .collect()
}

/// First colour of the plot palette (the first curve).
const FIRST_CURVE: &str = "#1F77B4";

#[test]
fn plot_writes_svg_with_labels_and_legend() {
    let tmp = temp_dir();
    let out = tmp.path().join("kxx.svg");
    let table = golden("three_lobe_ld05.h5");
    let r = plot(
        &table,
        &[
            "--x",
            "sommerfeld",
            "--y",
            "kxx",
            "--series",
            "freq_ratio",
            "--logx",
            "-o",
            out.to_str().unwrap(),
        ],
    );
    r.expect_code(0);
    assert!(r.stdout.contains("3 curves"), "{}", r.stdout);
    let svg = fs::read_to_string(&out).unwrap();
    let names =
        check_xml(&svg).unwrap_or_else(|e| panic!("{}: not well-formed: {e}", out.display()));
    assert_eq!(names.first().map(String::as_str), Some("svg"));
    assert!(svg.trim_start().starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    assert!(svg.contains(r#"width="800" height="600""#), "default size");
    for text in [
        // axis labels: description and unit from the table's attributes
        "Sommerfeld number S = mu N L D (R/C)^2 / W [-]",
        "stiffness kxx C / W [-]",
        // legend, one entry per value of the series axis
        "freq_ratio = 0.5",
        "freq_ratio = 1",
        "freq_ratio = 2",
        // title
        "three_lobe_ld05",
    ] {
        assert!(svg.contains(text), "the SVG has no text {text:?}");
    }
    // Several quantities in one plot, other axes fixed with --at.
    let out2 = tmp.path().join("k.svg");
    plot(
        &table,
        &[
            "--x",
            "sommerfeld",
            "--y",
            "kxx",
            "--y",
            "kyy",
            "--at",
            "freq_ratio=2",
            "-o",
            out2.to_str().unwrap(),
            "--width",
            "500",
            "--height",
            "400",
        ],
    )
    .expect_code(0);
    let svg2 = fs::read_to_string(&out2).unwrap();
    check_xml(&svg2).unwrap();
    for text in [
        "kxx, kyy [-]",
        "three_lobe_ld05 (freq_ratio = 2)",
        r#"width="500" height="400""#,
    ] {
        assert!(svg2.contains(text), "the SVG has no text {text:?}");
    }
}

#[test]
fn plot_writes_png_of_the_requested_size() {
    let tmp = temp_dir();
    let out = tmp.path().join("kxx.png");
    plot(
        &golden("lund_thomsen_ld05.h5"),
        &[
            "--x",
            "sommerfeld",
            "--y",
            "kxx",
            "--logx",
            "-o",
            out.to_str().unwrap(),
            "--width",
            "640",
            "--height",
            "360",
        ],
    )
    .expect_code(0);
    assert_eq!(png_size(&fs::read(&out).unwrap()), (640, 360));
    // Default size; another golden table, series over a length-1 axis.
    let out = tmp.path().join("PLOT.PNG");
    plot(
        &golden("plain_ld1.h5"),
        &[
            "--x",
            "eccentricity",
            "--y",
            "attitude_deg",
            "--series",
            "freq_ratio",
            "-o",
            out.to_str().unwrap(),
        ],
    )
    .expect_code(0);
    assert_eq!(png_size(&fs::read(&out).unwrap()), (800, 600));
}

#[test]
fn plot_joins_points_in_increasing_x_and_breaks_lines_at_nan() {
    let tmp = temp_dir();
    // Sommerfeld numbers of this golden table are listed in decreasing order.
    let table = golden("lund_thomsen_ld05.h5");
    let out = tmp.path().join("sorted.svg");
    plot(
        &table,
        &[
            "--x",
            "sommerfeld",
            "--y",
            "kxx",
            "-o",
            out.to_str().unwrap(),
        ],
    )
    .expect_code(0);
    let lines = polylines(&fs::read_to_string(&out).unwrap(), FIRST_CURVE);
    assert_eq!(lines.len(), 1, "one unbroken line: {lines:?}");
    assert_eq!(lines[0].len(), 16, "16 points");
    assert!(
        lines[0].windows(2).all(|w| w[0].0 < w[1].0),
        "points joined in increasing x: {:?}",
        lines[0]
    );
    // NaN at the 6th point (in increasing S) and at the largest S: two lines, 5 and 9 points.
    let holes = tmp.path().join("holes.h5");
    {
        let _no_fork = FORK_GUARD.write().unwrap_or_else(|e| e.into_inner());
        let mut t = read_hdf5_table(&table).unwrap();
        let s = t.axes[0].values.clone();
        let mut order: Vec<usize> = (0..s.len()).collect();
        order.sort_by(|&a, &b| s[a].total_cmp(&s[b]));
        let kxx = t.quantities.iter_mut().find(|q| q.name == "kxx").unwrap();
        kxx.values[order[5]] = f64::NAN;
        kxx.values[order[15]] = f64::NAN;
        write_hdf5(&t, &holes).unwrap();
    }
    let out = tmp.path().join("holes.svg");
    let r = plot(
        &holes,
        &[
            "--x",
            "sommerfeld",
            "--y",
            "kxx",
            "--logx",
            "-o",
            out.to_str().unwrap(),
        ],
    );
    r.expect_code(0);
    assert!(r.stdout.contains("2 NaN"), "{}", r.stdout);
    let lines = polylines(&fs::read_to_string(&out).unwrap(), FIRST_CURVE);
    let lens: Vec<usize> = lines.iter().map(Vec::len).collect();
    assert_eq!(lens, vec![5, 9], "line broken at the NaN points");
}

#[test]
fn plot_errors_name_the_valid_names() {
    let tmp = temp_dir();
    let out = tmp.path().join("bad.svg");
    let o = out.to_str().unwrap();
    let table = golden("three_lobe_ld05.h5");
    let cases: &[(&[&str], &[&str])] = &[
        (
            &["--x", "speed", "--y", "kxx", "--series", "freq_ratio"],
            &["--x speed", "no axis \"speed\"", "sommerfeld, freq_ratio"],
        ),
        (
            &["--x", "kxx", "--y", "kyy", "--series", "freq_ratio"],
            &["kxx is a quantity", "sommerfeld, freq_ratio"],
        ),
        (
            &[
                "--x",
                "sommerfeld",
                "--y",
                "stiffness",
                "--series",
                "freq_ratio",
            ],
            &[
                "--y stiffness",
                "no quantity \"stiffness\"",
                "eccentricity, attitude_deg",
                "kxx",
                "mcrit",
            ],
        ),
        (
            &["--x", "sommerfeld", "--y", "kxx", "--series", "gain"],
            &["--series gain", "sommerfeld, freq_ratio"],
        ),
        (
            &["--x", "sommerfeld", "--y", "kxx", "--at", "gain=1"],
            &["--at gain", "sommerfeld, freq_ratio"],
        ),
        (
            &["--x", "sommerfeld", "--y", "kxx"],
            &[
                "freq_ratio has 3 values",
                "--at freq_ratio=VALUE",
                "--series freq_ratio",
            ],
        ),
        (
            &["--x", "sommerfeld", "--y", "kxx", "--at", "freq_ratio=0.7"],
            &["0.7 is not a value of axis freq_ratio", "0.5, 1, 2"],
        ),
    ];
    for (args, parts) in cases {
        let mut all = args.to_vec();
        all.extend(["-o", o]);
        plot(&table, &all)
            .expect_code(EXIT_BAD_INPUT)
            .expect_stderr(parts);
        assert!(!out.exists(), "a failed plot wrote {}", out.display());
    }
    // Output format and size.
    plot(
        &table,
        &[
            "--x",
            "sommerfeld",
            "--y",
            "kxx",
            "--at",
            "freq_ratio=1",
            "-o",
            "x.pdf",
        ],
    )
    .expect_code(EXIT_BAD_INPUT)
    .expect_stderr(&[".svg or .png"]);
    plot(
        &table,
        &[
            "--x",
            "sommerfeld",
            "--y",
            "kxx",
            "--at",
            "freq_ratio=1",
            "-o",
            o,
            "--width",
            "5",
        ],
    )
    .expect_code(EXIT_BAD_INPUT)
    .expect_stderr(&["--width 5"]);
    // kyx changes sign: no logarithmic y axis.
    plot(
        &golden("lund_thomsen_ld05.h5"),
        &["--x", "sommerfeld", "--y", "kyx", "--logy", "-o", o],
    )
    .expect_code(EXIT_BAD_INPUT)
    .expect_stderr(&["--logy", "kyx"]);
    assert!(!out.exists());
}

#[test]
fn xml_checker_rejects_broken_documents() {
    assert!(check_xml("<svg a=\"1\"><text>a &amp; b</text><line/></svg>").is_ok());
    assert!(check_xml("<svg><text>a</svg></text>").is_err());
    assert!(check_xml("<svg><text>a</text>").is_err());
    assert!(check_xml("<svg>a & b</svg>").is_err());
    assert!(check_xml("<svg/><svg/>").is_err());
}

/// The stroke colours of the SVG's polylines, in order of first appearance.
fn stroke_colours(svg: &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for el in svg.split("<polyline").skip(1) {
        let el = &el[..el.find("/>").unwrap_or(el.len())];
        if let Some(i) = el.find("stroke=\"") {
            let c = el[i + 8..].split('"').next().unwrap_or("").to_string();
            if !out.contains(&c) {
                out.push(c);
            }
        }
    }
    out
}

#[test]
fn plot_marks_saturated_rows_and_numbers_in_titles_carry_units() {
    let tmp = temp_dir();
    let out = tmp.path().join("active.svg");
    let r = plot(
        &golden("active_tpjb_4pad_lbp.h5"),
        &[
            "--x",
            "gain_p",
            "--y",
            "kxx",
            "--series",
            "freq_ratio",
            "--at",
            "sommerfeld=1",
            "--at",
            "supply_pressure=5e6",
            "--at",
            "gain_d=0",
            "-o",
            out.to_str().unwrap(),
        ],
    );
    r.expect_code(0);
    assert!(
        r.stdout.contains("16 saturated points drawn hollow"),
        "{}",
        r.stdout
    );
    assert!(!r.stdout.contains("failed"), "{}", r.stdout);
    let svg = fs::read_to_string(&out).unwrap();
    check_xml(&svg).unwrap();
    for text in [
        "hollow marker: saturated row",
        "supply_pressure = 5 MPa",
        "gain_d = 0 V s/m",
    ] {
        assert!(svg.contains(text), "the SVG has no text {text:?}");
    }
    assert!(!svg.contains("5000000"), "raw number in the title");
}

#[test]
fn plot_counts_failed_points_by_status_never_by_value() {
    let tmp = temp_dir();
    let source = golden("lund_thomsen_ld05.h5");
    let mut t = {
        let _no_fork = FORK_GUARD.write().unwrap_or_else(|e| e.into_inner());
        read_hdf5_table(&source).unwrap()
    };
    // Valid rows without an instability threshold: wfr = 0 and mcrit = inf (status ok).
    for q in t.quantities.iter_mut() {
        match q.name.as_str() {
            "mcrit" => q.values.iter_mut().for_each(|v| *v = f64::INFINITY),
            "wfr" => q.values.iter_mut().for_each(|v| *v = 0.0),
            _ => {}
        }
    }
    // One failed row whose value is finite: a gap all the same.
    t.status[3] = "not converged".to_string();
    let path = tmp.path().join("thresholds.h5");
    {
        let _no_fork = FORK_GUARD.write().unwrap_or_else(|e| e.into_inner());
        write_hdf5(&t, &path).unwrap();
    }
    let out = tmp.path().join("wfr.svg");
    let o = out.to_str().unwrap();
    let r = plot(&path, &["--x", "sommerfeld", "--y", "wfr", "-o", o]);
    r.expect_code(0);
    assert!(
        r.stdout.contains("1 failed point (by status) left as gaps"),
        "{}",
        r.stdout
    );
    assert!(!r.stdout.contains("NaN"), "{}", r.stdout);
    let lines = polylines(&fs::read_to_string(&out).unwrap(), FIRST_CURVE);
    let lens: Vec<usize> = lines.iter().map(Vec::len).collect();
    assert_eq!(
        lens.iter().sum::<usize>(),
        15,
        "the failed row is a gap: {lens:?}"
    );
    assert_eq!(lens.len(), 2, "{lens:?}");
    // mcrit = inf at every valid row: nothing to draw, but nothing "failed" either.
    let r = plot(&path, &["--x", "sommerfeld", "--y", "mcrit", "-o", o]);
    r.expect_code(EXIT_BAD_INPUT).expect_stderr(&[
        "nothing to plot",
        "NaN or infinite",
        "1 of the 16 selected points failed",
    ]);
}

#[test]
fn plot_keeps_many_curves_apart_and_long_titles_whole() {
    let tmp = temp_dir();
    let n_series = 14;
    let x: Vec<f64> = vec![1.0, 2.0, 3.0, 4.0];
    let s: Vec<f64> = (0..n_series).map(f64::from).collect();
    let values: Vec<f64> = s
        .iter()
        .flat_map(|&si| x.iter().map(move |&xi| xi * (1.0 + si)))
        .collect();
    let axis = |name: &str, values: &[f64]| Axis {
        name: name.to_string(),
        unit: "1".to_string(),
        description: String::new(),
        values: values.to_vec(),
    };
    let table = Table {
        name: "many".to_string(),
        axes: vec![axis("series_axis", &s), axis("x_axis", &x)],
        quantities: vec![Quantity {
            name: "q".to_string(),
            unit: "1".to_string(),
            description: "a quantity".to_string(),
            values,
        }],
        status: vec!["ok".to_string(); x.len() * s.len()],
        csv_columns: vec!["series_axis".into(), "x_axis".into(), "q".into()],
        attributes: Vec::new(),
    };
    let path = tmp.path().join("many.h5");
    {
        let _no_fork = FORK_GUARD.write().unwrap_or_else(|e| e.into_inner());
        write_hdf5(&table, &path).unwrap();
    }
    let out = tmp.path().join("many.svg");
    let title = "a very long title that names every condition of the plot, one after \
                 the other, until it is far wider than the image could ever show on one line";
    plot(
        &path,
        &[
            "--x",
            "x_axis",
            "--y",
            "q",
            "--series",
            "series_axis",
            "--title",
            title,
            "-o",
            out.to_str().unwrap(),
        ],
    )
    .expect_code(0);
    let svg = fs::read_to_string(&out).unwrap();
    check_xml(&svg).unwrap();
    let colours = stroke_colours(&svg);
    let curve_colours: Vec<&String> = colours.iter().filter(|c| c.as_str() != "#000000").collect();
    assert!(
        curve_colours.len() >= n_series as usize,
        "{} curves, {} distinct colours: {colours:?}",
        n_series,
        curve_colours.len()
    );
    // The title wraps: every word is in the SVG, none cut off.
    for word in title.split_whitespace() {
        assert!(svg.contains(word), "the SVG lacks {word:?} of the title");
    }
    assert!(svg.contains("far wider than the image"), "{svg:.0}");
}
