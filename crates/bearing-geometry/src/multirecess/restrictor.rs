//! Restrictor flow laws `Q(dp)`, `dp = P_s - P_r`, in physical units, and their sizing from
//! a design pressure ratio.
//!
//! - capillary: `Q = g dp`, `g = pi d^4 / (128 mu l)`;
//! - orifice: `Q = k sign(dp) sqrt(|dp|)`, `k = C_d (pi d^2 / 4) sqrt(2 / rho)`.
//!
//! Design (journal centred, zero speed, every recess at `beta P_s` by symmetry): the lands
//! take `Q = m beta P_s` from each recess, `m` the land conductance of one recess (m^3/(s Pa),
//! computed by the model from the same discretization, so that the design is exact on the
//! grid). Capillary: `g (1 - beta) P_s = m beta P_s`, `g = m beta / (1 - beta)`. Orifice:
//! `k sqrt((1 - beta) P_s) = m beta P_s`, `k = m beta P_s / sqrt((1 - beta) P_s)`.

use super::bearing::{Restrictor, RestrictorKind};

/// A restrictor's flow law (physical units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Law {
    /// `Q = g dp` (m^3/(s Pa)).
    Linear { g: f64 },
    /// `Q = k sign(dp) sqrt(|dp|)` (m^3/(s Pa^0.5)).
    Sqrt { k: f64 },
}

/// Smallest pressure drop (relative to the supply pressure) at which the orifice's
/// conductance is evaluated (it is infinite at zero drop).
const MIN_RELATIVE_DROP: f64 = 1e-12;

impl Law {
    /// The law of a restrictor; `m` is the land conductance of one recess and `ps` the
    /// supply pressure (used by [`Restrictor::Design`] only).
    pub fn new(r: &Restrictor, viscosity_pa_s: f64, m: f64, ps: f64) -> Law {
        match *r {
            Restrictor::Capillary {
                diameter_m,
                length_m,
            } => Law::Linear {
                g: std::f64::consts::PI * diameter_m.powi(4) / (128.0 * viscosity_pa_s * length_m),
            },
            Restrictor::Orifice {
                diameter_m,
                discharge_coefficient,
                density_kg_m3,
            } => Law::Sqrt {
                k: discharge_coefficient
                    * std::f64::consts::FRAC_PI_4
                    * diameter_m.powi(2)
                    * (2.0 / density_kg_m3.unwrap_or(f64::NAN)).sqrt(),
            },
            Restrictor::Design {
                kind: RestrictorKind::Capillary,
                pressure_ratio: b,
            } => Law::Linear {
                g: m * b / (1.0 - b),
            },
            Restrictor::Design {
                kind: RestrictorKind::Orifice,
                pressure_ratio: b,
            } => Law::Sqrt {
                k: m * b * ps / ((1.0 - b) * ps).sqrt(),
            },
        }
    }

    /// Flow through the restrictor for the drop `dp`.
    pub fn flow(&self, dp: f64) -> f64 {
        match *self {
            Law::Linear { g } => g * dp,
            Law::Sqrt { k } => k * dp.signum() * dp.abs().sqrt(),
        }
    }

    /// `dQ/d(dp)` at the drop `dp`; `scale` is the supply pressure (for the orifice's floor).
    pub fn conductance(&self, dp: f64, scale: f64) -> f64 {
        match *self {
            Law::Linear { g } => g,
            Law::Sqrt { k } => 0.5 * k / dp.abs().max(MIN_RELATIVE_DROP * scale).sqrt(),
        }
    }

    /// Recess pressure ratio `beta` with the journal centred at rest, lands of conductance `m`
    /// per recess, supply `ps`: `Q(ps (1 - beta)) = m beta ps` (for the orifice, with
    /// `u = sqrt(1 - beta)`: `m ps u^2 + k sqrt(ps) u - m ps = 0`).
    pub fn centred_ratio(&self, m: f64, ps: f64) -> f64 {
        match *self {
            Law::Linear { g } => g / (g + m),
            Law::Sqrt { k } => {
                let b = k * ps.sqrt();
                let u = (-b + (b * b + 4.0 * m * m * ps * ps).sqrt()) / (2.0 * m * ps);
                1.0 - u * u
            }
        }
    }

    /// The same law in solver units: pressures in `p_unit` (Pa), flows in `q_unit` (m^3/s).
    pub fn scaled(&self, p_unit: f64, q_unit: f64) -> Law {
        match *self {
            Law::Linear { g } => Law::Linear {
                g: g * p_unit / q_unit,
            },
            Law::Sqrt { k } => Law::Sqrt {
                k: k * p_unit.sqrt() / q_unit,
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The designed restrictors pass `m beta P_s` at the drop `(1 - beta) P_s`.
    #[test]
    fn design_balances_the_lands() {
        let (m, ps, b) = (2.0e-11, 3.0e6, 0.4);
        for kind in [RestrictorKind::Capillary, RestrictorKind::Orifice] {
            let r = Restrictor::Design {
                kind,
                pressure_ratio: b,
            };
            let law = Law::new(&r, 0.02, m, ps);
            let q = law.flow((1.0 - b) * ps);
            assert!((q / (m * b * ps) - 1.0).abs() < 1e-14, "{kind:?}: {q}");
            assert!(
                (law.centred_ratio(m, ps) - b).abs() < 1e-12,
                "{kind:?} ratio"
            );
        }
    }

    /// The orifice's conductance is the derivative of its flow (central difference).
    #[test]
    fn orifice_conductance_is_the_derivative() {
        let law = Law::Sqrt { k: 3.0e-9 };
        let (dp, d) = (2.0e5, 1.0);
        let fd = (law.flow(dp + d) - law.flow(dp - d)) / (2.0 * d);
        assert!((law.conductance(dp, 1e6) / fd - 1.0).abs() < 1e-9);
    }
}
