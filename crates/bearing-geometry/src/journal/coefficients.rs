//! Dynamic coefficients of a fixed-geometry bearing at a journal position: the film force,
//! Lund's perturbation responses to the two journal coordinates (stiffness
//! `K_ij = -dF_i/dq_j`, damping `B_ij = -dF_i/dq'_j`), friction, flows and peak pressure.

use super::bearing::Layout;
use super::kinematics::{angle_dist, journal_derivatives, max_film_angle};
use super::model::{warm_of, Domain, Model, WarmStart};
use crate::error::GeometryError;
use crate::groups::{
    coefficient_group, friction_group, inlet_flow_group, peak_pressure_group, side_flow_ratio,
    sommerfeld_of_load, Dimensionless,
};
use crate::stability::lund_stability;
use reynolds_core::grid::{Field, Grid};
use reynolds_core::{integrate, LcpOptions, StaticSolution};

/// The solution at one journal position, in the solver's dimensionless variables (pressure
/// `p C^2/(mu Omega R^2)`, lengths in `C`, areas in `dtheta dzbar`); convert to the tables'
/// groups with [`PointSolution::dimensionless`].
#[derive(Debug, Clone, PartialEq)]
pub struct PointSolution {
    /// Journal centre (units of C), frame of the tables.
    pub x: f64,
    pub y: f64,
    /// Film force on the journal.
    pub force: [f64; 2],
    /// Stiffness `-dF_i/dq_j` and damping `-dF_i/dq'_j` (q' = dq/dtau), row i, column j.
    pub stiffness: [[f64; 2]; 2],
    pub damping: [[f64; 2]; 2],
    /// Friction integral (see `reynolds_core::integrate::friction`).
    pub friction: f64,
    /// Largest film pressure.
    pub peak_pressure: f64,
    /// Flow entering the film (`int q_theta dzbar`), and the total side flow (both ends).
    pub flow_in: f64,
    pub flow_side: f64,
    /// Smallest film thickness (units of C).
    pub min_film: f64,
    /// L/D of the bearing.
    pub length_to_diameter: f64,
    /// Factorizations used for this position.
    pub factorizations: usize,
    /// Whether every domain's cavitation set satisfied the complementarity conditions (an
    /// equilibrium iteration may stop a solve early; a returned equilibrium is settled).
    pub settled: bool,
}

/// Frequency-dependent coefficients of a mass-conserving film
/// ([`Model::mass_conserving_harmonic`]), solver units as in [`PointSolution`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HarmonicCoefficients {
    /// Excitation frequency over running speed.
    pub omega: f64,
    /// `Re Z_ij`, `Z_ij = -dF_i/dq_j` per unit complex amplitude.
    pub stiffness: [[f64; 2]; 2],
    /// `Im Z_ij / omega`.
    pub damping: [[f64; 2]; 2],
}

impl PointSolution {
    /// The tables' dimensionless groups (DESIGN.md), computed in [`crate::groups`].
    pub fn dimensionless(&self) -> Dimensionless {
        Dimensionless::from_solution(self)
    }
}

impl Dimensionless {
    /// Convert a solution at a journal position (the groups of [`crate::groups`]).
    pub fn from_solution(s: &PointSolution) -> Dimensionless {
        let w = s.force[0].hypot(s.force[1]);
        let k = coefficient_group(s.stiffness, w);
        let c = coefficient_group(s.damping, w);
        Dimensionless {
            sommerfeld: sommerfeld_of_load(w),
            eccentricity: s.x.hypot(s.y),
            attitude_deg: s.y.atan2(s.x).to_degrees(),
            hmin: s.min_film,
            pmax: peak_pressure_group(s.peak_pressure, w),
            friction: friction_group(s.friction, w),
            flow_in: inlet_flow_group(s.flow_in),
            flow_side: side_flow_ratio(s.flow_side, s.flow_in),
            k,
            c,
            stability: lund_stability(&k, &c),
        }
    }
}

/// Couette flow of the end rows' half volumes (ambient pressure, full film) through a pad's
/// trailing edge, whole film.
/// Add one domain's force, its stiffness and damping from the perturbation pressures
/// (`(displacement, velocity)` per journal coordinate x, y), friction and peak pressure to
/// `out`: the same for a Swift-Stieber and a mass-conserving film.
fn add_film<'a>(
    out: &mut PointSolution,
    grid: &Grid,
    force: [f64; 2],
    perturbations: impl Iterator<Item = (&'a [f64], &'a [f64])>,
    film: &Field,
    p: &[f64],
) {
    out.force[0] += force[0];
    out.force[1] += force[1];
    for (j, (displacement, velocity)) in perturbations.enumerate() {
        // k_ij = -dF_i/dq_j = sum (dp/dq_j) n_i dA, n = (cos, sin).
        let fd = integrate::force(grid, displacement);
        let fv = integrate::force(grid, velocity);
        for i in 0..2 {
            out.stiffness[i][j] -= fd[i];
            out.damping[i][j] -= fv[i];
        }
    }
    out.friction += integrate::friction(grid, film, p);
    out.peak_pressure = out.peak_pressure.max(integrate::peak(p));
}

fn end_rows_couette_out(grid: &Grid, h: &Field) -> f64 {
    let (nz, nft) = (grid.nz(), grid.n_theta_faces());
    let last = nft - 1;
    let mut rows = vec![nz - 1];
    if !grid.is_half() {
        rows.push(0);
    }
    rows.iter()
        .map(|&j| 0.5 * grid.dz(j) * h.face_t[last + j * nft])
        .sum::<f64>()
        * grid.mirror()
}

impl Model {
    /// Full solution at journal position `(x, y)`: force, stiffness, damping, friction,
    /// flows, peak pressure and minimum film.
    pub fn at_position(
        &self,
        x: f64,
        y: f64,
        warm: Option<&WarmStart>,
    ) -> Result<(PointSolution, WarmStart), GeometryError> {
        self.at_position_with(x, y, warm, &LcpOptions::default())
    }

    /// [`Model::at_position`] with explicit cavitation-set options (an equilibrium iteration
    /// asks for one active-set step per position).
    pub fn at_position_with(
        &self,
        x: f64,
        y: f64,
        warm: Option<&WarmStart>,
        lcp: &LcpOptions,
    ) -> Result<(PointSolution, WarmStart), GeometryError> {
        if self.mass_conserving {
            // Each position's partition is settled (the active-set options do not apply).
            return self.at_position_mass_conserving(x, y, warm);
        }
        let sols = self.static_solve(x, y, warm, lcp)?;
        let mut out = PointSolution {
            x,
            y,
            force: [0.0; 2],
            stiffness: [[0.0; 2]; 2],
            damping: [[0.0; 2]; 2],
            friction: 0.0,
            peak_pressure: f64::NEG_INFINITY,
            flow_in: 0.0,
            flow_side: 0.0,
            min_film: self.bearing.min_film(x, y),
            length_to_diameter: self.bearing.length_to_diameter,
            factorizations: 0,
            settled: sols.iter().all(|s| s.settled),
        };
        for (d, s) in self.domains.iter().zip(&sols) {
            self.add_domain(&mut out, d, s)?;
        }
        Ok((out, warm_of(&sols)))
    }

    /// [`Model::at_position`] with mass-conserving cavitation: the linearization of each
    /// land's converged JFO film (`reynolds_core::jfo`), its flows from the discrete mass
    /// balance (`flow_in`: what the grooves supply through the leading edges; `flow_side`:
    /// the leakage through both ends), and the friction with the full Couette shear counted
    /// over the cavity (as for Swift-Stieber, see `reynolds_core::integrate::friction`).
    fn at_position_mass_conserving(
        &self,
        x: f64,
        y: f64,
        warm: Option<&WarmStart>,
    ) -> Result<(PointSolution, WarmStart), GeometryError> {
        let sols = self.mass_conserving_solve(x, y, warm)?;
        let mut out = PointSolution {
            x,
            y,
            force: [0.0; 2],
            stiffness: [[0.0; 2]; 2],
            damping: [[0.0; 2]; 2],
            friction: 0.0,
            peak_pressure: f64::NEG_INFINITY,
            flow_in: 0.0,
            flow_side: 0.0,
            min_film: self.bearing.min_film(x, y),
            length_to_diameter: self.bearing.length_to_diameter,
            factorizations: 0,
            settled: true,
        };
        for s in &sols {
            let grid = s.grid();
            let [dhx, dhy] = journal_derivatives(grid);
            let pert = s.perturb(&[&dhx, &dhy])?;
            let fields = pert
                .iter()
                .map(|pj| (&pj.displacement[..], &pj.velocity[..]));
            add_film(&mut out, grid, s.force(), fields, s.film(), &s.p);
            // The flow the groove supplies through the leading edge, every row (the end rows'
            // half volumes carry Couette flow at ambient pressure), as for Swift-Stieber; what
            // does not leave through the trailing edge leaves through the ends.
            let inflow = integrate::leading_edge_inflow(grid, s.film(), &s.p);
            let outflow = s.mass_balance().outflow + end_rows_couette_out(grid, s.film());
            out.flow_in += inflow;
            out.flow_side += inflow - outflow;
            out.factorizations += s.iterations + s.cold_start_factorizations;
        }
        let warm = sols.iter().map(|s| s.cavitated_set().to_vec()).collect();
        Ok((out, warm))
    }

    /// Frequency-dependent stiffness and damping of a mass-conserving model at journal
    /// position `(x, y)` and excitation frequency `omega` (in units of the running speed,
    /// positive), the cavity's storage included (`reynolds_core::jfo::JfoSolution::harmonic`):
    /// `Z_ij = -dF_i/dq_j` per unit complex amplitude, `K = Re Z`, `B = Im Z / omega`. Where
    /// no film re-forms inside a land these equal [`PointSolution::stiffness`] and
    /// [`PointSolution::damping`] (the quasi-static linearization); where one does, the film
    /// fraction reaching the front lags the motion and they depend on `omega`. One complex
    /// sparse LU per land.
    pub fn mass_conserving_harmonic(
        &self,
        x: f64,
        y: f64,
        omega: f64,
        warm: Option<&WarmStart>,
    ) -> Result<HarmonicCoefficients, GeometryError> {
        if !(omega > 0.0) || !omega.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "excitation frequency ratio must be positive and finite, got {omega}"
            )));
        }
        let sols = self.mass_conserving_solve(x, y, warm)?;
        let mut k = [[0.0; 2]; 2];
        let mut b = [[0.0; 2]; 2];
        for s in &sols {
            let grid = s.grid();
            let [dhx, dhy] = journal_derivatives(grid);
            let resp = s.harmonic(&[&dhx, &dhy], omega)?;
            for (j, r) in resp.iter().enumerate() {
                let re: Vec<f64> = r.pressure.iter().map(|c| c.re).collect();
                let im: Vec<f64> = r.pressure.iter().map(|c| c.im).collect();
                let (fr, fi) = (integrate::force(grid, &re), integrate::force(grid, &im));
                for i in 0..2 {
                    k[i][j] -= fr[i];
                    b[i][j] -= fi[i] / omega;
                }
            }
        }
        Ok(HarmonicCoefficients {
            omega,
            stiffness: k,
            damping: b,
        })
    }

    /// Add one domain's force, coefficients, friction, peak pressure and flows to `out`.
    fn add_domain(
        &self,
        out: &mut PointSolution,
        d: &Domain,
        s: &StaticSolution,
    ) -> Result<(), GeometryError> {
        let grid = s.grid();
        let [dhx, dhy] = journal_derivatives(grid);
        let pert = s.perturb(&[&dhx, &dhy])?;
        let fields = pert
            .iter()
            .map(|pj| (&pj.displacement[..], &pj.velocity[..]));
        add_film(out, grid, s.force(), fields, s.film(), &s.p);
        let [lo, hi] = integrate::side_flow(grid, s.film(), &s.p, d.solver.axial_coeff());
        out.flow_side += lo + hi;
        out.flow_in += self.inflow(s, out.x, out.y);
        out.factorizations += s.factorizations;
        Ok(())
    }

    /// Flow entering a domain's film: through the section of largest film for an ungrooved
    /// 360-degree film, through the leading edge otherwise.
    fn inflow(&self, s: &StaticSolution, x: f64, y: f64) -> f64 {
        let grid = s.grid();
        match self.bearing.layout {
            Layout::Full => {
                // Raimondi and Boyd: the section of largest film, opposite the minimum.
                let tmax = max_film_angle(x, y);
                let face = (0..grid.n_theta_faces())
                    .min_by(|&a, &b| {
                        let da = angle_dist(grid.theta_face(a), tmax);
                        let db = angle_dist(grid.theta_face(b), tmax);
                        da.total_cmp(&db)
                    })
                    .unwrap_or(0);
                integrate::theta_flow(grid, s.film(), &s.p, face)
            }
            Layout::Lands(_) | Layout::FullFromMaxFilm => {
                integrate::leading_edge_inflow(grid, s.film(), &s.p)
            }
        }
    }
}
