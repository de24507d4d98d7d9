//! A consistent sub-cell rupture scheme on the infinitely long bearing (issue 11, part 3): a
//! study of the labelling rule, the closure and the quadrature that make the discrete
//! Swift-Stieber solution continuous in the film's parameters, before they are carried to
//! two-dimensional films (docs/rupture-boundary.md, "Cut control volumes").
//!
//! Film `h = 1 + eps cos theta` moving at `dh/dtau = v cos theta`, on `[0, 2 pi]`, ambient
//! pressure at `theta = 0`, uniform nodes `theta_i = i d`. The finite-volume balance of a node
//! is the one of `reynolds_core::assembly`: `F_{i+1/2} - F_{i-1/2} = -12 hdot_i |V_i|` with the
//! face flux `F_f = 6 h_f - g_f (p_right - p_left)`, `g_f = h_f^3 / d`. The rupture point `s`
//! is an unknown, and the control volumes are cut there:
//!
//! - **Labelling.** The film nodes are those whose control volume
//!   `[theta_{i-1/2}, theta_{i+1/2}]` meets the film `[0, s]`: `i = 1..k` with
//!   `theta_{k-1/2} < s <= theta_{k+1/2}` (node `k` may lie up to half a cell beyond `s`; its
//!   value is then the smooth continuation of the film pressure).
//! - **Cut volume.** Node `k`'s volume is `[theta_{k-1/2}, s]` (width `w`), and the flux at the
//!   boundary, where `dp/dtheta = 0`, is the Couette flux `6 h(s)`:
//!   `6 h(s) - F_{k-1/2} = -12 hdot_k w`.
//! - **Closure** (fixes `s`): `p_k = int_s^{theta_k} q`, with `q = dp/dtheta = (6 h - F) / h^3`
//!   expanded at `s` (`q(s) = 0`; `q'(s) = (6 h' + 12 hdot) / h^3` from the equation), to
//!   third order, less the phase-dependent part of the midpoint rule's error,
//!   `d^2/24 q''(s) (theta_k - s)`: the discrete `p_k` is a midpoint sum of `q` over the faces,
//!   and the closure compares it with what that sum gives ([`Variant::matched_closure`]).
//! - **Quadrature.** Control-volume (midpoint) sums, the cut volume weighted by the integral
//!   of the double-root parabola plus the midpoint rule's correction at its west face,
//!   `c (w^3/3 - d^2 w / 12)` (`c = q'(s)/2`; [`Variant::matched_quadrature`]).
//!
//! Why it is continuous: when `s` reaches `theta_{k+1/2}`, node `k + 1` joins with an empty
//! volume; its balance says `F_{k+1/2} = 6 h(s)`, so `p_{k+1} = p_k` and node `k`'s balance is
//! the old cut one; the closures at `theta_k - s = -d/2` and `theta_{k+1} - s = +d/2` are
//! equal (their odd terms cancel), and the cut weight at `w = d`, `c d^3/4`, is the full
//! volume's `p_k d`. Both labellings give the same field and the same force at the switch.
//!
//! Why it converges smoothly: a static error that depends on where `s` falls in its cell at
//! order `d^m` puts an error of order `d^(m-1)` into the derivatives (stiffness, damping),
//! because the phase `s/d` moves by `(ds/deps)/d`. With the plain parabola closure or the
//! exact parabola integral as the cut weight, `m = 3` and the derivatives' errors are second
//! order but erratic; with both matched, the phase-dependent part is smaller, and the errors of
//! the rupture angle, the force and the exact derivatives of the discrete force decrease
//! monotonically at second order from 50 intervals on (asserted below).

use std::f64::consts::PI;

/// Simpson's rule of `f` over `[a, b]` with `n` (even) intervals.
fn simpson(f: &dyn Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let hs = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for k in 1..n {
        s += if k % 2 == 1 { 4.0 } else { 2.0 } * f(a + k as f64 * hs);
    }
    s * hs / 3.0
}

/// The semi-analytic Swift-Stieber solution with squeeze `hdot = v cos theta`: the flux
/// `F = 6 h - h^3 p'` obeys `F' = -12 hdot`, so `F(theta) = 6 h_r + 12 v (sin theta_r -
/// sin theta)`, and `theta_r` is the root of `int_0^theta_r p' = 0` (bisection on a Simpson
/// quadrature; `v = 0` is the classical condition, e.g. Hamrock, Fundamentals of Fluid Film
/// Lubrication, ch. 8). Force by parts: `Fx = int p' sin`, `Fy = -int p' cos`.
fn exact_force(eps: f64, v: f64) -> [f64; 2] {
    let h = |t: f64| 1.0 + eps * t.cos();
    let q =
        |t: f64, tr: f64| (6.0 * (h(t) - h(tr)) - 12.0 * v * (tr.sin() - t.sin())) / h(t).powi(3);
    let g = |tr: f64| simpson(&|t| q(t, tr), 0.0, tr, 20_000);
    let (mut lo, mut hi) = (PI, 2.0 * PI - 1e-9);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let tr = 0.5 * (lo + hi);
    [
        simpson(&|t| q(t, tr) * t.sin(), 0.0, tr, 20_000),
        -simpson(&|t| q(t, tr) * t.cos(), 0.0, tr, 20_000),
    ]
}

/// The semi-analytic rupture angle at `v = 0`.
fn exact_rupture(eps: f64) -> f64 {
    let h = |t: f64| 1.0 + eps * t.cos();
    let g = |tr: f64| simpson(&|t| (h(t) - h(tr)) / h(t).powi(3), 0.0, tr, 20_000);
    let (mut lo, mut hi) = (PI, 2.0 * PI - 1e-9);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Which parts of the scheme are matched to the discrete sums.
#[derive(Clone, Copy)]
struct Variant {
    /// Closure with the cubic term and the midpoint correction (else `p_k = c (s-theta_k)^2`).
    matched_closure: bool,
    /// Cut weight `c (w^3/3 - d^2 w/12)` (else the parabola's integral `c w^3/3`).
    matched_quadrature: bool,
}

const MATCHED: Variant = Variant {
    matched_closure: true,
    matched_quadrature: true,
};

/// The discrete long bearing.
struct Front {
    eps: f64,
    v: f64,
    d: f64,
    var: Variant,
}

impl Front {
    fn new(eps: f64, v: f64, n: usize, var: Variant) -> Front {
        Front {
            eps,
            v,
            d: 2.0 * PI / n as f64,
            var,
        }
    }

    fn h(&self, t: f64) -> f64 {
        1.0 + self.eps * t.cos()
    }

    fn hdot(&self, t: f64) -> f64 {
        self.v * t.cos()
    }

    /// Last film node `k` for boundary `s`: `theta_{k-1/2} < s <= theta_{k+1/2}`.
    fn last(&self, s: f64) -> usize {
        ((s / self.d - 0.5).ceil() as usize).max(1)
    }

    /// Pressures `p_0..p_k` for a boundary at `s`: the balances, the cut volume's with the
    /// boundary flux `6 h(s)`, marched from `s` back to the inlet (the closure left out).
    fn pressures(&self, s: f64) -> Vec<f64> {
        let (k, d) = (self.last(s), self.d);
        let w = s - (k as f64 - 0.5) * d;
        // Face fluxes F_{i-1/2}, i = 1..k.
        let mut f = vec![0.0; k + 1];
        f[k] = 6.0 * self.h(s) + 12.0 * self.hdot(k as f64 * d) * w;
        for i in (1..k).rev() {
            f[i] = f[i + 1] + 12.0 * self.hdot(i as f64 * d) * d;
        }
        let mut p = vec![0.0; k + 1];
        for i in 1..=k {
            let hf = self.h((i as f64 - 0.5) * d);
            p[i] = p[i - 1] + (6.0 * hf - f[i]) * d / hf.powi(3);
        }
        p
    }

    /// `q'(s)` and `q''(s)` of `q = (6 h - F) / h^3` (`6 h - F` vanishes at `s`).
    fn q_derivatives(&self, s: f64) -> (f64, f64) {
        let (sn, cs) = s.sin_cos();
        let h = self.h(s);
        let (h1, h2) = (-self.eps * sn, -self.eps * cs);
        let n1 = 6.0 * h1 + 12.0 * self.v * cs;
        let n2 = 6.0 * h2 - 12.0 * self.v * sn;
        (n1 / h.powi(3), n2 / h.powi(3) - 6.0 * n1 * h1 / h.powi(4))
    }

    /// The closure's pressure at a node `delta` from the boundary.
    fn closure(&self, s: f64, delta: f64) -> f64 {
        let (q1, q2) = self.q_derivatives(s);
        let mut p = 0.5 * q1 * delta * delta;
        if self.var.matched_closure {
            p += q2 * delta.powi(3) / 6.0 - self.d * self.d / 24.0 * q2 * delta;
        }
        p
    }

    fn residual(&self, s: f64) -> f64 {
        let p = self.pressures(s);
        let k = p.len() - 1;
        p[k] - self.closure(s, k as f64 * self.d - s)
    }

    /// The rupture point: the first sign change of the closure residual in `(pi, 2 pi)` on a
    /// scan, then bisection (the residual is continuous in `s`).
    fn rupture(&self) -> f64 {
        let m = 2000;
        let (a, b) = (PI + 1e-6, 2.0 * PI - 1e-6);
        let x = |q: usize| a + (b - a) * q as f64 / m as f64;
        let q = (0..m)
            .find(|&q| self.residual(x(q)) > 0.0 && self.residual(x(q + 1)) <= 0.0)
            .expect("sign change of the closure residual");
        let (mut lo, mut hi) = (x(q), x(q + 1));
        while hi - lo > 1e-15 {
            let mid = 0.5 * (lo + hi);
            if self.residual(mid) > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }

    /// Force `[Fx, Fy] = -int p (cos, sin)` over the (cut) control volumes.
    fn force(&self) -> [f64; 2] {
        let s = self.rupture();
        let p = self.pressures(s);
        let (k, d) = (p.len() - 1, self.d);
        let w = s - (k as f64 - 0.5) * d;
        let c = 0.5 * self.q_derivatives(s).0;
        let cut = if self.var.matched_quadrature {
            c * (w.powi(3) / 3.0 - d * d * w / 12.0)
        } else {
            c * w.powi(3) / 3.0
        };
        let mut f = [0.0, 0.0];
        for (i, &pi) in p.iter().enumerate().skip(1) {
            let wt = if i == k { cut } else { pi * d };
            let (sn, cs) = (i as f64 * d).sin_cos();
            f[0] -= wt * cs;
            f[1] -= wt * sn;
        }
        f
    }
}

fn norm(a: [f64; 2]) -> f64 {
    a[0].hypot(a[1])
}

fn diff(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

/// Central difference of a force function.
fn central(f: &dyn Fn(f64) -> [f64; 2], step: f64) -> [f64; 2] {
    let (a, b) = (f(step), f(-step));
    [(a[0] - b[0]) / (2.0 * step), (a[1] - b[1]) / (2.0 * step)]
}

/// Least-squares slope of `-log(err)` against `log(n)`.
fn fitted_order(n: &[usize], e: &[f64]) -> f64 {
    let x: Vec<f64> = n.iter().map(|&v| (v as f64).ln()).collect();
    let y: Vec<f64> = e.iter().map(|v| -v.ln()).collect();
    let k = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / k, y.iter().sum::<f64>() / k);
    let sxy: f64 = x.iter().zip(&y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
    sxy / sxx
}

/// Grids from 50 to 800 intervals, each about sqrt(2) finer than the last.
const INTERVALS: [usize; 9] = [50, 71, 100, 141, 200, 283, 400, 566, 800];
const EPS: f64 = 0.6;
/// Step of the central differences of the discrete force (smooth in `eps` and `v`: see
/// [`cut_volume_force_is_continuous_across_a_labelling_switch`]); its truncation error is
/// about `1e-10` of the coefficients, far below the discretization errors measured.
const STEP: f64 = 1e-5;
/// Smallest and largest ratio of two errors one sqrt(2) refinement apart: 2 for a second-order
/// error; the margin is for the next order where the leading term of a component is small
/// (measured, matched scheme: rupture angle, force and stiffness 1.93 to 2.04; damping 1.60 to
/// 2.77, its error norm mixing two components of different signs before 200 intervals). The
/// plain closure's stiffness and damping errors are not monotone (ratios 0.72 and 0.54).
const RATIO: (f64, f64) = (1.5, 3.0);

/// Relative errors (rupture angle in rad; force, stiffness `dF/deps` and damping `dF/dv`
/// against their norms) on each grid of [`INTERVALS`].
fn errors(var: Variant) -> [Vec<f64>; 4] {
    let tr = exact_rupture(EPS);
    let f0 = exact_force(EPS, 0.0);
    let k0 = central(&|e| exact_force(EPS + e, 0.0), 1e-4);
    let b0 = central(&|v| exact_force(EPS, v), 1e-4);
    let mut out: [Vec<f64>; 4] = Default::default();
    for n in INTERVALS {
        let s = Front::new(EPS, 0.0, n, var).rupture();
        let f = Front::new(EPS, 0.0, n, var).force();
        let k = central(&|e| Front::new(EPS + e, 0.0, n, var).force(), STEP);
        let b = central(&|v| Front::new(EPS, v, n, var).force(), STEP);
        let e = [
            (s - tr).abs(),
            norm(diff(f, f0)) / norm(f0),
            norm(diff(k, k0)) / norm(k0),
            norm(diff(b, b0)) / norm(b0),
        ];
        eprintln!(
            "{n:>4}: theta_r {:.3e} rad, F {:.3e}, K {:.3e}, B {:.3e} (relative)",
            e[0], e[1], e[2], e[3]
        );
        for (o, v) in out.iter_mut().zip(e) {
            o.push(v);
        }
    }
    out
}

/// The matched scheme: the errors of the rupture angle, the force, and the stiffness and
/// damping (exact derivatives of the discrete force, the boundary's motion included) against
/// the semi-analytic solution decrease monotonically, by a factor of [`RATIO`] per sqrt(2)
/// refinement, from 50 intervals on, and their least-squares orders over [`INTERVALS`] are 2
/// within 0.1. The
/// variant with the plain parabola closure is printed: its stiffness and damping errors
/// are not monotone.
#[test]
fn cut_volume_errors_decrease_smoothly_at_second_order() {
    eprintln!("plain closure:");
    errors(Variant {
        matched_closure: false,
        ..MATCHED
    });
    eprintln!("matched closure and quadrature:");
    let e = errors(MATCHED);
    for (name, seq) in ["rupture angle", "force", "stiffness", "damping"]
        .iter()
        .zip(&e)
    {
        let order = fitted_order(&INTERVALS, seq);
        eprintln!("{name}: least-squares order {order:.3}");
        assert!((order - 2.0).abs() < 0.1, "{name}: order {order:.3}");
        for (q, w) in seq.windows(2).enumerate() {
            let r = w[0] / w[1];
            assert!(
                r > RATIO.0 && r < RATIO.1,
                "{name}: error ratio {r:.3} from {} to {} intervals",
                INTERVALS[q],
                INTERVALS[q + 1]
            );
        }
    }
}

/// Largest and median `|second difference|` of `Fx` and `Fy` over 81 values of `eps` spaced
/// `de` around `ec`, on `n` intervals.
fn second_differences(ec: f64, de: f64, n: usize, var: Variant) -> (f64, f64) {
    let f: Vec<[f64; 2]> = (-40..=40)
        .map(|q| Front::new(ec + q as f64 * de, 0.0, n, var).force())
        .collect();
    let mut d2: Vec<f64> = (1..f.len() - 1)
        .flat_map(|q| (0..2).map(move |c| (c, q)))
        .map(|(c, q)| (f[q + 1][c] - 2.0 * f[q][c] + f[q - 1][c]).abs())
        .collect();
    d2.sort_by(f64::total_cmp);
    (d2[d2.len() - 1], d2[d2.len() / 2])
}

/// At the eccentricity where the rupture point crosses a face midpoint (node `k + 1` joins the
/// film), the force of the matched scheme is smooth: over a sweep of 81 eccentricities its
/// largest second difference is within 1.5 times the median one, and it shrinks by more than
/// 10 when the step is divided by 4 (16 for a smooth force, 4 at a kink, 1 at a jump). The
/// same sweep with the parabola's integral as the cut weight finds the jump
/// (`c d^3/3 - c d^3/4` at the switch): the check can fail.
#[test]
fn cut_volume_force_is_continuous_across_a_labelling_switch() {
    let n = 100;
    let d = 2.0 * PI / n as f64;
    let s0 = Front::new(EPS, 0.0, n, MATCHED).rupture();
    let target = ((s0 / d - 0.5).round() + 0.5) * d;
    let (mut lo, mut hi) = (EPS - 0.1, EPS + 0.1);
    let below = Front::new(lo, 0.0, n, MATCHED).rupture() < target;
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if (Front::new(mid, 0.0, n, MATCHED).rupture() < target) == below {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let ec = 0.5 * (lo + hi);
    let last =
        |e: f64| Front::new(e, 0.0, n, MATCHED).last(Front::new(e, 0.0, n, MATCHED).rupture());
    assert_ne!(
        last(ec - 1e-4),
        last(ec + 1e-4),
        "the sweep crosses a switch"
    );
    let naive = Variant {
        matched_quadrature: false,
        ..MATCHED
    };
    for (name, var, smooth) in [
        ("matched", MATCHED, true),
        ("parabola weight", naive, false),
    ] {
        let (m1, med1) = second_differences(ec, 1e-4, n, var);
        let (m4, med4) = second_differences(ec, 2.5e-5, n, var);
        eprintln!(
            "{name}: eps_c {ec:.6}: step 1e-4: max {m1:.3e} median {med1:.3e}; \
             step 2.5e-5: max {m4:.3e} median {med4:.3e}"
        );
        if smooth {
            assert!(m4 <= 1.5 * med4, "{name}: max {m4:.3e} median {med4:.3e}");
            assert!(m1 / m4 > 10.0, "{name}: max shrinks by {:.2} only", m1 / m4);
        } else {
            assert!(
                m1 / m4 < 2.0,
                "{name}: the jump is not seen ({:.2})",
                m1 / m4
            );
        }
    }
}
