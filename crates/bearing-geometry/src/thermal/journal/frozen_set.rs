//! The energy equation's frozen cavitation set and its check at convergence.

use reynolds_core::StaticSolution;

/// The energy equation's cavitation sets after an iteration whose Reynolds sets are `set`:
/// once frozen, the union with `set`; frozen (the union of the last two) when `late` and
/// the set changed; otherwise none (the solve's own sets).
pub(super) fn freeze(
    frozen: Option<Vec<Vec<bool>>>,
    prev: Option<&Vec<Vec<bool>>>,
    set: &[Vec<bool>],
    late: bool,
) -> Option<Vec<Vec<bool>>> {
    let union = |a: &[Vec<bool>]| -> Vec<Vec<bool>> {
        a.iter()
            .zip(set)
            .map(|(x, y)| x.iter().zip(y).map(|(p, q)| *p || *q).collect())
            .collect()
    };
    match (frozen, prev) {
        (Some(f), _) => Some(union(&f)),
        (None, Some(p)) if late && p.as_slice() != set => Some(union(p)),
        _ => None,
    }
}

/// Nodes of the frozen sets that the solves have full film, and their largest pressure
/// relative to their land's largest.
pub(super) fn frozen_consistency(
    films: &[StaticSolution],
    frozen: Option<&[Vec<bool>]>,
) -> (usize, f64) {
    let Some(sets) = frozen else {
        return (0, 0.0);
    };
    let (mut nodes, mut worst) = (0, 0.0f64);
    for (f, set) in films.iter().zip(sets) {
        let pmax = f.p.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        for (m, (&fc, &sc)) in set.iter().zip(&f.cavitated).enumerate() {
            if fc && !sc {
                nodes += 1;
                worst = worst.max(f.p[m].abs() / pmax.max(f64::MIN_POSITIVE));
            }
        }
    }
    (nodes, worst)
}
