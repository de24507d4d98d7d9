//! Issue 11, part 1: a tilting-pad bearing without preload, load on pad. Four 80-degree
//! centrally pivoted pads, L/D 0.5, 30 x 30 nodes per pad (configs/tpjb_4pad_lop.toml with
//! `preload = 0`). Its side pads (pivots at 90 and 270 degrees) sit exactly at the
//! loaded/unloaded transition: the journal's approach to them is zero, their films uniform.
//!
//! The checks (docs/tilting-pad-equilibrium.md, "The pad at the transition"):
//!
//! - the preload-0 coefficients are the limit of the preloaded ones as `m -> 0`: they equal
//!   those at `m = 1e-5` within the distance that the limit's rate allows. A loaded side pad
//!   at approach `a = m` balances its moment at a tilt `t ~ sqrt(a)` (a linear wedge has its
//!   centre of pressure at the pad's centre, so the moment comes from the `h^3` variation,
//!   quadratic in `t`), so its linearization departs from the uniform film's by `O(sqrt(m))`;
//!   the other pads' by `O(m)`. With `d(m) = c(m) - c(0)`, `|d(1e-5)| = |c(1e-3) - c(1e-5)|
//!   / 9` for `sqrt(m)`, `/ 99` for `m`: the test allows a quarter, plus `1e-6` of the
//!   matrix's largest entry (the equilibrium tolerance);
//! - the side pads get the same unloaded flag, and linearizations that map onto each other by
//!   the half turn that maps one pad onto the other;
//! - the coefficients are continuous over the load: the side pads' contribution, the only one
//!   to the y-direction terms without preload (a massless pad on a rigid pivot acts along its
//!   pivot line only), does not depend on the load at all;
//! - the static stiffness `kxx`, `kyx` against central differences of the nonlinear
//!   equilibrium (journal moved, every pad re-balanced by the nested iteration's root
//!   searches).

use bearing_geometry::{
    GridSpec, NewtonOptions, Pivot, Reduced, TiltingPadBearing, TiltingPadModel, TiltingPadSolution,
};
use reynolds_core::Cavitation;
use std::f64::consts::PI;

const SOMMERFELD: [f64; 6] = [3.0, 2.0, 1.0, 0.5, 0.25, 0.1];
const FREQUENCY: [f64; 3] = [0.5, 1.0, 2.0];

fn model(preload: f64) -> TiltingPadModel {
    let b = TiltingPadBearing::equal_pads(0.5, 4, 80.0, 0.5, preload, 0.0, Pivot::Rigid, 0.0, 0.0)
        .unwrap();
    TiltingPadModel::new(&b, &GridSpec::uniform(30, 30), Cavitation::SwiftStieber).unwrap()
}

/// Tight enough that a side pad at `a = 1e-5` is resolved at the heaviest load (its moment
/// is of order `a` times the tilt stiffness scale, against the tolerance times the load; at
/// 1e-7, S = 0.1, the moment of any tilt between the symmetric film and the root is below
/// the tolerance).
fn opts() -> NewtonOptions {
    NewtonOptions {
        tolerance: 1e-9,
        max_iterations: 100,
        ..NewtonOptions::default()
    }
}

fn solve(m: &TiltingPadModel, s: f64) -> TiltingPadSolution {
    m.at_sommerfeld(s, &opts())
        .unwrap_or_else(|e| panic!("preload {:?}, S {s}: {e}", m.bearing().pads[0].preload))
}

/// The table's coefficients (`K / W`, `B / W`) at every frequency ratio.
fn table(sol: &TiltingPadSolution, s: f64) -> Vec<Reduced> {
    let w = 2.0 / (PI * s);
    FREQUENCY
        .iter()
        .map(|&f| {
            let r = sol.reduced(f);
            let g = |m: [[f64; 2]; 2]| m.map(|row| row.map(|v| v / w));
            Reduced {
                k: g(r.k),
                b: g(r.b),
            }
        })
        .collect()
}

fn largest(m: &[[f64; 2]; 2]) -> f64 {
    m.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()))
}

#[test]
fn zero_preload_is_the_limit_of_small_preload() {
    let (m0, m5, m3) = (model(0.0), model(1e-5), model(1e-3));
    for s in SOMMERFELD {
        let (c0, c5, c3) = (
            table(&solve(&m0, s), s),
            table(&solve(&m5, s), s),
            table(&solve(&m3, s), s),
        );
        for (f, ((z, a), b)) in FREQUENCY.iter().zip(c0.iter().zip(&c5).zip(&c3)) {
            for (what, mz, ma, mb) in [("k", &z.k, &a.k, &b.k), ("b", &z.b, &a.b, &b.b)] {
                let scale = largest(ma);
                for i in 0..2 {
                    for j in 0..2 {
                        let tol = 0.25 * (mb[i][j] - ma[i][j]).abs() + 1e-6 * scale;
                        assert!(
                            (mz[i][j] - ma[i][j]).abs() <= tol,
                            "S {s}, w {f}: {what}{i}{j} = {} at m = 0, {} at 1e-5, {} at 1e-3",
                            mz[i][j],
                            ma[i][j],
                            mb[i][j]
                        );
                    }
                }
            }
        }
    }
}

/// Pads 2 and 4 (pivots 90 and 270 degrees) map onto each other by the half turn
/// `(x, y) -> (-x, -y)`, tilts unchanged: with the same film in each pad's frame, the
/// journal-pad terms of their film matrices change sign, the pad-pad terms are equal.
fn assert_half_turn(sol: &TiltingPadSolution, s: f64) {
    let (d2, d4) = (3, 5);
    for (what, m) in [("K", &sol.film_stiffness), ("B", &sol.film_damping)] {
        let scale = m.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let pairs = [
            (m[(d2, d2)], m[(d4, d4)]),
            (m[(0, d2)], -m[(0, d4)]),
            (m[(1, d2)], -m[(1, d4)]),
            (m[(d2, 0)], -m[(d4, 0)]),
            (m[(d2, 1)], -m[(d4, 1)]),
        ];
        for (k, (p2, p4)) in pairs.iter().enumerate() {
            assert!(
                (p2 - p4).abs() <= 1e-9 * scale,
                "S {s}: {what} pair {k}: pad 2 {p2}, pad 4 {p4}"
            );
        }
    }
}

#[test]
fn side_pads_are_treated_alike_and_the_load_does_not_change_them() {
    let m0 = model(0.0);
    let mut cyy: Vec<[f64; 3]> = Vec::new();
    for s in SOMMERFELD {
        let sol = solve(&m0, s);
        assert!(!sol.nested_fallback, "S {s}: nested fallback");
        let u = sol.unloaded_pads();
        assert_eq!(u[1], u[3], "S {s}: side pads flagged {u:?}");
        assert!(
            u[1],
            "S {s}: side pads at the transition not flagged: {u:?}"
        );
        assert!(!u[0], "S {s}: lower pad unloaded: {u:?}");
        assert_half_turn(&sol, s);
        // Solver units: the y-direction terms are the side pads' alone.
        let r: Vec<Reduced> = FREQUENCY.iter().map(|&f| sol.reduced(f)).collect();
        for (f, rr) in FREQUENCY.iter().zip(&r) {
            let scale = largest(&rr.k);
            assert!(
                rr.k[1][1].abs() <= 1e-9 * scale,
                "S {s} w {f}: kyy {}",
                rr.k[1][1]
            );
        }
        cyy.push([r[0].b[1][1], r[1].b[1][1], r[2].b[1][1]]);
    }
    for (s, c) in SOMMERFELD.iter().zip(&cyy) {
        for k in 0..3 {
            assert!(
                (c[k] - cyy[0][k]).abs() <= 1e-9 * cyy[0][k].abs().max(cyy[0][2]),
                "S {s}: cyy {:?} against {:?} at S {}",
                c,
                cyy[0],
                SOMMERFELD[0]
            );
        }
    }
}

/// Central differences of the film force with every pad re-balanced (nested 1-D root
/// searches, independent of the coupled iteration) against the reduced stiffness at zero
/// frequency. Step 1e-5 C: the lower pad's force is smooth there (its rupture boundary moves
/// by less than a node); the side pads follow a journal motion along x by their tilt alone,
/// staying uniform. Tolerance 1e-3 of `kxx` (the differences' truncation, and the nested
/// search's pad balance, to 1e-6 of the load; measured: 6e-8 and 4e-8 of `kxx`).
#[test]
fn static_stiffness_matches_the_rebalanced_force() {
    let m0 = model(0.0);
    for s in [3.0, 0.5] {
        let sol = solve(&m0, s);
        let w = sol.load();
        let h = 1e-5;
        let force = |dx: f64| {
            let (f, res) = m0
                .force_with_pads_in_equilibrium(sol.x + dx, sol.y, w, 1e-9)
                .unwrap();
            assert!(res < 1e-6, "pads not balanced: {res}");
            f
        };
        let (fp, fm) = (force(h), force(-h));
        let r = sol.reduced(0.0);
        let kxx = -(fp[0] - fm[0]) / (2.0 * h);
        let kyx = -(fp[1] - fm[1]) / (2.0 * h);
        let tol = 1e-3 * r.k[0][0].abs();
        assert!(
            (kxx - r.k[0][0]).abs() <= tol,
            "S {s}: kxx {kxx} vs {}",
            r.k[0][0]
        );
        assert!(
            (kyx - r.k[1][0]).abs() <= tol,
            "S {s}: kyx {kyx} vs {}",
            r.k[1][0]
        );
    }
}
