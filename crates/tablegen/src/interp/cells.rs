//! One-dimensional interpolation within a cell: linear, and monotone piecewise cubic
//! Hermite (PCHIP, Fritsch-Carlson with SciPy's end slopes).

/// Linear interpolation in the cell [x0, x1]; an infinite end makes the cell infinite.
pub(super) fn linear(x0: f64, x1: f64, y0: f64, y1: f64, u: f64) -> f64 {
    let t = (u - x0) / (x1 - x0);
    if y0 == y1 {
        y0
    } else if y0.is_finite() && y1.is_finite() {
        y0 + t * (y1 - y0)
    } else {
        (1.0 - t) * y0 + t * y1
    }
}

/// PCHIP on the cell [xs[c], xs[c+1]] of the nodes `xs` (at most one node each side of the
/// cell), values `ys`; non-finite neighbours outside the cell are treated as absent.
pub(super) fn pchip_cell(xs: &[f64], ys: &[f64], c: usize, u: f64) -> f64 {
    let (x0, x1, y0, y1) = (xs[c], xs[c + 1], ys[c], ys[c + 1]);
    if !(y0.is_finite() && y1.is_finite()) {
        return linear(x0, x1, y0, y1, u);
    }
    // Secant of the interval [k, k+1] when both its values are finite.
    let secant = |k: usize| -> Option<(f64, f64)> {
        if k + 1 >= xs.len() || !(ys[k].is_finite() && ys[k + 1].is_finite()) {
            return None;
        }
        let h = xs[k + 1] - xs[k];
        Some((h, (ys[k + 1] - ys[k]) / h))
    };
    let slope = |k: usize| -> f64 {
        let left = if k >= 1 { secant(k - 1) } else { None };
        let right = secant(k);
        match (left, right) {
            (Some((h0, d0)), Some((h1, d1))) => {
                if d0 == 0.0 || d1 == 0.0 || d0.signum() != d1.signum() {
                    0.0
                } else {
                    let w1 = 2.0 * h1 + h0;
                    let w2 = h1 + 2.0 * h0;
                    (w1 + w2) / (w1 / d0 + w2 / d1)
                }
            }
            // One-sided: SciPy's three-point end formula when the next secant exists.
            (None, Some((h0, d0))) => edge(
                h0,
                d0,
                if k + 1 < xs.len() {
                    secant(k + 1)
                } else {
                    None
                },
            ),
            (Some((h0, d0)), None) => edge(h0, d0, if k >= 2 { secant(k - 2) } else { None }),
            (None, None) => 0.0,
        }
    };
    let m0 = slope(c);
    let m1 = slope(c + 1);
    // Beyond the axis (extrapolation): a straight line with the end slope, as ROSS does.
    if u < x0 {
        return y0 + m0 * (u - x0);
    }
    if u > x1 {
        return y1 + m1 * (u - x1);
    }
    let h = x1 - x0;
    let t = (u - x0) / h;
    let t2 = t * t;
    let s = 1.0 - t;
    // Hermite form h00 y0 + h01 y1 + h (h10 m0 + h11 m1), with h00 = 1 - h01 so that a
    // constant stays exactly constant.
    let h10 = t * s * s;
    let h01 = t2 * (3.0 - 2.0 * t);
    let h11 = t2 * (t - 1.0);
    y0 + h01 * (y1 - y0) + h * (h10 * m0 + h11 * m1)
}

/// End slope of PCHIP (SciPy `_edge_case`): the secant (h0, d0) of the end interval and,
/// if available, the next one (h1, d1).
fn edge(h0: f64, d0: f64, next: Option<(f64, f64)>) -> f64 {
    let Some((h1, d1)) = next else {
        return d0;
    };
    let d = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if d.signum() != d0.signum() || d == 0.0 {
        0.0
    } else if d0.signum() != d1.signum() && d.abs() > 3.0 * d0.abs() {
        3.0 * d0
    } else {
        d
    }
}
