//! The fixed-geometry journal bearing family (plain 360-degree, axially grooved, partial
//! arc, multi-lobe): one Reynolds model over its lands.
//!
//! With a pressure-only cavitation condition (Gumbel, Swift-Stieber) the coefficients do not
//! depend on the excitation frequency: every row of a point holds the static row's. With
//! mass-conserving cavitation (JFO, docs/jfo.md) the cavity's storage makes them frequency
//! dependent: each row holds the harmonic coefficients at its excitation frequency
//! ([`Model::mass_conserving_harmonic`], `K = Re Z`, `B = Im Z / w`), the static row the
//! synchronous ones, and the point's HDF5 values add each land's cavity and outflow
//! ([`jfo_extras`]).

use super::{
    Coefficients, Extra, Family, FilmDomains, PointRow, PointSolver, PointSpec, SolveContext,
    Target,
};
use crate::config::CavitationModel;
use crate::whirl::whirl_fixed_point;
use bearing_geometry::groups::{coefficient_group, inlet_flow_group, side_flow_ratio};
use bearing_geometry::model::WarmStart;
use bearing_geometry::stability::{lund_stability, Stability};
use bearing_geometry::{GeometryError, JournalBearing, Layout, Model, PointSolution};
use reynolds_core::jfo::JfoSolution;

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

    fn mass_conserving(&self) -> Result<(), String> {
        if !matches!(self.bearing.layout, Layout::Lands(_)) {
            return Err("needs an oil supply, and an ungrooved 360-degree film has none: with ambient ends its only steady mass-conserving state is a dry film; give bearing.grooves or bearing.partial-arc, or use \"reynolds\"".into());
        }
        Ok(())
    }

    fn model_extras(&self, model: CavitationModel) -> Vec<Extra> {
        let lands = match (&self.bearing.layout, model) {
            (Layout::Lands(l), CavitationModel::Jfo) => l.len(),
            _ => return Vec::new(),
        };
        let mut extras: Vec<Extra> = (1..=lands)
            .flat_map(|n| jfo_land_extras(n, [f64::NAN; 6]))
            .collect();
        extras.push(mass_imbalance_extra(f64::NAN));
        extras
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
        let model = match ctx.cavitation_model {
            CavitationModel::Jfo => {
                let m = Model::new_mass_conserving(&self.bearing, ctx.grid)?;
                if ctx.supply_film_fraction == 1.0 {
                    m
                } else {
                    m.with_groove_film_fraction(ctx.supply_film_fraction)?
                }
            }
            CavitationModel::Pressure(c) => Model::new(&self.bearing, ctx.grid, c)?,
        };
        Ok(Box::new(JournalSolver { model, ctx }))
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
        if self.model.is_mass_conserving() {
            return jfo_row(&self.model, &sol, &point.frequency_ratio);
        }
        Ok((
            PointRow::statics_only(sol.dimensionless()),
            sol.factorizations,
        ))
    }
}

/// The table row of a mass-conserving equilibrium `sol`: the harmonic coefficients at each
/// of `freqs` (excitation / running speed, positive: the plan refuses 0), the synchronous ones
/// as the headline, Lund's stability at the whirl frequency (fixed-point iteration on the
/// frequency-dependent coefficients, as for tilting pads), and the lands' cavities and
/// outflows. The factorizations counted: the equilibrium's, the solves at its position (the
/// cold one that gives the partition, and the warm one that each harmonic evaluation
/// repeats) and one complex LU per land per evaluation.
fn jfo_row(
    model: &Model,
    sol: &PointSolution,
    freqs: &[f64],
) -> Result<(PointRow, usize), GeometryError> {
    let (x, y) = (sol.x, sol.y);
    let cold = model.mass_conserving_solve(x, y, None)?;
    let warm: WarmStart = cold.iter().map(|s| s.cavitated_set().to_vec()).collect();
    let lands = model.mass_conserving_solve(x, y, Some(&warm))?;
    let solves = |s: &[JfoSolution]| {
        s.iter()
            .map(|l| l.iterations + l.cold_start_factorizations)
            .sum::<usize>()
    };
    let per_evaluation = solves(&lands) + lands.len();
    let mut factorizations = sol.factorizations + solves(&cold) + solves(&lands);
    let w = sol.force[0].hypot(sol.force[1]);
    let mut at = |f: f64| -> Result<Coefficients, GeometryError> {
        let h = model.mass_conserving_harmonic(x, y, f, Some(&warm))?;
        factorizations += per_evaluation;
        Ok((
            coefficient_group(h.stiffness, w),
            coefficient_group(h.damping, w),
        ))
    };
    let per_frequency = freqs
        .iter()
        .map(|&f| at(f))
        .collect::<Result<Vec<_>, _>>()?;
    let (k, c) = match freqs.iter().position(|&f| f == 1.0) {
        Some(i) => per_frequency[i],
        None => at(1.0)?,
    };
    let stability = whirl_fixed_point(lund_stability(&k, &c), &mut |f| {
        let (k, c) = at(f)?;
        Ok(lund_stability(&k, &c))
    })
    .unwrap_or(Stability {
        wfr: f64::NAN,
        mcrit: f64::NAN,
    });
    let mut statics = sol.dimensionless();
    statics.k = k;
    statics.c = c;
    statics.stability = stability;
    if lands.iter().any(|s| s.supply().leading < 1.0) {
        // A starved edge's face carries the supply's film fraction and no pressure flow,
        // which the model's flow_in (the full film's flow through the leading edge) does not
        // know: the flows from the lands' mass balances.
        let (q_in, q_side) = lands
            .iter()
            .map(land_flows)
            .fold((0.0, 0.0), |(a, b), f| (a + f.inflow, b + f.side));
        statics.flow_in = inlet_flow_group(q_in);
        statics.flow_side = side_flow_ratio(q_side, q_in);
    }
    let row = PointRow {
        statics,
        per_frequency,
        stability: Vec::new(),
        saturated: Vec::new(),
        extras: jfo_extras(model, &lands),
    };
    Ok((row, factorizations))
}

/// Each land's cavity on the mid-plane row and the oil it carries out (HDF5 only), land `k`
/// numbered from 1 in the bearing's order:
///
/// - `cavity_start_deg_k`, `cavity_end_deg_k`: the angle (deg, from x in the direction of
///   rotation, within the land's own range, whose start lies in [0, 360)) of the first
///   cavitated node of the row nearest the mid-plane, and of the first full-film node after
///   it (the reformation), or the trailing edge where the cavity runs into it. Node angles,
///   to one cell. Without a cavity on that row both are the trailing edge's angle.
/// - `flow_out_k`: the flow leaving through the land's trailing edge into the next groove,
///   liquid share only, in the group of `flow_in` (Q / (R C N L)).
/// - `film_fraction_out_k`: that flow over the Couette flow of a full film through the same
///   edge: the mean film fraction carried out (the oil a thermal model mixes); above 1 where a
///   full film's pressure gradient pushes oil out.
pub fn jfo_extras(model: &Model, lands: &[JfoSolution]) -> Vec<Extra> {
    let mut extras = Vec::new();
    let starts: Vec<f64> = match &model.bearing().layout {
        Layout::Lands(l) => l.iter().map(|l| l.start).collect(),
        _ => vec![0.0; lands.len()],
    };
    for (k, (s, start)) in lands.iter().zip(starts).enumerate() {
        let grid = s.grid();
        let (nt, nz, nft) = (grid.nt(), grid.nz(), grid.n_theta_faces());
        let z = grid.z();
        let mid = (0..nz)
            .min_by(|&a, &b| z[a].abs().total_cmp(&z[b].abs()))
            .unwrap_or(0);
        let cavitated = s.cavitated_nodes();
        let row: Vec<bool> = (0..nt).map(|i| cavitated[grid.idx(i, mid)]).collect();
        let first = row.iter().position(|&c| c).unwrap_or(nt - 1);
        let after = (first..nt).find(|&i| !row[i]).unwrap_or(nt - 1);
        let shift = 360.0 * (start.to_degrees() / 360.0).floor();
        let deg = |i: usize| grid.theta()[i].to_degrees() - shift;
        let h = &s.film().face_t;
        let last = nft - 1;
        let full_couette: f64 = (0..nz)
            .map(|j| 0.5 * grid.dz(j) * h[last + j * nft])
            .sum::<f64>()
            * grid.mirror();
        let f = land_flows(s);
        extras.extend(jfo_land_extras(
            k + 1,
            [
                deg(first),
                deg(after),
                inlet_flow_group(f.outflow),
                f.outflow / full_couette,
                inlet_flow_group(f.inflow),
                inlet_flow_group(f.side),
            ],
        ));
    }
    let worst = lands
        .iter()
        .map(|s| s.mass_balance().relative_imbalance().abs())
        .fold(0.0, f64::max);
    extras.push(mass_imbalance_extra(worst));
    extras
}

/// A land's flows in the solver's units, from the discrete mass balance of its converged
/// film ([`JfoSolution::mass_balance`]: the face flows of the interior rows, liquid share
/// included) plus the Couette flow of the end rows' half volumes at ambient pressure (in at
/// the supply's film fraction, out as a full film, as `flow_in` and the outflow count them).
/// `inflow = side + outflow` to round-off: the side flow is the axial pressure flow into the
/// end rows plus the change of their Couette flow, as for Swift-Stieber.
pub struct LandFlows {
    pub inflow: f64,
    pub outflow: f64,
    pub side: f64,
}

/// The flows of one land (see [`LandFlows`]).
pub fn land_flows(s: &JfoSolution) -> LandFlows {
    let grid = s.grid();
    let (nz, nft) = (grid.nz(), grid.n_theta_faces());
    let h = &s.film().face_t;
    let mut end_rows = vec![nz - 1];
    if !grid.is_half() {
        end_rows.push(0);
    }
    let couette = |face: usize| -> f64 {
        end_rows
            .iter()
            .map(|&j| 0.5 * grid.dz(j) * h[face + j * nft])
            .sum::<f64>()
            * grid.mirror()
    };
    let (e_in, e_out) = (s.supply().leading * couette(0), couette(nft - 1));
    let mb = s.mass_balance();
    LandFlows {
        inflow: mb.inflow + e_in,
        outflow: mb.outflow + e_out,
        side: mb.side[0] + mb.side[1] + e_in - e_out,
    }
}

/// `mass_imbalance` of a point: the largest over its lands of
/// [`reynolds_core::jfo::MassBalance::relative_imbalance`].
fn mass_imbalance_extra(v: f64) -> Extra {
    Extra::new(
        "mass_imbalance".into(),
        "1",
        "JFO: the largest over the lands of |inflow - outflow - side flow| / (sum of the magnitudes of the boundary flows), from the face flows of the converged film (0 to round-off: every iterate satisfies the discrete balances)".into(),
        v,
    )
}

/// The values of land `n` (see [`jfo_extras`]): cavity start and end angles, outflow, film
/// fraction carried out, inflow and side flow, in that order in `v`.
fn jfo_land_extras(n: usize, v: [f64; 6]) -> Vec<Extra> {
    vec![
        Extra::new(
            format!("cavity_start_deg_{n}"),
            "deg",
            format!("JFO: angle of the first cavitated node of land {n} on the row nearest the mid-plane (the trailing edge's angle without a cavity there)"),
            v[0],
        )
        .odd_if(true),
        Extra::new(
            format!("cavity_end_deg_{n}"),
            "deg",
            format!("JFO: angle of the first full-film node after the cavity of land {n} on the row nearest the mid-plane (reformation), or of its trailing edge"),
            v[1],
        )
        .odd_if(true),
        Extra::new(
            format!("flow_out_{n}"),
            "1",
            format!("JFO: flow leaving land {n} through its trailing edge (liquid share), Q / (R C N L)"),
            v[2],
        ),
        Extra::new(
            format!("film_fraction_out_{n}"),
            "1",
            format!("JFO: flow leaving land {n} through its trailing edge over the Couette flow of a full film there (mean film fraction carried out)"),
            v[3],
        ),
        Extra::new(
            format!("flow_in_{n}"),
            "1",
            format!("JFO: flow the groove supplies through the leading edge of land {n} (liquid share), Q / (R C N L); flow_in_{n} = flow_side_{n} + flow_out_{n}"),
            v[4],
        ),
        Extra::new(
            format!("flow_side_{n}"),
            "1",
            format!("JFO: flow leaving land {n} through the bearing ends, from its pressure field, Q / (R C N L)"),
            v[5],
        ),
    ]
}
