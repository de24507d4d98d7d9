//! The state and linearization of a tilting-pad bearing at one configuration.
//!
//! The generalized film force on coordinate `q` (journal or pad) is `Q_q = sum p dh/dq dA`,
//! the virtual work of the film pressure: for the journal it is the film force
//! (`Q_x = -sum p cos(theta) dA`), for a pad's tilt the moment about the pivot divided by
//! `(R_p + t)`, for its radial coordinate the radial film force on the pad. The film stiffness
//! and damping over all coordinates are `K_qr = -dQ_q/dq_r`, `B_qr = -dQ_q/dq'_r`: a pad's
//! block couples only to itself and to the journal (thesis eq. 3.3.10).

use super::kinematics::Dof;
use super::model::TiltingPadModel;
use super::ports::{add_pad_port, chamber_ports, empty_linearization, pad_port, PadPort};
use super::transition::FilmState;
use crate::actuation::PortLinearization;
use crate::error::GeometryError;
use nalgebra::DMatrix;
use reynolds_core::grid::{Field, Grid};
use reynolds_core::{integrate, Cavitation, Edges, LcpOptions, StaticSolution};
use std::f64::consts::PI;

/// The state and linearization of a tilting-pad bearing at one configuration, in solver
/// units (forces `F* = F / (mu Omega R^3 L / (2 C^2))`, coordinates in C, rates per
/// `tau = Omega t`).
#[derive(Debug, Clone)]
pub struct TiltingPadSolution {
    /// Journal position.
    pub x: f64,
    pub y: f64,
    /// Pad tilts `(R_p + t) delta / C` and radial pivot displacements `s / C`.
    pub tilts: Vec<f64>,
    pub radial: Vec<f64>,
    /// Film force on the journal.
    pub force: [f64; 2],
    /// Generalized film forces on every coordinate (order of
    /// [`super::TiltingPadBearing::dof_names`]).
    pub generalized_force: Vec<f64>,
    /// Film stiffness and damping over all coordinates, without the pivots.
    pub film_stiffness: DMatrix<f64>,
    pub film_damping: DMatrix<f64>,
    /// Pivot stiffness, damping and pad inertia over all coordinates (diagonal).
    pub support_stiffness: DMatrix<f64>,
    pub support_damping: DMatrix<f64>,
    pub inertia: DMatrix<f64>,
    pub friction: f64,
    pub peak_pressure: f64,
    pub flow_in: f64,
    pub flow_side: f64,
    pub min_film: f64,
    pub factorizations: usize,
    /// (first coordinate, count) of each pad's block.
    pub pad_blocks: Vec<(usize, usize)>,
    /// Whether every pad's cavitation set satisfied the complementarity conditions.
    pub settled: bool,
    /// The lumped port responses (active lubrication with injection), for
    /// [`crate::actuation::ActiveDynamics`].
    pub ports: Option<PortLinearization>,
    /// Per pad: whether it is unloaded (it carries no pressure: its film diverges over the
    /// whole pad or is uniform, or its converging part is too thin for the grid; see
    /// [`TiltingPadSolution::unloaded_pads`]).
    pub unloaded: Vec<bool>,
    /// Whether the coupled equilibrium iteration failed at this point and the nested
    /// iteration of earlier versions found it (false for states not from an equilibrium).
    pub nested_fallback: bool,
}

/// One pad's film solution and linearization (see `TiltingPadModel::pad_block`).
pub(super) struct PadBlock {
    /// The pad's lumped port responses, when asked for and the pad has orifices.
    pub(super) port: Option<PadPort>,
    /// The coordinates the pad's film depends on (global numbering).
    pub(super) dofs: Vec<usize>,
    /// Generalized forces, film stiffness and damping over `dofs`.
    pub(super) q: Vec<f64>,
    pub(super) k: DMatrix<f64>,
    pub(super) b: DMatrix<f64>,
    pub(super) friction: f64,
    pub(super) peak: f64,
    pub(super) flow_in: f64,
    pub(super) flow_side: f64,
    pub(super) factorizations: usize,
    pub(super) settled: bool,
    pub(super) active: Vec<bool>,
}

impl TiltingPadSolution {
    /// Film force magnitude (the load, solver units).
    pub fn load(&self) -> f64 {
        self.force[0].hypot(self.force[1])
    }

    /// Per pad (in pad order): whether the pad is unloaded at this state, i.e. its film
    /// diverges over the whole pad (fully cavitated: no pressure, no film stiffness or
    /// damping) or is uniform (exactly at the loaded/unloaded transition: no pressure, no
    /// stiffness, the squeeze-film damping of the full film). Pads with orifices are never
    /// flagged (the injection loads them).
    pub fn unloaded_pads(&self) -> Vec<bool> {
        self.unloaded.clone()
    }
}

/// Attitude angle (deg) of a solution.
pub fn attitude_deg(s: &TiltingPadSolution) -> f64 {
    s.y.atan2(s.x) * 180.0 / PI
}

/// The film terms of a whole bearing at one state, summed over its pads.
struct Totals {
    q: Vec<f64>,
    k: DMatrix<f64>,
    b: DMatrix<f64>,
    friction: f64,
    peak: f64,
    flow_in: f64,
    flow_side: f64,
    factorizations: usize,
    settled: bool,
    ports: PortLinearization,
}

impl Totals {
    fn new(nd: usize, np: usize) -> Totals {
        Totals {
            q: vec![0.0; nd],
            k: DMatrix::zeros(nd, nd),
            b: DMatrix::zeros(nd, nd),
            friction: 0.0,
            peak: f64::NEG_INFINITY,
            flow_in: 0.0,
            flow_side: 0.0,
            factorizations: 0,
            settled: true,
            ports: empty_linearization(nd, np),
        }
    }

    /// Add one pad's block (its local coordinates scattered to the global ones).
    fn add(&mut self, blk: &PadBlock) {
        for (a, &ka) in blk.dofs.iter().enumerate() {
            self.q[ka] += blk.q[a];
            for (bb, &kb) in blk.dofs.iter().enumerate() {
                self.k[(ka, kb)] += blk.k[(a, bb)];
                self.b[(ka, kb)] += blk.b[(a, bb)];
            }
        }
        if let Some(pp) = &blk.port {
            add_pad_port(&mut self.ports, pp, &blk.dofs);
        }
        self.friction += blk.friction;
        self.peak = f64::max(self.peak, blk.peak);
        self.flow_in += blk.flow_in;
        self.flow_side += blk.flow_side;
        self.factorizations += blk.factorizations;
        self.settled &= blk.settled;
    }
}

/// The block of a pad whose film diverges over the whole pad: no pressure, every node
/// cavitated, so no perturbation pressure either (zero forces, stiffness and damping); the
/// Couette shear and inflow of the film remain. No Reynolds solve.
fn unloaded_block(grid: &Grid, h: &Field, dofs: Vec<usize>) -> PadBlock {
    let n = dofs.len();
    let p = vec![0.0; grid.len()];
    PadBlock {
        port: None,
        dofs,
        q: vec![0.0; n],
        k: DMatrix::zeros(n, n),
        b: DMatrix::zeros(n, n),
        friction: integrate::friction(grid, h, &p),
        peak: 0.0,
        flow_in: integrate::leading_edge_inflow(grid, h, &p),
        flow_side: 0.0,
        factorizations: 0,
        settled: true,
        active: Vec::new(),
    }
}

/// The film of a pad exactly at the transition, `h = c_p = 1 / (1 - m)` at every node (the
/// journal concentric with the pad's surface). Solved with Gumbel's rule, its static pressure
/// is exactly zero and its perturbation fields are those of the full film, Couette and
/// squeeze terms alike: the limit of a loaded pad's linearization as its pressure vanishes
/// (a pad just past the transition has a film that converges over the whole pad, so no node
/// cavitates; docs/tilting-pad-equilibrium.md). For a pad pivoted at its centre the tilt
/// condenses it to a pure damping: no stiffness, finite damping.
fn uniform_film(grid: &Grid, preload: f64) -> Field {
    let cp = 1.0 / (1.0 - preload);
    grid.sample_theta(&|_| cp)
}

/// Pivot stiffness, damping and pad inertia over all coordinates (diagonal).
struct Support {
    k: DMatrix<f64>,
    b: DMatrix<f64>,
    m: DMatrix<f64>,
}

impl TiltingPadModel {
    /// Solve pad `i`'s film at journal `(x, y)` with the pad at `tilt`, `radial`: its
    /// generalized forces and film stiffness and damping over the coordinates it depends on
    /// (`x`, `y` and its own), in global coordinate numbering; with `ports`, also its port
    /// responses (only the final state of an equilibrium needs them, not its searches).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn pad_block(
        &self,
        i: usize,
        x: f64,
        y: f64,
        tilt: f64,
        radial: f64,
        warm: Option<&[bool]>,
        lcp: &LcpOptions,
        ports: bool,
    ) -> Result<PadBlock, GeometryError> {
        let pad = &self.bearing.pads[i];
        let solver = &self.solvers[i];
        let (xe, ye) = pad.effective(x, y, tilt, radial);
        if !(pad.land().min_film(xe, ye) > 0.0) {
            return Err(GeometryError::OutsideClearance {
                target: format!("pad {} at tilt {tilt:.4}, radial {radial:.4}", i + 1),
                eccentricity: x.hypot(y),
            });
        }
        let grid = solver.grid();
        let inj = self.pad_injection(i);
        // The coordinates this pad's film depends on, with dh/dq as functions of theta.
        let der = self.dofs.pad_derivatives(i, pad, grid);
        let state = match inj {
            Some(_) => FilmState::Loaded,
            None => pad.film_state(x, y, tilt, radial),
        };
        // A pad at the transition is linearized at the exactly uniform film (see
        // `FilmState::Uniform`): a film constant to the last bit, so that its static pressure
        // is exactly zero and no node counts as cavitated.
        let h = match state {
            FilmState::Uniform => uniform_film(grid, pad.preload),
            _ => pad.film(grid, x, y, tilt, radial),
        };
        if state == FilmState::Diverging {
            let mut blk = unloaded_block(grid, &h, der.dofs);
            if self.jfo.is_some() {
                blk.flow_side = super::jfo::diverging_side_flow(grid, &h);
            }
            return Ok(blk);
        }
        if let (Some(jfo), FilmState::Loaded) = (&self.jfo, state) {
            if let (Some(pi), Some(inj)) = (&self.injection[i], &inj) {
                return super::jfo_injected::jfo_injected_block(
                    &jfo[i], &h, der, pi, inj, warm, ports,
                );
            }
            return super::jfo::jfo_block(&jfo[i], &h, der, warm);
        }
        // A uniform film: no static pressure for any cavitation model; its linearization is
        // the full film's, Couette and squeeze terms on every node (see `uniform_film`).
        let cavitation = match state {
            FilmState::Uniform => Cavitation::Gumbel,
            _ => self.cavitation,
        };
        let sol: StaticSolution =
            solver.solve_injected(&h, cavitation, &Edges::ambient(), inj.as_ref(), warm, lcp)?;
        let fields = &der.fields;
        let refs: Vec<&_> = fields.iter().collect();
        let pert = sol.perturb(&refs)?;
        let n = der.dofs.len();
        let mut q = vec![0.0; n];
        let mut k = DMatrix::zeros(n, n);
        let mut b = DMatrix::zeros(n, n);
        for a in 0..n {
            // Q_a = sum p dh/dq_a dA; K_ab = -sum p_b dh/dq_a dA.
            q[a] = integrate::weighted_field(grid, &sol.p, &fields[a]);
            for bb in 0..n {
                k[(a, bb)] = -integrate::weighted_field(grid, &pert[bb].displacement, &fields[a]);
                b[(a, bb)] = -integrate::weighted_field(grid, &pert[bb].velocity, &fields[a]);
            }
        }
        let [lo, hi] = integrate::side_flow(grid, sol.film(), &sol.p, solver.axial_coeff());
        let port = match (&self.injection[i], &inj) {
            (Some(pi), Some(inj)) if ports => Some(pad_port(pi, inj, &sol, grid, fields, &pert)?),
            _ => None,
        };
        Ok(PadBlock {
            port,
            dofs: der.dofs,
            q,
            k,
            b,
            friction: integrate::friction(grid, sol.film(), &sol.p),
            peak: integrate::peak(&sol.p),
            flow_in: integrate::leading_edge_inflow(grid, sol.film(), &sol.p),
            flow_side: lo + hi,
            factorizations: sol.factorizations,
            settled: sol.settled,
            active: match state {
                FilmState::Uniform => Vec::new(),
                _ => sol.active_set().to_vec(),
            },
        })
    }

    /// Solve the films and their perturbations at state `u` (journal x, y, then the pad
    /// coordinates in [`super::TiltingPadBearing::dof_names`] order).
    pub fn at_state(
        &self,
        u: &[f64],
        warm: Option<&[Vec<bool>]>,
        lcp: &LcpOptions,
    ) -> Result<(TiltingPadSolution, Vec<Vec<bool>>), GeometryError> {
        let nd = self.dofs.len();
        if u.len() != nd {
            return Err(GeometryError::Invalid(format!(
                "state has {} coordinates, the bearing {nd}",
                u.len()
            )));
        }
        let min_film = self.min_film(u);
        if !(min_film > 0.0) {
            return Err(GeometryError::OutsideClearance {
                target: format!(
                    "journal at ({:.4}, {:.4}) with the pads as given",
                    u[0], u[1]
                ),
                eccentricity: u[0].hypot(u[1]),
            });
        }
        let (tilts, radial) = self.dofs.unpack(u);
        let mut active = Vec::with_capacity(self.solvers.len());
        let np = self.bearing.active.as_ref().map_or(0, |a| a.n_ports());
        let chambers = self.bearing.active.as_ref().is_some_and(|a| a.chambers);
        let any_port = chambers || self.injection.iter().any(|p| p.is_some());
        let mut tot = Totals::new(nd, np);
        let mut peaks = Vec::with_capacity(self.bearing.pads.len());
        for i in 0..self.bearing.pads.len() {
            let w = warm.and_then(|w| w.get(i)).map(|v| v.as_slice());
            let blk = self.pad_block(i, u[0], u[1], tilts[i], radial[i], w, lcp, true)?;
            tot.add(&blk);
            peaks.push(blk.peak);
            active.push(blk.active);
        }
        if chambers {
            chamber_ports(&self.bearing, &self.dofs, &mut tot.ports);
        }
        let support = self.support();
        let unloaded = (0..self.bearing.pads.len())
            .map(|i| {
                self.is_unloaded(i, u[0], u[1], tilts[i], radial[i])
                    || (self.injection[i].is_none() && !(peaks[i] > 0.0))
            })
            .collect();
        Ok((
            TiltingPadSolution {
                x: u[0],
                y: u[1],
                tilts,
                radial,
                force: [tot.q[0], tot.q[1]],
                generalized_force: tot.q,
                film_stiffness: tot.k,
                film_damping: tot.b,
                support_stiffness: support.k,
                support_damping: support.b,
                inertia: support.m,
                friction: tot.friction,
                peak_pressure: tot.peak,
                flow_in: tot.flow_in,
                flow_side: tot.flow_side,
                min_film,
                factorizations: tot.factorizations,
                pad_blocks: self.dofs.pad_blocks(),
                settled: tot.settled,
                ports: any_port.then_some(tot.ports),
                unloaded,
                nested_fallback: false,
            },
            active,
        ))
    }

    /// Whether pad `i` carries no pressure at the state (see
    /// [`TiltingPadSolution::unloaded_pads`]).
    pub(super) fn is_unloaded(&self, i: usize, x: f64, y: f64, tilt: f64, radial: f64) -> bool {
        self.injection[i].is_none()
            && self.bearing.pads[i].film_state(x, y, tilt, radial) != FilmState::Loaded
    }

    /// Pivot stiffness, damping and pad inertia over all coordinates.
    fn support(&self) -> Support {
        let nd = self.dofs.len();
        let mut ks = DMatrix::zeros(nd, nd);
        let mut bs = DMatrix::zeros(nd, nd);
        let mut m = DMatrix::zeros(nd, nd);
        for (kk, d) in self.dofs.iter().enumerate() {
            match *d {
                Dof::Tilt(i) => m[(kk, kk)] = self.dynamics[i].tilt_inertia,
                Dof::Radial(i) => {
                    let dy = &self.dynamics[i];
                    m[(kk, kk)] = dy.radial_mass;
                    ks[(kk, kk)] = dy.pivot_stiffness;
                    bs[(kk, kk)] = dy.pivot_damping;
                }
                _ => {}
            }
        }
        Support { k: ks, b: bs, m }
    }
}
