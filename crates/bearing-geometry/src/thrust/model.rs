//! A thrust bearing's film model: one pad solved, the bearing's values from it.
//!
//! With the collar aligned every pad sees the same film, so one pad's solve serves them all:
//! the load, flows, friction and the axial coefficients are `N` times one pad's (pad-count
//! invariance per pad is then exact by construction; the tests check the pad itself).

use super::bearing::ThrustBearing;
use super::feed::{Feeds, DEEP_FILM, LIFT};
use super::film::{PadGeometry, PadState, MODES};
use super::pocket::Pocket;
use super::support::PadDynamics;
use crate::error::GeometryError;
use reynolds_core::{polar, Cavitation, Edges, Reynolds, StaticSolution};

/// Lubricant and running speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Operating {
    pub viscosity_pa_s: f64,
    pub speed_rad_s: f64,
}

impl Operating {
    /// Checked: positive viscosity, speed `>= 0` (a pad at rest carries load only through
    /// fed pockets: [`ThrustModel::units`]).
    pub fn new(viscosity_pa_s: f64, speed_rad_s: f64) -> Result<Operating, GeometryError> {
        if !(viscosity_pa_s > 0.0) || !viscosity_pa_s.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "viscosity must be positive, got {viscosity_pa_s} Pa s"
            )));
        }
        if !(speed_rad_s >= 0.0) || !speed_rad_s.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "running speed must be positive or zero, got {speed_rad_s} rad/s"
            )));
        }
        Ok(Operating {
            viscosity_pa_s,
            speed_rad_s,
        })
    }

    /// Whether the collar turns.
    pub fn running(&self) -> bool {
        self.speed_rad_s > 0.0
    }
}

/// Physical value of one solver unit at an operating point ([`super::feed`]): pressure
/// `p_u` (`mu omega R^2 / C^2` running, the largest supply pressure at rest), time
/// `t_u = mu R^2 / (p_u C^2)`, flow `q_u = p_u C^3 / mu`, force `p_u R^2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Units {
    pub pressure_pa: f64,
    pub time_s: f64,
    pub flow_m3_per_s: f64,
    pub force_n: f64,
}

/// One pad's static solution and its generalized forces.
#[derive(Debug, Clone)]
pub struct PadSolve {
    pub state: PadState,
    pub sol: StaticSolution,
    /// `Q_i = int p (dh/dq_i) dA` (dimensionless, per pad) over the film modes: load, pitch
    /// and roll moments about the pivot, collar moments in the pad's frame.
    pub q: [f64; MODES],
    /// The pad's pressure (units of `p_u`): `sol.p`, or at rest `(sol.p - rest0.p) / LIFT`.
    pub p: Vec<f64>,
    /// At rest: the solve with the ports at half `sol`'s ([`super::feed`]: `p` their
    /// difference over [`LIFT`]).
    pub rest0: Option<StaticSolution>,
    /// The fed pockets' closure (empty without).
    pub recess: Vec<Recess>,
}

/// One fed pocket at a solved state (solver units, [`super::feed`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Recess {
    /// Recess pressure (units of `p_u`).
    pub pressure: f64,
    /// Restrictor flow into the recess (solver flow units).
    pub flow: f64,
}

/// Per pad, dimensionless, over the film modes: `K_ij = -dQ_i/dq_j`, `B_ij = -dQ_i/dq'_j`
/// (`q' = dq/dtau`); columns beyond the modes asked for are NaN.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PadMatrices {
    pub k: [[f64; MODES]; MODES],
    pub b: [[f64; MODES]; MODES],
}

/// The film model of a thrust bearing on a given grid.
#[derive(Debug, Clone)]
pub struct ThrustModel {
    pub bearing: ThrustBearing,
    pub pad: PadGeometry,
    pub solver: Reynolds,
    pub cavitation: Cavitation,
    /// The fed pockets ([`super::feed`]).
    pub feeds: Feeds,
    /// With fed pockets: the pad with their physical depths (for the friction).
    pub phys: Option<PadGeometry>,
    /// The pads' pivot stiffness, mass and inertia ([`super::support`]; default rigid).
    pub dynamics: PadDynamics,
}

impl ThrustModel {
    /// The model on `nt` x `nr` nodes per pad (circumferential x radial).
    pub fn new(
        bearing: ThrustBearing,
        nt: usize,
        nr: usize,
        cavitation: Cavitation,
    ) -> Result<ThrustModel, GeometryError> {
        ThrustModel::with_pockets(bearing, &[], nt, nr, cavitation)
    }

    /// The same with `pockets` on every pad (about `nt` x `nr` nodes: the pockets' edges add
    /// their own, [`super::pocket`]).
    pub fn with_pockets(
        bearing: ThrustBearing,
        pockets: &[Pocket],
        nt: usize,
        nr: usize,
        cavitation: Cavitation,
    ) -> Result<ThrustModel, GeometryError> {
        let c = bearing.film_scale_m();
        let solved: Vec<Pocket> = pockets
            .iter()
            .map(|p| match p.feed {
                Some(_) => Pocket {
                    depth_m: p.depth_m + DEEP_FILM * c,
                    ..*p
                },
                None => *p,
            })
            .collect();
        let pad = PadGeometry::new(&bearing, &solved, nt, nr)?;
        let feeds = Feeds::new(pockets, bearing.arc_rad, &pad.grid, &pad.map)?;
        let phys = match feeds.is_empty() {
            true => None,
            false => Some(PadGeometry::new(&bearing, pockets, nt, nr)?),
        };
        let solver = Reynolds::polar(pad.grid.clone(), pad.map)?;
        let mut model = ThrustModel {
            bearing,
            pad,
            solver,
            cavitation,
            feeds,
            phys,
            dynamics: PadDynamics::default(),
        };
        model.size_design_restrictors()?;
        Ok(model)
    }

    /// The same model with the pads' pivot stiffness, mass and inertia (tilting pads only).
    pub fn with_dynamics(mut self, d: PadDynamics) -> Result<ThrustModel, GeometryError> {
        if self.free_dofs().is_empty() && d != PadDynamics::default() {
            return Err(GeometryError::Invalid(
                "pivot stiffness, pad mass and inertia are for tilting pads".into(),
            ));
        }
        self.dynamics = d;
        Ok(self)
    }

    /// The solver units at `op` (NaN at rest without fed pockets: no load then).
    pub fn units(&self, op: &Operating) -> Units {
        let (r, c, mu) = (self.bearing.outer_m, self.c(), op.viscosity_pa_s);
        let p = if op.running() {
            mu * op.speed_rad_s * r * r / (c * c)
        } else if !self.feeds.is_empty() {
            self.feeds.max_supply_pa()
        } else {
            f64::NAN
        };
        Units {
            pressure_pa: p,
            time_s: mu * r * r / (p * c * c),
            flow_m3_per_s: p * c.powi(3) / mu,
            force_n: p * r * r,
        }
    }

    /// Refuse a pad at rest without fed pockets.
    pub fn check_operating(&self, op: &Operating) -> Result<(), GeometryError> {
        if !op.running() && self.feeds.is_empty() {
            return Err(GeometryError::Invalid(
                "a thrust pad at rest carries load only through fed pockets (give a pocket \
                 supply-pressure-pa and restrictor, or a positive speed)"
                    .into(),
            ));
        }
        Ok(())
    }

    /// Reference film `C` (m).
    pub fn c(&self) -> f64 {
        self.bearing.film_scale_m()
    }

    /// Force unit `p_u R^2` (N; `mu omega R^4 / C^2` running).
    pub fn force_unit(&self, op: &Operating) -> f64 {
        self.units(op).force_n
    }

    /// Pressure unit `p_u` (Pa; `mu omega R^2 / C^2` running).
    pub fn pressure_unit(&self, op: &Operating) -> f64 {
        self.units(op).pressure_pa
    }

    /// Solve one pad in state `st` at `op` (warm-started from an active set); fed pockets
    /// closed by their restrictors ([`super::feed`]).
    pub fn solve_pad(
        &self,
        st: &PadState,
        warm: Option<&[bool]>,
        op: &Operating,
    ) -> Result<PadSolve, GeometryError> {
        self.check_operating(op)?;
        let h = self.pad.film(st);
        if let Some(m) = h
            .node
            .iter()
            .chain(&h.face_t)
            .chain(&h.face_z)
            .copied()
            .reduce(f64::min)
        {
            if !(m > 0.0) {
                return Err(GeometryError::Invalid(format!(
                    "the collar touches the pad (film {:.3e} m)",
                    m * self.c()
                )));
            }
        }
        if !self.feeds.is_empty() {
            return self.solve_fed(st, &h, warm, op);
        }
        let sol = self
            .solver
            .solve(&h, self.cavitation, &Edges::ambient(), warm)?;
        let q = self.generalized(&sol.p);
        Ok(PadSolve {
            state: *st,
            p: sol.p.clone(),
            sol,
            q,
            rest0: None,
            recess: Vec::new(),
        })
    }

    /// `int f (dh/dq_i) dA` for a pressure-like field `f`, every film mode.
    fn generalized(&self, f: &[f64]) -> [f64; MODES] {
        self.pad.generalized(f)
    }

    /// The pad's stiffness and damping over the film modes, from the perturbation solves
    /// on the converged factorization: the responses to the first `n` modes (columns), the
    /// forces of all modes (rows).
    pub fn matrices(&self, ps: &PadSolve, n: usize) -> Result<PadMatrices, GeometryError> {
        let h = ps.sol.film();
        let modes: Vec<_> = (0..n.min(MODES))
            .map(|k| self.pad.mode(k, &ps.state, h))
            .collect();
        let refs: Vec<&_> = modes.iter().collect();
        let mut resp = polar::perturb(&ps.sol, &self.pad.map, &refs)?;
        if let Some(s0) = &ps.rest0 {
            // At rest: the responses of the hydrostatic part only ([`super::feed`]).
            let r0 = polar::perturb(s0, &self.pad.map, &refs)?;
            for (r, z) in resp.iter_mut().zip(&r0) {
                r.displacement
                    .iter_mut()
                    .zip(&z.displacement)
                    .for_each(|(a, b)| *a = (*a - b) / LIFT);
            }
        }
        let mut m = PadMatrices {
            k: [[f64::NAN; MODES]; MODES],
            b: [[f64::NAN; MODES]; MODES],
        };
        for (j, r) in resp.iter().enumerate() {
            let qk = self.generalized(&r.displacement);
            let qb = self.generalized(&r.velocity);
            for i in 0..MODES {
                m.k[i][j] = -qk[i];
                m.b[i][j] = -qb[i];
            }
        }
        Ok(m)
    }

    /// The bearing's values at a solved pad state. Each flow and the friction torque is its
    /// Couette part (scaled by the speed) plus its pressure part (scaled by `p_u`), so that
    /// at rest only the hydrostatic flow remains.
    pub fn outputs(&self, ps: &PadSolve, op: &Operating) -> Outputs {
        let (g, map) = (&self.pad.grid, &self.pad.map);
        let h = ps.sol.film();
        let p = &ps.p;
        let zero = vec![0.0; p.len()];
        let n = self.bearing.pads as f64;
        let c = self.c();
        let r = self.bearing.outer_m;
        let w = op.speed_rad_s;
        let u = self.units(op);
        let split = |f: &dyn Fn(&[f64]) -> f64, couette_unit: f64, pressure_unit: f64| {
            let cu = f(&zero);
            let pr = f(p) - cu;
            cu * couette_unit + pr * pressure_unit
        };
        let flow = |f: &dyn Fn(&[f64]) -> f64| n * split(f, w * r * r * c, u.flow_m3_per_s);
        let hf = match &self.phys {
            Some(pad) => pad.film(&ps.state),
            None => h.clone(),
        };
        let torque = n * split(
            &|q| polar::friction_torque(g, map, &hf, q),
            op.viscosity_pa_s * w * r.powi(4) / c,
            u.pressure_pa * c * r * r,
        );
        let last = g.n_theta_faces() - 1;
        let radial = |k: usize| flow(&|q| polar::radial_flows(g, map, h, q)[k]);
        let hmin = h.node.iter().copied().fold(f64::INFINITY, f64::min);
        let q_solver = u.flow_m3_per_s * map.half_width();
        Outputs {
            load_n: n * ps.q[0] * u.force_n,
            hmin_m: hmin * c,
            hpivot_m: ps.state.h_pivot * c,
            pitch_rad: ps.state.pitch * c / r,
            roll_rad: ps.state.roll * c / r,
            pmax_pa: reynolds_core::integrate::peak(p) * u.pressure_pa,
            friction_torque_nm: torque,
            friction_power_w: torque * w,
            flow_in_m3_per_s: flow(&|q| polar::theta_flow(g, map, h, q, 0)),
            flow_trailing_m3_per_s: flow(&|q| polar::theta_flow(g, map, h, q, last)),
            flow_inner_m3_per_s: radial(0),
            flow_outer_m3_per_s: radial(1),
            flow_supply_m3_per_s: n * ps.recess.iter().map(|x| x.flow).sum::<f64>() * q_solver,
            pocket_pressure_pa: ps
                .recess
                .iter()
                .map(|x| x.pressure * u.pressure_pa)
                .fold(f64::NAN, f64::max),
        }
    }
}

/// A solved thrust bearing's static values (SI; flows positive out of the pads except
/// `flow_in`, the flow entering at the leading edges).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outputs {
    pub load_n: f64,
    pub hmin_m: f64,
    /// Film at the pivot (tilting pads) or on the land (fixed pads).
    pub hpivot_m: f64,
    pub pitch_rad: f64,
    pub roll_rad: f64,
    pub pmax_pa: f64,
    pub friction_torque_nm: f64,
    pub friction_power_w: f64,
    pub flow_in_m3_per_s: f64,
    pub flow_trailing_m3_per_s: f64,
    pub flow_inner_m3_per_s: f64,
    pub flow_outer_m3_per_s: f64,
    /// Flow through the restrictors of the fed pockets, all pads (0 without).
    pub flow_supply_m3_per_s: f64,
    /// The highest fed-pocket pressure (NaN without fed pockets).
    pub pocket_pressure_pa: f64,
}
