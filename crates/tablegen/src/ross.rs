//! A physical bearing read from a dimensionless table, and its export to ROSS.
//!
//! [`PhysicalBearing`] holds the bearing's size, oil and load (SI) and turns the tables'
//! dimensionless groups (DESIGN.md) into physical values at a speed:
//!
//! - Sommerfeld number `S = mu N L D (R/C)^2 / W`, `N` in rev/s, `R = D/2`;
//! - stiffness `k = K W / C` (N/m), damping `b = B W / (C Omega)` (N s/m),
//!   `Omega = 2 pi N` (rad/s).
//!
//! [`ross_bearing`] evaluates a table at the Sommerfeld number of each speed (fixed load)
//! and, where the table has several `freq_ratio` values, at each excitation frequency, and
//! gives the coefficients in ROSS's frame ([`to_ross_frame`]);
//! [`RossBearing::to_toml`] writes them in the layout that ROSS's
//! `BearingElement.load()` reads (ROSS 3.1: the keys that `BearingElement.save()` writes).
//!
//! ```
//! use std::path::Path;
//! use tablegen::interp::GridTable;
//! use tablegen::ross::{ross_bearing, ExportOptions, PhysicalBearing};
//!
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tables/golden/lund_thomsen_ld05.h5");
//! let table = GridTable::open(Path::new(path)).unwrap();
//! let bearing = PhysicalBearing::new(0.1, 0.05, 1e-4, 0.03, 2000.0).unwrap();
//! let export = ross_bearing(&table, &bearing, &[3000.0, 6000.0], &ExportOptions::default()).unwrap();
//! let text = export.to_toml("example");
//! assert!(text.contains("[BearingElement_bearing]"));
//! ```

use crate::interp::{GridTable, InterpError, Location, Options, SOMMERFELD};
use crate::table::Table;
use std::f64::consts::PI;

/// Name of the frequency-ratio axis.
pub const FREQ_RATIO: &str = "freq_ratio";

/// The coefficient names, in the table's order: `[[kxx, kxy], [kyx, kyy]]`.
pub const STIFFNESS: [[&str; 2]; 2] = [["kxx", "kxy"], ["kyx", "kyy"]];
/// The damping names: `[[cxx, cxy], [cyx, cyy]]`.
pub const DAMPING: [[&str; 2]; 2] = [["cxx", "cxy"], ["cyx", "cyy"]];

/// Everything that can go wrong while converting or exporting a bearing.
#[derive(Debug, thiserror::Error)]
pub enum RossError {
    #[error(transparent)]
    Interp(#[from] InterpError),
    #[error("{name} must be positive and finite, got {value}")]
    BadInput { name: String, value: f64 },
    #[error("the bearing has L/D = {bearing} but the table is for L/D = {table}")]
    LengthToDiameter { bearing: f64, table: f64 },
    #[error("{0}")]
    BadSpeeds(String),
    /// A speed whose Sommerfeld number is outside the table (extrapolation off); `hint`
    /// (empty or starting with "; ") names the units when the bearing's values look like
    /// the wrong ones ([`units_hint`]).
    #[error(
        "speed {rpm} rpm gives S = {sommerfeld:.6}, outside the table's Sommerfeld range \
         [{min}, {max}], which is {rpm_min:.1} to {rpm_max:.1} rpm for this bearing \
         (extrapolation is off){hint}"
    )]
    SpeedOutside {
        rpm: f64,
        sommerfeld: f64,
        min: f64,
        max: f64,
        rpm_min: f64,
        rpm_max: f64,
        hint: String,
    },
    /// A physical value that differs from the one the table records it holds for
    /// ([`PhysicalBearing::check_recorded`]).
    #[error("the table holds for {held} only (root attribute {attribute}); {option} asks for {given}{why}")]
    Recorded {
        /// The recorded value with its unit, e.g. `2400 rpm`, `D = 0.1 m`.
        held: String,
        attribute: String,
        option: String,
        given: f64,
        why: String,
    },
    /// An excitation frequency whose ratio to a speed is outside the table.
    #[error(
        "frequency {frequency_rad_s} rad/s at speed {rpm} rpm is the frequency ratio {ratio}, \
         outside the table's freq_ratio values [{min}, {max}] (extrapolation is off){hint}"
    )]
    FrequencyOutside {
        frequency_rad_s: f64,
        rpm: f64,
        ratio: f64,
        min: f64,
        max: f64,
        hint: String,
    },
    /// A coefficient is NaN or infinite (a failed point of the table next to the speed).
    #[error("{quantity} is {value} at speed {rpm} rpm (S = {sommerfeld:.6}){why}")]
    NotFinite {
        quantity: String,
        value: f64,
        rpm: f64,
        sommerfeld: f64,
        why: String,
    },
    #[error("tag {0:?}: use letters, digits, '_' and '-' only")]
    BadTag(String),
    /// A file that [`RossBearing::from_toml`] cannot read.
    #[error("not a ROSS bearing file: {0}")]
    BadToml(String),
}

/// Root attribute: the running speed (rpm) a table's coefficients hold for (active
/// lubrication, pad mass, flexible or chamber pivots: parts that act in physical units).
pub const SPEED_ATTRIBUTE: &str = crate::sweep::ACTIVE_SPEED_ATTRIBUTE;

/// Root attributes of the physical bearing a table was computed for (when its config's
/// `[operating]` gives one), with the option that sets each, its symbol and unit.
pub const RECORDED_BEARING: [(&str, &str, &str, &str); 4] = [
    ("diameter_m", "--diameter-m", "D", "m"),
    ("length_m", "--length-m", "L", "m"),
    ("clearance_m", "--clearance-m", "C", "m"),
    ("viscosity_pa_s", "--viscosity-pa-s", "mu", "Pa s"),
];

/// Relative difference beyond which a value differs from a recorded one.
pub const RECORDED_RTOL: f64 = 1e-9;

/// "; check the units: ..." when a speed's Sommerfeld number `s` is absurdly far outside
/// the table's range `[min, max]` (a factor of 1000) or the bearing's speed range for the
/// table prints as 0.0 rpm: the usual slip is a diameter or clearance in millimetres.
pub fn units_hint(s: f64, (min, max): (f64, f64), rpm_max: f64) -> String {
    if s > 1e3 * max || s < 1e-3 * min || rpm_max < 0.05 {
        "; check the units: D, L and C are in metres (100 mm is 0.1), mu in Pa s, W in N"
            .to_string()
    } else {
        String::new()
    }
}

/// The element tag of a table name: letters, digits and '-' kept, anything else '_'
/// (`bearing` for an empty name).
pub fn default_tag(name: &str) -> String {
    let t: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if t.is_empty() {
        "bearing".to_string()
    } else {
        t
    }
}

/// A physical journal bearing and its load (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhysicalBearing {
    pub diameter_m: f64,
    pub length_m: f64,
    /// The clearance C of the tables (radial; for lobed bearings the assembled one).
    pub clearance_m: f64,
    pub viscosity_pa_s: f64,
    /// Static load W (N).
    pub load_n: f64,
}

/// Running speed in rad/s of a speed in rpm.
pub fn rad_per_s(rpm: f64) -> f64 {
    2.0 * PI * rpm / 60.0
}

impl PhysicalBearing {
    /// A bearing; every value must be positive and finite.
    pub fn new(
        diameter_m: f64,
        length_m: f64,
        clearance_m: f64,
        viscosity_pa_s: f64,
        load_n: f64,
    ) -> Result<PhysicalBearing, RossError> {
        for (name, value) in [
            ("diameter (m)", diameter_m),
            ("length (m)", length_m),
            ("clearance (m)", clearance_m),
            ("viscosity (Pa s)", viscosity_pa_s),
            ("load (N)", load_n),
        ] {
            if !(value > 0.0) || !value.is_finite() {
                return Err(RossError::BadInput {
                    name: name.to_string(),
                    value,
                });
            }
        }
        Ok(PhysicalBearing {
            diameter_m,
            length_m,
            clearance_m,
            viscosity_pa_s,
            load_n,
        })
    }

    /// L / D.
    pub fn length_to_diameter(&self) -> f64 {
        self.length_m / self.diameter_m
    }

    /// S per rev/s: `mu L D (R/C)^2 / W`.
    fn sommerfeld_per_rev_s(&self) -> f64 {
        let r_over_c = 0.5 * self.diameter_m / self.clearance_m;
        self.viscosity_pa_s * self.length_m * self.diameter_m * r_over_c * r_over_c / self.load_n
    }

    /// Sommerfeld number `S = mu N L D (R/C)^2 / W` at `speed_rpm` (N = rpm / 60 rev/s).
    pub fn sommerfeld(&self, speed_rpm: f64) -> f64 {
        self.sommerfeld_per_rev_s() * speed_rpm / 60.0
    }

    /// The speed (rpm) at which the bearing runs at Sommerfeld number `s`.
    pub fn speed_rpm_at(&self, s: f64) -> f64 {
        60.0 * s / self.sommerfeld_per_rev_s()
    }

    /// Stiffness `k = K W / C` (N/m) of a dimensionless stiffness `K`.
    pub fn stiffness_n_per_m(&self, k: f64) -> f64 {
        k * self.load_n / self.clearance_m
    }

    /// Damping `b = B W / (C Omega)` (N s/m) of a dimensionless damping `B` at `speed_rpm`.
    pub fn damping_n_s_per_m(&self, b: f64, speed_rpm: f64) -> f64 {
        b * self.load_n / (self.clearance_m * rad_per_s(speed_rpm))
    }

    /// The physical value and unit of table quantity `name` of value `value` at
    /// `speed_rpm`, for the quantities that have one (`None` for the others: `wfr`,
    /// `flow_side`, `freq_ratio`, ...). Definitions: DESIGN.md "Table contents".
    pub fn dimensional(
        &self,
        name: &str,
        value: f64,
        speed_rpm: f64,
    ) -> Option<(f64, &'static str)> {
        let (w, c) = (self.load_n, self.clearance_m);
        let r = 0.5 * self.diameter_m;
        let omega = rad_per_s(speed_rpm);
        Some(match name {
            "kxx" | "kxy" | "kyx" | "kyy" => (self.stiffness_n_per_m(value), "N/m"),
            "cxx" | "cxy" | "cyx" | "cyy" => (self.damping_n_s_per_m(value, speed_rpm), "N s/m"),
            // e = eps C; h_min = hmin C.
            "eccentricity" | "hmin" => (value * c, "m"),
            // p_max = pmax W / (L D).
            "pmax" => (value * w / (self.length_m * self.diameter_m), "Pa"),
            // friction force = f W with (R/C) f = friction.
            "friction" => (value * c / r * w, "N"),
            // Q = flow_in R C N L.
            "flow_in" => (value * r * c * speed_rpm / 60.0 * self.length_m, "m^3/s"),
            // M = mcrit W / (C Omega^2).
            "mcrit" => (value * w / (c * omega * omega), "kg"),
            _ => return None,
        })
    }

    /// Refuse a bearing or speed that differs (relative [`RECORDED_RTOL`]) from the
    /// physical values the table records it holds for: the root attributes
    /// [`SPEED_ATTRIBUTE`] (every speed of `speeds_rpm`) and [`RECORDED_BEARING`]. An
    /// absent (or unreadable) attribute is not checked.
    pub fn check_recorded(&self, table: &Table, speeds_rpm: &[f64]) -> Result<(), RossError> {
        let recorded = |name: &str| {
            table
                .attribute(name)
                .and_then(|t| t.trim().parse::<f64>().ok())
        };
        let differs = |a: f64, b: f64| (a - b).abs() > RECORDED_RTOL * a.abs().max(b.abs());
        if let Some(rpm) = recorded(SPEED_ATTRIBUTE) {
            if let Some(&v) = speeds_rpm.iter().find(|&&v| differs(v, rpm)) {
                return Err(RossError::Recorded {
                    held: format!("{rpm} rpm"),
                    attribute: SPEED_ATTRIBUTE.to_string(),
                    option: "--speed-rpm".to_string(),
                    given: v,
                    why: " (parts of the bearing act in physical units, so its coefficients \
                          do not carry over to other speeds by the Sommerfeld number; sweep \
                          the config at the other speed)"
                        .to_string(),
                });
            }
        }
        let mine = [
            self.diameter_m,
            self.length_m,
            self.clearance_m,
            self.viscosity_pa_s,
        ];
        for ((attribute, option, symbol, unit), given) in RECORDED_BEARING.iter().zip(mine) {
            if let Some(v) = recorded(attribute) {
                if differs(v, given) {
                    return Err(RossError::Recorded {
                        held: format!("{symbol} = {v} {unit}"),
                        attribute: attribute.to_string(),
                        option: option.to_string(),
                        given,
                        why: String::new(),
                    });
                }
            }
        }
        Ok(())
    }

    /// Check the bearing against the table's `length_to_diameter` attribute (relative
    /// 1e-6). `Ok(false)` when the table does not record it (CSV).
    pub fn check_table(&self, table: &GridTable) -> Result<bool, RossError> {
        let Some(text) = table.table().attribute("length_to_diameter") else {
            return Ok(false);
        };
        let Ok(ld) = text.trim().parse::<f64>() else {
            return Ok(false);
        };
        let mine = self.length_to_diameter();
        if (mine - ld).abs() > 1e-6 * ld.abs() {
            return Err(RossError::LengthToDiameter {
                bearing: mine,
                table: ld,
            });
        }
        Ok(true)
    }
}

/// The one frame transformation of the export: a 2x2 coefficient matrix in the table's
/// frame to ROSS's.
///
/// Table frame (DESIGN.md): `x_t` along the static load (downward), `y_t` horizontal, the
/// journal rotating from `x_t` towards `y_t`. ROSS: `x` horizontal, `y` vertical upward,
/// `z` along the shaft, the load along `-y`, and the spin taking `x` towards `y`
/// (counterclockwise seen from `+z`; `ross.plotly_theme.axes_indicator_2d`).
///
/// With `x_t = -y` (down) the rotation that takes `x_t` to `y_t` must take `-y` to `+x`
/// in ROSS's positive sense (`x` towards `y`: a quarter turn takes `-y` to `+x`), so
/// `y_t = +x`. The map `(x_t, y_t) = R (x, y)`, `R = [[0, -1], [1, 0]]`, is a proper
/// rotation (det 1): the journal keeps ROSS's positive spin. Forces map as displacements,
/// so from `F_t = -K_t d_t`: `K_ross = R^T K_t R`, which is
///
/// ```text
/// kxx = kyy_t    kxy = -kyx_t
/// kyx = -kxy_t   kyy = kxx_t        (damping the same way)
/// ```
///
/// (ROSS's horizontal stiffness is the table's horizontal one; the cross terms swap and
/// change sign. ROSS's own fluid-film solver gives the same sign pattern: `kxy > 0`,
/// `kyx < 0`, `cxy = cyx < 0` for a two-groove bearing loaded along `-y`.)
pub fn to_ross_frame(m: [[f64; 2]; 2]) -> [[f64; 2]; 2] {
    [[m[1][1], -m[1][0]], [-m[0][1], m[0][0]]]
}

/// Options of [`ross_bearing`].
#[derive(Debug, Clone, PartialEq)]
pub struct ExportOptions {
    /// ROSS node of the bearing (`n`).
    pub node: usize,
    /// The element tag; the TOML section is `BearingElement_<tag>`.
    pub tag: String,
    /// Excitation frequencies (rad/s) of a table with several `freq_ratio` values;
    /// `None`: for one speed every `freq_ratio` times it; for several speeds (whose
    /// products with the ratios rarely all lie inside the table) synchronous whirl,
    /// `freq_ratio = 1` at each speed, over speed only ([`RossBearing::freq_ratio`]).
    pub frequencies_rad_s: Option<Vec<f64>>,
    /// Coordinates of the table's other axes (beyond `sommerfeld`). `freq_ratio = R`
    /// here exports the coefficients at that ratio at each speed, over speed only (not
    /// together with `frequencies_rad_s`).
    pub at: Vec<(String, f64)>,
    pub interp: Options,
}

impl Default for ExportOptions {
    fn default() -> Self {
        ExportOptions {
            node: 0,
            tag: "bearing".to_string(),
            frequencies_rad_s: None,
            at: Vec::new(),
            interp: Options::default(),
        }
    }
}

/// A bearing's coefficients over speed (and frequency) in ROSS's frame and SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct RossBearing {
    pub tag: String,
    pub node: usize,
    /// Ascending.
    pub speed_rpm: Vec<f64>,
    pub speed_rad_s: Vec<f64>,
    /// Sommerfeld number of each speed.
    pub sommerfeld: Vec<f64>,
    /// The frequency axis (rad/s, ascending) of a 2-D table; `None`: a table over speed
    /// only (ROSS holds the coefficients constant in frequency).
    pub frequency_rad_s: Option<Vec<f64>>,
    /// For a table over speed only read at one frequency ratio of a table with several:
    /// that ratio (1: synchronous whirl). `None` otherwise (a table with a single
    /// `freq_ratio`, a 2-D export, or a file read back).
    pub freq_ratio: Option<f64>,
    /// `stiffness[i][j][s][f]` (N/m): ROSS frame `i, j` (0 = x horizontal, 1 = y up), speed
    /// `s`, frequency `f` (one column without a frequency axis).
    pub stiffness: [[Vec<Vec<f64>>; 2]; 2],
    /// `damping[i][j][s][f]` (N s/m), as `stiffness`.
    pub damping: [[Vec<Vec<f64>>; 2]; 2],
}

fn valid_tag(tag: &str) -> bool {
    !tag.is_empty()
        && tag
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
}

/// Evaluate `table` for `bearing` at `speeds_rpm` (any order, each positive, no repeats;
/// sorted ascending in the result) and, for a table with several `freq_ratio` values, at
/// the frequencies of `opts` (each pair at `freq_ratio = frequency / Omega`).
///
/// A table of prescribed eccentricities is read over its Sommerfeld numbers
/// ([`GridTable::over_sommerfeld`]). Errors: a bearing whose L/D differs from the table's,
/// a speed outside the table ([`RossError::SpeedOutside`]) or a frequency outside it,
/// and a non-finite coefficient (a failed point next to a speed).
pub fn ross_bearing(
    table: &GridTable,
    bearing: &PhysicalBearing,
    speeds_rpm: &[f64],
    opts: &ExportOptions,
) -> Result<RossBearing, RossError> {
    if !valid_tag(&opts.tag) {
        return Err(RossError::BadTag(opts.tag.clone()));
    }
    if speeds_rpm.is_empty() {
        return Err(RossError::BadSpeeds("no speeds given".into()));
    }
    if let Some(v) = speeds_rpm.iter().find(|v| !(**v > 0.0) || !v.is_finite()) {
        return Err(RossError::BadSpeeds(format!(
            "speeds must be positive and finite, got {v} rpm"
        )));
    }
    let mut speeds = speeds_rpm.to_vec();
    speeds.sort_by(f64::total_cmp);
    if let Some(w) = speeds.windows(2).find(|w| w[0] == w[1]) {
        return Err(RossError::BadSpeeds(format!(
            "speed {} rpm is given twice (ROSS needs strictly increasing speeds)",
            w[0]
        )));
    }
    bearing.check_table(table)?;
    bearing.check_recorded(table.table(), &speeds)?;
    let table = table.over_sommerfeld()?;
    let s_axis = table
        .axis(SOMMERFELD)
        .map(|a| a.values.clone())
        .unwrap_or_default();
    let ratios = table.axis(FREQ_RATIO).map(|a| a.values.clone());
    let omegas: Vec<f64> = speeds.iter().map(|&r| rad_per_s(r)).collect();
    let (frequencies, fixed_ratio) = frequency_axis(&ratios, opts, &omegas)?;
    let at: Vec<(&str, f64)> = opts
        .at
        .iter()
        .filter(|(n, _)| n != FREQ_RATIO)
        .map(|(n, v)| (n.as_str(), *v))
        .collect();
    let n_f = frequencies.as_ref().map_or(1, Vec::len);
    let empty = || vec![vec![0.0; n_f]; speeds.len()];
    let mut stiffness = [[empty(), empty()], [empty(), empty()]];
    let mut damping = [[empty(), empty()], [empty(), empty()]];
    let mut sommerfeld = Vec::with_capacity(speeds.len());
    for (si, (&rpm, &omega)) in speeds.iter().zip(&omegas).enumerate() {
        let s = bearing.sommerfeld(rpm);
        sommerfeld.push(s);
        for fi in 0..n_f {
            let mut point: Vec<(&str, f64)> = vec![(SOMMERFELD, s)];
            let frequency = frequencies.as_ref().map(|f| f[fi]);
            match (frequency, fixed_ratio) {
                (Some(f), _) => point.push((FREQ_RATIO, f / omega)),
                (None, Some(r)) => point.push((FREQ_RATIO, r)),
                (None, None) => {}
            }
            point.extend(at.iter().copied());
            let loc = locate(
                &table, &point, opts, bearing, rpm, frequency, &s_axis, &ratios, &speeds,
            )?;
            let get = |name: &str| -> Result<f64, RossError> {
                let v = table.eval(name, &loc)?;
                if !v.is_finite() {
                    let failed = table.failed_nodes(&loc);
                    let why = if failed.is_empty() {
                        String::new()
                    } else {
                        format!(": the table failed next to it ({})", failed.join("; "))
                    };
                    return Err(RossError::NotFinite {
                        quantity: name.to_string(),
                        value: v,
                        rpm,
                        sommerfeld: s,
                        why,
                    });
                }
                Ok(v)
            };
            let mut k = [[0.0; 2]; 2];
            let mut c = [[0.0; 2]; 2];
            for i in 0..2 {
                for j in 0..2 {
                    k[i][j] = bearing.stiffness_n_per_m(get(STIFFNESS[i][j])?);
                    c[i][j] = bearing.damping_n_s_per_m(get(DAMPING[i][j])?, rpm);
                }
            }
            let (k, c) = (to_ross_frame(k), to_ross_frame(c));
            for i in 0..2 {
                for j in 0..2 {
                    stiffness[i][j][si][fi] = k[i][j];
                    damping[i][j][si][fi] = c[i][j];
                }
            }
        }
    }
    Ok(RossBearing {
        tag: opts.tag.clone(),
        node: opts.node,
        speed_rad_s: omegas,
        speed_rpm: speeds,
        sommerfeld,
        frequency_rad_s: frequencies,
        freq_ratio: fixed_ratio.filter(|_| ratios.as_ref().is_some_and(|r| r.len() > 1)),
        stiffness,
        damping,
    })
}

/// The frequency axis of an export and the frequency ratio of an export over speed only
/// (see [`ExportOptions::frequencies_rad_s`]).
#[allow(clippy::type_complexity)]
fn frequency_axis(
    ratios: &Option<Vec<f64>>,
    opts: &ExportOptions,
    omegas: &[f64],
) -> Result<(Option<Vec<f64>>, Option<f64>), RossError> {
    let given_ratio = opts
        .at
        .iter()
        .filter(|(n, _)| n == FREQ_RATIO)
        .map(|(_, v)| *v)
        .collect::<Vec<_>>();
    if given_ratio.len() > 1 {
        return Err(RossError::BadSpeeds("freq_ratio is given twice".into()));
    }
    let given_ratio = given_ratio.first().copied();
    let several = ratios.as_ref().is_some_and(|r| r.len() > 1);
    match (&opts.frequencies_rad_s, given_ratio) {
        (Some(_), Some(_)) => Err(RossError::BadSpeeds(
            "give the frequencies or a freq_ratio, not both: the frequencies set the ratio \
             of each (speed, frequency) pair"
                .into(),
        )),
        (Some(f), None) => {
            let mut f = f.clone();
            if let Some(v) = f.iter().find(|v| !(**v >= 0.0) || !v.is_finite()) {
                return Err(RossError::BadSpeeds(format!(
                    "frequencies must be finite and >= 0, got {v} rad/s"
                )));
            }
            f.sort_by(f64::total_cmp);
            if f.windows(2).any(|w| w[0] == w[1]) || f.is_empty() {
                return Err(RossError::BadSpeeds(
                    "frequencies must be distinct (ROSS needs a strictly increasing axis)".into(),
                ));
            }
            Ok((Some(f), None))
        }
        (None, Some(r)) => Ok((None, Some(r))),
        (None, None) if !several => Ok((None, None)),
        (None, None) if omegas.len() == 1 => {
            let r = ratios.as_deref().unwrap_or_default();
            Ok((Some(r.iter().map(|&q| q * omegas[0]).collect()), None))
        }
        (None, None) => {
            let r = ratios.as_deref().unwrap_or_default();
            let (min, max) = (r[0], r[r.len() - 1]);
            if !(min <= 1.0 && 1.0 <= max) {
                return Err(RossError::BadSpeeds(format!(
                    "several speeds export synchronous whirl (freq_ratio = 1) by default, but \
                     the table's freq_ratio values [{min}, {max}] do not include 1: give the \
                     frequencies (rad/s) or a freq_ratio of the table"
                )));
            }
            Ok((None, Some(1.0)))
        }
    }
}

/// Locate one (speed, frequency) point, turning axis errors into speed and frequency terms.
#[allow(clippy::too_many_arguments)]
fn locate(
    table: &GridTable,
    point: &[(&str, f64)],
    opts: &ExportOptions,
    bearing: &PhysicalBearing,
    rpm: f64,
    frequency: Option<f64>,
    s_axis: &[f64],
    ratios: &Option<Vec<f64>>,
    speeds: &[f64],
) -> Result<Location, RossError> {
    match table.locate(point, &opts.interp) {
        Ok(loc) => Ok(loc),
        Err(InterpError::OutsideAxis { axis, value, .. }) if axis == SOMMERFELD => {
            let (min, max) = (s_axis[0], s_axis[s_axis.len() - 1]);
            Err(RossError::SpeedOutside {
                rpm,
                sommerfeld: value,
                min,
                max,
                rpm_min: bearing.speed_rpm_at(min),
                rpm_max: bearing.speed_rpm_at(max),
                hint: units_hint(value, (min, max), bearing.speed_rpm_at(max)),
            })
        }
        Err(
            InterpError::OutsideAxis { axis, value, .. }
            | InterpError::SingleValue { axis, value, .. },
        ) if axis == FREQ_RATIO => {
            let r = ratios.clone().unwrap_or_default();
            let (min, max) = (r[0], r[r.len() - 1]);
            if frequency.is_none() {
                return Err(RossError::BadSpeeds(format!(
                    "freq_ratio {value} is outside the table's freq_ratio values [{min}, {max}]"
                )));
            }
            // Frequencies that every speed can use: [min Omega_max, max Omega_min].
            let lo = min * rad_per_s(speeds[speeds.len() - 1]);
            let hi = max * rad_per_s(speeds[0]);
            let hint = if r.len() == 1 {
                "; the table has one frequency ratio: omit the frequencies".to_string()
            } else if lo <= hi {
                format!("; frequencies from {lo:.6} to {hi:.6} rad/s suit every speed")
            } else {
                "; no frequency suits every speed: narrow the speeds or allow extrapolation"
                    .to_string()
            };
            Err(RossError::FrequencyOutside {
                frequency_rad_s: frequency.unwrap_or(f64::NAN),
                rpm,
                ratio: value,
                min,
                max,
                hint,
            })
        }
        Err(e) => Err(e.into()),
    }
}

/// Where a ROSS coefficient comes from.
#[derive(Clone, Copy)]
enum Slot {
    Stiffness(usize, usize),
    Damping(usize, usize),
    /// Not filled by this export (axial and mass terms).
    Zero,
}

/// ROSS's coefficient keys in the order of `BearingElement.save()` (alphabetical), with
/// the ROSS-frame entry each holds.
const ROSS_COEFFICIENTS: [(&str, Slot); 15] = [
    ("cxx", Slot::Damping(0, 0)),
    ("cxy", Slot::Damping(0, 1)),
    ("cyx", Slot::Damping(1, 0)),
    ("cyy", Slot::Damping(1, 1)),
    ("czz", Slot::Zero),
    ("kxx", Slot::Stiffness(0, 0)),
    ("kxy", Slot::Stiffness(0, 1)),
    ("kyx", Slot::Stiffness(1, 0)),
    ("kyy", Slot::Stiffness(1, 1)),
    ("kzz", Slot::Zero),
    ("mxx", Slot::Zero),
    ("mxy", Slot::Zero),
    ("myx", Slot::Zero),
    ("myy", Slot::Zero),
    ("mzz", Slot::Zero),
];

impl RossBearing {
    /// The TOML section name, `BearingElement_<tag>`.
    pub fn section(&self) -> String {
        format!("BearingElement_{}", self.tag)
    }

    /// A coefficient by ROSS name (`kxx` .. `cyy`): `[speed][frequency]` (`None` for the
    /// names this export leaves at zero, `kzz`, `czz` and the masses, and unknown names).
    pub fn coefficient(&self, name: &str) -> Option<&Vec<Vec<f64>>> {
        let (_, slot) = ROSS_COEFFICIENTS.iter().find(|(n, _)| *n == name)?;
        match *slot {
            Slot::Stiffness(i, j) => Some(&self.stiffness[i][j]),
            Slot::Damping(i, j) => Some(&self.damping[i][j]),
            Slot::Zero => None,
        }
    }

    /// The file that `ross.BearingElement.load(path)` reads: `comment` (each line prefixed
    /// with `# `), then one `[BearingElement_<tag>]` table with the keys that ROSS 3.1's
    /// `BearingElement.save()` writes, sorted as it sorts them: the 15 coefficients (those
    /// this export does not fill, `kzz`, `czz` and the masses, are 0), `color`,
    /// `frequency` (a 2-D table only), `interpolation`, `n`, `scale_factor`, `speed`
    /// (rad/s) and `tag`. A coefficient is a list over speed, or for a 2-D table a
    /// `len(speed) x len(frequency)` nested list.
    pub fn to_toml(&self, comment: &str) -> String {
        let two_d = self.frequency_rad_s.is_some();
        let n_s = self.speed_rad_s.len();
        let n_f = self.frequency_rad_s.as_ref().map_or(1, Vec::len);
        let value = |m: &Vec<Vec<f64>>| -> toml::Value {
            if two_d {
                toml::Value::Array(m.iter().map(|row| floats(row)).collect())
            } else {
                floats(&m.iter().map(|row| row[0]).collect::<Vec<_>>())
            }
        };
        let zeros = vec![vec![0.0; n_f]; n_s];
        let mut t = toml::Table::new();
        for (name, slot) in ROSS_COEFFICIENTS {
            let m = match slot {
                Slot::Stiffness(i, j) => &self.stiffness[i][j],
                Slot::Damping(i, j) => &self.damping[i][j],
                Slot::Zero => &zeros,
            };
            t.insert(name.to_string(), value(m));
        }
        t.insert("color".into(), "#355d7a".into());
        if let Some(f) = &self.frequency_rad_s {
            t.insert("frequency".into(), floats(f));
        }
        t.insert("interpolation".into(), "pchip".into());
        t.insert("n".into(), toml::Value::Integer(self.node as i64));
        t.insert("scale_factor".into(), toml::Value::Integer(1));
        t.insert("speed".into(), floats(&self.speed_rad_s));
        t.insert("tag".into(), self.tag.clone().into());
        let mut root = toml::Table::new();
        root.insert(self.section(), toml::Value::Table(t));
        let mut out = String::new();
        for line in comment.lines() {
            out.push_str("# ");
            out.push_str(line);
            out.push('\n');
        }
        // Serializing a table of numbers, strings and arrays cannot fail.
        out.push_str(&toml::to_string(&root).unwrap_or_default());
        out
    }

    /// Read a file written by [`to_toml`](Self::to_toml) (or by ROSS's `save()` for a
    /// table over speed, or speed and frequency): the first section, which must be
    /// `BearingElement_<tag>`. Sommerfeld numbers are not in the file (NaN).
    pub fn from_toml(text: &str) -> Result<RossBearing, RossError> {
        let bad = |m: String| RossError::BadToml(m);
        let root: toml::Table = text.parse().map_err(|e| bad(format!("{e}")))?;
        let (section, t) = root.iter().next().ok_or_else(|| bad("no section".into()))?;
        let tag = section
            .strip_prefix("BearingElement_")
            .ok_or_else(|| bad(format!("section {section:?} is not BearingElement_<tag>")))?
            .to_string();
        let t = t
            .as_table()
            .ok_or_else(|| bad(format!("{section} is not a table")))?;
        let list = |key: &str| -> Result<Vec<f64>, RossError> {
            let a = t
                .get(key)
                .and_then(|v| v.as_array())
                .ok_or_else(|| bad(format!("{key} is missing or not a list")))?;
            a.iter()
                .map(|v| v.as_float().or_else(|| v.as_integer().map(|i| i as f64)))
                .collect::<Option<Vec<f64>>>()
                .ok_or_else(|| bad(format!("{key} holds a non-number")))
        };
        let speed_rad_s = list("speed")?;
        let frequency_rad_s = if t.contains_key("frequency") {
            Some(list("frequency")?)
        } else {
            None
        };
        let n_s = speed_rad_s.len();
        let n_f = frequency_rad_s.as_ref().map_or(1, Vec::len);
        let matrix = |key: &str| -> Result<Vec<Vec<f64>>, RossError> {
            let rows = if frequency_rad_s.is_some() {
                let a = t
                    .get(key)
                    .and_then(|v| v.as_array())
                    .ok_or_else(|| bad(format!("{key} is missing or not a list")))?;
                let mut rows = Vec::with_capacity(a.len());
                for row in a {
                    let r = row
                        .as_array()
                        .ok_or_else(|| bad(format!("{key} is not a nested list")))?
                        .iter()
                        .map(|v| v.as_float().or_else(|| v.as_integer().map(|i| i as f64)))
                        .collect::<Option<Vec<f64>>>()
                        .ok_or_else(|| bad(format!("{key} holds a non-number")))?;
                    rows.push(r);
                }
                rows
            } else {
                list(key)?.into_iter().map(|v| vec![v]).collect()
            };
            if rows.len() != n_s || rows.iter().any(|r| r.len() != n_f) {
                return Err(bad(format!(
                    "{key} is not {n_s} x {n_f} (len(speed) x len(frequency))"
                )));
            }
            Ok(rows)
        };
        let node = t
            .get("n")
            .and_then(|v| v.as_integer())
            .ok_or_else(|| bad("n is missing or not an integer".into()))?;
        Ok(RossBearing {
            tag,
            node: usize::try_from(node).map_err(|_| bad(format!("n = {node}")))?,
            speed_rpm: speed_rad_s.iter().map(|w| w * 60.0 / (2.0 * PI)).collect(),
            sommerfeld: vec![f64::NAN; n_s],
            stiffness: [
                [matrix("kxx")?, matrix("kxy")?],
                [matrix("kyx")?, matrix("kyy")?],
            ],
            damping: [
                [matrix("cxx")?, matrix("cxy")?],
                [matrix("cyx")?, matrix("cyy")?],
            ],
            speed_rad_s,
            frequency_rad_s,
            freq_ratio: None,
        })
    }
}

fn floats(v: &[f64]) -> toml::Value {
    toml::Value::Array(v.iter().map(|&x| toml::Value::Float(x)).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_map_is_the_rotation_r_t_k_r() {
        // K_ross = R^T K_t R with R = [[0, -1], [1, 0]], computed longhand.
        let kt = [[1.0, 2.0], [3.0, 4.0]];
        let r = [[0.0, -1.0], [1.0, 0.0]];
        let mut want = [[0.0; 2]; 2];
        for i in 0..2 {
            for j in 0..2 {
                for a in 0..2 {
                    for b in 0..2 {
                        want[i][j] += r[a][i] * kt[a][b] * r[b][j];
                    }
                }
            }
        }
        assert_eq!(to_ross_frame(kt), want);
        assert_eq!(to_ross_frame(kt), [[4.0, -3.0], [-2.0, 1.0]]);
    }

    #[test]
    fn recorded_physical_values_are_checked_and_absent_ones_are_not() {
        let b = PhysicalBearing::new(0.1, 0.05, 1e-4, 0.03, 2000.0).unwrap();
        let mut t = Table {
            name: "t".into(),
            axes: Vec::new(),
            quantities: Vec::new(),
            status: Vec::new(),
            csv_columns: Vec::new(),
            attributes: Vec::new(),
        };
        assert!(b.check_recorded(&t, &[1234.0]).is_ok(), "nothing recorded");
        t.attributes.push((SPEED_ATTRIBUTE.into(), "2400".into()));
        assert!(b.check_recorded(&t, &[2400.0 * (1.0 + 1e-12)]).is_ok());
        let e = b
            .check_recorded(&t, &[2400.0, 3000.0])
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with(
                "the table holds for 2400 rpm only (root attribute operating_speed_rpm); \
                 --speed-rpm asks for 3000"
            ),
            "{e}"
        );
        for (attribute, value, given) in [
            ("diameter_m", "0.1", "0.12"),
            ("length_m", "0.05", "0.06"),
            ("clearance_m", "0.0001", "0.00011"),
            ("viscosity_pa_s", "0.03", "0.02"),
        ] {
            let mut t = t.clone();
            t.attributes = vec![(attribute.to_string(), value.to_string())];
            assert!(
                b.check_recorded(&t, &[3000.0]).is_ok(),
                "{attribute} matches"
            );
            let v: f64 = given.parse().unwrap();
            let other = match attribute {
                "diameter_m" => PhysicalBearing { diameter_m: v, ..b },
                "length_m" => PhysicalBearing { length_m: v, ..b },
                "clearance_m" => PhysicalBearing {
                    clearance_m: v,
                    ..b
                },
                _ => PhysicalBearing {
                    viscosity_pa_s: v,
                    ..b
                },
            };
            let e = other.check_recorded(&t, &[3000.0]).unwrap_err().to_string();
            assert!(
                e.contains(&format!("(root attribute {attribute})")) && e.contains(given),
                "{e}"
            );
        }
    }

    #[test]
    fn units_hint_only_for_absurd_values() {
        assert!(units_hint(9.4e11, (0.1, 2.0), 0.0).contains("metres"));
        assert!(units_hint(1e-7, (0.1, 2.0), 1e9).contains("metres"));
        assert!(units_hint(9.375, (0.042, 6.43), 20576.0).is_empty());
    }

    #[test]
    fn sommerfeld_and_inverse() {
        let b = PhysicalBearing::new(0.1, 0.05, 1e-4, 0.03, 2000.0).unwrap();
        // mu N L D (R/C)^2 / W at 3000 rpm: 0.03 * 50 * 0.05 * 0.1 * 500^2 / 2000.
        let want = 0.03 * 50.0 * 0.05 * 0.1 * 250000.0 / 2000.0;
        assert!((b.sommerfeld(3000.0) - want).abs() < 1e-12 * want);
        assert!((b.speed_rpm_at(want) - 3000.0).abs() < 1e-9);
    }
}
