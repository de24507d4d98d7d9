//! Lund's perturbation solves on the factorization of a converged static solution, and the
//! film's responses to the port pressures of an injection.

use super::lcp::factorize_shifted;
use super::{rupture, StaticSolution};
use crate::assembly::Pattern;
use crate::error::ReynoldsError;
use crate::grid::Field;
use faer::linalg::solvers::Solve;
use faer::Mat;

/// Response of the film to one generalized coordinate `q` of the film thickness: pressure
/// per unit displacement (`dp/dq`) and per unit velocity (`dp/dq'`, with `q' = dq/dtau`), at
/// every node (zero on the edges and in the cavitated zone).
#[derive(Debug, Clone, PartialEq)]
pub struct Perturbation {
    pub displacement: Vec<f64>,
    pub velocity: Vec<f64>,
}

impl StaticSolution {
    /// Lund's perturbation solves for each generalized coordinate whose film derivative
    /// `dh/dq` is given: displacement and velocity responses, with the factorization of the
    /// converged operator (no new factorization).
    ///
    /// Displacement: `A p_q = -6 dz (dh_e - dh_w) - (dA/dq) p0`, where `dA/dq` has the face
    /// conductances of `3 h^2 dh/dq`. Velocity: `A p_q' = -12 (dh/dq) dth dz`. With
    /// Swift-Stieber both are zero on the cavitated nodes (the rupture boundary is held
    /// fixed, as in the classical tables; its first-order motion contributes nothing, the
    /// static gradient vanishing there); with Gumbel they are solved on the whole domain
    /// and discarded where the linear static pressure is negative.
    ///
    /// With [`crate::LcpOptions::subcell_rupture`] a settled Swift-Stieber
    /// solution without injection holds them at zero on the sub-cell rupture boundary instead
    /// of the first cavitated node (the cut-cell condition of the `rupture` module; one
    /// factorization of the cut-cell operator), and the cavitated nodes that this boundary
    /// puts inside the film carry the linear profile's value.
    pub fn perturb(&self, dh: &[&Field]) -> Result<Vec<Perturbation>, ReynoldsError> {
        let pat = &*self.pattern;
        if let Some(fr) = &self.front {
            return dh
                .iter()
                .map(|d| {
                    pat.check_field(d, "film derivative")?;
                    let (displacement, velocity) = fr.perturb(pat, &self.film, d);
                    Ok(Perturbation {
                        displacement,
                        velocity,
                    })
                })
                .collect();
        }
        let n = pat.node.len();
        let k = dh.len();
        let cuts = self.rupture_cuts();
        let mut rhs = self.perturbation_rhs(dh, &cuts)?;
        if cuts.is_empty() {
            self.factor.solve_in_place(rhs.as_mut());
        } else {
            // The cut-cell operator: the static one with the cut faces' diagonal terms.
            let (gt, gz) = pat.conductances(&self.film, None);
            let shift = rupture::diagonal_shift(pat, &gt, &gz, &cuts);
            let llt = factorize_shifted(pat, &gt, &gz, &self.factored, Some(&shift))?;
            llt.solve_in_place(rhs.as_mut());
        }
        if let Some(wb) = &self.woodbury {
            let c_held = wb.lumped.c_held();
            for c in 0..2 * k {
                let mut y: Vec<f64> = (0..n).map(|u| rhs[(u, c)]).collect();
                wb.correct(&c_held, &mut y)?;
                for u in 0..n {
                    rhs[(u, c)] = y[u];
                }
            }
        }
        let field = |c: usize| {
            let mut f = vec![0.0; pat.grid.len()];
            for u in 0..n {
                let m = pat.node[u];
                if !self.cavitated[m] {
                    f[m] = rhs[(u, c)];
                }
            }
            rupture::extend(pat, &cuts, &mut f);
            f
        };
        Ok((0..k)
            .map(|c| Perturbation {
                displacement: field(2 * c),
                velocity: field(2 * c + 1),
            })
            .collect())
    }

    /// Right-hand sides of the perturbation solves, two columns (displacement, velocity) per
    /// film derivative, zero on the factored cavitated unknowns. The conductance term
    /// `(dA/dq) p0` sees the static ghost values at the cut faces, as the static stencil does.
    fn perturbation_rhs(
        &self,
        dh: &[&Field],
        cuts: &[rupture::Cut],
    ) -> Result<Mat<f64>, ReynoldsError> {
        let pat = &*self.pattern;
        let g = &pat.grid;
        let n = pat.node.len();
        let mut rhs = Mat::<f64>::zeros(n, 2 * dh.len());
        for (c, d) in dh.iter().enumerate() {
            pat.check_field(d, "film derivative")?;
            let (dgt, dgz) = pat.conductances(&self.film, Some(d));
            let dcouette = pat.couette(d);
            let mut dap = pat.apply(&dgt, &dgz, &self.p_linear);
            for cut in cuts {
                let (f, _) = pat.faces[cut.u][cut.side];
                dap[cut.u] -= Pattern::g_of(f, &dgt, &dgz) * cut.ghost;
            }
            for u in (0..n).filter(|&u| !self.factored[u]) {
                let m = pat.node[u];
                let (i, j) = (m % g.nt(), m / g.nt());
                rhs[(u, 2 * c)] = dcouette[u] - dap[u];
                rhs[(u, 2 * c + 1)] = -12.0 * d.node[m] * g.area(i, j);
            }
        }
        Ok(rhs)
    }
}

impl StaticSolution {
    /// Number of orifices of the injection (0 without).
    pub fn n_orifices(&self) -> usize {
        self.woodbury.as_ref().map_or(0, |w| w.lumped.n())
    }

    /// Flow-weighted mean `w_o^T f` of a node field over each orifice's footprint.
    pub fn orifice_means(&self, f: &[f64]) -> Vec<f64> {
        let Some(wb) = &self.woodbury else {
            return Vec::new();
        };
        let pat = &*self.pattern;
        let fu: Vec<f64> = pat.node.iter().map(|&m| f[m]).collect();
        wb.lumped.means(&fu)
    }

    /// Film response to a unit pressure at each port (the others held at zero), with the
    /// factorization of the converged operator: one field per port (zero on the edges and
    /// in the cavitated zone). Together with [`StaticSolution::perturb`] (port pressures
    /// held) these are the responses that the port balances combine.
    pub fn port_responses(&self) -> Result<Vec<Vec<f64>>, ReynoldsError> {
        let Some(wb) = &self.woodbury else {
            return Ok(Vec::new());
        };
        let pat = &*self.pattern;
        let n = pat.node.len();
        let l = &wb.lumped;
        let c_held = l.c_held();
        (0..l.d.len())
            .map(|k| {
                let mut y = vec![0.0; n];
                for o in (0..l.n()).filter(|&o| l.port[o] == k) {
                    let s = 12.0 * l.g[o];
                    for (yi, zi) in y.iter_mut().zip(&wb.z[o]) {
                        *yi += s * zi;
                    }
                }
                wb.correct(&c_held, &mut y)?;
                let mut f = vec![0.0; pat.grid.len()];
                for (&m, &yu) in pat.node.iter().zip(&y) {
                    if !self.cavitated[m] {
                        f[m] = yu;
                    }
                }
                Ok(f)
            })
            .collect()
    }
}
