//! Issue 14: mass-conserving (JFO) cavitation on passive tilting-pad journal bearings
//! (docs/jfo-tilting-pad.md). No published JFO coefficients of tilting-pad bearings exist, so
//! the checks are exact properties and independent computations of our own:
//!
//! (a) Where no film re-forms inside a pad (its cavity runs into its trailing edge, or it has
//!     none) and a pressure-free pad carries nothing in either model, JFO and Swift-Stieber
//!     solve the same discrete problem: on the 5-pad LBP bearing of
//!     `configs/tpjb_5pad_lbp.toml` (30 x 30 nodes per pad) the pad blocks at one state agree
//!     to round-off, and the equilibria and coefficients to the Newton tolerance.
//! (b) Where the models differ, every film stiffness and damping entry over journal and pad
//!     coordinates equals central differences of the nonlinear JFO forces in displacement and
//!     in velocity (quasi-static); the reduced static stiffness equals central differences of
//!     the journal force with every pad re-balanced; the harmonic stiffness tends to the
//!     quasi-static one as w -> 0.
//! (c) Every pad's film balances its mass to 1e-8 (relative to its gross boundary flow).

use bearing_geometry::{
    GridSpec, NewtonOptions, Physical, Pivot, Reduced, TiltingPadBearing, TiltingPadModel,
    TiltingPadSolution,
};
use reynolds_core::jfo::JfoSolution;
use reynolds_core::{Cavitation, LcpOptions};
use std::f64::consts::PI;

fn lbp5(pivot: Pivot, mass: f64, inertia: f64) -> TiltingPadBearing {
    TiltingPadBearing::equal_pads(0.5, 5, 60.0, 0.5, 0.25, 36.0, pivot, mass, inertia).unwrap()
}

fn opts(tolerance: f64) -> NewtonOptions {
    NewtonOptions {
        tolerance,
        max_iterations: 100,
        ..NewtonOptions::default()
    }
}

fn state(s: &TiltingPadSolution) -> Vec<f64> {
    let mut u = vec![s.x, s.y];
    for (i, t) in s.tilts.iter().enumerate() {
        u.push(*t);
        if s.pad_blocks[i].1 == 2 {
            u.push(s.radial[i]);
        }
    }
    u
}

fn max_abs(m: &nalgebra::DMatrix<f64>) -> f64 {
    m.iter().fold(0.0f64, |a, v| a.max(v.abs()))
}

fn reduced_diff(a: &Reduced, b: &Reduced) -> (f64, f64) {
    let (mut d, mut s) = (0.0f64, 0.0f64);
    for r in 0..2 {
        for c in 0..2 {
            d = d.max((a.k[r][c] - b.k[r][c]).abs());
            d = d.max((a.b[r][c] - b.b[r][c]).abs());
            s = s.max(a.k[r][c].abs()).max(a.b[r][c].abs());
        }
    }
    (d, s)
}

/// The transition quantities of pad `i` (docs/tilting-pad-equilibrium.md): `a` and the
/// tangential offset `t` (tilt included), and `g` for a receding pad (`a <= 0`).
fn transition(b: &TiltingPadBearing, s: &TiltingPadSolution, i: usize) -> (f64, f64, f64) {
    let p = &b.pads[i];
    let (sn, cs) = p.pivot_angle.sin_cos();
    let cp = 1.0 / (1.0 - p.preload);
    let a = cp - 1.0 + s.x * cs + s.y * sn - s.radial[i];
    let t = -s.x * sn + s.y * cs + s.tilts[i];
    (a, t, t - a * (p.end - p.pivot_angle).tan())
}

/// Mid-plane row of a film: cavitated flag per node.
fn mid_row(f: &JfoSolution) -> Vec<bool> {
    let g = f.grid();
    let cav = f.cavitated_nodes();
    (0..g.nt()).map(|i| cav[g.idx(i, g.nz() / 2)]).collect()
}

/// Whether every row's cavity (if any) runs into the trailing edge: no full node after a
/// cavitated one on any row.
fn cavity_runs_to_trailing_edge(f: &JfoSolution) -> bool {
    let g = f.grid();
    let cav = f.cavitated_nodes();
    (0..g.nz()).all(|j| {
        let row: Vec<bool> = (1..g.nt() - 1).map(|i| cav[g.idx(i, j)]).collect();
        match row.iter().position(|&c| c) {
            Some(k) => row[k..].iter().all(|&c| c),
            None => true,
        }
    })
}

fn assert_mass_balance(films: &[JfoSolution], what: &str) {
    for (i, f) in films.iter().enumerate() {
        let r = f.mass_balance().relative_imbalance();
        assert!(r.abs() < 1e-8, "{what}: pad {} imbalance {r:e}", i + 1);
    }
}

/// (a) and (c) on configs/tpjb_5pad_lbp.toml's bearing.
#[test]
fn five_pad_lbp_equals_swift_stieber_where_no_film_re_forms() {
    let b = lbp5(Pivot::Rigid, 0.0, 0.0);
    let g = GridSpec::uniform(30, 30);
    let ss = TiltingPadModel::new(&b, &g, Cavitation::SwiftStieber).unwrap();
    let jf = TiltingPadModel::new_mass_conserving(&b, &g).unwrap();
    let o = opts(1e-10);
    for s in [2.0, 1.0, 0.5, 0.25, 0.1] {
        let j = jf.at_sommerfeld(s, &o).unwrap();
        let a = ss.at_sommerfeld(s, &o).unwrap();
        let films = jf.mass_conserving_films(&j).unwrap();
        assert_mass_balance(&films, &format!("S {s}"));
        // Which pads are such: the four lower pads carry pressure with no film re-forming
        // inside (no cavity, or one that runs into the trailing edge); the top pad (pivot at
        // 180 deg), which the journal recedes from, is cavitated from its first interior node
        // to its trailing edge and carries nothing.
        for (i, f) in films.iter().enumerate() {
            assert!(
                cavity_runs_to_trailing_edge(f),
                "S {s}: pad {} re-forms",
                i + 1
            );
            assert!(!f.factored_by_lu(), "S {s}: pad {}", i + 1);
            let peak = f.p.iter().fold(0.0f64, |m, v| m.max(*v));
            if i == 2 && s < 2.0 {
                assert_eq!(peak, 0.0, "S {s}: top pad");
                assert!(mid_row(f)[1..f.grid().nt() - 1].iter().all(|&c| c));
                assert!(j.unloaded[2]);
                // Held at its just-diverging tilt (g = 0), receding (a < 0).
                let (ap, _, gp) = transition(&b, &j, 2);
                assert!(ap < 0.0 && gp.abs() < 1e-12, "S {s}: a {ap}, g {gp}");
            } else {
                assert!(peak > 0.0 && !j.unloaded[i], "S {s}: pad {}", i + 1);
            }
        }
        // No film re-forms, so the cavity's storage does not reach the pressure: the harmonic
        // response of each pressure-carrying film equals its quasi-static one (the shortcut
        // of `mass_conserving_harmonic` for films factored by the Cholesky path).
        for f in films.iter().filter(|f| f.p.iter().any(|&v| v > 0.0)) {
            let gr = f.grid();
            let dh = [
                gr.sample_theta(&|t: f64| -t.cos()),
                gr.sample_theta(&|t: f64| -t.sin()),
            ];
            let refs: Vec<_> = dh.iter().collect();
            let qs = f.perturb(&refs).unwrap();
            for w in [0.5, 2.0] {
                let hr = f.harmonic(&refs, w).unwrap();
                for (q, h) in qs.iter().zip(&hr) {
                    let big = q.displacement.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                    for (k, c) in h.pressure.iter().enumerate() {
                        let d = (c.re - q.displacement[k]).hypot(c.im - w * q.velocity[k]);
                        assert!(d < 1e-12 * big, "S {s}, w {w}: {:e}", d / big);
                    }
                }
            }
        }
        // The same discrete problem: both models at the JFO equilibrium's state.
        let u = state(&j);
        let lcp = LcpOptions::default();
        let (sa, _) = ss.at_state(&u, None, &lcp).unwrap();
        let (sj, _) = jf.at_state(&u, None, &lcp).unwrap();
        let scale = max_abs(&sa.film_stiffness).max(max_abs(&sa.film_damping));
        let dk = max_abs(&(&sa.film_stiffness - &sj.film_stiffness));
        let db = max_abs(&(&sa.film_damping - &sj.film_damping));
        let dq = sa
            .generalized_force
            .iter()
            .zip(&sj.generalized_force)
            .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
        assert!(
            dk < 1e-12 * scale && db < 1e-12 * scale,
            "S {s}: {dk:e} {db:e}"
        );
        assert!(dq < 1e-12 * sa.load(), "S {s}: forces {dq:e}");
        for (x, y) in [
            (sa.friction, sj.friction),
            (sa.flow_in, sj.flow_in),
            (sa.peak_pressure, sj.peak_pressure),
        ] {
            assert!((x - y).abs() < 1e-12 * x.abs(), "S {s}: {x} vs {y}");
        }
        // The equilibria, to the Newton tolerance (the top pad's tilt excepted: Swift-Stieber
        // leaves it anywhere in its pressure-free band, JFO holds it at g = 0).
        assert!(
            (a.x - j.x).abs() < 1e-8 && (a.y - j.y).abs() < 1e-8,
            "S {s}"
        );
        for i in [0, 1, 3, 4] {
            assert!(
                (a.tilts[i] - j.tilts[i]).abs() < 1e-7,
                "S {s}: tilt {}",
                i + 1
            );
        }
        for w in [0.5, 1.0, 2.0] {
            let h = jf
                .mass_conserving_harmonic(&j, &films, w)
                .unwrap()
                .reduced(w);
            let (d, sc) = reduced_diff(&a.reduced(w), &h);
            assert!(
                d < 1e-8 * sc,
                "S {s}, w {w}: JFO vs Swift-Stieber {:e}",
                d / sc
            );
            // No film re-forms: the cavity's storage does not reach the pressure.
            let (d, sc) = reduced_diff(&j.reduced(w), &h);
            assert!(
                d < 1e-12 * sc,
                "S {s}, w {w}: harmonic vs quasi-static {:e}",
                d / sc
            );
        }
    }
}

fn physical() -> Physical {
    Physical {
        radius_m: 0.05,
        length_m: 0.05,
        clearance_m: 50e-6,
        pad_thickness_m: 0.01,
        viscosity_pa_s: 0.02,
        speed_rad_s: 400.0,
    }
}

/// Central differences of `f` along coordinate `r` (columns of `-dQ/dq`).
fn column(f: &dyn Fn(&[f64]) -> Vec<f64>, x: &[f64], r: usize, h: f64) -> Vec<f64> {
    let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
    xp[r] += h;
    xm[r] -= h;
    let (fp, fm) = (f(&xp), f(&xm));
    fp.iter()
        .zip(&fm)
        .map(|(a, b)| -(a - b) / (2.0 * h))
        .collect()
}

/// (b), (c): flexible pivots and pad inertia; the top pad tilted beyond its just-diverging
/// tilt so that its film diverges from the flooded leading edge and re-forms before its
/// trailing edge (a JFO reformation front inside the pad; Swift-Stieber would load it
/// from the point where the film starts to converge).
#[test]
fn film_matrices_equal_central_differences_with_a_film_re_forming_inside_a_pad() {
    let mut b = lbp5(
        Pivot::Flexible {
            stiffness_n_per_m: 2e8,
            damping_n_s_per_m: 2e4,
        },
        2.0,
        2e-3,
    );
    b.physical = Some(physical());
    let g = GridSpec::uniform(30, 12);
    let jf = TiltingPadModel::new_mass_conserving(&b, &g).unwrap();
    let ss = TiltingPadModel::new(&b, &g, Cavitation::SwiftStieber).unwrap();
    let eq = jf.at_sommerfeld(0.5, &opts(1e-10)).unwrap();
    assert!(jf.pad_residual(&eq, eq.load()) < 1e-9);
    // Tilt the top pad (index 2, receding) to t = 0.15: its film rises from the leading edge
    // to its largest gap and falls below the leading edge's before the trailing edge.
    let mut u = state(&eq);
    let (a2, t2, _) = transition(&b, &eq, 2);
    assert!(a2 < 0.0);
    let k2 = eq.pad_blocks[2].0;
    u[k2] += 0.15 - t2;
    let lcp = LcpOptions::default();
    let (sol, _) = jf.at_state(&u, None, &lcp).unwrap();
    let films = jf.mass_conserving_films(&sol).unwrap();
    assert_mass_balance(&films, "tilted state");
    let top = &films[2];
    let row = mid_row(top);
    let first = row.iter().position(|&c| c).unwrap();
    let reformed = (first..row.len() - 1).find(|&i| !row[i]);
    assert!(
        reformed.is_some() && top.factored_by_lu(),
        "no reformation: {row:?}"
    );
    // The top pad's radial film force (its flexible pivot's coordinate).
    let r2 = k2 + 1;
    println!(
        "top pad: moment {:.3e} W, radial force {:.3e} W, reformation at node {reformed:?} of {}",
        sol.generalized_force[k2] / eq.load(),
        sol.generalized_force[r2] / eq.load(),
        row.len()
    );
    assert!(sol.generalized_force[r2].abs() > 1e-3 * eq.load());
    // The models differ there: Swift-Stieber's pressure starts where the film converges.
    let (sa, _) = ss.at_state(&u, None, &lcp).unwrap();
    let diff = (sa.generalized_force[r2] - sol.generalized_force[r2]).abs();
    println!(
        "Swift-Stieber radial force {:.3e} W",
        sa.generalized_force[r2] / eq.load()
    );
    assert!(diff > 0.05 * sol.generalized_force[r2].abs(), "{diff:e}");
    // Every film stiffness and damping entry against central differences.
    let n = u.len();
    let zero = vec![0.0; n];
    let disp = |x: &[f64]| jf.mass_conserving_forces(x, &zero).unwrap();
    let vel = |v: &[f64]| jf.mass_conserving_forces(&u, v).unwrap();
    let q0 = disp(&u);
    for (x, y) in q0.iter().zip(&sol.generalized_force) {
        assert!((x - y).abs() < 1e-12 * eq.load(), "{x} vs {y}");
    }
    let scale = max_abs(&sol.film_stiffness).max(max_abs(&sol.film_damping));
    let mut fd_k = nalgebra::DMatrix::zeros(n, n);
    let mut fd_b = nalgebra::DMatrix::zeros(n, n);
    let mut worst: f64 = 0.0;
    for r in 0..n {
        let ck = column(&disp, &u, r, 1e-6);
        let cb = column(&vel, &zero, r, 1e-6);
        for q in 0..n {
            fd_k[(q, r)] = ck[q];
            fd_b[(q, r)] = cb[q];
            worst = worst
                .max((ck[q] - sol.film_stiffness[(q, r)]).abs())
                .max((cb[q] - sol.film_damping[(q, r)]).abs());
        }
    }
    println!(
        "film matrices vs central differences: {:.2e}",
        worst / scale
    );
    assert!(worst < 1e-7 * scale, "{:e}", worst / scale);
    // The reduced coefficients of the differenced matrices are the model's.
    let mut fd = sol.clone();
    fd.film_stiffness = fd_k;
    fd.film_damping = fd_b;
    for w in [0.5, 1.0, 2.0] {
        let (d, sc) = reduced_diff(&sol.reduced(w), &fd.reduced(w));
        assert!(d < 1e-7 * sc, "w {w}: {:e}", d / sc);
    }
    // Harmonic -> quasi-static stiffness as w -> 0; the damping keeps the storage's share.
    let mut last = f64::INFINITY;
    for w in [1e-1, 1e-2, 1e-3] {
        let h = jf.mass_conserving_harmonic(&sol, &films, w).unwrap();
        let dk = max_abs(&(&h.film_stiffness - &sol.film_stiffness)) / scale;
        let db = max_abs(&(&h.film_damping - &sol.film_damping)) / scale;
        println!("w {w}: |K(w) - K| {dk:.2e}, |B(w) - B| {db:.2e}");
        assert!(dk < 0.2 * last, "w {w}: {dk:e} after {last:e}");
        last = dk;
    }
    assert!(last < 1e-5, "{last:e}");
}

/// The journal force at `(x, y)` with every pressure-carrying pad re-balanced (zero film
/// moment) by a Newton iteration of its own on the nonlinear JFO forces
/// ([`TiltingPadModel::mass_conserving_forces`], derivative by central differences), from
/// the pads' state `u0`: independent of the coupled iteration and of the film stiffness it
/// checks. Pads are independent at a fixed journal (rigid pivots: one tilt each).
fn rebalanced_force(m: &TiltingPadModel, u0: &[f64], x: f64, y: f64, w: f64) -> [f64; 2] {
    let zero = vec![0.0; u0.len()];
    let q = |u: &[f64]| m.mass_conserving_forces(u, &zero).unwrap();
    let mut u = u0.to_vec();
    u[0] = x;
    u[1] = y;
    let carrying: Vec<usize> = (2..u.len()).filter(|&k| q(u0)[k] != 0.0).collect();
    for _ in 0..30 {
        let q0 = q(&u);
        if carrying.iter().all(|&k| q0[k].abs() < 1e-14 * w) {
            break;
        }
        let d = 1e-7;
        let mut step = vec![0.0; u.len()];
        for &k in &carrying {
            let (mut up, mut um) = (u.clone(), u.clone());
            up[k] += d;
            um[k] -= d;
            let slope = (q(&up)[k] - q(&um)[k]) / (2.0 * d);
            step[k] = -q0[k] / slope;
        }
        for &k in &carrying {
            u[k] += step[k];
        }
    }
    let q0 = q(&u);
    for &k in &carrying {
        assert!(
            q0[k].abs() < 1e-12 * w,
            "pad coordinate {k}: {:e}",
            q0[k] / w
        );
    }
    [q0[0], q0[1]]
}

/// (b): the reduced static stiffness at an equilibrium where the models differ (five pads
/// pivoted at 0.65, no preload, load between pads, S = 0.3: Swift-Stieber's equilibrium is
/// symmetric, y = 0, with the pad at 108 deg unloaded; JFO's has the pads at 108 and 180 deg
/// pressure-free and the journal at y = 0.09), against central differences of the journal
/// force with every pad re-balanced ([`rebalanced_force`]). The nested iteration's
/// re-balancing (`force_with_pads_in_equilibrium`) is no check here: its root searches put
/// the weak pad at 252 deg (tilt stiffness 0.026 against 8.8 for the journal) on another
/// root, 0.09 W away in force at the same journal position.
#[test]
fn reduced_stiffness_equals_central_differences_with_pads_re_balanced() {
    let b = TiltingPadBearing::equal_pads(0.5, 5, 60.0, 0.65, 0.0, 36.0, Pivot::Rigid, 0.0, 0.0)
        .unwrap();
    let g = GridSpec::uniform(24, 12);
    let jf = TiltingPadModel::new_mass_conserving(&b, &g).unwrap();
    let ss = TiltingPadModel::new(&b, &g, Cavitation::SwiftStieber).unwrap();
    let o = opts(1e-10);
    let s = 0.3;
    let j = jf.at_sommerfeld(s, &o).unwrap();
    let a = ss.at_sommerfeld(s, &o).unwrap();
    let w = 2.0 / (PI * s);
    assert!((j.load() - w).abs() < 1e-9 * w);
    let films = jf.mass_conserving_films(&j).unwrap();
    assert_mass_balance(&films, "5 pads, offset 0.65");
    let (d, sc) = reduced_diff(&a.reduced(1.0), &j.reduced(1.0));
    println!(
        "JFO vs Swift-Stieber reduced coefficients: {:.2e} of the largest",
        d / sc
    );
    assert!(d > 1e-2 * sc, "the models should differ here: {:e}", d / sc);
    let u0 = state(&j);
    let k = j.reduced(0.0).k;
    let h = 1e-6;
    let kmax = k.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut worst: f64 = 0.0;
    for (c, (dx, dy)) in [(h, 0.0), (0.0, h)].into_iter().enumerate() {
        let fp = rebalanced_force(&jf, &u0, j.x + dx, j.y + dy, w);
        let fm = rebalanced_force(&jf, &u0, j.x - dx, j.y - dy, w);
        for r in 0..2 {
            let fd = -(fp[r] - fm[r]) / (2.0 * h);
            println!("k[{r}][{c}] {:.10e} fd {fd:.10e}", k[r][c]);
            worst = worst.max((fd - k[r][c]).abs() / kmax);
        }
    }
    assert!(worst < 1e-6, "{worst:e}");
}
