//! Polar (sector) films against closed forms derived here (see each test), and the observed
//! order of convergence of the load.

use reynolds_core::grid::{Field, Grid, Nodes, RadialMap};
use reynolds_core::{polar, Cavitation, Edges, Reynolds, StaticSolution};

fn assert_close(got: f64, want: f64, tol: f64, what: &str) {
    assert!(
        got.is_finite() && (got - want).abs() <= tol * want.abs(),
        "{what}: got {got:.9e}, want {want:.9e} (rel {:.2e}, tol {tol:.1e})",
        (got - want).abs() / want.abs()
    );
}

fn solve(solver: &Reynolds, h: &Field, cav: Cavitation) -> StaticSolution {
    solver.solve(h, cav, &Edges::ambient(), None).unwrap()
}

/// A nearly Cartesian, very wide pad: mean radius 1, radial width `1e-3` (curvature
/// `B / r = 1e-3`), arc length `L = B / 20`. Away from the inner and outer arcs the 2-D
/// correction decays like `exp(-pi d / L)` (d the distance from the arc): at mid-radius
/// `d = 10 L` and it is ~1e-14; the curvature changes the local speed `omega r` and
/// the metric by O(B/r) = 1e-3 across the width but by O((B/r)^2) at the mid-radius, whose
/// local equation is the 1-D one with `U = omega r_mid`.
fn wide_pad(nt: Nodes) -> (Reynolds, RadialMap, f64) {
    let map = RadialMap::new(1.0 - 5e-4, 1.0 + 5e-4).unwrap();
    let width = map.outer() - map.inner();
    let beta = width / 20.0 / map.radius(0.0);
    let theta: Vec<f64> = nt.as_slice().iter().map(|t| t * beta).collect();
    let grid = Grid::pad(
        Nodes::from_vec(theta).unwrap(),
        Nodes::uniform(-1.0, 1.0, 81).unwrap(),
    )
    .unwrap();
    (Reynolds::polar(grid, map).unwrap(), map, beta)
}

/// Infinitely wide plane slider (inclined pad, inlet film h1 = 2, outlet h0 = 1), the
/// closed form derived from `dp/dx = 6 mu U (h - h*) / h^3`, `h = h0 + (h1 - h0)(1 - x/L)`,
/// `p(0) = p(L) = 0`: `h* = 2 h0 h1 / (h0 + h1)` and
/// `p = (6 mu U / m) [1/h - h*/(2 h^2) - 1/h1 + h*/(2 h1^2)]`, `m = (h1 - h0) / L`.
/// Dimensionless at the mid-radius `rho`: `U = rho`, `x = rho theta`. Tolerance 2e-4: the
/// second-order discretization error at 161 circumferential nodes (measured 1.1e-5 relative
/// at node 10) and the O((B/r)^2) curvature.
#[test]
fn wide_sector_pad_is_the_plane_slider() {
    let (solver, map, beta) = wide_pad(Nodes::uniform(0.0, 1.0, 161).unwrap());
    let (h0, h1) = (1.0, 2.0);
    let h = solver
        .grid()
        .sample(&|t, _| h0 + (h1 - h0) * (1.0 - t / beta));
    let sol = solve(&solver, &h, Cavitation::SwiftStieber);
    let rho = map.radius(0.0);
    let l = rho * beta;
    let m = (h1 - h0) / l;
    let hs = 2.0 * h0 * h1 / (h0 + h1);
    let exact = |t: f64| {
        let hh = h0 + (h1 - h0) * (1.0 - t / beta);
        6.0 * rho / m * (1.0 / hh - hs / (2.0 * hh * hh) - 1.0 / h1 + hs / (2.0 * h1 * h1))
    };
    let g = solver.grid();
    let jm = g.nz() / 2;
    let pmax = (0..g.nt()).map(|i| exact(g.theta()[i])).fold(0.0, f64::max);
    for i in (10..g.nt() - 10).step_by(10) {
        let got = sol.p[g.idx(i, jm)];
        let want = exact(g.theta()[i]);
        assert!(
            (got - want).abs() < 2e-4 * pmax,
            "node {i}: {got:.6e} vs {want:.6e}"
        );
    }
}

/// Infinitely wide Rayleigh step: inlet film h1 over the fraction `l1` of the arc, outlet h0
/// over the rest; the pressure is linear on each side with the peak at the step
/// `p_s = 6 mu U (h1 - h0) / (h1^3 / L1 + h0^3 / L2)` (equal flows `U h/2 - h^3 p'/(12 mu)`
/// on both sides). With a node on the step the scheme is exact for this piecewise-linear
/// pressure, so the tolerance (1e-5 of the peak) only covers the curvature O((B/r)^2) and
/// round-off.
#[test]
fn wide_step_pad_is_the_rayleigh_step() {
    let (h0, h1, l1) = (1.0, 1.866, 0.7182);
    // Two uniform segments meeting at the step (node 57 of 81).
    let ns = 57usize;
    let nodes: Vec<f64> = (0..81)
        .map(|k| {
            if k <= ns {
                l1 * k as f64 / ns as f64
            } else {
                l1 + (1.0 - l1) * (k - ns) as f64 / (80 - ns) as f64
            }
        })
        .collect();
    let (solver, map, beta) = wide_pad(Nodes::from_vec(nodes).unwrap());
    let ts = l1 * beta;
    let g = solver.grid();
    let mut h = g.sample(&|t, _| if t < ts { h1 } else { h0 });
    step_column_conductance(g, &mut h, ns, h1, h0);
    let sol = solve(&solver, &h, Cavitation::SwiftStieber);
    let rho = map.radius(0.0);
    let (la, lb) = (rho * ts, rho * (beta - ts));
    let ps = 6.0 * rho * (h1 - h0) / (h1.powi(3) / la + h0.powi(3) / lb);
    let jm = g.nz() / 2;
    for i in 1..g.nt() - 1 {
        let t = g.theta()[i];
        let want = if t <= ts {
            ps * t / ts
        } else {
            ps * (beta - t) / (beta - ts)
        };
        let got = sol.p[g.idx(i, jm)];
        assert!(
            (got - want).abs() < 1e-5 * ps,
            "node {i}: {got:.8e} vs {want:.8e}"
        );
    }
}

/// The radial faces of the step column's control volume span both films: their conductance
/// is the width-weighted mean of `h^3` (the two halves conduct in parallel).
fn step_column_conductance(g: &Grid, h: &mut Field, i: usize, h_west: f64, h_east: f64) {
    let (dw, de) = (
        0.5 * (g.theta()[i] - g.theta()[i - 1]),
        0.5 * (g.theta()[i + 1] - g.theta()[i]),
    );
    let mean = ((dw * h_west.powi(3) + de * h_east.powi(3)) / (dw + de)).cbrt();
    for j in 0..g.nz() - 1 {
        h.face_z[i + j * g.nt()] = mean;
    }
}

/// Squeeze of a parallel film over a wide-arc annular sector (rho 0.5 to 1, arc 6 rad): at
/// the mid-arc the velocity response to a unit rate of the gap is the full annulus's
/// `p = 3 (rho^2 - rho_1^2 - (rho_2^2 - rho_1^2) ln(rho/rho_1) / ln(rho_2/rho_1))`, from
/// `(1/rho) d/drho(rho dp/drho) = 12 dh/dtau` (the arcs' influence decays like
/// `exp(-pi 3 / ln 2)` ~ 1e-6 in `(theta, s)`). Tolerance 1e-3: the second-order error of
/// 41 radial nodes (measured 5e-5 relative at the row next to the inner arc).
#[test]
fn squeeze_response_is_the_annulus_closed_form() {
    let map = RadialMap::new(0.5, 1.0).unwrap();
    let grid = Grid::pad(
        Nodes::uniform(0.0, 6.0, 121).unwrap(),
        Nodes::uniform(-1.0, 1.0, 41).unwrap(),
    )
    .unwrap();
    let solver = Reynolds::polar(grid, map).unwrap();
    let g = solver.grid();
    let h = g.sample(&|_, _| 1.0);
    let one = g.sample(&|_, _| 1.0);
    let sol = solve(&solver, &h, Cavitation::Gumbel);
    let resp = polar::perturb(&sol, &map, &[&one]).unwrap();
    let (r1, r2) = (map.inner(), map.outer());
    let exact =
        |r: f64| 3.0 * (r * r - r1 * r1 - (r2 * r2 - r1 * r1) * (r / r1).ln() / (r2 / r1).ln());
    let im = g.nt() / 2;
    let peak = (0..g.nz())
        .map(|j| exact(map.radius(g.z()[j])).abs())
        .fold(0.0, f64::max);
    for j in 1..g.nz() - 1 {
        let got = resp[0].velocity[g.idx(im, j)];
        let want = exact(map.radius(g.z()[j]));
        assert!(
            (got - want).abs() < 1e-3 * peak,
            "row {j}: {got:.6e} vs {want:.6e}"
        );
        // A uniform film derivative gives no displacement response (no Couette change and
        // no static pressure).
        assert!(resp[0].displacement[g.idx(im, j)].abs() < 1e-12);
    }
}

/// A tapered sector pad (rho 0.5 to 1, arc 0.7 rad, film 1 + theta): mass balance of the
/// discrete flows (inflow = outflow + inner + outer flows, to round-off), and the load on
/// three grids converging at second order (observed order from the differences).
#[test]
fn tapered_sector_flows_balance_and_load_converges_at_second_order() {
    let map = RadialMap::new(0.5, 1.0).unwrap();
    let beta = 0.7;
    let mut loads = Vec::new();
    for (nt, nz) in [(21usize, 11usize), (41, 21), (81, 41)] {
        let grid = Grid::pad(
            Nodes::uniform(0.0, beta, nt).unwrap(),
            Nodes::uniform(-1.0, 1.0, nz).unwrap(),
        )
        .unwrap();
        let solver = Reynolds::polar(grid, map).unwrap();
        let g = solver.grid();
        let h = g.sample(&|t, _| 1.0 + (beta - t));
        let sol = solve(&solver, &h, Cavitation::SwiftStieber);
        let qin = polar::theta_flow(g, &map, &h, &sol.p, 0);
        let qout = polar::theta_flow(g, &map, &h, &sol.p, g.n_theta_faces() - 1);
        let [qi, qo] = polar::radial_flows(g, &map, &h, &sol.p);
        assert!(qi > 0.0 && qo > 0.0 && qin > qout);
        assert_close(qout + qi + qo, qin, 1e-12, "flow balance");
        loads.push(polar::load(g, &map, &sol.p));
    }
    let order = ((loads[0] - loads[1]) / (loads[1] - loads[2])).log2();
    assert!(order > 1.8 && order < 2.3, "order {order}, loads {loads:?}");
}
