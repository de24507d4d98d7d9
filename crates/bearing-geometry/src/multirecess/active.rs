//! Active pockets (seed figure 2.2.6, 4.1.2): opposed recess pairs additionally fed by
//! servo valves (the `servo` crate), driven by feedback of the journal displacement and
//! velocity, with the gains applied by superposition.
//!
//! Each valve's port A feeds one recess and port B the opposed one (port A on the positive
//! side of the controlled axis: the recess the journal approaches moving along +axis, the
//! `servo` crate's convention, so that a positive proportional gain adds direct stiffness).
//! The valves are zero-lapped and at null in the static state: the equilibrium is the
//! passive one. About it, with harmonic motion `dq e^{j w t}` and spool flows `H_v(j w) u_v`,
//! the balance of every recess (restrictor, valve ports, lands, compliance `c = V / K_oil`)
//!
//! ```text
//! [Q_r + diag(g_R + j w c) + sum_v Y_v] dr = -(Q_q + j w Q_q') dq + sum_v e_v H_v u_v
//! ```
//!
//! (`Q_*` the held-recess flows into the lands, `Y_v` the valve's port admittance on its
//! two recesses, `e_v = +1` at port A's recess and `-1` at port B's). The force is
//! `dF = (F_q + j w F_q') dq + F_r dr`. With `u_v = l_v(j w) . dq` (the controller's volts
//! per metre along x and y) the impedance is affine in every gain:
//!
//! ```text
//! Z = -dF/dq = Z_p - sum_v a_v l_v^T,   a_v = F_r A^-1 e_v H_v(j w)   (N per V)
//! ```
//!
//! so that a frequency costs one `N x N` complex factorization and `1 + n_valves` solves,
//! and every gain a `2 x 2` multiply-add ([`ValveResponse::impedance`]).

use super::coefficients::HeldRecess;
use super::equilibrium::MultirecessSolution;
use super::model::MultirecessModel;
use crate::error::GeometryError;
use nalgebra::{Complex, DMatrix};

type C64 = Complex<f64>;

/// One servo valve on an opposed recess pair: port A feeds recess `port_a`, port B recess
/// `port_b` (recess indices from 0).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PocketValve {
    pub port_a: usize,
    pub port_b: usize,
}

/// The valves of an actively lubricated multirecess bearing (one valve model for all).
#[derive(Debug, Clone, PartialEq)]
pub struct ActivePockets {
    pub valve: servo::ServoValve,
    pub valves: Vec<PocketValve>,
}

impl ActivePockets {
    /// The thesis's layout on four recesses aligned with x and y (recess 0 at +x, 1 at +y):
    /// the x valve on recesses 0 (A) and 2 (B), the y valve on 1 (A) and 3 (B).
    pub fn four_recess_xy(valve: servo::ServoValve) -> ActivePockets {
        ActivePockets {
            valve,
            valves: vec![
                PocketValve {
                    port_a: 0,
                    port_b: 2,
                },
                PocketValve {
                    port_a: 1,
                    port_b: 3,
                },
            ],
        }
    }
}

/// The responses of one frequency from which the coefficients at any gains follow.
#[derive(Debug, Clone, PartialEq)]
pub struct ValveResponse {
    pub frequency_rad_s: f64,
    /// `Z = K + j w B` with the valves attached and no feedback (N/m).
    pub passive: [[C64; 2]; 2],
    /// Per valve: the force on the journal per volt of its spool, `[Fx, Fy]` (N/V).
    pub force_per_volt: Vec<[C64; 2]>,
}

impl ValveResponse {
    /// `Z = K + j w B` (N/m) with valve `v` driven by `u_v = l_v . dq`, `l_v` its
    /// controller's volts per metre along x and y at this frequency (`g + j w d`).
    pub fn impedance(&self, laws: &[[C64; 2]]) -> [[C64; 2]; 2] {
        let mut z = self.passive;
        for (a, l) in self.force_per_volt.iter().zip(laws) {
            for i in 0..2 {
                for j in 0..2 {
                    z[i][j] -= a[i] * l[j];
                }
            }
        }
        z
    }

    /// Stiffness and damping (N/m, N s/m) at the gains of `laws` (see
    /// [`ValveResponse::impedance`]); the frequency must be positive.
    pub fn coefficients(&self, laws: &[[C64; 2]]) -> ([[f64; 2]; 2], [[f64; 2]; 2]) {
        let z = self.impedance(laws);
        let w = self.frequency_rad_s;
        (z.map(|r| r.map(|v| v.re)), z.map(|r| r.map(|v| v.im / w)))
    }
}

/// Every valve on two distinct recesses of the `n`.
fn check_valves(pockets: &ActivePockets, n: usize) -> Result<(), GeometryError> {
    match pockets
        .valves
        .iter()
        .find(|v| v.port_a >= n || v.port_b >= n || v.port_a == v.port_b)
    {
        Some(v) => Err(GeometryError::Invalid(format!(
            "active.valves: ports on recesses {} and {} of {n} (two distinct recesses)",
            v.port_a + 1,
            v.port_b + 1
        ))),
        None => Ok(()),
    }
}

/// The volts per metre along x and y of a linear controller at `w_rad_s`.
pub fn law_at(law: &servo::Linear, w_rad_s: f64) -> [C64; 2] {
    let (g, d) = (law.displacement_v_per_m(), law.velocity_v_s_per_m());
    [
        C64::new(g[0], w_rad_s * d[0]),
        C64::new(g[1], w_rad_s * d[1]),
    ]
}

impl MultirecessModel {
    /// The restrictor conductance `-dQ_R/dP_r` of every recess at a solution (m^3/(s Pa));
    /// with the supply off, the vent's.
    pub fn restrictor_conductances_m3_per_s_pa(&self, s: &MultirecessSolution) -> Vec<f64> {
        let u = self.units;
        s.lin
            .r
            .iter()
            .map(|&r| {
                self.law.conductance(self.supply - r, self.pressure_scale()) * u.flow_m3_per_s
                    / u.pressure_pa
            })
            .collect()
    }

    /// The responses of the valves at excitation `frequency_rad_s` (> 0) about a solution
    /// (see the module doc).
    pub fn valve_response(
        &self,
        s: &MultirecessSolution,
        pockets: &ActivePockets,
        frequency_rad_s: f64,
    ) -> Result<ValveResponse, GeometryError> {
        check_valves(pockets, s.recess_pressures_pa.len())?;
        let h = self.held_recess(s)?;
        self.valve_response_held(s, &h, pockets, frequency_rad_s)
    }

    /// [`MultirecessModel::valve_response`] from the held-recess responses of the solution
    /// (`held_recess(s)`, computed once for every frequency of a table).
    pub fn valve_response_held(
        &self,
        s: &MultirecessSolution,
        h: &HeldRecess,
        pockets: &ActivePockets,
        frequency_rad_s: f64,
    ) -> Result<ValveResponse, GeometryError> {
        let n = s.recess_pressures_pa.len();
        check_valves(pockets, n)?;
        if !(frequency_rad_s > 0.0) || !frequency_rad_s.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "frequency: must be positive and finite, got {frequency_rad_s}"
            )));
        }
        let a = self.balance_matrix(s, h, pockets, frequency_rad_s);
        let w = frequency_rad_s;
        let jw = C64::new(0.0, w);
        let cols = 2 + pockets.valves.len();
        let mut rhs = DMatrix::<C64>::zeros(n, cols);
        for k in 0..n {
            for j in 0..2 {
                rhs[(k, j)] =
                    -(C64::from(h.flow_per_displacement[k][j]) + jw * h.flow_per_velocity[k][j]);
            }
        }
        let hv = pockets.valve.at_frequency(w);
        for (v, pv) in pockets.valves.iter().enumerate() {
            rhs[(pv.port_a, 2 + v)] = hv;
            rhs[(pv.port_b, 2 + v)] = -hv;
        }
        let dr = a.lu().solve(&rhs).ok_or_else(|| {
            GeometryError::Invalid("active pockets: singular recess balance".into())
        })?;
        let force = |col: usize| -> [C64; 2] {
            let mut f = [C64::from(0.0); 2];
            for (i, fi) in f.iter_mut().enumerate() {
                for l in 0..n {
                    *fi += h.force_per_recess_pressure[i][l] * dr[(l, col)];
                }
            }
            f
        };
        let columns = [force(0), force(1)];
        let passive: [[C64; 2]; 2] = std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                -(C64::from(h.force_per_displacement[i][j])
                    + jw * h.force_per_velocity[i][j]
                    + columns[j][i])
            })
        });
        Ok(ValveResponse {
            frequency_rad_s,
            passive,
            force_per_volt: (0..pockets.valves.len()).map(|v| force(2 + v)).collect(),
        })
    }

    /// `Q_r + diag(g_R + j w c) + sum_v Y_v` (SI units).
    fn balance_matrix(
        &self,
        s: &MultirecessSolution,
        h: &HeldRecess,
        pockets: &ActivePockets,
        w: f64,
    ) -> DMatrix<C64> {
        let n = s.recess_pressures_pa.len();
        let g_r = self.restrictor_conductances_m3_per_s_pa(s);
        let c = self
            .op
            .bulk_modulus_pa
            .map_or(0.0, |k| self.recess_volume_m3() / k);
        let jw = C64::new(0.0, w);
        let mut a = DMatrix::from_fn(n, n, |k, l| C64::from(h.flow_per_recess_pressure[k][l]));
        for k in 0..n {
            a[(k, k)] += g_r[k] + jw * c;
        }
        let y = pockets.valve.port_admittance_m3_per_s_per_pa();
        for v in &pockets.valves {
            let ports = [v.port_a, v.port_b];
            for (r, &pr) in ports.iter().enumerate() {
                for (c2, &pc) in ports.iter().enumerate() {
                    a[(pr, pc)] += y[r][c2];
                }
            }
        }
        a
    }
}
