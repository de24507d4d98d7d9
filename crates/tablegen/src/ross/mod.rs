//! A physical bearing read from a dimensionless table, and its export to ROSS.
//!
//! [`PhysicalBearing`] holds the bearing's size, oil and load (SI) and turns the tables'
//! dimensionless groups (DESIGN.md) into physical values at a speed:
//!
//! - Sommerfeld number `S = mu N L D (R/C)^2 / W`, `N` in rev/s, `R = D/2`;
//! - stiffness `k = K W / C` (N/m), damping `b = B W / (C Omega)` (N s/m),
//!   `Omega = 2 pi N` (rad/s).
//!
//! [`ross_bearing`] evaluates a table at the Sommerfeld number of each speed (fixed load)
//! and, where the table has several `freq_ratio` values, at each excitation frequency, and
//! gives the coefficients in ROSS's frame ([`to_ross_frame`]);
//! [`RossBearing::to_toml`] writes them in the layout that ROSS's
//! `BearingElement.load()` reads (ROSS 3.1: the keys that `BearingElement.save()` writes).
//!
//! ```
//! use std::path::Path;
//! use tablegen::interp::GridTable;
//! use tablegen::ross::{ross_bearing, ExportOptions, PhysicalBearing};
//!
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tables/golden/lund_thomsen_ld05.h5");
//! let table = GridTable::open(Path::new(path)).unwrap();
//! let bearing = PhysicalBearing::new(0.1, 0.05, 1e-4, 0.03, 2000.0).unwrap();
//! let export = ross_bearing(&table, &bearing, &[3000.0, 6000.0], &ExportOptions::default()).unwrap();
//! let text = export.to_toml("example");
//! assert!(text.contains("[BearingElement_bearing]"));
//! ```
//!
//! Files: [`bearing`] (the physical bearing, its units and the recorded-value checks),
//! [`export`] (a Sommerfeld table evaluated over speed and frequency), [`speed_load`]
//! (a table over `speed_rpm` x `load_n`, which records its own bearing),
//! [`file`] (the TOML that ROSS reads and writes), [`size`] (the memory of an export,
//! refused beyond the limit before it is computed).

pub mod bearing;
pub mod export;
pub mod file;
pub mod size;
pub mod speed_load;
#[cfg(test)]
mod tests;

pub use bearing::{rad_per_s, PhysicalBearing, RECORDED_BEARING, RECORDED_RTOL};
pub use export::{ross_bearing, to_ross_frame, ExportOptions, RossBearing};
pub use speed_load::{
    is_speed_load, ross_bearing_speed_load, SpeedLoadRequest, FREQUENCY_HZ, LOAD_AXIS, SPEED_AXIS,
};

use crate::interp::InterpError;

/// Name of the frequency-ratio axis.
pub const FREQ_RATIO: &str = "freq_ratio";

/// The coefficient names, in the table's order: `[[kxx, kxy], [kyx, kyy]]`.
pub const STIFFNESS: [[&str; 2]; 2] = [["kxx", "kxy"], ["kyx", "kyy"]];
/// The damping names: `[[cxx, cxy], [cyx, cyy]]`.
pub const DAMPING: [[&str; 2]; 2] = [["cxx", "cxy"], ["cyx", "cyy"]];

/// Everything that can go wrong while converting or exporting a bearing.
#[derive(Debug, thiserror::Error)]
pub enum RossError {
    #[error(transparent)]
    Interp(#[from] InterpError),
    #[error(transparent)]
    TooLarge(#[from] crate::limits::TooLarge),
    #[error("{name} must be positive and finite, got {value}")]
    BadInput { name: String, value: f64 },
    #[error("the bearing has L/D = {bearing} but the table is for L/D = {table}")]
    LengthToDiameter { bearing: f64, table: f64 },
    #[error("{0}")]
    BadSpeeds(String),
    /// A speed whose Sommerfeld number is outside the table (extrapolation off); `hint`
    /// (empty or starting with "; ") names the units when the bearing's values look like
    /// the wrong ones ([`units_hint`]).
    #[error(
        "speed {rpm} rpm gives S = {sommerfeld:.6}, outside the table's Sommerfeld range \
         [{min}, {max}], which is {rpm_min:.1} to {rpm_max:.1} rpm for this bearing \
         (extrapolation is off){hint}"
    )]
    SpeedOutside {
        rpm: f64,
        sommerfeld: f64,
        min: f64,
        max: f64,
        rpm_min: f64,
        rpm_max: f64,
        hint: String,
    },
    /// A physical value that differs from the one the table records it holds for
    /// ([`PhysicalBearing::check_recorded`]).
    #[error("the table holds for {held} only (root attribute {attribute}); {option} asks for {given}{why}")]
    Recorded {
        /// The recorded value with its unit, e.g. `2400 rpm`, `D = 0.1 m`.
        held: String,
        attribute: String,
        option: String,
        given: f64,
        why: String,
    },
    /// An excitation frequency whose ratio to a speed is outside the table.
    #[error(
        "frequency {frequency_rad_s} rad/s at speed {rpm} rpm is the frequency ratio {ratio}, \
         outside the table's freq_ratio values [{min}, {max}] (extrapolation is off){hint}"
    )]
    FrequencyOutside {
        frequency_rad_s: f64,
        rpm: f64,
        ratio: f64,
        min: f64,
        max: f64,
        hint: String,
    },
    /// A coefficient is NaN or infinite (a failed point of the table next to the speed).
    #[error("{quantity} is {value} at speed {rpm} rpm (S = {sommerfeld:.6}){why}")]
    NotFinite {
        quantity: String,
        value: f64,
        rpm: f64,
        sommerfeld: f64,
        why: String,
    },
    /// A request that does not fit the table (a speed x load table without a load, ...).
    #[error("{0}")]
    Request(String),
    #[error("tag {0:?}: use letters, digits, '_' and '-' only")]
    BadTag(String),
    /// A file that [`RossBearing::from_toml`] cannot read.
    #[error("not a ROSS bearing file: {0}")]
    BadToml(String),
}

/// Root attribute: the running speed (rpm) a table's coefficients hold for (active
/// lubrication, pad mass, flexible or chamber pivots: parts that act in physical units).
pub use crate::actuation::SPEED_ATTRIBUTE;

/// "; check the units: ..." when a speed's Sommerfeld number `s` is absurdly far outside
/// the table's range `[min, max]` (a factor of 1000) or the bearing's speed range for the
/// table prints as 0.0 rpm: the usual slip is a diameter or clearance in millimetres.
pub fn units_hint(s: f64, (min, max): (f64, f64), rpm_max: f64) -> String {
    if s > 1e3 * max || s < 1e-3 * min || rpm_max < 0.05 {
        "; check the units: D, L and C are in metres (100 mm is 0.1), mu in Pa s, W in N"
            .to_string()
    } else {
        String::new()
    }
}

/// The element tag of a table name: letters, digits and '-' kept, anything else '_'
/// (`bearing` for an empty name).
pub fn default_tag(name: &str) -> String {
    let t: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if t.is_empty() {
        "bearing".to_string()
    } else {
        t
    }
}
