//! `[lubricant]`: the oil of a thermal table (read with `[thermal]` only). Either a built-in
//! ISO VG grade (`grade = "VG32" | "VG46" | "VG68"`: 40 degC viscosity the grade, 100 degC a
//! typical VI ~100 mineral oil's, docs/thermal.md) or two kinematic viscosities
//! (`viscosity-points = [[T_degC, nu_cSt], [T_degC, nu_cSt]]`, the Walther law through
//! them); `density-kg-m3`, `specific-heat-j-per-kg-k` and `conductivity-w-per-m-k`
//! (defaults with a grade: its typical density, 2000 J/(kg K), 0.13 W/(m K); required
//! with viscosity points).

use super::{rule, ConfigError};
use crate::number::num;
use bearing_geometry::thermal::{IsoGrade, Lubricant};
use serde::Deserialize;

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub struct RawLubricant {
    pub grade: Option<String>,
    pub viscosity_points: Option<Vec<[f64; 2]>>,
    pub density_kg_m3: Option<f64>,
    pub specific_heat_j_per_kg_k: Option<f64>,
    pub conductivity_w_per_m_k: Option<f64>,
}

/// The grades `grade` takes.
pub const GRADES: &[(&str, IsoGrade)] = &[
    ("VG32", IsoGrade::Vg32),
    ("VG46", IsoGrade::Vg46),
    ("VG68", IsoGrade::Vg68),
];

fn positive(key: &str, v: Option<f64>) -> Result<Option<f64>, ConfigError> {
    match v {
        Some(x) if !(x > 0.0) || !x.is_finite() => Err(rule(
            &format!("lubricant.{key}"),
            format!("must be positive and finite, got {}", num(x)),
        )),
        _ => Ok(v),
    }
}

/// The validated lubricant.
pub fn read(l: &RawLubricant) -> Result<Lubricant, ConfigError> {
    let rho = positive("density-kg-m3", l.density_kg_m3)?;
    let cp = positive("specific-heat-j-per-kg-k", l.specific_heat_j_per_kg_k)?;
    let k = positive("conductivity-w-per-m-k", l.conductivity_w_per_m_k)?;
    match (&l.grade, &l.viscosity_points) {
        (Some(_), Some(_)) => Err(rule(
            "lubricant.viscosity-points",
            "give either lubricant.grade or lubricant.viscosity-points, not both",
        )),
        (None, None) => Err(rule(
            "lubricant",
            "needs grade = \"VG32\" | \"VG46\" | \"VG68\" or viscosity-points = [[T_degC, nu_cSt], [T_degC, nu_cSt]]",
        )),
        (Some(g), None) => {
            let Some((_, grade)) = GRADES.iter().find(|(n, _)| n == g) else {
                return Err(rule(
                    "lubricant.grade",
                    format!("must be \"VG32\", \"VG46\" or \"VG68\", got \"{g}\""),
                ));
            };
            let base = Lubricant::iso_vg(*grade);
            let (n40, n100, rho0) = grade.typical();
            Lubricant::walther(
                [(40.0, n40), (100.0, n100)],
                rho.unwrap_or(rho0),
                cp.unwrap_or(base.specific_heat_j_per_kg_k),
                k.unwrap_or(base.conductivity_w_per_m_k),
            )
            .map_err(|e| rule("lubricant", e.to_string()))
        }
        (None, Some(p)) => {
            let need = |key: &str, v: Option<f64>| {
                v.ok_or_else(|| {
                    rule(
                        &format!("lubricant.{key}"),
                        "is required with lubricant.viscosity-points",
                    )
                })
            };
            let (rho, cp, k) = (
                need("density-kg-m3", rho)?,
                need("specific-heat-j-per-kg-k", cp)?,
                need("conductivity-w-per-m-k", k)?,
            );
            let [a, b] = p.as_slice() else {
                return Err(rule(
                    "lubricant.viscosity-points",
                    format!("needs exactly two [T_degC, nu_cSt] points, got {}", p.len()),
                ));
            };
            Lubricant::walther([(a[0], a[1]), (b[0], b[1])], rho, cp, k)
                .map_err(|e| rule("lubricant.viscosity-points", e.to_string()))
        }
    }
}
