//! Kinematics of a fixed-geometry journal bearing: the film of each land with the journal at
//! `(x, y)` ([`crate::land::Land::film`]), its derivatives with respect to the two journal
//! coordinates (`dh/dx = -cos(theta)`, `dh/dy = -sin(theta)`), the smallest film, and the
//! section of largest film (where a plain film starts for Raimondi and Boyd).

use super::bearing::{JournalBearing, Layout};
use crate::land::Land;
use crate::land::{d_film_dx, d_film_dy};
use reynolds_core::grid::{Field, Grid};
use std::f64::consts::PI;

impl JournalBearing {
    /// Smallest film (units of `C_b`) with the journal at `(x, y)`.
    pub fn min_film(&self, x: f64, y: f64) -> f64 {
        match &self.layout {
            Layout::Full | Layout::FullFromMaxFilm => 1.0 - x.hypot(y),
            Layout::Lands(lands) => lands
                .iter()
                .map(|l| l.min_film(x, y))
                .fold(f64::INFINITY, f64::min),
        }
    }
}

/// The film of `land` on `grid` with the journal at `(x, y)`.
pub(super) fn land_film(grid: &Grid, land: Land, x: f64, y: f64) -> Field {
    grid.sample_theta(&|t| land.film(t, x, y))
}

/// `dh/dx` and `dh/dy` on `grid`.
pub(super) fn journal_derivatives(grid: &Grid) -> [Field; 2] {
    [grid.sample_theta(&d_film_dx), grid.sample_theta(&d_film_dy)]
}

/// Angle by which a film that starts at the section of largest film is turned, with the
/// journal at `(x, y)`: the side opposite the minimum film.
pub(super) fn max_film_turn(x: f64, y: f64) -> f64 {
    y.atan2(x) + PI
}

/// The angle of the section of largest film in `[0, 2 pi)`.
pub(super) fn max_film_angle(x: f64, y: f64) -> f64 {
    (y.atan2(x) + PI).rem_euclid(2.0 * PI)
}

/// Distance between two angles on the circle.
pub(super) fn angle_dist(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(2.0 * PI);
    d.min(2.0 * PI - d)
}
