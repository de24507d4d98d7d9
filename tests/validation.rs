//! Validation of the solver against closed forms and published tables (STYLE.md point 9):
//! each test names its source, writes out the frame mapping it needs, and holds a tolerance
//! that the source supports, in a named constant whose comment says why. Regression goldens
//! live elsewhere (`tests/cli.rs`, `tables/golden/`).
//!
//! Run with `cargo test -p bearing-tables --test validation` (add `-- --nocapture` to see
//! every comparison; each check prints `ok` or `FAIL` with both numbers). The reference data
//! is read from `tests/data/` (see `common::REFERENCES_DIR`).
//!
//! Frame (DESIGN.md): x along the static load (downward), y horizontal, the journal rotating
//! from x towards y. Solver units (`PointSolution::force`, `stiffness`, `damping`): pressure
//! `p C^2 / (mu Omega R^2)`, lengths in C, areas in `dtheta dzbar`.

mod common;

use bearing_geometry::{GridSpec, JournalBearing, Model, PointSolution};
use common::{
    assert_close, lund_thomsen, max_abs, max_abs_diff, raimondi_boyd, rel_err, Checks, LongBearing,
    RaimondiBoydRow, ShortBearing,
};
use reynolds_core::grid::Grid;
use reynolds_core::{integrate, Cavitation, Edges, Reynolds};

// ---------------------------------------------------------------------------------------
// Tolerances (one named constant per quantity and source; the tests' doc comments say why)
// ---------------------------------------------------------------------------------------

/// Short bearing at L/D = 0.05: the closed forms hold as L/D -> 0 with an O((L/D)^2) error,
/// well under 1 % at L/D = 0.05; 3 % (the figure) leaves room for the grid error of
/// the Gumbel cut, which is first order in the circumferential spacing.
const SHORT_COEFF_TOL: f64 = 0.03;
/// Short bearing at L/D = 0.05, Sommerfeld number: same reasoning as the coefficients; the
/// nodal (trapezoid) quadrature of the parabolic axial profile adds dz^2/4 (dz the axial
/// spacing in zbar), 0.5 % with 15 nodes.
const SHORT_SOMMERFELD_TOL: f64 = 0.03;
/// Short bearing at L/D = 0.05, attitude angle (deg): about 3 % of the angles tested
/// (39 to 68 deg) rounded down; the measured error is ~0.1 deg.
const SHORT_ATTITUDE_TOL_DEG: f64 = 1.0;

/// Long bearing (L/D = 400 standing for infinity), Sommerfeld number and attitude: the
/// issue's 2 %; the end leakage of a finite bearing costs O(D/L), ~0.25 % at L/D = 400.
const LONG_TOL: f64 = 0.02;

/// Raimondi & Boyd: S is printed to 3 significant figures, from their 1958 relaxation
/// (finite-difference) solution; the issue allows 3 %.
const RB_SOMMERFELD_TOL: f64 = 0.03;
/// Raimondi & Boyd attitude, eps >= 0.6: 1.5 deg (the figure).
const RB_ATTITUDE_TOL_DEG: f64 = 1.5;
/// Raimondi & Boyd attitude, eps < 0.6: computed minus printed must lie in this window. The
/// issue's note: the printed attitudes lie below modern finite-difference solutions at light
/// load (an independent solver gives 77.7 vs 74.0 deg at eps = 0.2 and 65.1 vs 63.1 deg at
/// eps = 0.4, L/D = 1), so the window is skewed upwards.
const RB_ATTITUDE_WINDOW_DEG: (f64, f64) = (-1.0, 4.5);
/// Raimondi & Boyd friction variable (R/C) f: 4 % (the figure; PHYSICS.md measured
/// 1 to 3 % with the full Couette shear counted over the cavitated zone).
const RB_FRICTION_TOL: f64 = 0.04;
/// Raimondi & Boyd inlet flow Q/(R C N L): 8 % (the figure).
const RB_FLOW_TOL: f64 = 0.08;
/// Raimondi & Boyd side-flow ratio Qs/Q: 0.06 absolute (the figure; the ratio runs
/// from 0 to 1 and is printed to 2 or 3 decimals).
const RB_SIDE_FLOW_ABS: f64 = 0.06;
/// Raimondi & Boyd P/Pmax: 5 % (the figure; a peak is grid-sensitive).
const RB_PEAK_TOL: f64 = 0.05;

/// Lund & Thomsen: eps is printed to 3 decimals; 0.01 absolute (the figure).
const LT_ECCENTRICITY_ABS: f64 = 0.01;
/// Lund & Thomsen attitude: 1 deg (the figure).
const LT_ATTITUDE_TOL_DEG: f64 = 1.0;
/// Lund & Thomsen coefficients: 4 % or 0.05 absolute, whichever is larger (the issue's
/// figure; the table prints 2 decimals, so small entries are known to +-0.005 only, and the
/// 40 x 20 grid per land is the table's own resolution).
const LT_COEFF_TOL: f64 = 0.04;
const LT_COEFF_ABS: f64 = 0.05;

/// Observed order of the Gumbel load: the scheme is second order (face-centred
/// conductances, nodal quadrature); 1.8 allows for the pre-asymptotic range.
const GUMBEL_MIN_ORDER: f64 = 1.8;

/// Perturbation stiffness against central differences of the force: 1 % (the issue's
/// figure), of each entry or of the matrix's largest entry, whichever is larger. The
/// central difference with h = 1e-5 C has a truncation error ~h^2 and the Gumbel cut moves
/// by a fraction of a node, both far below 1 %.
const FD_STIFFNESS_TOL: f64 = 0.01;
const FD_STEP: f64 = 1e-5;

/// Damping symmetry, 1e-6 of the largest |B| (the figure): with Swift-Stieber the
/// velocity responses solve one SPD system on the full-film set with right-hand sides
/// `12 n_j dA` and are integrated over that same set, so `Bxy = Byx` up to round-off.
const DAMPING_SYMMETRY_TOL: f64 = 1e-6;

/// Mass conservation of the discrete flows in a full film: the fluxes are the solver's own
/// face fluxes, so the balance is exact up to round-off; 1e-10 of the inflow.
const MASS_BALANCE_TOL: f64 = 1e-10;

// ---------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------

fn model(bearing: &JournalBearing, grid: GridSpec, cavitation: Cavitation) -> Model {
    Model::new(bearing, &grid, cavitation).expect("model")
}

/// Axial grid for a very long bearing standing for L/D = infinity: the end boundary layers
/// are ~D/L thick in zbar, so the nodes are clustered towards the ends
/// (`Nodes::clustered`, beta = 10: end cells ~1e-4 in zbar against ~0.5 in the middle,
/// where the pressure does not vary axially).
const LONG_LD: f64 = 400.0;
fn long_grid() -> GridSpec {
    GridSpec {
        axial_clustering: 10.0,
        ..GridSpec::uniform(144, 21)
    }
}

/// Short-bearing error of K and B: the largest difference over the 8 coefficients over the
/// largest |coefficient| of the closed form.
fn coeff_error(k: &[[f64; 2]; 2], b: &[[f64; 2]; 2], sb: &ShortBearing) -> f64 {
    let scale = max_abs(&sb.k).max(max_abs(&sb.b));
    max_abs_diff(k, &sb.k).max(max_abs_diff(b, &sb.b)) / scale
}

// ---------------------------------------------------------------------------------------
// 0. The closed forms as transcribed
// ---------------------------------------------------------------------------------------

/// The transcription of the short-bearing closed forms (`common::ShortBearing`) against the
/// sample values tabulated in tests/data/closed_forms.md section 1 (computed there from the same
/// formulas, printed to 3 decimals, so 2e-3 absolute). Checks the frame mapping too:
/// Kxx = Kvv, Kyy = Kuu, Kxy = -Kvu, Kyx = -Kuv, Bxx = Bvv, Byy = Buu, Bxy = Byx = -Buv.
#[test]
fn closed_forms_reproduce_their_tabulated_samples() {
    // eps, Ss, phi, Kuu, Kuv, Kvu, Kvv, Buu, Buv, Bvv (tests/data/closed_forms.md, section 1).
    let samples = [
        [
            0.1, 3.1101, 82.71, 2.531, 9.758, -10.381, 1.328, 19.790, -2.532, 20.487,
        ],
        [
            0.3, 0.8551, 68.18, 2.413, 2.625, -4.482, 1.795, 6.061, -2.427, 8.153,
        ],
        [
            0.5, 0.3332, 53.68, 2.210, 0.858, -3.977, 2.923, 3.054, -2.245, 6.615,
        ],
        [
            0.7, 0.1036, 38.70, 1.970, -0.173, -4.535, 5.659, 1.624, -2.027, 7.099,
        ],
        [
            0.9, 0.0104, 20.83, 1.729, -1.421, -7.264, 19.096, 0.687, -1.806, 10.998,
        ],
    ];
    const PRINTED: f64 = 2e-3;
    for s in samples {
        let sb = ShortBearing::at(s[0]);
        let e = s[0];
        assert_close(sb.ocvirk_number, s[1], 0.0, 2e-4, &format!("Ss at eps {e}"));
        assert_close(sb.attitude_deg, s[2], 0.0, 0.01, &format!("phi at eps {e}"));
        let pairs = [
            (sb.k[1][1], s[3], "Kyy = Kuu"),
            (sb.k[1][0], -s[4], "Kyx = -Kuv"),
            (sb.k[0][1], -s[5], "Kxy = -Kvu"),
            (sb.k[0][0], s[6], "Kxx = Kvv"),
            (sb.b[1][1], s[7], "Byy = Buu"),
            (sb.b[0][1], -s[8], "Bxy = -Buv"),
            (sb.b[1][0], -s[8], "Byx = -Buv"),
            (sb.b[0][0], s[9], "Bxx = Bvv"),
        ];
        for (got, want, what) in pairs {
            assert_close(got, want, 0.0, PRINTED, &format!("{what} at eps {e}"));
        }
    }
}

// ---------------------------------------------------------------------------------------
// 1. Short bearing
// ---------------------------------------------------------------------------------------

/// Short (Ocvirk) bearing, tests/data/closed_forms.md section 1 (Friswell et al. 2010, section 5.5):
/// plain 360-degree bearing, Gumbel (half-Sommerfeld) condition, prescribed eccentricity
/// eps = 0.3, 0.5, 0.7. As L/D goes 0.25, 0.1, 0.05 the error of K and B (largest
/// difference over the 8 coefficients over the largest |coefficient|), of S (via
/// S = (Ss/pi)(D/L)^2) and of the attitude angle must fall, and at L/D = 0.05 lie within
/// [`SHORT_COEFF_TOL`], [`SHORT_SOMMERFELD_TOL`] and [`SHORT_ATTITUDE_TOL_DEG`].
///
/// Grid 720 x 15 (circumferential x axial, over 360 deg): the Gumbel perturbation fields
/// are cut where the linear pressure changes sign, an error first order in the
/// circumferential spacing. At 144 x 31 it is about 1 % of K and B at L/D = 0.05 and hides
/// the O((L/D)^2) fall of the short-bearing error between L/D = 0.1 and 0.05 (at eps = 0.3
/// the error rises from 0.7 % to 0.8 %); at 720 nodes it is 0.1 to 0.2 %. The axial pressure
/// profile is nearly parabolic, so 15 axial nodes suffice.
#[test]
fn short_bearing_gumbel_approaches_ocvirk_closed_forms() {
    let lds = [0.25, 0.1, 0.05];
    let grid = GridSpec::uniform(720, 15);
    let models: Vec<Model> = lds
        .iter()
        .map(|&ld| {
            model(
                &JournalBearing::plain(ld).unwrap(),
                grid,
                Cavitation::Gumbel,
            )
        })
        .collect();
    let mut checks = Checks::new();
    for eps in [0.3, 0.5, 0.7] {
        let sb = ShortBearing::at(eps);
        let mut errs = Vec::new();
        for (m, &ld) in models.iter().zip(&lds) {
            let d = m
                .at_eccentricity(eps, &Default::default())
                .expect("equilibrium")
                .dimensionless();
            let e = (
                coeff_error(&d.k, &d.c, &sb),
                rel_err(d.sommerfeld, sb.sommerfeld(ld)),
                (d.attitude_deg - sb.attitude_deg).abs(),
            );
            eprintln!(
                "short bearing eps {eps} L/D {ld}: K,B error {:.3} %, S {:.5} vs {:.5} ({:.3} %), \
                 phi {:.3} vs {:.3} deg",
                100.0 * e.0,
                d.sommerfeld,
                sb.sommerfeld(ld),
                100.0 * e.1,
                d.attitude_deg,
                sb.attitude_deg
            );
            errs.push(e);
        }
        for w in 0..2 {
            let (a, b) = (errs[w], errs[w + 1]);
            let (l0, l1) = (lds[w], lds[w + 1]);
            checks.record(
                b.0 < a.0,
                format!(
                    "eps {eps}: K,B error falls from L/D {l0} to {l1}: {:.3} % -> {:.3} %",
                    100.0 * a.0,
                    100.0 * b.0
                ),
            );
            checks.record(
                b.1 < a.1,
                format!(
                    "eps {eps}: S error falls from L/D {l0} to {l1}: {:.3} % -> {:.3} %",
                    100.0 * a.1,
                    100.0 * b.1
                ),
            );
            checks.record(
                b.2 < a.2,
                format!(
                    "eps {eps}: attitude error falls from L/D {l0} to {l1}: {:.3} -> {:.3} deg",
                    a.2, b.2
                ),
            );
        }
        let last = errs[2];
        checks.in_range(
            last.0,
            0.0,
            SHORT_COEFF_TOL,
            &format!("eps {eps}, L/D 0.05: K,B error (fraction of the largest)"),
        );
        checks.in_range(
            last.1,
            0.0,
            SHORT_SOMMERFELD_TOL,
            &format!("eps {eps}, L/D 0.05: S relative error"),
        );
        checks.in_range(
            last.2,
            0.0,
            SHORT_ATTITUDE_TOL_DEG,
            &format!("eps {eps}, L/D 0.05: attitude error (deg)"),
        );
    }
    checks.finish("short bearing");
}

// ---------------------------------------------------------------------------------------
// 2. Long bearing
// ---------------------------------------------------------------------------------------

/// Infinitely long bearing, half-Sommerfeld, tests/data/closed_forms.md section 2: a plain bearing of
/// L/D = 400 with ends clustered ([`long_grid`]), Gumbel, prescribed eccentricity, reproduces
/// `S = 1 / (pi G(eps))` (derived in `common::LongBearing` from the closed-form W/L and
/// S = mu N L D (R/C)^2 / W) and `tan(phi) = pi sqrt(1 - eps^2) / (2 eps)` within
/// [`LONG_TOL`] (the 2 %).
#[test]
fn long_bearing_gumbel_matches_closed_form_load_and_attitude() {
    let m = model(
        &JournalBearing::plain(LONG_LD).unwrap(),
        long_grid(),
        Cavitation::Gumbel,
    );
    let mut checks = Checks::new();
    for eps in [0.2, 0.4, 0.6, 0.8] {
        let lb = LongBearing::at(eps);
        let d = m
            .at_eccentricity(eps, &Default::default())
            .expect("equilibrium")
            .dimensionless();
        checks.close(
            d.sommerfeld,
            lb.sommerfeld,
            LONG_TOL,
            0.0,
            &format!("long bearing eps {eps}: S"),
        );
        checks.close(
            d.attitude_deg,
            lb.attitude_deg,
            LONG_TOL,
            0.0,
            &format!("long bearing eps {eps}: attitude (deg)"),
        );
    }
    checks.finish("long bearing");
}

// ---------------------------------------------------------------------------------------
// 3. Raimondi & Boyd
// ---------------------------------------------------------------------------------------

/// What a table row of this code gives for a Raimondi-Boyd row: S, attitude, (R/C) f,
/// Q/(RCNL), Qs/Q and P/Pmax.
struct RbComputed {
    sommerfeld: f64,
    attitude_deg: f64,
    friction: f64,
    flow_in: f64,
    flow_side: f64,
    mean_over_peak: f64,
}

fn rb_computed(p: &PointSolution) -> RbComputed {
    let d = p.dimensionless();
    RbComputed {
        sommerfeld: d.sommerfeld,
        attitude_deg: d.attitude_deg,
        friction: d.friction,
        flow_in: d.flow_in,
        flow_side: d.flow_side,
        // pmax = p_max L D / W, so P/Pmax = (W / (L D)) / p_max = 1 / pmax.
        mean_over_peak: 1.0 / d.pmax,
    }
}

/// Compare one computed row with the printed one, with the tolerances above.
fn rb_check(checks: &mut Checks, c: &RbComputed, r: &RaimondiBoydRow, label: &str) {
    let e = r.eccentricity;
    let w = |q: &str| format!("{label} eps {e}: {q}");
    checks.close(c.sommerfeld, r.sommerfeld, RB_SOMMERFELD_TOL, 0.0, &w("S"));
    if e >= 0.6 {
        checks.close(
            c.attitude_deg,
            r.attitude_deg,
            0.0,
            RB_ATTITUDE_TOL_DEG,
            &w("attitude (deg)"),
        );
    } else {
        let (lo, hi) = RB_ATTITUDE_WINDOW_DEG;
        checks.in_range(
            c.attitude_deg - r.attitude_deg,
            lo,
            hi,
            &w(&format!(
                "attitude computed - printed ({:.3} - {:.2}) (deg)",
                c.attitude_deg, r.attitude_deg
            )),
        );
    }
    checks.close(c.friction, r.friction, RB_FRICTION_TOL, 0.0, &w("(R/C) f"));
    checks.close(c.flow_in, r.flow_in, RB_FLOW_TOL, 0.0, &w("Q/(RCNL)"));
    checks.close(c.flow_side, r.flow_side, 0.0, RB_SIDE_FLOW_ABS, &w("Qs/Q"));
    checks.close(
        c.mean_over_peak,
        r.mean_over_peak_pressure,
        RB_PEAK_TOL,
        0.0,
        &w("P/Pmax"),
    );
}

/// Rows the issue asks for: eps = 0.2 to 0.9. Skipped, as outside that range: eps = 0.1
/// (the lightest load; the attitude window was established from an independent
/// solver at eps = 0.2 and 0.4 only) and eps = 0.97 (h_min = 0.03 C, beyond the range the
/// issue validates). They are computed and printed as `info` lines, not asserted.
fn rb_asserted(r: &RaimondiBoydRow) -> bool {
    (0.2..=0.9).contains(&r.eccentricity)
}

/// Raimondi & Boyd (1958), full 360-degree bearing, L/D = 1 (144 x 41 nodes over 360 deg)
/// and infinity (L/D = 400 with clustered ends, [`long_grid`]), Swift-Stieber, prescribed
/// eccentricity, against `raimondi_boyd_LD1_inf.csv` with the tolerances `RB_*` above (the
/// issue's figures). Raimondi and Boyd's film starts at ambient pressure at the section of
/// largest film, where their lubricant enters: that is `bearing.inlet = "max-film"`
/// (`JournalBearing::plain_max_film_inlet`). The periodic 360-degree film (no inlet) is a
/// different bearing: at L/D = 1 it gives attitudes 2 to 4 deg larger at light load (77.7
/// against 74.0 deg at eps = 0.2, the "modern solution" of the note) and Q/(RCNL)
/// 8 to 10 % larger at eps 0.8 to 0.9; at very large L/D its Swift-Stieber pressure, with no
/// datum but the distant ends, floats towards the full-Sommerfeld solution (attitude -> 90
/// deg). It is not compared with this table.
#[test]
fn raimondi_boyd_max_film_inlet() {
    let mut checks = Checks::new();
    let mut info = Checks::informational();
    for (ld_table, ld_model, grid) in [
        (1.0, 1.0, GridSpec::uniform(144, 41)),
        (f64::INFINITY, LONG_LD, long_grid()),
    ] {
        let label = format!("Raimondi-Boyd L/D {ld_table} (max-film inlet)");
        let b = JournalBearing::plain_max_film_inlet(ld_model).unwrap();
        let m = model(&b, grid, Cavitation::SwiftStieber);
        for r in raimondi_boyd()
            .iter()
            .filter(|r| r.length_to_diameter == ld_table)
        {
            let p = m
                .at_eccentricity(r.eccentricity, &Default::default())
                .unwrap_or_else(|e| panic!("{label} eps {}: {e}", r.eccentricity));
            let c = rb_computed(&p);
            if rb_asserted(r) {
                rb_check(&mut checks, &c, r, &label);
            } else {
                rb_check(&mut info, &c, r, &label);
            }
        }
    }
    checks.finish("Raimondi-Boyd, max-film inlet");
}

// ---------------------------------------------------------------------------------------
// 4. Lund & Thomsen
// ---------------------------------------------------------------------------------------

/// Lund & Thomsen (1978), two-axial-groove bearing, L/D = 0.5, Swift-Stieber
/// (`lund_thomsen_two_axial_groove_LD05.csv`): two 20-degree grooves centred at 90 and 270
/// deg, ambient groove pressure, 160 x 40 nodes per land, equilibrium for each printed S
/// with eps >= 0.1 (the range; the first row, eps = 0.071, is printed for
/// information only). Tolerances [`LT_ECCENTRICITY_ABS`], [`LT_ATTITUDE_TOL_DEG`],
/// [`LT_COEFF_TOL`] or [`LT_COEFF_ABS`] (the figures). The table uses the frame of
/// this project, so no mapping is needed.
///
/// Grid: the coefficients carry a first-order error of the discrete rupture boundary (the
/// perturbation pressures vanish on cavitated nodes, and the boundary moves by whole nodes
/// from one load to the next). At 40 x 20 per land it reaches about 4 % of Bxy at
/// S = 0.086 (1.865 against 1.79); at 160 x 40 and 320 x 40 it is below 1 % (1.794, 1.805).
#[test]
fn lund_thomsen_two_axial_groove_ld05() {
    let b = JournalBearing::grooved(0.5, 2, 20.0, 90.0, 0.0, 0.0, 0.5).unwrap();
    let m = model(&b, GridSpec::uniform(160, 40), Cavitation::SwiftStieber);
    let mut checks = Checks::new();
    let mut info = Checks::informational();
    let names = [["xx", "xy"], ["yx", "yy"]];
    for r in lund_thomsen() {
        let s = r.sommerfeld;
        let c = if r.eccentricity >= 0.1 {
            &mut checks
        } else {
            &mut info
        };
        let d = match m.at_sommerfeld(s, &Default::default()) {
            Ok(p) => p.dimensionless(),
            Err(e) => {
                c.record(false, format!("Lund-Thomsen S {s}: no equilibrium: {e}"));
                continue;
            }
        };
        c.close(
            d.eccentricity,
            r.eccentricity,
            0.0,
            LT_ECCENTRICITY_ABS,
            &format!("Lund-Thomsen S {s}: eps"),
        );
        c.close(
            d.attitude_deg,
            r.attitude_deg,
            0.0,
            LT_ATTITUDE_TOL_DEG,
            &format!("Lund-Thomsen S {s}: attitude (deg)"),
        );
        for (i, row) in names.iter().enumerate() {
            for (j, n) in row.iter().enumerate() {
                c.close(
                    d.k[i][j],
                    r.k[i][j],
                    LT_COEFF_TOL,
                    LT_COEFF_ABS,
                    &format!("Lund-Thomsen S {s}: K{n}"),
                );
                c.close(
                    d.c[i][j],
                    r.b[i][j],
                    LT_COEFF_TOL,
                    LT_COEFF_ABS,
                    &format!("Lund-Thomsen S {s}: B{n}"),
                );
            }
        }
    }
    checks.finish("Lund-Thomsen");
}

// ---------------------------------------------------------------------------------------
// 5. Grid convergence
// ---------------------------------------------------------------------------------------

/// Observed order `p = log2((F1 - F2) / (F2 - F3))` of three grids, each halving the
/// spacing of the previous one.
fn observed_order(f: &[f64]) -> f64 {
    ((f[0] - f[1]) / (f[1] - f[2])).log2()
}

/// Load |F| of the plain L/D = 1 bearing with the journal at (0.5, 0) on grids doubling in
/// both directions (36 x 11, 72 x 21, 144 x 41, 288 x 81).
fn loads(cavitation: Cavitation) -> Vec<f64> {
    let b = JournalBearing::plain(1.0).unwrap();
    [(36, 11), (72, 21), (144, 41), (288, 81)]
        .iter()
        .map(|&(nt, nz)| {
            let (p, _) = model(&b, GridSpec::uniform(nt, nz), cavitation)
                .at_position(0.5, 0.0, None)
                .expect("solve");
            p.force[0].hypot(p.force[1])
        })
        .collect()
}

/// Grid convergence (STYLE.md point 8): the plain bearing, L/D = 1, journal at eps = 0.5
/// along x, Gumbel, on four grids doubling in both directions. The observed order of the
/// load |F| (Richardson, `p = log2((F1 - F2)/(F2 - F3))`, on the three finest grids) must be
/// at least [`GUMBEL_MIN_ORDER`]; the scheme is second order.
///
/// The Gumbel kink is clean here: with the journal along x the linear (full-Sommerfeld)
/// pressure is odd about the line of centres, so it changes sign exactly at the largest and
/// the smallest film (theta = 180 and 0 deg), which are nodes of every grid of this family
/// (nodes at 360 k / nt deg, nt even), so the cut sits at the same place relative to the
/// cells on every grid. The quadrature error of the cut then scales with the cell size squared like the
/// rest. The Swift-Stieber order is printed, and only asserted positive (its rupture
/// boundary crosses control volumes at no fixed fraction of a cell).
#[test]
fn grid_convergence_observed_order() {
    let g = loads(Cavitation::Gumbel);
    let s = loads(Cavitation::SwiftStieber);
    let pg = [observed_order(&g[0..3]), observed_order(&g[1..4])];
    let ps = [observed_order(&s[0..3]), observed_order(&s[1..4])];
    eprintln!("Gumbel load on 36x11 .. 288x81: {g:?}");
    eprintln!(
        "Gumbel observed order (coarse triple, fine triple): {:.3}, {:.3}",
        pg[0], pg[1]
    );
    eprintln!("Swift-Stieber load on 36x11 .. 288x81: {s:?}");
    eprintln!(
        "Swift-Stieber observed order (coarse triple, fine triple): {:.3}, {:.3}",
        ps[0], ps[1]
    );
    let mut checks = Checks::new();
    checks.in_range(
        pg[1],
        GUMBEL_MIN_ORDER,
        f64::INFINITY,
        "Gumbel observed order of |F| (72x21, 144x41, 288x81)",
    );
    checks.in_range(
        ps[1],
        1e-12,
        f64::INFINITY,
        "Swift-Stieber observed order of |F| (72x21, 144x41, 288x81)",
    );
    checks.finish("grid convergence");
}

// ---------------------------------------------------------------------------------------
// 6. Consistency of the perturbation solution
// ---------------------------------------------------------------------------------------

/// Central differences of the static force, `K_fd[i][j] = -(F_i(q + h e_j) - F_i(q - h e_j))
/// / (2h)`, solver units.
fn fd_stiffness(m: &Model, x: f64, y: f64, h: f64) -> [[f64; 2]; 2] {
    let f = |x: f64, y: f64| m.at_position(x, y, None).expect("solve").0.force;
    let (xp, xm) = (f(x + h, y), f(x - h, y));
    let (yp, ym) = (f(x, y + h), f(x, y - h));
    let mut k = [[0.0; 2]; 2];
    for i in 0..2 {
        k[i][0] = -(xp[i] - xm[i]) / (2.0 * h);
        k[i][1] = -(yp[i] - ym[i]) / (2.0 * h);
    }
    k
}

fn check_fd_stiffness(label: &str, m: &Model, x: f64, y: f64) {
    let (p, _) = m.at_position(x, y, None).expect("solve");
    let fd = fd_stiffness(m, x, y, FD_STEP);
    let floor = FD_STIFFNESS_TOL * max_abs(&fd);
    let mut checks = Checks::new();
    for (i, row) in fd.iter().enumerate() {
        for (j, &want) in row.iter().enumerate() {
            checks.close(
                p.stiffness[i][j],
                want,
                FD_STIFFNESS_TOL,
                floor,
                &format!("{label}: K[{i}][{j}] perturbation vs central difference"),
            );
        }
    }
    checks.finish(label);
}

/// Lund's perturbation stiffness (`PointSolution::stiffness`) equals central differences of
/// the static force (`Model::at_position` at x +- h, y +- h) within [`FD_STIFFNESS_TOL`]:
/// plain bearing, L/D = 1, Gumbel, 72 x 21 nodes, journal at (0.3, 0.4) (eps = 0.5, off the
/// grid's symmetry lines). Source: PHYSICS.md, "Forces and dynamic coefficients". The
/// periodic 360-degree grid is fixed in the bearing, so both sides see the same discrete
/// problem.
#[test]
fn stiffness_equals_finite_difference_plain_gumbel() {
    let b = JournalBearing::plain(1.0).unwrap();
    let m = model(&b, GridSpec::uniform(72, 21), Cavitation::Gumbel);
    check_fd_stiffness("plain L/D 1, Gumbel", &m, 0.3, 0.4);
}

/// As [`stiffness_equals_finite_difference_plain_gumbel`], for the two-axial-groove bearing
/// of Lund & Thomsen (L/D = 0.5, 40 x 20 nodes per land), Gumbel, journal at (0.4, 0.3).
#[test]
fn stiffness_equals_finite_difference_grooved_gumbel() {
    let b = JournalBearing::grooved(0.5, 2, 20.0, 90.0, 0.0, 0.0, 0.5).unwrap();
    let m = model(&b, GridSpec::uniform(40, 20), Cavitation::Gumbel);
    check_fd_stiffness("two-axial-groove L/D 0.5, Gumbel", &m, 0.4, 0.3);
}

fn check_damping_symmetry(cavitation: Cavitation) {
    let plain = JournalBearing::plain(1.0).unwrap();
    let grooved = JournalBearing::grooved(0.5, 2, 20.0, 90.0, 0.0, 0.0, 0.5).unwrap();
    let mut checks = Checks::new();
    for (name, b, grid) in [
        ("plain L/D 1", &plain, GridSpec::uniform(72, 21)),
        (
            "two-axial-groove L/D 0.5",
            &grooved,
            GridSpec::uniform(40, 20),
        ),
    ] {
        let m = model(b, grid, cavitation);
        for (x, y) in [(0.3, 0.4), (0.6, 0.5)] {
            let (p, _) = m.at_position(x, y, None).expect("solve");
            let d = p.damping;
            checks.close(
                d[0][1],
                d[1][0],
                0.0,
                DAMPING_SYMMETRY_TOL * max_abs(&d),
                &format!("{name}, {cavitation:?}, journal at ({x}, {y}): Bxy vs Byx"),
            );
        }
    }
    checks.finish(&format!("damping symmetry, {cavitation:?}"));
}

/// The damping matrix is symmetric, Bxy = Byx, to [`DAMPING_SYMMETRY_TOL`] relative
/// (PHYSICS.md: with an incompressible fluid and Dirichlet edges the perturbation operator is
/// symmetric definite and so is B): Swift-Stieber, plain and grooved bearings, two journal
/// positions each. (A finite-difference check of the damping through a squeeze velocity is
/// not possible with the public API, which has no film velocity input: skipped.) The Gumbel
/// condition is not tested: its velocity responses are solved over the whole film and
/// integrated only where the linear pressure is positive, which breaks the symmetry (by 10
/// to 80 % at L/D = 0.5 to 1, measured); the short-bearing test checks the Gumbel damping
/// against the closed forms, where B is symmetric because the short-bearing pressure is
/// local in theta.
#[test]
fn damping_is_symmetric_swift_stieber() {
    check_damping_symmetry(Cavitation::SwiftStieber);
}

// ---------------------------------------------------------------------------------------
// 7. Mass conservation of the discrete flows (reynolds-core)
// ---------------------------------------------------------------------------------------

/// reynolds-core: in a full film the discrete flows conserve mass (the module docs of
/// `reynolds_core::integrate` and `assembly` claim it cell by cell). A converging wedge
/// `h = 2 - theta` on a pad theta in [0, 1] rad, (D/L)^2 = 1, 41 x 21 nodes, ambient edges,
/// Gumbel solve: the pressure is positive at every interior node (checked), so the film is
/// full and `leading_edge_inflow - trailing_edge_outflow - side flows = 0` to
/// [`MASS_BALANCE_TOL`] of the inflow. The balance of the interior control volumes alone
/// (the circumferential flows without the two end rows' Couette flow) is printed as a
/// diagnostic.
#[test]
fn discrete_flows_conserve_mass_in_full_film() {
    let a = 1.0;
    let solver = Reynolds::new(Grid::uniform_pad(0.0, 1.0, 41, 21).unwrap(), a).unwrap();
    let g = solver.grid();
    let h = g.sample(&|t, _| 2.0 - t);
    let sol = solver
        .solve(&h, Cavitation::Gumbel, &Edges::ambient(), None)
        .expect("solve");
    let (nt, nz) = (g.nt(), g.nz());
    let interior_min = (1..nz - 1)
        .flat_map(|j| (1..nt - 1).map(move |i| (i, j)))
        .map(|(i, j)| sol.p[g.idx(i, j)])
        .fold(f64::INFINITY, f64::min);
    assert!(
        interior_min > 0.0,
        "the wedge film must be full: smallest interior pressure {interior_min:e}"
    );
    let qin = integrate::leading_edge_inflow(g, &h, &sol.p);
    let qout = integrate::trailing_edge_outflow(g, &h, &sol.p);
    let [lo, hi] = integrate::side_flow(g, &h, &sol.p, a);
    let residual = qin - qout - lo - hi;
    // Diagnostic: the end rows (zbar = -1, 1) carry Couette flow h/2 in their half volumes in
    // `theta_flow`; `side_flow` counts its change along theta as leaving through the ends.
    let nft = g.n_theta_faces();
    let end_rows: f64 = [0, nz - 1]
        .iter()
        .map(|&j| 0.5 * g.dz(j) * (h.face_t[j * nft] - h.face_t[nft - 1 + j * nft]))
        .sum();
    eprintln!(
        "wedge: inflow {qin:.12}, outflow {qout:.12}, side flows {lo:.12} + {hi:.12}, \
         residual {residual:.3e} ({:.3e} of inflow); end-row Couette imbalance {end_rows:.12}, \
         interior-volume residual {:.3e}",
        residual / qin,
        residual - end_rows
    );
    let mut checks = Checks::new();
    checks.close(
        qin - qout,
        lo + hi,
        0.0,
        MASS_BALANCE_TOL * qin,
        "wedge: inflow - outflow vs side flows (integrate::leading_edge_inflow, trailing_edge_outflow, side_flow)",
    );
    checks.finish("mass conservation");
}
