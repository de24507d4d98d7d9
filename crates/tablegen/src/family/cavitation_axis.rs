//! The cavitation model as a table axis (`solver.cavitation = ["reynolds", "jfo"]`), and a
//! starved JFO film (`solver.supply-film-fraction`): a family wrapper, so that the sweep, the
//! table builder and the readers see one more equilibrium axis and nothing else.
//!
//! [`CavitationModels`] wraps the validated family. It declares the axis [`AXIS`] after the
//! wrapped family's own equilibrium axes (values 0, 1, ... coding the listed models in their
//! order, named in the root attribute [`VALUES_ATTRIBUTE`]). Its solver holds one solver of
//! the wrapped family per model, each built with [`SolveContext::cavitation_model`] (and the
//! pressure-only `cavitation`) set to that model and the JFO supply in
//! [`SolveContext::supply_film_fraction`]. A point's family index, row-major over the
//! family's axes then the cavitation axis, splits into the wrapped family's index and the
//! model's: `index = inner * n_models + model`.
//!
//! Values that one model's points carry and the others' do not (the JFO lands' cavities and
//! outflows, [`Family::model_extras`]) are written NaN on the other models' rows, so every
//! row of the table (and of each shard) names the same quantities; the table's last guard
//! ([`crate::assemble::finite`]) lets exactly those NaN through ([`undefined_in_row`]), and
//! a JFO point whose own such value is not finite fails here instead.

use super::{Extra, Family, FilmDomains, PointRow, PointSolver, PointSpec, RowKind, SolveContext};
use crate::config::common::{model_name, Listed};
use crate::config::CavitationModel;
use crate::table::{Axis, Quantity, Table};
use bearing_geometry::GeometryError;
use reynolds_core::Cavitation;
use std::sync::Arc;

/// Name of the table axis of the cavitation model.
pub const AXIS: &str = "cavitation";
/// Root attribute naming the codes of [`AXIS`]: `"0: reynolds (Swift-Stieber), 1: jfo
/// (mass-conserving, ...)"`.
pub const VALUES_ATTRIBUTE: &str = "cavitation_values";
/// Root attribute of a starved JFO table: the film fraction at the lands' leading edges.
pub const SUPPLY_ATTRIBUTE: &str = "supply_film_fraction";
/// Start of the description of a value of JFO rows only.
pub const JFO_ONLY: &str = "JFO:";

/// A family whose points are solved with each of several cavitation models (see the module
/// doc).
#[derive(Debug)]
pub struct CavitationModels {
    inner: Arc<dyn Family>,
    listed: Listed,
    models: Vec<CavitationModel>,
}

impl CavitationModels {
    /// Wrap `inner`, whose every listed model the plan has checked.
    pub fn new(inner: Arc<dyn Family>, listed: Listed) -> CavitationModels {
        CavitationModels {
            inner,
            models: listed.models(),
            listed,
        }
    }

    /// The wrapped family.
    pub fn inner(&self) -> &dyn Family {
        self.inner.as_ref()
    }

    /// The family as a wrapper, if it is one.
    pub fn of(family: &dyn Family) -> Option<&CavitationModels> {
        family.as_any().downcast_ref::<CavitationModels>()
    }

    /// Models along the axis (1 without an axis: a starved JFO film alone).
    fn n_models(&self) -> usize {
        if self.listed.is_axis() {
            self.models.len()
        } else {
            1
        }
    }

    /// The axis [`AXIS`], if the models make one.
    fn axis(&self) -> Option<Axis> {
        self.listed.is_axis().then(|| Axis {
            name: AXIS.into(),
            unit: "1".into(),
            description: format!(
                "cavitation model of the row, coded as the root attribute {VALUES_ATTRIBUTE} says: {}",
                self.listed.values_attribute()
            ),
            values: (0..self.models.len()).map(|k| k as f64).collect(),
        })
    }
}

impl Family for CavitationModels {
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }
    fn description(&self) -> &str {
        self.inner.description()
    }
    fn length_to_diameter(&self) -> f64 {
        self.inner.length_to_diameter()
    }
    fn unknowns(&self) -> Vec<String> {
        self.inner.unknowns()
    }
    fn speed_bound(&self) -> bool {
        self.inner.speed_bound()
    }
    fn equilibrium_axes(&self) -> Vec<Axis> {
        let mut axes = self.inner.equilibrium_axes();
        axes.extend(self.axis());
        axes
    }
    fn attributes(&self) -> Vec<(String, String)> {
        let mut a = self.inner.attributes();
        if self.listed.is_axis() {
            a.push((VALUES_ATTRIBUTE.into(), self.listed.values_attribute()));
        }
        let f = self.listed.supply_film_fraction();
        if f != 1.0 {
            a.push((
                SUPPLY_ATTRIBUTE.into(),
                format!("{f} (film fraction of the oil at every land's leading edge, JFO rows; 1 = flooded)"),
            ));
        }
        a
    }
    fn operating_keys(&self) -> Vec<&'static str> {
        self.inner.operating_keys()
    }
    fn runs_at_rest(&self) -> bool {
        self.inner.runs_at_rest()
    }
    fn active(&self) -> Option<&bearing_geometry::ActiveLubrication> {
        self.inner.active()
    }
    fn row_kind(&self) -> RowKind {
        self.inner.row_kind()
    }
    fn row_template(&self) -> Option<PointRow> {
        self.inner.row_template()
    }
    fn mass_conserving(&self) -> Result<(), String> {
        self.inner.mass_conserving()
    }
    fn model_extras(&self, model: CavitationModel) -> Vec<Extra> {
        self.inner.model_extras(model)
    }
    fn film_domains(&self, n_speeds: usize) -> FilmDomains {
        let d = self.inner.film_domains(n_speeds);
        FilmDomains {
            per_model: d.per_model,
            models: d.models * self.n_models(),
        }
    }

    fn solver<'a>(
        &'a self,
        ctx: SolveContext<'a>,
    ) -> Result<Box<dyn PointSolver + 'a>, GeometryError> {
        let models: Vec<CavitationModel> = self.models[..self.n_models()].to_vec();
        let mut solvers = Vec::with_capacity(models.len());
        for &m in &models {
            let mut c = ctx;
            c.cavitation_model = m;
            c.cavitation = match m {
                CavitationModel::Pressure(p) => p,
                _ => Cavitation::SwiftStieber,
            };
            c.supply_film_fraction = self.listed.supply_film_fraction();
            solvers.push(self.inner.solver(c)?);
        }
        let templates = models.iter().map(|&m| self.inner.model_extras(m)).collect();
        Ok(Box::new(ModelsSolver {
            solvers,
            templates,
            models,
        }))
    }
}

struct ModelsSolver<'a> {
    solvers: Vec<Box<dyn PointSolver + 'a>>,
    /// Per model: the values of its points only ([`Family::model_extras`]).
    templates: Vec<Vec<Extra>>,
    models: Vec<CavitationModel>,
}

impl PointSolver for ModelsSolver<'_> {
    fn solve(&self, point: &PointSpec) -> Result<(PointRow, usize), GeometryError> {
        let n = self.solvers.len();
        let (inner, m) = (point.family_index / n, point.family_index % n);
        let mut p = point.clone();
        p.family_index = inner;
        let (mut row, f) = self.solvers[m].solve(&p)?;
        if let Some(e) = self.templates[m].iter().find_map(|t| {
            row.extras
                .iter()
                .find(|e| e.name == t.name && !e.value.is_finite())
        }) {
            return Err(GeometryError::Invalid(format!(
                "{}: non-finite {} = {}",
                model_name(self.models[m]),
                e.name,
                e.value
            )));
        }
        for (k, template) in self.templates.iter().enumerate() {
            if k == m {
                continue;
            }
            for t in template {
                if !row.extras.iter().any(|e| e.name == t.name) {
                    row.extras.push(t.clone());
                }
            }
        }
        Ok((row, f))
    }
}

/// Whether quantity `q` may hold NaN in row `r` of `table` though the row is valid: a value
/// of JFO rows only (description starting with [`JFO_ONLY`]) on a row of another model of a
/// table over the cavitation model.
pub fn undefined_in_row(table: &Table, r: usize, q: &Quantity) -> bool {
    if !q.description.starts_with(JFO_ONLY) {
        return false;
    }
    let (Some(code), Some(values)) = (table.value(AXIS, r), table.attribute(VALUES_ATTRIBUTE))
    else {
        return false;
    };
    !codes(values, code, "jfo")
}

/// Whether `code` of the axis [`AXIS`] is the model `name` by the root attribute
/// [`VALUES_ATTRIBUTE`] `values` (`"0: reynolds (...), 1: jfo (...)"`).
pub fn codes(values: &str, code: f64, name: &str) -> bool {
    let want = format!("{code}: {name} ");
    values.split(", ").any(|p| p.starts_with(&want))
}
