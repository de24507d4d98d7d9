//! Bearing families as the sweep sees them.
//!
//! A table combines four choices that do not know about each other (DESIGN.md): the
//! geometry family (this module), the film model (isoviscous), the cavitation model
//! ([`crate::config::CavitationModel`]) and the actuation ([`crate::actuation`]). A family
//! declares what the sweep needs through [`Family`]: its own equilibrium axes (after the
//! point axes that every table has), its root attributes, whether its dimensionless
//! coefficients hold for one running speed only, and how an equilibrium point is solved
//! ([`PointSolver`]). The sweep ([`crate::sweep`]), the table builder ([`crate::assemble`])
//! and the readers work from those declarations and never match on the family.
//!
//! Adding a family: a module here (its solver), a module in [`crate::config`] (its config
//! section, validated into the family), and one registration line in
//! [`crate::config::FAMILIES`]. A family never sees the config or the plan: its solver gets a
//! [`SolveContext`], its points a [`PointSpec`].

pub mod cavitation_axis;
pub mod journal;
pub mod multirecess;
pub mod thermal_journal;
pub mod thrust;
pub mod tilting;

pub use crate::row::{Coefficients, Extra, PointRow, PointSpec, Target};

use crate::actuation::GainAxes;
use crate::table::Axis;
use bearing_geometry::{GeometryError, GridSpec, NewtonOptions};
use reynolds_core::Cavitation;

/// What a family's solver needs of the plan.
#[derive(Debug, Clone, Copy)]
pub struct SolveContext<'a> {
    pub grid: &'a GridSpec,
    pub cavitation: Cavitation,
    /// The cavitation model: [`crate::config::CavitationModel::Jfo`] reaches only the
    /// fixed-geometry journal family (the plan refuses it for the others).
    pub cavitation_model: crate::config::CavitationModel,
    /// The film fraction of the oil at every land's leading edge of a JFO film (1: flooded;
    /// below 1 from `solver.supply-film-fraction`, set by [`cavitation_axis`]).
    pub supply_film_fraction: f64,
    pub newton: &'a NewtonOptions,
    /// The distinct running speeds (rad/s) of a table over speed; empty otherwise.
    pub speeds_rad_s: &'a [f64],
    /// The actuation's gain axes.
    pub gains: &'a GainAxes,
}

/// The film domains a family's solver builds over a sweep, for the memory estimate
/// ([`crate::limits::film_bytes`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FilmDomains {
    /// Domains (lands, pads) of one model: those a point is solved on.
    pub per_model: usize,
    /// Models the solver keeps for the whole sweep (one per running speed of a
    /// speed-bound bearing, per chamber pressure, ...).
    pub models: usize,
}

/// What a family's table rows hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RowKind {
    /// A journal bearing's rows: the Sommerfeld number, eccentricity, the 2 x 2 coefficients
    /// and Lund's stability ([`PointRow::statics`], [`crate::assemble::columns`]), their
    /// dimensional counterparts with `[operating]`, and the family's extras.
    Journal,
    /// The family's own columns only: its [`Extra`]s (per point, or per row with
    /// [`Extra::rows`]) after the table's axes, no journal columns or groups; its points
    /// come as a physical speed and load ([`PointSpec::load_n`]), its `[operating]` is the
    /// lubricant (no journal diameter or clearance). A thrust bearing.
    Own,
}

/// A geometry family, validated from a config (see the module doc).
pub trait Family: Send + Sync + std::fmt::Debug {
    /// The family as `Any`, for code that needs its concrete type (see
    /// [`tilting::TiltingPad::of`]).
    fn as_any(&self) -> &dyn std::any::Any;
    /// Human-readable description of the bearing (root attribute `bearing_type`).
    fn description(&self) -> &str;
    /// L/D.
    fn length_to_diameter(&self) -> f64;
    /// The unknowns of its equilibrium (journal `x`, `y`, then the family's own, such as pad
    /// tilts), also the coordinates of its full matrices (root attribute
    /// `equilibrium_unknowns`).
    fn unknowns(&self) -> Vec<String> {
        vec!["x".into(), "y".into()]
    }
    /// Whether the dimensionless coefficients hold for one running speed (and the
    /// `[operating]` bearing) only: pad inertia, pivots or valves in physical units.
    fn speed_bound(&self) -> bool {
        false
    }
    /// The family's own equilibrium axes, after the point axes (each value needs its own
    /// equilibrium).
    fn equilibrium_axes(&self) -> Vec<Axis> {
        Vec::new()
    }
    /// Root attributes the family adds to its tables.
    fn attributes(&self) -> Vec<(String, String)> {
        Vec::new()
    }
    /// The `[operating]` keys beyond the common ones that the family reads (the others are
    /// refused: `operating.supply-pressure-pa`, `density-kg-m3`, `bulk-modulus-pa`).
    fn operating_keys(&self) -> Vec<&'static str> {
        Vec::new()
    }
    /// Whether the family runs with the journal at rest (`operating.speed-rpm = 0`: a
    /// hydrostatic bearing); its tables then have no speed-scaled groups.
    fn runs_at_rest(&self) -> bool {
        false
    }
    /// The actuation the family carries (active lubrication on its pads), if any.
    fn active(&self) -> Option<&bearing_geometry::ActiveLubrication> {
        None
    }
    /// What its rows hold (default: a journal bearing's columns).
    fn row_kind(&self) -> RowKind {
        RowKind::Journal
    }
    /// A family with its own rows: a row of NaN values holding the names, units and
    /// descriptions of its columns, for a table (or shard) in which no point was computed.
    fn row_template(&self) -> Option<PointRow> {
        None
    }
    /// Whether the family's solver takes mass-conserving (JFO) cavitation
    /// (`solver.cavitation = "jfo"`). `Err` with the reason when it does not: a sentence that
    /// completes "\"jfo\" (mass-conserving) ...", or an empty one for "not implemented yet
    /// for this bearing type" (the default; a family that implements JFO overrides this).
    fn mass_conserving(&self) -> Result<(), String> {
        Err(String::new())
    }
    /// The HDF5-only values that a point solved with `model` carries and the other models'
    /// points do not, as a template (names, units, descriptions, parity; values NaN): in a
    /// table over the cavitation model ([`cavitation_axis`]) the other models' rows carry
    /// them NaN. Default: none.
    fn model_extras(&self, _model: crate::config::CavitationModel) -> Vec<Extra> {
        Vec::new()
    }
    /// The film domains its solver will build for a table over `n_speeds` running speeds
    /// (0: not a table over speed).
    fn film_domains(&self, n_speeds: usize) -> FilmDomains;
    /// The solver of the plan's points, built once per sweep.
    fn solver<'a>(
        &'a self,
        ctx: SolveContext<'a>,
    ) -> Result<Box<dyn PointSolver + 'a>, GeometryError>;
}

/// Solves the equilibrium points of one sweep (shared by the worker threads).
pub trait PointSolver: Sync {
    /// The point's row and the factorizations it took.
    fn solve(&self, point: &PointSpec) -> Result<(PointRow, usize), GeometryError>;
}
