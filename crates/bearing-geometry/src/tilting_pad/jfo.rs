//! Mass-conserving (JFO / Elrod-Adams) films on the pads of a passive tilting-pad bearing
//! (docs/jfo-tilting-pad.md).
//!
//! Each pad is a land whose leading edge is flooded (full film at ambient pressure,
//! [`Supply::flooded`]), solved by [`Jfo`] on the pad's Reynolds grid (same pattern and
//! symbolic analysis). A pad block of a loaded pad ([`jfo_block`]) holds the JFO generalized
//! forces and the quasi-static linearization ([`JfoSolution::perturb`], the exact derivative
//! of the discrete forces), so the coupled equilibrium iteration, its unloaded-pad active set
//! and the nested fallback run unchanged on JFO forces with the exact static Jacobian. A pad
//! whose film diverges over the whole pad carries no JFO pressure either (the flooded edge's
//! oil is carried through the cavity at `h_lead / h`), and a pad at the transition is
//! linearized as the full uniform film, as for Swift-Stieber. The frequency-dependent film
//! impedance ([`TiltingPadModel::mass_conserving_harmonic`]) keeps the cavity's storage
//! ([`JfoSolution::harmonic`]); the pad coordinates are then condensed as for
//! Swift-Stieber ([`TiltingPadSolution::reduced`]).

use super::bearing::TiltingPadBearing;
use super::coefficients::{PadBlock, TiltingPadSolution};
use super::kinematics::PadDerivatives;
use super::model::TiltingPadModel;
use super::transition::FilmState;
use crate::error::GeometryError;
use crate::grid_spec::GridSpec;
use nalgebra::DMatrix;
use reynolds_core::grid::{Field, Grid};
use reynolds_core::jfo::{Jfo, JfoOptions, JfoSolution, Supply};
use reynolds_core::{integrate, Cavitation, Edges, LcpOptions};

impl TiltingPadModel {
    /// Discretize a passive tilting-pad bearing with `grid` nodes per pad for
    /// mass-conserving (JFO) cavitation: every pad's leading edge supplied with full film.
    /// With active lubrication (`bearing.active`), pads with orifices are solved by
    /// [`Jfo::solve_injected`] with their ports closed by the valves' static supply, and
    /// hydraulic chambers keep their ports ([`super::jfo_injected`]).
    pub fn new_mass_conserving(
        bearing: &TiltingPadBearing,
        grid: &GridSpec,
    ) -> Result<TiltingPadModel, GeometryError> {
        let mut m = TiltingPadModel::new(bearing, grid, Cavitation::SwiftStieber)?;
        let jfo = m
            .solvers
            .iter()
            .map(Jfo::new)
            .collect::<Result<Vec<_>, _>>()?;
        m.jfo = Some(jfo);
        Ok(m)
    }

    /// Whether the model uses mass-conserving (JFO) cavitation.
    pub fn is_mass_conserving(&self) -> bool {
        self.jfo.is_some()
    }

    /// The JFO film of every pad at the state of `sol` (cold solves, on each pad's actual
    /// film whatever its state): the cavities, flows and mass balances of the point, and the
    /// films that [`TiltingPadModel::mass_conserving_harmonic`] linearizes.
    pub fn mass_conserving_films(
        &self,
        sol: &TiltingPadSolution,
    ) -> Result<Vec<JfoSolution>, GeometryError> {
        let jfo = self.jfo_solvers()?;
        if self.injection.iter().any(|p| p.is_some()) {
            return Err(GeometryError::Invalid(
                "pads with injection have injected JFO films: use mass_conserving_pad_films".into(),
            ));
        }
        (0..self.bearing.pads.len())
            .map(|i| {
                let pad = &self.bearing.pads[i];
                let h = pad.film(jfo[i].grid(), sol.x, sol.y, sol.tilts[i], sol.radial[i]);
                Ok(flooded_solve(&jfo[i], &h, None)?)
            })
            .collect()
    }

    /// The state `sol` with its film stiffness and damping replaced by the frequency-dependent
    /// ones at excitation frequency `omega` (over running speed, positive), the cavity's
    /// storage included: `K(w) = Re Z`, `B(w) = Im Z / w` per pad block, `Z = -dQ/dq` per
    /// unit complex amplitude, from `films` ([`TiltingPadModel::mass_conserving_films`] of
    /// the same state). Its [`TiltingPadSolution::reduced`] at `omega` condenses the pads
    /// with them. Pads that are not loaded keep their quasi-static blocks (none for a
    /// diverging film, the full uniform film's at the transition). One complex sparse LU per
    /// loaded pad whose film re-forms inside it (factored by LU); the others' harmonic blocks
    /// are their quasi-static ones, exactly (`quasi_static_block`).
    pub fn mass_conserving_harmonic(
        &self,
        sol: &TiltingPadSolution,
        films: &[JfoSolution],
        omega: f64,
    ) -> Result<TiltingPadSolution, GeometryError> {
        if !(omega > 0.0) || !omega.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "excitation frequency ratio must be positive and finite, got {omega}"
            )));
        }
        self.jfo_solvers()?;
        let nd = self.dofs.len();
        let mut k = DMatrix::zeros(nd, nd);
        let mut b = DMatrix::zeros(nd, nd);
        let lcp = LcpOptions::default();
        for (i, pad) in self.bearing.pads.iter().enumerate() {
            let (t, r) = (sol.tilts[i], sol.radial[i]);
            let (kp, bp, dofs) = match pad.film_state(sol.x, sol.y, t, r) {
                FilmState::Loaded => {
                    let s = &films[i];
                    let der = self.dofs.pad_derivatives(i, pad, s.grid());
                    let (kp, bp) = if s.factored_by_lu() {
                        harmonic_block(s, &der.fields, omega)?
                    } else {
                        quasi_static_block(s, &der.fields)?
                    };
                    (kp, bp, der.dofs)
                }
                _ => {
                    let blk = self.pad_block(i, sol.x, sol.y, t, r, None, &lcp, false)?;
                    (blk.k, blk.b, blk.dofs)
                }
            };
            for (a, &ka) in dofs.iter().enumerate() {
                for (c, &kc) in dofs.iter().enumerate() {
                    k[(ka, kc)] += kp[(a, c)];
                    b[(ka, kc)] += bp[(a, c)];
                }
            }
        }
        let mut out = sol.clone();
        out.film_stiffness = k;
        out.film_damping = b;
        Ok(out)
    }

    fn jfo_solvers(&self) -> Result<&[Jfo], GeometryError> {
        self.jfo.as_deref().ok_or_else(|| {
            GeometryError::Invalid(
                "this tilting-pad model was not built for mass-conserving cavitation".into(),
            )
        })
    }
}

/// The JFO film of a pad: flooded leading edge, ambient edges and ends.
fn flooded_solve(
    jfo: &Jfo,
    h: &Field,
    warm: Option<&[bool]>,
) -> Result<JfoSolution, reynolds_core::ReynoldsError> {
    jfo.solve(
        h,
        None,
        &Edges::ambient(),
        &Supply::flooded(),
        warm,
        &JfoOptions::default(),
    )
}

/// The block of a loaded pad with a JFO film `h`: generalized forces `Q_a = sum p dh/dq_a dA`,
/// the quasi-static stiffness and damping `K_ab = -sum dp_b dh/dq_a dA` over the pad's
/// coordinates, friction (full Couette shear over the cavity, as for Swift-Stieber), peak
/// pressure, the flow through the leading edge and the side flow (what does not leave
/// through the trailing edge). Warm-started from the partition `warm` when it fits.
pub(super) fn jfo_block(
    jfo: &Jfo,
    h: &Field,
    der: PadDerivatives,
    warm: Option<&[bool]>,
) -> Result<PadBlock, GeometryError> {
    let sol = flooded_solve(jfo, h, warm)?;
    let grid = sol.grid();
    let fields = &der.fields;
    let refs: Vec<&Field> = fields.iter().collect();
    let pert = sol.perturb(&refs)?;
    let n = der.dofs.len();
    let mut q = vec![0.0; n];
    let mut k = DMatrix::zeros(n, n);
    let mut b = DMatrix::zeros(n, n);
    for a in 0..n {
        q[a] = integrate::weighted_field(grid, &sol.p, &fields[a]);
        for c in 0..n {
            k[(a, c)] = -integrate::weighted_field(grid, &pert[c].displacement, &fields[a]);
            b[(a, c)] = -integrate::weighted_field(grid, &pert[c].velocity, &fields[a]);
        }
    }
    let inflow = integrate::leading_edge_inflow(grid, sol.film(), &sol.p);
    Ok(PadBlock {
        port: None,
        dofs: der.dofs,
        q,
        k,
        b,
        friction: integrate::friction(grid, sol.film(), &sol.p),
        peak: integrate::peak(&sol.p),
        flow_in: inflow,
        flow_side: inflow - trailing_outflow(&sol),
        factorizations: sol.iterations + sol.cold_start_factorizations,
        settled: true,
        active: sol.cavitated_set().to_vec(),
    })
}

/// The flow through a pad's trailing edge (liquid share), whole film: the balanced rows'
/// discrete outflow plus the end rows' half volumes (Couette flow at ambient pressure, full
/// film), as for the journal family's lands.
pub fn trailing_outflow(s: &JfoSolution) -> f64 {
    s.mass_balance().outflow + couette_out(s.grid(), s.film(), true)
}

/// The side flow of a JFO film that diverges over the whole pad (no pressure anywhere): the
/// balanced rows carry their leading edge's Couette flow through the cavity unchanged
/// (`theta h` constant), so only the end rows (full film at ambient pressure) differ between
/// what enters and what leaves: `sum (h_lead - h_trail) dz / 2` over them.
/// The film's rate of change `sum_k rate_k dh/dq_k` at nodes and faces, from a pad's film
/// derivatives with respect to the coordinates it depends on.
pub(super) fn film_rate(der: &PadDerivatives, rate: &[f64]) -> Field {
    let combine = |get: fn(&Field) -> &Vec<f64>| -> Vec<f64> {
        let mut v = vec![0.0; get(&der.fields[0]).len()];
        for (f, &k) in der.fields.iter().zip(&der.dofs) {
            for (a, b) in v.iter_mut().zip(get(f)) {
                *a += rate[k] * b;
            }
        }
        v
    };
    Field {
        node: combine(|f| &f.node),
        face_t: combine(|f| &f.face_t),
        face_z: combine(|f| &f.face_z),
    }
}

pub(super) fn diverging_side_flow(grid: &Grid, h: &Field) -> f64 {
    let (nz, nft) = (grid.nz(), grid.n_theta_faces());
    let mut rows = vec![nz - 1];
    if !grid.is_half() {
        rows.push(0);
    }
    rows.iter()
        .map(|&j| 0.5 * grid.dz(j) * (h.face_t[j * nft] - h.face_t[nft - 1 + j * nft]))
        .sum::<f64>()
        * grid.mirror()
}

/// Couette flow of a full film through the trailing edge: of the end rows only (`ends`), or
/// of every row.
pub fn couette_out(grid: &Grid, h: &Field, ends: bool) -> f64 {
    let (nz, nft) = (grid.nz(), grid.n_theta_faces());
    let last = nft - 1;
    let rows: Vec<usize> = if ends {
        let mut r = vec![nz - 1];
        if !grid.is_half() {
            r.push(0);
        }
        r
    } else {
        (0..nz).collect()
    };
    rows.iter()
        .map(|&j| 0.5 * grid.dz(j) * h.face_t[last + j * nft])
        .sum::<f64>()
        * grid.mirror()
}

/// The quasi-static stiffness and damping of one pad's film over its coordinates (film
/// derivatives `fields`), on the film's stored factorization. They are its harmonic ones at
/// every frequency when no film re-forms inside the pad (the film was factored by the
/// Cholesky path: no full node is fed by a cavitated one, so the full rows, which carry the
/// pressure, do not see the cavity's storage; docs/jfo.md, "Linearization").
fn quasi_static_block(
    s: &JfoSolution,
    fields: &[Field],
) -> Result<(DMatrix<f64>, DMatrix<f64>), GeometryError> {
    let grid = s.grid();
    let refs: Vec<&Field> = fields.iter().collect();
    let pert = s.perturb(&refs)?;
    let n = fields.len();
    let k = DMatrix::from_fn(n, n, |a, c| {
        -integrate::weighted_field(grid, &pert[c].displacement, &fields[a])
    });
    let b = DMatrix::from_fn(n, n, |a, c| {
        -integrate::weighted_field(grid, &pert[c].velocity, &fields[a])
    });
    Ok((k, b))
}

/// The harmonic stiffness `Re Z` and damping `Im Z / omega` of one pad's film over its
/// coordinates (film derivatives `fields`).
fn harmonic_block(
    s: &JfoSolution,
    fields: &[Field],
    omega: f64,
) -> Result<(DMatrix<f64>, DMatrix<f64>), GeometryError> {
    let grid = s.grid();
    let refs: Vec<&Field> = fields.iter().collect();
    let resp = s.harmonic(&refs, omega)?;
    let n = fields.len();
    let mut k = DMatrix::zeros(n, n);
    let mut b = DMatrix::zeros(n, n);
    for (c, r) in resp.iter().enumerate() {
        let re: Vec<f64> = r.pressure.iter().map(|v| v.re).collect();
        let im: Vec<f64> = r.pressure.iter().map(|v| v.im).collect();
        for a in 0..n {
            k[(a, c)] = -integrate::weighted_field(grid, &re, &fields[a]);
            b[(a, c)] = -integrate::weighted_field(grid, &im, &fields[a]) / omega;
        }
    }
    Ok((k, b))
}

impl TiltingPadModel {
    /// Hold every pressure-free receding pad of a JFO equilibrium at its just-diverging tilt.
    ///
    /// A pad that the journal recedes from (`a <= 0`) has a film that rises from its leading
    /// edge and may fall again towards its trailing edge. Swift-Stieber loads it as soon as the
    /// film converges anywhere (`g > 0`), but the JFO film re-forms only where the film
    /// becomes thinner than at the flooded leading edge. So over a band of tilts beyond
    /// `g = 0` the JFO pad carries no pressure and has zero moment, and any tilt in the band
    /// balances it. Tilting it back towards `g = 0` only thickens its trailing part, so the
    /// film stays pressure-free. The pad is therefore held at `g = 0`, the Swift-Stieber
    /// convention for an unloaded pad (docs/tilting-pad-equilibrium.md), which makes the
    /// state unique. The journal's forces do not change (the pad carried nothing); the state
    /// is evaluated again there (no factorization for the moved pads, which now diverge).
    pub(super) fn hold_pressure_free(
        &self,
        sol: TiltingPadSolution,
    ) -> Result<TiltingPadSolution, GeometryError> {
        if self.jfo.is_none() {
            return Ok(sol);
        }
        let pairs: Vec<(f64, f64)> = sol.tilts.iter().copied().zip(sol.radial.clone()).collect();
        let mut u = self.dofs.pack(sol.x, sol.y, &pairs);
        let mut moved = false;
        for (k, d) in self.dofs.iter().enumerate() {
            let super::kinematics::Dof::Tilt(i) = *d else {
                continue;
            };
            let pad = &self.bearing.pads[i];
            let (t, r) = (sol.tilts[i], sol.radial[i]);
            let tr = pad.transition(sol.x, sol.y, t, r);
            let loaded = pad.film_state(sol.x, sol.y, t, r) == FilmState::Loaded;
            if loaded && sol.unloaded[i] && tr.a <= 0.0 {
                u[k] -= tr.g;
                moved = true;
            }
        }
        if !moved {
            return Ok(sol);
        }
        let (mut out, _) = self.at_state(&u, None, &LcpOptions::default())?;
        out.factorizations += sol.factorizations;
        out.nested_fallback = sol.nested_fallback;
        Ok(out)
    }
}

impl TiltingPadModel {
    /// The generalized JFO film forces `Q_q = sum p dh/dq dA` at state `u` with the
    /// coordinates moving at `rate` (`dq/dtau`), every pad solved cold (its film rate
    /// `sum_r dh/dq_r rate_r`, quasi-static squeeze term): the nonlinear forces whose central
    /// differences in `u` and `rate` the film stiffness and damping of
    /// [`TiltingPadModel::at_state`] are (docs/jfo-tilting-pad.md, "Validation").
    pub fn mass_conserving_forces(
        &self,
        u: &[f64],
        rate: &[f64],
    ) -> Result<Vec<f64>, GeometryError> {
        if self.injection.iter().any(|p| p.is_some()) {
            return Ok(self.mass_conserving_forces_with_ports(u, rate, None)?.0);
        }
        let jfo = self.jfo_solvers()?;
        let nd = self.dofs.len();
        if u.len() != nd || rate.len() != nd {
            return Err(GeometryError::Invalid(format!(
                "state and rate need {nd} coordinates, got {} and {}",
                u.len(),
                rate.len()
            )));
        }
        let (tilts, radial) = self.dofs.unpack(u);
        let mut q = vec![0.0; nd];
        for (i, pad) in self.bearing.pads.iter().enumerate() {
            let grid = jfo[i].grid();
            let h = pad.film(grid, u[0], u[1], tilts[i], radial[i]);
            let der = self.dofs.pad_derivatives(i, pad, grid);
            let hdot = film_rate(&der, rate);
            let s = jfo[i].solve(
                &h,
                Some(&hdot),
                &Edges::ambient(),
                &Supply::flooded(),
                None,
                &JfoOptions::default(),
            )?;
            for (f, &k) in der.fields.iter().zip(&der.dofs) {
                q[k] += integrate::weighted_field(grid, &s.p, f);
            }
        }
        Ok(q)
    }
}
