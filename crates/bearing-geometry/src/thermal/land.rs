//! The coupled Reynolds-energy (Picard) iteration on one fixed-geometry journal land at a
//! fixed journal position.
//!
//! The journal family's [`crate::Model`] keeps its Reynolds solvers private and has no
//! viscosity input, so this loop is built directly on `reynolds_core` for one [`Land`]:
//! it proves the method; the hook the journal model needs is one per-domain viscosity ratio
//! passed to its static solve (docs/thermal.md).
//!
//! Each Picard iteration: the viscosity ratio `m = mu(T) / mu(T_supply)` at the nodes
//! (a solver sharing the symbolic Cholesky analysis, [`Reynolds::with_viscosity_ratio`]);
//! one Swift-Stieber solve warm-started from the previous active set; the film flows and
//! dissipation; the mixing of the supply with the carried-over oil at the leading edge;
//! one energy solve (a numeric LU with the symbolic analysis built once); relaxation of the
//! temperature. Stop when the temperature changes by less than `tol` times its rise.

use super::lubricant::Lubricant;
use crate::error::GeometryError;
use crate::land::Land;
use reynolds_core::grid::{Field, Grid, Nodes};
use reynolds_core::thermal::{film_flows, Bush, EnergySolver, Temperature, Walls};
use reynolds_core::{Cavitation, Edges, Reynolds};

/// A conducting bush: its thickness and conductivity in series with an outer heat-transfer
/// coefficient to ambient.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BushData {
    pub thickness_m: f64,
    pub conductivity_w_per_m_k: f64,
    pub outer_htc_w_per_m2_k: f64,
    pub ambient_c: f64,
}

/// Wall conditions of a thermal solve.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ThermalWalls {
    /// Shaft at this temperature; `None`: adiabatic shaft.
    pub shaft_temperature_c: Option<f64>,
    /// Conducting bush; `None`: adiabatic bush.
    pub bush: Option<BushData>,
    /// Shaft at the uniform temperature at which the net heat it exchanges with the films is
    /// zero (a rotating shaft conducts around itself), instead of `shaft_temperature_c`:
    /// the whole-bearing solve ([`super::ThermalJournal`]) only; the one-land loop refuses it.
    pub shaft_balanced: bool,
}

/// Operating point of one land (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LandOperating {
    pub radius_m: f64,
    pub clearance_m: f64,
    pub speed_rad_s: f64,
    /// Journal centre in units of the clearance.
    pub x: f64,
    pub y: f64,
    pub supply_temperature_c: f64,
    /// Fraction of the oil leaving the trailing edge that is carried over into the leading
    /// edge (the land feeds itself: a single-groove bearing or identical lands). Default in
    /// [`LandOperating::DEFAULT_CARRY_OVER`].
    pub carry_over: f64,
}

impl LandOperating {
    /// Carry-over default: 0.7, a chosen value in the range hot-oil carry-over models use
    /// (about 0.5 to 0.9); not fitted to a measurement. State the value a table uses.
    pub const DEFAULT_CARRY_OVER: f64 = 0.7;
}

/// Options of the Picard iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PicardOptions {
    pub max_iterations: usize,
    /// Stop when `max |T_new - T_old| <= tol * max |T - T_supply|` (dimensionless).
    pub tol: f64,
    /// Temperature relaxation `T <- T + omega (T_new - T)` (the first omega when
    /// `aitken`).
    pub relaxation: f64,
    /// Update omega by Aitken's delta-squared rule (Irons-Tuck) at every iteration.
    pub aitken: bool,
}

impl Default for PicardOptions {
    fn default() -> Self {
        PicardOptions {
            max_iterations: 100,
            tol: 1e-9,
            relaxation: 0.7,
            aitken: true,
        }
    }
}

/// A Reynolds solver and an energy solver for one land, built once.
#[derive(Debug, Clone)]
pub struct ThermalLand {
    land: Land,
    solver: Reynolds,
    energy: EnergySolver,
}

/// A converged thermal point of a land.
#[derive(Debug, Clone)]
pub struct ThermalLandSolution {
    /// Pressure at the nodes, in units of `mu_ref Omega R^2 / C^2`, `mu_ref` the viscosity
    /// at the supply temperature.
    pub pressure: Vec<f64>,
    /// Film force on the journal `[Fx, Fy]` in the same units times `dtheta dzbar`.
    pub force: [f64; 2],
    /// Film force in newtons.
    pub force_n: [f64; 2],
    pub temperature_c: Vec<f64>,
    pub bush_surface_c: Vec<f64>,
    pub viscosity_ratio: Vec<f64>,
    pub mu_ref_pa_s: f64,
    /// Temperature scale `dT0 = mu_ref Omega R^2 / (rho c C^2)`.
    pub delta_t0_k: f64,
    pub inlet_temperature_c: f64,
    /// Flow-weighted temperature of all the oil leaving the land.
    pub outlet_temperature_c: f64,
    pub tmax_c: f64,
    pub friction_power_w: f64,
    /// Fresh supply the land needs (m^3/s).
    pub flow_required_m3_per_s: f64,
    /// Oil leaving through the trailing edge (m^3/s) and its mixed temperature: what the
    /// carry-over takes from.
    pub trailing_flow_m3_per_s: f64,
    pub trailing_temperature_c: f64,
    pub picard_iterations: usize,
    /// Numeric Cholesky factorizations of the Reynolds operator (fine grid) and of the
    /// coarse grids; column sweeps of the energy equation and the energy solves that fell
    /// back to the sparse LU (one numeric factorization each).
    pub reynolds_factorizations: usize,
    pub coarse_factorizations: usize,
    pub energy_sweeps: usize,
    pub energy_factorizations: usize,
    /// The last energy solve's balance (dimensionless).
    pub balance: Temperature,
}

impl ThermalLand {
    /// Discretize `land` with `nt x nz` uniform nodes; `length_to_diameter` is L/D.
    pub fn new(
        land: Land,
        length_to_diameter: f64,
        nt: usize,
        nz: usize,
    ) -> Result<ThermalLand, GeometryError> {
        if !(length_to_diameter > 0.0) || !length_to_diameter.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "L/D must be positive, got {length_to_diameter}"
            )));
        }
        let grid = Grid::pad(
            Nodes::uniform(land.start, land.end, nt)?,
            Nodes::uniform(-1.0, 1.0, nz)?,
        )?;
        let solver = Reynolds::new(grid.clone(), length_to_diameter.powi(-2))?;
        let energy = EnergySolver::new(&grid)?;
        Ok(ThermalLand {
            land,
            solver,
            energy,
        })
    }

    /// The isoviscous solver of the land (shared symbolic analysis).
    pub fn solver(&self) -> &Reynolds {
        &self.solver
    }

    /// The film of the land with the journal at `(x, y)`.
    pub fn film(&self, x: f64, y: f64) -> Field {
        let land = self.land;
        self.solver.grid().sample(&|t, _| land.film(t, x, y))
    }

    /// Solve the coupled problem (Swift-Stieber cavitation, ambient ends and edges).
    pub fn solve(
        &self,
        lub: &Lubricant,
        op: &LandOperating,
        walls: &ThermalWalls,
        opts: &PicardOptions,
    ) -> Result<ThermalLandSolution, GeometryError> {
        for (v, what) in [
            (op.radius_m, "radius"),
            (op.clearance_m, "clearance"),
            (op.speed_rad_s, "speed"),
        ] {
            if !(v > 0.0) || !v.is_finite() {
                return Err(GeometryError::Invalid(format!(
                    "{what} must be positive, got {v}"
                )));
            }
        }
        if !(0.0..=1.0).contains(&op.carry_over) {
            return Err(GeometryError::Invalid(format!(
                "carry-over must lie in [0, 1], got {}",
                op.carry_over
            )));
        }
        if walls.shaft_balanced {
            return Err(GeometryError::Invalid(
                "a balanced shaft temperature needs the whole bearing (ThermalJournal)".into(),
            ));
        }
        if self.land.min_film(op.x, op.y) <= 0.0 {
            return Err(GeometryError::OutsideClearance {
                target: format!("journal at ({}, {})", op.x, op.y),
                eccentricity: op.x.hypot(op.y),
            });
        }
        let g = self.solver.grid();
        let (nt, n) = (g.nt(), g.len());
        let (rho, cp, k) = (
            lub.density_kg_m3,
            lub.specific_heat_j_per_kg_k,
            lub.conductivity_w_per_m_k,
        );
        let (r, c, om) = (op.radius_m, op.clearance_m, op.speed_rad_s);
        let ts = op.supply_temperature_c;
        let mu_ref = lub.viscosity_pa_s(ts);
        let dt0 = mu_ref * om * r * r / (rho * cp * c * c);
        let kappa = k / (rho * cp * om * c * c);
        let bar = |t_c: f64| (t_c - ts) / dt0;
        let wall = Walls {
            kappa,
            shaft: walls.shaft_temperature_c.map(bar),
            bush: walls.bush.map(|b| Bush {
                resistance: rho
                    * cp
                    * om
                    * c
                    * (b.thickness_m / b.conductivity_w_per_m_k + 1.0 / b.outer_htc_w_per_m2_k),
                ambient: bar(b.ambient_c),
            }),
        };
        let h = self.film(op.x, op.y);
        let mut t = vec![0.0; n];
        let mut t_in = 0.0;
        let mut warm: Option<Vec<bool>> = None;
        let mut last_change = f64::NAN;
        let mut omega = opts.relaxation;
        let mut prev_res: Option<Vec<f64>> = None;
        let (mut nfac, mut ncoarse, mut nlu, mut nsweep) = (0, 0, 0, 0);
        for it in 1..=opts.max_iterations {
            let ratio: Vec<f64> = t
                .iter()
                .map(|tb| lub.viscosity_pa_s(ts + dt0 * tb) / mu_ref)
                .collect();
            let solver = self.solver.with_viscosity_ratio(&ratio)?;
            let sol = solver.solve(
                &h,
                Cavitation::SwiftStieber,
                &Edges::ambient(),
                warm.as_deref(),
            )?;
            nfac += sol.factorizations;
            ncoarse += sol.coarse_factorizations;
            warm = Some(sol.active_set().to_vec());
            let flows = film_flows(&solver, &sol)?;
            // Mixing at the leading edge: the supply (at Tb = 0) plus the carried-over
            // trailing-edge oil, solved exactly with the field (linear in Tb_in).
            let inflow: f64 = flows
                .external
                .iter()
                .filter(|e| **e < 0.0)
                .map(|e| -e)
                .sum();
            let mut weights = vec![0.0; n];
            let mut q_tr = 0.0;
            for j in 0..g.nz() {
                let m = g.idx(nt - 1, j);
                let e = flows.external[m];
                if e > 0.0 {
                    q_tr += e;
                    weights[m] = op.carry_over * e;
                }
            }
            let carried = op.carry_over * q_tr;
            let supply = (inflow - carried).max(0.0);
            weights.iter_mut().for_each(|w| *w /= supply + carried);
            let (temp, t_in_new) = self.energy.solve_mixed(&flows, &h, &wall, 0.0, &weights)?;
            nsweep += temp.sweeps;
            nlu += usize::from(temp.used_lu);
            let change = temp
                .t
                .iter()
                .zip(&t)
                .map(|(a, b)| (a - b).abs())
                .fold((t_in_new - t_in).abs(), f64::max);
            let rise = temp.t.iter().fold(0.0f64, |a, b| a.max(b.abs()));
            last_change = change / rise.max(f64::MIN_POSITIVE);
            // Aitken's dynamic relaxation (Irons-Tuck): omega from the last two residuals.
            let res: Vec<f64> = temp.t.iter().zip(&t).map(|(a, b)| a - b).collect();
            if opts.aitken {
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
            for (old, r) in t.iter_mut().zip(&res) {
                *old += omega * r;
            }
            prev_res = Some(res);
            t_in = t_in_new;
            if change <= opts.tol * rise.max(f64::MIN_POSITIVE) {
                let scale_p = mu_ref * om * r * r / (c * c);
                let len = 2.0 * r / self.solver.axial_coeff().sqrt();
                let area = r * len / 2.0;
                let force = sol.force();
                let flow_unit = om * r * c * len / 2.0;
                let heat_unit = mu_ref * om * om * r * r / c * area;
                let to_c = |tb: f64| ts + dt0 * tb;
                return Ok(ThermalLandSolution {
                    force_n: [force[0] * scale_p * area, force[1] * scale_p * area],
                    force,
                    pressure: sol.p.clone(),
                    temperature_c: temp.t.iter().map(|&x| to_c(x)).collect(),
                    bush_surface_c: temp.bush_surface.iter().map(|&x| to_c(x)).collect(),
                    viscosity_ratio: ratio,
                    mu_ref_pa_s: mu_ref,
                    delta_t0_k: dt0,
                    inlet_temperature_c: to_c(t_in_new),
                    outlet_temperature_c: to_c(temp.mixed_outlet()),
                    tmax_c: to_c(temp.t.iter().cloned().fold(f64::MIN, f64::max)),
                    friction_power_w: temp.dissipation * heat_unit,
                    flow_required_m3_per_s: supply * flow_unit,
                    trailing_flow_m3_per_s: q_tr * flow_unit,
                    trailing_temperature_c: to_c(
                        (0..g.nz())
                            .map(|j| g.idx(nt - 1, j))
                            .filter(|&m| flows.external[m] > 0.0)
                            .map(|m| flows.external[m] * temp.t[m])
                            .sum::<f64>()
                            / q_tr,
                    ),
                    picard_iterations: it,
                    reynolds_factorizations: nfac,
                    coarse_factorizations: ncoarse,
                    energy_sweeps: nsweep,
                    energy_factorizations: nlu,
                    balance: temp,
                });
            }
        }
        Err(GeometryError::NotConverged {
            target: format!(
                "thermal land at ({}, {}), {} rad/s, supply {} C",
                op.x, op.y, op.speed_rad_s, op.supply_temperature_c
            ),
            residual: last_change,
            iterations: opts.max_iterations,
        })
    }
}
