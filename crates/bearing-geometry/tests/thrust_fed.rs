//! Fed pockets on thrust pads (jacking, hybrid operation): mass balance, the lift-off at
//! zero speed against the closed form of a recessed pad, coefficients against central
//! finite differences with the recess pressures re-balanced, hybrid tilting pads.

use bearing_geometry::thrust::{
    Operating, PivotKind, Pocket, PocketFeed, Restrictor, RestrictorKind, Support, ThrustBearing,
    ThrustModel,
};
use bearing_geometry::NewtonOptions;
use reynolds_core::Cavitation;

const MU: f64 = 0.03;

fn tilting(circ: f64) -> ThrustBearing {
    ThrustBearing::new(
        6,
        40f64.to_radians(),
        0.05,
        0.1,
        Support::Tilting {
            radial: 0.5,
            circumferential: circ,
            pivot: PivotKind::Point,
        },
    )
    .unwrap()
}

fn capillary() -> Restrictor {
    Restrictor::Capillary {
        diameter_m: 0.8e-3,
        length_m: 0.05,
    }
}

fn pocket(r: Restrictor, ps: f64, design: Option<f64>) -> Pocket {
    Pocket::new([0.3, 0.7], [0.3, 0.7], 0.5e-3)
        .unwrap()
        .fed(PocketFeed::new(ps, r, design).unwrap())
}

fn model(b: ThrustBearing, p: &[Pocket], n: usize) -> ThrustModel {
    ThrustModel::with_pockets(b, p, n, n, Cavitation::SwiftStieber).unwrap()
}

fn rest() -> Operating {
    Operating::new(MU, 0.0).unwrap()
}

/// Mass balance of the fed pad, at rest and running: restrictor flow plus the flow entering
/// at the leading edges equals the flow leaving at the trailing edges and the two arcs
/// (the solver-unit conversion of the restrictor flow, `q_u w`, checked).
#[test]
fn fed_pad_conserves_mass() {
    let m = model(tilting(0.6), &[pocket(capillary(), 2e6, None)], 31);
    let nw = NewtonOptions::default();
    for op in [Operating::new(MU, 300.0).unwrap(), rest()] {
        let t = m.at_film(30e-6, &op, 1.0, &nw).unwrap();
        let o = t.outputs;
        let out = o.flow_trailing_m3_per_s + o.flow_inner_m3_per_s + o.flow_outer_m3_per_s;
        let inflow = o.flow_supply_m3_per_s + o.flow_in_m3_per_s;
        eprintln!(
            "speed {}: supply {:.6e}, in {:.6e}, out {:.6e} m^3/s, pocket {:.4e} Pa, load {:.2} N",
            op.speed_rad_s,
            o.flow_supply_m3_per_s,
            o.flow_in_m3_per_s,
            out,
            o.pocket_pressure_pa,
            o.load_n
        );
        assert!((inflow - out).abs() < 1e-9 * inflow, "{inflow} vs {out}");
        // The capillary law: Q = g (Ps - Pr) per pad.
        let g = std::f64::consts::PI * 0.8e-3f64.powi(4) / (128.0 * MU * 0.05);
        let q = 6.0 * g * (2e6 - o.pocket_pressure_pa);
        assert!((q / o.flow_supply_m3_per_s - 1.0).abs() < 1e-9, "{q}");
    }
}

/// The land of a recessed sector pad at rest, an independent computation: in `(theta, s =
/// ln r)` the parallel film's Reynolds equation is Laplace's (the map is conformal), so the
/// pressure is `p_r phi` with `phi = 1` on the recess, `0` on the pad's edges, and the
/// pad's load and land flow are `p_r A_e` and `p_r h^3 K / (12 mu)`:
/// `A_e = int phi r dr dtheta`, `K` the flux of `phi` out of the recess (conformally
/// invariant). Vertex-centred finite volumes on a piecewise-uniform grid with nodes on the
/// recess edges (recess nodes Dirichlet), conjugate gradients to 1e-13.
fn land_reference(b: &ThrustBearing, p: &Pocket, n: usize) -> (f64, f64) {
    let (ae, k, _) = land_solve(b, p, n, false);
    (ae, k)
}

/// The land problem on `n` cells: `phi` (recess 1, no source) or, with `squeeze`, `psi`
/// (recess 0, source `e^{2s}` = r^2: the squeeze film `-lap psi = r^2`); returns the
/// integral `int f r dr dtheta`, the flux out of the recess (into it for `psi`, as a
/// positive number), and the recess's area.
fn land_solve(b: &ThrustBearing, p: &Pocket, n: usize, squeeze: bool) -> (f64, f64, f64) {
    let (r1, r2) = (b.inner_m, b.outer_m);
    let beta = b.arc_rad;
    let seg = |pts: [f64; 4], n: usize| -> Vec<f64> {
        let mut v = vec![pts[0]];
        for w in pts.windows(2) {
            let k = ((n as f64 * (w[1] - w[0]) / (pts[3] - pts[0])).round() as usize).max(2);
            v.extend((1..=k).map(|i| w[0] + (w[1] - w[0]) * i as f64 / k as f64));
        }
        v
    };
    let ra = |f: f64| (r1 + f * (r2 - r1)).ln();
    let t = seg(
        [
            0.0,
            p.circumferential[0] * beta,
            p.circumferential[1] * beta,
            beta,
        ],
        n,
    );
    let s = seg([r1.ln(), ra(p.radial[0]), ra(p.radial[1]), r2.ln()], n);
    let (nt, ns) = (t.len(), s.len());
    let tol = 1e-12;
    let recess = |i: usize, j: usize| {
        t[i] >= p.circumferential[0] * beta - tol
            && t[i] <= p.circumferential[1] * beta + tol
            && s[j] >= ra(p.radial[0]) - tol
            && s[j] <= ra(p.radial[1]) + tol
    };
    let edge = |i: usize, j: usize| i == 0 || j == 0 || i == nt - 1 || j == ns - 1;
    let free = |i: usize, j: usize| !edge(i, j) && !recess(i, j);
    let cv = |x: &[f64], i: usize| 0.5 * (x[(i + 1).min(x.len() - 1)] - x[i.saturating_sub(1)]);
    // Face conductances of free node (i, j) to its 4 neighbours.
    let nb = |i: usize, j: usize| {
        [
            (i + 1, j, cv(&s, j) / (t[i + 1] - t[i])),
            (i - 1, j, cv(&s, j) / (t[i] - t[i - 1])),
            (i, j + 1, cv(&t, i) / (s[j + 1] - s[j])),
            (i, j - 1, cv(&t, i) / (s[j] - s[j - 1])),
        ]
    };
    let idx = |i: usize, j: usize| i + j * nt;
    // A x = b over free nodes (others fixed: phi = 1 on the recess, 0 on the edges).
    let apply = |x: &[f64]| -> Vec<f64> {
        let mut y = vec![0.0; nt * ns];
        for j in 0..ns {
            for i in 0..nt {
                if free(i, j) {
                    let mut v = 0.0;
                    for (a, c, g) in nb(i, j) {
                        v += g * (x[idx(i, j)] - if free(a, c) { x[idx(a, c)] } else { 0.0 });
                    }
                    y[idx(i, j)] = v;
                }
            }
        }
        y
    };
    let vol = |i: usize, j: usize| {
        let lo = if j == 0 {
            s[0]
        } else {
            0.5 * (s[j - 1] + s[j])
        };
        let hi = if j == ns - 1 {
            s[ns - 1]
        } else {
            0.5 * (s[j] + s[j + 1])
        };
        let lo_t = if i == 0 {
            t[0]
        } else {
            0.5 * (t[i - 1] + t[i])
        };
        let hi_t = if i == nt - 1 {
            t[nt - 1]
        } else {
            0.5 * (t[i] + t[i + 1])
        };
        (hi_t - lo_t) * 0.5 * ((2.0 * hi).exp() - (2.0 * lo).exp())
    };
    let fixed = if squeeze { 0.0 } else { 1.0 };
    let mut rhs = vec![0.0; nt * ns];
    for j in 0..ns {
        for i in 0..nt {
            if free(i, j) {
                rhs[idx(i, j)] = if squeeze {
                    vol(i, j)
                } else {
                    nb(i, j)
                        .iter()
                        .filter(|(a, c, _)| recess(*a, *c))
                        .map(|x| x.2)
                        .sum()
                };
            }
        }
    }
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let mut x = vec![0.0; nt * ns];
    let mut r = rhs.clone();
    let mut d = r.clone();
    let mut rr = dot(&r, &r);
    let stop = 1e-26 * rr;
    for _ in 0..20 * (nt + ns) * 10 {
        if rr <= stop {
            break;
        }
        let ad = apply(&d);
        let a = rr / dot(&d, &ad);
        x.iter_mut().zip(&d).for_each(|(xi, di)| *xi += a * di);
        r.iter_mut().zip(&ad).for_each(|(ri, ai)| *ri -= a * ai);
        let rn = dot(&r, &r);
        let bcoef = rn / rr;
        rr = rn;
        d.iter_mut()
            .zip(&r)
            .for_each(|(di, ri)| *di = ri + bcoef * *di);
    }
    assert!(rr <= stop, "CG did not converge");
    let phi = |i: usize, j: usize| {
        if recess(i, j) {
            fixed
        } else if edge(i, j) {
            0.0
        } else {
            x[idx(i, j)]
        }
    };
    // K: flux from the recess into the free nodes.
    let mut k = 0.0;
    for j in 0..ns {
        for i in 0..nt {
            if free(i, j) {
                for (a, c, g) in nb(i, j) {
                    if recess(a, c) {
                        k += g * (fixed - phi(i, j)).abs();
                    }
                }
            }
        }
    }
    // A_e: phi over the control volumes, exact int e^{2s} ds per volume.
    let mut ae = 0.0;
    for j in 0..ns {
        for i in 0..nt {
            ae += phi(i, j) * vol(i, j);
        }
    }
    let [ta, tb] = p.circumferential.map(|f| f * beta);
    let [ra2, rb2] = p.radial.map(|f| (r1 + f * (r2 - r1)).powi(2));
    (ae, k, 0.5 * (rb2 - ra2) * (tb - ta))
}

/// Richardson extrapolation of three values on grids halved each time; returns the
/// extrapolated value and the observed order.
fn extrapolate(v: [f64; 3]) -> (f64, f64) {
    let order = ((v[0] - v[1]) / (v[1] - v[2])).log2();
    (v[2] + (v[2] - v[1]) / (2f64.powf(order) - 1.0), order)
}

/// Jacking at zero speed against the closed form of a recessed pad with a capillary.
///
/// Closed form (derived in [`land_reference`]'s terms): per pad the capillary passes
/// `g (P_s - p_r)` and the land takes `p_r h^3 K / (12 mu)`, so
/// `p_r = P_s / (1 + h^3 K / (12 mu g))`, the load is `W = N A_e p_r`, the flow
/// `Q = N g (P_s - p_r)`, and the film that carries `W` is
/// `h = (12 mu g (N A_e P_s / W - 1) / K)^(1/3)`. The lift-off supply pressure for a load `W`
/// (the film closing, no flow, `p_r = P_s`) is `W / (N A_e)`.
///
/// `A_e`, `K` come from the independent finite-volume solve on 80, 160, 320 cells,
/// Richardson-extrapolated (observed order ~4/3: the recess's re-entrant corners, where
/// `phi ~ r^(2/3)`). The model's `A_e`, `K` (from its load, pocket pressure and supply flow)
/// on 21, 41, 81 nodes converge to them at the same order; its values at 81 nodes agree
/// with the closed form to its own discretization error there (the 41-81 difference over
/// `2^q - 1`, times 2 for safety).
#[test]
fn jacking_lift_off_matches_the_closed_form() {
    let b = tilting(0.6);
    let p = pocket(capillary(), 2e6, None);
    let (ps, h, n_pads) = (2e6, 30e-6, 6.0);
    let g = std::f64::consts::PI * 0.8e-3f64.powi(4) / (128.0 * MU * 0.05);
    let mut ae = [0.0; 3];
    let mut k = [0.0; 3];
    for (c, n) in [80, 160, 320].into_iter().enumerate() {
        (ae[c], k[c]) = land_reference(&b, &p, n);
    }
    let ((ae_ref, qa), (k_ref, qk)) = (extrapolate(ae), extrapolate(k));
    eprintln!("reference A_e {ae:?} -> {ae_ref:.7e} (order {qa:.2}), K {k:?} -> {k_ref:.6} (order {qk:.2})");
    let nw = NewtonOptions::default();
    let mut model_ae = [0.0; 3];
    let mut model_k = [0.0; 3];
    let mut finest = None;
    for (c, n) in [21, 41, 81].into_iter().enumerate() {
        let t = model(b, &[p], n).at_film(h, &rest(), 1.0, &nw).unwrap();
        let o = t.outputs;
        let pr = o.pocket_pressure_pa;
        model_ae[c] = o.load_n / (n_pads * pr);
        model_k[c] = 12.0 * MU * o.flow_supply_m3_per_s / (n_pads * pr * h.powi(3));
        finest = Some(o);
    }
    let ((mae, qma), (mk, qmk)) = (extrapolate(model_ae), extrapolate(model_k));
    eprintln!(
        "model A_e {model_ae:?} -> {mae:.7e} (order {qma:.2}), K {model_k:?} -> {mk:.6} (order {qmk:.2})"
    );
    for q in [qma, qmk] {
        assert!(q > 1.0 && q < 2.2, "observed order {q}");
    }
    // Extrapolated limits agree within the extrapolations' own uncertainty (their last
    // correction).
    let unc_ae = (ae_ref - ae[2]).abs() + (mae - model_ae[2]).abs();
    let unc_k = (k_ref - k[2]).abs() + (mk - model_k[2]).abs();
    assert!(
        (mae - ae_ref).abs() < unc_ae,
        "A_e {mae} vs {ae_ref} (+- {unc_ae})"
    );
    assert!((mk - k_ref).abs() < unc_k, "K {mk} vs {k_ref} (+- {unc_k})");
    // The closed form against the finest model.
    let o = finest.unwrap();
    let pr = ps / (1.0 + h.powi(3) * k_ref / (12.0 * MU * g));
    let (w, q) = (n_pads * ae_ref * pr, n_pads * g * (ps - pr));
    let err = |v: [f64; 3], q: f64| 2.0 * (v[2] - v[1]).abs() / (2f64.powf(q) - 1.0) / v[2].abs();
    let (e_ae, e_k) = (err(model_ae, qma), err(model_k, qmk));
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    eprintln!(
        "closed form: p_r {pr:.6e} Pa, W {w:.3} N, Q {q:.6e} m^3/s; model (81): {:.6e}, {:.3}, {:.6e}; \
         estimated model errors A_e {e_ae:.2e}, K {e_k:.2e}",
        o.pocket_pressure_pa, o.load_n, o.flow_supply_m3_per_s
    );
    // p_r and Q depend on K only, W on A_e and K.
    let kq = h.powi(3) * k_ref / (12.0 * MU * g) / (1.0 + h.powi(3) * k_ref / (12.0 * MU * g));
    assert!(rel(o.pocket_pressure_pa, pr) < kq * e_k, "p_r");
    assert!(rel(o.load_n, w) < e_ae + kq * e_k, "W");
    assert!(rel(o.flow_supply_m3_per_s, q) < e_k, "Q");
    // The film for a load, and the lift-off pressure of that load.
    let w0 = 10_000.0;
    let h0 = (12.0 * MU * g * (n_pads * ae_ref * ps / w0 - 1.0) / k_ref).cbrt();
    let t = model(b, &[p], 81).for_load(w0, &rest(), 1.0, &nw).unwrap();
    let lift = w0 / (n_pads * ae_ref);
    eprintln!(
        "load {w0} N at rest: film {:.5e} m (closed form {h0:.5e}); lift-off supply pressure {lift:.5e} Pa",
        t.outputs.hpivot_m
    );
    assert!(rel(t.outputs.hpivot_m, h0) < e_ae + e_k, "film");
    assert!((t.outputs.load_n / w0 - 1.0).abs() < 1e-8);
    // Lift-off: the pocket pressure tends to the supply as the film closes, so the load at
    // a vanishing film is N A_e P_s: the supply pressure W / (N A_e) lifts the load W.
    let tiny = model(b, &[p], 81).at_film(1e-7, &rest(), 1.0, &nw).unwrap();
    let w_closed = n_pads * model_ae[2] * ps;
    assert!(
        rel(tiny.outputs.load_n, w_closed) < 1e-5,
        "{} vs {w_closed}",
        tiny.outputs.load_n
    );
}

fn taper_land() -> ThrustBearing {
    ThrustBearing::new(
        6,
        40f64.to_radians(),
        0.05,
        0.1,
        Support::TaperLand {
            taper_m: 20e-6,
            land_fraction: 0.3,
        },
    )
    .unwrap()
}

fn orifice() -> Restrictor {
    Restrictor::Orifice {
        diameter_m: 0.5e-3,
        discharge_coefficient: 0.7,
        density_kg_m3: Some(870.0),
    }
}

/// The coefficients of fed pads equal central differences of the nonlinear load and
/// moments with the recess pressures re-balanced by their restrictors (and tilting pads
/// re-equilibrated), at rest (pads held) and running, capillary and orifice (its closure
/// nonlinear), fixed and tilting pads: step 1e-4 of the film, tolerance 1e-3 of the direct
/// terms (central-difference truncation ~1e-8, closure tolerance 1e-12).
#[test]
fn fed_coefficients_are_derivatives_with_recesses_rebalanced() {
    let nw = NewtonOptions::default();
    let running = Operating::new(MU, 300.0).unwrap();
    let cases = [
        (taper_land(), capillary(), rest(), 40e-6),
        (taper_land(), orifice(), running, 25e-6),
        (tilting(0.6), capillary(), rest(), 30e-6),
        (tilting(0.6), orifice(), running, 30e-6),
    ];
    for (b, r, op, h) in cases {
        let m = model(b, &[pocket(r, 2e6, None)], 25);
        let t = m.at_film(h, &op, 1e-6, &nw).unwrap();
        let k = t.collar.k;
        let dh = 1e-4 * h;
        let w = |x: f64| m.at_film(x, &op, 1e-6, &nw).unwrap().outputs.load_n;
        let fd = -(w(h + dh) - w(h - dh)) / (2.0 * dh);
        eprintln!(
            "{:?} {r:?} speed {}: kzz {:.7e}, fd {fd:.7e}",
            b.support, op.speed_rad_s, k[0][0]
        );
        assert!((k[0][0] - fd).abs() < 1e-3 * fd.abs(), "kzz");
        let d = 1e-4 * h / b.outer_m;
        let plus = m.misaligned(h, d, 0.0, &op, &nw).unwrap();
        let minus = m.misaligned(h, -d, 0.0, &op, &nw).unwrap();
        for i in 0..3 {
            let fd = -(plus[i] - minus[i]) / (2.0 * d);
            let s = if i == 0 { k[1][1] / b.outer_m } else { k[1][1] };
            eprintln!("  k[{i}][1] = {:.7e}, fd {fd:.7e}", k[i][1]);
            assert!((k[i][1] - fd).abs() < 1e-3 * s.abs(), "k[{i}][1]");
        }
    }
}

/// Hybrid tilting pads with a fed pocket over the pivot (thesis 4.1.4's case) carry a load
/// at speed: the load Newton converges to the load (1e-8) with the pads tilted (converging
/// films) and the pocket pressurized (above the supply at the heavier loads, where the
/// pocket returns oil through its restrictor).
#[test]
fn hybrid_tilting_pads_with_a_fed_pocket_solve() {
    let nw = NewtonOptions::default();
    let op = Operating::new(MU, 300.0).unwrap();
    for pivot in [PivotKind::Point, PivotKind::Line] {
        let b = ThrustBearing::new(
            6,
            40f64.to_radians(),
            0.05,
            0.1,
            Support::Tilting {
                radial: 0.5,
                circumferential: 0.6,
                pivot,
            },
        )
        .unwrap();
        let p = Pocket::new([0.35, 0.65], [0.45, 0.75], 0.5e-3)
            .unwrap()
            .fed(PocketFeed::new(2e6, capillary(), None).unwrap());
        let m = model(b, &[p], 31);
        for load in [5e3, 2e4, 5e4] {
            let t = m.for_load(load, &op, 1.0, &nw).unwrap();
            let o = t.outputs;
            eprintln!(
                "{pivot:?} {load} N: hmin {:.4e} m, pitch {:.4e}, pocket {:.4e} Pa, supply {:.4e} m^3/s, {} its",
                o.hmin_m, o.pitch_rad, o.pocket_pressure_pa, o.flow_supply_m3_per_s, t.iterations
            );
            assert!((o.load_n / load - 1.0).abs() < 1e-8);
            assert!(o.pitch_rad > 0.0 && o.pocket_pressure_pa > 0.0);
        }
    }
}

/// The axial damping of a jacking pad at rest against the squeeze film of the recessed pad
/// (an independent computation, as [`jacking_lift_off_matches_the_closed_form`]): with the
/// collar approaching at `v`, the pressure is `12 mu v psi / h^3 + dp_r phi` (`-lap psi = r^2`
/// on the land, `psi = 0` on the recess and the edges); the recess balance, restrictor
/// `-g dp_r` plus the recess's squeezed volume `v A_r` plus the land's squeeze flow into the
/// recess `v J` equal to the land flow `dp_r h^3 K / (12 mu)`, gives
/// `dp_r = v (A_r + J) / (g + h^3 K / (12 mu))`, and `c_zz = N (12 mu Psi / h^3 + A_e
/// dp_r / v)` with `Psi = int psi dA`. The shape factors extrapolated from 80, 160, 320
/// cells; the model's czz (pads held, at rest, velocity responses of the two linear solves)
/// on 21, 41, 81 nodes extrapolated to the same limit within the extrapolations' last
/// corrections.
#[test]
fn jacking_squeeze_damping_matches_the_recessed_pad() {
    let b = tilting(0.6);
    let p = pocket(capillary(), 2e6, None);
    let (h, n_pads): (f64, f64) = (30e-6, 6.0);
    let g = std::f64::consts::PI * 0.8e-3f64.powi(4) / (128.0 * MU * 0.05);
    let czz_ref = |n: usize| {
        let (ae, k, _) = land_solve(&b, &p, n, false);
        let (psi, j, ar) = land_solve(&b, &p, n, true);
        let dpr = (ar + j) / (g + h.powi(3) * k / (12.0 * MU));
        n_pads * (12.0 * MU * psi / h.powi(3) + ae * dpr)
    };
    let r = [czz_ref(80), czz_ref(160), czz_ref(320)];
    let (cref, qr) = extrapolate(r);
    let nw = NewtonOptions::default();
    let mut c = [0.0; 3];
    for (i, n) in [21, 41, 81].into_iter().enumerate() {
        c[i] = model(b, &[p], n)
            .at_film(h, &rest(), 1e-3, &nw)
            .unwrap()
            .czz_n_s_per_m;
    }
    let (cm, qm) = extrapolate(c);
    eprintln!("czz reference {r:?} -> {cref:.6e} (order {qr:.2}); model {c:?} -> {cm:.6e} (order {qm:.2})");
    let unc = (cref - r[2]).abs() + (cm - c[2]).abs();
    assert!((cm - cref).abs() < unc, "czz {cm} vs {cref} (+- {unc})");
    assert!((c[2] / cref - 1.0).abs() < 0.01);
}

/// A restrictor sized by its design pressure ratio: at rest, at the level design film, the
/// pocket sits at that ratio of the supply (capillary and orifice; 1e-6, the held recess of
/// the sizing solve), and at another film it moves away from it the way the law says
/// (thinner film: higher pocket pressure).
#[test]
fn design_ratio_restrictors_hold_the_ratio_at_the_design_film() {
    let nw = NewtonOptions::default();
    let (ps, hd, beta) = (2e6, 40e-6, 0.4);
    for kind in [RestrictorKind::Capillary, RestrictorKind::Orifice] {
        let r = Restrictor::Design {
            kind,
            pressure_ratio: beta,
        };
        let m = model(tilting(0.6), &[pocket(r, ps, Some(hd))], 31);
        let at = |h: f64| {
            m.at_film(h, &rest(), 1.0, &nw)
                .unwrap()
                .outputs
                .pocket_pressure_pa
                / ps
        };
        let (design, thin) = (at(hd), at(0.7 * hd));
        eprintln!("{kind:?}: p_r/P_s {design:.8} at the design film, {thin:.6} at 0.7 of it");
        assert!((design - beta).abs() < 1e-6, "{design}");
        assert!(thin > beta);
    }
    assert!(PocketFeed::new(
        ps,
        Restrictor::Design {
            kind: RestrictorKind::Capillary,
            pressure_ratio: 0.5
        },
        None
    )
    .is_err());
}
