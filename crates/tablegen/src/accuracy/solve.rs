//! Solving a point on the grids of its estimate: the table's grid and two coarser ones
//! ([`Refinement::Estimate`]), or the ladder of `solver.accuracy` until the estimate meets
//! the target ([`Refinement::Target`]). Each point's grids depend on that point only, so a
//! table is the same for any thread count.

use super::estimate::{Levels, PointErrors};
use super::ladder::{coarser, ratio};
use super::Refinement;
use crate::config::Plan;
use crate::family::{PointRow, PointSolver, PointSpec};
use bearing_geometry::{GeometryError, GridSpec};

/// The grids of a sweep: the table's grid then its coarser grids (an estimate; fewer where
/// a coarser grid would be below the smallest), or the ladder, coarsest first.
pub fn grids(plan: &Plan) -> Vec<GridSpec> {
    match &plan.refinement {
        Refinement::Off => vec![plan.grid],
        Refinement::Estimate => {
            let mut g = vec![plan.grid];
            while let (true, Some(c)) = (g.len() < 3, coarser(&g[g.len() - 1])) {
                g.push(c);
            }
            g
        }
        Refinement::Target { ladder, .. } => ladder.clone(),
    }
}

/// The solvers of a sweep's grids (`None`: the family could not set up a coarse grid of an
/// estimate; its estimates are unavailable).
pub struct Solvers<'a> {
    refinement: &'a Refinement,
    grids: &'a [GridSpec],
    solvers: Vec<Option<Box<dyn PointSolver + 'a>>>,
    /// Rows per equilibrium point.
    nf: usize,
}

/// A point solved on its grids.
pub struct Solved {
    /// The point's row on the grid its values come from, and the factorizations of all its
    /// solves.
    pub row: Result<(PointRow, usize), GeometryError>,
    pub errors: Option<PointErrors>,
    /// The grid of `row`.
    pub grid: GridSpec,
}

impl<'a> Solvers<'a> {
    /// Build the solvers of `grids` ([`grids`]); an error only where the grid the table's
    /// values come from cannot be set up (the first grid of an estimate, the last of a
    /// ladder). A coarse grid that the family cannot set up (too few nodes for its features)
    /// has no solver: its estimates are unavailable, or a ladder skips it.
    pub fn new(
        plan: &'a Plan,
        speeds: &'a [f64],
        grids: &'a [GridSpec],
    ) -> Result<Solvers<'a>, GeometryError> {
        let ladder = matches!(plan.refinement, Refinement::Target { .. });
        let values_from = if ladder { grids.len() - 1 } else { 0 };
        let mut solvers = Vec::new();
        for (i, grid) in grids.iter().enumerate() {
            let mut ctx = plan.context(speeds);
            ctx.grid = grid;
            match plan.family.solver(ctx) {
                Ok(s) => solvers.push(Some(s)),
                Err(e) if i == values_from => return Err(e),
                Err(_) => solvers.push(None),
            }
        }
        Ok(Solvers {
            refinement: &plan.refinement,
            grids,
            solvers,
            nf: plan.n_algebra_points(),
        })
    }

    /// The point on grid `i` (`None`: no such grid or solver, or the point failed), with the
    /// factorizations added to `f`.
    fn row_on(&self, i: usize, point: &PointSpec, f: &mut usize) -> Option<PointRow> {
        let (row, n) = self.solvers.get(i)?.as_ref()?.solve(point).ok()?;
        *f += n;
        Some(row)
    }

    /// The errors of `fine` (on grid `idx[0]`) from `coarse`, `coarser` (grids `idx[1]`,
    /// `idx[2]`).
    fn errors(
        &self,
        fine: &PointRow,
        coarse: Option<&PointRow>,
        coarser: Option<&PointRow>,
        idx: [usize; 3],
    ) -> PointErrors {
        let r = |a: usize, b: usize| match (self.grids.get(a), self.grids.get(b)) {
            (Some(a), Some(b)) if a != b => ratio(a, b),
            _ => f64::NAN,
        };
        Levels {
            fine,
            coarse,
            coarser,
            r1: r(idx[0], idx[1]),
            r2: r(idx[1], idx[2]),
        }
        .errors(self.nf)
    }

    /// Solve `point` on its grids.
    pub fn solve(&self, point: &PointSpec) -> Solved {
        match self.refinement {
            Refinement::Target { accuracy, .. } => self.refine(point, *accuracy),
            Refinement::Estimate => self.estimate(point),
            Refinement::Off => self.fine_only(point),
        }
    }

    fn fine_only(&self, point: &PointSpec) -> Solved {
        let row = match self.solvers.first().and_then(Option::as_ref) {
            Some(s) => s.solve(point),
            None => Err(GeometryError::Invalid(
                "no solver for the table's grid".into(),
            )),
        };
        Solved {
            row,
            errors: None,
            grid: self.grids[0],
        }
    }

    /// The table's grid, estimated from the coarser ones (solved only where the fine point
    /// succeeded).
    fn estimate(&self, point: &PointSpec) -> Solved {
        let mut solved = self.fine_only(point);
        if let Ok((fine, f)) = &mut solved.row {
            let coarse = self.row_on(1, point, f);
            let coarser = self.row_on(2, point, f);
            solved.errors = Some(self.errors(fine, coarse.as_ref(), coarser.as_ref(), [0, 1, 2]));
        }
        solved
    }

    /// Up the ladder until the estimate meets `accuracy`, or to the last grid.
    fn refine(&self, point: &PointSpec, accuracy: f64) -> Solved {
        let mut rows: Vec<Option<PointRow>> = Vec::new();
        let mut f = 0;
        let last = self.grids.len() - 1;
        for k in 0..=last {
            let Some(fine) = self.row_on(k, point, &mut f) else {
                rows.push(None);
                continue;
            };
            if k >= 2 || k == last {
                let before = |i: usize| k.checked_sub(i).and_then(|j| rows[j].as_ref());
                let idx = [k, k.saturating_sub(1), k.saturating_sub(2)];
                let errors = self.errors(&fine, before(1), before(2), idx);
                if errors.worst() <= accuracy || k == last {
                    return Solved {
                        row: Ok((fine, f)),
                        errors: Some(errors),
                        grid: self.grids[k],
                    };
                }
            }
            rows.push(Some(fine));
        }
        // The last grid failed: its failure is the point's (solved again for its reason).
        let row = match self.solvers[last].as_ref() {
            Some(s) => s.solve(point).map(|(r, n)| (r, n + f)),
            None => Err(GeometryError::Invalid("no solver for the last grid".into())),
        };
        Solved {
            row,
            errors: None,
            grid: self.grids[last],
        }
    }
}
