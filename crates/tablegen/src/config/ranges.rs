//! The ranges of the physical inputs whose solve has no natural bound: beyond them the
//! algebra overflows (a valve gain of 1e300 m^3/s/V gives NaN coefficients) long before the
//! value means a machine. Each range is generous (orders of magnitude around the values
//! of real servo valves and rigs) and documented in the README's config reference.

use super::{rule, ConfigError};
use crate::number::num;

/// An inclusive range `[min, max]`, or `(0, max]` with `min = 0` and `positive`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    pub min: f64,
    pub max: f64,
    /// Whether `min` itself is excluded (a value that must be positive).
    pub positive: bool,
}

/// `(0, max]`.
pub const fn positive_up_to(max: f64) -> Bounds {
    Bounds {
        min: 0.0,
        max,
        positive: true,
    }
}

/// `[min, max]`.
pub const fn within(min: f64, max: f64) -> Bounds {
    Bounds {
        min,
        max,
        positive: false,
    }
}

/// `solver.accuracy`, the relative discretization error each point is refined to:
/// [1e-5, 0.5] (below 1e-5 no grid of the ladder gets there; above 0.5 the estimate is not
/// an accuracy).
pub const ACCURACY: Bounds = within(1e-5, 0.5);
/// Flow gain of a servo valve (m^3/s per V): (0, 1].
pub const VALVE_GAIN: Bounds = positive_up_to(1.0);
/// Natural frequency of a servo valve (Hz): (0, 1e5].
pub const VALVE_NATURAL_FREQUENCY_HZ: Bounds = positive_up_to(1e5);
/// Damping ratio of a servo valve: (0, 100].
pub const VALVE_DAMPING_RATIO: Bounds = positive_up_to(100.0);
/// Pressure-flow coefficient, leakage and line capacitance of a valve (m^3/s/Pa, m^3/Pa):
/// [0, 1e-6].
pub const VALVE_CONDUCTANCE: Bounds = within(0.0, 1e-6);
/// Orifice diameter (m): [1e-5, 1] (below about 1e-7 m the refined pad grid puts no node
/// inside the orifice; real orifices are 0.5 to 3 mm; the upper end is also bounded by
/// the bearing length).
pub const ORIFICE_DIAMETER_M: Bounds = within(1e-5, 1.0);
/// Area of a pivot's hydraulic chamber (m^2): (0, 1] (a pad of a 0.1 m bearing has
/// 3.5e-3 m^2; at 1e300 the equilibrium search does not end).
pub const CHAMBER_AREA_M2: Bounds = positive_up_to(1.0);
/// Static pressure of a pivot's chamber (Pa, gauge), `pivot.pressure-pa` and
/// `sweep.chamber-pressure-pa`: [-1e9, 1e9].
pub const CHAMBER_PRESSURE_PA: Bounds = within(-1e9, 1e9);
/// Volume of a hydraulic chamber and its line (m^3): (0, 1].
pub const CHAMBER_VOLUME_M3: Bounds = positive_up_to(1.0);
/// Bulk modulus of the oil (Pa): [1e5, 1e12].
pub const BULK_MODULUS_PA: Bounds = within(1e5, 1e12);
/// Pressure-feedback gains (V/Pa), `active.valve.pressure-gain-v-per-pa` and
/// `sweep.gain-pressure`: [-1, 1].
pub const PRESSURE_GAIN: Bounds = within(-1.0, 1.0);
/// Sommerfeld number of a point (`sweep.sommerfeld`): [1e-6, 1e6].
pub const SOMMERFELD: Bounds = within(1e-6, 1e6);
/// Running speed (rpm), `sweep.speed-rpm` and `operating.speed-rpm`: (0, 1e7].
pub const SPEED_RPM: Bounds = positive_up_to(1e7);
/// Static load (N), `sweep.load-n`: (0, 1e10].
pub const LOAD_N: Bounds = positive_up_to(1e10);
/// Excitation frequency ratio: [0, 1000].
pub const FREQUENCY_RATIO: Bounds = within(0.0, 1000.0);
/// Excitation frequency (Hz): [0, 1e6].
pub const FREQUENCY_HZ: Bounds = within(0.0, 1e6);

impl Bounds {
    /// Whether `x` lies in the range (NaN does not).
    pub fn contains(&self, x: f64) -> bool {
        let above_min = if self.positive {
            x > self.min
        } else {
            x >= self.min
        };
        above_min && x <= self.max
    }

    /// The range as the messages and the README write it: `(0, 1]`, `[0, 1e-6]`.
    pub fn text(&self) -> String {
        let open = if self.positive { '(' } else { '[' };
        format!("{open}{}, {}]", num(self.min), num(self.max))
    }

    /// Refuse `x` outside the range, naming `key`.
    pub fn check(&self, key: &str, x: f64) -> Result<(), ConfigError> {
        if self.contains(x) {
            return Ok(());
        }
        let what = match (self.positive, self.min == 0.0) {
            (true, _) => "must be positive and finite, in",
            (false, true) => "must be finite and >= 0, in",
            (false, false) => "must be in",
        };
        Err(rule(key, format!("{what} {}, got {}", self.text(), num(x))))
    }

    /// Refuse any value of `values` outside the range, naming `key`.
    pub fn check_all(&self, key: &str, values: &[f64]) -> Result<(), ConfigError> {
        values.iter().try_for_each(|&x| self.check(key, x))
    }
}
