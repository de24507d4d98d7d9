//! Fed pockets (jacking, hybrid operation): a pocket with a supply pressure and a restrictor
//! is a deep recess of uniform pressure, closed by restrictor inflow = outflow into the film.
//!
//! # Model
//!
//! A fed pocket is solved as a lumped recess, as the multirecess bearings' recesses
//! (`multirecess/model.rs`): its film is raised by [`DEEP_FILM`] (units of `C`) in the
//! solve, so that its face conductances are `~1e6` times the land's and its pressure is
//! uniform to about `1e-6` relative, while the Couette fluxes telescope (the net Couette
//! flow into the recess is that of the lands at its edges, whatever its depth). Its physical
//! depth enters the friction only (the collar shear over the recess is taken with the real
//! depth); the recess volume's squeeze is the film's squeeze term over the recess area (an
//! incompressible lubricant: no recess compressibility).
//!
//! Each fed pocket is one orifice of a [`reynolds_core::Injection`] whose footprint is the
//! recess's nodes (weights the control-volume areas: the footprint mean is the recess
//! pressure `p_r`), fed by a port held at `P` (port conductance [`HOLD`] times the
//! orifice's). The restrictor law `Q(P_s - p_r)` ([`Law`], the multirecess laws: capillary
//! `Q = g dp`, orifice `Q = k sqrt(dp)`) is linearized at the current recess pressure
//! `p_0`: conductance `G = dQ/d(dp)` and `P = p_0 + Q(P_s - p_0) / G`, so the orifice flow
//! `G (P - p_r) = Q(P_s - p_0) + G (p_0 - p_r)`; one solve per linearization (a capillary
//! needs one), repeated until `p_r` settles ([`CLOSURE_TOL`]). The perturbation solves hold
//! `P` with the conductance `G`: that is the linearized restrictor, so the pad matrices are
//! those with the recess pressures re-balanced.
//!
//! # Units
//!
//! Pressures in `p_u` (the running pad's `mu omega R^2 / C^2`, the largest supply pressure at
//! rest), flows in `q_u = p_u C^3 / mu`, times `1 / t_u`, `t_u = mu R^2 / (p_u C^2)` (`1/omega`
//! when running). The solver's node balance is `12 / w` times the physical flow balance in
//! `q_u` (`w = ln(r_2/r_1) / 2`, the map of the radial width onto `zbar`), so a flow `Q`
//! (m^3/s) is `Q / (q_u w)` in the solver.
//!
//! # At rest
//!
//! Without rotation the solver's Couette source must vanish. The film problem without
//! cavitation is linear, `p = p_c + P phi` (`p_c` the solver's Couette part, `phi` the
//! response to the ports), so two linear (Gumbel) solves with the ports at `LIFT P` and
//! `2 LIFT P` give `P phi = (p_2 - p_1) / LIFT` exactly; [`LIFT`] is large enough that
//! neither solve has a negative pressure to clip (checked). The displacement responses are
//! the same difference; the velocity responses (squeeze, independent of the pressure) are
//! either solve's.

use super::film::PadState;
use super::model::{Operating, PadSolve, Recess, ThrustModel};
use super::pocket::Pocket;
use crate::error::GeometryError;
pub use crate::multirecess::restrictor::Law;
pub use crate::multirecess::{Restrictor, RestrictorKind};
use reynolds_core::grid::{Field, Grid, RadialMap};
use reynolds_core::{Cavitation, Edges, Injection, LcpOptions, Orifice, Port, StaticSolution};

/// Film thickness (units of `C`) added over a fed pocket in the solve.
pub const DEEP_FILM: f64 = 100.0;
/// Port conductance of a held port relative to its orifice's.
pub const HOLD: f64 = 1e12;
/// Recess-pressure change (relative to the largest supply) at which the closure stops.
pub const CLOSURE_TOL: f64 = 1e-12;
/// At rest, the factor on the port pressures of the two linear solves whose difference is
/// the hydrostatic pressure (large enough that neither solve's pressure turns negative,
/// where the Gumbel solve would clip it).
pub const LIFT: f64 = 1e8;
/// Most linearizations of the restrictor laws.
pub const MAX_CLOSURE: usize = 40;

/// How a pocket is fed: supply gauge pressure upstream of its restrictor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PocketFeed {
    pub supply_pressure_pa: f64,
    pub restrictor: Restrictor,
    /// For a restrictor given by its design pressure ratio: the parallel film (m, pad held
    /// level, at rest) at which the pocket's pressure is that ratio of the supply.
    pub design_film_m: Option<f64>,
}

impl PocketFeed {
    /// Checked: positive finite supply; a design-ratio restrictor needs its design film, a
    /// physical orifice its density.
    pub fn new(
        supply_pressure_pa: f64,
        restrictor: Restrictor,
        design_film_m: Option<f64>,
    ) -> Result<PocketFeed, GeometryError> {
        let bad = |s: String| Err(GeometryError::Invalid(s));
        if !(supply_pressure_pa > 0.0) || !supply_pressure_pa.is_finite() {
            return bad(format!(
                "supply-pressure-pa must be positive and finite, got {supply_pressure_pa}"
            ));
        }
        match restrictor {
            Restrictor::Design { pressure_ratio, .. } => {
                if !(pressure_ratio > 0.0 && pressure_ratio < 1.0) {
                    return bad(format!(
                        "restrictor.design-pressure-ratio must lie in (0, 1), got {pressure_ratio}"
                    ));
                }
                if !design_film_m.is_some_and(|h| h > 0.0 && h.is_finite()) {
                    return bad(
                        "restrictor.design-film-m: a restrictor sized by its design pressure \
                         ratio needs the positive film it is sized at"
                            .into(),
                    );
                }
            }
            Restrictor::Capillary {
                diameter_m,
                length_m,
            } => {
                if !(diameter_m > 0.0 && length_m > 0.0) {
                    return bad("restrictor: capillary diameter and length must be positive".into());
                }
            }
            Restrictor::Orifice {
                diameter_m,
                discharge_coefficient,
                density_kg_m3,
            } => {
                let ok = diameter_m > 0.0
                    && discharge_coefficient > 0.0
                    && density_kg_m3.is_some_and(|d| d > 0.0);
                if !ok {
                    return bad(
                        "restrictor: an orifice needs a positive diameter, discharge \
                         coefficient and lubricant density"
                            .into(),
                    );
                }
            }
        }
        Ok(PocketFeed {
            supply_pressure_pa,
            restrictor,
            design_film_m,
        })
    }
}

/// The fed pockets of a pad on its grid: footprints and laws (physical units).
#[derive(Debug, Clone)]
pub struct Feeds {
    /// Per fed pocket: (node, weight) over its footprint, weights summing to 1.
    pub footprints: Vec<Vec<(usize, f64)>>,
    pub feeds: Vec<PocketFeed>,
    /// Per fed pocket sized by a design ratio: its land conductance at the design film
    /// times the viscosity (m^3; NaN otherwise), [`ThrustModel::size_design_restrictors`].
    pub design_land: Vec<f64>,
}

/// The closure's linearization: per fed pocket the solver conductance `G` and held port
/// pressure `P` (solver units).
#[derive(Debug, Clone, PartialEq)]
pub struct Linearized {
    pub g: Vec<f64>,
    pub port: Vec<f64>,
}

impl Feeds {
    /// The fed pockets of `pockets` on `grid` (`map` for the radial fractions).
    pub fn new(
        pockets: &[Pocket],
        beta: f64,
        grid: &Grid,
        map: &RadialMap,
    ) -> Result<Feeds, GeometryError> {
        let rho1 = map.radius(-1.0);
        let zbar = |f: f64| map.zbar(rho1 + f * (1.0 - rho1));
        let mut footprints = Vec::new();
        let mut feeds = Vec::new();
        for (k, p) in pockets.iter().enumerate() {
            let Some(feed) = p.feed else { continue };
            let [t0, t1] = p.circumferential.map(|f| f * beta);
            let [z0, z1] = p.radial.map(zbar);
            let tol = 1e-9 * beta;
            let mut w = Vec::new();
            for j in 0..grid.nz() {
                for i in 0..grid.nt() {
                    let (t, z) = (grid.theta()[i], grid.z()[j]);
                    if t >= t0 - tol && t <= t1 + tol && z > z0 && z < z1 {
                        w.push((grid.idx(i, j), grid.area(i, j)));
                    }
                }
            }
            let s: f64 = w.iter().map(|x| x.1).sum();
            if w.is_empty() || !(s > 0.0) {
                return Err(GeometryError::Invalid(format!(
                    "pocket {k}: no grid node inside it (refine solver.grid)"
                )));
            }
            w.iter_mut().for_each(|x| x.1 /= s);
            footprints.push(w);
            feeds.push(feed);
        }
        let design_land = vec![f64::NAN; feeds.len()];
        Ok(Feeds {
            footprints,
            feeds,
            design_land,
        })
    }

    pub fn is_empty(&self) -> bool {
        self.feeds.is_empty()
    }

    pub fn len(&self) -> usize {
        self.feeds.len()
    }

    /// The recess pressures `w_k^T p` of a node field.
    pub fn means(&self, p: &[f64]) -> Vec<f64> {
        self.footprints
            .iter()
            .map(|w| w.iter().map(|&(m, wm)| wm * p[m]).sum())
            .collect()
    }

    /// The largest supply pressure (Pa): the pressure unit at rest.
    pub fn max_supply_pa(&self) -> f64 {
        self.feeds
            .iter()
            .map(|f| f.supply_pressure_pa)
            .fold(0.0, f64::max)
    }

    /// The restrictor laws (physical units) with the lubricant's viscosity.
    pub fn laws(&self, viscosity_pa_s: f64) -> Vec<Law> {
        self.feeds
            .iter()
            .zip(&self.design_land)
            .map(|(f, m)| {
                Law::new(
                    &f.restrictor,
                    viscosity_pa_s,
                    m / viscosity_pa_s,
                    f.supply_pressure_pa,
                )
            })
            .collect()
    }

    /// Linearize each restrictor law at the recess pressures `r0` (solver units); `p_u`
    /// (Pa) and `q_solver` (m^3/s per solver flow unit) convert the physical laws.
    pub fn linearize(&self, laws: &[Law], r0: &[f64], p_u: f64, q_solver: f64) -> Linearized {
        let mut out = Linearized {
            g: Vec::new(),
            port: Vec::new(),
        };
        for ((law, feed), &r) in laws.iter().zip(&self.feeds).zip(r0) {
            let l = law.scaled(p_u, q_solver);
            let s = feed.supply_pressure_pa / p_u;
            let g = l.conductance(s - r, s);
            out.g.push(g);
            out.port.push(r + l.flow(s - r) / g);
        }
        out
    }

    /// The injection of a linearization (ports held at `lin.port`, or at zero with
    /// `zero_ports`).
    pub fn injection(&self, lin: &Linearized, zero_ports: bool) -> Injection {
        let orifices = self
            .footprints
            .iter()
            .enumerate()
            .map(|(k, w)| Orifice {
                weights: w.clone(),
                conductance: lin.g[k],
                port: k,
            })
            .collect();
        let ports = (0..self.len())
            .map(|k| Port {
                supply_flow: if zero_ports {
                    0.0
                } else {
                    HOLD * lin.g[k] * lin.port[k]
                },
                supply_conductance: HOLD * lin.g[k],
            })
            .collect();
        Injection { orifices, ports }
    }
}

impl ThrustModel {
    /// Size the restrictors given by a design pressure ratio: the land conductance `m` of
    /// each fed pocket with the pad level at its design film, at rest, every fed pocket fed
    /// through an orifice of conductance `G = h^3` from a port at unit pressure:
    /// `m = G (1 - p_r) / p_r`, exact for any `G` since the land is linear; a `G` of the
    /// land's order keeps `1 - p_r` well conditioned (with `G = 1e6 h^3` the ratio came out
    /// 2e-5 off).
    pub(crate) fn size_design_restrictors(&mut self) -> Result<(), GeometryError> {
        let c = self.c();
        for k in 0..self.feeds.len() {
            let Some(hd) = self.feeds.feeds[k].design_film_m else {
                continue;
            };
            let h = hd / c;
            let g0 = h.powi(3);
            let n = self.feeds.len();
            let lin = Linearized {
                g: vec![g0; n],
                port: vec![1.0; n],
            };
            let st = PadState::aligned(h, 0.0, 0.0);
            let (_, _, p) = self.rest_solve(&self.pad.film(&st), &lin)?;
            let r = self.feeds.means(&p)[k];
            // m (solver units) -> m mu (m^3): solver flow q_u w = p_u C^3 w / mu.
            let m_solver = g0 * (1.0 - r) / r;
            self.feeds.design_land[k] = m_solver * c.powi(3) * self.pad.map.half_width();
        }
        Ok(())
    }

    /// The two linear solves at rest with the ports at `LIFT P` and `2 LIFT P` ([`LIFT`]),
    /// and the hydrostatic pressure `(p_2 - p_1) / LIFT` (module docs).
    fn rest_solve(
        &self,
        h: &Field,
        lin: &Linearized,
    ) -> Result<(StaticSolution, StaticSolution, Vec<f64>), GeometryError> {
        let o = LcpOptions::default();
        let e = Edges::ambient();
        let at = |f: f64| {
            let l = Linearized {
                g: lin.g.clone(),
                port: lin.port.iter().map(|p| f * LIFT * p).collect(),
            };
            self.solver.solve_injected(
                h,
                Cavitation::Gumbel,
                &e,
                Some(&self.feeds.injection(&l, false)),
                None,
                &o,
            )
        };
        let (s1, s2) = (at(1.0)?, at(2.0)?);
        let g = &self.pad.grid;
        let interior = (1..g.nz() - 1).flat_map(|j| (1..g.nt() - 1).map(move |i| g.idx(i, j)));
        if let Some(m) = interior.into_iter().find(|&m| !(s1.p[m] > 0.0)) {
            return Err(GeometryError::Invalid(format!(
                "the hydrostatic pressure at rest is not positive at node {m} (a fed pocket \
                 that the lands do not surround?)"
            )));
        }
        let p: Vec<f64> =
            s2.p.iter()
                .zip(&s1.p)
                .map(|(a, b)| (a - b) / LIFT)
                .collect();
        Ok((s2, s1, p))
    }

    /// One pad with fed pockets at film `h` (module docs): the restrictor laws linearized
    /// at the recess pressures until they settle.
    pub(crate) fn solve_fed(
        &self,
        st: &PadState,
        h: &Field,
        warm: Option<&[bool]>,
        op: &Operating,
    ) -> Result<PadSolve, GeometryError> {
        let u = self.units(op);
        let q_solver = u.flow_m3_per_s * self.pad.map.half_width();
        let laws = self.feeds.laws(op.viscosity_pa_s);
        let supply: Vec<f64> = self
            .feeds
            .feeds
            .iter()
            .map(|f| f.supply_pressure_pa / u.pressure_pa)
            .collect();
        let linear = laws.iter().all(|l| matches!(l, Law::Linear { .. }));
        let mut r0: Vec<f64> = supply.iter().map(|s| 0.5 * s).collect();
        let mut warm: Option<Vec<bool>> = warm.map(|w| w.to_vec());
        let mut factorizations = 0;
        for _ in 0..MAX_CLOSURE {
            let lin = self.feeds.linearize(&laws, &r0, u.pressure_pa, q_solver);
            let (sol, rest0, p) = if op.running() {
                let inj = self.feeds.injection(&lin, false);
                let sol = self.solver.solve_injected(
                    h,
                    self.cavitation,
                    &Edges::ambient(),
                    Some(&inj),
                    warm.as_deref(),
                    &LcpOptions::default(),
                )?;
                let p = sol.p.clone();
                (sol, None, p)
            } else {
                let (s1, s0, p) = self.rest_solve(h, &lin)?;
                factorizations += s0.factorizations;
                (s1, Some(s0), p)
            };
            factorizations += sol.factorizations;
            let r = self.feeds.means(&p);
            let change = r
                .iter()
                .zip(&r0)
                .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
            let scale = supply.iter().copied().fold(0.0, f64::max);
            if linear || change <= CLOSURE_TOL * scale {
                let recess = (0..r.len())
                    .map(|k| Recess {
                        pressure: r[k],
                        flow: lin.g[k] * (lin.port[k] - r[k]),
                    })
                    .collect();
                let q = self.pad.generalized(&p);
                let mut sol = sol;
                sol.factorizations = factorizations;
                return Ok(PadSolve {
                    state: *st,
                    sol,
                    q,
                    p,
                    rest0,
                    recess,
                });
            }
            warm = Some(sol.active_set().to_vec());
            r0 = r;
        }
        Err(GeometryError::NotConverged {
            target: "the fed pockets' restrictor balance".into(),
            residual: f64::NAN,
            iterations: MAX_CLOSURE,
        })
    }
}
