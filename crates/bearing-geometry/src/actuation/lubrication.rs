//! The hardware of active lubrication: orifices on the pads, servo valves and the pad pairs
//! they feed, hydraulic chambers, and the mode of operation (see the [`super`] docs).

use crate::error::GeometryError;
use crate::physical::{Physical, Units};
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
