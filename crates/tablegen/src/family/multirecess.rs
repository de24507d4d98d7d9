//! The multirecess hybrid journal bearing family (issue 12): the physics of
//! [`bearing_geometry::multirecess`] as table rows.
//!
//! The bearing is physical (supply pressure, restrictors, speed), so its dimensionless
//! coefficients hold for one bearing and speed only ([`Family::speed_bound`]). One model per
//! (running speed, supply pressure), all sharing the land conductance and the restrictor
//! sizing of the first ([`MultirecessModel::at_operating`]: no factorization).
//!
//! **Points.** `Target::Sommerfeld(S)` is the equilibrium for the load
//! `W = mu N L D (R/C)^2 / S` at the point's speed with the supply pressure held fixed (a
//! Sommerfeld axis at fixed speed is an axis over the load at fixed `P_s`);
//! `Target::Eccentricity(e)` is the journal at `e` with the attitude at which the film force
//! is along the load line x (Newton on the attitude).
//!
//! **At rest** (`operating.speed-rpm = 0`, a hydrostatic table over eccentricity): the
//! groups scaled by the speed are written as the values their definitions give at
//! `Omega = 0`: `sommerfeld = 0`, damping `B = b C Omega / W = 0`, `friction = 0` (no
//! friction at rest), and `flow_in = NaN`: its definition `Q / (R C N L)` gives no value
//! (the finite-row guard lets that NaN through in a table at rest). The
//! physical values are columns of their own, with the names the dimensional columns of a
//! running table have (`load_n`, `kxx_n_per_m` .., `cxx_n_s_per_m` .., `hmin_m`, `pmax_pa`,
//! `friction_power_w`, `flow_in_m3_per_s`, `eccentricity_m`): the coefficients at zero
//! frequency, or with `sweep.frequency-hz` per row at each excitation frequency
//! ([`Extra::rows`]; `freq_ratio` is then NaN, undefined without a running speed).
//! A speed axis through 0 has such rows at speed 0 beside the running ones (their
//! dimensional columns take these extras' values: `assemble::family_values`).
//! `K = k C / W`, `hmin`, `pmax`, eccentricity and attitude keep their
//! definitions. Lund's stability at rest: no threshold (`wfr = 0`, `mcrit = inf`) where the
//! physical coefficients have none; otherwise the whirl frequency ratio is infinite and the
//! row fails.
//!
//! Columns of every multirecess table (CSV): per recess `recess_pressure_<k>_pa` and
//! `recess_flow_<k>_m3_per_s` (restrictor flow into recess k, numbered from the first
//! recess in the direction of rotation), `supply_flow_m3_per_s`, `pumping_power_w` =
//! `P_s Q`; HDF5 only: `cavitated_fraction`. `flow_in` is the supply flow, `flow_side = 1`
//! (the bearing ends are the only exits of the film; with Swift-Stieber cavitation the flow
//! across the rupture boundary is not conserved, so that 1 is a definition there).

mod active;

use super::{Extra, Family, FilmDomains, PointRow, PointSolver, PointSpec, SolveContext, Target};
use crate::assemble::dimensional::Scales;
use crate::config::operating::rad_s;
use crate::config::CavitationModel;
use crate::table::Axis;
use crate::whirl::whirl_fixed_point;
use bearing_geometry::multirecess::{
    MultirecessBearing, MultirecessModel, MultirecessSolution, Operating as MrOperating,
};
use bearing_geometry::stability::{lund_stability, Stability};
use bearing_geometry::{Dimensionless, GeometryError, NewtonOptions};
use std::f64::consts::PI;

/// Root attribute of a table with the supply off (a supply pressure of 0).
const SUPPLY_OFF: &str = "rows with supply_pressure 0 (or operating.supply-pressure-pa = 0): the supply off, the supply line at ambient pressure and the restrictors in place. A recess the converging film pressurizes returns oil to the line through its restrictor: recess_flow_<k>_m3_per_s < 0; a recess the film would draw below ambient sits at ambient (the cavitation pressure) to the deep-film model's resolution (about 3e-4 mu Omega (R/C)^2 for a 60 deg recess) and its restrictor flow is that pressure's back flow (Swift-Stieber conserves no flow at ambient pressure: the lands draw from such a recess as from a groove at ambient). supply_flow_m3_per_s and flow_in are the net flow from the supply (<= 0: returned), pumping_power_w = 0";

/// Root attribute of a mass-conserving multirecess table (what its rows hold).
const MASS_CONSERVING: &str = "jfo: the land film is mass-conserving (Jakobsson-Floberg-Olsson / Elrod-Adams), the recesses its ports (their restrictor flows enter the recess footprints; a cavity carries its oil into the next recess). The coefficients of a multirecess row are not the harmonic ones of the root attribute cavitation: they compose the JFO film's quasi-static responses (displacement, and velocity with the film fraction frozen: the cavity's storage is left out) with the recess balances and the recess compressibility at the row's frequency, K = Re Z, B = Im Z / (w / Omega), as for Reynolds rows; at rest the film is hydrostatic (no cavity) and the rows equal the Reynolds ones to round-off. HDF5 only, per land k (from recess k to the next recess in the direction of rotation): cavity_start_deg_k, cavity_end_deg_k on the row nearest the mid-plane (first cavitated node, first full node after it or the next recess's edge; both that edge without a cavity; node angles); no film_fraction_out: a recess over part of the length is no groove (the axial lands beside it join the lands), so a land has no trailing edge whose outflow a thermal model would mix";

/// The groups of a row at rest (root attribute `at_rest`).
const REST_GROUPS: &str = "sommerfeld, the damping columns B = b C Omega / W and friction are 0 by their definitions; flow_in = Q / (R C N L) is undefined (written NaN; the supply flow is flow_in_m3_per_s); K = k C / W, hmin, pmax, eccentricity and attitude keep their definitions";

/// The coefficients of rows at rest over `sweep.frequency-hz` (root attribute `at_rest`).
const REST_FREQUENCIES: &str = "the coefficients at each row's excitation frequency frequency_hz (recess compressibility makes them depend on it; kxx .. kyy = k C / W of that frequency); freq_ratio = excitation / running speed is undefined (written NaN); wfr and mcrit are Lund's stability of the zero-frequency coefficients";

/// Attitude step (rad) at which the search for the attitude of a prescribed eccentricity
/// stops.
const ATTITUDE_TOL: f64 = 1e-10;

/// A validated multirecess bearing.
#[derive(Debug, Clone)]
pub struct Multirecess {
    /// As solved (mirrored for `rotation = "y-to-x"`).
    pub bearing: MultirecessBearing,
    /// The physical bearing at the first speed and the design supply pressure.
    pub operating: MrOperating,
    /// The config's `[operating]` (the table's groups).
    pub table_operating: crate::config::Operating,
    /// The supply-pressure axis (Pa; empty: the one pressure of `[operating]`).
    pub supply_pressure_pa: Vec<f64>,
    /// The supply pressure designed restrictors are sized at (and the table's one pressure
    /// without an axis).
    pub design_supply_pa: f64,
    /// Journal at rest (`operating.speed-rpm = 0`).
    pub at_rest: bool,
    /// A speed axis (`sweep.speed-rpm`) through 0: rows at rest beside running ones.
    pub speeds_include_rest: bool,
    /// The excitation frequencies (Hz, `sweep.frequency-hz`) of the rows at rest (empty:
    /// one row per point, at zero frequency).
    pub rest_frequency_hz: Vec<f64>,
    /// Solved as the mirror image (`rotation = "y-to-x"`).
    pub mirrored: bool,
    /// Active pockets (`[active]`): servo valves on opposed recess pairs.
    pub pockets: Option<crate::config::active_recess::RecessPockets>,
    /// `solver.cavitation = "jfo"`: the mass-conserving land film (root attribute
    /// `multirecess_cavitation`; the solver follows `SolveContext::cavitation_model`).
    pub mass_conserving: bool,
    pub description: String,
}

impl Multirecess {
    /// The family as a multirecess bearing, if it is one.
    pub fn of(family: &dyn Family) -> Option<&Multirecess> {
        family.as_any().downcast_ref::<Multirecess>()
    }

    fn supplies(&self) -> Vec<f64> {
        if self.supply_pressure_pa.is_empty() {
            vec![self.design_supply_pa]
        } else {
            self.supply_pressure_pa.clone()
        }
    }
}

impl Family for Multirecess {
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }

    fn description(&self) -> &str {
        &self.description
    }

    fn length_to_diameter(&self) -> f64 {
        self.operating.length_m / self.operating.diameter_m
    }

    fn speed_bound(&self) -> bool {
        true
    }

    fn operating_keys(&self) -> Vec<&'static str> {
        vec![
            "operating.supply-pressure-pa",
            "operating.density-kg-m3",
            "operating.bulk-modulus-pa",
        ]
    }

    fn runs_at_rest(&self) -> bool {
        true
    }

    fn mass_conserving(&self) -> Result<(), String> {
        if self.pockets.is_some() {
            return Err(
                "is implemented for passive multirecess bearings, not yet with active \
                        pockets ([active]); use \"reynolds\""
                    .into(),
            );
        }
        if self.supplies().contains(&0.0) {
            return Err(
                "is not available with the supply off (a supply pressure of 0): not \
                        validated there; use \"reynolds\""
                    .into(),
            );
        }
        Ok(())
    }

    fn equilibrium_axes(&self) -> Vec<Axis> {
        if self.supply_pressure_pa.is_empty() {
            return Vec::new();
        }
        vec![Axis {
            name: "supply_pressure".into(),
            unit: "Pa".into(),
            description: "supply pressure P_s upstream of the restrictors (gauge)".into(),
            values: self.supply_pressure_pa.clone(),
        }]
    }

    fn attributes(&self) -> Vec<(String, String)> {
        let mut a = vec![(
            "design_supply_pressure_pa".to_string(),
            format!("{}", self.design_supply_pa),
        )];
        if let Some(p) = &self.pockets {
            a.push(("active_pockets".to_string(), active::attribute(p)));
        }
        if self.mass_conserving {
            a.push(("multirecess_cavitation".into(), MASS_CONSERVING.into()));
        }
        if self.supplies().contains(&0.0) {
            a.push(("supply_off".into(), SUPPLY_OFF.into()));
        }
        if self.at_rest {
            let coefficients = if self.rest_frequency_hz.is_empty() {
                "the zero-frequency coefficients"
            } else {
                REST_FREQUENCIES
            };
            a.push((
                "at_rest".into(),
                format!("journal at rest (speed-rpm = 0): {REST_GROUPS}; the physical columns (load_n, kxx_n_per_m .., cxx_n_s_per_m ..) hold {coefficients}"),
            ));
        }
        if self.speeds_include_rest {
            let coefficients = if self.rest_frequency_hz.is_empty() {
                "the zero-frequency coefficients (every freq_ratio of such a row is an excitation at 0 Hz)"
            } else {
                REST_FREQUENCIES
            };
            a.push((
                "at_rest".into(),
                format!("rows with speed_rpm = 0: the journal at rest (hydrostatic), the other rows hybrid. In those rows {REST_GROUPS}; the physical columns (kxx_n_per_m .., cxx_n_s_per_m .., hmin_m, pmax_pa, friction_power_w, flow_in_m3_per_s, eccentricity_m) hold the bearing's values, with {coefficients}"),
            ));
        }
        a
    }

    fn film_domains(&self, n_speeds: usize) -> FilmDomains {
        // One periodic film per model: the base model and one per (speed, supply).
        FilmDomains {
            per_model: 1,
            models: 1 + n_speeds.max(1) * self.supplies().len(),
        }
    }

    fn solver<'a>(
        &'a self,
        ctx: SolveContext<'a>,
    ) -> Result<Box<dyn PointSolver + 'a>, GeometryError> {
        let base = match ctx.cavitation_model {
            CavitationModel::Jfo => {
                MultirecessModel::new_mass_conserving(&self.bearing, &self.operating, ctx.grid)?
            }
            CavitationModel::Pressure(c) => {
                MultirecessModel::new(&self.bearing, &self.operating, ctx.grid, c)?
            }
        };
        let speeds: Vec<f64> = if ctx.speeds_rad_s.is_empty() {
            vec![self.operating.speed_rad_s]
        } else {
            ctx.speeds_rad_s.to_vec()
        };
        let mut models = Vec::new();
        for &w in &speeds {
            let mut per_supply = Vec::new();
            for &ps in &self.supplies() {
                let op = MrOperating {
                    speed_rad_s: w,
                    feed: crate::config::multirecess::feed(ps),
                    ..self.operating
                };
                per_supply.push((ps, base.at_operating(&op)?));
            }
            models.push(per_supply);
        }
        Ok(Box::new(MultirecessSolver {
            family: self,
            speeds,
            models,
            ctx,
        }))
    }
}

struct MultirecessSolver<'a> {
    family: &'a Multirecess,
    speeds: Vec<f64>,
    /// Per speed, per supply pressure: (P_s, model).
    models: Vec<Vec<(f64, MultirecessModel)>>,
    ctx: SolveContext<'a>,
}

impl PointSolver for MultirecessSolver<'_> {
    fn solve(&self, point: &PointSpec) -> Result<(PointRow, usize), GeometryError> {
        let omega = point.speed_rad_s.unwrap_or(self.speeds[0]);
        let k = self.speeds.iter().position(|&w| w == omega).unwrap_or(0);
        let (ps, model) = &self.models[k][point.family_index];
        let sol = match point.target {
            // At rest a speed x load point has no Sommerfeld number: its load is the axis's.
            Target::Sommerfeld(_) if omega == 0.0 && point.load_n.is_some() => {
                equilibrium(model, point.load_n.unwrap_or(f64::NAN), self.ctx.newton)?
            }
            Target::Sommerfeld(s) => {
                let load = self.family.table_operating.load_n(rpm(omega), s);
                equilibrium(model, load, self.ctx.newton)?
            }
            Target::Eccentricity(e) => along_load(model, e, self.ctx.newton)?,
        };
        if *ps > 0.0 {
            recesses_pressurized(&sol, *ps, model.is_mass_conserving())?;
        }
        let mut row = if omega > 0.0 {
            let mut row = running_row(self.family, model, &sol, &point.frequency_ratio)?;
            if let Some(p) = &self.family.pockets {
                let sc = scales(model, load_of(&sol)?);
                let freqs = &point.frequency_ratio;
                active::active_rows(model, &sol, &sc, p, self.ctx.gains, freqs, &mut row)?;
            }
            row
        } else {
            rest_row(self.family, model, &sol, point.frequency_ratio.len())?
        };
        row.extras.extend(recess_extras(self.family, &sol, *ps));
        if model.is_mass_conserving() && omega > 0.0 {
            row.extras.extend(cavity_extras(self.family, model, &sol)?);
        }
        Ok((row, sol.factorizations + sol.coarse_factorizations))
    }
}

/// The journal at eccentricity `e` with the film force along -x (the load along +x): a
/// safeguarded Newton iteration on the attitude for `F_y = 0`.
///
/// The Newton slope `dF_y/dtheta` comes from the static stiffness (recesses re-balanced),
/// which holds the rupture boundary fixed (Lund). Where the boundary moves fast with the
/// attitude (eps >= 0.9 with the load between recesses) that slope can have the wrong sign:
/// observed at eps 0.94, the iteration then cycled through three attitudes and failed. So
/// the slope is checked against the secant of the last two iterates (the secant is used
/// where their signs differ), and once two iterates bracket the root every step stays
/// inside the bracket (bisection otherwise): the iteration cannot cycle.
fn along_load(
    model: &MultirecessModel,
    e: f64,
    newton: &NewtonOptions,
) -> Result<MultirecessSolution, GeometryError> {
    let c = model.operating().clearance_m;
    let mut th = 0.0f64;
    let mut s = at_eccentricity(model, e, th)?;
    // The last iterate and the bracket (attitudes of opposite F_y), with their F_y.
    let mut prev: Option<(f64, f64)> = None;
    let mut bracket: Option<((f64, f64), (f64, f64))> = None;
    for _ in 0..newton.max_iterations {
        let f = s.force_n;
        if f[1].abs() <= newton.tolerance * f[0].hypot(f[1]) {
            if f[0] < 0.0 {
                return Ok(s);
            }
            break;
        }
        if let Some((tp, fp)) = prev {
            if fp.signum() != f[1].signum() {
                bracket = Some(((tp, fp), (th, f[1])));
            } else if let Some((a, b)) = bracket {
                // Replace the end of the bracket on the same side as this iterate.
                bracket = Some(if a.1.signum() == f[1].signum() {
                    ((th, f[1]), b)
                } else {
                    (a, (th, f[1]))
                });
            }
        }
        let k = model.coefficients(&s, 0.0)?.stiffness_n_per_m;
        // dF_y/dtheta = -(k_yx dx/dtheta + k_yy dy/dtheta) C, (x, y) = e (cos, sin).
        let mut slope = -(k[1][0] * (-e * th.sin()) + k[1][1] * (e * th.cos())) * c;
        if let Some((tp, fp)) = prev {
            let secant = (f[1] - fp) / (th - tp);
            if secant.is_finite() && secant != 0.0 && secant.signum() != slope.signum() {
                slope = secant;
            }
        }
        let mut step = (-f[1] / slope).clamp(-0.5, 0.5);
        if let Some(((a, _), (b, _))) = bracket {
            let (lo, hi) = (a.min(b), a.max(b));
            let next = th + step;
            if !(next > lo && next < hi && step.is_finite()) {
                step = 0.5 * (lo + hi) - th;
            }
        }
        if !step.is_finite() {
            break;
        }
        prev = Some((th, f[1]));
        th += step;
        s = at_position_near(model, e * th.cos(), e * th.sin(), &s)?;
        // The force of a nearly centred journal is a small difference of large recess
        // forces: its direction is known to the closure's round-off only. An attitude
        // settled to ATTITUDE_TOL rad is the answer.
        if step.abs() < ATTITUDE_TOL && s.force_n[0] < 0.0 {
            return Ok(s);
        }
    }
    Err(GeometryError::NotConverged {
        target: format!("eccentricity {e} with the load along x"),
        residual: s.force_n[1].abs() / s.force_n[0].hypot(s.force_n[1]),
        iterations: newton.max_iterations,
    })
}

/// The load equilibrium of the model's cavitation model.
fn equilibrium(
    model: &MultirecessModel,
    load_n: f64,
    newton: &NewtonOptions,
) -> Result<MultirecessSolution, GeometryError> {
    if model.is_mass_conserving() {
        model.mass_conserving_equilibrium(load_n, newton)
    } else {
        model.equilibrium(load_n, newton)
    }
}

fn at_eccentricity(
    model: &MultirecessModel,
    e: f64,
    th: f64,
) -> Result<MultirecessSolution, GeometryError> {
    if model.is_mass_conserving() {
        model.mass_conserving_at_eccentricity(e, th)
    } else {
        model.at_eccentricity(e, th)
    }
}

fn at_position_near(
    model: &MultirecessModel,
    x: f64,
    y: f64,
    near: &MultirecessSolution,
) -> Result<MultirecessSolution, GeometryError> {
    if model.is_mass_conserving() {
        model.mass_conserving_at_position_near(x, y, near)
    } else {
        model.at_position_near(x, y, near)
    }
}

/// Per land (config numbering: land k from recess k to the next recess in the direction of
/// rotation), the JFO cavity's start and end angles on the row nearest the mid-plane (HDF5
/// only; root attribute `multirecess_cavitation`). Under `rotation = "y-to-x"` the solve's
/// land `(n - k) mod n` (the mirror image), its angles changing sign with the row.
fn cavity_extras(
    family: &Multirecess,
    model: &MultirecessModel,
    sol: &MultirecessSolution,
) -> Result<Vec<Extra>, GeometryError> {
    let film = model.mass_conserving_film(sol)?;
    let n = film.cavities_deg.len();
    let solved = |k: usize| if family.mirrored { (n - k) % n } else { k };
    let mut out = Vec::new();
    for k in 0..n {
        let [a, b] = film.cavities_deg[solved(k)];
        let l = k + 1;
        out.push(
            Extra::new(
                format!("cavity_start_deg_{l}"),
                "deg",
                format!("JFO: angle of the first cavitated node of land {l} (from recess {l} to the next) on the row nearest the mid-plane (the next recess's edge without a cavity there)"),
                a,
            )
            .odd_if(true),
        );
        out.push(
            Extra::new(
                format!("cavity_end_deg_{l}"),
                "deg",
                format!("JFO: angle of the first full-film node after the cavity of land {l} on the row nearest the mid-plane (reformation), or of the next recess's edge"),
                b,
            )
            .odd_if(true),
        );
    }
    Ok(out)
}

/// Smallest recess pressure, relative to the supply, of a point whose flows are reported.
const MIN_RECESS_RATIO: f64 = 1e-6;

/// Refuse a point with a recess at ambient pressure: its edge cavitates and Swift-Stieber
/// does not conserve the deep film's Couette flow there, so the recess flows are not
/// physical (docs/multirecess.md, Limits). With a mass-conserving film the recess is then
/// partly filled, and its film fraction follows from the deep film's Couette transport
/// (`DEEP_FILM` C, not the recess depth): not physical either.
fn recesses_pressurized(
    sol: &MultirecessSolution,
    ps: f64,
    mass_conserving: bool,
) -> Result<(), GeometryError> {
    let why = if mass_conserving {
        "the recess cavitates and the model's deep film (not the recess depth) sets its film fraction"
    } else {
        "its flow is not conserved under Swift-Stieber cavitation"
    };
    match sol
        .recess_pressures_pa
        .iter()
        .position(|&p| !(p > MIN_RECESS_RATIO * ps))
    {
        Some(k) => Err(GeometryError::Invalid(format!(
            "recess {} at ambient pressure ({:.3e} Pa): {why}",
            k + 1,
            sol.recess_pressures_pa[k]
        ))),
        None => Ok(()),
    }
}

/// The load the film carries (N, along +x), refused where it does not carry one.
fn load_of(sol: &MultirecessSolution) -> Result<f64, GeometryError> {
    let w = -sol.force_n[0];
    if !(w > 0.0) || !w.is_finite() {
        return Err(GeometryError::Invalid(format!(
            "the film force {:.4e} N along x carries no load along +x",
            sol.force_n[0]
        )));
    }
    Ok(w)
}

fn scales(model: &MultirecessModel, load_n: f64) -> Scales {
    let op = model.operating();
    Scales {
        load_n,
        clearance_m: op.clearance_m,
        radius_m: op.radius_m(),
        length_m: op.length_m,
        speed_rad_s: op.speed_rad_s,
    }
}

/// The statics in the table's groups (the inverses of [`crate::assemble::dimensional`]'s
/// scales), coefficients and stability left to the caller.
fn statics(family: &Multirecess, sol: &MultirecessSolution, sc: &Scales) -> Dimensionless {
    let omega = sc.speed_rad_s;
    let area = sc.length_m * 2.0 * sc.radius_m;
    let q = sol.supply_flow_m3_per_s();
    Dimensionless {
        sommerfeld: family.table_operating.sommerfeld(rpm(omega), sc.load_n),
        eccentricity: sol.eccentricity(),
        attitude_deg: sol.attitude().to_degrees(),
        hmin: sol.hmin_m / sc.clearance_m,
        pmax: sol.pmax_pa * area / sc.load_n,
        friction: sol.friction_n * sc.radius_m / (sc.clearance_m * sc.load_n),
        // Undefined at rest (Q / (R C N L) with N = 0): NaN, which the finite-row guard
        // lets through in a table at rest (`assemble::finite::UNDEFINED_AT_REST`).
        flow_in: if omega > 0.0 {
            q * 2.0 * PI / (sc.radius_m * sc.clearance_m * sc.length_m * omega)
        } else {
            f64::NAN
        },
        flow_side: 1.0,
        k: [[0.0; 2]; 2],
        c: [[0.0; 2]; 2],
        stability: Stability {
            wfr: f64::NAN,
            mcrit: f64::INFINITY,
        },
    }
}

/// The dimensionless coefficients at frequency ratio `f`.
fn dimensionless_at(
    model: &MultirecessModel,
    sol: &MultirecessSolution,
    sc: &Scales,
    f: f64,
) -> Result<super::Coefficients, GeometryError> {
    let co = model.coefficients(sol, f * sc.speed_rad_s)?;
    Ok((
        co.stiffness_n_per_m.map(|r| r.map(|v| v / sc.stiffness())),
        co.damping_n_s_per_m.map(|r| r.map(|v| v / sc.damping())),
    ))
}

/// The row of a running journal: coefficients per frequency ratio, the synchronous ones
/// and Lund's stability at the whirl frequency that reproduces itself.
fn running_row(
    family: &Multirecess,
    model: &MultirecessModel,
    sol: &MultirecessSolution,
    freqs: &[f64],
) -> Result<PointRow, GeometryError> {
    let sc = scales(model, load_of(sol)?);
    let per_frequency = freqs
        .iter()
        .map(|&f| dimensionless_at(model, sol, &sc, f))
        .collect::<Result<Vec<_>, _>>()?;
    let (k, c) = dimensionless_at(model, sol, &sc, 1.0)?;
    let stability = whirl_fixed_point(lund_stability(&k, &c), &mut |f| {
        let (k, c) = dimensionless_at(model, sol, &sc, f)?;
        Ok(lund_stability(&k, &c))
    })?;
    let mut d = statics(family, sol, &sc);
    (d.k, d.c, d.stability) = (k, c, stability);
    let mut row = PointRow::statics_only(d);
    row.per_frequency = per_frequency;
    Ok(row)
}

/// The row of a journal at rest (see the module doc): the coefficients at zero frequency,
/// or per row at the excitation frequencies `rest_frequency_hz` (`rows` of them).
fn rest_row(
    family: &Multirecess,
    model: &MultirecessModel,
    sol: &MultirecessSolution,
    rows: usize,
) -> Result<PointRow, GeometryError> {
    let w = load_of(sol)?;
    let sc = scales(model, w);
    let co = model.coefficients(sol, 0.0)?;
    let (kp, bp) = (co.stiffness_n_per_m, co.damping_n_s_per_m);
    // Per row: the coefficients at each excitation frequency (none: zero frequency only).
    let per_hz = if family.rest_frequency_hz.is_empty() {
        Vec::new()
    } else {
        if family.rest_frequency_hz.len() != rows {
            return Err(GeometryError::Invalid(format!(
                "{rows} rows at rest for {} excitation frequencies",
                family.rest_frequency_hz.len()
            )));
        }
        family
            .rest_frequency_hz
            .iter()
            .map(|&f| model.coefficients(sol, 2.0 * PI * f))
            .collect::<Result<Vec<_>, _>>()?
    };
    let physical = lund_stability(&kp, &bp);
    let mut d = statics(family, sol, &sc);
    d.k = kp.map(|r| r.map(|v| v / sc.stiffness()));
    d.stability = if physical.mcrit == f64::INFINITY {
        physical
    } else {
        Stability {
            wfr: f64::INFINITY,
            mcrit: 0.0,
        }
    };
    let mut row = PointRow::statics_only(d);
    row.per_frequency = per_hz
        .iter()
        .map(|co| {
            let k = co.stiffness_n_per_m.map(|r| r.map(|v| v / sc.stiffness()));
            (k, [[0.0; 2]; 2])
        })
        .collect();
    let c = sc.clearance_m;
    let values = [
        ("load_n", "N", "static load W of the point (along x)", w),
        (
            "eccentricity_m",
            "m",
            "journal eccentricity e",
            sol.eccentricity() * c,
        ),
        ("hmin_m", "m", "minimum film thickness h_min", sol.hmin_m),
        (
            "pmax_pa",
            "Pa",
            "peak film pressure p_max (gauge)",
            sol.pmax_pa,
        ),
        ("friction_power_w", "W", "friction power (0 at rest)", 0.0),
        (
            "flow_in_m3_per_s",
            "m^3/s",
            "flow entering the film Q (the supply flow)",
            sol.supply_flow_m3_per_s(),
        ),
    ];
    for (name, unit, desc, v) in values {
        // CSV columns where a running table has its dimensional columns (the table builder
        // places every quantity of these names there).
        row.extras
            .push(Extra::new(name.into(), unit, desc.into(), v));
    }
    for &(name, desc, i, j, damping) in crate::assemble::dimensional::COEFFICIENTS {
        let unit = if damping { "N s/m" } else { "N/m" };
        let pick = |co: &bearing_geometry::multirecess::Coefficients| {
            if damping {
                co.damping_n_s_per_m[i][j]
            } else {
                co.stiffness_n_per_m[i][j]
            }
        };
        let e = if per_hz.is_empty() {
            let v = if damping { bp[i][j] } else { kp[i][j] };
            Extra::new(name.into(), unit, format!("{desc} at zero frequency"), v)
        } else {
            let desc = format!("{desc} at the row's excitation frequency");
            Extra::rows(name.into(), unit, desc, per_hz.iter().map(pick).collect())
        };
        row.extras.push(e.odd_if(i != j));
    }
    Ok(row)
}

/// Per recess pressure and flow (in the config's numbering), supply flow, pumping power and
/// the cavitated fraction.
fn recess_extras(family: &Multirecess, sol: &MultirecessSolution, ps: f64) -> Vec<Extra> {
    let n = sol.recess_pressures_pa.len();
    // The mirror image of recess k (config numbering) is recess (n - k) % n of the solve.
    let solved = |k: usize| if family.mirrored { (n - k) % n } else { k };
    let mut out = Vec::new();
    for k in 0..n {
        out.push(
            Extra::new(
                format!("recess_pressure_{}_pa", k + 1),
                "Pa",
                format!("pressure of recess {} (gauge)", k + 1),
                sol.recess_pressures_pa[solved(k)],
            )
            .in_csv(),
        );
    }
    for k in 0..n {
        out.push(
            Extra::new(
                format!("recess_flow_{}_m3_per_s", k + 1),
                "m^3/s",
                format!("flow through the restrictor into recess {}", k + 1),
                sol.restrictor_flows_m3_per_s[solved(k)],
            )
            .in_csv(),
        );
    }
    let q = sol.supply_flow_m3_per_s();
    out.push(
        Extra::new(
            "supply_flow_m3_per_s".into(),
            "m^3/s",
            "total flow from the supply (sum of the restrictor flows)".into(),
            q,
        )
        .in_csv(),
    );
    out.push(
        Extra::new(
            "pumping_power_w".into(),
            "W",
            "pumping power P_s Q".into(),
            // 0 with the supply off (not the -0 of 0 times a returned flow).
            if ps > 0.0 { ps * q } else { 0.0 },
        )
        .in_csv(),
    );
    out.push(Extra::new(
        "cavitated_fraction".into(),
        "1",
        "fraction of the film area at zero pressure (cavitated)".into(),
        sol.cavitated_fraction,
    ));
    out
}

/// rpm of a speed in rad/s (the inverse of [`rad_s`]).
fn rpm(w: f64) -> f64 {
    w / rad_s(1.0)
}
