//! Fixed-geometry journal bearings: which arcs carry film (plain 360-degree films, lands
//! between axial grooves, partial arcs, lobes). The film thickness of an arc is
//! [`crate::land`]'s; lengths are in units of the bearing (assembled) clearance `C_b`.

use crate::error::GeometryError;
pub use crate::land::Land;

/// Where the film is.
#[derive(Debug, Clone, PartialEq)]
pub enum Layout {
    /// An ungrooved 360-degree film (periodic), plain (no preload).
    Full,
    /// A plain 360-degree film that starts, at ambient pressure, at the section of largest
    /// film (which moves with the journal): the assumption of Raimondi and Boyd (1958), whose
    /// lubricant enters there.
    FullFromMaxFilm,
    /// Separate arcs with Dirichlet edges (groove pressure at grooves, ambient at the edges of
    /// a partial arc).
    Lands(Vec<Land>),
}

/// A fixed-geometry journal bearing.
#[derive(Debug, Clone, PartialEq)]
pub struct JournalBearing {
    /// Length over diameter, L/D.
    pub length_to_diameter: f64,
    pub layout: Layout,
    /// Dimensionless groove (supply) pressure `p C^2/(mu Omega R^2)` at the land edges that
    /// face a groove; the bearing ends are at ambient (zero).
    pub groove_pressure: f64,
}

fn check_ld(ld: f64) -> Result<(), GeometryError> {
    if !(ld > 0.0) || !ld.is_finite() {
        return Err(GeometryError::Invalid(format!(
            "length-to-diameter must be positive and finite, got {ld}"
        )));
    }
    Ok(())
}

impl JournalBearing {
    /// Plain 360-degree bearing.
    pub fn plain(length_to_diameter: f64) -> Result<JournalBearing, GeometryError> {
        check_ld(length_to_diameter)?;
        Ok(JournalBearing {
            length_to_diameter,
            layout: Layout::Full,
            groove_pressure: 0.0,
        })
    }

    /// Plain 360-degree bearing whose film starts at ambient pressure at the section of largest
    /// film ([`Layout::FullFromMaxFilm`], Raimondi and Boyd's inlet).
    pub fn plain_max_film_inlet(length_to_diameter: f64) -> Result<JournalBearing, GeometryError> {
        check_ld(length_to_diameter)?;
        Ok(JournalBearing {
            length_to_diameter,
            layout: Layout::FullFromMaxFilm,
            groove_pressure: 0.0,
        })
    }

    /// `count` equally spaced axial grooves of angular width `width_deg`, the first centred
    /// at `first_center_deg`; each land may be a lobe with `preload` whose offset direction
    /// lies at the fraction `offset` of the land arc from its leading edge (0.5: centred).
    pub fn grooved(
        length_to_diameter: f64,
        count: usize,
        width_deg: f64,
        first_center_deg: f64,
        groove_pressure: f64,
        preload: f64,
        offset: f64,
    ) -> Result<JournalBearing, GeometryError> {
        check_ld(length_to_diameter)?;
        if count == 0 {
            return Err(GeometryError::Invalid(
                "groove count must be at least 1".into(),
            ));
        }
        let pitch = 360.0 / count as f64;
        if !(width_deg > 0.0) || !(width_deg < pitch) {
            return Err(GeometryError::Invalid(format!(
                "groove width must be in (0, {pitch}) deg for {count} grooves, got {width_deg}"
            )));
        }
        check_lobe(preload, offset)?;
        if !groove_pressure.is_finite() || groove_pressure < 0.0 {
            return Err(GeometryError::Invalid(format!(
                "groove pressure must be finite and >= 0, got {groove_pressure}"
            )));
        }
        let lands = (0..count)
            .map(|k| {
                let start = (first_center_deg + k as f64 * pitch + 0.5 * width_deg).to_radians();
                let arc = (pitch - width_deg).to_radians();
                Land {
                    start,
                    end: start + arc,
                    preload,
                    offset_angle: start + offset * arc,
                }
            })
            .collect();
        Ok(JournalBearing {
            length_to_diameter,
            layout: Layout::Lands(lands),
            groove_pressure,
        })
    }

    /// A partial arc of `arc_deg` degrees centred at `center_deg`, ambient at both edges.
    pub fn partial_arc(
        length_to_diameter: f64,
        center_deg: f64,
        arc_deg: f64,
    ) -> Result<JournalBearing, GeometryError> {
        check_ld(length_to_diameter)?;
        if !(arc_deg > 0.0) || !(arc_deg < 360.0) {
            return Err(GeometryError::Invalid(format!(
                "partial arc must span (0, 360) deg, got {arc_deg}"
            )));
        }
        let start = (center_deg - 0.5 * arc_deg).to_radians();
        Ok(JournalBearing {
            length_to_diameter,
            layout: Layout::Lands(vec![Land {
                start,
                end: start + arc_deg.to_radians(),
                preload: 0.0,
                offset_angle: center_deg.to_radians(),
            }]),
            groove_pressure: 0.0,
        })
    }
}

fn check_lobe(preload: f64, offset: f64) -> Result<(), GeometryError> {
    if !(0.0..1.0).contains(&preload) {
        return Err(GeometryError::Invalid(format!(
            "preload must be in [0, 1), got {preload}"
        )));
    }
    if !(0.0..=1.0).contains(&offset) {
        return Err(GeometryError::Invalid(format!(
            "offset must be in [0, 1], got {offset}"
        )));
    }
    Ok(())
}
