//! The bad variants of the bundled configs (one change each) that `bad_input` runs, and
//! the edit that makes each.

use super::*;

/// Which bundled config a bad case starts from.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Base {
    /// configs/active_tpjb_4pad_lbp.toml
    Active,
    /// configs/tpjb_4pad_lbp.toml
    Tilting,
}

impl Base {
    pub(crate) fn text(self) -> String {
        bundled(match self {
            Base::Active => ACTIVE_EXAMPLE,
            Base::Tilting => TILTING_EXAMPLE,
        })
    }
}

/// One way to break a bundled config.
pub(crate) struct BadCase {
    pub(crate) what: &'static str,
    pub(crate) base: Base,
    /// (from, to), applied in order: the first occurrence of `from` is replaced by `to`.
    /// Mostly one edit; a few cases need two to change one thing (e.g. a plain bearing has
    /// no pads to keep).
    pub(crate) edits: &'static [(&'static str, &'static str)],
    /// Texts that stderr must contain: the key and a stable fragment of its rule.
    pub(crate) expect: &'static [&'static str],
}

// Lines of the example that the cases edit.
const ORIFICE: &str =
    "orifice = { position = 0.5, zbar = 0.0, diameter-m = 2.0e-3, length-m = 2.0e-2 }";
const LEAKAGE: &str = ", leakage-m3-per-s-per-pa = 1.0e-12";
const SUPPLY: &str = "supply-pressure-pa = [2.0e6, 5.0e6, 1.0e7]";
pub(crate) const GAIN_P: &str = "gain-p = [-3.0e4, -1.5e4, -7.5e3, 0.0, 7.5e3, 1.5e4, 3.0e4]";
pub(crate) const GAIN_D: &str = "gain-d = [0.0, 20.0]";
const OPERATING: &str = "[operating]
diameter-m = 0.1
clearance-m = 5.556e-5
viscosity-pa-s = 0.03
speed-rpm = 2400.0
";
const PADS: &str = "pads = { count = 4, arc-deg = 80.0, offset = 0.5, preload = 0.25, load = \"between-pads\" }\npivot = { type = \"rigid\" }\n";
const TILTING_FREQUENCIES: &str = "frequency-ratio = [0.5, 1.0, 1.5, 2.0]";

pub(crate) const BAD_CASES: &[BadCase] = &[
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
pub(crate) fn edited(what: &str, base: Base, edits: &[(&str, &str)]) -> String {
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
