//! Mass-conserving (JFO) cavitation on Lund & Thomsen's (1978) flooded two-axial-groove
//! bearing of `tests/validation.rs` (L/D = 0.5, two 20-degree grooves centred at 90 and
//! 270 deg, ambient groove pressure), against Swift-Stieber.
//!
//! - The loaded land (280 to 80 deg, the smallest film inside it) has one cavity, from the
//!   rupture after the smallest film to the trailing groove, with no reformation inside the
//!   land. There JFO and Swift-Stieber are the same problem (both put `p = dp/dn = 0` at
//!   rupture, and the cavity's film fraction never feeds a full film again), so the discrete
//!   pressures must agree to the discretization error.
//! - The unloaded land (100 to 260 deg) diverges from its leading groove to the largest film
//!   and converges after it. Swift-Stieber re-forms a full film with a pressure hump in the
//!   converging tail out of nothing; JFO carries the groove's oil through the cavity at film
//!   fraction `h_lead / h` and (here) never fills the gap again, so that land carries no
//!   pressure. That difference is physical, not a discretization error: it stays the same
//!   on every grid and moves the equilibrium (measured below).

use bearing_geometry::{GridSpec, JournalBearing, Land, Layout, Model};
use reynolds_core::grid::{Grid, Nodes};
use reynolds_core::jfo::{Jfo, JfoOptions, Supply};
use reynolds_core::{Cavitation, Edges, Reynolds};

/// Loaded land, JFO against Swift-Stieber pressures (and perturbation pressures) at the same
/// journal position, relative to the peak: measured 1e-15 to 1e-14 (identical partitions and
/// equations) on 40 x 11 to 160 x 41.
const LOADED_LAND_TOL: f64 = 1e-10;
/// Mass balance of each land (supply = side leakage + what leaves the land), relative.
const MASS_TOL: f64 = 1e-8;

fn bearing() -> JournalBearing {
    JournalBearing::grooved(0.5, 2, 20.0, 90.0, 0.0, 0.0, 0.5).unwrap()
}

fn lands() -> Vec<Land> {
    match bearing().layout {
        Layout::Lands(l) => l,
        _ => unreachable!(),
    }
}

/// The journal position of the Swift-Stieber equilibrium at S = 0.5 (40 x 20 per land).
fn position() -> (f64, f64) {
    let m = Model::new(
        &bearing(),
        &GridSpec::uniform(40, 20),
        Cavitation::SwiftStieber,
    )
    .unwrap();
    let p = m.at_sommerfeld(0.5, &Default::default()).unwrap();
    (p.x, p.y)
}

#[test]
fn loaded_land_jfo_equals_swift_stieber_and_unloaded_land_shows_the_reformation_difference() {
    let (x, y) = position();
    for (nt, nz) in [(40, 11), (80, 21), (160, 41)] {
        for (k, land) in lands().into_iter().enumerate() {
            let grid = Grid::half(
                Nodes::uniform(land.start, land.end, nt).unwrap(),
                Nodes::uniform(0.0, 1.0, nz).unwrap(),
                false,
            )
            .unwrap();
            let solver = Reynolds::new(grid, 4.0).unwrap();
            let h = solver.grid().sample_theta(&|t| land.film(t, x, y));
            let edges = Edges::ambient();
            let ss = solver
                .solve(&h, Cavitation::SwiftStieber, &edges, None)
                .unwrap();
            let jfo = Jfo::new(&solver)
                .unwrap()
                .solve(
                    &h,
                    None,
                    &edges,
                    &Supply::flooded(),
                    None,
                    &JfoOptions::default(),
                )
                .unwrap();
            let g = solver.grid();
            let peak = ss.p.iter().fold(0.0f64, |m, v| m.max(*v));
            let diff =
                ss.p.iter()
                    .zip(&jfo.p)
                    .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
            // Does a cavity re-form inside the land (a row whose film fraction returns to 1
            // before the trailing edge)?
            let mut reforms = false;
            for j in 0..g.nz() - 1 {
                let row: Vec<f64> = (0..g.nt() - 1).map(|i| jfo.theta[g.idx(i, j)]).collect();
                if let Some(first) = row.iter().position(|&t| t < 1.0) {
                    reforms |= row[first..].iter().any(|&t| t >= 1.0);
                }
            }
            let mb = jfo.mass_balance();
            let [fs, fj] = [ss.force(), jfo.force()];
            println!(
                "{nt} x {nz}, land {k}: peak {peak:.4}, max |p_ss - p_jfo| {diff:.3e}, F_ss [{:.5}, {:.5}] F_jfo [{:.5}, {:.5}], JFO {} LU + {} Cholesky, reforms {reforms}, imbalance {:.1e}, carried out {:.4} of {:.4}",
                fs[0], fs[1], fj[0], fj[1], jfo.iterations, jfo.cold_start_factorizations,
                mb.relative_imbalance(), mb.outflow, mb.inflow
            );
            assert!(mb.relative_imbalance().abs() < MASS_TOL);
            assert!(!reforms, "land {k}: a cavity re-forms inside the land");
            let loaded = land.min_film(x, y) <= bearing().min_film(x, y) + 1e-12;
            if loaded {
                assert!(
                    diff <= LOADED_LAND_TOL * peak,
                    "loaded land: {diff} vs peak {peak}"
                );
                // And the linearizations: Lund's (zero perturbation on the cavitated nodes)
                // and JFO's (the cavity's film fraction moves, but feeds no full film).
                let dh = [g.sample_theta(&|t| -t.cos()), g.sample_theta(&|t| -t.sin())];
                let ps = ss.perturb(&[&dh[0], &dh[1]]).unwrap();
                let pj = jfo.perturb(&[&dh[0], &dh[1]]).unwrap();
                for (a, b) in ps.iter().zip(&pj) {
                    for (u, v) in [
                        (&a.displacement, &b.displacement),
                        (&a.velocity, &b.velocity),
                    ] {
                        let scale = u.iter().fold(0.0f64, |m, w| m.max(w.abs()));
                        let d = u
                            .iter()
                            .zip(v)
                            .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()));
                        assert!(
                            d <= LOADED_LAND_TOL * scale,
                            "loaded land perturbation: {d} vs {scale}"
                        );
                    }
                }
            } else {
                // Swift-Stieber's hump in the converging tail; JFO has no pressure there.
                let pj = jfo.p.iter().fold(0.0f64, |m, v| m.max(*v));
                assert!(
                    peak > 0.0 && pj == 0.0,
                    "unloaded land: peaks {peak} / {pj}"
                );
            }
        }
    }
}

/// The equilibria differ by the unloaded land's Swift-Stieber hump: the same amount on every
/// grid (a physical difference, not a discretization error). Measured at S = 0.5: eps
/// 0.5108 / 0.5105, attitude 49.04 / 48.77 deg on 40 x 20 and 0.5102 / 0.5098, 49.10 / 48.83
/// deg on 160 x 80.
#[test]
fn equilibrium_difference_is_grid_independent() {
    let mut d = Vec::new();
    for grid in [GridSpec::uniform(40, 20), GridSpec::uniform(80, 40)] {
        let ss = Model::new(&bearing(), &grid, Cavitation::SwiftStieber).unwrap();
        let jfo = Model::new_mass_conserving(&bearing(), &grid).unwrap();
        let a = ss
            .at_sommerfeld(0.5, &Default::default())
            .unwrap()
            .dimensionless();
        let b = jfo
            .at_sommerfeld(0.5, &Default::default())
            .unwrap()
            .dimensionless();
        println!(
            "{} x {}: eps {:.6} / {:.6}, attitude {:.4} / {:.4}",
            grid.circumferential,
            grid.axial,
            a.eccentricity,
            b.eccentricity,
            a.attitude_deg,
            b.attitude_deg
        );
        d.push(a.attitude_deg - b.attitude_deg);
    }
    // The attitude difference (0.267 and 0.262 deg measured) changes by less than 5 % from one
    // grid to the next, while each model's own attitude moves by 0.04 deg.
    assert!(d[0] > 0.1 && d[1] > 0.1);
    assert!((d[0] - d[1]).abs() < 0.05 * d[0]);
}

/// Every point of a Sommerfeld sweep and an eccentricity sweep (0.1 to 0.9) converges with
/// mass-conserving cavitation, for the two-groove bearing (S 5 to 0.02, 12 points) and the
/// three-lobe bearing of `configs/three_lobe_ld05.toml` (preload 0.5, the load on a lobe;
/// S 5 to 0.25, 8 points: below about 0.2 the journal would leave the assembled clearance,
/// with Swift-Stieber as well), on two grids; each land balances its mass and the
/// active-set iterations stay few (measured: at most 4).
#[test]
fn sweeps_converge() {
    let three_lobe = JournalBearing::grooved(0.5, 3, 20.0, 180.0, 0.0, 0.5, 0.5).unwrap();
    for (name, b, s_min, n) in [
        ("two-groove", bearing(), 0.02, 12),
        ("three-lobe", three_lobe, 0.25, 8),
    ] {
        for grid in [GridSpec::uniform(40, 20), GridSpec::uniform(80, 40)] {
            let m = Model::new_mass_conserving(&b, &grid).unwrap();
            let mut worst = 0usize;
            for k in 0..n {
                let s = 5.0 * (s_min / 5.0f64).powf(k as f64 / (n - 1) as f64);
                let p = m
                    .at_sommerfeld(s, &Default::default())
                    .unwrap_or_else(|e| panic!("{name} S {s}: {e}"));
                for f in m.mass_conserving_solve(p.x, p.y, None).unwrap() {
                    assert!(f.mass_balance().relative_imbalance().abs() < MASS_TOL);
                    worst = worst.max(f.iterations);
                }
            }
            for k in 1..10 {
                let e = 0.1 * k as f64;
                m.at_eccentricity(e, &Default::default())
                    .unwrap_or_else(|err| panic!("{name} eps {e}: {err}"));
            }
            println!(
                "{name} {} x {}: most active-set iterations of a cold solve {worst}",
                grid.circumferential, grid.axial
            );
            assert!(worst <= 10);
        }
    }
}
