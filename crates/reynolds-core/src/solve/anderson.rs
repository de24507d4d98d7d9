//! Anderson acceleration of a small fixed-point iteration `x = G(x)` (Walker and Ni 2011,
//! "Anderson acceleration for fixed-point iterations", SIAM J. Numer. Anal. 49, type II with
//! no damping): the next iterate combines the last `depth` values of `G` with the weights
//! that minimize the combined residual `G(x) - x` in the least-squares sense. Used for the
//! ghost values of the sub-cell rupture boundary (a few dozen unknowns, a map whose
//! derivative is near -1 where plain iteration oscillates).

/// The history of an Anderson-accelerated fixed-point iteration.
#[derive(Debug, Clone)]
pub(crate) struct Anderson {
    depth: usize,
    /// Previous iterate and residual.
    last: Option<(Vec<f64>, Vec<f64>)>,
    /// Differences of successive `G` values and of successive residuals (newest last).
    dg: Vec<Vec<f64>>,
    df: Vec<Vec<f64>>,
}

impl Anderson {
    pub(crate) fn new(depth: usize) -> Anderson {
        Anderson {
            depth,
            last: None,
            dg: Vec::new(),
            df: Vec::new(),
        }
    }

    /// The next iterate from the current one `x` and its image `gx = G(x)`.
    pub(crate) fn step(&mut self, x: &[f64], gx: &[f64]) -> Vec<f64> {
        let f: Vec<f64> = gx.iter().zip(x).map(|(a, b)| a - b).collect();
        if let Some((gl, fl)) = self.last.take() {
            if gl.len() == gx.len() {
                self.dg
                    .push(gx.iter().zip(&gl).map(|(a, b)| a - b).collect());
                self.df
                    .push(f.iter().zip(&fl).map(|(a, b)| a - b).collect());
                if self.dg.len() > self.depth {
                    self.dg.remove(0);
                    self.df.remove(0);
                }
            } else {
                self.dg.clear();
                self.df.clear();
            }
        }
        self.last = Some((gx.to_vec(), f.clone()));
        let gamma = least_squares(&self.df, &f);
        let mut next = gx.to_vec();
        for (c, d) in gamma.iter().zip(&self.dg) {
            for (v, w) in next.iter_mut().zip(d) {
                *v -= c * w;
            }
        }
        next
    }
}

/// The weights `gamma` minimizing `|f - sum_k gamma_k cols_k|` (normal equations with a
/// relative Tikhonov term for nearly dependent columns; a handful of columns).
fn least_squares(cols: &[Vec<f64>], f: &[f64]) -> Vec<f64> {
    let m = cols.len();
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let mut a: Vec<Vec<f64>> = (0..m)
        .map(|i| (0..m).map(|j| dot(&cols[i], &cols[j])).collect())
        .collect();
    let mut b: Vec<f64> = cols.iter().map(|c| dot(c, f)).collect();
    let tr = (0..m).map(|i| a[i][i]).fold(0.0f64, f64::max);
    for (i, row) in a.iter_mut().enumerate() {
        row[i] += 1e-12 * tr + f64::MIN_POSITIVE;
    }
    // Gaussian elimination (symmetric positive definite: no pivoting needed).
    for k in 0..m {
        let (top, rest) = a.split_at_mut(k + 1);
        let pivot = &top[k];
        for (i, row) in rest.iter_mut().enumerate() {
            let l = row[k] / pivot[k];
            for (r, p) in row.iter_mut().zip(pivot).skip(k) {
                *r -= l * p;
            }
            b[k + 1 + i] -= l * b[k];
        }
    }
    let mut x = vec![0.0; m];
    for k in (0..m).rev() {
        let s: f64 = (k + 1..m).map(|j| a[k][j] * x[j]).sum();
        x[k] = (b[k] - s) / a[k][k];
    }
    x
}

#[cfg(test)]
mod tests {
    use super::Anderson;

    /// A linear map with derivative -0.95 (plain iteration barely converges) converges in a
    /// few accelerated steps: exact after `n + 1` steps for an `n`-dimensional linear map.
    #[test]
    fn converges_on_oscillating_linear_map() {
        let g = |x: &[f64]| vec![1.0 - 0.95 * x[0] + 0.1 * x[1], 2.0 - 0.9 * x[1]];
        let mut x = vec![0.0, 0.0];
        let mut acc = Anderson::new(5);
        for _ in 0..4 {
            let gx = g(&x);
            x = acc.step(&x, &gx);
        }
        let gx = g(&x);
        let r = (gx[0] - x[0]).abs().max((gx[1] - x[1]).abs());
        assert!(r < 1e-9, "residual {r}");
    }
}
