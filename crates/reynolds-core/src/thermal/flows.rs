//! Face flows and dissipation of a static solution (see the module docs of
//! [`crate::thermal`] for units and the cavitated-region convention).

use crate::error::ReynoldsError;
use crate::{Reynolds, StaticSolution};

/// The flows and heat sources of one static solution, in the units of [`crate::thermal`].
#[derive(Debug, Clone, PartialEq)]
pub struct FilmFlows {
    /// Flow through each circumferential face (`face_t[i + j nft]`), positive towards `+theta`.
    pub face_t: Vec<f64>,
    /// Flow through each axial face (`face_z[i + j nt]`), positive towards `+zbar`.
    pub face_z: Vec<f64>,
    /// Per node: flow leaving the domain from its control volume (minus its net face
    /// outflow): the edge flows on the edges; zero in the full film to the solve's
    /// precision; nonzero only at a reformation inside the domain.
    pub external: Vec<f64>,
    /// Per node: viscous dissipation over its control volume, `Phib dth dz`.
    pub dissipation: Vec<f64>,
    /// Per node: film fraction of the circumferential flow leaving it eastwards (1 in the
    /// full film; the striated film's fraction in the cavitated region).
    pub film_fraction: Vec<f64>,
    /// Per node: the share of the full-width Couette shear the striated film dissipates
    /// (1 in the full film; in a cavitated node the oil arriving over the node's Couette
    /// capacity `hb dz / 2`, clipped to [0, 1]).
    pub shear_fraction: Vec<f64>,
    /// The Couette shear power of the cavitated region over the full width that the
    /// striated film does not dissipate, `sum (1 - shear_fraction) m / hb dA`: the friction
    /// integral (full width, the project's convention) minus the dissipation.
    pub undissipated_shear: f64,
}

/// Flows and dissipation of `sol`, solved by `solver` (the same solver, hence the same
/// viscosity ratio). Pad grids only (a land or a pad: leading and trailing edges).
pub fn film_flows(solver: &Reynolds, sol: &StaticSolution) -> Result<FilmFlows, ReynoldsError> {
    film_flows_with_set(solver, sol, &sol.cavitated)
}

/// [`film_flows`] with the nodes the striated-film convention treats as cavitated given by
/// `cavitated` instead of the solution's set (a frozen set: a node cavitated here but full
/// film in `sol` should hold a vanishing pressure, which the caller checks).
pub fn film_flows_with_set(
    solver: &Reynolds,
    sol: &StaticSolution,
    cavitated: &[bool],
) -> Result<FilmFlows, ReynoldsError> {
    let g = solver.grid();
    if cavitated.len() != g.len() {
        return Err(ReynoldsError::Shape("cavitated set of another grid".into()));
    }
    if g.is_periodic() || g.is_half() || solver.radial_map().is_some() {
        return Err(ReynoldsError::Grid(
            "the energy equation is built for full-width pad or land grids (not periodic, half or polar)".into(),
        ));
    }
    if g != sol.grid() {
        return Err(ReynoldsError::Shape(
            "static solution of another grid".into(),
        ));
    }
    let h = sol.film();
    let p = &sol.p;
    let (gt, gz) = solver.face_conductances(h)?;
    let ratio = solver.viscosity_ratio();
    let (nt, nz, nft) = (g.nt(), g.nz(), g.n_theta_faces());
    let mut face_z = vec![0.0; nt * (nz - 1)];
    for j in 0..nz - 1 {
        for i in 0..nt {
            let k = i + j * nt;
            face_z[k] = -gz[k] * (p[g.idx(i, j + 1)] - p[g.idx(i, j)]) / 12.0;
        }
    }
    let mut face_t = vec![0.0; nft * nz];
    let mut film_fraction = vec![1.0; nt * nz];
    for j in 0..nz {
        for i in 0..nft {
            let k = i + j * nft;
            let m = g.idx(i, j);
            let full = 0.5 * h.face_t[k] * g.dz(j) - gt[k] * (p[g.idx(i + 1, j)] - p[m]) / 12.0;
            if cavitated[m] {
                // Striated film: the east face carries what arrives (west and axial inflows).
                let west = if i > 0 { face_t[k - 1] } else { 0.0 };
                let south = if j > 0 { face_z[i + (j - 1) * nt] } else { 0.0 };
                let north = if j + 1 < nz { face_z[i + j * nt] } else { 0.0 };
                let carried = west + south - north;
                film_fraction[m] = carried / full;
                face_t[k] = carried;
            } else {
                face_t[k] = full;
            }
        }
    }
    let mut external = vec![0.0; nt * nz];
    let mut dissipation = vec![0.0; nt * nz];
    let mut shear_fraction = vec![1.0; nt * nz];
    let mut undissipated_shear = 0.0;
    for j in 0..nz {
        for i in 0..nt {
            let m = g.idx(i, j);
            let mut out = 0.0;
            let mut arriving = if i > 0 { face_t[i - 1 + j * nft] } else { 0.0 };
            if i < nft {
                out += face_t[i + j * nft];
            }
            if i > 0 {
                out -= face_t[i - 1 + j * nft];
            }
            if j + 1 < nz {
                out += face_z[i + j * nt];
            }
            if j > 0 {
                out -= face_z[i + (j - 1) * nt];
                arriving += face_z[i + (j - 1) * nt];
            }
            if j + 1 < nz {
                arriving -= face_z[i + j * nt];
            }
            external[m] = -out;
            let mu = ratio.as_ref().map_or(1.0, |r| r[m]);
            let couette = mu / h.node[m] * g.area(i, j);
            if cavitated[m] {
                // The striated film shears in proportion to the oil it holds.
                let f = (arriving / (0.5 * h.node[m] * g.dz(j))).clamp(0.0, 1.0);
                shear_fraction[m] = f;
                undissipated_shear += (1.0 - f) * couette;
            }
            dissipation[m] += shear_fraction[m] * couette;
        }
    }
    // Poiseuille dissipation of each face's dual cell, half to each node.
    for j in 0..nz {
        for i in 0..nft {
            let (a, b) = (g.idx(i, j), g.idx(i + 1, j));
            let d = gt[i + j * nft] * (p[b] - p[a]).powi(2) / 12.0;
            dissipation[a] += 0.5 * d;
            dissipation[b] += 0.5 * d;
        }
    }
    for j in 0..nz - 1 {
        for i in 0..nt {
            let (a, b) = (g.idx(i, j), g.idx(i, j + 1));
            let d = gz[i + j * nt] * (p[b] - p[a]).powi(2) / 12.0;
            dissipation[a] += 0.5 * d;
            dissipation[b] += 0.5 * d;
        }
    }
    Ok(FilmFlows {
        face_t,
        face_z,
        external,
        dissipation,
        film_fraction,
        shear_fraction,
        undissipated_shear,
    })
}
