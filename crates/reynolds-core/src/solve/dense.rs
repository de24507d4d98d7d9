//! The perturbation problem of a static solution as dense matrices over its unknowns (small
//! grids only), for checks that solve it independently of the factorization and of the
//! Woodbury path.

use super::StaticSolution;
use crate::assembly::{Entry, Pattern};
use crate::error::ReynoldsError;
use crate::grid::Field;

/// The perturbation problem of a [`StaticSolution`] as dense matrices over its unknowns, for
/// checks that solve it independently of the factorization and of the Woodbury path (small
/// grids only: `n x n` storage).
#[derive(Debug, Clone)]
pub struct DenseSystem {
    /// Node of each unknown.
    pub node: Vec<usize>,
    /// Row-major `n x n` operator with the port pressures held: the film operator of the
    /// factored cavitation set (identity rows and columns on cavitated unknowns; the cut faces
    /// of the sub-cell rupture boundary where [`StaticSolution::perturb`] uses them) plus
    /// `12 sum_o G_o w_o w_o^T` on the free unknowns (grid units).
    pub matrix: Vec<f64>,
    /// Right-hand sides per film derivative: displacement and velocity (as
    /// [`StaticSolution::perturb`]).
    pub displacement_rhs: Vec<Vec<f64>>,
    pub velocity_rhs: Vec<Vec<f64>>,
    /// Per port: the right-hand side of a unit port pressure, `12 sum_{o in k} G_o w_o`.
    pub port_rhs: Vec<Vec<f64>>,
    /// Per orifice: weights per unknown (free unknowns), whole-film conductance, port.
    pub orifices: Vec<DenseOrifice>,
}

/// One orifice of a [`DenseSystem`].
#[derive(Debug, Clone)]
pub struct DenseOrifice {
    /// (unknown, weight) over the free unknowns of its footprint.
    pub weights: Vec<(usize, f64)>,
    /// Whole-film conductance (solver units).
    pub conductance: f64,
    pub port: usize,
}

impl StaticSolution {
    /// The dense form of the perturbation problem (see [`DenseSystem`]).
    #[doc(hidden)]
    pub fn dense_perturbation_system(&self, dh: &[&Field]) -> Result<DenseSystem, ReynoldsError> {
        let pat = &*self.pattern;
        let g = &pat.grid;
        let n = pat.node.len();
        let (gt, gz) = pat.conductances(&self.film, None);
        let mut a = vec![0.0; n * n];
        let cuts = self.rupture_cuts();
        let (outside, p0) = (&self.factored, &self.p_linear);
        let shift = super::rupture::diagonal_shift(pat, &gt, &gz, &cuts);
        for (u, fs) in pat.faces.iter().enumerate() {
            a[u * n + u] = fs
                .iter()
                .map(|&(f, _)| Pattern::g_of(f, &gt, &gz))
                .sum::<f64>()
                + shift[u];
        }
        for (&(col, e), &row) in pat.entries.iter().zip(&pat.row_idx) {
            if let Entry::Off(f) = e {
                if !(outside[col] || outside[row]) {
                    a[row * n + col] = -Pattern::g_of(f, &gt, &gz);
                }
            }
        }
        let mut orifices = Vec::new();
        let mut port_rhs = Vec::new();
        if let Some(wb) = &self.woodbury {
            let l = &wb.lumped;
            port_rhs = vec![vec![0.0; n]; l.d.len()];
            for o in 0..l.n() {
                let w: Vec<(usize, f64)> = l.rows[o]
                    .iter()
                    .copied()
                    .filter(|&(u, _)| !self.factored[u])
                    .collect();
                for &(u, wu) in &w {
                    for &(v, wv) in &w {
                        a[u * n + v] += 12.0 * l.g[o] * wu * wv;
                    }
                    port_rhs[l.port[o]][u] += 12.0 * l.g[o] * wu;
                }
                orifices.push(DenseOrifice {
                    weights: w,
                    conductance: l.g_full[o],
                    port: l.port[o],
                });
            }
        }
        let mut displacement_rhs = Vec::new();
        let mut velocity_rhs = Vec::new();
        for d in dh {
            pat.check_field(d, "film derivative")?;
            let (dgt, dgz) = pat.conductances(&self.film, Some(d));
            let dcouette = pat.couette(d);
            let mut dap = pat.apply(&dgt, &dgz, p0);
            for c in &cuts {
                let (f, _) = pat.faces[c.u][c.side];
                dap[c.u] -= Pattern::g_of(f, &dgt, &dgz) * c.ghost;
            }
            let mut rd = vec![0.0; n];
            let mut rv = vec![0.0; n];
            for u in (0..n).filter(|&u| !outside[u]) {
                let m = pat.node[u];
                let (i, j) = (m % g.nt(), m / g.nt());
                rd[u] = dcouette[u] - dap[u];
                rv[u] = -12.0 * d.node[m] * g.area(i, j);
            }
            displacement_rhs.push(rd);
            velocity_rhs.push(rv);
        }
        Ok(DenseSystem {
            node: pat.node.clone(),
            matrix: a,
            displacement_rhs,
            velocity_rhs,
            port_rhs,
            orifices,
        })
    }
}
