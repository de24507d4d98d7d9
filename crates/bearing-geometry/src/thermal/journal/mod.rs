//! Thermal (THD) equilibrium of a whole fixed-geometry journal bearing (grooved, lobed,
//! partial arc): the journal position for the load and the film temperature of every land
//! converged together.
//!
//! Each Picard iteration, with the viscosity ratio `m = mu(T) / mu(T_supply)` of the current
//! temperature on every land's nodes ([`Model::with_viscosity_ratios`]: shared pattern and
//! symbolic analysis):
//!
//! 1. the load equilibrium of that frozen-viscosity model by Newton, started from the
//!    previous iteration's journal position (the first from the isoviscous equilibrium);
//! 2. each land's film flows and dissipation at that position;
//! 3. each land's energy equation, solved at inlet temperature 0 and 1 (it is affine in the
//!    inlet temperature), then the groove mixing around the bearing solved exactly
//!    ([`mix_around`]), then the field at its inlet temperature;
//! 4. Aitken's dynamic relaxation (Irons-Tuck) of all the lands' temperatures together;
//! 5. stop when the temperature changes by less than `tol` times its largest rise.
//!
//! If the Reynolds cavitation set still changes after [`TOGGLE_AFTER`] iterations (a
//! reformation node switching between full film and rupture), the energy equation's set is
//! frozen (the union of the sets from then on) and checked at convergence: the nodes it has
//! cavitated but the solve full film hold at most [`FROZEN_PRESSURE_TOL`] of the largest
//! pressure, or the point is not converged (docs/thermal.md).
//!
//! Mixing at the groove ahead of land `k`: the oil leaving land `k - 1` through its trailing
//! edge (flow `Q_tr`, mixed temperature `T_tr`) is carried over with the fraction
//! `lambda` (capped at the land's inflow); the supply at `T_supply` makes up the rest of the
//! inflow `Q_in`: `T_in = (lambda Q_tr T_tr + Q_s T_s) / Q_in`, `Q_s = Q_in - lambda Q_tr`.
//! The flow the bearing needs is the sum of the `Q_s`. The lands are numbered in the
//! direction of rotation and the last feeds the first (one land feeds itself).
//!
//! The coefficients of the converged point are those of the frozen-viscosity model at the
//! equilibrium: **temperature (viscosity) frozen**, the usual THD convention. The friction
//! and the flows are those of the variable-viscosity film.

mod finish;
mod frozen_set;
mod mixing;
mod setup;

pub use mixing::mix_around;

use super::land::{PicardOptions, ThermalWalls};
use super::lubricant::Lubricant;
use crate::error::GeometryError;
use crate::groups::sommerfeld_of_load;
use crate::journal::{Model, PointSolution, WarmStart};
use crate::newton::NewtonOptions;
use finish::Converged;
use frozen_set::{freeze, frozen_consistency};
use mixing::trailing;
use reynolds_core::grid::Field;
use reynolds_core::thermal::{film_flows_with_set, EnergySolver, FilmFlows, Temperature, Walls};
use reynolds_core::StaticSolution;
use setup::{check_operating, check_walls, dimensionless_walls};

/// The operating point of a thermal journal bearing (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JournalOperating {
    pub radius_m: f64,
    pub clearance_m: f64,
    pub speed_rad_s: f64,
    /// Static load along +x (N).
    pub load_n: f64,
    pub supply_temperature_c: f64,
    /// Fraction of each land's trailing-edge oil carried over into the next groove, in
    /// [0, 1); default [`super::LandOperating::DEFAULT_CARRY_OVER`].
    pub carry_over: f64,
}

/// A fixed-geometry bearing ready for thermal solves: its isoviscous model and one energy
/// solver per land (pattern and symbolic LU built once).
#[derive(Debug, Clone)]
pub struct ThermalJournal {
    model: Model,
    energy: Vec<EnergySolver>,
    /// The lands in the direction of rotation (by their leading edges' angles), and the
    /// land that feeds each (the one before it).
    order: Vec<usize>,
    feeder: Vec<usize>,
}

/// One land of a converged thermal point.
#[derive(Debug, Clone)]
pub struct LandThermal {
    pub temperature_c: Vec<f64>,
    /// Bush surface temperature (the film's where the bush is adiabatic).
    pub bush_surface_c: Vec<f64>,
    pub viscosity_ratio: Vec<f64>,
    pub inlet_temperature_c: f64,
    /// Mixed temperature of the oil leaving through the trailing edge.
    pub trailing_temperature_c: f64,
    pub tmax_c: f64,
    pub tpad_max_c: f64,
    /// Oil entering the land (m^3/s), of which carried over from the previous land and
    /// fresh supply; oil leaving through the trailing edge.
    pub inflow_m3_per_s: f64,
    pub carried_m3_per_s: f64,
    pub supply_m3_per_s: f64,
    pub trailing_m3_per_s: f64,
    /// The land's energy solution at its inlet temperature (dimensionless: heat in units
    /// of `mu_ref Omega^2 R^2 / C` times `R L / 2`, flows in `Omega R C L / 2`).
    pub balance: Temperature,
}

/// A converged thermal point of a bearing.
#[derive(Debug, Clone)]
pub struct ThermalJournalSolution {
    /// The equilibrium of the frozen-viscosity model (coefficients with the temperature
    /// frozen), its friction and flows those of the variable-viscosity film; solver units
    /// with `mu_ref`.
    pub point: PointSolution,
    /// The frozen-viscosity model of the equilibrium (for perturbations around it).
    pub frozen: Model,
    pub lands: Vec<LandThermal>,
    /// Viscosity at the supply temperature: the unit of the dimensionless pressures.
    pub mu_ref_pa_s: f64,
    /// Temperature scale `mu_ref Omega R^2 / (rho c C^2)`.
    pub delta_t0_k: f64,
    pub tmax_c: f64,
    pub tpad_max_c: f64,
    /// Mixed temperature of all the oil leaving the bearing (side flows and the trailing
    /// oil not carried over).
    pub tout_c: f64,
    /// Mean viscosity over the full-film (load-carrying) nodes, area-weighted.
    pub effective_viscosity_pa_s: f64,
    /// Viscous dissipation of the films (W), the energy equation's source: the shaft's
    /// friction power (the full-width shear of `point.friction`) less `cavity_shear_w`.
    pub friction_power_w: f64,
    /// Fresh supply the lands take (m^3/s).
    pub flow_required_m3_per_s: f64,
    /// Heat conducted into the shaft and into the bush (W).
    pub shaft_heat_w: f64,
    pub bush_heat_w: f64,
    /// The Couette shear power of the cavitated regions that the striated films do not
    /// dissipate (W): the shaft friction power (full-width shear, the project's friction
    /// convention) minus `friction_power_w`.
    pub cavity_shear_w: f64,
    pub picard_iterations: usize,
    /// Numeric Cholesky factorizations (fine grid), energy column sweeps, and energy solves
    /// that fell back to the sparse LU.
    pub reynolds_factorizations: usize,
    pub energy_sweeps: usize,
    pub energy_factorizations: usize,
    /// Nodes the energy equation treats as striated film (cavitated) while the converged
    /// Reynolds solve has them full film: the energy equation's cavitation set is frozen
    /// (the union of the sets seen from then on) once the set still changes after
    /// [`TOGGLE_AFTER`] iterations (0: no frozen set, or a frozen set equal to the solve's).
    pub frozen_nodes: usize,
    /// The largest pressure at those nodes relative to the land's largest pressure (0 with
    /// none): the consistency of the frozen set, below [`FROZEN_PRESSURE_TOL`].
    pub frozen_pressure: f64,
    /// The last Picard residual `max |T_new - T| / max |T - T_supply|` (below the tolerance).
    pub picard_residual: f64,
    /// The shaft's temperature (given, or balanced); `None`: adiabatic shaft.
    pub shaft_temperature_c: Option<f64>,
}

/// Iterations after which a change of the cavitation set freezes the energy equation's set.
pub const TOGGLE_AFTER: usize = 10;

/// Largest pressure, relative to the land's largest, at a node of the frozen set that the
/// Reynolds solve has full film: above it the point is refused as not converged.
pub const FROZEN_PRESSURE_TOL: f64 = 1e-5;

/// One land's energy at the current flows: the field's response to its inlet temperature.
struct LandEnergy {
    flows: FilmFlows,
    film: Field,
    /// Inflow (all edges), trailing-edge outflow, and the heat through the trailing edge at
    /// inlet temperature 0 and its derivative per unit inlet temperature.
    q_in: f64,
    q_tr: f64,
    heat_tr0: f64,
    heat_tr1: f64,
    sweeps: usize,
    lu: usize,
}

/// The lands' energy at one set of flows: the fields, their inlet temperatures and the
/// carried shares, the shaft temperature used (dimensionless) and the solver counts.
struct EnergyStep {
    lands: Vec<LandEnergy>,
    t_in: Vec<f64>,
    shares: Vec<f64>,
    fields: Vec<Temperature>,
    shaft: Option<f64>,
    sweeps: usize,
    lu: usize,
}

impl ThermalJournal {
    /// The thermal solver of `model`: a bearing of lands on full-width grids (no mid-plane
    /// symmetry), Swift-Stieber cavitation.
    pub fn new(model: Model) -> Result<ThermalJournal, GeometryError> {
        if !model.is_swift_stieber() {
            return Err(GeometryError::Invalid(
                "the thermal model needs Swift-Stieber (\"reynolds\") cavitation".into(),
            ));
        }
        let energy = model
            .domain_solvers()
            .map(|(_, s)| EnergySolver::new(s.grid()))
            .collect::<Result<Vec<_>, _>>()?;
        // A viscosity field is refused for other layouts.
        let ones: Vec<Vec<f64>> = model
            .domain_solvers()
            .map(|(_, s)| vec![1.0; s.grid().len()])
            .collect();
        model.with_viscosity_ratios(&ones)?;
        let two_pi = 2.0 * std::f64::consts::PI;
        let starts: Vec<f64> = model
            .domain_solvers()
            .map(|(l, _)| l.start.rem_euclid(two_pi))
            .collect();
        let mut order: Vec<usize> = (0..starts.len()).collect();
        order.sort_by(|&a, &b| starts[a].total_cmp(&starts[b]));
        let n = order.len();
        let mut feeder = vec![0; n];
        for (pos, &k) in order.iter().enumerate() {
            feeder[k] = order[(pos + n - 1) % n];
        }
        Ok(ThermalJournal {
            model,
            energy,
            order,
            feeder,
        })
    }

    /// The isoviscous model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Each land's flows and its energy response at inlet temperatures 0 and 1.
    fn land_energy(
        &self,
        frozen: &Model,
        films: &[StaticSolution],
        sets: &[Vec<bool>],
        walls: &Walls,
    ) -> Result<Vec<LandEnergy>, GeometryError> {
        frozen
            .domain_solvers()
            .zip(films)
            .zip(&self.energy)
            .zip(sets)
            .map(|((((_, solver), sol), energy), set)| {
                let flows = film_flows_with_set(solver, sol, set)?;
                let film = sol.film().clone();
                let t0 = energy.solve(&flows, &film, walls, 0.0)?;
                let t1 = energy.solve(&flows, &film, walls, 1.0)?;
                let g = solver.grid();
                let (q_tr, heat_tr0) = trailing(g, &flows, &t0.t);
                let (_, heat_tr1) = trailing(g, &flows, &t1.t);
                Ok(LandEnergy {
                    q_in: t0.inflow,
                    q_tr,
                    heat_tr0,
                    heat_tr1: heat_tr1 - heat_tr0,
                    sweeps: t0.sweeps + t1.sweeps,
                    lu: usize::from(t0.used_lu) + usize::from(t1.used_lu),
                    flows,
                    film,
                })
            })
            .collect()
    }

    /// Carried share `c_k` of each land's inflow and the cyclic mixing's inlet temperatures.
    fn mixing(
        &self,
        lands: &[LandEnergy],
        carry_over: f64,
    ) -> Result<(Vec<f64>, Vec<f64>), GeometryError> {
        let n = lands.len();
        let mut c = vec![0.0; n];
        let (mut a, mut b) = (vec![0.0; n], vec![0.0; n]);
        for k in 0..n {
            let prev = &lands[self.feeder[k]];
            let carried = (carry_over * prev.q_tr).min(lands[k].q_in);
            c[k] = if lands[k].q_in > 0.0 {
                carried / lands[k].q_in
            } else {
                0.0
            };
            if lands[k].q_tr > 0.0 {
                a[k] = lands[k].heat_tr0 / lands[k].q_tr;
                b[k] = lands[k].heat_tr1 / lands[k].q_tr;
            }
        }
        // Around the bearing in the direction of rotation.
        let pick = |v: &[f64]| self.order.iter().map(|&k| v[k]).collect::<Vec<f64>>();
        let t = mix_around(&pick(&c), &pick(&a), &pick(&b))?;
        let mut t_in = vec![0.0; n];
        for (pos, &k) in self.order.iter().enumerate() {
            t_in[k] = t[pos];
        }
        Ok((t_in, c))
    }

    /// The land that feeds land `k` (the one before it in the direction of rotation).
    pub fn feeder(&self, k: usize) -> usize {
        self.feeder[k]
    }

    /// The lands' energy at the current flows with the groove mixing solved: the fields at
    /// their inlet temperatures.
    fn energy_step(
        &self,
        frozen: &Model,
        films: &[StaticSolution],
        sets: &[Vec<bool>],
        wall: &Walls,
        carry_over: f64,
    ) -> Result<EnergyStep, GeometryError> {
        let lands = self.land_energy(frozen, films, sets, wall)?;
        let (t_in, shares) = self.mixing(&lands, carry_over)?;
        let (mut sweeps, mut lu) = (0, 0);
        let mut fields = Vec::with_capacity(lands.len());
        for ((l, e), &ti) in lands.iter().zip(&self.energy).zip(&t_in) {
            let t = e.solve(&l.flows, &l.film, wall, ti)?;
            sweeps += l.sweeps + t.sweeps;
            lu += l.lu + usize::from(t.used_lu);
            fields.push(t);
        }
        Ok(EnergyStep {
            lands,
            t_in,
            shares,
            fields,
            shaft: wall.shaft,
            sweeps,
            lu,
        })
    }

    /// [`Self::energy_step`] with the shaft at the uniform temperature of zero net heat: the
    /// mixed solution is affine in the shaft temperature, so two steps (shaft at 0 and 1)
    /// give it exactly, and a third solves there.
    fn balanced_step(
        &self,
        frozen: &Model,
        films: &[StaticSolution],
        sets: &[Vec<bool>],
        wall: &Walls,
        carry_over: f64,
    ) -> Result<EnergyStep, GeometryError> {
        let at = |s: f64| {
            let w = Walls {
                shaft: Some(s),
                ..*wall
            };
            self.energy_step(frozen, films, sets, &w, carry_over)
        };
        let heat = |st: &EnergyStep| st.fields.iter().map(|f| f.shaft_heat).sum::<f64>();
        let (s0, s1) = (at(0.0)?, at(1.0)?);
        let (h0, h1) = (heat(&s0), heat(&s1));
        if !(h0 - h1 > 0.0) {
            return Err(GeometryError::Invalid(format!(
                "balanced shaft: the heat into the shaft does not fall as it warms ({h0}, {h1})"
            )));
        }
        let mut st = at(-h0 / (h1 - h0))?;
        st.sweeps += s0.sweeps + s1.sweeps;
        st.lu += s0.lu + s1.lu;
        Ok(st)
    }

    /// The thermal equilibrium for `op` (see the module docs). `newton` for each
    /// frozen-viscosity equilibrium, `picard` for the temperature.
    pub fn solve(
        &self,
        lub: &Lubricant,
        op: &JournalOperating,
        walls: &ThermalWalls,
        picard: &PicardOptions,
        newton: &NewtonOptions,
    ) -> Result<ThermalJournalSolution, GeometryError> {
        check_operating(op)?;
        check_walls(walls)?;
        let (r, c, om) = (op.radius_m, op.clearance_m, op.speed_rad_s);
        let ld = self.model.bearing().length_to_diameter;
        let len = 2.0 * r * ld;
        let ts = op.supply_temperature_c;
        let mu_ref = lub.viscosity_pa_s(ts);
        let dt0 = mu_ref * om * r * r / (lub.density_kg_m3 * lub.specific_heat_j_per_kg_k * c * c);
        let wall = dimensionless_walls(lub, op, walls, dt0);
        let area = r * len / 2.0;
        let w = op.load_n / (mu_ref * om * r * r / (c * c) * area);
        let iso = self.model.at_sommerfeld(sommerfeld_of_load(w), newton)?;
        let mut q = (iso.x, iso.y);
        let mut nfac = iso.factorizations;
        let mut temps: Vec<Vec<f64>> = self
            .model
            .domain_solvers()
            .map(|(_, s)| vec![0.0; s.grid().len()])
            .collect();
        let (mut omega, mut prev_res) = (picard.relaxation, None::<Vec<f64>>);
        let (mut nsweep, mut nlu) = (0, 0);
        let mut last_change = f64::NAN;
        let (mut prev_set, mut frozen_set) = (None::<Vec<Vec<bool>>>, None::<Vec<Vec<bool>>>);
        let mut warm: Option<WarmStart> = None;
        for it in 1..=picard.max_iterations {
            let ratios: Vec<Vec<f64>> = temps
                .iter()
                .map(|t| {
                    t.iter()
                        .map(|tb| lub.viscosity_pa_s(ts + dt0 * tb) / mu_ref)
                        .collect()
                })
                .collect();
            let frozen = self.model.with_viscosity_ratios(&ratios)?;
            let sol = frozen.at_load_from(w, q, newton)?;
            q = (sol.x, sol.y);
            let films = frozen.film_solutions(q.0, q.1, warm.as_ref())?;
            warm = Some(films.iter().map(|f| f.active_set().to_vec()).collect());
            nfac += sol.factorizations + films.iter().map(|f| f.factorizations).sum::<usize>();
            // A cavitation set that still changes late in the iteration (a node at a
            // reformation switching between full film and rupture as the viscosity moves:
            // reformed, it draws fresh oil, so its temperature jumps and the discrete problem
            // has no fixed point on either side) freezes the energy equation's set: the
            // union of the sets seen from then on. Checked at convergence.
            let set: Vec<Vec<bool>> = films.iter().map(|f| f.cavitated.clone()).collect();
            frozen_set = freeze(frozen_set, prev_set.as_ref(), &set, it > TOGGLE_AFTER);
            prev_set = Some(set);
            let sets = frozen_set.as_ref().or(prev_set.as_ref()).expect("set");
            let step = if walls.shaft_balanced {
                self.balanced_step(&frozen, &films, sets, &wall, op.carry_over)?
            } else {
                self.energy_step(&frozen, &films, sets, &wall, op.carry_over)?
            };
            nsweep += step.sweeps;
            nlu += step.lu;
            let shaft_bar = step.shaft;
            let EnergyStep {
                lands,
                t_in,
                shares,
                fields,
                ..
            } = step;
            let new: Vec<f64> = fields.iter().flat_map(|f| f.t.iter().copied()).collect();
            let old: Vec<f64> = temps.iter().flatten().copied().collect();
            let res: Vec<f64> = new.iter().zip(&old).map(|(a, b)| a - b).collect();
            let change = res.iter().fold(0.0f64, |a, b| a.max(b.abs()));
            let rise = new.iter().fold(0.0f64, |a, b| a.max(b.abs()));
            last_change = change / rise.max(f64::MIN_POSITIVE);
            if change <= picard.tol * rise.max(f64::MIN_POSITIVE) {
                let (nodes, pressure) = frozen_consistency(&films, frozen_set.as_deref());
                if pressure > FROZEN_PRESSURE_TOL {
                    return Err(GeometryError::NotConverged {
                        target: format!(
                            "thermal journal bearing, {} N at {} rad/s: the frozen cavitation set holds a pressure {pressure:.2e} of the largest at {nodes} nodes",
                            op.load_n, op.speed_rad_s
                        ),
                        residual: last_change,
                        iterations: it,
                    });
                }
                let ctx = Converged {
                    op,
                    mu_ref,
                    dt0,
                    area,
                    len,
                };
                let mut out = ctx.finish(
                    sol,
                    frozen,
                    &films,
                    &lands,
                    fields,
                    &t_in,
                    &shares,
                    ratios,
                    &self.feeder,
                );
                out.picard_iterations = it;
                out.reynolds_factorizations = nfac;
                out.energy_sweeps = nsweep;
                out.energy_factorizations = nlu;
                out.frozen_nodes = nodes;
                out.frozen_pressure = pressure;
                out.picard_residual = last_change;
                out.shaft_temperature_c = shaft_bar.map(|sb| ts + dt0 * sb);
                return Ok(out);
            }
            if picard.aitken {
                if let Some(prev) = &prev_res {
                    let (mut num, mut den) = (0.0, 0.0);
                    for (r1, r0) in res.iter().zip(prev) {
                        num += r0 * (r1 - r0);
                        den += (r1 - r0) * (r1 - r0);
                    }
                    if den > 0.0 {
                        omega = (-omega * num / den).clamp(0.05, 1.5);
                    }
                }
            }
            let mut k = 0;
            for t in temps.iter_mut() {
                for v in t.iter_mut() {
                    *v += omega * res[k];
                    k += 1;
                }
            }
            prev_res = Some(res);
        }
        Err(GeometryError::NotConverged {
            target: format!(
                "thermal journal bearing, {} N at {} rad/s, supply {} C",
                op.load_n, op.speed_rad_s, op.supply_temperature_c
            ),
            residual: last_change,
            iterations: picard.max_iterations,
        })
    }
}
