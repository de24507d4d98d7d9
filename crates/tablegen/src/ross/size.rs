//! The memory of a ROSS export, estimated before it is computed: every speed x frequency
//! holds 8 coefficients, each in memory and as text in the file (refused beyond the limit
//! of [`crate::limits`]).

use crate::limits::{self, times, TooLarge};

/// Bytes per coefficient: the value, its text in the file (up to 24 characters and a
/// separator) and one copy of the text while the file is written.
const BYTES_PER_VALUE: u64 = 64;

/// Bytes per speed beyond its coefficients: the speed in rpm and rad/s, its Sommerfeld
/// number, each in memory and as text.
const BYTES_PER_SPEED: u64 = 192;

/// Refuse an export of `speeds` running speeds x `frequencies` excitation frequencies that
/// would need more memory than the limit.
pub fn check(speeds: usize, frequencies: usize) -> Result<(), TooLarge> {
    let points = speeds as u128 * frequencies.max(1) as u128;
    let bytes =
        times(points, 8 * BYTES_PER_VALUE).saturating_add(times(speeds as u128, BYTES_PER_SPEED));
    limits::check(
        format!(
            "a ROSS export of {speeds} speeds x {} frequencies",
            frequencies.max(1)
        ),
        bytes,
    )
}
