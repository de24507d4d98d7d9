//! Finite-volume assembly of the Reynolds operator on one domain.
//!
//! # Equation
//!
//! Dimensionless, isoviscous, incompressible (`h = h/C`, `p = p C^2/(mu Omega R^2)`,
//! `z = 2z/L`, `tau = Omega t`, `a = (D/L)^2`):
//!
//! ```text
//! -d/dtheta(h^3 dp/dtheta) - a d/dz(h^3 dp/dz) = -6 dh/dtheta - 12 dh/dtau
//! ```
//!
//! written with the minus sign so that the discrete operator `A` is symmetric positive
//! definite (an M-matrix) once Dirichlet edges are applied.
//!
//! # Index map
//!
//! Node (i, j), `i` circumferential (0..nt), `j` axial (0..nz), has flat index
//! `m = i + j nt`. Nodes lie on the domain edges (vertex-centred control volumes whose faces
//! are the midpoints between nodes; edge nodes own half volumes). Edge nodes `j = 0`,
//! `j = nz - 1` (the bearing ends) and, for a pad, `i = 0`, `i = nt - 1` (leading and
//! trailing edges) carry Dirichlet pressures ([`Edges`]); the others are unknowns, numbered
//! in the same theta-fastest order. A periodic domain has no circumferential edges: column
//! `nt - 1` is joined to column 0.
//!
//! # Face conductances
//!
//! With `h_f` the film thickness sampled at the face midpoint (not averaged from nodes, so a
//! smooth film is second-order accurate on any smooth grading):
//!
//! ```text
//! circumferential face (i+1/2, j):  g = h_f^3 dz_j  / (theta_{i+1} - theta_i)
//! axial face (i, j+1/2):            g = a h_f^3 dth_i / (z_{j+1} - z_j)
//! ```
//!
//! where `dth_i`, `dz_j` are the control-volume widths. The balance of node P is
//! `sum_f g_f (p_P - p_nb(f)) = -6 dz_j (h_e - h_w) - 12 hdot_P dth_i dz_j`:
//! the Couette flux difference uses the same face values `h_e`, `h_w`, so that the discrete
//! flows ([`crate::integrate`]) conserve mass cell by cell in the full film.
//!
//! A variable (film-averaged) viscosity ([`Reynolds::with_viscosity_ratio`]) divides every
//! conductance by its face viscosity ratio `m_f = (m_P + m_nb) / 2` and leaves the Couette
//! source alone; without it nothing changes.
//!
//! # Cavitation rule
//!
//! - Gumbel (half-Sommerfeld): the linear problem is solved on every unknown and negative
//!   pressures are set to zero afterwards (for load integration only).
//! - Swift-Stieber (Reynolds): the discrete linear complementarity problem
//!   `p >= 0, w = A p - b >= 0, p w = 0` node by node, solved by a primal-dual active-set
//!   method ([`crate::solve`]). A cavitated unknown keeps its place in the sparsity pattern:
//!   its row and column are replaced by the diagonal entry alone (explicit zeros elsewhere),
//!   so one symbolic Cholesky analysis serves every active set and every perturbation solve.

use crate::error::ReynoldsError;
use crate::grid::{Field, Grid, Nodes, RadialMap};
use faer::sparse::linalg::solvers::SymbolicLlt;
use faer::sparse::SymbolicSparseColMat;
use faer::Side;
use std::sync::Arc;

/// Dirichlet pressures (dimensionless) on the edges of a domain: the two bearing ends and,
/// for a pad, the leading (`theta` first) and trailing (`theta` last) edges. Corner nodes take
/// the end pressures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Edges {
    pub z_low: f64,
    pub z_high: f64,
    pub leading: f64,
    pub trailing: f64,
}

impl Edges {
    /// Ambient (zero gauge) pressure on every edge.
    pub fn ambient() -> Edges {
        Edges {
            z_low: 0.0,
            z_high: 0.0,
            leading: 0.0,
            trailing: 0.0,
        }
    }
}

/// Neighbour of a node through one of its four faces.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Face {
    /// Circumferential face index (into `Field::face_t`).
    T(usize),
    /// Axial face index (into `Field::face_z`).
    Z(usize),
    /// The mid-plane of a half grid: no flux (symmetry).
    Mirror,
}

/// What a stored CSC entry holds.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Entry {
    Diag,
    Off(Face),
}

/// The sparsity pattern and symbolic factorization of one grid: built once, shared by every
/// solve on that grid (it is cheap to clone and `Send + Sync`).
#[derive(Debug)]
pub(crate) struct Pattern {
    pub grid: Grid,
    pub axial_coeff: f64,
    /// Unknown number of each node, `usize::MAX` for Dirichlet nodes.
    pub unknown: Vec<usize>,
    /// Node of each unknown.
    pub node: Vec<usize>,
    pub col_ptr: Vec<usize>,
    pub row_idx: Vec<usize>,
    /// For each stored entry: its column's unknown and what it holds.
    pub entries: Vec<(usize, Entry)>,
    /// The four faces of each unknown: (face, neighbour node), in E, W, N, S order.
    pub faces: Vec<[(Face, usize); 4]>,
    pub symbolic: SymbolicLlt<usize>,
    /// A polar (sector) domain: the radial map of its rows (see [`Reynolds::polar`]).
    pub radial: Option<RadialMap>,
    /// Source widths of the rows: `int rho^2 dzbar` over each row's control volume for a
    /// polar domain (the Couette weight `r^2`; `crate::polar::perturb` applies the same
    /// weight to the squeeze term), `None` for a journal film, whose source widths are the
    /// control-volume widths `dz_j`.
    pub source_dz: Option<Vec<f64>>,
    /// A variable viscosity ([`Reynolds::with_viscosity_ratio`]): the fluidity
    /// `mu_ref / mu` at the nodes and faces, multiplying every face conductance. `None`: the
    /// isoviscous film (the default, untouched path).
    pub fluidity: Option<Field>,
}

/// A Reynolds solver for one grid: the pattern and its symbolic analysis, plus the axial
/// coefficient `a = (D/L)^2` (scaled to the domain: `(D/L)^2` for a full-length film).
#[derive(Debug, Clone)]
pub struct Reynolds {
    pub(crate) pattern: Arc<Pattern>,
    /// The next coarser grid (every other node), for cold-start cavitation sets.
    pub(crate) coarse: Option<Arc<Coarse>>,
}

/// A coarser level: its solver, which fine nodes are its nodes, and, for every fine column
/// and row, the two coarse columns and rows around it.
#[derive(Debug)]
pub(crate) struct Coarse {
    pub solver: Reynolds,
    /// Fine index of each coarse column / row.
    pub map_t: Vec<usize>,
    pub map_z: Vec<usize>,
    /// Coarse columns / rows bracketing each fine column / row.
    pub bracket_t: Vec<(usize, usize)>,
    pub bracket_z: Vec<(usize, usize)>,
}

/// Coarsen a direction with at least this many nodes.
const COARSEN_T: usize = 16;
const COARSEN_Z: usize = 9;

/// Every other index of `0..n`, plus the last when `keep_last` (pad edges).
fn subsample(n: usize, coarsen: bool, keep_last: bool) -> Vec<usize> {
    if !coarsen {
        return (0..n).collect();
    }
    let mut v: Vec<usize> = (0..n).step_by(2).collect();
    if keep_last && v.last() != Some(&(n - 1)) {
        v.push(n - 1);
    }
    v
}

/// For each fine index, the coarse indices at or around it (`wrap`: periodic).
fn brackets(n: usize, map: &[usize], wrap: bool) -> Vec<(usize, usize)> {
    (0..n)
        .map(|f| {
            let k = map.partition_point(|&c| c <= f) - 1;
            if map[k] == f {
                (k, k)
            } else if k + 1 < map.len() {
                (k, k + 1)
            } else if wrap {
                (k, 0)
            } else {
                (k, k)
            }
        })
        .collect()
}

impl Coarse {
    fn build(
        grid: &Grid,
        axial_coeff: f64,
        radial: Option<RadialMap>,
    ) -> Result<Option<Coarse>, ReynoldsError> {
        let (ct, cz) = (grid.nt() >= COARSEN_T, grid.nz() >= COARSEN_Z);
        if !ct && !cz {
            return Ok(None);
        }
        let map_t = subsample(grid.nt(), ct, !grid.is_periodic());
        let map_z = subsample(grid.nz(), cz, true);
        let theta = Nodes::from_vec(map_t.iter().map(|&i| grid.theta()[i]).collect())?;
        let z = Nodes::from_vec(map_z.iter().map(|&j| grid.z()[j]).collect())?;
        let g = if grid.is_half() {
            Grid::half(theta, z, grid.is_periodic())?
        } else if grid.is_periodic() {
            Grid::periodic(theta, z)?
        } else {
            Grid::pad(theta, z)?
        };
        Ok(Some(Coarse {
            bracket_t: brackets(grid.nt(), &map_t, grid.is_periodic()),
            bracket_z: brackets(grid.nz(), &map_z, false),
            map_t,
            map_z,
            solver: Reynolds::build(g, axial_coeff, radial)?,
        }))
    }

    /// The fine field on the coarse grid: nodal values are the fine nodal values (coarse
    /// nodes are fine nodes); a coarse face spanning one fine interval takes the fine face
    /// value, one spanning two takes the fine node between them (its midpoint on a uniform
    /// grid).
    pub fn restrict(&self, fine: &Grid, f: &Field) -> Field {
        let cg = self.solver.grid();
        let (fnt, fnft) = (fine.nt(), fine.n_theta_faces());
        let (cnt, cnz) = (cg.nt(), cg.nz());
        let mut node = Vec::with_capacity(cnt * cnz);
        for &jf in &self.map_z {
            for &i_f in &self.map_t {
                node.push(f.node[i_f + jf * fnt]);
            }
        }
        let cnft = cg.n_theta_faces();
        let mut face_t = Vec::with_capacity(cnft * cnz);
        for &jf in &self.map_z {
            for ic in 0..cnft {
                let a = self.map_t[ic];
                let b = if ic + 1 < cnt {
                    self.map_t[ic + 1]
                } else {
                    fnt
                };
                face_t.push(if b == a + 1 {
                    f.face_t[a.min(fnft - 1) + jf * fnft]
                } else {
                    f.node[(a + 1) % fnt + jf * fnt]
                });
            }
        }
        let mut face_z = Vec::with_capacity(cnt * (cnz - 1));
        for jc in 0..cnz - 1 {
            let (a, b) = (self.map_z[jc], self.map_z[jc + 1]);
            for &i_f in &self.map_t {
                face_z.push(if b == a + 1 {
                    f.face_z[i_f + a * fnt]
                } else {
                    f.node[i_f + (a + 1) * fnt]
                });
            }
        }
        Field {
            node,
            face_t,
            face_z,
        }
    }
}

impl Reynolds {
    /// Analyse the grid: number the unknowns, build the 5-point pattern and its symbolic
    /// Cholesky factorization. `axial_coeff` is `a = (D/L)^2`.
    pub fn new(grid: Grid, axial_coeff: f64) -> Result<Reynolds, ReynoldsError> {
        Reynolds::build(grid, axial_coeff, None)
    }

    /// A solver for a polar (sector) domain: the rows of `grid` are radii through `map`
    /// (`zbar` in [-1, 1] is `s = ln(r / R)` mapped linearly, [`RadialMap`]). In `(theta, s)`
    /// the polar Reynolds equation multiplied by `r^2` is the Cartesian operator of the
    /// journal film with `a = (2 / (s_outer - s_inner))^2` and sources weighted by
    /// `rho^2 = (r / R)^2` (`crate::polar` has the derivation), so the whole solver (static,
    /// cavitation, perturbations) applies unchanged; only the Couette source widths differ.
    /// The squeeze term of [`crate::StaticSolution::perturb`] is not weighted: use
    /// [`crate::polar::perturb`] for polar films.
    pub fn polar(grid: Grid, map: RadialMap) -> Result<Reynolds, ReynoldsError> {
        if grid.is_half() || grid.is_periodic() {
            return Err(ReynoldsError::Grid(
                "a polar domain is a sector pad: neither a half nor a periodic grid".into(),
            ));
        }
        Reynolds::build(grid, map.axial_coeff(), Some(map))
    }

    fn build(
        grid: Grid,
        axial_coeff: f64,
        radial: Option<RadialMap>,
    ) -> Result<Reynolds, ReynoldsError> {
        if !(axial_coeff > 0.0) || !axial_coeff.is_finite() {
            return Err(ReynoldsError::Grid(format!(
                "axial coefficient (D/L)^2 must be positive and finite, got {axial_coeff}"
            )));
        }
        let (nt, nz) = (grid.nt(), grid.nz());
        let nft = grid.n_theta_faces();
        let mut unknown = vec![usize::MAX; nt * nz];
        let mut node = Vec::new();
        for j in grid.first_unknown_row()..nz - 1 {
            for i in 0..nt {
                if grid.column_has_equations(i) {
                    unknown[grid.idx(i, j)] = node.len();
                    node.push(grid.idx(i, j));
                }
            }
        }
        let n = node.len();
        let mut faces = Vec::with_capacity(n);
        for &m in &node {
            let (i, j) = (m % nt, m / nt);
            let w = if i == 0 { nt - 1 } else { i - 1 };
            faces.push([
                (Face::T(i + j * nft), grid.idx(grid.east_of_face(i), j)),
                (Face::T(w + j * nft), grid.idx(w, j)),
                (Face::Z(i + j * nt), grid.idx(i, j + 1)),
                if j == 0 {
                    (Face::Mirror, m)
                } else {
                    (Face::Z(i + (j - 1) * nt), grid.idx(i, j - 1))
                },
            ]);
        }
        // Full symmetric CSC: column P holds its diagonal and its unknown neighbours.
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::new();
        let mut entries = Vec::new();
        col_ptr.push(0);
        for (p, fs) in faces.iter().enumerate() {
            let mut col: Vec<(usize, Entry)> = vec![(p, Entry::Diag)];
            for &(f, nb) in fs {
                let q = unknown[nb];
                if f != Face::Mirror && q != usize::MAX && !col.iter().any(|&(r, _)| r == q) {
                    col.push((q, Entry::Off(f)));
                }
            }
            col.sort_by_key(|&(r, _)| r);
            for (r, e) in col {
                row_idx.push(r);
                entries.push((p, e));
            }
            col_ptr.push(row_idx.len());
        }
        let sym = SymbolicSparseColMat::new_checked(n, n, col_ptr.clone(), None, row_idx.clone());
        let symbolic = SymbolicLlt::try_new(sym.as_ref(), Side::Lower)
            .map_err(|e| ReynoldsError::Factorization(format!("symbolic analysis: {e:?}")))?;
        let coarse = Coarse::build(&grid, axial_coeff, radial)?.map(Arc::new);
        let source_dz = radial.map(|r| r.row_weights_zbar(&grid, 2));
        Ok(Reynolds {
            coarse,
            pattern: Arc::new(Pattern {
                grid,
                axial_coeff,
                unknown,
                node,
                col_ptr,
                row_idx,
                entries,
                faces,
                symbolic,
                radial,
                source_dz,
                fluidity: None,
            }),
        })
    }

    /// A solver on the same grid turned by `dtheta` radians, sharing the symbolic analysis
    /// (no new ordering or symbolic factorization): for domains that move with the journal,
    /// such as a film that starts at the section of largest film.
    pub fn shifted(&self, dtheta: f64) -> Reynolds {
        let p = &*self.pattern;
        Reynolds {
            coarse: self.coarse.as_ref().map(|c| {
                Arc::new(Coarse {
                    solver: c.solver.shifted(dtheta),
                    map_t: c.map_t.clone(),
                    map_z: c.map_z.clone(),
                    bracket_t: c.bracket_t.clone(),
                    bracket_z: c.bracket_z.clone(),
                })
            }),
            pattern: Arc::new(Pattern {
                grid: p.grid.shifted(dtheta),
                axial_coeff: p.axial_coeff,
                unknown: p.unknown.clone(),
                node: p.node.clone(),
                col_ptr: p.col_ptr.clone(),
                row_idx: p.row_idx.clone(),
                entries: p.entries.clone(),
                faces: p.faces.clone(),
                symbolic: p.symbolic.clone(),
                radial: p.radial,
                source_dz: p.source_dz.clone(),
                fluidity: p.fluidity.clone(),
            }),
        }
    }

    /// A solver on the same grid for a film whose (film-averaged) viscosity varies over the
    /// domain: `ratio[m] = mu / mu_ref` at every node `m` of the grid (Dirichlet nodes
    /// included). The pattern and its symbolic analysis are shared (no new ordering or
    /// symbolic factorization); only the face conductances change, to
    /// `h_f^3 / mu_f` with the face viscosity the arithmetic mean of its two nodes
    /// (`mu_f = (mu_P + mu_nb) / 2`, i.e. the harmonic mean of the two nodal conductances
    /// `h_f^3 / mu`: the series resistance of the two half cells). The Couette source is
    /// unchanged: with a viscosity constant across the film the Couette flow `U h / 2` does
    /// not depend on it. The solver keeps pressures in units of `mu_ref Omega R^2 / C^2`.
    /// A uniform ratio `c` gives exactly `c p` (the same `p / mu`).
    pub fn with_viscosity_ratio(&self, ratio: &[f64]) -> Result<Reynolds, ReynoldsError> {
        let g = &self.pattern.grid;
        if ratio.len() != g.len() {
            return Err(ReynoldsError::Shape(format!(
                "viscosity ratio: {} values for a grid of {} nodes",
                ratio.len(),
                g.len()
            )));
        }
        if let Some((m, &r)) = ratio
            .iter()
            .enumerate()
            .find(|(_, r)| !(**r > 0.0) || !r.is_finite())
        {
            return Err(ReynoldsError::Shape(format!(
                "viscosity ratio must be positive and finite, got {r} at node {m}"
            )));
        }
        let (nt, nz, nft) = (g.nt(), g.nz(), g.n_theta_faces());
        let mut face_t = Vec::with_capacity(nft * nz);
        for j in 0..nz {
            for i in 0..nft {
                let (a, b) = (ratio[g.idx(i, j)], ratio[g.idx(g.east_of_face(i), j)]);
                face_t.push(2.0 / (a + b));
            }
        }
        let mut face_z = Vec::with_capacity(nt * (nz - 1));
        for j in 0..nz - 1 {
            for i in 0..nt {
                let (a, b) = (ratio[g.idx(i, j)], ratio[g.idx(i, j + 1)]);
                face_z.push(2.0 / (a + b));
            }
        }
        let fluidity = Field {
            node: ratio.iter().map(|r| 1.0 / r).collect(),
            face_t,
            face_z,
        };
        let coarse = match &self.coarse {
            None => None,
            Some(c) => {
                let mut cr = Vec::with_capacity(c.map_t.len() * c.map_z.len());
                for &jf in &c.map_z {
                    for &i_f in &c.map_t {
                        cr.push(ratio[g.idx(i_f, jf)]);
                    }
                }
                Some(Arc::new(Coarse {
                    solver: c.solver.with_viscosity_ratio(&cr)?,
                    map_t: c.map_t.clone(),
                    map_z: c.map_z.clone(),
                    bracket_t: c.bracket_t.clone(),
                    bracket_z: c.bracket_z.clone(),
                }))
            }
        };
        let p = &*self.pattern;
        Ok(Reynolds {
            coarse,
            pattern: Arc::new(Pattern {
                grid: p.grid.clone(),
                axial_coeff: p.axial_coeff,
                unknown: p.unknown.clone(),
                node: p.node.clone(),
                col_ptr: p.col_ptr.clone(),
                row_idx: p.row_idx.clone(),
                entries: p.entries.clone(),
                faces: p.faces.clone(),
                symbolic: p.symbolic.clone(),
                radial: p.radial,
                source_dz: p.source_dz.clone(),
                fluidity: Some(fluidity),
            }),
        })
    }

    /// The viscosity ratio `mu / mu_ref` at the nodes, `None` for an isoviscous solver.
    pub fn viscosity_ratio(&self) -> Option<Vec<f64>> {
        self.pattern
            .fluidity
            .as_ref()
            .map(|f| f.node.iter().map(|x| 1.0 / x).collect())
    }

    /// Face conductances `(circumferential, axial)` of film `h` (`h_f^3 / mu_f` times the
    /// geometric factors of the module docs), as the static solve assembles them: the
    /// discrete Poiseuille flow through a face is `g (p_P - p_nb) / 12` in units of
    /// `Omega R C L / 2` (see [`crate::thermal`]).
    pub fn face_conductances(&self, h: &Field) -> Result<(Vec<f64>, Vec<f64>), ReynoldsError> {
        self.pattern.check_field(h, "film")?;
        Ok(self.pattern.conductances(h, None))
    }

    /// The grid this solver works on.
    pub fn grid(&self) -> &Grid {
        &self.pattern.grid
    }

    /// The axial coefficient `a = (D/L)^2`.
    pub fn axial_coeff(&self) -> f64 {
        self.pattern.axial_coeff
    }

    /// The radial map of a polar domain ([`Reynolds::polar`]), `None` for a journal film.
    pub fn radial_map(&self) -> Option<RadialMap> {
        self.pattern.radial
    }

    /// Number of unknowns (interior nodes).
    pub fn n_unknowns(&self) -> usize {
        self.pattern.node.len()
    }
}

impl Pattern {
    /// Check that a field belongs to this grid.
    pub fn check_field(&self, f: &Field, what: &str) -> Result<(), ReynoldsError> {
        let g = &self.grid;
        if f.node.len() != g.len()
            || f.face_t.len() != g.n_theta_faces() * g.nz()
            || f.face_z.len() != g.nt() * (g.nz() - 1)
        {
            return Err(ReynoldsError::Shape(format!(
                "{what}: sampled on another grid"
            )));
        }
        Ok(())
    }

    /// Face conductances `g` for film `h` (circumferential, axial), and optionally their
    /// derivatives for a film derivative `dh` (`3 h^2 dh` in place of `h^3`).
    pub fn conductances(&self, h: &Field, dh: Option<&Field>) -> (Vec<f64>, Vec<f64>) {
        let g = &self.grid;
        let (nt, nz) = (g.nt(), g.nz());
        let nft = g.n_theta_faces();
        let cube = |k: usize, hf: &[f64], d: Option<&[f64]>| match d {
            None => hf[k] * hf[k] * hf[k],
            Some(d) => 3.0 * hf[k] * hf[k] * d[k],
        };
        let mut gt = vec![0.0; nft * nz];
        for j in 0..nz {
            for i in 0..nft {
                let k = i + j * nft;
                gt[k] = cube(k, &h.face_t, dh.map(|d| d.face_t.as_slice())) * g.dz(j)
                    / g.face_spacing_theta(i);
            }
        }
        let a = self.axial_coeff;
        let mut gz = vec![0.0; nt * (nz - 1)];
        for j in 0..nz - 1 {
            for i in 0..nt {
                let k = i + j * nt;
                gz[k] = a * cube(k, &h.face_z, dh.map(|d| d.face_z.as_slice())) * g.dtheta(i)
                    / (g.z()[j + 1] - g.z()[j]);
            }
        }
        if let Some(f) = &self.fluidity {
            gt.iter_mut().zip(&f.face_t).for_each(|(g, f)| *g *= f);
            gz.iter_mut().zip(&f.face_z).for_each(|(g, f)| *g *= f);
        }
        (gt, gz)
    }

    #[inline]
    pub fn g_of(face: Face, gt: &[f64], gz: &[f64]) -> f64 {
        match face {
            Face::T(k) => gt[k],
            Face::Z(k) => gz[k],
            Face::Mirror => 0.0,
        }
    }

    /// Couette source of each unknown: `-6 dz_j (h_e - h_w)` (`dz_j` the source width of
    /// the row: [`Pattern::source_dz`] on a polar domain).
    pub fn couette(&self, h: &Field) -> Vec<f64> {
        if let Some(w) = &self.source_dz {
            return self.couette_weighted(h, w);
        }
        let g = &self.grid;
        self.faces
            .iter()
            .zip(&self.node)
            .map(|(fs, &m)| {
                let j = m / g.nt();
                let (he, hw) = match (fs[0].0, fs[1].0) {
                    (Face::T(e), Face::T(w)) => (h.face_t[e], h.face_t[w]),
                    _ => unreachable!("east and west faces are circumferential"),
                };
                -6.0 * g.dz(j) * (he - hw)
            })
            .collect()
    }

    /// Couette source with per-row source widths `w` (a polar domain).
    fn couette_weighted(&self, h: &Field, w: &[f64]) -> Vec<f64> {
        let nt = self.grid.nt();
        self.faces
            .iter()
            .zip(&self.node)
            .map(|(fs, &m)| {
                let (he, hw) = match (fs[0].0, fs[1].0) {
                    (Face::T(e), Face::T(w)) => (h.face_t[e], h.face_t[w]),
                    _ => unreachable!("east and west faces are circumferential"),
                };
                -6.0 * w[m / nt] * (he - hw)
            })
            .collect()
    }

    /// `(A p)_P = sum_f g_f (p_P - p_nb)` for every unknown, on a full-field `p`.
    pub fn apply(&self, gt: &[f64], gz: &[f64], p: &[f64]) -> Vec<f64> {
        self.faces
            .iter()
            .zip(&self.node)
            .map(|(fs, &m)| {
                fs.iter()
                    .map(|&(f, nb)| Pattern::g_of(f, gt, gz) * (p[m] - p[nb]))
                    .sum()
            })
            .collect()
    }

    /// Dirichlet value of a boundary node.
    pub fn edge_value(&self, m: usize, edges: &Edges) -> f64 {
        let g = &self.grid;
        let (i, j) = (m % g.nt(), m / g.nt());
        if j == 0 && !g.is_half() {
            edges.z_low
        } else if j + 1 == g.nz() {
            edges.z_high
        } else if i == 0 {
            edges.leading
        } else {
            edges.trailing
        }
    }
}
