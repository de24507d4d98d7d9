//! Issue 11: the HDF5 table says, per pad and point, whether the pad was unloaded (its film
//! carries no pressure). The flags must agree with the pad's film: an unloaded pad on a
//! rigid pivot has no tilt stiffness, and a load-on-pad bearing's upper pad is
//! unloaded at heavy load while the loaded pad never is.

mod support;
use support::{col, sweep};

/// The bundled 4-pad load-on-pad bearing (preload 0.25) on a coarser grid.
fn lop_table() -> tablegen::Table {
    let text = include_str!("../../../configs/tpjb_4pad_lop.toml").replace(
        "circumferential = 30, axial = 30",
        "circumferential = 20, axial = 10",
    );
    sweep(&text)
}

#[test]
fn unloaded_flags_match_the_pads_films() {
    let t = lop_table();
    let s = col(&t, "sommerfeld");
    for pad in 1..=4 {
        let flag = col(&t, &format!("unloaded_{pad}"));
        let k = col(&t, &format!("k_full_tilt{pad}_tilt{pad}"));
        for row in 0..t.len() {
            assert!(flag[row] == 0.0 || flag[row] == 1.0, "flag {}", flag[row]);
            if flag[row] == 1.0 {
                // Rigid pivot: the tilt stiffness is the film's alone, and an unloaded film
                // (diverging, or uniform at the transition) has none.
                assert_eq!(
                    k[row], 0.0,
                    "pad {pad} unloaded at S {} but k {}",
                    s[row], k[row]
                );
            } else {
                assert!(
                    k[row] > 0.0,
                    "pad {pad} loaded at S {} but k {}",
                    s[row],
                    k[row]
                );
            }
        }
    }
    // Pad 1 carries the load; pad 3, opposite, is unloaded somewhere between S = 0.5 and 0.25.
    assert!(col(&t, "unloaded_1").iter().all(|&f| f == 0.0));
    let upper = col(&t, "unloaded_3");
    let at = |target: f64| (0..t.len()).find(|&r| s[r] == target).unwrap();
    assert_eq!(
        upper[at(2.0)],
        0.0,
        "the preloaded upper pad is loaded at light load"
    );
    assert_eq!(upper[at(0.5)], 1.0, "and unloaded at S = 0.5");
}
