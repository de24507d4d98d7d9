//! The recess closure on the linear port responses of a land solve, as free functions of
//! the model: `g_k (P_k - r_k(P)) = Q_R(P_s - r_k(P))` with `r(P) = r0 + J (P - P0)`, exact
//! for a capillary (linear) and by dense Newton in the signed square roots of the drops for
//! an orifice. Both the Reynolds equilibrium ([`super::equilibrium`]) and the
//! mass-conserving model ([`super::mass_conserving`]) close their recesses with these.

use super::model::MultirecessModel;
use super::restrictor::Law;
use crate::error::GeometryError;
use nalgebra::{DMatrix, DVector};

/// The restrictor drop the device conductance is the tangent at: the centred drop
/// `(1 - beta) P_s`, or a back-flow drop of one pressure unit with the supply (nearly) off.
pub(crate) fn reference_drop(m: &MultirecessModel) -> f64 {
    let centred = (1.0 - m.centred_ratio) * m.supply;
    if centred >= 1e-3 {
        centred
    } else {
        -1.0
    }
}

/// Starting port pressure of a closure: `P_s` for a capillary, the device's tangent line
/// through the orifice's flow at the reference drop otherwise.
pub(crate) fn first_port_pressure(m: &MultirecessModel, g: f64) -> f64 {
    let drop = reference_drop(m);
    match m.law {
        Law::Linear { .. } => m.supply,
        Law::Sqrt { .. } => m.supply - drop + m.law.flow(drop) / g,
    }
}

/// The port pressures that balance every recess for `r(P) = r0 + J (P - P0)`.
pub(crate) fn close(
    m: &MultirecessModel,
    r0: &[f64],
    p0: &[f64],
    j: &DMatrix<f64>,
    g: &[f64],
) -> Result<Vec<f64>, GeometryError> {
    if let Law::Sqrt { k } = m.law {
        return close_orifice(m, k, r0, p0, j, g);
    }
    let n = g.len();
    let (p0v, r0v) = (
        DVector::from_column_slice(p0),
        DVector::from_column_slice(r0),
    );
    let mut p = p0v.clone();
    let scale = m.supply.abs().max(p0v.amax()).max(1e-300);
    for _ in 0..60 {
        let r = &r0v + j * (&p - &p0v);
        let mut res = DVector::zeros(n);
        let mut jac = DMatrix::zeros(n, n);
        for k in 0..n {
            let dp = m.supply - r[k];
            res[k] = g[k] * (p[k] - r[k]) - m.law.flow(dp);
            let c = m.law.conductance(dp, m.pressure_scale());
            for c2 in 0..n {
                let id = if k == c2 { 1.0 } else { 0.0 };
                jac[(k, c2)] = g[k] * (id - j[(k, c2)]) + c * j[(k, c2)];
            }
        }
        let step = jac.lu().solve(&res).ok_or_else(|| singular("closure"))?;
        p -= &step;
        if step.amax() <= 1e-15 * scale {
            return Ok(p.iter().copied().collect());
        }
    }
    Err(GeometryError::NotConverged {
        target: "recess closure".into(),
        residual: f64::NAN,
        iterations: 60,
    })
}

/// The orifice closure in `u_k = sign(d_k) sqrt|d_k|`, `d_k = P_s - r_k`: ports
/// `P(u) = P_s - u|u| + k u / g`, residual `r0 + J (P(u) - P0) - (P_s - u|u|)`, Jacobian
/// `J diag(k/g - 2|u|) + diag(2|u|)`; Newton with step halving.
fn close_orifice(
    m: &MultirecessModel,
    k: f64,
    r0: &[f64],
    p0: &[f64],
    j: &DMatrix<f64>,
    g: &[f64],
) -> Result<Vec<f64>, GeometryError> {
    let n = g.len();
    let ps = m.supply;
    let (p0v, r0v) = (
        DVector::from_column_slice(p0),
        DVector::from_column_slice(r0),
    );
    let ports = |u: &DVector<f64>| {
        DVector::from_iterator(n, (0..n).map(|i| ps - u[i] * u[i].abs() + k * u[i] / g[i]))
    };
    let residual = |u: &DVector<f64>| {
        let r = &r0v + j * (ports(u) - &p0v);
        DVector::from_iterator(n, (0..n).map(|i| r[i] - (ps - u[i] * u[i].abs())))
    };
    let scale = ps.abs().max(p0v.amax()).max(r0v.amax()).max(1e-300);
    let mut u = DVector::from_iterator(n, r0.iter().map(|r| signed_sqrt(ps - r)));
    let mut f = residual(&u);
    for _ in 0..100 {
        let norm = f.amax();
        if norm <= 1e-14 * scale {
            return Ok(ports(&u).iter().copied().collect());
        }
        let mut jac = DMatrix::zeros(n, n);
        for c in 0..n {
            let dp_du = k / g[c] - 2.0 * u[c].abs();
            for r in 0..n {
                jac[(r, c)] = j[(r, c)] * dp_du;
            }
            jac[(c, c)] += 2.0 * u[c].abs();
        }
        let step = jac
            .lu()
            .solve(&f)
            .ok_or_else(|| singular("orifice closure"))?;
        let mut t = 1.0;
        let mut accepted = false;
        for _ in 0..40 {
            let trial = &u - &step * t;
            let ft = residual(&trial);
            if ft.amax() < norm {
                (u, f) = (trial, ft);
                accepted = true;
                break;
            }
            t *= 0.5;
        }
        if !accepted {
            if norm <= 1e-10 * scale {
                return Ok(ports(&u).iter().copied().collect());
            }
            break;
        }
    }
    Err(GeometryError::NotConverged {
        target: "orifice recess closure".into(),
        residual: f.amax() / scale,
        iterations: 100,
    })
}

fn signed_sqrt(d: f64) -> f64 {
    d.signum() * d.abs().sqrt()
}

fn singular(what: &str) -> GeometryError {
    GeometryError::Invalid(format!("recess closure: singular {what} matrix"))
}
