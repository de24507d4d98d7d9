//! The thrust bearing's geometry: N identical sector pads and their support.

use crate::error::GeometryError;

/// How a pad is supported.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Support {
    /// A tilting pad on a pivot at the fractions `radial` of the pad's radial width from the
    /// inner radius and `circumferential` of its arc from the leading edge.
    Tilting {
        radial: f64,
        circumferential: f64,
        pivot: PivotKind,
    },
    /// A fixed pad: a taper of depth `taper_m` (at the leading edge, falling linearly to zero)
    /// over the first `1 - land_fraction` of the arc, then a flat land.
    TaperLand { taper_m: f64, land_fraction: f64 },
    /// A fixed pad: a Rayleigh step, the film deeper by `step_m` over the first
    /// `step_fraction` of the arc (from the leading edge), then a flat land.
    Step { step_m: f64, step_fraction: f64 },
}

/// The pivot of a tilting pad.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PivotKind {
    /// A spherical pivot: pitch and roll free.
    Point,
    /// A radial line pivot: pitch free, roll held at zero.
    Line,
}

/// A thrust bearing: `pads` identical sector pads of `arc_rad` between `inner_m` and
/// `outer_m`, equally spaced around a collar turning in the direction of increasing angle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThrustBearing {
    pub pads: usize,
    pub arc_rad: f64,
    pub inner_m: f64,
    pub outer_m: f64,
    pub support: Support,
}

impl ThrustBearing {
    /// Checked constructor: every rule a config key must obey, with the value that broke it.
    pub fn new(
        pads: usize,
        arc_rad: f64,
        inner_m: f64,
        outer_m: f64,
        support: Support,
    ) -> Result<ThrustBearing, GeometryError> {
        let bad = |s: String| Err(GeometryError::Invalid(s));
        if pads == 0 {
            return bad("a thrust bearing needs at least one pad".into());
        }
        if !(arc_rad > 0.0) || arc_rad * pads as f64 > 2.0 * std::f64::consts::PI + 1e-12 {
            return bad(format!(
                "pad arc {:.3} deg times {pads} pads must be positive and fit in 360 deg",
                arc_rad.to_degrees()
            ));
        }
        if !(inner_m > 0.0) || !(outer_m > inner_m) || !outer_m.is_finite() {
            return bad(format!(
                "radii must satisfy 0 < inner < outer, got inner {inner_m} m, outer {outer_m} m"
            ));
        }
        match support {
            Support::Tilting {
                radial,
                circumferential,
                ..
            } => {
                let inside = |v: f64| v > 0.0 && v < 1.0;
                if !(inside(radial) && inside(circumferential)) {
                    return bad(format!(
                        "pivot must lie inside the pad: radial {radial} and circumferential \
                         {circumferential} must be in (0, 1)"
                    ));
                }
            }
            Support::TaperLand {
                taper_m,
                land_fraction,
            } => {
                if !(taper_m > 0.0) || !taper_m.is_finite() {
                    return bad(format!("taper depth must be positive, got {taper_m} m"));
                }
                if !(0.0..1.0).contains(&land_fraction) {
                    return bad(format!(
                        "land fraction must be in [0, 1), got {land_fraction}"
                    ));
                }
            }
            Support::Step {
                step_m,
                step_fraction,
            } => {
                if !(step_m > 0.0) || !step_m.is_finite() {
                    return bad(format!("step height must be positive, got {step_m} m"));
                }
                if !(step_fraction > 0.0 && step_fraction < 1.0) {
                    return bad(format!(
                        "step fraction must be in (0, 1), got {step_fraction}"
                    ));
                }
            }
        }
        Ok(ThrustBearing {
            pads,
            arc_rad,
            inner_m,
            outer_m,
            support,
        })
    }

    /// The arc fraction (from the leading edge) where the film's profile has a kink or a
    /// jump (taper end, step), if any: the pad grid puts a node there.
    pub fn feature_fraction(&self) -> Option<f64> {
        match self.support {
            Support::TaperLand { land_fraction, .. } if land_fraction > 0.0 => {
                Some(1.0 - land_fraction)
            }
            Support::Step { step_fraction, .. } => Some(step_fraction),
            _ => None,
        }
    }

    /// The reference film `C` of the dimensionless variables: the taper depth or step
    /// height of a fixed pad, `1e-4` times the outer radius for a tilting pad.
    pub fn film_scale_m(&self) -> f64 {
        match self.support {
            Support::TaperLand { taper_m, .. } => taper_m,
            Support::Step { step_m, .. } => step_m,
            Support::Tilting { .. } => 1e-4 * self.outer_m,
        }
    }
}
