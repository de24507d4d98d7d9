//! An independent check of the actuation's superposition for orifices: the reduced journal
//! impedance of an actively lubricated tilting-pad solution from one complex dense linear
//! system over every pad's film unknowns, the port pressures and the pad coordinates (small
//! grids only, dense storage).

use super::coefficients::TiltingPadSolution;
use super::model::TiltingPadModel;
use crate::actuation::ActiveLubrication;
use crate::error::GeometryError;
use crate::physical::Units;
use nalgebra::{Complex, DMatrix};
use reynolds_core::{integrate, DenseSystem, Edges, LcpOptions};

/// Per pad: its dense perturbation system, its coordinates and the force weights per unknown.
struct PadSys {
    sys: DenseSystem,
    dofs: Vec<usize>,
    weights: Vec<Vec<f64>>,
    port: Option<usize>,
}

/// Where the blocks of the direct system start: each pad's film unknowns (`film[p]`), the
/// ports (`ports`) and the pad coordinates 2.. (`coords`).
struct Layout {
    film: Vec<usize>,
    ports: usize,
    coords: usize,
}

fn c(re: f64, im: f64) -> Complex<f64> {
    Complex::new(re, im)
}

impl TiltingPadModel {
    /// The reduced journal impedance `Z_red(w)` (solver units, 2 x 2 complex) of an
    /// actively lubricated solution computed directly: one complex dense linear system over
    /// every pad's film unknowns, the port pressures and the pad coordinates, with the valves
    /// and the controller (complex gains per valve, V/m) inside it; the journal motion is
    /// prescribed. No stored response and no superposition: an independent check of
    /// [`crate::actuation::ActiveDynamics`] for orifices (small grids only, dense storage).
    /// Chamber actuation is not covered (an error).
    #[doc(hidden)]
    pub fn direct_active_impedance(
        &self,
        sol: &TiltingPadSolution,
        w: f64,
        gains: &[Complex<f64>],
    ) -> Result<[[Complex<f64>; 2]; 2], GeometryError> {
        let (Some(act), Some(ph)) = (&self.bearing.active, &self.bearing.physical) else {
            return Err(GeometryError::Invalid(
                "not an actively lubricated bearing".into(),
            ));
        };
        if act.chambers {
            return Err(GeometryError::Invalid(
                "the direct check covers orifices, not chambers".into(),
            ));
        }
        let units = Units::new(ph);
        let nd = self.dofs.len();
        let np = act.n_ports();
        let pads = self.pad_systems(sol)?;
        // Unknowns: film of each pad, then ports, then the pad coordinates (2..nd).
        let film: Vec<usize> = pads
            .iter()
            .scan(0, |s, p| {
                let o = *s;
                *s += p.sys.node.len();
                Some(o)
            })
            .collect();
        let nfilm: usize = pads.iter().map(|p| p.sys.node.len()).sum();
        let n = nfilm + np + (nd - 2);
        let lay = Layout {
            film,
            ports: nfilm,
            coords: nfilm + np,
        };
        let mut m = DMatrix::<Complex<f64>>::zeros(n, n);
        let mut rhs = DMatrix::<Complex<f64>>::zeros(n, 2);
        add_films(&mut m, &mut rhs, &pads, &lay, w);
        for k in 2..nd {
            let z = c(
                sol.support_stiffness[(k, k)] - w * w * sol.inertia[(k, k)],
                w * sol.support_damping[(k, k)],
            );
            m[(lay.coords + k - 2, lay.coords + k - 2)] -= z;
        }
        add_valves(&mut m, &mut rhs, act, &units, lay.ports, w, gains);
        // Ports that feed nothing and have no valve conductance would be singular: their
        // pressure does not matter; pin it.
        for k in 0..np {
            if m[(lay.ports + k, lay.ports + k)].norm() == 0.0 {
                m[(lay.ports + k, lay.ports + k)] = c(1.0, 0.0);
            }
        }
        let x = m
            .lu()
            .solve(&rhs)
            .ok_or_else(|| GeometryError::Invalid("singular direct system".into()))?;
        Ok(journal_impedance(&x, &pads, &lay))
    }

    /// Each pad's dense perturbation system at the solution's state.
    fn pad_systems(&self, sol: &TiltingPadSolution) -> Result<Vec<PadSys>, GeometryError> {
        let mut pads = Vec::new();
        for (i, pad) in self.bearing.pads.iter().enumerate() {
            let solver = &self.solvers[i];
            let grid = solver.grid();
            let h = pad.film(grid, sol.x, sol.y, sol.tilts[i], sol.radial[i]);
            let inj = self.pad_injection(i);
            let st = solver.solve_injected(
                &h,
                self.cavitation,
                &Edges::ambient(),
                inj.as_ref(),
                None,
                &LcpOptions::default(),
            )?;
            let der = self.dofs.pad_derivatives(i, pad, grid);
            let refs: Vec<&_> = der.fields.iter().collect();
            let sys = st.dense_perturbation_system(&refs)?;
            // Generalized force per unknown: sum p dh/dq dA (mirror included).
            let weights = der
                .fields
                .iter()
                .map(|f| {
                    sys.node
                        .iter()
                        .map(|&m| {
                            let mut e = vec![0.0; grid.len()];
                            e[m] = 1.0;
                            integrate::weighted_field(grid, &e, f)
                        })
                        .collect()
                })
                .collect();
            pads.push(PadSys {
                sys,
                dofs: der.dofs,
                weights,
                port: self.injection[i].as_ref().map(|p| p.port),
            });
        }
        Ok(pads)
    }
}

/// The film rows: each pad's operator, its coupling to its port (and the port balance's film
/// terms), the journal motion on the right-hand side and the pad coordinates' columns and
/// equations.
fn add_films(
    m: &mut DMatrix<Complex<f64>>,
    rhs: &mut DMatrix<Complex<f64>>,
    pads: &[PadSys],
    lay: &Layout,
    w: f64,
) {
    let (po, qo) = (lay.ports, lay.coords);
    for (p, off) in pads.iter().zip(&lay.film) {
        let nn = p.sys.node.len();
        for r in 0..nn {
            for cc in 0..nn {
                m[(off + r, off + cc)] = c(p.sys.matrix[r * nn + cc], 0.0);
            }
        }
        if let Some(k) = p.port {
            for r in 0..nn {
                m[(off + r, po + k)] -= c(p.sys.port_rhs[0][r], 0.0);
            }
            // Port balance: film-side flow G (dP - w^T dp).
            for o in &p.sys.orifices {
                m[(po + k, po + k)] += c(o.conductance, 0.0);
                for &(u, wu) in &o.weights {
                    m[(po + k, off + u)] -= c(o.conductance * wu, 0.0);
                }
            }
        }
        for (a, &dof) in p.dofs.iter().enumerate() {
            for r in 0..nn {
                let v = c(p.sys.displacement_rhs[a][r], w * p.sys.velocity_rhs[a][r]);
                if dof < 2 {
                    rhs[(off + r, dof)] += v;
                } else {
                    m[(off + r, qo + dof - 2)] -= v;
                }
            }
            // Pad equations: the generalized film force on the pad's coordinate.
            if dof >= 2 {
                for r in 0..nn {
                    m[(qo + dof - 2, off + r)] += c(p.weights[a][r], 0.0);
                }
            }
        }
    }
}

/// The valve rows: port admittance and line capacitance, pressure feedback, and the spool
/// flow driven by the journal's motion through the controller.
fn add_valves(
    m: &mut DMatrix<Complex<f64>>,
    rhs: &mut DMatrix<Complex<f64>>,
    act: &ActiveLubrication,
    units: &Units,
    po: usize,
    w: f64,
    gains: &[Complex<f64>],
) {
    let ys = units.pressure / units.flow;
    for (v, l) in act.valves.iter().enumerate() {
        let (a, b) = (2 * v, 2 * v + 1);
        let y = l.valve.port_admittance_m3_per_s_per_pa();
        m[(po + a, po + a)] += c(
            y[0][0] * ys,
            w * units.speed * l.line_capacitance_m3_per_pa * ys,
        );
        m[(po + a, po + b)] += c(y[0][1] * ys, 0.0);
        m[(po + b, po + a)] += c(y[1][0] * ys, 0.0);
        m[(po + b, po + b)] += c(
            y[1][1] * ys,
            w * units.speed * l.line_capacitance_m3_per_pa * ys,
        );
        if act.mode.controlled() && l.pressure_gain_v_per_pa != 0.0 {
            // u = G_c (P_A - P_B) drives the spool flow H_v u into A and out of B: on
            // the port rows, with the unknown port pressures.
            let hv = l.valve.at_frequency(w * units.speed);
            let k = Complex::new(hv.re, hv.im) * (l.pressure_gain_v_per_pa * units.pressure)
                / units.flow;
            m[(po + a, po + a)] -= k;
            m[(po + a, po + b)] += k;
            m[(po + b, po + a)] += k;
            m[(po + b, po + b)] -= k;
        }
        if act.mode.controlled() {
            let hv = l.valve.at_frequency(w * units.speed);
            let g = gains.get(v).copied().unwrap_or_default();
            let spool = Complex::new(hv.re, hv.im) * g * (units.length / units.flow);
            let (sa, ca) = l
                .sensor_axis_deg
                .unwrap_or(l.axis_deg)
                .to_radians()
                .sin_cos();
            rhs[(po + a, 0)] += spool * ca;
            rhs[(po + a, 1)] += spool * sa;
            rhs[(po + b, 0)] -= spool * ca;
            rhs[(po + b, 1)] -= spool * sa;
        }
    }
}

/// `Z_red` from the solved films: `dF = -Z_red q`.
fn journal_impedance(
    x: &DMatrix<Complex<f64>>,
    pads: &[PadSys],
    lay: &Layout,
) -> [[Complex<f64>; 2]; 2] {
    let mut z = [[Complex::new(0.0, 0.0); 2]; 2];
    for (p, off) in pads.iter().zip(&lay.film) {
        for (a, &dof) in p.dofs.iter().enumerate() {
            if dof >= 2 {
                continue;
            }
            for col in 0..2 {
                let f: Complex<f64> = (0..p.sys.node.len())
                    .map(|r| x[(off + r, col)] * p.weights[a][r])
                    .sum();
                // dF = -Z_red q.
                z[dof][col] -= f;
            }
        }
    }
    z
}
