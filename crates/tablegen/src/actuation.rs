//! The actuation of a table: servo valves feeding orifices or chambers on pads (active
//! lubrication), attachable to any family with pads (tilting pads; grooved and lobed
//! bearings through their lands as locked pads). Declares the gain axes (evaluated by
//! superposition from each equilibrium's stored responses, no Reynolds solve) and the
//! root attributes of actively lubricated tables, and evaluates an equilibrium's rows.

use crate::row::{Extra, PointRow};
use crate::table::Axis;
use crate::whirl::whirl_fixed_point;
use bearing_geometry::active::{ActiveDynamics, FrequencyTerms, Gains};
use bearing_geometry::stability::lund_stability;
use bearing_geometry::{GeometryError, TiltingPadBearing, TiltingPadModel, TiltingPadSolution};

/// Root attribute of a table whose coefficients hold for one running speed only: that
/// speed (rpm).
pub const SPEED_ATTRIBUTE: &str = "operating_speed_rpm";

/// A named gain set: proportional (V/m) and derivative (V s/m) gains per valve.
#[derive(Debug, Clone, PartialEq)]
pub struct GainSet {
    pub name: String,
    pub per_valve: Vec<Gains>,
}

/// The gain axes of a table (empty without active lubrication).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct GainAxes {
    /// Proportional (V/m) and derivative (V s/m) gains of every valve, two axes.
    pub gain_p: Vec<f64>,
    pub gain_d: Vec<f64>,
    /// Pressure-feedback gains (V/Pa), an axis before the other gains; empty: the config's
    /// `active.valve.pressure-gain-v-per-pa`, no axis.
    pub gain_pressure: Vec<f64>,
    /// Named gain sets (per valve), in place of the `gain_p` and `gain_d` axes (which are then
    /// empty): the axis `gain_set` indexes them.
    pub gain_sets: Vec<GainSet>,
    /// Cross-coupling gains k_g (1) of the X-Y coupled feedback (multirecess active pockets,
    /// `servo::CrossCoupled`), an axis after `gain_d`; empty: no axis (uncoupled).
    pub gain_cross: Vec<f64>,
}

/// The gain axes, in the order of the table (before the frequency).
pub fn gain_axes(plan: &GainAxes) -> Vec<Axis> {
    let mut axes = Vec::new();
    if !plan.gain_pressure.is_empty() {
        axes.push(Axis {
            name: "gain_pressure".into(),
            unit: "V/Pa".into(),
            description: "pressure-feedback gain G_c of every valve (times its gain-scale): u += G_c (P_A - P_B), the port (chamber) pressures".into(),
            values: plan.gain_pressure.clone(),
        });
    }
    if !plan.gain_sets.is_empty() {
        axes.push(Axis {
            name: "gain_set".into(),
            unit: "1".into(),
            description: format!(
                "index of the named gain set (per valve: G_P in V/m, G_D in V s/m): {}",
                plan.gain_sets
                    .iter()
                    .enumerate()
                    .map(|(k, g)| format!(
                        "{k} = {} (G_P {:?}, G_D {:?})",
                        g.name,
                        g.per_valve.iter().map(|x| x.p_v_per_m).collect::<Vec<_>>(),
                        g.per_valve
                            .iter()
                            .map(|x| x.d_v_s_per_m)
                            .collect::<Vec<_>>()
                    ))
                    .collect::<Vec<_>>()
                    .join("; ")
            ),
            values: (0..plan.gain_sets.len()).map(|k| k as f64).collect(),
        });
    }
    if !plan.gain_p.is_empty() {
        axes.push(Axis {
            name: "gain_p".into(),
            unit: "V/m".into(),
            description: "proportional gain G_P of every valve's controller (times its gain-scale), on the journal displacement along the valve's axis".into(),
            values: plan.gain_p.clone(),
        });
        axes.push(Axis {
            name: "gain_d".into(),
            unit: "V s/m".into(),
            description: "derivative gain G_D of every valve's controller (times its gain-scale), on the journal velocity along the valve's axis".into(),
            values: plan.gain_d.clone(),
        });
    }
    if !plan.gain_cross.is_empty() {
        axes.push(Axis {
            name: "gain_cross".into(),
            unit: "1".into(),
            description: "cross-coupling gain k_g of the X-Y coupled feedback: the x valve's error signal x - k_g y, the y valve's y + k_g x (servo::CrossCoupled)".into(),
            values: plan.gain_cross.clone(),
        });
    }
    axes
}

/// Table rows per equilibrium point and frequency: the product of the gain axes.
pub fn gain_points(plan: &GainAxes) -> usize {
    gain_axes(plan).iter().map(|a| a.values.len()).product()
}

/// Root attributes of an actively lubricated bearing (none for a passive one).
pub fn attributes(bearing: &TiltingPadBearing) -> Vec<(String, String)> {
    let Some(a) = &bearing.active else {
        return Vec::new();
    };
    vec![(
        "active_lubrication".to_string(),
        format!(
            "{:?} mode, {} valve(s) feeding {}; the coefficients hold for this running speed, viscosity and clearance only (valve, orifice and controller act in physical units); saturated rows (status \"saturated\") hold the gain at the limit of the valves' linear range |G_P + j w G_D| <= {} V/m",
            a.mode,
            a.valves.len(),
            if a.chambers { "the pads' hydraulic chambers".to_string() } else { format!("{} orifice(s)", a.orifices.len()) },
            a.range.max_gain_v_per_m()
        ),
    )]
}

/// The rows of an actively lubricated point: coefficients per frequency and gain point by
/// superposition (no Reynolds solve), Lund's stability per gain point at its own whirl
/// frequency (fixed point, as for passive pads), saturation flags, and the port pressures and
/// flows for HDF5. Replaces the passive frequency rows that `tilting_row` made.
pub fn active_rows(
    model: &TiltingPadModel,
    sol: &TiltingPadSolution,
    plan: &GainAxes,
    freqs: &[f64],
    row: &mut PointRow,
) -> Result<(), GeometryError> {
    let bearing = model.bearing();
    let (Some(lub), Some(ph)) = (&bearing.active, &bearing.physical) else {
        return Ok(());
    };
    let w = sol.load();
    let scale = |m: [[f64; 2]; 2]| m.map(|r| r.map(|v| v / w));
    // Gain points, each with one gain per valve: the gain_p x gain_d grid applied to every
    // valve, or the named gain sets.
    let nv = lub.valves.len();
    let gains: Vec<Vec<Gains>> = if plan.gain_sets.is_empty() {
        plan.gain_p
            .iter()
            .flat_map(|&p| {
                plan.gain_d.iter().map(move |&d| {
                    vec![
                        Gains {
                            p_v_per_m: p,
                            d_v_s_per_m: d,
                        };
                        nv
                    ]
                })
            })
            .collect()
    } else {
        plan.gain_sets.iter().map(|g| g.per_valve.clone()).collect()
    };
    // The pressure-feedback gain enters the port equations: one set of frequency terms per
    // value (none listed: the config's own).
    let variants: Vec<_> = if plan.gain_pressure.is_empty() {
        vec![lub.clone()]
    } else {
        plan.gain_pressure
            .iter()
            .map(|&gc| lub.with_pressure_gain(gc))
            .collect()
    };
    let n = variants.len() * freqs.len() * gains.len();
    row.per_frequency = Vec::with_capacity(n);
    row.stability = Vec::with_capacity(n);
    row.saturated = Vec::with_capacity(n);
    let mut headline = None;
    for variant in &variants {
        let dynm = ActiveDynamics::new(sol, variant, ph)?;
        let terms: Vec<FrequencyTerms> = freqs
            .iter()
            .map(|&f| dynm.at_frequency(f))
            .collect::<Result<_, _>>()?;
        // Stability per gain point: the coefficients at w = wfr Omega, to a fixed point.
        let sync = dynm.at_frequency(1.0)?;
        if headline.is_none() {
            headline = Some(sync.clone());
        }
        let mut stab = Vec::with_capacity(gains.len());
        for g in &gains {
            let (r, _) = sync.coefficients_per_valve(g);
            let st = whirl_fixed_point(lund_stability(&scale(r.k), &scale(r.b)), &mut |f| {
                let (r, _) = dynm.at_frequency(f)?.coefficients_per_valve(g);
                Ok(lund_stability(&scale(r.k), &scale(r.b)))
            })?;
            stab.push(st);
        }
        // Row-major over (gain_pressure, gain_p, gain_d, freq_ratio), the frequency fastest.
        for (g, st) in gains.iter().zip(&stab) {
            for t in &terms {
                let (r, sat) = t.coefficients_per_valve(g);
                row.per_frequency.push((scale(r.k), scale(r.b)));
                row.stability.push(*st);
                row.saturated.push(sat);
            }
        }
    }
    let sync = headline.expect("at least one variant");
    // The headline (static row) coefficients: synchronous, gains zero (first pressure gain).
    let (r0, _) = sync.coefficients(Gains {
        p_v_per_m: 0.0,
        d_v_s_per_m: 0.0,
    });
    row.statics.k = scale(r0.k);
    row.statics.c = scale(r0.b);
    let units = bearing_geometry::active::Units::new(ph);
    let pl = sol.ports.as_ref().expect("active rows need ports");
    for (k, (p, q)) in pl.pressures.iter().zip(&pl.flows).enumerate() {
        let (valve, port) = (k / 2 + 1, if k % 2 == 0 { "A" } else { "B" });
        row.extras.push(Extra::new(
            format!("port_pressure_{}{}", valve, port.to_lowercase()),
            "Pa",
            format!("static pressure of port {port} of valve {valve} (gauge)"),
            p * units.pressure,
        ));
        row.extras.push(Extra::new(
            format!("port_flow_{}{}", valve, port.to_lowercase()),
            "1",
            format!(
                "static flow from port {port} of valve {valve} into the film through its orifices, Q / (R C N L) (negative: out of the film)"
            ),
            // Solver flow unit Omega R C L / 2 = pi R C N L.
            q * std::f64::consts::PI,
        ));
    }
    Ok(())
}
