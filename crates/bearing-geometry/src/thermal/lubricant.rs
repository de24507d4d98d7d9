//! Lubricant properties: density, specific heat, conductivity (constant) and viscosity
//! against temperature.
//!
//! Two viscosity laws:
//!
//! - exponential: `mu = mu_ref exp(-beta (T - T_ref))` (dynamic viscosity);
//! - Walther (ASTM D341): `log10 log10(nu + 0.7) = A - B log10(T_K)` with `nu` the
//!   kinematic viscosity in cSt (mm^2/s) and `T_K` the absolute temperature, fitted through
//!   two points; `mu = rho nu` with the (constant) density.
//!
//! Built-in ISO VG grades ([`IsoGrade`]): the grade fixes the kinematic viscosity at 40 degC
//! (32, 46, 68 cSt, the grade's midpoint); the 100 degC values are typical of VI ~100
//! mineral oils (5.4, 6.8, 8.7 cSt), not values the ISO 3448 standard mandates. Density
//! (860, 865, 870 kg/m^3), specific heat (2000 J/(kg K)) and conductivity (0.13 W/(m K)) are
//! likewise typical mineral-oil values, stated here as defaults to be overridden by a
//! data sheet.

use crate::error::GeometryError;

/// Absolute zero in degC.
const KELVIN: f64 = 273.15;

/// Viscosity against temperature.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ViscosityLaw {
    /// `mu = mu_ref exp(-beta (T - T_ref))`.
    Exponential {
        mu_ref_pa_s: f64,
        t_ref_c: f64,
        beta_per_k: f64,
    },
    /// `log10 log10(nu_cst + 0.7) = a - b log10(T_K)`.
    Walther { a: f64, b: f64 },
}

/// ISO VG grades with built-in typical properties.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IsoGrade {
    Vg32,
    Vg46,
    Vg68,
}

impl IsoGrade {
    /// `(nu at 40 degC, nu at 100 degC)` in cSt (40 degC: the grade; 100 degC: typical,
    /// VI ~100 mineral oil) and the typical density in kg/m^3.
    pub fn typical(self) -> (f64, f64, f64) {
        match self {
            IsoGrade::Vg32 => (32.0, 5.4, 860.0),
            IsoGrade::Vg46 => (46.0, 6.8, 865.0),
            IsoGrade::Vg68 => (68.0, 8.7, 870.0),
        }
    }
}

/// A lubricant (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lubricant {
    pub viscosity: ViscosityLaw,
    pub density_kg_m3: f64,
    pub specific_heat_j_per_kg_k: f64,
    pub conductivity_w_per_m_k: f64,
}

fn positive(x: f64, what: &str) -> Result<(), GeometryError> {
    if !(x > 0.0) || !x.is_finite() {
        return Err(GeometryError::Invalid(format!(
            "{what} must be positive and finite, got {x}"
        )));
    }
    Ok(())
}

impl Lubricant {
    /// Walther law through two kinematic viscosities `(T degC, nu cSt)`, with the other
    /// properties given. The points must have distinct temperatures and the viscosity must
    /// fall as the temperature rises.
    pub fn walther(
        points: [(f64, f64); 2],
        density_kg_m3: f64,
        specific_heat_j_per_kg_k: f64,
        conductivity_w_per_m_k: f64,
    ) -> Result<Lubricant, GeometryError> {
        let [(t1, n1), (t2, n2)] = points;
        for (t, n) in [(t1, n1), (t2, n2)] {
            positive(n, "kinematic viscosity (cSt)")?;
            positive(t + KELVIN, "absolute temperature")?;
            if n + 0.7 <= 1.0 {
                return Err(GeometryError::Invalid(format!(
                    "Walther law needs nu > 0.3 cSt, got {n} at {t} degC"
                )));
            }
        }
        if !((t2 - t1).abs() > 0.0) || (n2 - n1) * (t2 - t1) >= 0.0 {
            return Err(GeometryError::Invalid(format!(
                "viscosity points must have distinct temperatures and fall with temperature: ({t1} C, {n1} cSt), ({t2} C, {n2} cSt)"
            )));
        }
        let w = |n: f64| (n + 0.7).log10().log10();
        let (l1, l2) = ((t1 + KELVIN).log10(), (t2 + KELVIN).log10());
        let b = (w(n1) - w(n2)) / (l2 - l1);
        let a = w(n1) + b * l1;
        Self::checked(
            ViscosityLaw::Walther { a, b },
            density_kg_m3,
            specific_heat_j_per_kg_k,
            conductivity_w_per_m_k,
        )
    }

    /// Exponential law `mu = mu_ref exp(-beta (T - T_ref))` (`beta >= 0`; `beta = 0` is an
    /// isoviscous lubricant with thermal properties).
    pub fn exponential(
        mu_ref_pa_s: f64,
        t_ref_c: f64,
        beta_per_k: f64,
        density_kg_m3: f64,
        specific_heat_j_per_kg_k: f64,
        conductivity_w_per_m_k: f64,
    ) -> Result<Lubricant, GeometryError> {
        positive(mu_ref_pa_s, "reference viscosity")?;
        if !(beta_per_k >= 0.0) || !beta_per_k.is_finite() || !t_ref_c.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "exponential law needs beta >= 0 and a finite reference temperature, got beta {beta_per_k}, T_ref {t_ref_c}"
            )));
        }
        Self::checked(
            ViscosityLaw::Exponential {
                mu_ref_pa_s,
                t_ref_c,
                beta_per_k,
            },
            density_kg_m3,
            specific_heat_j_per_kg_k,
            conductivity_w_per_m_k,
        )
    }

    /// A built-in ISO VG grade (typical values, see the module docs).
    pub fn iso_vg(grade: IsoGrade) -> Lubricant {
        let (n40, n100, rho) = grade.typical();
        Self::walther([(40.0, n40), (100.0, n100)], rho, 2000.0, 0.13)
            .expect("built-in grades are valid")
    }

    fn checked(
        viscosity: ViscosityLaw,
        density_kg_m3: f64,
        specific_heat_j_per_kg_k: f64,
        conductivity_w_per_m_k: f64,
    ) -> Result<Lubricant, GeometryError> {
        positive(density_kg_m3, "density")?;
        positive(specific_heat_j_per_kg_k, "specific heat")?;
        positive(conductivity_w_per_m_k, "thermal conductivity")?;
        Ok(Lubricant {
            viscosity,
            density_kg_m3,
            specific_heat_j_per_kg_k,
            conductivity_w_per_m_k,
        })
    }

    /// Dynamic viscosity (Pa s) at `t_c` degC.
    pub fn viscosity_pa_s(&self, t_c: f64) -> f64 {
        match self.viscosity {
            ViscosityLaw::Exponential {
                mu_ref_pa_s,
                t_ref_c,
                beta_per_k,
            } => mu_ref_pa_s * (-beta_per_k * (t_c - t_ref_c)).exp(),
            ViscosityLaw::Walther { .. } => self.density_kg_m3 * self.kinematic_cst(t_c) * 1e-6,
        }
    }

    /// Kinematic viscosity (cSt) at `t_c` degC.
    pub fn kinematic_cst(&self, t_c: f64) -> f64 {
        match self.viscosity {
            ViscosityLaw::Exponential { .. } => self.viscosity_pa_s(t_c) / self.density_kg_m3 * 1e6,
            ViscosityLaw::Walther { a, b } => {
                10f64.powf(10f64.powf(a - b * (t_c + KELVIN).log10())) - 0.7
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn walther_passes_through_its_points_and_falls_with_temperature() {
        for g in [IsoGrade::Vg32, IsoGrade::Vg46, IsoGrade::Vg68] {
            let (n40, n100, rho) = g.typical();
            let l = Lubricant::iso_vg(g);
            assert!((l.kinematic_cst(40.0) - n40).abs() < 1e-10 * n40, "{g:?}");
            assert!(
                (l.kinematic_cst(100.0) - n100).abs() < 1e-10 * n100,
                "{g:?}"
            );
            assert!((l.viscosity_pa_s(40.0) - rho * n40 * 1e-6).abs() < 1e-12);
            let mut prev = f64::INFINITY;
            for k in 0..=140 {
                let mu = l.viscosity_pa_s(k as f64);
                assert!(mu < prev && mu > 0.0, "{g:?} not falling at {k} C");
                prev = mu;
            }
        }
        // Grades are ordered at every temperature.
        let (a, b) = (
            Lubricant::iso_vg(IsoGrade::Vg32),
            Lubricant::iso_vg(IsoGrade::Vg68),
        );
        assert!(a.viscosity_pa_s(70.0) < b.viscosity_pa_s(70.0));
    }

    #[test]
    fn walther_of_any_oil_and_bad_points() {
        let l = Lubricant::walther([(50.0, 20.0), (120.0, 4.0)], 850.0, 1900.0, 0.12).unwrap();
        assert!((l.kinematic_cst(50.0) - 20.0).abs() < 1e-10);
        assert!((l.kinematic_cst(120.0) - 4.0).abs() < 1e-10);
        assert!(Lubricant::walther([(40.0, 5.0), (100.0, 30.0)], 850.0, 1900.0, 0.12).is_err());
        assert!(Lubricant::walther([(40.0, 30.0), (40.0, 5.0)], 850.0, 1900.0, 0.12).is_err());
        assert!(Lubricant::walther([(40.0, 30.0), (100.0, 5.0)], 0.0, 1900.0, 0.12).is_err());
    }

    #[test]
    fn exponential_law_passes_through_its_reference_and_falls() {
        let l = Lubricant::exponential(0.03, 40.0, 0.03, 860.0, 2000.0, 0.13).unwrap();
        assert_eq!(l.viscosity_pa_s(40.0), 0.03);
        let want = 0.03 * (-0.03f64 * 30.0).exp();
        assert!((l.viscosity_pa_s(70.0) - want).abs() < 1e-15);
        assert!(l.viscosity_pa_s(41.0) < l.viscosity_pa_s(40.0));
        let flat = Lubricant::exponential(0.03, 40.0, 0.0, 860.0, 2000.0, 0.13).unwrap();
        assert_eq!(flat.viscosity_pa_s(90.0), 0.03);
        assert!(Lubricant::exponential(0.03, 40.0, -0.01, 860.0, 2000.0, 0.13).is_err());
        assert!(Lubricant::exponential(f64::NAN, 40.0, 0.01, 860.0, 2000.0, 0.13).is_err());
    }
}
