//! Actuation (active lubrication) of fluid-film bearings, today of tilting-pad bearings (thesis 2.2, 3.3.2, 4.1.1): oil injected through
//! orifices on the pads, each pad's orifices fed by one port of a servo valve, the valve
//! driven by a feedback law on the journal's motion.
//!
//! # Model
//!
//! * **Orifices** ([`OrificeSite`]): a channel of diameter `d_o` and length `l_o`,
//!   Hagen-Poiseuille conductance `G_o = pi d_o^4 / (128 mu l_o)`, from the port line to the
//!   film; its flow is driven by the flow-weighted mean film pressure over its footprint
//!   ([`reynolds_core::inject`]). The grid of a pad with orifices is refined around them
//!   ([`ActiveLubrication::cells_across`] cells across a diameter).
//! * **Ports and valves** ([`ValveLine`]): valve `v` has ports A (index `2 v`) and B
//!   (`2 v + 1`), feeding the pads of an opposed pair; port A feeds the pad on the positive
//!   side of the valve's axis (direction `axis_deg` from x, in the direction of rotation).
//! * **Statics**: the spool is centred; the flow into a port is the leakage of the centred
//!   spool, `Q_st(P) = c_l (P_s - P) - c_l P` (zero for a zero-lapped valve). The ports are
//!   independent at equilibrium (a four-way valve connects each port only to supply and tank),
//!   so each pad's port pressure is eliminated inside its own film solve.
//! * **Dynamics** (about the equilibrium): the linearized valve of [`servo::ServoValve`]
//!   (`dQ_A = H_v u - K_PQ (P_A - P_B) - 2 c_l P_A`, `dQ_B = -H_v u - ...`), the line
//!   compressibility `V / beta` of each port line, and the controller
//!   `u_v = g_v(j w) s_v` with `s_v` the journal displacement along the valve's axis (or along
//!   its sensor axis: cross-coupled feedback) and
//!   `g_v = G_P + j w G_D` (times the valve's gain scale), limited to the valve's linear range
//!   (thesis eq. 4.1.1). The `K_PQ` term thus enters the perturbation only: it is the slope
//!   of the spool flow at the operating point, as in the thesis's linearized valve (so the
//!   linearization is not the derivative of the static leakage law alone; give `K_PQ` as the
//!   spool's load-pressure slope without the null leakage, which `2 c_l` already adds). The
//!   linear range bounds the displacement and velocity gains (eq. 4.1.1); the voltage of the
//!   pressure feedback `G_c (P_A - P_B)` is not counted in it.
//!
//! # Superposition
//!
//! At an equilibrium the film's responses are computed once: to every mechanical coordinate
//! (displacement and velocity, port pressures held) and to a unit pressure at every port.
//! With `E` the generalized film force per unit port pressure, `N(w) = N_d + j w N_v` the
//! film-side port flow per coordinate, `F` the film-side port flow per unit port pressure,
//! `Y` the valve admittance, `Cap` the line capacitance and `Gamma` the spool flow per
//! journal displacement:
//!
//! ```text
//! (F + Y + j w Cap) dP = Gamma q - N(w) q
//! Z_eff(w) = Z(w) - E (F + Y + j w Cap)^-1 (Gamma - N(w))
//! ```
//!
//! and the pad coordinates are condensed as for a passive bearing. `Gamma` touches only the
//! journal columns, so the reduced 2 x 2 impedance is affine in the valves' complex gains:
//! `Z_red(w, g) = Z_0(w) + sum_v g_v R_v(w)`. [`ActiveDynamics::at_frequency`] computes
//! `Z_0` and `R_v` (small dense algebra, no Reynolds solve); each gain point then costs a few
//! complex multiplications ([`FrequencyTerms::coefficients`]).
//!
//! # Layout
//!
//! - [`lubrication`]: orifices, valves, chambers and the mode of operation;
//! - [`ports`]: the film's lumped port responses, and what a bearing family's solution
//!   provides to the actuation ([`ActuatedSolution`]);
//! - [`dynamics`]: the valves and controllers about an equilibrium, and the superposition.
//!
//! Any bearing family whose solution implements [`ActuatedSolution`] can carry actuation:
//! today tilting pads, and fixed-geometry bearings built from locked pads
//! ([`crate::TiltingPadBearing::lock_tilt`]).

pub mod dynamics;
pub mod lubrication;
pub mod ports;

pub use crate::physical::Units;
pub use crate::reduced::reduce_dense;
pub use dynamics::{ActiveDynamics, FrequencyTerms, Gains};
pub use lubrication::{ActiveLubrication, Mode, OrificeSite, ValveLine};
pub use ports::{ActuatedSolution, PortLinearization};
