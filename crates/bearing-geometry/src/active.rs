//! Active lubrication of tilting-pad bearings (thesis 2.2, 3.3.2, 4.1.1): oil injected through
//! orifices on the pads, each pad's orifices fed by one port of a servo valve, the valve
//! driven by a feedback law on the journal's motion.
//!
//! # Model
//!
//! * **Orifices** ([`OrificeSite`]): a channel of diameter `d_o` and length `l_o`,
//!   Hagen-Poiseuille conductance `G_o = pi d_o^4 / (128 mu l_o)`, from the port line to the
//!   film; its flow is driven by the flow-weighted mean film pressure over its footprint
//!   ([`reynolds_core::inject`]). The grid of a pad with orifices is refined around them
//!   ([`ActiveLubrication::cells_across`] cells across a diameter).
//! * **Ports and valves** ([`ValveLine`]): valve `v` has ports A (index `2 v`) and B
//!   (`2 v + 1`), feeding the pads of an opposed pair; port A feeds the pad on the positive
//!   side of the valve's axis (direction `axis_deg` from x, in the direction of rotation).
//! * **Statics**: the spool is centred; the flow into a port is the leakage of the centred
//!   spool, `Q_st(P) = c_l (P_s - P) - c_l P` (zero for a zero-lapped valve). The ports are
//!   independent at equilibrium (a four-way valve connects each port only to supply and tank),
//!   so each pad's port pressure is eliminated inside its own film solve.
//! * **Dynamics** (about the equilibrium): the linearized valve of [`servo::ServoValve`]
//!   (`dQ_A = H_v u - K_PQ (P_A - P_B) - 2 c_l P_A`, `dQ_B = -H_v u - ...`), the line
//!   compressibility `V / beta` of each port line, and the controller
//!   `u_v = g_v(j w) s_v` with `s_v` the journal displacement along the valve's axis (or along
//!   its sensor axis: cross-coupled feedback) and
//!   `g_v = G_P + j w G_D` (times the valve's gain scale), limited to the valve's linear range
//!   (thesis eq. 4.1.1). The `K_PQ` term thus enters the perturbation only: it is the slope
//!   of the spool flow at the operating point, as in the thesis's linearized valve (so the
//!   linearization is not the derivative of the static leakage law alone; give `K_PQ` as the
//!   spool's load-pressure slope without the null leakage, which `2 c_l` already adds). The
//!   linear range bounds the displacement and velocity gains (eq. 4.1.1); the voltage of the
//!   pressure feedback `G_c (P_A - P_B)` is not counted in it.
//!
//! # Superposition
//!
//! At an equilibrium the film's responses are computed once: to every mechanical coordinate
//! (displacement and velocity, port pressures held) and to a unit pressure at every port.
//! With `E` the generalized film force per unit port pressure, `N(w) = N_d + j w N_v` the
//! film-side port flow per coordinate, `F` the film-side port flow per unit port pressure,
//! `Y` the valve admittance, `Cap` the line capacitance and `Gamma` the spool flow per
//! journal displacement:
//!
//! ```text
//! (F + Y + j w Cap) dP = Gamma q - N(w) q
//! Z_eff(w) = Z(w) - E (F + Y + j w Cap)^-1 (Gamma - N(w))
//! ```
//!
//! and the pad coordinates are condensed as for a passive bearing. `Gamma` touches only the
//! journal columns, so the reduced 2 x 2 impedance is affine in the valves' complex gains:
//! `Z_red(w, g) = Z_0(w) + sum_v g_v R_v(w)`. [`ActiveDynamics::at_frequency`] computes
//! `Z_0` and `R_v` (small dense algebra, no Reynolds solve); each gain point then costs a few
//! complex multiplications ([`FrequencyTerms::coefficients`]).

use crate::error::GeometryError;
use crate::tilting::{Physical, Reduced, TiltingPadSolution};
use nalgebra::{Complex, DMatrix};
use servo::{Lap, LinearRange, ServoValve};

/// An orifice on a pad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrificeSite {
    /// Pad index (0-based).
    pub pad: usize,
    /// Circumferential position as a fraction of the pad's arc from its leading edge.
    pub position: f64,
    /// Axial position, `zbar = 2 z / L` in [-1, 1] (0: mid-plane).
    pub zbar: f64,
    pub diameter_m: f64,
    pub length_m: f64,
}

/// One servo valve and the pad pair it feeds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ValveLine {
    pub valve: ServoValve,
    /// Direction of the valve's axis (deg from x in the direction of rotation): the
    /// controller senses the journal displacement along it.
    pub axis_deg: f64,
    /// Direction (deg) of the journal displacement the valve's controller senses; `None`: the
    /// valve's own axis. Another direction is cross-coupled feedback (with the sensor at
    /// 90 degrees to the valve, the X-Y coupled law of thesis 4.1.2 with `k_g` large).
    pub sensor_axis_deg: Option<f64>,
    /// Pads fed by port A (on the positive side of the axis) and port B.
    pub pad_a: usize,
    pub pad_b: usize,
    /// Compressibility of each port line, `V / beta` (m^3/Pa); 0 for a stiff line.
    pub line_capacitance_m3_per_pa: f64,
    /// Multiplies the table's gains for this valve (1: the gain axes apply as they are;
    /// 0: this valve is not controlled).
    pub gain_scale: f64,
    /// Feedback of the measured port pressures, `u += G_c (P_A - P_B)` (V/Pa; thesis 2.1:
    /// chamber pressure feedback). It enters the port equations, so the coefficients are
    /// not affine in it: each value is its own set of frequency terms.
    pub pressure_gain_v_per_pa: f64,
}

/// Mode of operation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// No injection: orifices closed.
    Passive,
    /// Static injection from the valves' leakage, gains zero.
    Hybrid,
    /// Static injection and feedback.
    Active,
    /// Control failure, supply lost: no supply pressure, spool frozen at its null; the
    /// ports drain to tank through the spool's leakage.
    SupplyLost,
    /// Control failure, valve stuck at its null: supply present, spool frozen (the
    /// statics of the hybrid bearing, no feedback).
    StuckAtNull,
}

impl Mode {
    /// Whether orifices carry flow.
    pub fn injects(self) -> bool {
        !matches!(self, Mode::Passive)
    }

    /// Whether the controller acts.
    pub fn controlled(self) -> bool {
        matches!(self, Mode::Active)
    }
}

/// Orifices, valves and mode of an actively lubricated bearing.
#[derive(Debug, Clone, PartialEq)]
pub struct ActiveLubrication {
    pub orifices: Vec<OrificeSite>,
    pub valves: Vec<ValveLine>,
    pub mode: Mode,
    /// Grid cells across an orifice diameter after refinement.
    pub cells_across: f64,
    /// Linear range of the valves (thesis eq. 4.1.1).
    pub range: LinearRange,
    /// The valves feed the hydraulic chambers under their pads (thesis 2.1, 3.3.1, 4.2.1)
    /// instead of orifices: the port pressure is the chamber pressure, which pushes the pad
    /// towards the journal (`-A P` on its radial coordinate) and whose volume the pad's
    /// radial motion changes (`A ds/dt`); `line_capacitance_m3_per_pa` is `V / beta` of
    /// chamber and line. The static chamber pressure is the pivot's.
    pub chambers: bool,
}

impl ActiveLubrication {
    /// Number of ports (two per valve).
    pub fn n_ports(&self) -> usize {
        2 * self.valves.len()
    }

    /// The port feeding pad `pad`, if any.
    pub fn port_of_pad(&self, pad: usize) -> Option<usize> {
        self.valves.iter().enumerate().find_map(|(v, l)| {
            if l.pad_a == pad {
                Some(2 * v)
            } else if l.pad_b == pad {
                Some(2 * v + 1)
            } else {
                None
            }
        })
    }

    /// Check against a bearing of `n_pads` pads.
    pub fn validate(&self, n_pads: usize) -> Result<(), GeometryError> {
        let bad = |s: String| Err(GeometryError::Invalid(s));
        for (v, l) in self.valves.iter().enumerate() {
            if l.pad_a >= n_pads || l.pad_b >= n_pads || l.pad_a == l.pad_b {
                return bad(format!(
                    "valve {}: pads {} and {} must be two different pads of {n_pads}",
                    v + 1,
                    l.pad_a + 1,
                    l.pad_b + 1
                ));
            }
            if !(l.line_capacitance_m3_per_pa >= 0.0) || !l.gain_scale.is_finite() {
                return bad(format!(
                    "valve {}: line capacitance must be >= 0 and the gain scale finite",
                    v + 1
                ));
            }
            if !l.axis_deg.is_finite() || !l.sensor_axis_deg.unwrap_or(0.0).is_finite() {
                return bad(format!("valve {}: axes must be finite", v + 1));
            }
        }
        for pad in 0..n_pads {
            let n = self
                .valves
                .iter()
                .filter(|l| l.pad_a == pad || l.pad_b == pad)
                .count();
            if n > 1 {
                return bad(format!("pad {} is fed by {n} valve ports", pad + 1));
            }
        }
        for (o, s) in self.orifices.iter().enumerate() {
            if s.pad >= n_pads {
                return bad(format!("orifice {}: pad {} of {n_pads}", o + 1, s.pad + 1));
            }
            if self.port_of_pad(s.pad).is_none() {
                return bad(format!(
                    "orifice {}: pad {} is fed by no valve",
                    o + 1,
                    s.pad + 1
                ));
            }
            if !(s.position > 0.0 && s.position < 1.0 && s.zbar.abs() < 1.0) {
                return bad(format!(
                    "orifice {}: position must be in (0, 1) of the arc and zbar in (-1, 1)",
                    o + 1
                ));
            }
            if !(s.diameter_m > 0.0) || !(s.length_m > 0.0) {
                return bad(format!(
                    "orifice {}: diameter and length must be positive",
                    o + 1
                ));
            }
        }
        if !(self.cells_across >= 1.0) {
            return bad(format!(
                "cells across an orifice must be >= 1, got {}",
                self.cells_across
            ));
        }
        if self.chambers {
            if !self.orifices.is_empty() {
                return bad("chamber actuation has no orifices".into());
            }
            if matches!(
                self.mode,
                Mode::Hybrid | Mode::SupplyLost | Mode::StuckAtNull
            ) {
                return bad(
                    "chamber actuation: the mode is passive or active (the static chamber pressure is the pivot's)"
                        .into(),
                );
            }
        } else if self.mode.injects() && self.orifices.is_empty() {
            return bad("injection needs at least one orifice".into());
        }
        for (v, l) in self.valves.iter().enumerate() {
            if !l.pressure_gain_v_per_pa.is_finite() {
                return bad(format!("valve {}: pressure gain must be finite", v + 1));
            }
        }
        Ok(())
    }

    /// The static valve side of `port` in solver units: (flow at zero port pressure,
    /// conductance), for the mode.
    pub fn static_supply(&self, port: usize, ph: &Physical) -> (f64, f64) {
        let v = &self.valves[port / 2].valve;
        let units = Units::new(ph);
        match v.leakage() {
            Lap::ZeroLapped => (0.0, 0.0),
            Lap::UnderLapped {
                leakage_m3_per_s_per_pa: c,
                supply_pressure_pa: ps,
            } => {
                let ps = if self.mode == Mode::SupplyLost {
                    0.0
                } else {
                    ps
                };
                (c * ps / units.flow, 2.0 * c * units.pressure / units.flow)
            }
        }
    }

    /// The same lubrication with every valve's pressure-feedback gain set to
    /// `gain_v_per_pa` times its gain scale.
    pub fn with_pressure_gain(&self, gain_v_per_pa: f64) -> Self {
        let mut out = self.clone();
        for l in &mut out.valves {
            l.pressure_gain_v_per_pa = gain_v_per_pa * l.gain_scale;
        }
        out
    }

    /// The same lubrication with every under-lapped valve supplied at `supply_pressure_pa`.
    pub fn with_supply_pressure(&self, supply_pressure_pa: f64) -> Result<Self, GeometryError> {
        let mut out = self.clone();
        for l in &mut out.valves {
            if let Lap::UnderLapped {
                leakage_m3_per_s_per_pa,
                ..
            } = l.valve.leakage()
            {
                l.valve = l
                    .valve
                    .with_leakage(Lap::UnderLapped {
                        leakage_m3_per_s_per_pa,
                        supply_pressure_pa,
                    })
                    .map_err(|e| GeometryError::Invalid(e.to_string()))?;
            }
        }
        Ok(out)
    }
}

/// Physical units of the solver quantities.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Units {
    /// Pa per solver pressure unit, `mu Omega R^2 / C^2`.
    pub pressure: f64,
    /// m^3/s per solver flow unit, `Omega R C L / 2`.
    pub flow: f64,
    /// m per solver length unit (the clearance).
    pub length: f64,
    /// Running speed, rad/s.
    pub speed: f64,
}

impl Units {
    pub fn new(ph: &Physical) -> Units {
        Units {
            pressure: ph.viscosity_pa_s * ph.speed_rad_s * ph.radius_m.powi(2)
                / ph.clearance_m.powi(2),
            flow: ph.speed_rad_s * ph.radius_m * ph.clearance_m * ph.length_m / 2.0,
            length: ph.clearance_m,
            speed: ph.speed_rad_s,
        }
    }
}

/// The film's lumped responses at an equilibrium (solver units).
#[derive(Debug, Clone, PartialEq)]
pub struct PortLinearization {
    /// Generalized film force on every coordinate per unit port pressure (n_dof x n_ports).
    pub force_per_pressure: DMatrix<f64>,
    /// Film-side port flow per coordinate displacement and velocity (n_ports x n_dof).
    pub flow_per_displacement: DMatrix<f64>,
    pub flow_per_velocity: DMatrix<f64>,
    /// Film-side port flow per unit port pressure (n_ports x n_ports).
    pub flow_per_pressure: DMatrix<f64>,
    /// Static port pressures and flows into the film.
    pub pressures: Vec<f64>,
    pub flows: Vec<f64>,
}

/// The valve and controller side of the lumped dynamics, in solver units, for one
/// equilibrium: see the module docs.
#[derive(Debug, Clone)]
pub struct ActiveDynamics<'a> {
    sol: &'a TiltingPadSolution,
    lub: &'a ActiveLubrication,
    units: Units,
}

/// `Z_0(w)` and `R_v(w)` at one frequency, and what a gain point needs to evaluate its
/// coefficients.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyTerms {
    /// Frequency ratio.
    pub w: f64,
    /// Excitation frequency, rad/s.
    pub w_rad_s: f64,
    pub z0: [[Complex<f64>; 2]; 2],
    /// Per valve: the change of `Z_red` per unit complex gain (V/m).
    pub r: Vec<[[Complex<f64>; 2]; 2]>,
    /// Per valve: its gain scale.
    pub scale: Vec<f64>,
    pub range: LinearRange,
}

/// Controller gains of one table point: proportional (V/m) and derivative (V s/m), applied to
/// every valve (times its gain scale).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gains {
    pub p_v_per_m: f64,
    pub d_v_s_per_m: f64,
}

impl FrequencyTerms {
    /// Reduced coefficients for `gains`, with the linear range applied per valve, and whether
    /// any valve saturated.
    pub fn coefficients(&self, gains: Gains) -> (Reduced, bool) {
        self.coefficients_with(&mut |_| gains)
    }

    /// [`FrequencyTerms::coefficients`] with gains per valve (`gains[v]` for valve `v`,
    /// times its gain scale): a named gain set.
    pub fn coefficients_per_valve(&self, gains: &[Gains]) -> (Reduced, bool) {
        self.coefficients_with(&mut |v| {
            gains.get(v).copied().unwrap_or(Gains {
                p_v_per_m: 0.0,
                d_v_s_per_m: 0.0,
            })
        })
    }

    fn coefficients_with(&self, gains: &mut dyn FnMut(usize) -> Gains) -> (Reduced, bool) {
        let mut z = self.z0;
        let mut saturated = false;
        for (v, (r, &s)) in self.r.iter().zip(&self.scale).enumerate() {
            let gv = gains(v);
            let g = Complex::new(s * gv.p_v_per_m, s * self.w_rad_s * gv.d_v_s_per_m);
            if g.norm() == 0.0 {
                continue;
            }
            let limit = self.range.max_gain_v_per_m();
            let g = if g.norm() > limit {
                saturated = true;
                g * (limit / g.norm())
            } else {
                g
            };
            for a in 0..2 {
                for b in 0..2 {
                    z[a][b] += g * r[a][b];
                }
            }
        }
        let mut k = [[0.0; 2]; 2];
        let mut c = [[0.0; 2]; 2];
        for a in 0..2 {
            for b in 0..2 {
                k[a][b] = z[a][b].re;
                c[a][b] = z[a][b].im / self.w;
            }
        }
        (Reduced { k, b: c }, saturated)
    }
}

impl<'a> ActiveDynamics<'a> {
    /// The lumped dynamics of `sol` (which must carry a [`PortLinearization`]).
    pub fn new(
        sol: &'a TiltingPadSolution,
        lub: &'a ActiveLubrication,
        ph: &Physical,
    ) -> Result<Self, GeometryError> {
        if sol.ports.is_none() {
            return Err(GeometryError::Invalid(
                "the solution carries no port linearization".into(),
            ));
        }
        Ok(ActiveDynamics {
            sol,
            lub,
            units: Units::new(ph),
        })
    }

    /// The port matrix `M = F + Y + j w Cap` and the journal spool-flow matrix `Gamma_v` per
    /// unit gain for each valve (n_ports x 2), at frequency ratio `w`.
    fn lumped(&self, w: f64) -> (DMatrix<Complex<f64>>, Vec<DMatrix<Complex<f64>>>) {
        let pl = self.sol.ports.as_ref().expect("checked in new");
        let np = self.lub.n_ports();
        let u = &self.units;
        let w_rad = w * u.speed;
        let mut m = DMatrix::from_fn(np, np, |r, c| {
            Complex::new(pl.flow_per_pressure[(r, c)], 0.0)
        });
        let mut gammas = Vec::with_capacity(self.lub.valves.len());
        for (v, l) in self.lub.valves.iter().enumerate() {
            let (a, b) = (2 * v, 2 * v + 1);
            let y = l.valve.port_admittance_m3_per_s_per_pa();
            let ys = u.pressure / u.flow;
            m[(a, a)] += y[0][0] * ys;
            m[(a, b)] += y[0][1] * ys;
            m[(b, a)] += y[1][0] * ys;
            m[(b, b)] += y[1][1] * ys;
            let cap = Complex::new(0.0, w * u.speed * l.line_capacitance_m3_per_pa * ys);
            m[(a, a)] += cap;
            m[(b, b)] += cap;
            let hv_raw = l.valve.at_frequency(w_rad);
            if self.lub.mode.controlled() && l.pressure_gain_v_per_pa != 0.0 {
                // u += G_c (P_A - P_B): spool flow H_v u into A, out of B; moved to the left.
                let hp = Complex::new(hv_raw.re, hv_raw.im) * l.pressure_gain_v_per_pa * ys;
                m[(a, a)] -= hp;
                m[(a, b)] += hp;
                m[(b, a)] += hp;
                m[(b, b)] -= hp;
            }
            // Spool flow per unit gain (V/m) per unit journal displacement (C):
            // H_v(j w) * C / flow unit, along the axis.
            let hv = Complex::new(hv_raw.re, hv_raw.im) * (u.length / u.flow);
            let (sa, ca) = l
                .sensor_axis_deg
                .unwrap_or(l.axis_deg)
                .to_radians()
                .sin_cos();
            let mut g = DMatrix::zeros(np, 2);
            if self.lub.mode.controlled() {
                g[(a, 0)] = hv * ca;
                g[(a, 1)] = hv * sa;
                g[(b, 0)] = -hv * ca;
                g[(b, 1)] = -hv * sa;
            }
            gammas.push(g);
        }
        (m, gammas)
    }

    /// `Z_eff(w)` over all coordinates for explicit complex gains per valve (V/m), without
    /// the affine shortcut: the controller inside the lumped linear system. Used to check
    /// [`ActiveDynamics::at_frequency`].
    pub fn impedance_with_gains(
        &self,
        w: f64,
        gains: &[Complex<f64>],
    ) -> Result<DMatrix<Complex<f64>>, GeometryError> {
        let w = if w == 0.0 { 1e-6 } else { w };
        let pl = self.sol.ports.as_ref().expect("checked in new");
        let (m, gammas) = self.lumped(w);
        let z = self.sol.impedance(w);
        let n = z.nrows();
        let np = m.nrows();
        let mut rhs = DMatrix::from_fn(np, n, |r, c| {
            -Complex::new(
                pl.flow_per_displacement[(r, c)],
                w * pl.flow_per_velocity[(r, c)],
            )
        });
        for (g, gv) in gammas.iter().zip(gains) {
            for r in 0..np {
                for c in 0..2 {
                    rhs[(r, c)] += g[(r, c)] * gv;
                }
            }
        }
        let dp = m
            .lu()
            .solve(&rhs)
            .ok_or_else(|| GeometryError::Invalid("singular port system".into()))?;
        let e = DMatrix::from_fn(n, np, |r, c| {
            Complex::new(pl.force_per_pressure[(r, c)], 0.0)
        });
        Ok(z - e * dp)
    }

    /// `Z_0(w)` and the per-valve gain terms `R_v(w)` (module docs).
    /// At `w = 0` the damping is the limit `Im Z / w` for small `w`, evaluated at `w = 1e-6`
    /// (as [`TiltingPadSolution::reduced`]).
    pub fn at_frequency(&self, w: f64) -> Result<FrequencyTerms, GeometryError> {
        if !(w >= 0.0) || !w.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "frequency ratio must be >= 0 and finite, got {w}"
            )));
        }
        let w = if w == 0.0 { 1e-6 } else { w };
        let pl = self.sol.ports.as_ref().expect("checked in new");
        let (m, gammas) = self.lumped(w);
        let z = self.sol.impedance(w);
        let n = z.nrows();
        let np = m.nrows();
        let e = DMatrix::from_fn(n, np, |r, c| {
            Complex::new(pl.force_per_pressure[(r, c)], 0.0)
        });
        let nw = DMatrix::from_fn(np, n, |r, c| {
            Complex::new(
                pl.flow_per_displacement[(r, c)],
                w * pl.flow_per_velocity[(r, c)],
            )
        });
        let lu = m.lu();
        let minv_n = lu
            .solve(&nw)
            .ok_or_else(|| GeometryError::Invalid("singular port system".into()))?;
        // Passive-with-ports impedance: Z + E M^-1 N(w).
        let zp = &z + &e * minv_n;
        // Per valve: Delta_v = -E M^-1 Gamma_v (n x 2).
        let deltas: Vec<DMatrix<Complex<f64>>> = gammas
            .iter()
            .map(|g| {
                let s = lu.solve(g).unwrap_or_else(|| DMatrix::zeros(np, 2));
                -(&e * s)
            })
            .collect();
        let mut z0 = [[zp[(0, 0)], zp[(0, 1)]], [zp[(1, 0)], zp[(1, 1)]]];
        let mut r: Vec<[[Complex<f64>; 2]; 2]> = deltas
            .iter()
            .map(|d| [[d[(0, 0)], d[(0, 1)]], [d[(1, 0)], d[(1, 1)]]])
            .collect();
        // The ports couple the pads of a pair (the valve's load-pressure term), so the pad
        // coordinates are condensed together, not pad by pad. A coordinate with an empty
        // row and column (a fully cavitated pad with nothing holding it) carries nothing and
        // is left out, as the passive reduction skips such a pad.
        let nn = zp.nrows();
        let keep: Vec<usize> = (2..nn)
            .filter(|&k| (0..nn).any(|j| zp[(k, j)].norm() > 1e-300 || zp[(j, k)].norm() > 1e-300))
            .collect();
        if !keep.is_empty() {
            let m = keep.len();
            let zpp = DMatrix::from_fn(m, m, |a, b| zp[(keep[a], keep[b])]);
            let inv = zpp
                .try_inverse()
                .ok_or_else(|| GeometryError::Invalid("singular pad impedance".into()))?;
            let zjp = DMatrix::from_fn(2, m, |a, b| zp[(a, keep[b])]);
            let zpj = DMatrix::from_fn(m, 2, |a, b| zp[(keep[a], b)]);
            let zjp_inv = zjp * inv;
            let corr = &zjp_inv * zpj;
            for i in 0..2 {
                for j in 0..2 {
                    z0[i][j] -= corr[(i, j)];
                }
            }
            for (rv, d) in r.iter_mut().zip(&deltas) {
                let dp = DMatrix::from_fn(m, 2, |a, b| d[(keep[a], b)]);
                let c = &zjp_inv * dp;
                for i in 0..2 {
                    for j in 0..2 {
                        rv[i][j] -= c[(i, j)];
                    }
                }
            }
        }
        Ok(FrequencyTerms {
            w,
            w_rad_s: w * self.units.speed,
            z0,
            r,
            scale: self.lub.valves.iter().map(|l| l.gain_scale).collect(),
            range: self.lub.range,
        })
    }
}

/// Reduce a full impedance over journal and pad coordinates to the journal's 2 x 2 (pad blocks
/// inverted as a whole), as coefficients at frequency ratio `w`.
pub fn reduce_dense(z: &DMatrix<Complex<f64>>, w: f64) -> Option<Reduced> {
    let w = if w == 0.0 { 1e-6 } else { w };
    let n = z.nrows();
    let mut zr = [[z[(0, 0)], z[(0, 1)]], [z[(1, 0)], z[(1, 1)]]];
    if n > 2 {
        let zpp = z.view((2, 2), (n - 2, n - 2)).clone_owned();
        let inv = zpp.try_inverse()?;
        let corr = z.view((0, 2), (2, n - 2)).clone_owned() * inv * z.view((2, 0), (n - 2, 2));
        for i in 0..2 {
            for j in 0..2 {
                zr[i][j] -= corr[(i, j)];
            }
        }
    }
    let mut k = [[0.0; 2]; 2];
    let mut b = [[0.0; 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            k[i][j] = zr[i][j].re;
            b[i][j] = zr[i][j].im / w;
        }
    }
    Some(Reduced { k, b })
}
