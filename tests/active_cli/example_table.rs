//! The example's table: status, the linear range, and the affine law in the gains.

use super::*;

#[test]
fn example_sweeps_and_rows_are_saturated_exactly_beyond_the_linear_range() {
    // Thesis eq. (4.1.1): a row is valid as long as the requested complex gain
    // G(j w) = G_P + j w G_D demands at most U_max at a vibration amplitude of 0.3 C,
    // |G| <= 0.25 V / (0.3 C); beyond, the valve saturates and the row says so. The check
    // recomputes |G| from the row's axis values and the config's speed and clearance.
    let tmp = tempfile::tempdir().unwrap();
    let (cfg, csv, _) = sweep_example(tmp.path());

    // The table covers exactly the config's grid.
    let n: usize = cfg.axes.iter().map(|(_, v)| v.len()).product();
    assert_eq!(csv.rows.len(), n, "rows of the table");
    for (name, want) in &cfg.axes {
        let have: BTreeSet<u64> = (0..n).map(|i| csv.value(i, name).to_bits()).collect();
        let want: BTreeSet<u64> = bits(want).into_iter().collect();
        assert_eq!(have, want, "values of axis {name}");
    }

    let limit = cfg.max_gain_v_per_m;
    let (mut saturated, mut ok) = (0, 0);
    for i in 0..n {
        let status = csv.status(i);
        assert!(
            status == "ok" || status == "saturated",
            "row {i}: status {status:?}"
        );
        let g = cfg.requested_gain(
            csv.value(i, "gain_p"),
            csv.value(i, "gain_d"),
            csv.value(i, "freq_ratio"),
        );
        if (g - limit).abs() <= BOUNDARY_RTOL * limit {
            continue;
        }
        let beyond = g > limit;
        assert_eq!(
            status == "saturated",
            beyond,
            "row {i}: status {status:?} but |G| = {g} V/m against the limit {limit} V/m \
             (gain_p {}, gain_d {}, freq_ratio {})",
            csv.value(i, "gain_p"),
            csv.value(i, "gain_d"),
            csv.value(i, "freq_ratio"),
        );
        if beyond {
            saturated += 1;
        } else {
            ok += 1;
        }
        // Either way the row holds numbers.
        for q in DIAGONAL {
            assert!(csv.value(i, q).is_finite(), "row {i}: {q} not finite");
        }
    }
    // Both kinds occur, so neither direction of the check is vacuous.
    assert!(
        saturated > 0 && ok > 0,
        "{saturated} saturated, {ok} ok rows"
    );
}

/// Rows grouped by (sommerfeld, supply_pressure, freq_ratio) bits.
fn by_point(csv: &Csv) -> BTreeMap<Vec<u64>, Vec<usize>> {
    let mut groups: BTreeMap<Vec<u64>, Vec<usize>> = BTreeMap::new();
    for i in 0..csv.rows.len() {
        let key = bits(&[
            csv.value(i, "sommerfeld"),
            csv.value(i, "supply_pressure"),
            csv.value(i, "freq_ratio"),
        ]);
        groups.entry(key).or_default().push(i);
    }
    groups
}

#[test]
fn coefficients_are_affine_in_the_proportional_gain_inside_the_linear_range() {
    // In region I the reduced impedance is Z_0(w) + G(j w) R(w), so at a fixed point,
    // frequency and G_D every coefficient is affine in G_P. For each run of three
    // unsaturated G_P values x0 < x1 < x2 the middle value must lie on the chord through the
    // outer two (the second divided difference times (x1 - x0)(x2 - x1)), to 1e-9 of the
    // values' size.
    let tmp = tempfile::tempdir().unwrap();
    let (_, csv, _) = sweep_example(tmp.path());
    let mut triples = 0;
    let mut largest_change: f64 = 0.0;
    for rows in by_point(&csv).values() {
        let mut by_gd: BTreeMap<u64, Vec<usize>> = BTreeMap::new();
        for &i in rows {
            if csv.status(i) == "ok" {
                by_gd
                    .entry(csv.value(i, "gain_d").to_bits())
                    .or_default()
                    .push(i);
            }
        }
        for line in by_gd.values_mut() {
            line.sort_by(|&a, &b| csv.value(a, "gain_p").total_cmp(&csv.value(b, "gain_p")));
            for w in line.windows(3) {
                triples += 1;
                let x: Vec<f64> = w.iter().map(|&i| csv.value(i, "gain_p")).collect();
                for q in DIAGONAL {
                    let f: Vec<f64> = w.iter().map(|&i| csv.value(i, q)).collect();
                    let chord = f[0] + (f[2] - f[0]) * (x[1] - x[0]) / (x[2] - x[0]);
                    let scale = f.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
                    assert!(
                        (f[1] - chord).abs() <= AFFINE_RTOL * scale,
                        "{q} not affine in gain_p at rows {w:?} (gain_p {x:?}): {f:?}, \
                         chord gives {chord} at the middle"
                    );
                    if q == "kxx" {
                        largest_change = largest_change.max((f[2] - f[0]).abs() / scale);
                    }
                }
            }
        }
    }
    assert!(
        triples > 0,
        "no three unsaturated gain_p values at any point"
    );
    // The gain moves kxx, so the affine check is not that of a constant.
    assert!(
        largest_change > 1e-3,
        "kxx hardly depends on gain_p: largest relative change {largest_change}"
    );
}

#[test]
fn saturated_rows_hold_the_gain_at_the_limit_of_the_linear_range() {
    // Beyond region I the valve's voltage stays at its limit: the effective gain is the
    // requested one scaled to |G_eff| = U_max / A, same phase. The coefficients are affine
    // in (G_P, G_D) jointly, c = a + b G_P + d G_D, so a saturated row must equal that law,
    // fitted on unsaturated rows of its point and frequency, at s G_P, s G_D with
    // s = limit / |G|. This shows the saturation is applied, not only flagged.
    let tmp = tempfile::tempdir().unwrap();
    let (cfg, csv, _) = sweep_example(tmp.path());
    let limit = cfg.max_gain_v_per_m;
    let mut checked = 0;
    for rows in by_point(&csv).values() {
        let at = |gp: f64, gd: f64| {
            rows.iter()
                .copied()
                .find(|&i| csv.value(i, "gain_p") == gp && csv.value(i, "gain_d") == gd)
        };
        let unsaturated = |i: usize| csv.status(i) == "ok";
        // The law's three points: (0, 0), (G_P, 0) and (0, G_D), unsaturated, non-zero.
        let Some(origin) = at(0.0, 0.0) else { continue };
        let p_point = rows.iter().copied().find(|&i| {
            unsaturated(i) && csv.value(i, "gain_d") == 0.0 && csv.value(i, "gain_p") != 0.0
        });
        let d_point = rows.iter().copied().find(|&i| {
            unsaturated(i) && csv.value(i, "gain_p") == 0.0 && csv.value(i, "gain_d") != 0.0
        });
        let Some(p_point) = p_point else { continue };
        for &i in rows {
            if unsaturated(i) {
                continue;
            }
            let (gp, gd) = (csv.value(i, "gain_p"), csv.value(i, "gain_d"));
            // Without an unsaturated G_D point the G_D slope is unknown: only pure P rows.
            if gd != 0.0 && d_point.is_none() {
                continue;
            }
            let s = limit / cfg.requested_gain(gp, gd, csv.value(i, "freq_ratio"));
            for q in DIAGONAL {
                let a = csv.value(origin, q);
                let b = (csv.value(p_point, q) - a) / csv.value(p_point, "gain_p");
                let d = match d_point {
                    Some(j) => (csv.value(j, q) - a) / csv.value(j, "gain_d"),
                    None => 0.0,
                };
                let want = a + b * s * gp + d * s * gd;
                let have = csv.value(i, q);
                let scale = a.abs().max(have.abs());
                assert!(
                    (have - want).abs() <= AFFINE_RTOL * scale,
                    "saturated row {i} (gain_p {gp}, gain_d {gd}): {q} = {have}, the law at \
                     the limit gives {want}"
                );
            }
            checked += 1;
        }
    }
    assert!(checked > 0, "no saturated row could be checked");
}
