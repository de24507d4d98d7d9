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

/// The difference of one value on two grids: 0 for two equal values (also two infinities
/// of one sign, `mcrit = inf`), NaN where only one is finite.
fn difference(a: f64, b: f64) -> f64 {
    if a == b {
        0.0
    } else if a.is_finite() && b.is_finite() {
        (a - b).abs()
    } else {
        f64::NAN
    }
}

/// The first-order estimate of the error of `h` from the values `[h, H, HH]` (absolute;
/// NaN where neither pair of grids is available, the other pair alone where one is not).
pub fn first_order(q: [Option<f64>; 3], r1: f64, r2: f64) -> f64 {
    let from_first = match (q[0], q[1]) {
        (Some(h), Some(c)) => difference(h, c) / (r1 - 1.0),
        _ => f64::NAN,
    };
    let from_second = match (q[1], q[2]) {
        (Some(c), Some(cc)) => difference(c, cc) / (r1 * (r2 - 1.0)),
        _ => f64::NAN,
    };
    match (from_first.is_nan(), from_second.is_nan()) {
        (false, false) => from_first.max(from_second),
        (false, true) => from_first,
        // The second pair alone says nothing of the table's grid when the first is missing.
        _ => f64::NAN,
    }
}

/// A value relative to `scale` (0 for an exact value, whatever the scale).
fn relative(err: f64, scale: f64) -> f64 {
    if err == 0.0 {
        0.0
    } else {
        err / scale.abs()
    }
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

fn static_values(d: &Dimensionless) -> Vec<(&'static str, f64)> {
    let mut v = vec![("sommerfeld", d.sommerfeld), ("eccentricity", d.eccentricity)];
    v.extend(STATIC_COLUMNS.iter().map(|c| (c.name, (c.get)(d))));
    v
}

impl Levels<'_> {
    fn each(&self, get: &dyn Fn(&PointRow) -> f64) -> f64 {
        let q = [
            Some(get(self.fine)),
            self.coarse.map(get),
            self.coarser.map(get),
        ];
        first_order(q, self.r1, self.r2)
    }

    fn statics(&self) -> Vec<(&'static str, f64)> {
        static_values(&self.fine.statics)
            .into_iter()
            .enumerate()
            .map(|(i, (name, x))| {
                let err = self.each(&|r| static_values(&r.statics)[i].1);
                let floor = if name == "attitude_deg" { ATTITUDE_FLOOR_DEG } else { 0.0 };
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
        self.fine
            .extras
            .iter()
            .map(|x| {
                let err = self.each(&|r| find(r, &x.name));
                (x.name.clone(), relative(err, x.value))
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
    fn first_order_takes_the_larger_of_the_two_pairs() {
        // e = C h with C = 1: q_h = 1 + h at h = 0.1, 0.2, 0.4.
        let e = first_order([Some(1.1), Some(1.2), Some(1.4)], 2.0, 2.0);
        assert!((e - 0.1).abs() < 1e-12, "{e}");
        // A chance agreement of the first pair: the second pair decides.
        let e = first_order([Some(1.2), Some(1.2), Some(1.4)], 2.0, 2.0);
        assert!((e - 0.1).abs() < 1e-12, "{e}");
        assert!(first_order([Some(1.0), None, Some(1.4)], 2.0, 2.0).is_nan());
        let e = first_order([Some(1.0), Some(1.1), None], 2.0, 2.0);
        assert!((e - 0.1).abs() < 1e-12, "{e}");
        assert_eq!(first_order([Some(f64::INFINITY), Some(f64::INFINITY), Some(f64::INFINITY)], 2.0, 2.0), 0.0);
        assert!(first_order([Some(f64::INFINITY), Some(5.0), Some(5.0)], 2.0, 2.0).is_nan());
    }
}
