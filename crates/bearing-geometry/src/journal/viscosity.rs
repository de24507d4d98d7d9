//! The thermal hook of the fixed-geometry model: the same bearing with a viscosity ratio
//! `m = mu / mu_ref` on the nodes of each domain (`Reynolds::with_viscosity_ratio`: the
//! pattern and the symbolic Cholesky analysis are shared, only the face conductances
//! change), the load equilibrium from a given start, and the static film solutions at a
//! position. Everything else (Newton, perturbations, coefficients) is the isoviscous
//! model's code, so with `m = 1` every number is the isoviscous one bit for bit.

use super::bearing::Layout;
use super::coefficients::PointSolution;
use super::model::{Model, WarmStart};
use crate::error::GeometryError;
use crate::land::Land;
use crate::newton::NewtonOptions;
use reynolds_core::{Cavitation, LcpOptions, Reynolds, StaticSolution};

impl Model {
    /// The model with domain `k`'s viscosity ratio `ratios[k]` (one value per node of its
    /// grid). Lands only (a grooved, lobed or partial-arc bearing: the energy equation needs
    /// leading and trailing edges), pressure-only cavitation. The result has no coarse model
    /// (its equilibrium starts where [`Model::at_load_from`] is told).
    pub fn with_viscosity_ratios(&self, ratios: &[Vec<f64>]) -> Result<Model, GeometryError> {
        if !matches!(self.bearing.layout, Layout::Lands(_)) || self.mass_conserving {
            return Err(GeometryError::Invalid(
                "a viscosity field needs a bearing of lands (grooved, lobed or partial arc) with pressure-only cavitation".into(),
            ));
        }
        if ratios.len() != self.domains.len() {
            return Err(GeometryError::Invalid(format!(
                "viscosity ratios: {} fields for {} lands",
                ratios.len(),
                self.domains.len()
            )));
        }
        let mut domains = self.domains.clone();
        for (d, r) in domains.iter_mut().zip(ratios) {
            d.solver = d.solver.with_viscosity_ratio(r)?;
        }
        Ok(Model {
            bearing: self.bearing.clone(),
            domains,
            cavitation: self.cavitation,
            mass_conserving: false,
            supply: self.supply,
            coarse: None,
        })
    }

    /// The Reynolds solver of each domain, with its land, in the bearing's order.
    pub fn domain_solvers(&self) -> impl Iterator<Item = (&Land, &Reynolds)> {
        self.domains.iter().map(|d| (&d.land, &d.solver))
    }

    /// The static film solution of every domain at journal position `(x, y)` (each active
    /// set settled), and the warm start of the next.
    pub fn film_solutions(
        &self,
        x: f64,
        y: f64,
        warm: Option<&WarmStart>,
    ) -> Result<Vec<StaticSolution>, GeometryError> {
        self.static_solve(x, y, warm, &LcpOptions::default())
    }

    /// Equilibrium for the load `w` (solver units, along +x) by Newton from journal position
    /// `q0` (the robust Newton, each iterate's active set settled, if the fast one fails).
    pub fn at_load_from(
        &self,
        w: f64,
        q0: (f64, f64),
        opts: &NewtonOptions,
    ) -> Result<PointSolution, GeometryError> {
        if !(w > 0.0) || !w.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "load must be positive and finite, got {w}"
            )));
        }
        let mut fact = 0;
        let mut sol = match self.newton_load(w, q0, opts, false, &mut fact) {
            Ok(s) => s,
            Err(_) => self.newton_load(w, q0, opts, true, &mut fact)?,
        };
        sol.factorizations = fact;
        Ok(sol)
    }

    /// Whether the model's films use Swift-Stieber cavitation (what the energy equation's
    /// cavitated-region convention is written for).
    pub fn is_swift_stieber(&self) -> bool {
        !self.mass_conserving && self.cavitation == Cavitation::SwiftStieber
    }
}
