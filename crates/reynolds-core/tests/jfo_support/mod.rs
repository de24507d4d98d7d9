//! Helpers of the JFO tests: quadrature, bisection and the fitted observed order (each test
//! uses some of them).
#![allow(dead_code)]

use std::f64::consts::PI;

/// Gauss-Legendre nodes and weights on [-1, 1] (Newton on the Legendre polynomial).
pub fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|k| {
            let mut x = (PI * (k as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 0.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for m in 2..=n {
                    let p2 = ((2 * m - 1) as f64 * x * p1 - (m - 1) as f64 * p0) / m as f64;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            (x, 2.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}

/// Composite Gauss-Legendre quadrature of `f` over `[a, b]`.
pub fn quad(f: &dyn Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    let gl = gauss_legendre(12);
    let panels = 64;
    let w = (b - a) / panels as f64;
    let mut s = 0.0;
    for k in 0..panels {
        let (lo, hi) = (a + k as f64 * w, a + (k + 1) as f64 * w);
        for &(x, wt) in &gl {
            s += 0.5 * (hi - lo) * wt * f(0.5 * (lo + hi) + 0.5 * (hi - lo) * x);
        }
    }
    s
}

pub fn bisect(f: &dyn Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let flo = f(lo);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if (f(mid) > 0.0) == (flo > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Observed order: the least-squares slope of `log |error|` against `log spacing` over the
/// grid sequence (the fronts fall at a different place in their cells on every grid, so the
/// error is not a smooth function of the spacing and two-grid ratios scatter; the fit over a
/// sequence of nine grids measures the trend).
pub fn fitted_order(spacing: &[f64], errors: &[f64]) -> f64 {
    let xs: Vec<f64> = spacing.iter().map(|s| s.ln()).collect();
    let ys: Vec<f64> = errors.iter().map(|e| e.abs().ln()).collect();
    let n = xs.len() as f64;
    let (mx, my) = (xs.iter().sum::<f64>() / n, ys.iter().sum::<f64>() / n);
    let sxy: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = xs.iter().map(|x| (x - mx) * (x - mx)).sum();
    sxy / sxx
}
