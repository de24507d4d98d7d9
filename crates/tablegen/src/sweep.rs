//! Evaluate a [`Plan`]: every equilibrium point in parallel (rayon), then the
//! frequency axis by small algebra, into a [`Table`].
//!
//! Each point is solved on its own from the same starting guess, so the result does not
//! depend on the number of threads or on the order in which points finish: the output is
//! bit-for-bit the same for any thread count.

use crate::config::{BearingKind, Plan, PointAxis};
use crate::table::{Axis, Quantity, Table};
use bearing_geometry::active::{ActiveDynamics, FrequencyTerms, Gains};
use bearing_geometry::groups;
use bearing_geometry::stability::{lund_stability, Stability};
use bearing_geometry::{
    Dimensionless, GeometryError, Model, Pivot, TiltingPadBearing, TiltingPadModel,
    TiltingPadSolution,
};
use rayon::prelude::*;
use reynolds_core::Cavitation;
use std::collections::BTreeMap;

/// The frame of every table (stored as a root attribute).
pub const FRAME: &str = "x along the static load (downward), y horizontal, journal rotating from x towards y; angles from x in the direction of rotation (Lund, Someya). kxy is the force along x per unit displacement along y.";

/// Definitions of the dimensionless groups (stored as a root attribute).
pub const DEFINITIONS: &str = "S = mu N L D (R/C)^2 / W (N rev/s); eccentricity = e/C; K = k C / W; B = b C Omega / W (Omega running speed, rad/s); freq_ratio = excitation / running speed; hmin = h_min / C; pmax = p_max L D / W; friction = (R/C) f; flow_in = Q / (R C N L); flow_side = Qs / Q; C is the bearing (assembled) clearance.";

/// Friction model (stored as a root attribute).
pub const FRICTION_MODEL: &str = "journal-surface shear mu U / h + (h / 2R) dp/dx; the Couette part counted over the whole film including the cavitated zone (full film of shear), the pressure part where the film is full";

/// Outcome of a sweep: the table and a summary.
#[derive(Debug, Clone)]
pub struct SweepResult {
    pub table: Table,
    /// Equilibrium points solved.
    pub points: usize,
    /// Failed equilibrium points by reason kind.
    pub failures: BTreeMap<String, usize>,
    /// Total factorizations over all points.
    pub factorizations: usize,
}

/// Kind of a failure, for the summary.
fn failure_kind(e: &GeometryError) -> &'static str {
    match e {
        GeometryError::Invalid(_) => "invalid input",
        GeometryError::Reynolds(_) => "Reynolds solver failed",
        GeometryError::NotConverged { .. } => "equilibrium did not converge",
        GeometryError::OutsideClearance { .. } => "no equilibrium inside the clearance",
        GeometryError::NoLoad { .. } => "no load capacity",
    }
}

/// A deterministic share of a table's equilibrium points: point `i` (its index along the
/// equilibrium axes, row-major) belongs to shard `index` of `count` when
/// `i % count == index`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    /// Whether equilibrium point `point` belongs to this shard.
    pub fn owns(&self, point: usize) -> bool {
        point % self.count == self.index
    }
}

/// `status` of the rows of points that a shard does not compute.
pub const NOT_IN_SHARD: &str = "not computed in this shard";

/// Root attribute of an actively lubricated bearing's table: the running speed (rpm) its
/// coefficients hold for.
pub const ACTIVE_SPEED_ATTRIBUTE: &str = "operating_speed_rpm";

/// Root attribute naming the shard of a shard table (`"K/N"`); absent in a whole table.
pub const SHARD_ATTRIBUTE: &str = "shard";

/// Root attribute: how many leading axes of the table span its equilibrium points (the
/// other axes are evaluated from each point's solution by small algebra). A flat row index
/// `r` belongs to equilibrium point `r / (product of the lengths of the other axes)`.
pub const EQUILIBRIUM_AXES_ATTRIBUTE: &str = "equilibrium_axes";

/// Run the sweep. `progress` is called once per finished equilibrium point (from worker
/// threads).
pub fn run(plan: &Plan, progress: &(dyn Fn() + Sync)) -> Result<SweepResult, GeometryError> {
    run_shard(plan, None, progress)
}

/// Run the share `shard` of the sweep (all of it for `None`). The table has every row; the
/// rows of points outside the shard hold NaN and the status [`NOT_IN_SHARD`], and the root
/// attribute [`SHARD_ATTRIBUTE`] says which shard it is. `SweepResult::points` counts the
/// points computed.
pub fn run_shard(
    plan: &Plan,
    shard: Option<Shard>,
    progress: &(dyn Fn() + Sync),
) -> Result<SweepResult, GeometryError> {
    let solver = PointSolver::new(plan)?;
    let n = plan.n_equilibrium_points();
    let owned: Vec<usize> = (0..n)
        .filter(|&i| shard.is_none_or(|s| s.owns(i)))
        .collect();
    let results: Vec<(usize, Result<PointRow, GeometryError>, usize)> = owned
        .par_iter()
        .map(|&i| {
            let r = solver.solve(plan, i);
            progress();
            match r {
                Ok((row, f)) => (i, Ok(row), f),
                Err(e) => (i, Err(e), 0),
            }
        })
        .collect();
    let mut failures = BTreeMap::new();
    for (_, r, _) in &results {
        if let Err(e) = r {
            *failures.entry(failure_kind(e).to_string()).or_insert(0) += 1;
        }
    }
    let factorizations = results.iter().map(|(_, _, f)| f).sum();
    let mut rows: Vec<Result<PointRow, String>> = vec![Err(NOT_IN_SHARD.to_string()); n];
    for (i, r, _) in results {
        rows[i] = r.map_err(|e| e.to_string());
    }
    let mut table = build_table(plan, &rows);
    if let Some(s) = shard {
        table.attributes.push((
            SHARD_ATTRIBUTE.to_string(),
            format!("{}/{}", s.index, s.count),
        ));
    }
    Ok(SweepResult {
        table,
        points: owned.len(),
        failures,
        factorizations,
    })
}

/// Stiffness `K = k C / W` and damping `B = b C Omega / W` (row i, column j; axes x, y).
pub type Coefficients = ([[f64; 2]; 2], [[f64; 2]; 2]);

/// One equilibrium point's values: the static row with the synchronous coefficients and
/// the stability measures, the coefficients at each frequency of the plan (empty: the
/// static row's, for every frequency), and values written to HDF5 only (name, unit,
/// description, value).
#[derive(Debug, Clone, PartialEq)]
pub struct PointRow {
    pub statics: Dimensionless,
    /// Per table row of the point (row-major over gain_p, gain_d, freq_ratio where the gain
    /// axes exist); empty: the static row's for every row.
    pub per_frequency: Vec<Coefficients>,
    /// Per table row: Lund's stability (empty: the static row's).
    pub stability: Vec<Stability>,
    /// Per table row: whether a valve saturated (empty: none).
    pub saturated: Vec<bool>,
    pub extras: Vec<(String, String, String, f64)>,
}

pub use crate::table::SATURATED;

/// The solver of a plan's equilibrium points, built once per sweep.
enum PointSolver {
    Fixed(Model),
    Tilting(Vec<TiltingPadModel>),
}

impl PointSolver {
    fn new(plan: &Plan) -> Result<PointSolver, GeometryError> {
        Ok(match &plan.bearing {
            BearingKind::Fixed(b) => {
                PointSolver::Fixed(Model::new(b, &plan.grid, plan.cavitation)?)
            }
            BearingKind::TiltingPad {
                bearing,
                chamber_pressure_pa,
                pressurized,
                supply_pressure_pa,
            } => {
                // One model per chamber pressure (the pressure is part of the bearing), and
                // per supply pressure (sharing the grids).
                let variants: Vec<TiltingPadBearing> = if chamber_pressure_pa.is_empty() {
                    vec![bearing.clone()]
                } else {
                    chamber_pressure_pa
                        .iter()
                        .map(|&pc| with_chamber_pressure(bearing, pressurized, pc))
                        .collect()
                };
                let mut models = Vec::new();
                for b in &variants {
                    let m = TiltingPadModel::new(b, &plan.grid, plan.cavitation)?;
                    if supply_pressure_pa.is_empty() {
                        models.push(m);
                    } else {
                        for &ps in supply_pressure_pa {
                            models.push(m.with_supply_pressure(ps)?);
                        }
                    }
                }
                PointSolver::Tilting(models)
            }
        })
    }

    /// Solve equilibrium point `i` (row-major over the plan's equilibrium axes).
    fn solve(&self, plan: &Plan, i: usize) -> Result<(PointRow, usize), GeometryError> {
        match self {
            PointSolver::Fixed(model) => {
                let sol = match &plan.points {
                    PointAxis::Eccentricity(e) => model.at_eccentricity(e[i], &plan.newton)?,
                    PointAxis::Sommerfeld(s) => model.at_sommerfeld(s[i], &plan.newton)?,
                };
                Ok((
                    PointRow {
                        statics: sol.dimensionless(),
                        per_frequency: Vec::new(),
                        stability: Vec::new(),
                        saturated: Vec::new(),
                        extras: Vec::new(),
                    },
                    sol.factorizations,
                ))
            }
            PointSolver::Tilting(models) => {
                let nc = models.len();
                let (ip, ic) = (i / nc, i % nc);
                let model = &models[ic];
                let sol = match &plan.points {
                    PointAxis::Eccentricity(e) => model.at_eccentricity(e[ip], &plan.newton)?,
                    PointAxis::Sommerfeld(s) => model.at_sommerfeld(s[ip], &plan.newton)?,
                };
                let mut row = tilting_row(model, &sol, &plan.frequency_ratio);
                if sol.ports.is_some() {
                    active_rows(model, &sol, plan, &mut row)?;
                }
                Ok((row, sol.factorizations))
            }
        }
    }
}

fn with_chamber_pressure(
    b: &TiltingPadBearing,
    pressurized: &[bool],
    pc: f64,
) -> TiltingPadBearing {
    let mut b = b.clone();
    for (pad, &on) in b.pads.iter_mut().zip(pressurized) {
        if let Pivot::Chamber { pressure_pa, .. } = &mut pad.pivot {
            *pressure_pa = if on { pc } else { 0.0 };
        }
    }
    b
}

/// The table row of a tilting-pad equilibrium: reduced coefficients per frequency, the
/// synchronous ones as the headline, Lund's stability at the whirl frequency found by
/// fixed-point iteration (PHYSICS.md), and the full matrices and pad states for HDF5.
fn tilting_row(model: &TiltingPadModel, sol: &TiltingPadSolution, freqs: &[f64]) -> PointRow {
    let w = sol.load();
    let scale = |m: [[f64; 2]; 2]| m.map(|r| r.map(|v| v / w));
    let per_frequency = freqs
        .iter()
        .map(|&f| {
            let r = sol.reduced(f);
            (scale(r.k), scale(r.b))
        })
        .collect();
    let sync = sol.reduced(1.0);
    let (k, c) = (scale(sync.k), scale(sync.b));
    // Whirl frequency ratio: the coefficients at w = wfr Omega, to a fixed point.
    let stability = whirl_fixed_point(lund_stability(&k, &c), &mut |f| {
        let r = sol.reduced(f);
        Ok(lund_stability(&scale(r.k), &scale(r.b)))
    })
    .unwrap_or(Stability {
        wfr: f64::NAN,
        mcrit: f64::NAN,
    });
    let statics = Dimensionless {
        sommerfeld: groups::sommerfeld_of_load(w),
        eccentricity: sol.x.hypot(sol.y),
        attitude_deg: sol.y.atan2(sol.x).to_degrees(),
        hmin: sol.min_film,
        pmax: 4.0 * sol.peak_pressure / w,
        friction: sol.friction / w,
        flow_in: std::f64::consts::PI * sol.flow_in,
        flow_side: sol.flow_side / sol.flow_in,
        k,
        c,
        stability,
    };
    let names = model.bearing().dof_names();
    let mut extras = Vec::new();
    for (i, t) in sol.tilts.iter().enumerate() {
        extras.push((
            format!("tilt_{}", i + 1),
            "1".to_string(),
            format!("tilt of pad {} as (R_p + t) delta / C", i + 1),
            *t,
        ));
    }
    for (i, (p, r)) in model.bearing().pads.iter().zip(&sol.radial).enumerate() {
        if p.moves_radially() {
            extras.push((
                format!("radial_{}", i + 1),
                "1".to_string(),
                format!("radial pivot displacement of pad {} / C (outwards)", i + 1),
                *r,
            ));
        }
    }
    let full = [
        (
            "k_full",
            "stiffness (film + pivot) over the coordinates, k C / W",
            &(&sol.film_stiffness + &sol.support_stiffness),
        ),
        (
            "c_full",
            "damping (film + pivot) over the coordinates, b C Omega / W",
            &(&sol.film_damping + &sol.support_damping),
        ),
        (
            "m_full",
            "pad inertia over the coordinates, m C Omega^2 / W",
            &sol.inertia,
        ),
    ];
    for (name, desc, m) in full {
        for (a, na) in names.iter().enumerate() {
            for (b, nb) in names.iter().enumerate() {
                extras.push((
                    format!("{name}_{na}_{nb}"),
                    "1".to_string(),
                    format!("{desc}: row {na}, column {nb}"),
                    m[(a, b)] / w,
                ));
            }
        }
    }
    PointRow {
        statics,
        per_frequency,
        stability: Vec::new(),
        saturated: Vec::new(),
        extras,
    }
}

/// The rows of an actively lubricated point: coefficients per frequency and gain point by
/// superposition (no Reynolds solve), Lund's stability per gain point at its own whirl
/// frequency (fixed point, as for passive pads), saturation flags, and the port pressures and
/// flows for HDF5. Replaces the passive frequency rows that `tilting_row` made.
fn active_rows(
    model: &TiltingPadModel,
    sol: &TiltingPadSolution,
    plan: &Plan,
    row: &mut PointRow,
) -> Result<(), GeometryError> {
    let bearing = model.bearing();
    let (Some(lub), Some(ph)) = (&bearing.active, &bearing.physical) else {
        return Ok(());
    };
    let w = sol.load();
    let scale = |m: [[f64; 2]; 2]| m.map(|r| r.map(|v| v / w));
    // Gain points, each with one gain per valve: the gain_p x gain_d grid applied to every
    // valve, or the named gain sets.
    let nv = lub.valves.len();
    let gains: Vec<Vec<Gains>> = if plan.gain_sets.is_empty() {
        plan.gain_p
            .iter()
            .flat_map(|&p| {
                plan.gain_d.iter().map(move |&d| {
                    vec![
                        Gains {
                            p_v_per_m: p,
                            d_v_s_per_m: d,
                        };
                        nv
                    ]
                })
            })
            .collect()
    } else {
        plan.gain_sets.iter().map(|g| g.per_valve.clone()).collect()
    };
    // The pressure-feedback gain enters the port equations: one set of frequency terms per
    // value (none listed: the config's own).
    let variants: Vec<_> = if plan.gain_pressure.is_empty() {
        vec![lub.clone()]
    } else {
        plan.gain_pressure
            .iter()
            .map(|&gc| lub.with_pressure_gain(gc))
            .collect()
    };
    let n = variants.len() * plan.frequency_ratio.len() * gains.len();
    row.per_frequency = Vec::with_capacity(n);
    row.stability = Vec::with_capacity(n);
    row.saturated = Vec::with_capacity(n);
    let mut headline = None;
    for variant in &variants {
        let dynm = ActiveDynamics::new(sol, variant, ph)?;
        let terms: Vec<FrequencyTerms> = plan
            .frequency_ratio
            .iter()
            .map(|&f| dynm.at_frequency(f))
            .collect::<Result<_, _>>()?;
        // Stability per gain point: the coefficients at w = wfr Omega, to a fixed point.
        let sync = dynm.at_frequency(1.0)?;
        if headline.is_none() {
            headline = Some(sync.clone());
        }
        let mut stab = Vec::with_capacity(gains.len());
        for g in &gains {
            let (r, _) = sync.coefficients_per_valve(g);
            let st = whirl_fixed_point(lund_stability(&scale(r.k), &scale(r.b)), &mut |f| {
                let (r, _) = dynm.at_frequency(f)?.coefficients_per_valve(g);
                Ok(lund_stability(&scale(r.k), &scale(r.b)))
            })?;
            stab.push(st);
        }
        // Row-major over (gain_pressure, gain_p, gain_d, freq_ratio), the frequency fastest.
        for (g, st) in gains.iter().zip(&stab) {
            for t in &terms {
                let (r, sat) = t.coefficients_per_valve(g);
                row.per_frequency.push((scale(r.k), scale(r.b)));
                row.stability.push(*st);
                row.saturated.push(sat);
            }
        }
    }
    let sync = headline.expect("at least one variant");
    // The headline (static row) coefficients: synchronous, gains zero (first pressure gain).
    let (r0, _) = sync.coefficients(Gains {
        p_v_per_m: 0.0,
        d_v_s_per_m: 0.0,
    });
    row.statics.k = scale(r0.k);
    row.statics.c = scale(r0.b);
    let units = bearing_geometry::active::Units::new(ph);
    let pl = sol.ports.as_ref().expect("active rows need ports");
    for (k, (p, q)) in pl.pressures.iter().zip(&pl.flows).enumerate() {
        let (valve, port) = (k / 2 + 1, if k % 2 == 0 { "A" } else { "B" });
        row.extras.push((
            format!("port_pressure_{}{}", valve, port.to_lowercase()),
            "Pa".to_string(),
            format!("static pressure of port {port} of valve {valve} (gauge)"),
            p * units.pressure,
        ));
        row.extras.push((
            format!("port_flow_{}{}", valve, port.to_lowercase()),
            "1".to_string(),
            format!(
                "static flow from port {port} of valve {valve} into the film through its orifices, Q / (R C N L) (negative: out of the film)"
            ),
            // Solver flow unit Omega R C L / 2 = pi R C N L.
            q * std::f64::consts::PI,
        ));
    }
    Ok(())
}

/// Most iterations for the whirl frequency ratio's fixed point.
const WFR_ITERATIONS: usize = 60;

/// Lund's stability at the whirl frequency ratio `w` that reproduces itself: `phi(w) = w` with
/// `phi(w)` the wfr of the coefficients at frequency ratio `w` (PHYSICS.md: frequency-dependent
/// coefficients). Secant steps on `phi(w) - w` from the direct iterates, falling back to
/// plain iteration when a step leaves the positive axis; stops at `|phi(w) - w| < 1e-12 w`.
/// Without a threshold at the start (`wfr` NaN: stable for any mass) that is the answer; the
/// last iterate when the budget runs out.
fn whirl_fixed_point(
    start: Stability,
    phi: &mut dyn FnMut(f64) -> Result<Stability, GeometryError>,
) -> Result<Stability, GeometryError> {
    let mut w0 = start.wfr;
    if !(w0 > 0.0) {
        return Ok(start);
    }
    let mut s0 = phi(w0)?;
    if !(s0.wfr > 0.0) {
        return Ok(s0);
    }
    let mut g0 = s0.wfr - w0;
    let mut w1 = s0.wfr;
    for _ in 0..WFR_ITERATIONS {
        let s1 = phi(w1)?;
        if !(s1.wfr > 0.0) {
            return Ok(s1);
        }
        let g1 = s1.wfr - w1;
        if g1.abs() < 1e-12 * w1 {
            return Ok(s1);
        }
        let secant = if g1 != g0 {
            w1 - g1 * (w1 - w0) / (g1 - g0)
        } else {
            s1.wfr
        };
        let next = if secant > 0.0 && secant.is_finite() {
            secant
        } else {
            s1.wfr
        };
        (w0, g0, s0) = (w1, g1, s1);
        w1 = next;
    }
    Ok(s0)
}

struct Column {
    name: &'static str,
    description: &'static str,
    get: fn(&Dimensionless) -> f64,
}

const STATIC_COLUMNS: &[Column] = &[
    Column { name: "attitude_deg", description: "attitude angle: from the load line (x) to the line of centres, in the direction of rotation (deg)", get: |d| d.attitude_deg },
    Column { name: "hmin", description: "minimum film thickness h_min / C", get: |d| d.hmin },
    Column { name: "pmax", description: "peak film pressure p_max L D / W", get: |d| d.pmax },
    Column { name: "friction", description: "friction variable (R/C) f, f = friction force / W (full Couette shear over the cavitated zone)", get: |d| d.friction },
    Column { name: "flow_in", description: "flow entering the film Q / (R C N L): through the section of largest film (360-degree film) or through the land leading edges (grooved bearings)", get: |d| d.flow_in },
    Column { name: "flow_side", description: "side-flow ratio Qs / Q, the fraction of the inlet flow leaving through the bearing ends", get: |d| d.flow_side },
];

const COEFF_COLUMNS: &[Column] = &[
    Column {
        name: "kxx",
        description: "stiffness kxx C / W",
        get: |d| d.k[0][0],
    },
    Column {
        name: "kxy",
        description: "stiffness kxy C / W (force along x per displacement along y)",
        get: |d| d.k[0][1],
    },
    Column {
        name: "kyx",
        description: "stiffness kyx C / W (force along y per displacement along x)",
        get: |d| d.k[1][0],
    },
    Column {
        name: "kyy",
        description: "stiffness kyy C / W",
        get: |d| d.k[1][1],
    },
    Column {
        name: "cxx",
        description: "damping cxx C Omega / W",
        get: |d| d.c[0][0],
    },
    Column {
        name: "cxy",
        description: "damping cxy C Omega / W",
        get: |d| d.c[0][1],
    },
    Column {
        name: "cyx",
        description: "damping cyx C Omega / W",
        get: |d| d.c[1][0],
    },
    Column {
        name: "cyy",
        description: "damping cyy C Omega / W",
        get: |d| d.c[1][1],
    },
    Column {
        name: "wfr",
        description: "Lund's whirl frequency ratio at the stability threshold (NaN: no threshold)",
        get: |d| d.stability.wfr,
    },
    Column {
        name: "mcrit",
        description: "Lund's critical mass M C Omega^2 / W per bearing (inf: stable for any mass)",
        get: |d| d.stability.mcrit,
    },
];

/// The table of a plan from the outcome of each equilibrium point (row-major over the
/// plan's equilibrium axes; a point's error message becomes the `status` of its rows).
pub fn build_table(plan: &Plan, rows: &[Result<PointRow, String>]) -> Table {
    let nf = plan.n_algebra_points();
    let npts = rows.len() * nf;
    let (point_axis, other) = match &plan.points {
        PointAxis::Eccentricity(v) => (
            Axis {
                name: "eccentricity".into(),
                unit: "1".into(),
                description: "eccentricity ratio e / C (prescribed; load along x)".into(),
                values: v.clone(),
            },
            (
                "sommerfeld",
                "Sommerfeld number S = mu N L D (R/C)^2 / W",
                (|d: &Dimensionless| d.sommerfeld) as fn(&Dimensionless) -> f64,
            ),
        ),
        PointAxis::Sommerfeld(v) => (
            Axis {
                name: "sommerfeld".into(),
                unit: "1".into(),
                description:
                    "Sommerfeld number S = mu N L D (R/C)^2 / W (prescribed; load along x)".into(),
                values: v.clone(),
            },
            (
                "eccentricity",
                "eccentricity ratio e / C at equilibrium",
                (|d: &Dimensionless| d.eccentricity) as fn(&Dimensionless) -> f64,
            ),
        ),
    };
    let mut axes = vec![point_axis];
    if let BearingKind::TiltingPad {
        chamber_pressure_pa,
        ..
    } = &plan.bearing
    {
        if !chamber_pressure_pa.is_empty() {
            axes.push(Axis {
                name: "chamber_pressure".into(),
                unit: "Pa".into(),
                description: "static pressure of the hydraulic chambers under the pads (gauge)"
                    .into(),
                values: chamber_pressure_pa.clone(),
            });
        }
    }
    let mut supply_axis = false;
    if let BearingKind::TiltingPad {
        supply_pressure_pa, ..
    } = &plan.bearing
    {
        if !supply_pressure_pa.is_empty() {
            supply_axis = true;
            axes.push(Axis {
                name: "supply_pressure".into(),
                unit: "Pa".into(),
                description: "supply pressure of the servo valves (gauge); the static injection comes from the leakage of the centred under-lapped spools".into(),
                values: supply_pressure_pa.clone(),
            });
        }
    }
    let n_equilibrium_axes = axes.len();
    let gain_axes = !plan.gain_p.is_empty();
    if !plan.gain_pressure.is_empty() {
        axes.push(Axis {
            name: "gain_pressure".into(),
            unit: "V/Pa".into(),
            description: "pressure-feedback gain G_c of every valve (times its gain-scale): u += G_c (P_A - P_B), the port (chamber) pressures".into(),
            values: plan.gain_pressure.clone(),
        });
    }
    if !plan.gain_sets.is_empty() {
        axes.push(Axis {
            name: "gain_set".into(),
            unit: "1".into(),
            description: format!(
                "index of the named gain set (per valve: G_P in V/m, G_D in V s/m): {}",
                plan.gain_sets
                    .iter()
                    .enumerate()
                    .map(|(k, g)| format!(
                        "{k} = {} (G_P {:?}, G_D {:?})",
                        g.name,
                        g.per_valve.iter().map(|x| x.p_v_per_m).collect::<Vec<_>>(),
                        g.per_valve
                            .iter()
                            .map(|x| x.d_v_s_per_m)
                            .collect::<Vec<_>>()
                    ))
                    .collect::<Vec<_>>()
                    .join("; ")
            ),
            values: (0..plan.gain_sets.len()).map(|k| k as f64).collect(),
        });
    }
    if gain_axes {
        axes.push(Axis {
            name: "gain_p".into(),
            unit: "V/m".into(),
            description: "proportional gain G_P of every valve's controller (times its gain-scale), on the journal displacement along the valve's axis".into(),
            values: plan.gain_p.clone(),
        });
        axes.push(Axis {
            name: "gain_d".into(),
            unit: "V s/m".into(),
            description: "derivative gain G_D of every valve's controller (times its gain-scale), on the journal velocity along the valve's axis".into(),
            values: plan.gain_d.clone(),
        });
    }
    axes.push(Axis {
        name: "freq_ratio".into(),
        unit: "1".into(),
        description: "excitation frequency / running speed".into(),
        values: plan.frequency_ratio.clone(),
    });
    // A static value is repeated over the frequencies of its point.
    let per_point = |get: &dyn Fn(&PointRow) -> f64| -> Vec<f64> {
        let mut v = Vec::with_capacity(npts);
        for r in rows {
            let x = r.as_ref().map(get).unwrap_or(f64::NAN);
            v.extend(std::iter::repeat_n(x, nf));
        }
        v
    };
    // A coefficient takes its frequency's value where the point has them.
    let per_frequency = |get: &dyn Fn(&Coefficients) -> f64| -> Vec<f64> {
        let mut v = Vec::with_capacity(npts);
        for r in rows {
            for f in 0..nf {
                v.push(match r {
                    Ok(row) if row.per_frequency.len() == nf => get(&row.per_frequency[f]),
                    Ok(row) => get(&(row.statics.k, row.statics.c)),
                    Err(_) => f64::NAN,
                });
            }
        }
        v
    };
    let mut quantities = vec![Quantity {
        name: other.0.into(),
        unit: "1".into(),
        description: other.1.into(),
        values: per_point(&|r: &PointRow| (other.2)(&r.statics)),
    }];
    for c in STATIC_COLUMNS {
        quantities.push(Quantity {
            name: c.name.into(),
            unit: if c.name == "attitude_deg" {
                "deg".into()
            } else {
                "1".into()
            },
            description: c.description.into(),
            values: per_point(&|r: &PointRow| (c.get)(&r.statics)),
        });
    }
    for c in COEFF_COLUMNS {
        let (i, j, damping) = match c.name.as_bytes() {
            [k, a, b] if *k == b'k' || *k == b'c' => {
                (usize::from(*a == b'y'), usize::from(*b == b'y'), *k == b'c')
            }
            _ => {
                // Stability columns: per point, or per row where the gains change them.
                let mut values = Vec::with_capacity(npts);
                for r in rows {
                    for a in 0..nf {
                        values.push(match r {
                            Ok(row) if row.stability.len() == nf => {
                                let mut d = row.statics;
                                d.stability = row.stability[a];
                                (c.get)(&d)
                            }
                            Ok(row) => (c.get)(&row.statics),
                            Err(_) => f64::NAN,
                        });
                    }
                }
                quantities.push(Quantity {
                    name: c.name.into(),
                    unit: "1".into(),
                    description: c.description.into(),
                    values,
                });
                continue;
            }
        };
        quantities.push(Quantity {
            name: c.name.into(),
            unit: "1".into(),
            description: c.description.into(),
            values: per_frequency(&|kc: &Coefficients| {
                if damping {
                    kc.1[i][j]
                } else {
                    kc.0[i][j]
                }
            }),
        });
    }
    // HDF5-only values: names from the first computed point.
    if let Some(first) = rows.iter().find_map(|r| r.as_ref().ok()) {
        for (k, (name, unit, desc, _)) in first.extras.iter().enumerate() {
            quantities.push(Quantity {
                name: name.clone(),
                unit: unit.clone(),
                description: desc.clone(),
                values: per_point(&|r: &PointRow| r.extras.get(k).map(|e| e.3).unwrap_or(f64::NAN)),
            });
        }
    }
    let mut status = Vec::with_capacity(npts);
    for r in rows {
        match r {
            Ok(row) if row.saturated.len() == nf => status.extend(
                row.saturated
                    .iter()
                    .map(|&sat| if sat { SATURATED } else { "ok" }.to_string()),
            ),
            Ok(_) => status.extend(std::iter::repeat_n("ok".to_string(), nf)),
            Err(e) => status.extend(std::iter::repeat_n(e.clone(), nf)),
        }
    }
    let mut csv_columns: Vec<String> = ["sommerfeld", "eccentricity"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    csv_columns.extend(STATIC_COLUMNS.iter().map(|c| c.name.to_string()));
    if axes.iter().any(|a| a.name == "chamber_pressure") {
        csv_columns.push("chamber_pressure".into());
    }
    if supply_axis {
        csv_columns.push("supply_pressure".into());
    }
    // DESIGN.md: the axes a bearing type adds stand between the static columns and
    // `freq_ratio` (the rows still run over the axes in the HDF5 order).
    if !plan.gain_pressure.is_empty() {
        csv_columns.push("gain_pressure".into());
    }
    if !plan.gain_sets.is_empty() {
        csv_columns.push("gain_set".into());
    }
    if gain_axes {
        csv_columns.push("gain_p".into());
        csv_columns.push("gain_d".into());
    }
    csv_columns.push("freq_ratio".into());
    csv_columns.extend(COEFF_COLUMNS.iter().map(|c| c.name.to_string()));
    let cavitation = match plan.cavitation {
        Cavitation::Gumbel => "gumbel (half-Sommerfeld)",
        Cavitation::SwiftStieber => "reynolds (Swift-Stieber)",
    };
    let mut attributes = vec![
        ("config".to_string(), plan.config_text.clone()),
        (
            EQUILIBRIUM_AXES_ATTRIBUTE.to_string(),
            n_equilibrium_axes.to_string(),
        ),
        (
            "tool_version".to_string(),
            format!("bearing-tables {}", env!("CARGO_PKG_VERSION")),
        ),
        ("frame".to_string(), FRAME.to_string()),
        ("definitions".to_string(), DEFINITIONS.to_string()),
        ("bearing_type".to_string(), plan.bearing_type.clone()),
        (
            "length_to_diameter".to_string(),
            format!("{}", plan.bearing.length_to_diameter()),
        ),
        ("cavitation".to_string(), cavitation.to_string()),
        ("friction_model".to_string(), FRICTION_MODEL.to_string()),
        (
            "grid".to_string(),
            format!(
                "{} x {} nodes per land (circumferential x axial)",
                plan.grid.circumferential, plan.grid.axial
            ),
        ),
    ];
    if let BearingKind::TiltingPad {
        bearing:
            TiltingPadBearing {
                active: Some(a),
                physical: Some(ph),
                ..
            },
        ..
    } = &plan.bearing
    {
        attributes.push((
            ACTIVE_SPEED_ATTRIBUTE.to_string(),
            format!("{}", ph.speed_rad_s * 30.0 / std::f64::consts::PI),
        ));
        attributes.push((
            "active_lubrication".to_string(),
            format!(
                "{:?} mode, {} valve(s) feeding {}; the coefficients hold for this running speed, viscosity and clearance only (valve, orifice and controller act in physical units); saturated rows (status \"saturated\") hold the gain at the limit of the valves' linear range |G_P + j w G_D| <= {} V/m",
                a.mode,
                a.valves.len(),
                if a.chambers { "the pads' hydraulic chambers".to_string() } else { format!("{} orifice(s)", a.orifices.len()) },
                a.range.max_gain_v_per_m()
            ),
        ));
    }
    if let BearingKind::TiltingPad { bearing, .. } = &plan.bearing {
        attributes.push((
            "full_matrix_coordinates".to_string(),
            format!(
                "{} (journal x, y in C; pad tilt as (R_p + t) delta / C; radial pivot displacement in C, outwards); k_full, c_full, m_full hold (film + pivot) stiffness, damping and pad inertia, divided by W/C, W/(C Omega), W/(C Omega^2); the reduced coefficients are Z_jj - Z_jp (Z_pp - w^2 M_p)^-1 Z_pj",
                bearing.dof_names().join(",")
            ),
        ));
    }
    Table {
        name: plan.name.clone(),
        axes,
        quantities,
        status,
        csv_columns,
        attributes,
    }
}
