//! Variable viscosity in the Reynolds operator and the film energy equation.
//!
//! Reference problem: a pad of tiny axial coefficient `a` (a very wide pad), whose interior
//! rows decouple (coupling of order `a`), so that every row is the infinitely wide slider
//! with a viscosity varying along it. Its exact solution: `h^3/m p' = 6 (h - hs)` with `hs`
//! from `p = 0` at both edges, the flow `q = hs/2` constant along the row, and the adiabatic
//! temperature `T = T_in + (2/hs) int Phi`, `Phi = m/h + h^3 p'^2 / (12 m)`.

use reynolds_core::grid::{Field, Grid, Nodes};
use reynolds_core::thermal::{film_flows, Bush, EnergySolver, Walls};
use reynolds_core::{Cavitation, Edges, Reynolds};

/// Axial coefficient of the "wide" pad: rows couple at O(a).
const WIDE: f64 = 1e-12;

fn film(t: f64) -> f64 {
    2.0 - t
}
fn ratio(t: f64, z: f64) -> f64 {
    (-1.5 * t).exp() * (1.0 + 0.3 * z * z)
}

/// Composite Simpson of `f` over [0, x] with `n` (even) intervals.
fn simpson(f: &dyn Fn(f64) -> f64, x: f64, n: usize) -> f64 {
    let hh = x / n as f64;
    let mut s = f(0.0) + f(x);
    for k in 1..n {
        s += f(k as f64 * hh) * if k % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * hh / 3.0
}

struct Slider {
    z: f64,
    hs: f64,
}

impl Slider {
    fn new(z: f64) -> Slider {
        let a = simpson(&|t| ratio(t, z) / film(t).powi(2), 1.0, 4000);
        let b = simpson(&|t| ratio(t, z) / film(t).powi(3), 1.0, 4000);
        Slider { z, hs: a / b }
    }
    fn dp(&self, t: f64) -> f64 {
        6.0 * ratio(t, self.z) * (film(t) - self.hs) / film(t).powi(3)
    }
    fn p(&self, t: f64) -> f64 {
        simpson(&|s| self.dp(s), t, 2000)
    }
    fn temperature(&self, t: f64) -> f64 {
        let phi = |s: f64| {
            let m = ratio(s, self.z);
            m / film(s) + film(s).powi(3) * self.dp(s).powi(2) / (12.0 * m)
        };
        2.0 / self.hs * simpson(&phi, t, 2000)
    }
}

fn pad(nt: usize, nz: usize) -> Grid {
    Grid::pad(
        Nodes::uniform(0.0, 1.0, nt).unwrap(),
        Nodes::uniform(-1.0, 1.0, nz).unwrap(),
    )
    .unwrap()
}

fn ratios(g: &Grid) -> Vec<f64> {
    let mut r = Vec::with_capacity(g.len());
    for j in 0..g.nz() {
        for i in 0..g.nt() {
            r.push(ratio(g.theta()[i], g.z()[j]));
        }
    }
    r
}

fn fitted_order(n: &[usize], e: &[f64]) -> f64 {
    let x: Vec<f64> = n.iter().map(|&k| ((k - 1) as f64).ln()).collect();
    let y: Vec<f64> = e.iter().map(|v| v.ln()).collect();
    let (mx, my) = (x.iter().sum::<f64>() / 3.0, y.iter().sum::<f64>() / 3.0);
    let sxy: f64 = x.iter().zip(&y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx).powi(2)).sum();
    -sxy / sxx
}

#[test]
fn uniform_viscosity_ratio_c_scales_the_pressure_by_c_exactly() {
    let g = pad(31, 11);
    let solver = Reynolds::new(g.clone(), 1.0).unwrap();
    let h = g.sample(&|t, _| 2.0 - t);
    let p0 = solver
        .solve(&h, Cavitation::SwiftStieber, &Edges::ambient(), None)
        .unwrap()
        .p;
    let c = 2.5;
    let scaled = solver.with_viscosity_ratio(&vec![c; g.len()]).unwrap();
    let pc = scaled
        .solve(&h, Cavitation::SwiftStieber, &Edges::ambient(), None)
        .unwrap()
        .p;
    let pmax = p0.iter().cloned().fold(0.0, f64::max);
    assert!(pmax > 0.1, "slider carries load: pmax {pmax}");
    // The conductances are h^3 / c, the sources unchanged: p = c p0 in units of
    // mu_ref Omega R^2 / C^2 (a more viscous film carries more pressure), i.e. p / mu is
    // unchanged. Only rounding separates them (and the cavitated set is the same).
    for (a, b) in p0.iter().zip(&pc) {
        assert!(
            (a * c - b).abs() <= 1e-13 * c * pmax,
            "c p0 {} vs {}",
            a * c,
            b
        );
    }
    // Ratio 1 reproduces the isoviscous solve bit for bit.
    let one = solver.with_viscosity_ratio(&vec![1.0; g.len()]).unwrap();
    let p1 = one
        .solve(&h, Cavitation::SwiftStieber, &Edges::ambient(), None)
        .unwrap()
        .p;
    assert_eq!(p0, p1);
    // Bad ratios are refused with the node.
    let mut bad = vec![1.0; g.len()];
    bad[7] = f64::NAN;
    assert!(solver.with_viscosity_ratio(&bad).is_err());
    assert!(solver.with_viscosity_ratio(&[1.0; 3]).is_err());
}

#[test]
fn variable_viscosity_slider_converges_at_second_order() {
    let ns = [21, 41, 81];
    let mut errs = Vec::new();
    for &nt in &ns {
        let g = pad(nt, 9);
        let solver = Reynolds::new(g.clone(), WIDE)
            .unwrap()
            .with_viscosity_ratio(&ratios(&g))
            .unwrap();
        let h = g.sample(&|t, _| film(t));
        let sol = solver
            .solve(&h, Cavitation::SwiftStieber, &Edges::ambient(), None)
            .unwrap();
        let mut e: f64 = 0.0;
        let mut pmax: f64 = 0.0;
        for j in [2, 4, 6] {
            let s = Slider::new(g.z()[j]);
            for i in 0..nt {
                let want = s.p(g.theta()[i]);
                pmax = pmax.max(want);
                e = e.max((sol.p[g.idx(i, j)] - want).abs());
            }
        }
        errs.push(e / pmax);
    }
    let order = fitted_order(&ns, &errs);
    println!("variable-viscosity slider: max rel errors {errs:?}, order {order:.3}");
    assert!(errs[2] < 1e-3, "finest error {}", errs[2]);
    assert!((order - 2.0).abs() < 0.15, "observed order {order}");
}

#[test]
fn adiabatic_slider_temperature_balances_and_converges_at_first_order() {
    let ns = [21, 41, 81];
    let mut errs = Vec::new();
    for &nt in &ns {
        let g = pad(nt, 9);
        let solver = Reynolds::new(g.clone(), WIDE)
            .unwrap()
            .with_viscosity_ratio(&ratios(&g))
            .unwrap();
        let h = g.sample(&|t, _| film(t));
        let sol = solver
            .solve(&h, Cavitation::SwiftStieber, &Edges::ambient(), None)
            .unwrap();
        let flows = film_flows(&solver, &sol).unwrap();
        let energy = EnergySolver::new(&g).unwrap();
        let t_in = 0.3;
        let temp = energy.solve(&flows, &h, &Walls::adiabatic(), t_in).unwrap();
        // Every control volume and the whole pad balance (a conservative scheme).
        assert!(temp.max_residual < 1e-12, "residual {}", temp.max_residual);
        assert!(
            temp.balance_error().abs() < 1e-12,
            "{}",
            temp.balance_error()
        );
        assert!(((temp.inflow - temp.outflow) / temp.outflow).abs() < 1e-10);
        let rise = temp.mixed_outlet() - t_in;
        let want = temp.dissipation / temp.outflow;
        assert!((rise - want).abs() < 1e-10 * want, "rise {rise} vs {want}");
        let mut e: f64 = 0.0;
        let mut tmax: f64 = 0.0;
        for j in [2, 4, 6] {
            let s = Slider::new(g.z()[j]);
            for i in 0..nt {
                let want = s.temperature(g.theta()[i]);
                tmax = tmax.max(want);
                e = e.max((temp.t[g.idx(i, j)] - t_in - want).abs());
            }
        }
        errs.push(e / tmax);
    }
    let order = fitted_order(&ns, &errs);
    println!("adiabatic slider temperature: max rel errors {errs:?}, order {order:.3}");
    assert!(errs[2] < 2e-2, "finest error {}", errs[2]);
    assert!((order - 1.0).abs() < 0.15, "observed order {order}");
}

/// A journal land with a converging-diverging film: Swift-Stieber cavitation before the
/// trailing edge; the striated film's fraction stays in (0, 1] and the balance closes with
/// conducting walls.
#[test]
fn cavitated_land_with_conducting_walls_balances() {
    let g = Grid::uniform_pad(-1.2, 2.0, 61, 21).unwrap();
    let solver = Reynolds::new(g.clone(), 1.0).unwrap();
    let h: Field = g.sample(&|t, _| 1.0 - 0.7 * t.cos());
    let sol = solver
        .solve(&h, Cavitation::SwiftStieber, &Edges::ambient(), None)
        .unwrap();
    let ncav = sol.cavitated.iter().filter(|&&c| c).count();
    assert!(ncav > 20, "cavitated nodes {ncav}");
    let flows = film_flows(&solver, &sol).unwrap();
    for (m, f) in flows.film_fraction.iter().enumerate() {
        assert!(*f > 0.0 && *f <= 1.0 + 1e-9, "film fraction {f} at {m}");
    }
    // No reformation inside this land: interior nodes exchange no flow with outside.
    let (nt, nz) = (g.nt(), g.nz());
    let scale = flows.external.iter().map(|e| e.abs()).fold(0.0, f64::max);
    for j in 1..nz - 1 {
        for i in 1..nt - 1 {
            let e = flows.external[g.idx(i, j)];
            assert!(
                e.abs() < 1e-9 * scale,
                "interior external flow {e} at ({i}, {j})"
            );
        }
    }
    let energy = EnergySolver::new(&g).unwrap();
    let walls = Walls {
        kappa: 0.02,
        shaft: Some(0.5),
        bush: Some(Bush {
            resistance: 20.0,
            ambient: 0.0,
        }),
    };
    let temp = energy.solve(&flows, &h, &walls, 0.5).unwrap();
    assert!(temp.max_residual < 1e-12);
    assert!(
        temp.balance_error().abs() < 1e-12,
        "{}",
        temp.balance_error()
    );
    assert!(temp.shaft_heat > 0.0 && temp.bush_heat > 0.0);
    let conducted = (temp.shaft_heat + temp.bush_heat) / temp.dissipation;
    assert!(
        conducted > 0.01 && conducted < 0.99,
        "conducted fraction {conducted}"
    );
    // The bush surface lies between the film and ambient.
    for (tb, t) in temp.bush_surface.iter().zip(&temp.t) {
        assert!(*tb <= *t + 1e-12 && *tb >= 0.0);
    }
    // The dissipation plus the cavitated region's undissipated Couette shear (the striated
    // film shears in proportion to its oil) is the shaft's full-width friction power
    // (ambient edges): the same integral discretized differently, equal to O(dx^2).
    assert!(flows.undissipated_shear > 0.0);
    assert!(flows.shear_fraction.iter().all(|f| (0.0..=1.0).contains(f)));
    let power = reynolds_core::integrate::friction(&g, &h, &sol.p);
    let rel = (temp.dissipation + flows.undissipated_shear - power).abs() / power;
    println!(
        "land: dissipation {} + cavity shear {} against friction power {power}: rel {rel:.2e}",
        temp.dissipation, flows.undissipated_shear
    );
    assert!(rel < 1e-2, "dissipation vs friction power {rel}");
}

/// A land whose film diverges first: cavitation at the leading edge and reformation inside
/// the land. The reformation nodes draw the oil the streamers lack at the inlet temperature
/// (the documented convention); the balance still closes node by node.
#[test]
fn reformation_inside_a_land_draws_fresh_oil_and_balances() {
    let g = Grid::uniform_pad(-1.2, 2.0, 61, 21).unwrap();
    let solver = Reynolds::new(g.clone(), 1.0).unwrap();
    let h: Field = g.sample(&|t, _| 1.0 + 0.7 * t.cos());
    let sol = solver
        .solve(&h, Cavitation::SwiftStieber, &Edges::ambient(), None)
        .unwrap();
    let flows = film_flows(&solver, &sol).unwrap();
    let (nt, nz) = (g.nt(), g.nz());
    let mut drawn = 0.0;
    for j in 1..nz - 1 {
        for i in 1..nt - 1 {
            let m = g.idx(i, j);
            let e = flows.external[m];
            if e.abs() > 1e-9 {
                // Only at the first full-film node after a cavitated one.
                assert!(
                    !sol.cavitated[m] && sol.cavitated[g.idx(i - 1, j)],
                    "({i}, {j})"
                );
                assert!(e < 0.0, "reformation draws oil: {e}");
                drawn -= e;
            }
        }
    }
    assert!(drawn > 0.0);
    let energy = EnergySolver::new(&g).unwrap();
    let temp = energy.solve(&flows, &h, &Walls::adiabatic(), 0.2).unwrap();
    assert!(temp.max_residual < 1e-12);
    assert!(
        temp.balance_error().abs() < 1e-12,
        "{}",
        temp.balance_error()
    );
    assert!(
        temp.t.iter().all(|&t| t >= 0.2 - 1e-12),
        "no node below the inlet"
    );
}

/// Frozen-viscosity dynamic coefficients: Lund's perturbation solves on a variable-viscosity
/// solver equal central differences of the static force with the viscosity field held fixed
/// (full film, so no rupture boundary moves).
#[test]
fn frozen_viscosity_perturbation_equals_finite_differences() {
    let g = Grid::uniform_pad(-1.5, 0.0, 41, 15).unwrap();
    let ratio: Vec<f64> = (0..g.len())
        .map(|m| {
            let (t, z) = (g.theta()[m % g.nt()], g.z()[m / g.nt()]);
            (-0.8 * (t + 1.5)).exp() * (1.0 + 0.2 * z * z)
        })
        .collect();
    let solver = Reynolds::new(g.clone(), 4.0)
        .unwrap()
        .with_viscosity_ratio(&ratio)
        .unwrap();
    let film = |x: f64, y: f64| g.sample(&|t, _| 1.0 - x * t.cos() - y * t.sin());
    let (x0, y0) = (0.5, 0.1);
    let force = |x: f64, y: f64| {
        let s = solver
            .solve(
                &film(x, y),
                Cavitation::SwiftStieber,
                &Edges::ambient(),
                None,
            )
            .unwrap();
        assert!(s.cavitated.iter().all(|c| !c), "full film");
        s.force()
    };
    let sol = solver
        .solve(
            &film(x0, y0),
            Cavitation::SwiftStieber,
            &Edges::ambient(),
            None,
        )
        .unwrap();
    let dhx = g.sample(&|t, _| -t.cos());
    let dhy = g.sample(&|t, _| -t.sin());
    let pert = sol.perturb(&[&dhx, &dhy]).unwrap();
    let d = 1e-5;
    for (k, (dx, dy)) in [(d, 0.0), (0.0, d)].into_iter().enumerate() {
        let (fp, fm) = (force(x0 + dx, y0 + dy), force(x0 - dx, y0 - dy));
        let lund = reynolds_core::integrate::force(&g, &pert[k].displacement);
        for i in 0..2 {
            let fd = (fp[i] - fm[i]) / (2.0 * d);
            let scale = lund[0].abs().max(lund[1].abs());
            assert!(
                (fd - lund[i]).abs() < 1e-6 * scale,
                "dF{i}/dq{k}: finite difference {fd}, Lund {}",
                lund[i]
            );
        }
    }
}

/// Oil running against the rotation: a pad fed at high pressure from its trailing edge, so
/// that the Poiseuille flow reverses the circumferential flow over part of the pad. The
/// column sweeps then need several passes (or the LU takes over); either way every control
/// volume balances, and with adiabatic walls no node is colder than the inlet (the upwind
/// scheme's maximum principle: no oscillation at infinite in-plane Peclet number).
#[test]
fn reversed_flow_pad_balances_without_undershoot() {
    let g = Grid::uniform_pad(0.0, 1.5, 41, 15).unwrap();
    let solver = Reynolds::new(g.clone(), 1.0).unwrap();
    let h: Field = g.sample(&|t, _| 1.2 - 0.2 * t);
    let edges = Edges {
        z_low: 0.0,
        z_high: 0.0,
        leading: 0.0,
        trailing: 8.0,
    };
    let sol = solver
        .solve(&h, Cavitation::SwiftStieber, &edges, None)
        .unwrap();
    let flows = film_flows(&solver, &sol).unwrap();
    let backwards = flows.face_t.iter().filter(|&&f| f < 0.0).count();
    assert!(backwards > 20, "faces with reversed flow: {backwards}");
    let energy = EnergySolver::new(&g).unwrap();
    let temp = energy.solve(&flows, &h, &Walls::adiabatic(), 1.0).unwrap();
    println!(
        "reversed flow: {backwards} faces, {} sweeps, LU {}",
        temp.sweeps, temp.used_lu
    );
    assert!(temp.max_residual < 1e-10, "residual {}", temp.max_residual);
    assert!(temp.balance_error().abs() < 1e-10);
    assert!(temp.t.iter().all(|&t| t >= 1.0 - 1e-12), "undershoot");
    // The sparse LU (forced) gives the same field.
    let lu = EnergySolver::new(&g)
        .unwrap()
        .with_max_sweeps(1)
        .solve(&flows, &h, &Walls::adiabatic(), 1.0)
        .unwrap();
    assert!(lu.used_lu && !temp.used_lu);
    let scale = temp.t.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    for (a, b) in lu.t.iter().zip(&temp.t) {
        assert!((a - b).abs() < 1e-11 * scale, "LU {a} vs sweeps {b}");
    }
}
