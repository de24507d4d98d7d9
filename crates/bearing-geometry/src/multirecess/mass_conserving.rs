//! The multirecess bearing with a mass-conserving (Jakobsson-Floberg-Olsson) land film.
//!
//! The same discretization as the Reynolds model ([`super::model`]: one periodic film with
//! the recesses as deep-film regions, each recess one orifice of an [`Injection`] fed by a
//! port held at `P_k`), solved by [`reynolds_core::jfo::Jfo::solve_injected`]: the port's
//! flow enters the recess's balances whatever their state, and the film between the
//! recesses carries its cavities' oil (`theta h / 2`) into the next recess instead of
//! re-forming the film out of nothing. The recess closure is unchanged (capillary exact,
//! orifice dense Newton, [`super::closure`]), on the JFO film's recess means and unit-port
//! responses, each land solve converging its partition (warm-started from the previous
//! one). The coefficients ([`MultirecessModel::coefficients`]) compose the JFO film's
//! quasi-static responses (ports held: displacement, and velocity with the film fraction
//! frozen) with the recess balances and the recess compressibility, as for Reynolds; the
//! cavity's storage (`JfoSolution::harmonic`) is not included.
//!
//! At rest there is no Couette term: the film is the hydrostatic one, with no cavity, and
//! the closure is the Reynolds model's (two solves with the ports at `1e12` times the
//! supply), made with JFO solves.
//!
//! See docs/jfo-injection.md.

use super::closure::{close, first_port_pressure};
use super::equilibrium::{
    Linearization, MultirecessSolution, CLOSURE_TOL, MAX_CLOSURE, REST_SCALE,
};
use super::model::{MultirecessModel, DEEP_FILM};
use super::{MultirecessBearing, Operating};
use crate::error::GeometryError;
use crate::grid_spec::GridSpec;
use crate::newton::NewtonOptions;
use nalgebra::DMatrix;
use reynolds_core::grid::Field;
use reynolds_core::jfo::{Jfo, JfoInjectedSolution, JfoOptions, Supply};
use reynolds_core::{integrate, Cavitation, Edges};
use std::f64::consts::PI;

/// The mass-conserving film at a solution, and its flows (physical units).
#[derive(Debug, Clone)]
pub struct MassConservingFilm {
    /// The converged JFO film with the recess ports.
    pub film: JfoInjectedSolution,
    /// Sum of the restrictor flows into the recesses (m^3/s).
    pub supply_flow_m3_per_s: f64,
    /// Sum of the flows the recess ports deliver into the film (m^3/s): the supply flow
    /// once the recesses are closed.
    pub recess_inflow_m3_per_s: f64,
    /// Flow leaving through the two bearing ends (m^3/s).
    pub side_flow_m3_per_s: f64,
    /// The film's own imbalance (recess inflow against the end flows), relative.
    pub film_imbalance: f64,
    /// Per land segment `k` (from recess `k` to recess `k + 1` in the direction of
    /// rotation), on the grid row nearest the mid-plane: the angle (deg) of the first
    /// cavitated node and of the first full node after it (the reformation), or of the next
    /// recess's leading edge; both that edge's angle without a cavity. Angles in the land's
    /// own range, whose start lies in [0, 360).
    pub cavities_deg: Vec<[f64; 2]>,
}

/// One JFO land solve and the means the closure needs.
struct JfoLand {
    sol: JfoInjectedSolution,
    r: Vec<f64>,
    phi: Vec<Vec<f64>>,
    j: DMatrix<f64>,
}

/// Land solves and factorizations (fine grid, cold starts) of one closure.
#[derive(Debug, Clone, Copy, Default)]
struct Tally {
    solves: usize,
    fine: usize,
    coarse: usize,
}

impl Tally {
    fn add(&mut self, ls: &JfoLand) {
        self.solves += 1;
        self.fine += ls.sol.iterations();
        self.coarse += ls.sol.cold_start_factorizations();
    }
}

impl MultirecessModel {
    /// The bearing with a mass-conserving (JFO) land film: the model of
    /// [`MultirecessModel::new`] (its restrictor sizing and design as for Reynolds, on the
    /// hydrostatic film where both models agree) and the JFO solver of its grid. Use the
    /// `mass_conserving_*` methods for the statics; [`MultirecessModel::coefficients`]
    /// takes their solutions.
    pub fn new_mass_conserving(
        bearing: &MultirecessBearing,
        op: &Operating,
        spec: &GridSpec,
    ) -> Result<MultirecessModel, GeometryError> {
        let mut m = MultirecessModel::new(bearing, op, spec, Cavitation::SwiftStieber)?;
        m.jfo = Some(Jfo::new(&m.solver)?);
        Ok(m)
    }

    /// Whether the model was built by [`MultirecessModel::new_mass_conserving`].
    pub fn is_mass_conserving(&self) -> bool {
        self.jfo.is_some()
    }

    fn jfo_solver(&self) -> Result<&Jfo, GeometryError> {
        self.jfo.as_ref().ok_or_else(|| {
            GeometryError::Invalid(
                "multirecess: the model is not mass-conserving (build it with \
                 new_mass_conserving)"
                    .into(),
            )
        })
    }

    /// JFO land solve with the journal at `(x, y)`, velocity `v` (units of C per time unit;
    /// None: steady), device conductances `g` and ports held at `p`.
    fn jfo_land(
        &self,
        x: f64,
        y: f64,
        v: Option<[f64; 2]>,
        g: &[f64],
        p: &[f64],
        warm: Option<&[bool]>,
    ) -> Result<JfoLand, GeometryError> {
        let h = self.film_with(x, y, DEEP_FILM);
        let hdot = v.map(|v| {
            let [dx, dy] = self.film_derivatives();
            let comb = |a: &[f64], b: &[f64]| -> Vec<f64> {
                a.iter().zip(b).map(|(a, b)| v[0] * a + v[1] * b).collect()
            };
            Field {
                node: comb(&dx.node, &dy.node),
                face_t: comb(&dx.face_t, &dy.face_t),
                face_z: comb(&dx.face_z, &dy.face_z),
            }
        });
        let inj = self.injection(g, p);
        let sol = self.jfo_solver()?.solve_injected(
            &h,
            hdot.as_ref(),
            &Edges::ambient(),
            &Supply::flooded(),
            &inj,
            warm,
            &JfoOptions::default(),
        )?;
        let r = self.means(sol.p());
        let phi: Vec<Vec<f64>> = sol
            .port_responses()?
            .into_iter()
            .map(|r| r.pressure)
            .collect();
        let j = self.means_matrix(&phi);
        Ok(JfoLand { sol, r, phi, j })
    }

    /// The mass-conserving static solution with the journal at `(x, y)` (units of C),
    /// recesses balanced.
    pub fn mass_conserving_at_position(
        &self,
        x: f64,
        y: f64,
    ) -> Result<MultirecessSolution, GeometryError> {
        self.mc_at(x, y, None, None)
    }

    /// [`MultirecessModel::mass_conserving_at_position`] starting from the partition and
    /// ports of a nearby solution.
    pub fn mass_conserving_at_position_near(
        &self,
        x: f64,
        y: f64,
        near: &MultirecessSolution,
    ) -> Result<MultirecessSolution, GeometryError> {
        let ports = Some(near.lin.ports.as_slice()).filter(|p| !p.is_empty());
        self.mc_at(x, y, near.lin.active.as_deref(), ports)
    }

    /// The mass-conserving solution at eccentricity `eps` and attitude `attitude` (rad).
    pub fn mass_conserving_at_eccentricity(
        &self,
        eps: f64,
        attitude: f64,
    ) -> Result<MultirecessSolution, GeometryError> {
        self.mass_conserving_at_position(eps * attitude.cos(), eps * attitude.sin())
    }

    fn mc_at(
        &self,
        x: f64,
        y: f64,
        warm: Option<&[bool]>,
        ports: Option<&[f64]>,
    ) -> Result<MultirecessSolution, GeometryError> {
        if !(x.hypot(y) < 1.0) {
            return Err(GeometryError::OutsideClearance {
                target: format!("position ({x}, {y})"),
                eccentricity: x.hypot(y),
            });
        }
        let (lin, tally) = if self.running() {
            let (ls, p, tally) = self.mc_closure(x, y, None, warm, ports)?;
            (self.mc_linearization(ls, p)?, tally)
        } else {
            self.mc_rest(x, y)?
        };
        Ok(self.mc_solution(x, y, lin, tally))
    }

    /// The recess closure of a running journal at `(x, y)` with velocity `v`: land solves
    /// (each converging its partition) at the ports the closure gives, until the ports no
    /// longer move. Returns the last land solve and its ports.
    fn mc_closure(
        &self,
        x: f64,
        y: f64,
        v: Option<[f64; 2]>,
        warm: Option<&[bool]>,
        ports: Option<&[f64]>,
    ) -> Result<(JfoLand, Vec<f64>, Tally), GeometryError> {
        let g = self.device();
        let mut p = match ports {
            Some(p) if p.len() == g.len() => p.to_vec(),
            _ => vec![first_port_pressure(self, g[0]); g.len()],
        };
        let mut warm = warm.map(|w| w.to_vec());
        let mut tally = Tally::default();
        for _ in 0..MAX_CLOSURE {
            let ls = self.jfo_land(x, y, v, &g, &p, warm.as_deref())?;
            tally.add(&ls);
            let next = close(self, &ls.r, &p, &ls.j, &g)?;
            let moved = next
                .iter()
                .zip(&p)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            if moved <= CLOSURE_TOL * self.supply.abs().max(1.0) {
                return Ok((ls, p, tally));
            }
            warm = Some(ls.sol.cavitated_set().to_vec());
            p = next;
        }
        Err(GeometryError::NotConverged {
            target: format!("mass-conserving recess closure at ({x}, {y})"),
            residual: f64::NAN,
            iterations: MAX_CLOSURE,
        })
    }

    fn mc_linearization(&self, ls: JfoLand, p: Vec<f64>) -> Result<Linearization, GeometryError> {
        let dh = self.film_derivatives();
        let per = ls.sol.perturb(&[&dh[0], &dh[1]])?;
        let [a, b] = [&per[0], &per[1]];
        Ok(Linearization {
            p: ls.sol.p().to_vec(),
            disp: [a.displacement.clone(), b.displacement.clone()],
            vel: [a.velocity.clone(), b.velocity.clone()],
            phi: ls.phi,
            g_dev: self.device(),
            r: ls.r,
            active: Some(ls.sol.cavitated_set().to_vec()),
            ports: p,
            provisional: false,
        })
    }

    /// The journal at rest: the Reynolds model's two solves (ports at `REST_SCALE` times the
    /// supply, then shifted by the closed ports), here JFO solves: the Couette term is
    /// `1e-12` of the port pressures, and the hydrostatic film has no cavity.
    fn mc_rest(&self, x: f64, y: f64) -> Result<(Linearization, Tally), GeometryError> {
        let g = self.device();
        let n = g.len();
        let base = vec![REST_SCALE * self.supply; n];
        let a = self.jfo_land(x, y, None, &g, &base, None)?;
        let p = close(self, &vec![0.0; n], &vec![0.0; n], &a.j, &g)?;
        let pmax = p.iter().copied().fold(f64::MIN_POSITIVE, f64::max);
        let s = REST_SCALE * self.supply / pmax;
        let shifted: Vec<f64> = base.iter().zip(&p).map(|(b, pk)| b + s * pk).collect();
        let b = self.jfo_land(x, y, None, &g, &shifted, Some(a.sol.cavitated_set()))?;
        let mut tally = Tally::default();
        tally.add(&a);
        tally.add(&b);
        let dh = self.film_derivatives();
        let pa = a.sol.perturb(&[&dh[0], &dh[1]])?;
        let pb = b.sol.perturb(&[&dh[0], &dh[1]])?;
        let mut field = vec![0.0; self.grid().len()];
        for (pk, f) in p.iter().zip(&a.phi) {
            field.iter_mut().zip(f).for_each(|(v, fi)| *v += pk * fi);
        }
        let diff = |u: &[f64], w: &[f64]| -> Vec<f64> {
            u.iter().zip(w).map(|(x, y)| (x - y) / s).collect()
        };
        let lin = Linearization {
            r: self.means(&field),
            p: field,
            disp: [
                diff(&pb[0].displacement, &pa[0].displacement),
                diff(&pb[1].displacement, &pa[1].displacement),
            ],
            vel: [pa[0].velocity.clone(), pa[1].velocity.clone()],
            phi: a.phi,
            g_dev: g,
            active: None,
            ports: Vec::new(),
            provisional: false,
        };
        Ok((lin, tally))
    }

    fn mc_solution(&self, x: f64, y: f64, lin: Linearization, t: Tally) -> MultirecessSolution {
        let u = self.units;
        let f = integrate::force(self.grid(), &lin.p);
        let flows = lin
            .r
            .iter()
            .map(|r| self.law.flow(self.supply - r) * u.flow_m3_per_s)
            .collect();
        let friction_n = if self.running() {
            let h = self.film_with(x, y, self.bearing.depth_m / self.op.clearance_m);
            let op = &self.op;
            let tau = op.viscosity_pa_s * op.speed_rad_s * op.radius_m() / op.clearance_m;
            integrate::friction(self.grid(), &h, &lin.p) * tau * op.radius_m() * op.length_m / 2.0
        } else {
            0.0
        };
        MultirecessSolution {
            x,
            y,
            force_n: [f[0] * u.force_n, f[1] * u.force_n],
            recess_pressures_pa: lin.r.iter().map(|r| r * u.pressure_pa).collect(),
            restrictor_flows_m3_per_s: flows,
            pmax_pa: integrate::peak(&lin.p) * u.pressure_pa,
            hmin_m: (1.0 - x.hypot(y)) * u.length_m,
            friction_n,
            cavitated_fraction: self.zero_pressure_fraction(&lin.p),
            land_solves: t.solves,
            factorizations: t.fine,
            coarse_factorizations: t.coarse,
            lin,
        }
    }

    /// Fraction of the film area (off the bearing ends) at zero pressure.
    fn zero_pressure_fraction(&self, p: &[f64]) -> f64 {
        let g = self.grid();
        let (mut zero, mut all) = (0.0, 0.0);
        for j in (0..g.nz()).filter(|&j| g.z()[j].abs() < 1.0) {
            for i in 0..g.nt() {
                all += g.area(i, j);
                if p[g.idx(i, j)] <= 0.0 {
                    zero += g.area(i, j);
                }
            }
        }
        zero / all
    }
}

impl MultirecessModel {
    /// The mass-conserving equilibrium under a load `load_n` (N) along +x: Newton on the
    /// journal position with the static stiffness (recesses re-balanced) as Jacobian, every
    /// iterate a closed state (its closure started from the previous state's partition and
    /// ports moved by the linearized closure's `dP/dq`).
    pub fn mass_conserving_equilibrium(
        &self,
        load_n: f64,
        opts: &NewtonOptions,
    ) -> Result<MultirecessSolution, GeometryError> {
        let target = format!("load {load_n} N (mass-conserving)");
        let mut s = self.mass_conserving_at_position(0.0, 0.0)?;
        let mut work = (0, 0, 0);
        for _ in 0..opts.max_iterations {
            work = (
                work.0 + s.land_solves,
                work.1 + s.factorizations,
                work.2 + s.coarse_factorizations,
            );
            let res = [s.force_n[0] + load_n, s.force_n[1]];
            let rel = res[0].hypot(res[1]) / load_n.abs().max(1e-300);
            let (k, dports) = self.static_stiffness_and_ports(&s)?;
            let det = k[0][0] * k[1][1] - k[0][1] * k[1][0];
            let c = self.op.clearance_m;
            let dx = (k[1][1] * res[0] - k[0][1] * res[1]) / det / c;
            let dy = (k[0][0] * res[1] - k[1][0] * res[0]) / det / c;
            let knorm = k.iter().flatten().map(|v| v * v).sum::<f64>().sqrt();
            let settled_step = opts.tolerance * load_n.abs() / (knorm * c);
            // Converged, or at the residual's noise floor (ten times the tolerance, a step
            // that would change the force by less than the tolerance).
            if rel <= opts.tolerance
                || (rel <= 10.0 * opts.tolerance && dx.hypot(dy) <= settled_step)
            {
                (s.land_solves, s.factorizations, s.coarse_factorizations) = work;
                return Ok(s);
            }
            let mut t = 1.0;
            let mut next = None;
            for _ in 0..=opts.max_halvings {
                let (nx, ny) = (s.x + t * dx, s.y + t * dy);
                if nx.hypot(ny) <= opts.max_eccentricity {
                    let ports: Vec<f64> = if s.lin.ports.len() == dports.len() {
                        (s.lin.ports.iter().zip(&dports))
                            .map(|(p, d)| p + d[0] * t * dx + d[1] * t * dy)
                            .collect()
                    } else {
                        Vec::new()
                    };
                    let start = Some(ports.as_slice()).filter(|p| !p.is_empty());
                    next = Some(self.mc_at(nx, ny, s.lin.active.as_deref(), start)?);
                    break;
                }
                t *= 0.5;
            }
            s = next.ok_or(GeometryError::OutsideClearance {
                target: target.clone(),
                eccentricity: (s.x + dx).hypot(s.y + dy),
            })?;
        }
        Err(GeometryError::NotConverged {
            target,
            residual: (s.force_n[0] + load_n).hypot(s.force_n[1]) / load_n.abs(),
            iterations: opts.max_iterations,
        })
    }

    /// The nonlinear mass-conserving film force (N) with the journal at `(x, y)` (units of C)
    /// moving at `(vx, vy)` (m/s), the recesses re-balanced quasi-statically (the recess
    /// volume's squeeze included, its compressibility not): the force whose derivatives in
    /// position and velocity the zero-frequency coefficients of an incompressible recess
    /// are. A running journal only (at rest the model's film is the linear hydrostatic one).
    pub fn mass_conserving_force_moving(
        &self,
        x: f64,
        y: f64,
        vx: f64,
        vy: f64,
        near: Option<&MultirecessSolution>,
    ) -> Result<[f64; 2], GeometryError> {
        if !self.running() {
            return Err(GeometryError::Invalid(
                "mass_conserving_force_moving: the journal is at rest".into(),
            ));
        }
        let u = self.units;
        let v = [vx * u.time_s / u.length_m, vy * u.time_s / u.length_m];
        let warm = near.and_then(|s| s.lin.active.as_deref());
        let ports = near.map(|s| s.lin.ports.as_slice());
        let (ls, _, _) = self.mc_closure(x, y, Some(v), warm, ports)?;
        let f = ls.sol.force();
        Ok([f[0] * u.force_n, f[1] * u.force_n])
    }

    /// The mass-conserving film of a running solution, its flows and cavities (one warm
    /// land solve at the solution's ports).
    pub fn mass_conserving_film(
        &self,
        s: &MultirecessSolution,
    ) -> Result<MassConservingFilm, GeometryError> {
        if !self.running() || s.lin.ports.is_empty() {
            return Err(GeometryError::Invalid(
                "mass_conserving_film: needs a running journal's solution".into(),
            ));
        }
        let g = self.device();
        let ls = self.jfo_land(s.x, s.y, None, &g, &s.lin.ports, s.lin.active.as_deref())?;
        let mb = ls.sol.mass_balance();
        let q = self.units.flow_m3_per_s;
        Ok(MassConservingFilm {
            supply_flow_m3_per_s: s.supply_flow_m3_per_s(),
            recess_inflow_m3_per_s: mb.injected * q,
            side_flow_m3_per_s: (mb.film.side[0] + mb.film.side[1]) * q,
            film_imbalance: mb.relative_imbalance(),
            cavities_deg: self.land_cavities(&ls.sol.cavitated_nodes()),
            film: ls.sol,
        })
    }

    /// Per land segment, the cavity's start and end angles on the row nearest the
    /// mid-plane (see [`MassConservingFilm::cavities_deg`]).
    fn land_cavities(&self, cav: &[bool]) -> Vec<[f64; 2]> {
        let g = self.grid();
        let b = &self.bearing;
        let j = if g.is_half() { 0 } else { g.nz() / 2 };
        let n = b.recess_count;
        (0..n)
            .map(|k| {
                let start = (b.centre(k) + 0.5 * b.arc).rem_euclid(2.0 * PI);
                let end = start + 2.0 * PI / n as f64 - b.arc;
                // The land's nodes in the direction of rotation, at their angle in the
                // land's range.
                let mut nodes: Vec<(f64, usize)> = (0..g.nt())
                    .map(|i| (start + (g.theta()[i] - start).rem_euclid(2.0 * PI), i))
                    .filter(|&(t, _)| t > start + 1e-9 && t < end - 1e-9)
                    .collect();
                nodes.sort_by(|a, b| a.0.total_cmp(&b.0));
                let first = nodes.iter().position(|&(_, i)| cav[g.idx(i, j)]);
                let (a, e) = match first {
                    None => (end, end),
                    Some(f) => {
                        let re = nodes[f..].iter().find(|&&(_, i)| !cav[g.idx(i, j)]);
                        (nodes[f].0, re.map_or(end, |r| r.0))
                    }
                };
                [a.to_degrees(), e.to_degrees()]
            })
            .collect()
    }
}

impl MultirecessSolution {
    /// The land film's cavitation set (Swift-Stieber) or partition (JFO) per unknown of the
    /// film, None at rest: to compare the states of nearby positions.
    pub fn cavitation_set(&self) -> Option<&[bool]> {
        self.lin.active.as_deref()
    }
}
