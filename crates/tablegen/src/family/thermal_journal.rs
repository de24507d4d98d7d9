//! Thermal (THD) tables of fixed-geometry journal bearings (grooved, lobed, partial arc):
//! the journal family's bearing solved by [`ThermalJournal`] (docs/thermal.md), chosen by
//! the config when `[thermal]` is present. Tables are physical (speed x load). The
//! dimensionless groups take the lubricant's viscosity at the supply temperature as their
//! reference (`operating.viscosity-pa-s` is set to it); the coefficients are those with the
//! temperature field frozen at the equilibrium; friction and flows are those of the
//! variable-viscosity film. Columns beyond the journal's: `tmax_c`, `tpad_max_c`, `tout_c`,
//! `effective_viscosity_pa_s`, `flow_required_m3_per_s` (the friction power is the journal
//! column `friction_power_w`), and in HDF5 each land's temperatures and the solver's counts.

use super::journal::Journal;
use super::{Extra, Family, FilmDomains, PointRow, PointSolver, PointSpec, SolveContext};
use bearing_geometry::thermal::{
    JournalOperating, Lubricant, PicardOptions, ThermalJournal, ThermalJournalSolution,
    ThermalWalls,
};
use bearing_geometry::{GeometryError, GridSpec, Model};
use reynolds_core::Cavitation;

/// The thermal settings of a table (validated from `[thermal]` and `[lubricant]`).
#[derive(Debug, Clone)]
pub struct ThermalSettings {
    /// `"adiabatic"` or `"conducting"`.
    pub model: String,
    pub lubricant: Lubricant,
    /// How the lubricant was given (root attribute `lubricant`).
    pub lubricant_text: String,
    pub walls: ThermalWalls,
    pub supply_temperature_c: f64,
    pub carry_over: f64,
}

/// A fixed-geometry bearing with a thermal film.
#[derive(Debug, Clone)]
pub struct ThermalJournalFamily {
    pub journal: Journal,
    pub settings: ThermalSettings,
    pub radius_m: f64,
    pub clearance_m: f64,
    description: String,
}

impl ThermalJournalFamily {
    pub fn new(
        journal: Journal,
        settings: ThermalSettings,
        radius_m: f64,
        clearance_m: f64,
    ) -> ThermalJournalFamily {
        let description = format!(
            "{}; thermal film ({}, supply {} degC)",
            journal.description, settings.model, settings.supply_temperature_c
        );
        ThermalJournalFamily {
            journal,
            settings,
            radius_m,
            clearance_m,
            description,
        }
    }
}

fn walls_text(w: &ThermalWalls) -> String {
    let shaft = match (w.shaft_balanced, w.shaft_temperature_c) {
        (true, _) => "shaft at the uniform temperature of zero net heat".to_string(),
        (false, Some(t)) => format!("shaft at {t} degC"),
        (false, None) => "adiabatic shaft".into(),
    };
    let bush = match &w.bush {
        Some(b) => format!(
            "bush conducting through {} m of {} W/(m K) to {} degC ambient through {} W/(m^2 K)",
            b.thickness_m, b.conductivity_w_per_m_k, b.ambient_c, b.outer_htc_w_per_m2_k
        ),
        None => "adiabatic bush".into(),
    };
    format!("{shaft}; {bush}")
}

impl Family for ThermalJournalFamily {
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }

    fn description(&self) -> &str {
        &self.description
    }

    fn length_to_diameter(&self) -> f64 {
        self.journal.bearing.length_to_diameter
    }

    fn attributes(&self) -> Vec<(String, String)> {
        let s = &self.settings;
        vec![
            ("thermal_model".into(), s.model.clone()),
            ("lubricant".into(), s.lubricant_text.clone()),
            (
                "supply_temperature_c".into(),
                format!("{}", s.supply_temperature_c),
            ),
            ("carry_over".into(), format!("{}", s.carry_over)),
            ("thermal_walls".into(), walls_text(&s.walls)),
            (
                "thermal_convention".into(),
                "film-averaged energy equation per land (first-order upwind, docs/thermal.md); groove mixing of the supply with the carry-over of the previous land's trailing oil; the striated film of a cavitated region dissipates in proportion to its oil (the friction keeps the full-width shear; the difference is cavity_shear_w); the energy equation's cavitation set frozen if the Reynolds set still changes after 10 Picard iterations (checked: frozen_pressure); viscosity reference (the groups' mu) at the supply temperature; coefficients with the temperature field frozen at the equilibrium; friction and flows of the variable-viscosity film; full-width grids (no mid-plane symmetry)".into(),
            ),
        ]
    }

    fn film_domains(&self, n_speeds: usize) -> FilmDomains {
        self.journal.film_domains(n_speeds)
    }

    fn solver<'a>(
        &'a self,
        ctx: SolveContext<'a>,
    ) -> Result<Box<dyn PointSolver + 'a>, GeometryError> {
        // The energy equation is built for full-width grids.
        let grid = GridSpec {
            mid_plane_symmetry: false,
            ..*ctx.grid
        };
        let model = Model::new(&self.journal.bearing, &grid, Cavitation::SwiftStieber)?;
        Ok(Box::new(ThermalSolver {
            family: self,
            thermal: ThermalJournal::new(model)?,
            ctx,
        }))
    }
}

struct ThermalSolver<'a> {
    family: &'a ThermalJournalFamily,
    thermal: ThermalJournal,
    ctx: SolveContext<'a>,
}

impl PointSolver for ThermalSolver<'_> {
    fn solve(&self, point: &PointSpec) -> Result<(PointRow, usize), GeometryError> {
        let (Some(speed), Some(load)) = (point.speed_rad_s, point.load_n) else {
            return Err(GeometryError::Invalid(
                "a thermal point needs a speed and a load".into(),
            ));
        };
        let f = self.family;
        let s = &f.settings;
        let op = JournalOperating {
            radius_m: f.radius_m,
            clearance_m: f.clearance_m,
            speed_rad_s: speed,
            load_n: load,
            supply_temperature_c: s.supply_temperature_c,
            carry_over: s.carry_over,
        };
        let sol = self.thermal.solve(
            &s.lubricant,
            &op,
            &s.walls,
            &PicardOptions::default(),
            self.ctx.newton,
        )?;
        let mut row = PointRow::statics_only(sol.point.dimensionless());
        row.extras = extras(&sol);
        Ok((row, sol.reynolds_factorizations))
    }
}

/// The point's thermal values: CSV columns, then each land's (HDF5), then the counts.
fn extras(s: &ThermalJournalSolution) -> Vec<Extra> {
    let mut e = vec![
        Extra::new("tmax_c".into(), "degC", "largest film temperature".into(), s.tmax_c).in_csv(),
        Extra::new(
            "tpad_max_c".into(),
            "degC",
            "largest bush surface temperature (what thermocouples in the bush read; the film's where the bush is adiabatic)".into(),
            s.tpad_max_c,
        )
        .in_csv(),
        Extra::new(
            "tout_c".into(),
            "degC",
            "mixed temperature of the oil leaving the bearing (side flows and the trailing oil not carried over)".into(),
            s.tout_c,
        )
        .in_csv(),
        Extra::new(
            "effective_viscosity_pa_s".into(),
            "Pa s",
            "mean viscosity over the full-film nodes (area-weighted)".into(),
            s.effective_viscosity_pa_s,
        )
        .in_csv(),
        Extra::new(
            "flow_required_m3_per_s".into(),
            "m^3/s",
            "fresh oil the lands take from the grooves (their inflow less the carry-over)".into(),
            s.flow_required_m3_per_s,
        )
        .in_csv(),
    ];
    for (k, l) in s.lands.iter().enumerate() {
        let n = k + 1;
        let land = |name: &str, unit: &str, what: &str, v: f64| {
            Extra::new(format!("{name}_{n}"), unit, format!("{what}, land {n}"), v)
        };
        e.push(land("tmax_c", "degC", "largest film temperature", l.tmax_c));
        e.push(land(
            "tpad_max_c",
            "degC",
            "largest bush surface temperature",
            l.tpad_max_c,
        ));
        e.push(land(
            "tin_c",
            "degC",
            "inlet (mixed groove) temperature",
            l.inlet_temperature_c,
        ));
        e.push(land(
            "ttrailing_c",
            "degC",
            "mixed temperature of the oil leaving through the trailing edge",
            l.trailing_temperature_c,
        ));
        e.push(land(
            "supply_m3_per_s",
            "m^3/s",
            "fresh oil taken from the groove",
            l.supply_m3_per_s,
        ));
    }
    e.push(Extra::new(
        "dissipation_w".into(),
        "W",
        "viscous dissipation of the films (the energy equation's source; the striated film of a cavitated region shears in proportion to its oil)".into(),
        s.friction_power_w,
    ));
    e.push(Extra::new(
        "cavity_shear_w".into(),
        "W",
        "full-width Couette shear power of the cavitated regions not dissipated by the striated film: friction_power_w (full-width shear, the friction convention) = dissipation_w + cavity_shear_w to the discretization".into(),
        s.cavity_shear_w,
    ));
    e.push(Extra::new(
        "shaft_heat_w".into(),
        "W",
        "heat conducted from the films into the shaft".into(),
        s.shaft_heat_w,
    ));
    e.push(Extra::new(
        "bush_heat_w".into(),
        "W",
        "heat conducted from the films through the bush to ambient".into(),
        s.bush_heat_w,
    ));
    if let Some(t) = s.shaft_temperature_c {
        e.push(Extra::new(
            "shaft_temperature_c".into(),
            "degC",
            "shaft temperature (given, or balanced: zero net heat)".into(),
            t,
        ));
    }
    e.push(Extra::new(
        "picard_iterations".into(),
        "1",
        "Picard iterations of the temperature (each with its frozen-viscosity equilibrium)".into(),
        s.picard_iterations as f64,
    ));
    e.push(Extra::new(
        "picard_residual".into(),
        "1",
        "last Picard residual max|T_new - T| / max|T - T_supply| (below 1e-9)".into(),
        s.picard_residual,
    ));
    e.push(Extra::new(
        "frozen_nodes".into(),
        "1",
        "nodes the energy equation treats as cavitated (a frozen cavitation set, docs/thermal.md) while the Reynolds solve has them full film (0: none)".into(),
        s.frozen_nodes as f64,
    ));
    e.push(Extra::new(
        "frozen_pressure".into(),
        "1",
        "largest pressure at those nodes relative to the land's largest (below 1e-5, else the point fails)".into(),
        s.frozen_pressure,
    ));
    e
}
