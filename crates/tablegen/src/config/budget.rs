//! The memory a plan will take, estimated when the config is read and refused beyond the
//! limit ([`crate::limits`]) before any work: the grids of all film domains, and the table.
//!
//! Film domains: every domain (land, pad) of every model the family's solver keeps
//! ([`crate::family::FilmDomains`]) holds [`limits::BYTES_PER_NODE_HELD`] per node for the
//! whole sweep, and each worker thread factorizes the domains of one model at a time
//! ([`limits::BYTES_PER_NODE_FACTORIZATION`] per node); a mass-conserving (JFO) domain adds
//! its sparse LU to both ([`jfo_bytes_per_node`]).
//!
//! Table: every row holds its quantities and its status; each equilibrium point its
//! family's values (see [`table_bytes`]).

use super::{rule, ConfigError, Plan, RawConfig};
use crate::limits::{self, times};

/// Quantities of a row other than the family's own values, rounded up: the axes, the
/// dimensionless columns (8 static, 10 coefficient and stability columns, the frequency
/// ratio) and their dimensional counterparts; 40 today.
const COLUMNS_PER_ROW: u64 = 64;

/// Bytes per table value: the value and one copy of it while a file is written.
const BYTES_PER_VALUE: u64 = 16;

/// Bytes per row beyond its values: the status string (24 bytes and its text) and the
/// row's coefficients, stability and saturation flag in the point's result.
const BYTES_PER_ROW: u64 = 160;

/// Bytes per family value of an equilibrium point while the table is built (value,
/// name, unit and description).
const BYTES_PER_EXTRA: u64 = 256;

/// Refuse a plan whose film grids or table would need more memory than the limit.
pub fn check(plan: &Plan, raw: &RawConfig) -> Result<(), ConfigError> {
    check_films(plan)?;
    check_table(plan, raw)
}

/// Bytes per grid node that a mass-conserving (JFO) domain takes beyond a Reynolds one, held
/// for the sweep (its symbolic LU analysis, `reynolds_core::jfo::Jfo::new`) and again per
/// factorization in flight (the numeric real LU of a partition with a reformation front and
/// the complex LU of each harmonic evaluation): `JFO_BYTES_BASE + JFO_BYTES_PER_AXIAL x
/// axial nodes` each, as the LU's fill per node grows with the axial count.
///
/// Measured (peak RSS, `/usr/bin/time -f %M`, one JFO point minus one Swift-Stieber point of
/// Lund & Thomsen's two-groove bearing at eps 0.6, one thread, per node of the two lands'
/// grids): 587 bytes at 120 x 60; 851, 949, 985 at 240, 480, 960 x 120; 1429, 1800, 1652 at
/// 120, 240, 480 x 240. Held and in flight apart at 240 x 240 (two points on two threads):
/// 740 held, 1061 per thread. The rule gives 490, 730 and 1210 bytes each, so one thread's
/// 980, 1460 and 2420: 1.3 to 1.7 times the measured (docs/jfo.md, "Memory").
pub const JFO_BYTES_BASE: u64 = 250;
/// See [`JFO_BYTES_BASE`].
pub const JFO_BYTES_PER_AXIAL: u64 = 4;

/// Bytes per node of a JFO domain on `g` beyond a Reynolds one (see [`JFO_BYTES_BASE`]).
pub fn jfo_bytes_per_node(g: &bearing_geometry::GridSpec) -> u64 {
    JFO_BYTES_BASE + JFO_BYTES_PER_AXIAL * g.axial as u64
}

/// The models (of [`crate::family::FilmDomains::models`]) whose domains are JFO ones.
fn jfo_models(plan: &Plan, models: usize) -> usize {
    use super::CavitationModel;
    match &plan.cavitation_listed {
        None if plan.cavitation_model == CavitationModel::Jfo => models,
        None => 0,
        Some(l) => {
            let listed = l.models();
            let on_axis = if l.is_axis() { listed.len() } else { 1 };
            if listed.contains(&CavitationModel::Jfo) {
                models / on_axis.max(1)
            } else {
                0
            }
        }
    }
}

/// The estimated bytes of a plan's film domains: their grids (every grid of the error
/// estimate or of the ladder of `solver.accuracy`, every domain of every model) held for the
/// sweep, and one model's domains factorized by each worker thread on the largest grid;
/// JFO domains with their LU ([`jfo_bytes_per_node`]).
pub fn film_bytes(plan: &Plan) -> u64 {
    let d = plan.family.film_domains(plan.speeds_rad_s().len());
    let nodes = |g: &bearing_geometry::GridSpec| (g.circumferential as u128) * (g.axial as u128);
    let grids = crate::accuracy::solve::grids(plan);
    let held: u128 = grids.iter().map(nodes).sum();
    let point_nodes = nodes(&plan.grid) * d.per_model as u128;
    let threads = limits::threads();
    let reynolds = limits::film_bytes(
        held * (d.per_model * d.models) as u128,
        point_nodes,
        threads,
    );
    let jfo = jfo_models(plan, d.models);
    if jfo == 0 {
        return reynolds;
    }
    let held_jfo = grids
        .iter()
        .map(|g| {
            limits::times(
                nodes(g) * (d.per_model * jfo) as u128,
                jfo_bytes_per_node(g),
            )
        })
        .fold(0u64, u64::saturating_add);
    let in_flight = limits::times(
        point_nodes.saturating_mul(threads as u128),
        jfo_bytes_per_node(&plan.grid),
    );
    reynolds.saturating_add(held_jfo).saturating_add(in_flight)
}

fn check_films(plan: &Plan) -> Result<(), ConfigError> {
    let d = plan.family.film_domains(plan.speeds_rad_s().len());
    let threads = limits::threads();
    let bytes = film_bytes(plan);
    let models = match d.models {
        1 => String::new(),
        m => format!(" ({} per model x {m} models)", d.per_model),
    };
    let domains = d.per_model * d.models;
    let plural = |n: usize| if n == 1 { "" } else { "s" };
    let grids = match crate::accuracy::solve::grids(plan).len() {
        1 => String::new(),
        n => format!(" (and {} coarser grids)", n - 1),
    };
    let lu = if jfo_models(plan, d.models) > 0 {
        " (mass-conserving ones with their sparse LU)"
    } else {
        ""
    };
    let what = format!(
        "the grids of {domains} film domain{}{models} of {} x {} nodes{grids}{lu}, factorized on {threads} thread{},",
        plural(domains),
        plan.grid.circumferential,
        plan.grid.axial,
        plural(threads),
    );
    let key = match plan.refinement {
        crate::accuracy::Refinement::Target { .. } => "solver.accuracy",
        _ => "solver.grid",
    };
    limits::check(what, bytes).map_err(|e| rule(key, e.to_string()))
}

/// The estimated bytes of a plan's table.
pub fn table_bytes(plan: &Plan) -> u64 {
    let points = plan.n_equilibrium_points() as u128;
    let rows = points * plan.n_algebra_points() as u128;
    let dofs = plan.family.unknowns().len() as u64;
    // Per point: pad tilts and radial displacements, two full matrices, port values.
    let extras = 2 * dofs * dofs + 4 * dofs;
    let per_row = (COLUMNS_PER_ROW + extras) * BYTES_PER_VALUE + BYTES_PER_ROW;
    times(rows, per_row).saturating_add(times(points, extras * BYTES_PER_EXTRA))
}

fn check_table(plan: &Plan, raw: &RawConfig) -> Result<(), ConfigError> {
    let rows = plan.n_equilibrium_points() as u128 * plan.n_algebra_points() as u128;
    let keys = axis_keys(raw).join(", ");
    limits::check(format!("a table of {rows} rows"), table_bytes(plan))
        .map_err(|e| rule(&keys, format!("{e}; fewer values along these axes")))
}

/// The `[sweep]` keys that span the table (those given).
fn axis_keys(raw: &RawConfig) -> Vec<&'static str> {
    let s = &raw.sweep;
    [
        ("sweep.eccentricity", s.eccentricity.is_some()),
        ("sweep.sommerfeld", s.sommerfeld.is_some()),
        ("sweep.speed-rpm", s.speed_rpm.is_some()),
        ("sweep.load-n", s.load_n.is_some()),
        ("sweep.chamber-pressure-pa", s.chamber_pressure_pa.is_some()),
        ("sweep.supply-pressure-pa", s.supply_pressure_pa.is_some()),
        ("sweep.gain-p", s.gain_p.is_some()),
        ("sweep.gain-d", s.gain_d.is_some()),
        ("sweep.gain-pressure", s.gain_pressure.is_some()),
        ("sweep.gain-sets", s.gain_sets.is_some()),
        ("sweep.frequency-ratio", s.frequency_ratio.is_some()),
        ("sweep.frequency-hz", s.frequency_hz.is_some()),
    ]
    .into_iter()
    .filter_map(|(k, given)| given.then_some(k))
    .collect()
}
