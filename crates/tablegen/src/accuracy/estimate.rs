//! The estimated errors of one equilibrium point from its rows on three grids (see the
//! module doc of [`crate::accuracy`] for the rule).

use crate::assemble::columns::{wfr, STATIC_COLUMNS};
use crate::family::{Coefficients, PointRow};
use bearing_geometry::Dimensionless;

/// The coefficient names in the order of [`PointErrors::per_row`] (then `wfr`, `mcrit`).
pub const COEFFICIENTS: [&str; 8] = ["kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"];

/// The per-row values with an estimate: the coefficients, then the stability measures.
pub const PER_ROW: [&str; 10] = [
    "kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy", "wfr", "mcrit",
];

/// A point's values on the three grids of an estimate: the table's grid `h` and the
/// coarser `H`, `HH` (`None` where the coarse point failed or the grid does not exist),
/// with the spacing ratios `r1 = H / h`, `r2 = HH / H`.
pub struct Levels<'a> {
    pub fine: &'a PointRow,
    pub coarse: Option<&'a PointRow>,
    pub coarser: Option<&'a PointRow>,
    pub r1: f64,
    pub r2: f64,
}

/// The estimated relative errors of one point.
#[derive(Debug, Clone, PartialEq)]
pub struct PointErrors {
    /// Per static quantity (`sommerfeld`, `eccentricity`, then the static columns): name and
    /// relative error.
    pub statics: Vec<(&'static str, f64)>,
    /// Per table row of the point: the relative errors of [`PER_ROW`].
    pub per_row: Vec<[f64; 10]>,
    /// Per family value (`Extra`): name and relative error.
    pub extras: Vec<(String, f64)>,
}

impl PointErrors {
    /// `err_max` of row `a`: the largest estimated coefficient error, each relative to the
    /// largest |coefficient| of its matrix (NaN when an estimate is unavailable).
    pub fn max_coefficient(&self, a: usize) -> f64 {
        let e = &self.per_row[a][..8];
        if e.iter().any(|x| x.is_nan()) {
            return f64::NAN;
        }
        e.iter().copied().fold(0.0, f64::max)
    }

    /// The largest `err_max` over the point's rows (NaN if any is unavailable).
    pub fn worst(&self) -> f64 {
        let e: Vec<f64> = (0..self.per_row.len())
            .map(|a| self.max_coefficient(a))
            .collect();
        if e.iter().any(|x| x.is_nan()) {
            return f64::NAN;
        }
        e.into_iter().fold(0.0, f64::max)
    }
}

/// The signed difference `a - b` of one value on two grids: 0 for two equal values (also
/// two infinities of one sign, `mcrit = inf`), NaN where only one is finite.
fn difference(a: f64, b: f64) -> f64 {
    if a == b {
        0.0
    } else if a.is_finite() && b.is_finite() {
        a - b
    } else {
        f64::NAN
    }
}

/// Bounds of the observed order: 1 (the discrete rupture boundary) to 2 (the five-point
/// scheme in a smooth film).
pub const ORDER_RANGE: (f64, f64) = (1.0, 2.0);

/// The order `p` of an error `e = C h^p` that makes the differences of three grids
/// `d1 = |q_h - q_H|`, `d2 = |q_H - q_HH|` (spacing ratios `r1`, `r2`) what they are:
/// `d2 / d1 = r1^p (r2^p - 1) / (r1^p - 1)`, clamped to [`ORDER_RANGE`]; the lower bound
/// where the two differences have opposite signs (the error oscillates as the rupture
/// boundary crosses the nodes: no order can be observed).
pub fn observed_order(d1: f64, d2: f64, r1: f64, r2: f64) -> f64 {
    let (lo, hi) = ORDER_RANGE;
    if d1 == 0.0 || d2 == 0.0 || (d1 > 0.0) != (d2 > 0.0) || !(d1 * d2).is_finite() {
        return lo;
    }
    let t = d2 / d1;
    let f = |p: f64| r1.powf(p) * (r2.powf(p) - 1.0) / (r1.powf(p) - 1.0) - t;
    if f(lo) >= 0.0 {
        return lo;
    }
    if f(hi) <= 0.0 {
        return hi;
    }
    let (mut a, mut b) = (lo, hi);
    for _ in 0..50 {
        let m = 0.5 * (a + b);
        if f(m) > 0.0 {
            b = m;
        } else {
            a = m;
        }
    }
    0.5 * (a + b)
}

/// The safety factor of an estimate from three grids with an observed order: Roache's
/// Grid Convergence Index (P. J. Roache, Verification and Validation in Computational
/// Science and Engineering, 1998) takes 1.25 for three-grid studies (3 for two grids).
pub const SAFETY_FACTOR: f64 = 1.25;

/// The estimate of the error of `h` from the values `[h, H, HH]` (absolute): with the
/// observed order `p` ([`observed_order`]), [`SAFETY_FACTOR`] times the larger of the
/// errors that the two pairs of grids imply, `|q_h - q_H| / (r1^p - 1)` and
/// `|q_H - q_HH| / (r1^p (r2^p - 1))`; without `HH`, the first pair alone at order 1 (no
/// safety factor: order 1 is the lowest the scheme has); NaN without `H`.
pub fn three_grid(q: [Option<f64>; 3], r1: f64, r2: f64) -> f64 {
    let d1 = match (q[0], q[1]) {
        (Some(h), Some(c)) => difference(h, c),
        _ => f64::NAN,
    };
    let d2 = match (q[1], q[2]) {
        (Some(c), Some(cc)) => difference(c, cc),
        _ => f64::NAN,
    };
    if d1.is_nan() {
        // The second pair alone says nothing of the table's grid.
        return f64::NAN;
    }
    if d2.is_nan() {
        return d1.abs() / (r1 - 1.0);
    }
    let p = observed_order(d1, d2, r1, r2);
    let (a, b) = (r1.powf(p), r2.powf(p));
    SAFETY_FACTOR * (d1.abs() / (a - 1.0)).max(d2.abs() / (a * (b - 1.0)))
}

/// A value relative to `scale` (0 for an exact value, whatever the scale).
fn relative(err: f64, scale: f64) -> f64 {
    if err == 0.0 {
        0.0
    } else if scale == 0.0 {
        // No relative error of a value that is zero (a pad flag, a vanishing entry).
        f64::NAN
    } else {
        err / scale.abs()
    }
}

/// Marks the entries of a family's full matrix: `<m>_full_<row>_<column>`.
pub const FULL_MATRIX: &str = "_full_";

/// The group of a family value whose largest |value| is its scale: the entries of a full
/// matrix `<m>_full_<i>_<j>` (prefix `<m>_full_`), the pads of a per-pad value `<name>_<pad>`
/// (prefix `<name>_`), else the value alone.
fn extra_group(name: &str) -> &str {
    if let Some(at) = name.find(FULL_MATRIX) {
        return &name[..at + FULL_MATRIX.len()];
    }
    let stem = name.trim_end_matches(|c: char| c.is_ascii_digit());
    if stem.len() < name.len() && stem.ends_with('_') {
        stem
    } else {
        name
    }
}

/// The scale of a family value: the largest |value| of its group ([`extra_group`]), so
/// that a vanishing cross term or an unloaded pad does not dominate, as for K and B.
fn extra_scale(extras: &[crate::family::Extra], k: usize) -> f64 {
    let group = extra_group(&extras[k].name);
    if group == extras[k].name {
        return extras[k].value.abs();
    }
    extras
        .iter()
        .filter(|e| extra_group(&e.name) == group)
        .fold(0.0, |m, e| m.max(e.value.abs()))
}

/// Smallest magnitude the attitude angle's error is relative to (deg): the attitude of a
/// nearly centred journal is ill defined, and an error of a fraction of a degree in it is
/// not a large relative error.
pub const ATTITUDE_FLOOR_DEG: f64 = 1.0;

fn coefficients(row: &PointRow, a: usize, nf: usize) -> Coefficients {
    if row.per_frequency.len() == nf {
        row.per_frequency[a]
    } else {
        (row.statics.k, row.statics.c)
    }
}

fn stability(row: &PointRow, a: usize, nf: usize) -> [f64; 2] {
    let s = if row.stability.len() == nf {
        row.stability[a]
    } else {
        row.statics.stability
    };
    [wfr(&s), s.mcrit]
}

/// The values of [`PER_ROW`] of row `a`.
fn per_row_values(row: &PointRow, a: usize, nf: usize) -> [f64; 10] {
    let (k, c) = coefficients(row, a, nf);
    let s = stability(row, a, nf);
    [
        k[0][0], k[0][1], k[1][0], k[1][1], c[0][0], c[0][1], c[1][0], c[1][1], s[0], s[1],
    ]
}

/// The static values with an estimate, in the order of [`PointErrors::statics`]: the
/// point quantities, then the static columns.
pub const STATIC_NAMES: [&str; 8] = [
    "sommerfeld",
    "eccentricity",
    "attitude_deg",
    "hmin",
    "pmax",
    "friction",
    "flow_in",
    "flow_side",
];

fn static_values(d: &Dimensionless) -> Vec<(&'static str, f64)> {
    let mut v = vec![
        ("sommerfeld", d.sommerfeld),
        ("eccentricity", d.eccentricity),
    ];
    v.extend(STATIC_COLUMNS.iter().map(|c| (c.name, (c.get)(d))));
    debug_assert!(v.iter().map(|x| x.0).eq(STATIC_NAMES));
    v
}

impl Levels<'_> {
    fn each(&self, get: &dyn Fn(&PointRow) -> f64) -> f64 {
        let q = [
            Some(get(self.fine)),
            self.coarse.map(get),
            self.coarser.map(get),
        ];
        three_grid(q, self.r1, self.r2)
    }

    fn statics(&self) -> Vec<(&'static str, f64)> {
        static_values(&self.fine.statics)
            .into_iter()
            .enumerate()
            .map(|(i, (name, x))| {
                let err = self.each(&|r| static_values(&r.statics)[i].1);
                let floor = if name == "attitude_deg" {
                    ATTITUDE_FLOOR_DEG
                } else {
                    0.0
                };
                (name, relative(err, x.abs().max(floor)))
            })
            .collect()
    }

    fn row(&self, a: usize, nf: usize) -> [f64; 10] {
        let fine = per_row_values(self.fine, a, nf);
        let scale_k = fine[..4].iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let scale_c = fine[4..8].iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let mut e = [0.0; 10];
        for (i, e) in e.iter_mut().enumerate() {
            let err = self.each(&|r| per_row_values(r, a, nf)[i]);
            let scale = match i {
                0..4 => scale_k,
                4..8 => scale_c,
                _ => fine[i],
            };
            *e = relative(err, scale);
        }
        e
    }

    fn extras(&self) -> Vec<(String, f64)> {
        let find = |r: &PointRow, name: &str| {
            r.extras
                .iter()
                .find(|e| e.name == name)
                .map_or(f64::NAN, |e| e.value)
        };
        let extras = &self.fine.extras;
        extras
            .iter()
            .enumerate()
            .map(|(k, x)| {
                let err = self.each(&|r| find(r, &x.name));
                (x.name.clone(), relative(err, extra_scale(extras, k)))
            })
            .collect()
    }

    /// The point's estimated relative errors over its `nf` table rows.
    pub fn errors(&self, nf: usize) -> PointErrors {
        PointErrors {
            statics: self.statics(),
            per_row: (0..nf).map(|a| self.row(a, nf)).collect(),
            extras: self.extras(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_estimate_recovers_first_and_second_order_errors() {
        // e = C h with C = 1: q_h = 1 + h at h = 0.1, 0.2, 0.4.
        let e = three_grid([Some(1.1), Some(1.2), Some(1.4)], 2.0, 2.0);
        assert!((e - SAFETY_FACTOR * 0.1).abs() < 1e-9, "{e}");
        // e = h^2: q = 1 + h^2 at h = 0.1, 0.2, 0.4 (order 2 observed).
        let e = three_grid([Some(1.01), Some(1.04), Some(1.16)], 2.0, 2.0);
        assert!((e - SAFETY_FACTOR * 0.01).abs() < 1e-9, "{e}");
        assert!((observed_order(0.03, 0.12, 2.0, 2.0) - 2.0).abs() < 1e-9);
        // Beyond the range: clamped.
        assert_eq!(observed_order(0.01, 0.5, 2.0, 2.0), 2.0);
        // A chance agreement of the first pair: the second pair decides, at order 1.
        let e = three_grid([Some(1.2), Some(1.2), Some(1.4)], 2.0, 2.0);
        assert!((e - SAFETY_FACTOR * 0.1).abs() < 1e-9, "{e}");
        // Differences of opposite signs (an oscillating error): order 1.
        assert_eq!(observed_order(0.1, -0.05, 2.0, 2.0), 1.0);
        assert_eq!(extra_group("k_full_x_tilt1"), "k_full_");
        assert_eq!(extra_group("radial_12"), "radial_");
        assert_eq!(extra_group("port_pressure"), "port_pressure");
        assert!(three_grid([Some(1.0), None, Some(1.4)], 2.0, 2.0).is_nan());
        let e = three_grid([Some(1.0), Some(1.1), None], 2.0, 2.0);
        assert!((e - 0.1).abs() < 1e-12, "{e}");
        assert_eq!(
            three_grid(
                [
                    Some(f64::INFINITY),
                    Some(f64::INFINITY),
                    Some(f64::INFINITY)
                ],
                2.0,
                2.0
            ),
            0.0
        );
        assert!(three_grid([Some(f64::INFINITY), Some(5.0), Some(5.0)], 2.0, 2.0).is_nan());
    }
}
