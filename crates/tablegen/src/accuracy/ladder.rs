//! The grids of an error estimate: the coarser grids of a table's grid, the refinement
//! ladder of `solver.accuracy`, and the spacing ratio of two grids.

use crate::config::common::{MIN_AXIAL, MIN_CIRCUMFERENTIAL};
use bearing_geometry::GridSpec;

/// Axial intervals of a grid's solved domain: from the mid-plane to the end
/// (`axial / 2`) with mid-plane symmetry, over the length (`axial - 1`) otherwise.
fn axial_intervals(g: &GridSpec) -> usize {
    if g.mid_plane_symmetry {
        g.axial / 2
    } else {
        g.axial - 1
    }
}

/// The grid with about half the intervals of `g` each way (same clustering and symmetry),
/// or `None` below the smallest grid (`solver.grid` minimums).
pub fn coarser(g: &GridSpec) -> Option<GridSpec> {
    let nc = (g.circumferential - 1) / 2 + 1;
    let half = axial_intervals(g) / 2;
    let na = if g.mid_plane_symmetry {
        2 * half + 1
    } else {
        half + 1
    };
    (nc >= MIN_CIRCUMFERENTIAL && na >= MIN_AXIAL && half >= 1).then_some(GridSpec {
        circumferential: nc,
        axial: na,
        ..*g
    })
}

/// The spacing ratio `H / h` of a coarse grid to a fine one, from the circumferential
/// intervals of a land, `(n - 1)` (the direction of the rupture boundary, whose error
/// dominates). For an ungrooved 360-degree film (`n` intervals) the true ratio differs by
/// less than `1 / n_coarse`.
pub fn ratio(fine: &GridSpec, coarse: &GridSpec) -> f64 {
    (fine.circumferential - 1) as f64 / (coarse.circumferential - 1) as f64
}

/// Grids of the refinement ladder of `solver.accuracy`: `8 * 2^k + 1` circumferential and
/// `4 * 2^k + 1` axial nodes, `k = 0 ..`, so that every step halves both spacings exactly.
pub const LADDER_STEPS: u32 = 7;

/// The refinement ladder: from 9 x 5 nodes to the largest (`LADDER_STEPS` grids, up to
/// 513 x 257 nodes per land), keeping the mid-plane symmetry and clustering of `base`.
pub fn ladder(base: &GridSpec) -> Vec<GridSpec> {
    (0..LADDER_STEPS)
        .map(|k| GridSpec {
            circumferential: 8 * 2usize.pow(k) + 1,
            axial: 4 * 2usize.pow(k) + 1,
            ..*base
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coarser_halves_the_intervals_and_stops_at_the_smallest_grid() {
        let g = GridSpec::uniform(161, 41);
        let c = coarser(&g).unwrap();
        assert_eq!((c.circumferential, c.axial), (81, 21));
        assert_eq!(ratio(&g, &c), 2.0);
        let c = coarser(&GridSpec::uniform(40, 20)).unwrap();
        assert_eq!((c.circumferential, c.axial), (20, 11));
        assert_eq!(coarser(&GridSpec::uniform(14, 20)), None);
        assert_eq!(coarser(&GridSpec::uniform(40, 6)), None);
    }

    #[test]
    fn ladder_steps_halve_both_spacings() {
        let l = ladder(&GridSpec::uniform(40, 20));
        for w in l.windows(2) {
            assert_eq!(ratio(&w[1], &w[0]), 2.0);
            assert_eq!(axial_intervals(&w[1]), 2 * axial_intervals(&w[0]));
        }
        assert_eq!((l[0].circumferential, l[0].axial), (9, 5));
    }
}
