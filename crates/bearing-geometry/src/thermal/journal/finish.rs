//! The converged point: dimensional results, per-land outputs and the friction and flows of
//! the variable-viscosity film.

use super::mixing::trailing;
use super::setup::viscous_friction;
use super::{JournalOperating, LandEnergy, LandThermal, ThermalJournalSolution};
use crate::journal::{Model, PointSolution};
use reynolds_core::thermal::Temperature;
use reynolds_core::StaticSolution;

/// The scales of a converged point.
pub(super) struct Converged<'a> {
    pub(super) op: &'a JournalOperating,
    pub(super) mu_ref: f64,
    pub(super) dt0: f64,
    pub(super) area: f64,
    pub(super) len: f64,
}

impl Converged<'_> {
    #[allow(clippy::too_many_arguments)]
    pub(super) fn finish(
        &self,
        mut point: PointSolution,
        frozen: Model,
        films: &[StaticSolution],
        lands: &[LandEnergy],
        fields: Vec<Temperature>,
        t_in: &[f64],
        shares: &[f64],
        ratios: Vec<Vec<f64>>,
        feeder: &[usize],
    ) -> ThermalJournalSolution {
        let (r, c, om) = (self.op.radius_m, self.op.clearance_m, self.op.speed_rad_s);
        let ts = self.op.supply_temperature_c;
        let to_c = |tb: f64| ts + self.dt0 * tb;
        let flow_unit = om * r * c * self.len / 2.0;
        let heat_unit = self.mu_ref * om * om * r * r / c * self.area;
        let n = lands.len();
        let (mut friction, mut flow_in, mut flow_side) = (0.0, 0.0, 0.0);
        let (mut mu_area, mut full_area) = (0.0, 0.0);
        let (mut heat_out, mut flow_out) = (0.0, 0.0);
        let (mut diss, mut shaft, mut bush, mut supply_total) = (0.0, 0.0, 0.0, 0.0);
        let mut cavity = 0.0;
        let mut out_lands = Vec::with_capacity(n);
        for (k, ((l, t), sol)) in lands.iter().zip(fields).zip(films).enumerate() {
            let g = sol.grid();
            let ratio = &ratios[k];
            friction += viscous_friction(g, sol.film(), &sol.p, Some(ratio));
            let nft = g.n_theta_faces();
            let lead: f64 = (0..g.nz()).map(|j| l.flows.face_t[j * nft]).sum();
            let (q_tr, h_tr) = trailing(g, &l.flows, &t.t);
            flow_in += lead;
            flow_side += t.outflow - q_tr;
            for (m, &cav) in sol.cavitated.iter().enumerate() {
                if !cav {
                    let a = g.area(m % g.nt(), m / g.nt());
                    mu_area += ratio[m] * a;
                    full_area += a;
                }
            }
            let prev = feeder[k];
            let carried = shares[k] * l.q_in;
            let supply = l.q_in - carried;
            let prev_tr = if lands[prev].q_tr > 0.0 {
                (lands[prev].heat_tr0 + lands[prev].heat_tr1 * t_in[prev]) / lands[prev].q_tr
            } else {
                0.0
            };
            heat_out += t.convected_out - carried * prev_tr;
            flow_out += t.outflow - carried;
            diss += t.dissipation;
            shaft += t.shaft_heat;
            bush += t.bush_heat;
            cavity += l.flows.undissipated_shear;
            supply_total += supply;
            let tmax = t.t.iter().copied().fold(f64::MIN, f64::max);
            let tpad = t.bush_surface.iter().copied().fold(f64::MIN, f64::max);
            out_lands.push(LandThermal {
                temperature_c: t.t.iter().map(|&x| to_c(x)).collect(),
                bush_surface_c: t.bush_surface.iter().map(|&x| to_c(x)).collect(),
                viscosity_ratio: ratio.clone(),
                inlet_temperature_c: to_c(t_in[k]),
                trailing_temperature_c: to_c(if q_tr > 0.0 { h_tr / q_tr } else { t_in[k] }),
                tmax_c: to_c(tmax),
                tpad_max_c: to_c(tpad),
                inflow_m3_per_s: l.q_in * flow_unit,
                carried_m3_per_s: carried * flow_unit,
                supply_m3_per_s: supply * flow_unit,
                trailing_m3_per_s: q_tr * flow_unit,
                balance: t,
            });
        }
        point.friction = friction;
        point.flow_in = flow_in;
        point.flow_side = flow_side;
        let max = |f: fn(&LandThermal) -> f64| out_lands.iter().map(f).fold(f64::MIN, f64::max);
        ThermalJournalSolution {
            point,
            frozen,
            mu_ref_pa_s: self.mu_ref,
            delta_t0_k: self.dt0,
            tmax_c: max(|l| l.tmax_c),
            tpad_max_c: max(|l| l.tpad_max_c),
            tout_c: to_c(heat_out / flow_out),
            effective_viscosity_pa_s: self.mu_ref * mu_area / full_area,
            friction_power_w: diss * heat_unit,
            flow_required_m3_per_s: supply_total * flow_unit,
            shaft_heat_w: shaft * heat_unit,
            bush_heat_w: bush * heat_unit,
            cavity_shear_w: cavity * heat_unit,
            lands: out_lands,
            picard_iterations: 0,
            reynolds_factorizations: 0,
            energy_sweeps: 0,
            energy_factorizations: 0,
            frozen_nodes: 0,
            frozen_pressure: 0.0,
            picard_residual: 0.0,
            shaft_temperature_c: None,
        }
    }
}
