//! Unit tests of the conversion, the frame and the recorded-value checks.

use super::*;
use crate::table::Table;

#[test]
fn frame_map_is_the_rotation_r_t_k_r() {
    // K_ross = R^T K_t R with R = [[0, -1], [1, 0]], computed longhand.
    let kt = [[1.0, 2.0], [3.0, 4.0]];
    let r = [[0.0, -1.0], [1.0, 0.0]];
    let mut want = [[0.0; 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            for a in 0..2 {
                for b in 0..2 {
                    want[i][j] += r[a][i] * kt[a][b] * r[b][j];
                }
            }
        }
    }
    assert_eq!(to_ross_frame(kt), want);
    assert_eq!(to_ross_frame(kt), [[4.0, -3.0], [-2.0, 1.0]]);
}

#[test]
fn recorded_physical_values_are_checked_and_absent_ones_are_not() {
    let b = PhysicalBearing::new(0.1, 0.05, 1e-4, 0.03, 2000.0).unwrap();
    let mut t = Table {
        name: "t".into(),
        axes: Vec::new(),
        quantities: Vec::new(),
        status: Vec::new(),
        csv_columns: Vec::new(),
        attributes: Vec::new(),
    };
    assert!(b.check_recorded(&t, &[1234.0]).is_ok(), "nothing recorded");
    t.attributes.push((SPEED_ATTRIBUTE.into(), "2400".into()));
    assert!(b.check_recorded(&t, &[2400.0 * (1.0 + 1e-12)]).is_ok());
    let e = b
        .check_recorded(&t, &[2400.0, 3000.0])
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with(
            "the table holds for 2400 rpm only (root attribute operating_speed_rpm); \
             --speed-rpm asks for 3000"
        ),
        "{e}"
    );
    for (attribute, value, given) in [
        ("diameter_m", "0.1", "0.12"),
        ("length_m", "0.05", "0.06"),
        ("clearance_m", "0.0001", "0.00011"),
        ("viscosity_pa_s", "0.03", "0.02"),
    ] {
        let mut t = t.clone();
        t.attributes = vec![(attribute.to_string(), value.to_string())];
        assert!(
            b.check_recorded(&t, &[3000.0]).is_ok(),
            "{attribute} matches"
        );
        let v: f64 = given.parse().unwrap();
        let other = match attribute {
            "diameter_m" => PhysicalBearing { diameter_m: v, ..b },
            "length_m" => PhysicalBearing { length_m: v, ..b },
            "clearance_m" => PhysicalBearing {
                clearance_m: v,
                ..b
            },
            _ => PhysicalBearing {
                viscosity_pa_s: v,
                ..b
            },
        };
        let e = other.check_recorded(&t, &[3000.0]).unwrap_err().to_string();
        assert!(
            e.contains(&format!("(root attribute {attribute})")) && e.contains(given),
            "{e}"
        );
    }
}

#[test]
fn units_hint_only_for_absurd_values() {
    assert!(units_hint(9.4e11, (0.1, 2.0), 0.0).contains("metres"));
    assert!(units_hint(1e-7, (0.1, 2.0), 1e9).contains("metres"));
    assert!(units_hint(9.375, (0.042, 6.43), 20576.0).is_empty());
}

#[test]
fn sommerfeld_and_inverse() {
    let b = PhysicalBearing::new(0.1, 0.05, 1e-4, 0.03, 2000.0).unwrap();
    // mu N L D (R/C)^2 / W at 3000 rpm: 0.03 * 50 * 0.05 * 0.1 * 500^2 / 2000.
    let want = 0.03 * 50.0 * 0.05 * 0.1 * 250000.0 / 2000.0;
    assert!((b.sommerfeld(3000.0) - want).abs() < 1e-12 * want);
    assert!((b.speed_rpm_at(want) - 3000.0).abs() < 1e-9);
}
