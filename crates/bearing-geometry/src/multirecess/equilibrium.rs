//! Static solves of the multirecess bearing: the recess closure at a journal position, and
//! the journal's equilibrium for a prescribed eccentricity and attitude or a load.
//!
//! # Recess closure
//!
//! With the ports held at `P` (see [`super::model`]) and the land's cavitation set fixed, the
//! recess pressures are affine in the port pressures: `r(P) = r0 + J (P - P0)`, with `J_kj` the
//! mean over recess `k` of the film's response to a unit pressure at port `j`
//! (`StaticSolution::port_responses`: triangular solves with the existing factorization).
//! The balance of recess `k`, device flow = restrictor flow,
//!
//! ```text
//! g_k (P_k - r_k(P)) = Q_R(P_s - r_k(P))
//! ```
//!
//! is then a small dense system in `P`, linear for capillaries (with `g_k = g_c`,
//! `P_k = P_s` solves it exactly, so one land solve suffices) and solved by dense Newton for
//! orifices. The land is solved again at the new `P` until the port pressures no longer move
//! and the cavitation set has settled: after a cold first solve (its set settled, started
//! from the coarse grids), or from a warm start, each land solve is one active-set step (one
//! factorization), so that the set and the port pressures settle together.
//!
//! # Journal at rest
//!
//! Without rotation there is no Couette term and the land problem is linear with no
//! cavitation (the recess pressures are positive and the land pressure is their harmonic
//! extension): `p = sum_j P_j phi_j`. reynolds-core always includes the Couette term, so the
//! responses come from solves with the ports at `L = 1e12` times the supply (Gumbel): the
//! unit-port responses `phi_j` do not depend on the Couette term, and the displacement
//! responses of the hydrostatic field are the difference of two such solves whose port
//! pressures differ by `L P / max P` (the Couette parts cancel). Nodes where `L phi` is
//! smaller than the Couette pressure (relative pressure below ~1e-12) are dropped by Gumbel.

use super::closure;
use super::model::MultirecessModel;
use super::restrictor::Law;
use crate::error::GeometryError;
use crate::newton::NewtonOptions;
use nalgebra::{DMatrix, DVector};
use reynolds_core::{integrate, Cavitation, Edges, LcpOptions, StaticSolution};

/// Port scale of the solves of a journal at rest.
pub(crate) const REST_SCALE: f64 = 1e12;
/// Most land solves (active-set steps) of one recess closure.
pub(crate) const MAX_CLOSURE: usize = 60;
/// Relative change of the port pressures at which the closure stops.
/// (The affine prediction is exact for a fixed cavitation set up to the round-off of the
/// deep-film operator, ~1e-10.)
pub(crate) const CLOSURE_TOL: f64 = 1e-9;

/// Relative force residual of a load equilibrium below which its Newton steps go to
/// settled states (above: provisional, one land solve each).
const SETTLED_STEPS_BELOW: f64 = 1e-3;

/// Largest relative residual, in multiples of the Newton tolerance, at which a settled
/// state is accepted when its Newton step would change the force by less than the
/// tolerance: the residual of settled states has a noise floor of a few 1e-9 (the settled
/// land solves' round-off, observed 1e-9 to 5e-9 at the orifice benchmark point), at the
/// default tolerance 1e-9, where the iteration otherwise wanders by such steps until a
/// lucky state (observed up to 25 iterations).
const NOISE_FLOOR_BELOW: f64 = 10.0;

/// The static solution at one journal position (physical units unless said otherwise).
#[derive(Debug, Clone)]
pub struct MultirecessSolution {
    /// Journal centre (units of C), x along the load, y horizontal.
    pub x: f64,
    pub y: f64,
    /// Film force on the journal `[Fx, Fy]` (N).
    pub force_n: [f64; 2],
    /// Pressure of each recess (Pa).
    pub recess_pressures_pa: Vec<f64>,
    /// Flow through each restrictor into its recess (m^3/s).
    pub restrictor_flows_m3_per_s: Vec<f64>,
    /// Largest film pressure (Pa).
    pub pmax_pa: f64,
    /// Smallest film thickness (m).
    pub hmin_m: f64,
    /// Friction force on the journal surface (N): Couette shear `mu U / h` everywhere (with
    /// the recess depth over the recesses) plus the Poiseuille term on the lands; 0 at rest.
    pub friction_n: f64,
    /// Fraction of the film area (control volumes off the bearing ends) at zero pressure:
    /// the cavitated zone.
    pub cavitated_fraction: f64,
    /// Land solves (static problems with ports held; after the first, one active-set step
    /// each) the closure needed; of a load equilibrium, every closure of its Newton
    /// iteration (likewise the factorization counts).
    pub land_solves: usize,
    /// Sparse factorizations of the film operator those solves performed on the film's grid
    /// (active-set iterations included).
    pub factorizations: usize,
    /// Factorizations of the coarser grids that found the starting cavitation sets.
    pub coarse_factorizations: usize,
    /// Active-set steps of those solves made on an existing factorization by a correction
    /// of the few changed nodes instead of a new factorization (reynolds-core's
    /// `LcpOptions::max_set_update`).
    pub set_updates: usize,
    pub(crate) lin: Linearization,
}

/// The responses the coefficients combine (solver units, node fields).
#[derive(Debug, Clone)]
pub(crate) struct Linearization {
    pub p: Vec<f64>,
    pub disp: [Vec<f64>; 2],
    pub vel: [Vec<f64>; 2],
    pub phi: Vec<Vec<f64>>,
    pub g_dev: Vec<f64>,
    pub r: Vec<f64>,
    pub active: Option<Vec<bool>>,
    /// The port pressures that close the recesses (solver units; empty at rest): a start
    /// for the closure of a nearby position.
    pub ports: Vec<f64>,
    /// An intermediate state of a load equilibrium's Newton iteration: one land solve (one
    /// active-set step) and the closure exact for that set, its cavitation set not checked
    /// ([`MultirecessModel::equilibrium`] settles the last iterate).
    pub provisional: bool,
}

impl MultirecessSolution {
    /// Eccentricity e/C.
    pub fn eccentricity(&self) -> f64 {
        self.x.hypot(self.y)
    }

    /// Attitude angle (rad) from the load line to the line of centres, in the direction of
    /// rotation.
    pub fn attitude(&self) -> f64 {
        self.y.atan2(self.x)
    }

    /// Total flow from the supply (m^3/s).
    pub fn supply_flow_m3_per_s(&self) -> f64 {
        self.restrictor_flows_m3_per_s.iter().sum()
    }
}

/// Land solves and factorizations (fine grid, coarse grids) of one closure.
#[derive(Debug, Clone, Copy, Default)]
struct Tally {
    solves: usize,
    fine: usize,
    coarse: usize,
    updates: usize,
}

impl Tally {
    fn add(&mut self, ls: &LandSolve) {
        self.solves += 1;
        self.fine += ls.facts.0;
        self.coarse += ls.facts.1;
        self.updates += ls.facts.2;
    }
}

/// One land solve: the factorized static solution and the means the closure needs.
pub(crate) struct LandSolve {
    pub sol: StaticSolution,
    /// (fine, coarse) factorizations and set updates.
    pub facts: (usize, usize, usize),
    pub r: Vec<f64>,
    pub phi: Vec<Vec<f64>>,
    pub j: DMatrix<f64>,
}

impl MultirecessModel {
    /// Device conductances: the restrictor's own (capillary), its tangent at the centred
    /// drop `(1 - beta) P_s` (orifice).
    pub(crate) fn device(&self) -> Vec<f64> {
        let g = match self.law {
            Law::Linear { g } => g,
            Law::Sqrt { .. } => self
                .law
                .conductance(closure::reference_drop(self), self.pressure_scale()),
        };
        vec![g; self.recess.len()]
    }

    pub(crate) fn land_solve(
        &self,
        x: f64,
        y: f64,
        g: &[f64],
        p: &[f64],
        cav: Cavitation,
        warm: Option<&[bool]>,
    ) -> Result<LandSolve, GeometryError> {
        // Swift-Stieber (running) solves refined, as the closure's (`running_closure`), so
        // that a prescribed-pressure solve (`lands_at`) sees the same film to round-off.
        let opts = LcpOptions {
            refine: cav == Cavitation::SwiftStieber,
            ..LcpOptions::default()
        };
        self.land_solve_with(x, y, g, p, cav, warm, &opts, None)
    }

    /// [`MultirecessModel::land_solve`] with explicit active-set options; with `prev` (a
    /// land solve at the same position) on its film and from its factorization.
    #[allow(clippy::too_many_arguments)]
    fn land_solve_with(
        &self,
        x: f64,
        y: f64,
        g: &[f64],
        p: &[f64],
        cav: Cavitation,
        warm: Option<&[bool]>,
        opts: &LcpOptions,
        prev: Option<&StaticSolution>,
    ) -> Result<LandSolve, GeometryError> {
        let inj = self.injection(g, p);
        let e = Edges::ambient();
        let sol = match prev {
            Some(prev) => self
                .solver
                .resolve_injected(prev, &e, Some(&inj), warm, opts)?,
            None => {
                let h = self.film_with(x, y, super::model::DEEP_FILM);
                self.solver
                    .solve_injected(&h, cav, &e, Some(&inj), warm, opts)?
            }
        };
        let r = self.means(&sol.p);
        let phi = sol.port_responses()?;
        let j = self.means_matrix(&phi);
        let facts = (
            sol.factorizations,
            sol.coarse_factorizations,
            sol.set_updates,
        );
        Ok(LandSolve {
            sol,
            facts,
            r,
            phi,
            j,
        })
    }

    /// Land conductance of one recess of the centred film in solver units (flow per unit
    /// pressure of every recess), from the unit-port responses.
    pub(crate) fn centred_land_conductance(&self) -> Result<f64, GeometryError> {
        let n = self.recess.len();
        let g = vec![1.0; n];
        let ports = vec![REST_SCALE; n];
        let ls = self.land_solve(0.0, 0.0, &g, &ports, Cavitation::Gumbel, None)?;
        let ones = DVector::from_element(n, 1.0);
        let p =
            ls.j.clone()
                .lu()
                .solve(&ones)
                .ok_or_else(|| singular("J"))?;
        Ok(p.iter().map(|pk| pk - 1.0).sum::<f64>() / n as f64)
    }
}

impl MultirecessModel {}

/// Where a closure starts: a cavitation set and port pressures (solver units) of a nearby
/// state.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Start<'a> {
    pub warm: Option<&'a [bool]>,
    pub ports: Option<&'a [f64]>,
}

/// Ports `P + dP/dx dx + dP/dy dy` (`dports[k] = [dP_k/dx, dP_k/dy]`); empty if `ports` is.
fn predicted(ports: &[f64], dports: &[[f64; 2]], dx: f64, dy: f64) -> Vec<f64> {
    if ports.len() != dports.len() {
        return Vec::new();
    }
    ports
        .iter()
        .zip(dports)
        .map(|(p, d)| p + d[0] * dx + d[1] * dy)
        .collect()
}

fn singular(what: &str) -> GeometryError {
    GeometryError::Invalid(format!("recess closure: singular {what} matrix"))
}

fn sub_scaled(a: &[f64], b: &[f64], s: f64) -> Vec<f64> {
    a.iter().zip(b).map(|(x, y)| (x - y) * s).collect()
}

impl MultirecessModel {
    /// The static solution with the journal at `(x, y)` (units of C), recesses balanced.
    pub fn at_position(&self, x: f64, y: f64) -> Result<MultirecessSolution, GeometryError> {
        self.at_position_warm(x, y, None)
    }

    /// [`MultirecessModel::at_position`] starting from the cavitation set of a nearby
    /// solution (fewer active-set iterations along a sweep).
    pub fn at_position_near(
        &self,
        x: f64,
        y: f64,
        near: &MultirecessSolution,
    ) -> Result<MultirecessSolution, GeometryError> {
        let start = Start {
            warm: near.lin.active.as_deref(),
            ports: Some(&near.lin.ports)
                .filter(|p| !p.is_empty())
                .map(|p| p.as_slice()),
        };
        self.at_position_with(x, y, start, true)
    }

    /// [`MultirecessModel::at_position`] with a cavitation set to start from.
    pub(crate) fn at_position_warm(
        &self,
        x: f64,
        y: f64,
        warm: Option<&[bool]>,
    ) -> Result<MultirecessSolution, GeometryError> {
        self.at_position_with(x, y, Start { warm, ports: None }, true)
    }

    /// [`MultirecessModel::at_position_warm`]; without `settle` a running journal's closure
    /// stops after its first land solve with the state that solve's set predicts
    /// (`Linearization::provisional`).
    fn at_position_with(
        &self,
        x: f64,
        y: f64,
        start: Start,
        settle: bool,
    ) -> Result<MultirecessSolution, GeometryError> {
        if !(x.hypot(y) < 1.0) {
            return Err(GeometryError::OutsideClearance {
                target: format!("position ({x}, {y})"),
                eccentricity: x.hypot(y),
            });
        }
        let (lin, tally) = if self.running() {
            self.running_closure(x, y, start, settle)?
        } else {
            self.rest_closure(x, y)?
        };
        Ok(self.solution(x, y, lin, tally))
    }

    fn running_closure(
        &self,
        x: f64,
        y: f64,
        start: Start,
        settle: bool,
    ) -> Result<(Linearization, Tally), GeometryError> {
        let g = self.device();
        let warm = start.warm;
        let mut p = match start.ports {
            Some(p) if p.len() == g.len() => p.to_vec(),
            _ => vec![closure::first_port_pressure(self, g[0]); g.len()],
        };
        let mut tally = Tally::default();
        let cold_start = warm.is_none();
        let mut warm: Option<Vec<bool>> = warm.map(|w| w.to_vec());
        // Without a warm start the first solve settles its cavitation set (started from the
        // coarse grids' set); otherwise, and after it, one active-set step per closure step,
        // so that the set and the port pressures settle together (one factorization each).
        // Refined solves: without, the force carries a round-off noise of ~1e-9 of the load
        // (the deep film's conductance contrast with the held ports), at the load Newton's
        // default tolerance.
        // An active-set step whose set is within 16 nodes of a factored one at the same
        // position is solved on that factorization (exact; reynolds-core's set update).
        let settle_set = LcpOptions {
            refine: true,
            max_set_update: reynolds_core::DEFAULT_SET_UPDATE,
            ..LcpOptions::default()
        };
        let step = LcpOptions {
            max_iterations: 1,
            return_unsettled: true,
            ..settle_set
        };
        let mut prev: Option<StaticSolution> = None;
        for it in 0..MAX_CLOSURE {
            let opts = if it == 0 && cold_start {
                settle_set
            } else {
                step
            };
            let (cav, w) = (self.cavitation, warm.as_deref());
            let ls = self.land_solve_with(x, y, &g, &p, cav, w, &opts, prev.as_ref())?;
            tally.add(&ls);
            let next = closure::close(self, &ls.r, &p, &ls.j, &g)?;
            let moved = next
                .iter()
                .zip(&p)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            let closed = ls.sol.settled && moved <= CLOSURE_TOL * self.supply.abs().max(1.0);
            if closed || !settle {
                let lin = self.linearization(ls, &p, &next, g, !closed)?;
                return Ok((lin, tally));
            }
            p = next;
            warm = Some(ls.sol.active_set().to_vec());
            prev = Some(ls.sol);
        }
        Err(GeometryError::NotConverged {
            target: format!("recess closure at ({x}, {y})"),
            residual: f64::NAN,
            iterations: MAX_CLOSURE,
        })
    }

    /// The state of a land solve at port pressures `p` moved to `next` along its unit-port
    /// responses (exact for its cavitation set), with its perturbations.
    fn linearization(
        &self,
        ls: LandSolve,
        p: &[f64],
        next: &[f64],
        g: Vec<f64>,
        provisional: bool,
    ) -> Result<Linearization, GeometryError> {
        let dh = self.film_derivatives();
        let per = ls.sol.perturb(&[&dh[0], &dh[1]])?;
        let mut field = ls.sol.p.clone();
        let mut r = ls.r.clone();
        // A closed state is moved too: by at most the closure tolerance, so that its recess
        // balances hold to round-off instead of to `CLOSURE_TOL` (without it the force of a
        // settled state carried a noise of that order, ~1e-9 of the load, which cost the
        // load Newton two more positions at the default tolerance).
        {
            let dp: Vec<f64> = next.iter().zip(p).map(|(a, b)| a - b).collect();
            for (phi, d) in ls.phi.iter().zip(&dp) {
                for (f, v) in field.iter_mut().zip(phi) {
                    *f += d * v;
                }
            }
            for (k, rk) in r.iter_mut().enumerate() {
                *rk += (0..dp.len()).map(|j| ls.j[(k, j)] * dp[j]).sum::<f64>();
            }
        }
        Ok(Linearization {
            p: field,
            disp: [per[0].displacement.clone(), per[1].displacement.clone()],
            vel: [per[0].velocity.clone(), per[1].velocity.clone()],
            phi: ls.phi,
            g_dev: g,
            r,
            active: Some(ls.sol.active_set().to_vec()),
            ports: next.to_vec(),
            provisional,
        })
    }

    fn rest_closure(&self, x: f64, y: f64) -> Result<(Linearization, Tally), GeometryError> {
        let g = self.device();
        let n = g.len();
        let base = vec![REST_SCALE * self.supply; n];
        let a = self.land_solve(x, y, &g, &base, Cavitation::Gumbel, None)?;
        let p = closure::close(self, &vec![0.0; n], &vec![0.0; n], &a.j, &g)?;
        let pmax = p.iter().copied().fold(f64::MIN_POSITIVE, f64::max);
        let s = REST_SCALE * self.supply / pmax;
        let shifted: Vec<f64> = base.iter().zip(&p).map(|(b, pk)| b + s * pk).collect();
        let b = self.land_solve(x, y, &g, &shifted, Cavitation::Gumbel, None)?;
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
        let r = self.means(&field);
        let lin = Linearization {
            p: field,
            disp: [
                sub_scaled(&pb[0].displacement, &pa[0].displacement, 1.0 / s),
                sub_scaled(&pb[1].displacement, &pa[1].displacement, 1.0 / s),
            ],
            vel: [pa[0].velocity.clone(), pa[1].velocity.clone()],
            phi: a.phi,
            g_dev: g,
            r,
            active: None,
            ports: Vec::new(),
            provisional: false,
        };
        Ok((lin, tally))
    }

    fn solution(&self, x: f64, y: f64, lin: Linearization, tally: Tally) -> MultirecessSolution {
        let u = self.units;
        let grid = self.grid();
        let f = integrate::force(grid, &lin.p);
        let flows = lin
            .r
            .iter()
            .map(|r| self.law.flow(self.supply - r) * u.flow_m3_per_s)
            .collect();
        MultirecessSolution {
            x,
            y,
            force_n: [f[0] * u.force_n, f[1] * u.force_n],
            recess_pressures_pa: lin.r.iter().map(|r| r * u.pressure_pa).collect(),
            restrictor_flows_m3_per_s: flows,
            pmax_pa: integrate::peak(&lin.p) * u.pressure_pa,
            hmin_m: (1.0 - x.hypot(y)) * u.length_m,
            friction_n: self.friction(x, y, &lin.p),
            cavitated_fraction: self.cavitated_fraction(&lin.p),
            land_solves: tally.solves,
            factorizations: tally.fine,
            coarse_factorizations: tally.coarse,
            set_updates: tally.updates,
            lin,
        }
    }

    fn cavitated_fraction(&self, p: &[f64]) -> f64 {
        let g = self.grid();
        let (mut zero, mut all) = (0.0, 0.0);
        for j in 0..g.nz() {
            if g.z()[j].abs() >= 1.0 {
                continue;
            }
            for i in 0..g.nt() {
                let a = g.area(i, j);
                all += a;
                if p[g.idx(i, j)] <= 0.0 {
                    zero += a;
                }
            }
        }
        zero / all
    }

    /// Friction force (N): see [`MultirecessSolution::friction_n`].
    fn friction(&self, x: f64, y: f64, p: &[f64]) -> f64 {
        if !self.running() {
            return 0.0;
        }
        let depth = self.bearing.depth_m / self.op.clearance_m;
        let h = self.film_with(x, y, depth);
        let op = &self.op;
        let tau_unit = op.viscosity_pa_s * op.speed_rad_s * op.radius_m() / op.clearance_m;
        integrate::friction(self.grid(), &h, p) * tau_unit * op.radius_m() * op.length_m / 2.0
    }

    /// The solution at eccentricity `eps` and attitude `attitude` (rad, from x in the
    /// direction of rotation).
    pub fn at_eccentricity(
        &self,
        eps: f64,
        attitude: f64,
    ) -> Result<MultirecessSolution, GeometryError> {
        self.at_position(eps * attitude.cos(), eps * attitude.sin())
    }

    /// The journal's equilibrium under a load `load_n` (N) along +x: Newton on the journal
    /// position with the static stiffness (recesses re-balanced) as Jacobian.
    pub fn equilibrium(
        &self,
        load_n: f64,
        opts: &NewtonOptions,
    ) -> Result<MultirecessSolution, GeometryError> {
        let target = format!("load {load_n} N");
        let mut s = self.at_position(0.0, 0.0)?;
        // Work of every closure of the Newton iteration, reported with the solution.
        let mut work = (0, 0, 0, 0);
        for it in 0..opts.max_iterations {
            work = (
                work.0 + s.land_solves,
                work.1 + s.factorizations,
                work.2 + s.coarse_factorizations,
                work.3 + s.set_updates,
            );
            let res = [s.force_n[0] + load_n, s.force_n[1]];
            let rel = res[0].hypot(res[1]) / load_n.abs().max(1e-300);
            if rel <= opts.tolerance {
                if s.lin.provisional {
                    // Converged on a provisional state: settle its set and closure here
                    // and test again.
                    let start = Start {
                        warm: s.lin.active.as_deref(),
                        ports: Some(&s.lin.ports),
                    };
                    s = self.at_position_with(s.x, s.y, start, true)?;
                    continue;
                }
                (
                    s.land_solves,
                    s.factorizations,
                    s.coarse_factorizations,
                    s.set_updates,
                ) = work;
                return Ok(s);
            }
            // Provisional steps far from the solution only: the last steps are taken
            // between settled states, so that the answer does not depend on where the
            // provisional path happened to stop.
            let settle = rel <= SETTLED_STEPS_BELOW;
            let (k, dports) = self.static_stiffness_and_ports(&s)?;
            let det = k[0][0] * k[1][1] - k[0][1] * k[1][0];
            let c = self.op.clearance_m;
            let dx = (k[1][1] * res[0] - k[0][1] * res[1]) / det / c;
            let dy = (k[0][0] * res[1] - k[1][0] * res[0]) / det / c;
            // The step that changes the force by the tolerance (units of C).
            let knorm = k.iter().flatten().map(|v| v * v).sum::<f64>().sqrt();
            let settled_step = opts.tolerance * load_n.abs() / (knorm * c);
            if !s.lin.provisional
                && rel <= NOISE_FLOOR_BELOW * opts.tolerance
                && dx.hypot(dy) <= settled_step
            {
                // The position is settled to the force residual's noise floor.
                (
                    s.land_solves,
                    s.factorizations,
                    s.coarse_factorizations,
                    s.set_updates,
                ) = work;
                return Ok(s);
            }
            let mut t = 1.0;
            let mut next = None;
            for _ in 0..=opts.max_halvings {
                let (nx, ny) = (s.x + t * dx, s.y + t * dy);
                if nx.hypot(ny) <= opts.max_eccentricity {
                    // The closure starts from the ports predicted by the linearized
                    // closure (exact to second order in the step): near the solution one
                    // land solve closes it.
                    let ports = predicted(&s.lin.ports, &dports, t * dx, t * dy);
                    let start = Start {
                        warm: s.lin.active.as_deref(),
                        ports: Some(&ports).filter(|p| !p.is_empty()).map(|p| p.as_slice()),
                    };
                    next = Some(self.at_position_with(nx, ny, start, settle)?);
                    break;
                }
                t *= 0.5;
            }
            s = next.ok_or(GeometryError::OutsideClearance {
                target: target.clone(),
                eccentricity: (s.x + dx).hypot(s.y + dy),
            })?;
            if it + 1 == opts.max_iterations {
                break;
            }
        }
        Err(GeometryError::NotConverged {
            target,
            residual: (s.force_n[0] + load_n).hypot(s.force_n[1]) / load_n.abs(),
            iterations: opts.max_iterations,
        })
    }
}
