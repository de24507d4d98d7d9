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
//! # Steps and pocket edges
//!
//! The grid puts a node on the taper's end, the step and every pocket's circumferential edge,
//! and a control-volume face on every pocket's radial edge ([`super::pocket`]). The
//! circumferential faces then lie on one side of every jump, so the scheme's flux is exact
//! across a step of a 1-D film; a radial face of a column on a circumferential jump spans
//! both films side by side (the width-weighted mean of `h^3`), a radial face on a radial edge
//! joins two half-gaps in series (the harmonic mean of `h^3`), and a face with both combines
//! them (each half-column in series, the halves side by side). A mode's conductance
//! derivative is that of the same mean, and a node on a jump takes the width-weighted
//! harmonic mean of its two films (the Couette shear `1/h` of its halves).

use super::bearing::{Support, ThrustBearing};
use super::pocket::{check_pockets, nodes_through, nodes_with_faces, Pocket};
use crate::error::GeometryError;
use reynolds_core::grid::{Field, Grid, RadialMap};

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
    /// Taper depth or step height (units of `C`) and where it ends (rad).
    profile: Profile,
    /// Pockets: `theta` range (rad), `zbar` range, depth (units of `C`).
    pockets: Vec<([f64; 2], [f64; 2], f64)>,
    /// Nodes on a circumferential jump: node, west and east profile, half widths.
    jump_nodes: Vec<(usize, f64, f64, f64, f64)>,
    /// Radial faces next to a jump: face index, profile west-below, west-above, east-below,
    /// east-above, half widths.
    jump_faces: Vec<(usize, [f64; 4], f64, f64)>,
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
    /// The pad of `bearing` with `pockets` on about `nt` x `nr` nodes (circumferential x
    /// radial; more where edges need their own nodes).
    pub fn new(
        bearing: &ThrustBearing,
        pockets: &[Pocket],
        nt: usize,
        nr: usize,
    ) -> Result<PadGeometry, GeometryError> {
        check_pockets(pockets)?;
        let beta = bearing.arc_rad;
        let rho1 = bearing.inner_m / bearing.outer_m;
        let map = RadialMap::new(rho1, 1.0)?;
        let c = bearing.film_scale_m();
        let zbar = |f: f64| map.zbar(rho1 + f * (1.0 - rho1));
        let mut breaks: Vec<f64> = bearing.feature_fraction().into_iter().collect();
        let mut edges = Vec::new();
        for p in pockets {
            breaks.extend(p.circumferential);
            edges.extend(p.radial.map(zbar));
        }
        let breaks: Vec<f64> = breaks.iter().map(|f| f * beta).collect();
        let grid = Grid::pad(
            nodes_through(0.0, beta, nt, &breaks)?,
            nodes_with_faces(nr, &edges)?,
        )?;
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
            profile,
            pockets: pockets
                .iter()
                .map(|p| {
                    (
                        p.circumferential.map(|f| f * beta),
                        p.radial.map(zbar),
                        p.depth_m / c,
                    )
                })
                .collect(),
            jump_nodes: Vec::new(),
            jump_faces: Vec::new(),
            profile_field: Field {
                node: Vec::new(),
                face_t: Vec::new(),
                face_z: Vec::new(),
            },
            modes: Vec::new(),
            weights: Vec::new(),
        };
        pad.profile_field = pad.grid.sample(&|t, z| pad.profile_side(t, z, 0.0, 0.0));
        pad.find_jumps();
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

    /// The profile (taper or step and pockets, units of `C`) at `(theta, zbar)` displaced by
    /// `st` and `sz` (-1, 0 or 1) times a vanishing offset: the one-sided values at a jump.
    fn profile_side(&self, theta: f64, z: f64, st: f64, sz: f64) -> f64 {
        let t = theta + st * 1e-9 * self.beta;
        let zz = z + sz * 1e-9;
        let base = match self.profile {
            Profile::Flat => 0.0,
            Profile::Taper { depth, end } => {
                if t < end {
                    depth * (1.0 - t / end)
                } else {
                    0.0
                }
            }
            Profile::Step { height, at } => {
                if t < at {
                    height
                } else {
                    0.0
                }
            }
        };
        base + self
            .pockets
            .iter()
            .filter(|(th, zr, _)| t > th[0] && t < th[1] && zz > zr[0] && zz < zr[1])
            .map(|p| p.2)
            .sum::<f64>()
    }

    /// The nodes and radial faces next to a jump of the profile (module docs).
    fn find_jumps(&mut self) {
        let g = &self.grid;
        let (nt, nz) = (g.nt(), g.nz());
        let mut nodes = Vec::new();
        let mut faces = Vec::new();
        for i in 1..nt - 1 {
            let t = g.theta()[i];
            let (ww, we) = (0.5 * (t - g.theta()[i - 1]), 0.5 * (g.theta()[i + 1] - t));
            for j in 0..nz {
                let z = g.z()[j];
                let (pw, pe) = (
                    self.profile_side(t, z, -1.0, 0.0),
                    self.profile_side(t, z, 1.0, 0.0),
                );
                if pw != pe {
                    nodes.push((g.idx(i, j), pw, pe, ww, we));
                }
            }
            for j in 0..nz - 1 {
                let z = g.z_face(j);
                let p = [
                    self.profile_side(t, z, -1.0, -1.0),
                    self.profile_side(t, z, -1.0, 1.0),
                    self.profile_side(t, z, 1.0, -1.0),
                    self.profile_side(t, z, 1.0, 1.0),
                ];
                if p.iter().any(|&v| v != p[0]) {
                    faces.push((i + j * nt, p, ww, we));
                }
            }
        }
        self.jump_nodes = nodes;
        self.jump_faces = faces;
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
        for &(m, pw, pe, ww, we) in &self.jump_nodes {
            let cont = f.node[m] - self.profile_field.node[m];
            f.node[m] = (ww + we) / (ww / (cont + pw) + we / (cont + pe));
        }
        for &(k, p, ww, we) in &self.jump_faces {
            let cont = f.face_z[k] - self.profile_field.face_z[k];
            f.face_z[k] = effective_cube(cont, p, ww, we).0.cbrt();
        }
        f
    }

    /// Mode shape `k` (0: film at the pivot, 1: pitch, 2: roll, 3 and 4: the collar tilt
    /// components) as a film derivative, with the jump faces' conductance derivatives
    /// (module docs) for film `h` of state `st`.
    pub fn mode(&self, k: usize, st: &PadState, h: &Field) -> Field {
        let mut f = self.modes[k].clone();
        for &(kf, p, ww, we) in &self.jump_faces {
            let hf = h.face_z[kf];
            let c = [st.h_pivot, st.pitch, st.roll, st.collar[0], st.collar[1]];
            let cont: f64 = c
                .iter()
                .zip(&self.modes)
                .map(|(a, m)| a * m.face_z[kf])
                .sum();
            let (_, d) = effective_cube(cont, p, ww, we);
            f.face_z[kf] *= d / (3.0 * hf * hf);
        }
        f
    }
}

/// Effective `h^3` of a radial face next to a jump (module docs) for the continuous film
/// `cont` and the four one-sided profiles (west-below, west-above, east-below, east-above),
/// and its derivative per unit change of `cont`.
fn effective_cube(cont: f64, p: [f64; 4], ww: f64, we: f64) -> (f64, f64) {
    let half = |below: f64, above: f64| {
        let (hb, ha) = (cont + below, cont + above);
        let (a, b) = (hb.powi(3), ha.powi(3));
        let harm = 2.0 * a * b / (a + b);
        let d = 2.0 * (b * b * 3.0 * hb * hb + a * a * 3.0 * ha * ha) / ((a + b) * (a + b));
        (harm, d)
    };
    let (w, e) = (half(p[0], p[1]), half(p[2], p[3]));
    (
        (ww * w.0 + we * e.0) / (ww + we),
        (ww * w.1 + we * e.1) / (ww + we),
    )
}
