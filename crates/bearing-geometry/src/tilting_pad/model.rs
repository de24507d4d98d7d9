//! A tilting-pad bearing discretized for solving: one Reynolds domain per pad (refined around
//! its orifices, if any), the pads' masses and supports in solver units, and its generalized
//! coordinates.

use super::bearing::TiltingPadBearing;
use super::kinematics::Coordinates;
use super::ports::{orifice_pad, orifice_sites, static_injection, PadInjection};
use super::support::PadDynamics;
use crate::error::GeometryError;
use crate::grid_spec::GridSpec;
use reynolds_core::grid::Nodes;
use reynolds_core::{Cavitation, Injection, Reynolds};

/// A tilting-pad bearing ready to solve: one Reynolds domain per pad.
#[derive(Debug, Clone)]
pub struct TiltingPadModel {
    pub(super) bearing: TiltingPadBearing,
    pub(super) solvers: Vec<Reynolds>,
    /// Per pad: its orifices on its grid (footprint, conductance) and its global port.
    pub(super) injection: Vec<Option<PadInjection>>,
    pub(super) cavitation: Cavitation,
    pub(super) dynamics: Vec<PadDynamics>,
    pub(super) dofs: Coordinates,
    /// Per pad, the mass-conserving (JFO) solver sharing its Reynolds solver's pattern (a
    /// model built with [`TiltingPadModel::new_mass_conserving`]; `None`: Swift-Stieber or
    /// Gumbel by `cavitation`).
    pub(super) jfo: Option<Vec<reynolds_core::jfo::Jfo>>,
}

impl TiltingPadModel {
    /// Discretize every pad with `grid` nodes (circumferential x axial).
    pub fn new(
        bearing: &TiltingPadBearing,
        grid: &GridSpec,
        cavitation: Cavitation,
    ) -> Result<TiltingPadModel, GeometryError> {
        bearing.validate()?;
        let a = bearing.length_to_diameter.powi(-2);
        let mut solvers = Vec::with_capacity(bearing.pads.len());
        let mut injection = Vec::with_capacity(bearing.pads.len());
        for (i, p) in bearing.pads.iter().enumerate() {
            let theta = Nodes::clustered(
                p.start,
                p.end,
                grid.circumferential,
                grid.circumferential_clustering,
            )?;
            // Pads with orifices get refined grids in every mode (so that modes compare on
            // the same grids); the orifices carry flow only when the mode injects.
            let sites = orifice_sites(bearing, i);
            if sites.is_empty() {
                solvers.push(Reynolds::new(grid.grid(theta, false)?, a)?);
                injection.push(None);
                continue;
            }
            let (act, ph) = match (&bearing.active, &bearing.physical) {
                (Some(a), Some(p)) => (a, p),
                _ => unreachable!("sites need both"),
            };
            let (solver, inj) = orifice_pad(i, p, &sites, act, ph, grid, theta, a)?;
            solvers.push(solver);
            injection.push(inj);
        }
        Ok(TiltingPadModel {
            dynamics: bearing.dynamics(),
            bearing: bearing.clone(),
            solvers,
            injection,
            cavitation,
            dofs: Coordinates::of(bearing),
            jfo: None,
        })
    }

    /// The bearing.
    pub fn bearing(&self) -> &TiltingPadBearing {
        &self.bearing
    }

    /// Number of generalized coordinates.
    pub fn n_dofs(&self) -> usize {
        self.dofs.len()
    }

    /// Smallest film over the pads for state `u`.
    pub(super) fn min_film(&self, u: &[f64]) -> f64 {
        self.dofs.min_film(&self.bearing.pads, u)
    }

    /// The injection of pad `i` for its solve: its orifices and its port's static supply.
    pub(super) fn pad_injection(&self, i: usize) -> Option<Injection> {
        let pi = self.injection[i].as_ref()?;
        let act = self.bearing.active.as_ref()?;
        let ph = self.bearing.physical.as_ref()?;
        Some(static_injection(pi, act, ph))
    }

    /// The same model with every under-lapped valve supplied at `supply_pressure_pa` (the
    /// grids and their symbolic analyses are shared).
    pub fn with_supply_pressure(&self, supply_pressure_pa: f64) -> Result<Self, GeometryError> {
        let mut out = self.clone();
        if let Some(a) = &self.bearing.active {
            out.bearing.active = Some(a.with_supply_pressure(supply_pressure_pa)?);
        }
        Ok(out)
    }
}
