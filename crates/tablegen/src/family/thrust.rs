//! The thrust-pad family (issue 13): a thin wrapper over [`bearing_geometry::thrust`]. Its
//! rows are its own ([`RowKind::Own`]): the physical operating point (speed x load) in, the
//! physical static values and the collar's 3 x 3 coefficients out, with one dimensionless
//! group, the slider load coefficient (below). No journal column (Sommerfeld number,
//! eccentricity, `kxx`..) is written.
//!
//! Each point is one [`ThrustModel::for_load`] at the first frequency ratio of the point;
//! the coefficients at its other frequencies come from the same pad matrices by small
//! algebra ([`ThrustModel::collar_coefficients`]: the pad tilts condensed per frequency),
//! with no new factorization.
//!
//! **Load coefficient.** `load_number = (W/N) h_min^2 / (mu U L^2 B)` with `W/N` the load of
//! one pad, `U = Omega r_m` the collar speed at the mean radius `r_m = (r1 + r2)/2`,
//! `L = beta r_m` the pad's arc length there (along the sliding) and `B = r2 - r1` its
//! radial width: the load coefficient of the finite plane slider and Rayleigh step pad
//! (Rayleigh 1918, "Notes on the theory of lubrication", Phil. Mag. 35; Hamrock, Schmid &
//! Jacobson, *Fundamentals of Fluid Film Lubrication*, 2nd ed., ch. 8), in which the optimum
//! infinitely wide step carries 0.206 (the scaling of `bearing-geometry`'s thrust tests).
//! Its inverse is the thrust pad's Sommerfeld-type number. `friction_coefficient = T /
//! (W r_m)` (friction torque over load times mean radius).

use super::{Extra, Family, FilmDomains, PointRow, PointSolver, PointSpec, RowKind, SolveContext};
use crate::config::thrust::ThrustConfig;
use bearing_geometry::stability::Stability;
use bearing_geometry::thrust::{
    CollarCoefficients, Operating, Outputs, Support, ThrustModel, ThrustPoint,
};
use bearing_geometry::{Dimensionless, GeometryError, NewtonOptions};

/// Collar coordinates of the 3 x 3 matrices, in order.
pub const COORDINATES: [&str; 3] = ["z", "phix", "phiy"];

/// A validated thrust bearing with its lubricant.
#[derive(Debug, Clone)]
pub struct ThrustPads {
    pub config: ThrustConfig,
    pub viscosity_pa_s: f64,
    pub description: String,
    /// Rows at rest (speed 0: fed pockets only, hydrostatic, pads held level).
    pub speeds_include_rest: bool,
    /// `sweep.frequency-hz` (empty for a ratio axis): the excitation of rows at rest.
    pub frequency_hz: Vec<f64>,
}

impl ThrustPads {
    pub fn new(config: ThrustConfig, viscosity_pa_s: f64) -> ThrustPads {
        let b = &config.bearing;
        let support = match b.support {
            Support::Tilting { pivot, .. } => format!("tilting on {pivot:?} pivots").to_lowercase(),
            Support::TaperLand { .. } => "taper-land".to_string(),
            Support::Step { .. } => "Rayleigh step".to_string(),
        };
        let fed = config.pockets.iter().filter(|p| p.feed.is_some()).count();
        let pockets = match (config.pockets.len(), fed) {
            (0, _) => String::new(),
            (n, 0) => format!(", {n} pocket(s) per pad"),
            (n, f) => format!(", {n} pocket(s) per pad, {f} fed"),
        };
        let description = format!(
            "thrust-pad ({} {support} pads of {} deg, r {} to {} m{pockets})",
            b.pads,
            crate::number::num(b.arc_rad.to_degrees()),
            crate::number::num(b.inner_m),
            crate::number::num(b.outer_m),
        );
        ThrustPads {
            config,
            viscosity_pa_s,
            description,
            speeds_include_rest: false,
            frequency_hz: Vec::new(),
        }
    }

    /// The root attributes of every thrust table.
    fn common_attributes(&self) -> Vec<(String, String)> {
        vec![
            (
                "frame".into(),
                "collar coordinates z (axial, away from the pads: every film grows by z), phix, phiy (tilts about x and y, right-handed: the film grows by phix y - phiy x); pad k's leading edge at 2 pi k / N from x, the collar turning from x towards y; k = -dQ/dq (Q the film's force and moments on the collar)".into(),
            ),
            (
                "definitions".into(),
                "load_number = (W/N) h_min^2 / (mu U L^2 B), U = Omega r_m, L = beta r_m, B = r2 - r1, r_m = (r1 + r2)/2 (slider load coefficient; Rayleigh 1918, Hamrock et al. Fundamentals of Fluid Film Lubrication ch. 8); friction_coefficient = T / (W r_m); freq_ratio = excitation / running speed".into(),
            ),
            (
                "full_matrix_coordinates".into(),
                "z, phix, phiy: k_<i>_<j> and c_<i>_<j> are the force or moment along i per displacement (m) or tilt (rad) along j (per rate for c), the pad coordinates (tilts; the axial motion on an elastic pivot) condensed per excitation frequency, with the pads' pivot stiffness, mass and inertia where given (bearing.support)".into(),
            ),
        ]
    }

    /// Whether a pocket is fed (the table then has the pocket columns).
    pub fn fed(&self) -> bool {
        self.config.pockets.iter().any(|p| p.feed.is_some())
    }
}

impl Family for ThrustPads {
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }

    fn description(&self) -> &str {
        &self.description
    }

    /// A thrust bearing has no L/D (NaN; its tables never write it).
    fn length_to_diameter(&self) -> f64 {
        f64::NAN
    }

    fn unknowns(&self) -> Vec<String> {
        COORDINATES.iter().map(|s| s.to_string()).collect()
    }

    fn row_kind(&self) -> RowKind {
        RowKind::Own
    }

    fn runs_at_rest(&self) -> bool {
        self.fed()
    }

    fn operating_keys(&self) -> Vec<&'static str> {
        vec!["operating.density-kg-m3"]
    }

    fn attributes(&self) -> Vec<(String, String)> {
        let mut a = self.common_attributes();
        if self.speeds_include_rest {
            a.push((
                "at_rest".into(),
                "rows at speed 0: hydrostatic (fed pockets only), pads held level, the collar's film for the load; load_number and freq_ratio are undefined (NaN), friction power 0 (friction_coefficient is then the pressure-driven shear's torque over W r_m); a load beyond the hydrostatic capacity fails its row (the status gives the lift-off supply pressure); the coefficients at each row's frequency_hz, pad coordinates held".into(),
            ));
        }
        a
    }

    fn row_template(&self) -> Option<PointRow> {
        let nan = f64::NAN;
        let outputs = Outputs {
            load_n: nan,
            hmin_m: nan,
            hpivot_m: nan,
            pitch_rad: nan,
            roll_rad: nan,
            pmax_pa: nan,
            friction_torque_nm: nan,
            friction_power_w: nan,
            flow_in_m3_per_s: nan,
            flow_trailing_m3_per_s: nan,
            flow_inner_m3_per_s: nan,
            flow_outer_m3_per_s: nan,
            flow_supply_m3_per_s: nan,
            pocket_pressure_pa: nan,
        };
        let coefficients = CollarCoefficients {
            k: [[nan; 3]; 3],
            c: [[nan; 3]; 3],
        };
        Some(thrust_row(
            &outputs,
            (nan, nan),
            &[coefficients],
            self.fed(),
        ))
    }

    fn film_domains(&self, _n_speeds: usize) -> FilmDomains {
        // One pad is solved for all (every pad sees the same film under the aligned collar).
        FilmDomains {
            per_model: 1,
            models: 1,
        }
    }

    fn solver<'a>(
        &'a self,
        ctx: SolveContext<'a>,
    ) -> Result<Box<dyn PointSolver + 'a>, GeometryError> {
        let model = ThrustModel::with_pockets(
            self.config.bearing,
            &self.config.pockets,
            ctx.grid.circumferential,
            ctx.grid.axial,
            ctx.cavitation,
        )?
        .with_dynamics(self.config.dynamics)?;
        Ok(Box::new(ThrustSolver {
            model,
            viscosity_pa_s: self.viscosity_pa_s,
            newton: *ctx.newton,
            fed: self.fed(),
            frequency_hz: self.frequency_hz.clone(),
        }))
    }
}

struct ThrustSolver {
    model: ThrustModel,
    viscosity_pa_s: f64,
    newton: NewtonOptions,
    fed: bool,
    frequency_hz: Vec<f64>,
}

impl PointSolver for ThrustSolver {
    fn solve(&self, point: &PointSpec) -> Result<(PointRow, usize), GeometryError> {
        let (Some(speed), Some(load)) = (point.speed_rad_s, point.load_n) else {
            return Err(GeometryError::Invalid(
                "a thrust point needs its running speed and load".into(),
            ));
        };
        let op = Operating::new(self.viscosity_pa_s, speed)?;
        // The excitation in the model's time unit: the frequency ratio when running, the
        // frequency (rad/s) times t_u at rest.
        let nus: Vec<f64> = if op.running() {
            point.frequency_ratio.clone()
        } else {
            let t_u = self.model.units(&op).time_s;
            self.frequency_hz
                .iter()
                .map(|f| 2.0 * std::f64::consts::PI * f * t_u)
                .collect()
        };
        let first = nus.first().copied().unwrap_or(1.0);
        let tp = self.model.for_load(load, &op, first, &self.newton)?;
        let per_frequency = nus
            .iter()
            .map(|&nu| self.model.collar_coefficients(&tp.matrices, nu, &op))
            .collect::<Result<Vec<_>, _>>()?;
        let row = thrust_row(
            &tp.outputs,
            groups(&self.model, &tp, &op),
            &per_frequency,
            self.fed,
        );
        Ok((row, tp.factorizations))
    }
}

/// A row with no journal values (its `statics` are never written: [`RowKind::Own`]).
fn no_journal_values() -> Dimensionless {
    let nan2 = [[f64::NAN; 2]; 2];
    Dimensionless {
        sommerfeld: f64::NAN,
        eccentricity: f64::NAN,
        attitude_deg: f64::NAN,
        hmin: f64::NAN,
        pmax: f64::NAN,
        friction: f64::NAN,
        flow_in: f64::NAN,
        flow_side: f64::NAN,
        k: nan2,
        c: nan2,
        stability: Stability {
            wfr: f64::NAN,
            mcrit: f64::NAN,
        },
    }
}

/// The unit of entry (i, j) of the collar stiffness (`damping`: per rate, times s).
fn unit(i: usize, j: usize, damping: bool) -> &'static str {
    match (i == 0, j == 0, damping) {
        (true, true, false) => "N/m",
        (true, false, false) => "N/rad",
        (false, true, false) => "N m/m",
        (false, false, false) => "N m/rad",
        (true, true, true) => "N s/m",
        (true, false, true) => "N s/rad",
        (false, true, true) => "N m s/m",
        (false, false, true) => "N m s/rad",
    }
}

/// The load coefficient and friction coefficient of a solved point (module doc).
pub fn groups(model: &ThrustModel, tp: &ThrustPoint, op: &Operating) -> (f64, f64) {
    let b = &model.bearing;
    let rm = 0.5 * (b.inner_m + b.outer_m);
    let (u, l, w) = (op.speed_rad_s * rm, b.arc_rad * rm, b.outer_m - b.inner_m);
    let o = &tp.outputs;
    let per_pad = o.load_n / b.pads as f64;
    let load_number = match op.running() {
        true => per_pad * o.hmin_m * o.hmin_m / (op.viscosity_pa_s * u * l * l * w),
        false => f64::NAN,
    };
    (load_number, o.friction_torque_nm / (o.load_n * rm))
}

/// The row of a point's outputs, its (load number, friction coefficient) and its collar
/// coefficients per frequency.
fn thrust_row(
    o: &Outputs,
    groups: (f64, f64),
    per_frequency: &[CollarCoefficients],
    fed: bool,
) -> PointRow {
    let (load_number, friction_coefficient) = groups;
    let s = |n: &str| n.to_string();
    let point = |name: &str, unit: &str, description: &str, v: f64| {
        Extra::new(s(name), unit, s(description), v)
    };
    let mut extras = vec![
        point(
            "load_number",
            "1",
            "slider load coefficient (W/N) h_min^2 / (mu U L^2 B) (root attribute definitions)",
            load_number,
        )
        .in_csv(),
        point(
            "friction_coefficient",
            "1",
            "friction torque / (W r_m)",
            friction_coefficient,
        )
        .in_csv(),
        point("hmin_m", "m", "minimum film thickness", o.hmin_m).in_csv(),
        point(
            "hpivot_m",
            "m",
            "film thickness at the pivot (tilting pads) or on the land (fixed pads)",
            o.hpivot_m,
        )
        .in_csv(),
        point(
            "pitch_rad",
            "rad",
            "pad pitch about the pivot (positive: the leading edge opens, a converging film)",
            o.pitch_rad,
        )
        .in_csv(),
        point("roll_rad", "rad", "pad roll about the pivot", o.roll_rad),
        point("pmax_pa", "Pa", "peak film pressure (gauge)", o.pmax_pa).in_csv(),
        point(
            "friction_torque_n_m",
            "N m",
            "friction torque on the collar",
            o.friction_torque_nm,
        ),
        point(
            "friction_power_w",
            "W",
            "friction power (collar shear)",
            o.friction_power_w,
        )
        .in_csv(),
        point(
            "flow_in_m3_per_s",
            "m^3/s",
            "flow entering the films at the pads' leading edges",
            o.flow_in_m3_per_s,
        )
        .in_csv(),
        point(
            "flow_trailing_m3_per_s",
            "m^3/s",
            "flow leaving at the trailing edges",
            o.flow_trailing_m3_per_s,
        ),
        point(
            "flow_inner_m3_per_s",
            "m^3/s",
            "flow leaving through the inner arcs",
            o.flow_inner_m3_per_s,
        ),
        point(
            "flow_outer_m3_per_s",
            "m^3/s",
            "flow leaving through the outer arcs",
            o.flow_outer_m3_per_s,
        ),
    ];
    if fed {
        extras.push(
            point(
                "flow_supply_m3_per_s",
                "m^3/s",
                "flow through the fed pockets' restrictors, all pads (negative: returned to the supply)",
                o.flow_supply_m3_per_s,
            )
            .in_csv(),
        );
        extras.push(
            point(
                "pocket_pressure_pa",
                "Pa",
                "the highest fed-pocket pressure (gauge)",
                o.pocket_pressure_pa,
            )
            .in_csv(),
        );
    }
    let rows = |get: &dyn Fn(&CollarCoefficients) -> f64| {
        per_frequency.iter().map(get).collect::<Vec<f64>>()
    };
    extras.push(
        Extra::rows(
            s("kzz_n_per_m"),
            "N/m",
            s("axial stiffness kzz (pad tilts condensed at the row's frequency)"),
            rows(&|c| c.k[0][0]),
        )
        .in_csv(),
    );
    extras.push(
        Extra::rows(
            s("czz_n_s_per_m"),
            "N s/m",
            s("axial damping czz"),
            rows(&|c| c.c[0][0]),
        )
        .in_csv(),
    );
    for (i, j, name) in [(1, 1, "phix"), (2, 2, "phiy")] {
        extras.push(
            Extra::rows(
                format!("k_{name}_{name}_n_m_per_rad"),
                "N m/rad",
                format!("direct tilt stiffness about {name}"),
                rows(&|c| c.k[i][j]),
            )
            .in_csv(),
        );
        extras.push(
            Extra::rows(
                format!("c_{name}_{name}_n_m_s_per_rad"),
                "N m s/rad",
                format!("direct tilt damping about {name}"),
                rows(&|c| c.c[i][j]),
            )
            .in_csv(),
        );
    }
    for (m, damping) in [("k", false), ("c", true)] {
        for (i, qi) in COORDINATES.iter().enumerate() {
            for (j, qj) in COORDINATES.iter().enumerate() {
                let what = if damping { "damping" } else { "stiffness" };
                extras.push(Extra::rows(
                    format!("{m}_{qi}_{qj}"),
                    unit(i, j, damping),
                    format!(
                        "collar {what}: {} along {qi} per {} along {qj}",
                        if i == 0 { "force" } else { "moment" },
                        if j == 0 { "displacement" } else { "tilt" },
                    ),
                    rows(&|c| if damping { c.c[i][j] } else { c.k[i][j] }),
                ));
            }
        }
    }
    PointRow {
        statics: no_journal_values(),
        per_frequency: Vec::new(),
        stability: Vec::new(),
        saturated: Vec::new(),
        extras,
    }
}
