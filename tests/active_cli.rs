//! End-to-end tests of the `[active]` config section (active lubrication of tilting-pad
//! bearings) through the `bearing-tables` binary, in the style of tests/cli.rs:
//!
//! * bad variants of the bundled example `configs/active_tpjb_4pad_lbp.toml` (one change
//!   each) are refused with exit 2, a message naming the offending key (and the rule), and
//!   no output file;
//! * the example itself sweeps, every row is `ok` or `saturated`, `saturated` is exactly the
//!   rows whose requested complex gain leaves the valve's linear range (thesis eq. 4.1.1),
//!   the coefficients are affine in the proportional gain inside that range (region I) and
//!   saturated rows hold the gain at the limit;
//! * `info` lists the active axes of the HDF5 table and `interp` reads it at an interior
//!   point.
//!
//! Every test runs the real binary (`CARGO_BIN_EXE_bearing-tables`) in a temporary
//! directory. At the end: frequency ratio 0 is evaluated (the w -> 0 limit), and an orifice
//! whose edge reaches past its pad is refused.

mod support;

use std::collections::{BTreeMap, BTreeSet};
use std::ffi::OsStr;
use std::fs;
use std::path::{Path, PathBuf};
use support::*;

/// The bundled example with an `[active]` section.
const ACTIVE_EXAMPLE: &str = "configs/active_tpjb_4pad_lbp.toml";

/// The bundled passive tilting-pad config (same bearing, no `[active]`, no `[operating]`).
const TILTING_EXAMPLE: &str = "configs/tpjb_4pad_lbp.toml";

/// Thesis eq. (4.1.1): control-voltage limit U_max (V) and vibration amplitude as a fraction
/// of the clearance. The example config gives no `active.linear-range`, so these defaults
/// apply (checked in [`ExampleConfig::read`]). Written out here, not taken from the `servo`
/// crate, so that the test does not share the product's constants.
const MAX_VOLTAGE_V: f64 = 0.25;
const AMPLITUDE_FRACTION: f64 = 0.3;

/// Relative margin around the linear range's boundary within which a row may be either.
const BOUNDARY_RTOL: f64 = 1e-9;

/// Tolerance of the affine-in-gain checks, relative to the size of the values compared.
const AFFINE_RTOL: f64 = 1e-9;

/// Coefficients checked for affinity in the gains. The cross-coupled ones (kxy, kyx, cxy,
/// cyx) are zero up to some 1e-7 for this symmetric load-between-pads bearing, so their
/// rounding error relative to their own size is far larger and they are left out.
const DIAGONAL: [&str; 4] = ["kxx", "kyy", "cxx", "cyy"];

// ---------------------------------------------------------------------------------------
// Running the binary and reading what it wrote (as tests/cli.rs).
// ---------------------------------------------------------------------------------------

/// `bearing-tables sweep CONFIG -o OUT --no-progress`.
fn sweep(config: &Path, out: &Path) -> Run {
    run([
        OsStr::new("sweep"),
        config.as_os_str(),
        OsStr::new("-o"),
        out.as_os_str(),
        OsStr::new("--no-progress"),
    ])
}

/// Text of a bundled config, by path from the repository root.
fn bundled(path: &str) -> String {
    let p = repo_root().join(path);
    fs::read_to_string(&p).unwrap_or_else(|e| panic!("cannot read {}: {e}", p.display()))
}

/// The `.csv` and `.h5` files that a sweep wrote into the otherwise empty `dir`.
fn written_table(dir: &Path) -> (PathBuf, PathBuf) {
    let names = file_names(dir);
    let csv: Vec<&String> = names.iter().filter(|n| n.ends_with(".csv")).collect();
    assert_eq!(
        csv.len(),
        1,
        "expected one CSV in {}: {names:?}",
        dir.display()
    );
    let stem = csv[0].trim_end_matches(".csv");
    let want: BTreeSet<String> = [format!("{stem}.csv"), format!("{stem}.h5")].into();
    assert_eq!(names, want, "files written into {}", dir.display());
    (
        dir.join(format!("{stem}.csv")),
        dir.join(format!("{stem}.h5")),
    )
}

/// A CSV table: the header and the rows, every row as wide as the header.
struct Csv {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Csv {
    fn read(path: &Path) -> Csv {
        let text = fs::read_to_string(path)
            .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
        let mut lines = text.lines();
        let header = split_csv_line(lines.next().expect("header line"));
        let rows: Vec<Vec<String>> = lines.map(split_csv_line).collect();
        for (i, r) in rows.iter().enumerate() {
            assert_eq!(r.len(), header.len(), "{}: row {i} width", path.display());
        }
        Csv { header, rows }
    }

    fn column(&self, name: &str) -> usize {
        self.header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("no column {name} in {:?}", self.header))
    }

    /// Numeric value of column `name` in row `i`.
    fn value(&self, i: usize, name: &str) -> f64 {
        number(&self.rows[i][self.column(name)], &format!("row {i} {name}"))
    }

    fn status(&self, i: usize) -> &str {
        &self.rows[i][self.column("status")]
    }
}

// ---------------------------------------------------------------------------------------
// The numbers of the example config that the checks need, read from its text.
// ---------------------------------------------------------------------------------------

/// The right-hand side of the first line `key = ...` of a config text, comment removed.
fn config_rhs<'a>(text: &'a str, key: &str) -> &'a str {
    text.lines()
        .find_map(|l| {
            let (k, v) = l.split_once('=')?;
            (k.trim() == key).then(|| v.split('#').next().unwrap().trim())
        })
        .unwrap_or_else(|| panic!("no line `{key} = ...` in the config"))
}

/// A number `key = 1.5` of a config text.
fn config_number(text: &str, key: &str) -> f64 {
    number(config_rhs(text, key), key)
}

/// A one-line list `key = [1.0, 2.0]` of a config text.
fn config_list(text: &str, key: &str) -> Vec<f64> {
    let rhs = config_rhs(text, key);
    let inner = rhs
        .strip_prefix('[')
        .and_then(|r| r.strip_suffix(']'))
        .unwrap_or_else(|| panic!("{key}: {rhs:?} is not a one-line list"));
    inner.split(',').map(|x| number(x.trim(), key)).collect()
}

/// What the checks of the example's table need from its config.
struct ExampleConfig {
    /// Running speed, rad/s.
    speed_rad_s: f64,
    /// Largest |G(j w)| of the linear range, `U_max / (0.3 C)`, V/m.
    max_gain_v_per_m: f64,
    /// The table's axes in CSV column names, with the config's values.
    axes: Vec<(&'static str, Vec<f64>)>,
}

impl ExampleConfig {
    fn read(text: &str) -> ExampleConfig {
        // The defaults assumed below: the thesis's linear range, every valve at gain scale 1.
        assert!(
            !text.contains("linear-range") && !text.contains("gain-scale"),
            "the example now sets linear-range or gain-scale: update this test"
        );
        let speed_rad_s = config_number(text, "speed-rpm") * std::f64::consts::PI / 30.0;
        let clearance_m = config_number(text, "clearance-m");
        let axes = vec![
            ("sommerfeld", config_list(text, "sommerfeld")),
            ("supply_pressure", config_list(text, "supply-pressure-pa")),
            ("gain_p", config_list(text, "gain-p")),
            ("gain_d", config_list(text, "gain-d")),
            ("freq_ratio", config_list(text, "frequency-ratio")),
        ];
        ExampleConfig {
            speed_rad_s,
            max_gain_v_per_m: MAX_VOLTAGE_V / (AMPLITUDE_FRACTION * clearance_m),
            axes,
        }
    }

    /// |G(j w)| = sqrt(G_P^2 + (w G_D)^2) requested at frequency ratio `freq_ratio`, V/m.
    fn requested_gain(&self, gain_p: f64, gain_d: f64, freq_ratio: f64) -> f64 {
        gain_p.hypot(freq_ratio * self.speed_rad_s * gain_d)
    }
}

/// Sweep the example into `dir/out`: exit 0, no failed point; its config and CSV table.
fn sweep_example(dir: &Path) -> (ExampleConfig, Csv, PathBuf) {
    let text = bundled(ACTIVE_EXAMPLE);
    let out = dir.join("out");
    let r = sweep(&repo_root().join(ACTIVE_EXAMPLE), &out);
    r.expect_code(0);
    assert!(r.stdout.contains(", 0 failed"), "stdout:\n{}", r.stdout);
    let (csv, h5) = written_table(&out);
    (ExampleConfig::read(&text), Csv::read(&csv), h5)
}

// ---------------------------------------------------------------------------------------
// Bad input: exit 2, a message naming the key and the rule, no output written.
// ---------------------------------------------------------------------------------------

/// Which bundled config a bad case starts from.
#[derive(Clone, Copy, Debug)]
enum Base {
    /// configs/active_tpjb_4pad_lbp.toml
    Active,
    /// configs/tpjb_4pad_lbp.toml
    Tilting,
}

impl Base {
    fn text(self) -> String {
        bundled(match self {
            Base::Active => ACTIVE_EXAMPLE,
            Base::Tilting => TILTING_EXAMPLE,
        })
    }
}

/// One way to break a bundled config.
struct BadCase {
    what: &'static str,
    base: Base,
    /// (from, to), applied in order: the first occurrence of `from` is replaced by `to`.
    /// Mostly one edit; a few cases need two to change one thing (e.g. a plain bearing has
    /// no pads to keep).
    edits: &'static [(&'static str, &'static str)],
    /// Texts that stderr must contain: the key and a stable fragment of its rule.
    expect: &'static [&'static str],
}

// Lines of the example that the cases edit.
const ORIFICE: &str =
    "orifice = { position = 0.5, zbar = 0.0, diameter-m = 2.0e-3, length-m = 2.0e-2 }";
const LEAKAGE: &str = ", leakage-m3-per-s-per-pa = 1.0e-12";
const SUPPLY: &str = "supply-pressure-pa = [2.0e6, 5.0e6, 1.0e7]";
const GAIN_P: &str = "gain-p = [-3.0e4, -1.5e4, -7.5e3, 0.0, 7.5e3, 1.5e4, 3.0e4]";
const GAIN_D: &str = "gain-d = [0.0, 20.0]";
const OPERATING: &str = "[operating]
diameter-m = 0.1
clearance-m = 5.556e-5
viscosity-pa-s = 0.03
speed-rpm = 2400.0
";
const PADS: &str = "pads = { count = 4, arc-deg = 80.0, offset = 0.5, preload = 0.25, load = \"between-pads\" }\npivot = { type = \"rigid\" }\n";
const TILTING_FREQUENCIES: &str = "frequency-ratio = [0.5, 1.0, 1.5, 2.0]";

const BAD_CASES: &[BadCase] = &[
    // --- The valve.
    BadCase {
        what: "valve natural frequency zero",
        base: Base::Active,
        edits: &[("natural-frequency-hz = 400.0", "natural-frequency-hz = 0.0")],
        expect: &[
            "active.valve.natural-frequency-hz",
            "must be positive and finite",
            "got 0",
        ],
    },
    BadCase {
        what: "valve natural frequency negative",
        base: Base::Active,
        edits: &[("natural-frequency-hz = 400.0", "natural-frequency-hz = -400.0")],
        expect: &[
            "active.valve.natural-frequency-hz",
            "must be positive and finite",
            "got -400",
        ],
    },
    BadCase {
        what: "valve natural frequency NaN",
        base: Base::Active,
        edits: &[("natural-frequency-hz = 400.0", "natural-frequency-hz = nan")],
        expect: &["active.valve.natural-frequency-hz", "got NaN"],
    },
    BadCase {
        what: "zero-lapped valve (leakage key removed) with a supply-pressure axis",
        base: Base::Active,
        edits: &[(LEAKAGE, "")],
        expect: &[
            "sweep.supply-pressure-pa",
            "zero-lapped valve",
            "active.valve.leakage-m3-per-s-per-pa",
        ],
    },
    BadCase {
        what: "zero-lapped valve (leakage 0) with a supply-pressure axis",
        base: Base::Active,
        edits: &[(
            "leakage-m3-per-s-per-pa = 1.0e-12",
            "leakage-m3-per-s-per-pa = 0.0",
        )],
        expect: &["sweep.supply-pressure-pa", "zero-lapped valve"],
    },
    BadCase {
        what: "under-lapped valve without sweep.supply-pressure-pa",
        base: Base::Active,
        edits: &[(SUPPLY, "")],
        expect: &[
            "sweep.supply-pressure-pa",
            "under-lapped valve",
            "needs the supply pressure",
        ],
    },
    BadCase {
        what: "negative leakage",
        base: Base::Active,
        edits: &[(
            "leakage-m3-per-s-per-pa = 1.0e-12",
            "leakage-m3-per-s-per-pa = -1.0e-12",
        )],
        expect: &["active.valve.leakage-m3-per-s-per-pa", "must be finite and >= 0"],
    },
    BadCase {
        what: "unknown key in the valve's inline table",
        base: Base::Active,
        edits: &[("damping-ratio = 0.7,", "damping-ratio = 0.7, colour = 1,")],
        expect: &["`colour`", "unknown field", "`natural-frequency-hz`"],
    },
    // --- Mode and gains.
    BadCase {
        what: "non-zero gains with mode = \"hybrid\"",
        base: Base::Active,
        edits: &[("mode = \"active\"", "mode = \"hybrid\"")],
        expect: &[
            "sweep.gain-p",
            "non-zero gains need active.mode = \"active\"",
        ],
    },
    BadCase {
        what: "non-zero derivative gains with mode = \"hybrid\" (G_P all zero)",
        base: Base::Active,
        edits: &[
            ("mode = \"active\"", "mode = \"hybrid\""),
            (GAIN_P, "gain-p = [0.0]"),
        ],
        expect: &[
            "sweep.gain-d",
            "non-zero gains need active.mode = \"active\"",
        ],
    },
    BadCase {
        what: "non-zero gains with mode = \"passive\"",
        base: Base::Active,
        edits: &[
            ("mode = \"active\"", "mode = \"passive\""),
            ("supply-pressure-pa = [2.0e6, 5.0e6, 1.0e7]\n", ""),
        ],
        expect: &[
            "sweep.gain-p",
            "non-zero gains need active.mode = \"active\"",
        ],
    },
    BadCase {
        what: "a supply-pressure axis with mode = \"supply-lost\"",
        base: Base::Active,
        edits: &[("mode = \"active\"", "mode = \"supply-lost\"")],
        expect: &["sweep.supply-pressure-pa", "has no effect in mode SupplyLost"],
    },
    BadCase {
        what: "hybrid mode with a zero-lapped valve (gains zero, no supply axis)",
        base: Base::Active,
        edits: &[
            ("mode = \"active\"", "mode = \"hybrid\""),
            (LEAKAGE, ""),
            (SUPPLY, ""),
            (GAIN_P, "gain-p = [0.0]"),
            (GAIN_D, "gain-d = [0.0]"),
        ],
        expect: &["active.mode", "needs an under-lapped valve"],
    },
    BadCase {
        what: "unknown mode",
        base: Base::Active,
        edits: &[("mode = \"active\"", "mode = \"turbo\"")],
        expect: &["`turbo`", "unknown variant"],
    },
    // --- Valve lines and pads.
    BadCase {
        what: "port pad 5 of 4 pads",
        base: Base::Active,
        edits: &[("port-b-pad = 3", "port-b-pad = 5")],
        expect: &[
            "active.valves[0].port-b-pad",
            "pad numbers run from 1 to 4",
            "got 5",
        ],
    },
    BadCase {
        what: "port pad 0 (pads count from 1)",
        base: Base::Active,
        edits: &[("port-a-pad = 1", "port-a-pad = 0")],
        expect: &[
            "active.valves[0].port-a-pad",
            "pad numbers run from 1 to 4",
            "got 0",
        ],
    },
    BadCase {
        what: "port pad out of range on the second valve",
        base: Base::Active,
        edits: &[("port-a-pad = 2", "port-a-pad = 5")],
        expect: &["active.valves[1].port-a-pad", "got 5"],
    },
    BadCase {
        what: "the same pad on both ports of one valve",
        base: Base::Active,
        edits: &[("port-b-pad = 3", "port-b-pad = 1")],
        expect: &["active.valves[0].port-b-pad", "must differ from port-a-pad"],
    },
    BadCase {
        what: "the same pad on ports of two valves",
        base: Base::Active,
        edits: &[("port-a-pad = 2", "port-a-pad = 1")],
        expect: &[
            "active.valves[1].port-a-pad",
            "pad 1 is already fed by active.valves[0].port-a-pad",
        ],
    },
    BadCase {
        what: "a gain set with one gain for two valves",
        base: Base::Active,
        edits: &[(
            "gain-d = [0.0, 20.0]",
            "gain-sets = [{ name = \"a\", gain-p = [1.0] }]",
        ), ("gain-p = [-3.0e4, -1.5e4, -7.5e3, 0.0, 7.5e3, 1.5e4, 3.0e4]\n", "")],
        expect: &["sweep.gain-sets[0].gain-p", "one value per valve (2)"],
    },
    BadCase {
        what: "gain sets with the same name",
        base: Base::Active,
        edits: &[(
            "gain-d = [0.0, 20.0]",
            "gain-sets = [{ name = \"a\", gain-p = [1.0, 0.0] }, { name = \"a\", gain-p = [0.0, 1.0] }]",
        ), ("gain-p = [-3.0e4, -1.5e4, -7.5e3, 0.0, 7.5e3, 1.5e4, 3.0e4]\n", "")],
        expect: &["sweep.gain-sets[1].name", "distinct"],
    },
    BadCase {
        what: "gain sets beside gain-p",
        base: Base::Active,
        edits: &[(
            "gain-d = [0.0, 20.0]",
            "gain-sets = [{ name = \"a\", gain-p = [1.0, 0.0] }]",
        )],
        expect: &["sweep.gain-p", "not both"],
    },
    BadCase {
        what: "an orifice off the mid-plane on a half grid",
        base: Base::Active,
        edits: &[("zbar = 0.0", "zbar = 0.4")],
        expect: &["active.orifices[0].zbar", "mid-plane-symmetry = false"],
    },
    BadCase {
        what: "port A on the negative side of the valve's axis",
        base: Base::Active,
        edits: &[(
            "{ axis-deg = 45.0, port-a-pad = 1, port-b-pad = 3 }",
            "{ axis-deg = 45.0, port-a-pad = 3, port-b-pad = 1 }",
        )],
        expect: &["bearing", "valve 1: port A feeds the pad on the positive side"],
    },
    BadCase {
        what: "linear-range amplitude fraction 0",
        base: Base::Active,
        edits: &[(
            "valves = [",
            "linear-range = { amplitude-fraction = 0.0 }\nvalves = [",
        )],
        expect: &["active.linear-range.amplitude-fraction", "must be in (0, 1]"],
    },
    BadCase {
        what: "no valve",
        base: Base::Active,
        edits: &[(
            "valves = [
    { axis-deg = 45.0, port-a-pad = 1, port-b-pad = 3 },
    { axis-deg = 135.0, port-a-pad = 2, port-b-pad = 4 },
]",
            "valves = []",
        )],
        expect: &["active.valves", "must list at least one valve"],
    },
    BadCase {
        what: "unknown key in a valve line",
        base: Base::Active,
        edits: &[("port-b-pad = 3 }", "port-b-pad = 3, colour = 1 }")],
        expect: &["`colour`", "unknown field", "`port-a-pad`"],
    },
    // --- Orifices.
    BadCase {
        what: "orifice position 1.2 (beyond the pad's trailing edge)",
        base: Base::Active,
        edits: &[("position = 0.5", "position = 1.2")],
        expect: &[
            "active.orifices[0].position",
            "must be in (0, 1) of the arc",
            "got 1.2",
        ],
    },
    BadCase {
        what: "orifice position 0 (on the leading edge)",
        base: Base::Active,
        edits: &[("position = 0.5", "position = 0.0")],
        expect: &["active.orifices[0].position", "got 0"],
    },
    BadCase {
        what: "orifice zbar 1.0 (on the bearing's end)",
        base: Base::Active,
        edits: &[("zbar = 0.0", "zbar = 1.0")],
        expect: &["active.orifices[0].zbar", "must be in (-1, 1)", "got 1"],
    },
    BadCase {
        what: "orifice zbar -1.0",
        base: Base::Active,
        edits: &[("zbar = 0.0", "zbar = -1.0")],
        expect: &["active.orifices[0].zbar", "got -1"],
    },
    BadCase {
        what: "a pad on the single orifice (which goes on every fed pad)",
        base: Base::Active,
        edits: &[("orifice = { position", "orifice = { pad = 1, position")],
        expect: &["active.orifice.pad", "orifices = [...]"],
    },
    BadCase {
        what: "a listed orifice beyond its pad (the key names its index)",
        base: Base::Active,
        edits: &[(
            ORIFICE,
            "orifices = [
    { pad = 1, diameter-m = 2.0e-3, length-m = 2.0e-2 },
    { pad = 2, position = 1.2, diameter-m = 2.0e-3, length-m = 2.0e-2 },
    { pad = 3, diameter-m = 2.0e-3, length-m = 2.0e-2 },
    { pad = 4, diameter-m = 2.0e-3, length-m = 2.0e-2 },
]",
        )],
        expect: &["active.orifices[1].position", "got 1.2"],
    },
    BadCase {
        what: "a listed orifice without its pad",
        base: Base::Active,
        edits: &[(
            ORIFICE,
            "orifices = [{ diameter-m = 2.0e-3, length-m = 2.0e-2 }]",
        )],
        expect: &["active.orifices[0].pad", "needs its pad"],
    },
    BadCase {
        what: "both orifice and orifices",
        base: Base::Active,
        edits: &[(
            ORIFICE,
            "orifice = { position = 0.5, zbar = 0.0, diameter-m = 2.0e-3, length-m = 2.0e-2 }\norifices = [{ pad = 1, diameter-m = 2.0e-3, length-m = 2.0e-2 }]",
        )],
        expect: &["active.orifices", "not both"],
    },
    BadCase {
        what: "no orifice",
        base: Base::Active,
        edits: &[(ORIFICE, "")],
        expect: &["active.orifice", "give orifice = { ... } or orifices = [...]"],
    },
    BadCase {
        what: "orifice as wide as half the bearing length",
        base: Base::Active,
        edits: &[("diameter-m = 2.0e-3", "diameter-m = 3.0e-2")],
        expect: &[
            "active.orifices[0].diameter-m",
            "must be well below the bearing length",
        ],
    },
    BadCase {
        what: "cells-across-orifice below 1",
        base: Base::Active,
        edits: &[("cells-across-orifice = 4.0", "cells-across-orifice = 0.5")],
        expect: &["active.cells-across-orifice", "must be in [1, 20]", "got 0.5"],
    },
    BadCase {
        what: "cells-across-orifice above 20",
        base: Base::Active,
        edits: &[("cells-across-orifice = 4.0", "cells-across-orifice = 30.0")],
        expect: &["active.cells-across-orifice", "must be in [1, 20]", "got 30"],
    },
    // --- The section as a whole.
    BadCase {
        // deny_unknown_fields: a TOML parse error; it names the key and lists the keys of
        // [active], by which the user can tell the section.
        what: "unknown key inside [active]",
        base: Base::Active,
        edits: &[("mode = \"active\"\n", "mode = \"active\"\ncolour = 1\n")],
        expect: &[
            "`colour`",
            "unknown field",
            "expected one of `mode`",
        ],
    },
    BadCase {
        what: "[active] on a plain bearing",
        base: Base::Active,
        edits: &[("type = \"tilting-pad\"", "type = \"plain\""), (PADS, "")],
        expect: &["active: active lubrication of a fixed-geometry bearing needs its lands", "bearing.grooves"],
    },
    BadCase {
        what: "[operating] missing (the valves and orifices need physical units)",
        base: Base::Active,
        edits: &[(OPERATING, "")],
        expect: &["operating", "active lubrication needs [operating]"],
    },
    // --- The active axes of [sweep].
    BadCase {
        what: "supply pressures that repeat",
        base: Base::Active,
        edits: &[(SUPPLY, "supply-pressure-pa = [2.0e6, 5.0e6, 2.0e6]")],
        expect: &["sweep.supply-pressure-pa", "values must not repeat"],
    },
    BadCase {
        what: "a negative supply pressure",
        base: Base::Active,
        edits: &[(SUPPLY, "supply-pressure-pa = [2.0e6, -5.0e6, 1.0e7]")],
        expect: &["sweep.supply-pressure-pa", "values must be positive"],
    },
    BadCase {
        what: "an empty supply-pressure axis",
        base: Base::Active,
        edits: &[(SUPPLY, "supply-pressure-pa = []")],
        expect: &["sweep.supply-pressure-pa", "must list at least one value"],
    },
    BadCase {
        what: "gains G_P that repeat",
        base: Base::Active,
        edits: &[(GAIN_P, "gain-p = [-2.0e4, 0.0, 0.0]")],
        expect: &["sweep.gain-p", "values must not repeat"],
    },
    BadCase {
        what: "gains G_D that repeat",
        base: Base::Active,
        edits: &[(GAIN_D, "gain-d = [0.0, 20.0, 20.0]")],
        expect: &["sweep.gain-d", "values must not repeat"],
    },
    BadCase {
        what: "a NaN gain",
        base: Base::Active,
        edits: &[(GAIN_P, "gain-p = [0.0, nan]")],
        expect: &["sweep.gain-p", "values must be finite"],
    },
    BadCase {
        what: "sweep.gain-p on a tilting-pad bearing without [active]",
        base: Base::Tilting,
        edits: &[(
            TILTING_FREQUENCIES,
            "frequency-ratio = [0.5, 1.0, 1.5, 2.0]\ngain-p = [0.0, 1.0e4]",
        )],
        expect: &["sweep.gain-p", "only with an [active] section"],
    },
    BadCase {
        what: "sweep.gain-d on a tilting-pad bearing without [active]",
        base: Base::Tilting,
        edits: &[(
            TILTING_FREQUENCIES,
            "frequency-ratio = [0.5, 1.0, 1.5, 2.0]\ngain-d = [0.0]",
        )],
        expect: &["sweep.gain-d", "only with an [active] section"],
    },
    BadCase {
        what: "sweep.supply-pressure-pa on a tilting-pad bearing without [active]",
        base: Base::Tilting,
        edits: &[(
            TILTING_FREQUENCIES,
            "frequency-ratio = [0.5, 1.0, 1.5, 2.0]\nsupply-pressure-pa = [1.0e6]",
        )],
        expect: &["sweep.supply-pressure-pa", "only with an [active] section"],
    },
];

/// The text of `base` with `edits` applied in order; panics naming the case when an edit
/// does not apply, so that a change of the bundled configs cannot turn a case into a no-op.
fn edited(what: &str, base: Base, edits: &[(&str, &str)]) -> String {
    let mut text = base.text();
    for (from, to) in edits {
        assert!(
            text.contains(from),
            "{what}: {from:?} is not in {base:?}'s config (after the earlier edits)"
        );
        let next = text.replacen(from, to, 1);
        assert_ne!(next, text, "{what}: the edit {from:?} changed nothing");
        text = next;
    }
    text
}

/// Name of the bad config file; the error message must name it.
const BAD_FILE: &str = "bad.toml";

/// Content of a pre-existing table that a refused run must leave as it was.
const SENTINEL: &str = "previous table, must survive a refused run\n";

/// Run a sweep of `config_text` that must be refused: exit 2, stderr starting with
/// `error:` and containing the file name and every text of `expect`, nothing claimed
/// written; an empty output directory stays empty (no .h5, no .csv, no temporary file), and
/// a directory holding tables of the same name keeps them byte for byte.
fn assert_refused(config_text: &str, expect: &[&str], what: &str) {
    let tmp = tempfile::tempdir().unwrap();
    let config = tmp.path().join(BAD_FILE);
    fs::write(&config, config_text).unwrap();
    let name = config_rhs(config_text, "name")
        .trim_matches('"')
        .to_string();

    let empty = tmp.path().join("out-empty");
    let previous = tmp.path().join("out-previous");
    fs::create_dir_all(&empty).unwrap();
    fs::create_dir_all(&previous).unwrap();
    let old: BTreeSet<String> = [format!("{name}.csv"), format!("{name}.h5")].into();
    for f in &old {
        fs::write(previous.join(f), SENTINEL).unwrap();
    }

    for out in [&empty, &previous] {
        let r = sweep(&config, out);
        r.expect_code(EXIT_BAD_INPUT);
        assert!(
            r.stderr.starts_with("error:"),
            "{what}: stderr does not start with `error:`:\n{}",
            r.stderr
        );
        for text in expect.iter().chain(&[BAD_FILE]) {
            assert!(
                r.stderr.contains(text),
                "{what}: stderr does not mention {text:?}:\n{}",
                r.stderr
            );
        }
        assert!(
            !r.stdout.contains("wrote"),
            "{what}: stdout claims files were written:\n{}",
            r.stdout
        );
    }
    let written = file_names(&empty);
    assert!(
        written.is_empty(),
        "{what}: files written into an empty output directory: {written:?}"
    );
    assert_eq!(
        file_names(&previous),
        old,
        "{what}: output directory changed"
    );
    for f in &old {
        assert_eq!(
            fs::read_to_string(previous.join(f)).unwrap(),
            SENTINEL,
            "{what}: {f} was overwritten"
        );
    }
}

#[test]
fn base_configs_of_the_bad_cases_are_valid_and_every_edit_applies() {
    // Otherwise a bad case could be refused for another reason than its edit, or (after a
    // change of the bundled configs) not be the case it claims to be.
    for base in [Base::Active, Base::Tilting] {
        let tmp = tempfile::tempdir().unwrap();
        let config = tmp.path().join("base.toml");
        fs::write(&config, base.text()).unwrap();
        let out = tmp.path().join("out");
        let r = sweep(&config, &out);
        r.expect_code(0);
        assert!(r.stdout.contains(", 0 failed"), "{base:?}:\n{}", r.stdout);
        written_table(&out);
    }
    for case in BAD_CASES {
        edited(case.what, case.base, case.edits);
    }
}

#[test]
fn hybrid_mode_with_zero_gains_is_accepted() {
    // The control case of "non-zero gains with mode = hybrid": the refusal is about the
    // gains, not the mode. Hybrid injection (static, from the spool's leakage) with the
    // gain axes at zero sweeps, and no row can be saturated (no gain).
    let text = edited(
        "hybrid, zero gains",
        Base::Active,
        &[
            ("mode = \"active\"", "mode = \"hybrid\""),
            (GAIN_P, "gain-p = [0.0]"),
            (GAIN_D, "gain-d = [0.0]"),
        ],
    );
    let tmp = tempfile::tempdir().unwrap();
    let config = tmp.path().join("hybrid.toml");
    fs::write(&config, text).unwrap();
    let out = tmp.path().join("out");
    let r = sweep(&config, &out);
    r.expect_code(0);
    assert!(r.stdout.contains(", 0 failed"), "{}", r.stdout);
    let (csv, _) = written_table(&out);
    let csv = Csv::read(&csv);
    assert!(!csv.rows.is_empty());
    for i in 0..csv.rows.len() {
        assert_eq!(csv.status(i), "ok", "row {i}");
    }
}

#[test]
fn bad_active_config_values_exit_2_naming_key_and_rule_and_write_nothing() {
    for case in BAD_CASES {
        let text = edited(case.what, case.base, case.edits);
        assert_refused(&text, case.expect, case.what);
    }
}

// ---------------------------------------------------------------------------------------
// The example's table: status, the linear range, and the affine law in the gains.
// ---------------------------------------------------------------------------------------

/// Bits of an f64, to key rows by their axis values (which the CSV prints exactly).
fn bits(xs: &[f64]) -> Vec<u64> {
    xs.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn example_sweeps_and_rows_are_saturated_exactly_beyond_the_linear_range() {
    // Thesis eq. (4.1.1): a row is valid as long as the requested complex gain
    // G(j w) = G_P + j w G_D demands at most U_max at a vibration amplitude of 0.3 C,
    // |G| <= 0.25 V / (0.3 C); beyond, the valve saturates and the row says so. The check
    // recomputes |G| from the row's axis values and the config's speed and clearance.
    let tmp = tempfile::tempdir().unwrap();
    let (cfg, csv, _) = sweep_example(tmp.path());

    // The table covers exactly the config's grid.
    let n: usize = cfg.axes.iter().map(|(_, v)| v.len()).product();
    assert_eq!(csv.rows.len(), n, "rows of the table");
    for (name, want) in &cfg.axes {
        let have: BTreeSet<u64> = (0..n).map(|i| csv.value(i, name).to_bits()).collect();
        let want: BTreeSet<u64> = bits(want).into_iter().collect();
        assert_eq!(have, want, "values of axis {name}");
    }

    let limit = cfg.max_gain_v_per_m;
    let (mut saturated, mut ok) = (0, 0);
    for i in 0..n {
        let status = csv.status(i);
        assert!(
            status == "ok" || status == "saturated",
            "row {i}: status {status:?}"
        );
        let g = cfg.requested_gain(
            csv.value(i, "gain_p"),
            csv.value(i, "gain_d"),
            csv.value(i, "freq_ratio"),
        );
        if (g - limit).abs() <= BOUNDARY_RTOL * limit {
            continue;
        }
        let beyond = g > limit;
        assert_eq!(
            status == "saturated",
            beyond,
            "row {i}: status {status:?} but |G| = {g} V/m against the limit {limit} V/m \
             (gain_p {}, gain_d {}, freq_ratio {})",
            csv.value(i, "gain_p"),
            csv.value(i, "gain_d"),
            csv.value(i, "freq_ratio"),
        );
        if beyond {
            saturated += 1;
        } else {
            ok += 1;
        }
        // Either way the row holds numbers.
        for q in DIAGONAL {
            assert!(csv.value(i, q).is_finite(), "row {i}: {q} not finite");
        }
    }
    // Both kinds occur, so neither direction of the check is vacuous.
    assert!(
        saturated > 0 && ok > 0,
        "{saturated} saturated, {ok} ok rows"
    );
}

/// Rows grouped by (sommerfeld, supply_pressure, freq_ratio) bits.
fn by_point(csv: &Csv) -> BTreeMap<Vec<u64>, Vec<usize>> {
    let mut groups: BTreeMap<Vec<u64>, Vec<usize>> = BTreeMap::new();
    for i in 0..csv.rows.len() {
        let key = bits(&[
            csv.value(i, "sommerfeld"),
            csv.value(i, "supply_pressure"),
            csv.value(i, "freq_ratio"),
        ]);
        groups.entry(key).or_default().push(i);
    }
    groups
}

#[test]
fn coefficients_are_affine_in_the_proportional_gain_inside_the_linear_range() {
    // In region I the reduced impedance is Z_0(w) + G(j w) R(w), so at a fixed point,
    // frequency and G_D every coefficient is affine in G_P. For each run of three
    // unsaturated G_P values x0 < x1 < x2 the middle value must lie on the chord through the
    // outer two (the second divided difference times (x1 - x0)(x2 - x1)), to 1e-9 of the
    // values' size.
    let tmp = tempfile::tempdir().unwrap();
    let (_, csv, _) = sweep_example(tmp.path());
    let mut triples = 0;
    let mut largest_change: f64 = 0.0;
    for rows in by_point(&csv).values() {
        let mut by_gd: BTreeMap<u64, Vec<usize>> = BTreeMap::new();
        for &i in rows {
            if csv.status(i) == "ok" {
                by_gd
                    .entry(csv.value(i, "gain_d").to_bits())
                    .or_default()
                    .push(i);
            }
        }
        for line in by_gd.values_mut() {
            line.sort_by(|&a, &b| csv.value(a, "gain_p").total_cmp(&csv.value(b, "gain_p")));
            for w in line.windows(3) {
                triples += 1;
                let x: Vec<f64> = w.iter().map(|&i| csv.value(i, "gain_p")).collect();
                for q in DIAGONAL {
                    let f: Vec<f64> = w.iter().map(|&i| csv.value(i, q)).collect();
                    let chord = f[0] + (f[2] - f[0]) * (x[1] - x[0]) / (x[2] - x[0]);
                    let scale = f.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
                    assert!(
                        (f[1] - chord).abs() <= AFFINE_RTOL * scale,
                        "{q} not affine in gain_p at rows {w:?} (gain_p {x:?}): {f:?}, \
                         chord gives {chord} at the middle"
                    );
                    if q == "kxx" {
                        largest_change = largest_change.max((f[2] - f[0]).abs() / scale);
                    }
                }
            }
        }
    }
    assert!(
        triples > 0,
        "no three unsaturated gain_p values at any point"
    );
    // The gain moves kxx, so the affine check is not that of a constant.
    assert!(
        largest_change > 1e-3,
        "kxx hardly depends on gain_p: largest relative change {largest_change}"
    );
}

#[test]
fn saturated_rows_hold_the_gain_at_the_limit_of_the_linear_range() {
    // Beyond region I the valve's voltage stays at its limit: the effective gain is the
    // requested one scaled to |G_eff| = U_max / A, same phase. The coefficients are affine
    // in (G_P, G_D) jointly, c = a + b G_P + d G_D, so a saturated row must equal that law,
    // fitted on unsaturated rows of its point and frequency, at s G_P, s G_D with
    // s = limit / |G|. This shows the saturation is applied, not only flagged.
    let tmp = tempfile::tempdir().unwrap();
    let (cfg, csv, _) = sweep_example(tmp.path());
    let limit = cfg.max_gain_v_per_m;
    let mut checked = 0;
    for rows in by_point(&csv).values() {
        let at = |gp: f64, gd: f64| {
            rows.iter()
                .copied()
                .find(|&i| csv.value(i, "gain_p") == gp && csv.value(i, "gain_d") == gd)
        };
        let unsaturated = |i: usize| csv.status(i) == "ok";
        // The law's three points: (0, 0), (G_P, 0) and (0, G_D), unsaturated, non-zero.
        let Some(origin) = at(0.0, 0.0) else { continue };
        let p_point = rows.iter().copied().find(|&i| {
            unsaturated(i) && csv.value(i, "gain_d") == 0.0 && csv.value(i, "gain_p") != 0.0
        });
        let d_point = rows.iter().copied().find(|&i| {
            unsaturated(i) && csv.value(i, "gain_p") == 0.0 && csv.value(i, "gain_d") != 0.0
        });
        let Some(p_point) = p_point else { continue };
        for &i in rows {
            if unsaturated(i) {
                continue;
            }
            let (gp, gd) = (csv.value(i, "gain_p"), csv.value(i, "gain_d"));
            // Without an unsaturated G_D point the G_D slope is unknown: only pure P rows.
            if gd != 0.0 && d_point.is_none() {
                continue;
            }
            let s = limit / cfg.requested_gain(gp, gd, csv.value(i, "freq_ratio"));
            for q in DIAGONAL {
                let a = csv.value(origin, q);
                let b = (csv.value(p_point, q) - a) / csv.value(p_point, "gain_p");
                let d = match d_point {
                    Some(j) => (csv.value(j, q) - a) / csv.value(j, "gain_d"),
                    None => 0.0,
                };
                let want = a + b * s * gp + d * s * gd;
                let have = csv.value(i, q);
                let scale = a.abs().max(have.abs());
                assert!(
                    (have - want).abs() <= AFFINE_RTOL * scale,
                    "saturated row {i} (gain_p {gp}, gain_d {gd}): {q} = {have}, the law at \
                     the limit gives {want}"
                );
            }
            checked += 1;
        }
    }
    assert!(checked > 0, "no saturated row could be checked");
}

// ---------------------------------------------------------------------------------------
// Reading the active table: info and interp.
// ---------------------------------------------------------------------------------------

/// The axis lines of `info`'s "axes" block: (name, number of values, whole line).
fn info_axes(stdout: &str) -> Vec<(String, usize, String)> {
    stdout
        .lines()
        .skip_while(|l| !l.starts_with("axes ("))
        .skip(1)
        .take_while(|l| !l.trim().is_empty())
        // Axis lines are indented by two spaces; their descriptions further.
        .filter(|l| l.starts_with("  ") && !l.starts_with("   "))
        .map(|l| {
            let mut w = l.split_whitespace();
            let name = w.next().unwrap().to_string();
            let count = w.next().and_then(|c| c.parse().ok()).unwrap_or_else(|| {
                panic!("axis line without a count: {l:?}");
            });
            (name, count, l.to_string())
        })
        .collect()
}

#[test]
fn info_lists_the_active_axes_of_the_table() {
    let tmp = tempfile::tempdir().unwrap();
    let (cfg, _, h5) = sweep_example(tmp.path());
    let r = run([OsStr::new("info"), h5.as_os_str()]);
    r.expect_code(0);
    let axes = info_axes(&r.stdout);
    let names: Vec<&str> = axes.iter().map(|(n, _, _)| n.as_str()).collect();
    // The point axis first, the frequency last, the active axes between (the CSV's order).
    assert_eq!(
        names,
        [
            "sommerfeld",
            "supply_pressure",
            "gain_p",
            "gain_d",
            "freq_ratio"
        ],
        "axes of `info`:\n{}",
        r.stdout
    );
    for ((name, count, line), (cfg_name, values)) in axes.iter().zip(&cfg.axes) {
        assert_eq!(name, cfg_name);
        assert_eq!(*count, values.len(), "{name}: {line:?}");
    }
    for (name, unit) in [
        ("supply_pressure", "unit Pa"),
        ("gain_p", "unit V/m"),
        ("gain_d", "unit V s/m"),
    ] {
        let line = &axes.iter().find(|(n, _, _)| n == name).unwrap().2;
        assert!(line.contains(unit), "{name}: no {unit:?} in {line:?}");
    }
}

/// One interior coordinate of the example's grid: the point and its two neighbours.
struct Coordinate {
    axis: &'static str,
    at: f64,
    lower: f64,
    upper: f64,
}

impl Coordinate {
    /// Weight of the upper neighbour: linear in the value, along sommerfeld in ln S (as
    /// `interp` prints its method).
    fn weight(&self) -> f64 {
        if self.axis == "sommerfeld" {
            (self.at / self.lower).ln() / (self.upper / self.lower).ln()
        } else {
            (self.at - self.lower) / (self.upper - self.lower)
        }
    }
}

/// `interp TABLE --at AXIS=VALUE ...` for the coordinates of `point`, but `skip`.
fn interp_args(table: &Path, point: &[Coordinate], skip: Option<&str>) -> Vec<String> {
    let mut args = vec!["interp".to_string(), table.to_string_lossy().into_owned()];
    for c in point.iter().filter(|c| Some(c.axis) != skip) {
        args.extend(["--at".to_string(), format!("{}={}", c.axis, c.at)]);
    }
    args
}

#[test]
fn interp_reads_the_active_table_at_an_interior_point() {
    let tmp = tempfile::tempdir().unwrap();
    let (cfg, csv, h5) = sweep_example(tmp.path());
    // Between table nodes on every axis, and with every neighbouring node inside the linear
    // range, where multilinear interpolation of the nodes is what `interp` must give.
    let point = [
        Coordinate {
            axis: "sommerfeld",
            at: 0.8,
            lower: 0.5,
            upper: 1.0,
        },
        Coordinate {
            axis: "supply_pressure",
            at: 4e6,
            lower: 2e6,
            upper: 5e6,
        },
        Coordinate {
            axis: "gain_p",
            at: 5e3,
            lower: 0.0,
            upper: 7.5e3,
        },
        Coordinate {
            axis: "gain_d",
            at: 10.0,
            lower: 0.0,
            upper: 20.0,
        },
        Coordinate {
            axis: "freq_ratio",
            at: 1.5,
            lower: 1.0,
            upper: 2.0,
        },
    ];
    for (c, (name, values)) in point.iter().zip(&cfg.axes) {
        assert_eq!(c.axis, *name);
        assert!(
            values.contains(&c.lower)
                && values.contains(&c.upper)
                && c.lower < c.at
                && c.at < c.upper,
            "{name}: {} is not between neighbouring nodes {} and {} of {values:?}",
            c.at,
            c.lower,
            c.upper
        );
    }

    // kxx at the nodes, keyed by the five axis values.
    let mut kxx: BTreeMap<Vec<u64>, (f64, String)> = BTreeMap::new();
    for i in 0..csv.rows.len() {
        let key: Vec<f64> = point.iter().map(|c| csv.value(i, c.axis)).collect();
        kxx.insert(bits(&key), (csv.value(i, "kxx"), csv.status(i).to_string()));
    }
    // Multilinear interpolation over the 32 neighbouring nodes.
    let mut want = 0.0;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for corner in 0..(1 << point.len()) {
        let mut key = Vec::new();
        let mut weight = 1.0;
        for (k, c) in point.iter().enumerate() {
            let upper = corner & (1 << k) != 0;
            key.push(if upper { c.upper } else { c.lower });
            weight *= if upper { c.weight() } else { 1.0 - c.weight() };
        }
        let (v, status) = &kxx[&bits(&key)];
        assert_eq!(status, "ok", "neighbouring node {key:?} is {status}");
        want += weight * v;
        lo = lo.min(*v);
        hi = hi.max(*v);
    }

    let args = interp_args(&h5, &point, None);
    // Text output: exit 0 and a finite kxx.
    let text = run(&args);
    text.expect_code(0);
    let line = text
        .stdout
        .lines()
        .find(|l| l.split_whitespace().next() == Some("kxx"))
        .unwrap_or_else(|| panic!("no kxx line:\n{}", text.stdout));
    let kxx_text = number(line.split_whitespace().nth(1).unwrap(), "kxx (text)");
    assert!(kxx_text.is_finite(), "kxx {kxx_text}:\n{}", text.stdout);

    // JSON output: the full-precision value, which must be the interpolation of the nodes.
    let mut json_args = args.clone();
    json_args.extend(["--format".to_string(), "json".to_string()]);
    let json = run(&json_args);
    json.expect_code(0);
    let v: serde_json::Value = serde_json::from_str(&json.stdout)
        .unwrap_or_else(|e| panic!("interp --format json: {e}\n{}", json.stdout));
    let have = v["dimensionless"]["kxx"]["value"]
        .as_f64()
        .unwrap_or_else(|| panic!("no finite kxx in\n{}", json.stdout));
    assert!(have.is_finite());
    assert!(
        lo <= have && have <= hi,
        "kxx {have} outside the neighbouring nodes' range [{lo}, {hi}]"
    );
    assert!(
        (have - want).abs() <= 1e-9 * want.abs(),
        "kxx {have}, multilinear interpolation of the nodes gives {want}"
    );
    assert!(
        (kxx_text - have).abs() <= 1e-6 * have.abs(),
        "text kxx {kxx_text} vs JSON {have}"
    );

    // The gain is a real axis of the table: leaving it out is an error that names it.
    let without = interp_args(&h5, &point, Some("gain_p"));
    let r = run(&without);
    r.expect_code(EXIT_BAD_INPUT);
    r.expect_stderr(&["\"gain_p\"", "gain_p=VALUE"]);
}

// ---------------------------------------------------------------------------------------
// Accepted although they should be refused (product not changed; reported).
// ---------------------------------------------------------------------------------------

#[test]
fn zero_frequency_ratio_with_active_lubrication_is_evaluated() {
    // As for passive pads, frequency ratio 0 is the limit w -> 0 (damping Im Z / w at
    // w = 1e-6): the sweep succeeds and no row fails.
    let text = edited(
        "frequency ratio 0",
        Base::Active,
        &[(
            "frequency-ratio = [0.5, 1.0, 2.0, 4.0]",
            "frequency-ratio = [0.0, 1.0]",
        )],
    );
    let tmp = tempfile::tempdir().unwrap();
    let config = tmp.path().join("zero.toml");
    fs::write(&config, text).unwrap();
    let out = tmp.path().join("out");
    run([
        OsStr::new("sweep"),
        config.as_os_str(),
        OsStr::new("-o"),
        out.as_os_str(),
        OsStr::new("--no-progress"),
    ])
    .expect_code(0);
    let csv = fs::read_to_string(out.join("active_tpjb_4pad_lbp.csv")).unwrap();
    for line in csv.lines().skip(1) {
        let status = line.rsplit(',').next().unwrap();
        assert!(status == "ok" || status == "saturated", "{line}");
    }
}

#[test]
fn orifice_reaching_past_the_pad_is_refused() {
    // Half the orifice (radius 1 mm) lies beyond the bearing's end at z = 24.75 mm of
    // 25 mm, or beyond the pad's leading edge 0.35 mm from its centre.
    for (what, edit, key) in [
        (
            "orifice past the bearing end",
            ("zbar = 0.0", "zbar = 0.99"),
            "active.orifices[0].zbar",
        ),
        (
            "orifice past the leading edge",
            ("position = 0.5", "position = 0.005"),
            "active.orifices[0].position",
        ),
    ] {
        let text = edited(what, Base::Active, &[edit]);
        assert_refused(&text, &[key], what);
    }
}

/// Fixed geometry: `[active]` on a four-lobe bearing (grooves between the lobes) solves its
/// lands as locked pads; the table equals that of the tilting-pad config with the same pads
/// and `lock-tilt = true` (the same films), value for value.
#[test]
fn active_lobed_bearing_equals_the_locked_pad_bearing() {
    let example = fs::read_to_string(repo_root().join(ACTIVE_EXAMPLE)).unwrap();
    let tail = &example[example.find("[operating]").unwrap()..];
    let tail = tail
        .replace("sommerfeld = [2.0, 1.0, 0.5]", "sommerfeld = [1.0]")
        .replace(
            "supply-pressure-pa = [2.0e6, 5.0e6, 1.0e7]",
            "supply-pressure-pa = [5.0e6]",
        )
        .replace(
            "grid = { circumferential = 30, axial = 30 }",
            "grid = { circumferential = 16, axial = 9 }",
        );
    let lobed = format!(
        "[bearing]\ntype = \"lobed\"\nlength-to-diameter = 0.5\ngrooves = {{ count = 4, width-deg = 10.0, first-center-deg = 0.0 }}\nlobes = {{ preload = 0.25, offset = 0.5 }}\n\n{tail}"
    );
    let locked = format!(
        "[bearing]\ntype = \"tilting-pad\"\nlength-to-diameter = 0.5\npads = {{ count = 4, arc-deg = 80.0, offset = 0.5, preload = 0.25, first-pivot-deg = 45.0 }}\nlock-tilt = true\n\n{tail}"
    );
    let tmp = tempfile::tempdir().unwrap();
    let mut tables = Vec::new();
    for (name, text) in [("lobed", &lobed), ("locked", &locked)] {
        let config = tmp.path().join(format!("{name}.toml"));
        fs::write(&config, text).unwrap();
        let out = tmp.path().join(name);
        run([
            OsStr::new("sweep"),
            config.as_os_str(),
            OsStr::new("-o"),
            out.as_os_str(),
            OsStr::new("--no-progress"),
        ])
        .expect_code(0);
        tables.push(fs::read_to_string(out.join("active_tpjb_4pad_lbp.csv")).unwrap());
    }
    assert!(tables[0].lines().count() > 10);
    assert_eq!(tables[0], tables[1], "lobed and locked-pad tables differ");
}

/// Named gain sets (one gain per valve) in place of the gain_p x gain_d axes: a set with the
/// same gains on both valves reproduces the common-gain table's row; a set that drives only
/// the 45-degree valve stiffens the bearing along 45 degrees, which shows as kxy = kyx
/// growing with kxx (for both valves the cross terms cancel).
#[test]
fn named_gain_sets_give_per_valve_gains() {
    let example = fs::read_to_string(repo_root().join(ACTIVE_EXAMPLE)).unwrap();
    let common = example
        .replace("sommerfeld = [2.0, 1.0, 0.5]", "sommerfeld = [1.0]")
        .replace(
            "supply-pressure-pa = [2.0e6, 5.0e6, 1.0e7]",
            "supply-pressure-pa = [5.0e6]",
        )
        .replace(
            "grid = { circumferential = 30, axial = 30 }",
            "grid = { circumferential = 16, axial = 9 }",
        )
        .replace(
            "frequency-ratio = [0.5, 1.0, 2.0, 4.0]",
            "frequency-ratio = [1.0]",
        );
    let sets = common
        .replace("gain-p = [-3.0e4, -1.5e4, -7.5e3, 0.0, 7.5e3, 1.5e4, 3.0e4]\n", "")
        .replace(
            "gain-d = [0.0, 20.0]",
            "gain-sets = [\n  { name = \"off\", gain-p = [0.0, 0.0] },\n  { name = \"both\", gain-p = [7.5e3, 7.5e3], gain-d = [20.0, 20.0] },\n  { name = \"valve1\", gain-p = [1.0e4, 0.0] },\n]",
        );
    assert_ne!(sets, common);
    let tmp = tempfile::tempdir().unwrap();
    let mut csvs = Vec::new();
    for (name, text) in [("common", &common), ("sets", &sets)] {
        let config = tmp.path().join(format!("{name}.toml"));
        fs::write(&config, text).unwrap();
        let out = tmp.path().join(name);
        run([
            OsStr::new("sweep"),
            config.as_os_str(),
            OsStr::new("-o"),
            out.as_os_str(),
            OsStr::new("--no-progress"),
        ])
        .expect_code(0);
        csvs.push(fs::read_to_string(out.join("active_tpjb_4pad_lbp.csv")).unwrap());
    }
    let rows = |text: &str| -> Vec<BTreeMap<String, String>> {
        let mut lines = text.lines();
        let header: Vec<String> = lines
            .next()
            .unwrap()
            .split(',')
            .map(str::to_string)
            .collect();
        lines
            .map(|l| {
                header
                    .iter()
                    .cloned()
                    .zip(l.split(',').map(str::to_string))
                    .collect()
            })
            .collect()
    };
    let (common, sets) = (rows(&csvs[0]), rows(&csvs[1]));
    assert_eq!(sets.len(), 3);
    assert!(sets[0].contains_key("gain_set") && !sets[0].contains_key("gain_p"));
    let find = |gp: &str, gd: &str| {
        common
            .iter()
            .find(|r| r["gain_p"] == gp && r["gain_d"] == gd)
            .unwrap()
            .clone()
    };
    let num = |r: &BTreeMap<String, String>, k: &str| r[k].parse::<f64>().unwrap();
    for (set, gp, gd) in [(0, "0.0", "0.0"), (1, "7500.0", "20.0")] {
        let c = find(gp, gd);
        for k in ["kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"] {
            assert_eq!(sets[set][k], c[k], "set {set} {k}");
        }
    }
    let (off, one) = (&sets[0], &sets[2]);
    let dkxx = num(one, "kxx") - num(off, "kxx");
    let dkxy = num(one, "kxy") - num(off, "kxy");
    let dkyx = num(one, "kyx") - num(off, "kyx");
    assert!(dkxx > 0.0, "kxx {dkxx}");
    assert!(
        dkxy > 0.5 * dkxx && dkyx > 0.5 * dkxx,
        "dkxx {dkxx}, dkxy {dkxy}, dkyx {dkyx}"
    );
    let both = &sets[1];
    assert!((num(both, "kxy") - num(off, "kxy")).abs() < 0.05 * dkxx);
}
