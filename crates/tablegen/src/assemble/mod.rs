//! The table of a plan from the outcome of each equilibrium point, built from the
//! declarations of the plan's parts: the point axes (eccentricity, Sommerfeld, or speed x
//! load), the family's own equilibrium axes and attributes ([`crate::family::Family`]), the
//! actuation's gain axes ([`crate::actuation`]) and the frequency axis; then the
//! dimensionless columns ([`columns`]) and, for a physical bearing, the dimensional ones
//! ([`dimensional`]).

pub mod columns;
pub mod dimensional;
pub mod finite;

use crate::config::{FrequencyAxis, Plan, PointAxis};
use crate::family::{Coefficients, PointRow, RowKind};

use crate::table::{Axis, Quantity, Table, SATURATED};
use bearing_geometry::Dimensionless;
use columns::{COEFF_COLUMNS, STATIC_COLUMNS};
use dimensional::Scales;
use reynolds_core::Cavitation;

/// The frame of every table (stored as a root attribute).
pub const FRAME: &str = "x along the static load (downward), y horizontal, journal rotating from x towards y; angles from x in the direction of rotation (Lund, Someya). kxy is the force along x per unit displacement along y.";

/// Definitions of the dimensionless groups (stored as a root attribute).
pub const DEFINITIONS: &str = "S = mu N L D (R/C)^2 / W (N rev/s); eccentricity = e/C; K = k C / W; B = b C Omega / W (Omega running speed, rad/s); freq_ratio = excitation / running speed; hmin = h_min / C; pmax = p_max L D / W; friction = (R/C) f; flow_in = Q / (R C N L); flow_side = Qs / Q; C is the bearing (assembled) clearance.";

/// Friction model (stored as a root attribute).
pub const FRICTION_MODEL: &str = "journal-surface shear mu U / h + (h / 2R) dp/dx; the Couette part counted over the whole film including the cavitated zone (full film of shear), the pressure part where the film is full";

/// Root attribute: how many leading axes of the table span its equilibrium points (the
/// other axes are evaluated from each point's solution by small algebra). A flat row index
/// `r` belongs to equilibrium point `r / (product of the lengths of the other axes)`.
pub const EQUILIBRIUM_AXES_ATTRIBUTE: &str = "equilibrium_axes";

/// Root attributes naming the physical bearing a table holds for (with `[operating]`).
pub const PHYSICAL_ATTRIBUTES: [&str; 4] =
    ["diameter_m", "length_m", "clearance_m", "viscosity_pa_s"];

fn axis(name: &str, unit: &str, description: &str, values: &[f64]) -> Axis {
    Axis {
        name: name.into(),
        unit: unit.into(),
        description: description.into(),
        values: values.to_vec(),
    }
}

/// The point axes of a plan.
fn point_axes(plan: &Plan) -> Vec<Axis> {
    match &plan.points {
        PointAxis::Eccentricity(v) => vec![axis(
            "eccentricity",
            "1",
            "eccentricity ratio e / C (prescribed; load along x)",
            v,
        )],
        PointAxis::Sommerfeld(v) => vec![axis(
            "sommerfeld",
            "1",
            "Sommerfeld number S = mu N L D (R/C)^2 / W (prescribed; load along x)",
            v,
        )],
        PointAxis::SpeedLoad { speed_rpm, load_n } => vec![
            axis("speed_rpm", "rpm", "running speed", speed_rpm),
            axis("load_n", "N", "static load W (along x)", load_n),
        ],
    }
}

fn frequency_axis(plan: &Plan) -> Axis {
    match &plan.frequency {
        FrequencyAxis::Ratio(v) => {
            axis("freq_ratio", "1", "excitation frequency / running speed", v)
        }
        FrequencyAxis::Hertz(v) => axis("frequency_hz", "Hz", "excitation frequency", v),
    }
}

/// Per-row values of a plan's outcome: `nf` rows per equilibrium point.
struct Rows<'a> {
    rows: &'a [Result<PointRow, String>],
    nf: usize,
}

impl Rows<'_> {
    /// A static value, repeated over the rows of its point (NaN for a failed point).
    fn per_point(&self, get: &dyn Fn(usize, &PointRow) -> f64) -> Vec<f64> {
        let mut v = Vec::with_capacity(self.rows.len() * self.nf);
        for (i, r) in self.rows.iter().enumerate() {
            let x = r.as_ref().map(|row| get(i, row)).unwrap_or(f64::NAN);
            v.extend(std::iter::repeat_n(x, self.nf));
        }
        v
    }

    /// A value per row: `get(point, row index in the point, row)`.
    fn per_row(&self, get: &dyn Fn(usize, usize, &PointRow) -> f64) -> Vec<f64> {
        let mut v = Vec::with_capacity(self.rows.len() * self.nf);
        for (i, r) in self.rows.iter().enumerate() {
            for a in 0..self.nf {
                v.push(r.as_ref().map(|row| get(i, a, row)).unwrap_or(f64::NAN));
            }
        }
        v
    }

    /// The coefficients of row `a` of a point (the static row's where the point has no
    /// per-row values).
    fn coefficients(&self, a: usize, row: &PointRow) -> Coefficients {
        if row.per_frequency.len() == self.nf {
            row.per_frequency[a]
        } else {
            (row.statics.k, row.statics.c)
        }
    }

    /// The dimensionless row of row `a` of a point, with its stability.
    fn with_stability(&self, a: usize, row: &PointRow) -> Dimensionless {
        let mut d = row.statics;
        if row.stability.len() == self.nf {
            d.stability = row.stability[a];
        }
        d
    }

    fn status(&self) -> Vec<String> {
        let mut status = Vec::with_capacity(self.rows.len() * self.nf);
        for r in self.rows {
            match r {
                Ok(row) if row.saturated.len() == self.nf => status.extend(
                    row.saturated
                        .iter()
                        .map(|&sat| if sat { SATURATED } else { "ok" }.to_string()),
                ),
                Ok(_) => status.extend(std::iter::repeat_n("ok".to_string(), self.nf)),
                Err(e) => status.extend(std::iter::repeat_n(e.clone(), self.nf)),
            }
        }
        status
    }
}

fn quantity(name: &str, unit: &str, description: &str, values: Vec<f64>) -> Quantity {
    Quantity {
        name: name.into(),
        unit: unit.into(),
        description: description.into(),
        values,
    }
}

/// The dimensionless quantities: the point quantities that are not axes, the static
/// columns, the coefficients and the stability measures.
fn dimensionless(plan: &Plan, r: &Rows) -> Vec<Quantity> {
    let mut q = Vec::new();
    let som = "Sommerfeld number S = mu N L D (R/C)^2 / W";
    let ecc = "eccentricity ratio e / C at equilibrium";
    if !matches!(plan.points, PointAxis::Sommerfeld(_)) {
        let d = if matches!(plan.points, PointAxis::SpeedLoad { .. }) {
            "Sommerfeld number S = mu N L D (R/C)^2 / W of the point's speed and load"
        } else {
            som
        };
        q.push(quantity(
            "sommerfeld",
            "1",
            d,
            r.per_point(&|_, p| p.statics.sommerfeld),
        ));
    }
    if !matches!(plan.points, PointAxis::Eccentricity(_)) {
        q.push(quantity(
            "eccentricity",
            "1",
            ecc,
            r.per_point(&|_, p| p.statics.eccentricity),
        ));
    }
    for c in STATIC_COLUMNS {
        let unit = if c.name == "attitude_deg" { "deg" } else { "1" };
        q.push(quantity(
            c.name,
            unit,
            c.description,
            r.per_point(&|_, p| (c.get)(&p.statics)),
        ));
    }
    for c in COEFF_COLUMNS {
        let values = match c.name.as_bytes() {
            [k, a, b] if *k == b'k' || *k == b'c' => {
                let (i, j, damping) =
                    (usize::from(*a == b'y'), usize::from(*b == b'y'), *k == b'c');
                r.per_row(&|_, row_in_point, p| {
                    let kc = r.coefficients(row_in_point, p);
                    if damping {
                        kc.1[i][j]
                    } else {
                        kc.0[i][j]
                    }
                })
            }
            // Stability columns: per point, or per row where the gains change them.
            _ => r.per_row(&|_, a, p| (c.get)(&r.with_stability(a, p))),
        };
        q.push(quantity(c.name, "1", c.description, values));
    }
    q
}

/// The frequency ratio of every row of a table over frequencies in hertz (the frequency is
/// the fastest axis, so row `a` of a point has frequency `a % nfreq`).
fn frequency_ratios(plan: &Plan, r: &Rows) -> Option<Quantity> {
    let FrequencyAxis::Hertz(_) = plan.frequency else {
        return None;
    };
    let nfreq = plan.frequency.len();
    let ratios: Vec<Vec<f64>> = (0..r.rows.len())
        .map(|i| plan.point(i).frequency_ratio)
        .collect();
    // NaN, as every value, for the rows of a failed point or of one outside the shard.
    let values = r.per_row(&|i, a, _| ratios[i][a % nfreq]);
    Some(quantity(
        "freq_ratio",
        "1",
        "excitation frequency / running speed",
        values,
    ))
}

/// The dimensional quantities of a physical table (`[operating]` with a speed); none
/// otherwise.
fn dimensional_quantities(plan: &Plan, r: &Rows) -> Vec<Quantity> {
    let Some(op) = plan.operating.as_ref() else {
        return Vec::new();
    };
    let speeds: Vec<Option<f64>> = (0..r.rows.len())
        .map(|i| {
            plan.point(i)
                .speed_rad_s
                .map(|w| w * 30.0 / std::f64::consts::PI)
        })
        .collect();
    if speeds.iter().any(Option::is_none) || speeds.is_empty() {
        return Vec::new();
    }
    let scales = |i: usize, p: &PointRow| {
        Scales::new(op, speeds[i].unwrap_or(f64::NAN), p.statics.sommerfeld)
    };
    let mut q = Vec::new();
    if !matches!(plan.points, PointAxis::SpeedLoad { .. }) {
        q.push(quantity(
            "load_n",
            "N",
            "static load W of the point (along x)",
            r.per_point(&|i, p| scales(i, p).load_n),
        ));
    }
    for c in dimensional::STATIC {
        q.push(quantity(
            c.name,
            c.unit,
            c.description,
            r.per_point(&|i, p| (c.get)(&p.statics, &scales(i, p))),
        ));
    }
    for &(name, description, i, j, damping) in dimensional::COEFFICIENTS {
        let unit = if damping { "N s/m" } else { "N/m" };
        let values = r.per_row(&|pt, a, p| {
            dimensional::coefficient(&r.coefficients(a, p), &scales(pt, p), i, j, damping)
        });
        q.push(quantity(name, unit, description, values));
    }
    q
}

/// HDF5-only values: names from the first computed point, less `taken` (names that are
/// columns of their own, see [`family_values`]).
fn extras(r: &Rows, taken: &[String]) -> Vec<Quantity> {
    match r.rows.iter().find_map(|x| x.as_ref().ok()) {
        Some(first) => extras_named(r, first)
            .into_iter()
            .filter(|q| !taken.contains(&q.name))
            .collect(),
        None => Vec::new(),
    }
}

/// A point's extra named `name`: its `k`-th where the points' lists agree, else by name
/// (a family whose points carry different extras: rows at rest beside running ones).
fn extra_of<'a>(p: &'a PointRow, k: usize, name: &str) -> Option<&'a crate::family::Extra> {
    match p.extras.get(k) {
        Some(e) if e.name == name => Some(e),
        _ => p.extras.iter().find(|e| e.name == name),
    }
}

/// The value of a point's extra in row `a` of the point.
fn extra_value(e: &crate::family::Extra, a: usize) -> f64 {
    if e.per_row.is_empty() {
        e.value
    } else {
        e.per_row.get(a).copied().unwrap_or(f64::NAN)
    }
}

/// Extras that give a column of the table its values where a point has them (the physical
/// values of a multirecess row at rest in a table over a speed axis through 0, whose
/// dimensional columns are otherwise the groups' inverses): each point's extra of a
/// quantity's name replaces that quantity's values in its rows, and an extra named as an
/// axis holds the axis's value (the load of a speed x load point). Returns the names
/// taken, which are then no extras of their own.
fn family_values(r: &Rows, axes: &[Axis], quantities: &mut [Quantity]) -> Vec<String> {
    let mut taken: Vec<String> = Vec::new();
    for p in r.rows.iter().filter_map(|x| x.as_ref().ok()) {
        for e in &p.extras {
            let named = |n: &str| n == e.name;
            let column =
                axes.iter().any(|a| named(&a.name)) || quantities.iter().any(|q| named(&q.name));
            if column && !taken.contains(&e.name) {
                taken.push(e.name.clone());
            }
        }
    }
    for q in quantities.iter_mut().filter(|q| taken.contains(&q.name)) {
        for (i, row) in r.rows.iter().enumerate() {
            let Ok(p) = row else { continue };
            if let Some(e) = p.extras.iter().find(|e| e.name == q.name) {
                for a in 0..r.nf {
                    q.values[i * r.nf + a] = extra_value(e, a);
                }
            }
        }
    }
    taken
}

/// HDF5-only values, named from `first`.
fn extras_named(r: &Rows, first: &PointRow) -> Vec<Quantity> {
    first
        .extras
        .iter()
        .enumerate()
        .map(|(k, e)| Quantity {
            name: e.name.clone(),
            unit: e.unit.clone(),
            description: e.description.clone(),
            values: if e.per_row.is_empty() {
                r.per_point(&|_, p| extra_of(p, k, &e.name).map_or(f64::NAN, |e| e.value))
            } else {
                r.per_row(&|_, a, p| {
                    extra_of(p, k, &e.name).map_or(f64::NAN, |e| extra_value(e, a))
                })
            },
        })
        .collect()
}

/// The CSV columns: the point axes and quantities, the static columns, the family's and
/// the gain axes, the frequency, the coefficients and stability, then the dimensional
/// columns.
fn csv_columns(axes: &[Axis], quantities: &[Quantity], n_point_axes: usize) -> Vec<String> {
    let is_axis = |n: &str| axes.iter().any(|a| a.name == n);
    let has = |n: &str| is_axis(n) || quantities.iter().any(|q| q.name == n);
    // A table over speed and load starts with them; every table then has S and e/C.
    let mut names: Vec<&str> = ["speed_rpm", "load_n"]
        .into_iter()
        .filter(|n| is_axis(n))
        .collect();
    names.extend(["sommerfeld", "eccentricity"]);
    names.extend(STATIC_COLUMNS.iter().map(|c| c.name));
    // DESIGN.md: the axes a bearing type adds stand between the static columns and the
    // frequency (the rows still run over the axes in the HDF5 order).
    names.extend(
        axes[n_point_axes..axes.len() - 1]
            .iter()
            .map(|a| a.name.as_str()),
    );
    names.extend(["frequency_hz", "freq_ratio"]);
    names.extend(COEFF_COLUMNS.iter().map(|c| c.name));
    names.push("load_n");
    names.extend(dimensional::STATIC.iter().map(|c| c.name));
    names.extend(dimensional::COEFFICIENTS.iter().map(|c| c.0));
    let mut columns: Vec<String> = Vec::new();
    for n in names {
        if has(n) && !columns.iter().any(|c| c == n) {
            columns.push(n.to_string());
        }
    }
    columns
}

fn attributes(plan: &Plan, n_equilibrium_axes: usize) -> Vec<(String, String)> {
    let mut a = attributes_common(plan, n_equilibrium_axes);
    if let Some(op) = &plan.operating {
        if let (true, Some(n)) = (plan.family.speed_bound(), op.speed_rpm) {
            a.push((crate::actuation::SPEED_ATTRIBUTE.into(), format!("{n}")));
        }
        let values = [
            op.diameter_m,
            op.length_m,
            op.clearance_m,
            op.viscosity_pa_s,
        ];
        for (name, v) in PHYSICAL_ATTRIBUTES.iter().zip(values) {
            a.push((name.to_string(), format!("{v}")));
        }
    }
    a.extend(plan.family.attributes());
    a
}

/// The root attributes of every journal table before the physical bearing's and the
/// family's.
fn attributes_common(plan: &Plan, n_equilibrium_axes: usize) -> Vec<(String, String)> {
    let cavitation = match plan.cavitation {
        Cavitation::Gumbel => "gumbel (half-Sommerfeld)",
        Cavitation::SwiftStieber => "reynolds (Swift-Stieber)",
    };
    vec![
        ("config".into(), plan.config_text.clone()),
        (
            EQUILIBRIUM_AXES_ATTRIBUTE.into(),
            n_equilibrium_axes.to_string(),
        ),
        (
            "tool_version".into(),
            format!("bearing-tables {}", env!("CARGO_PKG_VERSION")),
        ),
        ("frame".into(), FRAME.into()),
        ("definitions".into(), DEFINITIONS.into()),
        ("bearing_type".into(), plan.family.description().into()),
        (
            "equilibrium_unknowns".into(),
            plan.family.unknowns().join(","),
        ),
        (
            "length_to_diameter".into(),
            format!("{}", plan.length_to_diameter()),
        ),
        ("cavitation".into(), plan.cavitation_attribute(cavitation)),
        ("friction_model".into(), FRICTION_MODEL.into()),
        (
            "grid".into(),
            format!(
                "{} x {} nodes per land (circumferential x axial)",
                plan.grid.circumferential, plan.grid.axial
            ),
        ),
    ]
}

/// The CSV columns of a family with its own rows: the axes (the frequency ratio beside a
/// frequency in hertz), then the family's CSV values.
fn own_csv_columns(
    axes: &[Axis],
    quantities: &[Quantity],
    first: Option<&PointRow>,
) -> Vec<String> {
    let mut columns: Vec<String> = axes.iter().map(|a| a.name.clone()).collect();
    if quantities.iter().any(|q| q.name == "freq_ratio") {
        columns.push("freq_ratio".into());
    }
    if let Some(first) = first {
        columns.extend(
            first
                .extras
                .iter()
                .filter(|e| e.csv)
                .map(|e| e.name.clone()),
        );
    }
    columns
}

/// The root attributes of a table of a family with its own rows: no journal frame,
/// groups or physical bearing (the family states its own).
fn own_attributes(plan: &Plan, n_equilibrium_axes: usize) -> Vec<(String, String)> {
    let keep = [
        "config",
        EQUILIBRIUM_AXES_ATTRIBUTE,
        "tool_version",
        "bearing_type",
        "equilibrium_unknowns",
        "cavitation",
    ];
    let mut a: Vec<(String, String)> = attributes_common(plan, n_equilibrium_axes)
        .into_iter()
        .filter(|(k, _)| keep.contains(&k.as_str()))
        .collect();
    a.push((
        "grid".into(),
        format!(
            "{} x {} nodes per pad (circumferential x radial)",
            plan.grid.circumferential, plan.grid.axial
        ),
    ));
    if let Some(op) = &plan.operating {
        a.push(("viscosity_pa_s".into(), format!("{}", op.viscosity_pa_s)));
    }
    a.extend(plan.family.attributes());
    a
}

/// The table of a family with its own rows ([`RowKind::Own`]).
fn build_own_table(plan: &Plan, rows: &[Result<PointRow, String>]) -> Table {
    let mut axes = point_axes(plan);
    for a in axes.iter_mut().filter(|a| a.name == "load_n") {
        a.description = "static load W carried by the bearing".into();
    }
    axes.extend(plan.family.equilibrium_axes());
    let n_equilibrium_axes = axes.len();
    axes.extend(crate::actuation::gain_axes(&plan.gains));
    axes.push(frequency_axis(plan));
    let r = Rows {
        rows,
        nf: plan.n_algebra_points(),
    };
    let mut quantities: Vec<Quantity> = frequency_ratios(plan, &r).into_iter().collect();
    // Names from the first computed point, or the family's template where none was (every
    // point failed, or a shard without points): the columns are the same either way.
    let template = plan.family.row_template();
    let first = rows
        .iter()
        .find_map(|x| x.as_ref().ok())
        .or(template.as_ref());
    if let Some(first) = first {
        quantities.extend(extras_named(&r, first));
    }
    let csv_columns = own_csv_columns(&axes, &quantities, first);
    let mut table = Table {
        name: plan.name.clone(),
        axes,
        quantities,
        status: r.status(),
        csv_columns,
        attributes: own_attributes(plan, n_equilibrium_axes),
    };
    finite::fail_non_finite(&mut table);
    table
}

/// The table of a plan from the outcome of each equilibrium point (row-major over the
/// plan's equilibrium axes; a point's error message becomes the `status` of its rows).
pub fn build_table(plan: &Plan, rows: &[Result<PointRow, String>]) -> Table {
    if plan.family.row_kind() == RowKind::Own {
        return build_own_table(plan, rows);
    }
    let mut axes = point_axes(plan);
    let n_point_axes = axes.len();
    axes.extend(plan.family.equilibrium_axes());
    let n_equilibrium_axes = axes.len();
    axes.extend(crate::actuation::gain_axes(&plan.gains));
    axes.push(frequency_axis(plan));
    let r = Rows {
        rows,
        nf: plan.n_algebra_points(),
    };
    let mut quantities = dimensionless(plan, &r);
    quantities.extend(frequency_ratios(plan, &r));
    quantities.extend(dimensional_quantities(plan, &r));
    let taken = family_values(&r, &axes, &mut quantities);
    // Last: the HDF5-only values, named from the first computed point (a shard that
    // computed none has none; merge fills them in).
    quantities.extend(extras(&r, &taken));
    let mut csv_columns = csv_columns(&axes, &quantities, n_point_axes);
    // The family's own CSV columns (names from the first computed point), last.
    if let Some(first) = rows.iter().find_map(|x| x.as_ref().ok()) {
        csv_columns.extend(
            first
                .extras
                .iter()
                .filter(|e| e.csv)
                .map(|e| e.name.clone()),
        );
    }
    let mut table = Table {
        name: plan.name.clone(),
        axes,
        quantities,
        status: r.status(),
        csv_columns,
        attributes: attributes(plan, n_equilibrium_axes),
    };
    finite::fail_non_finite(&mut table);
    table
}
