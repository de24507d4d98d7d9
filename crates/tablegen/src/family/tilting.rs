//! The tilting-pad journal bearing family: rigid, flexible or chamber pivots, pad inertia,
//! coefficients reduced over the pad coordinates at each excitation frequency; with
//! `[active]`, the actuation of [`crate::actuation`] on its pads. Grooved and lobed bearings
//! with `[active]` come here too, their lands as locked pads (the actuation acts on pads).
//!
//! With `solver.cavitation = "jfo"` (passive bearings only) the pads' films are
//! mass-conserving with flooded leading edges ([`TiltingPadModel::new_mass_conserving`],
//! docs/jfo-tilting-pad.md): each row holds the reduction of the harmonic film impedance at
//! its excitation frequency (the cavity's storage included), and the point's HDF5 values add
//! each pad's cavity and outflow ([`jfo_extras`]).

use super::{Extra, Family, FilmDomains, PointRow, PointSolver, PointSpec, SolveContext, Target};
use crate::config::CavitationModel;
use crate::table::Axis;
use crate::whirl::whirl_fixed_point;
use bearing_geometry::groups;
use bearing_geometry::stability::{lund_stability, Stability};
use bearing_geometry::tilting_pad::jfo::couette_out;
use bearing_geometry::tilting_pad::jfo_injected::PadFilm;
use bearing_geometry::{
    Dimensionless, GeometryError, Pivot, Reduced, TiltingPadBearing, TiltingPadModel,
    TiltingPadSolution,
};

/// The mirror image y -> -y of a bearing's pads (each pad keeps its number): a pad from `a`
/// to `b` with its pivot at `p` becomes one from `-b` to `-a` with its pivot at `-p`.
pub fn mirror(b: &mut TiltingPadBearing) {
    for pad in &mut b.pads {
        (pad.start, pad.end) = (-pad.end, -pad.start);
        pad.pivot_angle = -pad.pivot_angle;
    }
}

/// A validated tilting-pad bearing with its own equilibrium axes.
#[derive(Debug, Clone)]
pub struct TiltingPad {
    pub bearing: TiltingPadBearing,
    /// Static chamber pressures (Pa), an axis (empty: the pressure of the pivot table).
    pub chamber_pressure_pa: Vec<f64>,
    /// Which pads' chambers the chamber-pressure axis pressurizes.
    pub pressurized: Vec<bool>,
    /// Supply pressures of the valves (Pa), an axis (empty: no axis).
    pub supply_pressure_pa: Vec<f64>,
    pub description: String,
}

impl TiltingPad {
    /// The family as a tilting-pad bearing, if it is one.
    pub fn of(family: &dyn Family) -> Option<&TiltingPad> {
        family.as_any().downcast_ref::<TiltingPad>()
    }

    /// One bearing per chamber pressure (the pressure is part of the bearing).
    fn chamber_variants(&self) -> Vec<TiltingPadBearing> {
        if self.chamber_pressure_pa.is_empty() {
            return vec![self.bearing.clone()];
        }
        self.chamber_pressure_pa
            .iter()
            .map(|&pc| {
                let mut b = self.bearing.clone();
                for (pad, &on) in b.pads.iter_mut().zip(&self.pressurized) {
                    if let Pivot::Chamber { pressure_pa, .. } = &mut pad.pivot {
                        *pressure_pa = if on { pc } else { 0.0 };
                    }
                }
                b
            })
            .collect()
    }

    /// The models of one running speed: per chamber pressure, per supply pressure (sharing
    /// the grids), in the order of the family's axes.
    fn models_at(
        &self,
        ctx: &SolveContext,
        speed_rad_s: Option<f64>,
    ) -> Result<Vec<TiltingPadModel>, GeometryError> {
        let mut models = Vec::new();
        for mut b in self.chamber_variants() {
            if let (Some(ph), Some(w)) = (&mut b.physical, speed_rad_s) {
                ph.speed_rad_s = w;
            }
            let m = match ctx.cavitation_model {
                CavitationModel::Jfo => TiltingPadModel::new_mass_conserving(&b, ctx.grid)?,
                CavitationModel::Pressure(c) => TiltingPadModel::new(&b, ctx.grid, c)?,
            };
            if self.supply_pressure_pa.is_empty() {
                models.push(m);
            } else {
                for &ps in &self.supply_pressure_pa {
                    models.push(m.with_supply_pressure(ps)?);
                }
            }
        }
        Ok(models)
    }
}

impl Family for TiltingPad {
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }

    fn description(&self) -> &str {
        &self.description
    }

    fn length_to_diameter(&self) -> f64 {
        self.bearing.length_to_diameter
    }

    fn speed_bound(&self) -> bool {
        self.bearing.active.is_some()
            || self
                .bearing
                .pads
                .iter()
                .any(|p| p.moves_radially() || p.mass_kg > 0.0 || p.inertia_kg_m2 > 0.0)
    }

    fn unknowns(&self) -> Vec<String> {
        self.bearing.dof_names()
    }

    fn active(&self) -> Option<&bearing_geometry::ActiveLubrication> {
        self.bearing.active.as_ref()
    }

    fn mass_conserving(&self) -> Result<(), String> {
        // Active lubrication: orifices fed by servo valves (injected JFO pads) and hydraulic
        // chambers (JFO pads, the chambers' ports as for Swift-Stieber); docs/
        // jfo-tilting-pad.md, "Active lubrication". The lands of a grooved or lobed bearing
        // with [active] (locked pads) are not validated with JFO.
        if self.bearing.active.is_some() && self.bearing.lock_tilt {
            return Err("is not validated yet for the lands of a grooved or lobed bearing with [active] (locked pads); use \"reynolds\"".into());
        }
        Ok(())
    }

    fn model_extras(&self, model: CavitationModel) -> Vec<Extra> {
        if model != CavitationModel::Jfo {
            return Vec::new();
        }
        (1..=self.bearing.pads.len())
            .flat_map(|n| pad_jfo_extras(n, [f64::NAN; 4]))
            .collect()
    }

    fn equilibrium_axes(&self) -> Vec<Axis> {
        let mut axes = Vec::new();
        if !self.chamber_pressure_pa.is_empty() {
            axes.push(Axis {
                name: "chamber_pressure".into(),
                unit: "Pa".into(),
                description: "static pressure of the hydraulic chambers under the pads (gauge)"
                    .into(),
                values: self.chamber_pressure_pa.clone(),
            });
        }
        if !self.supply_pressure_pa.is_empty() {
            axes.push(Axis {
                name: "supply_pressure".into(),
                unit: "Pa".into(),
                description: "supply pressure of the servo valves (gauge); the static injection comes from the leakage of the centred under-lapped spools".into(),
                values: self.supply_pressure_pa.clone(),
            });
        }
        axes
    }

    fn attributes(&self) -> Vec<(String, String)> {
        let mut attributes = crate::actuation::attributes(&self.bearing);
        attributes.push((
            "full_matrix_coordinates".to_string(),
            format!(
                "{} (journal x, y in C; pad tilt as (R_p + t) delta / C; radial pivot displacement in C, outwards); k_full, c_full, m_full hold (film + pivot) stiffness, damping and pad inertia, divided by W/C, W/(C Omega), W/(C Omega^2); the reduced coefficients are Z_jj - Z_jp (Z_pp - w^2 M_p)^-1 Z_pj",
                self.bearing.dof_names().join(",")
            ),
        ));
        attributes
    }

    fn film_domains(&self, n_speeds: usize) -> FilmDomains {
        // One model per speed of a speed-bound bearing and per chamber pressure; the
        // supply pressures share their grids (`models_at`).
        let speeds = if self.speed_bound() {
            n_speeds.max(1)
        } else {
            1
        };
        FilmDomains {
            per_model: self.bearing.pads.len(),
            models: speeds * self.chamber_pressure_pa.len().max(1),
        }
    }

    fn solver<'a>(
        &'a self,
        ctx: SolveContext<'a>,
    ) -> Result<Box<dyn PointSolver + 'a>, GeometryError> {
        // Speed-bound bearings get their models per running speed of the table; the others
        // one set (their dimensionless solution depends on S only).
        let speeds: Vec<Option<f64>> = match (self.speed_bound(), ctx.speeds_rad_s) {
            (true, list) if !list.is_empty() => list.iter().copied().map(Some).collect(),
            _ => vec![None],
        };
        let mut models = Vec::new();
        for &w in &speeds {
            models.push(self.models_at(&ctx, w)?);
        }
        Ok(Box::new(TiltingSolver {
            speeds,
            models,
            ctx,
        }))
    }
}

struct TiltingSolver<'a> {
    speeds: Vec<Option<f64>>,
    /// Per speed, per family index.
    models: Vec<Vec<TiltingPadModel>>,
    ctx: SolveContext<'a>,
}

impl PointSolver for TiltingSolver<'_> {
    fn solve(&self, point: &PointSpec) -> Result<(PointRow, usize), GeometryError> {
        let at_speed = match self.speeds.iter().position(|&w| w == point.speed_rad_s) {
            Some(k) => &self.models[k],
            None => &self.models[0],
        };
        let model = &at_speed[point.family_index];
        let newton = self.ctx.newton;
        let sol = match point.target {
            Target::Eccentricity(e) => model.at_eccentricity(e, newton)?,
            Target::Sommerfeld(s) => model.at_sommerfeld(s, newton)?,
        };
        if model.is_mass_conserving() && sol.ports.is_some() {
            // Active lubrication with JFO pads: quasi-static film matrices (the injected
            // films have no harmonic linearization with the cavity's storage), the gains by
            // superposition as for Swift-Stieber, and each pad's cavity and outflow.
            let films = model.mass_conserving_pad_films(&sol)?;
            let f: usize = films.iter().map(|f| f.factorizations()).sum();
            let mut row = tilting_row(model, &sol, &point.frequency_ratio, &mut |f| {
                Ok(sol.reduced(f))
            })?;
            crate::actuation::active_rows(
                model,
                &sol,
                self.ctx.gains,
                &point.frequency_ratio,
                &mut row,
            )?;
            row.extras.extend(jfo_extras(model.bearing(), &films));
            return Ok((row, sol.factorizations + f));
        }
        if model.is_mass_conserving() {
            let (row, f) = jfo_row(model, &sol, &point.frequency_ratio)?;
            return Ok((row, sol.factorizations + f));
        }
        let mut row = tilting_row(model, &sol, &point.frequency_ratio, &mut |f| {
            Ok(sol.reduced(f))
        })?;
        if sol.ports.is_some() {
            crate::actuation::active_rows(
                model,
                &sol,
                self.ctx.gains,
                &point.frequency_ratio,
                &mut row,
            )?;
        }
        Ok((row, sol.factorizations))
    }
}

/// Whether a coordinate of the full matrices changes sign under the mirror y -> -y: y and
/// the pad tilts do, x and the radial pivot displacements do not.
fn odd(coordinate: &str) -> bool {
    coordinate == "y" || coordinate.starts_with("tilt")
}

/// The table row of a tilting-pad equilibrium: reduced coefficients per frequency (`reduced`
/// at each frequency ratio), the synchronous ones as the headline, Lund's stability at the
/// whirl frequency found by fixed-point iteration (PHYSICS.md), and the full matrices and pad
/// states for HDF5.
fn tilting_row(
    model: &TiltingPadModel,
    sol: &TiltingPadSolution,
    freqs: &[f64],
    reduced: &mut dyn FnMut(f64) -> Result<Reduced, GeometryError>,
) -> Result<PointRow, GeometryError> {
    let w = sol.load();
    let scale = |m: [[f64; 2]; 2]| m.map(|r| r.map(|v| v / w));
    let per_frequency = freqs
        .iter()
        .map(|&f| {
            let r = reduced(f)?;
            Ok((scale(r.k), scale(r.b)))
        })
        .collect::<Result<Vec<_>, GeometryError>>()?;
    let sync = reduced(1.0)?;
    let (k, c) = (scale(sync.k), scale(sync.b));
    // Whirl frequency ratio: the coefficients at w = wfr Omega, to a fixed point.
    let stability = whirl_fixed_point(lund_stability(&k, &c), &mut |f| {
        let r = reduced(f)?;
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
        extras.push(
            Extra::new(
                format!("tilt_{}", i + 1),
                "1",
                format!("tilt of pad {} as (R_p + t) delta / C", i + 1),
                *t,
            )
            .odd_if(true),
        );
    }
    // Which pads carry no pressure at this point (issue 11: an unloaded pad is a state, not
    // a failure); 1 or 0, per pad, in the HDF5 file. A pad keeps its number in the mirror.
    for i in 0..model.bearing().pads.len() {
        let unloaded = sol.unloaded.get(i).copied().unwrap_or(false);
        extras.push(Extra::new(
            format!("unloaded_{}", i + 1),
            "1",
            format!(
                "1 where pad {} carries no film pressure at this point (film diverging over \
                 the whole pad, or uniform: at the loaded/unloaded transition), else 0",
                i + 1
            ),
            if unloaded { 1.0 } else { 0.0 },
        ));
    }
    for (i, (p, r)) in model.bearing().pads.iter().zip(&sol.radial).enumerate() {
        if p.moves_radially() {
            extras.push(Extra::new(
                format!("radial_{}", i + 1),
                "1",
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
                extras.push(
                    Extra::new(
                        format!("{name}_{na}_{nb}"),
                        "1",
                        format!("{desc}: row {na}, column {nb}"),
                        m[(a, b)] / w,
                    )
                    .odd_if(odd(na) != odd(nb)),
                );
            }
        }
    }
    Ok(PointRow {
        statics,
        per_frequency,
        stability: Vec::new(),
        saturated: Vec::new(),
        extras,
    })
}

/// The table row of a mass-conserving equilibrium `sol`: [`tilting_row`] with the reduction
/// of the harmonic film impedance at each frequency ratio (positive: the plan refuses 0),
/// the synchronous one as the headline and at the whirl iterations, and each pad's cavity and
/// outflow ([`jfo_extras`]). Returns the factorizations beyond the equilibrium's: the pads'
/// JFO solves at the equilibrium and one complex LU per evaluation for each loaded pad whose
/// film re-forms inside it.
fn jfo_row(
    model: &TiltingPadModel,
    sol: &TiltingPadSolution,
    freqs: &[f64],
) -> Result<(PointRow, usize), GeometryError> {
    let films = model.mass_conserving_films(sol)?;
    let mut factorizations: usize = films
        .iter()
        .map(|f| f.iterations + f.cold_start_factorizations)
        .sum();
    // One complex LU per evaluation for each loaded pad whose film re-forms inside it (the
    // others' harmonic blocks are their quasi-static ones).
    let loaded = films
        .iter()
        .zip(&sol.unloaded)
        .filter(|(f, &u)| !u && f.factored_by_lu())
        .count();
    let mut row = tilting_row(model, sol, freqs, &mut |f| {
        factorizations += loaded;
        Ok(model.mass_conserving_harmonic(sol, &films, f)?.reduced(f))
    })?;
    let pads: Vec<PadFilm> = films
        .into_iter()
        .map(|f| PadFilm::Plain(Box::new(f)))
        .collect();
    row.extras.extend(jfo_extras(model.bearing(), &pads));
    Ok((row, factorizations))
}

/// The JFO-only values of pad `n` (numbered from 1): cavity start and end angles, trailing
/// outflow, film fraction carried out (see [`jfo_extras`]).
fn pad_jfo_extras(n: usize, v: [f64; 4]) -> [Extra; 4] {
    [
        Extra::new(
            format!("cavity_start_deg_{n}"),
            "deg",
            format!("JFO: angle of the first cavitated node of pad {n} on the row nearest the mid-plane (the trailing edge's angle without a cavity there)"),
            v[0],
        )
        .odd_if(true),
        Extra::new(
            format!("cavity_end_deg_{n}"),
            "deg",
            format!("JFO: angle of the first full-film node after the cavity of pad {n} on the row nearest the mid-plane (reformation), or of its trailing edge"),
            v[1],
        )
        .odd_if(true),
        Extra::new(
            format!("flow_out_{n}"),
            "1",
            format!(
                "JFO: flow leaving pad {n} through its trailing edge (liquid share), Q / (R C N L)"
            ),
            v[2],
        ),
        Extra::new(
            format!("film_fraction_out_{n}"),
            "1",
            format!("JFO: flow leaving pad {n} through its trailing edge over the Couette flow of a full film there (mean film fraction carried out)"),
            v[3],
        ),
    ]
}

/// Each pad's cavity on the mid-plane row and the oil it carries out (HDF5 only), pad `k`
/// numbered from 1 in the bearing's order, as for the lands of the journal family
/// (docs/jfo.md, "Tables"):
///
/// - `cavity_start_deg_k`, `cavity_end_deg_k`: the angle (deg, from x in the direction of
///   rotation, in the pad's own range, whose start lies in [0, 360)) of the first cavitated
///   node of the row nearest the mid-plane, and of the first full-film node after it (the
///   reformation), or the trailing edge where the cavity runs into it. Node angles, to one
///   cell. Without a cavity on that row both are the trailing edge's angle.
/// - `flow_out_k`: the flow leaving through the pad's trailing edge, liquid share only, in the
///   group of `flow_in` (Q / (R C N L)).
/// - `film_fraction_out_k`: that flow over the Couette flow of a full film through the same
///   edge: the mean film fraction carried out (the oil a thermal model mixes).
pub fn jfo_extras(bearing: &TiltingPadBearing, films: &[PadFilm]) -> Vec<Extra> {
    let mut extras = Vec::new();
    for (k, (s, pad)) in films.iter().zip(&bearing.pads).enumerate() {
        let grid = s.grid();
        let (nt, nz) = (grid.nt(), grid.nz());
        let z = grid.z();
        let mid = (0..nz)
            .min_by(|&a, &b| z[a].abs().total_cmp(&z[b].abs()))
            .unwrap_or(0);
        let cavitated = s.cavitated_nodes();
        let row: Vec<bool> = (0..nt).map(|i| cavitated[grid.idx(i, mid)]).collect();
        let first = row.iter().position(|&c| c).unwrap_or(nt - 1);
        let after = (first..nt).find(|&i| !row[i]).unwrap_or(nt - 1);
        let shift = 360.0 * (pad.start.to_degrees() / 360.0).floor();
        let deg = |i: usize| grid.theta()[i].to_degrees() - shift;
        let out = s.trailing_outflow();
        extras.extend(pad_jfo_extras(
            k + 1,
            [
                deg(first),
                deg(after),
                groups::inlet_flow_group(out),
                out / couette_out(grid, s.film(), false),
            ],
        ));
    }
    extras
}
