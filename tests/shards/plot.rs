//! `plot`: well-formed SVG and PNG, line joins and gaps, error messages, failed and
//! saturated points, colours and titles.

use super::*;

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

/// A control character in a title (or anything drawn) must not reach the SVG: XML 1.0
/// cannot hold it, and the file would be malformed (issue 10).
#[test]
fn plot_title_with_control_characters_writes_wellformed_svg() {
    let tmp = temp_dir();
    let out = tmp.path().join("ctrl.svg");
    let table = golden("three_lobe_ld05.h5");
    let r = plot(
        &table,
        &[
            "--x",
            "sommerfeld",
            "--y",
            "kxx",
            "--at",
            "freq_ratio=1",
            "--title",
            "bell\u{7} escape\u{1b}[31m nul-free\u{1} c1\u{85}",
            "-o",
            out.to_str().unwrap(),
        ],
    );
    r.expect_code(0);
    let svg = fs::read_to_string(&out).unwrap();
    check_xml(&svg).unwrap_or_else(|e| panic!("{}: not well-formed: {e}", out.display()));
    let bad: Vec<char> = svg
        .chars()
        .filter(|c| c.is_control() && !matches!(c, '\n' | '\r' | '\t'))
        .collect();
    assert!(bad.is_empty(), "control characters in the SVG: {bad:?}");
    assert!(
        svg.contains("bell\u{FFFD} escape\u{FFFD}[31m"),
        "title kept, controls replaced"
    );
}
