//! The fixed-geometry journal bearing family (plain 360-degree, axially grooved, partial
//! arc, multi-lobe): one Reynolds model over its lands; the coefficients do not depend on
//! the excitation frequency.

use super::{Family, FilmDomains, PointRow, PointSolver, PointSpec, SolveContext, Target};
use bearing_geometry::{GeometryError, JournalBearing, Layout, Model};

/// The mirror image y -> -y of a bearing's layout (each land keeps its number): a land
/// from `a` to `b` becomes one from `-b` to `-a`, a lobe's offset direction `t` becomes `-t`.
/// A 360-degree film is its own mirror image.
pub fn mirror(b: &mut JournalBearing) {
    if let Layout::Lands(lands) = &mut b.layout {
        for l in lands {
            (l.start, l.end) = (-l.end, -l.start);
            l.offset_angle = -l.offset_angle;
        }
    }
}

/// A validated fixed-geometry bearing.
#[derive(Debug, Clone)]
pub struct Journal {
    pub bearing: JournalBearing,
    pub description: String,
}

impl Journal {
    /// The family as a fixed-geometry bearing, if it is one.
    pub fn of(family: &dyn Family) -> Option<&Journal> {
        family.as_any().downcast_ref::<Journal>()
    }
}

impl Family for Journal {
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }

    fn description(&self) -> &str {
        &self.description
    }

    fn length_to_diameter(&self) -> f64 {
        self.bearing.length_to_diameter
    }

    fn film_domains(&self, _n_speeds: usize) -> FilmDomains {
        let per_model = match &self.bearing.layout {
            Layout::Lands(lands) => lands.len(),
            Layout::Full | Layout::FullFromMaxFilm => 1,
        };
        FilmDomains {
            per_model,
            models: 1,
        }
    }

    fn solver<'a>(
        &'a self,
        ctx: SolveContext<'a>,
    ) -> Result<Box<dyn PointSolver + 'a>, GeometryError> {
        Ok(Box::new(JournalSolver {
            model: Model::new(&self.bearing, ctx.grid, ctx.cavitation)?,
            ctx,
        }))
    }
}

struct JournalSolver<'a> {
    model: Model,
    ctx: SolveContext<'a>,
}

impl PointSolver for JournalSolver<'_> {
    fn solve(&self, point: &PointSpec) -> Result<(PointRow, usize), GeometryError> {
        let newton = self.ctx.newton;
        let sol = match point.target {
            Target::Eccentricity(e) => self.model.at_eccentricity(e, newton)?,
            Target::Sommerfeld(s) => self.model.at_sommerfeld(s, newton)?,
        };
        Ok((
            PointRow::statics_only(sol.dimensionless()),
            sol.factorizations,
        ))
    }
}
