//! Mass-conserving (JFO) films on the pads of an actively lubricated tilting-pad bearing
//! (docs/jfo-tilting-pad.md, "Active lubrication").
//!
//! A pad with orifices is solved by [`Jfo::solve_injected`] with its port as a lumped unknown
//! closed by the valve's static supply (`Q_s - G_s P`, [`super::ports::static_injection`]),
//! exactly as the Swift-Stieber path closes it with [`reynolds_core::Reynolds::solve_injected`].
//! Its block holds the JFO generalized forces, the quasi-static film stiffness and damping with
//! the port pressure held ([`JfoInjectedSolution::perturb`]) and, on request, the pad's lumped
//! port responses ([`JfoInjectedSolution::port_responses`]): the same [`PadPort`] the
//! Swift-Stieber path builds, so the static closure of the equilibrium
//! ([`TiltingPadModel::static_stiffness`]), the reduction over the pads and the superposition
//! of gains ([`crate::actuation::ActiveDynamics`]) run unchanged on JFO responses.
//!
//! A feeding orifice in a cavitated region fills its footprint with the oil it delivers, and
//! the film re-forms downstream of it inside the pad (docs/jfo-injection.md). The linear
//! responses are then quasi-static: the cavity's storage (`JfoSolution::harmonic`) has no
//! injected version, so the film stiffness and damping of an active JFO bearing are
//! frequency-independent, as for the multirecess JFO model. Where no film re-forms inside a
//! pad they are its harmonic ones exactly (docs/jfo-tilting-pad.md).

use super::coefficients::PadBlock;
use super::jfo::film_rate;
use super::kinematics::PadDerivatives;
use super::model::TiltingPadModel;
use super::ports::{PadInjection, PadPort};
use crate::error::GeometryError;
use nalgebra::DMatrix;
use reynolds_core::grid::{Field, Grid};
use reynolds_core::jfo::{Jfo, JfoInjectedSolution, JfoOptions, JfoSolution, Supply};
use reynolds_core::{integrate, Edges, Injection, Port};

/// The JFO film of one pad at a state: plain (no orifices, or a passive mode) or injected.
#[derive(Debug, Clone)]
pub enum PadFilm {
    Plain(Box<JfoSolution>),
    Injected(Box<JfoInjectedSolution>),
}

impl PadFilm {
    /// The pad's grid.
    pub fn grid(&self) -> &Grid {
        match self {
            PadFilm::Plain(s) => s.grid(),
            PadFilm::Injected(s) => s.grid(),
        }
    }

    /// The film thickness.
    pub fn film(&self) -> &Field {
        match self {
            PadFilm::Plain(s) => s.film(),
            PadFilm::Injected(s) => s.film(),
        }
    }

    /// Pressure at every node.
    pub fn p(&self) -> &[f64] {
        match self {
            PadFilm::Plain(s) => &s.p,
            PadFilm::Injected(s) => s.p(),
        }
    }

    /// Cavitated flag per node.
    pub fn cavitated_nodes(&self) -> Vec<bool> {
        match self {
            PadFilm::Plain(s) => s.cavitated_nodes(),
            PadFilm::Injected(s) => s.cavitated_nodes(),
        }
    }

    /// Whether the last partition was factored by sparse LU (a film re-forms inside the pad).
    pub fn factored_by_lu(&self) -> bool {
        match self {
            PadFilm::Plain(s) => s.factored_by_lu(),
            PadFilm::Injected(s) => s.factored_by_lu(),
        }
    }

    /// Factorizations of the solve (cold start included).
    pub fn factorizations(&self) -> usize {
        match self {
            PadFilm::Plain(s) => s.iterations + s.cold_start_factorizations,
            PadFilm::Injected(s) => s.iterations() + s.cold_start_factorizations(),
        }
    }

    /// The flow through the trailing edge (liquid share), whole film
    /// ([`super::jfo::trailing_outflow`]).
    pub fn trailing_outflow(&self) -> f64 {
        match self {
            PadFilm::Plain(s) => super::jfo::trailing_outflow(s),
            PadFilm::Injected(s) => {
                s.mass_balance().film.outflow + super::jfo::couette_out(s.grid(), s.film(), true)
            }
        }
    }

    /// The orifices' inflow (zero for a plain film).
    pub fn injected(&self) -> f64 {
        match self {
            PadFilm::Plain(_) => 0.0,
            PadFilm::Injected(s) => s.mass_balance().injected,
        }
    }

    /// The mass balance's relative imbalance: (leading-edge inflow + port inflow - trailing
    /// outflow - side leakage) over the gross boundary flow.
    pub fn relative_imbalance(&self) -> f64 {
        match self {
            PadFilm::Plain(s) => s.mass_balance().relative_imbalance(),
            PadFilm::Injected(s) => s.mass_balance().relative_imbalance(),
        }
    }

    /// The plain film, if the pad has no injection.
    pub fn plain(&self) -> Option<&JfoSolution> {
        match self {
            PadFilm::Plain(s) => Some(s),
            PadFilm::Injected(_) => None,
        }
    }

    /// The injected film, if the pad has orifices that inject.
    pub fn injected_film(&self) -> Option<&JfoInjectedSolution> {
        match self {
            PadFilm::Plain(_) => None,
            PadFilm::Injected(s) => Some(s),
        }
    }
}

/// The JFO film of an injected pad: flooded leading edge, ambient edges and ends, the
/// orifices and port of `inj`.
fn injected_solve(
    jfo: &Jfo,
    h: &Field,
    hdot: Option<&Field>,
    inj: &Injection,
    warm: Option<&[bool]>,
) -> Result<JfoInjectedSolution, reynolds_core::ReynoldsError> {
    jfo.solve_injected(
        h,
        hdot,
        &Edges::ambient(),
        &Supply::flooded(),
        inj,
        warm,
        &JfoOptions::default(),
    )
}

/// The block of an injected pad with a JFO film `h` (see [`super::jfo::jfo_block`] for the
/// terms), its port closed by the valve's static supply in `inj`; with `ports`, the pad's
/// lumped port responses (`pi`'s global port). The side flow is what the orifices and the
/// leading edge deliver and the trailing edge does not carry away.
pub(super) fn jfo_injected_block(
    jfo: &Jfo,
    h: &Field,
    der: PadDerivatives,
    pi: &PadInjection,
    inj: &Injection,
    warm: Option<&[bool]>,
    ports: bool,
) -> Result<PadBlock, GeometryError> {
    let sol = injected_solve(jfo, h, None, inj, warm)?;
    let grid = sol.grid();
    let fields = &der.fields;
    let refs: Vec<&Field> = fields.iter().collect();
    let pert = sol.perturb(&refs)?;
    let n = der.dofs.len();
    let mut q = vec![0.0; n];
    let mut k = DMatrix::zeros(n, n);
    let mut b = DMatrix::zeros(n, n);
    for a in 0..n {
        q[a] = integrate::weighted_field(grid, sol.p(), &fields[a]);
        for c in 0..n {
            k[(a, c)] = -integrate::weighted_field(grid, &pert[c].displacement, &fields[a]);
            b[(a, c)] = -integrate::weighted_field(grid, &pert[c].velocity, &fields[a]);
        }
    }
    let port = if ports {
        let resp = sol.port_responses()?;
        let r = &resp[0].pressure;
        let g: Vec<f64> = inj.orifices.iter().map(|o| o.conductance).collect();
        // Film-side port flow of a field with the port pressure held: -sum_o G_o w_o^T f.
        let flow_of = |f: &[f64]| -> f64 {
            sol.orifice_means(f)
                .iter()
                .zip(&g)
                .map(|(m, g)| -g * m)
                .sum()
        };
        Some(PadPort {
            port: pi.port,
            e: fields
                .iter()
                .map(|f| integrate::weighted_field(grid, r, f))
                .collect(),
            n_disp: pert.iter().map(|p| flow_of(&p.displacement)).collect(),
            n_vel: pert.iter().map(|p| flow_of(&p.velocity)).collect(),
            f: g.iter().sum::<f64>() + flow_of(r),
            pressure: sol.port_pressures[0],
            flow: sol.orifice_flows.iter().sum(),
        })
    } else {
        None
    };
    let inflow = integrate::leading_edge_inflow(grid, sol.film(), sol.p());
    let injected: f64 = sol.orifice_flows.iter().sum();
    let out = sol.mass_balance().film.outflow + super::jfo::couette_out(grid, sol.film(), true);
    Ok(PadBlock {
        port,
        dofs: der.dofs,
        q,
        k,
        b,
        friction: integrate::friction(grid, sol.film(), sol.p()),
        peak: integrate::peak(sol.p()),
        flow_in: inflow,
        flow_side: inflow + injected - out,
        factorizations: sol.iterations() + sol.cold_start_factorizations(),
        settled: true,
        active: sol.cavitated_set().to_vec(),
    })
}

/// Generalized forces over the coordinates, and per port its pressure and the flow from it
/// into the films ([`TiltingPadModel::mass_conserving_forces_with_ports`]).
pub type ForcesWithPorts = (Vec<f64>, Vec<f64>, Vec<f64>);

/// Port conductance, relative to the sum of a pad's orifice conductances, that holds a port
/// at a prescribed pressure in [`TiltingPadModel::mass_conserving_forces_with_ports`].
const HOLD: f64 = 1e12;

impl TiltingPadModel {
    /// The JFO film of every pad at the state of `sol` (cold solves, on each pad's actual
    /// film whatever its state): injected pads with their ports closed by the valves' static
    /// supply, the others as [`TiltingPadModel::mass_conserving_films`].
    pub fn mass_conserving_pad_films(
        &self,
        sol: &super::TiltingPadSolution,
    ) -> Result<Vec<PadFilm>, GeometryError> {
        let jfo = self.jfo.as_deref().ok_or_else(|| {
            GeometryError::Invalid(
                "this tilting-pad model was not built for mass-conserving cavitation".into(),
            )
        })?;
        (0..self.bearing.pads.len())
            .map(|i| {
                let pad = &self.bearing.pads[i];
                let h = pad.film(jfo[i].grid(), sol.x, sol.y, sol.tilts[i], sol.radial[i]);
                Ok(match self.pad_injection(i) {
                    Some(inj) => {
                        PadFilm::Injected(Box::new(injected_solve(&jfo[i], &h, None, &inj, None)?))
                    }
                    None => PadFilm::Plain(Box::new(jfo[i].solve(
                        &h,
                        None,
                        &Edges::ambient(),
                        &Supply::flooded(),
                        None,
                        &JfoOptions::default(),
                    )?)),
                })
            })
            .collect()
    }

    /// The generalized JFO film forces `Q_q = sum p dh/dq dA` at state `u` with the
    /// coordinates moving at `rate` (`dq/dtau`, quasi-static squeeze term), every pad solved
    /// cold, and per port of the bearing its pressure and the flow from it into the films
    /// (solver units; zero for ports that feed no injected pad). With `held`, every injected
    /// port is held at `held[port]` (a port conductance [`HOLD`] times its orifices'); without,
    /// it is closed by its valve's static supply. The nonlinear solve whose central
    /// differences the film stiffness and damping, the port responses and the static closure
    /// are (docs/jfo-tilting-pad.md, "Active lubrication").
    pub fn mass_conserving_forces_with_ports(
        &self,
        u: &[f64],
        rate: &[f64],
        held: Option<&[f64]>,
    ) -> Result<ForcesWithPorts, GeometryError> {
        let jfo = self.jfo.as_deref().ok_or_else(|| {
            GeometryError::Invalid(
                "this tilting-pad model was not built for mass-conserving cavitation".into(),
            )
        })?;
        let nd = self.dofs.len();
        if u.len() != nd || rate.len() != nd {
            return Err(GeometryError::Invalid(format!(
                "state and rate need {nd} coordinates, got {} and {}",
                u.len(),
                rate.len()
            )));
        }
        let np = self.bearing.active.as_ref().map_or(0, |a| a.n_ports());
        if let Some(hp) = held {
            if hp.len() != np {
                return Err(GeometryError::Invalid(format!(
                    "{np} port pressures needed, got {}",
                    hp.len()
                )));
            }
        }
        let (tilts, radial) = self.dofs.unpack(u);
        let mut q = vec![0.0; nd];
        let mut pressures = vec![0.0; np];
        let mut flows = vec![0.0; np];
        for (i, pad) in self.bearing.pads.iter().enumerate() {
            let grid = jfo[i].grid();
            let h = pad.film(grid, u[0], u[1], tilts[i], radial[i]);
            let der = self.dofs.pad_derivatives(i, pad, grid);
            let hdot = film_rate(&der, rate);
            let p: Vec<f64> = match (self.pad_injection(i), &self.injection[i]) {
                (Some(mut inj), Some(pi)) => {
                    if let Some(hp) = held {
                        let g: f64 = inj.orifices.iter().map(|o| o.conductance).sum();
                        inj.ports = vec![Port {
                            supply_flow: HOLD * g * hp[pi.port],
                            supply_conductance: HOLD * g,
                        }];
                    }
                    let s = injected_solve(&jfo[i], &h, Some(&hdot), &inj, None)?;
                    pressures[pi.port] = s.port_pressures[0];
                    flows[pi.port] += s.orifice_flows.iter().sum::<f64>();
                    s.p().to_vec()
                }
                _ => {
                    jfo[i]
                        .solve(
                            &h,
                            Some(&hdot),
                            &Edges::ambient(),
                            &Supply::flooded(),
                            None,
                            &JfoOptions::default(),
                        )?
                        .p
                }
            };
            for (f, &k) in der.fields.iter().zip(&der.dofs) {
                q[k] += integrate::weighted_field(grid, &p, f);
            }
        }
        Ok((q, pressures, flows))
    }
}
