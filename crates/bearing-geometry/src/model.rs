//! A bearing discretized for solving: one Reynolds domain per land (or one periodic domain),
//! solved at a journal position with its dynamic coefficients.

use crate::bearing::{JournalBearing, Land, Layout};
use crate::error::GeometryError;
use crate::groups::Dimensionless;
use reynolds_core::grid::{Grid, Nodes};
use reynolds_core::{integrate, Cavitation, Edges, LcpOptions, Reynolds, StaticSolution};
use std::f64::consts::PI;

/// Nodes per land (or over 360 degrees for an ungrooved plain bearing), with optional
/// clustering towards the edges (see [`reynolds_core::grid::Nodes::clustered`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridSpec {
    pub circumferential: usize,
    pub axial: usize,
    /// Clustering of circumferential nodes towards the land edges (0: uniform). Ignored for
    /// the periodic 360-degree film.
    pub circumferential_clustering: f64,
    /// Clustering of axial nodes towards the bearing ends (0: uniform).
    pub axial_clustering: f64,
    /// Solve the half of the film on one side of the mid-plane, with zero axial flux through
    /// it: exact for an aligned journal in a bearing symmetric about its mid-plane (every
    /// bearing of this crate), and about twice as fast. The half grid has `axial / 2 + 1`
    /// nodes from the mid-plane to the end: the upper half of a full grid of `2 (axial / 2) + 1`
    /// nodes (the same nodes as the full grid when `axial` is odd).
    pub mid_plane_symmetry: bool,
}

impl GridSpec {
    /// Uniform grid.
    pub fn uniform(circumferential: usize, axial: usize) -> GridSpec {
        GridSpec {
            circumferential,
            axial,
            circumferential_clustering: 0.0,
            axial_clustering: 0.0,
            mid_plane_symmetry: true,
        }
    }

    /// The axial nodes of a domain: over [-1, 1], or over [0, 1] with mid-plane symmetry.
    fn axial_nodes(&self) -> Result<Nodes, GeometryError> {
        self.axial_nodes_refined(&[], 1.0)
    }

    /// [`GridSpec::axial_nodes`] refined around features `(zbar centre, zbar radius)` (see
    /// [`Nodes::refined`]); with mid-plane symmetry the features are mirrored and the full
    /// list is refined before it is halved.
    pub(crate) fn axial_nodes_refined(
        &self,
        features: &[(f64, f64)],
        cells_across: f64,
    ) -> Result<Nodes, GeometryError> {
        if !self.mid_plane_symmetry {
            let z = Nodes::clustered(-1.0, 1.0, self.axial, self.axial_clustering)?;
            return Ok(z.refined(features, cells_across, false)?);
        }
        let half = self.axial / 2 + 1;
        let full = Nodes::clustered(-1.0, 1.0, 2 * half - 1, self.axial_clustering)?;
        let mirrored: Vec<(f64, f64)> = features
            .iter()
            .flat_map(|&(c, r)| [(c, r), (-c, r)])
            .collect();
        let full = full.refined(&mirrored, cells_across, true)?;
        let mid = full.len() / 2;
        let mut z: Vec<f64> = full.as_slice()[mid..].to_vec();
        z[0] = 0.0;
        Ok(Nodes::from_vec(z)?)
    }

    /// A pad grid over axial nodes refined around features (orifices).
    pub(crate) fn grid_refined(
        &self,
        theta: Nodes,
        z_features: &[(f64, f64)],
        cells_across: f64,
    ) -> Result<Grid, GeometryError> {
        let z = self.axial_nodes_refined(z_features, cells_across)?;
        Ok(if self.mid_plane_symmetry {
            Grid::half(theta, z, false)?
        } else {
            Grid::pad(theta, z)?
        })
    }

    /// A pad grid or a periodic grid over these axial nodes.
    pub(crate) fn grid(&self, theta: Nodes, periodic: bool) -> Result<Grid, GeometryError> {
        let z = self.axial_nodes()?;
        Ok(match (self.mid_plane_symmetry, periodic) {
            (true, p) => Grid::half(theta, z, p)?,
            (false, true) => Grid::periodic(theta, z)?,
            (false, false) => Grid::pad(theta, z)?,
        })
    }
}

/// A coarse model (for the equilibrium's starting point) needs at least this many nodes.
const COARSE_MIN_T: usize = 16;
const COARSE_MIN_Z: usize = 8;

/// One film domain of a bearing.
#[derive(Debug, Clone)]
struct Domain {
    land: Land,
    solver: Reynolds,
    edges: Edges,
}

/// A bearing ready to solve: the Reynolds solvers of its domains (built once, shared by every
/// operating point; `Model` is `Send + Sync`).
#[derive(Debug, Clone)]
pub struct Model {
    bearing: JournalBearing,
    domains: Vec<Domain>,
    cavitation: Cavitation,
    /// The same bearing on a grid of half the nodes each way (when the grid is large enough):
    /// its equilibrium is the starting point of this one's (see `Model::at_sommerfeld`).
    pub(crate) coarse: Option<Box<Model>>,
}

/// The solution at one journal position, in the solver's dimensionless variables (pressure
/// `p C^2/(mu Omega R^2)`, lengths in `C`, areas in `dtheta dzbar`); convert to the tables'
/// groups with [`PointSolution::dimensionless`].
#[derive(Debug, Clone, PartialEq)]
pub struct PointSolution {
    /// Journal centre (units of C), frame of the tables.
    pub x: f64,
    pub y: f64,
    /// Film force on the journal.
    pub force: [f64; 2],
    /// Stiffness `-dF_i/dq_j` and damping `-dF_i/dq'_j` (q' = dq/dtau), row i, column j.
    pub stiffness: [[f64; 2]; 2],
    pub damping: [[f64; 2]; 2],
    /// Friction integral (see `reynolds_core::integrate::friction`).
    pub friction: f64,
    /// Largest film pressure.
    pub peak_pressure: f64,
    /// Flow entering the film (`int q_theta dzbar`), and the total side flow (both ends).
    pub flow_in: f64,
    pub flow_side: f64,
    /// Smallest film thickness (units of C).
    pub min_film: f64,
    /// L/D of the bearing.
    pub length_to_diameter: f64,
    /// Factorizations used for this position.
    pub factorizations: usize,
    /// Whether every domain's cavitation set satisfied the complementarity conditions (an
    /// equilibrium iteration may stop a solve early; a returned equilibrium is settled).
    pub settled: bool,
}

impl PointSolution {
    /// The tables' dimensionless groups (DESIGN.md), computed in [`crate::groups`].
    pub fn dimensionless(&self) -> Dimensionless {
        Dimensionless::from_solution(self)
    }
}

/// Active sets of the domains, to warm-start a nearby solve.
pub type WarmStart = Vec<Vec<bool>>;

impl Model {
    /// Discretize `bearing` with `grid` per land.
    pub fn new(
        bearing: &JournalBearing,
        grid: &GridSpec,
        cavitation: Cavitation,
    ) -> Result<Model, GeometryError> {
        let a = bearing.length_to_diameter.powi(-2);
        let domains = match &bearing.layout {
            Layout::Full => {
                let nt = grid.circumferential;
                let theta =
                    Nodes::from_vec((0..nt).map(|k| 2.0 * PI * k as f64 / nt as f64).collect())?;
                let g = grid.grid(theta, true)?;
                vec![Domain {
                    land: Land {
                        start: 0.0,
                        end: 2.0 * PI,
                        preload: 0.0,
                        offset_angle: 0.0,
                    },
                    solver: Reynolds::new(g, a)?,
                    edges: Edges::ambient(),
                }]
            }
            Layout::FullFromMaxFilm => {
                // A land over one full turn from angle 0; turned to the section of largest
                // film at every journal position (see `static_solve`).
                let theta = Nodes::uniform(0.0, 2.0 * PI, grid.circumferential)?;
                let g = grid.grid(theta, false)?;
                vec![Domain {
                    land: Land {
                        start: 0.0,
                        end: 2.0 * PI,
                        preload: 0.0,
                        offset_angle: 0.0,
                    },
                    solver: Reynolds::new(g, a)?,
                    edges: Edges::ambient(),
                }]
            }
            Layout::Lands(lands) => lands
                .iter()
                .map(|land| {
                    let theta = Nodes::clustered(
                        land.start,
                        land.end,
                        grid.circumferential,
                        grid.circumferential_clustering,
                    )?;
                    let g = grid.grid(theta, false)?;
                    Ok(Domain {
                        land: *land,
                        solver: Reynolds::new(g, a)?,
                        edges: Edges {
                            z_low: 0.0,
                            z_high: 0.0,
                            leading: bearing.groove_pressure,
                            trailing: bearing.groove_pressure,
                        },
                    })
                })
                .collect::<Result<Vec<_>, GeometryError>>()?,
        };
        let coarse = if grid.circumferential >= 2 * COARSE_MIN_T && grid.axial >= 2 * COARSE_MIN_Z {
            let g = GridSpec {
                circumferential: grid.circumferential / 2,
                axial: grid.axial / 2,
                ..*grid
            };
            Some(Box::new(Model::new(bearing, &g, cavitation)?))
        } else {
            None
        };
        Ok(Model {
            bearing: bearing.clone(),
            domains,
            cavitation,
            coarse,
        })
    }

    /// The bearing this model discretizes.
    pub fn bearing(&self) -> &JournalBearing {
        &self.bearing
    }

    /// The cavitation condition of the model.
    pub fn cavitation(&self) -> Cavitation {
        self.cavitation
    }

    /// Static solutions of every domain at journal position `(x, y)`.
    pub(crate) fn static_solve(
        &self,
        x: f64,
        y: f64,
        warm: Option<&WarmStart>,
        lcp: &LcpOptions,
    ) -> Result<Vec<StaticSolution>, GeometryError> {
        let min = self.bearing.min_film(x, y);
        if !(min > 0.0) {
            return Err(GeometryError::OutsideClearance {
                target: format!("journal at ({x:.4}, {y:.4})"),
                eccentricity: x.hypot(y),
            });
        }
        self.domains
            .iter()
            .enumerate()
            .map(|(k, d)| {
                let land = d.land;
                let w = warm.and_then(|w| w.get(k)).map(|v| v.as_slice());
                if self.bearing.layout == Layout::FullFromMaxFilm {
                    // The film starts at the section of largest film: the domain turns with
                    // the journal (sharing the symbolic analysis).
                    let solver = d.solver.shifted(y.atan2(x) + PI);
                    let h = solver.grid().sample_theta(&|t| land.film(t, x, y));
                    return Ok(solver.solve_with(&h, self.cavitation, &d.edges, w, lcp)?);
                }
                let h = d.solver.grid().sample_theta(&|t| land.film(t, x, y));
                Ok(d.solver.solve_with(&h, self.cavitation, &d.edges, w, lcp)?)
            })
            .collect()
    }

    /// Full solution at journal position `(x, y)`: force, stiffness, damping, friction,
    /// flows, peak pressure and minimum film.
    pub fn at_position(
        &self,
        x: f64,
        y: f64,
        warm: Option<&WarmStart>,
    ) -> Result<(PointSolution, WarmStart), GeometryError> {
        self.at_position_with(x, y, warm, &LcpOptions::default())
    }

    /// [`Model::at_position`] with explicit cavitation-set options (an equilibrium iteration
    /// asks for one active-set step per position).
    pub fn at_position_with(
        &self,
        x: f64,
        y: f64,
        warm: Option<&WarmStart>,
        lcp: &LcpOptions,
    ) -> Result<(PointSolution, WarmStart), GeometryError> {
        let sols = self.static_solve(x, y, warm, lcp)?;
        let mut out = PointSolution {
            x,
            y,
            force: [0.0; 2],
            stiffness: [[0.0; 2]; 2],
            damping: [[0.0; 2]; 2],
            friction: 0.0,
            peak_pressure: f64::NEG_INFINITY,
            flow_in: 0.0,
            flow_side: 0.0,
            min_film: self.bearing.min_film(x, y),
            length_to_diameter: self.bearing.length_to_diameter,
            factorizations: 0,
            settled: sols.iter().all(|s| s.settled),
        };
        for (d, s) in self.domains.iter().zip(&sols) {
            let grid = s.grid();
            let fs = s.force();
            out.force[0] += fs[0];
            out.force[1] += fs[1];
            let dhx = grid.sample_theta(&|t| -t.cos());
            let dhy = grid.sample_theta(&|t| -t.sin());
            let pert = s.perturb(&[&dhx, &dhy])?;
            for (j, pj) in pert.iter().enumerate() {
                // k_ij = -dF_i/dq_j = sum (dp/dq_j) n_i dA, n = (cos, sin).
                let fd = integrate::force(grid, &pj.displacement);
                let fv = integrate::force(grid, &pj.velocity);
                for i in 0..2 {
                    out.stiffness[i][j] -= fd[i];
                    out.damping[i][j] -= fv[i];
                }
            }
            out.friction += integrate::friction(grid, s.film(), &s.p);
            out.peak_pressure = out.peak_pressure.max(integrate::peak(&s.p));
            let [lo, hi] = integrate::side_flow(grid, s.film(), &s.p, d.solver.axial_coeff());
            out.flow_side += lo + hi;
            out.flow_in += match self.bearing.layout {
                Layout::Full => {
                    // Raimondi and Boyd: the section of largest film, opposite the minimum.
                    let tmax = (y.atan2(x) + PI).rem_euclid(2.0 * PI);
                    let face = (0..grid.n_theta_faces())
                        .min_by(|&a, &b| {
                            let da = angle_dist(grid.theta_face(a), tmax);
                            let db = angle_dist(grid.theta_face(b), tmax);
                            da.total_cmp(&db)
                        })
                        .unwrap_or(0);
                    integrate::theta_flow(grid, s.film(), &s.p, face)
                }
                Layout::Lands(_) | Layout::FullFromMaxFilm => {
                    integrate::leading_edge_inflow(grid, s.film(), &s.p)
                }
            };
            out.factorizations += s.factorizations;
        }
        Ok((out, warm_of(&sols)))
    }
}

fn warm_of(sols: &[StaticSolution]) -> WarmStart {
    sols.iter().map(|s| s.active_set().to_vec()).collect()
}

fn angle_dist(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(2.0 * PI);
    d.min(2.0 * PI - d)
}
