//! The discretized multirecess bearing: one periodic film over 360 degrees (half of it with
//! mid-plane symmetry) whose nodes put every recess edge on a grid line, the recesses as
//! deep film regions fed through reynolds-core's lumped ports, and the solver units.
//!
//! # Recess model
//!
//! A recess is a region of the film whose thickness is raised by [`DEEP_FILM`] (in units of
//! C) in the solve: its face conductances are `DEEP_FILM^3 ~ 1e6` times those of the land,
//! so its pressure is uniform to about `1e-6` relative (the thesis's uniform recess
//! pressure), while its Couette and squeeze terms are those of the journal surface, and the
//! Couette fluxes telescope so that the net flow into a recess is exactly the land flow over
//! its boundary. Its physical depth enters only the recess volume and the friction. Every
//! recess is one orifice of an [`Injection`] whose footprint is the recess (weights
//! proportional to the control-volume areas, so that the footprint mean is the recess
//! pressure) with conductance `g_k` (a device conductance), fed by a port held at the
//! pressure `P_k` (port conductance [`HOLD`] `g_k`): the flow `g_k (P_k - P_r,k)` enters the
//! recess. The recess closure ([`super::equilibrium`]) chooses `P_k` so that this flow is the
//! restrictor's flow; the land operator is factored once per closure step.
//!
//! # Grid
//!
//! Circumferentially: per recess `max(5, n/4)` uniform nodes over its arc, per land `n`
//! nodes (`GridSpec::circumferential`, clustered towards the recess edges by
//! `circumferential_clustering`). Axially, from the mid-plane: `max(3, m/4)` uniform nodes
//! over the recess half length and `m` (`GridSpec::axial`) over the axial land (clustered by
//! `axial_clustering`), or `m` uniform nodes over the half length when the (vented) recesses
//! span the full length; mirrored for a full grid when `mid_plane_symmetry` is false.
//!
//! # Units
//!
//! Solver pressure unit `p_u = mu Omega R^2 / C^2` when the journal turns, `P_s` at rest (no
//! Couette term then: see [`super::equilibrium`]); time unit `t_u = mu R^2 / (p_u C^2)`
//! (`1 / Omega` when turning); flow unit `p_u C^3 L / (2 mu R)`; force unit `p_u R L / 2`.

use super::bearing::{Feed, MultirecessBearing, Operating};
use super::restrictor::Law;
use crate::error::GeometryError;
use crate::grid_spec::GridSpec;
use crate::land::{d_film_dx, d_film_dy};
use reynolds_core::grid::{Field, Grid, Nodes};
use reynolds_core::{Cavitation, Injection, Orifice, Port, Reynolds};
use std::f64::consts::PI;

/// Film thickness (units of C) added over a recess in the solve.
pub const DEEP_FILM: f64 = 100.0;
/// Port conductance of a held port, relative to its orifice's conductance.
pub const HOLD: f64 = 1e12;
/// Conductance of a vented recess to ambient, relative to the land conductance.
pub const VENT: f64 = 1e6;
const EDGE_TOL: f64 = 1e-9;

/// Physical value of one solver unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverUnits {
    pub pressure_pa: f64,
    pub time_s: f64,
    pub flow_m3_per_s: f64,
    pub force_n: f64,
    pub length_m: f64,
}

/// A multirecess bearing discretized for one operating point.
#[derive(Debug, Clone)]
pub struct MultirecessModel {
    pub(crate) bearing: MultirecessBearing,
    pub(crate) op: Operating,
    pub(crate) cavitation: Cavitation,
    pub(crate) solver: Reynolds,
    /// Per recess: (node, weight), weights summing to 1.
    pub(crate) recess: Vec<Vec<(usize, f64)>>,
    pub(crate) units: SolverUnits,
    /// The restrictor law in solver units and the supply pressure (solver units, 0 vented).
    pub(crate) law: Law,
    pub(crate) supply: f64,
    /// Recess compliance `V / K_oil` (solver units, 0 when incompressible).
    pub(crate) compliance: f64,
    /// Land conductance of one recess, journal centred (m^3/(s Pa)).
    land_conductance: f64,
    /// Recess pressure ratio of the centred journal at rest (the design ratio).
    pub(crate) centred_ratio: f64,
    /// The restrictors' physical law (sized once; `None` while never supplied).
    restrictor_law: Option<Law>,
    /// `cos theta`, `sin theta` and the recess mask (1 inside a recess, else 0) sampled on
    /// the grid once: every film thickness is a combination of them ([`Self::film_with`]).
    basis: std::sync::Arc<[Field; 3]>,
    /// The mass-conserving (JFO) solver of the film when the model was built by
    /// [`MultirecessModel::new_mass_conserving`] (see [`super::mass_conserving`]).
    pub(crate) jfo: Option<reynolds_core::jfo::Jfo>,
}

impl MultirecessModel {
    /// Discretize the bearing; sizes a [`super::Restrictor::Design`] restrictor from the land
    /// conductance of the centred film (one factorization).
    pub fn new(
        bearing: &MultirecessBearing,
        op: &Operating,
        spec: &GridSpec,
        cavitation: Cavitation,
    ) -> Result<MultirecessModel, GeometryError> {
        bearing.validate()?;
        op.validate_for(bearing)?;
        let grid = build_grid(bearing, spec)?;
        let dl = op.diameter_m / op.length_m;
        let solver = Reynolds::new(grid, dl * dl)?;
        let recess = footprints(bearing, solver.grid());
        let basis = std::sync::Arc::new(film_basis(bearing, solver.grid()));
        let mut model = MultirecessModel {
            basis,
            bearing: bearing.clone(),
            op: *op,
            cavitation,
            solver,
            recess,
            units: solver_units(op),
            law: Law::Linear { g: 1.0 },
            supply: 0.0,
            compliance: 0.0,
            land_conductance: 0.0,
            centred_ratio: 0.5,
            restrictor_law: None,
            jfo: None,
        };
        let m_solver = model.centred_land_conductance()?;
        let u = model.units;
        model.land_conductance = m_solver * u.flow_m3_per_s / u.pressure_pa;
        model.restrictor_law = match op.feed {
            Feed::Supplied { pressure_pa } => Some(sized_law(
                &bearing.restrictor,
                op.viscosity_pa_s,
                model.land_conductance,
                pressure_pa,
            )?),
            Feed::Vented => None,
        };
        model.configure(op);
        Ok(model)
    }

    /// The same bearing and grid at another speed, supply pressure (or feed) and bulk
    /// modulus, with the same restrictors (a designed restrictor keeps the size it got at
    /// the model's first operating point), without any factorization: the land conductance
    /// depends only on the geometry and the grid. Diameter, length, clearance and viscosity
    /// must not change (build a new model for those).
    pub fn at_operating(&self, op: &Operating) -> Result<MultirecessModel, GeometryError> {
        op.validate_for(&self.bearing)?;
        let o = &self.op;
        let same = [
            ("operating.diameter-m", o.diameter_m, op.diameter_m),
            ("operating.length-m", o.length_m, op.length_m),
            ("operating.clearance-m", o.clearance_m, op.clearance_m),
            (
                "operating.viscosity-pa-s",
                o.viscosity_pa_s,
                op.viscosity_pa_s,
            ),
        ];
        if let Some((field, a, b)) = same.iter().find(|(_, a, b)| a != b) {
            return Err(GeometryError::Invalid(format!(
                "{field}: {b} differs from the model's {a}; build a new model"
            )));
        }
        let mut m = self.clone();
        if m.restrictor_law.is_none() {
            if let Feed::Supplied { pressure_pa } = op.feed {
                let r = &self.bearing.restrictor;
                let law = sized_law(r, op.viscosity_pa_s, self.land_conductance, pressure_pa)?;
                m.restrictor_law = Some(law);
            }
        }
        m.configure(op);
        Ok(m)
    }

    /// Units, scaled restrictor law, supply, compliance and centred ratio for `op`.
    fn configure(&mut self, op: &Operating) {
        self.op = *op;
        self.units = solver_units(op);
        let u = self.units;
        let m_solver = self.land_conductance * u.pressure_pa / u.flow_m3_per_s;
        match (op.feed, self.restrictor_law) {
            (Feed::Supplied { pressure_pa }, Some(law)) => {
                self.law = law.scaled(u.pressure_pa, u.flow_m3_per_s);
                self.supply = pressure_pa / u.pressure_pa;
                // Not defined with the supply off (the recesses are not fed at rest).
                self.centred_ratio = if pressure_pa > 0.0 {
                    law.centred_ratio(self.land_conductance, pressure_pa)
                } else {
                    f64::NAN
                };
            }
            _ => {
                self.law = Law::Linear { g: VENT * m_solver };
                self.supply = 0.0;
            }
        }
        self.compliance = op.bulk_modulus_pa.map_or(0.0, |k| {
            self.recess_volume_m3() / k * u.pressure_pa / (u.flow_m3_per_s * u.time_s)
        });
    }

    /// Pressure (solver units) below which an orifice's conductance is floored, relative:
    /// the supply pressure, or the solver's pressure unit with the supply off.
    pub(crate) fn pressure_scale(&self) -> f64 {
        self.supply.max(1.0)
    }

    /// Land conductance of one recess with the journal centred (m^3/(s Pa)): the flow the
    /// lands take from each recess per unit pressure of all recesses.
    pub fn land_conductance_m3_per_s_pa(&self) -> f64 {
        self.land_conductance
    }

    /// Volume of one recess (m^3): area times depth.
    pub fn recess_volume_m3(&self) -> f64 {
        let b = &self.bearing;
        self.op.radius_m() * b.arc * b.length_fraction * self.op.length_m * b.depth_m
    }

    /// The solver's units at this operating point.
    pub fn units(&self) -> SolverUnits {
        self.units
    }

    /// The bearing.
    pub fn bearing(&self) -> &MultirecessBearing {
        &self.bearing
    }

    /// The operating point.
    pub fn operating(&self) -> &Operating {
        &self.op
    }

    /// The grid of the film.
    pub fn grid(&self) -> &Grid {
        self.solver.grid()
    }

    /// Whether the journal turns (Couette term present).
    pub(crate) fn running(&self) -> bool {
        self.op.speed_rad_s > 0.0
    }

    /// Film of the solve with the journal at `(x, y)` (units of C): `1 - x cos - y sin`, plus
    /// [`DEEP_FILM`] inside the recesses (`depth`: the value added there).
    pub(crate) fn film_with(&self, x: f64, y: f64, depth: f64) -> Field {
        let [c, s, m] = &*self.basis;
        let comb = |c: &[f64], s: &[f64], m: &[f64]| -> Vec<f64> {
            c.iter()
                .zip(s)
                .zip(m)
                .map(|((c, s), m)| 1.0 - x * c - y * s + depth * m)
                .collect()
        };
        Field {
            node: comb(&c.node, &s.node, &m.node),
            face_t: comb(&c.face_t, &s.face_t, &m.face_t),
            face_z: comb(&c.face_z, &s.face_z, &m.face_z),
        }
    }

    /// `dh/dx`, `dh/dy` sampled on the grid.
    pub(crate) fn film_derivatives(&self) -> [Field; 2] {
        let g = self.grid();
        [g.sample_theta(&d_film_dx), g.sample_theta(&d_film_dy)]
    }

    /// Recess means `w_k^T f` of a node field.
    pub(crate) fn means(&self, f: &[f64]) -> Vec<f64> {
        self.recess
            .iter()
            .map(|w| w.iter().map(|&(m, wm)| wm * f[m]).sum())
            .collect()
    }

    /// The matrix `[w_k^T f_j]` of the recess means of node fields `f_j` (column `j`).
    pub(crate) fn means_matrix(&self, fields: &[Vec<f64>]) -> nalgebra::DMatrix<f64> {
        let mut m = nalgebra::DMatrix::zeros(self.recess.len(), fields.len());
        for (c, f) in fields.iter().enumerate() {
            for (k, v) in self.means(f).into_iter().enumerate() {
                m[(k, c)] = v;
            }
        }
        m
    }

    /// One orifice per recess with conductance `g[k]`, fed by a port held at `p[k]`.
    pub(crate) fn injection(&self, g: &[f64], p: &[f64]) -> Injection {
        let orifices = self
            .recess
            .iter()
            .enumerate()
            .map(|(k, w)| Orifice {
                weights: w.clone(),
                conductance: g[k],
                port: k,
            })
            .collect();
        let ports = (0..self.recess.len())
            .map(|k| Port {
                supply_flow: HOLD * g[k] * p[k],
                supply_conductance: HOLD * g[k],
            })
            .collect();
        Injection { orifices, ports }
    }
}

/// Index of the recess containing `(theta, z)`, edges included when `tol > 0`, excluded
/// when `tol < 0`.
pub(crate) fn inside(b: &MultirecessBearing, theta: f64, z: f64, tol: f64) -> Option<usize> {
    if z.abs() > b.length_fraction + tol {
        return None;
    }
    (0..b.recess_count).find(|&k| {
        let rel = (theta - b.centre(k) + 0.5 * b.arc).rem_euclid(2.0 * PI);
        let rel = if rel > 2.0 * PI - tol.abs() {
            rel - 2.0 * PI
        } else {
            rel
        };
        rel >= -tol && rel <= b.arc + tol
    })
}

/// The law of a restrictor sized at supply pressure `ps` (see [`Law::new`]); an orifice given
/// by its design pressure ratio cannot be sized with the supply off.
fn sized_law(
    r: &super::bearing::Restrictor,
    viscosity_pa_s: f64,
    m: f64,
    ps: f64,
) -> Result<Law, GeometryError> {
    use super::bearing::{Restrictor, RestrictorKind};
    if let (
        Restrictor::Design {
            kind: RestrictorKind::Orifice,
            ..
        },
        true,
    ) = (r, ps == 0.0)
    {
        return Err(GeometryError::Invalid(
            "restrictor.design-pressure-ratio: an orifice sized by its design pressure ratio \
             needs a positive supply pressure to be sized at (with the supply off, build the \
             model at its supplied design point and move it with at_operating)"
                .into(),
        ));
    }
    Ok(Law::new(r, viscosity_pa_s, m, ps))
}

fn solver_units(op: &Operating) -> SolverUnits {
    let (mu, r, c, l) = (
        op.viscosity_pa_s,
        op.radius_m(),
        op.clearance_m,
        op.length_m,
    );
    let p = match op.feed {
        _ if op.speed_rad_s > 0.0 => mu * op.speed_rad_s * r * r / (c * c),
        Feed::Supplied { pressure_pa } => pressure_pa,
        Feed::Vented => f64::NAN,
    };
    SolverUnits {
        pressure_pa: p,
        time_s: mu * r * r / (p * c * c),
        flow_m3_per_s: p * c.powi(3) * l / (2.0 * mu * r),
        force_n: p * r * l / 2.0,
        length_m: c,
    }
}

/// `nodes` over `[a, b]` without the last one.
fn segment(a: f64, b: f64, n: usize, beta: f64) -> Result<Vec<f64>, GeometryError> {
    let s = Nodes::clustered(a, b, n, beta)?;
    let v = s.as_slice();
    Ok(v[..v.len() - 1].to_vec())
}

fn build_grid(b: &MultirecessBearing, spec: &GridSpec) -> Result<Grid, GeometryError> {
    let (n, m) = (spec.circumferential, spec.axial);
    if n < 3 || m < 3 {
        return Err(GeometryError::Invalid(format!(
            "solver.grid: need at least 3 nodes per land segment, got {n} x {m}"
        )));
    }
    let nr = (n / 4).max(5);
    let mut theta = Vec::new();
    for k in 0..b.recess_count {
        let s = b.centre(k) - 0.5 * b.arc;
        theta.extend(segment(s, s + b.arc, nr, 0.0)?);
        let e = s + 2.0 * PI / b.recess_count as f64;
        theta.extend(segment(s + b.arc, e, n, spec.circumferential_clustering)?);
    }
    let lf = b.length_fraction;
    let z = if lf >= 1.0 {
        Nodes::uniform(0.0, 1.0, m)?.as_slice().to_vec()
    } else {
        let mut z = segment(0.0, lf, (m / 4).max(3), 0.0)?;
        z.extend(Nodes::clustered(lf, 1.0, m, spec.axial_clustering)?.as_slice());
        z
    };
    let theta = Nodes::from_vec(theta)?;
    Ok(if spec.mid_plane_symmetry {
        Grid::half(theta, Nodes::from_vec(z)?, true)?
    } else {
        let mut full: Vec<f64> = z[1..].iter().rev().map(|v| -v).collect();
        full.extend(z);
        Grid::periodic(theta, Nodes::from_vec(full)?)?
    })
}

fn footprints(b: &MultirecessBearing, g: &Grid) -> Vec<Vec<(usize, f64)>> {
    let mut out = vec![Vec::new(); b.recess_count];
    for j in 0..g.nz() {
        for i in 0..g.nt() {
            let z = g.z()[j];
            if z.abs() >= 1.0 - EDGE_TOL {
                continue;
            }
            if let Some(k) = inside(b, g.theta()[i], z, EDGE_TOL) {
                out[k].push((g.idx(i, j), g.area(i, j)));
            }
        }
    }
    for w in &mut out {
        let s: f64 = w.iter().map(|x| x.1).sum();
        w.iter_mut().for_each(|x| x.1 /= s);
    }
    out
}

/// `cos theta`, `sin theta` and the recess mask sampled on the grid (see
/// [`MultirecessModel::film_with`]).
fn film_basis(b: &MultirecessBearing, g: &Grid) -> [Field; 3] {
    [
        g.sample(&|t, _| t.cos()),
        g.sample(&|t, _| t.sin()),
        g.sample(&|t, z| {
            if inside(b, t, z, -EDGE_TOL).is_some() {
                1.0
            } else {
                0.0
            }
        }),
    ]
}
