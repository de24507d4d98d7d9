//! A thrust bearing's film model: one pad solved, the bearing's values from it.
//!
//! With the collar aligned every pad sees the same film, so one pad's solve serves them all:
//! the load, flows, friction and the axial coefficients are `N` times one pad's (pad-count
//! invariance per pad is then exact by construction; the tests check the pad itself).

use super::bearing::ThrustBearing;
use super::film::{PadGeometry, PadState, MODES};
use super::pocket::Pocket;
use crate::error::GeometryError;
use reynolds_core::{polar, Cavitation, Edges, Reynolds, StaticSolution};

/// Lubricant and running speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Operating {
    pub viscosity_pa_s: f64,
    pub speed_rad_s: f64,
}

impl Operating {
    /// Checked: positive viscosity and speed (a pad without speed carries no load; jacking
    /// is not modelled yet).
    pub fn new(viscosity_pa_s: f64, speed_rad_s: f64) -> Result<Operating, GeometryError> {
        if !(viscosity_pa_s > 0.0) || !viscosity_pa_s.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "viscosity must be positive, got {viscosity_pa_s} Pa s"
            )));
        }
        if !(speed_rad_s > 0.0) || !speed_rad_s.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "running speed must be positive, got {speed_rad_s} rad/s"
            )));
        }
        Ok(Operating {
            viscosity_pa_s,
            speed_rad_s,
        })
    }
}

/// One pad's static solution and its generalized forces.
#[derive(Debug, Clone)]
pub struct PadSolve {
    pub state: PadState,
    pub sol: StaticSolution,
    /// `Q_i = int p (dh/dq_i) dA` (dimensionless, per pad) over the film modes: load, pitch
    /// and roll moments about the pivot, collar moments in the pad's frame.
    pub q: [f64; MODES],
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
        let pad = PadGeometry::new(&bearing, pockets, nt, nr)?;
        let solver = Reynolds::polar(pad.grid.clone(), pad.map)?;
        Ok(ThrustModel {
            bearing,
            pad,
            solver,
            cavitation,
        })
    }

    /// Reference film `C` (m).
    pub fn c(&self) -> f64 {
        self.bearing.film_scale_m()
    }

    /// Force unit `mu omega R^4 / C^2` (N).
    pub fn force_unit(&self, op: &Operating) -> f64 {
        let r = self.bearing.outer_m;
        op.viscosity_pa_s * op.speed_rad_s * r.powi(4) / (self.c() * self.c())
    }

    /// Pressure unit `mu omega R^2 / C^2` (Pa).
    pub fn pressure_unit(&self, op: &Operating) -> f64 {
        let r = self.bearing.outer_m;
        op.viscosity_pa_s * op.speed_rad_s * r * r / (self.c() * self.c())
    }

    /// Solve one pad in state `st` (warm-started from an active set).
    pub fn solve_pad(
        &self,
        st: &PadState,
        warm: Option<&[bool]>,
    ) -> Result<PadSolve, GeometryError> {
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
        let sol = self
            .solver
            .solve(&h, self.cavitation, &Edges::ambient(), warm)?;
        let q = self.generalized(&sol.p);
        Ok(PadSolve { state: *st, sol, q })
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
        let resp = polar::perturb(&ps.sol, &self.pad.map, &refs)?;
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

    /// The bearing's values at a solved pad state.
    pub fn outputs(&self, ps: &PadSolve, op: &Operating) -> Outputs {
        let (g, map) = (&self.pad.grid, &self.pad.map);
        let h = ps.sol.film();
        let p = &ps.sol.p;
        let n = self.bearing.pads as f64;
        let c = self.c();
        let r = self.bearing.outer_m;
        let w = op.speed_rad_s;
        let flow_unit = w * r * r * c;
        let torque = polar::friction_torque(g, map, h, p) * op.viscosity_pa_s * w * r.powi(4) / c;
        let [qi, qo] = polar::radial_flows(g, map, h, p);
        let hmin = h.node.iter().copied().fold(f64::INFINITY, f64::min);
        Outputs {
            load_n: n * ps.q[0] * self.force_unit(op),
            hmin_m: hmin * c,
            hpivot_m: ps.state.h_pivot * c,
            pitch_rad: ps.state.pitch * c / r,
            roll_rad: ps.state.roll * c / r,
            pmax_pa: reynolds_core::integrate::peak(p) * self.pressure_unit(op),
            friction_torque_nm: n * torque,
            friction_power_w: n * torque * w,
            flow_in_m3_per_s: n * polar::theta_flow(g, map, h, p, 0) * flow_unit,
            flow_trailing_m3_per_s: n
                * polar::theta_flow(g, map, h, p, g.n_theta_faces() - 1)
                * flow_unit,
            flow_inner_m3_per_s: n * qi * flow_unit,
            flow_outer_m3_per_s: n * qo * flow_unit,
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
}
