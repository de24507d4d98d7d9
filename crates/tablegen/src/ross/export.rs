//! [`ross_bearing`]: a Sommerfeld table evaluated for a physical bearing over speed (and
//! excitation frequency), in ROSS's frame ([`to_ross_frame`]).

use super::{rad_per_s, units_hint, PhysicalBearing, RossError, DAMPING, FREQ_RATIO, STIFFNESS};
use crate::interp::{GridTable, InterpError, Location, Options, SOMMERFELD};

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

pub(super) fn valid_tag(tag: &str) -> bool {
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
    super::size::check(speeds_rpm.len(), 1)?;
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
    let at = fixed_at(opts);
    let n_f = frequencies.as_ref().map_or(1, Vec::len);
    let (mut stiffness, mut damping) = zero_grids(speeds.len(), n_f)?;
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
pub(super) fn frequency_axis(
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

/// The `--at` coordinates other than the frequency ratio (which the frequency plan uses).
pub(super) fn fixed_at(opts: &ExportOptions) -> Vec<(&str, f64)> {
    opts.at
        .iter()
        .filter(|(n, _)| n != FREQ_RATIO)
        .map(|(n, v)| (n.as_str(), *v))
        .collect()
}

/// One coefficient over speed x frequency, `[speed][frequency]`.
pub(super) type Grid = Vec<Vec<f64>>;

/// A 2 x 2 matrix of coefficient grids, `[row][column]`.
pub(super) type Grids = [[Grid; 2]; 2];

/// The 2 x 2 stiffness and damping grids of `speeds` x `n_f` zeros, after the size check.
pub(super) fn zero_grids(speeds: usize, n_f: usize) -> Result<(Grids, Grids), RossError> {
    super::size::check(speeds, n_f)?;
    let empty = || vec![vec![0.0; n_f]; speeds];
    Ok((
        [[empty(), empty()], [empty(), empty()]],
        [[empty(), empty()], [empty(), empty()]],
    ))
}
