//! Benchmark (ignored; `cargo test --release -p reynolds-core --lib ordering_bench --
//! --ignored --nocapture`): fill and time of the factorization of the multirecess
//! benchmark's film pattern (192 x 24 periodic half grid, 4416 unknowns) with the
//! orderings and factorization kinds faer offers (AMD, the theta- and z-fastest natural
//! numberings, a nested dissection of the periodic strip; simplicial and supernodal), to
//! decide whether the solver's default (AMD, simplicial by faer's flop ratio) is worth
//! replacing. Results in BENCHMARKS.md (2026-12-15, branch mrspeed).
use crate::assembly::{Entry, Pattern, Reynolds};
use crate::grid::{Grid, Nodes};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, SymmetricOrdering,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Mat, Par, Side};

/// A permutation and its inverse.
type Perm = (Vec<usize>, Vec<usize>);

fn values(pat: &Pattern, gt: &[f64], gz: &[f64]) -> Vec<f64> {
    let n = pat.node.len();
    let mut diag = vec![0.0; n];
    for (u, fs) in pat.faces.iter().enumerate() {
        diag[u] = fs.iter().map(|&(f, _)| Pattern::g_of(f, gt, gz)).sum();
    }
    pat.entries
        .iter()
        .map(|&(col, e)| match e {
            Entry::Diag => diag[col],
            Entry::Off(f) => -Pattern::g_of(f, gt, gz),
        })
        .collect()
}

fn best<F: FnMut()>(mut f: F) -> f64 {
    let mut b = f64::INFINITY;
    for _ in 0..30 {
        let t = std::time::Instant::now();
        f();
        b = b.min(t.elapsed().as_secs_f64());
    }
    b * 1e3
}

#[test]
#[ignore]
fn ordering_bench() {
    let nt = 192;
    let theta: Vec<f64> = (0..nt)
        .map(|k| 2.0 * std::f64::consts::PI * k as f64 / nt as f64)
        .collect();
    let grid = Grid::half(
        Nodes::from_vec(theta).unwrap(),
        Nodes::uniform(0.0, 1.0, 24).unwrap(),
        true,
    )
    .unwrap();
    let solver = Reynolds::new(grid, 1.0).unwrap();
    let pat = &*solver.pattern;
    let h = pat.grid.sample(&|t, _| 1.0 - 0.5 * t.cos());
    let (gt, gz) = pat.conductances(&h, None);
    let vals = values(pat, &gt, &gz);
    let n = pat.node.len();
    let sym = SymbolicSparseColMatRef::new_checked(n, n, &pat.col_ptr, None, &pat.row_idx);
    let a = SparseColMatRef::new(sym, &vals);
    println!("n = {n}, nnz(A) = {}", vals.len());
    let t_current = best(|| {
        faer::sparse::linalg::solvers::Llt::try_new_with_symbolic(
            pat.symbolic.clone(),
            a,
            Side::Lower,
        )
        .unwrap();
    });
    let llt = faer::sparse::linalg::solvers::Llt::try_new_with_symbolic(
        pat.symbolic.clone(),
        a,
        Side::Lower,
    )
    .unwrap();
    let mut rhs = Mat::<f64>::from_fn(n, 1, |i, _| (i % 7) as f64);
    let t_solve = best(|| llt.solve_in_place(rhs.as_mut()));
    let mut rhs4 = Mat::<f64>::from_fn(n, 4, |i, j| ((i + j) % 7) as f64);
    let t_solve4 = best(|| llt.solve_in_place(rhs4.as_mut()));
    println!(
        "current: numeric {t_current:.3} ms, solve 1 rhs {t_solve:.3} ms, 4 rhs {t_solve4:.3} ms"
    );
    // Orderings: AMD, and the identity of theta-fastest / z-fastest numberings.
    let nz = n / nt;
    let zfast: Vec<usize> = (0..n).map(|k| (k % nz) * nt + k / nz).collect();
    let mut zfast_inv = vec![0; n];
    for (new, &old) in zfast.iter().enumerate() {
        zfast_inv[old] = new;
    }
    let mut nd = Vec::new();
    // Ring: separators at columns 0 and nt/2, then the two strips recursively.
    let sep = |i: usize, out: &mut Vec<usize>| {
        for j in 0..nz {
            out.push(j * nt + i);
        }
    };
    dissect(1, nt / 2, 0, nz, nt, &mut nd);
    dissect(nt / 2 + 1, nt, 0, nz, nt, &mut nd);
    sep(0, &mut nd);
    sep(nt / 2, &mut nd);
    assert_eq!(nd.len(), n);
    let mut nd_inv = vec![0; n];
    for (new, &old) in nd.iter().enumerate() {
        nd_inv[old] = new;
    }
    // (forward, inverse) permutations in faer's convention.
    let orderings: Vec<(&str, Option<Perm>)> = vec![
        ("amd", None),
        ("z-fastest", Some((zfast, zfast_inv))),
        ("nd", Some((nd, nd_inv))),
    ];
    for (name, ord) in &orderings {
        for (sname, thr) in [
            ("simplicial", SupernodalThreshold::FORCE_SIMPLICIAL),
            ("supernodal", SupernodalThreshold::FORCE_SUPERNODAL),
        ] {
            let perm = ord
                .as_ref()
                .map(|(f, i)| faer::perm::PermRef::new_checked(f, i, n));
            let o = match perm {
                Some(p) => SymmetricOrdering::Custom(p),
                None => SymmetricOrdering::Amd,
            };
            let t0 = std::time::Instant::now();
            let s = factorize_symbolic_cholesky(
                sym,
                Side::Lower,
                o,
                CholeskySymbolicParams {
                    supernodal_flop_ratio_threshold: thr,
                    ..Default::default()
                },
            )
            .unwrap();
            let t_sym = t0.elapsed().as_secs_f64() * 1e3;
            let mut l = vec![0.0; s.len_val()];
            let mut buf = MemBuffer::new(
                s.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default()),
            );
            let t_num = best(|| {
                s.factorize_numeric_llt(
                    &mut l,
                    a,
                    Side::Lower,
                    Default::default(),
                    Par::Seq,
                    MemStack::new(&mut buf),
                    Default::default(),
                )
                .unwrap();
            });
            let lref = s
                .factorize_numeric_llt(
                    &mut l,
                    a,
                    Side::Lower,
                    Default::default(),
                    Par::Seq,
                    MemStack::new(&mut buf),
                    Default::default(),
                )
                .unwrap();
            let mut sbuf = MemBuffer::new(s.solve_in_place_scratch::<f64>(4, Par::Seq));
            let mut x = Mat::<f64>::from_fn(n, 1, |i, _| (i % 7) as f64);
            let t_s1 = best(|| {
                lref.solve_in_place_with_conj(
                    faer::Conj::No,
                    x.as_mut(),
                    Par::Seq,
                    MemStack::new(&mut sbuf),
                )
            });
            let mut x4 = Mat::<f64>::from_fn(n, 4, |i, j| ((i + j) % 7) as f64);
            let t_s4 = best(|| {
                lref.solve_in_place_with_conj(
                    faer::Conj::No,
                    x4.as_mut(),
                    Par::Seq,
                    MemStack::new(&mut sbuf),
                )
            });
            println!(
                "{name:>10} {sname}: nnz(L) = {}, symbolic {t_sym:.2} ms, numeric {t_num:.3} ms, solve 1 rhs {t_s1:.3} ms, 4 rhs {t_s4:.3} ms",
                s.len_val()
            );
        }
    }
}

/// Nested dissection of the box [i0, i1) x [j0, j1) (theta-fastest unknown numbering with
/// `nt` per row): the two halves, then the separator line.
fn dissect(i0: usize, i1: usize, j0: usize, j1: usize, nt: usize, out: &mut Vec<usize>) {
    let (w, h) = (i1.saturating_sub(i0), j1.saturating_sub(j0));
    if w == 0 || h == 0 {
        return;
    }
    if w * h <= 16 {
        for j in j0..j1 {
            for i in i0..i1 {
                out.push(j * nt + i);
            }
        }
        return;
    }
    if w >= h {
        let m = i0 + w / 2;
        dissect(i0, m, j0, j1, nt, out);
        dissect(m + 1, i1, j0, j1, nt, out);
        for j in j0..j1 {
            out.push(j * nt + m);
        }
    } else {
        let m = j0 + h / 2;
        dissect(i0, i1, j0, m, nt, out);
        dissect(i0, i1, m + 1, j1, nt, out);
        for i in i0..i1 {
            out.push(m * nt + i);
        }
    }
}
