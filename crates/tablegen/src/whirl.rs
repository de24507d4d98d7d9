//! Lund's stability at the whirl frequency that reproduces itself, for coefficients that
//! depend on the excitation frequency (tilting pads, active lubrication).

use bearing_geometry::stability::Stability;
use bearing_geometry::GeometryError;

/// Most iterations for the whirl frequency ratio's fixed point.
const WFR_ITERATIONS: usize = 60;

/// Lund's stability at the whirl frequency ratio `w` that reproduces itself: `phi(w) = w` with
/// `phi(w)` the wfr of the coefficients at frequency ratio `w` (PHYSICS.md: frequency-dependent
/// coefficients). Secant steps on `phi(w) - w` from the direct iterates, falling back to
/// plain iteration when a step leaves the positive axis; stops at `|phi(w) - w| < 1e-12 w`.
/// Without a threshold at the start (`wfr` NaN: stable for any mass) that is the answer; the
/// last iterate when the budget runs out.
pub fn whirl_fixed_point(
    start: Stability,
    phi: &mut dyn FnMut(f64) -> Result<Stability, GeometryError>,
) -> Result<Stability, GeometryError> {
    let mut w0 = start.wfr;
    if !(w0 > 0.0) {
        return Ok(start);
    }
    let mut s0 = phi(w0)?;
    if !(s0.wfr > 0.0) {
        return Ok(s0);
    }
    let mut g0 = s0.wfr - w0;
    let mut w1 = s0.wfr;
    for _ in 0..WFR_ITERATIONS {
        let s1 = phi(w1)?;
        if !(s1.wfr > 0.0) {
            return Ok(s1);
        }
        let g1 = s1.wfr - w1;
        if g1.abs() < 1e-12 * w1 {
            return Ok(s1);
        }
        let secant = if g1 != g0 {
            w1 - g1 * (w1 - w0) / (g1 - g0)
        } else {
            s1.wfr
        };
        let next = if secant > 0.0 && secant.is_finite() {
            secant
        } else {
            s1.wfr
        };
        (w0, g0, s0) = (w1, g1, s1);
        w1 = next;
    }
    Ok(s0)
}
