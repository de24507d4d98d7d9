//! A fixed-geometry bearing discretized for solving: one Reynolds domain per land (or one
//! periodic domain), and the static film solves at a journal position.

use super::bearing::{JournalBearing, Layout};
use super::kinematics::{land_film, max_film_turn};
use crate::error::GeometryError;
use crate::grid_spec::GridSpec;
use crate::land::Land;
use reynolds_core::grid::Nodes;
use reynolds_core::jfo::{Jfo, JfoOptions, JfoSolution, Supply};
use reynolds_core::{Cavitation, Edges, LcpOptions, Reynolds, StaticSolution};
use std::f64::consts::PI;

/// A coarse model (for the equilibrium's starting point) needs at least this many nodes.
const COARSE_MIN_T: usize = 16;
const COARSE_MIN_Z: usize = 8;

/// One film domain of a bearing.
#[derive(Debug, Clone)]
pub(super) struct Domain {
    pub(super) land: Land,
    pub(super) solver: Reynolds,
    pub(super) edges: Edges,
    /// The mass-conserving solver of the domain (a model built with
    /// [`Model::new_mass_conserving`]), sharing the Reynolds solver's pattern.
    pub(super) jfo: Option<Jfo>,
}

/// A bearing ready to solve: the Reynolds solvers of its domains (built once, shared by every
/// operating point; `Model` is `Send + Sync`).
#[derive(Debug, Clone)]
pub struct Model {
    pub(super) bearing: JournalBearing,
    pub(super) domains: Vec<Domain>,
    pub(super) cavitation: Cavitation,
    /// Mass-conserving (JFO) cavitation instead of `cavitation` (which then only gives the
    /// Swift-Stieber cold start of each solve).
    pub(super) mass_conserving: bool,
    /// What the grooves (or a partial arc's leading edge) supply to a mass-conserving film.
    pub(super) supply: Supply,
    /// The same bearing on a grid of half the nodes each way (when the grid is large enough):
    /// its equilibrium is the starting point of this one's (see `Model::at_sommerfeld`).
    pub(crate) coarse: Option<Box<Model>>,
}

/// Active sets of the domains, to warm-start a nearby solve.
pub type WarmStart = Vec<Vec<bool>>;

/// The land over one full turn from angle 0 (a plain 360-degree film).
fn full_turn() -> Land {
    Land {
        start: 0.0,
        end: 2.0 * PI,
        preload: 0.0,
        offset_angle: 0.0,
    }
}

/// The film domains of `bearing` on `grid`, with `a = (D/L)^2`.
fn domains(
    bearing: &JournalBearing,
    grid: &GridSpec,
    a: f64,
) -> Result<Vec<Domain>, GeometryError> {
    Ok(match &bearing.layout {
        Layout::Full => {
            let nt = grid.circumferential;
            let theta =
                Nodes::from_vec((0..nt).map(|k| 2.0 * PI * k as f64 / nt as f64).collect())?;
            let g = grid.grid(theta, true)?;
            vec![Domain {
                land: full_turn(),
                solver: Reynolds::new(g, a)?,
                edges: Edges::ambient(),
                jfo: None,
            }]
        }
        Layout::FullFromMaxFilm => {
            // A land over one full turn from angle 0; turned to the section of largest
            // film at every journal position (see `static_solve`).
            let theta = Nodes::uniform(0.0, 2.0 * PI, grid.circumferential)?;
            let g = grid.grid(theta, false)?;
            vec![Domain {
                land: full_turn(),
                solver: Reynolds::new(g, a)?,
                edges: Edges::ambient(),
                jfo: None,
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
                    jfo: None,
                })
            })
            .collect::<Result<Vec<_>, GeometryError>>()?,
    })
}

impl Model {
    /// Discretize `bearing` with `grid` per land.
    pub fn new(
        bearing: &JournalBearing,
        grid: &GridSpec,
        cavitation: Cavitation,
    ) -> Result<Model, GeometryError> {
        let a = bearing.length_to_diameter.powi(-2);
        let domains = domains(bearing, grid, a)?;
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
            mass_conserving: false,
            supply: Supply::flooded(),
            coarse,
        })
    }

    /// Discretize `bearing` with `grid` per land for mass-conserving (JFO) cavitation
    /// ([`reynolds_core::jfo`]): grooves and the edges of a partial arc supply full film
    /// (flooded). A film needs a supply, so an ungrooved 360-degree film (periodic, or
    /// starting at the section of largest film with no groove to feed it) is refused.
    pub fn new_mass_conserving(
        bearing: &JournalBearing,
        grid: &GridSpec,
    ) -> Result<Model, GeometryError> {
        if !matches!(bearing.layout, Layout::Lands(_)) {
            return Err(GeometryError::Invalid(
                "mass-conserving (JFO) cavitation needs a supply: an axially grooved bearing or a partial arc, not an ungrooved 360-degree film".into(),
            ));
        }
        let mut m = Model::new(bearing, grid, Cavitation::SwiftStieber)?;
        m.make_mass_conserving()?;
        Ok(m)
    }

    fn make_mass_conserving(&mut self) -> Result<(), GeometryError> {
        for d in &mut self.domains {
            d.jfo = Some(Jfo::new(&d.solver)?);
        }
        self.mass_conserving = true;
        if let Some(c) = &mut self.coarse {
            c.make_mass_conserving()?;
        }
        Ok(())
    }

    /// A starved mass-conserving model: the lubricant reaches each land's leading edge with
    /// film fraction `fraction` in (0, 1] (1: flooded, the default of
    /// [`Model::new_mass_conserving`]), at the groove pressure.
    pub fn with_groove_film_fraction(mut self, fraction: f64) -> Result<Model, GeometryError> {
        if !self.mass_conserving {
            return Err(GeometryError::Invalid(
                "a groove film fraction needs mass-conserving cavitation".into(),
            ));
        }
        if !(fraction > 0.0 && fraction <= 1.0) {
            return Err(GeometryError::Invalid(format!(
                "groove film fraction must be in (0, 1], got {fraction}"
            )));
        }
        self.set_supply(Supply { leading: fraction });
        Ok(self)
    }

    fn set_supply(&mut self, supply: Supply) {
        self.supply = supply;
        if let Some(c) = &mut self.coarse {
            c.set_supply(supply);
        }
    }

    /// Whether the model uses mass-conserving (JFO) cavitation.
    pub fn is_mass_conserving(&self) -> bool {
        self.mass_conserving
    }

    /// Mass-conserving solutions of every domain at journal position `(x, y)` (a model built
    /// with [`Model::new_mass_conserving`]), each warm-started from `warm` when given.
    pub fn mass_conserving_solve(
        &self,
        x: f64,
        y: f64,
        warm: Option<&WarmStart>,
    ) -> Result<Vec<JfoSolution>, GeometryError> {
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
                let Some(jfo) = &d.jfo else {
                    return Err(GeometryError::Invalid(
                        "this model was not built for mass-conserving cavitation".into(),
                    ));
                };
                let w = warm.and_then(|w| w.get(k)).map(|v| v.as_slice());
                let h = land_film(d.solver.grid(), d.land, x, y);
                Ok(jfo.solve(&h, None, &d.edges, &self.supply, w, &JfoOptions::default())?)
            })
            .collect()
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
                    let solver = d.solver.shifted(max_film_turn(x, y));
                    let h = land_film(solver.grid(), land, x, y);
                    return Ok(solver.solve_with(&h, self.cavitation, &d.edges, w, lcp)?);
                }
                let h = land_film(d.solver.grid(), land, x, y);
                Ok(d.solver.solve_with(&h, self.cavitation, &d.edges, w, lcp)?)
            })
            .collect()
    }
}

/// The warm start of a nearby solve: each domain's active set.
pub(super) fn warm_of(sols: &[StaticSolution]) -> WarmStart {
    sols.iter().map(|s| s.active_set().to_vec()).collect()
}
