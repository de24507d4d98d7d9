//! Tilting-pad journal bearings: the pads, their pivots (rigid, flexible, hydraulic chamber),
//! pad inertia, and the checks of a bearing's parameters (including its actuation's fit to
//! the pads).

use crate::actuation::ActiveLubrication;
use crate::error::GeometryError;
pub use crate::physical::Physical;

/// How a pad is supported.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Pivot {
    /// Rocker pivot: the pad tilts, the pivot does not move.
    Rigid,
    /// Radially flexible pivot: spring (N/m) and damper (N s/m).
    Flexible {
        stiffness_n_per_m: f64,
        damping_n_s_per_m: f64,
    },
    /// Pad on a hydraulic chamber (thesis 2.1, fig. 3.3.1): membrane stiffness (N/m),
    /// effective area (m^2) and static chamber pressure (Pa, gauge), which pushes the pad
    /// towards the journal.
    Chamber {
        membrane_stiffness_n_per_m: f64,
        area_m2: f64,
        pressure_pa: f64,
    },
}

/// One pad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pad {
    /// Leading and trailing edges (rad, from x in the direction of rotation).
    pub start: f64,
    pub end: f64,
    /// Pivot angle (rad).
    pub pivot_angle: f64,
    /// Preload `m = 1 - C_b/C_p`.
    pub preload: f64,
    pub pivot: Pivot,
    /// Pad mass (kg), for the radial coordinate of a moving pivot.
    pub mass_kg: f64,
    /// Moment of inertia about the pivot (kg m^2, parallel-axis term included).
    pub inertia_kg_m2: f64,
}

impl Pad {
    /// Whether the pad has a radial coordinate.
    pub fn moves_radially(&self) -> bool {
        !matches!(self.pivot, Pivot::Rigid)
    }
}

/// A tilting-pad journal bearing.
#[derive(Debug, Clone, PartialEq)]
pub struct TiltingPadBearing {
    pub length_to_diameter: f64,
    pub pads: Vec<Pad>,
    /// Needed for pad inertia and pivot stiffness; `None` for massless pads on rigid pivots.
    pub physical: Option<Physical>,
    /// Hold every pad at zero tilt (a fixed-geometry lobed bearing built from the pads).
    pub lock_tilt: bool,
    /// Orifices and servo valves (active lubrication); needs `physical`.
    pub active: Option<ActiveLubrication>,
}

impl TiltingPadBearing {
    /// `count` equal pads of arc `arc_deg`, the pivot at the fraction `offset` of the arc
    /// from the leading edge, the first pivot at `first_pivot_deg` (0 = load on pad,
    /// 180/count = load between pads), all with the same preload, support and inertia.
    #[allow(clippy::too_many_arguments)]
    pub fn equal_pads(
        length_to_diameter: f64,
        count: usize,
        arc_deg: f64,
        offset: f64,
        preload: f64,
        first_pivot_deg: f64,
        pivot: Pivot,
        mass_kg: f64,
        inertia_kg_m2: f64,
    ) -> Result<TiltingPadBearing, GeometryError> {
        if count == 0 {
            return Err(GeometryError::Invalid(
                "pad count must be at least 1".into(),
            ));
        }
        let pitch = 360.0 / count as f64;
        if !(arc_deg > 0.0) || !(arc_deg < pitch) {
            return Err(GeometryError::Invalid(format!(
                "pad arc must be in (0, {pitch}) deg for {count} pads, got {arc_deg}"
            )));
        }
        let pads = (0..count)
            .map(|k| {
                let pivot_angle = (first_pivot_deg + k as f64 * pitch).to_radians();
                let start = pivot_angle - offset * arc_deg.to_radians();
                Pad {
                    start,
                    end: start + arc_deg.to_radians(),
                    pivot_angle,
                    preload,
                    pivot,
                    mass_kg,
                    inertia_kg_m2,
                }
            })
            .collect();
        let b = TiltingPadBearing {
            length_to_diameter,
            pads,
            physical: None,
            lock_tilt: false,
            active: None,
        };
        b.validate_geometry()?;
        Ok(b)
    }

    /// Check the parameters, including that pad inertia and moving pivots come with the
    /// physical bearing.
    pub fn validate(&self) -> Result<(), GeometryError> {
        self.validate_geometry()?;
        if let Some(a) = &self.active {
            self.validate_actuation(a)?;
        }
        for (i, p) in self.pads.iter().enumerate() {
            let needs_physical = p.mass_kg > 0.0 || p.inertia_kg_m2 > 0.0 || p.moves_radially();
            if needs_physical && self.physical.is_none() {
                return Err(GeometryError::Invalid(format!(
                    "pad {}: pad inertia and pivot flexibility need the physical bearing (radius, length, clearance, viscosity, speed)",
                    i + 1
                )));
            }
        }
        Ok(())
    }

    /// Check active lubrication against the pads: the physical bearing is given, the valves'
    /// ports feed pads on the right sides of their axes, chambers sit under chamber pivots.
    fn validate_actuation(&self, a: &ActiveLubrication) -> Result<(), GeometryError> {
        if self.physical.is_none() {
            return Err(GeometryError::Invalid(
                "active lubrication needs the physical bearing (radius, length, clearance, viscosity, speed)".into(),
            ));
        }
        a.validate(self.pads.len())?;
        for (v, l) in a.valves.iter().enumerate() {
            let along = |pad: usize| (self.pads[pad].pivot_angle - l.axis_deg.to_radians()).cos();
            if !(along(l.pad_a) > 1e-9 && along(l.pad_b) < -1e-9) {
                return Err(GeometryError::Invalid(format!(
                    "valve {}: port A feeds the pad on the positive side of the valve's axis ({} deg) and port B the pad on the negative side; pads {} and {} (pivots at {:.1} and {:.1} deg) are not",
                    v + 1,
                    l.axis_deg,
                    l.pad_a + 1,
                    l.pad_b + 1,
                    self.pads[l.pad_a].pivot_angle.to_degrees(),
                    self.pads[l.pad_b].pivot_angle.to_degrees()
                )));
            }
        }
        if a.chambers {
            for l in &a.valves {
                for pad in [l.pad_a, l.pad_b] {
                    if !matches!(self.pads[pad].pivot, Pivot::Chamber { .. }) {
                        return Err(GeometryError::Invalid(format!(
                            "chamber actuation: pad {} has no hydraulic chamber (pivot type \"chamber\")",
                            pad + 1
                        )));
                    }
                }
            }
        }
        Ok(())
    }

    /// Check the geometric and support parameters.
    pub fn validate_geometry(&self) -> Result<(), GeometryError> {
        let ld = self.length_to_diameter;
        if !(ld > 0.0) || !ld.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "length-to-diameter must be positive and finite, got {ld}"
            )));
        }
        for (i, p) in self.pads.iter().enumerate() {
            if !(0.0..1.0).contains(&p.preload) {
                return Err(GeometryError::Invalid(format!(
                    "pad {}: preload must be in [0, 1), got {}",
                    i + 1,
                    p.preload
                )));
            }
            if !(p.pivot_angle >= p.start && p.pivot_angle <= p.end) {
                return Err(GeometryError::Invalid(format!(
                    "pad {}: the pivot must lie on the pad (offset in [0, 1])",
                    i + 1
                )));
            }
            if !(p.mass_kg >= 0.0) || !(p.inertia_kg_m2 >= 0.0) {
                return Err(GeometryError::Invalid(format!(
                    "pad {}: mass and inertia must be >= 0",
                    i + 1
                )));
            }
            if let Pivot::Flexible {
                stiffness_n_per_m: k,
                damping_n_s_per_m: b,
            } = p.pivot
            {
                if !(k > 0.0) || !(b >= 0.0) {
                    return Err(GeometryError::Invalid(format!(
                        "pad {}: pivot stiffness must be > 0 and damping >= 0",
                        i + 1
                    )));
                }
            }
            if let Pivot::Chamber {
                membrane_stiffness_n_per_m: k,
                area_m2: a,
                pressure_pa,
            } = p.pivot
            {
                if !(k > 0.0) || !(a > 0.0) || !pressure_pa.is_finite() {
                    return Err(GeometryError::Invalid(format!(
                        "pad {}: membrane stiffness and area must be > 0, pressure finite",
                        i + 1
                    )));
                }
            }
        }
        if let Some(ph) = &self.physical {
            for (name, v) in [
                ("radius", ph.radius_m),
                ("length", ph.length_m),
                ("clearance", ph.clearance_m),
                ("viscosity", ph.viscosity_pa_s),
                ("speed", ph.speed_rad_s),
            ] {
                if !(v > 0.0) || !v.is_finite() {
                    return Err(GeometryError::Invalid(format!(
                        "{name} must be positive and finite, got {v}"
                    )));
                }
            }
            if !(ph.pad_thickness_m >= 0.0) {
                return Err(GeometryError::Invalid("pad thickness must be >= 0".into()));
            }
        }
        Ok(())
    }

    /// Names of the generalized coordinates, in the order of the full matrices: `x`, `y`,
    /// then per pad `tilt<i>` and, for a moving pivot, `radial<i>` (pads numbered from 1).
    pub fn dof_names(&self) -> Vec<String> {
        let mut v = vec!["x".to_string(), "y".to_string()];
        for (i, p) in self.pads.iter().enumerate() {
            if !self.lock_tilt {
                v.push(format!("tilt{}", i + 1));
            }
            if p.moves_radially() {
                v.push(format!("radial{}", i + 1));
            }
        }
        v
    }
}
