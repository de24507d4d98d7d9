//! A film arc — a land between grooves, a lobe, or a pad's surface — and its film thickness.
//!
//! All lengths are in units of the bearing (assembled) clearance `C_b`. An arc may be a
//! lobe with preload `m = 1 - C_b/C_p` whose centre of curvature is offset towards the angle
//! `theta_i` (PHYSICS.md):
//!
//! ```text
//! h = C_p/C_b - (C_p/C_b - 1) cos(theta - theta_i) - x cos(theta) - y sin(theta),
//! C_p/C_b = 1/(1 - m)
//! ```
//!
//! so that `h = 1` at `theta_i` with the journal centred. `m = 0` is a plain arc. The film's
//! derivatives with respect to the journal coordinates are `dh/dx = -cos(theta)`,
//! `dh/dy = -sin(theta)` ([`d_film_dx`], [`d_film_dy`]) for every bearing family.

use std::f64::consts::PI;

/// One arc of film between two grooves (or the edges of a partial arc).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Land {
    /// Leading edge (rad, from x in the direction of rotation).
    pub start: f64,
    /// Trailing edge (rad), `start < end <= start + 2 pi`.
    pub end: f64,
    /// Preload `m = 1 - C_b/C_p` in [0, 1).
    pub preload: f64,
    /// Angle of the lobe's offset direction (where the lobe's clearance equals `C_b`).
    pub offset_angle: f64,
}

impl Land {
    /// `C_p / C_b`.
    pub fn clearance_ratio(&self) -> f64 {
        1.0 / (1.0 - self.preload)
    }

    /// Film thickness `h/C_b` at angle `theta` with the journal centre at `(x, y)` (units of
    /// `C_b`).
    #[inline]
    pub fn film(&self, theta: f64, x: f64, y: f64) -> f64 {
        let cr = self.clearance_ratio();
        cr - (cr - 1.0) * (theta - self.offset_angle).cos() - x * theta.cos() - y * theta.sin()
    }

    /// Smallest film thickness on the arc with the journal at `(x, y)`, exact: the film is
    /// `c0 - r cos(theta - beta)`, smallest at `beta` when `beta` lies on the arc, otherwise
    /// at an edge.
    pub fn min_film(&self, x: f64, y: f64) -> f64 {
        let cr = self.clearance_ratio();
        let a = (cr - 1.0) * self.offset_angle.cos() + x;
        let b = (cr - 1.0) * self.offset_angle.sin() + y;
        let beta = b.atan2(a);
        let rel = (beta - self.start).rem_euclid(2.0 * PI);
        if rel <= self.end - self.start {
            cr - a.hypot(b)
        } else {
            self.film(self.start, x, y).min(self.film(self.end, x, y))
        }
    }
}

/// `dh/dx` at angle `theta`: the film's derivative with respect to the journal's x.
#[inline]
pub fn d_film_dx(theta: f64) -> f64 {
    -theta.cos()
}

/// `dh/dy` at angle `theta`: the film's derivative with respect to the journal's y.
#[inline]
pub fn d_film_dy(theta: f64) -> f64 {
    -theta.sin()
}
