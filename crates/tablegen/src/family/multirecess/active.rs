//! The rows of a multirecess bearing with active pockets: coefficients per gain point and
//! frequency by superposition of the valves' responses
//! ([`MultirecessModel::valve_response_held`]: one `N x N` complex solve per frequency, the
//! held-recess responses once per point, no factorization per gain or frequency), Lund's
//! stability per gain point at its own whirl frequency, and the saturation flag.
//!
//! The law of every valve is `servo::CrossCoupled` with the same PD on both valves: the x
//! valve's error signal is `x - k_g y`, the y valve's `y + k_g x`. With port A on the
//! recess on the positive side of the valve's axis and `G_P > 0`, a positive `k_g` adds the
//! skew stiffness `dk_xy = -a G_P k_g`, `dk_yx = +a G_P k_g` against the film's
//! `k_xy - k_yx > 0` of a journal turning from x to y (docs/multirecess.md).
//!
//! Linear range: a valve whose volts per metre `l_v = (l_x, l_y)` exceed
//! `|l_v| A <= U_max` (`|l_v|` the Euclidean norm of the complex pair, a bound of the
//! voltage of a motion of amplitude A in any direction) is flagged saturated and its law is
//! scaled to that limit, as the tilting-pad tables hold a saturated gain at the limit.

use crate::actuation::GainAxes;
use crate::assemble::dimensional::Scales;
use crate::config::active_recess::RecessPockets;
use crate::family::{Coefficients, PointRow};
use crate::whirl::whirl_fixed_point;
use bearing_geometry::multirecess::active::{law_at, ValveResponse};
use bearing_geometry::multirecess::{HeldRecess, MultirecessModel, MultirecessSolution};
use bearing_geometry::stability::lund_stability;
use bearing_geometry::GeometryError;

type C64 = servo::Complex64;

/// One gain point: (G_P V/m, G_D V s/m, k_g).
type GainPoint = (f64, f64, f64);

/// The gain points in the table's order (gain_p, gain_d, gain_cross; the last fastest).
pub fn gain_points(g: &GainAxes) -> Vec<GainPoint> {
    let cross = if g.gain_cross.is_empty() {
        vec![0.0]
    } else {
        g.gain_cross.clone()
    };
    let mut out = Vec::new();
    for &p in &g.gain_p {
        for &d in &g.gain_d {
            for &k in &cross {
                out.push((p, d, k));
            }
        }
    }
    out
}

/// The valves' volts per metre along x and y at `w_rad_s` for a gain point, held at the
/// linear range's limit; and whether a valve saturated.
pub fn laws(p: &RecessPockets, g: GainPoint, w_rad_s: f64) -> (Vec<[C64; 2]>, bool) {
    let pd = servo::Pd::new(g.0, g.1).expect("finite gains (validated)");
    let law = servo::CrossCoupled::new(pd, pd, g.2).expect("finite k_g (validated)");
    let max = p.range.max_gain_v_per_m();
    let mut saturated = false;
    let laws = p
        .axes
        .iter()
        .map(|&a| {
            let l = law_at(&law.valve_law(a), w_rad_s);
            let norm = (l[0].norm_sqr() + l[1].norm_sqr()).sqrt();
            if norm > max {
                saturated = true;
                l.map(|v| v * (max / norm))
            } else {
                l
            }
        })
        .collect();
    (laws, saturated)
}

/// Dimensionless coefficients of a gain point from a frequency's response.
fn at_gains(
    r: &ValveResponse,
    p: &RecessPockets,
    g: GainPoint,
    sc: &Scales,
) -> (Coefficients, bool) {
    let (l, sat) = laws(p, g, r.frequency_rad_s);
    let (k, b) = r.coefficients(&l);
    (
        (
            k.map(|r| r.map(|v| v / sc.stiffness())),
            b.map(|r| r.map(|v| v / sc.damping())),
        ),
        sat,
    )
}

/// Replace the rows of a running point by its active rows (row-major over gain_p, gain_d,
/// gain_cross, frequency ratio; the frequency fastest). The headline (static row)
/// coefficients are the synchronous ones at zero gains with the valves attached.
pub fn active_rows(
    model: &MultirecessModel,
    sol: &MultirecessSolution,
    sc: &Scales,
    pockets: &RecessPockets,
    gains: &GainAxes,
    freqs: &[f64],
    row: &mut PointRow,
) -> Result<(), GeometryError> {
    let h: HeldRecess = model.held_recess(sol)?;
    let omega = sc.speed_rad_s;
    let response = |f: f64| model.valve_response_held(sol, &h, &pockets.pockets, f * omega);
    let terms: Vec<ValveResponse> = freqs
        .iter()
        .map(|&f| response(f))
        .collect::<Result<_, _>>()?;
    let sync = response(1.0)?;
    let points = gain_points(gains);
    let n = points.len() * freqs.len();
    row.per_frequency = Vec::with_capacity(n);
    row.stability = Vec::with_capacity(n);
    row.saturated = Vec::with_capacity(n);
    for &g in &points {
        let ((k, c), _) = at_gains(&sync, pockets, g, sc);
        let st = whirl_fixed_point(lund_stability(&k, &c), &mut |f| {
            let ((k, c), _) = at_gains(&response(f)?, pockets, g, sc);
            Ok(lund_stability(&k, &c))
        })?;
        for t in &terms {
            let (co, sat) = at_gains(t, pockets, g, sc);
            row.per_frequency.push(co);
            row.stability.push(st);
            row.saturated.push(sat);
        }
    }
    let ((k, c), _) = at_gains(&sync, pockets, (0.0, 0.0, 0.0), sc);
    (row.statics.k, row.statics.c) = (k, c);
    row.statics.stability = whirl_fixed_point(lund_stability(&k, &c), &mut |f| {
        let ((k, c), _) = at_gains(&response(f)?, pockets, (0.0, 0.0, 0.0), sc);
        Ok(lund_stability(&k, &c))
    })?;
    Ok(())
}

/// The root attribute `active_pockets`: valves, law, sign convention, linear range.
pub fn attribute(p: &RecessPockets) -> String {
    let valves: Vec<String> = p
        .pockets
        .valves
        .iter()
        .zip(&p.axes)
        .map(|(v, a)| {
            format!(
                "{} valve: port A on recess {}, port B on recess {}",
                if *a == servo::Axis::X { "x" } else { "y" },
                v.port_a + 1,
                v.port_b + 1
            )
        })
        .collect();
    format!(
        "zero-lapped servo valves on opposed recess pairs ({}); law servo::CrossCoupled with the same PD on every valve: u_x = (G_P + j w G_D)(x - k_g y), u_y = (G_P + j w G_D)(y + k_g x) (gain_p, gain_d, gain_cross); the coefficients hold for this running speed, viscosity and clearance only; saturated rows (status \"saturated\") hold the law at the limit |l_v| <= {} V/m of the valves' linear range",
        valves.join("; "),
        p.range.max_gain_v_per_m()
    )
}
