//! The actuation attached to tilting pads: the orifices of a pad on its (refined) grid, its
//! port's static supply, its lumped port responses, and the ports of hydraulic chambers.

use super::bearing::{Pad, Pivot, TiltingPadBearing};
use super::kinematics::{Coordinates, Dof};
use crate::actuation::{ActiveLubrication, OrificeSite, PortLinearization};
use crate::error::GeometryError;
use crate::grid_spec::GridSpec;
use crate::physical::{Physical, Units};
use reynolds_core::grid::{Field, Grid, Nodes};
use reynolds_core::inject::orifice_conductance;
use reynolds_core::{integrate, Injection, Orifice, Perturbation, Port, Reynolds, StaticSolution};

/// The orifices of one pad on its grid.
#[derive(Debug, Clone)]
pub(super) struct PadInjection {
    pub(super) orifices: Vec<Orifice>,
    pub(super) port: usize,
}

/// One pad's lumped port responses (see [`PortLinearization`]): generalized force per unit
/// port pressure (per local coordinate), film-side port flow per coordinate displacement and
/// velocity, port flow per unit port pressure, static port pressure and flow.
#[derive(Debug, Clone)]
pub(super) struct PadPort {
    pub(super) port: usize,
    pub(super) e: Vec<f64>,
    pub(super) n_disp: Vec<f64>,
    pub(super) n_vel: Vec<f64>,
    pub(super) f: f64,
    pub(super) pressure: f64,
    pub(super) flow: f64,
}

/// The orifices of pad `i` when the bearing has active lubrication and the physical
/// bearing.
pub(super) fn orifice_sites(bearing: &TiltingPadBearing, i: usize) -> Vec<OrificeSite> {
    match (&bearing.active, &bearing.physical) {
        (Some(act), Some(_)) => act
            .orifices
            .iter()
            .filter(|o| o.pad == i)
            .copied()
            .collect(),
        _ => Vec::new(),
    }
}

/// The solver of pad `i` with orifices `sites` (not empty): its grid refined around them
/// (circumferential nodes `theta` before refinement), and its injection when the mode
/// injects.
#[allow(clippy::too_many_arguments)]
pub(super) fn orifice_pad(
    i: usize,
    p: &Pad,
    sites: &[OrificeSite],
    act: &ActiveLubrication,
    ph: &Physical,
    grid: &GridSpec,
    theta: Nodes,
    a: f64,
) -> Result<(Reynolds, Option<PadInjection>), GeometryError> {
    let arc = p.end - p.start;
    let centre = |o: &OrificeSite| p.start + o.position * arc;
    let tf: Vec<(f64, f64)> = sites
        .iter()
        .map(|o| (centre(o), 0.5 * o.diameter_m / ph.radius_m))
        .collect();
    let zf: Vec<(f64, f64)> = sites
        .iter()
        .map(|o| (o.zbar, o.diameter_m / ph.length_m))
        .collect();
    if grid.mid_plane_symmetry {
        if let Some(o) = sites.iter().find(|o| o.zbar != 0.0) {
            return Err(GeometryError::Invalid(format!(
                "an orifice off the mid-plane (pad {}, zbar = {}) has no mirror image: solve the full length (mid-plane symmetry off)",
                o.pad + 1,
                o.zbar
            )));
        }
    }
    let theta = theta.refined(&tf, act.cells_across, false)?;
    let solver = Reynolds::new(grid.grid_refined(theta, &zf, act.cells_across)?, a)?;
    let port = act.port_of_pad(i).expect("validated: pad has a port");
    let orifices = sites
        .iter()
        .zip(tf.iter().zip(&zf))
        .map(|(o, (&(tc, rt), &(zc, rz)))| {
            Ok(Orifice {
                weights: solver.orifice_footprint(tc, zc, rt, rz)?,
                conductance: orifice_conductance(
                    o.diameter_m,
                    o.length_m,
                    ph.radius_m,
                    ph.clearance_m,
                    ph.length_m,
                ),
                port: 0,
            })
        })
        .collect::<Result<Vec<_>, GeometryError>>()?;
    let injection = act
        .mode
        .injects()
        .then_some(PadInjection { orifices, port });
    Ok((solver, injection))
}

/// The injection of a pad for its solve: its orifices and its port's static supply.
pub(super) fn static_injection(
    pi: &PadInjection,
    act: &ActiveLubrication,
    ph: &Physical,
) -> Injection {
    let (flow, conductance) = act.static_supply(pi.port, ph);
    Injection {
        orifices: pi.orifices.clone(),
        ports: vec![Port {
            supply_flow: flow,
            supply_conductance: conductance,
        }],
    }
}

/// A pad's lumped port responses at its static solution `sol` (injected with `inj`), with
/// `fields` the film derivatives of its coordinates and `pert` their perturbations.
pub(super) fn pad_port(
    pi: &PadInjection,
    inj: &Injection,
    sol: &StaticSolution,
    grid: &Grid,
    fields: &[Field],
    pert: &[Perturbation],
) -> Result<PadPort, GeometryError> {
    let resp = sol.port_responses()?;
    let r = &resp[0];
    let g: Vec<f64> = inj.orifices.iter().map(|o| o.conductance).collect();
    // Film-side port flow of a field with the port pressure held:
    // -sum_o G_o w_o^T f.
    let flow_of = |f: &[f64]| -> f64 {
        sol.orifice_means(f)
            .iter()
            .zip(&g)
            .map(|(m, g)| -g * m)
            .sum()
    };
    Ok(PadPort {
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
}

/// An empty port linearization over `nd` coordinates and `np` ports.
pub(super) fn empty_linearization(nd: usize, np: usize) -> PortLinearization {
    use nalgebra::DMatrix;
    PortLinearization {
        force_per_pressure: DMatrix::zeros(nd, np),
        flow_per_displacement: DMatrix::zeros(np, nd),
        flow_per_velocity: DMatrix::zeros(np, nd),
        flow_per_pressure: DMatrix::zeros(np, np),
        pressures: vec![0.0; np],
        flows: vec![0.0; np],
    }
}

/// Add one pad's port responses (local coordinates `dofs`, global numbering) to `pl`.
pub(super) fn add_pad_port(pl: &mut PortLinearization, pp: &PadPort, dofs: &[usize]) {
    let k = pp.port;
    for (a, &ka) in dofs.iter().enumerate() {
        pl.force_per_pressure[(ka, k)] += pp.e[a];
        pl.flow_per_displacement[(k, ka)] += pp.n_disp[a];
        pl.flow_per_velocity[(k, ka)] += pp.n_vel[a];
    }
    pl.flow_per_pressure[(k, k)] += pp.f;
    pl.pressures[k] = pp.pressure;
    pl.flows[k] += pp.flow;
}

/// The ports of chamber actuation: port `k` is the chamber of the pad it feeds; its
/// pressure pushes the pad inwards (`-A P` on the radial coordinate) and the pad's outward
/// velocity compresses it (flow `A ds/dt` into the chamber, i.e. `-A` film-side outflow
/// per unit velocity). Solver units: pressure `mu Omega R^2 / C^2`, force
/// `mu Omega R^3 L / (2 C^2)`, flow `Omega R C L / 2`.
pub(super) fn chamber_ports(
    bearing: &TiltingPadBearing,
    dofs: &Coordinates,
    pl: &mut PortLinearization,
) {
    let (Some(act), Some(ph)) = (&bearing.active, &bearing.physical) else {
        return;
    };
    let units = Units::new(ph);
    let fu = ph.force_unit();
    for (v, l) in act.valves.iter().enumerate() {
        for (port, pad) in [(2 * v, l.pad_a), (2 * v + 1, l.pad_b)] {
            let Pivot::Chamber {
                area_m2,
                pressure_pa,
                ..
            } = bearing.pads[pad].pivot
            else {
                continue;
            };
            let Some(k) = dofs.iter().position(|d| *d == Dof::Radial(pad)) else {
                continue;
            };
            pl.force_per_pressure[(k, port)] = -area_m2 * units.pressure / fu;
            pl.flow_per_velocity[(port, k)] =
                -area_m2 * ph.clearance_m * ph.speed_rad_s / units.flow;
            pl.pressures[port] = pressure_pa / units.pressure;
        }
    }
}
