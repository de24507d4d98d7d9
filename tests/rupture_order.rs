//! Grid convergence of the Swift-Stieber coefficients with the sub-cell rupture boundary
//! (issue 11, part 3; `reynolds_core` module `solve::rupture`, docs/rupture-boundary.md).
//!
//! The sub-cell boundary is off by default (`reynolds_core::LcpOptions::subcell_rupture`);
//! these tests switch it on through `reynolds_core::with_subcell_rupture_default`. The
//! cut-volume boundary (`LcpOptions::cut_volume_rupture`, off by default) is measured by the
//! ignored [`least_squares_order_study`] with `LS_METHOD=cut` and by
//! [`cut_volume_equilibrium_probe`].
//!
//! Two-axial-groove bearings (20-degree grooves centred at 90 and 270 deg, ambient groove
//! pressure, the bearing of Lund & Thomsen 1978), heavily loaded (S <= 0.2), equilibrium for
//! the load on grids of 40 x 20, 80 x 40 and 160 x 80 nodes per land. For every coefficient
//! (Kxx .. Byy) and the static quantities (eccentricity, attitude, friction, inlet flow) the
//! observed order `p = log2(|f40 - f80| / |f80 - f160|)` is printed and, for the static
//! quantities, asserted >= [`MIN_ORDER`] (see [`check_row`]); the 40 x 20 coefficient is checked
//! against the Richardson extrapolation of the two fine grids (second order assumed, the
//! order observed) within [`COARSE_REL_TOL`] or [`COARSE_ABS_TOL`] of its matrix's largest
//! entry.
//!
//! Run with `cargo test --release -p bearing-tables --test rupture_order -- --nocapture` to see
//! the table. The full table over every heavily loaded row of both L/D (and a 320 x 160
//! reference) and the least-squares order study over eight grids against a 640 x 320
//! reference ([`least_squares_order_study`], the measure docs/rupture-boundary.md reports) are
//! `#[ignore]`d for time.

mod common;

use bearing_geometry::{GridSpec, JournalBearing, Model};
use common::{max_abs, Checks};
use reynolds_core::{
    cut_volume_statistics_on_this_thread, with_cut_volume_rupture_default,
    with_subcell_rupture_default, Cavitation,
};

/// The rupture boundary of a solve.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Method {
    /// The first cavitated node (the default).
    FirstOrder,
    /// The second round's sub-cell ghost values (`LcpOptions::subcell_rupture`).
    Subcell,
    /// Cut control volumes (`LcpOptions::cut_volume_rupture`).
    CutVolume,
}

/// [`Method`] of the order study's second mode (`LS_METHOD=cut`: cut volumes; otherwise
/// the sub-cell boundary).
fn study_method() -> Method {
    match std::env::var("LS_METHOD").as_deref() {
        Ok("cut") => Method::CutVolume,
        _ => Method::Subcell,
    }
}

/// Observed order to reach: the scheme is second order; 1.8 allows for the pre-asymptotic
/// range (the figure).
const MIN_ORDER: f64 = 1.8;
/// 40 x 20 error against the grid-converged value: 1 % (the figure) ...
const COARSE_REL_TOL: f64 = 0.01;
/// ... or 0.1 % of the largest coefficient of its matrix (K or B) for small entries.
const COARSE_ABS_TOL: f64 = 0.001;
/// A coefficient whose 40/80 difference is below this fraction of its matrix's largest
/// entry is converged already: its order is not asserted (its differences are at the level
/// where the equilibrium tolerance and roundoff decide them), the coarse-grid rule is.
const NEGLIGIBLE: f64 = 1e-4;

const NAMES: [&str; 12] = [
    "eps", "att_deg", "friction", "flow_in", "kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy",
];

/// The quantities of one equilibrium, in the order of [`NAMES`], with the sub-cell rupture
/// boundary or without (`subcell`).
fn quantities(ld: f64, s: f64, nt: usize, nz: usize, subcell: bool) -> [f64; 12] {
    let method = if subcell {
        Method::Subcell
    } else {
        Method::FirstOrder
    };
    quantities_with(ld, s, nt, nz, method)
}

/// [`quantities`] with any [`Method`].
fn quantities_with(ld: f64, s: f64, nt: usize, nz: usize, method: Method) -> [f64; 12] {
    let b = JournalBearing::grooved(ld, 2, 20.0, 90.0, 0.0, 0.0, 0.5).expect("bearing");
    let m = Model::new(&b, &GridSpec::uniform(nt, nz), Cavitation::SwiftStieber).expect("model");
    let d = with_subcell_rupture_default(method == Method::Subcell, || {
        with_cut_volume_rupture_default(method == Method::CutVolume, || {
            m.at_sommerfeld(s, &Default::default())
        })
    })
    .expect("equilibrium")
    .dimensionless();
    [
        d.eccentricity,
        d.attitude_deg,
        d.friction,
        d.flow_in,
        d.k[0][0],
        d.k[0][1],
        d.k[1][0],
        d.k[1][1],
        d.c[0][0],
        d.c[0][1],
        d.c[1][0],
        d.c[1][1],
    ]
}

/// [`quantities`], NaN (and a message) where the equilibrium fails.
fn try_quantities(ld: f64, s: f64, nt: usize, nz: usize, method: Method) -> [f64; 12] {
    std::panic::catch_unwind(|| quantities_with(ld, s, nt, nz, method)).unwrap_or_else(|_| {
        eprintln!("FAILED: L/D {ld} S {s} {nt} x {nz} {method:?}");
        [f64::NAN; 12]
    })
}

/// Scale of quantity `q` for the negligible and small-entry rules: the largest entry of its
/// matrix for a coefficient, its own magnitude for a static quantity.
fn scale(f: &[f64; 12], q: usize) -> f64 {
    let m = |o: usize| max_abs(&[[f[o], f[o + 1]], [f[o + 2], f[o + 3]]]);
    match q {
        4..=7 => m(4),
        8..=11 => m(8),
        _ => f[q].abs(),
    }
}

/// What [`check_row`] asserts: the observed order of the static quantities (eccentricity,
/// attitude, friction; the inlet flow, first order from the edge-face flux, is printed only)
/// and the 40 x 20 accuracy of the coefficients. The observed orders of the coefficients are
/// printed, not asserted: they do not reach [`MIN_ORDER`] everywhere (docs/rupture-boundary.md).
fn check_row(
    checks: &mut Checks,
    ld: f64,
    s: f64,
    base: (usize, usize),
    subcell: bool,
    reference: Option<[f64; 12]>,
) {
    let f: Vec<[f64; 12]> = (0..3)
        .map(|k| quantities(ld, s, base.0 << k, base.1 << k, subcell))
        .collect();
    eprintln!(
        "L/D {ld}, S {s}, sub-cell {subcell}: {} x {} .. {} x {}",
        base.0,
        base.1,
        base.0 << 2,
        base.1 << 2
    );
    for q in 0..12 {
        let (d1, d2) = ((f[0][q] - f[1][q]).abs(), (f[1][q] - f[2][q]).abs());
        let p = (d1 / d2).log2();
        let sc = scale(&f[2], q);
        // Grid-converged value: Richardson from the two fine grids with order 2, or the
        // reference solve when given.
        let conv = reference.map_or(f[2][q] + (f[2][q] - f[1][q]) / 3.0, |r| r[q]);
        let err = (f[0][q] - conv) / conv.abs();
        eprintln!(
            "  {:>8}: {:>10.5} {:>10.5} {:>10.5}  order {:>5.2}  coarse err {:>+7.3} %  conv {:.5}",
            NAMES[q],
            f[0][q],
            f[1][q],
            f[2][q],
            p,
            100.0 * err,
            conv
        );
        let label = format!("L/D {ld}, S {s}, {}", NAMES[q]);
        if q < 3 && d1 > NEGLIGIBLE * sc {
            checks.in_range(
                p,
                MIN_ORDER,
                f64::INFINITY,
                &format!("{label}: observed order"),
            );
        }
        if q >= 4 {
            checks.close(
                f[0][q],
                conv,
                COARSE_REL_TOL,
                COARSE_ABS_TOL * sc,
                &format!("{label}: {} x {} against converged", base.0, base.1),
            );
        }
    }
}

/// The heavily loaded rows the issue names, with the sub-cell rupture boundary: L/D 1 at
/// S = 0.108 (without it Bxy is 2.7 % and Byy 2.5 % off at 40 x 20) and Lund & Thomsen's L/D
/// 0.5 row S = 0.151; three grids, 40 x 20 to 160 x 80 nodes per land. Asserted: the static
/// quantities converge at order >= [`MIN_ORDER`], and every coefficient at 40 x 20 is within
/// [`COARSE_REL_TOL`] of the Richardson value of the two fine grids or within
/// [`COARSE_ABS_TOL`] of its matrix's largest entry.
#[test]
fn heavily_loaded_two_groove_rows_with_subcell_rupture() {
    let mut checks = Checks::new();
    check_row(&mut checks, 1.0, 0.108, (40, 20), true, None);
    check_row(&mut checks, 0.5, 0.151, (40, 20), true, None);
    checks.finish("sub-cell rupture");
}

/// The same rows without the sub-cell boundary (the default), for comparison: printed
/// (informational; the 40 x 20 rule fails for Bxy and Byy at L/D 1).
#[test]
#[ignore]
fn heavily_loaded_two_groove_rows_first_order_boundary() {
    let mut checks = Checks::informational();
    check_row(&mut checks, 1.0, 0.108, (40, 20), false, None);
    check_row(&mut checks, 0.5, 0.151, (40, 20), false, None);
    checks.finish("first-order rupture boundary");
}

/// Every heavily loaded row of Lund & Thomsen's L/D 0.5 table (S <= 0.2) and the same S at
/// L/D 1, three grids, against 320 x 160 solves, with and without the sub-cell boundary (slow;
/// the table of docs/rupture-boundary.md).
#[test]
#[ignore]
fn full_table_heavily_loaded_rows() {
    let mut checks = Checks::informational();
    for ld in [0.5, 1.0] {
        for s in [0.194, 0.151, 0.116, 0.086, 0.042] {
            for subcell in [false, true] {
                let r = quantities(ld, s, 320, 160, subcell);
                check_row(&mut checks, ld, s, (40, 20), subcell, Some(r));
            }
        }
    }
    checks.finish("sub-cell rupture: full table");
}

/// Cost of the sub-cell boundary per equilibrium point (printed; the machine is shared, so
/// nothing is asserted): Lund & Thomsen's bearing, L/D 0.5, 40 x 20 nodes per land, the
/// heavily loaded Sommerfeld numbers, each solved `REPS` times with and without, alternating.
/// The static force along a line of journal positions, with and without the sub-cell
/// boundary (printed, informational): two-groove bearing, L/D 0.5, 20 x 10 nodes per land,
/// from the equilibrium at S = 0.086 in steps of 2e-4 along x. The largest second difference
/// of the force against the median one shows a jump where a node changes side: the
/// first-order boundary's force is continuous (a kink), the sub-cell force jumps
/// (docs/rupture-boundary.md, "Why it is not the default").
#[test]
#[ignore]
fn force_along_a_line_across_set_changes() {
    let b = JournalBearing::grooved(0.5, 2, 20.0, 90.0, 0.0, 0.0, 0.5).expect("bearing");
    let m = Model::new(&b, &GridSpec::uniform(20, 10), Cavitation::SwiftStieber).expect("model");
    let e = m.at_sommerfeld(0.086, &Default::default()).expect("eq");
    for on in [false, true] {
        let f: Vec<[f64; 2]> = (-40..=40)
            .map(|k| {
                let x = e.x + k as f64 * 2e-4;
                with_subcell_rupture_default(on, || m.at_position(x, e.y, None))
                    .expect("position")
                    .0
                    .force
            })
            .collect();
        let d2: Vec<f64> = (1..f.len() - 1)
            .map(|i| (f[i + 1][0] - 2.0 * f[i][0] + f[i - 1][0]).abs())
            .collect();
        let mut sorted = d2.clone();
        sorted.sort_by(f64::total_cmp);
        let (k, big) = d2
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .expect("points");
        eprintln!(
            "sub-cell {on}: |Fx| {:.4}, largest second difference {big:.3e} at step {} (median {:.3e})",
            f[k + 1][0].abs(),
            k as i64 - 39,
            sorted[sorted.len() / 2]
        );
    }
}

#[test]
#[ignore]
fn cost_per_point() {
    const REPS: usize = 20;
    let b = JournalBearing::grooved(0.5, 2, 20.0, 90.0, 0.0, 0.0, 0.5).expect("bearing");
    let m = Model::new(&b, &GridSpec::uniform(40, 20), Cavitation::SwiftStieber).expect("model");
    let ss = [0.194, 0.151, 0.133, 0.116, 0.086, 0.042];
    let mut t = [0.0f64; 2];
    for on in [false, true] {
        let f0 = reynolds_core::factorizations_on_this_thread();
        for &s in &ss {
            with_subcell_rupture_default(on, || m.at_sommerfeld(s, &Default::default()))
                .expect("equilibrium");
        }
        let f1 = reynolds_core::factorizations_on_this_thread();
        eprintln!(
            "sub-cell {on}: {:.1} factorizations per point (all grids)",
            (f1 - f0) as f64 / ss.len() as f64
        );
    }
    for _ in 0..REPS {
        for (k, on) in [false, true].into_iter().enumerate() {
            let start = std::time::Instant::now();
            for &s in &ss {
                with_subcell_rupture_default(on, || m.at_sommerfeld(s, &Default::default()))
                    .expect("equilibrium");
            }
            t[k] += start.elapsed().as_secs_f64();
        }
    }
    let per = |v: f64| 1e3 * v / (REPS * ss.len()) as f64;
    eprintln!(
        "per point: first-order boundary {:.3} ms, sub-cell {:.3} ms ({:+.1} %)",
        per(t[0]),
        per(t[1]),
        100.0 * (t[1] / t[0] - 1.0)
    );
}

/// The perturbation stiffness with the sub-cell boundary against central differences of the
/// static force (`Model::at_position` at x +- h, y +- h, h = 1e-4 C, the static solutions
/// with the same sub-cell ghost values): two-axial-groove bearing, L/D 1, journal at
/// (0.55, 0.35), 40 x 20 and 80 x 40 nodes per land. The two differ at the order of the
/// discretization (the central difference sees the boundary move by whole nodes only where
/// a node changes side, and the ghost values' own dependence on the pressures), so the
/// tolerance is [`FD_TOL`] (0.3 %, three times the largest difference measured) of the matrix's largest entry, and the difference must shrink
/// with the grid.
const FD_TOL: f64 = 0.003;
#[test]
fn subcell_stiffness_matches_central_differences() {
    let b = JournalBearing::grooved(1.0, 2, 20.0, 90.0, 0.0, 0.0, 0.5).expect("bearing");
    let (x, y, h) = (0.55, 0.35, 1e-4);
    let mut checks = Checks::new();
    let mut errs = Vec::new();
    for (nt, nz) in [(40, 20), (80, 40)] {
        let m = Model::new(&b, &GridSpec::uniform(nt, nz), Cavitation::SwiftStieber).unwrap();
        let at = |x: f64, y: f64| {
            with_subcell_rupture_default(true, || m.at_position(x, y, None))
                .expect("solve")
                .0
        };
        let k = at(x, y).stiffness;
        let (xp, xm, yp, ym) = (at(x + h, y), at(x - h, y), at(x, y + h), at(x, y - h));
        let fd: [[f64; 2]; 2] = std::array::from_fn(|i| {
            [
                -(xp.force[i] - xm.force[i]) / (2.0 * h),
                -(yp.force[i] - ym.force[i]) / (2.0 * h),
            ]
        });
        let scale = max_abs(&fd);
        let mut e = 0.0f64;
        for i in 0..2 {
            for j in 0..2 {
                e = e.max((k[i][j] - fd[i][j]).abs() / scale);
                checks.close(
                    k[i][j],
                    fd[i][j],
                    0.0,
                    FD_TOL * scale,
                    &format!("{nt} x {nz}: K[{i}][{j}] perturbation vs central difference"),
                );
            }
        }
        errs.push(e);
    }
    eprintln!("largest difference / largest entry: {errs:?}");
    checks.in_range(errs[1], 0.0, errs[0], "difference shrinks with the grid");
    checks.finish("sub-cell stiffness vs central differences");
}

/// Grids of the least-squares order study: 20 x 10 to 226 x 113 nodes per land in steps of
/// sqrt(2).
const LS_GRIDS: [(usize, usize); 8] = [
    (20, 10),
    (28, 14),
    (40, 20),
    (57, 28),
    (80, 40),
    (113, 57),
    (160, 80),
    (226, 113),
];
/// Reference grid of the order study, and the grid that estimates the reference's own error
/// (`|f_ref - f_mid| / 3`, second order from the mid grid to the reference).
const LS_REF: (usize, usize) = (640, 320);
const LS_MID: (usize, usize) = (320, 160);
/// An error enters the fit only when it exceeds this multiple of the reference's estimated
/// error (and of roundoff-level noise, [`NEGLIGIBLE`] x 0.01 of the matrix's largest entry).
const LS_MARGIN: f64 = 5.0;

/// Least-squares slope of `log|e|` against `log h` (`h = 1 / nt`) over the points given.
fn ls_slope(pts: &[(f64, f64)]) -> f64 {
    let n = pts.len() as f64;
    let (mx, my) = pts
        .iter()
        .fold((0.0, 0.0), |(a, b), &(x, y)| (a + x / n, b + y / n));
    let sxy: f64 = pts.iter().map(|&(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = pts.iter().map(|&(x, _)| (x - mx).powi(2)).sum();
    sxy / sxx
}

/// Per quantity: the least-squares order over [`LS_GRIDS`] against the reference (NaN when
/// fewer than 3 errors are usable) and the number of grids used, and the 40 x 20 error
/// (relative to the reference value, and relative to the matrix's largest entry).
fn ls_study(ld: f64, s: f64, method: Method, reference: &[f64; 12], mid: &[f64; 12]) {
    let before = cut_volume_statistics_on_this_thread();
    let f: Vec<[f64; 12]> = LS_GRIDS
        .iter()
        .map(|&(nt, nz)| try_quantities(ld, s, nt, nz, method))
        .collect();
    let after = cut_volume_statistics_on_this_thread();
    let stats: Vec<u64> = after.iter().zip(&before).map(|(a, b)| a - b).collect();
    let mut line = format!("LS L/D {ld} S {s} {method:?}:");
    if method == Method::CutVolume {
        line += &format!(
            " [cut-volume solves {}, fallbacks grid {} topology {} newton {}]",
            stats[0], stats[1], stats[2], stats[3]
        );
    }
    let mut coarse = String::from("    40x20 err % (of value / of matrix max):");
    for q in 0..12 {
        let sc = scale(reference, q);
        let ref_err = (reference[q] - mid[q]).abs() / 3.0;
        let floor = (LS_MARGIN * ref_err).max(1e-6 * sc);
        let pts: Vec<(f64, f64)> = LS_GRIDS
            .iter()
            .zip(&f)
            .filter(|(_, fh)| (fh[q] - reference[q]).abs() > floor)
            .map(|(&(nt, _), fh)| ((1.0 / nt as f64).ln(), (fh[q] - reference[q]).abs().ln()))
            .collect();
        let p = if pts.len() >= 3 {
            ls_slope(&pts)
        } else {
            f64::NAN
        };
        if std::env::var("LS_VERBOSE").is_ok() {
            let e: Vec<String> = f
                .iter()
                .map(|fh| format!("{:+.2e}", (fh[q] - reference[q]) / sc))
                .collect();
            eprintln!(
                "  L/D {ld} S {s} {} {method:?} err/scale: {} (ref err {:.1e})",
                NAMES[q],
                e.join(" "),
                ref_err / sc
            );
        }
        line += &format!(" {}={:.2}({})", NAMES[q], p, pts.len());
        let e = f[2][q] - reference[q];
        coarse += &format!(
            " {}={:+.2}/{:+.3}",
            NAMES[q],
            100.0 * e / reference[q].abs(),
            100.0 * e / sc
        );
    }
    eprintln!("{line}\n{coarse}");
}

/// The least-squares order study of docs/rupture-boundary.md: for every heavily loaded row
/// (S <= 0.2) of the two-groove bearing at L/D 0.5 and 1, the slope of `log|f_h - f_ref|`
/// over [`LS_GRIDS`] against a 640 x 320 sub-cell reference, restricted to errors above
/// [`LS_MARGIN`] times the reference's own estimated error; with and without the sub-cell
/// boundary. Printed (slow: about ten minutes on a shared machine).
#[test]
#[ignore]
fn least_squares_order_study() {
    let only: Option<Vec<f64>> = std::env::var("LS_ROWS")
        .ok()
        .map(|v| v.split(',').map(|x| x.parse().expect("LS_ROWS")).collect());
    let rows: Vec<(f64, f64)> = [0.5, 1.0]
        .iter()
        .flat_map(|&ld| [0.194, 0.151, 0.116, 0.086, 0.042].map(|s| (ld, s)))
        .filter(|&(ld, s)| {
            only.as_ref()
                .is_none_or(|o| o.chunks(2).any(|c| c == [ld, s]))
        })
        .collect();
    let threads: usize = std::env::var("LS_THREADS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1);
    let chunks: Vec<Vec<(f64, f64)>> = (0..threads)
        .map(|k| rows.iter().copied().skip(k).step_by(threads).collect())
        .collect();
    std::thread::scope(|sc| {
        for chunk in &chunks {
            sc.spawn(move || {
                for &(ld, s) in chunk {
                    let method = study_method();
                    // `LS_REF_NT=n`: an n x n/2 reference and an n/2 x n/4 middle grid (for
                    // the reference's error estimate) instead of 640 x 320 and 320 x 160.
                    let (rg, mg) = match std::env::var("LS_REF_NT") {
                        Ok(v) => {
                            let n: usize = v.parse().expect("LS_REF_NT");
                            ((n, n / 2), (n / 2, n / 4))
                        }
                        Err(_) => (LS_REF, LS_MID),
                    };
                    let r = quantities_with(ld, s, rg.0, rg.1, method);
                    let m = quantities_with(ld, s, mg.0, mg.1, method);
                    eprintln!("REF L/D {ld} S {s} {method:?}: {r:?}\nMID {m:?}");
                    let modes = if std::env::var("LS_SUBCELL_ONLY").is_ok() {
                        vec![method]
                    } else {
                        vec![Method::FirstOrder, method]
                    };
                    for mode in modes {
                        ls_study(ld, s, mode, &r, &m);
                    }
                }
            });
        }
    });
}

/// Damping symmetry with the sub-cell boundary. B of a Swift-Stieber film is symmetric in the
/// continuum (PHYSICS.md: the perturbation operator is symmetric definite); the sub-cell
/// boundary's extension of the perturbation to the `t > 1` nodes weights the velocity source
/// and the force integral differently, so the discrete B is not exactly symmetric
/// (docs/rupture-boundary.md). The asymmetry is a discretization error and must vanish with
/// the grid: at 160 x 80 it is asserted below [`SUBCELL_ASYMMETRY_TOL`] of the largest |B|
/// and at least 4 times (first order from 40 x 20) smaller than at 40 x 20, at the journal
/// positions of `damping_is_symmetric_swift_stieber` (tests/validation.rs), two-groove L/D
/// 0.5 and plain L/D 1 bearings. Measured: 40 x 20 0.09 % to 2.0 % (plain L/D 1 at
/// (0.6, 0.5)), 160 x 80 below 0.02 %.
const SUBCELL_ASYMMETRY_TOL: f64 = 0.001;
#[test]
fn subcell_damping_asymmetry_shrinks_with_the_grid() {
    let plain = JournalBearing::plain(1.0).expect("bearing");
    let grooved = JournalBearing::grooved(0.5, 2, 20.0, 90.0, 0.0, 0.0, 0.5).expect("bearing");
    let mut checks = Checks::new();
    for (name, b) in [("plain L/D 1", &plain), ("two-groove L/D 0.5", &grooved)] {
        for (x, y) in [(0.3, 0.4), (0.6, 0.5)] {
            let asym: Vec<f64> = [(40, 20), (160, 80)]
                .iter()
                .map(|&(nt, nz)| {
                    let m = Model::new(b, &GridSpec::uniform(nt, nz), Cavitation::SwiftStieber)
                        .expect("model");
                    let d = with_subcell_rupture_default(true, || m.at_position(x, y, None))
                        .expect("solve")
                        .0
                        .damping;
                    (d[0][1] - d[1][0]).abs() / max_abs(&d)
                })
                .collect();
            eprintln!(
                "{name} at ({x}, {y}): |Bxy - Byx| / max|B| = {:.2e}, {:.2e} (40x20, 160x80)",
                asym[0], asym[1]
            );
            let label = format!("{name} at ({x}, {y})");
            checks.in_range(
                asym[1],
                0.0,
                SUBCELL_ASYMMETRY_TOL,
                &format!("{label}: 160 x 80 asymmetry"),
            );
            checks.in_range(
                asym[1],
                0.0,
                asym[0] / 4.0,
                &format!("{label}: asymmetry shrinks at least 4 times"),
            );
        }
    }
    checks.finish("sub-cell damping asymmetry");
}

/// Probe: one equilibrium per grid with the cut-volume boundary (L/D 1 S 0.108 and L/D 0.5
/// S 0.151), its quantities, fallbacks and time beside the first-order boundary.
#[test]
#[ignore]
fn cut_volume_equilibrium_probe() {
    for (ld, s) in [(1.0, 0.108), (0.5, 0.151)] {
        let grids: Vec<(usize, usize)> = match std::env::var("PROBE_NT") {
            Ok(v) => v
                .split(',')
                .map(|x| x.parse::<usize>().expect("PROBE_NT"))
                .map(|n| (n, n / 2))
                .collect(),
            Err(_) => vec![(20, 10), (40, 20), (80, 40)],
        };
        for (nt, nz) in grids {
            for method in [Method::FirstOrder, Method::CutVolume] {
                let before = cut_volume_statistics_on_this_thread();
                let t0 = std::time::Instant::now();
                let q = try_quantities(ld, s, nt, nz, method);
                let dt = t0.elapsed().as_secs_f64() * 1e3;
                let after = cut_volume_statistics_on_this_thread();
                let st: Vec<u64> = after.iter().zip(&before).map(|(a, b)| a - b).collect();
                let txt: Vec<String> = (0..12)
                    .map(|k| format!("{}={:.5}", NAMES[k], q[k]))
                    .collect();
                eprintln!(
                    "L/D {ld} S {s} {nt}x{nz} {method:?} ({dt:.1} ms, stats {st:?}): {}",
                    txt.join(" ")
                );
            }
        }
    }
}
