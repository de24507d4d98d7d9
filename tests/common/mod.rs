//! Test utilities of the validation suite (STYLE.md points 7 and 8):
//!
//! - [`assert_close`] and [`Checks`]: one tolerance rule, `|got - want| <= max(rel_tol |want|,
//!   abs_tol)`, that refuses NaN and prints both numbers and what they are;
//! - the catalog of reference problems, each a struct that names its source: the short
//!   (Ocvirk) and long (Sommerfeld) bearings in closed form (Friswell et al., Dynamics of
//!   Rotating Machines, 2010, section 5.5; written out below), and the published tables of
//!   Raimondi & Boyd (1958) and Lund & Thomsen (1978), transcribed with their sources into
//!   the CSV files of `tests/data/`.
//!
//! Frame of everything here (DESIGN.md): x along the static load (downward), y horizontal,
//! the journal rotating from x towards y; `k[i][j]` is the force along axis i per unit
//! displacement along axis j (x first).

#![allow(dead_code)]

use std::f64::consts::PI;

/// Where the published reference tables live: `tests/data/` of this repository (each file
/// opens with its source).
pub const REFERENCES_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/data");

/// Whether `got` is within `max(rel_tol |want|, abs_tol)` of `want`; false when either is NaN.
pub fn within(got: f64, want: f64, rel_tol: f64, abs_tol: f64) -> bool {
    if got.is_nan() || want.is_nan() {
        return false;
    }
    (got - want).abs() <= (rel_tol * want.abs()).max(abs_tol)
}

/// Relative error `|got - want| / |want|`.
pub fn rel_err(got: f64, want: f64) -> f64 {
    (got - want).abs() / want.abs()
}

fn describe(got: f64, want: f64, rel_tol: f64, abs_tol: f64, what: &str) -> String {
    let rel = if want == 0.0 {
        "n/a".to_string()
    } else {
        format!("{:.3} %", 100.0 * rel_err(got, want))
    };
    format!(
        "{what}: got {got:.6}, want {want:.6} (diff {:+.4e}, rel {rel}; tolerance {:.2} % or {abs_tol:.3e} abs)",
        got - want,
        100.0 * rel_tol,
    )
}

/// Panic unless `got` is within `max(rel_tol |want|, abs_tol)` of `want`. NaN (in either)
/// always fails. The message names the quantity and prints both numbers.
#[track_caller]
pub fn assert_close(got: f64, want: f64, rel_tol: f64, abs_tol: f64, what: &str) {
    if got.is_nan() || want.is_nan() {
        panic!("{what}: NaN is never close (got {got}, want {want})");
    }
    if !within(got, want, rel_tol, abs_tol) {
        panic!("{}", describe(got, want, rel_tol, abs_tol, what));
    }
}

/// A list of comparisons that are all made and printed (`cargo test -- --nocapture` shows
/// them) before the test fails, so that one failing row does not hide the others. Same rule
/// as [`assert_close`].
#[derive(Debug, Default)]
pub struct Checks {
    failures: Vec<String>,
    count: usize,
    informational: bool,
}

impl Checks {
    pub fn new() -> Checks {
        Checks::default()
    }

    /// Comparisons that are printed (marked `info`, with whether they would hold) but never
    /// fail: rows a test skips, kept visible.
    pub fn informational() -> Checks {
        Checks {
            informational: true,
            ..Checks::default()
        }
    }

    /// Record `got` against `want` with the rule of [`assert_close`]; returns whether it held.
    pub fn close(&mut self, got: f64, want: f64, rel_tol: f64, abs_tol: f64, what: &str) -> bool {
        let msg = if got.is_nan() || want.is_nan() {
            format!("{what}: NaN is never close (got {got}, want {want})")
        } else {
            describe(got, want, rel_tol, abs_tol, what)
        };
        self.record(within(got, want, rel_tol, abs_tol), msg)
    }

    /// Record `lo <= got <= hi`; NaN fails.
    pub fn in_range(&mut self, got: f64, lo: f64, hi: f64, what: &str) -> bool {
        let ok = got >= lo && got <= hi;
        self.record(ok, format!("{what}: got {got:.6}, allowed [{lo}, {hi}]"))
    }

    /// Record any condition with its message.
    pub fn record(&mut self, ok: bool, msg: String) -> bool {
        self.count += 1;
        let mark = match (self.informational, ok) {
            (false, true) => "ok  ",
            (false, false) => "FAIL",
            (true, true) => "info (would pass)",
            (true, false) => "info (would fail)",
        };
        eprintln!("  {mark} {msg}");
        if !ok && !self.informational {
            self.failures.push(msg);
        }
        ok
    }

    /// Panic with every failed comparison, if any.
    #[track_caller]
    pub fn finish(self, name: &str) {
        if !self.failures.is_empty() {
            panic!(
                "{name}: {} of {} checks failed:\n  {}",
                self.failures.len(),
                self.count,
                self.failures.join("\n  ")
            );
        }
    }
}

/// Largest `|got - want|` over the entries of two 2x2 matrices.
pub fn max_abs_diff(got: &[[f64; 2]; 2], want: &[[f64; 2]; 2]) -> f64 {
    let mut d = 0.0f64;
    for i in 0..2 {
        for j in 0..2 {
            d = d.max((got[i][j] - want[i][j]).abs());
        }
    }
    d
}

/// Largest `|entry|` of a 2x2 matrix.
pub fn max_abs(m: &[[f64; 2]; 2]) -> f64 {
    m.iter().flatten().fold(0.0f64, |a, &b| a.max(b.abs()))
}

// ---------------------------------------------------------------------------------------
// Closed forms (Friswell et al. 2010, section 5.5; Sommerfeld's long bearing)
// ---------------------------------------------------------------------------------------

/// Short (Ocvirk) journal bearing, half-Sommerfeld (Gumbel) condition, L/D -> 0.
/// Source: tests/data/closed_forms.md section 1 (Friswell et al., Dynamics of Rotating Machines, 2010,
/// section 5.5). Coefficients in the frame of this project.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShortBearing {
    pub eccentricity: f64,
    /// Modified Sommerfeld (Ocvirk) number `Ss = D omega mu L^3 / (8 W c^2)`.
    pub ocvirk_number: f64,
    pub attitude_deg: f64,
    /// `K = k c / W`, frame x (load), y.
    pub k: [[f64; 2]; 2],
    /// `B = b c omega / W`, frame x (load), y.
    pub b: [[f64; 2]; 2],
}

impl ShortBearing {
    pub fn at(eps: f64) -> ShortBearing {
        let e2 = eps * eps;
        let q = 1.0 - e2;
        let pi2 = PI * PI;
        let h0 = 1.0 / (pi2 * q + 16.0 * e2).powf(1.5);
        let sq = q.sqrt();
        // Friswell's frame: u horizontal, v along the load, rotation from u towards v.
        let kuu = 4.0 * h0 * (pi2 * (2.0 - e2) + 16.0 * e2);
        let kuv = h0 * PI * (pi2 * q * q - 16.0 * e2 * e2) / (eps * sq);
        let kvu = -h0 * PI * (pi2 * q * (1.0 + 2.0 * e2) + 32.0 * e2 * (1.0 + e2)) / (eps * sq);
        let kvv = 4.0 * h0 * (pi2 * (1.0 + 2.0 * e2) + 32.0 * e2 * (1.0 + e2) / q);
        let buu = 2.0 * PI * h0 * sq * (pi2 * (1.0 + 2.0 * e2) - 16.0 * e2) / eps;
        let buv = -8.0 * h0 * (pi2 * (1.0 + 2.0 * e2) - 16.0 * e2);
        let bvv = 2.0 * PI * h0 * (pi2 * q * q + 48.0 * e2) / (eps * sq);
        // Mapping to this project's frame (x along the load, y horizontal, rotation from x to
        // y), written once here. tests/data/closed_forms.md: "checked numerically with an independent
        // finite-difference solver at L/D = 0.1, eps = 0.5: Kxx = Kvv, Kyy = Kuu, Kxy = -Kvu,
        // Kyx = -Kuv, Bxx = Bvv, Byy = Buu, Bxy = Byx = -Buv. (With it the closed forms agree
        // in sign with the Lund & Thomsen table: Kxy > 0, Kyx < 0 at moderate eccentricity.)"
        let k = [[kvv, -kvu], [-kuv, kuu]];
        let b = [[bvv, -buv], [-buv, buu]];
        ShortBearing {
            eccentricity: eps,
            ocvirk_number: q * q / (eps * (16.0 * e2 + pi2 * q).sqrt()),
            attitude_deg: (PI * sq).atan2(4.0 * eps).to_degrees(),
            k,
            b,
        }
    }

    /// Raimondi-Boyd / Lund Sommerfeld number for a bearing of this L/D:
    /// `S = (Ss / pi) (D/L)^2` (tests/data/closed_forms.md section 1).
    pub fn sommerfeld(&self, length_to_diameter: f64) -> f64 {
        self.ocvirk_number / PI / (length_to_diameter * length_to_diameter)
    }
}

/// Infinitely long journal bearing, half-Sommerfeld (Gumbel) condition.
/// Source: tests/data/closed_forms.md section 2.
///
/// `W/L = mu omega R (R/c)^2 G(eps)`, `G = 6 eps sqrt(pi^2 - eps^2 (pi^2 - 4)) /
/// ((2 + eps^2)(1 - eps^2))`. With `S = mu N L D (R/c)^2 / W`, `N = omega / (2 pi)` and
/// `D = 2 R`: `S = mu (omega / 2 pi) 2 R (R/c)^2 / (W/L) = 1 / (pi G)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LongBearing {
    pub eccentricity: f64,
    pub sommerfeld: f64,
    /// `tan(phi) = pi sqrt(1 - eps^2) / (2 eps)`.
    pub attitude_deg: f64,
}

impl LongBearing {
    pub fn at(eps: f64) -> LongBearing {
        let e2 = eps * eps;
        let g = 6.0 * eps * (PI * PI - e2 * (PI * PI - 4.0)).sqrt() / ((2.0 + e2) * (1.0 - e2));
        LongBearing {
            eccentricity: eps,
            sommerfeld: 1.0 / (PI * g),
            attitude_deg: (PI * (1.0 - e2).sqrt()).atan2(2.0 * eps).to_degrees(),
        }
    }
}

// ---------------------------------------------------------------------------------------
// Published tables (tests/data/*.csv)
// ---------------------------------------------------------------------------------------

/// One row of Raimondi & Boyd (1958), full 360-degree journal bearing, Swift-Stieber
/// (Reynolds) cavitation. Source: `raimondi_boyd_LD1_inf.csv`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RaimondiBoydRow {
    /// L/D; `f64::INFINITY` for the infinitely long bearing.
    pub length_to_diameter: f64,
    pub eccentricity: f64,
    pub hmin: f64,
    /// `S = (R/c)^2 mu N / P`, `P = W/(L D)`.
    pub sommerfeld: f64,
    pub attitude_deg: f64,
    /// `(R/c) f`.
    pub friction: f64,
    /// `Q / (R c N L)`.
    pub flow_in: f64,
    /// `Qs / Q`.
    pub flow_side: f64,
    /// `P / Pmax`.
    pub mean_over_peak_pressure: f64,
    pub theta_pmax_deg: f64,
    pub theta_p0_deg: f64,
}

/// One row of Lund & Thomsen (1978), two-axial-groove bearing, L/D = 0.5, Swift-Stieber.
/// Source: `lund_thomsen_two_axial_groove_LD05.csv`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LundThomsenRow {
    pub sommerfeld: f64,
    pub eccentricity: f64,
    pub attitude_deg: f64,
    /// The source's flow, pressure and friction-related columns (kept for completeness).
    pub q: f64,
    pub p: f64,
    pub t: f64,
    /// `K = k C / W`.
    pub k: [[f64; 2]; 2],
    /// `B = b C omega / W`.
    pub b: [[f64; 2]; 2],
}

/// A CSV file of numbers with `#` comment lines and one header line.
struct Csv {
    path: String,
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Csv {
    fn read(name: &str) -> Csv {
        let path = format!("{REFERENCES_DIR}/{name}");
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| {
            panic!(
                "reference data {name} not found at {path}: {e} (the published tables are \
                 transcribed into tests/data/ of the repository)"
            )
        });
        let mut lines = text
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty() && !l.starts_with('#'));
        let header: Vec<String> = lines
            .next()
            .unwrap_or_else(|| panic!("{path}: no header line"))
            .split(',')
            .map(|s| s.trim().to_string())
            .collect();
        let rows: Vec<Vec<String>> = lines
            .map(|l| l.split(',').map(|s| s.trim().to_string()).collect())
            .collect();
        for (k, r) in rows.iter().enumerate() {
            assert_eq!(
                r.len(),
                header.len(),
                "{path}: data row {} has {} fields, the header {}",
                k + 1,
                r.len(),
                header.len()
            );
        }
        Csv { path, header, rows }
    }

    /// Value of column `col` in data row `row` (`inf` reads as infinity).
    fn get(&self, row: usize, col: &str) -> f64 {
        let c = self
            .header
            .iter()
            .position(|h| h == col)
            .unwrap_or_else(|| panic!("{}: no column {col:?} in {:?}", self.path, self.header));
        let s = &self.rows[row][c];
        if s.eq_ignore_ascii_case("inf") {
            return f64::INFINITY;
        }
        s.parse()
            .unwrap_or_else(|e| panic!("{}: row {}, column {col}: {s:?}: {e}", self.path, row + 1))
    }
}

/// Every row of Raimondi & Boyd's table (L/D = 1 and infinity).
pub fn raimondi_boyd() -> Vec<RaimondiBoydRow> {
    let t = Csv::read("raimondi_boyd_LD1_inf.csv");
    (0..t.rows.len())
        .map(|r| RaimondiBoydRow {
            length_to_diameter: t.get(r, "L_D"),
            eccentricity: t.get(r, "eps"),
            hmin: t.get(r, "hmin_c"),
            sommerfeld: t.get(r, "S"),
            attitude_deg: t.get(r, "phi_deg"),
            friction: t.get(r, "Rc_f"),
            flow_in: t.get(r, "Q_RcNL"),
            flow_side: t.get(r, "Qs_Q"),
            mean_over_peak_pressure: t.get(r, "P_Pmax"),
            theta_pmax_deg: t.get(r, "theta_pmax_deg"),
            theta_p0_deg: t.get(r, "theta_p0_deg"),
        })
        .collect()
}

/// Every row of Lund & Thomsen's two-axial-groove table (L/D = 0.5).
pub fn lund_thomsen() -> Vec<LundThomsenRow> {
    let t = Csv::read("lund_thomsen_two_axial_groove_LD05.csv");
    (0..t.rows.len())
        .map(|r| LundThomsenRow {
            sommerfeld: t.get(r, "S"),
            eccentricity: t.get(r, "eps"),
            attitude_deg: t.get(r, "phi_deg"),
            q: t.get(r, "Q"),
            p: t.get(r, "P"),
            t: t.get(r, "T"),
            k: [
                [t.get(r, "Kxx"), t.get(r, "Kxy")],
                [t.get(r, "Kyx"), t.get(r, "Kyy")],
            ],
            b: [
                [t.get(r, "Bxx"), t.get(r, "Bxy")],
                [t.get(r, "Byx"), t.get(r, "Byy")],
            ],
        })
        .collect()
}
