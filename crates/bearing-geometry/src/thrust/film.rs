//! One pad's grid and film in the pad's own coordinates.
//!
//! Dimensionless with the outer radius `R` and the reference film `C`
//! ([`ThrustBearing::film_scale_m`]): the pad spans `theta in [0, beta]` from its leading
//! edge (the collar turns towards increasing theta) and `rho = r / R in [rho_1, 1]`. The pivot
//! (or, for a fixed pad, the reference point) is at `(theta_p, rho_p)`; in the pad's
//! Cartesian frame at the pivot a point is at
//! `X = rho sin(theta - theta_p)` (along the rotation) and `Y = rho cos(theta - theta_p) - rho_p`
//! (outwards). The film is
//!
//! ```text
//! h = h_p + profile(theta) - pitch X + roll Y + a rho cos(theta) + b rho sin(theta)
//! ```
//!
//! (`h_p` the film at the pivot set by the collar's axial position, `pitch > 0` opens the
//! leading edge, `roll > 0` the outer radius; `a`, `b` the collar's tilt seen in the pad's
//! angle; tilts in units of `C / R`); `profile` is the taper or the step of a fixed pad.
//! The five film modes `q = (h_p, pitch, roll, a, b)` have the shapes
//! `dh/dq = (1, -X, Y, rho cos theta, rho sin theta)`; the film pressure's generalized forces
//! `Q_i = int p (dh/dq_i) dA` are the load on the collar, the pad's moments about the pivot
//! and the collar moments in the pad's frame.
//!
//! A collar tilted by `phi_x`, `phi_y` (about the bearing's x and y axes, right-handed, the
//! film increasing by `phi_x y - phi_y x`) gives the pad whose leading edge is at the angle
//! `psi` the components `a = phi_x sin psi - phi_y cos psi`, `b = phi_x cos psi + phi_y sin psi`.
//!
//! # The step
//!
//! The grid puts a node on the taper's end or the step (two uniform segments meeting there).
//! On a step the circumferential faces then lie on one side of the jump each, and the
//! scheme's piecewise-linear flux is exact for the 1-D step; the radial faces of the step
//! column's control volume span both films side by side, so their conductance is the
//! width-weighted mean of `h^3` (not `h^3` of a sampled `h`), and a mode's conductance
//! derivative is that of the mean (`3 mean(h^2 dh)`).

use super::bearing::{Support, ThrustBearing};
use crate::error::GeometryError;
use reynolds_core::grid::{Field, Grid, Nodes, RadialMap};

/// The generalized coordinates of a pad: film at the pivot, pitch and roll.
pub const PAD_DOFS: usize = 3;
/// The film modes: the pad's coordinates and the two collar-tilt components.
pub const MODES: usize = 5;

/// State of one pad (dimensionless, module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PadState {
    pub h_pivot: f64,
    pub pitch: f64,
    pub roll: f64,
    /// Collar tilt components `a`, `b` (module docs); zero for an aligned collar.
    pub collar: [f64; 2],
}

impl PadState {
    /// A pad under an aligned collar.
    pub fn aligned(h_pivot: f64, pitch: f64, roll: f64) -> PadState {
        PadState {
            h_pivot,
            pitch,
            roll,
            collar: [0.0, 0.0],
        }
    }
}

/// The pad's grid and geometry.
#[derive(Debug, Clone)]
pub struct PadGeometry {
    pub grid: Grid,
    pub map: RadialMap,
    pub beta: f64,
    pub theta_p: f64,
    pub rho_p: f64,
    /// Column of the taper end or step, if any.
    pub feature_column: Option<usize>,
    /// Taper depth or step height (units of `C`) and where it ends (rad).
    profile: Profile,
    /// The profile and the mode shapes sampled on the grid (the film is linear in the
    /// modes, so a state's film is their combination).
    profile_field: Field,
    modes: Vec<Field>,
    /// Per mode, `(dh/dq_k)_node dtheta_i int rho^2 ds` per node: `Q_k = sum p w_k`.
    weights: Vec<Vec<f64>>,
}

#[derive(Debug, Clone, Copy)]
enum Profile {
    Flat,
    Taper { depth: f64, end: f64 },
    Step { height: f64, at: f64 },
}

impl PadGeometry {
    /// The pad of `bearing` on `nt` x `nr` nodes (circumferential x radial).
    pub fn new(bearing: &ThrustBearing, nt: usize, nr: usize) -> Result<PadGeometry, GeometryError> {
        let beta = bearing.arc_rad;
        let rho1 = bearing.inner_m / bearing.outer_m;
        let map = RadialMap::new(rho1, 1.0)?;
        let c = bearing.film_scale_m();
        let (theta_nodes, feature_column) = match bearing.feature_fraction() {
            Some(f) => {
                let (v, k) = two_segments(beta, f, nt)?;
                (v, Some(k))
            }
            None => (Nodes::uniform(0.0, beta, nt)?, None),
        };
        let grid = Grid::pad(theta_nodes, Nodes::uniform(-1.0, 1.0, nr)?)?;
        let (theta_p, rho_p, profile) = match bearing.support {
            Support::Tilting {
                radial,
                circumferential,
                ..
            } => (
                circumferential * beta,
                rho1 + radial * (1.0 - rho1),
                Profile::Flat,
            ),
            Support::TaperLand {
                taper_m,
                land_fraction,
            } => (
                beta,
                map.radius(0.0),
                Profile::Taper {
                    depth: taper_m / c,
                    end: (1.0 - land_fraction) * beta,
                },
            ),
            Support::Step {
                step_m,
                step_fraction,
            } => (
                beta,
                map.radius(0.0),
                Profile::Step {
                    height: step_m / c,
                    at: step_fraction * beta,
                },
            ),
        };
        let mut pad = PadGeometry {
            grid,
            map,
            beta,
            theta_p,
            rho_p,
            feature_column,
            profile,
            profile_field: Field {
                node: Vec::new(),
                face_t: Vec::new(),
                face_z: Vec::new(),
            },
            modes: Vec::new(),
            weights: Vec::new(),
        };
        pad.profile_field = pad.grid.sample(&|t, _| pad.profile(t, true));
        pad.modes = (0..MODES)
            .map(|k| pad.grid.sample(&|t, z| pad.mode_at(k, t, z)))
            .collect();
        let w2 = pad.map.row_weights(&pad.grid, 2);
        let g = &pad.grid;
        pad.weights = pad
            .modes
            .iter()
            .map(|m| {
                (0..g.len())
                    .map(|n| m.node[n] * g.dtheta(n % g.nt()) * w2[n / g.nt()])
                    .collect()
            })
            .collect();
        Ok(pad)
    }

    /// `Q_k = int f (dh/dq_k) dA` for every film mode (the quadrature of
    /// [`reynolds_core::polar::weighted`]).
    pub fn generalized(&self, f: &[f64]) -> [f64; MODES] {
        let mut q = [0.0; MODES];
        for (qk, w) in q.iter_mut().zip(&self.weights) {
            *qk = f.iter().zip(w).map(|(a, b)| a * b).sum();
        }
        q
    }

    /// `(X, Y)` of a point in the pivot's frame.
    pub fn xy(&self, theta: f64, rho: f64) -> (f64, f64) {
        let (s, c) = (theta - self.theta_p).sin_cos();
        (rho * s, rho * c - self.rho_p)
    }

    /// The profile just west (`east = false`) or east of `theta`.
    fn profile(&self, theta: f64, east: bool) -> f64 {
        match self.profile {
            Profile::Flat => 0.0,
            Profile::Taper { depth, end } => {
                if theta < end {
                    depth * (1.0 - theta / end)
                } else {
                    0.0
                }
            }
            Profile::Step { height, at } => {
                let on = (theta - at).abs() < 1e-12 * self.beta;
                if theta < at || (on && !east) {
                    height
                } else {
                    0.0
                }
            }
        }
    }

    fn h_at(&self, st: &PadState, theta: f64, z: f64, east: bool) -> f64 {
        let rho = self.map.radius(z);
        let (x, y) = self.xy(theta, rho);
        let (sn, cs) = theta.sin_cos();
        st.h_pivot + self.profile(theta, east) - st.pitch * x
            + st.roll * y
            + rho * (st.collar[0] * cs + st.collar[1] * sn)
    }

    /// Mode shape `dh/dq_k` at a point.
    fn mode_at(&self, k: usize, theta: f64, z: f64) -> f64 {
        let rho = self.map.radius(z);
        let (x, y) = self.xy(theta, rho);
        let (sn, cs) = theta.sin_cos();
        [1.0, -x, y, rho * cs, rho * sn][k]
    }

    /// Film thickness of state `st` (with the step column's conductances, module docs).
    pub fn film(&self, st: &PadState) -> Field {
        let c = [st.h_pivot, st.pitch, st.roll, st.collar[0], st.collar[1]];
        let comb = |get: &dyn Fn(&Field) -> &Vec<f64>| -> Vec<f64> {
            let mut v = get(&self.profile_field).clone();
            for (ck, m) in c.iter().zip(&self.modes) {
                if *ck != 0.0 {
                    for (a, b) in v.iter_mut().zip(get(m)) {
                        *a += ck * b;
                    }
                }
            }
            v
        };
        let mut f = Field {
            node: comb(&|f| &f.node),
            face_t: comb(&|f| &f.face_t),
            face_z: comb(&|f| &f.face_z),
        };
        if let (Some(i), Profile::Step { .. }) = (self.feature_column, self.profile) {
            let g = &self.grid;
            let (ww, we) = self.half_widths(i);
            let t = g.theta()[i];
            for j in 0..g.nz() {
                let (hw, he) = (self.h_at(st, t, g.z()[j], false), self.h_at(st, t, g.z()[j], true));
                // Node: the harmonic mean (the Couette shear 1/h of the two halves).
                f.node[g.idx(i, j)] = (ww + we) / (ww / hw + we / he);
            }
            for j in 0..g.nz() - 1 {
                let z = g.z_face(j);
                let (hw, he) = (self.h_at(st, t, z, false), self.h_at(st, t, z, true));
                f.face_z[i + j * g.nt()] =
                    ((ww * hw.powi(3) + we * he.powi(3)) / (ww + we)).cbrt();
            }
        }
        f
    }

    /// Mode shape `k` (0: film at the pivot, 1: pitch, 2: roll, 3 and 4: the collar tilt
    /// components) as a film derivative, with
    /// the step column's conductance derivative (module docs) for film `h` of state `st`.
    pub fn mode(&self, k: usize, st: &PadState, h: &Field) -> Field {
        let mut f = self.modes[k].clone();
        if let (Some(i), Profile::Step { .. }) = (self.feature_column, self.profile) {
            let g = &self.grid;
            let (ww, we) = self.half_widths(i);
            let t = g.theta()[i];
            for j in 0..g.nz() - 1 {
                let z = g.z_face(j);
                let (hw, he) = (self.h_at(st, t, z, false), self.h_at(st, t, z, true));
                let d = self.mode_at(k, t, z);
                let hf = h.face_z[i + j * g.nt()];
                f.face_z[i + j * g.nt()] =
                    d * ((ww * hw * hw + we * he * he) / (ww + we)) / (hf * hf);
            }
        }
        f
    }

    fn half_widths(&self, i: usize) -> (f64, f64) {
        let t = self.grid.theta();
        (0.5 * (t[i] - t[i - 1]), 0.5 * (t[i + 1] - t[i]))
    }
}

/// `n` nodes over `[0, beta]` in two uniform segments meeting at `f beta`, the counts
/// proportional to the lengths (at least two cells each). Returns the nodes and the index
/// of the node at `f beta`.
fn two_segments(beta: f64, f: f64, n: usize) -> Result<(Nodes, usize), GeometryError> {
    let cells = n.max(5) - 1;
    let k = ((f * cells as f64).round() as usize).clamp(2, cells - 2);
    let at = f * beta;
    let v: Vec<f64> = (0..=cells)
        .map(|i| {
            if i <= k {
                at * i as f64 / k as f64
            } else {
                at + (beta - at) * (i - k) as f64 / (cells - k) as f64
            }
        })
        .collect();
    Ok((Nodes::from_vec(v)?, k))
}
