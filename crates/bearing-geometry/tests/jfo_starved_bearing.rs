//! A starved two-axial-groove bearing (Lund & Thomsen's, L/D 0.5, ambient grooves) with
//! mass-conserving cavitation: the grooves supply the lands' leading edges with a film
//! fraction below one. Lowering it lowers the load capacity at a given eccentricity and
//! moves the leading edge of the full film downstream, monotonically; full supply is the
//! flooded model; the mass balance holds at every point.
//!
//! Measured at eps = 0.6, 80 x 20 per land: the load falls to 0.9999, 0.989, 0.941, 0.848,
//! 0.645 and 0.430 of the flooded one at film fractions 0.9 to 0.45, and the full film of the
//! loaded land starts 2, 4, 16, 28, 43 and 51 deg after its leading edge (2 deg flooded).
//! At 0.4 no equilibrium with the load along x exists at this eccentricity: over every
//! attitude that carries load (15 to 125 deg) the force points 5 to 74 deg off the load line
//! on the same side.

use bearing_geometry::{GridSpec, JournalBearing, Model};

const ECCENTRICITY: f64 = 0.6;
/// Mass balance of each land, relative (the figure).
const MASS_TOL: f64 = 1e-8;

fn bearing() -> JournalBearing {
    JournalBearing::grooved(0.5, 2, 20.0, 90.0, 0.0, 0.0, 0.5).unwrap()
}

/// Load and the angle (deg from the loaded land's leading edge) where the full film starts on
/// the mid-plane of the loaded land, at the equilibrium for `ECCENTRICITY`.
fn point(m: &Model) -> (f64, f64) {
    let p = m
        .at_eccentricity(ECCENTRICITY, &Default::default())
        .map_err(|e| format!("{e}"))
        .unwrap();
    let films = m.mass_conserving_solve(p.x, p.y, None).unwrap();
    let hmin = |f: &reynolds_core::jfo::JfoSolution| {
        f.film().node.iter().fold(f64::INFINITY, |a, &b| a.min(b))
    };
    for f in &films {
        let mb = f.mass_balance();
        assert!(
            mb.relative_imbalance().abs() < MASS_TOL,
            "imbalance {:.2e}",
            mb.relative_imbalance()
        );
    }
    let loaded = films
        .iter()
        .min_by(|a, b| hmin(a).total_cmp(&hmin(b)))
        .unwrap();
    let g = loaded.grid();
    let i = (1..g.nt()).find(|&i| loaded.p[g.idx(i, 0)] > 0.0).unwrap();
    let start = (g.theta()[i] - g.theta()[0]).to_degrees();
    (p.force[0].hypot(p.force[1]), start)
}

#[test]
fn starving_the_grooves_lowers_the_load_and_delays_the_full_film() {
    let grid = GridSpec::uniform(80, 20);
    let flooded = Model::new_mass_conserving(&bearing(), &grid).unwrap();
    let (w_flooded, s_flooded) = point(&flooded);
    println!("flooded: load {w_flooded:.6}, full film from {s_flooded:.2} deg");
    let mut last = (w_flooded, s_flooded);
    for fraction in [1.0, 0.9, 0.8, 0.7, 0.6, 0.5, 0.45] {
        let m = Model::new_mass_conserving(&bearing(), &grid)
            .unwrap()
            .with_groove_film_fraction(fraction)
            .unwrap();
        let (w, s) = point(&m);
        println!(
            "fraction {fraction}: load {w:.6} ({:.4} of flooded), full film from {s:.2} deg",
            w / w_flooded
        );
        if fraction == 1.0 {
            assert_eq!(
                (w, s),
                (w_flooded, s_flooded),
                "full supply is the flooded model"
            );
        }
        assert!(
            w <= last.0 * (1.0 + 1e-12),
            "load must not rise as the supply falls"
        );
        assert!(s >= last.1, "the full film must not start earlier");
        last = (w, s);
    }
}

/// The harmonic linearization with the cavity's storage
/// (`Model::mass_conserving_harmonic`) against the quasi-static one
/// (`PointSolution::stiffness`, `damping`):
///
/// - Flooded: no film re-forms inside a land, the full film does not see the cavity, and the
///   two are the same (to round-off) at any frequency.
/// - Starved (film fraction 0.6): the loaded land's full film starts 28 deg after its leading
///   edge. Its stiffness tends to the quasi-static one as the frequency goes to zero, while
///   its damping keeps the storage's share.
#[test]
fn harmonic_coefficients_with_storage() {
    let grid = GridSpec::uniform(80, 20);
    let flooded = Model::new_mass_conserving(&bearing(), &grid).unwrap();
    let p = flooded
        .at_eccentricity(ECCENTRICITY, &Default::default())
        .unwrap();
    for omega in [0.5, 1.0, 2.0] {
        let hc = flooded
            .mass_conserving_harmonic(p.x, p.y, omega, None)
            .unwrap();
        let (k, b) = (hc.stiffness, hc.damping);
        let (ek, eb) = (max_rel(&k, &p.stiffness), max_rel(&b, &p.damping));
        println!("flooded, w {omega}: K {ek:.1e}, B {eb:.1e} from quasi-static");
        assert!(ek < 1e-10 && eb < 1e-10);
    }
    let starved = Model::new_mass_conserving(&bearing(), &grid)
        .unwrap()
        .with_groove_film_fraction(0.6)
        .unwrap();
    let p = starved
        .at_eccentricity(ECCENTRICITY, &Default::default())
        .unwrap();
    let mut ek_low = f64::NAN;
    for omega in [1e-4, 0.5, 1.0, 2.0] {
        let hc = starved
            .mass_conserving_harmonic(p.x, p.y, omega, None)
            .unwrap();
        let (k, b) = (hc.stiffness, hc.damping);
        let (ek, eb) = (max_rel(&k, &p.stiffness), max_rel(&b, &p.damping));
        println!(
            "starved 0.6, w {omega}: K {k:.4?} B {b:.4?}; K {ek:.1e}, B {eb:.1e} from quasi-static"
        );
        if omega < 1e-3 {
            ek_low = ek;
            // The storage changes the damping at any frequency (measured: 9.6e-2 relative at
            // 1e-4; the stiffness moves by 5 %, 13 % and 18 % at 0.5, 1 and 2).
            assert!(eb > 1e-3);
        }
    }
    // Z(w) = K_qs + j w (B_qs + storage) + O(w^2): Re Z at w = 1e-4 within O(w^2) of K_qs
    // (measured 2.6e-9).
    assert!(ek_low < 1e-7, "stiffness at w -> 0: {ek_low:.2e}");
}

/// Largest difference of two 2 x 2 matrices relative to the largest entry of the second.
fn max_rel(a: &[[f64; 2]; 2], b: &[[f64; 2]; 2]) -> f64 {
    let scale = b.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut e = 0.0f64;
    for i in 0..2 {
        for j in 0..2 {
            e = e.max((a[i][j] - b[i][j]).abs() / scale);
        }
    }
    e
}
