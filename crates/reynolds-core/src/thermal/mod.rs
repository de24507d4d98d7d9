//! Film-averaged energy equation on the grid of a Reynolds solve (thermohydrodynamic films).
//!
//! # Equation and scaling
//!
//! With the viscosity constant across the film (`mu = mu_ref m`, `m` the ratio of
//! [`crate::Reynolds::with_viscosity_ratio`]) and the temperature averaged across it, the
//! steady energy balance per unit bearing area is
//!
//! ```text
//! rho c div(q T) = Phi - q_wall,   Phi = mu U^2 / h + h^3 / (12 mu) |grad p|^2
//! ```
//!
//! (`q` the flow per unit width, Couette plus Poiseuille; the Couette-Poiseuille cross term
//! of the dissipation integrates to zero across the film). In the solver's frame
//! (`x = R theta`, `z = (L/2) zbar`, `h = C hb`, `p = mu_ref Omega R^2 / C^2 pb`) and with
//!
//! ```text
//! Tb = (T - T_ref) / dT0,   dT0 = mu_ref Omega R^2 / (rho c C^2)
//! ```
//!
//! a control volume of widths `dth_i dz_j` balances
//!
//! ```text
//! sum_faces F_out Tb_face = Phib dth_i dz_j - qb_wall dth_i dz_j
//! Phib = m / hb + hb^3 / (12 m) ((dpb/dtheta)^2 + a (dpb/dzbar)^2)
//! ```
//!
//! with face flows `F` in units of `Omega R C L / 2`: circumferential
//! `F = h_f dz_j / 2 - g (p_E - p_P) / 12`, axial `F = -g (p_N - p_P) / 12`, `g` the face
//! conductances of the Reynolds operator ([`crate::Reynolds::face_conductances`]), so the
//! flows that carry heat are exactly the flows that conserve mass in the Reynolds solve.
//! Heat fluxes are in units of `mu_ref Omega^2 R^2 / C`.
//!
//! # Discretization
//!
//! Every node of the grid (edges included) owns its vertex-centred control volume.
//! Convection is first-order upwind: a face carries the temperature of the node it leaves,
//! which keeps the matrix an M-matrix (stable at any Peclet number; the film's Peclet number
//! `rho c Omega R^2 / k` is of order 10^5 to 10^7). Dissipation: the Couette
//! part `m_P / h_P` at the node times its area; the Poiseuille part face by face,
//! `g_f (p_P - p_nb)^2 / 12` (the dissipation of the dual cell of the face), half to each
//! node. In the cavitated region the striated film shears in proportion to the oil it holds:
//! the Couette term times the node's shear fraction `F_arriving / (hb dz / 2)` clipped to
//! [0, 1] ([`FilmFlows::shear_fraction`]); the project's friction keeps the full-width shear
//! (PHYSICS.md), the difference is [`FilmFlows::undissipated_shear`].
//!
//! # Cavitated region (Swift-Stieber)
//!
//! In the full film the face flows conserve mass node by node (to the solve's precision).
//! In a cavitated node the full-film Couette flux would carry more oil out than arrives (the
//! complementarity residual `w >= 0` is 12 times the deficit). The striated film carries the
//! oil that arrives: marching along each row in the direction of rotation, the east face of
//! a cavitated node carries the west inflow plus the axial inflows from its neighbours,
//! i.e. the Couette flux times the film fraction the rupture's flow implies. Heat travels
//! with that flux. Where a cavitated streamer meets a full-film node (reformation inside the
//! domain) or wherever a node's face flows still do not balance, the difference is fresh oil
//! entering at the inlet temperature (more out than in) or oil leaving at the node's
//! temperature (more in than out): conservative, and still an M-matrix.
//!
//! # Edges and walls
//!
//! Flow entering through the domain's edges (the leading edge, and the ends if the pressure
//! draws oil in) comes at the inlet temperature `Tb_in`; flow leaving carries the edge
//! node's temperature. Walls ([`Walls`]): adiabatic; a shaft at a given temperature through
//! the film half-thickness (`qb = 2 kappa (Tb - Tb_shaft) / hb`, a linear profile from the
//! mean to the wall); a bush conducting through the same film half-thickness in series with
//! a 1-D resistance to ambient (`qb = (Tb - Tb_amb) / (hb / (2 kappa) + r_bush)`).
//! `kappa = k / (rho c Omega C^2)`, `r_bush = rho c Omega C (t_b / k_b + 1 / h_out)`.

mod energy;
mod flows;

pub use energy::{Bush, EnergySolver, Temperature, Walls};
pub use flows::{film_flows, film_flows_with_set, FilmFlows};
