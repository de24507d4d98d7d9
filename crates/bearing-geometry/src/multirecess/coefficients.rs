//! Stiffness and damping of the multirecess bearing at an excitation frequency, the recess
//! pressures re-balanced dynamically.
//!
//! For harmonic motion `q e^{j w t}` of the journal (`q = x, y`), with the port pressures held
//! the film responds by `p_q + j w p_q'` (Lund's perturbations on the converged operator) and
//! to a unit port pressure by `phi_k`. With `a_kq = w_k^T (p_q + j w p_q')`, `J_kj = w_k^T
//! phi_j` and the recess pressure `dr = a dq + J dP`, the balance of recess `k` (device flow
//! = restrictor flow less the flow stored by compressibility, `c = V / K_oil`)
//!
//! ```text
//! g_k (dP_k - dr_k) = -g_R,k dr_k - j w c dr_k,   g_R = -dQ_R/dr
//! [diag(g) - diag(g - g_R - j w c) J] dP = diag(g - g_R - j w c) a dq
//! ```
//!
//! gives `dP`, and the force `dF = (F_q + j w F_q') dq + F_phi dP`; `Z = -dF/dq = K + j w B`.
//! The squeeze of the recess volume is the film's own velocity term over the recess. Each
//! frequency costs an `N x N` complex dense solve: no factorization.
//!
//! At `w = 0` the damping is `Im Z(w_0) / w_0` at `w_0 = 1e-7 / t_u` (exact to `O(w_0^2)`).

use super::equilibrium::MultirecessSolution;
use super::model::MultirecessModel;
use crate::error::GeometryError;
use nalgebra::{Complex, DMatrix, DVector};
use reynolds_core::integrate;

/// Dimensionless frequency standing in for zero when the damping is evaluated.
const ZERO_FREQUENCY: f64 = 1e-7;

/// Stiffness and damping at one frequency (SI units): `k[i][j]` is minus the force along `i`
/// per unit displacement along `j`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coefficients {
    pub frequency_rad_s: f64,
    pub stiffness_n_per_m: [[f64; 2]; 2],
    pub damping_n_s_per_m: [[f64; 2]; 2],
}

type C64 = Complex<f64>;
/// A 2 x 2 real matrix `[row][column]`.
type Matrix2 = [[f64; 2]; 2];

impl MultirecessModel {
    /// `Z = -dF/dq` (solver units) at dimensionless frequency `w`, with the recess
    /// compliance `c` (solver units).
    pub(crate) fn impedance(&self, s: &MultirecessSolution, w: f64, c: f64) -> [[C64; 2]; 2] {
        self.impedance_and_ports(s, w, c).0
    }

    /// [`MultirecessModel::impedance`] and the port pressures' response `dP/dq` (N x 2).
    fn impedance_and_ports(
        &self,
        s: &MultirecessSolution,
        w: f64,
        c: f64,
    ) -> ([[C64; 2]; 2], DMatrix<C64>) {
        let lin = &s.lin;
        let grid = self.grid();
        let n = lin.phi.len();
        let jw = C64::new(0.0, w);
        let jm = self.means_matrix(&lin.phi).map(C64::from);
        let mut a = DMatrix::<C64>::zeros(n, 2);
        let mut fq = [[C64::from(0.0); 2]; 2];
        for q in 0..2 {
            let (md, mv) = (self.means(&lin.disp[q]), self.means(&lin.vel[q]));
            for k in 0..n {
                a[(k, q)] = md[k] + jw * mv[k];
            }
            let (fd, fv) = (
                integrate::force(grid, &lin.disp[q]),
                integrate::force(grid, &lin.vel[q]),
            );
            for i in 0..2 {
                fq[i][q] = fd[i] + jw * fv[i];
            }
        }
        let mut m = DMatrix::<C64>::zeros(n, n);
        let mut rhs = DMatrix::<C64>::zeros(n, 2);
        for k in 0..n {
            let gr = self
                .law
                .conductance(self.supply - lin.r[k], self.pressure_scale());
            let d = C64::from(lin.g_dev[k] - gr) - jw * c;
            for j in 0..n {
                m[(k, j)] = -d * jm[(k, j)];
            }
            m[(k, k)] += lin.g_dev[k];
            for q in 0..2 {
                rhs[(k, q)] = d * a[(k, q)];
            }
        }
        let dp = m
            .lu()
            .solve(&rhs)
            .unwrap_or_else(|| DMatrix::from_element(n, 2, C64::from(f64::NAN)));
        let fphi: Vec<[f64; 2]> = lin.phi.iter().map(|f| integrate::force(grid, f)).collect();
        let mut z = [[C64::from(0.0); 2]; 2];
        for i in 0..2 {
            for q in 0..2 {
                let mut v = fq[i][q];
                for j in 0..n {
                    v += fphi[j][i] * dp[(j, q)];
                }
                z[i][q] = -v;
            }
        }
        (z, dp)
    }

    /// Static stiffness (N/m), `K` at zero frequency, and the closed ports' derivatives
    /// `[dP_k/dx, dP_k/dy]` (solver pressure units per unit of C).
    pub(crate) fn static_stiffness_and_ports(
        &self,
        s: &MultirecessSolution,
    ) -> Result<(Matrix2, Vec<[f64; 2]>), GeometryError> {
        let (z, dp) = self.impedance_and_ports(s, 0.0, 0.0);
        let dports = (0..dp.nrows())
            .map(|k| [dp[(k, 0)].re, dp[(k, 1)].re])
            .collect();
        let scale = self.units.force_n / self.units.length_m;
        let k = [
            [z[0][0].re * scale, z[0][1].re * scale],
            [z[1][0].re * scale, z[1][1].re * scale],
        ];
        if k.iter().flatten().any(|v| !v.is_finite()) {
            return Err(GeometryError::Invalid(
                "recess closure: singular perturbation system".into(),
            ));
        }
        Ok((k, dports))
    }

    /// Stiffness and damping of a solution at the excitation frequency `frequency_rad_s`.
    pub fn coefficients(
        &self,
        s: &MultirecessSolution,
        frequency_rad_s: f64,
    ) -> Result<Coefficients, GeometryError> {
        if !(frequency_rad_s >= 0.0) || !frequency_rad_s.is_finite() {
            return Err(GeometryError::Invalid(format!(
                "frequency: must be >= 0 and finite, got {frequency_rad_s}"
            )));
        }
        let u = self.units;
        let w = frequency_rad_s * u.time_s;
        let w_eval = if w > 0.0 { w } else { ZERO_FREQUENCY };
        let z = self.impedance(s, w, self.compliance);
        // The damping from the same impedance at a positive frequency; at zero frequency
        // from the impedance at `w_eval` (one more N x N solve).
        let zd = if w > 0.0 {
            z
        } else {
            self.impedance(s, w_eval, self.compliance)
        };
        let ks = u.force_n / u.length_m;
        let bs = ks * u.time_s;
        let mut out = Coefficients {
            frequency_rad_s,
            stiffness_n_per_m: [[0.0; 2]; 2],
            damping_n_s_per_m: [[0.0; 2]; 2],
        };
        for i in 0..2 {
            for j in 0..2 {
                out.stiffness_n_per_m[i][j] = z[i][j].re * ks;
                out.damping_n_s_per_m[i][j] = zd[i][j].im / w_eval * bs;
            }
        }
        if out
            .stiffness_n_per_m
            .iter()
            .chain(&out.damping_n_s_per_m)
            .flatten()
            .any(|v| !v.is_finite())
        {
            return Err(GeometryError::Invalid(
                "recess closure: singular perturbation system".into(),
            ));
        }
        Ok(out)
    }
}

/// The film's linear response with the recess pressures held (SI units): what a device
/// feeding the recesses (restrictor, servo valve) closes on. `r` are the recess pressures,
/// `q` the journal displacements (x, y), `Q_L` the flows from the recesses into the lands.
#[derive(Debug, Clone, PartialEq)]
pub struct HeldRecess {
    /// `dF_i/dq_j` (N/m) and `dF_i/dq'_j` (N s/m), recess pressures held.
    pub force_per_displacement: [[f64; 2]; 2],
    pub force_per_velocity: [[f64; 2]; 2],
    /// `dF_i/dr_k` (N/Pa), `[i][k]`.
    pub force_per_recess_pressure: [Vec<f64>; 2],
    /// `dQ_L,k/dq_j` (m^3/(s m)) and `dQ_L,k/dq'_j` (m^3/m), `[k][j]`.
    pub flow_per_displacement: Vec<[f64; 2]>,
    pub flow_per_velocity: Vec<[f64; 2]>,
    /// `dQ_L,k/dr_l` (m^3/(s Pa)), `[k][l]`.
    pub flow_per_recess_pressure: Vec<Vec<f64>>,
}

impl MultirecessModel {
    /// The responses of a solution with the recess pressures held (see [`HeldRecess`]):
    /// the port-held responses with the port pressures that keep every recess mean fixed,
    /// `dP = -J^-1 a dq`.
    pub fn held_recess(&self, s: &MultirecessSolution) -> Result<HeldRecess, GeometryError> {
        let lin = &s.lin;
        let grid = self.grid();
        let n = lin.phi.len();
        let ji = self.means_matrix(&lin.phi).try_inverse().ok_or_else(|| {
            GeometryError::Invalid("recess closure: singular response matrix".into())
        })?;
        let fphi: Vec<[f64; 2]> = lin.phi.iter().map(|f| integrate::force(grid, f)).collect();
        let u = self.units;
        let (fu, qu, pu, lu, tu) = (
            u.force_n,
            u.flow_m3_per_s,
            u.pressure_pa,
            u.length_m,
            u.time_s,
        );
        // Force and flow per unit recess pressure: dP = J^-1 dr.
        let mut fr = [vec![0.0; n], vec![0.0; n]];
        let mut qr = vec![vec![0.0; n]; n];
        for l in 0..n {
            for k in 0..n {
                for i in 0..2 {
                    fr[i][l] += fphi[k][i] * ji[(k, l)] * fu / pu;
                }
                let id = if k == l { 1.0 } else { 0.0 };
                qr[k][l] = lin.g_dev[k] * (ji[(k, l)] - id) * qu / pu;
            }
        }
        let column = |fields: &[Vec<f64>; 2], scale_f: f64, scale_q: f64| {
            let mut f = [[0.0; 2]; 2];
            let mut q = vec![[0.0; 2]; n];
            for c in 0..2 {
                let a = DVector::from_vec(self.means(&fields[c]));
                let dp = -(&ji * a);
                let f0 = integrate::force(grid, &fields[c]);
                for i in 0..2 {
                    let extra: f64 = (0..n).map(|k| fphi[k][i] * dp[k]).sum();
                    f[i][c] = (f0[i] + extra) * scale_f;
                }
                for k in 0..n {
                    q[k][c] = lin.g_dev[k] * dp[k] * scale_q;
                }
            }
            (f, q)
        };
        let (fd, qd) = column(&lin.disp, fu / lu, qu / lu);
        let (fv, qv) = column(&lin.vel, fu * tu / lu, qu * tu / lu);
        Ok(HeldRecess {
            force_per_displacement: fd,
            force_per_velocity: fv,
            force_per_recess_pressure: fr,
            flow_per_displacement: qd,
            flow_per_velocity: qv,
            flow_per_recess_pressure: qr,
        })
    }
}
