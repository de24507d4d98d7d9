//! How a bearing's film domains are discretized: nodes per land or pad, clustering, refinement
//! around orifices, and mid-plane symmetry (shared by every bearing family).

use crate::error::GeometryError;
use reynolds_core::grid::{Grid, Nodes};

/// Nodes per land (or over 360 degrees for an ungrooved plain bearing), with optional
/// clustering towards the edges (see [`reynolds_core::grid::Nodes::clustered`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridSpec {
    pub circumferential: usize,
    pub axial: usize,
    /// Clustering of circumferential nodes towards the land edges (0: uniform). Ignored for
    /// the periodic 360-degree film.
    pub circumferential_clustering: f64,
    /// Clustering of axial nodes towards the bearing ends (0: uniform).
    pub axial_clustering: f64,
    /// Solve the half of the film on one side of the mid-plane, with zero axial flux through
    /// it: exact for an aligned journal in a bearing symmetric about its mid-plane (every
    /// bearing of this crate), and about twice as fast. The half grid has `axial / 2 + 1`
    /// nodes from the mid-plane to the end: the upper half of a full grid of `2 (axial / 2) + 1`
    /// nodes (the same nodes as the full grid when `axial` is odd).
    pub mid_plane_symmetry: bool,
}

impl GridSpec {
    /// Uniform grid.
    pub fn uniform(circumferential: usize, axial: usize) -> GridSpec {
        GridSpec {
            circumferential,
            axial,
            circumferential_clustering: 0.0,
            axial_clustering: 0.0,
            mid_plane_symmetry: true,
        }
    }

    /// The axial nodes of a domain: over [-1, 1], or over [0, 1] with mid-plane symmetry.
    fn axial_nodes(&self) -> Result<Nodes, GeometryError> {
        self.axial_nodes_refined(&[], 1.0)
    }

    /// [`GridSpec::axial_nodes`] refined around features `(zbar centre, zbar radius)` (see
    /// [`Nodes::refined`]); with mid-plane symmetry the features are mirrored and the full
    /// list is refined before it is halved.
    pub(crate) fn axial_nodes_refined(
        &self,
        features: &[(f64, f64)],
        cells_across: f64,
    ) -> Result<Nodes, GeometryError> {
        if !self.mid_plane_symmetry {
            let z = Nodes::clustered(-1.0, 1.0, self.axial, self.axial_clustering)?;
            return Ok(z.refined(features, cells_across, false)?);
        }
        let half = self.axial / 2 + 1;
        let full = Nodes::clustered(-1.0, 1.0, 2 * half - 1, self.axial_clustering)?;
        let mirrored: Vec<(f64, f64)> = features
            .iter()
            .flat_map(|&(c, r)| [(c, r), (-c, r)])
            .collect();
        let full = full.refined(&mirrored, cells_across, true)?;
        let mid = full.len() / 2;
        let mut z: Vec<f64> = full.as_slice()[mid..].to_vec();
        z[0] = 0.0;
        Ok(Nodes::from_vec(z)?)
    }

    /// A pad grid over axial nodes refined around features (orifices).
    pub(crate) fn grid_refined(
        &self,
        theta: Nodes,
        z_features: &[(f64, f64)],
        cells_across: f64,
    ) -> Result<Grid, GeometryError> {
        let z = self.axial_nodes_refined(z_features, cells_across)?;
        Ok(if self.mid_plane_symmetry {
            Grid::half(theta, z, false)?
        } else {
            Grid::pad(theta, z)?
        })
    }

    /// A pad grid or a periodic grid over these axial nodes.
    pub(crate) fn grid(&self, theta: Nodes, periodic: bool) -> Result<Grid, GeometryError> {
        let z = self.axial_nodes()?;
        Ok(match (self.mid_plane_symmetry, periodic) {
            (true, p) => Grid::half(theta, z, p)?,
            (false, true) => Grid::periodic(theta, z)?,
            (false, false) => Grid::pad(theta, z)?,
        })
    }
}
