//! One equilibrium point as the sweep hands it to a family ([`PointSpec`]) and as the
//! family hands it back ([`PointRow`]): the contract between the families, the actuation and
//! the table builder.

use bearing_geometry::stability::Stability;
use bearing_geometry::Dimensionless;

/// Stiffness `K = k C / W` and damping `B = b C Omega / W` (row i, column j; axes x, y).
pub type Coefficients = ([[f64; 2]; 2], [[f64; 2]; 2]);

/// A value a family adds to its points beyond the journal-bearing columns: name, unit,
/// description, value; written to HDF5, and to CSV where the family says so.
#[derive(Debug, Clone, PartialEq)]
pub struct Extra {
    pub name: String,
    pub unit: String,
    pub description: String,
    pub value: f64,
    /// The factor the value takes under the mirror y -> -y (a machine turning the other
    /// way): -1 for a value odd in y (a pad tilt, a cross term of y with x), else 1.
    pub mirror: f64,
    /// Whether the value is also a CSV column (after the coefficients); HDF5 only otherwise.
    pub csv: bool,
    /// Per table row of the point (row-major over the algebra axes, the frequency fastest)
    /// for a value that changes along them (a coefficient reduced per excitation frequency);
    /// empty: `value` for every row.
    pub per_row: Vec<f64>,
}

impl Extra {
    /// A value even under the mirror y -> -y.
    pub fn new(name: String, unit: &str, description: String, value: f64) -> Extra {
        Extra {
            name,
            unit: unit.to_string(),
            description,
            value,
            mirror: 1.0,
            csv: false,
            per_row: Vec::new(),
        }
    }

    /// A value per table row of the point (`values[a]` for row `a`); `value` holds the
    /// first row's.
    pub fn rows(name: String, unit: &str, description: String, values: Vec<f64>) -> Extra {
        let mut e = Extra::new(
            name,
            unit,
            description,
            values.first().copied().unwrap_or(f64::NAN),
        );
        e.per_row = values;
        e
    }

    /// The same value, also written as a CSV column.
    pub fn in_csv(mut self) -> Extra {
        self.csv = true;
        self
    }

    /// The same value with its factor under the mirror.
    pub fn odd_if(mut self, odd: bool) -> Extra {
        self.mirror = if odd { -1.0 } else { 1.0 };
        self
    }
}

/// One equilibrium point's values: the static row with the synchronous coefficients and
/// the stability measures, the coefficients of each of the point's table rows (empty: the
/// static row's, for every row), and values written to HDF5 only.
#[derive(Debug, Clone, PartialEq)]
pub struct PointRow {
    pub statics: Dimensionless,
    /// Per table row of the point (row-major over the algebra axes, the frequency fastest);
    /// empty: the static row's for every row.
    pub per_frequency: Vec<Coefficients>,
    /// Per table row: Lund's stability (empty: the static row's).
    pub stability: Vec<Stability>,
    /// Per table row: whether a valve saturated (empty: none).
    pub saturated: Vec<bool>,
    pub extras: Vec<Extra>,
}

/// A 2x2 matrix seen in the mirrored frame y -> -y: the cross terms change sign.
fn mirror_matrix(m: [[f64; 2]; 2]) -> [[f64; 2]; 2] {
    [[m[0][0], -m[0][1]], [-m[1][0], m[1][1]]]
}

impl PointRow {
    /// The row of the mirror image y -> -y: a bearing of mirrored geometry turning from y
    /// towards x, solved as its mirror image turning from x towards y. The attitude angle
    /// and the cross terms change sign; direct terms, loads, films, flows and Lund's
    /// stability do not; HDF5-only values take their own factor.
    pub fn mirrored(mut self) -> PointRow {
        let d = &mut self.statics;
        d.attitude_deg = -d.attitude_deg;
        d.k = mirror_matrix(d.k);
        d.c = mirror_matrix(d.c);
        for (k, c) in &mut self.per_frequency {
            *k = mirror_matrix(*k);
            *c = mirror_matrix(*c);
        }
        for e in &mut self.extras {
            e.value *= e.mirror;
            for v in &mut e.per_row {
                *v *= e.mirror;
            }
        }
        self
    }

    /// A point whose every row holds the static row's values.
    pub fn statics_only(statics: Dimensionless) -> PointRow {
        PointRow {
            statics,
            per_frequency: Vec::new(),
            stability: Vec::new(),
            saturated: Vec::new(),
            extras: Vec::new(),
        }
    }
}

/// What an equilibrium point prescribes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Target {
    /// Eccentricity ratio e / C, load along x.
    Eccentricity(f64),
    /// Sommerfeld number (equilibrium for the load along x).
    Sommerfeld(f64),
}

/// One equilibrium point as a family solves it.
#[derive(Debug, Clone, PartialEq)]
pub struct PointSpec {
    pub target: Target,
    /// Running speed (rad/s) where the table is physical (`[operating]`): the point's speed.
    pub speed_rad_s: Option<f64>,
    /// The point's load (N) in a table over speed x load: what a family with its own rows
    /// ([`crate::family::RowKind::Own`], no journal Sommerfeld number) solves for.
    pub load_n: Option<f64>,
    /// Index along the family's own equilibrium axes (row-major).
    pub family_index: usize,
    /// Frequency ratios (excitation / running speed) of the point's rows.
    pub frequency_ratio: Vec<f64>,
}
