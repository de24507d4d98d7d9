//! Tilting-pad journal bearings (thesis 2.1, 3.3.1, eqs. 3.3.8 to 3.3.12).
//!
//! # Kinematics
//!
//! Pad `i` pivots at angle `theta_i`. Its generalized coordinates, in units of the bearing
//! clearance `C`, are the tilt `d_i = (R_p + t) delta_i / C` (`delta_i` the tilt angle,
//! positive in the direction of rotation, `R_p + t` the distance from the pad's centre of
//! curvature to the pivot) and, for a flexible pivot or a hydraulic chamber, the radial pivot
//! displacement `s_i` (positive outwards). The film of pad `i` with the journal at `(x, y)`:
//!
//! ```text
//! h = C_p/C - (C_p/C - 1) cos(theta - theta_i) - x cos(theta) - y sin(theta)
//!     - d_i sin(theta - theta_i) + s_i cos(theta - theta_i)
//! ```
//!
//! (a rotation `delta` of the pad about the pivot moves its centre of curvature by
//! `(R_p + t) delta` perpendicular to the pivot line, hence the `sin` term; the sign is checked
//! against finite differences in the tests).
//!
//! # Forces
//!
//! The generalized film force on coordinate `q` (journal or pad) is `Q_q = sum p dh/dq dA`,
//! the virtual work of the film pressure: for the journal it is the film force
//! (`Q_x = -sum p cos(theta) dA`), for a pad's tilt the moment about the pivot divided by
//! `(R_p + t)`, for its radial coordinate the radial film force on the pad. The film stiffness
//! and damping over all coordinates are `K_qr = -dQ_q/dq_r`, `B_qr = -dQ_q/dq'_r`: a pad's
//! block couples only to itself and to the journal (thesis eq. 3.3.10).
//!
//! # Equilibrium
//!
//! Unknowns: journal position, each pad's tilt and, where it moves, its radial coordinate
//! (the thesis's 2 + 2N equations). Residuals: journal force balance, zero moment about each
//! pivot, radial balance `Q_s - k_pivot s - P_chamber A_chamber = 0` (the chamber pushes the
//! pad towards the journal). Newton with `K + K_pivot` as Jacobian, one cavitation active-set
//! step per iteration, steps halved while a film would close. A pad that carries no pressure
//! (fully cavitated: the flutter condition of thesis 4.1.1) has no moment for any tilt; a
//! regularizing tilt stiffness of `1e-6 W` drives such a pad to zero tilt and changes a
//! loaded pad's tilt by about `1e-6` of itself.
//!
//! # Frequency reduction
//!
//! With `Z = K + j w B` (w = excitation / running speed) over journal (j) and pad (p)
//! coordinates, pad inertia `M_p` and pivot impedance `Z_pivot`:
//! `Z_red(w) = Z_jj - Z_jp (Z_pp + Z_pivot - w^2 M_p)^-1 Z_pj`, `K = Re Z_red`,
//! `B = Im Z_red / w`. The pad blocks are independent, so the inverse is block diagonal:
//! small dense algebra per frequency, no Reynolds solve.

use crate::active::{ActiveLubrication, PortLinearization};
use crate::bearing::Land;
use crate::error::GeometryError;
use crate::model::GridSpec;
use nalgebra::{Complex, DMatrix};
use reynolds_core::grid::Nodes;
use reynolds_core::inject::orifice_conductance;
use reynolds_core::{
    integrate, Cavitation, Edges, Injection, LcpOptions, Orifice, Port, Reynolds, StaticSolution,
};
use std::f64::consts::PI;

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
    fn land(&self) -> Land {
        Land {
            start: self.start,
            end: self.end,
            preload: self.preload,
            offset_angle: self.pivot_angle,
        }
    }

    /// Whether the pad has a radial coordinate.
    pub fn moves_radially(&self) -> bool {
        !matches!(self.pivot, Pivot::Rigid)
    }

    /// The journal position that gives the same film without the pad's own motion.
    fn effective(&self, x: f64, y: f64, tilt: f64, radial: f64) -> (f64, f64) {
        let (s, c) = self.pivot_angle.sin_cos();
        (x - tilt * s - radial * c, y + tilt * c - radial * s)
    }
}

/// The physical bearing and operating point, needed when pads have inertia or pivots
/// have stiffness (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Physical {
    pub radius_m: f64,
    pub length_m: f64,
    /// Bearing (assembled) clearance C.
    pub clearance_m: f64,
    pub pad_thickness_m: f64,
    pub viscosity_pa_s: f64,
    /// Running speed (rad/s).
    pub speed_rad_s: f64,
}

impl Physical {
    /// Newtons per solver force unit: `mu Omega R^3 L / (2 C^2)`.
    pub fn force_unit(&self) -> f64 {
        self.viscosity_pa_s * self.speed_rad_s * self.radius_m.powi(3) * self.length_m
            / (2.0 * self.clearance_m.powi(2))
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

/// Pad mass and support in solver units (see [`TiltingPadModel`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct PadDynamics {
    tilt_inertia: f64,
    radial_mass: f64,
    pivot_stiffness: f64,
    pivot_damping: f64,
    chamber_force: f64,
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
            if self.physical.is_none() {
                return Err(GeometryError::Invalid(
                    "active lubrication needs the physical bearing (radius, length, clearance, viscosity, speed)".into(),
                ));
            }
            a.validate(self.pads.len())?;
            for (v, l) in a.valves.iter().enumerate() {
                let along =
                    |pad: usize| (self.pads[pad].pivot_angle - l.axis_deg.to_radians()).cos();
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

    /// Pad masses and supports in solver units.
    fn dynamics(&self) -> Vec<PadDynamics> {
        self.pads
            .iter()
            .map(|p| {
                let Some(ph) = &self.physical else {
                    return PadDynamics::default();
                };
                let fu = ph.force_unit();
                let c = ph.clearance_m;
                let w = ph.speed_rad_s;
                let arm = ph.radius_m + c / (1.0 - p.preload) + ph.pad_thickness_m;
                let (k, b, f) = match p.pivot {
                    Pivot::Rigid => (0.0, 0.0, 0.0),
                    Pivot::Flexible {
                        stiffness_n_per_m,
                        damping_n_s_per_m,
                    } => (stiffness_n_per_m, damping_n_s_per_m, 0.0),
                    Pivot::Chamber {
                        membrane_stiffness_n_per_m,
                        area_m2,
                        pressure_pa,
                    } => (membrane_stiffness_n_per_m, 0.0, pressure_pa * area_m2),
                };
                PadDynamics {
                    tilt_inertia: p.inertia_kg_m2 * c * w * w / (arm * arm * fu),
                    radial_mass: p.mass_kg * c * w * w / fu,
                    pivot_stiffness: k * c / fu,
                    pivot_damping: b * c * w / fu,
                    chamber_force: f / fu,
                }
            })
            .collect()
    }
}

/// A tilting-pad bearing ready to solve: one Reynolds domain per pad.
#[derive(Debug, Clone)]
pub struct TiltingPadModel {
    bearing: TiltingPadBearing,
    solvers: Vec<Reynolds>,
    /// Per pad: its orifices on its grid (footprint, conductance) and its global port.
    injection: Vec<Option<PadInjection>>,
    cavitation: Cavitation,
    dynamics: Vec<PadDynamics>,
    dofs: Vec<Dof>,
}

/// The orifices of one pad on its grid.
#[derive(Debug, Clone)]
struct PadInjection {
    orifices: Vec<Orifice>,
    port: usize,
}

/// What a generalized coordinate is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Dof {
    X,
    Y,
    Tilt(usize),
    Radial(usize),
}

/// The state and linearization of a tilting-pad bearing at one configuration, in solver
/// units (forces `F* = F / (mu Omega R^3 L / (2 C^2))`, coordinates in C, rates per
/// `tau = Omega t`).
#[derive(Debug, Clone)]
pub struct TiltingPadSolution {
    /// Journal position.
    pub x: f64,
    pub y: f64,
    /// Pad tilts `(R_p + t) delta / C` and radial pivot displacements `s / C`.
    pub tilts: Vec<f64>,
    pub radial: Vec<f64>,
    /// Film force on the journal.
    pub force: [f64; 2],
    /// Generalized film forces on every coordinate (order of [`TiltingPadBearing::dof_names`]).
    pub generalized_force: Vec<f64>,
    /// Film stiffness and damping over all coordinates, without the pivots.
    pub film_stiffness: DMatrix<f64>,
    pub film_damping: DMatrix<f64>,
    /// Pivot stiffness, damping and pad inertia over all coordinates (diagonal).
    pub support_stiffness: DMatrix<f64>,
    pub support_damping: DMatrix<f64>,
    pub inertia: DMatrix<f64>,
    pub friction: f64,
    pub peak_pressure: f64,
    pub flow_in: f64,
    pub flow_side: f64,
    pub min_film: f64,
    pub factorizations: usize,
    /// (first coordinate, count) of each pad's block.
    pub pad_blocks: Vec<(usize, usize)>,
    /// Whether every pad's cavitation set satisfied the complementarity conditions.
    pub settled: bool,
    /// The lumped port responses (active lubrication with injection), for
    /// [`crate::active::ActiveDynamics`].
    pub ports: Option<PortLinearization>,
}

/// Largest change of any coordinate (units of C) in one Newton step.
const MAX_STEP: f64 = 0.25;

/// Most Gauss-Seidel sweeps over a pad's (tilt, radial) per journal position.
const PAD_SWEEPS: usize = 30;

/// Most residual evaluations of one 1-D root search.
const ROOT_EVALUATIONS: usize = 60;

/// Root of a decreasing residual `r(z)` near `z0`: Newton steps (with the slope `-dr/dz`)
/// while they go the way the residual's sign says and stay inside the bracket found so far;
/// otherwise expansion (doubling steps) until the sign changes, then bisection. `eval`
/// returns `None` where the film would close (treated as beyond the root). Returns the root
/// and the residual there (the best point found if the evaluation budget runs out).
fn root_1d(
    eval: &mut dyn FnMut(f64) -> Result<Option<(f64, f64)>, GeometryError>,
    z0: f64,
    tol: f64,
) -> Result<(f64, f64), GeometryError> {
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    let mut z = z0;
    let mut expand = 0.05;
    let mut best = (z0, f64::INFINITY);
    for _ in 0..ROOT_EVALUATIONS {
        let Some((r, slope)) = eval(z)? else {
            // Film closed: the root lies back towards the last good point.
            if z > best.0 {
                hi = hi.min(z);
            } else {
                lo = lo.max(z);
            }
            z = if lo.is_finite() && hi.is_finite() {
                0.5 * (lo + hi)
            } else {
                0.5 * (z + best.0)
            };
            continue;
        };
        if r.abs() < best.1.abs() {
            best = (z, r);
        }
        if r.abs() < tol {
            return Ok((z, r));
        }
        if r > 0.0 {
            lo = z;
        } else {
            hi = z;
        }
        let newton = z + r / slope;
        let goes_right_way = slope > 0.0 && (newton - z) * r > 0.0;
        let inside = newton > lo && newton < hi;
        z = if goes_right_way && inside && (newton - z).abs() <= MAX_STEP {
            newton
        } else if lo.is_finite() && hi.is_finite() {
            0.5 * (lo + hi)
        } else {
            let zz = z + expand * r.signum();
            expand = (2.0 * expand).min(MAX_STEP);
            zz
        };
    }
    Ok(best)
}

/// One pad's film solution and linearization (see `TiltingPadModel::pad_block`).
struct PadBlock {
    /// Global port, generalized force per unit port pressure (per local coordinate),
    /// film-side port flow per coordinate displacement and velocity, port flow per unit port
    /// pressure, static port pressure and flow.
    port: Option<PadPort>,
    dofs: Vec<usize>,
    q: Vec<f64>,
    k: DMatrix<f64>,
    b: DMatrix<f64>,
    friction: f64,
    peak: f64,
    flow_in: f64,
    flow_side: f64,
    factorizations: usize,
    settled: bool,
    active: Vec<bool>,
}

#[derive(Debug, Clone)]
struct PadPort {
    port: usize,
    e: Vec<f64>,
    n_disp: Vec<f64>,
    n_vel: Vec<f64>,
    f: f64,
    pressure: f64,
    flow: f64,
}

/// Regularizing tilt stiffness, relative to the load (see the module docs).
const TILT_REGULARIZATION: f64 = 1e-6;

impl TiltingPadModel {
    /// Discretize every pad with `grid` nodes (circumferential x axial).
    pub fn new(
        bearing: &TiltingPadBearing,
        grid: &GridSpec,
        cavitation: Cavitation,
    ) -> Result<TiltingPadModel, GeometryError> {
        bearing.validate()?;
        let a = bearing.length_to_diameter.powi(-2);
        let mut solvers = Vec::with_capacity(bearing.pads.len());
        let mut injection = Vec::with_capacity(bearing.pads.len());
        for (i, p) in bearing.pads.iter().enumerate() {
            let theta = Nodes::clustered(
                p.start,
                p.end,
                grid.circumferential,
                grid.circumferential_clustering,
            )?;
            // Pads with orifices get refined grids in every mode (so that modes compare on
            // the same grids); the orifices carry flow only when the mode injects.
            let sites: Vec<_> = match (&bearing.active, &bearing.physical) {
                (Some(act), Some(_)) => act
                    .orifices
                    .iter()
                    .filter(|o| o.pad == i)
                    .copied()
                    .collect(),
                _ => Vec::new(),
            };
            if sites.is_empty() {
                solvers.push(Reynolds::new(grid.grid(theta, false)?, a)?);
                injection.push(None);
                continue;
            }
            let (act, ph) = match (&bearing.active, &bearing.physical) {
                (Some(a), Some(p)) => (a, p),
                _ => unreachable!("sites need both"),
            };
            let arc = p.end - p.start;
            let centre = |o: &crate::active::OrificeSite| p.start + o.position * arc;
            let tf: Vec<(f64, f64)> = sites
                .iter()
                .map(|o| (centre(o), 0.5 * o.diameter_m / ph.radius_m))
                .collect();
            let zf: Vec<(f64, f64)> = sites
                .iter()
                .map(|o| (o.zbar, o.diameter_m / ph.length_m))
                .collect();
            if grid.mid_plane_symmetry {
                if let Some(o) = sites.iter().find(|o| o.zbar != 0.0) {
                    return Err(GeometryError::Invalid(format!(
                        "an orifice off the mid-plane (pad {}, zbar = {}) has no mirror image: solve the full length (mid-plane symmetry off)",
                        o.pad + 1,
                        o.zbar
                    )));
                }
            }
            let theta = theta.refined(&tf, act.cells_across, false)?;
            let solver = Reynolds::new(grid.grid_refined(theta, &zf, act.cells_across)?, a)?;
            let port = act.port_of_pad(i).expect("validated: pad has a port");
            let orifices = sites
                .iter()
                .zip(tf.iter().zip(&zf))
                .map(|(o, (&(tc, rt), &(zc, rz)))| {
                    Ok(Orifice {
                        weights: solver.orifice_footprint(tc, zc, rt, rz)?,
                        conductance: orifice_conductance(
                            o.diameter_m,
                            o.length_m,
                            ph.radius_m,
                            ph.clearance_m,
                            ph.length_m,
                        ),
                        port: 0,
                    })
                })
                .collect::<Result<Vec<_>, GeometryError>>()?;
            solvers.push(solver);
            injection.push(
                act.mode
                    .injects()
                    .then_some(PadInjection { orifices, port }),
            );
        }
        let mut dofs = vec![Dof::X, Dof::Y];
        for (i, p) in bearing.pads.iter().enumerate() {
            if !bearing.lock_tilt {
                dofs.push(Dof::Tilt(i));
            }
            if p.moves_radially() {
                dofs.push(Dof::Radial(i));
            }
        }
        Ok(TiltingPadModel {
            dynamics: bearing.dynamics(),
            bearing: bearing.clone(),
            solvers,
            injection,
            cavitation,
            dofs,
        })
    }

    /// The bearing.
    pub fn bearing(&self) -> &TiltingPadBearing {
        &self.bearing
    }

    /// Number of generalized coordinates.
    pub fn n_dofs(&self) -> usize {
        self.dofs.len()
    }

    fn unpack(&self, u: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let n = self.bearing.pads.len();
        let (mut t, mut r) = (vec![0.0; n], vec![0.0; n]);
        for (k, d) in self.dofs.iter().enumerate() {
            match *d {
                Dof::Tilt(i) => t[i] = u[k],
                Dof::Radial(i) => r[i] = u[k],
                _ => {}
            }
        }
        (t, r)
    }

    /// (first coordinate, count) of each pad's coordinates.
    fn pad_blocks(&self) -> Vec<(usize, usize)> {
        let mut out: Vec<(usize, usize)> = Vec::new();
        let mut last = None;
        for (k, d) in self.dofs.iter().enumerate() {
            let pad = match *d {
                Dof::Tilt(i) | Dof::Radial(i) => i,
                _ => continue,
            };
            if last == Some(pad) {
                if let Some(b) = out.last_mut() {
                    b.1 += 1;
                }
            } else {
                out.push((k, 1));
                last = Some(pad);
            }
        }
        out
    }

    /// Smallest film over the pads for state `u`.
    fn min_film(&self, u: &[f64]) -> f64 {
        let (t, r) = self.unpack(u);
        self.bearing
            .pads
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let (xe, ye) = p.effective(u[0], u[1], t[i], r[i]);
                p.land().min_film(xe, ye)
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// Solve pad `i`'s film at journal `(x, y)` with the pad at `tilt`, `radial`: its
    /// generalized forces and film stiffness and damping over the coordinates it depends on
    /// (`x`, `y` and its own), in global coordinate numbering; with `ports`, also its port
    /// responses (only the final state of an equilibrium needs them, not its searches).
    #[allow(clippy::too_many_arguments)]
    fn pad_block(
        &self,
        i: usize,
        x: f64,
        y: f64,
        tilt: f64,
        radial: f64,
        warm: Option<&[bool]>,
        lcp: &LcpOptions,
        ports: bool,
    ) -> Result<PadBlock, GeometryError> {
        let pad = &self.bearing.pads[i];
        let solver = &self.solvers[i];
        let (xe, ye) = pad.effective(x, y, tilt, radial);
        if !(pad.land().min_film(xe, ye) > 0.0) {
            return Err(GeometryError::OutsideClearance {
                target: format!("pad {} at tilt {tilt:.4}, radial {radial:.4}", i + 1),
                eccentricity: x.hypot(y),
            });
        }
        let land = pad.land();
        let grid = solver.grid();
        let h = grid.sample_theta(&|t| land.film(t, xe, ye));
        let inj = self.pad_injection(i);
        let sol: StaticSolution = solver.solve_injected(
            &h,
            self.cavitation,
            &Edges::ambient(),
            inj.as_ref(),
            warm,
            lcp,
        )?;
        // The coordinates this pad's film depends on, with dh/dq as functions of theta.
        let tp = pad.pivot_angle;
        let mut dofs = Vec::new();
        let mut funcs: Vec<Box<dyn Fn(f64) -> f64>> = Vec::new();
        for (kk, d) in self.dofs.iter().enumerate() {
            match *d {
                Dof::X => funcs.push(Box::new(|t: f64| -t.cos())),
                Dof::Y => funcs.push(Box::new(|t: f64| -t.sin())),
                Dof::Tilt(j) if j == i => funcs.push(Box::new(move |t: f64| -(t - tp).sin())),
                Dof::Radial(j) if j == i => funcs.push(Box::new(move |t: f64| (t - tp).cos())),
                _ => continue,
            }
            dofs.push(kk);
        }
        let fields: Vec<_> = funcs.iter().map(|f| grid.sample_theta(f)).collect();
        let refs: Vec<&_> = fields.iter().collect();
        let pert = sol.perturb(&refs)?;
        let n = dofs.len();
        let mut q = vec![0.0; n];
        let mut k = DMatrix::zeros(n, n);
        let mut b = DMatrix::zeros(n, n);
        for a in 0..n {
            // Q_a = sum p dh/dq_a dA; K_ab = -sum p_b dh/dq_a dA.
            q[a] = integrate::weighted_field(grid, &sol.p, &fields[a]);
            for bb in 0..n {
                k[(a, bb)] = -integrate::weighted_field(grid, &pert[bb].displacement, &fields[a]);
                b[(a, bb)] = -integrate::weighted_field(grid, &pert[bb].velocity, &fields[a]);
            }
        }
        let [lo, hi] = integrate::side_flow(grid, sol.film(), &sol.p, solver.axial_coeff());
        let port = match (&self.injection[i], &inj) {
            (Some(pi), Some(inj)) if ports => {
                let resp = sol.port_responses()?;
                let r = &resp[0];
                let g: Vec<f64> = inj.orifices.iter().map(|o| o.conductance).collect();
                // Film-side port flow of a field with the port pressure held:
                // -sum_o G_o w_o^T f.
                let flow_of = |f: &[f64]| -> f64 {
                    sol.orifice_means(f)
                        .iter()
                        .zip(&g)
                        .map(|(m, g)| -g * m)
                        .sum()
                };
                Some(PadPort {
                    port: pi.port,
                    e: fields
                        .iter()
                        .map(|f| integrate::weighted_field(grid, r, f))
                        .collect(),
                    n_disp: pert.iter().map(|p| flow_of(&p.displacement)).collect(),
                    n_vel: pert.iter().map(|p| flow_of(&p.velocity)).collect(),
                    f: g.iter().sum::<f64>() + flow_of(r),
                    pressure: sol.port_pressures[0],
                    flow: sol.orifice_flows.iter().sum(),
                })
            }
            _ => None,
        };
        Ok(PadBlock {
            port,
            dofs,
            q,
            k,
            b,
            friction: integrate::friction(grid, sol.film(), &sol.p),
            peak: integrate::peak(&sol.p),
            flow_in: integrate::leading_edge_inflow(grid, sol.film(), &sol.p),
            flow_side: lo + hi,
            factorizations: sol.factorizations,
            settled: sol.settled,
            active: sol.active_set().to_vec(),
        })
    }

    /// The ports of chamber actuation: port `k` is the chamber of the pad it feeds; its
    /// pressure pushes the pad inwards (`-A P` on the radial coordinate) and the pad's outward
    /// velocity compresses it (flow `A ds/dt` into the chamber, i.e. `-A` film-side outflow
    /// per unit velocity). Solver units: pressure `mu Omega R^2 / C^2`, force
    /// `mu Omega R^3 L / (2 C^2)`, flow `Omega R C L / 2`.
    fn chamber_ports(&self, pl: &mut PortLinearization) {
        let (Some(act), Some(ph)) = (&self.bearing.active, &self.bearing.physical) else {
            return;
        };
        let units = crate::active::Units::new(ph);
        let fu = ph.force_unit();
        for (v, l) in act.valves.iter().enumerate() {
            for (port, pad) in [(2 * v, l.pad_a), (2 * v + 1, l.pad_b)] {
                let Pivot::Chamber {
                    area_m2,
                    pressure_pa,
                    ..
                } = self.bearing.pads[pad].pivot
                else {
                    continue;
                };
                let Some(k) = self.dofs.iter().position(|d| *d == Dof::Radial(pad)) else {
                    continue;
                };
                pl.force_per_pressure[(k, port)] = -area_m2 * units.pressure / fu;
                pl.flow_per_velocity[(port, k)] =
                    -area_m2 * ph.clearance_m * ph.speed_rad_s / units.flow;
                pl.pressures[port] = pressure_pa / units.pressure;
            }
        }
    }

    /// The injection of pad `i` for its solve: its orifices and its port's static supply.
    fn pad_injection(&self, i: usize) -> Option<Injection> {
        let pi = self.injection[i].as_ref()?;
        let act = self.bearing.active.as_ref()?;
        let ph = self.bearing.physical.as_ref()?;
        let (flow, conductance) = act.static_supply(pi.port, ph);
        Some(Injection {
            orifices: pi.orifices.clone(),
            ports: vec![Port {
                supply_flow: flow,
                supply_conductance: conductance,
            }],
        })
    }

    /// The same model with every under-lapped valve supplied at `supply_pressure_pa` (the
    /// grids and their symbolic analyses are shared).
    pub fn with_supply_pressure(&self, supply_pressure_pa: f64) -> Result<Self, GeometryError> {
        let mut out = self.clone();
        if let Some(a) = &self.bearing.active {
            out.bearing.active = Some(a.with_supply_pressure(supply_pressure_pa)?);
        }
        Ok(out)
    }

    /// Bring every pad into equilibrium with the journal held at `(x, y)` (the pads are
    /// independent of each other): per pad, Newton on its own coordinates with its film
    /// stiffness plus support as Jacobian, steps bounded by [`MAX_STEP`], halved while the
    /// residual does not fall. `pads[i]` holds (tilt, radial) on entry (the start) and on
    /// return. `w` is the load (solver units) that scales the residuals.
    #[allow(clippy::too_many_arguments)]
    fn equilibrate_pads(
        &self,
        x: f64,
        y: f64,
        pads: &mut [(f64, f64)],
        warm: &mut [Vec<bool>],
        w: f64,
        tol: f64,
        fact: &mut usize,
    ) -> Result<(), GeometryError> {
        let lcp = LcpOptions::default();
        for i in 0..self.bearing.pads.len() {
            let pad = self.bearing.pads[i];
            let dy = self.dynamics[i];
            let tilt_free = !self.bearing.lock_tilt;
            let radial_free = pad.moves_radially();
            if !tilt_free && !radial_free {
                continue;
            }
            // Local coordinates: [tilt?, radial?].
            let pack = |t: f64, r: f64| -> Vec<f64> {
                let mut v = Vec::new();
                if tilt_free {
                    v.push(t);
                }
                if radial_free {
                    v.push(r);
                }
                v
            };
            let unpack = |v: &[f64]| -> (f64, f64) {
                let t = if tilt_free { v[0] } else { 0.0 };
                let r = if radial_free { v[v.len() - 1] } else { 0.0 };
                (t, r)
            };
            let follow = follow_tilt(pad.pivot_angle, x, y);
            // One coordinate at a time (Gauss-Seidel over tilt and radial), each by a
            // safeguarded 1-D root search: the residual falls as the coordinate grows
            // (a restoring film moment or force), so its sign says which way the root lies.
            let mut v = pack(pads[i].0, pads[i].1);
            let nloc = v.len();
            for _sweep in 0..if nloc == 1 { 1 } else { PAD_SWEEPS } {
                let mut worst: f64 = 0.0;
                for c in 0..nloc {
                    let mut eval = |z: f64| -> Result<Option<(f64, f64)>, GeometryError> {
                        let mut vv = v.clone();
                        vv[c] = z;
                        let (t, r) = unpack(&vv);
                        let (xe, ye) = pad.effective(x, y, t, r);
                        if !(pad.land().min_film(xe, ye) > 1e-4) {
                            return Ok(None);
                        }
                        let blk = self.pad_block(i, x, y, t, r, Some(&warm[i]), &lcp, false)?;
                        *fact += blk.factorizations;
                        warm[i] = blk.active.clone();
                        let mut res = blk.q[2 + c];
                        let mut slope = blk.k[(2 + c, 2 + c)];
                        if tilt_free && c == 0 {
                            res -= TILT_REGULARIZATION * w * (z - follow);
                            slope += TILT_REGULARIZATION * w;
                        } else {
                            res -= dy.pivot_stiffness * z + dy.chamber_force;
                            slope += dy.pivot_stiffness;
                        }
                        Ok(Some((res, slope)))
                    };
                    let (z, r0) = root_1d(&mut eval, v[c], tol * w)?;
                    worst = worst.max(r0.abs() / w);
                    v[c] = z;
                }
                if worst < tol {
                    break;
                }
            }
            pads[i] = unpack(&v);
        }
        Ok(())
    }

    /// Solve the films and their perturbations at state `u` (journal x, y, then the pad
    /// coordinates in [`TiltingPadBearing::dof_names`] order).
    pub fn at_state(
        &self,
        u: &[f64],
        warm: Option<&[Vec<bool>]>,
        lcp: &LcpOptions,
    ) -> Result<(TiltingPadSolution, Vec<Vec<bool>>), GeometryError> {
        let nd = self.dofs.len();
        if u.len() != nd {
            return Err(GeometryError::Invalid(format!(
                "state has {} coordinates, the bearing {nd}",
                u.len()
            )));
        }
        let min_film = self.min_film(u);
        if !(min_film > 0.0) {
            return Err(GeometryError::OutsideClearance {
                target: format!(
                    "journal at ({:.4}, {:.4}) with the pads as given",
                    u[0], u[1]
                ),
                eccentricity: u[0].hypot(u[1]),
            });
        }
        let (tilts, radial) = self.unpack(u);
        let mut k = DMatrix::zeros(nd, nd);
        let mut b = DMatrix::zeros(nd, nd);
        let mut q = vec![0.0; nd];
        let (mut friction, mut peak, mut flow_in, mut flow_side) =
            (0.0, f64::NEG_INFINITY, 0.0, 0.0);
        let mut fact = 0;
        let mut settled = true;
        let mut active = Vec::with_capacity(self.solvers.len());
        let np = self.bearing.active.as_ref().map_or(0, |a| a.n_ports());
        let chambers = self.bearing.active.as_ref().is_some_and(|a| a.chambers);
        let any_port = chambers || self.injection.iter().any(|p| p.is_some());
        let mut pl = PortLinearization {
            force_per_pressure: DMatrix::zeros(nd, np),
            flow_per_displacement: DMatrix::zeros(np, nd),
            flow_per_velocity: DMatrix::zeros(np, nd),
            flow_per_pressure: DMatrix::zeros(np, np),
            pressures: vec![0.0; np],
            flows: vec![0.0; np],
        };
        for i in 0..self.bearing.pads.len() {
            let w = warm.and_then(|w| w.get(i)).map(|v| v.as_slice());
            let blk = self.pad_block(i, u[0], u[1], tilts[i], radial[i], w, lcp, true)?;
            for (a, &ka) in blk.dofs.iter().enumerate() {
                q[ka] += blk.q[a];
                for (bb, &kb) in blk.dofs.iter().enumerate() {
                    k[(ka, kb)] += blk.k[(a, bb)];
                    b[(ka, kb)] += blk.b[(a, bb)];
                }
            }
            if let Some(pp) = &blk.port {
                let k = pp.port;
                for (a, &ka) in blk.dofs.iter().enumerate() {
                    pl.force_per_pressure[(ka, k)] += pp.e[a];
                    pl.flow_per_displacement[(k, ka)] += pp.n_disp[a];
                    pl.flow_per_velocity[(k, ka)] += pp.n_vel[a];
                }
                pl.flow_per_pressure[(k, k)] += pp.f;
                pl.pressures[k] = pp.pressure;
                pl.flows[k] += pp.flow;
            }
            friction += blk.friction;
            peak = f64::max(peak, blk.peak);
            flow_in += blk.flow_in;
            flow_side += blk.flow_side;
            fact += blk.factorizations;
            settled &= blk.settled;
            active.push(blk.active);
        }
        if chambers {
            self.chamber_ports(&mut pl);
        }
        let mut ks = DMatrix::zeros(nd, nd);
        let mut bs = DMatrix::zeros(nd, nd);
        let mut m = DMatrix::zeros(nd, nd);
        for (kk, d) in self.dofs.iter().enumerate() {
            match *d {
                Dof::Tilt(i) => m[(kk, kk)] = self.dynamics[i].tilt_inertia,
                Dof::Radial(i) => {
                    let dy = &self.dynamics[i];
                    m[(kk, kk)] = dy.radial_mass;
                    ks[(kk, kk)] = dy.pivot_stiffness;
                    bs[(kk, kk)] = dy.pivot_damping;
                }
                _ => {}
            }
        }
        Ok((
            TiltingPadSolution {
                x: u[0],
                y: u[1],
                tilts,
                radial,
                force: [q[0], q[1]],
                generalized_force: q,
                film_stiffness: k,
                film_damping: b,
                support_stiffness: ks,
                support_damping: bs,
                inertia: m,
                friction,
                peak_pressure: peak,
                flow_in,
                flow_side,
                min_film,
                factorizations: fact,
                pad_blocks: self.pad_blocks(),
                settled,
                ports: any_port.then_some(pl),
            },
            active,
        ))
    }

    /// Starting state: the journal guess, pads untilted, radial coordinates at their
    /// pressure-free balance.
    fn start(&self, x: f64, y: f64) -> Vec<f64> {
        let mut u = vec![0.0; self.dofs.len()];
        u[0] = x;
        u[1] = y;
        for (kk, d) in self.dofs.iter().enumerate() {
            match *d {
                Dof::Radial(i) => {
                    let dy = &self.dynamics[i];
                    // Without film force the pad would sit at -F_chamber / k.
                    u[kk] = (-dy.chamber_force / dy.pivot_stiffness).clamp(-0.5, 0.5);
                }
                Dof::Tilt(i) => {
                    // The pad follows the journal's motion across its pivot line: the film
                    // then depends on the radial motion only (see `follow_tilt`).
                    u[kk] = follow_tilt(self.bearing.pads[i].pivot_angle, x, y);
                }
                _ => {}
            }
        }
        u
    }

    /// Equilibrium with the load along +x: Newton on the journal position (prescribed load
    /// `w`, solver units) or on its attitude (prescribed eccentricity), with the pads brought
    /// into equilibrium at every journal position ([`TiltingPadModel::equilibrate_pads`]) and
    /// the statically condensed stiffness (`Z_red` at zero frequency) as Jacobian.
    fn newton(
        &self,
        w_or_none: Option<f64>,
        fixed_eccentricity: Option<f64>,
        u0: Vec<f64>,
        opts: &crate::NewtonOptions,
    ) -> Result<TiltingPadSolution, GeometryError> {
        let settled = LcpOptions::default();
        let npads = self.bearing.pads.len();
        let (t0, r0) = self.unpack(&u0);
        let mut pads: Vec<(f64, f64)> = t0.into_iter().zip(r0).collect();
        let mut warm: Vec<Vec<bool>> = vec![Vec::new(); npads];
        let (mut x, mut y) = (u0[0], u0[1]);
        let mut fact = 0;
        // Load scale for the pad residuals: the prescribed load, or the film force of the
        // starting state.
        let mut w = match w_or_none {
            Some(w) => w,
            None => {
                let (s0, _) = self.at_state(&u0, None, &settled)?;
                fact += s0.factorizations;
                s0.load().max(1e-12)
            }
        };
        let pad_tol = 0.01 * opts.tolerance;
        let mut res = f64::INFINITY;
        let mut previous: Option<(f64, f64, f64)> = None;
        let mut backtracks = 0;
        for _ in 0..opts.max_iterations {
            self.equilibrate_pads(x, y, &mut pads, &mut warm, w, pad_tol, &mut fact)?;
            let u = self.pack(x, y, &pads);
            let (mut sol, w2) = self.at_state(&u, Some(&warm), &settled)?;
            fact += sol.factorizations;
            warm = w2;
            let k0 = sol.reduced(0.0).k;
            let [fx, fy] = sol.force;
            // Backtrack when the residual grew: a pad that starts or stops carrying load
            // makes the condensed stiffness jump, and full Newton steps then oscillate about
            // the transition.
            let now = match fixed_eccentricity {
                None => (fx + w).hypot(fy) / w,
                Some(_) => fy.atan2(-fx).abs(),
            };
            if let Some((xp, yp, rp)) = previous {
                if now > rp && backtracks < opts.max_halvings {
                    backtracks += 1;
                    x = 0.5 * (x + xp);
                    y = 0.5 * (y + yp);
                    if let Some(eps) = fixed_eccentricity {
                        let phi = y.atan2(x);
                        x = eps * phi.cos();
                        y = eps * phi.sin();
                    }
                    continue;
                }
            }
            backtracks = 0;
            previous = Some((x, y, now));
            let (dx, dy) = match fixed_eccentricity {
                None => {
                    res = (fx + w).hypot(fy) / w;
                    if res < opts.tolerance {
                        sol.factorizations = fact;
                        return Ok(sol);
                    }
                    // F(q + d) ~ F(q) - K0 d = (-w, 0).
                    let det = k0[0][0] * k0[1][1] - k0[0][1] * k0[1][0];
                    if !(det.abs() > 0.0) || !det.is_finite() {
                        break;
                    }
                    let (rx, ry) = (fx + w, fy);
                    (
                        (k0[1][1] * rx - k0[0][1] * ry) / det,
                        (-k0[1][0] * rx + k0[0][0] * ry) / det,
                    )
                }
                Some(eps) => {
                    w = sol.load().max(1e-12);
                    let (g, h) = (-fx, fy);
                    let psi = h.atan2(g);
                    res = psi.abs();
                    if res < opts.tolerance {
                        sol.factorizations = fact;
                        return Ok(sol);
                    }
                    let phi = y.atan2(x);
                    let (qx, qy) = (-eps * phi.sin(), eps * phi.cos());
                    let dfx = -(k0[0][0] * qx + k0[0][1] * qy);
                    let dfy = -(k0[1][0] * qx + k0[1][1] * qy);
                    let dpsi = (g * dfy + h * dfx) / (g * g + h * h);
                    if !(dpsi.abs() > 0.0) || !dpsi.is_finite() {
                        break;
                    }
                    let phi2 = phi + (-psi / dpsi).clamp(-0.5, 0.5);
                    (eps * phi2.cos() - x, eps * phi2.sin() - y)
                }
            };
            // Trust region, then halve while a film would close.
            let big = dx.abs().max(dy.abs());
            let mut scale = if big > MAX_STEP { MAX_STEP / big } else { 1.0 };
            let mut moved = false;
            for _ in 0..=opts.max_halvings {
                let u2 = self.pack(x + scale * dx, y + scale * dy, &pads);
                if self.min_film(&u2) > 1e-4 {
                    x += scale * dx;
                    y += scale * dy;
                    moved = true;
                    break;
                }
                scale *= 0.5;
            }
            if !moved {
                return Err(GeometryError::OutsideClearance {
                    target: String::new(),
                    eccentricity: x.hypot(y),
                });
            }
        }
        Err(GeometryError::NotConverged {
            target: String::new(),
            residual: res,
            iterations: opts.max_iterations,
        })
    }

    /// Film force on the journal at `(x, y)` with every pad brought into equilibrium there
    /// (what a finite-difference check of the reduced stiffness differentiates), and the
    /// largest pad residual over the load `w` that scales it.
    pub fn force_with_pads_in_equilibrium(
        &self,
        x: f64,
        y: f64,
        w: f64,
        tol: f64,
    ) -> Result<([f64; 2], f64), GeometryError> {
        let u0 = self.start(x, y);
        let (t0, r0) = self.unpack(&u0);
        let mut pads: Vec<(f64, f64)> = t0.into_iter().zip(r0).collect();
        let mut warm: Vec<Vec<bool>> = vec![Vec::new(); pads.len()];
        let mut fact = 0;
        self.equilibrate_pads(x, y, &mut pads, &mut warm, w, tol, &mut fact)?;
        let u = self.pack(x, y, &pads);
        let (s, _) = self.at_state(&u, Some(&warm), &LcpOptions::default())?;
        Ok((s.force, self.pad_residual(&s, w)))
    }

    /// Largest pad equilibrium residual (moment about the pivot, radial balance) over `w`.
    pub fn pad_residual(&self, s: &TiltingPadSolution, w: f64) -> f64 {
        let mut worst: f64 = 0.0;
        for (k, d) in self.dofs.iter().enumerate() {
            let r = match *d {
                Dof::Tilt(_) => s.generalized_force[k],
                Dof::Radial(i) => {
                    let dy = &self.dynamics[i];
                    s.generalized_force[k] - dy.pivot_stiffness * s.radial[i] - dy.chamber_force
                }
                _ => continue,
            };
            worst = worst.max(r.abs() / w);
        }
        worst
    }

    /// The state vector from the journal position and the pads' (tilt, radial).
    fn pack(&self, x: f64, y: f64, pads: &[(f64, f64)]) -> Vec<f64> {
        self.dofs
            .iter()
            .map(|d| match *d {
                Dof::X => x,
                Dof::Y => y,
                Dof::Tilt(i) => pads[i].0,
                Dof::Radial(i) => pads[i].1,
            })
            .collect()
    }

    /// Equilibrium for a prescribed Sommerfeld number (load along +x).
    pub fn at_sommerfeld(
        &self,
        s: f64,
        opts: &crate::NewtonOptions,
    ) -> Result<TiltingPadSolution, GeometryError> {
        if !(s > 0.0) || !s.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "Sommerfeld number must be positive and finite, got {s}"
            )));
        }
        let w = crate::groups::load_of_sommerfeld(s);
        // Start from a light-load guess below the pads' clearance, on the load line.
        let e0 = 0.3;
        self.newton(Some(w), None, self.start(e0, 0.0), opts)
            .map_err(|e| retarget(e, format!("Sommerfeld number {s}")))
    }

    /// Equilibrium for a prescribed eccentricity ratio (load along +x): the pads in
    /// equilibrium, the journal's attitude such that the film force points along -x.
    pub fn at_eccentricity(
        &self,
        eps: f64,
        opts: &crate::NewtonOptions,
    ) -> Result<TiltingPadSolution, GeometryError> {
        // Pads that tilt away let the journal pass e = C when the preload is small: the
        // limit is a closing film, which the Newton iteration reports.
        if !(eps > 0.0) || !eps.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "eccentricity must be positive and finite, got {eps}"
            )));
        }
        self.newton(None, Some(eps), self.start(eps, 0.0), opts)
            .map_err(|e| retarget(e, format!("eccentricity {eps}")))
    }
}

/// The tilt that cancels the journal's displacement across the pivot line: the film of a
/// pad depends on the journal position and the tilt only through the radial component
/// `x cos(theta_i) + y sin(theta_i)` and the sum `t + d` of the tangential component
/// `t = -x sin(theta_i) + y cos(theta_i)` and the tilt `d`; `d = -t` is where a pad with a
/// central pivot has a film symmetric about its pivot.
fn follow_tilt(pivot_angle: f64, x: f64, y: f64) -> f64 {
    let (s, c) = pivot_angle.sin_cos();
    x * s - y * c
}

fn retarget(e: GeometryError, target: String) -> GeometryError {
    match e {
        GeometryError::NotConverged {
            residual,
            iterations,
            ..
        } => GeometryError::NotConverged {
            target,
            residual,
            iterations,
        },
        GeometryError::OutsideClearance { eccentricity, .. } => GeometryError::OutsideClearance {
            target,
            eccentricity,
        },
        e => e,
    }
}

/// Reduced 2 x 2 journal coefficients at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reduced {
    pub k: [[f64; 2]; 2],
    pub b: [[f64; 2]; 2],
}

impl TiltingPadSolution {
    /// Film force magnitude (the load, solver units).
    pub fn load(&self) -> f64 {
        self.force[0].hypot(self.force[1])
    }

    /// Full impedance `Z(w) = K + K_s + j w (B + B_s) - w^2 M` over all coordinates, at
    /// frequency ratio `w` (excitation / running speed).
    pub fn impedance(&self, w: f64) -> DMatrix<Complex<f64>> {
        let n = self.film_stiffness.nrows();
        DMatrix::from_fn(n, n, |r, c| {
            Complex::new(
                self.film_stiffness[(r, c)] + self.support_stiffness[(r, c)]
                    - w * w * self.inertia[(r, c)],
                w * (self.film_damping[(r, c)] + self.support_damping[(r, c)]),
            )
        })
    }

    /// Reduced journal coefficients at frequency ratio `w`: pad coordinates condensed with
    /// the pad blocks inverted one pad at a time (module docs). At `w = 0`, `B` is the limit
    /// `Im Z_red / w` for small `w`, evaluated at `w = 1e-6`.
    pub fn reduced(&self, w: f64) -> Reduced {
        let wz = if w == 0.0 { 1e-6 } else { w };
        let z = self.impedance(wz);
        let mut zr = [[z[(0, 0)], z[(0, 1)]], [z[(1, 0)], z[(1, 1)]]];
        for &(a, m) in &self.pad_blocks {
            let zpp = z.view((a, a), (m, m)).clone_owned();
            if zpp.iter().all(|v| v.norm() < 1e-300) {
                continue;
            }
            if let Some(inv) = zpp.try_inverse() {
                let zjp = z.view((0, a), (2, m)).clone_owned();
                let zpj = z.view((a, 0), (m, 2)).clone_owned();
                let corr = &zjp * inv * &zpj;
                for (r, row) in zr.iter_mut().enumerate() {
                    for (c, v) in row.iter_mut().enumerate() {
                        *v -= corr[(r, c)];
                    }
                }
            }
        }
        let mut k = [[0.0; 2]; 2];
        let mut b = [[0.0; 2]; 2];
        for r in 0..2 {
            for c in 0..2 {
                k[r][c] = zr[r][c].re;
                b[r][c] = zr[r][c].im / wz;
            }
        }
        Reduced { k, b }
    }

    /// Reduced coefficients by inverting the whole pad block at once (a check of
    /// [`TiltingPadSolution::reduced`]).
    pub fn reduced_dense(&self, w: f64) -> Option<Reduced> {
        let wz = if w == 0.0 { 1e-6 } else { w };
        let z = self.impedance(wz);
        let n = z.nrows();
        let zpp = z.view((2, 2), (n - 2, n - 2)).clone_owned();
        let inv = zpp.try_inverse()?;
        let corr = z.view((0, 2), (2, n - 2)).clone_owned() * inv * z.view((2, 0), (n - 2, 2));
        let mut k = [[0.0; 2]; 2];
        let mut b = [[0.0; 2]; 2];
        for r in 0..2 {
            for c in 0..2 {
                let v = z[(r, c)] - corr[(r, c)];
                k[r][c] = v.re;
                b[r][c] = v.im / wz;
            }
        }
        Some(Reduced { k, b })
    }
}

/// Attitude angle (deg) of a solution.
pub fn attitude_deg(s: &TiltingPadSolution) -> f64 {
    s.y.atan2(s.x) * 180.0 / PI
}

impl TiltingPadModel {
    /// The reduced journal impedance `Z_red(w)` (solver units, 2 x 2 complex) of an
    /// actively lubricated solution computed directly: one complex dense linear system over
    /// every pad's film unknowns, the port pressures and the pad coordinates, with the valves
    /// and the controller (complex gains per valve, V/m) inside it; the journal motion is
    /// prescribed. No stored response and no superposition: an independent check of
    /// [`crate::active::ActiveDynamics`] for orifices (small grids only, dense storage).
    /// Chamber actuation is not covered (an error).
    #[doc(hidden)]
    pub fn direct_active_impedance(
        &self,
        sol: &TiltingPadSolution,
        w: f64,
        gains: &[Complex<f64>],
    ) -> Result<[[Complex<f64>; 2]; 2], GeometryError> {
        let (Some(act), Some(ph)) = (&self.bearing.active, &self.bearing.physical) else {
            return Err(GeometryError::Invalid(
                "not an actively lubricated bearing".into(),
            ));
        };
        if act.chambers {
            return Err(GeometryError::Invalid(
                "the direct check covers orifices, not chambers".into(),
            ));
        }
        let units = crate::active::Units::new(ph);
        let c = |re: f64, im: f64| Complex::new(re, im);
        let nd = self.dofs.len();
        let np = act.n_ports();
        // Per pad: its dense system, its coordinates and the force weights per unknown.
        struct PadSys {
            sys: reynolds_core::DenseSystem,
            dofs: Vec<usize>,
            weights: Vec<Vec<f64>>,
            port: Option<usize>,
        }
        let mut pads = Vec::new();
        for (i, pad) in self.bearing.pads.iter().enumerate() {
            let solver = &self.solvers[i];
            let grid = solver.grid();
            let (xe, ye) = pad.effective(sol.x, sol.y, sol.tilts[i], sol.radial[i]);
            let land = pad.land();
            let h = grid.sample_theta(&|t| land.film(t, xe, ye));
            let inj = self.pad_injection(i);
            let st = solver.solve_injected(
                &h,
                self.cavitation,
                &Edges::ambient(),
                inj.as_ref(),
                None,
                &LcpOptions::default(),
            )?;
            let tp = pad.pivot_angle;
            let mut dofs = Vec::new();
            let mut fields = Vec::new();
            for (kk, d) in self.dofs.iter().enumerate() {
                let f = match *d {
                    Dof::X => grid.sample_theta(&|t: f64| -t.cos()),
                    Dof::Y => grid.sample_theta(&|t: f64| -t.sin()),
                    Dof::Tilt(j) if j == i => grid.sample_theta(&|t: f64| -(t - tp).sin()),
                    Dof::Radial(j) if j == i => grid.sample_theta(&|t: f64| (t - tp).cos()),
                    _ => continue,
                };
                dofs.push(kk);
                fields.push(f);
            }
            let refs: Vec<&_> = fields.iter().collect();
            let sys = st.dense_perturbation_system(&refs)?;
            // Generalized force per unknown: sum p dh/dq dA (mirror included).
            let weights = fields
                .iter()
                .map(|f| {
                    sys.node
                        .iter()
                        .map(|&m| {
                            let mut e = vec![0.0; grid.len()];
                            e[m] = 1.0;
                            integrate::weighted_field(grid, &e, f)
                        })
                        .collect()
                })
                .collect();
            pads.push(PadSys {
                sys,
                dofs,
                weights,
                port: self.injection[i].as_ref().map(|p| p.port),
            });
        }
        // Unknowns: film of each pad, then ports, then the pad coordinates (2..nd).
        let offs: Vec<usize> = pads
            .iter()
            .scan(0, |s, p| {
                let o = *s;
                *s += p.sys.node.len();
                Some(o)
            })
            .collect();
        let nfilm: usize = pads.iter().map(|p| p.sys.node.len()).sum();
        let n = nfilm + np + (nd - 2);
        let (po, qo) = (nfilm, nfilm + np);
        let mut m = DMatrix::<Complex<f64>>::zeros(n, n);
        let mut rhs = DMatrix::<Complex<f64>>::zeros(n, 2);
        for (p, off) in pads.iter().zip(&offs) {
            let nn = p.sys.node.len();
            for r in 0..nn {
                for cc in 0..nn {
                    m[(off + r, off + cc)] = c(p.sys.matrix[r * nn + cc], 0.0);
                }
            }
            if let Some(k) = p.port {
                for r in 0..nn {
                    m[(off + r, po + k)] -= c(p.sys.port_rhs[0][r], 0.0);
                }
                // Port balance: film-side flow G (dP - w^T dp).
                for o in &p.sys.orifices {
                    m[(po + k, po + k)] += c(o.conductance, 0.0);
                    for &(u, wu) in &o.weights {
                        m[(po + k, off + u)] -= c(o.conductance * wu, 0.0);
                    }
                }
            }
            for (a, &dof) in p.dofs.iter().enumerate() {
                for r in 0..nn {
                    let v = c(p.sys.displacement_rhs[a][r], w * p.sys.velocity_rhs[a][r]);
                    if dof < 2 {
                        rhs[(off + r, dof)] += v;
                    } else {
                        m[(off + r, qo + dof - 2)] -= v;
                    }
                }
                // Pad equations: the generalized film force on the pad's coordinate.
                if dof >= 2 {
                    for r in 0..nn {
                        m[(qo + dof - 2, off + r)] += c(p.weights[a][r], 0.0);
                    }
                }
            }
        }
        for k in 2..nd {
            let z = c(
                sol.support_stiffness[(k, k)] - w * w * sol.inertia[(k, k)],
                w * sol.support_damping[(k, k)],
            );
            m[(qo + k - 2, qo + k - 2)] -= z;
        }
        let ys = units.pressure / units.flow;
        for (v, l) in act.valves.iter().enumerate() {
            let (a, b) = (2 * v, 2 * v + 1);
            let y = l.valve.port_admittance_m3_per_s_per_pa();
            m[(po + a, po + a)] += c(
                y[0][0] * ys,
                w * units.speed * l.line_capacitance_m3_per_pa * ys,
            );
            m[(po + a, po + b)] += c(y[0][1] * ys, 0.0);
            m[(po + b, po + a)] += c(y[1][0] * ys, 0.0);
            m[(po + b, po + b)] += c(
                y[1][1] * ys,
                w * units.speed * l.line_capacitance_m3_per_pa * ys,
            );
            if act.mode.controlled() && l.pressure_gain_v_per_pa != 0.0 {
                // u = G_c (P_A - P_B) drives the spool flow H_v u into A and out of B: on
                // the port rows, with the unknown port pressures.
                let hv = l.valve.at_frequency(w * units.speed);
                let k = Complex::new(hv.re, hv.im) * (l.pressure_gain_v_per_pa * units.pressure)
                    / units.flow;
                m[(po + a, po + a)] -= k;
                m[(po + a, po + b)] += k;
                m[(po + b, po + a)] += k;
                m[(po + b, po + b)] -= k;
            }
            if act.mode.controlled() {
                let hv = l.valve.at_frequency(w * units.speed);
                let g = gains.get(v).copied().unwrap_or_default();
                let spool = Complex::new(hv.re, hv.im) * g * (units.length / units.flow);
                let (sa, ca) = l
                    .sensor_axis_deg
                    .unwrap_or(l.axis_deg)
                    .to_radians()
                    .sin_cos();
                rhs[(po + a, 0)] += spool * ca;
                rhs[(po + a, 1)] += spool * sa;
                rhs[(po + b, 0)] -= spool * ca;
                rhs[(po + b, 1)] -= spool * sa;
            }
        }
        // Ports that feed nothing and have no valve conductance would be singular: their
        // pressure does not matter; pin it.
        for k in 0..np {
            if m[(po + k, po + k)].norm() == 0.0 {
                m[(po + k, po + k)] = c(1.0, 0.0);
            }
        }
        let x = m
            .lu()
            .solve(&rhs)
            .ok_or_else(|| GeometryError::Invalid("singular direct system".into()))?;
        let mut z = [[Complex::new(0.0, 0.0); 2]; 2];
        for (p, off) in pads.iter().zip(&offs) {
            for (a, &dof) in p.dofs.iter().enumerate() {
                if dof >= 2 {
                    continue;
                }
                for col in 0..2 {
                    let f: Complex<f64> = (0..p.sys.node.len())
                        .map(|r| x[(off + r, col)] * p.weights[a][r])
                        .sum();
                    // dF = -Z_red q.
                    z[dof][col] -= f;
                }
            }
        }
        Ok(z)
    }
}
