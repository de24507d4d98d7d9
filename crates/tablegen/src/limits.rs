//! Memory limits: work and files too large for the machine are refused before they are
//! allocated, with a message that says how much was estimated and how to raise the limit.
//!
//! One limit covers everything the tool allocates in proportion to its input: the grids of
//! all film domains of a plan, the rows x quantities of a table, the datasets of a file
//! about to be read. The default is [`DEFAULT_MAX_MEMORY_BYTES`]; the command line raises
//! or lowers it with `--max-memory GIB` (every command), a library user with
//! [`set_max_memory_bytes`]. The estimates are deliberately simple (a fixed number of bytes
//! per grid node, per table value); they are upper-bound-minded, not exact.

use std::sync::atomic::{AtomicU64, Ordering};

/// Default limit: 8 GiB, a third of the 24 GiB machines the tool is developed on.
pub const DEFAULT_MAX_MEMORY_BYTES: u64 = 8 << 30;

static MAX_MEMORY: AtomicU64 = AtomicU64::new(DEFAULT_MAX_MEMORY_BYTES);

/// The limit in force, in bytes.
pub fn max_memory_bytes() -> u64 {
    MAX_MEMORY.load(Ordering::Relaxed)
}

/// Set the limit for the rest of the process (the command line's `--max-memory`).
pub fn set_max_memory_bytes(bytes: u64) {
    MAX_MEMORY.store(bytes, Ordering::Relaxed);
}

/// An estimate beyond the limit.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "{what} would need about {} of memory, beyond the limit of {} \
     (raise it with --max-memory GIB if the machine has the memory)",
    gib(*estimate_bytes),
    gib(*limit_bytes)
)]
pub struct TooLarge {
    /// What was estimated (for example "the grids of 16 pads of 2000 x 2000 nodes").
    pub what: String,
    /// The estimate, bytes.
    pub estimate_bytes: u64,
    /// The limit in force, bytes.
    pub limit_bytes: u64,
}

/// Refuse `estimate_bytes` beyond the limit in force. `what` names the work or file.
pub fn check(what: impl Into<String>, estimate_bytes: u64) -> Result<(), TooLarge> {
    let limit = max_memory_bytes();
    if estimate_bytes > limit {
        return Err(TooLarge {
            what: what.into(),
            estimate_bytes,
            limit_bytes: limit,
        });
    }
    Ok(())
}

/// Bytes a film domain holds per grid node for the whole sweep: its sparsity pattern and
/// symbolic factorization (and those of its coarse levels).
///
/// Measured (peak RSS, `VmHWM` of `/proc/self/status`, read with `/usr/bin/time -f %M`) on
/// one equilibrium point of a plain 360-degree bearing without mid-plane symmetry:
/// 200 x 200 nodes 59 076 KB, 400 x 400 nodes 241 244 KB, 800 x 800 nodes 976 060 KB on one
/// thread (1544 and 1562 bytes per node at 400 and 800, 1554 bytes per node between the two);
/// two points at 400 x 400 on two threads 362 560 KB, so each further thread's
/// factorization holds 776 bytes per node and the pattern the other ~780. Both constants are
/// rounded up to 1 KiB, room for the slow growth of the fill-in with the grid.
pub const BYTES_PER_NODE_HELD: u64 = 1024;

/// Bytes per grid node of one numeric factorization in flight: each worker thread holds
/// its own while it solves a point (see [`BYTES_PER_NODE_HELD`] for the measurement).
pub const BYTES_PER_NODE_FACTORIZATION: u64 = 1024;

/// Estimated bytes of the film domains of a sweep: `held_nodes` grid nodes kept for the
/// whole sweep (every domain of every model), and `point_nodes` (the domains of one model)
/// factorized at once by each of `threads` worker threads.
pub fn film_bytes(held_nodes: u128, point_nodes: u128, threads: usize) -> u64 {
    times(held_nodes, BYTES_PER_NODE_HELD).saturating_add(times(
        point_nodes.saturating_mul(threads as u128),
        BYTES_PER_NODE_FACTORIZATION,
    ))
}

/// The worker threads the estimates assume: those of the rayon pool in force (one per core
/// by default, `RAYON_NUM_THREADS` otherwise).
pub fn threads() -> usize {
    rayon::current_num_threads()
}

/// `count * bytes_each`, saturating at `u64::MAX` (an estimate never wraps round to small).
pub fn times(count: u128, bytes_each: u64) -> u64 {
    u64::try_from(count.saturating_mul(bytes_each as u128)).unwrap_or(u64::MAX)
}

/// Bytes as GiB with two significant decimals (`12.50 GiB`).
fn gib(bytes: u64) -> String {
    format!("{:.2} GiB", bytes as f64 / (1u64 << 30) as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn estimates_beyond_the_limit_are_refused_and_name_the_work() {
        let e = check("a table of 1e8 rows", times(100_000_000, 8 * 60)).unwrap_err();
        let text = e.to_string();
        assert!(text.contains("a table of 1e8 rows"), "{text}");
        assert!(text.contains("--max-memory"), "{text}");
        assert!(check("small", 1 << 20).is_ok());
        assert_eq!(times(u128::MAX, 8), u64::MAX);
    }
}
